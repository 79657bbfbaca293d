"""Tests of the floquet model: estimators against referees, CLI behaviour, bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from symgait.cli import main
from symgait.floquet import estimators as E
from symgait.floquet.montecarlo import simulate


def _loop_ls(x: np.ndarray) -> float:
    """Referee: numpy polyfit slope (regression with intercept)."""
    return float(np.polyfit(x[:-1], x[1:], 1)[0])


@settings(max_examples=30, deadline=None)
@given(st.floats(-0.95, 0.95), st.integers(8, 120), st.integers(0, 10_000))
def test_estimators_match_direct_formulas(lam, M, seed):
    x = simulate(lam, M, 1, seed=seed)[0, :, 0] + 3.0
    z = x - x.mean()
    assert E.least_squares(x)[0, 0] == pytest.approx(_loop_ls(x), rel=1e-9, abs=1e-12)
    yw = (z[:-1] @ z[1:]) / (z[:-1] @ z[:-1])
    assert E.yule_walker(x)[0, 0] == pytest.approx(yw, rel=1e-9, abs=1e-12)
    b = E.burg(x)[0, 0]
    assert abs(b) <= 1 + 1e-12                      # Burg is always stable
    assert b == pytest.approx(2 * (z[:-1] @ z[1:]) / (z[:-1] @ z[:-1] + z[1:] @ z[1:]))


def test_batch_equals_loop():
    X = simulate([[0.2, 0.01], [0.4, 0.85]], 30, 50, cov=4, seed=3)
    for m in ("yw", "ls", "burg", "vaah"):
        batch = E.estimate_multipliers(X, m)
        loop = np.array([E.estimate_multipliers(X[r], m) for r in range(50)])
        np.testing.assert_allclose(batch, loop, atol=1e-12)


def test_scale_and_shift_invariance():
    x = simulate(0.7, 40, 1, seed=9)[0]
    for m in E.METHODS:
        a = E.estimate_multipliers(x, m)
        b = E.estimate_multipliers(5.0 * x + 2.0, m)
        np.testing.assert_allclose(a, b, atol=1e-10)


def test_noise_free_map_is_recovered():
    J = np.array([[0.5, 0.1], [-0.2, 0.3]])
    X = np.empty((12, 2))
    X[0] = [1.0, -2.0]
    X[1] = [0.3, 0.7]
    for k in range(2, 12):
        X[k] = J @ X[k - 1]
    np.testing.assert_allclose(E.yule_walker(X[1:], known_mean=True), J, atol=1e-9)


def test_vaah_1d_is_ahn_and_known_sign():
    x = simulate(0.5, 30, 20, seed=1)
    np.testing.assert_allclose(E.vaah(x), E.ahn_hogan(x), atol=1e-12)
    lam, M = 0.9, 5
    assert E.thesis_adjustment(lam, M) == pytest.approx(
        (lam ** 3 - lam ** (2 * M + 1)) / ((M - 1) * (1 - lam ** 2)))


def _write(tmp_path, text, name="s.csv"):
    p = tmp_path / name
    p.write_text(text)
    return str(p)


JSON_KEYS = {"method", "n_strides", "dimension", "jacobian", "multipliers", "max_abs"}


def test_cli_estimate_json(tmp_path, capsys):
    X = simulate([[0.2, 0.01], [0.4, 0.85]], 60, 1, cov=4, seed=2)[0]
    path = _write(tmp_path, "a,b\n" + "\n".join(f"{u},{v}" for u, v in X) + "\n")
    assert main(["floquet", "estimate", path, "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    assert set(res) == JSON_KEYS                     # exactly the fields
    assert res["n_strides"] == 60 and res["dimension"] == 2 and res["method"] == "vaah"
    assert all(set(m) == {"re", "im", "abs"} for m in res["multipliers"])
    assert res["max_abs"] == pytest.approx(max(m["abs"] for m in res["multipliers"]))
    # referee: eigenvalues of the printed Jacobian are the printed multipliers
    w = np.sort(np.abs(np.linalg.eigvals(np.array(res["jacobian"]))))
    np.testing.assert_allclose(w, sorted(m["abs"] for m in res["multipliers"]), atol=1e-10)
    assert main(["floquet", "estimate", path, "--json", "--bootstrap", "50",
                 "--method", "yw"]) == 0
    res = json.loads(capsys.readouterr().out)
    assert set(res) == JSON_KEYS | {"intervals"}
    ci = res["intervals"]
    assert ci["n_boot"] == 50 and len(ci["multipliers_abs"]) == 2
    assert ci["max_abs"][0] < ci["max_abs"][1]


def test_cli_from_the_command_line(tmp_path):
    """The installed entry point (a fresh interpreter), text output and exit codes."""
    import subprocess
    import sys

    x = simulate(0.6, 40, 1, seed=3)[0, :, 0]
    good = _write(tmp_path, "\n".join(f"{v}" for v in x) + "\n")
    bad = _write(tmp_path, "a,b\n1,2\n3,inf\n", "bad.csv")
    cmd = [sys.executable, "-c", "import sys; from symgait.cli import main; sys.exit(main())",
           "floquet", "estimate"]
    r = subprocess.run(cmd + [good, "--method", "ahn"], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0 and "multiplier 1" in r.stdout
    r = subprocess.run(cmd + [bad], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "row 3, column 'b'" in r.stderr
    assert "Traceback" not in r.stderr


@pytest.mark.parametrize("text, fragment", [
    ("a,b\n1,2\n3,x\n", "row 3, column 'b'"),
    ("1,2\n3,nan\n4,5\n", "row 2, column '2'"),
    ("1,2\n3\n", "row 2 has 1 cells"),
    ("a,b\n1,2\n1,3\n1,4\n1,5\n1,6\n", "column 'a' is constant"),
    ("a\n1\n2\n", "needs at least"),
    ("a,b\n1,2\n2,4\n3,6\n4,8\n5,10\n6,12\n", "collinear"),
    ("a,b,c\n" + "".join(f"{u},{v},{u - v}\n" for u, v in                # c = a - b, noisy a, b
                        zip([0.3, -1.2, 0.8, 2.1, -0.4, 1.7, -0.9, 0.2],
                            [1.1, 0.4, -0.7, 0.9, -1.5, 0.3, 0.6, -0.2], strict=True)),
     "collinear"),
    ("", "is empty"),
    ("a,b\n1,2\n3,inf\n4,5\n", "row 3, column 'b'"),
])
def test_cli_bad_data(tmp_path, capsys, text, fragment):
    assert main(["floquet", "estimate", _write(tmp_path, text)]) == 2
    err = capsys.readouterr().err
    assert fragment in err and "Traceback" not in err


def test_cli_study(tmp_path, capsys):
    out = tmp_path / "st"
    assert main(["floquet", "study", "--multiplier", "0.6", "--M", "10,30", "--reps", "200",
                 "--methods", "yw,ahn", "--out", str(out)]) == 0
    assert (out / "study.csv").read_text().startswith("method,M,")
    assert (out / "study.png").stat().st_size > 1000
    assert main(["floquet", "study", "--multiplier", "1.2", "--out", str(out)]) == 2


def test_bootstrap_kinds_and_bad_kind():
    from symgait.errors import InputError
    from symgait.floquet.bootstrap import bootstrap_intervals, corrected_fit

    x = simulate(0.97, 15, 1, seed=8)[0]                  # short and near the unit circle
    assert np.max(np.abs(np.linalg.eigvals(corrected_fit(x)))) < 1
    for kind in ("bias-corrected", "basic"):
        ci = bootstrap_intervals(x, "yw", n_boot=100, kind=kind, level=0.9, seed=2)
        assert ci["kind"] == kind and 0 <= ci["max_abs"][0] < ci["max_abs"][1]
    with pytest.raises(InputError, match="kind"):
        bootstrap_intervals(x, "yw", n_boot=100, kind="bca")


def test_printed_3_14_sign_variant():
    lam, M = np.array([0.7, -0.4]), 6
    printed = (lam ** 3 + lam ** (2 * M + 1)) / ((M - 1) * (1 - lam ** 2))   # (3.14) as printed
    np.testing.assert_allclose(E._adjust(lam, M, True, "printed-3.14"), printed, rtol=1e-12)
    x = simulate(0.5, 30, 5, seed=1)
    b = E.burg(x, known_mean=True)
    np.testing.assert_allclose(E.ahn_hogan(x, known_mean=True, correction="printed-3.14"),
                               E.yule_walker(x, known_mean=True)
                               + (b ** 3 + b ** 61) / (29 * (1 - b ** 2)), atol=1e-12)


# ----------------------------------------------------------------------------- new studies
@settings(max_examples=40, deadline=None)
@given(st.floats(-0.95, 0.95), st.floats(-0.95, 0.95), st.floats(0.05, 20.0))
def test_coloured_plim_matches_closed_forms(lam, rho, q):
    """The augmented-Lyapunov limit against the 1-D closed forms written out by hand."""
    from symgait.floquet.coloured import coloured_plim as plim

    assert plim(lam, 1.0, rho=rho)[0, 0] == pytest.approx((lam + rho) / (1 + lam * rho),
                                                          abs=1e-10)
    gx, gv = 1 / (1 - lam ** 2), q / (1 - rho ** 2)
    assert plim(lam, 1.0, rho=rho, kind="measurement", ratio=q)[0, 0] == pytest.approx(
        (lam * gx + rho * gv) / (gx + gv), abs=1e-10)


def test_coloured_process_innovations_are_white():
    """Undo the two filters of the process model: the innovations are white with covariance G."""
    from symgait.floquet.coloured import simulate_coloured

    J, rho, G = np.array([[0.5, 0.2], [-0.1, 0.3]]), 0.6, np.array([[2.0, 0.5], [0.5, 1.0]])
    X = simulate_coloured(J, 400, 200, rho=rho, cov=G, seed=3)
    U = X[:, 1:] - X[:, :-1] @ J.T                     # u_{k+1}
    E = (U[:, 1:] - rho * U[:, :-1]).reshape(-1, 2)    # e_{k+1}
    np.testing.assert_allclose(np.cov(E.T), G, atol=0.03)
    lag = (E[:-1] * E[1:]).mean(axis=0) / E.var(axis=0)
    assert np.all(np.abs(lag) < 0.01)


def test_stationary_start_has_the_lyapunov_covariance():
    from symgait.floquet.montecarlo import simulate
    from symgait.floquet.var_bias import stationary_covariance

    J, G = np.array([[0.2, 0.01], [0.4, 0.85]]), np.array([[4.0, 1.0], [1.0, 2.0]])
    X = simulate(J, 3, 100_000, cov=G, start="stationary", seed=8)
    ref = stationary_covariance(J, G)                  # python-control dlyap
    for k in range(3):
        np.testing.assert_allclose(np.cov(X[:, k].T), ref, rtol=0.03)


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 10_000), st.integers(12, 60))
def test_vaah_keeps_the_yule_walker_eigenvectors(seed, M):
    from symgait.floquet.eigvec import direction_angles

    X = simulate([[0.2, 0.01], [0.4, 0.85]], M, 1, cov=4, seed=seed)[0]
    a, b = direction_angles(E.yule_walker(X)), direction_angles(E.vaah(X))
    real = np.isfinite(a)
    np.testing.assert_allclose(a[real], b[real], atol=1e-6)


@settings(max_examples=30, deadline=None)
@given(st.floats(-80.0, 80.0), st.floats(0.1, 0.9), st.floats(-0.9, -0.1))
def test_direction_angles_turn_with_a_rotation(theta, l1, l2):
    """Rotating the eigenvectors by theta turns their directions by theta (modulo 180)."""
    from symgait.floquet.eigvec import direction_angles, wrap_angle

    c, s = np.cos(np.radians(theta)), np.sin(np.radians(theta))
    R = np.array([[c, -s], [s, c]])
    V = np.array([[1.0, 0.3], [0.2, 1.0]])
    J = V @ np.diag([l1, l2]) @ np.linalg.inv(V)
    turned = direction_angles(R @ J @ R.T)
    np.testing.assert_allclose(wrap_angle(turned - direction_angles(J) - theta), 0, atol=1e-8)


@settings(max_examples=30, deadline=None)
@given(st.floats(-0.9, 0.9), st.integers(5, 500), st.booleans())
def test_delta_method_reduces_to_the_1d_laws(lam, N, known):
    from symgait.floquet.eigvec import delta_method_bias

    d = delta_method_bias(lambda J: np.array([J[0, 0]]), np.array([[lam]]), 1.0, N,
                          known_mean=known)
    assert d.bias[0] == pytest.approx((-2 * lam if known else -(1 + 3 * lam)) / N, abs=1e-9)


def test_figure_numbering_follows_the_thesis():
    """List numbers vs body captions, as the thesis text has them (section 3.2.1 onwards)."""
    from symgait.floquet.numbering import body_number, numbering_facts

    assert [body_number(n) for n in range(1, 11)] == list(range(1, 11))
    assert [body_number(n) for n in range(11, 25)] == list(range(12, 26))   # Fig 12 = Ahn lognormal
    assert [body_number(n) for n in (37, 38, 39)] == [36, 37, 38]
    f = numbering_facts()
    assert f["body_numbers_missing"][0] == 11 and f["tables_missing_from_list"] == [7]


def test_coverage_lists_every_linear_item_once():
    from symgait.floquet.coverage import claim_items, figure_items, table_items

    its = table_items() + figure_items() + claim_items()   # study items rest on the checks
    names = [i.item for i in its]
    want = [f"Table {t}" for t in range(1, 7)] + [f"Figure {n}" for n in
                                                  (*range(1, 24), 37, 38, 39)]
    assert all(names.count(w) == 1 for w in want)
    assert all(i.seed == "000_a4ab134156a9ec65.txt" and i.detail for i in its)
    assert {i.verdict for i in its} <= {"agrees", "differs", "not reproducible", "reproduced"}
    assert not any(n.startswith("Figure") and int(n.split()[1]) in range(24, 37) for n in names)


def test_bootstrap_batch_equals_single_series():
    from symgait.floquet.bootstrap import bootstrap_intervals, corrected_fit, interval_batch

    X = simulate([[0.2, 0.01], [0.4, 0.85]], 25, 6, cov=4, start="stationary", seed=11)
    for kind in ("bias-corrected", "basic"):
        lo, hi = interval_batch(X, "vaah", 60, list(range(6)), level=0.9, known_mean=False,
                                correction="thesis", kind=kind)
        for r in range(6):
            ci = bootstrap_intervals(X[r], "vaah", n_boot=60, level=0.9, kind=kind, seed=r)
            np.testing.assert_allclose([lo[r, -1], hi[r, -1]], ci["max_abs"], atol=1e-12)
    # vectorised corrected_fit against the loop it replaces
    for r in range(6):
        Jy = E.yule_walker(X[r])
        b = Jy - E.vaah(X[r], correction="first-order")
        ref = next((Jy - dl * b for dl in np.linspace(1, 0, 101)
                    if np.max(np.abs(np.linalg.eigvals(Jy - dl * b))) < 1), Jy)
        np.testing.assert_allclose(corrected_fit(X[r]), ref, atol=1e-12)


@pytest.mark.parametrize("argv, flag", [
    (["--seed", "-1", "--bootstrap", "50"], "--seed"),
    (["--seed", "4294967296"], "--seed"),
    (["--bootstrap", "0"], "--bootstrap"),
    (["--bootstrap", "-1"], "--bootstrap"),
    (["--bootstrap", "19"], "--bootstrap"),
    (["--bootstrap", "1000000000"], "--bootstrap"),
])
def test_cli_estimate_hostile_flags(tmp_path, capsys, argv, flag):
    """Bad flags exit 2 naming the flag (0 resamples is refused like -1: no interval)."""
    x = simulate(0.6, 40, 1, seed=3)[0, :, 0]
    path = _write(tmp_path, "\n".join(f"{v}" for v in x) + "\n")
    assert main(["floquet", "estimate", path, *argv]) == 2
    err = capsys.readouterr().err
    assert f"error: {flag} = " in err and "Traceback" not in err


def test_cli_estimate_bom_and_crlf(tmp_path, capsys):
    x = simulate(0.6, 30, 1, seed=4)[0, :, 0]
    p = tmp_path / "bom.csv"
    p.write_bytes(("\ufeffx\r\n" + "\r\n".join(f"{v}" for v in x) + "\r\n").encode())
    assert main(["floquet", "estimate", str(p), "--json", "--method", "yw"]) == 0
    res = json.loads(capsys.readouterr().out)
    assert res["n_strides"] == 30
    assert res["multipliers"][0]["re"] == pytest.approx(E.yule_walker(x)[0, 0], rel=1e-12)


@pytest.mark.parametrize("argv, flag", [
    (["--multiplier", "nan"], "--multiplier"),
    (["--multiplier", "inf"], "--multiplier"),
    (["--multiplier", "1.0"], "--multiplier"),
    (["--jacobian", "0.5,0.1,0.2"], "--jacobian"),
    (["--jacobian", "0.5,nan,0.2,0.1"], "--jacobian"),
    (["--M", "3"], "--M"),
    (["--M", "10,x"], "--M"),
    (["--reps", "5"], "--reps"),
    (["--reps", "1000000", "--M", "100000"], "--reps"),
    (["--methods", "yw,foo"], "--methods"),
    (["--methods", "ahn", "--jacobian", "0.5,0,0,0.2"], "--methods"),
    (["--target-rmse", "nan"], "--target-rmse"),
    (["--target-rmse", "-1"], "--target-rmse"),
    (["--seed", "-1"], "--seed"),
])
def test_cli_study_hostile_flags(tmp_path, capsys, argv, flag):
    out = tmp_path / "st"
    assert main(["floquet", "study", "--M", "10", "--reps", "20", *argv, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert f"error: {flag} = " in err and "Traceback" not in err
    assert not out.exists()                          # nothing written on failure


def test_study_refuses_to_replace_a_file(tmp_path, capsys):
    f = tmp_path / "keep.txt"
    f.write_text("mine")
    assert main(["floquet", "study", "--M", "10", "--reps", "20", "--out", str(f)]) == 2
    assert f.read_text() == "mine" and "--out" in capsys.readouterr().err


def test_library_errors_name_python_parameters():
    from symgait.errors import InputError
    from symgait.floquet import estimate, study

    x = simulate(0.5, 30, 1, seed=2)[0]
    with pytest.raises(InputError) as e:
        estimate(x, seed=-1)
    assert e.value.argument == "seed"
    with pytest.raises(InputError) as e:
        estimate(x, bootstrap=0)
    assert e.value.argument == "bootstrap"
    with pytest.raises(InputError) as e:
        estimate(np.array([[1.0, np.nan], [2.0, 1.0], [0.5, 0.1], [0.2, 0.3]]))
    assert e.value.argument == "strides" and "nan" in str(e.value)
    with pytest.raises(InputError) as e:
        study(multiplier=float("nan"))
    assert e.value.argument == "multiplier"
    with pytest.raises(InputError) as e:
        study(multiplier=0.5, M=[100_000], reps=10 ** 6)
    assert e.value.argument in ("reps", "M")


def test_untrustworthy_records_are_refused(tmp_path, capsys):
    """A noise-free record has nothing to correct or resample; yw still answers (exactly)."""
    alt = _write(tmp_path, "\n".join(str((-1) ** i) for i in range(40)) + "\n")
    for argv in (["--method", "ahn"], ["--method", "vaah", "--bootstrap", "50"],
                 ["--method", "yw", "--bootstrap", "50"]):
        assert main(["floquet", "estimate", alt, *argv]) == 2
        assert "zero residuals" in capsys.readouterr().err
    assert main(["floquet", "estimate", alt, "--method", "yw", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["multipliers"][0]["re"] == pytest.approx(-1.0)
