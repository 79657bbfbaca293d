"""The time-series validation suite: our defaults against nolds and the exact-Jacobian truth.

For a :class:`~symgait.lyapunov.systems.System`, a series length and a
noise level, :func:`validate` runs :func:`~symgait.lyapunov.timeseries.series_spectrum`
and :func:`~symgait.lyapunov.divergence.divergence` with their defaults,
optionally ``nolds.lyap_e`` and ``nolds.lyap_r`` with theirs, and compares
each with two referees computed from the exact Jacobians of the generating
system (:mod:`~symgait.lyapunov.referees`): the ensemble spectrum (the
system's exponents) and the spectrum along the very stretch of trajectory
that was sampled (the finite-time value the series can show).

The bar of issue 10 (noise-free, 20000 samples), per system:

* ``lambda_1`` within 5 % of the ensemble truth;
* two-dimensional maps: the negative exponent within 10 %;
* flows: an exponent within ``0.15 lambda_1`` of zero;
* no spurious exponent among the reported ``exponents``: at most as many
  as the system's dimension, each within ``0.3 |lambda| + 0.15 lambda_1``
  of a distinct true exponent.

Examples
--------
>>> from symgait.lyapunov.systems import SYSTEMS
>>> row = validate(SYSTEMS["henon"], 3000)
>>> row.passes, round(row.errors["lambda1"], 2)
(True, 0.0)
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np

from symgait.results import Result

BAR = {"lambda1": 0.05, "negative": 0.10, "zero": 0.15}
"""Issue 10's accuracy bar (relative errors; the zero exponent relative to lambda_1)."""


@dataclass(frozen=True)
class ValidationRow(Result):
    """One system, length and noise level: ours, nolds, the truths and the errors.

    Attributes
    ----------
    system, kind : str
    n : int
    noise : float
    truth, along : list of float
        Ensemble and along-the-series exact-Jacobian spectra.
    ours : list of float
        Our ``exponents`` (judged real).
    ours_all : list of float
        All our exponents (``local_dim`` of them).
    classification : list of str
    verdict : str
    divergence : float
        Our Rosenstein estimate of lambda_1.
    nolds_e, nolds_r : list of float or float or None
        ``nolds.lyap_e`` spectrum and ``nolds.lyap_r`` (their defaults), per unit time.
    errors : dict
        ``lambda1``, ``negative`` (2-D maps), ``zero`` (flows), ``spurious``
        (count) for ours against the ensemble truth; ``*_along`` the same
        against the along-series truth; ``nolds_e_*``, ``nolds_r_lambda1``,
        ``divergence_lambda1``; ``violations``: wrong reported values
        (:func:`answer_errors`; 0 = within the bar or abstained).
    passes : bool
        Our result meets :data:`BAR` against the ensemble truth.
    embedding : dict
    seconds : dict
        Wall times of ours and nolds.
    reliable : bool
        The method's own flag (:attr:`~symgait.lyapunov.timeseries.SeriesSpectrum.reliable`).
    outcome : str
        :func:`outcome`: ``"meets"``, ``"flagged"``, ``"warned"``, ``"partial"`` or
        ``"wrong"``.
    precision : float
        Our stated relative uncertainty of lambda_1 (2 SE + setting spread).
    """

    system: str
    kind: str
    n: int
    noise: float
    truth: list
    along: list
    ours: list
    ours_all: list
    classification: list
    verdict: str
    divergence: float
    nolds_e: list | None
    nolds_r: float | None
    errors: dict
    passes: bool
    embedding: dict = field(default_factory=dict)
    seconds: dict = field(default_factory=dict)
    reliable: bool = True
    outcome: str = ""
    precision: float = math.inf


