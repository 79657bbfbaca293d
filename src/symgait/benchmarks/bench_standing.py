"""Standing-biped benchmarks, measured side by side in one run.

- compiled batched torque bounds (generated C through the batch pointer interface) against
  ``sympy.lambdify(..., "numpy")`` of the same five bounds and two critical velocities,
  on 10^6 states (goal: >= 10x);
- the same compiled function called through CasADi's own evaluator with DM conversion
  (what a CasADi user would do without the generated batch loop);
- cold derivation of the model (fresh cache, a subprocess) against the warm cache load;
- warm ``import symgait`` in a subprocess against ``import sympy``;
- ``symgait standing bounds --states`` on 10^6 rows (10^5 quick), streamed in chunks: wall
  time and peak memory of the command, against the per-row records and CSV formatting of
  symgait 0.1 (timed on a tenth of the rows and scaled; 0.1 took 78 s and 3.3 GB on 10^6 rows
  on the issue's machine, 55 s and 3.4 GB measured here before the change).
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time

import numpy as np

from symgait.bench import median_time, row


def _subprocess_time(code: str, env: dict | None = None, repeats: int = 3) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True, env=env,
                       capture_output=True)
        times.append(time.perf_counter() - t0)
    return float(np.median(times))


def run(quick: bool) -> list[dict]:
    import sympy as sp

    from symgait.models import derivation
    from symgait.standing import symbols as S
    from symgait.standing.bounds import bounds_function, torque_bounds
    from symgait.standing.params import StandingParams

    ds = derivation("standing")
    p = StandingParams.table33()
    n = 100_000 if quick else 1_000_000
    rng = np.random.default_rng(0)
    th = rng.uniform(-p.theta_star, p.theta_star, n) * 0.999
    td = rng.uniform(-3.0, 3.0, n)
    torque_bounds(th[:10], td[:10], p)  # compile and load once
    reps = 3 if quick else 5
    ours = median_time(lambda: torque_bounds(th, td, p), reps)
    spec = ds.function("standing_bounds")
    exprs = [e for _, es in spec.outputs for e in es]
    f_all = sp.lambdify((S.theta, S.thetadot, *S.PARAMS), exprs, "numpy")
    pv = p.vector()
    with np.errstate(all="ignore"):
        base = median_time(lambda: f_all(th, td, *pv), 1 if not quick else 2)
        ref = f_all(th[:1000], td[:1000], *pv)
    mine = bounds_function(jacobians=False)(x=np.column_stack([th[:1000], td[:1000]]), p=pv)
    got = np.concatenate([mine[k] for k, _ in spec.outputs], axis=1)
    want = np.column_stack([np.broadcast_to(np.asarray(v, float), (1000,)) for v in ref])
    fin = np.isfinite(want)
    err = float(np.max(np.abs(got[fin] - want[fin]) / np.maximum(1, np.abs(want[fin]))))
    rows = [row(f"standing torque bounds, {n} states (generated C batch)", ours,
                "sympy.lambdify numpy, the same 16 outputs", base, max_rel_diff=err)]
    names = ["tau_lift", "tau_slip_posterior", "tau_slip_anterior", "tau_cop_heel",
             "tau_cop_toe", "thetadot_cr1", "thetadot_cr2"]
    from symgait.codegen import compile_function
    from symgait.symbolic import FunctionSpec

    raw = compile_function(FunctionSpec("standing_bounds_raw", spec.inputs,
                                        tuple((k, (ds.expr(k),)) for k in names)))
    x = np.column_stack([th, td])
    raw(x=x[:10], p=pv)
    ours_raw = median_time(lambda: raw(x=x, p=pv), reps)
    f7 = sp.lambdify((S.theta, S.thetadot, *S.PARAMS), [ds.expr(k) for k in names], "numpy")
    base7 = median_time(lambda: f7(th, td, *pv), reps)
    rows.append(row(f"5 bounds + 2 critical velocities only, {n} states (generated C batch)",
                    ours_raw, "sympy.lambdify numpy, the same 7 expressions", base7))
    fc = bounds_function("casadi", False).casadi
    m = 20_000
    x = np.column_stack([th[:m], td[:m]]).T
    fmap, pm = fc.map(m), np.tile(pv[:, None], (1, m))  # built outside the timed call
    cas = median_time(lambda: fmap(x, pm), 3) * n / m
    rows.append(row(f"standing torque bounds, {n} states (compiled C batch)", ours,
                    f"casadi.Function.map with DM conversion (scaled from {m})", cas))
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, SYMGAIT_CACHE_DIR=tmp)
        code = "from symgait.models import derivation; derivation('standing')"
        cold = _subprocess_time(code, env, repeats=1)
        warm = _subprocess_time(code, env, repeats=3)
    rows.append(row("standing derivation from the disk cache (subprocess)", warm,
                    "cold SymPy derivation, empty cache (subprocess)", cold,
                    goal_cold_s=30.0))
    rows.append(_streamed_states(quick))
    imp = _subprocess_time("import symgait", repeats=5)
    sym = _subprocess_time("import sympy", repeats=5)
    rows.append(row("warm `import symgait` (subprocess, incl. interpreter start)", imp,
                    "`import sympy` (subprocess, incl. interpreter start)", sym,
                    goal_s=0.5))
    return rows


def _per_row_csv(b) -> str:  # noqa: ANN001 - a TorqueBounds
    """CSV text as symgait 0.1 made it: one record dict per state, one str() per cell."""
    from symgait.standing.bounds import CSV_COLUMNS, bounds_records

    lines = [",".join(CSV_COLUMNS)]
    for r in bounds_records(b):
        lines.append(",".join("" if r[c] is None else str(r[c]) for c in CSV_COLUMNS))
    return "\n".join(lines) + "\n"


def _streamed_states(quick: bool) -> dict:
    """``standing bounds --states`` on 10^6 rows: time and peak memory, and the old way."""
    from symgait.bench import measure_command
    from symgait.standing.bounds import torque_bounds

    n = 100_000 if quick else 1_000_000
    rng = np.random.default_rng(1)
    th, td = rng.uniform(-1.0, 1.0, n), rng.uniform(-3.0, 3.0, n)
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, "states.csv")
        with open(src, "w") as fh:
            fh.write("theta,thetadot\n")
            np.savetxt(fh, np.column_stack([th, td]), delimiter=",", fmt="%.17g")
        ours, peak = measure_command(["standing", "bounds", "--states", src, "--out",
                                      os.path.join(tmp, "out.csv")])
    m = n // 10
    old = median_time(lambda: _per_row_csv(torque_bounds(th[:m], td[:m])), 1) * (n / m)
    return row(f"standing bounds --states, {n} rows (CLI: read, compute, write CSV in chunks)",
               ours, f"per-row records and str() formatting of symgait 0.1 (on {m} rows, "
               "scaled; bounds and reading excluded)", old, peak_mb=peak, rows=n,
               goal_peak_mb=500.0)
