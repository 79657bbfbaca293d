"""Lyapunov spectra from a scalar time series (chapter 5, section 2.3), settings from the data.

The series is delay-embedded (5.1) with a delay, Theiler window and
dimension chosen from the data (:func:`~symgait.lyapunov.embedding.choose_embedding`).
Local polynomial maps (5.7) of order 1-3 are fitted in a local dimension
``d_L <= d_E`` by regularised least squares
(:mod:`~symgait.lyapunov.localmaps`); ``d_L``, the order, the neighbour
count and the evolve time are chosen by one-step prediction error
(:mod:`~symgait.lyapunov.selection`).  The Jacobians along the trajectory
are accumulated by QR (5.4)-(5.5), in blocks, for the ``T_evol`` interleaved
chains at once; the standard error of each exponent is that of the mean of
20 consecutive segments of the product (batch means).

**Real or spurious.**  The same settings are applied to the time-reversed
series (Parlitz 1992): a real exponent changes sign, a spurious one (from a
local dimension larger than the dynamics') does not.  An exponent is *real*
when the negated reversed spectrum has a partner within
``max(3 SE, r |lambda|, 0.1 |lambda_1|)``, where ``r = 0.25`` grows by 0.25
per decade by which the reversed series is predicted worse than the forward
one (a non-invertible map or a strongly contracting flow is harder to run
backwards); *spurious* when the nearest partner is more than twice that
away; otherwise *undecided*.  Two cases are real without a partner: the
exponent of a one-dimensional local map (no second dimension to be spurious
in), and, for a flow (the local maps carry the velocity ``y_{i+1} - y_{i-1}``
to the velocity ``T_evol`` samples later within 20 %), the exponent
nearest zero when it is within ``max(3 SE, 0.15 lambda_1)`` of zero: the
time-translation exponent of a flow.

**Chaotic or not.**  The verdict is ``"chaotic"`` only if (1) the largest
exponent is positive by more than 3 standard errors, (2) it is real, (3)
the local maps predict ``T_evol`` samples ahead better than the best linear
autoregression from the same past (mean squared error below 0.75 of it and
a paired z below -3; :mod:`~symgait.lyapunov.prediction`) and (4) false
nearest neighbours unfolded the series.  Otherwise it is ``"not clearly
chaotic"`` (with the failed conditions as reasons) and positive exponents
are not reported as real.

The thesis's forms are kept: ``n_parameters`` (5.6), Taylor maps of any
order.  The thesis's (5.9)/(5.13) forms a neighbour-dependent "Jacobian"
``DF + (1/2) DF^(2) Z``; the derivative of the fitted map at the fiducial
point, which is what the QR accumulation needs, is the linear term ``DF``
alone.

Examples
--------
>>> from symgait.lyapunov.systems import SYSTEMS
>>> res = series_spectrum(SYSTEMS["henon"].series(3000))
>>> np.round(res.exponents, 2).tolist(), res.verdict
([0.42, -1.62], 'chaotic')
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from symgait.errors import InputError
from symgait.lyapunov.embedding import choose_embedding, delay_embed
from symgait.lyapunov.localmaps import (
    COND_MAX,
    RIDGE,
    fit_local_maps,
    monomial_exponents,
    n_parameters,
    neighbours,
    polynomial_features,
)
from symgait.results import Result

__all__ = ["COND_MAX", "SeriesSpectrum", "delay_embed", "local_jacobians",
           "monomial_exponents", "n_parameters", "polynomial_features", "series_spectrum",
           "thesis_fit"]

def finite_or_none(v: float | None) -> float | None:
    """``v`` as a float if finite, else ``None`` (JSON has no NaN).

    Parameters
    ----------
    v : float or None
        A number.

    Returns
    -------
    float or None

    Examples
    --------
    >>> finite_or_none(2), finite_or_none(float("inf")), finite_or_none(None)
    (2.0, None, None)
    """
    return float(v) if v is not None and math.isfinite(v) else None


MAX_REFS = 20000
"""Default bound on the Jacobians of one spectrum (references along the trajectory)."""
MAX_POOL = 200000
"""Default bound on the samples used (neighbour pool; the middle of a longer series)."""
MIN_SAMPLES = 100
"""Fewest samples accepted."""
SE_SIGMAS = 3.0
"""Standard errors by which a largest exponent must exceed zero (and partners may differ)."""
PREDICTION_RATIO = 0.75
"""The local maps' mean squared error must be below this fraction of the linear one."""
BATCHES = 20
"""Batches of the batch-means standard errors."""
STABLE_LAMBDA1 = 0.05
"""Largest change of lambda_1, relative, under an admissible alternative setting (the bar)."""
PRECISION = 0.05
"""Relative precision of lambda_1 (2 SE plus the setting spread) above which a warning says the
data do not determine it to the bar's 5 %."""
STABLE_REL = 0.10
"""Largest relative change of the other exponents under an admissible alternative."""


