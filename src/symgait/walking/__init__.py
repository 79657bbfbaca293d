"""Seed 002 (Corvino 2024): Hof's inverted-pendulum walking, foot placement, recovery basins.

The linear inverted pendulum's stance flow, the heel-strike change of frame and three
foot-placement rules compose into affine step-to-step maps; their fixed points,
eigen-structure, stability bound and the recovery basins (every later step width in
``(0, w_max)``) are derived in closed form and checked against numeric maps, brute-force
simulation and Gilbert-Tan linear programming.  Beyond the thesis: basins with a
step-length limit (4-D, 5-D maps) and under bounded foot-placement errors.

Nothing heavy is imported until a function is used.  For instance::

    >>> import symgait.walking as w
    >>> b = w.basin("positional", w.WalkingParams(k=0.101))
    >>> b.stable, b.steps, len(b.inequalities)
    (True, 2, 2)
    >>> w.recoverable("offset", None, [[0.0, 0.1]]).tolist()
    [True]
"""

from __future__ import annotations

from symgait.lazy import lazy_exports

#: Public name -> defining module.
_WHERE = {
    "WalkingParams": "symgait.walking.params",
    "basin": "symgait.walking.basins",
    "BasinResult": "symgait.walking.basins",
    "recoverable": "symgait.walking.basins",
    "extended_recoverable": "symgait.walking.basins",
    "extended_steps": "symgait.walking.basins",
    "robust_offset": "symgait.walking.basins",
    "RobustStrip": "symgait.walking.basins",
    "robust_delta_max": "symgait.walking.basins",
    "step_map": "symgait.walking.maps",
    "AffineMap": "symgait.walking.maps",
    "stance_flow": "symgait.walking.maps",
    "compose_step": "symgait.walking.maps",
    "eigen_structure": "symgait.walking.stability",
    "EigenStructure": "symgait.walking.stability",
    "stability_bound": "symgait.walking.stability",
    "StabilityBound": "symgait.walking.stability",
    "maximal_admissible_set": "symgait.walking.admissible",
    "step_admissible": "symgait.walking.admissible",
    "AdmissibleSet": "symgait.walking.admissible",
    "Inequality": "symgait.walking.admissible",
}

__getattr__, __dir__, __all__ = lazy_exports(__name__, _WHERE)
