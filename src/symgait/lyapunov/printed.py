"""Printed formulas of chapters 2, 4 and 5 of seed 001 (Yang 2007), transcribed as data.

Each :class:`~symgait.symbolic.Printed` is a faithful transcription, typos
included; ``symgait.lyapunov.model.errata`` compares them with the derivation.
"""

from __future__ import annotations

import sympy as sp

SEED = "001_3a8d4396c689bdcf.txt"


def _syms():
    from symgait.standing import symbols as S

    x1, x2, kp, kd = sp.symbols("x_1 x_2 k_p k_d", real=True)
    return S, x1, x2, kp, kd


def printed_forms() -> list:
    """All transcribed printed formulas of chapters 2, 4, 5."""
    from symgait.symbolic import Printed

    S, x1, x2, kp, kd = _syms()
    M = S.M
    tau_pd = kp * x1 + kd * x2
    out = [
        Printed(
            "yang2007:4.2",
            r"f_1(x) = \{ \frac{x_2}{M}, \frac{mgr \sin x_1 - \tau_{PD}}{M} \}",
            sp.Matrix([x2 / M, (S.m * S.g * S.r * sp.sin(x1) - tau_pd) / M]),
            note="The first component of the state-space form (4.2) is printed as x_2/M in "
            "all three regions; the kinematic equation is d theta/dt = thetadot = x_2 "
            "(as (4.3) and (4.5) print it). Harmless in the thesis's own scheme (4.11), "
            "which uses x_1 + h x_2.",
            seed=SEED),
        Printed(
            "yang2007:4.7",
            r"F_1 = [[0, 1], [(mgr\cos x_1 - k_p)/M, -k_v/M]]",
            sp.Matrix([[0, 1], [(S.m * S.g * S.r * sp.cos(x1) - kp) / M, -kd / M]]),
            seed=SEED),
        Printed(
            "yang2007:4.39",
            r"\delta x^+ = G_1\delta x^- - [G_1 f_1 - f_2]\frac{H_1 \delta x^-}{H_1 f_1}",
            _mueller_printed(denominator="f1"),
            seed=SEED),
        Printed(
            "yang2007:4.57",
            r"\alpha_2 = \frac{f_{21} - f_{11}}{h_{11}f_{11} + h_{12}f_{12}}, "
            r"\beta_2 = \frac{f_{22} - f_{12}}{h_{11}f_{11} + h_{12}f_{12}}",
            _mueller_printed(denominator="f1", swap=True),
            note="For the switch back from Region 2 to Region 1, (4.55)-(4.56) divide by "
            "H f_2(x^-) (the field before the switch), but (4.57) divides by "
            "h_11 f_11 + h_12 f_12 = H f_1. Harmless for this controller only because the "
            "field is continuous at the switch (f_1 = f_2 on h = 0, so the saltation matrix "
            "is the identity); for a general switch the correction is wrong.",
            seed=SEED, derived_name="yang2007:4.55"),
        Printed(
            "yang2007:5.6",
            r"N_p = \prod_{k=1}^{N_{Tay}} \frac{d_E + k}{k} - 1 = \frac{(d_E+N_{Tay})!}"
            r"{d_E! N_{Tay}!} - 1",
            _np_printed(),
            seed=SEED),
        Printed(
            "yang2007:T5.1",
            "Table 5.1 (N_p for N_Tay = 1..7, d_E = 1..8)",
            sp.ImmutableMatrix(TABLE_5_1),
            seed=SEED),
        Printed(
            "yang2007:5.19e",
            r"C (5.19e), rows of (5.18a)-(5.18e)",
            _c_printed(),
            seed=SEED),
    ]
    return out + printed_nsfd(SEED) + printed_switch_points()


#: Table 5.1 as printed (rows N_Tay = 1..7, columns d_E = 1..8).
TABLE_5_1 = [
    [1, 2, 3, 4, 5, 6, 7, 8],
    [2, 5, 9, 14, 20, 27, 35, 44],
    [3, 9, 19, 34, 55, 83, 119, 164],
    [4, 14, 34, 69, 125, 209, 329, 494],
    [5, 20, 55, 125, 251, 461, 791, 1286],
    [6, 27, 83, 209, 461, 923, 1715, 3002],
    [7, 35, 119, 329, 791, 1715, 3431, 6434],
]


