"""Registered checks of the floquet model: closed forms against simulation and peer libraries.

Monte Carlo checks use >= 1e5 replications, vectorised and seeded; errors
are in standard errors of the simulated mean (tolerance 4) unless stated.
Peer-library checks import statsmodels lazily (it is in the ``[test]`` extra).
"""

from __future__ import annotations

import numpy as np

from symgait.floquet.printed import J_2D
from symgait.floquet.referees import control_variate, control_variate_1d, mc_mean
from symgait.verify.checks import CheckResult, check

MODEL = "floquet"
K = "khazenifard2017:"
REPS = 100_000


def _ds():
    from symgait.models import derivation

    return derivation(MODEL)


def _num(expr, **vals) -> float:
    import sympy as sp

    from symgait.floquet import bias as B

    syms = {"lam": B.lam, "M": B.M, "n": B.n, "N": B.N, "sigma": B.sigma, "rho": B.rho,
            "q": B.q}
    at = {syms[k]: sp.Integer(v) if isinstance(v, int) else sp.Float(v, 30)
          for k, v in vals.items()}
    return float(sp.N(expr.xreplace(at)))


# ----------------------------------------------------------------------------- peers
@check(MODEL)
def peers_statsmodels() -> list[CheckResult]:
    """Yule-Walker, Burg and VAR OLS against statsmodels where the definitions coincide."""
    from statsmodels.regression.linear_model import burg as sm_burg
    from statsmodels.regression.linear_model import yule_walker as sm_yw
    from statsmodels.tsa.api import VAR

    from symgait.floquet.estimators import burg, least_squares, yule_walker
    from symgait.floquet.montecarlo import simulate

    rng = np.random.default_rng(7)
    out = []
    e_yw = e_burg = 0.0
    for r in range(20):
        xs = simulate(rng.uniform(-0.9, 0.9), int(rng.integers(10, 200)), 1, seed=r)[0, :, 0]
        xs = xs + rng.normal()
        for demean in (True, False):
            ref = sm_yw(xs, order=1, method="mle", demean=demean, result_object=False)[0][0]
            ours = yule_walker(xs, known_mean=not demean, denominator="all")[0, 0]
            e_yw = max(e_yw, abs(ours - ref))
            refb = sm_burg(xs, order=1, demean=demean)[0][0]
            e_burg = max(e_burg, abs(burg(xs, known_mean=not demean)[0, 0] - refb))
    out.append(CheckResult("floquet.peers.yule_walker", MODEL,
                           "1-D Yule-Walker (denominator='all') vs statsmodels yule_walker "
                           "(method='mle'), max abs diff, 20 series x demean on/off",
                           "ours", "statsmodels", e_yw, 1e-10))
    out.append(CheckResult("floquet.peers.burg", MODEL,
                           "1-D Burg (3.3) vs statsmodels burg, max abs diff", "ours",
                           "statsmodels", e_burg, 1e-10))
    e_c = e_n = 0.0
    for r in range(10):
        X = simulate(J_2D, int(rng.integers(15, 150)), 1, cov=4,
                     seed=100 + r)[0] + rng.normal(size=2)
        res_c = VAR(X).fit(1, trend="c")
        e_c = max(e_c, float(np.abs(least_squares(X) - res_c.coefs[0]).max()))
        res_n = VAR(X).fit(1, trend="n")
        e_n = max(e_n, float(np.abs(yule_walker(X, known_mean=True) - res_n.coefs[0]).max()))
    out.append(CheckResult("floquet.peers.var_ols_const", MODEL,
                           "VAR least squares with means removed (S1) vs statsmodels VAR OLS "
                           "trend='c', max abs diff", "ours", "statsmodels", e_c, 1e-9))
    out.append(CheckResult("floquet.peers.var_ols_noconst", MODEL,
                           "matrix (3.1) vs statsmodels VAR OLS trend='n', max abs diff",
                           "ours", "statsmodels", e_n, 1e-9))
    return out


