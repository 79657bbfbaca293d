"""Independent referees of the floquet checks: plain simulation statistics and control variates.

The checks compare closed forms with simulation; the helpers here are the
simulation side.  The control variates have a mean that is exactly zero by
construction (the noise of stride ``k + 1`` is independent of stride ``k``),
whatever closed form is being checked, so subtracting them changes no mean
and removes most of the Monte Carlo variance.

Examples
--------
>>> from symgait.floquet.montecarlo import simulate
>>> X = simulate(0.5, 50, 4000, start="stationary", seed=3)
>>> cv = control_variate_1d(X, 0.5)
>>> bool(abs(cv.mean()) < 4 * cv.std() / 4000 ** 0.5)
True
"""

from __future__ import annotations

import numpy as np


def mc_mean(lamb: float, M: int, stat, *, start: str = "stationary", reps: int = 100_000,
        seed: int = 0) -> tuple[float, float]:
    """Mean and standard error of ``stat`` over simulated 1-D series (chunked, seeded).

    Parameters
    ----------
    lamb : float
        The multiplier.
    M : int
        Strides per series.
    stat : callable
        ``(reps, M) -> (reps,)`` statistic of the series.
    start : {"zero", "stationary"}
        Start-up.
    reps : int
        Replications.
    seed : int
        Seed.

    Returns
    -------
    tuple of float
        Mean and its standard error.

    Examples
    --------
    >>> m, se = mc_mean(0.5, 20, lambda x: x[:, 0], reps=20_000, seed=1)
    >>> abs(m) < 4 * se
    True
    """
    from symgait.floquet.montecarlo import chunked_mean, simulate

    def draw(rng, k):
        return stat(simulate(lamb, M, k, start=start, rng=rng)[..., 0])

    m, se = chunked_mean(draw, reps, seed=seed)
    return float(m), float(se)


def control_variate_1d(X: np.ndarray, lamb: float) -> np.ndarray:
    """``U / (N gamma_0)``, ``U = sum x_i delta_{i+1}``: mean exactly zero, ``(reps,)``.

    The leading term of every estimator's error (stationary start), so
    subtracting it leaves the mean unchanged and removes most of the Monte
    Carlo variance.

    Parameters
    ----------
    X : numpy.ndarray, shape (reps, M, 1)
        Series started stationary (deviations from the fixed point).
    lamb : float
        The true multiplier, ``|lamb| < 1``.

    Returns
    -------
    numpy.ndarray
        Shape ``(reps,)``.

    Examples
    --------
    >>> control_variate_1d(np.array([[[1.0], [0.5], [0.25]]]), 0.5).tolist()
    [0.0]
    """
    x = X[..., 0]
    U = (x[:, :-1] * (x[:, 1:] - lamb * x[:, :-1])).sum(axis=1)
    return U * (1 - lamb ** 2) / (x.shape[1] - 1)


def control_variate(X: np.ndarray, J: np.ndarray, G: np.ndarray) -> np.ndarray:
    """Matrix control variate ``(sum Delta_{k+1} X_k^T) Gamma_0^{-1} / N``, ``(reps, d, d)``.

    The d-dimensional analogue of :func:`control_variate_1d`: the leading term
    of ``J_hat - J``.

    Parameters
    ----------
    X : numpy.ndarray, shape (reps, M, d)
        Series (deviations from the fixed point).
    J : numpy.ndarray, shape (d, d)
        The true Jacobian (stable).
    G : numpy.ndarray, shape (d, d)
        The noise covariance.

    Returns
    -------
    numpy.ndarray
        Shape ``(reps, d, d)``.

    Examples
    --------
    >>> X = np.array([[[1.0, 0.0], [0.5, 0.0], [0.25, 0.0]]])
    >>> control_variate(X, 0.5 * np.eye(2), np.eye(2)).shape
    (1, 2, 2)
    """
    from symgait.floquet.montecarlo import times_transpose
    from symgait.floquet.var_bias import stationary_covariance

    P = X[:, :-1]
    D = X[:, 1:] - times_transpose(P, J)
    U = np.swapaxes(D, -1, -2) @ P
    return U @ np.linalg.inv(stationary_covariance(J, G)) / (X.shape[1] - 1)
