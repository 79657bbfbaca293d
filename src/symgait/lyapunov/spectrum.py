"""Model-based Lyapunov spectrum: Benettin / Wolf with QR, compiled (2.4)-(2.7).

The fiducial state and the tangent frame are integrated together, (2.4):
``x' = f(x)``, ``Phi' = F(x) Phi`` with ``F = df/dx`` (2.5) from CasADi's
exact Jacobian of the generated right-hand side.  After each step the frame
is re-orthonormalised by modified Gram-Schmidt (2.6) and the logarithms of
the norms *before* normalisation are accumulated (2.7).  One step is a CasADi
SX function; ``fold`` over a chunk of steps is generated as C and compiled
(:mod:`symgait.lyapunov.compiled`), so Python only loops over chunks.

Examples
--------
>>> from symgait.lyapunov.flows import lorenz_rhs
>>> xs, f = lorenz_rhs()
>>> res = benettin(f, xs, (1.0, 1.0, 20.0), h=0.01, duration=200.0, transient=20.0)
>>> [round(float(v), 1) for v in res.exponents]
[0.9, 0.0, -14.6]
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np


def gram_schmidt_sx(phi: Any) -> tuple[Any, Any]:
    """Modified Gram-Schmidt (2.6) of the columns of an SX matrix.

    Parameters
    ----------
    phi : casadi.SX
        Matrix ``(n, k)`` with independent columns.

    Returns
    -------
    frame : casadi.SX
        ``(n, k)``, orthonormal columns.
    norms : casadi.SX
        ``(k, 1)``: the column norms before normalisation.

    Examples
    --------
    >>> import casadi as ca
    >>> q, r = gram_schmidt_sx(ca.SX(np.array([[3.0, 1.0], [4.0, 0.0]])))
    >>> np.array(ca.DM(r)).ravel().tolist()
    [5.0, 0.8]
    """
    import casadi as ca

    n = phi.shape[1]
    cols: list[Any] = []
    norms = []
    for i in range(n):
        v = phi[:, i]
        for u in cols:
            v = v - ca.dot(v, u) * u
        nv = ca.norm_2(v)
        norms.append(nv)
        cols.append(v / nv)
    return ca.horzcat(*cols), ca.vertcat(*norms)


def rk4_variational(field: Callable[[Any, Any], tuple[Any, Any]], x: Any, q: Any, p: Any,
                    h: Any) -> tuple[Any, Any]:
    """One RK4 step of ``x' = f(x, p)``, ``Phi' = F(x, p) Phi`` (2.4).

    Parameters
    ----------
    field : callable
        ``field(x, p) -> (f, F)``: the field and its Jacobian ``df/dx``.
    x : casadi.SX or numpy.ndarray
        State, shape ``(n,)`` / ``(n, 1)``.
    q : casadi.SX or numpy.ndarray
        Tangent frame, shape ``(n, k)``.
    p : casadi.SX or numpy.ndarray
        Parameters passed to ``field``.
    h : float
        Step size (time units of the flow).

    Returns
    -------
    x_next, q_next
        State and frame after the step (same types as the inputs).

    Examples
    --------
    >>> xn, qn = rk4_variational(lambda x, p: (-x, -np.eye(1)), np.ones(1), np.eye(1), None, 0.1)
    >>> round(float(xn[0]), 6), round(float(qn[0, 0]), 6)
    (0.904837, 0.904837)
    """

    def aug(xx: Any, qq: Any) -> tuple[Any, Any]:
        fx, jx = field(xx, p)
        return fx, jx @ qq

    k1 = aug(x, q)
    k2 = aug(x + h / 2 * k1[0], q + h / 2 * k1[1])
    k3 = aug(x + h / 2 * k2[0], q + h / 2 * k2[1])
    k4 = aug(x + h * k3[0], q + h * k3[1])
    xn = x + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
    qn = q + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
    return xn, qn


def pack(x: np.ndarray, q: np.ndarray, s: np.ndarray) -> np.ndarray:
    """The stepping state ``w = [x; vec(Q) (column-major); sum ln R_ii]``.

    Parameters
    ----------
    x : array_like
        State, ``n`` entries.
    q : array_like
        Frame ``(n, n)``.
    s : array_like
        Accumulated log norms, ``n`` entries.

    Returns
    -------
    numpy.ndarray
        Shape ``(n + n * n + n,)``.

    Examples
    --------
    >>> pack([1.0], [[2.0]], [3.0]).tolist()
    [1.0, 2.0, 3.0]
    """
    return np.concatenate([np.ravel(x), np.ravel(q, order="F"), np.ravel(s)])


def unpack(w: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Inverse of :func:`pack`.

    Parameters
    ----------
    w : array_like
        A packed state (:func:`pack`).
    n : int
        State dimension.

    Returns
    -------
    x : numpy.ndarray
        Shape ``(n,)``.
    q : numpy.ndarray
        Shape ``(n, n)``.
    s : numpy.ndarray
        The remaining entries (``n`` for a packed state).

    Examples
    --------
    >>> [a.tolist() for a in unpack(pack([1.0], [[2.0]], [3.0]), 1)]
    [[1.0], [[2.0]], [3.0]]
    """
    w = np.ravel(np.asarray(w, dtype=float))
    return w[:n], w[n:n + n * n].reshape(n, n, order="F"), w[n + n * n:]


