"""Tests of the stability region's hostile input, the sweep pool's clean-up and the geometry."""

from __future__ import annotations

import math
import multiprocessing

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from symgait.errors import InputError


@pytest.mark.parametrize("kwargs, name", [
    ({"dtheta_deg": 0.0}, "dtheta_deg"), ({"dtheta_deg": math.nan}, "dtheta_deg"),
    ({"dtheta_deg": -5.0}, "dtheta_deg"), ({"dtheta_deg": 1e308}, "dtheta_deg"),
    ({"dthetadot": 0.0}, "dthetadot"), ({"dthetadot": math.inf}, "dthetadot"),
    ({"dtheta_deg": 1e-6}, "cells"), ({"dtheta_deg": 1e-300, "dthetadot": 1e-300}, "cells"),
])
def test_grid_refuses_bad_steps(kwargs, name):
    from symgait.lyapunov.region import grid

    with pytest.raises(InputError) as exc:
        grid(**kwargs)
    assert exc.value.argument == name


@pytest.mark.parametrize("kwargs, name", [
    ({"workers": 0}, "workers"), ({"workers": 10**9}, "workers"),
    ({"duration": 1e308}, "duration"), ({"duration": -1.0}, "duration"),
    ({"params": {"m": -1.0}}, "m"),
])
def test_stability_region_checks_before_running(kwargs, name):
    from symgait.lyapunov.region import stability_region

    with pytest.raises(InputError) as exc:
        stability_region(30.0, 1.85, progress=False, **kwargs)
    assert exc.value.argument.startswith(name)  # "duration/h": the step count of a cell


def test_region_cli_names_the_flag(capsys):
    from symgait.cli import main

    assert main(["standing", "region", "--dtheta", "0", "--json"]) == 2
    assert "--dtheta" in capsys.readouterr().err


@pytest.mark.slow
def test_sweep_pool_stops_its_workers_on_error():
    """A failing cell in a 2-process pool raises, and no worker outlives the call."""
    from symgait.lyapunov.sweep import run_sweep

    cells = [{"theta": 0.05 * k, "thetadot": 0.0, "duration": 0.1} for k in range(6)]
    cells[3]["params"] = {"m": -1.0}
    before = set(multiprocessing.active_children())  # other tests' children in this process
    with pytest.raises(InputError):
        run_sweep("symgait.lyapunov.region:classify_cell", cells, workers=2, progress=False)
    assert set(multiprocessing.active_children()) - before == set()


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(-1e3, 1e3), min_size=4, max_size=4))
def test_singular_values_closed_form_vs_lapack(entries):
    """The closed-form singular values of a 2x2 matrix equal LAPACK's SVD."""
    from symgait.lyapunov.geometry import singular_values_2x2

    a = np.array(entries).reshape(2, 2)
    ref = np.linalg.svd(a, compute_uv=False)
    assert np.allclose(singular_values_2x2(a), ref, rtol=1e-9, atol=1e-9 * max(ref[0], 1.0))


def test_closest_pair_is_the_brute_force_minimum():
    from symgait.lyapunov.checks_tables import closest_pair

    rng = np.random.default_rng(3)
    for _ in range(20):
        spec = np.sort(rng.uniform(-30, 0, 5))[::-1]
        ref = np.array([-8.0, -17.0])
        (i, j), err = closest_pair(spec, ref)
        errs = [50 * (abs(spec[a] - ref[0]) / 8 + abs(spec[b] - ref[1]) / 17)
                for a in range(5) for b in range(a + 1, 5)]
        assert i < j and err == pytest.approx(min(errs))


def test_running_exponents_refuses_bad_times():
    from symgait.lyapunov.balance_criteria import running_exponents

    for bad in ([0.0], [math.nan], [1e308]):
        with pytest.raises(InputError) as exc:
            running_exponents(0.05, 0.0, bad)
        assert exc.value.argument == "times"


def test_seed_001_numbered_items_all_have_a_coverage_module():
    """The lyapunov and standing coverage modules together list every numbered item of seed 001."""
    from symgait.lyapunov.coverage import NUMBERED
    from symgait.standing.printed import NUMBERED_ITEMS
    from symgait.verify.contents import CONTENTS, SEEDS

    wanted = {label for label, _ in CONTENTS[SEEDS["yang2007"]]}
    assert wanted == set(NUMBERED) | {name for name, _ in NUMBERED_ITEMS}
