"""The few core helpers of this round's conventions that the gait package uses.

Until the core's ``symgait.results`` / the new ``symgait.io`` writers and the
``require_int`` / ``require_array`` validators are available, the fallbacks
below implement the documented signatures (docs: CONVENTIONS of the round);
when the core ones exist they are used instead, so nothing here changes
behaviour once they land.

Examples
--------
>>> from symgait.gait.compat import require_int
>>> require_int("n_boot", 20, lo=20)
20
"""

from __future__ import annotations

import contextlib
import dataclasses
import json
import math
import os
import shutil
import tempfile
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from symgait.errors import InputError

try:  # the core's versions, once they exist
    from symgait.errors import require_int  # type: ignore[attr-defined]
except ImportError:  # pragma: no cover - exercised until the core lands

    def require_int(name: str, x: object, lo: int | None = None, hi: int | None = None) -> int:
        """``x`` as an int within ``[lo, hi]`` (bools and non-integral values refused)."""
        if isinstance(x, bool):
            raise InputError(name, x, "must be an integer")
        try:
            v = int(x)  # type: ignore[arg-type]
            ok = float(x) == v  # type: ignore[arg-type]
        except (TypeError, ValueError, OverflowError):
            raise InputError(name, x, "must be an integer") from None
        if not ok:
            raise InputError(name, x, "must be an integer")
        if lo is not None and v < lo:
            raise InputError(name, x, f"must be an integer >= {lo}")
        if hi is not None and v > hi:
            raise InputError(name, x, f"must be an integer <= {hi}")
        return v

try:
    from symgait.errors import require_seed  # type: ignore[attr-defined]
except ImportError:  # pragma: no cover

    def require_seed(name: str, x: object) -> int | None:
        """A seed: an int in ``[0, 2**32 - 1]`` or ``None``."""
        if x is None:
            return None
        return require_int(name, x, 0, 2**32 - 1)

try:
    from symgait.errors import require_work  # type: ignore[attr-defined]
except ImportError:  # pragma: no cover

    def require_work(name: str, n: float, limit: float, why: str) -> None:
        """Refuse ``n`` units of work above ``limit`` before any of it starts."""
        if not n <= limit:
            raise InputError(name, n, f"asks for {n:.3g} {why}; at most {limit:.3g} allowed")


class Result:
    """Base of the frozen result dataclasses (``as_dict`` gives plain JSON types)."""

    def as_dict(self) -> dict[str, Any]:
        """Fields as plain JSON types, recursively."""
        return {f.name: jsonable(getattr(self, f.name))
                for f in dataclasses.fields(self)}  # type: ignore[arg-type]

    def __getitem__(self, key: str) -> Any:
        return self.as_dict()[key]


try:
    from symgait.results import Result as _CoreResult  # type: ignore[import-not-found]

    Result = _CoreResult  # type: ignore[misc,assignment]  # noqa: F811
except ImportError:  # pragma: no cover
    pass


