"""SymPy derivations of chapters 2, 4 and 5 (switching controller, saltation, Taylor maps)."""

from __future__ import annotations

import sympy as sp

from symgait.symbolic import DerivationSet, Equation

Y = "yang2007"


def closed_loop_field():
    """Region-1 field of (4.2)/(4.3) and its symbols ``(f, (x1, x2), (kp, kd))``."""
    from symgait.standing import symbols as S

    x1, x2, kp, kd = sp.symbols("x_1 x_2 k_p k_d", real=True)
    f = sp.Matrix([x2, (S.m * S.g * S.r * sp.sin(x1) - (kp * x1 + kd * x2)) / S.M])
    return f, (x1, x2), (kp, kd)


def normal_matrix_order2() -> sp.Matrix:
    """Normal-equation matrix of the second-order map for one neighbour (5.17)-(5.19).

    Rows are ``-(1/2) dPi/da_k`` divided by the numeric factor of the monomial
    that multiplies ``a_k`` in ``J v`` (the scaling the thesis uses in (5.18)).
    """
    v1, v2, z1 = sp.symbols("v_1 v_2 Z_1", real=True)
    A = sp.symbols("a_1:6")
    J11 = A[0] + A[1] * v1 / 2 + A[2] * v2 / 2
    J12 = A[3] + A[2] * v1 / 2 + A[4] * v2 / 2
    Pi = (z1 - J11 * v1 - J12 * v2) ** 2
    rows = []
    for ak in A:
        eq = sp.expand(-sp.diff(Pi, ak) / 2)
        phi_k = sp.expand(sp.diff(J11 * v1 + J12 * v2, ak))
        coeff = sp.Poly(phi_k, v1, v2).coeffs()[0]
        rows.append([sp.expand(-sp.diff(eq, al) / coeff) for al in A])
    return sp.Matrix(rows)


def derive() -> DerivationSet:
    """Every derived result of this model (cached by the caller)."""
    from symgait.lyapunov.printed import printed_forms
    from symgait.lyapunov.saltation import derive_biped_saltation, derive_saltation

    f, (x1, x2), (kp, kd) = closed_loop_field()
    F = f.jacobian([x1, x2])
    F0 = F.subs(x1, 0)
    lam = sp.Symbol("lambda")
    eig = sp.solve(sp.det(F0 - lam * sp.eye(2)), lam)
    eig = sorted(eig, key=lambda e: sp.default_sort_key(e))
    S_gen, syms = derive_saltation(2)
    G_id = {syms["G"][i, j]: (1 if i == j else 0) for i in range(2) for j in range(2)}
    S_12 = S_gen.subs(G_id)
    swap = {**dict(zip(syms["f1"], syms["f2"], strict=True)),
            **dict(zip(syms["f2"], syms["f1"], strict=True))}
    S_21 = S_12.subs(swap, simultaneous=True)
    S_biped, h = derive_biped_saltation()
    d, o = sp.symbols("d_E N_Tay", integer=True, positive=True)
    n_p = sp.binomial(d + o, o) - 1
    from symgait.lyapunov.localmaps import monomial_exponents

    table = sp.ImmutableMatrix(7, 8, lambda i, j: len(monomial_exponents(j + 1, i + 1)))
    eqs = [
        Equation(f"{Y}:4.2", "closed_loop_field", sp.ImmutableMatrix(f),
                 "state-space form of the PD region (Region 1) of the switching controller",
                 lhs=r"f_1(x)", assumptions=("x = (theta, thetadot)", "tau = k_p x_1 + k_d x_2"),
                 derived_from=(f"{Y}:3.1a", f"{Y}:4.1")),
        Equation(f"{Y}:4.7", "F1", sp.ImmutableMatrix(F), "Jacobian of the Region-1 field",
                 lhs="F_1", derived_from=(f"{Y}:4.2",)),
        Equation(f"{Y}:D.upright_eigenvalues", "upright_eigenvalues", sp.ImmutableMatrix(eig),
                 "eigenvalues of the closed loop linearised at upright (the model-based "
                 "exponents once settled are their real parts)", lhs=r"\lambda_{1,2}",
                 derived_from=(f"{Y}:4.7",)),
        Equation(f"{Y}:2.16", "saltation", sp.ImmutableMatrix(S_gen),
                 "Mueller's transition condition for the tangent vectors (saltation matrix)",
                 lhs=r"\partial \delta x^+ / \partial \delta x^-",
                 assumptions=("H f_1 != 0 (transversal crossing)",),
                 derived_from=(f"{Y}:2.9", f"{Y}:2.10")),
        Equation(f"{Y}:4.39", "saltation_1_2", sp.ImmutableMatrix(S_12),
                 "saltation matrix of a switch Region 1 -> 2 (G = I)", lhs="S_{12}",
                 derived_from=(f"{Y}:2.16", f"{Y}:4.38")),
        Equation(f"{Y}:4.55", "saltation_2_1", sp.ImmutableMatrix(S_21),
                 "saltation matrix of the switch back Region 2 -> 1 (G = I)", lhs="S_{21}",
                 derived_from=(f"{Y}:2.16", f"{Y}:4.54")),
        Equation(f"{Y}:D.saltation_biped", "saltation_biped_minus_identity",
                 sp.ImmutableMatrix(S_biped),
                 "S - I for any switch of the controller: proportional to the indicator "
                 "h = tau_old - tau_new, hence zero on the switching surface", lhs="S - I",
                 assumptions=(f"h = {h}",), derived_from=(f"{Y}:4.39", f"{Y}:3.1a")),
        Equation(f"{Y}:5.6", "n_parameters", n_p,
                 "number of coefficients of an order-N_Tay Taylor map in d_E variables "
                 "(monomials of degree 1..N_Tay)", lhs="N_p"),
        Equation(f"{Y}:T5.1", "table_5_1", table, "Table 5.1 by counting monomials "
                 "(rows N_Tay = 1..7, columns d_E = 1..8)", derived_from=(f"{Y}:5.6",)),
        Equation(f"{Y}:5.19e", "normal_matrix", sp.ImmutableMatrix(normal_matrix_order2()),
                 "normal equations of the second-order map, d_E = 2, one neighbour "
                 "(rows scaled as in (5.18))", lhs="C", derived_from=(f"{Y}:5.17",)),
    ]
    eqs += nsfd_equations() + switch_point_equations()
    return DerivationSet(model="lyapunov",
                         title="Switching balance control and Lyapunov exponents "
                         "(Yang 2007, chapters 2, 4, 5)",
                         equations=eqs, printed=printed_forms(), notes=NOTES)


