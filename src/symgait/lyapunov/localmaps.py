"""Local polynomial maps of a delay embedding: neighbours, regularised fits, Jacobians.

For a reference vector ``y_i`` its ``k`` nearest neighbours ``y_j`` (k-d tree
in the full embedding, :class:`scipy.spatial.cKDTree`; temporal neighbours
excluded) give displacements ``v = y_j - y_i`` and images
``z = y_{j+e} - y_{i+e}``.  The map is fitted in the *last* ``local_dim``
delay coordinates (Brown, Bryant and Abarbanel 1991: neighbours from the
embedding that unfolds the attractor, Jacobians of the local dimension):

``z = c + DF u + (terms of order 2..p in u)``,  ``u = v / eps``

with ``eps`` the neighbourhood's rms radius, by least squares with a ridge
``ridge * k`` on every coefficient but the intercept (a Tikhonov term on the
dimensionless coefficients: a design that is singular, e.g. a thin sheet or
one curve, gives the minimum-norm map instead of a blown-up one).  ``DF`` is
the Jacobian at the reference; the intercept ``c`` is the out-of-sample
prediction of the reference's own image (the reference is not among its
neighbours), whose error ranks the candidate settings.

Examples
--------
>>> from symgait.lyapunov.systems import SYSTEMS
>>> from symgait.lyapunov.embedding import delay_embed
>>> y = delay_embed(SYSTEMS["henon"].series(2000), 2, 1)
>>> fit = fit_local_maps(y, np.arange(10, 20), neighbours(y, np.arange(10, 20), 12, 1, 1998),
...                      1, 2, 2)
>>> bool(np.max(np.abs(fit.jacobians[:, 0] - [0.3, 0.0])) < 1e-6)  # the exact row (0.3, 0)
True
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np

RIDGE = 1e-8
"""Ridge weight per neighbour on the dimensionless polynomial coefficients."""
COND_MAX = 1e10
"""Largest trusted condition number of a local fit's design (columns scaled to unit norm)."""
CHUNK = 2048
"""References fitted per vectorised batch (bounds the memory of a batch)."""


def monomial_exponents(dim: int, order: int) -> list[tuple[int, ...]]:
    """Exponent tuples of the monomials of degree 1..``order`` in ``dim`` variables.

    Linear terms come first (in variable order), so the first ``dim``
    fitted coefficients are the Jacobian.  Their number is (5.6).

    Parameters
    ----------
    dim, order : int

    Returns
    -------
    list of tuple of int

    Examples
    --------
    >>> monomial_exponents(2, 2)
    [(1, 0), (0, 1), (2, 0), (1, 1), (0, 2)]
    """
    out = []
    for combo in _combos(dim, order):
        e = [0] * dim
        for c in combo:
            e[c] += 1
        out.append(tuple(e))
    return out


def _combos(dim: int, order: int) -> list[tuple[int, ...]]:
    return [c for deg in range(1, order + 1)
            for c in itertools.combinations_with_replacement(range(dim), deg)]


def n_parameters(dim: int, order: int) -> int:
    """Minimum number of parameters (and neighbours) of an order-``order`` map (5.6).

    Parameters
    ----------
    dim, order : int

    Returns
    -------
    int

    Examples
    --------
    >>> n_parameters(2, 2), n_parameters(5, 1), n_parameters(8, 7)
    (5, 5, 6434)
    """
    return math.comb(dim + order, order) - 1


def polynomial_features(v: np.ndarray, order: int, constant: bool = False) -> np.ndarray:
    """Monomials of :func:`monomial_exponents` evaluated at ``v`` (``(..., dim)``).

    Built by products of columns (no powers).  With ``constant`` a leading
    column of ones is added.

    Examples
    --------
    >>> polynomial_features(np.array([[2.0, 3.0]]), 2).tolist()
    [[2.0, 3.0, 4.0, 6.0, 9.0]]
    """
    v = np.asarray(v, dtype=float)
    combos = _combos(v.shape[-1], order)
    off = 1 if constant else 0
    out = np.empty(v.shape[:-1] + (len(combos) + off,))
    if constant:
        out[..., 0] = 1.0
    where: dict[tuple[int, ...], int] = {}
    for c, combo in enumerate(combos, start=off):
        if len(combo) == 1:
            out[..., c] = v[..., combo[0]]
        else:
            np.multiply(out[..., where[combo[:-1]]], v[..., combo[-1]], out=out[..., c])
        where[combo] = c
    return out


def neighbours(y: np.ndarray, refs: np.ndarray, k: int, theiler: int, limit: int,
               tree=None) -> np.ndarray:
    """Indices ``(len(refs), k)`` of the ``k`` nearest ``y[j]``, ``j < limit``, far in time.

    Far in time: ``|j - i| > theiler``.

    One k-d tree query with a margin; references whose margin was eaten by
    temporal neighbours are queried again with the full ``k + 2 theiler + 1``.
    ``limit`` must leave at least ``k + 2 theiler + 1`` candidates.

    Examples
    --------
    >>> y = np.arange(10.0)[:, None]
    >>> neighbours(y, np.array([5]), 2, 1, 10).tolist()
    [[3, 7]]
    """
    from scipy.spatial import cKDTree

    refs = np.asarray(refs, dtype=np.int64)
    tree = tree if tree is not None else cKDTree(y[:limit])
    full = min(limit, k + 2 * theiler + 1)
    kq = min(full, k + max(8, min(k, 2 * theiler + 1)))
    out = np.empty((refs.size, k), dtype=np.int64)
    todo = np.arange(refs.size)
    while todo.size:
        _, idx = tree.query(y[refs[todo]], k=kq)
        idx = np.asarray(idx).reshape(todo.size, kq)
        ok = (np.abs(idx - refs[todo, None]) > theiler) & (idx < limit)
        good = ok.sum(axis=1) >= k
        pick = np.argsort(~ok[good], axis=1, kind="stable")[:, :k]
        out[todo[good]] = np.take_along_axis(idx[good], pick, axis=1)
        todo = todo[~good]
        if kq >= full:
            if todo.size:  # cannot happen with limit >= full: a bug, not user input
                raise RuntimeError("not enough neighbour candidates")
            break
        kq = full
    return out


