"""Loops run with the iteration as an array axis (`numpy_uniform.batch_plan`) compute what the
plain loop computes.

Each program is compiled twice, with `hlslc.back.numpy.BATCH_LOOPS` on and off, and both are
compared with tests/scalar_interp.py (an independent per-lane IR interpreter, float64) on
random lanes.  Batched and plain must agree bit for bit: they do the same operations per
element, and a reduction adds its per-iteration parts in the loop's order.  Loops whose
iterations are not independent (break, continue, return, an `if` in the body, a reduction
read elsewhere, a counter written by the body, do/while, a per-lane index) must fall back to
the plain loop; the emitted text shows which way each went.
"""

from __future__ import annotations

import numpy as np
import pytest

import hlslc.back.numpy as numpy_backend
from hlslc.back.numpy import emit_numpy
from hlslc.compiler import Options, compile_source
from hlslc.run.np import load_function
from tests.scalar_interp import Interpreter

HEAD = """
struct Lt { float3 c; float k; float3 d; int kind; };
cbuffer cb { Lt gL[6]; float4 gW[4]; int gN; };
float Shade(Lt l, float3 n, float x) {
    float t = dot(l.d, n) * l.k;
    if (t < 0) return 0;
    if (x > t) t = t * 0.5;
    return sqrt(max(t, 0.0)) + l.kind;
}
"""

BATCHED = {
    # Calls with divergent returns, a counter in arithmetic and in an index expression, both
    # spellings of a reduction.
    "calls_and_reductions": """
float4 f(float3 n, float x) {
    float3 acc = 0;
    float s = 0;
    for (int i = 1; i < 5; ++i) {
        float w = Shade(gL[i], n, x) * (i + 0.5);
        acc += gL[i].c * w;
        s = gW[i - 1].x * w + s;
    }
    return float4(acc, s);
}""",
    # A trip count from a cbuffer (zero iterations for gN = 0), run by the lanes that did not
    # return first (a mask, passed to the batched callee), then by a uniform branch.
    "uniform_count_under_mask": """
float4 f(float3 n, float x) {
    float3 acc = n;
    if (x < -2) return float4(x, 0, 0, 0);
    if (gN > 1) {
        for (int i = 0; i < gN; i++) {
            acc = acc + gL[i].c * Shade(gL[i], n, x);
        }
    }
    return float4(acc, x);
}""",
}

PLAIN = {
    "break": """
float4 f(float3 n, float x) {
    float3 acc = 0;
    for (int i = 0; i < 6; ++i) { if (gL[i].k > 1.5) break; acc += gL[i].c * x; }
    return float4(acc, 0);
}""",
    "continue": """
float4 f(float3 n, float x) {
    float3 acc = 0;
    for (int i = 0; i < 6; ++i) { if (i == 2) continue; acc += gL[i].c * x; }
    return float4(acc, 0);
}""",
    "return": """
float4 f(float3 n, float x) {
    float3 acc = 0;
    for (int i = 0; i < 6; ++i) { acc += gL[i].c; if (x < i - 3) return float4(acc, 1); }
    return float4(acc, 0);
}""",
    "reduction_read_elsewhere": """
float4 f(float3 n, float x) {
    float3 acc = 0;
    for (int i = 0; i < 4; ++i) { float3 t = acc * 0.5; acc += gL[i].c + t; }
    return float4(acc, 0);
}""",
    "outer_write": """
float4 f(float3 n, float x) {
    float3 acc = 0;
    float last = 0;
    for (int i = 0; i < 4; ++i) { acc += gL[i].c * x; last = gL[i].k; }
    return float4(acc, last);
}""",
    "counter_written_by_body": """
float4 f(float3 n, float x) {
    float3 acc = 0;
    for (int i = 0; i < 6; ++i) { acc += gL[i].c; i += 1; }
    return float4(acc, 0);
}""",
    "do_while": """
float4 f(float3 n, float x) {
    float3 acc = 0;
    int i = 0;
    do { acc += gL[i].c * x; i++; } while (i < 3);
    return float4(acc, 0);
}""",
    "per_lane_index": """
float4 f(float3 n, float x) {
    float3 acc = 0;
    for (int i = 0; i < 3; ++i) { acc += gW[(int)(abs(x) * 3) % 4].xyz * gL[i].k; }
    return float4(acc, 0);
}""",
}


