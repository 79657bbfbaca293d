"""Assemble the floquet derivation: named equations with provenance (SymPy only).

Every closed form is derived (minimised criteria, exact expectations,
symbolic sums) and cross-checked inside the derivation: a small-``n``
exact expectation that disagrees with the closed form stops the build.
"""

from __future__ import annotations

import sympy as sp

from symgait.floquet import bias as B
from symgait.floquet.bias import lam_burg, lam_yw
from symgait.floquet.printed import M_SCALAR, M_VECTOR, printed_forms
from symgait.symbolic.derivation import DerivationSet
from symgait.symbolic.equation import Equation

K = "khazenifard2017:"
ZERO_START = "zero start x_1 = delta_1 (S9)"
STATIONARY = "stationary start (x_1 has variance sigma^2/(1 - lambda^2))"
NOISE = "independent zero-mean noise of variance sigma^2, any distribution"


def _same(a: sp.Expr, b: sp.Expr, what: str) -> None:
    diff = sp.simplify(sp.expand(a - b))
    if isinstance(diff, sp.MatrixBase):
        ok = all(sp.simplify(e) == 0 for e in diff)
    else:
        ok = diff == 0
    if not ok:
        raise AssertionError(f"derivation self-check failed: {what}")


def derive() -> DerivationSet:
    """The floquet derivation (slow: about 20 s; cached by :mod:`symgait.symbolic.cache`)."""
    eqs = (_model_equations() + _estimator_equations() + _thesis_bias_equations()
           + _first_order_equations() + _correction_equations() + _coloured_equations()
           + _eigen_equations() + _moduli_equations())
    notes = (
        "Khazenifard (2017), *Improved Measure of Orbital Stability of Rhythmic Motions*, "
        "chapters 2-4 and appendix S1 (seed `000_a4ab134156a9ec65.txt`).  Estimators are "
        "derived as minimisers; the appendix's bias approximations are re-derived by exact "
        "expectation (small n) and symbolic summation, which shows what they are; the "
        "first-order biases come from the ratio expansion E[U/B] = E[U]/E[B] - "
        "Cov(U,B)/E[B]^2 + O(N^-2).  Equations labelled `D.` are ours.")
    return DerivationSet("floquet", "Floquet multipliers from noisy stride data",
                         eqs, printed=printed_forms(), notes=notes)


def _model_equations() -> list[Equation]:
    """Models."""
    lam, x = B.lam, B.x
    eqs: list[Equation] = []
    delta = sp.IndexedBase("delta")
    k = sp.Symbol("K", integer=True)
    eqs.append(Equation(K + "2.6", "ar1_map", sp.Eq(x[k + 1], lam * x[k] + delta[k + 1]),
                        "one-dimensional linearised return map with noise",
                        assumptions=(NOISE,)))
    Jm, Xk, Dk = sp.MatrixSymbol("J", 2, 2), sp.MatrixSymbol("X_K", 2, 1), sp.MatrixSymbol(
        "Delta_K+1", 2, 1)
    eqs.append(Equation(K + "2.8", "var1_map", sp.MatMul(Jm, Xk) + Dk,
                        "multi-dimensional linearised return map (VAR(1))", lhs="X_{K+1}"))
    return eqs


