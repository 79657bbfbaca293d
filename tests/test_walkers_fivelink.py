"""Tests of the five-link biped: derived dynamics, impact, virtual constraints, gait, CLI.

Referees: physical laws (symmetric positive-definite mass matrix, joint torques
that cancel in the total moment, energy not gained at impact, angular momentum
about the new contact conserved), the impulse method on hand-typed geometry,
finite differences of the Bezier polynomials, and SciPy's zero dynamics.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from symgait.cli import main
from symgait.io import read_csv_columns
from symgait.walkers.poincare import find_gait


@pytest.fixture(scope="module")
def ol():
    from symgait.walkers.fivelink import open_loop

    return open_loop()


@pytest.fixture(scope="module")
def gait():

    return find_gait("fivelink")


def _pre_impact(a: float, b: float, torso: float, qd: list[float]) -> np.ndarray:
    return np.array([-a - b, -a + b, torso, a + b, a - b, *qd])


def _kinetic(ol, x: np.ndarray) -> float:
    M = np.asarray(ol["M"](x[:5]))
    return 0.5 * x[5:] @ M @ x[5:]


angles = st.floats(-0.6, 0.6)
rates = st.lists(st.floats(-3, 3), min_size=5, max_size=5)


@settings(max_examples=15, deadline=None)
@given(st.lists(angles, min_size=5, max_size=5))
def test_mass_matrix_spd_and_torques_internal(ol, q):
    M = np.asarray(ol["M"](np.array(q)))
    assert np.allclose(M, M.T, atol=1e-12)
    assert np.min(np.linalg.eigvalsh(M)) > 0
    # joint torques are internal: with absolute angles they cancel in the sum
    assert np.allclose(np.ones(5) @ ol["B"], 0)
    assert np.linalg.matrix_rank(ol["B"]) == 4


@settings(max_examples=10, deadline=None)
@given(st.floats(0.05, 0.35), st.floats(0.0, 0.2), st.floats(-0.3, 0.2), rates)
def test_impact_referee_and_energy(ol, a, b, torso, qd):
    from symgait.walkers.checks_fivelink import referee_impact

    x = _pre_impact(a, b, torso, qd)
    xp = np.asarray(ol["impact"](x)).ravel()
    assert np.allclose(xp, referee_impact(x), atol=1e-10)
    assert np.allclose(xp[:5], x[[4, 3, 2, 1, 0]])
    assert _kinetic(ol, xp) <= _kinetic(ol, x) * (1 + 1e-12) + 1e-14


@settings(max_examples=20, deadline=None)
@given(st.lists(st.floats(-1, 1), min_size=5, max_size=5), st.floats(0.05, 0.95))
def test_bezier_derivatives_and_ends(coef, s):
    from symgait.walkers.hzd import bezier

    a = np.array([coef])
    h, h1, h2 = bezier(a, s)
    e = 1e-5
    assert abs((bezier(a, s + e)[0] - bezier(a, s - e)[0])[0, 0] / (2 * e) - h1[0, 0]) < 1e-7
    assert abs((bezier(a, s + e)[1] - bezier(a, s - e)[1])[0, 0] / (2 * e) - h2[0, 0]) < 1e-6
    assert bezier(a, 0.0)[0][0, 0] == pytest.approx(coef[0])
    assert bezier(a, 1.0)[0][0, 0] == pytest.approx(coef[-1])


def test_impact_invariance_of_design(ol):
    """The impact maps the zero dynamics surface into itself (velocity on its tangent)."""
    from symgait.walkers import fivelink as fl
    from symgait.walkers.hzd import surface_velocity

    d = fl.design()
    H, c = np.array(fl.H0, float), np.array(fl.C_PHASE)
    qm = fl.q_minus()
    dq_end = surface_velocity(H, c, d["alpha"], 1.0, d["theta_plus"], d["theta_minus"])
    xp = np.asarray(ol["impact"](np.concatenate([qm, 2.0 * dq_end]))).ravel()
    dq0 = surface_velocity(H, c, d["alpha"], 0.0, d["theta_plus"], d["theta_minus"])
    ratio = xp[5:] / dq0
    assert np.allclose(ratio, ratio[0], rtol=1e-9)
    assert np.allclose(H @ xp[:5], d["alpha"][:, 0], atol=1e-12)
    # the nominal posture has both feet on the ground
    assert abs(float(np.asarray(ol["foot"](qm))[1, 0])) < 1e-12


def test_gait_stable_and_on_zero_dynamics(gait):
    from symgait.walkers.checks_fivelink import zero_dynamics_multiplier

    assert gait.stable
    assert gait.multipliers.shape == (10,)
    _, lam = zero_dynamics_multiplier()
    assert abs(gait.multipliers[0] - lam) < 1e-6  # HZD theory, SciPy referee
    # the other multipliers come from the fast output dynamics (eps = 0.05 s)
    assert np.all(np.abs(gait.multipliers[1:]) < 0.05)


def test_perturbation_decays_at_dominant_rate(gait):
    from symgait.walkers.poincare import simulate

    d0 = np.zeros(10)
    d0[5] = 1e-3
    xs = simulate("fivelink", None, gait.fixed_point + d0, 12)
    dev = np.linalg.norm(xs - gait.fixed_point, axis=1)
    rate = dev[12] / dev[11]
    assert rate == pytest.approx(abs(gait.multipliers[0]), rel=1e-3)


def test_cli_floquet_and_strides(tmp_path, capsys):
    assert main(["walker", "floquet", "--model", "fivelink", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert {"fixed_point", "period", "multipliers", "stable"} <= set(d)
    assert d["stable"] and set(d["multipliers"][0]) == {"re", "im", "abs"}
    out = tmp_path / "s.csv"
    assert main(["walker", "strides", "--model", "fivelink", "--n", "20", "--noise", "1e-4",
                 "--dist", "uniform", "--out", str(out), "--quiet"]) == 0
    from symgait.walkers.fivelink import STATE

    data = read_csv_columns(out, STATE, argument="--states")
    assert data.shape == (20, 10)
    assert np.max(np.abs(data - np.asarray(list(d["fixed_point"].values())))) < 0.05


def test_cli_errors(capsys):
    assert main(["walker", "floquet", "--model", "fivelink", "--guess", "0,0,0,0,0,0,0,0,0,0"]) == 2
    assert "falls" in capsys.readouterr().err
    assert main(["walker", "continue", "--model", "fivelink", "--gamma-min", "0",
                 "--gamma-max", "0.01", "--steps", "-3"]) == 2
    assert "--steps" in capsys.readouterr().err


def test_cli_continue_fivelink_reports_the_end(capsys):
    assert main(["walker", "continue", "--model", "fivelink", "--gamma-min", "0",
                 "--gamma-max", "0.012", "--steps", "7", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["family"] and all(r["stable"] for r in d["family"])
    assert d["stopped"].startswith("gamma = ")


def test_cli_floquet_away_from_the_design_slope_follows_the_family(capsys):
    """No --guess at a slope far from the default: the gait is followed there (uphill, inside
    the fold), or the error names --gamma and where the followed family ends (downhill)."""
    assert main(["walker", "floquet", "--model", "fivelink", "--gamma", "-0.04", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["stable"] and d["params"]["gamma"] == -0.04
    assert main(["walker", "floquet", "--model", "fivelink", "--gamma", "0.02"]) == 2
    err = capsys.readouterr().err
    assert "--gamma = 0.02" in err and "ends near gamma" in err and "Traceback" not in err



@settings(max_examples=4, deadline=None)
@given(st.lists(st.floats(-0.25, 0.25), min_size=4, max_size=4))
def test_zero_dynamics_multiplier_does_not_depend_on_the_mid_stride_shape(delta):
    """HZD law: the restricted Poincare map is zeta -> delta_zero^2 zeta - V, so its slope
    depends only on the impact posture and velocity (Westervelt et al. 2003), not on the
    mid-stride Bezier column; and it equals the full-order dominant multiplier."""
    from symgait.walkers.gaitopt import evaluate, optimise

    hand = optimise(max_iter=0)
    mid = hand["mid_hand"] + np.array(delta)
    val = evaluate(mid)
    assert val["multiplier"] == pytest.approx(hand["hand"]["multiplier"], abs=1e-7)


def test_cli_design_json(capsys):
    assert main(["walker", "design", "--max-iter", "0", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert {"status", "hand", "optimal", "full_order", "gait"} <= set(d)
    assert d["full_order"]["multiplier"] == pytest.approx(d["hand"]["multiplier"], abs=1e-7)
    assert main(["walker", "design", "--max-iter", "-2"]) == 2
