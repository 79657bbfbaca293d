"""Coverage of Khazenifard (2017), walking-model part: Tables 7-9, Figures 24-36 and 40-41.

Tables 7-9 are decided from :func:`symgait.walkers.estimator_study.study`:
the thesis prints only the mean and maximum of its "actual" multipliers, and
the verdict is ``not reproducible`` when two linear maps that share them
give biases that differ beyond 3 SE (the table then depends on what is not
printed; :func:`table_verdict`); the detail adds the closest comparisons, our
five-link biped and the linear map cell by cell in our standard errors, and
what else is unstated (:data:`symgait.walkers.printed.UNSTATED`).  The
figures are redrawn on our walkers.  The text's claims are decided from the
registered check
:func:`symgait.walkers.checks_estimators.thesis_walker_study`, which measures
each claim's statistic against the exact multipliers on the walker and on a
linear-map referee.  No verdict is typed in.  The verdicts come from the quick
study in either mode of ``symgait reproduce`` (the full report's tables and
figures use the full study), so the coverage table does not depend on the mode.

Examples
--------
>>> decide(Effect(-0.5, 0.1), "negative")
'agrees'
>>> decide(Effect(0.2, 0.1), "zero")
'agrees'
"""

from __future__ import annotations

import statistics
from typing import Any

from symgait.verify.coverage import CoverageItem, verdict_monte_carlo
from symgait.walkers.checks_estimators import Effect
from symgait.walkers.printed import SEED_000

SECTION = "report: walkers, seed 000 (walking model)"
CHECK = "symgait.walkers.checks_estimators.thesis_walker_study"
Z = 3.0


def _item(item: str, verdict: str, detail: str, where: str) -> CoverageItem:
    return CoverageItem(SEED_000, item, verdict, detail, where)


def decide(effect: Effect, expect: str) -> str:
    """``agrees`` when ``effect`` is as the claim says (``"negative"``, ``"positive"``,
    ``"nonzero"``: beyond 3 SE; ``"zero"``: within 3 SE), else ``differs``.

    Parameters
    ----------
    effect : Effect
        Estimate and standard error.
    expect : {"negative", "positive", "nonzero", "zero"}
        The claim (``KeyError`` otherwise).

    Returns
    -------
    {"agrees", "differs"}

    Examples
    --------
    >>> from symgait.walkers.checks_estimators import Effect
    >>> decide(Effect(-1.0, 0.1), "negative"), decide(Effect(0.1, 0.1), "nonzero")
    ('agrees', 'differs')
    """
    z = effect.z
    ok = {"negative": z < -Z, "positive": z > Z, "nonzero": abs(z) > Z, "zero": abs(z) <= Z}
    return "agrees" if ok[expect] else "differs"


def compare_cells(study: Any, table: int, system: str) -> tuple[int, int, list[float]]:
    """Printed cells of a table within 3 SE of ``|our bias|``: ``(agree, total, z values)``.

    Parameters
    ----------
    study : WalkerStudy
        The estimator study.
    table : {7, 8, 9}
        Thesis table.
    system : str
        System of the study compared (e.g. ``"linear"``).

    Returns
    -------
    tuple
        ``(cells within 3 SE, cells, z value of each)``.
    """
    from symgait.walkers.printed import ACTUAL, TABLE_NOISE, WALKER_M_GRID, walker_tables

    rows = walker_tables()[table]["rows"]
    n_ok, zs = 0, []
    for stat, fm in ACTUAL.items():
        for method in ("yw", "burg", "vaah"):
            for c in study.series(system, TABLE_NOISE[table], method, stat):
                printed = rows[(fm, method)][WALKER_M_GRID.index(c.M)]
                v, d = verdict_monte_carlo(printed, abs(c.bias), c.se, printed_resolution=1e-5)
                n_ok += v == "agrees"
                zs.append(float(d.rsplit(": ", 1)[1].split()[0]))
    return n_ok, len(zs), zs


def _ratio(values: list[float], others: list[float]) -> float:
    return sum(abs(v) for v in values) / sum(abs(o) for o in others)


