"""A continuous gait recording: reading (CSV, C3D), time-stamp checks, NaN gaps.

A recording is a time column (seconds, strictly increasing) and named signal
columns sampled at those times.  Missing samples (empty cells, ``nan``) are
*gaps*.  The treatment, stated here and reported in every JSON output:

* a gap of at most ``max_gap`` consecutive samples inside the recording is
  filled by linear interpolation between its two neighbours;
* a longer gap is an error naming the channel, the gap's length and where it
  is (the user trims the recording or fills it with a method fit for the data);
* missing samples at the start or end are trimmed (rows dropped until every
  requested channel has a value), also reported.

The time column itself may have no gaps, and repeated or decreasing stamps are
an error (row numbers named).  Sampling need not be uniform; where a uniform
grid is needed (the smoothing differentiator) :func:`uniform` resamples.

Examples
--------
>>> import numpy as np
>>> rec = Recording(np.arange(6) * 0.01, np.array([[0.0], [1.0], [np.nan], [3.0], [4.0], [5.0]]),
...                 ("a",), "file")
>>> filled = fill_gaps(rec, max_gap=2)
>>> filled.data[:, 0].tolist(), filled.gaps
([0.0, 1.0, 2.0, 3.0, 4.0, 5.0], [{'channel': 'a', 'start_time': 0.02, 'samples': 1}])
"""

from __future__ import annotations

import csv
import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from symgait.errors import InputError

#: Default longest gap (samples) filled by linear interpolation.
MAX_GAP = 10
#: Sampling is treated as uniform when every interval is within this fraction of the median.
UNIFORM_TOL = 0.01


def name_list(names: Sequence[str], most: int = 12) -> str:
    """``"a, b, c"``, shortened to the first ``most`` names and a count of the rest.

    Examples
    --------
    >>> name_list(["a", "b", "c"], most=2)
    'a, b, ... (1 more)'

    Parameters
    ----------
    names : sequence of str
        The names.
    most : int, optional
        How many to show (default 12).

    Returns
    -------
    str
        The names joined by ``", "``.
    """
    names = list(names)
    head = ", ".join(names[:most])
    return head if len(names) <= most else f"{head}, ... ({len(names) - most} more)"


@dataclass(frozen=True)
class Recording:
    """Samples of named channels at strictly increasing times.

    Attributes
    ----------
    time : numpy.ndarray, shape (n,)
        Time stamps in seconds.
    data : numpy.ndarray, shape (n, c)
        One column per channel (NaN marks a missing sample before :func:`fill_gaps`).
    names : tuple of str
        Channel names.
    argument : str
        The parameter the recording came from (named in errors).
    gaps : list of dict
        Gaps filled (``channel``, ``start_time``, ``samples``).
    trimmed : dict
        Rows dropped at the start and end for missing samples.
    text_columns : dict
        Columns with a non-numeric cell (name -> where), refused when used.

    Examples
    --------
    >>> import numpy as np
    >>> rec = Recording(np.array([0.0, 0.01, 0.02]), np.array([[1.0, 5], [2, 6], [3, 7]]),
    ...                 ("knee", "hip"))
    >>> rec.select(["hip"]).data[:, 0].tolist(), round(rec.rate)
    ([5.0, 6.0, 7.0], 100)
    """

    time: np.ndarray
    data: np.ndarray
    names: tuple[str, ...]
    argument: str = "file"
    gaps: list[dict] = field(default_factory=list)
    trimmed: dict = field(default_factory=lambda: {"start": 0, "end": 0})
    text_columns: dict = field(default_factory=dict)

    def column(self, name: str, argument: str = "channels") -> np.ndarray:
        """One channel by name (``InputError`` naming ``argument`` if it is absent).

        Parameters
        ----------
        name : str
            The channel.
        argument : str, optional
            Parameter named in errors (default ``"channels"``).

        Returns
        -------
        numpy.ndarray
            Shape ``(n,)``: a view of its samples.

        Examples
        --------
        >>> rec = Recording(np.array([0.0, 0.01]), np.array([[1.0, 5], [2, 6]]), ("knee", "hip"))
        >>> rec.column("hip").tolist()
        [5.0, 6.0]
        """
        if name not in self.names:
            raise InputError(argument, name, "must name a column of the recording "
                             f"({name_list(self.names)})")
        return self.data[:, self.names.index(name)]

    def select(self, names: Sequence[str], argument: str = "channels") -> Recording:
        """The recording restricted to ``names`` (in that order).

        Parameters
        ----------
        names : sequence of str
            Channels, in the order wanted.
        argument : str, optional
            Parameter named in errors (default ``"channels"``).

        Returns
        -------
        Recording
            A copy with those columns only.

        Raises
        ------
        InputError
            Naming ``argument``, if a name is absent or a non-numeric column.

        Examples
        --------
        >>> rec = Recording(np.array([0.0, 0.01]), np.array([[1.0, 5], [2, 6]]), ("knee", "hip"))
        >>> rec.select(["hip", "knee"]).names
        ('hip', 'knee')
        >>> rec.select(["ankle"])
        Traceback (most recent call last):
        ...
        symgait.errors.InputError: channels = 'ankle' is not allowed: names columns ['ankle'] ...
        """
        for n in names:
            if n in self.text_columns:
                raise InputError(argument, n, f"is not a numeric column: {self.text_columns[n]}")
        missing = [n for n in names if n not in self.names]
        if missing:
            raise InputError(argument, ",".join(names), f"names columns {missing} that the "
                             f"recording does not have ({name_list(self.names)})")
        idx = [self.names.index(n) for n in names]
        return replace(self, data=self.data[:, idx], names=tuple(names))

    @property
    def rate(self) -> float:
        """Median sampling rate (1/s)."""
        return float(1.0 / np.median(np.diff(self.time)))


