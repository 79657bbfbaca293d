"""SymPy derivations of the thesis's NSFD scheme inside a region ((2.30), (4.10)-(4.33)).

The denominator function (2.30), the PD-region velocity update (4.11), the
non-local tangent updates (4.21)/(4.23) and the saturated fields (4.12),
(4.24) with their Jacobian entries, derived from the mechanics; the printed
forms are in :mod:`symgait.lyapunov.printed`, the numeric step in
:mod:`symgait.lyapunov.nsfd`.

Examples
--------
>>> import sympy as sp
>>> s = nsfd_symbols()
>>> sp.simplify(derive_denominator() - (1 - sp.exp(-s["R"] * s["h"])) / s["R"])
0
"""

from __future__ import annotations

from functools import cache

import sympy as sp


def nsfd_symbols() -> dict[str, sp.Symbol]:
    """Symbols of the scheme: step, new values, Jacobian entries, tangent components."""
    names = "h x_1 x_2 x_1^new x_2^new x_3 x_3^new x_5 x_5^new f_j21 f_j22 R^* k_p k_d"
    syms = sp.symbols(names, real=True)
    keys = ("h", "x1", "x2", "x1n", "x2n", "x3", "x3n", "x5", "x5n", "f21", "f22", "R",
            "kp", "kd")
    return dict(zip(keys, syms, strict=True))


def derive_denominator() -> sp.Expr:
    """phi(h, R*) (2.30): the step that makes (2.29) exact for ``dx/dt = -R* x``."""
    s = nsfd_symbols()
    phi = sp.Symbol("phi")
    x = sp.Symbol("x_k", positive=True)
    exact_next = x * sp.exp(-s["R"] * s["h"])
    return sp.solve(sp.Eq((exact_next - x) / phi, -s["R"] * x), phi)[0]


def derive_region1_velocity() -> sp.Expr:
    """``x_2'`` of (4.11): ``(x_2' - x_2)/h = (m g r sin x_1' - k_p x_1' - k_d x_2')/M``."""
    from symgait.standing import symbols as S

    s = nsfd_symbols()
    rhs = (S.m * S.g * S.r * sp.sin(s["x1n"]) - s["kp"] * s["x1n"] - s["kd"] * s["x2n"]) / S.M
    return sp.solve(sp.Eq((s["x2n"] - s["x2"]) / s["h"], rhs), s["x2n"])[0]


def derive_tangent_update(rule: str) -> sp.Expr:
    """``x_5'`` with the non-local rule ``"neg"`` (x_5 -> 2x_5' - x_5) or ``"pos"`` (2x_5 - x_5').

    Parameters
    ----------
    rule : {"neg", "pos"}
        Non-local rule (any value other than ``"neg"`` is taken as ``"pos"``).

    Returns
    -------
    sympy.Expr
        ``x_5^new`` in the symbols of :func:`nsfd_symbols`.

    Examples
    --------
    >>> derive_tangent_update("pos").free_symbols == {nsfd_symbols()[k] for k in
    ...     ("h", "x5", "x3n", "f21", "f22")}
    True
    """
    s = nsfd_symbols()
    x5_nonlocal = (2 * s["x5n"] - s["x5"]) if rule == "neg" else (2 * s["x5"] - s["x5n"])
    eq = sp.Eq((s["x5n"] - s["x5"]) / s["h"], s["f21"] * s["x3n"] + s["f22"] * x5_nonlocal)
    return sp.solve(eq, s["x5n"])[0]


@cache
def saturated_field(constraint: str) -> sp.Expr:
    """``f_j2 = (m g r sin x_1 - tau_k) / M`` saturated at a regular bound, in ``x_1, x_2``.

    With ``c = L_f/2 - a`` (Table 3.3: the foot's centre of mass at mid-foot),
    the form the printed (4.12) and (4.24) assume.

    Parameters
    ----------
    constraint : {"cop_heel", "cop_toe"}
        The regular bound (``tau_<constraint>`` of the standing derivation).

    Returns
    -------
    sympy.Expr
        ``f_j2`` in ``x_1, x_2`` (:func:`nsfd_symbols`) and the standing symbols.
    """
    from symgait.models import derivation
    from symgait.standing import symbols as S

    s = nsfd_symbols()
    outs = dict(derivation("standing").function("standing_bounds").outputs)
    tau = sp.piecewise_fold(outs[f"tau_{constraint}"][0]).args[0][0]
    tau = tau.subs(S.c, S.L_f / 2 - S.a)
    f = (S.m * S.g * S.r * sp.sin(S.theta) - tau) / S.M
    return f.subs({S.theta: s["x1"], S.thetadot: s["x2"]})
