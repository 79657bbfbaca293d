"""Floquet multipliers at every phase of the gait cycle, with bootstrap intervals.

At phase ``p`` the stride-to-stride map ``x_k(p) -> x_{k+1}(p)`` is estimated
from the states of :mod:`symgait.gait.strides` with the estimators of
:mod:`symgait.floquet.estimators` (this module is the gait package's only
caller of them).  For a gait that is a periodic orbit, every phase's map is
conjugate to the map at heel strike (``x_k(p) = G_p(x_k(0))`` with ``G_p`` the
flow over the time-normalised part of the stride), so the multipliers are the
same at every phase; in recorded gait they are not, which is what the curve of
the largest modulus against phase shows (Hurmuzlu and Basdogan 1994, Dingwell
and Kang 2007).

Each phase's states are standardised (mean 0, SD 1 per variable) first: the
multipliers do not change under a linear change of variables (every estimator
here is similarity-covariant) and the sums are better conditioned.

**Intervals**: the residual bootstrap of :mod:`symgait.floquet.bootstrap`
(``kind="bias-corrected"``: Kilian's bootstrap-after-bootstrap with the
analytic first-order correction; ``"basic"``: reverse percentile), run for all
phases and resamples at once: the resampled series of every phase are stacked
into one ``(phases, resamples, strides, d)`` array and estimated in one
vectorised call (chunks bounded to ~200 MB).  By default resample ``b`` draws
the same residual indices at every phase, so for one phase the interval is
exactly :func:`symgait.floquet.bootstrap.bootstrap_intervals` with the same
seed; ``common_draws=False`` draws them independently per phase (independent
series stacked as phases, as the coverage studies do with many recordings).

**Coverage**: over synthetic walker recordings the 90% interval of the largest
modulus is nominal where the state is an exact 2-D walker section (the simplest
walker's pre-impact pair: 0.902 over 1000 recordings of 120 strides; slightly
conservative, 0.93, at 60) but under-covers for the compass walker's 4-D
state: 0.63 at 30 strides, 0.82 at 60, 0.86 at 240, nearly every miss above
the truth: the largest modulus of the estimated map is biased upwards by the
curvature of the eigenvalue modulus, which the first-order matrix correction
does not remove (docs/gait.md gives the numbers, the alternatives tried, and
:mod:`symgait.gait.interval_coverage` the studies).

**Warnings** (:func:`bias_warnings`): the estimators' small-sample bias is
``O(1/M)`` (seed 000; the first-order law ``-(1 + 3 lambda)/(M - 1)`` in 1-D
with the mean removed, the Nicholls-Pope matrix in ``d`` dimensions,
:mod:`symgait.floquet.var_bias`).  With fewer than ``10 (d + 1)`` stride pairs
(ten per parameter of each regression) or an expected bias of the largest
modulus above 0.05, a warning gives the bias that law predicts at the
bias-corrected fit.  With ``d >= 4`` and fewer than 300 strides a second one
(:func:`coverage_warning`, also the result's ``undercoverage``) says the
intervals are expected to under-cover, by how much that was measured, and the
size of the bias by the thesis's law, ``(1 + 3 |lambda|)/(M - 1)``
(:func:`thesis_bias_size`; on the compass walker's 4-D state the bias is of
that size but upwards).  The bootstrap's own bias of the largest modulus
(``bootstrap_bias``, in bootstrap SDs) stays in the results as a per-recording
diagnostic, not a warning: it is too noisy to tell recordings apart.

Examples
--------
>>> import numpy as np
>>> from symgait.floquet.montecarlo import simulate
>>> X = np.stack([simulate(0.5, 60, 1, seed=s)[0] for s in (1, 2)])   # 2 phases, 60 strides
>>> r = phase_multipliers(X, "yw", n_boot=200)
>>> r.max_abs.shape, bool(np.all(r.max_abs_interval[:, 0] < r.max_abs_interval[:, 1]))
((2,), True)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from symgait.errors import (
    InputError,
    require_choice,
    require_finite_result,
    require_int,
    require_seed,
    require_work,
)
from symgait.results import Result

METHODS = ("yw", "ls", "burg", "ahn", "vaah")
KINDS = ("bias-corrected", "basic")
#: Warn below this many stride pairs per regression parameter.
PAIRS_PER_PARAMETER = 10
#: Warn when the first-order law expects a larger bias of the largest modulus.
BIAS_WARN = 0.05
#: ``bootstrap_bias`` above this many bootstrap SDs is an upward bias the intervals leave (a
#: per-recording diagnostic in the results; no longer a warning: see :func:`coverage_warning`).
BOOT_BIAS_WARN = 0.25
#: Measured coverage of the 90% bias-corrected interval of the largest modulus (vaah, 200
#: resamples) over synthetic compass-walker recordings, 4-D state at phase 50, by strides
#: (:func:`symgait.gait.interval_coverage.coverage_study`, design ``compass4d``): 1900
#: recordings at 30 strides, 800 at 40, 8800 at 60, 800 at 120 and at 240 (docs/gait.md).
#: The checks ``gait.floquet.undercoverage.*`` re-measure it at 30 and 60 strides.
UNDERCOVERAGE_90 = {30: 0.63, 40: 0.75, 60: 0.82, 120: 0.85, 240: 0.86}
#: The coverage warning's regime: at least this many state variables and fewer strides than
#: :data:`UNDERCOVER_STRIDES` (4-D compass recordings under-covered at every size measured, up
#: to 240 strides; 1-D to 3-D walker sections and 4-D simplest-walker states did not).
UNDERCOVER_DIM = 4
UNDERCOVER_STRIDES = 300
#: Memory for one chunk of stacked resamples (bytes).
CHUNK_BYTES = 2e8


@dataclass(frozen=True)
class PhaseMultipliers(Result):
    """Multipliers at each phase.

    Attributes
    ----------
    phases : numpy.ndarray, shape (P,)
        Phases (percent of the stride).
    multipliers : numpy.ndarray, shape (P, d), complex
        Estimates, largest modulus first.
    max_abs : numpy.ndarray, shape (P,)
        Largest modulus at each phase.
    max_abs_interval : numpy.ndarray, shape (P, 2)
        Bootstrap interval of the largest modulus.
    abs_intervals : numpy.ndarray, shape (P, d, 2)
        Bootstrap interval of each modulus (decreasing order).
    expected_bias : numpy.ndarray, shape (P,)
        First-order bias of the (uncorrected) largest modulus at the corrected fit.
    bootstrap_bias : numpy.ndarray, shape (P,)
        Mean resampled largest modulus minus that of the fit resampled from, in
        bootstrap SDs: the bias the intervals do not remove (a per-recording
        diagnostic; the coverage warning is :func:`coverage_warning`'s).
    n_strides, dimension : int
        Strides ``M`` and state dimension ``d``.
    method, kind : str
        Estimator and interval kind.
    level : float
        Interval level.
    n_boot : int
        Bootstrap resamples.
    names : tuple of str
        State variables.
    warnings : list of str
        Too few strides for the dimension, with the expected bias; intervals
        expected to under-cover (:func:`bias_warnings`).
    undercoverage : CoverageWarning or None
        Set when the intervals are expected to cover less than ``level``
        (:func:`coverage_warning`: the rule, the measured coverage, the size of
        the bias by the thesis's law); its message is the last of ``warnings``.

    Examples
    --------
    >>> from symgait.floquet.montecarlo import simulate
    >>> r = phase_multipliers(simulate(0.6, 15, 1, seed=2), "yw", n_boot=50)
    >>> r.multipliers.shape, r.max_abs_interval.shape, r.warnings[0].split(",")[0]
    ((1, 1), (1, 2), '15 strides for dimension 1: 14 stride pairs')
    >>> sorted(r.as_dict())[:4], r.undercoverage is None
    (['dimension', 'interval', 'method', 'n_strides'], True)
    """

    phases: np.ndarray
    multipliers: np.ndarray
    max_abs: np.ndarray
    max_abs_interval: np.ndarray
    abs_intervals: np.ndarray
    expected_bias: np.ndarray
    bootstrap_bias: np.ndarray
    n_strides: int
    dimension: int
    method: str
    kind: str
    level: float
    n_boot: int
    names: tuple
    warnings: list
    undercoverage: CoverageWarning | None = None

    def as_dict(self) -> dict:
        """The JSON of ``symgait gait floquet``: ``n_strides``, ``dimension``, ``phases`` [...]."""
        phases = [{"phase": float(p),
                   "multipliers": [{"re": float(z.real), "im": float(z.imag), "abs": float(abs(z))}
                                   for z in w],
                   "max_abs": float(m), "max_abs_interval": [float(lo), float(hi)],
                   "abs_intervals": ai.tolist(), "expected_bias": float(b),
                   "bootstrap_bias_sd": float(bb)}
                  for p, w, m, (lo, hi), ai, b, bb in zip(
                      self.phases, self.multipliers, self.max_abs, self.max_abs_interval,
                      self.abs_intervals, self.expected_bias, self.bootstrap_bias, strict=True)]
        return {"n_strides": self.n_strides, "dimension": self.dimension,
                "state": list(self.names), "method": self.method,
                "interval": {"kind": self.kind, "level": self.level, "n_boot": self.n_boot},
                "warnings": list(self.warnings),
                "undercoverage": (None if self.undercoverage is None
                                  else self.undercoverage.as_dict()),
                "phases": phases}


def standardise(X: np.ndarray, names: tuple) -> np.ndarray:
    """Per phase and variable: mean 0, SD 1; constant or collinear variables are refused.

    Parameters
    ----------
    X : numpy.ndarray, shape (..., M, d)
        States per phase (leading axes), stride (axis -2) and variable (axis -1).
    names : tuple of str
        The ``d`` variable names, used in the error messages.

    Returns
    -------
    numpy.ndarray, shape (..., M, d)
        ``X`` with each phase's variables centred and scaled to unit standard deviation
        over the strides.

    Raises
    ------
    InputError
        ``channels``: a variable is constant over the strides (SD <= 1e-12 times its
        scale) at some phase, or the variables are collinear there (smallest eigenvalue
        of their correlation matrix below 1e-10 times the largest).

    Examples
    --------
    >>> import numpy as np
    >>> Z = standardise(np.random.default_rng(0).normal(size=(3, 20, 2)), ("a", "b"))
    >>> Z.shape, bool(np.allclose(Z.mean(axis=-2), 0)), bool(np.allclose(Z.std(axis=-2), 1))
    ((3, 20, 2), True, True)
    """
    mu = X.mean(axis=-2, keepdims=True)
    sd = X.std(axis=-2, keepdims=True)
    scale = np.maximum(np.abs(mu), 1.0)
    const = sd <= 1e-12 * scale
    if const.any():
        p, _, j = np.argwhere(const)[0]
        raise InputError("channels", names[j], f"is constant over the strides at phase index "
                         f"{p}: it carries no stride-to-stride information")
    Z = (X - mu) / sd
    if Z.shape[-1] > 1:
        C = np.swapaxes(Z, -1, -2) @ Z / Z.shape[-2]
        ev = np.linalg.eigvalsh(C)
        bad = ev[..., 0] < 1e-10 * ev[..., -1]
        if bad.any():
            p = int(np.flatnonzero(bad)[0])
            raise InputError("channels", ",".join(names), f"are collinear at phase index {p} "
                             "(their stride-to-stride covariance is singular): drop a channel "
                             "or the derivatives")
    return Z


@dataclass(frozen=True)
class _Intervals:
    lo: np.ndarray        # (P, d) every modulus
    hi: np.ndarray
    max_lo: np.ndarray    # (P,) the largest modulus
    max_hi: np.ndarray
    fit: np.ndarray       # (P, d, d) the corrected fits
    boot_bias: np.ndarray  # (P,) mean resampled largest modulus minus that of the fit resampled
    boot_sd: np.ndarray    # (P,) SD of the resampled largest modulus


def _bootstrap(Z: np.ndarray, method: str, correction: str, kind: str, n_boot: int,
               level: float, seed: int | None, common_draws: bool,
               progress: bool) -> _Intervals:
    """Intervals of every modulus and of the largest, for all phases (chunks of phases).

    The resamples are floquet's (:func:`symgait.floquet.bootstrap.resample_batch`),
    one generator per phase: all seeded alike (common draws) or ``[seed, phase]``.
    """
    from tqdm.auto import tqdm

    from symgait.floquet.bootstrap import corrected_fit, resample_batch
    from symgait.floquet.estimators import estimate_jacobian, estimate_multipliers

    P, M, d = Z.shape
    base = np.random.SeedSequence(seed).entropy        # one seed for all phases, even for None
    a = (1 - level) / 2
    per_phase = n_boot * (M * d + 4 * d**4 + 8 * d * d) * 8.0
    chunk = max(1, int(CHUNK_BYTES // per_phase))
    out = {k: np.empty((P, d)) for k in ("lo", "hi")}
    out.update({k: np.empty(P) for k in ("max_lo", "max_hi", "boot_bias", "boot_sd")})
    out["fit"] = corrected_fit(Z)
    for s in tqdm(range(0, P, chunk), desc="bootstrap", unit="chunk", disable=not progress):
        sl = slice(s, min(P, s + chunk))
        Zc = Z[sl]
        rngs = [np.random.default_rng(base if common_draws else [base, p])
                for p in range(sl.start, sl.stop)]
        if kind == "bias-corrected":           # percentile of corrected re-estimates
            J, kw = out["fit"][sl], {"method": "vaah", "correction": "first-order"}
            tb = np.abs(estimate_multipliers(resample_batch(Zc, J, n_boot, rngs), **kw))
            q = np.quantile(tb, [a, 1 - a], axis=1)
            qm = np.quantile(tb.max(axis=-1), [a, 1 - a], axis=1)
        else:                                   # reverse percentile around method's estimate
            J = estimate_jacobian(Zc, method, correction=correction)
            t = np.abs(estimate_multipliers(Zc, method, correction=correction))
            tb = np.abs(estimate_multipliers(resample_batch(Zc, J, n_boot, rngs), method,
                                             correction=correction))
            q = 2 * t - np.quantile(tb, [1 - a, a], axis=1)
            qm = 2 * t.max(axis=-1) - np.quantile(tb.max(axis=-1), [1 - a, a], axis=1)
        out["lo"][sl], out["hi"][sl] = q
        out["max_lo"][sl], out["max_hi"][sl] = qm
        top = tb.max(axis=-1)
        out["boot_bias"][sl] = top.mean(axis=1) - np.abs(np.linalg.eigvals(J)).max(axis=-1)
        out["boot_sd"][sl] = top.std(axis=1)
    out["lo"] = np.maximum(out["lo"], 0.0)
    out["max_lo"] = np.maximum(out["max_lo"], 0.0)
    return _Intervals(**out)


def expected_bias(Z: np.ndarray, Jc: np.ndarray) -> np.ndarray:
    """First-order bias of the largest modulus of ``yw``/``ls`` at the corrected fits ``Jc``.

    Parameters
    ----------
    Z : numpy.ndarray, shape (..., M, d)
        Standardised states (:func:`standardise`), strides on axis -2.
    Jc : numpy.ndarray, shape (..., d, d)
        Bias-corrected Jacobian fits, one per leading index of ``Z``; shrunk to
        spectral radius < 1 before the bias is evaluated.

    Returns
    -------
    numpy.ndarray, shape (...)
        Expected upward bias of the largest Floquet-multiplier modulus at each fit
        (modulus of ``J + B`` minus that of ``J``; dimensionless).

    Examples
    --------
    >>> import numpy as np
    >>> rng = np.random.default_rng(0)
    >>> x = np.zeros((200, 2))
    >>> for k in range(1, 200):
    ...     x[k] = 0.5 * x[k - 1] + rng.normal(size=2)
    >>> b = expected_bias(standardise(x[None], ("a", "b")), 0.5 * np.eye(2)[None])
    >>> b.shape, bool(np.isfinite(b).all())
    ((1,), True)
    """
    from symgait.floquet.var_bias import first_order_bias, residual_covariance, shrink_to_stable

    J = shrink_to_stable(Jc)
    G = residual_covariance(Z, J)
    B = first_order_bias(J, G, Z.shape[-2] - 1, known_mean=False)
    return (np.max(np.abs(np.linalg.eigvals(J + B)), axis=-1)
            - np.max(np.abs(np.linalg.eigvals(J)), axis=-1))


def bias_warnings(M: int, d: int, bias: np.ndarray, phases: np.ndarray, method: str,
                  cover: CoverageWarning | None = None) -> list:
    """Warnings of too few strides for the dimension (empty when there are enough).

    Two rules: the first-order bias law (fewer than ten stride pairs per
    regression parameter, or an expected bias of the uncorrected largest modulus
    above :data:`BIAS_WARN`), and the measured under-coverage of the intervals
    (``cover``, from :func:`coverage_warning`).

    Parameters
    ----------
    M, d : int
        Strides and state dimension.
    bias : numpy.ndarray, shape (P,)
        First-order bias of the largest modulus per phase (:func:`expected_bias`).
    phases : numpy.ndarray, shape (P,)
        Phase labels.
    method : str
        Estimator.
    cover : CoverageWarning, optional
        The under-coverage warning, appended last.

    Returns
    -------
    list of str

    Examples
    --------
    >>> import numpy as np
    >>> bias_warnings(200, 2, np.array([0.01]), np.array([50.0]), "vaah")
    []
    >>> len(bias_warnings(20, 2, np.array([0.08]), np.array([50.0]), "vaah"))
    2
    """
    out = []
    pairs = M - 1
    need = PAIRS_PER_PARAMETER * (d + 1)
    worst = int(np.argmax(np.abs(bias)))
    if pairs < need or abs(bias[worst]) > BIAS_WARN:
        corrected = method in ("ahn", "vaah")
        out += [f"{M} strides for dimension {d}: {pairs} stride pairs, fewer than the "
                f"{need} (ten per parameter of each of the {d} regressions) that keep the "
                f"small-sample bias small" if pairs < need else
                f"{M} strides for dimension {d}: the small-sample bias is large",
                f"the first-order bias law (-(1 + 3 lambda)/(M - 1) in 1-D; the Nicholls-Pope "
                f"matrix for d = {d}) expects the uncorrected (yw/ls) largest modulus to be off "
                f"by {bias[worst]:+.3f} at phase {phases[worst]:g} (median over phases "
                f"{np.median(bias):+.3f}); the point estimates of {method} "
                + ("are bias-reduced, not bias-free" if corrected else "carry that bias")]
    if cover is not None:
        out.append(cover.message)
    return out


def thesis_bias_size(max_abs: float, M: int) -> float:
    """Size of the small-sample bias by the thesis's law: ``(1 + 3 |lambda|) / (M - 1)``.

    Seed 000's first-order bias of a multiplier estimated with the mean removed
    is ``-(1 + 3 lambda)/(M - 1)`` (1-D; VAAH applies it per eigenvalue).  For
    the compass walker's 4-D state the largest modulus of the (bias-corrected)
    estimate lies *above* the exact value by about this size (checked:
    ``gait.floquet.undercoverage.*.bias_law``), not below it.

    Parameters
    ----------
    max_abs : float
        Largest modulus.
    M : int
        Strides.

    Returns
    -------
    float

    Examples
    --------
    >>> round(thesis_bias_size(0.58, 30), 4)
    0.0945
    """
    return (1.0 + 3.0 * abs(float(max_abs))) / (M - 1)


@dataclass(frozen=True)
class CoverageWarning(Result):
    """The intervals are expected to cover less than their level.

    Attributes
    ----------
    level : float
        Level of the user's intervals.
    dimension, n_strides : int
        The data's ``d`` and ``M``.
    rule : str
        The rule that fired.
    measured : dict
        Coverage of 90% intervals measured on synthetic compass-walker
        recordings (4-D) at the nearest measured stride counts (strides ->
        coverage; :data:`UNDERCOVERAGE_90`).
    max_abs : float
        Median over phases of the estimated largest modulus.
    bias_size : float
        The thesis's bias law at it, :func:`thesis_bias_size`: the expected size
        of the upward bias of the largest modulus.
    message : str
        The warning text.

    Examples
    --------
    >>> w = coverage_warning(60, 4, 0.95, 0.58)
    >>> w.measured, round(w.bias_size, 3), sorted(w.as_dict())[:3]
    ({60: 0.82}, 0.046, ['bias_size', 'dimension', 'level'])
    """

    level: float
    dimension: int
    n_strides: int
    rule: str
    measured: dict
    max_abs: float
    bias_size: float
    message: str

    def as_dict(self) -> dict:
        """Plain JSON; ``measured`` as ``[{"strides", "coverage_90"}, ...]``."""
        return {"level": self.level, "dimension": self.dimension, "n_strides": self.n_strides,
                "rule": self.rule, "max_abs": self.max_abs, "bias_size": self.bias_size,
                "measured": [{"strides": int(m), "coverage_90": float(c)}
                             for m, c in sorted(self.measured.items())],
                "message": self.message}


def coverage_warning(M: int, d: int, level: float, max_abs: float) -> CoverageWarning | None:
    """The warning that the intervals are expected to under-cover, or ``None``.

    It fires for ``d >= UNDERCOVER_DIM`` state variables and fewer than
    :data:`UNDERCOVER_STRIDES` strides, quotes the coverage measured on
    synthetic compass-walker recordings at the nearest measured stride counts
    (:data:`UNDERCOVERAGE_90`) and the size of the bias by the thesis's law
    (:func:`thesis_bias_size`).  The rule depends on ``d`` and ``M`` only, not
    on the recording: coverage is a property of the procedure over repeated
    recordings, and the per-recording bootstrap bias (``bootstrap_bias``) fired
    for 57% of the under-covering 60-stride compass recordings but also for
    8-44% of recordings whose intervals were nominal (docs/gait.md).

    Parameters
    ----------
    M : int
        Strides.
    d : int
        State dimension.
    level : float
        Interval level.
    max_abs : float
        Estimated largest modulus (median over phases).

    Returns
    -------
    CoverageWarning or None

    Examples
    --------
    >>> coverage_warning(50, 4, 0.9, 0.6).message.split(":")[0]
    'expect the 90% intervals to cover less than 90% with 4 state variables and 50 strides'
    >>> coverage_warning(60, 2, 0.9, 0.6) is None, coverage_warning(400, 4, 0.9, 0.6) is None
    (True, True)
    """
    if d < UNDERCOVER_DIM or M >= UNDERCOVER_STRIDES:
        return None
    sizes = sorted(UNDERCOVERAGE_90)
    lower = [m for m in sizes if m <= M][-1:] or sizes[:1]
    upper = [m for m in sizes if m >= M][:1] or sizes[-1:]
    near = {m: UNDERCOVERAGE_90[m] for m in sorted(set(lower + upper))}
    measured = " and ".join(f"{c:.2f} of them at {m} strides" for m, c in near.items())
    if M < sizes[0]:
        measured += " (fewer strides: less)"
    size = thesis_bias_size(max_abs, M)
    pct = f"{100 * level:g}%"
    msg = (f"expect the {pct} intervals to cover less than {pct} with {d} state variables "
           f"and {M} strides: the largest modulus carries a small-sample bias of about the "
           f"size of the thesis's law (1 + 3 |lambda|)/(M - 1) = {size:.3f} at the median "
           f"estimate {max_abs:.3f}, upwards for 4-D states, and the first-order correction "
           f"leaves it; on synthetic compass-walker recordings (4-D) the 90% intervals held the "
           f"exact value in {measured} (mean estimate above it by the law's size, nearly every "
           f"miss above it) and {UNDERCOVERAGE_90[sizes[-1]]:.2f} at {sizes[-1]} strides; "
           f"4-D simplest-walker recordings covered 0.93 at 60 strides, so how much depends on "
           f"the gait" + (f" (measured for 4 state variables, not {d})" if d > UNDERCOVER_DIM
                          else "") + "; more strides reduce it (docs/gait.md)")
    return CoverageWarning(float(level), int(d), int(M),
                           f"dimension >= {UNDERCOVER_DIM} and strides < {UNDERCOVER_STRIDES}",
                           near, float(max_abs), float(size), msg)


def _as_states(states: object, phases: np.ndarray | None, names: tuple | None
               ) -> tuple[np.ndarray, np.ndarray, tuple]:
    """``(P, M, d)`` states, phase labels and names from PhaseStates or an array."""
    if hasattr(states, "states"):
        phases = states.phases if phases is None else phases
        names = states.names if names is None else names
        X = np.asarray(states.states, dtype=float)
    else:
        X = np.asarray(states, dtype=float)
    if X.ndim == 2:
        X = X[None]
    if X.ndim != 3 or not np.all(np.isfinite(X)):
        raise InputError("states", getattr(X, "shape", None), "must be a finite array "
                         "(phases, strides, d)")
    P, M, d = X.shape
    phases = np.arange(P, dtype=float) if phases is None else np.asarray(phases, dtype=float)
    names = tuple(names) if names is not None else tuple(f"x{j + 1}" for j in range(d))
    return X, phases, names


def _check(X: np.ndarray, method: str, kind: str, correction: str, n_boot: int,
           level: float, seed: int | None) -> int:
    """Argument checks before any work; returns ``n_boot``."""
    from symgait.floquet.estimators import minimum_strides

    P, M, d = X.shape
    require_choice("method", method, METHODS)
    require_choice("kind", kind, KINDS)
    require_choice("correction", correction, ("thesis", "first-order"))
    n_boot = require_int("n_boot", n_boot, 20, 100_000)
    require_seed("seed", seed)
    if not 0 < level < 1:
        raise InputError("level", level, "must be in (0, 1)")
    if method == "ahn" and d != 1:
        raise InputError("method", method, "ahn needs one state variable; use vaah for d > 1")
    need = max(minimum_strides(method, d), 3)
    if M < need:
        raise InputError("states", f"{M} strides", f"method {method} needs at least {need} "
                         f"strides for {d} state variable(s)")
    require_work("n_boot", float(n_boot) * P * M * d, 5e10, "resampled state values "
                 "(n_boot x phases x strides x d)")
    return n_boot


def phase_multipliers(states, method: str = "vaah", *, n_boot: int = 1000, level: float = 0.95,
                      kind: str = "bias-corrected", correction: str = "thesis",
                      seed: int | None = 0, phases: np.ndarray | None = None,
                      names: tuple | None = None, common_draws: bool = True,
                      progress: bool = False) -> PhaseMultipliers:
    """Floquet multipliers and bootstrap intervals at every phase.

    Parameters
    ----------
    states : PhaseStates or array_like, shape (P, M, d)
        States at ``P`` phases of ``M`` consecutive strides.
    method : {"yw", "ls", "burg", "ahn", "vaah"}
        Estimator of the point estimate (see :mod:`symgait.floquet.estimators`).
    n_boot : int
        Bootstrap resamples (20 to 100000).
    level : float
        Interval level in (0, 1).
    kind : {"bias-corrected", "basic"}
        Interval construction (:mod:`symgait.floquet.bootstrap`).
    correction : {"thesis", "first-order"}
        Bias adjustment of ``ahn``/``vaah``.
    seed : int, optional
        Bootstrap seed.
    phases, names : optional
        Phase labels and variable names for a plain array.
    common_draws : bool
        Draw the same residual indices at every phase (common random numbers:
        a smoother curve over phases, and each phase's interval equals
        :func:`symgait.floquet.bootstrap.bootstrap_intervals` with the same
        seed); ``False`` draws them independently per phase (independent
        series stacked as phases, as in a coverage study).
    progress : bool
        Progress bar over chunks of phases.

    Returns
    -------
    PhaseMultipliers

    Examples
    --------
    >>> import numpy as np
    >>> from symgait.floquet.montecarlo import simulate
    >>> X = simulate([[0.2, 0.01], [0.4, 0.85]], 80, 3, seed=0)    # 3 phases of 80 strides
    >>> r = phase_multipliers(X, n_boot=100, seed=1)
    >>> r.dimension, r.n_strides, r.max_abs.round(2).tolist()
    (2, 80, [0.85, 0.68, 0.86])
    """
    from symgait.floquet.estimators import estimate_multipliers

    X, phases, names = _as_states(states, phases, names)
    n_boot = _check(X, method, kind, correction, n_boot, level, seed)
    P, M, d = X.shape
    Z = standardise(X, names)
    try:
        w = estimate_multipliers(Z, method, correction=correction)
        iv = _bootstrap(Z, method, correction, kind, n_boot, level, seed, common_draws,
                        progress)
        bias = expected_bias(Z, iv.fit)
    except np.linalg.LinAlgError:
        raise InputError("channels", ",".join(names), "give a singular stride-to-stride "
                         "covariance at some phase (collinear channels)") from None
    interval = np.stack([iv.max_lo, iv.max_hi], axis=-1)
    ratio = iv.boot_bias / np.maximum(iv.boot_sd, 1e-300)
    for what, v in (("multiplier", w), ("interval", interval), ("bias", bias), ("bias", ratio)):
        require_finite_result(what, v, {"channels": ",".join(names)})
    top = np.abs(w).max(axis=-1)
    cover = coverage_warning(M, d, level, float(np.median(top)))
    return PhaseMultipliers(phases, w, top, interval, np.stack([iv.lo, iv.hi], axis=-1), bias,
                            ratio, int(M), int(d), method, kind, float(level), n_boot, names,
                            bias_warnings(M, d, bias, phases, method, cover), cover)
