"""Coverage of the figures of chapters 4 and 5 of seed 001 and of the abstract's claim.

Used by :func:`symgait.lyapunov.coverage.items`; each verdict is computed from
registered checks and our runs, with the printed numbers of
:mod:`symgait.lyapunov.printed` beside ours.

Examples
--------
>>> from symgait.lyapunov.coverage_figures import fig46_summary
>>> s = fig46_summary()
>>> s["cells"]
494
"""

from __future__ import annotations

import functools
import math

from symgait.verify.coverage import CoverageItem, check_results, from_checks

SEED = "001_3a8d4396c689bdcf.txt"


def _item(item: str, verdict: str, detail: str, where: str) -> CoverageItem:
    return CoverageItem(SEED, item, verdict, detail, where)


@functools.lru_cache(maxsize=1)
def fig46_summary() -> dict:
    """Our classification of the thesis's grid of Gamma (5 deg x 0.1 rad/s, 10 s per cell).

    Returns
    -------
    dict
        ``cells``, ``counts`` (per outcome), ``controllable`` (cells controllable at t = 0),
        ``converges_controllable`` (converging cells among them), ``undecided``.

    Examples
    --------
    >>> fig46_summary()["undecided"]
    0
    """
    from collections import Counter

    from symgait.lyapunov.region import stability_region
    from symgait.standing.bounds import torque_bounds

    res = stability_region(progress=False, workers=1)
    b = torque_bounds([r["theta"] for r in res], [r["thetadot"] for r in res])
    ctrl = [bool(c) for c in b["controllable"]]
    counts = Counter(r["outcome"] for r in res)
    return {"cells": len(res), "counts": dict(counts), "controllable": sum(ctrl),
            "converges_controllable": sum(1 for r, c in zip(res, ctrl, strict=True)
                                          if c and r["outcome"] == "converges"),
            "undecided": counts.get("undecided", 0)}


def _fig43_46() -> list[CoverageItem]:
    from symgait.lyapunov.checks_region import named_runs

    ref, ref_detail = from_checks(["symgait.lyapunov.checks_region.region_vs_scipy_referee"])
    runs = named_runs()
    labels = {k: (r["printed"]["converges"], r["criteria"].outcome == "converges")
              for k, r in runs.items()}
    wrong = [k for k, (p, o) in labels.items() if p != o]
    s = fig46_summary()
    grid = (f"thesis grid: {s['cells']} cells, " + ", ".join(
        f"{k} {v}" for k, v in sorted(s["counts"].items())) + f"; {s['controllable']} "
        "controllable at t = 0")
    fig43 = _item(
        "Figure 4.3", "differs" if wrong or ref != "agrees" else "agrees",
        f"{grid}; the cells the text names: " + ", ".join(
            f"{k} printed {'dot' if p else 'star'}, ours {'dot' if o else 'star'}"
            for k, (p, o) in labels.items()) + (" (D3: erratum yang2007:4.6.D3)" if "D3" in wrong
                                                else "") + f"; SciPy referee: {ref_detail}; the "
        "Pai and Patton (1997) curve is drawn, not tabulated: not compared",
        "lyapunov_region.png; checks lyapunov.region.referee.*")
    frac = s["converges_controllable"] / max(s["controllable"], 1)
    small = frac < 0.5
    grey = s["undecided"] == 0
    fig46 = _item(
        "Figure 4.6", "agrees" if small and grey and ref == "agrees" else "differs",
        f"{grid}; 'the stability region only takes a small portion of the controllable "
        f"region': {s['converges_controllable']} of {s['controllable']} controllable cells "
        f"converge ({100 * frac:.0f} %, < 50 %: {small}); 'outside the stars ... the biped "
        "falls in the uncontrollable region': every non-converging run ends where no torque "
        f"meets the constraints (falls: a friction/COP pair; leaves: all five), undecided "
        f"{s['undecided']}; SciPy referee: {ref}", "lyapunov_region.png; "
        "checks lyapunov.region.referee.*")
    return [fig43, fig46] + _named_figures(runs)


