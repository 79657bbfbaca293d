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
    """Angles and angular velocities over one stride of each walker (five-link: angles).

    Parameters
    ----------
    path : pathlib.Path
        PNG file to write.

    Returns
    -------
    pathlib.Path
        The file written.
    """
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

    Parameters
    ----------
    path : pathlib.Path
        PNG file to write.
    n : int, optional
        Slopes per continuation range (default 24).

    Returns
    -------
    pathlib.Path
        The file written.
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

    Parameters
    ----------
    result : BasinResult
        Result of :func:`symgait.walkers.basins.basin`.
    path : pathlib.Path
        PNG file to write.
    argument : str, optional
        Argument named in errors (default ``"out"``).
    make_parents : bool, optional
        Create missing parent directories (default True).

    Returns
    -------
    pathlib.Path
        The file written.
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


# ------------------------------------------------------- seed 000: Figures 24-36, 40-41
def fivelink_joints(q: np.ndarray) -> dict[str, np.ndarray]:
    """Points of the five-link biped for posture ``q`` (stance foot at the origin).

    Joints (``foot``, ``knee``, ``hip``, ``knee2``, ``foot2``, ``head``: the
    torso drawn to twice its centre-of-mass distance) and the segments'
    centres of mass (``com_1`` .. ``com_5``), from the segment angles of
    :mod:`symgait.walkers.fivelink`.

    Parameters
    ----------
    q : array_like, shape (5,)
        Segment angles [rad].

    Returns
    -------
    dict of str to numpy.ndarray
        Points ``(x, y)`` [m].

    Examples
    --------
    >>> p = fivelink_joints(np.zeros(5))
    >>> p["hip"].round(3).tolist(), p["foot2"].round(3).tolist()
    ([0.0, 0.69], [0.0, 0.0])
    """
    from symgait.walkers.fivelink import PHYSICAL as P

    t1, t2, t3, t4, t5 = np.asarray(q, float)

    def up(a: float) -> np.ndarray:
        return np.array([-np.sin(a), np.cos(a)])

    foot = np.zeros(2)
    knee = foot + P["l_s"] * up(t1)
    hip = knee + P["l_t"] * up(t2)
    knee2 = hip - P["l_t"] * up(t4)
    return {"foot": foot, "knee": knee, "hip": hip, "knee2": knee2,
            "foot2": knee2 - P["l_s"] * up(t5), "head": hip + 2 * P["p_T"] * up(t3),
            "com_1": foot + (P["l_s"] - P["c_t"]) * up(t1),
            "com_2": knee + (P["l_t"] - P["c_f"]) * up(t2), "com_3": hip + P["p_T"] * up(t3),
            "com_4": hip - P["c_f"] * up(t4), "com_5": knee2 - P["c_t"] * up(t5)}


def fivelink_sketch(path: Path) -> Path:
    """Seed 000 Figure 24 on our model: the five-link biped at the heel strike of its gait.

    The posture of the gait's fixed point (just after heel strike, both feet
    on the ground), segment angles marked, centres of mass with their masses.

    Parameters
    ----------
    path : pathlib.Path
        PNG file to write.

    Returns
    -------
    pathlib.Path
        The file written.
    """
    from symgait.walkers.fivelink import PHYSICAL as P
    from symgait.walkers.poincare import find_gait

    g = find_gait("fivelink")
    pts = fivelink_joints(g.fixed_point[:5])
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 5.6))
    chain = [("foot", "knee", "th1 stance shank"), ("knee", "hip", "th2 stance thigh"),
             ("hip", "head", "th3 torso"), ("hip", "knee2", "th4 swing thigh"),
             ("knee2", "foot2", "th5 swing shank")]
    for k, (a, b, label) in enumerate(chain):
        xy = np.array([pts[a], pts[b]])
        ax.plot(xy[:, 0], xy[:, 1], "-", lw=4, color=f"C{k}", label=label, solid_capstyle="round")
    for name in ("knee", "hip", "knee2"):
        ax.plot(*pts[name], "ko", ms=6)
    masses = (P["m_t"], P["m_f"], P["m_T"], P["m_f"], P["m_t"])
    for k, m in enumerate(masses, start=1):
        c = pts[f"com_{k}"]
        ax.plot(*c, "o", ms=9, mfc="w", mec="k")
        right = c[0] >= pts["hip"][0]
        ax.annotate(f"{m:g} kg", c, xytext=(8 if right else -8, -3), textcoords="offset points",
                    fontsize=7, ha="left" if right else "right")
    ax.axhline(0, color="0.4", lw=1)
    ax.annotate("", xy=(0.25, 0.05), xytext=(0.1, 0.05),
                arrowprops={"arrowstyle": "->", "color": "0.3"})
    ax.text(0.1, 0.08, "walking", fontsize=7, color="0.3")
    ax.set_xlim(-0.6, 0.45)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(fontsize=7, loc="upper right", title="absolute angles from the vertical",
              title_fontsize=7)
    ax.set_title("Figure 24 (ours): five-link biped at heel strike of its gait\n"
                 f"(fixed point, just after impact; l = {P['l_s']:g} m as seed 000, masses of "
                 f"RABBIT; swing-foot height {abs(pts['foot2'][1]):.0e} m)", fontsize=8)
    return save_figure(fig, path)


