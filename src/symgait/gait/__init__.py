"""From a gait recording to stability numbers: strides, Floquet multipliers per phase, placement.

Imports are lazy (PEP 562): ``import symgait.gait`` loads neither SciPy nor
SymPy nor CasADi (see docs/gait.md for a walk from a file to figures):

>>> import symgait.gait as g
>>> "phase_multipliers" in g.__all__
True
"""

from __future__ import annotations

from symgait.lazy import lazy_exports

_WHERE = {
    "read_recording": "symgait.gait.recording",
    "fill_gaps": "symgait.gait.recording",
    "Recording": "symgait.gait.recording",
    "read_events": "symgait.gait.events",
    "detect_heel_strikes": "symgait.gait.events",
    "cut_strides": "symgait.gait.strides",
    "Strides": "symgait.gait.strides",
    "phase_states": "symgait.gait.strides",
    "PhaseStates": "symgait.gait.strides",
    "savgol_derivative": "symgait.gait.strides",
    "prepare": "symgait.gait.pipeline",
    "StrideData": "symgait.gait.pipeline",
    "phase_multipliers": "symgait.gait.phasewise",
    "PhaseMultipliers": "symgait.gait.phasewise",
    "CoverageWarning": "symgait.gait.phasewise",
    "xcom": "symgait.gait.placement",
    "margin_of_stability": "symgait.gait.placement",
    "fit_foot_placement": "symgait.gait.placement",
    "PlacementFit": "symgait.gait.placement",
}

__getattr__, __dir__, __all__ = lazy_exports(__name__, _WHERE)
