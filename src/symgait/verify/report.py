"""``symgait reproduce``: checks, errata, coverage, figures and tables in one report folder.

The folder is built in a temporary sibling directory and moved into place
only when complete (:func:`symgait.io.output_directory`), so an interrupted
run leaves the previous report intact, and a file or a foreign directory at
the destination is refused before any work starts.
"""

from __future__ import annotations

import json
import os
import time
from collections import Counter
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from symgait.io import output_directory, write_text

__all__ = ["coverage_table", "reproduce"]


def md_cell(text: object) -> str:
    r"""``text`` as one cell of a Markdown table: ``|`` escaped, newlines joined.

    Parameters
    ----------
    text : object
        The cell's content (``str()`` is taken).

    Returns
    -------
    str
        The escaped text.

    Examples
    --------
    >>> print(md_cell("max |multiplier|"))
    max \|multiplier\|
    """
    return str(text).replace("|", "\\|").replace("\n", " ")


def coverage_table(items: Sequence[Any]) -> list[str]:
    """Markdown lines of the coverage table: counts per verdict, then one row per item.

    Parameters
    ----------
    items : sequence of CoverageItem
        From :func:`symgait.verify.coverage.coverage`.

    Returns
    -------
    list of str
        The lines.

    Examples
    --------
    >>> from symgait.verify.coverage import CoverageItem
    >>> coverage_table([CoverageItem("yang2007", "Table 3.3", "agrees", "60 kg", "x")])[0]
    'Verdicts: agrees 1.'
    """
    counts = Counter(i.verdict for i in items)
    lines = ["Verdicts: " + ", ".join(f"{v} {n}" for v, n in sorted(counts.items())) + ".", "",
             "| seed | item | verdict | detail | where |", "|---|---|---|---|---|"]
    for i in items:
        lines.append(f"| {i.seed} | {md_cell(i.item)} | {i.verdict} | {md_cell(i.detail)} | "
                     f"{md_cell(i.where)} |")
    return lines


def report_section(name: str, outdir: str, full: bool) -> str:
    """The report section of model ``name``, figures written to ``outdir`` (for workers).

    Parameters
    ----------
    name : str
        Model key.
    outdir : str
        Folder for the figures.
    full : bool
        Full-size studies.

    Returns
    -------
    str
        Markdown (empty when the model has no section).

    Examples
    --------
    >>> report_section("no-such-model", ".", False)
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: model = 'no-such-model' is not allowed: must be one of ...
    """
    import matplotlib

    matplotlib.use("Agg")
    from symgait.models import model_module

    mod = model_module(name)
    if not hasattr(mod, "report_section"):
        return ""
    return mod.report_section(Path(outdir), full)


def reproduce(out: str | os.PathLike[str], *, full: bool = False,
              models: list[str] | None = None, jobs: int = 1) -> Path:
    """Write ``report.md``, ``checks.json``, ``errata.json``, ``coverage.json`` and figures.

    Parameters
    ----------
    out : path-like
        Report folder: new, empty, or a folder an earlier run wrote (replaced
        when the run completes).
    full : bool
        Also run heavy checks and full-size studies.
    models : list of str, optional
        Models to include (default: all).
    jobs : int
        Worker processes for the checks and the report sections (the report
        does not depend on it).

    Returns
    -------
    pathlib.Path
        ``out``.

    Examples
    --------
    >>> reproduce("symgait-report", models=["standing"])  # doctest: +SKIP
    PosixPath('symgait-report')
    """
    import matplotlib

    matplotlib.use("Agg")

    from symgait import __version__
    from symgait.models import available_models, derivable_models
    from symgait.verify.checks import run_checks
    from symgait.verify.coverage import coverage

    names = models or available_models()
    with output_directory(out, argument="out") as tmp:
        t0 = time.perf_counter()
        derivable = [n for n in names if n in derivable_models()]
        sections, errata = _sections_checks_errata(names, derivable, str(tmp), full, jobs)
        results = run_checks(names, full=full)  # every result is computed by now
        sections = [s for s in sections if s]
        items = coverage(models=names)
        header = (f"symgait {__version__}; mode: {'full' if full else 'quick'}; models: "
                  f"{', '.join(names)}; wall time {time.perf_counter() - t0:.1f} s.")
        lines = _report_lines(header, results, errata, items, sections)
        write_text(tmp / "report.md", "\n".join(lines) + "\n")
        write_text(tmp / "checks.json", json.dumps([r.as_dict() for r in results], indent=1)
                   + "\n")
        write_text(tmp / "errata.json", json.dumps([e.as_dict() for e in errata], indent=1)
                   + "\n")
        write_text(tmp / "coverage.json", json.dumps([i.as_dict() for i in items], indent=1)
                   + "\n")
    return Path(out)


def _sections_checks_errata(names: list[str], derivable: list[str], outdir: str, full: bool,
                            jobs: int) -> tuple[list[str], list[Any]]:
    """Every report section, check and erratum of ``names``, in one pool (longest first)."""
    from tqdm.auto import tqdm

    from symgait.verify.checks import record_results, registered_checks
    from symgait.verify.parallel import run_parallel

    todo = registered_checks(names, full=full)
    tasks = [("symgait.verify.report.report_section", (n, outdir, full)) for n in names]
    tasks += [("symgait.verify.checks.run_named", (r.name,)) for r in todo]
    tasks.append(("symgait.derive.all_errata", (derivable,)))
    sections = [""] * len(names)
    errata: list[Any] = []
    with tqdm(total=len(tasks), desc="report sections, checks, errata", unit="task") as bar:
        def done(i: int, out: Any) -> None:
            if i < len(names):
                sections[i] = out
            elif i < len(names) + len(todo):
                record_results(todo[i - len(names)].name, out)
            else:
                errata.extend(out)
            bar.update()

        run_parallel(tasks, jobs=jobs, done=done)
    return sections, errata


def _report_lines(header: str, results: list[Any], errata: list[Any], items: list[Any],
                  sections: list[str]) -> list[str]:
    npass = sum(r.status == "pass" for r in results)
    lines = [
        "# symgait reproduction report", "", header, "",
        f"- checks: {npass} passed, {len(results) - npass} failed (`checks.json`)",
        f"- errata: {len(errata)} (`errata.json`, explained in `docs/errata.md`)",
        f"- coverage: {len(items)} tables, figures and claims of the theses (`coverage.json`)",
        "", "## Coverage of the theses", "", *coverage_table(items), "",
        "## Checks", "", "| id | what is compared | error | tolerance | status |",
        "|---|---|---|---|---|",
    ]
    for r in results:
        lines.append(f"| `{r.id}` | {md_cell(r.description)} | {r.error:.3g} | {r.tolerance:.3g} | "
                     f"{r.status} |")
    lines += ["", "## Errata", ""]
    lines += [f"- `{e.equation}`: {e.note}" for e in errata]
    return [*lines, "", *sections]