def estimator_figure(study: Any, stat: str, dist: str, numbers: tuple[int, ...],
                     path: Path) -> Path:
    """Seed 000 Figures 25-36 on our walkers: one statistic and noise distribution.

    Mean over replications of the mean (or maximum) estimated modulus against
    ``M`` for Yule-Walker, Burg and VAAH (band: +- 1 SD of one estimate),
    beside the exact value; for the walkers, the thesis's "actual" procedure
    (Yule-Walker from 300 strides, its mean) as a dashed line.

    Parameters
    ----------
    study : WalkerStudy
        The estimator study.
    stat : {"mean", "max"}
        Statistic of the moduli.
    dist : str
        Noise distribution.
    numbers : tuple of int
        Thesis figure numbers (for the title).
    path : pathlib.Path
        PNG file to write.

    Returns
    -------
    pathlib.Path
        The file written.
    """
    plt = pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(14, 3.8))
    for ax, model in zip(axes, WALKERS, strict=True):
        for k, method in enumerate(("yw", "burg", "vaah")):
            cells = study.series(model, dist, method, stat)
            M = np.array([c.M for c in cells])
            m, s = np.array([c.mean for c in cells]), np.array([c.sd for c in cells])
            ax.plot(M, m, "o-", ms=3, color=f"C{k}", label=method)
            ax.fill_between(M, m - s, m + s, color=f"C{k}", alpha=0.08)
        ax.axhline(cells[0].exact, color="k", lw=1.2, label=f"exact {cells[0].exact:.4f}")
        if dist == "normal":
            a = study.cell(model, "normal", "yw", 300, stat)
            ax.axhline(a.mean, color="0.5", ls="--", lw=1,
                       label=f"300-stride yw {a.mean:.4f} (SD {a.sd:.3f})")
        ax.set_xlabel("strides M")
        ax.set_title(f"{model}: {stat} |lambda|, {dist} noise, noise SD "
                     f"{study.noise[model]:g}", fontsize=9)
        ax.legend(fontsize=7)
    figs = " and ".join(str(n) for n in numbers)
    fig.suptitle(f"Figures {figs} (ours): {stat} of the estimated multiplier moduli, {dist} "
                 "noise (band: +- 1 SD of one estimate)", fontsize=10)
    return save_figure(fig, path)


def noise_level_figure(study: Any, path: Path) -> Path:
    """Seed 000 Figures 40-41 on the five-link biped: VAAH (and Yule-Walker) at two noise levels.

    Parameters
    ----------
    study : WalkerStudy
        The estimator study (with the higher noise level).
    path : pathlib.Path
        PNG file to write.

    Returns
    -------
    pathlib.Path
        The file written.
    """
    from symgait.walkers.estimator_study import HIGH_NOISE_MODEL as model

    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for ax, stat, n in zip(axes, ("mean", "max"), (40, 41), strict=True):
        for k, method in enumerate(("vaah", "yw")):
            for high, ls in ((False, ":"), (True, "-")):
                cells = study.series(model, "normal", method, stat, high=high)
                M = np.array([c.M for c in cells])
                m = np.array([c.mean for c in cells])
                ax.plot(M, m, ls, marker="o", ms=3, color=f"C{2 * (k == 0)}",
                        label=f"{method}, noise SD {cells[0].noise:.3g} ({cells[0].reps})")
                if high and method == "vaah":
                    s = np.array([c.sd for c in cells])
                    ax.fill_between(M, m - s, m + s, color="C2", alpha=0.12)
        ax.axhline(cells[0].exact, color="k", lw=1.2, label=f"exact {cells[0].exact:.4f}")
        ax.set_xlabel("strides M")
        ax.set_title(f"Figure {n} (ours): {model}, {stat} |lambda|, normal noise", fontsize=9)
        ax.legend(fontsize=7)
    return save_figure(fig, path)
