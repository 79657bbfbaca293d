"""SymPy derivations: the estimators as minimisers, and their biases.

Derivation only (SymPy); numerics consume the results.  Three kinds of
result:

* the estimators (3.1), (S1), (3.3) and the matrix form of (3.2) as the
  minimisers of their prediction-error criteria (solved symbolically at a
  small ``M``, then stated for general ``M`` and checked to agree);
* what (S11)/(3.5) and (S16)/(3.6) actually are: exact expectations for small
  ``n`` computed term by term (independent zero-mean noise, zero start
  ``x_1 = delta_1`` as in (S9)), then the closed forms by symbolic summation;
* the first-order biases in ``1/N`` (``N = M - 1`` pairs) of the estimator
  through the known fixed point and with the mean removed, from the
  second-order ratio expansion ``E[U/B] = E[U]/E[B] - Cov(U, B)/E[B]^2 +
  O(N^-2)`` under a stationary start.

Examples
--------
>>> import sympy as sp
>>> from symgait.floquet.bias import expectation, lam, sigma
>>> d1, d2 = sp.symbols("delta1 delta2")
>>> expectation((d1 + lam * d2) ** 2, [d1, d2])
lambda**2*sigma**2 + sigma**2
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp

lam = sp.Symbol("lambda", real=True)
sigma = sp.Symbol("sigma", positive=True)
n = sp.Symbol("n", integer=True, positive=True)
M = sp.Symbol("M", integer=True, positive=True)
N = sp.Symbol("N", integer=True, positive=True)
mu3, mu4 = sp.symbols("mu_3 mu_4", real=True)
x = sp.IndexedBase("x")
i, j, k = sp.symbols("i j k", integer=True, positive=True)


def noise_symbols(count: int, start: int = 1) -> list[sp.Symbol]:
    """``delta_start, ..., delta_{start+count-1}``.

    Parameters
    ----------
    count : int
        Number of symbols (>= 0).
    start : int, optional
        Index of the first (default 1).

    Returns
    -------
    list of sympy.Symbol
        Real symbols ``delta<start>`` ... ``delta<start+count-1>``.

    Examples
    --------
    >>> noise_symbols(3), noise_symbols(2, start=4)
    ([delta1, delta2, delta3], [delta4, delta5])
    """
    return list(sp.symbols(f"delta{start}:{start + count}", real=True))


def expectation(expr: sp.Expr, deltas: Sequence[sp.Symbol]) -> sp.Expr:
    """``E[expr]`` for independent zero-mean noises ``deltas`` of variance ``sigma^2``.

    Monomials ``prod delta_p^{k_p}`` are replaced by ``prod mu_{k_p}`` with
    ``mu_1 = 0``, ``mu_2 = sigma^2``, ``mu_3``, ``mu_4`` (higher powers are
    not needed here and raise).

    Parameters
    ----------
    expr : sympy.Expr
        A polynomial in ``deltas`` (coefficients may hold other symbols).
    deltas : sequence of sympy.Symbol
        The independent noise symbols.

    Returns
    -------
    sympy.Expr
        The expectation, expanded, in ``sigma``, ``mu_3``, ``mu_4``.

    Raises
    ------
    ValueError
        If a noise appears to a power above 4.

    Examples
    --------
    >>> d1, d2 = noise_symbols(2)
    >>> expectation(d1 ** 2 * d2 ** 2 + d1 ** 3, [d1, d2])
    mu_3 + sigma**4
    """
    moments = {0: sp.Integer(1), 1: sp.Integer(0), 2: sigma ** 2, 3: mu3, 4: mu4}
    poly = sp.Poly(sp.expand(expr), *deltas)
    total = sp.Integer(0)
    for powers, coeff in poly.terms():
        term = coeff
        for p in powers:
            if p > 4:
                raise ValueError("moments above the fourth are not modelled")
            term *= moments[p]
        total += term
    return sp.expand(total)


def zero_start_series(count: int, deltas: Sequence[sp.Symbol]) -> list[sp.Expr]:
    """``x_1 = delta_1``, ``x_{i+1} = lambda x_i + delta_{i+1}`` (S9).

    Parameters
    ----------
    count : int
        Length of the series (>= 1, at most ``len(deltas)``).
    deltas : sequence of sympy.Symbol
        The noises ``delta_1, delta_2, ...``.

    Returns
    -------
    list of sympy.Expr
        ``x_1 .. x_count`` in ``lambda`` and the noises.

    Examples
    --------
    >>> zero_start_series(2, noise_symbols(2))
    [delta1, delta1*lambda + delta2]
    """
    xs = [deltas[0]]
    for q in range(1, count):
        xs.append(lam * xs[-1] + deltas[q])
    return xs


def stationary_series(count: int, deltas: Sequence[sp.Symbol]) -> list[sp.Expr]:
    """A series whose first value has the stationary variance ``sigma^2 / (1 - lambda^2)``.

    ``x_1 = delta_1 / sqrt(1 - lambda^2)``; second moments (all the
    first-order bias needs) are exactly stationary.

    Parameters
    ----------
    count : int
        Length of the series (>= 1, at most ``len(deltas)``).
    deltas : sequence of sympy.Symbol
        The noises.

    Returns
    -------
    list of sympy.Expr
        ``x_1 .. x_count``.

    Examples
    --------
    >>> stationary_series(2, noise_symbols(2))[0]
    delta1/sqrt(1 - lambda**2)
    """
    xs = [deltas[0] / sp.sqrt(1 - lam ** 2)]
    for q in range(1, count):
        xs.append(lam * xs[-1] + deltas[q])
    return xs


# ----------------------------------------------------------------------------- estimators
def minimiser(criterion: sp.Expr, unknowns: Sequence[sp.Symbol]) -> dict[sp.Symbol, sp.Expr]:
    """Solve the normal equations of a quadratic criterion.

    Parameters
    ----------
    criterion : sympy.Expr
        A criterion quadratic in ``unknowns`` (with a unique minimiser).
    unknowns : sequence of sympy.Symbol
        The variables minimised over.

    Returns
    -------
    dict of sympy.Symbol to sympy.Expr
        The first solution of ``d criterion / d u = 0`` for every unknown.

    Raises
    ------
    IndexError
        If the normal equations have no solution.

    Examples
    --------
    >>> a, b = sp.symbols("a b")
    >>> minimiser((a - 1) ** 2 + (b - a) ** 2, [a, b])
    {a: 1, b: 1}
    """
    sol = sp.solve([sp.diff(criterion, u) for u in unknowns], list(unknowns), dict=True)
    return sol[0]


def yw_general() -> sp.Expr:
    """(3.1) for general ``M`` as a ratio of sums."""
    return sp.Sum(x[i] * x[i + 1], (i, 1, M - 1)) / sp.Sum(x[i] ** 2, (i, 1, M - 1))


def ls_general() -> sp.Expr:
    """(S1) for general ``M`` (``xbar``, ``ybar``: means of ``x_1..x_{M-1}`` and ``x_2..x_M``)."""
    xb = sp.Sum(x[j], (j, 1, M - 1)) / (M - 1)
    yb = sp.Sum(x[j + 1], (j, 1, M - 1)) / (M - 1)
    return (sp.Sum((x[i] - xb) * (x[i + 1] - yb), (i, 1, M - 1))
            / sp.Sum((x[i] - xb) ** 2, (i, 1, M - 1)))


def burg_general() -> sp.Expr:
    """(3.3) for general ``M``."""
    return sp.Sum(x[i] * x[i + 1], (i, 1, M - 1)) / (
        x[1] ** 2 / 2 + sp.Sum(x[i] ** 2, (i, 2, M - 1)) + x[M] ** 2 / 2)


def at_M(expr: sp.Expr, m: int) -> sp.Expr:
    """``expr`` with ``M = m`` and the sums written out.

    Parameters
    ----------
    expr : sympy.Expr
        Expression in the series length ``M`` (with unevaluated sums).
    m : int
        The value of ``M``.

    Returns
    -------
    sympy.Expr
        ``expr.subs(M, m).doit()``.

    Examples
    --------
    >>> at_M(sp.Sum(i, (i, 1, M)), 3)
    6
    """
    return expr.subs(M, m).doit()


def derived_yw(m: int) -> sp.Expr:
    """(3.1) derived: minimiser of ``sum (x_{i+1} - lambda x_i)^2`` at ``M = m``.

    Parameters
    ----------
    m : int
        Series length ``M`` (>= 2; the cost of the solve grows with ``m``).

    Returns
    -------
    sympy.Expr
        The minimiser in the indexed values ``x[1] .. x[m]``.

    Examples
    --------
    >>> derived_yw(3)
    (x[1] + x[3])*x[2]/(x[1]**2 + x[2]**2)
    """
    L = sp.Symbol("L")
    crit = sum((x[q + 1] - L * x[q]) ** 2 for q in range(1, m))
    return sp.factor(minimiser(crit, [L])[L])


def derived_ls(m: int) -> sp.Expr:
    """(S1) derived: slope of ``sum (x_{i+1} - a - lambda x_i)^2`` at ``M = m``.

    Parameters
    ----------
    m : int
        Series length ``M`` (>= 3 for a unique slope).

    Returns
    -------
    sympy.Expr
        The least-squares slope in ``x[1] .. x[m]``.

    Examples
    --------
    >>> derived_ls(3)
    (x[2] - x[3])/(x[1] - x[2])
    """
    L, a = sp.symbols("L a")
    crit = sum((x[q + 1] - a - L * x[q]) ** 2 for q in range(1, m))
    return sp.factor(minimiser(crit, [L, a])[L])


def derived_burg(m: int) -> sp.Expr:
    """(3.3) derived: minimiser of forward plus backward errors at ``M = m``.

    Parameters
    ----------
    m : int
        Series length ``M`` (>= 2).

    Returns
    -------
    sympy.Expr
        The Burg coefficient in ``x[1] .. x[m]``.

    Examples
    --------
    >>> derived_burg(3)
    2*(x[1] + x[3])*x[2]/(x[1]**2 + 2*x[2]**2 + x[3]**2)
    """
    K = sp.Symbol("K")
    crit = sum((x[q + 1] - K * x[q]) ** 2 + (x[q] - K * x[q + 1]) ** 2 for q in range(1, m))
    return sp.factor(minimiser(crit, [K])[K])


def vector_symbols(m: int, d: int) -> list[sp.Matrix]:
    """Stride vectors ``X_1..X_m`` with entries ``X_{q}_{r}``.

    Parameters
    ----------
    m : int
        Number of stride vectors.
    d : int
        Dimension of each.

    Returns
    -------
    list of sympy.Matrix
        ``m`` real ``(d, 1)`` columns.

    Examples
    --------
    >>> [list(v) for v in vector_symbols(2, 2)]
    [[X1_1, X1_2], [X2_1, X2_2]]
    """
    return [sp.Matrix(sp.symbols(f"X{q}_1:{d + 1}", real=True)) for q in range(1, m + 1)]


def derived_var_yw(m: int, d: int = 2) -> sp.Matrix:
    """The matrix (3.2), derived: minimiser of ``sum |X_{i+1} - J X_i|^2`` at ``M = m``.

    Parameters
    ----------
    m : int
        Series length ``M`` (>= ``d + 1`` for a unique minimiser).
    d : int, optional
        Dimension of the stride vectors (default 2).

    Returns
    -------
    sympy.Matrix
        The ``(d, d)`` minimiser ``J``, factored.

    Examples
    --------
    >>> derived_var_yw(3, 1)[0, 0]
    X2_1*(X1_1 + X3_1)/(X1_1**2 + X2_1**2)
    """
    Xs = vector_symbols(m, d)
    Js = sp.Matrix(d, d, sp.symbols(f"J1:{d * d + 1}"))
    crit = sum(((Xs[q + 1] - Js * Xs[q]).T * (Xs[q + 1] - Js * Xs[q]))[0, 0]
               for q in range(m - 1))
    sol = minimiser(crit, list(Js))
    return Js.subs(sol).applyfunc(sp.factor)


def var_yw_closed(m: int, d: int = 2) -> sp.Matrix:
    """``C1 S_f^{-1}`` written out at ``M = m``.

    Parameters
    ----------
    m : int
        Series length ``M``.
    d : int, optional
        Dimension of the stride vectors (default 2).

    Returns
    -------
    sympy.Matrix
        ``(d, d)``: the lag-one cross products times the inverse of the
        lag-zero ones (unsimplified).

    Examples
    --------
    >>> sp.simplify(var_yw_closed(3, 1)[0, 0] - derived_var_yw(3, 1)[0, 0])
    0
    """
    Xs = vector_symbols(m, d)
    C1 = sum((Xs[q + 1] * Xs[q].T for q in range(m - 1)), sp.zeros(d, d))
    Sf = sum((Xs[q] * Xs[q].T for q in range(m - 1)), sp.zeros(d, d))
    return C1 * Sf.inv()


# ----------------------------------------------------------------------------- thesis biases
def s11_small_n(nn: int) -> sp.Expr:
    """(S11)'s approximation at ``n = nn``, by exact expectation of (S6)'s numerator.

    ``(1 - lambda^2)/((n-1) sigma^2) * E[sum x_i delta_{i+1} - xbar sum delta_{i+1}]``
    with a zero start: the ratio of the exact expected numerator to the
    stationary denominator (S2).

    Parameters
    ----------
    nn : int
        Series length ``n`` (>= 2; expansion cost grows quickly, keep it small).

    Returns
    -------
    sympy.Expr
        The approximation, factored, in ``lambda``.

    Examples
    --------
    >>> s11_small_n(3)
    (lambda - 1)*(lambda + 1)/4
    """
    ds = noise_symbols(nn)
    xs = zero_start_series(nn, ds)
    xbar = sum(xs[: nn - 1]) / (nn - 1)
    num = sum(xs[q] * ds[q + 1] for q in range(nn - 1)) - xbar * sum(ds[1:nn])
    return sp.factor(sp.simplify((1 - lam ** 2) / ((nn - 1) * sigma ** 2) * expectation(num, ds)))


def s11_closed() -> sp.Expr:
    """(S11) by symbolic summation of (S10)'s coefficients."""
    coeff_sum = sp.Sum((1 - lam ** (n - j)) / (1 - lam), (j, 2, n - 1)).doit()
    return sp.factor(generic(sp.simplify(-(1 - lam ** 2) / (n - 1) ** 2 * coeff_sum)))


