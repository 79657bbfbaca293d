"""Derivation of the torque bounds, critical angles and velocities (seed 001, ch. 3, App. A).

Everything here follows from :mod:`symgait.standing.mechanics`: each
constraint of (3.4) is written as ``g_i(theta, thetadot, tau) >= 0``; each is
affine in tau, ``g_i = A_i tau + B_i``, so its bound is ``-B_i / A_i``, a
lower bound where ``A_i > 0`` and an upper bound where ``A_i < 0``.  The
thesis's Delta_1..Delta_5 are ``M A_i`` up to the orientation it chose.
Where ``A_i = 0`` (theta = 0 for lift, theta = +-theta* for slip) the
constraint does not involve tau and becomes a condition on thetadot, (3.6)
and (3.11a, b).
"""

from __future__ import annotations

import sympy as sp

from symgait.standing import mechanics
from symgait.standing.symbols import (
    PARAMS,
    STATE,
    F_gx,
    F_gy,
    L_f,
    M,
    m,
    mu,
    r,
    tau,
    theta,
    thetaddot,
    thetadot,
)
from symgait.symbolic import DerivationSet, Equation, FunctionSpec

Y = "yang2007"
#: Constraint keys, in output order, with the thesis's names.
CONSTRAINTS = ("lift", "slip_posterior", "slip_anterior", "cop_heel", "cop_toe")
#: |delta_i| below this (dimensionless) is treated as the singular state.
SINGULAR_EPS = 1e-12

_S, _C = sp.sin(theta), sp.cos(theta)


_s, _k = sp.symbols("s_ k_")


def tidy(expr: sp.Expr, eliminate: str = "sin") -> sp.Expr:
    """Put a rational expression in sin/cos of theta into factored form.

    The numerator is reduced modulo sin^2 + cos^2 - 1 (eliminating powers of
    ``eliminate`` above one) and factored; the denominator is only factored.
    Deterministic and fast,
    unlike ``sympy.simplify`` on these expressions.

    Parameters
    ----------
    expr : sympy.Expr
        A rational expression in ``sin(theta)`` and ``cos(theta)`` (and the
        parameters).
    eliminate : {"sin", "cos"}, optional
        Which function's powers above one are reduced away in the numerator
        (default ``"sin"``; any other value means ``"cos"``).

    Returns
    -------
    sympy.Expr
        An equal expression: factored numerator over factored denominator.

    Examples
    --------
    >>> import sympy as sp
    >>> from symgait.standing.symbols import theta
    >>> tidy(sp.sin(theta)**2 / sp.cos(theta) + sp.cos(theta))
    1/cos(theta)
    """
    e = sp.together(sp.sympify(expr).subs({_S: _s, _C: _k}))
    num, den = sp.fraction(e)
    var = _s if eliminate == "sin" else _k
    num = sp.rem(sp.expand(num), _s**2 + _k**2 - 1, var)
    return (sp.factor(num) / sp.factor(den)).subs({_s: _S, _k: _C})


