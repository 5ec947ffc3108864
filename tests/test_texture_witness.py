"""The glslang witness with textures: SPIRV-Cross's combined samplers get bindings of their
own and are bound to the case's textures and sampler states (hlslc.conform.witness).

The texture conformance cases run on the witness through the case collection
(conformance/conftest.py); here: the name splitting on hand-written declarations, the refusal
of buffers, and that the witness really reads what is bound (another sampler state changes the
result; the result matches the NumPy reference within the case's own tolerance).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hlslc.compiler import compile_source
from hlslc.conform.witness import WitnessRejected, combined_samplers

DECLS = """
Texture2D gTex : register(t0);
Texture2D gTexs : register(t1);
SamplerState s0 : register(s0);
SamplerComparisonState sLe : register(s1);
float4 F(float2 uv) { return gTex.SampleLevel(s0, uv, 0) + gTexs.SampleLevel(s0, uv, 0); }
"""


def test_combined_names_split_on_the_modules_names():
    m = compile_source(DECLS, "t.hlsl").module
    glsl = ("uniform sampler2D SPIRV_Cross_CombinedgTexss0;\n"  # gTexs + s0, not gTex + ss0
            "uniform sampler2DShadow SPIRV_Cross_CombinedgTexsLe;\n"
            "uniform sampler2D SPIRV_Cross_CombinedgTexSPIRV_Cross_DummySampler;\n"
            "void main() {}\n")
    out, combos = combined_samplers(glsl, m)
    assert combos == [(0, "gTexs", "s0", 1, False), (1, "gTex", "sLe", 1, True),
                      (2, "gTex", None, 1, False)]
    assert "layout(binding = 1) uniform sampler2DShadow SPIRV_Cross_CombinedgTexsLe;" in out
    with pytest.raises(WitnessRejected, match="cannot tell the texture and sampler"):
        combined_samplers("uniform sampler2D SPIRV_Cross_CombinedgNope;\n", m)


def test_buffers_are_refused_by_name():
    m = compile_source("StructuredBuffer<float4> gB : register(t0);\n"
                       "float4 F(int i) { return gB[i]; }\n", "t.hlsl").module
    with pytest.raises(WitnessRejected, match=r"not 'gB' \(StructuredBuffer<float4>\)"):
        combined_samplers("", m)


@pytest.mark.gl
def test_witness_reads_the_bound_texture_and_sampler(gl_context, need_tool):
    need_tool("glslangValidator")
    need_tool("spirv-cross")
    from hlslc.conform.case import load_case
    from hlslc.conform.executors import prepare

    case = load_case(str(Path(__file__).parent.parent / "conformance" / "cases" / "textures"
                         / "gather_load.hlsl"))
    rng = np.random.default_rng(0)
    n = 64
    inputs = {"uv": rng.uniform(-2, 3, (n, 2)).astype(np.float32),
              "xy": rng.integers(0, 8, (n, 2)).astype(np.int32),
              "mip": rng.integers(0, 4, n).astype(np.int32)}
    wit, ref = prepare(case, "glslang"), prepare(case, "numpy-float64")
    got, want = wit(inputs), ref(inputs)
    for k in want:  # the case's rule: exact texels, float32 of c/255
        assert np.abs(got[k] - want[k]).max() <= 3e-7, k
    res = dict(wit._resources)
    res["s0"] = res["s4"]  # MIRROR_ONCE's state where WRAP's was
    moved = wit._run(inputs, None, resources=res)
    assert np.abs(moved["g0"] - got["g0"]).max() > 0.1
    assert np.array_equal(moved["g1"], got["g1"])
