"""Check of the walkers' basins of attraction against an independent SciPy referee.

The referee (:func:`symgait.walkers.referees.basin_referee`) applies the same
definition stride by stride with SciPy's DOP853 and event location on the
hand-typed equations of motion.  A point where the two disagree is excused
only if it lies within ``boundary`` (1e-6) of a basin boundary: a point at
distance ``<= boundary`` has the referee's label by our classifier (probes
along both axes at that distance, then bisection toward the nearest sampled
point with the referee's label).  :func:`basin_agreement` runs the comparison
on any states (the check's are random: uniform over the default span, and
near the basin, where its boundaries are).

Examples
--------
>>> import numpy as np
>>> a = basin_agreement("simplest", np.array([[0.2003, -0.1998], [0.5, -0.1]]))
>>> a["n"], a["disagree"], a["unexcused"]
(2, 0, 0)
"""

from __future__ import annotations

from typing import Any

import numpy as np

from symgait.verify.checks import CheckResult, check

MODEL = "walkers"


def _labels(model: str, params: dict, columns: tuple[str, ...], points: np.ndarray,
            strides: int, tol: float) -> np.ndarray:
    from symgait.walkers.basins import basin

    return basin(model, params, points=points, columns=columns, strides=strides,
                 tol=tol).outcome.astype(int)


def _excused(model: str, params: dict, columns: tuple[str, ...], x: np.ndarray, want: int,
             others: np.ndarray, strides: int, tol: float, boundary: float) -> bool:
    """Does a point within ``boundary`` of ``x`` have the label ``want`` (by our classifier)?"""
    k = len(x)
    probes = np.array([x + s * boundary * e for e in np.eye(k) for s in (1.0, -1.0)])
    if np.any(_labels(model, params, columns, probes, strides, tol) == want):
        return True
    if not len(others):
        return False
    far = others[np.argmin(np.linalg.norm(others - x, axis=1))]
    a, b = x, far  # label(a) != want == label(b): bisect toward the boundary
    for _ in range(60):
        if np.linalg.norm(b - x) <= boundary:
            return True
        if np.linalg.norm(b - a) <= boundary / 4:
            return False
        mid = 0.5 * (a + b)
        if _labels(model, params, columns, mid[None, :], strides, tol)[0] == want:
            b = mid
        else:
            a = mid
    return False


def basin_agreement(model: str, points: Any, *, columns: tuple[str, ...] | None = None,
                    params: dict | None = None, strides: int = 100, tol: float = 1e-6,
                    boundary: float = 1e-6, ode_tol: float = 1e-12) -> dict[str, Any]:
    """Our basin against the SciPy referee at ``points``, with boundary excuses.

    Parameters
    ----------
    model : str
        The walker (a key of :data:`symgait.walkers.basins.SECTION`).
    points : array_like
        Section points, shape ``(n, len(columns))``.
    columns : tuple of str, optional
        Their state names (default the model's section).
    params : dict, optional
        Parameter overrides.
    strides : int, optional
        Largest number of strides (default 100).
    tol : float, optional
        Convergence distance to the fixed point (default 1e-6).
    boundary : float, optional
        A disagreement is excused when a point with the referee's outcome lies
        within this distance (bisection; default 1e-6).
    ode_tol : float, optional
        Tolerance of the referee's integrator (default 1e-12).

    Returns
    -------
    dict
        ``n``, ``disagree`` (points whose outcome differs), ``unexcused`` (of
        those, not within ``boundary`` of a boundary), ``recoverable`` (by us),
        ``referee_recoverable``, ``same_strides`` (share of agreeing converged
        points with the same stride count), ``outcomes`` (our counts per
        outcome) and ``unexcused_points`` (the first five).
    """
    from symgait.walkers.basins import OUTCOMES, SECTION, basin
    from symgait.walkers.referees import basin_referee

    cols = SECTION[model] if columns is None else tuple(columns)
    r = basin(model, params, points=points, columns=cols, strides=strides, tol=tol)
    ref, ref_count = basin_referee(model, r.params, r.states, r.fixed_point, strides, tol,
                                   ode_tol)
    ours = r.outcome.astype(int)
    bad = np.flatnonzero(ours != ref)
    unexcused = []
    for i in bad:
        want = int(ref[i])
        others = r.points[ours == want]
        if not _excused(model, r.params, cols, r.points[i], want, others, strides, tol,
                        boundary):
            unexcused.append(int(i))
    both = (ours == 0) & (ref == 0)
    return {"n": len(ours), "disagree": len(bad), "unexcused": len(unexcused),
            "recoverable": int(r.recoverable.sum()), "referee_recoverable": int(np.sum(ref == 0)),
            "same_strides": float(np.mean(r.strides[both] == ref_count[both])) if both.any()
            else 1.0,
            "outcomes": {name: int(np.sum(ours == k)) for k, name in enumerate(OUTCOMES)},
            "unexcused_points": [r.points[i].tolist() for i in unexcused[:5]]}


