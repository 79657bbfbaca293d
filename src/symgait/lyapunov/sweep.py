"""One sweep layer: serial, a local process pool, or a Dask distributed cluster.

A sweep maps a module-level function over *cells* (JSON-able dicts of
arguments).  Every finished cell is written at once as its own JSON file
(``<store>/<key>.json``, atomically), keyed by a hash of the function name and
the cell, so an interrupted sweep resumes without recomputing finished
cells.  Results come back in cell order and do not depend on the backend.

Backends: ``workers=1`` runs serially; by default a
:class:`concurrent.futures.ProcessPoolExecutor`; ``scheduler="tcp://..."`` (or
a ``distributed.Client``) sends the cells to a Dask cluster.

Examples
--------
>>> from symgait.lyapunov.sweep import run_sweep
>>> run_sweep("symgait.lyapunov.sweep:demo_cell", [{"x": 3.0, "y": 4.0}], workers=1,
...           progress=False)
[{'x': 3.0, 'y': 4.0, 'hypot': 5.0}]
"""

from __future__ import annotations

import hashlib
import importlib
import json
import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from symgait.errors import InputError, require_int
from symgait.io import atomic_write_text


def demo_cell(x: float, y: float = 0.0, sleep: float = 0.0) -> dict:
    """A trivial sweep function (used by the examples and tests).

    Parameters
    ----------
    x, y : float
        Coordinates.
    sleep : float, optional
        Seconds to sleep first (to test interruption and scheduling).

    Returns
    -------
    dict
        ``x``, ``y`` and ``hypot``.

    Examples
    --------
    >>> demo_cell(3.0, 4.0)
    {'x': 3.0, 'y': 4.0, 'hypot': 5.0}
    """
    import math
    import time

    if sleep:
        time.sleep(sleep)
    return {"x": x, "y": y, "hypot": math.hypot(x, y)}


def resolve(func: str | Callable[..., Any]) -> Callable[..., Any]:
    """A function from ``"module:name"`` (or the callable itself).

    Parameters
    ----------
    func : str or callable
        ``"module:name"`` or a callable.

    Returns
    -------
    callable

    Examples
    --------
    >>> resolve("symgait.lyapunov.sweep:demo_cell") is demo_cell
    True
    """
    if callable(func):
        return func
    mod, _, name = func.partition(":")
    return getattr(importlib.import_module(mod), name)


def func_name(func: str | Callable[..., Any]) -> str:
    """``"module:name"`` of a sweep function.

    Parameters
    ----------
    func : str or callable
        ``"module:name"`` (returned as is) or a module-level callable.

    Returns
    -------
    str

    Examples
    --------
    >>> func_name(demo_cell)
    'symgait.lyapunov.sweep:demo_cell'
    """
    if isinstance(func, str):
        return func
    return f"{func.__module__}:{func.__qualname__}"


def cell_key(func: str | Callable[..., Any], cell: dict) -> str:
    """Stable key of one cell of one sweep function.

    Parameters
    ----------
    func : str or callable
        The sweep function.
    cell : dict
        Its keyword arguments (JSON-serialisable; other numbers as floats).

    Returns
    -------
    str
        24 hexadecimal digits of a SHA-256 (independent of key order).

    Examples
    --------
    >>> cell_key(demo_cell, {"x": 1, "y": 2}) == cell_key("symgait.lyapunov.sweep:demo_cell",
    ...                                                   {"y": 2, "x": 1})
    True
    """
    text = json.dumps({"f": func_name(func), "cell": cell}, sort_keys=True, default=float)
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def call_cell(func: str, cell: dict) -> Any:
    """Evaluate one cell (module level so that process pools and Dask can pickle it).

    Parameters
    ----------
    func : str
        ``"module:name"`` of the sweep function.
    cell : dict
        Its keyword arguments.

    Returns
    -------
    object
        What the function returns.

    Examples
    --------
    >>> call_cell("symgait.lyapunov.sweep:demo_cell", {"x": 0.0, "y": 2.0})["hypot"]
    2.0
    """
    return resolve(func)(**cell)


def _load(path: Path) -> tuple[bool, Any]:
    try:
        data = json.loads(path.read_text())
        return True, data["result"]
    except (OSError, ValueError, KeyError):
        return False, None


def store_directory(store: str | os.PathLike[str]) -> Path:
    """The directory of per-cell results, created if missing (with its parents).

    Parameters
    ----------
    store : path-like
        A directory, or a path where one can be made.

    Returns
    -------
    pathlib.Path

    Raises
    ------
    InputError
        Naming ``store``: the path is a file, or cannot be created or written.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> store_directory(pathlib.Path(tempfile.mkdtemp()) / "cells").is_dir()
    True
    """
    root = Path(store)
    if str(store) == "":
        raise InputError("store", str(store), "must be a directory path")
    if root.exists() and not root.is_dir():
        raise InputError("store", str(store), "exists and is not a directory (the per-cell "
                         "results go into a directory)")
    try:
        root.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError("store", str(store), f"cannot be created ({exc.strerror or exc})") \
            from None
    if not os.access(root, os.W_OK | os.X_OK):
        raise InputError("store", str(store), "is not a writable directory")
    return root


