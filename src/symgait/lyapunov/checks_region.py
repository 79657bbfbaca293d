"""Registered checks of the stability region (Figs 4.3, 4.6) and the runs S_1, D_3 (Figs 4.4, 4.5).

The referee is :mod:`symgait.lyapunov.referees_closedloop`: SciPy's ``solve_ivp``
(DOP853) on the Newton-Euler constraint lines of the standing package, with its own
event location and Mueller transition matrices; it shares only the model with our
compiled RK4 loop.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from symgait.verify.checks import CheckResult, check

MODEL = "lyapunov"
#: Random initial states of the referee comparison (quick mode), and their seed.
N_REFEREE_CELLS = 36
REFEREE_SEED = 20070


def referee_states(n: int = N_REFEREE_CELLS, seed: int = REFEREE_SEED) -> np.ndarray:
    """Half the states at random nodes of the thesis's grid, half uniform in Gamma.

    Parameters
    ----------
    n : int
        Number of states.
    seed : int
        Random seed.

    Returns
    -------
    ndarray
        ``(n, 2)`` states ``(theta, thetadot)`` [rad, rad/s].

    Examples
    --------
    >>> referee_states(4).shape
    (4, 2)
    """
    from symgait.lyapunov.region import GAMMA, grid

    rng = np.random.default_rng(seed)
    cells = grid()
    nodes = [cells[i] for i in rng.choice(len(cells), n // 2, replace=False)]
    free = np.column_stack([rng.uniform(GAMMA[0], GAMMA[1], n - n // 2),
                            rng.uniform(GAMMA[2], GAMMA[3], n - n // 2)])
    return np.vstack([[[c["theta"], c["thetadot"]] for c in nodes], free])


def compare_with_referee(states: np.ndarray) -> dict:
    """Our :func:`~symgait.lyapunov.region.classify_cell` and the SciPy referee at each state.

    Parameters
    ----------
    states : ndarray
        ``(n, 2)`` initial states.

    Returns
    -------
    dict
        ``ours``, ``referee`` (lists of cell dicts), ``disagreements`` (indices),
        ``dt_end`` (largest end-time difference of terminated runs [s]),
        ``dlambda`` (largest relative exponent difference of converging runs).

    Examples
    --------
    >>> c = compare_with_referee(np.array([[0.05, -0.3]]))
    >>> c["disagreements"], c["referee"][0]["outcome"]
    ([], 'converges')
    """
    from symgait.lyapunov.referees_closedloop import classify_referee
    from symgait.lyapunov.region import classify_cell

    ours = [classify_cell(float(a), float(b)) for a, b in states]
    ref = [classify_referee(float(a), float(b)) for a, b in states]
    bad = [i for i, (o, r) in enumerate(zip(ours, ref, strict=True))
           if o["outcome"] != r["outcome"]]
    ends = [abs(o["t_end"] - r["t_end"]) for o, r in zip(ours, ref, strict=True)
            if o["outcome"] == r["outcome"] in ("falls", "leaves")]
    lam = [float(np.max(np.abs(np.subtract(o["exponents"], r["exponents"]))
                        / np.abs(r["exponents"])))
           for o, r in zip(ours, ref, strict=True) if o["outcome"] == r["outcome"] == "converges"]
    return {"ours": ours, "referee": ref, "disagreements": bad,
            "dt_end": max(ends, default=0.0), "dlambda": max(lam, default=0.0)}


@check(MODEL)
def region_vs_scipy_referee():
    """Figs 4.3/4.6: outcome of random cells of Gamma, ours vs the SciPy closed-loop referee."""
    return _region_results(referee_states())


@check(MODEL, heavy=True)
def region_vs_scipy_referee_full():
    """As :func:`region_vs_scipy_referee` on 240 other random states (full mode)."""
    return _region_results(referee_states(240, REFEREE_SEED + 1), tag="full")


def _region_results(states: np.ndarray, tag: str = "") -> list[CheckResult]:
    from collections import Counter

    c = compare_with_referee(states)
    counts = Counter(r["outcome"] for r in c["referee"])
    summary = ", ".join(f"{k} {v}" for k, v in sorted(counts.items()))
    shown = "; ".join(f"({math.degrees(states[i, 0]):.2f} deg, {states[i, 1]:.3f}): ours "
                      f"{c['ours'][i]['outcome']}, referee {c['referee'][i]['outcome']}"
                      for i in c["disagreements"][:5])
    base = f"{MODEL}.region.referee" + (f".{tag}" if tag else "")
    return [
        CheckResult(f"{base}.outcome", MODEL, f"{len(states)} random states of Gamma "
                    "(half of them grid nodes): cells whose outcome differs "
                    f"(referee: {summary}){': ' + shown if shown else ''}",
                    f"{len(states) - len(c['disagreements'])} agree", summary,
                    float(len(c["disagreements"])), 0.0),
        CheckResult(f"{base}.t_end", MODEL, "largest difference of the fall/leave time [s] "
                    "(event location: ours bisection on RK4, referee DOP853 events)",
                    "ours", "referee", c["dt_end"], 1e-6),
        CheckResult(f"{base}.exponents", MODEL, "converging cells: largest relative difference "
                    "of the finite-time exponents over 10 s", "ours", "referee",
                    c["dlambda"], 1e-6),
    ]


@functools.lru_cache(maxsize=1)
def named_runs() -> dict:
    """S_1 and D_3 of section 4.6: ours (criteria of the run) and the referee's outcome.

    Returns
    -------
    dict
        ``{"S1": {...}, "D3": {...}}`` with ``criteria`` (:class:`SupportCriteria`),
        ``referee`` (its classification), ``printed`` (the text's numbers),
        ``cr1``/``cr2`` (critical velocities at ``theta0`` [rad/s]) and ``controllable``.

    Examples
    --------
    >>> named_runs()["D3"]["controllable"]
    False
    """
    from symgait.lyapunov.balance_criteria import support_criteria
    from symgait.lyapunov.printed import FIG_4_4, FIG_4_5
    from symgait.lyapunov.referees_closedloop import classify_referee
    from symgait.standing.bounds import torque_bounds

    out = {}
    for name, pr in (("S1", FIG_4_4), ("D3", FIG_4_5)):
        th, td = math.radians(pr["theta0_deg"]), pr["thetadot0"]
        b = torque_bounds([th], [td])
        out[name] = {"criteria": support_criteria(th, td), "referee": classify_referee(th, td),
                     "printed": pr, "cr1": float(b["thetadot_cr1"][0]),
                     "cr2": float(b["thetadot_cr2"][0]),
                     "controllable": bool(b["controllable"][0])}
    return out


@check(MODEL)
def named_runs_vs_referee():
    """Figs 4.4/4.5: the runs of S_1 and D_3, ours vs the SciPy referee, and D_3 at t = 0."""
    runs = named_runs()
    out = []
    for name, r in runs.items():
        c, ref = r["criteria"], r["referee"]
        out.append(CheckResult(
            f"{MODEL}.fig4_{4 if name == 'S1' else 5}.{name}.outcome", MODEL,
            f"{name} from ({math.degrees(c.theta0):.0f} deg, {c.thetadot0} rad/s): outcome and "
            "end time [s], ours vs the referee (error: end-time difference, 1 if outcomes differ)",
            f"{c.outcome} at {c.t_end:.4f}", f"{ref['outcome']} at {ref['t_end']:.4f}",
            1.0 if c.outcome != ref["outcome"] else abs(c.t_end - ref["t_end"]), 2e-3))
    d3 = runs["D3"]
    out.append(CheckResult(
        f"{MODEL}.fig4_5.D3.infeasible_at_t0", MODEL,
        "D_3: |thetadot0| beyond the friction critical velocity (closed form, standing) and the "
        "referee's Newton-Euler fall test at t = 0 agree (error 1 if not)",
        f"|thetadot0| = {abs(d3['printed']['thetadot0'])} > cr1 = {d3['cr1']:.4f}: "
        f"{abs(d3['printed']['thetadot0']) > d3['cr1']}",
        f"referee {d3['referee']['outcome']} at t = {d3['referee']['t_end']:g}",
        float((abs(d3["printed"]["thetadot0"]) > d3["cr1"])
              != (d3["referee"]["outcome"] == "falls" and d3["referee"]["t_end"] == 0.0)), 0.0))
    return out
