"""Planar point-foot five-link biped (torso, two thighs, two shanks), seed 000 ch. 3.2.3, App. 2.

Absolute segment angles from the vertical, counter-clockwise positive (the
convention of :mod:`symgait.walkers.compass`): ``th1`` stance shank and ``th2``
stance thigh point up (foot to knee, knee to hip: ``(-sin th, cos th)``),
``th3`` the torso points up from the hip, ``th4`` swing thigh and ``th5`` swing
shank point down (``(sin th, -cos th)``).  The relabelling at heel strike is
then ``(th1, ..., th5) -> (th5, th4, th3, th2, th1)``.  Four joint torques act:
``u1`` stance knee, ``u2`` stance hip, ``u3`` swing hip, ``u4`` swing knee
(each on the distal-to-proximal segment pair as ``+u`` / ``-u``).

Parameters (:data:`PHYSICAL`, sources in :data:`SOURCES`): segment lengths
``l_s = l_t = 0.345 m`` from seed 000 (``l1 = l2 = l3 = 34.5 cm``; the torso
length does not enter point-foot dynamics, only its centre of mass does);
masses, inertias and centres of mass of RABBIT (Chevallereau et al. 2003,
Westervelt, Grizzle and Koditschek 2003, Table I), the leg centres of mass
scaled to the seed's lengths by the ratio ``0.345 / 0.4``.  The paper is not
available offline; the values were compared with two independent public
transcriptions of the RABBIT table (a MATLAB parameter file: masses 12 / 6.8 /
3.2 kg, inertias 1.33 / 0.47 / 0.2 kg m^2, centres of mass 0.24 / 0.11 / 0.24 m
from the hip, hip and knee; a ``rabbit`` URDF: torso 12.0 kg, 1.33 kg m^2)
and agree with both.  (A widely copied five-link demo labelled RABBIT, with a
20 kg torso, does not match Table I and was not used.)

Examples
--------
>>> from symgait.walkers.fivelink import STATE, PHYSICAL
>>> STATE[:5]
('th1', 'th2', 'th3', 'th4', 'th5')
>>> PHYSICAL["l_s"], PHYSICAL["m_T"]
(0.345, 12.0)
"""

from __future__ import annotations

import functools
from typing import Any

NAMES = ("th1", "th2", "th3", "th4", "th5")
STATE = NAMES + tuple(f"{s}dot" for s in NAMES)
PARAMS = ("gamma",)
DEFAULT_PARAMS = {"gamma": 0.0}

#: Physical parameters (SI units).
PHYSICAL = {
    "l_s": 0.345, "l_t": 0.345,          # shank, thigh length
    "c_t": 0.24 * 0.345 / 0.4,           # shank centre of mass, from the knee
    "c_f": 0.11 * 0.345 / 0.4,           # thigh centre of mass, from the hip
    "p_T": 0.24,                         # torso centre of mass, from the hip
    "m_T": 12.0, "m_f": 6.8, "m_t": 3.2,  # torso, thigh (femur), shank (tibia) mass
    "I_T": 1.33, "I_f": 0.47, "I_t": 0.20,  # inertias about the centres of mass
    "g": 9.81,
}
SOURCES = {
    "l_s": "seed 000 (000_a4ab134156a9ec65.txt), ch. 3.2.3: l1 = l2 = l3 = 34.5 cm",
    "l_t": "seed 000, ch. 3.2.3: l1 = l2 = l3 = 34.5 cm",
    "c_t": "RABBIT tibia 0.24 m of 0.40 m (Chevallereau et al. 2003), scaled to 0.345 m",
    "c_f": "RABBIT femur 0.11 m of 0.40 m (Chevallereau et al. 2003), scaled to 0.345 m",
    "p_T": "RABBIT torso 0.24 m (Westervelt, Grizzle, Koditschek 2003, Table I)",
    "m_T": "RABBIT (Westervelt et al. 2003, Table I)",
    "m_f": "RABBIT (Westervelt et al. 2003, Table I)",
    "m_t": "RABBIT (Westervelt et al. 2003, Table I)",
    "I_T": "RABBIT (Westervelt et al. 2003, Table I)",
    "I_f": "RABBIT (Westervelt et al. 2003, Table I)",
    "I_t": "RABBIT (Westervelt et al. 2003, Table I)",
    "g": "standard gravity",
}


