"""Checks of the standing biped: closed forms against independent numeric referees."""

from __future__ import annotations

import functools

import numpy as np

from symgait.verify.checks import CheckResult, check

MODEL = "standing"


@functools.cache
def _phase_grid_results(p) -> tuple:  # noqa: ANN001 - a StandingParams
    """Closed form and referee (with binding constraints) on the 400 x 400 phase grid of
    ``p``, once per process (the grid and Table 3.4 checks share it)."""
    from symgait.standing.bounds import torque_bounds
    from symgait.standing.referees import feasible_interval
    from symgait.standing.regions import phase_grid

    T, TD = phase_grid(p, 400, 400)
    b = torque_bounds(T.ravel(), TD.ravel(), p)
    return b, feasible_interval(b.theta, b.thetadot, p, binding=True)


def _compare_intervals(cid: str, what: str, params, theta=None, thetadot=None,  # noqa: ANN001
                       ) -> list[CheckResult]:
    """Closed form vs referee at the states given, or on the phase grid of ``params``."""
    from symgait.standing.bounds import torque_bounds
    from symgait.standing.referees import feasible_interval

    if theta is None:
        b, (lo, up, feas, _, _) = _phase_grid_results(params)
    else:
        b = torque_bounds(theta, thetadot, params)
        lo, up, feas = feasible_interval(b["theta"], b["thetadot"], params)
    scale = np.maximum(1.0, np.maximum(np.abs(np.where(np.isfinite(up), up, 0)),
                                       np.abs(np.where(np.isfinite(lo), lo, 0))))
    tie = np.abs(np.where(np.isfinite(up - lo), up - lo, np.inf)) <= 1e-9 * scale
    mismatch = int(np.sum((b["controllable"] != feas) & ~tie))
    both = feas & b["controllable"]
    err = 0.0
    for mine, ref in ((b["tau_lower"], lo), (b["tau_upper"], up)):
        fin = both & np.isfinite(ref) & np.isfinite(mine)
        if fin.any():
            err = max(err, float(np.max(np.abs(mine[fin] - ref[fin]) / scale[fin])))
        inf_mismatch = both & (np.isfinite(ref) != np.isfinite(mine))
        mismatch += int(inf_mismatch.sum())
    n = len(b["theta"])
    return [
        CheckResult(f"{cid}.classification", MODEL,
                    f"{what}: controllable/uncontrollable, closed form vs feasible interval of "
                    f"the numeric constraint functions ({n} states; mismatches)",
                    int(b["controllable"].sum()), int(feas.sum()), float(mismatch), 0.0),
        CheckResult(f"{cid}.bounds", MODEL,
                    f"{what}: tau_lower, tau_upper closed form vs numeric (max relative error)",
                    "closed form", "referee", err, 1e-9),
    ]


@check(MODEL)
def grid_table33() -> list[CheckResult]:
    """Table 3.3 on a 400 x 400 grid of (theta, thetadot), plus theta = 0 exactly."""
    from symgait.standing.params import StandingParams
    from symgait.standing.regions import phase_grid

    p = StandingParams.table33()
    T, TD = phase_grid(p)
    th = np.concatenate([T.ravel(), np.zeros(400)])
    td = np.concatenate([TD.ravel(), np.linspace(-4, 4, 400)])
    return _compare_intervals("standing.grid.table33", "Table 3.3, 400x400 grid", p, th, td)


@check(MODEL)
def grid_families() -> list[CheckResult]:
    """The parameter families of Figs 3.2-3.7 on 400 x 400 grids."""
    from symgait.standing.regions import parameter_families

    out = []
    for fam, members in parameter_families(dense=True).items():
        for value, p in members:
            out += _compare_intervals(f"standing.grid.{fam}={value:g}",
                                      f"{fam}{'/H' if fam != 'mu' else ''} = {value:g}", p)
    return out


@check(MODEL)
def full_angle_range() -> list[CheckResult]:
    """All angles |theta| < pi/2 (beyond +-theta*), 400 x 400, Table 3.3 and mu = 0.15."""
    from symgait.standing.params import StandingParams

    out = []
    for mu in (0.5, 0.15):
        p = StandingParams.table33(mu=mu)
        T, TD = np.meshgrid(np.linspace(-1.5, 1.5, 400), np.linspace(-4, 4, 400))
        out += _compare_intervals(f"standing.grid.full_range.mu={mu:g}",
                                  f"|theta| <= 1.5 rad, mu = {mu:g}", p, T.ravel(), TD.ravel())
    return out