# ----------------------------------------------------------------------------- thesis forms
@check(MODEL)
def what_s11_s16_are() -> list[CheckResult]:
    """(S11), (S16) and the ratio of expectations against simulation of what they compute."""
    ds = _ds()
    out = []
    lamb, n = 0.6, 12

    def s6(x):
        d = x[:, 1:] - lamb * x[:, :-1]           # delta_2..delta_n
        xs = x[:, :-1]
        return (xs * d).sum(1) - xs.mean(1) * d.sum(1)

    m, se = mc_mean(lamb, n, s6, start="zero", seed=1)
    sim = (1 - lamb ** 2) / (n - 1) * m           # sigma = 1
    cf = _num(ds.expr(K + "S11"), lam=lamb, n=n)
    out.append(CheckResult("floquet.bias.s11_quantity", MODEL,
                           "(S11) vs simulated (1-l^2)/((n-1)s^2) E[(S6) numerator], zero start, "
                           "l=0.6, n=12 (error in SE)", cf, sim,
                           abs(cf - sim) / ((1 - lamb ** 2) / (n - 1) * se), 4.0))
    lamb, n = 0.9, 5
    m, se = mc_mean(lamb, n, lambda x: (x[:, :-1] * x[:, 1:]).sum(1), start="zero", seed=2)
    scale = (1 - lamb ** 2) / (n - 1)
    sim = scale * m - lamb
    minus = _num(ds.expr(K + "S16"), lam=lamb, n=n) - lamb
    plus = -(lamb ** 3 + lamb ** (2 * n + 1)) / ((n - 1) * (1 - lamb ** 2))
    out.append(CheckResult("floquet.sign_3_7_vs_3_14", MODEL,
                           "(S16) with -lambda^(2M+1) (as in 3.7) vs simulation of its quantity, "
                           "l=0.9, n=5 (error in SE)", minus, sim, abs(minus - sim) / (scale * se),
                           4.0))
    out.append(CheckResult("floquet.sign_3_14_rejected", MODEL,
                           "the +lambda^(2M+1) of (3.14) is rejected: 10 / (its distance in SE)",
                           plus, sim, 10.0 / max(abs(plus - sim) / (scale * se), 1e-300), 1.0))
    lamb, n = 0.7, 8
    num, se_n = mc_mean(lamb, n, lambda x: (x[:, :-1] * x[:, 1:]).sum(1), start="zero", seed=3)
    den, _ = mc_mean(lamb, n, lambda x: (x[:, :-1] ** 2).sum(1), start="zero", seed=3)
    out.append(CheckResult("floquet.bias.ratio_of_expectations", MODEL,
                           "E[sum x_i x_i+1]/E[sum x_i^2] = lambda (zero start), l=0.7, n=8, "
                           "simulated (error in SE of the numerator)", lamb, num / den,
                           abs(num / den - lamb) * den / se_n, 4.0))
    return out


#: replications of the 1-D control-variate checks (M = 400): the variance left after the control
#: variate is 6-85x smaller than the raw one, so the standard errors are about half those of the
#: former 1e5 raw replications at M = 200 for the same work, and the O(N^-2) remainder is 4x
#: smaller (at M = 200 it is about 17/N^2 for lambda = 0.8 with the mean removed)
CV_REPS = 15_000


