"""Coverage of seed 001, chapters 2, 4 and 5: every numbered table and figure, a verdict.

Each verdict is computed here from registered checks (through
:func:`symgait.verify.coverage.from_checks` / ``check_results``, memoised per
process) and our results, beside the transcriptions of :mod:`symgait.lyapunov.printed`
and :mod:`symgait.lyapunov.series_tables`.

Examples
--------
>>> len(NUMBERED)
18
"""

from __future__ import annotations

from symgait.verify.coverage import CoverageItem, check_results, from_checks

SEED = "001_3a8d4396c689bdcf.txt"
REPORT = "report.md#lyapunov-exponents-and-switching-balance-control-yang-2007-ch-2-4-5"
#: The numbered items of chapters 2, 4 and 5 this module covers.
NUMBERED = ("Table 4.1", "Table 5.1", "Table 5.2", "Table 5.3", "Table 5.4",
            "Figure 2.1", "Figure 2.2", "Figure 2.3", "Figure 4.1", "Figure 4.2",
            "Figure 4.3", "Figure 4.4", "Figure 4.5", "Figure 4.6", "Figure 5.1",
            "Figure 5.2", "Figure 5.3", "Figure 5.4")
_CHECKS = "symgait.lyapunov.checks"


def _item(item: str, verdict: str, detail: str, where: str) -> CoverageItem:
    return CoverageItem(SEED, item, verdict, detail, where)


def table_4_1_comparison() -> list[tuple[str, float, float, bool]]:
    """Table 4.1: ``(name, printed, ours as used, equal within half a printed digit)``.

    Returns
    -------
    list of tuple

    Examples
    --------
    >>> all(ok for *_, ok in table_4_1_comparison())
    True
    """
    import inspect

    from symgait.lyapunov.controller import simulate
    from symgait.lyapunov.printed import TABLE_4_1
    from symgait.standing.params import StandingParams
    from symgait.standing.printed import TABLE_3_3

    p = StandingParams.table33()
    sig = inspect.signature(simulate).parameters
    ours = {"H": TABLE_3_3["H"], "mass": TABLE_3_3["mass"], "m_f": p.m_f, "m": p.m, "r": p.r,
            "L_f": p.L_f, "a": p.a, "b": p.b, "c": p.c, "L": TABLE_3_3["H"] - p.b,
            "mu": p.mu, "g": p.g, "K_p": sig["kp"].default, "K_d": sig["kd"].default}
    out = []
    for name, (printed, _) in TABLE_4_1.items():
        text = f"{printed:g}"
        half = 0.5 * 10.0 ** -(len(text.split(".")[1]) if "." in text else 0)
        out.append((name, printed, float(ours[name]), abs(ours[name] - printed) <= half + 1e-12))
    return out


def _tables() -> list[CoverageItem]:
    import itertools

    from symgait.lyapunov.printed import TABLE_5_1

    rows = table_4_1_comparison()
    bad = [r for r in rows if not r[3]]
    out = [_item("Table 4.1", "agrees" if not bad else "differs",
                 "printed vs the parameters and default gains our controller uses: "
                 + ", ".join(f"{n} {p:g}/{v:.6g}" for n, p, v, _ in rows)
                 + " (the physical parameters repeat Table 3.3; I = m L^2/12 is not printed)",
                 "symgait.standing.params.StandingParams.table33; lyapunov.controller.simulate")]
    brute = [[sum(1 for k in range(1, n_tay + 1)
                  for _ in itertools.combinations_with_replacement(range(d), k))
              for d in range(1, 9)] for n_tay in range(1, 8)]
    wrong = [(i + 1, j + 1) for i in range(7) for j in range(8) if brute[i][j] != TABLE_5_1[i][j]]
    verdict, detail = from_checks([f"{_CHECKS}.parameter_count"])
    out.append(_item("Table 5.1", "agrees" if verdict == "agrees" and not wrong else "differs",
                     f"all 56 printed N_p vs a brute-force count of the monomials of degree "
                     f"1..N_Tay in d_E variables: {len(wrong)} differ; (5.6): {detail}",
                     "check lyapunov.n_parameters; equation yang2007:T5.1"))
    return out + _series_tables()


