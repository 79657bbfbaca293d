"""The closed loop linearised at upright, and the thesis's model-based exponents (4.5.2).

Examples
--------
>>> [round(v, 4) for v in upright_eigenvalues()]
[-7.1901, -12.8607]
"""

from __future__ import annotations

from typing import Any

#: The thesis's model-based exponents (4.5.2, Tables 5.2-5.4), bits per second (erratum 4.5.2).
THESIS_EXPONENTS = (-10.3318, -18.0704)


def upright_eigenvalues(params: Any = None, kp: float = 10000.0, kd: float = 2000.0) -> list:
    """Closed-form eigenvalues at upright (``yang2007:D.upright_eigenvalues``), real parts.

    Parameters
    ----------
    params : StandingParams, optional
        Default Table 3.3.
    kp, kd : float
        PD gains.

    Returns
    -------
    list of float
        Largest first.

    Examples
    --------
    >>> [round(v, 4) for v in upright_eigenvalues(kd=3000.0)]
    [-3.4763, -26.5998]
    """
    import numpy as np

    from symgait.standing.params import StandingParams

    p = params or StandingParams.table33()
    M = p.I + p.m * p.r**2
    A = np.array([[0.0, 1.0], [(p.m * p.g * p.r - kp) / M, -kd / M]])
    return sorted(np.linalg.eigvals(A).real.tolist(), reverse=True)
