"""The statements of Corvino's Figs 3.1-3.6 and chapter 4, measured on our maps.

Each function returns ``(holds, detail)``; :func:`evaluate_claims` collects them by the
labels of :data:`symgait.walking.printed.CLAIMS` (memoised per process).  Walks use the
numeric maps of :mod:`symgait.walking.maps` (``scipy.linalg.expm``, never the closed
forms) and their inertial paths; where the thesis prints a number it is compared as
printed (:mod:`symgait.walking.printed`).

Examples
--------
>>> holds, detail = fig_3_2_semistability()
>>> holds
True
"""

from __future__ import annotations

import functools

import numpy as np

from symgait.walking.params import K_STABLE, K_UNSTABLE, STEP_LENGTH, STEP_WIDTH, WalkingParams
from symgait.walking.printed import CLAIMS, FIG_3_1_STEPS, FIG_3_2B_BACKWARD


def fig_3_1_divergence() -> tuple[bool, str]:
    """Steps until the constant-step walk from the fixed point (3.1) leaves it.

    "Diverges" is not defined in the thesis: the walk is started at (3.1) rounded to double
    precision (the closed form, and numpy's solve), and counted until it is 1 mm, 1 cm,
    5 cm or 10 cm off the periodic gait; the claim holds if 13 is within that range.
    """
    import sympy as sp

    from symgait.models import derivation
    from symgait.walking import symbols as S
    from symgait.walking.maps import step_map

    p = WalkingParams()
    m = step_map("constant", p, L_step=STEP_LENGTH, W_step=STEP_WIDTH)
    closed = sp.lambdify((S.omega, S.T, S.L_step, S.W_step),
                         derivation("walking").expr("corvino2024:3.1"), "numpy")
    starts = {"(3.1)": np.asarray(closed(p.omega, p.T, STEP_LENGTH, STEP_WIDTH),
                                  dtype=float).ravel(),
              "numpy solve": m.fixed_point()}
    counts = {}
    for name, xs in starts.items():
        traj, _ = m.simulate(xs, 40)
        dev = np.max(np.abs(traj - m.fixed_point())[:, [0, 2]], axis=1)
        counts[name] = [int(np.argmax(dev > mm / 1000)) for mm in (1, 10, 50, 100)]
    every = [c for cs in counts.values() for c in cs]
    ok = min(every) <= FIG_3_1_STEPS <= max(every)
    return ok, ("steps until 1 mm / 1 cm / 5 cm / 10 cm off the periodic gait, started at "
                + "; ".join(f"{k}: {'/'.join(map(str, v))}" for k, v in counts.items())
                + f" (printed: 'about {FIG_3_1_STEPS}')")


def _final_midline(ctrl: str, p: WalkingParams, x0s: list[np.ndarray], steps: int) -> list:
    from symgait.walking.maps import inertial_path, step_map

    m = step_map(ctrl, p)
    out = []
    for x0 in x0s:
        cz = inertial_path(m, p.omega, x0, steps, samples=2)["copz"]
        out.append(0.5 * (cz[-1] + cz[-2]))
    return out


def fig_3_2_semistability() -> tuple[bool, str]:
    """Fig 3.2a: the offset walk converges but keeps no preferred inertial position."""
    from symgait.walking.maps import step_map

    rng = np.random.default_rng(0)
    p = WalkingParams(b_z=STEP_WIDTH / (WalkingParams().E + 1))
    fp = step_map("offset", p).fixed_point()
    x0s = [fp + rng.normal(size=4) * [0.03, 0.15, 0.02, 0.1] for _ in range(12)]
    traj = [step_map("offset", p).simulate(x0, 12)[0][-1] for x0 in x0s]
    conv = float(np.max(np.abs(np.array(traj) - fp)))
    off = float(np.ptp(_final_midline("offset", p, x0s, 30)))
    fpp = step_map("positional_xz", WalkingParams(k=K_STABLE)).fixed_point()
    x0p = [np.append(x0, fpp[4]) for x0 in x0s]
    pos = float(np.ptp(_final_midline("positional_xz", WalkingParams(k=K_STABLE), x0p, 30)))
    ok = conv < 1e-6 and off > 0.01 and pos < 1e-9
    return ok, (f"12 starts around (3.5): 12 steps later within {conv:.1e} of the fixed "
                f"point; spread of the final inertial midline {off:.3f} m (offset) vs "
                f"{pos:.1e} m (positional, same starts and target)")


