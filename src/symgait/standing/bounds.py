"""Closed-form torque bounds, evaluated through the generated C (batched).

The expressions are the SymPy derivation of :mod:`symgait.standing.derive`,
translated to CasADi and compiled once; evaluation hands NumPy arrays to the
compiled batch loop.

Examples
--------
>>> import numpy as np
>>> from symgait.standing.params import StandingParams
>>> b = torque_bounds(np.array([0.0, 0.1]), np.array([0.0, 0.0]), StandingParams.table33())
>>> b.binding_upper.tolist()
['cop_heel', 'cop_heel']
>>> bool(np.isfinite(b.tau_lower).all())
True
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from symgait.errors import InputError, require_array, require_finite_result
from symgait.results import Result
from symgait.standing.params import THETADOT_MAX, StandingParams

#: The five constraints, in output order.
CONSTRAINTS = ("lift", "slip_posterior", "slip_anterior", "cop_heel", "cop_toe")
#: Named scalar outputs, in output order.
BOUND_NAMES = tuple(f"tau_{k}" for k in CONSTRAINTS) + ("tau_lower", "tau_upper")


@functools.lru_cache(maxsize=4)
def bounds_function(backend: str = "auto", jacobians: bool = True) -> Any:
    """The compiled ``standing_bounds`` function (built once per process).

    Parameters
    ----------
    backend : {"auto", "c", "casadi"}
        Generated C or CasADi's evaluator.
    jacobians : bool
        With ``False`` the same outputs without the Jacobians (``standing_bounds_values``,
        compiled at run time), which is what :func:`torque_bounds` evaluates unless
        Jacobians are asked for.

    Returns
    -------
    CompiledFunction
        Called as ``f(x=(n, 2) states, p=parameter vector)``.

    Examples
    --------
    >>> f = bounds_function(jacobians=False)
    >>> sorted(f(x=[[0.0, 0.0]], p=StandingParams.table33().vector()))[:2]
    ['controllable', 'side']
    """
    import dataclasses

    from symgait.codegen import compile_function
    from symgait.models import derivation

    spec = derivation("standing").function("standing_bounds")
    if not jacobians:
        spec = dataclasses.replace(spec, name="standing_bounds_values", jacobians=())
    return compile_function(spec, backend)


def _state_arrays(theta, thetadot) -> tuple[np.ndarray, np.ndarray]:  # noqa: ANN001
    th = np.atleast_1d(require_array("theta", theta))
    td = np.atleast_1d(require_array("thetadot", thetadot))
    try:
        th, td = np.broadcast_arrays(th, td)
    except ValueError:
        raise InputError("thetadot", td.shape, f"must broadcast with theta {th.shape}") from None
    th, td = th.ravel(), td.ravel()
    bad = np.flatnonzero(np.abs(th) >= np.pi / 2)
    if bad.size:
        raise InputError("theta", float(th[bad[0]]), "must satisfy |theta| < pi/2 rad (the "
                         "pendulum above the ankle)" + (f"; entry {bad[0]}" if th.size > 1
                                                         else ""))
    bad = np.flatnonzero(np.abs(td) > THETADOT_MAX)
    if bad.size:
        raise InputError("thetadot", float(td[bad[0]]), f"must satisfy |thetadot| <= "
                         f"{THETADOT_MAX:g} rad/s (over 1500 turns a second is no standing, "
                         "and the squared velocity terms would swamp the bounds)"
                         + (f"; entry {bad[0]}" if td.size > 1 else ""))
    return th, td


@dataclass(frozen=True)
class TorqueBounds(Result):
    """Torque bounds of the standing biped at a batch of states (see :func:`torque_bounds`).

    ``result["tau_lower"]`` and ``result["jac_tau_upper"]`` read fields and Jacobians, as
    the dictionaries of earlier versions did.

    Attributes
    ----------
    theta, thetadot : numpy.ndarray
        The states [rad, rad/s].
    tau_lower, tau_upper : numpy.ndarray
        The combined bounds [N m] (``-inf`` / ``+inf``: that side unbounded).
    controllable : numpy.ndarray
        Whether a torque meets all three constraints.
    binding_lower, binding_upper : numpy.ndarray
        The constraint that sets each side (``"none"`` if unbounded).
    tau_lift, tau_slip_posterior, tau_slip_anterior, tau_cop_heel, tau_cop_toe : numpy.ndarray
        The five bounds (at a singular state ``-inf`` if the constraint holds anyway,
        ``+inf`` if it cannot).
    side_lift, side_slip_posterior, side_slip_anterior, side_cop_heel, side_cop_toe : ndarray
        +1 lower bound, -1 upper bound, 0 singular.
    thetadot_cr1, thetadot_cr2 : numpy.ndarray
        Critical angular velocities of friction (3.11c) and COP (3.23b) [rad/s].
    jacobians : dict
        ``jac_<name>`` -> ``(n, 2)``: d/d(theta, thetadot), when asked for.

    Examples
    --------
    >>> b = torque_bounds([0.0, 0.1], 0.0)
    >>> b.binding_upper.tolist(), b["controllable"].tolist()
    (['cop_heel', 'cop_heel'], [True, True])
    """

    theta: np.ndarray
    thetadot: np.ndarray
    tau_lower: np.ndarray
    tau_upper: np.ndarray
    controllable: np.ndarray
    binding_lower: np.ndarray
    binding_upper: np.ndarray
    tau_lift: np.ndarray
    tau_slip_posterior: np.ndarray
    tau_slip_anterior: np.ndarray
    tau_cop_heel: np.ndarray
    tau_cop_toe: np.ndarray
    side_lift: np.ndarray
    side_slip_posterior: np.ndarray
    side_slip_anterior: np.ndarray
    side_cop_heel: np.ndarray
    side_cop_toe: np.ndarray
    thetadot_cr1: np.ndarray
    thetadot_cr2: np.ndarray
    jacobians: dict = field(default_factory=dict)

    def __getitem__(self, key: str) -> Any:
        if key.startswith("jac_") and key in self.jacobians:
            return self.jacobians[key]
        if key in _BOUNDS_FIELDS:
            return getattr(self, key)
        raise KeyError(key)

    def __len__(self) -> int:
        return len(self.theta)


_BOUNDS_FIELDS = frozenset(f.name for f in dataclasses.fields(TorqueBounds))


def torque_bounds(theta, thetadot, params: StandingParams | None = None, *,  # noqa: ANN001
                  jacobians: bool = False, backend: str = "auto") -> TorqueBounds:
    """Torque bounds of the standing biped at one or many states.

    Parameters
    ----------
    theta, thetadot : array_like
        Angle [rad] (``|theta| < pi/2``) and angular velocity [rad/s]
        (``|thetadot| <= 1e4``), broadcast together.
    params : StandingParams, optional
        Default :meth:`StandingParams.table33`.
    jacobians : bool
        Also return ``jac_<name>`` arrays of shape ``(n, 2)``: d/d(theta, thetadot).
    backend : {"auto", "c", "casadi"}
        Generated C (default when a compiler exists) or CasADi's evaluator.

    Returns
    -------
    TorqueBounds
        The five bounds, their sides, the combined bounds, controllability, the binding
        constraints and the critical angular velocities, one entry per state.

    Raises
    ------
    InputError
        A state outside the ranges above, named ``theta`` or ``thetadot``.
    NonFiniteResultError
        If an output comes out NaN (the inputs are named); infinite bounds are the
        documented "unbounded" / "holds regardless" values.

    Examples
    --------
    >>> from symgait.standing.params import StandingParams
    >>> b = torque_bounds(0.05, -0.1, StandingParams.table33())
    >>> bool(b.controllable[0]), str(b.binding_lower[0]), str(b.binding_upper[0])
    (True, 'cop_toe', 'cop_heel')
    """
    p = params or StandingParams.table33()
    th, td = _state_arrays(theta, thetadot)
    out = bounds_function(backend, jacobians)(x=np.column_stack([th, td]), p=p.vector())
    sides = out["side"].astype(int)
    res: dict[str, Any] = {f"tau_{k}": out[f"tau_{k}"][:, 0] for k in CONSTRAINTS}
    res.update({f"side_{k}": sides[:, i] for i, k in enumerate(CONSTRAINTS)})
    for k in ("tau_lower", "tau_upper", "thetadot_cr1", "thetadot_cr2"):
        res[k] = out[k][:, 0]
    values = np.column_stack([res[f"tau_{k}"] for k in CONSTRAINTS])
    nan = np.isnan(values).any(axis=1) | np.isnan(res["tau_lower"]) | np.isnan(
        res["tau_upper"]) | np.isnan(res["thetadot_cr1"]) | np.isnan(res["thetadot_cr2"])
    if nan.any():
        i = int(np.flatnonzero(nan)[0])
        require_finite_result("the torque bounds", [np.nan],
                              {"theta": float(th[i]), "thetadot": float(td[i]),
                               **p.as_dict()})
    names = np.array(CONSTRAINTS + ("none",))
    low_cand = np.where(sides >= 0, values, -np.inf)
    up_cand = np.where(sides < 0, values, np.inf)
    li = np.where(np.isneginf(low_cand.max(axis=1)), 5, low_cand.argmax(axis=1))
    ui = np.where(np.isposinf(up_cand.min(axis=1)), 5, up_cand.argmin(axis=1))
    jac = {}
    if jacobians:
        jac = {f"jac_{n}": out[f"jac_{n}_x"][:, 0, :]
               for n in BOUND_NAMES + ("thetadot_cr1", "thetadot_cr2")}
    return TorqueBounds(theta=th, thetadot=td, controllable=out["controllable"][:, 0] > 0.5,
                        binding_lower=names[li], binding_upper=names[ui], jacobians=jac, **res)


#: Columns of ``symgait standing bounds``'s CSV output, in order.
CSV_COLUMNS = ("theta", "thetadot", "controllable", "tau_lower", "tau_upper", "binding_lower",
               "binding_upper") + tuple(f"tau_{k}" for k in CONSTRAINTS) + (
                   "thetadot_cr1", "thetadot_cr2")


def _float_cells(a: np.ndarray, missing: str) -> np.ndarray:
    """Shortest round-trip text of each float, ``missing`` where it is not finite."""
    cells = np.array(list(map(float.__repr__, a.tolist())), dtype=object)
    cells[~np.isfinite(a)] = missing
    return cells


def csv_columns(b: TorqueBounds) -> list[np.ndarray]:
    """The columns of :data:`CSV_COLUMNS`, to be written with ``missing=""``.

    Parameters
    ----------
    b : TorqueBounds
        Bounds at a batch of states.

    Returns
    -------
    list of numpy.ndarray
        One array per column (floats, booleans, strings); an infinite bound is written as
        an empty cell by ``symgait.io.csv_writer(..., missing="")``.

    Examples
    --------
    >>> cols = csv_columns(torque_bounds(0.0, 0.0))
    >>> len(cols) == len(CSV_COLUMNS), float(cols[7][0])  # tau_lift at theta = 0: singular
    (True, -inf)
    """
    return [b[name] for name in CSV_COLUMNS]


def _record_template() -> tuple[str, tuple[str, ...]]:
    """The JSON text of one record (``json.dumps(..., indent=1)`` of a list entry) with
    ``{}`` placeholders, and the fields that fill them in order."""
    import json

    rec: dict[str, Any] = {k: f"@@{k}@@" for k in ("theta", "thetadot", "controllable",
                                                   "tau_lower", "tau_upper", "binding_lower",
                                                   "binding_upper")}
    rec["bounds"] = {k: {"value": f"@@tau_{k}@@", "side": f"@@side_{k}@@",
                         f"@@satisfied_{k}@@": 0} for k in CONSTRAINTS}
    rec.update({"thetadot_cr1": "@@thetadot_cr1@@", "thetadot_cr2": "@@thetadot_cr2@@"})
    rec.update({f"tau_{k}": f"@@tau_{k}@@" for k in CONSTRAINTS})
    text = json.dumps([rec], indent=1)[2:-2]  # the entry as it sits in the list
    text = text.replace("{", "{{").replace("}", "}}")
    fields = []
    while "@@" in text:
        i = text.index('"@@')
        j = text.index('@@"', i + 3)
        key = text[i + 3:j]
        k = text.find(": 0", j)
        if key.startswith("satisfied_"):  # the whole optional member, with its comma
            start = text.rindex(",", 0, i)
            text = text[:start] + "{}" + text[k + 3:]
        else:
            text = text[:i] + "{}" + text[j + 3:]
        fields.append(key)
    return text, tuple(fields)


def json_records(b: TorqueBounds, *, single: bool = False) -> str:
    """The JSON text of ``bounds_records(b)`` (vectorised; the same text as ``json.dumps``).

    Parameters
    ----------
    b : TorqueBounds
        Bounds at a batch of states.
    single : bool
        The first record alone (an object, not a list).

    Returns
    -------
    str
        ``json.dumps(records, indent=1)`` without the enclosing brackets and their line
        breaks for a list: the caller writes ``[``, the chunks joined with ``,\n``, ``]``.

    Examples
    --------
    >>> import json
    >>> b = torque_bounds([0.0, 0.3], [0.5, -4.0])
    >>> json.loads("[" + json_records(b) + "]") == json.loads(json.dumps(bounds_records(b)))
    True
    """
    template, fields = _record_template()
    sides = np.array(['"upper"', '"none"', '"lower"'], dtype=object)  # side -1, 0, +1
    sat = ',\n    "satisfied_regardless": '
    cols = []
    cells: dict[str, np.ndarray] = {}  # each float column formatted once (tau_k is used twice)
    for f in fields:
        if f.startswith("satisfied_"):
            k = f[len("satisfied_"):]
            cols.append(np.where(b[f"side_{k}"] != 0, "", np.where(
                b[f"tau_{k}"] < 0, sat + "true", sat + "false")))
        elif f.startswith("side_"):
            cols.append(sides[b[f] + 1])
        elif f == "controllable":
            cols.append(np.where(b[f], "true", "false"))
        elif f.startswith("binding"):
            cols.append(np.char.add(np.char.add('"', b[f].astype(str)), '"'))
        else:
            if f not in cells:
                cells[f] = _float_cells(b[f], "null")
            cols.append(cells[f])
    rows = map(template.format, *cols)
    if single:
        return next(rows)[1:].replace("\n ", "\n") + "\n"
    return ",\n".join(rows)


def bounds_records(b: TorqueBounds) -> list[dict]:
    """Per-state JSON records of :func:`torque_bounds` output (infinite bounds -> None).

    Parameters
    ----------
    b : TorqueBounds
        Bounds at a batch of states.

    Returns
    -------
    list of dict
        One record per state (the JSON of ``symgait standing bounds --json``).

    Examples
    --------
    >>> bounds_records(torque_bounds(0.0, 0.0))[0]["bounds"]["lift"]["side"]
    'none'
    """

    def num(x: float) -> float | None:
        return float(x) if np.isfinite(x) else None

    recs = []
    for i in range(len(b["theta"])):
        rec = {
            "theta": float(b["theta"][i]),
            "thetadot": float(b["thetadot"][i]),
            "controllable": bool(b["controllable"][i]),
            "tau_lower": num(b["tau_lower"][i]),
            "tau_upper": num(b["tau_upper"][i]),
            "binding_lower": str(b["binding_lower"][i]),
            "binding_upper": str(b["binding_upper"][i]),
            "bounds": {
                k: {"value": num(b[f"tau_{k}"][i]),
                    "side": {1: "lower", -1: "upper", 0: "none"}[int(b[f"side_{k}"][i])],
                    **({"satisfied_regardless": bool(b[f"tau_{k}"][i] < 0)}
                       if int(b[f"side_{k}"][i]) == 0 else {})}
                for k in CONSTRAINTS
            },
            "thetadot_cr1": num(b["thetadot_cr1"][i]),
            "thetadot_cr2": num(b["thetadot_cr2"][i]),
        }
        for k in CONSTRAINTS:
            rec[f"tau_{k}"] = rec["bounds"][k]["value"]
        recs.append(rec)
    return recs


@dataclass(frozen=True)
class CriticalValues(Result):
    """The critical angles and angular velocities of chapter 3 and appendix A.

    Attributes
    ----------
    theta : numpy.ndarray
        The angles the velocities are evaluated at [rad].
    theta_star : float
        ``atan(1/mu)`` (3.10): where a friction bound is singular [rad].
    thetadot_cr1, thetadot_cr2 : numpy.ndarray
        Critical angular velocities of friction (3.11c) and of the COP (3.23b) [rad/s].
    theta_tilde : float
        (A5): below ``theta_tilde < theta < 0`` the COP sets the smaller one [rad].

    Examples
    --------
    >>> c = critical_values([0.0])
    >>> round(float(c.thetadot_cr1[0]), 4), round(float(np.degrees(c.theta_tilde)), 3)
    (3.1456, -0.526)
    """

    theta: np.ndarray
    theta_star: float
    thetadot_cr1: np.ndarray
    thetadot_cr2: np.ndarray
    theta_tilde: float


@functools.cache
def _derived_scalar(name: str) -> Any:
    import sympy as sp

    from symgait.models import derivation
    from symgait.standing import symbols as S

    return sp.lambdify(S.PARAMS, derivation("standing").expr(name), "math")


def critical_values(theta: Any, params: StandingParams | None = None) -> CriticalValues:
    """Critical angles and velocities (3.10), (3.11c), (3.23b), (A5) from the derivation.

    Parameters
    ----------
    theta : array_like
        Angles [rad], ``|theta| < pi/2``.
    params : StandingParams, optional
        Default :meth:`StandingParams.table33`.

    Returns
    -------
    CriticalValues
        ``theta_star``, ``theta_tilde`` and the two critical velocities at ``theta``.

    Examples
    --------
    >>> c = critical_values([-0.5, 0.5])
    >>> bool(c.thetadot_cr1[0] == c.thetadot_cr1[1]), round(c.theta_star, 4)
    (True, 1.1071)
    """
    p = params or StandingParams.table33()
    b = torque_bounds(theta, 0.0, p)
    vec = p.vector()
    star, tilde = (float(_derived_scalar(n)(*vec)) for n in ("theta_star", "theta_tilde"))
    require_finite_result("the critical values", [star, tilde], p.as_dict())
    return CriticalValues(b.theta, star, b.thetadot_cr1, b.thetadot_cr2, tilde)