@check(MODEL)
def first_order_biases() -> list[CheckResult]:
    """Derived first-order biases against Monte Carlo (stationary start, control variate)."""
    from symgait.floquet.estimators import burg, least_squares, yule_walker
    from symgait.floquet.montecarlo import chunked_mean, simulate

    ds = _ds()
    out = []
    M = 400
    cases = [
        ("yw_known_mean", "D.yw_bias_first_order", lambda x: yule_walker(x, known_mean=True)),
        ("burg_known_mean", "D.yw_bias_first_order", lambda x: burg(x, known_mean=True)),
        ("ls_mean_removed", "D.ls_bias_first_order", lambda x: least_squares(x)),
        ("yw_mean_removed", "D.ls_bias_first_order", lambda x: yule_walker(x)),
    ]
    for s, lamb in enumerate((0.2, 0.5, 0.8)):
        def draw(rng, k, lamb=lamb):
            X = simulate(lamb, M, k, start="stationary", rng=rng)
            cv = control_variate_1d(X, lamb)
            return np.stack([est(X)[:, 0, 0] - cv for _, _, est in cases], axis=1)

        m, se = chunked_mean(draw, CV_REPS, seed=10 + s)
        for q, (name, eq, _) in enumerate(cases):
            cf = _num(ds.expr(K + eq), lam=lamb, M=M)
            # allowance for the O(N^-2) remainder: 6/N^2
            err = max(abs(m[q] - lamb - cf) - 6.0 / (M - 1) ** 2, 0.0) / se[q]
            out.append(CheckResult(f"floquet.bias.{name}.l{lamb}", MODEL,
                                   f"first-order bias vs simulated, lambda={lamb}, M={M}, "
                                   f"{CV_REPS} replications with a control variate "
                                   "(error in SE beyond 6/N^2)", cf, m[q] - lamb, err, 4.0))
    return out


@check(MODEL)
def corrected_estimators() -> list[CheckResult]:
    """First-order corrected Ahn/VAAH: residual bias is O(1/N^2); thesis (3.7) is not."""
    from symgait.floquet.estimators import ahn_hogan

    out = []
    for corr, lamb, M in (("first-order", 0.8, 60), ("thesis", 0.3, 60)):
        m, se = mc_mean(lamb, M, lambda x, c=corr: ahn_hogan(x[..., None], known_mean=True,
                                                         correction=c)[:, 0, 0], seed=21)
        b = m - lamb
        if corr == "first-order":
            out.append(CheckResult("floquet.bias.ahn_first_order_residual", MODEL,
                                   "ahn with first-order correction: |bias| <= 4 SE + 6/N^2, "
                                   f"l={lamb}, M={M} (error in SE beyond 6/N^2)", 0.0, b,
                                   max(abs(b) - 6.0 / (M - 1) ** 2, 0.0) / se, 4.0))
        else:
            yw = -2 * lamb / (M - 1)
            out.append(CheckResult("floquet.bias.ahn_thesis_keeps_bias", MODEL,
                                   "ahn (3.7): fraction of the first-order YW bias it leaves, "
                                   f"l={lamb}, M={M} (must stay > 0.5: the erratum)",
                                   yw, b, 0.5 / max(b / yw, 1e-300), 1.0))
    return out


