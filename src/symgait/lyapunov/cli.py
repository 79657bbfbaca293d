"""``symgait lyapunov model|series`` and the ``symgait standing simulate|region`` hooks."""

from __future__ import annotations

import argparse
import math
import sys
from typing import Any

from symgait.errors import InputError


def _params(items: list[str] | None) -> Any:
    from symgait.standing.params import StandingParams, parse_param_overrides

    return StandingParams.table33(**parse_param_overrides(items))


def _common_model_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--theta0", type=float, required=True, help="initial angle [rad]")
    p.add_argument("--thetadot0", type=float, required=True, help="initial velocity [rad/s]")
    p.add_argument("--param", action="append", metavar="NAME=VALUE",
                   help="override a Table 3.3 parameter (m m_f g r I a b L_f mu c)")
    p.add_argument("--kp", type=float, default=10000.0, help="proportional gain [N m]")
    p.add_argument("--kd", type=float, default=2000.0, help="derivative gain [N m s]")
    p.add_argument("--duration", type=float, default=100.0, help="simulated time [s]")
    p.add_argument("--h", type=float, default=5e-4, help="integration step [s]")
    p.add_argument("--scheme", default="rk4", help="integrator: rk4 (default) or nsfd (the "
                   "thesis's non-standard finite differences (4.11)-(4.33), first order)")
    p.add_argument("--json", action="store_true", help="JSON output")


def cmd_model(args: argparse.Namespace) -> int:
    """Model-based spectrum of the switching controller from one initial state.

    Parameters
    ----------
    args : argparse.Namespace
        Reads ``theta0``, ``thetadot0`` [rad, rad/s], ``param`` (list of ``NAME=VALUE``
        overrides of Table 3.3, or None), ``kp``, ``kd``, ``duration``, ``h`` [s],
        ``scheme`` (``rk4`` or ``nsfd``) and ``json`` (bool).

    Returns
    -------
    int
        Exit status 0 (input errors are raised as InputError and mapped by the CLI).
    """
    from symgait.lyapunov.controller import simulate

    run = simulate(args.theta0, args.thetadot0, params=_params(args.param), kp=args.kp,
                   kd=args.kd, duration=args.duration, h=args.h, record=False,
                   scheme=args.scheme)
    out = {"theta0": args.theta0, "thetadot0": args.thetadot0, "outcome": run.outcome,
           "t_end": run.t_end, "exponents": [float(v) for v in run.exponents],
           "exponents_bits": [float(v / math.log(2.0)) for v in run.exponents],
           "n_switches": run.n_switches, "final_state": [float(v) for v in run.x[-1]]}
    if args.json:
        from symgait.results import dumps

        print(dumps(out))
    else:
        print(f"outcome {run.outcome} at t = {run.t_end:.4f} s, {run.n_switches} switches")
        print("exponents [1/s]: " + ", ".join(f"{v:.6g}" for v in run.exponents))
    return 0


def read_series(path: str, column: str | None) -> Any:
    r"""One column of a CSV file (header optional; default the first column).

    Parameters
    ----------
    path : str
        CSV file; a header row is detected automatically (``header="auto"``).
    column : str or None
        Column name; None for the first column.

    Returns
    -------
    numpy.ndarray, shape (n,)
        The column as float64.

    Raises
    ------
    InputError
        ``file``: missing, unreadable, non-numeric, NaN/inf or ragged file, or no such
        column.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = pathlib.Path(d) / "x.csv"
    ...     _ = p.write_text("x,y\n1,2\n3,4\n")
    ...     read_series(str(p), "y").tolist()
    [2.0, 4.0]
    """
    from symgait.io import read_csv

    table = read_csv(path, [column] if column else None, argument="file", header="auto")
    return table[column] if column else table.data[:, 0]


def cmd_series(args: argparse.Namespace) -> int:
    """Spectrum of a time series read from a CSV file.

    Parameters
    ----------
    args : argparse.Namespace
        Reads ``file``, ``column``, ``dim``, ``lag``, ``local_dim``, ``order``,
        ``evolve``, ``neighbours``, ``theiler`` (int or None: chosen from the data),
        ``dt`` (sampling interval), ``reverse`` (bool), ``max_refs`` (int) and ``json``.

    Returns
    -------
    int
        Exit status 0.
    """
    from symgait.lyapunov.timeseries import series_spectrum
    from symgait.results import dumps

    x = read_series(args.file, args.column)
    res = series_spectrum(x, dim=args.dim, lag=args.lag, local_dim=args.local_dim,
                          order=args.order, evolve=args.evolve, neighbours=args.neighbours,
                          theiler=args.theiler, dt=args.dt, reverse=args.reverse,
                          max_refs=args.max_refs)
    if args.json:
        print(dumps(res.as_dict()))
    else:
        print(format_spectrum(res))
    return 0


