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

from typing import Any

__all__ = [
    "BasinResult",
    "DesignResult",
    "Family",
    "FamilyEnd",
    "Gait",
    "GaitFailure",
    "StabilityLoss",
    "StrideBatch",
    "StrideMap",
    "basin",
    "continue_gait",
    "family_end",
    "find_gait",
    "multipliers",
    "optimise_design",
    "simulate",
    "stability_boundary",
    "stride_batch",
    "stride_data",
    "stride_map",
]

_WHERE = {
    "BasinResult": ("basins", "BasinResult"), "basin": ("basins", "basin"),
    "DesignResult": ("gaitopt", "DesignResult"), "optimise_design": ("gaitopt", "optimise"),
    "Family": ("continuation", "Family"), "FamilyEnd": ("continuation", "FamilyEnd"),
    "StabilityLoss": ("continuation", "StabilityLoss"),
    "continue_gait": ("continuation", "continue_gait"),
    "family_end": ("continuation", "family_end"),
    "stability_boundary": ("continuation", "stability_boundary"),
    "Gait": ("fixedpoint", "Gait"), "GaitFailure": ("stridemap", "GaitFailure"),
    "StrideBatch": ("stridemap", "StrideBatch"), "StrideMap": ("stridemap", "StrideMap"),
    "stride_map": ("stridemap", "stride_map"),
    "find_gait": ("poincare", "find_gait"), "multipliers": ("poincare", "multipliers"),
    "simulate": ("poincare", "simulate"),
    "stride_batch": ("strides", "stride_batch"), "stride_data": ("strides", "stride_data"),
}


def __getattr__(name: str) -> Any:
    if name not in _WHERE:
        raise AttributeError(f"module 'symgait.walkers' has no attribute {name!r}")
    import importlib

    module, attr = _WHERE[name]
    return getattr(importlib.import_module(f"symgait.walkers.{module}"), attr)


def __dir__() -> list[str]:
    return sorted(__all__)
