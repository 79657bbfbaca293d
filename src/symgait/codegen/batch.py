"""Compile generated C once, load it with ctypes, evaluate NumPy batches.

Evaluation hands NumPy buffers straight to the compiled batch loop: no
per-element Python work and no ``casadi.DM`` conversion.  ctypes releases the
GIL during the call, so large batches are split over threads.  Compiled
libraries are built and cached by :mod:`symgait.codegen.build`.  When no C compiler is
found the same function is evaluated through CasADi (slower, same values).
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import threading
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np

from symgait.codegen.build import compile_shared, compiler, load_ctypes
from symgait.symbolic.derivation import FunctionSpec

__all__ = ["CompiledFunction", "compile_function", "compile_shared", "compiler"]

_LOCK = threading.Lock()
_LOADED: dict[str, Any] = {}


class CompiledFunction:
    """A generated function, callable on NumPy arrays.

    Parameters
    ----------
    spec : FunctionSpec
        The function to build.
    backend : {"auto", "c", "casadi"}
        ``"c"`` compiles the generated C (``"auto"`` does so when a compiler is
        present); ``"casadi"`` evaluates the ``casadi.Function`` directly.

    Notes
    -----
    Call with keyword arguments named like the spec's inputs.  Each input is
    an array of shape ``(n, size)`` (one row per evaluation) or ``(size,)``
    (shared by all rows).  The result maps every output name to an array of
    shape ``(n, size)``, Jacobians to ``(n, rows, cols)``.

    Examples
    --------
    >>> import sympy as sp
    >>> from symgait.symbolic import FunctionSpec
    >>> x, p = sp.symbols("x p")
    >>> f = CompiledFunction(FunctionSpec("scale_cf", (("x", (x,)), ("p", (p,))),
    ...                                   (("y", (p * x,)),)))
    >>> f(x=[[1.0], [2.0]], p=[10.0])["y"].ravel().tolist()
    [10.0, 20.0]
    """

    def __init__(self, spec: FunctionSpec, backend: str = "auto") -> None:
        from symgait.codegen.casadi_bridge import casadi_function

        self.spec = spec
        self.casadi = casadi_function(spec)
        f = self.casadi
        self.input_names = [f.name_in(k) for k in range(f.n_in())]
        self.output_names = [f.name_out(j) for j in range(f.n_out())]
        self.input_sizes = [f.nnz_in(k) for k in range(f.n_in())]
        self.output_sizes = [f.nnz_out(j) for j in range(f.n_out())]
        self._shapes = {}
        in_sizes = dict(zip(self.input_names, self.input_sizes, strict=True))
        for out_name, in_name in spec.jacobians:
            rows = len(dict(spec.outputs)[out_name])
            self._shapes[f"jac_{out_name}_{in_name}"] = (rows, in_sizes[in_name])
        if backend not in ("auto", "c", "casadi"):
            raise ValueError("backend must be 'auto', 'c' or 'casadi'")
        self._lib_fn = None
        if backend == "c" or (backend == "auto" and compiler() is not None):
            self._lib_fn = self._load()
        self.backend = "c" if self._lib_fn is not None else "casadi"

    def _load(self) -> Any:
        from symgait.codegen.cgen import generate_c

        src = generate_c(self.spec, self.casadi)
        key = hashlib.sha256("".join(src[k] for k in sorted(src)).encode()).hexdigest()
        with _LOCK:
            if key not in _LOADED:
                lib = load_ctypes(src, self.spec.name)
                fn = getattr(lib, f"{self.spec.name}_batch")
                fn.restype = ctypes.c_int
                fn.argtypes = [
                    ctypes.c_longlong,
                    ctypes.POINTER(ctypes.c_void_p),
                    ctypes.POINTER(ctypes.c_longlong),
                    ctypes.POINTER(ctypes.c_void_p),
                ]
                _LOADED[key] = (lib, fn)
            return _LOADED[key][1]

    def _prepare(self, inputs: dict[str, Any]) -> tuple[int, list[np.ndarray], list[int]]:
        unknown = set(inputs) - set(self.input_names)
        if unknown:
            raise TypeError(f"unknown inputs {sorted(unknown)}; expected {self.input_names}")
        arrays, strides, n = [], [], None
        for name, size in zip(self.input_names, self.input_sizes, strict=True):
            if name not in inputs:
                raise TypeError(f"missing input {name!r}")
            a = np.ascontiguousarray(np.asarray(inputs[name], dtype=np.float64))
            if a.ndim == 1 and a.shape[0] == size:
                strides.append(0)
            elif a.ndim == 2 and a.shape[1] == size:
                if n is not None and a.shape[0] != n:
                    raise ValueError(f"input {name!r} has {a.shape[0]} rows, expected {n}")
                n = a.shape[0]
                strides.append(size)
            else:
                raise ValueError(f"input {name!r} must have shape (n, {size}) or ({size},)")
            arrays.append(a)
        return (1 if n is None else n), arrays, strides

    def __call__(self, **inputs: Any) -> dict[str, np.ndarray]:
        n, arrays, strides = self._prepare(inputs)
        outs = [np.empty((n, s)) for s in self.output_sizes]
        if self._lib_fn is not None:
            self._run_c(n, arrays, strides, outs)
        else:
            self._run_casadi(n, arrays, strides, outs)
        result = {}
        for name, o in zip(self.output_names, outs, strict=True):
            result[name] = o.reshape(n, *self._shapes[name]) if name in self._shapes else o
        return result

    def _run_c(self, n: int, arrays: list[np.ndarray], strides: list[int],
               outs: list[np.ndarray]) -> None:
        threads = min(os.cpu_count() or 1, 8) if n >= 200_000 else 1
        bounds = np.linspace(0, n, threads + 1).astype(np.int64)

        def chunk(lo: int, hi: int) -> int:
            ins = (ctypes.c_void_p * len(arrays))(*[
                a.ctypes.data + (lo * s * 8) for a, s in zip(arrays, strides, strict=True)
            ])
            st = (ctypes.c_longlong * len(strides))(*strides)
            res = (ctypes.c_void_p * len(outs))(*[
                o.ctypes.data + lo * o.shape[1] * 8 for o in outs
            ])
            return self._lib_fn(hi - lo, ins, st, res)

        if threads == 1:
            codes = [chunk(0, n)]
        else:
            with ThreadPoolExecutor(threads) as ex:
                codes = list(ex.map(chunk, bounds[:-1].tolist(), bounds[1:].tolist()))
        if any(codes):
            raise RuntimeError(f"{self.spec.name}_batch failed")

    def _run_casadi(self, n: int, arrays: list[np.ndarray], strides: list[int],
                    outs: list[np.ndarray]) -> None:
        fmap = self.casadi.map(n, "serial")
        args = [a.reshape(1, -1).T if s == 0 else a.T for a, s in zip(arrays, strides, strict=True)]
        args = [np.repeat(a, n, axis=1) if a.shape[1] == 1 and n > 1 else a for a in args]
        res = fmap(*args)
        res = res if isinstance(res, (list, tuple)) else [res]
        for o, r in zip(outs, res, strict=True):
            o[...] = np.asarray(r).T


def compile_function(spec: FunctionSpec, backend: str = "auto") -> CompiledFunction:
    """Build (and cache) the compiled function for ``spec``.

    Parameters
    ----------
    spec : FunctionSpec
        The function to build.
    backend : {"auto", "c", "casadi"}
        See :class:`CompiledFunction`.

    Returns
    -------
    CompiledFunction
        Callable on NumPy batches.

    Examples
    --------
    >>> import sympy as sp
    >>> from symgait.symbolic import FunctionSpec
    >>> x = sp.Symbol("x")
    >>> f = compile_function(FunctionSpec("half_cf", (("x", (x,)),), (("y", (x / 2,)),)))
    >>> f(x=[[1.0], [4.0]])["y"].ravel().tolist()
    [0.5, 2.0]
    """
    return CompiledFunction(spec, backend)
