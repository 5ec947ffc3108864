"""GL evaluation reusing its cbuffers across calls, the conformance case's poison byte, and
double inputs: each checked by what the real driver computes or holds.

`hlslc.run.gl.bind_uniforms` skips packing and writing a pooled cbuffer whose values are,
bit for bit, what the buffer already holds; these tests change values between calls in every
way a cache could miss (a new value, an array changed in place, -0.0 for 0.0, another
evaluator's cbuffer at the same binding) and read the change back from the shader.  The
expected words are worked out by hand from the IEEE encodings.
"""

from __future__ import annotations

import numpy as np
import pytest

from hlslc.compiler import Options, compile_source

pytestmark = pytest.mark.gl


def mod(src: str):
    return compile_source(src, "t.hlsl", Options()).module


BITS = """
cbuffer cb : register(b0) { float a; float4 v; float b; };
uint4 F(float x) { return uint4(asuint(a), asuint(v.y), asuint(b), asuint(x)); }
"""


def test_cached_cbuffers_follow_every_change_of_value():
    from hlslc.run.gl import load_function

    ev = load_function(mod(BITS), "F")
    x = {"x": np.array([1.0], np.float32)}
    v = np.array([0.0, 2.0, 0.0, 0.0], np.float32)
    vals = {"a": 0.0, "v": v, "b": 1.0}
    assert ev(x, vals)["return"].tolist() == [[0, 0x40000000, 0x3F800000, 0x3F800000]]
    buf = ev.pool.buffers[("cbuffer", 0)]
    assert ev(x, vals)["return"].tolist() == [[0, 0x40000000, 0x3F800000, 0x3F800000]]
    assert ev.pool.buffers[("cbuffer", 0)] is buf  # reused, not re-created
    vals["a"] = -0.0  # equal as a float, other bits
    assert ev(x, vals)["return"][0, 0] == 0x80000000
    v[1] = 0.5  # the same array, changed in place
    assert ev(x, vals)["return"][0, 1] == 0x3F000000
    vals["b"] = np.float32(np.nan)
    assert ev(x, vals)["return"][0, 2] == 0x7FC00000
    assert ev(x, {"v": v})["return"][0, 0] == 0  # a member left out is zero


def test_two_evaluators_sharing_a_binding_see_their_own_values():
    from hlslc.run.gl import load_function

    other = """
    cbuffer cb : register(b0) { float3 pad; float c; };
    float G(float x) { return c + x; }
    """
    f = load_function(mod(BITS), "F")
    g = load_function(mod(other), "G")
    x = {"x": np.array([1.0], np.float32)}
    for k in range(3):
        assert f(x, {"a": 2.0, "v": [0, 0, 0, 0], "b": 0.0})["return"][0, 0] == 0x40000000
        assert g(x, {"c": float(k)})["return"].tolist() == [1.0 + k]


def test_poison_fills_padding_in_the_bound_buffer():
    from hlslc.run.gl import load_function

    # `float a` then `float4 v`: v starts the next register, so bytes 4..15 are padding.
    ev = load_function(mod(BITS), "F", poison=0x5A)
    out = ev({"x": np.array([1.0], np.float32)}, {"a": 1.0, "v": [1, 2, 3, 5], "b": 4.0})
    assert out["return"][0, 0] == 0x3F800000
    held = ev.pool.buffers[("cbuffer", 0)].read(size=32)
    assert held[4:16] == bytes([0x5A]) * 12
    with pytest.raises(ValueError, match="poison must be a byte"):
        load_function(mod(BITS), "F", poison=256)


CASE = """\
// description = "reads a member after padding"
// function = "F"
// executors = ["gl"]
// poison = 0x3C
// [inputs.x]
// values = [1.0]
// [uniforms]
// a = 1.0
// v = [1.0, 2.0, 3.0, 5.0]
// b = 4.0
// [expect.values]
// return = [[1065353216, 1073741824, 1082130432, 1065353216]]
cbuffer cb : register(b0) { float a; float4 v; float b; };
uint4 F(float x) { return uint4(asuint(a), asuint(v.y), asuint(b), asuint(x)); }
"""


def test_conformance_gl_executor_uses_the_case_poison(tmp_path):
    from hlslc.conform.case import load_case
    from hlslc.conform.executors import prepare
    from hlslc.conform.runner import run_case

    p = tmp_path / "conformance" / "cases" / "t" / "poison.hlsl"
    p.parent.mkdir(parents=True)
    p.write_text(CASE)
    case = load_case(str(p))
    assert run_case(case, "gl").status == "pass"
    ev = prepare(case, "gl")
    assert ev.poison == 0x3C
    assert ev.pool.buffers[("cbuffer", 0)].read(size=16)[4:16] == bytes([0x3C]) * 12


def test_double_inputs_from_float32_are_widened_exactly():
    from hlslc.run.gl import load_function

    ev = load_function(mod("double F(double x, float y) { return x * 2.0 + y; }"), "F")
    x = np.array([0.1, 1.5, -3.0e-39, 7.0], np.float32)  # 0.1f is not 0.1
    y = np.zeros(4, np.float32)
    got = ev({"x": x, "y": y})["return"]
    assert got.dtype == np.float64
    assert got.tolist() == [float(v) * 2.0 for v in x.astype(np.float64)]
    got64 = ev({"x": x.astype(np.float64), "y": y})["return"]
    assert got64.tolist() == got.tolist()
    got_int = ev({"x": np.array([3, -4, 0, 1]), "y": y})["return"]
    assert got_int.tolist() == [6.0, -8.0, 0.0, 2.0]


