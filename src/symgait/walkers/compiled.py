"""One compiled stride per walker: generated C of its pieces around a hand-written driver.

Each walker's stride is C from end to end: the swing dynamics, the guard and
the impact map (CasADi-generated from the derivation) and the hand-written
driver ``c/walkers_stride_driver.h`` (explicit Runge-Kutta steps, event
bracketing, Newton on the event time, impact, forward sensitivities for the
exact Jacobian), batched over rows of initial states and parameters, with a
status per row.  The generated files are

``walkers_<m>_rhs``
    ``xdot = f(x, p)``;
``walkers_<m>_dynamics``
    ``xdot`` and ``jac_xdot_x`` (row-major; the five-link biped also ``u``);
``walkers_<m>_guard``
    ``(heel-strike function, < 0 where a strike is accepted, hip height)``;
``walkers_<m>_guard_dx``
    gradient of the heel-strike function;
``walkers_<m>_delta``
    the impact map ``x+ = Delta(x-)``;
``walkers_<m>_impact``
    ``x+`` and its Jacobian (row-major);
``walkers_<m>_stride``
    the tableau, the calls above and the driver: ``walkers_<m>_strides(...)``.

They are also written to ``derivations/walkers/c/`` (with the driver) and
compiled and loaded by :func:`symgait.codegen.build.load_ctypes` (once, cached).

Examples
--------
>>> files = stride_sources("simplest")
>>> sorted(files)[:3]
['walkers_simplest_delta.c', 'walkers_simplest_delta.h', 'walkers_simplest_dynamics.c']
>>> "walkers_simplest_strides" in files["walkers_simplest_stride.h"]
True
"""

from __future__ import annotations

import ctypes
import functools
import os
from concurrent.futures import ThreadPoolExecutor
from importlib import resources
from typing import Any

import numpy as np

#: Status codes of a stride (index = code), as returned by the C driver.
STATUS = ("strike", "fall", "no strike", "diverged")
#: The hand-written driver (package data, copied into ``derivations/walkers/c/``).
DRIVER = "walkers_stride_driver.h"
#: What each generated piece computes (the header comment of its C file).
PIECES = {
    "rhs": "swing dynamics xdot = f(x, p)",
    "guard_dx": "gradient of the heel-strike function d g / d x",
    "delta": "heel-strike (impact) map x+ = Delta(x-)",
}
#: Files that the derivation's function specifications already provide for the passive walkers.
SPEC_PIECES = ("dynamics", "impact", "guard")


def driver_source() -> str:
    """Text of the hand-written C driver."""
    return resources.files("symgait.walkers").joinpath("c", DRIVER).read_text()


