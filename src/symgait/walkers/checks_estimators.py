"""Checks of seed 000's walking-model study: the 300-stride "actual" multipliers and the claims.

Everything is measured against the exact multipliers (eigenvalues of the AD
Jacobian) on the five-link biped (10-D, like the thesis's model) at noise
SD 1e-3 per component and stride, 60 seeded replications.  Referees,
computed in the check:

* the linear map ``X_{k+1} = J X_k + e_k`` with the exact Jacobian ``J``,
  simulated independently (:func:`symgait.floquet.montecarlo.simulate`, 1000
  replications, the same start and noise law): every statistic of a claim is
  computed on it too, so a walker number that is an artefact of our strides
  (or of the nonlinearity) would show as a disagreement;
* the first-order (delta-method) bias law of the largest modulus under least
  squares (:func:`symgait.floquet.eigvec.delta_method_bias`: Nicholls-Pope
  bias of ``J_hat`` plus the curvature term), against that linear map.

The claim statistics are stored in the results (``closed_form``: the
walker's ``{"effect", "se"}``, ``numeric``: the referee's), from which
:mod:`symgait.walkers.coverage` decides each claim's verdict.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from symgait.verify.checks import CheckResult, check
from symgait.walkers.printed import ACTUAL_STRIDES

MODEL = "walkers"
#: Walker, noise SD, replications and seed of the checks.
WALKER, NOISE, REPS, SEED = "fivelink", 1e-3, 60, 7100
REF_REPS = 1000
#: Strides at which the claims are tested (averaged over these).
CLAIM_MS = (20, 50, 100)
#: Agreement of walker and referee, in standard errors of their difference.
Z_TOL = 4.0


@dataclass(frozen=True)
class Effect:
    """A Monte Carlo statistic and its standard error."""

    value: float
    se: float

    def as_json(self) -> dict[str, float]:
        """``{"effect": value, "se": se}``."""
        return {"effect": float(self.value), "se": float(self.se)}

    @property
    def z(self) -> float:
        """``value / se`` (0 for an exact zero, +-inf for an exact nonzero value)."""
        if self.se > 0:
            return self.value / self.se
        return 0.0 if self.value == 0 else math.copysign(math.inf, self.value)


def mean_effect(per_rep: np.ndarray) -> Effect:
    """Mean of per-replication values and its standard error.

    Parameters
    ----------
    per_rep : array_like, shape (n,)
        One value per replication, n >= 2.

    Returns
    -------
    Effect
        Mean and standard error ``sd / sqrt(n)``.

    Examples
    --------
    >>> mean_effect([1.0, 3.0])
    Effect(value=2.0, se=1.0)
    """
    v = np.asarray(per_rep, float)
    return Effect(float(v.mean()), float(v.std(ddof=1) / math.sqrt(len(v))))


def statistic(spec: str, X: np.ndarray, M: int, stat: str) -> np.ndarray:
    """Per-replication mean or maximum estimated modulus from the first ``M`` strides.

    Parameters
    ----------
    spec : str
        Estimator, ``method`` or ``method/correction``.
    X : numpy.ndarray, shape (reps, >= M, d)
        Stride data.
    M : int
        Strides used.
    stat : {"mean", "max"}
        Statistic of the moduli (any value other than ``"mean"``: max).

    Returns
    -------
    numpy.ndarray, shape (reps,)

    Examples
    --------
    >>> X = np.random.default_rng(0).normal(size=(5, 40, 2))
    >>> statistic("yw", X, 20, "max").shape
    (5,)
    """
    mods = moduli(spec, X, M)
    return mods.mean(axis=-1) if stat == "mean" else mods.max(axis=-1)


_MODULI: dict[tuple[str, int, int], tuple[np.ndarray, np.ndarray]] = {}
#: Most entries kept in :data:`_MODULI` (the oldest go first): a long session stays bounded.
MODULI_KEPT = 64


def moduli(spec: str, X: np.ndarray, M: int) -> np.ndarray:
    """Estimated moduli ``(reps, d)``, computed once per estimator, series and ``M``.

    Parameters
    ----------
    spec : str
        Estimator, ``method`` or ``method/correction``.
    X : numpy.ndarray, shape (reps, >= M, d)
        Stride data (cached by identity: do not modify it in place).
    M : int
        Strides used.

    Returns
    -------
    numpy.ndarray, shape (reps, d)
    """
    from symgait.walkers.truth import estimates

    key = (spec, id(X), int(M))
    if key not in _MODULI or _MODULI[key][0] is not X:
        while len(_MODULI) >= MODULI_KEPT:
            del _MODULI[next(iter(_MODULI))]
        _MODULI[key] = (X, np.abs(estimates(spec, X[:, :M, :])))
    return _MODULI[key][1]


def bias_effect(spec: str, X: np.ndarray, exact: float, stat: str,
                Ms: Sequence[int] = CLAIM_MS) -> Effect:
    """Bias of the statistic against the exact value, averaged over ``Ms``.

    Parameters
    ----------
    spec : str
        Estimator.
    X : numpy.ndarray, shape (reps, >= max(Ms), d)
        Stride data.
    exact : float
        Exact value of the statistic.
    stat : {"mean", "max"}
        Statistic of the moduli.
    Ms : sequence of int, optional
        Strides per estimate (default :data:`CLAIM_MS`).

    Returns
    -------
    Effect

    Examples
    --------
    >>> X = np.random.default_rng(0).normal(size=(5, 100, 2))   # white noise: exact moduli 0
    >>> e = bias_effect("yw", X, 0.0, "mean")
    >>> bool(e.value > 0 and e.se > 0)
    True
    """
    return mean_effect(np.mean([statistic(spec, X, M, stat) for M in Ms], axis=0) - exact)


def abs_bias_gap(a: str, b: str, X: np.ndarray, exact: float, stat: str,
                 Ms: Sequence[int] = CLAIM_MS) -> Effect:
    """``|bias_a| - |bias_b|`` averaged over ``Ms`` (paired: the same series; delta method).

    Parameters
    ----------
    a, b : str
        The two estimators.
    X : numpy.ndarray, shape (reps, >= max(Ms), d)
        Stride data.
    exact : float
        Exact value of the statistic.
    stat : {"mean", "max"}
        Statistic of the moduli.
    Ms : sequence of int, optional
        Strides per estimate (default :data:`CLAIM_MS`).

    Returns
    -------
    Effect
        Negative when ``a`` is the less biased.
    """
    gaps, infl = [], []
    for M in Ms:
        va, vb = statistic(a, X, M, stat), statistic(b, X, M, stat)
        sa, sb = np.sign(va.mean() - exact), np.sign(vb.mean() - exact)
        gaps.append(abs(va.mean() - exact) - abs(vb.mean() - exact))
        infl.append(sa * (va - va.mean()) - sb * (vb - vb.mean()))
    psi = np.mean(infl, axis=0)
    return Effect(float(np.mean(gaps)), float(psi.std(ddof=1) / math.sqrt(len(psi))))


def independent_gap(x: Effect, y: Effect) -> Effect:
    """``x - y`` of two independent estimates.

    Parameters
    ----------
    x, y : Effect
        Independent estimates.

    Returns
    -------
    Effect
        Difference, standard errors added in quadrature.

    Examples
    --------
    >>> independent_gap(Effect(3.0, 3.0), Effect(1.0, 4.0))
    Effect(value=2.0, se=5.0)
    """
    return Effect(x.value - y.value, math.hypot(x.se, y.se))


@functools.lru_cache(maxsize=3)
def check_series(kind: str) -> tuple[np.ndarray, Any]:
    """The checks' stride data and gait: ``"normal"`` (300 strides), ``"lognormal"`` (100,
    independent draws) or ``"high"`` (100, the normal draws at sqrt(2) x the noise).

    Parameters
    ----------
    kind : {"normal", "lognormal", "high"}
        Which data (any other value: ``"high"``).

    Returns
    -------
    X : numpy.ndarray, shape (reps, strides, d)
        Noisy stride data.
    gait : object
        The gait behind them (exact multipliers).
    """
    from symgait.walkers.estimator_study import HIGH_NOISE_FACTOR, SEED_STEP
    from symgait.walkers.truth import walker_data

    if kind == "normal":
        return walker_data(WALKER, 300, noise=NOISE, reps=REPS, seed=SEED)
    if kind == "lognormal":
        return walker_data(WALKER, max(CLAIM_MS), noise=NOISE, dist="lognormal", reps=REPS,
                           seed=SEED + SEED_STEP)
    return walker_data(WALKER, max(CLAIM_MS), noise=NOISE * HIGH_NOISE_FACTOR, reps=REPS,
                       seed=SEED)


def walker_series() -> dict[str, Any]:
    """All three series of :func:`check_series` and the gait."""
    out: dict[str, Any] = {k: check_series(k)[0] for k in ("normal", "lognormal", "high")}
    out["gait"] = check_series("normal")[1]
    return out


@functools.lru_cache(maxsize=1)
def linear_series() -> dict[str, np.ndarray]:
    """The referee: the linear map with the exact Jacobian, normal (300) and lognormal (100)."""
    from symgait.floquet.montecarlo import simulate

    J = check_series("normal")[1].jacobian
    normal = simulate(J, 300, REF_REPS, cov=NOISE ** 2, seed=SEED + 1)
    return {"normal": normal, "high": normal[:, :max(CLAIM_MS)] * math.sqrt(2),
            "lognormal": simulate(J, max(CLAIM_MS), REF_REPS, noise="lognormal",
                                  cov=NOISE ** 2, seed=SEED + 2)}


def _result(name: str, text: str, ours: Effect, ref: Effect, tol: float = Z_TOL
            ) -> CheckResult:
    gap = independent_gap(ours, ref)
    return CheckResult(f"walkers.{WALKER}.{name}", MODEL, text, ours.as_json(), ref.as_json(),
                       abs(gap.value) / gap.se, tol)


def actual_results() -> list[CheckResult]:
    """The thesis's "actual" procedure: Yule-Walker estimates from 300 noisy strides."""
    from symgait.floquet.eigvec import delta_method_bias
    from symgait.floquet.var_bias import stationary_covariance

    w, lin = walker_series(), linear_series()
    gait = w["gait"]
    ex = np.abs(gait.multipliers)
    out = []
    for stat, e in (("mean", ex.mean()), ("max", ex.max())):
        ours = mean_effect(statistic("yw", w["normal"], 300, stat) - e)
        ref = mean_effect(statistic("yw", lin["normal"], 300, stat) - e)
        out.append(_result(f"actual300_{stat}", f"{WALKER}: Yule-Walker estimate of the {stat} "
                           f"multiplier modulus from 300 noisy strides (the thesis's 'actual' "
                           f"procedure) minus the exact {e:.4f}: walker ({REPS} series) vs the "
                           f"linear map with the exact Jacobian ({REF_REPS}); error in SE",
                           ours, ref))
    G = NOISE ** 2 * np.eye(len(ex))
    law = delta_method_bias(lambda A: np.array([np.abs(np.linalg.eigvals(A)).max()]),
                            gait.jacobian, G, 299, known_mean=False)
    ref = mean_effect(statistic("yw", lin["normal"], 300, "max") - ex.max())
    out.append(CheckResult(f"walkers.{WALKER}.actual300_max_law", MODEL,
                           f"{WALKER}: bias of the 300-stride Yule-Walker largest modulus, "
                           f"linear map ({REF_REPS} series) vs the first-order bias law (delta "
                           "method, N = 299, mean removed); error in SE beyond a 30 % allowance "
                           "for the O(1/N^2) remainder", ref.as_json(), float(law.bias[0]),
                           max(abs(ref.value - law.bias[0]) - 0.3 * abs(law.bias[0]), 0.0)
                           / ref.se, 3.0))
    sw = statistic("yw", w["normal"], 300, "max").std(ddof=1)
    sr = statistic("yw", lin["normal"], 300, "max").std(ddof=1)
    Sigma = np.kron(G, np.linalg.inv(stationary_covariance(gait.jacobian, G)))
    asym = float(np.sqrt(law.gradient[:, 0] @ Sigma @ law.gradient[:, 0] / 299))
    v = statistic("yw", lin["normal"], 300, "max")
    kurt = float(np.mean((v - v.mean()) ** 4) / np.var(v) ** 2)
    # SE of log(SD) of a sample with kurtosis k: sqrt((k - 1) / (4 (n - 1)))
    se_log = math.sqrt((kurt - 1) / 4 * (1 / (REPS - 1) + 1 / (REF_REPS - 1)))
    out.append(CheckResult(f"walkers.{WALKER}.actual300_spread", MODEL,
                           f"{WALKER}: SD of one 300-stride Yule-Walker estimate of the largest "
                           f"modulus, walker vs the linear map (asymptotic law {asym:.4f}); "
                           f"error: |log ratio| in SE (kurtosis {kurt:.2f})", float(sw), float(sr),
                           abs(math.log(sw / sr)) / se_log, Z_TOL))
    return out


