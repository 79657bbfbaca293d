"""Eigenvector directions of estimated Jacobians and first-order biases of eigen-quantities.

Section 5.2 of Khazenifard (2017) leaves the bias of the estimated
eigenvectors ("direction of Floquet multipliers") as future work.  Here:

* :func:`eigen_sorted`: eigenvalues (decreasing modulus, as the tables sort
  them) with their unit eigenvectors;
* :func:`direction_angles`: in 2-D, the direction of each eigenvector as an
  angle to the first axis in degrees, in ``(-90, 90]`` (a direction is
  defined modulo 180 degrees); NaN for a complex pair, which has no real
  direction;
* :func:`delta_method_bias`: the first-order bias of any smooth function
  ``f(J_hat)`` (an angle, a modulus): ``(g_f . b + tr(H_f Sigma)/2)/N`` with
  ``b`` the Nicholls-Pope bias matrix (:mod:`symgait.floquet.var_bias`) and
  ``Sigma = G kron Gamma_0^{-1}`` the asymptotic covariance of
  ``sqrt(N) vec(J_hat)`` (row-major ``vec``); gradient and Hessian by central
  differences (checked against the SymPy derivatives of
  ``khazenifard2017:D.eigvec_angle_*``);
* :func:`eigenvector_study`: simulated bias of the directions and moduli
  against ``M``.

VAAH (3.10)-(3.14) changes the eigenvalues of ``J_YW`` only: its Jacobian
``V diag(lambda + t) V^{-1}`` has exactly the eigenvectors of ``J_YW``, so it
cannot reduce their bias.  The first-order matrix correction
``J_YW - b(J_Burg)`` (``correction="first-order"``) changes them too.

Examples
--------
>>> import numpy as np
>>> J = np.array([[0.2, 0.01], [0.4, 0.85]])
>>> direction_angles(J).round(3)
array([ 89.127, -31.369])
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from symgait.floquet.estimators import as_series, estimate_jacobian
from symgait.floquet.montecarlo import NOISES, as_jacobian, cell_seed, simulate
from symgait.floquet.var_bias import first_order_bias, stationary_covariance

#: estimators of the study: (label, method, correction)
STUDY_METHODS: tuple[tuple[str, str, str], ...] = (
    ("yw", "yw", "thesis"), ("burg", "burg", "thesis"), ("vaah", "vaah", "thesis"),
    ("vaah-first-order", "vaah", "first-order"))


def eigen_sorted(J: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues ``(..., d)`` (decreasing modulus) and unit eigenvectors (columns).

    Parameters
    ----------
    J : array_like, shape (..., d, d)
        Jacobians (stacked).

    Returns
    -------
    eigenvalues : numpy.ndarray
        Complex, shape ``(..., d)``, by decreasing modulus (ties: real part,
        then imaginary part, decreasing).
    eigenvectors : numpy.ndarray
        Complex, shape ``(..., d, d)``; column ``j`` belongs to eigenvalue ``j``.

    Examples
    --------
    >>> import numpy as np
    >>> w, V = eigen_sorted(np.diag([0.2, -0.7]))
    >>> w.real.tolist(), np.abs(V[:, 0]).tolist()
    ([-0.7, 0.2], [0.0, 1.0])
    """
    w, V = np.linalg.eig(np.asarray(J, dtype=float))
    w = w.astype(complex)
    key = np.lexsort((-np.round(w.imag, 12), -np.round(w.real, 12), -np.round(np.abs(w), 12)),
                     axis=-1)
    return (np.take_along_axis(w, key, axis=-1),
            np.take_along_axis(V.astype(complex), key[..., None, :], axis=-1))


def wrap_angle(a: np.ndarray) -> np.ndarray:
    """Angles (degrees) as directions: reduced modulo 180 into ``[-90, 90)``.

    Parameters
    ----------
    a : array_like
        Angles [deg].

    Returns
    -------
    numpy.ndarray
        Same shape, in ``[-90, 90)``.

    Examples
    --------
    >>> wrap_angle(np.array([91.0, -179.0, 45.0])).tolist()
    [-89.0, 1.0, 45.0]
    """
    return (np.asarray(a, dtype=float) + 90.0) % 180.0 - 90.0


