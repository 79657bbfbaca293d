"""One stride plus its Jacobian: compiled RK4 + AD against SciPy solve_ivp + finite differences.

Ours: the event-located stride map and its exact Jacobian from the generated,
compiled CasADi functions (``symgait.walkers.poincare``).  Baseline: what a
user would write: ``scipy.integrate.solve_ivp`` (DOP853, rtol = atol = 1e-10,
event location) on a NumPy right-hand side (the five-link biped: its CasADi
closed-loop field called from Python, as a user embedding our model would),
Jacobian by forward differences (n + 1 strides).  Both at the period-one gait.
"""

from __future__ import annotations

import numpy as np

from symgait.bench import median_time, row


def _scipy_stride_and_jac(model: str, x: np.ndarray, params: dict) -> np.ndarray:
    """The baseline: one SciPy stride (tolerance 1e-10) and n more for forward differences."""
    from symgait.walkers.checks import scipy_stride

    P = scipy_stride(model, params, 1e-10)
    p0 = P(x)[0]
    h = 1e-7
    return np.column_stack([(P(x + h * e)[0] - p0) / h for e in np.eye(len(x))])


def run(quick: bool) -> list[dict]:
    from symgait.walkers.checks import scipy_stride
    from symgait.walkers.poincare import find_gait, parameter_vector, stride_map

    rows = []
    reps = 3 if quick else 7
    for model in ("simplest", "compass", "fivelink"):
        g = find_gait(model)
        sm = stride_map(model)
        p = parameter_vector(sm.info, g.params)
        x = g.fixed_point
        ours = median_time(lambda sm=sm, x=x, p=p: sm(x, p), reps)
        J_ref = _scipy_stride_and_jac(model, x, g.params)
        base = median_time(lambda model=model, x=x, g=g: _scipy_stride_and_jac(model, x, g.params),
                           reps)
        rows.append(row(f"walkers.{model}: stride + Jacobian", ours,
                        "solve_ivp DOP853 1e-10 + forward FD", base,
                        jacobian_max_abs_diff=float(np.max(np.abs(J_ref - g.jacobian))),
                        backend=sm.backend))
        # one stride without the Jacobian
        ours1 = median_time(lambda sm=sm, x=x, p=p: sm.step_only(x, p), reps)
        P = scipy_stride(model, g.params, 1e-10)
        base1 = median_time(lambda P=P, x=x: P(x), reps)
        rows.append(row(f"walkers.{model}: stride only", ours1,
                        "solve_ivp DOP853 1e-10 (one stride)", base1))
    return rows
