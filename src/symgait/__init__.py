"""symgait: stability analysis of gait and balance models.

SymPy derives the mechanics and closed forms, CasADi compiles them, and
NumPy/SciPy/python-control referee them numerically.  Importing this package
derives nothing and imports no heavy dependency; subpackages load on first use.

Examples
--------
>>> import symgait
>>> symgait.__version__
'0.2.0'
"""

from __future__ import annotations

import importlib
from typing import Any

__version__ = "0.2.0"

_SUBPACKAGES = (
    "symbolic",
    "codegen",
    "verify",
    "standing",
    "walking",
    "floquet",
    "lyapunov",
    "walkers",
    "gait",
    "errors",
    "results",
    "io",
    "models",
)


def __getattr__(name: str) -> Any:
    if name in _SUBPACKAGES:
        return importlib.import_module(f"symgait.{name}")
    raise AttributeError(f"module 'symgait' has no attribute {name!r}")


__all__ = ["__version__", *_SUBPACKAGES]