def _mueller_printed(denominator: str, swap: bool = False) -> sp.Matrix:
    """Mueller's transition matrix with G = I as printed: I - (f_a - f_b) H / (H f_den)."""
    f1 = sp.Matrix(sp.symbols("f1_1:3"))
    f2 = sp.Matrix(sp.symbols("f2_1:3"))
    H = sp.Matrix([sp.symbols("H_1:3")])
    before, after = (f2, f1) if swap else (f1, f2)
    den = (H * (f1 if denominator == "f1" else f2))[0]
    return sp.eye(2) - (before - after) * H / den


def _np_printed() -> sp.Expr:
    d, o, k = sp.symbols("d_E N_Tay k", integer=True, positive=True)
    return sp.Product((d + k) / k, (k, 1, o)) - 1


def _c_printed() -> sp.Matrix:
    """(5.19e) for one neighbour (the sums over neighbours are sums of this)."""
    v1, v2 = sp.symbols("v_1 v_2", real=True)
    h = sp.Rational(1, 2)
    return sp.Matrix([
        [v1**2, h * v1**3, v1**2 * v2, v1 * v2, h * v1 * v2**2],
        [v1**3, h * v1**4, v1**3 * v2, v1**2 * v2, h * v1**2 * v2**2],
        [v1**2 * v2, h * v1**3 * v2, v1**2 * v2**2, v1 * v2**2, h * v1 * v2**3],
        [v1 * v2, h * v1**2 * v2, v1 * v2**2, v2**2, h * v2**3],
        [v1 * v2**2, h * v1**2 * v2**2, v1 * v2**3, v2**3, h * v2**4],
    ])


def printed_switch_points() -> list:
    """Transcriptions of the switch-point schemes (4.58)-(4.99) (switches 2 -> 1, 1 -> 3,
    3 -> 1 of 4.4.2).

    Only the first line of each pair is transcribed (the ``x_4``, ``x_6`` lines are the same
    with ``x_3 -> x_4``, ``x_5 -> x_6``); the rules (4.60), (4.62), ... are the substitutions
    the derivation makes, and (4.69), (4.70), (4.85), (4.86) are the definitions
    ``H = [dh/dx_1, dh/dx_2]``, ``G = I`` it uses.
    """
    return printed_switch_updates() + printed_switch_conditions()


#: Why the printed state step from the switch point (4.59), (4.75), (4.91) is not the scheme
#: of the region entered.
STEP_NOTES = {
    2: "After the switch 2 -> 1 the state is in Region 1, whose scheme is (4.11) (PD field, "
       "damping at the new time); the print repeats (4.43)'s Region-2 field f_22. On the "
       "switching surface f_22 = f_12 (tau_PD = tau_upper), so at the switch point itself "
       "the two steps differ only by O(h^2), but the printed formula is not Region 1's.",
    3: "After the switch 1 -> 3 the state is in Region 3 (saturated at the lower, toe-COP "
       "bound), whose scheme is x_2 + h f_32(x_1^new, x_2) (4.31); the print repeats "
       "(4.43)'s f_22 (the upper, heel-COP bound). At the switch point f_22 - f_32 = "
       "(tau_lower - tau_upper)/M, O(1): the printed step would put an O(h) error in the "
       "velocity at every 1 -> 3 switch (Table 3.3: (tau_upper - tau_lower)/M is 1.9-2.0 "
       "rad/s^2 on the switching surface, i.e. 1e-3 rad/s at h = 5e-4).",
    4: "After the switch 3 -> 1 the state is in Region 1 (scheme (4.11)); the print repeats "
       "(4.43)'s f_22. At the switch point f_22 - f_12 = (tau_PD - tau_upper)/M = "
       "(tau_lower - tau_upper)/M, O(1): an O(h) velocity error at every 3 -> 1 switch "
       "(about 1e-3 rad/s at h = 5e-4, Table 3.3).",
}


