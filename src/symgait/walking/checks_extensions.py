"""Checks of the basins beyond the thesis: sagittal, 4-D and 5-D; bounded disturbances.

Closed forms (:mod:`symgait.walking.derive_extensions`) against the Gilbert-Tan LP
(:mod:`symgait.walking.admissible`, robust version for disturbances) and against
simulation: the numeric maps for the nominal basins; for the robust basins the walk is
composed step by step from first principles (:func:`symgait.walking.maps.compose_step`)
with random error sequences and with *every* vertex sequence of the error box over the
first steps (a linear constraint is extreme at a vertex, so this finds the worst case
without using the tightening formula).
"""

from __future__ import annotations

import numpy as np

from symgait.verify.checks import CheckResult, check
from symgait.walking.params import WalkingParams

M = "walking"


def _states_around(m, rng: np.random.Generator, n: int, spread: float = 1.0) -> np.ndarray:
    """Random states around the fixed point, wide enough to cross every boundary."""
    fp = m.fixed_point()
    scale = np.where(np.isin(m.state_names, ("xdot", "zdot")), 0.4, 0.08) * spread
    return fp + rng.normal(size=(n, len(fp))) * scale


def _boundary_distance(ad, X: np.ndarray) -> np.ndarray:
    """Distance in a.x of each state to the nearest bound of the LP set's inequalities."""
    if not ad.inequalities:
        return np.full(X.shape[0], np.inf)
    return np.min([np.minimum(np.abs(X @ q.a - q.lower), np.abs(X @ q.a - q.upper))
                   for q in ad.inequalities], axis=0)


@check(M)
def extended_basins() -> list[CheckResult]:
    """Sagittal, 4-D and 5-D closed forms vs the LP set and 60-step simulation."""
    from symgait.walking.admissible import step_admissible
    from symgait.walking.basins import extended_recoverable, extended_steps
    from symgait.walking.maps import step_map, viable_mask

    rng = np.random.default_rng(23)
    cases = [("offset_x", "offset", lm, WalkingParams()) for lm in (0.3, 0.55, 0.7, 1.0)]
    cases += [("offset_4d", "offset", lm, WalkingParams(w_max=wm))
              for lm, wm in ((0.7, 0.8), (0.55, 0.3), (0.3, 0.8), (0.7, 0.1))]
    cases += [("positional_xz", "positional_xz", lm, WalkingParams(k=k, w_max=wm))
              for lm, k, wm in ((0.7, 0.101, 0.8), (0.55, 0.05, 0.3), (0.7, 0.17, 1.3),
                                (0.3, 0.101, 0.8), (1.0, 0.05, 0.15))]
    bad_lp, bad_sim, bad_steps, n = 0, 0, 0, 0
    for kind, ctrl, lm, p in cases:
        m = step_map(ctrl, p)
        X = _states_around(m, rng, 6_000)
        lo, hi = np.array([0.0, 0.0]), np.array([lm, p.w_max])
        if kind == "offset_x":  # the 4-D map with the width unconstrained
            X[:, 2:] = m.fixed_point()[2:]
            hi[1] = 1e3
            ad = step_admissible("offset", WalkingParams(w_max=1e3), l_max=lm)
            closed = extended_recoverable(kind, p, lm, X[:, :2])
        else:
            ad = step_admissible(ctrl, p, l_max=lm)
            closed = extended_recoverable(kind, p, lm, X)
        sim = viable_mask(m, X, lo, hi, 60)
        clear = _boundary_distance(ad, X) > 1e-9
        bad_lp += int(np.sum((closed != ad.contains(X)) & clear))
        bad_sim += int(np.sum((closed != sim) & clear))
        bad_steps += int(extended_steps(kind, p, lm) != ad.steps)
        n += X.shape[0]
    return [
        CheckResult(f"{M}.extended.vs_lp", M, f"basins beyond the thesis (sagittal, 4-D, 5-D; "
                    f"{len(cases)} cases incl. empty ones): closed form vs Gilbert-Tan LP "
                    f"set on {n} random states (disagreements off the boundary)", 0, bad_lp,
                    bad_lp, 0),
        CheckResult(f"{M}.extended.vs_simulation", M, "the same states: closed form vs "
                    "60-step simulation of the numeric map (disagreements off the boundary)",
                    0, bad_sim, bad_sim, 0),
        CheckResult(f"{M}.extended.steps", M, "step counts D.steps_offset_x / D.steps_4d / "
                    "D.steps_xz vs the LP's", 0, bad_steps, bad_steps, 0),
    ]


def _brackets(controller: str, p: WalkingParams, dmax: float) -> int:
    """1 unless the robust LP set is non-empty just below ``dmax`` and empty just above."""
    from symgait.walking.admissible import step_admissible

    below = step_admissible(controller, p, delta=dmax * (1 - 1e-6)).empty
    above = step_admissible(controller, p, delta=dmax * (1 + 1e-6)).empty
    return int(below or not above)


