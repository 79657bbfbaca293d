"""Floquet-multiplier estimators judged against the walkers' exact multipliers.

As in seed 000, Tables 7-9: noisy stride data from a walker (noise injected
per stride, three distributions), the estimators of
:mod:`symgait.floquet.estimators` applied to the first ``M`` strides of each
replication, and the bias of the mean and of the maximum multiplier modulus
against the exact values (eigenvalues of the AD Jacobian).

Why the mean-modulus bias shrinks more slowly than ``1/M`` (and, at fixed
noise, eventually more slowly than ``1/sqrt(M)``): the walkers' stride maps
have multipliers that are exactly zero (the simplest walker two, the compass
one: the post-impact state lies on a lower-dimensional set).  An estimate of a
zero multiplier is ``O(1/sqrt(M))`` Gaussian, and its *modulus* is biased by
``E|N(0, s^2/M)| = s sqrt(2/(pi M))``, a bias no ``1/M`` correction removes;
it dominates the mean modulus.  The nonzero multipliers' moduli are smooth
functions of the Jacobian, so their bias is ``O(1/M)``.  Separately, the
stride map is nonlinear: at a noise level ``sd`` the best linear fit differs
from the Jacobian by ``O(sd)`` for skewed (lognormal) noise and ``O(sd^2)``
otherwise, a floor that does not shrink with ``M``.  :func:`multiplier_bias`
gives the bias of each exact multiplier separately.

Examples
--------
>>> rows = estimator_bias("compass", [20], noise=1e-4, reps=2, methods=("yw",))
>>> sorted(rows[0])[:5]
['M', 'bias_max', 'bias_mean', 'correction', 'dist']
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

#: Default per-stride noise SD (the simplest walker falls at 1e-4 with lognormal noise;
#: the five-link biped's states stay within 0.05 of the gait at 1e-3 over 50 strides).
DEFAULT_NOISE = {"simplest": 3e-5, "compass": 1e-3, "fivelink": 1e-3}
#: Estimators compared by default: ``method`` or ``method/correction``.
DEFAULT_METHODS = ("yw", "burg", "vaah", "vaah/first-order")


def split_method(spec: str) -> tuple[str, str]:
    """``"vaah/first-order"`` -> ``("vaah", "first-order")``; no slash: thesis correction.

    Parameters
    ----------
    spec : str
        ``method`` or ``method/correction``.

    Returns
    -------
    method, correction : str
        ``correction`` is ``"thesis"`` without a slash.

    Examples
    --------
    >>> split_method("yw"), split_method("vaah/first-order")
    (('yw', 'thesis'), ('vaah', 'first-order'))
    """
    method, _, corr = spec.partition("/")
    return method, corr or "thesis"


def estimates(spec: str, X: np.ndarray) -> np.ndarray:
    """Multipliers ``(reps, d)`` of estimator ``spec`` on stride data ``(reps, M, d)``.

    Parameters
    ----------
    spec : str
        ``method`` or ``method/correction`` (:func:`split_method`).
    X : numpy.ndarray
        Stride data, shape ``(reps, M, d)``.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(reps, d)``
        (:func:`symgait.floquet.estimators.estimate_multipliers`).

    Examples
    --------
    >>> X = np.random.default_rng(0).standard_normal((3, 50, 2))
    >>> estimates("yw", X).shape
    (3, 2)
    """
    from symgait.floquet.estimators import estimate_multipliers

    method, corr = split_method(spec)
    return estimate_multipliers(X, method, correction=corr)


def walker_data(model: str, M: int, *, noise: float | None = None, dist: str = "normal",
                reps: int = 20, seed: int = 0, params: dict[str, float] | None = None,
                progress: bool = False) -> tuple[np.ndarray, Any]:
    """``reps`` noisy stride series of length ``M`` and the gait (:func:`.strides.stride_batch`).

    Parameters
    ----------
    model : str
        ``"simplest"``, ``"compass"`` or ``"fivelink"``.
    M : int
        Strides per series.
    noise : float, optional
        Per-stride noise SD (default :data:`DEFAULT_NOISE` of the model).
    dist : str, optional
        Noise distribution (default ``"normal"``).
    reps : int, optional
        Number of series (default 20).
    seed : int, optional
        Seed of the first series (default 0).
    params : dict of str to float, optional
        Parameter overrides.
    progress : bool, optional
        Show a progress bar (default False).

    Returns
    -------
    data : numpy.ndarray
        Shape ``(reps, M, dim)``.
    gait : Gait
        The exact period-one gait.
    """
    from symgait.walkers.strides import stride_batch

    sd = DEFAULT_NOISE[model] if noise is None else noise
    return stride_batch(model, reps, M, sd, dist, params=params, seed=seed, progress=progress)


def estimator_bias(
    model: str,
    Ms: Sequence[int],
    *,
    noise: float | None = None,
    dist: str = "normal",
    reps: int = 20,
    methods: Sequence[str] = DEFAULT_METHODS,
    seed: int = 0,
    params: dict[str, float] | None = None,
    data: tuple[np.ndarray, Any] | None = None,
) -> list[dict[str, Any]]:
    """Mean bias of the estimated mean and maximum multiplier modulus.

    Parameters
    ----------
    model : str
        ``"simplest"``, ``"compass"`` or ``"fivelink"``.
    Ms : sequence of int
        Numbers of strides (each replication uses its first ``M`` strides).
    noise, dist : float, str
        Per-stride noise SD (default :data:`DEFAULT_NOISE`) and distribution.
    reps : int
        Replications (seeds ``seed, seed + 1, ...``).
    methods : sequence of str
        Estimators ``method`` or ``method/correction`` (``"vaah/first-order"``).
    seed : int
        Seed of the first replication (default 0).
    params : dict of str to float, optional
        Parameter overrides of the walker.
    data : (array, Gait), optional
        Stride data ``(reps, >= max(Ms), d)`` and gait already simulated.

    Returns
    -------
    list of dict
        One row per ``(method, M)``: ``bias_mean``, ``bias_max`` (estimate
        minus exact, averaged over replications), their standard errors
        ``se_mean``, ``se_max``, and ``exact_mean``, ``exact_max``.

    Examples
    --------
    Given data (here a linear map with multipliers 0.6 and 0.2, not a walker):

    >>> from types import SimpleNamespace
    >>> rng = np.random.default_rng(0)
    >>> D = np.zeros((5, 400, 2))
    >>> for k in range(1, 400):
    ...     D[:, k] = D[:, k - 1] * [0.6, 0.2] + rng.standard_normal((5, 2))
    >>> gait = SimpleNamespace(multipliers=np.array([0.6, 0.2]))
    >>> r = estimator_bias("simplest", [400], methods=["yw"], data=(D, gait))[0]
    >>> r["method"], r["M"], r["exact_max"], abs(r["bias_max"]) < 0.1
    ('yw', 400, 0.6, True)
    >>> multiplier_bias("yw", D, gait, [100, 400]).shape
    (2, 2)
    """
    D, gait = data if data is not None else walker_data(
        model, max(Ms), noise=noise, dist=dist, reps=reps, seed=seed, params=params)
    exact = np.abs(gait.multipliers)
    rows = []
    n = D.shape[0]
    for spec in methods:
        method, corr = split_method(spec)
        for M in Ms:
            mods = np.abs(estimates(spec, D[:, :M, :]))
            mean, mx = mods.mean(axis=-1) - exact.mean(), mods.max(axis=-1) - exact.max()
            rows.append({"method": method, "correction": corr, "M": int(M), "dist": dist,
                         "exact_mean": float(exact.mean()), "exact_max": float(exact.max()),
                         "bias_mean": float(mean.mean()), "bias_max": float(mx.mean()),
                         "se_mean": float(mean.std(ddof=1) / np.sqrt(n)) if n > 1 else np.nan,
                         "se_max": float(mx.std(ddof=1) / np.sqrt(n)) if n > 1 else np.nan})
    return rows


def multiplier_bias(spec: str, D: np.ndarray, gait: Any, Ms: Sequence[int]) -> np.ndarray:
    """Bias of each exact multiplier's modulus, ``(len(Ms), d)``; estimates matched to exact.

    Columns follow ``gait.multipliers`` (largest modulus first, so the zero
    multipliers come last).

    Parameters
    ----------
    spec : str
        ``method`` or ``method/correction``.
    D : numpy.ndarray
        Stride data ``(reps, >= max(Ms), d)``.
    gait : Gait
        The exact gait (its ``multipliers``).
    Ms : sequence of int
        Numbers of strides used.

    Returns
    -------
    numpy.ndarray
        Shape ``(len(Ms), d)``: mean estimated modulus minus exact modulus.
    """
    from symgait.floquet.estimators import match_to

    out = []
    for M in Ms:
        w = match_to(gait.multipliers, estimates(spec, D[:, :M, :]))
        out.append(np.abs(w).mean(axis=0) - np.abs(gait.multipliers))
    return np.array(out)


def bias_table(rows: list[dict[str, Any]], dist: str, title: str) -> str:
    """Markdown in the layout of seed 000's Tables 7-9 (bias x 10^4, rows FM x method).

    Parameters
    ----------
    rows : list of dict
        Rows of :func:`estimator_bias` (other distributions are skipped).
    dist : str
        The noise distribution shown.
    title : str
        First line of the table.

    Returns
    -------
    str
        The title line and a Markdown table, one column per ``M``.

    Examples
    --------
    >>> row = {"method": "yw", "correction": "thesis", "M": 50, "dist": "normal",
    ...        "exact_mean": 0.5, "exact_max": 0.6, "bias_mean": -1e-3, "bias_max": 2e-3,
    ...        "se_mean": 1e-4, "se_max": 2e-4}
    >>> print(bias_table([row], "normal", "Table"))
    Table (normal noise; bias x 10^4, +- 1 SE)
    <BLANKLINE>
    | FM | method | M=50 |
    |---|---|---|
    | mean 0.5000 | yw | -10 +- 1 |
    | max 0.6000 | yw | 20 +- 2 |
    <BLANKLINE>
    """
    rows = [r for r in rows if r["dist"] == dist]
    Ms = sorted({r["M"] for r in rows})
    specs = list(dict.fromkeys((r["method"], r["correction"]) for r in rows))
    lines = [f"{title} ({dist} noise; bias x 10^4, +- 1 SE)", "",
             "| FM | method | " + " | ".join(f"M={m}" for m in Ms) + " |",
             "|---|---|" + "---|" * len(Ms)]
    for stat in ("mean", "max"):
        for method, corr in specs:
            sel = {r["M"]: r for r in rows if (r["method"], r["correction"]) == (method, corr)}
            fm = sel[Ms[0]][f"exact_{stat}"]
            label = method + ("" if corr == "thesis" else f" ({corr})")
            cells = [f"{1e4 * sel[m][f'bias_{stat}']:.0f} +- {1e4 * sel[m][f'se_{stat}']:.0f}"
                     for m in Ms]
            lines.append(f"| {stat} {fm:.4f} | {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