def model_functions(model: str, ds: Any = None,
                    functions: tuple[Any, Any, Any] | None = None) -> dict[str, Any]:
    """CasADi functions of the pieces of ``model``'s stride (keys: see the module docstring).

    The passive walkers' ``dynamics``, ``impact`` and ``guard`` are the
    derivation's function specifications; the five-link biped's come from
    :func:`symgait.walkers.fivelink.stride_functions` (the closed loop of
    the hand design).  ``functions = (f, impact, guard)`` replaces them (e.g.
    the five-link biped under another design): ``f(x, p) -> (xdot, ...)``,
    ``impact(x, p) -> (x_plus, jac_x_plus_x)``, ``guard(x, p) -> g[3]``.

    Parameters
    ----------
    model : str
        ``"simplest"``, ``"compass"`` or ``"fivelink"``.
    ds : DerivationSet, optional
        The walkers' derivation (default: loaded, cached).
    functions : tuple of casadi.Function, optional
        ``(f, impact, guard)`` replacing the model's (see above).

    Returns
    -------
    dict of str to casadi.Function
        ``rhs``, ``dynamics``, ``guard``, ``guard_dx``, ``delta``, ``impact``.
    """
    import casadi as ca

    from symgait.codegen.casadi_bridge import casadi_function

    if model == "fivelink" or functions is not None:
        if functions is None:
            from symgait.walkers.fivelink import stride_functions

            functions = stride_functions()
        f, imp, grd = functions
        n, n_p = f.nnz_in(0), f.nnz_in(1)
        x, p = ca.SX.sym("x", n), ca.SX.sym("p", n_p)
        res = f(x, p)
        res = res if isinstance(res, (list, tuple)) else [res]
        xdot = res[0]
        outs, names = [xdot], ["xdot"]
        if len(res) > 1:
            outs.append(res[1])
            names.append("u")
        jac = ca.reshape(ca.jacobian(xdot, x).T, -1, 1)
        dyn = ca.Function(f"walkers_{model}_dynamics", [x, p],
                          [ca.densify(v) for v in (*outs, jac)], ["x", "p"],
                          [*names, "jac_xdot_x"])
    else:
        from symgait.models import derivation

        ds = ds if ds is not None else derivation("walkers")
        dyn = casadi_function(ds.function(f"walkers_{model}_dynamics"))
        imp = casadi_function(ds.function(f"walkers_{model}_impact"))
        grd = casadi_function(ds.function(f"walkers_{model}_guard"))
    n, n_p = dyn.nnz_in(0), dyn.nnz_in(1)
    x, p = ca.SX.sym("x", n), ca.SX.sym("p", n_p)
    # dense outputs: the C driver reads every entry (a sparse output writes its nonzeros only)
    rhs = ca.Function(f"walkers_{model}_rhs", [x, p], [ca.densify(dyn(x, p)[0])], ["x", "p"],
                      ["xdot"])
    gx = ca.jacobian(grd(x, p)[0], x)
    gdx = ca.Function(f"walkers_{model}_guard_dx", [x, p], [ca.densify(ca.reshape(gx, n, 1))],
                      ["x", "p"], ["g_x"])
    sym = ca.MX if imp.is_a("MXFunction") else ca.SX
    xi, pi = sym.sym("x", n), sym.sym("p", n_p)
    delta = ca.Function(f"walkers_{model}_delta", [xi, pi],
                        [ca.densify(imp.call([xi, pi], sym is ca.MX, False)[0])], ["x", "p"],
                        ["x_plus"])
    return {"rhs": rhs, "dynamics": dyn, "guard": grd, "guard_dx": gdx, "delta": delta,
            "impact": imp}


#: Header comments of the five-link biped's pieces (the passive walkers' come from their
#: function specifications).
FIVELINK_PIECES = {
    "dynamics": "five-link biped, closed loop (HZD controller): xdot = f(x), joint torques u, "
                "jac_xdot_x = df/dx row-major",
    "impact": "five-link biped heel strike: x_plus = Delta(x-), jac_x_plus_x row-major",
    "guard": "five-link biped: (-swing-foot height normal to the slope, 1/2 - phase s, "
             "hip height)",
}


def _jac_index(f: Any) -> int:
    return next(j for j in range(f.n_out()) if f.name_out(j).startswith("jac_"))


def _wrapper(c_name: str, fn: Any, fname: str, outs: dict[int, str], args: str) -> str:
    """A static C function calling the generated ``fname`` with stack work arrays."""
    sizes = [max(1, v) for v in (fn.sz_arg(), fn.sz_res(), fn.sz_iw(), fn.sz_w())]
    lines = [f"static void {c_name}({args}) {{",
             f"  const double* arg[{sizes[0]}];", f"  double* res[{sizes[1]}];",
             f"  long long int iw[{sizes[2]}];", f"  double w[{sizes[3]}];",
             "  arg[0] = x;", "  arg[1] = p;"]
    lines += [f"  res[{j}] = {outs.get(j, '0')};" for j in range(fn.n_out())]
    lines += [f"  {fname}(arg, res, iw, w, 0);", "}"]
    return "\n".join(lines)


