"""Monte Carlo study of the estimators and a stride-count planner.

For a given multiplier (or Jacobian), noise model and candidate stride
counts, a seeded Monte Carlo gives every estimator's bias, spread and RMSE
of the largest multiplier modulus, and the fewest strides that reach a
target RMSE, so that an experimenter can choose how many strides to record.
Every input is validated and the work is bounded before it starts.

Examples
--------
>>> r = study(multiplier=0.8, M=(20, 80), reps=2000, methods=("yw", "vaah"), target_rmse=0.1)
>>> sorted(r.recommended_M)
['vaah', 'yw']
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from symgait.errors import (
    InputError,
    require_array,
    require_choice,
    require_finite,
    require_finite_result,
    require_int,
    require_positive,
    require_seed,
    require_work,
)
from symgait.floquet.estimators import CORRECTIONS, METHODS
from symgait.floquet.montecarlo import NOISES, bias_study
from symgait.results import Result

M_DEFAULT = (10, 20, 30, 40, 50, 60, 70, 80, 90, 100)
MAX_DIMENSION = 10
MAX_M = 100_000
MAX_REPS = 1_000_000
#: simulated stride values (reps x sum(M) x d) one study may ask for, and held at once
MAX_WORK = 2e8
MAX_HELD = 5e7


@dataclass(frozen=True)
class StudyRow(Result):
    """Bias, spread and RMSE of the largest multiplier modulus for one method and ``M``.

    Attributes
    ----------
    method : str
        The estimator.
    M : int
        Strides per series.
    true : float
        The true largest modulus.
    bias, se, sd, rmse : float
        Mean estimate minus truth, its standard error, the spread, the RMSE.

    Examples
    --------
    >>> StudyRow("yw", 20, 0.8, -0.1, 0.01, 0.2, 0.22).as_dict()["M"]
    20
    """

    method: str
    M: int
    true: float
    bias: float
    se: float
    sd: float
    rmse: float


@dataclass(frozen=True)
class StudyResult(Result):
    """What :func:`study` returns.

    Attributes
    ----------
    rows : tuple of StudyRow
        One per method and ``M``.
    recommended_M : dict
        ``{method: fewest M with RMSE <= target_rmse, or None}``.
    target_rmse : float
        The target.
    dimension : int
        State variables of the map.
    noise : str
        The noise distribution.
    multipliers : numpy.ndarray
        The true multipliers (complex).

    Examples
    --------
    >>> r = study(multiplier=0.5, M=(10,), reps=100, methods=("yw",))
    >>> r.dimension, len(r.rows)
    (1, 1)
    """

    rows: tuple
    recommended_M: dict
    target_rmse: float
    dimension: int
    noise: str
    multipliers: np.ndarray


def study_map(jacobian: object = None, multiplier: object = None) -> np.ndarray:
    """The (stable) Jacobian of a study: a ``d x d`` matrix, or a diagonal of multipliers.

    Parameters
    ----------
    jacobian : array_like, optional
        ``(d, d)``, or its ``d*d`` entries row by row.
    multiplier : float or sequence of float, optional
        Multipliers of a diagonal map (used when ``jacobian`` is not given; default 0.8).

    Returns
    -------
    numpy.ndarray
        The Jacobian, ``(d, d)``, all multipliers inside the unit circle.

    Examples
    --------
    >>> study_map(multiplier=[0.5, -0.2]).tolist()
    [[0.5, 0.0], [0.0, -0.2]]
    >>> study_map(multiplier=float("nan"))
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: multiplier = nan is not allowed: must be finite
    """
    if jacobian is not None and multiplier is not None:
        raise InputError("jacobian", jacobian, "give either jacobian or multiplier, not both")
    if jacobian is None:
        name, value = "multiplier", 0.8 if multiplier is None else multiplier
        for v in np.ravel(np.asarray(value, dtype=object)):
            require_finite(name, v)               # names the bad entry, not "<array>"
        m = np.atleast_1d(require_array(name, value))
        if m.ndim != 1:
            raise InputError(name, value, "must be a number or a list of numbers")
        J = np.diag(m)
    else:
        name, value = "jacobian", jacobian
        for v in np.ravel(np.asarray(jacobian, dtype=object)):
            require_finite(name, v)
        J = require_array(name, jacobian)
        if J.ndim == 1:
            d = int(round(np.sqrt(J.size)))
            if d * d != J.size:
                raise InputError(name, value, "must list d*d entries row by row")
            J = J.reshape(d, d)
        if J.ndim != 2 or J.shape[0] != J.shape[1]:
            raise InputError(name, value, "must be a square matrix")
    if not 1 <= J.shape[0] <= MAX_DIMENSION:
        raise InputError(name, value, f"must have 1 to {MAX_DIMENSION} state variables")
    rho = float(np.max(np.abs(np.linalg.eigvals(J))))
    if not rho < 1:
        raise InputError(name, value, f"all multipliers must have modulus < 1 (the largest is "
                         f"{rho:.6g}; the study starts the map in its stationary state)")
    return J


def _stride_counts(M: Sequence[int]) -> list[int]:
    Ms = list(np.atleast_1d(M).tolist()) if not isinstance(M, (list, tuple)) else list(M)
    if not 1 <= len(Ms) <= 100:
        raise InputError("M", M, "must list 1 to 100 stride counts")
    return [require_int("M", m, 4, MAX_M, why="d + 2 strides is the least any method "
                        "accepts, and M = 4 the least for the mean-removed estimators")
            for m in Ms]


def study(jacobian: object = None, *, multiplier: object = None,
          M: Sequence[int] = M_DEFAULT, reps: int = 1000,
          methods: Sequence[str] = ("yw", "ls", "burg", "vaah"), noise: str = "normal",
          known_mean: bool = False, correction: str = "thesis", target_rmse: float = 0.05,
          seed: int | None = 0, progress: bool = False) -> StudyResult:
    """Monte Carlo bias and RMSE of the largest multiplier modulus against the stride count.

    Parameters
    ----------
    jacobian : array_like, optional
        Jacobian of the linearised return map, ``(d, d)`` or ``d*d`` entries.
    multiplier : float or sequence of float, optional
        Multipliers of a diagonal map instead (default 0.8).
    M : sequence of int
        Stride counts, each in [4, 1e5].
    reps : int
        Replications per ``M``, in [10, 1e6].
    methods : sequence of str
        Estimators (``"yw"``, ``"ls"``, ``"burg"``, ``"ahn"`` (d = 1), ``"vaah"``).
    noise : {"normal", "uniform", "lognormal"}
        Noise distribution.
    known_mean : bool
        Estimate through the known fixed point.
    correction : {"thesis", "first-order", "printed-3.14"}
        Adjustment of ``ahn``/``vaah``.
    target_rmse : float
        RMSE the recommended stride count must reach, > 0.
    seed : int or None
        Seed, in [0, 2**32 - 1].
    progress : bool
        Show a progress bar.

    Returns
    -------
    StudyResult
        One row per method and ``M`` and the recommended stride count per method.

    Examples
    --------
    >>> r = study(multiplier=0.6, M=(10, 40), reps=500, methods=("yw", "ahn"))
    >>> [(row.method, row.M) for row in r.rows]
    [('yw', 10), ('ahn', 10), ('yw', 40), ('ahn', 40)]
    """
    J = study_map(jacobian, multiplier)
    d = J.shape[0]
    Ms = _stride_counts(M)
    reps = require_int("reps", reps, 10, MAX_REPS)
    methods = [require_choice("methods", m, METHODS) for m in methods]
    if not methods:
        raise InputError("methods", methods, "must name at least one method")
    if d > 1 and "ahn" in methods:
        raise InputError("methods", ",".join(methods), "ahn needs d = 1 (use vaah)")
    require_choice("noise", noise, NOISES)
    require_choice("correction", correction, CORRECTIONS)
    target_rmse = require_positive("target_rmse", target_rmse)
    seed = require_seed("seed", seed)
    require_work("reps", float(reps) * sum(Ms) * d, MAX_WORK, "simulated stride values",
                 value=reps)
    require_work("M", float(reps) * max(Ms) * d, MAX_HELD, "stride values held at once "
                 "(reps x the largest M x d)", value=max(Ms))
    cells = bias_study(J, Ms, reps, methods, noise=noise, known_mean=known_mean,
                       start="stationary", correction=correction,
                       seed=0 if seed is None else seed, key=7, progress=progress)
    rows = tuple(StudyRow(c.method, c.M, c.true, c.bias, c.se, c.sd, c.rmse)
                 for c in cells if c.k == 0)
    require_finite_result("the study's biases", [(r.bias, r.sd) for r in rows],
                          {"multiplier" if jacobian is None else "jacobian":
                           multiplier if jacobian is None else jacobian, "M": Ms})
    rec: dict[str, int | None] = {}
    for m in methods:
        ok = [r.M for r in rows if r.method == m and r.rmse <= target_rmse]
        rec[m] = int(min(ok)) if ok else None
    return StudyResult(rows, rec, float(target_rmse), int(d), noise,
                       np.linalg.eigvals(J).astype(complex))


def stride_plan(J: float | Sequence, Ms: Sequence[int] = M_DEFAULT, reps: int = 2000,
                methods: Sequence[str] = ("yw", "ls", "burg", "vaah"), **kw) -> StudyResult:
    """:func:`study` under its earlier name and argument order (``J``, ``Ms``).

    Parameters
    ----------
    J : float or array_like
        Multiplier or Jacobian.
    Ms : sequence of int
        Stride counts.
    reps : int
        Replications.
    methods : sequence of str
        Estimators.
    **kw
        Further keywords of :func:`study`.

    Returns
    -------
    StudyResult
        As :func:`study`; ``result["rows"]`` and ``row["method"]`` still work.

    Examples
    --------
    >>> plan = stride_plan(0.8, Ms=(20, 80), reps=200, methods=("yw",))
    >>> plan["rows"][0]["method"]
    'yw'
    """
    if np.ndim(J) == 0:
        return study(multiplier=float(J), M=Ms, reps=reps, methods=methods, **kw)
    return study(np.asarray(J, dtype=float), M=Ms, reps=reps, methods=methods, **kw)
