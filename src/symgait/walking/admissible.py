"""Maximal output admissible sets of affine maps (Gilbert and Tan 1991), by linear programming.

For ``x_{t+1} = A x_t + c`` with outputs ``y_t = C x_t + d`` and open box
constraints ``lower < y_t < upper`` at every step, the maximal output
admissible set is ``O_inf = {x_0 : lower < y_t < upper for all t >= 0}``.
With ``O_t`` the states meeting the constraints of steps ``0..t``,
Gilbert and Tan's test is: if every constraint of step ``t + 1`` is
redundant on ``O_t`` then ``O_t = O_inf`` (the set is finitely determined).
Redundancy of ``a.x < u`` is one LP (``max a.x`` over the closure of
``O_t``, scipy's HiGHS); emptiness is a Chebyshev-ball LP.  The LPs are
solved in coordinates of the observable subspace of ``(C, A)``: ``O_inf``
is a cylinder along the unobservable one (the walking maps have one, the
converging mode of the pendulum), and there the rows ``C A^t``, nearly
parallel, pick up rounding that grows with ``t`` and lets HiGHS fail or
find points of the rounded rows far out along the cylinder.  The result is
the list of non-redundant inequalities (parallel rows merged, leading
coefficient 1) and ``steps``: the number of steps whose constraints shape
the set (``O_inf = R^steps`` in the thesis's notation), or, when the set is
empty, after how many steps it is empty.

Nothing here knows about walking: any affine map and output box work, for
instance the offset controller with both step length and width limited.

Examples
--------
>>> import numpy as np
>>> res = maximal_admissible_set(np.array([[0.5]]), np.array([0.0]), np.array([[1.0]]),
...                              np.array([0.0]), np.array([-1.0]), np.array([1.0]))
>>> res.steps, res.empty, [(q.a.tolist(), q.lower, q.upper) for q in res.inequalities]
(1, False, [([1.0], -1.0, 1.0)])
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from symgait.results import Result
from symgait.walking.params import WalkingParams


@dataclass(frozen=True)
class Inequality(Result):
    """``lower < a.x < upper`` (a side may be infinite).

    Attributes
    ----------
    a : numpy.ndarray
        Coefficients (leading one 1).
    lower, upper : float
        Open bounds (``-inf`` / ``inf`` for none).

    Examples
    --------
    >>> q = Inequality(np.array([1.0, 0.5]), 0.0, 1.0)
    >>> q.holds(np.array([[0.2, 0.2], [2.0, 0.0]])).tolist(), q.as_dict()["upper"]
    ([True, False], 1.0)
    """

    a: np.ndarray
    lower: float
    upper: float

    def as_dict(self) -> dict:
        """JSON form ``{"a": [...], "lower": l, "upper": u}`` (``None`` for an infinite side).

        Returns
        -------
        dict
            ``a``, ``lower``, ``upper``.

        Examples
        --------
        >>> Inequality(np.array([1.0]), -np.inf, 2.0).as_dict()
        {'a': [1.0], 'lower': None, 'upper': 2.0}
        """
        return {"a": [float(v) for v in self.a],
                "lower": None if math.isinf(self.lower) else float(self.lower),
                "upper": None if math.isinf(self.upper) else float(self.upper)}

    def holds(self, X: np.ndarray) -> np.ndarray:  # noqa: N803
        """Boolean per row of ``X``.

        Parameters
        ----------
        X : array_like
            States, one per row.

        Returns
        -------
        numpy.ndarray
            Whether the strict inequality holds.

        Examples
        --------
        >>> Inequality(np.array([1.0]), 0.0, 1.0).holds(np.array([[0.5]])).tolist()
        [True]
        """
        v = np.asarray(X) @ self.a
        return (v > self.lower) & (v < self.upper)


@dataclass(frozen=True)
class AdmissibleSet(Result):
    """The result of :func:`maximal_admissible_set`.

    Attributes
    ----------
    inequalities : tuple of Inequality
        Non-redundant, parallel rows merged.
    steps : int or None
        Steps whose constraints shape the set (when empty: after which it is empty);
        ``None`` if not finitely determined within ``max_steps``.
    empty : bool
        Whether no state qualifies.
    finitely_determined : bool
        Whether Gilbert and Tan's test ended the iteration.
    lp_count : int
        Linear programmes solved.
    history : tuple of int
        New non-redundant rows per step.

    Examples
    --------
    >>> s = maximal_admissible_set(np.array([[0.5]]), np.zeros(1), np.eye(1), np.zeros(1),
    ...                            np.array([-1.0]), np.array([1.0]))
    >>> s.contains(np.array([[0.5], [1.5]])).tolist()
    [True, False]
    """

    inequalities: tuple
    steps: int | None
    empty: bool
    finitely_determined: bool
    lp_count: int = 0
    history: tuple = field(default_factory=tuple)

    def contains(self, X: np.ndarray) -> np.ndarray:  # noqa: N803
        """Boolean per row of ``X`` (all strict inequalities hold).

        Parameters
        ----------
        X : array_like
            States, one per row.

        Returns
        -------
        numpy.ndarray
            Membership.

        Examples
        --------
        >>> AdmissibleSet((), 1, True, True).contains(np.zeros((2, 1))).tolist()
        [False, False]
        """
        X = np.atleast_2d(np.asarray(X, dtype=float))
        out = np.full(X.shape[0], not self.empty)
        for q in self.inequalities:
            out &= q.holds(X)
        return out


def _normalise(a: np.ndarray, lo: float, hi: float, tol: float) -> tuple[np.ndarray, float,
                                                                          float] | None:
    scale = float(np.max(np.abs(a), initial=0.0))
    if scale <= tol:
        return None
    lead = a[np.nonzero(np.abs(a) > tol * scale)[0][0]]
    a2, lo2, hi2 = a / lead, lo / lead, hi / lead
    if lead < 0:
        lo2, hi2 = hi2, lo2
    return a2, lo2, hi2


#: HiGHS attempts, in order, when an LP ends with neither an answer nor a certificate.
_LP_ATTEMPTS: tuple[tuple[str, dict], ...] = (
    ("highs", {}),
    ("highs", {"presolve": False}),
    ("highs-ds", {"presolve": False}),
    ("highs-ipm", {"presolve": False}),
)


def _linprog(cost: np.ndarray, A_ub: np.ndarray, b_ub: np.ndarray,  # noqa: N803
             bounds: list, accept: tuple[int, ...], what: str) -> Any:
    """``scipy.optimize.linprog`` over :data:`_LP_ATTEMPTS` until the status is in ``accept``.

    On a badly conditioned LP HiGHS's presolve can end in "Solve error"
    (status 4) where the LP without presolve, or another HiGHS solver,
    succeeds.  Raises ``RuntimeError`` naming ``what`` and every attempt's
    message if none does.
    """
    from scipy.optimize import linprog

    tried = []
    for method, options in _LP_ATTEMPTS:
        res = linprog(cost, A_ub=A_ub, b_ub=b_ub, bounds=bounds, method=method,
                      options=options)
        if res.status in accept:
            return res
        tried.append(f"{method}{' (no presolve)' if options else ''}: {res.message}")
    raise RuntimeError(f"LP failed ({what}: {A_ub.shape[0]} constraints, {A_ub.shape[1]} "
                       "variables) with every HiGHS method: " + "; ".join(tried))


class _Rows:
    """Half-spaces ``G x <= h`` (closure of the open set) with LP helpers.

    Rows are stored scaled to ``|g| = 1`` (the same half-spaces, better
    conditioned LPs: the rows ``C A^t`` grow or shrink geometrically with
    ``t``); ``scale`` keeps each row's original norm.  Objectives of
    :meth:`sup` are scaled the same way.
    """

    def __init__(self, dim: int, tol: float) -> None:
        self.G = np.zeros((0, dim))
        self.h = np.zeros(0)
        self.scale = np.zeros(0)
        self.tol = tol
        self.lps = 0

    def add(self, g: np.ndarray, h: float) -> None:
        s = float(np.linalg.norm(g))
        self.G = np.vstack([self.G, g / s])
        self.h = np.append(self.h, h / s)
        self.scale = np.append(self.scale, s)

    def delete(self, i: int) -> None:
        """Drop row ``i``."""
        self.G = np.delete(self.G, i, axis=0)
        self.h = np.delete(self.h, i)
        self.scale = np.delete(self.scale, i)

    def sup(self, a: np.ndarray, skip: int | None = None) -> float:
        """sup a.x over {G x <= h} (inf if unbounded); ``skip`` omits one row."""
        G, h = self.G, self.h
        if skip is not None:
            G, h = np.delete(G, skip, axis=0), np.delete(h, skip)
        self.lps += 1
        s = float(np.linalg.norm(a))
        if G.shape[0] == 0 or s == 0.0:
            return math.inf if s > 0.0 else 0.0
        res = _linprog(-a / s, G, h, [(None, None)] * len(a), (0, 3), "sup of a.x")
        if res.status == 3:
            return math.inf
        return float(-res.fun) * s

    def interior_radius(self) -> float:
        """Largest r <= 1 such that a ball of radius r fits (0 means empty or flat)."""
        if self.G.shape[0] == 0:
            return 1.0
        norms = np.linalg.norm(self.G, axis=1)
        dim = self.G.shape[1]
        A_ub = np.hstack([self.G, norms[:, None]])
        cost = np.zeros(dim + 1)
        cost[-1] = -1.0
        self.lps += 1
        res = _linprog(cost, A_ub, self.h, [(None, None)] * dim + [(None, 1.0)], (0, 2),
                       "Chebyshev ball")
        if res.status == 2:
            return 0.0
        return float(res.x[-1])


def _observable_basis(A: np.ndarray, C: np.ndarray, tol: float) -> np.ndarray:  # noqa: N803
    """Orthonormal basis (columns) of the observable subspace of ``(C, A)``.

    The row space of ``[C; C A; ...; C A^{n-1}]``: right singular vectors
    whose singular value exceeds ``tol`` times the largest.
    """
    n = A.shape[0]
    blocks, M = [], C
    for _ in range(n):
        blocks.append(M)
        M = M @ A
    _, sv, vt = np.linalg.svd(np.vstack(blocks))
    if sv.size == 0 or sv[0] == 0.0:
        return np.zeros((n, 0))
    return vt[: int(np.sum(sv > tol * sv[0]))].T


def maximal_admissible_set(A: np.ndarray, c: np.ndarray, C: np.ndarray, d: np.ndarray,  # noqa: N803
                           lower: np.ndarray, upper: np.ndarray, *, G: np.ndarray | None = None,
                           H: np.ndarray | None = None, delta: np.ndarray | None = None,
                           max_steps: int = 200, tol: float = 1e-9) -> AdmissibleSet:
    """Maximal output admissible set of ``x+ = A x + c`` under ``lower < C x + d < upper``.

    With a bounded disturbance ``w_t`` (``|w_t| <= delta`` componentwise) entering as
    ``x+ = A x + c + G w`` and ``y = C x + d + H w``, the *robust* set: the states from
    which the constraints hold at every step for every admissible disturbance sequence.
    The constraint of step ``t`` is then tightened by its worst case over the box,
    ``|H| delta + sum_{i<t} |C A^i G| delta`` (a linear form in the disturbances is extreme
    at a vertex), and Gilbert and Tan's test applies unchanged (Kolmanovsky and Gilbert
    1998).

    Parameters
    ----------
    A, c : array
        The affine map (``(n, n)`` and ``(n,)``).
    C, d : array
        Outputs ``y = C x + d`` (``(p, n)`` and ``(p,)``).
    lower, upper : array
        Open bounds on each output (``-inf``/``inf`` allowed).
    G, H, delta : array, optional
        Disturbance input to the state (``(n, q)``) and to the outputs (``(p, q)``), and
        its bound (``(q,)``, >= 0).  Default: no disturbance.
    max_steps : int
        Give up (``finitely_determined = False``) after this many steps.
    tol : float
        LP tolerance, relative to the size of the bounds; also the relative
        rank tolerance of the observability matrix.

    Returns
    -------
    AdmissibleSet
        Non-redundant inequalities on the initial state, ``steps``,
        ``empty`` and ``finitely_determined``.

    Examples
    --------
    >>> s = maximal_admissible_set(np.array([[0.5]]), np.zeros(1), np.eye(1), np.zeros(1),
    ...                            np.array([-1.0]), np.array([1.0]), G=np.ones((1, 1)),
    ...                            H=np.ones((1, 1)), delta=np.array([0.1]))
    >>> s.steps, round(s.inequalities[0].upper, 6)
    (1, 0.9)
    """
    A, C = np.atleast_2d(np.asarray(A, dtype=float)), np.atleast_2d(np.asarray(C, dtype=float))
    c, d = np.atleast_1d(np.asarray(c, dtype=float)), np.atleast_1d(np.asarray(d, dtype=float))
    lo, hi = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
    n = A.shape[0]
    if delta is None:
        G, H, delta = np.zeros((n, 0)), np.zeros((C.shape[0], 0)), np.zeros(0)
    G, H, delta = np.atleast_2d(G), np.atleast_2d(H), np.asarray(delta, dtype=float)
    fin = np.concatenate([np.abs(lo[np.isfinite(lo)]), np.abs(hi[np.isfinite(hi)]), [1.0]])
    atol = tol * float(np.max(fin))
    V = _observable_basis(A, C, tol)  # x = V y + (unobservable part, seen by no output)
    A_obs = V.T @ A @ V
    G_obs = V.T @ G
    rows = _Rows(V.shape[1], atol)
    M = C @ V  # C A^t on the observable coordinates y
    q = np.zeros(n)  # sum_{i<t} A^i c
    sigma = np.abs(H) @ delta  # worst case of the disturbances on the outputs of step t
    history: list[int] = []
    for t in range(max_steps + 1):
        new = _step_rows(M, lo - (C @ q + d) + sigma, hi - (C @ q + d) - sigma, atol)
        if new is None:  # a constant output outside the box, or no room left
            return AdmissibleSet((), t + 1, True, True, rows.lps, tuple(history))
        kept = new if t == 0 else [(g, h) for g, h in new if rows.sup(g) > h + atol]
        history.append(len(kept))
        if t > 0 and not kept:
            ineq = _prune(rows, atol, V)
            return AdmissibleSet(tuple(ineq), t, False, True, rows.lps, tuple(history))
        for g, h in kept:
            rows.add(g, h)
        if rows.interior_radius() <= atol:
            return AdmissibleSet((), t + 1, True, True, rows.lps, tuple(history))
        sigma = sigma + np.abs(M @ G_obs) @ delta
        M = M @ A_obs
        q = A @ q + c
    return AdmissibleSet(tuple(_prune(rows, atol, V)), None, False, False, rows.lps,
                         tuple(history))


def _step_rows(M: np.ndarray, lo: np.ndarray, hi: np.ndarray,  # noqa: N803
               atol: float) -> list[tuple[np.ndarray, float]] | None:
    """Half-spaces ``g.y <= h`` of one step's constraints ``lo < M y < hi``.

    ``None`` when some constraint cannot hold: a row that no state moves (``|M_j|`` below
    ``atol``) with 0 outside ``(lo_j, hi_j)``, or an empty interval ``lo_j >= hi_j``.
    """
    out = []
    for a, lj, uj in zip(M, lo, hi, strict=True):
        if float(np.max(np.abs(a), initial=0.0)) <= atol or not lj < uj:
            if not (lj < 0.0 < uj):
                return None
            continue
        if np.isfinite(uj):
            out.append((a, uj))
        if np.isfinite(lj):
            out.append((-a, -lj))
    return out


def _prune(rows: _Rows, atol: float, V: np.ndarray) -> list[Inequality]:  # noqa: N803
    """Drop redundant half-spaces, then merge parallel ones into two-sided inequalities.

    ``V`` maps the rows back from observable coordinates (``a = g V^T``).
    """
    i = 0
    while i < rows.G.shape[0]:  # rows have |g| = 1: atol (output units) becomes atol / scale
        if rows.G.shape[0] > 1 and (rows.sup(rows.G[i], skip=i)
                                    <= rows.h[i] + atol / rows.scale[i]):
            rows.delete(i)
        else:
            i += 1
    merged: list[list] = []
    for g, h in zip(rows.G @ V.T, rows.h, strict=True):
        nrm = _normalise(g, -math.inf, h, 1e-12)
        assert nrm is not None
        a, lo_, hi_ = nrm
        for m in merged:
            if np.allclose(m[0], a, rtol=1e-9, atol=1e-12):
                m[1], m[2] = max(m[1], lo_), min(m[2], hi_)
                break
        else:
            merged.append([a, lo_, hi_])
    return [Inequality(np.asarray(a), float(lo_), float(hi_)) for a, lo_, hi_ in merged]


# --------------------------------------------------------------------------- walking wrappers
#: The offset input of each controller's lateral and sagittal foot placement.
PLACEMENT_INPUTS = {"lateral": ("b_z", "W_step"), "sagittal": ("b_x", "L_step")}


def placement_disturbance(m: Any, delta: float = 0.0, delta_x: float = 0.0
                          ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(G, H, bound)`` of bounded foot-placement errors for a step map ``m``.

    An error ``d`` in where the foot lands enters exactly as the placement offset does
    (``u_z = ... + b_z + d``), so its input columns are the offset's columns ``B``, ``D``
    of :class:`~symgait.walking.maps.AffineMap`.

    Parameters
    ----------
    m : AffineMap
        The step map (from :func:`symgait.walking.maps.step_map`).
    delta : float, optional
        Bound on the lateral placement error [m] (default 0: none).
    delta_x : float, optional
        Bound on the sagittal placement error [m] (default 0: none).

    Returns
    -------
    G, H : numpy.ndarray
        Shapes ``(dim, k)`` and ``(outputs, k)``: how the ``k`` bounded errors
        enter the state and the outputs (``k`` = number of positive bounds on
        an axis the map has).
    bound : numpy.ndarray
        Shape ``(k,)``: the bounds, ``|d_i| <= bound_i``.

    Examples
    --------
    >>> from symgait.walking.maps import step_map
    >>> from symgait.walking.params import WalkingParams
    >>> G, H, bound = placement_disturbance(step_map("offset_z", WalkingParams()), delta=0.004)
    >>> G.shape, H.shape, bound.tolist()
    ((2, 1), (1, 1), [0.004])
    """
    cols, bound = [], []
    for axis, value in (("lateral", delta), ("sagittal", delta_x)):
        names = [n for n in PLACEMENT_INPUTS[axis] if n in m.input_names]
        if value > 0 and names:
            cols.append(m.input_names.index(names[0]))
            bound.append(value)
    return m.B[:, cols], m.D[:, cols], np.array(bound, dtype=float)


