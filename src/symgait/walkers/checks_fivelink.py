"""Checks of the five-link biped (hybrid zero dynamics gait), registered under ``walkers``.

Referees: the impact map against the extended-coordinate impulse method on
hand-typed geometry (floating stance foot, numeric mass matrix); the fixed
point and multipliers against SciPy DOP853 with event location, ``fsolve``
and central differences; the AD Jacobian against central differences of the
compiled map and the saltation formula, and a perturbation's decay
(:func:`symgait.walkers.checks.jacobian_checks`); the fixed point against
the impact-invariant posture of the virtual constraints (HZD theory: the
periodic orbit lies on the zero dynamics surface).
"""

from __future__ import annotations

import numpy as np

from symgait.verify.checks import CheckResult, check
from symgait.walkers.referees import complex_step_jac

MODEL = "walkers"


def _points(qe: np.ndarray) -> list[tuple[float, float, np.ndarray, float]]:
    """``(mass, inertia, centre of mass, absolute angle)`` of each segment, hand-typed."""
    from symgait.walkers.fivelink import PHYSICAL as P

    x0, y0, t1, t2, t3, t4, t5 = qe

    def up(a: complex) -> np.ndarray:
        return np.array([-np.sin(a), np.cos(a)])

    def dn(a: complex) -> np.ndarray:
        return -up(a)

    foot = np.array([x0, y0])
    knee = foot + P["l_s"] * up(t1)
    hip = knee + P["l_t"] * up(t2)
    knee2 = hip + P["l_t"] * dn(t4)
    return [(P["m_t"], P["I_t"], foot + (P["l_s"] - P["c_t"]) * up(t1), t1),
            (P["m_f"], P["I_f"], knee + (P["l_t"] - P["c_f"]) * up(t2), t2),
            (P["m_T"], P["I_T"], hip + P["p_T"] * up(t3), t3),
            (P["m_f"], P["I_f"], hip + P["c_f"] * dn(t4), t4),
            (P["m_t"], P["I_t"], knee2 + P["c_t"] * dn(t5), t5)]


def _swing_foot(qe: np.ndarray) -> np.ndarray:
    from symgait.walkers.fivelink import PHYSICAL as P

    x0, y0, t1, t2, _, t4, t5 = qe
    return (np.array([x0, y0]) + P["l_s"] * np.array([-np.sin(t1), np.cos(t1)])
            + P["l_t"] * np.array([-np.sin(t2), np.cos(t2)])
            + P["l_t"] * np.array([np.sin(t4), -np.cos(t4)])
            + P["l_s"] * np.array([np.sin(t5), -np.cos(t5)]))


def referee_impact(x: np.ndarray) -> np.ndarray:
    """Heel strike by the extended-coordinate impulse method (Grizzle et al. 2001).

    Extended coordinates ``(x0, y0, th1..th5)`` with the stance foot free;
    ``M_e (qd+ - qd-) = E^T F``, ``E qd+ = 0`` (``E``: Jacobian of the swing
    foot); then relabelling.  Mass matrix from the centre-of-mass Jacobians.

    Parameters
    ----------
    x : numpy.ndarray, shape (10,)
        State just before heel strike: 5 angles [rad], 5 rates [rad/s].

    Returns
    -------
    numpy.ndarray, shape (10,)
        State just after, legs relabelled.
    """
    q, qd = np.asarray(x[:5], float), np.asarray(x[5:], float)
    qe = np.concatenate([[0.0, 0.0], q])
    Me = np.zeros((7, 7))
    for i in range(5):
        m, inertia = _points(qe)[i][:2]
        J = complex_step_jac(lambda z, i=i: _points(z)[i][2], qe)
        Me += m * J.T @ J
        Me[2 + i, 2 + i] += inertia
    E = complex_step_jac(_swing_foot, qe)
    K = np.block([[Me, -E.T], [E, np.zeros((2, 2))]])
    sol = np.linalg.solve(K, np.concatenate([Me @ np.concatenate([[0.0, 0.0], qd]), [0, 0]]))
    qdp = sol[2:7]
    R = [4, 3, 2, 1, 0]
    return np.concatenate([q[R], qdp[R]])


