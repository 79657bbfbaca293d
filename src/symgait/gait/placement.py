"""Extrapolated centre of mass, margin of stability, and Hof's foot-placement controllers.

**XCoM** (Hof, Gazendam and Sinke 2005): ``xi = x + v / omega0`` with
``omega0 = sqrt(g / l)``, ``l`` the pendulum (leg) length.  At a heel strike
the CoM position and velocity are those of the cubic least-squares fit to the
samples of the preceding ``window`` (default 15% of the median step), evaluated
at the strike: one-sided, because the CoM acceleration jumps there (the centre
of pressure moves to the new foot) and a centred smoothing differentiator would
carry that jump into the velocity (about 5 mm of XCoM, as large as ``b_z``, for
seed 002's walker); the controller of (2.19) acts on the state just before the
strike anyway.

**Margin of stability** at heel strike ``n``, laterally: ``MoS_n = s_n (U_n - xi_n)``
with ``U_n`` the lateral position of the new foot and ``s_n = sign(U_n - z_n)``
the side it is placed on (relative to the CoM), so a foot placed outside the
XCoM gives a positive margin; sagittally ``d (U_x - xi_x)`` with ``d`` the walking
direction (negative: the XCoM is ahead of the new foot).

**Controllers** of seed 002 (Corvino 2024), in inertial coordinates:

* constant offset (2.16b): ``MoS_n = b_z + e_n``;
* positional (2.19): ``MoS_n = b_z + k s_n (xi_n - z_c) + e_n`` with an unknown
  lateral target ``z_c``: ordinary least squares on ``(1, s_n xi_n, s_n)``,
  ``k`` the second coefficient, ``z_c = -c / k``.

``b_z`` and ``k`` get t-intervals (OLS standard errors); the better controller
is the one with the lower BIC (the offset model is the positional one with
``k = 0``); AIC, leave-one-out RMS residuals and the F-test p-value of
``k = 0`` are reported too.  The implied step-to-step eigenvalues and the
recovery basin are those of :func:`symgait.walking.basins.basin` at
``omega = omega0``, ``T`` = the median step time and the fitted ``b_z`` (and
``k``), with the fraction of recorded post-strike states inside the basin.

Heel strikes: from ``events`` (both feet), or detected on the foot tracks: a
foot is still while its horizontal speed (forward difference) is below 20% of
its 99th percentile; a heel strike ends each moving run, placed between the
last moving sample and the first still one where the remaining distance,
covered at the speed just before, is used up (for a single
centre-of-pressure track, the first sample after each jump).  Checked on
synthetic tracks whose feet land at speed (``gait.placement.*``).

Examples
--------
>>> import numpy as np
>>> bool(np.isclose(xcom(0.1, 0.3, 3.0), 0.2))
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from symgait.errors import InputError, require_positive
from symgait.results import Result


def xcom(position, velocity, omega0: float):
    """Hof's extrapolated centre of mass ``x + v / omega0``.

    Parameters
    ----------
    position, velocity : array_like
        CoM position (m) and velocity (m/s).
    omega0 : float
        ``sqrt(g / l)`` (1/s).

    Returns
    -------
    numpy.ndarray or float

    Examples
    --------
    >>> float(xcom(0.0, 1.0, 2.0))
    0.5
    """
    omega0 = require_positive("omega0", omega0)
    return np.asarray(position) + np.asarray(velocity) / omega0


def margin_of_stability(foot, xi, com):
    """Lateral margin ``s (U - xi)`` with ``s = sign(U - com)`` the side of the foot.

    Parameters
    ----------
    foot, xi, com : array_like
        Lateral foot position, XCoM and CoM at each heel strike (m).

    Returns
    -------
    numpy.ndarray
        Margins (m): positive when the foot is placed beyond the XCoM.

    Examples
    --------
    >>> margin_of_stability([0.2, -0.2], [0.15, -0.12], [0.0, 0.0]).round(3)
    array([0.05, 0.08])
    """
    foot, xi, com = (np.asarray(v, dtype=float) for v in (foot, xi, com))
    return np.sign(foot - com) * (foot - xi)


@dataclass(frozen=True)
class ControllerFit(Result):
    """One controller's least-squares fit to the lateral margins.

    Attributes
    ----------
    controller : str
        ``"offset"`` or ``"positional"``.
    b_z, k : float
        Offset (m) and gain (0 for the offset controller).
    b_z_interval, k_interval : list of float
        t-intervals at the fit's level.
    z_c : float or None
        Target line of the positional fit (m).
    residual_sd, aic, bic, loo_rmse : float
        Residual SD (m), information criteria, leave-one-out RMS residual (m).
    """

    controller: str
    b_z: float
    b_z_interval: list
    k: float
    k_interval: list
    z_c: float | None
    residual_sd: float
    aic: float
    bic: float
    loo_rmse: float


def _ols(y: np.ndarray, A: np.ndarray, level: float) -> tuple:
    from scipy.special import stdtrit  # Student t quantile (scipy.stats costs 1 s to import)

    n, p = A.shape
    beta, *_ = np.linalg.lstsq(A, y, rcond=None)
    r = y - A @ beta
    rss = float(r @ r)
    dof = n - p
    s2 = rss / dof
    cov = s2 * np.linalg.inv(A.T @ A)
    tq = stdtrit(dof, 0.5 + level / 2)
    half = tq * np.sqrt(np.diag(cov))
    H = A @ np.linalg.solve(A.T @ A, A.T)
    loo = r / (1 - np.diag(H))
    ll = n * math.log(max(rss, 1e-300) / n)
    return beta, half, rss, math.sqrt(s2), ll + 2 * (p + 1), ll + (p + 1) * math.log(n), \
        float(np.sqrt(np.mean(loo**2)))


def fit_foot_placement(mos, side, xi, *, level: float = 0.95) -> tuple[ControllerFit, ...]:
    """Fit the constant-offset and positional controllers to lateral margins.

    Parameters
    ----------
    mos : array_like, shape (n,)
        Lateral margins of stability at heel strike (m).
    side : array_like, shape (n,)
        Side of each new foot (+1 or -1).
    xi : array_like, shape (n,)
        Lateral XCoM at each heel strike (m).
    level : float
        Interval level.

    Returns
    -------
    (ControllerFit, ControllerFit, float)
        Offset fit, positional fit and the F-test p-value of ``k = 0``.

    Examples
    --------
    >>> import numpy as np
    >>> rng = np.random.default_rng(0)
    >>> s = np.tile([1.0, -1.0], 50); xi = s * 0.05 + rng.normal(0, 0.01, 100)
    >>> mos = 0.01 + 0.2 * s * xi + rng.normal(0, 0.002, 100)
    >>> off, pos, p = fit_foot_placement(mos, s, xi)
    >>> round(pos.k, 2), round(pos.b_z, 3), p < 1e-6
    (0.2, 0.01, True)
    """
    from scipy.special import fdtrc  # F distribution survival function

    y, s, x = (np.asarray(v, dtype=float).ravel() for v in (mos, side, xi))
    n = len(y)
    if n < 6:
        raise InputError("events", f"{n} steps", "at least 6 steps are needed to fit the "
                         "foot-placement controllers")
    if not 0 < level < 1:
        raise InputError("level", level, "must be in (0, 1)")
    b0, h0, rss0, sd0, aic0, bic0, loo0 = _ols(y, np.ones((n, 1)), level)
    A = np.column_stack([np.ones(n), s * x, s])
    if np.linalg.matrix_rank(A) < 3:
        raise InputError("events", f"{n} steps", "show no step-to-step variation of the XCoM "
                         "(the positional controller cannot be fitted)")
    b1, h1, rss1, sd1, aic1, bic1, loo1 = _ols(y, A, level)
    k = float(b1[1])
    z_c = float(-b1[2] / k) if abs(k) > 1e-12 else None
    off = ControllerFit("offset", float(b0[0]), [float(b0[0] - h0[0]), float(b0[0] + h0[0])],
                        0.0, [0.0, 0.0], None, sd0, aic0, bic0, loo0)
    pos = ControllerFit("positional", float(b1[0]), [float(b1[0] - h1[0]), float(b1[0] + h1[0])],
                        k, [k - float(h1[1]), k + float(h1[1])], z_c, sd1, aic1, bic1, loo1)
    F = ((rss0 - rss1) / 2) / (rss1 / (n - 3))
    return off, pos, float(fdtrc(2, n - 3, F))


@dataclass(frozen=True)
class PlacementFit(Result):
    """Everything ``symgait gait placement`` reports (see :meth:`as_dict`).

    Attributes
    ----------
    events : numpy.ndarray
        Heel strikes used (s).
    omega0, leg_length, step_time : float
        ``sqrt(g/l)`` (1/s), ``l`` (m), median step time (s).
    xcom_lateral, mos_lateral, mos_ap, side : numpy.ndarray
        Per step: lateral XCoM, lateral and sagittal margins (m), side of the foot.
    regressor : numpy.ndarray
        ``s (xi - z_c)`` of the positional fit (m).
    offset, positional : ControllerFit
        The two fits.
    p_value : float
        F-test of ``k = 0``.
    better, criterion : str
        The better controller and why.
    basins : dict
        Basin report of each controller at the fitted parameters (or the reason there is none).
    recoverable_fraction : float or None
        Recorded post-strike states inside the better controller's basin.
    warnings : list of str
        What limits the numbers.

    Examples
    --------
    >>> from symgait.gait.recording import Recording
    >>> from symgait.walking.tracks import hof_tracks
    >>> tr = hof_tracks(20.0, 100.0, 1e-5, seed=1)
    >>> fit = fit_recording(Recording(tr.time, tr.data, tr.names), com="com_x,com_z",
    ...                     foot="left_x,left_z,right_x,right_z", leg_length=9.81 / tr.omega**2)
    >>> fit.better, abs(fit.positional.k - tr.k) < 0.05, fit.as_dict()["basin"]["stable"]
    ('positional', True, True)
    """

    events: np.ndarray
    omega0: float
    leg_length: float
    step_time: float
    xcom_lateral: np.ndarray
    mos_lateral: np.ndarray
    mos_ap: np.ndarray
    side: np.ndarray
    regressor: np.ndarray
    offset: ControllerFit
    positional: ControllerFit
    p_value: float
    better: str
    criterion: str
    basins: dict
    recoverable_fraction: float | None
    warnings: list

    def as_dict(self) -> dict:
        """The JSON of ``symgait gait placement``."""
        b = self.basins.get(self.better)
        return {"n_steps": int(len(self.mos_lateral)), "omega0": self.omega0,
                "leg_length": self.leg_length, "step_time": self.step_time,
                "heel_strikes": self.events.tolist(),
                "mos_lateral": self.mos_lateral.tolist(), "mos_ap": self.mos_ap.tolist(),
                "mos_lateral_mean": float(self.mos_lateral.mean()),
                "mos_lateral_sd": float(self.mos_lateral.std(ddof=1)),
                "mos_ap_mean": float(self.mos_ap.mean()),
                "offset": self.offset.as_dict(), "positional": self.positional.as_dict(),
                "p_value_k0": self.p_value, "better": self.better, "criterion": self.criterion,
                "basin": b if b is not None and "stable" in b else None,
                "basins": self.basins, "recoverable_fraction": self.recoverable_fraction,
                "warnings": list(self.warnings)}


def left_fit(t: np.ndarray, X: np.ndarray, at: np.ndarray, window: float,
             polyorder: int = 3) -> tuple[np.ndarray, np.ndarray]:
    """Position and velocity at times ``at`` of the polynomial fit to the preceding ``window``.

    Parameters
    ----------
    t : numpy.ndarray
        Sample times [s], shape ``(n,)``, increasing.
    X : numpy.ndarray
        Samples, shape ``(n, c)``.
    at : numpy.ndarray
        Times to evaluate at [s] (heel strikes).
    window : float
        Length of the one-sided fit window before each time [s] (> 0).
    polyorder : int, optional
        Degree of the least-squares polynomial (default 3).

    Returns
    -------
    pos, vel : numpy.ndarray
        Shape ``(len(at), c)``: the fit and its time derivative at each time.

    Raises
    ------
    InputError
        Naming ``window``, when it holds fewer than ``polyorder + 2`` samples.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 1, 101); X = np.column_stack([t ** 2, np.abs(t - 0.5)])
    >>> pos, vel = left_fit(t, X, np.array([0.5]), 0.2)
    >>> np.round(pos, 6).tolist(), np.round(vel, 6).tolist()
    ([[0.25, 0.0]], [[1.0, -1.0]])
    """
    pos = np.empty((len(at), X.shape[1]))
    vel = np.empty_like(pos)
    for n, a in enumerate(at):
        sel = (t >= a - window - 1e-12) & (t <= a + 1e-12)
        if sel.sum() < polyorder + 2:
            raise InputError("window", window, f"holds {int(sel.sum())} samples before the "
                             f"heel strike at {a:.6g} s; at least {polyorder + 2} are needed")
        u = t[sel] - a
        V = np.vander(u / window, polyorder + 1, increasing=True)
        c, *_ = np.linalg.lstsq(V, X[sel], rcond=None)
        pos[n], vel[n] = c[0], c[1] / window
    return pos, vel


def _foot_events(t: np.ndarray, feet: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Heel strikes (landing of each foot, sub-sample) and which track each belongs to.

    Forward speed ``|F[i+1] - F[i]| / h``; a foot is still at ``i`` when it is below 20%
    of its 99th percentile; the first still sample ``i`` after a moving run is the stance
    start, and the landing is placed between ``t[i-1]`` and ``t[i]`` where the last moving
    interval's remaining distance, covered at the speed of the interval before it, ends.
    """
    ev, who = [], []
    h = np.diff(t)
    for j, F in enumerate(feet):
        step = np.hypot(*np.diff(F, axis=0).T)
        v = step / h
        still = v < 0.2 * np.quantile(v, 0.99)
        i = np.flatnonzero(~still[:-1] & still[1:]) + 1          # sample i: first still one
        i = i[i >= 2]
        prev_v = v[i - 2]
        frac = np.clip(np.divide(step[i - 1], prev_v * h[i - 1], out=np.ones(len(i)),
                                 where=prev_v > 0), 0.0, 1.0)
        ev.extend((t[i - 1] + frac * h[i - 1]).tolist())
        who.extend([j] * len(i))
    order = np.argsort(ev)
    return np.asarray(ev)[order], np.asarray(who)[order]


