"""Fixed points, eigen-structure and the stability bound of the walking step maps.

:func:`eigen_structure` works on the numeric step map of any controller of
:mod:`symgait.walking.maps` (the maps the derivation's closed forms (3.1)-(3.12) are checked
against); :func:`stability_bound` is the derived bound (3.11) on the positional gain.

Examples
--------
>>> s = eigen_structure("positional")
>>> s.stable, round(s.spectral_radius, 4)
(True, 0.1003)
>>> round(stability_bound(4.952, 0.5).k_max, 4)
0.1836
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from symgait.errors import require_finite_result
from symgait.results import Result
from symgait.walking.params import WalkingParams


@dataclass(frozen=True)
class EigenStructure(Result):
    """Fixed point and eigen-structure of a step map ``x+ = A x + c``.

    Attributes
    ----------
    controller : str
        The controller (see :data:`symgait.walking.maps.CONTROLLERS`).
    state : tuple of str
        State names.
    fixed_point : tuple of float
        Solution of ``x = A x + c``.
    eigenvalues : numpy.ndarray
        Eigenvalues of ``A`` (complex), sorted by real part.
    eigenvectors : numpy.ndarray
        Matching eigenvectors (columns), unit length.
    spectral_radius : float
        Largest ``|eigenvalue|``.
    stable : bool
        ``spectral_radius < 1``.
    steady_outputs : dict
        Step outputs at the fixed point (``length``, ``width``).

    Examples
    --------
    >>> eigen_structure("offset").steady_outputs["width"] > 0
    True
    """

    controller: str
    state: tuple
    fixed_point: tuple
    eigenvalues: np.ndarray
    eigenvectors: np.ndarray
    spectral_radius: float
    stable: bool
    steady_outputs: dict


def eigen_structure(controller: str, params: WalkingParams | None = None) -> EigenStructure:
    """Fixed point, eigenvalues and eigenvectors of a controller's step map.

    Parameters
    ----------
    controller : {"constant", "offset", "offset_z", "positional", "positional_xz"}
        The foot-placement rule (see :func:`symgait.walking.maps.step_map`).
    params : WalkingParams, optional
        Default: the thesis's parameters (the constant controller uses the thesis's step
        length 0.5 m and width 0.1 m).

    Returns
    -------
    EigenStructure
        See the class.

    Raises
    ------
    NonFiniteResultError
        If the fixed point is not finite: 1 is an eigenvalue of ``A`` to rounding
        (``I - A`` has a condition number above 1e12; positional control with
        ``k (e^{omega T} - 1) = 2``).

    Examples
    --------
    >>> [round(float(v.real), 4) + 0.0 for v in eigen_structure("offset_z").eigenvalues]
    [-0.0841, 0.0]
    """
    from symgait.walking.maps import step_map

    p = params or WalkingParams()
    m = step_map(controller, p)
    w, V = np.linalg.eig(m.A)
    order = np.argsort(w.real, kind="stable")
    w, V = w[order], V[:, order]
    inputs = p.as_dict()
    # 1 an eigenvalue (to rounding): x = A x + c has no (finite, meaningful) solution
    if np.linalg.cond(np.eye(len(m.c)) - m.A) > 1e12:
        fp = np.full(len(m.c), np.nan)
    else:
        fp = m.fixed_point()
    require_finite_result(f"the fixed point of the {controller} map", fp, inputs,
                          hint="1 is an eigenvalue of the step map")
    y = m.outputs(fp)
    rho = float(np.max(np.abs(w)))
    return EigenStructure(controller, m.state_names, tuple(float(v) for v in fp), w, V, rho,
                          rho < 1, {n: float(v) for n, v in zip(m.output_names, y,
                                                                 strict=True)})


@dataclass(frozen=True)
class StabilityBound(Result):
    """The gains for which the positional controller is stable, (3.11): ``0 < k < k_max``.

    Attributes
    ----------
    omega, T : float
        The natural frequency [1/s] and step time [s].
    k_max : float
        ``2 / (e^{omega T} - 1)`` (exclusive).
    omega_T : float
        ``omega * T``.

    Examples
    --------
    >>> stability_bound(4.952, 0.5).as_dict()["omega_T"]
    2.476
    """

    omega: float
    T: float
    k_max: float
    omega_T: float


def stability_bound(omega: float, T: float) -> StabilityBound:  # noqa: N803
    """The largest stable positional gain, from the derived condition (3.11).

    Parameters
    ----------
    omega : float
        Natural frequency [1/s] (validated as :class:`WalkingParams` does).
    T : float
        Step time [s].

    Returns
    -------
    StabilityBound
        ``k_max``: the map is asymptotically stable exactly for ``0 < k < k_max``.

    Examples
    --------
    >>> round(stability_bound(4.952, 0.25).k_max, 3)
    0.817
    """
    import sympy as sp

    from symgait.models import derivation
    from symgait.walking import symbols as S

    p = WalkingParams(omega=omega, T=T)
    cond = derivation("walking").expr("corvino2024:3.11")
    upper = [r.rhs for r in cond.args if r.lhs == S.k and isinstance(r, sp.StrictLessThan)]
    (bound,) = upper
    k_max = float(sp.N(bound.subs({S.omega: p.omega, S.T: p.T})))
    require_finite_result("the stability bound", [k_max], {"omega": omega, "T": T})
    return StabilityBound(p.omega, p.T, k_max, p.omega * p.T)
