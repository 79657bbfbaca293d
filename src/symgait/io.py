"""Files: the one CSV reader and the one output policy.

Reading
    :func:`read_csv` (a whole file as a :class:`Table`) and :func:`iter_csv`
    (fixed-size chunks of a big file) accept a UTF-8 text file with or
    without a byte-order mark, comma (or tab, semicolon, whitespace)
    separated, blank lines ignored.  Anything else -- a binary or unreadable
    file, a missing column, a ragged row, a cell that is not a finite number
    -- is an :class:`~symgait.errors.InputError` naming the argument, the row
    and the column.

Writing
    :func:`write_text`, :func:`write_bytes`, :func:`write_csv`,
    :func:`csv_writer`, :func:`save_figure` and :func:`output_directory`
    follow one policy: a regular file is replaced atomically (a temporary
    file in the same directory, renamed over it when complete), a symbolic
    link is written through to its target, an existing file keeps its
    permissions (a new one follows the umask), and nothing that is not a
    regular file -- a directory, a device, a FIFO, a socket -- is ever
    replaced.  A missing or read-only directory is an ``InputError``.
    Nothing is written half-way: an error or an interrupt leaves the old
    file as it was.

Examples
--------
>>> import tempfile, pathlib
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> _ = write_text(d / "s.csv", "\\ufefftheta,thetadot\\n0.1,0.2\\n\\n0.3,0.4\\n")
>>> t = read_csv(d / "s.csv", ("theta", "thetadot"), argument="states")
>>> t.data
array([[0.1, 0.2],
       [0.3, 0.4]])
>>> t["thetadot"]
array([0.2, 0.4])
"""

from __future__ import annotations

import contextlib
import csv
import io
import itertools
import os
import shutil
import stat
import tempfile
import threading
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

import numpy as np

from symgait.errors import InputError

__all__ = [
    "Table",
    "atomic_write_bytes",
    "atomic_write_text",
    "csv_text",
    "csv_writer",
    "iter_csv",
    "output_directory",
    "pyplot",
    "read_csv",
    "read_csv_columns",
    "save_figure",
    "text_writer",
    "write_bytes",
    "write_csv",
    "write_text",
]

#: Marker file that :func:`output_directory` leaves in a folder it wrote.
OWNER_MARKER = ".symgait-output"

_UMASK_LOCK = threading.Lock()


# --------------------------------------------------------------------------- reading
@dataclass(frozen=True)
class Table:
    """Numeric columns read from a CSV file.

    Attributes
    ----------
    names : tuple of str
        Column names (``"1"``, ``"2"``, ... for a file without a header).
    data : numpy.ndarray
        Float64 array of shape ``(rows, len(names))``, every entry finite.
    path : str
        The file read.

    Examples
    --------
    >>> t = Table(("a", "b"), np.array([[1.0, 2.0]]), "x.csv")
    >>> t["b"], t.n_rows
    (array([2.]), 1)
    """

    names: tuple[str, ...]
    data: np.ndarray
    path: str

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.data[:, self.names.index(name)]
        except ValueError:
            raise KeyError(name) from None

    @property
    def n_rows(self) -> int:
        """Number of data rows."""
        return int(self.data.shape[0])

    def columns(self, names: Sequence[str]) -> np.ndarray:
        """The named columns, in order, as a ``(rows, len(names))`` array.

        Parameters
        ----------
        names : sequence of str
            Column names.

        Returns
        -------
        numpy.ndarray
            The columns side by side.

        Examples
        --------
        >>> Table(("a", "b"), np.array([[1.0, 2.0]]), "x.csv").columns(["b", "a"])
        array([[2., 1.]])
        """
        return self.data[:, [self.names.index(n) for n in names]]


