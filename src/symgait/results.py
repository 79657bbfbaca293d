"""Result objects and the one JSON writer.

Public functions return frozen dataclasses derived from :class:`Result`;
:meth:`Result.as_dict` turns one into plain JSON types, recursively.
:func:`dumps` is the JSON writer of the command line: it refuses non-finite
numbers, so a NaN can never be printed as an answer.

Examples
--------
>>> from dataclasses import dataclass
>>> import numpy as np
>>> @dataclass(frozen=True)
... class Demo(Result):
...     x: np.ndarray
...     ok: bool
>>> Demo(np.array([1.0, 2.0]), np.True_).as_dict()
{'x': [1.0, 2.0], 'ok': True}
>>> print(dumps({"a": 1.5}, indent=None))
{"a": 1.5}
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Mapping
from typing import Any

import numpy as np

__all__ = ["Result", "dumps", "jsonable"]


@dataclasses.dataclass(frozen=True)
class Result:
    """Base of the library's result types (frozen dataclasses).

    Subclasses add fields; :meth:`as_dict` converts every field with
    :func:`jsonable`.  A subclass may override ``as_dict`` to keep a public
    JSON layout.  ``result["field"]`` reads a field, for code written
    against the dictionaries earlier versions returned.

    Attributes
    ----------
    (none)
        Subclasses add the fields.

    Examples
    --------
    >>> from dataclasses import dataclass
    >>> @dataclass(frozen=True)
    ... class Pair(Result):
    ...     a: float
    ...     b: complex
    >>> Pair(1.0, 1 + 2j).as_dict()
    {'a': 1.0, 'b': {'re': 1.0, 'im': 2.0}}
    >>> Pair(1.0, 0j)["a"]
    1.0
    """

    def as_dict(self) -> dict[str, Any]:
        """Plain-JSON form of the result (lists, floats, ints, bools, strings, dicts).

        Returns
        -------
        dict
            Field name to JSON-ready value.

        Examples
        --------
        >>> from dataclasses import dataclass
        >>> @dataclass(frozen=True)
        ... class One(Result):
        ...     v: tuple
        >>> One((1, 2.5)).as_dict()
        {'v': [1, 2.5]}
        """
        return {f.name: jsonable(getattr(self, f.name)) for f in dataclasses.fields(self)}

    def __getitem__(self, key: str) -> Any:
        if key in {f.name for f in dataclasses.fields(self)}:
            return getattr(self, key)
        raise KeyError(key)

    def keys(self) -> list[str]:
        """Field names (so that ``dict(result)`` and ``**result`` work).

        Returns
        -------
        list of str
            The dataclass field names.

        Examples
        --------
        >>> from dataclasses import dataclass
        >>> @dataclass(frozen=True)
        ... class One(Result):
        ...     v: int
        >>> One(3).keys()
        ['v']
        """
        return [f.name for f in dataclasses.fields(self)]


def jsonable(x: Any) -> Any:
    """Convert ``x`` to plain JSON types, recursively.

    NumPy arrays become (nested) lists, NumPy scalars Python scalars, complex
    numbers ``{"re": .., "im": ..}``, dataclasses (and :class:`Result`)
    dictionaries, tuples and sets lists.  Non-finite floats are kept (so that
    :func:`dumps` can refuse them).

    Parameters
    ----------
    x : object
        The value.

    Returns
    -------
    object
        The JSON-ready value.

    Examples
    --------
    >>> jsonable({"a": np.arange(3), "b": np.float64(0.5), "c": (1j,)})
    {'a': [0, 1, 2], 'b': 0.5, 'c': [{'re': 0.0, 'im': 1.0}]}
    """
    if x is None or isinstance(x, (bool, str)):
        return x
    if isinstance(x, Result):
        return x.as_dict()
    if dataclasses.is_dataclass(x) and not isinstance(x, type):
        if hasattr(x, "as_dict"):
            return jsonable(x.as_dict())
        return {f.name: jsonable(getattr(x, f.name)) for f in dataclasses.fields(x)}
    if isinstance(x, np.ndarray):
        if np.iscomplexobj(x):
            return [jsonable(v) for v in x.tolist()] if x.ndim else jsonable(complex(x))
        return x.tolist()
    if isinstance(x, np.generic):
        return jsonable(x.item())
    if isinstance(x, complex):
        return {"re": float(x.real), "im": float(x.imag)}
    if isinstance(x, (int, float)):
        return x
    if isinstance(x, Mapping):
        return {str(k): jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple, set, frozenset)):
        return [jsonable(v) for v in x]
    if hasattr(x, "__fspath__"):
        return str(x)
    return str(x)


def dumps(obj: Any, *, indent: int | None = 1) -> str:
    """JSON text of ``obj`` (via :func:`jsonable`); a non-finite number is an error.

    Parameters
    ----------
    obj : object
        The value (a :class:`Result`, a dict, a list, ...).
    indent : int or None
        Indentation (``None``: one line).

    Returns
    -------
    str
        The JSON text.

    Raises
    ------
    ValueError
        If the value holds NaN or an infinity (a broken post-condition:
        library code must refuse such inputs before it answers).

    Examples
    --------
    >>> dumps([1, 2], indent=None)
    '[1, 2]'
    >>> dumps({"x": float("nan")})
    Traceback (most recent call last):
    ...
    ValueError: non-finite number in JSON output at x: nan
    """
    data = jsonable(obj)
    bad = _first_nonfinite(data, "")
    if bad is not None:
        raise ValueError(f"non-finite number in JSON output at {bad[0] or '<root>'}: {bad[1]}")
    return json.dumps(data, indent=indent, allow_nan=False)


def _first_nonfinite(x: Any, path: str) -> tuple[str, float] | None:
    if isinstance(x, float):
        return None if math.isfinite(x) else (path, x)
    if isinstance(x, dict):
        for k, v in x.items():
            hit = _first_nonfinite(v, f"{path}.{k}" if path else str(k))
            if hit:
                return hit
    elif isinstance(x, list):
        for i, v in enumerate(x):
            hit = _first_nonfinite(v, f"{path}[{i}]")
            if hit:
                return hit
    return None
