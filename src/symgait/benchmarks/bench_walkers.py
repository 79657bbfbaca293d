"""Walkers: the compiled stride, its Jacobian and a basin against SciPy ``solve_ivp`` loops.

Ours: :meth:`symgait.walkers.stridemap.StrideMap.strides` (C from end to end:
Runge-Kutta steps, event location, impact, forward-mode Jacobian), one batched
call on the same rows as the baseline, one thread (the basin: the library's
:func:`symgait.walkers.basins.basin`, as a user runs it).  Baseline: what a user
would write: ``scipy.integrate.solve_ivp`` (DOP853, rtol = atol = 1e-10) with
event location (heel strike and fall) on a NumPy right-hand side, one state
after the other (:class:`symgait.walkers.referees.ScipyStride`, plain; for the
basin with the guard's extrema as events too, without which ``solve_ivp``
misses strikes where the guard dips below zero within one of its steps, 6 of
the 10^4 states; the five-link biped's field is its CasADi closed loop called from Python, as a user
embedding our model would); the Jacobian by forward differences (n + 1
strides).  Rows: states near the gait (perturbed by 1e-3) and states that fall.
Both sides must agree: the status of every row, the states to 1e-8, the
Jacobians to forward-difference accuracy, the basin outcome of every state.
"""

from __future__ import annotations

import numpy as np

from symgait.bench import median_time, row

#: Rows of the stride benchmarks (near the gait, falling) per model.
ROWS = {"simplest": (56, 8), "compass": (56, 8), "fivelink": (12, 4)}
#: Rows of the Jacobian baseline (forward differences cost n + 1 strides each).
JAC_ROWS = {"simplest": 12, "compass": 12, "fivelink": 3}
#: Falling states (far from the gait) per model.
FALL = {"simplest": (0.6, 1.2, 0.8, 0.0), "compass": (0.9, -0.9, 3.0, 0.0),
        "fivelink": (0.15, 0.25, -0.1, -0.15, -0.25, -8.0, 8.0, 5.0, -1.1, -1.16)}


def _states(model: str, gait, rng: np.random.Generator) -> np.ndarray:
    near, far = ROWS[model]
    x = gait.fixed_point + 1e-3 * rng.standard_normal((near, len(gait.fixed_point)))
    y = np.array(FALL[model]) + 1e-2 * rng.standard_normal((far, len(gait.fixed_point)))
    return np.vstack([x, y])


def _baseline(P, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    out = [P.outcome(x) for x in X]
    return np.array([o[0] for o in out]), np.array([o[1] for o in out])


def _fd_jacobian(P, x: np.ndarray, h: float = 1e-7) -> np.ndarray:
    p0 = P(x)[0]
    return np.column_stack([(P(x + h * e)[0] - p0) / h for e in np.eye(len(x))])


def _stride_rows(model: str, reps: int) -> list[dict]:
    from symgait.walkers.poincare import find_gait
    from symgait.walkers.referees import ScipyStride
    from symgait.walkers.stridemap import parameter_vector, stride_map

    g = find_gait(model)
    sm = stride_map(model)
    p = parameter_vector(sm.info, g.params)
    X = _states(model, g, np.random.default_rng(0))
    P = ScipyStride(model, g.params, 1e-10, extrema=False)
    ours = median_time(lambda: sm.strides(X, p, threads=1), reps) / len(X)
    base = median_time(lambda: _baseline(P, X), max(1, reps // 2)) / len(X)
    b = sm.strides(X, p, threads=1)
    status, xn = _baseline(P, X)
    assert np.array_equal(b.status, status), (model, b.status, status)
    err = float(np.nanmax(np.abs(b.x_next - xn)))
    assert err < 1e-8, (model, err)
    rows = [row(f"walkers.{model}: stride only", ours, "solve_ivp DOP853 1e-10 + events, "
                "loop", base, rows=len(X), falls=int(np.sum(status == 1)),
                state_max_abs_diff=err, backend=sm.backend,
                one_call_s=median_time(lambda: sm.strides(X[:1], p), reps))]
    XJ = X[:JAC_ROWS[model]]
    ours_j = median_time(lambda: sm.strides(XJ, p, jacobian=True, threads=1), reps) / len(XJ)
    base_j = median_time(lambda: [_fd_jacobian(P, x) for x in XJ], 1) / len(XJ)
    J = sm.strides(XJ, p, jacobian=True).jacobian
    J_fd = np.array([_fd_jacobian(P, x) for x in XJ])
    jerr = float(np.max(np.abs(J - J_fd)) / np.max(np.abs(J)))
    assert jerr < 1e-3, (model, jerr)
    rows.append(row(f"walkers.{model}: stride + Jacobian", ours_j,
                    "solve_ivp DOP853 1e-10 + forward FD, loop", base_j, rows=len(XJ),
                    jacobian_rel_diff=jerr, backend=sm.backend))
    return rows


def _basin_row(quick: bool, reps: int) -> dict:
    from symgait.walkers.basins import basin
    from symgait.walkers.referees import basin_referee

    r = basin("simplest", grid=100)
    ours = median_time(lambda: basin("simplest", grid=100), reps)
    n = len(r.states)
    sub = np.sort(np.random.default_rng(1).choice(n, 1000, replace=False)) if quick \
        else np.arange(n)
    out, count = basin_referee("simplest", r.params, r.states[sub], r.fixed_point, 100, 1e-6,
                               1e-10)
    base = median_time(lambda: basin_referee("simplest", r.params, r.states[sub],
                                             r.fixed_point, 100, 1e-6, 1e-10), 1) * n / len(sub)
    assert np.array_equal(out, r.outcome[sub]), np.flatnonzero(out != r.outcome[sub])
    assert np.array_equal(count, r.strides[sub])
    return row("walkers.simplest: basin", ours,
               f"solve_ivp DOP853 1e-10 loop (x{n // len(sub)} of {len(sub)} states)", base,
               points=n, recoverable=int(r.recoverable.sum()),
               baseline_points=int(len(sub)))


def run(quick: bool) -> list[dict]:
    reps = 3 if quick else 7
    rows: list[dict] = []
    for model in ("simplest", "compass", "fivelink"):
        rows += _stride_rows(model, reps)
    rows.append(_basin_row(quick, reps))
    return rows
