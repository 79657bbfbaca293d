"""Checks of the walkers: derived dynamics, impact maps, fixed points and multipliers.

Referees, each independent of what it checks:

* published values (Garcia et al. 1998) for the simplest walker's gaits and
  its loss of stability by period doubling near ``gamma = 0.015``;
* SciPy ``solve_ivp`` (DOP853, tolerances 1e-13) on equations typed in by
  hand (Garcia's printed equations; the compass in the textbook form of
  Goswami et al.), with the heel strike found by ``solve_ivp``'s event
  location and the impact of the compass from the extended-coordinate impulse
  method (``D (qd+ - qd-) = E^T F, E qd+ = 0``) rather than angular momenta;
  fixed points by ``scipy.optimize.fsolve``, Jacobians by central differences;
* central differences of our own compiled stride map, and the continuous-time
  saltation formula, against the algorithmic-differentiation Jacobian;
* the decay of a perturbation over 30 simulated strides against the spectral
  radius.

The referees themselves are :mod:`symgait.walkers.referees`.
"""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np

from symgait.verify.checks import CheckResult, check
from symgait.walkers.referees import (
    compass_referee_impact,
    compass_referee_rhs,
    referee_gait,
)

MODEL = "walkers"


# ----------------------------------------------------------------- checks
@check(MODEL)
def simplest_published_gait() -> list[CheckResult]:
    """Long- and short-period gaits at gamma = 0.009 against Garcia et al. (1998)."""
    from symgait.walkers import simplest as s
    from symgait.walkers.poincare import find_gait

    out = []
    g = find_gait("simplest", {"gamma": s.PUBLISHED_GAMMA})
    err = max(abs(g.fixed_point[0] - s.PUBLISHED_THETA),
              abs(g.fixed_point[2] - s.PUBLISHED_THETADOT))
    out.append(CheckResult("walkers.simplest.published_fixed_point", MODEL,
                           "long-period gait (theta*, thetadot*) at gamma=0.009 vs Garcia et al. "
                           "1998 (max abs difference)", f"{g.fixed_point[0]:.12f}",
                           f"{s.PUBLISHED_THETA:.12f}", err, 1e-8))
    sg = find_gait("simplest", {"gamma": s.PUBLISHED_GAMMA},
                   s.SHORT_GUESS)
    err = max(abs(sg.fixed_point[0] - s.PUBLISHED_SHORT_THETA),
              abs(sg.fixed_point[2] - s.PUBLISHED_SHORT_THETADOT))
    out.append(CheckResult("walkers.simplest.published_short_gait", MODEL,
                           "short-period gait (theta*, thetadot*) at gamma=0.009 vs Garcia et al.",
                           f"{sg.fixed_point[0]:.12f}", f"{s.PUBLISHED_SHORT_THETA:.12f}",
                           err, 1e-8))
    xs, ev, _ = referee_gait("simplest", sg.params, sg.fixed_point + 1e-5)
    out.append(CheckResult("walkers.simplest.scipy_short_multipliers", MODEL,
                           "short-period gait multipliers, AD vs SciPy DOP853 + central "
                           "differences (max abs difference)", str(np.round(sg.multipliers[:2], 6)),
                           str(np.round(ev[:2], 6)), float(np.max(np.abs(sg.multipliers - ev))),
                           1e-6))
    return out


def _referee_check(model: str, params: dict | None) -> list[CheckResult]:
    from symgait.walkers.poincare import find_gait

    g = find_gait(model, params)
    xs, ev, _ = referee_gait(model, g.params, g.fixed_point + 1e-4)
    out = [CheckResult(f"walkers.{model}.scipy_fixed_point", MODEL,
                       f"{model}: fixed point, compiled RK8 + AD vs SciPy DOP853 on hand-typed "
                       "equations (max abs difference)", str(np.round(g.fixed_point, 8)),
                       str(np.round(xs, 8)), float(np.max(np.abs(g.fixed_point - xs))), 1e-8)]
    out.append(CheckResult(f"walkers.{model}.scipy_multipliers", MODEL,
                           f"{model}: multipliers, AD vs SciPy DOP853 + central differences "
                           "(max abs difference, sorted by modulus)",
                           str(np.round(g.multipliers[:3], 6)), str(np.round(ev[:3], 6)),
                           float(np.max(np.abs(g.multipliers - ev))), 1e-6))
    return out


@check(MODEL)
def simplest_scipy_referee() -> list[CheckResult]:
    """Simplest walker at gamma = 0.009 against SciPy on Garcia's printed equations."""
    return _referee_check("simplest", {"gamma": 0.009})


