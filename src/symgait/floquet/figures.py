"""Figures: the thesis's Figs 1-23 and 37-39 redrawn from our Monte Carlo, and the studies.

Examples
--------
>>> import tempfile, pathlib
>>> from symgait.floquet.planner import study
>>> plan = study(multiplier=0.5, M=(10, 20), reps=50, methods=("yw",))
>>> plot_study(plan, pathlib.Path(tempfile.mkdtemp()) / "s.png").suffix
'.png'
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from symgait.io import pyplot, save_figure


def plot_study(plan, path: Path) -> Path:
    """Mean +- one SD of the largest modulus against M, one line per method.

    ``plan`` is a :class:`~symgait.floquet.planner.StudyResult`.

    Parameters
    ----------
    plan : StudyResult
        The study (its ``rows``, ``noise`` and ``dimension``).
    path : pathlib.Path
        PNG file to write.

    Returns
    -------
    pathlib.Path
        The file written.
    """
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    rows = plan.rows
    for m in dict.fromkeys(r.method for r in rows):
        rs = [r for r in rows if r.method == m]
        M = np.array([r.M for r in rs])
        mean = np.array([r.true + r.bias for r in rs])
        sd = np.array([r.sd for r in rs])
        ax.plot(M, mean, marker="o", label=m)
        ax.fill_between(M, mean - sd, mean + sd, alpha=0.12)
    ax.axhline(rows[0].true, color="k", lw=0.8, ls="--", label="true")
    ax.set_xlabel("strides M")
    ax.set_ylabel("largest |multiplier|: mean and +-1 SD")
    ax.set_title(f"{plan.noise} noise, dimension {plan.dimension}")
    ax.legend()
    fig.tight_layout()
    return save_figure(fig, path, tight=False)


# ============================================================================ thesis figures
#: What each linear-map figure of the thesis shows, by its list-of-figures number (the
#: canonical numbering): panels ``(method, noise, series)``; ``series`` are multipliers in 1-D
#: and ``"first"`` / ``"second"`` eigenvalue in 2-D (the first and second rows of Tables 4-6:
#: |lambda| = 0.1939 and the one printed 0.8631, true 0.8561).  Figs 1-3, 5-7 show the Tables 1-3
#: multiplier 0.2; Figs 4 and 8 "different values", 0.4 and 0.8; Figs 9-11 and 37-39 all three
#: (section 3.2.1: "different Floquet multipliers have been used to assess the method").  The
#: list's captions of Figs 19 and 20 repeat those of 18 and 21; by their place in the sequence
#: they are normal/second and uniform/first.
_L3 = (0.2, 0.4, 0.8)
THESIS_FIGURES: dict[int, tuple[tuple[str, str, tuple], ...]] = {
    1: (("yw", "normal", (0.2,)),), 2: (("yw", "uniform", (0.2,)),),
    3: (("yw", "lognormal", (0.2,)),), 4: (("yw", "normal", (0.4, 0.8)),),
    5: (("burg", "normal", (0.2,)),), 6: (("burg", "uniform", (0.2,)),),
    7: (("burg", "lognormal", (0.2,)),), 8: (("burg", "normal", (0.4, 0.8)),),
    9: (("ahn", "normal", _L3),), 10: (("ahn", "uniform", _L3),),
    11: (("ahn", "lognormal", _L3),),
    **{12 + 2 * i + j: ((m, noise, (("first", "second")[j],)),
                        ("vaah", noise, (("first", "second")[j],)))
       for i, noise in enumerate(("normal", "uniform", "lognormal")) for j in range(2)
       for m in ("yw",)},
    **{18 + 2 * i + j: (("burg", noise, (("first", "second")[j],)),
                        ("vaah", noise, (("first", "second")[j],)))
       for i, noise in enumerate(("normal", "uniform", "lognormal")) for j in range(2)},
    37: (("yw", "normal", _L3), ("ahn", "normal", _L3)),
    38: (("yw", "uniform", _L3), ("ahn", "uniform", _L3)),
    39: (("yw", "lognormal", _L3), ("ahn", "lognormal", _L3)),
}
METHOD_NAMES = {"yw": "Yule-Walker (3.1)", "burg": "Burg (3.3)", "ahn": "Ahn (3.7)",
                "vaah": "VAAH (3.14)"}
TABLE_OF_NOISE_1D = {"normal": 1, "uniform": 2, "lognormal": 3}
TABLE_OF_NOISE_2D = {"normal": 4, "uniform": 5, "lognormal": 6}


def panel_rows(rows: list, method: str, noise: str, series: object) -> list:
    """The Tables 1-6 rows behind one curve of a thesis figure, in increasing ``M``.

    Parameters
    ----------
    rows : list of TableRow
        Rows of Tables 1-6 (:mod:`symgait.floquet.reproduction`).
    method : str
        Estimator key.
    noise : {"normal", "uniform", "lognormal"}
        Noise distribution (selects the table).
    series : float or {"first", "second"}
        The 1-D multiplier, or which eigenvalue of the 2-D map (3.15).

    Returns
    -------
    list of TableRow
        The matching rows, by increasing ``M`` (empty if none).

    Examples
    --------
    >>> from symgait.floquet.reproduction import reproduce_tables
    >>> rows = reproduce_tables(reps=20, Ms=(10, 20))
    >>> [(r.table, r.M) for r in panel_rows(rows, "yw", "uniform", 0.4)]
    [(2, 10), (2, 20)]
    """
    if series in ("first", "second"):
        t, fm = TABLE_OF_NOISE_2D[noise], (0.1939 if series == "first" else 0.8631)
    else:
        t, fm = TABLE_OF_NOISE_1D[noise], series
    return sorted((r for r in rows if r.table == t and r.fm == fm and r.method == method),
                  key=lambda r: r.M)


def plot_thesis_figure(number: int, rows: list, path: Path, body_number: int | None = None
                       ) -> Path:
    """Our counterpart of the thesis's Figure ``number``: mean estimate +- 1 SD against M.

    Parameters
    ----------
    number : int
        The thesis figure (a key of :data:`THESIS_FIGURES`).
    rows : list of TableRow
        Rows of Tables 1-6.
    path : pathlib.Path
        PNG file to write.
    body_number : int, optional
        The number the thesis's body text uses for the figure, when it differs.

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    KeyError
        If ``number`` is not one of the reproduced figures.
    """
    from symgait.floquet.printed import LIST_OF_FIGURES

    plt = pyplot()
    panels = THESIS_FIGURES[number]
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.3), squeeze=False,
                             sharey=True)
    for ax, (method, noise, series) in zip(axes[0], panels, strict=True):
        for s in series:
            rs = panel_rows(rows, method, noise, s)
            M = np.array([r.M for r in rs])
            mean = np.array([r.true + r.bias for r in rs])
            sd = np.array([r.sd for r in rs])
            line = ax.plot(M, mean, marker="o", ms=3, label=f"|lambda| = {rs[0].true:.4g}")[0]
            ax.fill_between(M, mean - sd, mean + sd, alpha=0.15, color=line.get_color())
            ax.axhline(rs[0].true, color=line.get_color(), lw=0.8, ls="--")
        ax.set_title(f"{METHOD_NAMES[method]}, {noise} noise", fontsize=9)
        ax.set_xlabel("strides M")
        ax.legend(fontsize=7)
    axes[0][0].set_ylabel("mean estimate, band +-1 SD")
    caption = dict((n, c) for n, c, _ in LIST_OF_FIGURES)[number]
    body = f" (body caption: Figure {body_number})" if body_number not in (None, number) else ""
    fig.suptitle(f"Figure {number}{body}: {caption[:90]}", fontsize=8)
    fig.tight_layout()
    return save_figure(fig, path, tight=False)


def plot_coloured(rows: list, path: Path) -> Path:
    """Bias against the noise correlation rho, one line per estimator and M, with the limit.

    Parameters
    ----------
    rows : list of ColouredRow
        The rows of :func:`symgait.floquet.coloured.coloured_study` (only
        multiplier 0 is drawn).
    path : pathlib.Path
        PNG file to write.

    Returns
    -------
    pathlib.Path
        The file written.
    """
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.0, 4.0))
    rows = [r for r in rows if r.k == 0]
    rhos = sorted({r.rho for r in rows})
    lim = [next(r.plim - r.true for r in rows if r.rho == h) for h in rhos]
    ax.plot(rhos, lim, color="k", lw=1.5, label="plim - true (all methods)")
    for method in dict.fromkeys(r.method for r in rows):
        for M in sorted({r.M for r in rows}):
            rs = sorted((r for r in rows if r.method == method and r.M == M), key=lambda r: r.rho)
            ax.errorbar([r.rho for r in rs], [r.bias for r in rs], yerr=[2 * r.se for r in rs],
                        marker="o", ms=3, lw=0.8, capsize=2, label=f"{method}, M = {M}")
    ax.axhline(0, color="grey", lw=0.6)
    ax.set_xlabel("noise correlation rho")
    ax.set_ylabel("mean estimate - true multiplier")
    ax.set_title(f"AR(1) {rows[0].kind} noise, multiplier {rows[0].true:g}", fontsize=9)
    ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    return save_figure(fig, path, tight=False)


def plot_eigenvectors(rows: list, path: Path) -> Path:
    """Direction bias of each eigenvector against M (estimators as lines, first order dashed).

    Parameters
    ----------
    rows : list of EigenRow
        Rows of :mod:`symgait.floquet.eigvec` (only the ``angle_1`` and
        ``angle_2`` quantities are drawn).
    path : pathlib.Path
        PNG file to write.

    Returns
    -------
    pathlib.Path
        The file written.
    """
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(8.4, 3.4))
    for ax, q in zip(axes, ("angle_1", "angle_2"), strict=True):
        sel = [r for r in rows if r.quantity == q]
        for method in dict.fromkeys(r.method for r in sel):
            rs = sorted((r for r in sel if r.method == method), key=lambda r: r.M)
            ax.errorbar([r.M for r in rs], [r.bias for r in rs], yerr=[2 * r.se for r in rs],
                        marker="o", ms=3, capsize=2, label=method)
        rs = sorted((r for r in sel if r.method == sel[0].method), key=lambda r: r.M)
        ax.plot([r.M for r in rs], [r.first_order for r in rs], "k--", lw=0.8,
                label="first order")
        ax.axhline(0, color="grey", lw=0.6)
        ax.set_title(f"eigenvector of |lambda| = {'0.8561' if q == 'angle_1' else '0.1939'} "
                     f"(true {rs[0].true:.1f} deg)", fontsize=9)
        ax.set_xlabel("strides M")
        ax.legend(fontsize=7)
    axes[0].set_ylabel("direction bias, degrees")
    fig.tight_layout()
    return save_figure(fig, path, tight=False)
