"""Fuzz test of every subcommand: it answers correctly or refuses clearly, never damages a file.

Command lines are built from each subcommand's argparse definition: a valid,
fast base command line (``BASE``) with one to three arguments replaced by
hostile values drawn from the argument's kind -- numbers (0, negatives,
1e-308, 1e308, NaN, inf), integers, choices (and strings that are not
choices), CSV files (empty, binary, a byte-order mark, NaN, ragged rows, one
row, a constant column) and output paths (an existing directory, a device, a
FIFO, a symbolic link, a missing or read-only directory).  Every run must

- exit 0 or 2 (a user mistake), never 1 (an unexpected error) or hang;
- print no traceback; on exit 2 end with one line ``symgait ...: error: ...``;
- print JSON (with ``--json``) that holds no NaN or infinity;
- leave every file as it was when it fails, and change nothing but ``--out``
  when it succeeds;
- leave no worker process running.

Under CI the examples are derandomized (``conftest.py``).  A longer random
run for developers: ``SYMGAIT_FUZZ_EXAMPLES=500 pytest tests/test_fuzz_cli.py``;
``SYMGAIT_FUZZ_ALL=1`` also fuzzes the subcommands listed in ``NOT_YET_HARDENED``.
"""

from __future__ import annotations

import argparse
import contextlib
import hashlib
import io
import json
import os
import signal
import stat
from collections import Counter
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from symgait.cli import build_parser, main

EXAMPLES = int(os.environ.get("SYMGAIT_FUZZ_EXAMPLES", "12"))
TIMEOUT_S = 60

#: A valid command line per subcommand that runs in about a second at most; ``{csv}`` is a
#: well-formed input file written by the test, ``{out}`` a fresh output path.
BASE: dict[str, list[str]] = {
    "errata": ["--model", "walking", "--json"],
    "coverage": ["--model", "walking", "--json"],
    "codegen": ["--out", "{outdir}", "--model", "walking"],
    "standing bounds": ["--theta", "0.05", "--thetadot", "-0.1", "--json"],
    "standing simulate": ["--theta0", "0.05", "--thetadot0", "0", "--duration", "0.2", "--json"],
    "standing region": ["--dtheta", "20", "--dthetadot", "1.0", "--duration", "0.2",
                        "--workers", "1", "--json"],
    "walking basin": ["--controller", "positional", "--points", "{csv:z,zdot,zc}", "--json"],
    "floquet estimate": ["{csv:x}", "--json"],   # the "good" x, y columns are collinear
    "floquet study": ["--multiplier", "0.5", "--M", "20", "--reps", "20", "--out", "{out}"],
    "lyapunov model": ["--theta0", "0.05", "--thetadot0", "0", "--duration", "0.5", "--json"],
    "lyapunov series": ["{series}", "--json"],
    "lyapunov divergence": ["{series}", "--json"],
    "walker floquet": ["--model", "compass", "--json"],
    "walker strides": ["--model", "compass", "--n", "20", "--noise", "1e-4", "--seed", "1",
                       "--out", "{out}", "--quiet"],
    "walker continue": ["--model", "simplest", "--gamma-min", "0.005", "--gamma-max", "0.006",
                        "--steps", "2", "--json", "--quiet"],
    "walker codegen": ["--model", "simplest", "--out", "{outdir}"],
    "walker record": ["--model", "compass", "--duration", "3", "--out", "{outdir}", "--quiet"],
    "walker basin": ["--model", "simplest", "--grid", "4", "--span", "0.19,0.21,-0.21,-0.19",
                     "--strides", "30", "--json"],
    "gait strides": ["{data:gaitpy_lumbar.csv}", "--events", "{data:gaitpy_lumbar_events.csv}",
                     "--json"],
    "gait floquet": ["{data:gaitpy_lumbar.csv}", "--events", "{data:gaitpy_lumbar_events.csv}",
                     "--bootstrap", "50", "--json"],
    "gait placement": ["{hof}", "--com", "com_x,com_z", "--foot", "left_x,left_z,right_x,right_z",
                       "--json"],
}

#: Subcommands not fuzzed, and why.
EXCLUDED = {
    "derive": "rewrites derivations/ of the checkout; covered by test_core and CI",
    "check": "runs every registered check (minutes); covered by test_checks",
    "reproduce": "runs the whole report (minutes); its --out policy is tested in test_io",
    "bench": "timing runs (minutes); run by CI's smoke test",
    "walker design": "an IPOPT optimisation (seconds per run); its inputs are tested directly",
}

#: Subcommands whose package is not yet hardened (issue 15); emptied as each is.
NOT_YET_HARDENED: set[str] = set()

TRIED: Counter[str] = Counter()