def glue_c(model: str, fns: dict[str, Any], info: Any) -> dict[str, str]:
    """``walkers_<model>_stride.c/.h``: the driver instantiated for ``model``.

    Parameters
    ----------
    model : str
        The walker (used in the C names).
    fns : dict of str to casadi.Function
        Its pieces (:func:`model_functions`).
    info : ModelInfo
        Its state and parameter names and stride options
        (:func:`symgait.walkers.settings.model_info`).

    Returns
    -------
    dict of str to str
        File name -> C source.
    """
    from symgait.walkers import rk8

    n, n_p = fns["rhs"].nnz_in(0), fns["rhs"].nnz_in(1)
    pre = f"walkers_{model}"
    xp = "const double* x, const double* p"
    wrappers = [
        _wrapper("wk_rhs", fns["rhs"], f"{pre}_rhs", {0: "xdot"}, f"{xp}, double* xdot"),
        _wrapper("wk_rhs_jac", fns["dynamics"], f"{pre}_dynamics",
                 {0: "xdot", _jac_index(fns["dynamics"]): "jac"},
                 f"{xp}, double* xdot, double* jac"),
        _wrapper("wk_guard", fns["guard"], f"{pre}_guard", {0: "g"}, f"{xp}, double* g"),
        _wrapper("wk_guard_dx", fns["guard_dx"], f"{pre}_guard_dx", {0: "gx"},
                 f"{xp}, double* gx"),
        _wrapper("wk_delta", fns["delta"], f"{pre}_delta", {0: "xplus"}, f"{xp}, double* xplus"),
        _wrapper("wk_impact_jac", fns["impact"], f"{pre}_impact",
                 {0: "xplus", _jac_index(fns["impact"]): "jac"},
                 f"{xp}, double* xplus, double* jac"),
    ]
    up = pre.upper()
    heads = "".join(f'#include "{pre}_{k}.h"\n' for k in ("rhs", "dynamics", "guard",
                                                          "guard_dx", "delta", "impact"))
    c = (f"/* symgait: {model} walker: one compiled stride, batched (see {DRIVER}). */\n"
         f'#include "{pre}_stride.h"\n{heads}\n'
         f"#define WK_N {n}\n#define WK_NP {n_p}\n#define WK_STRIDES {pre}_strides\n"
         f"#define WK_FLOW {pre}_flow\n"
         + rk8.c_tableau() + "\n" + "\n\n".join(wrappers) + "\n\n" f'#include "{DRIVER}"\n')
    h = (f"/* symgait: {model} walker: one compiled stride (event location, impact,\n"
         f" * optional exact Jacobian), batched over rows; see {DRIVER}. */\n"
         f"#ifndef {up}_STRIDE_H\n#define {up}_STRIDE_H\n"
         "#ifdef __cplusplus\nextern \"C\" {\n#endif\n"
         f"#define {up}_N {n}  /* state: {', '.join(info.state)} */\n"
         f"#define {up}_NP {n_p}  /* parameters: {', '.join(info.params)} */\n"
         f"#define {up}_H {info.h!r}  /* default step length */\n"
         f"#define {up}_T_MIN {info.t_min!r}  /* strikes before this time are ignored */\n"
         f"#define {up}_T_MAX {info.t_max!r}  /* no strike by then: status 2 */\n"
         "/* status: 0 strike, 1 fall, 2 no strike, 3 diverged; opts = {h, t_min, t_max} */\n"
         f"int {pre}_strides(long long R, const double* x0, const double* p, long long p_stride,\n"
         "    const double* opts, double* x_next, double* T, int* status, double* jac,\n"
         "    double* flow_jac, double* x_minus, double* info);\n"
         "/* K steps of length h[r] from each row, no events: states and guards after each */\n"
         f"int {pre}_flow(long long R, const double* x0, const double* p, long long p_stride,\n"
         "    const double* h, long long K, double* xs, double* gs);\n"
         "#ifdef __cplusplus\n}\n#endif\n#endif\n")
    return {f"{pre}_stride.c": c, f"{pre}_stride.h": h}