class _Source:
    """An opened CSV: its header decision, column indices and remaining lines."""

    def __init__(self, path: str | os.PathLike[str], columns: Sequence[str] | None, *,
                 argument: str, optional: Sequence[str], header: bool | str) -> None:
        self.path = str(path)
        self.argument = argument
        self.fh = _open_text(path, argument)
        try:
            self._setup(columns, optional, header)
        except BaseException:
            self.fh.close()
            raise

    def _setup(self, columns: Sequence[str] | None, optional: Sequence[str],
               header: bool | str) -> None:
        self.lineno = 0
        first = self._first_line()
        self.delimiter = _sniff_delimiter(first)
        cells = _split(first, self.delimiter)
        if header == "auto":
            has_header = not all(_is_number(c) for c in cells)
        else:
            has_header = bool(header)
        self.pending: list[str] = []
        if has_header:
            names = [c.strip() for c in cells]
            if len(set(names)) != len(names):
                dup = sorted({n for n in names if names.count(n) > 1})
                self.fail(f"header row names a column twice ({', '.join(dup)})")
            self.first_data_line = self.lineno + 1
        else:
            names = [str(j + 1) for j in range(len(cells))]
            self.pending = [first]
            self.first_data_line = self.lineno
        self.header_names = names
        self.width = len(names)
        if columns is None:
            wanted = list(names)
        else:
            missing = [c for c in columns if c not in names]
            if missing:
                self.fail(f"must have columns {', '.join(columns)} (missing "
                          f"{', '.join(missing)}; the header has {', '.join(names)})")
            wanted = list(columns) + [c for c in optional if c in names and c not in columns]
        self.names = tuple(wanted)
        self.idx = [names.index(c) for c in wanted]

    def fail(self, why: str) -> None:
        raise InputError(self.argument, self.path, why)

    def _first_line(self) -> str:
        for line in self._lines():
            if line.strip():
                return line
        self.fail("is empty (it must have a header row and data rows)")
        raise AssertionError  # pragma: no cover

    def _lines(self) -> Iterator[str]:
        try:
            for line in self.fh:
                self.lineno += 1
                if "\x00" in line:
                    self.fail("is not a text CSV file (it holds binary data)")
                yield line
        except UnicodeDecodeError:
            self.fail(f"is not UTF-8 text (line {self.lineno + 1} cannot be decoded)")
        except OSError as exc:
            self.fail(f"cannot be read ({exc.strerror or exc})")

    def chunks(self, chunk_rows: int) -> Iterator[np.ndarray]:
        """Parsed chunks of at most ``chunk_rows`` data rows."""
        lines = itertools.chain(self.pending, self._lines())
        start = self.first_data_line
        while True:
            raw = list(itertools.islice(lines, chunk_rows))
            if not raw:
                return
            yield self._parse(raw, start)
            start += len(raw)

    def _parse(self, raw: list[str], start: int) -> np.ndarray:
        body = [ln for ln in raw if ln.strip()]
        if not body:
            return np.empty((0, len(self.idx)))
        try:
            arr = np.loadtxt(body, delimiter=self.delimiter, ndmin=2, dtype=np.float64,
                             quotechar='"', comments=None)
            if arr.shape[1] != self.width:
                raise ValueError("width")
        except ValueError:
            self._locate_bad_cell(raw, start)
            raise AssertionError("unreachable") from None  # _locate raises
        arr = arr[:, self.idx]
        if not np.all(np.isfinite(arr)):
            r, j = (int(v) for v in np.argwhere(~np.isfinite(arr))[0])
            k = [k for k, ln in enumerate(raw) if ln.strip()][r]
            cell = _split(raw[k], self.delimiter)[self.idx[j]].strip()
            self.fail(f"row {start + k}, column {self.names[j]!r}: {cell[:40]!r} is not a "
                      "finite number")
        return arr

    def _locate_bad_cell(self, raw: list[str], start: int) -> None:
        for k, line in enumerate(raw):
            if not line.strip():
                continue
            cells = _split(line, self.delimiter)
            if len(cells) != self.width:
                self.fail(f"row {start + k} has {len(cells)} cells, the first row has "
                          f"{self.width}")
            for j, cell in enumerate(cells):
                if not _is_number(cell):
                    self.fail(f"row {start + k}, column {self.header_names[j]!r}: "
                              f"{cell.strip()[:40]!r} is not a number")
        self.fail(f"rows {start}-{start + len(raw) - 1} cannot be read as numbers")


def _open_text(path: str | os.PathLike[str], argument: str) -> IO[str]:
    p = Path(path)
    if p.is_dir():
        raise InputError(argument, str(path), "is a directory; it must be a CSV file")
    if not p.exists():
        raise InputError(argument, str(path), "must be an existing CSV file (no such file)")
    try:
        raw = open(p, "rb")  # noqa: SIM115 - closed by the caller
    except OSError as exc:
        raise InputError(argument, str(path), f"cannot be read ({exc.strerror or exc})") from None
    return io.TextIOWrapper(raw, encoding="utf-8-sig", newline="")


