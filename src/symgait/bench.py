"""``symgait bench``: our code against the baseline a user would reach for.

Benchmarks live in :mod:`symgait.benchmarks` (``bench_<area>.py``, shipped
with the package).  Each module defines ``run(quick: bool) -> list[dict]`` returning rows with
``name``, ``ours_s``, ``baseline``, ``baseline_s`` and ``ratio``
(``baseline_s / ours_s``; > 1 means we are faster), timed side by side in the
same run as medians of repeats.

Examples
--------
>>> from symgait.bench import median_time
>>> median_time(lambda: sum(range(10)), repeats=3) >= 0
True
"""

from __future__ import annotations

import importlib
import statistics
import time
from collections.abc import Callable
from typing import Any


def median_time(fn: Callable[[], Any], repeats: int = 5) -> float:
    """Median wall time of ``fn()`` over ``repeats`` calls, in seconds.

    Parameters
    ----------
    fn : callable
        Called with no arguments; its result is discarded.
    repeats : int, optional
        Number of timed calls (default 5; at least 1).

    Returns
    -------
    float
        The median of the ``repeats`` wall times (``time.perf_counter``), in seconds.

    Raises
    ------
    InputError
        If ``repeats`` is not an integer >= 1.

    Examples
    --------
    >>> t = median_time(lambda: sum(range(100)), repeats=3)
    >>> 0 <= t < 1
    True
    """
    from symgait.errors import require_int

    times = []
    for _ in range(require_int("repeats", repeats, lower=1)):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def row(name: str, ours_s: float, baseline: str, baseline_s: float, **extra: Any) -> dict:
    """One benchmark result row (the public JSON fields plus extras).

    Parameters
    ----------
    name : str
        What was measured.
    ours_s : float
        Our median time, in seconds.
    baseline : str
        The baseline a user would reach for (library and call).
    baseline_s : float
        The baseline's median time, measured in the same run, in seconds.
    **extra
        Further fields (``note``, sizes, ...), added to the row as given.

    Returns
    -------
    dict
        ``name``, ``ours_s``, ``baseline``, ``baseline_s``, ``ratio``
        (``baseline_s / ours_s``, > 1 means we are faster; ``inf`` when
        ``ours_s`` is 0) and the extras.

    Examples
    --------
    >>> r = row("demo", 0.5, "numpy", 1.0, note="n=10")
    >>> r["ratio"], r["note"]
    (2.0, 'n=10')
    """
    out = {"name": name, "ours_s": ours_s, "baseline": baseline, "baseline_s": baseline_s,
           "ratio": baseline_s / ours_s if ours_s > 0 else float("inf")}
    out.update(extra)
    return out


def measure_process(argv: list[str]) -> tuple[float, float]:
    """Wall time [s] and peak resident memory [MB] of the command ``argv``.

    The command runs in a grandchild so that the peak is its own (``RUSAGE_CHILDREN``);
    standard output is discarded.

    Parameters
    ----------
    argv : list of str
        The command and its arguments.

    Returns
    -------
    tuple of float
        ``(seconds, megabytes)``.

    Examples
    --------
    >>> import sys
    >>> t, mb = measure_process([sys.executable, "-c", "pass"])
    >>> t > 0 and mb > 1
    True
    """
    import subprocess
    import sys

    code = ("import resource, subprocess, sys, time; t = time.perf_counter(); "
            "r = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL); "
            "print(time.perf_counter() - t, "
            "resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss, r.returncode)")
    out = subprocess.run([sys.executable, "-c", code, *argv], capture_output=True, text=True,
                         check=True).stdout.split()
    if out[2] != "0":
        raise RuntimeError(f"{' '.join(argv)} exited {out[2]}")
    return float(out[0]), float(out[1]) / 1024.0


def measure_command(args: list[str]) -> tuple[float, float]:
    """:func:`measure_process` of ``symgait ARGS`` (a fresh interpreter).

    Parameters
    ----------
    args : list of str
        The command line after ``symgait``.

    Returns
    -------
    tuple of float
        ``(seconds, megabytes)``.

    Examples
    --------
    >>> t, mb = measure_command(["--version"])
    >>> t > 0 and mb > 1
    True
    """
    import sys

    return measure_process([sys.executable, "-m", "symgait.cli", *args])


def bench_modules() -> list[str]:
    """Names of the benchmark modules shipped in :mod:`symgait.benchmarks`.

    Returns
    -------
    list of str
        Module names (``"bench_standing"``, ...), sorted.

    Examples
    --------
    >>> "bench_standing" in bench_modules()
    True
    """
    import pkgutil

    import symgait.benchmarks as pkg

    return sorted(m.name for m in pkgutil.iter_modules(pkg.__path__) if m.name.startswith("bench_"))


def run_benchmarks(*, quick: bool = False, only: str | None = None) -> list[dict]:
    """Run every benchmark module (optionally only those whose name contains ``only``).

    Parameters
    ----------
    quick : bool
        Smaller sizes (a smoke run).
    only : str, optional
        Run the modules whose name contains this text (``"standing"``).

    Returns
    -------
    list of dict
        The rows of every module run; a module whose baseline library is
        missing gives one row with ``"skipped"`` saying what to install.

    Examples
    --------
    >>> run_benchmarks(only="no-such-area")
    []
    """
    rows: list[dict] = []
    for name in bench_modules():
        if only and only not in name:
            continue
        try:
            mod = importlib.import_module(f"symgait.benchmarks.{name}")
            rows.extend(mod.run(quick))
        except ModuleNotFoundError as exc:
            if exc.name and exc.name.split(".")[0] == "symgait":
                raise
            rows.append({"name": f"{name.removeprefix('bench_')}: skipped", "ours_s": None,
                         "baseline": exc.name, "baseline_s": None, "ratio": None,
                         "skipped": f"baseline library {exc.name!r} is not installed "
                                    '(pip install "symgait[bench]")'})
    return rows


def format_bench(rows: list[dict]) -> str:
    """A text table of benchmark rows.

    Parameters
    ----------
    rows : list of dict
        Rows as made by :func:`row` (or with a ``skipped`` reason).

    Returns
    -------
    str
        One header line and one line per row (name, times, baseline, ratio,
        note; a skipped row shows its reason).

    Examples
    --------
    >>> print(format_bench([row("demo", 0.5, "numpy", 1.0)]).splitlines()[1].split())
    ['demo', '0.5', 'numpy', '1', '2']
    """
    head = f"{'name':44s} {'ours [s]':>10s} {'baseline':34s} {'base [s]':>10s} {'ratio':>8s}"
    lines = [head]
    for r in rows:
        if r.get("skipped"):
            lines.append(f"{r['name'][:44]:44s} {r['skipped']}")
            continue
        lines.append(f"{r['name'][:44]:44s} {r['ours_s']:10.4g} {r['baseline'][:34]:34s} "
                     f"{r['baseline_s']:10.4g} {r['ratio']:8.3g}"
                     + (f"  {r['note']}" if r.get("note") else ""))
    return "\n".join(lines)
