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
    extra : dict
        The map's parameters.
    measure : callable, optional
        The observable ``measure(states) -> series`` (default: the
        coordinate ``observe``).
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
    measure: Callable[[np.ndarray], np.ndarray] | None = None

    def orbit(self, n: int) -> np.ndarray:
        """``n`` states, ``dt`` apart, after the transient, shape ``(n, dim)``.

        Parameters
        ----------
        n : int
            Number of states, >= 1.

        Returns
        -------
        numpy.ndarray, shape (n, dim)

        Raises
        ------
        InputError
            ``n`` < 1.

        Examples
        --------
        >>> SYSTEMS["henon"].orbit(3).shape
        (3, 2)
        """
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

        Parameters
        ----------
        n : int
            Number of samples, >= 1.
        noise : float, optional
            Relative noise level (default 0: none).
        seed : int or None, optional
            Seed of the noise (default 0).

        Returns
        -------
        numpy.ndarray, shape (n,)

        Examples
        --------
        >>> SYSTEMS["henon"].series(5, noise=0.01).shape
        (5,)
        """
        states = self.orbit(n)
        x = states[:, self.observe] if self.measure is None else self.measure(states)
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

    Parameters
    ----------
    s : System
        A flow (``kind == "flow"``) with ``rhs``, ``dt`` and ``h``.
    chunk : int, optional
        Samples per call (default 1000).

    Returns
    -------
    callable
        Compiled CasADi function ``f(x0) -> (dim, chunk)``; cached per
        ``(name, dt, h, chunk)`` in the process.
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


def _kaplan_yorke(alpha: float = 0.2):
    """``x' = 3 x mod 1, y' = alpha y + cos(4 pi x)`` (Kaplan and Yorke 1979 use 2 x mod 1,
    which collapses to 0 in binary floating point)."""
    def step(X):
        x, y = X[..., 0], X[..., 1]
        return np.stack([np.mod(3.0 * x, 1.0), alpha * y + np.cos(4 * np.pi * x)], axis=-1)

    def jac(X):
        J = np.zeros(X.shape[:-1] + (2, 2))
        J[..., 0, 0] = 3.0
        J[..., 1, 0] = -4 * np.pi * np.sin(4 * np.pi * X[..., 0])
        J[..., 1, 1] = alpha
        return J

    return step, jac


def _zaslavsky(eps: float = 0.3, nu: float = 400.0 / 3.0, gamma: float = 3.0):
    """Zaslavsky's dissipative web map: ``x' = x + nu (1 + mu y) + eps nu mu cos(2 pi x)``
    (mod 1), ``y' = e^-gamma (y + eps cos(2 pi x))``, ``mu = (1 - e^-gamma) / gamma``."""
    mu = (1.0 - math.exp(-gamma)) / gamma
    r = math.exp(-gamma)

    def step(X):
        x, y = X[..., 0], X[..., 1]
        c = np.cos(2 * np.pi * x)
        return np.stack([np.mod(x + nu * (1.0 + mu * y) + eps * nu * mu * c, 1.0),
                         r * (y + eps * c)], axis=-1)

    def jac(X):
        s = np.sin(2 * np.pi * X[..., 0])
        J = np.empty(X.shape[:-1] + (2, 2))
        J[..., 0, 0] = 1.0 - 2 * np.pi * eps * nu * mu * s
        J[..., 0, 1] = nu * mu
        J[..., 1, 0] = -2 * np.pi * eps * r * s
        J[..., 1, 1] = r
        return J

    return step, jac


def _gingerbreadman():
    """``x' = 1 - y + |x|, y' = x`` (Devaney 1984; area-preserving, piecewise linear)."""
    def step(X):
        x, y = X[..., 0], X[..., 1]
        return np.stack([1.0 - y + np.abs(x), x], axis=-1)

    def jac(X):
        J = np.zeros(X.shape[:-1] + (2, 2))
        J[..., 0, 0] = np.sign(X[..., 0])
        J[..., 0, 1] = -1.0
        J[..., 1, 0] = 1.0
        return J

    return step, jac


def _standard(k: float = 6.0):
    """Chirikov's standard map ``p' = p + k sin(theta), theta' = theta + p'`` on the torus
    (area-preserving: lambda_2 = -lambda_1)."""
    two_pi = 2 * np.pi

    def step(X):
        th, p = X[..., 0], X[..., 1]
        p2 = np.mod(p + k * np.sin(th), two_pi)
        return np.stack([np.mod(th + p2, two_pi), p2], axis=-1)

    def jac(X):
        c = k * np.cos(X[..., 0])
        J = np.empty(X.shape[:-1] + (2, 2))
        J[..., 0, 0] = 1.0 + c
        J[..., 0, 1] = 1.0
        J[..., 1, 0] = c
        J[..., 1, 1] = 1.0
        return J

    return step, jac


