"""Run independent pieces of the reproduction in worker processes.

Checks and report sections are independent and seeded, so running them in
``jobs`` processes gives the same results as one process, sooner.  Workers
are started with ``spawn`` (no state shared with the parent) and end with
it, tasks are submitted longest first (durations of earlier runs are
remembered in the cache), and an interrupt stops every worker before it
propagates.

Examples
--------
>>> run_parallel([("math.sqrt", (4.0,))], jobs=1)
[2.0]
"""

from __future__ import annotations

import importlib
import json
import multiprocessing
import os
import time
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from typing import Any

__all__ = ["default_jobs", "run_parallel"]

Task = tuple[str, tuple]


def default_jobs() -> int:
    """Worker processes to use by default: the CPUs this process may run on, at most 4.

    Returns
    -------
    int
        At least 1.

    Examples
    --------
    >>> default_jobs() >= 1
    True
    """
    try:
        n = len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        n = os.cpu_count() or 1
    return max(1, min(4, n))


def die_with_parent() -> None:
    """Worker initializer: on Linux, end this worker when the parent process dies.

    Returns
    -------
    None

    Examples
    --------
    >>> callable(die_with_parent)  # a ProcessPoolExecutor initializer
    True
    """
    import ctypes
    import signal

    try:
        libc = ctypes.CDLL("libc.so.6", use_errno=True)
        libc.prctl(1, int(signal.SIGTERM))  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):  # pragma: no cover - not Linux
        pass


def _call(path: str, args: tuple) -> tuple[Any, float]:
    module, _, name = path.rpartition(".")
    fn = getattr(importlib.import_module(module), name)
    t0 = time.perf_counter()
    out = fn(*args)
    return out, time.perf_counter() - t0


def _times_file() -> Any:
    from symgait.symbolic.cache import cache_dir

    return cache_dir() / "task-times.json"


def _load_times() -> dict[str, float]:
    try:
        return json.loads(_times_file().read_text())
    except (OSError, ValueError):
        return {}


def _save_times(times: dict[str, float]) -> None:
    from symgait.io import atomic_write_text

    try:
        atomic_write_text(_times_file(), json.dumps(times, indent=0, sort_keys=True))
    except (OSError, ValueError):
        pass


def run_parallel(tasks: Sequence[Task], *, jobs: int,
                 done: Callable[[int, Any], None] | None = None) -> list[Any]:
    """Call ``module.function(*args)`` for every task, in up to ``jobs`` processes.

    Parameters
    ----------
    tasks : sequence of (str, tuple)
        Dotted path of a module-level function and its (picklable) arguments.
    jobs : int
        Worker processes; 1 runs the tasks here, in order.
    done : callable, optional
        Called as ``done(index, result)`` when each task finishes (progress).

    Returns
    -------
    list
        The results, in the order of ``tasks``.

    Examples
    --------
    >>> run_parallel([("operator.add", (1, 2)), ("operator.mul", (3, 4))], jobs=1)
    [3, 12]
    """
    results: list[Any] = [None] * len(tasks)
    times = _load_times()
    key = [f"{p}{a!r}"[:200] for p, a in tasks]
    if jobs <= 1 or len(tasks) <= 1:
        for i, (path, args) in enumerate(tasks):
            results[i], times[key[i]] = _call(path, args)
            if done:
                done(i, results[i])
        _save_times(times)
        return results
    order = sorted(range(len(tasks)), key=lambda i: -times.get(key[i], 0.0))
    ctx = multiprocessing.get_context("spawn")
    ex = ProcessPoolExecutor(min(jobs, len(tasks)), mp_context=ctx, initializer=die_with_parent)
    try:
        pending = {ex.submit(_call, *tasks[i]): i for i in order}
        while pending:
            finished, _ = wait(pending, return_when=FIRST_COMPLETED)
            for fut in finished:
                i = pending.pop(fut)
                results[i], times[key[i]] = fut.result()
                if done:
                    done(i, results[i])
    except BaseException:
        stop_workers(ex)
        raise
    ex.shutdown(wait=True)
    _save_times(times)
    return results


def stop_workers(ex: ProcessPoolExecutor, timeout: float = 5.0) -> None:
    """Stop a process pool now (after an error or an interrupt): no worker outlives it.

    Terminates every worker, cancels what is queued, and reaps each worker
    (killing one that has not ended within ``timeout`` seconds).

    Parameters
    ----------
    ex : concurrent.futures.ProcessPoolExecutor
        The pool.
    timeout : float
        Seconds to wait for each worker after SIGTERM, and again after SIGKILL.

    Returns
    -------
    None

    Examples
    --------
    >>> ex = ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("spawn"))
    >>> stop_workers(ex)                     # a pool that never started a worker
    """
    procs = list((getattr(ex, "_processes", None) or {}).values())
    for proc in procs:
        proc.terminate()
    ex.shutdown(wait=False, cancel_futures=True)
    for proc in procs:
        proc.join(timeout=timeout)
        if proc.is_alive():
            proc.kill()
            proc.join(timeout=timeout)
