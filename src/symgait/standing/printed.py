"""What seed 001 prints in chapter 3 and appendix A, transcribed as data.

Formulas: each :class:`~symgait.symbolic.Printed` of :func:`printed_forms` is a faithful
transcription of what ``001_3a8d4396c689bdcf.txt`` prints (typos included), with the
thesis label.  Two printed forms bake in ``c = L_f/2 - a`` (they write ``L_f m_f / 2``);
they are compared with the derivation under that relation, which Table 3.3 states.  The
equality-type forms (3.2c) are compared as solved for x_cop.

Data (plain Python, no SymPy at import): the tables 3.1, 3.3 and 3.4, the printed
``theta_tilde``, the trend claims of section 3.5.2 quoted word for word, and the list of
numbered tables and figures of chapter 3 (:data:`NUMBERED_ITEMS`), which
:mod:`symgait.standing.coverage` gives a verdict each.

Examples
--------
>>> TABLE_3_1["cells"]["Delta_3"][:3]
('-', '0', '+')
>>> table_3_1_signs()["Delta_1"]
('-', '-', '-', '0', '+', '+', '+')
>>> TABLE_3_4[2]
('cop_toe', 'cop_heel')
"""

from __future__ import annotations

SEED = "001_3a8d4396c689bdcf.txt"
Y = "yang2007"

#: Table 3.1, "Signs of Delta_1, Delta_2 and Delta_3 in each sub-region", as extracted: a
#: blank cell continues the sign to its left (a merged cell of the original table).
TABLE_3_1 = {
    "columns": ("-90 deg <= theta < -theta*", "-theta*", "-theta* < theta <= 0 deg", "0 deg",
                "0 deg <= theta < theta*", "theta*", "theta* < theta <= 90 deg"),
    "cells": {
        "Delta_1": ("-", "", "", "0", "+", "", ""),
        "Delta_2": ("+", "", "", "", "", "0", "-"),
        "Delta_3": ("-", "0", "+", "", "", "", ""),
    },
}


def table_3_1_signs() -> dict[str, tuple[str, ...]]:
    """Table 3.1 with the merged cells filled in (a blank continues the sign to its left)."""
    out = {}
    for row, cells in TABLE_3_1["cells"].items():
        filled: list[str] = []
        for cell in cells:
            filled.append(cell or filled[-1])
        out[row] = tuple(filled)
    return out


#: Table 3.3 as printed (rounded values; ``mass`` is the whole body, ``L = H - b``).
TABLE_3_3 = {
    "H": 1.78, "mass": 80.0, "m_f": 2.32, "m": 77.68, "r": 1.02, "a": 0.05, "b": 0.07,
    "L_f": 0.27, "L": 1.71, "mu": 0.5, "g": 9.80, "c": 0.085,
}
#: Table 3.3's definitions in terms of H and mass, as printed (``m_f = 2 * 0.0145 * mass``,
#: ``r = 0.575 * H``, ...): name -> (formula text, printed digits after the point).
TABLE_3_3_FORMULAS = {
    "m_f": ("2 * 0.0145 * mass", 2), "m": ("mass - m_f", 2), "r": ("0.575 * H", 2),
    "a": ("0.19 * L_f", 2), "b": ("0.039 * H", 2), "L_f": ("0.152 * H", 2),
    "L": ("H - b", 2), "c": ("0.5 * L_f - a", 3),
}
#: Table 3.4: the control bounds of regions 1-3 as (binding lower, binding upper).
TABLE_3_4 = {1: ("cop_toe", "slip_posterior"), 2: ("cop_toe", "cop_heel"),
             3: ("slip_anterior", "cop_heel")}
#: Appendix A: "Using parameters shown in Table 3.3, theta_tilde = 0.52 deg".
THETA_TILDE_DEG = 0.52

