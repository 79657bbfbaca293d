"""Registered checks of the time-series methods against exact-Jacobian truths and nolds.

Every truth is computed here from the generating system
(:mod:`symgait.lyapunov.referees`): QR of the closed-form Jacobians of a map,
Benettin on the variational equations of a flow, ensemble and along the
sampled stretch of trajectory.  No literature number is typed in.
"""

from __future__ import annotations

import math

import numpy as np

from symgait.verify.checks import CheckResult, check

MODEL = "lyapunov"
QUICK_5000 = ("henon", "tinkerbell", "logistic", "lorenz")
"""The quick check's systems (5000 samples): a 2-D map, one needing d_E 3 (with a spurious
exponent to reject), a 1-D map and a flow; the rest of the suite and 20000 samples are heavy."""
QUICK_HELD_OUT = ("delayed_logistic", "tent", "henon_r0")
"""Held-out systems of the quick check (20000 samples; cheap maps, chosen for cost)."""


def _bar_results(row, tag: str, against: str = "ensemble", neg_tol: float = 0.10,
                 l1_tol: float = 0.05) -> list[CheckResult]:
    """The bar of issue 10 for one validation row, as check results."""
    e = row.errors
    suffix = "" if against == "ensemble" else "_along"
    truth = row.truth if against == "ensemble" else row.along
    where = f"{row.system}, {row.n} samples, noise-free, defaults"
    ours = row.ours[0] if row.ours else math.nan
    out = [CheckResult(f"{MODEL}.{tag}.{row.system}.lambda1", MODEL,
                       f"{where}: lambda_1 vs the {against} exact-Jacobian truth (rel.)",
                       ours, truth[0], e[f"lambda1{suffix}"], l1_tol)]
    if e.get(f"negative{suffix}") is not None:
        out.append(CheckResult(f"{MODEL}.{tag}.{row.system}.negative", MODEL,
                               f"{where}: negative exponent of the 2-D map vs the {against} "
                               "truth (rel.)", min(row.ours) if row.ours else math.nan,
                               truth[1], e[f"negative{suffix}"], neg_tol))
    if e.get(f"zero{suffix}") is not None:
        out.append(CheckResult(f"{MODEL}.{tag}.{row.system}.zero", MODEL,
                               f"{where}: the flow's zero exponent, min |lambda| / lambda_1",
                               min((abs(v) for v in row.ours), default=math.nan), 0.0,
                               e[f"zero{suffix}"], 0.15))
    out.append(CheckResult(f"{MODEL}.{tag}.{row.system}.spurious", MODEL,
                           f"{where}: reported exponents without a true partner "
                           f"(ours {', '.join(f'{v:.3g}' for v in row.ours)})",
                           len(row.ours), len(truth), float(e[f"spurious{suffix}"]), 0.0))
    return out


def _suite_5000(names) -> list[CheckResult]:
    from symgait.lyapunov.validation import run_suite

    out = []
    for row in run_suite(names, 5000):
        if row.reliable:
            out += _bar_results(row, "series5000", "along the series", neg_tol=0.20)
        else:  # an honest refusal is right; the 20000-sample bar asks for the numbers
            out.append(CheckResult(
                f"{MODEL}.series5000.{row.system}.refused", MODEL,
                f"{row.system}, 5000 samples: flagged unreliable (verdict {row.verdict}, "
                f"classification {', '.join(row.classification)}): no number claimed, so "
                "nothing wrong reported (error = reported exponents)", "refused",
                "no claim", float(len(row.ours) and row.ours[0] > 0), 0.0))
    return out


@check(MODEL)
def series_suite_5000_subset():
    """Defaults on 5000 samples of four suite systems vs the truth along the sampled stretch.

    At 5000 samples the finite-time exponents of the slowly mixing flows
    differ from the ensemble values by up to ~7 %, so the method is judged
    against the exact-Jacobian spectrum of the very trajectory sampled; the
    negative exponent of a 2-D map within 20 % (10 % is the 20000-sample bar).
    """
    return _suite_5000(QUICK_5000)


@check(MODEL, heavy=True)
def series_suite_5000():
    """The 5000-sample check on the rest of the suite."""
    from symgait.lyapunov.systems import SUITE

    return _suite_5000([s for s in SUITE if s not in QUICK_5000])


@check(MODEL, heavy=True)
def series_suite_20000():
    """The issue's bar on every suite system, 20000 noise-free samples, ensemble truth."""
    from symgait.lyapunov.systems import SUITE
    from symgait.lyapunov.validation import run_suite

    out = []
    for row in run_suite(SUITE, 20000):
        out += _bar_results(row, "series20000", "ensemble")
    return out


def _held_out(names, tag: str, n: int = 20000) -> list[CheckResult]:
    """Held-out systems: no confident wrong answer (the bar met, or the method says unreliable).

    Error 1 for a ``"wrong"`` outcome (:func:`~symgait.lyapunov.validation.outcome`:
    flagged reliable but a reported value outside the bar), else 0; the
    description names the outcome, our values and the truth.
    """
    from symgait.lyapunov.validation import run_suite

    out = []
    for row in run_suite(names, n):
        ours = ", ".join(f"{v:.4g}" for v in row.ours) or "none"
        out.append(CheckResult(
            f"{MODEL}.{tag}.{row.system}.outcome", MODEL,
            f"{row.system}, {n} samples, noise-free, defaults: outcome '{row.outcome}' "
            f"(meets the bar / flagged unreliable / warned = reliable, a value outside the "
            f"bar, and the result warns lambda_1 is not known to 5 % / partial = reliable and "
            f"every reported value within the bar / wrong = none of these, a confident wrong "
            f"answer; must not be wrong); ours {ours} (+-{100 * row.precision:.3g} %), truth "
            f"{', '.join(f'{v:.4g}' for v in row.truth)}, verdict {row.verdict}, "
            f"reliable {row.reliable}, wrong reported values {row.errors['violations']}",
            row.outcome, ", ".join(f"{v:.4g}" for v in row.truth),
            float(row.outcome == "wrong"), 0.0))
    return out