def _sniff_delimiter(line: str) -> str | None:
    for d in (",", "\t", ";"):
        if d in line:
            return d
    return None  # whitespace (or a single column)


def _split(line: str, delimiter: str | None) -> list[str]:
    line = line.rstrip("\r\n")
    if delimiter is None:
        return line.split()
    return next(csv.reader([line], delimiter=delimiter))


def _is_number(cell: str) -> bool:
    s = cell.strip().strip('"')
    if "_" in s:
        return False
    try:
        float(s)
    except ValueError:
        return False
    return True


def read_csv(
    path: str | os.PathLike[str],
    columns: Sequence[str] | None = None,
    *,
    argument: str,
    optional: Sequence[str] = (),
    header: bool | str = True,
    min_rows: int = 1,
) -> Table:
    """Read numeric columns of a CSV file.

    Parameters
    ----------
    path : path-like
        The file (UTF-8, with or without a byte-order mark).
    columns : sequence of str, optional
        Required columns, returned in this order (default: every column).
    argument : str
        The parameter the file came from (named in errors).
    optional : sequence of str
        Further columns returned after ``columns`` when present.
    header : bool or "auto"
        Whether the first non-blank row names the columns; ``"auto"``: it
        does when one of its cells is not a number.
    min_rows : int
        Fewest data rows accepted.

    Returns
    -------
    Table
        Column names and a float64 array of the values.

    Raises
    ------
    InputError
        A missing, binary or unreadable file; a missing column; a ragged row;
        a cell that is not a finite number (row and column are named); fewer
        than ``min_rows`` rows.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "x.csv"
    >>> _ = f.write_text("1.5\\n2.5\\n")
    >>> read_csv(f, argument="path", header="auto").data.ravel()
    array([1.5, 2.5])
    >>> _ = f.write_text("a,b\\n1,nan\\n")
    >>> read_csv(f, argument="path")
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: path = '...x.csv' is not allowed: row 2, column 'b': 'nan' is not ...
    """
    src = _Source(path, columns, argument=argument, optional=optional, header=header)
    with src.fh:
        parts = list(src.chunks(200_000))
    data = np.concatenate(parts) if parts else np.empty((0, len(src.names)))
    if data.shape[0] < min_rows:
        raise InputError(argument, str(path), f"must have at least {min_rows} data row"
                         f"{'s' if min_rows != 1 else ''} (it has {data.shape[0]})")
    return Table(src.names, data, str(path))


def iter_csv(
    path: str | os.PathLike[str],
    columns: Sequence[str] | None = None,
    *,
    argument: str,
    optional: Sequence[str] = (),
    header: bool | str = True,
    chunk_rows: int = 200_000,
) -> Iterator[np.ndarray]:
    """Read a big CSV file in chunks of at most ``chunk_rows`` rows.

    The same format and errors as :func:`read_csv`; memory stays bounded by
    the chunk size.  An error in a later chunk is raised when that chunk is
    reached, so a caller that writes output must do so through
    :func:`csv_writer` (which discards everything on an error).

    Parameters
    ----------
    path : path-like
        The file.
    columns : sequence of str, optional
        Required columns (default: every column).
    argument : str
        The parameter the file came from (named in errors).
    optional : sequence of str
        Further columns returned when present.
    header : bool or "auto"
        As for :func:`read_csv`.
    chunk_rows : int
        Rows per chunk.

    Yields
    ------
    numpy.ndarray
        Float64 arrays of shape ``(rows, columns)``.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "x.csv"
    >>> _ = f.write_text("a\\n" + "".join(f"{i}\\n" for i in range(5)))
    >>> [c.ravel().tolist() for c in iter_csv(f, argument="path", chunk_rows=2)]
    [[0.0, 1.0], [2.0, 3.0], [4.0]]
    """
    src = _Source(path, columns, argument=argument, optional=optional, header=header)
    with src.fh:
        for chunk in src.chunks(max(1, int(chunk_rows))):
            if chunk.shape[0]:
                yield chunk


