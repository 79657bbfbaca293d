"""Benchmarks of the lyapunov model (run by ``symgait bench``)."""

from __future__ import annotations

import math

import numpy as np

from symgait.bench import median_time, row


def _python_rk4_gs(x0, h, n, kp=10000.0, kd=2000.0):
    """Baseline: a plain Python RK4 loop with Gram-Schmidt on the biped's PD region."""
    from symgait.standing.params import StandingParams

    p = StandingParams.table33()
    M = p.I + p.m * p.r**2
    mgr = p.m * p.g * p.r

    def f(x, q):
        fx = np.array([x[1], (mgr * math.sin(x[0]) - kp * x[0] - kd * x[1]) / M])
        J = np.array([[0.0, 1.0], [(mgr * math.cos(x[0]) - kp) / M, -kd / M]])
        return fx, J @ q

    x = np.array(x0, dtype=float)
    q = np.eye(2)
    s = np.zeros(2)
    for _ in range(n):
        k1 = f(x, q)
        k2 = f(x + h / 2 * k1[0], q + h / 2 * k1[1])
        k3 = f(x + h / 2 * k2[0], q + h / 2 * k2[1])
        k4 = f(x + h * k3[0], q + h * k3[1])
        x = x + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        q = q + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        u1 = q[:, 0]
        n1 = np.linalg.norm(u1)
        u1 = u1 / n1
        v2 = q[:, 1] - (q[:, 1] @ u1) * u1
        n2 = np.linalg.norm(v2)
        q = np.column_stack([u1, v2 / n2])
        s += np.log([n1, n2])
    return s / (n * h)


def _series_rows(quick: bool) -> list[dict]:
    """Default spectrum vs nolds.lyap_e and divergence vs nolds.lyap_r (defaults, same series).

    Both errors (against the exact-Jacobian spectrum of the generating
    system) go beside the times: fields ``ours_error`` / ``baseline_error``
    and the ``note`` of the text table.
    """
    from symgait.lyapunov.divergence import divergence
    from symgait.lyapunov.referees import nolds_lyap_e, nolds_lyap_r, truth_spectrum
    from symgait.lyapunov.systems import SYSTEMS
    from symgait.lyapunov.timeseries import series_spectrum
    from symgait.lyapunov.validation import spectrum_errors

    rows = []
    for name in ("henon", "lorenz"):
        s = SYSTEMS[name]
        x = s.series(5000)
        truth = truth_spectrum(s)
        res = series_spectrum(x, dt=s.dt)
        t_ours = median_time(lambda x=x, s=s: series_spectrum(x, dt=s.dt), repeats=3)
        t_nolds = median_time(lambda x=x: nolds_lyap_e(x), repeats=1)
        ne = [v / s.dt for v in nolds_lyap_e(x)]
        eo = spectrum_errors([float(v) for v in res.exponents], truth, s.kind, s.dim)
        en = spectrum_errors(ne, truth, s.kind, s.dim)
        second = "negative" if s.kind == "map" else "zero"
        note = (f"lambda_1 err ours {100 * eo['lambda1']:.1f} %, nolds {100 * en['lambda1']:.1f}"
                f" %; {second} ours {100 * eo[second]:.1f} %, nolds {100 * en[second]:.1f} %")
        rows.append(row(f"lyapunov series spectrum {name} 5000, defaults", t_ours,
                        "nolds.lyap_e (its defaults, same series)", t_nolds,
                        ours_error={"lambda1": eo["lambda1"], second: eo[second],
                                    "spurious": eo["spurious"]},
                        baseline_error={"lambda1": en["lambda1"], second: en[second],
                                        "spurious": en["spurious"]},
                        ours_exponents=[float(v) for v in res.exponents], nolds_exponents=ne,
                        truth=truth, note=note))
        d = divergence(x, dt=s.dt)
        t_div = median_time(lambda x=x, s=s: divergence(x, dt=s.dt), repeats=3)
        t_r = median_time(lambda x=x: nolds_lyap_r(x), repeats=1)
        nr = nolds_lyap_r(x) / s.dt
        e_ours = abs(d.rosenstein_exponent - truth[0]) / truth[0]
        e_k = abs(d.kantz_exponent - truth[0]) / truth[0]
        e_n = abs(nr - truth[0]) / truth[0]
        rows.append(row(f"lyapunov divergence {name} 5000, defaults", t_div,
                        "nolds.lyap_r (its defaults, same series)", t_r,
                        ours_error={"rosenstein": e_ours, "kantz": e_k},
                        baseline_error={"lambda1": e_n},
                        note=f"lambda_1 err ours {100 * e_ours:.1f} % (Kantz {100 * e_k:.1f} %)"
                        f", nolds {100 * e_n:.1f} %"))
    rows.append(_million_row(quick))
    return rows


