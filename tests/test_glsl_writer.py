"""The GLSL writer on small HLSL programs: names, control flow, conversions, stage interface.

Each program is validated by glslangValidator (an independent GLSL front end) and, where it
computes something, run on GL through `load_function` against values worked out by hand.
"""

from __future__ import annotations

import subprocess

import numpy as np
import pytest

from hlslc.back.glsl import emit_glsl
from hlslc.compiler import Options, compile_source
from hlslc.run.gl import load_function


def mod(src: str, entry=None, profile=None):
    return compile_source(src, "t.hlsl", Options(entry=entry, profile=profile)).module


def validate(source: str, stage: str, tmp_path) -> None:
    f = tmp_path / f"s.{stage}"
    f.write_text(source)
    r = subprocess.run(["glslangValidator", "-S", stage, str(f)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + source


RESERVED = """
struct S { float sample; float3 input; };
float filter(float smooth, float output) { return smooth * output; }
float4 main(float4 p : SV_Position) : SV_Target {
    S s = { 1.0f, float3(1, 2, 3) };
    float mix = filter(s.sample, s.input.y);
    return float4(mix, 0, 0, 1);
}
"""


def test_reserved_names_get_a_stable_suffix(tmp_path):
    sh = emit_glsl(mod(RESERVED, "main", "ps_5_0"))
    validate(sh.source, "frag", tmp_path)
    assert sh.renames == {"sample": "sample_", "input": "input_", "filter": "filter_",
                          "output": "output_", "main": "main_", "smooth": "smooth_",
                          "mix": "mix_"}
    assert "float filter_(float smooth_, float output_)" in sh.source
    assert emit_glsl(mod(RESERVED, "main", "ps_5_0")).source == sh.source  # deterministic


LOOPS = """
int Loops(int n, out int evens, out int w) {
    int total = 0;
    evens = 0;
    for (int i = 0; i < n; ++i) {
        if (i % 2 == 1) continue;
        evens += 1;
        total += i;
    }
    w = 0;
    int k = 0;
    do { k++; if (k == 2) continue; w += k; } while (k < n);
    return total;
}
"""


@pytest.mark.gl
def test_loops_with_continue_run_their_step():
    m = mod(LOOPS)
    ev = load_function(m, "Loops")
    n = np.array([0, 1, 5, 10], dtype=np.int32)
    out = ev({"n": n})
    np.testing.assert_array_equal(out["return"], [0, 0, 6, 20])
    np.testing.assert_array_equal(out["evens"], [0, 1, 3, 5])
    # do/while: k runs 1..max(n,1), skipping k == 2
    np.testing.assert_array_equal(out["w"], [1, 1, 13, 53])


ARITH = """
int3 IntOps(int3 a, int3 b, out int3 r, out uint s) {
    r = a % b;
    s = (uint)a.x >> 33;
    return a / b;
}
float4 Sel(float4 x, int4 i) {
    float4 y = x > 0 ? x : -x * 2;
    bool4 c = i != 0;
    int4 j = c ? i : int4(7, 7, 7, 7);
    return y + (float4)j + (all(c) ? 100.0f : 0.0f);
}
"""


@pytest.mark.gl
def test_integer_ops_and_vector_select():
    m = mod(ARITH)
    ev = load_function(m, "IntOps")
    a = np.array([[-7, 7, -8]], dtype=np.int32)
    b = np.array([[2, -2, 3]], dtype=np.int32)
    out = ev({"a": a, "b": b})
    np.testing.assert_array_equal(out["return"], [[-3, -3, -2]])
    np.testing.assert_array_equal(out["r"], [[-1, 1, -2]])
    assert out["s"][0] == np.uint32(-7 & 0xFFFFFFFF) >> 1  # shift count masked to 33 & 31
    ev = load_function(m, "Sel")
    x = np.array([[1, -1, 2, -3]], dtype=np.float32)
    i = np.array([[0, 1, 0, 2]], dtype=np.int32)
    np.testing.assert_array_equal(ev({"x": x, "i": i})["return"], [[8, 3, 9, 8]])


STAGES = """
cbuffer cb : register(b3) { float4x4 gM; float gScale; };
cbuffer cbNoReg { float gBias; };
struct VIn { float3 p : POSITION; float2 uv : TEXCOORD; uint id : SV_VertexID; };
struct VOut { float4 pos : SV_Position; float2 uv : TEXCOORD0; nointerpolation int k : BLEND; };
VOut VS(VIn v) {
    VOut o = (VOut)0;
    o.pos = mul(float4(v.p, 1), gM);
    o.uv = v.uv * gScale + gBias;
    o.k = (int)v.id;
    return o;
}
float4 PS(VOut i) : SV_Target1 {
    if (i.uv.x < 0) discard;
    if (i.k > 3) return 1;
    return float4(i.uv, i.pos.z, 0);
}
[numthreads(8, 4, 1)]
void CS(uint3 id : SV_DispatchThreadID) { }
"""


@pytest.mark.gl
def test_stage_interface_and_bindings(tmp_path, gl_context):
    vs = emit_glsl(mod(STAGES, "VS", "vs_5_0"), remap_depth=True)
    ps = emit_glsl(mod(STAGES, "PS", "ps_5_0"), varyings=vs.varying_locations())
    validate(vs.source, "vert", tmp_path)
    validate(ps.source, "frag", tmp_path)
    assert vs.cbuffer_bindings == {"cb": 3, "cbNoReg": 0}
    assert [(s, loc) for s, loc, _, _ in vs.inputs] == [("POSITION0", 0), ("TEXCOORD0", 1),
                                                        ("SV_VERTEXID", None)]
    assert vs.varying_locations() == {"BLEND0": 0, "TEXCOORD0": 1}
    assert "flat out int v_BLEND0" in vs.source and "flat in int v_BLEND0" in ps.source
    assert "layout(location = 1) out vec4 out_Target1;" in ps.source
    assert "discard;" in ps.source
    gl_context.program(vertex_shader=vs.source, fragment_shader=ps.source).release()
    cs = emit_glsl(mod(STAGES, "CS", "cs_5_0"))
    validate(cs.source, "comp", tmp_path)
    assert "layout(local_size_x = 8, local_size_y = 4, local_size_z = 1) in;" in cs.source
    assert "uvec3(gl_GlobalInvocationID)" in cs.source or "gl_GlobalInvocationID" in cs.source


STRUCTS = """
struct Inner { float2 a; int b; };
struct Outer { Inner i[2]; float3x2 m; };
static const float kW[3] = { 0.25f, 0.5f, 0.25f };
Outer Build(float x, inout float acc) {
    Outer o = (Outer)0;
    o.i[1].a = float2(x, kW[1]);
    o.i[0].b = 3;
    o.m._m21 = x;
    o.m[0] = float2(1, 2);
    float3 v = 0;
    v.zx = float2(5, 6);
    acc += v.x + v.z;
    return o;
}
"""


@pytest.mark.gl
def test_structs_swizzle_writes_and_static_arrays():
    ev = load_function(mod(STRUCTS), "Build")
    out = ev({"x": np.array([2.0], np.float32), "acc": np.array([1.0], np.float32)})
    np.testing.assert_array_equal(out["return.i[1].a"], [[2.0, 0.5]])
    np.testing.assert_array_equal(out["return.i[0].b"], [3])
    np.testing.assert_array_equal(out["return.m"], [[[1, 2], [0, 0], [0, 2]]])
    np.testing.assert_array_equal(out["acc"], [12.0])


def test_float_literals_are_exact():
    from hlslc.back.glsl import _float_text

    assert _float_text(0.1, single=True) == "0.1"
    assert float(_float_text(3.4028234663852886e38, single=True)) == np.float32(3.4028235e38)
    assert _float_text(1e-8, single=True) == "1.0e-08"


@pytest.mark.gl
def test_evaluator_errors_follow_the_contract():
    ev = load_function(mod(STRUCTS), "Build")
    with pytest.raises(ValueError, match="missing input 'acc'"):
        ev({"x": np.zeros(2, np.float32)})
    with pytest.raises(ValueError, match="unknown input 'y'"):
        ev({"x": np.zeros(2), "acc": np.zeros(2), "y": np.zeros(2)})
    with pytest.raises(ValueError, match="float32 only"):
        load_function(mod(STRUCTS), "Build", dtype="float64")
