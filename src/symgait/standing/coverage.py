"""Coverage of seed 001, chapter 3 and appendix A: every numbered table and figure, a verdict.

Each item of :data:`symgait.standing.printed.NUMBERED_ITEMS`, the printed ``theta_tilde``
and every quoted trend claim get a :class:`~symgait.verify.coverage.CoverageItem` whose
verdict is computed here from our results (registered checks, the parametric study of
:mod:`symgait.standing.parametric`) and the transcriptions of :mod:`symgait.standing.printed`.

Examples
--------
>>> from symgait.standing.printed import NUMBERED_ITEMS
>>> len(NUMBERED_ITEMS)
11
"""

from __future__ import annotations

from symgait.standing.printed import CLAIMS, NUMBERED_ITEMS, SEED, TABLE_3_3, THETA_TILDE_DEG
from symgait.verify.coverage import CoverageItem, from_checks

REPORT = "report.md#standing-biped-on-a-free-foot-link-yang-2007-chapter-3"

#: Figure -> (report file, the claims that decide its verdict).
FIGURES = {
    "Figure 3.2": ("standing_fig3.2.png", ("mu.cr1", "mu.regions", "mu.enlarge",
                                           "mu.low_friction", "mu.cr_friction")),
    "Figure 3.3": ("standing_fig3.3.png", ("mu.region2_bounds", "mu.cop_range")),
    "Figure 3.4": ("standing_fig3.4.png", ("Lf.cr1", "Lf.regions", "Lf.enlarge",
                                           "Lf.region_shift", "Lf.toe_bound")),
    "Figure 3.5": ("standing_fig3.5.png", ("Lf.cop_bounds", "Lf.region2_range",
                                           "Lf.friction_bounds", "Lf.zero_foot")),
    "Figure 3.6": ("standing_fig3.6.png", ("r.decrease", "r.marginal", "r.upright_region")),
    "Figure 3.7": ("standing_fig3.7.png", ("r.regions", "r.ranges", "r.upright_bounds")),
}


def _item(item: str, verdict: str, detail: str, where: str) -> CoverageItem:
    return CoverageItem(SEED, item, verdict, detail, where)


def table_3_3_comparison() -> list[tuple[str, float, float, bool]]:
    """Table 3.3: (name, printed, from its own fractions rounded as printed, equal)."""
    from symgait.standing.params import StandingParams
    from symgait.standing.printed import TABLE_3_3_FORMULAS

    q = StandingParams.anthropometric(H=TABLE_3_3["H"], mass=TABLE_3_3["mass"])
    exact = {"m_f": q.m_f, "m": q.m, "r": q.r, "a": q.a, "b": q.b, "L_f": q.L_f,
             "L": TABLE_3_3["H"] - q.b,
             # c is printed from the rounded L_f and a (0.5 * 0.27 - 0.05)
             "c": 0.5 * TABLE_3_3["L_f"] - TABLE_3_3["a"]}
    out = []
    for name, (_, digits) in TABLE_3_3_FORMULAS.items():
        v = round(exact[name], digits)
        out.append((name, TABLE_3_3[name], v, abs(v - TABLE_3_3[name]) < 1e-12))
    return out


def _tables() -> list[CoverageItem]:
    out = []
    verdict, detail = from_checks(["standing.table_3_1.signs", "standing.table_3_1.referee",
                                   "standing.table_3_1.heading_at_zero"])
    out.append(_item("Table 3.1", verdict, detail + "; headings close the sub-regions at "
                     "theta = 0 where Delta_1 = 0 (erratum yang2007:T3.1)",
                     "check standing.table_3_1.*; " + REPORT))
    out.append(_item("Table 3.2", *from_checks(["standing.table_3_2.classification",
                                                "standing.table_3_2.bounds"]),
                     "check standing.table_3_2.*; equation yang2007:T3.2"))
    rows = table_3_3_comparison()
    bad = [r for r in rows if not r[3]]
    out.append(_item("Table 3.3", "agrees" if not bad else "differs",
                     "printed vs its own fractions of H and mass rounded as printed: "
                     + ", ".join(f"{n} {p:g}/{v:g}" for n, p, v, _ in rows)
                     + " (c = 0.5 L_f - a from the rounded L_f and a; unrounded 0.0839)",
                     REPORT))
    verdict, detail = from_checks([
        "standing.table_3_4.binding.mu", "standing.table_3_4.binding.L_f",
        "standing.table_3_4.binding.r", "standing.claim.mu.regions", "standing.claim.Lf.regions",
        "standing.claim.r.regions"])
    out.append(_item("Table 3.4", verdict, detail, "check standing.table_3_4.*; equation "
                     "yang2007:T3.4"))
    return out


def items() -> list[CoverageItem]:
    """Every numbered table and figure of chapter 3, (A5)'s printed value and each claim."""
    from symgait.standing.parametric import evaluate_claims

    claims = evaluate_claims()
    out = _tables()
    out.append(_item("Figure 3.1", "reproduced", "model and free bodies drawn to scale from "
                     "Table 3.3 with the Newton-Euler ground reaction and centre of pressure "
                     "at a computed state", "standing_fig3.1.png"))
    for fig, (png, labels) in FIGURES.items():
        failed = [k for k in labels if not claims[k].holds]
        detail = "; ".join(f"{k}: {'holds' if claims[k].holds else 'fails'}" for k in labels)
        out.append(_item(fig, "differs" if failed else "agrees",
                         detail + (f" (errata for {', '.join(failed)})" if failed else ""),
                         f"{png}; checks standing.claim.*"))
    tt = _theta_tilde_deg()
    out.append(_item("(A5)", "not reproducible", f"printed theta_tilde = {THETA_TILDE_DEG} deg; "
                     f"(A5) gives {tt:.3f} deg with I = m L^2/12, but Table 3.3 has no I (it "
                     "was inferred from this value), and the sign is a slip (erratum "
                     "yang2007:A5)", "check standing.theta_tilde; docs/standing.md"))
    for label, c in claims.items():
        out.append(_item(f"{c.section}: {label}", "agrees" if c.holds else "differs",
                         f"'{c.quote}' -- {c.reading}: {c.detail}",
                         f"check standing.claim.{label}"))
    assert {i.item for i in out} >= {name for name, _ in NUMBERED_ITEMS}
    assert len(claims) == len(CLAIMS)
    return out


def _theta_tilde_deg() -> float:
    import numpy as np

    from symgait.standing.params import StandingParams

    p = StandingParams.table33()
    return float(np.degrees(-np.arcsin(p.c * p.m * p.m_f * p.r
                                       / (p.I * (p.m + p.m_f) + p.m * p.m_f * p.r**2))))
