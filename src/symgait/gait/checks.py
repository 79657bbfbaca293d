"""Registered checks of the gait pipeline against known truth (synthetic recordings).

Referees: the walkers' exact multipliers (algorithmic differentiation of the
stride map, :mod:`symgait.walkers.poincare`), an independent integrator
(``solve_ivp``) for the recordings, analytic signals for the heel-strike rule
and the differentiator, and the foot-placement laws (2.16b), (2.19) that made
Hof's tracks (:mod:`symgait.walking.tracks`).

Examples
--------
>>> from symgait.gait import checks
>>> checks.MODEL
'gait'
"""

from __future__ import annotations

import math

import numpy as np

from symgait.verify.checks import CheckResult, check

MODEL = "gait"
#: Coverage checks: (design, strides, recordings per seed, seeds).  ``section2d`` is an exactly
#: 2-D walker section, where the intervals are nominal at 120 strides (conservative at 60:
#: docs/gait.md); ``compass4d`` the compass walker's 4-D state, where they under-cover.
NOMINAL = ("section2d", 120, 100, tuple(range(1, 11)))
UNDER_QUICK = ("compass4d", 30, 100, tuple(range(1, 11)))
UNDER_FULL = ("compass4d", 60, 100, tuple(range(1, 9)))
CONSERVATIVE_FULL = ("section2d", 60, 100, tuple(range(1, 21)))
#: Confidence of the exact binomial intervals of an observed coverage.
CONFIDENCE = 0.99
#: Seeds whose own binomial interval may miss the level without failing the check: for a
#: nominal interval and 10 seeds at 99% the chance of two or more such seeds is below 0.5%.
SEEDS_ALLOWED = 1
#: "About the size of the thesis's law" (the warning's words): the measured upward bias of
#: the largest modulus within this fraction of ``(1 + 3 |lambda|)/(M - 1)``.
BIAS_LAW_REL = 0.25
#: Misses on the high side, as a fraction of all misses, that mark a one-sided (biased)
#: interval: an unbiased equal-tailed interval misses on each side about equally (0.5).
ONE_SIDED = 0.9


def _seeds_row(st, tag: str, inside: bool) -> CheckResult:
    """Stability over seeds.

    ``inside=True``: seeds whose own binomial interval excludes the level, at most
    :data:`SEEDS_ALLOWED`.  ``inside=False`` (under-coverage): seeds whose coverage is at or
    above the level, none (for a nominal interval each seed would be so about half the time,
    all ``S`` below by chance ``2**-S``; a seed's own interval is too wide to exclude the level
    when the shortfall is a few points, as at 60 strides).
    """
    n = len(st.seeds)
    if inside:
        bad, allowed = st.seeds_excluding(st.level), SEEDS_ALLOWED
        what = (f"seeds (of {n}, {st.studies[0].reps} recordings each) whose own "
                f"{100 * st.confidence:g}% binomial interval excludes the level {st.level:g} "
                f"(at most {allowed})")
    else:
        bad, allowed = sum(x.coverage >= st.level for x in st.studies), 0
        what = (f"seeds (of {n}, {st.studies[0].reps} recordings each) whose coverage reaches "
                f"the level {st.level:g} (none; chance 2^-{n} for a nominal interval)")
    return CheckResult(f"{tag}.seeds", MODEL, what, 0.0, float(bad), float(bad), float(allowed))


def nominal_coverage_results(design: str, strides: int, reps: int,
                             seeds: tuple) -> list[CheckResult]:
    """Level inside the pooled binomial interval, per seed too; mean estimate within 3 SE.

    Parameters
    ----------
    design : {"section2d", "compass4d"}
        Key of :data:`symgait.gait.interval_coverage.DESIGNS`.
    strides : int
        Strides per synthetic recording (``M``).
    reps : int
        Recordings per seed.
    seeds : tuple of int
        Seeds of the independent coverage studies (pooled).

    Returns
    -------
    list of CheckResult
        Three rows: ``<tag>.coverage`` (pooled), the per-seed row, and ``<tag>.bias``
        (mean estimate within 3 SE of the exact largest modulus).
    """
    from symgait.gait.interval_coverage import coverage_over_seeds

    st = coverage_over_seeds(design, strides, reps, seeds, confidence=CONFIDENCE)
    tag = f"gait.floquet.coverage.{design}.M{strides}"
    lo, hi = st.interval
    return [CheckResult(f"{tag}.coverage", MODEL, f"{st.describe()}; |coverage - level| within "
                        "the binomial interval's half on the level's side (the level inside it)",
                        st.level, st.coverage, abs(st.coverage - st.level),
                        st.coverage - lo if st.level <= st.coverage else hi - st.coverage),
            _seeds_row(st, tag, inside=True),
            CheckResult(f"{tag}.bias", MODEL, "the same recordings: mean estimate vs the exact "
                        "largest modulus, |difference| / its SE (3)", st.truth, st.mean_estimate,
                        abs(st.mean_estimate - st.truth) / st.mean_se, 3.0)]