#: The claims of sections 3.5.2a-c and appendix A that the parametric study tests, quoted
#: from the thesis: label -> (section, figure, quotation).
CLAIMS = {
    "mu.cr1": ("3.5.2a", "Figure 3.2", "changes in the friction coefficient have no effects on "
               "the critical angular velocity"),
    "mu.regions": ("3.5.2a", "Figure 3.2", "as the friction coefficient is greater than 0.15, "
                   "regardless of the changes in the friction coefficient, the constraints, "
                   "determining each region as shown in Table 3.4, remain the same"),
    "mu.enlarge": ("3.5.2a", "Figure 3.2", "as the friction coefficient increases, the "
                   "controllable regions, especially region 2, enlarge significantly, while the "
                   "uncontrollable regions I and II reduce significantly"),
    "mu.low_friction": ("3.5.2a", "Figure 3.2", "with a low friction coefficient, friction "
                        "constraint is dominant since a large portion of the controllable "
                        "region is determined by the friction constraint (regions 1 and 3)"),
    "mu.region2_bounds": ("3.5.2a", "Figure 3.3", "changes in the friction coefficient have no "
                          "effects on the control bounds in region 2"),
    "mu.cop_range": ("3.5.2a", "Figure 3.3", "the control bound determined by the COP "
                     "constraint [is] not sensitive to the angle and angular velocity ... the "
                     "control bounds determined by the friction constraint (e.g. region 1 and "
                     "3) are sensitive to the changes in the angle and angular velocity, and the "
                     "range of the control torque decreases significantly"),
    "mu.cr_friction": ("3.5.2a", "Figure 3.2", "in most part of the controllable region, the "
                       "critical angular velocity is determined by the friction constraint"),
    "Lf.cr1": ("3.5.2b", "Figure 3.4", "the critical angular velocity in most of the "
               "controllable regions is determined by the friction constraint, which is "
               "independent of the length of the foot-link"),
    "Lf.regions": ("3.5.2b", "Figure 3.4", "The constraints determining each controllable "
                   "region as shown in Table 3.4 remain unchanged in spite of the changes in "
                   "the length of the foot-link"),
    "Lf.enlarge": ("3.5.2b", "Figure 3.4", "The overall controllable regions enlarge "
                   "marginally with the increase in the length of the foot-link"),
    "Lf.region_shift": ("3.5.2b", "Figure 3.4", "region 2 decreases while regions 1 and 3 "
                        "enlarge significantly with the increase in the length of the "
                        "foot-link"),
    "Lf.toe_bound": ("3.5.2b", "Figure 3.4", "tau_cop-toe, with negative values, decreases with "
                     "the increase in the length of the foot-link"),
    "Lf.cop_bounds": ("3.5.2b", "Figure 3.5", "the positive upper control bound determined by "
                      "the COP constraint increases marginally, but the negative lower bound by "
                      "the COP constraint decreases significantly with the increase in the "
                      "length of the foot-link"),
    "Lf.region2_range": ("3.5.2b", "Figure 3.5", "the range of the control torque increases "
                         "significantly in region 2"),
    "Lf.friction_bounds": ("3.5.2b", "Figure 3.5", "the control bounds determined by the "
                           "friction constraint [are] independent of the length of the "
                           "foot-link"),
    "Lf.zero_foot": ("3.5.2b", "Figure 3.5", "Although Figure 3.4a shows a large controllable "
                     "region as the length of the foot-link is zero, Figure 3.5a shows that the "
                     "range of the control torque is zero"),
    "r.decrease": ("3.5.2c", "Figure 3.6", "as the mass center is close to the ankle, the "
                   "critical angular velocity is high and the controllable regions are large. "
                   "As the mass center moves up on the biped, the critical angular velocities "
                   "decrease significantly, so do the controllable regions"),
    "r.marginal": ("3.5.2c", "Figure 3.6", "comparing Figures 3.6b and 3.6c, it can be seen "
                   "that the controllable regions decrease only marginally"),
    "r.regions": ("3.5.2c", "Figure 3.7", "the constraints determining the control bounds as "
                  "shown in Table 3.4 remain the same regardless of the location of the mass "
                  "center"),
    "r.ranges": ("3.5.2c", "Figure 3.7", "the ranges of the control torque in regions 1, 2 and "
                 "3 are not sensitive to the location of the mass center"),
    "r.upright_region": ("3.5.2c", "Figure 3.6", "as r/H is above 0.5 and in a region around "
                         "the up right position within +-20 deg, the location of the mass "
                         "center has little effects on the controllable region [and the control "
                         "bounds]"),
    "r.upright_bounds": ("3.5.2c", "Figure 3.7", "as r/H is above 0.5 and in a region around "
                         "the up right position within +-20 deg, the location of the mass "
                         "center has little effects on [the controllable region and] the "
                         "control bounds"),
    "A.cr_order": ("appendix A", "(A2)-(A4)", "thetadot_cr2 >= thetadot_cr1 for 0 <= theta <= "
                   "theta*; thetadot_cr2 > thetadot_cr1 for -theta* <= theta < theta_tilde; "
                   "thetadot_cr2 < thetadot_cr1 for theta_tilde < theta < 0"),
}

