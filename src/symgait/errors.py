"""User-facing errors and input validation.

Every mistake a user can make with an argument ends in :class:`InputError`,
which names the argument (the Python parameter name; the command line
replaces it with the flag) and the allowed range.  The command line turns it
into a one-line message and exit status 2, never a traceback.

Examples
--------
>>> from symgait.errors import require_positive
>>> require_positive("m", 3.0)
3.0
>>> require_positive("m", -1.0)
Traceback (most recent call last):
...
symgait.errors.InputError: m = -1.0 is not allowed: must be > 0
"""

from __future__ import annotations

import copy
import math
from collections.abc import Callable, Iterable, Mapping
from typing import Any

import numpy as np

__all__ = [
    "InputError",
    "NonFiniteResultError",
    "WorkLimitError",
    "require_array",
    "require_choice",
    "require_finite",
    "require_finite_result",
    "require_int",
    "require_nonnegative",
    "require_positive",
    "require_range",
    "require_seed",
    "require_work",
]


class InputError(ValueError):
    """A user-supplied value is outside what the computation allows.

    Parameters
    ----------
    argument : str
        Name of the offending argument: the Python parameter name in library
        code (``"theta0"``); the command line shows the matching flag.
    value : object
        The value given.
    allowed : str
        Human-readable description of the allowed values (and why, where the
        limit is physical).

    Examples
    --------
    >>> str(InputError("h", 0.0, "must be > 0"))
    'h = 0.0 is not allowed: must be > 0'
    """

    def __init__(self, argument: str, value: object, allowed: str) -> None:
        self.argument = argument
        self.value = value
        self.allowed = allowed
        super().__init__(argument, value, allowed)

    def __str__(self) -> str:
        return f"{self.argument} = {_show(self.value)} is not allowed: {self.allowed}"

    def renamed(self, names: Callable[[str], str]) -> InputError:
        """A copy of this error with every argument name passed through ``names``.

        Parameters
        ----------
        names : callable
            Maps a Python parameter name to the name to show (for example the
            command-line flag); returns its argument unchanged when it has none.

        Returns
        -------
        InputError
            The renamed error (same type).

        Examples
        --------
        >>> err = InputError("theta0", 2.0, "must be < 1.5")
        >>> str(err.renamed(lambda n: "--" + n))
        '--theta0 = 2.0 is not allowed: must be < 1.5'
        """
        new = copy.copy(self)
        new.argument = names(self.argument)
        new.args = (new.argument, self.value, self.allowed)
        return new


class NonFiniteResultError(InputError):
    """A promised finite result came out non-finite for the given inputs.

    Raised by :func:`require_finite_result`; the inputs are named so that a
    user can see which values took the model out of the range double
    precision can represent.

    Parameters
    ----------
    what : str
        What was computed.
    inputs : mapping
        Input name to value.
    hint : str
        What to do about it.

    Examples
    --------
    >>> print(NonFiniteResultError("the period", {"omega": 1e-308}))
    omega = 1e-308: the period is not finite (NaN or infinite) for these inputs
    """

    def __init__(self, what: str, inputs: Mapping[str, object], hint: str = "") -> None:
        self.what = what
        self.inputs = dict(inputs)
        self.hint = hint
        first = next(iter(self.inputs), what)
        super().__init__(first, self.inputs.get(first), f"{what} is not finite")

    def __str__(self) -> str:
        names = ", ".join(f"{k} = {_show(v)}" for k, v in self.inputs.items()) or self.argument
        msg = f"{names}: {self.what} is not finite (NaN or infinite) for these inputs"
        return msg + (f"; {self.hint}" if self.hint else "")

    def renamed(self, names: Callable[[str], str]) -> NonFiniteResultError:
        """A copy with every input name passed through ``names`` (see :meth:`InputError.renamed`).

        Parameters
        ----------
        names : callable
            Maps a Python parameter name to the name to show.

        Returns
        -------
        NonFiniteResultError
            The renamed error.

        Examples
        --------
        >>> e = NonFiniteResultError("the exponents", {"m": 1e308})
        >>> str(e.renamed(lambda n: "--" + n))
        '--m = 1e+308: the exponents is not finite (NaN or infinite) for these inputs'
        """
        return NonFiniteResultError(self.what, {names(k): v for k, v in self.inputs.items()},
                                    self.hint)