def printed_switch_updates() -> list:
    """(4.58)-(4.67), (4.74)-(4.83), (4.90)-(4.99): jump, state step and non-local updates of
    the switches 2 -> 1, 1 -> 3, 3 -> 1."""
    from symgait.lyapunov.nsfd_scheme import nsfd_symbols
    from symgait.lyapunov.switch_points import switch_symbols
    from symgait.symbolic import Printed

    s = nsfd_symbols()
    h, x1, x2, x1n = s["h"], s["x1"], s["x2"], s["x1n"]
    x3, x5, x3n = s["x3"], s["x5"], s["x3n"]
    out = []
    for k, (jump, step, upd) in ((2, ("4.58", "4.59", (61, 63, 65, 67))),
                                 (3, ("4.74", "4.75", (77, 79, 81, 83))),
                                 (4, ("4.90", "4.91", (93, 95, 97, 99)))):
        sy = switch_symbols(k)
        al, be, X = sy["alpha"], sy["beta"], sy["X"]
        hj1, hj2 = sy["H"]
        j = str(hj1)[2]
        A, B = f"\\alpha_{k}", f"\\beta_{k}"
        out.append(Printed(
            f"yang2007:{jump}",
            rf"X^{{new}} = X - [[{A} h_{{{j}1}} x_3 + {A} h_{{{j}2}} x_5, {A} h_{{{j}1}} x_4 + "
            rf"{A} h_{{{j}2}} x_6], [{B} h_{{{j}1}} x_3 + {B} h_{{{j}2}} x_5, {B} h_{{{j}1}} "
            rf"x_4 + {B} h_{{{j}2}} x_6]]",
            X - sp.Matrix([[al * hj1 * X[0, c] + al * hj2 * X[1, c] for c in range(2)],
                           [be * hj1 * X[0, c] + be * hj2 * X[1, c] for c in range(2)]]),
            seed=SEED))
        out.append(Printed(
            f"yang2007:{step}",
            r"x_1^{new} = x_1 + hx_2, x_2^{new} = \{x_2 + hf_{22}(x_1^{new}, x_2)\}",
            sp.Matrix([x1 + h * x2, x2 + h * printed_f22().subs(x1, x1n)]),
            note=STEP_NOTES[k], seed=SEED))
        n_tp, n_tn, n_bp, n_bn = upd
        out += [
            Printed(f"yang2007:4.{n_tp}", rf"x_3^{{new}} = \{{(1 + {A} h_{{{j}1}})x_3 - {A} "
                    rf"h_{{{j}2}}x_5\}} / (1 + 2{A} h_{{{j}1}})",
                    ((1 + al * hj1) * x3 - al * hj2 * x5) / (1 + 2 * al * hj1), seed=SEED),
            Printed(f"yang2007:4.{n_tn}", rf"x_3^{{new}} = \{{(1 - 2{A} h_{{{j}1}})x_3 - {A} "
                    rf"h_{{{j}2}}x_5\}} / (1 - {A} h_{{{j}1}})",
                    ((1 - 2 * al * hj1) * x3 - al * hj2 * x5) / (1 - al * hj1), seed=SEED),
            Printed(f"yang2007:4.{n_bp}", rf"x_5^{{new}} = \{{(1 + {B} h_{{{j}2}})x_5 - {B} "
                    rf"h_{{{j}1}}x_3^{{new}}\}} / (1 + 2{B} h_{{{j}2}})",
                    ((1 + be * hj2) * x5 - be * hj1 * x3n) / (1 + 2 * be * hj2), seed=SEED),
            Printed(f"yang2007:4.{n_bn}", rf"x_5^{{new}} = \{{(1 - 2{B} h_{{{j}2}})x_5 - {B} "
                    rf"h_{{{j}1}}x_3^{{new}}\}} / (1 - {B} h_{{{j}2}})",
                    ((1 - 2 * be * hj2) * x5 - be * hj1 * x3n) / (1 - be * hj2), seed=SEED),
        ]
    return out


