"""Plug-in of the standing biped (seed 001, chapter 3 and appendix A)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

NAME = "standing"
DERIVATION_MODULES = (
    "symgait.standing.symbols",
    "symgait.standing.mechanics",
    "symgait.standing.derive",
    "symgait.standing.printed",
)
CHECK_MODULES = ("symgait.standing.checks", "symgait.standing.checks_claims")
COVERAGE_MODULE = "symgait.standing.coverage"


def derive() -> Any:
    """The SymPy derivation (slow: use ``symgait.models.derivation("standing")``)."""
    from symgait.standing.derive import derive as _derive

    return _derive()


def errata(ds: Any) -> list:
    """Printed-versus-derived disagreements of chapter 3 and appendix A.

    Parameters
    ----------
    ds : DerivationSet
        The standing derivation.

    Returns
    -------
    list of Erratum
        See :func:`symgait.standing.errata.standing_errata`.
    """
    from symgait.standing.errata import standing_errata

    return standing_errata(ds)


def report_section(outdir: Path, full: bool) -> str:
    """Figures 3.2-3.7 and the parameter study, as Markdown.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing folder the figures are written into.
    full : bool
        Finer surface grids (the full report).

    Returns
    -------
    str
        The Markdown section; see :func:`symgait.standing.report.report_section`.
    """
    from symgait.standing.report import report_section as _section

    return _section(outdir, full)


def add_cli(subparsers: Any) -> None:
    """``symgait standing ...``.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The top-level parser's subcommands; ``standing`` is added to them.

    Returns
    -------
    None

    Examples
    --------
    >>> import argparse
    >>> sub = argparse.ArgumentParser(prog="symgait").add_subparsers()
    >>> add_cli(sub)
    >>> sorted(sub.choices)
    ['standing']
    """
    from symgait.standing.cli import add_cli as _add

    _add(subparsers)
