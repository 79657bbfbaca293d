"""C3D motion-capture input through ``ezc3d`` (optional extra ``symgait[c3d]``).

Every marker becomes three channels ``<label>_x``, ``<label>_y``, ``<label>_z``
(the file's units, usually mm), sampled at the point rate; analog channels
(force plates, EMG) are averaged over each point frame and named by their
labels.  Invalid marker samples (NaN, or a negative residual) are gaps, treated
as in :mod:`symgait.gait.recording`.  Time is ``frame / point rate`` from the
file's first frame.

Examples
--------
>>> import importlib.util
>>> importlib.util.find_spec("ezc3d") is not None or True
True
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from symgait.errors import InputError


def read_c3d(path: str | Path, *, argument: str = "file") -> tuple:
    """Times, samples and channel names of a C3D file.

    Parameters
    ----------
    path : path-like
        The ``.c3d`` file.
    argument : str
        Parameter name used in errors.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray, tuple of str)
        ``time (n,)``, ``data (n, c)`` with NaN gaps, channel names
        (:func:`symgait.gait.recording.read_recording` makes the recording).

    Raises
    ------
    InputError
        When ``ezc3d`` is not installed (``pip install "symgait[c3d]"``) or the file
        cannot be read.
    """
    try:
        import ezc3d
    except ImportError:
        raise InputError(argument, str(path), 'is a C3D file, which needs the optional extra: '
                         'pip install "symgait[c3d]" (ezc3d); or export it as CSV') from None
    p = Path(path)
    if not p.is_file():
        raise InputError(argument, str(path), "must be an existing C3D file")
    try:
        c = ezc3d.c3d(str(p))
    except Exception as exc:  # noqa: BLE001 - ezc3d raises plain RuntimeErrors
        raise InputError(argument, str(path), f"is not a readable C3D file ({exc})") from None
    params = c["parameters"]
    rate = float(params["POINT"]["RATE"]["value"][0])
    labels = [s.strip() for s in params["POINT"]["LABELS"]["value"]]
    pts = np.asarray(c["data"]["points"], dtype=float)          # (4, markers, frames)
    n = pts.shape[2]
    cols, names = [], []
    meta = c["data"].get("meta_points", {})
    resid = np.asarray(meta.get("residuals", np.zeros((1, len(labels), n))), dtype=float)
    for m, lab in enumerate(labels):
        bad = resid[0, m] < 0 if resid.size else np.zeros(n, bool)
        for a, ax in enumerate("xyz"):
            v = pts[a, m].copy()
            v[bad] = np.nan
            cols.append(v)
            names.append(f"{lab}_{ax}")
    an = np.asarray(c["data"]["analogs"], dtype=float)           # (1, channels, samples)
    if an.size:
        alabels = [s.strip() for s in params["ANALOG"]["LABELS"]["value"]]
        per = an.shape[2] // n if n else 0
        if per >= 1:
            for j, lab in enumerate(alabels):
                cols.append(an[0, j, : per * n].reshape(n, per).mean(axis=1))
                names.append(lab)
    if len(set(names)) != len(names):
        raise InputError(argument, str(path), "has repeated marker or analog labels")
    t = np.arange(n) / rate
    return t, np.column_stack(cols) if cols else np.zeros((n, 0)), tuple(names)
