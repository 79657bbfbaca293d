"""Printed versus derived for the floquet model, plus the errata Monte Carlo settles.

Formula errata come from :func:`symgait.symbolic.compare_printed`; the
others (biases that the printed closed forms do not predict, the printed
moduli (3.16), Tables 1-6, Table 3's caption) are built directly with
numbers from seeded simulations (rounded to 4 significant digits so the
generated ``docs/errata.md`` is stable).
"""

from __future__ import annotations

import numpy as np

from symgait.floquet import bias as B
from symgait.floquet.bias import lam_burg, lam_yw
from symgait.floquet.printed import J_2D, M_SCALAR, M_VECTOR, SEED
from symgait.symbolic.derivation import DerivationSet
from symgait.symbolic.errata import Erratum, compare_printed

K = "khazenifard2017:"


def _r(v: float) -> float:
    return float(f"{v:.4g}")


def _sample_x(m: int):
    def sample(rng: np.random.Generator) -> dict:
        return {B.x[q]: float(rng.uniform(-1, 1)) for q in range(1, m + 1)}
    return sample


def _sample_X(m: int, d: int = 2):
    syms = [s for v in B.vector_symbols(m, d) for s in v]

    def sample(rng: np.random.Generator) -> dict:
        return {s: float(rng.uniform(-1, 1)) for s in syms}
    return sample


def _sample_lam_M(rng: np.random.Generator) -> dict:
    return {B.lam: float(rng.uniform(-0.9, 0.9)), B.M: int(rng.integers(10, 101))}


def _sample_lam_n(rng: np.random.Generator) -> dict:
    return {B.lam: float(rng.uniform(-0.9, 0.9)), B.n: int(rng.integers(5, 60))}


def _sample_adj(rng: np.random.Generator) -> dict:
    return {lam_yw: float(rng.uniform(-0.9, 0.9)), lam_burg: float(rng.uniform(0.5, 0.95)),
            B.M: int(rng.integers(3, 8))}


def formula_errata(ds: DerivationSet) -> list[Erratum]:
    """Compare every printed form with its derived counterpart.

    Parameters
    ----------
    ds : DerivationSet
        The floquet derivation.

    Returns
    -------
    list of Erratum
        One per printed formula that disagrees with its derived counterpart
        (numerically at random samples, seeded).
    """
    out = []
    for p in ds.printed:
        target = ds.expr(p.derived_name or p.id)
        label = p.id.split(":", 1)[1]
        if label in ("3.1", "S1", "3.3", "3.4"):
            src = ds.expr(K + ("3.3" if label == "3.4" else label))
            derived, sample = B.at_M(src, M_SCALAR), _sample_x(M_SCALAR)
        elif label == "3.2":
            derived, sample = B.var_yw_closed(M_VECTOR), _sample_X(M_VECTOR)
        elif label in ("3.5", "3.6"):
            derived, sample = target, _sample_lam_M
        elif label in ("S11", "S16"):
            derived, sample = target, _sample_lam_n
        else:  # 3.7, 3.14
            derived, sample = ds.expr(K + "3.7"), _sample_adj
        e = compare_printed(p, derived, sample, derived_text=str(target), n=12)
        if e is not None:
            out.append(e)
    return out


def _mc_bias(lamb: float, M: int, method: str, known_mean: bool, start: str, reps: int,
             seed: int) -> tuple[float, float]:
    from symgait.floquet.estimators import estimate_multipliers
    from symgait.floquet.montecarlo import simulate

    X = simulate(lamb, M, reps, start=start, seed=seed)
    est = estimate_multipliers(X, method, known_mean=known_mean)[..., 0].real
    return float(est.mean() - lamb), float(est.std(ddof=1) / np.sqrt(reps))


