"""Errata of Corvino (2024) chapters 2-3: printed versus derived, and the running text.

Printed formulas (:mod:`symgait.walking.printed`) are compared with the
derivation at random valid parameters (:func:`sample`); statements of the
text that are not formulas (units, thresholds, step counts, boundary cases)
are :class:`~symgait.symbolic.Erratum` objects with numbers computed here.

Examples
--------
>>> import numpy as np
>>> from symgait.walking.errata import sample
>>> v = sample(np.random.default_rng(0))
>>> sorted(str(s) for s in v)[:4]
['E', 'F_m', 'G_m', 'H_m']
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import sympy as sp

from symgait.symbolic import Erratum, compare_printed
from symgait.walking import mechanics as mech
from symgait.walking import symbols as S
from symgait.walking.params import B_Z, OMEGA, STEP_TIME, WalkingParams

SEED = "002_26688ff494ff2a84.txt"


def sample(rng: np.random.Generator, kind: str = "default") -> dict[sp.Symbol, float]:
    """A random valid parameter and state set for every symbol of the model.

    ``kind``: ``"default"`` (stable gain, w_max above the steady width),
    ``"k_signed"`` (gain of either sign), ``"k_any"`` (stable or unstable
    gain), ``"alternating"`` (D* < 0), ``"inside_offset_strip"`` (a state in
    the strip (3.25)).

    Parameters
    ----------
    rng : numpy.random.Generator
        Source of the random numbers.
    kind : str, optional
        The sampling regime above (default ``"default"``; an unknown value
        samples as ``"default"``).

    Returns
    -------
    dict of sympy.Symbol to float
        A value for every parameter, state and auxiliary symbol of the model.

    Examples
    --------
    >>> from symgait.walking import symbols as S
    >>> v = sample(np.random.default_rng(0))
    >>> bool(np.isclose(v[S.Es], np.exp(v[S.omega] * v[S.T])))
    True
    """
    om = rng.uniform(2.0, 8.0)
    tt = rng.uniform(0.2, 0.8)
    e = math.exp(om * tt)
    kmax = 2.0 / (e - 1.0)
    if kind == "k_signed":
        kk = rng.uniform(-1.0, 1.0) * kmax
    elif kind == "k_any":
        kk = rng.uniform(0.02, 2.0) * kmax
    elif kind == "alternating":
        kk = rng.uniform(0.05, 0.95) * kmax / 2
    else:
        kk = rng.uniform(0.05, 0.95) * kmax
    bz = rng.uniform(0.002, 0.05)
    denom = 2 - kk * (e - 1)
    w_star = 2 * bz * (e + 1) / denom if denom > 0 else bz * (e + 1)
    wm = rng.uniform(1.05, 4.0) * max(w_star, bz * (e + 1))
    v: dict[sp.Symbol, float] = {
        S.omega: om, S.T: tt, S.k: kk, S.b_z: bz, S.b_x: rng.uniform(0.002, 0.1),
        S.w_max: wm, S.L_step: rng.uniform(0.1, 1.0), S.W_step: rng.uniform(0.05, 0.3),
        S.x: rng.uniform(-0.5, 0.5), S.xdot: rng.uniform(-1, 1), S.z: rng.uniform(-0.5, 0.5),
        S.zdot: rng.uniform(-1, 1), S.z_c: rng.uniform(-0.5, 0.5), S.t: rng.uniform(0, 1),
        S.Es: e, sp.Symbol("lambda"): rng.uniform(-2, 2),
        sp.Symbol("F_m", real=True): rng.uniform(0, 1),
        sp.Symbol("G_m", real=True): rng.uniform(-0.5, 0.5),
        sp.Symbol("H_m", real=True): rng.uniform(-0.5, 0.5),
        mech.m: rng.uniform(40, 90), mech.g: rng.uniform(9.7, 9.9), mech.L: rng.uniform(0.5, 1.2),
        mech.R: rng.uniform(300, 900), mech.x: rng.uniform(-0.1, 0.1),
        mech.z: rng.uniform(-0.1, 0.1), mech.xdd: rng.uniform(-2, 2),
        mech.zdd: rng.uniform(-2, 2), mech.uxdd: rng.uniform(-2, 2), mech.uzdd: rng.uniform(-2, 2),
        sp.Symbol("u_x", real=True): rng.uniform(0.2, 0.8),
        sp.Symbol("u_z", real=True): rng.uniform(0.05, 0.3),
    }
    if kind == "inside_offset_strip":
        s_val = rng.uniform(-bz / e, bz)
        v[S.zdot] = om * (s_val - v[S.z])
    return v


def printed_errata(ds: Any) -> list[Erratum]:
    """Compare every printed formula with its derived equation.

    Parameters
    ----------
    ds : DerivationSet
        The walking derivation.

    Returns
    -------
    list of Erratum
        One per printed formula that disagrees with its derivation (seeded:
        the same list on every run).
    """
    from symgait.walking.printed import SAMPLERS

    out = []
    for p in ds.printed:
        derived = ds.expr(p.derived_name or p.id)
        kind = SAMPLERS.get(p.id, "default")
        free = p.expr.free_symbols | derived.free_symbols

        def draw(rng: np.random.Generator, kind: str = kind, free: set = free) -> dict:
            return {s: v for s, v in sample(rng, kind).items() if s in free}

        e = compare_printed(p, derived, draw, n=12, rtol=1e-9, seed=2)
        if e is not None:
            out.append(e)
    return out


def _num(expr: sp.Basic, **vals: float) -> float:
    subs = {getattr(S, n) if hasattr(S, n) else sp.Symbol(n): v for n, v in vals.items()}
    return float(sp.N(expr.subs(subs), 20))


def text_errata(ds: Any) -> list[Erratum]:
    """Errata of the running text, with numbers (units, thresholds, step counts).

    Parameters
    ----------
    ds : DerivationSet
        The walking derivation (unused: every number is recomputed numerically).

    Returns
    -------
    list of Erratum
        One per finding.

    Examples
    --------
    >>> [e.equation for e in text_errata(None)][:2]
    ['corvino2024:F.3.1-3.5.units', 'corvino2024:3.35b']
    """
    return [f() for f in (_erratum_units, _erratum_dm_zero, _erratum_e3_pole, _erratum_omega_t,
                          _erratum_r3)]


def _erratum_units() -> Erratum:
    """Erratum: omega in "Hz"."""
    e = math.exp(OMEGA * STEP_TIME)
    om_hz = 2 * math.pi * OMEGA
    return Erratum(
        equation="corvino2024:F.3.1-3.5.units",
        printed="omega = 4.952 Hz",
        derived="omega = 4.952 1/s (rad/s)",
        counterexample={"parameters": {"omega": OMEGA, "T": STEP_TIME, "b_z": B_Z},
                        "printed_value": B_Z * (math.exp(om_hz * STEP_TIME) + 1),
                        "derived_value": B_Z * (e + 1)},
        note="The captions of Figs 3.1-3.5 and section 3.2.1 give the natural frequency "
             "omega = sqrt(g/L) in Hz.  It is an angular rate in 1/s: read as 4.952 Hz "
             "(omega = 31.1 rad/s) the steady width b_z(e^{omega T} + 1) of (2.17b) would be "
             "kilometres instead of the 0.1 m the captions state; with 1/s it is 0.1006 m.",
        extra={"seed": SEED})


def _erratum_dm_zero() -> Erratum:
    """Erratum: (3.35) divides by D_m = 0 at D* = 0."""
    from symgait.walking.admissible import positional_admissible

    e = math.exp(OMEGA * STEP_TIME)
    k0 = 1.0 / (e - 1.0)
    ad = positional_admissible(WalkingParams(k=k0))
    return Erratum(
        equation="corvino2024:3.35b",
        printed="G_{m+1} = ((F_m - 1) b_z + G_m) / D_m",
        derived="at D* = 0 the m >= 1 bound is state independent: 0 < w* < w_max; R^inf = R^2",
        counterexample={"parameters": {"omega": OMEGA, "T": STEP_TIME, "b_z": B_Z, "k": k0,
                                       "w_max": 0.8},
                        "printed_value": "division by zero (D_1 = 0)",
                        "derived_value": f"finite basin, {len(ad.inequalities)} inequalities, "
                                         f"steps = {ad.steps}"},
        note="The recursion (3.35) divides by D_m, and D_m = D* = k(e^{omega T} - 1) - 1 "
             "vanishes for the stable gain k = 1/(e^{omega T} - 1) (lambda_3 = 0), where the "
             "thesis's case analysis (D* > 0 or D* < 0) says nothing.  There the pulled-back "
             "bound is state independent (the width is w* from the second step on), and the "
             "basin is R^2 when w* < w_max.",
        extra={"seed": SEED})


def _erratum_e3_pole() -> Erratum:
    """Erratum: (3.12) e3 has a pole at k = e^{-omega T}."""
    e = math.exp(OMEGA * STEP_TIME)
    kp = 1.0 / e
    a = np.array([[kp * math.cosh(OMEGA * STEP_TIME) + (kp + 1) * math.sinh(OMEGA * STEP_TIME),
                   ((kp + 1) * math.cosh(OMEGA * STEP_TIME) + kp * math.sinh(OMEGA * STEP_TIME))
                   / OMEGA, -kp],
                  [-OMEGA * math.sinh(OMEGA * STEP_TIME), -math.cosh(OMEGA * STEP_TIME), 0.0],
                  [(kp + 1) * e, (kp + 1) * e / OMEGA, -(kp + 1)]])
    lam3 = kp * (e - 1) - 1
    rank = int(np.linalg.matrix_rank(a - lam3 * np.eye(3), tol=1e-9))
    return Erratum(
        equation="corvino2024:3.12",
        printed="e_3 = [k(e + 2ke - 1), -k omega (e + 1), 2(ke - 1)(k + 1)] / (2(ke - 1)(k + 1))",
        derived=f"at k = e^(-omega T): lambda_3 = lambda_2 = -e^(-omega T), "
                f"rank(A - lambda_3 I) = {rank}",
        counterexample={"parameters": {"omega": OMEGA, "T": STEP_TIME, "k": kp},
                        "printed_value": "1/0 (pole)",
                        "derived_value": f"eigenvalue {lam3:.6g} double, "
                                         f"{3 - rank} eigenvector(s)"},
        note="The eigenvector e_3 of (3.12) has a pole at k = e^{-omega T}, a stable gain: "
             "there lambda_3 = k(e^{omega T} - 1) - 1 equals lambda_2 = -e^{-omega T} and A is "
             "defective (one eigenvector for the double eigenvalue), which the thesis does "
             "not mention; the eigenvalues and the stability result are unaffected.",
        extra={"seed": SEED})


def _erratum_omega_t() -> Erratum:
    """Erratum: omega T >= 0 in section 3.1."""
    return Erratum(
        equation="corvino2024:3.7",
        printed="omega T >= 0 implies lambda^2 <= 1, the constant offset map is stable",
        derived="omega T > 0 implies lambda^2 < 1 (asymptotically stable)",
        counterexample={"parameters": {"omega": OMEGA, "T": 0.0},
                        "printed_value": "stable", "derived_value": "eigenvalues 0, 0, 1, -1: "
                                                                   "not asymptotically stable"},
        note="Section 3.1 concludes stability from omega T >= 0 (lambda^2 <= 1), and calls the "
             "constant step map a saddle for omega T >= 0; both need the strict omega T > 0 "
             "(at omega T = 0 the eigenvalues are +-1).  symgait requires omega, T > 0.",
        extra={"seed": SEED})


def _erratum_r3() -> Erratum:
    """Erratum: "R^inf = R^3 in all cases"."""
    from symgait.walking.admissible import positional_admissible

    e = math.exp(OMEGA * STEP_TIME)
    kk = 0.17
    p = WalkingParams(k=kk, w_max=1.3)
    ad = positional_admissible(p)
    w_star = 2 * B_Z * (e + 1) / (2 - kk * (e - 1))
    return Erratum(
        equation="corvino2024:D.steps_positional",
        printed="R_n^inf = R_n^3 in all cases",
        derived="for D* > 0 and w_max < w*, R^m is non-empty for m < 2 + "
                "ceil(log(1 - w_max/w*)/log D*) and R^inf is empty",
        counterexample={"parameters": {"omega": OMEGA, "T": STEP_TIME, "b_z": B_Z, "k": kk,
                                       "w_max": 1.3},
                        "printed_value": 3, "derived_value": ad.steps,
                        "w_star": w_star, "empty": ad.empty},
        note="The closing claim of section 3.2.2, that the basin is final after three steps "
             "in all cases, fails when the basin is empty: for D* > 0 and w_max < w* the "
             "widths approach w* geometrically, so R^3 still holds states and the set only "
             "empties after the number of steps printed here (Gilbert-Tan and the closed form "
             "agree).  For non-empty basins R^inf = R^2 (D* >= 0) or R^3 (D* < 0) is right.",
        extra={"seed": SEED})


def errata(ds: Any) -> list[Erratum]:
    """All errata of the walking model.

    Parameters
    ----------
    ds : DerivationSet
        The walking derivation.

    Returns
    -------
    list of Erratum
        :func:`printed_errata` followed by the errata of the running text.
    """
    return printed_errata(ds) + text_errata(ds)
