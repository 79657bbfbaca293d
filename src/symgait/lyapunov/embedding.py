"""Delay embedding chosen from the data: lag, Theiler window and embedding dimension.

The rules (each value can also be set by hand; the reason is returned):

* **lag** ``T_lag``: the first minimum of the average mutual information
  (AMI, equiprobable bins) that stands above the estimator's noise floor
  (twice the bias ``(B - 1)^2 / 2N`` of ``B`` bins); without one, the
  autocorrelation's ``1/e`` time.  Either is capped by a quarter of the
  series' mean pseudo-period (the mean spacing of its turning points, with a
  hysteresis of 0.2 standard deviations, is half a period): a series that
  turns every one or two samples (a map) gets lag 1, whatever the slow
  components of its AMI (Holmes' map dwells in one of two lobes, so its AMI
  never has a minimum and its autocorrelation time is ~160 samples).
* **Theiler window**: the autocorrelation's ``1/e`` time (Theiler 1986):
  neighbours closer in time are excluded.
* **dimension** ``d_E``: false nearest neighbours (Kennel, Brown and
  Abarbanel 1992; ``R_tol = 10``, ``A_tol = 2``): the smallest dimension
  whose fraction of false neighbours is at most 1 % with 95 % confidence
  (the fraction plus twice its binomial standard error over the 1000
  reference vectors: about 0.5 % measured).  If no dimension up to
  ``max_dim`` gets there, the series is not unfolded by any low-dimensional
  embedding (``unfolded = False``: noise-dominated or high-dimensional).

Examples
--------
>>> from symgait.lyapunov.systems import SYSTEMS
>>> e = choose_embedding(SYSTEMS["henon"].series(3000))
>>> e.dim, e.lag, e.unfolded
(2, 1, True)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from symgait.errors import InputError
from symgait.lyapunov.localmaps import WORKERS
from symgait.results import Result

FNN_THRESHOLD = 0.01
"""Largest fraction of false nearest neighbours of an unfolded embedding."""
FNN_RTOL, FNN_ATOL = 10.0, 2.0
"""Kennel et al.'s distance-ratio and attractor-size criteria."""


def delay_embed(x: np.ndarray, dim: int, lag: int) -> np.ndarray:
    """Delay vectors (5.1): row ``i`` is ``(x_i, x_{i+lag}, ..., x_{i+(dim-1) lag})``.

    Parameters
    ----------
    x : array_like
        The series.
    dim, lag : int
        Embedding dimension and delay (samples).

    Returns
    -------
    ndarray, shape (n - (dim - 1) lag, dim)

    Examples
    --------
    >>> delay_embed(np.arange(6.0), 2, 2).tolist()
    [[0.0, 2.0], [1.0, 3.0], [2.0, 4.0], [3.0, 5.0]]
    """
    x = np.asarray(x, dtype=float)
    n = x.shape[0] - (dim - 1) * lag
    if n <= 0:
        raise InputError("lag", lag, f"leaves no delay vector of dimension {dim} from "
                         f"{x.shape[0]} samples; must be < {x.shape[0] / max(dim - 1, 1):g}")
    return np.lib.stride_tricks.sliding_window_view(x, (dim - 1) * lag + 1)[:, ::lag]


def mutual_information(x: np.ndarray, max_lag: int, bins: int | None = None
                       ) -> tuple[np.ndarray, float]:
    """Average mutual information ``I(x_t; x_{t+T})`` (nats) for ``T = 0..max_lag``.

    Equiprobable (rank) bins, ``B = clip(sqrt(n / 20), 4, 32)`` unless given.

    Parameters
    ----------
    x : array_like
        1-D series of ``n`` samples (finite; not validated here).
    max_lag : int
        Largest lag, in samples (``0 <= max_lag < n``).
    bins : int, optional
        Number of bins ``B`` per axis (default from ``n`` as above).

    Returns
    -------
    ami : numpy.ndarray
        Shape ``(max_lag + 1,)``: the mutual information [nats] at each lag.
    bias : float
        The estimator's bias at independence, ``(B - 1)^2 / (2 n)``.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> ami, bias = mutual_information(rng.standard_normal(4000), 3)
    >>> bool(ami[0] > 2.0 and np.all(ami[1:] < 3 * bias))
    True
    """
    x = np.asarray(x, dtype=float)
    n = x.size
    b = bins or int(np.clip(math.sqrt(n / 20.0), 4, 32))
    rank = np.empty(n, dtype=np.int64)
    rank[np.argsort(x, kind="stable")] = np.arange(n)
    cell = rank * b // n
    out = np.empty(max_lag + 1)
    for t in range(max_lag + 1):
        a, c = cell[:n - t], cell[t:]
        joint = np.bincount(a * b + c, minlength=b * b).reshape(b, b) / a.size
        pa, pc = joint.sum(1), joint.sum(0)
        nz = joint > 0
        out[t] = float(np.sum(joint[nz] * np.log(joint[nz] / np.outer(pa, pc)[nz])))
    return out, (b - 1) ** 2 / (2.0 * n)