def _basins(omega0: float, T: float, off: ControllerFit, pos: ControllerFit, w_max: float) -> dict:
    from symgait.walking.basins import basin
    from symgait.walking.params import WalkingParams

    out: dict = {}
    for fit in (off, pos):
        try:
            p = WalkingParams(omega=omega0, T=T, b_z=fit.b_z, k=max(fit.k, 0.0) if
                              fit.controller == "offset" else fit.k, w_max=w_max)
            out[fit.controller] = basin(fit.controller, p)
        except InputError as exc:
            out[fit.controller] = {"reason": f"no basin: the fitted {exc}"}
    return out


def _tracks(rec, com: str, foot: str, max_gap: int
            ) -> tuple[np.ndarray, np.ndarray, list[np.ndarray], bool]:
    """Gap-filled, uniformly sampled CoM ``(n, 2|3)`` and foot tracks; each column list checked
    under its own argument."""
    from symgait.gait.pipeline import split_columns
    from symgait.gait.recording import fill_gaps, uniform

    cc = split_columns(com, "com")
    fc = split_columns(foot, "foot")
    if len(cc) not in (2, 3):
        raise InputError("com", com, "must name 2 (X,Z) or 3 (X,Y,Z) columns")
    if len(fc) not in (2, 4):
        raise InputError("foot", foot, "must name 4 (LX,LZ,RX,RZ) or 2 (X,Z) columns")
    rec.select(cc, argument="com")
    rec.select(fc, argument="foot")
    r, _ = uniform(fill_gaps(rec.select(cc + [c for c in fc if c not in cc]), max_gap))
    feet = [r.select(fc[i:i + 2]).data for i in range(0, len(fc), 2)]
    return r.time, r.select(cc).data, feet, len(cc) == 3


