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
>>> b["stable"], b["empty"], b["steps"], len(b["inequalities"])
(True, False, 2, 2)
>>> round(b["steady_width"], 4)
0.2236
"""

from __future__ import annotations

import functools
from typing import Any

import numpy as np

from symgait.errors import require_choice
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


def basin(controller: str, p: WalkingParams) -> dict[str, Any]:
    """The closed-form basin report (see the module docstring for the fields)."""
    require_choice("--controller", controller, BASIN_CONTROLLERS)
    if controller == "offset":
        kind = "offset"
        ev = _vec(_call("corvino2024:3.7", kind, p))
        ev = [ev[0], ev[1]]  # lateral block: -e^{-omega T}, 0
        fp = _vec(_call("corvino2024:3.5", kind, p))[2:]
        w_star = _scalar(_call("corvino2024:2.17b", kind, p))
        stable = True
        empty = bool(_scalar(_call("corvino2024:D.empty_offset", kind, p)))
        steps = int(_scalar(_call("corvino2024:D.steps_offset", kind, p)))
        ineq = []
        if not empty:
            lo, hi = _strip_offset(p)
            ineq = [{"a": [1.0, 1.0 / p.omega], "lower": lo, "upper": hi}]
    else:
        kind = "positional"
        ev = _vec(_call("corvino2024:3.10", kind, p))
        stable = bool(_scalar(_call("corvino2024:3.11", kind, p)))
        denom = 2 - p.k * (p.E - 1)
        fp = _vec(_call("corvino2024:3.9", kind, p)) if abs(denom) > 1e-12 else None
        w_star = _scalar(_call("corvino2024:3.28", kind, p)) if abs(denom) > 1e-12 else None
        ineq = []
        if not stable:
            empty, steps = True, None
        else:
            empty = bool(_scalar(_call("corvino2024:D.empty_positional", kind, p)))
            steps = int(_scalar(_call("corvino2024:D.steps_positional", kind, p)))
            if not empty:
                rows = np.asarray(_call("corvino2024:D.bounds_positional", kind, p),
                                  dtype=float).reshape(2, 3)
                ineq = [{"a": [1.0, 1.0 / p.omega, -float(f)], "lower": float(lo),
                         "upper": float(hi)} for f, lo, hi in rows]
    return {
        "controller": controller,
        "parameters": {"omega": p.omega, "T": p.T, "b_z": p.b_z, "w_max": p.w_max,
                       **({"k": p.k} if controller == "positional" else {})},
        "state": list(STATE_NAMES[controller]),
        "stable": stable,
        "eigenvalues": ev,
        "fixed_point": fp,
        "steady_width": w_star,
        "empty": empty,
        "steps": steps,
        "inequalities": ineq,
    }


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
    """The compiled ``walking_is_recoverable_<controller>`` (generated C; built once)."""
    from symgait.codegen import compile_function
    from symgait.models import derivation

    return compile_function(derivation("walking").function(
        f"walking_is_recoverable_{controller}"), backend)


def recoverable(controller: str, p: WalkingParams, X: np.ndarray) -> np.ndarray:
    """The derived predicate (``D.basin_offset`` / ``D.basin_positional``) per row of ``X``.

    Evaluated through the generated C of the same expression (``symgait codegen``).
    """
    require_choice("--controller", controller, BASIN_CONTROLLERS)
    X = np.atleast_2d(np.asarray(X, dtype=float))
    names = ("omega", "T", "b_z", "w_max") if controller == "offset" else (
        "omega", "T", "b_z", "k", "w_max")
    out = predicate_function(controller)(x=X, p=np.array([getattr(p, n) for n in names]))
    return out["recoverable"][:, 0] > 0.5


def recoverable_sympy(controller: str, p: WalkingParams, X: np.ndarray) -> np.ndarray:
    """:func:`recoverable` through ``sympy.lambdify`` (the benchmark's baseline)."""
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
                         X: np.ndarray) -> np.ndarray:
    """The derived basins beyond the thesis, per row of ``X``.

    ``kind``: ``offset_x`` (sagittal offset, state ``(x, xdot)``, 0 < length < ``l_max``),
    ``offset_4d`` (``(x, xdot, z, zdot)``, both limits) or ``positional_xz`` (sagittal
    offset and lateral positional control, ``(x, xdot, z, zdot, z_c)``).

    Examples
    --------
    >>> import numpy as np
    >>> from symgait.walking.params import WalkingParams
    >>> p = WalkingParams()
    >>> extended_recoverable("offset_x", p, 0.7, np.array([[0.0, 0.2], [0.0, 3.0]])).tolist()
    [True, False]
    """
    require_choice("kind", kind, tuple(EXTENDED))
    X = np.atleast_2d(np.asarray(X, dtype=float))
    out = _call(EXTENDED[kind][0], kind, p, X, l_max=l_max)
    return np.broadcast_to(np.asarray(out, dtype=bool), (X.shape[0],)).copy()


def extended_steps(kind: str, p: WalkingParams, l_max: float) -> int | None:
    """The derived step count of an extended basin (``None`` for an unstable gain)."""
    require_choice("kind", kind, tuple(EXTENDED))
    v = _scalar(_call(EXTENDED[kind][1], kind, p, l_max=l_max))
    return None if np.isnan(v) else int(v)


def robust_offset(p: WalkingParams, delta: float) -> dict[str, Any]:
    """The offset controller's basin under lateral placement errors ``|d_n| <= delta``.

    Closed form (``corvino2024:D.basin_offset_robust``): the strip ``lower < z + zdot/omega
    < upper`` or empty, and ``delta_max`` (``D.delta_max_offset``), the largest error bound
    with a non-empty basin (exclusive).

    Examples
    --------
    >>> from symgait.walking.params import WalkingParams
    >>> r = robust_offset(WalkingParams(), 0.004)
    >>> r["empty"], round(r["lower"], 6), round(r["delta_max"], 4)
    (False, -0.000319, 0.0078)
    """
    import sympy as sp

    from symgait.models import derivation
    from symgait.walking import symbols as S

    ds = derivation("walking")
    vals = {S.omega: p.omega, S.T: p.T, S.b_z: p.b_z, S.w_max: p.w_max, S.delta: delta}
    strip = ds.expr("corvino2024:D.robust_strip_offset")
    lo_rel, hi_rel = strip.args if strip.args[0].rhs == S.s_xcom else strip.args[::-1]
    later = bool(ds.expr("corvino2024:D.robust_later_offset").subs(vals))
    lo = float(sp.N(lo_rel.lhs.subs(vals)))
    hi = float(sp.N(hi_rel.rhs.subs(vals)))
    return {"lower": lo, "upper": hi, "empty": not (later and lo < hi),
            "delta_max": float(sp.N(ds.expr("corvino2024:D.delta_max_offset").subs(vals)))}


def robust_delta_max(controller: str, p: WalkingParams) -> float:
    """Largest lateral placement error bound with a non-empty robust basin (exclusive).

    Closed forms ``corvino2024:D.delta_max_offset`` and ``D.delta_max_positional``
    (``nan`` for an unstable gain).

    Examples
    --------
    >>> from symgait.walking.params import WalkingParams
    >>> round(robust_delta_max("positional", WalkingParams(k=0.15)), 6)
    0.003553
    """
    require_choice("controller", controller, BASIN_CONTROLLERS)
    if controller == "offset":
        return robust_offset(p, 0.0)["delta_max"]
    if not basin("positional", p)["stable"]:
        return float("nan")
    return _scalar(_call("corvino2024:D.delta_max_positional", "positional", p))
