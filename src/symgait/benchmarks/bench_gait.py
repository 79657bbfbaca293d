"""Phase-wise Floquet multipliers with bootstrap intervals: stacked NumPy vs a statsmodels loop.

Ours: :func:`symgait.gait.phasewise.phase_multipliers` with ``method="ls"`` and
``kind="basic"`` (the residual bootstrap around the least-squares fit, each
resample re-estimated by least squares), all phases and resamples stacked in
one array.  Baseline: what a user would write: for each phase, a
``statsmodels`` VAR(1) fit with a constant, then the same residual bootstrap
with one VAR fit per resample, in Python loops.  Both see the same data and
the same resample indices; the benchmark asserts that both give the same
multipliers at the point estimate (and reports the interval difference).
Full size: 101 phases, 1000 resamples, 100 strides of 6 channels (the
baseline's 101 x 1001 VAR fits take minutes: timed once); ``--quick``: 11
phases, 100 resamples.  Our default (bias-corrected) interval's time is an extra.
"""

from __future__ import annotations

import time

import numpy as np

from symgait.bench import median_time, row


def _data(P: int, M: int = 100, d: int = 6, seed: int = 0) -> np.ndarray:
    from symgait.floquet.montecarlo import simulate

    rng = np.random.default_rng(seed)
    A = 0.6 * np.linalg.qr(rng.standard_normal((d, d)))[0]
    X = simulate(A, M, 1, seed=seed)[0]
    return X[None] + 0.2 * rng.standard_normal((P, M, d))  # phases: noisy views of one walk


def _statsmodels_loop(X: np.ndarray, idx: np.ndarray, level: float = 0.95) -> tuple:
    from statsmodels.tsa.api import VAR

    a = (1 - level) / 2
    point, ints = [], []
    for Xp in X:
        Z = (Xp - Xp.mean(0)) / Xp.std(0)
        res = VAR(Z).fit(1, trend="c")
        A = res.coefs[0]
        w = np.linalg.eigvals(A)
        point.append(np.sort(np.abs(w))[::-1])
        E = Z[1:] - Z.mean(0) - (Z[:-1] - Z.mean(0)) @ A.T
        E = E - E.mean(0)
        mx = []
        for b in range(idx.shape[0]):
            y = np.empty_like(Z)
            y[0] = Z[0]
            for k in range(1, len(Z)):
                y[k] = y[k - 1] @ A.T + E[idx[b, k - 1]]
            mx.append(np.max(np.abs(np.linalg.eigvals(VAR(y).fit(1, trend="c").coefs[0]))))
        q_lo, q_hi = np.quantile(mx, [a, 1 - a])
        t = point[-1][0]
        ints.append((2 * t - q_hi, 2 * t - q_lo))
    return np.array(point), np.array(ints)


def run(quick: bool) -> list[dict]:
    from symgait.gait.phasewise import phase_multipliers

    P, B = (11, 100) if quick else (101, 1000)
    X = _data(P)
    idx = np.random.default_rng(0).integers(0, X.shape[1] - 1, size=(B, X.shape[1] - 1))

    def ours() -> object:
        return phase_multipliers(X, "ls", n_boot=B, kind="basic", seed=0)

    r = ours()
    ours_s = median_time(ours, 3)
    t0 = time.perf_counter()
    point, ints = _statsmodels_loop(X, idx)
    base_s = time.perf_counter() - t0
    diff = float(np.max(np.abs(np.abs(r.multipliers) - point)))
    assert diff < 1e-8, f"point estimates differ by {diff}"
    bc_s = median_time(lambda: phase_multipliers(X, "vaah", n_boot=B), 1)
    return [row(f"gait: phase-wise multipliers, {P} phases x {B} resamples, 100 strides x 6",
                ours_s, "statsmodels VAR(1) loop per phase and resample", base_s,
                point_max_abs_diff=diff,
                interval_max_abs_diff=float(np.max(np.abs(r.max_abs_interval - ints))),
                bias_corrected_s=bc_s, baseline_repeats=1)]
