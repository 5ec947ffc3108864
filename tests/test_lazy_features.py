"""Feature modules load only when a shader uses their feature (issue 10: start-up).

The front end's, passes' and GLSL writer's feature modules (resources, compute, the resource
passes, the GLSL resource and compute writers; also front.loop_scope, though every `for` with
a declaration in its init uses that one) are imported at their
call sites, inside the function, the first time a shader needs them.  These tests pin the
two halves of that contract: a shader without the features does not import them (a fresh
interpreter running the real command), and the name prefilters that keep `front.calls` from
importing a module for every call cover every name those modules take.
"""

from __future__ import annotations

import ast
import subprocess
import sys

import pytest

from hlslc.front import calls, compute, resources

# Imported for a shader that uses the feature, and only then.
_FEATURE_MODULES = (
    "hlslc.front.resources", "hlslc.front.compute", "hlslc.back.glsl_resources",
    "hlslc.back.glsl_sync", "hlslc.passes.resource_args",
)

_PLAIN = """\
cbuffer C : register(b0) { float4 tint; float3 dir; };
struct VOut { float4 pos : SV_Position; float2 uv : TEXCOORD0; };
float shade(float3 n)
{
    float s = 0;
    for (int i = 0; i < 2; ++i)
        s += saturate(dot(n, dir));
    return s;
}
float4 PS(VOut v) : SV_Target { return tint * shade(normalize(float3(v.uv, 1))); }
"""

_TEXTURED = """\
Texture2D gTex : register(t0);
SamplerState gSam : register(s0);
float4 PS(float2 uv : TEXCOORD0) : SV_Target
{
    clip(uv.x - 0.5);
    return gTex.Sample(gSam, uv);
}
"""

_COMPUTE = """\
RWStructuredBuffer<uint> gOut : register(u0);
groupshared uint gTotal;
[numthreads(8, 1, 1)]
void CS(uint3 id : SV_DispatchThreadID)
{
    for (uint k = 0; k < 2; ++k) { }
    InterlockedAdd(gTotal, k);
    GroupMemoryBarrierWithGroupSync();
    gOut[id.x] = gTotal;
}
"""

_PROBE = r"""
import sys
from hlslc.cli import main
rc = main(sys.argv[2:])
print(repr((rc, sorted(m for m in sys.argv[1].split(",") if m in sys.modules))))
"""


def _loaded(source: str, entry: str, profile: str, tmp_path) -> list[str]:
    path = tmp_path / "s.hlsl"
    path.write_text(source, encoding="utf-8")
    args = ["compile", str(path), "-E", entry, "-T", profile, "--target", "glsl",
            "-o", str(tmp_path / "out.glsl")]
    out = subprocess.run([sys.executable, "-c", _PROBE, ",".join(_FEATURE_MODULES), *args],
                         capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert out.returncode == 0, out.stderr
    rc, loaded = ast.literal_eval(out.stdout.strip().splitlines()[-1])
    assert rc == 0, out.stderr
    return loaded


def test_a_shader_without_the_features_imports_none_of_their_modules(tmp_path):
    assert _loaded(_PLAIN, "PS", "ps_5_0", tmp_path) == []


def test_a_textured_shader_imports_the_resource_modules(tmp_path):
    assert _loaded(_TEXTURED, "PS", "ps_5_0", tmp_path) == [
        "hlslc.back.glsl_resources", "hlslc.front.resources", "hlslc.passes.resource_args"]
    assert "texture(gTex_gSam" in (tmp_path / "out.glsl").read_text(encoding="utf-8")


def test_a_compute_shader_imports_the_compute_modules(tmp_path):
    assert _loaded(_COMPUTE, "CS", "cs_5_0", tmp_path) == sorted(_FEATURE_MODULES)
    text = (tmp_path / "out.glsl").read_text(encoding="utf-8")
    assert "atomicAdd" in text and "barrier()" in text


@pytest.mark.parametrize("name", sorted(compute.CALLS))
def test_the_compute_prefilter_covers_every_compute_call(name):
    assert calls.may_be_compute_call(name)


@pytest.mark.parametrize("name", sorted(resources.FREE_FUNCTIONS))
def test_the_free_function_prefilter_covers_every_free_function(name):
    assert calls.may_be_free_function(name)


def test_the_prefilters_pass_few_other_names():
    assert not calls.may_be_compute_call("saturate")
    assert not calls.may_be_free_function("Sample")
