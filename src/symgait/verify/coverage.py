"""The coverage registry: every table, figure and claim of the theses, with a verdict.

Each model package lists its items in a ``coverage`` module (named by the
plug-in's ``COVERAGE_MODULE``) with a function ``items() -> list[CoverageItem]``.
A verdict is computed from our results and the transcribed printed values,
never typed in: ``agrees``, ``differs`` (with the size of the difference,
in standard errors for a Monte Carlo number), ``not reproducible`` (with
why) or ``reproduced`` (a figure without printed numbers, redrawn).
:func:`coverage` gathers the items of every model and adds, for every
numbered table and figure of :data:`~symgait.verify.contents.CONTENTS` that
no model covers, an item with verdict ``missing`` -- which the tests refuse.

Examples
--------
>>> item = CoverageItem("yang2007", "Table 3.3", "agrees", "m = 60 kg", "standing report")
>>> item.as_dict()["seed"]
'001_3a8d4396c689bdcf.txt'
>>> verdict_within(0.52, 0.5201, 0.001)
('agrees', 'printed 0.52, ours 0.5201 (|diff| 0.0001 <= 0.001)')
"""

from __future__ import annotations

import importlib
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

from symgait.results import Result
from symgait.verify.contents import CONTENTS, SEEDS

__all__ = [
    "VERDICTS",
    "CoverageItem",
    "coverage",
    "from_checks",
    "verdict_within",
    "verdict_monte_carlo",
]

#: The allowed verdicts (``missing`` only for items no model lists).
VERDICTS = ("agrees", "differs", "not reproducible", "reproduced", "missing")


@dataclass(frozen=True)
class CoverageItem(Result):
    """One table, figure, formula or claim of a thesis and what became of it.

    Attributes
    ----------
    seed : str
        The seed file name (a short key such as ``"yang2007"`` is accepted and
        normalised).
    item : str
        As the thesis spells it: ``"Table 5.3"``, ``"Figure 25"``, ``"(3.46)"``,
        or a short label for a claim in the text.
    verdict : str
        One of :data:`VERDICTS`.
    detail : str
        The numbers behind the verdict.
    where : str
        Where it lives: report section, figure file, check id.

    Examples
    --------
    >>> CoverageItem("corvino2024", "Figure 3.5", "reproduced", "0 mismatches", "fig35.png").seed
    '002_26688ff494ff2a84.txt'
    """

    seed: str
    item: str
    verdict: str
    detail: str
    where: str

    def __post_init__(self) -> None:
        object.__setattr__(self, "seed", SEEDS.get(self.seed, self.seed))
        if self.seed not in CONTENTS:
            raise ValueError(f"unknown seed {self.seed!r}; one of {sorted(CONTENTS)}")
        if self.verdict not in VERDICTS:
            raise ValueError(f"verdict {self.verdict!r} must be one of {VERDICTS}")


def verdict_within(printed: float, ours: float, tolerance: float, *,
                   relative: bool = False) -> tuple[str, str]:
    """``agrees`` when ``|ours - printed|`` (or its ratio to ``|printed|``) is within tolerance.

    Parameters
    ----------
    printed, ours : float
        The thesis's value and ours.
    tolerance : float
        Largest difference that agrees (e.g. half a unit of the printed last digit).
    relative : bool
        Compare the relative difference.

    Returns
    -------
    tuple of str
        ``(verdict, detail)``.

    Examples
    --------
    >>> verdict_within(1.0, 1.2, 0.05, relative=True)[0]
    'differs'
    """
    diff = abs(ours - printed)
    size = diff / abs(printed) if relative and printed != 0 else diff
    kind = "relative " if relative else ""
    ok = math.isfinite(size) and size <= tolerance
    sign = "<=" if ok else ">"
    return ("agrees" if ok else "differs",
            f"printed {printed:.6g}, ours {ours:.6g} ({kind}|diff| {size:.3g} {sign} "
            f"{tolerance:.3g})")