def read_csv_columns(
    path: str | os.PathLike[str],
    columns: Sequence[str],
    *,
    argument: str,
    optional: Sequence[str] = (),
) -> np.ndarray:
    """The named columns of a CSV file with a header row (see :func:`read_csv`).

    Parameters
    ----------
    path : path-like
        The file.
    columns : sequence of str
        Required columns, in order.
    argument : str
        The parameter the file came from.
    optional : sequence of str
        Further columns returned when present.

    Returns
    -------
    numpy.ndarray
        Array of shape ``(rows, len(columns) + present optional)``.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "s.csv"
    >>> _ = f.write_text("theta,thetadot\\n0.1,0.2\\n")
    >>> read_csv_columns(f, ("theta", "thetadot"), argument="states")
    array([[0.1, 0.2]])
    """
    return read_csv(path, columns, argument=argument, optional=optional).data


# --------------------------------------------------------------------------- writing
def _target(path: str | os.PathLike[str], argument: str, make_parents: bool) -> Path:
    """Where a write to ``path`` lands (through symlinks), refusing what must not be replaced."""
    p = Path(path)
    if str(path) == "":
        raise InputError(argument, str(path), "must be a file path")
    if p.is_symlink():
        p = Path(os.path.realpath(p))
    if p.exists():
        st = os.stat(p)
        if stat.S_ISDIR(st.st_mode):
            raise InputError(argument, str(path), "is a directory; it must be a file path")
        if not stat.S_ISREG(st.st_mode):
            raise InputError(argument, str(path), "is not a regular file (a device, FIFO or "
                             "socket); symgait replaces only regular files")
    parent = p.parent
    if not parent.exists():
        if not make_parents:
            raise InputError(argument, str(path), f"is in a directory that does not exist "
                             f"({parent})")
        try:
            parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise InputError(argument, str(path), f"cannot be created ({exc.strerror or exc})") \
                from None
    elif not parent.is_dir():
        raise InputError(argument, str(path), f"is in {parent}, which is not a directory")
    return p


def _new_file_mode(existing: Path) -> int:
    try:
        return stat.S_IMODE(os.stat(existing).st_mode)
    except FileNotFoundError:
        with _UMASK_LOCK:
            mask = os.umask(0)
            os.umask(mask)
        return 0o666 & ~mask


@contextlib.contextmanager
def _atomic(path: str | os.PathLike[str], argument: str, make_parents: bool) -> Iterator[IO[bytes]]:
    target = _target(path, argument, make_parents)
    try:
        fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    except OSError as exc:
        raise InputError(argument, str(path), f"cannot be written ({exc.strerror or exc}: "
                         f"{target.parent})") from None
    try:
        with os.fdopen(fd, "wb") as fh:
            yield fh
        os.chmod(tmp, _new_file_mode(target))
        os.replace(tmp, target)
    except OSError as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise InputError(argument, str(path), f"cannot be written ({exc.strerror or exc})") \
            from None
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def write_bytes(path: str | os.PathLike[str], data: bytes, *, argument: str = "out",
                make_parents: bool = False) -> Path:
    """Write ``data`` to ``path`` under the output policy of this module.

    Parameters
    ----------
    path : path-like
        Destination (a new or regular file, or a symbolic link to one).
    data : bytes
        The content.
    argument : str
        The parameter the path came from (named in errors).
    make_parents : bool
        Create missing parent directories (otherwise a missing directory is
        an error).

    Returns
    -------
    pathlib.Path
        The file written (the symlink's target for a link).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> write_bytes(d / "a.bin", b"x").read_bytes()
    b'x'
    >>> write_bytes(d, b"x")
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: out = '...' is not allowed: is a directory; it must be a file path
    """
    with _atomic(path, argument, make_parents) as fh:
        fh.write(data)
    return _target(path, argument, False)


def write_text(path: str | os.PathLike[str], text: str, *, argument: str = "out",
               make_parents: bool = False) -> Path:
    """Write UTF-8 ``text`` to ``path`` (see :func:`write_bytes`).

    Parameters
    ----------
    path : path-like
        Destination.
    text : str
        The content.
    argument : str
        The parameter the path came from.
    make_parents : bool
        Create missing parent directories.

    Returns
    -------
    pathlib.Path
        The file written.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "a.txt"
    >>> write_text(f, "hi").read_text()
    'hi'
    """
    return write_bytes(path, text.encode("utf-8"), argument=argument, make_parents=make_parents)


