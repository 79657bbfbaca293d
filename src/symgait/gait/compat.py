"""The core helpers the gait package uses, in one place.

Re-exports of :mod:`symgait.errors`, :mod:`symgait.results` and
:mod:`symgait.io` (the round's conventions), plus :func:`csv_text`, the text
of a numeric table for files written inside an output directory.

Examples
--------
>>> from symgait.gait.compat import require_int, csv_text
>>> require_int("n_boot", 20, 20)
20
>>> csv_text(("a", "b"), [[1, 2]])
'a,b\\n1,2\\n'
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from symgait.errors import (  # noqa: F401 - re-exported
    require_finite_result,
    require_int,
    require_seed,
    require_work,
)
from symgait.io import output_directory, save_figure  # noqa: F401 - re-exported
from symgait.results import Result, dumps  # noqa: F401 - re-exported


def csv_text(names: Sequence[str], data, fmt: str = "%.17g") -> str:
    """CSV text with a header (vectorised formatting, no per-row Python)."""
    import io

    buf = io.StringIO()
    np.savetxt(buf, np.atleast_2d(np.asarray(data, dtype=float)), fmt=fmt, delimiter=",",
               header=",".join(names), comments="")
    return buf.getvalue()