def direction_angles(J: np.ndarray) -> np.ndarray:
    """Direction of each eigenvector of 2 x 2 Jacobians, degrees ``(..., 2)``; NaN if complex.

    Parameters
    ----------
    J : array_like, shape (..., 2, 2)
        Jacobians (stacked).

    Returns
    -------
    numpy.ndarray
        Angle of the eigenvector of each eigenvalue (decreasing modulus) to the
        first axis, in ``[-90, 90)`` degrees (a direction is defined modulo 180).

    Examples
    --------
    >>> direction_angles(np.array([[0.5, 0.0], [0.0, 0.2]])).tolist()
    [0.0, -90.0]
    """
    J = np.asarray(J, dtype=float)
    if J.shape[-1] != 2:
        raise ValueError("direction angles are defined for d = 2")
    w, V = eigen_sorted(J)
    ang = wrap_angle(np.degrees(np.arctan2(V[..., 1, :].real, V[..., 0, :].real)))
    return np.where(np.abs(w.imag) > 0, np.nan, ang)


def eigen_quantities(J: np.ndarray) -> np.ndarray:
    """``(angle_1, angle_2, |lambda_1|, |lambda_2|)`` of 2 x 2 Jacobians, ``(..., 4)``.

    Parameters
    ----------
    J : array_like, shape (..., 2, 2)
        Jacobians (stacked).

    Returns
    -------
    numpy.ndarray
        Shape ``(..., 4)``: eigenvector angles [deg] then moduli, eigenvalues
        by decreasing modulus (angles NaN for complex eigenvalues).

    Examples
    --------
    >>> eigen_quantities(np.diag([0.2, -0.7])).tolist()
    [-90.0, 0.0, 0.7, 0.2]
    """
    w, _ = eigen_sorted(J)
    return np.concatenate([direction_angles(J), np.abs(w)], axis=-1)


def derivatives(f: Callable[[np.ndarray], np.ndarray], J: np.ndarray, h: float = 1e-4
                ) -> tuple[np.ndarray, np.ndarray]:
    """Gradient ``(n, k)`` and Hessian ``(n, n, k)`` of ``f`` (``(d, d) -> (k,)``) at ``J``.

    Central differences in the ``n = d*d`` row-major entries (error ``O(h^2)``).

    Parameters
    ----------
    f : callable
        Maps a ``(d, d)`` array to a ``(k,)`` array (or a scalar).
    J : array_like, shape (d, d)
        Where the derivatives are taken.
    h : float, optional
        Step of the central differences (default 1e-4).

    Returns
    -------
    gradient : numpy.ndarray
        Shape ``(n, k)``.
    hessian : numpy.ndarray
        Shape ``(n, n, k)``, symmetric in its first two axes.

    Examples
    --------
    >>> import numpy as np
    >>> g, H = derivatives(lambda J: np.array([J[0, 0] * J[1, 1]]), np.eye(2))
    >>> g[:, 0].round(6).tolist(), round(float(H[0, 3, 0]), 6)
    ([1.0, 0.0, 0.0, 1.0], 1.0)
    """
    J = np.asarray(J, dtype=float)
    p = J.ravel()
    n = p.size
    E = np.eye(n) * h

    def F(v: np.ndarray) -> np.ndarray:
        return np.atleast_1d(np.asarray(f(v.reshape(J.shape)), dtype=float))

    k = F(p).size
    grad = np.empty((n, k))
    hess = np.empty((n, n, k))
    for a in range(n):
        grad[a] = (F(p + E[a]) - F(p - E[a])) / (2 * h)
        for b in range(a, n):
            hess[a, b] = hess[b, a] = (F(p + E[a] + E[b]) - F(p + E[a] - E[b])
                                       - F(p - E[a] + E[b]) + F(p - E[a] - E[b])) / (4 * h * h)
    return grad, hess


@dataclass(frozen=True)
class DeltaBias:
    """First-order bias of ``f(J_hat)`` and the pieces it is made of.

    Examples
    --------
    >>> DeltaBias(np.zeros(1), np.zeros((1, 1)), 9).N
    9
    """

    bias: np.ndarray        # (k,) first-order bias over N pairs
    gradient: np.ndarray    # (n, k): the linear term, also a control variate for simulation
    N: int


