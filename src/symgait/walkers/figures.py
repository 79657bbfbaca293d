"""Figures of the walkers: one stride of each gait, multipliers against the slope.

Examples
--------
>>> import tempfile, pathlib
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> gait_figure(d / "gait.png").name
'gait.png'
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from symgait.io import pyplot, save_figure

#: The walkers, in the order of the figures and tables.
WALKERS = ("simplest", "compass", "fivelink")


def gait_figure(path: Path) -> Path:
    """Angles and angular velocities over one stride of each walker (five-link: angles)."""
    from symgait.walkers.poincare import find_gait, parameter_vector, stride_map

    plt = pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(14, 3.6))
    for ax, model in zip(axes, WALKERS, strict=True):
        g = find_gait(model)
        sm = stride_map(model)
        t, xs = sm.trajectory(g.fixed_point, parameter_vector(sm.info, g.params), g.period)
        nq = len(g.state) // 2
        shown = range(nq) if model == "fivelink" else range(len(g.state))
        for k in shown:
            ax.plot(t, xs[:, k], label=g.state[k], ls="-" if k < nq else "--")
        ax.set_xlabel("time" + (" [sqrt(l/g)]" if model == "simplest" else " [s]"))
        ax.set_title(f"{model}: one stride, gamma = {g.params['gamma']:.4g}, "
                     f"max|lambda| = {g.spectral_radius:.3f}", fontsize=9)
        ax.axhline(0, color="0.7", lw=0.5)
        ax.legend(fontsize=7)
    return save_figure(fig, path)


#: Slope ranges of the multiplier figure; the five-link family is followed both ways
#: from its design slope 0 (downhill to the end of the family, uphill to the fold).
SLOPES = {"simplest": ((0.001, 0.0165),), "compass": ((0.01, 0.09),),
          "fivelink": ((0.0, 0.01), (0.0, -0.05))}


def multipliers_figure(path: Path, n: int = 24) -> Path:
    """Multiplier moduli of the period-one gait against the slope, each walker.

    A red line marks a loss of stability (period doubling or fold), a grey one
    where a family ends with the gait still stable.
    """
    from symgait.walkers.continuation import continue_gait, family_end, stability_boundary

    plt = pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(14, 3.6))
    for ax, model in zip(axes, WALKERS, strict=True):
        gam: list[float] = []
        mods: list[list[float]] = []
        for lo, hi in SLOPES[model]:
            guess = _simplest_guess(lo) if model == "simplest" else None
            grid = np.linspace(lo, hi, n)
            fam = continue_gait(model, grid, guess=guess)
            gam += fam.gamma
            mods += [sorted(np.abs(m), reverse=True) for m in fam.multipliers]
            try:
                loss = stability_boundary(model, lo, hi, guess, steps=8, tol=1e-6)
                ax.axvline(loss.gamma, color="r", ls=":",
                           label=f"{loss.kind} at {loss.gamma:.5f}")
            except Exception:  # noqa: BLE001 - no loss of stability in range: no marker
                if fam.stopped and fam.gamma:
                    from symgait.walkers.continuation import strike_rate
                    from symgait.walkers.poincare import find_gait

                    end = family_end(model, fam.gamma[-1], float(grid[len(fam.gamma)]),
                                     fam.fixed_points[-1], tol=1e-5,
                                     reference_rate=strike_rate(model, find_gait(
                                         model, {"gamma": lo}, guess)))
                    ax.axvline(end.gamma, color="0.5", ls=":",
                               label=f"family ends ({end.kind}) at {end.gamma:.5f}")
        order = np.argsort(gam)
        arr = np.array(mods)[order]
        for k in range(min(arr.shape[1], 3)):
            ax.plot(np.array(gam)[order], arr[:, k], "o-", ms=3, label=f"|lambda_{k + 1}|")
        ax.axhline(1, color="k", lw=0.8)
        ax.set_xlabel("slope gamma [rad]" + (" (< 0: uphill)" if model == "fivelink" else ""))
        ax.set_title(f"{model}: multipliers of the period-one gait", fontsize=9)
        ax.legend(fontsize=7)
    return save_figure(fig, path)


def basin_figure(result: Any, path: Path, *, argument: str = "out",
                 make_parents: bool = True) -> Path:
    """The basin in its section plane, coloured by strides to converge (Schwab and Wisse 2001).

    Points that fail are white (not converged within the limit: light grey);
    the gait's fixed point is marked.  A grid is drawn as an image, given
    points as a scatter.  Written by :func:`symgait.io.save_figure`
    (``argument`` names the path in errors).
    """
    plt = pyplot()
    r = result
    fig, ax = plt.subplots(figsize=(6.4, 5.0))
    conv = np.where(r.recoverable, r.strides, np.nan).astype(float)
    vmax = max(1.0, float(np.nanmax(conv))) if r.recoverable.any() else 1.0
    if r.grid is not None:
        n = r.grid
        lo1, hi1, lo2, hi2 = r.span
        extent = (lo1, hi1, lo2, hi2)
        undecided = (r.outcome == 4).reshape(n, n)
        ax.imshow(np.where(undecided, 1.0, np.nan), origin="lower", extent=extent,
                  aspect="auto", cmap="Greys", vmin=0, vmax=4, interpolation="nearest")
        im = ax.imshow(conv.reshape(n, n), origin="lower", extent=extent, aspect="auto",
                       cmap="viridis", vmin=0, vmax=vmax, interpolation="nearest")
    else:
        ok = r.recoverable
        ax.scatter(r.points[~ok, 0], r.points[~ok, 1], s=4, c="0.85", label="fails")
        im = ax.scatter(r.points[ok, 0], r.points[ok, 1], s=6, c=conv[ok], cmap="viridis",
                        vmin=0, vmax=vmax)
    fig.colorbar(im, ax=ax, label="strides to reach the gait")
    c1, c2 = r.columns[0], r.columns[1]
    ax.plot(r.fixed_point[r.state.index(c1)], r.fixed_point[r.state.index(c2)], "o", ms=8,
            mfc="none", mec="r", mew=1.5, label="fixed point")
    ax.set_xlabel(c1)
    ax.set_ylabel(c2)
    frac = "" if r.area_fraction is None else f", area fraction {r.area_fraction:.4f}"
    ax.set_title(f"{r.model}: basin of the period-one gait, gamma = {r.params['gamma']:.4g}"
                 f"\n({len(r.recoverable)} states, {r.strides_limit} strides, tol {r.tol:g}"
                 f"{frac})", fontsize=9)
    ax.legend(fontsize=7, loc="best")
    return save_figure(fig, path, argument=argument, make_parents=make_parents)


def _simplest_guess(gamma: float) -> list[float]:
    """Continue the published gait from gamma = 0.009 down to ``gamma``."""
    from symgait.walkers.continuation import continue_gait

    fam = continue_gait("simplest", np.linspace(0.009, gamma, 8))
    return fam.fixed_points[-1].tolist()


#: Report: replications of the estimator study and basin grid side (quick, full).
REPORT_REPS = (200, 500)
REPORT_GRID = (160, 500)
#: The passive walkers (a basin figure each in the report) and the report's grid spans
#: (the simplest walker's basin is a thin strip: its part around the gait, as Schwab and
#: Wisse show it; the whole strip is in the default span of ``symgait walker basin``).
PASSIVE = ("simplest", "compass")
REPORT_SPAN = {"simplest": (0.15, 0.35, -0.35, -0.15), "compass": None}


def report_markdown(outdir: Path, full: bool) -> str:
    """The walkers' section of the reproduction report (writes its PNGs into ``outdir``)."""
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
    lines += estimator_tables(reps=REPORT_REPS[full])
    return "\n".join(lines)


