"""Independent referees of the walkers: hand-typed equations and SciPy's event location.

* Garcia et al.'s printed equations of the simplest walker and the textbook
  form of the compass gait (Goswami et al.), typed in by hand, not taken from
  the derivation; the compass impact by the extended-coordinate impulse
  method (``D (qd+ - qd-) = E^T F, E qd+ = 0``) rather than angular momenta;
* :class:`ScipyStride`: one stride by SciPy's ``solve_ivp`` (DOP853) with
  event location: the same definition as the compiled stride (the first
  upward zero of the heel-strike function after ``t_min`` where a strike is
  accepted, a fall when the hip reaches the ground, none by ``t_max``), by a
  different integrator and a different event search;
* :func:`referee_gait`: fixed point by ``scipy.optimize.fsolve`` and the
  Jacobian by central differences of that stride;
* :func:`basin_referee`: the basin's definition applied stride by stride with
  :class:`ScipyStride`.

Examples
--------
>>> import numpy as np
>>> p = dict(gamma=0.05, m_H=10.0, m=5.0, a=0.5, b=0.5, g=9.81)
>>> compass_referee_rhs(np.zeros(4), p).tolist()
[0.0, 0.0, 0.0, 0.0]
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

#: Outcomes of a referee stride (the codes of :data:`symgait.walkers.compiled.STATUS`).
STRIKE, FALL, NO_STRIKE, DIVERGED = range(4)


def simplest_referee_rhs(x: np.ndarray, gamma: float) -> np.ndarray:
    """Garcia et al.'s printed equations (typed in; not from the derivation).

    Parameters
    ----------
    x : array_like
        State ``(theta, phi, thetadot, phidot)`` [rad, rad per dimensionless time].
    gamma : float
        Slope [rad].

    Returns
    -------
    numpy.ndarray
        ``xdot``, shape ``(4,)``.

    Examples
    --------
    >>> simplest_referee_rhs(np.zeros(4), 0.0).tolist()
    [0.0, 0.0, 0.0, 0.0]
    """
    th, ph, thd, _ = x
    return np.array([x[2], x[3], math.sin(th - gamma),
                     math.sin(ph) * (thd**2 - math.cos(th - gamma)) + math.sin(th - gamma)])


def simplest_referee_impact(x: np.ndarray, gamma: float) -> np.ndarray:
    """Garcia et al.'s printed heel-strike map (valid on ``phi = 2 theta``).

    Parameters
    ----------
    x : array_like
        State just before heel strike ``(theta, phi, thetadot, phidot)``.
    gamma : float
        Slope [rad] (unused: the map does not depend on it).

    Returns
    -------
    numpy.ndarray
        The state just after, shape ``(4,)``.

    Examples
    --------
    >>> simplest_referee_impact(np.array([0.2, 0.4, -0.2, 0.0]), 0.009).round(5).tolist()
    [-0.2, -0.4, -0.18421, -0.01454]
    """
    th, _, thd, _ = x
    c = math.cos(2 * th)
    return np.array([-th, -2 * th, c * thd, c * (1 - c) * thd])


def compass_referee_rhs(x: np.ndarray, p: dict) -> np.ndarray:
    """Compass gait in the textbook form (Goswami et al.), typed in by hand.

    Parameters
    ----------
    x : array_like
        State ``(theta_s, theta_ns, theta_sdot, theta_nsdot)`` [rad, rad/s].
    p : dict
        ``m``, ``m_H`` [kg], ``a``, ``b`` [m] (leg length ``a + b``), ``g`` [m/s^2].

    Returns
    -------
    numpy.ndarray
        ``xdot``, shape ``(4,)``.

    Examples
    --------
    >>> p = {"m": 5.0, "m_H": 10.0, "a": 0.5, "b": 0.5, "g": 9.81}
    >>> compass_referee_rhs(np.zeros(4), p).tolist()
    [0.0, 0.0, 0.0, 0.0]
    """
    ts, tns, tsd, tnsd = x
    m, mH, a, b, g = p["m"], p["m_H"], p["a"], p["b"], p["g"]
    l = a + b
    c, s = math.cos(ts - tns), math.sin(ts - tns)
    M = np.array([[m * a**2 + (mH + m) * l**2, -m * l * b * c], [-m * l * b * c, m * b**2]])
    C = np.array([-m * l * b * s * tnsd**2, m * l * b * s * tsd**2])
    G = np.array([-(m * a + mH * l + m * l) * g * math.sin(ts), m * b * g * math.sin(tns)])
    return np.concatenate([[tsd, tnsd], np.linalg.solve(M, -C - G)])


def _compass_points(qe: np.ndarray, p: dict) -> list[tuple[float, np.ndarray]]:
    ts, tns, xf, yf = qe
    a, b = p["a"], p["b"]
    l = a + b
    up = np.array([-np.sin(ts), np.cos(ts)])
    down = np.array([np.sin(tns), -np.cos(tns)])
    foot = np.array([xf, yf])
    hip = foot + l * up
    return [(p["m"], foot + a * up), (p["m_H"], hip), (p["m"], hip + b * down),
            (0.0, hip + l * down)]


def complex_step_jac(fun: Callable[[np.ndarray], np.ndarray], x: np.ndarray) -> np.ndarray:
    """Jacobian of ``fun`` at ``x`` by complex steps (step 1e-30, exact to rounding).

    Parameters
    ----------
    fun : callable
        ``fun(z) -> array``, analytic and written to accept complex ``z``.
    x : numpy.ndarray
        The point, shape ``(n,)``.

    Returns
    -------
    numpy.ndarray
        Shape ``(m, n)``.

    Examples
    --------
    >>> complex_step_jac(lambda z: np.array([z[0] * z[1], np.sin(z[0])]), np.array([0.0, 2.0]))
    array([[2., 0.],
           [1., 0.]])
    """
    h = 1e-30
    cols = []
    for k in range(len(x)):
        z = x.astype(complex)
        z[k] += 1j * h
        cols.append(np.imag(fun(z)) / h)
    return np.column_stack(cols)


def compass_referee_impact(x: np.ndarray, p: dict) -> np.ndarray:
    """Heel strike by the extended-coordinate impulse method, then relabelling.

    Parameters
    ----------
    x : array_like
        State just before heel strike ``(theta_s, theta_ns, theta_sdot, theta_nsdot)``.
    p : dict
        ``m``, ``m_H``, ``a``, ``b`` as for :func:`compass_referee_rhs`.

    Returns
    -------
    numpy.ndarray
        The state just after (legs relabelled), shape ``(4,)``.

    Examples
    --------
    >>> p = {"m": 5.0, "m_H": 10.0, "a": 0.5, "b": 0.5, "g": 9.81}
    >>> compass_referee_impact(np.array([0.2, -0.2, -1.0, 0.5]), p).round(5).tolist()
    [-0.2, 0.2, -1.01083, -0.86207]
    """
    qe = np.array([x[0], x[1], 0.0, 0.0])
    qde = np.array([x[2], x[3], 0.0, 0.0])
    pts = _compass_points(qe, p)
    D = np.zeros((4, 4))
    for k, (mass, _) in enumerate(pts):
        J = complex_step_jac(lambda z, k=k: _compass_points(z, p)[k][1], qe)
        D += mass * J.T @ J
    E = complex_step_jac(lambda z: _compass_points(z, p)[3][1], qe)
    A = np.block([[D, -E.T], [E, np.zeros((2, 2))]])
    sol = np.linalg.solve(A, np.concatenate([D @ qde, np.zeros(2)]))
    return np.array([x[1], x[0], sol[1], sol[0]])


class StrideFailed(Exception):
    """A referee stride that did not end in a heel strike (``status`` says how)."""

    def __init__(self, status: int, t: float) -> None:
        super().__init__(f"status {status} at t = {t}")
        self.status, self.t = status, t


def _referee_pieces(model: str, params: dict) -> dict[str, Any]:
    """Right-hand side, guard, acceptance, hip height, impact and times of ``model``."""
    gam = params["gamma"]
    if model == "fivelink":
        # its compiled closed-loop field: the controller is a design, not a law of physics
        # to re-derive; integrator and event search are SciPy's
        from symgait.walkers.fivelink import stride_functions

        f, imp_f, grd = stride_functions()

        def g3(y: np.ndarray) -> np.ndarray:
            return np.asarray(grd(y, gam), dtype=float).ravel()

        import casadi as ca

        x = ca.SX.sym("x", 10)
        rate = ca.Function("rate", [x], [ca.dot(ca.gradient(grd(x, gam)[0], x), f(x, gam)[0])])
        return {"rhs": lambda t, y: np.asarray(f(y, gam)[0]).ravel(),
                "impact": lambda y: np.asarray(imp_f(y, gam)[0]).ravel(),
                "guard": lambda y: g3(y)[0], "accept": lambda y: g3(y)[1],
                "hip": lambda y: g3(y)[2], "rate": lambda y: float(rate(y)),
                "t_min": 0.05, "t_max": 3.0}
    if model == "simplest":
        return {"rhs": lambda t, y: simplest_referee_rhs(y, gam),
                "impact": lambda y: simplest_referee_impact(y, gam),
                "guard": lambda y: y[1] - 2 * y[0], "accept": lambda y: y[0],
                "hip": lambda y: math.cos(y[0]), "rate": lambda y: y[3] - 2 * y[2],
                "t_min": 0.3, "t_max": 12.0}
    l = params["a"] + params["b"]
    return {"rhs": lambda t, y: compass_referee_rhs(y, params),
            "impact": lambda y: compass_referee_impact(y, params),
            "guard": lambda y: -(y[0] + y[1] + 2 * gam), "accept": lambda y: y[0] + gam,
            "hip": lambda y: l * math.cos(y[0] + gam), "rate": lambda y: -(y[2] + y[3]),
            "t_min": 0.05, "t_max": 3.0}


class ScipyStride:
    """One stride by SciPy: ``solve_ivp`` (DOP853, ``rtol = atol = tol``) with event location.

    Calling it returns ``(x_next, T, x_minus)`` or raises :class:`StrideFailed`;
    :meth:`outcome` returns ``(status, x_next, T, x_minus)``.  The heel strike
    is the first upward zero of the guard after ``t_min`` at which the strike
    is accepted; the hip reaching the ground is a fall; none by ``t_max``: no
    strike; a failed integration or a non-finite state: diverged.

    ``solve_ivp`` sees an event only as a sign change between its steps, so
    a guard that dips below zero and comes back (or rises above it and falls
    back) within one step would be missed.  The extrema of the guard are
    therefore events too (zeros of its rate, not terminal): between the
    step's start, its extrema and its end the guard is monotone, and every
    crossing is found on the dense output (``brentq``).  ``extrema=False``
    leaves that out: the plain stride a user would write (the benchmarks'
    baseline of one stride).  ``rhs`` and ``guard`` are the right-hand side
    ``(t, y)`` and heel-strike function.
    """

    def __init__(self, model: str, params: dict, tol: float = 1e-13, *,
                 extrema: bool = True) -> None:
        self.model, self.params, self.tol, self.extrema = model, dict(params), tol, extrema
        pc = _referee_pieces(model, params)
        self.pieces = pc
        self.rhs = pc["rhs"]
        self.t_min, self.t_max = pc["t_min"], pc["t_max"]

        def strike(t: float, y: np.ndarray) -> float:
            return pc["guard"](y)

        def fall(t: float, y: np.ndarray) -> float:
            return pc["hip"](y)

        def turn(t: float, y: np.ndarray) -> float:
            return pc["rate"](y)

        def leave(t: float, y: np.ndarray) -> float:
            return pc["guard"](y)

        strike.terminal, strike.direction = True, 1  # type: ignore[attr-defined]
        fall.terminal, fall.direction = True, -1  # type: ignore[attr-defined]
        leave.terminal, leave.direction = True, -1  # type: ignore[attr-defined]
        self._strike, self._fall, self._turn, self._leave = strike, fall, turn, leave

    def guard(self, t: float, y: np.ndarray) -> float:
        """The heel-strike function.

        Parameters
        ----------
        t : float
            Time (unused; the solver's event signature).
        y : numpy.ndarray
            State.

        Returns
        -------
        float
            The heel-strike function (crosses 0 upwards at a strike).
        """
        return float(self.pieces["guard"](y))

    def _solve(self, t0: float, t1: float, y0: np.ndarray, events: list) -> Any:
        from scipy.integrate import solve_ivp

        events = self._kept(events)
        return solve_ivp(self.rhs, (t0, t1), y0, method="DOP853", rtol=self.tol, atol=self.tol,
                         events=events, dense_output=self.extrema)

    def _first_strike(self, s: Any, t_lo: float, struck: bool) -> tuple[float, np.ndarray] | None:
        """The first accepted upward crossing of the guard in a solution segment, if any."""
        from scipy.optimize import brentq

        g = self.pieces["guard"]
        t_end = float(s.t[-1])
        if not self.extrema:  # only the terminal event
            ye = s.y_events[0][0] if struck else None
            ok = struck and s.t_events[0][0] >= self.t_min and self.pieces["accept"](ye) < 0
            return (float(s.t_events[0][0]), ye) if ok else None
        turns = sorted(float(t) for t in s.t_events[-1] if t_lo < t < t_end)
        ts = [t_lo, *turns, t_end]
        gs = [g(s.sol(t)) for t in ts]
        if struck:
            gs[-1] = max(gs[-1], 0.0)
        for i in range(len(ts) - 1):
            if not gs[i] < 0 <= gs[i + 1]:
                continue
            if struck and i == len(ts) - 2:
                root, ye = float(s.t_events[0][0]), s.y_events[0][0]
            elif gs[i + 1] == 0:
                root, ye = ts[i + 1], s.sol(ts[i + 1])
            else:
                root = brentq(lambda t: g(s.sol(t)), ts[i], ts[i + 1], xtol=1e-15, rtol=1e-15)
                ye = s.sol(root)
            if root >= self.t_min and self.pieces["accept"](ye) < 0:
                return root, ye
        return None

    def _segment(self, t: float, y: np.ndarray, mode: str) -> tuple[Any, list]:
        """Integrate from ``t`` to ``t_max``; ``mode`` ``"look"`` (strike event on), ``"pass"``
        (after a crossing that was not accepted: with extrema, scan only; plain, wait for the
        guard to go below zero again)."""
        if mode == "look":
            events = [self._strike, self._fall, self._turn]
        elif self.extrema:
            events = [self._fall, self._turn]
        else:
            events = [self._leave, self._fall]
        return self._solve(t, self.t_max, y, events), events

    def outcome(self, x0: Any) -> tuple[int, np.ndarray, float, np.ndarray]:
        """``(status, x_next, T, x_minus)`` of the stride from ``x0`` (NaN where failed).

        Parameters
        ----------
        x0 : array_like
            State just after heel strike.

        Returns
        -------
        status : int
            ``STRIKE``, ``FALL``, ``NO_STRIKE`` or ``DIVERGED`` (0 to 3).
        x_next : numpy.ndarray
            The state after the next heel strike and impact.
        T : float
            Stride time (when the stride failed: the time it failed at).
        x_minus : numpy.ndarray
            The state just before the impact.
        """
        nan = np.full(len(x0), np.nan)
        y = np.asarray(x0, dtype=float)
        if not np.all(np.isfinite(y)):
            return DIVERGED, nan, 0.0, nan
        s, events = self._solve(0.0, self.t_min, y, [self._fall]), [self._fall]
        t, mode = 0.0, "before"
        while True:
            if s.status == -1 or not np.all(np.isfinite(s.y[:, -1])):
                return DIVERGED, nan, float(s.t[-1]), nan
            fired = {id(e): len(s.t_events[i]) > 0 for i, e in enumerate(self._kept(events))}
            if mode != "before" and (mode == "look" or self.extrema):
                hit = self._first_strike(s, t, fired.get(id(self._strike), False))
                if hit is not None:
                    return STRIKE, self.pieces["impact"](hit[1]), hit[0], hit[1]
            if fired.get(id(self._fall)):
                return FALL, nan, float(s.t[-1]), nan
            if s.t[-1] >= self.t_max:
                return NO_STRIKE, nan, self.t_max, nan
            t, y = float(s.t[-1]), s.y[:, -1]
            # reached t_min, passed a crossing that is not accepted, or left the ground again
            mode = "pass" if mode == "look" else "look"
            s, events = self._segment(t, y, mode)

    def _kept(self, events: list) -> list:
        return events if self.extrema else [e for e in events if e is not self._turn]

    def __call__(self, x0: Any) -> tuple[np.ndarray, float, np.ndarray]:
        status, xn, T, xm = self.outcome(x0)
        if status != STRIKE:
            raise StrideFailed(status, T)
        return xn, T, xm


def scipy_stride(model: str, params: dict, tol: float = 1e-13, *,
                 extrema: bool = False) -> ScipyStride:
    """The SciPy referee stride of ``model`` (:class:`ScipyStride`; plain by default: near a
    gait the guard has no dips within a step).

    Parameters
    ----------
    model : str
        ``"simplest"`` or ``"compass"``.
    params : dict
        Parameter overrides.
    tol : float, optional
        ``rtol`` and ``atol`` of DOP853 (default 1e-13).
    extrema : bool, optional
        Also locate the guard's extrema, so a strike hidden between two
        samples of a dipping guard is found (default False).

    Returns
    -------
    ScipyStride
    """
    return ScipyStride(model, params, tol, extrema=extrema)


def referee_gait(model: str, params: dict, guess: np.ndarray, tol: float = 1e-13
                 ) -> tuple[np.ndarray, np.ndarray, float]:
    """Fixed point, multipliers and period by SciPy (:func:`scipy_stride`, fsolve, central
    differences).

    Parameters
    ----------
    model : str
        ``"simplest"`` or ``"compass"``.
    params : dict
        Parameter overrides.
    guess : numpy.ndarray
        Full state just after heel strike near the gait.
    tol : float, optional
        Integrator and ``fsolve`` tolerance (default 1e-13).

    Returns
    -------
    fixed_point : numpy.ndarray
        The state just after heel strike.
    multipliers : numpy.ndarray
        Complex, sorted by decreasing modulus (central differences, step 1e-6).
    period : float
        The stride time.

    Raises
    ------
    StrideFailed
        If a stride on the way fails (no convergence is not detected: check
        the fixed point).
    """
    from scipy.optimize import fsolve

    from symgait.walkers.fixedpoint import sorted_eigvals

    P = scipy_stride(model, params, tol)
    xs = fsolve(lambda z: P(z)[0] - z, guess, xtol=tol)
    h = 1e-6
    J = np.column_stack([(P(xs + h * e)[0] - P(xs - h * e)[0]) / (2 * h)
                         for e in np.eye(len(xs))])
    return xs, sorted_eigvals(J), P(xs)[1]




def basin_referee(model: str, params: dict, states: np.ndarray, fixed_point: np.ndarray,
                  strides: int = 100, tol: float = 1e-6, ode_tol: float = 1e-12
                  ) -> tuple[np.ndarray, np.ndarray]:
    """Outcome codes and stride counts of each state by :class:`ScipyStride`, one by one.

    The definition of :func:`symgait.walkers.basins.iterate`: converged when
    within ``tol`` of ``fixed_point`` (max norm, before the first stride too),
    failed when a stride does not end in a heel strike; codes 0 converged,
    1 fall, 2 no strike, 3 diverged, 4 not converged within ``strides``.

    Parameters
    ----------
    model : str
        ``"simplest"`` or ``"compass"``.
    params : dict
        Parameter overrides.
    states : numpy.ndarray
        Shape ``(n, dim)``: full states just after heel strike.
    fixed_point : numpy.ndarray
        The gait's state.
    strides : int, optional
        Largest number of strides (default 100).
    tol : float, optional
        Convergence distance (default 1e-6).
    ode_tol : float, optional
        Integrator tolerance (default 1e-12).

    Returns
    -------
    outcome : numpy.ndarray
        Shape ``(n,)``, int8 codes as above.
    count : numpy.ndarray
        Shape ``(n,)``, int64: strides taken.
    """
    P = ScipyStride(model, params, ode_tol)
    x_star = np.asarray(fixed_point, dtype=float)
    out = np.full(len(states), 4, dtype=np.int8)
    count = np.full(len(states), strides, dtype=np.int64)
    for i, x0 in enumerate(np.asarray(states, dtype=float)):
        x = x0
        for k in range(strides + 1):
            if np.max(np.abs(x - x_star)) < tol:
                out[i], count[i] = 0, k
                break
            if k == strides:
                break
            status, x, _, _ = P.outcome(x)
            if status != STRIKE:
                out[i], count[i] = status, k + 1
                break
    return out, count
