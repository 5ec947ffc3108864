"""Textures, samplers and buffers through the GLSL writer, glslangValidator and Mesa.

Every resource kind and method becomes GLSL that glslangValidator (an independent front end)
accepts, in a pixel and a vertex shader; combined samplers are built per (texture, sampler)
pair used, shadow samplers for SampleCmp, with bindings in the reflection; structured buffers
are std430 word arrays read at the D3D structured offsets; a textured pixel shader links with
its vertex shader on the real GL driver.
"""

from __future__ import annotations

import subprocess

import pytest

from hlslc.back.glsl import emit_for_cli, emit_glsl
from hlslc.compiler import Options, compile_source
from hlslc.diagnostics import CompileError

PS_ALL = """\
Texture1D<float> t1 : register(t0);
Texture1DArray t1a : register(t1);
Texture2D gTex : register(t2);
Texture2DArray t2a : register(t3);
Texture3D<float4> t3 : register(t4);
TextureCube gCube : register(t5);
TextureCubeArray tca : register(t6);
Texture2DMS<float4, 4> tms : register(t7);
Texture2D<uint4> tu : register(t8);
Texture2D gMaps[3] : register(t9);
Buffer<float4> gBuf : register(t12);
ByteAddressBuffer gRaw : register(t13);
struct P { float3 pos; float w; float2 uv; int id; row_major float3x3 m; };
StructuredBuffer<P> gIn : register(t14);
RWStructuredBuffer<P> gOutBuf : register(u1);
RWTexture2D<float4> gImg : register(u0);
RWTexture2D<float> gImg1 : register(u2);
SamplerState s : register(s0);
SamplerComparisonState sc : register(s1);
cbuffer cb : register(b0) { uint gIndex; };

float4 Tex(Texture2D t, SamplerState ss, float2 uv) { return t.Sample(ss, uv); }

float4 PS(float4 pos : SV_Position, float3 uv : TEXCOORD) : SV_Target
{
    float4 c = t1.Sample(s, uv.x);
    c += t1a.SampleBias(s, uv.xy, 0.5);
    c += gTex.Sample(s, uv.xy, int2(1, -1)) + gTex.SampleLevel(s, uv.xy, 2, int2(0, 1));
    c += gTex.SampleBias(s, uv.xy, 1.0, int2(1, 1)) + gTex.Gather(s, uv.xy, int2(1, 0));
    c += t2a.SampleGrad(s, uv, uv.xy, uv.yx, int2(1, 1));
    c += t3.SampleLevel(s, uv, 1.0, int3(0, 1, 0));
    c += gCube.Sample(s, uv) + gCube.SampleLevel(s, uv, 0) + gCube.SampleGrad(s, uv, uv, uv);
    c += tca.SampleLevel(s, float4(uv, 1), 0);
    c += tms.Load(int2(pos.xy), 2);
    c += (float4)tu.Load(int3(1, 2, 0)) + gTex.Load(int3(0, 0, 1), int2(1, 1)) + gTex[uint2(3, 4)];
    c += gMaps[NonUniformResourceIndex(gIndex)].Sample(s, uv.xy) + Tex(gMaps[1], s, uv.xy);
    c += Tex(gTex, s, uv.yx);
    c += gBuf[3] + gBuf.Load(2);
    c.x += asfloat(gRaw.Load(16)) + (float)gRaw.Load4(0).y + (float)gRaw.Load2(8).x;
    c += t2a.Gather(s, uv);
    c.x += t2a.SampleCmp(sc, uv, 0.5) + t2a.SampleCmpLevelZero(sc, uv, 0.5);
    c.y += t1.SampleCmp(sc, uv.x, 0.2) + gTex.SampleCmp(sc, uv.xy, 0.3, int2(1, 1));
    c.y += gTex.SampleCmpLevelZero(sc, uv.xy, 0.3) + gCube.SampleCmp(sc, uv, 0.1);
    c.y += gCube.SampleCmpLevelZero(sc, uv, 0.1);
    c += gTex.GatherGreen(s, uv.xy) + gTex.GatherAlpha(s, uv.xy, int2(-8, 7));
    c += t2a.GatherBlue(s, uv) + (float4)tu.Gather(s, uv.xy);
    c += gTex.GatherCmp(sc, uv.xy, 0.5) + gCube.GatherCmpRed(sc, uv, 0.5);
    c.x += gTex.CalculateLevelOfDetail(s, uv.xy) + t2a.CalculateLevelOfDetailUnclamped(s, uv);
    uint w, h, e, lv, n, st, bl;
    t2a.GetDimensions(0, w, h, e, lv);
    gCube.GetDimensions(w, h);
    t1.GetDimensions(0, w, lv);
    t3.GetDimensions(w, h, e);
    tms.GetDimensions(w, h, n);
    gOutBuf.GetDimensions(n, st);
    gRaw.GetDimensions(bl);
    gBuf.GetDimensions(bl);
    float fw, fh;
    gImg.GetDimensions(fw, fh);
    c.z += w + h + e + lv + n + st + bl + fw + gIn[gIndex].m._m21 + gIn[0].pos.y;
    gImg[uint2(pos.xy)] = c;
    gImg1[uint2(1, 1)] = c.x + gImg1[uint2(0, 0)] + gImg.Load(int2(2, 2)).y;
    gOutBuf[0].pos = c.xyz;
    gOutBuf[1] = gIn[0];
    gOutBuf[2].m[1] = c.xyz;
    gOutBuf[3].uv.y = gOutBuf[0].m._m12;
    gOutBuf[4].pos.zx = c.xy;
    c.w += ddx(c.x) + ddy(c.y) + ddx_fine(c.x) + ddy_coarse(c.y) + fwidth(c.z);
    clip(c.w);
    return c;
}
"""

