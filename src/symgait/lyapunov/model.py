"""Plug-in of the ``lyapunov`` model (seed 001, chapters 2, 4, 5).

Examples
--------
>>> from symgait.lyapunov import model
>>> model.NAME
'lyapunov'
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from symgait.lyapunov.linearisation import THESIS_EXPONENTS, upright_eigenvalues  # noqa: F401

NAME = "lyapunov"
DERIVATION_MODULES = ("symgait.lyapunov.derive", "symgait.lyapunov.printed",
                      "symgait.lyapunov.saltation", "symgait.lyapunov.localmaps",
                      "symgait.lyapunov.nsfd", "symgait.lyapunov.nsfd_scheme",
                      "symgait.lyapunov.switch_points", "symgait.lyapunov.errata",
                      "symgait.lyapunov.errata_text", "symgait.lyapunov.referees_closedloop",
                      "symgait.lyapunov.balance_criteria",
                      "symgait.lyapunov.linearisation")
CHECK_MODULES = ("symgait.lyapunov.checks", "symgait.lyapunov.checks_series",
                 "symgait.lyapunov.checks_region", "symgait.lyapunov.checks_geometry",
                 "symgait.lyapunov.checks_tables")
COVERAGE_MODULE = "symgait.lyapunov.coverage"



def derive() -> Any:
    """The SymPy derivation (slow; use ``symgait.models.derivation("lyapunov")``)."""
    from symgait.lyapunov.derive import derive as _derive

    return _derive()


def errata(ds: Any) -> list:
    """Printed versus derived, plus the errata that are not formulas (:mod:`.errata`).

    Parameters
    ----------
    ds : DerivationSet
        The lyapunov derivation set.

    Returns
    -------
    list of Erratum
        See :func:`symgait.lyapunov.errata.errata`.
    """
    from symgait.lyapunov.errata import errata as _errata

    return _errata(ds)


def report_section(outdir: Path, full: bool) -> str:
    """Figures and tables of chapters 4 and 5 for the report.

    Parameters
    ----------
    outdir : str or pathlib.Path
        Existing report folder; the PNGs are written into it.
    full : bool
        Full mode (see :func:`symgait.lyapunov.figures.report_section`).

    Returns
    -------
    str
        Markdown of the section.
    """
    from symgait.lyapunov.figures import report_section as _rs

    return _rs(Path(outdir), full)


def add_cli(subparsers: Any) -> None:
    """``symgait lyapunov model|series``.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The top-level sub-command registry of ``symgait``.

    Returns
    -------
    None

    Examples
    --------
    >>> import argparse
    >>> p = argparse.ArgumentParser()
    >>> add_cli(p.add_subparsers())
    >>> p.parse_args(["lyapunov", "series", "x.csv"]).max_refs
    20000
    """
    from symgait.lyapunov.cli import add_cli as _add

    _add(subparsers)
