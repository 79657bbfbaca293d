"""Strides cut at heel strikes, time-normalised, and the state vectors at each phase.

Stride ``k`` runs from heel strike ``t_k`` to ``t_{k+1}``; phase ``p`` (percent)
is the time ``t_k + (p / 100)(t_{k+1} - t_k)``, where every channel is read by
**cubic (4-point Lagrange) interpolation through samples of that stride only**
(:func:`interpolate_in_strides`): the stencil is the four samples around the
time, moved inwards near the stride's ends (extrapolating over less than one
sample at phases 0 and 100), so a signal that jumps or kinks at heel strike (a
relabelled leg, an impact) is never read across the strike.
For a continuous signal phase 100 of stride ``k`` is phase 0 of stride ``k + 1``
to interpolation accuracy.  Linear interpolation at 100 Hz errs by
``h^2 |x''| / 8`` (up to 6e-4 rad/s for the compass walker's swing-leg
velocity, 0.7 of its stride-to-stride SD at small noise), an error that acts
like measurement noise and biases the multipliers towards zero; the cubic's is
``O(h^4)`` (about 1e-4 of that SD).

Strides that are irregular (duration outside ``stride_range`` times the median,
0.6-1.5 by default: a missed or a doubled heel strike, a pause or a turn) are
dropped, and the **longest run of consecutive regular strides** is kept,
because the Floquet estimators pair each stride with the next one; what was
dropped is reported.

**Derivatives** (optional) are those of a Savitzky-Golay smoothing
differentiator (``scipy.signal.savgol_filter``, ``deriv=1``): a local
least-squares polynomial of degree ``polyorder`` (default 3) over a window of
``window`` seconds (default 8% of the median stride, at least
``polyorder + 2`` samples, rounded to an odd number of samples), evaluated on
the uniformly sampled recording (resampled by linear interpolation first if the
sampling is not uniform), then read at the phases like the channels.

Examples
--------
>>> import numpy as np
>>> from symgait.gait.recording import Recording
>>> t = np.arange(0, 5.001, 0.01)
>>> rec = Recording(t, np.column_stack([np.sin(2 * np.pi * t)]), ("x",))
>>> st = cut_strides(np.array([0.25, 1.25, 2.25, 3.25, 4.25]))
>>> ps = phase_states(rec, st, [0, 50], derivatives=True)
>>> ps.states.shape, ps.names
((2, 4, 2), ('x', 'x_dot'))
>>> np.round(ps.states[1, 0], 3)   # sin and 2 pi cos at phase 50 (t = 0.75)
array([-1.,  0.])
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from symgait.errors import InputError
from symgait.gait.events import MIN_STRIDES
from symgait.results import Result

#: Default phases (percent of the stride): ``0:100:10``.
DEFAULT_PHASES = "0:100:10"
#: Default Savitzky-Golay window as a fraction of the median stride.
WINDOW_FRACTION = 0.08
#: Default Savitzky-Golay polynomial degree.
POLYORDER = 3
#: Regular strides: duration within this range times the median.
STRIDE_RANGE = (0.6, 1.5)
#: A sample this close (s) to a heel strike is not read as part of either stride.
EDGE = 1e-9
#: At most this many phases (bounded work).
MAX_PHASES = 1001


def parse_phases(text: str | Sequence[float], argument: str = "phases") -> np.ndarray:
    """Phases in percent from ``"start:stop:step"`` (stop included) or ``"10,25,50"``.

    Parameters
    ----------
    text : str or sequence of float
        The specification, or the phases themselves.
    argument : str, optional
        Parameter named in errors (default ``"phases"``).

    Returns
    -------
    numpy.ndarray
        1 to :data:`MAX_PHASES` strictly increasing phases in [0, 100],
        rounded to 10 decimals.

    Raises
    ------
    InputError
        Naming ``argument``, for a malformed text, too many phases, a phase
        outside [0, 100] or phases not increasing.

    Examples
    --------
    >>> parse_phases("0:100:25").tolist()
    [0.0, 25.0, 50.0, 75.0, 100.0]
    >>> parse_phases("10,60").tolist()
    [10.0, 60.0]
    """
    if isinstance(text, str):
        s = text.strip()
        try:
            if ":" in s:
                parts = [float(v) for v in s.split(":")]
                if len(parts) != 3:
                    raise ValueError
                a, b, step = parts
                if not (step > 0 and b >= a):
                    raise InputError(argument, text, "must be start:stop:step with step > 0 and "
                                     "stop >= start")
                n = math.floor((b - a) / step + 1e-9) + 1
                if n > MAX_PHASES:
                    raise InputError(argument, text, f"gives {n} phases; at most {MAX_PHASES}")
                vals = a + step * np.arange(n)
            else:
                vals = np.array([float(v) for v in re.split(r"[,\s]+", s) if v])
        except ValueError:
            raise InputError(argument, text, "must be start:stop:step (percent, stop included) "
                             "or a comma-separated list of percentages") from None
    else:
        vals = np.asarray(text, dtype=float).ravel()
    if vals.size == 0 or vals.size > MAX_PHASES:
        raise InputError(argument, text, f"must give 1 to {MAX_PHASES} phases")
    if not np.all(np.isfinite(vals)) or vals.min() < 0 or vals.max() > 100:
        raise InputError(argument, text, "phases must lie in [0, 100] percent of the stride")
    if np.any(np.diff(vals) <= 0):
        raise InputError(argument, text, "phases must be strictly increasing")
    return np.round(vals, 10)


@dataclass(frozen=True)
class Strides(Result):
    """Strides between consecutive heel strikes (the longest regular run).

    Attributes
    ----------
    start, end : numpy.ndarray
        Start and end times (s) of the strides kept.
    events : numpy.ndarray
        All heel strikes given or detected.
    dropped : int
        Strides dropped (irregular ones and those outside the longest run).
    irregular : list of dict
        The irregular strides (``start``, ``duration``).

    Examples
    --------
    >>> st = cut_strides([0.0, 1.0, 2.0, 3.1, 4.1])
    >>> st.n, st.durations.round(2).tolist(), st.dropped
    (4, [1.0, 1.0, 1.1, 1.0], 0)
    """

    start: np.ndarray
    end: np.ndarray
    events: np.ndarray
    dropped: int
    irregular: list

    @property
    def n(self) -> int:
        """Number of strides kept."""
        return int(len(self.start))

    @property
    def durations(self) -> np.ndarray:
        """Stride durations (s)."""
        return self.end - self.start


def cut_strides(events: np.ndarray, stride_range: tuple[float, float] = STRIDE_RANGE) -> Strides:
    """Strides between heel strikes; the longest run of regular strides is kept.

    Parameters
    ----------
    events : array_like
        Heel-strike times (s), strictly increasing.
    stride_range : (float, float)
        Regular strides last between these multiples of the median stride.

    Returns
    -------
    Strides

    Raises
    ------
    InputError
        Naming ``events`` when fewer than 3 regular consecutive strides remain.

    Examples
    --------
    >>> st = cut_strides([0.0, 1.0, 2.1, 5.0, 6.0, 7.0, 8.05, 9.0])
    >>> st.n, st.start.tolist(), st.dropped
    (4, [5.0, 6.0, 7.0, 8.05], 3)
    """
    ev = np.asarray(events, dtype=float).ravel()
    lo, hi = stride_range
    if not 0 < lo < 1 < hi:
        raise InputError("stride_range", stride_range, "must be (lo, hi) with 0 < lo < 1 < hi")
    if ev.size < MIN_STRIDES + 1:
        raise InputError("events", f"{ev.size} heel strikes", f"at least {MIN_STRIDES + 1} heel "
                         f"strikes (3 strides) are needed")
    d = np.diff(ev)
    if np.any(d <= 0):
        raise InputError("events", "events", "heel-strike times must be strictly increasing")
    med = float(np.median(d))
    ok = (d >= lo * med) & (d <= hi * med)
    best_len, best_start, run = 0, 0, 0
    for i, good in enumerate(ok):
        run = run + 1 if good else 0
        if run > best_len:
            best_len, best_start = run, i - run + 1
    if best_len < MIN_STRIDES:
        raise InputError("events", f"{ev.size} heel strikes", f"give only {best_len} consecutive "
                         f"regular strides (duration within {lo}-{hi} x the median "
                         f"{med:.4g} s); at least {MIN_STRIDES} are needed")
    sel = slice(best_start, best_start + best_len)
    irregular = [{"start": float(ev[i]), "duration": float(d[i])} for i in np.flatnonzero(~ok)]
    return Strides(ev[:-1][sel], ev[1:][sel], ev, int(d.size - best_len), irregular)


@dataclass(frozen=True)
class PhaseStates(Result):
    """State vectors at each phase of each stride.

    Attributes
    ----------
    phases : numpy.ndarray, shape (P,)
        Phases in percent.
    states : numpy.ndarray, shape (P, M, d)
        State at each phase (axis 0) of each stride (axis 1).
    names : tuple of str
        State variables: the channels, then ``<channel>_dot`` derivatives.
    window : float or None
        Savitzky-Golay window used (s), ``None`` without derivatives.
    polyorder : int
        Savitzky-Golay degree.
    resampled : bool
        Whether the recording was resampled to a uniform grid first.

    Examples
    --------
    >>> import numpy as np
    >>> from symgait.gait.recording import Recording
    >>> t = np.linspace(0, 3, 301)
    >>> ps = phase_states(Recording(t, t[:, None], ("x",)), cut_strides([0, 1, 2, 3]), "0,50")
    >>> ps.states.shape, ps.states[1, :, 0].tolist()       # (phases, strides, d)
    ((2, 3, 1), [0.5, 1.5, 2.5])
    """

    phases: np.ndarray
    states: np.ndarray
    names: tuple
    window: float | None
    polyorder: int
    resampled: bool


def savgol_derivative(t: np.ndarray, x: np.ndarray, window: float, polyorder: int = POLYORDER
                      ) -> tuple[np.ndarray, int]:
    """Savitzky-Golay first derivative of uniformly sampled columns ``x``.

    Parameters
    ----------
    t : numpy.ndarray, shape (n,)
        Uniform sample times (s); the step is their median difference.
    x : numpy.ndarray, shape (n,) or (n, c)
        Samples (one column per channel).
    window : float
        Window length (s), rounded to an odd number of samples, at least
        ``polyorder + 2``.
    polyorder : int
        Degree of the local least-squares polynomial.

    Returns
    -------
    derivative : numpy.ndarray
        ``dx/dt``, the shape of ``x``.
    samples : int
        Window length in samples (odd).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0, 1, 0.01)
    >>> dx, n = savgol_derivative(t, t ** 2, 0.1, 3)
    >>> n, bool(np.allclose(dx, 2 * t))
    (11, True)
    """
    from scipy.signal import savgol_filter

    h = float(np.median(np.diff(t)))
    n = max(polyorder + 2, int(round(window / h)))
    n += 1 - n % 2
    if n > len(t):
        raise InputError("window", window, f"spans {n} samples, more than the {len(t)} "
                         "samples of the recording")
    return savgol_filter(x, n, polyorder, deriv=1, delta=h, axis=0, mode="interp"), n


def phase_states(rec, strides: Strides, phases: Sequence[float] | str = DEFAULT_PHASES, *,
                 derivatives: bool = False, window: float | None = None,
                 polyorder: int = POLYORDER) -> PhaseStates:
    """The state vector of every stride at every phase.

    Parameters
    ----------
    rec : Recording
        Gap-free channels (see :func:`symgait.gait.recording.fill_gaps`).
    strides : Strides
        From :func:`cut_strides`.
    phases : str or sequence of float
        Percent of the stride (``"0:100:10"`` by default).
    derivatives : bool
        Append Savitzky-Golay derivatives of every channel.
    window : float, optional
        Savitzky-Golay window (s); default 8% of the median stride.
    polyorder : int
        Savitzky-Golay degree (1 to 5).

    Returns
    -------
    PhaseStates

    Examples
    --------
    >>> import numpy as np
    >>> from symgait.gait.recording import Recording
    >>> t = np.linspace(0, 4, 401)
    >>> rec = Recording(t, t[:, None] ** 2, ("x",))
    >>> phase_states(rec, cut_strides([0, 1, 2, 3]), "50").states[0, :, 0]
    array([0.25, 2.25, 6.25])
    """
    from symgait.errors import require_int
    from symgait.gait.recording import uniform

    ph = parse_phases(phases) if not isinstance(phases, np.ndarray) else parse_phases(phases)
    if np.isnan(rec.data).any():
        raise InputError("max_gap", "-", "the recording still has gaps (fill them first)")
    if strides.start[0] < rec.time[0] or strides.end[-1] > rec.time[-1]:
        raise InputError("events", f"{strides.start[0]:.6g}-{strides.end[-1]:.6g} s",
                         f"strides must lie inside the recording [{rec.time[0]:.6g}, "
                         f"{rec.time[-1]:.6g}] s")
    polyorder = require_int("polyorder", polyorder, 1, 5)
    data, names, used_window, resampled = rec.data, tuple(rec.names), None, False
    t = rec.time
    if derivatives:
        urec, resampled = uniform(rec)
        used_window = (WINDOW_FRACTION * float(np.median(strides.durations))
                       if window is None else window)
        if not (np.isfinite(used_window) and used_window > 0):
            raise InputError("window", window, "must be a positive number of seconds")
        dx, nwin = savgol_derivative(urec.time, urec.data, used_window, polyorder)
        used_window = nwin * float(np.median(np.diff(urec.time)))
        t = urec.time
        data = np.concatenate([urec.data, dx], axis=1)
        names = names + tuple(f"{n}_dot" for n in rec.names)
    when = strides.start[None, :] + ph[:, None] / 100.0 * strides.durations[None, :]
    out = interpolate_in_strides(t, data, when, strides.start, strides.end)
    return PhaseStates(ph, out, names, used_window, polyorder, resampled)


def interpolate_in_strides(t: np.ndarray, data: np.ndarray, when: np.ndarray,
                           start: np.ndarray, end: np.ndarray) -> np.ndarray:
    """Cubic (4-point Lagrange) interpolation of ``data`` at ``when``, within each stride.

    Parameters
    ----------
    t : numpy.ndarray, shape (n,)
        Strictly increasing sample times (any spacing).
    data : numpy.ndarray, shape (n, c)
        Samples.
    when : numpy.ndarray, shape (P, M)
        Times to read, column ``m`` inside stride ``[start[m], end[m]]``.
    start, end : numpy.ndarray, shape (M,)
        Stride limits (s).

    Returns
    -------
    numpy.ndarray, shape (P, M, c)
        Interpolated values; the stencil uses only samples strictly inside
        ``(start[m], end[m])`` (a sample within :data:`EDGE` of a heel strike
        belongs to neither stride), extrapolating over less than a sample at the ends.

    Raises
    ------
    InputError
        Naming ``events`` when a stride holds fewer than 4 samples.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0, 2.001, 0.1)
    >>> x = np.where(t < 1.05, t ** 3, 5.0)[:, None]         # jumps at the stride's end
    >>> interpolate_in_strides(t, x, np.array([[0.55], [1.05]]), np.array([0.0]),
    ...                        np.array([1.05])).ravel().round(6)      # exact for a cubic
    array([0.166375, 1.157625])
    """
    # samples strictly inside the stride: one at a heel strike belongs to neither side
    first = np.searchsorted(t, start + EDGE, side="right")
    last = np.searchsorted(t, end - EDGE, side="left") - 1
    few = last - first < 3
    if few.any():
        m = int(np.flatnonzero(few)[0])
        raise InputError("events", f"{start[m]:.6g}-{end[m]:.6g} s", f"stride {m + 1} holds "
                         f"{max(int(last[m] - first[m]) + 1, 0)} samples; at least 4 are needed "
                         "to read its states (sample faster or check the heel strikes)")
    i = np.searchsorted(t, when, side="right") - 2               # stencil i .. i + 3
    i = np.clip(i, first[None, :], last[None, :] - 3)
    nodes = t[i[..., None] + np.arange(4)]                        # (P, M, 4)
    out = np.zeros(when.shape + (data.shape[1],))
    for a in range(4):
        w = np.ones(when.shape)
        for b in range(4):
            if b != a:
                w *= (when - nodes[..., b]) / (nodes[..., a] - nodes[..., b])
        out += w[..., None] * data[i + a]
    return out