def s16_small_n(nn: int) -> sp.Expr:
    """(S16)'s ``E(lambda_YW)`` at ``n = nn``: exact numerator over the (S13) denominator.

    Parameters
    ----------
    nn : int
        Series length ``n`` (>= 2; keep it small).

    Returns
    -------
    sympy.Expr
        ``E(lambda_YW)`` as (S16) approximates it, factored, in ``lambda``.

    Examples
    --------
    >>> s16_small_n(3)
    -lambda*(lambda - 1)*(lambda + 1)*(lambda**2 + 2)/2
    """
    ds = noise_symbols(nn)
    xs = zero_start_series(nn, ds)
    num = expectation(sum(xs[q] * xs[q + 1] for q in range(nn - 1)), ds)
    return sp.factor(sp.simplify((1 - lam ** 2) / ((nn - 1) * sigma ** 2) * num))


def s16_closed() -> sp.Expr:
    """(S16) by summing ``E(x_i x_{i+1}) = sigma^2 lambda (1 - lambda^(2i))/(1 - lambda^2)``."""
    s = sp.Sum(lam * (1 - lam ** (2 * i)) / (1 - lam ** 2), (i, 1, n - 1)).doit()
    return sp.factor(generic(sp.simplify((1 - lam ** 2) / (n - 1) * s)))


