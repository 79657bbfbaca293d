"""Noisy stride-to-stride data from a walker: ground truth for Floquet estimators.

Starting on the period-one gait, each stride is the exact stride map plus a
noise vector injected after the heel strike (seed 000, ch. 3.2.3: noise added
to each gait cycle), ``x_{k+1} = P(x_k) + sd * e_k``, with ``e_k`` i.i.d. per
component, zero mean and unit variance, from one of three distributions as in
seed 000: ``normal``, ``uniform`` (on ``[-sqrt 3, sqrt 3]``) or zero-mean
``lognormal`` (``exp(Z)``, centred and scaled; skewness 6.2), the draws of
:func:`symgait.floquet.montecarlo.standard_noise`.  :func:`stride_batch`
simulates many replications at once (one compiled call per stride).

Examples
--------
>>> import numpy as np
>>> e = unit_noise("uniform", np.random.default_rng(0), (20000,))
>>> round(float(e.mean()), 1), round(float(e.std()), 1)
(0.0, 1.0)
"""

from __future__ import annotations

from typing import Any

import numpy as np

from symgait.errors import (
    require_choice,
    require_int,
    require_nonnegative,
    require_seed,
    require_work,
)

DISTRIBUTIONS = ("normal", "uniform", "lognormal")
#: Most strides of one series.
MAX_STRIDES = 10_000_000


def unit_noise(dist: str, rng: np.random.Generator, size: Any) -> np.ndarray:
    """Zero-mean, unit-variance noise from ``dist`` (one of :data:`DISTRIBUTIONS`).

    The draws of :func:`symgait.floquet.montecarlo.standard_noise` (the
    floquet study's three distributions, lognormal of shape 1), so walker and
    linear-map studies use the same noise.

    Parameters
    ----------
    dist : {"normal", "uniform", "lognormal"}
        The distribution.
    rng : numpy.random.Generator
        The generator drawn from.
    size : int or tuple of int
        Shape of the draw.

    Returns
    -------
    numpy.ndarray
        Of shape ``size``.

    Raises
    ------
    InputError
        Naming ``dist``, for another distribution.

    Examples
    --------
    >>> unit_noise("uniform", np.random.default_rng(0), (2, 3)).shape
    (2, 3)
    """
    from symgait.floquet.montecarlo import standard_noise

    require_choice("dist", dist, DISTRIBUTIONS)
    return standard_noise(dist, tuple(np.atleast_1d(size)), rng)


def stride_data(
    model: str,
    n: int,
    noise: float,
    dist: str = "normal",
    *,
    params: dict[str, float] | None = None,
    guess: Any = None,
    seed: int = 0,
    progress: bool = False,
) -> tuple[np.ndarray, Any]:
    """``n`` noisy strides (states just after heel strike) on the period-one gait.

    Parameters
    ----------
    model : str
        ``"simplest"`` or ``"compass"``.
    n : int
        Number of strides (rows), >= 2.
    noise : float
        Standard deviation of the noise added to every state component after
        every stride (>= 0).
    dist : str
        ``"normal"``, ``"uniform"`` or ``"lognormal"``.
    params, guess : optional
        Walker parameters and Newton guess (see :func:`~symgait.walkers.poincare.find_gait`).
    seed : int
        Seed of the noise generator.
    progress : bool
        Show a progress bar.

    Returns
    -------
    (numpy.ndarray, Gait)
        Array ``(n, n_state)`` and the gait (its exact multipliers are the truth).

    Raises
    ------
    GaitFailure
        If the walker falls under the noise (the stride is named).

    Examples
    --------
    >>> X, gait = stride_data("compass", 4, 1e-4, seed=1)
    >>> X.shape, bool(abs(X - gait.fixed_point).max() < 1e-3)
    ((4, 4), True)
    """
    from tqdm.auto import tqdm

    from symgait.walkers.poincare import GaitFailure, find_gait, parameter_vector, stride_map

    n = require_int("n", n, 2, MAX_STRIDES)
    sd = require_nonnegative("noise", noise)
    require_choice("dist", dist, DISTRIBUTIONS)
    seed = require_seed("seed", seed)
    gait = find_gait(model, params, guess)
    sm = stride_map(model)
    p = parameter_vector(sm.info, gait.params)
    rng = np.random.default_rng(seed)
    dim = len(gait.fixed_point)
    out = np.empty((n, dim))
    x = gait.fixed_point + sd * unit_noise(dist, rng, dim)
    out[0] = x
    for k in tqdm(range(1, n), desc=f"{model} strides", disable=not progress, unit="stride"):
        try:
            x, _ = sm.step_only(x, p)
        except GaitFailure as exc:
            raise GaitFailure("noise", noise,
                              f"stride {k}: {exc.allowed}; lower the noise") from None
        x = x + sd * unit_noise(dist, rng, dim)
        out[k] = x
    return out, gait


