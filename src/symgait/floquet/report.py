"""The floquet section of ``symgait reproduce``: Tables 1-6 beside the thesis's, figures.

The full 1000-replication design runs in a few seconds (vectorised), so it
is used in quick mode too; ``full`` adds the design-sensitivity table
(:func:`symgait.floquet.reproduction.design_sensitivity`).
"""

from __future__ import annotations

from pathlib import Path


def _table_md(rows: list, table: int) -> list[str]:
    from symgait.floquet.printed import M_GRID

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


def report_section(outdir: Path, full: bool) -> str:
    """Markdown for the report; figures are written into ``outdir``."""
    from symgait.floquet.figures import plot_table_estimates
    from symgait.floquet.printed import THESIS_TABLES
    from symgait.floquet.reproduction import reproduce_tables, verdict_counts

    rows = reproduce_tables()
    counts = verdict_counts(rows)
    lines = ["## floquet: Floquet multipliers from noisy stride data (Khazenifard 2017)", "",
             "Our seeded Monte Carlo of Tables 1-6 (1000 replications, known fixed point, zero "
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
        lines += _table_md(rows, t)
        png = plot_table_estimates(rows, t, Path(outdir) / f"floquet_table{t}.png")
        lines += ["", f"![Table {t} estimates]({png.name})", ""]
    if full:
        from symgait.floquet.reproduction import design_sensitivity

        lines += ["### Design sensitivity (are the **x** verdicts design mismatches?)", "",
                  "| reading of the design | conventional agree/differ | "
                  "bias-reduced agree/differ |", "|---|---|---|"]
        for v in design_sensitivity():
            c = v["counts"]
            lines.append(f"| {v['variant']} | {c['conventional']['agree']}/"
                         f"{c['conventional']['differ']} | {c['bias-reduced']['agree']}/"
                         f"{c['bias-reduced']['differ']} |")
        lines.append("")
    return "\n".join(lines)
