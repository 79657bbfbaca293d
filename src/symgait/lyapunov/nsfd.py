"""Mickens' non-standard finite-difference scheme of the thesis (2.29)-(2.32), (4.10)-(4.99).

The scheme steps the state ``x = (x_1, x_2) = (theta, thetadot)`` and the
tangent frame ``[[x_3, x_4], [x_5, x_6]]`` of the closed loop in mode ``j``
(``f_j = (x_2, f_j2)``, Jacobian rows ``(0, 1)``, ``(f_j21, f_j22)``):

* ``x_1' = x_1 + h x_2``;
* ``x_2' = x_2 + h f_j2(x_1', x_2)`` in the saturated regions (4.19), (4.31);
  in the PD region the linear damping term is taken at the new time,
  ``(x_2' - x_2) / h = f_12(x_1', x_2')``, which is (4.11);
* ``x_3' = x_3 + h x_5``, ``x_4' = x_4 + h x_6``;
* ``x_5' = ((1 - h f_j22) x_5 + h f_j21 x_3') / (1 - 2 h f_j22)`` when
  ``f_j22 < 0`` (the non-local ``x_5 -> 2 x_5' - x_5``, (4.10), (4.22)-(4.23)),
  ``x_5' = ((1 + 2 h f_j22) x_5 + h f_j21 x_3') / (1 + h f_j22)`` when
  ``f_j22 > 0`` (``x_5 -> 2 x_5 - x_5'``, (4.20)-(4.21)); ``x_6`` likewise.

The printed schemes take the Jacobian entries without saying where; here
they are evaluated where ``f_j2`` is, at ``(x_1', x_2)``.  The printed
schemes use the plain step ``h``, not the denominator function
``phi(h, R*)`` of (2.30) that chapter 2 prescribes (noted, not an erratum:
(4.11) is what the thesis integrates).  The scheme is first order: its
purpose in the thesis is stability at large steps, not accuracy.

At a located switch the frame is mapped by the switch-point schemes
(4.40)-(4.99) (:func:`nsfd_jump`), derived from the transition condition
(2.16) and the non-local rules; for this controller they are the identity.

This module is the numeric layer (CasADi step, NumPy jump).  The SymPy
derivations are in :mod:`symgait.lyapunov.nsfd_scheme` (the schemes inside
a region) and :mod:`symgait.lyapunov.switch_points` (4.4.2); the printed
forms in :mod:`symgait.lyapunov.printed`.

Examples
--------
>>> from symgait.lyapunov.controller import simulate
>>> run = simulate(0.05, -0.3, duration=5.0, scheme="nsfd", record=False)
>>> run.outcome, bool(abs(run.x[-1][0]) < 1e-3)
('running', True)
"""

from __future__ import annotations

from typing import Any

#: Integration schemes of :func:`symgait.lyapunov.controller.simulate`.
SCHEMES = ("rk4", "nsfd")


def nsfd_step_sx(field: Any, x: Any, q: Any, p: Any, h: Any) -> tuple[Any, Any]:
    """One NSFD step of state ``x`` and frame ``q`` (CasADi SX); ``p[-1]`` is the mode.

    ``field(x, p) -> (f, J)`` is the closed-loop field of
    :func:`symgait.lyapunov.closedloop.closed_loop`.

    Parameters
    ----------
    field : callable
        ``field(x, p) -> (f, J)``, symbolic field and its Jacobian.
    x : casadi.SX, shape (2, 1)
        State ``(theta, thetadot)``.
    q : casadi.SX, shape (2, n)
        Tangent frame.
    p : casadi.SX
        Closed-loop parameters, the mode last (0: PD region).
    h : casadi.SX or float
        Step [s].

    Returns
    -------
    x_new : casadi.SX, shape (2, 1)
        State after the step.
    q_new : casadi.SX, shape (2, n)
        Tangent frame after the step.
    """
    import casadi as ca

    x1n = x[0] + h * x[1]
    xm = ca.vertcat(x1n, x[1])
    f, J = field(xm, p)
    f2, j21, j22 = f[1], J[1, 0], J[1, 1]
    pd = p[p.numel() - 1] == 0
    x2n = ca.if_else(pd, (x[1] + h * (f2 - j22 * x[1])) / (1 - h * j22), x[1] + h * f2)
    top = q[0, :] + h * q[1, :]
    neg = ((1 - h * j22) * q[1, :] + h * j21 * top) / (1 - 2 * h * j22)
    pos = ((1 + 2 * h * j22) * q[1, :] + h * j21 * top) / (1 + h * j22)
    bottom = ca.if_else(j22 < 0, neg, pos)
    return ca.vertcat(x1n, x2n), ca.vertcat(top, bottom)