def _named_figures(runs: dict) -> list[CoverageItem]:
    s1, d3 = runs["S1"], runs["D3"]
    c, p = s1["criteria"], s1["printed"]
    ok = (c.outcome != "converges" and abs(c.t_over_support - p["t_over_support"]) <= 0.1
          and abs(c.thetadot_at_1s - p["thetadot_near_zero"]) <= 0.1)
    out = [_item(
        "Figure 4.4", "agrees" if ok else "differs",
        f"S1 = (10 deg, -1.1 rad/s): printed star (does not converge), centre of mass over the "
        f"foot within {p['t_over_support']:g} s, thetadot ~ {p['thetadot_near_zero']:g} rad/s "
        f"at ~1 s, then falls; ours {c.outcome} at t = {c.t_end:.3f} s (referee "
        f"{s1['referee']['outcome']} at {s1['referee']['t_end']:.3f} s), over the foot at "
        f"{c.t_over_support:.3f} s, thetadot(1 s) = {c.thetadot_at_1s:.3f} rad/s, slowest "
        f"|thetadot| {c.min_speed:.3f} at {c.t_min_speed:.2f} s (tolerance 0.1 s, 0.1 rad/s)",
        "lyapunov_fig4_4.png; check lyapunov.fig4_4.S1.outcome")]
    c = d3["criteria"]
    out.append(_item(
        "Figure 4.5", "agrees" if c.outcome == "converges" else "differs",
        f"D3 = (50 deg, -2.6 rad/s): printed dot, over the heel within 1 s, thetadot(1 s) = "
        f"{d3['printed']['thetadot_at_1s']:g}, transient ~{d3['printed']['transient']:g} s; "
        f"ours {c.outcome} at t = {c.t_end:g} s: |thetadot0| > thetadot_cr1(50 deg) = "
        f"{d3['cr1']:.4f} rad/s (thetadot_cr2 {d3['cr2']:.4f}), infeasible at t = 0 for any "
        "controller (erratum yang2007:4.6.D3; referee "
        f"{d3['referee']['outcome']} at {d3['referee']['t_end']:g} s)",
        "lyapunov_fig4_5.png; checks lyapunov.fig4_5.D3.*"))
    return out


def chapter4() -> list[CoverageItem]:
    """Figures 4.1-4.6.

    Returns
    -------
    list of CoverageItem

    Examples
    --------
    >>> [i.item for i in chapter4()][:2]  # doctest: +SKIP
    ['Figure 4.1', 'Figure 4.2']
    """
    from symgait.lyapunov.controller import simulate
    from symgait.lyapunov.printed import FIG_4_2

    v41, d41 = from_checks(["symgait.lyapunov.checks.closed_loop_bounds_vs_standing"],
                           agree="reproduced")
    out = [_item("Figure 4.1", v41, "same structure: state feedback tau_PD = K_p theta + K_d "
                 "thetadot, switched to the bound it crosses (tau = clip(tau_PD, tau_lower(x), "
                 "tau_upper(x)), the bounds from the five ground constraints (3.4) at the "
                 "measured state), driving the biped (4.1); the fall test (critical "
                 "velocities) ends the run. Bounds vs the standing package: " + d41,
                 "symgait.lyapunov.closedloop; checks lyapunov.biped.bounds_vs_*")]
    run = simulate(FIG_4_2["theta0"], FIG_4_2["thetadot0"], duration=8.0, record=False)
    rec = run.outcome == "running" and bool(abs(run.x[-1]).max() < 1e-3)
    v42, d42 = from_checks(["symgait.lyapunov.checks.fig42_outcome_vs_solve_ivp"])
    out.append(_item(
        "Figure 4.2", "agrees" if rec == FIG_4_2["recovers"] and v42 == "agrees" else "differs",
        f"from (0, -0.6 rad/s): printed recovers after ~{FIG_4_2['oscillates_s']:g} s of "
        f"oscillation; ours with Table 4.1 {run.outcome} at t = {run.t_end:.3f} s (recovers: "
        f"{rec}; erratum yang2007:4.5.1.fig4_2; recovers for small I, report table); "
        f"conventional PD leaves the bounds, as printed; vs solve_ivp: {d42}",
        "lyapunov_fig4_2.png; check lyapunov.biped.fig4_2.*"))
    return out[:2] + _fig43_46()