def yw_ratio_of_expectations(nn: int | None = None) -> sp.Expr:
    """``E[sum x_i x_{i+1}] / E[sum x_i^2]`` with a zero start: exactly ``lambda``.

    Parameters
    ----------
    nn : int, optional
        Series length by term-by-term expectation; default None: by symbolic
        summation for general ``n``.

    Returns
    -------
    sympy.Expr
        The ratio, simplified (``lambda``).

    Examples
    --------
    >>> yw_ratio_of_expectations(3)
    lambda
    """
    if nn is not None:
        ds = noise_symbols(nn)
        xs = zero_start_series(nn, ds)
        num = expectation(sum(xs[q] * xs[q + 1] for q in range(nn - 1)), ds)
        den = expectation(sum(xs[q] ** 2 for q in range(nn - 1)), ds)
        return sp.factor(generic(sp.simplify(num / den)))
    num = sp.Sum(lam * (1 - lam ** (2 * i)), (i, 1, n - 1)).doit()
    den = sp.Sum(1 - lam ** (2 * i), (i, 1, n - 1)).doit()
    return sp.factor(generic(sp.simplify(num / den)))


# ----------------------------------------------------------------------------- first order
def cov_ub_small_N(NN: int) -> sp.Expr:
    """``Cov(U, B)`` at ``N = NN`` pairs (stationary start).

    ``U = sum x_i delta_{i+1}``, ``B = sum x_i^2``.

    Parameters
    ----------
    NN : int
        Number of pairs ``N`` (>= 1; keep it small).

    Returns
    -------
    sympy.Expr
        ``E[U B]`` (= ``Cov(U, B)`` since ``E[U] = 0``), factored, for
        ``|lambda| < 1``.

    Examples
    --------
    >>> cov_ub_small_N(2)
    -2*lambda*sigma**4/((lambda - 1)*(lambda + 1))
    """
    ds = noise_symbols(NN + 1)
    xs = stationary_series(NN + 1, ds)
    U = sum(xs[q] * ds[q + 1] for q in range(NN))
    B = sum(xs[q] ** 2 for q in range(NN))
    return sp.factor(generic(sp.simplify(expectation(U * B, ds))))  # E[U] = 0


