"""Referee A: brute-force viability on state grids against the closed-form basin.

A grid of initial states is pushed through the numeric step map
(:mod:`symgait.walking.maps`) for ``steps`` steps; a state is viable when
0 < width < w_max at every step.  The closed-form predicate
(:func:`symgait.walking.basins.recoverable`) is evaluated on the same grid.
Disagreements are counted; a disagreement is *explained* when some width of
the simulated trajectory lies within ``margin`` of a bound (the grid point
is on a boundary to rounding), otherwise it is a real mismatch.

Slices: for the offset controller the (z, zdot) plane (Fig 3.5); for the
positional controller the plane (z_c, s = z + zdot/omega) at z = 0
(Fig 3.6, zdot = omega s).

Examples
--------
>>> from symgait.walking.viability import compare_grid
>>> from symgait.walking.params import WalkingParams
>>> r = compare_grid("offset", WalkingParams(), n=100)
>>> r["points"], r["unexplained"]
(10000, 0)
"""

from __future__ import annotations

from typing import Any

import numpy as np

from symgait.walking.params import WalkingParams


def grid_axes(controller: str, p: WalkingParams, n: int) -> tuple[np.ndarray, np.ndarray,
                                                                   tuple[str, str]]:
    """The two axes of the slice (``n`` points each) and their names.

    Parameters
    ----------
    controller : {"offset", "positional"}
        ``"offset"``: the (z, zdot) plane; otherwise the (z_c, s = z + zdot/omega)
        slice at z = 0 around the closed-form basin.
    p : WalkingParams
        The parameters.
    n : int
        Points per axis.

    Returns
    -------
    axis0, axis1 : numpy.ndarray
        Shape ``(n,)`` each.
    names : tuple of str
        ``("z", "zdot")`` or ``("z_c", "s")``.

    Examples
    --------
    >>> from symgait.walking.params import WalkingParams
    >>> a0, a1, names = grid_axes("offset", WalkingParams(), 5)
    >>> a0.shape, a1.shape, names
    ((5,), (5,), ('z', 'zdot'))
    """
    from symgait.walking.basins import basin

    if controller == "offset":
        half = 0.4 + p.w_max / p.E
        return (np.linspace(-half, half, n), p.omega * np.linspace(-1.1 * half, 1.1 * half, n),
                ("z", "zdot"))
    b = basin("positional", p)
    if b["inequalities"]:
        (r0, r1) = b["inequalities"]
        f0, f1 = -r0["a"][2], -r1["a"][2]
        # vertices of the parallelogram lower_i < s - f_i z_c < upper_i
        zcs, ss = [], []
        for l0 in (r0["lower"], r0["upper"]):
            for l1 in (r1["lower"], r1["upper"]):
                zc = (l0 - l1) / (f1 - f0)
                zcs.append(zc)
                ss.append(l0 + f0 * zc)
        zlo, zhi, slo, shi = min(zcs), max(zcs), min(ss), max(ss)
    else:
        zlo, zhi, slo, shi = -1.0, 1.0, -0.1, 0.2
    pz, ps = 0.25 * (zhi - zlo), 0.25 * (shi - slo)
    return (np.linspace(zlo - pz, zhi + pz, n), np.linspace(slo - ps, shi + ps, n),
            ("z_c", "s"))


def grid_states(controller: str, p: WalkingParams, n: int) -> tuple[np.ndarray, dict]:
    """Initial states on the slice, shape (n*n, dim), and the axes.

    Parameters
    ----------
    controller : {"offset", "positional"}
        See :func:`grid_axes`.
    p : WalkingParams
        The parameters.
    n : int
        Points per axis.

    Returns
    -------
    X : numpy.ndarray
        Shape ``(n * n, 2)`` = (z, zdot) or ``(n * n, 3)`` = (z, zdot, z_c).
    axes : dict
        ``x``, ``y`` (the axes) and ``names``.

    Examples
    --------
    >>> from symgait.walking.params import WalkingParams
    >>> X, axes = grid_states("offset", WalkingParams(), 5)
    >>> X.shape, axes["names"]
    ((25, 2), ('z', 'zdot'))
    """
    a0, a1, names = grid_axes(controller, p, n)
    g0, g1 = np.meshgrid(a0, a1, indexing="xy")
    if controller == "offset":
        X = np.column_stack([g0.ravel(), g1.ravel()])
    else:
        zc, s = g0.ravel(), g1.ravel()
        X = np.column_stack([np.zeros_like(s), p.omega * s, zc])
    return X, {"x": a0, "y": a1, "names": names}


def compare_grid(controller: str, p: WalkingParams, *, n: int = 1000, steps: int = 50,
                 margin: float = 1e-9) -> dict[str, Any]:
    """Brute-force viability versus the closed-form basin on an ``n`` x ``n`` grid.

    Parameters
    ----------
    controller : {"offset", "positional"}
        The controller (see :func:`grid_axes` for the slice).
    p : WalkingParams
        The parameters.
    n : int, optional
        Points per axis (default 1000: a million simulations).
    steps : int, optional
        Steps each walk is simulated (default 50).
    margin : float, optional
        A mismatch counts as explained when some width came within
        ``margin * max(1, w_max)`` of a bound (default 1e-9).

    Returns
    -------
    dict
        ``points``, ``steps``, ``viable`` (by simulation), ``closed_form``,
        ``mismatches``, ``unexplained`` (ints), ``numeric`` and ``closed``
        (bool ``(n, n)`` grids) and ``axes``.
    """
    from symgait.walking.basins import recoverable
    from symgait.walking.maps import step_map, viable_mask

    X, axes = grid_states(controller, p, n)
    m = step_map("offset_z" if controller == "offset" else "positional", p)
    lo, hi = np.array([0.0]), np.array([p.w_max])
    numeric = viable_mask(m, X, lo, hi, steps)
    closed = recoverable(controller, p, X)
    bad = np.nonzero(numeric != closed)[0]
    explained = 0
    if bad.size:
        xs = X[bad]
        dist = np.full(bad.size, np.inf)
        for _ in range(steps):
            w = m.outputs(xs)[:, 0]
            dist = np.minimum(dist, np.minimum(np.abs(w), np.abs(w - p.w_max)))
            xs = m.step(xs)
        explained = int(np.sum(dist <= margin * max(1.0, p.w_max)))
    return {"points": int(X.shape[0]), "steps": steps, "viable": int(numeric.sum()),
            "closed_form": int(closed.sum()), "mismatches": int(bad.size),
            "unexplained": int(bad.size - explained), "numeric": numeric.reshape(n, n),
            "closed": closed.reshape(n, n), "axes": axes}
