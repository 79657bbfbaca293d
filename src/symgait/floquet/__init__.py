"""Seed 000 (Khazenifard 2017): Floquet multipliers from noisy stride data.

Estimators of the return-map Jacobian (Yule-Walker, least squares, Burg,
Ahn-Hogan, VAAH) with validated input and bootstrap intervals, their bias
laws (derived in SymPy, checked by simulation), Monte Carlo studies and the
studies of the thesis's open questions (correlated noise, eigenvector bias).
Importing the package imports neither SymPy nor CasADi.

Examples
--------
>>> from symgait.floquet import estimate, simulate
>>> X = simulate([[0.2, 0.01], [0.4, 0.85]], 300, 1, cov=4, seed=2)[0]
>>> r = estimate(X, "vaah")
>>> r.dimension, r.n_strides
(2, 300)
"""

from __future__ import annotations

from symgait.lazy import lazy_exports

#: public name -> module that defines it
_WHERE = {
    "estimate": "estimation", "estimate_file": "estimation", "FloquetEstimate": "estimation",
    "bootstrap_intervals": "bootstrap", "Intervals": "bootstrap",
    "study": "planner", "StudyResult": "planner", "StudyRow": "planner",
    "simulate": "montecarlo",
    "estimate_jacobian": "estimators", "estimate_multipliers": "estimators",
    "first_order_bias": "var_bias", "first_order_adjustment": "estimators",
    "thesis_adjustment": "estimators", "multiplier_bias": "eigvec",
    "delta_method_bias": "eigvec", "direction_angles": "eigvec",
    "eigenvector_study": "eigvec", "coloured_plim": "coloured",
    "simulate_coloured": "coloured",
}

__getattr__, __dir__, __all__ = lazy_exports(__name__, _WHERE)