def table_verdict(study: Any, table: int) -> tuple[str, str]:
    """Verdict of Table 7, 8 or 9 and its reason.

    ``not reproducible`` when the printed biases depend on what the thesis does
    not print: the two linear maps with the printed mean and maximum modulus
    (:func:`symgait.walkers.estimator_study.spectrum_sensitivity`) give biases
    that differ beyond 3 SE in some cells.  Otherwise the printed cells are
    compared with the linear map's: ``agrees`` when every one is within 3 SE.

    Parameters
    ----------
    study : WalkerStudy
        The estimator study.
    table : {7, 8, 9}
        Thesis table.

    Returns
    -------
    tuple of str
        ``(verdict, reason)``.

    Examples
    --------
    >>> from symgait.walkers.estimator_study import study
    >>> table_verdict(study(), 7)[0]                 # doctest: +SKIP
    'not reproducible'
    """
    from symgait.walkers.estimator_study import spectrum_sensitivity
    from symgait.walkers.printed import ACTUAL, TABLE_NOISE

    n_dep, n, worst = spectrum_sensitivity(study, TABLE_NOISE[table])
    if n_dep:
        return "not reproducible", (
            f"the printed biases depend on the moduli the thesis does not print: two linear "
            f"maps with its mean {ACTUAL['mean']} and maximum {ACTUAL['max']} (nine other "
            f"moduli evenly spaced from 0.05, or all equal) differ beyond 3 SE in {n_dep} of "
            f"{n} cells (largest {worst:.0f} SE)")
    n_ok, n, zs = compare_cells(study, table, "linear")
    return ("agrees" if n_ok == n else "differs"), (
        f"the biases do not depend on the unprinted moduli (two spectra within 3 SE in every "
        f"cell, largest {worst:.1f} SE); {n_ok} of {n} printed cells within 3 SE of the "
        f"linear map's")


def table_items() -> list[CoverageItem]:
    """Tables 7-9: the verdict of :func:`table_verdict`, with the closest comparisons."""
    from symgait.walkers.estimator_study import study
    from symgait.walkers.printed import ACTUAL, ACTUAL_STRIDES, TABLE_NOISE, UNSTATED
    from symgait.walkers.printed import walker_tables as tables

    s = study()
    missing = "; ".join(what for what, _ in UNSTATED[:4])
    out = []
    for t, dist in TABLE_NOISE.items():
        verdict, why = table_verdict(s, t)
        parts = []
        for system, label in (("fivelink", "our five-link biped"),
                              ("linear", "the linear map with the printed multipliers")):
            n_ok, n, zs = compare_cells(s, t, system)
            parts.append(f"{label}: {n_ok} of {n} printed cells (M = 20..100) within 3 SE of "
                         f"our |bias|, median {statistics.median(zs):.0f} SE, largest "
                         f"{max(zs):.0f} SE")
        rows = tables()[t]["rows"]
        ratios = []
        for stat, fm in ACTUAL.items():
            printed = _ratio(rows[(fm, "vaah")][1:], rows[(fm, "yw")][1:])
            ours = _ratio([c.bias for c in s.series("fivelink", dist, "vaah", stat)],
                          [c.bias for c in s.series("fivelink", dist, "yw", stat)])
            ratios.append(f"{stat} {printed:.2f} printed, {ours:.2f} ours")
        ref = {k: s.cell("fivelink", "normal", "yw", ACTUAL_STRIDES, k).mean for k in ACTUAL}
        gap = {k: abs(s.cell("fivelink", dist, "vaah", 100, k).mean - ref[k]) for k in ACTUAL}
        like = ", ".join(f"{k} {1e4 * v:.0f}" for k, v in gap.items())
        detail = (f"{why}; also not stated: {missing} (so our walker is not the thesis's).  "
                  f"Closest comparisons, {dist} noise: " + "; ".join(parts) + ".  VAAH |bias| over "
                  "YW |bias| summed over M = 20..100: " + "; ".join(ratios) + ".  Measured like "
                  f"the thesis, against our own {ACTUAL_STRIDES}-stride Yule-Walker estimate, "
                  f"our VAAH bias at M = 100 is (x 10^4) {like} (printed "
                  f"{1e4 * rows[(ACTUAL['mean'], 'vaah')][-1]:.1f}, "
                  f"{1e4 * rows[(ACTUAL['max'], 'vaah')][-1]:.1f}).  The M = 10 column cannot "
                  "be computed for a 10-D state (erratum khazenifard2017:walker.tables_M10)")
        out.append(_item(f"Table {t}", verdict, detail,
                         f"{SECTION}, Table {t}; walkers.estimator_study"))
    return out


