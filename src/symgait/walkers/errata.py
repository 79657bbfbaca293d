"""Errata of the walkers: published forms and numbers against the derivation and simulation.

Garcia et al. (1998): printed equations and multipliers of the simplest
walker.  Seed ``000_a4ab134156a9ec65.txt`` (Khazenifard 2017, ch. 3.2.3): the
"actual" multipliers of its walking model, which came from a 300-stride
estimate, and the M = 10 column of Tables 7-9 for a 10-D state
(:func:`walking_model_errata`, numbers from the data of the checks in
:mod:`symgait.walkers.checks_estimators`).

Examples
--------
>>> [e.equation for e in published_number_errata()][0]
'garcia1998:multipliers_long_gamma0.009'
"""

from __future__ import annotations

from typing import Any


def errata(ds: Any) -> list:
    """Printed (published) forms against the derivation; impact forms on ``phi = 2 theta``.

    Parameters
    ----------
    ds : DerivationSet
        The walkers' derivation set.

    Returns
    -------
    list of Erratum
        Printed formulas that differ from the derivation, then the published
        numbers' and the walking model's errata.
    """
    import sympy as sp

    from symgait.symbolic import compare_printed

    th, ph, thd, phd = sp.symbols("theta phi thetadot phidot")
    gamma = sp.Symbol("gamma", real=True)
    out = []
    for pr in ds.printed:
        derived = ds.expr(pr.id)
        on_guard = "impact" in pr.id

        def sample(rng: Any, on_guard: bool = on_guard) -> dict:
            t = rng.uniform(-0.5, 0.5)
            return {th: t, ph: 2 * t if on_guard else rng.uniform(-1, 1),
                    thd: rng.uniform(-1, 1), phd: rng.uniform(-1, 1),
                    gamma: rng.uniform(0, 0.1)}

        e = compare_printed(pr, derived, sample)
        if e is not None:
            out.append(e)
    out.extend(published_number_errata())
    out.extend(walking_model_errata())
    return out


def published_number_errata() -> list:
    """Published multipliers of the simplest walker that are less accurate than printed.

    The numbers are the multipliers at ``gamma = 0.009`` listed with the 1998
    simulation code accompanying Garcia et al. (long-period gait
    ``-0.19120868949940 +/- 0.55633363687106 i``, short-period gait
    ``4.000, 0.459``); ours are recomputed here (AD Jacobian) and confirmed by
    the independent SciPy referee in ``walkers.simplest.scipy_*`` checks.
    """
    from symgait.symbolic import Erratum
    from symgait.walkers import simplest as s
    from symgait.walkers.poincare import find_gait

    long = find_gait("simplest", {"gamma": s.PUBLISHED_GAMMA})
    lam = complex(long.multipliers[0])
    short = find_gait("simplest", {"gamma": s.PUBLISHED_GAMMA}, s.SHORT_GUESS)
    mu = sorted((abs(z) for z in short.multipliers), reverse=True)[:2]
    pe = s.PUBLISHED_EIG
    err = f"{abs(lam - pe):.1e}".replace("e-0", "e-")
    return [
        Erratum(
            equation="garcia1998:multipliers_long_gamma0.009",
            printed=f"{pe.real:.14f} +/- {pe.imag:.14f} i",
            derived=f"{lam.real:.10f} +/- {lam.imag:.10f} i",
            counterexample={"parameters": {"gamma": s.PUBLISHED_GAMMA},
                            "printed_value": [pe.real, pe.imag],
                            "derived_value": [round(lam.real, 10), round(lam.imag, 10)]},
            note="The long-period gait's multipliers are listed with 14 digits but only about "
                 f"two are right (|error| {err}), although the listed fixed point "
                 "agrees with ours to 1e-10. Our value is the eigenvalue of the stride map's "
                 "Jacobian by algorithmic differentiation and agrees to 1e-8 with SciPy DOP853 "
                 "(tol 1e-13) plus central differences; the listed one was probably computed "
                 f"from a coarser finite-difference Jacobian. |lambda| is {abs(lam):.4f}, not "
                 f"{abs(pe):.4f}.",
            extra={"seed": "garcia1998 (simulation code accompanying the paper)"},
        ),
        Erratum(
            equation="garcia1998:multipliers_short_gamma0.009",
            printed=", ".join(f"{v:.3f}" for v in s.PUBLISHED_SHORT_EIG),
            derived=f"{mu[0]:.6f}, {mu[1]:.6f}",
            counterexample={"parameters": {"gamma": s.PUBLISHED_GAMMA},
                            "printed_value": list(s.PUBLISHED_SHORT_EIG),
                            "derived_value": [round(float(mu[0]), 6), round(float(mu[1]), 6)]},
            note="The short-period (unstable) gait's multipliers are listed to three decimals "
                 f"as 4.000 and 0.459; recomputed they are {mu[0]:.4f} and {mu[1]:.4f} (SciPy "
                 "referee agrees to 1e-8), so the third decimal of both is wrong.",
            extra={"seed": "garcia1998 (simulation code accompanying the paper)"},
        ),
    ]


