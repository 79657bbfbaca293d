"""The figure numbering of Khazenifard (2017): the list of figures against the body captions.

The list of figures at the front is the canonical numbering (the coverage
registry and the report use it).  The body captions are matched to it by
their text, in order (:func:`match_body`), which shows where the two
numberings part; :func:`numbering_facts` collects the disagreements as
numbers computed from the transcriptions in :mod:`symgait.floquet.printed`.

Examples
--------
>>> body_number(11), body_number(5), body_number(38)
(12, 5, 37)
"""

from __future__ import annotations

import difflib
import re
from collections import Counter

from symgait.floquet.printed import (
    BODY_FIGURE_CAPTIONS,
    BODY_TABLE_NUMBERS,
    CROSS_REFERENCES,
    LIST_OF_FIGURES,
    LIST_OF_TABLES,
)

#: What the cited figures of each cross reference actually are, in list numbering (our reading
#: of the subject of the sentence; ``CROSS_REFERENCES`` order, figure references only).
XREF_SUBJECT_FIGURES: dict[int, tuple[int, ...]] = {1: (9, 10, 11), 2: (12, 13), 3: (24,),
                                                    4: (37, 38, 39)}


def normalise(caption: str) -> str:
    """Caption text compared without apostrophe style, dash spacing or case.

    Parameters
    ----------
    caption : str
        A figure caption.

    Returns
    -------
    str
        Lower case, typographic apostrophes and dashes made plain, runs of
        spaces and hyphens as one space.

    Examples
    --------
    >>> normalise("Burg’s  method – normal noise")
    "burg's method normal noise"
    """
    c = caption.replace("’", "'").replace("–", "-").lower()
    return re.sub(r"[\s\-]+", " ", c).strip()


def match_body() -> dict[int, int]:
    """``{list number: body caption number}`` for captions with the same text in the same order."""
    lst = [normalise(c) for _, c, _ in LIST_OF_FIGURES]
    body = [normalise(c) for _, c in BODY_FIGURE_CAPTIONS]
    sm = difflib.SequenceMatcher(a=lst, b=body, autojunk=False)
    out: dict[int, int] = {}
    for blk in sm.get_matching_blocks():
        for q in range(blk.size):
            out[LIST_OF_FIGURES[blk.a + q][0]] = BODY_FIGURE_CAPTIONS[blk.b + q][0]
    return out


def body_number(list_number: int) -> int | None:
    """The number the body caption of list-of-figures ``list_number`` carries (None: no match).

    Parameters
    ----------
    list_number : int
        A figure number of the thesis's list of figures.

    Returns
    -------
    int or None
        The body caption's number, or None when no body caption matches.

    Examples
    --------
    >>> body_number(1)
    1
    """
    return match_body().get(list_number)


def numbering_facts() -> dict:
    """The disagreements between the list of figures, the body captions and the text."""
    m = match_body()
    listed = [n for n, _, _ in LIST_OF_FIGURES]
    body = [n for n, _ in BODY_FIGURE_CAPTIONS]
    counts = Counter(body)
    shifted = sorted(n for n, b in m.items() if b != n)
    dup_list = [(a, b) for (a, ca, _), (b, cb, _) in zip(LIST_OF_FIGURES, LIST_OF_FIGURES[1:],
                                                         strict=False)
                if normalise(ca) == normalise(cb)]
    xrefs = []
    fig_refs = [x for x in CROSS_REFERENCES if any("Fig" in c for c in x.cites)]
    for q, x in enumerate(fig_refs, start=1):
        cited = tuple(int(re.sub(r"\D", "", c)) for c in x.cites)
        truth = XREF_SUBJECT_FIGURES[q]
        as_body = tuple(m.get(t) for t in truth)
        xrefs.append({"text": x.text, "cited": cited, "list_numbers": truth,
                      "body_numbers": as_body, "follows": "list" if cited == truth else
                      "body" if cited == as_body else "neither"})
    return {
        "body_numbers_missing": sorted(set(range(1, max(listed) + 1)) - set(body)),
        "body_numbers_repeated": sorted(n for n, c in counts.items() if c > 1),
        "list_out_of_order": [a for a, b in zip(listed, listed[1:], strict=False) if b < a],
        "list_numbers_with_other_body_number": shifted,
        "list_without_body_caption": sorted(set(listed) - set(m)),
        "list_repeated_captions": dup_list,
        "cross_references": xrefs,
        "tables_missing_from_list": sorted(set(BODY_TABLE_NUMBERS)
                                           - {n for n, _, _ in LIST_OF_TABLES}),
    }
