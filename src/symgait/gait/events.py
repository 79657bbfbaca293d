"""Heel strikes: read from an events file, or detected on a signal.

**Events file**: a CSV with a column ``time`` (seconds), one row per heel
strike of the leg analysed, strictly increasing, inside the recording.

**Detection rule** (:func:`detect_heel_strikes`), for a signal that peaks
once per stride at heel strike (a leg's inter-leg or hip angle, the heel's
forward position relative to the pelvis (Zeni et al. 2008), a shank gyroscope;
a leading ``-`` on the column name detects minima instead):

1. the stride period ``P`` is the lag of the highest local maximum of the
   signal's autocorrelation (mean removed, biased estimator) between 3 samples
   and a third of the recording, unless ``min_stride`` is given;
2. peaks are local maxima at least ``min_stride`` apart (default ``0.6 P``)
   whose prominence is at least a quarter of the signal's 5-95% range
   (``scipy.signal.find_peaks``);
3. each peak time is refined to sub-sample accuracy by the parabola through
   the peak sample and its two neighbours.

Checked on synthetic recordings with known heel strikes (``gait.events.*``).

Examples
--------
>>> import numpy as np
>>> t = np.arange(0, 10, 0.01)
>>> hs = detect_heel_strikes(t, np.cos(2 * np.pi * t / 1.1))
>>> np.round(np.diff(hs), 3)[:3]
array([1.1, 1.1, 1.1])
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from symgait.errors import InputError

#: Fewest strides any gait analysis accepts (4 heel strikes).
MIN_STRIDES = 3


def read_events(path: str | Path, *, argument: str = "events") -> np.ndarray:
    """Heel-strike times from a CSV file with a column ``time`` (sorted, distinct).

    Parameters
    ----------
    path : path-like
        CSV with a header row and a column ``time`` (seconds), one row per heel
        strike of the leg analysed; other columns are ignored.
    argument : str
        Parameter name used in errors.

    Returns
    -------
    numpy.ndarray
        Heel-strike times (s), strictly increasing.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (d / "e.csv").write_text("time\\n0.5\\n0.2\\n")
    >>> read_events(d / "e.csv")
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: events = '...e.csv' is not allowed: heel-strike times must be \
strictly increasing: row 3 (t = 0.2) is decreasing (unsorted) after row 2 (t = 0.5)
    """
    from symgait.io import read_csv_columns

    t = read_csv_columns(path, ("time",), argument=argument)[:, 0]
    d = np.diff(t)
    if np.any(d <= 0):
        i = int(np.flatnonzero(d <= 0)[0])
        kind = "repeated" if d[i] == 0 else "decreasing (unsorted)"
        raise InputError(argument, str(path), "heel-strike times must be strictly increasing: "
                         f"row {i + 3} (t = {float(t[i + 1])!r}) is {kind} after row {i + 2} "
                         f"(t = {float(t[i])!r})")
    return t


def check_events(events: np.ndarray, time: np.ndarray, *, argument: str = "events") -> np.ndarray:
    """Events must lie inside ``[time[0], time[-1]]`` and be strictly increasing.

    Parameters
    ----------
    events : array_like
        Heel-strike times [s] (flattened).
    time : numpy.ndarray
        The recording's increasing time column [s].
    argument : str, optional
        Parameter named in errors (default ``"events"``).

    Returns
    -------
    numpy.ndarray
        The events, 1-D float.

    Raises
    ------
    InputError
        Naming ``argument``, if an event is not finite, not increasing or
        outside the recording.

    Examples
    --------
    >>> check_events([0.5, 1.5], np.arange(0.0, 2.0, 0.01)).tolist()
    [0.5, 1.5]
    >>> check_events([2.5], np.arange(0.0, 2.0, 0.01))
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: events = '2.5 s' is not allowed: 1 heel strike(s) lie outside ...
    """
    ev = np.asarray(events, dtype=float).ravel()
    if not np.all(np.isfinite(ev)):
        raise InputError(argument, "events", "heel-strike times must be finite")
    if np.any(np.diff(ev) <= 0):
        raise InputError(argument, "events", "heel-strike times must be strictly increasing")
    out = (ev < time[0]) | (ev > time[-1])
    if out.any():
        bad = ev[out]
        raise InputError(argument, f"{bad[0]:.6g} s", f"{out.sum()} heel strike(s) lie outside "
                         f"the recording [{time[0]:.6g}, {time[-1]:.6g}] s")
    return ev


def stride_period(t: np.ndarray, x: np.ndarray) -> float:
    """The lag of the highest autocorrelation maximum (3 samples to a third of the record).

    Parameters
    ----------
    t : numpy.ndarray
        Sample times [s], about uniform (the median step is used).
    x : numpy.ndarray
        The signal, same length.

    Returns
    -------
    float
        The period [s].

    Raises
    ------
    InputError
        Naming ``detect``, if the signal is constant, too short or shows no
        autocorrelation peak.

    Examples
    --------
    >>> t = np.arange(0.0, 20.0, 0.01)
    >>> round(stride_period(t, np.sin(2 * np.pi * t / 1.1)), 2)
    1.1
    """
    from scipy.signal import find_peaks

    h = float(np.median(np.diff(t)))
    z = x - x.mean()
    n = len(z)
    f = np.fft.rfft(z, 2 * n)
    ac = np.fft.irfft(f * np.conj(f))[: n // 3]
    if ac[0] <= 0 or len(ac) < 5:
        raise InputError("detect", "signal", "is constant or too short to find a stride period")
    peaks, _ = find_peaks(ac[3:])
    if peaks.size == 0:
        raise InputError("detect", "signal", "shows no periodicity (no autocorrelation peak "
                         "within a third of the recording); give --min-stride or events")
    lag = int(peaks[np.argmax(ac[3:][peaks])]) + 3
    return lag * h


def detect_heel_strikes(t: np.ndarray, x: np.ndarray,
                        min_stride: float | None = None) -> np.ndarray:
    """Heel-strike times detected as the once-per-stride peaks of a signal (see the rule above).

    Parameters
    ----------
    t : array_like, shape (n,)
        Uniformly sampled, strictly increasing times (s).
    x : array_like, shape (n,)
        The signal (negate it to detect minima).
    min_stride : float, optional
        Shortest stride (s); default ``0.6`` times the autocorrelation period.

    Returns
    -------
    numpy.ndarray
        Heel-strike times (s), increasing.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0, 6, 0.01)
    >>> detect_heel_strikes(t, np.sin(2 * np.pi * t), min_stride=0.5).round(4)
    array([0.25, 1.25, 2.25, 3.25, 4.25, 5.25])
    """
    from scipy.signal import find_peaks

    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    h = float(np.median(np.diff(t)))
    if min_stride is None:
        min_stride = 0.6 * stride_period(t, x)
    elif not (np.isfinite(min_stride) and min_stride > 0):
        raise InputError("min_stride", min_stride, "must be a positive number of seconds")
    dist = max(1, int(np.floor(min_stride / h)))
    if dist >= len(x) // 2:
        raise InputError("min_stride", min_stride, f"must be shorter than half the recording "
                         f"({(t[-1] - t[0]) / 2:.6g} s)")
    q5, q95 = np.quantile(x, [0.05, 0.95])
    idx, _ = find_peaks(x, distance=dist, prominence=0.25 * (q95 - q5))
    idx = idx[(idx > 0) & (idx < len(x) - 1)]
    y0, y1, y2 = x[idx - 1], x[idx], x[idx + 1]
    den = y0 - 2 * y1 + y2
    with np.errstate(divide="ignore", invalid="ignore"):
        off = np.where(den < 0, 0.5 * (y0 - y2) / den, 0.0)
    return t[idx] + np.clip(off, -0.5, 0.5) * h