class WorkLimitError(InputError):
    """The work an input asks for exceeds the bound the library sets (see :func:`require_work`).

    Parameters
    ----------
    argument, value, allowed
        As for :class:`InputError`.

    Examples
    --------
    >>> isinstance(WorkLimitError("h", 1e-308, "too many steps"), InputError)
    True
    """


def _show(value: object) -> str:
    if isinstance(value, np.ndarray):
        if value.size <= 4:
            return np.array2string(value, separator=", ")
        return f"<array of shape {value.shape}>"
    return repr(value)


def _as_float(name: str, value: object) -> float:
    if isinstance(value, bool):
        raise InputError(name, value, "must be a real number")
    try:
        x = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError, OverflowError):
        raise InputError(name, value, "must be a real number") from None
    if not math.isfinite(x):
        raise InputError(name, value, "must be finite")
    return x


def require_finite(name: str, value: object) -> float:
    """Return ``value`` as a finite float, or raise :class:`InputError`.

    Parameters
    ----------
    name : str
        The parameter name (used in the error).
    value : object
        The value to check.

    Returns
    -------
    float
        ``float(value)``.

    Examples
    --------
    >>> require_finite("x", "2.5")
    2.5
    >>> require_finite("x", float("nan"))
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: x = nan is not allowed: must be finite
    """
    return _as_float(name, value)


def require_positive(name: str, value: object, *, upper: float | None = None,
                     why: str = "") -> float:
    """Return ``value`` as a float if it is finite, > 0 (and <= ``upper`` when given).

    Parameters
    ----------
    name : str
        The parameter name.
    value : object
        The value to check.
    upper : float, optional
        Largest allowed value (a physical or numerical limit).
    why : str
        Reason for ``upper``, appended to the message.

    Returns
    -------
    float
        ``float(value)``.

    Examples
    --------
    >>> require_positive("m", 2)
    2.0
    >>> require_positive("m", 1e308, upper=1e6, why="kg")
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: m = 1e+308 is not allowed: must be in (0, 1000000.0] (kg)
    """
    x = _as_float(name, value)
    if upper is None:
        if not x > 0:
            raise InputError(name, value, "must be > 0" + (f" ({why})" if why else ""))
        return x
    if not 0 < x <= upper:
        raise InputError(name, value, f"must be in (0, {upper}]" + (f" ({why})" if why else ""))
    return x


def require_nonnegative(name: str, value: object) -> float:
    """Return ``value`` as a float if it is finite and >= 0.

    Parameters
    ----------
    name : str
        The parameter name.
    value : object
        The value to check.

    Returns
    -------
    float
        ``float(value)``.

    Examples
    --------
    >>> require_nonnegative("noise", 0)
    0.0
    """
    x = _as_float(name, value)
    if not x >= 0:
        raise InputError(name, value, "must be >= 0")
    return x


def require_range(
    name: str,
    value: object,
    lower: float,
    upper: float,
    *,
    lower_open: bool = True,
    upper_open: bool = True,
    why: str = "",
) -> float:
    """Return ``value`` as a float if it lies in the given interval.

    Parameters
    ----------
    name : str
        The parameter name.
    value : object
        The value to check.
    lower, upper : float
        The interval's ends.
    lower_open, upper_open : bool
        Whether each end is excluded.
    why : str
        Reason for the interval, appended to the message.

    Returns
    -------
    float
        ``float(value)``.

    Examples
    --------
    >>> require_range("a", 0.05, 0.0, 0.27)
    0.05
    >>> require_range("a", 0.3, 0.0, 0.27)
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: a = 0.3 is not allowed: must be in (0.0, 0.27)
    """
    x = _as_float(name, value)
    lo_ok = x > lower if lower_open else x >= lower
    hi_ok = x < upper if upper_open else x <= upper
    if not (lo_ok and hi_ok):
        lb = "(" if lower_open else "["
        ub = ")" if upper_open else "]"
        raise InputError(name, value, f"must be in {lb}{lower}, {upper}{ub}"
                         + (f" ({why})" if why else ""))
    return x