def autocorrelation(x: np.ndarray, max_lag: int) -> np.ndarray:
    """Autocorrelation function for lags ``0..max_lag`` (FFT).

    Examples
    --------
    >>> np.round(autocorrelation(np.cos(np.arange(400) * np.pi / 2), 2), 2).tolist()
    [1.0, 0.0, -1.0]

    Parameters
    ----------
    x : array_like
        1-D series (the mean is removed; a constant series gives NaN).
    max_lag : int
        Largest lag, in samples.

    Returns
    -------
    numpy.ndarray
        Shape ``(min(max_lag, 2 n - 1) + 1,)``: the biased autocorrelation,
        1 at lag 0.
    """
    x = np.asarray(x, dtype=float) - float(np.mean(x))
    n = x.size
    f = np.fft.rfft(x, 2 * n)
    a = np.fft.irfft(f * np.conj(f))[:max_lag + 1]
    return a / a[0]


def turning_point_spacing(x: np.ndarray, hysteresis: float = 0.2) -> float:
    """Mean samples between alternating extrema that differ by ``hysteresis`` std or more.

    Half the mean pseudo-period of an oscillating series.

    Parameters
    ----------
    x : array_like
        1-D series.
    hysteresis : float, optional
        Minimum swing between a maximum and the next minimum, in standard
        deviations of ``x`` (default 0.2).

    Returns
    -------
    float
        Mean spacing in samples; ``inf`` if the series turns fewer than three times.

    Examples
    --------
    >>> round(turning_point_spacing(np.sin(np.arange(1000) * 2 * np.pi / 40)))
    20
    """
    x = np.asarray(x, dtype=float)
    h = hysteresis * float(np.std(x))
    d = np.diff(x)
    cand = np.flatnonzero(np.sign(d[1:]) != np.sign(d[:-1])) + 1  # raw local extrema
    ext = []
    lo_i = hi_i = 0
    lo, hi = x[0], x[0]
    state = 0  # +1 rising (tracking a max), -1 falling, 0 unknown
    for i in cand.tolist():
        v = x[i]
        if state >= 0 and v > hi:
            hi, hi_i = v, i
        if state <= 0 and v < lo:
            lo, lo_i = v, i
        if state >= 0 and v < hi - h:
            ext.append(hi_i)
            state, lo, lo_i = -1, v, i
        elif state <= 0 and v > lo + h:
            ext.append(lo_i)
            state, hi, hi_i = 1, v, i
    if len(ext) < 3:
        return math.inf
    return float(np.mean(np.diff(ext)))


