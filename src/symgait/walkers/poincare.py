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
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from symgait.errors import InputError
from symgait.walkers.stridemap import (  # noqa: F401 - the stride map's public names
    MODELS,
    GaitFailure,
    ModelInfo,
    StrideMap,
    fmt_state,
    model_info,
    parameter_vector,
    stride_map,
)


@dataclass
class Gait:
    """A period-one gait: fixed point of the stride map and its multipliers.

    ``fixed_point`` is the state just after heel strike; ``period`` the stride
    time; ``jacobian`` the stride map's Jacobian there (algorithmic
    differentiation); ``multipliers`` its eigenvalues, largest modulus first.
    """

    model: str
    state: tuple[str, ...]
    params: dict[str, float]
    fixed_point: np.ndarray
    period: float
    jacobian: np.ndarray
    multipliers: np.ndarray = field(default_factory=lambda: np.zeros(0))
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
        """The public JSON form: ``fixed_point``, ``period``, ``multipliers``, ``stable``."""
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
    """Eigenvalues by decreasing modulus (conjugate pairs: positive imaginary part first)."""
    ev = np.linalg.eigvals(J)
    return ev[np.lexsort((-ev.imag, -np.round(np.abs(ev), 12)))]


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
        return _newton(sm, x, p, tol, max_iter, guess)
    except GaitFailure as exc:
        failure = exc
    hint = "try another --guess, or follow the gait there with `symgait walker continue`"
    default = parameter_vector(info, None)
    k = info.params.index("gamma") if "gamma" in info.params else -1
    others_default = all(p[i] == default[i] for i in range(len(p)) if i != k)
    if follow and guess is None and k >= 0 and p[k] != default[k] and others_default:
        from symgait.walkers.continuation import continue_gait

        n = max(2, math.ceil(abs(p[k] - default[k]) / 0.0025) + 1)
        fam = continue_gait(model, np.linspace(default[k], p[k], n), backend=backend)
        if fam.gamma and fam.gamma[-1] == p[k]:
            return _newton(sm, fam.fixed_points[-1], p, tol, max_iter, guess)
        if fam.gamma:
            why = fam.stopped.split(": ", 1)[-1].split(" (")[0]
            raise GaitFailure("--gamma", float(p[k]),
                              f"has no {model} gait reached from the default one: Newton from "
                              f"the default guess: {failure.allowed}; the gait followed from "
                              f"the default slope {default[k]:.6g} ends near gamma = "
                              f"{fam.gamma[-1]:.6g} ({why}); give a --guess to look for "
                              "another gait there")
    raise GaitFailure(failure.argument, failure.value,
                      f"{failure.allowed} ({model} walker at {where}; {hint})")


def full_guess(info: ModelInfo, guess: Any) -> np.ndarray:
    """The full state of a Newton guess (the model's default for ``None``).

    The simplest walker accepts the section state ``(theta, thetadot)`` too
    (:func:`symgait.walkers.simplest.guess_from`).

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
        raise InputError("--guess", guess, f"must be {sizes}") from None
    if info.name == "simplest" and x.shape == (2,) and np.all(np.isfinite(x)):
        from symgait.walkers.simplest import guess_from

        x = np.array(guess_from(float(x[0]), float(x[1])))
    if x.shape != (n,) or not np.all(np.isfinite(x)):
        raise InputError("--guess", guess, f"must be {sizes}")
    return x


def _newton(sm: StrideMap, x: np.ndarray, p: np.ndarray, tol: float, max_iter: int,
            guess: Any) -> Gait:
    info = sm.info
    model = info.name
    n = len(x)
    xn, J, T = sm(x, p)
    for it in range(1, max_iter + 1):
        r = xn - x
        try:
            dx = np.linalg.solve(J - np.eye(n), -r)
        except np.linalg.LinAlgError:
            raise GaitFailure("--guess", fmt_state(x),
                              "singular Newton matrix (multiplier 1)") from None
        lam = 1.0
        while np.max(np.abs(lam * dx)) > 0.2:
            lam /= 2
        # damped: an iterate whose stride fails (falls, diverges) is pulled back towards x
        while True:
            try:
                xn_t, J_t, T_t = sm(x + lam * dx, p)
                break
            except GaitFailure:
                lam /= 4
                if lam < 1e-3:
                    raise
        x, xn, J, T = x + lam * dx, xn_t, J_t, T_t
        if np.max(np.abs(dx)) < tol and np.max(np.abs(r)) < 1e3 * tol:
            res = float(np.max(np.abs(xn - x)))
            return Gait(model, info.state, dict(zip(info.params, p.tolist(), strict=True)),
                        x, T, J, sorted_eigvals(J), it, res)
    raise GaitFailure("--guess", fmt_state(guess if guess is not None else info.guess),
                      f"Newton's method found no fixed point in {max_iter} iterations")


def simulate(model: str, params: dict[str, float] | None, x0: Any, n: int,
             kick: Any = None, *, backend: str = "auto") -> np.ndarray:
    """States just after ``n`` successive heel strikes, starting from ``x0``.

    ``kick(k)`` (optional) returns a perturbation added to the state after
    stride ``k``.  Returns an array ``(n + 1, n_state)`` whose first row is
    ``x0``.  A fall raises :class:`GaitFailure` naming the stride.
    """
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