def _million_row(quick: bool) -> dict:
    """``lyapunov series`` on 10^6 samples (CLI: read, choose, spectrum): time and peak memory."""
    import os
    import tempfile

    from symgait.bench import measure_command
    from symgait.lyapunov.systems import SYSTEMS

    n = 100_000 if quick else 1_000_000
    x = SYSTEMS["henon"].series(n)
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, "x.csv")
        np.savetxt(src, x, fmt="%.17g", header="x", comments="")
        t, peak = measure_command(["lyapunov", "series", src, "--json"])
    return row(f"lyapunov series CLI on {n} samples (bounded work: 2e4 maps, 2e5 samples)", t,
               "goal 5 s (issue 15: a few seconds, < 500 MB)", 5.0, peak_mb=peak, samples=n,
               goal_peak_mb=500.0, note=f"peak {peak:.0f} MB")


def run(quick: bool) -> list[dict]:
    from symgait.lyapunov.controller import simulate

    rows = []
    T = 10.0 if quick else 100.0
    h = 5e-4
    x0 = (0.02, -0.1)
    n_base = int(round((2.0 if quick else 10.0) / h))
    # fairness: from x0 the run never leaves the PD region (no switch, no event), so the
    # baseline's PD field is the same field; same step, same RK4 of state + frame, same
    # Gram-Schmidt: the exponents agree to round-off
    same = simulate(*x0, duration=n_base * h, record=False)
    lam_base = _python_rk4_gs(x0, h, n_base)
    assert same.n_switches == 0 and not same.events
    agree = float(np.max(np.abs(same.exponents - np.sort(lam_base)[::-1])
                         / np.abs(lam_base).min()))
    assert agree < 1e-9, f"baseline and ours disagree ({agree:.2g}): not the same computation"
    ours = median_time(lambda: simulate(*x0, duration=T, record=False), repeats=5)
    base = median_time(lambda: _python_rk4_gs(x0, h, n_base), repeats=1)
    rows.append(row(f"lyapunov model spectrum {T:g} s, h=5e-4", ours,
                    "python RK4 + Gram-Schmidt loop (same field, step)",
                    base * (T / (n_base * h)), baseline_extrapolated_from_s=n_base * h,
                    exponents_rel_diff=agree))
    simulate(*x0, duration=1.0, record=False, scheme="nsfd")
    ours_nsfd = median_time(lambda: simulate(*x0, duration=T, record=False, scheme="nsfd"),
                            repeats=5)
    rows.append(row(f"lyapunov model spectrum {T:g} s, h=5e-4, NSFD scheme", ours_nsfd,
                    "python RK4 + Gram-Schmidt loop (RK4, not NSFD: a scheme-for-scheme "
                    "baseline does not exist)", base * (T / (n_base * h))))
    rows += _series_rows(quick)
    from symgait.lyapunov.region import stability_region

    dth, dtd = (10.0, 0.25) if quick else (5.0, 0.1)
    t_grid = median_time(lambda: stability_region(dth, dtd, duration=10.0, progress=False,
                                                  workers=2), repeats=1)
    rows.append(row(f"lyapunov stability grid {dth:g} deg x {dtd:g} rad/s, 10 s, 2 procs",
                    t_grid, "goal 30 s", 30.0))
    return rows
