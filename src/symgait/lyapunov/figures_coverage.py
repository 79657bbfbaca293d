"""Report figures of seed 001's Figures 2.1-2.3, 4.4, 4.5 and 5.2-5.4 (matplotlib, Agg).

Examples
--------
>>> import pathlib, tempfile
>>> out = pathlib.Path(tempfile.mkdtemp())
>>> fig_geometry(out).startswith("![")
True
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from symgait.io import pyplot, save_figure


def fig_geometry(outdir: Path) -> str:
    """Figures 2.1-2.3 redrawn: Gram-Schmidt of two vectors, the ellipse of a 2x2 matrix.

    Parameters
    ----------
    outdir : Path
        Where ``lyapunov_fig2.png`` goes.

    Returns
    -------
    str
        Markdown.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> "semi-axes" in fig_geometry(pathlib.Path(tempfile.mkdtemp()))
    True
    """
    from symgait.lyapunov.geometry import circle_image, gram_schmidt_2, singular_values_2x2

    plt = pyplot()
    fig, ax = plt.subplots(1, 3, figsize=(11, 3.8))
    dx1, dx2 = np.array([1.6, 0.5]), np.array([0.9, 1.3])
    v1, v2, u1, u2 = gram_schmidt_2(dx1, dx2)
    for vec, lab, st in ((dx1, "dx1 = v1", "k"), (dx2, "dx2", "k--"), (v2, "v2", "b"),
                         (u1, "u1", "r"), (u2, "u2", "r")):
        ax[0].annotate("", xy=vec, xytext=(0, 0), arrowprops={"arrowstyle": "->",
                                                              "color": st[0]})
        ax[0].text(*(vec * 1.05), lab, color=st[0], fontsize=8)
    ax[0].set_xlim(-0.5, 1.9)
    ax[0].set_ylim(-0.3, 1.6)
    ax[0].set_title("2.1: Gram-Schmidt (2.6)", fontsize=9)
    A = np.array([[1.2, 0.8], [-0.3, 0.7]])
    s = singular_values_2x2(A)
    U = np.linalg.svd(A)[0]
    t = np.linspace(0, 2 * math.pi, 400)
    pts, _ = circle_image(A, 400)
    ax[1].plot(np.cos(t), np.sin(t), "k:", label="unit circle")
    ax[1].plot(pts[:, 0], pts[:, 1], "b", label="A (unit circle)")
    ax[1].set_title("2.2: image of the unit circle", fontsize=9)
    ax[2].plot(pts[:, 0], pts[:, 1], "b")
    for k in range(2):
        ax[2].annotate("", xy=s[k] * U[:, k], xytext=(0, 0),
                       arrowprops={"arrowstyle": "->", "color": "r"})
        ax[2].text(*(s[k] * U[:, k] * 1.08), f"s{k + 1} = {s[k]:.3f}", fontsize=8)
    ax[2].set_title(f"2.3: semi-axes s1, s2; area {math.pi * s[0] * s[1]:.3f}", fontsize=9)
    for a in ax:
        a.set_aspect("equal")
        a.axhline(0, color="0.8", lw=0.5)
        a.axvline(0, color="0.8", lw=0.5)
    ax[1].legend(fontsize=7, loc="lower right")
    save_figure(fig, outdir / "lyapunov_fig2.png", dpi=100)
    return ("![fig2](lyapunov_fig2.png)\n\nFigs 2.1-2.3 redrawn: (2.6) orthogonalises dx1, dx2 "
            "into v1, v2 and normalises them into u1, u2 (the exponents use ||v_i||); the image "
            "of the unit circle under A is the ellipse whose semi-axes are the singular values "
            f"({s[0]:.4f}, {s[1]:.4f}) along the left singular vectors (checks "
            "lyapunov.fig2_*).\n")


def fig_named_runs(outdir: Path) -> str:
    """Figures 4.4 (S_1) and 4.5 (D_3): our runs, the base of support and the critical speed.

    Parameters
    ----------
    outdir : Path
        Where ``lyapunov_fig4_4.png`` and ``lyapunov_fig4_5.png`` go.

    Returns
    -------
    str
        Markdown.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> "S1" in fig_named_runs(pathlib.Path(tempfile.mkdtemp()))
    True
    """
    from symgait.lyapunov.checks_region import named_runs
    from symgait.lyapunov.controller import simulate
    from symgait.standing.bounds import torque_bounds
    from symgait.standing.params import StandingParams

    p = StandingParams.table33()
    runs = named_runs()
    plt = pyplot()
    s1 = runs["S1"]["criteria"]
    run = simulate(s1.theta0, s1.thetadot0, duration=10.0)
    fig, ax = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    ax[0].plot(run.t, np.degrees(run.x[:, 0]), label=f"ours: {run.outcome} at {run.t_end:.2f} s")
    for lim in (math.asin(p.a / p.r), -math.asin((p.L_f - p.a) / p.r)):
        ax[0].axhline(math.degrees(lim), color="k", ls=":", lw=1)
    ax[0].set_ylabel("theta [deg]")
    ax[0].set_title("dotted: centre of mass over the heel / the toe", fontsize=8)
    ax[0].legend(fontsize=8)
    ax[1].plot(run.t, run.x[:, 1])
    ax[1].axhline(0, color="k", ls="--", lw=1)
    ax[1].plot([1.0], [-0.08], "r*", label="printed: -0.08 rad/s at ~1 s")
    ax[1].set_ylabel("thetadot [rad/s]")
    ax[1].set_xlabel("t [s]")
    ax[1].legend(fontsize=8)
    fig.suptitle("Fig 4.4: S1 = (10 deg, -1.1 rad/s)")
    save_figure(fig, outdir / "lyapunov_fig4_4.png", dpi=100)
    d3 = runs["D3"]
    th = np.radians(np.linspace(0, 63, 300))
    b = torque_bounds(th, np.zeros_like(th))
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(np.degrees(th), -b["thetadot_cr1"], "k--", label="-thetadot_cr1 (friction)")
    ax.plot(np.degrees(th), -b["thetadot_cr2"], "b-", label="-thetadot_cr2 (COP)")
    ax.plot([50.0], [-2.6], "r*", ms=12, label="D3 (printed: stabilised)")
    ax.set_xlabel("theta [deg]")
    ax.set_ylabel("thetadot [rad/s]")
    ax.set_title("Fig 4.5: D3 is beyond the friction critical velocity at t = 0")
    ax.legend(fontsize=8)
    save_figure(fig, outdir / "lyapunov_fig4_5.png", dpi=100)
    return ("![fig4_4](lyapunov_fig4_4.png)\n\n![fig4_5](lyapunov_fig4_5.png)\n\n"
            f"Figs 4.4/4.5: S1 {s1.outcome} at {s1.t_end:.3f} s (COM over the foot at "
            f"{s1.t_over_support:.3f} s; thetadot(1 s) = {s1.thetadot_at_1s:.3f} rad/s, printed "
            f"-0.08); D3 starts beyond thetadot_cr1(50 deg) = {d3['cr1']:.4f} rad/s: "
            "infeasible at t = 0 (erratum yang2007:4.6.D3). Both agree with the SciPy "
            "referee (check lyapunov.fig4_*).\n")


def fig_running_exponents(outdir: Path) -> str:
    """Figure 5.2: model-based exponents averaged from t = 0, against the averaging time.

    Parameters
    ----------
    outdir : Path
        Where ``lyapunov_fig5_2.png`` goes.

    Returns
    -------
    str
        Markdown.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> "bits/s" in fig_running_exponents(pathlib.Path(tempfile.mkdtemp()))
    True
    """
    from symgait.lyapunov.balance_criteria import running_exponents
    from symgait.lyapunov.linearisation import THESIS_EXPONENTS

    times = np.geomspace(0.5, 100.0, 30)
    lam = running_exponents(math.pi / 36, -0.1, times) / math.log(2.0)
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4))
    for k in range(2):
        ax.semilogx(times, lam[:, k], "o-", ms=3, label=f"lambda_{k + 1} (ours)")
        ax.axhline(THESIS_EXPONENTS[k], ls=":", color=f"C{k}",
                   label=f"printed {THESIS_EXPONENTS[k]}")
    ax.set_xlabel("averaging time from t = 0 [s]")
    ax.set_ylabel("exponent [bits/s]")
    ax.set_title("Fig 5.2: model-based exponents from (pi/36, -0.1 rad/s)")
    ax.legend(fontsize=8)
    save_figure(fig, outdir / "lyapunov_fig5_2.png", dpi=100)
    return ("![fig5_2](lyapunov_fig5_2.png)\n\nFig 5.2: after 100 s ours "
            f"{lam[-1, 0]:.4f}, {lam[-1, 1]:.4f} bits/s; printed {THESIS_EXPONENTS[0]}, "
            f"{THESIS_EXPONENTS[1]} (check lyapunov.biped.thesis.*).\n")


def fig_series_settings(outdir: Path, tables: dict) -> str:
    """Figures 5.3 and 5.4: our spectra at every setting of Tables 5.3 and 5.4, printed beside.

    Parameters
    ----------
    outdir : Path
        Where ``lyapunov_fig5_3.png`` and ``lyapunov_fig5_4.png`` go.
    tables : dict
        ``{"5.3": rows, "5.4": rows}`` of :func:`symgait.lyapunov.series_tables.our_table`.

    Returns
    -------
    str
        Markdown.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> rows = [{"evolve": 400, "lag": 100, "all": [-7.0, -17.0], "thesis": [-7.7, -18.4],
    ...          "reference": [-8.3, -17.1]}]
    >>> fig_series_settings(pathlib.Path(tempfile.mkdtemp()), {"5.4": rows}).count("png")
    1
    """
    plt = pyplot()
    text = []
    for name, rows in tables.items():
        fig, ax = plt.subplots(figsize=(8, 4))
        x = np.arange(len(rows))
        spec = np.array([r["all"] for r in rows])
        for k in range(spec.shape[1]):
            ax.plot(x, spec[:, k], "os^Dv"[k % 5], ms=4, label=f"ours lambda_{k + 1}")
        th = np.array([r["thesis"] for r in rows])
        ax.plot(x, th[:, 0], "k+", label="printed (the table's two)")
        ax.plot(x, th[:, 1], "k+")
        for v in rows[0]["reference"]:
            ax.axhline(v, color="0.5", ls=":", lw=1)
        ax.set_xticks(x, [f"{r['evolve']}/{r['lag']}" for r in rows], rotation=90, fontsize=7)
        ax.set_xlabel("T_evol / T_lag [samples]")
        ax.set_ylabel("bits/s (dotted: our model-based)")
        ax.set_title(f"Fig {name}: Table {name}'s settings")
        ax.legend(fontsize=7, ncol=2)
        png = f"lyapunov_fig{name.replace('.', '_')}.png"
        save_figure(fig, outdir / png, dpi=100)
        text.append(f"![fig{name}]({png})")
        if spec.shape[1] > 2:
            text.append(_closest_pairs(rows))
    return "\n\n".join(text) + "\n\nFigs 5.3/5.4: every exponent of our spectra (5-D: three " \
        "of the five are spurious and change rank with the setting).\n"


def _closest_pairs(rows: list[dict]) -> str:
    """How often each pair of a wider spectrum is the one closest to the model (brute force)."""
    from collections import Counter

    from symgait.lyapunov.checks_tables import closest_pair

    pairs = Counter(closest_pair(np.array(r["all"]), np.array(r["reference"]))[0] for r in rows)
    cols = np.mean([np.mean(r["error"]) for r in rows])
    return (f"Closest pair to the model over the {len(rows)} settings: " + ", ".join(
        f"{p} {n}x" for p, n in pairs.most_common()) + f"; the printed choice (4, 5) "
        f"{pairs.get((4, 5), 0)}x (its mean error {cols:.0f} % on average).")
