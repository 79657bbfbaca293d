"""Registered checks of the walking model: closed form against independent referees.

Referees: numerical integration of the exact 3-D pendulum (SciPy), maps
composed numerically with ``scipy.linalg.expm``, NumPy eigenvalues,
python-control, brute-force simulation on 10^6-point grids (referee A),
Gilbert-Tan linear programming (referee B), and the thesis's own
published numbers.

Examples
--------
>>> from symgait.verify.checks import registered_checks
>>> any(r.model == "walking" for r in registered_checks(["walking"]))
True
"""

from __future__ import annotations

import math

import numpy as np

from symgait.verify.checks import CheckResult, check
from symgait.walking.params import K_STABLE, K_UNSTABLE, WalkingParams

M = "walking"


def _ds():
    from symgait.models import derivation

    return derivation(M)


def _lam(key: str, args: tuple):
    import sympy as sp

    return sp.lambdify(args, _ds().expr(key), modules="numpy")


def _params_sweep(rng: np.random.Generator, n: int) -> list[WalkingParams]:
    out = []
    for _ in range(n):
        om, tt = rng.uniform(2, 8), rng.uniform(0.2, 0.8)
        e = math.exp(om * tt)
        out.append(WalkingParams(omega=om, T=tt, b_z=rng.uniform(0.002, 0.03),
                                 k=rng.uniform(0.05, 0.95) * 2 / (e - 1),
                                 w_max=rng.uniform(0.1, 1.0), b_x=rng.uniform(0.01, 0.1)))
    return out


# --------------------------------------------------------------------------- mechanics
@check(M)
def linearisation_vs_exact_pendulum() -> list[CheckResult]:
    """The stance flow (2.12) against the exact 3-D pendulum integrated numerically."""
    from symgait.walking import symbols as S
    from symgait.walking.referees import exact_pendulum

    g, L = 9.81, 9.81 / 4.952**2
    om, T = math.sqrt(g / L), 0.5
    phi = np.array(_lam("corvino2024:2.12", (S.omega, S.t))(om, T), dtype=float)
    out = []
    errs = []
    for amp in (1e-3, 4e-3):
        x0, z0 = amp * L, -0.6 * amp * L
        xd0, zd0 = -0.5 * om * x0, 0.3 * om * z0
        ex = exact_pendulum(L, np.array([x0, xd0, z0, zd0]), T, g)
        lin = np.concatenate([phi @ [x0, xd0], phi @ [z0, zd0]])
        errs.append(float(np.max(np.abs(ex - lin)) / np.max(np.abs(ex))))
    ratio = errs[1] / errs[0]
    out.append(CheckResult(f"{M}.linearisation.small", M, "stance flow (2.12) vs exact "
                           "spherical pendulum (solve_ivp) over one step at theta = 1e-3 rad: "
                           "relative error (second order: tol 50 theta^2)",
                           "linear", "exact", errs[0], 5e-5))
    out.append(CheckResult(f"{M}.linearisation.order", M, "error ratio at 4x amplitude "
                           "(second order in theta: 16)", 16.0, ratio, abs(ratio - 16) / 16,
                           0.1))
    return out


# --------------------------------------------------------------------------- maps
@check(M)
def step_maps_vs_expm() -> list[CheckResult]:
    """Derived maps (generated CasADi functions) against maps composed with expm."""
    from symgait.codegen import casadi_function
    from symgait.walking.maps import step_map

    ds = _ds()
    rng = np.random.default_rng(7)
    out = []
    specs = {"walking_step_constant": "constant", "walking_step_offset": "offset",
             "walking_step_positional": "positional"}
    for name, ctrl in specs.items():
        f = casadi_function(ds.function(name))
        worst_a = worst_c = 0.0
        for p in _params_sweep(rng, 6):
            m = step_map(ctrl, p, L_step=0.5, W_step=0.1)
            pnames = [str(s) for s in ds.function(name).inputs[1][1]]
            pv = [{"L_step": 0.5, "W_step": 0.1}.get(nm, getattr(p, nm, None)) for nm in pnames]
            x0 = np.zeros(len(m.c))
            res = f(x=x0, p=pv)
            c_sym = np.array(res["x_next"]).ravel()
            a_sym = np.array(res["jac_x_next_x"]).reshape(len(m.c), len(m.c))
            sc = max(1.0, float(np.max(np.abs(m.A))))
            worst_a = max(worst_a, float(np.max(np.abs(a_sym - m.A))) / sc)
            worst_c = max(worst_c, float(np.max(np.abs(c_sym - m.c))))
        out.append(CheckResult(f"{M}.map.{ctrl}.A", M, f"Jacobian of {name} (CasADi) vs "
                               "expm-composed A, 6 random parameter sets (relative)", "casadi",
                               "expm", worst_a, 1e-11))
        out.append(CheckResult(f"{M}.map.{ctrl}.c", M, f"affine part of {name} vs expm map",
                               "casadi", "expm", worst_c, 1e-12))
    return out


