"""Textures, samplers and buffers in the front end, the IR and `passes.resource_args` (no GL).

Every method lowers to its RESOURCE_METHODS intrinsic with the operand order and types of the
contract (docs/glsl.md, "Textures"); GetDimensions becomes assignments; `clip` an `if` with
`discard`; resource parameters are monomorphized per distinct tuple of globals; the errors a
user meets (wrong arguments, a method that does not exist, Sample in a vertex shader, SampleCmp
with a plain sampler) are pinned as rendered.
"""

from __future__ import annotations

import pytest

from hlslc.compiler import Options, compile_source
from hlslc.diagnostics import CompileError
from hlslc.ir import nodes as ir
from hlslc.ir.printer import dump
from hlslc.ir.types import FLOAT, Buffer, Sampler, Texture, vector
from hlslc.ir.verify import problems
from hlslc.ir.walk import nodes
from hlslc.layout import layout_structured, structured_stride
from hlslc.passes.pipeline import prepare

DECLS = """\
Texture2D gTex : register(t0);
Texture2D gMaps[4] : register(t1, space1);
TextureCube gCube : register(t5);
Texture2DArray<float2> gArr : register(t6);
Texture2DMS<float4, 4> gMS : register(t7);
SamplerState gSam : register(s0);
SamplerComparisonState gCmp : register(s1);
struct Mat { float4 albedo; float3 r0; float rough; };
StructuredBuffer<Mat> gMats : register(t8);
RWStructuredBuffer<Mat> gOut : register(u0);
RWTexture2D<float4> gImg : register(u1);
ByteAddressBuffer gRaw : register(t9);
Buffer<float4> gBuf : register(t10);
"""


def module(body: str, entry: str | None = None, profile: str | None = None) -> ir.Module:
    return compile_source(DECLS + body, "t.hlsl", Options(entry=entry, profile=profile)).module


def intrinsics(m: ir.Module) -> list[ir.Intrinsic]:
    return [n for f in m.functions for n in nodes(f.body) if isinstance(n, ir.Intrinsic)]


def diagnose(src: str, entry: str | None = None, profile: str | None = None) -> str:
    with pytest.raises(CompileError) as exc:
        compile_source(src, "t.hlsl", Options(entry=entry, profile=profile))
    return "\n".join(d.render() for d in exc.value.diagnostics)


def test_declarations_become_resource_globals():
    m = module("float f() { return 0; }")
    by = {r.var.name: r for r in m.resources}
    assert list(by) == ["gTex", "gMaps", "gCube", "gArr", "gMS", "gSam", "gCmp", "gMats",
                        "gOut", "gImg", "gRaw", "gBuf"]
    assert by["gTex"].register == ("t", 0) and by["gMaps"].space == 1
    assert by["gMaps"].var.type.length == 4 and isinstance(by["gMaps"].var.type.element, Texture)
    assert by["gCube"].var.type.shape == "Cube"
    assert by["gArr"].var.type.element == vector(FLOAT.kind, 2) and by["gArr"].var.type.arrayed
    assert by["gMS"].var.type.multisample
    assert isinstance(by["gCmp"].var.type, Sampler) and by["gCmp"].var.type.comparison
    assert isinstance(by["gMats"].var.type, Buffer) and by["gMats"].var.type.kind == "structured"
    assert by["gOut"].var.type.writable and not by["gOut"].var.const
    assert by["gTex"].var.const and by["gTex"].var.kind is ir.VarKind.RESOURCE
    assert "resource Texture2D<float4> gMaps[4] : register(t1, space1);" in dump(m)


