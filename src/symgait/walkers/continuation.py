"""Families of period-one gaits: natural-parameter continuation in the slope.

A secant predictor and the Newton corrector of
:func:`~symgait.walkers.poincare.find_gait` follow the gait as ``gamma``
changes; where the spectral radius crosses 1 the crossing is refined by
bisection on ``gamma`` and classified (a multiplier through ``-1``: period
doubling; through ``+1``: fold).  Where the family stops instead (Newton
fails or a stride fails), :func:`family_end` bisects between the last slope
with a gait and the first without: a leading multiplier that tends to ``+1``
there is a fold (the stable gait meets an unstable one and both vanish);
a heel strike whose rate tends to zero is grazing (the strike becomes
tangential: past it the swing foot no longer reaches the ground where the
gait needs it to); otherwise the family ends with the stride map itself.

Examples
--------
>>> fam = continue_gait("simplest", [0.004, 0.006, 0.008])
>>> [round(r, 3) for r in fam.spectral_radius]
[0.634, 0.614, 0.597]
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from symgait.results import Result


@dataclass(frozen=True)
class Family(Result):
    """Gaits along the slope.

    Attributes
    ----------
    model : str
        The walker.
    gamma : list of float
        The slopes with a gait, in the order followed.
    fixed_points, multipliers : list of ndarray
        The gait at each slope.
    periods : list of float
        Stride times.
    stopped : str
        Why the family stopped before the last slope asked for ("" if it did not).

    Examples
    --------
    >>> fam = continue_gait("compass", [0.05, 0.06])
    >>> fam.gamma, fam.stopped
    ([0.05, 0.06], '')
    """

    model: str
    gamma: list[float] = field(default_factory=list)
    fixed_points: list[np.ndarray] = field(default_factory=list)
    multipliers: list[np.ndarray] = field(default_factory=list)
    periods: list[float] = field(default_factory=list)
    stopped: str = ""

    @property
    def spectral_radius(self) -> list[float]:
        """Largest multiplier modulus along the family."""
        return [float(np.max(np.abs(m))) for m in self.multipliers]


def continue_gait(model: str, gammas: Sequence[float], guess: Any = None,
                  params: dict[str, float] | None = None, *, progress: bool = False,
                  backend: str = "auto") -> Family:
    """Follow the period-one gait through ``gammas`` (in order).

    Parameters
    ----------
    model : str
        ``"simplest"``, ``"compass"`` or ``"fivelink"``.
    gammas : sequence of float
        Slopes, in the order to follow (up or down).
    guess : sequence of float, optional
        Newton guess at the first slope (default: the model's).
    params : dict, optional
        The other parameters.
    progress : bool
        A progress bar.
    backend : str
        See :class:`~symgait.walkers.stridemap.StrideMap`.

    Returns
    -------
    Family
        The gaits found; it stops (saying why in ``stopped``) at the first
        slope where Newton's method fails or the walker falls.

    Examples
    --------
    >>> [round(r, 3) for r in continue_gait("simplest", [0.004, 0.008]).spectral_radius]
    [0.634, 0.597]
    """
    from tqdm.auto import tqdm

    from symgait.walkers.fixedpoint import gait_at
    from symgait.walkers.stridemap import GaitFailure

    gam: list[float] = []
    fps: list[np.ndarray] = []
    mus: list[np.ndarray] = []
    periods: list[float] = []
    stopped = ""
    base = dict(params or {})
    x = None if guess is None else np.asarray(guess, dtype=float)
    for g in tqdm(list(gammas), desc=f"{model} continuation", disable=not progress):
        pred = x
        if len(gam) >= 2 and gam[-1] != gam[-2]:
            s = (g - gam[-1]) / (gam[-1] - gam[-2])
            pred = fps[-1] + s * (fps[-1] - fps[-2])
        try:
            gait = gait_at(model, {**base, "gamma": float(g)}, pred, backend=backend)
        except GaitFailure as exc:
            stopped = f"gamma = {g:.6g}: {exc.allowed}"
            break
        gam.append(float(g))
        fps.append(gait.fixed_point)
        mus.append(gait.multipliers)
        periods.append(gait.period)
        x = gait.fixed_point
    return Family(model, gam, fps, mus, periods, stopped)


#: A leading real multiplier within this distance of +1 where the family ends: a fold.
FOLD_TOL = 0.05
#: A heel strike whose rate ``dg/dt`` fell below this fraction of its value at the start
#: of the bisection where the family ends: grazing (the strike becomes tangential).
GRAZE_FRACTION = 0.5


@dataclass(frozen=True)
class FamilyEnd(Result):
    """Where a family stops: last slope with a gait, first without, and why.

    Attributes
    ----------
    gamma, gamma_fail : float
        The last slope with a gait and the first one (within ``tol``) without.
    multiplier : complex
        The leading multiplier at ``gamma``.
    kind : str
        ``"fold"``, ``"grazing"`` or ``"end of the stride map"`` (below).
    reason : str
        How the first slope without a gait failed.
    strike_rate, strike_rate_start, gamma_graze : float
        See below.
    gait : Gait
        The last gait found.

    ``kind`` is ``"fold"`` (the leading multiplier tends to ``+1``),
    ``"grazing"`` (the heel-strike function's rate ``dg/dt`` at the strike,
    for the five-link biped the swing foot's approach speed, tends to zero:
    the strike becomes tangential and, past it, the foot no longer reaches
    the ground there), or ``"end of the stride map"`` (neither; ``reason``
    says how the first slope without a gait failed).  ``strike_rate`` is
    ``dg/dt`` at the strike of the last gait, ``strike_rate_start`` at
    ``gamma_ok``; ``gamma_graze`` extrapolates the rate linearly to zero from
    the last two gaits of the bisection (``nan`` unless grazing).

    Examples
    --------
    >>> e = FamilyEnd(0.006, 0.0061, 0.8 + 0j, "grazing", "no heel strike")
    >>> e.kind, e.gamma_fail
    ('grazing', 0.0061)
    """

    gamma: float  # last slope with a gait
    gamma_fail: float  # first slope (within tol) without
    multiplier: complex  # leading multiplier at ``gamma``
    kind: str
    reason: str
    strike_rate: float = float("nan")
    strike_rate_start: float = float("nan")
    gamma_graze: float = float("nan")
    gait: Any = None  # the last gait found (at ``gamma``)


def strike_rate(model: str, gait: Any) -> float:
    """``dg/dt`` of the heel-strike function at the gait's strike (> 0: a transversal strike).

    Parameters
    ----------
    model : str
        The walker.
    gait : Gait
        A period-one gait of ``model`` (:func:`symgait.walkers.poincare.find_gait`).

    Returns
    -------
    float
        The rate at the strike (guard units per model time unit); a rate near 0
        means a grazing strike.
    """
    from symgait.walkers.stridemap import parameter_vector, stride_map

    sm = stride_map(model)
    p = parameter_vector(sm.info, gait.params)
    return float(sm.strides(gait.fixed_point[None, :], p).strike_rate[0])


def family_end(model: str, gamma_ok: float, gamma_fail: float, x_ok: Any,
               params: dict[str, float] | None = None, *, tol: float = 1e-6,
               reference_rate: float | None = None) -> FamilyEnd:
    """Bisect between a slope with a gait (fixed point ``x_ok``) and one without.

    Each bisection point is corrected by Newton from the nearest fixed point
    found so far, so the end found is that of the followed family.

    Parameters
    ----------
    model : str
        The walker.
    gamma_ok, gamma_fail : float
        A slope with a gait and one without.
    x_ok : sequence of float or None
        The gait's fixed point at ``gamma_ok`` (a Newton guess).
    params : dict, optional
        The other parameters.
    tol : float
        Width of the final bracket.
    reference_rate : float, optional
        The strike rate the end is compared with for grazing (default: the
        rate at ``gamma_ok``; pass the rate at the start of the family when
        ``gamma_ok`` is already close to the end).

    Returns
    -------
    FamilyEnd

    Examples
    --------
    >>> end = family_end("fivelink", 0.004, 0.008, None, tol=1e-4)
    >>> end.kind, round(end.gamma, 3), round(abs(end.multiplier), 2)
    ('grazing', 0.006, 0.83)

    Raises
    ------
    InputError
        If there is a gait at ``gamma_fail`` too.
    """
    from symgait.errors import InputError
    from symgait.walkers.fixedpoint import gait_at
    from symgait.walkers.stridemap import GaitFailure

    base = dict(params or {})
    gait = gait_at(model, {**base, "gamma": gamma_ok}, x_ok)
    seen = [(gamma_ok, strike_rate(model, gait))]
    rate0 = seen[0][1] if reference_rate is None else float(reference_rate)
    lo, hi, reason = gamma_ok, gamma_fail, ""
    while abs(hi - lo) > tol:
        mid = 0.5 * (lo + hi)
        try:
            g = gait_at(model, {**base, "gamma": mid}, gait.fixed_point)
        except GaitFailure as exc:
            hi, reason = mid, exc.allowed.split(" (")[0]
            continue
        lo, gait = mid, g
        seen.append((mid, strike_rate(model, g)))
    if not reason:
        try:
            gait_at(model, {**base, "gamma": hi}, gait.fixed_point)
        except GaitFailure as exc:
            reason = exc.allowed.split(" (")[0]
        else:
            raise InputError("gamma_fail", gamma_fail, "must be a slope where the followed "
                             "family has no gait (there is one)")
    lam = complex(gait.multipliers[0])
    rate = seen[-1][1]
    graze = math.nan
    if abs(lam.imag) < 1e-9 and 0 < 1 - lam.real < FOLD_TOL:
        kind = "fold"
    elif rate < GRAZE_FRACTION * rate0:
        kind = "grazing"
        (g1, r1), (g2, r2) = seen[-2], seen[-1]
        graze = g2 - r2 * (g2 - g1) / (r2 - r1) if r2 != r1 else g2
    else:
        kind = "end of the stride map"
    return FamilyEnd(lo, hi, lam, kind, reason, rate, rate0, graze, gait)


@dataclass(frozen=True)
class StabilityLoss(Result):
    """Where the gait loses stability.

    Attributes
    ----------
    gamma : float
        The slope.
    multiplier : complex
        The critical multiplier.
    kind : str
        ``"period doubling"``, ``"fold"`` or ``"Neimark-Sacker"``.

    Examples
    --------
    >>> StabilityLoss(0.015, -1 + 0j, "period doubling").kind
    'period doubling'
    """

    gamma: float
    multiplier: complex
    kind: str  # "period doubling", "fold" or "Neimark-Sacker"


def stability_boundary(model: str, gamma_lo: float, gamma_hi: float, guess: Any = None,
                       params: dict[str, float] | None = None, *, steps: int = 12,
                       tol: float = 1e-7) -> StabilityLoss:
    """The slope in ``(gamma_lo, gamma_hi)`` where the spectral radius reaches 1.

    The family is followed on a grid of ``steps`` slopes to bracket the
    crossing, which is then bisected to ``tol``.

    If the family ends inside the interval instead, the end is located by
    :func:`family_end`; a fold there is returned as the loss of stability
    (``kind="fold"``, the multiplier at the last gait found, near ``+1``).

    Parameters
    ----------
    model : str
        The walker.
    gamma_lo, gamma_hi : float
        The interval, followed from ``gamma_lo`` (stable there).
    guess : sequence of float, optional
        Newton guess at ``gamma_lo``.
    params : dict, optional
        The other parameters.
    steps : int
        Slopes of the bracketing grid.
    tol : float
        Width of the final bisection.

    Returns
    -------
    StabilityLoss

    Examples
    --------
    >>> loss = stability_boundary("simplest", 0.012, 0.0165, steps=4, tol=1e-4)
    >>> loss.kind, round(loss.gamma, 3)
    ('period doubling', 0.015)

    Raises
    ------
    InputError
        If the gait is not stable at ``gamma_lo`` and unstable at ``gamma_hi``.
    """
    from symgait.errors import InputError
    from symgait.walkers.fixedpoint import gait_at

    grid = np.linspace(gamma_lo, gamma_hi, steps)
    fam = continue_gait(model, grid, guess, params)
    rho = fam.spectral_radius
    idx = next((i for i in range(1, len(rho)) if rho[i - 1] < 1 <= rho[i]), None)
    if idx is None and fam.stopped and len(fam.gamma) >= 1 and max(rho) < 1:
        end = family_end(model, fam.gamma[-1], float(grid[len(fam.gamma)]),
                         fam.fixed_points[-1], params, tol=tol)
        if end.kind == "fold":
            return StabilityLoss(end.gamma, end.multiplier, "fold")
        stopped = (f"{fam.stopped}; the family ends at gamma = {end.gamma:.6g} with spectral "
                   f"radius {abs(end.multiplier):.4f} ({end.reason})")
    else:
        stopped = fam.stopped
    if idx is None:
        raise InputError("gamma_lo", (gamma_lo, gamma_hi),
                         "must bracket a loss of stability of the followed gait "
                         f"(spectral radius {[round(r, 4) for r in rho]}; {stopped})")
    lo, hi = fam.gamma[idx - 1], fam.gamma[idx]
    x_lo = fam.fixed_points[idx - 1]
    base = dict(params or {})
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        gait = gait_at(model, {**base, "gamma": mid}, x_lo)
        if gait.spectral_radius < 1:
            lo, x_lo = mid, gait.fixed_point
        else:
            hi = mid
    gait = gait_at(model, {**base, "gamma": 0.5 * (lo + hi)}, x_lo)
    lam = complex(gait.multipliers[0])
    if abs(lam.imag) > 1e-6:
        kind = "Neimark-Sacker"
    else:
        kind = "period doubling" if lam.real < 0 else "fold"
    return StabilityLoss(0.5 * (lo + hi), lam, kind)


def fold_partner(model: str, gait: Any, params: dict[str, float] | None = None,
                 steps: Sequence[float] = (-0.2, 0.2, -0.4, 0.4, -0.1, 0.1)) -> Any:
    """The other period-one gait near a fold, or ``None`` if none is found.

    Near a fold (saddle-node) a stable and an unstable gait coexist, separated
    along the eigenvector of the multiplier near ``+1``.  Newton's method is
    started from ``gait.fixed_point + t v`` for each ``t`` in ``steps``
    (``v`` scaled to unit max-norm) and the first fixed point different from
    ``gait``'s is returned.

    Parameters
    ----------
    model : str
        The walker.
    gait : Gait
        A gait near a fold.
    params : dict of str to float, optional
        Parameter overrides (``gait.params`` take precedence).
    steps : sequence of float, optional
        Offsets ``t`` along the eigenvector tried in order (state units).

    Returns
    -------
    Gait or None
        The first distinct fixed point found (differing by more than 1e-6 in
        max norm).
    """
    from symgait.walkers.fixedpoint import gait_at
    from symgait.walkers.stridemap import GaitFailure

    w, V = np.linalg.eig(gait.jacobian)
    v = np.real(V[:, np.argmax(np.abs(w))])
    v = v / np.abs(v).max()
    for t in steps:
        try:
            g = gait_at(model, {**(params or {}), **gait.params}, gait.fixed_point + t * v)
        except GaitFailure:
            continue
        if np.abs(g.fixed_point - gait.fixed_point).max() > 1e-6:
            return g
    return None