@dataclass(frozen=True)
class SeriesSpectrum(Result):
    """Result of :func:`series_spectrum`.

    Attributes
    ----------
    exponents : ndarray
        The exponents judged real, largest first, per unit of ``dt``.
    standard_errors : ndarray
        Standard error of each of ``exponents`` (batch means).
    spurious_exponents, undecided_exponents : ndarray
        Rejected exponents, and those the method cannot decide.
    all_exponents, all_standard_errors : ndarray
        The whole spectrum of the local maps (``local_dim`` values).
    setting_spread : ndarray
        Per ``all_exponents``: the largest change under the admissible
        alternative settings (``alternatives``; 0 without any), a systematic
        uncertainty the standard error does not contain.
    classification : list of str
        Per ``all_exponents``: ``"real"``, ``"spurious"`` or ``"undecided"``.
    reasons : list of str
        Per ``all_exponents``: why.
    reversed_exponents : ndarray or None
        Negated spectrum of the time-reversed series (largest first).
    verdict : str
        ``"chaotic"`` or ``"not clearly chaotic"``.
    verdict_reasons : list of str
    embedding : dict
        dim, lag, local_dim, theiler, evolve, neighbours, order, ``how``
        (the reason for each), ``fnn``, ``unfolded``.
    prediction : dict
        Local and linear mean squared prediction errors, ratio, z, AR order.
    n_jacobians : int
        Local maps accumulated (forward).
    degenerate_fits : int
        Local maps whose design was rank-deficient (condition > ``COND_MAX``);
        without ``cond_max`` estimated from about 1000 evenly spaced maps.
    dt : float
    work : dict
        samples, samples used, references, and the bounds ``max_refs``, ``max_pool``.
    cond_max : float or None
        The refit threshold, when given.
    alternatives : list of dict
        The admissible alternative settings (``what``, ``local_dim``,
        ``order``, ``neighbours``, ``evolve``, ``error_ratio``) and their
        ``exponents`` and ``standard_errors``: an exponent is real only if
        each of them reproduces it (the stability test).
    reliable : bool
        (property) Whether the largest exponent can be quoted: the verdict is
        ``"chaotic"`` and lambda_1 is real.  ``False`` means the method
        declines to give a number; :attr:`reliability_reasons` says why.
    precision : float
        (property) Relative uncertainty of lambda_1: ``(2 SE + setting
        spread) / |lambda_1|``; above :data:`PRECISION` :attr:`warnings` says
        the data do not determine lambda_1 to 5 %.

    Examples
    --------
    >>> from symgait.lyapunov.systems import SYSTEMS
    >>> res = series_spectrum(SYSTEMS["henon"].series(3000), dim=3, local_dim=3)
    >>> res.classification, round(float(res.exponents[0]), 2), res.reliable
    (['real', 'real', 'spurious'], 0.42, True)
    """

    exponents: np.ndarray
    standard_errors: np.ndarray
    spurious_exponents: np.ndarray
    undecided_exponents: np.ndarray
    all_exponents: np.ndarray
    all_standard_errors: np.ndarray
    classification: list
    reasons: list
    reversed_exponents: np.ndarray | None
    verdict: str
    verdict_reasons: list
    embedding: dict
    prediction: dict
    n_jacobians: int
    degenerate_fits: int
    dt: float
    work: dict = field(default_factory=dict)
    cond_max: float | None = None
    alternatives: list = field(default_factory=list)
    setting_spread: np.ndarray | None = None

    @property
    def settings(self) -> dict:
        """dim, order, lag, evolve, dt, neighbours, theiler, local_dim, degenerate_fits."""
        e = self.embedding
        out = {k: e[k] for k in ("dim", "order", "lag", "evolve", "neighbours", "theiler",
                                 "local_dim")}
        out.update(dt=self.dt, degenerate_fits=self.degenerate_fits)
        if self.cond_max is not None:
            out["cond_max"] = self.cond_max
        return out

    @property
    def reliable(self) -> bool:
        """The verdict is chaotic and the largest exponent is real (it may be quoted)."""
        return (self.verdict == "chaotic" and bool(self.classification)
                and self.classification[0] == "real")

    @property
    def reliability_reasons(self) -> list[str]:
        """Why :attr:`reliable` is ``False`` (empty when it is ``True``)."""
        out = []
        if self.verdict != "chaotic":
            out.append(f"the verdict is '{self.verdict}' (the reasons under verdict_reasons)")
        if self.classification and self.classification[0] != "real":
            out.append(f"the largest exponent is {self.classification[0]}: {self.reasons[0]}")
        return out

    @property
    def precision(self) -> float:
        """``(2 SE + setting spread) / |lambda_1|`` of the largest exponent (inf if unknown)."""
        if not len(self.all_exponents):
            return math.inf
        spread = (float(self.setting_spread[0]) if self.setting_spread is not None
                  and len(self.setting_spread) else 0.0)
        lam = abs(float(self.all_exponents[0]))
        v = (2 * float(self.all_standard_errors[0]) + spread) / lam if lam > 0 else math.inf
        return v if math.isfinite(v) else math.inf

    @property
    def warnings(self) -> list[str]:
        """Caveats of a reliable result (lambda_1 less precise than :data:`PRECISION`)."""
        p = self.precision
        if self.reliable and p > PRECISION:
            return [f"lambda_1 is determined only to +-{100 * p:.3g} % (2 standard errors plus "
                    f"the spread over alternative settings), not to {100 * PRECISION:g} %: "
                    "a longer record is needed for a 5 % answer"]
        return []

    @property
    def spurious(self) -> list[bool]:
        """Per ``all_exponents``: classified spurious."""
        return [c == "spurious" for c in self.classification]

    def as_dict(self) -> dict:
        """The JSON of ``symgait lyapunov series`` (see docs/lyapunov.md for the fields)."""
        out = {"exponents": [float(v) for v in self.exponents],
               "standard_errors": [float(v) for v in self.standard_errors],
               "spurious_exponents": [float(v) for v in self.spurious_exponents],
               "undecided_exponents": [float(v) for v in self.undecided_exponents],
               "all_exponents": [float(v) for v in self.all_exponents],
               "all_standard_errors": [finite_or_none(v) for v in self.all_standard_errors],
               "classification": list(self.classification), "reasons": list(self.reasons),
               "verdict": self.verdict, "verdict_reasons": list(self.verdict_reasons),
               "reliable": self.reliable, "reliability_reasons": self.reliability_reasons,
               "precision": finite_or_none(self.precision), "warnings": self.warnings,
               "n_jacobians": int(self.n_jacobians), **self.settings,
               "embedding": _plain(self.embedding), "prediction": _plain(self.prediction),
               "work": _plain(self.work),
               "alternatives": [_plain(a) for a in self.alternatives],
               "setting_spread": ([] if self.setting_spread is None else
                                  [finite_or_none(v) for v in self.setting_spread])}
        if self.reversed_exponents is not None:
            out["reversed_exponents"] = [float(v) for v in self.reversed_exponents]
            out["spurious"] = self.spurious
        return out


def _plain(d: dict) -> dict:
    from symgait.results import jsonable

    out = jsonable(d)
    return {k: (finite_or_none(v) if isinstance(v, float) else v) for k, v in out.items()}


# --------------------------------------------------------------------------- validation
def _int(name: str, v, lo: int = 1, hi: int | None = None) -> int | None:
    if v is None:
        return None
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) and not (
            isinstance(v, float) and v.is_integer()):
        raise InputError(name, v, f"must be an integer >= {lo}")
    iv = int(v)
    if iv < lo or (hi is not None and iv > hi):
        raise InputError(name, v, f"must be an integer in [{lo}, {hi}]" if hi is not None
                         else f"must be an integer >= {lo}")
    return iv