@pytest.mark.parametrize("call, name, result, nargs", [
    ("gTex.Sample(gSam, uv)", "Sample", "float4", 3),
    ("gTex.Sample(gSam, uv, int2(1, -1))", "Sample", "float4", 4),
    ("gTex.SampleBias(gSam, uv, 0.5)", "SampleBias", "float4", 4),
    ("gTex.SampleLevel(gSam, uv, 2)", "SampleLevel", "float4", 4),
    ("gTex.SampleGrad(gSam, uv, uv, uv)", "SampleGrad", "float4", 5),
    ("gTex.SampleCmp(gCmp, uv, 0.5).xxxx", "SampleCmp", "float", 4),
    ("gTex.SampleCmpLevelZero(gCmp, uv, 0.5).xxxx", "SampleCmpLevelZero", "float", 4),
    ("gTex.Gather(gSam, uv)", "Gather", "float4", 3),
    ("gTex.Load(int3(1, 2, 0))", "Load", "float4", 2),
    ("gTex[uint2(1, 2)]", "Load", "float4", 2),
    ("gMS.Load(int2(1, 2), 3)", "LoadMS", "float4", 3),
    ("gCube.Sample(gSam, float3(uv, 1))", "Sample", "float4", 3),
    ("gArr.SampleLevel(gSam, float3(uv, 2), 0).xyxy", "SampleLevel", "float2", 4),
    ("gMaps[2].Sample(gSam, uv)", "Sample", "float4", 3),
    ("asfloat(gRaw.Load4(16))", "LoadBytes", "uint4", 2),
    ("gTex.GatherRed(gSam, uv)", "Gather", "float4", 3),
    ("gTex.GatherAlpha(gSam, uv, int2(-8, 7))", "GatherAlpha", "float4", 4),
    ("gTex.GatherCmp(gCmp, uv, 0.5)", "GatherCmp", "float4", 4),
    ("gTex.CalculateLevelOfDetail(gSam, uv).xxxx", "CalculateLevelOfDetail", "float", 3),
])
def test_every_method_lowers_to_its_intrinsic(call, name, result, nargs):
    m = module(f"float4 f(float2 uv) {{ return {call}; }}")
    (e,) = [x for x in intrinsics(m) if x.name == name]
    assert str(e.type) == result and len(e.args) == nargs
    assert isinstance(e.args[0].type, Texture | Buffer)
    assert problems(m) == []


def test_operand_types_are_converted():
    m = module("float4 f(float4 p) { return gTex.SampleLevel(gSam, p, 1) + gTex[uint2(p.xy)]; }")
    sample, load = intrinsics(m)
    assert str(sample.args[2].type) == "float2" and str(sample.args[3].type) == "float"
    assert str(load.args[1].type) == "int3"  # texel xy and mip 0


def test_element_access_and_writes_are_index_nodes():
    m = module("void f(uint i, float4 v) { gOut[i].rough = gMats[i].rough; gImg[uint2(i, i)] = v; "
               "gOut[i] = gMats[i + 1]; }")
    assigns = [s for f in m.functions for s in nodes(f.body) if isinstance(s, ir.Assign)]
    assert len(assigns) == 3
    assert isinstance(assigns[0].target, ir.Member)
    assert assigns[0].target.base.base.var.name == "gOut"
    assert isinstance(assigns[1].target, ir.Index) and str(assigns[1].target.index.type) == "uint2"
    assert problems(m) == []


def test_get_dimensions_assigns_its_out_arguments():
    m = module("float f() { uint w, h, n; float fw, fh; gTex.GetDimensions(0, w, h, n);\n"
               "gImg.GetDimensions(fw, fh); uint c, s; gMats.GetDimensions(c, s);\n"
               "return w + h + n + fw + fh + c + s; }")
    text = dump(m)
    assert "w = TextureSize(gTex, 0u).x;" in text and "n = TextureLevels(gTex);" in text
    assert "fw = convert<float>(TextureSize(gImg).x);" in text
    assert "c = BufferLength(gMats);" in text and "s = 32u;" in text


def test_structured_layout_is_tightly_packed():
    from hlslc.ir.types import Struct
    from hlslc.layout import _layout  # noqa: F401  (the cbuffer table is a separate rule)

    m = module("float f() { return 0; }")
    mat = next(s for s in m.structs if s.name == "Mat")
    lay = layout_structured(mat)
    assert [f.offset for f in lay.fields] == [0, 16, 28] and lay.size == 32
    pair = Struct("P", (mat.fields[1], mat.fields[1]))  # float3, float3: 24 (std430 says 32)
    assert structured_stride(pair) == 24


def test_clip_is_an_if_with_discard():
    m = module("float4 PS(float4 c : COLOR) : SV_Target { clip(c.a - 0.5); clip(c.rgb); "
               "return c; }", "PS", "ps_5_0")
    text = dump(m)
    assert "if ((c.w - 0.5) < 0.0) {\n    discard;" in text
    assert "if (any(c.xyz < splat<float3>(0.0))) {" in text