def spectrum_errors(est: list[float], truth: list[float], kind: str, dim: int) -> dict:
    """Errors of an estimated spectrum ``est`` (largest first) against ``truth``.

    ``lambda1``: relative error of the largest; ``negative`` (2-D maps):
    relative error of the smallest against the true negative exponent;
    ``zero`` (flows): ``min |lambda| / lambda_1``; ``spurious``: estimated
    exponents left without a true partner within ``0.3 |lambda_true| +
    0.15 lambda_1`` (greedy one-to-one), plus any beyond the system's dimension.

    Parameters
    ----------
    est : list of float
        Estimated exponents, largest first (may be empty).
    truth : list of float
        True exponents, largest first; ``truth[0] != 0``.
    kind : {"map", "flow"}
        Kind of the generating system.
    dim : int
        Its dimension.

    Returns
    -------
    dict
        ``lambda1`` (float), ``negative`` and ``zero`` (float or None where they do
        not apply; ``inf`` for a missing exponent) and ``spurious`` (int).

    Examples
    --------
    >>> spectrum_errors([0.4, -1.7, -9.0], [0.42, -1.62], "map", 2)["spurious"]
    1
    """
    lam1 = truth[0]
    out: dict = {}
    if not est:
        return {"lambda1": math.inf, "negative": math.inf if kind == "map" and dim == 2 else None,
                "zero": math.inf if kind == "flow" else None, "spurious": 0}
    out["lambda1"] = abs(est[0] - lam1) / abs(lam1)
    out["negative"] = (abs(min(est) - truth[1]) / abs(truth[1])
                       if kind == "map" and dim == 2 and len(est) >= 2 else
                       (math.inf if kind == "map" and dim == 2 else None))
    out["zero"] = min(abs(v) for v in est) / abs(lam1) if kind == "flow" else None
    free = list(truth)
    spurious = 0
    pairs = sorted(((abs(e - t), i, j) for i, e in enumerate(est) for j, t in enumerate(truth)))
    used_i, used_j = set(), set()
    for dist, i, j in pairs:
        if i in used_i or j in used_j:
            continue
        if dist <= 0.3 * abs(truth[j]) + 0.15 * abs(lam1):
            used_i.add(i)
            used_j.add(j)
    spurious = len(est) - len(used_i)
    del free
    out["spurious"] = int(spurious)
    return out


def answer_errors(est: list[float], truth: list[float], kind: str, dim: int) -> dict:
    """What is wrong in what was *reported* (a missing exponent is not wrong, a false one is).

    ``lambda1``: the first reported exponent is more than 5 % off the true
    lambda_1; ``negative`` (2-D maps, two reported): the smaller is more than
    10 % off; ``zero`` (flows, two or more reported): none within
    ``0.15 lambda_1`` of zero; ``spurious``: as in :func:`spectrum_errors`.
    ``violations`` counts them: 0 means the method answered within the bar or
    abstained.

    Parameters
    ----------
    est : list of float
        Reported exponents, largest first (empty: the method abstained).
    truth : list of float
        True exponents, largest first.
    kind : {"map", "flow"}
        Kind of the generating system.
    dim : int
        Its dimension.

    Returns
    -------
    dict
        ``lambda1``, ``negative``, ``zero`` (bool), ``spurious`` and ``violations`` (int).

    Examples
    --------
    >>> answer_errors([], [0.42, -1.62], "map", 2)["violations"]
    0
    >>> answer_errors([0.5], [0.42, -1.62], "map", 2)["violations"]
    1
    """
    if not est:
        return {"lambda1": False, "negative": False, "zero": False, "spurious": 0,
                "violations": 0}
    err = spectrum_errors(est, truth, kind, dim)
    out = {"lambda1": bool(err["lambda1"] > BAR["lambda1"]),
           "negative": bool(kind == "map" and dim == 2 and len(est) >= 2 and
                            err["negative"] > BAR["negative"]),
           "zero": bool(kind == "flow" and len(est) >= 2 and err["zero"] > BAR["zero"]),
           "spurious": int(err["spurious"])}
    out["violations"] = int(out["lambda1"] + out["negative"] + out["zero"] + out["spurious"])
    return out


