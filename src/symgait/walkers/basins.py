"""Basins of attraction of the walkers' period-one gaits.

A state just after heel strike is *recoverable* when its sequence of strides
reaches the period-one gait within ``strides`` strides to ``tol`` (max norm
over the whole state); it fails when a stride ends in a fall, without a heel
strike (grazing included) or diverges.  States are given in a section plane:
for the simplest walker ``(theta, thetadot)`` with ``phi = 2 theta`` and
``phidot = thetadot (1 - cos 2 theta)`` completed (the state just after a
heel strike, as in Garcia et al. 1998 and Schwab and Wisse 2001); for the
others the named state columns, the rest taken from the gait's fixed point.

Every point's strides are the compiled, batched stride map
(:mod:`~symgait.walkers.stridemap`); large sets run in chunks, in-process,
over local processes or on a Dask cluster (:mod:`symgait.lyapunov.sweep`),
each finished chunk stored in symgait's cache so that an interrupted run
resumes; every route gives the same result as the serial one (each point's
strides do not depend on the others).

Examples
--------
>>> r = basin("simplest", grid=3, span=(0.199, 0.201, -0.201, -0.199), strides=60)
>>> int(r.recoverable.sum()), r.area_fraction, r.status[0]
(9, 1.0, 'converged')
>>> f = basin("simplest", points=[[0.5, -0.1]])
>>> int(f.strides[0]), f.status
(1, ['fall'])
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from symgait.errors import (
    InputError,
    require_choice,
    require_int,
    require_range,
    require_work,
)
from symgait.results import Result

#: Default section plane of each walker (state columns of a grid).
SECTION = {"simplest": ("theta", "thetadot"), "compass": ("theta_sdot", "theta_nsdot"),
           "fivelink": ("th1dot", "th2dot")}
#: Default span of a grid ``(lo1, hi1, lo2, hi2)`` in the section plane, at the default slope.
SPAN = {"simplest": (0.1, 0.8, -0.8, -0.1), "compass": (-2.5, -0.5, -3.5, 3.5),
        "fivelink": (-6.0, 0.0, -3.0, 5.0)}
#: Outcome of a point, by code: converged to the gait, or how it failed.
OUTCOMES = ("converged", "fall", "no strike", "diverged", "not converged")
CONVERGED, NOT_CONVERGED = 0, 4
#: Points per chunk of a large basin.
CHUNK = 16384
#: Above this many points a basin runs in stored chunks (resumable); below it, at once.
LARGE = 131072
#: Largest grid side, number of points and strides per point.
MAX_GRID, MAX_POINTS, MAX_STRIDES = 3000, 10_000_000, 10_000
#: Largest total number of strides of one basin (points x strides).
MAX_WORK = 2e9


@dataclass(frozen=True)
class BasinResult(Result):
    """A basin of attraction of a walker's period-one gait.

    Attributes
    ----------
    model : str
        The walker.
    params : dict
        Its parameters (``gamma`` ...).
    columns : tuple of str
        The state columns of ``points`` (the section plane).
    points : ndarray (P, k)
        The points, in ``columns``.
    states : ndarray (P, n)
        The completed states just after heel strike.
    recoverable : ndarray (P,) of bool
        Reached the gait within ``strides_limit`` strides to ``tol``.
    strides : ndarray (P,) of int
        Strides to convergence, or to the failure; ``strides_limit`` if neither.
    outcome : ndarray (P,) of int
        Index into :data:`OUTCOMES`.
    state : tuple of str
        Names of the state components.
    fixed_point : ndarray (n,)
        The gait's fixed point (state just after heel strike).
    strides_limit : int
        The ``strides`` argument.
    tol : float
        Convergence tolerance (max norm).
    grid : int or None
        Points per axis of a grid (``None`` for given points).
    span : tuple or None
        ``(lo1, hi1, lo2, hi2)`` of a grid.

    Examples
    --------
    >>> r = basin("simplest", points=[[0.2003, -0.1998]])
    >>> r.recoverable.tolist(), r.as_dict()["status"]
    ([True], ['converged'])
    """

    model: str
    params: dict[str, float]
    columns: tuple[str, ...]
    points: np.ndarray
    states: np.ndarray
    recoverable: np.ndarray
    strides: np.ndarray
    outcome: np.ndarray
    state: tuple[str, ...]
    fixed_point: np.ndarray
    strides_limit: int
    tol: float
    grid: int | None = None
    span: tuple[float, float, float, float] | None = None

    @property
    def area_fraction(self) -> float | None:
        """Share of a grid's points that are recoverable (``None`` for given points)."""
        return float(self.recoverable.mean()) if self.grid is not None else None

    @property
    def status(self) -> list[str]:
        """The outcome of each point by name."""
        return [OUTCOMES[int(c)] for c in self.outcome]

    def as_dict(self) -> dict[str, Any]:
        """Plain-JSON form (the CLI's ``--json``)."""
        section = {c: float(self.fixed_point[self.state.index(c)]) for c in self.columns}
        counts = {name: int(np.sum(self.outcome == k)) for k, name in enumerate(OUTCOMES)}
        return {
            "model": self.model,
            "params": {k: float(v) for k, v in self.params.items()},
            "columns": list(self.columns),
            "fixed_point": {k: float(v) for k, v in zip(self.state, self.fixed_point,
                                                          strict=True)},
            "fixed_point_section": section,
            "strides_limit": int(self.strides_limit),
            "tol": float(self.tol),
            "grid": self.grid,
            "span": None if self.span is None else [float(v) for v in self.span],
            "n_points": int(len(self.recoverable)),
            "area_fraction": self.area_fraction,
            "counts": counts,
            "points": self.points.tolist(),
            "recoverable": [bool(v) for v in self.recoverable],
            "strides": [int(v) for v in self.strides],
            "status": self.status,
        }


