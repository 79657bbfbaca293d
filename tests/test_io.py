"""The output policy and the CSV reader of symgait.io, and the CLI's last line of defence.

Referees: the file system itself (os.stat, the bytes on disk), never our own output.
"""

from __future__ import annotations

import os
import stat
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from symgait.cli import main
from symgait.errors import InputError
from symgait.io import (
    csv_writer,
    iter_csv,
    output_directory,
    read_csv,
    save_figure,
    write_csv,
    write_text,
)


# ----------------------------------------------------------------- writing
def test_regular_file_replaced_atomically_keeping_its_mode(tmp_path):
    f = tmp_path / "out.txt"
    f.write_text("old")
    os.chmod(f, 0o644)
    write_text(f, "new")
    assert f.read_text() == "new"
    assert stat.S_IMODE(os.stat(f).st_mode) == 0o644
    assert [p.name for p in tmp_path.iterdir()] == ["out.txt"]


def test_new_file_follows_the_umask(tmp_path):
    old = os.umask(0o027)
    try:
        write_text(tmp_path / "n.txt", "x")
    finally:
        os.umask(old)
    assert stat.S_IMODE(os.stat(tmp_path / "n.txt").st_mode) == 0o640


def test_symlink_is_written_through(tmp_path):
    target = tmp_path / "target.txt"
    target.write_text("old")
    link = tmp_path / "link.txt"
    link.symlink_to(target)
    write_text(link, "new")
    assert link.is_symlink() and target.read_text() == "new"


@pytest.mark.parametrize("kind", ["dir", "fifo", "device"])
def test_non_regular_targets_are_refused(tmp_path, kind):
    if kind == "dir":
        path = tmp_path / "d"
        path.mkdir()
    elif kind == "fifo":
        path = tmp_path / "fifo"
        os.mkfifo(path)
    else:
        path = "/dev/null"
    before = os.stat(path)
    with pytest.raises(InputError, match="out"):
        write_text(path, "x")
    after = os.stat(path)
    assert stat.S_IFMT(before.st_mode) == stat.S_IFMT(after.st_mode)


def test_missing_and_read_only_directories_are_input_errors(tmp_path):
    with pytest.raises(InputError, match="does not exist"):
        write_text(tmp_path / "no" / "x.txt", "x")
    ro = tmp_path / "ro"
    ro.mkdir()
    os.chmod(ro, 0o555)
    try:
        if os.access(ro, os.W_OK):  # root ignores permissions
            pytest.skip("running as a user that can write read-only directories")
        with pytest.raises(InputError, match="cannot be written"):
            write_text(ro / "x.txt", "x")
    finally:
        os.chmod(ro, 0o755)


def test_error_inside_csv_writer_leaves_old_file(tmp_path):
    f = tmp_path / "o.csv"
    f.write_text("precious\n")
    with pytest.raises(RuntimeError), csv_writer(f, ["a"]) as w:
        w.write([np.arange(3.0)])
        raise RuntimeError("boom")
    assert f.read_text() == "precious\n"
    assert [p.name for p in tmp_path.iterdir()] == ["o.csv"]


def test_figure_to_a_directory_is_refused_before_rendering(tmp_path):
    from symgait.io import pyplot

    fig = pyplot().figure()
    with pytest.raises(InputError, match="directory"):
        save_figure(fig, tmp_path, make_parents=False)
    pyplot().close(fig)


def test_output_directory_never_replaces_a_file_or_a_foreign_directory(tmp_path):
    f = tmp_path / "file"
    f.write_text("mine")
    with pytest.raises(InputError, match="is a file"), output_directory(f):
        pass
    assert f.read_text() == "mine"
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "thesis.tex").write_text("x")
    with pytest.raises(InputError, match="did not write"), output_directory(foreign):
        pass
    assert (foreign / "thesis.tex").exists()
    ours = tmp_path / "ours"
    for text in ("1", "2"):
        with output_directory(ours) as tmp:
            (tmp / "a.txt").write_text(text)
    assert (ours / "a.txt").read_text() == "2"
    with pytest.raises(KeyboardInterrupt), output_directory(ours) as tmp:
        (tmp / "a.txt").write_text("3")
        raise KeyboardInterrupt
    assert (ours / "a.txt").read_text() == "2"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file", "foreign", "ours"]


# ----------------------------------------------------------------- reading
@given(st.lists(st.tuples(st.floats(allow_nan=False, allow_infinity=False, width=64),
                          st.floats(allow_nan=False, allow_infinity=False, width=64)),
                min_size=1, max_size=30),
       st.booleans(), st.sampled_from([",", "\t", ";"]))
