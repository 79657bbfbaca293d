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
...                      1, 2, 2, ridge=0.0)
>>> bool(np.allclose(fit.jacobians[:, 0], [0.0, 1.0]) and np.allclose(fit.jacobians[:, 1, 0], 0.3))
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
WORKERS = 2
"""Threads of the k-d tree queries (cKDTree ``workers``; the machines have two cores)."""
COND_SAMPLE = 1000
"""Without a refit threshold, condition numbers are computed on about this many fits."""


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

    Parameters
    ----------
    v : numpy.ndarray, shape (..., dim)
        Points.
    order : int
        Highest total degree, >= 1.
    constant : bool, optional
        Prepend a column of ones.

    Returns
    -------
    numpy.ndarray, shape (..., n_monomials (+ 1))
        The monomials in the order of :func:`monomial_exponents`.

    Examples
    --------
    >>> polynomial_features(np.array([[2.0, 3.0]]), 2).tolist()
    [[2.0, 3.0, 4.0, 6.0, 9.0]]
    """
    v = np.asarray(v, dtype=float)
    combos = _combos(v.shape[-1], order)
    off = 1 if constant else 0
    # built monomial-major (each column contiguous: 3x faster), returned as a view
    vt = np.ascontiguousarray(np.moveaxis(v, -1, 0))
    out = np.empty((len(combos) + off,) + v.shape[:-1])
    if constant:
        out[0] = 1.0
    where: dict[tuple[int, ...], int] = {}
    for c, combo in enumerate(combos, start=off):
        if len(combo) == 1:
            out[c] = vt[combo[0]]
        else:
            np.multiply(out[where[combo[:-1]]], vt[combo[-1]], out=out[c])
        where[combo] = c
    return np.moveaxis(out, 0, -1)


def neighbours(y: np.ndarray, refs: np.ndarray, k: int, theiler: int, limit: int,
               tree=None, offset: int = 0) -> np.ndarray:
    """Indices ``(len(refs), k)`` of the ``k`` nearest ``y[j]``, ``offset <= j < limit``.

    Only neighbours far in time: ``|j - i| > theiler``.  ``tree``, if given, must be built
    on ``y[offset:limit]``.

    One k-d tree query with a margin measured on a probe of the references;
    references whose margin was eaten by temporal neighbours are queried
    again with the full ``k + 2 theiler + 1``.
    ``limit`` must leave at least ``k + 2 theiler + 1`` candidates.

    Parameters
    ----------
    y : numpy.ndarray, shape (n, dim)
        Embedded points.
    refs : numpy.ndarray of int, shape (r,)
        Indices of the reference points.
    k : int
        Neighbours per reference, >= 1.
    theiler : int
        Theiler window [samples], >= 0.
    limit : int
        Candidates are ``y[offset:limit]``.
    tree : scipy.spatial.cKDTree, optional
        Tree on ``y[offset:limit]`` (built when None).
    offset : int, optional
        First candidate index.

    Returns
    -------
    numpy.ndarray of int64, shape (r, k)
        Neighbour indices into ``y``, nearest first.

    Raises
    ------
    RuntimeError
        Fewer than ``k`` candidates outside the Theiler window (``limit`` too small).

    Examples
    --------
    >>> y = np.arange(10.0)[:, None]
    >>> sorted(neighbours(y, np.array([5]), 2, 1, 10)[0].tolist())
    [3, 7]
    """
    from scipy.spatial import cKDTree

    refs = np.asarray(refs, dtype=np.int64)
    tree = tree if tree is not None else cKDTree(y[offset:limit])
    full = min(limit - offset, k + 2 * theiler + 1)
    kq = min(full, k + _margin(tree, y, refs, k, theiler, offset, full))
    out = np.empty((refs.size, k), dtype=np.int64)
    todo = np.arange(refs.size)
    while todo.size:
        _, idx = tree.query(y[refs[todo]], k=kq, workers=WORKERS if todo.size > 2000 else 1)
        idx = np.asarray(idx).reshape(todo.size, kq) + offset
        ok = np.abs(idx - refs[todo, None]) > theiler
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


def _margin(tree, y: np.ndarray, refs: np.ndarray, k: int, theiler: int, offset: int,
            full: int, probe: int = 200) -> int:
    """Extra candidates to query so that nearly all references find ``k`` outside the window.

    The 95th percentile of the temporal neighbours met before the ``k``-th
    valid one, on a probe of ``probe`` references (+ 8); the rest is re-queried.
    """
    if theiler == 0 or refs.size <= probe:
        return full - k
    sel = refs[np.linspace(0, refs.size - 1, probe).astype(np.int64)]
    _, idx = tree.query(y[sel], k=full)
    idx = np.asarray(idx).reshape(sel.size, full) + offset
    bad = np.abs(idx - sel[:, None]) <= theiler
    valid_rank = np.cumsum(~bad, axis=1)
    reach = np.argmax(valid_rank >= k, axis=1) + 1  # candidates needed for k valid ones
    return int(min(full - k, np.quantile(reach - k, 0.95) + 8))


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
        Design condition number (columns scaled) above :data:`COND_MAX`
        (checked on every reference with ``cond_max``, else on about
        :data:`COND_SAMPLE` evenly spaced ones).
    checked : int
        References whose condition number was computed.
    """

    jacobians: np.ndarray
    error: np.ndarray
    relative_error: np.ndarray
    orders: np.ndarray
    degenerate: np.ndarray
    checked: int = 0