def chaotic_truth(truth: list[float]) -> bool:
    """Whether the true lambda_1 is positive beyond 1 % of the largest |exponent|.

    Otherwise (a periodic or quasi-periodic orbit, e.g. a random parameter
    draw in a window) the right answer is the verdict "not clearly chaotic",
    and a "chaotic" verdict is the wrong one.

    Parameters
    ----------
    truth : list of float
        True exponents, largest first (not all zero).

    Returns
    -------
    bool

    Examples
    --------
    >>> chaotic_truth([0.42, -1.62]), chaotic_truth([-0.0006, -0.35])
    (True, False)
    """
    return truth[0] > 0.01 * max(abs(v) for v in truth)


def outcome(passes: bool, reliable: bool, violations: int, warned: bool = False) -> str:
    """What a user got: the bar met, an honest refusal, a right partial answer, or a wrong one.

    ``"meets"``: the whole bar holds; ``"flagged"``: not met, and the method
    said it is not reliable (``reliable`` false); ``"warned"``: reliable, a
    reported value outside the bar, and the result warned that lambda_1 is
    not determined to 5 % (``warned``); ``"partial"``: reliable,
    every reported value right (``violations`` 0) but something the bar asks
    for is missing (undecided); ``"wrong"``: reliable and a reported value is
    outside the bar -- a confident wrong answer, the failure.

    Parameters
    ----------
    passes : bool
        The whole bar holds (:func:`meets_bar`).
    reliable : bool
        The result's own reliability flag.
    violations : int
        Wrong reported values (:func:`answer_errors`).
    warned : bool, optional
        The result warned that lambda_1 is not determined to 5 %.

    Returns
    -------
    {"meets", "flagged", "warned", "partial", "wrong"}

    Examples
    --------
    >>> outcome(False, False, 1), outcome(False, True, 1), outcome(True, True, 0)
    ('flagged', 'wrong', 'meets')
    >>> outcome(False, True, 1, warned=True), outcome(False, True, 0)
    ('warned', 'partial')
    """
    if passes:
        return "meets"
    if not reliable:
        return "flagged"
    if not violations:
        return "partial"
    return "warned" if warned else "wrong"


def meets_bar(err: dict) -> bool:
    """Whether errors from :func:`spectrum_errors` meet :data:`BAR` (and nothing is spurious).

    Parameters
    ----------
    err : dict
        Result of :func:`spectrum_errors`.

    Returns
    -------
    bool

    Examples
    --------
    >>> meets_bar(spectrum_errors([0.42, -1.62], [0.42, -1.62], "map", 2))
    True
    """
    ok = err["lambda1"] <= BAR["lambda1"] and err["spurious"] == 0
    if err.get("negative") is not None:
        ok = ok and err["negative"] <= BAR["negative"]
    if err.get("zero") is not None:
        ok = ok and err["zero"] <= BAR["zero"]
    return bool(ok)


def validate(system, n: int, noise: float = 0.0, seed: int = 1, nolds: bool = False
             ) -> ValidationRow:
    """Run our defaults (and optionally nolds) on one series of ``system`` (module notes).

    Results are memoised per process (the checks and the report share them).

    Parameters
    ----------
    system : System or str
        A system or its name in :data:`~symgait.lyapunov.systems.SYSTEMS`.
    n : int
        Samples.
    noise : float
        Measurement noise, a fraction of the series' standard deviation.
    seed : int
        Seed of the noise.
    nolds : bool
        Also run ``nolds.lyap_e`` and ``nolds.lyap_r`` with their defaults (slow:
        seconds per series).

    Returns
    -------
    ValidationRow
    """
    name = system if isinstance(system, str) else system.name
    return _validate(name, int(n), float(noise), int(seed), bool(nolds))


