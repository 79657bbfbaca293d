"""Tests of the lyapunov model: time series, Benettin, sweep layer, controller, CLI."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from symgait.errors import InputError
from symgait.lyapunov.flows import HENON_SPECTRUM, henon_orbit, henon_series
from symgait.lyapunov.qr import qr_spectrum
from symgait.lyapunov.timeseries import (
    delay_embed,
    local_jacobians,
    n_parameters,
    series_spectrum,
    thesis_fit,
)


def test_qr_spectrum_of_exact_henon_jacobians():
    # referee: the Henon Jacobians evaluated on the true orbit
    orb = henon_orbit(20000)
    J = np.zeros((len(orb), 2, 2))
    J[:, 0, 0] = -2.8 * orb[:, 0]
    J[:, 0, 1] = 1.0
    J[:, 1, 0] = 0.3
    lam = qr_spectrum(J)
    assert lam == pytest.approx(HENON_SPECTRUM, rel=5e-3)
    assert lam.sum() == pytest.approx(math.log(0.3), rel=1e-10)


def test_order2_maps_recover_exact_jacobians():
    # Henon in delay coordinates is exactly quadratic: the fitted linear part is exact
    x = henon_series(3000)
    y = delay_embed(x, 2, 1)
    jac, refs = local_jacobians(y, evolve=1, order=2, neighbours=12)
    exact = np.array([[[0.0, 1.0], [0.3, -2.8 * y[i + 0, 1]]] for i in refs])
    assert np.max(np.abs(jac - exact)) < 1e-6


@given(st.integers(1, 8), st.integers(1, 7))
def test_parameter_count_matches_product_formula(d, o):
    prod = 1.0
    for k in range(1, o + 1):
        prod *= (d + k) / k
    assert n_parameters(d, o) == round(prod) - 1


def test_spurious_exponent_flagged_by_time_reversal():
    # Henon forced into three dimensions: the third exponent has no partner in the
    # reversed spectrum (Parlitz 1992); referee: the Henon spectrum (exact Jacobians)
    res = series_spectrum(henon_series(5000), dim=3, local_dim=3, order=2)
    assert res.classification == ["real", "real", "spurious"]
    assert res.spurious == [False, False, True]
    assert res.exponents == pytest.approx(HENON_SPECTRUM, rel=0.02)


@pytest.mark.parametrize("kw, arg", [
    ({"x": np.r_[np.ones(150), np.nan]}, "x"),
    ({"x": np.arange(20.0)}, "x"),
    ({"x": np.full(500, 3.0)}, "x"),
    ({"x": np.arange(400.0), "lag": 380}, "lag"),
    ({"x": np.arange(400.0), "dim": 0}, "dim"),
    ({"x": np.arange(400.0), "dt": -1.0}, "dt"),
    ({"x": np.arange(400.0), "dt": float("nan")}, "dt"),
    ({"x": np.arange(400.0), "order": 9}, "order"),
    ({"x": np.arange(400.0), "dim": 2, "local_dim": 3}, "local_dim"),
    ({"x": np.arange(400.0), "neighbours": 1}, "neighbours"),
])
def test_series_bad_input(kw, arg):
    x = kw.pop("x")
    with pytest.raises(InputError) as exc:
        series_spectrum(x, **kw)
    assert exc.value.argument == arg


def test_sweep_dask_localcluster_equals_serial(tmp_path):
    import distributed

    from symgait.lyapunov.sweep import run_sweep

    cells = [{"theta": 0.05 * i, "thetadot": -0.2, "duration": 1.0} for i in range(3)]
    f = "symgait.lyapunov.region:classify_cell"
    serial = run_sweep(f, cells, workers=1, progress=False)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                  dashboard_address=None) as cl:
        dask = run_sweep(f, cells, scheduler=cl.scheduler_address, progress=False,
                         store=tmp_path / "d")
    assert dask == serial


def test_sweep_resume_skips_finished_cells(tmp_path, monkeypatch):
    from symgait.lyapunov import sweep

    cells = [{"x": float(i), "y": 1.0} for i in range(4)]
    first = sweep.run_sweep(sweep.demo_cell, cells[:2], workers=1, store=tmp_path,
                            progress=False)
    calls = []
    real = sweep.demo_cell

    def counting(**kw):
        calls.append(kw)
        return real(**kw)

    counting.__module__, counting.__qualname__ = real.__module__, real.__qualname__
    res = sweep.run_sweep(counting, cells, workers=1, store=tmp_path, progress=False)
    assert res[:2] == first and len(calls) == 2
    assert res[3]["hypot"] == pytest.approx(math.hypot(3.0, 1.0))


def test_upright_exponents_equal_eigenvalues_of_linearisation():
    from symgait.lyapunov.controller import simulate
    from symgait.standing.params import StandingParams

    p = StandingParams.table33()
    M = p.I + p.m * p.r**2
    # referee: python-control's closed-loop poles of the linearised plant with PD feedback
    import control
    sys = control.ss([[0, 1], [p.m * p.g * p.r / M, 0]], [[0], [-1 / M]], np.eye(2), 0)
    cl = control.feedback(sys, control.ss([], [], [], [[10000.0, 2000.0]]), sign=1)
    poles = sorted(np.real(control.poles(cl)), reverse=True)
    run = simulate(0.02, -0.1, duration=30.0, transient=5.0, record=False)
    assert run.outcome == "running"
    assert run.exponents == pytest.approx(poles, rel=1e-3)


def test_conventional_pd_leaves_bounds_switching_does_not():
    from symgait.lyapunov.closedloop import closed_loop
    from symgait.lyapunov.controller import loop_params, simulate

    loop = closed_loop()
    p = loop_params()
    pd = simulate(0.0, -0.6, duration=0.5, conventional=True)
    e = loop.evaluate_events(pd.x[1], p)
    assert e["tau_pd"] < e["tau_lower"]
    sw = simulate(0.0, -0.6, duration=0.5)
    for x, m in zip(sw.x[::50], sw.mode[::50], strict=True):
        e = loop.evaluate_events(x, p)
        tau = e["tau_pd"] if m == 0 else e["taus"][m]
        assert e["tau_lower"] - 1e-6 <= tau <= e["tau_upper"] + 1e-6


def test_fall_is_detected_and_located():
    from symgait.lyapunov.controller import simulate

    run = simulate(math.radians(30), -2.5, duration=3.0)
    assert run.outcome in ("falls", "leaves")
    assert run.t_end < 3.0


def test_cli_model_and_series(tmp_path, capsys):
    from symgait.cli import main

    assert main(["lyapunov", "model", "--theta0", "0.05", "--thetadot0", "-0.3",
                 "--duration", "5", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert len(out["exponents"]) == 2 and out["exponents"][0] >= out["exponents"][1]
    f = tmp_path / "s.csv"
    f.write_text("x\n" + "\n".join(f"{v:.17g}" for v in henon_series(3000)) + "\n")
    assert main(["lyapunov", "series", str(f), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["exponents"] == pytest.approx(HENON_SPECTRUM, rel=0.05)
    bad = tmp_path / "b.csv"
    bad.write_text("x\n1\n2\nnan\n")
    assert main(["lyapunov", "series", str(bad)]) == 2
    assert main(["lyapunov", "series", str(f), "--lag", "5000"]) == 2
    assert main(["lyapunov", "model", "--theta0", "2", "--thetadot0", "0"]) == 2


def test_cli_standing_simulate_and_region(tmp_path, capsys):
    from symgait.cli import main

    out_csv = tmp_path / "run.csv"
    assert main(["standing", "simulate", "--theta0", "0", "--thetadot0", "-0.6",
                 "--duration", "0.5", "--out", str(out_csv), "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    rows = np.loadtxt(out_csv, delimiter=",", skiprows=1)
    assert rows[0, 1:3].tolist() == [0.0, -0.6]
    assert rows[-1, 0] == pytest.approx(0.5) and rows[-1, 1:3] == pytest.approx(res["final_state"])
    # referee: the conventional PD torque leaves the bounds at t = 0+ (Fig 4.2), so the
    # switching run starts saturated
    assert res["outcome"] == "running" and rows[1, 3] != 0
    assert main(["standing", "simulate", "--theta0", "2", "--thetadot0", "0"]) == 2
    assert not (tmp_path / "bad.csv").exists()
    capsys.readouterr()
    assert main(["standing", "region", "--dtheta", "30", "--dthetadot", "1.85",
                 "--duration", "0.3", "--workers", "1", "--json"]) == 0
    reg = json.loads(capsys.readouterr().out)
    # 0, 30, 60 deg x -3, -1.15, 0.7 rad/s
    assert len(reg["cells"]) == 9 and sum(reg["counts"].values()) == 9
    far = next(c for c in reg["cells"] if c["theta"] > 1.0 and c["thetadot"] == -3.0)
    assert far["outcome"] in ("falls", "leaves")  # |thetadot| above the critical velocity
    assert main(["standing", "region", "--dtheta", "-1"]) == 2


@given(st.floats(-1.1, 1.1), st.floats(-4.0, 4.0), st.floats(0.2, 1.0), st.floats(5.0, 40.0),
       st.floats(0.6, 1.3))
def test_closed_loop_bounds_equal_torque_bounds(theta, thetadot, mu, inertia, r):
    # referee: the standing package's compiled closed-form bounds, any parameter set
    from symgait.lyapunov.closedloop import closed_loop
    from symgait.standing.bounds import torque_bounds
    from symgait.standing.params import StandingParams

    P = StandingParams.table33(mu=mu, I=inertia, r=r)
    loop = closed_loop()
    e = loop.evaluate_events([theta, thetadot], loop.with_params(P))
    b = torque_bounds(theta, thetadot, P)
    for key in ("tau_lower", "tau_upper"):
        ref = float(b[key][0])
        assert e[key] == pytest.approx(ref, rel=1e-12, abs=1e-9) or (e[key] == ref)
    assert (e["leave"] >= 0) == bool(b["controllable"][0])


def test_cli_scheme_nsfd(capsys):
    from symgait.cli import main

    args = ["lyapunov", "model", "--theta0", "0.02", "--thetadot0", "-0.1", "--duration", "20",
            "--json"]
    assert main(args + ["--scheme", "nsfd"]) == 0
    nsfd = json.loads(capsys.readouterr().out)
    assert main(args) == 0
    rk4 = json.loads(capsys.readouterr().out)
    # first-order scheme: within a few percent of RK4 at h = 5e-4, not equal to it
    assert nsfd["exponents"] == pytest.approx(rk4["exponents"], rel=0.05)
    assert nsfd["exponents"] != pytest.approx(rk4["exponents"], rel=1e-4)
    assert main(args + ["--scheme", "euler"]) == 2


def test_single_curve_makes_order2_design_degenerate():
    # one trajectory of a stable node: neighbours lie on one curve, so the transverse
    # linear monomial equals (kappa/2)(t.v)^2 to leading order -> singular order-2 design
    t = np.arange(4000) * 1e-3
    x = np.exp(-1.0 * t) + 0.5 * np.exp(-3.0 * t)
    o1 = series_spectrum(x, **thesis_fit(2, 1, 20), evolve=20, dt=1e-3)
    o2 = series_spectrum(x, **thesis_fit(2, 2, 20), evolve=20, dt=1e-3)
    assert o1.settings["degenerate_fits"] < o1.n_jacobians // 2
    assert o2.settings["degenerate_fits"] > o2.n_jacobians // 2


def test_chaotic_cloud_has_no_degenerate_fits():
    res = series_spectrum(henon_series(3000), dim=2, order=2, cond_max=1e10)
    assert res.settings["degenerate_fits"] == 0


@given(st.lists(st.floats(-2.0, 2.0), min_size=4, max_size=4),
       st.lists(st.floats(-2.0, 2.0), min_size=2, max_size=2), st.floats(1e-7, 1e-4))
def test_nsfd_jump_is_identity_for_continuous_field_and_first_order_saltation(f, d, eps):
    # referee: the exact saltation matrix (2.16); the switch-point scheme is its non-local
    # (first-order) discretisation: identity when the field is continuous, O(eps^2) apart
    from symgait.lyapunov.nsfd import nsfd_jump
    from symgait.lyapunov.saltation import saltation_matrix

    f_old, H = np.array(f[:2]), np.array(f[2:])
    assume(abs(H @ f_old) >= 0.1)  # a transversal switch (the saltation formula divides by it)
    q = np.array([[1.0, 0.3], [-0.2, 0.7]])
    assert np.array_equal(nsfd_jump(q, f_old, f_old, H), q)
    f_new = f_old + eps * np.array(d)
    exact = saltation_matrix(f_old, f_new, H) @ q
    a = 3.0 * eps * float(np.abs(H).max()) / abs(H @ f_old)  # bounds |alpha H|, |beta H|
    assert np.abs(nsfd_jump(q, f_old, f_new, H) - exact).max() <= 20 * a**2 + 1e-15


@pytest.mark.parametrize("eq_id, bound, after", [("yang2007:4.75", "cop_toe", 3),
                                                 ("yang2007:4.91", "cop_toe", 1),
                                                 ("yang2007:4.59", "cop_heel", 1)])
def test_switch_point_state_steps_vs_region_scheme(eq_id, bound, after):
    # referee: the step of the region entered, from the standing package's torque_bounds,
    # at a state on the switching surface; the derived form matches, the printed f_22 does not
    import sympy as sp

    from symgait.lyapunov.checks import switch_surface_points
    from symgait.lyapunov.nsfd_scheme import nsfd_symbols
    from symgait.models import derivation
    from symgait.standing import symbols as S
    from symgait.standing.bounds import torque_bounds
    from symgait.standing.params import StandingParams

    ds = derivation("lyapunov")
    printed = next(p for p in ds.printed if p.id == eq_id).expr
    derived = ds.expr(eq_id)
    P = StandingParams.table33()
    M = P.I + P.m * P.r**2
    s = nsfd_symbols()
    h = 5e-4
    th, td = switch_surface_points(bound, n=3)[0][1]
    x1n = th + h * td
    vals = {S.m: P.m, S.m_f: P.m_f, S.g: P.g, S.r: P.r, S.I: P.I, S.a: P.a, S.b: P.b,
            S.L_f: P.L_f, s["h"]: h, s["x1"]: th, s["x2"]: td, s["x1n"]: x1n,
            s["kp"]: 1e4, s["kd"]: 2e3}
    grav = P.m * P.g * P.r * math.sin(x1n)
    if after == 1:  # (4.11): damping at the new time, solved by hand
        ref = (td + h * (grav - 1e4 * x1n) / M) / (1 + h * 2e3 / M)
    else:
        ref = td + h * (grav - float(torque_bounds(x1n, td, P)["tau_cop_toe"][0])) / M
    got = [float(sp.N(e.subs(vals))[1]) for e in (derived, printed)]
    assert got[0] == pytest.approx(ref, abs=1e-12)
    width = float(np.diff([torque_bounds(th, td, P)[k][0] for k in ("tau_lower", "tau_upper")])[0])
    expected_gap = 0.0 if eq_id.endswith("4.59") else h * width / M
    assert abs(got[1] - ref) == pytest.approx(expected_gap, rel=0.02, abs=2e-6)
