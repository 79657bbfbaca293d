"""Walkers with exact Floquet multipliers: gaits, strides, basins, continuation, design.

The simplest walker (Garcia et al. 1998), the compass gait (Goswami et al.)
and a five-link biped under a hybrid-zero-dynamics controller (seed 000):
their period-one gaits and exact multipliers, the compiled stride map,
noisy stride data for Floquet estimators, basins of attraction, families in
the slope and an IPOPT design of the five-link gait.  Importing this package
imports neither SymPy nor CasADi.  For example (the module text has no
section titles: the reference pages would label them twice):

>>> import symgait.walkers as wk
>>> g = wk.find_gait("simplest", {"gamma": 0.009})
>>> round(float(g.fixed_point[0]), 6), g.stable
(0.200311, True)
>>> wk.basin("simplest", points=[[0.2003, -0.1998], [0.5, -0.1]]).status
['converged', 'fall']
"""

from __future__ import annotations

from symgait.lazy import lazy_exports

#: Public name -> defining module (``module:attr`` where the name differs).
_WHERE = {
    "BasinResult": "basins",
    "DesignResult": "gaitopt",
    "Family": "continuation",
    "FamilyEnd": "continuation",
    "Gait": "fixedpoint",
    "GaitFailure": "stridemap",
    "StabilityLoss": "continuation",
    "StrideBatch": "stridemap",
    "StrideMap": "stridemap",
    "basin": "basins",
    "continue_gait": "continuation",
    "family_end": "continuation",
    "find_gait": "poincare",
    "multipliers": "poincare",
    "optimise_design": "gaitopt:optimise",
    "simulate": "poincare",
    "stability_boundary": "continuation",
    "stride_batch": "strides",
    "stride_data": "strides",
    "stride_map": "stridemap",
}

__getattr__, __dir__, __all__ = lazy_exports(__name__, _WHERE)