def jsonable(x: Any) -> Any:
    """NumPy arrays/scalars, complex numbers and results as plain JSON types."""
    if isinstance(x, Result) and hasattr(x, "as_dict"):
        return x.as_dict()
    if isinstance(x, dict):
        return {str(k): jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return [jsonable(v) for v in x.tolist()] if x.ndim else jsonable(x.item())
    if isinstance(x, (complex, np.complexfloating)):
        return {"re": float(x.real), "im": float(x.imag)}
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (int, np.integer)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        return float(x)
    if isinstance(x, Path):
        return str(x)
    return x


def dumps(obj: Any) -> str:
    """The CLI's JSON (``allow_nan=False``: a non-finite number is an error)."""
    try:
        from symgait.results import dumps as core_dumps  # type: ignore[import-not-found]

        return core_dumps(obj)
    except ImportError:
        return json.dumps(jsonable(obj), indent=1, allow_nan=False)


def require_finite_result(what: str, values: Any, inputs: dict[str, Any] | None = None) -> None:
    """Raise :class:`InputError` if ``values`` holds NaN or inf (a promised finite result)."""
    a = np.asarray(values, dtype=complex if np.iscomplexobj(values) else float)
    if not np.all(np.isfinite(a)):
        name = next(iter(inputs), "input") if inputs else "input"
        shown = ", ".join(f"{k} = {v!r}" for k, v in (inputs or {}).items())
        raise InputError(name, (inputs or {}).get(name, "-"),
                         f"gives a non-finite {what} ({shown})")


def write_text(path: str | os.PathLike[str], text: str, *, argument: str = "out") -> Path:
    """Atomic text write; a missing or unwritable parent is an :class:`InputError`."""
    return write_bytes(path, text.encode("utf-8"), argument=argument)


def write_bytes(path: str | os.PathLike[str], data: bytes, *, argument: str = "out") -> Path:
    """Atomic byte write (temporary file in the target directory, then rename)."""
    target = Path(path)
    if target.is_dir():
        raise InputError(argument, str(path), "is a directory; give a file name")
    parent = target.parent if str(target.parent) else Path(".")
    if not parent.is_dir():
        raise InputError(argument, str(path), f"needs an existing folder {parent}")
    try:
        fd, tmp = tempfile.mkstemp(dir=parent, prefix=f".{target.name}.", suffix=".tmp")
    except OSError as exc:
        raise InputError(argument, str(path), f"cannot be written ({exc.strerror})") from None
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, target)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return target


def csv_text(names: Sequence[str], data: np.ndarray, fmt: str = "%.17g") -> str:
    """CSV text with a header (vectorised formatting, no per-row Python)."""
    import io

    buf = io.StringIO()
    np.savetxt(buf, np.atleast_2d(np.asarray(data, dtype=float)), fmt=fmt, delimiter=",",
               header=",".join(names), comments="")
    return buf.getvalue()


def write_csv(path: str | os.PathLike[str], names: Sequence[str], data: np.ndarray, *,
              argument: str = "out", fmt: str = "%.17g") -> Path:
    """Write a numeric table with a header atomically."""
    return write_text(path, csv_text(names, data, fmt), argument=argument)


@contextlib.contextmanager
def output_directory(path: str | os.PathLike[str], *, argument: str = "out") -> Iterator[Path]:
    """Build a directory in a temporary sibling; move it in place only when complete.

    An existing directory is replaced only if it holds nothing but files this
    package writes (``*.csv``, ``*.json``, ``*.png``); a file is never replaced.
    """
    target = Path(path)
    if target.exists() and not target.is_dir():
        raise InputError(argument, str(path), "exists and is not a directory")
    if target.is_dir() and any(p.is_dir() or p.suffix not in (".csv", ".json", ".png")
                               for p in target.iterdir()):
        raise InputError(argument, str(path), "is a directory holding other files; "
                         "give a new or an earlier output folder")
    parent = target.parent if str(target.parent) else Path(".")
    if not parent.is_dir():
        raise InputError(argument, str(path), f"needs an existing folder {parent}")
    try:
        tmp = Path(tempfile.mkdtemp(dir=parent, prefix=f".{target.name}."))
    except OSError as exc:
        raise InputError(argument, str(path), f"cannot be written ({exc.strerror})") from None
    try:
        yield tmp
        if target.is_dir():
            old = Path(tempfile.mkdtemp(dir=parent, prefix=f".{target.name}.old."))
            os.replace(target, old / "d")
            os.replace(tmp, target)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, target)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)


def save_figure(fig: Any, path: str | os.PathLike[str], *, argument: str = "out") -> Path:
    """Write ``fig`` as a PNG (110 dpi) atomically and close it."""
    import io

    from symgait.io import pyplot

    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    pyplot().close(fig)
    return write_bytes(path, buf.getvalue(), argument=argument)


def finite_or_none(x: float) -> float | None:
    """``x`` if finite, else ``None`` (for optional JSON numbers)."""
    return float(x) if math.isfinite(x) else None