def walking_model_errata() -> list:
    """Seed 000's walking model: its "actual" multipliers and the M = 10 column of Tables 7-9.

    Counter-examples on our five-link biped (exact multipliers from the AD
    Jacobian; 60 seeded series at noise SD 1e-3, the data of the check
    ``walkers.fivelink.actual300_*``), and for the printed maximum alone the
    sampling SD of a 300-stride least-squares estimate of an AR(1) coefficient
    0.8436, ``sqrt((1 - lambda^2) / 299)``.
    """
    import math

    import numpy as np

    from symgait.symbolic import Erratum
    from symgait.walkers.checks_estimators import (
        NOISE,
        REPS,
        SINGULAR_LOG10_COND,
        WALKER,
        check_series,
        initial_only_cond,
        statistic,
    )
    from symgait.walkers.printed import ACTUAL, ACTUAL_STRIDES, SEED_000, walker_tables

    X, gait = check_series("normal")
    ex = np.abs(gait.multipliers)
    est = {k: statistic("yw", X, ACTUAL_STRIDES, k) for k in ("mean", "max")}
    bias = {k: float(est[k].mean() - (ex.mean() if k == "mean" else ex.max())) for k in est}
    sd = {k: float(est[k].std(ddof=1)) for k in est}
    sd_1d = math.sqrt((1 - ACTUAL["max"] ** 2) / (ACTUAL_STRIDES - 1))
    vaah100 = min(t["rows"][(fm, "vaah")][-1] for t in walker_tables().values()
                  for fm in ACTUAL.values())
    extra = {"seed": SEED_000}
    other = (f"  Read instead as one initial perturbation followed by {ACTUAL_STRIDES} noise-free "
             "strides, the fit is not determined at all: S_f is numerically singular (condition "
             f"number above 1e{SINGULAR_LOG10_COND:g} on the walker and on its linear map; the "
             "perturbation decays onto the dominant mode)."
             if min(initial_only_cond()) > SINGULAR_LOG10_COND else "")
    return [
        Erratum(
            equation="khazenifard2017:walker.actual_multipliers",
            printed=f"'actual' multipliers mean {ACTUAL['mean']}, max {ACTUAL['max']} from "
                    f"running the model for {ACTUAL_STRIDES} strides (the truth of Tables 7-9)",
            derived=f"a {ACTUAL_STRIDES}-stride estimate is off the exact multipliers by far "
                    f"more than the printed biases: mean modulus {bias['mean']:+.4f}, max "
                    f"{bias['max']:+.4f}, SD of one estimate {sd['mean']:.4f} / {sd['max']:.4f} "
                    f"({WALKER}, {REPS} series)",
            counterexample={"model": WALKER, "noise_sd": NOISE, "series": REPS,
                            "exact_mean": round(float(ex.mean()), 4),
                            "exact_max": round(float(ex.max()), 4),
                            "bias_mean": round(bias["mean"], 4),
                            "bias_max": round(bias["max"], 4),
                            "sd_mean": round(sd["mean"], 4), "sd_max": round(sd["max"], 4),
                            "ar1_sd_at_printed_max": round(sd_1d, 4),
                            "smallest_printed_vaah_bias_M100": vaah100},
            note="Section 3.2.3 takes the 'actual' Floquet multipliers from a 300-stride run, "
                 "and Tables 7-9 measure every bias against them, down to "
                 f"{vaah100:.1e} (VAAH, M = 100).  But an estimate from 300 strides is itself "
                 "uncertain and biased: on our ten-dimensional five-link biped the Yule-Walker "
                 f"estimate from 300 noisy strides has a mean modulus {bias['mean']:+.3f} off "
                 f"the exact {ex.mean():.4f} (the nine near-zero multipliers are estimated with "
                 "moduli of order sqrt(d/M)), and one estimate of the largest modulus scatters "
                 f"by {sd['max']:.3f}; even for a lone AR(1) coefficient {ACTUAL['max']} the "
                 f"sampling SD over 299 pairs is {sd_1d:.4f}.  Biases below about 1e-2 against "
                 "such a reference cannot be resolved." + other,
            extra=extra,
        ),
        tables_m10_erratum()]


def tables_m10_erratum() -> Any:
    """Tables 7-9 print biases at M = 10 for a 10-D state: the fit is not determined.

    Counter-example: the rank of the regressor moment matrix of 10 strides of
    our five-link data (the check ``walkers.fivelink.rank_M10``).
    """
    import numpy as np

    from symgait.floquet.estimators import moments
    from symgait.symbolic import Erratum
    from symgait.walkers.checks_estimators import WALKER, check_series
    from symgait.walkers.printed import SEED_000

    X = check_series("normal")[0]
    rank = int(np.max(np.linalg.matrix_rank(moments(X[:, :10, :], known_mean=False)[1])))
    return Erratum(
        equation="khazenifard2017:walker.tables_M10",
        printed="Tables 7-9: biases at M = 10 strides for the state S_K in R^10",
        derived=f"10 strides of a 10-D state give M - 1 = 9 regressors: the moment matrix "
                f"S_f has rank {rank} < 10 and the Yule-Walker (least-squares) Jacobian is "
                "not determined",
        counterexample={"model": WALKER, "strides": 10, "dimension": int(X.shape[-1]),
                        "rank_S_f": rank},
        note="Every estimator of the thesis starts from J = C1 S_f^-1 with S_f = sum of "
             "X_i X_i^T over the first M - 1 strides; for M = 10 and a 10-D state S_f is "
             f"singular (rank {rank} on our five-link data, by construction), so the M = 10 "
             "column of Tables 7-9 cannot come from the stated estimators; at least 11 "
             "strides are needed (symgait asks for d + 2 = 12).",
        extra={"seed": SEED_000},
    )