#: Every numbered table and figure of chapter 3 (appendix A has neither), with its title.
NUMBERED_ITEMS = (
    ("Table 3.1", "Signs of Delta_1, Delta_2 and Delta_3 in each sub-region"),
    ("Table 3.2", "Control bounds satisfying the gravity and the friction constraints"),
    ("Table 3.3", "Physical parameters"),
    ("Table 3.4", "Summary of the control bounds satisfying all three constraints"),
    ("Figure 3.1", "Simplified bipedal model and free body diagrams"),
    ("Figure 3.2", "Effects of friction coefficient on controllable and uncontrollable regions"),
    ("Figure 3.3", "Effects of friction coefficient on range of control torques"),
    ("Figure 3.4", "Effects of length of the foot-link on controllable and uncontrollable "
                   "regions"),
    ("Figure 3.5", "Effects of length of the foot-link on range of control torques"),
    ("Figure 3.6", "Effects of center of mass position on controllable and uncontrollable "
                   "regions"),
    ("Figure 3.7", "Effects of center of mass position on range of control torques"),
)

NOTE_32C = (
    "Sign slip in the foot-link statics: the moment balance about the ankle has the foot's weight "
    "term and the ankle torque with the wrong signs. The foot's weight acts a distance c towards "
    "the toe from the ankle and turns the foot counter-clockwise (+c m_f g), and the pendulum "
    "exerts -tau on the foot, so the balance is "
    "F_gy (L_f - a - x_cop) - F_gx b - c m_f g + tau = 0. "
    "The printed (3.2c) gives x_cop = L_f - a - (b F_gx + tau - c m_f g)/F_gy, which contradicts "
    "(3.4d) and moves the COP towards the toe when the torque increases, opposite to the thesis's "
    "own reading of (3.22a). (3.4d) and everything after it follow the correct balance."
)
NOTE_313 = (
    "The case annotation of (3.13) (difference >= 0 exactly when |thetadot| >= thetadot_cr1) holds "
    "only where Delta_2 Delta_3 < 0, i.e. |theta| > theta*, where the thesis first uses it; for "
    "|theta| < theta* the sign is reversed (which section 3.4.2 then uses correctly in (3.16)). "
    "The expression itself is right."
)


