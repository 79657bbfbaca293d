"""Read one numeric column of a CSV file as a time series (header row optional).

Refuses, with an :class:`~symgait.errors.InputError` naming ``argument``, a
missing, unreadable or binary file, an unknown column, a non-numeric cell
(its row and column named) and NaN/inf samples.  UTF-8 with or without a
byte-order mark, CRLF and blank lines are accepted.  Parsing is vectorised
(:func:`numpy.loadtxt`), so 10^6 rows take about a second.

Examples
--------
>>> import tempfile, pathlib
>>> p = pathlib.Path(tempfile.mkdtemp()) / "s.csv"
>>> _ = p.write_text("t,x\\n0,1.5\\n1,2.5\\n")
>>> read_series(p, "x").tolist()
[1.5, 2.5]
"""

from __future__ import annotations

import io
import os
import re
from pathlib import Path

import numpy as np

from symgait.errors import InputError


def read_series(path: str | os.PathLike, column: str | None = None, *,
                argument: str = "file", column_argument: str = "column") -> np.ndarray:
    """One column (by header name, or a 1-based index; default the first) as float64.

    Parameters
    ----------
    path : path-like
    column : str, optional
        Header name, or the column number (1-based) as text.
    argument, column_argument : str
        Names used in errors for the file and the column.

    Returns
    -------
    ndarray
    """
    p = Path(path)
    if not p.exists():
        raise InputError(argument, str(path), "must be an existing CSV file")
    if p.is_dir():
        raise InputError(argument, str(path), "must be a CSV file, not a directory")
    try:
        raw = p.read_bytes()
    except OSError as exc:
        raise InputError(argument, str(path), f"must be readable ({exc.strerror})") from None
    if b"\x00" in raw[:65536]:
        raise InputError(argument, str(path), "must be a text CSV file (it is binary)")
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise InputError(argument, str(path), "must be a UTF-8 text CSV file") from None
    lines = text.splitlines()
    first = next((i for i, ln in enumerate(lines) if ln.strip()), None)
    if first is None:
        raise InputError(argument, str(path), "must contain samples (the file is empty)")
    cells = [c.strip() for c in lines[first].split(",")]
    header = not all(_is_number(c) for c in cells)
    ncol = len(cells)
    col = 0
    if column is not None:
        if header and column in cells:
            col = cells.index(column)
        elif str(column).isdigit() and 1 <= int(column) <= ncol:
            col = int(column) - 1
        else:
            allowed = ("one of " + ", ".join(cells)) if header else f"a column number 1-{ncol}"
            raise InputError(column_argument, column, f"must be {allowed}")
    body = "\n".join(lines[first + 1:] if header else lines[first:])
    try:
        x = np.loadtxt(io.StringIO(body), delimiter=",", usecols=col, ndmin=1, dtype=float,
                       comments=None)
    except ValueError as exc:
        msg = str(exc)
        m = re.search(r"at row (\d+), column (\d+)", msg)
        if m:
            row = int(m.group(1)) + first + (2 if header else 1)
            what = re.search(r"could not convert string '([^']*)'", msg)
            cell = f"{what.group(1)!r} " if what else ""
            msg = f"row {row}, column {col + 1}: {cell}is not a number"
        raise InputError(argument, str(path), f"must hold numbers ({msg})") from None
    if x.size == 0:
        raise InputError(argument, str(path), "must contain samples (no data rows)")
    bad = np.flatnonzero(~np.isfinite(x))
    if bad.size:
        raise InputError(argument, str(path), f"sample {int(bad[0]) + 1} of column {col + 1} is "
                         f"{x[bad[0]]}: every sample must be finite")
    return x


def _is_number(s: str) -> bool:
    try:
        float(s)
        return True
    except ValueError:
        return False
