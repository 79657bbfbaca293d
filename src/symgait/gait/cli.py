"""``symgait gait strides|floquet|placement``: stability numbers from a gait recording.

Thin: parse, call the library, print.  Dests are the library's parameter names.

Examples
--------
>>> from symgait.cli import main
>>> main(["gait", "strides", "missing.csv", "--detect", "x"])
2
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from symgait.errors import InputError


def _inputs(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", metavar="FILE", help="recording: CSV with a header row (or .c3d)")
    p.add_argument("--time", default="time", help="time column, seconds (default: %(default)s)")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--events", metavar="FILE.csv",
                   help="heel strikes of the leg analysed: CSV with a column 'time'")
    g.add_argument("--detect", metavar="COL", help="detect heel strikes as the once-per-stride "
                   "peaks of this column ('-COL': its minima); see docs/gait.md")
    p.add_argument("--min-stride", dest="min_stride", type=float, metavar="S",
                   help="shortest stride for --detect, s (default: 0.6 x the autocorrelation "
                        "period)")
    p.add_argument("--channels", metavar="A,B,...",
                   help="state channels (default: every column but time and --detect)")
    p.add_argument("--derivatives", action="store_true",
                   help="append Savitzky-Golay derivatives of the channels")
    p.add_argument("--window", type=float, metavar="S",
                   help="Savitzky-Golay window, s (default: 8%% of the median stride)")
    p.add_argument("--polyorder", type=int, default=3, help="Savitzky-Golay degree "
                   "(default: %(default)s)")
    p.add_argument("--phases", default="0:100:10", help="phases, percent: start:stop:step "
                   "(stop included) or a list (default: %(default)s)")
    p.add_argument("--max-gap", dest="max_gap", type=int, default=10, metavar="N",
                   help="fill gaps (empty/nan cells) of up to N samples by linear "
                        "interpolation; longer gaps are an error (default: %(default)s)")
    p.add_argument("--json", action="store_true", help="JSON output")


def _check_plot(plot: str | None) -> None:
    """``--plot`` must name a PNG (checked before any work)."""
    if plot and Path(plot).suffix.lower() != ".png":
        raise InputError("plot", plot, "must be a .png file name")


def _prepare(args: argparse.Namespace) -> Any:
    from symgait.gait.events import read_events
    from symgait.gait.pipeline import prepare
    from symgait.gait.recording import read_recording

    rec = read_recording(args.file, args.time, argument="file")
    events = read_events(args.events, argument="events") if args.events else None
    return prepare(rec, events=events, detect=args.detect, min_stride=args.min_stride,
                   channels=args.channels, derivatives=args.derivatives, phases=args.phases,
                   window=args.window, polyorder=args.polyorder, max_gap=args.max_gap)


def cmd_strides(args: argparse.Namespace) -> int:
    """``symgait gait strides``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (``file``, ``time``, ``events`` or ``detect``,
        ``min_stride``, ``channels``, ``derivatives``, ``window``, ``polyorder``,
        ``phases``, ``max_gap``, ``out``, ``json``).

    Returns
    -------
    int
        0; with ``out``, the stride CSVs and ``summary.json`` are in that
        directory (written only when complete).  User mistakes raise
        :class:`~symgait.errors.InputError`.

    Examples
    --------
    >>> from symgait.cli import build_parser
    >>> from symgait.gait.realdata import example_path
    >>> events = str(example_path("gaitpy_lumbar_events.csv"))
    >>> cmd_strides(build_parser().parse_args(["gait", "strides", str(example_path()),
    ...                                        "--events", events]))
    20 strides (file heel strikes, 0 dropped), mean 1.248 s;
    state (acc_x, acc_y, acc_z) at 11 phases
    0
    """
    from symgait.io import output_directory
    from symgait.results import dumps

    sd = _prepare(args)
    out = sd.as_dict()
    if args.out:
        files = sd.stride_files()
        with output_directory(args.out, argument="out") as d:
            for name, text in files.items():
                (d / name).write_text(text)
            (d / "summary.json").write_text(dumps(out) + "\n")
        out["files"] = sorted(files) + ["summary.json"]
        out["out"] = str(args.out)
    if args.json:
        print(dumps(out))
        return 0
    print(f"{out['n_strides']} strides ({out['events']['source']} heel strikes, "
          f"{out['strides']['dropped']} dropped), mean {out['strides']['duration_mean']:.4g} s; "
          f"state ({', '.join(out['state'])}) at {len(out['phases'])} phases")
    for g in out["gaps"]["filled"]:
        print(f"  filled a gap of {g['samples']} samples in {g['channel']} at "
              f"t = {g['start_time']:.4g} s (linear interpolation)")
    if args.out:
        print(f"wrote {len(out['files'])} files to {args.out}")
    return 0


def cmd_floquet(args: argparse.Namespace) -> int:
    """``symgait gait floquet``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (the inputs of ``gait strides`` and ``method``,
        ``n_boot``, ``kind``, ``level``, ``seed``, ``plot``).

    Returns
    -------
    int
        0; warnings of the estimate go to stderr.  User mistakes raise
        :class:`~symgait.errors.InputError` (an error about the strides names
        ``detect`` or ``events``).
    """
    from symgait.gait.phasewise import phase_multipliers
    from symgait.results import dumps

    _check_plot(args.plot)
    sd = _prepare(args)
    try:
        res = phase_multipliers(sd.states, args.method, n_boot=args.n_boot, level=args.level,
                                kind=args.kind, seed=args.seed, progress=sys.stderr.isatty())
    except InputError as exc:            # the states' strides came from --events or --detect
        if exc.argument == "states":
            raise exc.renamed(lambda _: "detect" if args.detect else "events") from None
        raise
    out = res.as_dict()
    out["strides"] = sd.as_dict()["strides"] | {"events": sd.events_source}
    out["gaps"] = sd.as_dict()["gaps"]
    if args.plot:
        from symgait.gait.figures import plot_max_modulus

        plot_max_modulus(res, args.plot, argument="plot")
        out["plot"] = str(args.plot)
    for w in res.warnings:
        print(f"symgait gait floquet: warning: {w}", file=sys.stderr)
    if args.json:
        print(dumps(out))
        return 0
    print(f"{res.n_strides} strides, dimension {res.dimension}, method {res.method}, "
          f"{100 * res.level:.0f}% {res.kind} intervals ({res.n_boot} resamples)")
    print(f"{'phase':>7s} {'max|FM|':>9s}  interval")
    for p in out["phases"]:
        lo, hi = p["max_abs_interval"]
        print(f"{p['phase']:7.4g} {p['max_abs']:9.4f}  [{lo:.4f}, {hi:.4f}]")
    if args.plot:
        print(f"wrote {args.plot}")
    return 0


def cmd_placement(args: argparse.Namespace) -> int:
    """``symgait gait placement``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (``file``, ``time``, ``com``, ``foot``,
        ``leg_length``, ``events``, ``w_max``, ``g``, ``window``, ``max_gap``,
        ``plot``, ``json``).

    Returns
    -------
    int
        0 (user mistakes raise :class:`~symgait.errors.InputError`).
    """
    from symgait.gait.events import read_events
    from symgait.gait.placement import fit_recording
    from symgait.gait.recording import read_recording
    from symgait.results import dumps

    _check_plot(args.plot)
    rec = read_recording(args.file, args.time, argument="file")
    events = read_events(args.events, argument="events") if args.events else None
    fit = fit_recording(rec, com=args.com, foot=args.foot, leg_length=args.leg_length,
                        events=events, w_max=args.w_max, g=args.g, max_gap=args.max_gap,
                        window=args.window)
    if args.plot:
        from symgait.gait.figures import plot_placement

        plot_placement(fit, args.plot, argument="plot")
    out = fit.as_dict()
    if args.json:
        print(dumps(out))
        return 0
    print(f"{out['n_steps']} steps, omega0 = {out['omega0']:.4g} 1/s (leg length "
          f"{out['leg_length']:.4g} m), step time {out['step_time']:.4g} s")
    print(f"lateral margin of stability: mean {out['mos_lateral_mean']:.4g} m, "
          f"SD {out['mos_lateral_sd']:.4g} m")
    o, p = out["offset"], out["positional"]
    print(f"offset (2.16):     b_z = {o['b_z']:.4g} m [{o['b_z_interval'][0]:.4g}, "
          f"{o['b_z_interval'][1]:.4g}]  BIC {o['bic']:.2f}")
    print(f"positional (2.19): b_z = {p['b_z']:.4g} m [{p['b_z_interval'][0]:.4g}, "
          f"{p['b_z_interval'][1]:.4g}], k = {p['k']:.4g} [{p['k_interval'][0]:.4g}, "
          f"{p['k_interval'][1]:.4g}]  BIC {p['bic']:.2f}")
    print(f"better fit: {out['better']} ({out['criterion']})")
    b = out["basin"]
    if b is not None:
        print(f"eigenvalues {', '.join(f'{v:.4g}' for v in b['eigenvalues'])}; stable: "
              f"{b['stable']}; basin empty: {b['empty']}; recoverable steps "
              f"{out['recoverable_fraction']:.3g}")
    for w in out["warnings"]:
        print(f"warning: {w}")
    return 0


def add_cli(subparsers: Any) -> None:
    """Register ``symgait gait strides|floquet|placement``.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The top-level parser's subcommands; ``gait`` is added to them.

    Returns
    -------
    None

    Examples
    --------
    >>> import argparse
    >>> sub = argparse.ArgumentParser(prog="symgait").add_subparsers()
    >>> add_cli(sub)
    >>> sub.choices["gait"].parse_args(["floquet", "x.csv", "--detect", "knee"]).method
    'vaah'
    """
    g = subparsers.add_parser("gait", help="from a gait recording to stability numbers: "
                              "strides, Floquet multipliers per phase, foot placement")
    gs = g.add_subparsers(dest="gait_command", metavar="SUBCOMMAND")
    g.set_defaults(func=lambda a: (g.print_help(), 0)[1])

    s = gs.add_parser("strides", help="heel strikes, strides, states at each phase "
                      "(stride CSVs for `symgait floquet estimate`)")
    _inputs(s)
    s.add_argument("--out", metavar="DIR", help="write phase_XXX.csv (one row per stride), "
                   "strides.csv and summary.json into DIR")
    s.set_defaults(func=cmd_strides)

    f = gs.add_parser("floquet", help="Floquet multipliers at every phase with bootstrap "
                      "intervals")
    _inputs(f)
    f.add_argument("--method", default="vaah", choices=("yw", "ls", "burg", "ahn", "vaah"),
                   help="estimator (default: %(default)s)")
    f.add_argument("--bootstrap", dest="n_boot", type=int, default=1000, metavar="N",
                   help="bootstrap resamples (default: %(default)s)")
    f.add_argument("--interval", dest="kind", default="bias-corrected",
                   choices=("bias-corrected", "basic"), help="interval kind (default: "
                   "%(default)s)")
    f.add_argument("--level", type=float, default=0.95, help="interval level (default: "
                   "%(default)s)")
    f.add_argument("--seed", type=int, default=0, help="bootstrap seed (default: %(default)s)")
    f.add_argument("--plot", metavar="FILE.png", help="largest modulus against phase (PNG)")
    f.set_defaults(func=cmd_floquet)

    p = gs.add_parser("placement", help="extrapolated centre of mass, margin of stability, "
                      "fits of Hof's foot-placement controllers")
    p.add_argument("file", metavar="FILE", help="recording: CSV with a header row (or .c3d)")
    p.add_argument("--time", default="time", help="time column, seconds (default: %(default)s)")
    p.add_argument("--com", required=True, metavar="X,Z",
                   help="centre-of-mass columns: forward, lateral (m); X,Y,Z with Y vertical "
                        "also gives the default leg length")
    p.add_argument("--foot", required=True, metavar="LX,LZ,RX,RZ",
                   help="foot positions: forward, lateral of the left and right foot (m), or "
                        "X,Z of one centre-of-pressure / stance-foot track")
    p.add_argument("--leg-length", dest="leg_length", type=float, metavar="L",
                   help="pendulum length l of omega0 = sqrt(g/l), m (default: mean CoM height "
                        "when --com has a vertical column, else 1.0)")
    p.add_argument("--events", metavar="FILE.csv", help="heel strikes of both feet "
                   "(column 'time'); default: detected on the foot tracks")
    p.add_argument("--w-max", dest="w_max", type=float, default=0.8, metavar="W",
                   help="largest step width of the recovery basin, m (default: %(default)s)")
    p.add_argument("--g", type=float, default=9.81, help="gravity, m/s^2 (default: %(default)s)")
    p.add_argument("--window", type=float, metavar="S", help="window of the one-sided cubic "
                   "fit giving the CoM state at heel strike, s (default: 15%% of the median step)")
    p.add_argument("--max-gap", dest="max_gap", type=int, default=10, metavar="N",
                   help="fill gaps of up to N samples linearly (default: %(default)s)")
    p.add_argument("--plot", metavar="FILE.png", help="margins and fits (PNG)")
    p.add_argument("--json", action="store_true", help="JSON output")
    p.set_defaults(func=cmd_placement)