@check(MODEL)
def singular_states() -> list[CheckResult]:
    """theta = 0 and +-theta* exactly: finite limiting answers, no NaN (3.6, 3.11, 3.33-3.35)."""
    from symgait.standing.bounds import torque_bounds
    from symgait.standing.params import StandingParams
    from symgait.standing.referees import constraint_values

    out = []
    for mu in (0.15, 0.5, 1.0):
        p = StandingParams.table33(mu=mu)
        td = np.linspace(-4, 4, 401)
        for name, th0, key in (("0", 0.0, "lift"), ("theta*", p.theta_star, "slip_posterior"),
                               ("-theta*", -p.theta_star, "slip_anterior")):
            th = np.full_like(td, th0)
            b = torque_bounds(th, td, p)
            nan = sum(int(np.isnan(b[k]).sum()) for k in b.keys()
                      if isinstance(b[k], np.ndarray) and b[k].dtype.kind == "f")
            # referee: the constraint value does not depend on tau here; its sign decides
            g = constraint_values(th, td, 0.0, p)[key]
            g1 = constraint_values(th, td, 1000.0, p)[key]
            indep = float(np.max(np.abs(g1 - g)) / max(1.0, float(np.max(np.abs(g)))))
            holds = g >= 0
            predicted = np.isneginf(b[f"tau_{key}"]) & (b[f"side_{key}"] == 0)
            wrong = int(np.sum(predicted != holds))
            out.append(CheckResult(
                f"standing.singular.{key}@theta={name}.mu={mu:g}", MODEL,
                f"theta = {name}, mu = {mu:g}: {key} is tau-free (slope {indep:.1e}); the "
                "velocity condition (satisfied where the bound is -inf) vs the constraint's sign; "
                "NaN count added", int(predicted.sum()), int(holds.sum()),
                float(wrong + nan), 0.0))
            near = torque_bounds(th + 1e-9, td, p)
            fin = b["controllable"] & near["controllable"]
            err = float(np.max(np.abs(near["tau_lower"][fin] - b["tau_lower"][fin])
                               + np.abs(near["tau_upper"][fin] - b["tau_upper"][fin]),
                               initial=0.0))
            out.append(CheckResult(
                f"standing.singular.limit@theta={name}.mu={mu:g}", MODEL,
                f"theta = {name}, mu = {mu:g}: combined bounds equal their limit from theta + 1e-9 "
                "(max abs difference, N m)", "at theta", "theta + 1e-9", err, 1e-5))
    return out


@check(MODEL)
def brute_force_and_lp() -> list[CheckResult]:
    """Random states: closed-form bounds vs a dense torque scan and vs HiGHS linear programming."""
    from symgait.standing.bounds import torque_bounds
    from symgait.standing.referees import brute_force_interval, linprog_interval
    from symgait.standing.regions import parameter_families

    rng = np.random.default_rng(2007)
    members = [p for fam in parameter_families().values() for _, p in fam]
    err_bf, err_lp, mism, n = 0.0, 0.0, 0, 0
    for p in members:
        th = rng.uniform(-p.theta_star, p.theta_star, 12)
        td = rng.uniform(-3.5, 3.5, 12)
        b = torque_bounds(th, td, p)
        for i in range(len(th)):
            lo, hi, ok = brute_force_interval(th[i], td[i], p, n=60_001)
            llo, lhi, lok = linprog_interval(th[i], td[i], p)
            n += 1
            width = abs(b["tau_upper"][i] - b["tau_lower"][i])
            if ok != bool(b["controllable"][i]) and width > 0.2:
                mism += 1
            if lok != bool(b["controllable"][i]):
                mism += 1
            if ok and b["controllable"][i]:
                err_bf = max(err_bf, abs(lo - b["tau_lower"][i]), abs(hi - b["tau_upper"][i]))
            if lok and b["controllable"][i]:
                err_lp = max(err_lp, abs(llo - b["tau_lower"][i]) / max(1, abs(llo)),
                             abs(lhi - b["tau_upper"][i]) / max(1, abs(lhi)))
    step = 6000.0 / 60_000
    return [
        CheckResult("standing.bruteforce.classification", MODEL,
                    f"{n} random states over the families: controllability, closed form vs torque "
                    "scan and LP (mismatches)", "closed form", "scan/LP", float(mism), 0.0),
        CheckResult("standing.bruteforce.bounds", MODEL,
                    f"bounds vs a torque scan with step {step:g} N m (max abs error, N m)",
                    "closed form", "scan", err_bf, step),
        CheckResult("standing.linprog.bounds", MODEL,
                    "bounds vs scipy HiGHS min/max tau (max relative error)",
                    "closed form", "linprog", err_lp, 1e-7),
    ]