def cov_ub_general() -> sp.Expr:
    """``Cov(U, B) = 2 sigma^2 gamma_0 sum_{k=1}^{N-1} (N - k) lambda^(2k-1)`` in closed form."""
    g0 = sigma ** 2 / (1 - lam ** 2)
    return sp.factor(generic(sp.simplify(
        2 * sigma ** 2 * g0 * sp.Sum((N - k) * lam ** (2 * k - 1), (k, 1, N - 1)).doit())))


def mean_term_small_N(NN: int) -> sp.Expr:
    """``E[(sum_{i<=N} x_i)(sum_{i<=N} delta_{i+1})]`` at ``N = NN`` (stationary start).

    Parameters
    ----------
    NN : int
        Number of pairs ``N`` (>= 1; keep it small).

    Returns
    -------
    sympy.Expr
        The expectation, factored.

    Examples
    --------
    >>> mean_term_small_N(2)
    sigma**2
    """
    ds = noise_symbols(NN + 1)
    xs = stationary_series(NN + 1, ds)
    return sp.factor(sp.simplify(expectation(sum(xs[:NN]) * sum(ds[1:NN + 1]), ds)))


def mean_term_general() -> sp.Expr:
    """``sigma^2 sum_{m=0}^{N-2} (N - 1 - m) lambda^m`` in closed form."""
    mm = sp.Symbol("m", integer=True, nonnegative=True)
    return sp.factor(generic(sp.simplify(
        sigma ** 2 * sp.Sum((N - 1 - mm) * lam ** mm, (mm, 0, N - 2)).doit())))