def require_int(name: str, value: object, lower: int | None = None,
                upper: int | None = None, *, why: str = "") -> int:
    """Return ``value`` as an int if it is integral and within ``[lower, upper]``.

    Parameters
    ----------
    name : str
        The parameter name.
    value : object
        The value to check (an int, or a float with an integral value).
    lower, upper : int, optional
        Inclusive bounds.
    why : str
        Reason for the bounds, appended to the message.

    Returns
    -------
    int
        The integer.

    Examples
    --------
    >>> require_int("strides", 10, 1)
    10
    >>> require_int("strides", 0, 1)
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: strides = 0 is not allowed: must be an integer >= 1
    """
    ok = isinstance(value, (int, np.integer)) and not isinstance(value, bool)
    if not ok and isinstance(value, (float, np.floating)) and math.isfinite(value):
        ok = float(value).is_integer()
    if not ok:
        raise InputError(name, value, "must be an integer" + _int_range(lower, upper, why))
    n = int(value)  # type: ignore[arg-type]
    if (lower is not None and n < lower) or (upper is not None and n > upper):
        raise InputError(name, value, "must be an integer" + _int_range(lower, upper, why))
    return n


def _int_range(lower: int | None, upper: int | None, why: str) -> str:
    if lower is not None and upper is not None:
        s = f" in [{lower}, {upper}]"
    elif lower is not None:
        s = f" >= {lower}"
    elif upper is not None:
        s = f" <= {upper}"
    else:
        s = ""
    return s + (f" ({why})" if why else "")


def require_seed(name: str, value: object) -> int | None:
    """Return a random seed: ``None`` or an int in ``[0, 2**32 - 1]``.

    Parameters
    ----------
    name : str
        The parameter name.
    value : object
        ``None`` (fresh entropy) or an integer seed.

    Returns
    -------
    int or None
        The seed.

    Examples
    --------
    >>> require_seed("seed", 7)
    7
    >>> require_seed("seed", -1)
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: seed = -1 is not allowed: must be an integer in [0, 4294967295]
    """
    if value is None:
        return None
    return require_int(name, value, 0, 2**32 - 1)


def require_choice(name: str, value: str, choices: Iterable[str]) -> str:
    """Return ``value`` if it is one of ``choices``.

    Parameters
    ----------
    name : str
        The parameter name.
    value : str
        The value to check.
    choices : iterable of str
        The allowed values.

    Returns
    -------
    str
        ``value``.

    Examples
    --------
    >>> require_choice("method", "yw", ["yw", "burg"])
    'yw'
    """
    options = list(choices)
    if value not in options:
        raise InputError(name, value, "must be one of " + ", ".join(options))
    return value


