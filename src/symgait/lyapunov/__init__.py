"""Seed 001 (Yang 2007), chapters 2, 4, 5: Lyapunov exponents of the switching balance
controller, model-based and from time series.

Model-based: :func:`simulate` runs the PD-based switching controller of the standing
biped with exact event location and accumulates the tangent frame (saltation at
switches); :func:`benettin` is the same method for any SymPy flow.  From a recorded
series: :func:`series_spectrum` (every setting chosen from the data, real and spurious
exponents told apart, standard errors, a chaos verdict), :func:`divergence`
(Rosenstein and Kantz curves, Dingwell-Cusumano slopes) and :func:`choose_embedding`.

Nothing heavy is imported until a function is used::

    >>> import symgait.lyapunov as ly
    >>> from symgait.lyapunov.systems import SYSTEMS
    >>> res = ly.series_spectrum(SYSTEMS["henon"].series(3000))
    >>> res.verdict, len(res.exponents)
    ('chaotic', 2)
"""

from __future__ import annotations

from symgait.lazy import lazy_exports

#: Public name -> defining module.
_WHERE = {
    "series_spectrum": "symgait.lyapunov.timeseries",
    "SeriesSpectrum": "symgait.lyapunov.timeseries",
    "divergence": "symgait.lyapunov.divergence",
    "DivergenceResult": "symgait.lyapunov.divergence",
    "choose_embedding": "symgait.lyapunov.embedding",
    "Embedding": "symgait.lyapunov.embedding",
    "simulate": "symgait.lyapunov.controller",
    "Run": "symgait.lyapunov.controller",
    "benettin": "symgait.lyapunov.spectrum",
    "FlowSpectrum": "symgait.lyapunov.spectrum",
    "truth_spectrum": "symgait.lyapunov.referees",
}

__getattr__, __dir__, __all__ = lazy_exports(__name__, _WHERE)
