"""Frozen result types with a plain-JSON ``as_dict`` (the conventions' ``Result``).

Examples
--------
>>> from dataclasses import dataclass
>>> import numpy as np
>>> @dataclass(frozen=True)
... class Demo(Result):
...     x: np.ndarray
...     n: int
>>> Demo(np.array([1.0, 2.0]), np.int64(3)).as_dict()
{'x': [1.0, 2.0], 'n': 3}
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np


def plain(value: Any) -> Any:
    """``value`` as plain JSON types (arrays -> lists, NumPy scalars -> Python, recursively)."""
    if isinstance(value, Result):
        return value.as_dict()
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: plain(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return [plain(v) for v in value.tolist()]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value)
    if isinstance(value, complex):
        return {"re": value.real, "im": value.imag}
    return value


def finite_or_none(v: float) -> float | None:
    """``v`` if finite, else ``None`` (JSON has no NaN)."""
    return float(v) if v is not None and math.isfinite(v) else None


@dataclasses.dataclass(frozen=True)
class Result:
    """Base of the lyapunov package's result dataclasses."""

    def as_dict(self) -> dict:
        """Plain-JSON form of every field (recursively)."""
        return {f.name: plain(getattr(self, f.name)) for f in dataclasses.fields(self)}
