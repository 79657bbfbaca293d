"""Mueller's transition condition as a saltation matrix (2.8)-(2.17), (4.39).

At a switching instant ``t_1`` where the indicator ``h(x) = 0`` (2.9), the
state jumps by ``x+ = g(x-)`` (2.10) and the field changes from ``f_1`` to
``f_2``.  Linearising the event time, ``H (dx- + f_1 dt) = 0``, and the
jump, ``dx+ = G (dx- + f_1 dt) - f_2 dt``, gives (2.16):

``dx+ = [G - (G f_1 - f_2) H / (H f_1)] dx-``.

For the switching controller ``g`` is the identity (4.38) and the field is
continuous at the switch (the torque is continuous), so ``f_1 = f_2`` there
and the saltation matrix is the identity: the transition condition changes
nothing, exactly; only the located switching instant matters.

Examples
--------
>>> import numpy as np
>>> saltation_matrix(np.array([1.0, 0.0]), np.array([1.0, 0.0]), np.array([1.0, 2.0]))
array([[1., 0.],
       [0., 1.]])
"""

from __future__ import annotations

import numpy as np


def saltation_matrix(f_old: np.ndarray, f_new: np.ndarray, H: np.ndarray,
                     G: np.ndarray | None = None) -> np.ndarray:
    """The saltation matrix (2.16) ``G - (G f_old - f_new) H / (H f_old)``.

    Parameters
    ----------
    f_old, f_new : array_like
        Shape ``(n,)``: the field just before and just after the switch.
    H : array_like
        The indicator's gradient ``dh/dx`` (``n`` entries, any shape).
    G : array_like, optional
        Shape ``(n, n)``: Jacobian of the jump ``x+ = g(x-)`` (default identity).

    Returns
    -------
    numpy.ndarray
        Shape ``(n, n)``.

    Raises
    ------
    ZeroDivisionError
        If ``H f_old = 0`` (the trajectory is tangent to the switching surface).

    Examples
    --------
    >>> saltation_matrix(np.array([1.0, 1.0]), np.array([1.0, 0.0]), np.array([1.0, 0.0]))
    array([[ 1.,  0.],
           [-1.,  1.]])
    """
    f_old = np.asarray(f_old, dtype=float)
    f_new = np.asarray(f_new, dtype=float)
    H = np.asarray(H, dtype=float).ravel()
    G = np.eye(f_old.size) if G is None else np.asarray(G, dtype=float)
    den = float(H @ f_old)
    if den == 0.0:
        raise ZeroDivisionError("the trajectory is tangent to the switching surface (H f = 0)")
    return G - np.outer(G @ f_old - f_new, H) / den


def derive_saltation(n: int = 2):
    """Derive (2.16) symbolically for an ``n``-dimensional state.

    Parameters
    ----------
    n : int, optional
        State dimension (default 2).

    Returns
    -------
    S : sympy.Matrix
        The ``n x n`` saltation matrix in terms of the symbols ``f1_i``,
        ``f2_i``, ``H_i``, ``G_ij``.
    symbols : dict
        ``{"f1": column, "f2": column, "H": row, "G": matrix}`` of those symbols.

    Examples
    --------
    >>> S, sym = derive_saltation(1)
    >>> S
    Matrix([[f2_1/f1_1]])
    """
    import sympy as sp

    f1 = sp.Matrix(sp.symbols(f"f1_1:{n + 1}"))
    f2 = sp.Matrix(sp.symbols(f"f2_1:{n + 1}"))
    H = sp.Matrix([sp.symbols(f"H_1:{n + 1}")])
    G = sp.Matrix(n, n, lambda i, j: sp.Symbol(f"G_{i + 1}{j + 1}"))
    dx = sp.Matrix(sp.symbols(f"dx_1:{n + 1}"))
    dt = sp.Symbol("dt")
    # event condition linearised: h(x(t1 + dt) + dx) = 0  ->  H (dx + f1 dt) = 0
    dt_sol = sp.solve((H * (dx + f1 * dt))[0], dt)[0]
    dx_plus = G * (dx + f1 * dt_sol) - f2 * dt_sol
    S = dx_plus.jacobian(dx).applyfunc(sp.simplify)
    return S, {"f1": f1, "f2": f2, "H": H, "G": G}


def derive_biped_saltation():
    """The saltation matrix of a switch of the controller (4.1), minus the identity.

    With ``tau_old``, ``tau_new`` generic functions of the state and the
    indicator ``h = tau_old - tau_new``, ``S - I`` is proportional to ``h``
    and hence zero on the switching surface.  Returns ``(S - I, h)``.
    """
    import sympy as sp

    from symgait.standing import symbols as S

    x1, x2 = sp.symbols("x_1 x_2", real=True)
    t_old = sp.Function("tau_old")(x1, x2)
    t_new = sp.Function("tau_new")(x1, x2)
    M = S.M
    f_old = sp.Matrix([x2, (S.m * S.g * S.r * sp.sin(x1) - t_old) / M])
    f_new = sp.Matrix([x2, (S.m * S.g * S.r * sp.sin(x1) - t_new) / M])
    h = t_old - t_new
    H = sp.Matrix([[sp.diff(h, x1), sp.diff(h, x2)]])
    Sg, syms = derive_saltation(2)
    sub = {**dict(zip(syms["f1"], f_old, strict=True)), **dict(zip(syms["f2"], f_new, strict=True)),
           **dict(zip(syms["H"], H, strict=True))}
    sub.update({syms["G"][i, j]: (1 if i == j else 0) for i in range(2) for j in range(2)})
    diff = (Sg.subs(sub) - sp.eye(2)).applyfunc(sp.factor)
    return diff, h