def format_spectrum(res: Any) -> str:
    """Text report of a :class:`~symgait.lyapunov.timeseries.SeriesSpectrum`.

    Parameters
    ----------
    res : SeriesSpectrum
        Result of :func:`symgait.lyapunov.timeseries.series_spectrum`.

    Returns
    -------
    str
        Multi-line text: verdict, reliability, exponents with standard errors, the
        classification of each exponent, the embedding, prediction error and work.
    """
    def vals(v: Any, se: Any = None) -> str:
        if not len(v):
            return "none"
        if se is None:
            return ", ".join(f"{a:.5g}" for a in v)
        return ", ".join(f"{a:.5g} +- {b:.2g}" for a, b in zip(v, se, strict=True))

    e = res.embedding
    lines = [f"verdict: {res.verdict}"] + [f"  - {r}" for r in res.verdict_reasons]
    lines += [f"reliable: {'yes' if res.reliable else 'no'}"] + [
        f"  - {r}" for r in res.reliability_reasons + res.warnings]
    lines += [f"exponents (real, per unit of dt): {vals(res.exponents, res.standard_errors)}",
              f"spurious exponents: {vals(res.spurious_exponents)}",
              f"undecided exponents: {vals(res.undecided_exponents)}"]
    for v, c, r in zip(res.all_exponents, res.classification, res.reasons, strict=True):
        lines.append(f"  {v:12.5g}  {c:9s}  {r}")
    lines.append("embedding:")
    for k in ("dim", "lag", "local_dim", "theiler", "evolve", "neighbours", "order"):
        lines.append(f"  {k} = {e[k]}  ({e['how'].get(k, '')})")
    p = res.prediction
    lines.append(f"prediction {p['horizon']} samples ahead: local maps / linear "
                 f"AR({p['ar_order']}) mean squared error = {p['ratio']:.3g}")
    w = res.work
    lines.append(f"work: {w['references']} local maps, {w['samples_used']} of {w['samples']} "
                 f"samples used (bounds: {w['max_refs']} maps, {w['max_pool']} samples)")
    return "\n".join(lines)


def cmd_divergence(args: argparse.Namespace) -> int:
    """Rosenstein and Kantz divergence curves of a CSV series.

    Parameters
    ----------
    args : argparse.Namespace
        Reads ``file``, ``column``, ``dim``, ``lag``, ``theiler`` (int or None),
        ``period`` (stride period [samples] or None), ``dt``, ``horizon`` (int or None),
        ``plot`` (PNG path or None) and ``json``.

    Returns
    -------
    int
        Exit status 0.

    Raises
    ------
    InputError
        ``plot``: the name does not end in ``.png``.
    """
    from symgait.lyapunov.divergence import divergence
    from symgait.results import dumps

    if args.plot and not str(args.plot).lower().endswith(".png"):
        raise InputError("plot", args.plot, "must be a .png file name")
    x = read_series(args.file, args.column)
    res = divergence(x, dim=args.dim, lag=args.lag, theiler=args.theiler, period=args.period,
                     dt=args.dt, horizon=args.horizon)
    if args.plot:
        from symgait.lyapunov.figures_series import plot_divergence

        plot_divergence(res, args.plot)
    if args.json:
        print(dumps(res.as_dict()))
    else:
        print(format_divergence(res))
    return 0


def format_divergence(res: Any) -> str:
    """Text report of a :class:`~symgait.lyapunov.divergence.DivergenceResult`.

    Parameters
    ----------
    res : DivergenceResult
        Result of :func:`symgait.lyapunov.divergence.divergence`.

    Returns
    -------
    str
        Multi-line text: verdict and reasons, the Rosenstein and Kantz slopes, the
        short- and long-term slopes when a period was given, embedding and work.
    """
    lines = [f"verdict: {res.verdict}"] + [f"  - {r}" for r in res.reasons]
    for name in ("rosenstein", "kantz"):
        a, b = getattr(res, f"{name}_range")
        lines.append(f"{name}: lambda_1 = {getattr(res, f'{name}_exponent'):.5g} per unit of "
                     f"dt (slope over samples {a}-{b}, R^2 {getattr(res, f'{name}_r2'):.4f})")
    for name, d in (("short-term (0-1 period)", res.short_term),
                    ("long-term (4-10 periods)", res.long_term)):
        if d is not None:
            lines.append(f"{name}: {d['per_period']:.5g} per period, {d['per_time']:.5g} "
                         "per unit of dt")
    e = res.embedding
    lines.append(f"embedding: dim {e['dim']}, lag {e['lag']}, Theiler {e['theiler']}; "
                 f"{res.work['references']} references, horizon {res.work['horizon']} samples")
    return "\n".join(lines)