HOSTILE_FLOATS = ["0", "-1", "-0.0", "1e-308", "-1e-308", "1e308", "-1e308", "nan", "inf",
                  "-inf", "1e400", "abc", ""]
HOSTILE_INTS = ["0", "-1", "1", "2", "1000000000", "99999999999999999999", "1.5", "nan", "x"]


def leaf_parsers() -> dict[str, argparse.ArgumentParser]:
    """Subcommand name ("walker floquet") -> its parser, for every leaf of the CLI."""
    out: dict[str, argparse.ArgumentParser] = {}

    def walk(parser: argparse.ArgumentParser, prefix: list[str]) -> None:
        subs = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
        if not subs:
            out[" ".join(prefix)] = parser
            return
        for name, sub in subs[0].choices.items():
            walk(sub, [*prefix, name])

    walk(build_parser(), [])
    return out


LEAVES = leaf_parsers()


def test_every_subcommand_is_fuzzed_or_excluded_with_a_reason():
    unknown = sorted(set(LEAVES) - set(BASE) - set(EXCLUDED))
    assert not unknown, f"add a base command line to BASE (or a reason to EXCLUDED): {unknown}"


# ----------------------------------------------------------------- hostile files
def _csv_text(columns: list[str], kind: str) -> bytes:
    head = ",".join(columns)
    good = [",".join(f"{0.01 * (i + 1) * (j + 1) * (-1) ** i:.4f}" for j in range(len(columns)))
            for i in range(30)]
    body = {
        "good": [head, *good],
        "bom": ["\ufeff" + head, *good],
        "empty": [],
        "header_only": [head],
        "one_row": [head, good[0]],
        "nan": [head, *good[:5], ",".join(["nan"] * len(columns)), *good[5:]],
        "inf": [head, *good[:5], ",".join(["inf"] * len(columns))],
        "ragged": [head, *good[:3], "1"],
        "text": [head, *good[:3], ",".join(["x"] * len(columns))],
        "constant": [head, *[",".join(["0.5"] * len(columns))] * 30],
        "wrong_header": ["a" + head.replace(",", ",a"), *good],
    }
    if kind == "binary":
        return bytes(range(256)) * 4
    return ("\n".join(body[kind]) + "\n").encode() if body[kind] else b""


CSV_KINDS = ["good", "bom", "empty", "header_only", "one_row", "nan", "inf", "ragged", "text",
             "constant", "wrong_header", "binary", "missing", "directory"]
OUT_KINDS = ["directory", "devnull", "fifo", "symlink", "missing_dir", "existing_file"]


class Workspace:
    """A folder of input files and output targets for one run, with a snapshot of everything."""

    def __init__(self, root: Path) -> None:
        self.root = root
        self.n = 0

    def csv(self, columns: list[str], kind: str) -> str:
        self.n += 1
        path = self.root / f"in{self.n}.csv"
        if kind == "missing":
            return str(path)
        if kind == "directory":
            path.mkdir()
            return str(path)
        path.write_bytes(_csv_text(columns, kind))
        return str(path)

    def series(self, kind: str) -> str:
        if kind == "good":
            import numpy as np

            x = np.empty(3000)
            x[0] = 0.3
            for i in range(1, x.size):  # the logistic map, a clean chaotic series
                x[i] = 3.9 * x[i - 1] * (1 - x[i - 1])
            self.n += 1
            path = self.root / f"series{self.n}.csv"
            path.write_text("x\n" + "\n".join(f"{float(v)!r}" for v in x) + "\n")
            return str(path)
        return self.csv(["x"], kind)

    def out(self, kind: str, suffix: str = ".csv") -> str:
        self.n += 1
        path = self.root / f"out{self.n}{suffix}"
        if kind == "fresh":
            return str(path)
        if kind == "directory":
            path.mkdir()
        elif kind == "devnull":
            return os.devnull
        elif kind == "fifo":
            os.mkfifo(path)
        elif kind == "symlink":
            target = self.root / f"target{self.n}{suffix}"
            target.write_text("precious\n")
            path.symlink_to(target)
        elif kind == "missing_dir":
            return str(self.root / f"nodir{self.n}" / f"x{suffix}")
        elif kind == "existing_file":
            path.write_text("precious\n")
            os.chmod(path, 0o644)
        return str(path)

    def snapshot(self) -> dict[str, tuple]:
        out: dict[str, tuple] = {}
        for p in sorted(self.root.rglob("*")):
            st_ = os.lstat(p)
            if stat.S_ISREG(st_.st_mode):
                out[str(p)] = ("file", stat.S_IMODE(st_.st_mode),
                               hashlib.sha256(p.read_bytes()).hexdigest())
            elif stat.S_ISLNK(st_.st_mode):
                out[str(p)] = ("link", os.readlink(p))
            else:
                out[str(p)] = (stat.S_IFMT(st_.st_mode),)
        return out


