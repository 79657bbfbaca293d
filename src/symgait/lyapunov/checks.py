"""Registered checks of the lyapunov model: closed forms and methods against referees."""

from __future__ import annotations

import math

import numpy as np

from symgait.verify.checks import CheckResult, check

MODEL = "lyapunov"


def _rel(a: float, b: float) -> float:
    return abs(a - b) / max(abs(b), 1e-300)


@check(MODEL)
def henon_series_spectrum():
    """Second-order Taylor maps on 5000 Henon samples vs the published spectrum."""
    from symgait.lyapunov.flows import HENON_SPECTRUM, henon_series
    from symgait.lyapunov.referees import nolds_lyap_e
    from symgait.lyapunov.timeseries import series_spectrum

    x = henon_series(5000)
    lam = series_spectrum(x, dim=2, order=2).exponents
    out = [CheckResult(f"{MODEL}.henon.series.lambda{i + 1}", MODEL,
                       f"Henon, 5000 samples, d_E=2, order 2: lambda_{i + 1} vs Sprott (rel.)",
                       float(lam[i]), HENON_SPECTRUM[i], _rel(lam[i], HENON_SPECTRUM[i]), 0.05)
           for i in range(2)]
    nl = nolds_lyap_e(x, emb_dim=4, matrix_dim=2)
    err_nolds = _rel(float(np.min(nl)), HENON_SPECTRUM[1])
    out.append(CheckResult(f"{MODEL}.henon.series.vs_nolds", MODEL,
                           "negative exponent: our error below nolds.lyap_e's "
                           "(error = ours / nolds)", float(lam[1]), float(np.min(nl)),
                           _rel(lam[1], HENON_SPECTRUM[1]) / max(err_nolds, 1e-300), 0.5))
    return out


@check(MODEL)
def lorenz_series_spectrum():
    """Third-order Taylor maps on 5000 Lorenz x-samples (dt 0.03) vs the published spectrum."""
    from symgait.lyapunov.flows import LORENZ_SPECTRUM, lorenz_orbit
    from symgait.lyapunov.timeseries import series_spectrum, thesis_fit

    x = lorenz_orbit(5000, dt=0.03)[:, 0]
    lam = series_spectrum(x, **thesis_fit(3, 3, 1), evolve=2, dt=0.03).all_exponents
    errs = [_rel(lam[0], LORENZ_SPECTRUM[0]), abs(lam[1]) / LORENZ_SPECTRUM[0],
            _rel(lam[2], LORENZ_SPECTRUM[2])]
    what = ["rel.", "|lambda_2| / lambda_1", "rel."]
    return [CheckResult(f"{MODEL}.lorenz.series.lambda{i + 1}", MODEL,
                        f"Lorenz x, 5000 samples, d_E=3, order 3: lambda_{i + 1} vs Sprott "
                        f"({what[i]})", float(lam[i]), LORENZ_SPECTRUM[i], errs[i], 0.05)
            for i in range(3)]


@check(MODEL)
def lorenz_benettin():
    """Compiled Benettin/QR on the Lorenz flow vs the published spectrum."""
    from symgait.lyapunov.flows import LORENZ_SPECTRUM, lorenz_rhs
    from symgait.lyapunov.spectrum import benettin

    xs, f = lorenz_rhs()
    lam = benettin(f, xs, (1.0, 1.0, 20.0), h=0.01, duration=1000.0, transient=40.0).exponents
    errs = [_rel(lam[0], LORENZ_SPECTRUM[0]), abs(lam[1]) / LORENZ_SPECTRUM[0],
            _rel(lam[2], LORENZ_SPECTRUM[2])]
    return [CheckResult(f"{MODEL}.lorenz.benettin.lambda{i + 1}", MODEL,
                        f"Lorenz, RK4 h=0.01, 1000 time units: lambda_{i + 1} vs Sprott",
                        float(lam[i]), LORENZ_SPECTRUM[i], errs[i], 0.02) for i in range(3)]


