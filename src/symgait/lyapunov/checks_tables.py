"""Registered checks of Tables 5.2-5.4 at the thesis's best settings, and the 6.74 % claim.

The referee of each time-series spectrum is the model-based spectrum (variational
flow, saltation at the switches) of the same 10 s run; the printed numbers are
only put beside ours (bits/s, erratum ``yang2007:4.5.2``).
"""

from __future__ import annotations

import functools
import itertools
import math

import numpy as np

from symgait.verify.checks import CheckResult, check

MODEL = "lyapunov"


def best_setting(table: str) -> tuple[int, int]:
    """The ``(T_evol, T_lag)`` of the thesis's smallest average printed error in ``table``.

    Parameters
    ----------
    table : str
        ``"5.2"``, ``"5.3"`` or ``"5.4"``.

    Returns
    -------
    tuple of int

    Examples
    --------
    >>> best_setting("5.4"), best_setting("5.3")
    ((600, 500), (400, 300))
    """
    from symgait.lyapunov.series_tables import THESIS_TABLES

    rows = THESIS_TABLES[table].rows
    return min(rows, key=lambda k: rows[k][1] + rows[k][3])


def closest_pair(spectrum: np.ndarray, reference: np.ndarray) -> tuple[tuple[int, int], float]:
    """The two exponents (1-based) of ``spectrum`` closest to ``reference`` (mean relative error).

    Parameters
    ----------
    spectrum : ndarray
        All exponents of an embedding, largest first.
    reference : ndarray
        The two true exponents, largest first.

    Returns
    -------
    tuple
        ``((i, j), mean relative error %)``, by brute force over all pairs.

    Examples
    --------
    >>> closest_pair(np.array([-1.0, -8.0, -12.0, -17.0]), np.array([-8.3, -17.1]))[0]
    (2, 4)
    """
    best = None
    for i, j in itertools.combinations(range(len(spectrum)), 2):
        err = 50 * (abs(spectrum[i] - reference[0]) / abs(reference[0])
                    + abs(spectrum[j] - reference[1]) / abs(reference[1]))
        if best is None or err < best[1]:
            best = ((i + 1, j + 1), float(err))
    return best


def mean_error(values: tuple[float, float], reference: tuple[float, float]) -> float:
    """Mean relative error [%] of two exponents against a reference pair.

    Parameters
    ----------
    values, reference : tuple of float

    Returns
    -------
    float

    Examples
    --------
    >>> round(mean_error((-10.6537, -19.9426), (-10.3318, -18.0704)), 2)
    6.74
    """
    return 50.0 * sum(abs(v - r) / abs(r) for v, r in zip(values, reference, strict=True))


@functools.lru_cache(maxsize=1)
def best_settings_spectra() -> dict:
    """Our spectra (bits/s) at each table's best printed setting, with the model reference.

    Returns
    -------
    dict
        ``table -> {"setting", "all", "ours", "error", "average", "pair", "pair_error",
        "printed_average"}`` and ``"reference"`` (bits/s).

    Examples
    --------
    >>> sorted(k for k in best_settings_spectra() if k != "reference")  # doctest: +SKIP
    ['5.2', '5.3', '5.4']
    """
    from symgait.lyapunov.series_tables import THESIS_TABLES, biped_series
    from symgait.lyapunov.timeseries import COND_MAX, series_spectrum, thesis_fit

    x, model = biped_series()
    ln2 = math.log(2.0)
    ref = np.asarray(model, float) / ln2
    out: dict = {"reference": ref.tolist()}
    for name, t in THESIS_TABLES.items():
        ev, lag = best_setting(name)
        res = series_spectrum(x, **thesis_fit(t.dim, t.order, lag), evolve=ev, dt=5e-4,
                              cond_max=COND_MAX)
        spec = np.asarray(res.all_exponents, float) / ln2
        ours = spec[[c - 1 for c in t.columns]]
        err = 100 * np.abs(ours - ref) / np.abs(ref)
        pair, pair_err = closest_pair(spec, ref)
        pr = t.rows[(ev, lag)]
        out[name] = {"setting": (ev, lag), "all": spec.tolist(), "ours": ours.tolist(),
                     "error": err.tolist(), "average": float(err.mean()), "pair": pair,
                     "pair_error": pair_err, "printed": [pr[0], pr[2]],
                     "printed_average": 0.5 * (pr[1] + pr[3])}
    return out


@check(MODEL)
def series_tables_best_settings():
    """Tables 5.2-5.4 at the thesis's best settings: ours vs the model-based spectrum."""
    from symgait.lyapunov.printed import ACCEPTANCE

    s = best_settings_spectra()
    out = []
    for name in ("5.2", "5.4"):
        r = s[name]
        out.append(CheckResult(
            f"{MODEL}.table_{name.replace('.', '_')}.best.average_error", MODEL,
            f"Table {name} at (T_evol, T_lag) = {r['setting']}: mean relative error [%] of our "
            "two exponents vs the model-based spectrum of the same run, below the thesis's "
            f"acceptance standard ({ACCEPTANCE['average']:g} %)",
            " ".join(f"{v:.4f}" for v in r["ours"]), " ".join(f"{v:.4f}" for v in s["reference"]),
            r["average"], ACCEPTANCE["average"]))
    r = s["5.3"]
    out.append(CheckResult(
        f"{MODEL}.table_5_3.best.closest_pair", MODEL,
        f"Table 5.3 at {r['setting']}: of the five exponents of the 5-D linear maps "
        f"({', '.join(f'{v:.3f}' for v in r['all'])} bits/s), the pair closest to the model "
        f"(brute force) is {r['pair']}; its mean relative error [%] (columns 4, 5: "
        f"{r['average']:.1f} %)", f"pair {r['pair']}", " ".join(f"{v:.4f}" for v in s["reference"]),
        r["pair_error"], ACCEPTANCE["each"]))
    return out
