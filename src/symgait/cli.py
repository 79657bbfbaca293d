"""The ``symgait`` command line: one entry point, one subcommand per job.

Core subcommands: ``derive``, ``check``, ``errata``, ``codegen``, ``coverage``,
``reproduce``, ``bench``; each model adds its own (``standing``, ``walking``,
...).  A user mistake (:class:`~symgait.errors.InputError`) prints one line
naming the argument and exits with status 2.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import traceback
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from symgait import __version__
from symgait.errors import InputError


def source_checkout() -> Path | None:
    """The source checkout this copy of symgait runs from, or ``None`` (an installed wheel)."""
    here = Path(__file__).resolve().parents[2]
    if (here / "pyproject.toml").exists() and (here / "src" / "symgait").exists():
        return here
    return None


def project_root() -> Path:
    """The source checkout holding ``derivations/`` (else the working directory)."""
    return source_checkout() or Path.cwd()


def _models_arg(value: str | None) -> list[str] | None:
    from symgait.models import available_models

    if value is None:
        return None
    names = [v.strip() for v in value.split(",") if v.strip()]
    if not names:
        raise InputError("model", value, "must name at least one model: "
                         + ", ".join(available_models()))
    for n in names:
        if n not in available_models():
            raise InputError("model", value, "must be one of " + ", ".join(available_models()))
    return names


def _jobs(value: int | None) -> int:
    from symgait.errors import require_int
    from symgait.verify.parallel import default_jobs

    if value is None:
        return default_jobs()
    return require_int("jobs", value, 1, 64)


# --------------------------------------------------------------------------- derive
def cmd_derive(args: argparse.Namespace) -> int:
    """Run ``symgait derive``: regenerate (or, with ``--check``, compare) ``derivations/``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (attributes ``model``, ``dir``, ``check``, ``quiet``).

    Returns
    -------
    int
        The exit status: 0 on success; 1 when ``--check`` finds out-of-date
        files (listed on stderr).

    Raises
    ------
    InputError
        If ``--dir`` is not a directory (or has no ``derivations/`` to compare
        with), or there is no source checkout and no ``--dir`` (argument ``dir``).
    """
    from symgait.derive import derive_files, write_or_check

    root = _derive_root(args)
    files = derive_files(_models_arg(args.model), progress=not args.quiet)
    changed = write_or_check(root, files, check=args.check, models=_models_arg(args.model))
    if args.check:
        if changed:
            print("derivations are out of date:", file=sys.stderr)
            for c in changed:
                print(f"  {c}", file=sys.stderr)
            print("run `symgait derive` and commit the result", file=sys.stderr)
            return 1
        print(f"derivations up to date ({len(files)} files)")
        return 0
    print(f"wrote {len(files)} files under {root} ({len(changed)} changed)")
    return 0


def _derive_root(args: argparse.Namespace) -> Path:
    """The folder ``derive`` writes or compares: ``--dir``, else the source checkout."""
    if args.dir:
        root = Path(args.dir)
        if not root.is_dir():
            raise InputError("dir", args.dir, "must be an existing directory")
        if args.check and not (root / "derivations").is_dir():
            raise InputError("dir", args.dir, "must hold a derivations/ folder to compare with "
                             "(a symgait source checkout)")
        return root
    root = source_checkout()
    if root is None:
        what = "compare with" if args.check else "write to"
        raise InputError("dir", None, f"symgait runs from an installed package, so there is no "
                         f"source checkout to {what}; give --dir pointing at one (a folder "
                         "holding derivations/)")
    return root


# --------------------------------------------------------------------------- check
def cmd_check(args: argparse.Namespace) -> int:
    """Run ``symgait check``: the registered checks, as a table or JSON.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (attributes ``model``, ``full``, ``json``, ``jobs``).

    Returns
    -------
    int
        The exit status: 0 when every check passes, else 1.

    Raises
    ------
    InputError
        If ``--jobs`` is not an integer in [1, 64] (argument ``jobs``).
    """
    from symgait.verify.checks import format_table, run_checks

    results = run_checks(_models_arg(args.model), full=args.full,
                         progress=not args.json and sys.stderr.isatty(), jobs=_jobs(args.jobs))
    if args.json:
        print(json.dumps([r.as_dict() for r in results], indent=1))
    else:
        print(format_table(results))
    return 0 if all(r.status == "pass" for r in results) else 1


# --------------------------------------------------------------------------- errata
def cmd_errata(args: argparse.Namespace) -> int:
    """Run ``symgait errata``: list the printed formulas that disagree with the derivation.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (attributes ``model``, ``json``).

    Returns
    -------
    int
        The exit status: 0.
    """
    from symgait.derive import all_errata

    errata = all_errata(_models_arg(args.model))
    if args.json:
        print(json.dumps([e.as_dict() for e in errata], indent=1))
        return 0
    for e in errata:
        print(f"{e.equation}: {e.note}")
        print(f"    printed: {e.printed}")
        print(f"    derived: {e.derived}")
        ce = e.counterexample
        if "printed_value" in ce:
            print(f"    at {ce.get('parameters')}: printed {ce['printed_value']}, "
                  f"derived {ce['derived_value']}")
    print(f"{len(errata)} errata")
    return 0


# --------------------------------------------------------------------------- codegen
def cmd_codegen(args: argparse.Namespace) -> int:
    """Run ``symgait codegen``: write the generated C sources of the models into ``--out``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (attributes ``model``, ``out``).

    Returns
    -------
    int
        The exit status: 0.

    Raises
    ------
    InputError
        If ``--out`` cannot be a folder (a file, a missing parent, no
        permission) or a target is not a regular file (argument ``out``);
        nothing is written then.
    """
    from symgait.derive import derive_files
    from symgait.io import write_text

    out = _output_folder(args.out)
    files = derive_files(_models_arg(args.model), progress=False)
    c_files = {Path(rel).parts[-1]: text for rel, text in files.items()
               if len(Path(rel).parts) >= 3 and Path(rel).parts[-2] == "c"}
    for name in c_files:  # refuse before writing anything
        target = out / name
        if target.exists() and not target.is_file():
            raise InputError("out", str(target), "is not a regular file; symgait writes "
                             "only regular files")
    out.mkdir(exist_ok=True)
    for name, text in c_files.items():
        write_text(out / name, text, argument="out")
    print(f"wrote {len(c_files)} C files to {out}")
    return 0


def _output_folder(value: str) -> Path:
    """A folder files are written into: existing, or new in an existing writable directory."""
    out = Path(value)
    if str(value) == "":
        raise InputError("out", value, "must be a directory path")
    if out.exists():
        if not out.is_dir():
            raise InputError("out", value, "is a file; it must be a directory (or a path to "
                             "create)")
        if not os.access(out, os.W_OK | os.X_OK):
            raise InputError("out", value, "cannot be written (permission denied)")
        return out
    if not out.parent.is_dir():
        raise InputError("out", value, f"is in a directory that does not exist ({out.parent})")
    if not os.access(out.parent, os.W_OK | os.X_OK):
        raise InputError("out", value, f"cannot be created (permission denied: {out.parent})")
    return out


# --------------------------------------------------------------------------- coverage
def cmd_coverage(args: argparse.Namespace) -> int:
    """Run ``symgait coverage``: what of each thesis is reproduced, as a table or JSON.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (attributes ``seed``, ``model``, ``json``).

    Returns
    -------
    int
        The exit status: 0.

    Raises
    ------
    InputError
        If ``--seed`` is not a seed file name or short key (argument ``seed``).
    """
    from symgait.results import dumps
    from symgait.verify.contents import CONTENTS, SEEDS
    from symgait.verify.coverage import coverage

    seeds = None
    if args.seed:
        seed = SEEDS.get(args.seed, args.seed)
        if seed not in CONTENTS:
            raise InputError("seed", args.seed, "must be one of " + ", ".join(
                [*CONTENTS, *SEEDS]))
        seeds = [seed]
    items = coverage(seeds, models=_models_arg(args.model))
    if args.json:
        print(dumps([i.as_dict() for i in items]))
        return 0
    from symgait.verify.report import coverage_table

    print("\n".join(coverage_table(items)))
    return 0


# --------------------------------------------------------------------------- reproduce
def cmd_reproduce(args: argparse.Namespace) -> int:
    """Run ``symgait reproduce``: write the report folder ``--out``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (attributes ``out``, ``full``, ``model``, ``jobs``).

    Returns
    -------
    int
        The exit status: 0.

    Raises
    ------
    InputError
        If ``--jobs`` is out of range or ``--out`` cannot be written.
    """
    from symgait.verify.report import reproduce

    out = reproduce(args.out, full=args.full, models=_models_arg(args.model),
                    jobs=_jobs(args.jobs))
    print(f"report written to {out / 'report.md'}")
    return 0


# --------------------------------------------------------------------------- bench
def cmd_bench(args: argparse.Namespace) -> int:
    """Run ``symgait bench``: time our code against the baselines.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (attributes ``quick``, ``only``, ``json``).

    Returns
    -------
    int
        The exit status: 0.
    """
    from symgait.bench import format_bench, run_benchmarks

    results = run_benchmarks(quick=args.quick, only=args.only)
    if args.json:
        print(json.dumps(results, indent=1))
    else:
        print(format_bench(results))
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every subcommand."""
    from symgait.models import available_models, model_module

    p = argparse.ArgumentParser(
        prog="symgait",
        description="Stability analysis of gait and balance models: derivations, checks, "
        "errata, generated code.",
    )
    p.add_argument("--version", action="version", version=f"symgait {__version__}")
    p.add_argument("--traceback", action="store_true",
                   help="show the traceback of an unexpected error (accepted anywhere)")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    d = sub.add_parser("derive", help="regenerate derivations/ (or --check it)")
    d.add_argument("--check", action="store_true", help="exit 1 if derivations/ is out of date")
    d.add_argument("--model", help="comma-separated models (default: all)")
    d.add_argument("--dir", help="folder holding derivations/ to write or compare (default: "
                   "the source checkout symgait runs from)")
    d.add_argument("--quiet", action="store_true", help="no progress bar")
    d.set_defaults(func=cmd_derive)

    c = sub.add_parser("check", help="run closed-form versus numeric checks")
    c.add_argument("--json", action="store_true", help="JSON list of results")
    c.add_argument("--model", help="comma-separated models (default: all)")
    c.add_argument("--full", action="store_true", help="include the heavy checks")
    c.add_argument("--jobs", type=int, help="worker processes (default: CPUs, at most 4)")
    c.set_defaults(func=cmd_check)

    e = sub.add_parser("errata", help="list printed formulas that disagree with the derivation")
    e.add_argument("--json", action="store_true", help="JSON list of errata")
    e.add_argument("--model", help="comma-separated models (default: all)")
    e.set_defaults(func=cmd_errata)

    g = sub.add_parser("codegen", help="write the generated C sources and headers")
    g.add_argument("--out", required=True, help="output directory")
    g.add_argument("--model", help="comma-separated models (default: all)")
    g.set_defaults(func=cmd_codegen)

    v = sub.add_parser("coverage", help="every table, figure and claim of the theses, "
                       "with its verdict")
    v.add_argument("--seed", help="one seed: its file name (001_3a8d4396c689bdcf.txt) or key "
                   "(yang2007)")
    v.add_argument("--model", help="comma-separated models to ask (default: all)")
    v.add_argument("--json", action="store_true", help="JSON list of items")
    v.set_defaults(func=cmd_coverage)

    r = sub.add_parser("reproduce", help="run the reproduction and write a report folder")
    r.add_argument("--out", default="symgait-report", help="report folder (default: %(default)s)")
    r.add_argument("--full", action="store_true", help="also run the heavy full studies")
    r.add_argument("--model", help="comma-separated models (default: all)")
    r.add_argument("--jobs", type=int, help="worker processes (default: CPUs, at most 4)")
    r.set_defaults(func=cmd_reproduce)

    b = sub.add_parser("bench", help="benchmarks: our code against the usual baseline")
    b.add_argument("--json", action="store_true", help="JSON list of results")
    b.add_argument("--quick", action="store_true", help="smaller sizes (a smoke run)")
    b.add_argument("--only", help="run benchmarks whose name contains this text")
    b.set_defaults(func=cmd_bench)

    for name in available_models():
        mod = model_module(name)
        if hasattr(mod, "add_cli"):
            mod.add_cli(sub)
    return p