def step_admissible(controller: str, p: WalkingParams, *, l_max: float | None = None,
                    delta: float = 0.0, delta_x: float = 0.0,
                    max_steps: int = 200) -> AdmissibleSet:
    """The admissible set of a walking step map with 0 < width < w_max.

    Parameters
    ----------
    controller : str
        One of :data:`symgait.walking.maps.CONTROLLERS`.
    p : WalkingParams
        The parameters.
    l_max : float, optional
        Also limit the step length, 0 < length < l_max (controllers with a sagittal state).
    delta, delta_x : float
        Bounds on the lateral (sagittal) foot-placement error of every step: the robust set.
    max_steps : int
        Give up after this many steps.

    Returns
    -------
    AdmissibleSet
        The (robust) maximal output admissible set.

    Examples
    --------
    >>> from symgait.walking.params import WalkingParams
    >>> s = step_admissible("offset_z", WalkingParams(), delta=0.004)
    >>> s.steps, [round(q.lower, 6) for q in s.inequalities]
    (1, [-0.000319])
    """
    from symgait.walking.maps import step_map

    m = step_map(controller, p)
    lo = np.full(len(m.output_names), -math.inf)
    hi = np.full(len(m.output_names), math.inf)
    iw = m.output_names.index("width")
    lo[iw], hi[iw] = 0.0, p.w_max
    if l_max is not None:
        il = m.output_names.index("length")
        lo[il], hi[il] = 0.0, l_max
    G, H, bound = placement_disturbance(m, delta, delta_x)
    return maximal_admissible_set(m.A, m.c, m.C, m.d, lo, hi, G=G, H=H, delta=bound,
                                  max_steps=max_steps)


def offset_admissible(p: WalkingParams) -> AdmissibleSet:
    """Gilbert-Tan basin of the lateral offset controller, state (z, zdot).

    Parameters
    ----------
    p : WalkingParams
        The parameters.

    Returns
    -------
    AdmissibleSet
        ``step_admissible("offset_z", p)``: the strip on ``z + zdot/omega``.

    Examples
    --------
    >>> from symgait.walking.params import WalkingParams
    >>> s = offset_admissible(WalkingParams())
    >>> s.steps, s.empty, len(s.inequalities)
    (1, False, 1)
    """
    return step_admissible("offset_z", p)


def positional_admissible(p: WalkingParams) -> AdmissibleSet:
    """Gilbert-Tan basin of the positional controller, state (z, zdot, z_c).

    Parameters
    ----------
    p : WalkingParams
        The parameters (the gain ``k`` matters).

    Returns
    -------
    AdmissibleSet
        ``step_admissible("positional", p)``.

    Examples
    --------
    >>> from symgait.walking.params import WalkingParams
    >>> s = positional_admissible(WalkingParams(k=0.101))
    >>> s.steps, s.empty, len(s.inequalities)
    (2, False, 2)
    """
    return step_admissible("positional", p)
