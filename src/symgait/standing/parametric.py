"""The parametric study of section 3.5.2, measured with the numeric referee, and its claims.

For every member of the three families of Figs 3.2-3.7 (friction ``mu``, foot length
``L_f/H``, centre-of-mass height ``r/H``) the controllable set in the thesis's window
``-theta* < theta < theta*`` is measured on a midpoint grid that covers it entirely
(``|thetadot| <= sqrt((m + m_f) g / (m r))``, the largest velocity at which the
friction interval is non-empty, (3.6)): the area of each region of Table 3.4
(rad^2/s), the mean and spread of the torque range in each region, the binding pairs
and the bounds at the upright state.  Everything comes from
:func:`symgait.standing.referees.feasible_interval` (the Newton-Euler mechanics, never the
closed forms); the grid checks show that the closed forms give the same regions.

:func:`evaluate_claims` turns the measurements into a verdict for each quoted claim of
:data:`symgait.standing.printed.CLAIMS`.  Words are read with one fixed rule:
"significantly" means a relative change of more than :data:`SIGNIFICANT` (25 %) across
the family, "marginally", "little" and "not sensitive" a change of less than that.
Areas of the ``mu`` family are compared as fractions of the window
``2 theta* x 2 thetadot_cr1(0)``, because the window itself shrinks with ``mu`` (the
figures show each member in its own window); the other families keep ``theta*`` fixed
and are compared in absolute area.

Examples
--------
>>> from symgait.standing.params import StandingParams
>>> s = member_stats("mu", 0.5, StandingParams.table33(), n=60)
>>> s.outside_pairs, round(s.area[2] / s.controllable_area, 1)
(0, 0.8)
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np

from symgait.standing.params import StandingParams
from symgait.standing.printed import CLAIMS, TABLE_3_4

#: Relative change that separates "significant" from "marginal" (see the module docstring).
SIGNIFICANT = 0.25
#: Claims this study finds false; each is an erratum of :mod:`symgait.standing.errata`,
#: and the registered check asserts the finding (it fails if a claim's verdict changes).
CONTRADICTED = frozenset({"Lf.cop_bounds", "r.marginal", "r.upright_region",
                          "r.upright_bounds"})
#: The thesis's "region around the upright position within +-20 deg".
UPRIGHT_DEG = 20.0
FRICTION = ("slip_posterior", "slip_anterior")
COP = ("cop_heel", "cop_toe")


@dataclass(frozen=True)
class MemberStats:
    """Referee measurements of one family member on an ``n`` x ``n`` midpoint grid.

    Attributes
    ----------
    family, value : str, float
        Family key (``mu``, ``L_f``, ``r``) and value (``mu``, ``L_f/H`` or ``r/H``).
    theta_star, v_max : float
        Window half-widths [rad, rad/s].
    area : dict
        Area [rad^2/s] of region 0 (uncontrollable) and 1-3 (Table 3.4); 4 is any other pair.
    upright_area : dict
        The same within ``|theta| <= 20 deg``.
    mean_width, cv_width : dict
        Mean torque range [N m] and its coefficient of variation in regions 1-3.
    upright_width : dict
        Mean torque range in regions 1-3 within ``|theta| <= 20 deg``.
    max_width : float
        Largest torque range over the controllable cells [N m].
    outside_pairs : int
        Controllable cells whose binding pair is not one of Table 3.4.
    tau_heel_rest, tau_toe_rest : float
        The COP bounds at the upright state at rest [N m].
    cr_friction_fraction : float
        Fraction of the controllable area in columns where the friction critical velocity
        is below the COP one.
    sensitivity : dict
        ``"upper1"``, ``"lower2"``, ...: mean of ``|d tau/d theta| theta* + |d tau/d
        thetadot| v_max`` of that bound over the region's inner cells [N m], how much the
        bound changes across the window.
    """

    family: str
    value: float
    params: StandingParams = field(repr=False)
    n: int
    theta_star: float
    v_max: float
    area: dict[int, float]
    upright_area: dict[int, float]
    mean_width: dict[int, float]
    cv_width: dict[int, float]
    upright_width: dict[int, float]
    max_width: float
    outside_pairs: int
    tau_heel_rest: float
    tau_toe_rest: float
    cr_friction_fraction: float
    sensitivity: dict[str, float]

    @property
    def controllable_area(self) -> float:
        """Area of regions 1-4 [rad^2/s]."""
        return sum(v for k, v in self.area.items() if k > 0)

    @property
    def window_area(self) -> float:
        """Area of the window ``2 theta* x 2 v_max``."""
        return 4.0 * self.theta_star * self.v_max


def _labels(lo_name: np.ndarray, up_name: np.ndarray, feasible: np.ndarray) -> np.ndarray:
    lab = np.full(feasible.shape, 4)
    for k, (lo, up) in TABLE_3_4.items():
        lab[(lo_name == lo) & (up_name == up)] = k
    lab[~feasible] = 0
    return lab


def _region_means(values: np.ndarray, lab: np.ndarray, mask: np.ndarray) -> dict[int, float]:
    return {k: float(np.mean(values[mask & (lab == k)])) if np.any(mask & (lab == k))
            else float("nan") for k in (1, 2, 3)}


def member_stats(family: str, value: float, params: StandingParams, n: int = 240
                 ) -> MemberStats:
    """Measure one member (see :class:`MemberStats`).

    Parameters
    ----------
    family : {"mu", "L_f", "r"}
        The family the member belongs to (stored in the result).
    value : float
        The member's value of the varied quantity (``mu``, ``L_f/H`` or ``r/H``).
    params : StandingParams
        The member's parameters.
    n : int, optional
        Midpoints per axis of the window ``|theta| < theta*``,
        ``|thetadot| < v_max`` (default 240).

    Returns
    -------
    MemberStats
        Region areas, widths, critical velocities and sensitivities measured
        with the numeric referees (no generated code).

    Examples
    --------
    >>> from symgait.standing.params import StandingParams
    >>> p = StandingParams.table33()
    >>> s = member_stats("mu", p.mu, p, n=20)
    >>> s.n, sorted(s.area) == [0, 1, 2, 3, 4]
    (20, True)
    """
    from symgait.standing.referees import constraint_lines, critical_velocity, feasible_interval

    p = params
    ts = p.theta_star
    v_max = float(np.sqrt((p.m + p.m_f) * p.g / (p.m * p.r)))
    th = -ts + (np.arange(n) + 0.5) * (2 * ts / n)
    td = -v_max + (np.arange(n) + 0.5) * (2 * v_max / n)
    T, TD = (g.ravel() for g in np.meshgrid(th, td))
    lo, up, feas, bl, bu = feasible_interval(T, TD, p, binding=True)
    lab = _labels(bl, bu, feas)
    cell = (2 * ts / n) * (2 * v_max / n)
    up_mask = np.abs(T) <= np.radians(UPRIGHT_DEG)
    width = np.where(feas, up - lo, np.nan)
    ctrl = lab > 0
    cv = {}
    for k in (1, 2, 3):
        w = width[lab == k]
        cv[k] = float(np.std(w) / np.mean(w)) if w.size > 1 else float("nan")
    A0, B0 = constraint_lines(0.0, 0.0, p)
    heel_rest, toe_rest = (float(-B0[i] / A0[i]) for i in (3, 4))
    cr_f = critical_velocity(th, p, FRICTION)
    cr_c = critical_velocity(th, p, COP)
    col_area = (lab > 0).reshape(n, n).sum(axis=0)
    frac = float(np.sum(col_area[cr_f < cr_c]) / max(1, col_area.sum()))
    sens = {}
    lab2 = lab.reshape(n, n)
    inner = np.zeros_like(lab2, dtype=bool)
    core = lab2[1:-1, 1:-1]
    inner[1:-1, 1:-1] = ((core == lab2[2:, 1:-1]) & (core == lab2[:-2, 1:-1])
                         & (core == lab2[1:-1, 2:]) & (core == lab2[1:-1, :-2]))
    for side, vals in (("upper", up), ("lower", lo)):
        with np.errstate(invalid="ignore"):
            g_td, g_th = np.gradient(vals.reshape(n, n), td, th)
        change = np.abs(g_th) * ts + np.abs(g_td) * v_max
        for k in (1, 2, 3):
            m = inner & (lab2 == k)
            sens[f"{side}{k}"] = float(np.mean(change[m])) if m.any() else float("nan")
    return MemberStats(
        family=family, value=float(value), params=p, n=n, theta_star=ts, v_max=v_max,
        area={k: float(np.sum(lab == k) * cell) for k in range(5)},
        upright_area={k: float(np.sum(up_mask & (lab == k)) * cell) for k in range(5)},
        mean_width=_region_means(width, lab, np.ones_like(ctrl)),
        cv_width=cv,
        upright_width=_region_means(width, lab, up_mask),
        max_width=float(np.max(width[ctrl], initial=0.0)),
        outside_pairs=int(np.sum(lab == 4)),
        tau_heel_rest=heel_rest, tau_toe_rest=toe_rest,
        cr_friction_fraction=frac, sensitivity=sens,
    )


@functools.cache
def family_study(n: int = 240) -> dict[str, tuple[MemberStats, ...]]:
    """Every member of the dense families of section 3.5.2 (memoised per process).

    Parameters
    ----------
    n : int, optional
        Grid points per axis for every member (default 240).

    Returns
    -------
    dict of str to tuple of MemberStats
        The ``mu``, ``L_f`` and ``r`` families, five members each, in order of
        the varied value.

    Examples
    --------
    >>> study = family_study(20)
    >>> sorted(study), len(study["mu"])
    (['L_f', 'mu', 'r'], 5)
    """
    from symgait.standing.regions import parameter_families

    return {fam: tuple(member_stats(fam, v, p, n) for v, p in members)
            for fam, members in parameter_families(dense=True).items()}


@dataclass(frozen=True)
class ClaimResult:
    """The verdict on one quoted claim.

    Attributes
    ----------
    label : str
        Key of :data:`symgait.standing.printed.CLAIMS`.
    section, figure, quote : str
        Where the thesis says it, and what it says.
    holds : bool
        Whether the measurements bear the claim out.
    reading : str
        How the words were turned into a test.
    detail : str
        The numbers behind the verdict.
    """

    label: str
    section: str
    figure: str
    quote: str
    holds: bool
    reading: str
    detail: str


def _rel(first: float, last: float) -> float:
    return (last - first) / abs(first)


def _mono(xs: list[float], increasing: bool) -> bool:
    d = np.diff(np.asarray(xs, dtype=float))
    return bool(np.all(d > 0) if increasing else np.all(d < 0))


def _fmt(xs: list[float], nd: int = 3) -> str:
    return ", ".join(f"{x:.{nd}g}" for x in xs)


def _spread(xs: list[float]) -> float:
    a = np.asarray(xs, dtype=float)
    return float((a.max() - a.min()) / np.abs(a).min())


def _friction_cr1(members: tuple[MemberStats, ...], thetas: np.ndarray) -> float:
    from symgait.standing.referees import critical_velocity

    v = np.array([critical_velocity(thetas, m.params, FRICTION) for m in members])
    return float(np.max((v.max(axis=0) - v.min(axis=0)) / v.min(axis=0)))


def _claims_mu(ms: tuple[MemberStats, ...]) -> dict[str, tuple[bool, str, str]]:
    from symgait.standing.referees import feasible_interval

    vals = [m.value for m in ms]
    out = {}
    spread = _friction_cr1(ms, np.array([-0.6, -0.3, 0.0, 0.3, 0.6]))
    out["mu.cr1"] = (spread < 1e-9, "friction critical velocity (bisection on the referee) at "
                     "theta = -0.6..0.6 rad for each mu: relative spread",
                     f"mu = {_fmt(vals)}: spread {spread:.1e}")
    outside = [m.outside_pairs for m in ms]
    out["mu.regions"] = (sum(outside) == 0, "controllable cells whose binding pair is not one "
                         "of Table 3.4", f"mu = {_fmt(vals)}: {outside}")
    fc = [m.controllable_area / m.window_area for m in ms]
    f2 = [m.area[2] / m.window_area for m in ms]
    fu = [m.area[0] / m.window_area for m in ms]
    ok = (_mono(fc, True) and _mono(f2, True) and _mono(fu, False)
          and _rel(f2[0], f2[-1]) > SIGNIFICANT and -_rel(fu[0], fu[-1]) > SIGNIFICANT)
    out["mu.enlarge"] = (ok, "fractions of the window 2 theta* x 2 thetadot_cr1(0): "
                         "controllable and region 2 increase, uncontrollable decreases, by "
                         f"more than {SIGNIFICANT:.0%}",
                         f"mu = {_fmt(vals)}: controllable {_fmt(fc)}; region 2 {_fmt(f2)}; "
                         f"uncontrollable {_fmt(fu)} (absolute controllable area "
                         f"{_fmt([m.controllable_area for m in ms])} rad^2/s: the window "
                         "shrinks as theta* = atan(1/mu) falls)")
    low = ms[0]
    share = (low.area[1] + low.area[3]) / low.controllable_area
    out["mu.low_friction"] = (share > 0.5, f"at mu = {low.value:g} regions 1 and 3 hold more "
                              "than half the controllable area",
                              f"share of regions 1 + 3: {share:.3f}")
    # region 2 bounds at common states (the smallest window) for every mu
    small = min(ms, key=lambda m: m.theta_star)
    th = np.linspace(-0.95, 0.95, 81) * small.theta_star
    td = np.linspace(-0.95, 0.95, 81) * small.v_max
    T, TD = (g.ravel() for g in np.meshgrid(th, td))
    res = [feasible_interval(T, TD, m.params, binding=True) for m in ms]
    in2 = np.all([(r[3] == "cop_toe") & (r[4] == "cop_heel") for r in res], axis=0)
    dev = max(float(np.max(np.abs(r[i][in2] - res[0][i][in2]))) for r in res for i in (0, 1))
    scale = float(np.max(np.abs(res[0][1][in2])))
    out["mu.region2_bounds"] = (dev <= 1e-9 * scale, "bounds at states in region 2 for every "
                                "mu: largest difference", f"{int(in2.sum())} common states: "
                                f"{dev:.1e} N m (scale {scale:.0f} N m)")
    ok = True
    parts = []
    for m in ms:
        cop = max(m.sensitivity["upper2"], m.sensitivity["lower2"])
        fric = [m.sensitivity[k] for k in ("upper1", "lower3") if np.isfinite(m.sensitivity[k])]
        ranges = [m.mean_width[k] for k in (1, 3) if np.isfinite(m.mean_width[k])]
        # a member whose regions 1 and 3 are too thin to have inner cells says nothing
        ok &= (min(fric, default=np.inf) > (1 + SIGNIFICANT) * cop
               and max(ranges, default=-np.inf) < (1 - SIGNIFICANT) * m.mean_width[2])
        parts.append(f"mu {m.value:g}: change across the window, COP bounds (region 2) "
                     f"{m.sensitivity['upper2']:.0f}/{m.sensitivity['lower2']:.0f}, friction "
                     f"bound of region 1/3 {m.sensitivity['upper1']:.0f}/"
                     f"{m.sensitivity['lower3']:.0f} N m; mean range {m.mean_width[1]:.0f}/"
                     f"{m.mean_width[2]:.0f}/{m.mean_width[3]:.0f} N m")
    out["mu.cop_range"] = (ok, "the friction bound of regions 1 (upper) and 3 (lower) changes "
                           "more than 25 % more across the window (mean |grad tau| scaled by "
                           "the window) than the COP bounds of region 2, and the mean torque "
                           "range of regions 1 and 3 is more than 25 % below region 2's",
                           "; ".join(parts))
    fr = [m.cr_friction_fraction for m in ms]
    out["mu.cr_friction"] = (min(fr) > 0.5, "share of the controllable area in angles where "
                             "the friction critical velocity is the smaller", f"mu = "
                             f"{_fmt(vals)}: {_fmt(fr)}")
    return out


def _claims_lf(ms: tuple[MemberStats, ...]) -> dict[str, tuple[bool, str, str]]:
    from symgait.standing.referees import constraint_lines

    vals = [m.value for m in ms]
    out = {}
    spread = _friction_cr1(ms, np.array([-0.6, -0.3, 0.0, 0.3, 0.6]))
    fr = [m.cr_friction_fraction for m in ms]
    out["Lf.cr1"] = (spread < 1e-9 and min(fr) > 0.5, "friction critical velocity independent "
                     "of L_f (relative spread) and the smaller one over most of the "
                     "controllable area", f"spread {spread:.1e}; friction share {_fmt(fr)}")
    outside = [m.outside_pairs for m in ms]
    out["Lf.regions"] = (sum(outside) == 0, "controllable cells whose binding pair is not one "
                         "of Table 3.4", f"L_f/H = {_fmt(vals)}: {outside}")
    ca = [m.controllable_area for m in ms]
    out["Lf.enlarge"] = (_mono(ca, True) and _rel(ca[0], ca[-1]) < SIGNIFICANT,
                         f"controllable area increases, by less than {SIGNIFICANT:.0%}",
                         f"L_f/H = {_fmt(vals)}: {_fmt(ca)} rad^2/s "
                         f"({_rel(ca[0], ca[-1]):+.1%})")
    a1, a2, a3 = ([m.area[k] for m in ms] for k in (1, 2, 3))
    ok = (_mono(a2, False) and _mono(a1, True) and _mono(a3, True)
          and min(_rel(a1[0], a1[-1]), _rel(a3[0], a3[-1])) > SIGNIFICANT)
    out["Lf.region_shift"] = (ok, "region 2 area decreases; regions 1 and 3 increase by more "
                              f"than {SIGNIFICANT:.0%}", f"region 1 {_fmt(a1)}; region 2 "
                              f"{_fmt(a2)}; region 3 {_fmt(a3)} rad^2/s")
    toe = [m.tau_toe_rest for m in ms]
    heel = [m.tau_heel_rest for m in ms]
    out["Lf.toe_bound"] = (max(toe) < 0 and _mono(toe, False), "tau_cop_toe at the upright "
                           "state is negative and decreases", f"{_fmt(toe)} N m")
    ok = (_mono(heel, True) and _rel(heel[0], heel[-1]) < SIGNIFICANT and _mono(toe, False)
          and -_rel(-toe[0], -toe[-1]) < -SIGNIFICANT)
    out["Lf.cop_bounds"] = (ok, f"at the upright state tau_cop_heel rises by less than "
                            f"{SIGNIFICANT:.0%}, tau_cop_toe falls by more",
                            f"L_f/H = {_fmt(vals)}: tau_cop_heel {_fmt(heel)} N m "
                            f"({_rel(heel[0], heel[-1]):+.0%}; from the Table 3.3 member "
                            f"{_rel(heel[2], heel[-1]):+.0%}); tau_cop_toe {_fmt(toe)} N m "
                            f"({_rel(toe[0], toe[-1]):+.0%}); change in N m: heel "
                            f"{heel[-1] - heel[0]:+.0f}, toe {toe[-1] - toe[0]:+.0f}")
    w2 = [m.mean_width[2] for m in ms]
    out["Lf.region2_range"] = (_mono(w2, True) and _rel(w2[0], w2[-1]) > SIGNIFICANT,
                               "mean torque range in region 2 increases by more than "
                               f"{SIGNIFICANT:.0%}", f"{_fmt(w2)} N m")
    T, TD = (g.ravel() for g in np.meshgrid(np.linspace(-1.0, 1.0, 41),
                                              np.linspace(-2.0, 2.0, 41)))
    roots = []
    for m in ms:
        A, B = constraint_lines(T, TD, m.params)
        roots.append(-B[:, 1:3] / A[:, 1:3])
    dev = float(np.max(np.abs(np.array(roots) - roots[0])))
    out["Lf.friction_bounds"] = (dev < 1e-9, "tau_slip_posterior and tau_slip_anterior of the "
                                 "referee at the same 1681 states for every L_f: largest "
                                 "difference", f"{dev:.1e} N m")
    ref = next(m for m in ms if abs(m.value - 0.152) < 1e-9)
    z0, z1 = ms[0], ms[1]
    slope = (z1.max_width - z0.max_width) / (z1.value - z0.value)
    at_zero = z0.max_width - slope * z0.value
    ok = z0.controllable_area > 0.5 * ref.controllable_area and abs(at_zero) < 0.05 * z1.max_width
    out["Lf.zero_foot"] = (ok, "at the shortest foot the controllable area is more than half "
                           "that of Table 3.3, and the largest torque range extrapolates "
                           "linearly to 0 at L_f = 0",
                           f"L_f/H = {z0.value:g}: area {z0.controllable_area:.2f} vs "
                           f"{ref.controllable_area:.2f} rad^2/s; largest range "
                           f"{z0.max_width:.1f} N m (L_f/H = {z1.value:g}: {z1.max_width:.1f}; "
                           f"linear extrapolation to 0: {at_zero:.2f} N m)")
    return out


def _claims_r(ms: tuple[MemberStats, ...]) -> dict[str, tuple[bool, str, str]]:
    vals = [m.value for m in ms]
    out = {}
    ca = [m.controllable_area for m in ms]
    vm = [m.v_max for m in ms]
    ok = (_mono(ca, False) and _mono(vm, False) and -_rel(ca[0], ca[-1]) > SIGNIFICANT
          and -_rel(vm[0], vm[-1]) > SIGNIFICANT)
    out["r.decrease"] = (ok, "thetadot_cr1(0) and the controllable area decrease, each by more "
                         f"than {SIGNIFICANT:.0%}", f"r/H = {_fmt(vals)}: thetadot_cr1(0) "
                         f"{_fmt(vm)} rad/s; area {_fmt(ca)} rad^2/s")
    by = {round(m.value, 3): m for m in ms}
    b, b2, c = by[0.5], by[0.575], by[0.958]
    d1 = -_rel(b.controllable_area, c.controllable_area)
    d2 = -_rel(b2.controllable_area, c.controllable_area)
    out["r.marginal"] = (max(d1, d2) < SIGNIFICANT, "panels b and c taken as r/H = 0.5 (or "
                         "Table 3.3's 0.575) and 0.958 (the figures are not in the text): the "
                         f"controllable area falls by less than {SIGNIFICANT:.0%}",
                         f"area {b.controllable_area:.2f} (0.5), {b2.controllable_area:.2f} "
                         f"(0.575), {c.controllable_area:.2f} (0.958) rad^2/s: {-d1:+.0%}, "
                         f"{-d2:+.0%}; thetadot_cr1(0) {b.v_max:.2f} -> {c.v_max:.2f} rad/s")
    outside = [m.outside_pairs for m in ms]
    out["r.regions"] = (sum(outside) == 0, "controllable cells whose binding pair is not one "
                        "of Table 3.4", f"r/H = {_fmt(vals)}: {outside}")
    upper = [m for m in ms if m.value >= 0.5]
    sp = {k: _spread([m.mean_width[k] for m in upper]) for k in (1, 2, 3)}
    out["r.ranges"] = (max(sp.values()) < SIGNIFICANT, "for r/H >= 0.5 (as the section "
                       "concludes): the mean torque range of each region varies by less than "
                       f"{SIGNIFICANT:.0%}", "; ".join(
                           f"region {k}: {_fmt([m.mean_width[k] for m in upper])} N m "
                           f"(spread {sp[k]:.0%})" for k in (1, 2, 3))
                       + f"; all members: region 2 {_fmt([m.mean_width[2] for m in ms])} N m")
    ua = [sum(v for k, v in m.upright_area.items() if k > 0) for m in upper]
    out["r.upright_region"] = (_spread(ua) < SIGNIFICANT, "controllable area within "
                               f"|theta| <= {UPRIGHT_DEG:g} deg for r/H >= 0.5 varies by less "
                               f"than {SIGNIFICANT:.0%}", f"r/H = "
                               f"{_fmt([m.value for m in upper])}: {_fmt(ua)} rad^2/s "
                               f"(spread {_spread(ua):.0%})")
    out["r.upright_bounds"] = _upright_bounds(upper)
    return out


def _upright_bounds(upper: list[MemberStats]) -> tuple[bool, str, str]:
    """Bounds at common states within +-20 deg, relative to the Table 3.3 member's range."""
    from symgait.standing.referees import feasible_interval

    th = np.radians(np.linspace(-UPRIGHT_DEG, UPRIGHT_DEG, 61))
    td = np.linspace(-1.0, 1.0, 61) * min(m.v_max for m in upper)
    T, TD = (g.ravel() for g in np.meshgrid(th, td))
    res = [feasible_interval(T, TD, m.params) for m in upper]
    ref = next(i for i, m in enumerate(upper) if abs(m.value - 0.575) < 1e-9)
    both = np.all([r[2] for r in res], axis=0)
    rng = res[ref][1][both] - res[ref][0][both]
    dev = np.max([np.abs(r[i][both] - res[ref][i][both]) / rng for r in res for i in (0, 1)],
                 axis=0)
    q50, q90, q100 = (float(v) for v in np.percentile(dev, [50, 90, 100]))
    return (q90 < SIGNIFICANT, "bounds at the states within |theta| <= 20 deg controllable for "
            "every r/H >= 0.5: the largest change of a bound over r/H, relative to the torque "
            "range of Table 3.3 (r/H = 0.575) at that state, stays below "
            f"{SIGNIFICANT:.0%} at 90 % of the states",
            f"{int(both.sum())} common states: change median {q50:.1%}, 90th percentile "
            f"{q90:.1%}, largest {q100:.1%} (the large changes are at the faster states, "
            "where r/H = 0.958 nears its lower critical velocity)")


