"""Dependence of the biases on the noise level: section 4.2 of Khazenifard (2017), linear maps.

The thesis repeats its study with the noise variance ``sigma_N^2`` changed
from 2 to 4 (covariance ``sigma_N^2 I``, normal noise) and concludes that
the methods do not depend on the noise level.  For the linear maps this is
exact, not statistical: every estimator is homogeneous of degree zero in the
data (``J_hat(c X) = J_hat(X)``) and the adjustments are functions of
estimates, so scaling the noise scales the strides and leaves every estimate
unchanged (:func:`scale_invariance`: identical estimates from the same
standardised draws, to rounding).

What the bias does depend on is the *shape* of the noise covariance: the
first-order bias of the multipliers involves ``G Gamma_0^{-1}``, which is
unchanged by ``G -> c G`` but not by changing one coordinate's noise
against another's (:func:`shape_study`; ``G = 4 I`` against ``diag(9, 1)``
and ``diag(1, 9)`` changes even the sign of the bias of ``|lambda_2|``).

Examples
--------
>>> rows = level_study(levels=(2.0, 4.0), Ms=(20,), reps=200)
>>> sorted({r.system for r in rows})
['1-D lambda=0.2', '1-D lambda=0.4', '1-D lambda=0.8', '2-D (3.15)']
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from symgait.floquet.estimators import estimate_multipliers
from symgait.floquet.montecarlo import (
    NOISES,
    as_jacobian,
    cell_seed,
    simulate,
    summary_estimates,
    true_multipliers,
)
from symgait.floquet.printed import NOISE_VARIANCES_4_2

J_3_15 = ((0.2, 0.01), (0.4, 0.85))
#: the systems of the level study: (label, J, methods)
SYSTEMS: tuple[tuple[str, object, tuple[str, ...]], ...] = (
    ("1-D lambda=0.2", 0.2, ("yw", "burg", "ahn")),
    ("1-D lambda=0.4", 0.4, ("yw", "burg", "ahn")),
    ("1-D lambda=0.8", 0.8, ("yw", "burg", "ahn")),
    ("2-D (3.15)", J_3_15, ("yw", "burg", "vaah")),
)


def scale_invariance(levels: Sequence[float] = (0.01, 2.0, 4.0, 100.0), M: int = 20,
                     reps: int = 200, seed: int = 5) -> float:
    """Largest change of any estimate when only the noise variance changes (same draws).

    Parameters
    ----------
    levels : sequence of float, optional
        Noise variances compared (the draws are the same, scaled).
    M : int, optional
        Strides per series (default 20).
    reps : int, optional
        Series per system (default 200).
    seed : int, optional
        Seed (default 5).

    Returns
    -------
    float
        The largest absolute change of any multiplier estimate over the systems
        of :data:`SYSTEMS` (0 up to rounding: the estimators are scale invariant).

    Examples
    --------
    >>> scale_invariance(reps=20) < 1e-10
    True
    """
    worst = 0.0
    for label, J, methods in SYSTEMS:
        ref = None
        for level in levels:
            X = simulate(J, M, reps, cov=level, seed=[seed, len(label)])
            est = np.stack([estimate_multipliers(X, m, known_mean=True) for m in methods])
            if ref is None:
                ref = est
            worst = max(worst, float(np.max(np.abs(est - ref))))
    return worst


@dataclass(frozen=True)
class LevelRow:
    """Bias of one estimator at two noise levels (independent streams) and their difference."""

    system: str
    method: str
    M: int
    k: int
    true: float
    levels: tuple[float, float]
    bias: tuple[float, float]
    se: tuple[float, float]

    @property
    def z(self) -> float:
        """Difference of the two biases in standard errors of the difference."""
        return (self.bias[1] - self.bias[0]) / math.hypot(*self.se)

    def as_dict(self) -> dict:
        """Plain-JSON form."""
        out = {f: getattr(self, f) for f in self.__dataclass_fields__}
        out["z"] = self.z
        return out


def level_study(levels: tuple[float, float] = NOISE_VARIANCES_4_2,
                Ms: Sequence[int] = (10, 20, 30, 40, 50, 60, 70, 80, 90, 100), reps: int = 1000,
                *, noise: str = "normal", seed: int = 2017) -> list[LevelRow]:
    """The section 4.2 study on the linear maps: Tables 1-6 design at two noise variances.

    Known fixed point, zero start, ``reps`` replications per cell, independent
    random streams per level.

    Parameters
    ----------
    levels : tuple of float, optional
        The two noise variances of section 4.2.
    Ms : sequence of int, optional
        Strides per series (default 10, 20, ..., 100).
    reps : int, optional
        Replications per cell (default 1000).
    noise : {"normal", "uniform", "lognormal"}, optional
        Noise distribution.
    seed : int, optional
        Seed (default 2017).

    Returns
    -------
    list of LevelRow
        One per system, ``M``, method and multiplier: the bias and its
        standard error at each level.

    Examples
    --------
    >>> rows = level_study(Ms=(20,), reps=50)
    >>> sorted({r.M for r in rows})
    [20]
    """
    out: list[LevelRow] = []
    for s, (label, J, methods) in enumerate(SYSTEMS):
        Jm = as_jacobian(J)
        d = Jm.shape[0]
        truth = summary_estimates(true_multipliers(Jm), d)
        for M in Ms:
            stats = []
            for q, level in enumerate(levels):
                X = simulate(Jm, M, reps, noise=noise, cov=level, rng=np.random.default_rng(
                    cell_seed(seed, 61, s, q, NOISES.index(noise), M)))
                per = {}
                for m in methods:
                    E = summary_estimates(estimate_multipliers(X, m, known_mean=True), d)
                    per[m] = (E.mean(axis=0) - truth, E.std(axis=0, ddof=1) / math.sqrt(reps))
                stats.append(per)
            for m in methods:
                for k in range(d):
                    out.append(LevelRow(label, m, int(M), k, float(truth[k]),
                                        (float(levels[0]), float(levels[1])),
                                        (float(stats[0][m][0][k]), float(stats[1][m][0][k])),
                                        (float(stats[0][m][1][k]), float(stats[1][m][1][k]))))
    return out


@dataclass(frozen=True)
class ShapeRow:
    """Simulated and first-order bias of the multiplier moduli under one noise covariance."""

    cov: tuple[float, ...]        # row-major entries of G
    M: int
    k: int
    true: float
    bias: float
    se: float
    first_order: float

    def as_dict(self) -> dict:
        """Plain-JSON form."""
        return {f: getattr(self, f) for f in self.__dataclass_fields__}


SHAPES: tuple[tuple[tuple[float, float], tuple[float, float]], ...] = (
    ((4.0, 0.0), (0.0, 4.0)), ((9.0, 0.0), (0.0, 1.0)), ((1.0, 0.0), (0.0, 9.0)))


def shape_study(Ms: Sequence[int] = (50, 100, 200), reps: int = 2000, *,
                shapes: Sequence = SHAPES, seed: int = 2017) -> list[ShapeRow]:
    """Bias of ``|lambda_k|`` of (3.15) (YW, known mean, stationary start) for noise shapes ``G``.

    Parameters
    ----------
    Ms : sequence of int, optional
        Strides per series (default 50, 100, 200).
    reps : int, optional
        Replications per cell (default 2000).
    shapes : sequence of 2 x 2 nested tuples, optional
        Noise covariances ``G`` (default :data:`SHAPES`).
    seed : int, optional
        Seed (default 2017).

    Returns
    -------
    list of ShapeRow
        One per shape, ``M`` and multiplier (k = 0, 1): the simulated bias with
        its standard error beside the first-order one.

    Examples
    --------
    >>> rows = shape_study(Ms=(100,), reps=200, shapes=SHAPES[:1])
    >>> [r.k for r in rows]
    [0, 1]
    """
    from symgait.floquet.eigvec import eigen_first_order

    Jm = as_jacobian(J_3_15)
    truth = np.abs(true_multipliers(Jm))
    out: list[ShapeRow] = []
    for s, G in enumerate(shapes):
        G = np.asarray(G, dtype=float)
        for M in Ms:
            X = simulate(Jm, M, reps, cov=G, start="stationary",
                         rng=np.random.default_rng(cell_seed(seed, 62, s, M)))
            E = np.abs(estimate_multipliers(X, "yw", known_mean=True))
            fo = eigen_first_order(Jm, G, M - 1, known_mean=True).bias[2:]
            for k in range(2):
                out.append(ShapeRow(tuple(G.ravel().tolist()), int(M), k, float(truth[k]),
                                    float(E[:, k].mean() - truth[k]),
                                    float(E[:, k].std(ddof=1) / math.sqrt(reps)),
                                    float(fo[k])))
    return out