@functools.lru_cache(maxsize=256)
def _validate(name: str, n: int, noise: float, seed: int, nolds: bool) -> ValidationRow:
    import time

    from symgait.lyapunov.divergence import divergence
    from symgait.lyapunov.referees import (
        along_series_spectrum,
        nolds_lyap_e,
        nolds_lyap_r,
        truth_spectrum,
    )
    from symgait.lyapunov.systems import SYSTEMS
    from symgait.lyapunov.timeseries import series_spectrum

    system = SYSTEMS[name]
    x = system.series(n, noise=noise, seed=seed)
    truth = truth_spectrum(system)
    along = along_series_spectrum(system, n)
    t0 = time.perf_counter()
    res = series_spectrum(x, dt=system.dt)
    t1 = time.perf_counter()
    div = divergence(x, dt=system.dt)
    t2 = time.perf_counter()
    ours = [float(v) for v in res.exponents]
    err = spectrum_errors(ours, truth, system.kind, system.dim)
    for k, v in spectrum_errors(ours, along, system.kind, system.dim).items():
        err[f"{k}_along"] = v
    err["violations"] = answer_errors(ours, truth, system.kind, system.dim)["violations"]
    err["divergence_lambda1"] = abs(div.rosenstein_exponent - truth[0]) / abs(truth[0])
    ne = nr = None
    secs = {"ours": t1 - t0, "divergence": t2 - t1}
    if nolds:
        t = time.perf_counter()
        ne = [float(v) / system.dt for v in nolds_lyap_e(x)]
        secs["nolds_e"] = time.perf_counter() - t
        t = time.perf_counter()
        nr = nolds_lyap_r(x) / system.dt
        secs["nolds_r"] = time.perf_counter() - t
        e = spectrum_errors(ne, truth, system.kind, system.dim)
        for k in ("lambda1", "negative", "zero"):
            err[f"nolds_e_{k}"] = e[k]
        err["nolds_r_lambda1"] = abs(nr - truth[0]) / abs(truth[0])
    emb = {k: res.embedding[k] for k in ("dim", "lag", "local_dim", "order", "neighbours",
                                         "evolve", "theiler")}
    passes = noise == 0 and meets_bar(err)
    if not chaotic_truth(truth):  # a regular orbit: right is "not clearly chaotic"
        err["violations"] = int(res.verdict == "chaotic")
        passes = noise == 0 and res.verdict != "chaotic"
    return ValidationRow(system.name, system.kind, int(n), float(noise), truth, along, ours,
                         [float(v) for v in res.all_exponents], list(res.classification),
                         res.verdict, float(div.rosenstein_exponent), ne, nr, err,
                         passes, emb, secs, res.reliable,
                         outcome(passes, res.reliable, err["violations"], bool(res.warnings)),
                         float(res.precision))


def _pct(v: float | None) -> str:
    if v is None:
        return ""
    return "inf" if not math.isfinite(v) else f"{100 * v:.1f}"


