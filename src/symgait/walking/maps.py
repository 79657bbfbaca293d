"""Numeric step-to-step maps, built from first principles with NumPy/SciPy.

Independently of the SymPy derivation, each map is composed numerically:
the stance flow is ``scipy.linalg.expm`` of the linear pendulum, followed by
the foot-placement rule and the heel-strike change of frame.  The affine
parts ``x+ = A x + c`` and the step outputs ``y = C x + d`` (step length /
width) are read off by evaluating the composition.  These maps are the
numeric referees of the closed forms, the engine of the brute-force basins,
and (:meth:`AffineMap.control_system`) python-control discrete-time systems.

Controllers (state in the heel-strike frame):

``constant``    (x, xdot, z, zdot), outputs (step length, step width) (2.15)
``offset``      (x, xdot, z, zdot), outputs (u_x, u_z) (2.16)-(2.18)
``offset_z``    (z, zdot), output u_z (2.18b)
``positional``  (z, zdot, z_c), output u_z (2.19)-(2.22)
``positional_xz`` (x, xdot, z, zdot, z_c): sagittal offset + lateral positional

Examples
--------
>>> from symgait.walking.maps import step_map
>>> from symgait.walking.params import WalkingParams
>>> m = step_map("positional", WalkingParams())
>>> m.A.shape, m.output_names
((3, 3), ('width',))
>>> import numpy as np
>>> bool(np.allclose(m.step(m.fixed_point()), m.fixed_point()))
True
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Any

import numpy as np

from symgait.errors import require_choice
from symgait.walking.params import STEP_LENGTH, STEP_WIDTH, WalkingParams

CONTROLLERS = ("constant", "offset", "offset_z", "positional", "positional_xz")
_STATES = {
    "constant": ("x", "xdot", "z", "zdot"),
    "offset": ("x", "xdot", "z", "zdot"),
    "offset_z": ("z", "zdot"),
    "positional": ("z", "zdot", "z_c"),
    "positional_xz": ("x", "xdot", "z", "zdot", "z_c"),
}
_OUTPUTS = {
    "constant": ("length", "width"),
    "offset": ("length", "width"),
    "offset_z": ("width",),
    "positional": ("width",),
    "positional_xz": ("length", "width"),
}
_INPUTS = {
    "constant": ("L_step", "W_step"),
    "offset": ("b_x", "b_z"),
    "offset_z": ("b_z",),
    "positional": ("b_z",),
    "positional_xz": ("b_x", "b_z"),
}


@functools.lru_cache(maxsize=4096)
def stance_flow(omega: float, T: float) -> np.ndarray:  # noqa: N803
    """exp(A_c T) of the linear inverted pendulum x'' = omega^2 x, by ``scipy.linalg.expm``.

    Parameters
    ----------
    omega : float
        Natural frequency [1/s].
    T : float
        Duration [s].

    Returns
    -------
    numpy.ndarray
        The 2x2 flow ``(x, xdot)(0) -> (x, xdot)(T)``; memoised per ``(omega, T)`` and
        read-only.

    Examples
    --------
    >>> stance_flow(1.0, 0.0).tolist()
    [[1.0, 0.0], [0.0, 1.0]]
    """
    from scipy.linalg import expm

    phi = expm(np.array([[0.0, 1.0], [omega**2, 0.0]]) * T)
    phi.flags.writeable = False
    return phi


def _compose(controller: str, phi: np.ndarray, omega: float, k: float, X: np.ndarray,
             b: np.ndarray) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """One step: flow, foot placement, heel strike.  ``X`` is (n, dim), ``b`` the offsets."""
    cols = list(X.T)

    def pre(q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return phi[0, 0] * q + phi[0, 1] * qd, phi[1, 0] * q + phi[1, 1] * qd

    nxt: list[np.ndarray] = []
    outs: list[np.ndarray] = []
    if controller in ("constant", "offset", "positional_xz"):
        xm, xdm = pre(cols[0], cols[1])
        if controller == "constant":
            ux = b[0] + 0.0 * xm
        else:
            ux = xm + xdm / omega - b[0]
        nxt += [xm - ux, xdm]  # (2.14a)
        outs.append(ux)
        cols = cols[2:]
    zm, zdm = pre(cols[0], cols[1])
    bz = b[-1]
    if controller == "constant":
        uz = bz + 0.0 * zm
    elif controller in ("offset", "offset_z"):
        uz = zm + zdm / omega + bz  # (2.16b)
    else:
        xcom = zm + zdm / omega
        uz = xcom + k * (xcom - cols[2]) + bz  # (2.19)
    nxt += [-zm + uz, -zdm]  # (2.14b): the lateral axis flips
    if controller in ("positional", "positional_xz"):
        nxt.append(uz - cols[2])  # (2.20)
    outs.append(uz)
    return nxt, outs


@dataclass(frozen=True)
class AffineMap:
    """A step map ``x+ = A x + c`` with step outputs ``y = C x + d``.

    ``B`` maps the offsets (``input_names``) into ``c``: ``c = B b`` (and
    ``d = D b``), for python-control.

    Attributes
    ----------
    controller : str
        The foot-placement rule.
    A, c : numpy.ndarray
        The affine map.
    C, d : numpy.ndarray
        The step outputs.
    B, D : numpy.ndarray
        The offsets' columns in ``c`` and ``d``.
    T : float
        Step time (the sampling time of :meth:`control_system`).
    state_names, output_names, input_names : tuple of str
        Names.

    Examples
    --------
    >>> from symgait.walking.params import WalkingParams
    >>> m = step_map("positional", WalkingParams())
    >>> m.state_names, m.input_names
    (('z', 'zdot', 'z_c'), ('b_z',))
    """

    controller: str
    A: np.ndarray
    c: np.ndarray
    C: np.ndarray
    d: np.ndarray
    B: np.ndarray
    D: np.ndarray
    T: float
    state_names: tuple[str, ...]
    output_names: tuple[str, ...]
    input_names: tuple[str, ...]

    def step(self, X: np.ndarray) -> np.ndarray:
        """Next state(s); ``X`` is (dim,) or (n, dim).

        Parameters
        ----------
        X : numpy.ndarray
            State ``(dim,)`` or states ``(n, dim)`` in the heel-strike frame.

        Returns
        -------
        numpy.ndarray
            ``A x + c`` for each state, the shape of ``X``.

        Examples
        --------
        >>> from symgait.walking.params import WalkingParams
        >>> m = step_map("offset_z", WalkingParams())
        >>> x = m.fixed_point()
        >>> bool(np.allclose(m.step(x), x))
        True
        """
        return X @ self.A.T + self.c

    def outputs(self, X: np.ndarray) -> np.ndarray:
        """Step outputs (length/width of the step that ends the current stance).

        Parameters
        ----------
        X : numpy.ndarray
            State ``(dim,)`` or states ``(n, dim)``.

        Returns
        -------
        numpy.ndarray
            ``C x + d``: shape ``(outputs,)`` or ``(n, outputs)``, in metres, named
            by :attr:`output_names`.

        Examples
        --------
        >>> from symgait.walking.params import WalkingParams
        >>> p = WalkingParams()
        >>> m = step_map("offset_z", p)
        >>> bool(np.isclose(m.outputs(m.fixed_point())[0], p.b_z * (p.E + 1)))  # w*
        True
        """
        return X @ self.C.T + self.d

    def fixed_point(self) -> np.ndarray:
        """Solve x = A x + c (raises ``LinAlgError`` if 1 is an eigenvalue)."""
        return np.linalg.solve(np.eye(len(self.c)) - self.A, self.c)

    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of A (``numpy.linalg.eigvals``), sorted by real part."""
        ev = np.linalg.eigvals(self.A)
        return ev[np.argsort(ev.real, kind="stable")]

    def control_system(self) -> Any:
        """The map as a python-control discrete-time system (dt = T).

        State x, input u = the offsets (``input_names``), output y = step
        outputs: ``x+ = A x + B u``, ``y = C x + D u``.

        Examples
        --------
        >>> from symgait.walking.maps import step_map
        >>> from symgait.walking.params import WalkingParams
        >>> import control
        >>> sysd = step_map("offset_z", WalkingParams()).control_system()
        >>> round(float(control.dcgain(sysd)), 4)  # w*/b_z = e^{omega T} + 1
        12.8936
        """
        import control

        return control.ss(self.A, self.B, self.C, self.D, dt=self.T,
                          states=list(self.state_names), inputs=list(self.input_names),
                          outputs=list(self.output_names))

    def simulate(self, x0: np.ndarray, steps: int) -> tuple[np.ndarray, np.ndarray]:
        """States x_0..x_steps, shape (steps + 1, dim), and outputs y_0..y_{steps-1}.

        Parameters
        ----------
        x0 : numpy.ndarray
            Initial state ``(dim,)``.
        steps : int
            Number of steps (>= 0).

        Returns
        -------
        states : numpy.ndarray
            Shape ``(steps + 1, dim)``.
        outputs : numpy.ndarray
            Shape ``(steps, outputs)`` (``(0,)`` when ``steps`` is 0).

        Examples
        --------
        >>> from symgait.walking.params import WalkingParams
        >>> xs, ys = step_map("offset_z", WalkingParams()).simulate([0.0, 0.0], 3)
        >>> xs.shape, ys.shape
        ((4, 2), (3, 1))
        """
        xs = [np.asarray(x0, dtype=float)]
        ys = []
        for _ in range(steps):
            ys.append(self.outputs(xs[-1]))
            xs.append(self.step(xs[-1]))
        return np.array(xs), np.array(ys)