@check(M)
def robust_closed_forms() -> list[CheckResult]:
    """Robust strip and delta_max (offset), delta_max (positional) vs the robust LP."""
    from symgait.walking.admissible import step_admissible
    from symgait.walking.basins import robust_delta_max, robust_offset

    err, bad_empty, n = 0.0, 0, 0
    bad_dmax = 0
    for p in (WalkingParams(), WalkingParams(w_max=0.3), WalkingParams(b_z=0.02, T=0.3,
                                                                      w_max=0.2)):
        dmax = robust_offset(p, 0.0)["delta_max"]
        for frac in (0.0, 0.6, 1.5):  # the edge itself: _brackets below
            d = frac * dmax
            cf = robust_offset(p, d)
            ad = step_admissible("offset_z", p, delta=d)
            n += 1
            bad_empty += int(cf["empty"] != ad.empty)
            if not ad.empty and not cf["empty"]:
                (q,) = ad.inequalities
                err = max(err, abs(q.lower - cf["lower"]), abs(q.upper - cf["upper"]))
        bad_dmax += _brackets("offset_z", p, dmax)
    for k, wm in ((0.05, 0.8), (0.101, 0.8), (0.15, 0.8), (0.17, 1.4), (0.03, 0.5)):
        p = WalkingParams(k=k, w_max=wm)  # D* < 0, > 0 and close to 1; w* < w_max
        bad_dmax += _brackets("positional", p, robust_delta_max("positional", p))
    return [
        CheckResult(f"{M}.robust.offset.strip", M, f"robust strip under |d| <= delta (closed "
                    f"form D.robust_strip_offset) vs robust LP, {n} (parameters, delta) cases "
                    "(max difference of the bounds, m)", "closed form", "LP", err, 1e-10),
        CheckResult(f"{M}.robust.offset.empty", M, "emptiness, closed form vs robust LP "
                    "(disagreements)", 0, bad_empty, bad_empty, 0),
        CheckResult(f"{M}.robust.delta_max", M, "D.delta_max_offset (3 parameter sets) and "
                    "D.delta_max_positional (5 gains, D* of both signs) bracket the robust "
                    "LP's emptiness: non-empty at (1 - 1e-6) delta_max, empty at (1 + 1e-6) "
                    "delta_max (failures)", 0, bad_dmax, bad_dmax, 0),
    ]


@check(M)
def robust_basins_vs_disturbed_walks() -> list[CheckResult]:
    """Robust LP sets vs walks with random, random-vertex and all vertex error sequences."""
    from symgait.walking.admissible import step_admissible
    from symgait.walking.maps import step_map
    from symgait.walking.referees import random_violations, vertex_violations

    rng = np.random.default_rng(5)
    unsafe, missed, n_in, n_out = 0, 0, 0, 0
    K = 7  # all 2^K vertex sequences of the first K steps
    cases = [("offset_z", WalkingParams(), 0.004), ("offset_z", WalkingParams(w_max=0.3), 0.007),
             ("positional", WalkingParams(k=0.101), 0.002),
             ("positional", WalkingParams(k=0.101), 0.005),
             ("positional", WalkingParams(k=0.05, w_max=0.3), 0.003)]
    for ctrl, p, d in cases:
        m = step_map(ctrl, p)
        rob = step_admissible(ctrl, p, delta=d)
        nom = step_admissible(ctrl, p)
        assert rob.steps is not None and rob.steps < K, (ctrl, rob.steps)
        X = _states_around(m, rng, 1500, 0.5)
        clear = (_boundary_distance(rob, X) > 1e-9) & (_boundary_distance(nom, X) > 1e-9)
        X = X[clear]
        inside = rob.contains(X)
        lo, hi = np.array([0.0]), np.array([p.w_max])
        viol = vertex_violations(ctrl, p, X, d, K, lo, hi)
        viol |= random_violations(ctrl, p, X, d, 40, lo, hi, 20, rng, vertices=False)
        viol |= random_violations(ctrl, p, X, d, 40, lo, hi, 20, rng, vertices=True)
        unsafe += int(np.sum(inside & viol))
        missed += int(np.sum(~inside & ~viol))
        n_in += int(inside.sum())
        n_out += int((~inside).sum())
    return [
        CheckResult(f"{M}.robust.safe", M, f"{len(cases)} (controller, delta) cases: states "
                    f"in the robust LP set ({n_in}) violating 0 < width < w_max under some "
                    f"error sequence (all 2^{K} vertex sequences, 20 uniform and 20 random-"
                    "vertex sequences of 40 steps each)", 0, unsafe, unsafe, 0),
        CheckResult(f"{M}.robust.sharp", M, f"states outside the robust set ({n_out}) for "
                    f"which no vertex sequence of {K} steps (nor a random one) violates: the "
                    "set is not conservative", 0, missed, missed, 0),
    ]
