"""Plug-in of the walkers: simplest walker and compass gait with exact Floquet multipliers.

Examples
--------
>>> from symgait.walkers import model
>>> model.NAME, model.CHECK_MODULES[0]
('walkers', 'symgait.walkers.checks')
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

NAME = "walkers"
DERIVATION_MODULES = (
    "symgait.walkers.mechanics",
    "symgait.walkers.simplest",
    "symgait.walkers.compass",
    "symgait.walkers.printed",
)
CHECK_MODULES = ("symgait.walkers.checks", "symgait.walkers.checks_fivelink",
                 "symgait.walkers.checks_basin")

_NOTES = """\
Walkers whose Floquet multipliers are known exactly (issue 6).  Swing dynamics
`M(q) qdd + C(q, qd) + G(q) = B u` (seed 000, App. 2.1) by Lagrange's equations
from `sympy.physics.mechanics`; heel-strike maps from conservation of angular
momentum (whole walker about the new contact point, trailing leg about the hip)
followed by the relabelling of the legs.  The simplest walker (Garcia et al.
1998) is the limit of vanishing foot mass of the point-mass compass, taken term
by term (time in units of sqrt(l/g)).  The compass gait has finite leg masses
(Goswami et al. 1996, 1997).  State vectors are `x = (q, qdot)`.  The stride
map, its Jacobian and multipliers are computed in `symgait.walkers.poincare`."""


def _model_equations(ds_key: str, src: str, d: dict[str, Any], title: str) -> tuple[list, list]:
    import sympy as sp

    from symgait.symbolic import Equation, FunctionSpec

    q, qd = d["q"], d["qd"]
    x = tuple(q) + tuple(qd)
    p = tuple(d["params"])
    qdd = sp.Matrix([sp.Symbol(f"{s}ddot") for s in q])
    eqs = [
        Equation(f"{src}:M", f"{ds_key}_M", d["M"], f"{title}: mass matrix M(q)", lhs="M(q)",
                 derived_from=("khazenifard2017:A2.1",)),
        Equation(f"{src}:C", f"{ds_key}_C", d["C"], f"{title}: velocity terms C(q, qd)",
                 lhs=r"C(q, \dot q)"),
        Equation(f"{src}:G", f"{ds_key}_G", d["G"], f"{title}: gravity terms G(q)", lhs="G(q)"),
        Equation(f"{src}:eom", f"{ds_key}_eom",
                 sp.Eq(d["M"] * qdd + d["C"] + d["G"], sp.zeros(len(q), 1)),
                 f"{title}: swing-phase equations of motion (App. 2.1 form, B u = 0: passive)",
                 derived_from=(f"{src}:M", f"{src}:C", f"{src}:G")),
        Equation(f"{src}:xdot", f"{ds_key}_xdot", sp.Matrix(d["xdot"]),
                 f"{title}: first-order form xdot = f(x) (App. 2.2 with u = 0)", lhs=r"\dot x",
                 derived_from=(f"{src}:eom",)),
        Equation(f"{src}:foot_height", f"{ds_key}_foot_height", d["foot_height"],
                 f"{title}: swing-foot height above the slope (normal to it)", lhs="y_f"),
        Equation(f"{src}:heelstrike", f"{ds_key}_heelstrike", d["guard"],
                 f"{title}: heel-strike factor of the foot height (zero at heel strike)",
                 lhs="g(x)", derived_from=(f"{src}:foot_height",)),
        Equation(f"{src}:impact_q", f"{ds_key}_impact_q", sp.Matrix(d["qplus"]),
                 f"{title}: coordinates after heel strike (relabelling of the legs)", lhs="q^+"),
        Equation(f"{src}:impact_qdot", f"{ds_key}_impact_qdot", sp.Matrix(d["qdplus"]),
                 f"{title}: velocities after heel strike (angular momentum conservation; "
                 "App. 2.3)", lhs=r"\dot q^+",
                 assumptions=("plastic impact at the swing foot", "trailing foot leaves the ground "
                              "without impulse"),
                 derived_from=("khazenifard2017:A2.3",)),
    ]
    xplus = tuple(d["qplus"]) + tuple(d["qdplus"])
    fns = [
        FunctionSpec(f"walkers_{ds_key}_dynamics", (("x", x), ("p", p)),
                     (("xdot", tuple(d["xdot"])),), jacobians=(("xdot", "x"),),
                     description=f"{title}: swing dynamics xdot = f(x, p)"),
        FunctionSpec(f"walkers_{ds_key}_impact", (("x", x), ("p", p)),
                     (("xplus", xplus),), jacobians=(("xplus", "x"),),
                     description=f"{title}: heel-strike map x+ = Delta(x-)"),
        FunctionSpec(f"walkers_{ds_key}_guard", (("x", x), ("p", p)),
                     (("g", (d["guard"], d["accept"], d["fall"])),),
                     description=f"{title}: (heel-strike factor, must be < 0 at strike, "
                     "hip height > 0)"),
    ]
    return eqs, fns


def derive() -> Any:
    """The walkers' derivation set (SymPy only; cached by :mod:`symgait.models`)."""
    from symgait.symbolic import DerivationSet
    from symgait.walkers import compass, simplest
    from symgait.walkers.printed import printed_forms

    e1, f1 = _model_equations("simplest", "garcia1998", simplest.derive(), "simplest walker")
    e2, f2 = _model_equations("compass", "goswami1996", compass.derive(), "compass gait")
    import sympy as sp

    xd = e1[4].expr
    frm = ("garcia1998:xdot",)
    e1.insert(5, _eq("garcia1998:eom_stance", "simplest_thetaddot", xd[2],
                     "simplest walker: stance-leg acceleration", r"\ddot\theta", frm))
    e1.insert(6, _eq("garcia1998:eom_swing", "simplest_phiddot", xd[3],
                     "simplest walker: swing-leg acceleration", r"\ddot\phi", frm))
    qp = e1[-2].expr
    qdp = e1[-1].expr
    th, ph = sp.symbols("theta phi")
    for lab, expr, lhs in (("impact_theta", qp[0], r"\theta^+"), ("impact_phi", qp[1], r"\phi^+"),
                           ("impact_thetadot", qdp[0], r"\dot\theta^+"),
                           ("impact_phidot", qdp[1], r"\dot\phi^+")):
        e1.append(_eq(f"garcia1998:{lab}", f"simplest_{lab}", expr,
                      f"simplest walker: {lab.replace('_', ' ')} (general form; the paper states "
                      "it on phi = 2 theta)", lhs,
                      ("garcia1998:impact_q", "garcia1998:impact_qdot")))
    return DerivationSet(NAME, "Walkers: simplest walker and compass gait", e1 + e2,
                         printed=printed_forms(), functions=f1 + f2, notes=_NOTES)