def require_array(
    name: str,
    value: Any,
    *,
    ndim: int | None = None,
    shape: tuple[int | None, ...] | None = None,
    finite: bool = True,
    min_rows: int | None = None,
) -> np.ndarray:
    """Return ``value`` as a float64 array after checking its shape and values.

    Parameters
    ----------
    name : str
        The parameter name.
    value : array_like
        The data.
    ndim : int, optional
        Required number of dimensions.
    shape : tuple of int or None, optional
        Required shape; ``None`` entries match any length.
    finite : bool
        Refuse NaN and infinite entries (the message gives the first index).
    min_rows : int, optional
        Least length of the first axis.

    Returns
    -------
    numpy.ndarray
        The float64 array.

    Examples
    --------
    >>> require_array("x", [[1, 2], [3, 4]], shape=(None, 2)).dtype
    dtype('float64')
    >>> require_array("x", [1.0, float("nan")])
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: x = <array> is not allowed: must be finite (entry (1,) is nan)
    """
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError, OverflowError):
        raise InputError(name, _Opaque(), "must be an array of real numbers") from None
    if ndim is not None and a.ndim != ndim:
        raise InputError(name, _Opaque(), f"must have {ndim} dimension(s), not {a.ndim}")
    if shape is not None:
        if a.ndim != len(shape) or any(s is not None and s != t for s, t in
                                       zip(shape, a.shape, strict=True)):
            want = "(" + ", ".join("n" if s is None else str(s) for s in shape) + ")"
            raise InputError(name, _Opaque(), f"must have shape {want}, not {a.shape}")
    if min_rows is not None and (a.ndim == 0 or a.shape[0] < min_rows):
        n = 0 if a.ndim == 0 else a.shape[0]
        raise InputError(name, _Opaque(), f"must have at least {min_rows} rows, not {n}")
    if finite and not np.all(np.isfinite(a)):
        bad = tuple(int(i) for i in np.argwhere(~np.isfinite(a))[0])
        raise InputError(name, _Opaque(), f"must be finite (entry {bad} is {a[bad]})")
    return a


class _Opaque:
    """Stands for an array in a message (its values are summarised elsewhere)."""

    def __repr__(self) -> str:
        return "<array>"


def require_finite_result(what: str, values: Any, inputs: Mapping[str, object],
                          *, hint: str = "") -> Any:
    """Return ``values`` if every entry is finite, else raise :class:`NonFiniteResultError`.

    The post-condition of a computation that promises finite numbers: the
    error names the inputs, so the user sees which values took the model
    outside the range it can be evaluated in.

    Parameters
    ----------
    what : str
        What was computed (``"the Lyapunov exponents"``).
    values : array_like
        The result.
    inputs : mapping
        The inputs that determined it (named as the Python parameters).
    hint : str
        What to do about it.

    Returns
    -------
    object
        ``values`` unchanged.

    Examples
    --------
    >>> require_finite_result("the fixed point", [1.0, 2.0], {"bz": 0.1})
    [1.0, 2.0]
    >>> require_finite_result("the fixed point", [float("inf")], {"bz": 1e308})
    Traceback (most recent call last):
    ...
    symgait.errors.NonFiniteResultError: bz = 1e+308: the fixed point is not finite ...
    """
    a = np.asarray(values, dtype=complex if np.iscomplexobj(values) else float)
    if not np.all(np.isfinite(a)):
        raise NonFiniteResultError(what, inputs, hint)
    return values


def require_work(name: str, amount: float, limit: float, why: str, *,
                 value: object = None) -> float:
    """Refuse an input that asks for more than ``limit`` units of work, before it starts.

    Parameters
    ----------
    name : str
        The parameter (or parameters, ``"duration/h"``) that set the amount.
    amount : float
        The work asked for (steps, strides, grid points, ...).
    limit : float
        The largest amount allowed.
    why : str
        What the unit is (``"integration steps"``).
    value : object, optional
        The value of ``name`` to show (default: ``amount``).

    Returns
    -------
    float
        ``amount``.

    Examples
    --------
    >>> require_work("duration", 1e3, 1e8, "integration steps")
    1000.0
    >>> require_work("duration", 1e12, 1e8, "integration steps", value=1e10)
    Traceback (most recent call last):
    ...
    symgait.errors.WorkLimitError: duration = 10000000000.0 is not allowed: asks for 1e+12 ...
    """
    amount = float(amount)
    if not (math.isfinite(amount) and amount <= limit):
        shown = amount if value is None else value
        raise WorkLimitError(name, shown, f"asks for {amount:.3g} {why}, more than the limit "
                                          f"of {limit:.3g}")
    return amount
