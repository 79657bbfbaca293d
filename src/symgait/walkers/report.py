"""The walkers' section of the reproduction report: gaits, basins, design, seed 000's study.

Seed 000's walking-model study (Tables 7-9, Figures 24-36, 40-41) comes from
:func:`symgait.walkers.estimator_study.study` (one simulation, cached on
disk, shared with the coverage verdicts of :mod:`symgait.walkers.coverage`).

Examples
--------
>>> [pair for pair, _ in figure_pairs()][:2]
[('mean', 'normal'), ('max', 'normal')]
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from symgait.walkers.figures import WALKERS

#: Report: basin grid side (quick, full).
REPORT_GRID = (160, 500)
#: The passive walkers (a basin figure each in the report) and the report's grid spans
#: (the simplest walker's basin is a thin strip: its part around the gait, as Schwab and
#: Wisse show it; the whole strip is in the default span of ``symgait walker basin``).
PASSIVE = ("simplest", "compass")
REPORT_SPAN = {"simplest": (0.15, 0.35, -0.35, -0.15), "compass": None}


def report_markdown(outdir: Path, full: bool) -> str:
    """The walkers' section of the reproduction report (writes its PNGs into ``outdir``).

    Parameters
    ----------
    outdir : pathlib.Path
        Existing report folder.
    full : bool
        Full mode.

    Returns
    -------
    str
        Markdown of the section.
    """
    from symgait.walkers.figures import gait_figure, multipliers_figure
    from symgait.walkers.poincare import find_gait

    gait_figure(Path(outdir) / "walkers_gait.png")
    multipliers_figure(Path(outdir) / "walkers_multipliers.png", n=24 if full else 12)
    lines = ["## Walkers: exact Floquet multipliers", "",
             "| model | slope | fixed point (after heel strike) | period | multipliers |",
             "|---|---|---|---|---|"]
    for model in WALKERS:
        g = find_gait(model)
        fp = ", ".join(f"{v:.8f}" for v in g.fixed_point)
        mu = ", ".join(f"{z.real:.6f}{z.imag:+.6f}i" for z in g.multipliers)
        lines.append(f"| {model} | {g.params['gamma']:.6g} | {fp} | {g.period:.6f} | {mu} |")
    lines += ["", "![gait](walkers_gait.png)", "", "![multipliers](walkers_multipliers.png)", ""]
    lines += basin_section(Path(outdir), REPORT_GRID[full])
    lines += design_table()
    lines += thesis_section(Path(outdir), full)
    return "\n".join(lines)


def basin_section(outdir: Path, grid: int) -> list[str]:
    """Basins of the passive walkers on ``grid x grid`` states (figures ``walkers_basin_*.png``).

    Parameters
    ----------
    outdir : pathlib.Path
        Existing report folder.
    grid : int
        Points per axis.

    Returns
    -------
    list of str
        Markdown lines.
    """
    from symgait.walkers.basins import basin
    from symgait.walkers.figures import basin_figure

    lines = ["### Basins of attraction (`symgait walker basin`)", "",
             f"States just after heel strike on a {grid} x {grid} grid of the section plane "
             "(the simplest walker: (theta, thetadot) with phi = 2 theta, phidot = thetadot "
             "(1 - cos 2 theta), as Schwab and Wisse 2001; the compass gait: the two leg "
             "rates, the angles from the gait); recoverable = reaches the period-one gait "
             "within 100 strides to 1e-6 (max norm).  Checked against a SciPy referee "
             "(`walkers.simplest.basin_scipy_*`).", "",
             "| model | slope | grid span | states | recoverable | area fraction | falls | "
             "no strike |", "|---|---|---|---|---|---|---|---|"]
    figs = []
    for model in PASSIVE:
        r = basin(model, grid=grid, span=REPORT_SPAN[model])
        c = r.as_dict()["counts"]
        span = ", ".join(f"{v:g}" for v in r.span)
        lines.append(f"| {model} | {r.params['gamma']:.6g} | {span} | {len(r.recoverable)} | "
                     f"{int(r.recoverable.sum())} | {r.area_fraction:.5f} | {c['fall']} | "
                     f"{c['no strike']} |")
        basin_figure(r, outdir / f"walkers_basin_{model}.png")
        figs.append(f"![{model} basin](walkers_basin_{model}.png)")
    return lines + [""] + [f + "\n" for f in figs]


def design_table() -> list[str]:
    """The five-link biped's hand design beside the IPOPT designs (same and free speed)."""
    from symgait.walkers.gaitopt import full_order_gait, optimise

    lines = ["### Five-link gait design by IPOPT (`symgait walker design`)", "",
             "| design | mid-stride column | IPOPT | cost (N m)^2 s/m | max abs u (N m) | "
             "stride (s) | multiplier (zero dynamics / full order) |",
             "|---|---|---|---|---|---|---|"]
    same = optimise()
    rows = [("hand", same["mid_hand"], "-", same["hand"]), ("same speed", same["mid"],
                                                             same["status"], same["optimal"])]
    free = optimise(period=0.0)
    rows.append(("free speed", free["mid"], free["status"], free["optimal"]))
    for name, mid, status, val in rows:
        _, cmp = full_order_gait(mid)
        col = ", ".join(f"{v:.4f}" for v in mid)
        lines.append(f"| {name} | {col} | {status} | {val['cost']:.1f} | {val['u_max']:.1f} | "
                     f"{val['period']:.4f} | {val['multiplier']:.7f} / "
                     f"{cmp['full']['multiplier']:.7f} |")
    return lines + [""]