@check(MODEL)
def upright_spectrum():
    """Settled at upright, the model-based exponents equal the closed-form eigenvalues."""
    from symgait.lyapunov.controller import simulate
    from symgait.lyapunov.linearisation import upright_eigenvalues

    run = simulate(0.05, -0.3, duration=60.0, transient=10.0, record=False)
    ev = upright_eigenvalues()
    return [CheckResult(f"{MODEL}.biped.upright.lambda{i + 1}", MODEL,
                        f"biped from (0.05, -0.3), averaged 10-60 s: lambda_{i + 1} vs "
                        "eigenvalue of the linearisation at upright (rel.)",
                        float(run.exponents[i]), ev[i], _rel(run.exponents[i], ev[i]), 0.01)
            for i in range(2)]


@check(MODEL)
def thesis_exponents_base2():
    """The thesis's -10.3318, -18.0704 as base-2 rates of the 100 s run from (pi/36, -0.1)."""
    from symgait.lyapunov.controller import simulate
    from symgait.lyapunov.linearisation import THESIS_EXPONENTS

    run = simulate(math.pi / 36, -0.1, duration=100.0, record=False)
    bits = run.exponents / math.log(2.0)
    return [CheckResult(f"{MODEL}.biped.thesis.lambda{i + 1}", MODEL,
                        f"100 s from (pi/36, -0.1), bits/s: lambda_{i + 1} vs the printed value "
                        "(rel.; natural-log values would be 30% off)", float(bits[i]),
                        THESIS_EXPONENTS[i], _rel(bits[i], THESIS_EXPONENTS[i]), 0.03)
            for i in range(2)]


@check(MODEL)
def switch_time_vs_solve_ivp():
    """The located first switch from (0, -0.6) vs SciPy's event location (DOP853)."""
    from scipy.integrate import solve_ivp

    from symgait.lyapunov.closedloop import closed_loop
    from symgait.lyapunov.controller import loop_params, simulate

    run = simulate(0.0, -0.6, duration=3.0, record=False)
    t_ours = next(t for t, what in run.events if what.startswith("switch"))
    old, new = (int(v) for v in run.events[0][1].split()[1].split("->"))
    loop = closed_loop()
    p = loop_params()
    p[-1] = old

    def f(_t, x):
        return np.asarray(loop.field(x, p)[0]).ravel()

    def ev(_t, x):
        taus = np.asarray(loop.events(x, p)[0]).ravel()
        return taus[old] - taus[new]

    ev.terminal = True
    sol = solve_ivp(f, (0, 3.0), [0.0, -0.6], method="DOP853", events=ev, rtol=1e-12,
                    atol=1e-12)
    t_ref = float(sol.t_events[0][0])
    return CheckResult(f"{MODEL}.biped.switch_time", MODEL,
                       f"first switch {old}->{new} from (0, -0.6): located instant vs "
                       "solve_ivp event [s]", t_ours, t_ref, abs(t_ours - t_ref), 1e-6)


@check(MODEL)
def tangent_map_vs_finite_differences():
    """Variational flow + saltation across switches vs finite differences of the flow map."""
    from symgait.lyapunov.controller import simulate

    x0 = np.array([0.0, -0.45])
    T = 1.5
    base = simulate(*x0, duration=T)
    eps = 1e-6
    cols = []
    for k in range(2):
        d = np.zeros(2)
        d[k] = eps
        plus = simulate(*(x0 + d), duration=T).x[-1]
        minus = simulate(*(x0 - d), duration=T).x[-1]
        cols.append((plus - minus) / (2 * eps))
    Phi = np.column_stack(cols)
    logdet_fd = math.log(abs(np.linalg.det(Phi)))
    logdet = float(np.sum(base.exponents) * base.t_end)
    return CheckResult(f"{MODEL}.biped.tangent_fd", MODEL,
                       f"ln|det Phi| over {T} s from (0, -0.45) with {base.n_switches} switches: "
                       "sum of accumulated logs vs finite differences", logdet, logdet_fd,
                       abs(logdet - logdet_fd), 1e-4)


