"""The result of deriving one model: equations, printed forms, functions."""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from symgait.symbolic.equation import Equation
from symgait.symbolic.errata import Printed


@dataclass(frozen=True)
class FunctionSpec:
    """A function to generate with CasADi from SymPy expressions.

    Parameters
    ----------
    name : str
        C identifier of the generated function.
    inputs : tuple of (str, tuple of sympy.Symbol)
        Named input vectors, in order, e.g. ``(("x", (theta, thetadot)), ("p", params))``.
    outputs : tuple of (str, tuple of sympy.Expr)
        Named output vectors, in order.
    jacobians : tuple of (str, str)
        ``(output, input)`` pairs; each adds an output ``jac_<output>_<input>``
        (dense, row-major flattened in the batch interface).
    description : str
        One line for the generated header.
    """

    name: str
    inputs: tuple[tuple[str, tuple[sp.Symbol, ...]], ...]
    outputs: tuple[tuple[str, tuple[sp.Expr, ...]], ...]
    jacobians: tuple[tuple[str, str], ...] = ()
    description: str = ""


@dataclass
class DerivationSet:
    """Everything one model's derivation produced.

    Parameters
    ----------
    model : str
        Model key (``"standing"``, ``"walking"``, ...); ``derivations/<model>/``.
    title : str
        Heading of the generated document.
    equations : list of Equation
        The derived equations, in document order.
    printed : list of Printed
        Transcriptions of the printed formulas, compared with ``equations``.
    functions : list of FunctionSpec
        Functions to generate as C with CasADi.
    notes : str
        Markdown placed under the title of the generated document.
    """

    model: str
    title: str
    equations: list[Equation]
    printed: list[Printed] = field(default_factory=list)
    functions: list[FunctionSpec] = field(default_factory=list)
    notes: str = ""

    def __getitem__(self, key: str) -> Equation:
        """Equation by id (``"yang2007:3.7c"``) or by name (``"tau_lift"``)."""
        for eq in self.equations:
            if key in (eq.id, eq.name):
                return eq
        raise KeyError(key)

    def expr(self, key: str) -> sp.Basic:
        """The expression of the equation with id or name ``key``.

        Parameters
        ----------
        key : str
            Equation id (``"yang2007:3.7c"``) or name (``"tau_lift"``).

        Returns
        -------
        sympy.Basic
            The right-hand side of the equation.

        Raises
        ------
        KeyError
            If no equation has that id or name.

        Examples
        --------
        >>> import sympy as sp
        >>> from symgait.symbolic import Equation
        >>> x = sp.Symbol("x")
        >>> ds = DerivationSet("demo", "Demo", [Equation("demo:1", "f", x + 1, "f")])
        >>> ds.expr("f"), ds.expr("demo:1")
        (x + 1, x + 1)
        """
        return self[key].expr

    def function(self, name: str) -> FunctionSpec:
        """The function spec called ``name``.

        Parameters
        ----------
        name : str
            The C identifier of the spec (:attr:`FunctionSpec.name`).

        Returns
        -------
        FunctionSpec
            The first spec with that name.

        Raises
        ------
        KeyError
            If no spec has that name.

        Examples
        --------
        >>> import sympy as sp
        >>> x = sp.Symbol("x")
        >>> spec = FunctionSpec("f", (("x", (x,)),), (("y", (x**2,)),))
        >>> DerivationSet("demo", "Demo", [], functions=[spec]).function("f").outputs
        (('y', (x**2,)),)
        """
        for f in self.functions:
            if f.name == name:
                return f
        raise KeyError(name)