def _claim_appendix(study: dict[str, tuple[MemberStats, ...]]) -> tuple[bool, str, str]:
    """(A2)-(A4): the sign of cr2 - cr1 (referee) against the side of theta_tilde (A5)."""
    from symgait.standing.referees import critical_velocity

    wrong, n = 0, 0
    for members in study.values():
        for m in members:
            p = m.params
            tt = -np.arcsin(p.c * p.m * p.m_f * p.r / (p.I * (p.m + p.m_f) + p.m * p.m_f * p.r**2))
            th = np.linspace(-0.999, 0.999, 201) * m.theta_star
            th = th[(np.abs(th - tt) > 1e-6) & (np.abs(th) > 1e-9)]
            d = critical_velocity(th, p, COP) - critical_velocity(th, p, FRICTION)
            want_pos = (th > 0) | (th < tt)
            wrong += int(np.sum((d > 0) != want_pos))
            n += th.size
    return (wrong == 0, "sign of the COP minus friction critical velocity (bisection on the "
            "referee) at 201 angles per family member, against the side of theta_tilde (A5)",
            f"{n} angles over {sum(len(v) for v in study.values())} parameter sets: {wrong} "
            "wrong signs")


@functools.cache
def evaluate_claims(n: int = 240) -> dict[str, ClaimResult]:
    """A :class:`ClaimResult` for every claim of :data:`symgait.standing.printed.CLAIMS`.

    Parameters
    ----------
    n : int, optional
        Grid points per axis of the study (default 240). Coarse grids (e.g.
        20) can leave a region empty and fail with ``ZeroDivisionError``.

    Returns
    -------
    dict of str to ClaimResult
        By claim key; a few seconds at the default size (memoised).
    """
    study = family_study(n)
    raw = {**_claims_mu(study["mu"]), **_claims_lf(study["L_f"]), **_claims_r(study["r"]),
           "A.cr_order": _claim_appendix(study)}
    assert set(raw) == set(CLAIMS), set(raw) ^ set(CLAIMS)
    return {k: ClaimResult(k, *CLAIMS[k][:2], CLAIMS[k][2], *raw[k]) for k in CLAIMS}
