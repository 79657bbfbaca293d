"""The floquet section of ``symgait reproduce``: the thesis's tables, figures, claims beside ours.

Quick mode runs the full 1000-replication Tables 1-6 design (vectorised, a
few seconds), draws a counterpart of every linear-map figure (Figures 1-23
and 37-39 in the list-of-figures numbering), decides the text's claims and
runs the studies of sections 4.2, 4.3 and 5.2 at moderate size; ``full``
adds larger studies and the design-sensitivity table.
"""

from __future__ import annotations

from pathlib import Path

from symgait.floquet.printed import M_GRID


def _table_md(rows: list, table: int) -> list[str]:
    sel = [r for r in rows if r.table == table]
    head = "| FM | method | " + " | ".join(f"M={m}" for m in M_GRID) + " |"
    out = [head, "|---|---|" + "---|" * len(M_GRID)]
    keys = list(dict.fromkeys((r.fm, r.method) for r in sel))
    for fm, method in keys:
        cells = {r.M: r for r in sel if r.fm == fm and r.method == method}
        txt = []
        for m in M_GRID:
            r = cells[m]
            s = f"{abs(r.bias) * 1e4:.1f}+-{r.se * 1e4:.1f}"
            if r.thesis is not None:
                s += f" / {r.thesis * 1e4:.1f} {'ok' if r.verdict == 'agree' else '**x**'}"
            txt.append(s)
        out.append(f"| {fm} | {method} | " + " | ".join(txt) + " |")
    return out


def _tables(rows: list) -> list[str]:
    from symgait.floquet.printed import THESIS_TABLES
    from symgait.floquet.reproduction import verdict_counts

    counts = verdict_counts(rows)
    lines = ["Our seeded Monte Carlo of Tables 1-6 (1000 replications, known fixed point, zero "
             "start, as in the thesis).  Cells: |mean bias| +- standard error, then the thesis "
             "value and the verdict (ok: within 3 standard errors; **x**: not), all x 10^4.  "
             "Multiplier 0.8631 is the printed (3.16); the true one is 0.8561.", "",
             f"- conventional rows (YW, Burg): {counts['conventional']['agree']} agree, "
             f"{counts['conventional']['differ']} differ",
             f"- bias-reduced rows (Ahn, VAAH): {counts['bias-reduced']['agree']} agree, "
             f"{counts['bias-reduced']['differ']} differ", ""]
    for t in range(1, 7):
        spec = THESIS_TABLES[t]
        lines += [f"### Table {t} ({spec['noise']} noise, dimension {spec['dimension']})", ""]
        lines += _table_md(rows, t) + [""]
    return lines


def _figures(rows: list, outdir: Path) -> list[str]:
    from symgait.floquet.coverage import FIGURE_FILE
    from symgait.floquet.figures import THESIS_FIGURES, plot_thesis_figure
    from symgait.floquet.numbering import body_number
    from symgait.floquet.printed import LIST_OF_FIGURES

    caps = {n: c for n, c, _ in LIST_OF_FIGURES}
    lines = ["### Figures 1-23 and 37-39", "",
             "One counterpart per figure of the linear maps, numbered as the list of figures "
             "at the front (the body captions number them differently from Figure 11 on; "
             "erratum `khazenifard2017:figures.numbering`).  Mean estimate against M with a "
             "band of +-1 SD over the 1000 replications of the Tables design; dashed: truth.",
             ""]
    for n in THESIS_FIGURES:
        b = body_number(n)
        png = plot_thesis_figure(n, rows, outdir / FIGURE_FILE.format(n), b)
        body = f" (body caption: Figure {b})" if b != n else ""
        lines += [f"![Figure {n}{body}: {caps[n]}]({png.name})", ""]
    return lines


def _claims() -> list[str]:
    from symgait.floquet.claims import evaluate
    from symgait.floquet.printed import CLAIMS

    v = evaluate()
    lines = ["### Claims of the text", "", "| section | claim | verdict | numbers |",
             "|---|---|---|---|"]
    for c in CLAIMS:
        if c.label in v:
            lines.append(f"| {c.section} | {c.text} | {v[c.label].verdict} | "
                         f"{v[c.label].detail} |")
    return lines + [""]


def _noise_level(full: bool) -> list[str]:
    from symgait.floquet.noise_level import level_study, scale_invariance, shape_study

    rows = level_study(Ms=M_GRID if full else (10, 30, 100), reps=1000)
    worst = max(rows, key=lambda r: abs(r.z))
    lines = ["### Noise level (section 4.2)", "",
             f"Same draws, noise variance 0.01, 2, 4 or 100: largest change of any estimate "
             f"{scale_invariance():.1e} (every estimator is scale invariant).  The thesis's "
             f"design, variance 2 against 4 with independent series ({len(rows)} cells): "
             f"largest difference {worst.z:+.1f} SE ({worst.system}, {worst.method}, "
             f"M = {worst.M}).  What does change the bias is the *shape* of the noise "
             "covariance (YW, |lambda_k| of (3.15), known mean, stationary start):", "",
             "| G | M | |lambda| | simulated bias | first order |", "|---|---|---|---|---|"]
    for r in shape_study(Ms=(50, 100, 200) if full else (100, 200),
                         reps=10_000 if full else 2000):
        lines.append(f"| {r.cov} | {r.M} | {r.true:.4f} | {r.bias:+.5f} +- {r.se:.5f} | "
                     f"{r.first_order:+.5f} |")
    return lines + [""]


