"""Hybrid zero dynamics: Bezier virtual constraints and an input-output linearising controller.

Virtual constraints ``y = H0 q - h_d(s)`` (Westervelt, Grizzle and Koditschek
2003) with ``h_d`` a Bezier polynomial of degree ``m`` in the normalised phase
``s = (c q - theta_plus) / (theta_minus - theta_plus)``, driven to zero by the
input-output linearising feedback

``y'' = -y / eps^2 - 2 y' / eps``,

computed from ``M qdd + h(q, qd) = B u`` and ``H_q qdd = v + h_d''(s) s'^2``
(``H_q = H0 - h_d'(s) c / (theta_minus - theta_plus)``):

``u = (H_q M^-1 B)^-1 (v + h_d'' s'^2 + H_q M^-1 h)``, ``qdd = M^-1 (B u - h)``.

:func:`impact_invariant` fixes the first two Bezier coefficients from the
last two so that the periodic orbit of the zero dynamics is invariant under
the impact (the zero dynamics surface is mapped onto itself).

Examples
--------
>>> import numpy as np
>>> a = np.array([[0.0, 1.0, 3.0]])
>>> [float(v[0, 0]) for v in bezier(a, 0.5)]
[1.25, 3.0, 2.0]
"""

from __future__ import annotations

from math import comb
from typing import Any

import numpy as np


def bezier(alpha: Any, s: Any) -> tuple[Any, Any, Any]:
    """``h(s), h'(s), h''(s)`` of the Bezier polynomials with coefficient rows ``alpha``.

    Parameters
    ----------
    alpha : array_like
        Shape ``(k, m + 1)``: one row of ``m + 1`` coefficients per output (m >= 2).
    s : float or casadi.SX/MX
        The phase, in [0, 1] on the stride.

    Returns
    -------
    h, dh, ddh
        Shape ``(k, 1)`` each: the polynomials and their first and second
        derivatives in ``s`` (NumPy arrays for a float ``s``, CasADi otherwise).

    Examples
    --------
    >>> h, dh, ddh = bezier([[0.0, 1.0, 2.0]], 0.5)
    >>> h.tolist(), dh.tolist(), ddh.tolist()
    ([[1.0]], [[2.0]], [[0.0]])
    """
    alpha = np.asarray(alpha, dtype=float)
    m = alpha.shape[1] - 1

    def basis(a: np.ndarray, n: int) -> Any:
        out = 0
        for j in range(n + 1):
            out = out + a[:, j:j + 1] * (comb(n, j) * s ** j * (1 - s) ** (n - j))
        return out

    d1 = m * np.diff(alpha, axis=1)
    d2 = (m - 1) * np.diff(d1, axis=1)
    return basis(alpha, m), basis(d1, m - 1), basis(d2, m - 2)


def closed_loop(M: Any, h: Any, B: np.ndarray, H0: np.ndarray, c: np.ndarray, alpha: np.ndarray,
                theta_plus: float, theta_minus: float, eps: float) -> Any:
    """CasADi function ``f(x, p) -> xdot`` of the controlled swing phase.

    Parameters
    ----------
    M, h : casadi.Function
        ``M(q)`` and ``h(q, qd) = C + G``.
    B : ndarray
        Input matrix (``n x k``).
    H0 : ndarray
        Controlled combinations ``(k x n)``.
    c : ndarray
        Phase ``theta = c q`` (``n``).
    alpha : ndarray
        Bezier coefficients ``(k, m + 1)``.
    theta_plus, theta_minus : float
        Phase just after and just before the nominal impact.
    eps : float
        Time constant of the output dynamics (PD gains ``1/eps^2``, ``2/eps``).

    Returns
    -------
    casadi.Function
        ``(x, p) -> (xdot, u)``; ``p`` is accepted for the interface of
        :class:`symgait.walkers.poincare.StrideMap` and unused.
    """
    import casadi as ca

    n, k = B.shape
    x, p = ca.SX.sym("x", 2 * n), ca.SX.sym("p", 1)
    q, qd = x[:n], x[n:]
    dth = theta_minus - theta_plus
    s = (ca.dot(ca.DM(c), q) - theta_plus) / dth
    sd = ca.dot(ca.DM(c), qd) / dth
    hd, hd1, hd2 = bezier(alpha, s)
    hd, hd1, hd2 = (ca.vertcat(*[v[i, 0] for i in range(k)]) for v in (hd, hd1, hd2))
    Hq = ca.DM(H0) - ca.mtimes(hd1, ca.DM(c).T) / dth
    y = ca.mtimes(ca.DM(H0), q) - hd
    yd = ca.mtimes(Hq, qd)
    v = -y / eps ** 2 - 2 * yd / eps
    # block elimination of [[M, -B], [H_q, 0]] (qdd, u) = (-h, w): two small symbolic
    # solves (n x n with k + 1 right-hand sides, then k x k) instead of one (n + k) solve,
    # which is ~10 % fewer operations and a smaller generated stride map
    Z = ca.solve(M(q), ca.horzcat(ca.DM(B), h(q, qd)))
    MiB, Mih = Z[:, :k], Z[:, k]
    u = ca.solve(ca.mtimes(Hq, MiB), v + hd2 * sd ** 2 + ca.mtimes(Hq, Mih))
    qdd = ca.mtimes(MiB, u) - Mih
    return ca.Function("hzd_closed_loop", [x, p], [ca.vertcat(qd, qdd), u],
                       ["x", "p"], ["xdot", "u"])


