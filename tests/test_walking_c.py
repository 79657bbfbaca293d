"""The C example builds with -Wall -Wextra -Werror and agrees with Python to 1e-12."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from symgait.cli import main
from symgait.codegen.batch import compiler
from symgait.models import derivation
from symgait.walking import symbols as S
from symgait.walking.basins import recoverable
from symgait.walking.params import WalkingParams

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "c" / "walking"


@pytest.mark.skipif(compiler() is None and not os.environ.get("CI"),
                    reason="no C compiler (never skipped under CI)")
def test_c_example_matches_python(tmp_path):
    gen = tmp_path / "gen"
    assert main(["codegen", "--model", "walking", "--out", str(gen)]) == 0
    exe = tmp_path / "walking_demo"
    srcs = [str(gen / f"{n}.c") for n in ("walking_is_recoverable_positional",
                                          "walking_is_recoverable_offset",
                                          "walking_step_positional")]
    subprocess.run([compiler(), "-O2", "-Wall", "-Wextra", "-Werror", f"-I{gen}", "-o", str(exe),
                    str(EXAMPLE / "main.c"), *srcs, "-lm"], check=True, capture_output=True)
    rng = np.random.default_rng(9)
    X = np.array([0.11, -0.47, 0.11]) + rng.normal(size=(200, 3)) * [0.05, 0.3, 0.3]
    p = WalkingParams(k=0.05, w_max=0.3)
    args = [str(v) for v in (p.omega, p.T, p.b_z, p.k, p.w_max)]
    stdin = "\n".join(" ".join(f"{v:.17g}" for v in r) for r in X) + "\n"
    run = subprocess.run([str(exe), *args], input=stdin, capture_output=True, text=True,
                         check=True)
    out = np.array([[float(v) for v in line.split()] for line in run.stdout.splitlines()])
    assert out.shape == (200, 15)
    assert np.array_equal(out[:, 0].astype(bool), recoverable("positional", p, X))
    assert np.array_equal(out[:, 1].astype(bool), recoverable("offset", p, X[:, :2]))
    ds = derivation("walking")
    f_map = sp.lambdify((*S.STATE_POSITIONAL, S.omega, S.T, S.b_z, S.k),
                        sp.Matrix([*ds.expr("corvino2024:2.21"), ds.expr("corvino2024:2.19")]))
    f_jac = sp.lambdify((S.omega, S.T, S.k), ds.expr("corvino2024:2.22"))
    ref = np.array([np.array(f_map(*x, p.omega, p.T, p.b_z, p.k), dtype=float).ravel() for x in X])
    jac = np.array(f_jac(p.omega, p.T, p.k), dtype=float).ravel()
    rel = np.abs(out[:, 2:6] - ref) / np.maximum(np.abs(ref), 1e-300)
    assert np.max(np.where(np.abs(ref) > 1e-14, rel, 0)) < 1e-12
    assert np.allclose(out[:, 6:], jac, rtol=1e-12, atol=0)


def test_makefile_names_the_generated_sources():
    text = (EXAMPLE / "Makefile").read_text()
    assert "-Wall -Wextra -Werror" in text and "codegen --model walking" in text