def _series_file_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", metavar="FILE.csv", help="CSV file (header row optional)")
    p.add_argument("--column", help="column name (default: the first column)")
    p.add_argument("--dt", type=float, default=1.0, help="sampling interval (exponents per "
                   "unit of dt; default: per sample)")
    p.add_argument("--dim", type=int, help="embedding dimension d_E (default: false nearest "
                   "neighbours)")
    p.add_argument("--lag", type=int, help="delay T_lag [samples] (default: mutual "
                   "information)")
    p.add_argument("--theiler", type=int, help="Theiler window [samples] (default: "
                   "autocorrelation time)")
    p.add_argument("--json", action="store_true", help="JSON output")


def add_cli(subparsers: Any) -> None:
    """Register ``symgait lyapunov``.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The top-level sub-command registry of ``symgait``.

    Returns
    -------
    None
        Adds ``lyapunov model``, ``lyapunov series`` and ``lyapunov divergence``.

    Examples
    --------
    >>> p = argparse.ArgumentParser()
    >>> add_cli(p.add_subparsers())
    >>> p.parse_args(["lyapunov", "model", "--theta0", "0.1", "--thetadot0", "0"]).kp
    10000.0
    """
    lp = subparsers.add_parser("lyapunov", help="Lyapunov exponents: model-based and from "
                               "time series (Yang 2007, ch. 4-5)")
    sub = lp.add_subparsers(dest="lyapunov_command", metavar="COMMAND", required=True)
    m = sub.add_parser("model", help="model-based spectrum of the switching controller")
    _common_model_args(m)
    m.set_defaults(func=cmd_model)
    s = sub.add_parser("series", help="Lyapunov spectrum of a scalar time series (CSV), "
                       "settings chosen from the data")
    _series_file_args(s)
    s.add_argument("--local-dim", dest="local_dim", type=int,
                   help="local dimension d_L of the Jacobians (default: prediction error)")
    s.add_argument("--order", type=int, help="Taylor-map order 1-3 (default: prediction error)")
    s.add_argument("--evolve", type=int, help="evolving time T_evol [samples] (default: "
                   "prediction error)")
    s.add_argument("--neighbours", type=int, help="neighbours per local fit (default: "
                   "prediction error)")
    s.add_argument("--reverse", action=argparse.BooleanOptionalAction, default=True,
                   help="time-reversal test of real/spurious exponents (default: on)")
    s.add_argument("--max-refs", dest="max_refs", type=int, default=20000,
                   help="bound on the local maps accumulated (default: %(default)s)")
    s.set_defaults(func=cmd_series, flag_map={"x": "FILE.csv"})
    d = sub.add_parser("divergence", help="largest exponent from Rosenstein and Kantz "
                       "divergence curves (CSV series)")
    _series_file_args(d)
    d.add_argument("--period", type=float, help="stride period [samples]: short- and "
                   "long-term slopes (Dingwell and Cusumano 2000)")
    d.add_argument("--horizon", type=int, help="samples followed (default: 10 periods, or "
                   "until saturation)")
    d.add_argument("--plot", help="write the curves with the fitted ranges as PNG")
    d.set_defaults(func=cmd_divergence, flag_map={"x": "FILE.csv"})


def cmd_simulate(args: argparse.Namespace) -> int:
    """``symgait standing simulate``: one run of the switching (or conventional) controller.

    Parameters
    ----------
    args : argparse.Namespace
        Reads ``theta0``, ``thetadot0``, ``param``, ``kp``, ``kd``, ``duration``, ``h``,
        ``scheme``, ``conventional`` (bool), ``out`` (CSV path or None) and ``json``.

    Returns
    -------
    int
        Exit status 0.
    """
    import numpy as np

    from symgait.io import write_csv
    from symgait.lyapunov.controller import simulate
    from symgait.results import dumps

    run = simulate(args.theta0, args.thetadot0, params=_params(args.param), kp=args.kp,
                   kd=args.kd, duration=args.duration, h=args.h,
                   conventional=args.conventional, scheme=args.scheme)
    if args.out:
        x = np.asarray(run.x, dtype=float)
        write_csv(args.out, ["t", "theta", "thetadot", "mode"],
                  [np.round(np.asarray(run.t, dtype=float), 12), x[:, 0], x[:, 1],
                   np.asarray(run.mode).astype(str)], argument="out")
    out = {"outcome": run.outcome, "t_end": run.t_end, "n_switches": run.n_switches,
           "final_state": [float(v) for v in run.x[-1]],
           "exponents": [float(v) for v in run.exponents],
           "events": [{"t": t, "event": e} for t, e in run.events]}
    print(dumps(out) if args.json else
          f"{run.outcome} at t = {run.t_end:.4f} s; {run.n_switches} switches; final state "
          f"{run.x[-1].tolist()}")
    return 0