def surface_velocity(H0: np.ndarray, c: np.ndarray, alpha: np.ndarray, s: float,
                     theta_plus: float, theta_minus: float) -> np.ndarray:
    """``dq/ds`` on the zero dynamics surface at phase ``s``.

    Solves ``H0 dq = h'(s)``, ``c dq = theta_minus - theta_plus``.

    Parameters
    ----------
    H0 : numpy.ndarray
        Shape ``(n - 1, n)``: the controlled outputs' coefficients.
    c : numpy.ndarray
        Shape ``(n,)``: the phase variable ``theta = c q``.
    alpha : numpy.ndarray
        Bezier coefficients, ``(n - 1, m + 1)``.
    s : float
        The phase, in [0, 1].
    theta_plus, theta_minus : float
        ``theta`` just after and just before impact [rad].

    Returns
    -------
    numpy.ndarray
        Shape ``(n,)``: ``dq/ds`` [rad per unit phase].

    Examples
    --------
    >>> surface_velocity(np.array([[1.0, 0.0]]), np.array([0.0, 1.0]),
    ...                  np.array([[0.0, 0.5, 1.0]]), 0.3, -0.2, 0.2).tolist()
    [1.0, 0.4]
    """
    _, hd1, _ = bezier(alpha, s)
    A = np.vstack([H0, c])
    return np.linalg.solve(A, np.concatenate([np.ravel(hd1), [theta_minus - theta_plus]]))


def impact_invariant(alpha: np.ndarray, H0: np.ndarray, c: np.ndarray, q_minus: np.ndarray,
                     impact: Any, relabel: np.ndarray) -> np.ndarray:
    """Bezier coefficients whose first two columns make the zero dynamics impact invariant.

    Column 0 becomes ``H0 R q-`` (the relabelled pre-impact posture) and
    column 1 follows from the post-impact velocity direction; ``impact(x-)``
    maps the full pre-impact state.  The last two columns (posture and
    velocity direction before impact) are kept.

    Parameters
    ----------
    alpha : numpy.ndarray
        Bezier coefficients, ``(n - 1, m + 1)`` (not modified).
    H0 : numpy.ndarray
        Shape ``(n - 1, n)``: the controlled outputs' coefficients.
    c : numpy.ndarray
        Shape ``(n,)``: the phase variable ``theta = c q``.
    q_minus : numpy.ndarray
        Shape ``(n,)``: the posture just before impact [rad].
    impact : callable
        ``impact(x-) -> x+`` on full states ``(2 n,)`` (a CasADi function works).
    relabel : numpy.ndarray
        Shape ``(n, n)``: the leg relabelling ``q+ = R q-``.

    Returns
    -------
    numpy.ndarray
        A copy of ``alpha`` with columns 0 and 1 replaced.
    """
    alpha = np.array(alpha, dtype=float)
    m = alpha.shape[1] - 1
    theta_minus = float(c @ q_minus)
    q_plus = relabel @ q_minus
    theta_plus = float(c @ q_plus)
    alpha[:, 0] = H0 @ q_plus
    dq = surface_velocity(H0, c, alpha, 1.0, theta_plus, theta_minus)
    xp = np.asarray(impact(np.concatenate([q_minus, dq]))).ravel()
    qdp = xp[len(q_minus):]
    sdp = float(c @ qdp) / (theta_minus - theta_plus)
    alpha[:, 1] = alpha[:, 0] + H0 @ qdp / (m * sdp)
    return alpha
