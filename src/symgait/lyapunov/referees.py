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
    """
    if system.kind == "map":
        return map_spectrum(system, n=n or 400_000)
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
    """
    lam = np.asarray(_nolds_measures().lyap_e(np.asarray(x, dtype=float), **kwargs))
    return np.sort(lam)[::-1]


def nolds_lyap_r(x: np.ndarray, **kwargs: Any) -> float:
    """``nolds.lyap_r`` (Rosenstein et al.), least-squares line fit (no scikit-learn needed)."""
    import warnings

    kwargs.setdefault("fit", "poly")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return float(_nolds_measures().lyap_r(np.asarray(x, dtype=float), **kwargs))


def relative_error(est: float, truth: float, scale: float | None = None) -> float:
    """``|est - truth| / |truth|``, or ``/ scale`` when given (lambda_1 for a zero exponent)."""
    den = abs(truth) if scale is None else abs(scale)
    return abs(est - truth) / max(den, 1e-300) if math.isfinite(est) else math.inf