def _estimator_equations() -> list[Equation]:
    """Estimators, derived as minimisers and checked against the general forms."""
    eqs: list[Equation] = []
    for m in (3, M_SCALAR):
        _same(B.derived_yw(m), B.at_M(B.yw_general(), m), f"(3.1) at M={m}")
        _same(B.derived_ls(m), B.at_M(B.ls_general(), m), f"(S1) at M={m}")
        _same(B.derived_burg(m), B.at_M(B.burg_general(), m), f"(3.3) at M={m}")
    _same(B.derived_var_yw(M_VECTOR), B.var_yw_closed(M_VECTOR), "matrix (3.2) at M=4")
    eqs.append(Equation(K + "3.1", "lambda_yw", B.yw_general(),
                        "Yule-Walker estimate as printed: least squares through the fixed point",
                        lhs=r"\hat{\lambda}_{YW}",
                        assumptions=("minimises sum_{i<M} (x_{i+1} - lambda x_i)^2",),
                        derived_from=(K + "2.6",)))
    eqs.append(Equation(K + "S1", "lambda_ls", B.ls_general(),
                        "least squares with the two means removed (regression with intercept)",
                        lhs=r"\hat{\lambda}_{LS}",
                        assumptions=("minimises sum_{i<M} (x_{i+1} - a - lambda x_i)^2",),
                        derived_from=(K + "2.6",)))
    eqs.append(Equation(K + "3.3", "lambda_burg", B.burg_general(),
                        "Burg estimate: minimiser of forward plus backward prediction errors",
                        lhs=r"\hat{\lambda}_{Burg}",
                        assumptions=("minimises sum_{i<M} (x_{i+1} - k x_i)^2 "
                                     "+ (x_i - k x_{i+1})^2",),
                        derived_from=(K + "2.6",)))
    C1, Sf, Sb = (sp.MatrixSymbol(s, 2, 2) for s in ("C_1", "S_f", "S_b"))
    eqs.append(Equation(K + "3.2", "J_yw", sp.MatMul(C1, sp.Inverse(Sf)),
                        "matrix Yule-Walker / least squares through the fixed point, "
                        "C_1 = sum_{i<M} X_{i+1} X_i^T, S_f = sum_{i<M} X_i X_i^T",
                        lhs=r"\hat{J}_{YW}",
                        assumptions=("minimises sum_{i<M} |X_{i+1} - J X_i|^2 (solved at M = 4, "
                                     "d = 2 and checked)",),
                        derived_from=(K + "2.8",)))
    eqs.append(Equation(K + "3.4", "J_burg", sp.MatMul(C1, sp.Inverse((Sf + Sb) / 2)),
                        "matrix reading of Burg (3.3), S_b = sum_{i>1} X_i X_i^T",
                        lhs=r"\hat{J}_{Burg}",
                        assumptions=("reduces to (3.3) for d = 1",),
                        derived_from=(K + "3.3",)))
    return eqs


def _thesis_bias_equations() -> list[Equation]:
    """What (S11) and (S16) are: exact small-n expectations vs closed forms."""
    lam, M, n, sigma = B.lam, B.M, B.n, B.sigma
    eqs: list[Equation] = []
    s11 = B.s11_closed()
    s16 = B.s16_closed()
    for nn in (3, 4, 5, 6):
        _same(B.s11_small_n(nn), s11.subs(n, nn), f"(S11) at n={nn}")
        _same(B.s16_small_n(nn), s16.subs(n, nn), f"(S16) at n={nn}")
    g0 = sigma ** 2 / (1 - lam ** 2)
    eqs.append(Equation(K + "S2", "gamma0", g0, "stationary variance of the AR(1) map",
                        lhs=r"\sigma_x^2", assumptions=("|lambda| < 1",),
                        derived_from=(K + "2.6",)))
    eqs.append(Equation(
        K + "S11", "s11", s11,
        "(S11): E[numerator of (S6)] with a zero start divided by the stationary "
        "denominator (S2); not the bias of (S1) (it omits the numerator-denominator "
        "covariance, -2 lambda/(n-1) to first order)",
        lhs=r"\frac{1-\lambda^2}{(n-1)\sigma^2} E\left[\sum x_i \delta_{i+1} - "
            r"\bar{x}\sum \delta_{i+1}\right]",
        assumptions=(ZERO_START, NOISE, "E[ratio] replaced by ratio with (S2)",
                     "exact expectation checked for n = 3..6"),
        derived_from=(K + "S1", K + "S2")))
    eqs.append(Equation(
        K + "S16", "s16", s16,
        "(S16): E[sum x_i x_{i+1}] with a zero start divided by the stationary denominator "
        "(S13); not E(lambda_YW)",
        lhs=r"\frac{1-\lambda^2}{(n-1)\sigma^2} E\left[\sum_{i=1}^{n-1} x_i x_{i+1}\right]",
        assumptions=(ZERO_START, NOISE, "E[ratio] replaced by ratio with (S13)",
                     "exact expectation checked for n = 3..6"),
        derived_from=(K + "3.1", K + "S2")))
    rat = B.yw_ratio_of_expectations()
    for nn in (3, 4, 5):
        _same(B.yw_ratio_of_expectations(nn), lam, f"ratio of expectations at n={nn}")
    _same(rat, lam, "ratio of expectations, general n")
    eqs.append(Equation(
        K + "D.yw_ratio_of_expectations", "yw_ratio_of_expectations", rat,
        "E[sum x_i x_{i+1}] / E[sum x_i^2] with the same zero start in both: exactly lambda, "
        "so (S16)'s 'bias' is an artefact of mixing the transient numerator with the "
        "stationary denominator",
        lhs=r"\frac{E[\sum x_i x_{i+1}]}{E[\sum x_i^2]}", assumptions=(ZERO_START, NOISE),
        derived_from=(K + "S16",)))
    eqs.append(Equation(K + "3.5", "bias_3_5", s11.subs(n, M),
                        "(3.5) = (S11) with n = M", lhs=r"(3.5)", derived_from=(K + "S11",)))
    eqs.append(Equation(K + "3.6", "bias_3_6", sp.factor(s16.subs(n, M) - lam),
                        "(3.6) = (S16) - lambda with n = M", lhs=r"(3.6)",
                        derived_from=(K + "S16",)))
    return eqs


