"""Coverage of seed 002: every numbered figure (the thesis has no tables) and the claims.

Verdicts are computed from registered checks, the measured statements of
:mod:`symgait.walking.claims` and the transcriptions of :mod:`symgait.walking.printed`.

Examples
--------
>>> from symgait.walking.printed import NUMBERED_ITEMS
>>> [name for name, _ in NUMBERED_ITEMS][:3]
['Figure 1.1', 'Figure 1.2', 'Figure 2.1']
"""

from __future__ import annotations

from symgait.verify.coverage import CoverageItem, from_checks
from symgait.walking.printed import CLAIMS, NUMBERED_ITEMS, SEED

SKETCHES = {
    "Figure 1.1": ("walking_fig1_1.png", "sketch of a compass walker on a ramp (the thesis "
                   "only cites it; symgait's walker package models such walkers)"),
    "Figure 1.2": ("walking_fig1_2.png", "point mass on a massless leg over the centre of "
                   "pressure, leg length g/omega^2 at the thesis's omega"),
    "Figure 2.1": ("walking_fig2_1.png", "the spherical pendulum drawn from (2.1)-(2.2); its "
                   "linearisation (2.9) is checked against the exact pendulum "
                   "(walking.linearisation.*)"),
    "Figure 2.2": ("walking_fig2_2.png", "heel-strike frames along a simulated offset walk: "
                   "the origin moves to each new foot and the lateral axis flips"),
}


def _item(item: str, verdict: str, detail: str, where: str) -> CoverageItem:
    return CoverageItem(SEED, item, verdict, detail, where)


def _claim(label: str, claims: dict) -> tuple[str, str]:
    holds, detail = claims[label]
    return ("agrees" if holds else "differs"), detail


def items() -> list[CoverageItem]:
    """Every numbered figure of the thesis and the claims of chapter 4, with verdicts."""
    from symgait.walking.claims import claim_key, evaluate_claims

    claims = evaluate_claims()
    out = [_item(fig, "reproduced", text, png) for fig, (png, text) in SKETCHES.items()]
    out.append(_item("Figure 3.1", *_claim("Figure 3.1", claims),
                     "walking_fig3_1.png; checks walking.claim.figure_3_1, "
                     "walking.fig3_1.divergence"))
    va, da = _claim("Figure 3.2a", claims)
    vb, db = _claim("Figure 3.2b", claims)
    out.append(_item("Figure 3.2", "agrees" if va == vb == "agrees" else "differs",
                     f"(a) {da}; (b) {db}", "walking_fig3_2a.png, walking_fig3_2b.png; "
                     "checks walking.claim.figure_3_2*"))
    out.append(_item("Figure 3.3", *_claim("Figure 3.3", claims),
                     "walking_fig3_3a.png, walking_fig3_3b.png; check walking.claim.figure_3_3"))
    v, d = from_checks(["walking.eig.positional", "walking.eig.stability"])
    vc, dc = _claim("Figure 3.4", claims)
    out.append(_item("Figure 3.4", "agrees" if v == vc == "agrees" else "differs",
                     f"{d}; {dc}", "walking_fig3_4.png; checks walking.eig.*, "
                     "walking.claim.figure_3_4"))
    v, d = from_checks(["walking.basin_grid.offset.fig3_5", "walking.basin_grid.offset.wmax0.3",
                        "walking.gilbert_tan.offset"])
    out.append(_item("Figure 3.5", v, "'the numerical and analytical boundaries line up "
                     "exactly': " + d, "walking_fig3_5.png; checks walking.basin_grid.offset.*"))
    v, d = from_checks(["walking.basin_grid.positional.fig3_6_Dpos",
                        "walking.gilbert_tan.positional.inequalities"])
    vc, dc = _claim("Figure 3.6", claims)
    out.append(_item("Figure 3.6", "agrees" if v == vc == "agrees" else "differs",
                     f"{d}; {dc}", "walking_fig3_6.png; checks walking.basin_grid.positional.*, "
                     "walking.claim.figure_3_6"))
    for label in ("Chapter 4: offset", "Chapter 4: positional"):
        verdict, detail = _claim(label, claims)
        out.append(_item(label, verdict, f"'{CLAIMS[label]}': {detail}",
                         f"check walking.claim.{claim_key(label)}"))
    assert {i.item for i in out} >= {name for name, _ in NUMBERED_ITEMS}
    return out
