"""Synthetic centre-of-mass and foot tracks of Hof's walking model with known b_z and k.

The inverted pendulum of seed 002, ``x'' = omega^2 (x - u)`` in both directions
with the centre of pressure ``u`` at the stance foot, steps of fixed duration
``T``, and at each heel strike the new foot placed by a controller from the
extrapolated centre of mass ``xi = x + xdot/omega`` just before it (inertial
coordinates; ``s = +-1`` the side the new foot goes to, alternating):

* sagittal, constant offset (2.16a): ``U_x = xi_x - b_x``;
* lateral, constant offset (2.16b): ``U_z = xi_z + s b_z``;
* lateral, positional (2.19): ``U_z = xi_z + k (xi_z - z_c) + s b_z`` with the target
  line ``z_c`` fixed in the inertial frame (its update (2.20) is the change of frame),

plus foot-placement noise N(0, process_noise^2) in both directions (the
step-to-step variability that makes ``k`` identifiable).  So the lateral
margin of stability at heel strike ``n`` is ``s (U_z - xi_z) = b_z + k s (xi_z -
z_c) + noise`` exactly.  The motion starts at the fixed point of the
controller's step map (:func:`symgait.walking.maps.step_map`).  The swing foot
moves from its last footprint to the next one during
the step (position fraction ``r^2 (2 - r)`` of the step time ``r``: it
lifts off at rest and lands at three quarters of its peak speed, an abrupt
stop at contact as a heel's); the stance foot is still.  Measurement noise is added to every sample.

Examples
--------
>>> tr = hof_tracks(10.0, 100.0, seed=1)
>>> tr.names
('com_x', 'com_z', 'left_x', 'left_z', 'right_x', 'right_z')
>>> len(tr.events), tr.b_z, tr.k
(19, 0.0078, 0.101)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from symgait.errors import InputError, require_choice, require_nonnegative, require_positive

if TYPE_CHECKING:
    from symgait.walking.params import WalkingParams

#: Default foot-placement noise SD (m).
PROCESS_NOISE = 0.005


@dataclass(frozen=True)
class HofTracks:
    """CoM and foot tracks with their heel strikes and the parameters that made them.

    Attributes
    ----------
    time : numpy.ndarray, shape (n,)
        Sample times (s).
    data : numpy.ndarray, shape (n, 6)
        ``com_x, com_z, left_x, left_z, right_x, right_z`` (m).
    names : tuple of str
        Column names.
    events : numpy.ndarray
        Heel strikes (s), both feet.
    feet : numpy.ndarray
        Striking foot at each event (0 left, 1 right).
    controller : str
        ``"offset"`` or ``"positional"``.
    b_z, k, b_x, omega, T, z_c : float
        Model parameters.
    process_noise, noise : float
        Foot-placement and measurement noise SDs (m).
    """

    time: np.ndarray
    data: np.ndarray
    names: tuple
    events: np.ndarray
    feet: np.ndarray
    controller: str
    b_z: float
    k: float
    b_x: float
    omega: float
    T: float
    z_c: float
    process_noise: float
    noise: float

    def truth(self) -> dict:
        """Parameters, the leg length ``g / omega^2`` (g = 9.81) and the closed-form basin."""
        from symgait.walking.basins import basin
        from symgait.walking.params import WalkingParams

        p = WalkingParams(omega=self.omega, T=self.T, b_z=self.b_z, k=self.k)
        return {"model": "hof", "controller": self.controller, "b_z": self.b_z, "k": self.k,
                "b_x": self.b_x, "omega": self.omega, "T": self.T,
                "leg_length": 9.81 / self.omega**2, "z_c": self.z_c,
                "process_noise": self.process_noise, "noise": self.noise,
                "basin": basin(self.controller, p), "columns": list(self.names),
                "events": "heel strikes of both feet (foot: 0 left, 1 right)"}


#: Most steps of one recording (a Python loop over steps, ~20 us each).
MAX_STEPS = 200_000
#: Most samples of one recording (about 1 GB of float64 columns).
MAX_SAMPLES = 2e7


def _flow(omega: float, t: np.ndarray, x0: float, v0: float, u: float) -> tuple[np.ndarray, ...]:
    c, s = np.cosh(omega * t), np.sinh(omega * t)
    return u + c * (x0 - u) + s * v0 / omega, omega * s * (x0 - u) + c * v0


def _walk(p: WalkingParams, controller: str, n_steps: int, sd: float, z_c: float,
          rng: np.random.Generator) -> list[tuple]:
    """Steps ``(t0, Ux, Uz, X, Vx, Z, Vz, stance foot)`` from the fixed point, noisy placements."""
    from symgait.walking.maps import step_map

    sag = step_map("offset", p).fixed_point()
    lat = step_map(controller, p).fixed_point()
    s = 1.0
    Ux, Uz = 0.0, 0.0
    X, Vx = Ux + sag[0], sag[1]
    Z, Vz = Uz + s * lat[-3 if controller == "positional" else 2], \
        s * lat[-2 if controller == "positional" else 3]
    if controller == "positional":  # the local target z_c+ = s (z_c - U_z) at the fixed point
        Uz = z_c - s * lat[2]
        Z, Vz = Uz + s * lat[0], s * lat[1]
    steps = []
    stance = 1
    for n in range(n_steps):
        steps.append((n * p.T, Ux, Uz, X, Vx, Z, Vz, stance))
        X, Vx = _flow(p.omega, np.array(p.T), X, Vx, Ux)
        Z, Vz = _flow(p.omega, np.array(p.T), Z, Vz, Uz)
        xi_x, xi_z = X + Vx / p.omega, Z + Vz / p.omega
        Ux = float(xi_x - p.b_x + sd * rng.standard_normal())
        Uz = float(xi_z + p.k * (xi_z - z_c) * (controller == "positional") + s * p.b_z
                   + sd * rng.standard_normal())
        s = -s
        stance = 1 - stance
    return steps


def _span(t: np.ndarray, a: float, b: float) -> slice:
    """Samples with ``a <= t < b`` (``t`` sorted; 1e-12 s tolerance as before)."""
    return slice(int(np.searchsorted(t, a - 1e-12, side="left")),
                 int(np.searchsorted(t, b - 1e-12, side="left")))


def _com_samples(p: WalkingParams, t: np.ndarray, steps: list[tuple]) -> np.ndarray:
    """CoM ``(x, z)`` at times ``t``: the pendulum flow about each step's foot."""
    out = np.empty((len(t), 2))
    for n, (t0, ux, uz, x0, vx0, z0, vz0, _) in enumerate(steps):
        sel = _span(t, t0, t0 + p.T if n < len(steps) - 1 else np.inf)
        tau = t[sel] - t0
        out[sel, 0] = _flow(p.omega, tau, x0, vx0, ux)[0]
        out[sel, 1] = _flow(p.omega, tau, z0, vz0, uz)[0]
    return out


