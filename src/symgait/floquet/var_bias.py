"""First-order bias of VAR(1) least squares, and the stationary covariance it needs.

For ``X_{k+1} = J X_k + Delta`` with noise covariance ``G`` and stationary
covariance ``Gamma_0`` (the discrete Lyapunov equation
``Gamma_0 = J Gamma_0 J^T + G``), the bias of the least-squares Jacobian
over ``N`` pairs is, to first order in ``1/N`` (Nicholls and Pope 1988,
Pope 1990),

``E(J_hat) - J = -(1/N) G [ (I - J^T)^{-1} + J^T (I - J^T J^T)^{-1}
+ sum_k lambda_k (I - lambda_k J^T)^{-1} ] Gamma_0^{-1}``

with the first term only when the mean is removed.  In 1-D this is
``-(1 + 3 lambda)/N`` and ``-2 lambda/N``, the forms derived symbolically in
:mod:`symgait.floquet.bias` (a check confirms the reduction).

Examples
--------
>>> import numpy as np
>>> b = first_order_bias(np.array([[0.5]]), np.array([[1.0]]), 10, known_mean=True)
>>> round(float(b[0, 0]), 12)
-0.1
"""

from __future__ import annotations

import numpy as np


def stationary_covariance(J: np.ndarray, G: np.ndarray) -> np.ndarray:
    """``Gamma_0`` solving ``J Gamma_0 J^T - Gamma_0 + G = 0`` (python-control's ``dlyap``).

    Parameters
    ----------
    J : array_like, shape (d, d)
        The Jacobian (stable: spectral radius < 1).
    G : array_like, shape (d, d)
        The noise covariance.

    Returns
    -------
    numpy.ndarray
        Shape ``(d, d)``, symmetric.

    Examples
    --------
    >>> round(float(stationary_covariance([[0.5]], [[1.0]])[0, 0]), 12)  # 1 / (1 - 0.25)
    1.333333333333
    """
    import control

    return np.asarray(control.dlyap(np.asarray(J, float), np.asarray(G, float)))


def stationary_covariance_batch(J: np.ndarray, G: np.ndarray) -> np.ndarray:
    """Stacked ``Gamma_0`` by the Kronecker form ``vec(Gamma) = (I - J kron J)^{-1} vec(G)``.

    Above ``d = 6`` the Kronecker system (``d^2 x d^2``) costs ``O(d^6)``: SciPy's
    Bartels-Stewart solver per matrix is then used instead (same equation).

    Parameters
    ----------
    J : array_like, shape (..., d, d)
        Stacked Jacobians (each stable).
    G : array_like, shape (d, d) or (..., d, d)
        Noise covariance(s), broadcast against ``J``.

    Returns
    -------
    numpy.ndarray
        Shape ``(..., d, d)``.

    Examples
    --------
    >>> J = np.array([[[0.5]], [[0.0]]])
    >>> stationary_covariance_batch(J, np.eye(1))[:, 0, 0].round(6).tolist()
    [1.333333, 1.0]
    """
    J = np.asarray(J, float)
    G = np.broadcast_to(np.asarray(G, float), J.shape)
    d = J.shape[-1]
    if d > 6:
        from scipy.linalg import solve_discrete_lyapunov

        flat, Gf = J.reshape(-1, d, d), G.reshape(-1, d, d)
        return np.array([solve_discrete_lyapunov(a, q) for a, q in zip(flat, Gf, strict=True)]
                        ).reshape(J.shape)
    K = np.einsum("...ij,...kl->...ikjl", J, J).reshape(J.shape[:-2] + (d * d, d * d))
    A = np.eye(d * d) - K
    vecG = G.reshape(G.shape[:-2] + (d * d, 1))
    return np.linalg.solve(A, vecG).reshape(J.shape)


def first_order_bias(J: np.ndarray, G: np.ndarray, N: int | np.ndarray, *, known_mean: bool
                     ) -> np.ndarray:
    """The first-order bias matrix ``E(J_hat) - J`` (stacked over leading axes) for ``N`` pairs.

    Nicholls-Pope (module notes); requires a stable ``J`` (all ``|lambda| < 1``).

    Parameters
    ----------
    J : array_like, shape (..., d, d)
        True Jacobian(s).
    G : array_like, shape (d, d) or (..., d, d)
        Noise covariance.
    N : int or array_like
        Stride pairs (``M - 1``).
    known_mean : bool
        Through the known fixed point (else with the mean removed).

    Returns
    -------
    numpy.ndarray
        The bias matrix, ``(..., d, d)``.

    Examples
    --------
    >>> import numpy as np
    >>> float(first_order_bias(np.array([[0.5]]), np.eye(1), 10, known_mean=False)[0, 0])
    -0.25
    """
    J = np.asarray(J, float)
    G = np.broadcast_to(np.asarray(G, float), J.shape)
    d = J.shape[-1]
    eye = np.eye(d)
    Jt = np.swapaxes(J, -1, -2)
    lamk = np.linalg.eigvals(J).astype(complex)
    S = Jt @ np.linalg.inv(eye - Jt @ Jt)
    S = S.astype(complex)
    for q in range(d):
        lq = lamk[..., q][..., None, None]
        S = S + lq * np.linalg.inv(eye - lq * Jt)
    if not known_mean:
        S = S + np.linalg.inv(eye - Jt)
    gamma = stationary_covariance_batch(J, G)
    B = G @ S.real @ np.linalg.inv(gamma)
    return -B / np.asarray(N, float)[..., None, None] if np.ndim(N) else -B / float(N)


def residual_covariance(X: np.ndarray, J: np.ndarray) -> np.ndarray:
    """Residual covariance ``sum e e^T / N`` of stride data ``(..., M, d)`` under ``J``.

    Parameters
    ----------
    X : numpy.ndarray, shape (..., M, d)
        Stride data (deviations from the fixed point).
    J : numpy.ndarray, shape (..., d, d)
        The Jacobian.

    Returns
    -------
    numpy.ndarray
        Shape ``(..., d, d)``, over the ``M - 1`` residuals.

    Examples
    --------
    >>> X = np.array([[1.0], [0.5], [0.25]])
    >>> residual_covariance(X, np.array([[0.5]])).tolist()
    [[0.0]]
    """
    E = X[..., 1:, :] - np.einsum("...nj,...ij->...ni", X[..., :-1, :], J)
    return np.einsum("...ni,...nj->...ij", E, E) / E.shape[-2]


def shrink_to_stable(J: np.ndarray, rho_max: float = 0.99) -> np.ndarray:
    """Scale each stacked ``J`` whose spectral radius exceeds ``rho_max`` down to it.

    Parameters
    ----------
    J : numpy.ndarray, shape (..., d, d)
        Stacked Jacobians.
    rho_max : float, optional
        Largest spectral radius kept (default 0.99).

    Returns
    -------
    numpy.ndarray
        Shape ``(..., d, d)``; matrices within ``rho_max`` are unchanged.

    Examples
    --------
    >>> shrink_to_stable(np.array([[2.0]])).tolist()
    [[0.99]]
    """
    rho = np.max(np.abs(np.linalg.eigvals(J)), axis=-1)
    f = np.where(rho > rho_max, rho_max / np.maximum(rho, 1e-300), 1.0)
    return J * f[..., None, None]
