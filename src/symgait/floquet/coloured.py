"""Correlated (coloured) noise: section 4.3 of Khazenifard (2017), simulated and in closed form.

The thesis assumes the noise added each cycle is uncorrelated from cycle to
cycle and leaves "correlated or anti-correlated noise" open (4.3).  Two AR(1)
models of known correlation ``rho``:

``kind="process"``
    the noise added each cycle is AR(1):
    ``X_{k+1} = J X_k + U_{k+1}``, ``U_{k+1} = rho U_k + E_{k+1}``, ``Cov E = cov``;
``kind="measurement"``
    the strides are observed with AR(1) measurement noise:
    ``Y_k = X_k + V_k``, ``V_{k+1} = rho V_k + W_{k+1}``, ``Cov W = ratio * cov``,
    with ``X`` the thesis's map (2.8) driven by white noise of covariance ``cov``.

Every estimator of the package converges to the same probability limit,
the lag-one regression of the observed series, ``Gamma_1 Gamma_0^{-1}``
(:func:`coloured_plim`, from the stationary covariance of the augmented state by the
discrete Lyapunov equation).  In 1-D it is ``(lambda + rho)/(1 + lambda rho)``
for process noise and ``(lambda gamma_x + rho gamma_v)/(gamma_x + gamma_v)``
for measurement noise (``khazenifard2017:D.plim_coloured_*``, derived in
SymPy).  The Ahn/VAAH adjustments are ``O(1/M)``: they do not remove a bias
that does not vanish with ``M``.

Examples
--------
>>> round(float(coloured_plim(0.5, 1.0, rho=0.5)[0, 0]), 12)          # (0.5 + 0.5) / (1 + 0.25)
0.8
>>> Y = simulate_coloured(0.5, 40, 3, rho=0.5, seed=1)
>>> Y.shape
(3, 40, 1)
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from symgait.errors import InputError, require_choice, require_range
from symgait.floquet.estimators import estimate_multipliers
from symgait.floquet.montecarlo import (
    NOISES,
    as_jacobian,
    cell_seed,
    scale_noise,
    standard_noise,
    summary_estimates,
    true_multipliers,
)
from symgait.floquet.var_bias import stationary_covariance_batch

KINDS = ("process", "measurement")


def _cov(cov: float | Sequence | None, d: int) -> np.ndarray:
    C = np.eye(d) if cov is None else np.atleast_2d(np.asarray(cov, dtype=float))
    return C[0, 0] * np.eye(d) if C.shape == (1, 1) and d > 1 else C


def augmented(J: float | Sequence, cov: float | Sequence | None, *, rho: float,
              kind: str = "process", ratio: float = 1.0
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """State space ``z_{k+1} = A z_k + w``, ``Cov w = W``, observation ``y = C z`` of the model.

    Parameters
    ----------
    J : float or array_like
        The map's multiplier or ``(d, d)`` Jacobian.
    cov : float or array_like or None
        Covariance of the map's innovations (None: identity; a scalar is used
        on the diagonal).
    rho : float
        Correlation of the AR(1) noise.
    kind : {"process", "measurement"}, optional
        Noise model (module docstring).
    ratio : float, optional
        Measurement innovations' covariance as a multiple of ``cov``.

    Returns
    -------
    A, W : numpy.ndarray
        Shape ``(2d, 2d)``: transition and innovation covariance of the
        augmented state ``z = (x, noise)``.
    C : numpy.ndarray
        Shape ``(d, 2d)``: the observed strides ``y = C z``.

    Raises
    ------
    InputError
        If ``kind`` is not one of :data:`KINDS`.

    Examples
    --------
    >>> A, W, C = augmented(0.5, 1.0, rho=0.3, kind="measurement", ratio=2.0)
    >>> A.tolist(), W.tolist(), C.tolist()
    ([[0.5, 0.0], [0.0, 0.3]], [[1.0, 0.0], [0.0, 2.0]], [[1.0, 1.0]])
    """
    Jm = as_jacobian(J)
    d = Jm.shape[0]
    G = _cov(cov, d)
    eye, zero = np.eye(d), np.zeros((d, d))
    require_choice("kind", kind, KINDS)
    if kind == "process":
        A = np.block([[Jm, rho * eye], [zero, rho * eye]])
        W = np.block([[G, G], [G, G]])          # x and u are driven by the same innovation
        C = np.hstack([eye, zero])
    else:
        A = np.block([[Jm, zero], [zero, rho * eye]])
        W = np.block([[G, zero], [zero, ratio * G]])
        C = np.hstack([eye, eye])
    return A, W, C


def coloured_plim(J: float | Sequence, cov: float | Sequence | None = None, *, rho: float,
         kind: str = "process", ratio: float = 1.0) -> np.ndarray:
    """Probability limit ``Gamma_1 Gamma_0^{-1}`` (``(d, d)``) of every estimator, coloured noise.

    ``Gamma_0 = C P C^T``, ``Gamma_1 = C A P C^T`` with ``P`` the stationary
    covariance of the augmented state (:func:`augmented`).

    Parameters
    ----------
    J : float or array_like
        The map's multiplier or Jacobian (stable).
    cov : float or array_like, optional
        Covariance of the innovations of the map (default identity).
    rho : float
        Correlation of the AR(1) noise, in (-1, 1).
    kind : {"process", "measurement"}
        Noise added each cycle, or measurement noise on the strides.
    ratio : float
        Measurement innovations' covariance as a multiple of ``cov``.

    Returns
    -------
    numpy.ndarray
        The limit of YW (3.1), Burg (3.3), LS (S1), Ahn (3.7) and VAAH, ``(d, d)``.

    Examples
    --------
    >>> round(float(coloured_plim(0.8, rho=0.0, kind="measurement", ratio=1.0)[0, 0]), 4)
    0.5882
    """
    require_range("rho", rho, -1.0, 1.0)
    A, W, C = augmented(J, cov, rho=rho, kind=kind, ratio=ratio)
    if np.max(np.abs(np.linalg.eigvals(A))) >= 1:
        raise InputError("J", J, "must be stable (all |multipliers| < 1)")
    P = stationary_covariance_batch(A, W)
    g0 = C @ P @ C.T
    g1 = C @ A @ P @ C.T
    return np.linalg.solve(g0.T, g1.T).T


def simulate_coloured(J: float | Sequence, M: int, reps: int, *, rho: float,
                      kind: str = "process", ratio: float = 1.0, noise: str = "normal",
                      cov: float | Sequence | None = None,
                      seed: int | Sequence[int] | None = None,
                      rng: np.random.Generator | None = None) -> np.ndarray:
    """``reps`` stationary series ``(reps, M, d)`` of the coloured-noise model ``kind``.

    The innovations are the package's noise kinds (:func:`standard_noise`);
    the start is stationary (burn-in until ``max(rho(J), |rho|)^burn < 1e-12``).

    Parameters
    ----------
    J : float or array_like
        Multiplier or Jacobian (stable).
    M, reps : int
        Strides per series, series.
    rho : float
        Noise correlation, in (-1, 1).
    kind : {"process", "measurement"}
        Which model.
    ratio : float
        Measurement innovation covariance / ``cov``.
    noise : {"normal", "uniform", "lognormal"}
        Innovation distribution.
    cov : float or array_like, optional
        Covariance of the map's innovations.
    seed, rng
        Seed or generator.

    Returns
    -------
    numpy.ndarray
        Observed strides, ``(reps, M, d)``.

    Examples
    --------
    >>> simulate_coloured(0.5, 10, 2, rho=-0.3, kind="measurement", seed=0).shape
    (2, 10, 1)
    """
    from scipy.signal import lfilter

    from symgait.floquet.montecarlo import recursion

    require_range("rho", rho, -1.0, 1.0)
    require_choice("kind", kind, KINDS)
    Jm = as_jacobian(J)
    d = Jm.shape[0]
    G = _cov(cov, d)
    rho_all = max(float(np.max(np.abs(np.linalg.eigvals(Jm)))), abs(rho), 1e-3)
    if rho_all >= 1:
        raise InputError("J", J, "must be stable (all |multipliers| < 1)")
    burn = min(5000, int(math.ceil(math.log(1e-12) / math.log(rho_all))))
    rng = rng if rng is not None else np.random.default_rng(seed)
    T = M + burn
    L = np.linalg.cholesky(G)
    E = scale_noise(standard_noise(noise, (reps, T, d), rng), L)
    if kind == "process":
        U = lfilter([1.0], [1.0, -rho], E, axis=1)
        return recursion(Jm, U)[:, burn:]
    X = recursion(Jm, E)
    W = scale_noise(standard_noise(noise, (reps, T, d), rng), math.sqrt(ratio) * L)
    V = lfilter([1.0], [1.0, -rho], W, axis=1)
    return (X + V)[:, burn:]


@dataclass(frozen=True)
class ColouredRow:
    """Bias of one estimator at one ``M`` and noise correlation ``rho``."""

    kind: str
    rho: float
    method: str
    M: int
    k: int
    true: float
    plim: float           # the summary (multiplier / modulus) of the probability limit
    bias: float
    se: float

    def as_dict(self) -> dict:
        """Plain-JSON form."""
        return {f: getattr(self, f) for f in self.__dataclass_fields__}


def coloured_study(J: float | Sequence = 0.8, Ms: Sequence[int] = (10, 30, 100),
                   rhos: Sequence[float] = (-0.5, 0.0, 0.5), reps: int = 1000, *,
                   kind: str = "process", ratio: float = 1.0,
                   methods: Sequence[str] = ("yw", "burg", "ahn"), noise: str = "normal",
                   cov: float | Sequence | None = None, known_mean: bool = True,
                   seed: int = 2017) -> list[ColouredRow]:
    """Bias of each estimator under AR(1) noise of correlation ``rho``, beside the limit.

    Parameters
    ----------
    J : float or array_like, optional
        The true multiplier or ``(d, d)`` Jacobian (default 0.8).
    Ms : sequence of int, optional
        Strides per series.
    rhos : sequence of float, optional
        Noise correlations, each in (-1, 1).
    reps : int, optional
        Replications per cell (default 1000).
    kind : {"process", "measurement"}, optional
        Noise model.
    ratio : float, optional
        Measurement noise covariance as a multiple of ``cov``.
    methods : sequence of str, optional
        Estimators (keys of :data:`symgait.floquet.estimators.METHODS`).
    noise : {"normal", "uniform", "lognormal"}, optional
        Distribution of the innovations.
    cov : float or array_like, optional
        Innovation covariance (default identity).
    known_mean : bool, optional
        Estimate through the known fixed point (default True).
    seed : int, optional
        Base seed; each cell has its own stream (default 2017).

    Returns
    -------
    list of ColouredRow
        One row per rho, M, method and multiplier (decreasing modulus): the
        true value, the probability limit, the mean bias and its standard error.

    Examples
    --------
    >>> rows = coloured_study(0.5, Ms=(200,), rhos=(0.5,), reps=200, methods=("yw",))
    >>> r = rows[0]
    >>> round(r.plim, 3), abs(r.true + r.bias - r.plim) < 0.05
    (0.8, True)
    """
    Jm = as_jacobian(J)
    d = Jm.shape[0]
    truth = summary_estimates(true_multipliers(Jm), d)
    out: list[ColouredRow] = []
    for rho in rhos:
        lim = summary_estimates(true_multipliers(coloured_plim(Jm, cov, rho=rho, kind=kind,
                                                      ratio=ratio)), d)
        for M in Ms:
            key = (KINDS.index(kind), int(round(1000 * (rho + 1))), NOISES.index(noise), M)
            X = simulate_coloured(Jm, M, reps, rho=rho, kind=kind, ratio=ratio, noise=noise,
                                  cov=cov, rng=np.random.default_rng(cell_seed(seed, 43, *key)))
            for method in methods:
                E = summary_estimates(estimate_multipliers(X, method, known_mean=known_mean), d)
                mean, sd = E.mean(axis=0), E.std(axis=0, ddof=1)
                for k in range(d):
                    out.append(ColouredRow(kind, float(rho), method, int(M), k, float(truth[k]),
                                           float(lim[k]), float(mean[k] - truth[k]),
                                           float(sd[k] / math.sqrt(reps))))
    return out
