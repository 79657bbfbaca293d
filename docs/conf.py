"""Sphinx configuration: the reference documentation of symgait.

Build with ``sphinx-build -W -b html docs docs/_build/html`` (warnings are
errors).  The API pages are generated from the docstrings (autodoc +
numpydoc); the derivations are the generated Markdown of ``derivations/``
(LaTeX rendered by MathJax).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))
os.environ.setdefault("MPLBACKEND", "Agg")

import symgait  # noqa: E402

#: Packages with an API page, in the order of the index.
API_PACKAGES = {
    "standing": "Standing biped (Yang 2007, ch. 3)",
    "walking": "Hof walking model (Corvino 2024)",
    "floquet": "Floquet multipliers from stride data (Khazenifard 2017)",
    "lyapunov": "Switching controller and Lyapunov spectra (Yang 2007, ch. 2, 4, 5)",
    "walkers": "Walkers with exact Floquet multipliers",
    "gait": "From a gait recording to stability numbers",
}


def _intro(doc: str) -> list[str]:
    """The package docstring up to its first numpydoc section (its examples run as doctests)."""
    lines = doc.splitlines()
    for i in range(len(lines) - 1):
        if lines[i].strip() and set(lines[i + 1].strip()) == {"-"}:
            return lines[:i]
    return lines


def _write_api_pages() -> None:
    """One page per package listing every name of its ``__all__`` (in sync by construction)."""
    import importlib
    import inspect

    out = Path(__file__).parent / "api" / "generated"
    out.mkdir(parents=True, exist_ok=True)
    for name, title in API_PACKAGES.items():
        try:
            mod = importlib.import_module(f"symgait.{name}")
        except ModuleNotFoundError:
            continue
        intro = _intro(inspect.getdoc(mod) or "")
        lines = [f"# `symgait.{name}`: {title}", "", "```{eval-rst}",
                 f".. module:: symgait.{name}", "", *intro, ""]
        for member in getattr(mod, "__all__", ()):
            obj = getattr(mod, member)
            kind = "autoclass" if inspect.isclass(obj) else "autofunction"
            if not callable(obj):
                kind = "autodata"
            lines += [f".. {kind}:: symgait.{name}.{member}", ""]
        lines.append("```")
        text = "\n".join(lines) + "\n"
        page = out / f"{name}.md"
        if not page.exists() or page.read_text() != text:
            page.write_text(text)


_write_api_pages()

project = "symgait"
author = "the symgait developers"
copyright = "2026, the symgait developers"
release = symgait.__version__
version = ".".join(release.split(".")[:2])

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "numpydoc",
    "myst_parser",
]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
myst_enable_extensions = ["dollarmath", "amsmath"]
myst_heading_anchors = 3
exclude_patterns = ["_build", "**/.ipynb_checkpoints"]
suppress_warnings = ["myst.header", "myst.xref_missing"]

autodoc_default_options = {"members": False, "undoc-members": False}
autodoc_typehints = "none"
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False

html_theme = "alabaster"
html_title = f"symgait {release}"
html_static_path: list[str] = []