def test_written_csv_reads_back_exactly(tmp_path_factory, rows, bom, sep):
    d = tmp_path_factory.mktemp("rt")
    a = np.array(rows, dtype=float)
    text = ("\ufeff" if bom else "") + f"x{sep}y\n" + "".join(
        f"{u!r}{sep}{v!r}\n" for u, v in rows)
    (d / "t.csv").write_text(text)
    np.testing.assert_array_equal(read_csv(d / "t.csv", ("x", "y"), argument="p").data, a)
    write_csv(d / "w.csv", ["x", "y"], [a[:, 0], a[:, 1]])
    np.testing.assert_array_equal(read_csv(d / "w.csv", ("x", "y"), argument="p").data, a)


@pytest.mark.parametrize("content, why", [
    ("a,b\n1,2\n3\n", "row 3 has 1 cells"),
    ("a,b\n1,x\n", "row 2, column 'b': 'x' is not a number"),
    ("a,b\n1,nan\n", "not a finite number"),
    ("a,b\n1,inf\n", "not a finite number"),
    ("a,b\n", "at least 1 data row"),
    ("", "is empty"),
    ("a,a\n1,2\n", "names a column twice"),
])
def test_malformed_csv_names_argument_row_and_column(tmp_path, content, why):
    (tmp_path / "t.csv").write_text(content)
    with pytest.raises(InputError, match="points") as exc:
        read_csv(tmp_path / "t.csv", argument="points")
    assert why in str(exc.value)


def test_binary_unreadable_and_missing_files(tmp_path):
    (tmp_path / "b.csv").write_bytes(bytes(range(256)))
    with pytest.raises(InputError, match="binary|UTF-8"):
        read_csv(tmp_path / "b.csv", argument="path")
    with pytest.raises(InputError, match="no such file"):
        read_csv(tmp_path / "none.csv", argument="path")
    with pytest.raises(InputError, match="directory"):
        read_csv(tmp_path, argument="path")


def test_streaming_reader_has_bounded_chunks_and_reports_late_errors(tmp_path):
    f = tmp_path / "big.csv"
    f.write_text("a\n" + "".join(f"{i}\n" for i in range(1000)) + "oops\n")
    chunks = []
    with pytest.raises(InputError, match="row 1002"):
        for c in iter_csv(f, argument="path", chunk_rows=128):
            chunks.append(c)
    assert max(len(c) for c in chunks) <= 128 and sum(map(len, chunks)) >= 896


# ----------------------------------------------------------------- the CLI's last line of defence
def _run(*args, **kw):
    return subprocess.run([sys.executable, "-m", "symgait.cli", *args], capture_output=True,
                          text=True, **kw)


def test_version_is_single_sourced():
    import symgait

    out = _run("--version")
    assert out.returncode == 0 and out.stdout.strip() == f"symgait {symgait.__version__}"


def test_library_parameter_names_become_flags(capsys):
    assert main(["coverage", "--seed", "nope"]) == 2
    err = capsys.readouterr().err
    assert "--seed = 'nope'" in err and err.count("\n") == 1


def test_unexpected_error_is_one_line_unless_traceback(monkeypatch, capsys):
    import symgait.cli as cli

    def boom(args):
        raise ZeroDivisionError("float division by zero")

    monkeypatch.setattr(cli, "cmd_errata", boom)
    assert main(["errata"]) == 1
    err = capsys.readouterr().err
    assert "internal error: ZeroDivisionError" in err and "Traceback" not in err
    assert main(["errata", "--traceback"]) == 1
    assert "Traceback" in capsys.readouterr().err


def test_closed_pipe_ends_quietly():
    code = ("import subprocess, sys; p = subprocess.Popen([sys.executable, '-m', 'symgait.cli', "
            "'coverage', '--json', '--model', 'standing'], stdout=subprocess.PIPE, "
            "stderr=subprocess.PIPE); p.stdout.readline(); p.stdout.close(); "
            "err = p.stderr.read().decode(); rc = p.wait(); print(rc, repr(err))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.split(" ", 1)
    assert out[0] in ("0", "141") and "Traceback" not in out[1]


def test_derive_without_checkout_needs_dir(monkeypatch, capsys):
    import symgait.cli as cli

    monkeypatch.setattr(cli, "source_checkout", lambda: None)
    assert main(["derive", "--check", "--model", "standing", "--quiet"]) == 2
    assert "--dir" in capsys.readouterr().err
