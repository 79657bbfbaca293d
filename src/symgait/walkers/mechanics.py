"""Swing dynamics and impact maps of planar point-foot walkers, by sympy.physics.mechanics.

A walker in single support is a planar mechanism pinned at its stance foot.
:class:`StanceChain` holds its kinematics (points and massive bodies as
functions of the generalised coordinates ``q(t)``); from it

* :func:`swing_dynamics` forms Lagrange's equations with
  :class:`sympy.physics.mechanics.LagrangesMethod` and splits them as
  ``M(q) qdd + C(q, qd) + G(q) = B u`` (seed 000, App. 2.1);
* :func:`impact_map` derives the plastic heel-strike map from conservation of
  angular momentum: of the whole walker about the new contact point, and of
  every sub-mechanism hanging on the trailing side of a joint about that joint
  (the only impulses are at the new contact and in the joints), followed by
  the relabelling of the legs.

Nothing here is typed in: the equations come from positions, masses and
inertias only.

Examples
--------
>>> import sympy as sp
>>> from sympy.physics import mechanics as me
>>> th = me.dynamicsymbols("th")
>>> N = me.ReferenceFrame("N"); O = me.Point("O"); O.set_vel(N, 0)
>>> P = O.locatenew("P", -sp.sin(th) * N.x + sp.cos(th) * N.y)
>>> chain = StanceChain((th,), N, O, {"P": P}, {"P": me.Particle("mP", P, 1)}, -N.y)
>>> M, C, G, B = swing_dynamics(chain)
>>> M, sp.simplify(G[0])
(Matrix([[1]]), -sin(q1))
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import sympy as sp
from sympy.physics import mechanics as me


@dataclass
class StanceChain:
    """Kinematics of a planar walker pinned at its stance foot.

    Parameters
    ----------
    q : tuple of sympy.Function
        Generalised coordinates (``dynamicsymbols``).
    frame : ReferenceFrame
        Inertial frame; the sagittal plane is ``frame.x``-``frame.y``.
    origin : Point
        The stance foot (at rest).
    points : dict
        Named points (``"hip"``, ``"swing_foot"``, joints...).
    bodies : dict
        Named :class:`Particle` / :class:`RigidBody` objects.
    gravity : Vector
        Gravitational acceleration.
    loads : list
        ``(Point or ReferenceFrame, Vector)`` forces and torques of the inputs.
    inputs : tuple of sympy.Symbol
        Input symbols ``u`` appearing linearly in ``loads``.
    """

    q: tuple[Any, ...]
    frame: Any
    origin: Any
    points: dict[str, Any]
    bodies: dict[str, Any]
    gravity: Any
    loads: list[tuple[Any, Any]] = field(default_factory=list)
    inputs: tuple[sp.Symbol, ...] = ()


def plain_state(n: int, names: Sequence[str] | None = None) -> tuple[list[sp.Symbol], ...]:
    """Plain symbols ``q, qd, qdd`` for ``n`` coordinates (named ``names``).

    Parameters
    ----------
    n : int
        Number of coordinates.
    names : sequence of str, optional
        Their names (default ``q1, q2, ...``; ``n`` is then unused).

    Returns
    -------
    q, qd, qdd : list of sympy.Symbol
        ``name``, ``namedot``, ``nameddot`` per coordinate.

    Examples
    --------
    >>> plain_state(2)
    ([q1, q2], [q1dot, q2dot], [q1ddot, q2ddot])
    """
    names = list(names) if names is not None else [f"q{i + 1}" for i in range(n)]
    q = [sp.Symbol(s) for s in names]
    qd = [sp.Symbol(f"{s}dot") for s in names]
    qdd = [sp.Symbol(f"{s}ddot") for s in names]
    return q, qd, qdd


def to_plain(expr: Any, qt: Sequence[Any], q: Sequence[sp.Symbol], qd: Sequence[sp.Symbol],
             qdd: Sequence[sp.Symbol] | None = None) -> Any:
    """Replace ``q(t)``, ``q'(t)``, ``q''(t)`` by plain symbols.

    Parameters
    ----------
    expr : sympy.Basic
        An expression (or matrix) in dynamic symbols.
    qt : sequence of sympy.Function
        The dynamic symbols ``q(t)``.
    q, qd : sequence of sympy.Symbol
        Their plain replacements and those of ``q'(t)``.
    qdd : sequence of sympy.Symbol, optional
        Replacements of ``q''(t)`` (default: second derivatives are kept).

    Returns
    -------
    sympy.Basic
        ``expr`` in plain symbols.

    Examples
    --------
    >>> th = me.dynamicsymbols("th")
    >>> q, qd, qdd = plain_state(1, ["th"])
    >>> to_plain(sp.sin(th) * th.diff() ** 2, [th], q, qd)
    thdot**2*sin(th)
    """
    t = me.dynamicsymbols._t
    rep: dict[Any, Any] = {}
    if qdd is not None:
        rep.update({a.diff(t, 2): b for a, b in zip(qt, qdd, strict=True)})
    rep.update({a.diff(t): b for a, b in zip(qt, qd, strict=True)})
    sub = me.msubs(expr, rep)
    return me.msubs(sub, dict(zip(qt, q, strict=True)))


def swing_dynamics(chain: StanceChain, names: Sequence[str] | None = None
                   ) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix, sp.Matrix]:
    """``M, C, G, B`` of ``M(q) qdd + C(q, qd) + G(q) = B u`` by Lagrange's equations.

    Parameters
    ----------
    chain : StanceChain
        The walker in single support.
    names : sequence of str, optional
        Names of the plain coordinate symbols (default ``q1, q2, ...``).

    Returns
    -------
    tuple of sympy.Matrix
        ``M`` (n x n), ``C`` (n), ``G`` (n), ``B`` (n x len(inputs)), in plain
        symbols ``q``, ``qdot``.

    Examples
    --------
    An inverted pendulum of mass ``m`` at height ``l``:

    >>> th = me.dynamicsymbols("th")
    >>> m, l, g = sp.symbols("m l g", positive=True)
    >>> N, O = me.ReferenceFrame("N"), me.Point("O")
    >>> O.set_vel(N, 0)
    >>> hip = O.locatenew("hip", l * (-sp.sin(th) * N.x + sp.cos(th) * N.y))
    >>> hip.set_vel(N, hip.pos_from(O).dt(N))
    >>> chain = StanceChain((th,), N, O, {"hip": hip}, {"hip": me.Particle("hip", hip, m)},
    ...                     -g * N.y)
    >>> swing_dynamics(chain, ["th"])[:3]
    (Matrix([[l**2*m]]), Matrix([[0]]), Matrix([[-g*l*m*sin(th)]]))
    """
    n = len(chain.q)
    q, qd, _ = plain_state(n, names)
    bodies = list(chain.bodies.values())
    for b in bodies:
        r = (b.point if isinstance(b, me.Particle) else b.masscenter).pos_from(chain.origin)
        b.potential_energy = -b.mass * chain.gravity.dot(r)
    L = me.Lagrangian(chain.frame, *bodies)
    lm = me.LagrangesMethod(L, list(chain.q), forcelist=list(chain.loads) or None,
                            frame=chain.frame)
    lm.form_lagranges_equations()
    Mm = to_plain(lm.mass_matrix, chain.q, q, qd).applyfunc(sp.simplify)
    forcing = to_plain(lm.forcing, chain.q, q, qd)
    u0 = {u: 0 for u in chain.inputs}
    B = forcing.jacobian(list(chain.inputs)) if chain.inputs else sp.zeros(n, 0)
    free = forcing.subs(u0)
    G = (-free.subs({v: 0 for v in qd})).applyfunc(sp.simplify)
    C = (-free - G).applyfunc(sp.simplify)
    return Mm, C, G, B.applyfunc(sp.simplify)


def angular_momentum(chain: StanceChain, bodies: Sequence[str], pivot: str,
                     q: Sequence[sp.Symbol], qd: Sequence[sp.Symbol]) -> sp.Expr:
    """z-component of the angular momentum of ``bodies`` about the point ``pivot``.

    Absolute velocities are used and the pivot is held where it is: this is
    the quantity whose jump equals the moment of the impulses about the
    pivot's position at the instant of impact.

    Parameters
    ----------
    chain : StanceChain
        The walker.
    bodies : sequence of str
        Keys of ``chain.bodies``.
    pivot : str
        ``"origin"`` or a key of ``chain.points``.
    q, qd : sequence of sympy.Symbol
        Plain symbols replacing the coordinates and their rates.

    Returns
    -------
    sympy.Expr
        The z-component, in plain symbols.
    """
    P = chain.origin if pivot == "origin" else chain.points[pivot]
    h = sum((chain.bodies[b].angular_momentum(P, chain.frame).dot(chain.frame.z)
             for b in bodies), sp.S.Zero)
    return to_plain(h, chain.q, q, qd)


def impact_map(
    chain: StanceChain,
    groups: Sequence[tuple[str, Sequence[str]]],
    mirror: dict[str, str],
    relabel: Sequence[sp.Expr],
    names: Sequence[str],
    *,
    leading_order_in: sp.Symbol | None = None,
) -> tuple[list[sp.Expr], list[sp.Expr], list[sp.Expr]]:
    """Heel-strike map ``(q-, qd-) -> (q+, qd+)`` from angular momentum conservation.

    Parameters
    ----------
    chain : StanceChain
        The walker; the same kinematics describes it before the impact (old
        labels) and after it (new labels, new stance foot at the origin).
    groups : sequence of (pivot, bodies)
        In the old labels: each set of bodies whose angular momentum about
        ``pivot`` is conserved through the impact.  ``pivot`` ``"origin"`` is
        the old stance foot.
    mirror : dict
        Old label -> new label of every body and point (``"origin"`` and the
        swing foot exchange).
    relabel : sequence of sympy.Expr
        ``q+`` in terms of the plain ``q-`` symbols.
    names : sequence of str
        Names of the plain coordinates.
    leading_order_in : sympy.Symbol, optional
        Keep only the lowest-order term of each balance in this small
        parameter (used for the limit of vanishing foot mass).

    Returns
    -------
    tuple
        ``(qplus, qdplus, balances)``: the new coordinates, the new velocities
        (linear in ``qd-``), and the momentum balances ``H- - H+`` used.
    """
    qdp, raw = momentum_balances(chain, groups, mirror, relabel, names)
    balances = []
    for bal in raw:
        if leading_order_in is not None:
            bal = leading_order(bal, leading_order_in)
        balances.append(sp.simplify(bal))
    sol = sp.solve(balances, qdp, dict=True)
    if len(sol) != 1:
        raise RuntimeError("impact momentum balances do not determine the new velocities")
    qd_plus = [sp.simplify(sol[0][v]) for v in qdp]
    return list(relabel), qd_plus, balances


def momentum_balances(chain: StanceChain, groups: Sequence[tuple[str, Sequence[str]]],
                      mirror: dict[str, str], relabel: Sequence[sp.Expr],
                      names: Sequence[str]) -> tuple[list[sp.Symbol], list[sp.Expr]]:
    """The angular-momentum balances ``H- - H+`` of an impact, expanded.

    Arguments as for :func:`impact_map`.  Returns the symbols of the new
    velocities and one balance per group (linear in those symbols), for a
    caller that solves them symbolically (:func:`impact_map`) or keeps them
    as a linear system ``A qd+ = b``.

    Parameters
    ----------
    chain, groups, mirror, relabel, names
        As for :func:`impact_map`.

    Returns
    -------
    qdot_plus : list of sympy.Symbol
        ``<name>dot_plus`` per coordinate.
    balances : list of sympy.Expr
        One expanded balance per group.
    """
    n = len(chain.q)
    q, qd, _ = plain_state(n, names)
    qdp = [sp.Symbol(f"{s}dot_plus") for s in names]
    qp_sym = [sp.Symbol(f"{s}_plus") for s in names]
    balances = []
    for pivot, bodies in groups:
        h_minus = angular_momentum(chain, bodies, pivot, q, qd)
        h_plus = angular_momentum(chain, [mirror[b] for b in bodies], mirror[pivot], qp_sym, qdp)
        h_plus = h_plus.subs(dict(zip(qp_sym, relabel, strict=True)), simultaneous=True)
        balances.append(sp.expand(h_minus - h_plus))
    return qdp, balances


def leading_order(expr: sp.Expr, eps: sp.Symbol) -> sp.Expr:
    """The lowest-order non-zero coefficient of the polynomial ``expr`` in ``eps``.

    Examples
    --------
    >>> e = sp.Symbol("e"); x = sp.Symbol("x")
    >>> leading_order(e * x + e**2 * x**2, e)
    x

    Parameters
    ----------
    expr : sympy.Expr
        A polynomial in ``eps``.
    eps : sympy.Symbol
        The small parameter.

    Returns
    -------
    sympy.Expr
        That coefficient (0 if every coefficient is 0).
    """
    poly = sp.Poly(sp.expand(expr), eps)
    terms = sorted(poly.terms(), key=lambda t: t[0][0])
    for _, c in terms:
        if sp.simplify(c) != 0:
            return c
    return sp.S.Zero


def first_order_form(M: sp.Matrix, C: sp.Matrix, G: sp.Matrix, B: sp.Matrix,
                     qd: Sequence[sp.Symbol], u: Sequence[sp.Symbol] = ()) -> list[sp.Expr]:
    """``xdot = (qd, M^{-1} (B u - C - G))`` (App. 2.2) for a small ``M``.

    Solved with ``LUsolve`` and simplified; for large mechanisms keep ``M``
    symbolic and solve numerically instead.

    Parameters
    ----------
    M : sympy.Matrix
        ``n x n`` mass matrix.
    C, G : sympy.Matrix
        ``n x 1`` velocity and gravity terms.
    B : sympy.Matrix
        ``n x len(u)`` input matrix (unused when ``u`` is empty).
    qd : sequence of sympy.Symbol
        The velocities.
    u : sequence of sympy.Symbol, optional
        The inputs (default none: passive).

    Returns
    -------
    list of sympy.Expr
        The ``2 n`` entries of ``xdot``.

    Examples
    --------
    >>> x, v, u = sp.symbols("x v u")
    >>> M, C, G, B = sp.Matrix([[2]]), sp.Matrix([0]), sp.Matrix([x]), sp.Matrix([[1]])
    >>> first_order_form(M, C, G, B, [v], [u])
    [v, u/2 - x/2]
    """
    rhs = -C - G
    if u:
        rhs = rhs + B * sp.Matrix(u)
    qdd = M.LUsolve(rhs).applyfunc(sp.simplify)
    return list(qd) + list(qdd)