@check(MODEL, heavy=True)
def series_held_out_20000():
    """First held-out set: no confident wrong answer (bar met or flagged unreliable)."""
    from symgait.lyapunov.systems import HELD_OUT

    return _held_out(HELD_OUT, "heldout20000")


@check(MODEL, heavy=True)
def series_held_out_2_20000():
    """Second held-out set (phase 3): no confident wrong answer."""
    from symgait.lyapunov.systems import HELD_OUT_2

    return _held_out(HELD_OUT_2, "heldout2_20000")


@check(MODEL, heavy=True)
def series_held_out_3_20000():
    """Third held-out set (1-D maps) and random parameter draws: no confident wrong answer."""
    from symgait.lyapunov.systems import HELD_OUT_3, RANDOM

    return _held_out(HELD_OUT_3 + RANDOM, "heldout3_20000")


@check(MODEL, heavy=True)
def series_held_out_4_20000():
    """Fourth held-out set and random draws of flows and a map: no confident wrong answer."""
    from symgait.lyapunov.systems import HELD_OUT_4, RANDOM_2

    return _held_out(HELD_OUT_4 + RANDOM_2, "heldout4_20000")


@check(MODEL)
def series_held_out_quick():
    """Quick: two held-out maps and one random draw, 20000 samples."""
    return _held_out(QUICK_HELD_OUT, "heldout_quick")


def _ar2(n: int, thetas=(math.pi / 2, math.pi / 5, math.pi / 12)) -> list[CheckResult]:
    from symgait.lyapunov.systems import ar2_series
    from symgait.lyapunov.timeseries import series_spectrum

    out = []
    for theta in thetas:
        r = series_spectrum(ar2_series(n, theta=theta, seed=3))
        pos = [v for v in r.exponents if v > 0]
        out.append(CheckResult(
            f"{MODEL}.ar2.{n}.theta{theta:.2f}", MODEL,
            f"AR(2), roots 0.9 e^(+-{theta:.2f} i), 5 % noise, {n} samples: verdict "
            f"'{r.verdict}' must not be 'chaotic', no positive exponent reported (error = "
            "positive exponents + chaotic verdict; true exponents ln 0.9 = -0.105)",
            r.verdict, "not clearly chaotic",
            float(len(pos) + (r.verdict == "chaotic")), 0.0))
    return out


@check(MODEL)
def ar2_not_chaotic():
    """A stable linear stochastic process (AR(2), 5 % noise) is not called chaotic (5000)."""
    return _ar2(5000, (math.pi / 5,))


@check(MODEL, heavy=True)
def ar2_not_chaotic_more():
    """The AR(2) case at two more root angles (5000) and at three with 20000 samples."""
    return _ar2(5000, (math.pi / 2, math.pi / 12)) + _ar2(20000)


@check(MODEL)
def divergence_vs_nolds():
    """Our Rosenstein/Kantz slopes vs nolds.lyap_r (defaults) and the exact-Jacobian lambda_1.

    Two maps of 2000 samples (nolds' O(N^2) loop makes larger sizes slow):
    our error must not exceed nolds' (nor 10 %).
    """
    from symgait.lyapunov.divergence import divergence
    from symgait.lyapunov.referees import nolds_lyap_r, truth_spectrum
    from symgait.lyapunov.systems import SYSTEMS

    out = []
    for name in ("henon", "tinkerbell"):
        s = SYSTEMS[name]
        x = s.series(2000)
        lam = truth_spectrum(s, n=100_000)[0]
        ours = divergence(x)
        nl = nolds_lyap_r(x)
        err_n = abs(nl - lam) / lam
        for what, v in (("rosenstein", ours.rosenstein_exponent),
                        ("kantz", ours.kantz_exponent)):
            err = abs(v - lam) / lam
            out.append(CheckResult(
                f"{MODEL}.divergence.{name}.{what}", MODEL,
                f"{name}, 2000 samples: {what} slope vs exact lambda_1 (rel.); nolds.lyap_r "
                f"{nl:.4g} is {100 * err_n:.0f} % off (tolerance: the larger of 10 % and "
                "nolds' error)", v, lam, err, max(0.10, err_n)))
    return out


@check(MODEL, heavy=True)
def standard_errors_honest():
    """Reported standard errors vs the spread of lambda_1 over 8 independent stretches."""
    from symgait.lyapunov.systems import SYSTEMS
    from symgait.lyapunov.timeseries import series_spectrum

    out = []
    for name, n in (("henon", 5000), ("lorenz", 5000)):
        s = SYSTEMS[name]
        x = s.series(8 * n)
        ests = [series_spectrum(x[i * n:(i + 1) * n], dt=s.dt) for i in range(8)]
        lam = np.array([r.all_exponents[0] for r in ests])
        se = float(np.mean([r.all_standard_errors[0] for r in ests]))
        spread = float(np.std(lam, ddof=1))
        ratio = se / spread
        out.append(CheckResult(
            f"{MODEL}.standard_error.{name}", MODEL,
            f"{name}, 8 x {n} samples: mean reported SE of lambda_1 / standard deviation of "
            "the 8 estimates (error = |ln ratio|, 0.69 allows a factor 2)",
            se, spread, abs(math.log(max(ratio, 1e-300))), math.log(2.0)))
    return out
