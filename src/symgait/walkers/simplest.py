"""The simplest walking model (Garcia, Chatterjee, Ruina and Coleman 1998).

A point mass ``M`` at the hip, point feet of mass ``m`` on massless legs of
length ``l``, on a slope ``gamma``; the limit ``beta = m / M -> 0`` with time
in units of ``sqrt(l / g)``.  ``theta`` is the stance-leg angle from the slope
normal, ``phi`` the angle from the stance leg to the swing leg; heel strike is
``phi = 2 theta`` (scuffing at ``phi = 0`` is ignored, as in the paper).

The equations are derived here from the finite-foot-mass compass (positions
and masses only) and the limit is taken term by term; :mod:`.printed` holds
the published forms they are compared with.

Examples
--------
>>> from symgait.walkers.simplest import STATE, PARAMS, GUESS
>>> STATE
('theta', 'phi', 'thetadot', 'phidot')
>>> PARAMS
('gamma',)
>>> round(GUESS[0], 3)
0.2
"""

from __future__ import annotations

from typing import Any

#: State order (q, qdot); also the CSV column names of stride data.
STATE = ("theta", "phi", "thetadot", "phidot")
#: Parameters of the generated functions.
PARAMS = ("gamma",)
#: Default slope (rad): the value Garcia et al. (1998) tabulate.
DEFAULT_PARAMS = {"gamma": 0.009}
#: Published long-period gait at gamma = 0.009, state just after heel strike:
#: theta*, thetadot* (Garcia et al. 1998; values as listed in M. Garcia's 1998
#: simulation code accompanying the paper), and its two non-trivial
#: eigenvalues -0.19120868949940 +/- 0.55633363687106 i.
PUBLISHED_GAMMA = 0.009
PUBLISHED_THETA = 0.20031090049483
PUBLISHED_THETADOT = -0.19983247291764
PUBLISHED_EIG = complex(-0.19120868949940, 0.55633363687106)
#: Published short-period (unstable) gait at gamma = 0.009 and its eigenvalues 4.000, 0.459.
PUBLISHED_SHORT_THETA = 0.19393736960624
PUBLISHED_SHORT_THETADOT = -0.20386692731962
PUBLISHED_SHORT_EIG = (4.000, 0.459)


def guess_from(theta: float, thetadot: float) -> tuple[float, ...]:
    """Full state just after heel strike from a published ``(theta, thetadot)``.

    On the guard ``phi = 2 theta`` and, by the impact map,
    ``phidot = (1 - cos 2 theta) thetadot``.

    Parameters
    ----------
    theta : float
        Stance-leg angle just after heel strike [rad].
    thetadot : float
        Its rate [rad per unit of ``sqrt(l/g)``].

    Returns
    -------
    tuple of float
        ``(theta, phi, thetadot, phidot)``.

    Examples
    --------
    >>> [round(v, 5) for v in guess_from(0.2, -0.2)]
    [0.2, 0.4, -0.2, -0.01579]
    """
    import math

    return (theta, 2 * theta, thetadot, (1 - math.cos(2 * theta)) * thetadot)


#: Default Newton guess (the published gait, completed by the impact map).
GUESS = guess_from(PUBLISHED_THETA, PUBLISHED_THETADOT)
#: Newton guess of the published short-period gait.
SHORT_GUESS = guess_from(PUBLISHED_SHORT_THETA, PUBLISHED_SHORT_THETADOT)


def derive() -> dict[str, Any]:
    """Derive the simplest walker: stance dynamics, heel-strike guard and impact map.

    Returns
    -------
    dict
        ``symbols`` (q, qd, params), ``M, C, G, B``, ``xdot`` (first-order
        form), ``guard`` (heel-strike factor), ``foot_height``,
        ``qplus``/``qdplus`` (impact map), ``balances`` and the
        finite-foot-mass equations before the limit (``M_beta`` ...).
    """
    import sympy as sp
    from sympy.physics import mechanics as me

    from symgait.walkers.mechanics import (
        StanceChain,
        impact_map,
        leading_order,
        plain_state,
        swing_dynamics,
    )

    th, ph = me.dynamicsymbols("theta phi")
    gamma, beta = sp.symbols("gamma beta", real=True)
    Mh, l, g = sp.Integer(1), sp.Integer(1), sp.Integer(1)  # hip mass, leg, gravity scaled out
    N = me.ReferenceFrame("N")  # N.x down the slope, N.y normal to it
    O = me.Point("O")
    O.set_vel(N, 0)
    hip = O.locatenew("hip", l * (-sp.sin(th) * N.x + sp.cos(th) * N.y))
    foot = hip.locatenew("swing_foot", l * (sp.sin(th - ph) * N.x - sp.cos(th - ph) * N.y))
    for p in (hip, foot):
        p.set_vel(N, p.pos_from(O).dt(N))
    bodies = {
        "hip_mass": me.Particle("hip_mass", hip, Mh),
        "stance_foot_mass": me.Particle("stance_foot_mass", O, beta * Mh),
        "swing_foot_mass": me.Particle("swing_foot_mass", foot, beta * Mh),
    }
    grav = g * (sp.sin(gamma) * N.x - sp.cos(gamma) * N.y)
    chain = StanceChain((th, ph), N, O, {"hip": hip, "swing_foot": foot}, bodies, grav)
    names = STATE[:2]
    q, qd, qdd = plain_state(2, names)
    theta, phi = q

    Mb, Cb, Gb, _ = swing_dynamics(chain, names)
    resid = Mb * sp.Matrix(qdd) + Cb + Gb
    rows = [leading_order(sp.expand(r), beta) for r in resid]
    sol = sp.solve(rows, qdd, dict=True)[0]
    qdd_expr = [sp.simplify(sol[a]) for a in qdd]
    # Leading order in beta, written back as M qdd + C + G = 0 (B = 0: passive).
    lin = sp.Matrix(rows)
    M0 = lin.jacobian(qdd).applyfunc(sp.simplify)
    rest = (lin - M0 * sp.Matrix(qdd)).applyfunc(sp.expand)
    G0 = rest.subs({v: 0 for v in qd}).applyfunc(sp.simplify)
    C0 = (rest - G0).applyfunc(sp.simplify)

    height = sp.simplify(foot.pos_from(O).dot(N.y).subs({th: theta, ph: phi}))
    guard = phi - 2 * theta  # heel-strike factor of the foot height; rises through 0
    mirror = {"hip": "hip", "hip_mass": "hip_mass", "origin": "swing_foot",
              "swing_foot": "origin", "stance_foot_mass": "swing_foot_mass",
              "swing_foot_mass": "stance_foot_mass"}
    groups = [("swing_foot", ["hip_mass", "stance_foot_mass", "swing_foot_mass"]),
              ("hip", ["stance_foot_mass"])]
    qplus, qdplus, balances = impact_map(chain, groups, mirror, [theta - phi, -phi], names,
                                         leading_order_in=beta)
    return {
        "q": q, "qd": qd, "params": [gamma],
        "M": M0, "C": C0, "G": G0, "B": sp.zeros(2, 0),
        "M_beta": Mb, "C_beta": Cb, "G_beta": Gb,
        "xdot": list(qd) + qdd_expr,
        "foot_height": height, "guard": guard,
        "accept": theta,  # heel strike only after the stance leg passed the normal
        "fall": sp.cos(theta),  # hip above the slope
        "qplus": qplus, "qdplus": qdplus, "balances": balances,
    }
