"""``symgait walker ...``: gaits and multipliers, stride data, continuation, design, basins, C.

A thin layer: parse, call the library, print.  Every option's ``dest`` is
the library parameter it feeds, so the library's errors name the flag.
Heavy modules are imported inside the command functions only.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from symgait.errors import InputError

_MODELS = ("simplest", "compass", "fivelink")


def _numbers(text: str | None, argument: str, what: str) -> list[float] | None:
    if text is None:
        return None
    try:
        return [float(v) for v in text.replace(",", " ").split()]
    except ValueError:
        raise InputError(argument, text, f"must be {what}") from None


def _params(args: argparse.Namespace) -> dict[str, float]:
    return {} if args.gamma is None else {"gamma": args.gamma}


def _file_out(path: str, suffix: str | None = None) -> Path:
    """Refuse an output file that cannot be written, before any work (``--out``)."""
    out = Path(path)
    if (suffix and out.suffix.lower() != suffix) or out.is_dir():
        raise InputError("out", path, f"must be a file name{f' (FILE{suffix})' if suffix else ''}")
    if not out.parent.is_dir():
        raise InputError("out", path, f"is in a directory that does not exist ({out.parent})")
    return out


def _print_json(obj: Any) -> None:
    from symgait.results import dumps

    print(dumps(obj, indent=1))


def cmd_floquet(args: argparse.Namespace) -> int:
    """``symgait walker floquet``: the period-one gait, its period and multipliers.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (``model``, ``gamma``, ``guess``, ``json``).

    Returns
    -------
    int
        0 (user mistakes raise :class:`~symgait.errors.InputError`).
    """
    from symgait.walkers.poincare import find_gait

    gait = find_gait(args.model, _params(args), _numbers(args.guess, "guess", "numbers"))
    d = gait.as_dict()
    if args.json:
        _print_json(d)
        return 0
    print(f"{args.model} walker, " + ", ".join(f"{k} = {v:.6g}" for k, v in d["params"].items()))
    print("fixed point (just after heel strike):")
    for k, v in d["fixed_point"].items():
        print(f"  {k:>12s} = {v: .12f}")
    print(f"stride period: {d['period']:.10f}")
    print("Floquet multipliers:")
    for z in d["multipliers"]:
        print(f"  {z['re']: .10f} {z['im']:+.10f}i   |lambda| = {z['abs']:.10f}")
    print("stable" if d["stable"] else "UNSTABLE")
    return 0


def cmd_strides(args: argparse.Namespace) -> int:
    """``symgait walker strides``: noisy stride-to-stride data as CSV.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (``model``, ``gamma``, ``guess``, ``n``, ``noise``,
        ``dist``, ``seed``, ``out``, ``quiet``).

    Returns
    -------
    int
        0; the CSV is written to ``out`` (atomically).  User mistakes raise
        :class:`~symgait.errors.InputError`.
    """
    from symgait.io import write_text
    from symgait.walkers.strides import stride_data, strides_csv

    _file_out(args.out)
    data, gait = stride_data(args.model, args.n, args.noise, args.dist,
                             params=_params(args),
                             guess=_numbers(args.guess, "guess", "numbers"), seed=args.seed,
                             progress=not args.quiet)
    write_text(args.out, strides_csv(data, gait.state), argument="out")
    mods = ", ".join(f"{abs(z):.6f}" for z in gait.multipliers)
    print(f"wrote {len(data)} strides to {args.out} (exact |multipliers|: {mods})")
    return 0


def cmd_continue(args: argparse.Namespace) -> int:
    """``symgait walker continue``: follow the gait in the slope.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (``model``, ``gamma_min``, ``gamma_max``, ``steps`` (2 to 1e5),
        ``reverse``, ``guess``, ``json``, ``quiet``).

    Returns
    -------
    int
        0.  :class:`~symgait.errors.InputError` names ``gamma_max`` when it is
        not above ``gamma_min``, and the starting slope when it has no gait.
    """
    import numpy as np

    from symgait.errors import require_finite, require_int
    from symgait.walkers.continuation import continue_gait

    lo = require_finite("gamma_min", args.gamma_min)
    hi = require_finite("gamma_max", args.gamma_max)
    if not lo < hi:
        raise InputError("gamma_max", hi, f"must be greater than --gamma-min = {lo:g} (give "
                         "--reverse to follow the gait from --gamma-max down)")
    n = require_int("steps", args.steps, 2, 100_000)
    grid = np.linspace(lo, hi, n)
    fam = continue_gait(args.model, grid[::-1] if args.reverse else grid,
                        _numbers(args.guess, "guess", "numbers"),
                        progress=not args.quiet and not args.json)
    if not fam.gamma:
        first = "gamma_max" if args.reverse else "gamma_min"
        raise InputError(first, float(grid[-1] if args.reverse else grid[0]),
                         f"must be a slope with a gait to follow from ({fam.stopped})")
    rows = [{"gamma": g, "fixed_point": x.tolist(), "period": T,
             "multipliers": [{"re": float(z.real), "im": float(z.imag), "abs": float(abs(z))}
                             for z in m], "stable": bool(np.max(np.abs(m)) < 1)}
            for g, x, T, m in zip(fam.gamma, fam.fixed_points, fam.periods, fam.multipliers,
                                  strict=True)]
    if args.json:
        _print_json({"family": rows, "stopped": fam.stopped})
    else:
        for r in rows:
            print(f"gamma = {r['gamma']:.6f}  period = {r['period']:.6f}  max|lambda| = "
                  f"{max(z['abs'] for z in r['multipliers']):.6f}  "
                  f"{'stable' if r['stable'] else 'unstable'}")
        if fam.stopped:
            print(f"stopped at {fam.stopped}")
    return 0


def cmd_design(args: argparse.Namespace) -> int:
    """``symgait walker design``: optimise the five-link biped's virtual constraints.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (``free_speed``, ``max_iter``, ``json``).

    Returns
    -------
    int
        0 (the hand, optimal and full-order figures are printed).
    """
    import numpy as np

    from symgait.walkers.gaitopt import full_order_gait, optimise

    r = optimise(args.max_iter, period=0.0 if args.free_speed else None)
    gait, cmp = full_order_gait(r.mid)
    out = {"status": r.status, "mid_stride_column_hand": r.mid_hand.tolist(),
           "mid_stride_column": r.mid.tolist(), "hand": r.hand, "optimal": r.optimal,
           "full_order": cmp["full"], "gait": gait.as_dict()}
    if args.json:
        _print_json(out)
        return 0
    print(f"IPOPT: {r.status}  (mid-stride Bezier column of th2..th5)")
    print(f"  hand     {np.round(r.mid_hand, 6).tolist()}")
    print(f"  optimal  {np.round(r.mid, 6).tolist()}")
    for key, unit in (("cost", "(N m)^2 s/m"), ("u_max", "N m"), ("period", "s"),
                      ("clearance", "m"), ("multiplier", "")):
        print(f"  {key:<10s} hand {r.hand[key]:12.6g}   optimal {r.optimal[key]:12.6g}"
              f"   full-order {cmp['full'].get(key, float('nan')):12.6g} {unit}")
    return 0


def cmd_basin(args: argparse.Namespace) -> int:
    """``symgait walker basin``: basin of attraction of the period-one gait.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (``model``, ``gamma``, ``grid``, ``span``, ``points``, ``strides``,
        ``tol``, ``out``, ``scheduler``, ``json``).

    Returns
    -------
    int
        0; with ``out``, the figure is written there (its directory must
        exist).  User mistakes raise :class:`~symgait.errors.InputError`.
    """
    from symgait.walkers.basins import basin, read_points
    from symgait.walkers.figures import basin_figure

    if args.out is not None:
        _file_out(args.out, ".png")
    columns = points = None
    if args.points is not None:
        columns, points = read_points(args.points, args.model)
    r = basin(args.model, _params(args), grid=args.grid,
              span=_numbers(args.span, "span", "four numbers lo1,hi1,lo2,hi2"),
              points=points, columns=columns, strides=args.strides, tol=args.tol,
              scheduler=args.scheduler, progress=not args.json)
    if args.out is not None:
        basin_figure(r, Path(args.out), make_parents=False)
    d = r.as_dict()
    if args.json:
        _print_json(d)
        return 0
    where = ", ".join(f"{k} = {v:.6g}" for k, v in d["params"].items())
    print(f"{args.model} walker, {where}: basin of the period-one gait "
          f"({d['n_points']} states, {d['strides_limit']} strides, tol {d['tol']:g})")
    print("fixed point (section): " + ", ".join(f"{k} = {v:.10f}"
                                                for k, v in d["fixed_point_section"].items()))
    print("outcomes: " + ", ".join(f"{k} {v}" for k, v in d["counts"].items()))
    if d["area_fraction"] is not None:
        print(f"area fraction of the grid: {d['area_fraction']:.6f}")
    if args.out is not None:
        print(f"wrote {args.out}")
    return 0


def cmd_codegen(args: argparse.Namespace) -> int:
    """``symgait walker codegen``: the C source of the stride map and its Jacobian.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (``model``, ``out``).

    Returns
    -------
    int
        0; the sources are in the directory ``out`` (written only when
        complete).
    """
    from symgait.io import check_output_directory, output_directory
    from symgait.walkers.compiled import stride_sources

    check_output_directory(args.out, argument="out")
    files = stride_sources(args.model)
    with output_directory(args.out, argument="out") as d:
        for name, text in files.items():
            (d / name).write_text(text)
    print(f"wrote {', '.join(sorted(files))} to {args.out}")
    return 0


def cmd_record(args: argparse.Namespace) -> int:
    """``symgait walker record``: a continuous synthetic recording with known truth.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (``model``, ``duration``, ``rate``, ``noise``, ``process_noise``,
        ``gamma``, ``controller``, ``b_z``, ``k``, ``engine``, ``seed``, ``out``,
        ``quiet``).

    Returns
    -------
    int
        0; ``recording.csv``, ``events.csv`` and ``truth.json`` are in ``out``
        (written only when complete).  More than 2e6 samples
        (``duration * rate``) is an :class:`~symgait.errors.InputError` naming
        ``duration``.
    """
    import numpy as np

    from symgait.errors import require_work
    from symgait.io import csv_text, output_directory
    from symgait.results import dumps

    samples = args.duration * args.rate          # the library checks each (finite, > 0)
    if args.duration > 0 and args.rate > 0 and np.isfinite(samples):
        # the CSV text is built in memory: about 8 s and 200 MB per million samples
        require_work("duration", samples, 2e6, "samples in recording.csv (duration x rate)",
                     value=args.duration)
    if args.model == "hof":
        from symgait.walking.tracks import hof_tracks

        rec = hof_tracks(args.duration, args.rate, args.noise, controller=args.controller,
                         b_z=args.b_z, k=args.k, process_noise=args.process_noise,
                         seed=args.seed)
        events = csv_text(("time", "foot"), np.column_stack([rec.events, rec.feet]))
        truth = rec.truth()
    else:
        from symgait.walkers.record import record

        rec = record(args.model, args.duration, args.rate, args.noise,
                     process_noise=args.process_noise, params=_params(args), seed=args.seed,
                     engine=args.engine, progress=not args.quiet)
        events = csv_text(("time",), rec.events[:, None])
        truth = rec.truth()
    files = {"recording.csv": csv_text(("time",) + tuple(rec.names),
                                       np.column_stack([rec.time, rec.data])),
             "events.csv": events, "truth.json": dumps(truth) + "\n"}
    with output_directory(args.out, argument="out") as d:
        for name, text in files.items():
            (d / name).write_text(text)
    print(f"wrote {len(rec.time)} samples, {len(rec.events)} heel strikes and the truth to "
          f"{args.out}/ (recording.csv, events.csv, truth.json)")
    return 0


def _record_parser(ws: Any) -> None:
    r = ws.add_parser("record", help="continuous synthetic recording (leg angles, or Hof's "
                      "CoM and foot tracks) with heel-strike events and known truth")
    r.add_argument("--model", required=True, choices=("simplest", "compass", "hof"))
    r.add_argument("--duration", type=float, required=True,
                   help="length (model time units: s for compass and hof)")
    r.add_argument("--rate", type=float, default=100.0, help="samples per time unit "
                   "(default: %(default)s)")
    r.add_argument("--noise", type=float, default=0.0,
                   help="measurement-noise SD of every column (default: %(default)s)")
    r.add_argument("--process-noise", dest="process_noise", type=float,
                   help="per-stride process-noise SD (walkers: state kick at each heel strike of "
                        "leg 1; hof: foot-placement noise, m)")
    r.add_argument("--gamma", type=float, help="walker slope in rad (default: the model's)")
    r.add_argument("--controller", default="positional", choices=("offset", "positional"),
                   help="hof: foot-placement controller (default: %(default)s)")
    r.add_argument("--bz", dest="b_z", type=float, help="hof: lateral offset b_z, m")
    r.add_argument("--k", type=float, help="hof: positional gain k")
    r.add_argument("--engine", default="scipy", choices=("scipy", "compiled"),
                   help="walker integrator (default: %(default)s)")
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--out", required=True, help="output folder")
    r.add_argument("--quiet", action="store_true", help="no progress bar")
    r.set_defaults(func=cmd_record)


def add_cli(subparsers: Any) -> None:
    """Register ``symgait walker {floquet,strides,continue,design,basin,codegen,record}``.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction

    Returns
    -------
    None"""
    w = subparsers.add_parser("walker", help="walking models with exact Floquet multipliers")
    ws = w.add_subparsers(dest="walker_command", metavar="SUBCOMMAND")
    w.set_defaults(func=lambda a: (w.print_help(), 0)[1])

    def common(p: argparse.ArgumentParser) -> None:
        p.add_argument("--model", required=True, choices=_MODELS)
        p.add_argument("--gamma", type=float, help="slope in rad (default: the model's)")
        p.add_argument("--guess", help="comma-separated state just after heel strike (simplest: "
                       "also theta,thetadot, the section state)")

    f = ws.add_parser("floquet", help="period-one gait: fixed point, period, multipliers")
    common(f)
    f.add_argument("--json", action="store_true", help="JSON output")
    f.set_defaults(func=cmd_floquet)

    s = ws.add_parser("strides", help="noisy stride-to-stride data (CSV, one row per stride)")
    common(s)
    s.add_argument("--n", type=int, required=True, help="number of strides")
    s.add_argument("--noise", type=float, required=True, help="noise SD added after each stride")
    s.add_argument("--dist", default="normal", choices=("normal", "uniform", "lognormal"))
    s.add_argument("--seed", type=int, default=0, help="seed of the noise, 0 to 2^32 - 1")
    s.add_argument("--out", required=True, help="output CSV file")
    s.add_argument("--quiet", action="store_true", help="no progress bar")
    s.set_defaults(func=cmd_strides)

    c = ws.add_parser("continue", help="follow the gait in the slope")
    c.add_argument("--model", required=True, choices=_MODELS)
    c.add_argument("--gamma-min", dest="gamma_min", type=float, required=True)
    c.add_argument("--gamma-max", dest="gamma_max", type=float, required=True,
                   help="> --gamma-min")
    c.add_argument("--steps", type=int, default=20, help="slopes from min to max (>= 2)")
    c.add_argument("--reverse", action="store_true",
                   help="follow from --gamma-max down to --gamma-min (e.g. uphill from 0)")
    c.add_argument("--guess", help="comma-separated state at the first slope")
    c.add_argument("--json", action="store_true")
    c.add_argument("--quiet", action="store_true")
    c.set_defaults(func=cmd_continue)

    d = ws.add_parser("design", help="five-link biped: optimise the virtual constraints with "
                      "IPOPT (minimum torque per distance) and check the full-order gait")
    d.add_argument("--free-speed", action="store_true",
                   help="let the stride time change (default: the hand design's speed)")
    d.add_argument("--max-iter", dest="max_iter", type=int, default=200,
                   help="IPOPT iteration limit")
    d.add_argument("--json", action="store_true")
    d.set_defaults(func=cmd_design)

    b = ws.add_parser("basin", help="basin of attraction of the period-one gait (grid or points)")
    b.add_argument("--model", required=True, choices=_MODELS)
    b.add_argument("--gamma", type=float, help="slope in rad (default: the model's)")
    b.add_argument("--grid", type=int, metavar="N", help="N x N grid over --span")
    b.add_argument("--span", metavar="LO1,HI1,LO2,HI2",
                   help="grid span in the section plane (default: the model's)")
    b.add_argument("--points", metavar="FILE.csv",
                   help="CSV of states just after heel strike; the header names the state "
                        "columns given (simplest: theta,thetadot; the rest from the gait)")
    b.add_argument("--strides", type=int, default=100, help="strides allowed to reach the gait")
    b.add_argument("--tol", type=float, default=1e-6, help="distance to the gait (max norm)")
    b.add_argument("--out", metavar="FILE.png", help="figure of the basin")
    b.add_argument("--scheduler", metavar="ADDRESS", help="Dask scheduler address")
    b.add_argument("--json", action="store_true", help="JSON output")
    b.set_defaults(func=cmd_basin, flag_map={"columns": "--points"})

    g = ws.add_parser("codegen", help="write the C source of the stride map and its Jacobian")
    g.add_argument("--model", required=True, choices=_MODELS)
    g.add_argument("--out", required=True, help="output directory (new, empty, or written by "
                   "symgait before)")
    g.set_defaults(func=cmd_codegen)

    _record_parser(ws)