def grid_points(span: Sequence[float], grid: int) -> np.ndarray:
    """``grid x grid`` points covering ``span = (lo1, hi1, lo2, hi2)``, the first axis fastest.

    Parameters
    ----------
    span : sequence of float
        ``(lo1, hi1, lo2, hi2)``: the ranges of the two section coordinates.
    grid : int
        Points per axis (>= 1; 1 gives the lower corner).

    Returns
    -------
    numpy.ndarray
        Shape ``(grid**2, 2)``.

    Examples
    --------
    >>> grid_points((0, 1, 0, 2), 2).tolist()
    [[0.0, 0.0], [1.0, 0.0], [0.0, 2.0], [1.0, 2.0]]
    """
    a = np.linspace(span[0], span[1], grid)
    b = np.linspace(span[2], span[3], grid)
    A, B = np.meshgrid(a, b)
    return np.column_stack([A.ravel(), B.ravel()])


def _check_span(span: Any) -> tuple[float, float, float, float]:
    try:
        vals = tuple(float(v) for v in span)
    except (TypeError, ValueError):
        raise InputError("span", span, "must be four numbers lo1, hi1, lo2, hi2") from None
    if len(vals) != 4 or not all(math.isfinite(v) for v in vals):
        raise InputError("span", span, "must be four finite numbers lo1, hi1, lo2, hi2")
    if not (vals[0] < vals[1] and vals[2] < vals[3]):
        raise InputError("span", span, "must have lower < upper on both axes (lo1 < hi1, "
                         "lo2 < hi2)")
    return vals  # type: ignore[return-value]


def _check_columns(model: str, columns: Any, state: tuple[str, ...]) -> tuple[str, ...]:
    cols = tuple(columns)
    bad = [c for c in cols if c not in state]
    if not cols or bad or len(set(cols)) != len(cols):
        raise InputError("columns", list(cols), f"must be distinct state names of {model} "
                         f"({', '.join(state)})")
    return cols


def _check_points(points: Any, width: int) -> np.ndarray:
    from symgait.errors import require_array

    if width == 1 and isinstance(points, (list, tuple, np.ndarray)) and len(points) \
            and np.isscalar(points[0]):
        points = [[v] for v in points]
    P = require_array("points", points, shape=(None, width), min_rows=1)
    require_work("points", len(P), MAX_POINTS, "points")
    return P