@check(MODEL)
def saltation_is_identity():
    """Numeric saltation matrices at located switches equal the identity (D.saltation_biped)."""
    from symgait.lyapunov.closedloop import closed_loop
    from symgait.lyapunov.controller import indicator_gradient, loop_params, simulate
    from symgait.lyapunov.saltation import saltation_matrix

    run = simulate(0.0, -0.45, duration=3.0)
    loop = closed_loop()
    worst = 0.0
    n = 0
    for (t, what) in run.events:
        if not what.startswith("switch"):
            continue
        i = int(np.argmin(np.abs(run.t - t)))
        x = run.x[i]
        old, new = (int(v) for v in what.split()[1].split("->"))
        p0, p1 = loop_params(), loop_params()
        p0[-1], p1[-1] = old, new
        S = saltation_matrix(np.asarray(loop.field(x, p0)[0]).ravel(),
                             np.asarray(loop.field(x, p1)[0]).ravel(),
                             indicator_gradient(x, p0, old, new))
        worst = max(worst, float(np.max(np.abs(S - np.eye(2)))))
        n += 1
    return CheckResult(f"{MODEL}.biped.saltation_identity", MODEL,
                       f"max |S - I| over {n} located switches (derived: S = I on h = 0)",
                       0.0, worst, worst if n else math.inf, 1e-6)


def switch_surface_points(bound: str, n: int = 9, kp: float = 1e4, kd: float = 2e3):
    """States on the switching surface ``tau_PD = tau_<bound>`` (``bound`` = ``cop_heel``, the
    upper bound of Region 2, or ``cop_toe``, the lower bound of Region 3), found by Brent's
    method on ``thetadot`` with the standing package's ``torque_bounds``.

    Parameters
    ----------
    bound : {"cop_heel", "cop_toe"}
        Which torque bound the PD torque meets (the key ``tau_<bound>`` of
        :func:`symgait.standing.bounds.torque_bounds`).
    n : int, optional
        Number of angles ``theta`` in [-0.35, 0.35] rad tried (default 9).
    kp : float, optional
        Proportional gain [N m/rad] (default 1e4).
    kd : float, optional
        Derivative gain [N m s/rad] (default 2e3).

    Returns
    -------
    pts : list of tuple of float
        ``(theta, thetadot)`` on the surface [rad, rad/s], one for each tried angle at
        which the indicator changes sign on ``thetadot`` in [-3, 3] rad/s (so at most ``n``).
    h : callable
        The indicator ``h(theta, thetadot) = kp theta + kd thetadot - tau_<bound>`` [N m].
    """
    from scipy.optimize import brentq

    from symgait.standing.bounds import torque_bounds

    def h(th: float, td: float) -> float:
        return float(kp * th + kd * td - torque_bounds(th, td)[f"tau_{bound}"][0])

    pts = []
    for th in np.linspace(-0.35, 0.35, n):
        a, b = h(th, -3.0), h(th, 3.0)
        if np.sign(a) != np.sign(b):
            pts.append((float(th), brentq(lambda td, th=th: h(th, td), -3.0, 3.0, xtol=1e-15,
                                          rtol=1e-15)))
    return pts, h