def table_markdown(rows: list[ValidationRow], nolds: bool = True) -> str:
    """Markdown table: per system, truth, ours, nolds and the errors (%).

    Parameters
    ----------
    rows : list of ValidationRow
        Rows of :func:`run_suite`.
    nolds : bool, optional
        Add the four columns of nolds' estimates (default True).

    Returns
    -------
    str
        Markdown table, one line per row.
    """
    head = ("| system | N | noise | truth (ensemble) | along the series | ours (real) | "
            "verdict | err lambda_1 % | err neg. (maps) % | zero / lambda_1 % (flows) | "
            "spurious | reliable | +- lambda_1 % | outcome | wrong reported | Rosenstein err % |")
    sep = "|---" * 16 + "|"
    if nolds:
        head += " nolds.lyap_e | err lambda_1 % | err neg./zero % | nolds.lyap_r err % |"
        sep += "---|---|---|---|"
    lines = [head, sep]
    for r in rows:
        e = r.errors
        fmt = ", ".join
        cells = [r.system, str(r.n), f"{100 * r.noise:g} %",
                 fmt(f"{v:.4g}" for v in r.truth), fmt(f"{v:.4g}" for v in r.along),
                 fmt(f"{v:.4g}" for v in r.ours) or "none", r.verdict, _pct(e["lambda1"]),
                 _pct(e["negative"]), _pct(e["zero"]), str(e["spurious"]),
                 "yes" if r.reliable else "no", _pct(r.precision),
                 r.outcome if r.noise == 0 else "",
                 str(e.get("violations", "")), _pct(e["divergence_lambda1"])]
        if nolds:
            if r.nolds_e is not None:
                other = e["nolds_e_negative"] if e["nolds_e_negative"] is not None else \
                    e["nolds_e_zero"]
                cells += [fmt(f"{v:.3g}" for v in r.nolds_e), _pct(e["nolds_e_lambda1"]),
                          _pct(other), _pct(e["nolds_r_lambda1"])]
            else:
                cells += ["", "", "", ""]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def outcome_counts(rows: list[ValidationRow]) -> dict[str, int]:
    """How many rows have each :func:`outcome`.

    Parameters
    ----------
    rows : list of ValidationRow
        Rows of :func:`run_suite`.

    Returns
    -------
    dict of str to int
        Count per outcome (rows with another outcome are not counted).

    Examples
    --------
    >>> outcome_counts([])
    {'meets': 0, 'flagged': 0, 'warned': 0, 'partial': 0, 'wrong': 0}
    """
    out = dict.fromkeys(("meets", "flagged", "warned", "partial", "wrong"), 0)
    for r in rows:
        if r.outcome in out:
            out[r.outcome] += 1
    return out


def run_suite(names, n: int, noises=(0.0,), nolds: bool = False) -> list[ValidationRow]:
    """:func:`validate` for every system name, noise level (and seed 1).

    Parameters
    ----------
    names : iterable of str
        System names of :mod:`symgait.lyapunov.systems`.
    n : int
        Series length [samples].
    noises : iterable of float, optional
        Relative measurement-noise levels (default ``(0.0,)``).
    nolds : bool, optional
        Also run nolds' estimators (needs the ``bench`` extra).

    Returns
    -------
    list of ValidationRow
        One row per system and noise level, systems outermost.
    """
    return [validate(k, int(n), float(s), 1, bool(nolds)) for k in names for s in noises]


def error_matrix(rows: list[ValidationRow]) -> dict[str, np.ndarray]:
    """Per row: our, nolds.lyap_e's and nolds.lyap_r's lambda_1 errors and the second ones.

    Parameters
    ----------
    rows : list of ValidationRow
        Rows of :func:`run_suite`.

    Returns
    -------
    dict of str to numpy.ndarray
        ``ours_l1``, ``ours_l2``, ``nolds_e_l1``, ``nolds_e_l2``, ``nolds_r_l1`` and
        ``div_l1``, one value per row (NaN where not computed).

    Examples
    --------
    >>> error_matrix([])["ours_l1"].shape
    (0,)
    """
    def g(r, k):
        v = r.errors.get(k)
        return np.nan if v is None else float(v)

    return {"ours_l1": np.array([g(r, "lambda1") for r in rows]),
            "ours_l2": np.array([g(r, "negative") if r.kind == "map" else g(r, "zero")
                                 for r in rows]),
            "nolds_e_l1": np.array([g(r, "nolds_e_lambda1") for r in rows]),
            "nolds_e_l2": np.array([g(r, "nolds_e_negative") if r.kind == "map" else
                                    g(r, "nolds_e_zero") for r in rows]),
            "nolds_r_l1": np.array([g(r, "nolds_r_lambda1") for r in rows]),
            "div_l1": np.array([g(r, "divergence_lambda1") for r in rows])}
