"""Tables 1-6 Monte Carlo: vectorised estimators vs a per-replication statsmodels loop."""

from __future__ import annotations

import numpy as np

from symgait.bench import median_time, row


def _baseline(X1: list[np.ndarray], X2: list[np.ndarray]) -> None:
    """What a user would write: one statsmodels call per replication and method."""
    from statsmodels.regression.linear_model import burg, yule_walker
    from statsmodels.tsa.api import VAR

    for X in X1:
        for x in X[..., 0]:
            yule_walker(x, order=1, method="mle", demean=False, result_object=False)
            burg(x, order=1, demean=False)
    for X in X2:
        for x in X:
            np.linalg.eigvals(VAR(x).fit(1, trend="n").coefs[0])


def run(quick: bool) -> list[dict]:
    from symgait.floquet.estimators import estimate_multipliers
    from symgait.floquet.montecarlo import simulate
    from symgait.floquet.printed import J_2D, M_GRID
    from symgait.floquet.reproduction import reproduce_tables

    reps = 100 if quick else 1000
    Ms = M_GRID[::3] if quick else M_GRID
    X1 = [simulate(0.4, M, reps, seed=M) for M in Ms]
    X2 = [simulate(J_2D, M, reps, cov=4, seed=M) for M in Ms]

    def ours():
        for X in X1:
            estimate_multipliers(X, "yw", known_mean=True)
            estimate_multipliers(X, "burg", known_mean=True)
        for X in X2:
            estimate_multipliers(X, "yw", known_mean=True)

    t_ours = median_time(ours, repeats=5)
    t_base = median_time(lambda: _baseline(X1, X2), repeats=1 if not quick else 2)
    rows = [row(f"floquet: estimates for {len(Ms)} M x {reps} reps (1-D yw+burg, 2-D yw)",
                t_ours, "statsmodels per-replication loop", t_base)]
    t_tab = median_time(lambda: reproduce_tables(reps=reps, Ms=Ms), repeats=1)
    # the baseline for the whole design: 9 one-dimensional + 3 two-dimensional studies
    rows.append(row(f"floquet: Tables 1-6 design ({reps} reps, incl. simulation)", t_tab,
                    "statsmodels loop (estimation only, scaled)", t_base * 3.0,
                    note="baseline = measured loop x 3 (9 1-D studies of 2 methods + 3 2-D)"))
    return rows
