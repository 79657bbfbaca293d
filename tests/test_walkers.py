"""Tests of the walkers: derivation, impact laws, stride map, CLI.

Referees are independent of the code under test: published equations and
values, conservation laws, hand-typed equations, SciPy.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from symgait.cli import main
from symgait.io import read_csv_columns
from symgait.models import derivation, model_module


@pytest.fixture(scope="module")
def ds():
    return derivation("walkers")


@pytest.fixture(scope="module")
def compass_fns(ds):
    from symgait.codegen import compile_function

    return (compile_function(ds.function("walkers_compass_dynamics")),
            compile_function(ds.function("walkers_compass_impact")))


def test_published_simplest_equations_agree(ds):
    # Garcia et al.'s printed equations and impact map: no formula erratum
    errs = [e for e in model_module("walkers").errata(ds) if e.equation.startswith("garcia1998")
            and "multipliers" not in e.equation]
    assert errs == []


def test_simplest_is_limit_of_finite_foot_mass(ds):
    import sympy as sp

    th, thd = sp.symbols("theta thetadot")
    gamma = sp.Symbol("gamma", real=True)
    assert sp.simplify(ds.expr("garcia1998:eom_stance") - sp.sin(th - gamma)) == 0
    # heel strike is the factor of the foot height that is not scuffing
    h = ds.expr("garcia1998:foot_height")
    assert abs(float(h.subs({th: 0.3, sp.Symbol("phi"): 0.6}))) < 1e-15
    assert sp.simplify(ds.expr("garcia1998:impact_thetadot").subs(sp.Symbol("phi"), 2 * th)
                       - sp.cos(2 * th) * thd) == 0


def _compass_energy(x, p):
    ts, tns, tsd, tnsd = x
    m, mH, a, b = p["m"], p["m_H"], p["a"], p["b"]
    l = a + b
    M = np.array([[m * a**2 + (mH + m) * l**2, -m * l * b * math.cos(ts - tns)],
                  [-m * l * b * math.cos(ts - tns), m * b**2]])
    v = np.array([tsd, tnsd])
    return 0.5 * v @ M @ v


def _cross(r, v):
    return float(r[0] * v[1] - r[1] * v[0])


def _compass_momentum_about_contact(x, p):
    """Angular momentum of the walker about the swing foot (pre-impact labels)."""
    ts, tns, tsd, tnsd = x
    m, mH, a, b = p["m"], p["m_H"], p["a"], p["b"]
    l = a + b
    up = np.array([-math.sin(ts), math.cos(ts)])
    dup = np.array([-math.cos(ts), -math.sin(ts)]) * tsd
    dn = np.array([math.sin(tns), -math.cos(tns)])
    ddn = np.array([math.cos(tns), math.sin(tns)]) * tnsd
    pts = [(m, a * up, a * dup), (mH, l * up, l * dup), (m, l * up + b * dn, l * dup + b * ddn)]
    foot = l * up + l * dn
    return sum(mass * _cross(r - foot, v) for mass, r, v in pts)


params_st = st.fixed_dictionaries({
    "gamma": st.floats(0.0, 0.1), "m_H": st.floats(0.5, 20), "m": st.floats(0.2, 10),
    "a": st.floats(0.2, 0.8), "b": st.floats(0.2, 0.8), "g": st.just(9.81)})


@given(p=params_st, ts=st.floats(-0.6, -0.05), tsd=st.floats(-3, 3), tnsd=st.floats(-3, 3))
def test_compass_impact_laws(compass_fns, p, ts, tsd, tnsd):
    """On the heel-strike surface the impact loses energy, conserves angular momentum
    about the new contact, and the new stance leg's foot is at rest (by construction)."""
    from symgait.walkers.compass import PARAMS

    _, imp = compass_fns
    tns = -ts - 2 * p["gamma"]
    x = np.array([ts, tns, tsd, tnsd])
    xp = imp(x=x, p=np.array([p[k] for k in PARAMS]))["xplus"][0]
    assert xp[0] == pytest.approx(tns) and xp[1] == pytest.approx(ts)
    assert _compass_energy(xp, p) <= _compass_energy(x, p) * (1 + 1e-12) + 1e-12
    # after impact the new stance foot is the origin: momentum about it, in new labels
    h_before = _compass_momentum_about_contact(x, p)
    ts2, tns2, tsd2, tnsd2 = xp
    xp_old_frame = np.array([ts2, tns2, tsd2, tnsd2])
    # momentum about the new stance foot = about the origin in the new labels
    m, mH, a, b = p["m"], p["m_H"], p["a"], p["b"]
    l = a + b
    up = np.array([-math.sin(ts2), math.cos(ts2)])
    dup = np.array([-math.cos(ts2), -math.sin(ts2)]) * tsd2
    dn = np.array([math.sin(tns2), -math.cos(tns2)])
    ddn = np.array([math.cos(tns2), math.sin(tns2)]) * tnsd2
    pts = [(m, a * up, a * dup), (mH, l * up, l * dup), (m, l * up + b * dn, l * dup + b * ddn)]
    h_after = sum(mass * _cross(r, v) for mass, r, v in pts)
    assert h_after == pytest.approx(h_before, rel=1e-9, abs=1e-9)
    assert np.all(np.isfinite(xp_old_frame))