def validate_series(x, name: str = "x", min_samples: int = MIN_SAMPLES) -> np.ndarray:
    """``x`` as a finite, non-constant 1-D float array of at least ``min_samples``.

    Parameters
    ----------
    x : array_like
        The series; a (n, 1) or (1, n) array is flattened.
    name : str, optional
        Argument named in the errors (default ``"x"``).
    min_samples : int, optional
        Fewest samples allowed (default :data:`MIN_SAMPLES`).

    Returns
    -------
    numpy.ndarray, shape (n,)
        ``x`` as float64.

    Raises
    ------
    InputError
        ``name``: not numbers, not one-dimensional, a non-finite sample, too short, or
        constant.

    Examples
    --------
    >>> validate_series([1.0, float("nan")] * 60)
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: x = 'sample 1 = nan' is not allowed: every sample must be finite
    """
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise InputError(name, type(x).__name__, "must be a sequence of numbers") from None
    if a.ndim != 1:
        a = a.reshape(-1) if a.ndim == 2 and 1 in a.shape else a
    if a.ndim != 1:
        raise InputError(name, f"shape {a.shape}", "must be one-dimensional (one series)")
    bad = np.flatnonzero(~np.isfinite(a))
    if bad.size:
        raise InputError(name, f"sample {int(bad[0])} = {a[bad[0]]}",
                         "every sample must be finite")
    if a.size < min_samples:
        raise InputError(name, f"{a.size} samples", f"needs at least {min_samples} samples")
    scale = max(float(np.max(np.abs(a))), 1e-300)
    if float(np.ptp(a)) <= 1e-12 * scale:
        raise InputError(name, f"constant {a[0]:g}", "must vary (a constant series has no "
                         "dynamics to embed)")
    return a


# --------------------------------------------------------------------------- spectrum
def series_spectrum(x, *, dim: int | None = None, lag: int | None = None,
                    # long: the public entry point; validation of every parameter and a
                    # 60-line docstring, the stages are in their own functions
                    local_dim: int | None = None, order: int | None = None,
                    evolve: int | None = None, neighbours: int | None = None,
                    theiler: int | None = None, dt: float = 1.0, reverse: bool = True,
                    cond_max: float | None = None, ridge: float = RIDGE,
                    max_refs: int = MAX_REFS, max_pool: int = MAX_POOL, chains: int | None = None,
                    seed: int = 0) -> SeriesSpectrum:
    """Lyapunov spectrum of a scalar series, with every setting chosen from the data.

    Parameters
    ----------
    x : array_like
        The series (one sample per ``dt``).
    dim, lag : int, optional
        Embedding dimension ``d_E`` and delay ``T_lag`` (samples); default:
        false nearest neighbours and mutual information
        (:func:`~symgait.lyapunov.embedding.choose_embedding`).
    local_dim, order, evolve, neighbours : int, optional
        Local dimension ``d_L <= d_E``, Taylor order, evolve time ``T_evol``
        (samples) and neighbours per fit; default: one-step prediction
        error (:func:`~symgait.lyapunov.selection.choose_local_maps`).
    theiler : int, optional
        Temporal exclusion window (samples); default: the autocorrelation's
        1/e time, at least the embedding window ``(d_E - 1) T_lag``.
    dt : float
        Sampling interval; exponents are per unit of ``dt``.
    reverse : bool
        Run the time-reversed series too (real/spurious test).  Without
        it no exponent can be confirmed: all are ``undecided``.
    cond_max : float, optional
        Refit references whose design condition number exceeds it at a
        lower order (see Notes); default: only count them.
    ridge : float
        Ridge weight of the local fits (:data:`~symgait.lyapunov.localmaps.RIDGE`).
    max_refs, max_pool : int
        Bounds on the Jacobians accumulated and on the samples used (the
        middle of a longer series), so the work is bounded.
    chains : int, optional
        Interleaved reference chains ``i, i + T_evol, ...`` (default all
        ``T_evol`` of them; 1 is the thesis's single chain).
    seed : int
        Seed of the reference subsamples used for the choices.

    Returns
    -------
    SeriesSpectrum

    Notes
    -----
    *Degenerate neighbourhoods.*  When the series is one trajectory that
    converges to a point (the biped's balance run), every neighbour of a
    reference lies on the same curve, ``v(s) = s t + (kappa/2) s^2 n + O(s^3)``,
    so the transverse linear monomial equals ``(kappa/2) (t.v)^2`` to
    leading order and an order-2 design is singular; its linear part is not
    identified.  ``degenerate_fits`` counts such fits; with ``cond_max`` they
    are refitted at the highest identifiable order.

    Examples
    --------
    >>> from symgait.lyapunov.systems import SYSTEMS
    >>> res = series_spectrum(SYSTEMS["lorenz"].series(5000), dt=0.01)
    >>> round(float(res.exponents[0]), 1), res.embedding["local_dim"], res.verdict
    (0.9, 3, 'chaotic')
    """
    xs = validate_series(x)
    dim, lag, local_dim, order, evolve = (_int(n, v) for n, v in (
        ("dim", dim), ("lag", lag), ("local_dim", local_dim), ("order", order),
        ("evolve", evolve)))
    neighbours = _int("neighbours", neighbours, 2)
    theiler = _int("theiler", theiler, 0)
    max_refs = _int("max_refs", max_refs, 100)
    max_pool = _int("max_pool", max_pool, 1000)
    chains = _int("chains", chains)
    if order is not None and order > 7:
        raise InputError("order", order, "must be an integer in [1, 7]")
    if dim is not None and dim > 20:
        raise InputError("dim", dim, "must be an integer in [1, 20]")
    if local_dim is not None and dim is not None and local_dim > dim:
        raise InputError("local_dim", local_dim, f"must be <= dim = {dim}")
    try:
        dt = float(dt)
    except (TypeError, ValueError):
        raise InputError("dt", dt, "must be a finite number > 0") from None
    if not (math.isfinite(dt) and dt > 0):
        raise InputError("dt", dt, "must be a finite number > 0")
    if not (isinstance(ridge, (int, float)) and math.isfinite(ridge) and ridge >= 0):
        raise InputError("ridge", ridge, "must be a finite number >= 0")
    n_total = xs.size
    if xs.size > max_pool:
        a = (xs.size - max_pool) // 2
        xs = xs[a:a + max_pool]
    _check_window(xs.size, dim, lag)
    emb = choose_embedding(xs, dim=dim, lag=lag, theiler=theiler, seed=seed)
    if local_dim is not None and local_dim > emb.dim:
        raise InputError("local_dim", local_dim, f"must be <= the embedding dimension {emb.dim}")
    exclusion = emb.theiler if theiler is not None else max(emb.theiler,
                                                            (emb.dim - 1) * emb.lag)
    y = delay_embed(xs, emb.dim, emb.lag)
    _check_room(y.shape[0], exclusion, evolve, emb, dim is not None, lag is not None)
    from symgait.lyapunov.selection import choose_local_maps

    choice = choose_local_maps(y, emb.lag, exclusion, local_dim=local_dim, order=order,
                               neighbours_=neighbours, evolve=evolve, seed=seed,
                               min_local_dim=2 if emb.lag > 1 else 1,
                               max_local_dim=6 if emb.unfolded else 3)
    cache: dict = {"k": {}}
    for c in [choice] + [a for _, a, _ in choice.alternatives]:
        cache["k"][c.evolve] = max(cache["k"].get(c.evolve, 0), c.neighbours)
    runs = chain_fits(y, choice, exclusion, max_refs, cond_max, ridge, reverse, chains, True,
                      cache)
    pred = prediction_test(xs, emb, choice, runs[0]["refs"], runs[0]["errors"])
    runs = accumulate(runs, choice.evolve, dt)
    fwd, rev = runs[0], (runs[1] if reverse else None)
    alts = alternative_runs(y, choice, exclusion, max_refs, cond_max, ridge, chains, dt, cache)
    status, why = classify(fwd, rev, choice.local_dim)
    reversal_real = status[0] == "real"
    status, why, spread = confirm_stable(fwd, alts, status, why)
    verdict, vwhy, status, why = decide(fwd, status, why, pred, emb.unfolded, reversal_real,
                                        alts)
    lam, se = fwd["exponents"], fwd["standard_errors"]
    st = np.array(status)
    how = dict(emb.how)
    how["theiler"] = (how["theiler"] if theiler is not None else
                      f"autocorrelation 1/e time ({emb.theiler}), at least the embedding window "
                      f"(d_E - 1) T_lag = {(emb.dim - 1) * emb.lag}")
    how.update(choice.how)
    embedding = {"dim": emb.dim, "lag": emb.lag, "local_dim": choice.local_dim,
                 "theiler": int(exclusion), "evolve": choice.evolve,
                 "neighbours": choice.neighbours, "order": choice.order, "how": how,
                 "fnn": emb.fnn, "unfolded": emb.unfolded}
    work = {"samples": int(n_total), "samples_used": int(xs.size),
            "references": int(fwd["n_jacobians"]), "max_refs": int(max_refs),
            "max_pool": int(max_pool), "qr_block": int(fwd["block"])}
    return SeriesSpectrum(
        lam[st == "real"], se[st == "real"], lam[st == "spurious"], lam[st == "undecided"],
        lam, se, list(status), list(why),
        None if rev is None else -rev["exponents"][::-1], verdict, vwhy, embedding, pred,
        int(fwd["n_jacobians"]), int(fwd["degenerate"]), dt, work,
        None if cond_max is None else float(cond_max),
        [dict(a["setting"], exponents=[float(v) for v in a["exponents"]],
              standard_errors=[finite_or_none(v) for v in a["standard_errors"]])
         for _, a in alts], np.asarray(spread, dtype=float))


