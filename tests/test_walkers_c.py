"""The generated stride-map C (``derivations/walkers/c/``) compiled with a tiny C driver.

The driver (the one shown in ``docs/walkers.md``) finds the event time by
Newton's method on ``walkers_<m>_event`` and calls ``walkers_<m>_stride``; its
stride map and Jacobian at the gait are compared with ``find_gait`` evaluated by
CasADi's virtual machine (no generated C involved).
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from symgait.cli import project_root

C_DIR = project_root() / "derivations" / "walkers" / "c"

DRIVER = r"""
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "walkers_@M@_event.h"
#include "walkers_@M@_stride.h"

#define NX WALKERS_@U@_STRIDE_NIN_0
#define NP WALKERS_@U@_STRIDE_NIN_2

/* usage: driver x0[NX] T_guess p[NP]; prints T, P(x0) and DP(x0) (row-major) */
int main(int argc, char** argv) {
  double x0[NX], T, p[NP], g, g_T, xe[NX], x_next[NX], jac[NX * NX];
  const double* in[3] = {x0, &T, p};
  const long long shared[3] = {0, 0, 0};   /* one row of each input */
  double* ev_out[3] = {&g, &g_T, xe};
  double* st_out[4] = {x_next, jac, xe, &g};
  int i, it;
  if (argc != 2 + NX + NP) return 2;
  for (i = 0; i < NX; ++i) x0[i] = atof(argv[1 + i]);
  T = atof(argv[1 + NX]);
  for (i = 0; i < NP; ++i) p[i] = atof(argv[2 + NX + i]);
  for (it = 0; it < 30; ++it) {            /* Newton on the heel-strike time */
    double dT;
    if (walkers_@M@_event_batch(1, in, shared, ev_out)) return 1;
    dT = -g / g_T;
    T += dT;
    if (fabs(dT) < 1e-14 * T) break;
  }
  if (walkers_@M@_stride_batch(1, in, shared, st_out)) return 1;
  printf("%.17g\n", T);
  for (i = 0; i < NX; ++i) printf("%.17g\n", x_next[i]);
  for (i = 0; i < NX * NX; ++i) printf("%.17g\n", jac[i]);
  return 0;
}
"""


def _cc() -> str:
    from symgait.codegen.batch import compiler

    cc = compiler()
    if cc is None:
        if os.environ.get("CI"):
            pytest.fail("no C compiler under CI (the generated C must be built there)")
        pytest.skip("no C compiler (never skipped under CI)")
    return cc


@pytest.mark.parametrize("model", ["simplest", "compass", "fivelink"])
def test_generated_stride_c_matches_find_gait(model, tmp_path):
    from symgait.walkers.poincare import find_gait, stride_map

    cc = _cc()
    src = tmp_path / "driver.c"
    src.write_text(DRIVER.replace("@M@", model).replace("@U@", model.upper()))
    exe = tmp_path / "driver"
    cmd = [cc, "-O2", "-Wall", "-Wextra", "-Werror", f"-I{C_DIR}", "-o", str(exe), str(src),
           str(C_DIR / f"walkers_{model}_event.c"), str(C_DIR / f"walkers_{model}_stride.c"),
           "-lm"]
    subprocess.run(cmd, check=True, capture_output=True, text=True)

    gait = find_gait(model, backend="casadi")
    p = list(gait.params.values())
    args = [repr(float(v)) for v in (*gait.fixed_point, 1.02 * gait.period, *p)]
    out = subprocess.run([str(exe), *args], check=True, capture_output=True, text=True).stdout
    vals = np.array([float(v) for v in out.split()])
    n = len(gait.fixed_point)
    T, xn, J = vals[0], vals[1:1 + n], vals[1 + n:].reshape(n, n)

    ref_xn, ref_J, ref_T = stride_map(model, "casadi")(gait.fixed_point, np.array(p))
    assert abs(T - ref_T) <= 1e-12 * ref_T
    assert np.max(np.abs(xn - ref_xn)) <= 1e-12 * np.max(np.abs(ref_xn))
    assert np.max(np.abs(J - ref_J)) <= 1e-12 * np.max(np.abs(ref_J))
    # and it is the gait: P(x*) = x*, eigenvalues of DP = the multipliers
    assert np.max(np.abs(xn - gait.fixed_point)) < 1e-10
    assert np.allclose(np.sort_complex(np.linalg.eigvals(J)), np.sort_complex(gait.multipliers),
                       atol=1e-10)


def test_generated_stride_c_is_warning_free(tmp_path):
    cc = _cc()
    for name in ("walkers_simplest_coarse.c", "walkers_compass_event.c",
                 "walkers_fivelink_impact.c", "walkers_fivelink_dynamics.c"):
        subprocess.run([cc, "-O2", "-Wall", "-Wextra", "-Werror", "-c", str(C_DIR / name),
                        "-o", str(tmp_path / (name + ".o"))], check=True)


def test_derive_writes_stride_c_through_extra_files():
    from symgait.derive import derive_files

    files = derive_files(["walkers"], progress=False)
    keys = {m: ("coarse", "event", "stride") for m in ("simplest", "compass")}
    keys["fivelink"] = ("coarse", "event", "stride", "dynamics", "impact", "guard")
    for m, ks in keys.items():
        for key in ks:
            for ext in ("c", "h"):
                rel = f"derivations/walkers/c/walkers_{m}_{key}.{ext}"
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