def figure_pairs() -> list[tuple[tuple[str, str], tuple[int, ...]]]:
    """Seed 000's walker figures grouped by (statistic, noise): ``[((stat, dist), numbers)]``.

    Each (statistic, noise) has a Yule-Walker/VAAH figure and a Burg/VAAH
    figure (Figures 25-36); one of our figures shows both.
    """
    from symgait.walkers.printed import WALKER_FIGURES

    groups: dict[tuple[str, str], list[int]] = {}
    for n, f in sorted(WALKER_FIGURES.items()):
        if not f.higher_noise:
            groups.setdefault((f.stat, f.dist), []).append(n)
    order = [(s, d) for d in ("normal", "uniform", "lognormal") for s in ("mean", "max")]
    return [(k, tuple(groups[k])) for k in order]


def figure_file(numbers: tuple[int, ...]) -> str:
    """File name of our figure for thesis figures ``numbers`` (``walkers_fig25_31.png``).

    Parameters
    ----------
    numbers : tuple of int
        Thesis figure numbers.

    Returns
    -------
    str

    Examples
    --------
    >>> figure_file((25, 31))
    'walkers_fig25_31.png'
    """
    return "walkers_fig" + "_".join(str(n) for n in numbers) + ".png"


def _fmt(cell: Any) -> str:
    """Bias x 10^4 with its SE."""
    return f"{1e4 * cell.bias:+.0f} +- {1e4 * cell.se:.0f}"