@check(MODEL)
def vector_bias() -> list[CheckResult]:
    """VAR(1) first-order biases (matrix, eigenvalue moduli, eigenvector angles) vs 2-D Monte Carlo.

    One simulation of (3.15) at M = 400 (stationary start, control variate)
    feeds the Nicholls-Pope matrix bias (with dlyap's Gamma_0) and the
    delta-method biases of the moduli and eigenvector directions.
    """
    from symgait.floquet.eigvec import eigen_first_order, eigen_quantities, wrap_angle
    from symgait.floquet.estimators import least_squares, yule_walker
    from symgait.floquet.montecarlo import chunked_mean, simulate
    from symgait.floquet.var_bias import (
        first_order_bias,
        stationary_covariance,
        stationary_covariance_batch,
    )

    J = np.array(J_2D)
    G = 4 * np.eye(2)
    out = []
    g_ref = stationary_covariance(J, G)
    g_k = stationary_covariance_batch(J, G)
    out.append(CheckResult("floquet.var.lyapunov", MODEL,
                           "Gamma_0 by Kronecker solve vs python-control dlyap (3.15), max rel",
                           float(g_k[0, 0]), float(g_ref[0, 0]),
                           float(np.abs(g_k - g_ref).max() / np.abs(g_ref).max()), 1e-12))
    M, reps = 400, 12_000
    N = M - 1
    cases = (("known_mean", True, lambda x: yule_walker(x, known_mean=True)),
             ("mean_removed", False, least_squares))
    delta = {known: eigen_first_order(J, G, N, known_mean=known) for _, known, _ in cases}
    truth = eigen_quantities(J)

    def draw(rng, k):
        # one set of series for both estimators and all quantities
        X = simulate(J, M, k, cov=G, start="stationary", rng=rng)
        cv = control_variate(X, J, G)
        cols = []
        for _, known, est in cases:
            Jh = est(X)
            e = eigen_quantities(Jh) - truth
            e[:, :2] = wrap_angle(e[:, :2])
            cols += [(Jh - J - cv).reshape(k, 4), e - cv.reshape(k, 4) @ delta[known].gradient]
        return np.concatenate(cols, axis=1)

    m_all, se_all = chunked_mean(draw, reps, chunk=5000, seed=31)
    for q, (name, known, _) in enumerate(cases):
        m, se = m_all[8 * q:8 * q + 4], se_all[8 * q:8 * q + 4]
        cf = first_order_bias(J, G, N, known_mean=known).ravel()
        err = float(np.max(np.maximum(np.abs(m - cf) - 30.0 / N ** 2, 0) / se))
        out.append(CheckResult(f"floquet.var.first_order_{name}", MODEL,
                               f"VAR(1) first-order bias matrix (3.15), M={M}, {reps} "
                               "replications with a control variate, max over entries (error "
                               "in SE beyond 30/N^2)", float(cf[3]), float(m[3]), err, 4.0))
        m, se = m_all[8 * q + 4:8 * q + 8], se_all[8 * q + 4:8 * q + 8]
        pred = delta[known].bias
        # the O(N^-2) remainder: 25/N of the first-order term (measured 10-25/N at M = 200-800)
        err = float(np.max(np.maximum(np.abs(m - pred) - 25.0 * np.abs(pred) / N, 0) / se))
        out.append(CheckResult(f"floquet.eigvec.first_order_{name}", MODEL,
                               "delta-method first-order bias of the eigenvector angles and "
                               f"moduli of (3.15), M={M}, vs simulated, max over the four "
                               "(error in SE beyond 25/N of the prediction)",
                               float(pred[0]), float(m[0]), err, 4.0))
    ds = _ds()
    err = 0.0
    for lamb in (-0.7, 0.1, 0.55, 0.9):
        for known, eq in ((True, "D.yw_bias_first_order"), (False, "D.ls_bias_first_order")):
            v = first_order_bias(np.array([[lamb]]), np.array([[1.0]]), 19, known_mean=known)
            err = max(err, abs(float(v[0, 0]) - _num(ds.expr(K + eq), lam=lamb, M=20)))
    out.append(CheckResult("floquet.var.reduces_to_1d", MODEL,
                           "matrix first-order bias with d = 1 vs the SymPy-derived 1-D forms",
                           "matrix", "sympy", err, 1e-12))
    out.append(_eigen_derivatives(ds, J))
    return out


def _eigen_derivatives(ds, J: np.ndarray) -> CheckResult:
    """Finite-difference gradient/Hessian of the angles vs SymPy's of D.eigvec_angle_*."""
    import sympy as sp

    from symgait.floquet.eigvec import derivatives, direction_angles

    grad, hess = derivatives(lambda A: np.radians(direction_angles(A)), J)
    err = 0.0
    for col, tag in ((0, "plus"), (1, "minus")):    # 0.856 is the + root, 0.194 the - root
        expr = ds.expr(K + f"D.eigvec_angle_{tag}")
        syms = sorted(expr.free_symbols, key=lambda v: v.name)       # J_11, J_12, J_21, J_22
        f = sp.lambdify(syms, [sp.diff(expr, a) for a in syms]
                        + [sp.diff(expr, a, b) for a in syms for b in syms], "math")
        vals = np.array(f(*J.ravel()))
        g, H = vals[:4], vals[4:].reshape(4, 4)
        err = max(err, float(np.abs(g - grad[:, col]).max() / np.abs(g).max()),
                  float(np.abs(H - hess[:, :, col]).max() / np.abs(H).max()))
    return CheckResult("floquet.eigvec.derivatives", MODEL,
                       "eigenvector-angle gradient and Hessian at (3.15): central differences "
                       "(used by the delta method) vs SymPy derivatives of D.eigvec_angle_*, "
                       "max relative", "sympy", "differences", err, 1e-5)


