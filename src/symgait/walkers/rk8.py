"""The explicit Runge-Kutta method of the walkers' strides: Dormand and Prince's 8th order.

The 12-stage, 8th-order formula of the Dormand-Prince pair RK8(7)13M
(Prince and Dormand 1981; Hairer, Norsett and Wanner, *Solving Ordinary
Differential Equations I*, the DOP853 code), used here with a fixed step and
without its error estimate.  The coefficients are Hairer's DOP853 ones (as
transcribed in SciPy's ``dop853_coefficients``, rounded to double).  A fixed
step makes one stride a smooth function of the initial state between changes
of the number of whole steps, so its Jacobian is the exact derivative of what
is computed.  Per stride of the simplest walker (a few hundred vector-field
evaluations) the 8th-order step is about 10^4 times more accurate than the
classical 4th-order one at the same cost (see ``docs/walkers.md``).

Examples
--------
>>> import numpy as np
>>> step = numpy_step(lambda x: -x)            # x' = -x, one step of 0.1
>>> bool(abs(float(step(np.array([1.0]), 0.1)[0]) - np.exp(-0.1)) < 1e-15)
True
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

#: Number of stages.
STAGES = 12
#: Order of the method.
ORDER = 8
#: Non-zero entries ``(stage, j, a_sj)`` of the lower-triangular matrix ``A``.
A_ENTRIES = (
    (1, 0, 0.05260015195876773),
    (2, 0, 0.0197250569845379), (2, 1, 0.0591751709536137),
    (3, 0, 0.02958758547680685), (3, 2, 0.08876275643042054),
    (4, 0, 0.2413651341592667), (4, 2, -0.8845494793282861), (4, 3, 0.924834003261792),
    (5, 0, 0.037037037037037035), (5, 3, 0.17082860872947386), (5, 4, 0.12546768756682242),
    (6, 0, 0.037109375), (6, 3, 0.17025221101954405), (6, 4, 0.06021653898045596),
    (6, 5, -0.017578125),
    (7, 0, 0.03709200011850479), (7, 3, 0.17038392571223998), (7, 4, 0.10726203044637328),
    (7, 5, -0.015319437748624402), (7, 6, 0.008273789163814023),
    (8, 0, 0.6241109587160757), (8, 3, -3.3608926294469414), (8, 4, -0.868219346841726),
    (8, 5, 27.59209969944671), (8, 6, 20.154067550477894), (8, 7, -43.48988418106996),
    (9, 0, 0.47766253643826434), (9, 3, -2.4881146199716677), (9, 4, -0.590290826836843),
    (9, 5, 21.230051448181193), (9, 6, 15.279233632882423), (9, 7, -33.28821096898486),
    (9, 8, -0.020331201708508627),
    (10, 0, -0.9371424300859873), (10, 3, 5.186372428844064), (10, 4, 1.0914373489967295),
    (10, 5, -8.149787010746927), (10, 6, -18.52006565999696), (10, 7, 22.739487099350505),
    (10, 8, 2.4936055526796523), (10, 9, -3.0467644718982196),
    (11, 0, 2.273310147516538), (11, 3, -10.53449546673725), (11, 4, -2.0008720582248625),
    (11, 5, -17.9589318631188), (11, 6, 27.94888452941996), (11, 7, -2.8589982771350235),
    (11, 8, -8.87285693353063), (11, 9, 12.360567175794303), (11, 10, 0.6433927460157636),
)
#: Weights ``b``.
B = (0.054293734116568765, 0.0, 0.0, 0.0, 0.0, 4.450312892752409, 1.8915178993145003,
     -5.801203960010585, 0.3111643669578199, -0.1521609496625161, 0.20136540080403034,
     0.04471061572777259)


def matrix() -> np.ndarray:
    """The ``STAGES x STAGES`` matrix ``A`` (zero on and above the diagonal)."""
    a = np.zeros((STAGES, STAGES))
    for s, j, v in A_ENTRIES:
        a[s, j] = v
    return a


def nodes() -> np.ndarray:
    """``c = A 1`` (row sums; the method is for autonomous fields, so ``c`` is implied)."""
    return matrix().sum(axis=1)


def numpy_step(f: Callable[[np.ndarray], np.ndarray]) -> Callable[[np.ndarray, float], np.ndarray]:
    """One step ``(x, h) -> x_next`` of ``x' = f(x)`` in NumPy (same operations as the C).

    Parameters
    ----------
    f : callable
        ``f(x) -> xdot`` on NumPy arrays (autonomous).

    Returns
    -------
    callable
        ``step(x, h) -> x_next`` (a new float array).

    Examples
    --------
    >>> step = numpy_step(lambda x: -x)
    >>> bool(abs(step(np.ones(1), 0.5)[0] - np.exp(-0.5)) < 1e-9)  # 8th order: error ~ h**9
    True
    """
    a = matrix()

    def step(x: np.ndarray, h: float) -> np.ndarray:
        K: list[np.ndarray] = []
        for s in range(STAGES):
            X = np.array(x, dtype=float)
            for j in range(s):
                if a[s, j] != 0.0:
                    X = X + (h * a[s, j]) * K[j]
            K.append(np.asarray(f(X), dtype=float))
        out = np.array(x, dtype=float)
        for s in range(STAGES):
            if B[s] != 0.0:
                out = out + (h * B[s]) * K[s]
        return out

    return step


def casadi_step(f: Any, n: int, n_p: int, name: str = "rk8_step") -> Any:
    """CasADi function ``(x, h, p) -> x_next`` of one step of ``x' = f(x, p)[0]``.

    ``f`` is a ``casadi.Function``; the step is an MX graph calling it once per
    stage, so CasADi's algorithmic differentiation of the step is independent
    of the hand-written sensitivity recursion of the C driver.

    Parameters
    ----------
    f : casadi.Function
        ``(x, p) -> (xdot, ...)``; only its first output is used.
    n : int
        State dimension.
    n_p : int
        Number of parameters.
    name : str, optional
        Name of the returned function (default ``"rk8_step"``).

    Returns
    -------
    casadi.Function
        ``(x[n], h, p[n_p]) -> x_next``.

    Examples
    --------
    >>> import casadi as ca
    >>> x, p = ca.SX.sym("x"), ca.SX.sym("p")
    >>> step = casadi_step(ca.Function("f", [x, p], [p * x]), 1, 1)
    >>> bool(abs(float(step(1.0, 0.5, -1.0)) - np.exp(-0.5)) < 1e-9)
    True
    """
    import casadi as ca

    a = matrix()
    x, h, p = ca.MX.sym("x", n), ca.MX.sym("h"), ca.MX.sym("p", n_p)
    K: list[Any] = []
    for s in range(STAGES):
        X = x
        for j in range(s):
            if a[s, j] != 0.0:
                X = X + (h * a[s, j]) * K[j]
        K.append(f.call([X, p])[0])
    out = x
    for s in range(STAGES):
        if B[s] != 0.0:
            out = out + (h * B[s]) * K[s]
    return ca.Function(name, [x, h, p], [out], ["x", "h", "p"], ["x_next"])


def c_tableau() -> str:
    """C definitions of the tableau for the stride driver (``WK_STAGES``, ``wk_a``, ``wk_b``)."""
    a = matrix()
    rows = ",\n".join("  {" + ", ".join(repr(float(v)) for v in row) + "}" for row in a)
    b = ", ".join(repr(float(v)) for v in B)
    return (f"#define WK_STAGES {STAGES}\n"
            "/* Dormand-Prince RK8(7)13M, 8th-order weights (Hairer's DOP853 coefficients) */\n"
            f"static const double wk_a[WK_STAGES][WK_STAGES] = {{\n{rows}\n}};\n"
            f"static const double wk_b[WK_STAGES] = {{{b}}};\n")