def build_sources(model: str, ds: Any = None) -> dict[str, str]:
    """Every C file of ``model``'s compiled stride (generated now, not cached).

    Parameters
    ----------
    model : str
        ``"simplest"``, ``"compass"`` or ``"fivelink"``.
    ds : DerivationSet, optional
        The walkers' derivation (default: loaded, cached; unused for the
        five-link biped).

    Returns
    -------
    dict of str to str
        File name -> text (``.c``, ``.h`` and the driver), sorted by name.
    """
    from symgait.codegen.cgen import function_c
    from symgait.walkers.settings import model_info

    if model != "fivelink" and ds is None:
        from symgait.models import derivation

        ds = derivation("walkers")
    fns = model_functions(model, ds)
    out: dict[str, str] = {}
    for key, fn in fns.items():
        if key in SPEC_PIECES:
            desc = (FIVELINK_PIECES[key] if model == "fivelink"
                    else ds.function(fn.name()).description)
        else:
            desc = f"{model} walker: {PIECES[key]}"
        out.update(function_c(fn, desc))
    out.update(glue_c(model, fns, model_info(model)))
    out[DRIVER] = driver_source()
    return dict(sorted(out.items()))


def _generating_modules(model: str) -> list[str]:
    mods = ["symgait.walkers.compiled", "symgait.walkers.rk8", "symgait.walkers.stridemap",
            "symgait.codegen.cgen", "symgait.codegen.casadi_bridge"]
    if model == "fivelink":
        mods += ["symgait.walkers.fivelink", "symgait.walkers.hzd", "symgait.walkers.mechanics"]
    else:
        from symgait.walkers.derive import DERIVATION_MODULES

        mods += list(DERIVATION_MODULES)
    return mods


@functools.lru_cache(maxsize=8)
def stride_sources(model: str) -> dict[str, str]:
    """:func:`build_sources`, cached on disk by the source of what generates it.

    Parameters
    ----------
    model : str
        ``"simplest"``, ``"compass"`` or ``"fivelink"``.

    Returns
    -------
    dict of str to str
        File name -> text (also memoised in the process: do not modify it).
    """
    import hashlib

    import casadi as ca

    from symgait.symbolic.cache import cached, source_key

    extra = hashlib.sha256(driver_source().encode()).hexdigest()
    key = source_key(_generating_modules(model), ca.__version__, extra)
    return cached(f"walkers_stride_c_{model}", key, lambda: build_sources(model))


