"""QR accumulation of a product of Jacobians: (2.6)-(2.7), (2.23)-(2.24), (5.4)-(5.5).

Given the local Jacobians ``J_1, J_2, ...`` of a trajectory, the Lyapunov
exponents are the average logarithms of the diagonal of the triangular
factors in ``J_{k+1} Q_k = Q_{k+1} R_{k+1}`` (``Q_0 = I``), with the signs
made positive.  Gram-Schmidt re-orthonormalisation (2.6) is this same QR
factorisation; note that (2.7) as printed takes the logarithm of the norms of
the *orthonormalised* vectors ``u_i`` (always 0): the norms are those of the
vectors before normalisation, the diagonal of ``R``.

Examples
--------
>>> import numpy as np
>>> J = np.array([[2.0, 1.0], [0.0, 0.5]])
>>> np.round(qr_spectrum(np.repeat(J[None], 200, axis=0)), 6).tolist()
[0.693147, -0.693147]
"""

from __future__ import annotations

import numpy as np


def qr_positive(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """QR factorisation with a non-negative diagonal of ``R`` (unique for full rank).

    Parameters
    ----------
    a : numpy.ndarray
        Matrix, shape ``(m, d)``.

    Returns
    -------
    q : numpy.ndarray
        Shape ``(m, k)``, orthonormal columns (``k = min(m, d)``).
    r : numpy.ndarray
        Shape ``(k, d)``, upper triangular with ``r[i, i] >= 0``.

    Examples
    --------
    >>> q, r = qr_positive(np.array([[-2.0, 1.0], [0.0, 3.0]]))
    >>> r.tolist()
    [[2.0, -1.0], [0.0, 3.0]]
    """
    q, r = np.linalg.qr(a)
    s = np.sign(np.diag(r))
    s[s == 0] = 1.0
    return q * s, (r.T * s).T


def qr_log_diagonals(jacobians: np.ndarray, q0: np.ndarray | None = None) -> np.ndarray:
    """``ln R_(j)ii`` for every factor of (5.4), shape ``(K, d)``.

    Parameters
    ----------
    jacobians : ndarray, shape (K, d, d)
        ``J_1 ... J_K`` in the order they act.
    q0 : ndarray, optional
        Initial orthonormal frame (default: identity).

    Returns
    -------
    numpy.ndarray
        Shape ``(K, d)``: ``ln |R_ii|`` of each factor (a zero diagonal gives
        ``ln`` of the smallest positive double, not ``-inf``).

    Examples
    --------
    >>> qr_log_diagonals(np.repeat(np.diag([np.e, 1.0])[None], 2, axis=0)).tolist()
    [[1.0, 0.0], [1.0, 0.0]]
    """
    jac = np.asarray(jacobians, dtype=float)
    k, d, _ = jac.shape
    q = np.eye(d) if q0 is None else np.asarray(q0, dtype=float)
    out = np.empty((k, d))
    tiny = np.finfo(float).tiny
    for j in range(k):
        q, r = qr_positive(jac[j] @ q)
        out[j] = np.log(np.maximum(np.abs(np.diag(r)), tiny))
    return out


def qr_spectrum(jacobians: np.ndarray, step: float = 1.0) -> np.ndarray:
    """Lyapunov exponents (5.5) from a Jacobian sequence, per unit of ``step``.

    Parameters
    ----------
    jacobians : ndarray, shape (K, d, d)
        ``J_1 ... J_K`` in the order they act (K >= 1).
    step : float, optional
        The time each Jacobian spans (default 1: exponents per iteration).

    Returns
    -------
    numpy.ndarray
        Shape ``(d,)``: the exponents, largest first.

    Examples
    --------
    >>> qr_spectrum(np.repeat(np.diag([np.e, 1.0])[None], 5, axis=0), step=0.5).tolist()
    [2.0, 0.0]
    """
    logs = qr_log_diagonals(jacobians)
    lam = logs.mean(axis=0) / step
    return np.sort(lam)[::-1]


def block_size(jacobians: np.ndarray, budget: float = 25.0, cap: int = 64) -> int:
    """Jacobians multiplied before one QR: ``budget / q90(ln cond J)``, in ``[1, cap]``.

    A product of ``b`` Jacobians has a condition number up to ``e^budget``
    (about 1e11 for 25), far from losing the smallest exponent in double
    precision.

    Examples
    --------
    >>> block_size(np.repeat(np.diag([2.0, 0.5])[None], 10, axis=0))
    18

    Parameters
    ----------
    jacobians : numpy.ndarray
        Shape ``(..., d, d)``: sample of the Jacobians.
    budget : float, optional
        Allowed natural log of the condition number of one block (default 25).
    cap : int, optional
        Largest block (default 64; also returned for ``d = 1``).

    Returns
    -------
    int
        The block length, in ``[1, cap]``.
    """
    jac = np.asarray(jacobians, dtype=float)
    d = jac.shape[-1]
    if d == 1:
        return cap
    s = np.linalg.svd(jac.reshape(-1, d, d), compute_uv=False)
    lc = np.log(np.maximum(s[:, 0], 1e-300)) - np.log(np.maximum(s[:, -1], 1e-300))
    q = float(np.quantile(lc, 0.9)) if lc.size else 0.0
    return int(np.clip(budget // max(q, 1e-6), 1, cap))


def qr_log_chains(jacobians: np.ndarray, block: int | None = None) -> tuple[np.ndarray, int]:
    """``ln R_ii`` per block of ``block`` Jacobians for parallel chains.

    Parameters
    ----------
    jacobians : ndarray, shape (C, L, d, d)
        ``C`` chains of ``L`` Jacobians each, in the order they act.
    block : int, optional
        Jacobians multiplied per QR (default :func:`block_size`).

    Returns
    -------
    logs : ndarray, shape (C, L // block, d)
        Log-diagonals of the triangular factors, block by block (the
        remainder of ``L`` is dropped).
    block : int

    Examples
    --------
    >>> J = np.repeat(np.array([[2.0, 1.0], [0.0, 0.5]])[None, None], 40, axis=1)
    >>> logs, b = qr_log_chains(J, 4)
    >>> np.round(logs.sum(axis=1)[0] / 40, 6).tolist()
    [0.693147, -0.693147]
    """
    jac = np.asarray(jacobians, dtype=float)
    c, n, d, _ = jac.shape
    b = int(block or block_size(jac[:, :min(n, 4000)]))
    nb = n // b
    if nb == 0:
        b, nb = max(n, 1), 1 if n else 0
    blocks = jac[:, :nb * b].reshape(c, nb, b, d, d)
    tiny = np.finfo(float).tiny
    out = np.empty((c, nb, d))
    if d == 1:  # no frame: the sum of the logs (a product could underflow)
        out[:, :, 0] = np.log(np.maximum(np.abs(blocks[..., 0, 0]), tiny)).sum(axis=2)
        return out, b
    prod = blocks[:, :, 0]
    for t in range(1, b):
        prod = np.matmul(blocks[:, :, t], prod)
    q = np.broadcast_to(np.eye(d), (c, d, d)).copy()
    for t in range(nb):
        q, out[:, t] = _mgs(np.matmul(prod[:, t], q), tiny)
    return out, b


def _mgs(a: np.ndarray, tiny: float) -> tuple[np.ndarray, np.ndarray]:
    """Modified Gram-Schmidt (2.6) of the columns of each ``a[c]`` (twice, for stability).

    Returns the orthonormal frames and the log norms before normalisation
    (``ln R_ii``, the R of a QR factorisation with a positive diagonal).
    """
    d = a.shape[-1]
    cols = [a[:, :, i].copy() for i in range(d)]
    logs = np.empty(a.shape[:1] + (d,))
    for i in range(d):
        v = cols[i]
        for _ in range(2):  # re-orthogonalise once ("twice is enough")
            for j in range(i):
                v -= np.einsum("ci,ci->c", v, cols[j])[:, None] * cols[j]
        nv = np.sqrt(np.einsum("ci,ci->c", v, v))
        logs[:, i] = np.log(np.maximum(nv, tiny))
        cols[i] = v / np.maximum(nv, tiny)[:, None]
    return np.stack(cols, axis=2), logs