def claim_results() -> list[CheckResult]:
    """The text's claims about the walking model, on the walker and on the linear referee."""
    w, lin = walker_series(), linear_series()
    ex = np.abs(w["gait"].multipliers)
    exact = {"mean": float(ex.mean()), "max": float(ex.max())}
    ms = ", ".join(map(str, CLAIM_MS))
    out = []
    for stat in ("mean", "max"):
        e = exact[stat]
        for other in ("yw", "burg"):
            out.append(_result(f"claim_vaah_vs_{other}_{stat}", f"{WALKER}, normal noise: "
                               f"|bias| of VAAH minus |bias| of {other} ({stat} modulus, "
                               f"M = {ms}, paired; < 0: VAAH reduces it): walker vs linear map; "
                               "error in SE", abs_bias_gap("vaah", other, w["normal"], e, stat),
                               abs_bias_gap("vaah", other, lin["normal"], e, stat)))
        gap = {k: independent_gap(bias_effect("vaah", d["lognormal"], e, stat),
                                  bias_effect("vaah", d["normal"], e, stat))
               for k, d in (("w", w), ("l", lin))}
        out.append(_result(f"claim_distribution_{stat}", f"{WALKER}: VAAH bias ({stat} "
                           f"modulus, M = {ms}) under lognormal minus under normal noise "
                           "(independent series): walker vs linear map; error in SE",
                           gap["w"], gap["l"]))
        paired = mean_effect(np.mean([statistic("vaah", w["high"], M, stat)
                                      - statistic("vaah", w["normal"], M, stat)
                                      for M in CLAIM_MS], axis=0))
        scaled = mean_effect(np.mean([statistic("vaah", lin["high"], M, stat)
                                      - statistic("vaah", lin["normal"], M, stat)
                                      for M in CLAIM_MS], axis=0))
        out.append(_result(f"claim_noise_level_{stat}", f"{WALKER}: VAAH {stat} modulus at "
                           "noise SD x sqrt 2 minus at the base level (variance doubled, same "
                           f"draws, M = {ms}): walker vs the linear map, where every estimator "
                           "is scale invariant; error in SE", paired, scaled))
        for spec in ("vaah", "yw"):
            out.append(_result(f"claim_high_noise_{spec}_{stat}", f"{WALKER}: {spec} bias of "
                               f"the {stat} modulus at the higher noise (M = {ms}) against the "
                               f"exact {e:.4f}: walker vs linear map; error in SE",
                               bias_effect(spec, w["high"], e, stat),
                               bias_effect(spec, lin["normal"], e, stat)))
    return out