def chapter5() -> list[CoverageItem]:
    """Figures 5.1-5.4.

    Returns
    -------
    list of CoverageItem

    Examples
    --------
    >>> [i.item for i in chapter5()][0]  # doctest: +SKIP
    'Figure 5.1'
    """
    from symgait.lyapunov.balance_criteria import support_criteria
    from symgait.lyapunov.checks_tables import best_settings_spectra

    c = support_criteria(math.pi / 36, -0.1)
    out = [_item("Figure 5.1", "agrees" if c.outcome == "converges" else "differs",
                 f"from (pi/36, -0.1 rad/s): printed settles, torque within the bounds; ours "
                 f"{c.outcome}, settles (5 % band) at {c.settling:.2f} s, torque within the "
                 "bounds by construction (saturation); the text's 'after around 15 seconds' "
                 "is erratum yang2007:5.3.settling", "lyapunov_fig5_1.png")]
    v, d = from_checks(["symgait.lyapunov.checks.thesis_exponents_base2"])
    out.append(_item("Figure 5.2", v, "running model-based exponents redrawn; the 100 s values "
                     "as bits/s vs the printed -10.3318, -18.0704: " + d,
                     "lyapunov_fig5_2.png; check lyapunov.biped.thesis.*"))
    s = best_settings_spectra()
    r3, r4 = s["5.3"], s["5.4"]
    out.append(_item(
        "Figure 5.3", "agrees" if tuple(r3["pair"]) == (4, 5) else "differs",
        f"printed: the 4th and 5th of the five exponents are closest to the model; ours at "
        f"{r3['setting']}: {', '.join(f'{v:.3f}' for v in r3['all'])} bits/s, closest pair "
        f"{r3['pair']} ({r3['pair_error']:.1f} %), columns 4, 5 {r3['average']:.1f} % "
        "(spurious exponents of the 5-D embedding; all settings in the figure)",
        "lyapunov_fig5_3.png; check lyapunov.table_5_3.best.closest_pair"))
    ok = r4["average"] < 10.0 and max(r4["error"]) < 15.0
    out.append(_item(
        "Figure 5.4", "agrees" if ok else "differs",
        f"printed: second-order 2-D estimates meet the standard (each < 15 %, mean < 10 %) at "
        f"nine settings; ours at {r4['setting']}: errors {r4['error'][0]:.2f}, "
        f"{r4['error'][1]:.2f} % (mean {r4['average']:.2f} %); all settings in the figure",
        "lyapunov_fig5_4.png; check lyapunov.table_5_4.best.average_error"))
    return out


def claims() -> list[CoverageItem]:
    """The abstract's 6.74 % / 6.84 % claim.

    Returns
    -------
    list of CoverageItem

    Examples
    --------
    >>> claims()[0].item  # doctest: +SKIP
    'abstract: 6.74 % vs 6.84 %'
    """
    from symgait.lyapunov.checks_tables import best_settings_spectra, mean_error
    from symgait.lyapunov.printed import MIN_AVERAGE_ERROR
    from symgait.lyapunov.series_tables import THESIS_REFERENCE, THESIS_TABLES

    recomputed = {}
    for name in ("5.4", "5.3"):
        t = THESIS_TABLES[name]
        recomputed[name] = min((mean_error((v[0], v[2]), THESIS_REFERENCE), k)
                               for k, v in t.rows.items())
    printed_ok = all(abs(recomputed[n][0] - MIN_AVERAGE_ERROR[n][0]) <= 0.006
                     and recomputed[n][1] == MIN_AVERAGE_ERROR[n][1] for n in recomputed)
    s = best_settings_spectra()
    better = s["5.4"]["average"] < s["5.3"]["average"]
    status = {r.id: r.status for r in check_results(
        "symgait.lyapunov.checks_tables.series_tables_best_settings")}
    return [_item(
        "abstract: 6.74 % vs 6.84 %", "agrees" if printed_ok and better else "differs",
        "'for nonlinear mapping the minimum average relative error is 6.74 %, for linear "
        "mapping 6.84 %': recomputed from the printed tables "
        + ", ".join(f"Table {n}: {v:.3f} % at {k}" for n, (v, k) in recomputed.items())
        + " -- an improvement of 0.10 percentage points, not of 6.74 %; ours at those "
        f"settings: second-order 2-D {s['5.4']['average']:.2f} %, 5-D linear (columns 4, 5) "
        f"{s['5.3']['average']:.2f} % (its best pair {s['5.3']['pair_error']:.2f} %): the "
        f"second-order map is better, by far more than printed; checks {status}",
        "check lyapunov.table_5_*.best.*; report Tables 5.2-5.4")]