def test_resource_parameters_are_monomorphized():
    src = """
float4 Tex(Texture2D t, SamplerState s, float2 uv) { return t.Sample(s, uv); }
float4 Twice(Texture2D t, float2 uv) { return Tex(t, gSam, uv) + Tex(t, gSam, uv * 2); }
float4 PS(float2 uv : TEXCOORD, nointerpolation uint i : INDEX) : SV_Target
{
    return Twice(gTex, uv) + Tex(gMaps[1], gSam, uv) + Tex(gMaps[i], gSam, uv);
}
"""
    out = prepare(module(src, "PS", "ps_5_0"), "glsl", verify=True)
    names = [f.sig.name for f in out.functions]
    # Clones take their function's place, in the order they were first needed.
    assert names == ["Tex_gMaps1_gSam", "Tex_gMaps_gSam", "Tex_gTex_gSam", "Twice_gTex", "PS"]
    dyn = out.functions[1].sig
    assert [str(p.var.type) for p in dyn.params] == ["float2", "uint"]
    for f in out.functions:
        assert not any("Texture" in str(p.var.type) for p in f.sig.params)


def test_struct_with_resources_and_locals_are_clear_errors():
    assert diagnose("struct M { float4 c; Texture2D t; };\nfloat f(M m) { return 0; }") == (
        "t.hlsl:2:9: error: a struct with texture, sampler or buffer members is not "
        "supported; declare the objects as globals\n"
        "float f(M m) { return 0; }\n"
        "        ^")
    assert "local variables of type 'Texture2D' are not supported" in diagnose(
        "Texture2D g;\nvoid f() { Texture2D t = g; }")


def test_sample_in_a_vertex_shader_is_an_error():
    src = DECLS + ("float4 Helper(float2 uv) { return gTex.Sample(gSam, uv); }\n"
                   "float4 VS(float2 uv : TEXCOORD) : SV_Position { return Helper(uv); }\n"
                   "float4 PS(float2 uv : TEXCOORD) : SV_Target { return Helper(uv); }\n")
    compile_source(src, "t.hlsl", Options(entry="PS", profile="ps_5_0"))
    assert diagnose(src, "VS", "vs_5_0") == (
        "t.hlsl:14:40: error: 'Sample' computes its level of detail from screen-space "
        "derivatives, which only pixel shaders have; in a vertex shader use SampleLevel\n"
        "float4 Helper(float2 uv) { return gTex.Sample(gSam, uv); }\n"
        "                                       ^~~~~~")
    assert "'ddx' takes screen-space derivatives" in diagnose(
        "float4 VS(float4 p : POSITION) : SV_Position { return ddx(p); }", "VS", "vs_5_0")
    assert "'clip' discards the pixel" in diagnose(
        "float4 VS(float4 p : POSITION) : SV_Position { clip(p.x); return p; }", "VS",
        "vs_5_0")


def test_method_errors_are_rendered():
    body = ("float4 f(float2 uv) {\n"
            "    float a = gTex.SampleCmp(gSam, uv, 0.5);\n"
            "    float4 b = gTex.Fetch(uv);\n"
            "    float4 c = gTex.Sample(uv);\n"
            "    float4 d = gTex.Sample(gCmp, uv);\n"
            "    return gTex.Sample(gSam, gSam);\n}\n")
    assert diagnose(DECLS + body) == (
        "t.hlsl:15:30: error: 'SampleCmp' needs a SamplerComparisonState, not a SamplerState\n"
        "    float a = gTex.SampleCmp(gSam, uv, 0.5);\n"
        "                             ^~~~\n"
        "t.hlsl:16:21: error: no member function 'Fetch' in 'Texture2D<float4>'\n"
        "    float4 b = gTex.Fetch(uv);\n"
        "                    ^~~~~\n"
        "t.hlsl:17:21: error: no overload of 'Sample' on 'Texture2D<float4>' takes 1 argument\n"
        "    float4 c = gTex.Sample(uv);\n"
        "                    ^~~~~~\n"
        "t.hlsl:18:28: error: 'Sample' takes a SamplerState, not a SamplerComparisonState (use "
        "SampleCmp to compare)\n"
        "    float4 d = gTex.Sample(gCmp, uv);\n"
        "                           ^~~~\n"
        "t.hlsl:19:30: error: cannot convert from 'SamplerState' to 'float2'\n"
        "    return gTex.Sample(gSam, gSam);\n"
        "                             ^~~~")