def run_sweep(func: str | Callable[..., Any], cells: Sequence[dict], *,
              store: str | os.PathLike[str] | None = None, workers: int | None = None,
              scheduler: Any = None, progress: bool = True, desc: str = "sweep") -> list[Any]:
    """Evaluate ``func(**cell)`` for every cell; resume from ``store``.

    Parameters
    ----------
    func : str or callable
        ``"module:name"`` of a module-level function (or the function).
    cells : sequence of dict
        Keyword arguments of each evaluation (JSON-able).
    store : path, optional
        Directory of per-cell result files; finished cells found there are
        not recomputed.
    workers : int, optional
        Local processes, at least 1 (default: CPU count; ``1`` = serial, in-process;
        never more than there are cells to run).
    scheduler : str or distributed.Client, optional
        Dask scheduler address (``tcp://host:port``) or client.
    progress : bool
        Show a tqdm progress bar.
    desc : str, optional
        Label of the progress bar (default ``"sweep"``).

    Returns
    -------
    list
        ``func(**cell)`` for each cell, in order.
    """
    from tqdm.auto import tqdm

    name = func_name(func)
    cells = [dict(c) for c in cells]
    results: list[Any] = [None] * len(cells)
    done = [False] * len(cells)
    if workers is not None:
        workers = require_int("workers", workers, 1, None)
    root = store_directory(store) if store is not None else None
    paths: list[Path | None] = [None] * len(cells)
    if root is not None:
        for i, c in enumerate(cells):
            paths[i] = root / f"{cell_key(name, c)}.json"
            if paths[i].exists():
                done[i], results[i] = _load(paths[i])
    todo = [i for i in range(len(cells)) if not done[i]]
    bar = tqdm(total=len(cells), initial=len(cells) - len(todo), desc=desc, disable=not progress,
               unit="cell")

    def finish(i: int, value: Any) -> None:
        results[i] = value
        if paths[i] is not None:
            atomic_write_text(paths[i], json.dumps({"func": name, "cell": cells[i],
                                                    "result": value}, default=float) + "\n")
        bar.update(1)

    try:
        if not todo:
            pass
        elif scheduler is not None:
            _run_dask(name, cells, todo, scheduler, finish)
        elif (workers or os.cpu_count() or 1) <= 1 or len(todo) == 1:
            f = resolve(func)
            for i in todo:
                finish(i, f(**cells[i]))
        else:
            _run_pool(name, cells, todo, workers or os.cpu_count() or 1, finish)
    finally:
        bar.close()
    return results


def _run_pool(name: str, cells: list[dict], todo: list[int], workers: int,
              finish: Callable[[int, Any], None]) -> None:
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor, as_completed

    ctx = mp.get_context("spawn")
    ex = ProcessPoolExecutor(max_workers=min(workers, len(todo)), mp_context=ctx,
                             initializer=worker_init)
    complete = False
    try:
        futs = {ex.submit(call_cell, name, cells[i]): i for i in todo}
        for fut in as_completed(futs):
            finish(futs[fut], fut.result())
        complete = True
    finally:
        if not complete:  # an error or an interrupt: stop the workers now, never orphan them
            from symgait.verify.parallel import stop_workers

            stop_workers(ex)
        else:
            ex.shutdown(wait=True)


def worker_init() -> None:
    """Initializer of sweep workers: die with the parent; leave SIGINT to the parent.

    The parent stops its workers when it is interrupted (they ignore the terminal's
    SIGINT, so an interrupt prints no worker tracebacks), and on Linux a worker whose
    parent dies gets SIGTERM (``PR_SET_PDEATHSIG``).

    Returns
    -------
    None

    Examples
    --------
    >>> callable(worker_init)  # a ProcessPoolExecutor initializer
    True
    """
    import signal

    from symgait.verify.parallel import die_with_parent

    die_with_parent()
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _run_dask(name: str, cells: list[dict], todo: list[int], scheduler: Any,
              finish: Callable[[int, Any], None]) -> None:
    try:
        from distributed import Client, as_completed
    except ImportError:  # pragma: no cover - dask is a test/optional dependency
        raise InputError("scheduler", scheduler,
                         "needs dask.distributed (pip install 'symgait[dask]')") from None
    own = not isinstance(scheduler, Client)
    try:
        client = Client(scheduler, timeout=10) if own else scheduler
    except (OSError, TimeoutError, ValueError) as exc:
        raise InputError("scheduler", scheduler,
                         f"must be the address of a running Dask scheduler ({exc})") from None
    try:
        futs = client.map(call_cell, [name] * len(todo), [cells[i] for i in todo],
                          key=[f"cell-{cell_key(name, cells[i])}" for i in todo], pure=False)
        index = {f.key: i for f, i in zip(futs, todo, strict=True)}
        try:
            for fut in as_completed(futs):
                finish(index[fut.key], fut.result())
        except BaseException:
            client.cancel(futs)
            raise
    finally:
        if own:
            client.close()
