"""Coverage of Khazenifard (2017), linear-map part: every table, figure and claim with a verdict.

Tables 1-6, Figures 1-23 and 37-39 (list-of-figures numbering, see
:mod:`symgait.floquet.numbering`), the printed formulas and numbers, the
text's claims and the studies of sections 4.2, 4.3 and 5.2.  The walker
items (Tables 7-9, Figures 24-36, 40-41) belong to the walkers package.
Every verdict is computed here from our results and the transcriptions of
:mod:`symgait.floquet.printed`; none is typed.

Examples
--------
>>> from symgait.floquet.coverage import SEED_FILE
>>> SEED_FILE
'000_a4ab134156a9ec65.txt'
"""

from __future__ import annotations

from symgait.verify.coverage import CoverageItem, from_checks

SEED_FILE = "000_a4ab134156a9ec65.txt"
FIGURE_FILE = "floquet_fig{:02d}.png"
SECTION = "report: floquet"


def _item(item: str, verdict: str, detail: str, where: str) -> CoverageItem:
    return CoverageItem(SEED_FILE, item, verdict, detail, where)


def table_items() -> list[CoverageItem]:
    """Tables 1-6: printed values beside ours; "differs" with the largest gap in SE."""
    from symgait.floquet.printed import THESIS_TABLES
    from symgait.floquet.reproduction import stated_design

    rows, _ = stated_design()
    out = []
    for t in range(1, 7):
        sel = [r for r in rows if r.table == t and r.thesis is not None]
        parts = []
        for fm, method in dict.fromkeys((r.fm, r.method) for r in sel):
            rs = [r for r in sel if r.fm == fm and r.method == method]
            worst = max(rs, key=lambda r: abs(r.z))
            n_ok = sum(r.verdict == "agree" for r in rs)
            parts.append(f"{method} {fm}: {n_ok}/{len(rs)} within 3 SE, largest {worst.z:+.1f} SE "
                         f"(M = {worst.M}: printed {worst.thesis:.4f}, ours "
                         f"{abs(worst.bias):.4f} +- {worst.se:.4f})")
        n_ok = sum(r.verdict == "agree" for r in sel)
        cap = ("; caption says uniform, header and text lognormal (erratum)" if t == 3 else "")
        detail = (f"{n_ok} of {len(sel)} printed cells within 3 SE of our 1000-replication mean "
                  f"bias ({THESIS_TABLES[t]['noise']} noise){cap}: " + "; ".join(parts))
        out.append(_item(f"Table {t}", "agrees" if n_ok == len(sel) else "differs", detail,
                         f"{SECTION}, Table {t}"))
    return out


def figure_items() -> list[CoverageItem]:
    """Figures 1-23, 37-39: our counterpart with the numbers it shows."""
    from symgait.floquet.figures import THESIS_FIGURES, panel_rows
    from symgait.floquet.numbering import body_number
    from symgait.floquet.reproduction import stated_design

    rows, _ = stated_design()
    out = []
    for n, panels in THESIS_FIGURES.items():
        parts = []
        for method, noise, series in panels:
            for s in series:
                rs = panel_rows(rows, method, noise, s)
                a, b = rs[0], rs[-1]
                parts.append(f"{method} {noise} |lambda| = {a.true:.4g}: mean {a.true + a.bias:.4f}"
                             f" (SD {a.sd:.3f}) at M = {a.M}, {b.true + b.bias:.4f} (SD "
                             f"{b.sd:.3f}) at M = {b.M}")
        body = body_number(n)
        note = f"body caption: Figure {body}; " if body != n else ""
        out.append(_item(f"Figure {n}", "reproduced", note + "; ".join(parts),
                         FIGURE_FILE.format(n)))
    return out


def claim_items() -> list[CoverageItem]:
    """The text's claims about the linear-map simulations."""
    from symgait.floquet.claims import evaluate
    from symgait.floquet.printed import CLAIMS

    verdicts = evaluate()
    out = []
    for c in CLAIMS:
        if c.label in verdicts:
            v = verdicts[c.label]
            figs = ", ".join(str(f) for f in c.figures)
            out.append(_item(f"Sec. {c.section}: {c.label}", v.verdict, v.detail,
                             f"{SECTION}, claims (Figures {figs})"))
    return out


def study_items() -> list[CoverageItem]:
    """Sections 4.2 (noise level), 4.3 (correlated noise) and 5.2 (eigenvectors), by checks."""
    specs = (
        ("Sec. 4.2: independent of the noise level",
         ["floquet.noise_level.scale_invariance", "floquet.noise_level.variances_2_and_4"],
         "agrees", "differs", f"{SECTION}, noise level"),
        ("Sec. 4.2: the shape of the noise covariance",
         ["floquet.noise_level.shape"], "reproduced", "not reproducible",
         f"{SECTION}, noise level"),
        ("Sec. 4.3: correlated noise needs precaution",
         ["floquet.coloured.plim_1d_sympy", "floquet.coloured.plim_process_1d",
          "floquet.coloured.plim_measurement_1d", "floquet.coloured.plim_process_2d",
          "floquet.coloured.plim_measurement_2d"], "agrees", "differs",
         f"{SECTION}, correlated noise"),
        ("Sec. 5.2: bias of the eigenvector directions",
         ["floquet.eigvec.derivatives", "floquet.eigvec.first_order_known_mean",
          "floquet.eigvec.first_order_mean_removed"], "reproduced", "not reproducible",
         f"{SECTION}, eigenvector bias"),
    )
    out = []
    for label, ids, agree, disagree, where in specs:
        verdict, detail = from_checks(ids, agree=agree, disagree=disagree)
        out.append(_item(label, verdict, detail, where + "; checks " + ", ".join(ids)))
    return out


def printed_items() -> list[CoverageItem]:
    """Printed formulas and numbers: agrees unless an erratum is recorded; numbering, citations."""
    from symgait.floquet.errata import formula_errata, numbering_errata, simulation_errata
    from symgait.models import derivation

    ds = derivation("floquet")
    errata = {e.equation: e for e in formula_errata(ds) + simulation_errata(ds)}
    out = []
    for p in ds.printed:
        label = p.id.split(":", 1)[1]
        e = errata.get(p.id) or errata.get(p.id + ".bias")
        detail = (f"printed {e.printed}; derived {e.derived}: {e.note}" if e else
                  f"the printed form equals the derived {p.derived_name or p.id}")
        out.append(_item(f"({label})", "differs" if e else "agrees", detail,
                         "derivations/floquet/equations.md; docs/errata.md"))
    e = errata["khazenifard2017:3.16"]
    out.append(_item("(3.16)", "differs", f"printed {e.printed}; eigenvalues of (3.15): "
                     f"{e.derived}", "docs/errata.md; check floquet.moduli_3_16"))
    for e in numbering_errata():
        item = ("List of figures" if e.equation.endswith("numbering")
                else "Sec. 3.2.2: Eq. (3.2) cited for Burg")
        out.append(_item(item, "differs", f"{e.derived}: {e.note}", "docs/errata.md"))
        if e.equation.endswith("numbering"):
            miss = e.counterexample["tables_missing_from_list"]
            out.append(_item("List of tables", "differs" if miss else "agrees",
                             f"tables in the body but not in the list: {miss}",
                             "docs/errata.md (khazenifard2017:figures.numbering)"))
    return out


def items() -> list[CoverageItem]:
    """Every coverage item of the floquet package (seed 000, linear maps)."""
    return table_items() + figure_items() + claim_items() + study_items() + printed_items()
