"""Figs 1.1-2.2 of Corvino (2024): the model sketches, drawn from the model's own geometry.

Fig 1.1 (the compass walker on a ramp, after Garcia et al.) is a sketch of a model the
thesis does not analyse; Fig 1.2 (inverted pendulum over the centre of pressure) and
Fig 2.1 (the spherical pendulum of (2.1)-(2.2)) are drawn at a state of the pendulum;
Fig 2.2 (the frames that follow the stance foot) is drawn along a simulated walk of the
offset controller, with each heel-strike frame's origin and lateral axis.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from symgait.io import pyplot, save_figure
from symgait.walking.params import STEP_WIDTH, WalkingParams


def fig_1_1(outdir: Path) -> str:
    """Compass walker on a ramp of slope gamma: two legs, feet masses, hip mass.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing folder the PNG is written into.

    Returns
    -------
    str
        The file name written (``walking_fig1_1.png``).
    """
    plt = pyplot()
    gamma, leg, split = 0.15, 1.0, 0.45
    fig, ax = plt.subplots(figsize=(5, 3.6))
    ax.plot([-0.8, 1.6], [0.8 * np.tan(gamma), -1.6 * np.tan(gamma)], "k-", lw=1)
    foot = np.array([0.0, 0.0])
    stance = np.array([np.sin(-0.2 + gamma), np.cos(-0.2 + gamma)]) * leg
    hip = foot + stance
    swing_foot = hip + leg * np.array([np.sin(split), -np.cos(split)])
    for end, name in ((foot, "stance leg"), (swing_foot, "swing leg")):
        ax.plot(*np.column_stack([hip, end]), "k-", lw=2)
        ax.plot(*end, "ko", ms=6)
        ax.annotate(name, (hip + end) / 2, xytext=(6, 0), textcoords="offset points",
                    fontsize=8)
    ax.plot(*hip, "ko", ms=12)
    ax.annotate("M (hip)", hip, xytext=(8, 4), textcoords="offset points", fontsize=8)
    ax.annotate(r"$\gamma$", (1.2, -1.2 * np.tan(gamma) - 0.08), fontsize=10)
    ax.set(aspect="equal", xlim=(-0.8, 1.6), ylim=(-0.4, 1.3), xticks=[], yticks=[],
           title="Fig 1.1: compass walker on a ramp (sketch)")
    return save_figure(fig, outdir / "walking_fig1_1.png").name


def fig_1_2(outdir: Path) -> str:
    """Inverted pendulum: point mass on a massless leg over the centre of pressure.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing folder the PNG is written into.

    Returns
    -------
    str
        The file name written (``walking_fig1_2.png``).
    """
    plt = pyplot()
    p = WalkingParams()
    L = 9.81 / p.omega**2
    fig, ax = plt.subplots(figsize=(4, 3.8))
    th = 0.25
    com = np.array([L * np.sin(th), L * np.cos(th)])
    ax.plot([0, com[0]], [0, com[1]], "k-", lw=2)
    ax.plot(*com, "ko", ms=14)
    ax.plot([-0.3, 0.6], [0, 0], "k-", lw=0.8)
    ax.plot(0, 0, "k^", ms=9)
    ax.annotate("COM", com, xytext=(10, 0), textcoords="offset points")
    ax.annotate("COP (foot placement)", (0, 0), xytext=(8, -14), textcoords="offset points",
                fontsize=8)
    ax.annotate(f"l = g/omega^2 = {L:.2f} m", com / 2, xytext=(8, 0),
                textcoords="offset points", fontsize=8)
    ax.set(aspect="equal", xticks=[], yticks=[], title="Fig 1.2: inverted pendulum")
    return save_figure(fig, outdir / "walking_fig1_2.png").name


def fig_2_1(outdir: Path, theta: float = 0.35, phi: float = 0.6) -> str:
    """The spherical pendulum of (2.1)-(2.2) at (theta, phi): leg, COM and its projection.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing folder the PNG is written into.
    theta : float, optional
        Polar angle of the leg from vertical [rad] (default 0.35).
    phi : float, optional
        Azimuth of the leg [rad] (default 0.6).

    Returns
    -------
    str
        The file name written (``walking_fig2_1.png``).
    """
    plt = pyplot()
    p = WalkingParams()
    L = 9.81 / p.omega**2
    leg = L * np.array([np.sin(theta) * np.cos(phi), np.cos(theta),
                        np.sin(theta) * np.sin(phi)])  # (2.2): (i forward, j up, k lateral)
    fig = plt.figure(figsize=(4.6, 4.2))
    ax = fig.add_subplot(projection="3d")
    # plot axes as (x forward, z lateral, y up)
    ax.plot([0, leg[0]], [0, leg[2]], [0, leg[1]], "k-", lw=2)
    ax.scatter([leg[0]], [leg[2]], [leg[1]], s=80, c="k")
    ax.plot([0, leg[0]], [0, leg[2]], [0, 0], "k--", lw=0.8)
    ax.plot([leg[0], leg[0]], [leg[2], leg[2]], [0, leg[1]], "k:", lw=0.8)
    for v, name in (((0.4, 0, 0), "x"), ((0, 0.4, 0), "z"), ((0, 0, 0.4), "y")):
        ax.quiver(0, 0, 0, *v, color="tab:blue", lw=1)
        ax.text(*(np.array(v) * 1.1), name)
    ax.set(title=f"Fig 2.1: spherical pendulum, theta = {theta}, phi = {phi} rad",
           xlabel="x [m]", ylabel="z [m]", zlabel="y [m]")
    return save_figure(fig, outdir / "walking_fig2_1.png").name


def fig_2_2(outdir: Path, steps: int = 4) -> str:
    """Heel-strike frames along an offset walk: the origin follows the foot, z flips.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing folder the PNG is written into.
    steps : int, optional
        Steps of the offset walk drawn (default 4).

    Returns
    -------
    str
        The file name written (``walking_fig2_2.png``).
    """
    from symgait.walking.maps import inertial_path, step_map

    plt = pyplot()
    p = WalkingParams(b_z=STEP_WIDTH / (WalkingParams().E + 1))
    m = step_map("offset", p)
    path = inertial_path(m, p.omega, m.fixed_point(), steps)
    fig, ax = plt.subplots(figsize=(6.5, 3.2))
    ax.plot(path["X"], path["Z"], lw=1.2, label="COM")
    sign = 1.0
    for cx, cz in zip(path["copx"], path["copz"], strict=True):
        ax.plot(cx, cz, "k^")
        ax.annotate("", xy=(cx, cz + 0.06 * sign), xytext=(cx, cz),
                    arrowprops={"arrowstyle": "->", "color": "tab:red"})
        ax.annotate("", xy=(cx + 0.1, cz), xytext=(cx, cz),
                    arrowprops={"arrowstyle": "->", "color": "tab:blue"})
        sign = -sign
    ax.set(xlabel="x (forward) [m]", ylabel="z (lateral) [m]",
           title="Fig 2.2: heel-strike frames (red: local +z flips at each strike)")
    ax.legend(fontsize=8)
    return save_figure(fig, outdir / "walking_fig2_2.png").name


def sketches(outdir: Path) -> list[str]:
    """Every sketch, in thesis order; returns the file names.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing folder the PNG is written into.

    Returns
    -------
    list of str
        The four file names, Figs 1.1, 1.2, 2.1, 2.2.
    """
    return [fig_1_1(outdir), fig_1_2(outdir), fig_2_1(outdir), fig_2_2(outdir)]
