"""Tests of the gait package: bad input through the CLI, identities, equivalence with floquet."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from symgait.cli import main


def _write(path, header, rows):
    path.write_text(header + "\n" + "\n".join(",".join(str(v) for v in r) for r in rows) + "\n")
    return path


@pytest.fixture
def recording(tmp_path):
    t = np.arange(0, 30, 0.01)
    x = np.cos(2 * np.pi * t / 1.1) + 0.01 * np.random.default_rng(0).standard_normal(t.size)
    y = np.sin(2 * np.pi * t / 1.1 + 0.3) + 0.05 * np.random.default_rng(1).standard_normal(t.size)
    return _write(tmp_path / "rec.csv", "time,knee,hip", np.column_stack([t, x, y]))


def _err(capsys):
    return capsys.readouterr().err


def test_strides_json_and_files(recording, tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["gait", "strides", str(recording), "--detect", "knee", "--derivatives",
                 "--phases", "0:100:25", "--out", str(out), "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    assert res["state"] == ["hip", "hip_dot"] and len(res["phases"]) == 5
    assert (out / "phase_050.csv").is_file() and (out / "summary.json").is_file()
    # the stride CSV is what `symgait floquet estimate` reads
    assert main(["floquet", "estimate", str(out / "phase_050.csv"), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["n_strides"] == res["n_strides"]


def test_floquet_json_fields(recording, tmp_path, capsys):
    png = tmp_path / "fm.png"
    assert main(["gait", "floquet", str(recording), "--detect", "knee", "--phases", "10,60",
                 "--bootstrap", "50", "--plot", str(png), "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    assert {"n_strides", "dimension", "phases"} <= set(res)
    assert {"phase", "multipliers", "max_abs", "max_abs_interval"} <= set(res["phases"][0])
    assert png.stat().st_size > 1000


@pytest.mark.parametrize("rows, what", [
    ([(0.0, 1), (0.02, 2), (0.01, 3)], "decreasing"),
    ([(0.0, 1), (0.0, 2), (0.01, 3)], "repeated"),
])
def test_bad_time_stamps(tmp_path, capsys, rows, what):
    f = _write(tmp_path / "r.csv", "time,knee", rows)
    assert main(["gait", "strides", str(f), "--detect", "knee"]) == 2
    assert what in _err(capsys)


def test_missing_channel(recording, capsys):
    assert main(["gait", "strides", str(recording), "--detect", "knee",
                 "--channels", "ankle"]) == 2
    assert "channels" in _err(capsys)


def test_too_few_strides_and_events_outside(recording, tmp_path, capsys):
    ev = _write(tmp_path / "e.csv", "time", [(1.0,), (2.1,), (3.2,)])
    assert main(["gait", "strides", str(recording), "--events", str(ev)]) == 2
    assert "3 strides" in _err(capsys)
    ev = _write(tmp_path / "e2.csv", "time", [(1.0,), (2.1,), (3.2,), (4.3,), (55.0,)])
    assert main(["gait", "strides", str(recording), "--events", str(ev)]) == 2
    assert "outside the recording" in _err(capsys)


def test_nan_gaps(tmp_path, capsys):
    t = np.arange(0, 20, 0.01)
    x = np.cos(2 * np.pi * t / 1.1)
    y = np.sin(2 * np.pi * t / 1.1) + 0.05 * np.random.default_rng(2).standard_normal(t.size)
    cells = [[f"{a}", f"{b}", f"{c}"] for a, b, c in zip(t, x, y, strict=True)]
    for i in range(500, 505):
        cells[i][2] = ""                                   # a 5-sample gap: filled
    f = tmp_path / "g.csv"
    f.write_text("time,knee,hip\n" + "\n".join(",".join(r) for r in cells) + "\n")
    assert main(["gait", "strides", str(f), "--detect", "knee", "--json"]) == 0
    gaps = json.loads(capsys.readouterr().out)["gaps"]
    assert gaps["filled"] == [{"channel": "hip", "start_time": 5.0, "samples": 5}]
    assert main(["gait", "strides", str(f), "--detect", "knee", "--max-gap", "3"]) == 2
    assert "gap of 5 samples" in _err(capsys)


def test_non_numeric_cell_named(tmp_path, capsys):
    f = _write(tmp_path / "r.csv", "time,knee", [(0.0, 1), (0.01, "x"), (0.02, 3)])
    assert main(["gait", "strides", str(f), "--detect", "knee"]) == 2
    assert "row 3 holds 'x'" in _err(capsys)


def test_phase_bootstrap_equals_floquet():
    """One phase of the stacked bootstrap is floquet's bootstrap_intervals, draw for draw."""
    from symgait.floquet.bootstrap import bootstrap_intervals
    from symgait.floquet.montecarlo import simulate
    from symgait.gait.phasewise import phase_multipliers

    X = simulate([[0.2, 0.01], [0.4, 0.85]], 50, 2, seed=3) * 2 + 1
    for kind in ("bias-corrected", "basic"):
        r = phase_multipliers(X, "vaah", n_boot=100, seed=4, kind=kind)
        for p in range(2):
            ci = bootstrap_intervals(X[p], "vaah", n_boot=100, seed=4, kind=kind)
            assert np.allclose(ci["max_abs"], r.max_abs_interval[p], atol=1e-12)
            assert np.allclose(ci["multipliers_abs"], r.abs_intervals[p], atol=1e-12)


