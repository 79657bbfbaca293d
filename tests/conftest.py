"""Test configuration: a headless matplotlib and fixed hypothesis profiles.

Locally hypothesis explores new examples on every run; under CI (``CI`` set) the
examples are derandomized, so a CI run is reproducible.
"""

import os

import matplotlib
from hypothesis import HealthCheck, settings

matplotlib.use("Agg")

_common = dict(deadline=None, max_examples=60, suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("symgait", **_common)
settings.register_profile("symgait-ci", derandomize=True, database=None, **_common)
settings.load_profile("symgait-ci" if os.environ.get("CI") else "symgait")


def pytest_collection_modifyitems(config, items):
    """Skip ``needs_cc`` tests without a C compiler, except under CI (where they must run)."""
    import pytest

    from symgait.codegen.build import compiler

    if compiler() is not None or os.environ.get("CI"):
        return
    skip = pytest.mark.skip(reason="no C compiler")
    for item in items:
        if "needs_cc" in item.keywords:
            item.add_marker(skip)


def pytest_terminal_summary(terminalreporter):
    """Report how many command lines the CLI fuzz test tried per subcommand."""
    import sys

    mod = sys.modules.get("test_fuzz_cli") or sys.modules.get("tests.test_fuzz_cli")
    if mod is not None and mod.TRIED:
        terminalreporter.write_sep("-", "CLI fuzz test")
        for line in mod.pytest_terminal_summary_lines():
            terminalreporter.write_line(line)