@check(M)
def fixed_points_and_widths() -> list[CheckResult]:
    """(3.1), (3.5), (3.9), (2.17), (3.28) against numpy solves and long simulations."""
    from symgait.walking import symbols as S
    from symgait.walking.maps import step_map

    rng = np.random.default_rng(3)
    errs = {"3.1": 0.0, "3.5": 0.0, "3.9": 0.0, "2.17a": 0.0, "2.17b": 0.0, "3.28": 0.0}
    f31 = _lam("corvino2024:3.1", (S.omega, S.T, S.L_step, S.W_step))
    f35 = _lam("corvino2024:3.5", (S.omega, S.T, S.b_x, S.b_z))
    f39 = _lam("corvino2024:3.9", (S.omega, S.T, S.b_z, S.k))
    fl = _lam("corvino2024:2.17a", (S.omega, S.T, S.b_x))
    fw = _lam("corvino2024:2.17b", (S.omega, S.T, S.b_z))
    fw28 = _lam("corvino2024:3.28", (S.omega, S.T, S.b_z, S.k))
    for p in _params_sweep(rng, 8):
        mc = step_map("constant", p, L_step=0.5, W_step=0.1)
        errs["3.1"] = max(errs["3.1"], _rel(f31(p.omega, p.T, 0.5, 0.1), mc.fixed_point()))
        mo = step_map("offset", p)
        errs["3.5"] = max(errs["3.5"], _rel(f35(p.omega, p.T, p.b_x, p.b_z), mo.fixed_point()))
        mp = step_map("positional", p)
        errs["3.9"] = max(errs["3.9"], _rel(f39(p.omega, p.T, p.b_z, p.k), mp.fixed_point()))
        # steady widths: simulate 400 steps from the origin (the maps are stable)
        _, yo = mo.simulate(np.zeros(4), 400)
        errs["2.17a"] = max(errs["2.17a"], _rel(fl(p.omega, p.T, p.b_x), yo[-1, 0]))
        errs["2.17b"] = max(errs["2.17b"], _rel(fw(p.omega, p.T, p.b_z), yo[-1, 1]))
        _, yp = mp.simulate(np.zeros(3), 400)
        errs["3.28"] = max(errs["3.28"], _rel(fw28(p.omega, p.T, p.b_z, p.k), yp[-1, 0]))
    what = {"3.1": "fixed point of the constant step map vs numpy solve",
            "3.5": "fixed point of the offset map vs numpy solve",
            "3.9": "fixed point of the positional map vs numpy solve",
            "2.17a": "steady step length vs 400 simulated steps",
            "2.17b": "steady step width (offset) vs 400 simulated steps",
            "3.28": "steady step width (positional) vs 400 simulated steps"}
    return [CheckResult(f"{M}.fixed.{k}", M, what[k] + " (relative, 8 parameter sets)",
                        "closed form", "numeric", v, 1e-8) for k, v in errs.items()]


def _rel(a: object, b: object) -> float:
    a = np.asarray(a, dtype=float).ravel()
    b = np.asarray(b, dtype=float).ravel()
    return float(np.max(np.abs(a - b)) / max(1e-300, float(np.max(np.abs(b)))))


@check(M)
def eigenvalues_fig_3_4() -> list[CheckResult]:
    """Fig 3.4: eigenvalues (3.10) vs numpy over omega*T in [0.05, 4] and five gains."""
    from symgait.walking import symbols as S
    from symgait.walking.maps import step_map

    f310 = _lam("corvino2024:3.10", (S.omega, S.T, S.k))
    fst = _lam("corvino2024:3.11", (S.omega, S.T, S.k))
    err, wrong, n = 0.0, 0, 0
    for k in (0.05, 0.1, 0.2, 0.5, 1.0):
        for wt in np.linspace(0.05, 4.0, 80):
            p = WalkingParams(omega=4.952, T=wt / 4.952, k=k)
            num = np.sort(step_map("positional", p).eigenvalues().real)
            ana = np.sort(np.asarray(f310(p.omega, p.T, k), dtype=float).ravel())
            err = max(err, float(np.max(np.abs(num - ana))) / max(1.0, float(np.max(np.abs(ana)))))
            stable_num = bool(np.max(np.abs(num)) < 1)
            wrong += int(stable_num != bool(fst(p.omega, p.T, k)))
            n += 1
    return [CheckResult(f"{M}.eig.positional", M, f"eigenvalues (3.10) vs numpy.linalg.eigvals "
                        f"of the expm map, {n} (omega T, k) points", "analytic", "numeric", err,
                        1e-9),
            CheckResult(f"{M}.eig.stability", M, "stability bound (3.11, both sides) vs "
                        "spectral radius < 1: misclassified points", 0, wrong, wrong, 0)]