def read_points(path: Any, model: str, *, argument: str = "points"
                ) -> tuple[tuple[str, ...], np.ndarray]:
    """Points of a CSV file whose header names state columns of ``model``.

    Parameters
    ----------
    path : path-like
        The CSV file (:func:`symgait.io.read_csv`).
    model : str
        The walker.
    argument : str
        The parameter the file came from (named in errors).

    Returns
    -------
    (tuple of str, ndarray)
        The columns and the points.  Every header name must be a state name
        of the model (a misspelt column is an error, not silently completed
        from the gait); rows must be complete and finite.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "p.csv"
    >>> _ = f.write_text("theta,thetadot\\n0.2,-0.2\\n")
    >>> read_points(f, "simplest")
    (('theta', 'thetadot'), array([[ 0.2, -0.2]]))
    """
    from symgait.io import read_csv
    from symgait.walkers.settings import model_info

    state = model_info(model).state
    table = read_csv(path, argument=argument)
    cols = tuple(table.names)
    bad = [c for c in cols if c not in state]
    if bad or len(set(cols)) != len(cols):
        raise InputError(argument, str(path), f"must have a header of distinct state names of "
                         f"{model} ({', '.join(state)}); unknown: {bad}")
    return cols, table.data


def complete_states(model: str, columns: Sequence[str], points: np.ndarray,
                    fixed_point: np.ndarray, state: Sequence[str]) -> np.ndarray:
    """Full states just after heel strike from section points.

    Named columns are taken; for the simplest walker a missing ``phi`` is
    ``2 theta`` and a missing ``phidot`` is ``thetadot (1 - cos 2 theta)``
    (the heel-strike surface and the impact map's image); every other missing
    component is the fixed point's.

    Examples
    --------
    >>> import numpy as np
    >>> x = complete_states("simplest", ("theta", "thetadot"), np.array([[0.2, -0.2]]),
    ...                     np.zeros(4), ("theta", "phi", "thetadot", "phidot"))
    >>> np.round(x, 5).tolist()
    [[0.2, 0.4, -0.2, -0.01579]]

    Parameters
    ----------
    model : str
        The walker (``"simplest"`` completes ``phi``, ``phidot`` as above).
    columns : sequence of str
        State names of the columns of ``points``.
    points : numpy.ndarray
        Shape ``(n, len(columns))``.
    fixed_point : numpy.ndarray
        The gait's full state, supplying the other components.
    state : sequence of str
        The model's state names, in order.

    Returns
    -------
    numpy.ndarray
        Shape ``(n, len(state))``.
    """
    X = np.tile(np.asarray(fixed_point, dtype=float), (len(points), 1))
    idx = {c: state.index(c) for c in columns}
    for j, c in enumerate(columns):
        X[:, idx[c]] = points[:, j]
    if model == "simplest":
        th, thd = X[:, 0], X[:, 2]
        if "phi" not in idx:
            X[:, 1] = 2 * th
        if "phidot" not in idx:
            X[:, 3] = thd * (1 - np.cos(2 * th))
    return X


