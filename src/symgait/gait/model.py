"""The gait plug-in: from a gait recording to stability numbers (issue 14).

Strides and phase states from continuous recordings, Floquet multipliers per
phase with bootstrap intervals (the floquet estimators), and Hof's extrapolated
centre of mass, margin of stability and foot-placement fits (the walking
model).  No derivation of its own; nothing heavy is imported here.

Examples
--------
>>> from symgait.gait import model
>>> model.NAME, model.CHECK_MODULES
('gait', ('symgait.gait.checks',))
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

NAME = "gait"
DERIVATION_MODULES: tuple[str, ...] = ()
CHECK_MODULES = ("symgait.gait.checks",)


def report_section(outdir: Path, full: bool) -> str:
    """The gait section of the reproduction report (Markdown; writes PNG figures).

    Parameters
    ----------
    outdir : pathlib.Path
        The report folder; figures are written into it.
    full : bool
        Whether the full (slower) report was asked for.

    Returns
    -------
    str
        The section, Markdown.
    """
    from symgait.gait.report import report_section as _section

    return _section(Path(outdir), full)


def add_cli(subparsers: Any) -> None:
    """Register ``symgait gait strides|floquet|placement``.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The top-level parser's subcommands.

    Returns
    -------
    None

    Examples
    --------
    >>> import argparse
    >>> sub = argparse.ArgumentParser(prog="symgait").add_subparsers()
    >>> add_cli(sub)
    >>> sorted(sub.choices["gait"]._subparsers._group_actions[0].choices)
    ['floquet', 'placement', 'strides']
    """
    from symgait.gait.cli import add_cli as _add

    _add(subparsers)