def thesis_table(study: Any, table: int) -> list[str]:
    """Table 7, 8 or 9: the printed biases beside ours (five-link biped, linear map).

    Parameters
    ----------
    study : WalkerStudy
        The estimator study.
    table : {7, 8, 9}
        Thesis table.

    Returns
    -------
    list of str
        Markdown lines.
    """
    from symgait.walkers.estimator_study import (
        M_LINEAR,
        M_WALKER,
        linear_spectrum,
        spectrum_sensitivity,
    )
    from symgait.walkers.printed import ACTUAL, TABLE_NOISE, WALKER_M_GRID, walker_tables

    dist = TABLE_NOISE[table]
    rows = walker_tables()[table]["rows"]
    head = " | ".join(f"M={m}" for m in WALKER_M_GRID)
    lines = [f"**Table {table}** ({dist} noise; bias x 10^4: printed |bias| against the "
             "thesis's 'actual' multipliers; ours signed, +- 1 SE, against the exact ones)", "",
             f"| FM | method | source | {head} |", "|---|---|---|" + "---|" * len(WALKER_M_GRID)]
    for stat in ("mean", "max"):
        fm = ACTUAL[stat]
        for method in ("yw", "burg", "vaah", "vaah/first-order"):
            if method in ("yw", "burg", "vaah"):
                vals = " | ".join(f"{1e4 * v:.1f}" for v in rows[(fm, method)])
                lines.append(f"| {fm} | {method} | printed | {vals} |")
            for system, ms in (("fivelink", M_WALKER["fivelink"]), ("linear", M_LINEAR)):
                if system == "linear" and method == "vaah/first-order":
                    continue
                cells = {c.M: c for c in study.series(system, dist, method, stat)}
                exact = next(iter(cells.values())).exact
                vals = " | ".join(_fmt(cells[m]) if m in ms else "n/a" for m in WALKER_M_GRID)
                src = "five-link (ours)" if system == "fivelink" else "linear map"
                lines.append(f"| {exact:.4f} | {method} | {src} | {vals} |")
    n_dep, n, worst = spectrum_sensitivity(study, dist)
    alt = linear_spectrum("equal")[1]
    lines += ["", f"The same printed mean and maximum with the nine other moduli all {alt:.4f} "
              f"(linear map, independent series): the biases differ beyond 3 SE in {n_dep} of "
              f"{n} cells (largest {worst:.0f} SE)"
              + (", so the table depends on moduli the thesis does not print." if n_dep
                 else "."), ""]
    return lines


def bias_rows(study: Any, system: str, dist: str) -> list[dict[str, Any]]:
    """Study cells as the rows of :func:`symgait.walkers.truth.estimator_bias`.

    Parameters
    ----------
    study : WalkerStudy
        The estimator study.
    system : str
        Walker.
    dist : str
        Noise distribution.

    Returns
    -------
    list of dict
        One row per method and ``M``.
    """
    from symgait.walkers.estimator_study import METHODS
    from symgait.walkers.truth import split_method

    out = []
    for spec in METHODS:
        method, corr = split_method(spec)
        for mean, mx in zip(study.series(system, dist, spec, "mean"),
                            study.series(system, dist, spec, "max"), strict=True):
            out.append({"method": method, "correction": corr, "M": mean.M, "dist": dist,
                        "exact_mean": mean.exact, "exact_max": mx.exact,
                        "bias_mean": mean.bias, "bias_max": mx.bias,
                        "se_mean": mean.se, "se_max": mx.se})
    return out


def actual_table(study: Any) -> list[str]:
    """The thesis's "actual" procedure (Yule-Walker from 300 strides) beside the exact values.

    Parameters
    ----------
    study : WalkerStudy
        The estimator study.

    Returns
    -------
    list of str
        Markdown lines.
    """
    from symgait.walkers.printed import ACTUAL, ACTUAL_STRIDES

    lines = [f"| walker | stat | exact | {ACTUAL_STRIDES}-stride yw: mean of the estimates | SD of "
             "one estimate | bias (SE) | estimates |", "|---|---|---|---|---|---|---|"]
    for model in WALKERS:
        for stat in ("mean", "max"):
            c = study.cell(model, "normal", "yw", ACTUAL_STRIDES, stat)
            lines.append(f"| {model} | {stat} | {c.exact:.4f} | {c.mean:.4f} | {c.sd:.4f} | "
                         f"{c.bias:+.4f} ({c.bias / c.se:+.1f} SE) | {c.reps} |")
    lines.append(f"| thesis (its five-link) | mean, max | not given | {ACTUAL['mean']}, "
                 f"{ACTUAL['max']} ('actual') | not given | not given | 1 run |")
    return lines + [""]


