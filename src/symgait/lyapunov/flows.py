"""Reference systems with published Lyapunov spectra, for validation.

Published values (J. C. Sprott, *Chaos and Time-Series Analysis*, Oxford
2003, appendix A; natural logarithms, per iteration or per unit time):

* Henon map, a = 1.4, b = 0.3: 0.41922, -1.62319 (sum ln 0.3);
* Ikeda map, mu = 0.9: 0.50760, -0.71832 (sum 2 ln 0.9);
* Lorenz flow, sigma = 10, rho = 28, beta = 8/3: 0.9056, 0, -14.5723
  (sum -41/3).

Examples
--------
>>> x = henon_series(5)
>>> x.shape
(5,)
"""

from __future__ import annotations

import numpy as np

HENON_SPECTRUM = (0.41922, -1.62319)
IKEDA_SPECTRUM = (0.50760, -0.71832)
LORENZ_SPECTRUM = (0.9056, 0.0, -14.5723)


def henon_orbit(n: int, a: float = 1.4, b: float = 0.3, transient: int = 1000) -> np.ndarray:
    """``n`` points ``(x, y)`` of the Henon map after a transient.

    Parameters
    ----------
    n : int
        Number of points kept (>= 0; not validated).
    a, b : float, optional
        The map's parameters (default 1.4, 0.3: the chaotic attractor).
    transient : int, optional
        Iterations discarded first, from ``(0.1, 0.1)`` (default 1000).

    Returns
    -------
    numpy.ndarray
        Shape ``(n, 2)``: the points ``(x, y)`` in order.

    Examples
    --------
    >>> henon_orbit(3, transient=0).round(4).tolist()
    [[1.086, 0.03], [-0.6212, 0.3258], [0.7856, -0.1863]]
    """
    x, y = 0.1, 0.1
    out = np.empty((n, 2))
    for i in range(n + transient):
        x, y = 1.0 - a * x * x + y, b * x
        if i >= transient:
            out[i - transient] = (x, y)
    return out


def henon_series(n: int, **kw: float) -> np.ndarray:
    """The ``x`` coordinate of :func:`henon_orbit`.

    Parameters
    ----------
    n : int
        Number of samples.
    **kw : float
        ``a``, ``b``, ``transient`` of :func:`henon_orbit`.

    Returns
    -------
    numpy.ndarray
        Shape ``(n,)``.

    Examples
    --------
    >>> henon_series(2, transient=0).round(4).tolist()
    [1.086, -0.6212]
    """
    return henon_orbit(n, **kw)[:, 0]


def ikeda_orbit(n: int, mu: float = 0.9, transient: int = 1000) -> np.ndarray:
    """``n`` points of the Ikeda map ``z -> 1 + mu z exp(i (0.4 - 6 / (1 + |z|^2)))``.

    Parameters
    ----------
    n : int
        Number of points kept.
    mu : float, optional
        The contraction (default 0.9: the chaotic attractor).
    transient : int, optional
        Iterations discarded first, from ``(0.1, 0.1)`` (default 1000).

    Returns
    -------
    numpy.ndarray
        Shape ``(n, 2)``: the points ``(Re z, Im z)`` in order.

    Examples
    --------
    >>> ikeda_orbit(4).shape
    (4, 2)
    """
    x, y = 0.1, 0.1
    out = np.empty((n, 2))
    for i in range(n + transient):
        t = 0.4 - 6.0 / (1.0 + x * x + y * y)
        x, y = 1.0 + mu * (x * np.cos(t) - y * np.sin(t)), mu * (x * np.sin(t) + y * np.cos(t))
        if i >= transient:
            out[i - transient] = (x, y)
    return out


def lorenz_rhs(sigma: float = 10.0, rho: float = 28.0, beta: float = 8.0 / 3.0):
    """Lorenz vector field as SymPy: ``(state symbols, expressions)``.

    Parameters
    ----------
    sigma, rho, beta : float, optional
        The flow's parameters (default 10, 28, 8/3), made exact with
        ``sympy.nsimplify``.

    Returns
    -------
    state : tuple of sympy.Symbol
        ``(x, y, z)``.
    rhs : tuple of sympy.Expr
        ``(xdot, ydot, zdot)``.

    Examples
    --------
    >>> lorenz_rhs()[1]
    (-10*x + 10*y, x*(28 - z) - y, x*y - 8*z/3)
    """
    import sympy as sp

    x, y, z = sp.symbols("x y z")
    s, r, b = (sp.nsimplify(v) for v in (sigma, rho, beta))
    return (x, y, z), (s * (y - x), x * (r - z) - y, x * y - b * z)


def lorenz_orbit(n: int, dt: float = 0.01, transient: float = 50.0,
                 x0: tuple[float, float, float] = (1.0, 1.0, 20.0)) -> np.ndarray:
    """``n`` samples, ``dt`` apart, of the Lorenz flow (DOP853, rtol 1e-11).

    Always the classical parameters sigma = 10, rho = 28, beta = 8/3.

    Parameters
    ----------
    n : int
        Number of samples (>= 1).
    dt : float, optional
        Sampling interval (default 0.01, time units of the flow).
    transient : float, optional
        Time integrated before the first sample (default 50).
    x0 : tuple of float, optional
        Initial state ``(x, y, z)`` at time 0.

    Returns
    -------
    numpy.ndarray
        Shape ``(n, 3)``: the states at ``transient + dt * k``.

    Examples
    --------
    >>> lorenz_orbit(2, transient=0.0).round(4).tolist()
    [[1.0, 1.0, 20.0], [1.0035, 1.0723, 19.4839]]
    """
    from scipy.integrate import solve_ivp

    def f(_t: float, u: np.ndarray) -> list[float]:
        return [10.0 * (u[1] - u[0]), u[0] * (28.0 - u[2]) - u[1], u[0] * u[1] - 8.0 / 3.0 * u[2]]

    t_eval = transient + dt * np.arange(n)
    sol = solve_ivp(f, (0.0, t_eval[-1]), x0, method="DOP853", t_eval=t_eval,
                    rtol=1e-11, atol=1e-11)
    return sol.y.T