def nsfd_equations() -> list:
    """Equations of the NSFD scheme inside a region ((2.30), (4.11), (4.21), (4.23), (4.12),
    (4.16), (4.24), (4.28)) and of the switch-point scheme of the switch 1 -> 2 ((4.45)-(4.51))."""
    from symgait.lyapunov.nsfd_scheme import (
        derive_denominator,
        derive_region1_velocity,
        derive_tangent_update,
        nsfd_symbols,
        saturated_field,
    )
    from symgait.lyapunov.switch_points import derive_jump_update

    s = nsfd_symbols()
    eqs = [
        Equation(f"{Y}:2.30", "nsfd_denominator", derive_denominator(),
                 "denominator function of (2.29): the step for which the forward difference "
                 "is exact for dx/dt = -R* x", lhs=r"\phi(h, R^*)"),
        Equation(f"{Y}:4.11", "nsfd_region1_velocity", derive_region1_velocity(),
                 "PD-region velocity update with the damping at the new time", lhs="x_2^{new}",
                 derived_from=(f"{Y}:4.5",)),
        Equation(f"{Y}:4.23", "nsfd_tangent_negative", derive_tangent_update("neg"),
                 "tangent update for f_j22 < 0 (x_5 -> 2 x_5^new - x_5); (4.11) with j = 1",
                 lhs="x_5^{new}", derived_from=(f"{Y}:4.10", f"{Y}:4.22")),
        Equation(f"{Y}:4.21", "nsfd_tangent_positive", derive_tangent_update("pos"),
                 "tangent update for f_j22 > 0 (x_5 -> 2 x_5 - x_5^new)", lhs="x_5^{new}",
                 derived_from=(f"{Y}:4.20",)),
    ]
    for n, row, rule in ((45, "top", "pos"), (47, "top", "neg"), (49, "bottom", "pos"),
                         (51, "bottom", "neg")):
        eqs.append(Equation(f"{Y}:4.{n}", f"nsfd_jump_{row}_{rule}", derive_jump_update(row, rule),
                            f"switch-point scheme (Region 1 -> 2), {row} row, non-local rule "
                            f"for {'alpha_1 h_11' if row == 'top' else 'beta_1 h_12'} "
                            f"{'> 0' if rule == 'pos' else '< 0'}",
                            lhs="x_3^{new}" if row == "top" else "x_5^{new}",
                            derived_from=(f"{Y}:4.43",)))
    for eq_id, name, k, what in ((f"{Y}:4.12", "f22", "cop_heel", "upper bound, heel COP"),
                                 (f"{Y}:4.24", "f32", "cop_toe", "lower bound, toe COP")):
        f = saturated_field(k)
        eqs.append(Equation(eq_id, f"nsfd_{name}", f, f"saturated field ({what})",
                            lhs=f"f_{{{name[1:]}}}", assumptions=("c = L_f/2 - a",),
                            derived_from=(f"{Y}:3.1a",)))
        n = eq_id.split(":")[1].split(".")[1]
        jac_id = f"{Y}:4.{int(n) + 4}"
        eqs.append(Equation(f"{jac_id}a", f"nsfd_{name}1", sp.diff(f, s["x1"]),
                            f"d f_{name[1:]} / d x_1", lhs=f"f_{{{name[1:]}1}}",
                            derived_from=(eq_id,)))
        eqs.append(Equation(f"{jac_id}b", f"nsfd_{name}2", sp.diff(f, s["x2"]),
                            f"d f_{name[1:]} / d x_2", lhs=f"f_{{{name[1:]}2}}",
                            derived_from=(eq_id,)))
    return eqs


