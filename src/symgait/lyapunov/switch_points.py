"""SymPy derivations of the switch-point schemes of section 4.4.2 ((4.37)-(4.99)).

For each switch type ``k`` (1: Region 1 -> 2, 2: 2 -> 1, 3: 1 -> 3, 4: 3 -> 1)
the transition matrix (2.16) with ``G = I``, ``(alpha_k, beta_k)`` from
``I - S = (alpha_k; beta_k) H``, the jump written through them, the
non-local updates of its diagonal terms and the state step from the switch
point (the scheme of the region entered).  The printed forms are in
:mod:`symgait.lyapunov.printed`; :func:`symgait.lyapunov.nsfd.nsfd_jump`
applies the derived updates numerically.

Examples
--------
>>> SWITCHES[3]
(1, 3, 3)
>>> derive_alpha_beta(1).shape
(2, 1)
"""

from __future__ import annotations

from functools import cache
from typing import Any

import sympy as sp

from symgait.lyapunov.nsfd_scheme import derive_region1_velocity, nsfd_symbols, saturated_field

#: Switch types of 4.4.2: ``k -> (region before, region after, indicator row j)``; the
#: indicator rows are ``H_1 = H_2 = [h_11, h_12]`` (4.37), (4.53) and ``H_3 = H_4 = [h_31,
#: h_32]`` (4.69), (4.85).
SWITCHES = {1: (1, 2, 1), 2: (2, 1, 1), 3: (1, 3, 3), 4: (3, 1, 3)}


def switch_symbols(k: int) -> dict[str, Any]:
    """Symbols of switch ``k``: fields before/after ``f_{r1}, f_{r2}``, ``H = [h_j1, h_j2]``,
    ``alpha_k, beta_k`` and the tangent frame ``X = [[x_3, x_4], [x_5, x_6]]``.

    Parameters
    ----------
    k : {1, 2, 3, 4}
        Switch number (key of :data:`SWITCHES`; ``KeyError`` otherwise).

    Returns
    -------
    dict
        ``fb``, ``fa`` (2 x 1 sympy matrices), ``H`` (1 x 2), ``alpha``, ``beta``
        (symbols) and ``X`` (2 x 2).

    Examples
    --------
    >>> sorted(switch_symbols(1))
    ['H', 'X', 'alpha', 'beta', 'fa', 'fb']
    """
    before, after, j = SWITCHES[k]

    def field(r: int) -> sp.Matrix:
        return sp.Matrix(sp.symbols(f"f_{r}1 f_{r}2", real=True))

    X = sp.Matrix(2, 2, sp.symbols("x_3 x_4 x_5 x_6", real=True))
    al, be = sp.symbols(f"alpha_{k} beta_{k}", real=True)
    H = sp.Matrix([sp.symbols(f"h_{j}1 h_{j}2", real=True)])
    return {"fb": field(before), "fa": field(after), "H": H, "alpha": al, "beta": be, "X": X}


@cache
def derive_switch_saltation(k: int) -> sp.ImmutableMatrix:
    """Mueller's transition matrix (2.16) of switch ``k`` with ``G = I`` (4.38), (4.54), (4.70),
    (4.86): the field before the switch in the denominator ((4.39), (4.55), (4.71), (4.87)).

    Parameters
    ----------
    k : {1, 2, 3, 4}
        Switch number (key of :data:`SWITCHES`).

    Returns
    -------
    sympy.ImmutableMatrix, shape (2, 2)
        The saltation matrix in the symbols of :func:`switch_symbols`.
    """
    from symgait.lyapunov.saltation import derive_saltation

    sy = switch_symbols(k)
    S, g = derive_saltation(2)
    sub = {**dict(zip(g["f1"], sy["fb"], strict=True)), **dict(zip(g["f2"], sy["fa"], strict=True)),
           **dict(zip(g["H"], sy["H"], strict=True))}
    sub.update({g["G"][i, j]: int(i == j) for i in range(2) for j in range(2)})
    return sp.ImmutableMatrix(S.subs(sub, simultaneous=True).applyfunc(sp.simplify))


@cache
def derive_alpha_beta(k: int) -> sp.ImmutableMatrix:
    """``(alpha_k, beta_k)`` of (4.41), (4.57), (4.73), (4.89): ``I - S = (alpha; beta) H``.

    Parameters
    ----------
    k : {1, 2, 3, 4}
        Switch number (key of :data:`SWITCHES`).

    Returns
    -------
    sympy.ImmutableMatrix, shape (2, 1)
        ``(alpha_k, beta_k)`` in the fields and ``H`` of :func:`switch_symbols`.
    """
    sy = switch_symbols(k)
    D = sp.eye(2) - derive_switch_saltation(k)
    return sp.ImmutableMatrix((D[:, 0] / sy["H"][0]).applyfunc(sp.simplify))


