"""Errata of the walkers: published forms and numbers against the derivation.

Examples
--------
>>> [e.equation for e in published_number_errata()][0]
'garcia1998:multipliers_long_gamma0.009'
"""

from __future__ import annotations

from typing import Any


def errata(ds: Any) -> list:
    """Printed (published) forms against the derivation; impact forms on ``phi = 2 theta``."""
    import sympy as sp

    from symgait.symbolic import compare_printed

    th, ph, thd, phd = sp.symbols("theta phi thetadot phidot")
    gamma = sp.Symbol("gamma", real=True)
    out = []
    for pr in ds.printed:
        derived = ds.expr(pr.id)
        on_guard = "impact" in pr.id

        def sample(rng: Any, on_guard: bool = on_guard) -> dict:
            t = rng.uniform(-0.5, 0.5)
            return {th: t, ph: 2 * t if on_guard else rng.uniform(-1, 1),
                    thd: rng.uniform(-1, 1), phd: rng.uniform(-1, 1),
                    gamma: rng.uniform(0, 0.1)}

        e = compare_printed(pr, derived, sample)
        if e is not None:
            out.append(e)
    out.extend(published_number_errata())
    return out


def published_number_errata() -> list:
    """Published multipliers of the simplest walker that are less accurate than printed.

    The numbers are the multipliers at ``gamma = 0.009`` listed with the 1998
    simulation code accompanying Garcia et al. (long-period gait
    ``-0.19120868949940 +/- 0.55633363687106 i``, short-period gait
    ``4.000, 0.459``); ours are recomputed here (AD Jacobian) and confirmed by
    the independent SciPy referee in ``walkers.simplest.scipy_*`` checks.
    """
    from symgait.symbolic import Erratum
    from symgait.walkers import simplest as s
    from symgait.walkers.poincare import find_gait

    long = find_gait("simplest", {"gamma": s.PUBLISHED_GAMMA})
    lam = complex(long.multipliers[0])
    short = find_gait("simplest", {"gamma": s.PUBLISHED_GAMMA}, s.SHORT_GUESS)
    mu = sorted((abs(z) for z in short.multipliers), reverse=True)[:2]
    pe = s.PUBLISHED_EIG
    err = f"{abs(lam - pe):.1e}".replace("e-0", "e-")
    return [
        Erratum(
            equation="garcia1998:multipliers_long_gamma0.009",
            printed=f"{pe.real:.14f} +/- {pe.imag:.14f} i",
            derived=f"{lam.real:.10f} +/- {lam.imag:.10f} i",
            counterexample={"parameters": {"gamma": s.PUBLISHED_GAMMA},
                            "printed_value": [pe.real, pe.imag],
                            "derived_value": [round(lam.real, 10), round(lam.imag, 10)]},
            note="The long-period gait's multipliers are listed with 14 digits but only about "
                 f"two are right (|error| {err}), although the listed fixed point "
                 "agrees with ours to 1e-10. Our value is the eigenvalue of the stride map's "
                 "Jacobian by algorithmic differentiation and agrees to 1e-8 with SciPy DOP853 "
                 "(tol 1e-13) plus central differences; the listed one was probably computed "
                 f"from a coarser finite-difference Jacobian. |lambda| is {abs(lam):.4f}, not "
                 f"{abs(pe):.4f}.",
            extra={"seed": "garcia1998 (simulation code accompanying the paper)"},
        ),
        Erratum(
            equation="garcia1998:multipliers_short_gamma0.009",
            printed=", ".join(f"{v:.3f}" for v in s.PUBLISHED_SHORT_EIG),
            derived=f"{mu[0]:.6f}, {mu[1]:.6f}",
            counterexample={"parameters": {"gamma": s.PUBLISHED_GAMMA},
                            "printed_value": list(s.PUBLISHED_SHORT_EIG),
                            "derived_value": [round(float(mu[0]), 6), round(float(mu[1]), 6)]},
            note="The short-period (unstable) gait's multipliers are listed to three decimals "
                 f"as 4.000 and 0.459; recomputed they are {mu[0]:.4f} and {mu[1]:.4f} (SciPy "
                 "referee agrees to 1e-8), so the third decimal of both is wrong.",
            extra={"seed": "garcia1998 (simulation code accompanying the paper)"},
        ),
    ]
