"""Every transcription of Khazenifard (2017) the floquet package uses, as data.

Transcribed faithfully from seed ``000_a4ab134156a9ec65.txt``, typos included:

* Tables 1-9 (:data:`THESIS_TABLES`), the lists of tables and figures at the
  front (:data:`LIST_OF_TABLES`, :data:`LIST_OF_FIGURES`, with their page
  numbers) and the captions in the body in their order of appearance
  (:data:`BODY_FIGURE_CAPTIONS`), the map (3.15) and the moduli (3.16);
* the sentences whose claims get a verdict (:data:`CLAIMS`) and the cross
  references that are checked (:data:`CROSS_REFERENCES`);
* the printed formulas (:func:`printed_forms`, SymPy, imported only when
  called).  Estimator formulas are sums over strides; they are transcribed
  at a fixed small ``M`` (``M = 5``; ``M = 4`` with 2-vectors for the matrix
  forms) so that they can be evaluated, and each says what it is compared with.

Examples
--------
>>> from symgait.floquet.printed import LIST_OF_FIGURES, THESIS_TABLES
>>> LIST_OF_FIGURES[10][:2]
(11, 'Ahn’ method estimation using noise from lognormal distribution')
>>> THESIS_TABLES[1]["rows"][(0.2, "ahn")][0]
0.00265
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover
    import sympy as sp

    from symgait.symbolic.errata import Printed

SEED = "000_a4ab134156a9ec65.txt"
M_SCALAR = 5   # strides at which the scalar estimator formulas are written out
M_VECTOR = 4   # strides at which the matrix formulas are written out (d = 2)

# ============================================================================ tables
M_GRID: tuple[int, ...] = (10, 20, 30, 40, 50, 60, 70, 80, 90, 100)
SCALE = 1e-4      # "* Values are multiplied by 10000 for more clarification"


def _t(*vals: float) -> list[float]:
    return [round(v * SCALE, 10) for v in vals]


#: Tables 1-9: ``{number: {"noise", "dimension", "system", "rows": {(FM, method): [10 values]}}}``.
#: Each printed value is the bias ``|mean(lambda_hat) - lambda|`` over 1000 replications at
#: ``M = 10, ..., 100``, printed x 10000 and stored unscaled (``16.12`` and ``6.70`` of Table 6
#: as printed).  Table 3's caption says "uniform", its header and the text lognormal: stored as
#: lognormal.  ``0.8631`` (Tables 4-6) is the printed (3.16); the eigenvalue of (3.15) is 0.8561.
THESIS_TABLES: dict[int, dict] = {
    1: {"noise": "normal", "dimension": 1, "system": "ar1", "rows": {
        (0.2, "yw"): _t(517.6, 508.1, 432.3, 390.8, 331.5, 231.4, 122.8, 81.9, 31.2, 19.5),
        (0.2, "burg"): _t(515.8, 522.4, 428.4, 414.1, 319.2, 215.1, 112.7, 68.5, 52.6, 15.2),
        (0.2, "ahn"): _t(26.5, 22.1, 16.8, 13.2, 11.2, 7.7, 4.7, 4.2, 3.5, 2.7),
    }},
    2: {"noise": "uniform", "dimension": 1, "system": "ar1", "rows": {
        (0.2, "yw"): _t(539.7, 521.1, 437.4, 425.8, 337.5, 235.1, 129.7, 89.5, 39.7, 29.5),
        (0.2, "burg"): _t(525.8, 521.4, 429.4, 424.1, 329.2, 225.1, 111.7, 65.5, 39.6, 29.2),
        (0.2, "ahn"): _t(24.5, 20.1, 14.8, 12.2, 10.2, 8.1, 6.4, 4.1, 3.4, 2.3),
    }},
    3: {"noise": "lognormal", "dimension": 1, "system": "ar1", "rows": {
        (0.2, "yw"): _t(547.7, 519.1, 434.1, 429.7, 338.5, 232.4, 122.7, 87.5, 31.7, 20.5),
        (0.2, "burg"): _t(527.8, 515.4, 420.4, 382.1, 321.2, 228.1, 119.7, 69.5, 49.6, 19.2),
        (0.2, "ahn"): _t(26.5, 22.1, 19.8, 12.8, 11.2, 9.9, 6.7, 3.2, 2.8, 2.1),
    }},
    4: {"noise": "normal", "dimension": 2, "system": "var2", "rows": {
        (0.1939, "yw"): _t(527.7, 509.1, 439.4, 429.8, 339.5, 239.4, 129.7, 89.5, 39.7, 29.5),
        (0.1939, "burg"): _t(525.8, 521.4, 429.4, 424.1, 329.2, 225.1, 111.7, 65.5, 39.6, 29.2),
        (0.1939, "vaah"): _t(24.5, 20.1, 14.8, 12.2, 10.2, 7.7, 6.7, 4.2, 3.8, 1.7),
        (0.8631, "yw"): _t(519.3, 318.5, 316.5, 313.8, 241.7, 131.5, 121.5, 111.9, 51.1, 21.2),
        (0.8631, "burg"): _t(517.1, 511.5, 416.7, 401.2, 231.7, 121.8, 111.1, 101.8, 21.9, 16.4),
        (0.8631, "vaah"): _t(21.4, 16.1, 14.2, 12.5, 10.8, 6.8, 4.5, 3.6, 2.7, 1.8),
    }},
    5: {"noise": "uniform", "dimension": 2, "system": "var2", "rows": {
        (0.1939, "yw"): _t(627.8, 524.7, 519.5, 514.4, 439.5, 339.4, 139.9, 85.3, 69.1, 39.2),
        (0.1939, "burg"): _t(521.5, 419.2, 414.6, 409.9, 404.4, 323.4, 224.1, 129.9, 58.2, 19.1),
        (0.1939, "vaah"): _t(29.2, 25.5, 19.6, 15.2, 13.2, 10.7, 9.7, 8.4, 6.2, 3.2),
        (0.8631, "yw"): _t(519.1, 418.3, 416.5, 331.8, 221.4, 131.6, 121.1, 111.2, 61.7, 21.5),
        (0.8631, "burg"): _t(417.6, 318.5, 316.2, 221.4, 216.2, 131.1, 123.7, 111.5, 46.1, 19.7),
        (0.8631, "vaah"): _t(26.4, 21.2, 19.7, 17.8, 15.2, 11.3, 10.7, 8.9, 5.2, 2.8),
    }},
    6: {"noise": "lognormal", "dimension": 2, "system": "var2", "rows": {
        (0.1939, "yw"): _t(627.2, 621.4, 524.6, 434.7, 430.9, 331.4, 227.2, 120.1, 89.3, 53.1),
        (0.1939, "burg"): _t(439.1, 424.5, 359.7, 329.8, 259.4, 229.5, 189.9, 124.7, 39.7, 27.1),
        (0.1939, "vaah"): _t(24.1, 20.7, 18.0, 16.12, 15.1, 6.70, 6.2, 5.1, 4.1, 3.7),
        (0.8631, "yw"): _t(517.1, 511.5, 418.6, 331.8, 317.1, 131.8, 118.7, 113.6, 91.1, 63.2),
        (0.8631, "burg"): _t(519.7, 419.9, 319.5, 213.1, 211.3, 131.4, 121.7, 111.9, 71.2, 41.0),
        (0.8631, "vaah"): _t(31.1, 25.3, 24.1, 20.1, 18.1, 15.1, 14.1, 7.7, 6.4, 1.8),
    }},
    7: {"noise": "normal", "dimension": 10, "system": "walker", "rows": {
        (0.3061, "yw"): _t(551.2, 541.8, 451.4, 443.7, 346.1, 148.3, 61.0, 51.1, 41.7, 26.9),
        (0.3061, "burg"): _t(491.4, 481.4, 471.9, 466.2, 181.1, 131.7, 56.1, 41.0, 29.7, 11.6),
        (0.3061, "vaah"): _t(46.1, 43.2, 40.1, 26.7, 23.5, 21.6, 16.2, 11.7, 9.7, 4.8),
        (0.8436, "yw"): _t(556.7, 326.5, 316.1, 306.0, 295.5, 116.7, 64.4, 41.8, 31.9, 20.7),
        (0.8436, "burg"): _t(436.0, 426.2, 419.6, 221.7, 218.2, 126.4, 121.5, 119.8, 56.5, 16.6),
        (0.8436, "vaah"): _t(38.7, 26.5, 24.2, 21.7, 18.1, 11.7, 6.5, 4.1, 3.1, 1.9),
    }},
    8: {"noise": "uniform", "dimension": 10, "system": "walker", "rows": {
        (0.3061, "yw"): _t(541.2, 534.7, 533.5, 449.9, 348.9, 247.1, 91.0, 51.1, 31.0, 26.8),
        (0.3061, "burg"): _t(531.4, 523.5, 526.8, 443.4, 343.1, 231.6, 81.2, 43.7, 26.2, 11.4),
        (0.3061, "vaah"): _t(48.8, 41.1, 42.1, 24.7, 25.5, 19.6, 18.4, 9.2, 6.3, 2.2),
        (0.8436, "yw"): _t(436.1, 426.5, 326.7, 221.9, 223.1, 222.0, 212.2, 177.5, 16.2, 6.5),
        (0.8436, "burg"): _t(336.2, 306.1, 304.5, 206.7, 201.6, 126.1, 16.1, 6.1, 4.8, 1.9),
        (0.8436, "vaah"): _t(40.1, 24.0, 22.4, 19.7, 20.8, 9.0, 8.3, 6.5, 5.9, 3.7),
    }},
    9: {"noise": "lognormal", "dimension": 10, "system": "walker", "rows": {
        (0.3061, "yw"): _t(551.1, 446.0, 343.7, 243.8, 146.9, 91.6, 51.4, 41.2, 36.1, 21.0),
        (0.3061, "burg"): _t(546.1, 441.5, 341.1, 231.2, 131.0, 71.8, 46.4, 39.5, 21.6, 17.5),
        (0.3061, "vaah"): _t(49.5, 40.0, 43.0, 23.1, 26.5, 18.7, 19.2, 8.7, 12.2, 2.9),
        (0.8436, "yw"): _t(466.2, 426.5, 321.4, 218.1, 121.2, 18.7, 26.5, 18.9, 16.8, 11.0),
        (0.8436, "burg"): _t(446.4, 418.9, 316.9, 211.5, 106.6, 103.8, 98.2, 97.1, 24.4, 8.9),
        (0.8436, "vaah"): _t(41.5, 23.0, 27.8, 18.9, 19.4, 8.6, 7.3, 4.4, 2.3, 1.8),
    }},
}

#: The two-dimensional map (3.15): Jacobian and noise covariance.
J_2D: tuple[tuple[float, float], tuple[float, float]] = ((0.2, 0.01), (0.4, 0.85))
COV_2D: tuple[tuple[float, float], tuple[float, float]] = ((4.0, 0.0), (0.0, 4.0))
#: The moduli printed as (3.16).
PRINTED_MODULI_2D: tuple[float, float] = (0.1939, 0.8631)
#: The 1-D multipliers of the design (section 3.2.1); Tables 1-3 print only 0.2.
LAMBDAS_1D: tuple[float, ...] = (0.2, 0.4, 0.8)
REPLICATIONS = 1000
#: Section 4.2: "The variance sigma_N^2 has been changed from values of two to four".
NOISE_VARIANCES_4_2: tuple[float, float] = (2.0, 4.0)

#: The list of tables at the front, ``(number, caption, page)``; it has no Table 7.
LIST_OF_TABLES: tuple[tuple[int, str, int], ...] = (
    (1, "The bias of different one-dimensional estimation methods - normal noise distribution",
     19),
    (2, "The bias of different one-dimensional estimation methods - uniform noise distribution",
     20),
    (3, "The bias of different one-dimensional estimation methods - uniform noise distribution",
     20),
    (4, "The bias of different two-dimensional estimation methods - normal noise distribution",
     29),
    (5, "The bias of different two-dimensional estimation methods - uniform noise distribution",
     30),
    (6, "The bias of different two-dimensional estimation methods - lognormal noise "
        "distribution", 30),
    (8, "The bias of different estimation methods for walking model simulations - uniform "
        "noise distribution", 36),
    (9, "The bias of different estimation methods for walking model simulations - lognormal "
        "noise distribution", 36),
)
#: The header row of each table in the body ("Noise from ... distribution").
TABLE_HEADERS: dict[int, str] = {t: f"Noise from {n} distribution" for t, n in (
    (1, "normal"), (2, "uniform"), (3, "lognormal"), (4, "normal"), (5, "uniform"),
    (6, "lognormal"), (7, "normal"), (8, "uniform"), (9, "lognormal"))}
#: Table numbers as they appear in the body (Table 7 is there).
BODY_TABLE_NUMBERS: tuple[int, ...] = (1, 2, 3, 4, 5, 6, 7, 8, 9)

# ============================================================================ figures
_YV = "Yule-Walker’s (left) and VAAH’s (right) methods estimation using noise from "
_BV = "Burg’s (left) and VAAH’s (right) methods estimation using noise from "
_Bv = "Burg's (left) and VAAH's (right) methods estimation using noise from "
_W = "Walking model simulation, estimation of Floquet multipliers using "
_WY = _W + "Yule-Walker's (right) and VAAH's method (left)"
_WB = _W + "Burg's (right) and VAAH's method (left)"

#: The list of figures at the front (the canonical numbering), ``(number, caption, page)``.
LIST_OF_FIGURES: tuple[tuple[int, str, int], ...] = (
    (1, "Yule-Walker’s method estimation with noise from normal distribution", 11),
    (2, "Yule-Walker’s method estimation using noise from uniform distribution", 12),
    (3, "Yule-Walker’s method estimation using noise from lognormal distribution", 12),
    (4, "Yule-Walker’s method estimation using noise from normal distribution for different "
        "values of Floquet multiplier", 13),
    (5, "Burg’s method estimation using noise from normal distribution", 14),
    (6, "Burg’s method estimation using noise from uniform distribution", 15),
    (7, "Burg’s method estimation using noise from lognormal distribution", 15),
    (8, "Burg’s method estimation using noise from a normal distribution for different values "
        "of Floquet multiplier", 16),
    (9, "Ahn’s method estimation using noise from normal distribution", 18),
    (10, "Ahn’s method estimation using noise from uniform distribution", 19),
    (11, "Ahn’ method estimation using noise from lognormal distribution", 19),
    (12, _YV + "normal distribution –first bias-reduced eigenvalue results", 24),
    (13, _YV + "normal distribution –second bias-reduced eigenvalue results", 24),
    (14, _YV + "uniform distribution –first bias-reduced eigenvalue results", 25),
    (15, _YV + "uniform distribution –second bias-reduced eigenvalue results", 25),
    (16, _YV + "lognormal distribution –first bias-reduced eigenvalue results", 26),
    (17, _YV + "lognormal distribution – second bias-reduced eigenvalue results", 26),
    (18, _BV + "normal distribution – first bias-reduced eigenvalue results", 27),
    (19, _BV + "normal distribution – first bias-reduced eigenvalue results", 28),
    (20, _Bv + "uniform distribution – second bias-reduced eigenvalue results", 28),
    (21, _Bv + "uniform distribution – second bias-reduced eigenvalue results", 28),
    (22, _Bv + "lognormal distribution – first bias-reduced eigenvalue results", 29),
    (23, _Bv + "lognormal distribution – second bias-reduced eigenvalue results", 29),
    (24, "The Walking model in the sagittal plane", 31),
    (25, _WY + " – Mean of Floquet multipliers with normal noise", 32),
    (26, _WY + " – Maximum of Floquet multipliers with normal noise", 32),
    (29, _WY + " – Mean of Floquet multipliers with uniform noise", 34),
    (28, _WY + "– Maximum of Floquet multipliers with uniform noise", 33),
    (30, _WY + "– Mean of Floquet multipliers with lognormal noise", 33),
    (27, _WY + "– Maximum of Floquet multipliers with lognormal noise", 33),
    (31, _WB + "– Mean of Floquet multipliers with normal noise", 34),
    (32, _WB + "– Max of Floquet multipliers with normal noise", 34),
    (33, _WB + "– Mean of Floquet multipliers with uniform noise", 34),
    (34, _WB + "– Mean of Floquet multipliers with uniform noise", 35),
    (35, _WB + "– Mean of Floquet multipliers with uniform noise", 35),
    (36, _WB + "– Mean of Floquet multipliers with uniform noise", 35),
    (37, "The comparison of Yule-Walker's method (left) and Ahn's method (right) with normal "
         "noise", 38),
    (38, "The comparison of Yule-Walker's method (left) and Ahn's method (right) with uniform "
         "noise", 39),
    (39, "The comparison of Yule-Walker's method (left) and Ahn's method (right) with "
         "lognormal noise", 39),
    (40, _W + "VAAH's method – Mean of Floquet multipliers with normal noise and higher noise "
         "level", 40),
    (41, _W + "VAAH's method – Maximum of Floquet multipliers with normal noise and higher "
         "noise level", 41),
)

_Yv = "Yule-Walker's (left) and VAAH's (right) methods estimation using noise from "
#: The figure captions of the body in their order of appearance, ``(number as printed, caption)``.
BODY_FIGURE_CAPTIONS: tuple[tuple[int, str], ...] = (
    (1, "Yule-Walker's method estimation with noise from normal distribution"),
    (2, "Yule-Walker's method estimation using noise from uniform distribution"),
    (3, "Yule-Walker's method estimation using noise from lognormal distribution"),
    (4, "Yule-Walker’s method estimation using noise from normal distribution for different "
        "values of Floquet multiplier"),
    (5, "Burg's method estimation using noise from normal distribution"),
    (6, "Burg's method estimation using noise from uniform distribution"),
    (7, "Burg's method estimation using noise from lognormal distribution"),
    (8, "Burg’s method estimation using noise from a normal distribution for different values "
        "of Floquet multiplier"),
    (9, "Ahn's method estimation using noise from normal distribution"),
    (10, "Ahn's method estimation using noise from uniform distribution"),
    (12, "Ahn' method estimation using noise from lognormal distribution"),
    (13, _Yv + "normal distribution –first bias-reduced eigenvalue results"),
    (14, _Yv + "normal distribution –second bias-reduced eigenvalue results"),
    (15, _Yv + "uniform distribution –first bias-reduced eigenvalue results"),
    (16, _Yv + "uniform distribution –second bias-reduced eigenvalue results"),
    (17, _Yv + "lognormal distribution –first bias-reduced eigenvalue results"),
    (18, _Yv + "lognormal distribution – second bias-reduced eigenvalue results"),
    (19, _BV + "normal distribution – first bias-reduced eigenvalue results"),
    (20, _Bv + "normal distribution – first bias-reduced eigenvalue results"),
    (21, _Bv + "uniform distribution – second bias-reduced eigenvalue results"),
    (22, _Bv + "uniform distribution – second bias-reduced eigenvalue results"),
    (23, _Bv + "lognormal distribution – first bias-reduced eigenvalue results"),
    (24, _Bv + "lognormal distribution – second bias-reduced eigenvalue results"),
    (25, "The Walking model in the sagittal plane"),
    (26, _WY + " – Mean of Floquet multipliers with normal noise"),
    (27, _WY + " – Maximum of Floquet multipliers with normal noise"),
    (27, _WY + "– Maximum of Floquet multipliers with lognormal noise"),
    (28, _WY + "– Maximum of Floquet multipliers with uniform noise"),
    (30, _WY + "– Mean of Floquet multipliers with lognormal noise"),
    (30, _WB + "– Mean of Floquet multipliers with normal noise"),
    (31, _WB + "– Max of Floquet multipliers with normal noise"),
    (32, _WB + "– Mean of Floquet multipliers with uniform noise"),
    (35, _WB + "– Mean of Floquet multipliers with uniform noise"),
    (34, _WB + "– Mean of Floquet multipliers with uniform noise"),
    (33, _WB + "– Mean of Floquet multipliers with uniform noise"),
    (36, "The comparison of Yule-Walker's method (left) and Ahn's method (right) with normal "
         "noise"),
    (37, "The comparison of Yule-Walker's method (left) and Ahn's method (right) with uniform "
         "noise"),
    (38, "The comparison of Yule-Walker's method (left) and Ahn's method (right) with "
         "lognormal noise"),
    (39, _W + "VAAH's method – Mean of Floquet multipliers with normal noise and higher noise "
         "level"),
    (40, _W + "VAAH's method – Maximum of Floquet multipliers with normal noise and higher "
         "noise level"),
)


@dataclass(frozen=True)
class CrossReference:
    """A sentence of the body that cites figures or equations by number."""

    section: str
    text: str
    cites: tuple[str, ...]          # as printed: "Figure 9", "Eq. (3.2)", "Fig. 18"
    subject: str                    # what the sentence is about, in our words


#: Cross references whose target is checked (numbering erratum, the Burg citation).
CROSS_REFERENCES: tuple[CrossReference, ...] = (
    CrossReference("3.2.2", "The constructed data has been used but the estimation is based on "
                   "Eq. (3.2) for the initial and final values of the states in the "
                   "denominator.", ("Eq. (3.2)",), "the Burg estimator of Figs 5-8"),
    CrossReference("3.2.1", "The results from Figure 9, 10 and 11 shows the independency of "
                   "Ahn's method to the noise distribution.", ("Figure 9", "Figure 10",
                                                               "Figure 11"),
                   "Ahn's method, normal, uniform and lognormal noise"),
    CrossReference("3.2.2", "The figures 12 and 13 shows the Yule-Walker's and VAAH's method "
                   "results for a normal noise", ("Figure 12", "Figure 13"),
                   "Yule-Walker and VAAH, normal noise, both eigenvalues"),
    CrossReference("3.2.3", "The model is depicted in Fig. 18.", ("Fig. 18",),
                   "the walking model in the sagittal plane"),
    CrossReference("4.1", "Also, as shown in Fig. 25, 26 and 27, the standard deviation "
                   "estimated values using Ahn's method is less than Yule-Walker's method",
                   ("Fig. 25", "Fig. 26", "Fig. 27"),
                   "Yule-Walker against Ahn, normal, uniform and lognormal noise"),
)


@dataclass(frozen=True)
class Claim:
    """A claim of the text about the linear-map simulations, with the figures it rests on."""

    label: str
    section: str
    text: str
    figures: tuple[int, ...]        # list-of-figures numbers


CLAIMS: tuple[Claim, ...] = (
    Claim("YW biased for all multipliers", "3.2.1",
          "the Yule-Walker's method still has bias even with different values of Floquet "
          "multipliers", (1, 2, 3, 4)),
    Claim("Burg a little better than YW", "3.2.2",
          "Burg's method can provide a little better estimation in comparison to Yule-Walker's "
          "method, but still the rate of convergence for this method is not acceptable",
          (5, 6, 7)),
    Claim("Ahn reduces the bias", "3.2.1",
          "we observe that the bias reduction process was successful", (9, 10, 11)),
    Claim("Ahn independent of the noise distribution", "3.2.1",
          "The results from Figure 9, 10 and 11 shows the independency of Ahn's method to the "
          "noise distribution", (9, 10, 11)),
    Claim("VAAH reduces the bias of each eigenvalue", "3.2.2",
          "The bias has been reduced for each of the individual eigenvalues of Jacobian matrix",
          (12, 13)),
    Claim("variance decreases with M", "3.2.2",
          "the variance of the estimations decreases by increment of cycles", (12, 13)),
    Claim("VAAH independent of the noise distribution", "3.3",
          "The simulation results have shown the new method is completely independent of the "
          "noise distributions", (12, 13, 14, 15, 16, 17)),
    Claim("YW not converged after 90 cycles", "4.1",
          "Even after 90 cycles, still the method could not converge to the actual value "
          "completely", (37,)),
    Claim("Ahn's SD below YW's", "4.1",
          "the standard deviation estimated values using Ahn's method is less than "
          "Yule-Walker's method", (37, 38, 39)),
    Claim("independent of the noise level", "4.2",
          "The mean values of the Floquet multipliers are estimated without bias for higher "
          "level of noises which assures the independency of the new method to noise level",
          ()),
)


# ============================================================================ formulas
def _b():
    """The symbols of :mod:`symgait.floquet.bias` (SymPy is imported only here)."""
    from symgait.floquet import bias

    return bias


def _s(f, lo: int, hi: int) -> sp.Expr:
    import sympy as sp

    return sp.Add(*[f(q) for q in range(lo, hi + 1)])


def printed_yw() -> sp.Expr:
    """(3.1) at ``M = 5``."""
    x = _b().x
    m = M_SCALAR
    return _s(lambda q: x[q] * x[q + 1], 1, m - 1) / _s(lambda q: x[q] ** 2, 1, m - 1)


def printed_ls() -> sp.Expr:
    """(S1) at ``n = 5`` (xbar, ybar: means of ``x_1..x_{n-1}`` and ``x_2..x_n``)."""
    x = _b().x
    m = M_SCALAR
    xb = _s(lambda q: x[q], 1, m - 1) / (m - 1)
    yb = _s(lambda q: x[q + 1], 1, m - 1) / (m - 1)
    return (_s(lambda q: (x[q] - xb) * (x[q + 1] - yb), 1, m - 1)
            / _s(lambda q: (x[q] - xb) ** 2, 1, m - 1))


def printed_burg() -> sp.Expr:
    """(3.3) at ``M = 5``."""
    x = _b().x
    m = M_SCALAR
    return _s(lambda q: x[q] * x[q + 1], 1, m - 1) / (
        x[1] ** 2 / 2 + _s(lambda q: x[q] ** 2, 2, m - 1) + x[m] ** 2 / 2)


def printed_var_yw() -> sp.Matrix:
    """(3.2) at ``M = 4``, ``d = 2``: a matrix divided by the scalar ``sum X_i^T X_i``."""
    import sympy as sp

    Xs = _b().vector_symbols(M_VECTOR, 2)
    num = sum((Xs[q] * Xs[q + 1].T for q in range(M_VECTOR - 1)), sp.zeros(2, 2))
    den = sum((Xs[q].T * Xs[q])[0, 0] for q in range(M_VECTOR - 1))
    return num / den


def printed_var_burg_1d() -> sp.Expr:
    """(3.4) read with ``d = 1`` (the only reading in which its sum is defined), ``M = 5``."""
    x = _b().x
    m = M_SCALAR
    return _s(lambda q: x[q] * x[q + 1], 1, m - 1) / (
        x[1] ** 2 / 2 + _s(lambda q: x[q] * x[q + 1], 2, m - 1) + x[m] ** 2 / 2)


def printed_3_5() -> sp.Expr:
    """(3.5): the claimed bias of the Yule-Walker estimate."""
    lam, M = _b().lam, _b().M
    return -(1 + lam) / (M - 1) * (1 - (1 - lam ** (M - 1)) / ((M - 1) * (1 - lam)))


def printed_3_6() -> sp.Expr:
    """(3.6): the claimed bias of the Yule-Walker estimate for large ``M``."""
    lam, M = _b().lam, _b().M
    return -((lam ** 3 - lam ** (2 * M + 1)) / ((M - 1) * (1 - lam ** 2)))


def printed_3_7() -> sp.Expr:
    """(3.7): the Ahn-Hogan estimate."""
    lam_yw, lam_burg, M = _b().lam_yw, _b().lam_burg, _b().M
    return lam_yw + (lam_burg ** 3 - lam_burg ** (2 * M + 1)) / ((M - 1) * (1 - lam_burg ** 2))


def printed_3_14() -> sp.Expr:
    """(3.14): one diagonal entry of the VAAH block (note the ``+`` before ``lambda^{2M+1}``)."""
    lam_yw, lam_burg, M = _b().lam_yw, _b().lam_burg, _b().M
    return lam_yw + (lam_burg ** 3 + lam_burg ** (2 * M + 1)) / ((M - 1) * (1 - lam_burg ** 2))


def printed_s11() -> sp.Expr:
    """(S11), the last line."""
    lam, n = _b().lam, _b().n
    return -(1 + lam) / (n - 1) * (1 - (1 - lam ** (n - 1)) / ((n - 1) * (1 - lam)))


def printed_s16() -> sp.Expr:
    """(S16): ``E(lambda_YW)``."""
    lam, n = _b().lam, _b().n
    return lam - (lam ** 3 - lam ** (2 * n + 1)) / ((n - 1) * (1 - lam ** 2))


def printed_forms() -> list[Printed]:
    """Every printed formula with the derived equation it is compared with."""
    from symgait.symbolic.errata import Printed

    k = "khazenifard2017:"
    return [
        Printed(k + "3.1",
                r"\hat{\lambda}_{YW} = \frac{\sum_{i=1}^{M-1} x_i x_{i+1}}{\sum_{i=1}^{M-1} x_i^2}",
                printed_yw(), seed=SEED,
                note="(3.1) is the least-squares fit through the fixed point; textbook "
                     "Yule-Walker divides by the sum over all M strides."),
        Printed(k + "S1",
                r"\hat{\lambda} = \frac{\sum_{i=1}^{n-1} (x_i - \bar{x})(y_i - \bar{y})}"
                r"{\sum_{i=1}^{n-1} (x_i - \bar{x})^2}",
                printed_ls(), seed=SEED),
        Printed(k + "3.3",
                r"\hat{\lambda}_{Burg} = \frac{\sum_{i=1}^{M-1} x_i x_{i+1}}{\frac{x^2(1)}{2} + "
                r"\sum_{i=2}^{M-1} x_i^2 + \frac{x^2(M)}{2}}",
                printed_burg(), seed=SEED),
        Printed(k + "3.2",
                r"\hat{f}_{YW} = \frac{\sum_{i=1}^{M-1} X_i X_{i+1}^T}{\sum_{i=1}^{M-1} X_i^T X_i}",
                printed_var_yw(), seed=SEED,
                note="(3.2) divides the matrix sum X_i X_{i+1}^T by the scalar sum X_i^T X_i (a "
                     "trace), and the numerator is transposed: it estimates Gamma_0 J^T / "
                     "tr(Gamma_0), not J, even without noise.  The least-squares (and "
                     "one-dimensional (3.1)) generalisation is J = (sum X_{i+1} X_i^T)"
                     "(sum X_i X_i^T)^{-1}.  Compared here at M = 4, d = 2."),
        Printed(k + "3.4",
                r"\hat{J}_{Burg} = \frac{\sum_{i=1}^{M-1} X_i X_{i+1}^T}{\frac{X^T X(1)}{2} + "
                r"\sum_{i=2}^{M-1} X_i X_{i+1}^T + \frac{X^T X(M)}{2}}",
                printed_var_burg_1d(), seed=SEED,
                note="(3.4) adds the scalars X^T X(1)/2 and X^T X(M)/2 to the matrix sum "
                     "X_i X_{i+1}^T, which is undefined for d > 1, divides by a matrix, and its "
                     "middle sum is the lag-one product where (3.3) has X_i X_i^T.  Even read "
                     "with d = 1 (transcribed here) it is not Burg's (3.3).  The consistent "
                     "matrix form is J = (sum X_{i+1} X_i^T)((S_f + S_b)/2)^{-1}."),
        Printed(k + "3.5",
                r"E(\hat{\lambda}_{YW} - \lambda) \cong -\frac{1 + \lambda}{M - 1} \left(1 - "
                r"\frac{1 - \lambda^{M-1}}{(M - 1)(1 - \lambda)} \right)",
                printed_3_5(), seed=SEED, derived_name=k + "D.yw_bias_first_order",
                note="(3.5) is (S11), the approximation derived for the least-squares estimate "
                     "with the means removed (S1), not for Yule-Walker (3.1); and it is not that "
                     "estimate's bias either (see S11).  The first-order bias of (3.1) is "
                     "-2 lambda/(M-1)."),
        Printed(k + "3.6",
                r"E(\hat{\lambda}_{YW} - \lambda) \cong -\left(\frac{\lambda^3 - \lambda^{2M+1}}"
                r"{(M - 1)(1 - \lambda^2)} \right)",
                printed_3_6(), seed=SEED, derived_name=k + "D.yw_bias_first_order",
                note="(3.6) is (S16): the start-up transient of the numerator divided by the "
                     "stationary denominator.  The first-order bias of (3.1) is -2 lambda/(M-1), "
                     "larger by the factor 2(1 - lambda^2)/lambda^2 (48 at lambda = 0.2, 4.2 at "
                     "0.5); the two coincide only near lambda = sqrt(2/3) = 0.816, which is why "
                     "(3.7) works there and nowhere else.  Monte Carlo confirms -2 lambda/(M-1)."),
        Printed(k + "3.7",
                r"\lambda_{Ahn} = \hat{\lambda}_{YW} + \left(\frac{\hat{\lambda}_{Burg}^3 - "
                r"\hat{\lambda}_{Burg}^{2M+1}}{(M - 1)(1 - \hat{\lambda}_{Burg}^2)} \right)",
                printed_3_7(), seed=SEED),
        Printed(k + "3.14",
                r"\lambda_{k,YW} + \frac{\hat{\lambda}_{k,Burg}^3 + \hat{\lambda}_{k,Burg}^{2M+1}}"
                r"{(M-1)(1-\hat{\lambda}_{k,Burg}^2)}",
                printed_3_14(), seed=SEED,
                note="(3.14) (and step 4 of the VAAH algorithm) has +lambda^{2M+1} where (3.7) "
                     "and its source (3.6)/(S16) have -lambda^{2M+1}: a sign slip.  The "
                     "derivation gives the minus sign, and simulation of the quantity (S16) "
                     "approximates decides for it (check floquet.sign_3_7_vs_3_14).  For "
                     "|lambda| < 1 and M >= 10 the term is small (at lambda = 0.8, M = 10 the "
                     "adjustments are 0.155 and 0.161)."),
        Printed(k + "S11",
                r"E(\hat{\lambda} - \lambda) \cong -\frac{1+\lambda}{(n-1)} \left(1 - "
                r"\frac{1-\lambda^{n-1}}{(n-1)(1-\lambda)} \right)",
                printed_s11(), seed=SEED),
        Printed(k + "S16",
                r"E(\hat{\lambda}_{YW}) \cong \lambda - \frac{\lambda^3 - \lambda^{2n+1}}"
                r"{(n-1)(1 - \lambda^2)}",
                printed_s16(), seed=SEED),
    ]
