"""Timing helpers shared by the benchmarks: medians of repeated runs, interleaved processes.

Whole processes are timed from this interpreter's own executable (a virtual environment's
`python`, never a shim), interleaving the commands being compared so that load on the shared
machine hits all of them alike.
"""

from __future__ import annotations

import statistics
import subprocess
import time
from collections.abc import Callable, Sequence


def best_and_median(fn: Callable[[], object], repeat: int, warmup: int = 1) -> tuple[float, float]:
    """(best, median) wall time of `fn()` in seconds over `repeat` runs after `warmup` runs."""
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times), statistics.median(times)


def interleaved_medians(fns: dict[str, Callable[[], object]], repeat: int,
                        warmup: int = 1) -> dict[str, float]:
    """Median wall time in seconds of each function, the functions run in turn `repeat` times
    so that load on the shared machine hits all of them alike."""
    for _ in range(warmup):
        for fn in fns.values():
            fn()
    times: dict[str, list[float]] = {name: [] for name in fns}
    for _ in range(repeat):
        for name, fn in fns.items():
            t0 = time.perf_counter()
            fn()
            times[name].append(time.perf_counter() - t0)
    return {name: statistics.median(ts) for name, ts in times.items()}


def process_medians(commands: dict[str, Sequence[str]], repeat: int,
                    env: dict[str, str] | None = None) -> dict[str, float]:
    """Median wall time in seconds of each command, run `repeat` times interleaved.

    A command that fails raises, so a benchmark never reports the time of an error.
    """
    times: dict[str, list[float]] = {name: [] for name in commands}
    for cmd in commands.values():  # warm the page cache once
        subprocess.run(cmd, check=True, capture_output=True, env=env)
    for _ in range(repeat):
        for name, cmd in commands.items():
            t0 = time.perf_counter()
            subprocess.run(cmd, check=True, capture_output=True, env=env)
            times[name].append(time.perf_counter() - t0)
    return {name: statistics.median(ts) for name, ts in times.items()}


def ms(seconds: float) -> str:
    return f"{seconds * 1e3:.2f} ms"
