"""What section 4.6 reads off the runs of Figures 4.4 and 4.5, computed from a run.

Pai and Patton (1997) call an initial state stable when the centre of mass
moves over the base of support (between heel and toe) within a short time
with a near-zero velocity.  :func:`support_criteria` measures those times on a
recorded run of the switching controller; :func:`running_exponents` gives the
model-based exponents averaged from ``t = 0`` up to each of several times
(Figure 5.2's convergence curves).

Examples
--------
>>> import math
>>> c = support_criteria(math.radians(10.0), -1.1)
>>> c.outcome, round(c.t_over_support, 3)
('leaves', 0.134)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from symgait.results import Result


@dataclass(frozen=True)
class SupportCriteria(Result):
    """The Pai-Patton reading of one run (section 4.6).

    Attributes
    ----------
    theta0, thetadot0 : float
        Initial state [rad, rad/s].
    outcome : str
        ``converges`` (settled within 1e-3 at the end with negative exponents),
        ``falls``, ``leaves`` or ``undecided``.
    t_end : float
        End of the run [s].
    t_over_support : float
        First time the centre of mass is over the foot (``-(L_f - a) <= r sin(theta) <= a``)
        [s]; ``nan`` if never.
    t_over_heel : float
        First time the centre of mass is within ``a`` behind the ankle (``r sin(theta) <= a``) [s].
    thetadot_at_1s : float
        Angular velocity at ``t = 1 s`` (``nan`` if the run ended before).
    t_min_speed, min_speed : float
        Time of the smallest ``|thetadot|`` in the first 1.5 s, and that speed.
    settling : float
        First time after which ``|theta|`` stays within 5 % of ``|theta0|`` (``nan`` if not).

    Examples
    --------
    >>> support_criteria(0.0, -0.3).outcome
    'converges'
    """

    theta0: float
    thetadot0: float
    outcome: str
    t_end: float
    t_over_support: float
    t_over_heel: float
    thetadot_at_1s: float
    t_min_speed: float
    min_speed: float
    settling: float


def _first(t: np.ndarray, mask: np.ndarray) -> float:
    return float(t[np.argmax(mask)]) if mask.any() else math.nan


def support_criteria(theta0: float, thetadot0: float, *, params: Any = None,
                     duration: float = 10.0) -> SupportCriteria:
    """Simulate the switching controller and read off the criteria of section 4.6.

    Parameters
    ----------
    theta0, thetadot0 : float
        Initial state [rad, rad/s].
    params : StandingParams, optional
        Default Table 3.3 (= Table 4.1).
    duration : float
        Simulated time [s].

    Returns
    -------
    SupportCriteria

    Examples
    --------
    >>> c = support_criteria(0.05, -0.3, duration=3.0)
    >>> c.outcome, bool(c.settling < 3.0)
    ('converges', True)
    """
    from symgait.lyapunov.controller import simulate
    from symgait.lyapunov.referees_closedloop import settling_time
    from symgait.standing.params import StandingParams

    p = params or StandingParams.table33()
    run = simulate(theta0, thetadot0, params=p, duration=duration)
    t, th, td = run.t, run.x[:, 0], run.x[:, 1]
    arm = p.r * np.sin(th)
    early = t <= 1.5
    k = int(np.argmin(np.abs(td[early]))) if early.any() else 0
    outcome = run.outcome
    if outcome == "running":
        ok = bool(np.all(np.abs(run.x[-1]) < 1e-3)) and bool(np.all(run.exponents < 0))
        outcome = "converges" if ok else "undecided"
    return SupportCriteria(
        float(theta0), float(thetadot0), outcome, float(run.t_end),
        _first(t, (arm <= p.a) & (arm >= -(p.L_f - p.a))), _first(t, arm <= p.a),
        float(np.interp(1.0, t, td)) if run.t_end >= 1.0 else math.nan,
        float(t[k]), float(abs(td[k])), settling_time(t, th, 0.05))


def running_exponents(theta0: float, thetadot0: float, times: Any, *,
                      params: Any = None) -> np.ndarray:
    """Model-based exponents averaged from ``t = 0`` to each time (Figure 5.2).

    Parameters
    ----------
    theta0, thetadot0 : float
        Initial state [rad, rad/s].
    times : array_like
        Averaging horizons [s], each in (0, 1000].
    params : StandingParams, optional
        Default Table 3.3.

    Returns
    -------
    ndarray
        ``(len(times), 2)`` exponents (natural log, 1/s), largest first; ``nan`` rows
        where the run ended (fall, leave) before that time.

    Examples
    --------
    >>> lam = running_exponents(0.0872665, -0.1, [1.0, 50.0])
    >>> bool(lam[0, 0] > 0 > lam[1, 0])  # transient growth over the first second
    True
    """
    from symgait.errors import require_array, require_positive
    from symgait.lyapunov.controller import simulate

    times = require_array("times", times, ndim=1)
    out = np.full((times.size, 2), np.nan)
    for i, T in enumerate(times):
        run = simulate(theta0, thetadot0, params=params,
                       duration=require_positive("times", float(T), upper=1000.0),
                       record=False)
        if run.outcome == "running":
            out[i] = run.exponents
    return out
