"""Seed 000's walking-model study: transcriptions, study design, figures, coverage verdicts.

The registered check ``thesis_walker_study`` runs the claims on the five-link
biped (test_checks.py runs it); these tests exercise the pieces on small
inputs with known answers, and the verdict logic on synthetic studies.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from symgait.verify.contents import CONTENTS
from symgait.walkers import estimator_study as es
from symgait.walkers.checks_estimators import Effect, abs_bias_gap, mean_effect
from symgait.walkers.printed import (
    ACTUAL,
    SEED_000,
    WALKER_FIGURES,
    WALKER_M_GRID,
    walker_claims,
    walker_tables,
)


def test_walker_figures_cover_every_statistic_and_noise_once_per_method():
    """Figures 25-36 are {YW, Burg} x {mean, max} x 3 noises, each pair exactly once."""
    seen = {(f.methods[1], f.stat, f.dist) for n, f in WALKER_FIGURES.items() if 25 <= n <= 36}
    assert len(seen) == 12
    assert {m for m, _, _ in seen} == {"yw", "burg"}
    assert [n for n, f in WALKER_FIGURES.items() if f.read_by_elimination] == [34, 35, 36]
    walker_items = {f"Figure {n}" for n in WALKER_FIGURES} | {"Figure 24"}
    listed = {label for label, _ in CONTENTS[SEED_000]}
    assert walker_items <= listed


def test_walker_tables_are_the_printed_ones():
    """Tables 7-9 carry the printed FM column (0.3061, 0.8436) and ten cells per row."""
    tables = walker_tables()
    assert sorted(tables) == [7, 8, 9]
    for t in tables.values():
        assert {fm for fm, _ in t["rows"]} == set(ACTUAL.values())
        assert all(len(v) == len(WALKER_M_GRID) for v in t["rows"].values())
    assert tables[7]["rows"][(0.3061, "yw")][0] == pytest.approx(551.2e-4)


def test_every_walker_claim_has_a_rule():
    from symgait.walkers.coverage import CLAIM_MEANING, CLAIM_RULES

    labels = [c.label for c in walker_claims()]
    assert sorted(labels) == sorted(CLAIM_RULES) == sorted(CLAIM_MEANING)


def test_linear_spectrum_has_the_printed_mean_and_max():
    lam = es.linear_spectrum()
    assert lam.shape == (10,) and len(set(np.round(lam, 12))) == 10
    assert lam.mean() == pytest.approx(ACTUAL["mean"], abs=1e-12)
    assert lam.max() == ACTUAL["max"] and lam.min() > 0
    alt = es.linear_spectrum("equal")
    assert alt.mean() == pytest.approx(ACTUAL["mean"], abs=1e-12) and alt.max() == ACTUAL["max"]
    assert np.ptp(alt[1:]) == 0 and not np.allclose(np.sort(alt), np.sort(lam))


def test_long_normal_series_start_like_the_short_batch():
    """The 300-stride series and the 100-stride batch share replication seeds and draws."""
    from symgait.walkers.truth import walker_data

    D, long, _ = es.normal_series("compass", 5, 2, 2e-4, seed=11)
    assert D.shape == (5, 100, 4) and long.shape == (2, 300, 4)
    ref, _ = walker_data("compass", 100, noise=2e-4, reps=5, seed=11)
    np.testing.assert_allclose(D, ref, atol=1e-13)


def test_summarise_statistics_by_hand():
    """Moduli of a diagonal Yule-Walker fit, mean and max per replication, by hand."""
    rng = np.random.default_rng(3)
    X = rng.standard_normal((4, 30, 2)) * [1.0, 2.0]
    cells = es.summarise("linear", "normal", 1.0, X, np.array([0.5, 0.1]), (30,), ("yw",))
    from symgait.floquet.estimators import yule_walker

    mods = np.abs(np.linalg.eigvals(yule_walker(X)))
    mean, mx = cells
    assert mean.mean == pytest.approx(mods.mean(axis=-1).mean())
    assert mx.mean == pytest.approx(mods.max(axis=-1).mean())
    assert mx.sd == pytest.approx(mods.max(axis=-1).std(ddof=1))
    assert (mean.exact, mx.exact) == (pytest.approx(0.3), 0.5)


@given(st.floats(-3, 3), st.floats(0.1, 2.0), st.integers(5, 40))
def test_abs_bias_gap_of_identical_estimators_is_zero(shift, scale, reps):
    """|bias_a| - |bias_a| = 0 with zero SE, for any data."""
    rng = np.random.default_rng(reps)
    X = shift + scale * rng.standard_normal((reps, 20, 2))
    e = abs_bias_gap("yw", "yw", X, 0.3, "max", Ms=(12, 20))
    assert e.value == 0.0 and e.se == pytest.approx(0.0, abs=1e-15)


def test_mean_effect_and_z():
    e = mean_effect(np.array([1.0, 2.0, 3.0]))
    assert (e.value, e.se) == (2.0, pytest.approx(1 / np.sqrt(3)))
    assert Effect(-0.5, 0.1).z == pytest.approx(-5.0) and Effect(1.0, 0.0).z == np.inf


def _fake_study(bias: float = 0.001, alt_shift: float = 0.0) -> es.WalkerStudy:
    """A study with every cell the walker figures and tables ask for (constant bias; the
    second linear map's estimates shifted by ``alt_shift``)."""
    cells = []
    for system in (*es.WALKERS, *es.LINEAR_SYSTEMS):
        ms = es.M_LINEAR if system in es.LINEAR_SYSTEMS else es.M_WALKER[system]
        shift = alt_shift if system == "linear_alt" else 0.0
        for dist in es.DISTRIBUTIONS:
            for spec in es.METHODS:
                for M in (*ms, 300):
                    for stat, exact in (("mean", 0.3), ("max", 0.8)):
                        cells.append(es.Cell(system, dist, 1e-3, spec, M, stat, exact,
                                             exact + bias + shift, 0.01, 100))
                        if system == es.HIGH_NOISE_MODEL:
                            cells.append(es.Cell(system, dist, 2e-3, spec, M, stat, exact,
                                                 exact + bias, 0.01, 100))
    return es.WalkerStudy(tuple(cells), es.SIZES[False], dict.fromkeys(es.WALKERS, 1e-3))


def test_compare_cells_counts_agreement_in_standard_errors():
    """Printed |bias| against ours +- SE: all of Table 7 agrees only where printed ~ ours."""
    from symgait.walkers.coverage import compare_cells

    n_ok, n, zs = compare_cells(_fake_study(bias=0.0), 7, "fivelink")
    assert n == 2 * 3 * 9 and n_ok == sum(z <= 3 for z in zs)
    # ours 0 +- 0.001 against printed values of 1.9e-4 .. 5.6e-2: only the small ones agree
    small = sum(v <= 0.003 + 5e-6 for (fm, m), row in walker_tables()[7]["rows"].items()
                for v in row[1:])
    assert n_ok == small


def test_report_figures_and_tables_from_a_study(tmp_path):
    """Every figure and table of the seed 000 section renders from a study (no simulation)."""
    from symgait.walkers import figures, report

    s = _fake_study()
    for (stat, dist), numbers in report.figure_pairs():
        figures.estimator_figure(s, stat, dist, numbers, tmp_path / report.figure_file(numbers))
    figures.noise_level_figure(s, tmp_path / "n.png")
    lines = report.thesis_table(s, 8)
    assert lines[0].startswith("**Table 8**") and sum("| printed |" in ln for ln in lines) == 6
    assert "five-link" in lines[5] and "| n/a | +10 +- 10 |" in lines[5]
    assert len(list(tmp_path.glob("*.png"))) == 7


def test_sketch_geometry_matches_the_derived_kinematics():
    """Hip and swing foot of the sketch = the SymPy-derived positions, random postures."""
    from symgait.walkers.figures import fivelink_joints
    from symgait.walkers.fivelink import open_loop

    fns = open_loop()
    rng = np.random.default_rng(0)
    for _ in range(5):
        q = rng.uniform(-0.6, 0.6, 5)
        p = fivelink_joints(q)
        np.testing.assert_allclose(p["hip"], fns["hip"](q).full().ravel(), atol=1e-12)
        np.testing.assert_allclose(p["foot2"], fns["foot"](q).full().ravel(), atol=1e-12)


@pytest.mark.parametrize("effect,expect,verdict", [
    (Effect(-0.4, 0.1), "negative", "agrees"), (Effect(-0.2, 0.1), "negative", "differs"),
    (Effect(0.4, 0.1), "zero", "differs"), (Effect(0.0, 0.0), "zero", "agrees"),
    (Effect(0.4, 0.1), "nonzero", "agrees"), (Effect(0.4, 0.1), "positive", "agrees")])
def test_claim_decisions(effect, expect, verdict):
    from symgait.walkers.coverage import decide

    assert decide(effect, expect) == verdict


@pytest.mark.parametrize("shift,n_dep", [(0.0, 0), (0.002, 0), (0.005, 54)])
def test_spectrum_sensitivity_counts_cells_beyond_3_se(shift, n_dep):
    """SE of each bias 0.001, of a difference 0.001 sqrt 2: a shift of 0.005 is 3.5 SE."""
    n, total, worst = es.spectrum_sensitivity(_fake_study(alt_shift=shift), "normal")
    assert (n, total) == (n_dep, 54)
    assert worst == pytest.approx(shift / (0.001 * np.sqrt(2)))


def test_table_verdict_from_the_two_spectra_and_the_printed_cells():
    """Dependent on the unprinted moduli -> not reproducible; else compared cell by cell."""
    from symgait.walkers.coverage import table_verdict

    assert table_verdict(_fake_study(alt_shift=0.01), 7)[0] == "not reproducible"
    verdict, why = table_verdict(_fake_study(bias=0.0), 7)
    assert verdict == "differs" and "of 54 printed cells" in why