def _sin_shifted(X: np.ndarray) -> np.ndarray:
    """``sin(theta + 1)``: a smooth observable of an angle without the symmetry of ``cos``."""
    return np.sin(X[:, 0] + 1.0)


def _generalized_henon(a: float = 1.76, b: float = 0.1):
    """Baier and Klein's generalized Henon map ``x' = a - y^2 - b z, y' = x, z' = y``
    (hyperchaotic: two positive exponents)."""
    def step(X):
        x, y, z = X[..., 0], X[..., 1], X[..., 2]
        return np.stack([a - y * y - b * z, x, y], axis=-1)

    def jac(X):
        J = np.zeros(X.shape[:-1] + (3, 3))
        J[..., 0, 1] = -2 * X[..., 1]
        J[..., 0, 2] = -b
        J[..., 1, 0] = 1.0
        J[..., 2, 1] = 1.0
        return J

    return step, jac


def _gauss(alpha: float = 6.2, beta: float = -0.5):
    """The Gauss (mouse) map ``x' = exp(-alpha x^2) + beta``."""
    def step(X):
        return np.exp(-alpha * X * X) + beta

    def jac(X):
        return (-2.0 * alpha * X * np.exp(-alpha * X * X))[..., None]

    return step, jac


def _chebyshev3():
    """The cubic Chebyshev map ``x' = 4 x^3 - 3 x`` on [-1, 1] (exponent ln 3)."""
    def step(X):
        return np.clip(4.0 * X**3 - 3.0 * X, -1.0, 1.0)

    def jac(X):
        return (12.0 * X * X - 3.0)[..., None]

    return step, jac


def _ricker(r: float = 3.0):
    """Ricker's population map ``x' = x exp(r (1 - x))``."""
    def step(X):
        return X * np.exp(r * (1.0 - X))

    def jac(X):
        return ((1.0 - r * X) * np.exp(r * (1.0 - X)))[..., None]

    return step, jac


def _sine(mu: float = 0.99):
    """The sine map ``x' = mu sin(pi x)`` on [0, 1]."""
    def step(X):
        return mu * np.sin(np.pi * X)

    def jac(X):
        return (mu * np.pi * np.cos(np.pi * X))[..., None]

    return step, jac


def _map(name: str, maker: Callable, x0: tuple, note: str, dim: int = 2,
         observe: int = 0, measure: Callable | None = None, **kw: float) -> System:
    step, jac = maker(**kw)
    return System(name, "map", dim, x0, 1.0, observe, step, jac, note=note, extra=dict(kw),
                  measure=measure)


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


def _lorenz84():
    """Lorenz's 1984 Hadley-circulation model, a = 1/4, b = 4, F = 8, G = 1."""
    import sympy as sp

    x, y, z = _sym(3)
    a, b, F, G = sp.Rational(1, 4), sp.Integer(4), sp.Integer(8), sp.Integer(1)
    return (x, y, z), (-y * y - z * z - a * x + a * F, x * y - b * x * z - y + G,
                       b * x * y + x * z - z)


def _rabinovich_fabrikant():
    """Rabinovich-Fabrikant, alpha = 1.1, gamma = 0.87."""
    import sympy as sp

    x, y, z = _sym(3)
    al, ga = sp.Rational(11, 10), sp.Rational(87, 100)
    return (x, y, z), (y * (z - 1 + x * x) + ga * x, x * (3 * z + 1 - x * x) + ga * y,
                       -2 * z * (al + x * y))


def _moore_spiegel():
    """Moore-Spiegel oscillator, T = 6, R = 20."""
    x, y, z = _sym(3)
    return (x, y, z), (y, z, -z - (6 - 20 + 20 * x * x) * y - 6 * x)


def _arneodo():
    """Arneodo's jerk flow: third derivative of x = 5.5 x - 3.5 x' - x'' - x^3."""
    import sympy as sp

    x, y, z = _sym(3)
    return (x, y, z), (y, z, sp.Rational(11, 2) * x - sp.Rational(7, 2) * y - z - x**3)


def _genesio_tesi():
    """Genesio-Tesi jerk flow: third derivative of x = -x - 1.1 x' - 0.44 x'' + x^2."""
    import sympy as sp

    x, y, z = _sym(3)
    return (x, y, z), (y, z, -x - sp.Rational(11, 10) * y - sp.Rational(11, 25) * z + x * x)