def fig_3_2b_backward_step() -> tuple[bool, str]:
    """Fig 3.2b: a stable offset walk whose first step is over 2 m backwards."""
    from symgait.walking.maps import step_map

    p = WalkingParams(b_z=STEP_WIDTH / (WalkingParams().E + 1))
    m = step_map("offset", p)
    fp = m.fixed_point()
    x0 = fp + np.array([0.0, -1.2, 0.0, 0.4])
    traj, out = m.simulate(x0, 10)
    first = float(out[0, 0])
    conv = float(np.max(np.abs(traj[-1] - fp)))
    ok = first < -FIG_3_2B_BACKWARD and conv < 1e-6
    return ok, (f"start {np.round(x0, 3).tolist()} (the thesis does not give its own): first "
                f"step length {first:.2f} m (printed: over {FIG_3_2B_BACKWARD:g} m backwards), "
                f"back within {conv:.1e} of the fixed point after 10 steps")


def fig_3_3_gains() -> tuple[bool, str]:
    """Fig 3.3: k = 0.101 converges within a few steps; k = 0.193 widens step over step."""
    from symgait.walking.maps import inertial_path, step_map

    rng = np.random.default_rng(1)
    fp = step_map("positional_xz", WalkingParams(k=K_STABLE)).fixed_point()
    x0s = [fp + rng.normal(size=5) * [0.02, 0.1, 0.01, 0.05, 0.02] for _ in range(10)]
    ms = step_map("positional_xz", WalkingParams(k=K_STABLE))
    spread5 = float(np.max([np.abs(ms.simulate(x0, 5)[0][-1] - fp) for x0 in x0s]))
    spread0 = float(np.max([np.abs(x0 - fp) for x0 in x0s]))
    pu = WalkingParams(k=K_UNSTABLE)
    mu = step_map("positional_xz", pu)
    wstar = float(mu.outputs(mu.fixed_point())[1])
    grow, drift, widen = True, 0.0, 0.0
    for x0 in x0s:
        _, out = mu.simulate(x0, 30)
        dev = np.abs(out[:, 1] - wstar)
        grow &= bool(np.all(np.diff(dev[3:]) > 0))
        cz = inertial_path(mu, pu.omega, x0, 30, samples=2)["copz"]
        centre = 0.25 * (cz[:-2] + 2 * cz[1:-1] + cz[2:])  # midline of consecutive steps
        drift = max(drift, float(np.ptp(centre[3:])))
        widen = max(widen, float(dev[-1] - dev[3]))
    ok = spread5 < 1e-2 * spread0 and grow and drift < 0.05 * widen
    return ok, (f"k = {K_STABLE}: the bundle shrinks from {spread0:.3f} to {spread5:.1e} in 5 "
                f"steps; k = {K_UNSTABLE}: |w_n - w*| grows at every step from the 4th on "
                f"(by {widen:.2f} m over 30 steps) while the centre of the walk moves by at "
                f"most {drift:.3f} m")


def fig_3_4_step_time() -> tuple[bool, str]:
    """Fig 3.4: the stable range of omega T shrinks as k grows (numeric spectral radius).

    The edge of stability ``ln(1 + 2/k)`` of (3.11) is bracketed by the spectral radius of
    the expm-composed map just below it (< 1) and just above it (> 1).
    """
    from symgait.walking.maps import step_map

    def rho(wt: float, k: float) -> float:
        m = step_map("positional", WalkingParams(T=wt / 4.952, k=k))
        return float(np.max(np.abs(m.eigenvalues())))

    ks = (0.05, 0.1, 0.2, 0.5, 1.0)
    edges = [float(np.log1p(2 / k)) for k in ks]
    bracketed = all(rho(e * (1 - 1e-6), k) < 1 < rho(e * (1 + 1e-6), k)
                    for e, k in zip(edges, ks, strict=True))
    ok = bracketed and bool(np.all(np.diff(edges) < 0))
    return ok, (f"largest stable omega T for k = {', '.join(map(str, ks))}: "
                f"{', '.join(f'{e:.4f}' for e in edges)} (ln(1 + 2/k), bracketed to 1e-6 by "
                f"the numeric spectral radius: {bracketed})")


