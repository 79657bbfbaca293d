"""The PD-based switching controller (4.1) on the standing biped, as CasADi functions.

Each constraint (3.4) of the foot-link is affine in the ankle torque,
``g_k = A_k tau + B_k >= 0``; its bound ``v_k = -B_k / A_k`` is a lower bound
where ``A_k > 0`` and an upper bound where ``A_k < 0``.  The bounds ``v_k`` and
their sides are the expressions of the standing derivation's generated
function ``standing_bounds`` (the same ones :func:`symgait.standing.bounds.
torque_bounds` evaluates), translated into the closed loop's CasADi graph.
The controller is ``tau = clip(tau_PD, tau_lower, tau_upper)`` with
``tau_PD = K_p theta + K_d thetadot`` (4.1).

The closed loop is a piecewise-smooth system with one *mode* per smooth
piece: mode 0 is PD (Region 1 of (4.2)); mode ``k + 1`` is saturation at
the bound of constraint ``k`` (Regions 2 and 3, refined by which constraint
binds).  In mode ``j`` the field is ``f_j = (thetadot, (m g r sin theta -
tau_j) / M)`` (3.1a), smooth; the mode changes where two torque expressions
are equal, so the field is continuous across every switch.

The run ends as a *fall* when the critical velocity is exceeded: the
friction pair (3.11c) or the COP pair (3.23b) of bounds alone leaves no
torque; it *leaves the constraints* when the combined interval is empty
otherwise (e.g. lift).

Examples
--------
>>> loop = closed_loop()
>>> ev = loop.evaluate_events([0.0, 0.0])
>>> int(ev["mode"]), ev["tau_lower"] < 0.0 < ev["tau_upper"]
(0, True)
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np

#: Constraint keys in the order of the lead's derivation (symgait.standing.derive).
CONSTRAINTS = ("lift", "slip_posterior", "slip_anterior", "cop_heel", "cop_toe")
#: Mode names: 0 = PD, k + 1 = saturated at constraint k.
MODES = ("pd",) + tuple(f"sat_{k}" for k in CONSTRAINTS)
#: Parameter vector of the closed-loop functions: standing parameters, gains, mode.
LOOP_PARAMS = ("m", "m_f", "g", "r", "I", "a", "b", "L_f", "mu", "c", "Kp", "Kd", "mode")
#: Table 4.1 gains.
KP_DEFAULT, KD_DEFAULT = 10000.0, 2000.0


@lru_cache(maxsize=1)
def bound_expressions() -> tuple[list[Any], list[Any]]:
    """``([v_k], [side_k])`` in SymPy from the standing derivation's ``standing_bounds``.

    ``side_k`` is +1 (lower bound), -1 (upper bound) or 0 (singular: tau drops
    out; then ``v_k = -oo`` if the constraint holds anyway, ``+oo`` if not).
    """
    from symgait.models import derivation

    outs = dict(derivation("standing").function("standing_bounds").outputs)
    return [outs[f"tau_{k}"][0] for k in CONSTRAINTS], list(outs["side"])


@dataclass
class ClosedLoop:
    """CasADi functions of the switching closed loop (see the module docstring).

    Attributes
    ----------
    field : casadi.Function
        ``(x, p) -> (f, df/dx)`` of the mode ``p[-1]``.
    field_modes : list of casadi.Function
        The same per mode ``j``, computing only that mode's torque (the
        compiled stepping loop selects one with ``casadi.Function.conditional``).
    pd_margin : casadi.Function
        ``(x, p) -> min_k g_k(x, tau_PD)``: the constraints (3.4)
        (``symgait.standing.derive.constraint_functions``) at the PD torque.
        Negative exactly when the PD region is left; while it is >= 0 the
        torque interval contains tau_PD, so no fall or leave can occur in the
        PD mode (the cheap event test of the compiled loop in that mode).
    events : casadi.Function
        ``(x, p) -> (taus[6], mode, fall, leave, tau_lower, tau_upper, tau_pd)``;
        ``fall < 0``: critical velocity exceeded; ``leave < 0``: no torque.
    params : numpy.ndarray
        Default parameter vector (Table 3.3 with ``I`` of StandingParams, Table 4.1 gains).
    """

    field: Any
    events: Any
    params: np.ndarray
    field_modes: list[Any]
    pd_margin: Any

    def with_params(self, standing: Any = None, kp: float = KP_DEFAULT,
                    kd: float = KD_DEFAULT, mode: int = 0) -> np.ndarray:
        """Parameter vector for ``standing`` (a StandingParams) and gains.

        Parameters
        ----------
        standing : StandingParams, optional
            Body parameters (default ``StandingParams.table33()``).
        kp, kd : float, optional
            PD gains (default Table 4.1).
        mode : int, optional
            The mode whose field ``field`` evaluates (0 PD, ``k + 1`` saturation at the
            bound of constraint ``k``; default 0), the last entry.

        Returns
        -------
        numpy.ndarray
            ``standing.vector()`` followed by ``kp, kd, mode`` (float).
        """
        if standing is None:
            from symgait.standing.params import StandingParams

            standing = StandingParams.table33()
        return np.concatenate([standing.vector(), [kp, kd, float(mode)]])

    def evaluate_events(self, x: Any, p: np.ndarray | None = None) -> dict[str, Any]:
        """The event quantities at one state, as floats.

        Parameters
        ----------
        x : array_like
            The state the ``events`` function takes.
        p : numpy.ndarray, optional
            Parameter vector (default :attr:`params`).

        Returns
        -------
        dict
            ``"taus"`` (1-D array) and the floats ``"mode"``, ``"fall"``, ``"leave"``,
            ``"tau_lower"``, ``"tau_upper"``, ``"tau_pd"`` (see :attr:`events`).
        """
        p = self.params if p is None else p
        out = self.events(np.asarray(x, dtype=float), p)
        names = ("taus", "mode", "fall", "leave", "tau_lower", "tau_upper", "tau_pd")
        res = {n: np.asarray(v).ravel() for n, v in zip(names, out, strict=True)}
        return {n: (v if n == "taus" else float(v[0])) for n, v in res.items()}


def _any(items: list[Any]) -> Any:
    import casadi as ca

    acc = items[0]
    for it in items[1:]:
        acc = ca.logic_or(acc, it)
    return acc


def _argbest(values: list[Any], valid: list[Any], better: Any) -> tuple[Any, Any]:
    import casadi as ca

    best = ca.SX(np.nan)
    idx = ca.SX(-1)
    have = ca.SX(0)
    for k, (v, ok) in enumerate(zip(values, valid, strict=True)):
        take = ca.logic_and(ok, ca.logic_or(ca.logic_not(have), better(v, best)))
        best = ca.if_else(take, v, best)
        idx = ca.if_else(take, k, idx)
        have = ca.logic_or(have, ok)
    return best, idx


@lru_cache(maxsize=1)
def closed_loop() -> ClosedLoop:
    """Build (once) the CasADi functions of the closed loop."""
    import casadi as ca

    from symgait.codegen.casadi_bridge import sympy_to_casadi
    from symgait.standing import symbols as S

    x = ca.SX.sym("x", 2)
    p = ca.SX.sym("p", len(LOOP_PARAMS))
    table = {S.theta: x[0], S.thetadot: x[1]}
    table.update({s: p[i] for i, s in enumerate(S.PARAMS)})
    kp, kd, mode = p[10], p[11], p[12]
    values, sides = bound_expressions()
    sx = sympy_to_casadi(values + sides, table)
    vals, side = sx[:len(CONSTRAINTS)], sx[len(CONSTRAINTS):]
    m_, g_, r_, I_ = p[0], p[2], p[3], p[4]
    Mx = I_ + m_ * r_**2
    inf = ca.inf
    # as in torque_bounds: a singular bound (-oo or +oo) counts on the lower side
    is_low = [sd > -0.5 for sd in side]
    is_up = [sd < -0.5 for sd in side]
    # singular (tau drops out) and violated regardless of tau: the bound is +oo
    sing_bad = [ca.logic_and(ca.fabs(sd) < 0.5, v > 0) for sd, v in zip(side, vals, strict=True)]
    tau_pd = kp * x[0] + kd * x[1]
    lower, i_low = _argbest(vals, is_low, lambda v, best: v > best)
    upper, i_up = _argbest(vals, is_up, lambda v, best: v < best)
    any_low = _any(is_low)
    any_up = _any(is_up)
    lower = ca.if_else(any_low, lower, -inf)
    upper = ca.if_else(any_up, upper, inf)

    def pair_margin(ks: tuple[int, ...]) -> Any:
        lo, _ = _argbest([vals[k] for k in ks], [is_low[k] for k in ks], lambda v, b: v > b)
        up, _ = _argbest([vals[k] for k in ks], [is_up[k] for k in ks], lambda v, b: v < b)
        has_lo = _any([is_low[k] for k in ks])
        has_up = _any([is_up[k] for k in ks])
        bad = _any([sing_bad[k] for k in ks])
        both = ca.logic_and(has_lo, has_up)
        margin = ca.if_else(both, up - ca.if_else(both, lo, 0.0), 1.0)
        return ca.if_else(bad, -1.0, margin)

    fall = ca.fmin(pair_margin((1, 2)), pair_margin((3, 4)))
    bad_any = _any(sing_bad)
    both = ca.logic_and(any_low, any_up)
    leave = ca.if_else(both, upper - ca.if_else(both, lower, 0.0), 1.0)
    leave = ca.if_else(bad_any, -1.0, leave)
    cls = ca.if_else(tau_pd > upper, i_up + 1, ca.if_else(tau_pd < lower, i_low + 1, 0))
    taus = ca.vertcat(tau_pd, *vals)
    tau_mode = tau_pd
    for j in range(len(CONSTRAINTS)):
        tau_mode = ca.if_else(mode == j + 1, vals[j], tau_mode)
    def make_field(name: str, tau: Any) -> Any:
        f = ca.vertcat(x[1], (m_ * g_ * r_ * ca.sin(x[0]) - tau) / Mx)
        return ca.Function(name, [x, p], [f, ca.jacobian(f, x)], ["x", "p"], ["f", "J"])

    field = make_field("biped_field", tau_mode)
    modes = [make_field(f"biped_field_{j}", t) for j, t in enumerate([tau_pd, *vals])]
    events = ca.Function("biped_events", [x, p],
                         [taus, cls, fall, leave, lower, upper, tau_pd], ["x", "p"],
                         ["taus", "mode", "fall", "leave", "tau_lower", "tau_upper", "tau_pd"])
    from symgait.standing.derive import constraint_functions

    g = constraint_functions()
    g_pd = sympy_to_casadi([g[k] for k in CONSTRAINTS], {**table, S.tau: tau_pd})
    margin = g_pd[0]
    for gk in g_pd[1:]:
        margin = ca.fmin(margin, gk)
    pd_margin = ca.Function("biped_pd_margin", [x, p], [margin])
    loop = ClosedLoop(field, events, np.zeros(len(LOOP_PARAMS)), modes, pd_margin)
    loop.params = loop.with_params()
    return loop