def atomic_write_text(path: str | os.PathLike[str], text: str) -> Path:
    """Write ``text`` atomically, creating parent directories (for generated files).

    Parameters
    ----------
    path : path-like
        Destination.
    text : str
        The content.

    Returns
    -------
    pathlib.Path
        The file written.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "sub" / "a.txt"
    >>> atomic_write_text(f, "hi").read_text()
    'hi'
    """
    return write_text(path, text, argument="path", make_parents=True)


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> Path:
    """Write ``data`` atomically, creating parent directories (for generated files).

    Parameters
    ----------
    path : path-like
        Destination.
    data : bytes
        The content.

    Returns
    -------
    pathlib.Path
        The file written.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "a.bin"
    >>> atomic_write_bytes(f, b"1").read_bytes()
    b'1'
    """
    return write_bytes(path, data, argument="path", make_parents=True)


def _format_columns(columns: Sequence[Any], fmt: str | None, missing: str | None = None) -> str:
    """CSV rows (no header) of equally long columns; floats in shortest round-trip form.

    ``missing``: the text of a non-finite float (default: its repr, ``inf`` / ``nan``).
    """
    texts = []
    for col in columns:
        a = np.asarray(col)
        if a.dtype.kind == "f":
            cells = (map(float.__repr__, a.astype(np.float64).tolist()) if fmt is None
                     else map(fmt.__mod__, a.tolist()))
            bad = np.flatnonzero(~np.isfinite(a)) if missing is not None else ()
            if len(bad):
                cells = list(cells)
                for i in bad.tolist():
                    cells[i] = missing
            texts.append(cells)
        elif a.dtype.kind == "b":
            texts.append(map(str, a.tolist()))
        elif a.dtype.kind in "iu":
            texts.append(map(int.__repr__, a.tolist()))
        else:
            strs = a.astype(str)
            # quote only the cells that need it (no per-cell Python for plain names)
            need = np.flatnonzero(np.char.count(strs, ",") + np.char.count(strs, '"')
                                  + np.char.count(strs, "\n") + np.char.count(strs, "\r"))
            cells = strs.tolist()
            for i in need.tolist():
                cells[i] = _csv_cell(cells[i])
            texts.append(cells)
    n_rows = len(np.asarray(columns[0])) if len(columns) else 0
    return "\n".join(map(",".join, zip(*texts, strict=True))) + "\n" if n_rows else ""


def _csv_cell(s: str) -> str:
    if any(c in s for c in ',"\n\r'):
        return '"' + s.replace('"', '""') + '"'
    return s


def csv_text(names: Sequence[str], data: Any, *, fmt: str | None = None) -> str:
    """CSV text (header and rows) of a 2-D numeric array (vectorised, no per-row Python).

    For files written inside :func:`output_directory`; a single file should
    go through :func:`write_csv`.

    Parameters
    ----------
    names : sequence of str
        Header row.
    data : array_like
        Shape ``(rows, len(names))`` (a 1-D array is one column).
    fmt : str, optional
        ``%``-format for floats (default: shortest round-trip).

    Returns
    -------
    str
        The text, ending in a newline.

    Examples
    --------
    >>> csv_text(("a", "b"), [[1.0, 2.5]])
    'a,b\\n1.0,2.5\\n'
    """
    a = np.asarray(data)
    if a.ndim == 1:
        a = a[:, None]
    if a.ndim != 2 or a.shape[1] != len(names):
        raise ValueError(f"data of shape {a.shape} does not match {len(names)} names")
    head = ",".join(_csv_cell(n) for n in names) + "\n"
    return head + _format_columns([a[:, j] for j in range(a.shape[1])], fmt)


class CsvWriter:
    """Appends row chunks to a CSV being written by :func:`csv_writer`.

    Examples
    --------
    See :func:`csv_writer`.
    """

    def __init__(self, fh: IO[bytes], names: Sequence[str], fmt: str | None,
                 missing: str | None = None) -> None:
        self._fh = fh
        self.names = tuple(names)
        self._fmt = fmt
        self._missing = missing
        self.rows = 0
        fh.write((",".join(_csv_cell(n) for n in self.names) + "\n").encode())

    def write(self, columns: Sequence[Any]) -> None:
        """Append rows given column by column (one array per name, equal lengths).

        Parameters
        ----------
        columns : sequence of array_like
            One array per column.

        Returns
        -------
        None

        Examples
        --------
        See :func:`csv_writer`.
        """
        if len(columns) != len(self.names):
            raise ValueError(f"{len(columns)} columns given, the header has {len(self.names)}")
        n = {len(np.asarray(c)) for c in columns}
        if len(n) > 1:
            raise ValueError(f"columns of different lengths {sorted(n)}")
        self._fh.write(_format_columns(columns, self._fmt, self._missing).encode())
        self.rows += n.pop() if n else 0