def figure_items() -> list[CoverageItem]:
    """Figure 24 (the model) and Figures 25-36, 40-41 (multipliers against M), redrawn."""
    from symgait.floquet.numbering import body_number
    from symgait.walkers.estimator_study import study
    from symgait.walkers.poincare import find_gait
    from symgait.walkers.printed import WALKER_FIGURES
    from symgait.walkers.report import figure_file, figure_pairs

    g = find_gait("fivelink")
    q = ", ".join(f"{v:.4f}" for v in g.fixed_point[:5])
    out = [_item("Figure 24", "reproduced", f"our point-foot five-link biped (l = 0.345 m as the "
                 f"thesis; masses and inertias of RABBIT) in the posture of its gait's fixed "
                 f"point just after heel strike, q = ({q}) rad; body caption: Figure "
                 f"{body_number(24)}", "walkers_fig24.png")]
    files = {n: figure_file(numbers) for _, numbers in figure_pairs() for n in numbers}
    s = study()
    for n, f in sorted(WALKER_FIGURES.items()):
        parts = []
        levels = (False, True) if f.higher_noise else (False,)
        for method in f.methods + (("yw",) if f.higher_noise else ()):
            for high in levels:
                cells = s.series("fivelink", f.dist, method, f.stat, high=high)
                at = f" at noise SD {cells[0].noise:.3g}" if f.higher_noise else ""
                parts.append(f"{method}{at} {cells[0].mean:.4f} (SD {cells[0].sd:.3f}) at "
                             f"M = {cells[0].M}, {cells[-1].mean:.4f} (SD {cells[-1].sd:.3f}) "
                             f"at M = {cells[-1].M}")
        where = ("five-link biped only; the higher level doubles the variance" if f.higher_noise
                 else f"noise SD {cells[0].noise:g}; the simplest walker and the compass gait "
                 "beside it")
        note = ("; subject read by elimination (captioned 'Mean ... uniform noise' like "
                "Figure 33)" if f.read_by_elimination else "")
        body = body_number(n)
        note += f"; body caption: Figure {body}" if body not in (None, n) else ""
        out.append(_item(f"Figure {n}", "reproduced",
                         f"five-link biped, {f.stat} modulus (exact {cells[0].exact:.4f}), "
                         f"{f.dist} noise ({where}): " + "; ".join(parts) + note,
                         "walkers_fig40_41.png" if f.higher_noise else files[n]))
    return out


def check_effects() -> tuple[dict[str, Effect], dict[str, Any]]:
    """The walker's statistic of every result of the study check, and the results by name."""
    from symgait.verify.coverage import check_results

    results = {r.id.rsplit(".", 1)[1]: r for r in check_results(CHECK)}
    effects = {name: Effect(r.closed_form["effect"], r.closed_form["se"])
               for name, r in results.items() if isinstance(r.closed_form, dict)}
    return effects, results


def _effects_text(effects: dict[str, Effect], names: list[str]) -> str:
    return "; ".join(f"{n} {effects[n].value:+.4g} +- {effects[n].se:.2g} "
                     f"({effects[n].z:+.1f} SE)" for n in names)


#: claim label -> (check results, what the claim says each effect is)
CLAIM_RULES: dict[str, tuple[tuple[str, ...], str]] = {
    "walking model: actual multipliers from 300 strides":
        (("actual300_mean", "actual300_max"), "zero"),
    "walking model: VAAH reduces the bias":
        (("claim_vaah_vs_yw_mean", "claim_vaah_vs_yw_max", "claim_vaah_vs_burg_mean",
          "claim_vaah_vs_burg_max"), "negative"),
    "walking model: VAAH independent of the noise distribution":
        (("claim_distribution_mean", "claim_distribution_max"), "zero"),
    "walking model, higher noise: YW biased":
        (("claim_high_noise_yw_mean", "claim_high_noise_yw_max"), "nonzero"),
    "walking model, higher noise: VAAH without bias":
        (("claim_high_noise_vaah_mean", "claim_high_noise_vaah_max"), "zero"),
    "walking model, higher noise: VAAH independent of the noise level":
        (("claim_noise_level_mean", "claim_noise_level_max"), "zero"),
}

#: What each claim's effects are, for the detail.
CLAIM_MEANING = {
    "walking model: actual multipliers from 300 strides":
        "the 300-stride Yule-Walker estimate minus the exact multipliers (an 'actual' value "
        "should be ~0)",
    "walking model: VAAH reduces the bias": "|bias| of VAAH minus |bias| of YW / Burg (< 0: "
                                            "reduced), M = 20, 50, 100, normal noise",
    "walking model: VAAH independent of the noise distribution":
        "VAAH bias under lognormal minus under normal noise",
    "walking model, higher noise: YW biased": "YW bias at the doubled noise variance",
    "walking model, higher noise: VAAH without bias": "VAAH bias at the doubled noise variance",
    "walking model, higher noise: VAAH independent of the noise level":
        "VAAH estimate at the doubled noise variance minus at the base level (same draws; "
        "no property of VAAH: in the linear regime every estimator, Yule-Walker too, is "
        "invariant to the noise scale)",
}


