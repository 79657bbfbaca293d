"""Every registered closed-form versus numeric check must pass.

The checks themselves compare a closed form with an independent referee
(simulation, brute force, linear programming, a peer library); this test
makes each registered check a test case.
"""

from __future__ import annotations

import pytest

from symgait.verify.checks import registered_checks, results_of

REGS = registered_checks()


@pytest.mark.parametrize("reg", REGS, ids=[r.name for r in REGS])
def test_registered_check(reg):
    results = results_of(reg)  # kept for the process: CLI tests reuse them, not rerun
    assert results, f"{reg.name} produced no result"
    failed = [r for r in results if r.status != "pass"]
    assert not failed, "\n".join(
        f"{r.id}: {r.description}: error {r.error} > tol {r.tolerance}" for r in failed
    )
