"""Our Monte Carlo Tables 1-6 beside the thesis's, with a verdict per cell.

Design (section 3.2), each point as the thesis states it:

- ``lambda = 0.2, 0.4, 0.8`` (Tables 1-3 print only 0.2), the 2-D map (3.15)
  with noise covariance ``4 I`` (Tables 4-6), ``M = 10, 20, ..., 100`` strides
  per series, 1000 replications, normal, uniform and zero-mean lognormal noise
  (shape 1: the thesis gives none);
- known fixed point: the estimators work on ``x = s - s*`` (2.6), no mean
  removal (``known_mean=True``);
- zero start, no transient discarded: ``x_1 = delta_1`` (appendix, S9);
- rows: ``yw`` = (3.1) / its consistent matrix form ``C1 S_f^-1``, ``burg`` =
  (3.3) / ``C1 ((S_f + S_b)/2)^-1``, ``ahn`` = (3.7) from the same series'
  YW and Burg (the thesis reused them), ``vaah`` = (3.10)-(3.14) with (3.7)'s
  sign (``vaah_correction="printed-3.14"`` reruns the printed plus sign);
- the averaged quantity: the multiplier in 1-D; in 2-D the modulus of each
  eigenvalue ("|.| shows the absolute values"), sorted by decreasing modulus;
  the row labelled 0.8631 is the larger one (true 0.8561).

Verdict per cell (the issue's rule): the printed value ``T`` (a bias
magnitude, ``|mean - lambda|``) *agrees* when ``| T - |our mean bias| | <= 3``
standard errors of our mean.  The thesis's own values are 1000-replication
means too; :func:`verdict_counts` with ``se_factor=sqrt(2)`` uses the standard
error of the difference of two such means instead.  :func:`design_sensitivity`
reruns the tables under the alternative readings of the design.

Examples
--------
>>> rows = reproduce_tables(reps=200, Ms=(10,))
>>> sorted({r.table for r in rows})
[1, 2, 3, 4, 5, 6]
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

from symgait.floquet.montecarlo import NOISES, bias_study
from symgait.floquet.printed import (
    COV_2D,
    J_2D,
    LAMBDAS_1D,
    M_GRID,
    PRINTED_MODULI_2D,
    REPLICATIONS,
    THESIS_TABLES,
)

SEED = 2017
METHODS_1D = ("yw", "burg", "ahn")
METHODS_2D = ("yw", "burg", "vaah")


@dataclass(frozen=True)
class TableRow:
    """One cell: our mean bias (with its standard error) beside the thesis's value."""

    table: int
    noise: str
    fm: float            # the multiplier as the thesis labels it
    true: float          # the true multiplier (modulus in 2-D)
    method: str
    M: int
    bias: float
    se: float
    rmse: float
    thesis: float | None
    reps: int = REPLICATIONS

    @property
    def sd(self) -> float:
        """Standard deviation of the estimates."""
        return self.se * self.reps ** 0.5

    @property
    def z(self) -> float | None:
        """``(T - |bias|) / se``, or None without a thesis value."""
        if self.thesis is None:
            return None
        return (self.thesis - abs(self.bias)) / self.se if self.se > 0 else float("inf")

    @property
    def verdict(self) -> str:
        """``"agree"``, ``"differ"`` or ``"-"`` (no thesis value)."""
        z = self.z
        if z is None:
            return "-"
        return "agree" if abs(z) <= 3 else "differ"

    def as_dict(self) -> dict:
        """Plain form with the verdict."""
        out = asdict(self)
        out["verdict"] = self.verdict
        return out


def reproduce_tables(reps: int = REPLICATIONS, Ms: tuple[int, ...] = M_GRID, *,
                     seed: int = SEED, known_mean: bool = True, start: str = "zero",
                     vaah_correction: str = "thesis", progress: bool = False,
                     samples: dict | None = None) -> list[TableRow]:
    """All cells of Tables 1-6 (all three lambdas in 1-D), vectorised over replications.

    The defaults are the thesis's stated design (module notes); ``known_mean``,
    ``start`` and ``vaah_correction`` (of the 2-D VAAH rows) select variants.
    ``samples`` (a dict) receives the per-replication summaries under
    ``(table, lambda or None, method, M)``.

    Parameters
    ----------
    reps : int, optional
        Replications per cell (default :data:`REPLICATIONS`, 1000).
    Ms : tuple of int, optional
        Strides (default :data:`M_GRID`, 10 to 100).
    seed : int, optional
        Seed (default :data:`SEED`).
    known_mean : bool, optional
        Estimate through the known fixed point (default True).
    start : {"zero", "stationary"}, optional
        Start of each series (default ``"zero"``).
    vaah_correction : {"thesis", "first-order", "printed-3.14"}, optional
        Adjustment of the 2-D VAAH rows.
    progress : bool, optional
        tqdm progress bar on stderr.
    samples : dict, optional
        Receives the per-replication summaries.

    Returns
    -------
    list of TableRow
        Every cell of Tables 1-6, with the thesis's printed value where it
        has one.

    Examples
    --------
    >>> rows = reproduce_tables(reps=20, Ms=(10,))
    >>> sorted({r.table for r in rows})
    [1, 2, 3, 4, 5, 6]
    """
    from tqdm.auto import tqdm

    rows: list[TableRow] = []
    jobs = [(t, lamb) for t in (1, 2, 3) for lamb in LAMBDAS_1D] + [(t, None) for t in (4, 5, 6)]
    for t, lamb in tqdm(jobs, desc="Tables 1-6", unit="study", disable=not progress):
        spec = THESIS_TABLES[t]
        noise = spec["noise"]
        kept: dict | None = {} if samples is not None else None
        if lamb is not None:
            cells = bias_study(lamb, Ms, reps, METHODS_1D, noise=noise, known_mean=known_mean,
                               start=start, seed=seed, key=int(round(lamb * 10)), samples=kept)
            labels = {0: lamb}
        else:
            cells = bias_study(J_2D, Ms, reps, METHODS_2D, noise=noise, cov=COV_2D,
                               known_mean=known_mean, start=start, seed=seed, key=99,
                               correction=vaah_correction, samples=kept)
            # cells are ordered by decreasing modulus: k = 0 is 0.8561 (printed 0.8631)
            labels = {0: PRINTED_MODULI_2D[1], 1: PRINTED_MODULI_2D[0]}
        for c in cells:
            fm = labels[c.k]
            vals = spec["rows"].get((fm, c.method))
            thesis = vals[M_GRID.index(c.M)] if vals is not None and c.M in M_GRID else None
            rows.append(TableRow(t, noise, fm, c.true, c.method, c.M, c.bias, c.se, c.rmse,
                                 thesis, c.reps))
        if samples is not None and kept is not None:
            samples.update({(t, lamb, m, M): E for (m, M), E in kept.items()})
    assert all(r.noise in NOISES for r in rows)
    return rows