def _cell(text: str) -> float:
    t = text.strip()
    if t == "" or t.lower() in ("nan", "na", "null"):
        return math.nan
    return float(t)


def read_csv_recording(path: str | Path, time: str, *, argument: str = "file") -> Recording:
    r"""Read a CSV recording with a header row; ``time`` names the time column.

    Empty cells and ``nan`` are missing samples (gaps) in signal columns; the
    time column must be complete and strictly increasing.  A column with a
    non-numeric cell (a label column, or a typo) is kept aside and refused,
    naming its first such row, only when it is used (:meth:`Recording.select`),
    so a typo is never read as a gap.

    Parameters
    ----------
    path : str or pathlib.Path
        The CSV file (UTF-8, optional BOM).
    time : str
        Name of the time column [s].
    argument : str, optional
        Parameter named in errors about the file (default ``"file"``).

    Returns
    -------
    Recording
        Gaps still NaN (see :func:`fill_gaps`).

    Raises
    ------
    InputError
        Naming ``argument`` (missing, unreadable, ragged file; infinite cell;
        bad time stamps) or ``time`` (absent or non-numeric time column).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "rec.csv"
    >>> _ = p.write_text("time,knee\n0,1\n0.01,\n0.02,3\n")
    >>> read_csv_recording(p, "time").data[:, 0].tolist()
    [1.0, nan, 3.0]
    """
    p = Path(path)
    if not p.is_file():
        raise InputError(argument, str(path), "must be an existing CSV file")
    try:
        with p.open(newline="", encoding="utf-8-sig") as fh:
            rows = [r for r in csv.reader(fh) if any(c.strip() for c in r)]
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise InputError(argument, str(path), f"must be a readable CSV text file ({exc})") from None
    if len(rows) < 2:
        raise InputError(argument, str(path), "must have a header row and data rows")
    header = [h.strip() for h in rows[0]]
    if time not in header:
        raise InputError("time", time, f"must name a column of {path} ({name_list(header)})")
    if len(set(header)) != len(header):
        raise InputError(argument, str(path), "has repeated column names in its header")
    data = np.empty((len(rows) - 1, len(header)))
    text: dict[str, str] = {}
    for i, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise InputError(argument, str(path),
                             f"row {i} has {len(row)} cells, the header has {len(header)}")
        for j, cell in enumerate(row):
            try:
                data[i - 2, j] = _cell(cell)
            except ValueError:
                data[i - 2, j] = math.nan
                text.setdefault(header[j], f"row {i} holds {cell.strip()!r}")
    jt = header.index(time)
    if time in text:
        raise InputError("time", time, f"must be a numeric column ({text[time]})")
    names = tuple(h for j, h in enumerate(header) if j != jt)
    rec = Recording(data[:, jt], np.delete(data, jt, axis=1), names, argument,
                    text_columns=text)
    check_time(rec.time, argument=argument, path=str(path))
    bad = ~np.isfinite(rec.data) & ~np.isnan(rec.data)
    if bad.any():
        r, c = np.argwhere(bad)[0]
        raise InputError(argument, str(path), f"row {r + 2}, column {names[c]!r} is infinite")
    return rec