def actual_spread(results: dict[str, Any]) -> str:
    """How far one 300-stride estimate is from the truth, against the printed biases.

    Parameters
    ----------
    results : dict of str to CheckResult
        Check results by short name; needs ``actual300_spread`` and
        ``actual300_initial_only``.

    Returns
    -------
    str
        A sentence (starting with ``".  "``) for a coverage detail.
    """
    import math

    from symgait.walkers.printed import ACTUAL, ACTUAL_STRIDES, walker_tables

    r = results["actual300_spread"]
    smallest = min(t["rows"][(fm, "vaah")][-1] for t in walker_tables().values()
                   for fm in ACTUAL.values())
    ar1 = math.sqrt((1 - ACTUAL["max"] ** 2) / (ACTUAL_STRIDES - 1))
    return (f".  One {ACTUAL_STRIDES}-stride estimate of the largest modulus scatters by SD "
            f"{r.closed_form:.4f} (linear map {r.numeric:.4f}; an AR(1) coefficient "
            f"{ACTUAL['max']} alone: sqrt((1 - l^2)/{ACTUAL_STRIDES - 1}) = {ar1:.4f}), "
            f"{r.closed_form / smallest:.0f} times the smallest printed VAAH bias "
            f"{smallest:.1e}: erratum "
            "khazenifard2017:walker.actual_multipliers" + initial_only(results))


def initial_only(results: dict[str, Any]) -> str:
    """The other reading of the procedure (one perturbation, noise-free strides), for a detail.

    Parameters
    ----------
    results : dict of str to CheckResult
        Check results by short name; needs ``actual300_initial_only``.

    Returns
    -------
    str
        A sentence (starting with ``".  "``).
    """
    r = results["actual300_initial_only"]
    if r.status != "pass":
        return (f".  Read as one initial perturbation and noise-free strides: check "
                f"{r.id} failed (log10 cond {r.closed_form:.1f} / {r.numeric:.1f})")
    return (".  Read as one initial perturbation and noise-free strides, the fit is not "
            f"determined: the moment matrix S_f has condition number 1e{r.closed_form:.0f} "
            f"(linear map with the exact Jacobian 1e{r.numeric:.0f}), the perturbation having "
            "decayed onto the dominant mode")


def claim_items() -> list[CoverageItem]:
    """The text's claims about the walking model, decided by the study check."""
    from symgait.walkers.printed import walker_claims

    effects, results = check_effects()
    out = []
    for c in walker_claims():
        names, expect = CLAIM_RULES[c.label]
        failed = [n for n in names if results[n].status != "pass"]
        if failed:
            verdict = "not reproducible"
        else:
            votes = [decide(effects[n], expect) for n in names]
            verdict = "agrees" if all(v == "agrees" for v in votes) else "differs"
        detail = (f"five-link biped, {CLAIM_MEANING[c.label]}: "
                  + _effects_text(effects, list(names))
                  + (f"; walker and linear-map referee disagree in {failed}" if failed else
                     "; each equals the linear-map referee with the exact Jacobian"))
        if c.label.endswith("300 strides"):
            detail += actual_spread(results)
        figs = f" (Figures {', '.join(map(str, c.figures))})" if c.figures else ""
        out.append(_item(f"Sec. {c.section}: {c.label}", verdict, detail,
                         f"{SECTION}{figs}; checks walkers.fivelink." + ", ".join(names)))
    rank = results["rank_M10"]
    out.append(_item("Tables 7-9: M = 10 for a 10-D state",
                     "differs" if rank.status == "pass" and rank.closed_form < 10 else "agrees",
                     f"rank of S_f from 10 strides of our 10-D five-link data: "
                     f"{rank.closed_form} (< 10: the Yule-Walker Jacobian is not determined)",
                     "docs/errata.md (khazenifard2017:walker.tables_M10); check "
                     "walkers.fivelink.rank_M10"))
    return out


def items() -> list[CoverageItem]:
    """Every coverage item of the walkers package (seed 000, walking model)."""
    return table_items() + figure_items() + claim_items()