def _affine(expr: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    e = sp.expand(expr)
    A = sp.factor(sp.cancel(sp.diff(e, tau)))
    B = e.subs(tau, 0)
    assert sp.diff(A, tau) == 0
    return A, B


def constraint_functions() -> dict[str, sp.Expr]:
    """The constraints (3.4) as ``g_i(theta, thetadot, tau) >= 0``.

    ``lift``: F_gy (3.4a); ``slip_posterior``: F_gx + mu F_gy (3.8a);
    ``slip_anterior``: mu F_gy - F_gx (3.8b); ``cop_heel``: F_gy (L_f - x_cop)
    (3.19a); ``cop_toe``: F_gy x_cop (3.19b); both COP forms are (3.4c)
    multiplied by F_gy > 0.
    """
    pend = mechanics.pendulum_equations()
    grf = mechanics.ground_reactions()
    stat = mechanics.foot_statics()
    sub = {thetaddot: pend["thetaddot"]}
    fgx = grf["F_gx"].subs(sub)
    fgy = grf["F_gy"].subs(sub)
    xc = stat["x_cop"]
    heel = sp.expand(sp.cancel(F_gy * (L_f - xc))).subs({F_gx: fgx, F_gy: fgy})
    toe = sp.expand(sp.cancel(F_gy * xc)).subs({F_gx: fgx, F_gy: fgy})
    return {
        "lift": fgy,
        "slip_posterior": fgx + mu * fgy,
        "slip_anterior": mu * fgy - fgx,
        "cop_heel": heel,
        "cop_toe": toe,
    }


def derive() -> DerivationSet:
    """Derive every result of chapter 3 and appendix A (slow: cached by the caller)."""
    from symgait.standing.printed import printed_forms

    r = derived_results()
    eqs = (_mechanics_equations(r) + _single_constraint_equations(r) + _combined_equations(r)
           + table_3_2(r["bound"], r["theta_star"], r["cr1"]) + [_table_3_4(r["bound"])])
    spec = bounds_function(r["bound"], r["values"], r["sides"], r["tau_lower"], r["tau_upper"],
                           r["controllable"], r["cr1"], r["cr2"])
    return DerivationSet(
        model="standing",
        title="Standing biped on a free foot-link (Yang 2007, chapter 3 and appendix A)",
        equations=eqs,
        printed=printed_forms(),
        functions=[spec],
        notes=NOTES,
    )


def derived_results() -> dict:
    """The derivation's intermediate results by name (bounds, critical values, ...)."""
    pend = mechanics.pendulum_equations()
    stat = mechanics.foot_statics()
    grf = mechanics.ground_reactions()
    gfun = constraint_functions()
    A, B = {}, {}
    for k in CONSTRAINTS:
        A[k], B[k] = _affine(gfun[k])
    # The thesis's Delta's, oriented so that (3.5a), (3.9a, b), (3.21a, b) read as printed.
    delta = {
        "lift": sp.factor(sp.cancel(M * A["lift"])),
        "slip_posterior": sp.factor(sp.cancel(-M * A["slip_posterior"])),
        "slip_anterior": sp.factor(sp.cancel(M * A["slip_anterior"])),
        "cop_heel": sp.expand(sp.cancel(M * A["cop_heel"])),
        "cop_toe": sp.expand(sp.cancel(M * A["cop_toe"])),
    }
    bound = {k: tidy(-B[k] / A[k]) for k in CONSTRAINTS}
    K2 = sp.Symbol("K2", positive=True)  # thetadot**2

    def crit_sq(diff: sp.Expr) -> sp.Expr:
        num = sp.numer(sp.together(diff))
        sol = sp.solve(sp.expand(num).subs(thetadot**2, K2), K2)
        assert len(sol) == 1
        return tidy(sol[0])

    d_sp_sa = tidy(bound["slip_posterior"] - bound["slip_anterior"])
    d_heel_toe = tidy(bound["cop_heel"] - bound["cop_toe"])
    cr1_sq = crit_sq(d_sp_sa)
    cr2_sq = crit_sq(d_heel_toe)
    cr1 = sp.sqrt(cr1_sq)
    cr2 = sp.sqrt(cr2_sq)
    # critical angles: Delta_2 = 0 and Delta_3 = 0, divided by m r cos(theta) (> 0)
    theta_star = _solve_angle(delta["slip_posterior"])
    theta_star_neg = _solve_angle(delta["slip_anterior"])
    # singular states: the tau-free constraint is a condition on thetadot
    lift0_sq = sp.solve(B["lift"].subs(theta, 0).subs(thetadot**2, K2), K2)[0]
    sp_star_sq = sp.solve(sp.expand(B["slip_posterior"].subs(theta, theta_star))
                          .subs(thetadot**2, K2), K2)[0]
    sa_star_sq = sp.solve(sp.expand(B["slip_anterior"].subs(theta, theta_star_neg))
                          .subs(thetadot**2, K2), K2)[0]
    d_sa_lift = tidy(bound["slip_anterior"] - bound["lift"])
    d_sp_lift = tidy(bound["slip_posterior"] - bound["lift"])
    a1 = tidy(cr2_sq - cr1_sq, eliminate="cos")
    # theta_tilde: the non-trivial zero of (A1), solved for sin(theta)
    s = sp.Symbol("s", real=True)
    a1_num = sp.numer(sp.together(a1))
    a1_s = sp.expand(a1_num.subs(_S, s))
    assert not a1_s.has(_C), a1_s
    roots = [z for z in sp.solve(a1_s, s) if z != 0]
    assert len(roots) == 1
    theta_tilde = sp.asin(sp.factor(roots[0]))
    tau_lower, tau_upper, controllable, sides, values = combined_bounds(A, B, bound)
    lower_336 = sp.Max(bound["slip_anterior"], bound["cop_toe"], evaluate=False)
    upper_336 = sp.Min(bound["slip_posterior"], bound["cop_heel"], evaluate=False)
    return {"pend": pend, "stat": stat, "grf": grf, "gfun": gfun, "A": A, "B": B, "delta": delta,
            "bound": bound, "d_sp_sa": d_sp_sa, "d_heel_toe": d_heel_toe, "cr1_sq": cr1_sq,
            "cr2_sq": cr2_sq, "cr1": cr1, "cr2": cr2, "theta_star": theta_star,
            "theta_star_neg": theta_star_neg, "lift0_sq": lift0_sq, "sp_star_sq": sp_star_sq,
            "sa_star_sq": sa_star_sq, "d_sa_lift": d_sa_lift, "d_sp_lift": d_sp_lift, "a1": a1,
            "theta_tilde": theta_tilde, "tau_lower": tau_lower, "tau_upper": tau_upper,
            "controllable": controllable, "sides": sides, "values": values, "lower_336": lower_336,
            "upper_336": upper_336}


def _table_3_4(bound: dict) -> Equation:
    """Table 3.4 as the bound pairs of regions 1, 2, 3."""
    return Equation(
        f"{Y}:T3.4", "table_3_4",
        sp.ImmutableMatrix([[bound["cop_toe"], bound["slip_posterior"]],
                            [bound["cop_toe"], bound["cop_heel"]],
                            [bound["slip_anterior"], bound["cop_heel"]]]),
        "Table 3.4: (lower, upper) bound of controllable regions 1, 2, 3 (rows); a state is in "
        "the region whose pair binds in D.tau_lower, D.tau_upper",
        lhs=r"\mathrm{regions}_{1,2,3}", assumptions=("-theta* < theta < theta*",),
        derived_from=(f"{Y}:3.36a",))


def _mechanics_equations(r: dict) -> list[Equation]:
    """(3.1)-(3.4): the pendulum, the foot-link statics, the ground reactions."""
    grf, pend, stat = (r[k] for k in ('grf', 'pend', 'stat'))
    return [
        Equation(f"{Y}:3.1a", "tau_eom", pend["tau"], "ankle torque from the pendulum's "
                 "equation of motion (Lagrange)", lhs=r"\tau",
                 assumptions=("ankle fixed (foot-link stationary)", "planar motion"),
                 derived_from=("mechanics:pendulum Lagrangian",)),
        Equation(f"{Y}:3.1b", "F_ax", pend["F_ax"], "horizontal force of the pendulum on the "
                 "foot-link (Newton)", lhs="F_{ax}", derived_from=(f"{Y}:3.1a",)),
        Equation(f"{Y}:3.1c", "F_ay", pend["F_ay"], "vertical force of the pendulum on the "
                 "foot-link (Newton)", lhs="F_{ay}", derived_from=(f"{Y}:3.1a",)),
        Equation(f"{Y}:3.2a", "F_ax_statics", stat["F_ax"], "foot-link horizontal equilibrium",
                 lhs="F_{ax}", derived_from=("mechanics:foot-link statics",)),
        Equation(f"{Y}:3.2b", "F_ay_statics", stat["F_ay"], "foot-link vertical equilibrium",
                 lhs="F_{ay}", derived_from=("mechanics:foot-link statics",)),
        Equation(f"{Y}:3.2c", "moment_ankle", sp.Eq(stat["moment"], 0),
                 "foot-link moment equilibrium about the ankle",
                 derived_from=("mechanics:foot-link statics",)),
        Equation(f"{Y}:3.3a", "tau", grf["tau"], "ankle torque", lhs=r"\tau",
                 derived_from=(f"{Y}:3.1a",)),
        Equation(f"{Y}:3.3b", "F_gx", grf["F_gx"], "horizontal ground reaction", lhs="F_{gx}",
                 derived_from=(f"{Y}:3.1b", f"{Y}:3.2a")),
        Equation(f"{Y}:3.3c", "F_gy", grf["F_gy"], "vertical ground reaction", lhs="F_{gy}",
                 derived_from=(f"{Y}:3.1c", f"{Y}:3.2b")),
        Equation(f"{Y}:3.4a", "no_lift", sp.Ge(F_gy, 0), "gravity (no-lift) constraint"),
        Equation(f"{Y}:3.4b", "no_slip", sp.Le(sp.Abs(F_gx), mu * F_gy),
                 "friction (no-slip) constraint"),
        Equation(f"{Y}:3.4c", "cop_inside", sp.And(sp.Ge(sp.Symbol("x_cop"), 0),
                                                   sp.Le(sp.Symbol("x_cop"), L_f)),
                 "centre-of-pressure constraint"),
        Equation(f"{Y}:3.4d", "x_cop", stat["x_cop"], "centre of pressure", lhs="x_{cop}",
                 derived_from=(f"{Y}:3.2c",)),
    ]


def _single_constraint_equations(r: dict) -> list[Equation]:
    """(3.5)-(3.23): each constraint's bound, critical angles and velocities."""
    (bound, cr1, cr2, d_sp_sa, delta, lift0_sq, sa_star_sq, sp_star_sq, theta_star,
     theta_star_neg) = (r[k] for k in (
        ('bound', 'cr1', 'cr2', 'd_sp_sa', 'delta', 'lift0_sq', 'sa_star_sq', 'sp_star_sq',
        'theta_star', 'theta_star_neg')))
    return [
        Equation(f"{Y}:3.5b", "Delta_1", delta["lift"], "coefficient of tau in the no-lift "
                 "constraint, times M", lhs=r"\Delta_1", derived_from=(f"{Y}:3.3c", f"{Y}:3.4a")),
        Equation(f"{Y}:3.6", "thetadot_lift0_sq", lift0_sq, "no-lift condition on thetadot^2 at "
                 "theta = 0 (tau drops out)", lhs=r"\dot\theta^2 \le",
                 derived_from=(f"{Y}:3.5b",)),
        Equation(f"{Y}:3.7c", "tau_lift", bound["lift"], "torque at the onset of foot lift",
                 lhs=r"\tau_{lift}", assumptions=("theta != 0",),
                 derived_from=(f"{Y}:3.3c", f"{Y}:3.4a")),
        Equation(f"{Y}:3.9c", "Delta_2", delta["slip_posterior"], "coefficient of tau in (3.8a), "
                 "times -M", lhs=r"\Delta_2", derived_from=(f"{Y}:3.3b", f"{Y}:3.3c")),
        Equation(f"{Y}:3.9d", "Delta_3", delta["slip_anterior"], "coefficient of tau in (3.8b), "
                 "times M", lhs=r"\Delta_3", derived_from=(f"{Y}:3.3b", f"{Y}:3.3c")),
        Equation(f"{Y}:3.10a", "theta_star", theta_star, "critical angle (Delta_2 = 0)",
                 lhs=r"\theta^*", derived_from=(f"{Y}:3.9c",)),
        Equation(f"{Y}:3.10b", "theta_star_neg", theta_star_neg, "critical angle (Delta_3 = 0)",
                 lhs=r"\theta_{cr2}", derived_from=(f"{Y}:3.9d",)),
        Equation(f"{Y}:3.11a", "thetadot_slip_star_sq", sp.factor(sp.radsimp(sp_star_sq)),
                 "no-posterior-slip condition on thetadot^2 at theta = theta*",
                 lhs=r"\dot\theta^2 \le", derived_from=(f"{Y}:3.10a",)),
        Equation(f"{Y}:3.11b", "thetadot_slip_star_neg_sq", sp.factor(sp.radsimp(sa_star_sq)),
                 "no-anterior-slip condition on thetadot^2 at theta = -theta*",
                 lhs=r"\dot\theta^2 \le", derived_from=(f"{Y}:3.10b",)),
        Equation(f"{Y}:3.11c", "thetadot_cr1", cr1, "critical angular velocity of friction",
                 lhs=r"\dot\theta_{cr1}", derived_from=(f"{Y}:3.13",)),
        Equation(f"{Y}:3.12b", "tau_slip_posterior", bound["slip_posterior"],
                 "torque at the onset of posterior slip", lhs=r"\tau_{slip-posterior}",
                 assumptions=("theta != theta*",), derived_from=(f"{Y}:3.9c",)),
        Equation(f"{Y}:3.12c", "tau_slip_anterior", bound["slip_anterior"],
                 "torque at the onset of anterior slip", lhs=r"\tau_{slip-anterior}",
                 assumptions=("theta != -theta*",), derived_from=(f"{Y}:3.9d",)),
        Equation(f"{Y}:3.13", "diff_slip", d_sp_sa, "tau_slip_posterior - tau_slip_anterior",
                 lhs=r"\tau_{slip-posterior} - \tau_{slip-anterior}",
                 derived_from=(f"{Y}:3.12b", f"{Y}:3.12c")),
        Equation(f"{Y}:3.21c", "Delta_4", delta["cop_heel"], "coefficient of tau in (3.20a), "
                 "times M", lhs=r"\Delta_4", derived_from=(f"{Y}:3.4d",)),
        Equation(f"{Y}:3.21d", "Delta_5", delta["cop_toe"], "coefficient of tau in (3.20b), "
                 "times M", lhs=r"\Delta_5", derived_from=(f"{Y}:3.4d",)),
        Equation(f"{Y}:3.22b", "tau_cop_heel", bound["cop_heel"],
                 "torque that puts the COP at the heel", lhs=r"\tau_{cop-heel}",
                 derived_from=(f"{Y}:3.21c",)),
        Equation(f"{Y}:3.22c", "tau_cop_toe", bound["cop_toe"],
                 "torque that puts the COP at the toe", lhs=r"\tau_{cop-toe}",
                 derived_from=(f"{Y}:3.21d",)),
        Equation(f"{Y}:3.23b", "thetadot_cr2", cr2, "critical angular velocity of the COP "
                 "constraint (tau_cop_heel = tau_cop_toe)", lhs=r"\dot\theta_{cr2}",
                 derived_from=(f"{Y}:3.22b", f"{Y}:3.22c")),
    ]


def _combined_equations(r: dict) -> list[Equation]:
    """(3.29)-(3.36), appendix A and the combined bounds for any angle."""
    (a1, controllable, cr1, cr2, d_sa_lift, d_sp_lift, lower_336, tau_lower, tau_upper,
     theta_tilde, upper_336) = (r[k] for k in (
        ('a1', 'controllable', 'cr1', 'cr2', 'd_sa_lift', 'd_sp_lift', 'lower_336', 'tau_lower',
        'tau_upper', 'theta_tilde', 'upper_336')))
    return [
        Equation(f"{Y}:3.29", "diff_sa_lift", d_sa_lift, "tau_slip_anterior - tau_lift "
                 "(section 3.5.1)", lhs=r"\tau_{slip-anterior} - \tau_{lift}",
                 derived_from=(f"{Y}:3.7c", f"{Y}:3.12c")),
        Equation(f"{Y}:3.5.1-sp-lift", "diff_sp_lift", d_sp_lift, "tau_slip_posterior - tau_lift "
                 "(section 3.5.1, unnumbered)", lhs=r"\tau_{slip-posterior} - \tau_{lift}",
                 derived_from=(f"{Y}:3.7c", f"{Y}:3.12b")),
        Equation(f"{Y}:3.36a", "bounds_336", sp.ImmutableMatrix([lower_336, upper_336]),
                 "combined bounds (lower, upper) for -theta* < theta < theta*",
                 lhs=r"(\tau_{lower}, \tau_{upper})",
                 assumptions=("-theta* < theta < theta*", "Delta_4 < 0 < Delta_5"),
                 derived_from=(f"{Y}:3.12b", f"{Y}:3.12c", f"{Y}:3.22b", f"{Y}:3.22c")),
        Equation(f"{Y}:3.36b", "thetadot_cr_min", sp.Min(cr1, cr2, evaluate=False),
                 "necessary velocity condition |thetadot| <= min(cr1, cr2)",
                 lhs=r"|\dot\theta| \le", derived_from=(f"{Y}:3.11c", f"{Y}:3.23b")),
        Equation(f"{Y}:A1", "diff_cr_sq", a1, "thetadot_cr2^2 - thetadot_cr1^2",
                 lhs=r"\dot\theta_{cr2}^2 - \dot\theta_{cr1}^2",
                 derived_from=(f"{Y}:3.11c", f"{Y}:3.23b")),
        Equation(f"{Y}:A5", "theta_tilde", theta_tilde, "angle below which the COP constraint "
                 "sets the critical velocity", lhs=r"\tilde\theta", derived_from=(f"{Y}:A1",)),
        Equation(f"{Y}:D.tau_lower", "tau_lower", tau_lower, "combined lower bound, any theta "
                 "(max of the lower-side bounds; +-oo encodes a singular constraint)",
                 lhs=r"\tau_{lower}", derived_from=tuple(f"{Y}:{x}" for x in (
                     "3.7c", "3.12b", "3.12c", "3.22b", "3.22c"))),
        Equation(f"{Y}:D.tau_upper", "tau_upper", tau_upper, "combined upper bound, any theta",
                 lhs=r"\tau_{upper}", derived_from=(f"{Y}:D.tau_lower",)),
        Equation(f"{Y}:D.controllable", "controllable", controllable, "a torque meets all "
                 "three constraints", derived_from=(f"{Y}:D.tau_lower", f"{Y}:D.tau_upper")),
    ]


def _pw(*args) -> sp.Piecewise:
    return sp.Piecewise(*args, evaluate=False)


def _solve_angle(delta: sp.Expr) -> sp.Expr:
    sols = sp.solve(sp.expand(delta / (m * r * _C)), theta)
    assert len(sols) == 1, sols
    return sols[0]


NOTES = """\
Pendulum on a free foot-link, seed `001_3a8d4396c689bdcf.txt` (Yang 2007), chapter 3 and
appendix A.  Conventions: origin at the toe, x from toe to heel, y up; theta clockwise positive
(posterior lean for theta > 0); tau counter-clockwise on the pendulum; M = I + m r^2.
Each constraint g_i >= 0 is affine in tau, g_i = A_i tau + B_i; its bound -B_i/A_i is a lower
bound where A_i > 0 and an upper bound where A_i < 0.  Delta_1..Delta_5 are M A_i up to the
orientation the thesis uses.  Symbols m, m_f, g, r, I, a, b, L_f, mu, c are positive."""


def combined_bounds(A, B, bound):
    """Combined bounds for any theta, with the singular states as limits.

    Returns ``(tau_lower, tau_upper, controllable, sides, values)``.  For each
    constraint, ``side`` is +1 (lower bound), -1 (upper bound) or 0 (singular:
    tau drops out); ``value`` is the bound, or at a singular state ``-oo``
    when the remaining velocity condition holds and ``+oo`` when it fails,
    which is the limit of the bound seen as a lower bound.

    Parameters
    ----------
    A, B : dict of str to sympy.Expr
        Slope and offset of each constraint ``g_k = A_k tau + B_k >= 0``, keyed by
        the names of :data:`CONSTRAINTS`.
    bound : dict of str to sympy.Expr
        The single-constraint bounds ``-B_k / A_k`` (unused; kept for the
        caller's symmetry with :func:`table_3_2`).

    Returns
    -------
    tau_lower, tau_upper : sympy.Expr
        Max of the lower-bound terms and min of the upper-bound terms.
    controllable : sympy.Rel
        ``tau_lower <= tau_upper``.
    sides, values : dict of str to sympy.Piecewise
        Per constraint: +1 / -1 / 0 and the bound (or +-oo at singular states).
    """
    delta_dimless = {
        "lift": _S,
        "slip_posterior": _C - mu * _S,
        "slip_anterior": _C + mu * _S,
        "cop_heel": A["cop_heel"],
        "cop_toe": A["cop_toe"],
    }
    eps = sp.Float(SINGULAR_EPS)
    sides, values = {}, {}
    for k in CONSTRAINTS:
        d = delta_dimless[k]
        regular = sp.Abs(d) > eps
        sign_A = sp.sign(sp.cancel(A[k] / d))  # A_k = (positive factor) * d
        assert sign_A in (1, -1), (k, sign_A)
        safe_A = _pw((A[k], regular), (sign_A, True))
        val = -B[k] / safe_A
        singular_val = _pw((-sp.oo, B[k] >= 0), (sp.oo, True))
        values[k] = _pw((val, regular), (singular_val, True))
        pos = d > eps if sign_A == 1 else d < -eps
        neg = d < -eps if sign_A == 1 else d > eps
        sides[k] = _pw((1, pos), (-1, neg), (0, True))
    lower_terms = [_pw((values[k], sp.Ge(sides[k], 0)), (-sp.oo, True))
                   for k in CONSTRAINTS]
    upper_terms = [_pw((values[k], sp.Lt(sides[k], 0)), (sp.oo, True))
                   for k in CONSTRAINTS]
    tau_lower = sp.Max(*lower_terms, evaluate=False)
    tau_upper = sp.Min(*upper_terms, evaluate=False)
    controllable = sp.Le(tau_lower, tau_upper)
    return tau_lower, tau_upper, controllable, sides, values


def table_3_2(bound, theta_star, cr1) -> list[Equation]:
    """Table 3.2: bounds of the gravity and friction constraints, as printed case logic.

    The singular columns theta = -theta* and theta = theta* are taken as
    ``|theta -+ theta*| <= 1e-12`` so that a floating-point theta* selects them.

    Parameters
    ----------
    bound : dict of str to sympy.Expr
        The single-constraint torque bounds, keyed by constraint name (uses
        ``slip_posterior`` and ``slip_anterior``).
    theta_star : sympy.Expr
        The critical angle theta* (3.13).
    cr1 : sympy.Expr
        The friction critical velocity (3.11c).

    Returns
    -------
    list of Equation
        One equation ``yang2007:T3.2``: the matrix ``(lower, upper)`` as
        nested piecewise expressions in theta and thetadot.
    """
    ts = theta_star
    eps = sp.Float(SINGULAR_EPS)
    slow = sp.Abs(thetadot) <= cr1
    at_neg = sp.Abs(theta + ts) <= eps
    at_pos = sp.Abs(theta - ts) <= eps
    lower = _pw(
        (_pw((-sp.oo, slow), (sp.oo, True)), at_neg),
        (-sp.oo, theta < -ts),
        (_pw((bound["slip_anterior"], slow), (sp.oo, True)), at_pos),
        (_pw((bound["slip_anterior"], slow), (sp.oo, True)), theta < ts),
        (_pw((bound["slip_anterior"], slow), (bound["slip_posterior"], True)), True),
    )
    upper = _pw(
        (_pw((bound["slip_posterior"], slow), (-sp.oo, True)), at_neg),
        (_pw((bound["slip_posterior"], slow), (bound["slip_anterior"], True)), theta < -ts),
        (_pw((sp.oo, slow), (-sp.oo, True)), at_pos),
        (_pw((bound["slip_posterior"], slow), (-sp.oo, True)), theta < ts),
        (sp.oo, True),
    )
    return [Equation(f"{Y}:T3.2", "table_3_2", sp.ImmutableMatrix([lower, upper]),
                     "Table 3.2 case logic: (lower, upper) bound of gravity and friction "
                     "(+-oo: unbounded side; lower > upper: no torque)",
                     lhs=r"(\tau_{lower}, \tau_{upper})_{T3.2}",
                     derived_from=(f"{Y}:3.13", f"{Y}:3.29", f"{Y}:3.5.1-sp-lift"))]


def bounds_function(bound, values, sides, tau_lower, tau_upper, controllable, cr1, cr2):
    """The generated function ``standing_bounds(x, p)`` and its state Jacobians.

    Parameters
    ----------
    bound : dict of str to sympy.Expr
        Single-constraint bounds (unused; the generated outputs use ``values``).
    values, sides : dict of str to sympy.Expr
        Per constraint: the bound (+-oo at singular states) and its side
        (+1 lower, -1 upper, 0 singular), as from :func:`combined_bounds`.
    tau_lower, tau_upper : sympy.Expr
        Combined bounds.
    controllable : sympy.Rel
        ``tau_lower <= tau_upper``.
    cr1, cr2 : sympy.Expr
        Friction and centre-of-pressure critical velocities.

    Returns
    -------
    FunctionSpec
        ``standing_bounds`` with inputs ``x = (theta, thetadot)`` and
        ``p = (m, m_f, g, r, I, a, b, L_f, mu, c)``, one output per bound and
        the Jacobians of the bounds and critical velocities with respect to ``x``.
    """
    outputs = tuple((f"tau_{k}", (values[k],)) for k in CONSTRAINTS)
    outputs += (
        ("tau_lower", (tau_lower,)),
        ("tau_upper", (tau_upper,)),
        ("thetadot_cr1", (cr1,)),
        ("thetadot_cr2", (cr2,)),
        ("side", tuple(sides[k] for k in CONSTRAINTS)),
        ("controllable", (controllable,)),
    )
    jac_names = [f"tau_{k}" for k in CONSTRAINTS] + [
        "tau_lower", "tau_upper", "thetadot_cr1", "thetadot_cr2"]
    return FunctionSpec(
        name="standing_bounds",
        inputs=(("x", STATE), ("p", PARAMS)),
        outputs=outputs,
        jacobians=tuple((n, "x") for n in jac_names),
        description="torque bounds of the standing biped (Yang 2007, ch. 3); "
        "x = (theta, thetadot), p = (m, m_f, g, r, I, a, b, L_f, mu, c); "
        "side: +1 lower, -1 upper, 0 singular (bound = -inf: no restriction, +inf: violated)",
    )


