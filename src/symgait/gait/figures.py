"""Figures of the gait package (PNG): largest multiplier against phase, foot placement.

Examples
--------
>>> import numpy as np, tempfile, pathlib
>>> from symgait.floquet.montecarlo import simulate
>>> from symgait.gait.phasewise import phase_multipliers
>>> r = phase_multipliers(simulate(0.5, 40, 3, seed=0), "yw", n_boot=50)
>>> plot_max_modulus(r, pathlib.Path(tempfile.mkdtemp()) / "fm.png").suffix
'.png'
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from symgait.io import save_figure


def plot_max_modulus(res: Any, path: str | Path, *, truth: float | None = None,
                     title: str | None = None, argument: str = "plot") -> Path:
    """Largest multiplier modulus against phase with its bootstrap band (PNG).

    Parameters
    ----------
    res : PhaseMultipliers
        From :func:`symgait.gait.phasewise.phase_multipliers`.
    path : str or pathlib.Path
        The PNG to write (its directory must exist).
    truth : float, optional
        An exact value to draw as a dashed line.
    title : str, optional
        Figure title (default: strides and dimension).
    argument : str, optional
        Parameter named in errors about ``path`` (default ``"plot"``).

    Returns
    -------
    pathlib.Path
        The written file.
    """
    from symgait.io import pyplot

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    lo, hi = res.max_abs_interval[:, 0], res.max_abs_interval[:, 1]
    ax.fill_between(res.phases, lo, hi, color="C0", alpha=0.25,
                    label=f"{100 * res.level:.0f}% {res.kind} bootstrap interval")
    ax.plot(res.phases, res.max_abs, "o-", color="C0", ms=3, label=f"{res.method} estimate")
    if truth is not None:
        ax.axhline(truth, color="k", ls="--", lw=1, label="exact")
    ax.axhline(1.0, color="C3", lw=0.8)
    ax.set_xlabel("phase of the stride (%)")
    ax.set_ylabel("largest |Floquet multiplier|")
    ax.set_xlim(float(np.min(res.phases)), float(np.max(res.phases)) or 1.0)
    ax.set_ylim(0, max(1.05, float(np.max(hi)) * 1.05))
    ax.set_title(title or f"{res.n_strides} strides, dimension {res.dimension}")
    ax.legend(fontsize=8, loc="upper right")
    return save_figure(fig, path, argument=argument, make_parents=False)


def plot_placement(fit: Any, path: str | Path, *, argument: str = "plot") -> Path:
    """Lateral margin of stability per step against the XCoM deviation, with both fits.

    Parameters
    ----------
    fit : PlacementFit
        From :func:`symgait.gait.placement.fit_recording`.
    path : str or pathlib.Path
        The PNG to write (its directory must exist).
    argument : str, optional
        Parameter named in errors about ``path`` (default ``"plot"``).

    Returns
    -------
    pathlib.Path
        The written file.
    """
    from symgait.io import pyplot

    plt = pyplot()
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.0, 3.6))
    n = np.arange(len(fit.mos_lateral))
    a1.plot(n, fit.mos_lateral, ".-", ms=4)
    a1.axhline(fit.offset.b_z, color="C1", label=f"offset b_z = {fit.offset.b_z:.4f} m")
    a1.set_xlabel("step")
    a1.set_ylabel("lateral margin of stability (m)")
    a1.legend(fontsize=8)
    x = fit.regressor
    a2.plot(x, fit.mos_lateral, ".", ms=4, label="steps")
    xs = np.linspace(x.min(), x.max(), 2)
    a2.plot(xs, fit.positional.b_z + fit.positional.k * xs, color="C2",
            label=f"positional k = {fit.positional.k:.3f}")
    a2.axhline(fit.offset.b_z, color="C1", ls="--", label="offset")
    a2.set_xlabel("XCoM deviation from the target, s(xi - z_c) (m)")
    a2.set_ylabel("lateral margin (m)")
    a2.set_title(f"better: {fit.better}")
    a2.legend(fontsize=8)
    return save_figure(fig, path, argument=argument, make_parents=False)