@contextlib.contextmanager
def csv_writer(path: str | os.PathLike[str], names: Sequence[str], *, argument: str = "out",
               fmt: str | None = None, missing: str | None = None) -> Iterator[CsvWriter]:
    """Write a CSV in chunks; it appears at ``path`` only if the block completes.

    Parameters
    ----------
    path : path-like
        Destination (output policy of :func:`write_bytes`).
    names : sequence of str
        Header row.
    argument : str
        The parameter the path came from.
    fmt : str, optional
        ``%``-format for floats (default: shortest round-trip, like ``repr``).
    missing : str, optional
        Text of a non-finite float (default: its repr, ``inf``); e.g. ``""``.

    Yields
    ------
    CsvWriter
        Call ``.write(columns)`` per chunk.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "o.csv"
    >>> with csv_writer(f, ["x", "ok"]) as w:
    ...     w.write([np.array([0.1, 2.0]), np.array([True, False])])
    >>> print(f.read_text(), end="")
    x,ok
    0.1,True
    2.0,False
    """
    with _atomic(path, argument, False) as fh:
        buffered = io.BufferedWriter(_Unclosable(fh), buffer_size=1 << 20)
        writer = CsvWriter(buffered, names, fmt, missing)
        yield writer
        buffered.flush()


@contextlib.contextmanager
def text_writer(path: str | os.PathLike[str], *, argument: str = "out") -> Iterator[IO[str]]:
    """Write UTF-8 text in pieces; it appears at ``path`` only if the block completes.

    For output too big to build in memory (JSON of a long CSV input); the output policy of
    :func:`write_bytes`.

    Parameters
    ----------
    path : path-like
        Destination.
    argument : str
        The parameter the path came from.

    Yields
    ------
    io.TextIOBase
        Call ``.write(text)``.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "o.json"
    >>> with text_writer(f) as fh:
    ...     _ = fh.write("[1,")
    ...     _ = fh.write("2]")
    >>> f.read_text()
    '[1,2]'
    """
    with _atomic(path, argument, False) as fh:
        text = io.TextIOWrapper(io.BufferedWriter(_Unclosable(fh), buffer_size=1 << 20),
                                encoding="utf-8", newline="")
        yield text
        text.flush()


class _Unclosable(io.RawIOBase):
    def __init__(self, fh: IO[bytes]) -> None:
        self._fh = fh

    def writable(self) -> bool:
        return True

    def write(self, b: Any) -> int:
        return self._fh.write(b)


def write_csv(path: str | os.PathLike[str], names: Sequence[str], columns: Sequence[Any], *,
              argument: str = "out", fmt: str | None = None) -> Path:
    """Write columns as a CSV file with a header row (vectorised, atomic).

    Parameters
    ----------
    path : path-like
        Destination (output policy of :func:`write_bytes`).
    names : sequence of str
        Header row.
    columns : sequence of array_like
        One array per name (floats, ints, bools or strings), equal lengths.
    argument : str
        The parameter the path came from.
    fmt : str, optional
        ``%``-format for floats (default: shortest round-trip).

    Returns
    -------
    pathlib.Path
        The file written.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "o.csv"
    >>> print(write_csv(f, ["a", "b"], [[1.5], ["x,y"]]).read_text(), end="")
    a,b
    1.5,"x,y"
    """
    with csv_writer(path, names, argument=argument, fmt=fmt) as w:
        w.write(columns)
    return _target(path, argument, False)