@check(MODEL)
def fivelink_impact() -> CheckResult:
    """Derived impact map (angular momentum balances) vs the impulse method."""
    from symgait.walkers.fivelink import open_loop

    rng = np.random.default_rng(5)
    err = 0.0
    for _ in range(5):
        a, b = rng.uniform(0.1, 0.3), rng.uniform(0.0, 0.15)
        q = np.array([-a - b, -a + b, rng.uniform(-0.2, 0.1), a + b, a - b])
        x = np.concatenate([q, rng.standard_normal(5)])
        ours = np.asarray(open_loop()["impact"](x)).ravel()
        err = max(err, float(np.max(np.abs(ours - referee_impact(x)))))
    return CheckResult("walkers.fivelink.impact_impulse", MODEL,
                       "five-link heel strike: angular-momentum balances vs the extended-"
                       "coordinate impulse method on hand-typed geometry (5 random pre-impact "
                       "states, max abs difference)", "momentum balances", "impulse method",
                       err, 1e-10)


@check(MODEL)
def fivelink_scipy_referee() -> list[CheckResult]:
    """Gait of the five-link biped: compiled RK8 + AD vs SciPy DOP853 + differences."""
    from symgait.walkers.poincare import find_gait
    from symgait.walkers.referees import referee_gait

    g = find_gait("fivelink")
    xs, ev, T = referee_gait("fivelink", g.params, g.fixed_point + 1e-4, tol=1e-12)
    return [
        CheckResult("walkers.fivelink.scipy_fixed_point", MODEL,
                    "fivelink: fixed point, compiled RK8 + AD Newton vs SciPy DOP853 + fsolve "
                    "(max abs difference)", str(np.round(g.fixed_point[5:], 8)),
                    str(np.round(xs[5:], 8)), float(np.max(np.abs(g.fixed_point - xs))), 1e-7),
        CheckResult("walkers.fivelink.scipy_period", MODEL,
                    "fivelink: stride time, RK8 + Newton event vs DOP853 event location",
                    g.period, T, abs(g.period - T), 1e-8),
        CheckResult("walkers.fivelink.scipy_multipliers", MODEL,
                    "fivelink: multipliers, AD vs SciPy DOP853 + central differences (max abs "
                    "difference, sorted by modulus)", str(np.round(g.multipliers[:3], 6)),
                    str(np.round(ev[:3], 6)), float(np.max(np.abs(g.multipliers - ev))), 1e-5),
    ]


@check(MODEL)
def fivelink_jacobian() -> list[CheckResult]:
    """AD Jacobian vs central differences and the saltation formula; perturbation decay."""
    from symgait.walkers.checks import jacobian_checks

    return jacobian_checks("fivelink", None)


@check(MODEL)
def fivelink_zero_dynamics() -> CheckResult:
    """The fixed point's posture is the relabelled design posture (HZD impact invariance)."""
    from symgait.walkers.fivelink import RELABEL, q_minus
    from symgait.walkers.poincare import find_gait

    g = find_gait("fivelink")
    qp = np.array(RELABEL, float) @ q_minus()
    return CheckResult("walkers.fivelink.hzd_posture", MODEL,
                       "fivelink: posture after heel strike at the fixed point vs the relabelled "
                       "pre-impact posture of the virtual constraints (max abs difference; "
                       "small because the outputs decay during the stride)",
                       str(np.round(g.fixed_point[:5], 8)), str(np.round(qp, 8)),
                       float(np.max(np.abs(g.fixed_point[:5] - qp))), 1e-6)


