"""Monte Carlo simulation of noisy return maps and bias studies, vectorised over replications.

The map is ``X_{k+1} = J X_k + Delta_{k+1}`` (2.8); ``Delta`` has zero mean,
covariance ``cov`` and independent standardised components drawn from

``normal``
    standard normal;
``uniform``
    uniform on ``[-sqrt(3), sqrt(3)]``;
``lognormal``
    ``(exp(g) - e^{1/2}) / sqrt((e - 1) e)`` with ``g`` standard normal: a
    lognormal of shape 1 shifted to zero mean and scaled to unit variance
    (the thesis does not give the shape; skewness 6.2).

``start="zero"`` starts at ``X_1 = Delta_1`` (the thesis's appendix,
(S9)); ``start="stationary"`` starts in the stationary law: drawn exactly
from ``N(0, Gamma_0)`` (``Gamma_0 = J Gamma_0 J^T + cov``) for normal noise,
after a burn-in long enough that ``rho(J)^burn < 1e-12`` for the others.
All the estimators are invariant to the scale of the data, so the noise
level does not change any bias.

Examples
--------
>>> X = simulate(0.5, 20, 3, seed=1)
>>> X.shape
(3, 20, 1)
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from symgait.errors import InputError, require_choice

NOISES = ("normal", "uniform", "lognormal")
STARTS = ("zero", "stationary")


def as_jacobian(J: float | Sequence) -> np.ndarray:
    """A scalar multiplier or a square matrix as a ``(d, d)`` float array.

    Parameters
    ----------
    J : float or array_like
        A multiplier or a ``(d, d)`` matrix.

    Returns
    -------
    numpy.ndarray
        float64, shape ``(d, d)`` (``(1, 1)`` for a scalar).

    Raises
    ------
    InputError
        If ``J`` is not square or not finite (argument ``jacobian``).

    Examples
    --------
    >>> as_jacobian(0.5).tolist()
    [[0.5]]
    >>> as_jacobian([1.0, 2.0])
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: jacobian = [1.0, 2.0] is not allowed: must be a number or ...
    """
    a = np.atleast_2d(np.asarray(J, dtype=float))
    if a.ndim != 2 or a.shape[0] != a.shape[1]:
        raise InputError("jacobian", J, "must be a number or a square matrix")
    if not np.all(np.isfinite(a)):
        raise InputError("jacobian", J, "must be finite")
    return a


def standard_noise(kind: str, shape: tuple[int, ...], rng: np.random.Generator) -> np.ndarray:
    """Independent zero-mean, unit-variance draws of the given kind.

    Parameters
    ----------
    kind : {"normal", "uniform", "lognormal"}
        Distribution (uniform on +-sqrt(3); a centred, scaled exp of a normal).
    shape : tuple of int
        Shape of the draws.
    rng : numpy.random.Generator
        Source of the random numbers.

    Returns
    -------
    numpy.ndarray
        float64 draws of shape ``shape``.

    Raises
    ------
    InputError
        If ``kind`` is not one of :data:`NOISES` (argument ``noise``).

    Examples
    --------
    >>> import numpy as np
    >>> z = standard_noise("lognormal", (200000,), np.random.default_rng(0))
    >>> round(float(z.mean()), 2), round(float(z.var()), 1)
    (0.0, 1.0)
    """
    require_choice("noise", kind, NOISES)
    if kind == "normal":
        return rng.standard_normal(shape)
    if kind == "uniform":
        return rng.uniform(-math.sqrt(3.0), math.sqrt(3.0), shape)
    g = rng.standard_normal(shape)
    return (np.exp(g) - math.exp(0.5)) / math.sqrt((math.e - 1.0) * math.e)


def simulate(J: float | Sequence, M: int, reps: int, *, noise: str = "normal",
             cov: float | Sequence | None = None, start: str = "zero",
             seed: int | Sequence[int] | None = None,
             rng: np.random.Generator | None = None) -> np.ndarray:
    """Simulate ``reps`` independent stride series of length ``M``: ``(reps, M, d)``.

    Parameters
    ----------
    J : float or (d, d) array
        Multiplier or Jacobian of the linearised return map.
    M : int
        Strides per series.
    reps : int
        Replications.
    noise : {"normal", "uniform", "lognormal"}
        Noise distribution.
    cov : float or (d, d) array, optional
        Noise covariance (default identity).
    start : {"zero", "stationary"}
        Start-up, see the module notes.
    seed, rng
        Seed (or generator) for reproducibility.

    Returns
    -------
    numpy.ndarray
        The deviations from the fixed point, ``(reps, M, d)``.

    Examples
    --------
    >>> simulate([[0.5, 0.1], [0.0, 0.3]], 20, 4, start="stationary", seed=1).shape
    (4, 20, 2)
    """
    Jm = as_jacobian(J)
    d = Jm.shape[0]
    if int(M) != M or M < 2:
        raise InputError("M", M, "must be an integer >= 2")
    if int(reps) != reps or reps < 1:
        raise InputError("reps", reps, "must be an integer >= 1")
    require_choice("start", start, STARTS)
    C = np.eye(d) if cov is None else np.atleast_2d(np.asarray(cov, dtype=float))
    if C.shape == (1, 1) and d > 1:
        C = C[0, 0] * np.eye(d)
    try:
        L = np.linalg.cholesky(C)
    except np.linalg.LinAlgError:
        raise InputError("cov", cov, "must be a symmetric positive definite matrix") from None
    rng = rng if rng is not None else np.random.default_rng(seed)
    exact = start == "stationary" and noise == "normal"
    burn = 0
    if start == "stationary":
        rho = float(np.max(np.abs(np.linalg.eigvals(Jm))))
        if rho >= 1:
            raise InputError("start", start, "needs a stable map (all |multipliers| < 1)")
        if not exact:
            burn = min(5000, int(math.ceil(math.log(1e-12) / math.log(max(rho, 1e-3)))))
    Z = standard_noise(noise, (reps, M + burn, d), rng)
    first = None
    if exact:
        # Gaussian VAR(1): the stationary law is N(0, Gamma_0), drawn exactly (no burn-in)
        from symgait.floquet.var_bias import stationary_covariance_batch

        first = times_transpose(Z[:, 0], np.linalg.cholesky(stationary_covariance_batch(Jm, C)))
    Z = scale_noise(Z, L)
    if first is not None:
        Z[:, 0] = first
    return recursion(Jm, Z)[:, burn:]


def times_transpose(X: np.ndarray, A: np.ndarray) -> np.ndarray:
    """``X @ A.T`` for stacked rows ``X`` (``(..., d)``) and one small ``A`` (``(d, d)``).

    By ``einsum``: a BLAS product of a tall, two-column matrix is up to 50x
    slower when its threads compete for busy cores.

    Parameters
    ----------
    X : numpy.ndarray, shape (..., d)
        Stacked rows.
    A : numpy.ndarray, shape (d, d)
        The matrix.

    Returns
    -------
    numpy.ndarray
        Shape ``(..., d)``.

    Examples
    --------
    >>> times_transpose(np.ones((3, 2)), np.array([[1.0, 2.0], [0.0, 1.0]])).tolist()
    [[3.0, 1.0], [3.0, 1.0], [3.0, 1.0]]
    """
    return np.einsum("...j,ij->...i", X, A)


def scale_noise(Z: np.ndarray, L: np.ndarray) -> np.ndarray:
    """``Z @ L.T`` for standardised draws ``Z`` (in place and elementwise for diagonal ``L``).

    Parameters
    ----------
    Z : numpy.ndarray, shape (..., d)
        Standardised draws (modified in place when ``L`` is diagonal).
    L : numpy.ndarray, shape (d, d)
        A square root of the covariance (e.g. its Cholesky factor).

    Returns
    -------
    numpy.ndarray
        Shape ``(..., d)`` (``Z`` itself for diagonal ``L``).

    Examples
    --------
    >>> scale_noise(np.ones((2, 2)), np.diag([2.0, 3.0])).tolist()
    [[2.0, 3.0], [2.0, 3.0]]
    """
    if np.count_nonzero(L - np.diag(np.diag(L))) == 0:
        Z *= np.diag(L)
        return Z
    return times_transpose(Z, L)


def recursion(J: np.ndarray, Z: np.ndarray) -> np.ndarray:
    """``X_1 = Z_1``, ``X_{k+1} = J X_k + Z_{k+1}`` along axis 1 of ``(reps, T, d)``.

    Parameters
    ----------
    J : numpy.ndarray, shape (d, d)
        The Jacobian.
    Z : numpy.ndarray, shape (reps, T, d)
        The noise of every step (``Z_1`` is the start).

    Returns
    -------
    numpy.ndarray
        Shape ``(reps, T, d)``.

    Examples
    --------
    >>> recursion(np.array([[0.5]]), np.array([[[1.0], [0.0], [0.0]]]))[0, :, 0].tolist()
    [1.0, 0.5, 0.25]
    """
    if J.shape[0] == 1:
        from scipy.signal import lfilter

        return lfilter([1.0], [1.0, -J[0, 0]], Z[..., 0], axis=1)[..., None]
    Zt = np.ascontiguousarray(Z.transpose(1, 0, 2))     # time-major: contiguous steps
    X = np.empty_like(Zt)
    X[0] = Zt[0]
    d = J.shape[0]
    for k in range(1, Zt.shape[0]):
        prev, nxt = X[k - 1], X[k]
        np.multiply(prev[:, :1], J[:, 0], out=nxt)
        for j in range(1, d):
            nxt += prev[:, j:j + 1] * J[:, j]
        nxt += Zt[k]
    return np.ascontiguousarray(X.transpose(1, 0, 2))


def chunked_mean(stat, reps: int, chunk: int = 20_000, seed: int = 0) -> tuple[np.ndarray,
                                                                                  np.ndarray]:
    """Mean and standard error of ``stat(rng, n)`` (returns ``(n, ...)``) over ``reps`` draws.

    Draws are made in chunks so that 1e5-1e6 replications of long series fit in memory.

    Parameters
    ----------
    stat : callable
        ``stat(rng, n)`` returns ``n`` replications, shape ``(n, ...)``.
    reps : int
        Total replications (>= 1).
    chunk : int, optional
        Replications per call (default 20000).
    seed : int, optional
        Seed; chunk ``p`` uses ``default_rng([seed, p])`` (default 0).

    Returns
    -------
    mean, se : numpy.ndarray
        Shape ``(...)``: the mean and its standard error.

    Examples
    --------
    >>> m, se = chunked_mean(lambda rng, k: rng.standard_normal((k, 2)), 50_000, seed=1)
    >>> bool(np.all(np.abs(m) < 4 * se))
    True
    """
    s1 = s2 = None
    done = 0
    part = 0
    while done < reps:
        k = min(chunk, reps - done)
        v = np.asarray(stat(np.random.default_rng([seed, part]), k), dtype=float)
        a, b = v.sum(axis=0), (v * v).sum(axis=0)
        s1 = a if s1 is None else s1 + a
        s2 = b if s2 is None else s2 + b
        done += k
        part += 1
    mean = s1 / reps
    var = (s2 - reps * mean * mean) / max(reps - 1, 1)
    return mean, np.sqrt(np.maximum(var, 0.0) / reps)


def true_multipliers(J: float | Sequence) -> np.ndarray:
    """Eigenvalues of ``J`` sorted by decreasing modulus.

    Parameters
    ----------
    J : float or array_like
        A multiplier or a ``(d, d)`` Jacobian.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(d,)``.

    Raises
    ------
    InputError
        If ``J`` is not a finite square matrix (argument ``jacobian``).

    Examples
    --------
    >>> true_multipliers([[0.2, 0.0], [0.0, -0.7]])
    array([-0.7+0.j,  0.2+0.j])
    """
    from symgait.floquet.estimators import eigenvalues

    return eigenvalues(as_jacobian(J))


def summary_estimates(W: np.ndarray, d: int) -> np.ndarray:
    """What the tables average: the real multiplier in 1-D, the moduli (decreasing) for d > 1.

    Parameters
    ----------
    W : numpy.ndarray, shape (..., d)
        Complex multipliers, by decreasing modulus.
    d : int
        Dimension of the map.

    Returns
    -------
    numpy.ndarray
        float, shape ``(..., d)``: the real part of the multiplier (``d = 1``)
        or the moduli.

    Examples
    --------
    >>> summary_estimates(np.array([[0.5 + 0j]]), 1).tolist()
    [[0.5]]
    >>> summary_estimates(np.array([[-0.6 + 0.8j, -0.6 - 0.8j]]), 2).tolist()
    [[1.0, 1.0]]
    """
    return W[..., 0].real[..., None] if d == 1 else np.abs(W)


@dataclass(frozen=True)
class Cell:
    """One cell of a bias study: method, strides, multiplier index and statistics."""

    method: str
    M: int
    k: int
    true: float
    mean: float
    sd: float
    reps: int

    @property
    def bias(self) -> float:
        """Mean estimate minus the true value."""
        return self.mean - self.true

    @property
    def se(self) -> float:
        """Standard error of the mean bias."""
        return self.sd / math.sqrt(self.reps)

    @property
    def rmse(self) -> float:
        """Root mean square error."""
        return math.sqrt(self.bias ** 2 + self.sd ** 2 * (self.reps - 1) / self.reps)


def cell_seed(seed: int, *keys: int) -> list[int]:
    """Entropy for one cell, independent of the order cells are computed in.

    Parameters
    ----------
    seed : int
        The study's seed.
    *keys : int
        What identifies the cell (table, noise, M, ...).

    Returns
    -------
    list of int
        Entropy for :func:`numpy.random.default_rng`.

    Examples
    --------
    >>> cell_seed(2017, 4, 0, 50)
    [2017, 4, 0, 50]
    """
    return [int(seed), *[int(k) for k in keys]]


def bias_study(J: float | Sequence, Ms: Iterable[int], reps: int, methods: Sequence[str], *,
               noise: str = "normal", cov: float | Sequence | None = None,
               known_mean: bool = True, start: str = "zero", correction: str = "thesis",
               seed: int = 0, key: int = 0, progress: bool = False,
               samples: dict | None = None) -> list[Cell]:
    """Bias, spread and RMSE of each method's multipliers against ``M``.

    One set of ``reps`` series per ``M`` is shared by all methods (as in the
    thesis, which reused its series for Ahn's method).  ``key`` separates
    the random streams of different studies with the same ``seed``.  With
    ``samples`` (a dict), the per-replication summaries ``(reps, d)`` are kept
    in it under ``(method, M)`` (for paired comparisons of methods).

    Parameters
    ----------
    J : float or array_like
        The true multiplier or ``(d, d)`` Jacobian.
    Ms : iterable of int
        Strides per series, each >= 2.
    reps : int
        Replications per ``M``.
    methods : sequence of str
        Estimators (keys of :data:`symgait.floquet.estimators.METHODS`).
    noise : {"normal", "uniform", "lognormal"}, optional
        Noise distribution.
    cov : float or array_like, optional
        Noise covariance (default identity).
    known_mean : bool, optional
        Estimate through the known fixed point (default True).
    start : {"zero", "stationary"}, optional
        Start of each series (default ``"zero"``, the thesis's).
    correction : {"thesis", "first-order", "printed-3.14"}, optional
        Adjustment of ``ahn``/``vaah``.
    seed, key : int, optional
        Seed, and the key separating studies sharing a seed (default 0, 0).
    progress : bool, optional
        tqdm progress bar on stderr.
    samples : dict, optional
        Receives the per-replication summaries (see above).

    Returns
    -------
    list of Cell
        One per ``M``, method and multiplier (decreasing modulus).

    Raises
    ------
    InputError
        For an invalid ``J``, ``M``, ``noise``, ``start``, method or correction.

    Examples
    --------
    >>> cells = bias_study(0.5, [50], 4000, ["yw"], seed=1)
    >>> c = cells[0]
    >>> abs(c.bias - (-2 * 0.5 / 49)) < 4 * c.se     # first-order bias -2 lambda / N
    True
    """
    from tqdm.auto import tqdm

    from symgait.floquet.estimators import estimate_multipliers

    Jm = as_jacobian(J)
    d = Jm.shape[0]
    truth = summary_estimates(true_multipliers(Jm), d)
    out: list[Cell] = []
    Ms = list(Ms)
    for M in tqdm(Ms, desc="Monte Carlo", unit="M", disable=not progress):
        X = simulate(Jm, M, reps, noise=noise, cov=cov, start=start,
                     rng=np.random.default_rng(cell_seed(seed, key, NOISES.index(noise), M)))
        for method in methods:
            W = estimate_multipliers(X, method, known_mean=known_mean, correction=correction)
            E = summary_estimates(W, d)
            if samples is not None:
                samples[(method, int(M))] = E
            mean = E.mean(axis=0)
            sd = E.std(axis=0, ddof=1) if reps > 1 else np.zeros(d)
            for k in range(E.shape[-1]):
                out.append(Cell(method, int(M), k, float(truth[k]), float(mean[k]),
                                float(sd[k]), int(reps)))
    return out
