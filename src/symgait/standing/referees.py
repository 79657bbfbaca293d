"""Numeric referees of the torque bounds: direct from the constraint functions.

Three ways that never use the closed forms: (1) each constraint is affine in
tau once theta and thetadot are fixed, so two evaluations of the numeric
mechanics (:mod:`symgait.standing.dynamics`) give its line and the feasible
interval is the intersection of half-lines; (2) brute force: evaluate every
constraint on a dense grid of torques; (3) a linear programme (scipy HiGHS)
minimising and maximising tau subject to the constraints.
"""

from __future__ import annotations

import numpy as np

from symgait.standing.dynamics import constraint_values
from symgait.standing.params import StandingParams

NAMES = ("lift", "slip_posterior", "slip_anterior", "cop_heel", "cop_toe")


def constraint_lines(theta, thetadot, params: StandingParams):
    """Slopes ``A`` and offsets ``B`` of ``g_i(tau) = A_i tau + B_i`` (last axis: constraint).

    Parameters
    ----------
    theta, thetadot : array_like
        States [rad, rad/s] (broadcast together).
    params : StandingParams
        The parameters.

    Returns
    -------
    A, B : numpy.ndarray
        Shape ``(*broadcast shape, 5)``: slope [per N m] and offset of each
        constraint of :data:`NAMES`, from the numeric mechanics evaluated at
        tau = 0 and tau = 1 (the constraints are affine in tau).

    Examples
    --------
    >>> from symgait.standing.params import StandingParams
    >>> A, B = constraint_lines([0.0, 0.1], [0.0, 0.0], StandingParams.table33())
    >>> A.shape, B.shape
    ((2, 5), (2, 5))
    """
    g0 = constraint_values(theta, thetadot, 0.0, params)
    g1 = constraint_values(theta, thetadot, 1.0, params)
    A = np.stack([g1[k] - g0[k] for k in NAMES], axis=-1)
    B = np.stack([g0[k] for k in NAMES], axis=-1)
    return A, B


def feasible_interval(theta, thetadot, params: StandingParams, rel_tol: float = 1e-12,
                      binding: bool = False):
    """Feasible torque interval ``(lower, upper, feasible)`` from the constraint lines.

    A constraint whose slope is below ``rel_tol`` times its natural scale
    does not involve tau: it is met or violated whatever the torque.

    Parameters
    ----------
    theta, thetadot : array_like
        States [rad, rad/s].
    params : StandingParams
        The parameters.
    rel_tol : float
        Relative slope below which a constraint is tau-free.
    binding : bool
        Also return the constraint that sets each side (``"none"`` where unbounded).

    Returns
    -------
    tuple of numpy.ndarray
        ``(lower, upper, feasible)`` (and ``binding_lower, binding_upper``).

    Examples
    --------
    >>> from symgait.standing.params import StandingParams
    >>> lo, up, ok = feasible_interval(0.0, 0.0, StandingParams.table33())
    >>> bool(ok), round(float(up), 2)
    (True, 38.97)
    """
    A, B = constraint_lines(theta, thetadot, params)
    p = params
    scale = np.array([p.m * p.r / p.M, p.m * p.r / p.M, p.m * p.r / p.M, 1.0, 1.0])
    regular = np.abs(A) > rel_tol * scale
    with np.errstate(divide="ignore", invalid="ignore"):
        root = np.where(regular, -B / np.where(regular, A, 1.0), 0.0)
    lower = np.max(np.where(regular & (A > 0), root, -np.inf), axis=-1)
    upper = np.min(np.where(regular & (A < 0), root, np.inf), axis=-1)
    ok_singular = np.all(regular | (B >= 0), axis=-1)
    feasible = ok_singular & (lower <= upper)
    if not binding:
        return lower, upper, feasible
    names = np.array(NAMES + ("none",))
    lo_c = np.where(regular & (A > 0), root, -np.inf)
    up_c = np.where(regular & (A < 0), root, np.inf)
    li = np.where(np.isneginf(lower), len(NAMES), np.argmax(lo_c, axis=-1))
    ui = np.where(np.isposinf(upper), len(NAMES), np.argmin(up_c, axis=-1))
    return lower, upper, feasible, names[li], names[ui]