def _first_order_equations() -> list[Equation]:
    """First order in 1/N: ratio expansion, stationary start."""
    lam, M, N = B.lam, B.M, B.N
    eqs: list[Equation] = []
    cov_ub = B.cov_ub_general()
    mterm = B.mean_term_general()
    for NN in (2, 3, 4):
        _same(B.cov_ub_small_N(NN), cov_ub.subs(N, NN), f"Cov(U,B) at N={NN}")
        _same(B.mean_term_small_N(NN), mterm.subs(N, NN), f"mean term at N={NN}")
    eqs.append(Equation(K + "D.cov_ub", "cov_ub", cov_ub,
                        "Cov(U, B), U = sum x_i delta_{i+1} (= numerator - lambda B), "
                        "B = sum x_i^2 over N pairs; only second moments enter",
                        lhs=r"\mathrm{Cov}(U, B)",
                        assumptions=(STATIONARY, NOISE, "exact expectation checked for N = 2..4"),
                        derived_from=(K + "3.1",)))
    eqs.append(Equation(K + "D.mean_term", "mean_term", mterm,
                        "E[(sum_{i<=N} x_i)(sum_{i<=N} delta_{i+1})], the mean-removal term",
                        lhs=r"E\left[\sum x_i \sum \delta_{i+1}\right]",
                        assumptions=(STATIONARY, NOISE, "exact expectation checked for N = 2..4"),
                        derived_from=(K + "S1",)))
    dk = B.bias_known_mean_delta()
    dm = B.bias_mean_removed_delta()
    eqs.append(Equation(K + "D.yw_bias_delta", "yw_bias_delta", dk,
                        "bias of (3.1) over N pairs from the ratio expansion "
                        "-Cov(U, B)/E[B]^2 (error O(N^-2))", lhs=r"E(\hat\lambda_{YW}) - \lambda",
                        assumptions=(STATIONARY, NOISE), derived_from=(K + "D.cov_ub",)))
    eqs.append(Equation(K + "D.ls_bias_delta", "ls_bias_delta", dm,
                        "bias of (S1) over N pairs: -E[(sum x)(sum delta)]/(N E[B]) - "
                        "Cov(U, B)/E[B]^2 (error O(N^-2))", lhs=r"E(\hat\lambda_{LS}) - \lambda",
                        assumptions=(STATIONARY, NOISE),
                        derived_from=(K + "D.cov_ub", K + "D.mean_term")))
    lk = B.leading_order(dk)
    lm = B.leading_order(dm)
    _same(lk, -2 * lam, "leading order, known mean")
    _same(lm, -(1 + 3 * lam), "leading order, mean removed")
    eqs.append(Equation(K + "D.yw_bias_first_order", "yw_bias_first_order", lk / (M - 1),
                        "first-order bias of (3.1) (and of Burg (3.3)) through the known fixed "
                        "point, N = M - 1 pairs", lhs=r"E(\hat\lambda_{YW} - \lambda)",
                        assumptions=("|lambda| < 1", NOISE, "any start-up (it enters at O(N^-2))"),
                        derived_from=(K + "D.yw_bias_delta",)))
    eqs.append(Equation(K + "D.ls_bias_first_order", "ls_bias_first_order", lm / (M - 1),
                        "first-order bias of (S1) (and of (3.1) or (3.3) on mean-removed data)",
                        lhs=r"E(\hat\lambda_{LS} - \lambda)",
                        assumptions=("|lambda| < 1", NOISE),
                        derived_from=(K + "D.ls_bias_delta",)))
    return eqs


