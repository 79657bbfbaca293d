"""An independent referee of the switching closed loop (4.1): SciPy, Newton-Euler, no CasADi.

:func:`closed_loop_referee` integrates ``theta'' = (m g r sin(theta) - tau) / M`` with
``tau = clip(K_p theta + K_d thetadot, tau_lower, tau_upper)`` by SciPy's ``solve_ivp``
(DOP853) with **event handling at every switch**: the torque bounds come from the
constraint lines of the standing package's numeric Newton-Euler mechanics
(:func:`symgait.standing.referees.constraint_lines`; two evaluations per constraint,
no closed form), the modes are PD, "saturated at the lower bound of constraint k" and
"saturated at the upper bound of constraint k", and a terminal event ends each
smooth piece where the PD demand reaches a bound, the binding constraint changes, a
pair of constraints alone leaves no torque (*falls*: friction or COP, the critical
velocity) or the combined interval empties (*leaves*).  The tangent frame is
integrated with the state (Jacobian by central differences of the mode's field),
mapped across each switch by Mueller's transition matrix (2.16) built from the two
fields and the finite-difference gradient of the event function, and
re-orthonormalised every ``renorm`` seconds (QR).  It shares nothing with the
compiled RK4 / NSFD loop of :mod:`symgait.lyapunov.controller` but the model.

Examples
--------
>>> run = closed_loop_referee(0.05, -0.3, duration=3.0)
>>> run.outcome, run.n_switches, bool(abs(run.x_end[0]) < 1e-3)
('running', 0, True)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from symgait.results import Result

#: Pairs whose interval alone sets the critical velocity (3.11c, 3.23b).
PAIRS = (("slip_posterior", "slip_anterior"), ("cop_heel", "cop_toe"))
#: Events of one run are bounded (a chattering run ends as ``undecided``).
MAX_EVENTS = 2000
#: Step limits [s]. Events are found from sign changes at step ends, so an excursion
#: shorter than a step (the interval of admissible torques empties and refills within it)
#: would be missed: DOP853's own steps reach 0.07 s (the 61 ms excursion from
#: (50 deg, -1.5 rad/s) was missed that way). Each piece therefore limits its steps to a
#: quarter of the time the closest event function needs to reach zero at its current rate,
#: within [MIN_STEP, MAX_STEP]; the compiled loop tests every 0.5 ms.
MIN_STEP, MAX_STEP = 2e-4, 0.02
_BIG = 1e9


@dataclass(frozen=True)
class RefereeRun(Result):
    """Outcome of :func:`closed_loop_referee`.

    Attributes
    ----------
    outcome : str
        ``"running"`` (reached the end), ``"falls"``, ``"leaves"`` or ``"undecided"``
        (more than :data:`MAX_EVENTS` events).
    t_end : float
        End time [s].
    x_end : ndarray
        Final state ``(theta, thetadot)``.
    exponents : ndarray
        Finite-time Lyapunov exponents from ``t = 0`` (natural log, 1/s), largest first.
    n_switches : int
        Mode switches located (PD <-> saturated and binding-constraint changes).
    events : list of (float, str)
        Located events.

    Examples
    --------
    >>> closed_loop_referee(0.87, -2.6).outcome   # beyond the friction critical velocity
    'falls'
    """

    outcome: str
    t_end: float
    x_end: np.ndarray
    exponents: np.ndarray
    n_switches: int
    events: list = field(default_factory=list)


class _Model:
    """Field, torque bounds and event functions of the closed loop at one parameter set."""

    def __init__(self, params: Any, kp: float, kd: float) -> None:
        from symgait.standing.referees import NAMES

        self.p, self.kp, self.kd = params, kp, kd
        self.names = NAMES
        self.pairs = [tuple(NAMES.index(k) for k in pair) for pair in PAIRS]
        p = params
        self.scale = np.array([p.m * p.r / p.M] * 3 + [1.0, 1.0])
        self._last: tuple[tuple[float, float], Any] | None = None

    def lines(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Per state (rows of ``X``): bound of each constraint, side (+1 lower, -1 upper, 0
        tau-free) and whether a tau-free constraint is violated; Newton-Euler lines."""
        from symgait.standing.referees import constraint_lines

        A, B = constraint_lines(X[:, 0], X[:, 1], self.p)
        regular = np.abs(A) > 1e-12 * self.scale
        with np.errstate(divide="ignore", invalid="ignore"):
            root = np.where(regular, -B / np.where(regular, A, 1.0), 0.0)
        side = np.where(regular, np.sign(A), 0.0)
        return root, side, ~regular & (B < 0), A

    def at(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`lines` at one state (cached: the event functions share it)."""
        key = (float(x[0]), float(x[1]))
        if self._last is None or self._last[0] != key:
            root, side, bad, _ = self.lines(np.array([key]))
            self._last = (key, (root[0], side[0], bad[0]))
        return self._last[1]

    def tau_pd(self, x: np.ndarray) -> float:
        return self.kp * x[0] + self.kd * x[1]

    def field(self, X: np.ndarray, mode: tuple[str, int]) -> np.ndarray:
        """The field of ``mode`` at each row of ``X``."""
        if mode[0] == "pd":
            tau = self.kp * X[:, 0] + self.kd * X[:, 1]
        else:
            tau = self.lines(X)[0][:, mode[1]]
        p = self.p
        return np.column_stack([X[:, 1], (p.m * p.g * p.r * np.sin(X[:, 0]) - tau) / p.M])

    def field_jac(self, x: np.ndarray, mode: tuple[str, int]) -> tuple[np.ndarray, np.ndarray]:
        """Field and its Jacobian (central differences, one vectorised evaluation)."""
        e = 6e-6 * np.maximum(1.0, np.abs(x))  # ~ cbrt(machine epsilon): central differences
        X = np.array([x, x + [e[0], 0], x - [e[0], 0], x + [0, e[1]], x - [0, e[1]]])
        F = self.field(X, mode)
        J = np.column_stack([(F[1] - F[2]) / (2 * e[0]), (F[3] - F[4]) / (2 * e[1])])
        return F[0], J

    def bounds(self, x: np.ndarray) -> tuple[float, float, int, int, bool]:
        """``(lower, upper, k_lower, k_upper, violated regardless of tau)``."""
        root, side, bad = self.at(x)
        lo = np.where(side > 0, root, -np.inf)
        up = np.where(side < 0, root, np.inf)
        return (float(lo.max()), float(up.min()), int(np.argmax(lo)), int(np.argmin(up)),
                bool(bad.any()))

    def fall(self, x: np.ndarray) -> float:
        """Smallest width of the friction and COP pair intervals (< 0: critical velocity)."""
        root, side, bad = self.at(x)
        out = _BIG
        for pair in self.pairs:
            idx = list(pair)
            if bad[idx].any():
                return -_BIG
            lo = np.where(side[idx] > 0, root[idx], -np.inf).max()
            up = np.where(side[idx] < 0, root[idx], np.inf).min()
            if np.isfinite(lo) and np.isfinite(up):
                out = min(out, float(up - lo))
        return out

    def leave(self, x: np.ndarray) -> float:
        """Width of the combined interval (< 0: no torque meets every constraint)."""
        lo, up, _, _, bad = self.bounds(x)
        if bad:
            return -_BIG
        return float(np.clip(up - lo, -_BIG, _BIG))

    def mode_events(self, mode: tuple[str, int]) -> list[tuple[Any, tuple[str, int] | None]]:
        """Event functions of a mode (each negative-going) and the mode each leads to
        (``k = -1``: the binding constraint of the bound reached, decided at the event).
        In a saturated mode one event per other constraint: each is continuous while
        that constraint stays on the same side."""
        if mode[0] == "pd":
            return [(lambda x: self.bounds(x)[1] - self.tau_pd(x), ("upper", -1)),
                    (lambda x: self.tau_pd(x) - self.bounds(x)[0], ("lower", -1))]
        kind, k = mode
        sgn = 1.0 if kind == "upper" else -1.0

        def back(x: np.ndarray) -> float:  # the PD demand returns inside the interval
            return sgn * (self.tau_pd(x) - self.at(x)[0][k])

        def bind(x: np.ndarray, j: int) -> float:  # bound j (same side) takes over from k
            root, side, _ = self.at(x)
            if side[j] != (-1 if kind == "upper" else 1):
                return _BIG
            return float(np.clip(sgn * (root[j] - root[k]), -_BIG, _BIG))

        others = [j for j in range(len(self.names)) if j != k]
        return [(back, ("pd", -1))] + [((lambda x, j=j: bind(x, j)), (kind, j)) for j in others]


def closed_loop_referee(theta0: float, thetadot0: float, *, params: Any = None,
                        kp: float = 1e4, kd: float = 2e3, duration: float = 10.0,
                        rtol: float = 1e-10, atol: float = 1e-12, atol_frame: float = 1e-8,
                        renorm: float = 0.5) -> RefereeRun:
    """Simulate the switching controller with SciPy (see the module notes).

    Parameters
    ----------
    theta0, thetadot0 : float
        Initial state [rad, rad/s].
    params : StandingParams, optional
        Default Table 3.3 (``StandingParams.table33()``).
    kp, kd : float
        PD gains.
    duration : float
        Simulated time [s], at most 1000.
    rtol, atol : float
        Tolerances of DOP853 for the state.
    atol_frame : float
        Absolute tolerance of the frame (its Jacobian comes from central differences,
        accurate to about 1e-10: a tighter tolerance only shortens the steps).
    renorm : float
        Largest time between re-orthonormalisations of the frame [s].

    Returns
    -------
    RefereeRun

    Examples
    --------
    >>> run = closed_loop_referee(0.0, -0.6, duration=4.0)
    >>> run.outcome, round(run.t_end, 3)
    ('leaves', 2.371)
    """
    from symgait.errors import require_finite, require_positive
    from symgait.standing.params import StandingParams

    th0, td0 = require_finite("theta0", theta0), require_finite("thetadot0", thetadot0)
    duration = require_positive("duration", duration, upper=1000.0, why="a referee run")
    model = _Model(params or StandingParams.table33(), float(kp), float(kd))
    state = _State(model, np.array([th0, td0]))
    if state.outcome == "running":
        state.run(duration, rtol, np.r_[atol, atol, [atol_frame] * 4], renorm)
    lam = state.logs / max(state.t, 1e-300)
    return RefereeRun(state.outcome, state.t, state.x.copy(), np.sort(lam)[::-1],
                      state.n_switches, state.events)


class _State:
    """A referee run in progress: state, frame, accumulated logarithms, mode."""

    def __init__(self, model: _Model, x0: np.ndarray) -> None:
        self.m = model
        self.x, self.q, self.logs, self.t = x0, np.eye(2), np.zeros(2), 0.0
        self.events: list[tuple[float, str]] = []
        self.n_switches = 0
        self.outcome = "running"
        if model.fall(x0) < 0 or model.leave(x0) < 0:
            self.outcome = "falls" if model.fall(x0) < 0 else "leaves"
            self.events.append((0.0, self.outcome))
            return
        lo, up, k_lo, k_up, _ = model.bounds(x0)
        tau = model.tau_pd(x0)
        self.mode = (("upper", k_up) if tau > up else ("lower", k_lo) if tau < lo
                     else ("pd", -1))

    def run(self, duration: float, rtol: float, atol: np.ndarray, renorm: float) -> None:
        """Integrate piece by piece until ``duration``, a fall or a leave."""
        from scipy.integrate import solve_ivp

        m = self.m
        while self.outcome == "running" and self.t < duration - 1e-12:
            if len(self.events) >= MAX_EVENTS:
                self.outcome = "undecided"
                break
            mode = self.mode
            evs = [(m.fall, "fall"), (m.leave, "leave")] + [
                (f, nxt) for f, nxt in m.mode_events(mode)]
            funcs = []
            for f, _ in evs:
                def ev(_t: float, y: np.ndarray, f: Any = f) -> float:
                    return f(y[:2])

                ev.terminal, ev.direction = True, -1
                funcs.append(ev)

            def rhs(_t: float, y: np.ndarray, mode: tuple[str, int] = mode) -> np.ndarray:
                f, J = m.field_jac(y[:2], mode)
                return np.concatenate([f, (J @ y[2:].reshape(2, 2)).ravel()])

            step = self.step_limit([f for f, _ in evs], mode)
            t1 = min(duration, self.t + renorm, self.t + 25 * step)
            sol = solve_ivp(rhs, (self.t, t1), np.concatenate([self.x, self.q.ravel()]),
                            method="DOP853", rtol=rtol, atol=atol, events=funcs,
                            max_step=step)
            y, self.t = sol.y[:, -1], float(sol.t[-1])
            self.x, phi = y[:2].copy(), y[2:].reshape(2, 2)
            hit = [i for i, te in enumerate(sol.t_events) if te.size]
            if sol.status == 1 and hit:
                i = min(hit, key=lambda j: sol.t_events[j][0])
                self.x, phi = sol.y_events[i][0][:2].copy(), sol.y_events[i][0][2:].reshape(2, 2)
                self.t = float(sol.t_events[i][0])
                phi = self._event(i, evs, phi)
            q, r = np.linalg.qr(phi)
            s = np.sign(np.diag(r))
            s[s == 0] = 1.0
            self.q = q * s
            self.logs += np.log(np.abs(np.diag(r)))

    def step_limit(self, funcs: list, mode: tuple[str, int]) -> float:
        """Largest step: a quarter of the time to the closest event at its current rate."""
        x = self.x
        f = self.m.field(x[None], mode)[0]
        e = 1e-6  # s: central differences of each event function along the field
        safe = math.inf
        for g in funcs:
            g0 = g(x)
            if abs(g0) >= _BIG / 2:
                continue
            rate = (g(x + e * f) - g(x - e * f)) / (2 * e)
            if rate < 0:
                safe = min(safe, g0 / -rate)
        return float(np.clip(0.25 * safe, MIN_STEP, MAX_STEP))

    def _event(self, i: int, evs: list, phi: np.ndarray) -> np.ndarray:
        """End the run (fall, leave) or switch mode; returns the frame after the event."""
        m, x = self.m, self.x
        f_event, what = evs[i]
        if what in ("fall", "leave"):
            self.outcome = "falls" if what == "fall" else "leaves"
            self.events.append((self.t, self.outcome))
            return phi
        lo, up, k_lo, k_up, _ = m.bounds(x)
        if what[0] == "pd":
            new = ("pd", -1)
        elif what[1] >= 0:  # the binding constraint changes on the same side
            new = what
        else:
            new = ("upper", k_up) if what[0] == "upper" else ("lower", k_lo)
        f_old = m.field(x[None], self.mode)[0]
        f_new = m.field(x[None], new)[0]
        e = 1e-7 * np.maximum(1.0, np.abs(x))
        H = np.array([(f_event(x + [e[0], 0]) - f_event(x - [e[0], 0])) / (2 * e[0]),
                      (f_event(x + [0, e[1]]) - f_event(x - [0, e[1]])) / (2 * e[1])])
        den = float(H @ f_old)
        S = np.eye(2) if den == 0 else np.eye(2) + np.outer(f_new - f_old, H) / den
        self.events.append((self.t, f"switch {self.mode[0]}{_k(self.mode)}->{new[0]}{_k(new)}"))
        self.mode = new
        self.n_switches += 1
        return S @ phi


def _k(mode: tuple[str, int]) -> str:
    return "" if mode[0] == "pd" else f"[{mode[1]}]"


def classify_referee(theta: float, thetadot: float, duration: float = 10.0,
                     params: Any = None) -> dict:
    """:func:`symgait.lyapunov.region.classify_cell`'s classification of the referee's run.

    Parameters
    ----------
    theta, thetadot : float
        Initial state [rad, rad/s].
    duration : float
        Simulated time [s].
    params : StandingParams, optional
        Default Table 3.3.

    Returns
    -------
    dict
        ``theta, thetadot, outcome`` (``converges`` when the run reaches the end
        within 1e-3 of upright with negative exponents), ``t_end``, ``exponents``,
        ``n_switches``.

    Examples
    --------
    >>> classify_referee(0.05, -0.3, duration=3.0)["outcome"]
    'converges'
    """
    run = closed_loop_referee(theta, thetadot, params=params, duration=duration)
    outcome = run.outcome
    if outcome == "running":
        settled = bool(np.all(np.abs(run.x_end) < 1e-3))
        outcome = "converges" if settled and np.all(run.exponents < 0) else "undecided"
    return {"theta": float(theta), "thetadot": float(thetadot), "outcome": outcome,
            "t_end": float(run.t_end), "exponents": [float(v) for v in run.exponents],
            "n_switches": int(run.n_switches)}


def settling_time(t: np.ndarray, theta: np.ndarray, fraction: float) -> float:
    """First time after which ``|theta|`` stays within ``fraction`` of ``|theta(0)|``.

    Parameters
    ----------
    t, theta : ndarray
        A recorded run.
    fraction : float
        Band as a fraction of the initial angle.

    Returns
    -------
    float
        ``nan`` if the run never settles in the band.

    Examples
    --------
    >>> t = np.linspace(0, 5, 501)
    >>> round(settling_time(t, np.exp(-t), 0.05), 2)
    3.0
    """
    out = np.flatnonzero(np.abs(theta) > fraction * abs(theta[0]))
    if out.size == 0:
        return float(t[0])
    if out[-1] + 1 >= t.size:
        return math.nan
    return float(t[out[-1] + 1])
