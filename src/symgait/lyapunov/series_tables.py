"""Tables 5.2-5.4 of the seed (time-series spectra of the biped) as data, and ours beside them.

Transcribed from ``001_3a8d4396c689bdcf.txt`` (Yang 2007, section 5.3): per
``(T_evol, T_lag)`` in samples (h = 5e-4 s), the printed exponents and their
printed relative errors (%) against the model-based ``-10.3318, -18.0704``.
The thesis's exponents are **bits per second** (erratum ``yang2007:4.5.2``):
ours (natural log) are divided by ln 2 before they are put beside them.

Examples
--------
>>> t = THESIS_TABLES["5.4"]
>>> t.dim, t.order, t.rows[(600, 500)]
(2, 2, (-10.6537, 3.12, -19.9426, 10.36))
>>> round(printed_error_recomputed("5.4", (600, 500))[0], 2)
3.12
"""

from __future__ import annotations

import math
from dataclasses import dataclass

SEED = "001_3a8d4396c689bdcf.txt"
THESIS_REFERENCE = (-10.3318, -18.0704)
"""The thesis's model-based exponents (bits/s), the reference of its relative errors."""


@dataclass(frozen=True)
class ThesisTable:
    """One of Tables 5.2-5.4: ``rows[(T_evol, T_lag)] = (lam_a, err_a %, lam_b, err_b %)``."""

    name: str
    dim: int
    order: int
    columns: tuple[int, int]
    """Which exponents (1-based, largest first) of the ``dim`` the table shows."""
    rows: dict

    def settings(self) -> list[tuple[int, int]]:
        """``(T_evol, T_lag)`` pairs in printed order."""
        return list(self.rows)


def _rows(block: dict[int, list[tuple[float, float, float, float]]]) -> dict:
    lags = (100, 200, 300, 400, 500)
    return {(ev, lag): vals for ev, lst in block.items() for lag, vals in zip(lags, lst,
                                                                               strict=True)}


THESIS_TABLES: dict[str, ThesisTable] = {
    "5.2": ThesisTable("Table 5.2", 2, 1, (1, 2), _rows({
        400: [(-3.0286, 70.69, -3.9217, 78.30), (-3.4420, 66.69, -4.3993, 75.65),
              (-2.5035, 75.77, -4.8993, 72.89), (-1.6060, 84.46, -4.6540, 74.25),
              (-1.4051, 86.40, -4.5415, 74.87)],
        500: [(-2.7081, 73.79, -4.1002, 77.31), (-2.4541, 76.25, -4.7122, 73.92),
              (-1.9481, 81.14, -5.6142, 68.93), (-1.9017, 81.59, -5.5429, 69.33),
              (-1.7689, 82.88, -5.4910, 69.61)],
        600: [(-3.0858, 70.13, -4.4933, 75.13), (-2.5334, 75.48, -5.2282, 71.07),
              (-2.8566, 72.35, -5.6717, 68.61), (-2.7713, 73.18, -5.1070, 71.74),
              (-2.3163, 77.58, -5.7342, 68.27)]})),
    "5.3": ThesisTable("Table 5.3", 5, 1, (4, 5), _rows({
        400: [(-6.0906, 41.05, -11.3631, 37.12), (-8.8755, 14.10, -10.8925, 39.72),
              (-10.3733, 0.40, -15.6721, 13.27), (-10.0746, 2.49, -27.7914, 53.80),
              (-16.9300, 63.86, -25.4629, 40.91)],
        500: [(-6.3917, 38.14, -12.1951, 32.51), (-10.2626, 0.67, -12.8257, 29.02),
              (-12.7572, 23.48, -16.6464, 7.88), (-17.9346, 73.59, -24.4320, 35.20),
              (-12.5367, 21.34, -29.4321, 62.87)],
        600: [(-7.1900, 30.41, -13.6164, 24.65), (-10.6688, 3.26, -10.7559, 40.48),
              (-16.8478, 63.07, -19.5681, 8.29), (-19.1858, 85.70, -23.3168, 29.03),
              (-10.0056, 3.16, -34.0555, 88.46)]})),
    "5.4": ThesisTable("Table 5.4", 2, 2, (1, 2), _rows({
        400: [(-7.7220, 25.26, -18.3770, 1.70), (-7.7734, 24.76, -17.9987, 0.40),
              (-7.7804, 24.69, -18.0775, 0.04), (-7.7779, 24.72, -18.1034, 0.18),
              (-7.7605, 24.89, -18.2308, 0.89)],
        500: [(-9.2915, 10.07, -19.7182, 9.12), (-9.3494, 9.51, -18.8249, 4.18),
              (-9.3515, 9.49, -18.9325, 4.77), (-9.3256, 9.74, -19.0590, 5.47),
              (-9.2921, 10.06, -19.1059, 5.73)],
        600: [(-10.5810, 2.41, -22.5561, 24.82), (-10.7262, 3.82, -20.2052, 11.81),
              (-10.7365, 3.92, -19.7989, 9.57), (-10.7184, 3.74, -19.8684, 9.95),
              (-10.6537, 3.12, -19.9426, 10.36)]})),
}


