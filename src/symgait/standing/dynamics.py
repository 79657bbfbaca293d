"""Numeric mechanics of the standing biped (NumPy), written from first principles.

This is an independent implementation of the pendulum's Newton-Euler
equations and the foot-link's static equilibrium, used as the numeric
referee of the closed forms (it never touches the SymPy derivation).

Examples
--------
>>> from symgait.standing.params import StandingParams
>>> p = StandingParams.table33()
>>> fgx, fgy, x = ground_reactions(0.0, 0.0, 0.0, p)
>>> round(float(fgy), 3), round(float(fgx), 3)   # (m + m_f) g at rest
(784.0, 0.0)
"""

from __future__ import annotations

import numpy as np

from symgait.standing.params import StandingParams


def theta_ddot(theta, tau, params: StandingParams) -> np.ndarray:
    """Angular acceleration from (3.1a): ``(m g r sin(theta) - tau) / (I + m r^2)``.

    Parameters
    ----------
    theta : array_like
        Lean angle from upright [rad].
    tau : array_like
        Ankle torque [N m] (broadcast with ``theta``).
    params : StandingParams
        The parameters.

    Returns
    -------
    numpy.ndarray
        Angular acceleration [rad/s^2], the broadcast shape of the inputs.

    Examples
    --------
    >>> from symgait.standing.params import StandingParams
    >>> p = StandingParams.table33()
    >>> float(theta_ddot(0.1, p.m * p.g * p.r * np.sin(0.1), p))  # torque holds the lean
    0.0
    """
    p = params
    return (p.m * p.g * p.r * np.sin(theta) - np.asarray(tau, dtype=float)) / p.M


def ground_reactions(theta, thetadot, tau, params: StandingParams):
    """Ground reaction force and centre of pressure at a state and torque.

    Parameters
    ----------
    theta, thetadot, tau : array_like
        State [rad, rad/s] and ankle torque [N m] (broadcast together).
    params : StandingParams

    Returns
    -------
    F_gx, F_gy, x_cop : numpy.ndarray
        Ground reaction on the foot-link [N] and centre of pressure measured
        from the toe [m].  ``x_cop`` is NaN where ``F_gy <= 0`` (the foot
        lifts and there is no centre of pressure); use :func:`cop_moments`
        for a form that is always defined.

    Examples
    --------
    >>> from symgait.standing.params import StandingParams
    >>> gx, gy, x = ground_reactions(0.0, 0.0, 0.0, StandingParams.table33())
    >>> round(float(x), 4)  # at rest with no torque: near the ankle, L_f - a = 0.22 m
    0.2175
    """
    F_gx, F_gy, moment = _reactions(theta, thetadot, tau, params)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_cop = np.where(F_gy > 0, moment / np.where(F_gy > 0, F_gy, 1.0), np.nan)
    return F_gx, F_gy, x_cop


def cop_moments(theta, thetadot, tau, params: StandingParams):
    """``F_gy * x_cop`` and ``F_gy * (L_f - x_cop)``: the COP constraints times F_gy.

    Parameters
    ----------
    theta, thetadot, tau : array_like
        State [rad, rad/s] and ankle torque [N m] (broadcast together).
    params : StandingParams
        The parameters.

    Returns
    -------
    toe, heel : numpy.ndarray
        ``F_gy * x_cop`` and ``F_gy * (L_f - x_cop)`` [N m]; both >= 0 exactly
        when the centre of pressure lies on the foot. Defined also where the
        foot lifts (``F_gy <= 0``).

    Examples
    --------
    >>> from symgait.standing.params import StandingParams
    >>> toe, heel = cop_moments(0.0, 0.0, 0.0, StandingParams.table33())
    >>> round(float(toe), 3), round(float(heel), 3)
    (170.547, 41.133)
    """
    _, F_gy, moment = _reactions(theta, thetadot, tau, params)
    return moment, params.L_f * F_gy - moment


def _reactions(theta, thetadot, tau, p: StandingParams):
    theta, thetadot, tau = np.broadcast_arrays(
        np.asarray(theta, float), np.asarray(thetadot, float), np.asarray(tau, float))
    s, c = np.sin(theta), np.cos(theta)
    tdd = theta_ddot(theta, tau, p)
    # pendulum centre of mass at r (sin, cos) from the ankle: its acceleration
    ax = p.r * (tdd * c - thetadot**2 * s)
    ay = -p.r * (tdd * s + thetadot**2 * c)
    # Newton: force of the foot on the pendulum; the pendulum pushes back on the foot
    fpx, fpy = p.m * ax, p.m * ay + p.m * p.g
    # foot-link equilibrium: pendulum force (-fp), weight, ground reaction
    F_gx = fpx
    F_gy = fpy + p.m_f * p.g
    # moments about the ankle (counter-clockwise): ground force at (x_cop - x_ankle, -b),
    # foot weight at (-c, .), reaction torque -tau  =>  F_gy x_cop = this:
    x_ankle = p.L_f - p.a
    moment = x_ankle * F_gy - p.b * F_gx - p.c * p.m_f * p.g + tau
    return F_gx, F_gy, moment


def constraint_values(theta, thetadot, tau, params: StandingParams) -> dict[str, np.ndarray]:
    """The five constraints of (3.4) as values that must be >= 0.

    Parameters
    ----------
    theta, thetadot, tau : array_like
        State [rad, rad/s] and ankle torque [N m] (broadcast together).
    params : StandingParams
        The parameters.

    Returns
    -------
    dict of str to numpy.ndarray
        ``lift`` (``F_gy``), ``slip_posterior``, ``slip_anterior`` (friction
        cone), ``cop_heel`` and ``cop_toe`` (centre of pressure times ``F_gy``),
        in N or N m; all >= 0 exactly when the foot stays flat.

    Examples
    --------
    >>> from symgait.standing.params import StandingParams
    >>> g = constraint_values(0.0, 0.0, 0.0, StandingParams.table33())
    >>> sorted(k for k, v in g.items() if v > 0)
    ['cop_heel', 'cop_toe', 'lift', 'slip_anterior', 'slip_posterior']
    """
    p = params
    F_gx, F_gy, moment = _reactions(theta, thetadot, tau, p)
    return {
        "lift": F_gy,
        "slip_posterior": F_gx + p.mu * F_gy,
        "slip_anterior": p.mu * F_gy - F_gx,
        "cop_heel": p.L_f * F_gy - moment,
        "cop_toe": moment,
    }
