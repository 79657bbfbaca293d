"""``symgait walking basin`` and the library under hostile input (issue 15)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from symgait.cli import main
from symgait.errors import InputError, NonFiniteResultError
from symgait.walking import cli as walking_cli
from symgait.walking.params import WalkingParams


def _run(capsys, *argv):
    rc = main(["walking", "basin", *argv])
    out = capsys.readouterr()
    return rc, out.out, out.err


@pytest.mark.parametrize("argv, needles", [
    (["--controller", "positional", "--bz", "1e308"], ["--bz = 1e+308", "(0, 1000.0]"]),
    (["--controller", "positional", "--omega", "1e-308"], ["--omega = 1e-308", "1/s"]),
    (["--controller", "offset", "--T", "1e-308"], ["--T = 1e-308", "[0.001, 100.0]"]),
    (["--controller", "offset", "--omega", "200", "--T", "0.5"], ["--omega", "omega * T"]),
    (["--controller", "offset", "--wmax", "nan"], ["--wmax = nan", "finite"]),
    (["--controller", "positional", "--k", "-1"], ["--k"]),
])
def test_refused_with_flag_range_and_reason(capsys, argv, needles):
    rc, out, err = _run(capsys, *argv)
    assert rc == 2 and out == ""
    for n in needles:
        assert n in err, err


def _points(tmp_path, rows, names, bom=False):
    f = tmp_path / "p.csv"
    text = ",".join(names) + "\n" + "".join(",".join(map(repr, r)) + "\n" for r in rows)
    f.write_bytes((("\ufeff" if bom else "") + text).encode())
    return str(f)


@pytest.mark.parametrize("controller, names, row", [
    ("offset", ("z", "zdot"), (0.0, 0.1)), ("positional", ("z", "zdot", "zc"), (0.0, 0.1, 0.0))])
@pytest.mark.parametrize("wmax", ["0.8", "0.05"])
def test_points_single_row_and_empty_basin(tmp_path, capsys, controller, names, row, wmax):
    f = _points(tmp_path, [row], names, bom=True)
    rc, out, err = _run(capsys, "--controller", controller, "--points", f, "--wmax", wmax,
                        "--json")
    assert rc == 0, err
    rep = json.loads(out)
    assert rep["recoverable"] == [wmax == "0.8"] and rep["empty"] == (wmax == "0.05")


def test_points_in_chunks_equal_one_chunk(tmp_path, capsys, monkeypatch):
    rng = np.random.default_rng(3)
    rows = [tuple(r) for r in (np.array([0.1, -0.4, 0.1]) + rng.normal(size=(40, 3)) * 0.1)]
    f = _points(tmp_path, [tuple(float(v) for v in r) for r in rows], ("z", "zdot", "zc"))
    rc, whole, _ = _run(capsys, "--controller", "positional", "--points", f, "--json")
    monkeypatch.setattr(walking_cli, "CHUNK_ROWS", 6)
    rc2, chunked, _ = _run(capsys, "--controller", "positional", "--points", f, "--json")
    assert rc == rc2 == 0 and whole == chunked


def test_points_wrong_columns_and_no_rows(tmp_path, capsys):
    f = _points(tmp_path, [(0.0, 0.1)], ("z", "zdot"))
    rc, _, err = _run(capsys, "--controller", "positional", "--points", f)
    assert rc == 2 and "--points" in err and "zc" in err
    g = tmp_path / "e.csv"
    g.write_text("z,zdot\n")
    rc, _, err = _run(capsys, "--controller", "offset", "--points", str(g))
    assert rc == 2 and "--points" in err


def test_out_directory_and_read_only(tmp_path, capsys):
    rc, _, err = _run(capsys, "--controller", "offset", "--out", str(tmp_path))
    assert rc == 2 and "--out" in err and "directory" in err
    rc, _, err = _run(capsys, "--controller", "offset", "--out", "/proc/basin.json")
    assert rc == 2 and "--out" in err
    out = tmp_path / "b.json"
    assert _run(capsys, "--controller", "offset", "--out", str(out))[0] == 0
    assert json.loads(out.read_text())["steps"] == 1


def test_library_errors_name_python_parameters():
    with pytest.raises(InputError) as e:
        WalkingParams(b_z=1e308)
    assert e.value.argument == "b_z"
    from symgait.walking import recoverable

    with pytest.raises(InputError) as e:
        recoverable("offset", None, [[0.0, np.nan]])
    assert e.value.argument == "points" and "entry (0, 1) is nan" in str(e.value)
    with pytest.raises(InputError) as e:
        recoverable("positional", None, [[0.0, 0.1]])
    assert e.value.argument == "points" and "(n, 3)" in str(e.value)


def test_infinite_fixed_point_is_a_named_error():
    from symgait.walking import eigen_structure

    p = WalkingParams()
    k_edge = 2 / (p.E - 1)  # lambda_3 = 1: x = A x + c has no solution
    with pytest.raises(NonFiniteResultError) as e:
        eigen_structure("positional", WalkingParams(k=k_edge))
    assert "k = " in str(e.value)
