"""``symgait standing ...``: torque bounds at states given on the command line or in a CSV.

Thin: parses, calls :func:`symgait.standing.bounds.torque_bounds` (a ``--states`` file is
read and written in chunks, so memory stays bounded whatever its size), writes.  Every
``dest`` is the library's parameter name, so errors name the flag; a parameter given with
``--param NAME=VALUE`` is named ``--param NAME``.

Examples
--------
>>> from symgait.cli import main
>>> main(["standing", "bounds", "--theta", "0.05", "--thetadot", "-0.1"])  # doctest: +ELLIPSIS
theta,thetadot,controllable,...
0
"""

from __future__ import annotations

import argparse
import contextlib
import itertools
import sys
from collections.abc import Iterator
from typing import IO, Any

#: Rows per chunk of a ``--states`` file (CSV output; JSON text is ~900 bytes a row, so
#: JSON output uses chunks of :data:`JSON_CHUNK_ROWS`).
CHUNK_ROWS = 100_000
JSON_CHUNK_ROWS = 20_000


def add_cli(subparsers: Any) -> None:
    """Register ``symgait standing`` and its subcommands.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The ``symgait`` command's subparsers.

    Returns
    -------
    None

    Examples
    --------
    >>> import argparse
    >>> p = argparse.ArgumentParser()
    >>> add_cli(p.add_subparsers())
    >>> p.parse_args(["standing", "bounds", "--theta", "0.1"]).theta
    '0.1'
    """
    from symgait.standing.params import PARAM_NAMES

    p = subparsers.add_parser("standing", help="standing biped on a free foot-link (Yang 2007)")
    sub = p.add_subparsers(dest="standing_command", metavar="SUBCOMMAND")
    b = sub.add_parser("bounds", help="torque bounds and controllability at states")
    b.add_argument("--theta", type=str, help="angle [rad], |theta| < pi/2")
    b.add_argument("--thetadot", type=str, help="angular velocity [rad/s]")
    b.add_argument("--states", help="CSV with columns theta,thetadot (rad, rad/s)")
    b.add_argument("--param", action="append", metavar="NAME=VALUE",
                   help="override a parameter (m m_f g r I a b L_f mu c); once per name")
    b.add_argument("--json", action="store_true", help="JSON output")
    b.add_argument("--out", help="write the result to this file (JSON if it ends in .json, "
                   "else CSV) instead of standard output")
    b.set_defaults(func=cmd_bounds, flag_map={n: f"--param {n}" for n in PARAM_NAMES})
    p.set_defaults(func=lambda args: (p.print_help(), 0)[1])
    try:
        from symgait.lyapunov.cli import add_region_cli, add_simulate_cli
    except ImportError:  # pragma: no cover - the lyapunov package is optional
        return
    add_simulate_cli(sub)
    add_region_cli(sub)


def _one_state(args: argparse.Namespace) -> tuple[float, float]:
    from symgait.errors import InputError, require_finite

    if args.theta is None or args.thetadot is None:
        missing = "theta" if args.theta is None else "thetadot"
        raise InputError(missing, None, "is required (or give --states FILE.csv)")
    return require_finite("theta", args.theta), require_finite("thetadot", args.thetadot)


@contextlib.contextmanager
def _text_out(out: str | None) -> Iterator[IO[str]]:
    """Standard output, or a file written under the output policy (all or nothing)."""
    if out is None:
        yield sys.stdout
        sys.stdout.flush()
        return
    from symgait.io import text_writer

    with text_writer(out, argument="out") as fh:
        yield fh


class _StdoutBytes:
    """Bytes written to the current ``sys.stdout`` (which may be a text stream only)."""

    def write(self, data: bytes) -> int:
        return sys.stdout.write(data.decode("utf-8"))