@check(MODEL)
def switch_point_corrections_vanish():
    """Each switch type of 4.4.2: the derived alpha_k, beta_k and switch-point updates at states
    on the switching surface (standing referee ``torque_bounds``, finite-difference H)."""
    import sympy as sp

    from symgait.lyapunov.nsfd import nsfd_jump
    from symgait.lyapunov.saltation import saltation_matrix
    from symgait.lyapunov.switch_points import SWITCHES, derive_alpha_beta, switch_symbols
    from symgait.standing.bounds import torque_bounds
    from symgait.standing.params import StandingParams

    p = StandingParams.table33()
    M = p.I + p.m * p.r**2
    rng = np.random.default_rng(5)
    out = []
    for k, (before, after, _) in SWITCHES.items():
        bound = "cop_heel" if 2 in (before, after) else "cop_toe"
        pts, h = switch_surface_points(bound)
        sy = switch_symbols(k)
        ab = sp.lambdify([*sy["fb"], *sy["fa"], *sy["H"]], derive_alpha_beta(k), "numpy")
        worst_ab = worst_q = worst_s = 0.0
        off = math.inf
        sides = set()
        for th, td in pts:
            tb = torque_bounds(th, td)
            sides.add(int(tb[f"side_{bound}"][0]))
            grav = p.m * p.g * p.r * math.sin(th)
            f = {1: np.array([td, (grav - (1e4 * th + 2e3 * td)) / M]),
                 2 if bound == "cop_heel" else 3: np.array([td, (grav - tb[f"tau_{bound}"][0])
                                                           / M])}
            e = 1e-6
            H = np.array([(h(th + e, td) - h(th - e, td)) / (2 * e),
                          (h(th, td + e) - h(th, td - e)) / (2 * e)])
            fb, fa = f[before], f[after]
            al, be = (float(v) for v in np.asarray(ab(*fb, *fa, *H)).ravel())
            worst_ab = max(worst_ab, abs(al * H[0]), abs(al * H[1]), abs(be * H[0]),
                           abs(be * H[1]))
            q = rng.standard_normal((2, 2))
            worst_q = max(worst_q, float(np.max(np.abs(nsfd_jump(q, fb, fa, H) - q))))
            worst_s = max(worst_s, float(np.max(np.abs(saltation_matrix(fb, fa, H) - np.eye(2)))))
            # 0.01 rad/s off the surface the same formulas must give a clear jump
            t2 = td + 0.01
            tb2 = torque_bounds(th, t2)
            fb2, fa2 = (np.array([t2, (grav - tau) / M]) for tau in (
                (1e4 * th + 2e3 * t2, tb2[f"tau_{bound}"][0]) if before == 1
                else (tb2[f"tau_{bound}"][0], 1e4 * th + 2e3 * t2)))
            H2 = np.array([(h(th + e, t2) - h(th - e, t2)) / (2 * e),
                           (h(th, t2 + e) - h(th, t2 - e)) / (2 * e)])
            off = min(off, float(np.max(np.abs(saltation_matrix(fb2, fa2, H2) - np.eye(2)))))
        what = f"switch {before} -> {after} ({bound}, side {sorted(sides)})"
        n = len(pts)
        bad = math.inf if n < 5 else 0.0
        out += [
            CheckResult(f"{MODEL}.switch{k}.alpha_beta", MODEL,
                        f"{what}: max |alpha_{k} H|, |beta_{k} H| (derived (4.41)/(4.57)/(4.73)/"
                        f"(4.89)) at {n} surface states vs 0", 0.0, worst_ab, worst_ab + bad,
                        1e-8),
            CheckResult(f"{MODEL}.switch{k}.nsfd_jump", MODEL,
                        f"{what}: max |X+ - X| of the derived switch-point scheme on random "
                        "frames vs 0 (the corrections vanish)", 0.0, worst_q, worst_q + bad, 1e-8),
            CheckResult(f"{MODEL}.switch{k}.saltation", MODEL,
                        f"{what}: max |S - I| of the saltation matrix (2.16) vs 0", 0.0, worst_s,
                        worst_s + bad, 1e-8),
            CheckResult(f"{MODEL}.switch{k}.off_surface", MODEL,
                        f"{what}: min |S - I| 0.01 rad/s off the surface, must exceed 0.05 "
                        "(error = 0.05 / value; the check above can fail)", 0.05, off,
                        0.05 / off + bad, 1.0),
        ]
    return out


@check(MODEL)
def parameter_count():
    """(5.6) in closed form vs brute-force enumeration of monomials."""
    import itertools

    from symgait.lyapunov.timeseries import n_parameters

    worst = 0
    for d in range(1, 9):
        for o in range(1, 8):
            brute = sum(1 for deg in range(1, o + 1)
                        for _ in itertools.combinations_with_replacement(range(d), deg))
            worst = max(worst, abs(brute - n_parameters(d, o)))
    return CheckResult(f"{MODEL}.n_parameters", MODEL,
                       "N_p (5.6) vs counted monomials, d_E 1..8, N_Tay 1..7 (max abs diff)",
                       "binomial(d+o, o) - 1", "enumeration", float(worst), 0.0)


