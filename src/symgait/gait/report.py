"""The gait section of the reproduction report: a walker recording, the real one, placement.

Examples
--------
>>> callable(report_section)
True
"""

from __future__ import annotations

from pathlib import Path

import numpy as np


def report_section(outdir: Path, full: bool) -> str:
    """Markdown; writes ``gait_walker_fm.png``, ``gait_real_fm.png``, ``gait_placement.png``.

    Parameters
    ----------
    outdir : pathlib.Path
        Report folder; created if missing. The three PNGs are written into it.
    full : bool
        Full mode: a 100-stride synthetic recording instead of 60.

    Returns
    -------
    str
        Markdown of the gait section of the ``symgait reproduce`` report.
    """
    from symgait.gait.figures import plot_max_modulus, plot_placement
    from symgait.gait.interval_coverage import DESIGNS, walker_recording_states
    from symgait.gait.phasewise import phase_multipliers
    from symgait.gait.pipeline import prepare
    from symgait.gait.placement import fit_recording
    from symgait.gait.realdata import example_events, example_recording
    from symgait.gait.recording import Recording
    from symgait.walkers.record import record_batch
    from symgait.walking.tracks import hof_tracks

    outdir.mkdir(parents=True, exist_ok=True)
    c = DESIGNS["compass4d"]
    lines = ["## gait: from a recording to stability numbers", ""]
    r = record_batch("compass", 100 if full else 60, c["rate"], c["noise"],
                     process_noise=c["process_noise"], seed=1)[0]
    res = phase_multipliers(walker_recording_states(r, "0:100:5"), n_boot=300)
    truth = float(np.max(np.abs(r.stride_multipliers)))
    plot_max_modulus(res, outdir / "gait_walker_fm.png", truth=truth,
                     title=f"compass walker recording, {res.n_strides} strides")
    inside = np.mean((res.max_abs_interval[:, 0] <= truth) & (truth <= res.max_abs_interval[:, 1]))
    lines += [f"Synthetic compass recording ({res.n_strides} heel-strike-to-heel-strike strides, "
              f"state = the walker's 4 coordinates with measurement noise {c['noise']}): "
              f"largest modulus against phase, exact {truth:.4f}; the 95% bias-corrected "
              f"interval holds it at {100 * inside:.0f}% of the 21 phases (the phases share one "
              "recording, so this is not a coverage rate; `gait.floquet.coverage.*` and "
              "`gait.floquet.undercoverage.*` are).",
              "", "![walker](gait_walker_fm.png)", ""]
    sd = prepare(example_recording(), events=example_events())
    rr = phase_multipliers(sd.states, n_boot=500)
    plot_max_modulus(rr, outdir / "gait_real_fm.png",
                     title=f"real lumbar accelerometry (gaitpy demo), {rr.n_strides} strides")
    lines += [f"Real recording bundled with the package (lower-back accelerometer, gaitpy demo, "
              f"MIT; {rr.n_strides} strides, 3 channels): median largest modulus "
              f"{float(np.median(rr.max_abs)):.3f} over the 11 default phases, intervals "
              f"{float(np.min(rr.max_abs_interval[:, 0])):.3f} to "
              f"{float(np.max(rr.max_abs_interval[:, 1])):.3f}.  Warnings: "
              + " ".join(rr.warnings), "", "![real](gait_real_fm.png)", ""]
    tr = hof_tracks(100.0, 100.0, 1e-5, seed=4)
    f = fit_recording(Recording(tr.time, tr.data, tr.names), com="com_x,com_z",
                      foot="left_x,left_z,right_x,right_z", leg_length=9.81 / tr.omega**2)
    plot_placement(f, outdir / "gait_placement.png")
    p = f.positional
    lines += [f"Hof tracks (positional controller, b_z = {tr.b_z}, k = {tr.k}, 200 steps, "
              f"heel strikes detected on the feet): fitted b_z = {p.b_z:.5f} "
              f"[{p.b_z_interval[0]:.5f}, {p.b_z_interval[1]:.5f}], k = {p.k:.4f} "
              f"[{p.k_interval[0]:.4f}, {p.k_interval[1]:.4f}]; better fit: {f.better} "
              f"(BIC {p.bic:.1f} vs offset {f.offset.bic:.1f}); recorded post-strike states in "
              f"the basin: {f.recoverable_fraction}.", "", "![placement](gait_placement.png)", ""]
    return "\n".join(lines)
