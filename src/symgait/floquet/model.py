"""The floquet plug-in: Floquet multipliers from noisy stride data (Khazenifard 2017).

Estimators (Yule-Walker, least squares, Burg, Ahn-Hogan, VAAH), their biases
derived in SymPy, Monte Carlo reproductions of Tables 1-6, bootstrap
intervals and a stride-count planner.  Nothing heavy is imported here.

Examples
--------
>>> from symgait.floquet import model
>>> model.NAME
'floquet'
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # pragma: no cover
    from symgait.symbolic.derivation import DerivationSet
    from symgait.symbolic.errata import Erratum

NAME = "floquet"
DERIVATION_MODULES = ("symgait.floquet.bias", "symgait.floquet.printed",
                      "symgait.floquet.derive")
CHECK_MODULES = ("symgait.floquet.checks",)
COVERAGE_MODULE = "symgait.floquet.coverage"


def derive() -> DerivationSet:
    """The SymPy derivation (cached; use ``symgait.models.derivation("floquet")``)."""
    from symgait.floquet.derive import derive as _derive

    return _derive()


def errata(ds: DerivationSet) -> list[Erratum]:
    """Printed-versus-derived errata plus those settled by simulation.

    Parameters
    ----------
    ds : DerivationSet
        The floquet derivation.

    Returns
    -------
    list of Erratum
        See :func:`symgait.floquet.errata.all_errata`.
    """
    from symgait.floquet.errata import all_errata

    return all_errata(ds)


def report_section(outdir: Path, full: bool) -> str:
    """Tables 1-6 and Figures 1-23, 37-39 beside the thesis's, claims, studies, as Markdown.

    Parameters
    ----------
    outdir : path-like
        Folder the figures and tables are written into.
    full : bool
        Larger noise-level, coloured-noise and eigenvector studies and the
        design-sensitivity table (the full report).

    Returns
    -------
    str
        The Markdown section; see :func:`symgait.floquet.report.report_section`.
    """
    from symgait.floquet.report import report_section as _section

    return _section(Path(outdir), full)


def add_cli(subparsers: Any) -> None:
    """Register ``symgait floquet estimate|study``.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The top-level parser's subcommands; ``floquet`` is added to them.

    Returns
    -------
    None

    Examples
    --------
    >>> import argparse
    >>> sub = argparse.ArgumentParser(prog="symgait").add_subparsers()
    >>> add_cli(sub)
    >>> sorted(sub.choices)
    ['floquet']
    """
    from symgait.floquet.cli import add_cli as _add

    _add(subparsers)