def _check_window(n: int, dim: int | None, lag: int | None) -> None:
    if dim is not None and lag is not None and n - (dim - 1) * lag < 2 * MIN_SAMPLES // 4:
        raise InputError("lag", lag, f"leaves {max(n - (dim - 1) * lag, 0)} delay vectors of "
                         f"dimension {dim} from {n} samples; must be <= "
                         f"{max((n - MIN_SAMPLES // 2) // max(dim - 1, 1), 0)}")
    if lag is not None and lag >= n // 4:
        raise InputError("lag", lag, f"must be < {n // 4} (a quarter of the {n} samples)")


def _check_room(n_vec: int, exclusion: int, evolve: int | None, emb, dim_given: bool,
                lag_given: bool) -> None:
    need = 2 * exclusion + 1 + 2 * 12 + (evolve or emb.lag)
    if n_vec >= need:
        return
    what = ("lag" if lag_given else "dim" if dim_given else "x")
    val = {"lag": emb.lag, "dim": emb.dim, "x": f"{n_vec + (emb.dim - 1) * emb.lag} samples"}
    raise InputError(what, val[what], f"leaves {n_vec} delay vectors (d_E {emb.dim}, T_lag "
                     f"{emb.lag}); the fits need at least {need} (Theiler window "
                     f"{exclusion} samples either side and 24 neighbours)")


def alternative_runs(y: np.ndarray, choice, exclusion: int, max_refs: int,
                     cond_max: float | None, ridge: float, chains: int | None, dt: float,
                     cache: dict | None = None) -> list[tuple[str, dict]]:
    """Forward spectra at the admissible alternative settings of ``choice`` (:func:`stability`).

    The runs are independent and spend their time in NumPy and the k-d tree,
    which release the GIL, so two threads run them (same results, in order).

    Parameters
    ----------
    y : numpy.ndarray, shape (n, dim)
        Delay vectors.
    choice : LocalMapChoice
        The chosen settings; its ``alternatives`` are run.
    exclusion : int
        Theiler window [samples].
    max_refs : int
        Bound on the local maps per run.
    cond_max : float or None
        Refit threshold of the local designs' condition number (None: no refit).
    ridge : float
        Ridge parameter of the local fits.
    chains : int or None
        Reference chains (None: ``evolve``).
    dt : float
        Sampling interval (exponents per unit of ``dt``).
    cache : dict or None, optional
        Shared tree and neighbour sets (see :func:`chain_fits`).

    Returns
    -------
    list of tuple
        ``(label, run)`` per alternative, ``run`` as from :func:`accumulate` with a
        ``setting`` entry.
    """
    from concurrent.futures import ThreadPoolExecutor

    def one(item: tuple) -> tuple[str, dict]:
        what, alt, ratio = item
        run = accumulate(chain_fits(y, alt, exclusion, max_refs, cond_max, ridge, False, chains,
                                    diagnostics=False, cache=cache), alt.evolve, dt)[0]
        run["setting"] = {"what": what, "local_dim": alt.local_dim, "order": alt.order,
                          "neighbours": alt.neighbours, "evolve": alt.evolve,
                          "error_ratio": ratio}
        return f"{what} ({_setting_text(alt)})", run

    if len(choice.alternatives) < 2:
        return [one(a) for a in choice.alternatives]
    with ThreadPoolExecutor(max_workers=2) as pool:
        return list(pool.map(one, choice.alternatives))


def _setting_text(c) -> str:
    return f"d_L {c.local_dim}, order {c.order}, {c.neighbours} neighbours, T_evol {c.evolve}"


def confirm_stable(fwd: dict, alts: list[tuple[str, dict]], status: list[str], why: list[str]
                   ) -> tuple[list[str], list[str], np.ndarray]:
    """Demote real exponents that are not stable under the alternatives (:func:`stability`).

    And when the largest exponent is then undecided, every exponent is: an
    exponent's place in the spectrum (which one it is) is not known without it.

    Parameters
    ----------
    fwd : dict
        Forward run (:func:`accumulate`).
    alts : list of tuple
        ``(label, run)`` of :func:`alternative_runs`.
    status, why : list of str
        Classification and reason per exponent (:func:`classify`).

    Returns
    -------
    status, why : list of str
        Updated copies.
    spread : numpy.ndarray
        Largest change of each exponent over the alternatives (zeros without any).
    """
    status, why = list(status), list(why)
    if not alts:
        return status, [w + ("; no alternative setting predicts within "
                             "a factor 2 (stability not tested)" if s == "real" else "")
                        for s, w in zip(status, why, strict=True)], np.zeros(len(status))
    stable, swhy, spread = stability(fwd, alts)
    for i, s in enumerate(status):
        if s != "real":
            continue
        if stable[i]:
            why[i] += f"; stable under {len(alts)} alternative setting(s)"
        else:
            status[i] = "undecided"
            why[i] += f"; but depends on the setting: {swhy[i]}"
    return (*undecided_below(status, why), spread)


