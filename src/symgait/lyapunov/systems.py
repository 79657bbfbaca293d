"""Chaotic maps and flows with exactly known Jacobians: the time-series validation systems.

Each :class:`System` generates a scalar series (one observed coordinate,
after a transient, optionally with Gaussian measurement noise of a given
fraction of the series' standard deviation) and knows its exact Jacobian
(maps: a closed form; flows: the right-hand side as SymPy expressions, whose
variational equations :func:`symgait.lyapunov.referees.truth_spectrum`
integrates).  The truth of a check is computed from these, never typed in.

Two groups: :data:`SUITE` (the systems the method was developed and
validated on) and :data:`HELD_OUT` (evaluated only at the end, never used to
choose a rule or a constant of :mod:`symgait.lyapunov.timeseries`).

Examples
--------
>>> s = SYSTEMS["henon"]
>>> x = s.series(5, seed=0)
>>> x.shape, s.kind, s.dim
((5,), 'map', 2)
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from symgait.errors import InputError


@dataclass(frozen=True)
class System:
    """A map or flow, its sampling and its observed coordinate.

    Attributes
    ----------
    name : str
        Key in :data:`SYSTEMS`.
    kind : str
        ``"map"`` or ``"flow"``.
    dim : int
        State dimension.
    x0 : tuple of float
        Initial state (the transient is discarded).
    dt : float
        Sampling interval of the series (1 for maps).
    observe : int
        Index of the observed coordinate.
    step : callable, optional
        Maps: ``step(X)`` for states ``X`` of shape ``(..., dim)``.
    jacobian : callable, optional
        Maps: ``jacobian(X)`` of shape ``(..., dim, dim)``.
    rhs : callable, optional
        Flows: ``rhs()`` returns ``(symbols, expressions)`` (SymPy).
    h : float
        Flows: the RK4 step (``dt`` is a whole number of steps).
    transient : float
        Discarded time (iterations for maps) before sampling.
    note : str
        Parameters and provenance.
    """

    name: str
    kind: str
    dim: int
    x0: tuple[float, ...]
    dt: float = 1.0
    observe: int = 0
    step: Callable[[np.ndarray], np.ndarray] | None = None
    jacobian: Callable[[np.ndarray], np.ndarray] | None = None
    rhs: Callable[[], tuple[Any, Any]] | None = None
    h: float = 0.0
    transient: float = 1000.0
    note: str = ""
    extra: dict = field(default_factory=dict)

    def orbit(self, n: int) -> np.ndarray:
        """``n`` states, ``dt`` apart, after the transient, shape ``(n, dim)``."""
        n = int(n)
        if n < 1:
            raise InputError("n", n, "must be >= 1")
        if self.kind == "map":
            return _map_orbit(self, n)
        return _flow_orbit(self, n)

    def series(self, n: int, noise: float = 0.0, seed: int | None = 0) -> np.ndarray:
        """Observed coordinate of :meth:`orbit`, plus measurement noise.

        ``noise`` is the standard deviation of white Gaussian noise as a
        fraction of the clean series' standard deviation (0.01 = 1 %).
        """
        x = self.orbit(n)[:, self.observe]
        if noise:
            x = x + noise * float(np.std(x)) * np.random.default_rng(seed).standard_normal(x.size)
        return x


def _map_orbit(s: System, n: int) -> np.ndarray:
    assert s.step is not None
    x = np.array(s.x0, dtype=float)
    out = np.empty((n, s.dim))
    for _ in range(int(s.transient)):
        x = s.step(x)
    for i in range(n):
        x = s.step(x)
        out[i] = x
    if not np.all(np.isfinite(out)):
        raise RuntimeError(f"{s.name}: orbit escaped")  # a system definition bug
    return out


_RK4_CACHE: dict[tuple, Any] = {}


def rk4_sampler(s: System, chunk: int = 1000) -> Any:
    """A compiled CasADi function advancing ``chunk`` samples of the flow by RK4.

    ``f(x) -> (dim, chunk)`` states; each sample is ``dt / h`` RK4 steps.
    """
    import casadi as ca

    from symgait.codegen.casadi_bridge import sympy_to_casadi
    from symgait.lyapunov.compiled import compiled

    sub = int(round(s.dt / s.h))
    key = (s.name, s.dt, s.h, chunk)
    if key in _RK4_CACHE:
        return _RK4_CACHE[key]
    syms, exprs = s.rhs()  # type: ignore[misc]
    x = ca.SX.sym("x", s.dim)
    f = ca.Function("f", [x], [ca.vertcat(*sympy_to_casadi(list(exprs), {
        v: x[i] for i, v in enumerate(syms)}))])
    h = s.dt / sub
    y = x
    for _ in range(sub):
        k1 = f(y)
        k2 = f(y + h / 2 * k1)
        k3 = f(y + h / 2 * k2)
        k4 = f(y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    one = ca.Function(f"sample_{s.name}_{sub}", [x], [y])
    fun = compiled(one.mapaccum(f"samples_{s.name}_{sub}_{chunk}", chunk))
    _RK4_CACHE[key] = fun
    return fun


def _flow_orbit(s: System, n: int) -> np.ndarray:
    chunk = 1000
    fun = rk4_sampler(s, chunk)
    x = np.array(s.x0, dtype=float)
    n_tr = int(math.ceil(s.transient / s.dt / chunk))
    for _ in range(n_tr):
        x = np.asarray(fun(x)).reshape(s.dim, chunk, order="F")[:, -1]
    blocks = []
    got = 0
    while got < n:
        b = np.asarray(fun(x)).reshape(s.dim, chunk, order="F")
        blocks.append(b.T)
        x = b[:, -1]
        got += chunk
    out = np.concatenate(blocks)[:n]
    if not np.all(np.isfinite(out)):
        raise RuntimeError(f"{s.name}: orbit escaped")  # a system definition bug
    return out


# --------------------------------------------------------------------------- maps
def _henon(a: float = 1.4, b: float = 0.3):
    def step(X):
        return np.stack([1.0 - a * X[..., 0] ** 2 + X[..., 1], b * X[..., 0]], axis=-1)

    def jac(X):
        J = np.zeros(X.shape[:-1] + (2, 2))
        J[..., 0, 0] = -2 * a * X[..., 0]
        J[..., 0, 1] = 1.0
        J[..., 1, 0] = b
        return J

    return step, jac


def _lozi(a: float = 1.7, b: float = 0.5):
    def step(X):
        return np.stack([1.0 - a * np.abs(X[..., 0]) + X[..., 1], b * X[..., 0]], axis=-1)

    def jac(X):
        J = np.zeros(X.shape[:-1] + (2, 2))
        J[..., 0, 0] = -a * np.sign(X[..., 0])
        J[..., 0, 1] = 1.0
        J[..., 1, 0] = b
        return J

    return step, jac


def _ikeda(u: float = 0.9):
    def step(X):
        x, y = X[..., 0], X[..., 1]
        t = 0.4 - 6.0 / (1.0 + x * x + y * y)
        c, s = np.cos(t), np.sin(t)
        return np.stack([1.0 + u * (x * c - y * s), u * (x * s + y * c)], axis=-1)

    def jac(X):
        x, y = X[..., 0], X[..., 1]
        r2 = 1.0 + x * x + y * y
        t = 0.4 - 6.0 / r2
        c, s = np.cos(t), np.sin(t)
        tx, ty = 12.0 * x / r2**2, 12.0 * y / r2**2
        J = np.empty(X.shape[:-1] + (2, 2))
        J[..., 0, 0] = u * (c - (x * s + y * c) * tx)
        J[..., 0, 1] = u * (-s - (x * s + y * c) * ty)
        J[..., 1, 0] = u * (s + (x * c - y * s) * tx)
        J[..., 1, 1] = u * (c + (x * c - y * s) * ty)
        return J

    return step, jac


def _tinkerbell(a: float = 0.9, b: float = -0.6013, c: float = 2.0, d: float = 0.5):
    def step(X):
        x, y = X[..., 0], X[..., 1]
        return np.stack([x * x - y * y + a * x + b * y, 2 * x * y + c * x + d * y], axis=-1)

    def jac(X):
        x, y = X[..., 0], X[..., 1]
        J = np.empty(X.shape[:-1] + (2, 2))
        J[..., 0, 0] = 2 * x + a
        J[..., 0, 1] = -2 * y + b
        J[..., 1, 0] = 2 * y + c
        J[..., 1, 1] = 2 * x + d
        return J

    return step, jac


def _holmes(a: float = 2.75, b: float = 0.2):
    """Holmes' cubic map (the Duffing map): ``x' = y, y' = -b x + a y - y^3``."""
    def step(X):
        x, y = X[..., 0], X[..., 1]
        return np.stack([y, -b * x + a * y - y**3], axis=-1)

    def jac(X):
        y = X[..., 1]
        J = np.zeros(X.shape[:-1] + (2, 2))
        J[..., 0, 1] = 1.0
        J[..., 1, 0] = -b
        J[..., 1, 1] = a - 3 * y * y
        return J

    return step, jac