def printed_switch_conditions() -> list:
    """(4.68), (4.71)-(4.73), (4.84), (4.87)-(4.89): indicator, transition condition, its
    expansion and ``(alpha_k, beta_k)`` of the switches 1 -> 3 and 3 -> 1."""
    from symgait.lyapunov.nsfd_scheme import nsfd_symbols
    from symgait.lyapunov.switch_points import switch_symbols
    from symgait.symbolic import Printed

    s = nsfd_symbols()
    x1, x2 = s["x1"], s["x2"]
    out = []
    # switches 1 -> 3 and 3 -> 1: indicator, transition condition, its expansion, alpha, beta
    kp, kd = s["kp"], s["kd"]
    tau_lower = sp.Symbol("tau_lower", real=True)
    for k, n_ind, n_mu, n_exp, n_ab in ((3, "4.68", "4.71", "4.72", "4.73"),
                                         (4, "4.84", "4.87", "4.88", "4.89")):
        sy = switch_symbols(k)
        fb, fa, H, X = sy["fb"], sy["fa"], sy["H"], sy["X"]
        b, a = (1, 3) if k == 3 else (3, 1)
        den = (H * fb)[0]
        HX = H * X
        out += [
            Printed(f"yang2007:{n_ind}",
                    r"h_3 = \tau_{ctr} - \tau_{lower} = 0" if k == 3 else
                    r"h_4 = h_3 = \tau_{ctr} - \tau_{lower} = 0",
                    kp * x1 + kd * x2 - tau_lower,
                    note="tau_ctr read as the PD demand tau_PD = k_p x_1 + k_d x_2 of (4.36) "
                    "(the applied torque would make h identically zero in Region 3).",
                    seed=SEED),
            Printed(f"yang2007:{n_mu}",
                    rf"\delta x^+ = G_{k}\delta x^- - [G_{k} f_{b} - f_{a}]\frac{{H_{k} "
                    rf"\delta x^-}}{{H_{k} f_{b}}}, G_{k} = I",
                    sp.eye(2) - (fb - fa) * H / den, seed=SEED),
            Printed(f"yang2007:{n_exp}",
                    rf"X^{{new}} = X - \frac{{1}}{{h_{{31}}f_{{{b}1}} + h_{{32}}f_{{{b}2}}}}"
                    rf"[[(f_{{{b}1}} - f_{{{a}1}})(h_{{31}}x_3 + h_{{32}}x_5), ...], "
                    rf"[(f_{{{b}2}} - f_{{{a}2}})(h_{{31}}x_3 + h_{{32}}x_5), ...]]",
                    X - sp.Matrix([[(fb[i] - fa[i]) * HX[0, c] for c in range(2)]
                                   for i in range(2)]) / den,
                    seed=SEED),
            Printed(f"yang2007:{n_ab}",
                    rf"\alpha_{k} = \frac{{f_{{{b}1}} - f_{{{a}1}}}}{{h_{{31}}f_{{{b}1}} + "
                    rf"h_{{32}}f_{{{b}2}}}}, \beta_{k} = \frac{{f_{{{b}2}} - f_{{{a}2}}}}"
                    rf"{{h_{{31}}f_{{{b}1}} + h_{{32}}f_{{{b}2}}}}",
                    sp.Matrix([fb[0] - fa[0], fb[1] - fa[1]]) / den, seed=SEED),
        ]
    return out


def printed_f22() -> sp.Expr:
    """The printed (4.12) ``f_22(x_1, x_2)`` (Region 2: saturated at the heel-COP bound)."""
    from symgait.lyapunov.nsfd_scheme import nsfd_symbols
    from symgait.standing import symbols as S

    s = nsfd_symbols()
    m, g, r, M, a, b, Lf, mf = S.m, S.g, S.r, S.M, S.a, S.b, S.L_f, S.m_f
    x2 = s["x2"]
    sn, cs = sp.sin(s["x1"]), sp.cos(s["x1"])
    return (m * g * r * sn / M - (m**2 * r**2 * g * sn * (a * sn - b * cs)
                                  + M * (m * r * x2**2 * (a * cs + b * sn)
                                         - (Lf * mf / 2 + a * m) * g))
            / (M * (m * r * (a * sn - b * cs) - M)))


def printed_nsfd(seed: str = SEED) -> list:
    """Transcriptions of (2.30), (4.11), (4.12), (4.16), (4.21), (4.23), (4.24), (4.28),
    and the switch-point schemes (4.45), (4.47), (4.49), (4.51) (in that order).

    Parameters
    ----------
    seed : str, optional
        Seed file name recorded with each transcription.

    Returns
    -------
    list of Printed
        14 transcriptions.

    Examples
    --------
    >>> [p.id for p in printed_nsfd()][:2]
    ['yang2007:4.45', 'yang2007:4.47']
    """
    return printed_first_switch(seed) + printed_region_schemes(seed) + printed_fields(seed)


