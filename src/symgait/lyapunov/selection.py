"""Local dimension, Taylor order, neighbour count and evolve time by prediction error.

Every candidate local map is judged by the out-of-sample error with which
it predicts the reference's own image (the reference is never among its
neighbours; temporal neighbours are excluded), on a random subsample of
references:

1. **evolve** ``T_evol`` (at most the delay: beyond it neighbourhoods fold):
   the smallest mean *relative* prediction error (error over the spread of
   the neighbours' images) per sample of evolve time, i.e. the relative
   error of a Jacobian per unit time it spans (evaluated at the full
   embedding dimension, orders 1-3, three times as many neighbours as
   coefficients);
2. **local dimension** ``d_L`` (Brown, Bryant and Abarbanel 1991): the
   smallest dimension whose best mean absolute error is within 10 % of the
   best over all dimensions (the target, the newest coordinate of the
   image, is the same for every ``d_L``);
3. **order** (1-3) and **neighbours** ``k = ceil(f m) + 1`` for ``f`` in
   1.5, 2, 3, 5, 10, 20 times the ``m`` coefficients: the smallest mean
   absolute error.  An order is therefore never kept when a lower one
   predicts better.

Examples
--------
>>> from symgait.lyapunov.systems import SYSTEMS
>>> from symgait.lyapunov.embedding import choose_embedding, delay_embed
>>> x = SYSTEMS["henon"].series(3000)
>>> e = choose_embedding(x)
>>> s = choose_local_maps(delay_embed(x, e.dim, e.lag), e.lag, e.theiler)
>>> s.local_dim, s.order, s.evolve
(2, 2, 1)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from symgait.errors import InputError
from symgait.lyapunov.localmaps import fit_local_maps, neighbours

FACTORS = (1.5, 2.0, 3.0, 5.0, 10.0, 20.0)
"""Neighbour counts tried, as multiples of the number of coefficients."""
K_MAX = 200
"""Largest neighbour count tried by default."""
M_MAX = 40
"""Largest number of coefficients of a candidate map (caps the order in high dimension)."""
LOCAL_DIM_MAX = 6
"""Largest local dimension tried by default."""
DIM_TOLERANCE = 1.10
"""A local dimension is enough when its error is within this factor of the best."""
ADMISSIBLE = 2.0
"""A setting whose prediction error is within this factor of the chosen one's is as good:
the data cannot tell them apart, so an exponent must not depend on which is taken."""


@dataclass(frozen=True)
class LocalMapChoice:
    """Settings of the local maps and how they were chosen.

    Attributes
    ----------
    local_dim, order, neighbours, evolve : int
    how : dict
        Reason for each of them.
    scores : dict
        Mean errors of the candidates (``"evolve"``, ``"local_dim"``,
        ``"order"`` stages), for the record.
    """

    local_dim: int
    order: int
    neighbours: int
    evolve: int
    how: dict = field(default_factory=dict)
    scores: dict = field(default_factory=dict)
    alternatives: list = field(default_factory=list)
    """``(what, LocalMapChoice, error ratio)``: the best setting that differs from the
    chosen one in ``what`` (neighbours, order, evolve, local_dim) and predicts within
    :data:`ADMISSIBLE` of it (the stability test of the exponents)."""


def coefficients(local_dim: int, order: int) -> int:
    """Coefficients of an order-``order`` map in ``local_dim`` variables, intercept included.

    Parameters
    ----------
    local_dim : int
        Number of variables, >= 1.
    order : int
        Polynomial order, >= 0.

    Returns
    -------
    int
        ``C(local_dim + order, order)``.

    Examples
    --------
    >>> coefficients(2, 2)
    6
    """
    return math.comb(local_dim + order, order)


def evolve_candidates(lag: int) -> list[int]:
    """1, 2, 4, ... below three quarters of the delay, and the delay itself.

    Parameters
    ----------
    lag : int
        Embedding delay [samples].

    Returns
    -------
    list of int
        Sorted candidate evolve times [samples].

    Examples
    --------
    >>> evolve_candidates(1), evolve_candidates(17), evolve_candidates(8)
    ([1], [1, 2, 4, 8, 17], [1, 2, 4, 8])
    """
    out = [e for e in (1, 2, 4, 8, 16, 32, 64, 128, 256) if e < 0.75 * lag]
    return sorted(set(out) | {max(1, int(lag))})


def _k(f: float, m: int) -> int:
    return int(math.ceil(f * m)) + 1


def choose_local_maps(y: np.ndarray, lag: int, exclusion: int, *, local_dim: int | None = None,
                      # long: the three stages share one cache of candidate fits
                      order: int | None = None, neighbours_: int | None = None,
                      evolve: int | None = None, n_refs: int = 300, seed: int = 0,
                      k_max: int = K_MAX, min_local_dim: int = 1,
                      max_local_dim: int = LOCAL_DIM_MAX) -> LocalMapChoice:
    """Choose ``local_dim``, ``order``, ``neighbours``, ``evolve`` (module notes); any can be fixed.

    Parameters
    ----------
    y : ndarray, shape (n, d_E)
        Embedded series.
    lag : int
        Delay of the embedding (bounds the evolve time).
    exclusion : int
        Temporal neighbours within this many samples are excluded.
    local_dim, order, neighbours_, evolve : int, optional
        Fixed values.
    n_refs : int
        References the prediction errors are averaged over.
    seed : int
        Seed of the reference subsample.
    k_max : int
        Largest neighbour count tried.
    min_local_dim, max_local_dim : int
        Range of local dimensions tried (the smallest 2 for a sampled flow:
        one delay coordinate cannot chart an orbit through its turning points).

    Returns
    -------
    LocalMapChoice
    """
    n, dim = y.shape
    evs = [int(evolve)] if evolve is not None else evolve_candidates(lag)
    e_max = max(evs)
    limit = n - e_max
    room = limit - 2 * exclusion - 1
    lo = min(max(1, int(min_local_dim)), dim)
    dls = ([int(local_dim)] if local_dim is not None else
           list(range(lo, max(lo, min(dim, max_local_dim)) + 1)))
    orders = [int(order)] if order is not None else [1, 2, 3]
    k_cap = min(k_max if neighbours_ is None else int(neighbours_), room)

    def ks(dl: int, p: int, factors=FACTORS) -> list[int]:
        m = coefficients(dl, p)
        if neighbours_ is not None:
            return [int(neighbours_)] if int(neighbours_) > m else []
        if m > M_MAX and order is None:
            return []
        return sorted({min(_k(f, m), k_cap) for f in factors if _k(f, m) <= k_cap} or
                      ({k_cap} if k_cap > m else set()))

    if not any(ks(d, p) for d in dls for p in orders):
        raise InputError("neighbours" if neighbours_ is not None else "x",
                         neighbours_ if neighbours_ is not None else f"{n} vectors",
                         "leaves no local map with more neighbours than coefficients "
                         f"(at least {coefficients(min(dls), min(orders)) + 1} neighbours, "
                         f"and {2 * exclusion + 2 + coefficients(min(dls), min(orders))} "
                         "vectors outside the Theiler window)")
    rng = np.random.default_rng(seed)
    refs = np.sort(rng.choice(limit, min(n_refs, limit), replace=False))
    kk = max(k for d in dls for p in orders for k in ks(d, p))
    nb = neighbours(y, refs, kk, exclusion, limit)
    cache: dict[tuple, np.ndarray] = {}

    def errors(dl: int, p: int, k: int, e: int) -> tuple[np.ndarray, np.ndarray]:
        key = (dl, p, k, e)
        if key not in cache:
            f = fit_local_maps(y, refs, nb[:, :k], e, p, dl)
            cache[key] = (f.error, f.relative_error)
        return cache[key]

    scores: dict = {"evolve": {}, "local_dim": {}, "order": {}}
    how = {}
    # 1. evolve: relative error per sample of evolve time, at the largest local dimension
    d_top = max(d for d in dls if any(ks(d, p) for p in orders))
    if len(evs) > 1:
        for e in evs:
            best = min(float(np.mean(errors(d_top, p, k, e)[1])) / e
                       for p in orders for k in ks(d_top, p, (3.0,)) or ks(d_top, p))
            scores["evolve"][e] = best
        e_best = min(scores["evolve"], key=scores["evolve"].get)
        how["evolve"] = ("smallest relative one-step prediction error per sample of evolve "
                         f"time over {', '.join(map(str, evs))} (at most the delay)")
    else:
        e_best = evs[0]
        how["evolve"] = "given"
    # 2. local dimension: the smallest within DIM_TOLERANCE of the best absolute error
    per_dim = {}
    for d in dls:
        cands = [(float(np.mean(errors(d, p, k, e_best)[0])), p, k)
                 for p in orders for k in ks(d, p, (2.0, 5.0)) or ks(d, p)]
        if cands:
            per_dim[d] = min(cands)
    scores["local_dim"] = {d: v[0] for d, v in per_dim.items()}
    best_all = min(v[0] for v in per_dim.values())
    if len(per_dim) > 1:
        dl_best = next(d for d in sorted(per_dim) if per_dim[d][0] <= DIM_TOLERANCE * best_all)
        how["local_dim"] = ("smallest dimension whose one-step prediction error is within "
                            f"{DIM_TOLERANCE - 1:.0%} of the best (local false neighbours, "
                            "Brown, Bryant and Abarbanel 1991)")
    else:
        dl_best = next(iter(per_dim))
        how["local_dim"] = "given" if local_dim is not None else "the embedding dimension"
    # 3. order and neighbours: the smallest absolute error
    cands = {(p, k): float(np.mean(errors(dl_best, p, k, e_best)[0]))
             for p in orders for k in ks(dl_best, p)}
    p_best, k_best = min(cands, key=cands.get)
    scores["order"] = {f"{p},{k}": v for (p, k), v in cands.items()}
    how["order"] = ("given" if order is not None else
                    "smallest one-step prediction error over orders 1-3 (regularised local "
                    "polynomial fits)")
    how["neighbours"] = ("given" if neighbours_ is not None else
                         "smallest one-step prediction error over " +
                         ", ".join(f"{f:g}" for f in FACTORS) + " times the coefficients")
    alts = admissible_alternatives(dl_best, p_best, k_best, e_best, cands, scores["evolve"],
                                   per_dim)
    return LocalMapChoice(int(dl_best), int(p_best), int(k_best), int(e_best), how, scores,
                          alts)


def admissible_alternatives(dl: int, p: int, k: int, e: int, cands: dict, evolve_scores: dict,
                            per_dim: dict, factor: float = ADMISSIBLE) -> list:
    """The settings next to the chosen one that predict about as well (``<= factor`` x its error).

    One per direction: another neighbour count (same order), another order,
    another evolve time, one more local dimension; each the best of its kind
    in the selection's scores.  Returns ``[(what, LocalMapChoice, ratio)]``.

    Parameters
    ----------
    dl, p, k, e : int
        The chosen local dimension, order, neighbour count and evolve time.
    cands : dict
        Mean prediction error per ``(order, neighbours)`` at ``dl``.
    evolve_scores : dict
        Mean error per evolve time.
    per_dim : dict
        ``local_dim -> (error, order, neighbours)`` of the best fit per dimension.
    factor : float, optional
        Largest admissible error ratio (default :data:`ADMISSIBLE`).

    Returns
    -------
    list of tuple
        ``(what, LocalMapChoice, ratio)``; ``what`` in ``neighbours``, ``order``,
        ``evolve``, ``local_dim``.

    Examples
    --------
    >>> alts = admissible_alternatives(2, 1, 10, 1, {(1, 10): 1.0, (1, 20): 1.5, (2, 10): 3.0},
    ...                                {1: 1.0}, {2: (1.0, 1, 10)})
    >>> [(what, ratio) for what, _, ratio in alts]
    [('neighbours', 1.5)]
    """
    out = []
    best = cands[(p, k)]

    def add(what: str, c: LocalMapChoice, ratio: float) -> None:
        if math.isfinite(ratio) and ratio <= factor:
            out.append((what, c, float(ratio)))

    for what, keep in (("neighbours", lambda q, kk: q == p and kk != k),
                       ("order", lambda q, kk: q != p)):
        pool = {key: v for key, v in cands.items() if keep(*key)}
        if pool:
            q, kk = min(pool, key=pool.get)
            add(what, LocalMapChoice(dl, q, kk, e), pool[(q, kk)] / max(best, 1e-300))
    others = {ee: v for ee, v in evolve_scores.items() if ee != e}
    if others:
        ee = min(others, key=others.get)
        add("evolve", LocalMapChoice(dl, p, k, ee), others[ee] / max(evolve_scores[e], 1e-300))
    if dl + 1 in per_dim:
        err, q, kk = per_dim[dl + 1]
        add("local_dim", LocalMapChoice(dl + 1, q, kk, e), err / max(per_dim[dl][0], 1e-300))
    return out
