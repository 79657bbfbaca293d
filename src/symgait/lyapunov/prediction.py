"""Linear autoregressive prediction, the baseline a nonlinear local model must beat.

A series is only called chaotic when its local nonlinear maps predict it
clearly better than the best linear predictor from the same past: a direct
``h``-step least-squares autoregression ``x_{t+h} ~ a_0 + sum_j a_j x_{t-j}``
whose order ``p`` (up to the window the embedding sees) minimises the BIC.
A linear stochastic process (an AR(2) with noise, say) is predicted at
least as well by it, whatever its local maps give.

Examples
--------
>>> rng = np.random.default_rng(0)
>>> e = rng.standard_normal(5000)
>>> x = np.zeros(5000)
>>> for t in range(2, 5000):
...     x[t] = 1.2 * x[t - 1] - 0.5 * x[t - 2] + e[t]
>>> ar = fit_autoregression(x, horizon=1, max_order=10)
>>> ar.order, np.round(ar.coefficients[1:3], 1).tolist()
(2, [1.2, -0.5])
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Autoregression:
    """A direct ``horizon``-step AR predictor.

    Attributes
    ----------
    order : int
    horizon : int
    coefficients : ndarray
        ``a_0`` (intercept), then ``a_1 ... a_p`` for ``x_t ... x_{t-p+1}``.
    """

    order: int
    horizon: int
    coefficients: np.ndarray

    def predict(self, x: np.ndarray, t: np.ndarray) -> np.ndarray:
        """Predictions of ``x[t + horizon]`` from ``x[t], x[t-1], ...`` (``t >= order - 1``).

        Parameters
        ----------
        x : numpy.ndarray
            The 1-D series.
        t : array_like
            Integer indices, ``order - 1 <= t``; ``t + horizon`` need not exist.

        Returns
        -------
        numpy.ndarray
            Shape ``(len(t),)``: the predictions.

        Examples
        --------
        >>> ar = Autoregression(order=1, horizon=1, coefficients=np.array([0.0, 0.5]))
        >>> ar.predict(np.array([2.0, 4.0]), [0, 1]).tolist()
        [1.0, 2.0]
        """
        t = np.asarray(t, dtype=np.int64)
        past = x[t[:, None] - np.arange(self.order)[None, :]]
        return self.coefficients[0] + past @ self.coefficients[1:]


def fit_autoregression(x: np.ndarray, horizon: int, max_order: int,
                       max_rows: int = 50000) -> Autoregression:
    """Least-squares direct AR predictor with the order chosen by BIC (1..``max_order``).

    Parameters
    ----------
    x : ndarray
    horizon : int
        Samples ahead.
    max_order : int
    max_rows : int
        Rows of the regression (an evenly spaced subset of a longer series).

    Returns
    -------
    Autoregression
    """
    x = np.asarray(x, dtype=float)
    n = x.size
    max_order = int(max(1, min(max_order, (n - horizon) // 10)))
    t = np.arange(max_order - 1, n - horizon)
    if t.size > max_rows:
        t = t[np.linspace(0, t.size - 1, max_rows).astype(np.int64)]
    past = x[t[:, None] - np.arange(max_order)[None, :]]
    a = np.column_stack([np.ones(t.size), past])
    target = x[t + horizon]
    # one Cholesky factor of the normal equations gives every nested order's residual:
    # the leading block of L is the factor of the leading block of A^T A
    g = np.einsum("ij,ik->jk", a, a)  # (a BLAS call here contends for threads on a busy host)
    g[np.diag_indices_from(g)] *= 1.0 + 1e-12
    chol = np.linalg.cholesky(g)
    w = np.linalg.solve(chol, np.einsum("ij,i->j", a, target))
    rss_full = float(target @ target)
    csum = np.cumsum(w * w)
    best = None
    for p in range(1, max_order + 1):
        rss = max(rss_full - float(csum[p]), 1e-300 + 1e-15 * rss_full)
        bic = t.size * math.log(rss / t.size) + (p + 1) * math.log(t.size)
        if best is None or bic < best[0]:
            best = (bic, p)
    p = best[1]
    coef = np.linalg.solve(chol[:p + 1, :p + 1].T, w[:p + 1])
    return Autoregression(int(p), int(horizon), coef)