def verdict_monte_carlo(printed: float, ours: float, standard_error: float, *,
                        z: float = 3.0, printed_resolution: float = 0.0) -> tuple[str, str]:
    """Compare a printed Monte Carlo number with ours, in our standard errors.

    ``agrees`` when the difference is within ``z`` standard errors (plus half
    the printed resolution, for rounding); otherwise ``differs`` with the size
    of the difference in standard errors.

    Parameters
    ----------
    printed, ours : float
        The thesis's estimate and ours.
    standard_error : float
        Our Monte Carlo standard error (the thesis prints none).
    z : float
        Agreement threshold in standard errors.
    printed_resolution : float
        The printed value's last digit (rounding allowance: half of it).

    Returns
    -------
    tuple of str
        ``(verdict, detail)``.

    Examples
    --------
    >>> verdict_monte_carlo(0.10, 0.12, 0.01)
    ('agrees', 'printed 0.1, ours 0.12 +- 0.01: 2 SE')
    >>> verdict_monte_carlo(0.10, 0.20, 0.01)[0]
    'differs'
    """
    diff = abs(ours - printed) - printed_resolution / 2
    n_se = max(diff, 0.0) / standard_error if standard_error > 0 else math.inf
    verdict = "agrees" if n_se <= z else "differs"
    return verdict, f"printed {printed:.6g}, ours {ours:.6g} +- {standard_error:.2g}: {n_se:.3g} SE"


def check_results(reg_name: str) -> list[Any]:
    """Results of one registered check function, run once per process.

    Parameters
    ----------
    reg_name : str
        The registered function's name (``"symgait.walking.checks.basin_grids"``).

    Returns
    -------
    list of CheckResult
        Its results.

    Examples
    --------
    >>> check_results("no.such.check")
    Traceback (most recent call last):
    ...
    KeyError: 'no.such.check'
    """
    from symgait.verify.checks import registration, results_of

    return results_of(registration(reg_name))


def from_checks(check_ids: Sequence[str], *, agree: str = "agrees",
                disagree: str = "differs") -> tuple[str, str]:
    """A verdict from registered checks: ``agree`` when all pass, else ``disagree``.

    Parameters
    ----------
    check_ids : sequence of str
        Check result ids (``"walking.fig35.mismatches"``) or registered function
        names (``"symgait.walking.checks.basin_grids"``, all its results).
    agree, disagree : str
        The verdicts to give.

    Returns
    -------
    tuple of str
        ``(verdict, detail)``; the detail lists each check's error and tolerance.

    Examples
    --------
    >>> from_checks([])
    Traceback (most recent call last):
    ...
    ValueError: from_checks needs at least one check id
    """
    if not check_ids:
        raise ValueError("from_checks needs at least one check id")
    from symgait.verify.checks import all_registered

    regs = all_registered()
    found = []
    for cid in check_ids:
        names = [r.name for r in regs if r.name == cid]
        if not names:
            # a result id: find the registered function whose results include it
            prefix = cid.split(".")[0]
            names = [r.name for r in regs if r.model == prefix]
        hits = [res for n in names for res in check_results(n)
                if res.id == cid or n == cid]
        if not hits:
            raise KeyError(f"no registered check gives {cid!r}")
        found.extend(hits)
    ok = all(r.status == "pass" for r in found)
    detail = "; ".join(f"{r.id}: error {r.error:.3g} (tol {r.tolerance:.3g}) {r.status}"
                       for r in found)
    return (agree if ok else disagree), detail


def coverage(seeds: Iterable[str] | None = None,
             models: Iterable[str] | None = None) -> list[CoverageItem]:
    """Every coverage item of the models, plus ``missing`` items for uncovered contents.

    Parameters
    ----------
    seeds : iterable of str, optional
        Seed file names or short keys to keep (default: all).
    models : iterable of str, optional
        Models whose ``COVERAGE_MODULE`` to ask (default: all).

    Returns
    -------
    list of CoverageItem
        Sorted by seed, then in the order the models list them; the numbered
        tables and figures nobody covers come last per seed, as ``missing``.

    Examples
    --------
    >>> items = coverage(models=[])
    >>> {i.verdict for i in items}
    {'missing'}
    """
    from symgait.models import available_models, model_module

    wanted = None if seeds is None else {SEEDS.get(s, s) for s in seeds}
    items: list[CoverageItem] = []
    for name in (available_models() if models is None else list(models)):
        mod_name = getattr(model_module(name), "COVERAGE_MODULE", None)
        if mod_name:
            items.extend(importlib.import_module(mod_name).items())
    covered = {(i.seed, i.item) for i in items}
    for seed, contents in CONTENTS.items():
        for label, caption in contents:
            if (seed, label) not in covered:
                items.append(CoverageItem(seed, label, "missing", f"no counterpart yet "
                                          f"({caption})", "-"))
    if wanted is not None:
        items = [i for i in items if i.seed in wanted]
    order = {s: k for k, s in enumerate(CONTENTS)}
    return sorted(items, key=lambda i: order[i.seed])
