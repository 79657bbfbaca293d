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
    from scipy.integrate import solve_ivp

    from symgait.walkers import checks as c

    if model == "fivelink":
        from symgait.walkers.fivelink import stride_functions

        f, imp_f, grd = stride_functions()
        gam = params["gamma"]

        def rhs(t, y):
            return np.asarray(f(y, gam)[0]).ravel()

        def imp(y):
            return np.asarray(imp_f(y, gam)[0]).ravel()

        def ev(t, y):
            return float(np.asarray(grd(y, gam))[0, 0])

        t_min, t_max = 0.05, 1.0
    elif model == "simplest":
        gam = params["gamma"]

        def rhs(t, y):
            return c.simplest_referee_rhs(y, gam)

        def imp(y):
            return c.simplest_referee_impact(y, gam)

        def ev(t, y):
            return y[1] - 2 * y[0]

        t_min, t_max = 1.0, 12.0
    else:
        gam = params["gamma"]

        def rhs(t, y):
            return c.compass_referee_rhs(y, params)

        def imp(y):
            return c.compass_referee_impact(y, params)

        def ev(t, y):
            return -(y[0] + y[1] + 2 * gam)

        t_min, t_max = 0.05, 3.0
    ev.direction, ev.terminal = 1, True

    def P(z):
        s1 = solve_ivp(rhs, (0, t_min), z, method="DOP853", rtol=1e-10, atol=1e-10)
        s = solve_ivp(rhs, (t_min, t_max), s1.y[:, -1], method="DOP853", rtol=1e-10,
                      atol=1e-10, events=ev)
        return imp(s.y_events[0][0])

    p0 = P(x)
    h = 1e-7
    return np.column_stack([(P(x + h * e) - p0) / h for e in np.eye(len(x))])


def run(quick: bool) -> list[dict]:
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
        rows.append(row(f"walkers.{model}: stride only", ours1,
                        "solve_ivp DOP853 1e-10 (one stride)", base / (len(x) + 1)))
    return rows