def switch_point_equations() -> list:
    """The switch-point schemes of 4.4.2 for the switches 2 -> 1, 1 -> 3, 3 -> 1 ((4.58)-(4.99)),
    derived from the transition condition (2.16) with G = I and the non-local rules."""
    from symgait.lyapunov import switch_points as nsfd

    eqs = []
    for k, jump, step, upd in ((2, "4.58", "4.59", (61, 63, 65, 67)),
                               (3, "4.74", "4.75", (77, 79, 81, 83)),
                               (4, "4.90", "4.91", (93, 95, 97, 99))):
        before, after, j = nsfd.SWITCHES[k]
        what = f"switch {before} -> {after}"
        eqs.append(Equation(f"{Y}:{jump}", f"nsfd_jump{k}_matrix",
                            sp.ImmutableMatrix(nsfd.derive_jump_matrix(k)),
                            f"tangent frame across the {what}: S X with the field after the "
                            f"switch written through alpha_{k}, beta_{k}", lhs="X^{new}",
                            derived_from=(f"{Y}:2.16",)))
        eqs.append(Equation(f"{Y}:{step}", f"nsfd_switch{k}_state",
                            sp.ImmutableMatrix(nsfd.derive_switch_state_step(k)),
                            f"state step from the switch point ({what}): the scheme of "
                            f"Region {after}", lhs="(x_1^{new}, x_2^{new})",
                            derived_from=(f"{Y}:4.11" if after == 1 else f"{Y}:4.31",)))
        for n, row, rule in zip(upd, ("top", "top", "bottom", "bottom"),
                                ("pos", "neg", "pos", "neg"), strict=True):
            which = f"alpha_{k} h_{j}1" if row == "top" else f"beta_{k} h_{j}2"
            eqs.append(Equation(f"{Y}:4.{n}", f"nsfd_jump{k}_{row}_{rule}",
                                nsfd.derive_jump_update(row, rule, k),
                                f"switch-point scheme ({what}), {row} row, non-local rule for "
                                f"{which} {'> 0' if rule == 'pos' else '< 0'}",
                                lhs="x_3^{new}" if row == "top" else "x_5^{new}",
                                derived_from=(f"{Y}:{jump}",)))
    for k, n_ind, n_mu, n_exp, n_ab in ((3, "4.68", "4.71", "4.72", "4.73"),
                                         (4, "4.84", "4.87", "4.88", "4.89")):
        before, after, _ = nsfd.SWITCHES[k]
        what = f"switch {before} -> {after}"
        S = nsfd.derive_switch_saltation(k)
        X = nsfd.switch_symbols(k)["X"]
        eqs += [
            Equation(f"{Y}:{n_ind}", f"indicator_{k}", nsfd.derive_indicator(k),
                     f"indicator of the {what}: tau_PD - tau_lower", lhs=f"h_{k}",
                     derived_from=(f"{Y}:4.1",)),
            Equation(f"{Y}:{n_mu}", f"saltation_{before}_{after}", sp.ImmutableMatrix(S),
                     f"transition condition of the {what} (G = I)",
                     lhs=r"\partial \delta x^+ / \partial \delta x^-",
                     derived_from=(f"{Y}:2.16",)),
            Equation(f"{Y}:{n_exp}", f"saltation_{before}_{after}_frame",
                     sp.ImmutableMatrix((S * X).applyfunc(sp.simplify)),
                     f"the transition condition applied to the tangent frame ({what})",
                     lhs="X^{new}", derived_from=(f"{Y}:{n_mu}",)),
            Equation(f"{Y}:{n_ab}", f"alpha_beta_{k}",
                     sp.ImmutableMatrix(nsfd.derive_alpha_beta(k)),
                     f"(alpha_{k}, beta_{k}): I - S = (alpha_{k}; beta_{k}) H ({what})",
                     lhs=rf"(\alpha_{k}, \beta_{k})", derived_from=(f"{Y}:{n_mu}",)),
        ]
    return eqs


NOTES = """\
Seed `001_3a8d4396c689bdcf.txt` (Yang 2007), chapters 2, 4 and 5. The standing biped's
constraints come from `symgait.standing`; x = (theta, thetadot), M = I + m r^2.
The switching controller's field is continuous at every switch, so the saltation matrix
(2.16) is the identity there (`yang2007:D.saltation_biped`)."""
