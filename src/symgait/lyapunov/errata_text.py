"""Statement errata of seed 001, chapters 2, 4 and 5, each with a numeric counter-example.

Decided here: (2.12)-(2.15) and (5.8a) as printed (wrong formulas, not extraction
damage: the damage would have to add the same dot to four formulas, or replace a
``y`` by an ``F``, and either way the printed statement makes every exponent 0),
the "settles after around 15 seconds" remark (a 10 s series), D_3 of Figure 4.3
(infeasible at t = 0) and the recovery of Figure 4.2 (it leaves the constraints).
The numbers are rounded so that ``symgait derive`` writes them byte for byte.

Examples
--------
>>> [e.equation for e in text_errata()][:2]
['yang2007:2.12-2.15', 'yang2007:5.8a']
"""

from __future__ import annotations

import math

import numpy as np

SEED = "001_3a8d4396c689bdcf.txt"


def _erratum(equation: str, printed: str, derived: str, counterexample: dict, note: str):
    from symgait.symbolic import Erratum

    return Erratum(equation=equation, printed=printed, derived=derived,
                   counterexample=counterexample, note=note, extra={"seed": SEED})


def _variational() -> object:
    from scipy.linalg import expm

    from symgait.lyapunov.printed import PRINTED_2_12
    from symgait.lyapunov.qr import qr_spectrum

    A = np.array([[-1.0, 0.5], [0.0, -2.0]])
    derived = qr_spectrum(np.repeat(expm(A * 0.1)[None], 2000, axis=0), step=0.1)
    # as printed: F = d f / d xdot^T = 0 (f(x) = A x has no xdot), so d(dx)'' = 0 and the
    # perturbation grows linearly: after T = 200 s, ln||dx|| / T -> 0 for every direction.
    T = 200.0
    flow = np.array([[1.0, T], [0.0, 1.0]])  # (dx, dxdot) of one component, exact
    printed = math.log(np.linalg.svd(flow, compute_uv=False)[0]) / T
    return _erratum(
        "yang2007:2.12-2.15", PRINTED_2_12,
        r"\delta\dot{x} = F_1(t)\,\delta x,\ F_1 = \partial f_1/\partial x^T (Mueller 1995)",
        {"parameters": {"f(x)": "A x", "A": A.tolist(), "T": T},
         "printed_value": [round(printed, 4), 0.0],
         "derived_value": [round(float(v), 6) for v in derived]},
        "As printed, the perturbation obeys a second-order equation in the velocity "
        "perturbation with the Jacobian of f with respect to xdot. For x' = f(x) that Jacobian "
        "is zero, the perturbation grows linearly and every exponent tends to 0 (here "
        f"ln(sigma_max)/T = {printed:.4f} at T = {T:g} s); the linearisation of (2.8) is "
        "dx' = (df_1/dx^T) dx, whose exponents are the eigenvalues -1, -2 of A.")


def _taylor_map() -> object:
    from symgait.lyapunov.printed import PRINTED_5_8A
    from symgait.lyapunov.qr import qr_spectrum

    a, b, n = 1.4, 0.3, 5000
    x, y = 0.1, 0.1
    jac = np.empty((n, 2, 2))
    for _ in range(200):
        x, y = 1 - a * x * x + y, b * x
    for k in range(n):
        jac[k] = [[-2 * a * x, 1.0], [b, 0.0]]
        x, y = 1 - a * x * x + y, b * x
    derived = qr_spectrum(jac)
    printed = qr_spectrum(np.repeat(np.eye(2)[None], n, axis=0))
    return _erratum(
        "yang2007:5.8a", PRINTED_5_8A,
        r"DF_{\alpha\beta}(n) = \partial F_\alpha / \partial y_\beta (first order, no (2))",
        {"parameters": {"map": "Henon a = 1.4, b = 0.3", "iterations": n},
         "printed_value": [round(float(v), 4) for v in printed],
         "derived_value": [round(float(v), 4) for v in derived]},
        "As printed, the first-order coefficient is the derivative of the map by itself, "
        "dF_a/dF_b = delta_ab: every local Jacobian is the identity and every exponent 0. "
        "The coefficient of (5.7) is the derivative with respect to the embedding coordinate "
        "y_b (the superscript (2) belongs to the second-order term (5.8b) only); with it the "
        "Henon map gives its known 0.42, -1.62.")