def undercoverage_results(design: str, strides: int, reps: int,
                          seeds: tuple) -> list[CheckResult]:
    """The documented under-coverage, its cause, and the number the user's warning quotes.

    Rows: the level above the pooled binomial interval (its upper end / level < 1), and
    per seed; the mean estimate above the truth by more than 3 SE
    (``(truth + 3 SE) / mean <= 1``), by about the size of the thesis's bias law (the
    size the warning quotes); the misses one-sided (above the truth); and the
    coverage the pipeline's warning quotes for this size
    (:data:`symgait.gait.phasewise.UNDERCOVERAGE_90`) inside the pooled binomial interval,
    so a change that fixes or worsens the intervals fails a row.

    Parameters
    ----------
    design : {"section2d", "compass4d"}
        Key of :data:`symgait.gait.interval_coverage.DESIGNS`.
    strides : int
        Strides per synthetic recording (``M``); must be a key of
        :data:`symgait.gait.phasewise.UNDERCOVERAGE_90` (``KeyError`` otherwise).
    reps : int
        Recordings per seed.
    seeds : tuple of int
        Seeds of the independent coverage studies (pooled).

    Returns
    -------
    list of CheckResult
        Six rows: ``coverage``, per seed, ``bias``, ``bias_law``, ``one_sided`` and
        ``stated``, under ``gait.floquet.undercoverage.<design>.M<strides>``.
    """
    from symgait.gait.interval_coverage import coverage_over_seeds
    from symgait.gait.phasewise import UNDERCOVERAGE_90, thesis_bias_size

    st = coverage_over_seeds(design, strides, reps, seeds, confidence=CONFIDENCE)
    tag = f"gait.floquet.undercoverage.{design}.M{strides}"
    lo, hi = st.interval
    miss = 1.0 - st.coverage
    stated = UNDERCOVERAGE_90[strides]
    side = min(1.0, st.above / miss) if miss else 0.0
    law = thesis_bias_size(st.truth, st.studies[0].strides)
    bias = st.mean_estimate - st.truth
    return [CheckResult(f"{tag}.coverage", MODEL, f"{st.describe()}; the documented "
                        "under-coverage: upper end of the binomial interval / level < 1",
                        st.level, st.coverage, hi / st.level, 1.0),
            _seeds_row(st, tag, inside=False),
            CheckResult(f"{tag}.bias", MODEL, "its cause, the upward small-sample bias of the "
                        "largest modulus: (exact + 3 SE) / mean estimate <= 1", st.truth,
                        st.mean_estimate, (st.truth + 3 * st.mean_se) / st.mean_estimate, 1.0),
            CheckResult(f"{tag}.bias_law", MODEL, "the size the warning quotes: mean estimate - "
                        f"exact (SE {st.mean_se:.4f}) vs the thesis's (1 + 3 |lambda|)/(M - 1) "
                        f"at the exact value, |relative difference| <= {BIAS_LAW_REL}",
                        law, bias, abs(bias - law) / law, BIAS_LAW_REL),
            CheckResult(f"{tag}.one_sided", MODEL, "the misses lie above the exact value: "
                        f"1 - (misses above / all misses) <= {1 - ONE_SIDED:.1f}", 1.0, side,
                        1.0 - side, 1 - ONE_SIDED),
            CheckResult(f"{tag}.stated", MODEL, "the coverage the pipeline's warning quotes "
                        f"for this size inside the binomial interval [{lo:.3f}, {hi:.3f}] of the "
                        "measured one: |stated - measured| within its half on that side",
                        stated, st.coverage, abs(stated - st.coverage),
                        st.coverage - lo if stated <= st.coverage else hi - st.coverage)]


def conservative_results(design: str, strides: int, reps: int,
                         seeds: tuple) -> list[CheckResult]:
    """The exact 2-D section at 60 strides over-covers slightly: level below the interval.

    Parameters
    ----------
    design : {"section2d", "compass4d"}
        Key of :data:`symgait.gait.interval_coverage.DESIGNS`.
    strides : int
        Strides per synthetic recording (``M``).
    reps : int
        Recordings per seed.
    seeds : tuple of int
        Seeds of the independent coverage studies (pooled).

    Returns
    -------
    list of CheckResult
        One row, ``gait.floquet.conservative.<design>.M<strides>.coverage``: the level
        divided by the lower end of the pooled binomial interval (passes below 1).
    """
    from symgait.gait.interval_coverage import coverage_over_seeds

    st = coverage_over_seeds(design, strides, reps, seeds, confidence=CONFIDENCE)
    lo, _ = st.interval
    return [CheckResult(f"gait.floquet.conservative.{design}.M{strides}.coverage", MODEL,
                        f"{st.describe()}; the documented slight over-coverage: level / lower "
                        "end of the binomial interval < 1", st.level, st.coverage,
                        st.level / lo, 1.0)]


