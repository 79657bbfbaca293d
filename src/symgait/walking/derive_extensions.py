"""Closed forms beyond Corvino (2024): sagittal, 4-D and 5-D basins; bounded disturbances.

The thesis derives the lateral basins only.  With the same algebra on the same derived
step maps (:func:`symgait.walking.derive.step_maps`):

- **sagittal offset, 0 < step length < l_max**: the length of the next step is
  ``e^{omega T} (x + xdot/omega) - b_x``, and after one step ``x + xdot/omega = b_x`` whatever
  the state, so every later length is ``l* = b_x (e^{omega T} - 1)`` (2.17a): the basin is
  the strip ``b_x e^{-omega T} < x + xdot/omega < (l_max + b_x) e^{-omega T}`` when
  ``l* < l_max``, else empty -- the sagittal twin of (3.19)/(3.23);
- the sagittal and lateral maps are decoupled (they share only ``T``), so the basin of
  the 4-D offset map with both limits is the product of the two strips, and the basin of
  the 5-D map (sagittal offset, lateral positional control) is the sagittal strip times
  the positional basin; their step counts follow from the factors;
- **bounded foot-placement error** ``|d_n| <= delta`` added to every lateral step
  (``u_z = z^- + zdot^-/omega + b_z + d_n``; it enters exactly as ``b_z`` does): after one
  step ``z + zdot/omega = b_z + d_n``, so the widths are ``w_1 = e^{omega T} s + b_z + d_0``
  and ``w_{j+1} = w* + e^{omega T} d_{j-1} + d_j``.  The robust basin (every width in
  ``(0, w_max)`` for *every* admissible error sequence) is the strip
  ``(delta - b_z) e^{-omega T} < s < (w_max - b_z - delta) e^{-omega T}`` if
  ``(e^{omega T} + 1) delta < w*`` and ``w* + (e^{omega T} + 1) delta < w_max``, else empty:
  it exists only for ``delta < delta_max = min(b_z, w_max/(e^{omega T} + 1) - b_z)``;
- under positional control the width's response to an error is geometric after two
  steps, which gives ``delta_max = min(w*, w_max - w*) / (1 + h_1 + h_2/(1 - |D*|))``
  (the basin itself is left to the robust Gilbert-Tan LP).

The worst case over the error box is taken coefficient by coefficient (a linear form in
the errors is extreme at a vertex): ``sup |sum_i c_i d_i| = delta sum_i |c_i|``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import sympy as sp

from symgait.symbolic import Equation
from symgait.walking import symbols as S
from symgait.walking.symbols import E, b_x, b_z, delta, from_E, l_max, omega, to_E, w_max

SRC = "corvino2024"
BEYOND = "beyond the thesis"
s_x = sp.Symbol("s_x", real=True)  # x + xdot/omega, the sagittal extrapolated centre of mass
s_z = sp.Symbol("s", real=True)


def _eq(label: str, name: str, expr: sp.Basic, desc: str, lhs: str | None = None,
        assumptions: tuple[str, ...] = (), derived_from: tuple[str, ...] = ()) -> Equation:
    return Equation(f"{SRC}:{label}", name, expr, desc, lhs, (BEYOND, *assumptions),
                    tuple(f"{SRC}:{d}" for d in derived_from))


def _in_s(expr: sp.Expr, q: sp.Symbol, qd: sp.Symbol, s: sp.Symbol) -> sp.Expr:
    """``expr`` with ``qd = omega (s - q)`` (it must then not depend on ``q``)."""
    out = from_E(sp.expand(sp.simplify(to_E(expr).subs(qd, omega * (s - q)))))
    assert sp.diff(out, q) == 0, out
    return out


def _strip(expr_s: sp.Expr, s: sp.Symbol, lo: sp.Expr, hi: sp.Expr,
           s_state: sp.Expr) -> sp.Boolean:
    """``lo < expr < hi`` for ``expr`` affine and increasing in ``s``, as bounds on s."""
    assert sp.simplify(sp.diff(expr_s, s, 2)) == 0 and sp.diff(expr_s, s).is_positive
    a = from_E(sp.factor(to_E(sp.solve(sp.Eq(expr_s, lo), s)[0])))
    b = from_E(sp.factor(to_E(sp.solve(sp.Eq(expr_s, hi), s)[0])))
    return sp.And(a < s_state, s_state < b)


def sagittal(add: Callable[[Equation], None], ns: dict[str, Any]) -> dict[str, sp.Basic]:
    """The sagittal offset basin under 0 < step length < l_max.

    Parameters
    ----------
    add : callable
        ``add(equation)`` appends an :class:`~symgait.symbolic.Equation` to the
        derivation.
    ns : dict
        The derivation's intermediate results by name (``maps``, ``l_star``,
        ``w1_off``, ``basin_off``, ``w_star``, ``lam3``, ``a_pos``, ...).

    Returns
    -------
    dict of str to sympy.Basic
        ``basin`` (the strip, a ``sympy.And``), ``empty`` (``l* >= l_max``) and
        ``steps`` (after which the set stops shrinking); the equations
        ``D.length_offset`` ... ``D.steps_offset_x`` are added.
    """
    maps, l_star = ns["maps"], ns["l_star"]
    length = maps["2.16a"]  # u_x: the length of the step that ends the current stance
    length_s = _in_s(length, S.x, S.xdot, s_x)
    sx = S.x + S.xdot / omega
    add(_eq("D.length_offset", "length_offset", sp.collect(sp.expand(length_s.subs(s_x, sx)),
                                                           E),
            "length of the next step from the post-strike state (sagittal offset)",
            r"l_{n+1}", (), ("2.16a", "2.13")))
    strip = _strip(length_s, s_x, 0, l_max, sx)
    add(_eq("D.strip_offset_x", "strip_offset_x", strip, "one-step strip 0 < l_{n+1} < l_max",
            r"R^1_{x,n}", (), ("D.length_offset",)))
    nxt = dict(zip((S.x, S.xdot), maps["2.18a"], strict=True))
    sx_next = from_E(sp.factor(to_E(sp.simplify(sx.subs(nxt, simultaneous=True)))))
    assert sx_next == b_x, sx_next
    add(_eq("D.xcom_next_offset_x", "xcom_next_offset_x", sx_next, "x + xdot/omega after one "
            "offset step (state independent)", r"x_{n+1}^+ + \dot x_{n+1}^+/\omega", (),
            ("2.18a",)))
    len1 = sp.simplify(length.subs(nxt, simultaneous=True))
    assert sp.simplify(to_E(len1 - l_star)) == 0
    basin = sp.And(strip, l_star < l_max)
    add(_eq("D.basin_offset_x", "basin_offset_x", basin, "sagittal recovery basin of the "
            "offset controller: all lengths in (0, l_max); final after one step", r"R^\infty_x",
            ("strict inequalities",), ("D.strip_offset_x", "D.xcom_next_offset_x", "2.17a")))
    empty = sp.Ge(l_star, l_max)
    steps = sp.Piecewise((2, empty), (1, True))
    add(_eq("D.steps_offset_x", "steps_offset_x", steps, "steps after which the sagittal "
            "constraint set stops shrinking (2: empty after 2 steps)", None, (),
            ("D.basin_offset_x",)))
    return {"basin": basin, "empty": empty, "steps": steps}


def products(add: Callable[[Equation], None], ns: dict[str, Any],
             sag: dict[str, sp.Basic]) -> None:
    """The 4-D offset and 5-D (offset x, positional z) basins as products of strips.

    Parameters
    ----------
    add : callable
        ``add(equation)`` appends an :class:`~symgait.symbolic.Equation` to the
        derivation.
    ns : dict
        The derivation's intermediate results by name (``maps``, ``l_star``,
        ``w1_off``, ``basin_off``, ``w_star``, ``lam3``, ``a_pos``, ...).
    sag : dict of str to sympy.Basic
        The result of :func:`sagittal`.

    Returns
    -------
    None
        Adds ``D.basin_4d``, ``D.steps_4d``, ``D.basin_xz``, ``D.steps_xz``.
    """
    empty_z = sp.Ge(ns["w1_off"], w_max)
    for label, name, lat_basin, lat_empty, lat_steps, state, lat_label in (
            ("4d", "offset (x, xdot, z, zdot)", ns["basin_off"], empty_z, ns["steps_off"],
             "x, xdot, z, zdot", "D.basin_offset"),
            ("xz", "sagittal offset, lateral positional (x, xdot, z, zdot, z_c)",
             ns["basin_pos"], ns["empty_pos"], ns["steps_pos"], "x, xdot, z, zdot, z_c",
             "D.basin_positional")):
        add(_eq(f"D.basin_{label}", f"basin_{label}", sp.And(sag["basin"], lat_basin),
                f"recovery basin of the {name} map under 0 < length < l_max and 0 < width < "
                "w_max: the product of the sagittal and lateral basins (decoupled maps)",
                rf"R^\infty({state})", (), ("D.basin_offset_x", lat_label)))
        steps = sp.Piecewise(
            (sp.Min(sag["steps"], lat_steps), sp.And(sag["empty"], lat_empty)),
            (sag["steps"], sag["empty"]),
            (lat_steps, True))
        add(_eq(f"D.steps_{label}", f"steps_{label}", steps, "steps after which the product "
                "set stops shrinking (when empty: the first factor to empty)", None, (),
                (f"D.basin_{label}", "D.steps_offset_x")))


def robust_offset(add: Callable[[Equation], None], ns: dict[str, Any]) -> None:
    """The lateral offset basin under a placement error |d_n| <= delta at every step.

    Parameters
    ----------
    add : callable
        ``add(equation)`` appends an :class:`~symgait.symbolic.Equation` to the
        derivation.
    ns : dict
        The derivation's intermediate results by name (``maps``, ``l_star``,
        ``w1_off``, ``basin_off``, ``w_star``, ``lam3``, ``a_pos``, ...).

    Returns
    -------
    None
        Adds ``D.width_error_offset``, the robust strip, ``D.basin_offset_robust``
        and ``D.delta_max_offset``.
    """
    maps = ns["maps"]
    d0, d1 = sp.symbols("d_0 d_1", real=True)
    width = maps["2.16b"]  # u_z, the width of the step that ends the current stance
    step = maps["2.18b"]
    w0 = width.subs(b_z, b_z + d0)
    nxt = dict(zip(S.STATE_LATERAL, step.subs(b_z, b_z + d0), strict=True))
    # the next step's own error first, then the state after the first (erroneous) step
    w1 = from_E(sp.expand(sp.simplify(to_E(width.subs(b_z, b_z + d1)
                                           .subs(nxt, simultaneous=True)))))
    # the next width does not depend on the state: s' = b_z + d_0
    assert all(sp.diff(w1, v) == 0 for v in S.STATE_LATERAL), w1
    w_star = ns["w1_off"]
    assert sp.simplify(to_E(w1.subs({d0: 0, d1: 0}) - w_star)) == 0
    c1 = [sp.simplify(to_E(sp.diff(w1, d))) for d in (d0, d1)]
    c0 = sp.diff(w0, d0)
    assert c0 == 1 and all(c.is_positive for c in c1), (c0, c1)
    spread1 = from_E(sum(c1)) * delta  # sup over the error box of |w1 - w*|
    add(_eq("D.width_error_offset", "width_error_offset", sp.ImmutableMatrix(
        [from_E(c1[0]), from_E(c1[1])]), "coefficients of d_{n-1}, d_n in w_{n+1} - w* "
        "(n >= 1): the width error is e^{omega T} d_{n-1} + d_n", r"\partial w / \partial d",
        ("placement error d_n added to u_zn",), ("2.16b", "2.18b")))
    w0_s = _in_s(w0.subs(d0, 0), S.z, S.zdot, s_z)
    strip = _strip(w0_s, s_z, delta, w_max - delta, S.s_xcom)
    later = sp.And(spread1 < w_star, w_star + spread1 < w_max)
    add(_eq("D.robust_strip_offset", "robust_strip_offset", strip, "first step for every "
            "error |d_0| <= delta: delta < w_1 - d_0 < w_max - delta", r"R^1_{\delta}", (),
            ("3.17",)))
    add(_eq("D.robust_later_offset", "robust_later_offset", later, "every later width in "
            "(0, w_max) for every error sequence (state independent)", None, (),
            ("D.width_error_offset", "2.17b")))
    add(_eq("D.basin_offset_robust", "basin_offset_robust", sp.And(strip, later),
            "robust recovery basin of the offset controller under |d_n| <= delta",
            r"R^\infty_{\delta}", ("worst case at a vertex of the error box",),
            ("D.robust_strip_offset", "D.robust_later_offset")))
    dmax = sp.Min(b_z, w_max / (E + 1) - b_z)
    assert all(sp.simplify(to_E(sp.solve(sp.Eq(lhs, rhs), delta)[0] - bound)) == 0
               for lhs, rhs, bound in ((spread1, w_star, b_z),
                                       (w_star + spread1, w_max, w_max / (E + 1) - b_z)))
    add(_eq("D.delta_max_offset", "delta_max_offset", dmax, "largest placement error for "
            "which the robust basin is not empty (delta < this); the lower bound b_z is a "
            "crossover: w* - (e^{omega T} + 1) delta > 0", r"\delta_{max}", (),
            ("D.robust_later_offset",)))


def _exp_to_E(expr: sp.Expr) -> sp.Expr:
    """Hyperbolic and exponential functions of multiples of omega T in the symbol E."""
    return sp.factor(sp.expand(sp.expand(expr.rewrite(sp.exp))).subs(sp.exp(omega * S.T),
                                                                     S.Es))


def robust_positional(add: Callable[[Equation], None], ns: dict[str, Any]) -> None:
    """Placement errors under positional control: the width's error gain and delta_max.

    The width responds to an error ``d`` made ``i`` steps earlier with ``h_0 = 1``,
    ``h_1``, ``h_2`` and then ``h_{i+1} = D* h_i``; so the worst case over the error box
    tends to ``delta (1 + |h_1| + |h_2| / (1 - |D*|))``.  Every width tends to ``w*``, so
    the robust basin is empty when that exceeds ``min(w*, w_max - w*)``, and holds the
    fixed point (hence is not empty) when it is below.

    Parameters
    ----------
    add : callable
        ``add(equation)`` appends an :class:`~symgait.symbolic.Equation` to the
        derivation.
    ns : dict
        The derivation's intermediate results by name (``maps``, ``l_star``,
        ``w1_off``, ``basin_off``, ``w_star``, ``lam3``, ``a_pos``, ...).

    Returns
    -------
    None
        Adds ``D.width_error_positional``, ``D.error_gain_positional`` and
        ``D.delta_max_positional``.
    """
    maps, w_star, lam3 = ns["maps"], ns["w_star"], ns["lam3"]
    state = sp.Matrix(S.STATE_POSITIONAL)
    G = sp.Matrix(maps["2.21"]).diff(b_z)  # the error enters the map as b_z does
    C = sp.Matrix([maps["2.19"]]).jacobian(state).applyfunc(_exp_to_E)
    A = sp.Matrix(ns["a_pos"]).applyfunc(_exp_to_E)
    assert sp.diff(maps["2.19"], b_z) == 1
    h, row = [], C
    for _ in range(4):
        h.append(sp.factor((row * G)[0]))
        row = (row * A).applyfunc(sp.factor)
    d_star = _exp_to_E(lam3)
    assert all(sp.factor(h[i + 1] - d_star * h[i]) == 0 for i in (1, 2)), h
    assert all(sp.expand(v.subs(S.Es, sp.Symbol("Ep", positive=True) + 1)).is_nonnegative
               for v in h[:2]), h  # h_1, h_2 >= 0 for E > 1, k >= 0
    add(_eq("D.width_error_positional", "width_error_positional", sp.ImmutableMatrix(
        [from_E(h[0]), from_E(h[1])]), "response of the width to a placement error made one "
        "and two steps earlier (h_1, h_2); later ones follow h_{i+1} = D* h_i",
        r"(h_1, h_2)", ("placement error d_n added to u_zn",), ("2.19", "2.21", "3.36a")))
    abs_d = sp.Piecewise((lam3, lam3 >= 0), (-lam3, True))
    gain = 1 + from_E(h[0]) + from_E(h[1]) / (1 - abs_d)
    add(_eq("D.error_gain_positional", "error_gain_positional", gain, "sup over the error "
            "box of |w_t - w_t(no error)| / delta as t grows", r"\sum_i |h_i|", (
                "stable gain",), ("D.width_error_positional",)))
    add(_eq("D.delta_max_positional", "delta_max_positional",
            sp.Min(w_star, w_max - w_star) / gain, "largest placement error with a non-empty "
            "robust basin (delta < this), positional control", r"\delta_{max}",
            ("stable gain, w* < w_max",), ("D.error_gain_positional", "3.28")))


def extensions(add: Callable[[Equation], None], ns: dict[str, Any]) -> None:
    """Every closed form of this module, appended after the thesis's equations.

    Parameters
    ----------
    add : callable
        ``add(equation)`` appends an :class:`~symgait.symbolic.Equation` to the
        derivation.
    ns : dict
        The derivation's intermediate results by name (``maps``, ``l_star``,
        ``w1_off``, ``basin_off``, ``w_star``, ``lam3``, ``a_pos``, ...).

    Returns
    -------
    None
    """
    sag = sagittal(add, ns)
    products(add, ns, sag)
    robust_offset(add, ns)
    robust_positional(add, ns)
