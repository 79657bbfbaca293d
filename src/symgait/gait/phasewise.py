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
vectorised call (chunks bounded to ~200 MB).  Resample ``b`` draws the same
residual indices at every phase, so for one phase the interval is exactly
:func:`symgait.floquet.bootstrap.bootstrap_intervals` with the same seed.

**Bias warning**: the estimators' small-sample bias is ``O(1/M)`` (seed 000;
the first-order law ``-(1 + 3 lambda)/(M - 1)`` in 1-D with the mean removed,
the Nicholls-Pope matrix in ``d`` dimensions, :mod:`symgait.floquet.var_bias`).
With fewer than ``10 (d + 1)`` stride pairs (ten per parameter of each
regression) or an expected bias of the largest modulus above 0.05, a warning
gives the bias that law predicts at the bias-corrected fit.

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
    require_work,
)
from symgait.results import Result

METHODS = ("yw", "ls", "burg", "ahn", "vaah")
KINDS = ("bias-corrected", "basic")
#: Warn below this many stride pairs per regression parameter.
PAIRS_PER_PARAMETER = 10
#: Warn when the first-order law expects a larger bias of the largest modulus.
BIAS_WARN = 0.05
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
        Too few strides for the dimension, with the expected bias.
    """

    phases: np.ndarray
    multipliers: np.ndarray
    max_abs: np.ndarray
    max_abs_interval: np.ndarray
    abs_intervals: np.ndarray
    expected_bias: np.ndarray
    n_strides: int
    dimension: int
    method: str
    kind: str
    level: float
    n_boot: int
    names: tuple
    warnings: list

    def as_dict(self) -> dict:
        """The JSON of ``symgait gait floquet``: ``n_strides``, ``dimension``, ``phases`` [...]."""
        phases = [{"phase": float(p),
                   "multipliers": [{"re": float(z.real), "im": float(z.imag), "abs": float(abs(z))}
                                   for z in w],
                   "max_abs": float(m), "max_abs_interval": [float(lo), float(hi)],
                   "abs_intervals": ai.tolist(), "expected_bias": float(b)}
                  for p, w, m, (lo, hi), ai, b in zip(
                      self.phases, self.multipliers, self.max_abs, self.max_abs_interval,
                      self.abs_intervals, self.expected_bias, strict=True)]
        return {"n_strides": self.n_strides, "dimension": self.dimension,
                "state": list(self.names), "method": self.method,
                "interval": {"kind": self.kind, "level": self.level, "n_boot": self.n_boot},
                "warnings": list(self.warnings), "phases": phases}


def standardise(X: np.ndarray, names: tuple) -> np.ndarray:
    """Per phase and variable: mean 0, SD 1; constant or collinear variables are refused."""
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


def resample_batch(Z: np.ndarray, J: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """Residual-bootstrap series ``(c, B, M, d)`` of centred ``Z (c, M, d)`` under ``J (c, d, d)``.

    ``idx (B, M - 1)``: residual indices (shared by all ``c`` series).  Series
    start at the observed first stride, as :func:`symgait.floquet.bootstrap.resample_series`.
    """
    Jt = np.swapaxes(J, -1, -2)
    E = Z[:, 1:] - Z[:, :-1] @ Jt
    E = E - E.mean(axis=1, keepdims=True)
    Eb = E[:, idx]                                   # (c, B, M - 1, d)
    c, B = Eb.shape[:2]
    out = np.empty((c, B) + Z.shape[1:])
    out[:, :, 0] = Z[:, None, 0]
    for k in range(1, Z.shape[1]):
        np.matmul(out[:, :, k - 1], Jt, out=out[:, :, k])   # (c, B, d) @ (c, d, d)
        out[:, :, k] += Eb[:, :, k - 1]
    return out


def _bootstrap(Z: np.ndarray, method: str, correction: str, kind: str, n_boot: int,
               level: float, seed: int | None, progress: bool) -> tuple[np.ndarray, ...]:
    """Intervals of every modulus and of the largest, for all phases (chunked)."""
    from tqdm.auto import tqdm

    from symgait.floquet.bootstrap import corrected_fit
    from symgait.floquet.estimators import estimate_jacobian, estimate_multipliers

    P, M, d = Z.shape
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, M - 1, size=(n_boot, M - 1))
    a = (1 - level) / 2
    per_phase = n_boot * (M * d + 4 * d**4 + 8 * d * d) * 8.0
    chunk = max(1, int(CHUNK_BYTES // per_phase))
    lo = np.empty((P, d))
    hi = np.empty((P, d))
    mlo = np.empty(P)
    mhi = np.empty(P)
    Jc = np.empty((P, d, d))
    for s in tqdm(range(0, P, chunk), desc="bootstrap", unit="chunk", disable=not progress):
        sl = slice(s, min(P, s + chunk))
        Zc = Z[sl]
        Jc[sl] = np.stack([corrected_fit(z) for z in Zc])
        if kind == "bias-corrected":
            Xb = resample_batch(Zc, Jc[sl], idx)
            tb = np.abs(estimate_multipliers(Xb, "vaah", correction="first-order"))
            lo[sl], hi[sl] = np.quantile(tb, [a, 1 - a], axis=1)
            mlo[sl], mhi[sl] = np.quantile(tb.max(axis=-1), [a, 1 - a], axis=1)
        else:
            J = estimate_jacobian(Zc, method, correction=correction)
            t = np.abs(estimate_multipliers(Zc, method, correction=correction))
            Xb = resample_batch(Zc, J, idx)
            tb = np.abs(estimate_multipliers(Xb, method, correction=correction))
            q_lo, q_hi = np.quantile(tb, [a, 1 - a], axis=1)
            lo[sl], hi[sl] = 2 * t - q_hi, 2 * t - q_lo
            q_lo, q_hi = np.quantile(tb.max(axis=-1), [a, 1 - a], axis=1)
            mlo[sl], mhi[sl] = 2 * t.max(axis=-1) - q_hi, 2 * t.max(axis=-1) - q_lo
    return np.maximum(lo, 0.0), hi, np.maximum(mlo, 0.0), mhi, Jc


def expected_bias(Z: np.ndarray, Jc: np.ndarray) -> np.ndarray:
    """First-order bias of the largest modulus of ``yw``/``ls`` at the corrected fits ``Jc``."""
    from symgait.floquet.var_bias import first_order_bias, residual_covariance, shrink_to_stable

    J = shrink_to_stable(Jc)
    G = residual_covariance(Z, J)
    B = first_order_bias(J, G, Z.shape[-2] - 1, known_mean=False)
    return (np.max(np.abs(np.linalg.eigvals(J + B)), axis=-1)
            - np.max(np.abs(np.linalg.eigvals(J)), axis=-1))


def bias_warnings(M: int, d: int, bias: np.ndarray, phases: np.ndarray, method: str) -> list:
    """The warning of too few strides for the dimension (empty when there are enough)."""
    pairs = M - 1
    need = PAIRS_PER_PARAMETER * (d + 1)
    worst = int(np.argmax(np.abs(bias)))
    if pairs >= need and abs(bias[worst]) <= BIAS_WARN:
        return []
    corrected = method in ("ahn", "vaah")
    return [f"{M} strides for dimension {d}: {pairs} stride pairs, fewer than the "
            f"{need} (ten per parameter of each of the {d} regressions) that keep the "
            f"small-sample bias small" if pairs < need else
            f"{M} strides for dimension {d}: the small-sample bias is large",
            f"the first-order bias law (-(1 + 3 lambda)/(M - 1) in 1-D; the Nicholls-Pope matrix "
            f"for d = {d}) expects the uncorrected (yw/ls) largest modulus to be off by "
            f"{bias[worst]:+.3f} at phase {phases[worst]:g} (median over phases "
            f"{np.median(bias):+.3f})" + ("; the point estimates of " + method +
                                          " are bias-reduced, not bias-free" if corrected else
                                          "; the point estimates of " + method +
                                          " carry that bias")
            + "; the bias-corrected intervals account for it"]


def phase_multipliers(states, method: str = "vaah", *, n_boot: int = 1000, level: float = 0.95,
                      kind: str = "bias-corrected", correction: str = "thesis",
                      seed: int | None = 0, phases: np.ndarray | None = None,
                      names: tuple | None = None, progress: bool = False) -> PhaseMultipliers:
    # long: argument checks, then one stacked pipeline; to split (issue 12)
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
    from symgait.floquet.estimators import estimate_multipliers, minimum_strides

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
    require_choice("method", method, METHODS)
    require_choice("kind", kind, KINDS)
    require_choice("correction", correction, ("thesis", "first-order"))
    n_boot = require_int("n_boot", n_boot, 20, 100_000)
    if not 0 < level < 1:
        raise InputError("level", level, "must be in (0, 1)")
    if method == "ahn" and d != 1:
        raise InputError("method", method, "ahn needs one state variable; use vaah for d > 1")
    need = max(minimum_strides(method, d), 3)
    if M < need:
        raise InputError("events", f"{M} strides", f"method {method} needs at least {need} "
                         f"strides for {d} state variable(s)")
    require_work("n_boot", float(n_boot) * P * M * d, 5e10, "resampled state values "
                 "(n_boot x phases x strides x d)")
    Z = standardise(X, names)
    try:
        w = estimate_multipliers(Z, method, correction=correction)
        lo, hi, mlo, mhi, Jc = _bootstrap(Z, method, correction, kind, n_boot, level, seed,
                                          progress)
        bias = expected_bias(Z, Jc)
    except np.linalg.LinAlgError:
        raise InputError("channels", ",".join(names), "give a singular stride-to-stride "
                         "covariance at some phase (collinear channels)") from None
    for what, v in (("multiplier", w), ("interval", np.stack([mlo, mhi])), ("bias", bias)):
        require_finite_result(what, v, {"channels": ",".join(names)})
    return PhaseMultipliers(phases, w, np.abs(w).max(axis=-1), np.stack([mlo, mhi], axis=-1),
                            np.stack([lo, hi], axis=-1), bias, int(M), int(d), method, kind,
                            float(level), n_boot, names,
                            bias_warnings(M, d, bias, phases, method))