def random_states(model: str, n: int, seed: int, near: float = 0.5,
                  params: dict | None = None) -> np.ndarray:
    """``n`` random section points: a share ``near`` near the basin (uniform within three
    cells of the recoverable cells of a 100 x 100 grid, where its boundaries are), the rest
    uniform over the default span.

    Parameters
    ----------
    model : str
        The walker (a key of :data:`symgait.walkers.basins.SPAN`).
    n : int
        Number of points.
    seed : int
        Seed of the generator.
    near : float, optional
        Share of points near the basin, in [0, 1] (default 0.5).
    params : dict, optional
        Parameter overrides for the 100 x 100 basin.

    Returns
    -------
    numpy.ndarray
        Shape ``(n, 2)``: the uniform points first, then the near ones.
    """
    from symgait.walkers.basins import SPAN, basin

    rng = np.random.default_rng(seed)
    lo1, hi1, lo2, hi2 = SPAN[model]
    m = n - int(round(near * n))
    uni = np.column_stack([rng.uniform(lo1, hi1, m), rng.uniform(lo2, hi2, m)])
    g = basin(model, params, grid=100, strides=100)
    cells = g.points[g.recoverable] if g.recoverable.any() else g.points
    d = np.array([(hi1 - lo1) / 99, (hi2 - lo2) / 99])
    close = cells[rng.integers(len(cells), size=n - m)] + rng.uniform(-3, 3, (n - m, 2)) * d
    return np.vstack([uni, close])


def _agreement_result(model: str, n: int, near: float, seed: int) -> CheckResult:
    a = basin_agreement(model, random_states(model, n, seed, near), ode_tol=1e-11)
    return CheckResult(
        f"walkers.{model}.basin_scipy_{n}", MODEL,
        f"{model}: basin outcome of {a['n']} random states ({100 * near:.0f} % near the basin; "
        f"{a['recoverable']} recoverable by us, {a['referee_recoverable']} by the referee) vs "
        "SciPy DOP853 + event location on hand-typed equations: disagreements not within "
        f"1e-6 of a boundary ({a['disagree']} disagree; same stride counts on "
        f"{100 * a['same_strides']:.1f} % of the converged)", a["outcomes"],
        a["referee_recoverable"], a["unexcused"], 0)


@check(MODEL)
def basin_vs_scipy() -> CheckResult:
    """The simplest walker's basin at 2000 random states (15 % near the basin) against the
    SciPy referee: every disagreement within 1e-6 of a basin boundary."""
    return _agreement_result("simplest", 2000, 0.15, seed=11)


@check(MODEL, heavy=True)
def basin_vs_scipy_full() -> list[CheckResult]:
    """The basins of the simplest walker (5000 random states) and the compass gait (1000),
    half near the basin, against the SciPy referee (``--full``: minutes)."""
    return [_agreement_result("simplest", 5000, 0.5, seed=12),
            _agreement_result("compass", 1000, 0.5, seed=13)]