def _strikes(t: np.ndarray, feet: list[np.ndarray], events: np.ndarray | None,
             window: float | None) -> tuple[np.ndarray, np.ndarray | None, float, float]:
    """Heel strikes (given or detected), the foot of each (``None`` if given), step time, window."""
    from symgait.gait.events import check_events

    if events is None:
        ev, who = _foot_events(t, feet)
    else:
        ev, who = check_events(events, t), None
    if len(ev) < 7:
        raise InputError("events", f"{len(ev)} heel strikes", "at least 7 heel strikes "
                         "(6 steps) are needed")
    step_T = float(np.median(np.diff(ev)))
    win = 0.15 * step_T if window is None else require_positive("window", window)
    if ev[0] - t[0] < win:                       # the first strike needs a full window
        ev = ev[1:]
        who = None if who is None else who[1:]
    return ev, who, step_T, win


def _placements(t: np.ndarray, ev: np.ndarray, feet: list[np.ndarray],
                who: np.ndarray | None) -> np.ndarray:
    """Position ``(x, z)`` of the new foot at each heel strike (median over its stance)."""
    ends = np.r_[ev[1:], t[-1]]
    U = np.empty((len(ev), 2))
    for n, (a, b) in enumerate(zip(ev, ends, strict=True)):
        sel = (t >= a) & (t <= b)
        if who is None and len(feet) == 2:        # the striking foot moved over the last step
            prev = (t >= (ev[n - 1] if n else t[0])) & (t <= a)
            moved = [np.ptp(F[prev], axis=0).sum() if prev.sum() > 1 else 0.0 for F in feet]
            j = int(np.argmax(moved))
        else:
            j = 0 if who is None else int(who[n])
        U[n] = np.median(feet[j][sel], axis=0)
    return U