@check(MODEL)
def moduli_and_vaah_edge_cases() -> list[CheckResult]:
    """(3.16) moduli; VAAH with complex and repeated eigenvalues."""
    import sympy as sp

    from symgait.floquet.estimators import cluster_adjust, vaah, vaah_multipliers
    from symgait.floquet.montecarlo import simulate

    ds = _ds()
    exact = [float(sp.N(v)) for v in ds.expr(K + "3.16")]
    num = sorted(np.abs(np.linalg.eigvals(np.array(J_2D))))
    out = [CheckResult("floquet.moduli_3_16", MODEL, "derived |eig(J)| of (3.15) vs numpy eig",
                       exact[1], num[1], max(abs(a - b) for a, b in zip(exact, num,
                                                                        strict=True)), 1e-12)]
    R = np.array([[0.6, -0.5], [0.5, 0.6]])           # rotation: complex pair 0.6 +- 0.5 i
    X = simulate(R, 60, 500, seed=5)
    w = vaah_multipliers(X)
    Jb = vaah(X)
    err = float(np.max(np.abs(w[:, 0] - np.conj(w[:, 1]))))
    err = max(err, float(np.max(np.abs(np.sort_complex(np.linalg.eigvals(Jb)) -
                                       np.sort_complex(w)))))
    out.append(CheckResult("floquet.vaah.complex_pair", MODEL,
                           "VAAH on a rotation map: multipliers stay a conjugate pair and equal "
                           "eig of the (real) bias-reduced J, max abs", "conj", "eig", err, 1e-9))
    # Jordan block: the cluster form is J + t I; near a split it is continuous in J;
    # with a further distinct eigenvalue the projectors give eigenvalues w + t.
    Jj = np.array([[0.5, 1.0], [0.0, 0.5]])
    cl = cluster_adjust(Jj, np.array([0.5, 0.5], complex), np.array([0.1, 0.1], complex))
    e1 = float(np.abs(cl - (Jj + 0.1 * np.eye(2))).max())
    Jn = np.array([[0.5, 1.0], [0.0, 0.5 + 1e-6]])
    wv, V = np.linalg.eig(Jn)
    e2 = float(np.abs(np.real((V * (wv + 0.1)) @ np.linalg.inv(V)) - cl).max())
    J3 = np.array([[0.5, 1.0, 0.2], [0.0, 0.5, 0.3], [0.0, 0.0, -0.4]])
    c3 = cluster_adjust(J3, np.array([0.5, 0.5, -0.4], complex),
                         np.array([0.1, 0.1, 0.05], complex))
    e3 = float(np.abs(np.sort(np.linalg.eigvals(c3).real) - [-0.35, 0.6, 0.6]).max())
    e4 = float(np.abs(c3 @ J3 - J3 @ c3).max())
    out.append(CheckResult("floquet.vaah.repeated_eigenvalue", MODEL,
                           "VAAH at Jordan blocks (Riesz cluster projectors): J + tI, continuity "
                           "at a 1e-6 split, eigenvalues w + t and commuting with J (3x3), max",
                           "cluster", "exact", max(e1, e2, e3, e4), 1e-5))
    return out