def step_map(controller: str, p: WalkingParams, *, L_step: float = STEP_LENGTH,  # noqa: N803
             W_step: float = STEP_WIDTH) -> AffineMap:  # noqa: N803
    """Compose the numeric step map of ``controller`` at parameters ``p``.

    Parameters
    ----------
    controller : str
        One of :data:`CONTROLLERS` (see the module docstring).
    p : WalkingParams
        The parameters.
    L_step, W_step : float
        Step length and width of the constant-step controller [m].

    Returns
    -------
    AffineMap
        ``x+ = A x + c`` with outputs ``y = C x + d`` (step length, width).

    Examples
    --------
    >>> from symgait.walking.params import WalkingParams
    >>> step_map("offset_z", WalkingParams()).output_names
    ('width',)
    """
    require_choice("controller", controller, CONTROLLERS)
    phi = stance_flow(p.omega, p.T)
    dim = len(_STATES[controller])
    if controller == "constant":
        b = np.array([L_step, W_step])
    elif controller in ("offset", "positional_xz"):
        b = np.array([p.b_x, p.b_z])
    else:
        b = np.array([p.b_z])

    def f(X: np.ndarray, bb: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        n, o = _compose(controller, phi, p.omega, p.k, X, bb)
        return np.array(n).T, np.array(o).T

    zero_x = np.zeros((1, dim))
    c, d = (v[0] for v in f(zero_x, b))
    c0, d0 = (v[0] for v in f(zero_x, 0 * b))
    xa, ya = f(np.eye(dim), 0 * b)
    A = (xa - c0).T
    C = (ya - d0).T
    Bcols, Dcols = [], []
    for j in range(len(b)):
        e = np.zeros(len(b))
        e[j] = 1.0
        cb, db = (v[0] for v in f(zero_x, e))
        Bcols.append(cb - c0)
        Dcols.append(db - d0)
    return AffineMap(controller, A, c, C, d, np.array(Bcols).T, np.array(Dcols).T, p.T,
                     _STATES[controller], _OUTPUTS[controller], _INPUTS[controller])


def compose_step(controller: str, p: WalkingParams, X: np.ndarray,
                 offsets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One step composed from first principles, with per-row placement offsets.

    The reference of :meth:`AffineMap.step` under disturbances.

    Parameters
    ----------
    controller : str
        One of :data:`CONTROLLERS`.
    p : WalkingParams
        The parameters (``omega``, ``T``, ``k``).
    X : array_like
        States ``(n, dim)``.
    offsets : array_like
        ``(n, len(input_names))`` or broadcastable: ``(b_x, b_z)``, ``(b_z,)`` or
        ``(L_step, W_step)`` per row, replacing the controller's constant offsets (e.g.
        ``b_z + d_n`` for a foot-placement error ``d_n``).

    Returns
    -------
    tuple of numpy.ndarray
        The next states ``(n, dim)`` and the step outputs ``(n, outputs)``.

    Examples
    --------
    >>> from symgait.walking.params import WalkingParams
    >>> p = WalkingParams()
    >>> m = step_map("offset_z", p)
    >>> x = np.array([[0.01, 0.0]])
    >>> nxt, _ = compose_step("offset_z", p, x, np.array([[p.b_z]]))
    >>> bool(np.allclose(nxt, m.step(x)))
    True
    """
    require_choice("controller", controller, CONTROLLERS)
    X = np.atleast_2d(np.asarray(X, dtype=float))
    b = np.broadcast_to(np.asarray(offsets, dtype=float),
                        (X.shape[0], len(_INPUTS[controller])))
    nxt, outs = _compose(controller, stance_flow(p.omega, p.T), p.omega, p.k, X, list(b.T))
    return np.column_stack(nxt), np.column_stack(outs)


def viable_mask(amap: AffineMap, X0: np.ndarray, lower: np.ndarray, upper: np.ndarray,
                steps: int = 50) -> np.ndarray:
    """Brute force: which initial states keep ``lower < y < upper`` for ``steps`` steps.

    Vectorised over the rows of ``X0`` (held as a ``(dim, n)`` array so that each step is
    one small-by-wide matrix product); points are dropped as soon as they violate a
    constraint, so the cost falls with the basin's size.

    Parameters
    ----------
    amap : AffineMap
        The step map.
    X0 : numpy.ndarray
        Initial states, shape ``(n, dim)``.
    lower, upper : numpy.ndarray
        Strict bounds on the step outputs, shape ``(outputs,)`` [m].
    steps : int, optional
        Steps simulated (default 50).

    Returns
    -------
    numpy.ndarray
        Shape ``(n,)``, bool: the outputs stayed inside for every step.

    Examples
    --------
    >>> from symgait.walking.params import WalkingParams
    >>> p = WalkingParams()
    >>> m = step_map("offset_z", p)
    >>> x = m.fixed_point()
    >>> viable_mask(m, np.array([x, x + [0.0, 5.0]]), np.array([0.0]), np.array([p.w_max]))
    array([ True, False])
    """
    X = np.ascontiguousarray(np.asarray(X0, dtype=float).T)
    alive = np.arange(X.shape[1])
    lo = np.asarray(lower, dtype=float)[:, None]
    hi = np.asarray(upper, dtype=float)[:, None]
    A, C = amap.A, amap.C
    c, d = amap.c[:, None], amap.d[:, None]
    buf = np.empty_like(X)
    for _ in range(steps):
        Y = C @ X
        Y += d
        ok = np.all((Y > lo) & (Y < hi), axis=0)
        if not ok.all():
            X = np.ascontiguousarray(X[:, ok])
            alive = alive[ok]
            buf = np.empty_like(X)
        if alive.size == 0:
            break
        np.matmul(A, X, out=buf)
        buf += c
        X, buf = buf, X
    mask = np.zeros(len(X0), dtype=bool)
    mask[alive] = True
    return mask


def viable_loop(amap: AffineMap, X0: np.ndarray, lower: np.ndarray, upper: np.ndarray,
                steps: int = 50) -> np.ndarray:
    """The same as :func:`viable_mask` with a per-point Python loop (the benchmark baseline).

    Parameters
    ----------
    amap : AffineMap
        The step map.
    X0 : numpy.ndarray
        Initial states, shape ``(n, dim)``.
    lower, upper : numpy.ndarray
        Strict bounds on the step outputs, shape ``(outputs,)`` [m].
    steps : int, optional
        Steps simulated (default 50).

    Returns
    -------
    numpy.ndarray
        Shape ``(n,)``, bool; equal to :func:`viable_mask`.

    Examples
    --------
    >>> from symgait.walking.params import WalkingParams
    >>> p = WalkingParams()
    >>> m = step_map("offset_z", p)
    >>> x = m.fixed_point()
    >>> viable_loop(m, np.array([x, x + [0.0, 5.0]]), np.array([0.0]), np.array([p.w_max]))
    array([ True, False])
    """
    A, c, C, d = (v.tolist() for v in (amap.A, amap.c, amap.C, amap.d))
    lo, hi = list(lower), list(upper)
    n, dim = len(c), len(c)
    out = np.zeros(len(X0), dtype=bool)
    for i, row in enumerate(np.asarray(X0, dtype=float).tolist()):
        x = row
        ok = True
        for _ in range(steps):
            for j in range(len(d)):
                y = sum(C[j][q] * x[q] for q in range(dim)) + d[j]
                if not (lo[j] < y < hi[j]):
                    ok = False
                    break
            if not ok:
                break
            x = [sum(A[r][q] * x[q] for q in range(n)) + c[r] for r in range(n)]
        out[i] = ok
    return out


def inertial_path(amap: AffineMap, omega: float, x0: np.ndarray, steps: int,
                  samples: int = 20) -> dict[str, np.ndarray]:
    """Centre-of-mass and foot positions in the inertial frame, sampled within each step.

    Returns ``X``, ``Z`` (COM), ``copx``, ``copz`` (centres of pressure, one per
    step).  The sagittal origin moves to each new foot; the lateral axis
    flips sign at every strike (Fig 2.2).

    Parameters
    ----------
    amap : AffineMap
        A step map with a lateral state ``z`` (and optionally ``x``) and the
        outputs ``width`` (and ``length``).
    omega : float
        Pendulum eigenfrequency sqrt(g/l) [1/s].
    x0 : numpy.ndarray
        Initial state in the heel-strike frame.
    steps : int
        Number of steps.
    samples : int, optional
        Samples per step (default 20).

    Returns
    -------
    dict of str to numpy.ndarray
        ``t`` [s] and ``X``, ``Z`` [m] with ``steps * samples`` entries (``X``
        empty without a sagittal state); ``copx``, ``copz`` [m] with
        ``steps + 1`` entries (the first foot at the origin).

    Examples
    --------
    >>> from symgait.walking.params import WalkingParams
    >>> p = WalkingParams()
    >>> m = step_map("offset", p)
    >>> path = inertial_path(m, p.omega, m.fixed_point(), 2, samples=5)
    >>> path["Z"].shape, path["copz"].shape
    ((10,), (3,))
    """
    has_x = "x" in amap.state_names
    iz = amap.state_names.index("z")
    ts = np.linspace(0.0, amap.T, samples)
    phis = [stance_flow(omega, tt) for tt in ts]
    X, Z, cx, cz = [], [], [0.0], [0.0]
    sign = 1.0
    state = np.asarray(x0, dtype=float)
    ox = oz = 0.0
    for _ in range(steps):
        for ph in phis:
            zz = ph[0, 0] * state[iz] + ph[0, 1] * state[iz + 1]
            Z.append(oz + sign * zz)
            if has_x:
                xx = ph[0, 0] * state[0] + ph[0, 1] * state[1]
                X.append(ox + xx)
        y = amap.outputs(state)
        if has_x:
            ox += y[amap.output_names.index("length")]
        oz += sign * y[amap.output_names.index("width")]
        sign = -sign
        cx.append(ox)
        cz.append(oz)
        state = amap.step(state)
    t = np.concatenate([n * amap.T + ts for n in range(steps)])
    return {"t": t, "X": np.array(X) if has_x else np.zeros(0), "Z": np.array(Z),
            "copx": np.array(cx), "copz": np.array(cz)}