def delta_method_bias(f: Callable[[np.ndarray], np.ndarray], J: np.ndarray, cov: np.ndarray,
                      N: int, *, known_mean: bool, h: float = 1e-4) -> DeltaBias:
    """First-order bias of ``f(J_hat)`` for the least-squares ``J_hat`` over ``N`` pairs.

    Parameters
    ----------
    f : callable
        ``(d, d) -> (k,)``, smooth at ``J``.
    J : array_like
        The true Jacobian (stable).
    cov : float or array_like
        Noise covariance.
    N : int
        Stride pairs (``M - 1``).
    known_mean : bool
        Through the known fixed point (else mean removed).
    h : float
        Finite-difference step.

    Returns
    -------
    DeltaBias
        ``bias`` (``(k,)``), the ``gradient`` (``(d*d, k)``) and ``N``.

    ``(g_f . vec(b) + tr(H_f Sigma) / 2) / N``: ``b`` from
    :func:`~symgait.floquet.var_bias.first_order_bias`,
    ``Sigma = cov kron Gamma_0^{-1}`` (``khazenifard2017:D.delta_method_bias``).  Valid while the
    spread of ``J_hat`` is small against the distance to where ``f`` is not
    smooth (a modulus near zero, coinciding eigenvalues).

    Examples
    --------
    >>> import numpy as np
    >>> d = delta_method_bias(lambda J: np.array([J[0, 0]]), np.array([[0.5]]), np.eye(1), 10,
    ...                       known_mean=True)
    >>> round(float(d.bias[0]), 10)          # the 1-D law -2 lambda / N
    -0.1
    """
    J = as_jacobian(J)
    G = np.asarray(cov, dtype=float) * np.ones((1, 1)) if np.ndim(cov) == 0 else np.asarray(
        cov, dtype=float)
    b = first_order_bias(J, G, N, known_mean=known_mean).ravel() * N
    Sigma = np.kron(G, np.linalg.inv(stationary_covariance(J, G)))
    grad, hess = derivatives(f, J, h)
    second = 0.5 * np.einsum("abk,ab->k", hess, Sigma)
    return DeltaBias((grad.T @ b + second) / N, grad, int(N))


def eigen_first_order(J: np.ndarray, cov: np.ndarray, N: int, *, known_mean: bool) -> DeltaBias:
    """First-order bias of ``(angle_1, angle_2, |lambda_1|, |lambda_2|)`` of a 2-D map.

    Parameters
    ----------
    J : array_like, shape (2, 2)
        The true Jacobian (stable, real distinct eigenvalues).
    cov : float or array_like
        Noise covariance.
    N : int
        Stride pairs (``M - 1``).
    known_mean : bool
        Through the known fixed point (else mean removed).

    Returns
    -------
    DeltaBias
        ``bias`` of shape ``(4,)`` for (angle_1 [deg], angle_2 [deg],
        ``|lambda_1|``, ``|lambda_2|``), and its gradient.

    Examples
    --------
    >>> b = eigen_first_order(np.diag([0.8, 0.3]), np.eye(2), 49, known_mean=True)
    >>> b.bias.shape
    (4,)
    """
    return delta_method_bias(eigen_quantities, J, cov, N, known_mean=known_mean)


@dataclass(frozen=True)
class EigenRow:
    """Simulated bias of one eigen-quantity for one estimator and ``M``."""

    method: str
    M: int
    quantity: str         # "angle_1", "angle_2" (degrees), "modulus_1", "modulus_2"
    true: float
    bias: float           # mean over replications with a real direction
    se: float
    mean_abs_error: float
    first_order: float    # the stationary-start first-order prediction for yw/burg
    complex_fraction: float

    def as_dict(self) -> dict:
        """Plain-JSON form."""
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


QUANTITIES = ("angle_1", "angle_2", "modulus_1", "modulus_2")