def simulation_errata(ds: DerivationSet, reps: int = 100_000) -> list[Erratum]:
    """Errata whose counter-examples are simulated (seeded, 1e5 replications).

    Parameters
    ----------
    ds : DerivationSet
        The floquet derivation.
    reps : int, optional
        Monte Carlo replications per counter-example (default 100000; the
        simulated values and their standard errors are part of each erratum).

    Returns
    -------
    list of Erratum
        The errata of (S11), (S16)/(3.6) and the others settled by simulation.
    """
    out: list[Erratum] = []
    lam, M, n = B.lam, B.M, B.n
    # (S11): bias of (S1) with means removed, zero start as the appendix assumes
    lamb, m = 0.8, 50
    mc, se = _mc_bias(lamb, m, "ls", False, "zero", reps, 11)
    s11 = float(ds.expr(K + "S11").subs({lam: lamb, n: m}))
    fo = float(ds.expr(K + "D.ls_bias_first_order").subs({lam: lamb, M: m}))
    out.append(Erratum(
        K + "S11.bias", "(S11) as E(lambda_LS - lambda)", "-(1 + 3 lambda)/(M - 1) to first order",
        {"parameters": {"lambda": lamb, "M": m, "replications": reps, "start": "zero"},
         "printed_value": _r(s11), "derived_value": _r(fo),
         "simulated": _r(mc), "simulated_se": _r(se)},
        "(S11) is the ratio of the expected numerator to the stationary denominator (S2); "
        "replacing E[ratio] by that ratio drops the covariance of numerator and denominator, "
        "which contributes -2 lambda/(n-1) to first order.  It predicts only the mean-removal "
        "part -(1 + lambda)/(n-1) of the bias of (S1); Monte Carlo gives the derived "
        "-(1 + 3 lambda)/(n-1) to first order.",
        extra={"seed": SEED}))
    # (S16)/(3.6): bias of (3.1), known mean, zero start
    lamb, m = 0.2, 50
    mc, se = _mc_bias(lamb, m, "yw", True, "zero", reps, 16)
    s16 = float(ds.expr(K + "S16").subs({lam: lamb, n: m})) - lamb
    fo = float(ds.expr(K + "D.yw_bias_first_order").subs({lam: lamb, M: m}))
    out.append(Erratum(
        K + "S16.bias", "(S16) - lambda as E(lambda_YW - lambda)",
        "-2 lambda/(M - 1) to first order",
        {"parameters": {"lambda": lamb, "M": m, "replications": reps, "start": "zero"},
         "printed_value": _r(s16), "derived_value": _r(fo),
         "simulated": _r(mc), "simulated_se": _r(se)},
        "(S16) divides the exact zero-start expectation of the numerator by the stationary "
        "denominator (S13).  With the same start-up in both, E[num]/E[den] is exactly lambda "
        "(D.yw_ratio_of_expectations): the printed 'bias' is the mismatch between the two "
        "approximations, O(lambda^3/n), while the real bias of (3.1) is -2 lambda/(n-1) to "
        "first order, as Monte Carlo confirms.  Ahn's correction (3.7), built on it, removes "
        "almost none of the bias.",
        extra={"seed": SEED}))
    out += printed_number_errata()
    return out


def printed_number_errata() -> list[Erratum]:
    """(3.16) against the eigenvalues of (3.15); Table 3's caption against its header."""
    from symgait.floquet.printed import LIST_OF_TABLES, PRINTED_MODULI_2D, TABLE_HEADERS

    J = np.array(J_2D)
    mod = np.sort(np.abs(np.linalg.eigvals(J)))
    p1, p2 = PRINTED_MODULI_2D
    out = [Erratum(
        K + "3.16", f"|lambda_1| = {p1}, |lambda_2| = {p2}",
        f"|lambda_1| = {mod[0]:.4f}, |lambda_2| = {mod[1]:.4f}",
        {"parameters": {"J": J.tolist()}, "printed_value": [p1, p2],
         "derived_value": [_r(mod[0]), _r(mod[1])],
         "trace": round(float(np.trace(J)), 10), "printed_sum": round(p1 + p2, 10)},
        "The eigenvalues of J in (3.15) are (1.05 -+ sqrt(0.4385))/2 = 0.1939 and 0.8561; "
        "0.8631 is inconsistent with the trace (0.1939 + 0.8631 = 1.057 != 1.05) and the "
        "determinant (0.166).  Tables 4-6 label the second multiplier 0.8631.",
        extra={"seed": SEED})]
    caption = dict((n, c) for n, c, _ in LIST_OF_TABLES)[3].split(" - ")[-1]
    header = TABLE_HEADERS[3]
    out.append(Erratum(
        K + "Table3", f"Table 3 caption: {caption!r}",
        f"header and text: {header.split()[2]}",
        {"caption": caption.split()[0], "header": header},
        "Table 3 repeats Table 2's caption; its header and section 3.2.1 make it the "
        "lognormal table.", extra={"seed": SEED}))
    return out


