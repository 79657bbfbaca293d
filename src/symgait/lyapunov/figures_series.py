"""Figures and report tables of the time-series part (validation suite, divergence, real data).

Examples
--------
>>> import tempfile, pathlib
>>> from symgait.lyapunov.divergence import divergence
>>> from symgait.lyapunov.systems import SYSTEMS
>>> p = pathlib.Path(tempfile.mkdtemp()) / "d.png"
>>> plot_divergence(divergence(SYSTEMS["henon"].series(2000)), p).exists()
True
"""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Any

import numpy as np

ECG_FILE = "mitbih208_ecg_30s.csv"
ECG_DT = 1.0 / 360.0


def plot_divergence(res: Any, path: str | Path) -> Path:
    """Rosenstein and Kantz curves with their fitted ranges (and the stride ranges) as PNG.

    Parameters
    ----------
    res : DivergenceResult
    path : path-like
        PNG file (written atomically).

    Returns
    -------
    Path
    """
    from symgait.io import pyplot, save_figure

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    k = res.steps * res.dt
    for name, style in (("rosenstein", "-"), ("kantz", "--")):
        c = getattr(res, name)
        a, b = getattr(res, f"{name}_range")
        lam = getattr(res, f"{name}_exponent")
        ax.plot(k, c, style, lw=1.2, label=f"{name.capitalize()}")
        sel = (res.steps >= a) & (res.steps <= b)
        if sel.any() and math.isfinite(lam):
            kk = k[sel]
            fit = np.polyfit(kk, c[sel], 1)
            ax.plot(kk, np.polyval(fit, kk), lw=3, alpha=0.5,
                    label=f"{name} fit: lambda_1 = {lam:.4g}")
    if res.period:
        for (a, b), lab in (((0, 1), "short-term"), ((4, 10), "long-term")):
            ax.axvspan(a * res.period * res.dt, b * res.period * res.dt, alpha=0.08,
                       color="k" if lab == "long-term" else "g", label=f"{lab} range")
    ax.set_xlabel("time (units of dt)" if res.dt != 1 else "samples")
    ax.set_ylabel("mean ln divergence")
    ax.set_title(f"divergence curves ({res.verdict})")
    ax.legend(fontsize=7)
    return save_figure(fig, path)


def fig_validation(rows: list, path: Path, title: str) -> Path:
    """Error per exponent (ours, nolds.lyap_e, nolds.lyap_r) for each system, log scale.

    Parameters
    ----------
    rows : list of ValidationRow
        Rows of :func:`symgait.lyapunov.validation.run_suite`.
    path : pathlib.Path
        PNG file to write.
    title : str
        Title of the upper panel.

    Returns
    -------
    pathlib.Path
        The file written.
    """
    from symgait.io import pyplot, save_figure
    from symgait.lyapunov.validation import BAR, error_matrix

    plt = pyplot()
    m = error_matrix(rows)
    labels = [f"{r.system}\n{100 * r.noise:g}%" if r.noise else r.system for r in rows]
    x = np.arange(len(rows))
    fig, axes = plt.subplots(2, 1, figsize=(max(7, 0.55 * len(rows) + 2), 7), sharex=True)
    series = [("ours (defaults)", "ours", "C0"), ("nolds.lyap_e", "nolds_e", "C3"),
              ("nolds.lyap_r", "nolds_r", "C2"), ("ours, Rosenstein", "div", "C1")]
    w = 0.2
    for j, (lab, key, col) in enumerate(series):
        v = m.get(f"{key}_l1")
        if v is not None and np.isfinite(v).any():
            axes[0].bar(x + (j - 1.5) * w, np.maximum(v, 1e-4), w, label=lab, color=col)
        v2 = m.get(f"{key}_l2")
        if v2 is not None and np.isfinite(v2).any():
            axes[1].bar(x + (j - 1.5) * w, np.maximum(v2, 1e-4), w, label=lab, color=col)
    axes[0].axhline(BAR["lambda1"], color="k", ls=":", lw=1, label="bar 5 %")
    axes[1].axhline(BAR["negative"], color="k", ls=":", lw=1, label="bar 10 % (maps)")
    axes[1].axhline(BAR["zero"], color="gray", ls="--", lw=1, label="bar 0.15 lambda_1 (flows)")
    axes[0].set_ylabel("|lambda_1 error| / lambda_1")
    axes[1].set_ylabel("negative exp. error (maps)\n|zero exp.| / lambda_1 (flows)")
    for ax in axes:
        ax.set_yscale("log")
        ax.legend(fontsize=6, ncol=3)
    axes[1].set_xticks(x, labels, rotation=60, fontsize=7)
    axes[0].set_title(title)
    return save_figure(fig, path)


