"""Continuous recordings of a walker: leg angles and velocities with heel-strike events.

A synthetic gait recording with known truth for the gait pipeline
(:mod:`symgait.gait`).  The walker starts on its period-one gait; at the start
of every stride a process-noise vector ``sd * e`` (i.i.d. N(0, 1) per state
component, as :mod:`symgait.walkers.strides` adds per stride) is added to the
state just after the impact, so that the stride-to-stride variability
identifies the multipliers; in between, the motion is the walker's derived
vector field.  Measurement noise (i.i.d. N(0, noise^2)) is added to every
written sample.  Two conventions:

``legs=False`` (default): a stride is what the walkers package calls one: heel
    strike to heel strike.  Columns are the walker's state in its own
    labelling (stance leg first, as ``symgait walker strides`` writes them;
    they jump where the legs swap at each heel strike), events are every heel
    strike, and the truth is :func:`~symgait.walkers.poincare.find_gait`'s
    multipliers.
``legs=True``: a stride is two steps, from a heel strike of leg 1 to the
    next.  Columns are the coordinates in the labelling of the first step
    (leg 1 is the stance leg of step 0) continued through the heel strikes,
    so every column is continuous as in a laboratory recording (``S q`` on odd
    steps, with ``S`` the relabelling part of the impact map, an involution);
    events are the heel strikes of leg 1 and the truth is the squares of the
    step map's multipliers (the stride map is conjugate to ``P o P``).

Both add ``interleg``, the angle between the legs signed to peak once per
stride, just before the heel strike (the signal ``symgait gait strides
--detect`` can use; its maximum leads the impact by about 3% of the compass's
step, a constant lead that shifts the phases, not the multipliers).  The
events file always starts with ``t = 0``, a heel strike.

Two integrators:

``"scipy"`` (the default of ``symgait walker record``)
    ``scipy.integrate.solve_ivp`` (DOP853, rtol = atol = 1e-10) with dense
    output and event location on the guard: independent of the compiled map.
``"compiled"`` (:func:`record_batch`, many recordings at once)
    the walkers' compiled Runge-Kutta pass (64 steps of the 8th-order formula
    per step of the walker, :meth:`~symgait.walkers.stridemap.StrideMap.flow`,
    all recordings in one call), cubic Hermite interpolation between its nodes,
    the heel strike located on the interpolant (Illinois iteration on the
    compiled guard).

Examples
--------
>>> rec = record("compass", 4.0, 100.0, 1e-4, seed=1)
>>> rec.names[:2], rec.data.shape[1], len(rec.events) >= 3
(('theta_s', 'theta_ns'), 5, True)
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Any

import numpy as np

from symgait.errors import InputError, require_nonnegative, require_positive

#: Walkers that can be recorded (their leg relabelling is a linear involution).
RECORD_MODELS = ("simplest", "compass")
#: Nodes of the compiled pass per step of the walker.
NODES = 64
#: Fewest samples per step of the walker a recording may have (phase states need 4 per stride).
MIN_SAMPLES_PER_STEP = 4
#: Highest sampling rate (samples per time unit).
MAX_RATE = 1e5
#: Largest measurement or process noise SD (a walker is knocked off its gait well before).
MAX_NOISE = 1.0
#: Most samples of one call (all recordings together): about 1 GB of float64 columns.
MAX_SAMPLES = 2e7
#: Most walker steps integrated by solve_ivp in one recording (about 15 ms each).
MAX_SCIPY_STEPS = 1000
#: Most walker steps of the compiled engine in one call (a Python loop, about 1.5 ms each).
MAX_COMPILED_STEPS = 10_000
#: Most walker steps of all recordings of one compiled call together (about 0.1-0.2 ms each).
MAX_BATCH_STEPS = 200_000

@dataclass(frozen=True)
class WalkerRecording:
    """A recording and its truth.

    Attributes
    ----------
    time : numpy.ndarray, shape (n,)
        Sample times.
    data : numpy.ndarray, shape (n, c)
        Samples (with measurement noise).
    names : tuple of str
        Column names.
    events : numpy.ndarray
        Heel strikes of leg 1 (stride starts).
    steps : numpy.ndarray
        All heel strikes (both legs).
    gait : Gait
        The period-one gait (``gait.multipliers``: step map).
    stride_multipliers : numpy.ndarray
        Multipliers of the stride map (squares of the step map's), largest first.
    noise, process_noise : float
        Measurement and per-stride process noise SDs.
    """

    time: np.ndarray
    data: np.ndarray
    names: tuple
    events: np.ndarray
    steps: np.ndarray
    gait: Any
    stride_multipliers: np.ndarray
    noise: float
    process_noise: float

    def truth(self) -> dict:
        """The known truth, as JSON."""
        g = self.gait.as_dict()
        return {"model": g["model"], "params": g["params"], "step_period": g["period"],
                "step_multipliers": g["multipliers"],
                "stride_multipliers": [{"re": float(z.real), "im": float(z.imag),
                                        "abs": float(abs(z))} for z in self.stride_multipliers],
                "max_abs": float(np.max(np.abs(self.stride_multipliers))),
                "noise": self.noise, "process_noise": self.process_noise,
                "columns": list(self.names), "events": "heel strikes of leg 1"}


class _Walker:
    """The pieces of one walker: field, guard, impact, relabelling, gait."""

    def __init__(self, model: str, params: dict | None) -> None:
        from symgait.walkers.poincare import find_gait, parameter_vector, stride_map

        if model not in RECORD_MODELS:
            raise InputError("model", model, "must be one of " + ", ".join(RECORD_MODELS)
                             + " (walkers whose leg relabelling is a linear involution)")
        self.gait = find_gait(model, params)
        self.sm = stride_map(model)
        self.p = parameter_vector(self.sm.info, self.gait.params)
        self.n = len(self.gait.fixed_point)
        self.nq = self.n // 2
        imp = self.sm.casadi["impact"]
        base = np.asarray(imp(np.zeros(self.n), self.p)[0]).ravel()[: self.nq]
        cols = [np.asarray(imp(np.r_[e, np.zeros(self.nq)], self.p)[0]).ravel()[: self.nq] - base
                for e in np.eye(self.nq)]
        self.S = np.array(cols).T
        involution = np.max(np.abs(self.S @ self.S - np.eye(self.nq))) <= 1e-12
        if np.max(np.abs(base)) > 1e-12 or not involution:
            raise InputError("model", model, "has a leg relabelling that is not a linear "
                             "involution; it cannot be recorded in leg coordinates")
        self.info = self.sm.info
        xm = self._pre_impact(self.gait.fixed_point)[None]
        # sign of the inter-leg angle just before a heel strike (leg 1's: end of an odd step)
        self.sign = {False: 1.0 if self.interleg_raw(xm)[0] > 0 else -1.0,
                     True: 1.0 if self.interleg_raw(self.phys(xm, 1))[0] > 0 else -1.0}

    def _pre_impact(self, x0: np.ndarray) -> np.ndarray:
        return self.sm.strides(np.asarray(x0, dtype=float)[None, :], self.p).x_minus[0]

    def _batch(self, piece: str, X: np.ndarray) -> np.ndarray:
        fn = compiled_pieces(self.info.name)[piece]
        x, p = fn.input_names
        return fn(**{x: X.reshape(-1, self.n), p: self.p})[fn.output_names[0]]

    def f(self, X: np.ndarray) -> np.ndarray:
        """Field at the rows of ``X``."""
        return self._batch("dynamics", X).reshape(X.shape)

    def guard(self, X: np.ndarray) -> np.ndarray:
        """``(rows, 3)``: heel-strike function, accept, fall."""
        return self._batch("guard", X)

    def impact(self, X: np.ndarray) -> np.ndarray:
        """Post-impact states of the rows of ``X``."""
        return self._batch("impact", X).reshape(X.shape)

    def phys(self, X: np.ndarray, step: int) -> np.ndarray:
        """States in leg coordinates (``S`` applied on odd steps)."""
        if step % 2 == 0:
            return X
        nq = self.nq
        return np.concatenate([X[..., :nq] @ self.S.T, X[..., nq:] @ self.S.T], axis=-1)

    def interleg_raw(self, Xp: np.ndarray) -> np.ndarray:
        """Angle between the legs from leg coordinates (model-specific)."""
        if self.info.name == "simplest":      # (theta, phi): phi is the angle between the legs
            return Xp[..., 1]
        return Xp[..., 0] - Xp[..., 1]        # compass: absolute leg angles

    def per_stride(self, legs: bool) -> int:
        """Walker steps per stride."""
        return 2 if legs else 1

    def view(self, X: np.ndarray, step: int, legs: bool) -> np.ndarray:
        """Written columns of states ``X`` of walker step ``step``."""
        Xp = self.phys(X, step) if legs else X
        return np.concatenate([Xp, self.sign[legs] * self.interleg_raw(Xp)[..., None]], axis=-1)

    def names(self) -> tuple:
        return tuple(self.info.state) + ("interleg",)


def _hermite(x0, f0, x1, f1, h, s):
    """Cubic Hermite interpolation at fraction ``s`` (broadcast over leading axes)."""
    s = s[..., None]
    s2, s3 = s * s, s * s * s
    return ((2 * s3 - 3 * s2 + 1) * x0 + (s3 - 2 * s2 + s) * h * f0
            + (-2 * s3 + 3 * s2) * x1 + (s3 - s2) * h * f1)


def _compiled_step(w: _Walker, x: np.ndarray, T_guess: np.ndarray) -> tuple[Any, ...]:
    """One walker step for all rows of ``x``: nodes, node fields, node spacing, event time."""
    R, n = x.shape
    h = 1.2 * T_guess / NODES
    xs, gs = w.sm.flow(x, w.p, h, NODES)                              # (R, 64, n), (R, 64, 3)
    nodes = np.concatenate([x[:, None, :], xs], axis=1)               # (R, 65, n)
    g = gs.transpose(2, 0, 1)                                         # (3, R, 64)
    g0 = w.guard(x)[:, 0]
    gk = np.concatenate([g0[:, None], g[0]], axis=1)                  # (R, 65)
    tk = h[:, None] * np.arange(NODES + 1)[None, :]
    cross = ((gk[:, :-1] < 0) & (gk[:, 1:] >= 0) & (g[1] < 0)
             & (tk[:, :-1] >= w.info.t_min))
    fell = np.cumsum(cross, axis=1) == 0
    if np.any(fell & (g[2] <= 0)) or not np.all(cross.any(axis=1)):
        r = int(np.flatnonzero(~cross.any(axis=1) | np.any(fell & (g[2] <= 0), axis=1))[0])
        raise InputError("process_noise", "-", f"recording {r}: the walker fell or missed its "
                         "heel strike under the noise; lower the process noise")
    k = np.argmax(cross, axis=1)                                      # interval [k, k + 1]
    F = w.f(nodes.reshape(-1, n)).reshape(R, NODES + 1, n)
    rows = np.arange(R)
    a, b = nodes[rows, k], nodes[rows, k + 1]
    fa, fb = F[rows, k], F[rows, k + 1]
    ga, gb = gk[rows, k], gk[rows, k + 1]
    sa, sb = np.zeros(R), np.ones(R)
    side = np.zeros(R)
    for _ in range(60):                                               # Illinois iteration
        s = np.where(gb != ga, (sa * gb - sb * ga) / (gb - ga), 0.5 * (sa + sb))
        gs_ = w.guard(_hermite(a, fa, b, fb, h[:, None], s))[:, 0]
        left = gs_ < 0
        ga_new = np.where(left, gs_, np.where(side == -1, ga / 2, ga))
        gb_new = np.where(~left, gs_, np.where(side == 1, gb / 2, gb))
        sa, sb = np.where(left, s, sa), np.where(~left, s, sb)
        side = np.where(left, 1, -1)
        ga, gb = ga_new, gb_new
        if np.all(np.abs(gs_) < 1e-13):
            break
    te = (k + s) * h
    return nodes, F, h, te, _hermite(a, fa, b, fb, h[:, None], s)


@functools.lru_cache(maxsize=4)
def compiled_pieces(model: str) -> dict[str, Any]:
    """The walker's derived ``dynamics``, ``guard`` and ``impact`` as compiled batch functions.

    The generated C batch loop (ctypes, no per-row Python or CasADi call
    overhead); CasADi's evaluator when there is no C compiler.  Cached per process.

    Parameters
    ----------
    model : str
        A passive walker of the derivation (``"simplest"`` or ``"compass"``).

    Returns
    -------
    dict of str to CompiledFunction
        ``"dynamics"``, ``"guard"``, ``"impact"``.
    """
    from symgait.codegen.batch import CompiledFunction
    from symgait.models import derivation

    ds = derivation("walkers")
    return {k: CompiledFunction(ds.function(f"walkers_{model}_{k}"))
            for k in ("dynamics", "guard", "impact")}


def _grid(t0: np.ndarray, te: np.ndarray, rate: float) -> tuple[np.ndarray, np.ndarray]:
    """Sample times ``i / rate`` in ``[t0, t0 + te)`` of every row, and the row of each."""
    i0 = np.ceil(t0 * rate - 1e-9).astype(np.int64)
    counts = np.maximum(np.ceil((t0 + te) * rate - 1e-9).astype(np.int64) - i0, 0)
    row = np.repeat(np.arange(len(t0)), counts)
    first = np.repeat(np.cumsum(counts) - counts, counts)
    return (i0[row] + np.arange(row.size) - first) / rate, row


def _finish(w: _Walker, times: list[np.ndarray], chunks: list[np.ndarray], t_end: float,
            x_end: np.ndarray, last_step: int, steps: np.ndarray, *, rate: float, noise: float,
            sd: float, legs: bool, noise_key: list[int]) -> WalkerRecording:
    """One recording from its sampled pieces: the end sample, measurement noise, the truth."""
    tt = np.concatenate(times + [[t_end]])
    data = np.concatenate(chunks + [w.view(x_end[None], last_step, legs)])
    keep = np.r_[np.diff(tt) > 1e-9 / rate, True]                  # end sample unless on grid
    tt, data = tt[keep], data[keep]
    data = data + noise * np.random.default_rng(noise_key).standard_normal(data.shape)
    return _result(w, tt, data, steps, noise, sd, legs)


def _setup(model: str, rate: float, noise: float, process_noise: float | None,
           params: dict | None, seed: int) -> tuple[_Walker, float, float, float]:
    """Checked arguments shared by :func:`record` and :func:`record_batch`."""
    from symgait.errors import require_seed
    from symgait.walkers.truth import DEFAULT_NOISE

    if model not in RECORD_MODELS:
        raise InputError("model", model, "must be one of " + ", ".join(RECORD_MODELS)
                         + " (walkers whose leg relabelling is a linear involution)")
    if require_seed("seed", seed) is None:
        raise InputError("seed", seed, "must be an integer in [0, 4294967295] (recordings "
                         "are reproducible)")
    rate = require_positive("rate", rate, upper=MAX_RATE, why="samples per time unit")
    noise = require_nonnegative("noise", noise)
    sd = require_nonnegative("process_noise", DEFAULT_NOISE[model] if process_noise is None
                             else process_noise)
    for name, v in (("noise", noise), ("process_noise", sd)):
        if v > MAX_NOISE:
            raise InputError(name, v, f"must be at most {MAX_NOISE} (rad, rad/s): a larger "
                             "noise knocks the walker off its gait")
    w = _Walker(model, params)
    if rate * w.gait.period < MIN_SAMPLES_PER_STEP:
        raise InputError("rate", rate, f"must give at least {MIN_SAMPLES_PER_STEP} samples per "
                         f"step of the walker (step period {w.gait.period:.4g}): rate >= "
                         f"{MIN_SAMPLES_PER_STEP / w.gait.period:.4g}")
    return w, rate, noise, sd


def _noise_draws(reps: int, n_strides: int, n: int, seed: int) -> np.ndarray:
    """Process-noise draws ``(reps, n_strides, n)``, one generator per recording."""
    return np.stack([np.random.default_rng([seed, r, 0]).standard_normal((n_strides, n))
                     for r in range(reps)])


def record_batch(model: str, n_strides: int, rate: float, noise: float = 0.0, *,
                 process_noise: float | None = None, reps: int = 1, legs: bool = False,
                 params: dict | None = None, seed: int = 0) -> list[WalkerRecording]:
    """``reps`` recordings of ``n_strides`` strides each by the compiled integrator.

    Parameters
    ----------
    model : {"simplest", "compass"}
        The walker.
    n_strides : int
        Strides per recording (each ends at a heel strike of leg 1).
    rate : float
        Sampling rate (samples per time unit of the model: 1/s for the
        compass, per sqrt(l/g) for the simplest walker).
    noise : float
        Measurement-noise SD.
    process_noise : float, optional
        Per-stride process-noise SD (default: :data:`symgait.walkers.truth.DEFAULT_NOISE`).
    reps : int
        Independent recordings (seeds ``[seed, r]``).
    legs : bool
        Leg coordinates, strides of two steps (see the module notes).
    params : dict, optional
        Walker parameters.
    seed : int
        Seed.

    Returns
    -------
    list of WalkerRecording

    Examples
    --------
    >>> recs = record_batch("compass", 3, 100.0, reps=2, seed=0)
    >>> len(recs), len(recs[0].events)
    (2, 4)
    """
    from symgait.errors import require_int, require_work

    n_strides = require_int("n_strides", n_strides, 1, 100_000)
    reps = require_int("reps", reps, 1, 100_000)
    w, rate, noise, sd = _setup(model, rate, noise, process_noise, params, seed)
    spp = w.per_stride(legs)
    require_work("n_strides", float(n_strides) * spp, MAX_COMPILED_STEPS,
                 "walker steps per recording (strides x steps per stride)")
    require_work("reps", float(reps) * n_strides * spp, MAX_BATCH_STEPS,
                 "walker steps of all recordings (reps x strides x steps per stride)")
    require_work("n_strides", float(reps) * n_strides * spp * w.gait.period * rate, MAX_SAMPLES,
                 "samples (reps x duration x rate)")
    E = _noise_draws(reps, n_strides, w.n, seed)
    x = np.tile(w.gait.fixed_point, (reps, 1))
    T = np.full(reps, w.gait.period)
    t0 = np.zeros(reps)
    rows, times, chunks = [], [], []
    steps = np.zeros((reps, spp * n_strides + 1))
    for j in range(spp * n_strides):
        if j % spp == 0:
            x = x + sd * E[:, j // spp]
        nodes, F, h, te, xm = _compiled_step(w, x, T)
        tt, r = _grid(t0, te, rate)            # every recording's samples of this step at once
        u = (tt - t0[r]) / h[r]
        kk = np.minimum(np.floor(u).astype(int), NODES - 1)
        X = _hermite(nodes[r, kk], F[r, kk], nodes[r, kk + 1], F[r, kk + 1], h[r, None], u - kk)
        rows.append(r)
        times.append(tt)
        chunks.append(w.view(X, j, legs))
        t0 = t0 + te
        steps[:, j + 1] = t0
        T = te
        x = w.impact(xm)
    row = np.concatenate(rows)
    order = np.argsort(row, kind="stable")     # by recording, in time order within each
    cut = np.cumsum(np.bincount(row, minlength=reps))[:-1]
    tt_r = np.split(np.concatenate(times)[order], cut)
    data_r = np.split(np.concatenate(chunks)[order], cut)
    return [_finish(w, [tt_r[r]], [data_r[r]], t0[r], xm[r], spp * n_strides - 1, steps[r],
                    rate=rate, noise=noise, sd=sd, legs=legs, noise_key=[seed, r, 1])
            for r in range(reps)]


def _result(w: _Walker, t: np.ndarray, data: np.ndarray, steps: np.ndarray, noise: float,
            sd: float, legs: bool) -> WalkerRecording:
    lam = w.gait.multipliers ** w.per_stride(legs)
    lam = lam[np.lexsort((-lam.imag, -np.round(np.abs(lam), 12)))]
    return WalkerRecording(t, data, w.names(), steps[::w.per_stride(legs)].copy(), steps.copy(),
                           w.gait, lam, noise, sd)


def _scipy_step(w: _Walker, x0: np.ndarray) -> tuple[Any, float, np.ndarray]:
    """One walker step by solve_ivp: dense solutions, event time, pre-impact state."""
    from scipy.integrate import solve_ivp

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        return np.asarray(w.sm.casadi["dynamics"](y, w.p)[0]).ravel()

    def ev(t: float, y: np.ndarray) -> float:
        return float(np.asarray(w.sm.casadi["guard"](y, w.p)).ravel()[0])

    ev.direction = 1  # type: ignore[attr-defined]
    ev.terminal = True  # type: ignore[attr-defined]
    opts = {"method": "DOP853", "rtol": 1e-10, "atol": 1e-10, "dense_output": True}
    s1 = solve_ivp(rhs, (0.0, w.info.t_min), x0, **opts)
    s2 = solve_ivp(rhs, (w.info.t_min, w.info.t_max), s1.y[:, -1], events=ev, **opts)
    if s2.t_events[0].size == 0:
        raise InputError("process_noise", "-", "no heel strike under the noise; lower it")
    te = float(s2.t_events[0][0])
    xm = s2.y_events[0][0]
    acc, fall = w.guard(xm[None])[0, 1:]
    if not (acc < 0 and fall > 0):
        raise InputError("process_noise", "-", "the walker fell or scuffed; lower the noise")
    return (s1.sol, s2.sol), te, xm


def record(model: str, duration: float, rate: float, noise: float = 0.0, *,
           process_noise: float | None = None, legs: bool = False, params: dict | None = None,
           seed: int = 0, engine: str = "scipy", progress: bool = False) -> WalkerRecording:
    """One recording of ``duration`` time units (whole strides, at least 3).

    Parameters
    ----------
    model : {"simplest", "compass"}
        The walker.
    duration : float
        Length of the recording (model time units); it ends at the last heel
        strike of leg 1 within it.
    rate : float
        Sampling rate.
    noise : float
        Measurement-noise SD of every column.
    process_noise : float, optional
        Per-stride process-noise SD (default :data:`symgait.walkers.truth.DEFAULT_NOISE`).
    legs : bool
        Leg coordinates, strides of two steps (see the module notes).
    params : dict, optional
        Walker parameters.
    seed : int
        Seed; the same seed gives the same noise with either engine.
    engine : {"scipy", "compiled"}
        Integrator (see the module notes).
    progress : bool
        Progress bar over strides.

    Returns
    -------
    WalkerRecording

    Examples
    --------
    >>> a = record("compass", 3.0, 50.0, seed=2)
    >>> b = record("compass", 3.0, 50.0, seed=2, engine="compiled")
    >>> bool(np.max(np.abs(a.data - b.data)) < 1e-4)
    True
    """
    from tqdm.auto import tqdm

    from symgait.errors import require_choice

    require_choice("engine", engine, ("scipy", "compiled"))
    duration = require_positive("duration", duration)
    w, rate, noise, sd = _setup(model, rate, noise, process_noise, params, seed)
    spp = w.per_stride(legs)
    _check_duration(w, duration, rate, spp, engine)
    n_strides = int(duration // (spp * w.gait.period * 1.02)) + 1
    if engine == "compiled":
        rec = record_batch(model, n_strides + 1, rate, noise, process_noise=sd,
                           legs=legs, params=params, seed=seed)[0]
        return _trim(rec, duration)
    E = _noise_draws(1, n_strides + 1, w.n, seed)[0]
    x = w.gait.fixed_point.copy()
    t0, ts, chunks, steps = 0.0, [], [], [0.0]
    for j in tqdm(range(spp * (n_strides + 1)), desc=f"{model} steps", disable=not progress):
        if j % spp == 0:
            x = x + sd * E[j // spp]
        (sol1, sol2), te, xm = _scipy_step(w, x)
        tt, _ = _grid(np.array([t0]), np.array([te]), rate)
        u = tt - t0
        X = np.where((u < w.info.t_min)[:, None], sol1(np.minimum(u, w.info.t_min)).T,
                     sol2(np.maximum(u, w.info.t_min)).T)
        chunks.append(w.view(X, j, legs))
        ts.append(tt)
        t0 += te
        steps.append(t0)
        x = w.impact(xm[None])[0]
    rec = _finish(w, ts, chunks, t0, xm, spp * (n_strides + 1) - 1, np.array(steps), rate=rate,
                  noise=noise, sd=sd, legs=legs, noise_key=[seed, 0, 1])
    return _trim(rec, duration)


def _check_duration(w: _Walker, duration: float, rate: float, spp: int, engine: str) -> None:
    """At least 3 strides, and within the work bounds of ``engine``."""
    from symgait.errors import require_work

    if duration < 3 * spp * w.gait.period:
        raise InputError("duration", duration, f"must cover at least 3 strides "
                         f"({3 * spp * w.gait.period:.4g} time units for {w.info.name})")
    require_work("duration", duration / w.gait.period,
                 MAX_SCIPY_STEPS if engine == "scipy" else MAX_COMPILED_STEPS,
                 f"walker steps of the {engine} engine" + (" (--engine compiled is ~100x faster)"
                                                          if engine == "scipy" else ""),
                 value=duration)
    require_work("duration", duration * rate, MAX_SAMPLES, "samples (duration x rate)",
                 value=duration)


def _trim(rec: WalkerRecording, duration: float) -> WalkerRecording:
    """Cut a recording at its last heel strike of leg 1 not after ``duration``."""
    from dataclasses import replace

    keep = rec.time <= duration + 1e-12
    last = rec.time[keep][-1]
    return replace(rec, time=rec.time[keep], data=rec.data[keep],
                   events=rec.events[rec.events <= last], steps=rec.steps[rec.steps <= last])