def interval_gap(theta, thetadot, params: StandingParams, constraints: tuple[str, ...]):
    """Upper minus lower bound of the torque interval of ``constraints`` alone (numeric).

    ``-inf`` where one of them is violated whatever the torque; ``+inf`` where a side is
    unbounded.  Only the constraint lines of the numeric mechanics are used.

    Parameters
    ----------
    theta, thetadot : array_like
        States [rad, rad/s] (broadcast together).
    params : StandingParams
        The parameters.
    constraints : tuple of str
        Names from :data:`NAMES` (e.g. the friction pair
        ``("slip_posterior", "slip_anterior")``).

    Returns
    -------
    numpy.ndarray
        Width of the torque interval [N m], the broadcast shape of the states.

    Examples
    --------
    >>> from symgait.standing.params import StandingParams
    >>> gap = interval_gap(0.0, 0.0, StandingParams.table33(), ("slip_posterior", "slip_anterior"))
    >>> round(float(gap), 3)
    986.975
    """
    A, B = constraint_lines(theta, thetadot, params)
    idx = [NAMES.index(k) for k in constraints]
    A, B = A[..., idx], B[..., idx]
    p = params
    scale = np.array([(p.m * p.r / p.M if k in NAMES[:3] else 1.0) for k in constraints])
    regular = np.abs(A) > 1e-12 * scale
    with np.errstate(divide="ignore", invalid="ignore"):
        root = np.where(regular, -B / np.where(regular, A, 1.0), 0.0)
    lo = np.max(np.where(regular & (A > 0), root, -np.inf), axis=-1)
    up = np.min(np.where(regular & (A < 0), root, np.inf), axis=-1)
    return np.where(np.all(regular | (B >= 0), axis=-1), up - lo, -np.inf)


def critical_velocity(theta, params: StandingParams, constraints: tuple[str, ...],
                      thetadot_max: float = 50.0, iterations: int = 80) -> np.ndarray:
    """Largest ``thetadot >= 0`` at which ``constraints`` leave a torque interval.

    Vectorised over ``theta``.  The ground reactions are affine in ``thetadot**2`` at a
    fixed angle and torque, so the interval's width usually is too: the root is taken from
    two evaluations and then *verified* with two more, just inside (interval non-empty) and
    just outside (empty) by a relative 1e-9; angles where the verification fails are found
    by bisection on ``[0, thetadot_max]`` instead.  Assumes one sign change of
    :func:`interval_gap` in ``|thetadot|`` (true for the friction pair and the COP pair).
    ``nan`` where the interval is empty already at rest.

    Parameters
    ----------
    theta : array_like
        Angles [rad]; flattened to 1-D.
    params : StandingParams
        The parameters.
    constraints : tuple of str
        Names from :data:`NAMES` whose joint interval is tested.
    thetadot_max : float, optional
        Upper end of the bisection bracket [rad/s] (default 50).
    iterations : int, optional
        Bisection steps where the closed-form root fails verification
        (default 80).

    Returns
    -------
    numpy.ndarray
        Critical velocity [rad/s] per angle, 1-D.

    Examples
    --------
    >>> from symgait.standing.params import StandingParams
    >>> p = StandingParams.table33()
    >>> v = critical_velocity([0.0], p, ("slip_posterior", "slip_anterior"))
    >>> round(float(v[0]), 9) == round(((p.m + p.m_f) * p.g / (p.m * p.r)) ** 0.5, 9)
    True
    """
    th = np.atleast_1d(np.asarray(theta, dtype=float))
    g0 = interval_gap(th, np.zeros_like(th), params, constraints)
    g1 = interval_gap(th, np.ones_like(th), params, constraints)
    with np.errstate(divide="ignore", invalid="ignore"):
        q = np.where(np.isfinite(g0 - g1) & (g0 > g1), g0 / (g0 - g1), np.nan)
    v = np.sqrt(np.clip(q, 0.0, None))
    ok = (np.isfinite(v)
          & (interval_gap(th, v * (1 - 1e-9), params, constraints) >= 0)
          & (interval_gap(th, v * (1 + 1e-9) + 1e-300, params, constraints) < 0))
    need = (g0 >= 0) & ~ok
    if need.any():
        lo = np.zeros(int(need.sum()))
        hi = np.full_like(lo, thetadot_max)
        for _ in range(iterations):
            mid = 0.5 * (lo + hi)
            inside = interval_gap(th[need], mid, params, constraints) >= 0
            lo = np.where(inside, mid, lo)
            hi = np.where(inside, hi, mid)
        v[need] = 0.5 * (lo + hi)
    return np.where(g0 >= 0, v, np.nan)