def _sprott_f():
    import sympy as sp

    x, y, z = _sym(3)
    return (x, y, z), (y + z, -x + sp.Rational(1, 2) * y, x * x - z)


def _duffing_forced():
    """Forced Duffing oscillator as an autonomous flow with its phase:
    ``x' = y, y' = x - x^3 - 0.3 y + 0.5 cos(phi), phi' = 1.2`` (phi grows without bound)."""
    import sympy as sp

    x, y, ph = _sym(3)
    return (x, y, ph), (y, x - x**3 - sp.Rational(3, 10) * y + sp.Rational(1, 2) * sp.cos(ph),
                        sp.Rational(6, 5))


def _lu():
    """Lu and Chen's system a = 36, b = 3, c = 20."""
    x, y, z = _sym(3)
    return (x, y, z), (36 * (y - x), -x * z + 20 * y, x * y - 3 * z)


def _rucklidge():
    """Rucklidge's convection model kappa = 2, lambda = 6.7."""
    import sympy as sp

    x, y, z = _sym(3)
    return (x, y, z), (-2 * x + sp.Rational(67, 10) * y - y * z, x, -z + y * y)


def _shimizu_morioka():
    """Shimizu-Morioka a = 0.75, b = 0.45."""
    import sympy as sp

    x, y, z = _sym(3)
    return (x, y, z), (y, x - sp.Rational(3, 4) * y - x * z, -sp.Rational(9, 20) * z + x * x)


def _sprott_d():
    x, y, z = _sym(3)
    return (x, y, z), (-y, x + z, x * z + 3 * y * y)


def _lorenz_rho(rho: float):
    def rhs():
        import sympy as sp

        x, y, z = _sym(3)
        return (x, y, z), (10 * (y - x), x * (sp.Float(rho) - z) - y,
                           x * y - sp.Rational(8, 3) * z)

    return rhs


def _rossler_c(c: float):
    def rhs():
        import sympy as sp

        x, y, z = _sym(3)
        a = sp.Rational(1, 5)
        return (x, y, z), (-y - z, x + a * y, a + z * (x - sp.Float(c)))

    return rhs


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
        # the second held-out set (defined before the method was run on any of them)
        _map("kaplan_yorke", _kaplan_yorke, (0.3, 0.1), "Kaplan-Yorke-type map "
             "x' = 3 x mod 1, y' = 0.2 y + cos(4 pi x), y observed (3x: 2x mod 1 collapses to 0 "
             "in binary floating point)", observe=1, alpha=0.2),
        _map("zaslavsky", _zaslavsky, (0.1, 0.1), "Zaslavsky's dissipative map eps 0.3, "
             "nu 400/3, Gamma 3, y observed", observe=1, eps=0.3, nu=400.0 / 3.0, gamma=3.0),
        _map("gingerbreadman", _gingerbreadman, (-0.1, 0.0), "gingerbreadman map, chaotic "
             "sea from (-0.1, 0), x observed"),
        _map("standard", _standard, (0.5, 0.5), "standard map k = 6 (chaotic sea), "
             "sin(theta + 1) observed", measure=_sin_shifted, k=6.0),
        _map("generalized_henon", _generalized_henon, (0.1, 0.1, 0.1), "generalized Henon "
             "map (Baier and Klein 1990) a = 1.76, b = 0.1, x observed", dim=3, a=1.76, b=0.1),
        _flow("lorenz84", _lorenz84, (1.0, 1.0, 1.0), DT2["lorenz84"], H2["lorenz84"], 500.0,
              "Lorenz-84 a = 1/4, b = 4, F = 8, G = 1, x observed"),
        _flow("rabinovich_fabrikant", _rabinovich_fabrikant, (-1.0, 0.0, 0.5),
              DT2["rabinovich_fabrikant"], H2["rabinovich_fabrikant"], 500.0,
              "Rabinovich-Fabrikant alpha 1.1, gamma 0.87, x observed"),
        _flow("moore_spiegel", _moore_spiegel, (0.1, 0.0, 0.0), DT2["moore_spiegel"],
              H2["moore_spiegel"], 500.0, "Moore-Spiegel T 6, R 20, x observed"),
        _flow("arneodo", _arneodo, (0.2, 0.2, 0.2), DT2["arneodo"], H2["arneodo"], 500.0,
              "Arneodo a = -5.5, b = 3.5, d = -1, x observed"),
        _flow("genesio_tesi", _genesio_tesi, (0.1, 0.1, 0.1), DT2["genesio_tesi"],
              H2["genesio_tesi"], 500.0, "Genesio-Tesi a = 0.44, b = 1.1, c = 1, x observed"),
        _flow("sprott_f", _sprott_f, (0.1, 0.1, 0.1), DT2["sprott_f"], H2["sprott_f"], 500.0,
              "Sprott F, x observed"),
        _flow("duffing", _duffing_forced, (1.0, 0.0, 0.0), DT2["duffing"], H2["duffing"], 500.0,
              "forced Duffing delta 0.3, gamma 0.5, omega 1.2 with its phase, x observed"),
        # the third held-out set (this phase; defined before the method was run on it)
        _map("gauss", _gauss, (0.1,), "Gauss map alpha 6.2, beta -0.5", dim=1, alpha=6.2,
             beta=-0.5),
        _map("chebyshev3", _chebyshev3, (0.3,), "cubic Chebyshev map 4 x^3 - 3 x", dim=1),
        # the fourth held-out set (this phase, after the precision warning; defined, with dt
        # = the mean spacing of the observed coordinate's maxima / 50 rounded down to 1-2-5
        # and h = dt / 10, before the method was run on it)
        _map("ricker", _ricker, (0.5,), "Ricker map r = 3", dim=1, r=3.0),
        _map("sine", _sine, (0.3,), "sine map mu = 0.99", dim=1, mu=0.99),
        _flow("lu", _lu, (1.0, 1.0, 1.0), 0.01, 0.001, 100.0, "Lu a = 36, b = 3, c = 20, "
              "x observed, dt 0.01"),
        _flow("rucklidge", _rucklidge, (1.0, 0.0, 4.5), 0.05, 0.005, 200.0,
              "Rucklidge kappa 2, lambda 6.7, x observed, dt 0.05"),
        _flow("shimizu_morioka", _shimizu_morioka, (0.1, 0.0, 0.0), 0.2, 0.02, 500.0,
              "Shimizu-Morioka a = 0.75, b = 0.45, x observed, dt 0.2"),
        _flow("sprott_d", _sprott_d, (0.1, 0.1, 0.1), 0.1, 0.01, 500.0,
              "Sprott D, x observed, dt 0.1"),
    ]
    s += random_draws() + random_draws_2()
    return {v.name: v for v in s}