def _uniforms(n_count: int) -> dict:
    rng = np.random.default_rng(11)
    # float32-representable values (uniforms are uploaded as float32), so float64 lanes and
    # the interpreter see the same numbers.
    def q(a):
        return [float(v) for v in np.round(np.asarray(a) * 64) / 64]

    lights = [{"c": q(rng.uniform(0, 1, 3)), "k": q(rng.uniform(0.5, 2, 1))[0],
               "d": q(rng.normal(size=3)), "kind": int(k % 3)} for k in range(6)]
    return {"gL": lights, "gW": [q(rng.uniform(-1, 1, 4)) for _ in range(4)], "gN": n_count}


def _run(src: str, batched: bool, uniforms: dict, monkeypatch, dtype="float64"):
    monkeypatch.setattr(numpy_backend, "BATCH_LOOPS", batched)
    module = compile_source(HEAD + src, "<codegen>", Options()).module
    text = emit_numpy(module)
    rng = np.random.default_rng(3)
    n = rng.normal(size=(257, 3))
    x = rng.uniform(-3, 3, 257)
    x[:3] = [0.0, 1.0, -1.0]
    ev = load_function(module, "f", dtype=dtype, chunk=64)  # several chunks
    return module, text, n, x, ev({"n": n, "x": x}, uniforms)["return"]


def _interpreted(module, uniforms, n, x):
    interp = Interpreter(module, uniforms)
    sig = module.function("f").sig
    return np.array([interp.call(sig, [list(map(float, n[k])), float(x[k])])[0]
                     for k in range(len(x))])


@pytest.mark.parametrize("count", [2, 3, 6])
@pytest.mark.parametrize("name", sorted(BATCHED))
def test_batched_loop_matches_plain_loop_and_interpreter(name, count, monkeypatch):
    u = _uniforms(count)
    module, text, n, x, got = _run(BATCHED[name], True, u, monkeypatch)
    assert "rt.iter_stack(" in text
    _, plain_text, _, _, want = _run(BATCHED[name], False, u, monkeypatch)
    assert "rt.iter_stack(" not in plain_text
    np.testing.assert_array_equal(got, want)
    np.testing.assert_allclose(got, _interpreted(module, u, n, x), rtol=1e-13, atol=1e-15)


@pytest.mark.parametrize("name", sorted(BATCHED))
def test_arrays_over_the_cache_budget_run_the_body_per_iteration(name, monkeypatch):
    """`rt.batch_ok` refuses (a budget of 0 bytes): the emitted fallback runs the plain body
    once per enumerated iteration, with the plain loop's results and final counters."""
    from hlslc.run import np_rt

    monkeypatch.setattr(np_rt, "BATCH_BYTES", 0)
    u = _uniforms(4)
    module, text, n, x, got = _run(BATCHED[name], True, u, monkeypatch)
    assert "rt.batch_ok(" in text
    *_, want = _run(BATCHED[name], False, u, monkeypatch)
    np.testing.assert_array_equal(got, want)
    np.testing.assert_allclose(got, _interpreted(module, u, n, x), rtol=1e-13, atol=1e-15)


def test_counter_after_the_loop(monkeypatch):
    """The counters end at the value that failed the condition, batched or not."""
    src = """
float4 f(float3 n, float x) {
    float3 acc = 0;
    int i = 0;
    for (i = 1; i < gN; i += 2) { acc += gL[i].c * x; }
    return float4(acc, i);
}"""
    u = _uniforms(6)
    from hlslc.run import np_rt

    for budget in (np_rt.BATCH_BYTES, 0):
        monkeypatch.setattr(np_rt, "BATCH_BYTES", budget)
        module, text, n, x, got = _run(src, True, u, monkeypatch)
        assert "rt.iter_stack(" in text
        assert np.all(got[:, 3] == 7)  # i = 1, 3, 5, then 7 fails i < 6
        np.testing.assert_allclose(got, _interpreted(module, u, n, x), rtol=1e-13, atol=1e-15)


def test_zero_iterations(monkeypatch):
    src = BATCHED["calls_and_reductions"].replace("i = 1; i < 5", "i = 0; i < gN")
    u = _uniforms(0)
    module, text, n, x, got = _run(src, True, u, monkeypatch)
    assert "rt.iter_stack(" in text
    np.testing.assert_array_equal(got, np.zeros((len(x), 4)))


