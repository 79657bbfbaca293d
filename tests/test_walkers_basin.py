"""Tests of the compiled stride and the basins of attraction.

Referees: the Python event search on CasADi's virtual machine (same definition,
no generated C, CasADi's own derivatives), central differences, the serial
result for chunked, process-pool and Dask runs, and the definitions themselves.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from symgait.cli import main
from symgait.errors import InputError
from symgait.walkers.poincare import find_gait
from symgait.walkers.stridemap import parameter_vector, stride_map

#: States with each outcome of one stride (strike, fall, no strike, diverged).
OUTCOMES = {
    "simplest": [[0.2003109, 0.4006218, -0.1998325, -0.015823], [0.6, 1.2, 0.8, 0.0],
                 [0.5045226130653266, 1.0090452261306532, -0.4904522613065327, -0.2545],
                 [np.nan, 0.0, 0.0, 0.0]],
    "compass": [[0.2186688, -0.3233886, -1.0923836, -0.3773739], [0.9, -0.9, 3.0, 0.0],
                [0.2186688, -0.3233886, -1.1130653266331658, -2.7964824120603016],
                [0.2, -0.3, np.inf, 0.0]],
}


def _full(model, X):
    from symgait.walkers.basins import complete_states

    if model != "simplest":
        return np.asarray(X, float)
    X = np.asarray(X, float)
    return complete_states("simplest", ("theta", "thetadot"), X[:, [0, 2]], np.zeros(4),
                           ("theta", "phi", "thetadot", "phidot"))


@pytest.mark.parametrize("model", ["simplest", "compass"])
def test_compiled_stride_equals_python_event_search_per_status(model):
    sm, vm = stride_map(model), stride_map(model, "casadi")
    p = parameter_vector(sm.info, None)
    X = np.array(OUTCOMES[model], dtype=float)
    if model == "simplest":
        X[:3] = _full(model, X[:3])
    a = sm.strides(X, p, jacobian=True)
    b = vm.strides(X, p, jacobian=True)
    assert a.status_names == b.status_names == ["strike", "fall", "no strike", "diverged"]
    np.testing.assert_allclose(a.T, b.T, rtol=1e-12)
    np.testing.assert_allclose(a.x_next[0], b.x_next[0], rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(a.jacobian[0], b.jacobian[0], rtol=1e-10, atol=1e-12)
    assert np.all(np.isnan(a.x_next[1:]))
    assert "no heel strike within" in a.message(2, sm.info.t_max)
    assert "falls" in a.message(1, sm.info.t_max)


@settings(max_examples=25, deadline=None)
@given(th=st.floats(0.05, 0.6), thd=st.floats(-0.8, 0.0), gamma=st.floats(0.0, 0.02))
def test_simplest_stride_c_equals_vm_for_random_states(th, thd, gamma):
    """Any state after heel strike and slope: same status, time and next state."""
    x = _full("simplest", [[th, 0.0, thd, 0.0]])
    p = np.array([gamma])
    a = stride_map("simplest").strides(x, p)
    b = stride_map("simplest", "casadi").strides(x, p)
    assert a.status_names == b.status_names
    np.testing.assert_allclose(a.T, b.T, rtol=1e-11, atol=1e-12)
    if a.ok[0]:
        np.testing.assert_allclose(a.x_next, b.x_next, rtol=1e-10, atol=1e-12)
    else:
        assert a.g_peak[0] == pytest.approx(b.g_peak[0], rel=1e-8, abs=0) or \
            not np.isfinite(a.g_peak[0]) and not np.isfinite(b.g_peak[0])


def test_fivelink_grazing_is_reported_as_such():
    """Downhill of its family's end the five-link swing foot approaches the ground and
    leaves it again: no heel strike, with the closest approach in the message."""
    g = find_gait("fivelink")
    b = stride_map("fivelink").strides(g.fixed_point[None, :], np.array([0.006]))
    assert b.status_names == ["diverged"] and -1e-3 < b.g_peak[0] < 0
    assert "grazing" in b.message(0, 3.0)


def test_per_row_parameters_and_threads_do_not_change_rows():
    sm = stride_map("compass")
    g = find_gait("compass")
    rng = np.random.default_rng(0)
    X = g.fixed_point + 1e-3 * rng.standard_normal((40, 4))
    P = np.tile(parameter_vector(sm.info, None), (40, 1))
    P[::2, 0] = 0.06
    one = sm.strides(X, P, threads=1)
    two = sm.strides(X, P, threads=2)
    assert np.array_equal(one.x_next, two.x_next) and np.array_equal(one.T, two.T)
    for r in (0, 1):
        b = sm.strides(X[r:r + 1], P[r])
        assert np.array_equal(b.x_next[0], one.x_next[r])


@pytest.mark.parametrize("model", ["simplest", "compass", "fivelink"])
def test_batched_jacobian_is_the_derivative_of_the_batched_map(model):
    """AD Jacobians of perturbed rows against central differences of the same map."""
    sm = stride_map(model)
    g = find_gait(model)
    p = parameter_vector(sm.info, g.params)
    x = g.fixed_point + 1e-3 * np.random.default_rng(1).standard_normal(len(g.fixed_point))
    J = sm.strides(x[None, :], p, jacobian=True).jacobian[0]
    h = 1e-6
    E = np.eye(len(x))
    up = sm.strides(x + h * E, p).x_next
    dn = sm.strides(x - h * E, p).x_next
    fd = ((up - dn) / (2 * h)).T
    assert np.max(np.abs(J - fd)) < 1e-6 * max(1.0, np.max(np.abs(J)))


# ------------------------------------------------------------------------------ basins
def test_basin_definitions():
    from symgait.walkers.basins import basin

    g = find_gait("simplest")
    r = basin("simplest", points=[[g.fixed_point[0], g.fixed_point[2]], [0.5, -0.1]],
              strides=50)
    assert r.recoverable.tolist() == [True, False] and r.status == ["converged", "fall"]
    assert r.strides[0] <= 1 and r.strides[1] == 1
    # completion of the section state: phi = 2 theta, phidot = thetadot (1 - cos 2 theta)
    th, thd = 0.25, -0.3
    s = basin("simplest", points=[[th, thd]], strides=1).states[0]
    assert s[1] == 2 * th and s[3] == pytest.approx(thd * (1 - np.cos(2 * th)))
    # the compass: named columns taken, the rest from the gait
    c = basin("compass", points=[[-1.0]], columns=("theta_sdot",), strides=1)
    gc = find_gait("compass").fixed_point
    assert c.states[0].tolist() == [gc[0], gc[1], -1.0, gc[3]]
    # not converged within the limit is not recoverable
    few = basin("simplest", points=[[0.21, -0.21]], strides=2)
    assert few.status == ["not converged"] and few.strides[0] == 2


def test_basin_in_chunks_processes_and_dask_equals_serial(tmp_path, monkeypatch):
    import distributed

    from symgait.walkers import basins as B

    monkeypatch.setattr(B, "store_dir", lambda: tmp_path / "store")
    monkeypatch.setattr(B, "CHUNK", 30)
    serial = B.basin("simplest", grid=9, span=(0.18, 0.3, -0.3, -0.16), strides=40)
    monkeypatch.setattr(B, "LARGE", 10)
    chunked = B.basin("simplest", grid=9, span=(0.18, 0.3, -0.3, -0.16), strides=40)
    assert np.array_equal(serial.outcome, chunked.outcome)
    assert np.array_equal(serial.strides, chunked.strides)
    assert serial.recoverable.any() and not serial.recoverable.all()
    # resumable: the stored chunks are read back, nothing is recomputed
    monkeypatch.setattr(B, "basin_chunk", None)
    again = B.basin("simplest", grid=9, span=(0.18, 0.3, -0.3, -0.16), strides=40)
    assert np.array_equal(again.strides, serial.strides)
    monkeypatch.undo()
    monkeypatch.setattr(B, "store_dir", lambda: tmp_path / "store2")
    monkeypatch.setattr(B, "CHUNK", 30)
    pool = B.basin("simplest", grid=9, span=(0.18, 0.3, -0.3, -0.16), strides=40, workers=2)
    assert np.array_equal(pool.strides, serial.strides)
    monkeypatch.setattr(B, "store_dir", lambda: tmp_path / "store3")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                  dashboard_address=None) as cl:
        dask = B.basin("simplest", grid=9, span=(0.18, 0.3, -0.3, -0.16), strides=40,
                       scheduler=cl.scheduler_address)
    assert np.array_equal(dask.outcome, serial.outcome)
    assert np.array_equal(dask.strides, serial.strides)


def test_boundary_excuse_finds_a_nearby_other_label():
    """A point bisected to 1e-9 of the basin's edge has the other label within 1e-6 (by our
    classifier); a point deep inside does not."""
    from symgait.walkers.checks_basin import _excused, _labels

    cols = ("theta", "thetadot")
    p = find_gait("simplest").params
    a, b = np.array([0.2003, -0.1998]), np.array([0.2003, -0.17])
    la, lb = (_labels("simplest", p, cols, np.array([a, b]), 100, 1e-6)).tolist()
    assert la == 0 and lb != 0
    for _ in range(40):
        mid = 0.5 * (a + b)
        if _labels("simplest", p, cols, mid[None, :], 100, 1e-6)[0] == 0:
            a = mid
        else:
            b = mid
    assert _excused("simplest", p, cols, a, lb, np.array([b]), 100, 1e-6, 1e-6)
    inside = np.array([0.2003, -0.1998])
    assert not _excused("simplest", p, cols, inside, lb, np.array([b]), 100, 1e-6, 1e-6)


def test_basin_library_errors_name_the_parameter():
    from symgait.walkers.basins import basin

    for kw, arg in [({"grid": 0}, "grid"), ({"grid": 5, "strides": 0}, "strides"),
                    ({"grid": 5, "span": (0.3, 0.2, 0.0, 1.0)}, "span"),
                    ({"points": [[0.2, np.nan]]}, "points"),
                    ({"points": [[0.2, -0.2, 0.1]]}, "points"),
                    ({"grid": 5, "tol": 0.0}, "tol"), ({}, "grid"),
                    ({"points": [[0.2]], "columns": ("thetadt",)}, "columns")]:
        with pytest.raises(InputError) as exc:
            basin("simplest", **kw)
        assert exc.value.argument == arg, kw


@pytest.mark.parametrize("argv,flag", [
    (["--grid", "0"], "--grid"), (["--grid", "4", "--strides", "0"], "--strides"),
    (["--grid", "4", "--span", "0.3,0.2,-0.3,-0.1"], "--span"),
    (["--grid", "4", "--span", "0.1,0.3,-0.1,-0.3"], "--span"),
    (["--grid", "4", "--span", "0.1,0.3"], "--span"),
    (["--points", "nan.csv"], "--points"), (["--points", "wide.csv"], "--points"),
    (["--points", "typo.csv"], "--points"), ([], "--grid"),
])
def test_cli_basin_bad_input_exit_2_and_writes_nothing(argv, flag, tmp_path, capsys,
                                                       monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "nan.csv").write_text("theta,thetadot\n0.2,-0.2\n0.3,nan\n")
    (tmp_path / "wide.csv").write_text("theta,thetadot\n0.2,-0.2,0.1\n")
    (tmp_path / "typo.csv").write_text("theta,thetadt\n0.2,-0.2\n")
    out = tmp_path / "b.png"
    assert main(["walker", "basin", "--model", "simplest", *argv, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and flag in err[0] and "Traceback" not in err[0]
    assert not out.exists()


def test_cli_basin_json_and_figure(tmp_path, capsys):
    out = tmp_path / "b.png"
    assert main(["walker", "basin", "--model", "simplest", "--grid", "6", "--span",
                 "0.19,0.21,-0.21,-0.19", "--strides", "60", "--out", str(out), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert len(d["recoverable"]) == len(d["strides"]) == len(d["status"]) == 36
    assert d["area_fraction"] == pytest.approx(np.mean(d["recoverable"]))
    assert set(d["fixed_point"]) == {"theta", "phi", "thetadot", "phidot"}
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_cli_floquet_accepts_the_section_state(capsys):
    assert main(["walker", "floquet", "--model", "simplest", "--guess",
                 "0.19393736960624,-0.20386692731962", "--json"]) == 0
    short = json.loads(capsys.readouterr().out)
    assert short["fixed_point"]["theta"] == pytest.approx(0.19393736960624, abs=1e-8)  # Garcia
    assert main(["walker", "floquet", "--model", "simplest", "--guess", "0.2,-0.2,1",
                 "--json"]) == 2
    assert "--guess" in capsys.readouterr().err
