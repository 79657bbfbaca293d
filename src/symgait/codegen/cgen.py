"""Generate self-contained C sources and headers from a :class:`FunctionSpec`.

The C file holds CasADi's generated function (double precision, work arrays
passed in by the caller) and a batch loop ``<name>_batch`` that evaluates
``n`` rows with fixed-size work arrays on the stack: no dynamic allocation.

Batch interface (declared in the header)::

    int <name>_batch(long long n, const double** in, const long long* in_stride,
                     double** out);

``in[k]`` points at ``n * in_stride[k]`` doubles (row-major, one row per
evaluation) or, with ``in_stride[k] == 0``, at one row shared by all
evaluations; ``out[j]`` receives ``n`` rows of ``<name>_NOUT_j`` doubles.
Returns 0 on success.

Examples
--------
>>> import sympy as sp
>>> from symgait.symbolic import FunctionSpec
>>> x = sp.Symbol("x")
>>> src = generate_c(FunctionSpec("demo_g", (("x", (x,)),), (("y", (x**2,)),)))
>>> sorted(src)
['demo_g.c', 'demo_g.h']
>>> "demo_g_batch" in src["demo_g.h"]
True
"""

from __future__ import annotations

import re
import tempfile
from pathlib import Path

import casadi as ca

from symgait.codegen.casadi_bridge import casadi_function
from symgait.symbolic.derivation import FunctionSpec


def _c_ident(name: str) -> str:
    return name.upper()


def generate_c(spec: FunctionSpec, f: ca.Function | None = None) -> dict[str, str]:
    """C source and header for ``spec``, as ``{filename: text}``.

    Parameters
    ----------
    spec : FunctionSpec
        What to generate.
    f : casadi.Function, optional
        The already-built function (default: built from ``spec``).

    Returns
    -------
    dict
        ``{"<name>.c": source, "<name>.h": header}``.

    Examples
    --------
    >>> import sympy as sp
    >>> from symgait.symbolic import FunctionSpec
    >>> x = sp.Symbol("x")
    >>> sorted(generate_c(FunctionSpec("cube_gc", (("x", (x,)),), (("y", (x**3,)),))))
    ['cube_gc.c', 'cube_gc.h']
    """
    f = f if f is not None else casadi_function(spec)
    return function_c(f, spec.description or spec.name)


def function_c(f: ca.Function, description: str = "") -> dict[str, str]:
    """C source and header of any ``casadi.Function`` (e.g. an MX stride map).

    Same output as :func:`generate_c` (batch loop, size macros, ``-Wextra``
    clean), for functions not built from a :class:`FunctionSpec`.

    Parameters
    ----------
    f : casadi.Function
        Any CasADi function (SX or MX); its name must be a C identifier.
    description : str, optional
        One line for the header comment (default: the function's name).

    Returns
    -------
    dict of str to str
        ``{"<name>.c": source, "<name>.h": header}`` with ``<name> = f.name()``.

    Examples
    --------
    >>> x = ca.MX.sym("x", 2)
    >>> src = function_c(ca.Function("demo_mx", [x], [ca.sin(x)], ["x"], ["y"]), "demo")
    >>> "#define DEMO_MX_NOUT_0 2  /* output y */" in src["demo_mx.h"]
    True
    """
    name = f.name()
    with tempfile.TemporaryDirectory() as tmp:
        cg = ca.CodeGenerator(f"{name}.c", {"with_header": True, "casadi_real": "double",
                                            "casadi_int": "long long int"})
        cg.add(f)
        cg.generate(tmp + "/")
        c_text = Path(tmp, f"{name}.c").read_text()
        h_text = Path(tmp, f"{name}.h").read_text()
    c_text = _silence_unused_parameters(c_text)
    up = _c_ident(name)
    n_in, n_out = f.n_in(), f.n_out()
    defs = [f"#define {up}_N_IN {n_in}", f"#define {up}_N_OUT {n_out}"]
    for k in range(n_in):
        defs.append(f"#define {up}_NIN_{k} {f.nnz_in(k)}  /* input {f.name_in(k)} */")
    for j in range(n_out):
        defs.append(f"#define {up}_NOUT_{j} {f.nnz_out(j)}  /* output {f.name_out(j)} */")
    doc = description or name
    proto = (
        f"\n/* symgait: {doc}\n"
        f" * Inputs: {', '.join(f'{f.name_in(k)}[{f.nnz_in(k)}]' for k in range(n_in))}\n"
        f" * Outputs: {', '.join(f'{f.name_out(j)}[{f.nnz_out(j)}]' for j in range(n_out))}\n"
        " * Jacobian outputs jac_<out>_<in> are row-major (len(out) x len(in)).\n"
        " * Batch: in[k] holds n rows of NIN_k doubles (in_stride[k] = NIN_k) or one\n"
        " * shared row (in_stride[k] = 0); out[j] receives n rows of NOUT_j doubles. */\n"
        + "\n".join(defs)
        + f"\nint {name}_batch(long long n, const double** in, const long long* in_stride,"
        " double** out);\n"
    )
    h_text = _insert_before_cplusplus_end(h_text, proto)
    sz_arg, sz_res, sz_iw, sz_w = f.sz_arg(), f.sz_res(), f.sz_iw(), f.sz_w()
    in_ptrs = "\n".join(
        f"    arg[{k}] = in[{k}] + i * in_stride[{k}];" for k in range(n_in)
    )
    out_ptrs = "\n".join(
        f"    res[{j}] = out[{j}] + i * {f.nnz_out(j)};" for j in range(n_out)
    )
    batch = f"""
/* symgait batch loop: fixed-size work arrays, no dynamic allocation. */
CASADI_SYMBOL_EXPORT int {name}_batch(long long n, const double** in,
                                      const long long* in_stride, double** out) {{
  const casadi_real* arg[{max(sz_arg, 1)}];
  casadi_real* res[{max(sz_res, 1)}];
  casadi_int iw[{max(sz_iw, 1)}];
  casadi_real w[{max(sz_w, 1)}];
  long long i;
  for (i = 0; i < n; ++i) {{
{in_ptrs}
{out_ptrs}
    if ({name}(arg, res, iw, w, 0)) return 1;
  }}
  return 0;
}}
"""
    c_text = _insert_before_cplusplus_end(c_text, batch)
    return {f"{name}.c": c_text, f"{name}.h": h_text}


def _silence_unused_parameters(text: str) -> str:
    """Add ``(void)param;`` to CasADi functions that may ignore parameters (-Wextra -Werror)."""

    def fix(m: re.Match) -> str:
        names = [re.split(r"[\s*]+", q.strip())[-1] for q in m.group(2).split(",")]
        casts = " ".join(f"(void){n};" for n in names if n and n != "void")
        return f"{m.group(1)}({m.group(2)}) {{\n  {casts}"

    return re.sub(r"^(static int casadi_f\d+|CASADI_SYMBOL_EXPORT void \w+_release)\(([^)]*)\) \{",
                  fix, text, flags=re.M)


def _insert_before_cplusplus_end(text: str, block: str) -> str:
    marker = "#ifdef __cplusplus\n} /* extern \"C\" */\n#endif"
    idx = text.rfind(marker)
    if idx < 0:
        return text + block
    return text[:idx] + block + "\n" + text[idx:]