def _condition(g: np.ndarray) -> np.ndarray:
    """Condition numbers of designs from their Gram matrices (columns scaled to unit norm)."""
    d = np.sqrt(np.maximum(np.diagonal(g, axis1=1, axis2=2), 1e-300))
    w = np.linalg.eigvalsh(g / d[:, :, None] / d[:, None, :])
    return np.sqrt(np.maximum(w[:, -1], 0) / np.maximum(w[:, 0], 1e-300))


def _solve(u: np.ndarray, z: np.ndarray, order: int, ridge: float,
           cond_of: np.ndarray | bool | None = None
           ) -> tuple[np.ndarray, np.ndarray | None]:
    """Coefficients (intercept first); condition numbers of the designs ``cond_of``
    (indices, or ``True`` for all)."""
    phi = polynomial_features(u, order, constant=True)
    g = np.matmul(phi.transpose(0, 2, 1), phi)
    cond = None
    if cond_of is True:
        cond = _condition(g)
    elif cond_of is not None and cond_of is not False:
        cond = _condition(g[cond_of])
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
                   # long: one vectorised batch loop (fit, refit, forward and backward outputs)
                   local_dim: int, ridge: float = RIDGE, cond_max: float | None = None,
                   want_cond: bool = False, backward: bool = False
                   ) -> LocalFits | tuple[LocalFits, LocalFits]:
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
    backward : bool
        Also fit the backward map ``y_i -> y_{i-evolve}`` on the same design
        (the local maps of the time-reversed series, up to the reversal of
        the coordinates, which leaves the exponents unchanged); needs
        ``refs, nb >= evolve``.  Its error is that of the oldest coordinate.

    Returns
    -------
    LocalFits, or (forward, backward) with ``backward``
    """
    refs = np.asarray(refs, dtype=np.int64)
    K = refs.size
    dl = int(local_dim)
    yl = y[:, y.shape[1] - dl:]
    jac = np.empty((K, dl, dl))
    err = np.empty(K)
    rel = np.empty(K)
    if backward:
        jac_b, err_b, rel_b = np.empty((K, dl, dl)), np.empty(K), np.empty(K)
    used = np.full(K, order, dtype=np.int64)
    degen = np.zeros(K, dtype=bool)
    check = want_cond or cond_max is not None
    # without a refit the condition numbers are only counted: on every k-th reference
    stride = 1 if cond_max is not None else max(1, K // COND_SAMPLE)
    for a in range(0, K, CHUNK):
        r, nbb = refs[a:a + CHUNK], nb[a:a + CHUNK]
        v = yl[nbb] - yl[r][:, None, :]
        z = yl[nbb + evolve] - yl[r + evolve][:, None, :]
        if backward:
            z = np.concatenate([z, yl[nbb - evolve] - yl[r - evolve][:, None, :]], axis=2)
        eps = np.sqrt(np.mean(np.sum(v * v, axis=2), axis=1))
        eps[eps == 0] = 1.0
        u = v / eps[:, None, None]
        sub = (np.arange(0, r.size) if stride == 1 else
               np.arange((-a) % stride, r.size, stride)) if check else None
        coef, cond = _solve(u, z, order, ridge, sub)
        if check:
            degen[a + sub] = cond > COND_MAX
            bad = np.zeros(r.size, dtype=bool)
            bad[sub] = cond > (COND_MAX if cond_max is None else cond_max)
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
        jac[a:a + CHUNK] = np.transpose(coef[:, 1:1 + dl, :dl], (0, 2, 1)) / eps[:, None, None]
        spread = np.sqrt(np.mean(z[:, :, dl - 1] ** 2, axis=1))
        err[a:a + CHUNK] = np.abs(coef[:, 0, dl - 1])
        rel[a:a + CHUNK] = err[a:a + CHUNK] / np.maximum(spread, 1e-300)
        if backward:
            jac_b[a:a + CHUNK] = (np.transpose(coef[:, 1:1 + dl, dl:], (0, 2, 1)) /
                                  eps[:, None, None])
            spread = np.sqrt(np.mean(z[:, :, dl] ** 2, axis=1))
            err_b[a:a + CHUNK] = np.abs(coef[:, 0, dl])
            rel_b[a:a + CHUNK] = err_b[a:a + CHUNK] / np.maximum(spread, 1e-300)
    n_checked = 0 if not check else (K if stride == 1 else len(range(0, K, stride)))
    fwd = LocalFits(jac, err, rel, used, degen, n_checked)
    if backward:
        return fwd, LocalFits(jac_b, err_b, rel_b, used, degen, n_checked)
    return fwd