@check(MODEL)
def closed_loop_bounds_vs_standing():
    """The closed loop's bounds and fall test vs ``torque_bounds`` and the ground reactions."""
    from symgait.lyapunov.closedloop import closed_loop
    from symgait.standing.bounds import torque_bounds
    from symgait.standing.dynamics import constraint_values
    from symgait.standing.params import StandingParams

    P = StandingParams.table33()
    loop = closed_loop()
    T, TD = (a.ravel() for a in np.meshgrid(np.linspace(-1.1, 1.1, 45), np.linspace(-4, 4, 41)))
    b = torque_bounds(T, TD, P)
    out = loop.events.map(T.size)(np.vstack([T, TD]), loop.params)
    fall, lo, up = (np.asarray(out[k]).ravel() for k in (2, 4, 5))
    same_inf = (np.array_equal(np.isfinite(lo), np.isfinite(b["tau_lower"]))
                and np.array_equal(np.isfinite(up), np.isfinite(b["tau_upper"])))
    fin = np.isfinite(lo) & np.isfinite(up)
    scale = max(float(np.max(np.abs(b["tau_upper"][np.isfinite(b["tau_upper"])]))), 1.0)
    d_bounds = (float(np.max(np.abs(np.r_[lo[fin] - b["tau_lower"][fin],
                                          up[fin] - b["tau_upper"][fin]]))) / scale
                if same_inf else math.inf)
    crit = np.minimum(b["thetadot_cr1"], b["thetadot_cr2"])
    n_fall = int(np.sum((fall < 0) != (np.abs(TD) > crit)))
    # referee: the constraints (3.4) from Newton-Euler ground reactions at the two bounds
    W = (P.m + P.m_f) * P.g
    unit = {"lift": W, "slip_posterior": W, "slip_anterior": W, "cop_heel": W * P.L_f,
            "cop_toe": W * P.L_f}
    ok = b["controllable"] & fin
    worst = 0.0
    for tau, binding in ((lo, b["binding_lower"]), (up, b["binding_upper"])):
        g = constraint_values(T[ok], TD[ok], tau[ok], P)
        for k, v in g.items():
            v = v / unit[k]
            worst = max(worst, float(np.max(np.maximum(-v, 0.0))))
            sel = binding[ok] == k
            if sel.any():
                worst = max(worst, float(np.max(np.abs(v[sel]))))
    n = T.size
    return [
        CheckResult(f"{MODEL}.biped.bounds_vs_torque_bounds", MODEL,
                    f"closed-loop tau_lower/tau_upper vs symgait.standing torque_bounds on {n} "
                    "states |theta| <= 1.1, |thetadot| <= 4 (max abs diff / max |bound|)",
                    "closed loop", "torque_bounds", d_bounds, 1e-12),
        CheckResult(f"{MODEL}.biped.fall_vs_critical_velocity", MODEL,
                    f"fall test (friction or COP pair empty) vs |thetadot| > min(thetadot_cr1, "
                    f"thetadot_cr2) on the same {n} states (disagreeing states)",
                    "fall < 0", "critical velocity", float(n_fall), 0.0),
        CheckResult(f"{MODEL}.biped.bounds_vs_ground_reactions", MODEL,
                    f"constraints (3.4) from ground reactions at tau_lower and tau_upper on "
                    f"{int(ok.sum())} controllable states: binding = 0, others >= 0 (max "
                    "violation / (m + m_f) g [L_f])", "bounds", "ground reactions",
                    worst, 1e-9),
    ]


def _nsfd_vs_rk4(duration: float, tag: str) -> list[CheckResult]:
    from symgait.lyapunov.controller import simulate

    x0 = (math.pi / 36, -0.1)
    ref = simulate(*x0, duration=duration, h=5e-4)
    ref_half = simulate(*x0, duration=duration, h=2.5e-4)
    errs = {}
    for h in (1e-3, 5e-4):
        r = simulate(*x0, duration=duration, h=h, scheme="nsfd")
        d_state = max(float(np.max(np.abs(np.interp(ref.t, r.t, r.x[:, k]) - ref.x[:, k])))
                      for k in range(2))
        errs[h] = (np.abs(r.exponents - ref.exponents) / np.abs(ref.exponents), d_state)
    lam_err, d_state = errs[5e-4]
    order = math.log2(errs[1e-3][1] / d_state)
    ref_err = float(np.max(np.abs(ref.exponents - ref_half.exponents) / np.abs(ref_half.exponents)))
    where = f"{duration:g} s from (pi/36, -0.1), h = 5e-4"
    return [
        CheckResult(f"{MODEL}.nsfd.{tag}.reference", MODEL,
                    f"reference RK4 (events located), {where}: exponents vs RK4 at h = 2.5e-4 "
                    "(max rel.)", "h = 5e-4", "h = 2.5e-4", ref_err, 1e-8),
        *[CheckResult(f"{MODEL}.nsfd.{tag}.lambda{i + 1}", MODEL,
                      f"NSFD (4.11)-(4.33), {where}: lambda_{i + 1} vs the RK4 reference (rel.)",
                      "nsfd", "rk4", float(lam_err[i]), 0.05) for i in range(2)],
        CheckResult(f"{MODEL}.nsfd.{tag}.state", MODEL,
                    f"NSFD, {where}: max |state error| over the run vs the RK4 reference "
                    "[rad, rad/s]", "nsfd", "rk4", d_state, 2e-3),
        CheckResult(f"{MODEL}.nsfd.{tag}.order", MODEL,
                    "NSFD observed order log2(err(h = 1e-3) / err(h = 5e-4)) vs 1 (abs.)",
                    order, 1.0, abs(order - 1.0), 0.15),
    ]