@pytest.mark.parametrize("name", sorted(BATCHED))
def test_batched_loop_float32_equals_plain_loop(name, monkeypatch):
    u = _uniforms(5)
    *_, got = _run(BATCHED[name], True, u, monkeypatch, dtype="float32")
    *_, want = _run(BATCHED[name], False, u, monkeypatch, dtype="float32")
    np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("name", sorted(PLAIN))
def test_dependent_iterations_keep_the_plain_loop(name, monkeypatch):
    u = _uniforms(4)
    module, text, n, x, got = _run(PLAIN[name], True, u, monkeypatch)
    assert "rt.iter_stack(" not in text
    np.testing.assert_allclose(got, _interpreted(module, u, n, x), rtol=1e-13, atol=1e-15)


def test_reference_lights_loops_are_batched_and_exact():
    """Default.hlsl's three lights loops run as arrays and give the plain loops' bits."""
    from hlslc.bench.numpy_bench import compile_ps, lanes, scene

    counts = (2, 3, 2)
    inputs = lanes(3000)
    u = scene(*counts)
    saved = numpy_backend.BATCH_LOOPS
    try:
        numpy_backend.BATCH_LOOPS = True
        text = emit_numpy(compile_ps(counts))
        assert text.count("rt.iter_stack(") == 3
        got = load_function(compile_ps(counts), "PS", chunk=1000)(inputs, u)["return"]
        numpy_backend.BATCH_LOOPS = False
        want = load_function(compile_ps(counts), "PS", chunk=1000)(inputs, u)["return"]
    finally:
        numpy_backend.BATCH_LOOPS = saved
    np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("counts", [(3, 0, 0), (1, 4, 4), (3, 7, 6)])
@pytest.mark.parametrize("dtype", ["float32", "float64"])
def test_hand_baselines_compute_the_reference_lighting(counts, dtype):
    """The benchmark's hand-written PS versions against `reference.oracles.ps` (float64, by
    hand): the same bounds as the backend's own (tests/test_numpy_reference.py: float64 within
    1e-12 of max(|ref|, 1e-3), float32 within 3e-5, the measured max with margin).  The
    lights-as-an-axis version sums the lights in another order: float64 within 1e-12 still."""
    from hlslc.bench.numpy_bench import HAND, lanes, scene
    from hlslc.reference import oracles

    inputs = lanes(5000)
    u = scene(*counts)
    ref = oracles.ps(inputs["pin.PosW"], inputs["pin.NormalW"], u, u, *counts)
    bound = 1e-12 if dtype == "float64" else 3e-5
    for name, fn in HAND.items():
        got = fn(inputs["pin.PosW"], inputs["pin.NormalW"], u, counts, dtype, chunk=1024)
        assert got.dtype == np.dtype(dtype), name
        rel = np.abs(got.astype(np.float64) - ref) / np.maximum(np.abs(ref), 1e-3)
        assert rel.max() < bound, (name, rel.max())


@pytest.mark.parametrize("y", [0.3, 1.5, 16.0, 204.8, 256.0, 1000.0])
def test_pow32_clamp_is_the_exact_flush_threshold(y):
    """float32 d3d pow with a lane-invariant exponent clamps the base at `lo`: the least
    float32 whose np.power reaches 2^-126 (at least 2^-126 itself), so the lanes zeroed below
    it are exactly those D3D flushes, and every lane at or above it is np.power's own value."""
    from hlslc.run.np_rt import Runtime

    rt = Runtime("float32", "d3d")
    yy = np.array([y], np.float32)
    lo, _hi = rt._pow_bounds(yy)
    flt_min = np.float32(2.0 ** -126)
    assert np.power(lo, yy)[0] >= flt_min
    below = np.nextafter(lo, np.float32(0))
    assert below < flt_min or np.power(below, yy)[0] < flt_min
    x = np.concatenate([lo * np.float32(1) + np.arange(-40, 40, dtype=np.float32) *
                        np.spacing(lo), np.float32([0, 1e-30, 0.5, 1.0])]).astype(np.float32)
    x = np.maximum(x, 0)
    with np.errstate(all="ignore"):
        got = rt.pow(x, yy)
        # D3D flushes a subnormal base too (then 0^y = 0), and a subnormal result.
        plain = np.power(np.where(x < flt_min, np.float32(0), x), yy)
    want = np.where(plain < flt_min, np.float32(0), plain)
    np.testing.assert_array_equal(got, want)
