"""Stability region of the switching controller over Gamma (section 4.5.2, Figs 4.3, 4.6).

Each initial state is classified by a model-based run: ``"converges"``
(reaches the end with both exponents negative and the state near upright),
``"falls"`` (critical velocity exceeded), ``"leaves"`` (no torque satisfies
the constraints) or ``"undecided"``.  Grids go through the sweep layer.

Examples
--------
>>> classify_cell(theta=0.05, thetadot=-0.3, duration=5.0)["outcome"]
'converges'
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from symgait.errors import require_int, require_positive, require_work

#: Gamma of section 4.5.2: 0 <= theta < 63 deg, -3 <= thetadot <= 0.7 rad/s.
GAMMA = (0.0, math.radians(63.0), -3.0, 0.7)


def classify_cell(theta: float, thetadot: float, duration: float = 10.0,
                  params: dict | None = None, kp: float = 10000.0, kd: float = 2000.0,
                  h: float = 5e-4) -> dict:
    """Classify one initial state (a sweep cell function: JSON in, JSON out).

    Parameters
    ----------
    theta, thetadot : float
        Initial state [rad, rad/s].
    duration : float, optional
        Simulated time [s] (default 10).
    params : dict or None, optional
        Overrides of the Table 3.3 parameters.
    kp, kd : float, optional
        PD gains [N m/rad, N m s/rad].
    h : float, optional
        Integration step [s].

    Returns
    -------
    dict
        ``theta``, ``thetadot``, ``outcome`` (``converges``, ``undecided`` or the run's
        ``falls`` / ``leaves``), ``t_end`` [s], ``exponents`` [1/s], ``n_switches``.

    Raises
    ------
    InputError
        As :func:`symgait.lyapunov.controller.simulate`.
    """
    from symgait.lyapunov.controller import simulate
    from symgait.standing.params import StandingParams

    p = StandingParams.table33(**(params or {}))
    run = simulate(theta, thetadot, params=p, kp=kp, kd=kd, duration=duration, h=h,
                   record=False)
    outcome = run.outcome
    if outcome == "running":
        settled = bool(np.all(np.abs(run.x[-1]) < 1e-3))
        outcome = "converges" if settled and np.all(run.exponents < 0) else "undecided"
    return {"theta": float(theta), "thetadot": float(thetadot), "outcome": outcome,
            "t_end": float(run.t_end), "exponents": [float(v) for v in run.exponents],
            "n_switches": int(run.n_switches)}


#: Largest number of cells of one region (checked before the sweep starts).
MAX_CELLS = 100_000
#: Largest number of integration steps of one region, all cells together.
MAX_REGION_STEPS = 1e10
#: Largest number of local worker processes.
MAX_WORKERS = 64


def grid(dtheta_deg: float = 5.0, dthetadot: float = 0.1,
         gamma: tuple[float, float, float, float] = GAMMA) -> list[dict]:
    """Cells of Gamma at the given resolution (thesis: 5 deg x 0.1 rad/s).

    Parameters
    ----------
    dtheta_deg : float
        Angle step [deg], in (0, 63].
    dthetadot : float
        Velocity step [rad/s], in (0, 3.7].
    gamma : tuple of float
        ``(theta_min, theta_max, thetadot_min, thetadot_max)`` [rad, rad/s].

    Returns
    -------
    list of dict
        ``{"theta", "thetadot"}`` per cell, angles ``0, dtheta, ... < theta_max``.

    Examples
    --------
    >>> len(grid())
    494
    >>> grid(dtheta_deg=0.0)
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: dtheta_deg = 0.0 is not allowed: must be in (0, 63.0] ...
    """
    span_deg = math.degrees(gamma[1] - gamma[0])
    span_td = gamma[3] - gamma[2]
    dtheta_deg = require_positive("dtheta_deg", dtheta_deg, upper=span_deg,
                                  why="the width of Gamma in degrees")
    dthetadot = require_positive("dthetadot", dthetadot, upper=span_td,
                                 why="the height of Gamma in rad/s")
    n_th, n_td = (span_deg - 1e-9) / dtheta_deg, span_td / dthetadot + 1
    require_work("cells", math.ceil(n_th) * round(n_td) if n_th * n_td <= 1e18 else math.inf,
                 MAX_CELLS, "cells of one region (refine a part of Gamma instead)",
                 value=f"{dtheta_deg:g} deg x {dthetadot:g} rad/s")
    n_th, n_td = math.ceil(n_th), int(round(n_td))
    th = np.radians(math.degrees(gamma[0]) + dtheta_deg * np.arange(n_th))
    td = np.round(np.linspace(gamma[2], gamma[3], n_td), 10)
    return [{"theta": float(a), "thetadot": float(b)} for a in th for b in td]


def stability_region(dtheta_deg: float = 5.0, dthetadot: float = 0.1, duration: float = 10.0,
                     store: str | Path | None = None, workers: int | None = None,
                     scheduler: Any = None, progress: bool = True,
                     params: dict | None = None) -> list[dict]:
    """Classify every cell of Gamma through :func:`symgait.lyapunov.sweep.run_sweep`.

    Every argument is checked before the first cell runs (the grid, the run
    length, the total work, the workers and the parameters).

    Parameters
    ----------
    dtheta_deg, dthetadot : float
        Grid steps (:func:`grid`).
    duration : float
        Simulated time per cell [s].
    store : path, optional
        Directory of per-cell results (resume after an interrupt).
    workers : int, optional
        Local processes, 1 to :data:`MAX_WORKERS` (default: the CPU count).
    scheduler : str or distributed.Client, optional
        Dask scheduler instead of local processes.
    progress : bool
        tqdm progress bar.
    params : dict, optional
        Overrides of the Table 3.3 parameters (``StandingParams.table33(**params)``).

    Returns
    -------
    list of dict
        :func:`classify_cell` of every cell, in grid order.

    Examples
    --------
    >>> res = stability_region(30.0, 1.85, duration=5.0, workers=1, progress=False)
    >>> [r["outcome"] for r in res]
    ['leaves', 'leaves', 'leaves', 'falls', 'leaves', 'leaves', 'falls', 'leaves', 'leaves']
    """
    from symgait.lyapunov.controller import H_DEFAULT, check_inputs
    from symgait.lyapunov.sweep import run_sweep
    from symgait.standing.params import StandingParams

    cells = grid(dtheta_deg, dthetadot)
    duration = check_inputs(0.0, 0.0, duration, H_DEFAULT, 1e4, 2e3, 0.0, "rk4")[2]
    require_work("cells * duration / h", len(cells) * duration / H_DEFAULT, MAX_REGION_STEPS,
                 "integration steps of the whole region", value=f"{len(cells)} cells x "
                 f"{duration:g} s / {H_DEFAULT:g} s")
    if workers is not None:
        workers = require_int("workers", workers, 1, MAX_WORKERS)
    StandingParams.table33(**(params or {}))  # the parameters are valid before any cell runs
    cells = [dict(c, duration=float(duration), params=params or {}) for c in cells]
    return run_sweep("symgait.lyapunov.region:classify_cell", cells, store=store,
                     workers=workers, scheduler=scheduler, progress=progress,
                     desc="stability region")
