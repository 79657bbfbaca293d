"""Registered checks of the geometric facts of Figures 2.1-2.3 on random matrices."""

from __future__ import annotations

import math

import numpy as np

from symgait.verify.checks import CheckResult, check

MODEL = "lyapunov"
N_MATRICES = 50


def _matrices(seed: int = 2007) -> np.ndarray:
    return np.random.default_rng(seed).normal(size=(N_MATRICES, 2, 2))


@check(MODEL)
def figure_2_1_gram_schmidt():
    """Fig 2.1: (2.6) on random pairs: u orthonormal, and ||v_i|| = |R_ii| of Householder QR."""
    err_orth, err_r = 0.0, 0.0
    from symgait.lyapunov.geometry import gram_schmidt_2

    for a in _matrices():
        v1, v2, u1, u2 = gram_schmidt_2(a[:, 0], a[:, 1])
        U = np.column_stack([u1, u2])
        err_orth = max(err_orth, float(np.abs(U.T @ U - np.eye(2)).max()))
        r = np.abs(np.diag(np.linalg.qr(a)[1]))
        err_r = max(err_r, float(np.abs([np.linalg.norm(v1), np.linalg.norm(v2)] - r).max()
                                 / r.max()))
    return [CheckResult(f"{MODEL}.fig2_1.orthonormal", MODEL, f"{N_MATRICES} random pairs: "
                        "largest |U^T U - I| of the Gram-Schmidt frame", "0", "U^T U",
                        err_orth, 1e-12),
            CheckResult(f"{MODEL}.fig2_1.norms_are_R", MODEL, "largest relative difference of "
                        "||v_1||, ||v_2|| from |diag R| of LAPACK's Householder QR",
                        "||v_i||", "|R_ii|", err_r, 1e-12)]


@check(MODEL)
def figure_2_2_2_3_ellipse():
    """Figs 2.2/2.3: the image of the unit circle: semi-axes, their directions and the area."""
    from symgait.lyapunov.geometry import circle_image, polygon_area, singular_values_2x2

    e_axes, e_dir, e_area = 0.0, 0.0, 0.0
    for a in _matrices():
        s = singular_values_2x2(a)
        pts, rad = circle_image(a)
        e_axes = max(e_axes, float(np.abs([rad.max(), rad.min()] - s).max() / s[0]))
        far = pts[np.argmax(rad)] / rad.max()
        aat = a @ a.T  # the major semi-axis is an eigenvector of A A^T for sigma_1^2
        e_dir = max(e_dir, float(np.linalg.norm(aat @ far - s[0] ** 2 * far) / s[0] ** 2))
        e_area = max(e_area, abs(polygon_area(pts) - math.pi * s[0] * s[1])
                     / (math.pi * s[0] * s[1]))
    n = N_MATRICES
    return [CheckResult(f"{MODEL}.fig2_2.semi_axes", MODEL, f"{n} random 2x2 matrices: "
                        "largest and smallest radius of the image of 1e5 circle points vs the "
                        "closed-form singular values (relative; sampling error O(dt^2))",
                        "sigma_1, sigma_2",
                        "brute force", e_axes, 2e-7),
            CheckResult(f"{MODEL}.fig2_3.direction", MODEL, "the farthest image point is an "
                        "eigenvector of A A^T for sigma_1^2 (relative residual; the circle "
                        "is sampled at 2 pi/1e5)", "left singular vector", "brute force",
                        e_dir, 1e-4),
            CheckResult(f"{MODEL}.fig2_3.area", MODEL, "area of the image polygon vs "
                        "pi sigma_1 sigma_2 = pi |det A| (relative)", "pi sigma_1 sigma_2",
                        "shoelace", e_area, 1e-8)]