def _recoverable(better: str, fits: dict, basins: dict, omega0: float, step_T: float,
                 w_max: float, side: np.ndarray, at: np.ndarray, vel: np.ndarray,
                 U: np.ndarray) -> float | None:
    """Fraction of recorded post-strike lateral states inside the better controller's basin."""
    from symgait.walking.basins import recoverable
    from symgait.walking.params import WalkingParams

    b = basins.get(better, {})
    if "stable" not in b or b["empty"]:
        return None
    fit, pos = fits[better], fits["positional"]
    p = WalkingParams(omega=omega0, T=step_T, b_z=fit.b_z, k=max(fit.k, 0.0), w_max=w_max)
    zp = -side * (at[:, 1] - U[:, 1])
    zdp = -side * vel[:, 1]
    X = np.column_stack([zp, zdp] + ([-side * ((pos.z_c or 0.0) - U[:, 1])]
                                     if better == "positional" else []))
    return float(np.mean(recoverable(better, p, X)))


def fit_recording(rec, *, com: str, foot: str, leg_length: float | None = None,
                  events: np.ndarray | None = None, w_max: float = 0.8, g: float = 9.81,
                  max_gap: int = 10, window: float | None = None,
                  level: float = 0.95) -> PlacementFit:
    """XCoM, margins and controller fits of a recording with CoM and foot tracks.

    Parameters
    ----------
    rec : Recording
        The recording.
    com : str
        ``"X,Z"`` (forward, lateral) or ``"X,Y,Z"`` (Y vertical) CoM columns.
    foot : str
        ``"LX,LZ,RX,RZ"`` (two feet) or ``"X,Z"`` (one centre-of-pressure track).
    leg_length : float, optional
        ``l`` (m); default the mean CoM height (with a vertical column), else 1.0.
    events : array_like, optional
        Heel strikes of both feet (s); default: detected on the foot tracks.
    w_max : float
        Largest step width of the basin (m).
    g : float
        Gravity (m/s^2).
    max_gap : int
        Longest gap filled by interpolation (samples).
    window : float, optional
        One-sided fit window for the CoM state at heel strike (s); default 15% of the median
        step.
    level : float
        Interval level.

    Returns
    -------
    PlacementFit

    Examples
    --------
    >>> from symgait.gait.recording import Recording
    >>> from symgait.walking.tracks import hof_tracks
    >>> tr = hof_tracks(20.0, 100.0, 1e-5, seed=1)
    >>> rec = Recording(tr.time, tr.data, tr.names)
    >>> fit_recording(rec, com="com_x,com_z", foot="left_x,left_z,right_x,nope")
    Traceback (most recent call last):
    ...
    symgait.errors.InputError: foot = 'left_x,left_z,right_x,nope' is not allowed: names ...
    """
    g = require_positive("g", g)
    w_max = require_positive("w_max", w_max)
    t, C, feet, vertical = _tracks(rec, com, foot, max_gap)
    warnings = []
    if leg_length is None:
        leg_length = float(C[:, 1].mean()) if vertical else 1.0
        warnings.append(f"leg length {leg_length:.4g} m " + ("(mean CoM height)" if vertical
                        else "assumed (no --leg-length and no vertical CoM column)"))
    leg_length = require_positive("leg_length", leg_length)
    omega0 = math.sqrt(g / leg_length)
    Cxz = C[:, [0, -1]]
    ev, who, step_T, win = _strikes(t, feet, events, window)
    at, vel = left_fit(t, Cxz, ev, win)
    xi = xcom(at, vel, omega0)
    U = _placements(t, ev, feet, who)
    side = np.sign(U[:, 1] - at[:, 1])
    mos = side * (U[:, 1] - xi[:, 1])
    direction = np.sign(np.mean(np.gradient(Cxz[:, 0], t))) or 1.0
    mos_ap = direction * (U[:, 0] - xi[:, 0])
    off, pos, pval = fit_foot_placement(mos, side, xi[:, 1], level=level)
    better = "positional" if pos.bic < off.bic else "offset"
    basins = _basins(omega0, step_T, off, pos, w_max)
    frac = _recoverable(better, {"offset": off, "positional": pos}, basins, omega0, step_T,
                        w_max, side, at, vel, U)
    if frac is None and "reason" in basins.get(better, {}):
        warnings.append(basins[better]["reason"])
    if len(ev) < 30:
        warnings.append(f"only {len(ev)} steps: the intervals of b_z and k are wide")
    reg = side * (xi[:, 1] - (pos.z_c if pos.z_c is not None else 0.0))
    return PlacementFit(ev, omega0, leg_length, step_T, xi[:, 1], mos, mos_ap, side, reg, off,
                        pos, pval, better, "lower BIC (Gaussian least squares)", basins, frac,
                        warnings)