def strides_csv(data: np.ndarray, columns: tuple[str, ...]) -> str:
    """CSV text: a header naming the state variables, one row per stride.

    Parameters
    ----------
    data : numpy.ndarray
        Shape ``(strides, len(columns))``.
    columns : tuple of str
        The state names.

    Returns
    -------
    str
        The CSV text (values as ``repr``, so they read back exactly).

    Examples
    --------
    >>> print(strides_csv(np.array([[0.5, -1.0]]), ("theta", "thetadot")), end="")
    theta,thetadot
    0.5,-1.0
    """
    lines = [",".join(columns)]
    lines += [",".join(repr(float(v)) for v in row) for row in data]
    return "\n".join(lines) + "\n"


def stride_batch(
    model: str,
    reps: int,
    n: int,
    noise: float,
    dist: str = "normal",
    *,
    params: dict[str, float] | None = None,
    seed: int = 0,
    progress: bool = False,
) -> tuple[np.ndarray, Any]:
    """``reps`` independent series of ``n`` noisy strides, ``(reps, n, n_state)``.

    Replication ``r`` is exactly ``stride_data(model, n, noise, dist,
    seed=seed + r)`` (the same noise draws and the same strides), but all
    replications advance together: one batched compiled call per stride.

    Parameters
    ----------
    model : str
        The walker.
    reps : int
        Replications (1 to 10^6).
    n : int
        Strides per replication (>= 2).
    noise : float
        Noise SD added to every state component after every stride (>= 0).
    dist : str
        ``"normal"``, ``"uniform"`` or ``"lognormal"``.
    params : dict, optional
        Walker parameters.
    seed : int
        Seed of replication 0 (replication ``r`` uses ``seed + r``).
    progress : bool
        A progress bar.

    Returns
    -------
    (ndarray, Gait)
        The strides ``(reps, n, n_state)`` and the gait.

    Raises
    ------
    GaitFailure
        If a replication falls (the stride and replication are named).

    Examples
    --------
    >>> X, gait = stride_batch("compass", 3, 5, 1e-4)
    >>> X.shape, round(float(abs(X[0, 0] - gait.fixed_point).max() * 1e4), 1) < 5
    ((3, 5, 4), True)
    """
    from tqdm.auto import tqdm

    from symgait.walkers.poincare import GaitFailure, find_gait, parameter_vector, stride_map

    reps = require_int("reps", reps, 1, 1_000_000)
    n = require_int("n", n, 2, MAX_STRIDES)
    require_work("reps", reps * n, 1e9, "strides in all (bounded work)")
    sd = require_nonnegative("noise", noise)
    require_choice("dist", dist, DISTRIBUTIONS)
    seed = require_int("seed", seed, 0, 2**32 - 1)
    gait = find_gait(model, params)
    sm = stride_map(model)
    p = parameter_vector(sm.info, gait.params)
    dim = len(gait.fixed_point)
    E = np.stack([unit_noise(dist, np.random.default_rng(seed + r), (n, dim))
                  for r in range(reps)])
    out = np.empty((reps, n, dim))
    x = gait.fixed_point + sd * E[:, 0]
    out[:, 0] = x
    for k in tqdm(range(1, n), desc=f"{model} strides", disable=not progress, unit="stride"):
        b = sm.strides(x, p)
        if not b.ok.all():
            r = int(np.flatnonzero(~b.ok)[0])
            raise GaitFailure("noise", noise, f"stride {k}: {b.message(r, sm.info.t_max)} "
                              f"(replication {r}); lower the noise")
        x = b.x_next + sd * E[:, k]
        out[:, k] = x
    return out, gait