def brute_force_interval(theta: float, thetadot: float, params: StandingParams,
                         tau_range: tuple[float, float] = (-3000.0, 3000.0), n: int = 200_001):
    """Feasible torques on a dense grid: ``(min, max, any)`` of those meeting all constraints.

    Uses the centre of pressure itself (``0 <= x_cop <= L_f`` with
    ``F_gy > 0``), not the multiplied-out form.

    Parameters
    ----------
    theta, thetadot : float
        The state [rad, rad/s].
    params : StandingParams
        The parameters.
    tau_range : tuple of float, optional
        Torque range searched [N m] (default +-3000).
    n : int, optional
        Grid points over ``tau_range`` (default 200001); the answer is exact to
        the grid spacing.

    Returns
    -------
    tuple of (float, float, bool)
        ``(lowest, highest, True)`` feasible grid torques [N m], or
        ``(nan, nan, False)`` when no grid torque meets every constraint.

    Examples
    --------
    >>> from symgait.standing.params import StandingParams
    >>> lo, hi, ok = brute_force_interval(0.05, 0.1, StandingParams.table33(), n=20_001)
    >>> ok, round(lo), round(hi)
    (True, -158, 41)
    """
    from symgait.standing.dynamics import ground_reactions

    taus = np.linspace(*tau_range, n)
    F_gx, F_gy, x_cop = ground_reactions(theta, thetadot, taus, params)
    ok = (F_gy > 0) & (np.abs(F_gx) <= params.mu * F_gy)
    with np.errstate(invalid="ignore"):
        ok &= (x_cop >= 0) & (x_cop <= params.L_f)
    if not ok.any():
        return np.nan, np.nan, False
    return float(taus[ok].min()), float(taus[ok].max()), True


def linprog_interval(theta: float, thetadot: float, params: StandingParams):
    """Minimum and maximum feasible torque by linear programming (scipy HiGHS).

    Parameters
    ----------
    theta, thetadot : float
        The state [rad, rad/s].
    params : StandingParams
        The parameters.

    Returns
    -------
    tuple of (float, float, bool)
        ``(lower, upper, True)`` [N m] (``-inf`` / ``inf`` for an unbounded
        side), or ``(nan, nan, False)`` when no torque is feasible.

    Examples
    --------
    >>> from symgait.standing.params import StandingParams
    >>> lo, hi, ok = linprog_interval(0.05, 0.1, StandingParams.table33())
    >>> ok, round(lo, 2), round(hi, 2)
    (True, -157.74, 40.97)
    """
    from scipy.optimize import linprog

    A, B = constraint_lines(theta, thetadot, params)
    # A tau + B >= 0  <=>  -A tau <= B
    A_ub = -A.reshape(-1, 1)
    res_lo = linprog([1.0], A_ub=A_ub, b_ub=B, bounds=[(None, None)], method="highs")
    res_hi = linprog([-1.0], A_ub=A_ub, b_ub=B, bounds=[(None, None)], method="highs")
    if res_lo.status == 2 or res_hi.status == 2:
        return np.nan, np.nan, False
    lo = res_lo.x[0] if res_lo.status == 0 else -np.inf
    hi = res_hi.x[0] if res_hi.status == 0 else np.inf
    return float(lo), float(hi), True
