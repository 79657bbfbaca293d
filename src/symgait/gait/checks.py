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
#: Coverage design: compass walker, strides per recording, nominal level, resamples, sampling
#: rate, measurement and per-stride process noise.  The process noise is small enough for the
#: walker to stay in its linear regime (at 1e-3 its nonlinearity adds about +0.02 to the
#: largest modulus the data show, 0.5 SD at 240 strides), so the exact multipliers of the
#: linearised stride map are the truth; the measurement noise is a tenth of it.
COVER = {"model": "compass", "strides": 60, "level": 0.90, "n_boot": 200, "rate": 100.0,
         "noise": 1e-5, "process_noise": 1e-4}
#: Stride counts of the heavy coverage check: the short one (where the interval is known to
#: under-cover, docs/gait.md) and a long one (where it should be nominal).
COVER_FULL = (60, 240)


def walker_recording_states(r, phases: str, derivatives: bool = False, channels=None):
    from symgait.gait.recording import Recording
    from symgait.gait.strides import cut_strides, phase_states

    names = channels or r.names[:4]
    rec = Recording(r.time, r.data, r.names).select(list(names))
    return phase_states(rec, cut_strides(r.events), phases, derivatives=derivatives)


def coverage_study(reps: int, phases: str = "50", seed: int = 11,
                   strides: int | None = None) -> dict:
    """Recordings of the compass walker, phase-wise intervals, coverage of the exact multiplier.

    The recordings' states at each phase are stacked (recordings in place of
    phases) into one vectorised :func:`~symgait.gait.phasewise.phase_multipliers`
    call per phase, with independent bootstrap draws per recording.
    """
    from symgait.gait.phasewise import BOOT_BIAS_WARN, phase_multipliers
    from symgait.walkers.record import record_batch

    c = COVER
    recs = record_batch(c["model"], strides or c["strides"], c["rate"], c["noise"],
                        process_noise=c["process_noise"], reps=reps, seed=seed)
    truth = float(np.max(np.abs(recs[0].stride_multipliers)))
    per_rec = [walker_recording_states(r, phases).states for r in recs]      # (P, M, d) each
    m = min(s.shape[1] for s in per_rec)
    S = np.stack([s[:, :m] for s in per_rec], axis=1)                         # (P, reps, M, d)
    hits, above, est, width, warned = [], [], [], [], []
    for p, X in enumerate(S):
        res = phase_multipliers(X, "vaah", n_boot=c["n_boot"], level=c["level"],
                                seed=seed * 1000 + p, common_draws=False)
        lo, hi = res.max_abs_interval[:, 0], res.max_abs_interval[:, 1]
        hits.append((lo <= truth) & (truth <= hi))
        above.append(lo > truth)
        est.append(res.max_abs)
        width.append(hi - lo)
        warned.append(res.bootstrap_bias > BOOT_BIAS_WARN)
    return {"truth": truth, "coverage": np.mean(hits, axis=1), "n": reps, "strides": m,
            "above": np.mean(above, axis=1), "mean_estimate": np.mean(est, axis=1),
            "mean_width": np.mean(width, axis=1), "warned": np.mean(warned, axis=1)}


def _coverage_results(reps: int, phases: str, tag: str, strides: int | None = None,
                      nominal: bool = True) -> list[CheckResult]:
    """Coverage against the nominal level per phase, or (``nominal=False``) the documented
    under-coverage: the mean over the phases is below the level by more than 3 SE."""
    st = coverage_study(reps, phases, strides=strides)
    lvl = COVER["level"]
    se = math.sqrt(lvl * (1 - lvl) / reps)
    design = (f"over {reps} recordings of {st['strides']} strides (compiled engine, process "
              f"noise {COVER['process_noise']}, measurement noise {COVER['noise']}, "
              f"{COVER['rate']:g} Hz)")
    head = (f"{100 * lvl:.0f}% bias-corrected interval of max |multiplier|: coverage of the "
            f"compass walker's exact {st['truth']:.4f} {design}")
    if not nominal:
        cov = float(np.mean(st["coverage"]))
        per = ", ".join(f"{c:.3f} at {p}%" for p, c in zip(phases.split(","), st["coverage"],
                                                            strict=True))
        return [CheckResult(f"gait.floquet.coverage.{tag}", MODEL,
                            f"{head}: {per}, {100 * float(np.mean(st['above'])):.0f}% of "
                            f"intervals above it; mean / ({lvl} - 3 SE) <= 1 confirms the "
                            "documented under-coverage at short records", lvl, cov,
                            cov / (lvl - 3 * se), 1.0)]
    out = []
    for p, cov, above in zip(phases.split(","), st["coverage"], st["above"], strict=True):
        out.append(CheckResult(f"gait.floquet.coverage.{tag}.phase{p}", MODEL,
                               f"{head} at phase {p}%, {100 * above:.0f}% of intervals above "
                               f"it; |coverage - {lvl}| (3 SE + 0.01)", lvl, float(cov),
                               abs(float(cov) - lvl), 3 * se + 0.01))
    return out


@check(MODEL)
def floquet_coverage() -> list[CheckResult]:
    """Interval coverage over 100 synthetic recordings (phase 50%)."""
    return _coverage_results(100, "50", "quick")


@check(MODEL, heavy=True)
def floquet_coverage_full() -> list[CheckResult]:
    """Coverage over 400 recordings: under-coverage at 60 strides (3 phases), nominal at 240."""
    short, long = COVER_FULL
    return (_coverage_results(400, "25,50,75", f"full.M{short}", short, nominal=False)
            + _coverage_results(400, "50", f"full.M{long}", long))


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