def bias_known_mean_delta() -> sp.Expr:
    """Ratio-expansion bias of (3.1) at ``N`` pairs: ``-Cov(U, B) / E[B]^2``."""
    g0 = sigma ** 2 / (1 - lam ** 2)
    return sp.factor(sp.simplify(-cov_ub_general() / (N * g0) ** 2))


def bias_mean_removed_delta() -> sp.Expr:
    """Ratio-expansion bias of (S1): ``E[U']/E[B] - Cov(U, B)/E[B]^2`` to first order."""
    g0 = sigma ** 2 / (1 - lam ** 2)
    return sp.factor(sp.simplify(-mean_term_general() / N / (N * g0) + bias_known_mean_delta()))


def generic(expr: sp.Expr) -> sp.Expr:
    """``expr`` with every ``Piecewise`` replaced by its generic (otherwise) branch.

    Symbolic summation splits off measure-zero cases such as ``lambda^2 = 1``;
    the results here are for ``|lambda| < 1``.

    Parameters
    ----------
    expr : sympy.Expr
        Any expression.

    Returns
    -------
    sympy.Expr
        ``expr`` with each ``Piecewise`` replaced by its last branch.

    Examples
    --------
    >>> generic(sp.Piecewise((1, sp.Eq(lam, 1)), (lam, True)))
    lambda
    """
    return expr.replace(lambda a: isinstance(a, sp.Piecewise), lambda a: a.args[-1].expr)


