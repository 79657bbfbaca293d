"""Controllable regions and the parameter families of Figs 3.2-3.7.

Table 3.4 names three controllable regions by the constraints that bind:
region 1 ``cop_toe < tau < slip_posterior``, region 2 ``cop_toe < tau <
cop_heel``, region 3 ``slip_anterior < tau < cop_heel``.  Any other pair is
labelled region 4 here (the thesis says none occurs for mu >= 0.15).

Examples
--------
>>> fam = parameter_families()
>>> sorted(fam)
['L_f', 'mu', 'r']
>>> [round(v, 3) for v, _ in fam["mu"]]
[0.15, 0.5, 1.0]
"""

from __future__ import annotations

import numpy as np

from symgait.standing.params import StandingParams
from symgait.standing.printed import TABLE_3_3, TABLE_3_4

#: Table 3.4: (binding lower, binding upper) -> region number.
REGIONS = {pair: k for k, pair in TABLE_3_4.items()}


def parameter_families(dense: bool = False) -> dict[str, list[tuple[float, StandingParams]]]:
    """The families of section 3.5.2: mu (Figs 3.2-3.3), L_f/H (3.4-3.5), r/H (3.6-3.7).

    The thesis varies L_f/H "from 0 to 0.38" and r/H "from 0 to 0.958" with
    everything else at Table 3.3; the end points 0 are degenerate (no foot,
    no lever arm), so the smallest members here are L_f/H = 0.01 and
    r/H = 0.05.  ``a = 0.19 L_f`` and ``c = L_f/2 - a`` follow L_f, as Table
    3.3 defines them.

    Parameters
    ----------
    dense : bool
        Add intermediate members (five per family instead of the thesis's three).

    Returns
    -------
    dict
        ``"mu"``, ``"L_f"``, ``"r"`` -> list of ``(value, StandingParams)``.

    Examples
    --------
    >>> [v for v, _ in parameter_families(dense=True)["r"]]
    [0.05, 0.25, 0.5, 0.575, 0.958]
    """
    H = TABLE_3_3["H"]
    mus = [0.15, 0.3, 0.5, 0.75, 1.0] if dense else [0.15, 0.5, 1.0]
    lfs = [0.01, 0.1, 0.152, 0.25, 0.38] if dense else [0.01, 0.152, 0.38]
    rs = [0.05, 0.25, 0.5, 0.575, 0.958] if dense else [0.05, 0.5, 0.958]
    base = StandingParams.table33()
    return {
        "mu": [(mu, base.replace(mu=mu)) for mu in mus],
        "L_f": [(q, base.replace(L_f=q * H, a=0.19 * q * H)) for q in lfs],
        "r": [(q, base.replace(r=q * H)) for q in rs],
    }


def phase_grid(params: StandingParams, n_theta: int = 400, n_thetadot: int = 400,
               thetadot_max: float = 4.0) -> tuple[np.ndarray, np.ndarray]:
    """A grid on ``[-theta*, theta*] x [-thetadot_max, thetadot_max]`` (the thesis's window).

    Parameters
    ----------
    params : StandingParams
        Sets ``theta* = atan(1/mu)``.
    n_theta, n_thetadot : int
        Points per axis.
    thetadot_max : float
        Half-height of the window [rad/s].

    Returns
    -------
    tuple of numpy.ndarray
        ``meshgrid`` arrays ``(theta, thetadot)``.

    Examples
    --------
    >>> T, TD = phase_grid(StandingParams.table33(), 3, 2)
    >>> T.shape, float(TD.max())
    ((2, 3), 4.0)
    """
    ts = params.theta_star
    th = np.linspace(-ts, ts, n_theta)
    td = np.linspace(-thetadot_max, thetadot_max, n_thetadot)
    T, TD = np.meshgrid(th, td)
    return T, TD


def region_labels(bounds: dict[str, np.ndarray]) -> np.ndarray:
    """Region number (Table 3.4) per state: 0 uncontrollable, 1-3, 4 any other pair.

    Parameters
    ----------
    bounds : TorqueBounds or dict
        Output of :func:`symgait.standing.bounds.torque_bounds`.

    Returns
    -------
    numpy.ndarray
        One int per state.

    Examples
    --------
    >>> from symgait.standing.bounds import torque_bounds
    >>> region_labels(torque_bounds([0.0, 0.0], [0.0, 10.0])).tolist()
    [2, 0]
    """
    lab = np.zeros(len(bounds["controllable"]), dtype=int)
    for (lo, up), k in REGIONS.items():
        lab[(bounds["binding_lower"] == lo) & (bounds["binding_upper"] == up)] = k
    lab[(lab == 0) & bounds["controllable"]] = 4
    lab[~bounds["controllable"]] = 0
    return lab
