"""``symgait standing bounds`` and the library under hostile input (issue 15).

Each case of the issue: out-of-range states and parameters refused with the flag, the
range and the reason; repeated ``--param`` refused; UTF-8 BOM files accepted; NaN named as
the argument; ``--out`` an existing directory or a read-only location; a bad row in a later
chunk writes nothing; chunked output identical to one-chunk output; the NaN post-condition.
"""

from __future__ import annotations

import json
import os

import numpy as np
import pytest

from symgait.cli import main
from symgait.errors import InputError, NonFiniteResultError
from symgait.standing import cli as standing_cli
from symgait.standing.bounds import torque_bounds
from symgait.standing.params import StandingParams


def _run(capsys, *argv):
    rc = main(["standing", "bounds", *argv])
    out = capsys.readouterr()
    return rc, out.out, out.err


@pytest.mark.parametrize("argv, needles", [
    (["--theta", "0.05", "--thetadot", "1e160"], ["--thetadot = 1e+160", "10000 rad/s"]),
    (["--theta", "0", "--thetadot", "0", "--param", "m=1e308"],
     ["--param m = 1e+308", "[0.001, 100000.0]", "kg"]),
    (["--theta", "0", "--thetadot", "0", "--param", "g=1e-308"], ["--param g", "m/s^2"]),
    (["--theta", "0", "--thetadot", "0", "--param", "mu=0.3", "--param", "mu=0.4"],
     ["--param", "mu is given twice"]),
    (["--theta", "nan", "--thetadot", "0"], ["--theta = 'nan'", "finite"]),
    (["--theta", "0", "--thetadot", "inf"], ["--thetadot", "finite"]),
    (["--theta", "0", "--thetadot", "0", "--param", "c=0.5"], ["--param c", "|c| < L_f"]),
    (["--theta", "0"], ["--thetadot", "required"]),
])
def test_refused_with_flag_range_and_reason(capsys, argv, needles):
    rc, out, err = _run(capsys, *argv)
    assert rc == 2 and out == ""
    for n in needles:
        assert n in err, err
    assert "Traceback" not in err


def test_library_names_python_parameters():
    with pytest.raises(InputError) as e:
        torque_bounds([0.0, np.nan], [0.0, 0.0])
    assert e.value.argument == "theta" and "entry (1,) is nan" in str(e.value)
    with pytest.raises(InputError) as e:
        StandingParams(m=1e308)
    assert e.value.argument == "m" and "kg" in str(e.value)


def test_bom_states_accepted(tmp_path, capsys):
    f = tmp_path / "s.csv"
    f.write_bytes("\ufefftheta,thetadot\r\n0.1,0.2\r\n\r\n0,0\r\n".encode())
    rc, out, err = _run(capsys, "--states", str(f), "--json")
    assert rc == 0, err
    assert [r["theta"] for r in json.loads(out)] == [0.1, 0.0]


def test_out_directory_and_read_only(tmp_path, capsys):
    rc, _, err = _run(capsys, "--theta", "0", "--thetadot", "0", "--out", str(tmp_path))
    assert rc == 2 and "--out" in err and "directory" in err
    rc, _, err = _run(capsys, "--theta", "0", "--thetadot", "0", "--out", "/proc/b.csv")
    assert rc == 2 and "--out" in err and "cannot be written" in err  # read-only everywhere
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        if os.access(ro, os.W_OK):  # root ignores the mode
            pytest.skip("the directory stays writable for this user")
        rc, _, err = _run(capsys, "--theta", "0", "--thetadot", "0", "--out", str(ro / "b.csv"))
        assert rc == 2 and "--out" in err
        assert list(ro.iterdir()) == []
    finally:
        ro.chmod(0o700)


def _states(tmp_path, n, bad_row=None):
    rng = np.random.default_rng(1)
    th, td = rng.uniform(-1.2, 1.2, n), rng.uniform(-4, 4, n)
    th[:3] = [0.0, StandingParams.table33().theta_star, -StandingParams.table33().theta_star]
    lines = [f"{float(a)!r},{float(b)!r}" for a, b in zip(th, td, strict=True)]
    if bad_row is not None:
        lines[bad_row] = "0.1,nan"
    f = tmp_path / "s.csv"
    f.write_text("theta,thetadot\n" + "\n".join(lines) + "\n")
    return f


@pytest.mark.parametrize("as_json", [False, True])
def test_chunked_output_equals_one_chunk(tmp_path, capsys, monkeypatch, as_json):
    f = _states(tmp_path, 50)
    extra = ["--json"] if as_json else []
    rc, whole, _ = _run(capsys, "--states", str(f), *extra)
    assert rc == 0
    monkeypatch.setattr(standing_cli, "CHUNK_ROWS", 7)
    monkeypatch.setattr(standing_cli, "JSON_CHUNK_ROWS", 5)
    rc, chunked, _ = _run(capsys, "--states", str(f), *extra)
    assert rc == 0 and chunked == whole
    out = tmp_path / ("o.json" if as_json else "o.csv")
    assert _run(capsys, "--states", str(f), "--out", str(out))[0] == 0
    assert out.read_text() == whole
    if as_json:
        assert len(json.loads(whole)) == 50


def test_bad_row_in_a_later_chunk_writes_nothing(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(standing_cli, "CHUNK_ROWS", 10)
    f = _states(tmp_path, 40, bad_row=33)
    out = tmp_path / "o.csv"
    out.write_text("old\n")
    rc, _, err = _run(capsys, "--states", str(f), "--out", str(out))
    assert rc == 2 and "row 35" in err and "--states" in err
    assert out.read_text() == "old\n"
    big = _states(tmp_path, 40)
    with big.open("a") as fh:
        fh.write("0.1,2e4\n")
    rc, _, err = _run(capsys, "--states", str(big), "--out", str(out))
    assert rc == 2 and "row 42" in err and "thetadot" in err
    assert out.read_text() == "old\n"


def test_nan_from_the_compiled_function_is_a_named_error(monkeypatch):
    from symgait.standing import bounds as B

    real = B.bounds_function(jacobians=False)

    def poisoned(backend="auto", jacobians=False):
        def f(x, p):
            out = real(x=x, p=p)
            out["tau_cop_toe"] = out["tau_cop_toe"].copy()
            out["tau_cop_toe"][-1, 0] = np.nan
            return out
        return f

    monkeypatch.setattr(B, "bounds_function", poisoned)
    with pytest.raises(NonFiniteResultError) as e:
        torque_bounds([0.0, 0.2], [0.0, 0.5])
    assert "theta = 0.2" in str(e.value) and "thetadot = 0.5" in str(e.value)