@check(MODEL)
def noise_level() -> list[CheckResult]:
    """Section 4.2 on the linear maps: the level does not matter, the shape of the noise does."""
    from symgait.floquet.eigvec import eigen_first_order
    from symgait.floquet.estimators import yule_walker
    from symgait.floquet.montecarlo import chunked_mean, simulate
    from symgait.floquet.noise_level import level_study, scale_invariance

    out = [CheckResult("floquet.noise_level.scale_invariance", MODEL,
                       "section 4.2: every estimate of every method (1-D lambda = 0.2, 0.4, 0.8 "
                       "and (3.15)) from the same draws at noise variances 0.01, 2, 4, 100, max "
                       "abs change", 0.0, "simulated", scale_invariance(), 1e-10)]
    rows = level_study(Ms=(10, 30), reps=1000, seed=4242)
    worst = max(rows, key=lambda r: abs(r.z))
    out.append(CheckResult("floquet.noise_level.variances_2_and_4", MODEL,
                           "section 4.2 design (variance 2 vs 4, normal, 1000 replications, "
                           "M = 10, 30, independent streams): largest bias difference of any "
                           f"method and multiplier in SE of the difference ({worst.system}, "
                           f"{worst.method}, M = {worst.M})", 0.0, worst.z, abs(worst.z), 4.0))
    # the shape of G matters: first-order bias of the moduli under G = diag(9, 1)
    J, G, M, reps = np.array(J_2D), np.diag([9.0, 1.0]), 400, 8_000
    N = M - 1
    pred = eigen_first_order(J, G, N, known_mean=True)
    ref = eigen_first_order(J, 4 * np.eye(2), N, known_mean=True)
    truth = np.abs(np.linalg.eigvals(J))[::-1]           # decreasing: 0.856, 0.194

    def draw(rng, k):
        X = simulate(J, M, k, cov=G, start="stationary", rng=rng)
        w = np.sort(np.abs(np.linalg.eigvals(yule_walker(X, known_mean=True))), axis=-1)[:, ::-1]
        return w - truth - control_variate(X, J, G).reshape(k, 4) @ pred.gradient[:, 2:]

    m, se = chunked_mean(draw, reps, chunk=5000, seed=77)
    err = float(np.max(np.maximum(np.abs(m - pred.bias[2:]) - 25 * np.abs(pred.bias[2:]) / N,
                                  0) / se))
    out.append(CheckResult("floquet.noise_level.shape", MODEL,
                           f"bias of |lambda_2| of (3.15) under G = diag(9, 1): first order "
                           f"{pred.bias[3]:.2e} (with G = 4 I: {ref.bias[3]:.2e}) vs simulated, "
                           f"both moduli, M = {M}, {reps} replications with a control variate "
                           "(error in SE beyond 25/N of the prediction)",
                           float(pred.bias[3]), float(m[1]), err, 4.0))
    return out