def eigenvector_study(J: Sequence = ((0.2, 0.01), (0.4, 0.85)), Ms: Sequence[int] = (10, 20, 50),
                      reps: int = 1000, *, noise: str = "normal", cov: float | Sequence = 4.0,
                      known_mean: bool = True, start: str = "zero", seed: int = 2017,
                      methods: Sequence[tuple[str, str, str]] = STUDY_METHODS
                      ) -> list[EigenRow]:
    """Bias of eigenvector directions and eigenvalue moduli against ``M`` (2-D maps).

    Parameters
    ----------
    J : array_like
        The 2 x 2 map (default (3.15)).
    Ms : sequence of int
        Strides per series.
    reps : int
        Replications per ``M``.
    noise : {"normal", "uniform", "lognormal"}
        Noise distribution.
    cov : float or array_like
        Noise covariance.
    known_mean : bool
        Through the known fixed point.
    start : {"zero", "stationary"}
        Start-up of the series.
    seed : int
        Seed.
    methods : sequence of (label, method, correction)
        Estimators.

    Returns
    -------
    list of EigenRow
        One per method, ``M`` and quantity (two angles, two moduli).

    The default is the Tables 4-6 design (map (3.15), covariance ``4 I``,
    known fixed point, zero start).  Replications whose estimate has a complex
    pair have no direction; angle statistics are over the others and
    ``complex_fraction`` says how many were left out.

    Examples
    --------
    >>> rows = eigenvector_study(Ms=(50,), reps=200, methods=(("yw", "yw", "thesis"),))
    >>> sorted({r.quantity for r in rows})
    ['angle_1', 'angle_2', 'modulus_1', 'modulus_2']
    """
    Jm = as_jacobian(J)
    if Jm.shape != (2, 2):
        raise ValueError("the eigenvector study is for 2 x 2 maps")
    G = float(cov) * np.eye(2) if np.ndim(cov) == 0 else np.asarray(cov, dtype=float)
    truth = eigen_quantities(Jm)
    out: list[EigenRow] = []
    for M in Ms:
        X = simulate(Jm, M, reps, noise=noise, cov=G, start=start,
                     rng=np.random.default_rng(cell_seed(seed, 52, NOISES.index(noise), M)))
        fo = eigen_first_order(Jm, G, M - 1, known_mean=known_mean).bias
        for label, method, corr in methods:
            Q = eigen_quantities(estimate_jacobian(as_series(X), method, known_mean=known_mean,
                                                   correction=corr))
            err = Q - truth
            err[..., :2] = wrap_angle(err[..., :2])
            real = np.isfinite(err[:, 0])
            for q, name in enumerate(QUANTITIES):
                e = err[real, q] if q < 2 else err[:, q]
                sd = float(e.std(ddof=1)) if e.size > 1 else float("nan")
                out.append(EigenRow(label, int(M), name, float(truth[q]), float(e.mean()),
                                    sd / np.sqrt(max(e.size, 1)), float(np.abs(e).mean()),
                                    float(fo[q]), float(1 - real.mean())))
    return out


def multiplier_bias(J: object, cov: object = 1.0, M: int = 100, *,
                    known_mean: bool = True) -> np.ndarray:
    """First-order bias of each multiplier modulus of the least-squares/Yule-Walker estimate.

    The delta method on ``|lambda_k|(J)`` (:func:`delta_method_bias`), the
    per-eigenvalue bias law that VAAH (3.14) approximates by the 1-D (3.6).
    Valid when the moduli are distinct and the spread of the estimate is
    small against them (long series; a modulus near zero is biased upward).

    Parameters
    ----------
    J : float or array_like
        The true multiplier or Jacobian ``(d, d)`` (stable).
    cov : float or array_like
        Covariance of the noise added each stride.
    M : int
        Strides per record (``N = M - 1`` pairs).
    known_mean : bool
        Estimation through the known fixed point (else with the mean removed).

    Returns
    -------
    numpy.ndarray
        ``E|lambda_hat_k| - |lambda_k|`` to first order, by decreasing modulus.

    Examples
    --------
    >>> multiplier_bias(0.5, 1.0, 11).round(6)            # the 1-D law -2 lambda / N
    array([-0.1])
    >>> multiplier_bias([[0.2, 0.01], [0.4, 0.85]], 4.0, 400).round(5)
    array([-0.00493, -0.00202])
    """
    from symgait.errors import require_int

    Jm = as_jacobian(J)
    M = require_int("M", M, 3)
    G = float(cov) * np.eye(Jm.shape[0]) if np.ndim(cov) == 0 else np.asarray(cov, float)
    return delta_method_bias(lambda A: np.abs(eigen_sorted(A)[0]), Jm, G, M - 1,
                             known_mean=known_mean).bias
