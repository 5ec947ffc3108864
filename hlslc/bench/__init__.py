"""The benchmarks behind `hlslc bench`, and the report they write into docs/.

Each benchmark is a module here exposing `run(quick: bool) -> str`, a Markdown section with
medians and ratios measured in one run.  The command (`hlslc.commands.bench`) writes each
section to `docs/bench/NAME.md` and then rebuilds `docs/performance.md` from every section
file present (`write_report`), so re-running one benchmark never loses the others' results.
A benchmark that cannot run on this machine (an optional tool missing) raises
`BenchUnavailable`, which the command reports as a usage error.  Timed unit tests are not how
speed is checked; this is.
"""

from __future__ import annotations

import datetime
import os
import platform

# name -> module; order is the order of sections in docs/performance.md
BENCHMARKS = {
    "frontend": "hlslc.bench.frontend",
    "numpy": "hlslc.bench.numpy_bench",
    "gl": "hlslc.bench.gl_bench",
    "figures": "hlslc.bench.figures",
    "scene": "hlslc.bench.scene_bench",
    "stable": "hlslc.bench.stability",
    "hazards": "hlslc.conform.stability:run_hazards",
    "accuracy": "hlslc.bench.accuracy",
    "corpus": "hlslc.bench.corpus",  # needs --corpus DIR (held-out corpora live outside)
}
# Sections that are not performance: spliced into their own page between the markers
# `<!-- NAME:begin -->` and `<!-- NAME:end -->` instead of into performance.md.
ELSEWHERE = {"hazards": "stability.md", "accuracy": "accuracy.md",
             "corpus": "corpus.md"}  # (no such page: the corpus section stays in docs/bench/)


class BenchUnavailable(Exception):
    """A benchmark cannot run here; the message says what to install."""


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
    now = datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC")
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


def write_report(out: str) -> None:
    parts = [
        "# Performance\n",
        "Written by `hlslc bench` (see docs/bench/ for each section as last measured). "
        "Every number is a median over repeated runs measured in one run of the benchmark, "
        "and every comparison is a ratio of numbers measured side by side; the machines are "
        "shared and noisy, so absolute times vary between runs by 10-30%.\n",
    ]
    for name, page in ELSEWHERE.items():
        _splice(out, name, page)
    for name in BENCHMARKS:
        if name in ELSEWHERE:
            continue
        path = os.path.join(out, "bench", f"{name}.md")
        if os.path.exists(path):
            with open(path, encoding="utf-8") as fh:
                parts.append(fh.read())
    with open(os.path.join(out, "performance.md"), "w", encoding="utf-8") as fh:
        fh.write("\n".join(parts))


def _splice(out: str, name: str, page: str) -> None:
    """Put docs/bench/NAME.md between NAME's markers in OUT/PAGE (when both exist)."""
    section, target = os.path.join(out, "bench", f"{name}.md"), os.path.join(out, page)
    if not (os.path.exists(section) and os.path.exists(target)):
        return
    with open(section, encoding="utf-8") as fh:
        body = fh.read()
    with open(target, encoding="utf-8") as fh:
        text = fh.read()
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    if begin in text and end in text:
        head, rest = text.split(begin, 1)
        text = head + begin + "\n" + body.rstrip() + "\n" + end + rest.split(end, 1)[1]
        with open(target, "w", encoding="utf-8") as fh:
            fh.write(text)
