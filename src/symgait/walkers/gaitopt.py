"""Five-link gait design by optimisation: IPOPT on the hybrid zero dynamics (CasADi).

The hand design of :func:`symgait.walkers.fivelink.design` fixes the mid-stride
Bezier column of the virtual constraints by hand.  Here that column (stance
knee, torso, swing thigh and swing shank at mid-stride) is chosen by IPOPT to
minimise the integral of the squared joint torques per step length over the
periodic orbit, the other columns kept (pre-impact posture and velocity, and
the two impact-invariance columns, recomputed from them).

On the zero dynamics surface the posture is ``q(s)``, ``qd = q'(s) s'`` and
the unactuated combination ``B_perp (M qdd + C + G) = 0`` gives, with
``w = s'^2`` (``C`` is quadratic in ``qd``, so ``C(q, q' s') = w C(q, q')``),
a *linear* ordinary differential equation in the phase

``dw/ds = a(s) w + b(s)``, ``a = -2 B_perp (M q'' + C(q, q')) / (B_perp M q')``,
``b = -2 B_perp G / (B_perp M q')``,

integrated by RK4 in ``s`` (``N_S`` steps): ``w(1) = Phi w(0) + Psi``.  The
impact maps ``s'-`` to ``s'+ = delta s'-`` on the invariant surface, so the
periodic orbit has ``w(0) = delta^2 Psi / (1 - delta^2 Phi)`` and the
multiplier of the restricted Poincaré map is ``delta^2 Phi`` (HZD theory:
the dominant multiplier of the full map when the outputs converge fast).
Torques on the orbit: ``u = B^+ (M (q'' w + q' s'') + C w + G)``; time
``dt = ds / s'``.  Everything is a CasADi expression of the decision
variables, so IPOPT gets exact derivatives.

Examples
--------
>>> r = optimise(max_iter=0)  # evaluate the hand design only
>>> round(r["hand"]["multiplier"], 4), round(r["hand"]["speed_plus"], 4)
(0.8604, 2.9048)
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Any

import numpy as np

from symgait.results import Result

#: RK4 steps in the phase ``s`` for the zero dynamics (Simpson's rule for the cost; even).
N_S = 80
#: Constraints: smallest phase rate squared (the stride completes, 1/s^2), swing-foot
#: clearance at mid-stride (m; the foot stays above the envelope ``16 s^2 (1 - s)^2`` times it
#: over the whole swing), the zero dynamics multiplier (stable with margin), |u| (N m).
LIMITS = {"w_min": 0.5, "clearance": 0.03, "multiplier_max": 0.95, "u_max": 150.0}


def _bernstein(alpha: Any, s: Any) -> tuple[Any, Any, Any]:
    """Bezier polynomials and their first two derivatives; ``alpha`` CasADi or NumPy (k x 5)."""
    from math import comb

    m = alpha.shape[1] - 1

    def basis(cols: list[Any], n: int) -> Any:
        out = 0
        for j in range(n + 1):
            out = out + cols[j] * (comb(n, j) * s ** j * (1 - s) ** (n - j))
        return out

    c0 = [alpha[:, j] for j in range(m + 1)]
    c1 = [m * (c0[j + 1] - c0[j]) for j in range(m)]
    c2 = [(m - 1) * (c1[j + 1] - c1[j]) for j in range(m - 1)]
    return basis(c0, m), basis(c1, m - 1), basis(c2, m - 2)


@functools.lru_cache(maxsize=1)
def _model() -> dict[str, Any]:
    import casadi as ca

    from symgait.walkers import fivelink as fl

    ol, d = fl.open_loop(), fl.design()
    H, c = np.array(fl.H0, float), np.array(fl.C_PHASE)
    A_inv = np.linalg.inv(np.vstack([H, c]))
    B = ol["B"]
    Bp = np.linalg.svd(B.T)[2][-1]  # B_perp B = 0
    q, v = ca.SX.sym("q", 5), ca.SX.sym("v", 5)
    h = ol["h"]
    C1 = ca.Function("C1", [q, v], [h(q, v) - h(q, ca.DM.zeros(5))])
    G = ca.Function("G", [q], [h(q, ca.DM.zeros(5))])
    return {"ol": ol, "design": d, "H": H, "c": c, "A_inv": A_inv, "B": B, "Bp": Bp,
            "C1": C1, "G": G, "dth": d["theta_minus"] - d["theta_plus"]}


def _alpha(mid: Any) -> Any:
    """Bezier coefficients with mid-stride column ``mid``; columns 0-1 by impact invariance."""
    import casadi as ca

    mdl = _model()
    a0 = mdl["design"]["alpha"]
    return ca.horzcat(ca.DM(a0[:, :2]), mid, ca.DM(a0[:, 3:]))


def orbit(mid: Any) -> dict[str, Any]:
    """Zero-dynamics orbit quantities as CasADi expressions of the mid-stride column ``mid``.

    Parameters
    ----------
    mid : casadi.MX or array_like, the 4 mid-stride Bezier coefficients of th2..th5

    Returns
    -------
    dict of str to casadi.MX
        ``multiplier``, ``w0``, ``w``, ``cost``, ``u_max2``, ``clearance``, ``margin``,
        ``period``, ``speed_plus``: see :func:`evaluate` (``w``, ``margin`` on the grid)."""
    import casadi as ca

    mdl = _model()
    ol, A_inv, Bp, B = mdl["ol"], mdl["A_inv"], mdl["Bp"], mdl["B"]
    tp, dth = mdl["design"]["theta_plus"], mdl["dth"]
    alpha = _alpha(mid)

    def posture(s: Any) -> tuple[Any, Any, Any]:
        hd, h1, h2 = _bernstein(alpha, s)
        q = ca.mtimes(ca.DM(A_inv), ca.vertcat(hd, tp + dth * s))
        q1 = ca.mtimes(ca.DM(A_inv), ca.vertcat(h1, dth))
        q2 = ca.mtimes(ca.DM(A_inv), ca.vertcat(h2, 0))
        return q, q1, q2

    def ab(s: Any) -> tuple[Any, Any]:
        q, q1, q2 = posture(s)
        M = ol["M"](q)
        den = ca.dot(ca.DM(Bp), ca.mtimes(M, q1))
        a = -2 * ca.dot(ca.DM(Bp), ca.mtimes(M, q2) + mdl["C1"](q, q1)) / den
        b = -2 * ca.dot(ca.DM(Bp), mdl["G"](q)) / den
        return a, b

    # w(s) = Phi(s) w0 + Psi(s): RK4 on the pair (Phi, Psi) of the linear ODE
    ds = 1.0 / N_S
    Phi, Psi = 1, 0
    phis, psis = [Phi], [Psi]
    for k in range(N_S):
        s0 = k * ds
        a1, b1 = ab(s0)
        a2, b2 = ab(s0 + ds / 2)
        a4, b4 = ab(s0 + ds)
        kP = [a1 * Phi, a2 * (Phi + ds / 2 * a1 * Phi)]
        kP.append(a2 * (Phi + ds / 2 * kP[1]))
        kP.append(a4 * (Phi + ds * kP[2]))
        kS = [a1 * Psi + b1, a2 * (Psi + ds / 2 * (a1 * Psi + b1)) + b2]
        kS.append(a2 * (Psi + ds / 2 * kS[1]) + b2)
        kS.append(a4 * (Psi + ds * kS[2]) + b4)
        Phi = Phi + ds / 6 * (kP[0] + 2 * kP[1] + 2 * kP[2] + kP[3])
        Psi = Psi + ds / 6 * (kS[0] + 2 * kS[1] + 2 * kS[2] + kS[3])
        phis.append(Phi)
        psis.append(Psi)
    # impact on the surface: s'+ = delta s'- (linear in the velocity)
    q_m, q1_m, _ = posture(1.0)
    xp = ol["impact"](ca.vertcat(q_m, q1_m))
    delta = ca.dot(ca.DM(mdl["c"]), xp[5:]) / dth
    w0 = delta ** 2 * Psi / (1 - delta ** 2 * Phi)
    w = [phis[k] * w0 + psis[k] for k in range(N_S + 1)]
    cost, period, u2, margin = 0, 0, [], []
    Bpinv = np.linalg.pinv(B)
    for k in range(N_S + 1):
        s = k * ds
        q, q1, q2 = posture(s)
        if 0 < k < N_S:  # swing-foot height above the envelope 16 s^2 (1 - s)^2 clearance
            margin.append(ol["foot"](q)[1] - LIMITS["clearance"] * 16 * (s * (1 - s)) ** 2)
        a, b = ab(s)
        sdd = (a * w[k] + b) / 2
        tau = ca.mtimes(ol["M"](q), q2 * w[k] + q1 * sdd) + mdl["C1"](q, q1) * w[k] + mdl["G"](q)
        u = ca.mtimes(ca.DM(Bpinv), tau)
        wt = (1.0 if k in (0, N_S) else 4.0 if k % 2 else 2.0) / 3  # Simpson in s, dt = ds/s'
        cost = cost + wt * ca.sumsqr(u) * ds / ca.sqrt(w[k])
        period = period + wt * ds / ca.sqrt(w[k])
        u2.append(ca.mmax(u ** 2))
    step = ol["foot"](q_m)[0]  # step length: swing foot ahead of the stance foot at impact
    q_half, _, _ = posture(0.5)
    return {"multiplier": delta ** 2 * Phi, "w0": w0, "w": ca.vertcat(*w),
            "cost": cost / step, "u_max2": ca.mmax(ca.vertcat(*u2)),
            "clearance": ol["foot"](q_half)[1], "margin": ca.vertcat(*margin),
            "period": period, "speed_plus": ca.sqrt(w0)}


#: Scalar outputs of :func:`orbit`, in the order of :func:`_orbit_function`.
_SCALARS = ("multiplier", "w0", "cost", "u_max2", "clearance", "period", "speed_plus")


@functools.lru_cache(maxsize=1)
def _orbit_function() -> tuple[tuple[str, ...], Any]:
    """``(keys, f)``: one CasADi function of the mid-stride column, built once per process;
    outputs the scalars ``keys`` of :func:`orbit`, then ``w`` and ``margin``."""
    import casadi as ca

    m = ca.MX.sym("mid", 4)
    o = orbit(m)
    return _SCALARS, ca.Function("orbit", [m], [o[k] for k in _SCALARS] + [o["w"], o["margin"]])


def evaluate(mid: np.ndarray) -> dict[str, float]:
    """Zero-dynamics orbit values of the design with mid-stride column ``mid`` (numbers).

    Parameters
    ----------
    mid : array_like
        The 4 mid-stride Bezier coefficients of th2..th5 [rad].

    Returns
    -------
    dict of str to float
        ``multiplier`` (``delta^2 Phi``, the zero dynamics' multiplier), ``w0``
        (``s'+^2``), ``cost`` (integral of ``|u|^2`` dt per step length,
        (N m)^2 s/m), ``u_max`` (largest torque on the ``s`` grid, N m),
        ``clearance`` (swing-foot height at ``s = 1/2``, m), ``period`` (s),
        ``speed_plus`` (``s'+``), ``w_min`` (smallest ``s'^2``; <= 0: no orbit)
        and ``margin_min`` (smallest height above the clearance envelope at the
        interior grid points, m; < 0: the foot dips below it).

    Examples
    --------
    >>> v = evaluate([0.05, -0.1, 0.7, -0.7])  # the hand design
    >>> round(v["period"], 4), round(v["u_max"], 1)
    (0.3554, 114.9)
    """
    keys, f = _orbit_function()
    vals = f(np.asarray(mid, float))
    out = {k: float(v) for k, v in zip(keys, vals[:len(keys)], strict=True)}
    out["w_min"] = float(np.min(np.asarray(vals[-2])))
    out["margin_min"] = float(np.min(np.asarray(vals[-1])))
    out["u_max"] = float(np.sqrt(out.pop("u_max2")))
    return out


@dataclass(frozen=True)
class DesignResult(Result):
    """An IPOPT design of the five-link biped's mid-stride virtual constraint.

    Attributes
    ----------
    hand, optimal : dict
        Orbit values of the hand and the optimised design (``cost``,
        ``multiplier``, ``period``, ``speed_plus``, ``clearance``, ``u_max``,
        ``w_min``, ``margin_min``).
    mid_hand, mid : ndarray
        The mid-stride Bezier columns (th2..th5).
    status : str
        IPOPT's return status.

    Examples
    --------
    >>> r = optimise(max_iter=0)
    >>> r.status, r["mid"].shape
    ('none', (4,))
    """

    hand: dict[str, float]
    optimal: dict[str, float]
    mid_hand: np.ndarray
    mid: np.ndarray
    status: str


def optimise(max_iter: int = 200, limits: dict[str, float] | None = None,
             period: float | None = None) -> DesignResult:
    """IPOPT on the mid-stride Bezier column; the hand design as the start.

    Parameters
    ----------
    max_iter : int
        IPOPT iteration limit (0: evaluate the hand design only).
    limits : dict, optional
        Overrides of :data:`LIMITS`.
    period : float, optional
        Stride time to keep (s); default the hand design's, so that step
        length and speed are those of the hand design.  ``0``: free.

    Returns
    -------
    DesignResult
        ``hand`` and ``optimal`` (orbit values: ``cost``, ``multiplier``,
        ``period``, ``speed_plus``, ``clearance``, ``u_max``, ``w_min``),
        ``mid_hand``, ``mid`` (the columns), ``status`` (IPOPT's return status).

    Examples
    --------
    >>> r = optimise(max_iter=0)   # the hand design evaluated, no iterations
    >>> round(r.hand["multiplier"], 6)
    0.860359
    """
    import copy

    from symgait.errors import require_int

    max_iter = require_int("max_iter", max_iter, 0, 10_000)

    key = None if limits is None else tuple(sorted(limits.items()))
    return DesignResult(**copy.deepcopy(_optimise(max_iter, key, period)))


@functools.lru_cache(maxsize=8)
def _optimise(max_iter: int, limits_key: tuple | None, period: float | None) -> dict[str, Any]:
    """:func:`optimise`, once per process for each argument set and cached on disk, keyed by
    the source of the modules that produce it (the check and the report ask for the same
    design, in different processes of ``symgait reproduce``)."""
    import hashlib

    import casadi as ca

    from symgait.symbolic.cache import cached, source_key

    tag = hashlib.sha256(repr((max_iter, limits_key, period)).encode()).hexdigest()[:12]
    key = source_key(["symgait.walkers.gaitopt", "symgait.walkers.fivelink",
                      "symgait.walkers.hzd", "symgait.walkers.mechanics"], ca.__version__)
    return cached(f"walkers_ipopt_{tag}", key, lambda: _solve(max_iter, limits_key, period))


def _solve(max_iter: int, limits_key: tuple | None, period: float | None) -> dict[str, Any]:
    import casadi as ca

    limits = dict(limits_key) if limits_key is not None else None
    lim = {**LIMITS, **(limits or {})}
    mid0 = np.asarray(_model()["design"]["alpha"][:, 2], float)
    hand = evaluate(mid0)
    if max_iter == 0:
        return {"hand": hand, "optimal": hand, "mid_hand": mid0, "mid": mid0, "status": "none"}
    keys, f = _orbit_function()
    m = ca.MX.sym("mid", 4)
    outs = f(m)
    o = dict(zip(keys, outs, strict=False))
    o["w"], o["margin"] = outs[-2], outs[-1]
    T = hand["period"] if period is None else float(period)
    g = ca.vertcat(o["w"], o["margin"], o["multiplier"], o["u_max2"], o["w0"], o["period"])
    n_w, n_c = o["w"].shape[0], o["margin"].shape[0]
    lbg = ([lim["w_min"]] * n_w + [0.0] * n_c
           + [-lim["multiplier_max"], 0.0, lim["w_min"], T if T > 0 else 0.0])
    ubg = ([ca.inf] * n_w + [ca.inf] * n_c
           + [lim["multiplier_max"], lim["u_max"] ** 2, ca.inf, T if T > 0 else ca.inf])
    solver = ca.nlpsol("gait", "ipopt", {"x": m, "f": o["cost"], "g": g},
                       {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
                        "ipopt.max_iter": int(max_iter), "ipopt.tol": 1e-10})
    sol = solver(x0=mid0, lbx=mid0 - 1.5, ubx=mid0 + 1.5, lbg=lbg, ubg=ubg)
    mid = np.asarray(sol["x"]).ravel()
    return {"hand": hand, "optimal": evaluate(mid), "mid_hand": mid0, "mid": mid,
            "status": solver.stats()["return_status"]}


def full_order_gait(mid: np.ndarray) -> tuple[Any, dict[str, float]]:
    """The full 10-state gait under the design with mid-stride column ``mid``.

    Newton on the stride map of the closed loop with that design, started at
    the zero dynamics' prediction ``q+ = R q-``, ``qd+ = q'(0) s'+``.

    Parameters
    ----------
    mid : numpy.ndarray
        The 4 mid-stride Bezier coefficients of th2..th5 [rad].

    Returns
    -------
    gait : Gait
        The full-order :class:`~symgait.walkers.poincare.Gait`.
    compare : dict
        ``"predicted"``: the :func:`evaluate` values; ``"full"``: the same
        measured on the full-order stride (``cost``, ``u_max`` from the
        simulated torques, trapezoid in time; ``period``, ``multiplier`` (largest
        modulus); ``clearance``, the swing-foot height where the phase passes 1/2).

    Raises
    ------
    GaitFailure
        If Newton's method finds no gait.
    """
    import casadi as ca

    from symgait.walkers import fivelink as fl
    from symgait.walkers.fixedpoint import newton
    from symgait.walkers.stridemap import StrideMap, parameter_vector

    mdl = _model()
    alpha = np.asarray(ca.DM(_alpha(ca.DM(np.asarray(mid, float)))))
    pred = evaluate(mid)
    _, h1, _ = _bernstein(alpha, 0.0)
    q1 = mdl["A_inv"] @ np.concatenate([np.ravel(h1), [mdl["dth"]]])
    q_plus = np.array(fl.RELABEL, float) @ fl.q_minus()
    x0 = np.concatenate([q_plus, q1 * pred["speed_plus"]])
    sm = StrideMap("fivelink", functions=fl.stride_functions(tuple(map(tuple, alpha))))
    p = parameter_vector(sm.info, None)
    gait = newton(sm, x0, p, 1e-11, 40, x0)
    t, xs = sm.trajectory(gait.fixed_point, p, gait.period, n=800)
    u = np.array([np.asarray(sm.casadi["dynamics"](x, p)[1]).ravel() for x in xs])
    u2 = np.sum(u ** 2, axis=1)
    step = float(np.asarray(mdl["ol"]["foot"](fl.q_minus()))[0, 0])
    gd = np.array([np.asarray(sm.casadi["guard"](x, p)).ravel() for x in xs])
    k = int(np.argmax(gd[:, 1] < 0))  # first sample past mid-stride (s > 1/2)
    frac = gd[k - 1, 1] / (gd[k - 1, 1] - gd[k, 1])
    full = {"cost": float(np.sum((u2[1:] + u2[:-1]) / 2 * np.diff(t)) / step),
            "u_max": float(np.abs(u).max()), "period": float(gait.period),
            "multiplier": float(abs(gait.multipliers[0])),
            "clearance": float(-(gd[k - 1, 0] + frac * (gd[k, 0] - gd[k - 1, 0])))}
    return gait, {"predicted": pred, "full": full}