def fig_3_6_target_range() -> tuple[bool, str]:
    """Fig 3.6: the basin admits targets z_c in a bounded range only."""
    from symgait.walking.basins import basin, recoverable
    from symgait.walking.maps import step_map, viable_mask

    p = WalkingParams(k=K_STABLE)
    b = basin("positional", p)
    (r0, r1) = b["inequalities"]
    f0, f1 = -r0["a"][2], -r1["a"][2]
    zcs = [(l0 - l1) / (f1 - f0) for l0 in (r0["lower"], r0["upper"])
           for l1 in (r1["lower"], r1["upper"])]
    # brute force over a wide range of targets: which z_c have some viable state at z = 0
    zc = np.linspace(-5.0, 5.0, 1001)
    s = np.linspace(-0.5, 0.5, 501)
    ZC, SS = np.meshgrid(zc, s)
    X = np.column_stack([np.zeros(ZC.size), p.omega * SS.ravel(), ZC.ravel()])
    sim = viable_mask(step_map("positional", p), X, np.array([0.0]), np.array([p.w_max]),
                      50).reshape(ZC.shape).any(axis=0)
    cf = recoverable("positional", p, X).reshape(ZC.shape).any(axis=0)
    lo, hi = float(zc[sim].min()), float(zc[sim].max())
    ok = bool(np.array_equal(sim, cf) and zc[0] < lo and hi < zc[-1])
    return ok, (f"k = {K_STABLE}: viable targets (50-step simulation, z = 0 slice, z_c in "
                f"[-5, 5] m) only for z_c in [{lo:.2f}, {hi:.2f}] m, the same columns as the "
                f"closed form on this grid; the closed-form parallelogram's corners span "
                f"[{min(zcs):.3f}, {max(zcs):.3f}] m")


def ch4_offset_one_step() -> tuple[bool, str]:
    """Chapter 4: the offset basin is set after one step (LP and closed form)."""
    from symgait.walking.admissible import offset_admissible
    from symgait.walking.basins import basin

    rows = []
    ok = True
    for wm in (0.15, 0.3, 0.8, 2.0):
        p = WalkingParams(w_max=wm)
        b, ad = basin("offset", p), offset_admissible(p)
        ok &= b["steps"] == ad.steps == 1
        rows.append(f"w_max {wm:g}: {b['steps']}/{ad.steps}")
    return ok, "steps closed form/LP for non-empty basins: " + ", ".join(rows)


def ch4_positional_three_steps() -> tuple[bool, str]:
    """Chapter 4: 'the basin ... converges in only three steps' (empty basins need more)."""
    from symgait.walking.admissible import positional_admissible

    counts = {}
    for k in (0.05, 0.101, 0.15, 0.17):
        for wm in (0.15, 0.3, 0.8, 1.3):
            ad = positional_admissible(WalkingParams(k=k, w_max=wm))
            counts[(k, wm)] = (ad.steps, ad.empty)
    worst = max(counts.items(), key=lambda kv: kv[1][0])
    ok = all(s <= 3 for s, _ in counts.values())
    return ok, (f"Gilbert-Tan step counts on 16 (k, w_max): at most 3 for every non-empty "
                f"basin; the empty basin at k = {worst[0][0]}, w_max = {worst[0][1]} takes "
                f"{worst[1][0]} steps to empty (erratum corvino2024:D.steps_positional)")


#: Claims the measurements contradict (each an erratum); the check asserts the finding.
CONTRADICTED = frozenset({"Chapter 4: positional"})

_CLAIMS = {
    "Figure 3.1": fig_3_1_divergence, "Figure 3.2a": fig_3_2_semistability,
    "Figure 3.2b": fig_3_2b_backward_step, "Figure 3.3": fig_3_3_gains,
    "Figure 3.4": fig_3_4_step_time, "Figure 3.6": fig_3_6_target_range,
    "Chapter 4: offset": ch4_offset_one_step, "Chapter 4: positional": ch4_positional_three_steps,
}


def claim_key(label: str) -> str:
    """The check-id suffix of a claim: ``"Chapter 4: offset"`` -> ``"chapter_4_offset"``.

    Parameters
    ----------
    label : str
        The claim's label as listed in this module.

    Returns
    -------
    str
        Lower case, colons and dots removed or replaced, spaces as underscores.

    Examples
    --------
    >>> claim_key("Chapter 4: offset")
    'chapter_4_offset'
    """
    return label.lower().replace(":", "").replace(".", "_").replace(" ", "_")


@functools.cache
def evaluate_claims() -> dict[str, tuple[bool, str]]:
    """``label -> (holds, detail)`` for every claim of :data:`printed.CLAIMS`."""
    assert set(_CLAIMS) == set(CLAIMS), set(_CLAIMS) ^ set(CLAIMS)
    return {label: f() for label, f in _CLAIMS.items()}