@check(MODEL)
def mechanics_vs_simulation() -> list[CheckResult]:
    """Lagrange EoM and Newton ankle force vs a simulated trajectory; SymPy vs NumPy mechanics."""
    import sympy as sp
    from scipy.integrate import solve_ivp

    from symgait.models import derivation
    from symgait.standing import symbols as S
    from symgait.standing.dynamics import ground_reactions
    from symgait.standing.params import StandingParams

    ds = derivation("standing")
    p = StandingParams.table33()
    subs = S.param_subs(p)
    tdd_expr = sp.solve(sp.Eq(S.tau, ds.expr("tau_eom")), S.thetaddot)[0]
    tau0 = 0.3 * p.m * p.g * p.r  # a constant torque
    f = sp.lambdify((S.theta, S.thetadot), tdd_expr.subs(subs).subs(S.tau, tau0))
    sol = solve_ivp(lambda t, y: [y[1], f(y[0], y[1])], (0, 0.6), [0.05, 0.0], rtol=1e-12,
                    atol=1e-12, dense_output=True)
    t = np.linspace(0.05, 0.55, 41)
    th, td = sol.sol(t)
    # energy balance with the torque's work: 1/2 M td^2 + m g r cos th + tau0 th = const
    E = 0.5 * p.M * td**2 + p.m * p.g * p.r * np.cos(th) + tau0 * th
    e_err = float(np.ptp(E) / abs(E[0]))
    # ankle force from the simulated centre-of-mass acceleration (finite differences)
    h = 1e-4
    pos = lambda tt: p.r * np.array([np.sin(sol.sol(tt)[0]), np.cos(sol.sol(tt)[0])])  # noqa: E731
    acc = (pos(t + h) - 2 * pos(t) + pos(t - h)) / h**2
    fax = sp.lambdify((S.theta, S.thetadot, S.thetaddot), ds.expr("F_ax").subs(subs))
    fay = sp.lambdify((S.theta, S.thetadot, S.thetaddot), ds.expr("F_ay").subs(subs))
    tdd = np.array([f(a, b) for a, b in zip(th, td, strict=True)])
    # the pendulum pushes on the foot with -(m a + m g y)
    ref_x = -(p.m * acc[0])
    ref_y = -(p.m * acc[1] + p.m * p.g)
    f_err = float(max(np.max(np.abs(fax(th, td, tdd) - ref_x)),
                      np.max(np.abs(fay(th, td, tdd) - ref_y))) / (p.m * p.g))
    # SymPy ground reactions and COP vs the independent NumPy mechanics
    rng = np.random.default_rng(1)
    n = 200
    th_r, td_r, tau_r = rng.uniform(-0.9, 0.9, n), rng.uniform(-3, 3, n), rng.uniform(-300, 300, n)
    sub_dd = {S.thetaddot: tdd_expr}
    fgx = sp.lambdify((S.theta, S.thetadot, S.tau), ds.expr("F_gx").subs(sub_dd).subs(subs))
    fgy = sp.lambdify((S.theta, S.thetadot, S.tau), ds.expr("F_gy").subs(sub_dd).subs(subs))
    xc = sp.lambdify((S.F_gx, S.F_gy, S.tau), ds.expr("x_cop").subs(subs))
    gx, gy, x_ref = ground_reactions(th_r, td_r, tau_r, p)
    a_gx, a_gy = fgx(th_r, td_r, tau_r), fgy(th_r, td_r, tau_r)
    ok = gy > 0
    r_err = float(max(np.max(np.abs(a_gx - gx)), np.max(np.abs(a_gy - gy))) / (p.m * p.g))
    x_err = float(np.max(np.abs(xc(a_gx[ok], a_gy[ok], tau_r[ok]) - x_ref[ok])))
    return [
        CheckResult("standing.mechanics.energy", MODEL, "(3.1a) simulated with constant torque: "
                    "energy balance (relative drift)", "conserved", e_err, e_err, 1e-9),
        CheckResult("standing.mechanics.ankle_force", MODEL, "(3.1b, c) vs m a + m g from the "
                    "simulated centre of mass (finite differences; error / m g)", "derived",
                    "simulated", f_err, 1e-5),
        CheckResult("standing.mechanics.ground_reactions", MODEL, "(3.3b, c) SymPy vs NumPy "
                    "Newton-Euler (200 random states; error / m g)", "SymPy", "NumPy", r_err,
                    1e-12),
        CheckResult("standing.mechanics.cop", MODEL, "(3.4d) SymPy vs NumPy moment balance "
                    "(max abs error, m)", "SymPy", "NumPy", x_err, 1e-10),
    ]