def printed_error_recomputed(table: str, key: tuple[int, int]) -> tuple[float, float]:
    """Relative errors (%) recomputed from the printed exponents and the printed reference.

    Parameters
    ----------
    table : str
        Key of :data:`THESIS_TABLES` (``"5.2"``, ``"5.3"``, ``"5.4"``).
    key : tuple of int
        ``(evolve, lag)`` of a row.

    Returns
    -------
    tuple of float
        Relative errors [%] of the two exponents against :data:`THESIS_REFERENCE`.

    Examples
    --------
    >>> [round(v, 2) for v in printed_error_recomputed("5.2", (400, 100))]
    [70.69, 78.3]
    """
    lam_a, _, lam_b, _ = THESIS_TABLES[table].rows[key]
    return (100 * abs(lam_a - THESIS_REFERENCE[0]) / abs(THESIS_REFERENCE[0]),
            100 * abs(lam_b - THESIS_REFERENCE[1]) / abs(THESIS_REFERENCE[1]))


def biped_series(duration: float = 10.0, n: int = 20000):
    """The thesis's chapter-5 series: theta of the run from (pi/36, -0.1 rad/s), h = 5e-4.

    Returns ``(x, model_exponents)``: the first ``n`` samples and the
    model-based exponents (1/s, natural log) of that same run.

    Parameters
    ----------
    duration : float, optional
        Simulated time [s] (default 10).
    n : int, optional
        Samples kept (default 20000).

    Returns
    -------
    x : numpy.ndarray, shape (n,)
        ``theta`` [rad].
    model_exponents : numpy.ndarray, shape (2,)
        Model-based exponents [1/s].
    """
    from symgait.lyapunov.controller import simulate

    run = simulate(math.pi / 36, -0.1, duration=duration)
    return run.x[:n, 0], run.exponents


def our_table(table: str, x=None, model=None, refit: bool = True) -> list[dict]:
    """Our spectrum at every setting of ``table`` on the biped's series, in bits/s.

    Each row: ``evolve, lag``, the thesis's exponents and errors, ours
    (``ours``, bits/s), every exponent of the embedding (``all``, bits/s), our
    errors (%) against our model-based exponents of the same run (bits/s), and
    ``degenerate_fits``.  With ``refit``,
    rank-deficient local fits are refitted at the highest identifiable
    order (``cond_max = COND_MAX``, see :func:`~symgait.lyapunov.timeseries.series_spectrum`).

    Parameters
    ----------
    table : str
        Key of :data:`THESIS_TABLES`.
    x : numpy.ndarray or None, optional
        The series (None: :func:`biped_series`).
    model : sequence of float or None, optional
        Model-based exponents [1/s] of the run behind ``x`` (needed with ``x``).
    refit : bool, optional
        Refit rank-deficient local maps at a lower order.

    Returns
    -------
    list of dict
        One row per setting of the table (keys above, plus ``thesis``,
        ``thesis_error``, ``reference``, ``n_jacobians``).
    """
    from symgait.lyapunov.timeseries import COND_MAX, series_spectrum, thesis_fit

    if x is None:
        x, model = biped_series()
    ln2 = math.log(2.0)
    ref = [float(v) / ln2 for v in model]
    t = THESIS_TABLES[table]
    out = []
    for (ev, lag), (la, ea, lb, eb) in t.rows.items():
        res = series_spectrum(x, **thesis_fit(t.dim, t.order, lag), evolve=ev, dt=5e-4,
                              cond_max=COND_MAX if refit else None)
        ours = [float(res.all_exponents[c - 1]) / ln2 for c in t.columns]
        out.append({"evolve": ev, "lag": lag, "thesis": [la, lb], "thesis_error": [ea, eb],
                    "ours": ours, "reference": ref,
                    "all": [float(v) / ln2 for v in res.all_exponents],
                    "error": [100 * abs(o - r) / abs(r) for o, r in zip(ours, ref, strict=True)],
                    "degenerate_fits": res.settings["degenerate_fits"],
                    "n_jacobians": res.n_jacobians})
    return out


def table_markdown(table: str, rows: list[dict]) -> str:
    """Markdown of one thesis table with our numbers beside it.

    Parameters
    ----------
    table : str
        Key of :data:`THESIS_TABLES`.
    rows : list of dict
        Rows of :func:`our_table` for that table (at least one).

    Returns
    -------
    str
        Markdown: heading line and table.
    """
    t = THESIS_TABLES[table]
    a, b = t.columns
    head = (f"**{t.name}** (d_E = {t.dim}, order {t.order}; lambda_{a}, lambda_{b}; "
            "all in bits/s. Thesis errors vs -10.3318, -18.0704; ours vs our model-based "
            f"{rows[0]['reference'][0]:.4f}, {rows[0]['reference'][1]:.4f} of the same 10 s run)")
    lines = [head, "", f"| T_evol | T_lag | thesis lambda_{a} | err % | ours | err % | "
             f"thesis lambda_{b} | err % | ours | err % | degenerate fits |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['evolve']} | {r['lag']} | {r['thesis'][0]:.4f} | "
                     f"{r['thesis_error'][0]:.2f} | {r['ours'][0]:.4f} | {r['error'][0]:.2f} | "
                     f"{r['thesis'][1]:.4f} | {r['thesis_error'][1]:.2f} | {r['ours'][1]:.4f} | "
                     f"{r['error'][1]:.2f} | {r['degenerate_fits']}/{r['n_jacobians']} |")
    return "\n".join(lines) + "\n"
