"""Closed-form recovery basins, evaluated from the derived expressions.

:func:`basin` reports, for the offset or the positional controller, what
``symgait walking basin`` prints: ``stable``, ``eigenvalues``,
``fixed_point``, ``steady_width``, ``empty``, ``steps`` and the
``inequalities`` (each ``lower < a.x < upper`` with x = (z, zdot) or
(z, zdot, z_c) in the heel-strike frame, leading coefficient 1, as in
(3.19) and (3.31)).  Every number comes from a derived SymPy expression
(``D.bounds_positional``, ``D.steps_positional``, ...) turned into a NumPy
function once per process; nothing is simulated here.

An unstable gain is not an error: local stability is the thesis's
precondition of viability (section 3.2), so it is reported with
``stable = False``, ``empty = True``, ``steps = None`` and no inequalities.

Examples
--------
>>> from symgait.walking.basins import basin
>>> from symgait.walking.params import WalkingParams
>>> b = basin("positional", WalkingParams(k=0.101, w_max=0.8))
>>> b.stable, b.empty, b.steps, len(b.inequalities)
(True, False, 2, 2)
>>> round(b.steady_width, 4)
0.2236
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Any

import numpy as np

from symgait.errors import (
    require_array,
    require_choice,
    require_finite_result,
    require_positive,
    require_range,
)
from symgait.results import Result, jsonable
from symgait.walking.admissible import Inequality
from symgait.walking.params import WalkingParams

BASIN_CONTROLLERS = ("offset", "positional")
STATE_NAMES = {"offset": ("z", "zdot"), "positional": ("z", "zdot", "z_c")}


#: Arguments of the lambdified closed forms, by kind: (state names, parameter names).
_ARGS = {
    "positional": (("z", "zdot", "z_c"), ("omega", "T", "b_z", "k", "w_max")),
    "offset": (("z", "zdot"), ("omega", "T", "b_z", "w_max", "k", "b_x")),
    "offset_x": (("x", "xdot"), ("omega", "T", "b_x", "l_max")),
    "offset_4d": (("x", "xdot", "z", "zdot"), ("omega", "T", "b_x", "b_z", "w_max", "l_max")),
    "positional_xz": (("x", "xdot", "z", "zdot", "z_c"),
                      ("omega", "T", "b_x", "b_z", "k", "w_max", "l_max")),
    "robust_offset": (("z", "zdot"), ("omega", "T", "b_z", "w_max", "delta")),
}


@functools.cache
def _fn(key: str, kind: str) -> Any:
    """NumPy function of the derived equation ``key`` (args: state then parameters)."""
    import sympy as sp

    from symgait.models import derivation
    from symgait.walking import symbols as S

    expr = derivation("walking").expr(key)
    args = tuple(getattr(S, n) for n in (*_ARGS[kind][0], *_ARGS[kind][1]))
    if isinstance(expr, sp.MatrixBase):
        expr = sp.Matrix(expr)
    return sp.lambdify(args, expr, modules="numpy")


def _call(key: str, kind: str, p: WalkingParams, X: np.ndarray | None = None,
          **extra: float) -> Any:
    values = {**{n: getattr(p, n) for n in ("omega", "T", "b_z", "k", "w_max", "b_x")},
              **extra}
    pv = tuple(values[n] for n in _ARGS[kind][1])
    if X is None:
        X = np.zeros((1, len(_ARGS[kind][0])))
    cols = [X[:, j] for j in range(X.shape[1])]
    if X.shape[0] > 1:  # numpy's logical_and.reduce needs equal shapes
        pv = tuple(np.full(X.shape[0], v) for v in pv)
    with np.errstate(all="ignore"):
        return _fn(key, kind)(*cols, *pv)


def _scalar(v: Any) -> float:
    a = np.asarray(v, dtype=float).ravel()
    return float(a[0])


def _vec(v: Any) -> list[float]:
    return [float(np.asarray(e, dtype=float).ravel()[0]) for e in np.asarray(v, dtype=object)
            .ravel()]


@dataclass(frozen=True)
class BasinResult(Result):
    """The closed-form basin report of :func:`basin` (what ``symgait walking basin`` prints).

    Attributes
    ----------
    controller : str
        ``"offset"`` or ``"positional"``.
    parameters : dict
        ``omega, T, b_z, w_max`` (and ``k`` for the positional controller).
    state : tuple of str
        The state's names: ``(z, zdot)`` or ``(z, zdot, z_c)``.
    stable : bool
        Local stability of the step map (the precondition of a basin).
    eigenvalues : tuple of float
        Eigenvalues of the lateral step map.
    fixed_point : tuple of float or None
        The lateral fixed point (``None`` where ``k (e^{omega T} - 1) = 2``).
    steady_width : float or None
        The width at the fixed point.
    empty : bool
        Whether the basin is empty (always for an unstable gain).
    steps : int or None
        Steps after which the constraint set stops shrinking (``None`` if unstable).
    inequalities : tuple of Inequality
        ``lower < a.x < upper``, non-redundant, leading coefficient 1.

    Examples
    --------
    >>> b = basin("offset", WalkingParams())
    >>> b.stable, b.steps, "stable" in b
    (True, 1, True)
    """

    controller: str
    parameters: dict
    state: tuple
    stable: bool
    eigenvalues: tuple
    fixed_point: tuple | None
    steady_width: float | None
    empty: bool
    steps: int | None
    inequalities: tuple

    def __contains__(self, key: object) -> bool:
        return key in self.keys()

    def as_dict(self) -> dict[str, Any]:
        """The JSON fields of ``symgait walking basin`` (an infinite bound is ``None``).

        Returns
        -------
        dict
            ``controller, parameters, state, stable, eigenvalues, fixed_point,
            steady_width, empty, steps, inequalities``.

        Examples
        --------
        >>> basin("offset", WalkingParams()).as_dict()["inequalities"][0]["a"][0]
        1.0
        """
        out = {f: jsonable(getattr(self, f)) for f in self.keys() if f != "inequalities"}
        out["inequalities"] = [q.as_dict() for q in self.inequalities]
        return out


def basin(controller: str, params: WalkingParams | None = None) -> BasinResult:
    """The closed-form stability and recovery basin of a foot-placement controller.

    Parameters
    ----------
    controller : {"offset", "positional"}
        Constant offset (2.16) or positional error control (2.19).
    params : WalkingParams, optional
        Default: the thesis's parameters.

    Returns
    -------
    BasinResult
        Stability, eigenvalues, fixed point, steady width, emptiness, step count and the
        basin's inequalities (see the module docstring).

    Raises
    ------
    NonFiniteResultError
        If a reported number comes out non-finite (the inputs are named).

    Examples
    --------
    >>> b = basin("positional", WalkingParams(k=0.193))
    >>> b.stable, b.empty, b.steps
    (False, True, None)
    """
    require_choice("controller", controller, BASIN_CONTROLLERS)
    p = params or WalkingParams()
    kind = controller
    if controller == "offset":
        ev = _vec(_call("corvino2024:3.7", kind, p))[:2]  # lateral block: -e^{-omega T}, 0
        fp = _vec(_call("corvino2024:3.5", kind, p))[2:]
        w_star = _scalar(_call("corvino2024:2.17b", kind, p))
        stable = True
        empty = bool(_scalar(_call("corvino2024:D.empty_offset", kind, p)))
        steps = int(_scalar(_call("corvino2024:D.steps_offset", kind, p)))
        ineq = [] if empty else [Inequality(np.array([1.0, 1.0 / p.omega]), *_strip_offset(p))]
    else:
        ev = _vec(_call("corvino2024:3.10", kind, p))
        stable = bool(_scalar(_call("corvino2024:3.11", kind, p)))
        regular = abs(2 - p.k * (p.E - 1)) > 1e-12
        fp = _vec(_call("corvino2024:3.9", kind, p)) if regular else None
        w_star = _scalar(_call("corvino2024:3.28", kind, p)) if regular else None
        ineq, empty, steps = [], True, None
        if stable:
            empty = bool(_scalar(_call("corvino2024:D.empty_positional", kind, p)))
            steps = int(_scalar(_call("corvino2024:D.steps_positional", kind, p)))
            if not empty:
                rows = np.asarray(_call("corvino2024:D.bounds_positional", kind, p),
                                  dtype=float).reshape(2, 3)
                ineq = [Inequality(np.array([1.0, 1.0 / p.omega, -f]), float(lo), float(hi))
                        for f, lo, hi in rows]
    names = ("omega", "T", "b_z", "w_max") + (("k",) if controller == "positional" else ())
    inputs = {n: getattr(p, n) for n in names}
    numbers = [*ev, *(fp or []), *([w_star] if w_star is not None else []),
               *(v for q in ineq for v in (*q.a, q.lower, q.upper))]
    require_finite_result(f"the {controller} controller's basin report", numbers, inputs)
    return BasinResult(controller, inputs, STATE_NAMES[controller], stable, tuple(ev),
                       None if fp is None else tuple(fp), w_star, empty, steps, tuple(ineq))


def _strip_offset(p: WalkingParams) -> tuple[float, float]:
    """Bounds of the derived strip (3.19) on z + zdot/omega."""
    import sympy as sp

    from symgait.models import derivation
    from symgait.walking import symbols as S

    strip = derivation("walking").expr("corvino2024:3.19")
    vals = {S.omega: p.omega, S.T: p.T, S.b_z: p.b_z, S.w_max: p.w_max}
    lo_rel, hi_rel = strip.args if strip.args[0].rhs == S.s_xcom else strip.args[::-1]
    return float(sp.N(lo_rel.lhs.subs(vals))), float(sp.N(hi_rel.rhs.subs(vals)))


@functools.cache
def predicate_function(controller: str, backend: str = "auto") -> Any:
    """The compiled ``walking_is_recoverable_<controller>`` (generated C; built once).

    Parameters
    ----------
    controller : {"offset", "positional"}
        Which basin predicate.
    backend : {"auto", "c", "casadi"}, optional
        How to evaluate it (see :func:`symgait.codegen.compile_function`).

    Returns
    -------
    CompiledFunction
        The batch-callable predicate (memoised per ``controller``, ``backend``).
    """
    from symgait.codegen import compile_function
    from symgait.models import derivation

    return compile_function(derivation("walking").function(
        f"walking_is_recoverable_{controller}"), backend)


def recoverable(controller: str, params: WalkingParams | None, points: Any) -> np.ndarray:
    """Which states lie in the closed-form recovery basin.

    Parameters
    ----------
    controller : {"offset", "positional"}
        The controller.
    params : WalkingParams or None
        Default: the thesis's parameters.
    points : array_like
        States ``(n, 2)`` = (z, zdot) or ``(n, 3)`` = (z, zdot, z_c) in the heel-strike
        frame (one state may be given as a 1-D array).

    Returns
    -------
    numpy.ndarray
        One boolean per state: the derived predicate ``D.basin_offset`` /
        ``D.basin_positional``, evaluated through its generated C.

    Examples
    --------
    >>> recoverable("offset", None, [[0.0, 0.1], [0.0, 5.0]]).tolist()
    [True, False]
    """
    require_choice("controller", controller, BASIN_CONTROLLERS)
    p = params or WalkingParams()
    dim = len(STATE_NAMES[controller])
    X = require_array("points", points)
    X = require_array("points", X[None, :] if X.ndim == 1 else X, shape=(None, dim))
    names = ("omega", "T", "b_z", "w_max") if controller == "offset" else (
        "omega", "T", "b_z", "k", "w_max")
    if X.shape[0] == 0:
        return np.zeros(0, dtype=bool)
    out = predicate_function(controller)(x=X, p=np.array([getattr(p, n) for n in names]))
    return out["recoverable"][:, 0] > 0.5


def recoverable_sympy(controller: str, p: WalkingParams, X: np.ndarray) -> np.ndarray:
    """:func:`recoverable` through ``sympy.lambdify`` (the benchmark's baseline).

    Parameters
    ----------
    controller : {"offset", "positional"}
        The controller.
    p : WalkingParams
        The parameters.
    X : numpy.ndarray
        States ``(n, 2)`` = (z, zdot) or ``(n, 3)`` = (z, zdot, z_c); one
        state may be 1-D.

    Returns
    -------
    numpy.ndarray
        Shape ``(n,)``, bool: inside the closed-form basin.

    Raises
    ------
    InputError
        If ``controller`` is not one of the two controllers.
    """
    require_choice("controller", controller, BASIN_CONTROLLERS)
    X = np.atleast_2d(np.asarray(X, dtype=float))
    key = "corvino2024:D.basin_offset" if controller == "offset" else \
        "corvino2024:D.basin_positional"
    out = _call(key, controller, p, X)
    return np.broadcast_to(np.asarray(out, dtype=bool), (X.shape[0],)).copy()


#: The basins beyond the thesis: kind -> (derived predicate, derived step count).
EXTENDED = {"offset_x": ("corvino2024:D.basin_offset_x", "corvino2024:D.steps_offset_x"),
            "offset_4d": ("corvino2024:D.basin_4d", "corvino2024:D.steps_4d"),
            "positional_xz": ("corvino2024:D.basin_xz", "corvino2024:D.steps_xz")}


def extended_recoverable(kind: str, p: WalkingParams, l_max: float,
                         X: np.ndarray) -> np.ndarray:  # noqa: N803
    """The derived basins beyond the thesis, per row of ``X``.

    Parameters
    ----------
    kind : {"offset_x", "offset_4d", "positional_xz"}
        ``offset_x``: sagittal offset, state ``(x, xdot)``, 0 < length < ``l_max``;
        ``offset_4d``: ``(x, xdot, z, zdot)`` with both limits; ``positional_xz``: sagittal
        offset and lateral positional control, ``(x, xdot, z, zdot, z_c)``.
    p : WalkingParams
        The parameters (``w_max`` limits the width).
    l_max : float
        Largest step length [m], in (0, 1000].
    X : array_like
        States, one per row.

    Returns
    -------
    numpy.ndarray
        One boolean per state (``D.basin_offset_x``, ``D.basin_4d``, ``D.basin_xz``).

    Examples
    --------
    >>> import numpy as np
    >>> from symgait.walking.params import WalkingParams
    >>> p = WalkingParams()
    >>> extended_recoverable("offset_x", p, 0.7, np.array([[0.0, 0.2], [0.0, 3.0]])).tolist()
    [True, False]
    """
    require_choice("kind", kind, tuple(EXTENDED))
    l_max = require_positive("l_max", l_max, upper=1e3, why="m: a step beyond 1 km is no walking")
    dim = len(_ARGS[kind][0])
    X = require_array("X", X)
    X = require_array("X", X[None, :] if X.ndim == 1 else X, shape=(None, dim))
    out = _call(EXTENDED[kind][0], kind, p, X, l_max=l_max)
    return np.broadcast_to(np.asarray(out, dtype=bool), (X.shape[0],)).copy()


def extended_steps(kind: str, p: WalkingParams, l_max: float) -> int | None:
    """The derived step count of an extended basin.

    Parameters
    ----------
    kind : {"offset_x", "offset_4d", "positional_xz"}
        As for :func:`extended_recoverable`.
    p : WalkingParams
        The parameters.
    l_max : float
        Largest step length [m].

    Returns
    -------
    int or None
        Steps after which the constraint set stops shrinking (when empty: after which it is
        empty); ``None`` for an unstable gain.

    Examples
    --------
    >>> p = WalkingParams()
    >>> extended_steps("offset_x", p, 0.3), extended_steps("offset_x", p, 0.7)
    (2, 1)
    """
    require_choice("kind", kind, tuple(EXTENDED))
    l_max = require_positive("l_max", l_max, upper=1e3, why="m: a step beyond 1 km is no walking")
    v = _scalar(_call(EXTENDED[kind][1], kind, p, l_max=l_max))
    return None if np.isnan(v) else int(v)


@functools.cache
def _robust_strip_function() -> Any:
    """Lambdified (lower, upper, later steps safe, delta_max) of the derived robust strip."""
    import sympy as sp

    from symgait.models import derivation
    from symgait.walking import symbols as S

    ds = derivation("walking")
    strip = ds.expr("corvino2024:D.robust_strip_offset")
    lo_rel, hi_rel = strip.args if strip.args[0].rhs == S.s_xcom else strip.args[::-1]
    later = ds.expr("corvino2024:D.robust_later_offset")
    exprs = [lo_rel.lhs, hi_rel.rhs, sp.Piecewise((1, later), (0, True)),
             ds.expr("corvino2024:D.delta_max_offset")]
    return sp.lambdify((S.omega, S.T, S.b_z, S.w_max, S.delta), exprs, "math")


@dataclass(frozen=True)
class RobustStrip(Result):
    """The offset controller's robust basin: ``lower < z + zdot/omega < upper`` (or empty).

    Attributes
    ----------
    delta : float
        Bound on each step's lateral placement error [m].
    lower, upper : float
        The strip (meaningful when not ``empty``).
    empty : bool
        Whether no state is safe for every error sequence.
    delta_max : float
        Largest error bound with a non-empty basin (exclusive).

    Examples
    --------
    >>> robust_offset(None, 0.01).empty
    True
    """

    delta: float
    lower: float
    upper: float
    empty: bool
    delta_max: float


def robust_offset(params: WalkingParams | None, delta: float) -> RobustStrip:
    """The offset controller's basin under lateral placement errors ``|d_n| <= delta``.

    Parameters
    ----------
    params : WalkingParams or None
        Default: the thesis's parameters.
    delta : float
        Bound on each step's placement error [m], in ``[0, w_max]``.

    Returns
    -------
    RobustStrip
        The closed form ``corvino2024:D.basin_offset_robust`` and ``D.delta_max_offset``.

    Examples
    --------
    >>> r = robust_offset(None, 0.004)
    >>> r.empty, round(r.lower, 6), round(r.delta_max, 4)
    (False, -0.000319, 0.0078)
    """
    p = params or WalkingParams()
    delta = require_range("delta", delta, 0.0, p.w_max, lower_open=False, upper_open=False,
                          why="m: a placement error beyond the largest width")
    lo, hi, later, dmax = (float(v) for v in _robust_strip_function()(
        p.omega, p.T, p.b_z, p.w_max, delta))
    later = bool(later)
    require_finite_result("the robust strip", [lo, hi, dmax], {**p.as_dict(), "delta": delta})
    return RobustStrip(delta, lo, hi, not (later and lo < hi), dmax)


def robust_delta_max(controller: str, p: WalkingParams) -> float:
    """Largest lateral placement error bound with a non-empty robust basin (exclusive).

    Parameters
    ----------
    controller : {"offset", "positional"}
        The controller.
    p : WalkingParams
        The parameters.

    Returns
    -------
    float
        The closed form ``corvino2024:D.delta_max_offset`` or ``D.delta_max_positional``
        (``nan`` for an unstable gain).

    Examples
    --------
    >>> from symgait.walking.params import WalkingParams
    >>> round(robust_delta_max("positional", WalkingParams(k=0.15)), 6)
    0.003553
    """
    require_choice("controller", controller, BASIN_CONTROLLERS)
    if controller == "offset":
        return robust_offset(p, 0.0).delta_max
    if not basin("positional", p)["stable"]:
        return float("nan")
    return _scalar(_call("corvino2024:D.delta_max_positional", "positional", p))
