"""Compute shaders with groupshared memory, barriers and atomics, run on the GL driver.

Each shader is written here; hlslc compiles it to GLSL, glslangValidator (an independent
front end) checks the GLSL, and the test dispatches it through moderngl on real buffers at
the bindings hlslc reports (`GlslShader.resources`).  Expected values are computed from the
inputs with NumPy directly (sums, bincounts, bit reductions), never from our own output.
Atomics are checked for what is deterministic: final values, and the multiset of the
original values handed back.
"""

from __future__ import annotations

import numpy as np
import pytest

from hlslc.back.glsl import emit_glsl
from hlslc.back.numpy import emit_numpy
from hlslc.bench.corpus import glsl_validates
from hlslc.compiler import CompileError, Options, compile_source
from hlslc.run import gl

pytestmark = pytest.mark.gl


def compile_cs(src: str, need_tool, entry: str = "CS"):
    need_tool("glslangValidator")
    shader = emit_glsl(compile_source(src, "cs.hlsl", Options(entry=entry,
                                                             profile="cs_5_0")).module)
    assert glsl_validates(shader.source, "cs") == "", shader.source
    return shader


def dispatch(ctx, shader, groups, buffers: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Run `shader` over `groups` with each named buffer bound where hlslc put it; the
    buffers' contents afterwards, as arrays of the same dtype and shape."""
    bindings = {r.name: r.binding for r in shader.resources if r.unit == "storage"}
    assert set(bindings) == set(buffers), (bindings, list(buffers))
    prog = ctx.compute_shader(shader.source)
    gl_bufs = {}
    for name, arr in buffers.items():
        gl_bufs[name] = ctx.buffer(np.ascontiguousarray(arr).tobytes())
        gl_bufs[name].bind_to_storage_buffer(bindings[name])
    prog.run(*groups)
    ctx.finish()
    out = {name: np.frombuffer(b.read(), buffers[name].dtype).reshape(buffers[name].shape)
           for name, b in gl_bufs.items()}
    for b in gl_bufs.values():
        b.release()
    prog.release()
    return out


REDUCTION = """
StructuredBuffer<uint> gIn : register(t0);
RWStructuredBuffer<uint> gSums : register(u0);
#define N 64
groupshared uint sdata[N];

[numthreads(N, 1, 1)]
void CS(uint3 gid : SV_GroupID, uint gi : SV_GroupIndex, uint3 did : SV_DispatchThreadID)
{
    sdata[gi] = gIn[did.x];
    GroupMemoryBarrierWithGroupSync();
    [loop] for (uint s = N / 2; s > 0; s >>= 1)
    {
        if (gi < s)
            sdata[gi] += sdata[gi + s];
        GroupMemoryBarrierWithGroupSync();
    }
    if (gi == 0)
        gSums[gid.x] = sdata[0];
}
"""


def test_tree_reduction_in_groupshared_memory(gl_context, need_tool):
    shader = compile_cs(REDUCTION, need_tool)
    assert "shared uint sdata[64];" in shader.source
    assert "memoryBarrierShared();\n    barrier();" in shader.source
    data = np.random.default_rng(7).integers(0, 1 << 20, 64 * 8).astype(np.uint32)
    out = dispatch(gl_context, shader, (8, 1, 1),
                   {"gIn": data, "gSums": np.zeros(8, np.uint32)})
    np.testing.assert_array_equal(out["gSums"], data.reshape(8, 64).sum(axis=1))


HISTOGRAM = """
StructuredBuffer<uint> gValues : register(t0);
RWStructuredBuffer<uint> gBins : register(u0);
groupshared uint local[16];

[numthreads(8, 8, 1)]
void CS(uint3 tid : SV_GroupThreadID, uint3 did : SV_DispatchThreadID, uint gi : SV_GroupIndex,
        uint3 gid : SV_GroupID)
{
    if (gi < 16)
        local[gi] = 0;
    GroupMemoryBarrierWithGroupSync();
    uint index = (gid.x * 8 + tid.y) * 8 + tid.x;  // == did.x for a (N, 1, 1) dispatch
    InterlockedAdd(local[gValues[index] & 15], 1);
    GroupMemoryBarrierWithGroupSync();
    if (gi < 16)
        InterlockedAdd(gBins[gi], local[gi]);
}
"""


def test_histogram_with_interlocked_add(gl_context, need_tool):
    shader = compile_cs(HISTOGRAM, need_tool)
    values = np.random.default_rng(11).integers(0, 1 << 16, 64 * 5).astype(np.uint32)
    out = dispatch(gl_context, shader, (5, 1, 1),
                   {"gValues": values, "gBins": np.zeros(16, np.uint32)})
    np.testing.assert_array_equal(out["gBins"], np.bincount(values & 15, minlength=16))


BUFFER_ATOMICS = """
StructuredBuffer<uint> gIn : register(t0);
RWStructuredBuffer<uint> gAcc : register(u0);   // max, min, or, and, xor, count, lock
RWStructuredBuffer<uint> gOrig : register(u1);  // per thread: add's and lock's originals

[numthreads(32, 1, 1)]
void CS(uint3 did : SV_DispatchThreadID)
{
    uint i = did.x;
    uint v = gIn[i];
    InterlockedMax(gAcc[0], v);
    InterlockedMin(gAcc[1], v);
    InterlockedOr(gAcc[2], 1u << (i % 32));
    InterlockedAnd(gAcc[3], ~(1u << (v % 32)));
    InterlockedXor(gAcc[4], v);
    uint before;
    InterlockedAdd(gAcc[5], 1, before);
    gOrig[2 * i] = before;
    int won;  // an int original: converted from the uint the atomic returns
    InterlockedCompareExchange(gAcc[6], 0, i + 1, won);
    gOrig[2 * i + 1] = (uint)won;
    InterlockedCompareStore(gAcc[7], 5, 9);
    uint was;
    InterlockedExchange(gAcc[8], v, was);
}
"""


def test_buffer_atomics_and_their_original_values(gl_context, need_tool):
    shader = compile_cs(BUFFER_ATOMICS, need_tool)
    n = 64
    v = np.random.default_rng(3).integers(1, 1 << 31, n).astype(np.uint32)
    acc = np.array([0, 0xFFFFFFFF, 0, 0xFFFFFFFF, 0, 0, 0, 5, 0], np.uint32)
    out = dispatch(gl_context, shader, (n // 32, 1, 1),
                   {"gIn": v, "gAcc": acc, "gOrig": np.zeros(2 * n, np.uint32)})
    a, orig = out["gAcc"], out["gOrig"]
    assert a[0] == v.max() and a[1] == v.min()
    assert a[2] == 0xFFFFFFFF  # every bit i % 32 for i < 64
    cleared = np.bitwise_or.reduce(np.uint32(1) << (v % 32))
    assert a[3] == np.uint32(0xFFFFFFFF) & ~cleared
    assert a[4] == np.bitwise_xor.reduce(v)
    assert a[5] == n and sorted(orig[0::2].tolist()) == list(range(n))  # each count once
    winners = orig[1::2] == 0
    assert winners.sum() == 1 and a[6] == np.flatnonzero(winners)[0] + 1
    assert a[7] == 9  # compared equal to 5 once: stored
    assert a[8] in v


SIGNED_SHARED = """
StructuredBuffer<int> gIn : register(t0);
RWStructuredBuffer<int> gOut : register(u0);
groupshared int lo;
groupshared int hi;
groupshared int total;

[numthreads(64, 1, 1)]
void CS(uint gi : SV_GroupIndex)
{
    if (gi == 0) { lo = 0x7fffffff; hi = -0x7fffffff - 1; total = 0; }
    GroupMemoryBarrierWithGroupSync();
    int v = gIn[gi];
    InterlockedMin(lo, v);
    InterlockedMax(hi, v);
    InterlockedAdd(total, v);
    GroupMemoryBarrierWithGroupSync();
    if (gi == 0) { gOut[0] = lo; gOut[1] = hi; gOut[2] = total; }
}
"""


def test_signed_atomics_on_groupshared_ints(gl_context, need_tool):
    shader = compile_cs(SIGNED_SHARED, need_tool)
    v = np.random.default_rng(5).integers(-1000, 1000, 64).astype(np.int32)
    out = dispatch(gl_context, shader, (1, 1, 1), {"gIn": v, "gOut": np.zeros(3, np.int32)})
    assert out["gOut"].tolist() == [v.min(), v.max(), v.sum()]


def test_every_barrier_form(need_tool):
    src = ("RWStructuredBuffer<uint> gOut : register(u0);\ngroupshared uint s;\n"
           "[numthreads(4, 1, 1)] void CS(uint gi : SV_GroupIndex) {\n"
           "s = gi; GroupMemoryBarrier(); DeviceMemoryBarrier(); AllMemoryBarrier();\n"
           "DeviceMemoryBarrierWithGroupSync(); AllMemoryBarrierWithGroupSync();\n"
           "gOut[gi] = s; }\n")
    text = compile_cs(src, need_tool).source
    body = text[text.index("void CS("):text.index("void main()")]
    lines = [ln.strip() for ln in body.splitlines()[2:-2]]
    assert lines[1:] == [
        "memoryBarrierShared();",
        "memoryBarrierBuffer();", "memoryBarrierImage();",
        "memoryBarrier();", "memoryBarrierShared();",
        "memoryBarrierBuffer();", "memoryBarrierImage();", "barrier();",
        "memoryBarrier();", "memoryBarrierShared();", "barrier();",
        "gOut_store(int(gi), s);"]


# --- errors ------------------------------------------------------------------------------------

def error(src: str, entry: str = "CS", profile: str = "cs_5_0") -> str:
    with pytest.raises(CompileError) as exc:
        compile_source(src, "cs.hlsl", Options(entry=entry, profile=profile))
    return exc.value.diagnostics[0].render().split("\n", 1)[0]


def test_numpy_backend_refuses_thread_groups():
    m = compile_source(REDUCTION, "cs.hlsl").module
    with pytest.raises(CompileError) as exc:
        emit_numpy(m)
    assert exc.value.diagnostics[0].render().split("\n", 1)[0] == (
        "cs.hlsl:10:5: error: groupshared variable 'sdata': thread groups, barriers and "
        "atomics are not supported by the numpy backend (which runs lanes, not thread "
        "groups); compile the compute entry point to GLSL to run them")


def test_gl_lane_evaluation_refuses_thread_groups():
    src = ("groupshared uint s[64];\nuint Plain(uint x) { return x + 1; }\n"
           "uint F(uint x) { s[x % 64] = x; GroupMemoryBarrierWithGroupSync(); "
           "return s[(x + 1) % 64]; }\n")
    m = compile_source(src, "cs.hlsl").module
    x = {"x": np.arange(4, dtype=np.uint32)}
    assert gl.load_function(m, "Plain")(x)["return"].tolist() == [1, 2, 3, 4]
    with pytest.raises(CompileError) as exc:
        gl.load_function(m, "F")(x)
    assert "not supported by GL per-lane evaluation" in str(exc.value)


def test_groupshared_outside_a_compute_shader():
    src = ("groupshared float s[4];\n"
           "float4 PS(float4 p : SV_Position) : SV_Target { s[0] = p.x; return s[0]; }\n"
           "[numthreads(4, 1, 1)] void CS(uint i : SV_GroupIndex) { s[i] = i; }\n")
    assert error(src, "PS", "ps_5_0") == (
        "cs.hlsl:2:49: error: groupshared variable 's' used outside a compute shader: thread "
        "groups exist only in compute shaders (cs_*)")
    compile_source(src, "cs.hlsl", Options(entry="CS", profile="cs_5_0"))  # fine as CS


def test_group_barrier_outside_a_compute_shader():
    src = ("float4 PS(float4 p : SV_Position) : SV_Target { "
           "GroupMemoryBarrierWithGroupSync(); return p; }\n")
    assert error(src, "PS", "ps_5_0").endswith(
        "error: a group barrier used outside a compute shader: thread groups exist only in "
        "compute shaders (cs_*)")


@pytest.mark.parametrize("body,message", [
    ("uint x = 0; InterlockedAdd(x, 1);",
     "'InterlockedAdd': the destination must be groupshared memory or an element of a RW "
     "buffer"),
    ("InterlockedAdd(gF[0], 1);",
     "'InterlockedAdd': the destination must be an int or uint scalar, not 'float'"),
    ("InterlockedAdd(gRO[0], 1);", "cannot assign to 'gRO': it is a read-only resource"),
    ("InterlockedCompareExchange(gU[0], 1, 2);",
     "'InterlockedCompareExchange' takes 4 arguments, given 3"),
    ("uint r = InterlockedAdd(gU[0], 1);",
     "'InterlockedAdd' returns void; its result cannot be used"),
    ("GroupMemoryBarrier(1);", "'GroupMemoryBarrier' takes no arguments"),
])
def test_atomic_misuse(body, message):
    src = ("RWStructuredBuffer<uint> gU : register(u0);\n"
           "RWStructuredBuffer<float> gF : register(u1);\n"
           "StructuredBuffer<uint> gRO : register(t0);\n"
           f"[numthreads(1, 1, 1)] void CS() {{ {body} }}\n")
    assert message in error(src)


def test_groupshared_initializer_is_an_error():
    src = "groupshared uint s = 3;\n[numthreads(1, 1, 1)] void CS() { s = 1; }\n"
    assert error(src) == ("cs.hlsl:1:18: error: groupshared variable 's' cannot have an "
                          "initializer (thread groups start with it undefined)")


def test_signed_min_on_a_buffer_word_is_a_clear_error(need_tool):
    src = ("RWStructuredBuffer<int> gI : register(u0);\n"
           "[numthreads(1, 1, 1)] void CS() { InterlockedMin(gI[0], -1); }\n")
    m = compile_source(src, "cs.hlsl", Options(entry="CS", profile="cs_5_0")).module
    with pytest.raises(CompileError) as exc:
        emit_glsl(m)
    assert "InterlockedMin on an int element of a RW buffer" in str(exc.value)
