"""The registry of closed-form versus numeric checks.

A check is a function, registered with :func:`check`, that computes a
closed-form result and an independent numeric referee and returns one or more
:class:`CheckResult`.  ``symgait check`` and the test suite run every
registered check; the JSON fields of :meth:`CheckResult.as_dict` (``id``,
``model``, ``description``, ``status``, ``error``, ``tolerance``) are a public
interface.

Examples
--------
>>> from symgait.verify.checks import CheckResult
>>> r = CheckResult("demo.pi", "demo", "pi vs 22/7", 3.14159, 22 / 7, 1.3e-3, 1e-2)
>>> r.status
'pass'
"""

from __future__ import annotations

import importlib
import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

CheckFunction = Callable[[], "CheckResult | Iterable[CheckResult]"]


@dataclass(frozen=True)
class CheckResult:
    """One comparison of a closed form with a numeric referee.

    Parameters
    ----------
    id : str
        Unique id, ``<model>.<what>`` (dots separate levels).
    model : str
        Model key.
    description : str
        What is compared with what.
    closed_form : float or str
        Closed-form value (or a short summary).
    numeric : float or str
        Referee value (or a short summary).
    error : float
        The measured disagreement (absolute or relative, as the description says).
    tolerance : float
        Largest ``error`` that passes.
    """

    id: str
    model: str
    description: str
    closed_form: Any
    numeric: Any
    error: float
    tolerance: float

    @property
    def status(self) -> str:
        """``"pass"`` when the error is finite and within tolerance, else ``"fail"``."""
        ok = isinstance(self.error, (int, float)) and math.isfinite(self.error)
        return "pass" if ok and self.error <= self.tolerance else "fail"

    def as_dict(self) -> dict[str, Any]:
        """Plain-JSON form."""
        return {
            "id": self.id,
            "model": self.model,
            "description": self.description,
            "closed_form": _jsonable(self.closed_form),
            "numeric": _jsonable(self.numeric),
            "status": self.status,
            "error": float(self.error) if _is_num(self.error) else None,
            "tolerance": float(self.tolerance),
        }


def _is_num(x: Any) -> bool:
    return isinstance(x, (int, float)) and math.isfinite(float(x))


def _jsonable(x: Any) -> Any:
    if isinstance(x, (str, bool)) or x is None:
        return x
    try:
        f = float(x)
    except (TypeError, ValueError):
        return str(x)
    return f if math.isfinite(f) else str(f)


@dataclass(frozen=True)
class _Registered:
    name: str
    model: str
    func: CheckFunction
    heavy: bool = False


_REGISTRY: list[_Registered] = []


def check(model: str, *, heavy: bool = False) -> Callable[[CheckFunction], CheckFunction]:
    """Register a check function for ``model``.

    The function takes no arguments and returns a :class:`CheckResult` or an
    iterable of them.  ``heavy`` checks (minutes, not seconds) run only with
    ``symgait check --full`` and ``symgait reproduce --full``.

    Parameters
    ----------
    model : str
        Model key of the check.
    heavy : bool, optional
        Run only in full mode (default False).

    Returns
    -------
    callable
        Decorator that registers the function (once per qualified name) and
        returns it unchanged.
    """

    def deco(func: CheckFunction) -> CheckFunction:
        name = f"{func.__module__}.{func.__qualname__}"
        if not any(r.name == name for r in _REGISTRY):
            _REGISTRY.append(_Registered(name, model, func, heavy))
        return func

    return deco


def registered_checks(
    models: Iterable[str] | None = None, *, full: bool = False
) -> list[_Registered]:
    """Import the check modules of ``models`` (default: all) and list their checks.

    Heavy checks are listed only when ``full`` is true.

    Parameters
    ----------
    models : iterable of str or None, optional
        Model keys (None: every available model).
    full : bool, optional
        Include heavy checks.

    Returns
    -------
    list of _Registered
        The registrations (``name``, ``model``, ``func``, ``heavy``) in
        registration order.
    """
    from symgait.models import available_models, model_module

    names = list(models) if models is not None else available_models()
    for name in names:
        for mod in getattr(model_module(name), "CHECK_MODULES", ()):
            importlib.import_module(mod)
    return [r for r in _REGISTRY if r.model in names and (full or not r.heavy)]


def all_registered() -> list[_Registered]:
    """Every registered check of every model, heavy ones included (imports the check modules).

    Returns
    -------
    list
        The registrations (``name``, ``model``, ``func``, ``heavy``).

    Examples
    --------
    >>> any(r.model == "standing" for r in all_registered())
    True
    """
    return registered_checks(None, full=True)


_RESULTS: dict[str, list[CheckResult]] = {}


def results_of(reg: _Registered) -> list[CheckResult]:
    """The results of one registered check, computed once per process (see :func:`run_one`).

    Parameters
    ----------
    reg : registration
        An entry of :func:`registered_checks`.

    Returns
    -------
    list of CheckResult
        Its results.

    Examples
    --------
    >>> reg = [r for r in all_registered() if r.model == "standing"][0]
    >>> results_of(reg) is results_of(reg)
    True
    """
    if reg.name not in _RESULTS:
        _RESULTS[reg.name] = run_one(reg)
    return _RESULTS[reg.name]


