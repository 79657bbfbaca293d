"""Fixed points of a walker's stride map by Newton's method, and their multipliers.

Newton on ``P(x) - x`` with the stride map's exact Jacobian, damped (a step
is at most 0.2 in every component, and an iterate whose stride fails is
pulled back towards the last one).  The multipliers are the eigenvalues of
``DP`` at the fixed point.  :func:`symgait.walkers.poincare.find_gait` adds
the following of the gait from the default slope when Newton fails.

Examples
--------
>>> g = gait_at("compass")
>>> round(g.period, 6), g.stable
(0.734346, True)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from symgait.errors import InputError
from symgait.results import Result
from symgait.walkers.stridemap import (
    GaitFailure,
    ModelInfo,
    StrideMap,
    fmt_state,
    parameter_vector,
    stride_map,
)


@dataclass(frozen=True)
class Gait(Result):
    """A period-one gait: fixed point of the stride map and its multipliers.

    Attributes
    ----------
    model : str
        The walker.
    state : tuple of str
        Names of the state components.
    params : dict
        The walker's parameters.
    fixed_point : ndarray
        The state just after heel strike.
    period : float
        The stride time.
    jacobian : ndarray
        The stride map's Jacobian at the fixed point (exact).
    multipliers : ndarray
        Its eigenvalues, largest modulus first.
    iterations : int
        Newton iterations.
    residual : float
        ``max |P(x*) - x*|``.

    Examples
    --------
    >>> g = gait_at("simplest")
    >>> [round(float(abs(z)), 4) for z in g.multipliers[:2]]
    [0.5891, 0.5891]
    """

    model: str
    state: tuple[str, ...]
    params: dict[str, float]
    fixed_point: np.ndarray
    period: float
    jacobian: np.ndarray
    multipliers: np.ndarray
    iterations: int = 0
    residual: float = math.nan

    @property
    def stable(self) -> bool:
        """All multipliers strictly inside the unit circle."""
        return bool(np.max(np.abs(self.multipliers)) < 1.0)

    @property
    def spectral_radius(self) -> float:
        """Largest multiplier modulus."""
        return float(np.max(np.abs(self.multipliers)))

    def as_dict(self) -> dict[str, Any]:
        """The public JSON form (``symgait walker floquet --json``).

        Returns
        -------
        dict
            ``model``, ``params``, ``state``, ``fixed_point`` (by name), ``period``,
            ``multipliers`` (``re``, ``im``, ``abs``), ``stable``,
            ``newton_iterations``, ``residual``.

        Examples
        --------
        >>> sorted(gait_at("compass").as_dict())[:3]
        ['fixed_point', 'model', 'multipliers']
        """
        return {
            "model": self.model,
            "params": {k: float(v) for k, v in self.params.items()},
            "state": list(self.state),
            "fixed_point": {k: float(v) for k, v in zip(self.state, self.fixed_point,
                                                          strict=True)},
            "period": float(self.period),
            "multipliers": [{"re": float(z.real), "im": float(z.imag), "abs": float(abs(z))}
                            for z in self.multipliers],
            "stable": self.stable,
            "newton_iterations": self.iterations,
            "residual": float(self.residual),
        }


def sorted_eigvals(J: np.ndarray) -> np.ndarray:
    """Eigenvalues by decreasing modulus (conjugate pairs: positive imaginary part first).

    Parameters
    ----------
    J : ndarray (n, n)
        A matrix.

    Returns
    -------
    ndarray
        Its eigenvalues, sorted.

    Examples
    --------
    >>> sorted_eigvals(np.diag([0.1, -0.5, 0.3])).tolist()
    [(-0.5+0j), (0.3+0j), (0.1+0j)]
    """
    ev = np.linalg.eigvals(J).astype(complex)
    return ev[np.lexsort((-ev.imag, -np.round(np.abs(ev), 12)))]


def full_guess(info: ModelInfo, guess: Any) -> np.ndarray:
    """The full state of a Newton guess (the model's default for ``None``).

    The simplest walker accepts the section state ``(theta, thetadot)`` too
    (:func:`symgait.walkers.simplest.guess_from`).

    Parameters
    ----------
    info : ModelInfo
        The model (:func:`symgait.walkers.settings.model_info`).
    guess : array_like or None
        A full state just after heel strike, or None.

    Returns
    -------
    numpy.ndarray
        Shape ``(len(info.state),)``, finite.

    Raises
    ------
    InputError
        Naming ``guess``, if it has the wrong size or a non-finite entry.

    Examples
    --------
    >>> from symgait.walkers.stridemap import model_info
    >>> full_guess(model_info("simplest"), [0.2, -0.2]).round(5).tolist()
    [0.2, 0.4, -0.2, -0.01579]
    """
    n = len(info.state)
    sizes = f"{n} finite numbers ({', '.join(info.state)})"
    if info.name == "simplest":
        sizes += " or 2 (theta, thetadot: the section state just after heel strike)"
    try:
        x = np.array(info.guess if guess is None else guess, dtype=float)
    except (TypeError, ValueError):
        raise InputError("guess", guess, f"must be {sizes}") from None
    if info.name == "simplest" and x.shape == (2,) and np.all(np.isfinite(x)):
        with np.errstate(all="ignore"):  # the section state completed as guess_from does
            x = np.array([x[0], 2 * x[0], x[1], (1 - np.cos(2 * x[0])) * x[1]])
    if x.shape != (n,) or not np.all(np.isfinite(x)):
        raise InputError("guess", guess, f"must be {sizes}")
    return x


def _damped_stride(sm: StrideMap, x: np.ndarray, dx: np.ndarray, p: np.ndarray
                   ) -> tuple[float, tuple[np.ndarray, np.ndarray, float]]:
    """A step ``lam dx`` (``|lam dx| <= 0.2``) whose stride succeeds, and that stride."""
    lam = 1.0
    while np.max(np.abs(lam * dx)) > 0.2:
        lam /= 2
    while True:
        try:
            return lam, sm(x + lam * dx, p)
        except GaitFailure:
            lam /= 4
            if lam < 1e-3:
                raise


def newton(sm: StrideMap, x: np.ndarray, p: np.ndarray, tol: float = 1e-11,
           max_iter: int = 40, guess: Any = None) -> Gait:
    """Damped Newton iteration for the fixed point of ``sm`` from ``x`` at parameters ``p``.

    Parameters
    ----------
    sm : StrideMap
        The stride map (any backend, or another design's functions).
    x : ndarray
        Start (full state just after heel strike).
    p : ndarray
        Parameter vector (:func:`~symgait.walkers.stridemap.parameter_vector`).
    tol : float
        Convergence tolerance on the Newton step (and ``1e3 tol`` on the residual).
    max_iter : int
        Iteration limit.
    guess : optional
        The user's guess, named in the error if Newton fails.

    Returns
    -------
    Gait

    Raises
    ------
    GaitFailure
        If a stride fails, the Newton matrix is singular or ``max_iter`` is reached.

    Examples
    --------
    >>> sm = stride_map("compass")
    >>> p = parameter_vector(sm.info, None)
    >>> round(newton(sm, np.array(sm.info.guess), p).period, 6)
    0.734346
    """
    info = sm.info
    n = len(x)
    xn, J, T = sm(x, p)
    for it in range(1, max_iter + 1):
        r = xn - x
        try:
            dx = np.linalg.solve(J - np.eye(n), -r)
        except np.linalg.LinAlgError:
            raise GaitFailure("guess", fmt_state(x),
                              "singular Newton matrix (multiplier 1)") from None
        lam, (xn, J, T) = _damped_stride(sm, x, dx, p)
        x = x + lam * dx
        if np.max(np.abs(dx)) < tol and np.max(np.abs(r)) < 1e3 * tol:
            res = float(np.max(np.abs(xn - x)))
            return Gait(info.name, info.state, dict(zip(info.params, p.tolist(), strict=True)),
                        x, T, J, sorted_eigvals(J), it, res)
    raise GaitFailure("guess", fmt_state(guess if guess is not None else info.guess),
                      f"Newton's method found no fixed point in {max_iter} iterations")


def gait_at(model: str, params: dict[str, float] | None = None, guess: Any = None, *,
            tol: float = 1e-11, max_iter: int = 40, backend: str = "auto") -> Gait:
    """Newton's method for the period-one gait from ``guess`` (no following; see
    :func:`symgait.walkers.poincare.find_gait`).

    Parameters
    ----------
    model : str
        ``"simplest"``, ``"compass"`` or ``"fivelink"``.
    params : dict, optional
        Parameters overriding the model's defaults.
    guess : sequence of float, optional
        State just after heel strike (see :func:`full_guess`).
    tol, max_iter : float, int
        See :func:`newton`.
    backend : str
        See :class:`~symgait.walkers.stridemap.StrideMap`.

    Returns
    -------
    Gait

    Examples
    --------
    >>> round(float(gait_at("simplest").fixed_point[0]), 6)
    0.200311
    """
    sm = stride_map(model, backend)
    p = parameter_vector(sm.info, params)
    return newton(sm, full_guess(sm.info, guess), p, tol, max_iter, guess)
