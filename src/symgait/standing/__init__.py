"""Seed 001 (Yang 2007), chapter 3: an inverted pendulum on a free foot-link.

The standing biped's ground reactions, centre of pressure, the torque bounds that keep
the foot-link from lifting, slipping or tipping (derived in closed form and evaluated
through generated C), the critical angles and angular velocities, and the controllable
regions of Table 3.4.  The numeric referee (:func:`feasible_interval`) computes the same
interval from the Newton-Euler mechanics without the closed forms.

Nothing heavy is imported until a function is used.  For instance::

    >>> from symgait.standing import StandingParams, torque_bounds
    >>> b = torque_bounds(0.05, -0.1, StandingParams.table33())
    >>> bool(b.controllable[0]), str(b.binding_lower[0]), str(b.binding_upper[0])
    (True, 'cop_toe', 'cop_heel')
"""

from __future__ import annotations

from symgait.lazy import lazy_exports

#: Public name -> defining module.
_WHERE = {
    "StandingParams": "symgait.standing.params",
    "torque_bounds": "symgait.standing.bounds",
    "TorqueBounds": "symgait.standing.bounds",
    "critical_values": "symgait.standing.bounds",
    "CriticalValues": "symgait.standing.bounds",
    "region_labels": "symgait.standing.regions",
    "parameter_families": "symgait.standing.regions",
    "phase_grid": "symgait.standing.regions",
    "feasible_interval": "symgait.standing.referees",
    "ground_reactions": "symgait.standing.dynamics",
}

__getattr__, __dir__, __all__ = lazy_exports(__name__, _WHERE)