def zero_dynamics_multiplier() -> tuple[float, float]:
    """Fixed point ``s'+`` and multiplier of the restricted (zero dynamics) Poincaré map.

    On the surface ``y = 0`` the posture is ``q(s)`` and ``qd = q'(s) s'``; the
    unactuated combination ``B_perp (M qdd + h) = 0`` (``B_perp B = 0``) gives
    the one-degree-of-freedom zero dynamics ``s'' = -B_perp (M q'' s'^2 + h) /
    (B_perp M q')``, integrated by SciPy from ``s = 0`` to ``s = 1``; the impact
    maps ``s'-`` to ``s'+``.  Its derivative at the fixed point (a 1-D map, so
    the derivative is invariant under the change of variable) is the multiplier
    that HZD theory predicts for the full-order map.
    """
    from scipy.integrate import solve_ivp
    from scipy.optimize import brentq

    from symgait.walkers import fivelink as fl
    from symgait.walkers.hzd import bezier

    ol, d = fl.open_loop(), fl.design()
    H, c = np.array(fl.H0, float), np.array(fl.C_PHASE)
    A = np.vstack([H, c])
    dth = d["theta_minus"] - d["theta_plus"]
    Bp = np.linalg.svd(ol["B"].T)[2][-1]  # left null vector of B

    def pieces(s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        hd, h1, h2 = bezier(d["alpha"], s)
        q = np.linalg.solve(A, np.concatenate([np.ravel(hd), [d["theta_plus"] + dth * s]]))
        return (q, np.linalg.solve(A, np.concatenate([np.ravel(h1), [dth]])),
                np.linalg.solve(A, np.concatenate([np.ravel(h2), [0.0]])))

    def rhs(t: float, z: np.ndarray) -> np.ndarray:
        s, sd = z
        q, q1, q2 = pieces(s)
        M = np.asarray(ol["M"](q))
        h = np.asarray(ol["h"](q, q1 * sd)).ravel()
        return np.array([sd, -Bp @ (M @ q2 * sd ** 2 + h) / (Bp @ M @ q1)])

    def end(t: float, z: np.ndarray) -> float:
        return z[0] - 1.0

    end.terminal = True  # type: ignore[attr-defined]
    q_m, q1_m, _ = pieces(1.0)

    def rho(sd0: float) -> float:
        sol = solve_ivp(rhs, (0.0, 5.0), [0.0, sd0], events=end, method="DOP853",
                        rtol=1e-12, atol=1e-12)
        sdm = sol.y_events[0][0][1]
        xp = np.asarray(ol["impact"](np.concatenate([q_m, q1_m * sdm]))).ravel()
        return float(c @ xp[5:]) / dth

    sd_star = brentq(lambda v: rho(v) - v, 2.0, 4.0, xtol=1e-13)
    h = 1e-5
    return sd_star, (rho(sd_star + h) - rho(sd_star - h)) / (2 * h)


@check(MODEL)
def fivelink_hzd_multiplier() -> list[CheckResult]:
    """Dominant multiplier and gait speed vs the restricted map of the zero dynamics."""
    from symgait.walkers import fivelink as fl
    from symgait.walkers.poincare import find_gait

    g = find_gait("fivelink")
    sd_star, lam = zero_dynamics_multiplier()
    d = fl.design()
    sd_full = float(np.array(fl.C_PHASE) @ g.fixed_point[5:]) / (d["theta_minus"]
                                                                   - d["theta_plus"])
    return [
        CheckResult("walkers.fivelink.hzd_speed", MODEL,
                    "fivelink: phase rate s'+ at the fixed point vs the fixed point of the "
                    "zero dynamics' restricted Poincaré map (SciPy, 1 DOF)", sd_full, sd_star,
                    abs(sd_full - sd_star), 1e-7),
        CheckResult("walkers.fivelink.hzd_multiplier", MODEL,
                    "fivelink: dominant multiplier (AD, full 10-state map) vs the derivative of "
                    "the zero dynamics' restricted Poincaré map (HZD theory)",
                    float(g.multipliers[0].real), lam, abs(g.multipliers[0] - lam), 1e-7),
    ]


@check(MODEL)
def fivelink_fold() -> list[CheckResult]:
    """Uphill the five-link gait ends in a fold: the leading multiplier tends to +1 at the end,
    and just inside it a second, unstable gait exists (Newton from the stable one along the
    critical eigenvector), closer to the stable one the nearer the fold (saddle-node)."""
    from symgait.walkers.continuation import continue_gait, fold_partner, stability_boundary
    from symgait.walkers.poincare import find_gait

    loss = stability_boundary("fivelink", 0.0, -0.06, steps=13, tol=1e-6)
    out = [CheckResult("walkers.fivelink.fold", MODEL,
                       f"fivelink: loss of stability uphill at gamma = {loss.gamma:.6f} is a fold "
                       "(|leading multiplier - 1| at the end, passes < 0.01)", loss.kind,
                       "fold", abs(loss.multiplier - 1) if loss.kind == "fold" else 1.0, 0.01)]
    dist = []
    x1 = continue_gait("fivelink", np.linspace(0.0, loss.gamma + 0.006, 10)).fixed_points[-1]
    for off in (0.006, 0.0015):
        g1 = find_gait("fivelink", {"gamma": loss.gamma + off}, x1)
        x1 = g1.fixed_point
        g2 = fold_partner("fivelink", g1)
        if g2 is None:
            out.append(CheckResult(f"walkers.fivelink.fold_partner_{off}", MODEL,
                                   "fivelink: unstable partner gait near the fold", "none found",
                                   "exists", 1.0, 0.5))
            continue
        dist.append(float(np.abs(g2.fixed_point - x1).max()))
        out.append(CheckResult(f"walkers.fivelink.fold_partner_{off}", MODEL,
                               f"fivelink at {off} rad inside the fold: stable gait |lambda| = "
                               f"{g1.spectral_radius:.4f} and a second gait with |lambda| = "
                               f"{g2.spectral_radius:.4f} (stable < 1 < unstable; error: by "
                               "how much that fails)", "stable + unstable",
                               "saddle-node pair",
                               max(g1.spectral_radius - 1, 1 - g2.spectral_radius, 0.0), 1e-12))
    if len(dist) == 2:
        ratio = dist[0] / dist[1]
        out.append(CheckResult("walkers.fivelink.fold_sqrt_law", MODEL,
                               "fivelink: separation of the pair at 0.006 over 0.0015 inside "
                               "the fold vs the saddle-node law sqrt(4) = 2 (abs difference)",
                               ratio, 2.0, abs(ratio - 2.0), 0.2))
    return out


@check(MODEL)
def fivelink_downhill_grazing() -> list[CheckResult]:
    """Downhill the five-link family ends at a grazing heel strike: the swing foot's approach
    speed at the strike falls towards zero along the family; SciPy's event location on the
    same closed-loop field gives the same speed at the last gait found."""
    from symgait.walkers.continuation import continue_gait, family_end, strike_rate
    from symgait.walkers.poincare import find_gait
    from symgait.walkers.referees import scipy_stride

    fam = continue_gait("fivelink", np.linspace(0.0, 0.006, 7))
    level = strike_rate("fivelink", find_gait("fivelink"))
    end = family_end("fivelink", fam.gamma[-1], 0.008, fam.fixed_points[-1], tol=1e-5,
                     reference_rate=level)
    out = [CheckResult("walkers.fivelink.downhill_end", MODEL,
                       f"fivelink: the downhill family ends at gamma = {end.gamma:.5f} by grazing "
                       f"(strike rate {end.strike_rate:.4f} m/s vs {level:.4f} on level ground; "
                       f"extrapolated zero at {end.gamma_graze:.5f}; error: rate ratio, passes "
                       "< 0.5)", end.kind, "grazing",
                       end.strike_rate / end.strike_rate_start if end.kind == "grazing" else 1.0,
                       0.5)]
    P = scipy_stride("fivelink", end.gait.params, 1e-12)
    _, _, ye = P(end.gait.fixed_point)
    h = 1e-6
    fe = P.rhs(0.0, ye)
    rate = (P.guard(0.0, ye + h * fe) - P.guard(0.0, ye - h * fe)) / (2 * h)
    out.append(CheckResult("walkers.fivelink.downhill_strike_rate", MODEL,
                           "fivelink at the downhill end: strike rate dg/dt, RK8 event (AD) vs "
                           "SciPy DOP853 event + central difference along the flow (abs "
                           "difference)", end.strike_rate, rate, abs(end.strike_rate - rate),
                           1e-4))
    return out


@check(MODEL)
def fivelink_ipopt_design() -> list[CheckResult]:
    """IPOPT design of the mid-stride virtual constraint (same step and speed): it converges,
    lowers the torque cost, and the full 10-state closed loop under the optimised design
    has the gait, torques and multiplier that the zero dynamics predicted."""
    from symgait.walkers.gaitopt import LIMITS, full_order_gait, optimise

    r = optimise()
    hand, opt = r["hand"], r["optimal"]
    gait, cmp = full_order_gait(r["mid"])
    full, pred = cmp["full"], cmp["predicted"]
    ratio = opt["cost"] / hand["cost"]
    return [
        CheckResult("walkers.fivelink.ipopt_converged", MODEL,
                    f"fivelink design by IPOPT: return status (cost {opt['cost']:.1f} vs hand "
                    f"{hand['cost']:.1f} (N m)^2 s / m, max |u| {opt['u_max']:.1f} vs "
                    f"{hand['u_max']:.1f} N m; error: cost ratio, passes < 1)", r["status"],
                    "Solve_Succeeded", ratio if r["status"] == "Solve_Succeeded" else 9.9, 1.0),
        CheckResult("walkers.fivelink.ipopt_full_multiplier", MODEL,
                    "fivelink, optimised design: dominant multiplier of the full 10-state stride "
                    "map (AD) vs the zero dynamics' delta^2 Phi optimised on", full["multiplier"],
                    pred["multiplier"], abs(full["multiplier"] - pred["multiplier"]), 1e-7),
        CheckResult("walkers.fivelink.ipopt_full_cost", MODEL,
                    "fivelink, optimised design: torque cost of the simulated full-order stride vs "
                    "IPOPT's objective on the zero dynamics (relative difference)", full["cost"],
                    pred["cost"], abs(full["cost"] / pred["cost"] - 1), 1e-3),
        CheckResult("walkers.fivelink.ipopt_full_period", MODEL,
                    "fivelink, optimised design: stride time of the full-order gait vs the "
                    "hand design's (the speed constraint)", full["period"], hand["period"],
                    abs(full["period"] - hand["period"]), 1e-6),
        CheckResult("walkers.fivelink.ipopt_full_torque", MODEL,
                    f"fivelink, optimised design: max |u| of the full-order stride vs the "
                    f"prediction (limit {LIMITS['u_max']:g} N m)", full["u_max"], pred["u_max"],
                    abs(full["u_max"] - pred["u_max"]), 1e-3),
        CheckResult("walkers.fivelink.ipopt_limits", MODEL,
                    "fivelink, optimised design on the full-order stride: worst violation of "
                    f"the limits (|u| <= {LIMITS['u_max']:g} N m, mid-stride clearance >= "
                    f"{LIMITS['clearance']:g} m) and of the clearance envelope on the zero "
                    "dynamics (m or N m; 0 = all met)", "limits met", "full-order stride",
                    max(full["u_max"] - LIMITS["u_max"], LIMITS["clearance"] - full["clearance"],
                        -opt["margin_min"], 0.0), 1e-4),
        CheckResult("walkers.fivelink.hzd_multiplier_invariance", MODEL,
                    "fivelink: zero-dynamics multiplier of the optimised vs the hand design "
                    "(HZD: delta_zero^2 depends only on the impact posture and velocity, not "
                    "on the mid-stride shape)", opt["multiplier"], hand["multiplier"],
                    abs(opt["multiplier"] - hand["multiplier"]), 1e-7),
    ]
