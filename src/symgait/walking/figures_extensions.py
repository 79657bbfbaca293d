"""Report figures and tables of the basins beyond the thesis (sagittal, 4-D, 5-D, robust).

Closed forms from :mod:`symgait.walking.derive_extensions` and :mod:`symgait.walking.basins`
beside the Gilbert-Tan LP sets and brute-force simulation.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from symgait.io import pyplot, save_figure
from symgait.walking.params import K_STABLE, WalkingParams

#: (kind, map, l_max, params) of the extended-basin table.
EXTENDED_CASES = (
    ("offset_x", "offset", 0.3, WalkingParams()),
    ("offset_x", "offset", 0.7, WalkingParams()),
    ("offset_4d", "offset", 0.7, WalkingParams()),
    ("offset_4d", "offset", 0.55, WalkingParams(w_max=0.1)),
    ("positional_xz", "positional_xz", 0.7, WalkingParams(k=K_STABLE)),
    ("positional_xz", "positional_xz", 0.55, WalkingParams(k=0.05, w_max=0.15)),
    ("positional_xz", "positional_xz", 0.7, WalkingParams(k=0.17, w_max=1.3)),
)


def extended_table() -> list[str]:
    """Markdown table: closed-form inequalities and step counts beside the LP's."""
    from symgait.walking.admissible import step_admissible
    from symgait.walking.basins import extended_steps

    out = ["| basin | l_max | w_max | k | l* | w* | empty | steps (closed form / LP) | "
           "LP inequalities (lower < a.x < upper) |", "|---|---|---|---|---|---|---|---|---|"]
    for kind, ctrl, lm, p in EXTENDED_CASES:
        wm = 1e3 if kind == "offset_x" else p.w_max
        ad = step_admissible(ctrl, WalkingParams(w_max=wm, k=p.k), l_max=lm)
        l_star = p.b_x * (p.E - 1)
        w_star = (p.b_z * (p.E + 1) if ctrl == "offset"
                  else 2 * p.b_z * (p.E + 1) / (2 - p.k * (p.E - 1)))
        ineq = [q for q in ad.inequalities  # offset_x: the width is unconstrained
                if kind != "offset_x" or not np.any(q.a[2:])]
        rows = "; ".join(f"{q.lower:.4g} < [{', '.join(f'{a:.3g}' for a in q.a)}].x < "
                         f"{q.upper:.4g}" for q in ineq) or "-"
        k_txt = "-" if ctrl == "offset" else f"{p.k:g}"
        out.append(f"| {kind} | {lm:g} | {'-' if kind == 'offset_x' else f'{p.w_max:g}'} | "
                   f"{k_txt} | {l_star:.4f} | "
                   f"{'-' if kind == 'offset_x' else f'{w_star:.4f}'} | {ad.empty} | "
                   f"{extended_steps(kind, p, lm)} / {ad.steps} | {rows} |")
    return out


