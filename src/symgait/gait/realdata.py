"""The bundled real recording: lower-back accelerometry of walking (gaitpy demo, MIT).

See ``data/README.md`` beside this module for source and licence.

Examples
--------
>>> rec = example_recording()
>>> rec.names, round(rec.rate)
(('acc_x', 'acc_y', 'acc_z'), 50)
>>> len(example_events())
21
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

DATA = Path(__file__).with_name("data")


def example_path(name: str = "gaitpy_lumbar.csv") -> Path:
    """Path of a bundled file (``gaitpy_lumbar.csv``, ``..._events.csv``, ``..._steps.csv``).

    Parameters
    ----------
    name : str, optional
        File name in the package's ``data`` folder (default the recording).

    Returns
    -------
    pathlib.Path
        Its path (not checked to exist).

    Examples
    --------
    >>> example_path().name
    'gaitpy_lumbar.csv'
    """
    return DATA / name


def example_recording():
    """The recording (time in s, ``acc_x, acc_y, acc_z`` in g)."""
    from symgait.gait.recording import read_recording

    return read_recording(example_path(), "time", argument="file")


def example_events(steps: bool = False) -> np.ndarray:
    """Heel strikes of one leg (every other initial contact), or of both (``steps=True``).

    Parameters
    ----------
    steps : bool, optional
        Both legs' initial contacts instead of one leg's (default False).

    Returns
    -------
    numpy.ndarray
        Increasing times [s].

    Examples
    --------
    >>> len(example_events(steps=True)) > len(example_events())
    True
    """
    from symgait.gait.events import read_events

    return read_events(example_path("gaitpy_lumbar_steps.csv" if steps else
                                    "gaitpy_lumbar_events.csv"))
