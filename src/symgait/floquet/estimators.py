"""Estimators of the return-map Jacobian and its Floquet multipliers.

Every estimator takes stride data of shape ``(..., M, d)`` (``M`` strides,
``d`` state variables, any leading batch axes such as Monte Carlo
replications) and returns Jacobians of shape ``(..., d, d)``; a 1-D array of
shape ``(M,)`` is read as ``M`` strides of a scalar state.  Everything is
vectorised over the leading axes (no Python loop over replications).

Definitions (``khazenifard2017`` equation labels; ``N = M - 1`` pairs,
``C1 = sum_{i<M} X_{i+1} X_i^T``, ``S_f = sum_{i<M} X_i X_i^T``,
``S_b = sum_{i>1} X_i X_i^T``):

``yule_walker`` (3.1)
    ``J = C1 S_f^{-1}``: least squares through the fixed point.  This is the
    thesis's "Yule-Walker" and the estimator its bias formulas (S12)-(S16)
    are about.  ``denominator="all"`` gives the textbook (biased
    autocovariance) Yule-Walker ``J = C1 (S_f + X_M X_M^T)^{-1}``, which is
    what ``statsmodels.regression.linear_model.yule_walker(method="mle")``
    computes in 1-D.
``least_squares`` (S1)
    regression of ``X_{i+1}`` on ``X_i`` with an intercept (both means
    removed separately), i.e. VAR(1) OLS with a constant.
``burg`` (3.3)
    ``J = C1 ((S_f + S_b)/2)^{-1}``; in 1-D the Burg reflection coefficient
    (forward plus backward prediction error), |J| <= 1 always.  (3.4) as
    printed is dimensionally inconsistent; this is its consistent matrix
    reading (it is not the Nuttall-Strand multichannel Burg).
``ahn_hogan`` (3.7)
    ``lambda_YW + T_M(lambda_Burg)`` with ``T_M`` the adjustment of (3.6).
``vaah`` (3.10)-(3.14)
    the same adjustment applied to each eigenvalue of ``J_YW``, paired with
    the nearest eigenvalue of ``J_Burg``, with the sign of (3.7) (the
    ``+lambda^{2M+1}`` of (3.14) is a sign slip; see the errata).

Unless ``known_mean=True``, the unknown fixed point is estimated by the
sample mean of all strides and subtracted first (``least_squares`` removes
the two regression means instead).

Examples
--------
>>> import numpy as np
>>> from symgait.floquet.estimators import yule_walker, burg
>>> x = np.array([1.0, 0.5, 0.3, 0.1])
>>> float(yule_walker(x, known_mean=True)[0, 0])  # (0.5 + 0.15 + 0.03) / (1 + 0.25 + 0.09)
0.5074626865671642
>>> float(burg(x, known_mean=True)[0, 0])  # 0.68 / (1/2 + 0.25 + 0.09 + 0.01/2)
0.8047337278106509
"""

from __future__ import annotations

import itertools

import numpy as np

from symgait.errors import InputError, require_choice

METHODS = ("yw", "ls", "burg", "ahn", "vaah")
CORRECTIONS = ("thesis", "first-order", "printed-3.14")


def as_series(x: np.ndarray) -> np.ndarray:
    """Stride data as a float array of shape ``(..., M, d)`` (1-D input gets ``d = 1``).

    Parameters
    ----------
    x : array_like
        Shape ``(M,)`` (one state variable) or ``(..., M, d)``.

    Returns
    -------
    numpy.ndarray
        float64, shape ``(..., M, d)`` (a view when possible).

    Raises
    ------
    InputError
        If ``x`` is 0-dimensional (argument ``x``).

    Examples
    --------
    >>> as_series([1.0, 2.0, 3.0]).shape
    (3, 1)
    """
    a = np.asarray(x, dtype=float)
    if a.ndim == 1:
        a = a[:, None]
    if a.ndim < 2:
        raise InputError("x", a.shape, "must have shape (M,) or (..., M, d)")
    return a


def stride_mean(X: np.ndarray) -> np.ndarray:
    """Mean over the stride axis of ``(..., M, d)``, keeping it (einsum: faster than ``mean``).

    Parameters
    ----------
    X : numpy.ndarray, shape (..., M, d)
        Stride data.

    Returns
    -------
    numpy.ndarray
        Shape ``(..., 1, d)``.

    Examples
    --------
    >>> stride_mean(np.arange(6.0).reshape(3, 2)).tolist()
    [[2.0, 3.0]]
    """
    return np.einsum("...md->...d", X)[..., None, :] / X.shape[-2]


