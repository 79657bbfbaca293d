"""The stride (Poincaré) map at heel strike, its exact Jacobian, fixed points, multipliers.

One stride from the state just after heel strike ``x0``: a fixed-step
Runge-Kutta (RK4) flow of the derived swing dynamics, the heel-strike event
located exactly for that discrete flow, and the derived impact map:

``P(x0) = Delta(Phi_N(x0, T(x0)))`` with ``g(Phi_N(x0, T)) = 0``,

where ``Phi_N(x0, T)`` takes ``N`` RK4 steps of length ``T / N``.  Because
``N`` is fixed, ``Phi_N`` is a smooth function of ``(x0, T)``, the event time
is found by Newton's method on ``T`` and the Jacobian follows by algorithmic
differentiation (CasADi) through the flow, the event time (implicit function
theorem, which is the saltation correction) and the impact:

``DP = DDelta (Phi_x - Phi_T g_x Phi_x / (g_x Phi_T))``.

The event is bracketed first by a coarse pass (same RK4, fixed small step),
which also detects falls.  The CasADi functions are generated as C, compiled
and loaded when a C compiler is present (``backend="auto"``).

Examples
--------
>>> from symgait.walkers.poincare import find_gait
>>> gait = find_gait("simplest", {"gamma": 0.009})
>>> round(float(gait.fixed_point[0]), 6), gait.stable
(0.200311, True)
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from symgait.errors import InputError

#: Models with a stride map (the passive walkers from the derivation set, then the
#: five-link biped from its own cached derivation).
MODELS = ("simplest", "compass", "fivelink")


class GaitFailure(InputError):
    """No heel strike, a fall, or a Newton iteration that did not converge.

    It is an :class:`~symgait.errors.InputError` naming the argument whose
    value led there (``--guess``, ``--gamma``, ``--noise``...), so the command
    line reports it in one line and exits with status 2.
    """


@dataclass(frozen=True)
class ModelInfo:
    """Numerical settings of one walker."""

    name: str
    state: tuple[str, ...]
    params: tuple[str, ...]
    defaults: dict[str, float]
    guess: tuple[float, ...]
    n_steps: int  # RK4 steps over one stride in the exact (fine) map
    h_coarse: float  # step of the bracketing pass
    t_max: float  # no heel strike before this: failure
    t_min: float  # ignore guard crossings before this (start of the step)
    one_direction: bool = False  # stride Jacobian one AD direction at a time (smaller C)


def model_info(model: str) -> ModelInfo:
    """Settings of ``model`` (``"simplest"`` or ``"compass"``)."""
    if model == "simplest":
        from symgait.walkers import simplest as m

        return ModelInfo("simplest", m.STATE, m.PARAMS, dict(m.DEFAULT_PARAMS), m.GUESS,
                         n_steps=400, h_coarse=0.02, t_max=12.0, t_min=0.3)
    if model == "compass":
        from symgait.walkers import compass as c

        return ModelInfo("compass", c.STATE, c.PARAMS, dict(c.DEFAULT_PARAMS), c.GUESS,
                         n_steps=300, h_coarse=0.004, t_max=3.0, t_min=0.05)
    if model == "fivelink":
        from symgait.walkers import fivelink as g5

        return ModelInfo("fivelink", g5.STATE, g5.PARAMS, dict(g5.DEFAULT_PARAMS), g5.GUESS,
                         n_steps=g5.N_STEPS, h_coarse=0.002, t_max=3.0, t_min=0.05,
                         one_direction=True)
    raise InputError("--model", model, "must be one of " + ", ".join(MODELS))


def parameter_vector(info: ModelInfo, params: dict[str, float] | None) -> np.ndarray:
    """Defaults overridden by ``params``, validated, in the order of ``info.params``."""
    from symgait.errors import require_positive, require_range

    vals = dict(info.defaults)
    for k, v in (params or {}).items():
        if k not in info.params:
            raise InputError(k, v, f"is not a parameter of {info.name} ({', '.join(info.params)})")
        vals[k] = v
    out = []
    for k in info.params:
        if k == "gamma":
            out.append(require_range("--gamma", vals[k], -0.5, 0.5))
        else:
            out.append(require_positive(k, vals[k]))
    return np.array(out)


class StrideMap:
    """Compiled stride map of one walker (built once per model and backend).

    Parameters
    ----------
    model : str
        ``"simplest"`` or ``"compass"``.
    backend : {"auto", "c", "casadi"}
        ``"c"``: generated C compiled and loaded (``"auto"`` when a compiler
        exists); ``"casadi"``: CasADi's virtual machine.
    ds : DerivationSet, optional
        The walkers' derivation (default: the cached one).
    functions : tuple, optional
        ``(f, impact, guard)`` replacing the model's (the five-link biped
        under another controller design); CasADi's virtual machine is used.
    """

    def __init__(self, model: str, backend: str = "auto", ds: Any = None,
                 functions: tuple[Any, Any, Any] | None = None) -> None:
        import casadi as ca

        from symgait.codegen.casadi_bridge import casadi_function
        from symgait.models import derivation

        self.info = model_info(model)
        if functions is not None:
            f, imp, grd = functions
            backend = "casadi"
        elif model == "fivelink":  # a controlled walker, from its own cached derivation
            from symgait.walkers.fivelink import stride_functions

            f, imp, grd = stride_functions()
        else:
            ds = ds if ds is not None else derivation("walkers")
            f = casadi_function(ds.function(f"walkers_{model}_dynamics"))
            imp = casadi_function(ds.function(f"walkers_{model}_impact"))
            grd = casadi_function(ds.function(f"walkers_{model}_guard"))
        n, npar, N = len(self.info.state), len(self.info.params), self.info.n_steps
        x, p, h = ca.SX.sym("x", n), ca.SX.sym("p", npar), ca.SX.sym("h")

        def fx(z: Any) -> Any:
            return f(z, p)[0]

        k1 = fx(x)
        k2 = fx(x + h / 2 * k1)
        k3 = fx(x + h / 2 * k2)
        k4 = fx(x + h * k3)
        # max_num_dir = 1: the stride Jacobian by one forward direction at a time (a loop
        # in the C) rather than all n at once (n times the code of one step)
        opts = {"max_num_dir": 1} if self.info.one_direction else {}
        step = ca.Function("rk4", [x, h, p], [x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)], opts)
        self._step = step
        K = 64
        traj = step.mapaccum("traj", K)
        gm = grd.map(K)
        X0, Hc, P = ca.MX.sym("x0", n), ca.MX.sym("h"), ca.MX.sym("p", npar)
        xs = traj(X0, ca.repmat(Hc, 1, K), ca.repmat(P, 1, K))
        gs = gm(xs, ca.repmat(P, 1, K))
        coarse = ca.Function(f"walkers_{model}_coarse", [X0, Hc, P], [xs, gs],
                             ["x0", "h", "p"], ["xs", "gs"])
        T = ca.MX.sym("T")
        fold = step.fold(N)
        xe = fold(X0, ca.repmat(T / N, 1, N), ca.repmat(P, 1, N))
        ge = grd(xe, P)[0]
        event = ca.Function(f"walkers_{model}_event", [X0, T, P],
                            [ge, ca.jacobian(ge, T), xe], ["x0", "T", "p"], ["g", "g_T", "xe"])
        # the impact's first output only: differentiating its Jacobian output too would
        # put second derivatives of the impact map into the stride's C
        isym = ca.MX if imp.is_a("MXFunction") else ca.SX
        xs_, ps_ = isym.sym("x", n), isym.sym("p", npar)
        imp_x = ca.Function("impact_map", [xs_, ps_],
                            [imp.call([xs_, ps_], isym is ca.MX, False)[0]])
        xn = imp_x(xe, P)
        gx, gT = ca.jacobian(ge, X0), ca.jacobian(ge, T)
        Jx, JT = ca.jacobian(xn, X0), ca.jacobian(xn, T)
        jac = Jx - ca.mtimes(JT, gx) / gT
        # row-major like every generated Jacobian: jac[i * n + j] = dP_i / dx0_j
        stride = ca.Function(f"walkers_{model}_stride", [X0, T, P],
                             [xn, ca.reshape(jac.T, n * n, 1), xe, ge],
                             ["x0", "T", "p"], ["x_next", "jac_x_next_x0", "xe", "g"])
        # the continuous-time saltation form, for the checks
        Xs = ca.MX.sym("xs", n)
        pieces = ca.Function("pieces", [Xs, P], [f(Xs, P)[0], ca.jacobian(imp(Xs, P)[0], Xs),
                                                 ca.jacobian(grd(Xs, P)[0], Xs)])
        fe, Dd, gxe = pieces(xe, P)
        Phi = ca.jacobian(xe, X0)
        S = ca.MX.eye(n) - ca.mtimes(fe, gxe) / ca.mtimes(gxe, fe)
        salt = ca.Function(f"walkers_{model}_saltation", [X0, T, P],
                           [ca.mtimes(Dd, ca.mtimes(S, Phi))], ["x0", "T", "p"], ["jac"])
        self.casadi = {"coarse": coarse, "event": event, "stride": stride, "saltation": salt,
                       "dynamics": f, "impact": imp, "guard": grd}
        self.backend = "casadi"
        if backend not in ("auto", "c", "casadi"):
            raise ValueError("backend must be 'auto', 'c' or 'casadi'")
        self.fn = dict(self.casadi)
        if backend != "casadi":
            from symgait.codegen.batch import compiler

            if compiler() is not None or backend == "c":
                for key in C_FUNCTIONS:
                    self.fn[key] = _compiled(self.casadi[key], _c_files(model, key,
                                                                        self.casadi[key]))
                self.backend = "c"

    # ----------------------------------------------------------------- pieces
    def event_time(self, x0: np.ndarray, p: np.ndarray) -> float:
        """Heel-strike time from ``x0`` (bracketed coarsely, refined by Newton).

        Raises
        ------
        GaitFailure
            On a fall (hip below the slope) or no heel strike before ``t_max``.
        """
        info = self.info
        h = info.h_coarse
        x = np.asarray(x0, dtype=float)
        t = 0.0
        g_prev = g_pp = None
        g_peak = -math.inf  # closest approach to a strike (a local maximum of g below 0)
        while t < info.t_max:
            xs, gs = self.fn["coarse"](x, h, p)
            xs, gs = np.asarray(xs), np.asarray(gs)
            finite = np.all(np.isfinite(xs), axis=0) & np.all(np.isfinite(gs), axis=0)
            n_ok = int(np.argmin(finite)) if not finite.all() else xs.shape[1]
            for k in range(n_ok):
                tk = t + (k + 1) * h
                gk, acc, fall = gs[0, k], gs[1, k], gs[2, k]
                if (g_pp is not None and tk - h >= info.t_min and g_pp < g_prev > gk
                        and g_prev < 0 and acc < 0):
                    g_peak = max(g_peak, g_prev)
                if fall <= 0:
                    raise GaitFailure("--guess", _fmt(x0),
                                      f"the walker falls (hip reaches the ground at t = {tk:.3g})")
                if (g_prev is not None and tk - h >= info.t_min and g_prev < 0 <= gk
                        and acc < 0):
                    t_guess = tk - h + h * g_prev / (g_prev - gk)
                    return self._refine(x0, t_guess, p)
                g_pp, g_prev = g_prev, gk
            if n_ok < xs.shape[1]:
                why = "the stride diverged (no finite motion)"
                if np.isfinite(g_peak):
                    why = (f"no heel strike: the swing foot approached the ground (heel-strike "
                           f"function peaked at {g_peak:.3g} < 0) and left it again (grazing); "
                           "the motion then diverged")
                raise GaitFailure("--guess", _fmt(x0), why)
            x = xs[:, -1]
            t += xs.shape[1] * h
        raise GaitFailure("--guess", _fmt(x0), f"no heel strike within t = {info.t_max}")

    def _refine(self, x0: np.ndarray, T: float, p: np.ndarray) -> float:
        for _ in range(30):
            g, gT, _ = self.fn["event"](x0, T, p)
            g, gT = float(g), float(gT)
            dT = -g / gT
            T += dT
            if abs(dT) < 1e-14 * max(1.0, T):
                return T
        if abs(g) < 1e-10:
            return T
        raise GaitFailure("--guess", _fmt(x0), "the heel-strike event did not converge")

    def __call__(self, x0: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
        """``(P(x0), DP(x0), T)`` for one stride."""
        x0 = np.asarray(x0, dtype=float)
        T = self.event_time(x0, p)
        xn, J, _, _ = self.fn["stride"](x0, T, p)
        n = len(x0)
        return np.asarray(xn).ravel(), np.asarray(J).reshape(n, n), T

    def step_only(self, x0: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, float]:
        """``(P(x0), T)`` without the Jacobian."""
        x0 = np.asarray(x0, dtype=float)
        T = self.event_time(x0, p)
        _, _, xe = self.fn["event"](x0, T, p)
        xn = self.casadi["impact"](np.asarray(xe).ravel(), p)[0]
        return np.asarray(xn).ravel(), T

    def step_batch(self, X0: np.ndarray, p: np.ndarray, T0: np.ndarray) -> np.ndarray:
        """``P(x)`` for each row of ``X0`` (``(R, n)``), near a gait with event times ``T0``.

        Newton on the event time from the guesses ``T0`` (``(R,)``), all rows
        in one call of the compiled event function.  A row whose event time
        differs from ``T0`` by more than 5%, does not converge, crosses the
        guard downwards, is not the first strike of the coarse pass, or ends in
        an unaccepted strike or a fall is recomputed by :meth:`step_only`
        (which names the failure).
        """
        X0 = np.asarray(X0, dtype=float)
        T = np.array(T0, dtype=float).reshape(1, -1)
        Tg = T.copy()
        for _ in range(12):
            g, gT, xe = self.fn["event"](X0.T, T, p)
            dT = -np.asarray(g) / np.asarray(gT)
            if np.all(np.abs(dT) < 1e-13 * np.maximum(1.0, np.abs(T))):
                break
            T = T + dT
        xe = np.asarray(xe)
        gd = np.asarray(self.casadi["guard"](xe, p)).reshape(3, -1)
        ok = ((np.abs(np.asarray(g)) < 1e-10) & (np.asarray(gT) > 0)
              & (np.abs(T - Tg) < 0.05 * Tg) & (gd[1:2] < 0) & (gd[2:3] > 0)
              & np.all(np.isfinite(xe), axis=0, keepdims=True)).ravel()
        assert ok.shape == (X0.shape[0],)
        ok &= self._first_strike(X0, T.ravel(), p)
        out = np.asarray(self.casadi["impact"](xe, p)[0]).T
        for r in np.flatnonzero(~ok):
            out[r], _ = self.step_only(X0[r], p)
        return out

    def _first_strike(self, X0: np.ndarray, T: np.ndarray, p: np.ndarray) -> np.ndarray:
        """Rows whose coarse pass up to ``T`` neither falls nor strikes before ``T``."""
        info = self.info
        h, R = info.h_coarse, X0.shape[0]
        x = X0.T
        ok = np.ones(R, dtype=bool)
        g_prev = np.full(R, np.nan)
        t = 0.0
        while t < T.max() - 2 * h:
            xs, gs = self.fn["coarse"](x, h, p)
            xs = np.asarray(xs).reshape(len(X0[0]), R, -1)
            gs = np.asarray(gs).reshape(3, R, -1)
            K = gs.shape[2]
            tk = t + h * np.arange(1, K + 1)
            before = tk[None, :] < T[:, None] - 2 * h
            ok &= ~np.any(before & ~(gs[2] > 0), axis=1)
            gp = np.concatenate([g_prev[:, None], gs[0, :, :-1]], axis=1)
            cross = (gp < 0) & (gs[0] >= 0) & (gs[1] < 0) & (tk - h >= info.t_min)[None, :]
            ok &= ~np.any(before & cross, axis=1)
            g_prev, x, t = gs[0, :, -1], xs[:, :, -1], t + K * h
        return ok

    def trajectory(self, x0: np.ndarray, p: np.ndarray, T: float,
                   n: int = 200) -> tuple[np.ndarray, np.ndarray]:
        """Times and states of one stride (``n`` RK4 steps to the event time ``T``)."""
        xs = [np.asarray(x0, dtype=float)]
        h = T / n
        for _ in range(n):
            xs.append(np.asarray(self._step(xs[-1], h, p)).ravel())
        return np.linspace(0.0, T, n + 1), np.array(xs)


#: The stride-map functions generated as C (``derivations/walkers/c/walkers_<model>_<key>.c``).
C_FUNCTIONS = {
    "coarse": "64 RK4 steps of a given length h from x0 (bracketing pass): xs[n x 64] "
              "(column k: state after k + 1 steps), gs[3 x 64] (guard outputs after each step)",
    "event": "heel-strike residual after N RK4 steps of length T / N from x0: g(x-), dg/dT, x-",
    "stride": "stride map at an event time T (from walkers_<model>_event): x_next = P(x0), "
              "jac_x_next_x0 = DP(x0) row-major (saltation included), x- (before impact), g(x-)",
}


def _c_files(model: str, key: str, f: Any) -> dict[str, str]:
    from symgait.codegen.cgen import function_c

    return function_c(f, f"{model} walker: {C_FUNCTIONS[key].replace('<model>', model)}")


def _compiled(f: Any, files: dict[str, str]) -> Any:
    """Compile the generated C of a CasADi function (cached) and load it back."""
    from symgait.codegen.build import load_external

    return load_external(f, files)


#: The five-link biped's own pieces, generated as C beside its stride map.
FIVELINK_C = {
    "dynamics": "five-link biped, closed loop (HZD controller): xdot = f(x), joint torques u, "
                "jac_xdot_x = df/dx row-major",
    "impact": "five-link biped heel strike: x_plus = Delta(x-), jac_x_plus_x row-major",
    "guard": "five-link biped: (-swing-foot height normal to the slope, 1/2 - phase s, "
             "hip height)",
}


def fivelink_c_sources() -> dict[str, str]:
    """C of the five-link biped's closed-loop dynamics, impact and guard (see :data:`FIVELINK_C`).

    Examples
    --------
    >>> sorted(fivelink_c_sources())[:2]
    ['walkers_fivelink_dynamics.c', 'walkers_fivelink_dynamics.h']
    """
    import casadi as ca

    from symgait.codegen.cgen import function_c
    from symgait.walkers.fivelink import stride_functions

    f, imp, grd = stride_functions()
    x, p = ca.SX.sym("x", 10), ca.SX.sym("p", 1)
    xdot, u = f(x, p)
    dyn = ca.Function("walkers_fivelink_dynamics", [x, p],
                      [xdot, u, ca.reshape(ca.jacobian(xdot, x).T, -1, 1)], ["x", "p"],
                      ["xdot", "u", "jac_xdot_x"])
    out: dict[str, str] = {}
    for key, fn in (("dynamics", dyn), ("impact", imp), ("guard", grd)):
        out.update(function_c(fn, FIVELINK_C[key]))
    return out


def stride_c_sources(model: str, ds: Any = None) -> dict[str, str]:
    """C sources and headers of the stride map of ``model`` (see :data:`C_FUNCTIONS`).

    ``walkers_<model>_stride`` (x0, T, p) -> (P(x0), DP(x0), x-, g),
    ``walkers_<model>_event`` (x0, T, p) -> (g, dg/dT, x-), the event-time
    residual, and ``walkers_<model>_coarse`` (x0, h, p) -> (xs, gs), the
    bracketing pass; the same C the Python stride map compiles and runs.

    Examples
    --------
    >>> src = stride_c_sources("simplest")
    >>> sorted(src)[:2]
    ['walkers_simplest_coarse.c', 'walkers_simplest_coarse.h']
    >>> len(src)
    6
    """
    sm = StrideMap(model, "casadi", ds)
    out: dict[str, str] = {}
    for key in C_FUNCTIONS:
        out.update(_c_files(model, key, sm.casadi[key]))
    return out


@functools.lru_cache(maxsize=8)
def stride_map(model: str, backend: str = "auto") -> StrideMap:
    """The (cached) :class:`StrideMap` of ``model``."""
    return StrideMap(model, backend)


def _fmt(x: Any) -> str:
    return "[" + ", ".join(f"{float(v):.6g}" for v in np.ravel(x)) + "]"


@dataclass
class Gait:
    """A period-one gait: fixed point of the stride map and its multipliers.

    ``fixed_point`` is the state just after heel strike; ``period`` the stride
    time; ``jacobian`` the stride map's Jacobian there (algorithmic
    differentiation); ``multipliers`` its eigenvalues, largest modulus first.
    """

    model: str
    state: tuple[str, ...]
    params: dict[str, float]
    fixed_point: np.ndarray
    period: float
    jacobian: np.ndarray
    multipliers: np.ndarray = field(default_factory=lambda: np.zeros(0))
    iterations: int = 0
    residual: float = math.nan

    @property
    def stable(self) -> bool:
        """All multipliers strictly inside the unit circle."""
        return bool(np.max(np.abs(self.multipliers)) < 1.0)

    @property
    def spectral_radius(self) -> float:
        """Largest multiplier modulus."""
        return float(np.max(np.abs(self.multipliers)))

    def as_dict(self) -> dict[str, Any]:
        """The public JSON form: ``fixed_point``, ``period``, ``multipliers``, ``stable``."""
        return {
            "model": self.model,
            "params": {k: float(v) for k, v in self.params.items()},
            "state": list(self.state),
            "fixed_point": {k: float(v) for k, v in zip(self.state, self.fixed_point,
                                                          strict=True)},
            "period": float(self.period),
            "multipliers": [{"re": float(z.real), "im": float(z.imag), "abs": float(abs(z))}
                            for z in self.multipliers],
            "stable": self.stable,
            "newton_iterations": self.iterations,
            "residual": float(self.residual),
        }


def sorted_eigvals(J: np.ndarray) -> np.ndarray:
    """Eigenvalues by decreasing modulus (conjugate pairs: positive imaginary part first)."""
    ev = np.linalg.eigvals(J)
    return ev[np.lexsort((-ev.imag, -np.round(np.abs(ev), 12)))]


def find_gait(
    model: str,
    params: dict[str, float] | None = None,
    guess: Any = None,
    *,
    tol: float = 1e-11,
    max_iter: int = 40,
    backend: str = "auto",
    follow: bool = True,
) -> Gait:
    """Newton's method for the period-one gait from ``guess``.

    Parameters
    ----------
    model : str
        ``"simplest"``, ``"compass"`` or ``"fivelink"``.
    params : dict, optional
        Parameters overriding the model's defaults (e.g. ``{"gamma": 0.01}``).
    guess : sequence of float, optional
        State just after heel strike (default: the model's published guess,
        which belongs to the default slope).
    tol : float
        Convergence tolerance on the Newton step and the residual.
    max_iter : int
        Iteration limit.
    backend : str
        See :class:`StrideMap`.
    follow : bool
        With no ``guess``, a slope other than the default and Newton failing
        from the default guess: follow the gait from the default slope to the
        requested one (:func:`~symgait.walkers.continuation.continue_gait`,
        steps of at most 0.0025 rad) before giving up.  That is what a user
        would do by hand; the error then says where the followed family ends.

    Raises
    ------
    GaitFailure
        If a stride fails or Newton's method does not converge.

    Examples
    --------
    >>> g = find_gait("fivelink", {"gamma": -0.045})  # followed from the level-ground gait
    >>> round(float(g.period), 4), round(g.spectral_radius, 4)
    (0.2088, 0.9452)
    """
    sm = stride_map(model, backend)
    info = sm.info
    p = parameter_vector(info, params)
    x = np.array(info.guess if guess is None else guess, dtype=float)
    if x.shape != (len(info.state),) or not np.all(np.isfinite(x)):
        raise InputError("--guess", guess,
                         f"must be {len(info.state)} finite numbers ({', '.join(info.state)})")
    where = ", ".join(f"{k} = {v:.6g}" for k, v in zip(info.params, p, strict=True))
    try:
        return _newton(sm, x, p, tol, max_iter, guess)
    except GaitFailure as exc:
        failure = exc
    hint = "try another --guess, or follow the gait there with `symgait walker continue`"
    default = parameter_vector(info, None)
    k = info.params.index("gamma") if "gamma" in info.params else -1
    others_default = all(p[i] == default[i] for i in range(len(p)) if i != k)
    if follow and guess is None and k >= 0 and p[k] != default[k] and others_default:
        from symgait.walkers.continuation import continue_gait

        n = max(2, math.ceil(abs(p[k] - default[k]) / 0.0025) + 1)
        fam = continue_gait(model, np.linspace(default[k], p[k], n), backend=backend)
        if fam.gamma and fam.gamma[-1] == p[k]:
            return _newton(sm, fam.fixed_points[-1], p, tol, max_iter, guess)
        if fam.gamma:
            why = fam.stopped.split(": ", 1)[-1].split(" (")[0]
            raise GaitFailure("--gamma", float(p[k]),
                              f"has no {model} gait reached from the default one: Newton from "
                              f"the default guess: {failure.allowed}; the gait followed from "
                              f"the default slope {default[k]:.6g} ends near gamma = "
                              f"{fam.gamma[-1]:.6g} ({why}); give a --guess to look for "
                              "another gait there")
    raise GaitFailure(failure.argument, failure.value,
                      f"{failure.allowed} ({model} walker at {where}; {hint})")


def _newton(sm: StrideMap, x: np.ndarray, p: np.ndarray, tol: float, max_iter: int,
            guess: Any) -> Gait:
    info = sm.info
    model = info.name
    n = len(x)
    xn, J, T = sm(x, p)
    for it in range(1, max_iter + 1):
        r = xn - x
        try:
            dx = np.linalg.solve(J - np.eye(n), -r)
        except np.linalg.LinAlgError:
            raise GaitFailure("--guess", _fmt(x), "singular Newton matrix (multiplier 1)") from None
        lam = 1.0
        while np.max(np.abs(lam * dx)) > 0.2:
            lam /= 2
        # damped: an iterate whose stride fails (falls, diverges) is pulled back towards x
        while True:
            try:
                xn_t, J_t, T_t = sm(x + lam * dx, p)
                break
            except GaitFailure:
                lam /= 4
                if lam < 1e-3:
                    raise
        x, xn, J, T = x + lam * dx, xn_t, J_t, T_t
        if np.max(np.abs(dx)) < tol and np.max(np.abs(r)) < 1e3 * tol:
            res = float(np.max(np.abs(xn - x)))
            return Gait(model, info.state, dict(zip(info.params, p.tolist(), strict=True)),
                        x, T, J, sorted_eigvals(J), it, res)
    raise GaitFailure("--guess", _fmt(guess if guess is not None else info.guess),
                      f"Newton's method found no fixed point in {max_iter} iterations")


def simulate(model: str, params: dict[str, float] | None, x0: Any, n: int,
             kick: Any = None, *, backend: str = "auto") -> np.ndarray:
    """States just after ``n`` successive heel strikes, starting from ``x0``.

    ``kick(k)`` (optional) returns a perturbation added to the state after
    stride ``k``.  Returns an array ``(n + 1, n_state)`` whose first row is
    ``x0``.  A fall raises :class:`GaitFailure` naming the stride.
    """
    sm = stride_map(model, backend)
    p = parameter_vector(sm.info, params)
    xs = [np.asarray(x0, dtype=float)]
    for k in range(n):
        try:
            xn, _ = sm.step_only(xs[-1], p)
        except GaitFailure as exc:
            raise GaitFailure(exc.argument, exc.value, f"stride {k + 1}: {exc.allowed}") from None
        if kick is not None:
            xn = xn + np.asarray(kick(k))
        xs.append(xn)
    return np.array(xs)