def nsfd_jump(q: Any, f_old: Any, f_new: Any, H: Any) -> Any:
    """The switch-point scheme applied to the tangent frame ``q`` (2 x n, NumPy).

    ``alpha, beta`` from the derived (4.41)/(4.73) (the field before the switch in the
    denominator), then the derived non-local updates (4.45)-(4.51) with the rule chosen by
    the signs of ``alpha h_1`` and ``beta h_2``.  For the switching controller
    ``alpha = beta = 0`` on the switching surface and the frame is unchanged.

    Parameters
    ----------
    q : array_like, shape (2, n)
        Tangent frame before the switch.
    f_old, f_new : array_like, shape (2,)
        The fields before and after the switch at the switch point.
    H : array_like, shape (2,)
        Gradient of the switching surface.

    Returns
    -------
    numpy.ndarray, shape (2, n)
        Tangent frame after the switch.

    Raises
    ------
    ZeroDivisionError
        ``H @ f_old == 0`` (the trajectory is tangent to the surface).

    Examples
    --------
    >>> import numpy as np
    >>> q = np.eye(2)
    >>> bool(np.allclose(nsfd_jump(q, [1.0, 2.0], [1.0, 2.0], [0.5, 1.0]), q))
    True
    >>> (nsfd_jump(q, [1.0, 2.0], [1.0, 1.0], [0.0, 1.0]) + 0.0).tolist()
    [[1.0, 0.0], [0.0, 0.75]]
    """
    import numpy as np

    fn = _jump_functions()
    q = np.asarray(q, dtype=float)
    f_old = np.asarray(f_old, dtype=float).ravel()
    f_new = np.asarray(f_new, dtype=float).ravel()
    H = np.asarray(H, dtype=float).ravel()
    if float(H @ f_old) == 0.0:
        raise ZeroDivisionError("the trajectory is tangent to the switching surface (H f = 0)")
    alpha, beta = (float(v) for v in np.asarray(fn["ab"](*f_old, *f_new, *H)).ravel())
    top = fn["top", "pos" if alpha * H[0] > 0 else "neg"](alpha, H[0], H[1], q[0], q[1])
    bottom = fn["bottom", "pos" if beta * H[1] > 0 else "neg"](beta, H[0], H[1], top, q[1])
    return np.vstack([np.broadcast_to(top, q[0].shape), np.broadcast_to(bottom, q[1].shape)])


_JUMP_CACHE: dict = {}


def _jump_functions() -> dict:
    """Lambdified derived forms of switch 1 (the pattern is the same for every switch)."""
    if not _JUMP_CACHE:
        import sympy as sp

        from symgait.lyapunov.nsfd_scheme import nsfd_symbols
        from symgait.lyapunov.switch_points import (
            derive_alpha_beta,
            derive_jump_update,
            switch_symbols,
        )

        sy = switch_symbols(1)
        s = nsfd_symbols()
        args = [*sy["fb"], *sy["fa"], *sy["H"]]
        _JUMP_CACHE["ab"] = sp.lambdify(args, derive_alpha_beta(1), "numpy")
        h1, h2 = sy["H"]
        for rule in ("pos", "neg"):
            _JUMP_CACHE["top", rule] = sp.lambdify(
                [sy["alpha"], h1, h2, s["x3"], s["x5"]], derive_jump_update("top", rule), "numpy")
            _JUMP_CACHE["bottom", rule] = sp.lambdify(
                [sy["beta"], h1, h2, s["x3n"], s["x5"]], derive_jump_update("bottom", rule),
                "numpy")
    return _JUMP_CACHE