def check_time(t: np.ndarray, *, argument: str = "file", path: str = "") -> None:
    """Time stamps must be finite and strictly increasing (the first offending row named).

    Parameters
    ----------
    t : numpy.ndarray
        The time column [s].
    argument : str, optional
        Parameter named in errors (default ``"file"``).
    path : str, optional
        What to call the recording in errors (default ``"the recording"``).

    Returns
    -------
    None

    Raises
    ------
    InputError
        Naming ``argument``, for fewer than two samples, a non-finite stamp or
        one not after its predecessor (rows counted with the header as row 1).

    Examples
    --------
    >>> check_time(np.array([0.0, 0.1, 0.1]))
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: file = 'the recording' is not allowed: time stamps must be ...
    """
    where = path or "the recording"
    if t.size < 2:
        raise InputError(argument, where, "must have at least two samples")
    nonfinite = np.flatnonzero(~np.isfinite(t))
    if nonfinite.size:
        raise InputError(argument, where, f"time stamp in row {nonfinite[0] + 2} is missing or "
                         "not finite (the time column may have no gaps)")
    d = np.diff(t)
    if np.any(d <= 0):
        i = int(np.flatnonzero(d <= 0)[0])
        kind = "repeated" if d[i] == 0 else "decreasing (unsorted)"
        raise InputError(argument, where, f"time stamps must be strictly increasing: row {i + 3} "
                         f"(t = {float(t[i + 1])!r}) is {kind} after row {i + 2} "
                         f"(t = {float(t[i])!r})")


def fill_gaps(rec: Recording, max_gap: int = MAX_GAP) -> Recording:
    """Trim missing samples at both ends, fill inner gaps of <= ``max_gap`` samples linearly.

    Parameters
    ----------
    rec : Recording
        Channels with NaN marking missing samples.
    max_gap : int
        Longest run of missing samples (per channel) filled by linear
        interpolation between its neighbours, 0 to 10**6.

    Returns
    -------
    Recording
        Gap-free, with ``gaps`` (what was filled) and ``trimmed`` (rows dropped
        at the start and end) recorded.

    Raises
    ------
    InputError
        Naming ``max_gap`` when a longer gap is found (channel, start time,
        length), or ``file`` when a channel has no values at all.

    Examples
    --------
    >>> import numpy as np
    >>> rec = Recording(np.arange(5) * 0.1, np.array([[np.nan], [1.0], [np.nan], [3.0], [4.0]]),
    ...                 ("a",))
    >>> out = fill_gaps(rec)
    >>> out.data[:, 0].tolist(), out.trimmed
    ([1.0, 2.0, 3.0, 4.0], {'start': 1, 'end': 0})
    >>> fill_gaps(rec, max_gap=0)
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: max_gap = 0 is not allowed: channel 'a' has a gap of 1 samples ...
    """
    from symgait.errors import require_int

    max_gap = require_int("max_gap", max_gap, 0, 10**6)
    ok_rows = np.all(np.isfinite(rec.data), axis=1)
    if not ok_rows.any():
        raise InputError(rec.argument, "recording", "has no row where every channel used "
                         f"({name_list(rec.names)}) has a value")
    first = int(np.argmax(ok_rows))
    last = int(len(ok_rows) - np.argmax(ok_rows[::-1]))
    t = rec.time[first:last]
    data = rec.data[first:last].copy()
    gaps = []
    for j, name in enumerate(rec.names):
        miss = np.isnan(data[:, j])
        if not miss.any():
            continue
        edges = np.diff(np.concatenate([[0], miss.astype(int), [0]]))
        starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
        for s, e in zip(starts, ends, strict=True):
            if e - s > max_gap:
                raise InputError("max_gap", max_gap, f"channel {name!r} has a gap of {e - s} "
                                 f"samples from t = {t[s]:.6g} s; gaps of at most max_gap "
                                 "samples are filled by linear interpolation (trim the "
                                 "recording or fill the gap first)")
            gaps.append({"channel": name, "start_time": float(t[s]), "samples": int(e - s)})
        good = ~miss
        data[miss, j] = np.interp(t[miss], t[good], data[good, j])
    return replace(rec, time=t, data=data, gaps=gaps,
                   trimmed={"start": first, "end": len(ok_rows) - last})