def derive_jump_matrix(k: int) -> sp.Matrix:
    """(4.42), (4.58), (4.74), (4.90): ``S X`` with the field after the switch eliminated in
    favour of ``alpha_k, beta_k`` (solving their definitions for it).

    Parameters
    ----------
    k : {1, 2, 3, 4}
        Switch number (key of :data:`SWITCHES`).

    Returns
    -------
    sympy.ImmutableMatrix, shape (2, 2)
        ``S X`` in ``alpha_k, beta_k``, ``H`` and the frame ``X``.
    """
    sy = switch_symbols(k)
    ab = derive_alpha_beta(k)
    sol = sp.solve([sy["alpha"] - ab[0], sy["beta"] - ab[1]], list(sy["fa"]), dict=True,
                   simplify=False)[0]
    SX = derive_switch_saltation(k) * sy["X"]
    return sp.ImmutableMatrix(SX.subs(sol).applyfunc(lambda e: sp.expand(sp.cancel(e))))


def derive_jump_update(row: str, rule: str, k: int = 1) -> sp.Expr:
    """Switch-point scheme of switch ``k`` ((4.44)-(4.51), (4.60)-(4.67), (4.76)-(4.83),
    (4.92)-(4.99)): the jump ``dx+ = dx- - (alpha_k; beta_k) H dx-`` with the non-local rule on
    its diagonal term.

    ``row="top"``: ``x_3' = x_3 - alpha (h_j1 x_3 + h_j2 x_5)`` with ``x_3 -> 2x_3' - x_3``
    (``rule="pos"``, alpha h_j1 > 0) or ``2x_3 - x_3'`` (``"neg"``); ``row="bottom"``:
    ``x_5' = x_5 - beta (h_j1 x_3' + h_j2 x_5)`` with the rule on ``x_5`` (sign of beta h_j2).

    Parameters
    ----------
    row : {"top", "bottom"}
        Which frame component is updated (any value other than ``"top"``: bottom).
    rule : {"pos", "neg"}
        Non-local rule on the diagonal term (any value other than ``"pos"``: neg).
    k : {1, 2, 3, 4}, optional
        Switch number (default 1).

    Returns
    -------
    sympy.Expr
        ``x_3^new`` (top) or ``x_5^new`` (bottom).

    Examples
    --------
    >>> e = derive_jump_update("top", "pos")
    >>> sorted(str(s) for s in e.free_symbols)
    ['alpha_1', 'h_11', 'h_12', 'x_3', 'x_5']
    """
    sy = switch_symbols(k)
    al, be = sy["alpha"], sy["beta"]
    h11, h12 = sy["H"]
    s_ = nsfd_symbols()
    x3, x3n, x5, x5n = s_["x3"], s_["x3n"], s_["x5"], s_["x5n"]
    if row == "top":
        diag = (2 * x3n - x3) if rule == "pos" else (2 * x3 - x3n)
        return sp.solve(sp.Eq(x3n, x3 - al * h11 * diag - al * h12 * x5), x3n)[0]
    diag = (2 * x5n - x5) if rule == "pos" else (2 * x5 - x5n)
    return sp.solve(sp.Eq(x5n, x5 - be * h11 * x3n - be * h12 * diag), x5n)[0]


def derive_switch_state_step(k: int) -> sp.Matrix:
    """``(x_1', x_2')`` of the step from the switch point of switch ``k``: the scheme of the
    region the state enters ((4.11) in Region 1, ``x_2 + h f_j2(x_1', x_2)`` in Regions 2, 3).

    Parameters
    ----------
    k : {1, 2, 3, 4}
        Switch number (key of :data:`SWITCHES`).

    Returns
    -------
    sympy.Matrix, shape (2, 1)
        ``(x_1^new, x_2^new)`` in the symbols of :func:`nsfd_symbols`.
    """
    s = nsfd_symbols()
    after = SWITCHES[k][1]
    if after == 1:
        x2n = derive_region1_velocity()
    else:
        f = saturated_field("cop_heel" if after == 2 else "cop_toe")
        x2n = s["x2"] + s["h"] * f.subs(s["x1"], s["x1n"])
    return sp.Matrix([s["x1"] + s["h"] * s["x2"], x2n])


def derive_indicator(k: int) -> sp.Expr:
    """Indicator of switch ``k``: ``tau_old - tau_new`` (``derive_biped_saltation``), written
    with the PD torque first, as one function for both directions (``S`` does not change
    when ``h`` changes sign: ``H`` is in its numerator and denominator).

    Parameters
    ----------
    k : {1, 2, 3, 4}
        Switch number (key of :data:`SWITCHES`).

    Returns
    -------
    sympy.Expr
        ``k_p x_1 + k_d x_2 - tau_upper`` (switches 1, 2) or ``... - tau_lower`` (3, 4).

    Examples
    --------
    >>> derive_indicator(3)
    k_d*x_2 + k_p*x_1 - tau_lower
    """
    s = nsfd_symbols()
    x1, x2 = sp.symbols("x_1 x_2", real=True)
    bound = sp.Symbol("tau_upper" if SWITCHES[k][2] == 1 else "tau_lower", real=True)
    return s["kp"] * x1 + s["kd"] * x2 - bound
