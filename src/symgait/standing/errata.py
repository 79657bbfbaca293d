"""Errata of seed 001, chapter 3 and appendix A: printed versus derived."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import sympy as sp

from symgait.standing import symbols as S
from symgait.symbolic import DerivationSet, Erratum, compare_printed


def sample_subs(rng: np.random.Generator) -> Mapping[sp.Symbol, float]:
    """A random valid parameter set and state (c = L_f/2 - a, as Table 3.3 defines it).

    Parameters
    ----------
    rng : numpy.random.Generator
        Source of the random numbers.

    Returns
    -------
    Mapping of sympy.Symbol to float
        A value for every parameter, state, torque and reaction symbol of
        :mod:`symgait.standing.symbols` (angles within ``0.95 theta*``).

    Examples
    --------
    >>> subs = sample_subs(np.random.default_rng(0))
    >>> float(subs[S.c]) == float(subs[S.L_f] / 2 - subs[S.a])
    True
    """
    L_f = rng.uniform(0.1, 0.4)
    a = rng.uniform(0.1, 0.45) * L_f
    mu = rng.uniform(0.2, 1.5)
    ts = float(np.arctan(1 / mu))
    return {
        S.m: rng.uniform(20, 120), S.m_f: rng.uniform(0.5, 5), S.g: rng.uniform(9.0, 10.0),
        S.r: rng.uniform(0.5, 1.2), S.I: rng.uniform(1, 30), S.a: a, S.b: rng.uniform(0.03, 0.12),
        S.L_f: L_f, S.mu: mu, S.c: L_f / 2 - a,
        S.theta: rng.uniform(-0.95, 0.95) * ts, S.thetadot: rng.uniform(-3, 3),
        S.thetaddot: rng.uniform(-5, 5), S.tau: rng.uniform(-200, 200),
        S.F_gx: rng.uniform(-200, 200), S.F_gy: rng.uniform(100, 1000),
        S.F_ax: rng.uniform(-200, 200), S.F_ay: rng.uniform(-1000, -100),
        S.x_cop: rng.uniform(0, L_f),
    }





def standing_errata(ds: DerivationSet) -> list[Erratum]:
    """Compare every printed form with its derivation; add the non-formula errata.

    Parameters
    ----------
    ds : DerivationSet
        The standing derivation (``derivation("standing")``).

    Returns
    -------
    list of Erratum
        The printed formulas that disagree with the derivation, the wrong
        cross-references and the errata of :func:`claim_errata`.
    """
    out: list[Erratum] = []
    for pr in ds.printed:
        target = ds[pr.derived_name or pr.id]
        e = compare_printed(pr, target.expr, sample_subs, derived_text=str(target.expr))
        if e is not None:
            out.append(e)
    out.append(_erratum_313(ds))
    out.append(Erratum(
        equation="yang2007:3.36a",
        printed="tau_slip_anterior, tau_slip_posterior 'defined in Equations (3.11d), (3.11e)'",
        derived="defined in (3.12c) and (3.12b)",
        counterexample={"printed_reference": ["3.11d", "3.11e"], "actual": ["3.12c", "3.12b"]},
        note="Wrong cross-reference in section 3.5.2: there are no equations (3.11d), (3.11e); "
        "the slip torques are (3.12c) and (3.12b).",
    ))
    out.append(Erratum(
        equation="yang2007:3.11c",
        printed="'the friction coefficient has no effects on the critical angular velocity as "
        "shown in Equation (A10)'",
        derived="shown in (3.11c)",
        counterexample={"printed_reference": ["A10"], "actual": ["3.11c"]},
        note="Wrong cross-reference in section 3.6: appendix A ends at (A5); the friction "
        "critical velocity independent of mu is (3.11c).",
    ))
    out += claim_errata(ds)
    return out


def claim_errata(ds: DerivationSet) -> list[Erratum]:
    """Errata of tables, printed numbers and trend claims, with the numbers of the study.

    Parameters
    ----------
    ds : DerivationSet
        The standing derivation (uses ``Delta_1`` and ``theta_tilde``).

    Returns
    -------
    list of Erratum
        The Table 3.1 heading, the sign of theta_tilde (A5) and every
        contradicted trend claim of section 3.5.2 (runs the parameter study).
    """
    from symgait.standing.parametric import CONTRADICTED, SIGNIFICANT, evaluate_claims
    from symgait.standing.params import StandingParams
    from symgait.standing.printed import THETA_TILDE_DEG

    p = StandingParams.table33()
    d1 = float(ds.expr("Delta_1").subs(S.param_subs(p)).subs(S.theta, 0))
    out = [Erratum(
        equation="yang2007:T3.1",
        printed="Table 3.1 columns '-theta* < theta <= 0 deg' (Delta_1 -) and '0 deg <= theta < "
        "theta*' (Delta_1 +)",
        derived="Delta_1 = m r sin(theta) = 0 at theta = 0 (the table's own 0 deg column): "
        "the two sub-regions are open at 0, as section 3.5.1 has them",
        counterexample={"parameters": S.param_subs_json(p), "theta": 0.0,
                        "printed_value": ["-", "+"], "derived_value": d1},
        note="The headings of Table 3.1 close the sub-regions on either side of the upright "
        "position at theta = 0, where Delta_1 vanishes; the regions of section 3.5.1 "
        "(-theta* < theta < 0, 0 < theta < theta*) are open there. Every sign of the table is "
        "right elsewhere (checked on all seven columns, closed ends and +-theta* included).",
    )]
    tt = float(sp.N(ds.expr("theta_tilde").subs(S.param_subs(p))))
    out.append(Erratum(
        equation="yang2007:A5",
        printed=f"'Using parameters shown in Table 3.3, theta_tilde = {THETA_TILDE_DEG} deg'; "
        "section 3.5.2: 'a small range between -theta_tilde ... and the upright position'",
        derived="(A5) theta_tilde = -arcsin(c m m_f r / (I (m + m_f) + m m_f r^2)) < 0 for any "
        "positive parameters; the COP sets the critical velocity on theta_tilde < theta < 0",
        counterexample={"parameters": S.param_subs_json(p), "printed_value": THETA_TILDE_DEG,
                        "derived_value": float(np.degrees(tt))},
        note="Sign slip: (A5) makes theta_tilde negative, and (A4) uses it so "
        "(theta_tilde < theta < 0); the printed value 0.52 deg and the 'range between "
        "-theta_tilde and the upright position' of section 3.5.2 treat it as positive. The "
        "magnitude is consistent with I = m L^2/12 (docs/standing.md).",
    ))
    claims = evaluate_claims()
    for label, equation, summary in (
            ("Lf.cop_bounds", "yang2007:F3.5", "the upper COP bound (tau_cop_heel) grows in "
             "proportion to L_f like the lower one, since a = 0.19 L_f"),
            ("r.marginal", "yang2007:F3.6", "the controllable area falls by far more than "
             "'marginally' between r/H = 0.5 (or 0.575) and 0.958: the friction critical "
             "velocity (3.11c) scales as r^(-1/2)"),
            ("r.upright_region", "yang2007:F3.6.upright", "within +-20 deg the controllable "
             "area still changes with r/H above 0.5"),
            ("r.upright_bounds", "yang2007:F3.7.upright", "within +-20 deg the bounds change "
             "little near rest but by a large part of the torque range at the faster states")):
        c = claims[label]
        assert label in CONTRADICTED and not c.holds, label
        out.append(Erratum(
            equation=equation, printed=f"section {c.section}: '{c.quote}'",
            derived=f"{summary}; test: {c.reading}",
            counterexample={"claim": label, "measured": c.detail,
                            "threshold": f"relative change {SIGNIFICANT:.0%}"},
            note=f"Section {c.section} ({c.figure}) says '{c.quote}'. Measured with the "
            f"numeric referee on the family of the figure: {c.detail}. Words are read with "
            f"one rule for the whole section (a change above {SIGNIFICANT:.0%} is "
            "significant, below it marginal), under which the other trend claims of the "
            "section hold.",
        ))
    return out


def _erratum_313(ds: DerivationSet) -> Erratum:
    from symgait.standing.params import StandingParams
    from symgait.standing.printed import NOTE_313

    subs = S.param_subs(StandingParams.table33())
    cr1_0 = float(ds.expr("thetadot_cr1").subs(subs).subs(S.theta, 0))
    subs.update({S.theta: 0.0, S.thetadot: 1.2 * cr1_0})
    value = float(ds.expr("diff_slip").subs(subs))
    return Erratum(
        equation="yang2007:3.13",
        printed="tau_slip_posterior - tau_slip_anterior >= 0 when |thetadot| >= thetadot_cr1",
        derived="sign(2 M mu m r [(m_f+m) g cos(theta) - m r thetadot^2] / (Delta_2 Delta_3)): "
        "the annotation holds only where Delta_2 Delta_3 < 0 (|theta| > theta*)",
        counterexample={
            "parameters": {**{str(k): float(v) for k, v in subs.items()}},
            "printed_value": ">= 0",
            "derived_value": value,
        },
        note=NOTE_313,
    )
