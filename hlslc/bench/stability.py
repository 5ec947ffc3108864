"""`hlslc bench stable`: what --stable costs on the reference PS.

Stage: benchmarks.  `run(quick) -> str`: Default.hlsl's PS (3 directional lights) with and
without `--stable` on NumPy float32 and float64 and on GL, all variants interleaved in one run,
medians; the section goes to docs/performance.md ("The cost of --stable").  The hard cases'
outcome table is `hlslc bench hazards` (`hlslc.conform.stability`).  Nothing here is timed in a
unit test.
"""

from __future__ import annotations

import statistics
import time

from hlslc.bench import header

# --- the cost of --stable -----------------------------------------------------------------------

def _paired(plain, guarded, repeat: int) -> dict[str, float]:
    """Medians of each and of the per-round ratio guarded/plain, the two run back to back in
    alternating order each round: load drifting on the shared machine hits both alike, and
    the paired ratio cancels it where separate medians would not.  Each call is timed twice:
    wall clock, and the process's CPU time (`time.process_time`, every thread of the process:
    NumPy's and llvmpipe's) -- on a machine shared with other jobs the wall clock also counts
    the time the process waited for a core, which the CPU time does not."""
    for fn in (plain, guarded, plain, guarded):  # warm-up
        fn()
    t = {"p": [], "g": []}
    c = {"p": [], "g": []}
    ratios, cpu_ratios = [], []
    for r in range(repeat):
        pair, cpu = {}, {}
        for name, fn in (("p", plain), ("g", guarded))[::1 if r % 2 == 0 else -1]:
            c0, t0 = time.process_time(), time.perf_counter()
            fn()
            pair[name] = time.perf_counter() - t0
            cpu[name] = time.process_time() - c0
        for k in "pg":
            t[k].append(pair[k])
            c[k].append(cpu[k])
        ratios.append(pair["g"] / pair["p"])
        if cpu["p"] > 0:
            cpu_ratios.append(cpu["g"] / cpu["p"])
    return {"plain": statistics.median(t["p"]), "stable": statistics.median(t["g"]),
            "ratio": statistics.median(ratios), "best": min(t["g"]) / min(t["p"]),
            "cpu_plain": statistics.median(c["p"]), "cpu_stable": statistics.median(c["g"]),
            "cpu_ratio": statistics.median(cpu_ratios) if cpu_ratios else float("nan")}


def run(quick: bool = False) -> str:
    from hlslc.bench.numpy_bench import compile_ps, lanes, scene
    from hlslc.run import np as run_np

    n = 1 << (16 if quick else 18)
    repeat = 7 if quick else 41
    module = compile_ps((3, 0, 0))
    values = scene(3, 0, 0)
    x = lanes(n)
    pairs = {}
    for dtype in ("float32", "float64"):
        evs = [run_np.load_function(module, "PS", dtype=dtype, stable=st) for st in (False, True)]
        pairs[f"NumPy {dtype}"] = [lambda ev=ev: ev(x, values) for ev in evs]
    gl_note = ""
    try:
        from hlslc.run import gl as run_gl

        evs = [run_gl.load_function(module, "PS", stable=st) for st in (False, True)]
        pairs["GL (float32)"] = [lambda ev=ev: ev(x, values) for ev in evs]
    except Exception as exc:  # noqa: BLE001 -- no GL context here: the NumPy rows still count
        gl_note = f"GL not measured: {exc}"
    rows = []
    for target, (plain, guarded) in pairs.items():
        m = _paired(plain, guarded, repeat)
        rows.append(f"| {target} | {m['plain'] * 1e3:.1f} ms | {m['stable'] * 1e3:.1f} ms | "
                    f"**{m['ratio']:.2f}x** | {m['best']:.2f}x | {m['cpu_plain'] * 1e3:.1f} ms "
                    f"| {m['cpu_stable'] * 1e3:.1f} ms | **{m['cpu_ratio']:.2f}x** |")
    return "\n".join([
        header("The cost of --stable"), "",
        f"Default.hlsl PS, 3 directional lights, {n} lanes of the numpy benchmark's scene "
        "(no lane takes a fallback branch); per executor, plain and --stable run back to back "
        f"in alternating order, {repeat} rounds after 2 warm-up rounds (GL includes upload and "
        "readback).  *ratio* is the median of the per-round wall-clock ratios, *best* the "
        "ratio of the fastest calls, *CPU ratio* the median of the per-round ratios of the "
        "process's CPU time (all its threads), which does not count time spent waiting for a "
        "core on a shared machine.  Target: at most 1.10x.", "",
        "| executor | plain (median) | --stable (median) | ratio | best | plain CPU | "
        "--stable CPU | CPU ratio |",
        "|---|---|---|---|---|---|---|---|", *rows, "", gl_note, ""])