def _correction_equations() -> list[Equation]:
    """The corrections."""
    lam, M = B.lam, B.M
    eqs: list[Equation] = []
    adj = B.thesis_adjustment_expr()
    eqs.append(Equation(K + "3.7", "lambda_ahn", lam_yw + adj.subs(lam, lam_burg),
                        "Ahn-Hogan estimate: (3.1) minus the (3.6) bias evaluated at Burg",
                        lhs=r"\lambda_{Ahn}", derived_from=(K + "3.6", K + "3.3")))
    eqs.append(Equation(K + "3.14", "lambda_vaah_k", lam_yw + adj.subs(lam, lam_burg),
                        "VAAH: each eigenvalue of J_YW adjusted as in (3.7) at the paired "
                        "eigenvalue of J_Burg (minus sign of (3.6))", lhs=r"\lambda_{k,BR}",
                        derived_from=(K + "3.7", K + "3.2", K + "3.4")))
    eqs.append(Equation(K + "D.ahn_first_order_known_mean", "lambda_fo_known_mean",
                        lam_yw + 2 * lam_burg / (M - 1),
                        "first-order bias-corrected estimate through the known fixed point",
                        lhs=r"\lambda_{FO}", derived_from=(K + "D.yw_bias_first_order",)))
    eqs.append(Equation(K + "D.ahn_first_order_mean_removed", "lambda_fo_mean_removed",
                        lam_yw + (1 + 3 * lam_burg) / (M - 1),
                        "first-order bias-corrected estimate with the mean removed",
                        lhs=r"\lambda_{FO}", derived_from=(K + "D.ls_bias_first_order",)))
    Jm = sp.MatrixSymbol("J", 2, 2)
    G, Gam = sp.MatrixSymbol("G", 2, 2), sp.MatrixSymbol("Gamma_0", 2, 2)
    eqs.append(Equation(K + "D.lyapunov", "stationary_covariance",
                        sp.Eq(Gam, sp.MatMul(Jm, Gam, Jm.T) + G),
                        "stationary covariance of the VAR(1) map (discrete Lyapunov equation; "
                        "python-control dlyap)", assumptions=("all |lambda_k| < 1",),
                        derived_from=(K + "2.8",)))
    return eqs


def _moduli_equations() -> list[Equation]:
    """(3.15)/(3.16)."""
    eqs: list[Equation] = []
    J2 = sp.Matrix([[sp.Rational(1, 5), sp.Rational(1, 100)], [sp.Rational(2, 5),
                                                               sp.Rational(17, 20)]])
    ev = sorted(J2.eigenvals(), key=lambda e: float(abs(e)))
    eqs.append(Equation(K + "3.16", "moduli_3_15", sp.Matrix([sp.Abs(e) for e in ev]),
                        "moduli of the eigenvalues of J in (3.15), exact",
                        lhs=r"(|\lambda_1|, |\lambda_2|)", derived_from=(K + "3.15",)))
    return eqs


