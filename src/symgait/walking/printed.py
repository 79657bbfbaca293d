"""The formulas of Corvino (2024), chapters 2-3, as printed: data, not truth.

Each :class:`~symgait.symbolic.Printed` is a faithful transcription of a
displayed formula (or of a formula stated in the running text), typos
included; :func:`symgait.walking.model.errata` compares it with the
derivation.  Pre-strike states ``x^-`` are written through the flow (2.13),
``x^- = Phi(T) x^+``, so that printed and derived share the post-strike
state; the extraction's ``bz`` in (3.9) is read as ``b_z``.

Examples
--------
>>> from symgait.walking.printed import printed
>>> p = {q.id: q for q in printed()}
>>> str(p["corvino2024:3.36a"].expr)
'k*(exp(T*omega) - 1) - 1'
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from symgait.symbolic import Printed

SEED = "002_26688ff494ff2a84.txt"
ID = "corvino2024:"

#: The thesis's parameters (captions of Figs 3.1-3.6, section 3.2.1): omega in 1/s (the
#: thesis's "Hz"), T in s, lengths in m; the stable and unstable gains of Fig 3.3.
OMEGA = 4.952
STEP_TIME = 0.5
B_Z = 0.0078
W_MAX = 0.8
STEP_WIDTH = 0.1
STEP_LENGTH = 0.5
K_STABLE = 0.101
K_UNSTABLE = 0.193

#: Every numbered figure of the thesis (it has no numbered tables), with its caption's gist.
NUMBERED_ITEMS = (
    ("Figure 1.1", "Compass walker with swing-leg dynamics (after Garcia et al.)"),
    ("Figure 1.2", "Inverted pendulum model; the centre of pressure as foot placement"),
    ("Figure 2.1", "Inverted spherical pendulum: mass m, length L, angles theta and phi"),
    ("Figure 2.2", "Coordinate system alternating with the stance foot"),
    ("Figure 3.1", "Unstable trajectory of the constant step width/length controller"),
    ("Figure 3.2", "Constant offset: (a) stable bundle, (b) stable but unviable start"),
    ("Figure 3.3", "Positional error control: (a) k = 0.101 stable, (b) k = 0.193 unstable"),
    ("Figure 3.4", "Numerical and analytical eigenvalues against omega T"),
    ("Figure 3.5", "Recovery basin of the constant offset controller"),
    ("Figure 3.6", "Recovery basin of the positional error controller (z_c, z + zdot/omega)"),
)
#: Fig 3.1: "the trajectory diverges from the periodic trajectory after about 13 steps".
FIG_3_1_STEPS = 13
#: Section 3.1 on Fig 3.2b: "takes a step of over two meters in length backwards".
FIG_3_2B_BACKWARD = 2.0
#: The statements of the figures and of chapter 4 that symgait tests, quoted.
CLAIMS = {
    "Figure 3.1": "the trajectory diverges from the periodic trajectory after about 13 steps",
    "Figure 3.2a": "A bundle of stable trajectories centered around the fixed point given in "
                   "Equation (3.5) ... the inertial semistability of the constant offset "
                   "controller, since it does not have any bias towards a particular final "
                   "inertial position, unlike the proportional controller",
    "Figure 3.2b": "the constant offset controller can produce biodynamically unviable "
                   "trajectories while remaining stable ... takes a step of over two meters in "
                   "length backwards as a first step",
    "Figure 3.3": "(a) ... These simulations converge very quickly to one trajectory. (b) ... "
                  "While these trajectories remain centered around the target z position, the "
                  "total width of the trajectory increases step-over-step",
    "Figure 3.4": "For higher values of k, the allowable normalized step time is small; "
                  "whereas, for smaller values of k, the range of allowable step times is large",
    "Figure 3.6": "the tracking of the absolute position target is limited, suggesting that "
                  "this controller is only viable for targets up to a certain distance away",
    "Chapter 4: offset": "For the constant offset controller ... the recovery basin ... is set "
                         "after one step",
    "Chapter 4: positional": "the basin for the absolute positional error proportional "
                             "controller, the recovery basin converges in only three steps",
}
def printed() -> list[Printed]:  # long: one entry per printed formula, a table of data
    """Every transcribed formula of chapters 2 and 3 (in thesis order)."""
    import sympy as sp

    from symgait.symbolic import Printed
    from symgait.walking import mechanics as mech
    from symgait.walking.symbols import (
        E,
        L_step,
        T,
        W_step,
        b_x,
        b_z,
        k,
        omega,
        s_xcom,
        t,
        w_max,
        x,
        xdot,
        z,
        z_c,
        zdot,
    )

    lam = sp.Symbol("lambda")
    F_m, G_m, H_m = sp.symbols("F_m G_m H_m", real=True)
    c, s = sp.cosh(omega * T), sp.sinh(omega * T)
    em = sp.exp(-omega * T)


    def _phi(arg: sp.Expr) -> sp.Matrix:
        ca, sa = sp.cosh(omega * arg), sp.sinh(omega * arg)
        return sp.Matrix([[ca, sa / omega], [omega * sa, ca]])


    def _p(label: str, latex: str, expr: sp.Basic, note: str = "", derived: str | None = None
           ) -> Printed:
        return Printed(ID + label, latex, expr, note, SEED, derived)


    def _abs(e: sp.Expr) -> sp.Expr:
        # |a| > |b| is transcribed as a^2 > b^2: SymPy's Abs canonicalises its argument in a
        # hash-seed dependent way (also when unpickled), and derive must be reproducible
        return e**2


    def _positional_bits() -> dict[str, sp.Expr]:
        """G_1, H_1, G*, D* written from the printed recursion (3.32), (3.35)-(3.37)."""
        f0 = k / (k + 1) * em
        g0 = -b_z / (k + 1) * em
        h0 = (w_max - b_z) / (k + 1) * em
        d0 = (k - f0 * (k + 1)) * E
        g1 = ((f0 - 1) * b_z + g0) / d0
        h1 = ((f0 - 1) * b_z + h0) / d0
        d_star = k * (E - 1) - 1
        g_star = (em - 1) / (k * (E - 1) - 2) * b_z
        return {"g1": g1, "h1": h1, "g_star": g_star, "d_star": d_star}

    zm, zdm = _phi(T) * sp.Matrix([z, zdot])
    e3d = 2 * (k * E - 1) * (k + 1)
    out = [
        _p("2.6", r"\ddot{\mathbf{r}} = \mathbf{\hat{L}} + \mathbf{\ddot{u}}(t)",
           sp.ImmutableMatrix([mech.x / mech.L + mech.uxdd, 1, mech.z / mech.L + mech.uzdd]),
           "The first line of (2.6) prints the unit leg vector \\hat{L} where the second time "
           "derivative \\ddot{L} = (\\ddot x, 0, \\ddot z) belongs (the second line of (2.6) is "
           "right): a typo or extraction slip, harmless for what follows."),
        _p("2.8a", r"m(\ddot{x} + \ddot{u}_x) = R\frac{x}{L}",
           mech.m * (mech.xdd + mech.uxdd) - mech.R * mech.x / mech.L),
        _p("2.8b", r"0 = -mg + R", 0 - (-mech.m * mech.g + mech.R)),
        _p("2.8c", r"m(\ddot{z} + \ddot{u}_z) = R \frac{z}{L}",
           mech.m * (mech.zdd + mech.uzdd) - mech.R * mech.z / mech.L),
        _p("2.9a", r"\ddot{x} - \frac{g}{L}x = -\ddot{u}_x",
           mech.xdd - mech.g / mech.L * mech.x + mech.uxdd),
        _p("2.9b", r"\ddot{z} - \frac{g}{L}z = -\ddot{u}_z",
           mech.zdd - mech.g / mech.L * mech.z + mech.uzdd),
        _p("2.11", r"\begin{bmatrix} 0 & 1 \\ \omega^2 & 0 \end{bmatrix}",
           sp.ImmutableMatrix([[0, 1], [omega**2, 0]])),
        _p("2.12", r"\begin{bmatrix} \cosh(\omega t) & \frac{1}{\omega} \sinh(\omega t) \\ "
           r"\omega \sinh(\omega t) & \cosh(\omega t) \end{bmatrix}",
           sp.ImmutableMatrix(_phi(t))),
        _p("2.13", r"\begin{bmatrix} \cosh(\omega T) & \frac{1}{\omega} \sinh(\omega T) \\ "
           r"\omega \sinh(\omega T) & \cosh(\omega T) \end{bmatrix}", sp.ImmutableMatrix(_phi(T))),
        _p("2.14a", r"[x_n, \dot x_n]^+ = [x_n, \dot x_n]^- - [u_{xn}, 0]",
           sp.ImmutableMatrix([x - sp.Symbol("u_x", real=True), xdot])),
        _p("2.14b", r"[z_n, \dot z_n]^+ = -[z_n, \dot z_n]^- + [u_{zn}, 0]",
           sp.ImmutableMatrix([-z + sp.Symbol("u_z", real=True), -zdot])),
        _p("2.15a", r"\Phi(T) [x_n, \dot x_n]^+ - [L, 0]",
           sp.ImmutableMatrix(_phi(T) * sp.Matrix([x, xdot]) - sp.Matrix([L_step, 0]))),
        _p("2.15b", r"-\Phi(T) [z_n, \dot z_n]^+ + [W, 0]",
           sp.ImmutableMatrix(-_phi(T) * sp.Matrix([z, zdot]) + sp.Matrix([W_step, 0]))),
        _p("2.17a", r"l^* = b_x (e^{\omega T} - 1)", b_x * (E - 1)),
        _p("2.17b", r"w^* = b_z(e^{\omega T} + 1)", b_z * (E + 1)),
        _p("2.18a", r"\begin{bmatrix} -\sinh(\omega T) & -\frac{1}{\omega}\cosh(\omega T) \\ "
           r"\omega\sinh(\omega T) & \cosh(\omega T) \end{bmatrix} [x_n, \dot x_n]^+ + [b_x, 0]",
           sp.ImmutableMatrix(sp.Matrix([[-s, -c / omega], [omega * s, c]])
                              * sp.Matrix([x, xdot]) + sp.Matrix([b_x, 0]))),
        _p("2.18b", r"\begin{bmatrix} \sinh(\omega T) & \frac{1}{\omega}\cosh(\omega T) \\ "
           r"-\omega\sinh(\omega T) & -\cosh(\omega T) \end{bmatrix} [z_n, \dot z_n]^+ + [b_z, 0]",
           sp.ImmutableMatrix(sp.Matrix([[s, c / omega], [-omega * s, -c]])
                              * sp.Matrix([z, zdot]) + sp.Matrix([b_z, 0]))),
        _p("2.20", r"z_{c(n+1)} = (k+1)z_n^- + (k+1)\frac{\dot{z}_n^-}{\omega} - (k+1)z_{cn} + b_z",
           (k + 1) * zm + (k + 1) * zdm / omega - (k + 1) * z_c + b_z),
        _p("2.22", r"A = \begin{bmatrix} k \cosh(\omega T) + (k+1) \sinh(\omega T) & "
           r"\frac{k+1}{\omega} \cosh(\omega T) + \frac{k}{\omega} \sinh(\omega T) & -k \\ "
           r"-\omega \sinh(\omega T) & -\cosh(\omega T) & 0 \\ (k+1)(\cosh(\omega T) + "
           r"\sinh(\omega T)) & \frac{k+1}{\omega}(\cosh(\omega T) + \sinh(\omega T)) & -(k+1)"
           r"\end{bmatrix}",
           sp.ImmutableMatrix([[k * c + (k + 1) * s, (k + 1) / omega * c + k / omega * s, -k],
                               [-omega * s, -c, 0],
                               [(k + 1) * (c + s), (k + 1) / omega * (c + s), -(k + 1)]])),
        _p("3.1", r"[-\frac{L}{2}, \frac{L\omega\sinh(\omega T)}{2\cosh(\omega T)-2}, "
           r"\frac{W}{2}, -\frac{W\omega\sinh(\omega T)}{2\cosh(\omega T)+2}]",
           sp.ImmutableMatrix([-L_step / 2, L_step * omega * s / (2 * c - 2), W_step / 2,
                               -W_step * omega * s / (2 * c + 2)])),
        _p("3.2", r"\lambda^4 - 2\cosh(2\omega T)\lambda^2 + 1",
           lam**4 - 2 * sp.cosh(2 * omega * T) * lam**2 + 1),
        _p("3.3", r"\lambda_1 = \pm e^{\omega T}, \lambda_2 = \pm e^{-\omega T}",
           sp.ImmutableMatrix([-E, -em, em, E])),
        _p("3.4", r"\mathbf{e}_1 = [\frac{1}{\omega}, 1], \mathbf{e}_2 = [-\frac{1}{\omega}, 1]",
           sp.ImmutableMatrix([[-1 / omega, 1 / omega], [1, 1]])),
        _p("3.5", r"\frac{1}{2} [-b_x (e^{\omega T} - 1), b_x \omega (e^{\omega T} + 1), "
           r"b_z (e^{\omega T} + 1), -b_z \omega (e^{\omega T} - 1)]",
           sp.ImmutableMatrix([-b_x * (E - 1), b_x * omega * (E + 1), b_z * (E + 1),
                               -b_z * omega * (E - 1)]) / 2),
        _p("3.6", r"\lambda^4 - e^{-2\omega T} \lambda^2",
           lam**4 - sp.exp(-2 * omega * T) * lam**2),
        _p("3.7", r"\lambda_1 = 0, \lambda_2 = \pm e^{-\omega T}",
           sp.ImmutableMatrix([-em, 0, 0, em])),
        _p("3.8", r"\mathbf{e}_{1} = [-\frac{\cosh(\omega T)}{\omega \sinh(\omega T)}, 1], "
           r"\mathbf{e}_2 = [-\frac{1}{\omega}, 1]",
           sp.ImmutableMatrix([[-c / (omega * s), -1 / omega], [1, 1]])),
        _p("3.9", r"\frac{bz}{k - ke^{\omega T} + 2} [e^{\omega T} + 1, -\omega(e^{\omega T} - 1), "
           r"e^{\omega T} + 1]",
           sp.ImmutableMatrix([E + 1, -omega * (E - 1), E + 1]) * b_z / (k - k * E + 2)),
        _p("3.10", r"\lambda \in \{0, -e^{-\omega T}, k(e^{\omega T} - 1) - 1\}",
           sp.ImmutableMatrix([-em, 0, k * (E - 1) - 1])),
        _p("3.11", r"k < \frac{2}{e^{\omega T} - 1}", sp.Lt(k, 2 / (E - 1)),
           "(3.11) keeps only the upper side of |lambda_3| < 1.  With lambda_3 = "
           "k(e^{omega T} - 1) - 1 the full condition is 0 < k < 2/(e^{omega T} - 1): a negative "
           "gain satisfies the printed bound and is unstable, and k = 0 gives lambda_3 = -1 "
           "(the target state z_c flips sign for ever: marginal, not asymptotic, stability)."),
        _p("3.12", r"\mathbf{e}_2 = [-\frac{1}{\omega}, 1, 0], \mathbf{e}_1 = [\cosh(\omega T), "
           r"-\omega \sinh(\omega T), 1], \mathbf{e}_3 = \frac{1}{2(ke^{\omega T} - 1)(k+1)} "
           r"[k(e^{\omega T} + 2ke^{\omega T} - 1), -k\omega(e^{\omega T} + 1), "
           r"2(ke^{\omega T} - 1)(k+1)]",
           sp.ImmutableMatrix([[-1 / omega, c, k * (E + 2 * k * E - 1) / e3d],
                               [1, -omega * s, -k * omega * (E + 1) / e3d],
                               [0, 1, 1]])),
        _p("3.17", r"w_{n+1} = e^{\omega T} (z_n^+ + \frac{1}{\omega} \dot{z}_n^+) + b_z",
           E * s_xcom + b_z),
        _p("3.19", r"-b_z e^{-\omega T} < z_n^+ + \frac{1}{\omega} \dot{z}_n^+ < (w_{max} - b_z) "
           r"e^{-\omega T}", sp.And(-b_z * em < s_xcom, s_xcom < (w_max - b_z) * em)),
        _p("3.21", r"z_{n+1}^{+} + \frac{1}{\omega}\dot{z}_{n+1}^{+} = b_z", b_z),
        _p("3.23", r"w_{max} > b_z(e^{\omega T} + 1)", sp.Gt(w_max, b_z * (E + 1))),
        _p("3.25", r"-b_z e^{-\omega T} < z_n^+ + \frac{1}{\omega} \dot{z}_n^+ < b_z "
           r"\quad (w_{max} = b_z(e^{\omega T} + 1))",
           sp.And(-b_z * em < s_xcom, s_xcom < b_z),
           "At w_max = b_z(e^{omega T} + 1) = w* the basin is empty, not the strip (3.25): after "
           "one step z + zdot/omega = b_z (3.21), so every later step has width exactly w* = "
           "w_max, which violates the strict constraint (3.13) w < w_max.  (3.25) is the limit "
           "of the basins as w_max decreases to w*, not the basin at w*.",
           derived="corvino2024:D.basin_offset_at_wstar"),
        _p("3.26", r"w_{n+1} = (k+1)z_{n+1}^{-} + \frac{k+1}{\omega}\dot{z}_{n+1}^{-} - "
           r"kz_{c(n+1)} + b_z",
           (k + 1) * zm + (k + 1) / omega * zdm
           - k * ((k + 1) * E * s_xcom - (k + 1) * z_c + b_z) + b_z,
           "(3.26) pairs the pre-strike state z_{n+1}^- with the updated target z_{c(n+1)} of "
           "(2.21); the width of the step is set with the target of the step that is ending, "
           "z_{cn}, as (2.19) and (3.27) have it.  Read with z_{c(n+1)} from (2.21) the printed "
           "width is wrong; (3.27) is right (the index follows the (2.19)/(2.20) numbering, in "
           "which the target is one step behind the state).",
           derived="corvino2024:3.27"),
        _p("3.27", r"w_{n+1} = (k+1)e^{\omega T}z_n^+ + "
           r"\frac{k+1}{\omega}e^{\omega T}\dot{z}_n^+ - kz_{cn} + b_z",
           (k + 1) * E * z + (k + 1) / omega * E * zdot - k * z_c + b_z),
        _p("3.28", r"w^* = 2b_z \frac{e^{\omega T} + 1}{2 - k(e^{\omega T} - 1)}",
           2 * b_z * (E + 1) / (2 - k * (E - 1))),
        _p("3.30", r"\frac{kz_{cn} - b_z}{(k+1)e^{\omega T}} < z_n^+ + \frac{1}{\omega}\dot{z}_n^+ "
           r"< \frac{w_{max} + kz_{cn} - b_z}{(k+1)e^{\omega T}}",
           sp.And((k * z_c - b_z) / ((k + 1) * E) < s_xcom,
                  s_xcom < (w_max + k * z_c - b_z) / ((k + 1) * E))),
        _p("3.32a", r"F_0 = \frac{k}{k+1} e^{-\omega T}", k / (k + 1) * em),
        _p("3.32b", r"G_0 = \frac{-b_z}{k+1} e^{-\omega T}", -b_z / (k + 1) * em),
        _p("3.32c", r"H_0 = \frac{w_{max} - b_z}{k+1} e^{-\omega T}", (w_max - b_z) / (k + 1) * em),
        _p("D.D_m", r"D_m = [k - F_m(k+1)]e^{\omega T}", (k - F_m * (k + 1)) * E),
        _p("3.35a", r"F_{m+1} = e^{-\omega T}", em),
        _p("3.35b", r"G_{m+1} = \frac{(F_m - 1)b_z + G_m}{D_m}",
           ((F_m - 1) * b_z + G_m) / ((k - F_m * (k + 1)) * E)),
        _p("3.35c", r"H_{m+1} = \frac{(F_m - 1)b_z + H_m}{D_m}",
           ((F_m - 1) * b_z + H_m) / ((k - F_m * (k + 1)) * E)),
        _p("3.36a", r"D^* = k(e^{\omega T} - 1) - 1", k * (E - 1) - 1),
        _p("3.37", r"G^* = H^* = \frac{e^{-\omega T} - 1}{k(e^{\omega T} - 1) - 2}b_z",
           (em - 1) / (k * (E - 1) - 2) * b_z),
        _p("3.38", r"k > \frac{2}{e^{\omega T} - 1} \text{ or } k(e^{\omega T} - 1) < 0",
           sp.Or(k > 2 / (E - 1), k * (E - 1) < 0)),
        _p("D.D_0", r"D_0 = k(e^{\omega T} - 1)", k * (E - 1)),
        _p("3.40", r"z_{cn} > \frac{b_z}{k} \frac{1 + e^{-\omega T}}{1 - e^{-\omega T}}",
           b_z / k * (1 + em) / (1 - em)),
        _p("3.42", r"z_{cn} < \frac{b_z}{k} \frac{1 + e^{-\omega T}}{1 - e^{-\omega T}} + "
           r"w_{max} (1 - \frac{1}{k(e^{\omega T} - 1)})",
           b_z / k * (1 + em) / (1 - em) + w_max * (1 - 1 / (k * (E - 1)))),
        _p("3.43", r"G_m > \frac{(F^* - 1)b_z}{D^* - 1} = G^*",
           (em - 1) * b_z / (k * (E - 1) - 2), derived="corvino2024:3.37"),
    ]
    pb = _positional_bits()
    g1, h1, gs, ds = pb["g1"], pb["h1"], pb["g_star"], pb["d_star"]
    out += [
        _p("3.45", r"|G_1 - G^*| > |\frac{H_1 - H^*}{D^*}| \text{ or } |H_1 - H^*| > "
           r"|\frac{G_1 - G^*}{D^*}|",
           sp.Or(_abs(g1 - gs) > _abs((h1 - gs) / ds), _abs(h1 - gs) > _abs((g1 - gs) / ds))),
        _p("D.G1_gt_Gstar", r"G_1 > G^* \iff 2 + 2e^{-\omega T} < 0", sp.false),
        _p("D.Gstar_text", r"G^* = b_z \frac{e^{-\omega T} - 1}{k(e^{\omega T} - 1) - 1}",
           b_z * (em - 1) / (k * (E - 1) - 1),
           "Between (3.45) and (3.46) the text restates G* with denominator k(e^{omega T} - 1) - 1 "
           "(that is D*) instead of k(e^{omega T} - 1) - 2 = D* - 1 of (3.37); the conclusion "
           "G_1 < G* drawn from it still holds with the right G*.",
           derived="corvino2024:3.37"),
        _p("3.46", r"H^* = b_z \frac{e^{-\omega T} - 1}{k(e^{\omega T} - 1) - 1}",
           b_z * (em - 1) / (k * (E - 1) - 1),
           "(3.46) repeats the wrong denominator for H* = G*: k(e^{omega T} - 1) - 1 should be "
           "k(e^{omega T} - 1) - 2.  (3.47), which follows from it 'after some algebra', is "
           "right, so the slip is in the display only.", derived="corvino2024:3.37"),
        _p("3.47", r"w_{max} < b_z \frac{2(1+e^{\omega T})}{2-k(e^{\omega T}-1)} = w^*",
           b_z * 2 * (1 + E) / (2 - k * (E - 1))),
        _p("D.G0_gt_Gstar", r"G_0 > G^* \iff k > \frac{e^{\omega T} + 3}{2(e^{\omega T} - 1)}",
           sp.Gt(k, (E + 3) / (2 * (E - 1))),
           "The text says G_0 > G* 'reduces to' k > (e^{omega T} + 3)/(2(e^{omega T} - 1)).  It "
           "reduces to k > 2/(e^{omega T} - 1), i.e. exactly to instability: for gains between "
           "the two thresholds G_0 > G* holds although the printed condition fails.  The "
           "conclusion (never for a stable map) stands."),
        _p("D.H0_below_Hstar", r"w_{max} < b_z \frac{e^{\omega T} + 1}{2 - k(e^{\omega T} - 1)}",
           b_z * (E + 1) / (2 - k * (E - 1))),
    ]
    return out


#: Sampling overrides for printed-versus-derived comparisons (see model.sample).
SAMPLERS: dict[str, str] = {
    ID + "3.11": "k_signed",
    ID + "D.G0_gt_Gstar": "k_any",
    ID + "3.38": "k_any",
    ID + "3.45": "alternating",
    ID + "3.25": "inside_offset_strip",
}