def uniform(rec: Recording) -> tuple[Recording, bool]:
    """The recording on a uniform grid (linear interpolation) if its sampling is not uniform.

    Uniform means every interval within :data:`UNIFORM_TOL` of the median
    interval.

    Parameters
    ----------
    rec : Recording
        A gap-free recording.

    Returns
    -------
    rec : Recording
        ``rec`` itself, or resampled at the median interval from its first time.
    resampled : bool
        Whether it was resampled.

    Examples
    --------
    >>> rec = Recording(np.array([0.0, 0.5, 1.5, 2.0]), np.arange(4.0)[:, None], ("a",))
    >>> u, resampled = uniform(rec)
    >>> resampled, u.time.tolist(), u.data[:, 0].tolist()
    (True, [0.0, 0.5, 1.0, 1.5, 2.0], [0.0, 1.0, 1.5, 2.0, 3.0])
    >>> gappy = Recording(np.array([0.0, 0.1, 0.3, 0.4]), np.zeros((4, 1)), ("a",))
    >>> float(uniform(gappy)[0].time[-1])                   # the last sample is kept
    0.4
    """
    d = np.diff(rec.time)
    h = float(np.median(d))
    if np.all(np.abs(d - h) <= UNIFORM_TOL * h):
        return rec, False
    n = int(math.floor((rec.time[-1] - rec.time[0]) / h + 1e-9)) + 1   # 0.3 / 0.1 = 2.9999...
    t = np.minimum(rec.time[0] + h * np.arange(n), rec.time[-1])
    data = np.column_stack([np.interp(t, rec.time, rec.data[:, j])
                            for j in range(rec.data.shape[1])])
    return replace(rec, time=t, data=data), True


def read_recording(path: str | Path, time: str = "time", *, argument: str = "file") -> Recording:
    """A recording from a CSV file, or a C3D file (by its ``.c3d`` suffix; needs ``ezc3d``).

    Parameters
    ----------
    path : path-like
        CSV with a header row, or C3D motion capture file.
    time : str
        Name of the time column (CSV).  C3D files have no time column: their
        time is the frame number over the point rate, and ``time`` is ignored.
    argument : str
        Parameter name used in errors.

    Returns
    -------
    Recording
        Channels with possible NaN gaps (see :func:`fill_gaps`).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (d / "r.csv").write_text("t,knee\\n0,1\\n0.01,\\n0.02,3\\n")
    >>> rec = read_recording(d / "r.csv", "t")
    >>> rec.names, rec.data[:, 0].tolist()
    (('knee',), [1.0, nan, 3.0])
    """
    if Path(path).suffix.lower() == ".c3d":
        from symgait.gait.c3d import read_c3d

        t, data, names = read_c3d(path, argument=argument)
        check_time(t, argument=argument, path=str(path))
        return Recording(t, data, names, argument)
    return read_csv_recording(path, time, argument=argument)
