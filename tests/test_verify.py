"""The verification machinery: parallel runs, the coverage registry, verdict helpers."""

from __future__ import annotations

import pytest

from symgait.verify.contents import CONTENTS, SEEDS
from symgait.verify.coverage import CoverageItem, coverage, verdict_monte_carlo, verdict_within
from symgait.verify.parallel import run_parallel


def test_parallel_results_keep_task_order():
    tasks = [("operator.mul", (i, i)) for i in range(7)]
    seen = []
    out = run_parallel(tasks, jobs=2, done=lambda i, r: seen.append(i))
    assert out == [i * i for i in range(7)] and sorted(seen) == list(range(7))


def test_parallel_errors_propagate_and_no_worker_outlives_them():
    import multiprocessing

    before = set(multiprocessing.active_children())
    with pytest.raises(ZeroDivisionError):
        run_parallel([("operator.truediv", (1, 0)), ("operator.add", (1, 1))], jobs=2)
    assert set(multiprocessing.active_children()) - before == set()


def test_contents_lists_every_numbered_item_once():
    for seed, items in CONTENTS.items():
        labels = [i for i, _ in items]
        assert len(labels) == len(set(labels)), seed
    assert {len(v) for v in CONTENTS.values()} == {50, 29, 10}
    assert set(SEEDS.values()) == set(CONTENTS)


def test_coverage_item_validates_seed_and_verdict():
    with pytest.raises(ValueError, match="verdict"):
        CoverageItem("yang2007", "Table 3.3", "fine", "", "")
    with pytest.raises(ValueError, match="seed"):
        CoverageItem("nobody2020", "Table 1", "agrees", "", "")


def test_uncovered_items_are_listed_as_missing():
    items = coverage(models=[])
    assert len(items) == sum(len(v) for v in CONTENTS.values())
    assert {i.verdict for i in items} == {"missing"}


def test_verdict_helpers_decide_by_the_numbers():
    assert verdict_within(2.0, 2.04, 0.05)[0] == "agrees"
    assert verdict_within(2.0, 2.06, 0.05)[0] == "differs"
    assert verdict_within(2.0, float("nan"), 0.05)[0] == "differs"
    assert verdict_monte_carlo(0.0, 0.029, 0.01)[0] == "agrees"
    assert verdict_monte_carlo(0.0, 0.031, 0.01)[0] == "differs"
    assert verdict_monte_carlo(0.0, 0.034, 0.01, printed_resolution=0.01)[0] == "agrees"