def test_more_misuses():
    def first(body):
        return diagnose(DECLS + body).splitlines()[0].split("error: ", 1)[1]

    assert first("float4 f(float2 uv) { return gCube.Sample(gSam, float3(uv, 1), int2(1, 1)); }") \
        == "'TextureCube<float4>' takes no texel offset (D3D allows none for cube maps)"
    assert first("float4 f(float2 uv, int2 o) { return gTex.Sample(gSam, uv, o); }") == \
        "a texel offset must be a constant expression"
    assert first("float4 f(float2 uv) { return gMS.Sample(gSam, uv); }") == \
        "'Sample' cannot read a multisample texture ('Texture2DMS<float4>'); use Load"
    assert first("float4 f() { return gCube.Load(int3(0, 0, 0)); }") == \
        "'TextureCube<float4>' has no Load (D3D reads cube maps only by direction)"
    assert first("float4 f(float2 uv) { return gTex.Sample(gSam, uv, int2(8, 0)); }") == \
        "texel offset components must be in [-8, 7] (D3D), not [8, 0]"
    assert first("Texture3D g3;\nfloat4 f(float3 uv) { return g3.Gather(gSam, uv); }") == \
        "'Gather' is not available on 'Texture3D<float4>' (D3D gathers from 2D and cube textures)"
    assert first("void f() { gMats[0].rough = 1; }") == \
        "cannot assign to 'gMats': it is a read-only resource"
    assert first("void f() { uint w; gTex.GetDimensions(w); }") == \
        "'GetDimensions' on 'Texture2D<float4>' takes 2 or 4 arguments, not 1"
    assert first("float f() { return gTex + 1; }") == \
        "invalid operands to binary '+' ('Texture2D<float4>' and 'int')"


def test_sampler_state_blocks_parse_and_are_ignored_with_a_warning():
    src = ("Texture2D gTex;\n"
           "SamplerState gSam : register(s0) { Filter = MIN_MAG_MIP_LINEAR; AddressU = Wrap; };\n"
           "float4 PS(float2 uv : TEXCOORD) : SV_Target { return gTex.Sample(gSam, uv); }\n")
    c = compile_source(src, "t.hlsl", Options(entry="PS", profile="ps_5_0"))
    assert [d.render() for d in c.diagnostics.items] == [
        "t.hlsl:2:14: warning: the state block of 'gSam' (Filter, AddressU) is ignored: hlslc "
        "takes sampler state from the application (the GL runtime's sampler descriptor)\n"
        "SamplerState gSam : register(s0) { Filter = MIN_MAG_MIP_LINEAR; AddressU = Wrap; };\n"
        "             ^~~~"]
    assert c.module.resources[1].register == ("s", 0)


def test_register_spaces_and_bad_registers():
    m = module("float f() { return 0; }")
    assert [(r.var.name, r.space) for r in m.resources if r.space] == [("gMaps", 1)]
    assert diagnose("Texture2D t : register(x3);").splitlines()[0] == (
        "t.hlsl:1:11: error: invalid register 'x3' for a texture, sampler or buffer (expected "
        "tN, sN or uN)")


def test_byte_address_stores_are_word_assignments():
    src = ("RWByteAddressBuffer gRaw : register(u0);\nRWBuffer<float> gT : register(u1);\n"
           "void f(uint i) { gRaw.Store2(i * 8, uint2(1, 2)); gT[i] = 1.5; }")
    m = compile_source(src, "t.hlsl", Options()).module
    text = dump(m)
    assert "var uint _addr = i * 8u;" in text
    assert "gRaw[_addr] = _value.x;" in text and "gRaw[_addr + 4u] = _value.y;" in text
    assert "gT[i] = 1.5;" in text
    assert m.resources[1].var.type.writable and m.resources[1].var.type.kind == "typed"
    assert problems(m) == []
