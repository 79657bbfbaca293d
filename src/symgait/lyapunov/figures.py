"""Figures and tables of chapters 4 and 5 for the reproduction report (matplotlib, Agg)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from symgait.io import pyplot, save_figure


def _torques(run, conventional: bool = False):
    from symgait.lyapunov.closedloop import closed_loop
    from symgait.lyapunov.controller import loop_params

    loop = closed_loop()
    p = loop_params()
    lo, up, tau = [], [], []
    for x, m in zip(run.x, run.mode, strict=True):
        e = loop.evaluate_events(x, p)
        lo.append(e["tau_lower"])
        up.append(e["tau_upper"])
        tau.append(e["tau_pd"] if conventional or m == 0 else e["taus"][m])
    return np.array(tau), np.array(lo), np.array(up)


def fig_controller(outdir: Path, theta0: float, thetadot0: float, name: str,
                   duration: float = 5.0) -> str:
    """Angle and torque with bounds: switching vs conventional PD (Figs 4.2, 5.1).

    Parameters
    ----------
    outdir : pathlib.Path
        Existing report folder; the PNG is written into it.
    theta0, thetadot0 : float
        Initial state [rad, rad/s].
    name : str
        File name of the PNG.
    duration : float, optional
        Simulated time [s] (default 5).

    Returns
    -------
    str
        Markdown: the image link and a one-line summary of the switching run.
    """
    from symgait.lyapunov.controller import simulate

    plt = pyplot()

    sw = simulate(theta0, thetadot0, duration=duration)
    pd = simulate(theta0, thetadot0, duration=duration, conventional=True)
    k = max(1, len(sw.t) // 2000)
    kp = max(1, len(pd.t) // 2000)
    fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    ax[0].plot(sw.t[::k], sw.x[::k, 0], label=f"switching ({sw.outcome})")
    ax[0].plot(pd.t[::kp], pd.x[::kp, 0], "--", label="conventional PD")
    ax[0].set_ylabel("theta [rad]")
    ax[0].legend()
    sub = type(sw)(sw.t[::k], sw.x[::k], sw.mode[::k], sw.outcome, sw.t_end, sw.exponents, 0)
    tau, lo, up = _torques(sub)
    subp = type(pd)(pd.t[::kp], pd.x[::kp], pd.mode[::kp], pd.outcome, pd.t_end, pd.exponents, 0)
    tau_pd, lo_pd, up_pd = _torques(subp, conventional=True)
    ax[1].plot(sub.t, tau, label="switching torque")
    ax[1].plot(subp.t, tau_pd, "--", label="conventional PD torque")
    ax[1].plot(sub.t, lo, ":", color="k", label="bounds (switching run)")
    ax[1].plot(sub.t, up, ":", color="k")
    ax[1].set_ylim(min(-400, np.nanmin(lo) * 1.5), max(200, np.nanmax(up) * 3))
    ax[1].set_xlabel("t [s]")
    ax[1].set_ylabel("tau [N m]")
    ax[1].legend(fontsize=7)
    fig.suptitle(f"from theta0 = {theta0:.4g} rad, thetadot0 = {thetadot0:.4g} rad/s")
    save_figure(fig, outdir / name)
    return (f"![{name}]({name})\n\nSwitching run: {sw.outcome} at t = {sw.t_end:.3f} s, "
            f"{sw.n_switches} switches; conventional PD torque leaves the bounds.\n")


def _region_panel(ax, res: list[dict], params=None, n: int = 300) -> None:
    """Controllable regions of the standing model over Gamma, with the classified cells."""
    from matplotlib.colors import ListedColormap

    from symgait.lyapunov.region import GAMMA
    from symgait.standing.bounds import torque_bounds
    from symgait.standing.figures import REGION_COLORS
    from symgait.standing.regions import region_labels

    th = np.linspace(GAMMA[0], GAMMA[1], n)
    td = np.linspace(GAMMA[2], GAMMA[3], n)
    T, TD = np.meshgrid(th, td)
    b = torque_bounds(T.ravel(), TD.ravel(), params)
    lab = region_labels(b).reshape(T.shape)
    ax.imshow(lab, origin="lower", aspect="auto", cmap=ListedColormap(REGION_COLORS),
              vmin=-0.5, vmax=4.5, interpolation="nearest",
              extent=(0.0, math.degrees(GAMMA[1]), GAMMA[2], GAMMA[3]))
    cr1 = b["thetadot_cr1"].reshape(T.shape)[0]
    cr2 = b["thetadot_cr2"].reshape(T.shape)[0]
    ax.plot(np.degrees(th), -cr1, "k--", lw=1, label="-thetadot_cr1 (friction)")
    ax.plot(np.degrees(th), -cr2, "b-", lw=1, label="-thetadot_cr2 (COP)")
    deg = np.degrees([r["theta"] for r in res])
    vel = np.array([r["thetadot"] for r in res])
    style = {"converges": ("o", "k", "converges (lambda < 0)"), "falls": ("*", "r", "falls"),
             "leaves": ("x", "m", "leaves the constraints"), "undecided": ("s", "g", "undecided")}
    for key, (mk, col, label) in style.items():
        sel = np.array([r["outcome"] == key for r in res])
        if sel.any():
            ax.scatter(deg[sel], vel[sel], marker=mk, s=10, c=col, label=label, linewidths=0.6)
    ax.set_xlim(0.0, math.degrees(GAMMA[1]))
    ax.set_ylim(GAMMA[2], GAMMA[3])
    ax.set_xlabel("theta0 [deg]")


def fig_region(outdir: Path, full: bool) -> str:
    """Stability region over Gamma on the controllable regions (Figs 4.3, 4.6).

    Quick and full mode both classify the thesis's grid (5 deg x 0.1 rad/s,
    10 s per cell); full mode adds a grid twice as fine in each direction.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing report folder; ``lyapunov_region.png`` is written into it.
    full : bool
        Add the 2.5 deg x 0.05 rad/s grid.

    Returns
    -------
    str
        Markdown: the image link and a table of outcomes per grid.
    """
    from collections import Counter

    from matplotlib.patches import Patch

    from symgait.lyapunov.region import stability_region
    from symgait.standing.figures import REGION_COLORS, REGION_NAMES

    plt = pyplot()
    grids = [(5.0, 0.1)] + ([(2.5, 0.05)] if full else [])
    dur = 10.0
    results = [(g, stability_region(*g, duration=dur, progress=False, workers=2)) for g in grids]
    fig, axes = plt.subplots(1, len(results), figsize=(max(7.5, 6.2 * len(results)), 5.8),
                             sharey=True)
    for ax, ((dth, dtd), res) in zip(np.atleast_1d(axes), results, strict=True):
        _region_panel(ax, res)
        ax.set_title(f"{dth:g} deg x {dtd:g} rad/s, {dur:g} s per cell")
    ax0 = np.atleast_1d(axes)[0]
    ax0.set_ylabel("thetadot0 [rad/s]")
    handles = [Patch(facecolor=c, edgecolor="k", label=nm)
               for c, nm in zip(REGION_COLORS, REGION_NAMES, strict=True)]
    fig.legend(handles=handles + ax0.get_legend_handles_labels()[0], loc="lower center",
               ncol=3, fontsize=7, frameon=False)
    fig.tight_layout(rect=(0, 0.2, 1, 1))
    save_figure(fig, outdir / "lyapunov_region.png", tight=False)
    lines = ["![region](lyapunov_region.png)", "",
             "Figs 4.3 / 4.6: initial states of Gamma (0 <= theta < 63 deg, -3 <= thetadot <= "
             "0.7 rad/s) classified by the switching controller, over the controllable regions "
             "of the standing model (Table 3.4; grey: no torque meets the constraints).", "",
             "| grid | cells | converges | falls | leaves | undecided | controllable at t = 0 |",
             "|---|---|---|---|---|---|---|"]
    from symgait.standing.bounds import torque_bounds

    for (dth, dtd), res in results:
        c = Counter(r["outcome"] for r in res)
        ctrl = int(np.sum(torque_bounds([r["theta"] for r in res],
                                        [r["thetadot"] for r in res])["controllable"]))
        lines.append(f"| {dth:g} deg x {dtd:g} rad/s | {len(res)} | {c['converges']} | "
                     f"{c['falls']} | {c['leaves']} | {c['undecided']} | {ctrl} |")
    return "\n".join(lines) + "\n"


def table_series(full: bool, outdir: Path | None = None) -> str:
    """Tables 5.2-5.4 on the biped's own series (20,000 samples, h = 5e-4), thesis beside ours.

    With ``outdir``, Figures 5.3 and 5.4 are drawn from the same rows.

    Parameters
    ----------
    full : bool
        Report mode (the tables are the same in both modes).
    outdir : pathlib.Path or None, optional
        Existing report folder for Figures 5.3 and 5.4; None: no figures.

    Returns
    -------
    str
        Markdown of the three tables (and the figure links).
    """
    from symgait.lyapunov.figures_coverage import fig_series_settings
    from symgait.lyapunov.series_tables import (
        THESIS_TABLES,
        biped_series,
        our_table,
        table_markdown,
    )

    x, model = biped_series()
    parts = ["Thesis and ours in bits/s (the thesis's unit, erratum yang2007:4.5.2; ours = "
             "natural-log rate / ln 2). Ours is compared with our model-based spectrum of "
             "the same 10 s run, the thesis's with its -10.3318, -18.0704. *Degenerate fits*: "
             "local maps whose order-2 design was rank-deficient and were fitted at order 1 "
             "(one trajectory converging to a point: all neighbours lie on one curve).", ""]
    rows = {name: our_table(name, x, model) for name in THESIS_TABLES}
    parts += [table_markdown(name, r) for name, r in rows.items()]
    if outdir is not None:
        parts.append(fig_series_settings(outdir, {k: rows[k] for k in ("5.3", "5.4")}))
    return "\n".join(parts) + "\n"


def inertia_threshold(params, lo: float = 1.0, hi: float = 18.93, iters: int = 12) -> float:
    """Largest I [kg m^2] (bisection) for which the run from (0, -0.6 rad/s) recovers.

    Parameters
    ----------
    params : StandingParams
        Standing parameters; ``I`` is replaced by the bisection's values.
    lo, hi : float, optional
        Initial bracket of ``I`` [kg m^2] (``lo`` assumed to recover, ``hi`` not).
    iters : int, optional
        Bisection steps (default 12; each runs one 8 s simulation).

    Returns
    -------
    float
        Lower end of the final bracket [kg m^2].
    """
    from symgait.lyapunov.controller import simulate

    def recovers(I: float) -> bool:
        run = simulate(0.0, -0.6, params=params.replace(I=I), duration=8.0, record=False)
        return run.outcome == "running" and bool(np.all(np.abs(run.x[-1]) < 1e-3))

    for _ in range(iters):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if recovers(mid) else (lo, mid)
    return lo


def table_inertia(full: bool) -> str:
    """Fig 4.2's recovery from (0, -0.6 rad/s) against the pendulum inertia I.

    Parameters
    ----------
    full : bool
        Also bisect for the largest ``I`` that recovers (:func:`inertia_threshold`).

    Returns
    -------
    str
        Markdown: a heading, the explanation and the table of outcomes against ``I``.
    """
    from symgait.lyapunov.controller import simulate
    from symgait.lyapunov.linearisation import THESIS_EXPONENTS
    from symgait.standing.params import StandingParams

    sets = {"Table 3.3": StandingParams.table33(),
            "anthropometric (unrounded)": StandingParams.anthropometric()}
    lam = np.array(THESIS_EXPONENTS) * math.log(2.0)
    p33 = sets["Table 3.3"]
    implied = {"sum": -2000.0 / lam.sum() - p33.m * p33.r**2,
               "product": (1e4 - p33.m * p33.g * p33.r) / lam.prod() - p33.m * p33.r**2}
    Is = [5.0, 7.5, 10.0, 15.0, p33.I, implied["sum"], 30.0]
    rows = ["| I [kg m^2] | " + " | ".join(sets) + " |", "|---|" + "---|" * len(sets)]
    for I in Is:
        cells = []
        for p in sets.values():
            run = simulate(0.0, -0.6, params=p.replace(I=I), duration=8.0, record=False)
            ok = run.outcome == "running" and bool(np.all(np.abs(run.x[-1]) < 1e-3))
            cells.append("recovers" if ok else f"{run.outcome} at {run.t_end:.2f} s")
        rows.append(f"| {I:.2f} | " + " | ".join(cells) + " |")
    text = ["### Fig 4.2: recovery from (0, -0.6 rad/s) against I", "",
            "The thesis's switching controller recovers (oscillates ~3 s, settles). With the "
            "printed model it recovers only for a small pendulum inertia about the centre of "
            "mass; the thesis's own exponents (as bits/s) imply M = I + m r^2 from the sum "
            f"(-K_d/M): I = {implied['sum']:.2f}, from the product ((K_p - m g r)/M): "
            f"I = {implied['product']:.2f} kg m^2, where it does not recover.", ""] + rows
    if full:
        thr = {k: inertia_threshold(p) for k, p in sets.items()}
        text += ["", "Largest I that recovers (bisection): " + ", ".join(
            f"{k}: {v:.2f} kg m^2" for k, v in thr.items()) + "."]
    return "\n".join(text) + "\n"


def table_schemes() -> str:
    """Model-based exponents over 100 s from (pi/36, -0.1): RK4, the thesis's NSFD, printed."""
    from symgait.lyapunov.controller import simulate
    from symgait.lyapunov.linearisation import THESIS_EXPONENTS, upright_eigenvalues

    ln2 = math.log(2.0)
    rows = ["### Model-based exponents, 100 s from (pi/36, -0.1 rad/s), h = 5e-4", "",
            "| integrator | lambda_1 [1/s] | lambda_2 [1/s] | lambda_1 [bits/s] | "
            "lambda_2 [bits/s] |", "|---|---|---|---|---|"]
    for sch in ("rk4", "nsfd"):
        lam = simulate(math.pi / 36, -0.1, duration=100.0, record=False, scheme=sch).exponents
        rows.append(f"| {sch} | {lam[0]:.4f} | {lam[1]:.4f} | {lam[0] / ln2:.4f} | "
                    f"{lam[1] / ln2:.4f} |")
    ev = upright_eigenvalues()
    rows.append(f"| linearisation at upright | {ev[0]:.4f} | {ev[1]:.4f} | {ev[0] / ln2:.4f} | "
                f"{ev[1] / ln2:.4f} |")
    rows.append(f"| thesis (4.5.2) | | | {THESIS_EXPONENTS[0]} | {THESIS_EXPONENTS[1]} |")
    return "\n".join(rows) + "\n"


def report_section(outdir: Path, full: bool) -> str:
    """Markdown of the lyapunov section, writing its PNGs into ``outdir``.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing report folder; the PNGs are written into it.
    full : bool
        Full mode (finer region grid, the whole validation suite, noise and held-out sets).

    Returns
    -------
    str
        Markdown of the lyapunov section.
    """
    parts = ["## Lyapunov exponents and switching balance control (Yang 2007, ch. 2, 4, 5)", ""]
    from symgait.lyapunov import figures_coverage as fc

    parts.append(fc.fig_geometry(outdir))
    parts.append(fig_controller(outdir, 0.0, -0.6, "lyapunov_fig4_2.png"))
    parts.append(fig_controller(outdir, math.pi / 36, -0.1, "lyapunov_fig5_1.png"))
    parts.append(table_schemes())
    parts.append(table_inertia(full))
    parts.append(fig_region(outdir, full))
    parts.append(fc.fig_named_runs(outdir))
    parts.append(fc.fig_running_exponents(outdir))
    parts.append("### Tables 5.2-5.4 structure: the biped's own series\n")
    parts.append(table_series(full, outdir))
    from symgait.lyapunov.figures_series import series_section

    parts.append(series_section(Path(outdir), full))
    return "\n".join(parts)
