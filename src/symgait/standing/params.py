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
symgait.errors.InputError: mu = -1 is not allowed: must be > 0
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from symgait.errors import InputError, require_positive
from symgait.standing.printed import TABLE_3_3

#: Parameter names in generated-code order (the thesis's symbols).
PARAM_NAMES: tuple[str, ...] = ("m", "m_f", "g", "r", "I", "a", "b", "L_f", "mu", "c")

def rod_inertia(m: float, L: float) -> float:
    """Moment of inertia of a uniform rod of mass ``m``, length ``L`` about its centre."""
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
        Non-positive masses, lengths, g or mu; ``a`` outside ``(0, L_f)``;
        ``|c| >= L_f``.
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
        for name in ("m", "m_f", "g", "r", "I", "b", "L_f", "mu"):
            object.__setattr__(self, name, require_positive(name, getattr(self, name)))
        a = float(self.a)
        if not (np.isfinite(a) and 0.0 < a < self.L_f):
            raise InputError("a", self.a, f"must be in (0, L_f) = (0, {self.L_f})")
        object.__setattr__(self, "a", a)
        c = self.L_f / 2 - a if self.c is None else float(self.c)
        if not (np.isfinite(c) and abs(c) < self.L_f):
            raise InputError("c", self.c, f"must be finite with |c| < L_f = {self.L_f}")
        object.__setattr__(self, "c", c)

    @classmethod
    def table33(cls, **overrides: float) -> StandingParams:
        """Table 3.3 as printed, with ``I = m L^2 / 12`` (L = 1.71 m) and overrides.

        ``c`` follows ``L_f/2 - a`` unless given, also when ``L_f`` or ``a``
        are overridden.
        """
        base = {k: TABLE_3_3[k] for k in ("m", "m_f", "g", "r", "a", "b", "L_f", "mu")}
        base["I"] = rod_inertia(TABLE_3_3["m"], TABLE_3_3["L"])
        base.update(overrides)
        return cls(**base)

    @classmethod
    def anthropometric(cls, H: float = 1.78, mass: float = 80.0, mu: float = 0.5,
                       g: float = 9.80) -> StandingParams:
        """Table 3.3's fractions of body height and mass, unrounded.

        Examples
        --------
        >>> p = StandingParams.anthropometric()
        >>> round(p.r, 4), round(p.L_f, 5)
        (1.0235, 0.27056)
        """
        H = require_positive("H", H)
        mass = require_positive("mass", mass)
        m_f = 2 * 0.0145 * mass
        m = mass - m_f
        L_f = 0.152 * H
        b = 0.039 * H
        return cls(m=m, m_f=m_f, g=g, r=0.575 * H, I=rod_inertia(m, H - b), a=0.19 * L_f,
                   b=b, L_f=L_f, mu=mu)

    def replace(self, **changes: float) -> StandingParams:
        """A copy with some parameters changed (``c`` re-derived unless given)."""
        data = dataclasses.asdict(self)
        if "c" not in changes and ("L_f" in changes or "a" in changes):
            data["c"] = None
        data.update(changes)
        return StandingParams(**data)

    def vector(self) -> np.ndarray:
        """Parameters in generated-code order ``m m_f g r I a b L_f mu c``."""
        return np.array([getattr(self, n) for n in PARAM_NAMES], dtype=float)

    def as_dict(self) -> dict[str, float]:
        """Parameters by thesis symbol."""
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

    Examples
    --------
    >>> parse_param_overrides(["mu=0.3", "L_f=0.25"])
    {'mu': 0.3, 'L_f': 0.25}
    """
    out: dict[str, float] = {}
    for item in items or []:
        name, sep, value = item.partition("=")
        name = name.strip()
        if not sep or name not in PARAM_NAMES:
            raise InputError("--param", item, "must be NAME=VALUE with NAME in "
                             + " ".join(PARAM_NAMES))
        try:
            out[name] = float(value)
        except ValueError:
            raise InputError(f"--param {name}", value, "must be a real number") from None
    return out