def _flag_namer(parser: argparse.ArgumentParser, args: argparse.Namespace) -> Any:
    """Map a Python parameter name to the option string of the matching argparse action."""
    explicit = dict(getattr(args, "flag_map", None) or {})
    sub = getattr(args, "_parser", None) or parser
    by_dest: dict[str, str] = {}
    for action in sub._actions:
        if action.dest in (argparse.SUPPRESS, "help"):
            continue
        if action.option_strings:
            longs = [o for o in action.option_strings if o.startswith("--")]
            by_dest[action.dest] = (longs or action.option_strings)[0]
        else:
            meta = action.metavar if isinstance(action.metavar, str) else None
            by_dest[action.dest] = meta or action.dest.upper()

    def name(argument: str) -> str:
        return explicit.get(argument) or by_dest.get(argument) or argument

    return name


def _tag_parsers(parser: argparse.ArgumentParser) -> None:
    """Record on every subparser's defaults which parser it is (for flag names in errors)."""
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                sub.set_defaults(_parser=sub)
                _tag_parsers(sub)


def _quiet_stdout() -> None:
    """After a closed pipe: point stdout at /dev/null so the interpreter's flush is silent."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``symgait`` command.

    A user mistake prints one line naming the flag and returns 2; an
    interrupt returns 130 and writes nothing new; a closed output pipe ends
    quietly (141, as Unix tools killed by SIGPIPE); an unexpected error
    prints one line and returns 1 (``--traceback``, anywhere on the line,
    shows the traceback).

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit status.

    Examples
    --------
    >>> main(["--version"])  # doctest: +SKIP
    symgait 0.2.0
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    show_traceback = "--traceback" in argv
    argv = [a for a in argv if a != "--traceback"]
    parser = build_parser()
    _tag_parsers(parser)
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 0
    sub = getattr(args, "_parser", None)
    command = sub.prog.split(" ", 1)[-1] if sub is not None else "symgait"
    try:
        status = int(args.func(args) or 0)
        sys.stdout.flush()
        return status
    except InputError as exc:
        err = exc.renamed(_flag_namer(parser, args))
        print(f"symgait {command}: error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"symgait {command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        _quiet_stdout()
        return 141
    except Exception as exc:  # noqa: BLE001 - the last line of defence: one line, exit 1
        if show_traceback:
            traceback.print_exc()
        else:
            msg = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
            print(f"symgait {command}: internal error: {type(exc).__name__}"
                  f"{': ' + msg if msg else ''} (a bug: rerun with --traceback and report it)",
                  file=sys.stderr)
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
