"""Tables 1-9 of Khazenifard (2017): the transcriptions now live in :mod:`symgait.floquet.printed`.

Kept so that ``symgait.floquet.tables.THESIS_TABLES`` and the other names keep
working; new code imports from :mod:`symgait.floquet.printed`.

Examples
--------
>>> from symgait.floquet.tables import THESIS_TABLES, M_GRID
>>> THESIS_TABLES[1]["rows"][(0.2, "ahn")][0], M_GRID[0]
(0.00265, 10)
"""

from __future__ import annotations

from symgait.floquet.printed import (
    COV_2D,
    J_2D,
    LAMBDAS_1D,
    M_GRID,
    PRINTED_MODULI_2D,
    REPLICATIONS,
    SCALE,
    THESIS_TABLES,
)

__all__ = ["COV_2D", "J_2D", "LAMBDAS_1D", "M_GRID", "PRINTED_MODULI_2D", "REPLICATIONS",
           "SCALE", "THESIS_TABLES"]
