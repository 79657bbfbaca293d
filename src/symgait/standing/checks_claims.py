"""Checks of Table 3.1 and of the trend claims of section 3.5.2 and appendix A.

Table 3.1 (signs of Delta_1..Delta_3 in each sub-region) is evaluated from the derived
Delta's on a grid of every column, including the closed ends and the singular angles,
and cross-checked against the slopes of the numeric constraint lines of the referee.
Every quoted claim of :data:`symgait.standing.printed.CLAIMS` is one check result from
:func:`symgait.standing.parametric.evaluate_claims` (numeric referee only): it passes
when the verdict is the one recorded (agrees, or contradicted with an erratum).
"""

from __future__ import annotations

import numpy as np

from symgait.verify.checks import CheckResult, check

MODEL = "standing"


def table_3_1_columns(theta_star: float, n: int = 25) -> list[np.ndarray]:
    """Sample angles of each column of Table 3.1, closed ends included as printed.

    Parameters
    ----------
    theta_star : float
        The critical angle theta* [rad], ``0 < theta_star < pi/2``.
    n : int, optional
        Interior samples per open column (default 25).

    Returns
    -------
    list of numpy.ndarray
        Seven 1-D arrays of angles [rad], one per column of Table 3.1 from
        ``-pi/2`` to ``pi/2``: the open ranges hold ``n`` interior points plus the
        end the table prints as closed, the singular columns ``-theta*``, 0 and
        ``theta*`` one point each.

    Examples
    --------
    >>> cols = table_3_1_columns(1.0, n=3)
    >>> [len(c) for c in cols]
    [4, 1, 4, 1, 4, 1, 4]
    >>> float(cols[1][0]), float(cols[5][0])
    (-1.0, 1.0)
    """
    ts = theta_star
    half = np.pi / 2

    def inner(a: float, b: float) -> np.ndarray:
        return np.linspace(a, b, n + 2)[1:-1]

    return [np.concatenate([[-half], inner(-half, -ts)]), np.array([-ts]),
            np.concatenate([inner(-ts, 0.0), [0.0]]), np.array([0.0]),
            np.concatenate([[0.0], inner(0.0, ts)]), np.array([ts]),
            np.concatenate([inner(ts, half), [half]])]


def _sign(v: np.ndarray, scale: float) -> np.ndarray:
    return np.where(np.abs(v) <= 1e-12 * scale, "0", np.where(v > 0, "+", "-"))


@check(MODEL)
def table_3_1_signs() -> list[CheckResult]:
    """Table 3.1 against the derived Delta_1..Delta_3 and the referee's constraint slopes."""
    import sympy as sp

    from symgait.models import derivation
    from symgait.standing import symbols as S
    from symgait.standing.params import StandingParams, random_params
    from symgait.standing.printed import TABLE_3_1, table_3_1_signs
    from symgait.standing.referees import constraint_lines

    ds = derivation(MODEL)
    printed = table_3_1_signs()
    rows = ("Delta_1", "Delta_2", "Delta_3")
    f = sp.lambdify((S.theta, *S.PARAMS), [ds.expr(k) for k in rows], "numpy")
    sets = [StandingParams.table33(mu=mu) for mu in (0.15, 0.5, 1.0, 2.0)]
    sets += random_params(np.random.default_rng(31), 6)
    bad, at_zero, ref_bad, n = 0, 0, 0, 0
    for p in sets:
        scale = p.m * p.r
        for j, th in enumerate(table_3_1_columns(p.theta_star)):
            vals = [np.broadcast_to(np.asarray(v, float), th.shape)
                    for v in f(th, *p.vector())]
            A, _ = constraint_lines(th, 0.0, p)
            ref = (A[:, 0] * p.M, -A[:, 1] * p.M, A[:, 2] * p.M)  # Delta_i = +-M A_i
            for i, row in enumerate(rows):
                got = _sign(vals[i], scale)
                ref_bad += int(np.sum(got != _sign(ref[i], scale)))
                miss = got != printed[row][j]
                zero = miss & (th == 0.0) & (j in (2, 4)) & (row == "Delta_1")
                at_zero += int(zero.sum())
                bad += int(np.sum(miss & ~zero))
                n += th.size
    cols = len(TABLE_3_1["columns"])
    return [
        CheckResult("standing.table_3_1.signs", MODEL, f"Table 3.1: signs of Delta_1..Delta_3 "
                    f"in its {cols} columns vs the derived Delta's ({len(sets)} parameter "
                    f"sets, {n} (angle, Delta) samples incl. closed ends and +-theta*; "
                    "mismatches other than theta = 0)", "printed", "derived", float(bad), 0.0),
        CheckResult("standing.table_3_1.heading_at_zero", MODEL, "Table 3.1's headings "
                    "'-theta* < theta <= 0' and '0 <= theta < theta*' include theta = 0, where "
                    "Delta_1 = 0 (erratum): exactly 2 mismatches per parameter set",
                    2 * len(sets), at_zero, float(abs(at_zero - 2 * len(sets))), 0.0),
        CheckResult("standing.table_3_1.referee", MODEL, "sign of the derived Delta's vs the "
                    "slope in tau of the numeric lift/slip constraints (mismatches)", "derived",
                    "referee", float(ref_bad), 0.0),
    ]


@check(MODEL)
def section_3_5_2_claims() -> list[CheckResult]:
    """Each quoted claim of section 3.5.2 and appendix A, measured with the referee."""
    from symgait.standing.parametric import CONTRADICTED, evaluate_claims

    out = []
    for label, c in evaluate_claims().items():
        want = label not in CONTRADICTED
        out.append(CheckResult(
            f"standing.claim.{label}", MODEL,
            f"{c.section} ({c.figure}) '{c.quote[:60]}...': {c.reading} "
            f"[{'agrees' if want else 'contradicted: erratum'}]: {c.detail}",
            "holds" if want else "fails", "holds" if c.holds else "fails",
            float(c.holds != want), 0.0))
    return out
