"""Standing biped: closed-form bounds against the numeric referee, CLI, C example."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from symgait.cli import main
from symgait.codegen.batch import compiler
from symgait.standing.bounds import torque_bounds
from symgait.standing.params import StandingParams
from symgait.standing.referees import brute_force_interval, feasible_interval

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "c" / "standing"


@st.composite
def params_and_states(draw):
    L_f = draw(st.floats(0.05, 0.5))
    p = StandingParams(
        m=draw(st.floats(5, 150)), m_f=draw(st.floats(0.2, 10)), g=draw(st.floats(1.0, 20.0)),
        r=draw(st.floats(0.05, 2.0)), I=draw(st.floats(0.05, 60)),
        a=draw(st.floats(0.02, 0.98)) * L_f, b=draw(st.floats(0.01, 0.2)), L_f=L_f,
        mu=draw(st.floats(0.05, 2.0)),
    )
    th = np.array(draw(st.lists(st.floats(-1.55, 1.55), min_size=1, max_size=20)))
    td = np.array(draw(st.lists(st.floats(-6, 6), min_size=len(th), max_size=len(th))))
    return p, th, td


@given(params_and_states())
def test_closed_form_matches_constraint_functions(case):
    """For any valid parameters and state, closed form = feasible interval of the mechanics."""
    p, th, td = case
    b = torque_bounds(th, td, p)
    lo, up, feas = feasible_interval(th, td, p)
    gap = np.abs(up - lo)
    scale = np.maximum(1.0, np.maximum(np.abs(np.nan_to_num(lo, posinf=0, neginf=0)),
                                       np.abs(np.nan_to_num(up, posinf=0, neginf=0))))
    decided = ~(gap <= 1e-8 * scale)
    assert np.array_equal(b["controllable"][decided], feas[decided])
    both = feas & b["controllable"]
    for mine, ref in ((b["tau_lower"], lo), (b["tau_upper"], up)):
        fin = both & np.isfinite(ref)
        assert np.all(np.abs(mine[fin] - ref[fin]) <= 1e-8 * scale[fin])
    for k in b.keys():
        v = b[k]
        if isinstance(v, np.ndarray) and v.dtype.kind == "f":
            assert not np.isnan(v).any(), k


def test_bounds_against_brute_force_scan():
    p = StandingParams.table33()
    for th, td in [(0.05, -0.1), (-0.3, 0.8), (0.6, -1.5), (0.0, 2.0)]:
        b = torque_bounds(th, td, p)
        lo, hi, ok = brute_force_interval(th, td, p, n=120_001)
        assert ok == bool(b["controllable"][0])
        assert abs(lo - b["tau_lower"][0]) <= 0.05 and abs(hi - b["tau_upper"][0]) <= 0.05


def test_static_lean_needs_gravity_torque():
    """Holding a static lean needs tau = m g r sin(theta): inside the bounds for small leans."""
    p = StandingParams.table33()
    th = np.array([-0.03, 0.0, 0.03])
    b = torque_bounds(th, 0.0, p)
    hold = p.m * p.g * p.r * np.sin(th)
    assert np.all((b["tau_lower"] <= hold) & (hold <= b["tau_upper"]))
    # a large static lean cannot be held by the foot: COP would leave the foot
    big = torque_bounds(0.5, 0.0, p)
    assert p.m * p.g * p.r * np.sin(0.5) > big["tau_upper"][0]


def test_invalid_parameters_raise_named_errors():
    from symgait.errors import InputError

    with pytest.raises(InputError, match="a ="):
        StandingParams.table33(a=0.3)
    with pytest.raises(InputError, match="mu"):
        StandingParams.table33(mu=0)
    with pytest.raises(InputError, match="theta"):
        torque_bounds(1.6, 0.0)
    with pytest.raises(InputError, match="m_f"):
        StandingParams.table33(m_f=-1)


def test_cli_bounds_json(capsys):
    assert main(["standing", "bounds", "--theta", "0.05", "--thetadot", "-0.1", "--json"]) == 0
    rec = json.loads(capsys.readouterr().out)
    for key in ("theta", "thetadot", "controllable", "tau_lower", "tau_upper", "binding_lower",
                "binding_upper", "tau_lift", "tau_slip_posterior", "tau_slip_anterior",
                "tau_cop_heel", "tau_cop_toe", "thetadot_cr1", "thetadot_cr2"):
        assert key in rec
    lo, up, _ = feasible_interval(0.05, -0.1, StandingParams.table33())
    assert rec["tau_lower"] == pytest.approx(float(lo), rel=1e-10)
    assert rec["tau_upper"] == pytest.approx(float(up), rel=1e-10)


def test_cli_states_csv_and_params(tmp_path, capsys):
    f = tmp_path / "s.csv"
    f.write_text("theta,thetadot\n0.0,0.0\n0.1,-0.5\n0.0,5.0\n")
    assert main(["standing", "bounds", "--states", str(f), "--param", "mu=0.3", "--json"]) == 0
    recs = json.loads(capsys.readouterr().out)
    assert [r["controllable"] for r in recs] == [True, True, False]
    assert recs[0]["bounds"]["lift"]["side"] == "none"


@pytest.mark.parametrize("argv, needle", [
    (["--theta", "2", "--thetadot", "0"], "--theta"),
    (["--theta", "0.1", "--thetadot", "0", "--param", "a=0.5"], "a = 0.5"),
    (["--theta", "0.1", "--thetadot", "0", "--param", "mu=-1"], "mu"),
    (["--theta", "0.1", "--thetadot", "0", "--param", "zz=1"], "--param"),
    (["--theta", "x", "--thetadot", "0"], "--theta"),
])
def test_cli_bad_input_exit_2(argv, needle, capsys):
    assert main(["standing", "bounds", *argv]) == 2
    assert needle in capsys.readouterr().err


def test_cli_malformed_csv_writes_nothing(tmp_path, capsys):
    f = tmp_path / "s.csv"
    f.write_text("theta,thetadot\n0.1,abc\n")
    out = tmp_path / "out.json"
    assert main(["standing", "bounds", "--states", str(f), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "row 2" in err and "thetadot" in err
    assert not out.exists()


@pytest.mark.skipif(compiler() is None and not os.environ.get("CI"),
                    reason="no C compiler (never skipped under CI)")
def test_c_example_matches_python(tmp_path):
    gen = tmp_path / "gen"
    assert main(["codegen", "--model", "standing", "--out", str(gen)]) == 0
    exe = tmp_path / "standing_pd"
    subprocess.run([compiler(), "-O2", "-Wall", "-Wextra", "-Werror", f"-I{gen}", "-o", str(exe),
                    str(EXAMPLE / "main.c"), str(gen / "standing_bounds.c"), "-lm"], check=True,
                   capture_output=True)
    p = StandingParams.table33()
    rng = np.random.default_rng(5)
    th = np.concatenate([rng.uniform(-1.0, 1.0, 300), [0.0, p.theta_star, -p.theta_star]])
    td = np.concatenate([rng.uniform(-3.5, 3.5, 300), [0.3, 0.3, 0.3]])
    stdin = "\n".join(f"{a:.17g} {b:.17g}" for a, b in zip(th, td, strict=True)) + "\n"
    run = subprocess.run([str(exe)], input=stdin, capture_output=True, text=True, check=True)
    out = np.array([[float(v) for v in line.split()] for line in run.stdout.splitlines()])
    b = torque_bounds(th, td, p, jacobians=True)
    ref = np.column_stack([b["controllable"].astype(float), np.full(len(th), np.nan),
                           b["tau_lower"], b["tau_upper"]]
                          + [b[f"tau_{k}"] for k in ("lift", "slip_posterior", "slip_anterior",
                                                     "cop_heel", "cop_toe")]
                          + [b["thetadot_cr1"], b["thetadot_cr2"], b["jac_tau_lower"][:, 0],
                             b["jac_tau_upper"][:, 0]])
    tau_pd = 10000 * th + 2000 * td
    ref[:, 1] = np.where(b["controllable"], np.clip(tau_pd, b["tau_lower"], b["tau_upper"]),
                         np.nan)
    assert out.shape == ref.shape
    fin = np.isfinite(ref)
    assert np.array_equal(fin, np.isfinite(out))
    assert np.array_equal(np.sign(ref[~fin & ~np.isnan(ref)]), np.sign(out[~fin & ~np.isnan(out)]))
    rel = np.abs(out[fin] - ref[fin]) / np.maximum(np.abs(ref[fin]), 1e-300)
    assert np.max(np.where(np.abs(ref[fin]) > 1e-12, rel, 0)) < 1e-12


def test_makefile_is_strict():
    text = (EXAMPLE / "Makefile").read_text()
    assert "-Wall -Wextra -Werror" in text and "codegen --model standing" in text