@check(M)
def control_systems() -> list[CheckResult]:
    """python-control: poles and DC gain of the maps vs eigenvalues and steady widths."""
    import control

    from symgait.walking.basins import basin
    from symgait.walking.maps import step_map

    out = []
    for ctrl, key in (("offset_z", "offset"), ("positional", "positional")):
        p = WalkingParams()
        sysd = step_map(ctrl, p).control_system()
        b = basin(key, p)
        poles = np.sort(np.real(control.poles(sysd)))
        err_p = float(np.max(np.abs(poles - np.sort(b["eigenvalues"]))))
        w_dc = float(np.squeeze(control.dcgain(sysd))) * p.b_z
        out.append(CheckResult(f"{M}.control.{key}.poles", M, f"python-control poles of the "
                               f"{key} map (dt = T) vs derived eigenvalues", "derived",
                               "control.poles", err_p, 1e-9))
        out.append(CheckResult(f"{M}.control.{key}.dcgain", M, "b_z * dcgain vs derived steady "
                               "width", b["steady_width"], w_dc,
                               abs(w_dc - b["steady_width"]) / b["steady_width"], 1e-9))
        assert sysd.dt == p.T
    return out


@check(M)
def fig_3_1_divergence() -> CheckResult:
    """Fig 3.1: from the fixed point (3.1) in double precision the walk leaves it (thesis: ~13
    steps).  Referee: the linear growth of the first step's rounding residual, projected on
    the eigenvectors of the step matrix, predicts the step at which it exceeds 5 cm."""
    from symgait.walking import symbols as S
    from symgait.walking.maps import step_map

    p = WalkingParams()
    xs = np.array(_lam("corvino2024:3.1", (S.omega, S.T, S.L_step, S.W_step))(
        p.omega, p.T, 0.5, 0.1), dtype=float).ravel()
    m = step_map("constant", p, L_step=0.5, W_step=0.1)
    x = xs.copy()
    n_div = None
    for n in range(1, 40):
        x = m.step(x)
        if np.max(np.abs(x - xs)[[0, 2]]) > 0.05:  # 5 cm off the periodic gait
            n_div = n
            break
    w, V = np.linalg.eig(m.A)
    c = np.linalg.solve(V, m.step(xs) - xs)  # residual of step 1 in eigen-coordinates
    n_ref = next(n for n in range(1, 200)
                 if np.abs(np.real(V @ (c * w ** (n - 1))))[[0, 2]].max() > 0.05)
    return CheckResult(f"{M}.fig3_1.divergence", M, "steps until the constant step walk "
                       "started at the fixed point (machine precision) is 5 cm off, vs the "
                       "linear growth of the first step's rounding residual (thesis: 'about "
                       "13'; later roundings may add one step)", n_ref, n_div,
                       abs((n_div or 999) - n_ref), 1)


# --------------------------------------------------------------------------- basins
def _grid_checks(cases: list[tuple[str, WalkingParams, str]], n: int) -> list[CheckResult]:
    from symgait.walking.viability import compare_grid

    out = []
    for ctrl, p, tag in cases:
        r = compare_grid(ctrl, p, n=n)
        out.append(CheckResult(
            f"{M}.basin_grid.{ctrl}.{tag}", M,
            f"{ctrl} basin: 50-step simulation vs closed form on {r['points']} grid states "
            f"(k={p.k:.4g}, w_max={p.w_max:g}); {r['viable']} viable, {r['mismatches']} "
            "mismatches; error = mismatches not on a boundary",
            r["closed_form"], r["viable"], r["unexplained"], 0))
    return out