def record_results(name: str, results: list[CheckResult]) -> None:
    """Keep the results of check ``name`` computed elsewhere (a worker process) for this process.

    Parameters
    ----------
    name : str
        The registered check's name.
    results : list of CheckResult
        Its results.

    Returns
    -------
    None

    Examples
    --------
    >>> record_results("demo.check", [])
    """
    _RESULTS[name] = list(results)


def run_checks(
    models: Iterable[str] | None = None, *, progress: bool = False, full: bool = False,
    jobs: int = 1,
) -> list[CheckResult]:
    """Run the registered checks of ``models`` and return all results.

    A check function that raises is reported as one failing result, so one
    broken check never hides the others.  Results are kept for the rest of
    the process (:func:`results_of`), so the report and the coverage table
    do not run a check twice.

    Parameters
    ----------
    models : iterable of str, optional
        Model keys (default: all).
    progress : bool
        Show a progress bar.
    full : bool
        Include the heavy checks.
    jobs : int
        Worker processes (:func:`symgait.verify.parallel.run_parallel`); the
        results do not depend on it (every check is seeded).

    Returns
    -------
    list of CheckResult
        Every result, in registration order.

    Examples
    --------
    >>> rs = run_checks(["standing"])  # doctest: +SKIP
    """
    from tqdm.auto import tqdm

    from symgait.verify.parallel import run_parallel

    regs = registered_checks(models, full=full)
    todo = [r for r in regs if r.name not in _RESULTS]
    with tqdm(total=len(regs), initial=len(regs) - len(todo), desc="checks",
              disable=not progress, unit="check") as bar:
        def done(i: int, out: list[CheckResult]) -> None:
            record_results(todo[i].name, out)
            bar.update()

        run_parallel([("symgait.verify.checks.run_named", (r.name,)) for r in todo],
                     jobs=jobs, done=done)
    results: list[CheckResult] = []
    for reg in regs:
        results.extend(_RESULTS[reg.name])
    return results


def run_named(name: str) -> list[CheckResult]:
    """Run the registered check function called ``name`` (for worker processes).

    Parameters
    ----------
    name : str
        ``module.function`` of the check.

    Returns
    -------
    list of CheckResult
        Its results (a failing result if it raised).

    Examples
    --------
    >>> run_named("no.such")
    Traceback (most recent call last):
    ...
    KeyError: 'no.such'
    """
    return run_one(registration(name))


def registration(name: str) -> _Registered:
    """The registered check function called ``name`` (``module.function``).

    Parameters
    ----------
    name : str
        Its name.

    Returns
    -------
    registration
        ``name``, ``model``, ``func``, ``heavy``.

    Examples
    --------
    >>> registration("symgait.walking.checks.basin_grids").model
    'walking'
    """
    for reg in all_registered():
        if reg.name == name:
            return reg
    raise KeyError(name)


def run_one(reg: _Registered) -> list[CheckResult]:
    """Run one registered check function, turning an exception into a failure.

    Parameters
    ----------
    reg : _Registered
        A registration of :func:`registered_checks`.

    Returns
    -------
    list of CheckResult
        The check's results, or one failing result (error ``inf``) naming the
        exception it raised.
    """
    try:
        out = reg.func()
        return [out] if isinstance(out, CheckResult) else list(out)
    except Exception as exc:  # noqa: BLE001 - a broken check is a failing check
        return [
            CheckResult(
                reg.name, reg.model, f"check raised {type(exc).__name__}: {exc}",
                "-", "-", math.inf, 0.0,
            )
        ]


def format_table(results: list[CheckResult]) -> str:
    """A fixed-width text table of check results.

    Parameters
    ----------
    results : list of CheckResult
        Results to list.

    Returns
    -------
    str
        One line per result (long cells cut with ``~``) and a pass/fail count.

    Examples
    --------
    >>> print(format_table([]))
    id  what is compared  closed form  numeric  error  tol  status
    0 passed, 0 failed
    """
    head = ("id", "what is compared", "closed form", "numeric", "error", "tol", "status")
    rows = [head]
    for r in results:
        rows.append((
            r.id, r.description, _fmt(r.closed_form), _fmt(r.numeric),
            _fmt(r.error), _fmt(r.tolerance), r.status,
        ))
    widths = [min(max(len(row[i]) for row in rows), 70 if i == 1 else 40) for i in range(len(head))]
    lines = []
    for row in rows:
        cells = [c if len(c) <= w else c[: w - 1] + "~" for c, w in zip(row, widths, strict=True)]
        lines.append("  ".join(c.ljust(w) for c, w in zip(cells, widths, strict=True)))
    npass = sum(r.status == "pass" for r in results)
    lines.append(f"{npass} passed, {len(results) - npass} failed")
    return "\n".join(lines)


def _fmt(x: Any) -> str:
    if isinstance(x, float):
        return f"{x:.6g}"
    return str(x)
