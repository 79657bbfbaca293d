"""Verdicts on the text's claims about the linear-map simulations (Khazenifard 2017, ch. 3-4).

Each claim of :data:`symgait.floquet.printed.CLAIMS` is decided from our
Monte Carlo of the stated design (:func:`symgait.floquet.reproduction.stated_design`,
the same series as the Tables 1-6 reproduction).  Comparisons of two
methods are *paired* (both estimates come from the same series, so the
standard error is that of the per-series difference); comparisons of two
noise distributions use independent series (standard error of the
difference of two means).  A difference counts when it exceeds 3 standard
errors.

Examples
--------
>>> from symgait.floquet.claims import pooled_z
>>> round(pooled_z([-0.02, -0.01], [0.01, 0.01]), 3)
-2.121
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from symgait.floquet.printed import LAMBDAS_1D, M_GRID
from symgait.floquet.reproduction import TableRow

Z_LIMIT = 3.0
TABLE_1D = {"normal": 1, "uniform": 2, "lognormal": 3}
TABLE_2D = {"normal": 4, "uniform": 5, "lognormal": 6}


@dataclass(frozen=True)
class Verdict:
    """A verdict (``agrees``, ``differs``, ``reproduced``, ``not reproducible``) and its numbers."""

    verdict: str
    detail: str
    finding: str = ""      # one line: what the simulation shows (used by the errata)


def pooled_z(values: Sequence[float], ses: Sequence[float]) -> float:
    """``sum(values) / sqrt(sum(se^2))``: one z for independent estimates of the same sign.

    Parameters
    ----------
    values : sequence of float
        The estimates.
    ses : sequence of float
        Their standard errors (same length; not all zero).

    Returns
    -------
    float
        The pooled z-score.

    Examples
    --------
    >>> round(pooled_z([0.3, 0.4], [0.1, 0.1]), 4)  # 0.7 / sqrt(0.02)
    4.9497
    """
    return float(np.sum(values) / math.sqrt(float(np.sum(np.square(ses)))))


class Design:
    """Access to the rows and per-replication samples of the stated design."""

    def __init__(self, rows: list[TableRow], samples: dict) -> None:
        self.rows = rows
        self.samples = samples
        self._index = {(r.table, r.fm, r.method, r.M): r for r in rows}

    def row(self, table: int, fm: float, method: str, M: int) -> TableRow:
        """One cell.

        Parameters
        ----------
        table : int
            Thesis table number (1-4).
        fm : float
            The multiplier as the thesis labels the cell.
        method : str
            Estimator key (``"yw"``, ``"burg"``, ...).
        M : int
            Strides.

        Returns
        -------
        TableRow
            The cell.

        Raises
        ------
        KeyError
            If the design has no such cell.

        Examples
        --------
        >>> from symgait.floquet.reproduction import reproduce_tables
        >>> samples = {}
        >>> D = Design(reproduce_tables(reps=20, Ms=(10,), samples=samples), samples)
        >>> r = D.row(1, 0.2, "yw", 10)
        >>> r.true, r.method, r.M
        (0.2, 'yw', 10)
        """
        return self._index[(table, fm, method, M)]

    def sample(self, table: int, lam: float | None, method: str, M: int, k: int = 0
               ) -> np.ndarray:
        """Per-replication summaries of one cell (multiplier ``k`` in decreasing modulus).

        Parameters
        ----------
        table : int
            Thesis table number (1-4).
        lam : float or None
            The multiplier label of the cell (None for the 2-D map).
        method : str
            Estimator key.
        M : int
            Strides.
        k : int, optional
            Multiplier index, decreasing modulus (default 0: the largest).

        Returns
        -------
        numpy.ndarray
            Shape ``(replications,)``.

        Raises
        ------
        KeyError
            If the design has no such cell.

        Examples
        --------
        >>> from symgait.floquet.reproduction import reproduce_tables
        >>> samples = {}
        >>> D = Design(reproduce_tables(reps=20, Ms=(10,), samples=samples), samples)
        >>> D.sample(1, 0.2, "yw", 10).shape
        (20,)
        """
        return self.samples[(table, lam, method, M)][:, k]

    def paired_abs_bias(self, table: int, lam: float | None, k: int, a: str, b: str, M: int,
                        true: float) -> tuple[float, float]:
        """``|bias_b| - |bias_a|`` and its paired standard error.

        Parameters
        ----------
        table : int
            Thesis table number.
        lam : float or None
            The multiplier label of the cell.
        k : int
            Multiplier index, decreasing modulus.
        a, b : str
            The two estimators compared (paired on the same series).
        M : int
            Strides.
        true : float
            The true value of the summary.

        Returns
        -------
        diff : float
            ``|bias_b| - |bias_a|`` (negative: ``b`` is less biased).
        se : float
            Its standard error from the paired replications.

        Examples
        --------
        >>> from symgait.floquet.reproduction import reproduce_tables
        >>> samples = {}
        >>> D = Design(reproduce_tables(reps=20, Ms=(10,), samples=samples), samples)
        >>> diff, se = D.paired_abs_bias(1, 0.2, 0, "yw", "ahn", 10, 0.2)
        >>> se > 0
        True
        """
        ea, eb = self.sample(table, lam, a, M, k), self.sample(table, lam, b, M, k)
        ba, bb = ea.mean() - true, eb.mean() - true
        diff = abs(bb) - abs(ba)
        # d|mean - true| = sign(mean - true) d mean: the SE of the sign-weighted paired difference
        w = np.sign(bb) * eb - np.sign(ba) * ea
        return float(diff), float(w.std(ddof=1) / math.sqrt(w.size))


def _fmt(x: float, nd: int = 4) -> str:
    return f"{x:.{nd}f}"


def yw_biased(D: Design) -> Verdict:
    """Figs 1-4: YW's bias, pooled over M, per multiplier (normal noise).

    Parameters
    ----------
    D : Design
        The simulated stated design (Tables 1-4, 1000 replications per cell).

    Returns
    -------
    Verdict
        ``agrees`` or ``differs``, with the numbers behind it.
    """
    parts, ok = [], True
    for lam in LAMBDAS_1D:
        rs = [D.row(1, lam, "yw", M) for M in M_GRID]
        z = pooled_z([r.bias for r in rs], [r.se for r in rs])
        ok &= z < -Z_LIMIT
        parts.append(f"lambda = {lam}: bias {_fmt(rs[0].bias)} +- {_fmt(rs[0].se)} at M = 10, "
                     f"pooled over M = 10..100 {z:.1f} SE")
    return Verdict("agrees" if ok else "differs",
                   "Yule-Walker (3.1), normal noise, 1000 replications: " + "; ".join(parts))


def _paired_counts(D: Design, tables: dict[str, int], lams: Sequence, k: int, a: str, b: str
                   ) -> tuple[int, int, int, tuple]:
    better = worse = tie = 0
    worst: tuple = (0.0, None)
    for noise, t in tables.items():
        for lam in lams:
            for M in M_GRID:
                fm = lam if lam is not None else (0.8631, 0.1939)[k]
                r = D.row(t, fm, a, M)
                diff, se = D.paired_abs_bias(t, lam, k, a, b, M, r.true)
                z = diff / se
                better += z < -Z_LIMIT
                worse += z > Z_LIMIT
                tie += abs(z) <= Z_LIMIT
                if abs(z) > abs(worst[0]):
                    worst = (z, (noise, lam, M, diff))
    return better, worse, tie, worst


def burg_better(D: Design) -> Verdict:
    """Figs 5-7: Burg's |bias| against YW's, paired, every 1-D cell.

    Parameters
    ----------
    D : Design
        The simulated stated design (Tables 1-4, 1000 replications per cell).

    Returns
    -------
    Verdict
        ``agrees`` or ``differs``, with the numbers behind it.
    """
    better, worse, tie, (z, (noise, lam, M, diff)) = _paired_counts(
        D, TABLE_1D, LAMBDAS_1D, 0, "yw", "burg")
    detail = (f"|bias| of Burg (3.3) minus |bias| of YW (3.1), paired on the same series, 90 "
              f"cells (3 noises x lambda = 0.2, 0.4, 0.8 x M = 10..100): Burg smaller in "
              f"{better}, larger in {worse}, within 3 SE in {tie}; largest: {noise}, lambda = "
              f"{lam}, M = {M}: {diff:+.4f} ({z:+.1f} SE).  With the zero start x_1 = delta_1 "
              "Burg's denominator is the larger, so it shrinks the estimate more")
    return Verdict("agrees" if better > worse else "differs", detail,
                   f"Burg's bias is larger than YW's in {worse} of 90 cells and smaller in "
                   f"{better}")


def ahn_reduces(D: Design) -> Verdict:
    """Figs 9-11: how much of YW's bias (3.7) removes, per multiplier (normal noise).

    Parameters
    ----------
    D : Design
        The simulated stated design (Tables 1-4, 1000 replications per cell).

    Returns
    -------
    Verdict
        ``agrees`` or ``differs``, with the numbers behind it.
    """
    parts, ok = [], True
    for lam in LAMBDAS_1D:
        diffs, ses, yw, ahn = [], [], 0.0, 0.0
        for M in M_GRID:
            r = D.row(1, lam, "yw", M)
            d, se = D.paired_abs_bias(1, lam, 0, "yw", "ahn", M, r.true)
            diffs.append(d)
            ses.append(se)
            yw += abs(r.bias)
            ahn += abs(D.row(1, lam, "ahn", M).bias)
        z = pooled_z(diffs, ses)
        ok &= z < -Z_LIMIT and ahn < 0.5 * yw
        parts.append(f"lambda = {lam}: removes {100 * (1 - ahn / yw):.0f}% of |bias| summed over "
                     f"M (paired, pooled {z:.1f} SE)")
    return Verdict("agrees" if ok else "differs",
                   "Ahn (3.7) against YW (3.1), normal noise (criterion: at least half of YW's "
                   "bias removed at every multiplier, as Tables 1-3 print): " + "; ".join(parts)
                   + ".  The (3.6) adjustment matches the first-order bias 2 lambda/(M-1) only "
                     "near lambda = 0.816 (erratum khazenifard2017:3.6)",
                   "Ahn's method removes most of the bias only near lambda = 0.8: " +
                   ", ".join(p.split(" of |bias|")[0] for p in parts))


def _noise_z(rows: list[TableRow], tables: dict[str, int], method: str, fms: Sequence[float]
             ) -> tuple[float, tuple]:
    by = {(r.table, r.fm, r.method, r.M): r for r in rows}
    worst: tuple = (0.0, None)
    names = list(tables)
    for i, n1 in enumerate(names):
        for n2 in names[i + 1:]:
            for fm in fms:
                for M in M_GRID:
                    a, b = by[(tables[n1], fm, method, M)], by[(tables[n2], fm, method, M)]
                    z = (b.bias - a.bias) / math.hypot(a.se, b.se)
                    if abs(z) > abs(worst[0]):
                        worst = (z, (n1, n2, fm, M, a.bias, b.bias))
    return worst


def _independent(D: Design, tables: dict[str, int], method: str, fms: Sequence[float],
                 what: str) -> Verdict:
    z, (n1, n2, fm, M, b1, b2) = _noise_z(D.rows, tables, method, fms)
    cells = 3 * len(fms) * len(M_GRID)
    return Verdict("agrees" if abs(z) <= 4.0 else "differs",
                   f"{what}: bias under normal, uniform and lognormal noise (independent series, "
                   f"{cells} pairs of cells); largest difference {z:+.1f} SE of the difference "
                   f"({n1} vs {n2}, multiplier {fm}, M = {M}: {b1:+.4f} vs {b2:+.4f}); limit 4 SE",
                   f"at M = {M} the bias under {n2} noise is {b2:+.4f}, under {n1} {b1:+.4f} "
                   f"({z:+.1f} SE): skewed noise matters at short series")


def ahn_noise_free(D: Design) -> Verdict:
    """Figs 9-11: Ahn's bias under the three noise distributions.

    Parameters
    ----------
    D : Design
        The simulated stated design (Tables 1-4, 1000 replications per cell).

    Returns
    -------
    Verdict
        ``agrees`` or ``differs``, with the numbers behind it.
    """
    return _independent(D, TABLE_1D, "ahn", LAMBDAS_1D, "Ahn (3.7), lambda = 0.2, 0.4, 0.8")


def vaah_noise_free(D: Design) -> Verdict:
    """Sec. 3.3: VAAH's bias under the three noise distributions, both multipliers.

    Parameters
    ----------
    D : Design
        The simulated stated design (Tables 1-4, 1000 replications per cell).

    Returns
    -------
    Verdict
        ``agrees`` or ``differs``, with the numbers behind it.
    """
    return _independent(D, TABLE_2D, "vaah", (0.8631, 0.1939), "VAAH, map (3.15)")


def vaah_reduces(D: Design) -> Verdict:
    """Figs 12-13: VAAH against YW for each eigenvalue (normal noise).

    Parameters
    ----------
    D : Design
        The simulated stated design (Tables 1-4, 1000 replications per cell).

    Returns
    -------
    Verdict
        ``agrees`` or ``differs``, with the numbers behind it.
    """
    parts, ok = [], True
    for k, fm in ((1, 0.1939), (0, 0.8631)):
        diffs, ses, yw, va = [], [], 0.0, 0.0
        for M in M_GRID:
            r = D.row(4, fm, "yw", M)
            d, se = D.paired_abs_bias(4, None, k, "yw", "vaah", M, r.true)
            diffs.append(d)
            ses.append(se)
            yw += abs(r.bias)
            va += abs(D.row(4, fm, "vaah", M).bias)
        z = pooled_z(diffs, ses)
        ok &= z < -Z_LIMIT
        parts.append(f"|lambda| = {D.row(4, fm, 'yw', 10).true:.4f}: removes "
                     f"{100 * (1 - va / yw):.0f}% of |bias| summed over M (paired, pooled "
                     f"{z:.1f} SE)")
    return Verdict("agrees" if ok else "differs",
                   "VAAH against YW, map (3.15), normal noise: " + "; ".join(parts),
                   "VAAH does not reduce the bias of the small eigenvalue: " + parts[0])


def variance_decreases(D: Design) -> Verdict:
    """Figs 12-13: the spread of the estimates against M.

    Parameters
    ----------
    D : Design
        The simulated stated design (Tables 1-4, 1000 replications per cell).

    Returns
    -------
    Verdict
        ``agrees`` or ``differs``, with the numbers behind it.
    """
    ups = 0
    worst = (0.0, "")
    for method in ("yw", "vaah"):
        for fm in (0.1939, 0.8631):
            sd = [D.row(4, fm, method, M).sd for M in M_GRID]
            for M0, M1, s0, s1 in zip(M_GRID, M_GRID[1:], sd, sd[1:], strict=False):
                # SE of a sample SD: SD / sqrt(2 (n - 1)); the two cells are independent
                z = (s1 - s0) / math.hypot(s0, s1) * math.sqrt(2 * 999)
                ups += z > Z_LIMIT
                if z > worst[0]:
                    worst = (z, f"{method}, {fm}, M = {M0} -> {M1}: {s0:.4f} -> {s1:.4f}")
    detail = (f"SD of the YW and VAAH estimates of both moduli, map (3.15), normal noise, over "
              f"M = 10..100: {ups} significant increases in 36 steps"
              + (f" (largest {worst[0]:.1f} SE: {worst[1]})" if ups else ""))
    return Verdict("agrees" if ups == 0 else "differs", detail)


def yw_not_converged(D: Design) -> Verdict:
    """Sec. 4.1: YW's bias at M = 90 (normal noise).

    Parameters
    ----------
    D : Design
        The simulated stated design (Tables 1-4, 1000 replications per cell).

    Returns
    -------
    Verdict
        ``agrees`` or ``differs``, with the numbers behind it.
    """
    parts, z8 = [], 0.0
    for lam in LAMBDAS_1D:
        r = D.row(1, lam, "yw", 90)
        z = r.bias / r.se
        z8 = z if lam == max(LAMBDAS_1D) else z8
        parts.append(f"lambda = {lam}: {r.bias:+.4f} +- {r.se:.4f} ({z:+.1f} SE)")
    return Verdict("agrees" if abs(z8) > Z_LIMIT else "differs",
                   "YW bias at M = 90, normal noise: " + "; ".join(parts)
                   + " (about -2 lambda/(M-1): detectable at 1000 replications only for the "
                     "larger multipliers)")


def ahn_sd_smaller(D: Design) -> Verdict:
    """Sec. 4.1 (Figs 37-39, cited as 25-27): SD of Ahn against SD of YW.

    Parameters
    ----------
    D : Design
        The simulated stated design (Tables 1-4, 1000 replications per cell).

    Returns
    -------
    Verdict
        ``agrees`` or ``differs``, with the numbers behind it.
    """
    ratios = []
    for t in TABLE_1D.values():
        for lam in LAMBDAS_1D:
            for M in M_GRID:
                a, y = D.sample(t, lam, "ahn", M), D.sample(t, lam, "yw", M)
                ratios.append(a.std(ddof=1) / y.std(ddof=1))
    r = np.array(ratios)
    return Verdict("agrees" if np.mean(r < 1) > 0.5 else "differs",
                   f"SD(Ahn)/SD(YW) over 90 cells (3 noises x lambda = 0.2, 0.4, 0.8 x M = "
                   f"10..100): below 1 in {int(np.sum(r < 1))}, range {r.min():.3f} to "
                   f"{r.max():.3f}.  Ahn adds the increasing function T_M(lambda_Burg) of an "
                   "estimate that moves with YW's, so its spread is larger.  The sentence cites "
                   "Figs 25, 26 and 27 (walker figures); the comparison is in Figs 37-39",
                   f"Ahn's SD is larger than YW's in {int(np.sum(r >= 1))} of 90 cells (ratio "
                   f"{r.min():.3f} to {r.max():.3f})")


#: claim label -> verdict function (labels of :data:`symgait.floquet.printed.CLAIMS`)
EVALUATORS: dict[str, Callable[[Design], Verdict]] = {
    "YW biased for all multipliers": yw_biased,
    "Burg a little better than YW": burg_better,
    "Ahn reduces the bias": ahn_reduces,
    "Ahn independent of the noise distribution": ahn_noise_free,
    "VAAH reduces the bias of each eigenvalue": vaah_reduces,
    "variance decreases with M": variance_decreases,
    "VAAH independent of the noise distribution": vaah_noise_free,
    "YW not converged after 90 cycles": yw_not_converged,
    "Ahn's SD below YW's": ahn_sd_smaller,
}


def evaluate() -> dict[str, Verdict]:
    """Verdicts of every claim with an evaluator, from the stated design (computed once)."""
    from symgait.floquet.reproduction import stated_design

    D = Design(*stated_design())
    return {label: f(D) for label, f in EVALUATORS.items()}