def printed_forms() -> list:  # long: one entry per printed formula, a table of data
    """Every printed formula of chapter 3 and appendix A that has a derived counterpart."""
    import sympy as sp

    from symgait.standing.symbols import (
        F_gx,
        F_gy,
        I,
        L_f,
        a,
        b,
        c,
        g,
        m,
        m_f,
        mu,
        r,
        tau,
        theta,
        thetaddot,
        thetadot,
        x_cop,
    )
    from symgait.symbolic import Printed

    def _p(label: str, latex: str, expr: sp.Basic, note: str = "") -> Printed:
        return Printed(f"{Y}:{label}", latex, expr, note=note, seed=SEED)

    S, C = sp.sin(theta), sp.cos(theta)
    M = I + m * r**2
    G = (m_f + m) * g
    D1 = m * r * S
    D2 = m * r * (C - mu * S)
    D3 = m * r * (C + mu * S)
    D4 = m * r * (a * S - b * C) - M
    D5 = M + m * r * ((L_f - a) * S + b * C)
    pr_32c_xcop = sp.solve(F_gy * (L_f - a - x_cop) + m_f * g * c - F_gx * b - tau, x_cop)[0]
    diff313 = 2 * M * mu * m * r / (D2 * D3) * (G * C - m * r * thetadot**2)
    cr1 = sp.sqrt(G / (m * r) * C)
    cr2 = sp.sqrt(g / (m * r * (M * C + m * r * b)) * (
        m * r * b * (m_f + m) * C + m * r * c * m_f * S + M * (m_f + m) - m**2 * r**2 * S**2))
    heel = 1 / D4 * (m**2 * r**2 * g * S * (a * S - b * C) + M * (
        m * r * thetadot**2 * (a * C + b * S) - (L_f * m_f / 2 + a * m) * g))
    toe = 1 / D5 * (m**2 * r**2 * g * S * ((L_f - a) * S + b * C)
                    + M * m * r * thetadot**2 * ((L_f - a) * C - b * S)
                    - M * (L_f * m_f / 2 + (L_f - a) * m) * g)
    t_sp = m * g * r * S + M / D2 * (mu * G - m * r * thetadot**2 * (S + mu * C))
    t_sa = m * g * r * S + M / D3 * (m * r * thetadot**2 * (mu * C - S) - mu * G)
    t_lift = m * g * r * S + M / D1 * (m * r * thetadot**2 * C - G)
    return [
        _p("3.1a", r"\tau = mgr \sin \theta - (I + mr^2)\ddot{\theta}",
           m * g * r * S - M * thetaddot),
        _p("3.1b", r"F_{ax} = mr\dot{\theta}^2 \sin \theta - mr\ddot{\theta} \cos \theta",
           m * r * thetadot**2 * S - m * r * thetaddot * C),
        _p("3.1c", r"F_{ay} = mr\dot{\theta}^2 \cos \theta + mr\ddot{\theta} \sin \theta - mg",
           m * r * thetadot**2 * C + m * r * thetaddot * S - m * g),
        _p("3.2a", r"F_{ax} = -F_{gx}", -F_gx),
        _p("3.2b", r"F_{ay} = m_f g - F_{gy}", m_f * g - F_gy),
        Printed(f"{Y}:3.2c", r"F_{gy} (L_f - a - x_{cop}) + m_f g c - F_{gx} b - \tau = 0",
                pr_32c_xcop, note=NOTE_32C, seed=SEED, derived_name=f"{Y}:3.4d"),
        _p("3.3a", r"\tau = mgr \sin \theta - (I + mr^2)\ddot{\theta}",
           m * g * r * S - M * thetaddot),
        _p("3.3b", r"F_{gx} = mr\ddot{\theta} \cos \theta - mr\dot{\theta}^2 \sin \theta",
           m * r * thetaddot * C - m * r * thetadot**2 * S),
        _p("3.3c", r"F_{gy} = (m_f + m)g - mr\ddot{\theta} \sin \theta - mr\dot{\theta}^2 "
           r"\cos \theta", G - m * r * thetaddot * S - m * r * thetadot**2 * C),
        _p("3.4d", r"x_{cop} = L_f - a - \frac{bF_{gx} - \tau + cm_f g}{F_{gy}}",
           L_f - a - (b * F_gx - tau + c * m_f * g) / F_gy),
        _p("3.5b", r"\Delta_l = mr \sin \theta", D1),
        _p("3.6", r"\dot{\theta}^2 \leq \frac{(m_f + m)g}{mr}", G / (m * r)),
        _p("3.7c", r"\tau_{lift} = mgr \sin \theta + \frac{I + mr^2}{\Delta_l} [mr\dot{\theta}^2 "
           r"\cos \theta - (m_f + m)g]", t_lift),
        _p("3.9c", r"\Delta_2 = mr(\cos \theta - \mu \sin \theta)", D2),
        _p("3.9d", r"\Delta_3 = mr(\cos \theta + \mu \sin \theta)", D3),
        _p("3.10a", r"\theta_{cr1} = \theta^* = \tan^{-1}\left(\frac{1}{\mu}\right)",
           sp.atan(1 / mu)),
        _p("3.10b", r"\theta_{cr2} = -\theta^* = -\tan^{-1}\left(\frac{1}{\mu}\right)",
           -sp.atan(1 / mu)),
        _p("3.11a", r"|\dot{\theta}| \leq \dot{\theta}_{cr1}(\theta^*)",
           (cr1**2).subs(theta, sp.atan(1 / mu))),
        _p("3.11b", r"|\dot{\theta}| \leq \dot{\theta}_{cr1}(-\theta^*)",
           (cr1**2).subs(theta, -sp.atan(1 / mu))),
        _p("3.11c", r"\dot{\theta}_{cr1}(\theta) = \sqrt{\frac{(m_f + m)g}{mr} \cos \theta}", cr1),
        _p("3.12b", r"\tau_{slip-posterior} = mgr \sin \theta + \frac{I + mr^2}{\Delta_2} "
           r"[\mu(m_f + m)g - mr\dot{\theta}^2(\sin \theta + \mu \cos \theta)]", t_sp),
        _p("3.12c", r"\tau_{slip-anterior} = mgr \sin \theta + \frac{I + mr^2}{\Delta_3} "
           r"[mr\dot{\theta}^2(\mu \cos \theta - \sin \theta) - \mu(m_f + m)g]", t_sa),
        _p("3.13", r"\tau_{slip-posterior} - \tau_{slip-anterior} = \frac{2M\mu mr}{\Delta_2 "
           r"\Delta_3} [(m_f + m)g \cos \theta - mr\dot{\theta}^2]", diff313, note=NOTE_313),
        _p("3.21c", r"\Delta_4 = mr(a \sin \theta - b \cos \theta) - M", D4),
        _p("3.21d", r"\Delta_5 = M + mr[(L_f - a)\sin \theta + b \cos \theta]", D5),
        _p("3.22b", r"\tau_{cop-heel} = \frac{1}{\Delta_4} \{m^2 r^2 g \sin \theta (a \sin \theta "
           r"- b \cos \theta) + (I + mr^2) [mr \dot{\theta}^2 (a \cos \theta + b \sin \theta) - "
           r"(\frac{L_f m_f}{2} + am)g]\}", heel),
        _p("3.22c", r"\tau_{cop-toe} = \frac{1}{\Delta_5} \{m^2 r^2 g \sin \theta [(L_f - a) \sin "
           r"\theta + b \cos \theta] + (I + mr^2) mr \dot{\theta}^2 [(L_f - a) \cos \theta - b "
           r"\sin \theta] - (I + mr^2) [\frac{L_f m_f}{2} + (L_f - a)m]g\}", toe),
        _p("3.23b", r"\dot{\theta}_{cr2} = \sqrt{\frac{g}{mr(M \cos \theta + mrb)} \{mrb(m_f + m) "
           r"\cos \theta + mrcm_f \sin \theta + M(m_f + m) - m^2 r^2 \sin^2 \theta\}}", cr2),
        _p("3.29", r"\tau_{slip-anterior} - \tau_{lift} = \frac{Mmr}{\Delta_1 \Delta_3} "
           r"[(m_f + m)g \cos \theta - mr\dot{\theta}^2]",
           M * m * r / (D1 * D3) * (G * C - m * r * thetadot**2)),
        _p("3.5.1-sp-lift", r"\tau_{slip-posterior} - \tau_{lift} = \frac{Mmr}{\Delta_1 "
           r"\Delta_2} [(m_f + m)g \cos \theta - mr\dot{\theta}^2]",
           M * m * r / (D1 * D2) * (G * C - m * r * thetadot**2)),
        _p("A1", r"\dot{\theta}_{cr2}^2 - \dot{\theta}_{cr1}^2 = \frac{g \sin \theta}{mr(M \cos "
           r"\theta + mrb)} (cmm_f r + M(m + m_f) \sin \theta - m^2 r^2 \sin \theta)",
           g * S / (m * r * (M * C + m * r * b)) * (c * m * m_f * r + M * (m + m_f) * S
                                                    - m**2 * r**2 * S)),
        _p("A5", r"\tilde{\theta} = -\arcsin\left(\frac{cmm_f r}{I(m+m_f) + mm_f r^2}\right)",
           -sp.asin(c * m * m_f * r / (I * (m + m_f) + m * m_f * r**2))),
        _p("A5", r"\tilde{\theta} = -\arcsin\left(\frac{1}{\frac{I}{cr}\left(\frac{1}{m_f} + "
           r"\frac{1}{m}\right) + \frac{r}{c}}\right)",
           -sp.asin(1 / (I / (c * r) * (1 / m_f + 1 / m) + r / c))),
    ]


