"""Walking model (Corvino 2024): derivation, numeric referees, basins, Gilbert-Tan."""

from __future__ import annotations

import functools
import math
import subprocess
import sys

import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, example, given
from hypothesis import strategies as st

from symgait.models import derivation
from symgait.walking import symbols as S
from symgait.walking.admissible import maximal_admissible_set, positional_admissible
from symgait.walking.basins import basin, recoverable
from symgait.walking.maps import step_map, viable_mask
from symgait.walking.params import WalkingParams


@pytest.fixture(scope="module")
def ds():
    return derivation("walking")


def _params(draw_om, draw_t, kfrac, bz, wfac):
    e = math.exp(draw_om * draw_t)
    k = kfrac * 2 / (e - 1)
    w_star = 2 * bz * (e + 1) / (2 - k * (e - 1))
    if wfac * w_star > 1000:  # beyond WalkingParams' physical range (a step width over 1 km)
        return None
    return WalkingParams(omega=draw_om, T=draw_t, b_z=bz, k=k, w_max=wfac * w_star)


params_st = st.builds(_params, st.floats(2.0, 8.0), st.floats(0.2, 0.8),
                      st.floats(0.02, 0.98), st.floats(0.002, 0.03),
                      st.floats(0.5, 5.0)).filter(lambda p: p is not None)


def test_linearised_equations_are_the_planar_pendulum(ds):
    xdd, x, uxdd = sp.symbols("xddot x uxddot", real=True)
    g, L = sp.symbols("g L", positive=True)
    assert sp.simplify(ds.expr("corvino2024:2.9a") - (xdd - g / L * x + uxdd)) == 0


def test_stance_flow_solves_the_ode(ds):
    phi = ds.expr("corvino2024:2.12")
    a = ds.expr("corvino2024:2.11")
    assert sp.simplify(phi.diff(S.t) - a * phi) == sp.zeros(2, 2)
    assert phi.subs(S.t, 0) == sp.eye(2)


@functools.cache
def _a_positional():
    return sp.lambdify((S.omega, S.T, S.k), derivation("walking").expr("corvino2024:2.22"))


@given(params_st)
def test_derived_positional_matrix_equals_numeric_composition(p):
    a = np.array(_a_positional()(p.omega, p.T, p.k), dtype=float)
    m = step_map("positional", p)
    assert np.allclose(a, m.A, rtol=1e-10, atol=1e-10 * np.abs(m.A).max())


@given(params_st, st.integers(0, 2**31 - 1))
def test_closed_form_basin_matches_simulation(p, seed):
    b = basin("positional", p)
    # At w_max = w* exactly (hypothesis likes wfac = 1.0) the widths approach w_max
    # geometrically and a floating-point simulation rounds them onto the strict bound after
    # ~30 steps; in exact arithmetic the closed form is right there (D* > 0: approach from
    # below), so the referee cannot decide that measure-zero boundary.
    assume(abs(p.w_max - b["steady_width"]) > 1e-9 * b["steady_width"])
    rng = np.random.default_rng(seed)
    fp = np.array(b["fixed_point"])
    X = fp + rng.normal(size=(4000, 3)) * [0.05, 0.3, 0.3]
    # an empty basin with D* near 1 empties only after b["steps"] steps (e.g. 89 for
    # _params(2.0, 0.5, 0.9765625, 0.015625, 0.984375)): simulate at least that long
    sim = viable_mask(step_map("positional", p), X, [0.0], [p.w_max], max(80, b["steps"]))
    assert np.array_equal(recoverable("positional", p, X), sim)


def _step2_cut_margin(p, b):
    """Distance (in width, relative to w_max) of the step-2 width bounds from cutting the
    set of steps 0 and 1 (non-empty basin): over that set w_1 covers (0, w_max), and
    w_2 - w* = D* (w_1 - w*), so step 2 cuts iff an end of w_2's range leaves (0, w_max)."""
    w_star, d_star = b["steady_width"], b["eigenvalues"][-1]
    ends = [w_star + d_star * (w1 - w_star) for w1 in (0.0, p.w_max)]
    return min(abs(e - bound) for e in ends for bound in (0.0, p.w_max)) / p.w_max


# HiGHS "Solve error": rows C A^t nearly parallel, with the unobservable direction kept
@example(_params(7.0, 0.75, 0.375, 0.015625, 1.0625))
# w_max = w* (1 - D*) (D* = -1/4): the step-2 lower bound is the step-1 one
@example(_params(2.0, 0.75, 0.375, 0.015625, 1.25))
@given(params_st)
def test_gilbert_tan_steps_match_closed_form(p):
    b = basin("positional", p)
    # w_max = w* exactly: as in test_closed_form_basin_matches_simulation, a rounding of w*
    # decides emptiness (the closed form in double precision, the LP within its tolerance)
    assume(abs(p.w_max - b["steady_width"]) > 1e-9 * b["steady_width"])
    ad = positional_admissible(p)
    assert ad.empty == b["empty"]
    if not b["empty"] and _step2_cut_margin(p, b) < 1e-6:
        # A step-2 bound ties a step-1 bound (hypothesis likes w_max = w* (1 - D*)): it cuts
        # by less than rounding or the LP tolerance, so steps 2 and 3 describe the same set.
        # The closed form's strict (3.45) is then decided by rounding (in the example above
        # its exact margin is 7e-16 of w_max, false, yet true in double precision) and the
        # LP calls a cut below its tolerance redundant.
        assert ad.steps in (2, 3) and b["steps"] in (2, 3)
    else:
        assert ad.steps == b["steps"]


