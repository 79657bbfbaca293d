"""Walking benchmarks: numeric basins, Gilbert-Tan sets, generated C predicate.

- numeric basin: 10^6 initial states x 50 steps, vectorised NumPy (goal < 2 s) against a
  per-point Python loop over the same map (timed on a subset, scaled to 10^6 points;
  both drop a state at its first violation);
- Gilbert-Tan admissible set of the positional controller (goal < 1 s) against the
  brute-force basin on a 10^6-point grid;
- the generated C ``walking_is_recoverable_positional`` on 10^6 states against the
  lambdified SymPy predicate;
- ``symgait walking basin --points`` on 10^6 rows (10^5 quick), read in chunks through the
  generated C predicate: wall time and peak memory, against symgait 0.1's way (the whole
  file at once through the lambdified predicate; 9.5 s and 200 MB measured here).
"""

from __future__ import annotations

import numpy as np

from symgait.bench import median_time, row


def run(quick: bool) -> list[dict]:
    from symgait.codegen import compile_function
    from symgait.models import derivation
    from symgait.walking.admissible import positional_admissible
    from symgait.walking.basins import recoverable_sympy
    from symgait.walking.maps import step_map, viable_loop, viable_mask
    from symgait.walking.params import WalkingParams
    from symgait.walking.viability import grid_states

    p = WalkingParams()
    side = 316 if quick else 1000
    X, _ = grid_states("positional", p, side)
    n = X.shape[0]
    m = step_map("positional", p)
    lo, hi = np.array([0.0]), np.array([p.w_max])
    reps = 3 if quick else 5
    ours = median_time(lambda: viable_mask(m, X, lo, hi, 50), reps)
    sub = X[np.random.default_rng(0).choice(n, 2000 if quick else 10000, replace=False)]
    base_sub = median_time(lambda: viable_loop(m, sub, lo, hi, 50), 1)
    base = base_sub * n / sub.shape[0]
    rows = [row(f"walking numeric basin {n} states x 50 steps", ours,
                f"per-point Python loop (x{n // sub.shape[0]} of {sub.shape[0]})", base,
                points=n, steps=50, goal_s=2.0)]
    t_lp = median_time(lambda: positional_admissible(p), reps)
    rows.append(row("walking Gilbert-Tan set, positional (LP)", t_lp,
                    f"brute-force grid basin ({n} states x 50 steps)", ours, goal_s=1.0,
                    steps=positional_admissible(p).steps))
    spec = derivation("walking").function("walking_is_recoverable_positional")
    f = compile_function(spec)
    pv = np.array([p.omega, p.T, p.b_z, p.k, p.w_max])
    t_c = median_time(lambda: f(x=X, p=pv), reps)
    recoverable_sympy("positional", p, X[:10])  # build the lambdified function once
    t_py = median_time(lambda: recoverable_sympy("positional", p, X), reps)
    rows.append(row(f"walking is_recoverable C ({f.backend}) {n} states", t_c,
                    "sympy.lambdify numpy predicate", t_py))
    rows.append(_streamed_points(quick))
    return rows


def _streamed_points(quick: bool) -> dict:
    """``walking basin --points`` on 10^6 rows: time and peak memory, and the 0.1 way."""
    import os
    import sys
    import tempfile

    from symgait.bench import measure_command, measure_process

    n = 100_000 if quick else 1_000_000
    rng = np.random.default_rng(2)
    X = np.column_stack([rng.uniform(-0.1, 0.2, n), rng.uniform(-1, 1, n),
                         rng.uniform(-0.5, 0.5, n)])
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, "points.csv")
        with open(src, "w") as fh:
            fh.write("z,zdot,zc\n")
            np.savetxt(fh, X, delimiter=",", fmt="%.17g")
        ours, peak = measure_command(["walking", "basin", "--controller", "positional",
                                      "--points", src, "--json", "--out",
                                      os.path.join(tmp, "out.json")])

        # symgait 0.1: the whole file at once, the lambdified predicate, a JSON list
        code = ("import json, sys; from symgait.io import read_csv; "
                "from symgait.walking.basins import basin, recoverable_sympy; "
                "from symgait.walking.params import WalkingParams; p = WalkingParams(); "
                "x = read_csv(sys.argv[1], ('z', 'zdot', 'zc'), argument='points').data; "
                "r = basin('positional', p).as_dict(); "
                "r['recoverable'] = [bool(v) for v in recoverable_sympy('positional', p, x)]; "
                "print(json.dumps(r, indent=1))")
        base, base_peak = measure_process([sys.executable, "-c", code, src])
    return row(f"walking basin --points, {n} rows (CLI, chunks, generated C predicate)", ours,
               "symgait 0.1's way: the whole file at once through the lambdified predicate "
               "(a fresh interpreter too)", base, peak_mb=peak, baseline_peak_mb=base_peak,
               rows=n, goal_peak_mb=500.0)