def table_errata() -> list[Erratum]:
    """Tables 1-6 against our seeded Monte Carlo of the same design."""
    from symgait.floquet.reproduction import stated_design, verdict_counts

    rows = stated_design()[0]
    counts = verdict_counts(rows)
    red = [r for r in rows if r.method in ("ahn", "vaah") and r.thesis is not None]
    ex = max(red, key=lambda r: abs(r.z or 0.0))
    conv = next(r for r in rows if r.table == 1 and r.method == "yw" and r.M == 30)
    ahn8 = next(r for r in rows if r.table == 1 and r.method == "ahn" and r.fm == 0.8
                and r.M == 20)
    yw8 = next(r for r in rows if r.table == 1 and r.method == "yw" and r.fm == 0.8
               and r.M == 20)
    return [
        Erratum(
            K + "Tables1-6.bias_reduced",
            f"{ex.method} bias, Table {ex.table}, multiplier {ex.fm}, M = {ex.M}: {ex.thesis}",
            f"simulated: |bias| = {_r(abs(ex.bias))} +- {_r(ex.se)}",
            {"parameters": {"table": ex.table, "multiplier": ex.fm, "M": ex.M,
                            "method": ex.method, "replications": 1000},
             "printed_value": ex.thesis, "derived_value": _r(abs(ex.bias)),
             "verdicts": counts["bias-reduced"]},
            "The bias-reduced rows print biases of 0.0002-0.003 at every M.  At 1000 "
            "replications the standard error of a mean bias is 0.002-0.01, so many printed "
            f"cells are within 3 standard errors ({counts['bias-reduced']['agree']} of "
            f"{sum(counts['bias-reduced'].values())}), but the rest differ by up to "
            f"{abs(ex.z or 0):.0f} standard errors, mostly VAAH at M <= 30.  The (3.6) "
            "adjustment lambda^3/((M-1)(1-lambda^2)) matches the first-order bias 2 lambda/(M-1) "
            "only near lambda = 0.816, so (3.7) removes little bias at small multipliers (at "
            "lambda = 0.2 it removes 2%) and the printed rows cannot come from it; at "
            f"lambda = 0.8, M = 20 Ahn's bias is {_r(ahn8.bias)} +- {_r(ahn8.se)} against "
            f"Yule-Walker's {_r(yw8.bias)}.",
            extra={"seed": SEED}),
        Erratum(
            K + "Tables1-6.conventional",
            f"Yule-Walker bias at M = 30 (Table 1): {conv.thesis}",
            f"simulated: |bias| = {_r(abs(conv.bias))} +- {_r(conv.se)}",
            {"parameters": {"table": 1, "lambda": 0.2, "M": 30, "replications": 1000},
             "printed_value": conv.thesis, "derived_value": _r(abs(conv.bias)),
             "verdicts": counts["conventional"]},
            "The Yule-Walker and Burg rows decay far faster than 1/M between M = 50 and 100 and "
            "stay near 0.05 up to M = 40, unlike the simulated biases (about 2 lambda/(M-1) at "
            "lambda = 0.2).  Cells within 3 standard errors: "
            f"{counts['conventional']['agree']} of {sum(counts['conventional'].values())}.",
            extra={"seed": SEED}),
    ]


