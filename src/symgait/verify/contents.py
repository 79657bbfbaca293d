"""The numbered tables and figures of the three theses, as they spell them.

Transcribed from the lists of figures and tables at the front of each seed
(and, where a list omits one, from the caption in the body).  The coverage
registry (:mod:`symgait.verify.coverage`) must give every item here a
verdict; a test enforces it.  Captions are shortened.

Examples
--------
>>> from symgait.verify.contents import CONTENTS, SEEDS
>>> len(CONTENTS[SEEDS["yang2007"]])
29
>>> CONTENTS[SEEDS["corvino2024"]][0]
('Figure 1.1', 'Compass walker with swing-leg dynamics')
"""

from __future__ import annotations

#: Short key -> seed file name.
SEEDS: dict[str, str] = {
    "khazenifard2017": "000_a4ab134156a9ec65.txt",
    "yang2007": "001_3a8d4396c689bdcf.txt",
    "corvino2024": "002_26688ff494ff2a84.txt",
}

_NOISE = ("normal", "uniform", "lognormal")


def _khazenifard() -> tuple[tuple[str, str], ...]:
    figs = [
        ("Figure 1", "Yule-Walker estimation, normal noise"),
        ("Figure 2", "Yule-Walker estimation, uniform noise"),
        ("Figure 3", "Yule-Walker estimation, lognormal noise"),
        ("Figure 4", "Yule-Walker estimation, normal noise, several Floquet multipliers"),
        ("Figure 5", "Burg estimation, normal noise"),
        ("Figure 6", "Burg estimation, uniform noise"),
        ("Figure 7", "Burg estimation, lognormal noise"),
        ("Figure 8", "Burg estimation, normal noise, several Floquet multipliers"),
        ("Figure 9", "Ahn estimation, normal noise"),
        ("Figure 10", "Ahn estimation, uniform noise"),
        ("Figure 11", "Ahn estimation, lognormal noise"),
    ]
    n = 12
    for left in ("Yule-Walker", "Burg"):
        for noise in _NOISE:
            for k in ("first", "second"):
                figs.append((f"Figure {n}", f"{left} vs VAAH, {noise} noise, {k} eigenvalue"))
                n += 1
    figs.append(("Figure 24", "The walking model in the sagittal plane"))
    # as the list of figures spells them (its order and its captions 33-36 are garbled)
    for number, left, stat, noise in (
        (25, "Yule-Walker", "mean", "normal"), (26, "Yule-Walker", "maximum", "normal"),
        (27, "Yule-Walker", "maximum", "lognormal"), (28, "Yule-Walker", "maximum", "uniform"),
        (29, "Yule-Walker", "mean", "uniform"), (30, "Yule-Walker", "mean", "lognormal"),
        (31, "Burg", "mean", "normal"), (32, "Burg", "maximum", "normal"),
        (33, "Burg", "mean", "uniform"), (34, "Burg", "mean (as captioned)", "uniform"),
        (35, "Burg", "mean (as captioned)", "uniform"), (36, "Burg", "mean (as captioned)",
                                                          "uniform"),
    ):
        figs.append((f"Figure {number}", f"Walking model: {left} vs VAAH, {stat} of the "
                     f"multipliers, {noise} noise"))
    figs += [
        ("Figure 37", "Yule-Walker vs Ahn, normal noise"),
        ("Figure 38", "Yule-Walker vs Ahn, uniform noise"),
        ("Figure 39", "Yule-Walker vs Ahn, lognormal noise"),
        ("Figure 40", "Walking model: VAAH, mean of the multipliers, higher normal noise"),
        ("Figure 41", "Walking model: VAAH, maximum of the multipliers, higher normal noise"),
    ]
    tables = [
        ("Table 1", "Bias of one-dimensional estimators, normal noise"),
        ("Table 2", "Bias of one-dimensional estimators, uniform noise"),
        ("Table 3", "Bias of one-dimensional estimators, lognormal noise (captioned uniform)"),
        ("Table 4", "Bias of two-dimensional estimators, normal noise"),
        ("Table 5", "Bias of two-dimensional estimators, uniform noise"),
        ("Table 6", "Bias of two-dimensional estimators, lognormal noise"),
        ("Table 7", "Bias of estimators on walking-model data, normal noise"),
        ("Table 8", "Bias of estimators on walking-model data, uniform noise"),
        ("Table 9", "Bias of estimators on walking-model data, lognormal noise"),
    ]
    return tuple(tables + figs)