@check(MODEL)
def compass_scipy_referee() -> list[CheckResult]:
    """Nominal compass gait at 3 deg against SciPy with the impulse-method impact."""
    return _referee_check("compass", None)


def saltation_jacobian(sm: Any, x0: np.ndarray, p: np.ndarray) -> np.ndarray:
    """``DDelta (I - f g_x / (g_x f)) Phi_x`` at the strike from ``x0``: the continuous-time
    saltation formula with the vector field ``f`` (not the discrete step's derivative) and
    the flow's Jacobian ``Phi_x`` at a fixed time (CasADi's functions, evaluated here).

    Parameters
    ----------
    sm : StrideMap
        Compiled stride map of the walker (:func:`symgait.walkers.poincare.stride_map`).
    x0 : numpy.ndarray, shape (n,)
        State just after heel strike.
    p : numpy.ndarray
        Parameter vector (:func:`symgait.walkers.poincare.parameter_vector`).

    Returns
    -------
    numpy.ndarray, shape (n, n)
        Jacobian of the stride map at ``x0``.
    """
    b = sm.strides(np.asarray(x0, dtype=float)[None, :], p, flow_jacobian=True)
    xe, Phi = b.x_minus[0], b.flow_jacobian[0]
    n = len(xe)
    f = np.asarray(sm.casadi["rhs"](xe, p), dtype=float).ravel()
    gx = np.asarray(sm.casadi["guard_dx"](xe, p), dtype=float).ravel()
    D = np.asarray(sm.casadi["impact"](xe, p)[1], dtype=float).reshape(n, n)
    S = np.eye(n) - np.outer(f, gx) / (gx @ f)
    return D @ S @ Phi


def jacobian_checks(model: str, params: dict | None) -> list[CheckResult]:
    """Stride-map Jacobian of a walker's gait against two referees, and the decay of a perturbation.

    Parameters
    ----------
    model : str
        Walker (``simplest``, ``compass`` or ``fivelink``).
    params : dict or None
        Parameter overrides of the gait (None: the defaults).

    Returns
    -------
    list of CheckResult
        ``walkers.<model>.jacobian_fd`` (AD vs central differences),
        ``.saltation`` (vs the saltation formula) and ``.decay`` (30-stride decay
        rate of a 1e-4 perturbation vs the spectral radius).
    """
    from symgait.walkers.poincare import find_gait, parameter_vector, stride_map

    g = find_gait(model, params)
    sm = stride_map(model)
    p = parameter_vector(sm.info, g.params)
    h = 1e-6
    fd = np.column_stack([(sm.step_only(g.fixed_point + h * e, p)[0]
                           - sm.step_only(g.fixed_point - h * e, p)[0]) / (2 * h)
                          for e in np.eye(len(g.fixed_point))])
    salt = saltation_jacobian(sm, g.fixed_point, p)
    out = [
        CheckResult(f"walkers.{model}.jacobian_fd", MODEL,
                    f"{model}: stride-map Jacobian by AD vs central differences of the same map "
                    "(max abs entry difference)", "AD", "central differences, h=1e-6",
                    float(np.max(np.abs(g.jacobian - fd))), 1e-6),
        CheckResult(f"walkers.{model}.saltation", MODEL,
                    f"{model}: AD through the event time vs the saltation formula "
                    "DDelta (I - f g_x / (g_x f)) Phi_x (max abs entry difference)",
                    "implicit-function AD", "saltation matrix",
                    float(np.max(np.abs(g.jacobian - salt))), 1e-6),
    ]
    # decay of a perturbed simulation
    from symgait.walkers.poincare import simulate

    rng = np.random.default_rng(6)
    d0 = rng.standard_normal(len(g.fixed_point))
    d0 *= 1e-4 / np.linalg.norm(d0)
    xs = simulate(model, g.params, g.fixed_point + d0, 30)
    dev = np.linalg.norm(xs - g.fixed_point, axis=1)
    k = np.arange(5, 31)
    slope = np.polyfit(k, np.log(dev[5:]), 1)[0]
    rate = math.exp(slope)
    out.append(CheckResult(f"walkers.{model}.decay", MODEL,
                           f"{model}: decay rate of a 1e-4 perturbation over 30 strides vs the "
                           "spectral radius (relative difference)", g.spectral_radius, rate,
                           abs(rate - g.spectral_radius) / g.spectral_radius, 0.03))
    return out


@check(MODEL)
def simplest_jacobian() -> list[CheckResult]:
    """Simplest walker: AD Jacobian vs differences, saltation, perturbation decay."""
    return jacobian_checks("simplest", {"gamma": 0.009})


