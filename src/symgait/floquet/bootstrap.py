"""Residual-bootstrap confidence intervals for Floquet multipliers.

The fitted map is driven by centred residuals resampled with replacement,
started from the observed first stride, and re-estimated; all ``n_boot``
series are estimated at once (vectorised).  Two interval kinds, for the
modulus of each multiplier (decreasing order) and for the largest modulus:

``"bias-corrected"`` (default)
    Kilian's (1998) bootstrap-after-bootstrap with the *analytic* first-order
    correction instead of an inner bootstrap: the data are fitted by the
    first-order corrected estimator ``J_c = J_YW - b(J_Burg)`` (the
    ``correction="first-order"`` VAAH of :mod:`symgait.floquet.estimators`,
    with the correction shrunk until ``J_c`` is stable), resamples are drawn
    from ``J_c``, each resample is re-estimated with the same corrected
    estimator, and the interval is the percentile interval of those
    corrected moduli.  It targets the true multipliers whatever ``method`` is
    (``method`` then only names the point estimate reported beside it).
``"basic"``
    reverse-percentile ``[2 t - q_hi, 2 t - q_lo]`` around ``method``'s own
    estimate, resampled from its own fit.  It under-covers: the O(1/M) bias
    of the AR estimators is carried into the interval at the biased value
    (simulated 90% coverage 0.83 in 1-D at M = 30, lambda = 0.8, and 0.79 for
    the 2-D map (3.15) at M = 30; docs/floquet.md).

Simulated coverage of both is a registered check (``floquet.bootstrap.*``).

Examples
--------
>>> import numpy as np
>>> from symgait.floquet.montecarlo import simulate
>>> x = simulate(0.6, 80, 1, seed=4)[0]
>>> ci = bootstrap_intervals(x, "yw", n_boot=200, seed=1)
>>> lo, hi = ci.max_abs
>>> bool(lo < hi), ci.kind
(True, 'bias-corrected')
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from symgait.errors import (
    InputError,
    require_array,
    require_choice,
    require_int,
    require_range,
    require_seed,
    require_work,
)
from symgait.floquet.estimators import (
    CORRECTIONS,
    METHODS,
    as_series,
    estimate_jacobian,
    estimate_multipliers,
)
from symgait.results import Result

KINDS = ("bias-corrected", "basic")


def resample_series(x: np.ndarray, J: np.ndarray, n_boot: int, rng: np.random.Generator,
                    known_mean: bool = False) -> np.ndarray:
    """``n_boot`` residual-bootstrap series ``(n_boot, M, d)`` of one series ``(M, d)``.

    Parameters
    ----------
    x : array_like, shape (M,) or (M, d)
        One stride record.
    J : array_like, shape (d, d)
        The fitted Jacobian that drives the resamples.
    n_boot : int
        Number of resamples.
    rng : numpy.random.Generator
        Source of the resampling indices.
    known_mean : bool, optional
        The strides are deviations from the fixed point (no mean removed).

    Returns
    -------
    numpy.ndarray
        Shape ``(n_boot, M, d)``.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.array([1.0, 0.4, 0.3, -0.2, 0.1])
    >>> resample_series(x, np.array([[0.5]]), 3, np.random.default_rng(0)).shape
    (3, 5, 1)
    """
    X = as_series(x)
    J = np.asarray(J, dtype=float)
    return resample_batch(X[None], J[None], n_boot, [rng], known_mean)[0]


def resample_batch(X: np.ndarray, J: np.ndarray, n_boot: int, rngs: list[np.random.Generator],
                   known_mean: bool = False) -> np.ndarray:
    """Residual-bootstrap series ``(B, n_boot, M, d)`` of ``B`` series ``(B, M, d)``.

    Series ``b`` is driven by centred residuals of its fit ``J[b]`` drawn with
    ``rngs[b]`` (one generator per series, so a series' resamples do not
    depend on the others in the batch), started from its observed first stride.

    Parameters
    ----------
    X : numpy.ndarray, shape (B, M, d)
        The stride records.
    J : numpy.ndarray, shape (B, d, d)
        The fitted Jacobian of each record.
    n_boot : int
        Resamples per record.
    rngs : list of numpy.random.Generator
        One generator per record (length ``B``).
    known_mean : bool, optional
        The strides are deviations from the fixed point (no mean removed).

    Returns
    -------
    numpy.ndarray
        Shape ``(B, n_boot, M, d)``; the record's mean added back.

    Examples
    --------
    >>> X = np.random.default_rng(0).normal(size=(2, 6, 1))
    >>> rngs = [np.random.default_rng(s) for s in (1, 2)]
    >>> resample_batch(X, np.full((2, 1, 1), 0.5), 4, rngs).shape
    (2, 4, 6, 1)
    """
    B, M, d = X.shape
    mu = np.zeros((B, 1, d)) if known_mean else X.mean(axis=1, keepdims=True)
    Z = X - mu
    JT = np.swapaxes(J, -1, -2)
    E = Z[:, 1:] - np.einsum("bnj,bij->bni", Z[:, :-1], J)
    E = E - E.mean(axis=1, keepdims=True)
    idx = np.stack([g.integers(0, M - 1, size=(n_boot, M - 1)) for g in rngs])
    Eb = E[np.arange(B)[None, :, None], idx.transpose(2, 0, 1)]   # (M-1, B, n_boot, d)
    out = np.empty((M, B, n_boot, d))                               # time-major: contiguous steps
    out[0] = Z[:, None, 0]
    cols = [JT[:, None, j, :] for j in range(d)]                    # row j of J^T, (B, 1, d)
    for k in range(1, M):
        prev, nxt = out[k - 1], out[k]
        np.multiply(prev[..., :1], cols[0], out=nxt)
        for j in range(1, d):
            nxt += prev[..., j:j + 1] * cols[j]
        nxt += Eb[k - 1]
    return out.transpose(1, 2, 0, 3) + mu[:, None]


def corrected_fit(x: np.ndarray, known_mean: bool = False) -> np.ndarray:
    """Stable first-order bias-corrected Jacobian ``J_YW - delta b``, ``(..., d, d)``.

    ``delta = 1`` unless that leaves the spectral radius >= 1; then ``delta``
    is reduced in steps of 0.01 (Kilian 1998) until it is stable (``J_YW``
    when no step is).  Vectorised over leading axes of ``x``.

    Parameters
    ----------
    x : array_like, shape (M,) or (..., M, d)
        Stride record(s) (1-D input means ``d = 1``).
    known_mean : bool, optional
        The strides are deviations from the fixed point (no mean removed).

    Returns
    -------
    numpy.ndarray
        Shape ``(..., d, d)``.

    Examples
    --------
    >>> import numpy as np
    >>> x = 0.5 ** np.arange(12.0) + np.random.default_rng(0).normal(0, 0.1, 12)
    >>> bool(np.max(np.abs(np.linalg.eigvals(corrected_fit(x)))) < 1)
    True
    """
    X = as_series(x)
    Jy = estimate_jacobian(X, "yw", known_mean=known_mean)
    b = Jy - estimate_jacobian(X, "vaah", known_mean=known_mean, correction="first-order")
    deltas = np.linspace(1.0, 0.0, 101)
    cand = Jy[..., None, :, :] - deltas[:, None, None] * b[..., None, :, :]
    stable = np.max(np.abs(np.linalg.eigvals(cand)), axis=-1) < 1       # (..., 101)
    first = np.argmax(stable, axis=-1)
    Jc = np.take_along_axis(cand, first[..., None, None, None], axis=-3)[..., 0, :, :]
    return np.where(stable.any(axis=-1)[..., None, None], Jc, Jy)


#: Most resamples and resampled stride values one call may ask for (bounded work).
MAX_BOOT = 1_000_000
MAX_BOOT_WORK = 5e8
#: Resampled stride values held in memory at once (resamples are drawn in chunks).
CHUNK_VALUES = 4_000_000


def check_boot_work(name: str, n_boot: object, M: int, d: int) -> int:
    """``n_boot`` as an int in [20, 1e6] whose resamples of ``M`` strides are bounded work.

    Parameters
    ----------
    name : str
        The parameter name to report (``"n_boot"``, ``"bootstrap"``).
    n_boot : object
        The number of resamples asked for.
    M, d : int
        Strides and state variables of the record.

    Returns
    -------
    int
        ``n_boot``.

    Examples
    --------
    >>> check_boot_work("n_boot", 200, 50, 2)
    200
    >>> check_boot_work("n_boot", 0, 50, 2)
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: n_boot = 0 is not allowed: must be an integer in [20, 1000000] ...
    """
    n = require_int(name, n_boot, 20, MAX_BOOT,
                    why="fewer than 20 resamples cannot place the interval's quantiles; ask for "
                        "no intervals by leaving it out")
    require_work(name, float(n) * M * d, MAX_BOOT_WORK, "resampled stride values", value=n)
    return n


def interval_batch(X: np.ndarray, method: str, n_boot: int, seeds: list, *, level: float,
                   known_mean: bool, correction: str, kind: str
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Bootstrap intervals of ``B`` series ``(B, M, d)`` at once, series ``b`` seeded ``seeds[b]``.

    Resamples are drawn in chunks of at most :data:`CHUNK_VALUES` stride
    values (the same random streams as one draw).  Returns ``(lo, hi)``, each
    ``(B, d + 1)``: one column per multiplier modulus (decreasing), then the
    largest modulus.

    Parameters
    ----------
    X : numpy.ndarray, shape (B, M, d)
        The stride records.
    method : {"yw", "ls", "burg", "ahn", "vaah"}
        Estimator of the ``basic`` interval (ignored by ``bias-corrected``).
    n_boot : int
        Resamples per record (not validated here: see :func:`check_boot_work`).
    seeds : list
        One seed per record (anything :func:`numpy.random.default_rng` takes).
    level : float
        Nominal coverage, in (0, 1).
    known_mean : bool
        The strides are deviations from the fixed point.
    correction : {"thesis", "first-order", "printed-3.14"}
        Adjustment of ``ahn``/``vaah`` for the ``basic`` interval.
    kind : {"bias-corrected", "basic"}
        Interval construction (module notes).

    Returns
    -------
    lo, hi : numpy.ndarray
        Shape ``(B, d + 1)`` each.

    Examples
    --------
    >>> from symgait.floquet.montecarlo import simulate
    >>> X = simulate(0.6, 40, 3, seed=1)
    >>> lo, hi = interval_batch(X, "yw", 50, [1, 2, 3], level=0.9, known_mean=False,
    ...                         correction="thesis", kind="basic")
    >>> lo.shape, bool(np.all(lo <= hi))
    ((3, 2), True)
    """
    rngs = [np.random.default_rng(s) for s in seeds]
    B, M, d = X.shape
    a = (1 - level) / 2
    if kind == "bias-corrected":
        J = corrected_fit(X, known_mean)
        kw = {"known_mean": known_mean, "correction": "first-order"}
        name = "vaah"
    else:
        kw = {"known_mean": known_mean, "correction": correction}
        J = np.asarray(estimate_jacobian(X, method, **kw))
        name = method
    step = max(1, int(CHUNK_VALUES // (B * M * d)))
    parts = []
    for start in range(0, n_boot, step):
        k = min(step, n_boot - start)
        Xb = resample_batch(X, J, k, rngs, known_mean)
        parts.append(np.abs(estimate_multipliers(Xb.reshape(B * k, M, d), name, **kw))
                     .reshape(B, k, d))
    tb = np.concatenate(parts, axis=1)
    tb = np.concatenate([tb, tb.max(axis=-1, keepdims=True)], axis=-1)
    q_lo, q_hi = np.quantile(tb, [a, 1 - a], axis=1)
    if kind == "bias-corrected":
        return np.maximum(q_lo, 0.0), q_hi
    t = np.abs(estimate_multipliers(X, method, **kw))
    t = np.concatenate([t, t.max(axis=-1, keepdims=True)], axis=-1)
    return np.maximum(2 * t - q_hi, 0.0), 2 * t - q_lo


@dataclass(frozen=True)
class Intervals(Result):
    """Bootstrap intervals of the multiplier moduli, as :func:`bootstrap_intervals` returns them.

    Attributes
    ----------
    level : float
        Nominal coverage.
    n_boot : int
        Resamples.
    kind : str
        ``"bias-corrected"`` or ``"basic"``.
    multipliers_abs : list of [float, float]
        ``[lo, hi]`` of each modulus, by decreasing modulus.
    max_abs : list of float
        ``[lo, hi]`` of the largest modulus.

    Examples
    --------
    >>> import numpy as np
    >>> ci = bootstrap_intervals(np.array([1.0, 0.6, 0.5, 0.2, 0.3, 0.1, 0.2, 0.0]), "yw",
    ...                          n_boot=50)
    >>> sorted(ci.as_dict())
    ['kind', 'level', 'max_abs', 'multipliers_abs', 'n_boot']
    """

    level: float
    n_boot: int
    kind: str
    multipliers_abs: list
    max_abs: list


def bootstrap_intervals(x: np.ndarray, method: str = "vaah", *, n_boot: int = 1000,
                        level: float = 0.95, known_mean: bool = False,
                        correction: str = "thesis", kind: str = "bias-corrected",
                        seed: int | None = 0) -> Intervals:
    """Bootstrap intervals of each multiplier modulus and of the largest one.

    Parameters
    ----------
    x : array_like, shape (M,) or (M, d)
        One stride record (finite).
    method : {"yw", "ls", "burg", "ahn", "vaah"}
        The estimator whose point estimate the ``basic`` interval is built around.
    n_boot : int
        Resamples, in [20, 1e6]; ``n_boot * M * d`` at most 5e8.
    level : float
        Nominal coverage, in (0, 1).
    known_mean : bool
        The strides are deviations from the fixed point.
    correction : {"thesis", "first-order", "printed-3.14"}
        Adjustment of ``ahn``/``vaah`` for the ``basic`` interval.
    kind : {"bias-corrected", "basic"}
        Interval construction, see the module notes.
    seed : int or None
        Seed of the resampling, in [0, 2**32 - 1].

    Returns
    -------
    Intervals
        ``level``, ``n_boot``, ``kind``, ``multipliers_abs`` (``[lo, hi]`` per
        multiplier, decreasing modulus) and ``max_abs`` (``[lo, hi]``).

    Examples
    --------
    >>> from symgait.floquet.montecarlo import simulate
    >>> x = simulate(0.6, 80, 1, seed=4)[0]
    >>> ci = bootstrap_intervals(x, "yw", n_boot=200, seed=1)
    >>> lo, hi = ci.max_abs
    >>> bool(lo < hi), ci.kind
    (True, 'bias-corrected')
    """
    X = require_array("x", x)
    X = X[:, None] if X.ndim == 1 else X
    if X.ndim != 2:
        raise InputError("x", x, "must have shape (M,) or (M, d)")
    require_choice("method", method, METHODS)
    require_choice("kind", kind, KINDS)
    require_choice("correction", correction, CORRECTIONS)
    require_range("level", level, 0.0, 1.0)
    seed = require_seed("seed", seed)
    n = check_boot_work("n_boot", n_boot, *X.shape)
    lo, hi = interval_batch(X[None], method, n, [seed], level=level, known_mean=known_mean,
                            correction=correction, kind=kind)
    lo, hi = lo[0], hi[0]
    return Intervals(float(level), n, kind,
                     [[float(u), float(v)] for u, v in zip(lo[:-1], hi[:-1], strict=True)],
                     [float(lo[-1]), float(hi[-1])])


def coverage(J: float | np.ndarray, M: int, datasets: int, n_boot: int, method: str = "yw", *,
             level: float = 0.90, noise: str = "normal", known_mean: bool = False,
             kind: str = "bias-corrected", seed: int = 0) -> float:
    """Fraction of simulated datasets whose ``max_abs`` interval covers the true largest modulus.

    Datasets are bootstrapped in vectorised batches; dataset ``r`` uses seed
    ``seed * 100003 + r`` as :func:`bootstrap_intervals` would.

    Parameters
    ----------
    J : float or array_like
        The true multiplier or ``(d, d)`` Jacobian (stable).
    M : int
        Strides per simulated dataset.
    datasets : int
        Number of simulated datasets (>= 1).
    n_boot : int
        Resamples per dataset, in [20, 1e6] (total work bounded).
    method : {"yw", "ls", "burg", "ahn", "vaah"}, optional
        Estimator of the ``basic`` interval (default ``"yw"``).
    level : float, optional
        Nominal coverage, in (0, 1) (default 0.90).
    noise : {"normal", "uniform", "lognormal"}, optional
        Noise distribution of the simulation.
    known_mean : bool, optional
        Estimate through the known fixed point.
    kind : {"bias-corrected", "basic"}, optional
        Interval construction.
    seed : int, optional
        Seed of the simulation and the resampling (default 0).

    Returns
    -------
    float
        The fraction of datasets covered, in [0, 1].

    Raises
    ------
    InputError
        If ``datasets``, ``level``, ``kind`` or ``n_boot`` is out of range
        (named as that parameter).

    Examples
    --------
    >>> 0 <= coverage(0.6, 40, 20, 50, seed=1) <= 1
    True
    """
    from symgait.floquet.montecarlo import simulate, true_multipliers

    require_int("datasets", datasets, 1)
    require_range("level", level, 0.0, 1.0)
    require_choice("kind", kind, KINDS)
    check_boot_work("n_boot", n_boot, M, np.shape(np.atleast_2d(J))[0] * datasets)
    truth = float(np.max(np.abs(true_multipliers(J))))
    X = simulate(J, M, datasets, noise=noise, start="stationary", seed=[seed, 1])
    d = X.shape[-1]
    chunk = max(1, int(4e6 // (n_boot * M * d)))
    hits = 0
    for s in range(0, datasets, chunk):
        rows = range(s, min(s + chunk, datasets))
        lo, hi = interval_batch(X[s:s + len(rows)], method, int(n_boot),
                                [seed * 100_003 + r for r in rows], level=level,
                                known_mean=known_mean, correction="thesis", kind=kind)
        hits += int(np.sum((lo[:, -1] <= truth) & (truth <= hi[:, -1])))
    return hits / datasets
