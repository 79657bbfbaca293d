"""Small file helpers: atomic writes and strict CSV reading.

Nothing is ever written half-way: text goes to a temporary file in the
target directory and is renamed over the destination only when complete.

Examples
--------
>>> import tempfile, pathlib
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> _ = (d / "s.csv").write_text("theta,thetadot\\n0.1,0.2\\n")
>>> read_csv_columns(d / "s.csv", ("theta", "thetadot"), argument="--states")
array([[0.1, 0.2]])
"""

from __future__ import annotations

import csv
import os
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from symgait.errors import InputError


def atomic_write_text(path: str | os.PathLike[str], text: str) -> Path:
    """Write ``text`` to ``path`` atomically (temporary file, then rename)."""
    return atomic_write_bytes(path, text.encode("utf-8"))


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (temporary file, then rename)."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, target)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return target


def read_csv_columns(
    path: str | os.PathLike[str],
    columns: Sequence[str],
    *,
    argument: str,
    optional: Sequence[str] = (),
) -> np.ndarray:
    """Read named numeric columns from a CSV file with a header row.

    Parameters
    ----------
    path : path-like
        CSV file; the first row names the columns.
    columns : sequence of str
        Required column names, returned in this order.
    argument : str
        The command-line argument the file came from (named in errors).
    optional : sequence of str
        Further columns returned after the required ones when present.

    Returns
    -------
    numpy.ndarray
        Array of shape ``(rows, len(columns) + present optional)``.

    Raises
    ------
    InputError
        If the file is missing, a column is absent, a row is ragged, or a
        cell is not a finite number (the row and column are named).
    """
    p = Path(path)
    if not p.is_file():
        raise InputError(argument, str(path), "must be an existing CSV file")
    try:
        with p.open(newline="") as fh:
            rows = list(csv.reader(fh))
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise InputError(argument, str(path), f"must be a readable CSV file ({exc})") from None
    rows = [r for r in rows if any(cell.strip() for cell in r)]
    if not rows:
        raise InputError(argument, str(path), "must have a header row naming the columns")
    header = [h.strip() for h in rows[0]]
    missing = [c for c in columns if c not in header]
    if missing:
        raise InputError(
            argument, str(path), f"must have columns {', '.join(columns)} (missing {missing})"
        )
    wanted = list(columns) + [c for c in optional if c in header]
    idx = [header.index(c) for c in wanted]
    data = np.empty((len(rows) - 1, len(wanted)))
    for i, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise InputError(
                argument, str(path), f"row {i} has {len(row)} cells, the header has {len(header)}"
            )
        for j, k in enumerate(idx):
            cell = row[k].strip()
            try:
                v = float(cell)
            except ValueError:
                raise InputError(
                    argument, str(path), f"row {i}, column {wanted[j]!r}: {cell!r} is not a number"
                ) from None
            if not np.isfinite(v):
                raise InputError(
                    argument, str(path), f"row {i}, column {wanted[j]!r}: {cell!r} is not finite"
                )
            data[i - 2, j] = v
    if data.shape[0] == 0:
        raise InputError(argument, str(path), "must have at least one data row")
    return data


def pyplot() -> Any:
    """``matplotlib.pyplot`` on the non-interactive Agg backend (imported on first use)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_figure(fig: Any, path: str | os.PathLike[str], *, tight: bool = True) -> Path:
    """Write ``fig`` as a PNG (110 dpi) atomically, close it, return the path.

    ``tight``: apply ``fig.tight_layout()`` first.
    """
    import io

    if tight:
        fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    pyplot().close(fig)
    return atomic_write_bytes(path, buf.getvalue())
