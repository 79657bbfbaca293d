"""``symgait walking basin``: stability and recovery basin of a foot-placement controller.

Thin: parses, calls :func:`symgait.walking.basins.basin` and
:func:`~symgait.walking.basins.recoverable` (a ``--points`` file is read in chunks),
prints or writes.  Every ``dest`` is the library's parameter name, so errors name the
flag.

Examples
--------
>>> from symgait.cli import main
>>> main(["walking", "basin", "--controller", "offset", "--wmax", "0.8"])  # doctest: +ELLIPSIS
controller offset ...
0
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from symgait.walking.params import B_Z, K_STABLE, OMEGA, STEP_TIME, W_MAX

#: Rows per chunk of a ``--points`` file.
CHUNK_ROWS = 200_000


def add_cli(subparsers: Any) -> None:
    """Register ``symgait walking ...`` (heavy imports happen when it runs).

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
    >>> p.parse_args(["walking", "basin", "--controller", "offset", "--bz", "0.01"]).b_z
    0.01
    """
    w = subparsers.add_parser("walking", help="Hof inverted-pendulum walking: step maps, "
                              "stability, recovery basins (Corvino 2024)")
    wsub = w.add_subparsers(dest="walking_command", metavar="WALKING_COMMAND")
    b = wsub.add_parser("basin", help="stability and recovery basin of a controller")
    b.add_argument("--controller", required=True, choices=("offset", "positional"),
                   help="constant offset (2.16) or positional error control (2.19)")
    b.add_argument("--omega", type=float, default=OMEGA,
                   help="natural frequency sqrt(g/L) in 1/s (default %(default)s)")
    b.add_argument("--T", type=float, default=STEP_TIME, help="step time in s (default "
                   "%(default)s)")
    b.add_argument("--bz", dest="b_z", type=float, default=B_Z, help="lateral offset b_z in m "
                   "(default %(default)s)")
    b.add_argument("--k", type=float, default=K_STABLE, help="positional gain k >= 0 "
                   "(default %(default)s; ignored by the offset controller)")
    b.add_argument("--wmax", dest="w_max", type=float, default=W_MAX, help="maximal step "
                   "width in m (default %(default)s)")
    b.add_argument("--points", help="CSV with columns z,zdot (offset) or z,zdot,zc "
                   "(positional): adds `recoverable`, one boolean per row")
    b.add_argument("--json", action="store_true", help="JSON output")
    b.add_argument("--out", help="write the output to this file instead of standard output "
                   "(JSON if it ends in .json)")
    b.set_defaults(func=cmd_basin)
    w.set_defaults(func=lambda args: (w.print_help(), 0)[1])


def read_recoverable(controller: str, params: Any, points: str) -> Any:
    """``recoverable`` for every row of a CSV file, read in chunks (bounded memory).

    Parameters
    ----------
    controller : str
        ``"offset"`` or ``"positional"``.
    params : WalkingParams
        The parameters.
    points : str
        The CSV file (columns z,zdot or z,zdot,zc).

    Returns
    -------
    numpy.ndarray
        One boolean per row.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from symgait.walking.params import WalkingParams
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "p.csv"
    >>> _ = f.write_text("z,zdot\\n0,0.1\\n0,5\\n")
    >>> read_recoverable("offset", WalkingParams(), str(f)).tolist()
    [True, False]
    """
    import numpy as np

    from symgait.io import iter_csv
    from symgait.walking.basins import recoverable

    cols = ("z", "zdot") if controller == "offset" else ("z", "zdot", "zc")
    parts = [recoverable(controller, params, chunk)
             for chunk in iter_csv(points, cols, argument="points", chunk_rows=CHUNK_ROWS)]
    if not parts:
        from symgait.errors import InputError

        raise InputError("points", points, "must have at least 1 data row")
    return np.concatenate(parts)


def report_text(rep: dict) -> str:
    """The human-readable report (from the JSON fields).

    Parameters
    ----------
    rep : dict
        The fields of :meth:`BasinResult.as_dict`, plus ``recoverable`` if any.

    Returns
    -------
    str
        Lines of text.

    Examples
    --------
    >>> from symgait.walking.basins import basin
    >>> print(report_text(basin("offset").as_dict()).splitlines()[1])
    stable: True   eigenvalues: -0.0840789, 0
    """
    names = rep["state"]
    lines = [f"controller {rep['controller']}  state ({', '.join(names)})  "
             + " ".join(f"{k}={v:g}" for k, v in rep["parameters"].items()),
             f"stable: {rep['stable']}   eigenvalues: "
             + ", ".join(f"{v:.6g}" for v in rep["eigenvalues"])]
    fp = rep["fixed_point"]
    lines.append("fixed point: " + ("none" if fp is None else ", ".join(f"{v:.6g}" for v in fp)))
    sw = rep["steady_width"]
    lines.append("steady width: " + ("none" if sw is None else f"{sw:.6g} m"))
    lines.append(f"empty: {rep['empty']}   steps: {rep['steps']}")
    for q in rep["inequalities"]:
        lhs = " + ".join(f"{a:.6g}*{n}" for a, n in zip(q["a"], names, strict=True) if a != 0)
        lines.append(f"  {q['lower']:.6g} < {lhs} < {q['upper']:.6g}")
    if "recoverable" in rep:
        lines.append(f"recoverable: {sum(rep['recoverable'])} of {len(rep['recoverable'])} "
                     "points")
    return "\n".join(lines) + "\n"


def cmd_basin(args: argparse.Namespace) -> int:
    """Run ``symgait walking basin``.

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
    >>> main(["walking", "basin", "--controller", "positional", "--json"])  # doctest: +ELLIPSIS
    {...
    0
    """
    from symgait.io import write_text
    from symgait.results import dumps
    from symgait.walking.basins import basin
    from symgait.walking.params import WalkingParams

    p = WalkingParams(omega=args.omega, T=args.T, b_z=args.b_z, k=args.k, w_max=args.w_max)
    rep = basin(args.controller, p).as_dict()
    if args.points:
        rep["recoverable"] = read_recoverable(args.controller, p, args.points).tolist()
    as_json = args.json or bool(args.out and args.out.endswith(".json"))
    text = dumps(rep) + "\n" if as_json else report_text(rep)
    if args.out:
        write_text(args.out, text, argument="out")
    else:
        sys.stdout.write(text)
    return 0