def _foot_samples(p: WalkingParams, t: np.ndarray, steps: list[tuple]) -> np.ndarray:
    """Feet ``(left x, z, right x, z)`` at times ``t``: held on their prints, swung between."""
    # footprints (time placed, x, z); foot 1 stands first, foot 0 swings from its last print,
    # one stride behind its first placement (the fixed point: step length b_x (e^{omega T} - 1))
    first = steps[1]
    prints = {0: [(-np.inf, first[1] - 2 * p.b_x * (p.E - 1), first[2])],
              1: [(-np.inf, steps[0][1], steps[0][2])]}
    for t0, ux, uz, *_rest, foot in steps[1:]:
        prints[foot].append((t0, ux, uz))
    out = np.empty((len(t), 4))
    for foot in (0, 1):
        pr = prints[foot]
        cx, cz = 2 * foot, 1 + 2 * foot
        for (ta, xa, za), (tb, xb, zb) in zip(pr[:-1], pr[1:], strict=True):
            swing_start = tb - p.T
            hold = _span(t, ta + 1e-12, swing_start + 1e-12)
            out[hold, cx], out[hold, cz] = xa, za
            sw = _span(t, swing_start + 1e-12, tb + 1e-12)
            r = (t[sw] - swing_start) / p.T
            m = r * r * (2 - r)                  # lifts off at rest, lands at 3/4 of peak speed
            out[sw, cx], out[sw, cz] = xa + m * (xb - xa), za + m * (zb - za)
        last = _span(t, pr[-1][0] + 1e-12, np.inf)
        out[last, cx], out[last, cz] = pr[-1][1], pr[-1][2]
    return out