def basin_section(outdir: Path, grid: int) -> list[str]:
    """Basins of the passive walkers on ``grid x grid`` states (figures ``walkers_basin_*.png``)."""
    from symgait.walkers.basins import basin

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


#: Numbers of strides of the estimator tables.  The five-link state is 10-D: a VAR(1)
#: fit needs more than 11 strides, so its columns start at 20 (seed 000 stops at 100; its
#: "actual" multipliers came from 300 strides).
STRIDES = {"simplest": (10, 20, 30, 50, 70, 100), "compass": (10, 20, 30, 50, 70, 100),
           "fivelink": (20, 30, 50, 70, 100)}


def estimator_tables(reps: int = 40, strides: dict[str, tuple[int, ...]] | None = None
                     ) -> list[str]:
    """Seed 000 Tables 7-9 on the walkers: estimator bias against the exact multipliers."""
    from symgait.walkers.truth import DEFAULT_NOISE, bias_table, estimator_bias

    strides = STRIDES if strides is None else strides
    noise = ", ".join(f"{DEFAULT_NOISE[m]:g} {m}" for m in WALKERS)
    lines = ["### Estimators against the exact multipliers (seed 000, Tables 7-9)", "",
             f"{reps} replications of {max(STRIDES['compass'])} "
             f"noisy strides per walker and distribution (noise SD {noise}, injected after "
             "every heel strike); bias of the mean and of the maximum multiplier modulus.  "
             "The mean modulus includes the exactly-zero multipliers (and the five-link "
             "biped's eight near-zero ones), whose estimated moduli are biased by "
             "O(1/sqrt(M)) (see `symgait.walkers.truth`).", ""]
    for model in WALKERS:
        for dist in ("normal", "uniform", "lognormal"):
            rows = estimator_bias(model, strides[model], dist=dist, reps=reps, seed=100)
            lines += [bias_table(rows, dist, f"**{model}**"), ""]
    return lines