def iterate(model: str, params: dict[str, float] | None, states: np.ndarray,
            fixed_point: np.ndarray, strides: int, tol: float, *, threads: int | None = None,
            progress: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Outcome codes and stride counts of each state's stride sequence (see :data:`OUTCOMES`).

    The stride map is applied to all unfinished states at once (one batched
    compiled call per stride); a state finishes when it is within ``tol`` of
    ``fixed_point`` (max norm, checked before the first stride too) or a
    stride fails.

    Parameters
    ----------
    model : str
        The walker (``"simplest"``, ``"compass"``, ...).
    params : dict of str to float or None
        Parameter overrides (None: the defaults).
    states : numpy.ndarray
        Shape ``(n, dim)``: full states just after heel strike.
    fixed_point : numpy.ndarray
        Shape ``(dim,)``: the gait's state.
    strides : int
        Largest number of strides per state.
    tol : float
        Convergence distance to ``fixed_point`` (max norm, state units).
    threads : int, optional
        Threads of the compiled batch call (default: its own choice).
    progress : bool, optional
        Show a tqdm bar on stderr (default False).

    Returns
    -------
    outcome : numpy.ndarray
        Shape ``(n,)``, int8: index into :data:`OUTCOMES`.
    count : numpy.ndarray
        Shape ``(n,)``, int64: strides taken until the outcome (``strides``
        when not converged, 0 when it started within ``tol``).
    """
    from tqdm.auto import tqdm

    from symgait.walkers.stridemap import parameter_vector, stride_map

    sm = stride_map(model)
    p = parameter_vector(sm.info, params)
    X = np.array(states, dtype=float)
    x_star = np.asarray(fixed_point, dtype=float)
    outcome = np.full(len(X), NOT_CONVERGED, dtype=np.int8)
    count = np.full(len(X), strides, dtype=np.int64)
    close = np.max(np.abs(X - x_star), axis=1) < tol
    outcome[close], count[close] = CONVERGED, 0
    active = np.flatnonzero(~close)
    for k in tqdm(range(1, strides + 1), desc=f"{model} basin", unit="stride",
                  disable=None if progress else True):
        if not len(active):
            break
        b = sm.strides(X[active], p, threads=threads)
        failed = ~b.ok
        outcome[active[failed]], count[active[failed]] = b.status[failed], k
        X[active] = b.x_next
        near = b.ok & (np.max(np.abs(b.x_next - x_star), axis=1) < tol)
        outcome[active[near]], count[active[near]] = CONVERGED, k
        active = active[~failed & ~near]
    return outcome, count


def basin_chunk(model: str, params: dict[str, float], states: list[list[float]],
                fixed_point: list[float], strides: int, tol: float, code: str) -> dict:
    """One chunk of a basin (JSON in and out, for process pools and Dask).

    ``code`` identifies the compiled stride (it only keys stored results).  In the main
    thread of the main process the batch runs on all CPUs (threads of the compiled
    call); in a pool's or a cluster's worker on one.

    Parameters
    ----------
    model : str
        The walker.
    params : dict of str to float
        Parameter overrides.
    states : list of list of float
        Full states just after heel strike.
    fixed_point : list of float
        The gait's state.
    strides : int
        Largest number of strides per state.
    tol : float
        Convergence distance (max norm).
    code : str
        Key of the compiled stride (unused here).

    Returns
    -------
    dict
        ``{"outcome": list of int, "strides": list of int}`` as :func:`iterate`.
    """
    import multiprocessing
    import threading

    from symgait.walkers.compiled import default_threads

    del code
    main = (multiprocessing.current_process().name == "MainProcess"
            and threading.current_thread() is threading.main_thread())
    outcome, count = iterate(model, params, np.array(states, dtype=float),
                             np.array(fixed_point, dtype=float), strides, tol,
                             threads=default_threads() if main else 1)
    return {"outcome": outcome.tolist(), "strides": count.tolist()}


def _code_key(model: str) -> str:
    """What a stored chunk's result depends on besides its cell: this module's and the stride
    map's source, and the compiled C (or the virtual machine)."""
    from symgait.symbolic.cache import source_key
    from symgait.walkers.stridemap import stride_map

    sm = stride_map(model)
    py = source_key(["symgait.walkers.basins", "symgait.walkers.stridemap"])[:20]
    if sm.compiled is None:
        return f"{py}:casadi:{model}"
    from symgait.walkers.compiled import stride_sources

    text = json.dumps(stride_sources(model), sort_keys=True)
    return f"{py}:c:" + hashlib.sha256(text.encode()).hexdigest()[:20]


def store_dir() -> Any:
    """Where finished chunks are kept (``<symgait cache>/walkers_basin``)."""
    from symgait.symbolic.cache import cache_dir

    return cache_dir() / "walkers_basin"


def _run_chunks(model: str, params: dict[str, float], X: np.ndarray, x_star: np.ndarray,
                strides: int, tol: float, workers: int | None, scheduler: Any,
                progress: bool) -> tuple[np.ndarray, np.ndarray]:
    from symgait.lyapunov.sweep import run_sweep

    code = _code_key(model)
    cells = [{"model": model, "params": params, "states": X[i:i + CHUNK].tolist(),
              "fixed_point": x_star.tolist(), "strides": strides, "tol": tol, "code": code}
             for i in range(0, len(X), CHUNK)]
    res = run_sweep("symgait.walkers.basins:basin_chunk", cells,
                    store=store_dir(), workers=workers or 1, scheduler=scheduler,
                    progress=progress, desc=f"{model} basin chunks")
    outcome = np.concatenate([np.asarray(r["outcome"], dtype=np.int8) for r in res])
    count = np.concatenate([np.asarray(r["strides"], dtype=np.int64) for r in res])
    return outcome, count


def _section_points(model: str, cols: tuple[str, ...], grid: Any, span: Any, points: Any
                    ) -> tuple[np.ndarray, tuple | None, int | None]:
    """The points (a grid over the span, or the given ones), the span and the grid side."""
    if (grid is None) == (points is None):
        raise InputError("grid", grid, "give exactly one of grid and points")
    if grid is None:
        if span is not None:
            raise InputError("span", span, "applies to a grid only (not to given points)")
        return _check_points(points, len(cols)), None, None
    grid = require_int("grid", grid, 1, MAX_GRID)
    if len(cols) != 2:
        raise InputError("columns", list(cols), "must name two state columns for a grid")
    box = _check_span(SPAN[model] if span is None else span)
    return grid_points(box, grid), box, grid


def _check_work(n_points: int, strides: Any, tol: Any, workers: Any
                ) -> tuple[int, float, int | None]:
    strides = require_int("strides", strides, 1, MAX_STRIDES)
    tol = require_range("tol", tol, 0.0, 1.0)
    require_work("strides", n_points * strides, MAX_WORK, f"strides ({n_points} points)",
                 value=strides)
    if workers is not None:
        workers = require_int("workers", workers, 1, 1024)
    return strides, tol, workers


def basin(
    model: str,
    params: dict[str, float] | None = None,
    *,
    grid: int | None = None,
    span: Sequence[float] | None = None,
    points: Any = None,
    columns: Sequence[str] | None = None,
    strides: int = 100,
    tol: float = 1e-6,
    workers: int | None = None,
    scheduler: Any = None,
    progress: bool = False,
) -> BasinResult:
    """The basin of attraction of ``model``'s period-one gait on a grid or at given points.

    Parameters
    ----------
    model : str
        ``"simplest"``, ``"compass"`` or ``"fivelink"``.
    params : dict, optional
        Walker parameters (e.g. ``{"gamma": 0.009}``); the gait is found by
        :func:`~symgait.walkers.poincare.find_gait`.
    grid : int, optional
        ``grid x grid`` points over ``span`` in the section plane ``columns``
        (default :data:`SECTION`).  Exactly one of ``grid`` and ``points``.
    span : sequence of 4 float, optional
        ``(lo1, hi1, lo2, hi2)`` of the grid (default :data:`SPAN`).
    points : array (P, len(columns)), optional
        The points, in ``columns``.
    columns : sequence of str, optional
        State columns of the points (default :data:`SECTION`; a grid needs two).
    strides : int
        Strides allowed to reach the gait (1 to 10000).
    tol : float
        Distance to the fixed point (max norm) that counts as reached, in (0, 1).
    workers : int, optional
        Local processes for the chunks of :data:`CHUNK` points (default 1:
        this process, on all CPUs through the threads of the compiled batch,
        usually the fastest on one machine).  More than :data:`LARGE` points,
        ``workers > 1`` or a ``scheduler`` run in stored chunks: an
        interrupted run resumes from the chunks already done.
    scheduler : str or distributed.Client, optional
        Dask scheduler address: the chunks run on that cluster.
    progress : bool
        Progress bars on stderr.

    Returns
    -------
    BasinResult

    Raises
    ------
    InputError
        For a bad argument (named), or if the walker has no gait at ``params``.

    Examples
    --------
    >>> r = basin("simplest", {"gamma": 0.009}, grid=2, span=(0.2, 0.201, -0.2, -0.199))
    >>> r.recoverable.tolist(), r.area_fraction
    ([True, True, True, True], 1.0)
    """
    from symgait.walkers.poincare import find_gait
    from symgait.walkers.settings import model_info

    require_choice("model", model, tuple(SECTION))
    info = model_info(model)
    cols = _check_columns(model, SECTION[model] if columns is None else columns, info.state)
    P, box, grid = _section_points(model, cols, grid, span, points)
    strides, tol, workers = _check_work(len(P), strides, tol, workers)
    gait = find_gait(model, params)
    X = complete_states(model, cols, P, gait.fixed_point, info.state)
    if len(X) <= LARGE and scheduler is None and (workers or 1) == 1:
        outcome, count = iterate(model, gait.params, X, gait.fixed_point, strides, tol,
                                 progress=progress)
    else:
        outcome, count = _run_chunks(model, gait.params, X, gait.fixed_point, strides, tol,
                                     workers, scheduler, progress)
    return BasinResult(model, dict(gait.params), cols, P, X, outcome == CONVERGED, count,
                       outcome, info.state, gait.fixed_point, strides, tol, grid, box)
