"""Independent referees of the walking checks: the exact pendulum and disturbed walks.

Nothing here uses the derivation or the closed forms: the exact inverted spherical
pendulum is integrated with SciPy; disturbed walks are composed step by step from first
principles (:func:`symgait.walking.maps.compose_step`), with random error sequences and
with every vertex sequence of the error box (a linear constraint is extreme at a vertex,
so this finds the worst case without the tightening formula of the robust sets).

Examples
--------
>>> import numpy as np
>>> from symgait.walking.params import WalkingParams
>>> bad = vertex_violations("offset_z", WalkingParams(), np.array([[0.0, 0.1]]), 0.004, 3,
...                         np.array([0.0]), np.array([0.8]))
>>> bad.tolist()
[False]
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from symgait.walking.params import WalkingParams


def exact_pendulum(L: float, state: np.ndarray, T: float, g: float = 9.81  # noqa: N803
                   ) -> np.ndarray:
    """The exact spherical pendulum of length ``L`` over ``T``, by ``solve_ivp`` (DOP853).

    Parameters
    ----------
    L : float
        Leg length [m].
    state : array_like
        ``(x, xdot, z, zdot)``: the horizontal position and velocity of the mass over the
        pivot (the height follows from ``|r| = L``).
    T : float
        Duration [s].
    g : float
        Gravity [m/s^2].

    Returns
    -------
    numpy.ndarray
        ``(x, xdot, z, zdot)`` at ``T``.

    Examples
    --------
    >>> exact_pendulum(1.0, np.zeros(4), 0.5).tolist()
    [0.0, 0.0, 0.0, 0.0]
    """
    from scipy.integrate import solve_ivp

    def rhs(_t: float, y: np.ndarray) -> np.ndarray:
        r, v = y[:3], y[3:]
        lam = (g * r[1] - v @ v) / L**2  # constraint force / (m L): keeps |r| = L
        return np.concatenate([v, -np.array([0.0, g, 0.0]) + lam * r])

    x0, xd0, z0, zd0 = (float(v) for v in state)
    y0 = math.sqrt(L**2 - x0**2 - z0**2)
    yd0 = -(x0 * xd0 + z0 * zd0) / y0
    sol = solve_ivp(rhs, (0, T), [x0, y0, z0, xd0, yd0, zd0], rtol=1e-12, atol=1e-15,
                    method="DOP853")
    return np.array([sol.y[0, -1], sol.y[3, -1], sol.y[2, -1], sol.y[5, -1]])


def vertex_violations(controller: str, p: WalkingParams, X: np.ndarray, delta: float,
                      steps: int, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """Per state: does *some* vertex sequence of lateral errors violate within ``steps``?

    Every sequence in ``{-delta, +delta}^steps`` is walked with
    :func:`symgait.walking.maps.compose_step` (placement offset ``b_z + d_n``).

    Parameters
    ----------
    controller : str
        A controller with a lateral placement offset ``b_z``.
    p : WalkingParams
        The parameters.
    X : numpy.ndarray
        Initial states, one per row.
    delta : float
        The error bound [m].
    steps : int
        Steps walked (``2**steps`` sequences per state).
    lower, upper : numpy.ndarray
        Open bounds on the step outputs.

    Returns
    -------
    numpy.ndarray
        One boolean per state.
    """
    from symgait.walking.maps import compose_step, step_map

    m = step_map(controller, p)
    iz = m.input_names.index("b_z")
    seqs = np.array(list(itertools.product((-delta, delta), repeat=steps)))
    n, s = X.shape[0], seqs.shape[0]
    Y = np.repeat(X, s, axis=0)
    D = np.tile(seqs, (n, 1))
    base = np.array([getattr(p, k) for k in m.input_names])
    bad = np.zeros(n * s, dtype=bool)
    for t in range(steps):
        off = np.tile(base, (n * s, 1))
        off[:, iz] += D[:, t]
        Y, out = compose_step(controller, p, Y, off)
        bad |= np.any((out <= lower) | (out >= upper), axis=1)
    return bad.reshape(n, s).any(axis=1)


def random_violations(controller: str, p: WalkingParams, X: np.ndarray, delta: float,
                      steps: int, lower: np.ndarray, upper: np.ndarray, sequences: int,
                      rng: np.random.Generator, vertices: bool) -> np.ndarray:
    """Per state: does any of ``sequences`` random error sequences violate?

    Parameters
    ----------
    controller, p, X, delta, steps, lower, upper
        As for :func:`vertex_violations`.
    sequences : int
        Random sequences per state.
    rng : numpy.random.Generator
        The random numbers.
    vertices : bool
        Errors of random sign times ``delta`` (else uniform in ``[-delta, delta]``).

    Returns
    -------
    numpy.ndarray
        One boolean per state.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> random_violations("offset_z", WalkingParams(), np.array([[0.0, 0.1]]), 0.004, 5,
    ...                   np.array([0.0]), np.array([0.8]), 3, rng, vertices=True).tolist()
    [False]
    """
    from symgait.walking.maps import compose_step, step_map

    m = step_map(controller, p)
    iz = m.input_names.index("b_z")
    base = np.array([getattr(p, k) for k in m.input_names])
    Y = np.repeat(X, sequences, axis=0)
    bad = np.zeros(Y.shape[0], dtype=bool)
    for _ in range(steps):
        d = (rng.choice((-delta, delta), Y.shape[0]) if vertices
             else rng.uniform(-delta, delta, Y.shape[0]))
        off = np.tile(base, (Y.shape[0], 1))
        off[:, iz] += d
        Y, out = compose_step(controller, p, Y, off)
        bad |= np.any((out <= lower) | (out >= upper), axis=1)
    return bad.reshape(X.shape[0], sequences).any(axis=1)
