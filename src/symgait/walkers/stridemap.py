"""The stride (Poincaré) map of a walker, batched, with a status per row and its exact Jacobian.

One stride from the state ``x0`` just after heel strike: fixed steps of
length ``h`` of the 8th-order Runge-Kutta method :mod:`~symgait.walkers.rk8`
on the derived swing dynamics, the guard evaluated after each step, the
heel strike located inside the step where it occurs (Newton on the length
``tau`` of the last, partial step) and the derived impact map applied:

``P(x0) = Delta(Phi_tau(x_k))``, ``g(Phi_tau(x_k)) = 0``, ``x_k`` = ``k`` whole steps.

The exact Jacobian is forward-mode differentiation of that discrete map
through the steps, the event time (implicit function theorem, which is the
saltation correction) and the impact:
``DP = DDelta (S - v g_x S / (g_x v))`` with ``S = d Phi_tau(x_k) / d x0`` and
``v = d Phi_tau(x_k) / d tau``.  Statuses per row: ``strike``, ``fall`` (the
hip reached the ground), ``no strike`` (none by ``t_max``; a swing that came
close and left again is *grazing*, reported with its closest approach) and
``diverged``.

Two implementations of the same definition: the compiled one
(:mod:`~symgait.walkers.compiled`, C from end to end, batched) and a Python
event search on CasADi's virtual machine (``backend="casadi"``; no compiler
needed; its derivatives by CasADi's own differentiation of the step), which
the tests hold against each other row by row.

Examples
--------
>>> import numpy as np
>>> sm = stride_map("simplest")
>>> p = parameter_vector(sm.info, {"gamma": 0.009})
>>> b = sm.strides(np.array([sm.info.guess, [0.3, 0.6, 0.4, 0.0]]), p)
>>> b.status_names
['strike', 'fall']
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from symgait.errors import InputError
from symgait.results import Result
from symgait.walkers.compiled import STATUS
from symgait.walkers.settings import MODELS, ModelInfo, model_info, parameter_vector

__all__ = ["MODELS", "GaitFailure", "ModelInfo", "StrideBatch", "StrideMap", "model_info",
           "parameter_vector", "stride_map"]

STRIKE, FALL, NO_STRIKE, DIVERGED = range(4)


class GaitFailure(InputError):
    """No heel strike, a fall, or a Newton iteration that did not converge.

    It is an :class:`~symgait.errors.InputError` naming the parameter whose
    value led there (``guess``, ``gamma``, ``noise``...), so the command line
    reports it in one line (as the flag) and exits with status 2.

    Parameters
    ----------
    argument : str
        The parameter.
    value : object
        Its value.
    allowed : str
        What went wrong, in words.

    Examples
    --------
    >>> try:
    ...     stride_map("simplest").step_only([0.6, 1.2, 0.8, 0.0], [0.009])
    ... except GaitFailure as exc:
    ...     print(exc.argument, "|", exc.allowed[:16])
    guess | the walker falls
    """


def fmt_state(x: Any) -> str:
    """A state as ``[a, b, ...]`` with 6 significant digits (for messages).

    Parameters
    ----------
    x : array_like
        The state (flattened).

    Returns
    -------
    str

    Examples
    --------
    >>> fmt_state([0.1, 2 / 3])
    '[0.1, 0.666667]'
    """
    return "[" + ", ".join(f"{float(v):.6g}" for v in np.ravel(x)) + "]"


@dataclass(frozen=True)
class StrideBatch(Result):
    """Strides of ``R`` rows: outcome, states and (on request) Jacobians.

    Attributes
    ----------
    x_next : ndarray (R, n)
        ``P(x0)``, the state just after the next heel strike (NaN where the
        stride failed).
    T : ndarray (R,)
        Stride time; for a failure the time it failed (``t_max`` for no strike).
    status : ndarray (R,) of int
        Index into :data:`~symgait.walkers.compiled.STATUS`.
    x_minus : ndarray (R, n)
        State just before the impact.
    g_peak : ndarray (R,)
        Closest approach of the heel-strike function to zero from below
        during the swing (``-inf`` if none): finite with no strike = grazing.
    strike_rate : ndarray (R,)
        ``dg/dt`` at the strike (``g_x f``; > 0 for a transversal strike).
    jacobian, flow_jacobian : ndarray (R, n, n) or None
        ``DP(x0)``, and ``d x- / d x0`` at a fixed event time.

    Examples
    --------
    >>> sm = stride_map("compass")
    >>> b = sm.strides(np.array([sm.info.guess]), parameter_vector(sm.info, None))
    >>> b.status_names, round(float(b.T[0]), 1)
    (['strike'], 0.7)
    """

    x_next: np.ndarray
    T: np.ndarray
    status: np.ndarray
    x_minus: np.ndarray
    g_peak: np.ndarray
    strike_rate: np.ndarray
    jacobian: np.ndarray | None = None
    flow_jacobian: np.ndarray | None = None

    @property
    def ok(self) -> np.ndarray:
        """Rows that ended in a heel strike."""
        return self.status == STRIKE

    @property
    def status_names(self) -> list[str]:
        """The status of each row by name."""
        return [STATUS[int(s)] for s in self.status]

    def message(self, r: int, t_max: float) -> str:
        """Why row ``r`` failed, in words (empty for a strike).

        Parameters
        ----------
        r : int
            The row.
        t_max : float
            The stride's time limit (named for "no strike").

        Returns
        -------
        str
            See :func:`failure_message`.

        Examples
        --------
        >>> nan = np.full((1, 4), np.nan)
        >>> b = StrideBatch(nan, np.array([0.52]), np.array([1]), nan, np.array([-np.inf]),
        ...                 np.array([np.nan]))
        >>> b.message(0, 3.0)
        'the walker falls (hip reaches the ground at t = 0.52)'
        """
        return failure_message(int(self.status[r]), float(self.T[r]), float(self.g_peak[r]),
                               t_max)


def failure_message(status: int, t: float, g_peak: float, t_max: float) -> str:
    """The words of a failed stride (``status`` as in :data:`STATUS`).

    Parameters
    ----------
    status : int
        The stride's status code (0 strike, 1 fall, 2 no strike, 3 diverged).
    t : float
        When it failed (model time units).
    g_peak : float
        Closest approach of the heel-strike function to zero from below
        (``-inf`` if none; finite means grazing).
    t_max : float
        The stride's time limit.

    Returns
    -------
    str
        The sentence; empty for a strike.

    Examples
    --------
    >>> failure_message(1, 0.52, -math.inf, 3.0)
    'the walker falls (hip reaches the ground at t = 0.52)'
    """
    graze = (f"the swing foot approached the ground (heel-strike function peaked at "
             f"{g_peak:.3g} < 0) and left it again (grazing)") if math.isfinite(g_peak) else ""
    if status == FALL:
        return f"the walker falls (hip reaches the ground at t = {t:.3g})"
    if status == NO_STRIKE:
        return f"no heel strike within t = {t_max:g}" + (f": {graze}" if graze else "")
    if status == DIVERGED:
        if graze:
            return f"no heel strike: {graze}; the motion then diverged"
        return "the stride diverged (no finite motion)"
    return ""


class _LazyDict(dict):
    """A dict whose missing ``lazy`` keys are built on first access."""

    def __init__(self, data: dict, lazy: dict[str, Any]) -> None:
        super().__init__(data)
        self._lazy = lazy

    def __missing__(self, key: str) -> Any:
        if key not in self._lazy:
            raise KeyError(key)
        self[key] = value = self._lazy[key]()
        return value


class StrideMap:
    """Stride map of one walker (built once per model and backend).

    Parameters
    ----------
    model : str
        ``"simplest"``, ``"compass"`` or ``"fivelink"``.
    backend : {"auto", "c", "casadi"}
        ``"c"``: the compiled stride (:mod:`~symgait.walkers.compiled`;
        ``"auto"`` when a compiler exists); ``"casadi"``: the Python event
        search on CasADi's virtual machine.
    ds : DerivationSet, optional
        The walkers' derivation (default: the cached one).
    functions : tuple, optional
        ``(f, impact, guard)`` replacing the model's (the five-link biped
        under another controller design); the ``"casadi"`` backend is used.

    Examples
    --------
    >>> sm = StrideMap("compass")
    >>> x_next, T = sm.step_only(sm.info.guess, parameter_vector(sm.info, None))
    >>> sm.backend, round(T, 1)
    ('c', 0.7)
    """

    def __init__(self, model: str, backend: str = "auto", ds: Any = None,
                 functions: tuple[Any, Any, Any] | None = None) -> None:
        if backend not in ("auto", "c", "casadi"):
            raise ValueError("backend must be 'auto', 'c' or 'casadi'")
        self.info = model_info(model)
        self._ds, self._functions = ds, functions
        self.compiled = None
        if functions is None and backend != "casadi":
            from symgait.codegen.build import compiler

            if backend == "c" or compiler() is not None:
                from symgait.walkers.compiled import compiled_stride

                self.compiled = compiled_stride(model)
        self.backend = "c" if self.compiled is not None else "casadi"

    @functools.cached_property
    def casadi(self) -> dict[str, Any]:
        """CasADi functions: the pieces (``rhs``, ``dynamics``, ``guard``, ``guard_dx``,
        ``delta``, ``impact``), ``step`` ``(x, h, p) -> x_next`` of one Runge-Kutta step
        and (built on first use) ``step_sens`` ``(x, h, p) -> (x_next, d/dx, d/dh)``."""
        from symgait.walkers import rk8
        from symgait.walkers.compiled import model_functions

        fns = model_functions(self.info.name, self._ds, self._functions)
        fns["step"] = rk8.casadi_step(fns["rhs"], len(self.info.state), len(self.info.params))
        return _LazyDict(fns, {"step_sens": self._step_sens})

    def _step_sens(self) -> Any:
        import casadi as ca

        n, n_p = len(self.info.state), len(self.info.params)
        x, h, p = ca.MX.sym("x", n), ca.MX.sym("h"), ca.MX.sym("p", n_p)
        out = self.casadi["step"](x, h, p)
        return ca.Function("rk8_step_sens", [x, h, p],
                           [out, ca.jacobian(out, x), ca.jacobian(out, h)])

    # ----------------------------------------------------------------- batches
    def strides(self, X0: Any, p: Any, *, jacobian: bool = False, flow_jacobian: bool = False,
                threads: int | None = None) -> StrideBatch:
        """One stride from each row of ``X0`` (``(R, n)``).

        Parameters
        ----------
        X0 : array (R, n)
            States just after heel strike.
        p : array (n_p,) or (R, n_p)
            Parameters, shared or one row per state (e.g. a slope per row).
        jacobian, flow_jacobian : bool
            Also the Jacobians (see :class:`StrideBatch`).
        threads : int, optional
            Threads of the compiled batch (default: CPU count for large
            batches, 1 for small ones).

        Returns
        -------
        StrideBatch
        """
        X0 = np.atleast_2d(np.asarray(X0, dtype=float))
        n = len(self.info.state)
        if X0.shape[1] != n:
            raise InputError("X0", X0.shape,
                             f"must have {n} columns ({', '.join(self.info.state)})")
        P = np.asarray(p, dtype=float)
        n_p = len(self.info.params)
        if P.shape not in ((n_p,), (X0.shape[0], n_p)):
            raise InputError("p", P.shape, f"must have shape ({len(self.info.params)},) or "
                             f"({X0.shape[0]}, {len(self.info.params)})")
        if self.compiled is not None:
            if threads is None:
                from symgait.walkers.compiled import default_threads

                threads = default_threads() if X0.shape[0] >= 32 else 1
            r = self.compiled(X0, P, self.info.opts, jacobian=jacobian,
                              flow_jacobian=flow_jacobian, threads=threads)
        else:
            r = self._python_strides(X0, P, jacobian or flow_jacobian)
        return StrideBatch(r["x_next"], r["T"], r["status"].astype(int), r["x_minus"],
                           r["info"][:, 0], r["info"][:, 1],
                           r.get("jacobian") if jacobian else None,
                           r.get("flow_jacobian") if flow_jacobian else None)

    def _one(self, x0: Any, p: Any, jacobian: bool) -> tuple[StrideBatch, np.ndarray]:
        x0 = np.asarray(x0, dtype=float)
        b = self.strides(x0[None, :], p, jacobian=jacobian)
        if b.status[0] != STRIKE:
            raise GaitFailure("guess", fmt_state(x0), b.message(0, self.info.t_max))
        return b, x0

    def __call__(self, x0: Any, p: Any) -> tuple[np.ndarray, np.ndarray, float]:
        """``(P(x0), DP(x0), T)`` for one stride; :class:`GaitFailure` if it fails."""
        b, _ = self._one(x0, p, True)
        return b.x_next[0], b.jacobian[0], float(b.T[0])

    def step_only(self, x0: Any, p: Any) -> tuple[np.ndarray, float]:
        """``(P(x0), T)`` without the Jacobian.

        Parameters
        ----------
        x0 : array_like
            State just after heel strike.
        p : array_like
            Parameter vector (:func:`parameter_vector`).

        Returns
        -------
        x_next : numpy.ndarray
            ``P(x0)``.
        T : float
            The stride time.

        Raises
        ------
        GaitFailure
            If the stride does not end in a heel strike.
        """
        b, _ = self._one(x0, p, False)
        return b.x_next[0], float(b.T[0])

    def event_time(self, x0: Any, p: Any) -> float:
        """Heel-strike time from ``x0``; :class:`GaitFailure` on a fall or no strike.

        Parameters
        ----------
        x0 : array_like
            State just after heel strike.
        p : array_like
            Parameter vector.

        Returns
        -------
        float
            The time of the next heel strike.
        """
        return self.step_only(x0, p)[1]

    def flow(self, X0: Any, p: Any, h: Any, K: int) -> tuple[np.ndarray, np.ndarray]:
        """``K`` Runge-Kutta steps of length ``h`` (scalar or one per row) from each row of
        ``X0`` without events (the nodes of a continuous recording,
        :mod:`symgait.walkers.record`).

        Parameters
        ----------
        X0 : array_like
            Initial states, ``(R, n)`` (or one state ``(n,)``).
        p : array_like
            Parameters, ``(n_p,)`` for every row or ``(R, n_p)``.
        h : float or array_like
            Step length, scalar or ``(R,)`` (model time units).
        K : int
            Number of steps.

        Returns
        -------
        xs : numpy.ndarray
            Shape ``(R, K, n)``: the states after each step.
        gs : numpy.ndarray
            Shape ``(R, K, 3)``: the guard after each step.
        """
        X0 = np.atleast_2d(np.asarray(X0, dtype=float))
        P = np.asarray(p, dtype=float)
        H = np.broadcast_to(np.asarray(h, dtype=float), (X0.shape[0],))
        if self.compiled is not None:
            return self.compiled.flow(X0, P, H, int(K))
        xs = np.empty((X0.shape[0], int(K), X0.shape[1]))
        gs = np.empty((X0.shape[0], int(K), 3))
        for r, x in enumerate(X0):
            pr = P if P.ndim == 1 else P[r]
            for k in range(int(K)):
                x = self._eval("step", x, H[r], pr)
                xs[r, k], gs[r, k] = x, self._eval("guard", x, pr)
        return xs, gs

    def trajectory(self, x0: Any, p: Any, T: float, n: int = 200
                   ) -> tuple[np.ndarray, np.ndarray]:
        """Times and states of one stride of duration ``T`` (``n`` equal Runge-Kutta steps).

        Parameters
        ----------
        x0 : array_like
            State just after heel strike.
        p : array_like
            Parameter vector.
        T : float
            Duration (usually the stride time).
        n : int, optional
            Number of steps (default 200).

        Returns
        -------
        t : numpy.ndarray
            Shape ``(n + 1,)``, from 0 to ``T``.
        x : numpy.ndarray
            Shape ``(n + 1, dim)``: the states (no event handling).
        """
        step = self.casadi["step"]
        xs = [np.asarray(x0, dtype=float)]
        for _ in range(n):
            xs.append(np.asarray(step(xs[-1], T / n, p)).ravel())
        return np.linspace(0.0, T, n + 1), np.array(xs)

    # ----------------------------------------------------- the Python event search
    def _python_strides(self, X0: np.ndarray, P: np.ndarray, want_jac: bool) -> dict:
        R, n = X0.shape
        out = {"x_next": np.full((R, n), np.nan), "T": np.zeros(R),
               "status": np.zeros(R, np.int32), "x_minus": np.full((R, n), np.nan),
               "info": np.tile([-np.inf, np.nan], (R, 1))}
        if want_jac:
            out["jacobian"] = np.full((R, n, n), np.nan)
            out["flow_jacobian"] = np.full((R, n, n), np.nan)
        for r in range(R):
            p = P if P.ndim == 1 else P[r]
            res = self._python_stride(X0[r], p, want_jac)
            out["status"][r], out["T"][r], out["info"][r, 0] = res["status"], res["T"], res["peak"]
            if res["status"] == STRIKE:
                out["x_next"][r], out["x_minus"][r] = res["x_next"], res["x_minus"]
                out["info"][r, 1] = res["rate"]
                if want_jac:
                    out["jacobian"][r], out["flow_jacobian"][r] = res["jac"], res["flow"]
        return out

    def _eval(self, key: str, *args: Any) -> Any:
        """Evaluate a CasADi piece: one flat array per output (matrices row-major)."""
        res = [np.asarray(r, dtype=float).ravel() for r in self.casadi[key].call(list(args))]
        return res[0] if len(res) == 1 else res

    def _rate(self, x: np.ndarray, p: np.ndarray) -> float:
        return float(self._eval("guard_dx", x, p) @ self._eval("rhs", x, p))

    def _locate(self, xk: np.ndarray, a: float, b: float, ga: float, gb: float,
                p: np.ndarray) -> tuple[float, np.ndarray, float]:
        """The partial step to the strike in ``(a, b]`` (safeguarded Newton, as the C)."""
        scale = b
        tau = a + (b - a) * ga / (ga - gb)
        for _ in range(60):
            xe = self._eval("step", xk, tau, p)
            g = self._eval("guard", xe, p)[0]
            rate = self._rate(xe, p)
            if g == 0.0:
                break
            if g < 0:
                a = tau
            else:
                b = tau
            nxt = tau - g / rate if rate > 0 else 0.5 * (a + b)
            if not a < nxt < b:
                nxt = 0.5 * (a + b)
            if abs(nxt - tau) <= 1e-15 * scale or b - a <= 1e-15 * scale:
                break
            tau = nxt
        return tau, xe, rate

    def _extremum(self, xk: np.ndarray, h: float, d0: float, d1: float, sign: float,
                  p: np.ndarray) -> tuple[float, float]:
        """The most extreme guard value inside a step whose rate changes sign (Illinois on
        the rate; ``sign`` +1 a maximum, -1 a minimum), stopping at the first value of the
        sign that matters; ``(tau, g)`` of the most extreme value found (as the C)."""
        a, b, da, db, side = 0.0, h, d0, d1, 0
        best = (0.0, -sign * math.inf)
        for _ in range(8):
            tau = (a * db - b * da) / (db - da)
            x = self._eval("step", xk, tau, p)
            g = float(self._eval("guard", x, p)[0])
            if sign * g > sign * best[1]:
                best = (tau, g)
            if (g >= 0) if sign > 0 else (g < 0):
                break
            d = self._rate(x, p)
            if sign * d > 0:
                a, da = tau, d
                if side == 1:
                    db *= 0.5
                side = 1
            else:
                b, db = tau, d
                if side == -1:
                    da *= 0.5
                side = -1
            if b - a <= 1e-9 * h:
                break
        return best

    def _bracket(self, x: np.ndarray, g: np.ndarray, gn: np.ndarray, d: float, dn: float,
                 h: float, t0: float, p: np.ndarray, res: dict
                 ) -> tuple[float, float, float, float]:
        """``(a, b, g(a), g(b))`` of a strike inside the step, ``b = 0`` if none (as the C)."""
        if g[0] < 0 <= gn[0]:
            return 0.0, h, float(g[0]), float(gn[0])
        if g[0] < 0 and gn[0] < 0 and d > 0 > dn:  # a peak inside the step
            tau_pk, g_pk = self._extremum(x, h, d, dn, 1.0, p)
            if g_pk >= 0:
                return 0.0, tau_pk, float(g[0]), g_pk
            if t0 + tau_pk >= self.info.t_min:
                res["peak"] = max(res["peak"], g_pk)
        elif g[0] >= 0 and gn[0] >= 0 and d < 0 < dn:  # a dip inside the step
            tau_dp, g_dp = self._extremum(x, h, d, dn, -1.0, p)
            if g_dp < 0:
                return tau_dp, h, g_dp, float(gn[0])
        return 0.0, 0.0, 0.0, 0.0

    def _python_stride(self, x0: np.ndarray, p: np.ndarray, want_jac: bool) -> dict:
        info = self.info
        h, t_min = info.h, info.t_min
        res: dict[str, Any] = {"status": DIVERGED, "T": 0.0, "peak": -math.inf}
        x, S = np.array(x0, dtype=float), np.eye(len(x0))
        if not np.all(np.isfinite(x)):
            return res
        g, d = self._eval("guard", x, p), self._rate(x, p)
        for k in range(math.ceil(info.t_max / h)):
            t0, t1 = k * h, (k + 1) * h
            res["T"] = t1
            if want_jac:
                xn, Jx, _ = self._eval("step_sens", x, h, p)
                Sn = Jx.reshape(len(x), len(x)) @ S
            else:
                xn = self._eval("step", x, h, p)
            if not np.all(np.isfinite(xn)):
                return res
            gn, dn = self._eval("guard", xn, p), self._rate(xn, p)
            if not (np.all(np.isfinite(gn)) and math.isfinite(dn)):
                return res
            if gn[2] <= 0:
                return {**res, "status": FALL}
            a = b = 0.0
            if t1 >= t_min:
                a, b, ga, gb = self._bracket(x, g, gn, d, dn, h, t0, p, res)
            if b > 0:
                tau, xe, rate = self._locate(x, a, b, ga, gb, p)
                if t0 + tau >= t_min and self._eval("guard", xe, p)[1] < 0:
                    res.update(status=STRIKE, T=t0 + tau, x_minus=xe, rate=rate)
                    if not want_jac:
                        res["x_next"] = self._eval("delta", xe, p)
                    else:
                        res.update(self._python_jacobian(x, tau, p, S, xe))
                    if not np.all(np.isfinite(res["x_next"])):
                        res["status"] = DIVERGED
                    return res
            x, g, d = xn, gn, dn
            if want_jac:
                S = Sn
        return {**res, "status": NO_STRIKE, "T": info.t_max}

    def _python_jacobian(self, xk: np.ndarray, tau: float, p: np.ndarray, S: np.ndarray,
                         xe: np.ndarray) -> dict:
        n = len(xk)
        _, Jx, v = self._eval("step_sens", xk, tau, p)
        Se = Jx.reshape(n, n) @ S
        gx = self._eval("guard_dx", xe, p)
        dxe = Se - np.outer(v, gx @ Se) / (gx @ v)
        xp, D = self._eval("impact", xe, p)
        return {"x_next": xp, "jac": D.reshape(n, n) @ dxe, "flow": Se}


@functools.lru_cache(maxsize=8)
def stride_map(model: str, backend: str = "auto") -> StrideMap:
    """The :class:`StrideMap` of ``model``, built once per process.

    Parameters
    ----------
    model : str
        ``"simplest"``, ``"compass"`` or ``"fivelink"``.
    backend : {"auto", "c", "casadi"}
        See :class:`StrideMap`.

    Returns
    -------
    StrideMap

    Examples
    --------
    >>> stride_map("simplest") is stride_map("simplest")
    True
    """
    return StrideMap(model, backend)
