"""Published forms and numbers of the walkers, transcribed as data.

Two sources.  First, the simplest walker's equations as Garcia et al. (1998) print them (cited as
ref. [1] by seed ``002_26688ff494ff2a84.txt``, Fig. 1.1): stance and swing
equations, heel-strike condition and the impact map in the limit of vanishing
foot mass.  They are compared with the derivation from positions and masses in
:mod:`symgait.walkers.simplest`; the impact map only on the heel-strike
surface ``phi = 2 theta``, where the paper states it.

Second, the walking-model study of seed ``000_a4ab134156a9ec65.txt``
(Khazenifard 2017, ch. 3.2.3 and 4.2): what it states about its five-link
biped and its "actual" multipliers, the sentences whose claims get a verdict,
the subjects of Figures 24-36 and 40-41 (list-of-figures numbering) and what
the thesis leaves unstated.  Tables 7-9 themselves are transcribed once, with
Tables 1-6, in :data:`symgait.floquet.printed.THESIS_TABLES` (checked cell by
cell against the seed); :func:`walker_tables` gives them here.

Examples
--------
>>> [p.id for p in printed_forms()][:2]
['garcia1998:eom_stance', 'garcia1998:eom_swing']
>>> ACTUAL, walker_tables()[7]["rows"][(0.8436, "vaah")][-1]
({'mean': 0.3061, 'max': 0.8436}, 0.00019)
>>> WALKER_FIGURES[34].stat, WALKER_FIGURES[34].read_by_elimination
('max', True)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover
    from symgait.floquet.printed import Claim
    from symgait.symbolic.errata import Printed

SOURCE = "garcia1998 (Garcia, Chatterjee, Ruina, Coleman, J. Biomech. Eng. 120:281-288; " \
         "ref. [1] of 002_26688ff494ff2a84.txt)"


def printed_forms() -> list[Printed]:
    """The published simplest-walker equations (plain symbols as in the derivation)."""
    import sympy as sp

    from symgait.symbolic.errata import Printed

    th, ph, thd = sp.symbols("theta phi thetadot")
    gamma = sp.Symbol("gamma", real=True)
    c2 = sp.cos(2 * th)
    return [
        Printed("garcia1998:eom_stance", r"\ddot\theta = \sin(\theta - \gamma)",
                sp.sin(th - gamma), seed=SOURCE),
        Printed("garcia1998:eom_swing",
                r"\ddot\phi = \sin\phi\,(\dot\theta^2 - \cos(\theta - \gamma)) "
                r"+ \sin(\theta - \gamma)",
                sp.sin(ph) * (thd**2 - sp.cos(th - gamma)) + sp.sin(th - gamma), seed=SOURCE),
        Printed("garcia1998:impact_thetadot", r"\dot\theta^+ = \cos(2\theta)\,\dot\theta^-",
                c2 * thd, seed=SOURCE),
        Printed("garcia1998:impact_phidot",
                r"\dot\phi^+ = \cos(2\theta)\,(1 - \cos(2\theta))\,\dot\theta^-",
                c2 * (1 - c2) * thd, seed=SOURCE),
        Printed("garcia1998:impact_theta", r"\theta^+ = -\theta^-", -th, seed=SOURCE),
        Printed("garcia1998:impact_phi", r"\phi^+ = -2\theta^-", -2 * th, seed=SOURCE),
    ]


# ================================================= seed 000: the walking model (ch. 3.2.3, 4.2)
SEED_000 = "000_a4ab134156a9ec65.txt"
#: Tables 7-9 and the noise distribution each is for.
TABLE_NOISE: dict[int, str] = {7: "normal", 8: "uniform", 9: "lognormal"}
#: "The state space S_K = [q_1K, ..., q_5K, qdot_1K, ..., qdot_5K] in R^10".
STATE_DIMENSION = 10
#: "The robot body model is symmetric and l1 = l2 = l3 = 34.5 cm" (m).
LINK_LENGTH = 0.345
#: The "actual" multipliers, as the FM column of Tables 7-9 prints them (mean and maximum
#: modulus), and the strides of the run they came from.
ACTUAL: dict[str, float] = {"mean": 0.3061, "max": 0.8436}
ACTUAL_STRIDES = 300
ACTUAL_TEXT = ("In order to obtain the actual Floquet multipliers of the model, we run the model "
               "for 300 strides with an initial perturbation to find the accurate and accepted "
               "Floquet multipliers for the comparison. The amount of perturbation used is "
               "comparable to the noise level conducted for each cycle.")
#: "The robot walks for different stride numbers M in {10, 20, ..., 100}".
WALKER_M_GRID: tuple[int, ...] = (10, 20, 30, 40, 50, 60, 70, 80, 90, 100)
#: Sec. 4.2: the higher noise level of the walking model is not given; for the linear maps
#: "the variance sigma_N^2 has been changed from values of two to four" (a factor 2).
NOISE_VARIANCE_FACTOR = 2.0

#: What the thesis leaves unstated about its walking-model study, ``(what, why it matters)``.
UNSTATED: tuple[tuple[str, str], ...] = (
    ("the five-link model beyond its link lengths",
     "masses, inertias and centres of mass ('physical parameters used from Khazenifard et al. "
     "[30]'); the torso length"),
    ("the controller and the gait", "joint torques, gait speed, step length and slope, so the "
     "multipliers of its gait"),
    ("the ten 'actual' multipliers", "only their mean (0.3061) and maximum (0.8436) are printed; "
     "the bias of every estimator depends on all ten and on the eigenvectors"),
    ("the noise level and where it enters", "'added to each of the gait cycles and to dynamics "
     "of motions'; no standard deviation, no list of perturbed states"),
    ("the replications of the walker study", "1000 are stated for the linear maps only"),
    ("the estimator behind the 'actual' multipliers", "'we run the model for 300 strides with "
     "an initial perturbation'; the fitting method is not named"),
)


@dataclass(frozen=True)
class WalkerFigure:
    """Subject of one walker figure of seed 000 (list-of-figures number).

    Attributes
    ----------
    methods : tuple of str
        The estimators shown (``"vaah"`` on the left, ``"yw"`` or ``"burg"`` on the right).
    stat : str
        ``"mean"`` or ``"max"`` of the multiplier moduli.
    dist : str
        Noise distribution.
    higher_noise : bool
        Figures 40-41: the higher noise level of section 4.2.
    read_by_elimination : bool
        The caption does not name the subject (Figures 34-36 are all captioned "Mean ...
        uniform noise", like 33): it is the remaining (statistic, noise) pair of the Burg
        set, in the alternating mean/max order of Figures 31-33.

    Examples
    --------
    >>> WALKER_FIGURES[25].methods, WALKER_FIGURES[25].stat
    (('vaah', 'yw'), 'mean')
    """

    methods: tuple[str, ...]
    stat: str
    dist: str
    higher_noise: bool = False
    read_by_elimination: bool = False


def _figures() -> dict[int, WalkerFigure]:
    yw, bg = ("vaah", "yw"), ("vaah", "burg")
    out = {25: WalkerFigure(yw, "mean", "normal"), 26: WalkerFigure(yw, "max", "normal"),
           27: WalkerFigure(yw, "max", "lognormal"), 28: WalkerFigure(yw, "max", "uniform"),
           29: WalkerFigure(yw, "mean", "uniform"), 30: WalkerFigure(yw, "mean", "lognormal"),
           31: WalkerFigure(bg, "mean", "normal"), 32: WalkerFigure(bg, "max", "normal"),
           33: WalkerFigure(bg, "mean", "uniform")}
    for n, stat, dist in ((34, "max", "uniform"), (35, "mean", "lognormal"),
                          (36, "max", "lognormal")):
        out[n] = WalkerFigure(bg, stat, dist, read_by_elimination=True)
    out[40] = WalkerFigure(("vaah",), "mean", "normal", higher_noise=True)
    out[41] = WalkerFigure(("vaah",), "max", "normal", higher_noise=True)
    return out


#: Figures 25-36 and 40-41: what each shows (Figure 24 is the model sketch).
WALKER_FIGURES: dict[int, WalkerFigure] = _figures()


def walker_tables() -> dict[int, dict]:
    """Tables 7-9 as transcribed in :data:`symgait.floquet.printed.THESIS_TABLES`.

    Returns
    -------
    dict
        ``{7|8|9: {"noise", "dimension", "system", "rows": {(FM, method): [10 biases]}}}``,
        the biases unscaled (printed x 10^4) at :data:`WALKER_M_GRID`.

    Examples
    --------
    >>> sorted(walker_tables()[8]["rows"])[0]
    (0.3061, 'burg')
    """
    from symgait.floquet.printed import THESIS_TABLES

    return {n: THESIS_TABLES[n] for n in TABLE_NOISE}


def walker_claims() -> tuple[Claim, ...]:
    """The text's claims about the walking model, each with the figures it rests on.

    Returns
    -------
    tuple of Claim
        :class:`symgait.floquet.printed.Claim` records (label, section, text, figures).

    Examples
    --------
    >>> [c.label for c in walker_claims()][:2]
    ['walking model: actual multipliers from 300 strides', 'walking model: VAAH reduces the bias']
    """
    from symgait.floquet.printed import Claim

    return (
        Claim("walking model: actual multipliers from 300 strides", "3.2.3", ACTUAL_TEXT, ()),
        Claim("walking model: VAAH reduces the bias", "3.3",
              "The simulation results have shown the successful performance of the new "
              "algorithm ... In order to evaluate the higher dimensional cases, the walking "
              "model of five-link biped robot has been used (Tables 7-9: VAAH's bias about a "
              "tenth of Yule-Walker's and Burg's at every M)", tuple(range(25, 37))),
        Claim("walking model: VAAH independent of the noise distribution", "3.3",
              "The simulation results have shown the new method is completely independent of "
              "the noise distributions.", tuple(range(25, 37))),
        Claim("walking model, higher noise: YW biased", "4.2",
              "The results for Yule-Walker's method for walking model with higher noise level "
              "assure the bias.", (40, 41)),
        Claim("walking model, higher noise: VAAH without bias", "4.2",
              "The mean values of the Floquet multipliers are estimated without bias for higher "
              "level of noises", (40,)),
        Claim("walking model, higher noise: VAAH independent of the noise level", "4.2",
              "The results for walking model with noise from normal distribution but higher "
              "noise level shows the independency of the VAAH's method to the noise level.",
              (40, 41)),
    )
