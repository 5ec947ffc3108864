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
                        warmup: int = 1,
                        clock: Callable[[], float] = time.perf_counter) -> dict[str, float]:
    """Median time in seconds (wall time, or `clock`: `time.process_time` for this process's
    CPU time) of each function, the functions run in turn `repeat` times so that load on the
    shared machine hits all of them alike."""
    for _ in range(warmup):
        for fn in fns.values():
            fn()
    times: dict[str, list[float]] = {name: [] for name in fns}
    for _ in range(repeat):
        for name, fn in fns.items():
            t0 = clock()
            fn()
            times[name].append(clock() - t0)
    return {name: statistics.median(ts) for name, ts in times.items()}


def process_times(commands: dict[str, Sequence[str] | Sequence[Sequence[str]]], repeat: int,
                  env: dict[str, str] | None = None,
                  cwd: str | None = None) -> dict[str, list[float]]:
    """Wall times in seconds of each command, run `repeat` times interleaved.

    A command is one argv list, or a list of argv lists run one after the other and timed
    together (glslangValidator then spirv-cross: one translation, two processes).  A command
    that fails raises, so a benchmark never reports the time of an error.
    """
    steps = {name: [cmd] if isinstance(cmd[0], str) else list(cmd)
             for name, cmd in commands.items()}
    times: dict[str, list[float]] = {name: [] for name in commands}
    for argvs in steps.values():  # warm the page cache once
        for argv in argvs:
            subprocess.run(argv, check=True, capture_output=True, env=env, cwd=cwd)
    for _ in range(repeat):
        for name, argvs in steps.items():
            t0 = time.perf_counter()
            for argv in argvs:
                subprocess.run(argv, check=True, capture_output=True, env=env, cwd=cwd)
            times[name].append(time.perf_counter() - t0)
    return times


def process_medians(commands: dict[str, Sequence[str] | Sequence[Sequence[str]]], repeat: int,
                    env: dict[str, str] | None = None,
                    cwd: str | None = None) -> dict[str, float]:
    """Median wall time in seconds of each command (see `process_times`)."""
    return {name: statistics.median(ts)
            for name, ts in process_times(commands, repeat, env, cwd).items()}


def ms(seconds: float) -> str:
    return f"{seconds * 1e3:.2f} ms"