def _scheme_symbols():
    from symgait.lyapunov.nsfd_scheme import nsfd_symbols
    from symgait.standing import symbols as S

    return S, nsfd_symbols()


def printed_first_switch(seed: str = SEED) -> list:
    """(4.45), (4.47), (4.49), (4.51): the switch-point updates of the switch 1 -> 2.

    Parameters
    ----------
    seed : str, optional
        Seed file name recorded with each transcription.

    Returns
    -------
    list of Printed
        Four transcriptions.

    Examples
    --------
    >>> [p.id for p in printed_first_switch()]
    ['yang2007:4.45', 'yang2007:4.47', 'yang2007:4.49', 'yang2007:4.51']
    """
    from symgait.symbolic import Printed

    _, s = _scheme_symbols()
    x3, x5, x3n = s["x3"], s["x5"], s["x3n"]
    al, be, h11, h12 = sp.symbols("alpha_1 beta_1 h_11 h_12", real=True)
    return [
        Printed("yang2007:4.45", r"x_3^{new} = \{(1 + \alpha_1 h_{11})x_3 - \alpha_1 h_{12}x_5\} "
                r"/ (1 + 2\alpha_1 h_{11})",
                ((1 + al * h11) * x3 - al * h12 * x5) / (1 + 2 * al * h11), seed=seed),
        Printed("yang2007:4.47", r"x_3^{new} = \{(1 - 2\alpha_1 h_{11})x_3 - \alpha_1 h_{12}x_5\}"
                r" / (1 - \alpha_1 h_{11})",
                ((1 - 2 * al * h11) * x3 - al * h12 * x5) / (1 - al * h11), seed=seed),
        Printed("yang2007:4.49", r"x_5^{new} = \{(1 + \beta_1 h_{12})x_5 - \beta_1 h_{11}"
                r"x_3^{new}\} / (1 + 2\beta_1 h_{12})",
                ((1 + be * h12) * x5 - be * h11 * x3n) / (1 + 2 * be * h12), seed=seed),
        Printed("yang2007:4.51", r"x_5^{new} = \{(1 - 2\beta_1 h_{12})x_5 - \beta_1 h_{11}"
                r"x_3^{new}\} / (1 - \beta_1 h_{12})",
                ((1 - 2 * be * h12) * x5 - be * h11 * x3n) / (1 - be * h12), seed=seed),
    ]


def printed_region_schemes(seed: str = SEED) -> list:
    """(2.30), (4.11), (4.23), (4.21): the denominator function and the region schemes.

    Parameters
    ----------
    seed : str, optional
        Seed file name recorded with each transcription.

    Returns
    -------
    list of Printed
        Four transcriptions.

    Examples
    --------
    >>> [p.id for p in printed_region_schemes()]
    ['yang2007:2.30', 'yang2007:4.11', 'yang2007:4.23', 'yang2007:4.21']
    """
    from symgait.symbolic import Printed

    S, s = _scheme_symbols()
    m, g, r, M = S.m, S.g, S.r, S.M
    x2, h = s["x2"], s["h"]
    f21, f22, x5, x3n = s["f21"], s["f22"], s["x5"], s["x3n"]
    return [
        Printed("yang2007:2.30", r"\phi(h, R^*) = \frac{1 - e^{-R^*h}}{R^*}",
                (1 - sp.exp(-s["R"] * h)) / s["R"], seed=seed),
        Printed("yang2007:4.11", r"x_2^{new} = \{x_2 + h \frac{1}{M}(mgr\sin x_1^{new} - "
                r"kp x_1^{new})\} / (1 + h\frac{kv}{M})",
                (x2 + h / M * (m * g * r * sp.sin(s["x1n"]) - s["kp"] * s["x1n"]))
                / (1 + h * s["kd"] / M), seed=seed),
        Printed("yang2007:4.23", r"x_5^{new} = \{(1 - hf_{222})x_5 + hf_{221}x_3^{new}\} / "
                r"(1 - 2hf_{222})", ((1 - h * f22) * x5 + h * f21 * x3n) / (1 - 2 * h * f22),
                seed=seed),
        Printed("yang2007:4.21", r"x_5^{new} = \{(1 + 2hf_{222})x_5 + hf_{221}x_3^{new}\} / "
                r"(1 + hf_{222})", ((1 + 2 * h * f22) * x5 + h * f21 * x3n) / (1 + h * f22),
                seed=seed),
    ]