def variational_step_function(name: str, field: Callable[[Any, Any], tuple[Any, Any]], n: int,
                              n_p: int, h: float) -> Any:
    """``step(w, p) -> w`` (RK4 + Gram-Schmidt + log accumulation) as a casadi.Function.

    Parameters
    ----------
    name : str
        Name of the casadi.Function.
    field : callable
        ``field(x, p) -> (f, F)`` on CasADi SX (see :func:`rk4_variational`).
    n : int
        State dimension.
    n_p : int
        Number of parameters.
    h : float
        Step size (time units of the flow).

    Returns
    -------
    casadi.Function
        ``(w[n + n*n + n], p[n_p]) -> w_next`` (packed as :func:`pack`).

    Examples
    --------
    >>> import casadi as ca
    >>> step = variational_step_function("decay", lambda x, p: (-x, -ca.SX.eye(1)), 1, 1, 0.1)
    >>> np.round(np.array(step(pack([1.0], [[1.0]], [0.0]), 0.0)).ravel(), 4).tolist()
    [0.9048, 1.0, -0.1]
    """
    import casadi as ca

    w = ca.SX.sym("w", n + n * n + n)
    p = ca.SX.sym("p", n_p)
    x = w[:n]
    q = ca.reshape(w[n:n + n * n], n, n)
    s = w[n + n * n:]
    xn, qn = rk4_variational(field, x, q, p, h)
    qo, norms = gram_schmidt_sx(qn)
    return ca.Function(name, [w, p], [ca.vertcat(xn, ca.vec(qo), s + ca.log(norms))],
                       ["w", "p"], ["w_next"])


@dataclass
class FlowSpectrum:
    """Result of :func:`benettin`.

    Attributes
    ----------
    exponents : ndarray
        Lyapunov exponents, largest first, per unit time (natural log).
    times : ndarray
        Times (after the transient) at which ``history`` is recorded.
    history : ndarray
        Running exponents (in frame order) at ``times``.
    x_final : ndarray
        Final state.

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> round(float(benettin([-2 * x], [x], [1.0], h=0.01, duration=1.0).exponents[0]), 6)
    -2.0
    """

    exponents: np.ndarray
    times: np.ndarray
    history: np.ndarray
    x_final: np.ndarray


def _sx_field(exprs: Sequence[Any], syms: Sequence[Any], params: Sequence[Any]) -> Any:
    """CasADi ``(f, df/dx)`` builder from SymPy expressions."""
    import casadi as ca

    from symgait.codegen.casadi_bridge import sympy_to_casadi

    xs = ca.SX.sym("x", len(syms))
    ps = ca.SX.sym("p", max(len(params), 1))
    table = {s: xs[i] for i, s in enumerate(syms)}
    table.update({s: ps[i] for i, s in enumerate(params)})
    f = ca.vertcat(*sympy_to_casadi(list(exprs), table))
    fun = ca.Function("field", [xs, ps], [f, ca.jacobian(f, xs)])

    def field(x: Any, p: Any) -> tuple[Any, Any]:
        return tuple(fun(x, p))  # type: ignore[return-value]

    return field


def benettin(exprs: Sequence[Any], syms: Sequence[Any], x0: Sequence[float], *, h: float,
             duration: float, transient: float = 0.0, params: Sequence[Any] = (),
             values: Sequence[float] = (), chunk: int = 2000) -> FlowSpectrum:
    """Lyapunov spectrum of a smooth flow given as SymPy expressions.

    Parameters
    ----------
    exprs, syms : sequences of sympy objects
        Right-hand side ``f`` and the state symbols.
    x0 : sequence of float
        Initial state.
    h : float
        RK4 step.
    duration : float
        Averaging time (after ``transient``).
    transient : float
        Time integrated before averaging starts (frame is still evolved).
    params, values : sequences
        Parameter symbols in ``exprs`` and their values.
    chunk : int
        Steps per compiled call.

    Returns
    -------
    FlowSpectrum

    Examples
    --------
    >>> from symgait.lyapunov.flows import lorenz_rhs
    >>> xs, f = lorenz_rhs()
    >>> res = benettin(f, xs, (1.0, 1.0, 20.0), h=0.01, duration=100.0, transient=10.0)
    >>> round(float(res.exponents[0]), 1), round(float(res.exponents[2]), 0)
    (0.9, -15.0)
    """
    n = len(syms)
    field = _sx_field(exprs, syms, params)
    step = variational_step_function("flow_step", field, n, max(len(params), 1), h)
    fold = _compiled_fold(step, chunk)
    p = np.asarray(list(values) or [0.0], dtype=float)
    w = pack(np.asarray(x0, dtype=float), np.eye(n), np.zeros(n))
    n_tr = int(round(transient / h / chunk))
    for _ in range(n_tr):
        w = np.asarray(fold(w, p)).ravel()
    x, q, _ = unpack(w, n)
    w = pack(x, q, np.zeros(n))
    n_ch = max(1, int(math.ceil(duration / h / chunk)))
    times, hist = [], []
    for k in range(1, n_ch + 1):
        w = np.asarray(fold(w, p)).ravel()
        t = k * chunk * h
        times.append(t)
        hist.append(unpack(w, n)[2] / t)
    hist_a = np.array(hist)
    return FlowSpectrum(np.sort(hist_a[-1])[::-1], np.array(times), hist_a, unpack(w, n)[0])


def _compiled_fold(step: Any, chunk: int) -> Any:
    from symgait.lyapunov.compiled import compiled

    return compiled(step.fold(chunk))


