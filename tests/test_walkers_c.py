"""The compiled stride's C (``derivations/walkers/c/``) built into a standalone program.

A tiny ``main`` calls ``walkers_<m>_strides`` (the hand-written driver around the
generated pieces, the same C the Python stride map loads) at the gait and at a
state that falls; its stride time, ``P(x*)``, ``DP(x*)`` and statuses are compared
with the Python event search on CasADi's virtual machine (no generated C involved),
and the program is built with ``-Wall -Wextra -Werror``.
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from symgait.cli import project_root

C_DIR = project_root() / "derivations" / "walkers" / "c"
PIECES = ("rhs", "dynamics", "guard", "guard_dx", "delta", "impact", "stride")

DRIVER = r"""
#include <stdio.h>
#include <stdlib.h>
#include "walkers_@M@_stride.h"

#define NX WALKERS_@U@_N
#define NP WALKERS_@U@_NP

/* usage: program x0[NX] p[NP] y0[NX]; one batch of two rows (x0, y0) with shared p;
 * prints the statuses, then T, P(x0) and DP(x0) (row-major) of the first row */
int main(int argc, char** argv) {
  double x0[2 * NX], p[NP], x_next[2 * NX], T[2], jac[2 * NX * NX];
  const double opts[3] = {WALKERS_@U@_H, WALKERS_@U@_T_MIN, WALKERS_@U@_T_MAX};
  int status[2], i;
  if (argc != 1 + 2 * NX + NP) return 2;
  for (i = 0; i < NX; ++i) x0[i] = atof(argv[1 + i]);
  for (i = 0; i < NP; ++i) p[i] = atof(argv[1 + NX + i]);
  for (i = 0; i < NX; ++i) x0[NX + i] = atof(argv[1 + NX + NP + i]);
  if (walkers_@M@_strides(2, x0, p, 0, opts, x_next, T, status, jac, NULL, NULL, NULL)) return 1;
  printf("%d %d\n", status[0], status[1]);
  printf("%.17g\n", T[0]);
  for (i = 0; i < NX; ++i) printf("%.17g\n", x_next[i]);
  for (i = 0; i < NX * NX; ++i) printf("%.17g\n", jac[i]);
  return 0;
}
"""


def _cc() -> str:
    from symgait.codegen.build import compiler

    cc = compiler()
    if cc is None:
        if os.environ.get("CI"):
            pytest.fail("no C compiler under CI (the generated C must be built there)")
        pytest.skip("no C compiler (never skipped under CI)")
    return cc


#: a state that falls: leaning far forward, moving fast
FALLS = {"simplest": [0.6, 1.2, 0.8, 0.0], "compass": [0.9, -0.9, 3.0, 0.0],
         "fivelink": [0.15, 0.25, -0.1, -0.15, -0.25, -8.0, 8.0, 5.0, -1.1, -1.16]}


@pytest.mark.parametrize("model", ["simplest", "compass", "fivelink"])
def test_generated_stride_c_matches_the_python_event_search(model, tmp_path):
    from symgait.walkers.poincare import find_gait
    from symgait.walkers.stridemap import stride_map

    cc = _cc()
    src = tmp_path / "main.c"
    src.write_text(DRIVER.replace("@M@", model).replace("@U@", model.upper()))
    exe = tmp_path / "main"
    objs = []
    for key in PIECES:  # the big generated pieces without optimisation (fast to build)
        obj = tmp_path / f"{key}.o"
        opt = "-O2" if key == "stride" else "-O0"
        subprocess.run([cc, opt, "-Wall", "-Wextra", "-Werror", f"-I{C_DIR}", "-c",
                        str(C_DIR / f"walkers_{model}_{key}.c"), "-o", str(obj)], check=True)
        objs.append(str(obj))
    subprocess.run([cc, "-O2", "-Wall", "-Wextra", "-Werror", f"-I{C_DIR}", "-o", str(exe),
                    str(src), *objs, "-lm"], check=True, capture_output=True, text=True)

    gait = find_gait(model)
    p = list(gait.params.values())
    args = [repr(float(v)) for v in (*gait.fixed_point, *p, *FALLS[model])]
    out = subprocess.run([str(exe), *args], check=True, capture_output=True, text=True).stdout
    lines = out.split("\n")
    status = [int(v) for v in lines[0].split()]
    vals = np.array([float(v) for v in " ".join(lines[1:]).split()])
    n = len(gait.fixed_point)
    T, xn, J = vals[0], vals[1:1 + n], vals[1 + n:].reshape(n, n)

    vm = stride_map(model, "casadi")
    ref = vm.strides(np.array([gait.fixed_point, FALLS[model]]), np.array(p), jacobian=True)
    assert status == ref.status.tolist() == [0, 1]
    assert abs(T - ref.T[0]) <= 1e-12 * ref.T[0]
    assert np.max(np.abs(xn - ref.x_next[0])) <= 1e-12 * np.max(np.abs(ref.x_next[0]))
    assert np.max(np.abs(J - ref.jacobian[0])) <= 1e-10 * np.max(np.abs(ref.jacobian[0]))
    # and it is the gait: P(x*) = x*, eigenvalues of DP = the multipliers
    assert np.max(np.abs(xn - gait.fixed_point)) < 1e-10
    assert np.allclose(np.sort_complex(np.linalg.eigvals(J)), np.sort_complex(gait.multipliers),
                       atol=1e-10)


def test_derive_writes_stride_c_through_extra_files():
    from symgait.derive import derive_files

    files = derive_files(["walkers"], progress=False)
    for m in ("simplest", "compass", "fivelink"):
        for key in PIECES:
            for ext in ("c", "h"):
                rel = f"derivations/walkers/c/walkers_{m}_{key}.{ext}"
                assert files[rel] == Path(project_root(), rel).read_text()
    rel = "derivations/walkers/c/walkers_stride_driver.h"
    assert files[rel] == Path(project_root(), rel).read_text()


def test_extra_files_must_stay_inside_the_model(monkeypatch):
    from symgait.derive import _extra_files

    assert list(_extra_files("demo", {"c/b.c": "b", "a.txt": "a"}, {})) == [
        "derivations/demo/a.txt", "derivations/demo/c/b.c"]
    for bad in ("../x.c", "/tmp/x.c"):
        with pytest.raises(ValueError):
            _extra_files("demo", {bad: ""}, {})
    with pytest.raises(ValueError):
        _extra_files("demo", {"equations.md": ""}, {"derivations/demo/equations.md": ""})