@check(MODEL)
def compass_jacobian() -> list[CheckResult]:
    """Compass gait: AD Jacobian vs differences, saltation, perturbation decay."""
    return jacobian_checks("compass", None)


@check(MODEL)
def compass_derived_vs_hand() -> list[CheckResult]:
    """Derived compass dynamics and impact vs the hand forms at random states."""
    from symgait.codegen import compile_function
    from symgait.models import derivation
    from symgait.walkers.compass import PARAMS

    ds = derivation(MODEL)
    f = compile_function(ds.function("walkers_compass_dynamics"))
    imp = compile_function(ds.function("walkers_compass_impact"))
    rng = np.random.default_rng(1)
    e_f = e_i = 0.0
    for _ in range(20):
        p = {"gamma": rng.uniform(0, 0.1), "m_H": rng.uniform(1, 20), "m": rng.uniform(0.5, 10),
             "a": rng.uniform(0.2, 0.8), "b": rng.uniform(0.2, 0.8), "g": 9.81}
        pv = np.array([p[k] for k in PARAMS])
        x = np.concatenate([rng.uniform(-0.5, 0.5, 2), rng.uniform(-2, 2, 2)])
        e_f = max(e_f, float(np.max(np.abs(f(x=x, p=pv)["xdot"][0]
                                           - compass_referee_rhs(x, p)))))
        e_i = max(e_i, float(np.max(np.abs(imp(x=x, p=pv)["xplus"][0]
                                           - compass_referee_impact(x, p)))))
    return [
        CheckResult("walkers.compass.eom_hand", MODEL,
                    "compass xdot: sympy.physics.mechanics vs textbook form, 20 random states "
                    "and parameter sets (max abs difference)", "derived", "hand form", e_f, 1e-9),
        CheckResult("walkers.compass.impact_impulse", MODEL,
                    "compass heel strike: angular momentum balances vs extended-coordinate "
                    "impulse method, 20 random states (max abs difference)", "derived",
                    "impulse method", e_i, 1e-9),
    ]


@check(MODEL)
def simplest_stability_boundary() -> CheckResult:
    """Loss of stability of the simplest walker's gait by period doubling near gamma 0.015."""
    from symgait.walkers.continuation import stability_boundary

    loss = stability_boundary("simplest", 0.012, 0.0165, steps=8, tol=1e-6)
    ok = loss.kind == "period doubling"
    return CheckResult("walkers.simplest.period_doubling", MODEL,
                       "slope where a multiplier of the simplest walker's gait crosses -1 vs "
                       "Garcia et al. (period doubling at gamma ~ 0.015; abs difference)",
                       f"{loss.gamma:.6f} ({loss.kind})", 0.015,
                       abs(loss.gamma - 0.015) if ok else math.inf, 5e-4)


@check(MODEL)
def simplest_scaling() -> CheckResult:
    """theta* ~ C gamma^(1/3) as gamma -> 0 (Garcia et al. 1998): local log-log slope."""
    from symgait.walkers.continuation import continue_gait

    gam = [0.009, 0.003, 1e-3, 3e-4, 1e-4, 5e-5]
    fam = continue_gait("simplest", gam)
    th = np.array([x[0] for x in fam.fixed_points])
    slope = float(np.log(th[-1] / th[-2]) / np.log(gam[-1] / gam[-2]))
    return CheckResult("walkers.simplest.scaling", MODEL,
                       "log-log slope of theta* against gamma at gamma ~ 1e-4 vs the asymptotic "
                       "1/3 (abs difference)", slope, 1 / 3, abs(slope - 1 / 3), 2e-3)


# ------------------------------------------------- estimators against the exact multipliers
@functools.lru_cache(maxsize=4)
def _strides(model: str, M: int, noise: float, reps: int, seed: int) -> tuple:
    from symgait.walkers.truth import walker_data

    return walker_data(model, M, noise=noise, reps=reps, seed=seed)


def _linear_referee(gait, dist: str, reps: int, M: int, seed: int) -> np.ndarray:
    """The linear map ``X_{k+1} = J X_k + e_k`` with the AD Jacobian and the same noise draws."""
    from symgait.walkers.strides import unit_noise

    d = len(gait.fixed_point)
    E = np.stack([unit_noise(dist, np.random.default_rng(seed + r), (M, d)) for r in range(reps)])
    L = np.empty_like(E)
    L[:, 0] = E[:, 0]
    for k in range(1, M):
        L[:, k] = L[:, k - 1] @ gait.jacobian.T + E[:, k]
    return L


