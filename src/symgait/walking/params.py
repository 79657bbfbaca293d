"""Parameters of the walking model: the thesis's values and input validation.

No heavy imports: used by the command line before anything is derived.

Examples
--------
>>> from symgait.walking.params import WalkingParams
>>> p = WalkingParams()
>>> round(p.E, 4), round(p.steady_width_offset, 4)
(11.8936, 0.1006)
>>> WalkingParams(T=0)
Traceback (most recent call last):
...
symgait.errors.InputError: T = 0 is not allowed: must be in [0.001, 100.0] (s: a step ...
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from symgait.errors import InputError, require_positive, require_range
from symgait.walking.printed import (  # noqa: F401 - the thesis's values, re-exported
    B_Z,
    K_STABLE,
    K_UNSTABLE,
    OMEGA,
    STEP_LENGTH,
    STEP_TIME,
    STEP_WIDTH,
    W_MAX,
)

#: Physical ranges of the parameters: name -> (low, high, unit and reason).  omega and T are
#: also limited together (:data:`OMEGA_T_RANGE`).
RANGES: dict[str, tuple[float, float, str]] = {
    "omega": (1e-2, 1e3, "1/s: sqrt(g/L) of a leg between 10 micrometres and 100 km"),
    "T": (1e-3, 1e2, "s: a step between 1 ms and 100 s"),
    "b_z": (0.0, 1e3, "m: a lateral offset beyond 1 km is no walking and overflows the basins"),
    "w_max": (0.0, 1e3, "m: a step width beyond 1 km is no walking"),
    "k": (0.0, 1e6, "a positional gain beyond 1e6 is unstable by orders of magnitude"),
    "b_x": (0.0, 1e3, "m: a sagittal offset beyond 1 km is no walking"),
}
#: omega T: below, e^{omega T} - 1 keeps too few digits; above, every strip of the basins is
#: narrower than e^{-50} w_max, below what double precision resolves against the state.
OMEGA_T_RANGE = (1e-3, 50.0)


def _check(name: str, value: object) -> float:
    lo, hi, why = RANGES[name]
    if lo == 0.0:
        if name == "k":
            return require_range(name, value, 0.0, hi, lower_open=False, upper_open=False,
                                 why=why)
        return require_positive(name, value, upper=hi, why=why)
    return require_range(name, value, lo, hi, lower_open=False, upper_open=False, why=why)


@dataclass(frozen=True)
class WalkingParams:
    """Validated parameters of the walking model (the thesis's values by default).

    Parameters
    ----------
    omega : float
        Natural frequency ``sqrt(g/L)`` [1/s] (the thesis writes "Hz"), in [0.01, 1000].
    T : float
        Step time [s], in [0.001, 100]; ``omega * T`` in [0.001, 50].
    b_z : float
        Lateral offset [m], in (0, 1000].
    k : float
        Positional gain, in [0, 1e6] (stable for 0 < k < 2/(e^{omega T} - 1), (3.11)).
    w_max : float
        Largest step width [m], in (0, 1000].
    b_x : float, optional
        Sagittal offset [m] (default: the offset giving the thesis's step length 0.5 m).

    Raises
    ------
    InputError
        A value outside its range, named as the parameter, with the range and the reason.

    Examples
    --------
    >>> WalkingParams(k=0.193).k
    0.193
    >>> WalkingParams(omega=1e-308)
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: omega = 1e-308 is not allowed: must be in [0.01, 1000.0] (1/s: ...
    """

    omega: float = OMEGA
    T: float = STEP_TIME
    b_z: float = B_Z
    k: float = K_STABLE
    w_max: float = W_MAX
    b_x: float | None = None

    def __post_init__(self) -> None:
        for name in ("omega", "T", "b_z", "k", "w_max"):
            object.__setattr__(self, name, _check(name, getattr(self, name)))
        lo, hi = OMEGA_T_RANGE
        if not lo <= self.omega * self.T <= hi:
            raise InputError("omega", self.omega, f"must make omega * T in [{lo}, {hi}] "
                             f"(T = {self.T}; omega * T = {self.omega * self.T:.3g}): below, "
                             "e^{omega T} - 1 keeps too few digits; above, the basins are "
                             "narrower than double precision resolves")
        if self.b_x is None:
            object.__setattr__(self, "b_x", STEP_LENGTH / (self.E - 1))
        else:
            object.__setattr__(self, "b_x", _check("b_x", self.b_x))

    @property
    def E(self) -> float:  # noqa: N802 - the thesis's e^{omega T}
        """e^{omega T}."""
        return math.exp(self.omega * self.T)

    @property
    def steady_width_offset(self) -> float:
        """w* = b_z (e^{omega T} + 1) of the offset controller (2.17b)."""
        return self.b_z * (self.E + 1)

    def vector(self, names: tuple[str, ...]) -> list[float]:
        """The values of ``names`` (symbol names of a generated function's ``p``).

        Parameters
        ----------
        names : tuple of str
            Parameter names.

        Returns
        -------
        list of float
            Their values.

        Examples
        --------
        >>> WalkingParams().vector(("T", "w_max"))
        [0.5, 0.8]
        """
        return [float(getattr(self, n)) for n in names]

    def as_dict(self) -> dict[str, float]:
        """The parameters by name.

        Returns
        -------
        dict
            ``omega, T, b_z, k, w_max, b_x``.

        Examples
        --------
        >>> WalkingParams().as_dict()["b_z"]
        0.0078
        """
        return {n: float(getattr(self, n)) for n in ("omega", "T", "b_z", "k", "w_max", "b_x")}