def _logistic(r: float = 4.0):
    def step(X):
        return r * X * (1.0 - X)

    def jac(X):
        return (r * (1.0 - 2.0 * X))[..., None]

    return step, jac


def _delayed_logistic(a: float = 2.27):
    """``x' = a x (1 - y), y' = x`` (Maynard Smith's delayed logistic map)."""
    def step(X):
        x, y = X[..., 0], X[..., 1]
        return np.stack([a * x * (1.0 - y), x], axis=-1)

    def jac(X):
        x, y = X[..., 0], X[..., 1]
        J = np.zeros(X.shape[:-1] + (2, 2))
        J[..., 0, 0] = a * (1.0 - y)
        J[..., 0, 1] = -a * x
        J[..., 1, 0] = 1.0
        return J

    return step, jac


def _burgers(a: float = 0.75, b: float = 1.75):
    """Burgers' map ``x' = a x - y^2, y' = b y + x y``."""
    def step(X):
        x, y = X[..., 0], X[..., 1]
        return np.stack([a * x - y * y, b * y + x * y], axis=-1)

    def jac(X):
        x, y = X[..., 0], X[..., 1]
        J = np.empty(X.shape[:-1] + (2, 2))
        J[..., 0, 0] = a
        J[..., 0, 1] = -2 * y
        J[..., 1, 0] = y
        J[..., 1, 1] = b + x
        return J

    return step, jac