# --- pinned (zero-copy) lanes against the copy path -----------------------------------------

MIXED = """
struct S { float3 p; int k; };
double2 G(S s, bool b, double d, out float3 r) {
    r = s.p * 2.0f + (b ? 1.0f : 0.0f);
    return double2(d * 2.0 + s.k, (double)s.k);
}
float2 H(float2x3 m, uint u, float3 v) { return mul(m, v) + (float)u; }
"""
WIDE = """
float F(float a, float b, int c, uint d, float2 e, float f) {
    return a + b * 2.0f + c * 3 + d * 4u + e.x * 5.0f + e.y * 6.0f + f * 7.0f;
}
"""


def _mixed_inputs(n: int, rng) -> dict:
    return {"s.p": rng.integers(-9, 9, (n, 3)).astype(np.float32),
            "s.k": rng.integers(-9, 9, n).astype(np.int32),
            "b": rng.integers(0, 2, n).astype(bool),
            "d": rng.normal(size=n)}  # float64: pinned as it is


def _copy_path(monkeypatch):
    from hlslc.run import gl

    ctx = gl.get_context()
    monkeypatch.setitem(gl._PINNERS, id(ctx), (ctx, None))


@pytest.mark.parametrize("n", [1, 3, 4, 1029])
def test_pinned_lanes_match_the_copy_path_and_the_hand_result(n, monkeypatch):
    from hlslc.run.gl import load_function, pinner

    rng = np.random.default_rng(n)
    g, h = load_function(mod(MIXED), "G"), load_function(mod(MIXED), "H")
    assert g.lanes.leaf_blocks and h.lanes.leaf_blocks
    assert pinner(g.ctx) is not None  # llvmpipe has GL_AMD_pinned_memory
    x = _mixed_inputs(n, rng)
    y = {"m": rng.integers(-4, 4, (n, 2, 3)).astype(np.float32),
         "u": rng.integers(0, 1 << 20, n).astype(np.uint32),
         "v": rng.integers(-9, 9, (n, 3)).astype(np.float32)}
    pinned = g(x)
    assert g._raw_pinned
    pinned_h = h(y)
    np.testing.assert_array_equal(pinned["r"], x["s.p"] * 2 + x["b"][:, None])
    np.testing.assert_array_equal(pinned["return"][:, 0], x["d"] * 2.0 + x["s.k"])
    np.testing.assert_array_equal(pinned["return"][:, 1], x["s.k"].astype(np.float64))
    want_h = np.einsum("nij,nj->ni", y["m"], y["v"]) + y["u"][:, None].astype(np.float32)
    np.testing.assert_array_equal(pinned_h["return"], want_h)
    _copy_path(monkeypatch)
    copied, copied_h = g(x), h(y)
    assert not g._raw_pinned
    for k in pinned:
        np.testing.assert_array_equal(pinned[k], copied[k])
    np.testing.assert_array_equal(pinned_h["return"], copied_h["return"])


def test_inputs_that_cannot_be_pinned_are_copied():
    from hlslc.run.gl import load_function

    ev = load_function(mod("float2 F(float a, float b) { return float2(a, b * 2.0f); }"), "F")
    a = np.arange(40, dtype=np.float32)
    raw = np.zeros(41, np.float32)
    raw[1:] = a
    misaligned = np.frombuffer(raw.tobytes(), np.float32, count=40, offset=4)  # 4 mod 16
    assert misaligned.ctypes.data % 16 != 0 and not misaligned.flags.writeable
    strided = np.repeat(a, 2)[::2]
    out = ev({"a": misaligned, "b": strided})["return"]
    np.testing.assert_array_equal(out, np.stack([a, a * 2], axis=1))
    # The results are the caller's to keep: later calls and edits to inputs leave them alone.
    kept = ev({"a": a, "b": a})["return"]
    a += 100
    ev({"a": a, "b": a})
    np.testing.assert_array_equal(kept, np.stack([a - 100, (a - 100) * 2], axis=1))


def test_many_input_leaves_share_one_block(monkeypatch):
    from hlslc.back.glsl_compute import MAX_LEAF_BLOCKS
    from hlslc.run.gl import load_function

    ev = load_function(mod(WIDE), "F")
    assert len(ev.lanes.in_slots) > MAX_LEAF_BLOCKS and not ev.lanes.leaf_blocks
    rng = np.random.default_rng(1)
    n = 37
    x = {"a": rng.integers(-5, 5, n).astype(np.float32),
         "b": rng.integers(-5, 5, n).astype(np.float32),
         "c": rng.integers(-5, 5, n).astype(np.int32),
         "d": rng.integers(0, 5, n).astype(np.uint32),
         "e": rng.integers(-5, 5, (n, 2)).astype(np.float32),
         "f": rng.integers(-5, 5, n).astype(np.float32)}
    want = (x["a"] + x["b"] * 2 + x["c"] * 3 + x["d"] * 4 + x["e"][:, 0] * 5 + x["e"][:, 1] * 6
            + x["f"] * 7)
    np.testing.assert_array_equal(ev(x)["return"], want)
    _copy_path(monkeypatch)
    np.testing.assert_array_equal(ev(x)["return"], want)
