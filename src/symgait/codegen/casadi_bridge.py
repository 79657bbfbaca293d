"""Translate SymPy expressions into CasADi SX graphs.

The translation walks the SymPy tree once, memoising every sub-expression, so
a sub-expression shared in SymPy is one node in CasADi; ``casadi.cse`` then
removes the repeats SymPy did not share.  ``Piecewise`` becomes ``if_else``,
``Min``/``Max`` become ``fmin``/``fmax``, relationals become SX comparisons.

Examples
--------
>>> import sympy as sp, casadi as ca
>>> t = sp.Symbol("t")
>>> sx = sympy_to_casadi([sp.sin(t) ** 2 + sp.sin(t)], {t: ca.SX.sym("t")})
>>> float(ca.Function("f", [ca.symvar(sx[0])[0]], sx)(0.5))  # doctest: +ELLIPSIS
0.709...
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import casadi as ca
import sympy as sp

from symgait.symbolic.derivation import FunctionSpec

_UNARY = {
    sp.sin: ca.sin,
    sp.cos: ca.cos,
    sp.tan: ca.tan,
    sp.asin: ca.asin,
    sp.acos: ca.acos,
    sp.atan: ca.atan,
    sp.sinh: ca.sinh,
    sp.cosh: ca.cosh,
    sp.tanh: ca.tanh,
    sp.exp: ca.exp,
    sp.log: ca.log,
    sp.Abs: ca.fabs,
    sp.sign: ca.sign,
    sp.floor: ca.floor,
    sp.ceiling: ca.ceil,
}


def sympy_to_casadi(
    exprs: Sequence[sp.Basic], symbols: Mapping[sp.Symbol, ca.SX]
) -> list[ca.SX]:
    """Translate SymPy expressions into CasADi SX expressions.

    Parameters
    ----------
    exprs : sequence of sympy.Basic
        Scalar expressions (relationals and boolean functions allowed).
    symbols : mapping
        Each free SymPy symbol to a scalar SX symbol.

    Returns
    -------
    list of casadi.SX
        One SX expression per input expression.

    Examples
    --------
    >>> import casadi as ca, sympy as sp
    >>> x = sp.Symbol("x")
    >>> X = ca.SX.sym("X")
    >>> out = sympy_to_casadi([sp.sin(x) ** 2], {x: X})
    >>> float(ca.Function("f", [X], out)(0.5))  # doctest: +ELLIPSIS
    0.2298488...
    """
    memo: dict[sp.Basic, ca.SX] = {}

    def tr(e: sp.Basic) -> ca.SX:
        if e in memo:
            return memo[e]
        out = _translate(e, tr, symbols)
        memo[e] = out
        return out

    return [tr(sp.sympify(e)) for e in exprs]


_FOLD = {
    sp.Add: lambda x, y: x + y,
    sp.Mul: lambda x, y: x * y,
    sp.Min: ca.fmin,
    sp.Max: ca.fmax,
    sp.And: ca.logic_and,
    sp.Or: ca.logic_or,
}
_RELATIONAL = {
    sp.StrictLessThan: lambda x, y: x < y,
    sp.LessThan: lambda x, y: x <= y,
    sp.StrictGreaterThan: lambda x, y: x > y,
    sp.GreaterThan: lambda x, y: x >= y,
    sp.Equality: lambda x, y: x == y,
    sp.Unequality: lambda x, y: x != y,
}


def _translate(e: sp.Basic, tr, symbols) -> ca.SX:
    if isinstance(e, sp.Symbol):
        if e not in symbols:
            raise KeyError(f"symbol {e} has no CasADi input")
        return symbols[e]
    if e is sp.true or e == sp.true:
        return ca.SX(1)
    if e is sp.false or e == sp.false:
        return ca.SX(0)
    if isinstance(e, sp.Number) or e.is_number and not e.free_symbols:
        return ca.SX(float(sp.N(e, 20)))
    for kind, op in _FOLD.items():
        if isinstance(e, kind):  # left fold, in SymPy's argument order
            args = [tr(a) for a in e.args]
            acc = args[0]
            for a in args[1:]:
                acc = op(acc, a)
            return acc
    for kind, op in _RELATIONAL.items():
        if isinstance(e, kind):
            return op(tr(e.lhs), tr(e.rhs))
    if isinstance(e, sp.Pow):
        return _power(tr(e.args[0]), e.args[1], tr)
    for fn, cfn in _UNARY.items():
        if isinstance(e, fn):
            return cfn(tr(e.args[0]))
    if isinstance(e, sp.atan2):
        return ca.atan2(tr(e.args[0]), tr(e.args[1]))
    if isinstance(e, sp.Piecewise):
        pieces = list(e.args)
        expr, cond = pieces[-1]
        acc = tr(expr) if cond in (True, sp.true) else ca.SX(float("nan"))
        if cond not in (True, sp.true):
            acc = ca.if_else(tr(cond), tr(expr), acc)
        for expr, cond in reversed(pieces[:-1]):
            acc = ca.if_else(tr(cond), tr(expr), acc)
        return acc
    if isinstance(e, sp.ITE):
        return ca.if_else(tr(e.args[0]), tr(e.args[1]), tr(e.args[2]))
    if isinstance(e, sp.Not):
        return ca.logic_not(tr(e.args[0]))
    if isinstance(e, sp.Heaviside):
        x = tr(e.args[0])
        return ca.if_else(x > 0, 1, ca.if_else(x < 0, 0, 0.5))
    raise NotImplementedError(f"no CasADi translation for {type(e).__name__}: {e}")


def _power(b: ca.SX, ex: sp.Basic, tr) -> ca.SX:
    if ex == sp.Rational(1, 2):
        return ca.sqrt(b)
    if ex == -sp.Rational(1, 2):
        return 1 / ca.sqrt(b)
    if ex.is_Integer:
        n = int(ex)
        if n == -1:
            return 1 / b
        if 0 < n <= 4:
            acc = b
            for _ in range(n - 1):
                acc = acc * b
            return acc
        return ca.constpow(b, float(n))
    return ca.power(b, tr(ex))


def casadi_function(spec: FunctionSpec) -> ca.Function:
    """Build the ``casadi.Function`` described by ``spec``.

    Inputs and outputs keep their names; every output is a dense column
    vector; a Jacobian output ``jac_<out>_<in>`` holds the matrix
    d out / d in flattened row-major (``shape (len(out), len(in))``).
    Common sub-expressions are eliminated with ``casadi.cse``.

    Parameters
    ----------
    spec : FunctionSpec
        Named inputs (SymPy symbols), outputs (SymPy expressions), Jacobians.

    Returns
    -------
    casadi.Function
        The function, named ``spec.name``.

    Examples
    --------
    >>> import sympy as sp
    >>> from symgait.symbolic import FunctionSpec
    >>> x = sp.Symbol("x")
    >>> f = casadi_function(FunctionSpec("sq_cf", (("x", (x,)),), (("y", (x**2,)),),
    ...                                  jacobians=(("y", "x"),)))
    >>> f.name_out()
    ['y', 'jac_y_x']
    >>> float(f(3.0)[1])
    6.0
    """
    sx_in: list[ca.SX] = []
    symmap: dict[sp.Symbol, ca.SX] = {}
    for name, syms in spec.inputs:
        v = ca.SX.sym(name, len(syms))
        sx_in.append(v)
        for i, s in enumerate(syms):
            symmap[s] = v[i]
    outs: list[ca.SX] = []
    names: list[str] = []
    by_name: dict[str, ca.SX] = {}
    for name, exprs in spec.outputs:
        sx = ca.vertcat(*sympy_to_casadi(list(exprs), symmap))
        by_name[name] = sx
        outs.append(sx)
        names.append(name)
    in_by_name = dict(zip((n for n, _ in spec.inputs), sx_in, strict=True))
    for out_name, in_name in spec.jacobians:
        jac = ca.jacobian(by_name[out_name], in_by_name[in_name])
        outs.append(ca.reshape(ca.densify(jac).T, -1, 1))
        names.append(f"jac_{out_name}_{in_name}")
    outs = [ca.densify(o) for o in ca.cse(outs)]
    return ca.Function(spec.name, sx_in, outs, [n for n, _ in spec.inputs], names)
