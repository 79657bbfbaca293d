"""The standing biped's section of the reproduction report."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def report_section(outdir: Path, full: bool) -> str:
    """Write Figs 3.2-3.7 and the inertia study into ``outdir``; return Markdown.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing folder; ``standing_fig3.1.png`` to ``standing_fig3.7.png`` and
        ``standing_inertia.png`` are written into it.
    full : bool
        Finer grids for the torque-bound surfaces (80 instead of 50 per axis).

    Returns
    -------
    str
        The Markdown section of the report (figures, tables, region fractions).
    """
    from symgait.standing.figures import (
        REGION_NAMES,
        inertia_figure,
        model_figure,
        region_figure,
        surface_figure,
    )
    from symgait.standing.params import StandingParams
    from symgait.standing.regions import parameter_families

    n = 400
    fams = parameter_families()
    figs = {"mu": ("3.2", "3.3"), "L_f": ("3.4", "3.5"), "r": ("3.6", "3.7")}
    lines = ["## Standing biped on a free foot-link (Yang 2007, chapter 3)", ""]
    p = StandingParams.table33()
    drawn = model_figure(outdir / "standing_fig3.1.png")
    lines += [
        f"Table 3.3 with I = m L^2/12 = {p.I:.3f} kg m^2 (inferred from theta_tilde = 0.52 deg; "
        f"see `docs/standing.md`). theta* = {np.degrees(p.theta_star):.2f} deg.",
        "",
        f"![Fig 3.1](standing_fig3.1.png)  (Fig 3.1 at theta = {drawn['theta']:g} rad, "
        f"thetadot = {drawn['thetadot']:g} rad/s, tau = {drawn['tau']:.1f} N m: x_cop = "
        f"{drawn['x_cop']:.3f} m)",
        "",
    ]
    lines += tables_markdown()
    for fam, (fr, fs) in figs.items():
        frac = region_figure(fam, fams[fam], outdir / f"standing_fig{fr}.png", n=n)
        surface_figure(fam, fams[fam], outdir / f"standing_fig{fs}.png", n=80 if full else 50)
        lines += [f"### Figs {fr} and {fs}: effect of {fam}", "",
                  f"![Fig {fr}](standing_fig{fr}.png)", "", f"![Fig {fs}](standing_fig{fs}.png)",
                  "", "| " + fam + " | " + " | ".join(REGION_NAMES) + " |",
                  "|---" * (len(REGION_NAMES) + 1) + "|"]
        for value, fr_v in frac.items():
            lines.append(f"| {value:g} | " + " | ".join(f"{fr_v[k]:.3f}" for k in REGION_NAMES)
                         + " |")
        lines.append("")
    rows = inertia_figure(outdir / "standing_inertia.png")
    lines += ["### Sensitivity to the inferred moment of inertia", "",
              "![inertia](standing_inertia.png)", "",
              "| I [kg m^2] | theta_tilde [deg] | controllable fraction |", "|---|---|---|"]
    for I, tt, fr_v in rows[::2]:
        lines.append(f"| {I:.2f} | {tt:.3f} | {fr_v:.3f} |")
    lines.append("")
    lines += claims_markdown()
    return "\n".join(lines)


def tables_markdown() -> list[str]:
    """Tables 3.1 and 3.3: printed beside ours."""
    import sympy as sp

    from symgait.models import derivation
    from symgait.standing import symbols as S
    from symgait.standing.checks_claims import table_3_1_columns
    from symgait.standing.coverage import table_3_3_comparison
    from symgait.standing.params import StandingParams
    from symgait.standing.printed import TABLE_3_1, table_3_1_signs

    p = StandingParams.table33()
    ds = derivation("standing")
    rows = ("Delta_1", "Delta_2", "Delta_3")
    f = sp.lambdify((S.theta, *S.PARAMS), [ds.expr(k) for k in rows], "numpy")
    printed = table_3_1_signs()
    cols = TABLE_3_1["columns"]
    out = ["### Table 3.1: signs of Delta_1..Delta_3 (printed / derived at Table 3.3)", "",
           "| | " + " | ".join(cols) + " |", "|---" * (len(cols) + 1) + "|"]
    samples = table_3_1_columns(p.theta_star, 5)
    for i, row in enumerate(rows):
        cells = []
        for j, th in enumerate(samples):
            v = np.broadcast_to(np.asarray(f(th, *p.vector())[i], float), th.shape)
            got = sorted({"0" if abs(x) <= 1e-12 * p.m * p.r else ("+" if x > 0 else "-")
                          for x in v})
            cells.append(f"{printed[row][j]} / {','.join(got)}")
        out.append(f"| {row} | " + " | ".join(cells) + " |")
    out += ["", "Where the derived column shows two signs, the column's closed end at theta = 0 "
            "has Delta_1 = 0 (erratum `yang2007:T3.1`).", "",
            "### Table 3.3: printed and recomputed from its own fractions", "",
            "| parameter | printed | from H, mass (rounded as printed) |", "|---|---|---|"]
    out += [f"| {n} | {pv:g} | {v:g} |" for n, pv, v, _ in table_3_3_comparison()]
    out.append("")
    return out


def claims_markdown() -> list[str]:
    """The claims of section 3.5.2 and appendix A with their verdicts."""
    from symgait.standing.parametric import SIGNIFICANT, evaluate_claims

    out = ["### Claims of section 3.5.2 and appendix A", "",
           f"Measured with the numeric referee; 'significant' means a relative change above "
           f"{SIGNIFICANT:.0%}, 'marginal' below.", "",
           "| claim | where | verdict | test | numbers |", "|---|---|---|---|---|"]
    for label, c in evaluate_claims().items():
        out.append(f"| `{label}`: {c.quote} | {c.section}, {c.figure} | "
                   f"{'agrees' if c.holds else '**differs**'} | {c.reading} | {c.detail} |")
    out.append("")
    return out