def printed_fields(seed: str = SEED) -> list:
    """(4.12), (4.16a-b), (4.24), (4.28a-b): the saturated fields and their Jacobian entries.

    Parameters
    ----------
    seed : str, optional
        Seed file name recorded with each transcription.

    Returns
    -------
    list of Printed
        Six transcriptions.

    Examples
    --------
    >>> [p.id for p in printed_fields()][:3]
    ['yang2007:4.12', 'yang2007:4.16a', 'yang2007:4.16b']
    """
    from symgait.symbolic import Printed

    S, s = _scheme_symbols()
    m, g, r, M, a, b, Lf, mf = S.m, S.g, S.r, S.M, S.a, S.b, S.L_f, S.m_f
    x1, x2 = s["x1"], s["x2"]
    sn, cs = sp.sin(x1), sp.cos(x1)
    L = Lf - a
    return [
        Printed("yang2007:4.12",
                r"f_{22} = \frac{mgr\sin x_1}{M} - \frac{1}{M[mr(a\sin x_1 - b\cos x_1) - M]}"
                r"\{m^2r^2g\sin x_1(a\sin x_1 - b\cos x_1) + M[mrx_2^2(a\cos x_1 + b\sin x_1)"
                r" - (\frac{L_f m_f}{2} + am)g\}",
                printed_f22(),
                note="The bracket '[' after M is never closed in the print (extraction "
                "damage); read as closing before the final brace.",
                seed=seed),
        Printed("yang2007:4.16a",
                r"f_{221} = \{mr[g\cos x_1 M - Mx_2^2(a\sin x_1 - b\cos x_1) + mx_2^2(a^2 + b^2)"
                r" + mrgb - (a\cos x_1 + b\sin x_1)(\frac{L_f m_f}{2} + am)g\} / "
                r"[mr(a\sin x_1 - b\cos x_1) - M]^2",
                m * r * (g * cs * M - M * x2**2 * (a * sn - b * cs) + m * x2**2 * (a**2 + b**2)
                         + m * r * g * b - (a * cs + b * sn) * (Lf * mf / 2 + a * m) * g)
                / (m * r * (a * sn - b * cs) - M)**2,
                note="The term m x_2^2 (a^2 + b^2) lacks a factor r: the derivative of f_22 "
                "gives m r x_2^2 (a^2 + b^2), as the same term of f_321 (4.28) prints it "
                "(m r x_2^2 (a^2 + b^2) + m r x_2^2 L_f (L_f - 2a) = m r x_2^2 ((L_f - a)^2 + "
                "b^2)). With r added the printed form equals the derivation. The error is "
                "small (about 1e-5 relative at Table 3.3, r = 1.02 m) but vanishes only for "
                "r = 1.",
                seed=seed),
        Printed("yang2007:4.16b", r"f_{222} = -2\frac{mrx_2(a\cos x_1 + b\sin x_1)}"
                r"{mr(a\sin x_1 - b\cos x_1) - M}",
                -2 * m * r * x2 * (a * cs + b * sn) / (m * r * (a * sn - b * cs) - M),
                seed=seed),
        Printed("yang2007:4.24",
                r"f_{32} = \frac{mgr\sin x_1}{M} - \frac{1}{M\{M + mr[(L_f - a)\sin x_1 + "
                r"b\cos x_1]\}}\{m^2r^2g\sin x_1[(L_f - a)\sin x_1 + b\cos x_1] + Mmrx_2^2"
                r"[(L_f - a)\cos x_1 - b\sin x_1] - M[\frac{L_f m_f}{2} + (L_f - a)m]g\}",
                m * g * r * sn / M - (m**2 * r**2 * g * sn * (L * sn + b * cs)
                                      + M * m * r * x2**2 * (L * cs - b * sn)
                                      - M * (Lf * mf / 2 + L * m) * g)
                / (M * (M + m * r * (L * sn + b * cs))),
                seed=seed),
        Printed("yang2007:4.28a",
                r"f_{321} = \frac{mr}{\{M + mr[(L_f - a)\sin x_1 + b\cos x_1]\}^2}\{g\cos x_1 M"
                r" + Mx_2^2[(L_f - a)\sin x_1 + b\cos x_1] + mrx_2^2(a^2 + b^2) + mrgb - "
                r"[(L_f - a)\cos x_1 - b\sin x_1][\frac{L_f m_f}{2} + (L_f - a)m]g + "
                r"mrx_2^2L_f(L_f - 2a)\}",
                m * r / (M + m * r * (L * sn + b * cs))**2
                * (g * cs * M + M * x2**2 * (L * sn + b * cs) + m * r * x2**2 * (a**2 + b**2)
                   + m * r * g * b - (L * cs - b * sn) * (Lf * mf / 2 + L * m) * g
                   + m * r * x2**2 * Lf * (Lf - 2 * a)),
                seed=seed),
        Printed("yang2007:4.28b", r"f_{322} = -2\frac{mrx_2[(L_f - a)\cos x_1 - b\sin x_1]}"
                r"{M + mr[(L_f - a)\sin x_1 + b\cos x_1]}",
                -2 * m * r * x2 * (L * cs - b * sn) / (M + m * r * (L * sn + b * cs)),
                seed=seed),
    ]