def leading_order(expr: sp.Expr) -> sp.Expr:
    """``lim_{N -> oo} N * expr`` for ``|lambda| < 1`` (powers ``lambda^(cN)`` vanish).

    Parameters
    ----------
    expr : sympy.Expr
        An ``O(1/N)`` expression in ``N`` and ``lambda``.

    Returns
    -------
    sympy.Expr
        The coefficient of ``1/N``, factored.

    Examples
    --------
    >>> leading_order(1 / N + lam ** N / N ** 2)
    1
    """
    e = generic(expr).replace(lambda a: a.is_Pow and a.base == lam and a.exp.has(N),
                              lambda a: sp.Integer(0))
    return sp.factor(sp.limit(sp.simplify(N * e), N, sp.oo))


def thesis_adjustment_expr() -> sp.Expr:
    """The adjustment of (3.6)/(3.7): ``(lambda^3 - lambda^(2M+1)) / ((M-1)(1-lambda^2))``."""
    return (lam ** 3 - lam ** (2 * M + 1)) / ((M - 1) * (1 - lam ** 2))


# ----------------------------------------------------------------------------- coloured noise
rho = sp.Symbol("rho", real=True)
q = sp.Symbol("q", positive=True)


def stationary_gamma(A: sp.Matrix, W: sp.Matrix) -> sp.Matrix:
    """Symbolic stationary covariance ``Gamma = A Gamma A^T + W`` (solved for symmetric Gamma).

    Parameters
    ----------
    A : sympy.Matrix
        Square transition matrix (stable).
    W : sympy.Matrix
        Symmetric noise covariance of the same size.

    Returns
    -------
    sympy.Matrix
        The symmetric solution ``Gamma`` of the discrete Lyapunov equation,
        factored.

    Raises
    ------
    IndexError
        If the linear system has no solution (e.g. an eigenvalue pair with
        product 1).

    Examples
    --------
    >>> stationary_gamma(sp.Matrix([[lam]]), sp.Matrix([[sigma ** 2]]))[0, 0]
    -sigma**2/((lambda - 1)*(lambda + 1))
    """
    n_ = A.shape[0]
    g = sp.symbols(f"g0:{n_ * (n_ + 1) // 2}")
    G = sp.zeros(n_, n_)
    c = 0
    for r in range(n_):
        for s in range(r, n_):
            G[r, s] = G[s, r] = g[c]
            c += 1
    sol = sp.solve(list(G - A * G * A.T - W), g, dict=True)[0]
    return G.subs(sol).applyfunc(sp.factor)