def test_multipliers_invariant_under_linear_change_of_variables():
    """Eigenvalues of the stride map do not depend on the units or mixing of the channels."""
    from symgait.floquet.montecarlo import simulate
    from symgait.gait.phasewise import phase_multipliers

    X = simulate([[0.5, 0.2], [-0.1, 0.3]], 60, 1, seed=5)
    T = np.array([[3.0, 1.0], [0.5, -2.0]])
    a = phase_multipliers(X, "yw", n_boot=20)
    b = phase_multipliers(X @ T.T + 7.0, "yw", n_boot=20)
    assert np.allclose(np.sort_complex(a.multipliers[0]), np.sort_complex(b.multipliers[0]))


def test_walker_record_cli(tmp_path, capsys):
    out = tmp_path / "rec"
    assert main(["walker", "record", "--model", "compass", "--duration", "3", "--rate", "50",
                 "--engine", "compiled", "--out", str(out), "--quiet"]) == 0
    truth = json.loads((out / "truth.json").read_text())
    assert abs(truth["max_abs"] - 0.5799523) < 1e-6
    assert main(["walker", "record", "--model", "hof", "--duration", "5", "--out",
                 str(tmp_path / "hof")]) == 0
    assert (tmp_path / "hof" / "events.csv").read_text().startswith("time,foot")