VS_TEX = """\
Texture2D gHeight : register(t0);
Texture2DArray gLayers : register(t1);
TextureCube gSky : register(t2);
SamplerState gsamLinear : register(s0);
SamplerComparisonState gsamShadow : register(s1);
StructuredBuffer<float4x4> gWorlds : register(t3);
Buffer<float4> gOffsets : register(t4);
ByteAddressBuffer gRaw : register(t5);
float4 VS(float3 p : POSITION, float2 uv : TEXCOORD, uint id : SV_InstanceID) : SV_Position
{
    p += gOffsets[id].xyz + asfloat(gRaw.Load3(16 * id));
    float h = gHeight.SampleLevel(gsamLinear, uv, 0).x + gHeight.Load(int3(0, 0, 0)).y;
    h += gLayers.SampleGrad(gsamLinear, float3(uv, 1), uv, uv).x;
    h += gSky.SampleLevel(gsamLinear, p, 1).x + gHeight.SampleCmpLevelZero(gsamShadow, uv, h);
    uint w, hh;
    gHeight.GetDimensions(w, hh);
    return mul(float4(p.x, p.y + h + w, p.z, 1), gWorlds[id]);
}
"""


def compile_entry(src: str, entry: str, profile: str, **kw):
    return compile_source(src, "t.hlsl", Options(entry=entry, profile=profile, **kw)).module


