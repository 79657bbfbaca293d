"""The walkers' derivation (SymPy only): simplest walker, compass gait, five-link biped.

Every equation is found by its id, never by its position in a list.

Examples
--------
>>> DERIVATION_MODULES[0]
'symgait.walkers.mechanics'
"""

from __future__ import annotations

from typing import Any

NAME = "walkers"
#: The modules whose source produces the derivation (its cache key).
DERIVATION_MODULES = (
    "symgait.walkers.mechanics",
    "symgait.walkers.simplest",
    "symgait.walkers.compass",
    "symgait.walkers.fivelink",
    "symgait.walkers.printed",
    "symgait.walkers.derive",
)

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


def model_equations(ds_key: str, src: str, d: dict[str, Any], title: str) -> tuple[list, list]:
    """Equations and function specifications of one passive walker from its ``derive()`` dict.

    Parameters
    ----------
    ds_key : str
        Model key in names (``"simplest"``, ``"compass"``).
    src : str
        Equation-id prefix.
    d : dict
        The model's ``derive()`` dict (``q``, ``qd``, ``params``, ``M``, ``C``,
        ``G``, ``xdot``, ``foot_height``, ``guard``, ``accept``, ``fall``,
        ``qplus``, ``qdplus``).
    title : str
        Human-readable model name for the descriptions.

    Returns
    -------
    equations : list of Equation
        ``M``, ``C``, ``G``, ``eom``, ``xdot``, ``foot_height``, ``heelstrike``,
        ``impact_q``, ``impact_qdot`` (ids ``<src>:<name>``).
    functions : list of FunctionSpec
        ``walkers_<ds_key>_dynamics``, ``_impact``, ``_guard``.
    """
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
    """The walkers' derivation set (SymPy only; cached by :mod:`symgait.models`).

    Returns
    -------
    DerivationSet
        The simplest walker's, the compass gait's and the five-link biped's equations,
        the printed forms and the passive walkers' function specifications.

    Examples
    --------
    >>> ds = derive()  # doctest: +SKIP
    >>> ds.expr("fivelink:G").shape  # doctest: +SKIP
    (5, 1)
    """

    from symgait.symbolic import DerivationSet
    from symgait.walkers import compass, simplest
    from symgait.walkers.printed import printed_forms

    e1, f1 = model_equations("simplest", "garcia1998", simplest.derive(), "simplest walker")
    e2, f2 = model_equations("compass", "goswami1996", compass.derive(), "compass gait")
    by_id = {e.id: e for e in e1}
    xd = by_id["garcia1998:xdot"].expr
    frm = ("garcia1998:xdot",)
    at = [e.id for e in e1].index("garcia1998:xdot") + 1
    e1.insert(at, _eq("garcia1998:eom_stance", "simplest_thetaddot", xd[2],
                     "simplest walker: stance-leg acceleration", r"\ddot\theta", frm))
    e1.insert(at + 1, _eq("garcia1998:eom_swing", "simplest_phiddot", xd[3],
                     "simplest walker: swing-leg acceleration", r"\ddot\phi", frm))
    qp = by_id["garcia1998:impact_q"].expr
    qdp = by_id["garcia1998:impact_qdot"].expr
    for lab, expr, lhs in (("impact_theta", qp[0], r"\theta^+"), ("impact_phi", qp[1], r"\phi^+"),
                           ("impact_thetadot", qdp[0], r"\dot\theta^+"),
                           ("impact_phidot", qdp[1], r"\dot\phi^+")):
        e1.append(_eq(f"garcia1998:{lab}", f"simplest_{lab}", expr,
                      f"simplest walker: {lab.replace('_', ' ')} (general form; the paper states "
                      "it on phi = 2 theta)", lhs,
                      ("garcia1998:impact_q", "garcia1998:impact_qdot")))
    return DerivationSet(NAME, "Walkers: simplest walker, compass gait, five-link biped",
                         e1 + e2 + fivelink_equations(), printed=printed_forms(),
                         functions=f1 + f2, notes=_NOTES)


def _eq(id_: str, name: str, expr: Any, desc: str, lhs: str, frm: tuple[str, ...]) -> Any:
    from symgait.symbolic import Equation

    return Equation(id_, name, expr, desc, lhs=lhs, derived_from=frm)


def fivelink_equations() -> list:
    """The five-link biped's open-loop equations (seed 000, App. 2), found by name.

    ``M(q) qdd + C(q, qd) + G(q) = B u`` by Lagrange's equations, the swing
    foot's and the hip's positions, and the heel strike as the five angular
    momentum balances ``A(q-) qd+ = b(q-, qd-)`` with the relabelling ``q+``;
    symbolic in the physical parameters (:data:`symgait.walkers.fivelink.PHYSICAL`).
    The controller (hybrid zero dynamics) is a design, in :mod:`symgait.walkers.hzd`.
    """
    import sympy as sp

    from symgait.walkers import fivelink

    d = fivelink.derivation()
    qdd = sp.Matrix([sp.Symbol(f"{s}ddot") for s in d["q"]])
    u = sp.Matrix(sp.symbols("u1:5"))
    qdp = sp.Matrix([sp.Symbol(f"{s}dot_plus") for s in d["q"]])
    app = ("khazenifard2017:A2.1",)
    t = "five-link biped"
    return [
        _eq("fivelink:M", "fivelink_M", d["M"], f"{t}: mass matrix M(q)", "M(q)", app),
        _eq("fivelink:C", "fivelink_C", d["C"], f"{t}: velocity terms C(q, qd)",
            r"C(q, \dot q)", app),
        _eq("fivelink:G", "fivelink_G", d["G"], f"{t}: gravity terms G(q)", "G(q)", app),
        _eq("fivelink:B", "fivelink_B", d["B"], f"{t}: input matrix of the knee and hip "
            "torques u1..u4", "B", app),
        _eq("fivelink:eom", "fivelink_eom",
            sp.Eq(d["M"] * qdd + d["C"] + d["G"], d["B"] * u),
            f"{t}: swing-phase equations of motion (App. 2.1)", "",
            ("fivelink:M", "fivelink:C", "fivelink:G", "fivelink:B")),
        _eq("fivelink:foot", "fivelink_foot", sp.Matrix(d["foot"]),
            f"{t}: swing-foot position from the stance foot (horizontal, vertical)", "p_f", ()),
        _eq("fivelink:hip", "fivelink_hip", sp.Matrix(d["hip"]),
            f"{t}: hip position from the stance foot", "p_h", ()),
        _eq("fivelink:impact_A", "fivelink_impact_A", d["A_imp"],
            f"{t}: heel strike, matrix of the angular momentum balances A(q-) qd+ = b",
            "A(q^-)", ("khazenifard2017:A2.3",)),
        _eq("fivelink:impact_b", "fivelink_impact_b", d["b_imp"],
            f"{t}: heel strike, right-hand side b(q-, qd-) (whole robot about the new foot, "
            "the trailing shank about its knee, shank + thigh and + torso about the hip, all "
            "but the swing shank about the swing knee)", r"b(q^-, \dot q^-)",
            ("khazenifard2017:A2.3",)),
        _eq("fivelink:impact_q", "fivelink_impact_q", sp.Matrix(d["qplus"]),
            f"{t}: coordinates after heel strike (relabelling of the legs)", "q^+", ()),
        _eq("fivelink:impact", "fivelink_impact",
            sp.Eq(d["A_imp"] * qdp, d["b_imp"]), f"{t}: velocities after heel strike",
            r"\dot q^+", ("fivelink:impact_A", "fivelink:impact_b")),
    ]