def add_simulate_cli(subparsers: Any) -> None:
    """Add ``simulate`` to the ``symgait standing`` sub-subparsers.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The sub-subparsers of ``symgait standing``.

    Returns
    -------
    None

    Examples
    --------
    >>> p = argparse.ArgumentParser()
    >>> add_simulate_cli(p.add_subparsers())
    >>> p.parse_args(["simulate", "--theta0", "0.1", "--thetadot0", "0"]).duration
    10.0
    """
    p = subparsers.add_parser("simulate", help="simulate the PD-based switching controller "
                              "(4.1) with exact event location")
    _common_model_args(p)
    p.set_defaults(duration=10.0)
    p.add_argument("--conventional", action="store_true", help="plain PD (no saturation)")
    p.add_argument("--out", help="write the trajectory as CSV (t,theta,thetadot,mode)")
    p.set_defaults(func=cmd_simulate)


def cmd_region(args: argparse.Namespace) -> int:
    """``symgait standing region``: classify Gamma on a grid through the sweep layer.

    The ``--out`` target is checked before the first cell runs (the CSV appears only when
    the sweep completes).

    Parameters
    ----------
    args : argparse.Namespace
        Reads ``dtheta_deg`` [deg], ``dthetadot`` [rad/s], ``duration`` [s], ``param``,
        ``workers`` (int or None), ``scheduler`` (Dask address or None), ``store``
        (directory or None), ``out`` (CSV path or None) and ``json``.

    Returns
    -------
    int
        Exit status 0.
    """
    import contextlib
    from collections import Counter

    import numpy as np

    from symgait.io import csv_writer
    from symgait.lyapunov.region import stability_region
    from symgait.results import dumps
    from symgait.standing.params import parse_param_overrides

    overrides = parse_param_overrides(args.param)
    names = ["theta", "thetadot", "outcome", "lambda1", "lambda2"]
    with (csv_writer(args.out, names, argument="out", fmt="%.10g") if args.out
          else contextlib.nullcontext()) as out:
        res = stability_region(args.dtheta_deg, args.dthetadot, duration=args.duration,
                               store=args.store, workers=args.workers,
                               scheduler=args.scheduler,
                               progress=not args.json and sys.stderr.isatty(),
                               params=overrides)
        if out is not None:
            out.write([np.array([r["theta"] for r in res]),
                       np.array([r["thetadot"] for r in res]),
                       np.array([r["outcome"] for r in res]),
                       np.array([r["exponents"][0] for r in res]),
                       np.array([r["exponents"][1] for r in res])])
    counts = Counter(r["outcome"] for r in res)
    if args.json:
        print(dumps({"cells": res, "counts": dict(counts)}))
    else:
        print(f"{len(res)} cells: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())))
    return 0


def add_region_cli(subparsers: Any) -> None:
    """Add ``region`` to the ``symgait standing`` sub-subparsers.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The sub-subparsers of ``symgait standing``.

    Returns
    -------
    None

    Examples
    --------
    >>> p = argparse.ArgumentParser()
    >>> add_region_cli(p.add_subparsers())
    >>> p.parse_args(["region", "--dtheta", "2.5"]).dtheta_deg
    2.5
    """
    p = subparsers.add_parser("region", help="stability region over Gamma (sweep: local "
                              "processes or a Dask cluster)")
    p.add_argument("--dtheta", dest="dtheta_deg", type=float, default=5.0,
                   help="theta step [deg]")
    p.add_argument("--dthetadot", type=float, default=0.1, help="thetadot step [rad/s]")
    p.add_argument("--duration", type=float, default=10.0, help="simulated time per cell [s]")
    p.add_argument("--param", action="append", metavar="NAME=VALUE")
    p.add_argument("--workers", type=int, help="local processes (default: all cores)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="Dask scheduler address")
    p.add_argument("--store", help="directory of per-cell results (resume)")
    p.add_argument("--out", help="write the cells as CSV")
    p.add_argument("--json", action="store_true", help="JSON output")
    p.set_defaults(func=cmd_region, flag_map={"params": "--param"})