@check(MODEL)
def critical_values() -> list[CheckResult]:
    """theta*, thetadot_cr1, thetadot_cr2 and theta_tilde vs numeric roots of the referee."""
    from scipy.optimize import brentq

    from symgait.models import derivation
    from symgait.standing.bounds import torque_bounds
    from symgait.standing.params import StandingParams
    from symgait.standing.referees import constraint_lines, critical_velocity

    err_star, err_cr1, err_cr2, err_tt = 0.0, 0.0, 0.0, 0.0
    for mu, I_scale in ((0.15, 1.0), (0.5, 1.0), (1.0, 1.0), (0.5, 0.5), (0.5, 2.0)):
        base = StandingParams.table33()
        p = base.replace(mu=mu, I=base.I * I_scale)
        star = brentq(lambda t, p=p: constraint_lines(t, 0.0, p)[0][..., 1], 0.2, 1.5,
                      xtol=1e-15)
        err_star = max(err_star, abs(star - p.theta_star))
        th = np.linspace(-0.9, 0.9, 7) * p.theta_star
        b = torque_bounds(th, 0.0, p)
        cr1 = critical_velocity(th, p, ("slip_posterior", "slip_anterior"))
        cr2 = critical_velocity(th, p, ("cop_heel", "cop_toe"))
        err_cr1 = max(err_cr1, float(np.max(np.abs(cr1 - b["thetadot_cr1"]) / cr1)))
        err_cr2 = max(err_cr2, float(np.max(np.abs(cr2 - b["thetadot_cr2"]) / cr2)))
        # the crossing of the two critical velocities (themselves checked just above)
        tt_num = brentq(lambda t, p=p: float(np.diff(np.concatenate([
            torque_bounds(t, 0.0, p)[k] for k in ("thetadot_cr1", "thetadot_cr2")]))[0]),
            -0.2, -1e-6, xtol=1e-15)
        err_tt = max(err_tt, abs(_theta_tilde(derivation("standing"), p) - tt_num))
    return [
        CheckResult("standing.theta_star", MODEL, "(3.10) theta* vs root of the numeric "
                    "posterior-slip slope (5 parameter sets; abs error, rad)", "atan(1/mu)",
                    "brentq", err_star, 1e-12),
        CheckResult("standing.thetadot_cr1", MODEL, "(3.11c) vs largest |thetadot| with a "
                    "non-empty friction interval (35 states, bisection; relative error)",
                    "closed", "bisection", err_cr1, 1e-9),
        CheckResult("standing.thetadot_cr2", MODEL, "(3.23b) vs largest |thetadot| with a "
                    "non-empty COP interval (35 states, bisection; relative error)", "closed",
                    "bisection", err_cr2, 1e-9),
        CheckResult("standing.theta_tilde", MODEL, "(A5) vs the root of cr2 - cr1 (5 "
                    "parameter sets; abs error, rad)", "closed", "brentq", err_tt, 1e-10),
    ]
    # (the printed theta_tilde = 0.52 deg is not checked here: it is what I = m L^2/12 was
    # inferred from, see docs/standing.md)


def _theta_tilde(ds, p) -> float:
    import sympy as sp

    from symgait.standing import symbols as S

    subs = S.param_subs(p)
    return float(sp.N(ds.expr("theta_tilde").subs(subs)))


