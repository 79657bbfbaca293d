"""Plug-in of the walkers: simplest walker, compass gait and five-link biped.

Examples
--------
>>> from symgait.walkers import model
>>> model.NAME, model.CHECK_MODULES[0]
('walkers', 'symgait.walkers.checks')
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from symgait.walkers.derive import DERIVATION_MODULES, NAME  # noqa: F401 - the plug-in's names

CHECK_MODULES = ("symgait.walkers.checks", "symgait.walkers.checks_fivelink",
                 "symgait.walkers.checks_basin", "symgait.walkers.checks_estimators")
#: Seed 000's walking-model tables, figures and claims (``symgait coverage``).
COVERAGE_MODULE = "symgait.walkers.coverage"


def derive() -> Any:
    """The walkers' derivation set (:func:`symgait.walkers.derive.derive`)."""
    from symgait.walkers.derive import derive as _derive

    return _derive()


def errata(ds: Any) -> list:
    """Printed forms and numbers against the derivation (:mod:`symgait.walkers.errata`).

    Parameters
    ----------
    ds : DerivationSet
        The walkers' derivation set.

    Returns
    -------
    list of Erratum
    """
    from symgait.walkers.errata import errata as _errata

    return _errata(ds)


def extra_files(ds: Any) -> dict[str, str]:
    """C of each walker's compiled stride, for ``derivations/walkers/c/``.

    The pieces of :mod:`symgait.walkers.compiled` and the hand-written driver
    (the passive walkers' dynamics, impact and guard come from their function
    specifications, which the derivation writes itself).

    See ``docs/walkers.md`` ("Generated C") for how to call it.

    Parameters
    ----------
    ds : DerivationSet
        The walkers' derivation set.

    Returns
    -------
    dict of str to str
        File name under ``derivations/walkers/`` -> C text, sorted by name.
    """
    from symgait.walkers.compiled import SPEC_PIECES, build_sources
    from symgait.walkers.stridemap import MODELS

    files: dict[str, str] = {}
    for m in MODELS:
        skip = set() if m == "fivelink" else {f"walkers_{m}_{k}.{e}" for k in SPEC_PIECES
                                               for e in ("c", "h")}
        files.update({f"c/{name}": text for name, text in build_sources(m, ds).items()
                      if name not in skip})
    return dict(sorted(files.items()))


def report_section(outdir: Path, full: bool) -> str:
    """Markdown for the reproduction report, with the gait and multiplier figures.

    Parameters
    ----------
    outdir : str or pathlib.Path
        Existing report folder; the PNGs are written into it.
    full : bool
        Full mode (more slopes, a finer basin grid, larger study).

    Returns
    -------
    str
        Markdown of the section.
    """
    from symgait.walkers.report import report_markdown

    return report_markdown(Path(outdir), full)


def add_cli(subparsers: Any) -> None:
    """Register ``symgait walker ...``.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The top-level sub-command registry of ``symgait``.

    Returns
    -------
    None
    """
    from symgait.walkers.cli import add_cli as _add

    _add(subparsers)