def undecided_below(status: list[str], why: list[str]) -> tuple[list[str], list[str]]:
    """Without a decided largest exponent no exponent is real: which one it is is unknown.

    Parameters
    ----------
    status, why : list of str
        Classification and reason per exponent, largest first.

    Returns
    -------
    status, why : list of str
        Copies; every ``"real"`` below an undecided largest exponent made undecided.

    Examples
    --------
    >>> undecided_below(["undecided", "real"], ["a", "b"])[0]
    ['undecided', 'undecided']
    """
    status, why = list(status), list(why)
    if status and status[0] == "undecided":
        for i in range(1, len(status)):
            if status[i] == "real":
                status[i] = "undecided"
                why[i] = ("the largest exponent is undecided, so this one's place in the "
                          "spectrum is unknown")
    return status, why


def chain_fits(y: np.ndarray, choice, exclusion: int, max_refs: int, cond_max: float | None,
               # long: the forward run, and the reversed one with or without a shared design
               ridge: float, reverse: bool, chains: int | None = None,
               diagnostics: bool = True, cache: dict | None = None) -> list[dict]:
    """Local maps along ``T_evol`` interleaved reference chains, forward (and reversed).

    References: chains ``i, i + T_evol, ...`` over at most ``max_refs``
    consecutive vectors in the middle of the series; neighbours from all
    vectors that have an image both ways (``T_evol <= j < n - T_evol``).  The
    delay vectors of the time-reversed series are those of the series with
    their coordinates in reverse order (``y[::-1, ::-1]``), so the reversed
    run reuses the neighbour sets.  Returns per run the Jacobians
    ``(C, L, d, d)`` and diagnostics.  ``cache`` (a dict shared by the runs
    of one series) keeps the tree and the neighbour sets per evolve time;
    ``cache["k"][evolve]``, if set, is the most neighbours any run will ask
    for (the nearest ``k`` are a prefix of the nearest ``k' > k``).

    Parameters
    ----------
    y : numpy.ndarray, shape (n, dim)
        Delay vectors.
    choice : LocalMapChoice
        Local dimension, order, neighbours and evolve time.
    exclusion : int
        Theiler window [samples].
    max_refs : int
        Bound on the references (local maps) per run.
    cond_max : float or None
        Refit threshold of the condition number.
    ridge : float
        Ridge parameter.
    reverse : bool
        Also fit the time-reversed series.
    chains : int or None, optional
        Number of chains (None: ``evolve``).
    diagnostics : bool, optional
        Compute condition numbers and the flow-transport diagnostic.
    cache : dict or None, optional
        See above.

    Returns
    -------
    list of dict
        One (forward) or two (and reversed) runs: ``jacobians``, ``n_jacobians``,
        ``degenerate``, ``error``, ``errors``, ``refs``, ``flow_transport``.
    """
    from scipy.spatial import cKDTree

    e = choice.evolve
    n = y.shape[0]
    c = e if chains is None else min(int(chains), e)
    lo, hi = e, n - e
    per = min((hi - lo) // e, max(max_refs // c, 2))
    start = lo + (hi - lo - per * e) // 2
    refs = start + np.arange(c)[:, None] + e * np.arange(per)[None, :]  # (c, per)
    cache = {} if cache is None else cache
    key = ("nb", e, c, exclusion)
    k = choice.neighbours
    if key not in cache or cache[key].shape[1] < k:
        kq = max(k, cache.get("k", {}).get(e, k))
        cache[key] = neighbours(y, refs.ravel(), kq, exclusion, hi, tree=cKDTree(y[lo:hi]),
                                offset=lo)
    nb = cache[key][:, :k]
    d = choice.local_dim
    flat = refs.ravel()
    if reverse and d == y.shape[1]:
        # the reversed series' maps in the full embedding share the forward design: the
        # backward maps y_i -> y_{i-e} (coordinates reversed, exponents unchanged)
        fw, bw = fit_local_maps(y, flat, nb, e, choice.order, d, ridge=ridge,
                                cond_max=cond_max, want_cond=True, backward=True)
        fits = [(y, flat, fw), (None, None, bw)]
    else:
        fits = [(y, flat, fit_local_maps(y, flat, nb, e, choice.order, d, ridge=ridge,
                                         cond_max=cond_max, want_cond=diagnostics))]
        if reverse:  # the reversed chains run backwards through the same references
            yr, rr = y[::-1, ::-1], (n - 1 - refs).ravel()
            fits.append((yr, rr, fit_local_maps(yr, rr, n - 1 - nb, e, choice.order, d,
                                                ridge=ridge, cond_max=cond_max)))
    runs = []
    for k, (yy, rf, f) in enumerate(fits):
        jac = f.jacobians.reshape(c, per, d, d)
        runs.append({"jacobians": jac if k == 0 else jac[:, ::-1],
                     "n_jacobians": int(flat.size),
                     "degenerate": int(round(np.count_nonzero(f.degenerate) * flat.size /
                                             max(f.checked, 1))),
                     "error": float(np.mean(f.error)), "errors": f.error, "refs": flat,
                     "flow_transport": (velocity_transport(yy, rf, f.jacobians, e, d)
                                        if k == 0 and diagnostics else math.inf)})
    return runs


def accumulate(runs: list[dict], evolve: int, dt: float) -> list[dict]:
    """Exponents and batch-means standard errors of each run of :func:`chain_fits`.

    The chains of all runs (forward and reversed) go through one blocked QR
    loop (:func:`~symgait.lyapunov.qr.qr_log_chains`).

    Parameters
    ----------
    runs : list of dict
        Runs of :func:`chain_fits`.
    evolve : int
        Evolve time [samples].
    dt : float
        Sampling interval.

    Returns
    -------
    list of dict
        Per run, without the arrays of fits: ``exponents`` and ``standard_errors``
        (largest first, per unit of ``dt``), ``block``, ``batches`` and the
        diagnostics of the run.

    Examples
    --------
    >>> J = np.repeat(np.diag([2.0, 0.5])[None, None], 200, axis=1)   # one chain, 200 maps
    >>> np.round(accumulate([{"jacobians": J}], evolve=1, dt=1.0)[0]["exponents"], 6).tolist()
    [0.693147, -0.693147]
    """
    from symgait.lyapunov.qr import qr_log_chains

    jac = np.concatenate([r["jacobians"] for r in runs])
    logs, block = qr_log_chains(jac)
    out, at = [], 0
    for r in runs:
        c = r["jacobians"].shape[0]
        per_block = logs[at:at + c].mean(axis=0) / (block * evolve * dt)  # (n_blocks, d)
        at += c
        d = per_block.shape[1]
        lam = per_block.mean(axis=0)
        bm = batch_means(per_block)
        se = (bm.std(axis=0, ddof=1) / math.sqrt(bm.shape[0]) if bm.shape[0] >= 2 else
              np.full(d, np.inf))
        idx = np.argsort(lam)[::-1]
        res = {k: v for k, v in r.items() if k not in ("jacobians", "errors", "refs")}
        res.update(exponents=lam[idx], standard_errors=se[idx], block=int(block),
                   batches=bm[:, idx])
        out.append(res)
    return out


def batch_means(per_block: np.ndarray, n_batches: int = BATCHES) -> np.ndarray:
    """Means of ``per_block`` (rows in time order) over ``n_batches`` equal fractions of time.

    Block ``t`` of ``T`` goes to batch ``floor(t n_batches / T)``, so the
    batches of two runs over the same stretch of series cover the same
    times whatever their block lengths (the paired differences of
    :func:`stability`).

    Parameters
    ----------
    per_block : numpy.ndarray, shape (T, d)
        Per-block exponent estimates in time order.
    n_batches : int, optional
        Number of batches (default :data:`BATCHES`; at most ``T``).

    Returns
    -------
    numpy.ndarray, shape (min(n_batches, T), d)

    Examples
    --------
    >>> batch_means(np.arange(8.0).reshape(4, 2), 2).tolist()
    [[1.0, 2.0], [5.0, 6.0]]
    """
    nbk, d = per_block.shape
    nb = min(int(n_batches), nbk)
    if nb < 1:
        return np.zeros((0, d))
    which = np.arange(nbk) * nb // nbk
    sums = np.zeros((nb, d))
    np.add.at(sums, which, per_block)
    return sums / np.bincount(which, minlength=nb)[:, None]


def nearest_pairs(lam: np.ndarray, mu: np.ndarray) -> list[tuple[float, int, int]]:
    """Greedy one-to-one pairing of two spectra, nearest first.

    Parameters
    ----------
    lam, mu : numpy.ndarray
        The two spectra (any lengths).

    Returns
    -------
    list of tuple
        ``(|lam[i] - mu[j]|, i, j)`` by increasing distance, each ``i`` and
        each ``j`` at most once (``min(len(lam), len(mu))`` pairs).

    Examples
    --------
    >>> [(round(d, 3), i, j) for d, i, j in nearest_pairs(np.array([0.4, -1.6]),
    ...                                                   np.array([-1.5, 0.41, 0.0]))]
    [(0.01, 0, 1), (0.1, 1, 0)]
    """
    pairs = sorted((abs(float(lam[i]) - float(mu[j])), i, j)
                   for i in range(lam.size) for j in range(mu.size))
    used_i: set[int] = set()
    used_j: set[int] = set()
    out = []
    for dist, i, j in pairs:
        if i not in used_i and j not in used_j:
            used_i.add(i)
            used_j.add(j)
            out.append((dist, i, j))
    return out


def stability(fwd: dict, alts: list[tuple[str, dict]]
              ) -> tuple[np.ndarray, list[str], np.ndarray]:
    """Does each forward exponent keep its value under the admissible alternative settings?

    Each exponent is paired (greedy, one to one, nearest first) with one of
    every alternative's spectrum; the pair differs by less than
    ``max(3 SE_diff, tolerance)``, where ``SE_diff`` is the standard error
    of the paired batch-mean differences (the two runs see the same
    stretch of series, so their common fluctuation cancels) and the
    tolerance is :data:`STABLE_LAMBDA1` ``|lambda_1|`` for the largest
    exponent, ``max(STABLE_REL |lambda|, STABLE_LAMBDA1 |lambda_1|)`` for
    the others (the accuracy the bar asks of them).  Returns per exponent
    whether it is stable, why, and the largest change ``max_a |lambda - lambda_a|``
    (the spread over the settings, a systematic uncertainty beside the standard error).

    Parameters
    ----------
    fwd : dict
        Forward run (:func:`accumulate`): ``exponents``, ``standard_errors``, ``batches``.
    alts : list of tuple
        ``(label, run)`` of :func:`alternative_runs`.

    Returns
    -------
    stable : numpy.ndarray of bool, shape (d,)
    why : list of str
    spread : numpy.ndarray, shape (d,)
        ``inf`` for an exponent without a partner in some alternative.

    Examples
    --------
    >>> bm = np.array([[0.5, -1.0], [0.52, -1.02], [0.48, -0.98]])
    >>> fwd = {"exponents": np.array([0.5, -1.0]), "standard_errors": np.array([0.01, 0.01]),
    ...        "batches": bm}
    >>> alt = {"exponents": np.array([0.51, -1.5]), "standard_errors": np.array([0.01, 0.01]),
    ...        "batches": bm + [0.01, -0.5]}
    >>> ok, why, spread = stability(fwd, [("order 1", alt)])
    >>> ok.tolist(), spread.round(3).tolist()
    ([True, False], [0.01, 0.5])
    """
    lam, bm = fwd["exponents"], fwd["batches"]
    d = lam.size
    lam1 = abs(float(lam[0]))
    ok = np.ones(d, dtype=bool)
    why = [""] * d
    worst = np.zeros(d)
    spread = np.zeros(d)
    for what, alt in alts:
        mu, bn = alt["exponents"], alt["batches"]
        used_i = set()
        for dist, i, j in nearest_pairs(lam, mu):
            used_i.add(i)
            if bm.shape[0] == bn.shape[0] and bm.shape[0] >= 2:
                se = float(np.std(bm[:, i] - bn[:, j], ddof=1) / math.sqrt(bm.shape[0]))
            else:
                se = math.hypot(fwd["standard_errors"][i], alt["standard_errors"][j])
            tol = max(SE_SIGMAS * se, STABLE_LAMBDA1 * lam1 if i == 0 else
                      max(STABLE_REL * abs(lam[i]), STABLE_LAMBDA1 * lam1))
            spread[i] = max(spread[i], dist)
            if dist / tol > worst[i]:
                worst[i] = dist / tol
                why[i] = f"{mu[j]:.4g} with the alternative {what} ({dist:.3g} away, tolerance " \
                         f"{tol:.3g})"
            ok[i] &= dist <= tol
        for i in set(range(d)) - used_i:  # an alternative of lower dimension: no partner
            ok[i] = False
            why[i] = f"no partner with the alternative {what}"
            spread[i] = math.inf
    return ok, why, spread


def velocity_transport(y: np.ndarray, refs: np.ndarray, jac: np.ndarray, evolve: int,
                       local_dim: int, n: int = 2000) -> float:
    """Median relative error of ``J_i v_i ~ v_{i+e}``, velocities ``v = (y_{i+1} - y_{i-1}) / 2``.

    Small (< 0.2) when the series samples a flow finely enough for its local
    maps to carry the flow direction.

    Parameters
    ----------
    y : numpy.ndarray, shape (n, dim)
        Delay vectors.
    refs : numpy.ndarray of int
        Reference indices of the local maps.
    jac : numpy.ndarray, shape (len(refs), local_dim, local_dim)
        Their Jacobians.
    evolve : int
        Evolve time [samples].
    local_dim : int
        Local dimension (the newest ``local_dim`` coordinates).
    n : int, optional
        References used, evenly spread (default 2000).

    Returns
    -------
    float
        The median relative error; ``inf`` when no reference has both velocities.
    """
    yl = y[:, y.shape[1] - local_dim:]
    ok = np.flatnonzero((refs >= 1) & (refs + evolve + 1 < y.shape[0]))
    if ok.size == 0:
        return math.inf
    ok = ok[np.linspace(0, ok.size - 1, min(n, ok.size)).astype(np.int64)]
    r = refs[ok]
    v0 = (yl[r + 1] - yl[r - 1]) / 2
    v1 = (yl[r + evolve + 1] - yl[r + evolve - 1]) / 2
    pred = np.einsum("kij,kj->ki", jac[ok], v0)
    den = np.maximum(np.linalg.norm(v1, axis=1), 1e-300)
    return float(np.median(np.linalg.norm(pred - v1, axis=1) / den))


def prediction_test(xs: np.ndarray, emb, choice, refs: np.ndarray, errors: np.ndarray,
                    n_max: int = 5000) -> dict:
    """Local maps against the best linear autoregression, ``T_evol`` samples ahead.

    ``errors`` are the out-of-sample prediction errors of the local maps at
    ``refs`` (the newest coordinate of each reference's image); the linear
    predictor is scored on the same targets.

    Parameters
    ----------
    xs : numpy.ndarray, shape (n,)
        The (validated) series.
    emb : Embedding
        Its embedding (``dim``, ``lag``).
    choice : LocalMapChoice
        Settings of the local maps (``evolve`` is the horizon).
    refs : numpy.ndarray of int
        Reference indices.
    errors : numpy.ndarray
        Prediction errors of the local maps at ``refs``.
    n_max : int, optional
        At most this many references, evenly spread (default 5000).

    Returns
    -------
    dict
        ``horizon``, ``local_mse``, ``linear_mse``, ``ratio`` (``inf`` if the linear
        error is 0), ``z`` (paired z statistic of the squared-error differences),
        ``ar_order``, ``references``, ``variance``.
    """
    from symgait.lyapunov.prediction import fit_autoregression

    e = choice.evolve
    if refs.size > n_max:
        keep = np.linspace(0, refs.size - 1, n_max).astype(np.int64)
        refs, errors = refs[keep], errors[keep]
    t = refs + (emb.dim - 1) * emb.lag  # index of the newest coordinate of y_i
    window = (emb.dim - 1) * emb.lag + 1
    ar = fit_autoregression(xs, e, max(2, min(60, window)))
    keep = t >= ar.order - 1
    err_ar = ar.predict(xs, t[keep]) - xs[t[keep] + e]
    err_nl = errors[keep]
    d = err_nl**2 - err_ar**2
    mse_nl, mse_ar = float(np.mean(err_nl**2)), float(np.mean(err_ar**2))
    sd = float(np.std(d, ddof=1)) if d.size > 1 else math.inf
    z = float(np.mean(d) / (sd / math.sqrt(d.size))) if sd > 0 else (
        -math.inf if np.mean(d) < 0 else 0.0)
    return {"horizon": int(e), "local_mse": mse_nl, "linear_mse": mse_ar,
            "ratio": mse_nl / mse_ar if mse_ar > 0 else math.inf, "z": z,
            "ar_order": int(ar.order), "references": int(keep.sum()),
            "variance": float(np.var(xs))}


def classify(fwd: dict, rev: dict | None, local_dim: int) -> tuple[list[str], list[str]]:
    """Real / spurious / undecided per forward exponent (time reversal; module notes).

    Parameters
    ----------
    fwd : dict
        Forward run (:func:`accumulate`), with ``error`` and ``flow_transport``.
    rev : dict or None
        Time-reversed run, or None.
    local_dim : int
        Local dimension (unused: the dimension is that of ``fwd``).

    Returns
    -------
    status : list of str
        ``"real"``, ``"spurious"`` or ``"undecided"`` per exponent, largest first.
    why : list of str
        The reason of each.

    Examples
    --------
    >>> classify({"exponents": np.array([0.5]), "standard_errors": np.array([0.1])}, None, 1)[0]
    ['real']
    """
    lam, se = fwd["exponents"], fwd["standard_errors"]
    d = lam.size
    status = ["undecided"] * d
    why = ["no time-reversed spectrum (reverse=False)"] * d
    if d == 1:
        return ["real"], ["one-dimensional local map: no dimension for a spurious exponent"]
    lam1 = abs(float(lam[0]))
    if rev is not None:
        mu = -rev["exponents"][::-1]
        mse = rev["standard_errors"][::-1]
        ratio = rev["error"] / max(fwd["error"], 1e-300)
        r = 0.25 * max(1.0, 1.0 + math.log10(max(ratio, 1.0)))
        for dist, i, j in nearest_pairs(lam, mu):
            tol = max(SE_SIGMAS * math.hypot(se[i], mse[j]), r * abs(lam[i]), 0.1 * lam1)
            if dist <= tol:
                status[i], why[i] = "real", (f"time reversal: partner {mu[j]:.4g} within "
                                             f"{tol:.3g}")
            elif dist > 2 * tol:
                status[i], why[i] = "spurious", (f"time reversal: nearest partner {mu[j]:.4g} "
                                                 f"is {dist:.3g} away (> 2 x {tol:.3g})")
            else:
                why[i] = (f"time reversal: partner {mu[j]:.4g} is {dist:.3g} away, between "
                          f"{tol:.3g} and twice that")
    if fwd["flow_transport"] < 0.2:
        i0 = int(np.argmin(np.abs(lam)))
        if status[i0] != "real" and abs(lam[i0]) <= max(SE_SIGMAS * se[i0], 0.15 * lam1):
            status[i0] = "real"
            why[i0] = (f"the zero exponent of a flow (the local maps carry the velocity to "
                       f"{fwd['flow_transport']:.1%}; |lambda| <= max(3 SE, 0.15 lambda_1))")
    return status, why


def decide(fwd: dict, status: list[str], why: list[str], pred: dict, unfolded: bool,
           reversal_real: bool | None = None, alts: list | None = None
           ) -> tuple[str, list[str], list[str], list[str]]:
    """The chaos verdict (module notes); a non-chaotic series' positive exponents: undecided.

    Parameters
    ----------
    fwd : dict
        Forward run (:func:`accumulate`).
    status, why : list of str
        Classification per exponent (:func:`classify`).
    pred : dict
        Result of :func:`prediction_test`.
    unfolded : bool
        Whether false nearest neighbours unfolded the series.
    reversal_real : bool or None, optional
        Time reversal's verdict on the largest exponent (None: ``status[0] == "real"``).
    alts : list or None, optional
        ``(label, run)`` of :func:`alternative_runs`.

    Returns
    -------
    verdict : {"chaotic", "not clearly chaotic"}
    reasons : list of str
    status, why : list of str
        Updated copies.
    """
    lam, se = fwd["exponents"], fwd["standard_errors"]
    reasons = []
    sig = lam[0] > SE_SIGMAS * se[0]
    if not sig:
        reasons.append(f"largest exponent {lam[0]:.4g} is not positive by {SE_SIGMAS:g} "
                       f"standard errors ({se[0]:.2g})")
    for what, alt in alts or []:
        a, b = float(alt["exponents"][0]), float(alt["standard_errors"][0])
        if not a > SE_SIGMAS * b:
            reasons.append(f"with the alternative {what} the largest exponent {a:.4g} is not "
                           f"positive by {SE_SIGMAS:g} standard errors ({b:.2g})")
    if not (status[0] == "real" if reversal_real is None else reversal_real):
        reasons.append(f"largest exponent not confirmed real ({why[0]})")
    beats = pred["ratio"] < PREDICTION_RATIO and pred["z"] < -SE_SIGMAS
    if not beats:
        reasons.append("local maps do not predict clearly better than a linear "
                       f"AR({pred['ar_order']}) (mean squared error ratio {pred['ratio']:.3g}, "
                       f"z {pred['z']:.3g})")
    if not unfolded:
        reasons.append("false nearest neighbours did not unfold the series (noise-dominated or "
                       "high-dimensional)")
    status, why = list(status), list(why)
    if reasons:
        for i, v in enumerate(lam):
            if status[i] == "real" and v > 0:
                status[i], why[i] = "undecided", "positive, but the series is not clearly chaotic"
        return ("not clearly chaotic", reasons, *undecided_below(status, why))
    out = [f"largest exponent {lam[0]:.4g} +- {se[0]:.2g} > 0, confirmed by time "
           "reversal" + (f" and positive under {len(alts)} alternative setting(s)" if alts
                         else "") + "; local maps predict better than a linear AR "
           f"(mean squared error ratio {pred['ratio']:.3g})"]
    if status[0] != "real":
        out.append(f"but the value of the largest exponent is undecided ({why[0]})")
    return "chaotic", out, status, why


def thesis_fit(dim: int, order: int, lag: int) -> dict:
    """Keyword arguments of :func:`series_spectrum` for the thesis's method (chapter 5).

    Local dimension = embedding dimension, ``2 n_parameters + 2`` neighbours,
    Theiler window ``lag`` (0 for ``lag = 1``), plain least squares
    (``ridge = 0``), no time reversal, one chain of references: the settings of Tables 5.2-5.4 and
    of this package before the choices were made from the data.

    Parameters
    ----------
    dim : int
        Embedding (and local) dimension.
    order : int
        Order of the local maps.
    lag : int
        Delay [samples].

    Returns
    -------
    dict
        Keyword arguments for :func:`series_spectrum`.

    Examples
    --------
    >>> kw = thesis_fit(2, 2, 1)
    >>> kw["neighbours"], kw["theiler"], kw["ridge"], kw["chains"]
    (12, 0, 0.0, 1)
    """
    return {"dim": int(dim), "local_dim": int(dim), "order": int(order), "lag": int(lag),
            "neighbours": 2 * n_parameters(dim, order) + 2,
            "theiler": 0 if lag == 1 else int(lag), "ridge": 0.0, "reverse": False,
            "chains": 1}


def local_jacobians(y: np.ndarray, evolve: int = 1, order: int = 2,
                    neighbours: int | None = None, theiler: int = 0,
                    stride: int | None = None, cond_max: float | None = None,
                    return_info: bool = False, ridge: float = 0.0) -> tuple[np.ndarray, ...]:
    """Local Jacobians ``J_i`` of the map ``y_i -> y_{i+evolve}`` in the full embedding.

    Parameters
    ----------
    y : ndarray, shape (n, d)
        Embedded trajectory.
    evolve, order : int
        Evolving time (samples) and Taylor order.
    neighbours : int, optional
        Neighbours per fit (default ``2 * n_parameters + 2``).
    theiler : int
        Temporal exclusion window.
    stride : int, optional
        Spacing of the references (default ``evolve``).
    cond_max : float, optional
        Refit degenerate designs at a lower order.
    return_info : bool
        Also return the order fitted per reference.
    ridge : float
        Ridge weight (default 0: plain least squares, the thesis's fit).

    Returns
    -------
    jacobians : ndarray, shape (K, d, d)
    refs : ndarray of int
    orders : ndarray of int
        Only with ``return_info``.

    Examples
    --------
    >>> from symgait.lyapunov.systems import SYSTEMS
    >>> jac, refs = local_jacobians(delay_embed(SYSTEMS["henon"].series(2000), 2, 1))
    >>> jac.shape[1:], bool(np.allclose(jac[:, 1, 0], 0.3))  # row 2: x_{n+1} = ... + 0.3 x_{n-1}
    ((2, 2), True)
    """
    y = np.asarray(y, dtype=float)
    n, d = y.shape
    k = neighbours if neighbours is not None else 2 * n_parameters(d, order) + 2
    stride = evolve if stride is None else stride
    refs = np.arange(0, n - evolve, stride)
    nb = neighbours_of(y, refs, k, theiler, n - evolve)
    fits = fit_local_maps(y, refs, nb, evolve, order, d, ridge=ridge, cond_max=cond_max)
    if return_info:
        return fits.jacobians, refs, fits.orders
    return fits.jacobians, refs


neighbours_of = neighbours