@check(MODEL)
def estimators_tiny_noise() -> list[CheckResult]:
    """At noise 1e-7 the walkers' stride data are the linear map with the exact Jacobian (same
    noise draws), every estimator gives the same Jacobian on both, and the Yule-Walker
    estimates of the multipliers with modulus > 0.05 average to the exact ones within 0.05
    (the five-link biped: 4 x 200 strides, its dominant multiplier)."""
    from symgait.floquet.estimators import estimate_jacobian, match_to
    from symgait.walkers.truth import estimates, split_method

    out = []
    sd, seed = 1e-7, 3
    for model, M, reps in (("simplest", 400, 8), ("compass", 400, 8), ("fivelink", 200, 4)):
        D, gait = _strides(model, M, sd, reps, seed)
        L = _linear_referee(gait, "normal", reps, M, seed)
        dev = float(np.abs((D - gait.fixed_point) / sd - L).max() / np.abs(L).max())
        out.append(CheckResult(f"walkers.{model}.strides_linear", MODEL,
                               f"{model}: strides at noise 1e-7 vs the linear map with the AD "
                               "Jacobian driven by the same noise (max relative deviation)",
                               "walker", "linear map", dev, 1e-3))
        worst = 0.0
        for spec in ("yw", "burg", "vaah", "vaah/first-order"):
            method, corr = split_method(spec)
            a = estimate_jacobian(D, method, correction=corr)
            b = estimate_jacobian(L, method, correction=corr)
            worst = max(worst, float(np.abs(a - b).max()))
        # (Jacobians, not eigenvalues: the simplest walker's double zero multiplier makes
        # the eigenvalues of an estimate ill-conditioned, its entries are not)
        out.append(CheckResult(f"walkers.{model}.estimators_linear", MODEL,
                               f"{model}: yw, burg, vaah, vaah/first-order Jacobian estimates on "
                               "walker vs linear-map data (max abs difference)", "walker",
                               "linear map", worst, 1e-3))
        # zero and near-zero multipliers: estimated to O(1/sqrt(M)), see estimator_bias_laws
        nz = np.abs(gait.multipliers) > 0.05
        w = match_to(gait.multipliers, estimates("yw", D)).mean(axis=0)[nz]
        out.append(CheckResult(f"walkers.{model}.estimators_recover", MODEL,
                               f"{model}: mean Yule-Walker multipliers |lambda| > 0.05 "
                               f"({reps} x {M} "
                               "strides, noise 1e-7) vs the exact ones (max abs difference)",
                               str(np.round(w, 3)), str(np.round(gait.multipliers[nz], 3)),
                               float(np.abs(w - gait.multipliers[nz]).max()), 0.05))
    return out


@check(MODEL)
def estimator_bias_laws() -> list[CheckResult]:
    """Compass, 120 replications at noise 1e-5: the bias of the complex multipliers' modulus
    falls like 1/M, the zero multiplier's like 1/sqrt(M) (why the mean modulus shrinks
    slowly); the first-order corrected VAAH estimate of the complex multiplier is less biased
    than Yule-Walker at M = 50 and 100."""
    from symgait.floquet.estimators import match_to
    from symgait.walkers.truth import estimates, multiplier_bias

    D, gait = _strides("compass", 100, 1e-5, 120, 11)
    out = []
    for spec in ("yw", "vaah"):
        b = multiplier_bias(spec, D, gait, (20, 100))
        r_pair, r_zero = float(b[0, 0] / b[1, 0]), float(b[0, -1] / b[1, -1])
        out.append(CheckResult(f"walkers.compass.{spec}_pair_bias_ratio", MODEL,
                               f"compass {spec}: complex-pair modulus bias, M = 20 over M = 100, "
                               "vs the 1/M law (abs difference; > 3 passes)", r_pair, 5.0,
                               abs(r_pair - 5.0), 2.0))
        out.append(CheckResult(f"walkers.compass.{spec}_zero_bias_ratio", MODEL,
                               f"compass {spec}: zero-multiplier modulus bias, M = 20 over "
                               "M = 100, vs the 1/sqrt(M) law (abs difference)", r_zero,
                               5 ** 0.5, abs(r_zero - 5 ** 0.5), 0.9))
    lam = gait.multipliers[0]
    for M in (50, 100):
        e = {s: abs(match_to(gait.multipliers, estimates(s, D[:, :M])).mean(axis=0)[0] - lam)
             for s in ("yw", "vaah/first-order")}
        ratio = float(e["vaah/first-order"] / e["yw"])
        out.append(CheckResult(f"walkers.compass.first_order_vs_yw_M{M}", MODEL,
                               f"compass M = {M}: |mean bias| of the complex multiplier, "
                               "vaah/first-order over yw (passes below 1: error = ratio - 0.01)",
                               ratio, "< 1", max(ratio - 0.01, 0.0), 0.98))
    return out
