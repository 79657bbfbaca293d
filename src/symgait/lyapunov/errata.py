"""Errata of the lyapunov model: printed forms against the derivation, and two others.

Examples
--------
>>> from symgait.lyapunov.errata import errata
>>> callable(errata)
True
"""

from __future__ import annotations

import math
from typing import Any

from symgait.lyapunov.linearisation import THESIS_EXPONENTS, upright_eigenvalues


def _sampler(ds: Any):
    import numpy as np

    def sample(rng: np.random.Generator) -> dict:
        from symgait.standing import symbols as S

        out = {}
        for e in list(ds.equations) + list(ds.printed):
            for s in e.expr.free_symbols:
                out.setdefault(s, None)
        vals = {}
        base = {S.m: 77.68, S.m_f: 2.32, S.g: 9.8, S.r: 1.02, S.I: 18.93, S.a: 0.05,
                S.b: 0.07, S.L_f: 0.27, S.mu: 0.5, S.c: 0.085}
        for s in sorted(out, key=str):  # a fixed order: the draws are reproducible
            name = str(s)
            if s in base:
                vals[s] = base[s] * rng.uniform(0.7, 1.3)
            elif name in ("d_E", "N_Tay"):
                vals[s] = int(rng.integers(1, 7))
            else:
                vals[s] = rng.uniform(-1.5, 1.5)
        return vals

    return sample


def errata(ds: Any) -> list:
    """Printed versus derived, plus the errata that are not formulas.

    Parameters
    ----------
    ds : DerivationSet
        The lyapunov derivation set (its ``printed`` transcriptions and ``expr``).

    Returns
    -------
    list of Erratum
        The printed formulas that differ from the derivation (each with a numeric
        counter-example), then (2.7), the exponents' unit (4.5.2) and the text errata.
    """
    import numpy as np
    import sympy as sp

    from symgait.symbolic import Erratum, compare_printed

    out = []
    sample = _sampler(ds)
    for pr in ds.printed:
        derived = ds.expr(pr.derived_name or pr.id)
        expr = pr.expr.doit() if isinstance(pr.expr, sp.Basic) else pr.expr
        free = expr.free_symbols | derived.free_symbols

        def sub_sample(rng, free=free):
            return {k: v for k, v in sample(rng).items() if k in free}

        e = compare_printed(type(pr)(pr.id, pr.latex, expr, pr.note, pr.seed), derived,
                            sub_sample)
        if e is not None:
            out.append(e)
    J = np.diag([2.0, 0.5])
    out.append(Erratum(
        equation="yang2007:2.7",
        printed="lambda_i = 1/(K h) sum_k ln ||u_i^(k)||",
        derived="lambda_i = 1/(K h) sum_k ln ||v_i^(k)|| (norms before normalisation, = R_ii)",
        counterexample={"parameters": {"J": J.tolist(), "K": 1, "h": 1.0},
                        "printed_value": [0.0, 0.0],
                        "derived_value": [math.log(2.0), math.log(0.5)]},
        note="(2.7) takes the logarithm of the norms of the orthonormalised vectors u_i, which "
        "are 1 by construction (every exponent would be 0); the norms are those of the "
        "orthogonalised vectors v_i of (2.6) before normalisation, i.e. the diagonal of R.",
        extra={"seed": "001_3a8d4396c689bdcf.txt"}))
    lam = upright_eigenvalues()
    ln2 = math.log(2.0)
    out.append(Erratum(
        equation="yang2007:4.5.2",
        printed=f"lambda_1 = {THESIS_EXPONENTS[0]}, lambda_2 = {THESIS_EXPONENTS[1]} (per second)",
        derived=f"lambda = {lam[0]:.4f}, {lam[1]:.4f} per second (natural log) = "
        f"{lam[0] / ln2:.4f}, {lam[1] / ln2:.4f} bits per second",
        counterexample={"parameters": {"Kp": 10000.0, "Kd": 2000.0, "I": _default_I()},
                        "printed_value": list(THESIS_EXPONENTS),
                        "derived_value": [float(v) for v in lam]},
        note="The printed exponents cannot be natural-log rates of the printed model for any "
        "I: at upright lambda_1 lambda_2 / (lambda_1 + lambda_2) = -(K_p - m g r)/K_d = "
        f"{-(10000 - 77.68 * 9.8 * 1.02) / 2000:.4f} independently of I, while the printed "
        f"values give {THESIS_EXPONENTS[0] * THESIS_EXPONENTS[1] / sum(THESIS_EXPONENTS):.4f}. "
        "They are base-2 rates (bits per second, the unit of Wolf et al. 1985): multiplied "
        "by ln 2 they match the closed-form eigenvalues to 1-3%, and the 100 s model-based "
        "run from (pi/36, -0.1 rad/s) averaged from t = 0 (transient included) gives them "
        "to about 2% (see `symgait check --model lyapunov`).",
        extra={"seed": "001_3a8d4396c689bdcf.txt"}))
    from symgait.lyapunov.errata_text import text_errata

    return out + text_errata()


def _default_I() -> float:
    from symgait.standing.params import StandingParams

    return float(StandingParams.table33().I)