@check(MODEL)
def nsfd_error_short():
    """The thesis's NSFD scheme vs the RK4 reference over 10 s (quick version)."""
    return _nsfd_vs_rk4(10.0, "10s")


@check(MODEL, heavy=True)
def nsfd_error_100s():
    """The thesis's NSFD scheme vs the RK4 reference over 100 s at h = 5e-4."""
    return _nsfd_vs_rk4(100.0, "100s")


@check(MODEL)
def nsfd_settled_vs_discrete_map():
    """Settled at upright, NSFD exponents equal ln|eig| / h of its linear step map."""
    from symgait.lyapunov.controller import simulate
    from symgait.standing.params import StandingParams

    h = 5e-4
    p = StandingParams.table33()
    M = p.I + p.m * p.r**2
    f21, f22 = (p.m * p.g * p.r - 1e4) / M, -2000.0 / M
    c = 1.0 / (1.0 - 2.0 * h * f22)
    A = np.array([[1.0, h], [c * h * f21, c * ((1.0 - h * f22) + h * h * f21)]])
    ev = sorted((np.log(np.abs(np.linalg.eigvals(A))) / h).tolist(), reverse=True)
    run = simulate(0.02, -0.1, duration=30.0, transient=5.0, record=False, scheme="nsfd")
    return [CheckResult(f"{MODEL}.nsfd.settled.lambda{i + 1}", MODEL,
                        f"NSFD from (0.02, -0.1), averaged 5-30 s: lambda_{i + 1} vs "
                        "ln|eig| / h of the scheme's step map at upright (rel.)",
                        float(run.exponents[i]), ev[i], _rel(run.exponents[i], ev[i]), 1e-6)
            for i in range(2)]


@check(MODEL)
def fig42_outcome_vs_solve_ivp():
    """Fig 4.2's run from (0, -0.6) for two I: outcome and end time vs a SciPy referee.

    The referee integrates ``tau = clip(tau_PD, tau_lower, tau_upper)`` with the bounds of
    ``symgait.standing.bounds.torque_bounds`` by DOP853 and stops where the interval
    empties (``tau_upper - tau_lower = 0``).
    """
    from scipy.integrate import solve_ivp

    from symgait.lyapunov.controller import simulate
    from symgait.standing.bounds import torque_bounds
    from symgait.standing.params import StandingParams

    out = []
    for I in (StandingParams.table33().I, 6.0):
        P = StandingParams.table33(I=I)
        M = P.I + P.m * P.r**2

        def bounds(x, P=P):
            b = torque_bounds(x[0], x[1], P)
            return float(b["tau_lower"][0]), float(b["tau_upper"][0])

        def f(_t, x, P=P, M=M, bounds=bounds):
            lo, up = bounds(x)
            tau = min(max(1e4 * x[0] + 2e3 * x[1], lo), up)
            return [x[1], (P.m * P.g * P.r * math.sin(x[0]) - tau) / M]

        def empty(_t, x, bounds=bounds):
            lo, up = bounds(x)
            return up - lo

        empty.terminal = True
        sol = solve_ivp(f, (0.0, 4.0), [0.0, -0.6], method="DOP853", events=empty,
                        rtol=1e-9, atol=1e-11)
        ref_fails = sol.status == 1
        t_ref = float(sol.t[-1])
        run = simulate(0.0, -0.6, params=P, duration=4.0, record=False)
        ours_fails = run.outcome != "running"
        ok = ours_fails == ref_fails
        if ref_fails:
            err = abs(run.t_end - t_ref) if ok else math.inf
            what, tol = "time the constraints are violated [s]", 1e-4
        else:
            err = (float(np.max(np.abs(run.x[-1] - sol.y[:, -1]))) if ok else math.inf)
            what, tol = "state at 4 s (both recover)", 1e-6
        out.append(CheckResult(f"{MODEL}.biped.fig4_2.I{I:.2f}", MODEL,
                               f"from (0, -0.6), I = {I:.2f} kg m^2: {run.outcome} vs "
                               f"solve_ivp ({'fails' if ref_fails else 'recovers'}): {what}",
                               float(run.t_end), t_ref, err, tol))
    return out