def derive() -> dict[str, Any]:
    """Swing dynamics and impact balances of the five-link biped (symbolic parameters).

    Returns
    -------
    dict
        ``q, qd, params, M, C, G, B`` (``M qdd + C + G = B u``), ``foot`` and
        ``hip`` (positions relative to the stance foot, horizontal and
        vertical), ``A_imp, b_imp`` (the momentum balances
        ``A_imp(q-) qd+ = b_imp(q-, qd-)``) and ``qplus`` (relabelling).
    """
    import sympy as sp
    from sympy.physics import mechanics as me

    from symgait.walkers.mechanics import (
        StanceChain,
        momentum_balances,
        plain_state,
        swing_dynamics,
    )

    th = me.dynamicsymbols("th1:6")
    syms = {k: sp.Symbol(k, positive=True) for k in PHYSICAL}
    ls, lt, ct, cf, pT = (syms[k] for k in ("l_s", "l_t", "c_t", "c_f", "p_T"))
    N = me.ReferenceFrame("N")
    O = me.Point("O")
    O.set_vel(N, 0)
    F = [N.orientnew(f"F{i + 1}", "Axis", (th[i], N.z)) for i in range(5)]

    def up(a: Any) -> Any:
        return -sp.sin(a) * N.x + sp.cos(a) * N.y

    def dn(a: Any) -> Any:
        return sp.sin(a) * N.x - sp.cos(a) * N.y

    k1 = O.locatenew("stance_knee", ls * up(th[0]))
    hip = k1.locatenew("hip", lt * up(th[1]))
    k2 = hip.locatenew("swing_knee", lt * dn(th[3]))
    foot = k2.locatenew("swing_foot", ls * dn(th[4]))
    coms = [O.locatenew("c1", (ls - ct) * up(th[0])), k1.locatenew("c2", (lt - cf) * up(th[1])),
            hip.locatenew("c3", pT * up(th[2])), hip.locatenew("c4", cf * dn(th[3])),
            k2.locatenew("c5", ct * dn(th[4]))]
    for pt in (k1, hip, k2, foot, *coms):
        pt.set_vel(N, pt.pos_from(O).dt(N))
    seg = [("stance_shank", "m_t", "I_t"), ("stance_thigh", "m_f", "I_f"), ("torso", "m_T", "I_T"),
           ("swing_thigh", "m_f", "I_f"), ("swing_shank", "m_t", "I_t")]
    bodies = {nm: me.RigidBody(nm, c, F[i], syms[m], (me.inertia(F[i], 0, 0, syms[inn]), c))
              for i, ((nm, m, inn), c) in enumerate(zip(seg, coms, strict=True))}
    u = sp.symbols("u1:5")
    loads = []
    for uk, (a, b) in zip(u, [(0, 1), (1, 2), (2, 3), (3, 4)], strict=True):
        loads += [(F[b], uk * N.z), (F[a], -uk * N.z)]
    points = {"hip": hip, "stance_knee": k1, "swing_knee": k2, "swing_foot": foot}
    chain = StanceChain(tuple(th), N, O, points, bodies, -syms["g"] * N.y, loads, u)
    M, C, G, B = swing_dynamics(chain, NAMES)
    q, qd, _ = plain_state(5, NAMES)
    relabel = [q[4], q[3], q[2], q[1], q[0]]
    mirror = {"origin": "swing_foot", "swing_foot": "origin", "stance_knee": "swing_knee",
              "swing_knee": "stance_knee", "hip": "hip", "torso": "torso",
              "stance_shank": "swing_shank", "swing_shank": "stance_shank",
              "stance_thigh": "swing_thigh", "swing_thigh": "stance_thigh"}
    # sub-mechanisms whose angular momentum about a point is conserved at heel strike
    # (impulses only at the new contact and in the joints; the old stance foot lifts off)
    trail = ["stance_shank", "stance_thigh", "torso", "swing_thigh"]
    groups = [("swing_foot", list(bodies)), ("stance_knee", trail[:1]), ("hip", trail[:2]),
              ("hip", trail[:3]), ("swing_knee", trail)]
    qdp, bal = momentum_balances(chain, groups, mirror, relabel, NAMES)
    bal = sp.Matrix(bal)
    A = -bal.jacobian(qdp)
    b = (bal + A * sp.Matrix(qdp)).applyfunc(sp.expand)

    def plain(v: Any) -> list[Any]:
        return [sp.simplify(me.msubs(v.dot(e), dict(zip(th, q, strict=True)))) for e in (N.x, N.y)]

    return {"q": q, "qd": qd, "physical": [syms[k] for k in PHYSICAL],
            "M": M, "C": C, "G": G, "B": B, "A_imp": A, "b_imp": b, "qplus": relabel,
            "foot": plain(foot.pos_from(O)), "hip": plain(hip.pos_from(O)),
            "balances": list(bal)}