#: Strides, replications and perturbation SD of the "initial perturbation only" reading.
INITIAL_REPS = 5
#: log10 of the condition number above which a moment matrix counts as numerically singular
#: (a least-squares solve then keeps fewer than 4 of the 16 significant digits).
SINGULAR_LOG10_COND = 12.0


def initial_only_cond() -> tuple[float, float]:
    """log10 condition numbers of ``S_f`` when 300 strides follow one initial perturbation.

    The other reading of section 3.2.3 ("we run the model for 300 strides with an
    initial perturbation ... comparable to the noise level"): no noise after the
    first stride.  Smallest over :data:`INITIAL_REPS` perturbations of SD
    :data:`NOISE`, on the walker (noise-free compiled strides) and on its
    linear map ``d_{k+1} = J d_k`` with the exact Jacobian (the same ``d_0``).
    """
    from symgait.floquet.estimators import moments
    from symgait.walkers.poincare import parameter_vector, stride_map

    gait = check_series("normal")[1]
    sm = stride_map(WALKER)
    p = parameter_vector(sm.info, gait.params)
    d0 = NOISE * np.random.default_rng(SEED).standard_normal((INITIAL_REPS, len(gait.jacobian)))
    X, L = np.empty((2, INITIAL_REPS, ACTUAL_STRIDES, len(d0[0])))
    X[:, 0], L[:, 0] = gait.fixed_point + d0, d0
    for k in range(1, ACTUAL_STRIDES):
        b = sm.strides(X[:, k - 1], p)
        X[:, k] = np.where(b.ok[:, None], b.x_next, np.nan)  # a fall fails the check
        L[:, k] = L[:, k - 1] @ gait.jacobian.T

    def worst(D: np.ndarray) -> float:
        S_f = moments(D, known_mean=False)[1]
        return float(min(np.log10(np.linalg.cond(s)) for s in S_f))

    return worst(X), worst(L)