def hof_tracks(duration: float, rate: float, noise: float = 0.0, *,
               controller: str = "positional", b_z: float | None = None, k: float | None = None,
               b_x: float | None = None, omega: float | None = None, T: float | None = None,  # noqa: N803
               process_noise: float | None = None, z_c: float = 0.0, seed: int = 0) -> HofTracks:
    """Sampled tracks of Hof's model walking under ``controller`` (see the module notes).

    Parameters
    ----------
    duration : float
        Length (s); whole steps.
    rate : float
        Samples per second.
    noise : float
        Measurement-noise SD (m).
    controller : {"offset", "positional"}
        Lateral foot-placement rule (sagittal: constant offset).
    b_z, k, b_x, omega, T : float, optional
        Lateral offset (m), positional gain, sagittal offset (m), natural frequency
        (1/s), step time (s); defaults: seed 002's values
        (:mod:`symgait.walking.params`; ``k = 0`` for the offset controller).
    process_noise : float, optional
        Foot-placement noise SD (m), default 0.005.
    z_c : float
        Lateral target line (m).
    seed : int
        Seed.

    Returns
    -------
    HofTracks

    Examples
    --------
    >>> tr = hof_tracks(2.0, 50.0, controller="offset", process_noise=0.0)
    >>> i = np.searchsorted(tr.time, tr.events[2])
    >>> bool(abs(tr.data[i, 1]) < 0.2)
    True
    """
    from symgait.errors import require_int, require_work
    from symgait.walking.params import WalkingParams

    require_choice("controller", controller, ("offset", "positional"))
    k = (0.0 if controller == "offset" else None) if k is None else k
    p = WalkingParams(**{key: v for key, v in (("b_z", b_z), ("k", k), ("b_x", b_x),
                                                ("omega", omega), ("T", T)) if v is not None})
    duration = require_positive("duration", duration)
    rate = require_positive("rate", rate)
    noise = require_nonnegative("noise", noise)
    sd = require_nonnegative("process_noise", PROCESS_NOISE if process_noise is None
                             else process_noise)
    seed = require_int("seed", seed, 0, 2**32 - 1)
    n_steps = int(np.floor(duration / p.T + 1e-9))
    if n_steps < 4:
        raise InputError("duration", duration, f"must cover at least 4 steps of T = {p.T} s")
    if rate * p.T < 4:
        raise InputError("rate", rate, f"must give at least 4 samples per step of T = {p.T} s "
                         f"(rate >= {4 / p.T:.4g})")
    for name, v in (("noise", noise), ("process_noise", sd)):
        if v > 1.0:
            raise InputError(name, v, "must be at most 1 m (noise SD)")
    require_work("duration", n_steps, MAX_STEPS, "steps", value=duration)
    require_work("duration", duration * rate, MAX_SAMPLES, "samples (duration x rate)",
                 value=duration)
    rng = np.random.default_rng(seed)
    steps = _walk(p, controller, n_steps, sd, z_c, rng)
    t = np.arange(int(np.floor(n_steps * p.T * rate + 1e-9)) + 1) / rate
    out = np.empty((len(t), 6))
    out[:, :2] = _com_samples(p, t, steps)
    out[:, 2:] = _foot_samples(p, t, steps)
    out += noise * rng.standard_normal(out.shape)
    events = np.array([st[0] for st in steps[1:]])
    feet = np.array([st[7] for st in steps[1:]], dtype=float)
    return HofTracks(t, out, ("com_x", "com_z", "left_x", "left_z", "right_x", "right_z"),
                     events, feet, controller, float(p.b_z), float(p.k), float(p.b_x),
                     float(p.omega), float(p.T), float(z_c), float(sd), float(noise))
