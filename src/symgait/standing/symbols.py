"""SymPy symbols of the standing biped, with the thesis's names.

State: ``theta`` (clockwise positive, leaning posteriorly for theta > 0),
``thetadot``, ``thetaddot``; ankle torque ``tau`` (counter-clockwise
positive, acting on the pendulum).  Parameters, in the order of the
parameter vector ``p`` of every generated function: ``m m_f g r I a b L_f mu c``.

Examples
--------
>>> from symgait.standing.symbols import PARAMS
>>> [str(s) for s in PARAMS]
['m', 'm_f', 'g', 'r', 'I', 'a', 'b', 'L_f', 'mu', 'c']
"""

import sympy as sp

theta, thetadot, thetaddot, tau = sp.symbols("theta thetadot thetaddot tau", real=True)
x_cop = sp.Symbol("x_cop", real=True)
F_ax, F_ay, F_gx, F_gy = sp.symbols("F_ax F_ay F_gx F_gy", real=True)
m, m_f, g, r, I, a, b, L_f, mu, c = sp.symbols("m m_f g r I a b L_f mu c", positive=True)

#: Parameter vector, in generated-code order.
PARAMS: tuple[sp.Symbol, ...] = (m, m_f, g, r, I, a, b, L_f, mu, c)
#: State vector of the generated functions.
STATE: tuple[sp.Symbol, ...] = (theta, thetadot)
#: Moment of inertia about the ankle, M = I + m r^2 (the thesis's M).
M = I + m * r**2


def param_subs(params) -> dict[sp.Symbol, float]:  # noqa: ANN001 - a StandingParams
    """Substitution ``{symbol: value}`` for a :class:`~symgait.standing.params.StandingParams`.

    Parameters
    ----------
    params : StandingParams
        The parameters.

    Returns
    -------
    dict of sympy.Symbol to float
        One entry per symbol of :data:`PARAMS`.

    Examples
    --------
    >>> from symgait.standing.params import StandingParams
    >>> param_subs(StandingParams.table33())[mu]
    0.5
    """
    return {s: float(getattr(params, str(s))) for s in PARAMS}


def param_subs_json(params) -> dict[str, float]:  # noqa: ANN001 - a StandingParams
    """The parameters as a JSON dict by symbol name (for errata counter-examples).

    Parameters
    ----------
    params : StandingParams
        The parameters.

    Returns
    -------
    dict of str to float
        Symbol name (``"m"``, ``"L_f"``, ...) to value.

    Examples
    --------
    >>> from symgait.standing.params import StandingParams
    >>> param_subs_json(StandingParams.table33())["L_f"]
    0.27
    """
    return {str(k): v for k, v in param_subs(params).items()}