@check(MODEL)
def table_3_2_logic() -> list[CheckResult]:
    """Table 3.2 (gravity and friction) case logic vs the numeric gravity+friction interval."""
    import sympy as sp

    from symgait.models import derivation
    from symgait.standing import symbols as S
    from symgait.standing.params import StandingParams
    from symgait.standing.referees import NAMES, constraint_lines

    ds = derivation("standing")
    mism, err, n = 0, 0.0, 0
    for mu in (0.15, 0.5, 1.0):
        p = StandingParams.table33(mu=mu)
        subs = S.param_subs(p)
        tab = ds.expr("table_3_2").subs(subs)
        f = sp.lambdify((S.theta, S.thetadot), list(tab), modules="numpy")
        th = np.concatenate([np.linspace(-1.5, 1.5, 61), [p.theta_star, -p.theta_star]])
        td = np.linspace(-4, 4, 41)
        T, TD = np.meshgrid(th, td)
        T, TD = T.ravel(), TD.ravel()
        A, B = constraint_lines(T, TD, p)
        idx = [NAMES.index(k) for k in ("lift", "slip_posterior", "slip_anterior")]
        A, B = A[:, idx], B[:, idx]
        reg = np.abs(A) > 1e-12 * p.m * p.r / p.M
        with np.errstate(divide="ignore", invalid="ignore"):
            root = -B / np.where(reg, A, 1)
        lo = np.max(np.where(reg & (A > 0), root, -np.inf), axis=1)
        up = np.min(np.where(reg & (A < 0), root, np.inf), axis=1)
        feas = np.all(reg | (B >= 0), axis=1) & (lo <= up)
        with np.errstate(all="ignore"):
            tl, tu = (np.broadcast_to(np.asarray(v, dtype=float), T.shape) for v in f(T, TD))
        n += T.size
        mine = tl <= tu
        mism += int(np.sum(mine != feas))
        both = mine & feas
        for x, y in ((tl[both], lo[both]), (tu[both], up[both])):
            fin = np.isfinite(x) | np.isfinite(y)
            if fin.any():
                err = max(err, float(np.max(np.abs(x[fin] - y[fin])
                                            / np.maximum(1.0, np.abs(y[fin])))))
    return [
        CheckResult("standing.table_3_2.classification", MODEL, f"Table 3.2 case logic vs numeric "
                    f"gravity+friction interval ({n} states, mu = 0.15, 0.5, 1; mismatches)",
                    "Table 3.2", "referee", float(mism), 0.0),
        CheckResult("standing.table_3_2.bounds", MODEL, "Table 3.2 bounds vs numeric (max "
                    "relative error; gravity never binds)", "Table 3.2", "referee", err, 1e-9),
    ]


@check(MODEL)
def jacobians() -> list[CheckResult]:
    """Generated state Jacobians vs central finite differences of the compiled bounds."""
    from symgait.standing.bounds import BOUND_NAMES, torque_bounds
    from symgait.standing.params import StandingParams

    p = StandingParams.table33()
    rng = np.random.default_rng(3)
    th = rng.uniform(-0.9, 0.9, 200) * p.theta_star
    th = th[np.abs(th) > 1e-3]
    td = rng.uniform(-2.5, 2.5, len(th))
    b = torque_bounds(th, td, p, jacobians=True)
    h = 1e-6
    err = 0.0
    names = BOUND_NAMES + ("thetadot_cr1", "thetadot_cr2")
    for j, (dth, dtd) in enumerate(((h, 0.0), (0.0, h))):
        bp = torque_bounds(th + dth, td + dtd, p)
        bm = torque_bounds(th - dth, td - dtd, p)
        for k in names:
            fd = (bp[k] - bm[k]) / (2 * h)
            ok = (np.isfinite(fd) & (bp["binding_lower"] == bm["binding_lower"])
                  & (bp["binding_upper"] == bm["binding_upper"]))
            jac = b[f"jac_{k}"][:, j]
            err = max(err, float(np.max(np.abs(jac[ok] - fd[ok]) / np.maximum(1, np.abs(fd[ok])))))
    return CheckResult("standing.jacobians", MODEL, "state Jacobians of the 9 generated outputs vs "
                       f"central differences ({len(th)} states; max relative error)", "CasADi AD",
                       "finite differences", err, 1e-5)


@check(MODEL)
def table_3_4_regions() -> list[CheckResult]:
    """Table 3.4 binding constraints, closed form vs referee; the thesis's three-region claim."""
    from symgait.standing.regions import REGIONS, parameter_families

    out = []
    for fam, members in parameter_families().items():
        wrong, outside, n = 0, 0, 0
        for _, p in members:
            b, (_, _, feas, bl, bu) = _phase_grid_results(p)
            ok = feas & b["controllable"]
            wrong += int(np.sum(ok & ((bl != b["binding_lower"]) | (bu != b["binding_upper"]))))
            pairs = set(REGIONS)
            outside += int(sum((str(x), str(y)) not in pairs
                               for x, y in zip(bl[ok], bu[ok], strict=True)))
            n += int(ok.sum())
        out.append(CheckResult(
            f"standing.table_3_4.binding.{fam}", MODEL,
            f"family {fam}: binding constraint of each side, closed form vs referee argmax "
            f"({n} controllable states; mismatches)", "closed form", "referee", float(wrong), 0.0))
        if fam == "mu":
            out.append(CheckResult(
                "standing.table_3_4.three_regions", MODEL,
                "section 3.5.2a: for mu >= 0.15 every controllable state is one of the three "
                "regions of Table 3.4 (referee binding pairs outside them)", 0, outside,
                float(outside), 0.0))
    return out
