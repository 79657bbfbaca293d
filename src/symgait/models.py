"""The registry of models: where each model's derivation, checks and CLI live.

A model is a subpackage with a ``model`` module that defines

``NAME``
    the model key (``derivations/<NAME>/``, ``--model NAME``);
``DERIVATION_MODULES``
    the modules whose source code produces the derivation (the cache key);
``derive() -> DerivationSet``
    the SymPy derivation (slow; called only through :func:`derivation`);
``errata(ds) -> list[Erratum]``
    printed-versus-derived comparison;
``CHECK_MODULES``
    modules that register checks with :func:`symgait.verify.checks.check`;

and optionally ``report_section(outdir, full) -> str`` (Markdown for the
reproduction report, writing its figures into ``outdir``) and
``add_cli(subparsers)`` (its ``symgait`` subcommands).

Examples
--------
>>> from symgait.models import available_models
>>> "standing" in available_models()
True
"""

from __future__ import annotations

import importlib
import importlib.util
from types import ModuleType
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # SymPy stays unimported until a derivation is asked for
    from symgait.symbolic.derivation import DerivationSet

#: Model key -> module path, in report order.
MODEL_MODULES: dict[str, str] = {
    "standing": "symgait.standing.model",
    "walking": "symgait.walking.model",
    "floquet": "symgait.floquet.model",
    "lyapunov": "symgait.lyapunov.model",
    "walkers": "symgait.walkers.model",
    "gait": "symgait.gait.model",
}


def available_models() -> list[str]:
    """Model keys whose ``model`` module exists in this installation."""
    out = []
    for name, mod in MODEL_MODULES.items():
        try:
            found = importlib.util.find_spec(mod) is not None
        except ModuleNotFoundError:
            found = False
        if found:
            out.append(name)
    return out


def model_module(name: str) -> ModuleType:
    """Import and return the ``model`` module of model ``name``.

    Parameters
    ----------
    name : str
        A model key of :data:`MODEL_MODULES` (``"standing"``, ``"walking"``, ...).

    Returns
    -------
    module
        The plug-in module ``symgait.<pkg>.model``.

    Raises
    ------
    InputError
        If ``name`` is not a model key (argument ``model``).

    Examples
    --------
    >>> model_module("standing").NAME
    'standing'
    >>> model_module("nope")
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: model = 'nope' is not allowed: must be one of ...
    """
    if name not in MODEL_MODULES:
        from symgait.errors import InputError

        raise InputError("model", name, "must be one of " + ", ".join(available_models()))
    return importlib.import_module(MODEL_MODULES[name])


def derivation(name: str) -> DerivationSet:
    """The (cached) derivation of model ``name``; see :mod:`symgait.symbolic.cache`.

    Parameters
    ----------
    name : str
        A model key with a symbolic derivation (see :func:`derivable_models`).

    Returns
    -------
    DerivationSet
        The model's derivation (shared between callers: do not mutate it).

    Raises
    ------
    InputError
        If ``name`` is not a model key (argument ``model``).
    """
    from symgait.symbolic.cache import cached_derivation

    return cached_derivation(model_module(name))


def derivable_models() -> list[str]:
    """Models that define a symbolic derivation (``derive``)."""
    return [n for n in available_models() if hasattr(model_module(n), "derive")]