def _coloured(outdir: Path, full: bool) -> list[str]:
    from symgait.floquet.coloured import coloured_study
    from symgait.floquet.figures import plot_coloured
    from symgait.floquet.printed import J_2D

    rhos = (-0.6, -0.3, 0.0, 0.3, 0.6) if full else (-0.5, 0.0, 0.5)
    Ms = (10, 30, 100, 300) if full else (10, 30, 100)
    reps = 2000 if full else 500
    studies = [("1-D lambda = 0.8", coloured_study(0.8, Ms, rhos, reps, kind=k), k)
               for k in ("process", "measurement")]
    studies += [("(3.15)", coloured_study(J_2D, Ms, rhos, reps, kind=k, cov=4.0,
                                          methods=("yw", "burg", "vaah")), k)
                for k in ("process", "measurement")]
    lines = ["### Correlated noise (section 4.3)", "",
             "AR(1) noise of correlation rho added each cycle (process) or to the observed "
             "strides (measurement, innovation variance equal to the map's).  Every estimator "
             "converges to the lag-one regression of the observed series (plim, closed form "
             "`khazenifard2017:D.plim_coloured_*`), not to the multiplier; the Ahn/VAAH "
             "adjustment is O(1/M) and cannot remove the shift.  Mean estimate - truth "
             f"({reps} replications, known mean):", "",
             "| system | noise | rho | method | k | plim - true | " +
             " | ".join(f"M={m}" for m in Ms) + " |", "|---|---|---|---|---|---|" +
             "---|" * len(Ms)]
    for label, rows, kind in studies:
        for key in dict.fromkeys((r.rho, r.method, r.k) for r in rows):
            rs = [r for r in rows if (r.rho, r.method, r.k) == key]
            lines.append(f"| {label} | {kind} | {key[0]:+.1f} | {key[1]} | {key[2]} | "
                         f"{rs[0].plim - rs[0].true:+.4f} | " +
                         " | ".join(f"{r.bias:+.4f}+-{r.se:.4f}" for r in rs) + " |")
    png = plot_coloured(studies[0][1], outdir / "floquet_coloured.png")
    return lines + ["", f"![Correlated process noise, 1-D]({png.name})", ""]


def _eigenvectors(outdir: Path, full: bool) -> list[str]:
    from symgait.floquet.eigvec import eigenvector_study
    from symgait.floquet.figures import plot_eigenvectors

    Ms = M_GRID if full else (10, 20, 50, 100)
    reps = 10_000 if full else 2000
    rows = eigenvector_study(Ms=Ms, reps=reps)
    lines = ["### Eigenvector directions (section 5.2)", "",
             "Bias of the direction of each eigenvector of (3.15) (degrees, modulo 180) and of "
             f"the moduli, Tables 4-6 design, normal noise, {reps} replications; first order: "
             "the delta-method prediction `khazenifard2017:D.delta_method_bias` (stationary "
             "start).  VAAH keeps the eigenvectors of J_YW (identical rows); the first-order "
             "matrix correction J_YW - b(J_Burg) changes them.  Replications with a complex "
             "pair have no direction and are left out of the angle statistics (fraction "
             "given).", "", "| method | M | quantity | true | bias | first order | mean abs "
             "error | complex |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r.method} | {r.M} | {r.quantity} | {r.true:.4f} | {r.bias:+.4f} +- "
                     f"{r.se:.4f} | {r.first_order:+.4f} | {r.mean_abs_error:.4f} | "
                     f"{r.complex_fraction:.3f} |")
    png = plot_eigenvectors(rows, outdir / "floquet_eigenvectors.png")
    return lines + ["", f"![Eigenvector direction bias]({png.name})", ""]


def _sensitivity() -> list[str]:
    from symgait.floquet.reproduction import design_sensitivity

    lines = ["### Design sensitivity (are the **x** verdicts design mismatches?)", "",
             "| reading of the design | conventional agree/differ | "
             "bias-reduced agree/differ |", "|---|---|---|"]
    for v in design_sensitivity():
        c = v["counts"]
        lines.append(f"| {v['variant']} | {c['conventional']['agree']}/"
                     f"{c['conventional']['differ']} | {c['bias-reduced']['agree']}/"
                     f"{c['bias-reduced']['differ']} |")
    return lines + [""]


def report_section(outdir: Path, full: bool) -> str:
    """Markdown for the report; figures are written into ``outdir``.

    Parameters
    ----------
    outdir : path-like
        Existing folder the figures are written into.
    full : bool
        Larger studies and the design-sensitivity table (the full report).

    Returns
    -------
    str
        The Markdown section.
    """
    from symgait.floquet.reproduction import stated_design

    outdir = Path(outdir)
    rows, _ = stated_design()
    lines = ["## floquet: Floquet multipliers from noisy stride data (Khazenifard 2017)", ""]
    lines += _tables(rows)
    lines += _figures(rows, outdir)
    lines += _claims()
    lines += _noise_level(full)
    lines += _coloured(outdir, full)
    lines += _eigenvectors(outdir, full)
    if full:
        lines += _sensitivity()
    return "\n".join(lines)
