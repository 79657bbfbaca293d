"""Figures 3.1-3.6 of Corvino (2024) regenerated, and the report section.

All trajectories use the numeric maps (:mod:`symgait.walking.maps`) at the
thesis's parameters (omega = 4.952 1/s, T = 0.5 s, step width 0.1 m and
length 0.5 m, b_z = 0.0078 m, w_max = 0.8 m); basins overlay the
brute-force grid (referee A) with the closed-form boundaries.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np

from symgait.io import pyplot, save_figure
from symgait.walking.params import K_STABLE, K_UNSTABLE, STEP_LENGTH, STEP_WIDTH, WalkingParams


def fig_3_1(outdir: Path) -> tuple[str, dict]:
    """Constant step: from the fixed point (3.1), to machine precision, the walk diverges.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing folder the PNG files are written into.

    Returns
    -------
    name : str
        File name written (``walking_fig3_1.png``).
    stats : dict
        ``steps_to_5cm``: the first step at which some state component is
        more than 0.05 (m or m/s) off the fixed point (None if none within
        15 steps).
    """
    from symgait.walking.maps import inertial_path, step_map

    plt = pyplot()
    p = WalkingParams()
    m = step_map("constant", p, L_step=STEP_LENGTH, W_step=STEP_WIDTH)
    xs = m.fixed_point()
    path = inertial_path(m, p.omega, xs, 15)
    traj, _ = m.simulate(xs, 15)
    dev = np.max(np.abs(traj - xs), axis=1)
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    ax[0].plot(path["X"], path["Z"], lw=1.2, label="COM")
    ax[0].plot(path["copx"], path["copz"], "k^", ms=4, label="feet (COP)")
    ax[0].set(xlabel="x (forward) [m]", ylabel="z (lateral) [m]",
              title="Fig 3.1: constant step from the fixed point")
    ax[0].legend(fontsize=8)
    ax[1].semilogy(np.arange(16), np.maximum(dev, 1e-18), "o-")
    ax[1].semilogy(np.arange(16), dev[1] * np.exp(p.omega * p.T * (np.arange(16) - 1)), "--",
                   label=r"$\propto e^{\omega T n}$")
    ax[1].set(xlabel="step n", ylabel="max |x_n - x*|", title="distance from the fixed point")
    ax[1].legend(fontsize=8)
    n13 = int(np.argmax(dev > 0.05)) if np.any(dev > 0.05) else None
    return save_figure(fig, outdir / "walking_fig3_1.png").name, {"steps_to_5cm": n13}


def _bundle(ax: Any, ctrl: str, p: WalkingParams, x0s: list, steps: int, title: str) -> None:
    from symgait.walking.maps import inertial_path, step_map

    m = step_map(ctrl, p)
    for x0 in x0s:
        path = inertial_path(m, p.omega, x0, steps)
        ax.plot(path["X"], path["Z"], lw=0.8)
    ax.set(xlabel="x (forward) [m]", ylabel="z (lateral) [m]", title=title)


def fig_3_2(outdir: Path) -> list[str]:
    """Offset controller: (a) a bundle converging, (b) an extreme start (backward crossover).

    Parameters
    ----------
    outdir : pathlib.Path
        Existing folder the PNG files are written into.

    Returns
    -------
    list of str
        The file names written (``walking_fig3_2a.png``, ``walking_fig3_2b.png``).
    """
    from symgait.walking.maps import step_map

    plt = pyplot()
    p = WalkingParams(b_z=STEP_WIDTH / (WalkingParams().E + 1))
    fp = step_map("offset", p).fixed_point()
    rng = np.random.default_rng(0)
    x0s = [fp + rng.normal(size=4) * [0.03, 0.15, 0.02, 0.1] for _ in range(12)]
    names = []
    fig, ax = plt.subplots(figsize=(6, 3.6))
    _bundle(ax, "offset", p, x0s, 12, "Fig 3.2a: constant offset, bundle around (3.5)")
    names.append(save_figure(fig, outdir / "walking_fig3_2a.png").name)
    fig, ax = plt.subplots(figsize=(6, 3.6))
    _bundle(ax, "offset", p, [fp + np.array([0.0, -1.0, 0.0, 0.4])], 10,
            "Fig 3.2b: extreme start (stable, not viable)")
    names.append(save_figure(fig, outdir / "walking_fig3_2b.png").name)
    return names


def fig_3_3(outdir: Path) -> list[str]:
    """Positional controller, sagittal offset: (a) k = 0.101 stable, (b) k = 0.193 unstable.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing folder the PNG files are written into.

    Returns
    -------
    list of str
        The file names written (``walking_fig3_3a.png``, ``walking_fig3_3b.png``).
    """
    from symgait.walking.maps import step_map

    plt = pyplot()
    names = []
    rng = np.random.default_rng(1)
    for tag, k, steps in (("a", K_STABLE, 12), ("b", K_UNSTABLE, 30)):
        p = WalkingParams(k=k)
        # both bundles start around the stable gait (k = 0.101): the unstable fixed point
        # has a negative (crossover) width
        fp = step_map("positional_xz", WalkingParams(k=K_STABLE)).fixed_point()
        x0s = [fp + rng.normal(size=5) * [0.02, 0.1, 0.01, 0.05, 0.02] for _ in range(10)]
        fig, ax = plt.subplots(figsize=(6, 3.6))
        _bundle(ax, "positional_xz", p, x0s, steps,
                f"Fig 3.3{tag}: positional control, k = {k} "
                f"({'stable' if tag == 'a' else 'unstable'})")
        names.append(save_figure(fig, outdir / f"walking_fig3_3{tag}.png").name)
    return names


def fig_3_4(outdir: Path) -> str:
    """Eigenvalues of the positional map vs omega T: analytic lines, numeric dots.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing folder the PNG files are written into.

    Returns
    -------
    str
        The file name written (``walking_fig3_4.png``).
    """
    from symgait.walking.maps import step_map

    plt = pyplot()
    wt = np.linspace(0.05, 4.0, 200)
    wt_num = np.linspace(0.1, 4.0, 25)
    fig, ax = plt.subplots(figsize=(6.5, 4))
    ax.plot(wt, -np.exp(-wt), color="tab:pink", label=r"$-e^{-\omega T}$")
    for k in (0.05, 0.1, 0.2, 0.5, 1.0):
        line, = ax.plot(wt, k * (np.exp(wt) - 1) - 1, label=f"k = {k}")
        num = [np.sort(step_map("positional", WalkingParams(T=v / 4.952, k=k)).eigenvalues().real)
               for v in wt_num]
        lam3 = [e[np.argmin(np.abs(e - (k * (np.exp(v) - 1) - 1)))] for e, v in zip(num, wt_num,
                                                                                  strict=True)]
        ax.plot(wt_num, lam3, ".", color=line.get_color())
    ax.axhline(1, color="k", lw=0.6, ls="--")
    ax.axhline(-1, color="k", lw=0.6, ls="--")
    ax.set(ylim=(-1.5, 1.5), xlabel=r"$\omega T$", ylabel=r"$\lambda$",
           title="Fig 3.4: eigenvalues, analytic (lines) and numeric (dots)")
    ax.legend(fontsize=7, ncol=2)
    return save_figure(fig, outdir / "walking_fig3_4.png").name


def fig_basin(outdir: Path, controller: str, p: WalkingParams, n: int) -> tuple[str, dict]:
    """Figs 3.5 / 3.6: brute-force viable grid with the closed-form boundaries.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing folder the PNG files are written into.
    controller : {"offset", "positional"}
        Fig 3.5 (offset, the (z, zdot) plane) or Fig 3.6 (positional, the
        (z_c, z + zdot/omega) slice at z = 0).
    p : WalkingParams
        The parameters.
    n : int
        Grid points per axis of the brute-force grid (``n * n`` simulations).

    Returns
    -------
    name : str
        The file name written.
    stats : dict
        ``points``, ``viable``, ``closed_form``, ``mismatches``,
        ``unexplained`` of :func:`symgait.walking.viability.compare_grid`.
    """
    from symgait.walking.basins import basin
    from symgait.walking.viability import compare_grid

    plt = pyplot()
    r = compare_grid(controller, p, n=n)
    ax0, ax1 = r["axes"]["x"], r["axes"]["y"]
    fig, ax = plt.subplots(figsize=(6, 4.4))
    ax.imshow(r["numeric"], origin="lower", aspect="auto", cmap="Greens", alpha=0.6,
              extent=(ax0[0], ax0[-1], ax1[0], ax1[-1]))
    b = basin(controller, p)
    xs = np.linspace(ax0[0], ax0[-1], 200)
    for q in b["inequalities"]:
        for v in (q["lower"], q["upper"]):
            if controller == "offset":  # z + zdot/omega = v  ->  zdot = omega (v - z)
                ax.plot(xs, p.omega * (v - xs), "k-", lw=1)
            else:  # s - F z_c = v
                ax.plot(xs, v - q["a"][2] * xs, "k-", lw=1)
    ax.set(xlim=(ax0[0], ax0[-1]), ylim=(ax1[0], ax1[-1]))
    if controller == "offset":
        ax.set(xlabel="z [m]", ylabel="zdot [m/s]", title="Fig 3.5: offset basin (green: "
               "simulated, lines: closed form)")
    else:
        ax.set(xlabel="z_c [m]", ylabel="z + zdot/omega [m]",
               title=f"Fig 3.6: positional basin, k = {p.k:g} (z = 0 slice)")
    fname = f"walking_fig{'3_5' if controller == 'offset' else '3_6'}.png"
    name = save_figure(fig, outdir / fname).name
    stats = {k: r[k] for k in ("points", "viable", "closed_form", "mismatches", "unexplained")}
    return name, stats


def report_section(outdir: Path, full: bool) -> str:
    """Write the figures into ``outdir`` and return the Markdown section.

    Parameters
    ----------
    outdir : pathlib.Path
        Folder the figures are written into (created if missing).
    full : bool
        Finer brute-force grids (1000 instead of 500 points per axis).

    Returns
    -------
    str
        The Markdown section of the report.
    """
    from symgait.walking.admissible import positional_admissible
    from symgait.walking.basins import basin
    from symgait.walking.figures_extensions import section as extensions_section
    from symgait.walking.sketches import sketches

    t0 = time.perf_counter()
    outdir.mkdir(parents=True, exist_ok=True)
    n = 1000 if full else 500
    sk = sketches(outdir)
    f31, s31 = fig_3_1(outdir)
    f32 = fig_3_2(outdir)
    f33 = fig_3_3(outdir)
    f34 = fig_3_4(outdir)
    f35, s35 = fig_basin(outdir, "offset", WalkingParams(), n)
    f36, s36 = fig_basin(outdir, "positional", WalkingParams(k=K_STABLE), n)
    e = WalkingParams().E
    lines = ["## Walking: Hof inverted-pendulum model (Corvino 2024)", "",
             "Thesis parameters: omega = 4.952 1/s (the thesis's \"Hz\"), T = 0.5 s, b_z = "
             "0.0078 m, w_max = 0.8 m, step width 0.1 m and length 0.5 m.", ""]
    for f in (*sk, f31, *f32, *f33, f34, f35, f36):
        lines.append(f"![{f}]({f})")
    lines += ["", f"- Fig 3.1: the walk started at the fixed point (3.1) is 5 cm off after "
              f"{s31['steps_to_5cm']} steps (thesis: about 13).",
              f"- Fig 3.5: {s35['points']} grid states, {s35['viable']} viable by simulation, "
              f"{s35['closed_form']} in the closed-form strip, {s35['mismatches']} mismatches.",
              f"- Fig 3.6: {s36['points']} grid states, {s36['viable']} viable, "
              f"{s36['closed_form']} closed form, {s36['mismatches']} mismatches.", "",
              "| controller | k | w_max | stable | D* | w* [m] | empty | steps (closed form) | "
              "steps (Gilbert-Tan) |", "|---|---|---|---|---|---|---|---|---|"]
    for k, wm in ((K_STABLE, 0.8), (0.05, 0.8), (0.05, 0.15), (1 / (e - 1), 0.8), (0.17, 1.3),
                  (K_UNSTABLE, 0.8)):
        p = WalkingParams(k=k, w_max=wm)
        b = basin("positional", p)
        ad = positional_admissible(p)
        ws = "-" if b["steady_width"] is None else f"{b['steady_width']:.4g}"
        lines.append(f"| positional | {k:.4g} | {wm:g} | {b['stable']} | "
                     f"{k * (e - 1) - 1:.3g} | {ws} | {b['empty']} | {b['steps']} | "
                     f"{ad.steps if b['stable'] else '-'} |")
    for wm in (0.8, 0.1):
        b = basin("offset", WalkingParams(w_max=wm))
        lines.append(f"| offset | - | {wm:g} | True | - | {b['steady_width']:.4g} | "
                     f"{b['empty']} | {b['steps']} | - |")
    lines += ["", *claims_markdown(), *extensions_section(outdir, full),
              f"(walking section: {time.perf_counter() - t0:.1f} s, grids {n} x {n})", ""]
    return "\n".join(lines)


def claims_markdown() -> list[str]:
    """The statements of Figs 3.1-3.6 and chapter 4 with their verdicts."""
    from symgait.walking.claims import CONTRADICTED, evaluate_claims
    from symgait.walking.printed import CLAIMS

    out = ["### Statements of the figures and of chapter 4", "",
           "| item | the thesis says | verdict | measured |", "|---|---|---|---|"]
    for label, (holds, detail) in evaluate_claims().items():
        verdict = "agrees" if holds else "**differs**" + (
            " (erratum)" if label in CONTRADICTED else "")
        out.append(f"| {label} | {CLAIMS[label]} | {verdict} | {detail} |")
    out.append("")
    return out