def false_nearest_neighbours(x: np.ndarray, lag: int, max_dim: int = 10, theiler: int = 0,
                             n_refs: int = 1000, seed: int = 0, stop: float | None = None
                             ) -> np.ndarray:
    """Fraction of false nearest neighbours for ``d = 1..max_dim`` (Kennel et al. 1992).

    A neighbour (temporal neighbours within ``theiler`` excluded) of a
    ``d``-dimensional delay vector is false if the ``(d+1)``-th coordinate
    separates them by more than ``R_tol = 10`` times their distance, or by
    more than ``A_tol = 2`` standard deviations of the series.

    Parameters
    ----------
    x : array_like
        1-D series.
    lag : int
        Embedding delay, in samples (>= 1).
    max_dim : int, optional
        Largest dimension scanned (default 10).
    theiler : int, optional
        Theiler window: neighbours closer than this in time are skipped (default 0).
    n_refs : int, optional
        Number of random reference vectors (default 1000).
    seed : int, optional
        Seed of the reference choice (default 0).
    stop : float, optional
        End the scan at the first dimension whose fraction is at or below it.

    Returns
    -------
    numpy.ndarray
        Shape ``(max_dim,)``: the fraction at ``d = 1, 2, ...``; NaN where not
        scanned (after ``stop``, or fewer than 10 delay vectors).

    Examples
    --------
    >>> from symgait.lyapunov.systems import SYSTEMS
    >>> f = false_nearest_neighbours(SYSTEMS["henon"].series(3000), 1, 3)
    >>> bool(f[0] > 0.5 and f[1] < 0.01)
    True
    """
    from scipy.spatial import cKDTree

    x = np.asarray(x, dtype=float)
    ra = float(np.std(x))
    out = np.full(max_dim, np.nan)
    rng = np.random.default_rng(seed)
    for d in range(1, max_dim + 1):
        n = x.size - d * lag
        if n < 10:
            break
        y = delay_embed(x, d, lag)[:n]
        tree = cKDTree(y)
        refs = np.sort(rng.choice(n, min(n_refs, n), replace=False))
        j, dist = nearest_outside(tree, y, refs, theiler, n)
        ok = dist > 0
        i, j, r = refs[ok], j[ok], dist[ok]
        sep = np.abs(x[i + d * lag] - x[j + d * lag])
        false = (sep > FNN_RTOL * r) | (np.hypot(r, sep) > FNN_ATOL * ra)
        out[d - 1] = float(np.mean(false)) if false.size else 1.0
        if stop is not None and out[d - 1] <= stop:
            break
    return out


def fnn_stop(n_refs: int, threshold: float = FNN_THRESHOLD) -> float:
    """Largest measured false-neighbour fraction whose 95 % upper bound is ``threshold``.

    Solves ``p + 2 sqrt(p (1 - p) / n_refs) = threshold`` for ``p``.

    Examples
    --------
    >>> round(fnn_stop(1000), 4)
    0.0054

    Parameters
    ----------
    n_refs : int
        Number of reference vectors (>= 1).
    threshold : float, optional
        Upper bound sought (default ``FNN_THRESHOLD``), in (0, 1).

    Returns
    -------
    float
        The fraction ``p`` (bisection, 60 halvings).
    """
    lo, hi = 0.0, threshold
    for _ in range(60):
        p = 0.5 * (lo + hi)
        lo, hi = (p, hi) if p + 2.0 * math.sqrt(p * (1 - p) / n_refs) < threshold else (lo, p)
    return lo


