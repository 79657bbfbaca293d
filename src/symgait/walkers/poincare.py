"""Period-one gaits of the walkers: fixed points of the stride map, multipliers, simulation.

The stride map and its exact Jacobian are :mod:`symgait.walkers.stridemap`
(compiled from end to end by :mod:`symgait.walkers.compiled`); here Newton's
method finds its fixed point (damped, so that an iterate whose stride fails
is pulled back) and the multipliers are the eigenvalues of the Jacobian there.

Examples
--------
>>> from symgait.walkers.poincare import find_gait
>>> gait = find_gait("simplest", {"gamma": 0.009})
>>> round(float(gait.fixed_point[0]), 6), gait.stable
(0.200311, True)
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from symgait.walkers.continuation import continue_gait
from symgait.walkers.fixedpoint import Gait, full_guess, newton, sorted_eigvals
from symgait.walkers.stridemap import (
    MODELS,
    GaitFailure,
    ModelInfo,
    StrideMap,
    model_info,
    parameter_vector,
    stride_map,
)

#: Names of the stride map and fixed-point modules, also importable from here.
__all__ = ["MODELS", "Gait", "GaitFailure", "ModelInfo", "StrideMap", "find_gait",
           "full_guess", "model_info", "multipliers", "newton", "parameter_vector", "simulate",
           "sorted_eigvals", "stride_map"]


def find_gait(
    model: str,
    params: dict[str, float] | None = None,
    guess: Any = None,
    *,
    tol: float = 1e-11,
    max_iter: int = 40,
    backend: str = "auto",
    follow: bool = True,
) -> Gait:
    """Newton's method for the period-one gait from ``guess``.

    Parameters
    ----------
    model : str
        ``"simplest"``, ``"compass"`` or ``"fivelink"``.
    params : dict, optional
        Parameters overriding the model's defaults (e.g. ``{"gamma": 0.01}``).
    guess : sequence of float, optional
        State just after heel strike (default: the model's published guess,
        which belongs to the default slope); for the simplest walker also
        the section state ``(theta, thetadot)`` of Garcia et al. (1998),
        completed by ``phi = 2 theta``, ``phidot = thetadot (1 - cos 2 theta)``.
    tol : float
        Convergence tolerance on the Newton step and the residual.
    max_iter : int
        Iteration limit.
    backend : str
        See :class:`StrideMap`.
    follow : bool
        With no ``guess``, a slope other than the default and Newton failing
        from the default guess: follow the gait from the default slope to the
        requested one (:func:`~symgait.walkers.continuation.continue_gait`,
        steps of at most 0.0025 rad) before giving up.  That is what a user
        would do by hand; the error then says where the followed family ends.

    Returns
    -------
    Gait
        Fixed point, period, exact Jacobian and multipliers.

    Raises
    ------
    GaitFailure
        If a stride fails or Newton's method does not converge.

    Examples
    --------
    >>> g = find_gait("fivelink", {"gamma": -0.045})  # followed from the level-ground gait
    >>> round(float(g.period), 4), round(g.spectral_radius, 4)
    (0.2088, 0.9452)
    """
    sm = stride_map(model, backend)
    info = sm.info
    p = parameter_vector(info, params)
    x = full_guess(info, guess)
    where = ", ".join(f"{k} = {v:.6g}" for k, v in zip(info.params, p, strict=True))
    try:
        return newton(sm, x, p, tol, max_iter, guess)
    except GaitFailure as exc:
        failure = exc
    hint = "try another --guess, or follow the gait there with `symgait walker continue`"
    default = parameter_vector(info, None)
    k = info.params.index("gamma") if "gamma" in info.params else -1
    others_default = all(p[i] == default[i] for i in range(len(p)) if i != k)
    if follow and guess is None and k >= 0 and p[k] != default[k] and others_default:
        n = max(2, math.ceil(abs(p[k] - default[k]) / 0.0025) + 1)
        fam = continue_gait(model, np.linspace(default[k], p[k], n), backend=backend)
        if fam.gamma and fam.gamma[-1] == p[k]:
            return newton(sm, fam.fixed_points[-1], p, tol, max_iter, guess)
        if fam.gamma:
            why = fam.stopped.split(": ", 1)[-1].split(" (")[0]
            raise GaitFailure("gamma", float(p[k]),
                              f"has no {model} gait reached from the default one: Newton from "
                              f"the default guess: {failure.allowed}; the gait followed from "
                              f"the default slope {default[k]:.6g} ends near gamma = "
                              f"{fam.gamma[-1]:.6g} ({why}); give a --guess to look for "
                              "another gait there")
    raise GaitFailure(failure.argument, failure.value,
                      f"{failure.allowed} ({model} walker at {where}; {hint})")


def multipliers(model: str, params: dict[str, float] | None = None, guess: Any = None
                ) -> np.ndarray:
    """The Floquet multipliers of ``model``'s period-one gait (:func:`find_gait`).

    Parameters
    ----------
    model : str
        ``"simplest"``, ``"compass"`` or ``"fivelink"``.
    params : dict, optional
        Parameters overriding the defaults (e.g. ``{"gamma": 0.01}``).
    guess : sequence of float, optional
        Newton guess (see :func:`find_gait`).

    Returns
    -------
    ndarray of complex
        Eigenvalues of the stride map's exact Jacobian at the gait, largest modulus first.

    Examples
    --------
    >>> [round(float(abs(z)), 4) for z in multipliers("compass")][:3]
    [0.58, 0.58, 0.1316]
    """
    return find_gait(model, params, guess).multipliers


def simulate(model: str, params: dict[str, float] | None, x0: Any, n: int,
             kick: Any = None, *, backend: str = "auto") -> np.ndarray:
    """States just after ``n`` successive heel strikes, starting from ``x0``.

    Parameters
    ----------
    model : str
        The walker.
    params : dict or None
        Its parameters (defaults for ``None``).
    x0 : sequence of float
        The first state (just after a heel strike).
    n : int
        Strides (0 to 10^7).
    kick : callable, optional
        ``kick(k)`` returns a perturbation added to the state after stride ``k``.
    backend : str
        See :class:`StrideMap`.

    Returns
    -------
    ndarray (n + 1, n_state)
        The states; the first row is ``x0``.

    Raises
    ------
    GaitFailure
        If a stride fails (the stride is named).

    Examples
    --------
    >>> g = find_gait("compass")
    >>> xs = simulate("compass", None, g.fixed_point + 1e-4, 3)
    >>> xs.shape, bool(abs(xs[-1] - g.fixed_point).max() < 1e-3)
    ((4, 4), True)
    """
    from symgait.errors import require_int

    n = require_int("n", n, 0, 10_000_000)
    sm = stride_map(model, backend)
    p = parameter_vector(sm.info, params)
    xs = [np.asarray(x0, dtype=float)]
    for k in range(n):
        try:
            xn, _ = sm.step_only(xs[-1], p)
        except GaitFailure as exc:
            raise GaitFailure(exc.argument, exc.value, f"stride {k + 1}: {exc.allowed}") from None
        if kick is not None:
            xn = xn + np.asarray(kick(k))
        xs.append(xn)
    return np.array(xs)