def _tent(mu: float = 1.9):
    def step(X):
        return mu * np.minimum(X, 1.0 - X)

    def jac(X):
        return np.where(X < 0.5, mu, -mu)[..., None]

    return step, jac


def _map(name: str, maker: Callable, x0: tuple, note: str, dim: int = 2,
         observe: int = 0, **kw: float) -> System:
    step, jac = maker(**kw)
    return System(name, "map", dim, x0, 1.0, observe, step, jac, note=note, extra=dict(kw))


# --------------------------------------------------------------------------- flows
def _sym(n: int):
    import sympy as sp

    return sp.symbols(" ".join(f"u{i}" for i in range(n)), real=True)


def _lorenz():
    import sympy as sp

    x, y, z = _sym(3)
    return (x, y, z), (10 * (y - x), x * (28 - z) - y, x * y - sp.Rational(8, 3) * z)


def _rossler():
    import sympy as sp

    x, y, z = _sym(3)
    a = sp.Rational(1, 5)
    return (x, y, z), (-y - z, x + a * y, a + z * (x - sp.Rational(57, 10)))


def _chua():
    """Chua's circuit (dimensionless, double scroll): alpha 15.6, beta 28, m0 -8/7, m1 -5/7."""
    import sympy as sp

    x, y, z = _sym(3)
    al, be = sp.Rational(156, 10), sp.Integer(28)
    m0, m1 = sp.Rational(-8, 7), sp.Rational(-5, 7)
    g = m1 * x + (m0 - m1) / 2 * (sp.Abs(x + 1) - sp.Abs(x - 1))
    return (x, y, z), (al * (y - x - g), x - y + z, -be * y)


def _chen():
    x, y, z = _sym(3)
    return (x, y, z), (35 * (y - x), (28 - 35) * x - x * z + 28 * y, x * y - 3 * z)


def _halvorsen():
    import sympy as sp

    x, y, z = _sym(3)
    a = sp.Rational(127, 100)
    return (x, y, z), (-a * x - 4 * y - 4 * z - y * y, -a * y - 4 * z - 4 * x - z * z,
                       -a * z - 4 * x - 4 * y - x * x)


def _thomas():
    import sympy as sp

    x, y, z = _sym(3)
    b = sp.Rational(18, 100)
    return (x, y, z), (sp.sin(y) - b * x, sp.sin(z) - b * y, sp.sin(x) - b * z)


def _sprott_b():
    x, y, z = _sym(3)
    return (x, y, z), (y * z, x - y, 1 - x * y)


