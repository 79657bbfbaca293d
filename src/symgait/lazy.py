"""Lazy public names of a package (PEP 562), so that importing it stays light.

Every model package lists its public names with the module that defines
them; :func:`lazy_exports` turns that table into the package's
``__getattr__``, ``__dir__`` and ``__all__``, so a name's module (and SymPy,
CasADi or SciPy behind it) is imported only when the name is first used.

Examples
--------
>>> getattr_, dir_, all_ = lazy_exports("symgait", {"dumps": "symgait.results",
...                                                 "Error": "errors:InputError"})
>>> all_
['Error', 'dumps']
>>> getattr_("Error").__name__
'InputError'
>>> getattr_("nothing")
Traceback (most recent call last):
...
AttributeError: module 'symgait' has no attribute 'nothing'
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable, Mapping
from typing import Any


def lazy_exports(
    package: str, where: Mapping[str, str]
) -> tuple[Callable[[str], Any], Callable[[], list[str]], list[str]]:
    """The ``__getattr__``, ``__dir__`` and ``__all__`` of a package with lazy public names.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    where : mapping of str to str
        Public name -> defining module, either absolute (``"symgait.walking.maps"``)
        or relative to ``package`` (``"maps"``); ``"module:attr"`` exports the
        module's ``attr`` under the public name.

    Returns
    -------
    tuple
        ``(__getattr__, __dir__, __all__)``: the first imports the defining
        module on first use and raises ``AttributeError`` for unknown names;
        the second lists the package's own attributes and the public names;
        ``__all__`` is the sorted list of public names.

    Examples
    --------
    >>> g, d, a = lazy_exports("symgait", {"InputError": "errors"})
    >>> g("InputError").__module__, a
    ('symgait.errors', ['InputError'])
    """
    table = dict(where)
    names = sorted(table)

    def __getattr__(name: str) -> Any:
        if name not in table:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        module, _, attr = table[name].partition(":")
        if not module.startswith("symgait."):
            module = f"{package}.{module}"
        return getattr(importlib.import_module(module), attr or name)

    def __dir__() -> list[str]:
        return sorted(set(vars(sys.modules[package])) | set(names))

    return __getattr__, __dir__, names