@check(MODEL)
def floquet_coverage() -> list[CheckResult]:
    """Nominal coverage at an exactly 2-D walker section (simplest walker, 10 x 100 recordings)."""
    return nominal_coverage_results(*NOMINAL)


@check(MODEL)
def floquet_undercoverage() -> list[CheckResult]:
    """Documented under-coverage of the compass walker's 4-D state at 30 strides (10 x 100)."""
    return undercoverage_results(*UNDER_QUICK)


@check(MODEL, heavy=True)
def floquet_coverage_full() -> list[CheckResult]:
    """Under-coverage at 60 strides (8 x 100, the documented 0.82); the 2-D section at 60."""
    return undercoverage_results(*UNDER_FULL) + conservative_results(*CONSERVATIVE_FULL)


@check(MODEL)
def record_engines() -> list[CheckResult]:
    """The compiled recording engine against solve_ivp (DOP853, event location)."""
    from symgait.walkers.record import record

    a = record("compass", 2.4, 50.0, 0.0, seed=3)
    b = record("compass", 2.4, 50.0, 0.0, seed=3, engine="compiled")
    n = min(len(a.time), len(b.time))
    d_state = float(np.max(np.abs(a.data[:n, :2] - b.data[:n, :2])))
    d_ev = float(np.max(np.abs(a.steps[: len(b.steps)] - b.steps[: len(a.steps)])))
    return [CheckResult("gait.record.engines.angles", MODEL, "compass recording with process "
                        "noise: compiled RK8 + Hermite engine vs solve_ivp, max |angle diff| (rad)",
                        0.0, d_state, d_state, 1e-6),
            CheckResult("gait.record.engines.heel_strikes", MODEL, "the same: max |heel-strike "
                        "time diff| (s)", 0.0, d_ev, d_ev, 1e-6)]


@check(MODEL)
def detection_rule() -> list[CheckResult]:
    """Heel strikes detected as signal peaks: analytic peaks and the walker's heel strikes."""
    from symgait.gait.events import detect_heel_strikes
    from symgait.walkers.record import record_batch

    rng = np.random.default_rng(5)
    h = 0.01
    durations = 1.1 + 0.08 * rng.standard_normal(40)
    starts = np.concatenate([[0.3], 0.3 + np.cumsum(durations)])
    t = np.arange(0, starts[-1] + 0.6, h)
    k = np.clip(np.searchsorted(starts, t, side="right") - 1, 0, len(durations) - 1)
    ph = (t - starts[k]) / durations[k]                 # phase in each stride; peak at 0
    near = np.minimum(ph, 1 - ph)                       # phase distance to the nearest strike
    x = (np.exp(-(near / 0.04) ** 2) + 0.3 * np.cos(2 * np.pi * ph + 1)
         + 0.01 * rng.standard_normal(t.size))
    hs = detect_heel_strikes(t, x)
    true = starts[(starts > t[1]) & (starts < t[-2])]
    m = min(len(hs), len(true))
    err = float(np.max(np.abs(hs[:m] - true[:m])) / h) if len(hs) == len(true) else math.inf
    r = record_batch("compass", 40, 100.0, 1e-4, seed=2)[0]
    det = detect_heel_strikes(r.time, r.data[:, -1])
    inner = r.events[1:-1]
    same = len(det) == len(inner)
    lead = inner - det if same else np.array([math.inf])
    return [CheckResult("gait.events.analytic_peaks", MODEL, "detected vs true peaks of a "
                        "stride-periodic signal (jittered strides, 1% noise), max error in samples",
                        0.0, err, err, 0.5),
            CheckResult("gait.events.walker_interleg", MODEL, "compass recording: one detected "
                        "peak of the inter-leg angle per heel strike, SD of its lead in samples "
                        f"(mean lead {float(np.mean(lead)):.4g} s)", 0.0,
                        float(np.std(lead) * 100.0), float(np.std(lead) * 100.0), 1.0)]


