"""The benchmarks of ``symgait bench``: one module ``bench_<area>`` per area.

Each module defines ``run(quick: bool) -> list[dict]`` returning rows built
with :func:`symgait.bench.row`: our code and the baseline a user would
otherwise reach for, timed side by side in the same run (medians).
They ship inside the package, so ``symgait bench`` works from an installed
wheel; a baseline library that is not installed (``pip install
"symgait[bench]"``) turns its rows into a note instead of an error.
"""
