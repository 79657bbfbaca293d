"""SymPy derivation of Hof inverted-pendulum walking (Corvino 2024, chapters 2 and 3).

Everything is derived from the mechanics: the linearised pendulum
(:mod:`symgait.walking.mechanics`), its stance flow as a matrix exponential,
the heel-strike transition with the alternating lateral frame, and the three
foot-placement rules composed into affine step-to-step maps ``x+ = A x + c``.
Fixed points, characteristic polynomials, eigenpairs, stability bounds,
steady step length/width, and the recovery basins (with the F, G, H
recursion of section 3.2.2) follow by algebra on those maps; the heavy
algebra runs with the symbol ``E`` = e^{omega T} and is converted back.

Called only through :func:`symgait.models.derivation` (cached); nothing
here runs at import.

Examples
--------
>>> from symgait.models import derivation
>>> ds = derivation("walking")
>>> list(ds["corvino2024:3.10"].expr)
[-exp(-T*omega), 0, k*exp(T*omega) - k - 1]
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import sympy as sp

from symgait.symbolic import DerivationSet, Equation, FunctionSpec
from symgait.walking import mechanics as mech
from symgait.walking import symbols as S
from symgait.walking.symbols import (
    E,
    Es,
    T,
    W_step,
    b_x,
    b_z,
    from_E,
    k,
    omega,
    t,
    to_E,
    w_max,
    x,
    xdot,
    z,
    z_c,
    zdot,
)

SRC = "corvino2024"
SEED = "002_26688ff494ff2a84.txt"
lam = sp.Symbol("lambda")
s_sym = sp.Symbol("s", real=True)  # z + zdot/omega, the lateral extrapolated centre of mass
F_m, G_m, H_m = sp.symbols("F_m G_m H_m", real=True)


def _eq(label: str, name: str, expr: sp.Basic, desc: str, lhs: str | None = None,
        assumptions: tuple[str, ...] = (), derived_from: tuple[str, ...] = ()) -> Equation:
    return Equation(f"{SRC}:{label}", name, expr, desc, lhs, tuple(assumptions),
                    tuple(f"{SRC}:{d}" if ":" not in d and not d.startswith("(") else d
                          for d in derived_from))


def _simp(e: sp.Basic) -> sp.Basic:
    """Simplify via E = e^{omega T}: factor the rational function, substitute back."""
    if isinstance(e, sp.MatrixBase):
        return sp.ImmutableMatrix(e.applyfunc(_simp))
    if isinstance(e, sp.Basic) and (e.is_Relational or isinstance(e, sp.logic.boolalg.Boolean)):
        return e
    return from_E(sp.factor(sp.together(to_E(e))))


def _trig(e: sp.Expr) -> sp.Expr:
    """Rewrite exponentials of omega*T as cosh/sinh (the thesis's display form)."""
    return sp.simplify(sp.expand(e.rewrite(sp.cosh)))


# --------------------------------------------------------------------------- flow
def stance_flow() -> tuple[sp.ImmutableMatrix, sp.ImmutableMatrix, sp.ImmutableMatrix]:
    """(2.11) system matrix, (2.12) flow exp(A t), (2.13) flow over one step."""
    a_cont = sp.ImmutableMatrix([[0, 1], [omega**2, 0]])
    phi_t = sp.ImmutableMatrix((a_cont * t).exp().applyfunc(_trig))
    return a_cont, phi_t, sp.ImmutableMatrix(phi_t.subs(t, T))


def _flow2(phi: sp.Matrix, q: sp.Expr, qd: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    v = phi * sp.Matrix([q, qd])
    return v[0], v[1]


def step_maps(phi: sp.Matrix) -> dict[str, sp.Basic]:
    """Heel strike (2.14) composed with the flow (2.13) for the three placement rules.

    Parameters
    ----------
    phi : sympy.Matrix
        The 2 x 2 stance flow (2.13) over one step, in omega and T.

    Returns
    -------
    dict of str to sympy.Basic
        By equation label: the heel-strike maps ``hs_x``, ``hs_z`` (2.14), the
        step maps ``2.15a/b`` (constant step), ``2.18a/b`` (offset), ``2.21``
        (positional) and the placement laws ``2.16a/b``, ``2.19``, ``2.20``.
    """
    xm, xdm = _flow2(phi, x, xdot)  # pre-strike sagittal state
    zm, zdm = _flow2(phi, z, zdot)  # pre-strike lateral state
    u_x, u_z = sp.symbols("u_x u_z", real=True)
    out: dict[str, sp.Basic] = {}
    # (2.14): new frame at the new COP; the lateral axis flips at every strike
    out["hs_x"] = sp.ImmutableMatrix([x - u_x, xdot])
    out["hs_z"] = sp.ImmutableMatrix([-z + u_z, -zdot])

    def strike_x(u: sp.Expr) -> list[sp.Expr]:
        new = out["hs_x"].subs({x: xm, xdot: xdm, u_x: u}, simultaneous=True)
        return [sp.expand(e) for e in new]

    def strike_z(u: sp.Expr) -> list[sp.Expr]:
        new = out["hs_z"].subs({z: zm, zdot: zdm, u_z: u}, simultaneous=True)
        return [sp.expand(e) for e in new]

    # constant step length/width (2.15)
    out["2.15a"] = sp.ImmutableMatrix(strike_x(S.L_step))
    out["2.15b"] = sp.ImmutableMatrix(strike_z(W_step))
    # constant offset (2.16) -> (2.18)
    ux_off = xm + xdm / omega - b_x
    uz_off = zm + zdm / omega + b_z
    out["2.16a"] = ux_off
    out["2.16b"] = uz_off
    out["2.18a"] = sp.ImmutableMatrix(strike_x(ux_off).copy()).applyfunc(sp.simplify)
    out["2.18b"] = sp.ImmutableMatrix(strike_z(uz_off)).applyfunc(sp.simplify)
    # positional error proportional control (2.19)-(2.22)
    xcom = zm + zdm / omega
    uz_pos = xcom + k * (xcom - z_c) + b_z
    out["2.19"] = uz_pos
    out["2.20"] = sp.expand(uz_pos - z_c)
    pos = [*strike_z(uz_pos), out["2.20"]]
    out["2.21"] = sp.ImmutableMatrix([sp.collect(sp.expand(e), [z, zdot, z_c]) for e in pos])
    return out


def affine_parts(f: sp.Matrix, state: tuple[sp.Symbol, ...]) -> tuple[sp.ImmutableMatrix,
                                                                      sp.ImmutableMatrix]:
    """Split an affine map ``f(x) = A x + c`` into ``(A, c)``.

    Parameters
    ----------
    f : sympy.Matrix
        Column of expressions affine in ``state``.
    state : tuple of sympy.Symbol
        The state variables.

    Returns
    -------
    A, c : sympy.ImmutableMatrix
        Jacobian ``df/dstate`` and ``f`` at state 0, simplified.

    Examples
    --------
    >>> import sympy as sp
    >>> a, b, u = sp.symbols("a b u")
    >>> affine_parts(sp.Matrix([2 * a + b + u, a - 1]), (a, b))
    (Matrix([
    [2, 1],
    [1, 0]]), Matrix([
    [ u],
    [-1]]))
    """
    a = sp.ImmutableMatrix(f.jacobian(sp.Matrix(state))).applyfunc(sp.simplify)
    c = sp.ImmutableMatrix(f.subs({s: 0 for s in state})).applyfunc(sp.simplify)
    return a, c


def fixed_point(a: sp.Matrix, c: sp.Matrix) -> sp.ImmutableMatrix:
    """Solve x = A x + c (exact rational algebra in E).

    Parameters
    ----------
    a : sympy.Matrix
        Square matrix ``A`` (in cosh/sinh/exp of omega T).
    c : sympy.Matrix
        Column ``c`` of the same height.

    Returns
    -------
    sympy.ImmutableMatrix
        The fixed point ``(I - A)^{-1} c``, factored.

    Examples
    --------
    >>> import sympy as sp
    >>> fixed_point(sp.Matrix([[sp.Rational(1, 2)]]), sp.Matrix([1]))
    Matrix([[2]])
    """
    ae, ce = to_E(a), to_E(c)
    sol = (sp.eye(a.shape[0]) - ae).LUsolve(ce)
    return sp.ImmutableMatrix(sol.applyfunc(lambda e: from_E(sp.factor(e))))


def charpoly(a: sp.Matrix) -> sp.Expr:
    """det(lambda I - A), expanded in lambda with coefficients in cosh/sinh/exp.

    Parameters
    ----------
    a : sympy.Matrix
        Square matrix in cosh/sinh/exp of omega T.

    Returns
    -------
    sympy.Expr
        The factored characteristic polynomial in ``lambda``, written in the
        symbol ``E`` = e^{omega T} (see :func:`symgait.walking.symbols.to_E`).

    Examples
    --------
    >>> import sympy as sp
    >>> charpoly(sp.Matrix([[2, 0], [0, 3]]))
    (lambda - 3)*(lambda - 2)
    """
    p = sp.factor(to_E(a).charpoly(lam).as_expr())
    return p


def eigen(a: sp.Matrix, norm_index: list[int]) -> tuple[list[sp.Expr], sp.ImmutableMatrix]:
    """Eigenvalues (sorted as for E > 1, distinct ones) and eigenvectors as columns.

    ``norm_index[j]`` is the component set to 1 in the j-th eigenvector.

    Parameters
    ----------
    a : sympy.Matrix
        Square matrix in cosh/sinh/exp of omega T, with distinct eigenvalues.
    norm_index : list of int
        Per eigenvalue (in sorted order), the component of its eigenvector that
        is scaled to 1 (it must be non-zero, else the column is ``zoo``).

    Returns
    -------
    eigenvalues : list of sympy.Expr
        Sorted by their value at E = 3, k = 3/4, omega = 5.
    eigenvectors : sympy.ImmutableMatrix
        The eigenvectors as columns, in the same order.

    Examples
    --------
    >>> vals, vecs = eigen(sp.Matrix([[2, 0], [0, sp.Rational(1, 2)]]), [1, 0])
    >>> vals, vecs.tolist()
    ([1/2, 2], [[0, 1], [1, 0]])
    """
    ae = to_E(a).applyfunc(sp.factor)
    roots = sp.roots(sp.Poly(ae.charpoly(lam).as_expr(), lam))
    # order by value at E = 3, k = 3/4 (lambda_3 = 1/2); the same on E > 1 for
    # 1/(E - 1) < k < 2/(E - 1)
    ref = {Es: 3, k: sp.Rational(3, 4), omega: 5}
    vals = sorted(roots, key=lambda r: float(r.subs(ref)))
    vecs = []
    for j, r in enumerate(vals):
        ns = (ae - r * sp.eye(a.shape[0])).applyfunc(sp.factor).nullspace(simplify=True)
        v = ns[0]
        v = (v / v[norm_index[j]]).applyfunc(sp.factor)
        vecs.append(v)
    return [from_E(sp.factor(v)) for v in vals], sp.ImmutableMatrix(
        sp.Matrix.hstack(*vecs).applyfunc(lambda e: from_E(sp.factor(e))))


def _lower_upper(expr: sp.Expr, var: sp.Symbol, lo: sp.Expr, hi: sp.Expr) -> tuple[sp.Expr,
                                                                                 sp.Expr]:
    """For ``expr`` affine and increasing in ``var``: lo < expr < hi  <=>  a < var < b."""
    coef = sp.diff(expr, var)
    assert sp.simplify(sp.diff(coef, var)) == 0
    a = sp.solve(sp.Eq(expr, lo), var)[0]
    b = sp.solve(sp.Eq(expr, hi), var)[0]
    return _simp(a), _simp(b)


# --------------------------------------------------------------------------- main
def derive() -> DerivationSet:
    """The complete walking derivation (see the module docstring), in thesis order."""
    eqs: list[Equation] = []
    ns: dict[str, Any] = {}
    for section in (_mechanics, _flow_and_maps, _local_stability, _offset_basin,
                    _positional_one_step, _positional_recursion, _positional_first_steps,
                    _positional_basin, _beyond_thesis):
        section(eqs.append, ns)
    return DerivationSet(
        model="walking",
        title="Hof inverted-pendulum walking: step maps, stability, recovery basins",
        equations=eqs,
        printed=_printed(),
        functions=_functions(ns["maps"], ns["basin_off"], ns["basin_pos"], ns["a_pos"]),
        notes=_NOTES,
    )


def _unpack(ns: dict[str, Any], names: str) -> tuple:
    """The values of the space-separated ``names`` from the results of earlier sections."""
    return tuple(ns[key] for key in names.split())


def _beyond_thesis(add: Callable[[Equation], None], ns: dict[str, Any]) -> None:
    """Basins the thesis does not derive (see :mod:`symgait.walking.derive_extensions`)."""
    from symgait.walking.derive_extensions import extensions

    extensions(add, ns)


def _mechanics(add: Callable[[Equation], None], ns: dict[str, Any]) -> None:
    """Chapter 2.1: the spherical pendulum, exact and linearised (2.1)-(2.9)."""
    sph = "inverted spherical pendulum, massless leg, point contact"
    small = "small angle: first order in theta"

    # ---- chapter 2.1: mechanics
    th_eq, ph_eq = mech.exact_equations()
    add(_eq("2.1", "r_com", sp.ImmutableMatrix(mech.leg_vector() + mech.base_vector()),
            "centre of mass r = L + u(t) (L from (2.2), u from (2.3))", r"\mathbf{r}",
            (sph,)))
    add(_eq("D.eom_exact", "eom_exact", sp.ImmutableMatrix([th_eq, ph_eq]),
            "exact Euler-Lagrange equations in (theta, phi) on the moving base, divided by m L",
            r"\frac{1}{mL}\left(\frac{d}{dt}\frac{\partial \mathcal{L}}{\partial \dot q}"
            r" - \frac{\partial \mathcal{L}}{\partial q}\right)_{q=\theta,\phi}",
            (sph,), ("2.1",)))
    assert mech.exact_linearisation_residual() == 0
    add(_eq("2.5", "leg_linear", sp.ImmutableMatrix(mech.linearised_leg()),
            "leg vector to first order, with x = L theta cos(phi), z = L theta sin(phi)",
            r"\mathbf{L}", (small,), ("2.1",)))
    lin = mech.linearised_equations()
    add(_eq("2.6", "com_acceleration", sp.ImmutableMatrix(
        [mech.xdd + mech.uxdd, 0, mech.zdd + mech.uzdd]),
        "acceleration of the centre of mass r'' = L'' + u''", r"\ddot{\mathbf{r}}",
        (small,), ("2.5",)))
    for lab, what in (("2.8a", "sagittal"), ("2.8b", "vertical"), ("2.8c", "lateral")):
        add(_eq(lab, f"newton_{what}", lin[lab], f"Newton's law (2.7), {what} component "
                "(= 0)", None, (small,), ("2.6",)))
    add(_eq("2.9a", "lip_sagittal", lin["2.9a"], "decoupled sagittal equation (= 0), R = m g",
            None, (small,), ("2.8a", "2.8b", "D.eom_exact")))
    add(_eq("2.9b", "lip_lateral", lin["2.9b"], "decoupled lateral equation (= 0)", None,
            (small,), ("2.8c", "2.8b")))


def _flow_and_maps(add: Callable[[Equation], None], ns: dict[str, Any]) -> None:
    """Chapters 2.2-2.3: stance flow, heel strike, the three step maps, (2.17)."""
    a_cont, phi_t, phi = stance_flow()
    pc = "centre of pressure constant within a step; omega = sqrt(g/L)"
    add(_eq("2.11", "stance_matrix", a_cont, "stance dynamics in state space (x, xdot)",
            r"A_c", (pc,), ("2.9a",)))
    add(_eq("2.12", "stance_flow", phi_t, "stance flow exp(A_c t)", r"\Phi(t)", (pc,),
            ("2.11",)))
    add(_eq("2.13", "stance_map", phi, "flow over one step (post-strike to pre-strike)",
            r"\Phi(T)", (pc,), ("2.12",)))
    maps = step_maps(phi)
    add(_eq("2.14a", "heelstrike_x", maps["hs_x"], "sagittal heel strike: new origin at the "
            "new centre of pressure", r"(x, \dot x)^+", (), ()))
    add(_eq("2.14b", "heelstrike_z", maps["hs_z"], "lateral heel strike: origin moves and the "
            "lateral axis flips", r"(z, \dot z)^+", (), ()))
    add(_eq("2.15a", "map_constant_x", maps["2.15a"], "constant step length: sagittal step map",
            r"(x, \dot x)_{n+1}^+", (), ("2.13", "2.14a")))
    add(_eq("2.15b", "map_constant_z", maps["2.15b"], "constant step width: lateral step map",
            r"(z, \dot z)_{n+1}^+", (), ("2.13", "2.14b")))
    add(_eq("2.16a", "u_offset_x", maps["2.16a"], "constant-offset step length "
            "(pre-strike state through the flow)", r"u_{xn}", (), ("2.13",)))
    add(_eq("2.16b", "u_offset_z", maps["2.16b"], "constant-offset step width", r"u_{zn}",
            (), ("2.13",)))
    add(_eq("2.18a", "map_offset_x", maps["2.18a"], "constant offset: sagittal step map",
            r"(x, \dot x)_{n+1}^+", (), ("2.16a", "2.14a", "2.13")))
    add(_eq("2.18b", "map_offset_z", maps["2.18b"], "constant offset: lateral step map",
            r"(z, \dot z)_{n+1}^+", (), ("2.16b", "2.14b", "2.13")))
    add(_eq("2.19", "u_positional", maps["2.19"], "positional-error step width",
            r"u_{zn}", (), ("2.13",)))
    add(_eq("2.20", "target_update", maps["2.20"], "target in the next heel-strike frame",
            r"z_{c(n+1)}", (), ("2.19", "2.14b")))
    add(_eq("2.21", "map_positional", maps["2.21"], "positional control: lateral step map",
            r"(z, \dot z, z_c)_{n+1}^+", (), ("2.19", "2.20", "2.14b", "2.13")))
    a_pos, c_pos = affine_parts(maps["2.21"], S.STATE_POSITIONAL)
    add(_eq("2.22", "A_positional", a_pos, "Jacobian of the positional map (c = (b_z, 0, b_z))",
            "A", (), ("2.21",)))

    # combined 4-D maps
    f_const = sp.Matrix([*maps["2.15a"], *maps["2.15b"]])
    f_off = sp.Matrix([*maps["2.18a"], *maps["2.18b"]])
    a_const, c_const = affine_parts(f_const, S.STATE_4D)
    a_off, c_off = affine_parts(f_off, S.STATE_4D)

    # steady step length / width of the offset controller (2.17)
    xs_off = fixed_point(a_off, c_off)
    fp_sub = dict(zip(S.STATE_4D, xs_off, strict=True))
    l_star = _simp(maps["2.16a"].subs(fp_sub, simultaneous=True))
    w_star_off = _simp(maps["2.16b"].subs(fp_sub, simultaneous=True))
    add(_eq("2.17a", "l_star", l_star, "steady step length of the offset controller",
            r"l^*", (), ("2.18a", "2.16a")))
    add(_eq("2.17b", "w_star_offset", w_star_off, "steady step width of the offset controller",
            r"w^*", (), ("2.18b", "2.16b")))
    ns.update(a_const=a_const, a_off=a_off, a_pos=a_pos, c_const=c_const, c_pos=c_pos,
              maps=maps, phi=phi, xs_off=xs_off, l_star=l_star)


def _local_stability(add: Callable[[Equation], None], ns: dict[str, Any]) -> None:
    """Chapter 3.1: fixed points, characteristic polynomials, eigenpairs, (3.11)."""
    a_const, a_off, a_pos, c_const, c_pos, xs_off = _unpack(
        ns, "a_const a_off a_pos c_const c_pos xs_off")
    add(_eq("3.1", "fixed_point_constant", _simp(fixed_point(a_const, c_const)).applyfunc(
        _trig), "fixed point of the constant step map", r"(x^*, \dot x^*, z^*, \dot z^*)",
        (), ("2.15a", "2.15b")))
    add(_eq("3.2", "charpoly_constant", sp.expand(from_E(charpoly(a_const)).rewrite(sp.cosh)),
            "characteristic polynomial of the constant step map", r"\det(\lambda I - A)",
            (), ("2.15a", "2.15b")))
    ev_c, vec_c = eigen(a_const[:2, :2], [1, 1])
    ev_cz, vec_cz = eigen(a_const[2:, 2:], [1, 1])
    assert all(sp.simplify(vec_c[:, j] - vec_cz[:, 1 - j]) == sp.zeros(2, 1) for j in (0, 1))
    all_ev = sorted([*ev_c, *ev_cz], key=lambda e: float(e.subs({omega: 5, T: 0.3})))
    add(_eq("3.3", "eig_constant", sp.ImmutableMatrix(all_ev), "eigenvalues of the constant "
            "step map (sorted)", r"\lambda", (), ("3.2",)))
    add(_eq("3.4", "eigvec_constant", sp.ImmutableMatrix(vec_c.applyfunc(_trig)),
            "eigenvectors (columns) for e^{-omega T} and e^{omega T} (x block; the z block "
            "has the same for -e^{-omega T}, -e^{omega T})", r"[\mathbf{e}_2, \mathbf{e}_1]",
            (), ("2.15a",)))
    add(_eq("3.5", "fixed_point_offset", xs_off, "fixed point of the offset map",
            r"(x^*, \dot x^*, z^*, \dot z^*)", (), ("2.18a", "2.18b")))
    add(_eq("3.6", "charpoly_offset", sp.expand(from_E(charpoly(a_off))),
            "characteristic polynomial of the offset map", r"\det(\lambda I - A)", (),
            ("2.18a", "2.18b")))
    ev_ox, vec_ox = eigen(a_off[:2, :2], [1, 1])
    ev_oz, vec_oz = eigen(a_off[2:, 2:], [1, 1])
    assert all(sp.simplify(vec_ox[:, j] - vec_oz[:, 1 - j]) == sp.zeros(2, 1) for j in (0, 1))
    all_ev = sorted([*ev_ox, *ev_oz], key=lambda e: float(e.subs({omega: 5, T: 0.3})))
    add(_eq("3.7", "eig_offset", sp.ImmutableMatrix(all_ev), "eigenvalues of the offset map "
            "(sorted)", r"\lambda", (), ("3.6",)))
    add(_eq("3.8", "eigvec_offset", sp.ImmutableMatrix(vec_ox.applyfunc(_trig)),
            "eigenvectors (columns) of the sagittal offset map for 0 and e^{-omega T}",
            r"[\mathbf{e}_1, \mathbf{e}_2]", (), ("2.18a",)))
    xs_pos = fixed_point(a_pos, c_pos)
    add(_eq("3.9", "fixed_point_positional", xs_pos, "fixed point of the positional map",
            r"(z^*, \dot z^*, z_c^*)", (), ("2.21",)))
    ev_p, vec_p = eigen(a_pos, [1, 2, 2])
    # order: -e^{-wT}, 0, lambda_3 at the reference point; keep as derived
    add(_eq("3.10", "eig_positional", sp.ImmutableMatrix(ev_p),
            "eigenvalues of the positional map (order: -e^{-omega T}, 0, lambda_3)",
            r"\lambda", (), ("2.22",)))
    lam3 = ev_p[2]
    assert sp.simplify(lam3 - (k * (E - 1) - 1)) == 0
    add(_eq("3.12", "eigvec_positional", vec_p, "eigenvectors (columns) for -e^{-omega T}, "
            "0, lambda_3 (normalised as printed)", r"[\mathbf{e}_2, \mathbf{e}_1, \mathbf{e}_3]",
            (), ("2.22", "3.10")))
    kr, ep = sp.Symbol("kr", real=True), sp.Symbol("Ep", positive=True)
    l3r = to_E(lam3).subs({k: kr, Es: ep + 1})
    stab = sp.reduce_inequalities([l3r > -1, l3r < 1], kr)
    stable_pos = stab.subs({kr: k, ep: E - 1})
    add(_eq("3.11", "stable_positional", stable_pos, "asymptotic stability |lambda_3| < 1, "
            "both sides", None, ("omega T > 0",), ("3.10",)))
    ns.update(ep=ep, kr=kr, l3r=l3r, lam3=lam3, stable_pos=stable_pos, xs_pos=xs_pos)


def _offset_basin(add: Callable[[Equation], None], ns: dict[str, Any]) -> None:
    """Chapter 3.2.1: the recovery basin of the constant offset controller."""
    maps, phi = _unpack(ns, "maps phi")
    zs, zds = _flow2(phi, z, zdot)
    w_off = sp.simplify(to_E(zs + zds / omega + b_z))
    w_off = from_E(sp.expand(w_off))
    w_off_s = sp.expand(sp.simplify(to_E(w_off).subs(zdot, omega * (s_sym - z))))
    w_off_s = from_E(w_off_s)
    add(_eq("3.17", "width_offset", sp.collect(sp.expand(w_off_s.subs(s_sym, S.s_xcom)), E),
            "width of the next step from the post-strike state", r"w_{n+1}", (),
            ("2.16b", "2.13")))
    lo, hi = _lower_upper(w_off_s, s_sym, 0, w_max)
    add(_eq("3.19", "strip_offset", sp.And(lo < S.s_xcom, S.s_xcom < hi), "one-step viable "
            "strip 0 < w_{n+1} < w_max", r"R^1_n", (), ("3.17", "3.13", "3.14")))
    nxt = dict(zip(S.STATE_LATERAL, maps["2.18b"], strict=True))
    s_next = _simp(S.s_xcom.subs(nxt, simultaneous=True))
    add(_eq("3.21", "xcom_next_offset", s_next, "z + zdot/omega after one offset step "
            "(state independent)", r"z_{n+1}^+ + \dot z_{n+1}^+/\omega", (), ("2.18b",)))
    w1_off = _simp(w_off.subs(nxt, simultaneous=True))
    cond_off = sp.solve(sp.Lt(w1_off, w_max), w_max)
    add(_eq("3.23", "wmax_condition_offset", cond_off, "R^1_{n+m} (m >= 1) is the plane "
            "iff this holds, else empty", None, (), ("3.21", "3.19")))
    basin_off = sp.And(0 < w_off, w_off < w_max, w1_off < w_max)
    add(_eq("D.basin_offset", "basin_offset", basin_off, "recovery basin of the offset "
            "controller: all widths in (0, w_max); R^infinity = R^1 when non-empty",
            r"R^\infty_n", ("strict inequalities (3.13), (3.14)",), ("3.19", "3.23")))
    add(_eq("D.basin_offset_at_wstar", "basin_offset_at_wstar",
            basin_off.subs(w_max, w1_off), "the offset basin at its smallest w_max = w*",
            r"R^\infty_n|_{w_{max} = w^*}", (), ("D.basin_offset",)))
    add(_eq("D.empty_offset", "empty_offset", sp.Ge(w1_off, w_max), "the offset basin is "
            "empty (w_max <= w*; at equality every later step has width exactly w_max)",
            None, (), ("3.23",)))
    steps_off = sp.Piecewise((2, w1_off >= w_max), (1, True))
    add(_eq("D.steps_offset", "steps_offset", steps_off,
            "steps after which the constraint set stops shrinking (2: empty after 2 steps)",
            None, (), ("D.basin_offset",)))
    ns.update(basin_off=basin_off, steps_off=steps_off, w_off=w_off, w1_off=w1_off)


def _positional_one_step(add: Callable[[Equation], None], ns: dict[str, Any]) -> None:
    """Chapter 3.2.2: width of the next step and the one-step set (3.27)-(3.32)."""
    maps, xs_pos = _unpack(ns, "maps xs_pos")
    nxtp = dict(zip(S.STATE_POSITIONAL, maps["2.21"], strict=True))
    w_pos = maps["2.19"]
    w_pos_s = from_E(sp.expand(sp.simplify(to_E(w_pos).subs(zdot, omega * (s_sym - z)))))
    add(_eq("3.27", "width_positional", sp.collect(sp.expand(
        w_pos_s.subs(s_sym, S.s_xcom)), [E, z_c]), "width of the next step, positional control",
        r"w_{n+1}", (), ("2.19", "2.13")))
    w_star = _simp(w_pos.subs(dict(zip(S.STATE_POSITIONAL, xs_pos, strict=True)),
                              simultaneous=True))
    add(_eq("3.28", "w_star_positional", w_star, "steady step width, positional control",
            r"w^*", ("k (e^{omega T} - 1) != 2",), ("3.27", "3.9")))
    lo0, hi0 = _lower_upper(w_pos_s, s_sym, 0, w_max)
    add(_eq("3.30", "strip_positional", sp.And(lo0 < S.s_xcom, S.s_xcom < hi0),
            "one-step viable set 0 < w_{n+1} < w_max", r"R^1_n", (), ("3.27",)))
    f0 = _simp(sp.diff(lo0, z_c))
    g0 = _simp(lo0 - f0 * z_c)
    h0 = _simp(hi0 - f0 * z_c)
    assert _simp(sp.diff(hi0, z_c) - f0) == 0
    add(_eq("3.32a", "F_0", f0, "slope of the one-step bounds", r"F_0", (), ("3.30",)))
    add(_eq("3.32b", "G_0", g0, "lower offset of the one-step bounds", r"G_0", (), ("3.30",)))
    add(_eq("3.32c", "H_0", h0, "upper offset of the one-step bounds", r"H_0", (), ("3.30",)))
    ns.update(f0=f0, g0=g0, h0=h0, nxtp=nxtp, w_pos=w_pos, w_star=w_star)


def _positional_recursion(add: Callable[[Equation], None], ns: dict[str, Any]) -> None:
    """Chapter 3.2.2: the F, G, H recursion (3.35)-(3.38)."""
    ep, kr, l3r, lam3, maps, nxtp = _unpack(ns, "ep kr l3r lam3 maps nxtp")
    # the recursion: constraint F z_c' + G < s' < F z_c' + H at the next step, pulled back
    s_next_p = to_E(S.s_xcom.subs(nxtp, simultaneous=True))
    zc_next = to_E(maps["2.21"][2])
    rel = sp.expand(sp.simplify((s_next_p - F_m * zc_next).subs(zdot, omega * (s_sym - z))))
    assert sp.diff(rel, z) == 0
    d_m = sp.factor(sp.diff(rel, s_sym))
    beta = sp.factor(sp.diff(rel, z_c))
    gamma = sp.factor(rel.subs({s_sym: 0, z_c: 0}))
    f_next = sp.factor(-beta / d_m)
    g_next = sp.factor((G_m - gamma) / d_m)
    h_next = sp.factor((H_m - gamma) / d_m)
    add(_eq("D.D_m", "D_m", from_E(d_m), "coefficient of s in the pulled-back bound; for "
            "D_m < 0 the lower and upper bounds swap", r"D_m", (), ("2.21",)))
    add(_eq("3.35a", "F_next", from_E(f_next), "slope recursion (D_m != 0)", r"F_{m+1}", (),
            ("3.31", "2.21")))
    add(_eq("3.35b", "G_next", from_E(g_next), "lower-offset recursion (D_m != 0)",
            r"G_{m+1}", (), ("3.31", "2.21")))
    add(_eq("3.35c", "H_next", from_E(h_next), "upper-offset recursion (D_m != 0)",
            r"H_{m+1}", (), ("3.31", "2.21")))
    f_star = from_E(f_next)
    d_star = _simp(from_E(d_m).subs(F_m, f_star))
    add(_eq("3.36a", "D_star", d_star, "D_m for m >= 1", r"D^*", (), ("D.D_m", "3.35a")))
    assert sp.simplify(d_star - lam3) == 0
    gs = sp.Symbol("Gs")
    g_star = _simp(sp.solve(sp.Eq(gs, from_E(g_next).subs({F_m: f_star, G_m: gs})), gs)[0])
    add(_eq("3.37", "G_star", g_star, "fixed point G* = H* of the offset recursions",
            r"G^* = H^*", ("D* != 1",), ("3.35b", "3.35c", "3.36a")))
    slope = _simp(sp.diff(from_E(g_next).subs(F_m, f_star), G_m))
    dr = sp.Symbol("Dr", real=True)
    cond = sp.Or(sp.Gt(dr, 1), sp.Lt(dr, -1))  # |1/D| < 1 <=> |D| > 1 (D != 0)
    assert sp.simplify(slope - 1 / d_star) == 0
    k_cond = sp.Or(*[sp.reduce_inequalities([c.subs(dr, l3r)], kr) for c in cond.args])
    add(_eq("3.38", "GH_stable", k_cond.subs({kr: k, ep: E - 1}), "the G, H recursions are "
            "stable (|1/D*| < 1)", None, (), ("3.35b", "3.36a")))
    ns.update(d_m=d_m, d_star=d_star, f_next=f_next, f_star=f_star, g_next=g_next,
              g_star=g_star, h_next=h_next)


def _positional_first_steps(add: Callable[[Equation], None], ns: dict[str, Any]) -> None:
    """Chapter 3.2.2: the first steps of the recursion (3.39)-(3.47)."""
    d_m, d_star, f0, f_next, g0, g_next, g_star, h0, h_next, w_star = _unpack(
        ns, "d_m d_star f0 f_next g0 g_next g_star h0 h_next w_star")
    # first-step conditions (3.39)-(3.42): solved for z_c
    sub0 = {F_m: to_E(f0), G_m: to_E(g0), H_m: to_E(h0)}
    f1 = sp.factor(f_next.subs(sub0))
    g1 = sp.factor(g_next.subs(sub0))
    h1 = sp.factor(h_next.subs(sub0))
    d0 = sp.factor(d_m.subs(sub0))
    add(_eq("D.D_0", "D_0", from_E(d0), "D_m at m = 0", r"D_0", (), ("D.D_m", "3.32a")))
    add(_eq("D.G_1", "G_1", from_E(g1), "G after one step", r"G_1", (), ("3.35b", "3.32b")))
    add(_eq("D.H_1", "H_1", from_E(h1), "H after one step", r"H_1", (), ("3.35c", "3.32c")))
    dfdf = sp.factor(f1 - to_E(f0))
    assert sp.simplify(dfdf - 1 / (Es * (k + 1))) == 0  # > 0: solve keeps the sense
    zc40 = from_E(sp.factor(-(g1 - to_E(g0)) / dfdf))
    zc42 = from_E(sp.factor(-(h1 - to_E(h0)) / dfdf))
    add(_eq("3.40", "zc_lower_rises", zc40, "the lower bound rises after the first step iff "
            "z_c exceeds this", r"z_{cn} >", ("k > 0",), ("3.39", "3.32a", "3.32b")))
    add(_eq("3.42", "zc_upper_falls", zc42, "the upper bound falls after the first step iff "
            "z_c is below this", r"z_{cn} <", ("k > 0",), ("3.41", "3.32a", "3.32c")))
    gse = to_E(g_star)
    g_m_step = sp.factor(g_next.subs({F_m: 1 / Es}) - G_m)
    add(_eq("3.43", "G_increment", from_E(sp.factor(g_m_step)), "G_{m+1} - G_m for m >= 1 "
            "(vanishes at G*: its sign is that of (1 - D*)/D* (G_m - G*))", r"G_{m+1} - G_m",
            (), ("3.35b",)))
    assert sp.simplify(g_m_step - (1 - to_E(d_star)) / to_E(d_star) * (G_m - gse)) == 0
    g2 = sp.factor(g_next.subs({F_m: 1 / Es, G_m: g1}))
    h2 = sp.factor(h_next.subs({F_m: 1 / Es, H_m: h1}))
    # (3.45): the second-step interval cuts the first one (alternating case D* < 0)
    i45 = sp.Or(h2 > g1, g2 < h1)
    add(_eq("3.45", "second_step_cuts", from_E(i45), "for D* < 0: the bounds after two "
            "steps cut the one-step interval (then R^infinity = R^3)", None,
            ("D* < 0", "w_max > w*"), ("3.35b", "3.35c", "3.44")))
    g1_gt = sp.factor(g1 - gse)
    add(_eq("D.G1_minus_Gstar", "G1_minus_Gstar", from_E(g1_gt), "G_1 - G* (negative for "
            "every stable gain)", r"G_1 - G^*", (), ("D.G_1", "3.37")))
    add(_eq("D.G1_gt_Gstar", "G1_gt_Gstar", sp.Gt(from_E(g1_gt), 0), "G_1 > G*", None, (),
            ("D.G1_minus_Gstar",)))
    wm47 = from_E(sp.factor(sp.solve(sp.Eq(h1, gse), w_max)[0]))
    assert sp.diff(h1, w_max).is_positive is not False
    add(_eq("3.47", "wmax_H1_below_Hstar", wm47, "H_1 < H* iff w_max is below this "
            "(= w*)", r"w_{max} <", (), ("3.46", "D.H_1", "3.37")))
    assert _simp(wm47 - w_star) == 0
    add(_eq("D.G0_gt_Gstar", "G0_gt_Gstar", from_E(sp.Gt(to_E(g0), gse)), "G_0 > G* "
            "(holds iff k (e^{omega T} - 1) > 2, the map is unstable)", None, (),
            ("3.32b", "3.37")))
    wm_h0 = from_E(sp.factor(sp.solve(sp.Eq(to_E(h0), gse), w_max)[0]))
    add(_eq("D.H0_below_Hstar", "wmax_H0_below_Hstar", wm_h0, "H_0 < H* iff w_max is below "
            "this (= w*/2)", r"w_{max} <", (), ("3.32c", "3.37")))
    ns.update(g1=g1, g2=g2, h1=h1, h2=h2, i45=i45)


def _positional_basin(add: Callable[[Equation], None], ns: dict[str, Any]) -> None:
    """Chapter 3.2.2: the basin, its inequalities and its step count."""
    (d_star, f0, f_star, g0, g1, g2, h0, h1, h2, i45, lam3, nxtp, stable_pos, w_pos,
     w_star) = _unpack(ns, "d_star f0 f_star g0 g1 g2 h0 h1 h2 i45 lam3 nxtp stable_pos "
                           "w_pos w_star")
    # the basin itself: widths of the next three steps; later ones follow w_{j+1} - w* =
    # D* (w_j - w*) (checked), a geometric sequence
    w0 = w_pos
    w1 = sp.expand(w_pos.subs(nxtp, simultaneous=True))
    w2 = sp.expand(w1.subs(nxtp, simultaneous=True))
    w3 = sp.expand(w2.subs(nxtp, simultaneous=True))
    for wa, wb in ((w1, w2), (w2, w3)):
        assert sp.simplify(to_E(wb - w_star - lam3 * (wa - w_star))) == 0
    w0s, w1s, w2s = (sp.collect(_simp(e), [z, zdot, z_c]) for e in (w0, w1, w2))
    tail = sp.Or(w_star < w_max, sp.And(sp.Eq(w_star, w_max), lam3 > 0))
    basin_pos = sp.And(stable_pos, 0 < w0s, w0s < w_max, 0 < w1s, w1s < w_max,
                       0 < w2s, w2s < w_max, tail)
    add(_eq("D.widths_positional", "widths_positional", sp.ImmutableMatrix([w0s, w1s, w2s]),
            "widths of the next three steps from the state (z, zdot, z_c)",
            r"(w_{n+1}, w_{n+2}, w_{n+3})", (), ("3.27", "2.21")))
    add(_eq("D.basin_positional", "basin_positional", basin_pos, "recovery basin of the "
            "positional controller (stable gain, every later width in (0, w_max))",
            r"R^\infty_n", ("local stability is a precondition (section 3.2)",
                            "strict inequalities (3.13), (3.14)"),
            ("D.widths_positional", "3.11", "3.28", "3.36a")))
    empty_pos = sp.Or(w_star > w_max, sp.And(sp.Eq(w_star, w_max), lam3 <= 0))
    add(_eq("D.empty_positional", "empty_positional", empty_pos, "the positional basin is "
            "empty (stable gain)", None, (), ("D.basin_positional",)))
    # inequalities in the thesis's form F z_c + lower < z + zdot/omega < F z_c + upper
    lo_q = sp.Piecewise((from_E(g1), d_star >= 0), (sp.Max(from_E(g1), from_E(h2)), True))
    hi_q = sp.Piecewise((from_E(h1), d_star >= 0), (sp.Min(from_E(h1), from_E(g2)), True))
    add(_eq("D.bounds_positional", "bounds_positional", sp.ImmutableMatrix(
        [[f0, g0, h0], [f_star, lo_q, hi_q]]), "non-redundant inequalities of the basin "
        "(non-empty case): rows (F, lower, upper) meaning F z_c + lower < z + zdot/omega < "
        "F z_c + upper", r"(F, G, H)", ("stable gain, not empty",), ("3.35", "3.45")))
    n_tail = 2 + sp.ceiling(sp.log(1 - w_max / w_star) / sp.log(lam3))
    steps_pos = sp.Piecewise(
        (sp.nan, sp.Not(stable_pos)),
        (n_tail, sp.And(w_star > w_max, lam3 > 0)),
        (3, empty_pos),
        (3, sp.And(lam3 < 0, from_E(i45))),
        (2, True))
    add(_eq("D.steps_positional", "steps_positional", steps_pos, "steps after which the "
            "constraint set stops shrinking (when empty: after which it is empty)", None, (),
            ("3.45", "3.47", "D.basin_positional")))
    ns.update(basin_pos=basin_pos, steps_pos=steps_pos, empty_pos=empty_pos)



_NOTES = """\
Source: Corvino (2024), *State Space Structure & Global Stability of Hof Inverted Pendulum
Walking Models*, chapters 2 and 3 (seed `002_26688ff494ff2a84.txt`).  omega = sqrt(g/L) is in
1/s (the thesis writes "Hz").  States are in the heel-strike frame: the origin is the current
centre of pressure and the lateral axis flips at every strike.  `E` does not appear: algebra
with e^{omega T} is done on a positive symbol and substituted back.  Every printed formula is
compared in `symgait errata`."""


def _printed() -> list:
    from symgait.walking.printed import printed

    return printed()


def _functions(maps: dict, basin_off: sp.Basic, basin_pos: sp.Basic,
               a_pos: sp.Matrix) -> list[FunctionSpec]:
    f_const = (*maps["2.15a"], *maps["2.15b"])
    f_off = (*maps["2.18a"], *maps["2.18b"])
    return [
        FunctionSpec("walking_step_constant", (("x", S.STATE_4D), ("p", S.PARAMS_CONSTANT)),
                     (("x_next", f_const),), (("x_next", "x"),),
                     "constant step length/width map (2.15)"),
        FunctionSpec("walking_step_offset", (("x", S.STATE_4D), ("p", S.PARAMS_OFFSET)),
                     (("x_next", f_off), ("u", (maps["2.16a"], maps["2.16b"]))),
                     (("x_next", "x"),),
                     "constant offset map (2.18); u = (step length, step width) (2.16)"),
        FunctionSpec("walking_step_positional",
                     (("x", S.STATE_POSITIONAL), ("p", S.PARAMS_POSITIONAL[:4])),
                     (("x_next", tuple(maps["2.21"])), ("width", (maps["2.19"],))),
                     (("x_next", "x"),),
                     "positional control map (2.21); width = step width u_z (2.19)"),
        FunctionSpec("walking_is_recoverable_offset",
                     (("x", S.STATE_LATERAL), ("p", S.PARAMS_OFFSET_BASIN)),
                     (("recoverable", (sp.Piecewise((1, basin_off), (0, True)),)),),
                     (), "1 if (z, zdot) is in the offset controller's recovery basin, else 0"),
        FunctionSpec("walking_is_recoverable_positional",
                     (("x", S.STATE_POSITIONAL), ("p", S.PARAMS_POSITIONAL)),
                     (("recoverable", (sp.Piecewise((1, basin_pos), (0, True)),)),),
                     (), "1 if (z, zdot, z_c) is in the positional controller's recovery "
                     "basin, else 0"),
    ]
