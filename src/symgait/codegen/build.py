"""Compile generated C once and load it: the one build path of symgait.

Shared libraries are cached in ``<cache>/codegen`` under the hash of their
sources and compiler flags.  The cache repairs itself: a library that fails
to load (truncated by a full disk or an interrupted copy, built for another
machine, damaged) is deleted and rebuilt once; if it still fails the error
says so.  Without a C compiler the callers fall back to CasADi's evaluator.

Examples
--------
>>> lib = load_ctypes({"sq_demo.c": "double sq(double x) { return x * x; }"}, "sq_demo")
>>> import ctypes
>>> lib.sq.restype, lib.sq.argtypes = ctypes.c_double, [ctypes.c_double]
>>> lib.sq(3.0)
9.0
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import shutil
import subprocess
import tempfile
import threading
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, TypeVar

__all__ = ["compile_shared", "compiler", "load_ctypes", "load_external", "casadi_c_source"]

T = TypeVar("T")
_LOCK = threading.RLock()
_LOADED: dict[tuple[str, str], Any] = {}
DEFAULT_FLAGS: tuple[str, ...] = ("-O2",)


def compiler() -> str | None:
    """The C compiler used: ``$CC``, else ``cc``, ``gcc`` or ``clang`` on ``PATH``.

    Returns
    -------
    str or None
        The compiler command, or ``None`` when there is none.

    Examples
    --------
    >>> compiler() is None or isinstance(compiler(), str)
    True
    """
    cc = os.environ.get("CC")
    if cc and shutil.which(cc):
        return cc
    for cand in ("cc", "gcc", "clang"):
        if shutil.which(cand):
            return cand
    return None


def _library_path(c_files: dict[str, str], tag: str, flags: Sequence[str]) -> Path:
    from symgait.symbolic.cache import cache_dir

    h = hashlib.sha256()
    for name in sorted(c_files):
        h.update(name.encode() + b"\0" + c_files[name].encode() + b"\0")
    h.update(" ".join(flags).encode())
    return cache_dir() / "codegen" / f"lib{tag}-{h.hexdigest()[:20]}.so"


def compile_shared(c_files: dict[str, str], tag: str, *,
                   flags: Sequence[str] = DEFAULT_FLAGS) -> Path:
    """Compile C sources into a shared library, cached by their hash.

    Parameters
    ----------
    c_files : dict
        ``{filename: text}``; ``.c`` files are compiled, ``.h`` files included.
    tag : str
        Readable part of the library's file name.
    flags : sequence of str
        Compiler flags besides ``-fPIC -shared`` (default ``-O2``; a very
        large generated file may compile faster with ``-O1``).

    Returns
    -------
    pathlib.Path
        The cached library.

    Raises
    ------
    RuntimeError
        No compiler, or the compilation failed (its messages are included).

    Examples
    --------
    >>> compile_shared({"one_demo.c": "int one(void) { return 1; }"}, "one_demo").suffix
    '.so'
    """
    cc = compiler()
    if cc is None:
        raise RuntimeError("no C compiler found (set CC)")
    lib = _library_path(c_files, tag, flags)
    if lib.exists():
        return lib
    lib.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        for name, text in c_files.items():
            Path(tmp, name).write_text(text)
        sources = [str(Path(tmp, n)) for n in sorted(c_files) if n.endswith(".c")]
        tmp_lib = Path(tmp, lib.name)
        cmd = [cc, *flags, "-fPIC", "-shared", "-o", str(tmp_lib), *sources, "-lm"]
        proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
        if proc.returncode != 0:
            raise RuntimeError(f"C compilation failed: {' '.join(cmd)}\n{proc.stderr}")
        staged = lib.parent / f".{lib.name}.{os.getpid()}.{threading.get_ident()}.tmp"
        shutil.copyfile(tmp_lib, staged)
        os.replace(staged, lib)
    return lib


def _load_repairing(c_files: dict[str, str], tag: str, flags: Sequence[str], kind: str,
                    loader: Callable[[Path], T]) -> T:
    """Load the cached library with ``loader`` (once per process); on failure rebuild it once."""
    memo = (str(_library_path(c_files, tag, flags)), kind)
    with _LOCK:
        if memo not in _LOADED:
            _LOADED[memo] = _load_now(c_files, tag, flags, loader)
        return _LOADED[memo]


def _load_now(c_files: dict[str, str], tag: str, flags: Sequence[str],
              loader: Callable[[Path], T]) -> T:
    lib = compile_shared(c_files, tag, flags=flags)
    try:
        return loader(lib)
    except Exception as first:  # noqa: BLE001 - any load failure means a bad cache entry
        lib.unlink(missing_ok=True)
        lib = compile_shared(c_files, tag, flags=flags)
        try:
            return loader(lib)
        except Exception as second:  # noqa: BLE001
            raise RuntimeError(
                f"the compiled library {lib} cannot be loaded even after rebuilding it "
                f"({second}; first attempt: {first}); remove {lib.parent} and retry"
            ) from second


def load_ctypes(c_files: dict[str, str], tag: str, *,
                flags: Sequence[str] = DEFAULT_FLAGS) -> ctypes.CDLL:
    """Compile (cached) and load C sources with :mod:`ctypes`, repairing a bad cache entry.

    Parameters
    ----------
    c_files : dict
        ``{filename: text}``.
    tag : str
        Readable part of the library's file name.
    flags : sequence of str
        Compiler flags.

    Returns
    -------
    ctypes.CDLL
        The loaded library.

    Examples
    --------
    >>> lib = load_ctypes({"two_demo.c": "int two(void) { return 2; }"}, "two_demo")
    >>> lib.two()
    2
    """
    return _load_repairing(c_files, tag, flags, "ctypes", lambda p: ctypes.CDLL(str(p)))


def casadi_c_source(fun: Any) -> str:
    """CasADi's generated C of ``fun`` (double precision, ``long long`` integers).

    Parameters
    ----------
    fun : casadi.Function
        The function.

    Returns
    -------
    str
        The C source text.

    Examples
    --------
    >>> import casadi as ca
    >>> x = ca.SX.sym("x")
    >>> "cube_demo" in casadi_c_source(ca.Function("cube_demo", [x], [x ** 3]))
    True
    """
    import casadi as ca

    name = fun.name()
    with tempfile.TemporaryDirectory() as tmp:
        cg = ca.CodeGenerator(f"{name}.c", {"casadi_real": "double",
                                            "casadi_int": "long long int"})
        cg.add(fun)
        cg.generate(tmp + "/")
        return Path(tmp, f"{name}.c").read_text()


def load_external(fun: Any, c_files: dict[str, str] | None = None, *,
                  flags: Sequence[str] = DEFAULT_FLAGS) -> Any:
    """``fun`` compiled to C and loaded back with ``casadi.external`` (cached, self-repairing).

    Without a C compiler ``fun`` itself is returned (CasADi's evaluator:
    slower, same values).

    Parameters
    ----------
    fun : casadi.Function
        The function.
    c_files : dict, optional
        Its C sources (default: :func:`casadi_c_source`).
    flags : sequence of str
        Compiler flags.

    Returns
    -------
    casadi.Function
        The compiled function (same inputs and outputs).

    Examples
    --------
    >>> import casadi as ca
    >>> x = ca.SX.sym("x")
    >>> f = load_external(ca.Function("sq_ext_demo", [x], [x * x]))
    >>> float(f(3.0))
    9.0
    """
    import casadi as ca

    if compiler() is None:
        return fun
    name = fun.name()
    files = c_files if c_files is not None else {f"{name}.c": casadi_c_source(fun)}
    return _load_repairing(files, name, flags, "casadi",
                          lambda p: ca.external(name, str(p)))