def fig_extended(outdir: Path, n: int) -> tuple[str, dict]:
    """(a) sagittal strips for three l_max; (b) the 4-D product in the (s_x, s_z) plane.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing folder the PNG is written into.
    n : int
        Grid points per axis of each panel.

    Returns
    -------
    name : str
        The file name written.
    stats : dict of str to int
        Grid points where the closed form and a 50-step simulation disagree,
        per ``l_max`` and for the 4-D product (``"4d"``).
    """
    from symgait.walking.basins import extended_recoverable
    from symgait.walking.maps import step_map, viable_mask

    plt = pyplot()
    p = WalkingParams()
    m = step_map("offset", p)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    x = np.linspace(-0.3, 0.3, n)
    xd = np.linspace(-1.0, 2.0, n)
    Xg, XDg = np.meshgrid(x, xd)
    stats = {}
    for lm, color in ((1.0, "Blues"), (0.7, "Greens"), (0.55, "Oranges")):
        S = np.column_stack([Xg.ravel(), XDg.ravel(), np.zeros((Xg.size, 2))
                             + m.fixed_point()[2:]])
        sim = viable_mask(m, S, np.array([0.0, 0.0]), np.array([lm, 1e3]), 50)
        cf = extended_recoverable("offset_x", p, lm, S[:, :2])
        stats[f"l_max={lm:g}"] = int(np.sum(sim != cf))
        ax[0].contour(Xg, XDg, sim.reshape(Xg.shape).astype(float), [0.5], cmap=color)
        for v in (p.b_x / p.E, (lm + p.b_x) / p.E):  # closed form: x + xdot/omega = v
            ax[0].plot(x, p.omega * (v - x), "k--", lw=0.7)
    ax[0].set(xlim=(x[0], x[-1]), ylim=(xd[0], xd[-1]), xlabel="x [m]", ylabel="xdot [m/s]",
              title="sagittal offset basin, l_max = 0.55, 0.7, 1 m\n(contours: 50-step "
              "simulation; dashed: closed form)")
    sx = np.linspace(-0.02, 0.08, n)
    sz = np.linspace(-0.02, 0.08, n)
    SX, SZ = np.meshgrid(sx, sz)
    S4 = np.column_stack([np.zeros(SX.size), p.omega * SX.ravel(), np.zeros(SX.size),
                          p.omega * SZ.ravel()])
    lm = 0.7
    sim4 = viable_mask(m, S4, np.array([0.0, 0.0]), np.array([lm, p.w_max]), 50)
    cf4 = extended_recoverable("offset_4d", p, lm, S4)
    stats["4d"] = int(np.sum(sim4 != cf4))
    ax[1].imshow(sim4.reshape(SX.shape), origin="lower", cmap="Greens", alpha=0.6,
                 extent=(sx[0], sx[-1], sz[0], sz[-1]), aspect="auto")
    ax[1].contour(SX, SZ, cf4.reshape(SX.shape).astype(float), [0.5], colors="k")
    ax[1].set(xlabel="x + xdot/omega [m]", ylabel="z + zdot/omega [m]",
              title=f"4-D offset basin, l_max = {lm}, w_max = {p.w_max} (x = z = 0)\n"
              "(green: simulation; black: closed-form product)")
    return save_figure(fig, outdir / "walking_extended.png").name, stats


def robust_table(deltas: tuple[float, ...] = (0.0, 0.002, 0.004, 0.006, 0.0077)) -> list[str]:
    """Markdown: the offset robust strip (closed form and LP) and delta_max per controller.

    Parameters
    ----------
    deltas : tuple of float, optional
        Placement-error bounds [m] of the first table's rows.

    Returns
    -------
    list of str
        Markdown lines of two tables: the offset robust strip by closed form
        and by the robust LP per ``delta``, then ``delta_max`` per controller
        with the LP just below and above it.
    """
    from symgait.walking.admissible import step_admissible
    from symgait.walking.basins import robust_delta_max, robust_offset

    p = WalkingParams()
    out = ["| delta [m] | strip lower (closed / LP) | strip upper (closed / LP) | empty | "
           "positional k = 0.101: LP inequalities, steps |", "|---|---|---|---|---|"]
    for d in deltas:
        cf = robust_offset(p, d)
        ad = step_admissible("offset_z", p, delta=d)
        lp_lo, lp_hi = ((ad.inequalities[0].lower, ad.inequalities[0].upper)
                        if ad.inequalities else (float("nan"), float("nan")))
        pos = step_admissible("positional", WalkingParams(k=K_STABLE), delta=d)
        out.append(f"| {d:g} | {cf['lower']:.6f} / {lp_lo:.6f} | {cf['upper']:.6f} / "
                   f"{lp_hi:.6f} | {cf['empty']} | {len(pos.inequalities)}, "
                   f"{pos.steps}{' (empty)' if pos.empty else ''} |")
    out += ["", "| controller | k | w_max | D* | delta_max [m] (closed form) | robust LP at "
            "delta_max (1 -+ 1e-6): empty? |", "|---|---|---|---|---|---|"]
    for ctrl, k, wm in (("offset", None, 0.8), ("offset", None, 0.3),
                        ("positional", 0.05, 0.8), ("positional", K_STABLE, 0.8),
                        ("positional", 0.15, 0.8), ("positional", 0.17, 1.4)):
        q = WalkingParams(w_max=wm, **({"k": k} if k else {}))
        dm = robust_delta_max(ctrl, q)
        below, above = (step_admissible("offset_z" if ctrl == "offset" else ctrl, q,
                                        delta=dm * f).empty for f in (1 - 1e-6, 1 + 1e-6))
        d_star = "-" if k is None else f"{k * (q.E - 1) - 1:.3f}"
        out.append(f"| {ctrl} | {k or '-'} | {wm:g} | {d_star} | {dm:.6f} | {below} / "
                   f"{above} |")
    return out