def ecg_series() -> np.ndarray:
    """The bundled 30 s ECG excerpt (MIT-BIH record 208, mV at 360 Hz; see data/README.md)."""
    from importlib.resources import files

    from symgait.io import read_csv

    path = Path(str(files("symgait.lyapunov") / "data" / ECG_FILE))
    return read_csv(path, ["ecg_mV"], argument="path")["ecg_mV"]


def real_data_section(outdir: Path) -> str:
    """``lyapunov series`` and ``divergence`` with defaults on the bundled ECG, for the report.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing report folder; ``lyapunov_ecg_divergence.png`` is written into it.

    Returns
    -------
    str
        Markdown: verdict, exponents, embedding and divergence slopes on the ECG excerpt.
    """
    from symgait.lyapunov.divergence import divergence
    from symgait.lyapunov.timeseries import series_spectrum

    x = ecg_series()
    t0 = time.perf_counter()
    res = series_spectrum(x, dt=ECG_DT)
    t1 = time.perf_counter()
    div = divergence(x, dt=ECG_DT)
    plot_divergence(div, outdir / "lyapunov_ecg_divergence.png")
    e = res.embedding
    lines = ["### Real data: 30 s of ECG (MIT-BIH Arrhythmia Database record 208, ODC-By 1.0)", "",
             "`symgait lyapunov series` with default settings (`--dt 1/360`) on the bundled "
             "excerpt (`symgait/lyapunov/data/`, source and licence in its README):", "",
             f"- verdict: **{res.verdict}**; " + "; ".join(res.verdict_reasons),
             "- exponents judged real (1/s): " + (", ".join(
                 f"{v:.4g} +- {s:.2g}" for v, s in zip(res.exponents, res.standard_errors,
                                                      strict=True)) or "none"),
             f"- all exponents: {', '.join(f'{v:.4g}' for v in res.all_exponents)} "
             f"({', '.join(res.classification)})",
             f"- embedding: d_E {e['dim']}, lag {e['lag']}, local dim {e['local_dim']}, order "
             f"{e['order']}, {e['neighbours']} neighbours, evolve {e['evolve']}, Theiler "
             f"{e['theiler']} ({t1 - t0:.1f} s)",
             f"- divergence: Rosenstein {div.rosenstein_exponent:.4g}, Kantz "
             f"{div.kantz_exponent:.4g} 1/s ({div.verdict})", "",
             "![ecg divergence](lyapunov_ecg_divergence.png)", "",
             "A real recording is noisy and not stationary; the method says so rather than "
             "report a positive exponent.", ""]
    return "\n".join(lines)


