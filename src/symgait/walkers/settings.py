"""Numerical settings of each walker: state, parameters, step length, event window.

Examples
--------
>>> info = model_info("compass")
>>> info.state[:2], info.h, info.opts
(('theta_s', 'theta_ns'), 0.02, (0.02, 0.05, 3.0))
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from symgait.errors import InputError

#: Models with a stride map.
MODELS = ("simplest", "compass", "fivelink")


@dataclass(frozen=True)
class ModelInfo:
    """Numerical settings of one walker.

    ``h`` is the step length of the stride's Runge-Kutta steps (the simplest
    walker in units of ``sqrt(l/g)``, the others in s); strikes before
    ``t_min`` are ignored (the start of the step); none by ``t_max`` is a
    failure.
    """

    name: str
    state: tuple[str, ...]
    params: tuple[str, ...]
    defaults: dict[str, float]
    guess: tuple[float, ...]
    h: float
    t_min: float
    t_max: float

    @property
    def opts(self) -> tuple[float, float, float]:
        """``(h, t_min, t_max)`` as the C driver takes them."""
        return (self.h, self.t_min, self.t_max)


def model_info(model: str) -> ModelInfo:
    """Settings of ``model`` (one of :data:`MODELS`).

    Step lengths: the stride's end state agrees with SciPy's DOP853 at
    tolerance 1e-13 to ~1e-12 (simplest, compass) and ~4e-11 (five-link) at
    and around the gaits (``docs/walkers.md``).

    Parameters
    ----------
    model : str
        ``"simplest"``, ``"compass"`` or ``"fivelink"``.

    Returns
    -------
    ModelInfo
        State and parameter names, defaults, Newton guess and stride options.

    Raises
    ------
    InputError
        Naming ``model``, for any other name.

    Examples
    --------
    >>> info = model_info("simplest")
    >>> info.state, info.params, info.opts
    (('theta', 'phi', 'thetadot', 'phidot'), ('gamma',), (0.125, 0.3, 12.0))
    """
    if model == "simplest":
        from symgait.walkers import simplest as m

        return ModelInfo("simplest", m.STATE, m.PARAMS, dict(m.DEFAULT_PARAMS), m.GUESS,
                         h=0.125, t_min=0.3, t_max=12.0)
    if model == "compass":
        from symgait.walkers import compass as c

        return ModelInfo("compass", c.STATE, c.PARAMS, dict(c.DEFAULT_PARAMS), c.GUESS,
                         h=0.02, t_min=0.05, t_max=3.0)
    if model == "fivelink":
        from symgait.walkers import fivelink as g5

        return ModelInfo("fivelink", g5.STATE, g5.PARAMS, dict(g5.DEFAULT_PARAMS), g5.GUESS,
                         h=0.0125, t_min=0.05, t_max=3.0)
    raise InputError("model", model, "must be one of " + ", ".join(MODELS))


def parameter_vector(info: ModelInfo, params: dict[str, float] | None) -> np.ndarray:
    """Defaults overridden by ``params``, validated, in the order of ``info.params``.

    Parameters
    ----------
    info : ModelInfo
        The model (:func:`model_info`).
    params : dict of str to float or None
        Overrides of the defaults (None: none).

    Returns
    -------
    numpy.ndarray
        Shape ``(len(info.params),)``.

    Raises
    ------
    InputError
        Naming ``params`` for an unknown key, ``gamma`` outside (-0.5, 0.5) rad,
        or another parameter that is not positive and finite.

    Examples
    --------
    >>> parameter_vector(model_info("simplest"), {"gamma": 0.01}).tolist()
    [0.01]
    """
    from symgait.errors import require_positive, require_range

    vals = dict(info.defaults)
    for k, v in (params or {}).items():
        if k not in info.params:
            raise InputError("params", {k: v}, f"must name parameters of {info.name} "
                             f"({', '.join(info.params)}); {k!r} is not one")
        vals[k] = v
    out = []
    for k in info.params:
        if k == "gamma":
            out.append(require_range("gamma", vals[k], -0.5, 0.5))
        else:
            out.append(require_positive(k, vals[k]))
    return np.array(out)