_HOF: list[Path] = []


def _hof_recording(ws: Workspace) -> str:
    """A copy of one synthetic Hof recording (made once per session, as `walker record` does)."""
    import shutil
    import tempfile

    if not _HOF:
        d = Path(tempfile.mkdtemp(prefix="symgait-fuzz-hof-")) / "rec"
        assert main(["walker", "record", "--model", "hof", "--duration", "20", "--seed", "1",
                     "--out", str(d), "--quiet"]) == 0
        _HOF.append(d / "recording.csv")
    ws.n += 1
    target = ws.root / f"hof{ws.n}.csv"
    shutil.copyfile(_HOF[0], target)
    return str(target)


def _package_data(name: str, ws: Workspace) -> str:
    import shutil
    from importlib.resources import files

    ws.n += 1
    target = ws.root / f"d{ws.n}_{name}"
    shutil.copyfile(str(files("symgait.gait") / "data" / name), target)
    return str(target)


def _materialise(argv: list[str], ws: Workspace) -> list[str]:
    out = []
    for a in argv:
        if a.startswith("{data:"):
            out.append(_package_data(a[6:-1], ws))
        elif a == "{hof}":
            out.append(_hof_recording(ws))
        elif a.startswith("{csv:"):
            out.append(ws.csv(a[5:-1].split(","), "good"))
        elif a == "{series}":
            out.append(ws.series("good"))
        elif a == "{out}":
            out.append(ws.out("fresh"))
        elif a == "{outdir}":
            out.append(ws.out("fresh", suffix=""))
        else:
            out.append(a)
    return out


# ----------------------------------------------------------------- mutations
def _actions(parser: argparse.ArgumentParser) -> list[argparse.Action]:
    return [a for a in parser._actions if a.dest not in ("help",) and
            not isinstance(a, argparse._HelpAction)]


def _kind(action: argparse.Action) -> str:
    names = " ".join(action.option_strings) + " " + action.dest
    if isinstance(action, (argparse._StoreTrueAction, argparse._StoreFalseAction)):
        return "flag"
    if action.choices:
        return "choice"
    if action.dest in ("out",):
        return "out"
    if action.dest in ("file", "points", "states", "events", "store") or "FILE" in str(
            action.metavar):
        return "file"
    if action.dest == "scheduler":
        return "skip"
    if action.type is int:
        return "int"
    if action.type is float or action.type is str:
        return "float"
    if any(k in names for k in ("param", "guess", "multiplier", "jacobian", "M", "methods",
                                "span", "phases", "channels", "model", "seed", "only")):
        return "text"
    return "float"


@st.composite
def command_lines(draw: st.DrawFn, name: str) -> tuple[list[str], list[tuple[str, str, str]]]:
    """A base command line with 1-3 arguments replaced or added with hostile values."""
    parser = LEAVES[name]
    base = list(BASE[name])
    acts = [a for a in _actions(parser) if _kind(a) != "skip"]
    chosen = draw(st.lists(st.sampled_from(acts), min_size=1, max_size=3,
                           unique_by=lambda a: a.dest))
    edits = []
    for a in chosen:
        kind = _kind(a)
        if kind == "flag":
            value = ""
        elif kind == "choice":
            value = draw(st.sampled_from([*map(str, a.choices), "nope", ""]))
        elif kind == "int":
            value = draw(st.sampled_from(HOSTILE_INTS))
        elif kind == "float":
            value = draw(st.one_of(st.sampled_from(HOSTILE_FLOATS),
                                   st.floats(allow_nan=False).map(repr)))
        elif kind == "file":
            value = "csv:" + draw(st.sampled_from(CSV_KINDS))
        elif kind == "out":
            value = "out:" + draw(st.sampled_from(OUT_KINDS))
        else:
            value = draw(st.sampled_from(["", ",", "x=1", "nan", "1,2,3", "theta=1e308",
                                          "m=-1", "0.1,nan", "1e308,1e308", "a=b=c"]))
        edits.append((kind, a.option_strings[0] if a.option_strings else "", value))
    return base, edits