def series_section(outdir: Path, full: bool) -> str:
    """The time-series validation part of the lyapunov report section.

    Parameters
    ----------
    outdir : pathlib.Path
        Existing report folder; the PNGs are written into it.
    full : bool
        Full mode: the whole suite at N = 5000 and 20000, noise and the held-out sets.

    Returns
    -------
    str
        Markdown of the time-series validation part.
    """
    from symgait.lyapunov.checks_series import QUICK_5000
    from symgait.lyapunov.systems import (
        HELD_OUT,
        HELD_OUT_2,
        HELD_OUT_3,
        HELD_OUT_4,
        RANDOM,
        RANDOM_2,
        SUITE,
    )
    from symgait.lyapunov.validation import outcome_counts, run_suite, table_markdown

    def held(names) -> str:
        rows = run_suite(names, 20000, (0.0,))
        counts = ", ".join(f"{k} {v}" for k, v in outcome_counts(rows).items())
        return table_markdown(rows, nolds=False) + f"\nOutcomes: {counts}.\n"

    parts = ["### Time-series spectra with default settings: the validation suite", "",
             "Ours = `series_spectrum(x, dt=dt)` with every setting chosen from the data. "
             "Truth from the exact Jacobians of the generating system (ensemble QR / Benettin "
             "on the variational equations) and along the very stretch of trajectory sampled. "
             "Errors against the ensemble truth. Bar (noise-free, 20000 samples): lambda_1 "
             "5 %, negative exponent of 2-D maps 10 %, an exponent within 0.15 lambda_1 of "
             "zero for flows, no spurious exponent. *wrong reported*: reported values outside "
             "the bar (0 = within it, or the method abstained).", ""]
    with_nolds = SUITE if full else ("henon",)
    rows5 = run_suite(SUITE if full else QUICK_5000, 5000, (0.0,), nolds=False)
    quick_nolds = run_suite(with_nolds, 5000, (0.0,), nolds=True)
    scope = "every suite system" if full else f"{', '.join(QUICK_5000)} (quick mode)"
    parts += [f"**N = 5000, noise-free**, {scope}; nolds with its defaults on "
              f"{'every system' if full else 'Henon'}:", "",
              table_markdown([r for r in rows5 if r.system not in with_nolds] + quick_nolds,
                             nolds=True)]
    figrows = quick_nolds
    if full:
        noisy5 = run_suite(SUITE, 5000, (0.01, 0.05), nolds=True)
        parts += ["**N = 20000, noise-free** (the bar; nolds' O(N^2) loops take minutes "
                  "here, they are compared at 5000):", "",
                  table_markdown(run_suite(SUITE, 20000, (0.0,)), nolds=False),
                  "**N = 5000 with nolds, 1 % and 5 % noise**:", "",
                  table_markdown(noisy5, nolds=True),
                  "**Measurement noise 1 % and 5 %, N = 20000** (no bar; noise biases the "
                  "exponents toward zero):", "",
                  table_markdown(run_suite(SUITE, 20000, (0.01, 0.05)), nolds=False),
                  "**First held-out set** (phases 1-2), N = 20000, noise-free:", "",
                  held(HELD_OUT),
                  "**Second held-out set** (phase 3; defined before the method was run on it), "
                  "N = 20000, noise-free:", "", held(HELD_OUT_2),
                  "**Third held-out set and random parameter draws** (1-D maps; Henon, Ikeda, "
                  "Lozi at random parameters), N = 20000, noise-free:", "",
                  held(HELD_OUT_3 + RANDOM),
                  "**Fourth held-out set and random draws** (Ricker, sine; Lu, Rucklidge, "
                  "Shimizu-Morioka, Sprott D; Lorenz rho, Roessler c, delayed logistic a at "
                  "random), N = 20000, noise-free:", "", held(HELD_OUT_4 + RANDOM_2)]
        figrows = quick_nolds + noisy5
    else:
        parts += ["The 20000-sample suite (the bar), noise and both held-out sets are in the "
                  "full report (`symgait reproduce --full`).", ""]
    fig_validation(figrows, outdir / "lyapunov_series_validation.png",
                   "time-series exponents: error per exponent")
    parts += ["![validation](lyapunov_series_validation.png)", ""]
    parts.append(ar2_section((5000, 20000) if full else (5000,), full))
    parts.append(real_data_section(outdir))
    return "\n".join(parts)


def ar2_section(lengths: tuple = (5000,), full: bool = False) -> str:
    """AR(2) (roots of modulus 0.9) with 5 % measurement noise: the verdict.

    Parameters
    ----------
    lengths : tuple of int, optional
        Series lengths (default ``(5000,)``).
    full : bool, optional
        Three root angles (pi/2, pi/5, pi/12) instead of pi/5 only.

    Returns
    -------
    str
        Markdown table of verdicts, one row per angle and length.
    """
    from symgait.lyapunov.systems import ar2_series
    from symgait.lyapunov.timeseries import series_spectrum

    lines = ["### A stable linear stochastic process is not called chaotic", "",
             "AR(2) with complex roots of modulus 0.9 (angle theta), 5 % measurement noise:", "",
             "| theta | N | verdict | largest exponent | reported (real) exponents | reason |",
             "|---|---|---|---|---|---|"]
    for theta in (math.pi / 2, math.pi / 5, math.pi / 12) if full else (math.pi / 5,):
        for n in lengths:
            r = series_spectrum(ar2_series(n, theta=theta, seed=3))
            lines.append(f"| {theta:.3f} | {n} | {r.verdict} | {r.all_exponents[0]:.3g} | "
                         f"{', '.join(f'{v:.3g}' for v in r.exponents) or 'none'} | "
                         f"{r.verdict_reasons[0][:90]} |")
    return "\n".join(lines) + "\n"