_DEFAULT: dict[str, object] = {}


def stated_design() -> tuple[list[TableRow], dict]:
    """Rows and per-replication samples of the stated design, computed once per process.

    The report, the errata and the coverage verdicts share them.

    Examples
    --------
    >>> rows, samples = stated_design()       # doctest: +SKIP
    """
    if not _DEFAULT:
        samples: dict = {}
        _DEFAULT["rows"] = reproduce_tables(samples=samples)
        _DEFAULT["samples"] = samples
    return _DEFAULT["rows"], _DEFAULT["samples"]  # type: ignore[return-value]


def verdict_counts(rows: list[TableRow], se_factor: float = 1.0) -> dict[str, dict[str, int]]:
    """Verdict counts ``{"conventional"|"bias-reduced": {"agree": n, "differ": n}}``.

    ``se_factor`` scales the standard error of the rule (``sqrt(2)``: the
    difference of two 1000-replication means).

    Parameters
    ----------
    rows : list of TableRow
        Cells (those without a printed value are skipped).
    se_factor : float, optional
        Multiplies the standard error of the 3-SE rule (default 1).

    Returns
    -------
    dict of str to dict of str to int
        Cells whose printed value lies within 3 SE of ours (``agree``) or not
        (``differ``), for the conventional (yw, ls, burg) and bias-reduced
        (ahn, vaah) estimators.

    Examples
    --------
    >>> counts = verdict_counts(reproduce_tables(reps=20, Ms=(10,)))
    >>> sorted(counts), sorted(counts["conventional"])
    (['bias-reduced', 'conventional'], ['agree', 'differ'])
    """
    out: dict[str, dict[str, int]] = {"conventional": {"agree": 0, "differ": 0},
                                      "bias-reduced": {"agree": 0, "differ": 0}}
    for r in rows:
        if r.thesis is None:
            continue
        group = "bias-reduced" if r.method in ("ahn", "vaah") else "conventional"
        z = r.z / se_factor
        out[group]["agree" if abs(z) <= 3 else "differ"] += 1
    return out


#: ``(name, reproduce_tables keyword arguments, verdict se_factor)``; the first is the design
DESIGN_VARIANTS: tuple[tuple[str, dict, float], ...] = (
    ("stated design: known fixed point, zero start, (3.7) sign", {}, 1.0),
    ("stationary start (transient run off)", {"start": "stationary"}, 1.0),
    ("mean removed (fixed point estimated)", {"known_mean": False}, 1.0),
    ("VAAH with the printed (3.14) plus sign", {"vaah_correction": "printed-3.14"}, 1.0),
    ("stated design, SE of the difference (x sqrt 2)", {}, 2 ** 0.5),
)


def design_sensitivity(reps: int = REPLICATIONS, Ms: tuple[int, ...] = M_GRID,
                       progress: bool = False) -> list[dict]:
    """Verdict counts under each reading of :data:`DESIGN_VARIANTS` (same seed).

    Parameters
    ----------
    reps : int, optional
        Replications per cell (default 1000).
    Ms : tuple of int, optional
        Strides (default :data:`M_GRID`).
    progress : bool, optional
        tqdm progress bar on stderr.

    Returns
    -------
    list of dict
        Per variant: ``variant`` (its name) and ``counts`` (as from
        :func:`verdict_counts`).

    Examples
    --------
    >>> out = design_sensitivity(reps=100, Ms=(10,))
    >>> [sorted(o) for o in out][0]
    ['counts', 'variant']
    """
    from tqdm.auto import tqdm

    cache: dict[tuple, list[TableRow]] = {}
    out = []
    for name, kw, f in tqdm(DESIGN_VARIANTS, desc="design variants", disable=not progress):
        key = tuple(sorted(kw.items()))
        if key not in cache:
            cache[key] = reproduce_tables(reps, Ms, **kw)
        out.append({"variant": name, "counts": verdict_counts(cache[key], f)})
    return out