def fig_robust(outdir: Path, n: int) -> str:
    """(a) the offset strip shrinking with delta; (b) positional robust slices.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing folder the PNG is written into.
    n : int
        Grid points per axis of the positional slices.

    Returns
    -------
    str
        The file name written (``walking_robust.png``).
    """
    from symgait.walking.admissible import step_admissible
    from symgait.walking.basins import robust_offset

    plt = pyplot()
    p = WalkingParams()
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    dmax = robust_offset(p, 0.0)["delta_max"]
    ds = np.linspace(0.0, dmax * 0.999, 60)
    lo = [robust_offset(p, d)["lower"] for d in ds]
    hi = [robust_offset(p, d)["upper"] for d in ds]
    ax[0].fill_between(ds * 1000, lo, hi, color="tab:green", alpha=0.4,
                       label="robust basin (closed form)")
    for d in ds[::10]:
        q = step_admissible("offset_z", p, delta=d).inequalities[0]
        ax[0].plot([d * 1000] * 2, [q.lower, q.upper], "k.", ms=4)
    ax[0].axvline(dmax * 1000, color="r", ls="--", label=f"delta_max = b_z = {dmax * 1e3:.1f} mm")
    ax[0].set(xlabel="placement error bound delta [mm]", ylabel="z + zdot/omega [m]",
              title="offset controller: robust strip (dots: robust LP)")
    ax[0].legend(fontsize=8)
    q = WalkingParams(k=K_STABLE)
    zc = np.linspace(-0.8, 1.0, n)
    s = np.linspace(-0.05, 0.25, n)
    ZC, SS = np.meshgrid(zc, s)
    X = np.column_stack([np.zeros(ZC.size), q.omega * SS.ravel(), ZC.ravel()])
    for d, color in ((0.0, "k"), (0.002, "tab:blue"), (0.004, "tab:green"),
                     (0.0055, "tab:red")):
        inside = step_admissible("positional", q, delta=d).contains(X)
        ax[1].contour(ZC, SS, inside.reshape(ZC.shape).astype(float), [0.5], colors=color)
        ax[1].plot([], [], color=color, label=f"delta = {d * 1e3:g} mm")
    ax[1].set(xlabel="z_c [m]", ylabel="z + zdot/omega [m]",
              title=f"positional controller k = {K_STABLE}: robust LP basins (z = 0 slice)")
    ax[1].legend(fontsize=8)
    return save_figure(fig, outdir / "walking_robust.png").name


def section(outdir: Path, full: bool) -> list[str]:
    """The report's subsection on the basins beyond the thesis.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing folder the figures are written into.
    full : bool
        Finer grids (300 instead of 150 points per axis).

    Returns
    -------
    list of str
        Markdown lines of the subsection.
    """
    n = 300 if full else 150
    fe, stats = fig_extended(outdir, n)
    fr = fig_robust(outdir, n)
    lines = ["### Beyond the thesis: step-length limit, 4-D and 5-D basins", "",
             "Closed forms (`corvino2024:D.basin_offset_x`, `D.basin_4d`, `D.basin_xz`): the "
             "sagittal offset basin is the strip b_x e^{-omega T} < x + xdot/omega < (l_max + "
             "b_x) e^{-omega T} when l* = b_x (e^{omega T} - 1) < l_max (else empty), final "
             "after one step; the 4-D and 5-D basins are its products with the lateral "
             "basins (the maps are decoupled).", "", f"![extended]({fe})", "",
             f"Grid disagreements closed form vs simulation: {stats}.", ""]
    lines += extended_table()
    lines += ["", "### Beyond the thesis (chapter 4): bounded foot-placement errors", "",
              "Every lateral step lands |d_n| <= delta off the controller's target. The robust "
              "basin holds the states from which 0 < width < w_max for every error sequence. "
              "Offset controller, closed form (`D.basin_offset_robust`): the strip (delta - "
              "b_z) e^{-omega T} < z + zdot/omega < (w_max - b_z - delta) e^{-omega T}, "
              "non-empty for delta < delta_max = min(b_z, w_max/(e^{omega T} + 1) - b_z) "
              "(`D.delta_max_offset`): at the thesis's parameters a placement error of 7.8 mm "
              "can already make the walker cross its legs, because the error is amplified "
              "e^{omega T} + 1 = 12.9 times in the next width. Positional controller: the "
              "basin by the robust Gilbert-Tan LP; its delta_max in closed form "
              "(`D.delta_max_positional`: the width's error response is geometric after two "
              "steps, so delta_max = min(w*, w_max - w*) / (1 + h_1 + h_2/(1 - |D*|))). Both "
              "checked against walks with random and all vertex error sequences "
              "(`walking.robust.*`).", "",
              f"![robust]({fr})", ""]
    lines += robust_table()
    lines.append("")
    return lines
