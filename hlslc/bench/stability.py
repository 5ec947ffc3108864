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
    the paired ratio cancels it where separate medians would not."""
    for fn in (plain, guarded, plain, guarded):  # warm-up
        fn()
    tp, tg, ratios = [], [], []
    for r in range(repeat):
        pair = {}
        for name, fn in (("p", plain), ("g", guarded))[::1 if r % 2 == 0 else -1]:
            t0 = time.perf_counter()
            fn()
            pair[name] = time.perf_counter() - t0
        tp.append(pair["p"])
        tg.append(pair["g"])
        ratios.append(pair["g"] / pair["p"])
    return {"plain": statistics.median(tp), "stable": statistics.median(tg),
            "ratio": statistics.median(ratios), "best": min(tg) / min(tp)}


def run(quick: bool = False) -> str:
    from hlslc.bench.numpy_bench import compile_ps, lanes, scene
    from hlslc.run import np as run_np

    n = 1 << (16 if quick else 18)
    repeat = 7 if quick else 25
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
                    f"**{m['ratio']:.2f}x** | {m['best']:.2f}x |")
    return "\n".join([
        header("The cost of --stable"), "",
        f"Default.hlsl PS, 3 directional lights, {n} lanes of the numpy benchmark's scene "
        "(no lane takes a fallback branch); per executor, plain and --stable run back to back "
        f"in alternating order, {repeat} rounds after 2 warm-up rounds (GL includes upload and "
        "readback).  *ratio* is the median of the per-round ratios, *best* the ratio of the "
        "fastest calls.  Target: at most 1.10x.", "",
        "| executor | plain (median) | --stable (median) | ratio | best |",
        "|---|---|---|---|---|", *rows, "", gl_note, ""])