def random_draws_2(count: int = 2, seed: int | None = None) -> list[System]:
    """Random parameters of the fourth set: Lorenz rho ~ U(25, 45) (dt 0.01), Roessler
    c ~ U(5, 7) (dt 0.1), delayed logistic a ~ U(2.2, 2.27) (``<family>_r<i>``).

    Parameters
    ----------
    count : int, optional
        Draws per family (default 2).
    seed : int or None, optional
        Seed of the draws (None: ``RANDOM_SEED + 1``).

    Returns
    -------
    list of System
        ``3 count`` systems, the three families in turn.

    Examples
    --------
    >>> [s.name for s in random_draws_2(1)]
    ['lorenz_r0', 'rossler_r0', 'delayed_logistic_r0']
    """
    rng = np.random.default_rng(RANDOM_SEED + 1 if seed is None else seed)
    out = []
    for i in range(count):
        rho = round(float(rng.uniform(25.0, 45.0)), 3)
        out.append(_flow(f"lorenz_r{i}", _lorenz_rho(rho), (1.0, 1.0, 20.0), 0.01, 0.005, 50.0,
                         f"Lorenz sigma 10, beta 8/3, random rho = {rho}, x observed, dt 0.01"))
        c = round(float(rng.uniform(5.0, 7.0)), 3)
        out.append(_flow(f"rossler_r{i}", _rossler_c(c), (1.0, 1.0, 0.0), 0.1, 0.01, 200.0,
                         f"Roessler a = b = 0.2, random c = {c}, x observed, dt 0.1"))
        a = round(float(rng.uniform(2.2, 2.27)), 4)
        out.append(_map(f"delayed_logistic_r{i}", _delayed_logistic, (0.6, 0.6),
                        f"delayed logistic map, random a = {a}, x observed", a=a))
    return out


RANDOM_SEED = 20261216
"""Seed of :func:`random_draws` (fixed: the draws are part of the definition of the checks)."""
RANDOM_FAMILIES = {"henon": (_henon, (0.1, 0.1), {"a": (1.25, 1.40), "b": (0.20, 0.30)}),
                   "ikeda": (_ikeda, (0.1, 0.1), {"u": (0.80, 0.95)}),
                   "lozi": (_lozi, (0.1, 0.1), {"a": (1.60, 1.75), "b": (0.40, 0.50)})}
