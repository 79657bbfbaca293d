"""From a recording to phase states: the steps ``symgait gait strides`` and ``floquet`` share.

Examples
--------
>>> import numpy as np
>>> from symgait.gait.recording import Recording
>>> t = np.arange(0, 8, 0.01)
>>> rec = Recording(t, np.column_stack([np.cos(2 * np.pi * t), np.sin(2 * np.pi * t)]),
...                 ("knee", "hip"))
>>> sd = prepare(rec, detect="knee", phases="0:100:50")
>>> sd.states.states.shape, sd.states.names
((3, 6, 1), ('hip',))
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from symgait.errors import InputError
from symgait.gait.strides import DEFAULT_PHASES, POLYORDER, PhaseStates, Strides
from symgait.io import csv_text
from symgait.results import Result


@dataclass(frozen=True)
class StrideData(Result):
    """Phase states of a recording and how they were obtained.

    Attributes
    ----------
    states : PhaseStates
        States at each phase of each stride.
    strides : Strides
        The strides kept.
    events_source : str
        ``"file"`` or ``"detected"``.
    detect : str or None
        Detection signal (``-name``: minima).
    gaps : list of dict
        Gaps filled by linear interpolation.
    trimmed : dict
        Samples trimmed at the ends for missing values.
    max_gap : int
        Longest gap filled (samples).

    Examples
    --------
    >>> import numpy as np
    >>> from symgait.gait.recording import Recording
    >>> t = np.arange(0, 6, 0.01)
    >>> rec = Recording(t, np.column_stack([np.cos(2 * np.pi * t), t]), ("knee", "x"))
    >>> sd = prepare(rec, detect="knee", phases="0,50")
    >>> sd.events_source, sd.strides.n, sorted(sd.stride_files())
    ('detected', 4, ['phase_000.csv', 'phase_050.csv', 'strides.csv'])
    """

    states: PhaseStates
    strides: Strides
    events_source: str
    detect: str | None
    gaps: list
    trimmed: dict
    max_gap: int

    def as_dict(self) -> dict:
        """The JSON of ``symgait gait strides``."""
        st, ps = self.strides, self.states
        return {
            "n_strides": st.n, "dimension": len(ps.names), "state": list(ps.names),
            "phases": ps.phases.tolist(),
            "events": {"source": self.events_source, "detect": self.detect,
                       "n": int(len(st.events))},
            "strides": {"start": st.start.tolist(), "duration_mean": float(st.durations.mean()),
                        "duration_sd": float(st.durations.std(ddof=1)) if st.n > 1 else 0.0,
                        "dropped": st.dropped, "irregular": st.irregular},
            "gaps": {"max_gap": self.max_gap, "filled": self.gaps, "trimmed": self.trimmed,
                     "treatment": "linear interpolation of gaps up to max_gap samples; "
                                  "missing samples at the ends trimmed"},
            "derivatives": None if ps.window is None else {
                "method": "Savitzky-Golay (scipy.signal.savgol_filter, deriv=1)",
                "window_s": ps.window, "polyorder": ps.polyorder,
                "resampled_to_uniform": ps.resampled},
        }

    def stride_files(self) -> dict[str, str]:
        """``{file name: CSV text}``: a stride CSV per phase (input of ``floquet estimate``)."""
        ps = self.states
        out = {}
        for p, X in zip(ps.phases, ps.states, strict=True):
            out[phase_file(p)] = csv_text(ps.names, X)
        st = self.strides
        out["strides.csv"] = csv_text(("start", "end", "duration"),
                                      np.column_stack([st.start, st.end, st.durations]))
        return out


def phase_file(p: float) -> str:
    """``phase_050.csv`` (``phase_012.5.csv`` for fractional phases).

    Parameters
    ----------
    p : float
        Phase in percent of the stride.

    Returns
    -------
    str
        The stride-CSV file name of that phase.

    Examples
    --------
    >>> phase_file(50), phase_file(12.5)
    ('phase_050.csv', 'phase_012.5.csv')
    """
    return f"phase_{p:03.0f}.csv" if float(p).is_integer() else f"phase_{p:05.1f}.csv"


def split_columns(text: str | Sequence[str] | None, argument: str) -> list[str] | None:
    """``"a,b"`` -> ``["a", "b"]`` (``None`` stays ``None``).

    Parameters
    ----------
    text : str or sequence of str or None
        Comma-separated column names, or the names.
    argument : str
        Parameter named in errors.

    Returns
    -------
    list of str or None
        The names, stripped, empty ones dropped.

    Raises
    ------
    InputError
        Naming ``argument``, if no name is left or a name repeats.

    Examples
    --------
    >>> split_columns(" knee, hip ,", "channels")
    ['knee', 'hip']
    """
    if text is None:
        return None
    names = [c.strip() for c in (text.split(",") if isinstance(text, str) else text)]
    names = [c for c in names if c]
    if not names:
        raise InputError(argument, text, "must name at least one column")
    if len(set(names)) != len(names):
        raise InputError(argument, text, "names a column twice")
    return names


def detection_column(rec, detect: str) -> str:
    """The column ``detect`` names (``"-name"``: detect minima on ``name``), checked.

    Parameters
    ----------
    rec : Recording
        The recording.
    detect : str
        A column name, with a leading ``-`` to detect minima.

    Returns
    -------
    str
        The column name (without the ``-``).

    Raises
    ------
    InputError
        Naming ``detect``, if the column is absent or not numeric.

    Examples
    --------
    >>> from symgait.gait.recording import Recording
    >>> rec = Recording(np.arange(3.0), np.zeros((3, 1)), ("knee",))
    >>> detection_column(rec, "-knee")
    'knee'
    """
    from symgait.gait.recording import name_list

    name = detect[1:] if detect.startswith("-") else detect
    if name not in rec.names:
        raise InputError("detect", detect, "must name a column of the recording "
                         f"({name_list(rec.names)}); a leading '-' detects minima")
    if name in rec.text_columns:
        raise InputError("detect", detect, f"is not a numeric column: {rec.text_columns[name]}")
    return name


def heel_strike_strides(rec, events: np.ndarray | None, detect: str | None,
                        min_stride: float | None) -> Strides:
    """Strides between the given heel strikes, or between those detected on ``detect``.

    Parameters
    ----------
    rec : Recording
        The recording (gap-free).
    events : numpy.ndarray or None
        Heel-strike times [s] inside the recording; used when given.
    detect : str or None
        Column to detect heel strikes on (``"-name"``: minima), used when
        ``events`` is None (see :func:`symgait.gait.events.detect_heel_strikes`).
    min_stride : float or None
        Shortest stride for detection [s] (default from the autocorrelation period).

    Returns
    -------
    Strides
        The longest regular run of strides (:func:`symgait.gait.strides.cut_strides`).

    Raises
    ------
    InputError
        Naming ``events`` (given events) or ``detect`` (detected ones) when the
        heel strikes are invalid or give too few regular strides.

    Examples
    --------
    >>> from symgait.gait.recording import Recording
    >>> t = np.arange(0.0, 10.001, 0.01)
    >>> rec = Recording(t, np.sin(2 * np.pi * t)[:, None], ("knee",))
    >>> s = heel_strike_strides(rec, np.arange(0.5, 9.6, 1.0), None, None)
    >>> len(s.start), s.dropped
    (9, 0)
    """
    from symgait.gait.events import check_events, detect_heel_strikes
    from symgait.gait.recording import uniform
    from symgait.gait.strides import cut_strides

    if events is not None:
        return cut_strides(check_events(events, rec.time))
    u, _ = uniform(rec.select([detection_column(rec, detect)], argument="detect"))
    x = u.data[:, 0] * (-1.0 if detect.startswith("-") else 1.0)
    try:
        return cut_strides(detect_heel_strikes(u.time, x, min_stride))
    except InputError as exc:            # too few regular strides: name what gave the strikes
        raise (exc.renamed(lambda _: "detect") if exc.argument == "events" else exc) from None


def prepare(rec, *, events: np.ndarray | None = None, detect: str | None = None,
            min_stride: float | None = None, channels: str | Sequence[str] | None = None,
            derivatives: bool = False, phases: str | Sequence[float] = DEFAULT_PHASES,
            window: float | None = None, polyorder: int = POLYORDER,
            max_gap: int | None = None) -> StrideData:
    """Fill gaps, find heel strikes, cut strides, read the states at the phases.

    Parameters
    ----------
    rec : Recording
        The recording (:func:`symgait.gait.recording.read_recording`).
    events : array_like, optional
        Heel-strike times (s) of the leg analysed.
    detect : str, optional
        Column to detect heel strikes on (its peaks; ``"-name"``: its minima).
        Exactly one of ``events`` and ``detect``.
    min_stride : float, optional
        Shortest stride for detection (s).
    channels : str or list of str, optional
        State channels (default: every column but the detection signal).
    derivatives : bool
        Append Savitzky-Golay derivatives.
    phases : str or sequence of float
        Phases in percent (``"0:100:10"``).
    window, polyorder : optional
        Savitzky-Golay settings (see :mod:`symgait.gait.strides`).
    max_gap : int, optional
        Longest gap filled by interpolation (samples; default 10).

    Returns
    -------
    StrideData

    Examples
    --------
    >>> import numpy as np
    >>> from symgait.gait.recording import Recording
    >>> t = np.arange(0, 5.5, 0.01)
    >>> x = np.sin(2 * np.pi * t)
    >>> x[200:203] = np.nan                                  # a 3-sample gap: filled
    >>> rec = Recording(t, np.column_stack([x, np.cos(2 * np.pi * t)]), ("knee", "hip"))
    >>> sd = prepare(rec, events=np.arange(0.1, 5.2, 1.0), channels="knee,hip", phases="25")
    >>> sd.strides.n, sd.gaps, np.round(sd.states.states[0, 0], 3)
    (5, [{'channel': 'knee', 'start_time': 2.0, 'samples': 3}], array([ 0.809, -0.588]))
    """
    from symgait.gait.recording import MAX_GAP, fill_gaps
    from symgait.gait.strides import phase_states

    if (events is None) == (detect is None):
        raise InputError("events", events if events is not None else "-",
                         "give exactly one of events (a file of heel strikes) and detect "
                         "(a column to detect them on)")
    max_gap = MAX_GAP if max_gap is None else max_gap
    sig_name = None if detect is None else detection_column(rec, detect)
    chans = split_columns(channels, "channels")
    if chans is None:
        chans = [n for n in rec.names if n != sig_name and n not in rec.text_columns]
        if not chans:
            raise InputError("channels", "-", "the recording has no channel besides the "
                             "detection signal")
    used = rec.select(chans + ([sig_name] if sig_name and sig_name not in chans else []),
                      argument="channels")
    filled = fill_gaps(used, max_gap)
    strides = heel_strike_strides(filled, events, detect, min_stride)
    source = "file" if events is not None else "detected"
    ps = phase_states(filled.select(chans), strides, phases, derivatives=derivatives,
                      window=window, polyorder=polyorder)
    return StrideData(ps, strides, source, detect, filled.gaps, filled.trimmed, int(max_gap))