def nearest_outside(tree, y: np.ndarray, refs: np.ndarray, theiler: int, limit: int,
                    k: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Nearest neighbour of ``y[refs]`` among ``y[:limit]`` with ``|j - i| > theiler``.

    Queries 8 candidates first and re-queries the few references whose
    candidates were all temporal neighbours with enough candidates.

    Parameters
    ----------
    tree : scipy.spatial.cKDTree
        Tree built on ``y`` (or on a prefix of it holding ``y[:limit]``).
    y : numpy.ndarray
        Points, shape ``(m, d)``.
    refs : numpy.ndarray
        Integer indices of the reference points into ``y``.
    theiler : int
        Temporal exclusion window, in samples (>= 0).
    limit : int
        Only ``j < limit`` are candidates.
    k : int, optional
        Extra candidates asked for per query (default 1).

    Returns
    -------
    j : numpy.ndarray
        Shape ``(len(refs),)``, int: index of the nearest allowed neighbour
        (0 where none).
    dist : numpy.ndarray
        Shape ``(len(refs),)``: its distance; ``inf`` where none exists.

    Examples
    --------
    >>> from scipy.spatial import cKDTree
    >>> y = np.arange(6.0).reshape(-1, 1)
    >>> nearest_outside(cKDTree(y), y, np.array([0, 5]), 1, 6)
    (array([2, 3]), array([2., 2.]))
    """
    kq = min(limit, 8 + k)
    best_j = np.zeros(refs.size, dtype=np.int64)
    best_d = np.full(refs.size, np.inf)
    todo = np.arange(refs.size)
    while todo.size:
        dist, idx = tree.query(y[refs[todo]], k=kq, workers=WORKERS if todo.size > 2000 else 1)
        dist, idx = np.atleast_2d(dist), np.atleast_2d(idx)
        ok = (np.abs(idx - refs[todo, None]) > theiler) & (idx < limit)
        has = ok.any(axis=1)
        first = np.argmax(ok, axis=1)
        sel = todo[has]
        best_j[sel] = idx[has, first[has]]
        best_d[sel] = dist[has, first[has]]
        if kq >= limit:
            break
        todo = todo[~has]
        kq = min(limit, max(2 * kq, 2 * theiler + 2 + k))
    return best_j, best_d


@dataclass(frozen=True)
class Embedding(Result):
    """The delay embedding chosen by :func:`choose_embedding`.

    Attributes
    ----------
    dim, lag, theiler : int
        Embedding dimension, delay and Theiler window (samples).
    unfolded : bool
        Whether false nearest neighbours fell to 1 % at ``dim``.
    how : dict
        For each of ``dim``, ``lag``, ``theiler``: how it was chosen.
    fnn : list of float
        False-neighbour fraction for ``d = 1, 2, ...`` (as far as scanned).
    ami_lag, acf_time, quarter_period : float
        The candidates of the lag rule (``None``/``inf`` where absent).
    samples_used : int
        Samples the choice looked at (a bounded window of a long series).

    Examples
    --------
    >>> from symgait.lyapunov.systems import SYSTEMS
    >>> choose_embedding(SYSTEMS["logistic"].series(2000)).as_dict()["dim"]
    1
    """

    dim: int
    lag: int
    theiler: int
    unfolded: bool
    how: dict = field(default_factory=dict)
    fnn: list = field(default_factory=list)
    ami_lag: int | None = None
    acf_time: int = 0
    quarter_period: float = math.inf
    samples_used: int = 0

    def as_dict(self) -> dict:
        """Plain JSON (``quarter_period`` ``None`` when infinite)."""
        out = super().as_dict()
        out["quarter_period"] = (None if not math.isfinite(self.quarter_period)
                                 else float(self.quarter_period))
        out["fnn"] = [None if not math.isfinite(v) else float(v) for v in self.fnn]
        return out


def choose_lag(x: np.ndarray, max_lag: int | None = None) -> tuple[int, str, int | None, int,
                                                                  float]:
    """The lag rule of :func:`choose_embedding`: ``(lag, reason, ami_lag, acf_time, quarter)``.

    Parameters
    ----------
    x : array_like
        1-D series of ``n`` samples.
    max_lag : int, optional
        Largest lag tried for the mutual-information minimum (default
        ``max(2, min(n // 10, 1000))``).

    Returns
    -------
    lag : int
        The chosen delay in samples (>= 1).
    reason : str
        Which rule chose it.
    ami_lag : int or None
        First minimum of the mutual information above its noise floor.
    acf_time : int
        First lag where ``|autocorrelation| < 1/e``.
    quarter : float
        A quarter of the mean pseudo-period (``inf`` if it does not oscillate).

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> x = np.sin(np.arange(2000) * 2 * np.pi / 40) + 0.05 * rng.standard_normal(2000)
    >>> lag, reason, ami_lag, acf_time, quarter = choose_lag(x)
    >>> lag, reason
    (6, 'first minimum of the mutual information (0.909 nats)')
    """
    x = np.asarray(x, dtype=float)
    n = x.size
    max_lag = max_lag or int(max(2, min(n // 10, 1000)))
    acf = autocorrelation(x, min(n - 1, 4 * max_lag))
    below = np.flatnonzero(np.abs(acf) < 1.0 / math.e)
    acf_time = int(below[0]) if below.size else int(acf.size)
    quarter = turning_point_spacing(x) / 2.0
    ami_lag = None
    step = 64
    lo = 0
    ami = np.empty(0)
    bias = 0.0
    while ami_lag is None and lo < max_lag:
        hi = min(max_lag, lo + step)
        ami, bias = mutual_information(x, hi + 1)
        for t in range(max(1, lo), hi):
            if ami[t] < ami[t - 1] and ami[t] <= ami[t + 1] and ami[t] > 2.0 * bias:
                ami_lag = t
                break
            if ami[t] <= 2.0 * bias:  # decayed into the noise floor without a minimum
                lo = max_lag
                break
        else:
            lo = hi
        step *= 4
    if ami_lag is not None:
        lag, why = ami_lag, f"first minimum of the mutual information ({ami[ami_lag]:.3g} nats)"
    else:
        lag, why = max(1, acf_time), ("autocorrelation 1/e time (the mutual information has no "
                                      "minimum above its noise floor)")
    if math.isfinite(quarter) and max(1, int(round(quarter))) < lag:
        lag = max(1, int(round(quarter)))
        why = (f"a quarter of the mean pseudo-period ({quarter:.3g} samples, from turning "
               f"points), shorter than the {why.split(' (')[0]}")
    return int(lag), why, ami_lag, acf_time, float(quarter)


def choose_embedding(x: np.ndarray, *, dim: int | None = None, lag: int | None = None,
                     theiler: int | None = None, max_dim: int = 10,
                     max_samples: int = 20000, seed: int = 0) -> Embedding:
    """Delay embedding from the data (lag, Theiler window, dimension); any can be fixed.

    Parameters
    ----------
    x : array_like
        The series (finite; validated by the caller).
    dim, lag, theiler : int, optional
        Fixed values (``None``: chosen as in the module notes).
    max_dim : int
        Largest dimension scanned by false nearest neighbours.
    max_samples : int
        The choice looks at most at this many samples (the middle of a
        longer series), so its work is bounded.
    seed : int
        Seed of the reference subsample of the false-neighbour scan.

    Returns
    -------
    Embedding

    Examples
    --------
    >>> from symgait.lyapunov.systems import SYSTEMS
    >>> e = choose_embedding(SYSTEMS["lorenz"].series(5000))
    >>> e.dim, e.lag, e.how["lag"].startswith("first minimum")
    (3, 18, True)
    """
    x = np.asarray(x, dtype=float)
    n = x.size
    if n > max_samples:
        a = (n - max_samples) // 2
        x = x[a:a + max_samples]
    how = {}
    if lag is None:
        lag, how["lag"], ami_lag, acf_time, quarter = choose_lag(x)
    else:
        how["lag"] = "given"
        _, _, ami_lag, acf_time, quarter = choose_lag(x)
    if theiler is None:
        theiler = acf_time
        how["theiler"] = "autocorrelation 1/e time"
    else:
        how["theiler"] = "given"
    max_dim = int(max(1, min(max_dim, (x.size - 20) // max(lag, 1))))
    if dim is None:
        n_refs = 1000
        stop = fnn_stop(n_refs)
        fnn = false_nearest_neighbours(x, lag, max_dim, theiler, n_refs=n_refs, seed=seed,
                                       stop=stop)
        ok = np.flatnonzero(fnn <= stop)
        unfolded = bool(ok.size)
        dim = int(ok[0]) + 1 if unfolded else max_dim
        how["dim"] = (f"false nearest neighbours <= {FNN_THRESHOLD:.0%} with 95 % confidence "
                      f"({stop:.2%} of 1000 references; Kennel et al. 1992)" if unfolded else
                      f"false nearest neighbours never <= {FNN_THRESHOLD:.0%} with 95 % "
                      f"confidence up to {max_dim}: not unfolded, the largest dimension scanned")
    else:
        fnn = false_nearest_neighbours(x, lag, min(int(dim) + 1, max_dim), theiler, seed=seed)
        unfolded = bool(fnn[int(dim) - 1] <= fnn_stop(1000)) if int(dim) <= fnn.size else False
        how["dim"] = "given"
    fnn_list = [float(v) for v in fnn if math.isfinite(v)]
    return Embedding(int(dim), int(lag), int(theiler), unfolded, how, fnn_list, ami_lag,
                     int(acf_time), quarter, int(x.size))
