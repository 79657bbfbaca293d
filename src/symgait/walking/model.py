"""Plug-in of the Hof inverted-pendulum walking model (Corvino 2024, seed 002).

Examples
--------
>>> from symgait.walking import model
>>> model.NAME, model.CHECK_MODULES[0]
('walking', 'symgait.walking.checks')
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

NAME = "walking"
DERIVATION_MODULES = (
    "symgait.walking.symbols",
    "symgait.walking.mechanics",
    "symgait.walking.derive",
    "symgait.walking.derive_extensions",
    "symgait.walking.printed",
)
CHECK_MODULES = ("symgait.walking.checks", "symgait.walking.checks_figures",
                 "symgait.walking.checks_extensions")
COVERAGE_MODULE = "symgait.walking.coverage"


def derive() -> Any:
    """The SymPy derivation (slow; use :func:`symgait.models.derivation`)."""
    from symgait.walking.derive import derive as _derive

    return _derive()


def errata(ds: Any) -> list:
    """Printed-versus-derived disagreements, then the errata of the running text.

    Parameters
    ----------
    ds : DerivationSet
        The walking derivation.

    Returns
    -------
    list of Erratum
        See :func:`symgait.walking.errata.errata`.
    """
    from symgait.walking.errata import errata as _errata

    return _errata(ds)


def report_section(outdir: Path, full: bool) -> str:
    """Figures 3.1-3.6 and tables for the reproduction report.

    Parameters
    ----------
    outdir : path-like
        Folder the figures are written into (created if missing).
    full : bool
        Finer grids (the full report).

    Returns
    -------
    str
        The Markdown section; see :func:`symgait.walking.figures.report_section`.
    """
    from symgait.walking.figures import report_section as _rs

    return _rs(Path(outdir), full)


def add_cli(subparsers: Any) -> None:
    """``symgait walking ...``.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The top-level parser's subcommands; ``walking`` is added to them.

    Returns
    -------
    None

    Examples
    --------
    >>> import argparse
    >>> sub = argparse.ArgumentParser(prog="symgait").add_subparsers()
    >>> add_cli(sub)
    >>> sorted(sub.choices)
    ['walking']
    """
    from symgait.walking.cli import add_cli as _add

    _add(subparsers)