def _apply(name: str, base: list[str], edits: list[tuple[str, str, str]],
           ws: Workspace) -> list[str]:
    argv = _materialise(base, ws)
    for kind, flag, value in edits:
        if kind == "file":
            columns = _base_columns(base)
            v = ws.csv(columns, value[4:]) if "lyapunov" not in name else ws.series(value[4:])
        elif kind == "out":
            v = ws.out(value[4:], suffix="" if name.endswith("codegen") else ".csv")
        else:
            v = value
        if not flag:  # positional: replace the first positional of the base
            for i, a in enumerate(argv):
                if not a.startswith("-") and (i == 0 or not argv[i - 1].startswith("--")):
                    argv[i] = v
                    break
            continue
        if flag in argv:
            i = argv.index(flag)
            if kind == "flag":
                continue
            argv[i + 1] = v
        else:
            argv += [flag] if kind == "flag" else [flag, v]
    return [*name.split(), *argv]


def _base_columns(base: list[str]) -> list[str]:
    for a in base:
        if a.startswith("{csv:"):
            return a[5:-1].split(",")
    return ["x"]


class Hang(BaseException):
    """Raised by the alarm: a command ran longer than TIMEOUT_S."""


def _alarm(signum, frame):
    raise Hang


def run_cli(argv: list[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(TIMEOUT_S)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                rc = main(argv)
            except SystemExit as exc:  # argparse's own errors
                rc = exc.code if isinstance(exc.code, int) else 2
    except Hang:
        rc = -1
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
    return rc, out.getvalue(), err.getvalue()


def _no_nonfinite(text: str) -> None:
    def bad(token: str):
        raise ValueError(f"non-finite number {token} in JSON output")

    json.loads(text, parse_constant=bad)


def _leaked_children() -> list[int]:
    """Worker processes a command left running (they are stopped, and the run fails)."""
    import multiprocessing
    import time

    kids = multiprocessing.active_children()
    deadline = time.monotonic() + 5.0
    while kids and time.monotonic() < deadline:  # a pool shutting down may take a moment
        time.sleep(0.05)
        kids = multiprocessing.active_children()
    for k in kids:
        k.kill()
        k.join(1)
    return [k.pid for k in kids]


def check_run(name: str, argv: list[str], ws: Workspace) -> None:
    before = ws.snapshot()
    rc, out, err = run_cli(argv)
    TRIED[name] += 1
    shown = " ".join(argv)
    leaked = _leaked_children()
    assert not leaked, f"{shown}: left {len(leaked)} worker processes running"
    assert rc != -1, f"{shown}: ran longer than {TIMEOUT_S} s"
    assert rc in (0, 2), f"{shown}: exit {rc}\n{err[-2000:]}"
    assert "Traceback" not in err, f"{shown}: traceback\n{err[-2000:]}"
    after = ws.snapshot()
    if rc == 2:
        last = err.strip().splitlines()[-1] if err.strip() else ""
        assert last.startswith("symgait") and ": error: " in last, f"{shown}: {err!r}"
        changed = {k for k in set(before) | set(after) if before.get(k) != after.get(k)}
        assert not changed, f"{shown}: failed but changed {sorted(changed)}"
        return
    if "--json" in argv and out.strip():
        _no_nonfinite(out)
    # outputs: --out, and --store (a directory of per-cell results that a sweep fills)
    targets = [argv[argv.index(f) + 1] for f in ("--out", "--store") if f in argv]
    for k in set(before) | set(after):
        if before.get(k) == after.get(k):
            continue
        inside = any(k == t or k.startswith(t + "/") or os.path.realpath(t) == k
                     for t in targets)
        assert inside, f"{shown}: succeeded but changed {k}, not --out or --store"


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(BASE))
def test_fuzz_subcommand(name, tmp_path_factory):
    if name in NOT_YET_HARDENED and not os.environ.get("SYMGAIT_FUZZ_ALL"):
        pytest.xfail("issue 15: this package is being hardened")

    @settings(max_examples=EXAMPLES, deadline=None,
              suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
    @given(command_lines(name))
    def fuzz(case):
        base, edits = case
        ws = Workspace(tmp_path_factory.mktemp("fuzz"))
        check_run(name, _apply(name, base, edits, ws), ws)

    fuzz()


@pytest.mark.parametrize("name", sorted(BASE))
def test_base_command_line_is_valid(name, tmp_path_factory):
    if name in NOT_YET_HARDENED and not os.environ.get("SYMGAIT_FUZZ_ALL"):
        pytest.xfail("issue 15: this package is being hardened")
    ws = Workspace(tmp_path_factory.mktemp("base"))
    argv = [*name.split(), *_materialise(BASE[name], ws)]
    rc, out, err = run_cli(argv)
    assert rc == 0, f"{' '.join(argv)}: exit {rc}\n{err[-2000:]}"


def pytest_terminal_summary_lines() -> list[str]:
    """Lines for the terminal summary: command lines tried per subcommand."""
    return [f"fuzz: {TRIED[n]:4d} command lines  symgait {n}" for n in sorted(TRIED)]