class CompiledStride:
    """The compiled stride of ``model`` (its shared library, loaded once).

    Parameters
    ----------
    model : str
        ``"simplest"``, ``"compass"`` or ``"fivelink"``.
    """

    def __init__(self, model: str) -> None:
        from symgait.codegen.build import load_ctypes

        self.model = model
        from symgait.walkers.settings import model_info

        info = model_info(model)
        self.n, self.n_p = len(info.state), len(info.params)
        lib = load_ctypes(stride_sources(model), f"walkers_{model}_stride")
        fn = getattr(lib, f"walkers_{model}_strides")
        ptr = ctypes.c_void_p
        fn.restype = ctypes.c_int
        fn.argtypes = [ctypes.c_longlong, ptr, ptr, ctypes.c_longlong, ptr, ptr, ptr, ptr, ptr,
                       ptr, ptr, ptr]
        flow = getattr(lib, f"walkers_{model}_flow")
        flow.restype = ctypes.c_int
        flow.argtypes = [ctypes.c_longlong, ptr, ptr, ctypes.c_longlong, ptr, ctypes.c_longlong,
                         ptr, ptr]
        self._lib, self._fn, self._flow = lib, fn, flow

    def flow(self, X0: np.ndarray, P: np.ndarray, h: np.ndarray, K: int
             ) -> tuple[np.ndarray, np.ndarray]:
        """``K`` steps of length ``h[r]`` from each row, without events.

        Parameters
        ----------
        X0 : numpy.ndarray
            Shape ``(R, n)``: initial states.
        P : numpy.ndarray
            Parameters, ``(n_p,)`` for every row or ``(R, n_p)``.
        h : float or numpy.ndarray
            Step length per row (broadcast to ``(R,)``), model time units.
        K : int
            Number of steps (>= 0).

        Returns
        -------
        xs : numpy.ndarray
            Shape ``(R, K, n)``: the states after each step.
        gs : numpy.ndarray
            Shape ``(R, K, 3)``: the guard after each step.
        """
        X0 = np.ascontiguousarray(X0, dtype=np.float64)
        R, n = X0.shape
        P = np.ascontiguousarray(P, dtype=np.float64)
        H = np.ascontiguousarray(np.broadcast_to(np.asarray(h, dtype=np.float64), (R,)))
        xs, gs = np.empty((R, K, n)), np.empty((R, K, 3))
        self._flow(R, X0.ctypes.data, P.ctypes.data, 0 if P.ndim == 1 else self.n_p,
                   H.ctypes.data, K, xs.ctypes.data, gs.ctypes.data)
        return xs, gs

    def __call__(self, X0: np.ndarray, P: np.ndarray, opts: tuple[float, float, float], *,
                 jacobian: bool = False, flow_jacobian: bool = False, threads: int = 1
                 ) -> dict[str, np.ndarray]:
        """Strides of the rows of ``X0`` (``(R, n)``) with parameters ``P`` (``(n_p,)`` or
        ``(R, n_p)``): ``x_next``, ``T``, ``status``, ``x_minus``, ``info`` and, on
        request, ``jacobian`` / ``flow_jacobian`` (``(R, n, n)``)."""
        X0 = np.ascontiguousarray(X0, dtype=np.float64)
        R, n = X0.shape
        P = np.ascontiguousarray(P, dtype=np.float64)
        p_stride = 0 if P.ndim == 1 else self.n_p
        out = {"x_next": np.empty((R, n)), "T": np.empty(R), "status": np.empty(R, np.int32),
               "x_minus": np.empty((R, n)), "info": np.empty((R, 2))}
        if jacobian:
            out["jacobian"] = np.empty((R, n, n))
        if flow_jacobian:
            out["flow_jacobian"] = np.empty((R, n, n))
        o = np.array(opts, dtype=np.float64)

        def run(lo: int, hi: int) -> int:
            def at(a: np.ndarray | None, width: int) -> int | None:
                return None if a is None else a.ctypes.data + lo * width * 8

            return self._fn(hi - lo, at(X0, n), P.ctypes.data + lo * p_stride * 8, p_stride,
                            o.ctypes.data, at(out["x_next"], n), at(out["T"], 1),
                            out["status"].ctypes.data + lo * 4, at(out.get("jacobian"), n * n),
                            at(out.get("flow_jacobian"), n * n), at(out["x_minus"], n),
                            at(out["info"], 2))

        threads = max(1, min(int(threads), R // 16 or 1))
        bounds = np.linspace(0, R, threads + 1).astype(int).tolist()
        if threads == 1:
            codes = [run(0, R)]
        else:
            with ThreadPoolExecutor(threads) as ex:
                codes = list(ex.map(run, bounds[:-1], bounds[1:]))
        if any(codes):
            raise ValueError(f"invalid stride options {tuple(opts)}")
        return out


@functools.lru_cache(maxsize=4)
def compiled_stride(model: str) -> CompiledStride:
    """The (cached) :class:`CompiledStride` of ``model``.

    Parameters
    ----------
    model : str
        ``"simplest"``, ``"compass"`` or ``"fivelink"``.

    Returns
    -------
    CompiledStride
        Loaded once per process (compiled once, cached on disk).
    """
    return CompiledStride(model)


def default_threads() -> int:
    """Threads for large batches: the CPU count (at most 8)."""
    return max(1, min(os.cpu_count() or 1, 8))
