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

from symgait.errors import InputError, require_choice, require_nonnegative

DISTRIBUTIONS = ("normal", "uniform", "lognormal")


def unit_noise(dist: str, rng: np.random.Generator, size: Any) -> np.ndarray:
    """Zero-mean, unit-variance noise from ``dist`` (one of :data:`DISTRIBUTIONS`).

    The draws of :func:`symgait.floquet.montecarlo.standard_noise` (the
    floquet study's three distributions, lognormal of shape 1), so walker and
    linear-map studies use the same noise.
    """
    from symgait.floquet.montecarlo import standard_noise

    require_choice("--dist", dist, DISTRIBUTIONS)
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
    """
    from tqdm.auto import tqdm

    from symgait.walkers.poincare import GaitFailure, find_gait, parameter_vector, stride_map

    if isinstance(n, bool) or int(n) != n or n < 2:
        raise InputError("--n", n, "must be an integer >= 2")
    n = int(n)
    sd = require_nonnegative("--noise", noise)
    require_choice("--dist", dist, DISTRIBUTIONS)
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
            raise GaitFailure("--noise", noise,
                              f"stride {k}: {exc.allowed}; lower the noise") from None
        x = x + sd * unit_noise(dist, rng, dim)
        out[k] = x
    return out, gait


def strides_csv(data: np.ndarray, columns: tuple[str, ...]) -> str:
    """CSV text: a header naming the state variables, one row per stride."""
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

    Examples
    --------
    >>> X, gait = stride_batch("compass", 3, 5, 1e-4)
    >>> X.shape, round(float(abs(X[0, 0] - gait.fixed_point).max() * 1e4), 1) < 5
    ((3, 5, 4), True)
    """
    from tqdm.auto import tqdm

    from symgait.walkers.poincare import GaitFailure, find_gait, parameter_vector, stride_map

    for arg, v in (("--reps", reps), ("--n", n)):
        if isinstance(v, bool) or int(v) != v or v < (1 if arg == "--reps" else 2):
            raise InputError(arg, v, "must be an integer >= " + ("1" if arg == "--reps" else "2"))
    reps, n = int(reps), int(n)
    sd = require_nonnegative("--noise", noise)
    require_choice("--dist", dist, DISTRIBUTIONS)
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
            raise GaitFailure("--noise", noise, f"stride {k}: {b.message(r, sm.info.t_max)} "
                              f"(replication {r}); lower the noise")
        x = b.x_next + sd * E[:, k]
        out[:, k] = x
    return out, gait
