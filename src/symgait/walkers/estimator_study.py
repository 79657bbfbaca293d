"""Seed 000's walking-model study on our walkers: Tables 7-9, Figures 25-36 and 40-41.

Khazenifard (2017, ch. 3.2.3, 4.2) adds noise to every stride of a five-link
biped, estimates the multipliers from ``M = 10, ..., 100`` strides by
Yule-Walker, Burg and VAAH, and tabulates the bias of the mean and maximum
modulus against "actual" multipliers that came from a 300-stride run.  Here
the same design runs on our three walkers (exact multipliers: eigenvalues of
the AD Jacobian), and one simulation serves every table and figure:

* per walker and noise distribution, ``reps`` series of 100 noisy strides
  (:func:`symgait.walkers.strides.stride_batch`, seeded; distributions on
  independent seeds);
* the first ``reps_300`` normal series run on to 300 strides: the thesis's
  "actual" procedure (an estimate from 300 strides), beside the exact values;
* the first ``reps_high`` five-link normal series again at the noise SD times
  ``sqrt 2`` (variance doubled, the factor of section 4.2), from the same
  draws (Figures 40-41; the check ``walkers.fivelink.claim_noise_level``
  compares the two levels replication by replication);
* the linear map with the thesis's printed "actual" multipliers: a diagonal
  10 x 10 map with ``|lambda|`` 0.8436 and nine values evenly spaced from
  0.05 so that the mean is 0.3061 (the thesis prints only mean and maximum,
  so this spectrum is one consistent choice), isotropic noise;
* the same with another spectrum of the same mean and maximum (the nine
  other moduli equal, ``system="linear_alt"``, independent draws): how far
  Tables 7-9 depend on the moduli the thesis does not print
  (:func:`spectrum_sensitivity`).

Each cell is the mean and standard deviation over replications of the mean
or maximum estimated modulus.  The study is cached on disk, keyed by the
source of every module that produces it, so the report section and the
coverage verdicts (in different processes of ``symgait reproduce``) share
one run.

Examples
--------
>>> spectrum = linear_spectrum()
>>> round(float(spectrum.mean()), 4), float(spectrum.max())
(0.3061, 0.8436)
>>> alt = linear_spectrum("equal")
>>> round(float(alt.mean()), 4), float(alt.max()), round(float(alt[1]), 4)
(0.3061, 0.8436, 0.2464)
>>> D = np.random.default_rng(0).standard_normal((3, 12, 4))
>>> cells = summarise("compass", "normal", 1e-3, D, np.array([0.5, 0.5, 0.1, 0.0]), (12,),
...                   ("yw",))
>>> [c.stat for c in cells], cells[0].reps
(['mean', 'max'], 3)
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from symgait.results import Result
from symgait.walkers.printed import ACTUAL, ACTUAL_STRIDES, NOISE_VARIANCE_FACTOR, WALKER_M_GRID

#: The walkers, in the order of the tables and figures.
WALKERS = ("simplest", "compass", "fivelink")
DISTRIBUTIONS = ("normal", "uniform", "lognormal")
#: Estimators: the thesis's three and VAAH with the first-order VAR correction.
METHODS = ("yw", "burg", "vaah", "vaah/first-order")
#: Strides of each series; the five-link state is 10-D and a VAR(1) fit needs at least
#: 12 strides (d + 2), so its columns start at 20 (the thesis's M = 10 cannot be computed).
M_WALKER: dict[str, tuple[int, ...]] = {"simplest": WALKER_M_GRID, "compass": WALKER_M_GRID,
                                        "fivelink": WALKER_M_GRID[1:]}
M_LINEAR: tuple[int, ...] = WALKER_M_GRID[1:]
#: The linear maps with the printed mean and maximum modulus: system name -> spectrum kind.
LINEAR_SYSTEMS = {"linear": "spread", "linear_alt": "equal"}
#: Noise SD per component and stride.  Lower than :data:`symgait.walkers.truth.DEFAULT_NOISE`
#: for the compass gait: at 1e-3 it falls in 37 of 2000 lognormal series of 300 strides (the
#: skewed draws reach 30 SD), at 2e-4 in none of 5000; the simplest walker falls at 1e-4.  In
#: the linear regime the estimators' biases do not depend on the level.
STUDY_NOISE = {"simplest": 3e-5, "compass": 2e-4, "fivelink": 1e-3}
#: The walker of the higher-noise study (section 4.2 is about the five-link model).
HIGH_NOISE_MODEL = "fivelink"
HIGH_NOISE_FACTOR = math.sqrt(NOISE_VARIANCE_FACTOR)
SEED = 100
#: Seed offset between distributions (independent series).
SEED_STEP = 100_000


@dataclass(frozen=True)
class Sizes:
    """Replications of the study (quick or full report).

    Attributes
    ----------
    reps : int
        Series per distribution, simplest walker and compass gait.
    reps_fivelink : int
        Series per distribution, five-link biped.
    reps_300 : int
        Normal series run on to 300 strides (each walker).
    reps_high : int
        Five-link series at the higher noise level (the draws of the first normal series;
        all of them: the two levels are then compared on the same replications).
    reps_linear : int
        Series per distribution of the linear map.

    Examples
    --------
    >>> SIZES[False].reps_300
    60
    """

    reps: int
    reps_fivelink: int
    reps_300: int
    reps_high: int
    reps_linear: int


#: ``SIZES[full]``: the quick report's and the full report's study.
SIZES = {False: Sizes(200, 200, 60, 120, 300), True: Sizes(500, 500, 200, 500, 1000)}


@dataclass(frozen=True)
class Cell(Result):
    """The estimated mean or maximum modulus of one estimator at one ``M``.

    Attributes
    ----------
    system : str
        ``"simplest"``, ``"compass"``, ``"fivelink"`` or ``"linear"``.
    dist : str
        Noise distribution.
    noise : float
        Noise SD per component and stride (the linear map: 1; its biases do not depend on it).
    method : str
        Estimator, ``method`` or ``method/correction``.
    M : int
        Strides per series.
    stat : str
        ``"mean"`` or ``"max"`` of the moduli.
    exact : float
        The statistic of the exact multipliers.
    mean, sd : float
        Mean and standard deviation of the estimated statistic over the replications.
    reps : int
        Replications.

    Examples
    --------
    >>> c = Cell("compass", "normal", 1e-3, "yw", 20, "max", 0.5, 0.45, 0.1, 100)
    >>> round(c.bias, 3), round(c.se, 3)
    (-0.05, 0.01)
    """

    system: str
    dist: str
    noise: float
    method: str
    M: int
    stat: str
    exact: float
    mean: float
    sd: float
    reps: int

    @property
    def bias(self) -> float:
        """Mean estimate minus the exact value."""
        return self.mean - self.exact

    @property
    def se(self) -> float:
        """Standard error of :attr:`mean` (and of :attr:`bias`)."""
        return self.sd / math.sqrt(self.reps)


@dataclass(frozen=True)
class WalkerStudy(Result):
    """Every cell of the study, with its sizes.

    Attributes
    ----------
    cells : tuple of Cell
        All cells (walkers, the linear map, 300 strides, the higher noise).
    sizes : Sizes
        Replications.
    noise : dict
        The base noise SD of each walker.

    Examples
    --------
    >>> s = WalkerStudy((Cell("compass", "normal", 1e-3, "yw", 20, "max", .5, .45, .1, 100),),
    ...                 SIZES[False], {"compass": 1e-3})
    >>> s.cell("compass", "normal", "yw", 20, "max").mean
    0.45
    """

    cells: tuple[Cell, ...]
    sizes: Sizes
    noise: dict

    def __post_init__(self) -> None:
        index = {}
        for c in self.cells:
            high = c.noise > self.noise.get(c.system, 1.0) * 1.01
            index[(c.system, c.dist, c.method, c.M, c.stat, high)] = c
        object.__setattr__(self, "_index", index)

    def cell(self, system: str, dist: str, method: str, M: int, stat: str, *,
             high: bool = False) -> Cell:
        """One cell (``high``: the higher noise level); KeyError if absent.

        Parameters
        ----------
        system : str
            Walker or linear system.
        dist : str
            Noise distribution.
        method : str
            Estimator.
        M : int
            Strides.
        stat : {"mean", "max"}
            Statistic.
        high : bool, optional
            The higher noise level (five-link biped only).

        Returns
        -------
        Cell
        """
        return self._index[(system, dist, method, M, stat, high)]  # type: ignore[attr-defined]

    def series(self, system: str, dist: str, method: str, stat: str, *,
               high: bool = False) -> list[Cell]:
        """The cells of one estimator against ``M`` (up to 100 strides), in order of ``M``.

        Parameters
        ----------
        system : str
            Walker or linear system.
        dist : str
            Noise distribution.
        method : str
            Estimator.
        stat : {"mean", "max"}
            Statistic.
        high : bool, optional
            The higher noise level.

        Returns
        -------
        list of Cell

        Raises
        ------
        KeyError
            A cell is absent.
        """
        ms = M_LINEAR if system in LINEAR_SYSTEMS else M_WALKER[system]
        return [self.cell(system, dist, method, M, stat, high=high) for M in ms]


def linear_spectrum(kind: str = "spread") -> np.ndarray:
    """``|lambda|`` of a linear map at the printed "actual" multipliers (mean 0.3061, max 0.8436).

    The thesis prints no other moduli.  ``kind="spread"``: the maximum and nine
    values evenly spaced from 0.05 whose mean makes the overall mean 0.3061;
    ``kind="equal"``: the nine others all equal (0.2464).

    Parameters
    ----------
    kind : {"spread", "equal"}, optional
        Spacing of the nine other moduli (any value other than ``"equal"``: spread).

    Returns
    -------
    numpy.ndarray, shape (10,)
        The moduli, largest first.

    Examples
    --------
    >>> lam = linear_spectrum("equal")
    >>> round(float(lam.mean()), 4), round(float(lam[1]), 4)
    (0.3061, 0.2464)
    """
    d = 10
    rest = (d * ACTUAL["mean"] - ACTUAL["max"]) / (d - 1)
    if kind == "equal":
        return np.concatenate([[ACTUAL["max"]], np.full(d - 1, rest)])
    return np.concatenate([[ACTUAL["max"]], np.linspace(0.05, 2 * rest - 0.05, d - 1)])


def summarise(system: str, dist: str, noise: float, D: np.ndarray, exact: np.ndarray,
              Ms: Sequence[int], methods: Sequence[str] = METHODS) -> list[Cell]:
    """Cells of every method and ``M`` from series ``D`` (``(reps, >= max(Ms), d)``).

    Parameters
    ----------
    system : str
        System name recorded in the cells.
    dist : str
        Noise distribution recorded.
    noise : float
        Noise SD recorded.
    D : numpy.ndarray, shape (reps, >= max(Ms), d)
        Stride data.
    exact : array_like, shape (d,)
        Exact multipliers.
    Ms : sequence of int
        Strides per estimate.
    methods : sequence of str, optional
        Estimators (default :data:`METHODS`).

    Returns
    -------
    list of Cell
        Two (mean, max) per method and ``M``.

    Examples
    --------
    >>> D = np.random.default_rng(0).normal(size=(5, 40, 2))
    >>> cells = summarise("linear", "normal", 1.0, D, [0.5, 0.2], (20, 40), methods=("yw",))
    >>> [(c.M, c.stat) for c in cells]
    [(20, 'mean'), (20, 'max'), (40, 'mean'), (40, 'max')]
    """
    from symgait.walkers.truth import estimates

    out = []
    ex = np.abs(np.asarray(exact))
    for spec in methods:
        for M in Ms:
            mods = np.abs(estimates(spec, D[:, :M, :]))
            for stat, vals, e in (("mean", mods.mean(axis=-1), ex.mean()),
                                  ("max", mods.max(axis=-1), ex.max())):
                sd = float(vals.std(ddof=1)) if len(vals) > 1 else 0.0
                out.append(Cell(system, dist, float(noise), spec, int(M), stat, float(e),
                                float(vals.mean()), sd, int(len(vals))))
    return out


def normal_series(model: str, reps: int, reps_300: int, noise: float, seed: int,
                  progress: bool = False) -> tuple[np.ndarray, np.ndarray, Any]:
    """``reps`` normal series of 100 strides whose first ``reps_300`` run on to 300 strides.

    Replication ``r`` uses seed ``seed + r`` either way, so the first 100
    strides are the same as a 100-stride batch.  Returns ``(D100, D300, gait)``.

    Parameters
    ----------
    model : str
        Walker.
    reps : int
        Series of 100 strides.
    reps_300 : int
        Of them, run on to 300 strides.
    noise : float
        Noise SD per component and stride.
    seed : int
        Seed of the first replication.
    progress : bool, optional
        Show progress bars.

    Returns
    -------
    D100 : numpy.ndarray, shape (reps, 100, d)
    D300 : numpy.ndarray, shape (reps_300, 300, d)
    gait : object
        The walker's gait.
    """
    from symgait.walkers.truth import walker_data

    long, gait = walker_data(model, ACTUAL_STRIDES, noise=noise, reps=reps_300, seed=seed,
                             progress=progress)
    if reps > reps_300:
        short, _ = walker_data(model, 100, noise=noise, reps=reps - reps_300,
                               seed=seed + reps_300, progress=progress)
        return np.concatenate([long[:, :100], short]), long, gait
    return long[:reps, :100], long, gait


def walker_cells(model: str, size: Sizes, progress: bool = False) -> list[Cell]:
    """Every cell of one walker: three distributions, 300 strides, higher noise (five-link).

    Parameters
    ----------
    model : str
        Walker (``simplest``, ``compass``, ``fivelink``).
    size : Sizes
        Replications.
    progress : bool, optional
        Show progress bars.

    Returns
    -------
    list of Cell
    """
    from symgait.walkers.truth import walker_data

    sd = STUDY_NOISE[model]
    reps = size.reps_fivelink if model == "fivelink" else size.reps
    cells: list[Cell] = []
    for k, dist in enumerate(DISTRIBUTIONS):
        seed = SEED + k * SEED_STEP
        if dist == "normal":
            D, long, gait = normal_series(model, reps, size.reps_300, sd, seed, progress)
            cells += summarise(model, dist, sd, long, gait.multipliers, (ACTUAL_STRIDES,))
        else:
            D, gait = walker_data(model, 100, noise=sd, dist=dist, reps=reps, seed=seed,
                                  progress=progress)
        cells += summarise(model, dist, sd, D, gait.multipliers, M_WALKER[model])
        if dist == "normal" and model == HIGH_NOISE_MODEL:
            H, _ = walker_data(model, 100, noise=sd * HIGH_NOISE_FACTOR, reps=size.reps_high,
                               seed=seed, progress=progress)
            cells += summarise(model, dist, sd * HIGH_NOISE_FACTOR, H, gait.multipliers,
                               M_WALKER[model], methods=METHODS[:3])
    return cells


def linear_cells(reps: int, seed: int = SEED, system: str = "linear") -> list[Cell]:
    """A linear map of :data:`LINEAR_SYSTEMS`, three distributions, ``M = 20, ..., 100``.

    Parameters
    ----------
    reps : int
        Series per distribution.
    seed : int, optional
        Base seed (default :data:`SEED`).
    system : str, optional
        Key of :data:`LINEAR_SYSTEMS` (default ``"linear"``).

    Returns
    -------
    list of Cell
    """
    from symgait.floquet.montecarlo import simulate

    lam = linear_spectrum(LINEAR_SYSTEMS[system])
    offset = list(LINEAR_SYSTEMS).index(system) * len(DISTRIBUTIONS) * SEED_STEP
    cells: list[Cell] = []
    for k, dist in enumerate(DISTRIBUTIONS):
        X = simulate(np.diag(lam), max(M_LINEAR), reps, noise=dist,
                     seed=seed + offset + k * SEED_STEP)
        cells += summarise(system, dist, 1.0, X, lam, M_LINEAR, methods=METHODS[:3])
    return cells


def spectrum_sensitivity(study: WalkerStudy, dist: str, z: float = 3.0
                         ) -> tuple[int, int, float]:
    """Cells of Tables 7-9 that depend on the moduli the thesis does not print.

    The bias of each printed cell (mean and max modulus; Yule-Walker, Burg,
    VAAH; ``M = 20, ..., 100``) on the two linear maps of
    :data:`LINEAR_SYSTEMS`, which share the printed mean and maximum modulus:
    the cells whose biases differ by more than ``z`` standard errors of the
    difference (independent series).

    Parameters
    ----------
    study : WalkerStudy
        The study (with ``linear`` and ``linear_alt`` cells).
    dist : str
        Noise distribution.
    z : float, optional
        Threshold in standard errors (default 3).

    Returns
    -------
    tuple
        ``(cells that differ, cells, largest difference in SE)``.

    Examples
    --------
    >>> cells = [Cell(sys, "normal", 1.0, m, M, st, 0.5, 0.6 if (sys, st) == ("linear_alt",
    ...                "max") else 0.5, 0.1, 100) for sys in LINEAR_SYSTEMS for m in METHODS[:3]
    ...          for M in M_LINEAR for st in ("mean", "max")]
    >>> n, total, worst = spectrum_sensitivity(WalkerStudy(tuple(cells), SIZES[False], {}),
    ...                                        "normal")
    >>> n, total, round(worst, 2)
    (27, 54, 7.07)
    """
    n, worst, total = 0, 0.0, 0
    for stat in ("mean", "max"):
        for method in METHODS[:3]:
            for a, b in zip(study.series("linear", dist, method, stat),
                            study.series("linear_alt", dist, method, stat), strict=True):
                gap = abs(a.bias - b.bias) / math.hypot(a.se, b.se)
                n += gap > z
                total += 1
                worst = max(worst, gap)
    return n, total, worst


def compute(full: bool = False, *, progress: bool = False) -> WalkerStudy:
    """Run the study (no cache): every walker and the linear map.

    Parameters
    ----------
    full : bool, optional
        Full-report sizes (:data:`SIZES`).
    progress : bool, optional
        Show progress bars.

    Returns
    -------
    WalkerStudy
    """
    size = SIZES[bool(full)]
    cells: list[Cell] = []
    for model in WALKERS:
        cells += walker_cells(model, size, progress)
    for system in LINEAR_SYSTEMS:
        cells += linear_cells(size.reps_linear, system=system)
    return WalkerStudy(tuple(cells), size, dict(STUDY_NOISE))


def study_key() -> str:
    """Cache key: the source of every walkers module and C file, the estimators and versions."""
    import hashlib
    from pathlib import Path

    import casadi
    import scipy

    from symgait.symbolic.cache import source_key

    h = hashlib.sha256()
    root = Path(__file__).parent
    for p in sorted(root.rglob("*")):
        if p.suffix in (".py", ".c", ".h") and p.is_file():
            h.update(str(p.relative_to(root)).encode() + b"\0" + p.read_bytes())
    return source_key(["symgait.floquet.estimators", "symgait.floquet.montecarlo",
                       "symgait.floquet.var_bias"], h.hexdigest(), np.__version__,
                      scipy.__version__, casadi.__version__)


_STUDIES: dict[bool, WalkerStudy] = {}


def study(full: bool = False, *, progress: bool = False) -> WalkerStudy:
    """The study of the quick (``full=False``) or full report, cached on disk and in memory.

    Parameters
    ----------
    full : bool
        The full report's replications (:data:`SIZES`).
    progress : bool
        Progress bars while simulating.

    Returns
    -------
    WalkerStudy
        Every cell.

    Examples
    --------
    >>> s = study()                                  # doctest: +SKIP
    >>> s.cell("fivelink", "normal", "yw", 300, "mean").bias > 0.1   # doctest: +SKIP
    True
    """
    from symgait.symbolic.cache import cached

    full = bool(full)
    if full not in _STUDIES:
        _STUDIES[full] = cached(f"walkers_estimator_study_{'full' if full else 'quick'}",
                                study_key(), lambda: compute(full, progress=progress))
    return _STUDIES[full]