def initial_only_result() -> CheckResult:
    """The 'actual' procedure read as one initial perturbation: the fit is not determined."""
    walker, linear = initial_only_cond()
    return CheckResult(f"walkers.{WALKER}.actual300_initial_only", MODEL,
                       f"{WALKER}: 300 noise-free strides after one perturbation of SD {NOISE:g} "
                       f"(the other reading of the 'actual' procedure): log10 condition number "
                       f"of S_f, walker vs the linear map with the exact Jacobian (smallest of "
                       f"{INITIAL_REPS}); error: how far the smaller is below "
                       f"{SINGULAR_LOG10_COND:g} (numerically singular)", walker, linear,
                       max(SINGULAR_LOG10_COND - min(walker, linear), 0.0), 0.0)


def rank_result() -> CheckResult:
    """Tables 7-9 at M = 10: the 10-D least-squares fit is not determined by 10 strides."""
    from symgait.floquet.estimators import moments

    X = check_series("normal")[0][:, :10, :]
    S_f = moments(X, known_mean=False)[1]
    rank = int(np.max(np.linalg.matrix_rank(S_f)))
    return CheckResult(f"walkers.{WALKER}.rank_M10", MODEL,
                       f"{WALKER}: rank of the regressor moment S_f of 10 strides (mean "
                       f"removed, {REPS} series, largest) vs the count of regressors M - 1 = 9 "
                       "< d = 10 (Tables 7-9 print biases at M = 10)", rank, 9,
                       float(abs(rank - 9)), 0.0)


@check(MODEL)
def thesis_walker_study() -> list[CheckResult]:
    """Seed 000 ch. 3.2.3 and 4.2 on the five-link biped: the 300-stride 'actual' multipliers
    against the exact ones, the claims about VAAH (bias reduction, noise distribution, noise
    level) against a linear-map referee with the exact Jacobian, and the M = 10 column."""
    return actual_results() + [initial_only_result()] + claim_results() + [rank_result()]
