"""Independent referees of the time-series methods: exact spectra and peer libraries.

* :func:`truth_spectrum`: the Lyapunov spectrum of a :class:`~symgait.lyapunov.systems.System`
  from its exact Jacobians: for maps, the product of the closed-form Jacobians
  along an ensemble of orbits accumulated by QR (vectorised over the
  ensemble); for flows, Benettin's method on the variational equations of
  the SymPy right-hand side (:func:`symgait.lyapunov.spectrum.benettin`, RK4
  with CasADi's exact Jacobian).
* :func:`nolds_lyap_e`, :func:`nolds_lyap_r`: the peer library nolds, imported
  around nolds 0.6.3's broken ``datasets`` module.

Examples
--------
>>> from symgait.lyapunov.systems import SYSTEMS
>>> [round(v, 2) for v in truth_spectrum(SYSTEMS["henon"], n=20000)]
[0.42, -1.62]
"""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np


def map_spectrum(system: Any, n: int = 200_000, ensemble: int = 200, seed: int = 1) -> list[float]:
    """Exact-Jacobian QR spectrum of a map over ``ensemble`` orbits of ``n / ensemble`` steps.

    Each orbit starts from a point of one long orbit (so on the attractor)
    and discards 50 steps while its frame converges.

    Parameters
    ----------
    system : System
        A map (``kind == "map"``) with vectorised ``step``, ``jacobian``, ``orbit``.
    n : int, optional
        Total Jacobians averaged (default 2e5), split over the ensemble.
    ensemble : int, optional
        Number of orbits (default 200).
    seed : int, optional
        Seed of the random initial frames (default 1).

    Returns
    -------
    list of float
        The ``dim`` exponents per iteration, largest first.

    Examples
    --------
    >>> from symgait.lyapunov.systems import SYSTEMS
    >>> [round(v, 1) for v in map_spectrum(SYSTEMS["henon"], n=20000)]
    [0.4, -1.6]
    """
    step, jac = system.step, system.jacobian
    d = system.dim
    m = max(int(n) // ensemble, 1)
    X = system.orbit(ensemble * 37)[::37].copy()
    rng = np.random.default_rng(seed)
    Q = np.linalg.qr(rng.standard_normal((ensemble, d, d)))[0]
    acc = np.zeros((ensemble, d))
    for k in range(m + 50):
        J = jac(X)
        if d == 1:
            r = np.abs(J[:, 0, 0])[:, None]
            logs = np.log(np.maximum(r, np.finfo(float).tiny))
        else:
            q, r = np.linalg.qr(J @ Q)
            s = np.sign(np.diagonal(r, axis1=1, axis2=2))
            s[s == 0] = 1
            Q = q * s[:, None, :]
            logs = np.log(np.maximum(np.abs(np.diagonal(r, axis1=1, axis2=2)),
                                     np.finfo(float).tiny))
        if k >= 50:
            acc += logs
        X = step(X)
    lam = acc.mean(axis=0) / m
    return sorted((float(v) for v in lam), reverse=True)


@functools.lru_cache(maxsize=32)
def _flow_truth(name: str, duration: float) -> tuple[float, ...]:
    from symgait.lyapunov.spectrum import benettin
    from symgait.lyapunov.systems import SYSTEMS

    s = SYSTEMS[name]
    syms, exprs = s.rhs()
    x0 = s.orbit(1)[0]
    res = benettin(exprs, syms, tuple(float(v) for v in x0), h=s.h, duration=duration,
                   transient=min(100.0, duration / 10))
    return tuple(float(v) for v in res.exponents)


def truth_spectrum(system: Any, n: int | None = None) -> list[float]:
    """The exact-Jacobian spectrum of ``system``, largest first (per sample time unit).

    Maps: per iteration; flows: per unit time (``n`` samples of ``dt`` set
    the averaging time, default 2e5 samples' worth, 2000 to 20000 time units).

    Parameters
    ----------
    system : System
    n : int, optional
        Jacobians (maps) or samples' worth of time (flows) averaged.

    Returns
    -------
    list of float

    Examples
    --------
    >>> from symgait.lyapunov.systems import SYSTEMS
    >>> round(truth_spectrum(SYSTEMS["logistic"], n=20000)[0], 2)  # ln 2
    0.69
    """
    if system.kind == "map":
        return map_spectrum(system, n=n or 200_000)
    duration = min(max(2000.0, (n or 200_000) * system.dt), 20000.0)
    return list(_flow_truth(system.name, float(duration)))


def _nolds_measures() -> Any:
    try:
        import nolds.measures as mod
        from nolds import lyap_e  # noqa: F401 - the import that fails on nolds 0.6.3
        return mod
    except Exception:  # noqa: BLE001 - the known import failure of nolds 0.6.3
        import importlib.util
        import sys
        from pathlib import Path

        spec = importlib.util.find_spec("nolds")
        if spec is None or spec.origin is None:
            raise
        name = "_symgait_nolds_measures"
        if name not in sys.modules:
            mspec = importlib.util.spec_from_file_location(
                name, Path(spec.origin).parent / "measures.py")
            mod = importlib.util.module_from_spec(mspec)
            assert mspec.loader is not None
            mspec.loader.exec_module(mod)
            sys.modules[name] = mod
        return sys.modules[name]


def nolds_lyap_e(x: np.ndarray, **kwargs: Any) -> np.ndarray:
    """``nolds.lyap_e`` (Eckmann et al.): its spectrum, largest first.

    nolds 0.6.3 fails to import on Python 3.11 (its ``datasets`` module
    clashes with its data directory); its ``measures`` module is loaded
    directly when that happens.

    Parameters
    ----------
    x : array_like
        1-D series.
    **kwargs
        Passed to ``nolds.lyap_e`` (``emb_dim``, ``matrix_dim``, ``tau``, ...).

    Returns
    -------
    numpy.ndarray
        Its exponents (per sample), largest first.

    Raises
    ------
    ImportError
        If nolds is not installed (the ``bench`` extra).
    """
    lam = np.asarray(_nolds_measures().lyap_e(np.asarray(x, dtype=float), **kwargs))
    return np.sort(lam)[::-1]


def nolds_lyap_r(x: np.ndarray, **kwargs: Any) -> float:
    """``nolds.lyap_r`` (Rosenstein et al.), least-squares line fit (no scikit-learn needed).

    Parameters
    ----------
    x : array_like
        1-D series.
    **kwargs
        Passed to ``nolds.lyap_r`` (``fit`` defaults to ``"poly"``).

    Returns
    -------
    float
        Its largest exponent (per sample).

    Raises
    ------
    ImportError
        If nolds is not installed (the ``bench`` extra).
    """
    import warnings

    kwargs.setdefault("fit", "poly")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return float(_nolds_measures().lyap_r(np.asarray(x, dtype=float), **kwargs))


def relative_error(est: float, truth: float, scale: float | None = None) -> float:
    """``|est - truth| / |truth|``, or ``/ scale`` when given (lambda_1 for a zero exponent).

    Parameters
    ----------
    est, truth : float
        Estimate and true value.
    scale : float, optional
        Denominator instead of ``|truth|``.

    Returns
    -------
    float
        The relative error; ``inf`` when ``est`` is not finite (a zero
        denominator is replaced by 1e-300).

    Examples
    --------
    >>> relative_error(0.45, 0.5), relative_error(0.1, 0.0, scale=0.9)
    (0.09999999999999998, 0.1111111111111111)
    """
    den = abs(truth) if scale is None else abs(scale)
    return abs(est - truth) / max(den, 1e-300) if math.isfinite(est) else math.inf


def _flow_jacobian_numpy(system: Any):
    """``(f, Df)`` of a flow as vectorised NumPy functions (SymPy ``lambdify``)."""
    import sympy as sp

    syms, exprs = system.rhs()
    f = sp.lambdify([syms], list(exprs), "numpy")
    df = sp.lambdify([syms], sp.Matrix(exprs).jacobian(sp.Matrix(syms)).tolist(), "numpy")
    n = len(syms)

    def field(X: np.ndarray) -> np.ndarray:
        out = f(X.T)
        return np.stack([np.broadcast_to(np.asarray(v, dtype=float), X.shape[:1]) for v in out],
                        axis=1)

    def jac(X: np.ndarray) -> np.ndarray:
        rows = df(X.T)
        J = np.empty((X.shape[0], n, n))
        for i in range(n):
            for j in range(n):
                J[:, i, j] = np.broadcast_to(np.asarray(rows[i][j], dtype=float), X.shape[:1])
        return J

    return field, jac


def tangent_maps(system: Any, orbit: np.ndarray, steps: int = 1) -> np.ndarray:
    """Exact Jacobians of the map from ``orbit[i]`` to ``orbit[i + steps]``, for every ``i``.

    Maps: products of the closed-form Jacobians.  Flows: the variational
    equations ``Phi' = Df(x) Phi`` integrated by RK4 (the system's step)
    from each sample, vectorised over the samples.

    Parameters
    ----------
    system : System
        The map or flow the orbit belongs to.
    orbit : numpy.ndarray
        Shape ``(n, d)``: consecutive samples of ``system`` (``n > steps``).
    steps : int, optional
        Samples spanned by one tangent map (default 1).

    Returns
    -------
    numpy.ndarray
        Shape ``(n - steps, d, d)``.

    Examples
    --------
    >>> from symgait.lyapunov.systems import SYSTEMS
    >>> s = SYSTEMS["henon"]
    >>> tangent_maps(s, s.orbit(5), steps=2).shape
    (3, 2, 2)
    """
    orbit = np.asarray(orbit, dtype=float)
    n, d = orbit.shape
    m = n - steps
    if system.kind == "map":
        out = np.broadcast_to(np.eye(d), (m, d, d)).copy()
        for s in range(steps):
            out = np.matmul(system.jacobian(orbit[s:s + m]), out)
        return out
    field, jac = _flow_jacobian_numpy(system)
    sub = int(round(system.dt * steps / system.h))
    h = system.dt * steps / sub
    x = orbit[:m].copy()
    P = np.broadcast_to(np.eye(d), (m, d, d)).copy()
    for _ in range(sub):
        k1x, k1p = field(x), jac(x) @ P
        x2, p2 = x + h / 2 * k1x, P + h / 2 * k1p
        k2x, k2p = field(x2), jac(x2) @ p2
        x3, p3 = x + h / 2 * k2x, P + h / 2 * k2p
        k3x, k3p = field(x3), jac(x3) @ p3
        x4, p4 = x + h * k3x, P + h * k3p
        k4x, k4p = field(x4), jac(x4) @ p4
        x = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x)
        P = P + h / 6 * (k1p + 2 * k2p + 2 * k3p + k4p)
    return P


def along_series_spectrum(system: Any, n: int) -> list[float]:
    """The exact-Jacobian spectrum along the very ``n`` samples :meth:`System.series` returns.

    The finite-time spectrum of that stretch of trajectory: the referee of a
    method's error on that series (the ensemble value, :func:`truth_spectrum`,
    differs from it by the finite-time fluctuation, a few percent for the
    slowly mixing flows).

    Parameters
    ----------
    system : System
        A map or flow of :data:`symgait.lyapunov.systems.SYSTEMS`.
    n : int
        Number of samples (>= 2).

    Returns
    -------
    list of float
        The exponents per unit time (per iteration for maps), largest first.

    Examples
    --------
    >>> from symgait.lyapunov.systems import SYSTEMS
    >>> [round(v, 2) for v in along_series_spectrum(SYSTEMS["henon"], 5000)]
    [0.42, -1.62]
    """
    from symgait.lyapunov.qr import qr_log_chains

    orbit = system.orbit(n)
    jac = tangent_maps(system, orbit)
    logs, b = qr_log_chains(jac[None])
    lam = logs[0].sum(axis=0) / (logs.shape[1] * b * system.dt)
    return sorted((float(v) for v in lam), reverse=True)