@dataclass(frozen=True)
class LocalFits:
    """Local maps at a set of references (see :func:`fit_local_maps`).

    Attributes
    ----------
    jacobians : ndarray, shape (K, local_dim, local_dim)
    error : ndarray, shape (K,)
        Out-of-sample prediction error of the reference's newest image
        coordinate (same units as the series).
    relative_error : ndarray, shape (K,)
        ``error`` over the rms spread of that coordinate among the
        neighbours' images.
    orders : ndarray of int, shape (K,)
        Taylor order fitted per reference (lower than asked where refitted).
    degenerate : ndarray of bool, shape (K,)
        Design condition number (columns scaled) above :data:`COND_MAX`.
    """

    jacobians: np.ndarray
    error: np.ndarray
    relative_error: np.ndarray
    orders: np.ndarray
    degenerate: np.ndarray


def _solve(u: np.ndarray, z: np.ndarray, order: int, ridge: float, want_cond: bool
           ) -> tuple[np.ndarray, np.ndarray | None]:
    phi = polynomial_features(u, order, constant=True)
    g = np.matmul(phi.transpose(0, 2, 1), phi)
    cond = None
    if want_cond:
        d = np.sqrt(np.maximum(np.diagonal(g, axis1=1, axis2=2), 1e-300))
        w = np.linalg.eigvalsh(g / d[:, :, None] / d[:, None, :])
        cond = np.sqrt(np.maximum(w[:, -1], 0) / np.maximum(w[:, 0], 1e-300))
    m = g.shape[1]
    if ridge == 0:  # plain least squares by QR (no squared condition number)
        q, r = np.linalg.qr(phi)
        return np.linalg.solve(r, np.matmul(q.transpose(0, 2, 1), z)), cond
    pen = np.full(m, ridge * phi.shape[1])
    pen[0] = 0.0
    g[:, np.arange(m), np.arange(m)] += pen
    coef = np.linalg.solve(g, np.matmul(phi.transpose(0, 2, 1), z))
    return coef, cond


def fit_local_maps(y: np.ndarray, refs: np.ndarray, nb: np.ndarray, evolve: int, order: int,
                   local_dim: int, ridge: float = RIDGE, cond_max: float | None = None,
                   want_cond: bool = False) -> LocalFits:
    """Regularised local Taylor maps at ``y[refs]`` from neighbours ``nb`` (module notes).

    Parameters
    ----------
    y : ndarray, shape (n, d_E)
        Embedded series.
    refs : ndarray of int, shape (K,)
    nb : ndarray of int, shape (K, k)
        Neighbour indices (``< n - evolve``).
    evolve : int
        Samples the map spans.
    order : int
        Taylor order (1 = local linear).
    local_dim : int
        Dimension of the map (the last ``local_dim`` coordinates).
    ridge : float
        Ridge weight per neighbour (:data:`RIDGE`); 0: plain least squares
        by QR (the thesis's fit; a singular design raises ``LinAlgError``).
    cond_max : float, optional
        Refit references whose design condition number exceeds it at the
        highest lower order whose design passes (order 1 always kept).
    want_cond : bool
        Compute the condition numbers (``degenerate``) even without ``cond_max``.

    Returns
    -------
    LocalFits
    """
    refs = np.asarray(refs, dtype=np.int64)
    K = refs.size
    dl = int(local_dim)
    yl = y[:, y.shape[1] - dl:]
    jac = np.empty((K, dl, dl))
    err = np.empty(K)
    rel = np.empty(K)
    used = np.full(K, order, dtype=np.int64)
    degen = np.zeros(K, dtype=bool)
    check = want_cond or cond_max is not None
    for a in range(0, K, CHUNK):
        r, nbb = refs[a:a + CHUNK], nb[a:a + CHUNK]
        v = yl[nbb] - yl[r][:, None, :]
        z = yl[nbb + evolve] - yl[r + evolve][:, None, :]
        eps = np.sqrt(np.mean(np.sum(v * v, axis=2), axis=1))
        eps[eps == 0] = 1.0
        u = v / eps[:, None, None]
        coef, cond = _solve(u, z, order, ridge, check)
        if cond is not None:
            bad = cond > (COND_MAX if cond_max is None else cond_max)
            degen[a:a + CHUNK] = cond > COND_MAX
            if cond_max is not None and bad.any():
                todo = np.flatnonzero(bad)
                for o in range(order - 1, 0, -1):
                    c2, cn = _solve(u[todo], z[todo], o, ridge, o > 1)
                    ok = np.ones(todo.size, dtype=bool) if o == 1 else cn <= cond_max
                    sel = todo[ok]
                    coef[sel] = 0.0
                    coef[sel, :c2.shape[1]] = c2[ok]
                    used[a + sel] = o
                    todo = todo[~ok]
                    if not todo.size:
                        break
        jac[a:a + CHUNK] = np.transpose(coef[:, 1:1 + dl, :], (0, 2, 1)) / eps[:, None, None]
        spread = np.sqrt(np.mean(z[:, :, -1] ** 2, axis=1))
        err[a:a + CHUNK] = np.abs(coef[:, 0, -1])
        rel[a:a + CHUNK] = err[a:a + CHUNK] / np.maximum(spread, 1e-300)
    return LocalFits(jac, err, rel, used, degen)
