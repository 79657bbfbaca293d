"""SymPy symbols of the Hof inverted-pendulum walking model, with the thesis's names.

Parameters: ``omega`` (natural frequency sqrt(g/L) in 1/s, which the thesis
calls "Hz"), ``T`` (step time), ``b_x``, ``b_z`` (constant offsets), ``k``
(positional gain), ``w_max`` (maximal step width), ``L_step``/``W_step``
(the constant step length and width of (2.15)).  States in the heel-strike
frame: ``x, xdot`` (sagittal), ``z, zdot`` (lateral), ``z_c`` (the target of
the positional controller).

Examples
--------
>>> from symgait.walking.symbols import PARAMS_POSITIONAL, STATE_POSITIONAL
>>> [str(s) for s in STATE_POSITIONAL], [str(s) for s in PARAMS_POSITIONAL]
(['z', 'zdot', 'z_c'], ['omega', 'T', 'b_z', 'k', 'w_max'])
"""

import sympy as sp

omega, T = sp.symbols("omega T", positive=True)
b_x, b_z, w_max = sp.symbols("b_x b_z w_max", positive=True)
k = sp.Symbol("k", nonnegative=True)
L_step, W_step = sp.symbols("L_step W_step", positive=True)
#: Beyond the thesis: the step-length limit, and the bound on the foot-placement error.
l_max = sp.Symbol("l_max", positive=True)
delta = sp.Symbol("delta", nonnegative=True)
x, xdot, z, zdot, z_c = sp.symbols("x xdot z zdot z_c", real=True)
t = sp.Symbol("t", nonnegative=True)

#: e^{omega T}: the one-step growth factor of the unstable stance flow.
E = sp.exp(omega * T)
#: Algebra is done with this positive symbol standing for e^{omega T} (> 1).
Es = sp.Symbol("E", positive=True)

#: The extrapolated centre of mass in the heel-strike frame (lateral).
s_xcom = z + zdot / omega

STATE_LATERAL = (z, zdot)
STATE_4D = (x, xdot, z, zdot)
STATE_POSITIONAL = (z, zdot, z_c)
PARAMS_CONSTANT = (omega, T, L_step, W_step)
PARAMS_OFFSET = (omega, T, b_x, b_z)
PARAMS_OFFSET_BASIN = (omega, T, b_z, w_max)
PARAMS_POSITIONAL = (omega, T, b_z, k, w_max)
PARAMS_OFFSET_X_BASIN = (omega, T, b_x, l_max)
PARAMS_ROBUST_OFFSET = (omega, T, b_z, w_max, delta)


def to_E(expr: sp.Basic) -> sp.Basic:
    """Rewrite cosh/sinh/exp of omega*T in terms of the symbol ``E`` = e^{omega T}.

    Parameters
    ----------
    expr : sympy.Basic
        Expression in ``cosh(omega T)``, ``sinh(omega T)``, ``exp(+-omega T)``.

    Returns
    -------
    sympy.Basic
        The same expression, rational in ``E`` (the symbol ``Es``).

    Examples
    --------
    >>> to_E(sp.cosh(omega * T))
    E/2 + 1/(2*E)
    """
    c = (Es + 1 / Es) / 2
    s = (Es - 1 / Es) / 2
    return expr.subs({sp.cosh(omega * T): c, sp.sinh(omega * T): s,
                      sp.exp(omega * T): Es, sp.exp(-omega * T): 1 / Es})


def from_E(expr: sp.Basic) -> sp.Basic:
    """Substitute ``E`` = e^{omega T} back.

    Parameters
    ----------
    expr : sympy.Basic
        Expression in the symbol ``E`` (``Es``).

    Returns
    -------
    sympy.Basic
        The same expression with ``E`` replaced by ``exp(omega T)``.

    Examples
    --------
    >>> from_E(Es + 1)
    exp(T*omega) + 1
    """
    return expr.subs(Es, E)