# --------------------------------------------------------------------------- directories
@contextlib.contextmanager
def output_directory(path: str | os.PathLike[str], *, argument: str = "out") -> Iterator[Path]:
    """Build a directory in a temporary sibling; move it to ``path`` when complete.

    ``path`` may be new, empty, or a directory this function wrote before
    (it holds the marker file ``.symgait-output``); anything else -- a file,
    a symbolic link, a directory with other content -- is refused before any
    work starts.  On an error or an interrupt the temporary directory is
    removed and ``path`` is left as it was.

    Parameters
    ----------
    path : path-like
        The directory to produce.
    argument : str
        The parameter the path came from.

    Yields
    ------
    pathlib.Path
        The temporary directory to fill.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> root = pathlib.Path(tempfile.mkdtemp())
    >>> with output_directory(root / "rep") as tmp:
    ...     _ = (tmp / "a.txt").write_text("1")
    >>> sorted(p.name for p in (root / "rep").iterdir())
    ['.symgait-output', 'a.txt']
    >>> _ = (root / "f").write_text("mine")
    >>> with output_directory(root / "f") as tmp:
    ...     pass
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: out = '...f' is not allowed: is a file; it must be a directory ...
    """
    out = Path(path)
    check_output_directory(out, argument=argument)
    try:
        tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".tmp", dir=out.parent))
    except OSError as exc:
        raise InputError(argument, str(path), f"cannot be written ({exc.strerror or exc}: "
                         f"{out.parent})") from None
    try:
        os.chmod(tmp, 0o777 & ~_umask())
        (tmp / OWNER_MARKER).write_text("written by symgait; the folder is replaced as a whole\n")
        yield tmp
        if out.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".old", dir=out.parent))
            os.rmdir(old)
            out.rename(old)
            tmp.rename(out)
            shutil.rmtree(old, ignore_errors=True)
        else:
            tmp.rename(out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def check_output_directory(path: str | os.PathLike[str], *, argument: str = "out") -> Path:
    """Refuse ``path`` as an output directory unless it is new, empty, or ours.

    Parameters
    ----------
    path : path-like
        The directory.
    argument : str
        The parameter the path came from.

    Returns
    -------
    pathlib.Path
        ``path``.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> check_output_directory(pathlib.Path(tempfile.mkdtemp()) / "new").name
    'new'
    """
    out = Path(path)
    if str(path) == "":
        raise InputError(argument, str(path), "must be a directory path")
    if out.is_symlink():
        raise InputError(argument, str(path), "is a symbolic link; give the directory itself")
    if out.exists():
        if not out.is_dir():
            raise InputError(argument, str(path), "is a file; it must be a directory (new, "
                             "empty, or written by symgait before)")
        if any(out.iterdir()) and not (out / OWNER_MARKER).exists():
            raise InputError(argument, str(path), "is a directory symgait did not write; give "
                             "a new or empty directory")
    parent = out.parent
    if not parent.is_dir():
        raise InputError(argument, str(path), f"is in a directory that does not exist "
                         f"({parent})")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise InputError(argument, str(path), f"cannot be written (permission denied: {parent})")
    return out


def _umask() -> int:
    with _UMASK_LOCK:
        mask = os.umask(0)
        os.umask(mask)
    return mask


# --------------------------------------------------------------------------- figures
def pyplot() -> Any:
    """``matplotlib.pyplot`` on the non-interactive Agg backend (imported on first use).

    Returns
    -------
    module
        ``matplotlib.pyplot``.

    Examples
    --------
    >>> pyplot().get_backend().lower()
    'agg'
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_figure(fig: Any, path: str | os.PathLike[str], *, tight: bool = True,
                argument: str = "out", make_parents: bool = True, dpi: int = 110) -> Path:
    """Write ``fig`` as a PNG under the output policy, close it, return the path.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    path : path-like
        Destination.
    tight : bool
        Apply ``fig.tight_layout()`` first.
    argument : str
        The parameter the path came from.
    make_parents : bool
        Create missing parent directories (``False`` for a user's ``--out``).
    dpi : int
        Resolution (default 110).

    Returns
    -------
    pathlib.Path
        The file written.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> fig = pyplot().figure()
    >>> save_figure(fig, pathlib.Path(tempfile.mkdtemp()) / "f.png").suffix
    '.png'
    """
    _target(path, argument, make_parents)  # refuse before rendering
    if tight:
        fig.tight_layout()
    buf = io.BytesIO()
    try:
        fig.savefig(buf, format="png", dpi=dpi)
    finally:
        pyplot().close(fig)
    return write_bytes(path, buf.getvalue(), argument=argument, make_parents=make_parents)
