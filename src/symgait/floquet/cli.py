"""``symgait floquet estimate|study``: parse, call the library, print.

The flags' ``dest`` are the library's parameter names, so an
:class:`~symgait.errors.InputError` from :func:`symgait.floquet.estimate` or
:func:`symgait.floquet.study` names the flag the user typed.

Examples
--------
>>> parse_list("M", "10, 20", int)
[10, 20]
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from symgait.errors import InputError
from symgait.floquet.estimators import CORRECTIONS, METHODS
from symgait.floquet.montecarlo import NOISES


def format_estimate(res: Any) -> str:
    """The text output of ``floquet estimate`` for a :class:`FloquetEstimate`.

    Parameters
    ----------
    res : FloquetEstimate
        The estimate (with or without bootstrap intervals).

    Returns
    -------
    str
        One line per multiplier (value, modulus, interval) and the largest
        modulus.

    Examples
    --------
    >>> import symgait.floquet as fq
    >>> from symgait.floquet.montecarlo import simulate
    >>> res = fq.estimate(simulate(0.6, 60, 1, seed=3)[0], "yw")
    >>> print(format_estimate(res).splitlines()[0])
    method yw, 60 strides, dimension 1
    """
    lines = [f"method {res.method}, {res.n_strides} strides, dimension {res.dimension}"]
    ci = res.intervals
    for q, z in enumerate(res.multipliers):
        line = f"  multiplier {q + 1}: {z.real:+.6f} {z.imag:+.6f}i   |.| = {abs(z):.6f}"
        if ci is not None:
            lo, hi = ci.multipliers_abs[q]
            line += f"   [{lo:.4f}, {hi:.4f}]"
        lines.append(line)
    lines.append(f"  max |multiplier| = {res.max_abs:.6f}")
    if ci is not None:
        lo, hi = ci.max_abs
        lines.append(f"  {100 * ci.level:.0f}% {ci.kind} bootstrap interval of max: "
                     f"[{lo:.4f}, {hi:.4f}] ({ci.n_boot} resamples)")
    return "\n".join(lines)


def cmd_estimate(args: argparse.Namespace) -> int:
    """``symgait floquet estimate``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (``path``, ``method``, ``known_mean``,
        ``bootstrap``, ``correction``, ``interval``, ``seed``, ``json``).

    Returns
    -------
    int
        0 (user mistakes raise :class:`~symgait.errors.InputError`).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> import numpy as np
    >>> from symgait.cli import build_parser
    >>> from symgait.floquet.montecarlo import simulate
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "strides.csv"
    >>> np.savetxt(path, simulate(0.6, 60, 1, seed=3)[0], delimiter=",")
    >>> args = build_parser().parse_args(["floquet", "estimate", str(path), "--method", "yw"])
    >>> cmd_estimate(args)
    method yw, 60 strides, dimension 1
    ...
    0
    """
    from symgait.floquet.estimation import estimate_file
    from symgait.results import dumps

    res = estimate_file(args.path, args.method, known_mean=args.known_mean,
                        bootstrap=args.bootstrap, correction=args.correction,
                        interval=args.interval, seed=args.seed)
    print(dumps(res) if args.json else format_estimate(res))
    return 0


def parse_list(name: str, text: str, kind: type = float) -> list:
    """A comma-separated list of numbers given for parameter ``name``.

    Parameters
    ----------
    name : str
        The parameter name reported in an error.
    text : str
        The comma-separated text (empty items are skipped).
    kind : type, optional
        Converter of each item (default ``float``).

    Returns
    -------
    list
        The converted items.

    Raises
    ------
    InputError
        If an item does not convert or the list is empty (argument ``name``).

    Examples
    --------
    >>> parse_list("M", "10, 20,", int)
    [10, 20]
    >>> parse_list("M", "ten", int)
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: M = 'ten' is not allowed: must be a comma-separated list of numbers
    """
    try:
        vals = [kind(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise InputError(name, text, "must be a comma-separated list of numbers") from None
    if not vals:
        raise InputError(name, text, "must not be empty")
    return vals


def cmd_study(args: argparse.Namespace) -> int:
    """``symgait floquet study``: Monte Carlo bias/RMSE table (CSV) and figure (PNG).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (``out``, ``multiplier`` or ``jacobian``,
        ``M``, ``reps``, ``methods``, ``noise``, ``known_mean``, ``correction``,
        ``target_rmse``, ``seed``).

    Returns
    -------
    int
        0; ``study.csv`` and ``study.png`` are in ``--out`` (written only when
        both are complete).
    """
    from symgait.floquet.figures import plot_study
    from symgait.floquet.planner import study
    from symgait.io import check_output_directory, output_directory, write_csv

    check_output_directory(args.out, argument="out")
    given = {"jacobian": parse_list("jacobian", args.jacobian)} if args.jacobian else {
        "multiplier": parse_list("multiplier", args.multiplier)}
    plan = study(**given, M=parse_list("M", args.M, int), reps=args.reps,
                 methods=[m for m in args.methods.split(",") if m], noise=args.noise,
                 known_mean=args.known_mean, correction=args.correction,
                 target_rmse=args.target_rmse, seed=args.seed, progress=sys.stderr.isatty())
    with output_directory(args.out, argument="out") as tmp:
        rows = plan.rows
        write_csv(tmp / "study.csv", ["method", "M", "true_max_abs", "bias", "se", "sd", "rmse"],
                  [[r.method for r in rows], [r.M for r in rows]] +
                  [[float(getattr(r, f)) for r in rows]
                   for f in ("true", "bias", "se", "sd", "rmse")], fmt="%.10g")
        plot_study(plan, tmp / "study.png")
    rec = ", ".join(f"{m}: {v if v is not None else '> ' + str(max(r.M for r in plan.rows))}"
                    for m, v in plan.recommended_M.items())
    print(f"wrote {args.out}/study.csv and {args.out}/study.png")
    print(f"strides needed for RMSE <= {plan.target_rmse} of the largest multiplier: {rec}")
    return 0


def add_cli(subparsers: Any) -> None:
    """Register ``symgait floquet ...``.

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
    >>> sub.choices["floquet"].parse_args(["estimate", "x.csv"]).method
    'vaah'
    """
    p = subparsers.add_parser("floquet", help="Floquet multipliers from noisy stride data")
    sub = p.add_subparsers(dest="floquet_command", metavar="COMMAND", required=True)
    e = sub.add_parser("estimate", help="estimate the multipliers of a stride CSV file")
    e.add_argument("path", metavar="FILE.csv",
                   help="one row per stride, one column per state variable, header optional")
    e.add_argument("--method", default="vaah", choices=METHODS,
                   help="estimator (default: %(default)s)")
    e.add_argument("--known-mean", dest="known_mean", action="store_true",
                   help="data are deviations from the fixed point (no mean removal)")
    e.add_argument("--bootstrap", type=int, metavar="N",
                   help="add bootstrap 95%% intervals from N resamples (N >= 20; leave the "
                        "flag out for no intervals)")
    e.add_argument("--interval", default="bias-corrected", choices=("bias-corrected", "basic"),
                   help="bootstrap interval kind (default: %(default)s; see docs/floquet.md)")
    e.add_argument("--correction", default="thesis", choices=("thesis", "first-order"),
                   help="bias adjustment of ahn/vaah: the thesis's (3.7) or the derived "
                        "first-order one (default: %(default)s)")
    e.add_argument("--seed", type=int, default=0, help="bootstrap seed, 0 to 2^32 - 1")
    e.add_argument("--json", action="store_true", help="JSON output")
    e.set_defaults(func=cmd_estimate)

    s = sub.add_parser("study", help="Monte Carlo bias/RMSE against M (CSV table + PNG figure)")
    g = s.add_mutually_exclusive_group()
    g.add_argument("--multiplier", default="0.8",
                   help="comma-separated multipliers (J diagonal; default: %(default)s)")
    g.add_argument("--jacobian", help="d*d Jacobian entries, row by row, comma-separated")
    s.add_argument("--noise", default="normal", choices=NOISES)
    s.add_argument("--M", dest="M", default="10,20,30,40,50,60,70,80,90,100",
                   help="stride counts, each 4 to 100000 (default: %(default)s)")
    s.add_argument("--reps", type=int, default=1000,
                   help="replications, 10 to 10^6 (default: %(default)s)")
    s.add_argument("--methods", default="yw,ls,burg,vaah",
                   help="comma-separated methods (default: %(default)s)")
    s.add_argument("--known-mean", dest="known_mean", action="store_true",
                   help="estimate through the fixed point")
    s.add_argument("--correction", default="thesis", choices=CORRECTIONS[:2])
    s.add_argument("--target-rmse", dest="target_rmse", type=float, default=0.05,
                   help="RMSE target for the stride recommendation (default: %(default)s)")
    s.add_argument("--seed", type=int, default=0, help="seed, 0 to 2^32 - 1")
    s.add_argument("--out", default="floquet-study", help="output folder (default: %(default)s)")
    s.set_defaults(func=cmd_study)