def _center(X: np.ndarray, known_mean: bool) -> np.ndarray:
    return X if known_mean else X - stride_mean(X)


def _outer_sum(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """``sum_i A_i B_i^T`` over the stride axis: ``(..., n, d) x (..., n, d) -> (..., d, d)``."""
    return np.swapaxes(A, -1, -2) @ B          # stacked BLAS: ~15x faster than einsum


def _right_divide(C: np.ndarray, S: np.ndarray) -> np.ndarray:
    """``C S^{-1}`` for symmetric ``S`` (stacked)."""
    if S.shape[-1] == 1:
        return C / S
    return np.swapaxes(np.linalg.solve(S, np.swapaxes(C, -1, -2)), -1, -2)


def moments(X: np.ndarray, known_mean: bool = False) -> tuple[np.ndarray, ...]:
    """``C1, S_f, S_b, S_all`` of (centred) stride data ``X`` of shape ``(..., M, d)``.

    Parameters
    ----------
    X : array_like, shape (M,) or (..., M, d)
        Stride data.
    known_mean : bool, optional
        The data are deviations from the fixed point (no mean removed).

    Returns
    -------
    C1, S_f, S_b, S_all : numpy.ndarray
        Shape ``(..., d, d)`` each: ``sum X_{i+1} X_i^T``, ``sum X_i X_i^T``
        over the ``M - 1`` predictors, over the ``M - 1`` successors, and over
        all ``M`` strides.

    Examples
    --------
    >>> C1, Sf, Sb, Sall = moments([1.0, 0.5, 0.25], known_mean=True)
    >>> float(C1[0, 0]), float(Sf[0, 0]), float(Sb[0, 0]), float(Sall[0, 0])
    (0.625, 1.25, 0.3125, 1.3125)
    """
    Z = _center(as_series(X), known_mean)
    C1 = _outer_sum(Z[..., 1:, :], Z[..., :-1, :])
    Sf = _outer_sum(Z[..., :-1, :], Z[..., :-1, :])
    first = Z[..., :1, :]
    last = Z[..., -1:, :]
    Sb = Sf - _outer_sum(first, first) + _outer_sum(last, last)
    return C1, Sf, Sb, Sf + _outer_sum(last, last)


def yule_walker(x: np.ndarray, *, known_mean: bool = False, denominator: str = "pairs"
                ) -> np.ndarray:
    """Yule-Walker estimate (3.1) of the Jacobian, ``(..., d, d)``.

    Parameters
    ----------
    x : array_like, shape (M,) or (..., M, d)
        Stride data.
    known_mean : bool
        Data are already deviations from the fixed point (skip mean removal).
    denominator : {"pairs", "all"}
        ``"pairs"``: (3.1), sum of ``x_i^2`` over the ``M - 1`` predictors;
        ``"all"``: textbook Yule-Walker, sum over all ``M`` strides.

    Returns
    -------
    numpy.ndarray
        The Jacobian estimate, shape ``(..., d, d)``.

    Raises
    ------
    InputError
        If ``denominator`` is neither ``"pairs"`` nor ``"all"``.

    Examples
    --------
    >>> import numpy as np
    >>> round(float(yule_walker([1.0, 0.5, 0.25], known_mean=True)[0, 0]), 12)
    0.5
    """
    C1, Sf, _, Sall = moments(x, known_mean)
    if denominator not in ("pairs", "all"):
        raise InputError("denominator", denominator, "must be 'pairs' or 'all'")
    return _right_divide(C1, Sf if denominator == "pairs" else Sall)


def least_squares(x: np.ndarray, *, known_mean: bool = False) -> np.ndarray:
    """Least squares (S1): regression of ``X_{i+1}`` on ``X_i`` with both means removed.

    With ``known_mean`` the regression goes through the origin and equals
    :func:`yule_walker` (3.1).

    Parameters
    ----------
    x : array_like, shape (M,) or (..., M, d)
        Stride data (one row per stride; leading axes are independent records).
    known_mean : bool, optional
        The data are deviations from the fixed point (no mean removed).

    Returns
    -------
    numpy.ndarray
        The Jacobian estimate, shape ``(..., d, d)``.

    Examples
    --------
    >>> import numpy as np
    >>> x = 2.0 + 0.5 ** np.arange(6)       # noise-free map with fixed point 2
    >>> round(float(least_squares(x)[0, 0]), 12)
    0.5
    """
    X = as_series(x)
    if known_mean:
        return yule_walker(X, known_mean=True)
    P = X[..., :-1, :] - stride_mean(X[..., :-1, :])
    Y = X[..., 1:, :] - stride_mean(X[..., 1:, :])
    return _right_divide(_outer_sum(Y, P), _outer_sum(P, P))


def burg(x: np.ndarray, *, known_mean: bool = False) -> np.ndarray:
    """Burg estimate (3.3), matrix form ``C1 ((S_f + S_b)/2)^{-1}``.

    Parameters
    ----------
    x : array_like, shape (M,) or (..., M, d)
        Stride data (one row per stride; leading axes are independent records).
    known_mean : bool, optional
        The data are deviations from the fixed point (no mean removed).

    Returns
    -------
    numpy.ndarray
        The Jacobian estimate, shape ``(..., d, d)``.

    Examples
    --------
    >>> import numpy as np
    >>> round(float(burg([1.0, -1.0, 1.0, -1.0], known_mean=True)[0, 0]), 12)
    -1.0
    """
    C1, Sf, Sb, _ = moments(x, known_mean)
    return _right_divide(C1, 0.5 * (Sf + Sb))


def thesis_adjustment(lam: np.ndarray, M: int | np.ndarray) -> np.ndarray:
    """The adjustment of (3.6)/(3.7), ``(lam^3 - lam^(2M+1)) / ((M-1)(1-lam^2))``.

    Evaluated as ``lam^3 sum_{k=0}^{M-2} lam^(2k) / (M-1)``, which is the same
    polynomial and stays finite at ``lam = +-1``; works for complex ``lam``.
    It is the thesis's law, not the bias (erratum ``khazenifard2017:3.6``).

    Parameters
    ----------
    lam : array_like
        Multiplier(s) (real or complex).
    M : int or array_like
        Strides per record.

    Returns
    -------
    numpy.ndarray
        The adjustment, broadcast over ``lam`` and ``M``.

    Examples
    --------
    >>> round(float(thesis_adjustment(0.5, 3)), 12)   # (0.125 - 0.5**7) / (2 * 0.75)
    0.078125
    """
    lam = np.asarray(lam)
    M = np.asarray(M)
    lam2 = lam * lam
    # geometric sum without division: (1 - lam2^(M-1)) / (1 - lam2), stable at lam2 = 1
    with np.errstate(invalid="ignore", divide="ignore"):
        geo = np.where(np.abs(1 - lam2) > 1e-8, (1 - lam2 ** (M - 1)) / (1 - lam2), M - 1.0)
    return lam ** 3 * geo / (M - 1)


def first_order_adjustment(lam: np.ndarray, M: int | np.ndarray, known_mean: bool) -> np.ndarray:
    """Minus the first-order bias in ``1/N`` (``N = M - 1``) of the 1-D estimator.

    ``2 lam / N`` through the known fixed point, ``(1 + 3 lam) / N`` with the
    mean removed (derived in :mod:`symgait.floquet.bias`, checked by simulation).

    Parameters
    ----------
    lam : array_like
        Multiplier(s).
    M : int or array_like
        Strides per record.
    known_mean : bool
        Through the known fixed point (else mean removed).

    Returns
    -------
    numpy.ndarray
        The adjustment (minus the bias of (3.1), (3.3) or (S1)).

    Examples
    --------
    >>> float(first_order_adjustment(0.5, 11, True)), float(first_order_adjustment(0.5, 11, False))
    (0.1, 0.25)
    """
    lam = np.asarray(lam)
    N = np.asarray(M) - 1
    return (2 * lam if known_mean else 1 + 3 * lam) / N


def ahn_hogan(x: np.ndarray, *, known_mean: bool = False, correction: str = "thesis"
              ) -> np.ndarray:
    """Ahn-Hogan estimate (3.7): Yule-Walker plus an adjustment evaluated at Burg.

    Parameters
    ----------
    x : array_like, shape (M,) or (..., M, 1)
        Scalar stride data.
    known_mean : bool
        Skip the mean removal.
    correction : {"thesis", "first-order", "printed-3.14"}
        ``"thesis"``: the printed adjustment of (3.7); ``"first-order"``: the
        derived first-order bias (``2 lam / N`` or ``(1 + 3 lam) / N``);
        ``"printed-3.14"``: (3.14)'s ``+ lam^(2M+1)`` sign (an erratum, kept to
        rerun the printed algorithm).

    Returns
    -------
    numpy.ndarray, shape (..., 1, 1)

    Examples
    --------
    >>> import numpy as np
    >>> x = np.random.default_rng(1).standard_normal(40)
    >>> a = ahn_hogan(x, known_mean=True)
    >>> bool(np.isclose(a, yule_walker(x, known_mean=True)
    ...                 + thesis_adjustment(burg(x, known_mean=True), 40)).all())
    True
    """
    X = as_series(x)
    if X.shape[-1] != 1:
        raise InputError("method", "ahn", "needs a single state variable (use vaah for d > 1)")
    M = X.shape[-2]
    yw = yule_walker(X, known_mean=known_mean)
    lb = burg(X, known_mean=known_mean)
    return yw + _adjust(lb, M, known_mean, correction)


def _adjust(lam: np.ndarray, M: int, known_mean: bool, correction: str) -> np.ndarray:
    if correction == "thesis":
        return thesis_adjustment(lam, M)
    if correction == "first-order":
        return first_order_adjustment(lam, M, known_mean)
    if correction == "printed-3.14":
        # (3.14) as printed: + lam^(2M+1) (the erratum); = (3.7)'s term + 2 lam^(2M+1)/(...)
        with np.errstate(invalid="ignore", divide="ignore"):
            return thesis_adjustment(lam, M) + 2 * lam ** (2 * M + 1) / ((M - 1) * (1 - lam * lam))
    raise InputError("correction", correction, "must be one of " + ", ".join(CORRECTIONS))


def eigenvalues(J: np.ndarray) -> np.ndarray:
    """Eigenvalues of stacked Jacobians, sorted by decreasing modulus (ties: by real, imag part).

    Parameters
    ----------
    J : array_like, shape (..., d, d)
        Jacobians.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(..., d)``.

    Examples
    --------
    >>> import numpy as np
    >>> eigenvalues(np.array([[0.2, 0.01], [0.4, 0.85]])).round(4)
    array([0.8561+0.j, 0.1939+0.j])
    """
    w = np.linalg.eigvals(np.asarray(J, dtype=float)).astype(complex)
    return sort_multipliers(w)


def sort_multipliers(w: np.ndarray) -> np.ndarray:
    """Sort the last axis by decreasing modulus, then decreasing real part, then imag part.

    Parameters
    ----------
    w : numpy.ndarray
        Complex multipliers, shape ``(..., d)`` (compared rounded to 12
        decimals, so near-ties sort stably).

    Returns
    -------
    numpy.ndarray
        The same values, sorted along the last axis.

    Examples
    --------
    >>> sort_multipliers(np.array([0.2, -0.9, 0.9 + 0j]))
    array([ 0.9+0.j, -0.9+0.j,  0.2+0.j])
    """
    key = np.lexsort((-np.round(w.imag, 12), -np.round(w.real, 12), -np.round(np.abs(w), 12)),
                     axis=-1)
    return np.take_along_axis(w, key, axis=-1)


def match_to(reference: np.ndarray, other: np.ndarray) -> np.ndarray:
    """Reorder ``other`` (``(..., d)``) so that each entry pairs with the nearest ``reference``.

    Minimises the total distance over all permutations for ``d <= 6``
    (vectorised), else by an optimal assignment per row.

    Parameters
    ----------
    reference : numpy.ndarray
        Shape ``(..., d)``.
    other : numpy.ndarray
        Shape ``(..., d)``, to reorder.

    Returns
    -------
    numpy.ndarray
        ``other`` permuted along the last axis.

    Examples
    --------
    >>> import numpy as np
    >>> match_to(np.array([0.9, 0.1]), np.array([0.15, 0.8])).real
    array([0.8 , 0.15])
    """
    ref = np.asarray(reference)
    oth = np.asarray(other)
    d = ref.shape[-1]
    if d == 1:
        return oth
    if d <= 6:
        perms = np.array(list(itertools.permutations(range(d))))
        cost = np.abs(ref[..., None, :] - oth[..., perms]).sum(axis=-1)  # (..., P)
        best = perms[np.argmin(cost, axis=-1)]
        return np.take_along_axis(oth, best, axis=-1)
    from scipy.optimize import linear_sum_assignment

    flat_r = ref.reshape(-1, d)
    flat_o = oth.reshape(-1, d)
    out = np.empty_like(flat_o)
    for k in range(flat_r.shape[0]):
        cost = np.abs(flat_r[k][:, None] - flat_o[k][None, :])
        _, cols = linear_sum_assignment(cost)
        out[k] = flat_o[k][cols]
    return out.reshape(oth.shape)


def vaah_multipliers(x: np.ndarray, *, known_mean: bool = False, correction: str = "thesis"
                     ) -> np.ndarray:
    """Bias-reduced multipliers of VAAH (3.14), ``(..., d)`` complex, sorted by modulus.

    Each eigenvalue of ``J_YW`` is paired with the nearest eigenvalue of
    ``J_Burg`` and adjusted by the (3.7) term evaluated there.  Because the
    adjustment is a real polynomial, complex-conjugate pairs stay conjugate;
    repeated eigenvalues need no eigenvectors here (see :func:`vaah`).

    Parameters
    ----------
    x : array_like, shape (M,) or (..., M, d)
        Stride data (one row per stride; leading axes are independent records).
    known_mean : bool, optional
        The data are deviations from the fixed point (no mean removed).
    correction : {"thesis", "first-order", "printed-3.14"}, optional
        The adjustment: (3.7) as the thesis uses it, the derived first-order
        bias, or (3.14) as printed (the erratum).

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(..., d)``, by decreasing modulus.

    Raises
    ------
    InputError
        If ``correction`` is not one of :data:`CORRECTIONS`.

    Examples
    --------
    >>> x = np.random.default_rng(2).standard_normal((30, 2))
    >>> vaah_multipliers(x).shape
    (2,)
    """
    X = as_series(x)
    M = X.shape[-2]
    if correction == "first-order":
        return sort_multipliers(np.linalg.eigvals(
            _first_order_matrix(X, known_mean)).astype(complex))
    wy = np.linalg.eigvals(yule_walker(X, known_mean=known_mean)).astype(complex)
    wb = np.linalg.eigvals(burg(X, known_mean=known_mean)).astype(complex)
    wb = match_to(wy, wb)
    return sort_multipliers(wy + _adjust(wb, M, known_mean, correction))


def vaah(x: np.ndarray, *, known_mean: bool = False, correction: str = "thesis") -> np.ndarray:
    """VAAH (3.10)-(3.14): the bias-reduced Jacobian, ``(..., d, d)`` real.

    With ``correction="first-order"`` the per-eigenvalue adjustment is
    replaced by the first-order VAR bias matrix of
    :mod:`symgait.floquet.var_bias` evaluated at ``J_Burg`` (stabilised to
    spectral radius <= 0.99), ``J_BR = J_YW - b(J_Burg)``; in 1-D this is
    ``lambda_YW + 2 lambda_Burg / N`` (known mean) or ``+ (1 + 3 lambda_Burg) / N``.

    ``J_BR = V diag(lam_YW + T(lam_Burg)) V^{-1}`` with ``J_YW = V diag(lam_YW) V^{-1}``.
    When ``J_YW`` has (nearly) repeated eigenvalues, so that ``V`` is
    singular or ill-conditioned (condition number > 1e8, e.g. a Jordan
    block), the eigenvector form is undefined: the adjustments are then
    averaged over each cluster of coinciding eigenvalues and added with the
    cluster's spectral (Riesz) projector, ``J_BR = J_YW + sum_c t_c P_c``,
    which needs no eigenvectors and equals the eigenvector form whenever
    both exist.  In 1-D this is :func:`ahn_hogan`.

    Parameters
    ----------
    x : array_like, shape (M,) or (..., M, d)
        Stride data (one row per stride; leading axes are independent records).
    known_mean : bool, optional
        The data are deviations from the fixed point (no mean removed).
    correction : {"thesis", "first-order", "printed-3.14"}, optional
        The adjustment (see :func:`vaah_multipliers`).

    Returns
    -------
    numpy.ndarray
        The bias-reduced Jacobian, real, shape ``(..., d, d)``.

    Raises
    ------
    InputError
        If ``correction`` is not one of :data:`CORRECTIONS`.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.random.default_rng(2).standard_normal((30, 2))
    >>> J = vaah(x)
    >>> bool(np.allclose(np.sort(np.linalg.eigvals(J)), np.sort(vaah_multipliers(x))))
    True
    """
    X = as_series(x)
    M = X.shape[-2]
    if correction == "first-order":
        return _first_order_matrix(X, known_mean)
    Jy = yule_walker(X, known_mean=known_mean)
    wy, V = np.linalg.eig(Jy)
    wy = wy.astype(complex)
    wb = match_to(wy, np.linalg.eigvals(burg(X, known_mean=known_mean)).astype(complex))
    t = _adjust(wb, M, known_mean, correction)
    with np.errstate(all="ignore"):
        cond = np.linalg.cond(V)
    good = np.isfinite(cond) & (cond <= 1e8)
    out = np.empty_like(Jy)
    if np.any(good):
        Vg = V[good]
        D = (wy[good] + t[good])[..., None, :] * Vg
        out[good] = np.real(_right_divide_general(D, Vg))
    if np.any(~good):
        bad_idx = np.argwhere(~good) if Jy.ndim > 2 else [()]
        for idx in bad_idx:
            idx = tuple(idx)
            out[idx] = cluster_adjust(Jy[idx], wy[idx], t[idx])
    return out


def _first_order_matrix(X: np.ndarray, known_mean: bool) -> np.ndarray:
    """``J_YW`` minus the first-order VAR bias evaluated at (stabilised) ``J_Burg``."""
    from symgait.floquet.var_bias import first_order_bias, shrink_to_stable

    C1, Sf, Sb, _ = moments(X, known_mean)
    Jy = _right_divide(C1, Sf)
    Jb = shrink_to_stable(_right_divide(C1, 0.5 * (Sf + Sb)))
    N = X.shape[-2] - 1
    # residual covariance of the YW fit from the moments: sum e e^T = S_b - J_YW C1^T
    G = (Sb - Jy @ np.swapaxes(C1, -1, -2)) / N
    G = 0.5 * (G + np.swapaxes(G, -1, -2))
    return Jy - first_order_bias(Jb, G, N, known_mean=known_mean)


def _right_divide_general(D: np.ndarray, V: np.ndarray) -> np.ndarray:
    return np.swapaxes(np.linalg.solve(np.swapaxes(V, -1, -2), np.swapaxes(D, -1, -2)), -1, -2)


def cluster_adjust(J: np.ndarray, w: np.ndarray, t: np.ndarray, tol: float = 1e-6
                   ) -> np.ndarray:
    """``J + sum_c mean(t_c) P_c`` with Riesz projectors ``P_c`` of eigenvalue clusters.

    The VAAH adjustment where the eigenvector form is undefined (a Jordan
    block): eigenvalues ``w`` of ``J`` within ``1e3 tol`` of each other form a
    cluster, whose adjustments ``t`` are averaged and added with the
    cluster's spectral projector (a contour integral of the resolvent).

    Parameters
    ----------
    J : numpy.ndarray, shape (d, d)
        The Jacobian (``J_YW``).
    w : numpy.ndarray, shape (d,)
        Its eigenvalues (complex).
    t : numpy.ndarray, shape (d,)
        The adjustment of each eigenvalue (complex).
    tol : float, optional
        Clustering tolerance (eigenvalues within ``1e3 * tol`` times
        ``max(1, max |w|)`` coincide; default 1e-6).

    Returns
    -------
    numpy.ndarray
        The adjusted Jacobian, real, shape ``(d, d)``.

    Examples
    --------
    >>> J = np.array([[0.5, 1.0], [0.0, 0.5]])
    >>> cluster_adjust(J, np.array([0.5, 0.5], complex), np.array([0.1, 0.1], complex)).round(6)
    array([[0.6, 1. ],
           [0. , 0.6]])
    """
    d = J.shape[0]
    scale = max(1.0, float(np.max(np.abs(w))))
    clusters: list[list[int]] = []
    for k in range(d):
        for c in clusters:
            if abs(w[k] - w[c[0]]) <= 1e3 * tol * scale:
                c.append(k)
                break
        else:
            clusters.append([k])
    centres = [np.mean(w[c]) for c in clusters]
    add = np.zeros((d, d), dtype=complex)
    for c, z0 in zip(clusters, centres, strict=True):
        tc = np.mean(t[c])
        others = [abs(z0 - z1) for z1 in centres if z1 is not z0]
        radius = 0.5 * min(others) if others else 0.5 * scale
        nodes = z0 + radius * np.exp(2j * np.pi * (np.arange(64) + 0.5) / 64)
        P = np.zeros((d, d), dtype=complex)
        for z in nodes:
            P += np.linalg.inv(z * np.eye(d) - J) * (z - z0)
        P /= 64
        add += tc * P
    return np.real(J + add)


def estimate_jacobian(x: np.ndarray, method: str = "vaah", *, known_mean: bool = False,
                      correction: str = "thesis") -> np.ndarray:
    """The Jacobian estimate of ``method`` (one of :data:`METHODS`), ``(..., d, d)``.

    Vectorised over leading (replication) axes; no validation beyond the
    method name (:func:`symgait.floquet.estimate` validates a stride record).

    Parameters
    ----------
    x : array_like, shape (M,) or (..., M, d)
        Stride data.
    method : {"yw", "ls", "burg", "ahn", "vaah"}
        The estimator.
    known_mean : bool
        Data are deviations from the fixed point.
    correction : {"thesis", "first-order", "printed-3.14"}
        Adjustment of ``ahn``/``vaah``.

    Returns
    -------
    numpy.ndarray
        The Jacobians, ``(..., d, d)``.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.random.default_rng(3).standard_normal((50, 1))
    >>> bool(np.allclose(estimate_jacobian(x, "vaah"), estimate_jacobian(x, "ahn")))
    True
    """
    if method == "yw":
        return yule_walker(x, known_mean=known_mean)
    if method == "ls":
        return least_squares(x, known_mean=known_mean)
    if method == "burg":
        return burg(x, known_mean=known_mean)
    if method == "ahn":
        return ahn_hogan(x, known_mean=known_mean, correction=correction)
    if method == "vaah":
        return vaah(x, known_mean=known_mean, correction=correction)
    raise InputError("method", method, "must be one of " + ", ".join(METHODS))


def estimate_multipliers(x: np.ndarray, method: str = "vaah", *, known_mean: bool = False,
                         correction: str = "thesis") -> np.ndarray:
    """Floquet multipliers ``(..., d)`` (complex, decreasing modulus) of ``method``.

    Parameters
    ----------
    x : array_like, shape (M,) or (..., M, d)
        Stride data (vectorised over leading axes).
    method : {"yw", "ls", "burg", "ahn", "vaah"}
        The estimator.
    known_mean : bool
        Data are deviations from the fixed point.
    correction : {"thesis", "first-order", "printed-3.14"}
        Adjustment of ``ahn``/``vaah``.

    Returns
    -------
    numpy.ndarray
        Complex multipliers, ``(..., d)``, by decreasing modulus.

    Examples
    --------
    >>> import numpy as np
    >>> from symgait.floquet.montecarlo import simulate
    >>> X = simulate([[0.2, 0.01], [0.4, 0.85]], 100, 2000, seed=0)
    >>> np.abs(estimate_multipliers(X, "yw", known_mean=True)).mean(axis=0).round(2)
    array([0.84, 0.19])
    """
    if method == "vaah":
        return vaah_multipliers(x, known_mean=known_mean, correction=correction)
    return sort_multipliers(np.linalg.eigvals(
        estimate_jacobian(x, method, known_mean=known_mean, correction=correction)
    ).astype(complex))


def minimum_strides(method: str, dimension: int) -> int:
    """Fewest strides ``method`` accepts for ``dimension`` state variables: ``d + 2``.

    ``d + 1`` pairs make the ``d x d`` sums invertible after the mean (or
    the regression intercept) is removed; the same bound is used for every
    method so that results for one file are comparable.

    Parameters
    ----------
    method : {"yw", "ls", "burg", "ahn", "vaah"}
        The estimator.
    dimension : int
        Number of state variables ``d``.

    Returns
    -------
    int
        ``dimension + 2``.

    Raises
    ------
    InputError
        If ``method`` is not one of :data:`METHODS`.

    Examples
    --------
    >>> minimum_strides("vaah", 2)
    4
    """
    require_choice("method", method, METHODS)
    return dimension + 2