def _eq(id_: str, name: str, expr: Any, desc: str, lhs: str, frm: tuple[str, ...]) -> Any:
    from symgait.symbolic import Equation

    return Equation(id_, name, expr, desc, lhs=lhs, derived_from=frm)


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


def extra_files(ds: Any) -> dict[str, str]:
    """C of each walker's compiled stride, for ``derivations/walkers/c/``.

    The pieces of :mod:`symgait.walkers.compiled` and the hand-written driver
    (the passive walkers' dynamics, impact and guard come from their function
    specifications, which the derivation writes itself).

    See ``docs/walkers.md`` ("Generated C") for how to call it.
    """
    from symgait.walkers.compiled import SPEC_PIECES, build_sources
    from symgait.walkers.stridemap import MODELS

    files: dict[str, str] = {}
    for m in MODELS:
        skip = set() if m == "fivelink" else {f"walkers_{m}_{k}.{e}" for k in SPEC_PIECES
                                               for e in ("c", "h")}
        files.update({f"c/{name}": text for name, text in build_sources(m, ds).items()
                      if name not in skip})
    return dict(sorted(files.items()))


def report_section(outdir: Path, full: bool) -> str:
    """Markdown for the reproduction report, with the gait and multiplier figures."""
    from symgait.walkers.figures import report_markdown

    return report_markdown(Path(outdir), full)


def add_cli(subparsers: Any) -> None:
    """Register ``symgait walker ...``."""
    from symgait.walkers.cli import add_cli as _add

    _add(subparsers)