def _settling() -> object:
    from symgait.lyapunov.balance_criteria import support_criteria
    from symgait.lyapunov.printed import FIG_5_1
    from symgait.lyapunov.referees_closedloop import closed_loop_referee

    c = support_criteria(math.pi / 36, -0.1, duration=10.0)
    ref = closed_loop_referee(math.pi / 36, -0.1, duration=10.0)
    span = FIG_5_1["samples"] * FIG_5_1["h"]
    return _erratum(
        "yang2007:5.3.settling",
        f"'the biped settles down at the upright position after around "
        f"{FIG_5_1['settles_after_s']:g} seconds' (Figure 5.1: 20,000 samples at h = 5e-4 s)",
        f"the series spans {span:g} s; the run settles (|theta| within 5 % of theta0 for good) "
        f"at {c.settling:.2f} s",
        {"parameters": {"theta0": "pi/36", "thetadot0": -0.1, "h": FIG_5_1["h"]},
         "printed_value": FIG_5_1["settles_after_s"],
         "derived_value": round(c.settling, 2),
         "referee_largest_end_state": float(f"{np.abs(ref.x_end).max():.1e}")},
        f"A 15 s settling cannot be read off a {span:g} s series; the run of Figure 5.1 "
        f"settles at {c.settling:.2f} s (the SciPy referee ends at |theta| < 1e-6 after 10 s), "
        "so the remark most likely lost a decimal point (1.5 s). The sentence also cites "
        "'Figure 4a' for Figure 5.1a (copied from a paper).")


def _d3() -> object:
    from symgait.lyapunov.printed import FIG_4_5
    from symgait.lyapunov.referees_closedloop import closed_loop_referee
    from symgait.standing.bounds import torque_bounds

    th, td = math.radians(FIG_4_5["theta0_deg"]), FIG_4_5["thetadot0"]
    b = torque_bounds([th], [td])
    cr1, cr2 = float(b["thetadot_cr1"][0]), float(b["thetadot_cr2"][0])
    ref = closed_loop_referee(th, td, duration=5.0)
    return _erratum(
        "yang2007:4.6.D3",
        "D_3 = (50 deg, -2.6 rad/s) is a dot of Figure 4.3: negative exponents, stabilised "
        "with a transient of about 1.6 s, the foot-link stationary",
        f"at t = 0 no ankle torque keeps the foot from slipping: |thetadot0| = 2.6 > "
        f"thetadot_cr1(50 deg) = {cr1:.4f} rad/s",
        {"parameters": {"theta0_deg": FIG_4_5["theta0_deg"], "thetadot0": td,
                        "table": "3.3 / 4.1"},
         "printed_value": "converges", "derived_value": f"falls at t = {ref.t_end:g}",
         "thetadot_cr1": round(cr1, 4), "thetadot_cr2": round(cr2, 4),
         "controllable": bool(b["controllable"][0])},
        "With the printed parameters the friction critical velocity at 50 deg (3.11c) is "
        f"{cr1:.3f} rad/s, below the 2.6 rad/s of D_3: the state lies in the uncontrollable "
        "(grey) region of Figure 4.6, where no controller can keep the foot still. Our "
        "controller and the SciPy referee (Newton-Euler constraint lines) both end at t = 0.")


def _fig42() -> object:
    from symgait.lyapunov.printed import FIG_4_2
    from symgait.lyapunov.referees_closedloop import closed_loop_referee
    from symgait.standing.params import StandingParams

    p = StandingParams.table33()
    ref = closed_loop_referee(FIG_4_2["theta0"], FIG_4_2["thetadot0"], duration=8.0)
    small = closed_loop_referee(FIG_4_2["theta0"], FIG_4_2["thetadot0"], duration=8.0,
                                params=p.replace(I=5.0))
    return _erratum(
        "yang2007:4.5.1.fig4_2",
        "from (0 rad, -0.6 rad/s) the switching controller 'oscillates approximately 3 "
        "seconds, and then settles down at the upright position' (Figure 4.2a)",
        f"with Table 4.1 (I = {p.I:g} kg m^2) the run leaves the constraints at "
        f"t = {ref.t_end:.3f} s",
        {"parameters": {"theta0": 0.0, "thetadot0": -0.6, "I": p.I, "Kp": 1e4, "Kd": 2e3},
         "printed_value": "recovers after ~3 s",
         "derived_value": f"{ref.outcome} at t = {ref.t_end:.3f} s",
         "with_I_5": f"{small.outcome}, |x(8 s)| = {float(np.abs(small.x_end).max()):.1e}"},
        "Simulated by our compiled loop and by the SciPy referee alike, the printed model "
        "does not recover from Figure 4.2's initial state: the PD demand saturates, the "
        "pendulum drifts forward and no torque meets every constraint. It recovers for a "
        "small pendulum inertia (I = 5 kg m^2), so the thesis's run used other parameters "
        "than Table 4.1 states (see the report's table of recovery against I).")


def text_errata() -> list:
    """The statement errata of chapters 2, 4 and 5 (see the module notes).

    Returns
    -------
    list of Erratum

    Examples
    --------
    >>> len(text_errata())
    5
    """
    return [_variational(), _taylor_map(), _settling(), _d3(), _fig42()]
