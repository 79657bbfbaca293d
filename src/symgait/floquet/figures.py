"""Figures in the style of the thesis's Figs 1-24: estimate (mean and spread) against M.

Examples
--------
>>> import tempfile, pathlib
>>> from symgait.floquet.planner import stride_plan
>>> plan = stride_plan(0.5, Ms=(10, 20), reps=50, methods=("yw",))
>>> plot_study(plan, pathlib.Path(tempfile.mkdtemp()) / "s.png").suffix
'.png'
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from symgait.io import pyplot, save_figure


def plot_study(plan: dict, path: Path) -> Path:
    """Mean +- one SD of the largest modulus against M, one line per method."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    rows = plan["rows"]
    for m in dict.fromkeys(r["method"] for r in rows):
        rs = [r for r in rows if r["method"] == m]
        M = np.array([r["M"] for r in rs])
        mean = np.array([r["true"] + r["bias"] for r in rs])
        sd = np.array([r["sd"] for r in rs])
        ax.plot(M, mean, marker="o", label=m)
        ax.fill_between(M, mean - sd, mean + sd, alpha=0.12)
    ax.axhline(rows[0]["true"], color="k", lw=0.8, ls="--", label="true")
    ax.set_xlabel("strides M")
    ax.set_ylabel("largest |multiplier|: mean and +-1 SD")
    ax.set_title(f"{plan['noise']} noise, dimension {plan['dimension']}")
    ax.legend()
    fig.tight_layout()
    return save_figure(fig, path, tight=False)


def plot_table_estimates(rows: list, table: int, path: Path) -> Path:
    """Mean estimate +- SD against M for each method and multiplier of one table (our MC)."""
    plt = pyplot()
    sel = [r for r in rows if r.table == table]
    fms = list(dict.fromkeys(r.fm for r in sel))
    fig, axes = plt.subplots(1, len(fms), figsize=(4.0 * len(fms), 3.6), squeeze=False)
    for ax, fm in zip(axes[0], fms, strict=True):
        rs = [r for r in sel if r.fm == fm]
        for m in dict.fromkeys(r.method for r in rs):
            q = [r for r in rs if r.method == m]
            M = np.array([r.M for r in q])
            mean = np.array([r.true + r.bias for r in q])
            sd = np.array([r.rmse for r in q])
            ax.errorbar(M, mean, yerr=sd, marker="o", ms=3, capsize=2, label=m)
        ax.axhline(rs[0].true, color="k", lw=0.8, ls="--")
        ax.set_title(f"Table {table}: multiplier {rs[0].true:.4f}")
        ax.set_xlabel("M")
        ax.legend(fontsize=8)
    axes[0][0].set_ylabel("mean estimate (bars: RMSE)")
    fig.tight_layout()
    return save_figure(fig, path, tight=False)