"""Families and uniform parameter ranges of :func:`random_draws` (chosen before any draw)."""


def random_draws(count: int = 2, seed: int = RANDOM_SEED) -> list[System]:
    """``count`` random parameter sets of each of :data:`RANDOM_FAMILIES` (``<family>_r<i>``).

    A draw may land in a periodic window: the truth (computed in the check)
    then has lambda_1 <= 0 and the method must not call the series chaotic.

    Parameters
    ----------
    count : int, optional
        Draws per family (default 2).
    seed : int, optional
        Seed of the draws (default :data:`RANDOM_SEED`).

    Returns
    -------
    list of System
        ``count`` systems per family, family by family.

    Examples
    --------
    >>> [s.name for s in random_draws(1)]
    ['henon_r0', 'ikeda_r0', 'lozi_r0']
    """
    rng = np.random.default_rng(seed)
    out = []
    for fam, (maker, x0, ranges) in RANDOM_FAMILIES.items():
        for i in range(count):
            kw = {k: round(float(rng.uniform(lo, hi)), 4) for k, (lo, hi) in ranges.items()}
            note = f"{fam} map, random draw {i}: " + ", ".join(f"{k} = {v}" for k, v in
                                                                kw.items()) + ", x observed"
            out.append(_map(f"{fam}_r{i}", maker, x0, note, **kw))
    return out


DT2 = {"lorenz84": 0.1, "rabinovich_fabrikant": 0.05, "moore_spiegel": 0.05, "arneodo": 0.1,
       "genesio_tesi": 0.1, "sprott_f": 0.1, "duffing": 0.1}
"""Sampling intervals of the second held-out flows: about 50 samples per mean oscillation
(the mean spacing of the observed coordinate's turning points), fixed from the orbits alone."""
H2 = {"lorenz84": 0.01, "rabinovich_fabrikant": 0.001, "moore_spiegel": 0.005, "arneodo": 0.01,
      "genesio_tesi": 0.01, "sprott_f": 0.01, "duffing": 0.01}
"""Their RK4 steps (the truth's step too)."""

SYSTEMS: dict[str, System] = _build()
SUITE = ("henon", "lozi", "ikeda", "tinkerbell", "holmes", "logistic", "lorenz", "rossler",
         "chua")
HELD_OUT = ("delayed_logistic", "burgers", "tent", "chen", "halvorsen", "thomas", "sprott_b")
"""The first held-out set (phases 1-2)."""
HELD_OUT_2 = ("kaplan_yorke", "zaslavsky", "gingerbreadman", "standard", "generalized_henon",
              "lorenz84", "rabinovich_fabrikant", "moore_spiegel", "arneodo", "genesio_tesi",
              "sprott_f", "duffing")
"""The second held-out set (phase 3): defined, with its truths checked, before the method was
run on any of them, and evaluated once at the end."""
HELD_OUT_3 = ("gauss", "chebyshev3")
"""The third held-out set (phase 4): 1-D maps unlike the suite's, defined before a run."""
RANDOM = tuple(s.name for s in random_draws())
"""Random parameter draws of three map families (:func:`random_draws`)."""
HELD_OUT_4 = ("ricker", "sine", "lu", "rucklidge", "shimizu_morioka", "sprott_d")
"""The fourth held-out set (defined after the precision warning, before a run on it)."""
RANDOM_2 = tuple(s.name for s in random_draws_2())
"""Random parameter draws of two flow families and a map (:func:`random_draws_2`)."""


def ar2_series(n: int, r: float = 0.9, theta: float = math.pi / 5, noise: float = 0.05,
               seed: int | None = 0) -> np.ndarray:
    """A stable AR(2) process with complex roots ``r e^{+-i theta}``, plus measurement noise.

    ``x_t = 2 r cos(theta) x_{t-1} - r^2 x_{t-2} + e_t`` (unit Gaussian
    innovations, 500 samples of burn-in), then white Gaussian noise of
    ``noise`` times the standard deviation.  Its exponents are ``ln r``
    (twice); it is stochastic, not chaotic.

    Parameters
    ----------
    n : int
        Number of samples.
    r : float, optional
        Modulus of the roots (default 0.9; < 1 for a stable process).
    theta : float, optional
        Angle of the roots [rad] (default pi/5).
    noise : float, optional
        Measurement noise as a fraction of the standard deviation (default 0.05).
    seed : int or None, optional
        Seed (default 0).

    Returns
    -------
    numpy.ndarray, shape (n,)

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