def test_placement_cli(tmp_path, capsys):
    from symgait.walking.tracks import hof_tracks

    tr = hof_tracks(30.0, 100.0, 1e-5, seed=1)
    f = tmp_path / "hof.csv"
    f.write_text("time," + ",".join(tr.names) + "\n" + "\n".join(
        ",".join(repr(float(v)) for v in row) for row in np.column_stack([tr.time, tr.data])))
    assert main(["gait", "placement", str(f), "--com", "com_x,com_z", "--foot",
                 "left_x,left_z,right_x,right_z", "--leg-length", str(9.81 / tr.omega**2),
                 "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    assert res["better"] == "positional" and res["basin"]["stable"]
    assert main(["gait", "placement", str(f), "--com", "com_x", "--foot", "left_x,left_z"]) == 2


def test_c3d_roundtrip(tmp_path):
    """ezc3d is in the test extra (wheels for CPython 3.11+ on Linux, macOS, Windows); outside CI
    a missing ezc3d skips this test, under CI it must be there."""
    import os

    if os.environ.get("CI"):
        import ezc3d
    else:
        ezc3d = pytest.importorskip("ezc3d")
    from symgait.gait.recording import read_recording

    c = ezc3d.c3d()
    c["parameters"]["POINT"]["RATE"]["value"] = [100]
    c["parameters"]["POINT"]["LABELS"]["value"] = ("heel", "hip")
    t = np.arange(200) / 100
    pts = np.zeros((4, 2, 200))
    pts[0, 0] = np.sin(t)
    pts[3] = 1
    c["data"]["points"] = pts
    c.write(str(tmp_path / "a.c3d"))
    rec = read_recording(tmp_path / "a.c3d")
    assert rec.names[:3] == ("heel_x", "heel_y", "heel_z")
    assert np.allclose(rec.column("heel_x"), np.sin(t), atol=1e-6)
    assert np.allclose(rec.time, t)


# ------------------------------------------------------------------ hostile input, flags named
def _hof_csv(path, duration=12.0):
    from symgait.walking.tracks import hof_tracks

    tr = hof_tracks(duration, 100.0, 1e-5, seed=1)
    path.write_text("time," + ",".join(tr.names) + "\n" + "\n".join(
        ",".join(repr(float(v)) for v in row) for row in np.column_stack([tr.time, tr.data])))
    return path, tr


def _last_error(capsys):
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("symgait gait") and ": error: " in lines[0]
    return lines[0]


@pytest.mark.parametrize("com, foot, flag, value", [
    ("com_x,com_z", "left_x,left_z,right_x,nope", "--foot", "left_x,left_z,right_x,nope"),
    ("com_x,nope", "left_x,left_z,right_x,right_z", "--com", "com_x,nope"),
])
def test_placement_names_the_flag_of_a_missing_column(tmp_path, capsys, com, foot, flag, value):
    f, _ = _hof_csv(tmp_path / "hof.csv")
    assert main(["gait", "placement", str(f), "--com", com, "--foot", foot]) == 2
    err = _last_error(capsys)
    assert f"{flag} = '{value}'" in err and "'nope'" in err
    other = "--com" if flag == "--foot" else "--foot"
    assert other not in err


def test_placement_too_few_steps_and_bad_plot(tmp_path, capsys):
    f, tr = _hof_csv(tmp_path / "hof.csv")
    ev = _write(tmp_path / "e.csv", "time", [(t,) for t in tr.events[:4]])
    args = ["gait", "placement", str(f), "--com", "com_x,com_z", "--foot",
            "left_x,left_z,right_x,right_z"]
    assert main(args + ["--events", str(ev)]) == 2
    assert "--events" in _last_error(capsys)
    assert main(args + ["--plot", str(tmp_path / "fit.txt")]) == 2
    assert "--plot" in _last_error(capsys) and not (tmp_path / "fit.txt").exists()


@pytest.mark.parametrize("rows, what", [
    ([(1.0,), (2.1,), (2.1,), (3.2,), (4.3,)], "repeated"),
    ([(1.0,), (3.2,), (2.1,), (4.3,), (5.4,)], "decreasing"),
])
def test_bad_event_files(recording, tmp_path, capsys, rows, what):
    ev = _write(tmp_path / "e.csv", "time", rows)
    assert main(["gait", "floquet", str(recording), "--events", str(ev)]) == 2
    err = _last_error(capsys)
    assert err.split(": error: ")[1].startswith("--events") and what in err


def test_missing_columns_name_their_flags(recording, capsys):
    assert main(["gait", "strides", str(recording), "--detect", "ankle"]) == 2
    assert "--detect = 'ankle'" in _last_error(capsys)
    assert main(["gait", "strides", str(recording), "--time", "t", "--detect", "knee"]) == 2
    assert "--time = 't'" in _last_error(capsys)


def test_time_column_with_a_gap(tmp_path, capsys):
    f = _write(tmp_path / "r.csv", "time,knee", [(0.0, 1), ("", 2), (0.02, 3)])
    assert main(["gait", "strides", str(f), "--detect", "knee"]) == 2
    assert "FILE" in _last_error(capsys)


def test_too_few_detected_strides_names_detect(tmp_path, capsys):
    t = np.arange(0, 3.5, 0.01)                      # three periods of 1.1 s: 2 strides
    f = _write(tmp_path / "r.csv", "time,knee,hip",
               np.column_stack([t, np.cos(2 * np.pi * t / 1.1), np.sin(2 * np.pi * t / 1.1)]))
    assert main(["gait", "strides", str(f), "--detect", "knee", "--min-stride", "0.8"]) == 2
    assert "--detect" in _last_error(capsys)


def test_too_few_strides_for_the_dimension_names_events(recording, tmp_path, capsys):
    ev = _write(tmp_path / "e.csv", "time", [(0.3 + 1.1 * k,) for k in range(5)])
    assert main(["gait", "floquet", str(recording), "--events", str(ev), "--derivatives",
                 "--bootstrap", "20"]) == 2
    err = _last_error(capsys)
    assert "--events = '4 strides'" in err and "needs at least" in err


@pytest.mark.parametrize("flag, value", [
    ("--seed", "-1"), ("--rate", "2"), ("--duration", "1e5"), ("--noise", "5"),
])
def test_walker_record_refuses_and_writes_nothing(tmp_path, capsys, flag, value):
    out = tmp_path / "rec"
    opts = {"--model": "compass", "--duration": "3", "--rate": "50", "--out": str(out)}
    opts[flag] = value
    argv = ["walker", "record", *[a for kv in opts.items() for a in kv], "--quiet"]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"{flag} = " in err[0]
    assert not out.exists() and list(tmp_path.iterdir()) == []


# ------------------------------------------------------------------ phase states, draws, warning
def test_phase_states_match_a_finely_sampled_referee():
    """States read at 100 Hz (cubic, within strides) equal those of the same walk at 4 kHz."""
    from symgait.gait.interval_coverage import walker_recording_states
    from symgait.walkers.record import record_batch

    coarse, fine = (record_batch("compass", 20, rate, 0.0, process_noise=1e-4, seed=2)[0]
                    for rate in (100.0, 4000.0))
    for phase in ("3", "50", "97"):
        a = walker_recording_states(coarse, phase).states[0]
        b = walker_recording_states(fine, phase).states[0]
        assert np.max(np.abs(a - b) / b.std(axis=0)) < 1e-2, phase


def test_interpolation_never_reads_across_the_heel_strike():
    from symgait.gait.recording import Recording
    from symgait.gait.strides import cut_strides, phase_states

    t = np.arange(0, 4.001, 0.01)
    k = np.floor(t + 1e-9)                             # strides [0, 1], [1, 2], ...
    x = (t - k) ** 3 + 10 * k                          # a cubic in each stride, jumps between
    ps = phase_states(Recording(t, x[:, None], ("x",)), cut_strides([0, 1, 2, 3, 4]),
                      "0,1,50,99,100")
    expect = (np.array([0, 0.01, 0.5, 0.99, 1.0]) ** 3)[:, None] + 10 * np.arange(4)[None, :]
    assert np.allclose(ps.states[..., 0], expect, atol=1e-9)


def test_independent_draws_per_phase():
    from symgait.floquet.montecarlo import simulate
    from symgait.gait.phasewise import phase_multipliers

    x = simulate(0.5, 50, 1, seed=1)[0]
    X = np.stack([x, x])
    same = phase_multipliers(X, "yw", n_boot=50, seed=3)
    diff = phase_multipliers(X, "yw", n_boot=50, seed=3, common_draws=False)
    assert np.array_equal(same.max_abs_interval[0], same.max_abs_interval[1])
    assert not np.array_equal(diff.max_abs_interval[0], diff.max_abs_interval[1])


def test_coverage_warning_rule():
    """The under-coverage warning fires by dimension and strides, in the measured regime only,
    quotes the measured coverage at the nearest measured stride counts, and the thesis's
    bias law (1 + 3 |lambda|)/(M - 1) at the estimate."""
    from symgait.gait.phasewise import UNDERCOVERAGE_90, coverage_warning

    w = coverage_warning(50, 4, 0.9, 0.6)
    assert f"{UNDERCOVERAGE_90[40]:.2f} of them at 40 strides" in w.message
    assert f"{UNDERCOVERAGE_90[60]:.2f} of them at 60 strides" in w.message
    assert w.measured == {40: UNDERCOVERAGE_90[40], 60: UNDERCOVERAGE_90[60]}
    assert w.bias_size == pytest.approx((1 + 3 * 0.6) / 49)
    assert f"= {(1 + 3 * 0.6) / 49:.3f} at the median estimate 0.600" in w.message
    assert "fewer strides: less" in coverage_warning(20, 4, 0.9, 0.6).message
    assert "not 7" in coverage_warning(100, 7, 0.9, 0.6).message
    assert "95% intervals to cover less than 95%" in coverage_warning(60, 4, 0.95, 0.6).message
    for M, d in ((60, 3), (60, 2), (300, 4), (1000, 8)):
        assert coverage_warning(M, d, 0.9, 0.6) is None, (M, d)
    js = w.as_dict()
    assert js["measured"] == [{"strides": 40, "coverage_90": UNDERCOVERAGE_90[40]},
                              {"strides": 60, "coverage_90": UNDERCOVERAGE_90[60]}]
    assert json.loads(json.dumps(js)) == js


@settings(max_examples=200, deadline=None)
@given(M=st.integers(3, 5000), d=st.integers(1, 12), level=st.floats(0.5, 0.999),
       top=st.floats(0.0, 1.5))
def test_coverage_warning_law(M, d, level, top):
    """For every size: the warning fires exactly in its regime, quotes measured sizes that
    bracket M (or the nearest one), and the bias law's size (1 + 3 |lambda|)/(M - 1)."""
    from symgait.gait.phasewise import (
        UNDERCOVER_DIM,
        UNDERCOVER_STRIDES,
        UNDERCOVERAGE_90,
        coverage_warning,
    )

    w = coverage_warning(M, d, level, top)
    assert (w is not None) == (d >= UNDERCOVER_DIM and M < UNDERCOVER_STRIDES)
    if w is None:
        return
    sizes = sorted(w.measured)
    assert all(UNDERCOVERAGE_90[m] == w.measured[m] for m in sizes)
    lo, hi = min(UNDERCOVERAGE_90), max(UNDERCOVERAGE_90)
    assert ((sizes[0] <= M <= sizes[-1]) or (M < lo and sizes == [lo])
            or (M > hi and sizes == [hi]))
    assert not any(sizes[0] < m < sizes[-1] for m in UNDERCOVERAGE_90)
    assert w.bias_size * (M - 1) == pytest.approx(1 + 3 * top)
    assert f"{100 * level:g}% intervals" in w.message


def test_binomial_interval_against_its_definition():
    """Clopper-Pearson ends: the binomial tail beyond the observed count is (1 - conf)/2 at
    each end (scipy.stats.binom as the referee), 0 and 1 at the extreme counts."""
    from scipy.stats import binom

    from symgait.gait.interval_coverage import binomial_interval

    for k, n in ((90, 100), (633, 1000), (3, 10)):
        lo, hi = binomial_interval(k, n, 0.99)
        assert binom.sf(k - 1, n, lo) == pytest.approx(0.005, rel=1e-6)
        assert binom.cdf(k, n, hi) == pytest.approx(0.005, rel=1e-6)
    assert binomial_interval(0, 50)[0] == 0.0 and binomial_interval(50, 50)[1] == 1.0


def test_warnings_of_phase_multipliers():
    """A 4-D compass-walker stride map at 40 strides warns of under-coverage; a 2-D map at
    60 strides, where the intervals are nominal, does not, whatever its bootstrap bias."""
    from symgait.floquet.montecarlo import simulate
    from symgait.gait.phasewise import phase_multipliers
    from symgait.walkers.poincare import find_gait

    J = find_gait("compass").jacobian
    short = phase_multipliers(simulate(J, 40, 3, seed=1), n_boot=50, seed=1)
    assert sum("intervals to cover less" in w for w in short.warnings) == 1
    two = phase_multipliers(simulate([[0.2, 0.5], [-0.4, 0.3]], 60, 9, seed=1), n_boot=50)
    assert not any("cover less" in w for w in two.warnings)
    assert short.undercoverage is not None and two.undercoverage is None
    assert np.all(np.isfinite(two.bootstrap_bias))


def test_cli_prints_the_coverage_warning(tmp_path, capsys):
    """`gait floquet` on a 4-D compass recording of ~40 strides: the warning on stderr, in the
    JSON `warnings` and as the JSON `undercoverage` record."""
    out = tmp_path / "rec"
    assert main(["walker", "record", "--model", "compass", "--duration", "30", "--rate", "100",
                 "--engine", "compiled", "--noise", "1e-5", "--out", str(out), "--quiet"]) == 0
    capsys.readouterr()
    assert main(["gait", "floquet", str(out / "recording.csv"), "--events",
                 str(out / "events.csv"), "--channels", "theta_s,theta_ns,theta_sdot,theta_nsdot",
                 "--phases", "50", "--bootstrap", "50", "--json"]) == 0
    cap = capsys.readouterr()
    res = json.loads(cap.out)
    assert res["dimension"] == 4 and res["n_strides"] < 300
    assert sum("intervals to cover less than 95%" in w for w in res["warnings"]) == 1
    assert "warning: expect the 95% intervals to cover less" in cap.err
    under = res["undercoverage"]
    assert under["dimension"] == 4 and under["n_strides"] == res["n_strides"]
    assert under["message"] in res["warnings"]
    top = res["phases"][0]["max_abs"]
    assert under["bias_size"] == pytest.approx((1 + 3 * top) / (res["n_strides"] - 1))
