"""Floquet multipliers of one stride record: the validated entry point of the package.

:func:`estimate` checks the record (finite, enough strides for its
dimension, no constant or collinear state variable), runs one estimator of
:mod:`symgait.floquet.estimators`, optionally adds bootstrap intervals
(:mod:`symgait.floquet.bootstrap`) and returns a :class:`FloquetEstimate`
whose every number is finite.

Examples
--------
>>> import numpy as np
>>> x = 0.5 ** np.arange(8.0) + np.array([0, .01, -.01, .02, 0, -.02, .01, 0])
>>> r = estimate(x, "yw")
>>> r.dimension, r.n_strides, round(r.max_abs, 3)
(1, 8, 0.467)
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from symgait.errors import (
    InputError,
    require_array,
    require_choice,
    require_finite_result,
    require_range,
    require_seed,
)
from symgait.floquet.bootstrap import KINDS, Intervals, bootstrap_intervals, check_boot_work
from symgait.floquet.estimators import (
    CORRECTIONS,
    METHODS,
    estimate_jacobian,
    estimate_multipliers,
    minimum_strides,
)
from symgait.results import Result

#: Most state variables accepted (a d x d Jacobian needs far more than d strides anyway).
MAX_DIMENSION = 100


@dataclass(frozen=True)
class FloquetEstimate(Result):
    """The Floquet multipliers of a stride record, as :func:`estimate` returns them.

    Attributes
    ----------
    method : str
        The estimator (``"yw"``, ``"ls"``, ``"burg"``, ``"ahn"``, ``"vaah"``).
    n_strides : int
        Strides in the record.
    dimension : int
        State variables per stride.
    jacobian : numpy.ndarray
        The estimated return-map Jacobian, ``(d, d)``.
    multipliers : numpy.ndarray
        Its eigenvalues (complex), by decreasing modulus.
    max_abs : float
        The largest modulus.
    intervals : Intervals or None
        Bootstrap intervals when asked for.

    Examples
    --------
    >>> import numpy as np
    >>> r = estimate(np.array([1.0, 0.52, 0.24, 0.13, 0.05, 0.04]), "ls")
    >>> sorted(r.as_dict())
    ['dimension', 'jacobian', 'max_abs', 'method', 'multipliers', 'n_strides']
    """

    method: str
    n_strides: int
    dimension: int
    jacobian: np.ndarray
    multipliers: np.ndarray
    max_abs: float
    intervals: Intervals | None = None

    def as_dict(self) -> dict:
        """The JSON layout of ``symgait floquet estimate --json`` (a public interface).

        Returns
        -------
        dict
            ``method``, ``n_strides``, ``dimension``, ``jacobian``, ``multipliers``
            (each ``{"re", "im", "abs"}``), ``max_abs`` and, with intervals,
            ``intervals``.

        Examples
        --------
        >>> import numpy as np
        >>> r = estimate(np.array([1.0, 0.52, 0.24, 0.13, 0.05, 0.04]), "yw")
        >>> sorted(r.as_dict()["multipliers"][0])
        ['abs', 'im', 're']
        """
        out = {"method": self.method, "n_strides": self.n_strides, "dimension": self.dimension,
               "jacobian": np.asarray(self.jacobian, dtype=float).tolist(),
               "multipliers": [{"re": float(z.real), "im": float(z.imag), "abs": float(abs(z))}
                               for z in self.multipliers],
               "max_abs": float(self.max_abs)}
        if self.intervals is not None:
            out["intervals"] = self.intervals.as_dict()
        return out


def stride_record(strides: object, method: str = "vaah", *,
                  names: Sequence[str] | None = None) -> np.ndarray:
    """``strides`` as a validated float array ``(M, d)`` for ``method``.

    Parameters
    ----------
    strides : array_like, shape (M,) or (M, d)
        One row per stride, one column per state variable.
    method : str
        The estimator it is for (sets the fewest strides and the dimension).
    names : sequence of str, optional
        Names of the state variables, used in messages.

    Returns
    -------
    numpy.ndarray
        The record, ``(M, d)``.

    Examples
    --------
    >>> stride_record([[1.0, 0.1], [0.5, 0.3], [0.3, 0.2]]).shape
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: strides = ... is not allowed: has 3 strides; method vaah needs ...
    >>> stride_record([1.0, 0.5, 0.3, 0.2]).shape
    (4, 1)
    """
    require_choice("method", method, METHODS)
    X = require_array("strides", strides)
    if X.ndim == 1:
        X = X[:, None]
    if X.ndim != 2 or X.shape[1] < 1:
        raise InputError("strides", strides, "must have shape (M,) or (M, d): one row per "
                         "stride, one column per state variable")
    M, d = X.shape
    label = list(names) if names is not None and len(names) == d else [str(j + 1)
                                                                       for j in range(d)]
    if d > MAX_DIMENSION:
        raise InputError("strides", strides, f"has {d} state variables; at most "
                         f"{MAX_DIMENSION} are accepted")
    need = minimum_strides(method, d)
    if M < need:
        raise InputError("strides", strides, f"has {M} strides; method {method} needs at least "
                         f"{need} for {d} state variable(s)")
    if method == "ahn" and d != 1:
        raise InputError("method", method, "ahn needs one state variable; use vaah for d > 1")
    for j in range(d):
        if np.ptp(X[:, j]) == 0:
            raise InputError("strides", strides, f"column {label[j]!r} is constant")
    return X


def check_noise(X: np.ndarray, method: str, *, known_mean: bool, correction: str,
                bootstrap: bool) -> None:
    """Refuse records the estimators cannot be trusted on (collinear, noise-free, non-stationary).

    The Yule-Walker fit must be defined (no collinear columns).  The bias
    adjustments of ``ahn``/``vaah`` and the bootstrap assume a noisy stable map:
    a record with zero residuals (exactly on a linear map) has no noise to
    correct for or resample, and the adjustment (3.6) of the thesis is derived
    for ``|lambda| < 1`` (a Burg estimate on the unit circle means the record
    is not a noisy stable return map).

    Parameters
    ----------
    X : numpy.ndarray
        The validated record ``(M, d)``.
    method, correction : str
        The estimator and its adjustment.
    known_mean : bool
        Whether the mean is removed.
    bootstrap : bool
        Whether intervals are asked for.

    Returns
    -------
    None
        Raises :class:`~symgait.errors.InputError` naming ``strides``.

    Examples
    --------
    >>> x = np.array([[1.0], [-1.0], [1.0], [-1.0], [1.0], [-1.0]])
    >>> check_noise(x, "ahn", known_mean=False, correction="thesis", bootstrap=False)
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: strides = ... is not allowed: has zero residuals (it lies exactly ...
    """
    from symgait.floquet.estimators import burg, moments, yule_walker

    centred = X if known_mean else X - X.mean(axis=0)
    sv = np.linalg.svd(centred, compute_uv=False)
    if sv[-1] <= 1e-10 * sv[0]:
        raise InputError("strides", X, "has collinear state variables (one column is a linear "
                         f"combination of the others: singular values {sv[0]:.3g} to "
                         f"{sv[-1]:.3g}); drop the dependent column")
    try:
        Jy = yule_walker(X, known_mean=known_mean)
    except np.linalg.LinAlgError:
        Jy = np.full((X.shape[1], X.shape[1]), np.nan)
    if not np.all(np.isfinite(Jy)):
        raise InputError("strides", X, "has collinear state variables (the stride covariance "
                         "is singular)")
    C1, Sf, Sb, _ = moments(X, known_mean)
    resid = np.trace(Sb - Jy @ C1.T)
    noisy = resid > 1e-12 * np.trace(Sb)
    adjusted = method in ("ahn", "vaah")
    if not noisy and (adjusted or bootstrap):
        raise InputError("strides", X, "has zero residuals (it lies exactly on a linear map): "
                         "the bias adjustments and the bootstrap need noise; use method yw, ls "
                         "or burg without intervals")
    if adjusted and correction != "first-order":
        rho = float(np.max(np.abs(np.linalg.eigvals(burg(X, known_mean=known_mean)))))
        if rho >= 1 - 1e-9:
            raise InputError("strides", X, f"has a Burg estimate of modulus {rho:.6g}: the "
                             "adjustment (3.6) of ahn/vaah holds for |lambda| < 1 only; use "
                             "correction='first-order' or method yw, ls or burg")


def estimate(strides: object, method: str = "vaah", *, known_mean: bool = False,
             correction: str = "thesis", bootstrap: int | None = None, level: float = 0.95,
             interval: str = "bias-corrected", seed: int | None = 0,
             names: Sequence[str] | None = None) -> FloquetEstimate:
    """Floquet multipliers of a stride record, with optional bootstrap intervals.

    Parameters
    ----------
    strides : array_like, shape (M,) or (M, d)
        One row per stride (a state on the Poincare section), one column per
        state variable; finite, at least ``d + 2`` strides, no constant column.
    method : {"yw", "ls", "burg", "ahn", "vaah"}
        Yule-Walker (3.1), least squares with intercept (S1), Burg (3.3),
        Ahn-Hogan (3.7, one state variable) or VAAH (3.10)-(3.14).
    known_mean : bool
        The strides are deviations from the fixed point (no mean removal).
    correction : {"thesis", "first-order", "printed-3.14"}
        Bias adjustment of ``ahn``/``vaah``: (3.7)'s, the derived first-order
        one, or (3.14) with its printed sign.
    bootstrap : int, optional
        Resamples for bootstrap intervals, at least 20 (``None``: no intervals).
    level : float
        Coverage of the intervals, in (0, 1).
    interval : {"bias-corrected", "basic"}
        Interval construction (:func:`~symgait.floquet.bootstrap.bootstrap_intervals`).
    seed : int or None
        Bootstrap seed, in [0, 2**32 - 1].
    names : sequence of str, optional
        Names of the state variables, used in messages.

    Returns
    -------
    FloquetEstimate
        Jacobian, multipliers (decreasing modulus), their largest modulus and
        the intervals.

    Examples
    --------
    >>> from symgait.floquet.montecarlo import simulate
    >>> X = simulate([[0.2, 0.01], [0.4, 0.85]], 200, 1, cov=4, seed=1)[0]
    >>> r = estimate(X, "vaah", bootstrap=100, seed=3)
    >>> r.dimension, r.n_strides, r.intervals.n_boot
    (2, 200, 100)
    >>> lo, hi = r.intervals.max_abs
    >>> bool(0 < lo < hi < 1)
    True
    """
    X = stride_record(strides, method, names=names)
    require_choice("correction", correction, CORRECTIONS)
    require_choice("interval", interval, KINDS)
    seed = require_seed("seed", seed)
    require_range("level", level, 0.0, 1.0)
    if bootstrap is not None:
        check_boot_work("bootstrap", bootstrap, *X.shape)
    kw = {"known_mean": bool(known_mean), "correction": correction}
    check_noise(X, method, known_mean=bool(known_mean), correction=correction,
                bootstrap=bootstrap is not None)
    J = estimate_jacobian(X, method, **kw)
    w = estimate_multipliers(X, method, **kw)
    require_finite_result(f"the {method} estimate", [*np.ravel(J), *np.ravel(w)],
                          {"method": method, "correction": correction})
    ci = None
    if bootstrap is not None:
        ci = bootstrap_intervals(X, method, n_boot=int(bootstrap), level=level,
                                 kind=interval, seed=seed, **kw)
        require_finite_result("the bootstrap intervals",
                              [*ci.max_abs, *(v for pair in ci.multipliers_abs for v in pair)],
                              {"bootstrap": bootstrap, "seed": seed})
    return FloquetEstimate(method, int(X.shape[0]), int(X.shape[1]), np.asarray(J, dtype=float),
                           np.asarray(w, dtype=complex), float(np.max(np.abs(w))), ci)


def estimate_file(path: object, method: str = "vaah", **kw: object) -> FloquetEstimate:
    """:func:`estimate` on a stride CSV file (one row per stride, header optional).

    Parameters
    ----------
    path : path-like
        The CSV file, read by :func:`symgait.io.read_csv` (UTF-8 with or without
        a byte-order mark; NaN, infinite, non-numeric and ragged rows are refused
        with their row and column).
    method : str
        The estimator, as for :func:`estimate`.
    **kw
        Further keywords of :func:`estimate`.

    Returns
    -------
    FloquetEstimate
        As :func:`estimate`; errors about the record name ``path``.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "s.csv"
    >>> _ = f.write_text("x\\n1\\n0.4\\n0.3\\n-0.1\\n0.05\\n")
    >>> estimate_file(f, "yw").n_strides
    5
    """
    from symgait.io import read_csv

    table = read_csv(path, argument="path", header="auto")
    try:
        return estimate(table.data, method, names=table.names, **kw)  # type: ignore[arg-type]
    except InputError as exc:
        if exc.argument == "strides":
            raise InputError("path", str(path), exc.allowed) from None
        raise