def thesis_section(outdir: Path, full: bool) -> list[str]:  # long: one report section, in order
    """Seed 000 ch. 3.2.3 and 4.2 on our walkers: Figure 24, the 'actual' multipliers,
    Tables 7-9 beside ours, Figures 25-36 and 40-41 (writes the PNGs into ``outdir``).

    Parameters
    ----------
    outdir : pathlib.Path
        Existing report folder.
    full : bool
        Full-report study sizes.

    Returns
    -------
    list of str
        Markdown lines.
    """
    from symgait.walkers.estimator_study import HIGH_NOISE_FACTOR, linear_spectrum, study
    from symgait.walkers.figures import estimator_figure, fivelink_sketch, noise_level_figure
    from symgait.walkers.printed import UNSTATED
    from symgait.walkers.truth import bias_table

    s = study(full)
    z = s.sizes
    fivelink_sketch(outdir / "walkers_fig24.png")
    lam = linear_spectrum()
    lines = ["### Seed 000, ch. 3.2.3 and 4.2: the walking model (Tables 7-9, Figures 24-36, "
             "40-41)", "",
             "The thesis estimates the multipliers of its five-link biped from noisy strides "
             "and tabulates the bias against 'actual' multipliers from a 300-stride run.  The "
             "same design on our walkers, against their exact multipliers (AD Jacobian): "
             f"{z.reps} series (five-link: {z.reps_fivelink}) of 100 strides per noise "
             f"distribution, the first {z.reps_300} normal ones run on to 300 strides; noise "
             "SD per component and stride " + ", ".join(f"{v:g} ({k})" for k, v in
                                                           s.noise.items())
             + "; the unknown fixed point estimated by the mean (as from data).  What the "
             "thesis does not state, so that its numbers cannot be reproduced:", ""]
    lines += [f"- {what}: {why}" for what, why in UNSTATED]
    lines += ["", "![Figure 24](walkers_fig24.png)", "",
              "#### The 'actual' multipliers: a 300-stride estimate is not the truth", ""]
    lines += actual_table(s)
    lines += ["#### Tables 7-9 beside ours", "",
              "Ours on the five-link biped (10-D like the thesis's; its M = 10 column cannot be "
              "computed: a least-squares fit of a 10-D state needs at least 12 strides) and on "
              f"the linear map with the printed 'actual' multipliers ({z.reps_linear} series; "
              "|lambda| = " + ", ".join(f"{v:.4f}" for v in lam) + ", orthogonal "
              "eigenvectors, isotropic noise: one spectrum with the printed mean and maximum).",
              ""]
    for t in (7, 8, 9):
        lines += thesis_table(s, t)
    lines += ["#### The other walkers (same layout)", ""]
    for model in ("simplest", "compass"):
        for dist in ("normal", "uniform", "lognormal"):
            lines += [bias_table(bias_rows(s, model, dist), dist, f"**{model}**"), ""]
    lines += ["#### Figures 25-36: the multipliers against M", ""]
    for (stat, dist), numbers in figure_pairs():
        name = figure_file(numbers)
        estimator_figure(s, stat, dist, numbers, outdir / name)
        lines += [f"![Figures {' and '.join(map(str, numbers))}]({name})", ""]
    noise_level_figure(s, outdir / "walkers_fig40_41.png")
    lines += ["#### Figures 40-41: the higher noise level (section 4.2)", "",
              f"Five-link biped, normal noise at SD x {HIGH_NOISE_FACTOR:.4f} (variance "
              f"doubled, as the linear maps' 2 -> 4), the first {z.reps_high} series' draws.  "
              "The claims' verdicts are in the coverage table (checks "
              "`walkers.fivelink.claim_*`).", "", "![Figures 40-41](walkers_fig40_41.png)", ""]
    return lines
