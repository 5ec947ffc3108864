"""`hlslc bench`: the benchmarks, and the report they write into docs/.

Each benchmark is a module here exposing `run(quick: bool) -> str`, a Markdown section with
medians and ratios measured in one run.  A run writes its section to `docs/bench/NAME.md` and
then rebuilds `docs/performance.md` from every section file present, so re-running one
benchmark never loses the others' results.  Timed unit tests are not how speed is checked;
this is.
"""

from __future__ import annotations

import argparse
import datetime
import os
import platform
import sys
from importlib import import_module

# name -> module; order is the order of sections in docs/performance.md
BENCHMARKS = {
    "frontend": "hlslc.bench.frontend",
    "numpy": "hlslc.bench.numpy_bench",
    "gl": "hlslc.bench.gl_bench",
    "figures": "hlslc.bench.figures",
}

REPO_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def machine_line() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            for line in fh:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    import numpy

    return (f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}, "
            f"NumPy {numpy.__version__}")


def header(title: str) -> str:
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    return f"## {title}\n\nMeasured {now} on {machine_line()}.\n"


def as_uploaded(values):
    """cbuffer values as a D3D application uploads them and both backends read them: `float`
    members rounded to float32 (then held as float64, for the float64 oracles), recursively
    through dicts (structs) and lists (arrays of structs)."""
    import numpy as np

    if isinstance(values, dict):
        return {k: as_uploaded(v) for k, v in values.items()}
    if isinstance(values, list):
        return [as_uploaded(v) for v in values]
    return np.asarray(values, dtype=np.float32).astype(np.float64)


def cmd_bench(args: argparse.Namespace) -> int:
    names = args.which or list(BENCHMARKS)
    unknown = [n for n in names if n not in BENCHMARKS]
    if unknown:
        from hlslc.cli import UsageError

        raise UsageError(f"unknown benchmark {', '.join(unknown)} "
                         f"(known: {', '.join(BENCHMARKS)})")
    out = args.out or os.path.join(REPO_ROOT, "docs")
    sections = os.path.join(out, "bench")
    os.makedirs(sections, exist_ok=True)
    for name in names:
        print(f"bench: running {name} ...", file=sys.stderr)
        text = import_module(BENCHMARKS[name]).run(quick=args.quick)
        with open(os.path.join(sections, f"{name}.md"), "w", encoding="utf-8") as fh:
            fh.write(text.rstrip() + "\n")
        print(text)
    write_report(out)
    return 0


def write_report(out: str) -> None:
    parts = [
        "# Performance\n",
        "Written by `hlslc bench` (see docs/bench/ for each section as last measured). "
        "Every number is a median over repeated runs measured in one run of the benchmark, "
        "and every comparison is a ratio of numbers measured side by side; the machines are "
        "shared and noisy, so absolute times vary between runs by 10-30%.\n",
    ]
    for name in BENCHMARKS:
        path = os.path.join(out, "bench", f"{name}.md")
        if os.path.exists(path):
            with open(path, encoding="utf-8") as fh:
                parts.append(fh.read())
    with open(os.path.join(out, "performance.md"), "w", encoding="utf-8") as fh:
        fh.write("\n".join(parts))