@given(st.floats(-0.95, 0.95), st.floats(-0.95, 0.95), st.floats(-2, 2), st.floats(-2, 2),
       st.floats(0.1, 2.0), st.integers(0, 2**31 - 1))
def test_gilbert_tan_general_map_against_brute_force(l1, l2, c1, c2, ub, seed):
    """A random stable 2-D map with a box on one output: LP set vs 200-step simulation."""
    rng = np.random.default_rng(seed)
    Q = np.linalg.qr(rng.normal(size=(2, 2)))[0]
    A = Q @ np.diag([l1, l2]) @ Q.T
    c = np.array([c1, c2]) * 0.1
    C = np.array([[1.0, 0.5]])
    # a steady output on a bound (e.g. A = I/2, c = (0.05, 0), ub = 0.1): outputs approach it
    # geometrically and the simulation rounds them onto the strict bound (as for w_max = w*)
    y_star = float(C[0] @ np.linalg.solve(np.eye(2) - A, c))
    assume(abs(abs(y_star) - ub) > 1e-9 * ub)
    res = maximal_admissible_set(A, c, C, np.zeros(1), np.array([-ub]), np.array([ub]))
    X = rng.uniform(-3, 3, size=(3000, 2))
    from symgait.walking.maps import AffineMap

    m = AffineMap("test", A, c, C, np.zeros(1), np.zeros((2, 0)), np.zeros((1, 0)), 1.0,
                  ("a", "b"), ("y",), ())
    sim = viable_mask(m, X, [-ub], [ub], 200)
    lp = res.contains(X)
    # points within 1e-7 of a boundary may differ by rounding
    assert np.sum(sim != lp) <= 2


def test_boundary_cases_from_the_strict_inequalities(ds):
    # offset basin at w_max = w*: empty, not the strip (3.25)
    assert ds.expr("corvino2024:D.basin_offset_at_wstar") == sp.false
    # D* = 0 (k = 1/(e^{wT} - 1)): the thesis's recursion divides by zero; ours is finite
    e = WalkingParams().E
    b = basin("positional", WalkingParams(k=1 / (e - 1)))
    assert b["stable"] and not b["empty"] and b["steps"] == 2
    # k = 0 has lambda_3 = -1 (marginal): reported unstable, no basin
    b0 = basin("positional", WalkingParams(k=0.0))
    assert not b0["stable"] and b0["empty"] and b0["steps"] is None
    assert min(b0["eigenvalues"]) == pytest.approx(-1.0)


def test_offset_basin_is_the_strip_and_final_after_one_step():
    p = WalkingParams()
    b = basin("offset", p)
    assert b["steps"] == 1 and not b["empty"]
    (q,) = b["inequalities"]
    # referee: the width of the next step is e^{wT} s + b_z (computed from the numeric map)
    m = step_map("offset_z", p)
    s_lo = (0 - m.d[0]) / m.C[0, 0]
    s_hi = (p.w_max - m.d[0]) / m.C[0, 0]
    assert q["lower"] == pytest.approx(s_lo, rel=1e-12)
    assert q["upper"] == pytest.approx(s_hi, rel=1e-12)
    assert basin("offset", WalkingParams(w_max=0.1))["empty"]


def test_thesis_published_values():
    p = WalkingParams()
    # the captions' step width 0.1 m comes from b_z = 0.0078 m with omega in 1/s
    assert p.steady_width_offset == pytest.approx(0.1, abs=1e-3)
    # k = 0.101 stable, k = 0.193 unstable (Fig 3.3)
    assert basin("positional", WalkingParams(k=0.101))["stable"]
    assert not basin("positional", WalkingParams(k=0.193))["stable"]


def test_errata_found(ds):
    from symgait.walking.model import errata

    found = {e.equation for e in errata(ds)}
    for eq in ("corvino2024:2.6", "corvino2024:3.11", "corvino2024:3.25", "corvino2024:3.26",
               "corvino2024:3.46", "corvino2024:D.Gstar_text", "corvino2024:D.G0_gt_Gstar",
               "corvino2024:3.35b", "corvino2024:D.steps_positional"):
        assert eq in found
    for eq in ("corvino2024:3.9", "corvino2024:3.12", "corvino2024:3.28", "corvino2024:3.47",
               "corvino2024:2.22", "corvino2024:3.40", "corvino2024:3.42"):
        assert eq not in found or eq == "corvino2024:3.12"  # 3.12: only the pole (text)


def test_control_system_is_discrete_with_dt_T():
    import control

    sysd = step_map("positional", WalkingParams()).control_system()
    assert sysd.dt == 0.5
    assert control.isdtime(sysd, strict=True)


def test_import_is_light():
    code = ("import sys, argparse, symgait.walking.model as m; "
            "m.add_cli(argparse.ArgumentParser().add_subparsers()); "
            "print(any(x in sys.modules for x in ('sympy', 'scipy', 'casadi', 'matplotlib')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