def lag1_plim(A: sp.Matrix, W: sp.Matrix, C: sp.Matrix) -> sp.Expr:
    """Probability limit ``E[y_{k+1} y_k] / E[y_k^2]`` of the lag-one regression on ``y = C z``.

    ``z_{k+1} = A z_k + w_{k+1}``, ``Cov(w) = W``, stationary.  Every estimator
    of (3.1), (3.3), (S1) converges to it (their denominators differ by O(1)
    terms, their means by O(1/M)).

    Parameters
    ----------
    A : sympy.Matrix
        Square transition matrix (stable).
    W : sympy.Matrix
        Noise covariance.
    C : sympy.Matrix
        ``(1, n)`` output row.

    Returns
    -------
    sympy.Expr
        The limit, factored.

    Examples
    --------
    >>> lag1_plim(sp.Matrix([[lam]]), sp.Matrix([[sigma ** 2]]), sp.Matrix([[1]]))
    lambda
    """
    G = stationary_gamma(A, W)
    return sp.factor(sp.simplify((C * A * G * C.T)[0, 0] / (C * G * C.T)[0, 0]))


def plim_process_ar1() -> sp.Expr:
    """AR(1) noise added each cycle: ``x_{k+1} = lambda x_k + u_{k+1}``, ``u_{k+1} = rho u_k + e``.

    State ``z = (x, u)``: ``A = [[lambda, rho], [0, rho]]``, both rows driven by ``e``.
    """
    A = sp.Matrix([[lam, rho], [0, rho]])
    return lag1_plim(A, sigma ** 2 * sp.ones(2, 2), sp.Matrix([[1, 0]]))


def plim_measurement_ar1() -> sp.Expr:
    """AR(1) measurement noise: ``y_k = x_k + v_k``, ``v_{k+1} = rho v_k + w``.

    ``Var w = q sigma^2`` with ``sigma^2`` the variance of the map's noise.
    """
    A = sp.diag(lam, rho)
    return lag1_plim(A, sp.diag(sigma ** 2, q * sigma ** 2), sp.Matrix([[1, 1]]))


# ----------------------------------------------------------------------------- 2x2 eigen-quantities
def eigen_2x2(sign: int) -> tuple[sp.Expr, sp.Expr, tuple[sp.Symbol, ...]]:
    """Eigenvalue and eigenvector direction angle of ``J = [[a, b], [c, d]]``, ``+-`` root.

    The eigenvector ``(b, lambda - a)`` has the angle ``atan((lambda - a)/b)``
    to the first axis (defined modulo pi; real eigenvalues, ``b != 0``).

    Parameters
    ----------
    sign : {1, -1}
        Which root of the characteristic polynomial.

    Returns
    -------
    eigenvalue : sympy.Expr
        ``(a + d +- sqrt((a - d)^2 + 4 b c)) / 2``.
    angle : sympy.Expr
        ``atan((eigenvalue - a) / b)`` [rad].
    entries : tuple of sympy.Symbol
        The symbols ``(J_11, J_12, J_21, J_22)`` used.

    Examples
    --------
    >>> ev, angle, (a, b, c, d) = eigen_2x2(1)
    >>> ev.subs({a: 2, b: 1, c: 0, d: 1})
    2
    """
    a, b, c, d = sp.symbols("J_11 J_12 J_21 J_22", real=True)
    ev = (a + d + sign * sp.sqrt((a - d) ** 2 + 4 * b * c)) / 2
    return ev, sp.atan((ev - a) / b), (a, b, c, d)


# ----------------------------------------------------------------------------- (3.7), (3.14)
lam_yw = sp.Symbol("lambda_YW", real=True)
lam_burg = sp.Symbol("lambda_Burg", real=True)