def _flow(name: str, rhs: Callable, x0: tuple, dt: float, h: float, transient: float,
          note: str, observe: int = 0) -> System:
    return System(name, "flow", 3, x0, dt, observe, rhs=rhs, h=h, transient=transient,
                  note=note)


def _build() -> dict[str, System]:
    s = [
        _map("henon", _henon, (0.1, 0.1), "Henon map a = 1.4, b = 0.3, x observed", a=1.4, b=0.3),
        _map("lozi", _lozi, (0.1, 0.1), "Lozi map a = 1.7, b = 0.5, x observed", a=1.7, b=0.5),
        _map("ikeda", _ikeda, (0.1, 0.1), "Ikeda map u = 0.9, x observed", u=0.9),
        _map("tinkerbell", _tinkerbell, (-0.72, -0.64), "Tinkerbell map a = 0.9, "
             "b = -0.6013, c = 2, d = 0.5, x observed", a=0.9, b=-0.6013, c=2.0, d=0.5),
        _map("holmes", _holmes, (0.1, 0.1), "Holmes cubic (Duffing) map a = 2.75, b = 0.2, "
             "y observed", observe=1, a=2.75, b=0.2),
        _map("logistic", _logistic, (0.3,), "logistic map r = 4", dim=1, r=4.0),
        _flow("lorenz", _lorenz, (1.0, 1.0, 20.0), 0.01, 0.005, 50.0,
              "Lorenz sigma 10, rho 28, beta 8/3, x observed, dt 0.01"),
        _flow("rossler", _rossler, (1.0, 1.0, 0.0), 0.1, 0.01, 200.0,
              "Roessler a = b = 0.2, c = 5.7, x observed, dt 0.1"),
        _flow("chua", _chua, (0.7, 0.0, 0.0), 0.05, 0.005, 200.0,
              "Chua's circuit alpha 15.6, beta 28, m0 -8/7, m1 -5/7 (double scroll), "
              "x observed, dt 0.05"),
        # held out: never used to choose a rule or constant of the method
        _map("delayed_logistic", _delayed_logistic, (0.6, 0.6),
             "delayed logistic map a = 2.27, x observed", a=2.27),
        _map("burgers", _burgers, (-0.1, 0.1), "Burgers map a = 0.75, b = 1.75, x observed",
             a=0.75, b=1.75),
        _map("tent", _tent, (0.3,), "tent map mu = 1.9", dim=1, mu=1.9),
        _flow("chen", _chen, (-10.0, 0.0, 37.0), 0.005, 0.001, 50.0,
              "Chen a = 35, b = 3, c = 28, x observed, dt 0.005"),
        _flow("halvorsen", _halvorsen, (-5.0, 0.0, 0.0), 0.02, 0.004, 100.0,
              "Halvorsen a = 1.27, x observed, dt 0.02"),
        _flow("thomas", _thomas, (0.1, 0.0, 0.0), 0.2, 0.02, 500.0,
              "Thomas b = 0.18, x observed, dt 0.2"),
        _flow("sprott_b", _sprott_b, (0.1, 0.1, 0.1), 0.05, 0.01, 200.0,
              "Sprott B, x observed, dt 0.05"),
    ]
    return {v.name: v for v in s}


SYSTEMS: dict[str, System] = _build()
SUITE = ("henon", "lozi", "ikeda", "tinkerbell", "holmes", "logistic", "lorenz", "rossler",
         "chua")
HELD_OUT = tuple(k for k in SYSTEMS if k not in SUITE)


def ar2_series(n: int, r: float = 0.9, theta: float = math.pi / 5, noise: float = 0.05,
               seed: int | None = 0) -> np.ndarray:
    """A stable AR(2) process with complex roots ``r e^{+-i theta}``, plus measurement noise.

    ``x_t = 2 r cos(theta) x_{t-1} - r^2 x_{t-2} + e_t`` (unit Gaussian
    innovations, 500 samples of burn-in), then white Gaussian noise of
    ``noise`` times the standard deviation.  Its exponents are ``ln r``
    (twice); it is stochastic, not chaotic.

    Examples
    --------
    >>> x = ar2_series(1000)
    >>> x.shape
    (1000,)
    """
    from scipy.signal import lfilter

    rng = np.random.default_rng(seed)
    e = rng.standard_normal(int(n) + 500)
    x = lfilter([1.0], [1.0, -2.0 * r * math.cos(theta), r * r], e)[500:]
    return x + noise * float(np.std(x)) * rng.standard_normal(x.size)
