"""The largest exponent from divergence curves: Rosenstein (1993) and Kantz (1994).

For reference vectors ``y_i`` of the delay embedding (chosen from the data,
:func:`~symgait.lyapunov.embedding.choose_embedding`) and neighbours ``y_j``
(temporal neighbours within the Theiler window excluded):

* **Rosenstein**: the nearest neighbour only; ``R(k) = < ln |y_{i+k} - y_{j+k}| >_i``;
* **Kantz**: all neighbours within ``eps`` (up to 20; ``eps`` the median
  distance of the 10th nearest neighbour); ``S(k) = < ln < |y_{i+k} - y_{j+k}| >_j >_i``.

Both grow like ``lambda_1 k dt`` between the alignment with the unstable
direction and saturation at the attractor's size.  The fit range is found
from the curve itself: from where it has risen 20 % to where it has risen
70 % of the way from its start to its plateau (the maximum), in samples;
the slope there is the estimate.  The scaling is called *clear* when the
line explains the curve there (R^2 >= 0.98) and the local slopes over the
range agree (the slopes of its two halves differ by less than 30 %);
otherwise the result says it is not.

With a stride ``period`` (samples), the short- and long-term slopes of
Dingwell and Cusumano (2000) are also given: the slope over 0-1 period
(``lambda_S``) and over 4-10 periods (``lambda_L``), per period (stride)
and per unit time.

Examples
--------
>>> from symgait.lyapunov.systems import SYSTEMS
>>> res = divergence(SYSTEMS["henon"].series(5000))
>>> round(res.rosenstein_exponent, 1), res.clear_scaling
(0.4, True)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from symgait.errors import InputError
from symgait.lyapunov.timeseries import finite_or_none
from symgait.results import Result

RISE = (0.2, 0.7)
"""Fraction of the rise from the start to the plateau that bounds the fit range."""
R2_MIN = 0.98
SLOPE_SPREAD = 0.3
KANTZ_NEIGHBOURS = 20
WORK = 4_000_000
"""Bound on references x horizon x dimension (the size of one trajectory array)."""
STEPS = 250
"""Points of a curve (every ``horizon // 250``-th sample beyond 250)."""
HORIZON_MAX = 5000
"""Longest horizon followed (samples)."""


@dataclass(frozen=True)
class DivergenceResult(Result):
    """Result of :func:`divergence`.

    Attributes
    ----------
    steps : ndarray of int
        ``k`` (samples; every ``horizon // 250``-th for long horizons).
    rosenstein, kantz : ndarray
        Mean log divergence curves at ``steps``.
    rosenstein_exponent, kantz_exponent : float
        Slopes in the fit ranges, per unit of ``dt``.
    rosenstein_range, kantz_range : tuple of int
        Fit ranges ``(k_start, k_end)`` in samples.
    rosenstein_r2, kantz_r2 : float
    clear_scaling : bool
        Both curves have a clear linear range (module notes).
    verdict : str
        ``"clear scaling"`` or ``"no clear scaling region"``.
    reasons : list of str
    period : float or None
        Stride period (samples), when given.
    short_term, long_term : dict or None
        Dingwell-Cusumano slopes (``per_period``, ``per_time``, ``range``)
        of the Rosenstein curve, when ``period`` is given.
    embedding : dict
        dim, lag, theiler and how they were chosen; ``eps`` of the Kantz curve.
    dt : float
    work : dict
        samples, references, horizon and the bounds.

    Examples
    --------
    >>> from symgait.lyapunov.systems import SYSTEMS
    >>> res = divergence(SYSTEMS["logistic"].series(3000), period=4)
    >>> res.verdict, res.long_term is not None
    ('clear scaling', True)
    """

    steps: np.ndarray
    rosenstein: np.ndarray
    kantz: np.ndarray
    rosenstein_exponent: float
    kantz_exponent: float
    rosenstein_range: tuple
    kantz_range: tuple
    rosenstein_r2: float
    kantz_r2: float
    clear_scaling: bool
    verdict: str
    reasons: list
    period: float | None
    short_term: dict | None
    long_term: dict | None
    embedding: dict
    dt: float
    work: dict = field(default_factory=dict)

    def as_dict(self) -> dict:
        """Plain JSON (the curves included)."""
        out = super().as_dict()
        for k in ("rosenstein_exponent", "kantz_exponent", "rosenstein_r2", "kantz_r2"):
            out[k] = finite_or_none(getattr(self, k))
        out["rosenstein"] = [finite_or_none(v) for v in self.rosenstein]
        out["kantz"] = [finite_or_none(v) for v in self.kantz]
        return out


def fit_range(curve: np.ndarray, k0: int = 1) -> tuple[int, int]:
    """Fit range ``(a, b)`` (indices) between 20 % and 70 % of the rise to the plateau.

    Parameters
    ----------
    curve : array_like
        1-D divergence curve ``<ln d>(k)``; NaN/inf entries are ignored.
    k0 : int, optional
        First index considered (default 1); the rise is measured from ``curve[k0]``.

    Returns
    -------
    a, b : int
        First index reaching 20 % and 70 % of the rise to the maximum
        (``b >= a + 2``); ``(0, 0)`` when fewer than 4 finite values or no rise.

    Examples
    --------
    >>> c = np.minimum(np.arange(50.0), 30.0)
    >>> fit_range(c)
    (7, 22)
    """
    c = np.asarray(curve, dtype=float)
    ok = np.isfinite(c)
    if ok.sum() < 4:
        return 0, 0
    top = int(np.nanargmax(np.where(ok, c, -np.inf)))
    start = c[k0] if ok[k0] else np.nanmin(c[ok])
    rise = c[top] - start
    if not rise > 0:
        return 0, 0
    lo = start + RISE[0] * rise
    hi = start + RISE[1] * rise
    seg = np.arange(k0, top + 1)
    a = int(seg[np.argmax(c[seg] >= lo)])
    b = int(seg[np.argmax(c[seg] >= hi)])
    return a, max(b, a + 2)


def _line(k: np.ndarray, c: np.ndarray) -> tuple[float, float, float]:
    ok = np.isfinite(c)
    k, c = k[ok], c[ok]
    if k.size < 3:
        return math.nan, math.nan, math.nan
    slope, icpt = np.polyfit(k, c, 1)
    resid = c - (slope * k + icpt)
    ss = float(np.sum((c - c.mean()) ** 2))
    r2 = 1.0 - float(np.sum(resid**2)) / ss if ss > 0 else 0.0
    half = k.size // 2
    if half >= 2:
        s1 = np.polyfit(k[:half + 1], c[:half + 1], 1)[0]
        s2 = np.polyfit(k[half:], c[half:], 1)[0]
        spread = abs(float(s1 - s2))
    else:
        spread = math.nan
    return float(slope), float(r2), spread


def divergence(x, *, dim: int | None = None, lag: int | None = None,
               # long: validation, horizon search, two curves
               theiler: int | None = None, period: float | None = None, dt: float = 1.0,
               horizon: int | None = None, max_refs: int = 1000, max_pool: int = 200000,
               seed: int = 0) -> DivergenceResult:
    """Rosenstein and Kantz divergence curves and the largest exponent from their slopes.

    Parameters
    ----------
    x : array_like
        The series (one sample per ``dt``).
    dim, lag, theiler : int, optional
        Embedding (default: from the data; the Theiler window at least a
        quarter of ``period`` when given).
    period : float, optional
        Stride period in samples: adds the Dingwell-Cusumano short- and
        long-term slopes and makes the horizon 10 periods.
    dt : float
        Sampling interval; exponents per unit of ``dt``.
    horizon : int, optional
        Samples followed (default: 10 periods, else until the curve has
        saturated, at most a fifth of the series).
    max_refs, max_pool : int
        Bounds on the reference vectors and on the samples used.
    seed : int
        Seed of the reference subsample.

    Returns
    -------
    DivergenceResult

    Examples
    --------
    >>> from symgait.lyapunov.systems import SYSTEMS
    >>> res = divergence(SYSTEMS["lorenz"].series(5000), dt=0.01)
    >>> round(res.rosenstein_exponent, 1)  # lambda_1 = 0.91
    1.0
    """
    from symgait.lyapunov.embedding import choose_embedding, delay_embed
    from symgait.lyapunov.timeseries import validate_series

    xs = validate_series(x)
    for name, v in (("dim", dim), ("lag", lag), ("horizon", horizon)):
        if v is not None and (isinstance(v, bool) or int(v) != v or v < 1):
            raise InputError(name, v, "must be an integer >= 1")
    if theiler is not None and (int(theiler) != theiler or theiler < 0):
        raise InputError("theiler", theiler, "must be an integer >= 0")
    if not (isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0):
        raise InputError("dt", dt, "must be a finite number > 0")
    if period is not None:
        if not (isinstance(period, (int, float)) and math.isfinite(period) and period >= 2):
            raise InputError("period", period, "must be a finite number of samples >= 2")
        if 10 * period > xs.size / 2:
            raise InputError("period", period, f"10 periods must fit in half the series "
                             f"({xs.size} samples): at most {xs.size / 20:g}")
    n_total = xs.size
    if xs.size > max_pool:
        a = (xs.size - max_pool) // 2
        xs = xs[a:a + max_pool]
    emb = choose_embedding(xs, dim=dim, lag=lag, theiler=theiler, seed=seed)
    excl = emb.theiler if theiler is not None else max(emb.theiler, (emb.dim - 1) * emb.lag,
                                                       int(math.ceil(period / 4)) if period
                                                       else 0)
    y = delay_embed(xs, emb.dim, emb.lag)
    n = y.shape[0]
    cap = min(n // 5, HORIZON_MAX)
    if horizon is None:
        h = int(math.ceil(10 * period)) if period else max(20, 20 * emb.lag)
    else:
        h = int(horizon)
    if h > cap or n - h < 2 * excl + 30:
        raise InputError("horizon" if horizon is not None else "x",
                         horizon if horizon is not None else f"{n_total} samples",
                         f"the series is too short: {n} delay vectors, a horizon of {h} "
                         f"samples needs at least {5 * h} and {2 * excl + 30 + h}")
    if horizon is None and not period:  # follow until the Rosenstein curve has saturated
        while _rising(_curves(y, h, excl, min(max_refs, 300), seed, kantz=False)[0]) and \
                2 * h <= cap:
            h *= 2
    ros, kan, eps, nref, steps = _curves(y, h, excl, max_refs, seed)
    out = {}
    reasons = []
    for name, c in (("rosenstein", ros), ("kantz", kan)):
        a, b = fit_range(c)
        slope, r2, spread = _line(steps[a:b + 1].astype(float), c[a:b + 1]) if b > a else (
            math.nan, math.nan, math.nan)
        clear = (b - a >= 3 and r2 >= R2_MIN and slope > 0 and spread <= SLOPE_SPREAD * slope)
        if not clear:
            reasons.append(f"{name}: no clear linear range (samples {a}-{b}, R^2 {r2:.3g}, "
                           f"slope {slope:.3g} per sample, halves differ by {spread:.3g})")
        out[name] = (slope / dt, (int(steps[a]), int(steps[b])), r2, clear)
    short = long = None
    if period:
        short = _dc_slope(steps, ros, 0.0, 1.0, period, dt)
        long = _dc_slope(steps, ros, 4.0, 10.0, period, dt)
    clear = out["rosenstein"][3] and out["kantz"][3]
    return DivergenceResult(
        steps, ros, kan, out["rosenstein"][0], out["kantz"][0], out["rosenstein"][1],
        out["kantz"][1], out["rosenstein"][2], out["kantz"][2], bool(clear),
        "clear scaling" if clear else "no clear scaling region", reasons,
        None if period is None else float(period), short, long,
        {"dim": emb.dim, "lag": emb.lag, "theiler": int(excl), "how": emb.how,
         "kantz_eps": float(eps), "unfolded": emb.unfolded}, float(dt),
        {"samples": int(n_total), "samples_used": int(xs.size), "references": int(nref),
         "horizon": int(h), "max_refs": int(max_refs), "max_pool": int(max_pool)})


def _rising(c: np.ndarray) -> bool:
    """Still growing at the end (last fifth rises more than a tenth of the total)."""
    ok = c[np.isfinite(c)]
    if ok.size < 10:
        return False
    tail = ok[-max(2, ok.size // 5):]
    return bool(tail[-1] - tail[0] > 0.1 * (np.max(ok) - ok[0]))


def _curves(y: np.ndarray, h: int, excl: int, max_refs: int, seed: int, kantz: bool = True):
    from scipy.spatial import cKDTree

    from symgait.lyapunov.localmaps import neighbours

    limit = y.shape[0] - h
    rng = np.random.default_rng(seed)
    n_refs = min(max_refs, limit, max(200, WORK // ((min(h, STEPS) + 1) * y.shape[1])))
    refs = np.sort(rng.choice(limit, n_refs, replace=False))
    tree = cKDTree(y[:limit])
    nb = neighbours(y, refs, KANTZ_NEIGHBOURS, excl, limit, tree=tree)
    d0 = np.linalg.norm(y[nb] - y[refs][:, None, :], axis=2)
    eps = float(np.median(d0[:, min(9, nb.shape[1] - 1)]))
    steps = np.arange(0, h + 1, max(1, h // STEPS))
    ref_traj = y[refs[:, None] + steps[None, :]]  # (R, len(steps), d)
    # Rosenstein: the nearest neighbour (positive distance)
    j = nb[:, 0]
    d = np.linalg.norm(y[j[:, None] + steps[None, :]] - ref_traj, axis=2)
    with np.errstate(divide="ignore"):
        ros = np.mean(np.log(np.where(d > 0, d, np.nan)), axis=0, where=d > 0)
    if not kantz:
        return ros, None, eps, int(refs.size), steps
    # Kantz: neighbours within eps (at least the nearest one)
    inside = d0 <= eps
    inside[:, 0] = True
    acc = np.zeros((refs.size, steps.size))
    cnt = inside.sum(axis=1)
    for m in range(nb.shape[1]):
        sel = inside[:, m]
        if not sel.any():
            continue
        dm = np.linalg.norm(y[nb[sel, m][:, None] + steps[None, :]] - ref_traj[sel], axis=2)
        acc[sel] += dm
    mean_d = acc / cnt[:, None]
    with np.errstate(divide="ignore"):
        kan = np.mean(np.log(np.where(mean_d > 0, mean_d, np.nan)), axis=0, where=mean_d > 0)
    return ros, kan, eps, int(refs.size), steps


def _dc_slope(steps: np.ndarray, curve: np.ndarray, a: float, b: float, period: float,
              dt: float) -> dict:
    """Dingwell-Cusumano slope of ``curve`` between ``a`` and ``b`` periods."""
    ka, kb = int(round(a * period)), int(round(b * period))
    sel = (steps >= ka) & (steps <= kb)
    slope, r2, _ = _line(steps[sel].astype(float), curve[sel])
    return {"per_period": finite_or_none(slope * period), "per_time": finite_or_none(slope / dt),
            "range": [ka, kb], "r2": finite_or_none(r2)}