@check(M)
def basin_grids() -> list[CheckResult]:
    """Referee A on 10^6-point grids (Figs 3.5, 3.6), stable gains on both sides of D* = 0."""
    e = WalkingParams().E
    cases = [("offset", WalkingParams(), "fig3_5"),
             ("positional", WalkingParams(k=K_STABLE), "fig3_6_Dpos")]
    small = [("positional", WalkingParams(k=0.05), "Dneg"),
             ("positional", WalkingParams(k=0.05, w_max=0.15), "Dneg_3steps"),
             ("positional", WalkingParams(k=1 / (e - 1)), "Dzero"),
             ("offset", WalkingParams(w_max=0.3), "wmax0.3")]
    return _grid_checks(cases, 1000) + _grid_checks(small, 400)


@check(M, heavy=True)
def basin_grids_full() -> list[CheckResult]:
    """Referee A at 10^6 points for every case (heavy)."""
    e = WalkingParams().E
    cases = [("positional", WalkingParams(k=0.05), "Dneg_full"),
             ("positional", WalkingParams(k=0.05, w_max=0.15), "Dneg_3steps_full"),
             ("positional", WalkingParams(k=1 / (e - 1)), "Dzero_full"),
             ("positional", WalkingParams(k=0.15, w_max=0.6), "Dpos_full")]
    return _grid_checks(cases, 1000)


def _compare_sets(b: dict, ad) -> tuple[float, bool, bool]:
    """Max difference of inequalities; do steps and emptiness agree."""
    if b["empty"] or ad.empty:
        return 0.0, b["empty"] == ad.empty, b["steps"] == ad.steps
    rows_b = sorted(b["inequalities"], key=lambda r: r["a"][-1])
    rows_l = sorted(ad.inequalities, key=lambda q: q.a[-1])
    if len(rows_b) != len(rows_l):
        return math.inf, True, b["steps"] == ad.steps
    err = 0.0
    for rb, rl in zip(rows_b, rows_l, strict=True):
        err = max(err, float(np.max(np.abs(np.array(rb["a"]) - rl.a))),
                  abs(rb["lower"] - rl.lower), abs(rb["upper"] - rl.upper))
    return err, True, b["steps"] == ad.steps


@check(M)
def gilbert_tan_vs_closed_form() -> list[CheckResult]:
    """Referee B: LP maximal output admissible sets vs the closed-form basins and step counts."""
    from symgait.walking.admissible import offset_admissible, positional_admissible
    from symgait.walking.basins import basin

    e = WalkingParams().E
    kmax = 2 / (e - 1)
    cases = []
    for kf in (0.1, 0.3, 0.45, 0.5, 0.55, 0.7, 0.9, 0.95):
        for wm in (0.1, 0.15, 0.3, 0.8, 1.3):
            cases.append(WalkingParams(k=kf * kmax, w_max=wm))
    err, bad_steps, bad_empty, hist = 0.0, 0, 0, {}
    for p in cases:
        b = basin("positional", p)
        ad = positional_admissible(p)
        de, e_ok, s_ok = _compare_sets(b, ad)
        err = max(err, de)
        bad_steps += int(not s_ok)
        bad_empty += int(not e_ok)
        hist[ad.steps] = hist.get(ad.steps, 0) + 1
    off_err, off_bad = 0.0, 0
    for wm in (0.05, 0.1, 0.1006, 0.11, 0.3, 0.8, 2.0):
        p = WalkingParams(w_max=wm)
        de, e_ok, s_ok = _compare_sets(basin("offset", p), offset_admissible(p))
        off_err = max(off_err, de)
        off_bad += int(not (e_ok and s_ok))
    steps_txt = ", ".join(f"{k}: {v}" for k, v in sorted(hist.items()))
    return [
        CheckResult(f"{M}.gilbert_tan.positional.inequalities", M, "LP (HiGHS) basin "
                    f"inequalities vs closed form, {len(cases)} (k, w_max) cases", "closed form",
                    "LP", err, 1e-8),
        CheckResult(f"{M}.gilbert_tan.positional.steps", M, "step counts (closed form "
                    f"D.steps_positional vs Gilbert-Tan); LP steps histogram {{{steps_txt}}}",
                    0, bad_steps, bad_steps, 0),
        CheckResult(f"{M}.gilbert_tan.positional.empty", M, "emptiness, closed form vs LP", 0,
                    bad_empty, bad_empty, 0),
        CheckResult(f"{M}.gilbert_tan.offset", M, "offset strip (3.19)/(3.23) vs LP, 7 w_max "
                    "values (max difference; step or emptiness disagreements fail)", 0,
                    off_err + 1e6 * off_bad, off_err + 1e6 * off_bad, 1e-8),
    ]


