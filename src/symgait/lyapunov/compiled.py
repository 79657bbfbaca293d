"""Compile a CasADi function to C once and load it back (``casadi.external``).

The generated C goes through :func:`symgait.codegen.build.load_external`
(cached by the hash of the source, self-repairing), so a stepping loop built as a CasADi
``fold``/``mapaccum`` runs as one compiled C loop.  Without a C compiler the
CasADi virtual machine evaluates the same function (slower, same values).

Examples
--------
>>> import casadi as ca
>>> x = ca.SX.sym("x")
>>> f = compiled(ca.Function("sq_demo", [x], [x * x]))
>>> float(f(3.0))
9.0
"""

from __future__ import annotations

from typing import Any


def compiled(fun: Any) -> Any:
    """``fun`` as a compiled ``casadi.Function`` (or ``fun`` itself without a compiler).

    Parameters
    ----------
    fun : casadi.Function
        The function to generate as C and load.

    Returns
    -------
    casadi.Function
        The loaded ``casadi.external`` (same inputs and outputs), or ``fun``
        when no C compiler is available.
    """
    from symgait.codegen.build import load_external

    return load_external(fun)


class Buffered:
    """Call a ``casadi.Function`` through its zero-copy buffer interface (``Function.buffer``).

    Dense inputs and outputs only.  An input given with fewer columns than
    the function expects (e.g. one parameter column for a ``mapaccum`` that
    maps it) is repeated over the columns.  Outputs come back as fresh 2-D
    NumPy arrays.  The ordinary call converts through ``casadi.DM``, which
    dominates the cost of a short compiled loop.  The buffers are shared, so a
    call holds a lock: threads (a threaded Dask worker) take turns.

    Examples
    --------
    >>> import casadi as ca, numpy as np
    >>> x, p = ca.SX.sym("x", 2), ca.SX.sym("p")
    >>> f = Buffered(ca.Function("scale_demo", [x, p], [p * x]).map(3))
    >>> f(np.arange(6.0), 2.0)[0].tolist()
    [[0.0, 4.0, 8.0], [2.0, 6.0, 10.0]]
    """

    def __init__(self, fun: Any) -> None:
        import threading

        import numpy as np

        self.fun = fun
        self._lock = threading.Lock()
        self._buf, self._trigger = fun.buffer()
        self._in_shape = [fun.size_in(i) for i in range(fun.n_in())]
        self._out_shape = [fun.size_out(i) for i in range(fun.n_out())]
        self._args = [np.zeros(r * c) for r, c in self._in_shape]
        self._res = [np.zeros(r * c) for r, c in self._out_shape]
        for i, a in enumerate(self._args):
            self._buf.set_arg(i, memoryview(a))
        for i, r in enumerate(self._res):
            self._buf.set_res(i, memoryview(r))

    def __call__(self, *args: Any) -> list:
        import numpy as np

        with self._lock:
            for a, (rows, cols), v in zip(self._args, self._in_shape, args, strict=True):
                v = np.asarray(v, dtype=float).ravel(order="F")
                if v.size == a.size:
                    a[...] = v
                else:  # column-major: repeat one column over all columns
                    a.reshape(cols, rows)[...] = v.reshape(-1)[:rows]
            self._trigger()
            return [r.reshape(cols, rows).T.copy() for r, (rows, cols) in
                    zip(self._res, self._out_shape, strict=True)]