@check(MODEL)
def savgol_differentiator() -> CheckResult:
    """Savitzky-Golay derivative of a gait-like signal against its analytic derivative."""
    from symgait.gait.strides import savgol_derivative

    t = np.arange(0, 5, 0.01)
    w = 2 * np.pi / 1.1
    x = np.sin(w * t) + 0.4 * np.sin(2 * w * t + 1)
    dx = w * np.cos(w * t) + 0.8 * w * np.cos(2 * w * t + 1)
    est, _ = savgol_derivative(t, x, 0.08 * 1.1)
    err = float(np.max(np.abs(est - dx)[10:-10]) / np.max(np.abs(dx)))
    return CheckResult("gait.strides.savgol", MODEL, "Savitzky-Golay derivative (cubic, window "
                       "8% of the stride) vs the analytic derivative, max relative error", 0.0,
                       err, err, 1e-3)


@check(MODEL)
def placement_recovery() -> list[CheckResult]:
    """Hof tracks with known b_z and k: XCoM margins, fits and the better controller.

    The tracks' placements are exact; only the measured heel strikes (detected on the
    feet), the one-sided CoM fit and the regressions stand between them and b_z, k.
    """
    from symgait.gait.placement import fit_recording
    from symgait.gait.recording import Recording
    from symgait.walking.tracks import hof_tracks

    out = []
    tr0 = hof_tracks(5.0, 100.0, controller="offset", process_noise=1e-7)
    f0 = fit_recording(Recording(tr0.time, tr0.data, tr0.names), com="com_x,com_z",
                       foot="left_x,left_z,right_x,right_z", leg_length=9.81 / tr0.omega**2)
    e0 = float(np.max(np.abs(f0.mos_lateral - tr0.b_z)))
    out.append(CheckResult("gait.placement.mos_equals_bz", MODEL, "noise-free offset walker: "
                           "lateral margin of stability at every detected heel strike vs b_z "
                           "(2.16b) (placement noise 1e-7 m), max |error| (m; limited by the "
                           "one-sided cubic fit of the cosh/sinh CoM and the sub-sample heel "
                           "strikes)", tr0.b_z,
                           float(f0.mos_lateral.mean()), e0, 5e-4))
    for ctrl, k in (("positional", 0.101), ("offset", 0.0)):
        tr = hof_tracks(100.0, 100.0, 1e-5, controller=ctrl, k=k, seed=4)
        f = fit_recording(Recording(tr.time, tr.data, tr.names), com="com_x,com_z",
                          foot="left_x,left_z,right_x,right_z", leg_length=9.81 / tr.omega**2)
        fit = f.positional if ctrl == "positional" else f.offset
        lo, hi = fit.b_z_interval
        half = (hi - lo) / 2
        out.append(CheckResult(f"gait.placement.{ctrl}.b_z", MODEL, f"{ctrl} tracks (200 steps, "
                               "detected heel strikes, noise 1e-5 m): fitted b_z vs the true "
                               "one, |error| / standard error (3 SE)", tr.b_z, fit.b_z,
                               abs(fit.b_z - tr.b_z) / (half / 1.96), 3.0))
        klo, khi = f.positional.k_interval
        out.append(CheckResult(f"gait.placement.{ctrl}.k", MODEL, f"{ctrl} tracks: fitted k vs "
                               "the true one, |error| / standard error (3 SE)", k,
                               f.positional.k, abs(f.positional.k - k) / ((khi - klo) / 3.92),
                               3.0))
        out.append(CheckResult(f"gait.placement.{ctrl}.better", MODEL, f"{ctrl} tracks: the "
                               "controller with the lower BIC is the one that walked (1 = yes)",
                               1.0, float(f.better == ctrl), float(f.better != ctrl), 0.0))
    return out


@check(MODEL)
def real_recording() -> list[CheckResult]:
    """The bundled real recording runs with defaults and gives finite multipliers and intervals."""
    from symgait.gait.phasewise import phase_multipliers
    from symgait.gait.pipeline import prepare
    from symgait.gait.realdata import example_events, example_recording

    sd = prepare(example_recording(), events=example_events())
    res = phase_multipliers(sd.states, n_boot=200)
    ok = bool(np.all(np.isfinite(res.max_abs)) and np.all(np.isfinite(res.max_abs_interval))
              and np.all(res.max_abs_interval[:, 0] <= res.max_abs_interval[:, 1]))
    return [CheckResult("gait.real.gaitpy_lumbar", MODEL, f"real lumbar accelerometry (gaitpy "
                        f"demo, {sd.strides.n} strides, 3 channels, default phases): finite "
                        f"multipliers and ordered intervals at all {len(res.phases)} phases "
                        f"(median max |FM| {float(np.median(res.max_abs)):.3f}); 1 = yes", 1.0,
                        float(ok), float(not ok), 0.0)]
