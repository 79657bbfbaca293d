"""Tests of the time-series part of symgait.lyapunov: laws, hostile input, CLI, bounds."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from symgait.errors import InputError
from symgait.lyapunov.divergence import divergence
from symgait.lyapunov.embedding import choose_embedding, mutual_information
from symgait.lyapunov.qr import qr_log_chains
from symgait.lyapunov.referees import tangent_maps, truth_spectrum
from symgait.lyapunov.systems import SYSTEMS
from symgait.lyapunov.timeseries import series_spectrum

HENON = SYSTEMS["henon"].series(2000)


@settings(max_examples=6, deadline=None)
@given(st.floats(0.01, 100.0), st.floats(-50.0, 50.0), st.booleans())
def test_spectrum_invariant_under_affine_change_of_units(a, b, flip):
    # law: exponents do not depend on the units of the observable (x -> a x + b, a != 0)
    ref = series_spectrum(HENON, reverse=False)
    res = series_spectrum((-a if flip else a) * HENON + b, reverse=False)
    assert res.embedding["dim"] == ref.embedding["dim"]
    assert res.all_exponents == pytest.approx(ref.all_exponents, rel=1e-4, abs=1e-6)


def test_blocked_qr_equals_step_by_step_qr_on_exact_jacobians():
    # referee: the package's one-step QR of (5.4)-(5.5) on the exact Henon Jacobians
    from symgait.lyapunov.qr import qr_spectrum

    s = SYSTEMS["henon"]
    jac = tangent_maps(s, s.orbit(3000))
    logs, b = qr_log_chains(jac[None])
    blocked = np.sort(logs[0].sum(axis=0) / (logs.shape[1] * b))[::-1]
    assert b > 1
    assert blocked == pytest.approx(qr_spectrum(jac[:logs.shape[1] * b]), abs=1e-9)


def test_exact_tangent_maps_of_a_flow_vs_finite_differences():
    # referee: central differences of the sampled RK4 flow map (independent of the variational
    # integration)
    s = SYSTEMS["lorenz"]
    orbit = s.orbit(3)
    jac = tangent_maps(s, orbit)[0]
    from symgait.lyapunov.systems import rk4_sampler

    f = rk4_sampler(s, 1)
    eps = 1e-6
    cols = [(np.asarray(f(orbit[0] + eps * e)).ravel() - np.asarray(f(orbit[0] - eps * e)).ravel())
            / (2 * eps) for e in np.eye(3)]
    assert jac == pytest.approx(np.column_stack(cols), rel=1e-5, abs=1e-6)


def test_white_noise_is_not_chaotic_and_has_no_low_dimensional_embedding():
    x = np.random.default_rng(4).standard_normal(3000)
    res = series_spectrum(x)
    assert res.verdict == "not clearly chaotic"
    assert not res.embedding["unfolded"]
    assert all(v <= 0 for v in res.exponents)
    assert not res.reliable and res.reliability_reasons and not res.warnings
    assert res.as_dict()["reliable"] is False


def test_kaplan_yorke_map_exponents_are_ln3_and_ln_alpha_or_refused():
    # x' = 3 x mod 1, y' = 0.2 y + cos(4 pi x): a triangular Jacobian, so the exponents
    # are exactly ln 3 and ln 0.2 (first principles, no integration)
    res = series_spectrum(SYSTEMS["kaplan_yorke"].series(5000))
    if res.reliable:
        assert res.exponents[0] == pytest.approx(math.log(3.0), rel=0.05)
        if len(res.exponents) == 2:
            assert res.exponents[1] == pytest.approx(math.log(0.2), rel=0.20)
    else:
        assert res.reliability_reasons and not len(res.exponents) or res.exponents[0] <= 0


def test_precision_warning_follows_the_stated_uncertainty():
    # the warning law: a reliable result warns exactly when 2 SE + spread exceed 5 % of lambda_1
    res = series_spectrum(SYSTEMS["rossler"].series(3000), dt=0.1)
    lam, se = abs(res.all_exponents[0]), res.all_standard_errors[0]
    assert res.precision == pytest.approx((2 * se + res.setting_spread[0]) / lam)
    assert bool(res.warnings) == (res.reliable and res.precision > 0.05)


def test_mutual_information_of_independent_samples_is_at_the_bias():
    ami, bias = mutual_information(np.random.default_rng(2).standard_normal(20000), 5)
    assert np.all(ami[1:] < 3 * bias)


def test_embedding_settings_can_be_fixed_by_hand():
    e = choose_embedding(HENON, dim=3, lag=2, theiler=7)
    assert (e.dim, e.lag, e.theiler) == (3, 2, 7)
    assert e.how["dim"] == e.how["lag"] == e.how["theiler"] == "given"


def test_work_is_bounded_and_stated():
    x = SYSTEMS["henon"].series(60000)
    res = series_spectrum(x, max_refs=3000, max_pool=20000, reverse=False)
    assert res.work["samples"] == 60000 and res.work["samples_used"] == 20000
    assert res.n_jacobians <= 3000
    # without time reversal nothing can be confirmed real
    assert res.exponents.size == 0 and set(res.classification) == {"undecided"}
    truth = truth_spectrum(SYSTEMS["henon"], n=50_000)
    assert res.all_exponents == pytest.approx(truth, rel=0.05)


def test_divergence_period_gives_dingwell_cusumano_slopes():
    res = divergence(SYSTEMS["logistic"].series(4000), period=5)
    assert res.short_term["range"] == [0, 5] and res.long_term["range"] == [20, 50]
    # beyond saturation the long-term slope is ~0, the short-term one ~lambda_1 = ln 2
    assert res.short_term["per_time"] > 0.3 > abs(res.long_term["per_time"])


@pytest.mark.parametrize("kw, arg", [
    ({"period": 1.0}, "period"), ({"period": float("nan")}, "period"),
    ({"dim": 0}, "dim"), ({"horizon": 10**6}, "horizon"), ({"dt": 0.0}, "dt")])
def test_divergence_bad_input(kw, arg):
    with pytest.raises(InputError) as exc:
        divergence(HENON, **kw)
    assert exc.value.argument == arg


def _write(path, x, header="x"):
    path.write_text(header + "\n" + "\n".join(f"{float(v)!r}" for v in x) + "\n")
    return str(path)


def test_cli_series_json_fields_and_divergence_plot(tmp_path, capsys):
    from symgait.cli import main

    f = _write(tmp_path / "h.csv", HENON)
    assert main(["lyapunov", "series", f, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for key in ("exponents", "spurious_exponents", "undecided_exponents", "standard_errors",
                "verdict", "embedding", "reversed_exponents", "spurious", "n_jacobians", "work",
                "reliable", "reliability_reasons", "precision", "warnings"):
        assert key in out
    for key in ("dim", "lag", "local_dim", "theiler", "evolve", "neighbours", "order"):
        assert key in out["embedding"] and key in out["embedding"]["how"]
    png = tmp_path / "d.png"
    assert main(["lyapunov", "divergence", f, "--period", "4", "--plot", str(png)]) == 0
    assert png.read_bytes()[:4] == b"\x89PNG"
    assert "long-term" in capsys.readouterr().out


@pytest.mark.parametrize("content, extra, flag", [
    ("x\n" + "\n".join(["1.5"] * 300), [], "FILE.csv"),           # constant
    ("x\n1\n2\n3\n", [], "FILE.csv"),                              # too short
    ("x\n1\n2\nnan\n" + "\n".join(map(str, range(200))), [], "FILE.csv"),
    ("x\n1\nabc\n", [], "FILE.csv"),                               # non-numeric
    (None, ["--lag", "1500"], "--lag"),                           # no delay vectors left
    (None, ["--dim", "0"], "--dim"),
    (None, ["--local-dim", "3", "--dim", "2"], "--local-dim"),
    (None, ["--dt", "-1"], "--dt"),
    (None, ["--max-refs", "1"], "--max-refs"),
])
def test_cli_series_bad_input_exits_2_naming_the_flag(tmp_path, capsys, content, extra, flag):
    from symgait.cli import main

    f = tmp_path / "x.csv"
    if content is None:
        _write(f, HENON)
    else:
        f.write_text(content)
    assert main(["lyapunov", "series", str(f), *extra]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"error: {flag} = " in err[0]


def test_cli_series_binary_and_missing_file(tmp_path, capsys):
    from symgait.cli import main

    b = tmp_path / "b.csv"
    b.write_bytes(bytes(range(256)))
    assert main(["lyapunov", "series", str(b)]) == 2
    assert main(["lyapunov", "series", str(tmp_path / "none.csv")]) == 2
    assert main(["lyapunov", "divergence", str(tmp_path / "none.csv")]) == 2
    assert all("error: FILE.csv" in ln for ln in capsys.readouterr().err.strip().splitlines())


def test_reversed_spectrum_of_reversed_series_is_the_forward_one():
    # law: the time-reversed series of the time-reversed series is the series itself
    x = SYSTEMS["tinkerbell"].series(2000)
    a = series_spectrum(x, dim=3, local_dim=2, order=2, neighbours=20, evolve=1, theiler=2)
    b = series_spectrum(x[::-1].copy(), dim=3, local_dim=2, order=2, neighbours=20, evolve=1,
                        theiler=2)
    assert a.reversed_exponents == pytest.approx(-b.all_exponents[::-1], rel=0.02, abs=0.01)
    assert math.isfinite(a.standard_errors[0])


def _fake_run(lam, noise, seed):
    # 20 batch means of a spectrum ``lam`` with independent scatter ``noise`` per batch
    rng = np.random.default_rng(seed)
    bm = np.asarray(lam)[None, :] + noise * rng.standard_normal((20, len(lam)))
    return {"exponents": bm.mean(axis=0), "batches": bm,
            "standard_errors": bm.std(axis=0, ddof=1) / math.sqrt(20)}


def test_stability_test_keeps_a_reproduced_exponent_and_demotes_a_moved_one():
    from symgait.lyapunov.timeseries import confirm_stable, stability

    fwd = _fake_run([0.5, -1.0], 1e-3, 1)
    same = dict(fwd, exponents=fwd["exponents"] + 1e-4, batches=fwd["batches"] + 1e-4)
    moved = dict(fwd, exponents=fwd["exponents"] * np.array([1.2, 1.0]),
                 batches=fwd["batches"] * np.array([1.2, 1.0]))
    ok, _, spread = stability(fwd, [("same", same)])
    assert ok.all() and spread == pytest.approx([1e-4, 1e-4])
    ok, why, _ = stability(fwd, [("moved", moved)])
    assert not ok[0] and ok[1] and "moved" in why[0]
    # lambda_1 moved by 20 % (> the 5 % bar): it is undecided, and so is every exponent below
    status, _, _ = confirm_stable(fwd, [("moved", moved)], ["real", "real"], ["", ""])
    assert status == ["undecided", "undecided"]
