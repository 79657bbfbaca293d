"""Checks of the statements of Figs 3.1-3.6 and chapter 4 (see :mod:`symgait.walking.claims`).

Each claim is one result: it passes when the measured verdict is the recorded one (the
claim holds, or it is contradicted and an erratum says so).
"""

from __future__ import annotations

from symgait.verify.checks import CheckResult, check

M = "walking"


@check(M)
def figure_claims() -> list[CheckResult]:
    """Figs 3.1-3.4, 3.6 and chapter 4's step counts, measured on the numeric maps."""
    from symgait.walking.claims import CONTRADICTED, claim_key, evaluate_claims
    from symgait.walking.printed import CLAIMS

    out = []
    for label, (holds, detail) in evaluate_claims().items():
        want = label not in CONTRADICTED
        out.append(CheckResult(
            f"{M}.claim.{claim_key(label)}", M, f"{label}: '{CLAIMS[label][:70]}...' "
            f"[{'agrees' if want else 'contradicted: erratum'}]: {detail}",
            "holds" if want else "fails", "holds" if holds else "fails",
            float(holds != want), 0.0))
    return out