def _coloured_equations() -> list[Equation]:
    """Section 4.3: probability limits under AR(1) process or measurement noise."""
    lam, rho, q, sigma = B.lam, B.rho, B.q, B.sigma
    out = []
    proc = B.plim_process_ar1()
    # independent route: x is AR(2) with roots lambda, rho; r1 = phi1 / (1 - phi2)
    phi1, phi2 = lam + rho, -lam * rho
    _same(proc, phi1 / (1 - phi2), "process AR(1) plim vs AR(2) Yule-Walker equations")
    out.append(Equation(
        K + "D.plim_coloured_process", "plim_coloured_process", proc,
        "probability limit of (3.1), (3.3), (S1), (3.7) when the noise added each cycle is "
        "AR(1), u_{k+1} = rho u_k + e_{k+1}: the lag-one autocorrelation of an AR(2) with roots "
        "lambda and rho, not lambda (the adjustment of (3.7) is O(1/M) and cannot remove it)",
        lhs=r"\operatorname{plim} \hat{\lambda}",
        assumptions=("|lambda| < 1, |rho| < 1", "stationary", "e independent, zero mean",
                     "checked against the AR(2) Yule-Walker equations"),
        derived_from=(K + "2.6",)))
    meas = B.plim_measurement_ar1()
    gx, gv = sigma ** 2 / (1 - lam ** 2), q * sigma ** 2 / (1 - rho ** 2)
    _same(meas, (lam * gx + rho * gv) / (gx + gv), "measurement AR(1) plim vs direct moments")
    out.append(Equation(
        K + "D.plim_coloured_measurement", "plim_coloured_measurement", meas,
        "probability limit of (3.1), (3.3), (S1), (3.7) when AR(1) measurement noise v "
        "(v_{k+1} = rho v_k + w, Var w = q sigma^2, sigma^2 = Var delta) is added to the "
        "strides: (lambda gamma_x + rho gamma_v)/(gamma_x + gamma_v); rho = 0 is the classical "
        "attenuation lambda gamma_x/(gamma_x + gamma_v)",
        lhs=r"\operatorname{plim} \hat{\lambda}",
        assumptions=("|lambda| < 1, |rho| < 1", "stationary", "v independent of delta",
                     "checked against the direct moment ratio"),
        derived_from=(K + "2.6",)))
    return out


def _eigen_equations() -> list[Equation]:
    """Section 5.2: eigenvalues and eigenvector directions of a 2 x 2 Jacobian."""
    out = []
    for sign, tag in ((1, "plus"), (-1, "minus")):
        ev, angle, (a, b, c, d) = B.eigen_2x2(sign)
        J = sp.Matrix([[a, b], [c, d]])
        v = sp.Matrix([b, ev - a])
        _same(J * v, ev * v, f"eigenvector of the {tag} root")
        out.append(Equation(
            K + f"D.eigvec_angle_{tag}", f"eigvec_angle_{tag}", angle,
            f"direction angle of the eigenvector (b, lambda - a) of J = [[a, b], [c, d]] for the "
            f"{'+' if sign > 0 else '-'} root (modulo pi); its gradient and Hessian give the "
            "first-order (delta-method) bias of the estimated direction",
            lhs=r"\theta_" + ("+" if sign > 0 else "-"),
            assumptions=("real distinct eigenvalues", "J_12 != 0", "checked: J v = lambda v"),
            derived_from=(K + "3.2",)))
    G, Gam = (sp.MatrixSymbol(s_, 4, 4) for s_ in ("H_f", "Sigma"))
    grad = sp.MatrixSymbol("g_f", 4, 1)
    bvec = sp.MatrixSymbol("b", 4, 1)
    Nn = B.N
    out.append(Equation(
        K + "D.delta_method_bias", "delta_method_bias",
        (sp.Trace(sp.MatMul(grad.T, bvec)) + sp.Trace(sp.MatMul(G, Gam)) / 2) / Nn,
        "first-order bias of a smooth function f(J_hat) (an eigenvalue modulus or eigenvector "
        "angle) with gradient g_f and Hessian H_f: b = N (E J_hat - J) is the Nicholls-Pope "
        "bias matrix and Sigma = G kron "
        "Gamma_0^{-1} the asymptotic covariance of N^{1/2} vec(J_hat) (row-major vec)",
        lhs=r"E f(\hat J) - f(J)",
        assumptions=("|lambda_k| < 1", "f twice differentiable at J", "error O(N^-2)"),
        derived_from=(K + "D.lyapunov",)))
    return out