def numbering_errata() -> list[Erratum]:
    """The figure numbering and the citation of (3.2) for Burg's method."""
    from symgait.floquet.estimators import burg, yule_walker
    from symgait.floquet.numbering import numbering_facts
    from symgait.floquet.printed import CROSS_REFERENCES, LIST_OF_FIGURES, THESIS_TABLES

    f = numbering_facts()
    caps = {n: c for n, c, _ in LIST_OF_FIGURES}
    xr = {tuple(x["cited"]): x for x in f["cross_references"]}
    out = [Erratum(
        K + "figures.numbering", "List of figures: Figure 11 = 'Ahn' method estimation using "
        "noise from lognormal distribution' (p. 19)",
        "body caption of the same figure: Figure 12",
        {"body_numbers_missing": f["body_numbers_missing"],
         "body_numbers_repeated": f["body_numbers_repeated"],
         "list_numbers_with_another_body_number": f["list_numbers_with_other_body_number"],
         "list_captions_repeated": [list(p) for p in f["list_repeated_captions"]],
         "list_without_body_caption": f["list_without_body_caption"],
         "cross_references": {" ".join(map(str, k)): v["follows"] for k, v in xr.items()},
         "tables_missing_from_list": f["tables_missing_from_list"]},
        "The list of figures and the body captions number the figures differently: the body "
        "skips 11 (the lognormal Ahn figure is captioned 12), so from there to the walking model "
        "the body runs one ahead of the list; it repeats 27 and 30, has no 29 or 41 and "
        "numbers the chapter-4 figures one behind (36-40 for the list's 37-41).  The list "
        f"itself repeats the captions of Figs 18/19 ({caps[19][-48:]!r}) and 20/21, where the "
        "sequence needs normal/second and uniform/first, and omits Table 7.  The text follows "
        "the list ('Figure 9, 10 and 11', 'figures 12 and 13') except 'Fig. 18' for the "
        "walking model (list 24, body 25) and 'Fig. 25, 26 and 27' for the Yule-Walker/Ahn "
        "comparison (list 37-39, body 36-38).  Not extraction damage: the extraction keeps the "
        "digits, and the skipped and repeated numbers and the references that fit neither "
        "numbering are in the text.  The report and the coverage registry use the list's "
        "numbering.", extra={"seed": SEED})]
    # (3.2) cited for Burg: (3.2) with d = 1 is (3.1), whose denominator has no end values
    x = np.array([1.0, 0.5, 0.3, 0.1])
    yw, bg = float(yule_walker(x, known_mean=True)[0, 0]), float(burg(x, known_mean=True)[0, 0])
    rows = [THESIS_TABLES[t]["rows"] for t in (1, 2, 3)]
    same = sum(a == b for r in rows for a, b in zip(r[(0.2, "yw")], r[(0.2, "burg")],
                                                     strict=True))
    cite = next(c for c in CROSS_REFERENCES if "Eq. (3.2)" in c.cites)
    out.append(Erratum(
        K + "3.2.burg_citation", f"section {cite.section}: {cite.text!r}",
        "the Burg estimator with x(1)^2/2 and x(M)^2/2 in the denominator is (3.3) (matrix "
        "form (3.4))",
        {"parameters": {"x": x.tolist()}, "printed_value": _r(yw), "derived_value": _r(bg),
         "tables_1_3_cells_where_burg_equals_yw": same, "cells": 30},
        "(3.2) is the matrix Yule-Walker estimate; with d = 1 it is (3.1), whose denominator "
        "sum_{i<M} x_i^2 has no initial or final terms.  On x = (1, 0.5, 0.3, 0.1) it gives "
        f"{yw:.4f} where the estimator the sentence describes, (3.3), gives {bg:.4f}.  The "
        "Burg simulations of Figs 5-8 are one-dimensional and Tables 1-3 print Burg rows "
        f"different from the Yule-Walker rows in {30 - same} of 30 cells, so they did not use "
        "(3.2): a wrong cross reference for (3.3).", extra={"seed": SEED}))
    return out


def claim_errata() -> list[Erratum]:
    """Claims of the text that our Monte Carlo of the stated design contradicts."""
    from symgait.floquet.claims import evaluate
    from symgait.floquet.printed import CLAIMS

    verdicts = evaluate()
    out = []
    for c in CLAIMS:
        v = verdicts.get(c.label)
        if v is None or v.verdict != "differs":
            continue
        slug = "".join(ch if ch.isalnum() else "_" for ch in c.label.lower()).strip("_")
        out.append(Erratum(
            K + f"claim.{slug}", f"section {c.section}: {c.text!r}", v.finding,
            {"figures": list(c.figures), "numbers": v.detail},
            f"Contradicted by our Monte Carlo of the stated design (1000 replications, seed "
            f"2017; figures in the list-of-figures numbering): {v.finding}.",
            extra={"seed": SEED}))
    return out


def all_errata(ds: DerivationSet) -> list[Erratum]:
    """Every floquet erratum, formulas first.

    Parameters
    ----------
    ds : DerivationSet
        The floquet derivation.

    Returns
    -------
    list of Erratum
        Formula, simulation, table, numbering and claim errata, in that order.
    """
    return (formula_errata(ds) + simulation_errata(ds) + table_errata() + numbering_errata()
            + claim_errata())
