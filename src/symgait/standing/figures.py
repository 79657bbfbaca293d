"""Figures 3.2-3.7 of seed 001: controllable regions and torque-range surfaces."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from symgait.io import pyplot, save_figure
from symgait.standing.params import StandingParams

REGION_COLORS = ["#9e9e9e", "#ffffff", "#bfdcf5", "#ffe39a", "#d32f2f"]
REGION_NAMES = ["uncontrollable", "region 1 (toe / slip-post.)", "region 2 (toe / heel)",
                "region 3 (slip-ant. / heel)", "other pair"]
FAMILY_TITLES = {"mu": r"$\mu$", "L_f": r"$L_f/H$", "r": r"$r/H$"}


def _grid_bounds(p: StandingParams, n: int):
    from symgait.standing.bounds import torque_bounds
    from symgait.standing.regions import phase_grid, region_labels

    T, TD = phase_grid(p, n, n)
    b = torque_bounds(T.ravel(), TD.ravel(), p)
    return T, TD, b, region_labels(b).reshape(T.shape)


def region_figure(family: str, members: list[tuple[float, StandingParams]], path: Path,
                  n: int = 400) -> dict[float, dict[str, float]]:
    """Controllable regions in the phase plane (Figs 3.2, 3.4, 3.6); returns region fractions.

    Parameters
    ----------
    family : {"mu", "L_f", "r"}
        The parameter family (sets the panel titles).
    members : list of (float, StandingParams)
        One panel per ``(value, parameters)``, as from
        :func:`symgait.standing.regions.parameter_families`.
    path : pathlib.Path
        PNG file to write (parent folders are created).
    n : int, optional
        Grid points per axis of the phase-plane window (default 400).

    Returns
    -------
    dict of float to dict of str to float
        Per member value, the fraction of the window in each region of
        :data:`REGION_NAMES`.
    """
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    plt = pyplot()
    fig, axes = plt.subplots(1, len(members), figsize=(4.2 * len(members), 3.8), sharey=True)
    fractions = {}
    for ax, (value, p) in zip(np.atleast_1d(axes), members, strict=True):
        T, TD, b, lab = _grid_bounds(p, n)
        fractions[value] = {REGION_NAMES[k]: float(np.mean(lab == k)) for k in range(5)}
        ax.imshow(lab, origin="lower", aspect="auto", cmap=ListedColormap(REGION_COLORS),
                  vmin=-0.5, vmax=4.5, interpolation="nearest",
                  extent=(np.degrees(T.min()), np.degrees(T.max()), TD.min(), TD.max()))
        th = T[0]
        cr1 = b["thetadot_cr1"].reshape(T.shape)[0]
        cr2 = b["thetadot_cr2"].reshape(T.shape)[0]
        for sgn in (1, -1):
            ax.plot(np.degrees(th), sgn * cr2, "b-", lw=1.2, label="a: COP" if sgn > 0 else None)
            ax.plot(np.degrees(th), sgn * cr1, "k--", lw=1.2,
                    label="b: friction" if sgn > 0 else None)
        ax.set_ylim(TD.min(), TD.max())
        ax.set_title(f"{FAMILY_TITLES[family]} = {value:g}")
        ax.set_xlabel(r"$\theta$ [deg]")
    np.atleast_1d(axes)[0].set_ylabel(r"$\dot\theta$ [rad/s]")
    handles = [Patch(facecolor=c, edgecolor="k", label=nm)
               for c, nm in zip(REGION_COLORS, REGION_NAMES, strict=True)]
    fig.legend(handles=handles + np.atleast_1d(axes)[0].get_legend_handles_labels()[0],
               loc="lower center", ncol=4, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    save_figure(fig, path, tight=False)
    return fractions


def surface_figure(family: str, members: list[tuple[float, StandingParams]], path: Path,
                   n: int = 60) -> None:
    """Upper and lower torque bounds over the controllable states (Figs 3.3, 3.5, 3.7).

    Parameters
    ----------
    family : {"mu", "L_f", "r"}
        The parameter family (sets the panel titles).
    members : list of (float, StandingParams)
        One 3-D panel per ``(value, parameters)``.
    path : pathlib.Path
        PNG file to write.
    n : int, optional
        Grid points per axis (default 60).

    Returns
    -------
    None
    """
    fig = pyplot().figure(figsize=(4.4 * len(members), 4.0))
    for i, (value, p) in enumerate(members):
        T, TD, b, _ = _grid_bounds(p, n)
        ax = fig.add_subplot(1, len(members), i + 1, projection="3d")
        ok = b["controllable"].reshape(T.shape)
        lo = np.where(ok, b["tau_lower"].reshape(T.shape), np.nan)
        up = np.where(ok, b["tau_upper"].reshape(T.shape), np.nan)
        ax.plot_surface(np.degrees(T), TD, lo, color="0.6", alpha=0.8, linewidth=0)
        ax.plot_wireframe(np.degrees(T), TD, up, color="k", linewidth=0.4, rstride=3, cstride=3)
        ax.set_title(f"{FAMILY_TITLES[family]} = {value:g}")
        ax.set_xlabel(r"$\theta$ [deg]")
        ax.set_ylabel(r"$\dot\theta$ [rad/s]")
        ax.set_zlabel(r"$\tau$ [N m]")
    save_figure(fig, path)


def inertia_figure(path: Path) -> list[tuple[float, float, float]]:
    """theta_tilde and the controllable fraction against I (the sensitivity to the inferred I).

    Parameters
    ----------
    path : pathlib.Path
        PNG file to write.

    Returns
    -------
    list of (float, float, float)
        For 15 moments of inertia from 0.25 to 2 times Table 3.3's:
        ``(I [kg m^2], theta_tilde [deg], controllable fraction of a 200 x 200
        phase-plane grid)``.
    """
    from symgait.standing.bounds import torque_bounds
    from symgait.standing.regions import phase_grid

    base = StandingParams.table33()
    rows = []
    for scale in np.linspace(0.25, 2.0, 15):
        p = base.replace(I=base.I * scale)
        tt = -np.degrees(np.arcsin(p.c * p.m * p.m_f * p.r
                                   / (p.I * (p.m + p.m_f) + p.m * p.m_f * p.r**2)))
        T, TD = phase_grid(p, 200, 200)
        frac = float(np.mean(torque_bounds(T.ravel(), TD.ravel(), p)["controllable"]))
        rows.append((p.I, tt, frac))
    arr = np.array(rows)
    fig, ax = pyplot().subplots(1, 2, figsize=(9, 3.5))
    ax[0].plot(arr[:, 0], arr[:, 1], "k.-")
    ax[0].axhline(-0.52, color="r", ls=":", label="printed 0.52 deg")
    ax[0].axvline(base.I, color="b", ls="--", label=f"default I = {base.I:.2f}")
    ax[0].set_xlabel(r"$I$ [kg m$^2$]")
    ax[0].set_ylabel(r"$\tilde\theta$ [deg]")
    ax[0].legend(fontsize=8)
    ax[1].plot(arr[:, 0], arr[:, 2], "k.-")
    ax[1].axvline(base.I, color="b", ls="--")
    ax[1].set_xlabel(r"$I$ [kg m$^2$]")
    ax[1].set_ylabel("controllable fraction of the window")
    save_figure(fig, path)
    return rows


def model_figure(path: Path, theta: float = 0.03, thetadot: float = 0.2) -> dict[str, float]:
    """Fig 3.1: the model and the free bodies, drawn to scale at a computed state.

    The pendulum leans ``theta`` rad at ``thetadot`` rad/s under the torque that holds the
    lean statically (``m g r sin theta``); the forces are the ground reaction, the ankle
    force and the weights from :mod:`symgait.standing.dynamics` (Newton-Euler), drawn at
    the computed centre of pressure.  Returns the numbers drawn.

    Parameters
    ----------
    path : pathlib.Path
        PNG file to write.
    theta : float, optional
        Lean angle [rad] (default 0.03).
    thetadot : float, optional
        Angular velocity [rad/s] (default 0.2).

    Returns
    -------
    dict of str to float
        ``theta``, ``thetadot``, ``tau`` [N m], ``F_gx``, ``F_gy`` [N] and
        ``x_cop`` [m] as drawn.
    """
    from symgait.standing.dynamics import ground_reactions

    p = StandingParams.table33()
    tau = p.m * p.g * p.r * np.sin(theta)
    fgx, fgy, xcop = (float(v) for v in ground_reactions(theta, thetadot, tau, p))
    ankle = np.array([p.L_f - p.a, p.b])
    com = ankle + p.r * np.array([np.sin(theta), np.cos(theta)])
    top = ankle + (p.r / 0.575) * 0.96 * np.array([np.sin(theta), np.cos(theta)])
    foot_com = np.array([ankle[0] - p.c, 0.4 * p.b])
    fig, axes = pyplot().subplots(1, 3, figsize=(11, 4.6),
                                  gridspec_kw={"width_ratios": [1.2, 1, 1.3]})
    scale = 0.35 / (p.m * p.g)  # m per N

    def arrow(ax, at, f, color, label):
        ax.annotate("", xy=at + scale * np.asarray(f), xytext=at,
                    arrowprops={"arrowstyle": "->", "color": color, "lw": 1.5})
        ax.text(*(at + scale * np.asarray(f) * 1.05), label, color=color, fontsize=8)

    def foot(ax):
        ax.fill([0, p.L_f, ankle[0]], [0, 0, p.b], color="0.75", ec="k")

    ax = axes[0]
    foot(ax)
    ax.plot(*np.column_stack([ankle, top]), "k-", lw=3)
    ax.plot(*com, "ko", ms=8)
    ax.plot([0, p.L_f], [0, 0], "k-", lw=0.8)
    ax.annotate(r"$\theta$", xy=ankle + [0.02, 0.25], fontsize=10)
    ax.set(title="(a) pendulum on a free foot-link", xlim=(-0.3, 0.6), ylim=(-0.1, 1.9))
    ax = axes[1]
    ax.plot(*np.column_stack([ankle, top]), "k-", lw=3)
    arrow(ax, com, [0, -p.m * p.g], "tab:blue", "m g")
    arrow(ax, ankle, [fgx, fgy - p.m_f * p.g], "tab:red", "-F_a")
    ax.annotate(r"$\tau$", xy=ankle + [-0.06, 0.04], color="tab:green")
    ax.set(title="(b) pendulum", xlim=(-0.3, 0.6), ylim=(-0.1, 1.9))
    ax = axes[2]
    foot(ax)
    arrow(ax, np.array([xcop, 0.0]), [fgx, fgy], "tab:purple", "F_g")
    arrow(ax, ankle, [-fgx, -(fgy - p.m_f * p.g)], "tab:red", "F_a")
    arrow(ax, foot_com, [0, -p.m_f * p.g * 8], "tab:blue", "m_f g (x8)")
    ax.plot([xcop], [0.0], "k^")
    ax.set(title=f"(c) foot-link: x_cop = {xcop:.3f} m", xlim=(-0.1, 0.4), ylim=(-0.4, 0.45))
    for a in axes:
        a.set_aspect("equal")
        a.set_xlabel("x (toe to heel) [m]")
    axes[0].set_ylabel("y [m]")
    save_figure(fig, path)
    return {"theta": theta, "thetadot": thetadot, "tau": float(tau), "F_gx": fgx, "F_gy": fgy,
            "x_cop": xcop}