@functools.lru_cache(maxsize=1)
def derivation() -> dict[str, Any]:
    """:func:`derive`, cached on disk (keyed by this module's and mechanics' source)."""
    from symgait.symbolic.cache import cached, source_key

    key = source_key(["symgait.walkers.fivelink", "symgait.walkers.mechanics"])
    return cached("walkers_fivelink", key, derive)


@functools.lru_cache(maxsize=1)
def open_loop() -> dict[str, Any]:
    """CasADi functions of the open-loop model at :data:`PHYSICAL`.

    ``"M"(q)``, ``"h"(q, qd)`` (``= C + G``), ``"B"()``, ``"impact"(x-) -> x+``,
    ``"foot"(q)``, ``"hip"(q)`` (horizontal, vertical; flat ground).
    """
    import casadi as ca

    from symgait.codegen.casadi_bridge import sympy_to_casadi

    d = derivation()
    q, qd = ca.SX.sym("q", 5), ca.SX.sym("qd", 5)
    table = {s: q[i] for i, s in enumerate(d["q"])}
    table.update({s: qd[i] for i, s in enumerate(d["qd"])})
    num = dict(zip(d["physical"], PHYSICAL.values(), strict=True))

    def tr(exprs: Any) -> Any:
        exprs = [e.xreplace(num) for e in exprs]  # structural: 10x faster than subs
        return ca.vertcat(*sympy_to_casadi(exprs, table))

    M = ca.reshape(tr(list(d["M"].T)), 5, 5)
    h = tr(list(d["C"] + d["G"]))
    B = ca.DM([[float(v) for v in row] for row in d["B"].tolist()]).full()
    A = ca.reshape(tr(list(d["A_imp"].T)), 5, 5)
    b = tr(list(d["b_imp"]))
    balances = ca.Function("fl_balances", [ca.vertcat(q, qd)], [A, b])
    # the 5 x 5 momentum balances solved numerically (QR) in an MX graph, as the swing phase
    X = ca.MX.sym("x", 10)
    Am, bm = balances(X)
    qn = ca.vertcat(X[4], X[3], X[2], X[1], X[0])
    return {
        "M": ca.Function("fl_M", [q], [M]),
        "h": ca.Function("fl_h", [q, qd], [h]),
        "B": B,
        "impact": ca.Function("fl_impact", [X], [ca.vertcat(qn, ca.solve(Am, bm, "qr"))]),
        "foot": ca.Function("fl_foot", [q], [tr(d["foot"])]),
        "hip": ca.Function("fl_hip", [q], [tr(d["hip"])]),
    }


# --------------------------------------------------------------------------- the gait
#: Nominal posture just before heel strike: half step angle of the foot-to-hip lines,
#: half knee bend, torso angle (rad); mid-stride swing-knee half bend.
POSTURE = {"alpha": 0.2, "beta": 0.05, "torso": -0.1, "swing_bend": 0.7}
#: Time constant of the output dynamics (s): PD gains 1/eps^2, 2/eps.
EPS = 0.05
H0 = [[0, 1, 0, 0, 0], [0, 0, 1, 0, 0], [0, 0, 0, 1, 0], [0, 0, 0, 0, 1]]
#: Phase: angle of the stance foot-to-hip line (``l_s = l_t``).
C_PHASE = [0.5, 0.5, 0.0, 0.0, 0.0]
RELABEL = [[0, 0, 0, 0, 1], [0, 0, 0, 1, 0], [0, 0, 1, 0, 0], [0, 1, 0, 0, 0], [1, 0, 0, 0, 0]]
#: Newton guess (state just after heel strike), near the gait of the default design.
GUESS = (0.15, 0.25, -0.1, -0.15, -0.25, -2.93, 0.61, -0.21, -1.10, -1.16)


def q_minus(posture: dict[str, float] | None = None) -> Any:
    """Nominal posture just before heel strike (both feet on flat ground).

    Parameters
    ----------
    posture : dict or None, optional
        ``alpha``, ``beta``, ``torso`` [rad] (None: :data:`POSTURE`).

    Returns
    -------
    numpy.ndarray, shape (5,)
        Segment angles [rad].

    Examples
    --------
    >>> q_minus({"alpha": 0.1, "beta": 0.0, "torso": 0.0}).tolist()
    [-0.1, -0.1, 0.0, 0.1, 0.1]
    """
    import numpy as np

    p = POSTURE if posture is None else posture
    a, b = p["alpha"], p["beta"]
    return np.array([-a - b, -a + b, p["torso"], a + b, a - b])