@check(M)
def gilbert_tan_beyond_thesis() -> list[CheckResult]:
    """Referee B on maps the thesis never solved, against brute-force simulation."""
    from symgait.walking.admissible import step_admissible
    from symgait.walking.maps import step_map, viable_mask

    rng = np.random.default_rng(11)
    out = []
    p = WalkingParams()
    for ctrl, lmax in (("offset", 0.7), ("positional_xz", 0.7), ("positional_xz", 0.55)):
        ad = step_admissible(ctrl, p, l_max=lmax)
        m = step_map(ctrl, p)
        fp = m.fixed_point()
        X = fp + rng.normal(size=(200_000, len(fp))) * np.where(
            np.isin(m.state_names, ("xdot", "zdot")), 0.4, 0.08)
        lo = np.array([0.0, 0.0])
        hi = np.array([lmax, p.w_max])
        sim = viable_mask(m, X, lo, hi, 60)
        lp = ad.contains(X)
        bad = int(np.sum(sim != lp))
        out.append(CheckResult(f"{M}.gilbert_tan.{ctrl}.lmax{lmax}", M, f"{ctrl} with 0 < length "
                               f"< {lmax} and 0 < width < {p.w_max}: LP set ({len(ad.inequalities)}"
                               f" inequalities, steps {ad.steps}) vs 60-step simulation of "
                               f"200000 states ({int(sim.sum())} viable): disagreements",
                               int(lp.sum()), int(sim.sum()), bad, 0))
    return out


@check(M)
def recursion_vs_matrix_powers() -> CheckResult:
    """(3.32), (3.35): F, G, H iterated vs the constraints pulled back with numeric A^m."""
    import sympy as sp

    from symgait.walking import symbols as S
    from symgait.walking.maps import step_map

    p = WalkingParams(k=0.05)
    ds = _ds()

    F_m, G_m, H_m = sp.symbols("F_m G_m H_m", real=True)
    sub = {S.omega: p.omega, S.T: p.T, S.b_z: p.b_z, S.k: p.k, S.w_max: p.w_max}
    fs = [float(ds.expr("corvino2024:3.32a").subs(sub))]
    gs = [float(ds.expr("corvino2024:3.32b").subs(sub))]
    hs = [float(ds.expr("corvino2024:3.32c").subs(sub))]
    fn = sp.lambdify((F_m,), ds.expr("corvino2024:3.35a").subs(sub))
    gn = sp.lambdify((F_m, G_m), ds.expr("corvino2024:3.35b").subs(sub))
    hn = sp.lambdify((F_m, H_m), ds.expr("corvino2024:3.35c").subs(sub))
    for _ in range(5):
        f, g, h = fs[-1], gs[-1], hs[-1]
        fs.append(float(fn(f)))
        gs.append(float(gn(f, g)))
        hs.append(float(hn(f, h)))
    m = step_map("positional", p)
    P, q = np.eye(3), np.zeros(3)
    err = 0.0
    for j in range(6):
        a = m.C[0] @ P  # width after j steps: a.x + off
        off = float(m.C[0] @ q + m.d[0])
        lead = a[0]
        # bounds on s = z + zdot/omega with slope F on z_c (orientation by sign of lead)
        lo, hi = (0 - off) / lead, (p.w_max - off) / lead
        lo, hi = min(lo, hi), max(lo, hi)
        f_num = -a[2] / lead
        g_pair = sorted([gs[j], hs[j]])
        err = max(err, abs(f_num - fs[j]), abs(lo - g_pair[0]), abs(hi - g_pair[1]),
                  abs(a[1] / lead - 1 / p.omega))
        P = m.A @ P
        q = m.A @ q + m.c
    return CheckResult(f"{M}.recursion.FGH", M, "F_m, G_m, H_m from (3.32)/(3.35) vs the "
                       "width constraint of step m pulled back with numeric A^m (k = 0.05, "
                       "D* < 0: bounds swap each step), m = 0..5", "recursion", "A^m", err, 1e-10)


@check(M)
def unstable_gain_reported() -> CheckResult:
    """k = 0.193 (Fig 3.3b) is unstable: no basin, and simulations leave any neighbourhood."""
    from symgait.walking.basins import basin
    from symgait.walking.maps import step_map

    p = WalkingParams(k=K_UNSTABLE)
    b = basin("positional", p)
    m = step_map("positional", p)
    rho = float(np.max(np.abs(m.eigenvalues())))
    ok = (not b["stable"]) and b["empty"] and b["steps"] is None and rho > 1
    return CheckResult(f"{M}.unstable.k0.193", M, "k = 0.193: reported unstable with no basin; "
                       "numeric spectral radius", "unstable", rho, 0.0 if ok else 1.0, 0.0)