def validate(source: str, stage: str, tmp_path, validator: str) -> None:
    f = tmp_path / f"shader.{stage}"
    f.write_text(source)
    r = subprocess.run([validator, "-S", stage, str(f)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr + source


def test_every_kind_and_method_validates_in_a_pixel_shader(tmp_path, need_tool):
    validator = need_tool("glslangValidator")
    shader = emit_glsl(compile_entry(PS_ALL, "PS", "ps_5_0"))
    validate(shader.source, "frag", tmp_path, validator)
    for version in (430, 450):  # 4.50 spells the derivative-control functions without #extension
        src = emit_glsl(compile_entry(PS_ALL, "PS", "ps_5_0"), version=version).source
        validate(src, "frag", tmp_path, validator)
        assert ("#extension GL_ARB_derivative_control" in src) == (version == 430)


@pytest.mark.gl
def test_every_kind_links_on_gl(gl_context):
    ps = emit_glsl(compile_entry(PS_ALL, "PS", "ps_5_0")).source
    vs = ("#version 430 core\nlayout(location = 0) out vec3 v_TEXCOORD0;\n"
          "void main() { gl_Position = vec4(0.0); v_TEXCOORD0 = vec3(0.0); }\n")
    gl_context.program(vertex_shader=vs, fragment_shader=ps).release()


def test_vertex_shader_textures_validate(tmp_path, need_tool):
    validator = need_tool("glslangValidator")
    shader = emit_glsl(compile_entry(VS_TEX, "VS", "vs_5_0"))
    validate(shader.source, "vert", tmp_path, validator)
    assert "textureLod(gHeight_gsamLinear, uv, 0.0)" in shader.source
    assert "textureLod(gHeight_gsamShadow, vec3(uv, h), 0.0)" in shader.source


def test_combined_samplers_and_bindings_are_reported():
    shader = emit_glsl(compile_entry(PS_ALL, "PS", "ps_5_0"))
    got = {(b.name, b.sampler): (b.glsl, b.glsl_type, b.unit, b.binding, b.count)
           for b in shader.resources}
    assert got[("gTex", "s")] == ("gTex_s", "sampler2D", "texture", 5, 1)
    assert got[("gTex", "sc")] == ("gTex_sc", "sampler2DShadow", "texture", 6, 1)
    assert got[("gTex", None)] == ("gTex", "sampler2D", "texture", 4, 1)  # Load, operator[]
    assert got[("gMaps", "s")][1:] == ("sampler2D", "texture", 19, 3)
    assert got[("gImg", None)] == ("gImg", "image2D", "image", 0, 1)
    assert got[("gIn", None)][1:3] == ("buffer", "storage")
    assert "layout(binding = 0, rgba32f) uniform image2D gImg;" in shader.source
    assert "layout(binding = 1, r32f) uniform image2D gImg1;" in shader.source
    # Units follow (texture declaration, sampler declaration) and never overlap.
    units = sorted((b.binding, b.binding + b.count) for b in shader.resources
                   if b.unit == "texture")
    assert all(a[1] <= b[0] for a, b in zip(units, units[1:], strict=False))
    text = emit_for_cli(compile_entry(PS_ALL, "PS", "ps_5_0"), None)
    assert ("//   texture 5: Texture2D<float4> gTex (t2) + s (s0) -> sampler2D gTex_s"
            in text)
    assert ("//   storage 1: StructuredBuffer<P> gIn (t14) -> buffer gIn_block "
            "(structured, stride 64)") in text


def test_structured_buffers_read_d3d_offsets():
    src = ("struct L { float3 a; float b; float3 c; };\nStructuredBuffer<L> gL : register(t0);\n"
           "float4 PS(uint i : INDEX) : SV_Target { return float4(gL[i].c, gL[i].b); }")
    glsl = emit_glsl(compile_entry(src, "PS", "ps_5_0")).source
    # stride 28 bytes = 7 words; b at byte 12, c at 16 (std430 would say 16 and 32).
    assert "uintBitsToFloat(gL_words[i * 7 + 3])" in glsl
    assert ("uintBitsToFloat(uvec3(gL_words[i * 7 + 4], gL_words[i * 7 + 5], "
            "gL_words[i * 7 + 6]))") in glsl


def test_derivatives_in_the_gl_eval_wrapper_are_a_clear_error():
    # A `main` writer other than a pixel shader's (the compute wrapper passes its own).
    src = ("Texture2D t; SamplerState s;\n"
           "float f(float x) { return ddx(x) + t.Sample(s, x.xx).x; }")
    m = compile_source(src, "t.hlsl", Options()).module
    with pytest.raises(CompileError) as exc:
        emit_glsl(m, main=lambda w: "")
    assert [d.message for d in exc.value.diagnostics] == [
        "GLSL backend: 'ddx' needs a pixel shader's 2x2 quads (the GL compute eval wrapper "
        "has no derivatives)",
        "GLSL backend: 'Sample' needs a pixel shader's derivatives (the GL compute eval "
        "wrapper has none; use SampleLevel)"]


@pytest.mark.gl
def test_a_textured_pixel_shader_links_on_gl(gl_context, tmp_path, need_tool):
    from hlslc.run.gl import compile_pair

    src = """\
Texture2D gDiffuseMap : register(t0);
Texture2D gNormalMap : register(t1);
SamplerState gsamLinearWrap : register(s0);
SamplerState gsamPointClamp : register(s1);
SamplerComparisonState gsamShadow : register(s2);
Texture2D gShadowMap : register(t2);
cbuffer cbPerObject : register(b0) { float4x4 gWorldViewProj; };
struct VOut { float4 PosH : SV_POSITION; float2 uv : TEXCOORD; };
VOut VS(float3 p : POSITION, float2 uv : TEXCOORD)
{
    VOut o;
    o.PosH = mul(float4(p, 1), gWorldViewProj);
    o.uv = uv;
    return o;
}
float4 Shade(Texture2D t, SamplerState s, float2 uv) { return t.Sample(s, uv); }
float4 PS(VOut pin) : SV_Target
{
    float4 c = Shade(gDiffuseMap, gsamLinearWrap, pin.uv);
    c.rgb *= Shade(gNormalMap, gsamPointClamp, pin.uv).rgb;
    c.rgb *= gShadowMap.SampleCmpLevelZero(gsamShadow, pin.uv, pin.PosH.z);
    clip(c.a - 0.1);
    return c;
}
"""
    vs, ps = compile_pair(compile_entry(src, "VS", "vs_5_0"), compile_entry(src, "PS", "ps_5_0"))
    validate(ps.source, "frag", tmp_path, need_tool("glslangValidator"))
    prog = gl_context.program(vertex_shader=vs.source, fragment_shader=ps.source)
    try:
        for b in ps.resources:  # the sampler uniforms are live, at their layout bindings
            assert prog[b.glsl].value == b.binding
    finally:
        prog.release()
    assert [(b.glsl, b.binding) for b in ps.resources] == [
        ("gDiffuseMap_gsamLinearWrap", 0), ("gNormalMap_gsamPointClamp", 1),
        ("gShadowMap_gsamShadow", 2)]


GL_DRAW = """\
Texture2D gTex : register(t0);
SamplerState gPoint : register(s0);
struct L { float3 a; float b; float3 c; };
StructuredBuffer<L> gL : register(t1);
float4 VS(uint id : SV_VertexID) : SV_Position
{
    float2 p = float2((id << 1) & 2, id & 2);  // a triangle covering the viewport
    return float4(p * 2 - 1, 0, 1);
}
float4 PS(float4 pos : SV_Position) : SV_Target
{
    int2 xy = int2(pos.xy);
    float4 s = gTex.Sample(gPoint, pos.xy / 4.0);
    float4 l = gTex.Load(int3(xy, 0));
    return float4(s.x, l.x, gL[xy.x].c.y, gL[xy.x].b);
}
"""


@pytest.mark.gl
def test_sample_reads_the_texel_load_names_and_structured_offsets_hold(gl_context):
    """D3D: Load(x, y) is the texel at row y of memory, and point-sampling uv = (x + 0.5,
    y + 0.5) / size reads the same texel -- so with the texture uploaded row 0 first, Sample
    and Load agree at every pixel and no coordinate is flipped.  The structured buffer holds
    D3D's tightly packed `{float3 a; float b; float3 c;}` (28 bytes: b at word 3, c.y at word
    5), written here by hand, not by hlslc."""
    import moderngl
    import numpy as np

    from hlslc.run.gl import compile_pair

    vs, ps = compile_pair(compile_entry(GL_DRAW, "VS", "vs_5_0"),
                          compile_entry(GL_DRAW, "PS", "ps_5_0"))
    ctx = gl_context
    texels = np.array([[10.0 * j + i for i in range(4)] for j in range(4)], "f4")  # row j
    tex = ctx.texture((4, 4), 1, texels.tobytes(), dtype="f4")
    sam = ctx.sampler(filter=(moderngl.NEAREST, moderngl.NEAREST))
    words = np.array([[100 * k + w for w in range(7)] for k in range(4)], "f4")
    ssbo = ctx.buffer(words.tobytes())
    prog = ctx.program(vertex_shader=vs.source, fragment_shader=ps.source)
    fbo = ctx.simple_framebuffer((4, 4), components=4, dtype="f4")
    vao = ctx.vertex_array(prog, [])
    try:
        for b in ps.resources:
            if b.unit == "texture":
                tex.use(location=b.binding)
                sam.use(location=b.binding)
            elif b.unit == "storage":
                ssbo.bind_to_storage_buffer(b.binding)
        fbo.use()
        fbo.clear()
        vao.render(moderngl.TRIANGLES, vertices=3)
        out = np.frombuffer(fbo.read(components=4, dtype="f4"), "f4").reshape(4, 4, 4)
    finally:
        for obj in (vao, fbo, prog, ssbo, sam, tex):
            obj.release()
    # fbo.read gives window row y = 0 first, which is gl_FragCoord.y = SV_Position.y here.
    for y in range(4):
        for x in range(4):
            assert list(out[y, x]) == [10 * y + x, 10 * y + x, 100 * x + 5, 100 * x + 3], (x, y)


GL_DERIV = """\
float4 VS(uint id : SV_VertexID) : SV_Position
{
    float2 p = float2((id << 1) & 2, id & 2);
    return float4(p * 2 - 1, 0, 1);
}
float4 PS(float4 pos : SV_Position) : SV_Target
{
    float f = 3 * pos.x + 5 * pos.y;
    return float4(ddx(f), ddy(f), fwidth(f), ddx_fine(pos.x * pos.x));
}
"""


@pytest.mark.gl
def test_derivatives_render_over_2x2_quads(gl_context):
    """Exact oracles: f = 3x + 5y has ddx = 3, ddy = 5 (along SV_Position.y, which is
    gl_FragCoord.y), fwidth = 8; ddx_fine(x^2) over a quad's pixel centres xl and xl + 1 is
    (xl + 1)^2 - xl^2 = 2 xl + 1, with xl = 2 floor(x / 2) + 0.5 -- exact in float32 here."""
    import moderngl
    import numpy as np

    from hlslc.run.gl import compile_pair

    vs, ps = compile_pair(compile_entry(GL_DERIV, "VS", "vs_5_0"),
                          compile_entry(GL_DERIV, "PS", "ps_5_0"))
    ctx = gl_context
    prog = ctx.program(vertex_shader=vs.source, fragment_shader=ps.source)
    fbo = ctx.simple_framebuffer((8, 8), components=4, dtype="f4")
    vao = ctx.vertex_array(prog, [])
    try:
        fbo.use()
        fbo.clear()
        vao.render(moderngl.TRIANGLES, vertices=3)
        out = np.frombuffer(fbo.read(components=4, dtype="f4"), "f4").reshape(8, 8, 4)
    finally:
        for obj in (vao, fbo, prog):
            obj.release()
    for y in range(8):
        for x in range(8):
            xl = 2 * (x // 2) + 0.5
            assert list(out[y, x]) == [3.0, 5.0, 8.0, 2 * xl + 1], (x, y)


GL_CS = """\
struct L { float3 a; float b; float3 c; };
RWStructuredBuffer<L> gL : register(u0);
RWByteAddressBuffer gRaw : register(u1);
[numthreads(4, 1, 1)]
void CS(uint3 id : SV_DispatchThreadID)
{
    uint k = id.x;
    L v;
    v.a = float3(10 * k, 10 * k + 1, 10 * k + 2);
    v.b = 10 * k + 3;
    v.c = float3(10 * k + 4, 10 * k + 5, 10 * k + 6);
    gL[k] = v;
    gL[k].c.y = -gL[k].b;
    gRaw.Store2(8 * k, uint2(100 + k, 200 + k));
}
"""

CS_TYPED = """\
RWBuffer<float> gDepth : register(u0);
RWBuffer<uint4> gColor : register(u1);
Buffer<uint> gIn : register(t0);
[numthreads(64, 1, 1)]
void CS(uint3 id : SV_DispatchThreadID)
{
    uint n;
    gDepth.GetDimensions(n);
    gDepth[id.x] = gDepth[id.x + 1] * 2 + n;
    gColor[id.x] = uint4(gIn[id.x], 1, 2, gColor.Load(0).w);
}
"""


def test_typed_rw_buffers_are_image_buffers(tmp_path, need_tool):
    shader = emit_glsl(compile_entry(CS_TYPED, "CS", "cs_5_0"))
    validate(shader.source, "comp", tmp_path, need_tool("glslangValidator"))
    assert "layout(binding = 0, r32f) uniform imageBuffer gDepth;" in shader.source
    assert "layout(binding = 1, rgba32ui) uniform uimageBuffer gColor;" in shader.source
    assert "imageStore(gDepth, int(id.x), vec4(imageLoad(gDepth, int(id.x + 1u)).x * 2.0" \
        in shader.source


@pytest.mark.gl
def test_compute_writes_land_at_d3d_offsets(gl_context, tmp_path, need_tool):
    """RWStructuredBuffer writes use the tightly packed layout (7 words per element, b at word
    3, c.y at word 5); RWByteAddressBuffer.Store2(8k, v) writes words 2k and 2k + 1.  Oracles
    from the D3D rules, written out by hand; -7 poisons every word first."""
    import numpy as np

    shader = emit_glsl(compile_entry(GL_CS, "CS", "cs_5_0"))
    validate(shader.source, "comp", tmp_path, need_tool("glslangValidator"))
    ctx = gl_context
    sbuf = ctx.buffer(np.full(28, -7.0, "f4").tobytes())
    raw = ctx.buffer(np.full(8, 7, "u4").tobytes())
    prog = ctx.compute_shader(shader.source)
    try:
        by = {b.name: b.binding for b in shader.resources}
        sbuf.bind_to_storage_buffer(by["gL"])
        raw.bind_to_storage_buffer(by["gRaw"])
        prog.run(1, 1, 1)
        ctx.finish()
        got = np.frombuffer(sbuf.read(), "f4").reshape(4, 7)
        words = np.frombuffer(raw.read(), "u4")
    finally:
        for obj in (prog, sbuf, raw):
            obj.release()
    for k in range(4):
        want = [10 * k + w for w in range(7)]
        want[5] = -(10 * k + 3)
        assert list(got[k]) == want, k
    assert list(words) == [100, 200, 101, 201, 102, 202, 103, 203]


def test_offsets_that_unrolling_makes_constant(tmp_path, need_tool):
    """FXC accepts `Sample(s, uv, int2(x, 0))` in a loop it unrolls; GLSL needs a constant
    offset, so such a module has its constant-count loops unrolled (static const bounds too)."""
    # B = 5 / -2 is -2 in D3D (division truncates; flooring would give -3 and 6 offsets).
    src = ("Texture2D gTex; SamplerState gSam;\nstatic const int B = 5 / -2, E = 5 / 2 + 1;\n"
           "float4 PS(float2 uv : TEXCOORD) : SV_Target {\n    float4 c = 0;\n"
           "    [unroll] for (int x = B; x < E; ++x) c += gTex.Sample(gSam, uv, int2(x, 0));\n"
           "    return c;\n}\n"
           "float4 PS2(float2 uv : TEXCOORD, int n : N) : SV_Target {\n    float4 c = 0;\n"
           "    for (int x = 0; x < n; ++x) c += gTex.Sample(gSam, uv, int2(x, 0));\n"
           "    return c;\n}\n")
    glsl = emit_glsl(compile_entry(src, "PS", "ps_5_0")).source
    validate(glsl, "frag", tmp_path, need_tool("glslangValidator"))
    assert glsl.count("textureOffset(gTex_gSam, uv, ivec2(") == 5
    assert "ivec2(-2, 0)" in glsl and "ivec2(-3, 0)" not in glsl
    with pytest.raises(CompileError) as exc:
        emit_glsl(compile_entry(src, "PS2", "ps_5_0"))
    assert exc.value.diagnostics[0].render() == (
        "t.hlsl:10:38: error: a texel offset must be a constant expression (GLSL needs one; "
        "this loop could not be unrolled to make it one)\n"
        "    for (int x = 0; x < n; ++x) c += gTex.Sample(gSam, uv, int2(x, 0));\n"
        "                                     ^~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~")


def test_length_property(tmp_path, need_tool):
    src = ("Texture2D<float4> gIn;\nRWTexture2D<float4> gOut;\nBuffer<float> gB;\n"
           "[numthreads(8, 8, 1)] void CS(uint3 id : SV_DispatchThreadID) {\n"
           "    uint2 n = gIn.Length.xy;\n"
           "    gOut[min(id.xy, n - 1)] = gIn.Load(int3(id.xy, 0)) + gOut.Length.x\n"
           "        + gB.Length;\n}\n")
    glsl = emit_glsl(compile_entry(src, "CS", "cs_5_0")).source
    validate(glsl, "comp", tmp_path, need_tool("glslangValidator"))
    assert "uvec2 n = uvec2(textureSize(gIn, int(0u)));" in glsl
    assert "imageSize(gOut)" in glsl and "textureSize(gB)" in glsl