@functools.lru_cache(maxsize=1)
def design() -> dict[str, Any]:
    """Bezier coefficients (degree 4) of the virtual constraints, impact invariant.

    Column 4 is the pre-impact posture, column 3 its velocity direction
    (stance leg rotating forward at constant knee bend, torso still, swing leg
    swinging forward), column 2 the mid-stride posture (swing knee bent by
    ``swing_bend``); columns 0-1 by :func:`symgait.walkers.hzd.impact_invariant`.
    """
    import numpy as np

    from symgait.walkers.hzd import impact_invariant

    H, c, R = np.array(H0, float), np.array(C_PHASE), np.array(RELABEL, float)
    qm = q_minus()
    a, sb = POSTURE["alpha"], POSTURE["swing_bend"]
    m = 4
    alpha = np.zeros((4, m + 1))
    alpha[:, 4] = H @ qm
    vel = np.array([-2 * a, 0.0, a, a])  # d(th2, th3, th4, th5)/ds before impact: foot descends
    alpha[:, 3] = alpha[:, 4] - vel / m
    alpha[:, 2] = [0.0 + POSTURE["beta"], POSTURE["torso"], sb, -sb]
    ol = open_loop()
    alpha = impact_invariant(alpha, H, c, qm, lambda x: ol["impact"](x), R)
    return {"alpha": alpha, "theta_plus": float(c @ R @ qm), "theta_minus": float(c @ qm)}


@functools.lru_cache(maxsize=4)
def stride_functions(alpha: tuple[tuple[float, ...], ...] | None = None) -> tuple[Any, Any, Any]:
    """``(f, impact, guard)`` CasADi functions of ``(x, p)`` for the stride map.

    ``alpha`` (rows of Bezier coefficients, as a tuple of tuples) replaces the
    hand design's (:func:`design`; same phase range), e.g. an optimised
    design of :mod:`symgait.walkers.gaitopt`.

    ``p = (gamma,)``: the ground slope (descending in ``+x``); gravity is
    vertical, only the guard depends on ``gamma``.  The guard outputs are
    ``(-swing-foot height, 1/2 - s, hip height)``: heel strike when the first
    rises through zero with the phase ``s`` past one half, a fall when the hip
    reaches the ground.

    Parameters
    ----------
    alpha : tuple of tuple of float or None, optional
        Bezier coefficients (None: the hand design).

    Returns
    -------
    f, impact, guard : casadi.Function
        Closed-loop field, impact (with its Jacobian) and guard.
    """
    import casadi as ca
    import numpy as np

    from symgait.walkers.hzd import closed_loop

    ol, d = open_loop(), design()
    a = d["alpha"] if alpha is None else np.array(alpha, dtype=float)
    f = closed_loop(ol["M"], ol["h"], ol["B"], np.array(H0, float), np.array(C_PHASE),
                    a, d["theta_plus"], d["theta_minus"], EPS)
    x, p = ca.MX.sym("x", 10), ca.MX.sym("p", 1)
    xp = ol["impact"](x)
    # the impact with its row-major Jacobian, the guard single-output, as for the passive walkers
    imp = ca.Function("walkers_fivelink_impact", [x, p],
                      [ca.densify(xp), ca.densify(ca.reshape(ca.jacobian(xp, x).T, -1, 1))],
                      ["x", "p"],
                      ["x_plus", "jac_x_plus_x"])
    xg, pg = ca.SX.sym("x", 10), ca.SX.sym("p", 1)
    gam = pg[0]

    def height(r: Any) -> Any:
        return r[1] * ca.cos(gam) + r[0] * ca.sin(gam)

    s = (ca.dot(ca.DM(C_PHASE), xg[:5]) - d["theta_plus"]) / (d["theta_minus"] - d["theta_plus"])
    gv = ca.vertcat(-height(ol["foot"](xg[:5])), 0.5 - s, height(ol["hip"](xg[:5])))
    grd = ca.Function("walkers_fivelink_guard", [xg, pg], [ca.densify(gv)], ["x", "p"],
                      ["guard"])
    return f, imp, grd
