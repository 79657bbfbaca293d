"""The geometric facts of Figures 2.1-2.3, computed independently of LAPACK's QR and SVD.

* Figure 2.1: Gram-Schmidt (2.6) turns ``dx_1, dx_2`` into orthogonal ``v_1, v_2`` and
  orthonormal ``u_1, u_2``; the exponents use ``||v_i||`` (the diagonal of R), not
  ``||u_i|| = 1`` (erratum ``yang2007:2.7``).
* Figure 2.2: the image of the unit circle under a 2x2 matrix ``A`` is an ellipse whose
  semi-axes are the singular values of ``A``.
* Figure 2.3: the semi-axes point along the left singular vectors and the area is
  ``pi |det A| = pi sigma_1 sigma_2``.

The closed form here (:func:`singular_values_2x2`) gives the roots of
``s^2 - ||A||_F^2 s + det(A)^2 = 0`` (the squared singular values) in a form free of
cancellation; the checks compare it with a brute-force sweep of the circle's image.

Examples
--------
>>> import numpy as np
>>> [round(float(s), 6) for s in singular_values_2x2(np.array([[3.0, 0.0], [0.0, -2.0]]))]
[3.0, 2.0]
"""

from __future__ import annotations

import math

import numpy as np


def gram_schmidt_2(dx1: np.ndarray, dx2: np.ndarray) -> tuple[np.ndarray, np.ndarray,
                                                              np.ndarray, np.ndarray]:
    """(2.6) for two vectors: ``v_1, v_2`` (orthogonalised) and ``u_1, u_2`` (normalised).

    Parameters
    ----------
    dx1, dx2 : ndarray
        Two linearly independent vectors of the same length.

    Returns
    -------
    tuple of ndarray
        ``(v1, v2, u1, u2)``.

    Examples
    --------
    >>> v1, v2, u1, u2 = gram_schmidt_2(np.array([2.0, 0.0]), np.array([1.0, 1.0]))
    >>> v2.tolist(), float(np.linalg.norm(u2))
    ([0.0, 1.0], 1.0)
    """
    v1 = np.asarray(dx1, float)
    u1 = v1 / np.linalg.norm(v1)
    v2 = np.asarray(dx2, float) - (np.asarray(dx2, float) @ u1) * u1
    return v1, v2, u1, v2 / np.linalg.norm(v2)


def singular_values_2x2(a: np.ndarray) -> np.ndarray:
    """Singular values of a 2x2 matrix in closed form (largest first).

    Parameters
    ----------
    a : ndarray
        A 2x2 matrix.

    Returns
    -------
    ndarray
        ``[sigma_1, sigma_2]``.

    Examples
    --------
    >>> np.round(singular_values_2x2(np.array([[1.0, 1.0], [0.0, 1.0]])), 6).tolist()
    [1.618034, 0.618034]
    """
    a = np.asarray(a, float)
    # sigma_1,2 = Q +- R with Q = |(a + d, c - b)| / 2, R = |(a - d, b + c)| / 2: the same
    # roots as s^2 - ||A||_F^2 s + det(A)^2 = 0, without its cancellation when they are close
    q = 0.5 * math.hypot(a[0, 0] + a[1, 1], a[1, 0] - a[0, 1])
    r = 0.5 * math.hypot(a[0, 0] - a[1, 1], a[1, 0] + a[0, 1])
    return np.array([q + r, abs(q - r)])


def circle_image(a: np.ndarray, n: int = 100_000) -> tuple[np.ndarray, np.ndarray]:
    """Points ``A (cos t, sin t)`` of the image of the unit circle and their radii.

    Parameters
    ----------
    a : ndarray
        A 2x2 matrix.
    n : int
        Number of points on the circle.

    Returns
    -------
    tuple of ndarray
        ``(points (n, 2), radii (n,))``.

    Examples
    --------
    >>> pts, rad = circle_image(np.diag([2.0, 0.5]), 8)
    >>> float(rad.max()), float(rad.min())
    (2.0, 0.5)
    """
    t = np.linspace(0.0, 2.0 * math.pi, n, endpoint=False)
    pts = np.column_stack([np.cos(t), np.sin(t)]) @ np.asarray(a, float).T
    return pts, np.hypot(pts[:, 0], pts[:, 1])


def polygon_area(pts: np.ndarray) -> float:
    """Area of a closed polygon (shoelace formula).

    Parameters
    ----------
    pts : ndarray
        ``(n, 2)`` vertices in order.

    Returns
    -------
    float

    Examples
    --------
    >>> polygon_area(np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float))
    1.0
    """
    x, y = pts[:, 0], pts[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))