def _series_tables() -> list[CoverageItem]:
    """Tables 5.2-5.4: ours beside the printed at the thesis's best setting of each table."""
    from symgait.lyapunov.printed import ACCEPTANCE

    res = {r.id: r for r in check_results("symgait.lyapunov.checks_tables."
                                          "series_tables_best_settings")}
    from symgait.lyapunov.checks_tables import best_settings_spectra

    s = best_settings_spectra()
    std = ACCEPTANCE["average"]
    out = []
    why = {"5.2": "the thesis's 2-D local linear maps miss by 67-86 %; ours (regularised "
                  "local fits) are accurate",
           "5.3": f"columns 4, 5 of our 5-D spectrum are not the real pair: the exponents "
                  f"closest to the model are {s['5.3']['pair']} ({s['5.3']['pair_error']:.1f} %); "
                  "three of five exponents of a 5-D embedding of a 2-D flow are spurious and "
                  "their ranks move with the setting, so fixing columns 4, 5 (chosen by the "
                  "thesis for being closest to the answer) is not a reproducible selection",
           "5.4": "both meet the thesis's standard"}
    for name in ("5.2", "5.3", "5.4"):
        r = s[name]
        same = (r["average"] <= std) == (r["printed_average"] <= std)
        cid = (f"lyapunov.table_{name.replace('.', '_')}.best."
               + ("closest_pair" if name == "5.3" else "average_error"))
        out.append(_item(
            f"Table {name}", "agrees" if same else "differs",
            f"at the printed best (T_evol, T_lag) = {r['setting']}: printed "
            f"{r['printed'][0]:.4f}, {r['printed'][1]:.4f} bits/s, mean error "
            f"{r['printed_average']:.2f} % (vs -10.3318, -18.0704); ours {r['ours'][0]:.4f}, "
            f"{r['ours'][1]:.4f} bits/s, mean error {r['average']:.2f} % vs our model-based "
            f"{s['reference'][0]:.4f}, {s['reference'][1]:.4f} of the same run (standard "
            f"{std:g} %): {why[name]}; check {cid}: {res[cid].status}; every setting in the "
            "report", f"check {cid}; {REPORT}"))
    return out


def _chapter2() -> list[CoverageItem]:
    where = "lyapunov_fig2.png; checks lyapunov.fig2_*"
    geo = "symgait.lyapunov.checks_geometry."
    fig21 = from_checks([geo + "figure_2_1_gram_schmidt"], agree="reproduced")
    res = {r.id: r for r in check_results(geo + "figure_2_2_2_3_ellipse")}

    def verdict(ids: list[str]) -> tuple[str, str]:
        ok = all(res[i].status == "pass" for i in ids)
        return ("reproduced" if ok else "differs", "; ".join(
            f"{i}: error {res[i].error:.3g} (tol {res[i].tolerance:.3g}) {res[i].status}"
            for i in ids))

    fig22 = verdict(["lyapunov.fig2_2.semi_axes"])
    fig23 = verdict(["lyapunov.fig2_3.direction", "lyapunov.fig2_3.area"])
    return [_item("Figure 2.1", fig21[0], "redrawn; Gram-Schmidt (2.6) on random pairs: "
                  + fig21[1] + " (the exponents use ||v_i||, erratum yang2007:2.7)", where),
            _item("Figure 2.2", fig22[0], "redrawn; the image of the unit circle has semi-axes "
                  "sigma_1, sigma_2: " + fig22[1], where),
            _item("Figure 2.3", fig23[0], "redrawn; semi-axes along the left singular vectors, "
                  "area pi sigma_1 sigma_2: " + fig23[1], where)]


def items() -> list[CoverageItem]:
    """Every numbered table and figure of chapters 2, 4 and 5 and the abstract's claim.

    Returns
    -------
    list of CoverageItem

    Examples
    --------
    >>> sorted({i.item for i in items()} & set(NUMBERED)) == sorted(NUMBERED)  # doctest: +SKIP
    True
    """
    from symgait.lyapunov.coverage_figures import chapter4, chapter5, claims

    out = _tables() + _chapter2() + chapter4() + chapter5() + claims()
    assert {i.item for i in out} >= set(NUMBERED)
    return [CoverageItem(SEED, i.item, i.verdict, i.detail, i.where) for i in out]