@check(MODEL)
def coloured_noise() -> list[CheckResult]:
    """Section 4.3: probability limits under AR(1) process and measurement noise vs simulation."""
    from symgait.floquet.coloured import coloured_plim, simulate_coloured
    from symgait.floquet.estimators import burg, least_squares, yule_walker

    ds = _ds()
    out = []
    err = 0.0
    for lamb, rho, q in ((0.5, 0.5, 1.0), (-0.3, 0.7, 0.5), (0.9, -0.4, 2.0)):
        for kind, eq in (("process", "D.plim_coloured_process"),
                         ("measurement", "D.plim_coloured_measurement")):
            num = coloured_plim(lamb, 1.0, rho=rho, kind=kind, ratio=q)[0, 0]
            err = max(err, abs(num - _num(ds.expr(K + eq), lam=lamb, rho=rho, q=q)))
    out.append(CheckResult("floquet.coloured.plim_1d_sympy", MODEL,
                           "probability limit by the augmented Lyapunov equation (d = 1) vs the "
                           "SymPy-derived D.plim_coloured_process/measurement, 3 parameter sets, "
                           "max abs", "lyapunov", "sympy", err, 1e-12))
    M = 10_000
    ests = (("yw", lambda X: yule_walker(X, known_mean=True)),
            ("burg", lambda X: burg(X, known_mean=True)), ("ls", least_squares))
    cases = ((0.5, 1.0, 0.5, "process", 1.0, 200), (0.8, 1.0, 0.6, "measurement", 0.5, 200),
             (np.array(J_2D), 4.0, 0.4, "process", 1.0, 60),
             (np.array(J_2D), 4.0, -0.5, "measurement", 0.5, 60))
    for s, (J, cov, rho, kind, ratio, reps) in enumerate(cases):
        Y = simulate_coloured(J, M, reps, rho=rho, kind=kind, ratio=ratio, cov=cov, seed=[90, s])
        P = coloured_plim(J, cov, rho=rho, kind=kind, ratio=ratio)
        worst = 0.0
        for _, est in ests:
            E = est(Y)
            m, se = E.mean(axis=0), E.std(axis=0, ddof=1) / np.sqrt(reps)
            # allowance for the finite-sample bias, about (1 + 3 |plim|)/M <= 4/M: 5/M
            worst = max(worst, float(np.max(np.maximum(np.abs(m - P) - 5.0 / M, 0) / se)))
        dim = "1-D" if np.ndim(J) == 0 else "2-D (3.15)"
        shift = float(np.max(np.abs(P - np.atleast_2d(J))))
        out.append(CheckResult(f"floquet.coloured.plim_{kind}_{'1d' if np.ndim(J) == 0 else '2d'}",
                               MODEL,
                               f"{dim} {kind} AR(1) noise rho = {rho}: YW, Burg, LS at M = {M} "
                               f"({reps} series) vs the probability limit (shift from J "
                               f"{shift:.3f}), max over estimators and entries (error in SE "
                               "beyond 5/M)", float(np.ravel(P)[0]), "simulated", worst, 4.0))
    return out


#: tolerance on |coverage - 0.90| with 1000 datasets: 3.5 SE (0.0095) + 0.002 for the
#: quantile discreteness of 200 resamples
COVER_TOL = 0.035


def _coverage_results(cases, datasets: int, kinds=("bias-corrected",)) -> list[CheckResult]:
    from symgait.floquet.bootstrap import coverage

    out = []
    for J, M, method in cases:
        dim = "1-D l=" + str(J) if np.ndim(J) == 0 else "2-D map (3.15)"
        for kind in kinds:
            c = coverage(J, M, datasets, 200, method, level=0.90, kind=kind, seed=7)
            tag = f"{'1d_l' + str(J) if np.ndim(J) == 0 else '2d'}_M{M}"
            if kind == "bias-corrected":
                tol = COVER_TOL
                out.append(CheckResult(
                    f"floquet.bootstrap.coverage.{tag}", MODEL,
                    f"90% bias-corrected bootstrap interval of max |multiplier|, {dim}, M={M}, "
                    f"{method}, mean removed, {datasets} datasets x 200 resamples: "
                    f"|coverage - 0.90| (tolerance {tol:.3f})", 0.90, c, abs(c - 0.90), tol))
            else:
                out.append(CheckResult(
                    f"floquet.bootstrap.basic_undercovers.{tag}", MODEL,
                    f"90% basic interval, {dim}, M={M}: simulated coverage / (0.90 - "
                    f"{COVER_TOL}); <= 1 confirms the documented under-coverage at short M",
                    0.90, c, c / (0.90 - COVER_TOL), 1.0))
    return out


@check(MODEL)
def bootstrap_coverage() -> list[CheckResult]:
    """Coverage of the 90% bias-corrected bootstrap interval of the largest modulus."""
    return _coverage_results([(0.6, 100, "yw"), (J_2D, 60, "vaah")], 1000)


@check(MODEL, heavy=True)
def bootstrap_coverage_full() -> list[CheckResult]:
    """Coverage of both interval kinds at short and long M, 1-D and 2-D, 2000 datasets."""
    long = [(0.6, 100, "yw"), (J_2D, 60, "vaah")]
    short = [(0.8, 30, "yw"), (J_2D, 30, "vaah")]
    return (_coverage_results(long, 2000)
            + _coverage_results(short, 2000, kinds=("bias-corrected", "basic")))
