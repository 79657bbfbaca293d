"""Simulation of the switching controller (4.1) with exact event location and spectrum.

The state, the tangent frame and the accumulated logarithms are stepped by a
compiled loop (RK4 or the thesis's NSFD scheme, CasADi ``mapaccum`` -> C) in
chunks; each step evaluates only the field of the current mode (a
``casadi.Function.conditional`` over the modes of
:mod:`symgait.lyapunov.closedloop`) and flags an event inside the loop (in the
PD mode the cheap test ``min_k g_k(tau_PD) < 0``, else the full event
quantities).  At the first flagged step, i.e. one that changes mode, exceeds the critical
velocity or empties the torque interval, the event instant is located by
Brent's method on the step length, the frame is mapped by the saltation
matrix of the switch (:mod:`symgait.lyapunov.saltation`; with the NSFD scheme by
the thesis's switch-point schemes, :func:`symgait.lyapunov.nsfd.nsfd_jump`; both
are the identity for this controller), and stepping resumes
in the new mode.  Python loops over chunks and events only.

Examples
--------
>>> run = simulate(0.0, -0.45, duration=1.5)
>>> run.outcome, run.n_switches
('running', 3)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

import numpy as np

from symgait.errors import (
    InputError,
    require_finite,
    require_finite_result,
    require_positive,
    require_work,
)

MAX_STEPS = 1e8
"""Largest number of integration steps of one run (checked before it starts)."""

H_DEFAULT = 5e-4


@dataclass
class Run:
    """A simulated run of the switching controller.

    Attributes
    ----------
    t, x : ndarray
        Times and states ``(theta, thetadot)`` at every step and event.
    mode : ndarray of int
        Mode after each recorded point (0 = PD, k + 1 = saturated at constraint k).
    outcome : str
        ``"running"`` (reached the end), ``"falls"`` (critical velocity
        exceeded) or ``"leaves"`` (no torque satisfies the constraints).
    t_end : float
        Time the run ended.
    exponents : ndarray
        Lyapunov exponents (natural log, per second), largest first, averaged
        from ``transient`` to ``t_end``.
    n_switches : int
        Number of located mode switches.
    events : list of (float, str)
        Located events (time, description).

    Examples
    --------
    >>> run = simulate(0.05, -0.3, duration=1.0, record=False)
    >>> run.outcome, len(run.exponents)
    ('running', 2)
    """

    t: np.ndarray
    x: np.ndarray
    mode: np.ndarray
    outcome: str
    t_end: float
    exponents: np.ndarray
    n_switches: int
    events: list[tuple[float, str]] = field(default_factory=list)
    history_t: np.ndarray | None = None
    history: np.ndarray | None = None


@lru_cache(maxsize=8)
def _functions(chunk: int, scheme: str = "rk4") -> dict[str, Any]:
    """Compiled step, event and chunk functions (the step length is a runtime input)."""
    import casadi as ca

    from symgait.lyapunov.closedloop import LOOP_PARAMS, closed_loop
    from symgait.lyapunov.compiled import Buffered, compiled
    from symgait.lyapunov.spectrum import gram_schmidt_sx, rk4_variational

    loop = closed_loop()
    n = 2
    w = ca.SX.sym("w", n + n * n + n)
    p = ca.SX.sym("p", len(LOOP_PARAMS))
    hs = ca.SX.sym("h")
    x = w[:n]
    q = ca.reshape(w[n:n + n * n], n, n)
    s = w[n + n * n:]

    xe = ca.SX.sym("xe", n)
    ev = loop.events(xe, p)
    ev_flat = ca.Function("biped_ev", [xe, p], [ca.vertcat(*ev[:4])])
    steps = []
    for j, fm in enumerate(loop.field_modes):
        def fld(xx: Any, pp: Any, fm: Any = fm) -> tuple[Any, Any]:
            out = fm(xx, pp)
            return out[0], out[1]

        if scheme == "nsfd":
            from symgait.lyapunov.nsfd import nsfd_step_sx

            xn, qn = nsfd_step_sx(fld, x, q, p, hs)
        else:
            xn, qn = rk4_variational(fld, x, q, p, hs)
        qo, norms = gram_schmidt_sx(qn)
        wn = ca.vertcat(xn, ca.vec(qo), s + ca.log(norms))
        # the event test after the step runs inside the compiled loop: 1 if the step
        # changes mode, exceeds the critical velocity or empties the torque interval
        if j == 0:
            bad = loop.pd_margin(xn, p) < 0
        else:
            e = ev_flat(xn, p)
            bad = ca.logic_or(ca.logic_or(e[6] != j, e[7] < 0), e[8] < 0)
        steps.append(ca.Function(f"biped_step_{scheme}_{j}", [w, p, hs], [wn, bad]))
    # one compiled step that evaluates only the field of the mode p[-1]
    sw = ca.Function.conditional(f"biped_switch_{scheme}", steps, steps[0])
    wm, pm, hm = ca.MX.sym("w", w.numel()), ca.MX.sym("p", p.numel()), ca.MX.sym("h")
    out = sw(pm[p.numel() - 1], wm, pm, hm)
    step = ca.Function(f"biped_step_{scheme}", [wm, pm, hm], out)
    step1 = ca.Function(f"biped_step1_{scheme}", [wm, pm, hm], [out[0]])
    return {
        "step": compiled(step1),
        "chunk": Buffered(compiled(step.mapaccum(f"biped_chunk_{scheme}", chunk))),
        "event1": compiled(ev_flat),
        "field": loop.field,
        "loop": loop,
    }


def loop_params(params: Any = None, kp: float = 10000.0, kd: float = 2000.0) -> np.ndarray:
    """Closed-loop parameter vector (standing parameters, gains, mode 0).

    Parameters
    ----------
    params : StandingParams, dict or None, optional
        Standing-model parameters (None: Table 3.3).
    kp : float, optional
        Proportional gain [N m/rad] (default 1e4); must be finite.
    kd : float, optional
        Derivative gain [N m s/rad] (default 2e3); must be finite.

    Returns
    -------
    numpy.ndarray, shape (n_p,)
        Parameter vector of the compiled closed-loop field, the mode (0, PD) last.

    Raises
    ------
    InputError
        ``kp`` or ``kd`` not finite; a parameter of ``params`` out of range.
    """
    from symgait.lyapunov.closedloop import closed_loop

    return closed_loop().with_params(params, require_finite("kp", kp),
                                     require_finite("kd", kd))


def check_inputs(theta0: float, thetadot0: float, duration: float, h: float, kp: float,
                 kd: float, transient: float, scheme: str) -> tuple[float, float, float, float]:
    """Validate the arguments of :func:`simulate`; ``(theta0, thetadot0, duration, h)`` as floats.

    Raises :class:`~symgait.errors.InputError` naming the argument (bounded work
    included: ``duration / h`` steps at most :data:`MAX_STEPS`).

    Parameters
    ----------
    theta0 : float
        Initial angle [rad], ``|theta0| < pi/2``.
    thetadot0 : float
        Initial angular velocity [rad/s], finite.
    duration : float
        Simulated time [s], > 0 and at least one step ``h``.
    h : float
        Integration step [s], in (0, duration].
    kp, kd : float
        PD gains [N m/rad, N m s/rad], finite.
    transient : float
        Time [s] excluded from the exponents, in [0, duration).
    scheme : str
        Integrator, one of :data:`symgait.lyapunov.nsfd.SCHEMES`.

    Returns
    -------
    tuple of float
        ``(theta0, thetadot0, duration, h)`` as floats.

    Raises
    ------
    InputError
        Naming the offending argument; ``duration/h`` when the run would take more
        than :data:`MAX_STEPS` steps.

    Examples
    --------
    >>> check_inputs(0.1, 0.0, 2.0, 1e-3, 1e4, 2e3, 0.0, "rk4")
    (0.1, 0.0, 2.0, 0.001)
    """
    from symgait.lyapunov.nsfd import SCHEMES

    th0 = require_finite("theta0", theta0)
    if not abs(th0) < math.pi / 2:
        raise InputError("theta0", theta0, "must satisfy |theta0| < pi/2")
    td0 = require_finite("thetadot0", thetadot0)
    duration = require_positive("duration", duration)
    h = require_positive("h", h)
    if h > duration:  # name the one the user most likely changed
        if h == H_DEFAULT:
            raise InputError("duration", duration, f"must be at least one step h = {h:g} s (a "
                             "shorter run gives no exponent)")
        raise InputError("h", h, f"must be <= duration = {duration:g} s (a step longer than the "
                         "run gives no exponent)")
    require_work("duration/h", duration / h, MAX_STEPS, "integration steps (bounded so that no "
                 "input can run for hours)", value=f"{duration:g} / {h:g}")
    require_finite("kp", kp)
    require_finite("kd", kd)
    if not 0 <= transient < duration:
        raise InputError("transient", transient, f"must be in [0, duration = {duration})")
    if scheme not in SCHEMES:
        raise InputError("scheme", scheme, "must be one of " + ", ".join(SCHEMES))
    return th0, td0, duration, h


def simulate(theta0: float, thetadot0: float, *, params: Any = None, kp: float = 10000.0,
             kd: float = 2000.0, duration: float = 10.0, h: float = H_DEFAULT,
             transient: float = 0.0, chunk: int = 1000, record: bool = True,
             conventional: bool = False, scheme: str = "rk4") -> Run:
    """Simulate the switching controller from ``(theta0, thetadot0)``.

    Parameters
    ----------
    theta0, thetadot0 : float
        Initial state [rad, rad/s]; ``|theta0| < pi/2``.
    params : StandingParams, optional
        Biped parameters (default Table 3.3).
    kp, kd : float
        PD gains (Table 4.1).
    duration : float
        Simulated time [s].
    h : float
        RK4 step [s].
    transient : float
        Exponents are averaged from this time on (the frame evolves throughout).
    chunk : int
        Steps per compiled call.
    record : bool
        Keep the trajectory (else only events and the end state).
    conventional : bool
        Plain PD without saturation (Fig 4.2's comparison); no events except
        the end of the run.
    scheme : {"rk4", "nsfd"}
        Classical RK4 of state and frame, or the thesis's non-standard
        finite-difference scheme (:mod:`symgait.lyapunov.nsfd`); events are
        located on the chosen scheme's step in both cases; at a switch the frame
        is mapped by the saltation matrix (RK4) or the switch-point scheme (NSFD).

    Returns
    -------
    Run

    Examples
    --------
    >>> run = simulate(0.02, -0.1, duration=20.0, transient=5.0, record=False)
    >>> [round(float(v), 2) for v in run.exponents]  # the upright linearisation's eigenvalues
    [-7.19, -12.86]
    """
    th0, td0, duration, h = check_inputs(theta0, thetadot0, duration, h, kp, kd, transient,
                                         scheme)
    loop = _Integration(_functions(int(chunk), scheme), loop_params(params, kp, kd), scheme,
                        conventional, record, transient)
    loop.start(th0, td0)
    while loop.outcome == "running" and loop.t < duration - 1e-13:
        loop.advance(duration, h, int(chunk))
    lam = loop.exponents()
    inputs = {"theta0": th0, "thetadot0": td0, "kp": kp, "kd": kd, "h": h, "params": params}
    require_finite_result("the Lyapunov exponents and final state", np.r_[lam, loop.w[:2]],
                          inputs, hint="the parameters take the model outside the range it can "
                          "be integrated in")
    return loop.result(lam)


class _Integration:
    """State of one run of :func:`simulate`: stepping by chunks, event location, switches."""

    n = 2

    def __init__(self, fn: dict[str, Any], p: np.ndarray, scheme: str, conventional: bool,
                 record: bool, transient: float) -> None:
        self.fn, self.p, self.scheme = fn, p, scheme
        self.conventional, self.record, self.transient = conventional, record, transient
        self.t = 0.0
        self.outcome = "running"
        self.events: list[tuple[float, str]] = []
        self.n_sw = 0
        self.hist_t: list[float] = []
        self.hist: list[np.ndarray] = []
        self.s_at_transient = np.zeros(self.n) if transient == 0 else None
        self.t_tr = 0.0

    def start(self, th0: float, td0: float) -> None:
        """Initial state, frame and mode; a state that violates the constraints ends at once."""
        from symgait.lyapunov.spectrum import pack

        n = self.n
        self.w = pack(np.array([th0, td0]), np.eye(n), np.zeros(n))
        ev0 = np.asarray(self.fn["event1"](self.w[:n], self.p)).ravel()
        self.mode = 0 if self.conventional else int(ev0[6])
        if not self.conventional and (ev0[7] < 0 or ev0[8] < 0):
            self.outcome = "falls" if ev0[7] < 0 else "leaves"
            self.events.append((0.0, self.outcome))
        # recorded pieces (arrays), concatenated at the end
        self.ts = [np.zeros(1)]
        self.xs = [self.w[:n].reshape(1, n).copy()]
        self.ms = [np.array([self.mode])]

    def _chunk(self, duration: float, h: float, chunk: int) -> tuple[np.ndarray, np.ndarray,
                                                                     int, float]:
        """Step from ``t`` by one compiled chunk (or the last, shorter step)."""
        fn, p, n = self.fn, self.p, self.n
        steps = min(chunk, int(math.floor((duration - self.t) / h + 1e-9)))
        if steps > 0:
            W, E = fn["chunk"](self.w, p, h)
            return W, E, steps, h
        hstep = duration - self.t  # the last, shorter step ends the run exactly at `duration`
        W = np.asarray(fn["step"](self.w, p, hstep)).reshape(-1, 1)
        e = np.asarray(fn["event1"](W[:n, 0], p)).ravel()
        E = np.array([[e[6] != self.mode or e[7] < 0 or e[8] < 0]], dtype=float)
        return W, E, 1, hstep

    def _first_event(self, X: np.ndarray, E: np.ndarray, steps: int) -> tuple[int | None, Any]:
        """Index of the first flagged step and its event quantities (None: no event)."""
        if self.conventional:
            return None, None
        hit = np.flatnonzero(np.asarray(E).ravel()[:steps] > 0.5)
        if not hit.size:
            return None, None
        first = int(hit[0])
        e = np.asarray(self.fn["event1"](X[:, first], self.p)).ravel()
        if not (e[6] != self.mode or e[7] < 0 or e[8] < 0):
            return None, None  # a margin within round-off of zero: no event
        return first, e

    def advance(self, duration: float, h: float, chunk: int) -> None:
        """One chunk of steps up to the first event, then the event itself."""
        from symgait.lyapunov.spectrum import unpack

        n = self.n
        self.p[-1] = self.mode
        W, E, steps, hstep = self._chunk(duration, h, chunk)
        X = W[:n]
        first, e = self._first_event(X, E, steps)
        upto = steps if first is None else first
        if self.record and upto:
            self.ts.append(self.t + hstep * np.arange(1, upto + 1))
            self.xs.append(X[:, :upto].T)
            self.ms.append(np.full(upto, self.mode))
        if upto:
            w_prev, t_prev = W[:, upto - 1].copy(), self.t + hstep * upto
        else:
            w_prev, t_prev = self.w, self.t
        if self.transient and self.s_at_transient is None and t_prev >= self.transient:
            self.s_at_transient = unpack(w_prev, n)[2].copy()
            self.t_tr = t_prev
        if first is None:
            self.w, self.t = w_prev, t_prev
        else:
            self._event(w_prev, t_prev, hstep, e)
            if self.record:
                self.ts.append(np.array([self.t]))
                self.xs.append(self.w[:n].reshape(1, n).copy())
                self.ms.append(np.array([self.mode]))
        self.hist_t.append(self.t)
        self.hist.append(unpack(self.w, n)[2].copy())

    def _indicator(self, sv: float, kind: str, w_prev: np.ndarray, new_mode: int) -> float:
        """Event quantity ``kind`` after a step of length ``sv`` from ``w_prev``."""
        ww = np.asarray(self.fn["step"](w_prev, self.p, sv)).ravel()
        e = np.asarray(self.fn["event1"](ww[:self.n], self.p)).ravel()
        if kind == "fall":
            return float(e[7])
        if kind == "leave":
            return float(e[8])
        return float(e[self.mode] - e[new_mode])

    def _locate(self, w_prev: np.ndarray, hstep: float, e: np.ndarray) -> tuple[float, str]:
        """Earliest event within the step (Brent's method on the step length)."""
        from scipy.optimize import brentq

        new_mode = int(e[6])
        cands = [k for k, hit in (("fall", e[7] < 0), ("leave", e[8] < 0),
                                  ("switch", e[6] != self.mode)) if hit]
        best_s, best_kind = hstep, cands[0]
        for kind in cands:
            def f(sv: float, kind: str = kind) -> float:
                return self._indicator(sv, kind, w_prev, new_mode)

            a0, b0 = f(0.0), f(hstep)
            if a0 == 0.0:
                sroot = 0.0
            elif np.sign(a0) == np.sign(b0):
                sroot = hstep
            else:
                sroot = brentq(f, 0.0, hstep, xtol=1e-15, rtol=1e-14)
            if sroot < best_s or (sroot == best_s and kind != "switch"):
                best_s, best_kind = sroot, kind
        return best_s, best_kind

    def _event(self, w_prev: np.ndarray, t_prev: float, hstep: float, e: np.ndarray) -> None:
        """Locate the event of the flagged step and apply it (end of run or switch)."""
        s, kind = self._locate(w_prev, hstep, e)
        self.w = np.asarray(self.fn["step"](w_prev, self.p, s)).ravel()
        self.t = t_prev + s
        if kind in ("fall", "leave"):
            self.outcome = "falls" if kind == "fall" else "leaves"
            self.events.append((self.t, self.outcome))
        else:
            self._switch(int(e[6]))

    def _switch(self, new_mode: int) -> None:
        """Map the frame across the switch ``mode -> new_mode`` (saltation or the NSFD
        switch-point scheme), re-orthonormalise it and change mode."""
        from symgait.lyapunov.qr import qr_positive
        from symgait.lyapunov.saltation import saltation_matrix
        from symgait.lyapunov.spectrum import pack, unpack

        fn, n = self.fn, self.n
        xe, q, s = unpack(self.w, n)
        p_old, p_new = self.p.copy(), self.p.copy()
        p_new[-1] = new_mode
        f_old = np.asarray(fn["field"](xe, p_old)[0]).ravel()
        f_new = np.asarray(fn["field"](xe, p_new)[0]).ravel()
        H = indicator_gradient(xe, self.p, self.mode, new_mode)
        if self.scheme == "nsfd":  # the thesis's switch-point schemes (4.40)-(4.99), derived
            from symgait.lyapunov.nsfd import nsfd_jump

            q_plus = nsfd_jump(q, f_old, f_new, H)
        else:
            q_plus = saltation_matrix(f_old, f_new, H) @ q
        qn, r = qr_positive(q_plus)
        self.w = pack(xe, qn, s + np.log(np.abs(np.diag(r))))
        self.events.append((self.t, f"switch {self.mode}->{new_mode}"))
        self.mode = new_mode
        self.n_sw += 1

    def exponents(self) -> np.ndarray:
        """Accumulated logarithms over the averaging time (from ``transient``)."""
        from symgait.lyapunov.spectrum import unpack

        s_end = unpack(self.w, self.n)[2]
        if self.transient and self.s_at_transient is not None:
            return (s_end - self.s_at_transient) / max(self.t - self.t_tr, 1e-300)
        return s_end / max(self.t, 1e-300)

    def result(self, lam: np.ndarray) -> Run:
        """The :class:`Run` (trajectory pieces concatenated)."""
        n = self.n
        if not self.record or self.ts[-1][-1] != self.t:
            self.ts.append(np.array([self.t]))
            self.xs.append(self.w[:n].reshape(1, n).copy())
            self.ms.append(np.array([self.mode]))
        ht = np.array(self.hist_t)
        hh = np.array(self.hist) / np.maximum(ht, 1e-300)[:, None] if self.hist else None
        return Run(np.concatenate(self.ts), np.concatenate(self.xs),
                   np.concatenate(self.ms).astype(int), self.outcome, self.t,
                   np.sort(lam)[::-1], self.n_sw, self.events, ht, hh)


def indicator_gradient(x: np.ndarray, p: np.ndarray, old: int, new: int) -> np.ndarray:
    """Gradient of the switching indicator ``tau_old - tau_new`` at ``x`` (central differences
    of the compiled torque expressions would lose digits; use CasADi's exact Jacobian).

    Parameters
    ----------
    x : numpy.ndarray, shape (2,)
        State ``(theta, thetadot)`` [rad, rad/s].
    p : numpy.ndarray
        Closed-loop parameter vector (:func:`loop_params`).
    old, new : int
        Indices of the torques (control modes) before and after the switch.

    Returns
    -------
    numpy.ndarray, shape (2,)
        ``d(tau_old - tau_new)/dx`` [N m/rad, N m s/rad].
    """
    J = np.asarray(_taus_jacobian_fn()(x, p))
    return J[old] - J[new]


@lru_cache(maxsize=1)
def _taus_jacobian_fn() -> Any:
    import casadi as ca

    from symgait.lyapunov.closedloop import LOOP_PARAMS, closed_loop

    x = ca.SX.sym("x", 2)
    p = ca.SX.sym("p", len(LOOP_PARAMS))
    taus = closed_loop().events(x, p)[0]
    return ca.Function("taus_jac", [x, p], [ca.jacobian(taus, x)])