_YANG = (
    ("Table 3.1", "Signs of Delta_1, Delta_2 and Delta_3 in each sub-region"),
    ("Table 3.2", "Control bounds satisfying the gravity and the friction constraints"),
    ("Table 3.3", "Physical parameters"),
    ("Table 3.4", "Summary of the control bounds satisfying all three constraints"),
    ("Table 4.1", "Physical parameters and control gains"),
    ("Table 5.1", "The minimum number of parameters N_p"),
    ("Table 5.2", "Lyapunov exponents, local linear map, 2-D embedding"),
    ("Table 5.3", "Lyapunov exponents, 5-D local linear map"),
    ("Table 5.4", "Lyapunov exponents, second-order map, 2-D embedding"),
    ("Figure 2.1", "Orthonormalization of two vectors"),
    ("Figure 2.2", "The image of the unit circle under a 2x2 matrix"),
    ("Figure 2.3", "The ellipse associated with a matrix"),
    ("Figure 3.1", "Simplified bipedal model"),
    ("Figure 3.2", "Effects of the friction coefficient on the controllable regions"),
    ("Figure 3.3", "Effects of the friction coefficient on the range of control torques"),
    ("Figure 3.4", "Effects of the foot-link length on the controllable regions"),
    ("Figure 3.5", "Effects of the foot-link length on the range of control torques"),
    ("Figure 3.6", "Effects of the centre-of-mass position on the controllable regions"),
    ("Figure 3.7", "Effects of the centre-of-mass position on the range of control torques"),
    ("Figure 4.1", "Block diagram of the control system"),
    ("Figure 4.2", "Conventional PD vs PD-based switching state feedback control"),
    ("Figure 4.3", "Stability regions by Lyapunov exponents and from Pai and Patton (1997)"),
    ("Figure 4.4", "Simulated motion of S_1 in Figure 4.3"),
    ("Figure 4.5", "Simulated motion of D_3 in Figure 4.3"),
    ("Figure 4.6", "Stability region"),
    ("Figure 5.1", "Simulation results using PD-based switching state feedback control"),
    ("Figure 5.2", "Lyapunov exponents calculated from the mathematical model"),
    ("Figure 5.3", "Lyapunov spectrum, first-order map, 5-D embedding"),
    ("Figure 5.4", "Lyapunov exponents, second-order map, 2-D embedding"),
)

_CORVINO = (
    ("Figure 1.1", "Compass walker with swing-leg dynamics"),
    ("Figure 1.2", "Inverted pendulum model"),
    ("Figure 2.1", "Inverted spherical pendulum"),
    ("Figure 2.2", "Coordinate system alternating with the stance foot"),
    ("Figure 3.1", "Unstable trajectory of the constant step width/length controller"),
    ("Figure 3.2", "Constant offset controller: stable bundle, unviable trajectory"),
    ("Figure 3.3", "Positional controller: stable (k = 0.101) and unstable (k = 0.193) bundles"),
    ("Figure 3.4", "Numerical and analytical eigenvalues of the positional controller"),
    ("Figure 3.5", "Recovery basin of the constant offset controller"),
    ("Figure 3.6", "Recovery basin of the positional controller"),
)

#: Seed file name -> ((item, short caption), ...).
CONTENTS: dict[str, tuple[tuple[str, str], ...]] = {
    SEEDS["khazenifard2017"]: _khazenifard(),
    SEEDS["yang2007"]: _YANG,
    SEEDS["corvino2024"]: _CORVINO,
}