@check(MODEL)
def thesis_series_tables():
    """Tables 5.2-5.4 as transcribed: printed errors vs those recomputed from printed exponents."""
    from symgait.lyapunov.series_tables import THESIS_TABLES, printed_error_recomputed

    out = []
    for name, t in THESIS_TABLES.items():
        worst = max(abs(p - r) for key, row in t.rows.items()
                    for p, r in zip((row[1], row[3]), printed_error_recomputed(name, key),
                                    strict=True))
        out.append(CheckResult(f"{MODEL}.table{name}.printed_errors", MODEL,
                               f"Table {name}: printed error % vs recomputed from the printed "
                               "exponents (abs. difference, % points; rounding 0.005)",
                               worst, 0.0, worst, 0.006))
    return out


@check(MODEL)
def linear_focus_series():
    """Both Taylor orders recover a smooth stable linear focus's exponents from its series."""
    from symgait.lyapunov.timeseries import series_spectrum

    zeta, w, dt = 0.01, 2 * math.pi, 0.01
    s = -zeta * w
    t = np.arange(5000) * dt
    x = np.exp(s * t) * np.cos(w * math.sqrt(1 - zeta**2) * t)
    out = []
    for order in (1, 2):
        res = series_spectrum(x, dim=2, local_dim=2, order=order, lag=25, evolve=5, dt=dt,
                              reverse=False)
        lam = res.all_exponents
        for i in range(2):
            out.append(CheckResult(
                f"{MODEL}.focus.series.order{order}.lambda{i + 1}", MODEL,
                f"x'' + 2 zeta w x' + w^2 x = 0 (zeta 0.01, w 2 pi), 5000 samples, order {order}: "
                f"lambda_{i + 1} vs -zeta w (rel.; {res.settings['degenerate_fits']} degenerate)",
                float(lam[i]), s, _rel(lam[i], s), 0.02))
    return out


@check(MODEL)
def biped_series_vs_model():
    """The biped's own series (20,000 samples, h 5e-4) vs the model-based spectrum of that run."""
    from symgait.lyapunov.series_tables import biped_series
    from symgait.lyapunov.timeseries import COND_MAX, series_spectrum, thesis_fit

    x, model = biped_series()
    out = []
    for order in (1, 2):
        res = series_spectrum(x, **thesis_fit(2, order, 100), evolve=400, dt=5e-4,
                              cond_max=COND_MAX)
        lam = res.all_exponents
        for i in range(2):
            out.append(CheckResult(
                f"{MODEL}.biped.series.order{order}.lambda{i + 1}", MODEL,
                f"biped theta series, d_E 2, order {order}, T_lag 100, T_evol 400: "
                f"lambda_{i + 1} vs model-based of the same 10 s run (rel.; degenerate "
                "fits refitted)",
                float(lam[i]), float(model[i]), _rel(lam[i], model[i]), 0.15))
        if order == 2:
            frac = res.settings["degenerate_fits"] / res.n_jacobians
            out.append(CheckResult(
                f"{MODEL}.biped.series.order2.degenerate", MODEL,
                "single converging trajectory: share of order-2 local fits whose design is "
                "rank-deficient (error = 1 - share; the diagnosis of the order-2 failure)",
                frac, 1.0, 1.0 - frac, 0.1))
    return out
