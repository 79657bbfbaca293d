"""Physical parameters of the standing biped (Table 3.3 of seed 001).

The moment of inertia ``I`` is not in Table 3.3.  Appendix A prints
theta_tilde = 0.52 deg for Table 3.3, and (A5) ties theta_tilde to I: a
uniform rod of the pendulum length L = H - b about its centre,
``I = m L**2 / 12`` (18.93 kg m^2), reproduces 0.520 deg from the
anthropometric fractions of Table 3.3 (0.526 deg from its rounded values),
and is the documented default.  ``docs/standing.md`` gives the sensitivity.

Examples
--------
>>> p = StandingParams.table33()
>>> round(p.I, 3), p.c
(18.929, 0.085)
>>> StandingParams.table33(mu=-1)
Traceback (most recent call last):
...
symgait.errors.InputError: mu = -1 is not allowed: must be in [0.001, 100.0] (a friction ...
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from symgait.errors import InputError, require_positive, require_range
from symgait.standing.printed import TABLE_3_3

#: Parameter names in generated-code order (the thesis's symbols).
PARAM_NAMES: tuple[str, ...] = ("m", "m_f", "g", "r", "I", "a", "b", "L_f", "mu", "c")

#: Physical ranges of the parameters: name -> (low, high, unit and reason).  Beyond them the
#: model is no standing biped, and its squared terms (m^2 r^2 g, M thetadot^2) leave the range
#: in which the bounds keep their digits.
RANGES: dict[str, tuple[float, float, str]] = {
    "m": (1e-3, 1e5, "kg: a body between a gram and 100 tonnes"),
    "m_f": (1e-4, 1e5, "kg: a foot between 0.1 g and 100 tonnes"),
    "g": (1e-2, 1e3, "m/s^2: from a small asteroid to 100 g"),
    "r": (1e-3, 1e2, "m: the ankle-to-centre-of-mass distance of a body of 1 mm to 100 m"),
    "I": (1e-9, 1e9, "kg m^2"),
    "b": (1e-4, 1e2, "m: the ankle height"),
    "L_f": (1e-3, 1e2, "m: the foot length"),
    "mu": (1e-3, 1e2, "a friction coefficient"),
}
#: The largest angular velocity accepted [rad/s]: over 1500 turns a second is no standing,
#: and the squared velocity terms would swamp every other term of the bounds.
THETADOT_MAX = 1e4


def rod_inertia(m: float, L: float) -> float:  # noqa: N803
    """Moment of inertia of a uniform rod of mass ``m``, length ``L`` about its centre.

    Parameters
    ----------
    m : float
        Mass [kg].
    L : float
        Length [m].

    Returns
    -------
    float
        ``m L^2 / 12`` [kg m^2].

    Examples
    --------
    >>> rod_inertia(12.0, 1.0)
    1.0
    """
    return m * L**2 / 12.0


@dataclass(frozen=True)
class StandingParams:
    """Parameters of the pendulum on a free foot-link.

    Parameters
    ----------
    m : float
        Pendulum (body) mass [kg].
    m_f : float
        Foot-link mass [kg].
    g : float
        Gravity [m/s^2].
    r : float
        Ankle to pendulum centre of mass [m].
    I : float
        Pendulum moment of inertia about its centre of mass [kg m^2].
    a : float
        Horizontal ankle-to-heel distance [m], ``0 < a < L_f``.
    b : float
        Ankle height [m].
    L_f : float
        Foot-link length [m].
    mu : float
        Static friction coefficient.
    c : float, optional
        Horizontal ankle to foot-centre-of-mass distance [m]; default
        ``L_f/2 - a`` (positive towards the toe).

    Raises
    ------
    InputError
        A value outside its physical range (:data:`RANGES`, named as the parameter with
        the range and the reason); ``a`` outside ``(0, L_f)``; ``|c| >= L_f``.

    Examples
    --------
    >>> StandingParams(mu=0.3).mu
    0.3
    >>> StandingParams(m=1e308)
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: m = 1e+308 is not allowed: must be in [0.001, 100000.0] (kg: ...
    """

    m: float = 77.68
    m_f: float = 2.32
    g: float = 9.80
    r: float = 1.02
    I: float = field(default=rod_inertia(77.68, 1.71))
    a: float = 0.05
    b: float = 0.07
    L_f: float = 0.27
    mu: float = 0.5
    c: float | None = None

    def __post_init__(self) -> None:
        for name, (lo, hi, why) in RANGES.items():
            object.__setattr__(self, name, require_range(name, getattr(self, name), lo, hi,
                                                         lower_open=False, upper_open=False,
                                                         why=why))
        a = require_range("a", self.a, 0.0, self.L_f,
                          why=f"m: the ankle lies on the foot, 0 < a < L_f = {self.L_f}")
        object.__setattr__(self, "a", a)
        if self.c is None:
            c = self.L_f / 2 - a
        else:
            c = require_range("c", self.c, -self.L_f, self.L_f,
                              why=f"m: the foot's centre of mass lies on it, |c| < L_f = "
                              f"{self.L_f}")
        object.__setattr__(self, "c", c)

    @classmethod
    def table33(cls, **overrides: float) -> StandingParams:
        """Table 3.3 as printed, with ``I = m L^2 / 12`` (L = 1.71 m) and overrides.

        ``c`` follows ``L_f/2 - a`` unless given, also when ``L_f`` or ``a``
        are overridden.

        Parameters
        ----------
        **overrides : float
            Parameters to change (``m m_f g r I a b L_f mu c``).

        Returns
        -------
        StandingParams
            The parameters.

        Examples
        --------
        >>> StandingParams.table33(mu=0.15).theta_star > StandingParams.table33().theta_star
        True
        """
        base = {k: TABLE_3_3[k] for k in ("m", "m_f", "g", "r", "a", "b", "L_f", "mu")}
        base["I"] = rod_inertia(TABLE_3_3["m"], TABLE_3_3["L"])
        base.update(overrides)
        return cls(**base)

    @classmethod
    def anthropometric(cls, H: float = 1.78, mass: float = 80.0, mu: float = 0.5,
                       g: float = 9.80) -> StandingParams:
        """Table 3.3's fractions of body height and mass, unrounded.

        Parameters
        ----------
        H : float
            Body height [m].
        mass : float
            Body mass [kg].
        mu, g : float
            Friction coefficient and gravity.

        Returns
        -------
        StandingParams
            ``m_f = 2 * 0.0145 mass``, ``r = 0.575 H``, ``L_f = 0.152 H``, ``a = 0.19 L_f``,
            ``b = 0.039 H``, ``I = m (H - b)^2 / 12``.

        Examples
        --------
        >>> p = StandingParams.anthropometric()
        >>> round(p.r, 4), round(p.L_f, 5)
        (1.0235, 0.27056)
        """
        H = require_positive("H", H, upper=1e2, why="m")
        mass = require_positive("mass", mass, upper=1e5, why="kg")
        m_f = 2 * 0.0145 * mass
        m = mass - m_f
        L_f = 0.152 * H
        b = 0.039 * H
        return cls(m=m, m_f=m_f, g=g, r=0.575 * H, I=rod_inertia(m, H - b), a=0.19 * L_f,
                   b=b, L_f=L_f, mu=mu)

    def replace(self, **changes: float) -> StandingParams:
        """A copy with some parameters changed (``c`` re-derived unless given).

        Parameters
        ----------
        **changes : float
            New values by name.

        Returns
        -------
        StandingParams
            The copy.

        Examples
        --------
        >>> StandingParams.table33().replace(L_f=0.3).c == 0.3 / 2 - 0.05
        True
        """
        data = dataclasses.asdict(self)
        if "c" not in changes and ("L_f" in changes or "a" in changes):
            data["c"] = None
        data.update(changes)
        return StandingParams(**data)

    def vector(self) -> np.ndarray:
        """Parameters in generated-code order ``m m_f g r I a b L_f mu c``.

        Returns
        -------
        numpy.ndarray
            The values.

        Examples
        --------
        >>> StandingParams.table33().vector()[:3].tolist()
        [77.68, 2.32, 9.8]
        """
        return np.array([getattr(self, n) for n in PARAM_NAMES], dtype=float)

    def as_dict(self) -> dict[str, float]:
        """Parameters by thesis symbol.

        Returns
        -------
        dict
            ``name -> value``.

        Examples
        --------
        >>> StandingParams.table33().as_dict()["mu"]
        0.5
        """
        return {n: float(getattr(self, n)) for n in PARAM_NAMES}

    @property
    def M(self) -> float:
        """Moment of inertia about the ankle, ``I + m r^2``."""
        return self.I + self.m * self.r**2

    @property
    def theta_star(self) -> float:
        """Critical angle ``arctan(1/mu)`` (3.10) [rad]."""
        return float(np.arctan(1.0 / self.mu))


def random_params(rng: np.random.Generator, n: int) -> list[StandingParams]:
    """``n`` random valid parameter sets of human-like proportions (for checks).

    Parameters
    ----------
    rng : numpy.random.Generator
        Source of the random numbers.
    n : int
        Number of parameter sets (>= 0).

    Returns
    -------
    list of StandingParams
        ``n`` sets with masses, lengths, inertia and friction drawn uniformly
        from human-like ranges (``c`` at its default ``L_f/2 - a``).

    Examples
    --------
    >>> ps = random_params(np.random.default_rng(0), 3)
    >>> len(ps), all(0 < p.a < p.L_f < p.r for p in ps)
    (3, True)
    """
    out = []
    for _ in range(n):
        L_f = rng.uniform(0.1, 0.4)
        out.append(StandingParams(
            m=rng.uniform(20, 120), m_f=rng.uniform(0.5, 5), g=rng.uniform(9.0, 10.0),
            r=rng.uniform(0.5, 1.2), I=rng.uniform(1, 30), a=rng.uniform(0.1, 0.45) * L_f,
            b=rng.uniform(0.03, 0.12), L_f=L_f, mu=rng.uniform(0.2, 1.5)))
    return out


def parse_param_overrides(items: list[str] | None) -> dict[str, float]:
    """Parse ``NAME=VALUE`` strings (``--param``) into a dict.

    Parameters
    ----------
    items : list of str or None
        The strings; each name at most once.

    Returns
    -------
    dict
        ``name -> value``.

    Raises
    ------
    InputError
        Naming ``param``: a string that is not ``NAME=VALUE`` with a known name, a value
        that is not a number, or a name given twice (the second would silently win).

    Examples
    --------
    >>> parse_param_overrides(["mu=0.3", "L_f=0.25"])
    {'mu': 0.3, 'L_f': 0.25}
    >>> parse_param_overrides(["mu=0.3", "mu=0.4"])
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: param = 'mu=0.4' is not allowed: mu is given twice ...
    """
    out: dict[str, float] = {}
    for item in items or []:
        name, sep, value = item.partition("=")
        name = name.strip()
        if not sep or name not in PARAM_NAMES:
            raise InputError("param", item, "must be NAME=VALUE with NAME in "
                             + " ".join(PARAM_NAMES))
        if name in out:
            raise InputError("param", item, f"{name} is given twice (as {out[name]:g} and "
                             f"{value.strip()}); give each parameter once")
        try:
            out[name] = float(value)
        except ValueError:
            raise InputError("param", item, f"{name} must be a real number") from None
    return out
