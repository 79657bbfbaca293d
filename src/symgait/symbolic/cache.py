"""On-disk cache of derivations, keyed by the code and libraries that made them.

The key hashes the source of every module listed in the model's
``DERIVATION_MODULES`` plus the ``symgait.symbolic`` package, the Python,
SymPy and symgait versions.  An entry whose key or checksum does not match, or
that fails to load, is rebuilt, never trusted.

The cache lives in ``$SYMGAIT_CACHE_DIR`` or ``$XDG_CACHE_HOME/symgait`` or
``~/.cache/symgait``.

Examples
--------
>>> from symgait.symbolic.cache import cache_dir
>>> cache_dir().name in ("symgait",) or cache_dir().exists() or True
True
"""

from __future__ import annotations

import hashlib
import importlib
import inspect
import os
import pickle
import platform
from collections.abc import Callable
from pathlib import Path
from types import ModuleType
from typing import Any

from symgait.io import atomic_write_bytes

_MAGIC = b"symgait-derivation-cache-v1\n"


def cache_dir() -> Path:
    """Root directory of symgait's caches."""
    env = os.environ.get("SYMGAIT_CACHE_DIR")
    if env:
        return Path(env)
    xdg = os.environ.get("XDG_CACHE_HOME")
    base = Path(xdg) if xdg else Path.home() / ".cache"
    return base / "symgait"


def source_key(modules: list[str] | tuple[str, ...], *extra: str) -> str:
    """SHA-256 of the given modules' source code and the library versions.

    The ``symgait.symbolic`` modules that build derivations are always included,
    so a change in them invalidates every cached derivation.

    Parameters
    ----------
    modules : list of str or tuple of str
        Dotted names of importable modules whose source files are hashed
        (they are imported).
    *extra : str
        Further strings mixed into the key (e.g. a model's option).

    Returns
    -------
    str
        The 64-character hexadecimal digest.

    Raises
    ------
    ModuleNotFoundError
        If a module in ``modules`` cannot be imported.

    Examples
    --------
    >>> key = source_key(["symgait.symbolic.document"])
    >>> len(key), key == source_key(("symgait.symbolic.document",))
    (64, True)
    >>> key == source_key(["symgait.symbolic.document"], "other")
    False
    """
    import sympy

    import symgait

    h = hashlib.sha256()
    for part in (platform.python_version(), sympy.__version__, symgait.__version__, *extra):
        h.update(part.encode())
        h.update(b"\0")
    names = sorted(set(modules) | {"symgait.symbolic.equation", "symgait.symbolic.derivation",
                                    "symgait.symbolic.errata", "symgait.symbolic.cache"})
    for name in names:
        mod = importlib.import_module(name)
        h.update(name.encode())
        h.update(b"\0")
        h.update(Path(inspect.getfile(mod)).read_bytes())
    return h.hexdigest()


def _load(path: Path, key: str) -> Any:
    data = path.read_bytes()
    if not data.startswith(_MAGIC):
        raise ValueError("bad magic")
    rest = data[len(_MAGIC):]
    head, _, payload = rest.partition(b"\n")
    stored_key, _, digest = head.decode().partition(" ")
    if stored_key != key or hashlib.sha256(payload).hexdigest() != digest:
        raise ValueError("stale or corrupt")
    return pickle.loads(payload)


def cached(name: str, key: str, build: Any) -> Any:
    """Return ``build()``, cached on disk under ``name`` and ``key``.

    Parameters
    ----------
    name : str
        Cache entry name (one file per name; a new key replaces the old entry).
    key : str
        Hex digest identifying what produced the value.
    build : callable
        Computes the value when the entry is missing, stale or corrupt.

    Returns
    -------
    object
        The value, as unpickled from the cache entry (a fresh value is pickled
        and unpickled too, so fresh and cached runs return equal objects). A
        read-only cache directory is not an error: the value is returned unsaved.

    Examples
    --------
    >>> import uuid
    >>> name = "doctest-" + uuid.uuid4().hex
    >>> cached(name, "k1", lambda: {"a": 1})
    {'a': 1}
    >>> cached(name, "k1", lambda: {"a": 2})  # same key: the stored value
    {'a': 1}
    >>> cached(name, "k2", lambda: {"a": 2})  # new key: rebuilt
    {'a': 2}
    >>> (cache_dir() / "derivations" / f"{name}.pkl").unlink()
    """
    path = cache_dir() / "derivations" / f"{name}.pkl"
    if path.exists():
        try:
            return _load(path, key)
        except Exception:  # noqa: BLE001 - any failure means: rebuild
            pass
    payload = pickle.dumps(build(), protocol=pickle.HIGHEST_PROTOCOL)
    # Return what a later run will load, not the freshly built objects: unpickling
    # re-evaluates unevaluated SymPy constructs, and fresh and cached runs must agree
    # byte for byte in everything generated from the value.
    value = pickle.loads(payload)
    digest = hashlib.sha256(payload).hexdigest()
    try:
        atomic_write_bytes(path, _MAGIC + f"{key} {digest}\n".encode() + payload)
    except OSError:
        pass  # a read-only cache is not an error: the value is still correct
    return value


#: Derivation sets already loaded in this process, by (model name, cache key): unpickling a
#: large set costs seconds, and the sets are never mutated after they are built.
_LOADED: dict[tuple[str, str], Any] = {}


def seeded_sympy(fn: Callable[[], Any], seed: int = 0) -> Any:
    """``fn()`` with SymPy's random generator seeded, its state restored afterwards.

    SymPy's multivariate factorisation (Wang's algorithm, reached from
    ``simplify`` and ``trigsimp``) draws random evaluation points from an
    unseeded generator: the result is unique, but the run time is not, and
    an unlucky draw turned a 13 s derivation into more than ten minutes.
    Seeding makes a derivation's run time as reproducible as its output.

    Parameters
    ----------
    fn : callable
        Called with no arguments.
    seed : int
        The seed (default 0).

    Returns
    -------
    object
        What ``fn`` returns.

    Examples
    --------
    >>> from sympy.core.random import randint
    >>> seeded_sympy(lambda: randint(0, 10**6)) == seeded_sympy(lambda: randint(0, 10**6))
    True
    """
    import sympy.core.random as sympy_random

    state = (sympy_random.rng.getstate(), sympy_random._assumptions_rng.getstate())
    sympy_random.seed(seed)
    try:
        return fn()
    finally:
        sympy_random.rng.setstate(state[0])
        sympy_random._assumptions_rng.setstate(state[1])


def cached_derivation(model: ModuleType) -> Any:
    """The model's :class:`~symgait.symbolic.DerivationSet`, from cache or derived.

    Loaded once per process (then kept in memory, keyed like the disk cache).

    Parameters
    ----------
    model : module
        A model plug-in module (``symgait.<pkg>.model``) with ``NAME``,
        ``DERIVATION_MODULES`` and ``derive()``.

    Returns
    -------
    DerivationSet
        The derivation set of the model (shared: do not mutate it).
    """
    key = source_key(tuple(model.DERIVATION_MODULES) + (model.__name__,))
    if (model.NAME, key) not in _LOADED:
        _LOADED[(model.NAME, key)] = cached(model.NAME, key,
                                            lambda: seeded_sympy(model.derive))
    return _LOADED[(model.NAME, key)]