@contextlib.contextmanager
def _csv_out(out: str | None, names: tuple[str, ...]) -> Iterator[Any]:
    """A CSV writer on standard output, or on a file (all or nothing)."""
    from symgait.io import CsvWriter, csv_writer

    if out is None:
        yield CsvWriter(_StdoutBytes(), names, None, missing="")
        sys.stdout.flush()
        return
    with csv_writer(out, names, argument="out", missing="") as w:
        yield w


def _chunks(args: argparse.Namespace, chunk_rows: int) -> Iterator[tuple[Any, Any]]:
    """(theta, thetadot) arrays: the one state of --theta/--thetadot, or --states in chunks."""
    import numpy as np

    from symgait.errors import InputError
    from symgait.io import iter_csv
    from symgait.standing.params import THETADOT_MAX

    if not args.states:
        th, td = _one_state(args)
        yield np.array([th]), np.array([td])
        return
    if args.theta is not None or args.thetadot is not None:
        raise InputError("states", args.states, "cannot be combined with --theta/--thetadot")
    row = 0
    for chunk in iter_csv(args.states, ("theta", "thetadot"), argument="states",
                          chunk_rows=chunk_rows):
        for j, (name, limit, rule) in enumerate((
                ("theta", np.pi / 2, "|theta| < pi/2"),
                ("thetadot", THETADOT_MAX, f"|thetadot| <= {THETADOT_MAX:g} rad/s"))):
            bad = np.flatnonzero(~(np.abs(chunk[:, j]) < limit) if j == 0
                                 else np.abs(chunk[:, j]) > limit)
            if bad.size:
                raise InputError("states", args.states, f"row {row + bad[0] + 2}: {name} = "
                                 f"{chunk[bad[0], j]} must satisfy {rule}")
        yield chunk[:, 0], chunk[:, 1]
        row += chunk.shape[0]
    if row == 0:
        raise InputError("states", args.states, "must have at least 1 data row")


def cmd_bounds(args: argparse.Namespace) -> int:
    """Run ``symgait standing bounds``.

    A ``--states`` file is processed in chunks of :data:`CHUNK_ROWS` rows; with ``--out``
    nothing is written unless every row is valid (on standard output, rows before a bad
    one are already printed).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line.

    Returns
    -------
    int
        Exit status 0.

    Examples
    --------
    >>> from symgait.cli import main
    >>> main(["standing", "bounds", "--theta", "0", "--thetadot", "0", "--json"])
    ... # doctest: +ELLIPSIS
    {
     "theta": 0.0,
    ...
    0
    """
    from symgait.standing.bounds import CSV_COLUMNS, csv_columns, json_records, torque_bounds
    from symgait.standing.params import StandingParams, parse_param_overrides

    params = StandingParams.table33(**parse_param_overrides(args.param))
    # the first chunk is read and computed before anything is printed: most mistakes
    # (a missing file or column, a bad first row, a bad parameter) print nothing
    as_json = args.json or bool(args.out and args.out.endswith(".json"))
    rows = min(CHUNK_ROWS, JSON_CHUNK_ROWS) if as_json else CHUNK_ROWS
    chunks = (torque_bounds(th, td, params) for th, td in _chunks(args, rows))
    bounds = itertools.chain([next(chunks)], chunks)
    if not as_json:
        with _csv_out(args.out, CSV_COLUMNS) as w:
            for b in bounds:
                w.write(csv_columns(b))
        return 0
    with _text_out(args.out) as fh:
        if not args.states:
            fh.write(json_records(next(bounds), single=True))
            return 0
        sep = "[\n"
        for b in bounds:
            fh.write(sep + json_records(b))
            sep = ",\n"
        fh.write("\n]\n")
    return 0
    with _text_out(args.out) as fh:
        if not args.states:
            th, td = next(chunks)
            fh.write(json_records(torque_bounds(th, td, params), single=True))
            return 0
        sep = "[\n"
        for th, td in chunks:
            fh.write(sep + json_records(torque_bounds(th, td, params)))
            sep = ",\n"
        fh.write("\n]\n")
    return 0
