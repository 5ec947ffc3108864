"""passes.uniform_args: array/struct parameters always bound to one uniform read it in place."""

from __future__ import annotations

import numpy as np
import pytest

from hlslc.back.glsl import emit_glsl
from hlslc.compiler import Options, compile_source
from hlslc.passes.uniform_args import specialize_uniform_args
from hlslc.run.gl import load_function

SRC = """
struct L { float3 c; float k; };
cbuffer cb { L gL[8]; float4 gW[4]; };
float Sum(float4 w[4], int n) { float s = 0; for (int i = 0; i < n; ++i) s += w[i].y; return s; }
float Mut(float4 w[4]) { w[0].y = 10; return w[0].y + w[1].y; }
float3 Shade(L lights[8], int n) {
    float3 r = 0;
    for (int i = 0; i < n; ++i) r += lights[i].c;
    return r;
}
float4 Top(int n) {
    float a = Sum(gW, n);
    float b = Mut(gW);
    float3 c = Shade(gL, n);
    return float4(a, b, c.x, c.y);
}
"""


def module():
    return compile_source(SRC, "t.hlsl", Options()).module


def test_read_only_parameters_are_specialized():
    m = specialize_uniform_args(module())
    sigs = {f.sig.name: [p.var.name for p in f.sig.params] for f in m.functions}
    assert sigs["Sum"] == ["n"] and sigs["Shade"] == ["n"]
    assert sigs["Mut"] == ["w"]  # written: an HLSL `in` parameter is a local copy
    src = emit_glsl(module()).source
    assert "float Sum(int n)" in src and "vec3 Shade(int n)" in src
    assert "L[8]" not in src and "lights" not in src
    assert "vec3 gL_c(int i)" in src  # only the field the loop reads


@pytest.mark.gl
def test_specialized_program_computes_the_same():
    ev = load_function(module(), "Top")
    w = np.arange(16, dtype=np.float32).reshape(4, 4)
    lights = [{"c": np.array([i, 2 * i, 0], np.float32), "k": 0.0} for i in range(8)]
    out = ev({"n": np.array([0, 2, 4], np.int32)}, {"gW": w, "gL": lights})["return"]
    np.testing.assert_array_equal(out[:, 0], [0, 1 + 5, 1 + 5 + 9 + 13])
    np.testing.assert_array_equal(out[:, 1], [15, 15, 15])
    np.testing.assert_array_equal(out[:, 2], [0, 1, 6])
    np.testing.assert_array_equal(out[:, 3], [0, 2, 12])