@given(th=st.floats(-0.5, 0.5), thd=st.floats(-1, 1), phd=st.floats(-1, 1),
       gamma=st.floats(0, 0.05))
def test_simplest_impact_matches_published_on_guard(ds, th, thd, phd, gamma):
    from symgait.codegen import compile_function
    from symgait.walkers.referees import simplest_referee_impact

    imp = compile_function(ds.function("walkers_simplest_impact"))
    x = np.array([th, 2 * th, thd, phd])
    out = imp(x=x, p=np.array([gamma]))["xplus"][0]
    np.testing.assert_allclose(out, simplest_referee_impact(x, gamma), atol=1e-13)


def test_noise_distributions_zero_mean_unit_variance():
    from symgait.walkers.strides import unit_noise

    rng = np.random.default_rng(3)
    for dist in ("normal", "uniform", "lognormal"):
        e = unit_noise(dist, rng, 200_000)
        assert abs(e.mean()) < 0.01 and abs(e.std() - 1) < 0.01, dist
    assert unit_noise("lognormal", rng, 1000).min() > -3  # skewed: bounded below


def test_zero_noise_strides_stay_on_gait():
    from symgait.walkers.strides import stride_data

    data, gait = stride_data("compass", 5, 0.0)
    np.testing.assert_allclose(data, np.tile(gait.fixed_point, (5, 1)), atol=1e-10)


def test_strides_recover_the_linear_map_at_small_noise():
    """Least squares on noisy strides (a referee independent of the AD Jacobian)
    recovers the exact multipliers when the noise is small and the series long."""
    from symgait.walkers.strides import stride_data

    data, gait = stride_data("simplest", 400, 1e-6, "uniform", seed=2)
    d = data - gait.fixed_point
    A, *_ = np.linalg.lstsq(d[:-1], d[1:], rcond=None)
    est = np.linalg.eigvals(A.T)
    top = est[np.argmax(np.abs(est))]
    assert abs(abs(top) - gait.spectral_radius) < 0.02


