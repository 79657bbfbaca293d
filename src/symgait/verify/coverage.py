"""Coverage registry (placeholder of the documented interface until the core version lands).

``CoverageItem(seed, item, verdict, detail, where)`` and ``from_checks(check_ids)``, which
runs (memoised per process) the registered checks producing ``check_ids`` and returns
``(verdict, detail)``: ``"agrees"`` when all pass, else ``"differs"``.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

VERDICTS = ("agrees", "differs", "not reproducible", "reproduced")


@dataclass(frozen=True)
class CoverageItem:
    """One table, figure or claim of a seed with its verdict."""

    seed: str
    item: str
    verdict: str
    detail: str
    where: str

    def __post_init__(self) -> None:
        assert self.verdict in VERDICTS, self.verdict

    def as_dict(self) -> dict[str, str]:
        """JSON form."""
        return {"seed": self.seed, "item": self.item, "verdict": self.verdict,
                "detail": self.detail, "where": self.where}


@functools.cache
def _results(model: str) -> dict:
    from symgait.verify.checks import registered_checks, run_one

    out = {}
    for reg in registered_checks([model]):
        for r in run_one(reg):
            out[r.id] = r
    return out


def from_checks(check_ids: list[str]) -> tuple[str, str]:
    """Verdict and detail from registered check results."""
    res = []
    for cid in check_ids:
        r = _results(cid.split(".")[0]).get(cid)
        if r is None:
            raise KeyError(f"no check result {cid}")
        res.append(r)
    ok = all(r.status == "pass" for r in res)
    detail = "; ".join(f"{r.id}: {r.status} (error {r.error:.3g}, tol {r.tolerance:.3g})"
                       for r in res)
    return ("agrees" if ok else "differs"), detail