#: Table 4.1 as printed (physical parameters of Pai and Patton 1997, control gains):
#: name -> (printed value, unit). The parameters repeat Table 3.3.
TABLE_4_1 = {
    "H": (1.78, "m"), "mass": (80.0, "kg"), "m_f": (2.32, "kg"), "m": (77.68, "kg"),
    "r": (1.02, "m"), "L_f": (0.27, "m"), "a": (0.05, "m"), "b": (0.07, "m"),
    "c": (0.085, "m"), "L": (1.71, "m"), "mu": (0.5, ""), "g": (9.80, "m/s^2"),
    "K_p": (10000.0, "N m"), "K_d": (2000.0, "N m s"),
}

#: Section 4.6, the runs of Figures 4.4 (star S_1) and 4.5 (dot D_3) as the text states them.
FIG_4_4 = {"theta0_deg": 10.0, "thetadot0": -1.1, "t_over_support": 0.3,
           "t_near_zero_velocity": 1.0, "thetadot_near_zero": -0.08, "converges": False}
FIG_4_5 = {"theta0_deg": 50.0, "thetadot0": -2.6, "t_over_heel": 1.0,
           "thetadot_at_1s": -0.14, "transient": 1.6, "converges": True}

#: Section 4.5.1 on Figure 4.2, from (0 rad, -0.6 rad/s): the switching controller
#: "oscillates approximately 3 seconds, and then settles down at the upright position".
FIG_4_2 = {"theta0": 0.0, "thetadot0": -0.6, "oscillates_s": 3.0, "recovers": True}

#: Section 5.3 on Figure 5.1 (a series of 20,000 samples at h = 5e-4 s, i.e. 10 s):
#: "the biped settles down at the upright position after around 15 seconds".
FIG_5_1 = {"theta0": "pi/36", "thetadot0": -0.1, "h": 5e-4, "samples": 20000,
           "settles_after_s": 15.0}

#: The abstract and section 5.3: the minimum average relative errors (%) of the
#: second-order map in 2-D (Table 5.4, T_lag 500, T_evol 600) and of the local linear map in
#: 5-D (Table 5.3, T_lag 300, T_evol 400); the acceptance standard of section 5.3
#: (each relative error below 15 %, their average below 10 %).
MIN_AVERAGE_ERROR = {"5.4": (6.74, (600, 500)), "5.3": (6.84, (400, 300))}
ACCEPTANCE = {"each": 15.0, "average": 10.0}

#: (2.12)-(2.15) as printed: ``d(dx')/dt = F_i(t) dx'`` with ``F_i = d f_i / d xdot^T``
#: (the derivative taken with respect to the velocity, on the velocity perturbation).
#: (5.8a) as printed: ``DF^(2)_ab = dF_a / dF_b`` (the derivative of the map by itself).
PRINTED_2_12 = r"\delta\ddot{x} = F_1(t)\delta\dot{x},\ F_1 = \partial f_1/\partial\dot{x}^T"
PRINTED_5_8A = r"DF^{(2)}_{\alpha\beta}(n) = \partial F_\alpha / \partial F_\beta"