def test_cli_floquet_json(capsys):
    assert main(["walker", "floquet", "--model", "simplest", "--gamma", "0.009", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert set(d) >= {"fixed_point", "period", "multipliers", "stable"}
    assert d["stable"] is True
    assert d["fixed_point"]["theta"] == pytest.approx(0.20031090049483, abs=1e-8)  # Garcia
    z = d["multipliers"][0]
    assert set(z) == {"re", "im", "abs"} and z["abs"] == pytest.approx(math.hypot(z["re"], z["im"]))


def test_cli_strides_csv(tmp_path, capsys):
    out = tmp_path / "s.csv"
    assert main(["walker", "strides", "--model", "compass", "--n", "12", "--noise", "1e-4",
                 "--dist", "lognormal", "--out", str(out), "--quiet"]) == 0
    cols = ("theta_s", "theta_ns", "theta_sdot", "theta_nsdot")
    data = read_csv_columns(out, cols, argument="--states")
    assert data.shape == (12, 4)


@pytest.mark.parametrize("argv", [
    ["walker", "continue", "--model", "compass", "--gamma-min", "0.01", "--gamma-max", "0.02",
     "--steps", "0"],
    ["walker", "floquet", "--model", "simplest", "--guess", "0.5,1,-1,0"],
    ["walker", "floquet", "--model", "simplest", "--guess", "1,2"],
    ["walker", "floquet", "--model", "simplest", "--gamma", "-0.01"],
    ["walker", "floquet", "--model", "simplest", "--gamma", "nan"],
])
def test_cli_errors_exit_2(argv, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "error" in err and "Traceback" not in err


def test_cli_strides_fall_writes_nothing(tmp_path, capsys):
    out = tmp_path / "s.csv"
    assert main(["walker", "strides", "--model", "simplest", "--n", "50", "--noise", "0.2",
                 "--out", str(out), "--quiet"]) == 2
    assert not out.exists()
    assert "--noise" in capsys.readouterr().err


def test_estimator_bias_shrinks_with_strides():
    """Consistency law: with 4x the strides the Yule-Walker bias of the maximum modulus
    falls, by more than two combined standard errors (20 replications, compass)."""
    from symgait.walkers.truth import estimator_bias

    rows = estimator_bias("compass", [30, 120], noise=1e-4, reps=20, methods=("yw", "vaah"))
    assert {r["method"] for r in rows} == {"yw", "vaah"}
    short, long = (r for r in rows if r["method"] == "yw")
    assert short["bias_max"] - long["bias_max"] > 2 * np.hypot(short["se_max"], long["se_max"])


@pytest.mark.parametrize("model,noise,dist", [("simplest", 3e-5, "lognormal"),
                                              ("compass", 1e-3, "uniform")])
def test_stride_batch_equals_sequential_strides(model, noise, dist):
    """All replications advanced together = each one by the careful per-stride map."""
    from symgait.walkers.strides import stride_batch, stride_data

    X, _ = stride_batch(model, 3, 25, noise, dist, seed=4)
    for r in range(3):
        Y, _ = stride_data(model, 25, noise, dist, seed=4 + r)
        np.testing.assert_allclose(X[r], Y, atol=1e-11)


def test_stride_batch_fall_is_reported_like_sequential():
    from symgait.walkers.poincare import GaitFailure
    from symgait.walkers.strides import stride_batch

    with pytest.raises(GaitFailure, match="stride"):
        stride_batch("simplest", 2, 60, 0.05, "normal", seed=0)


@pytest.mark.parametrize("argv,flag", [
    (["walker", "strides", "--model", "compass", "--n", "10", "--noise", "1e-4", "--seed", "-1",
      "--out", "s.csv"], "--seed"),
    (["walker", "continue", "--model", "compass", "--gamma-min", "0.02", "--gamma-max", "0.01"],
     "--gamma-max"),
    (["walker", "strides", "--model", "compass", "--n", "1", "--noise", "1e-4", "--out",
      "s.csv"], "--n"),
    (["walker", "strides", "--model", "compass", "--n", "10", "--noise", "1e-4", "--out",
      "missing/s.csv"], "--out"),
])
def test_cli_bad_input_names_the_flag(argv, flag, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and flag in err[0]
    assert not (tmp_path / "s.csv").exists()


def test_cli_continue_reverse_follows_downwards(capsys):
    assert main(["walker", "continue", "--model", "compass", "--gamma-min", "0.04",
                 "--gamma-max", "0.05", "--steps", "3", "--reverse", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert [r["gamma"] for r in d["family"]] == pytest.approx([0.05, 0.045, 0.04])


def test_strides_interrupted_writes_nothing(tmp_path):
    """SIGINT during a long ``walker strides``: exit 130, one line, no output file."""
    import signal
    import subprocess
    import sys
    import time

    out = tmp_path / "big.csv"
    code = ("import signal; signal.signal(signal.SIGINT, signal.default_int_handler); "
            "from symgait.cli import main; raise SystemExit(main())")
    p = subprocess.Popen([sys.executable, "-c", code, "walker", "strides", "--model", "compass",
                          "--n", "5000000", "--noise", "1e-4", "--out", str(out), "--quiet"],
                         stderr=subprocess.PIPE, text=True)
    time.sleep(4)
    p.send_signal(signal.SIGINT)
    assert p.wait(timeout=60) == 130
    assert "interrupted" in p.stderr.read() and not out.exists()
