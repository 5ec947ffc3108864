"""Regression tests for the bugs issue 11 found on real code (item 6), one or more each.

Every shader here was written for this file.  A case that must compile is taken through the
whole path a user's is: hlslc's GLSL, then glslangValidator (an independent GLSL front end),
then a link on the GL driver with the partner stage the corpus runner uses; cases about the
values a shader computes also run on NumPy and GL against numbers worked out by hand.
Errors pin their rendered first line.
"""

from __future__ import annotations

import numpy as np
import pytest

from hlslc.back.glsl import emit_glsl
from hlslc.bench.corpus import gl_links, glsl_validates
from hlslc.compiler import CompileError, Options, compile_file, compile_source
from hlslc.diagnostics import Diagnostics
from hlslc.ir import nodes as ir
from hlslc.preprocess import preprocess
from hlslc.run import gl
from hlslc.run.np import load_function
from hlslc.source import SourceFile


def glsl(src: str, entry: str, profile: str, need_tool, gl_context=None):
    """The entry's GlslShader, validated by glslangValidator and (given a context) linked."""
    need_tool("glslangValidator")
    shader = emit_glsl(compile_source(src, "bug.hlsl", Options(entry=entry,
                                                              profile=profile)).module)
    stage = profile[:2]
    assert glsl_validates(shader.source, stage) == "", shader.source
    if gl_context is not None:
        assert gl_links(gl_context, shader, stage) == "", shader.source
    return shader


def first_error(src: str, entry: str | None = None, profile: str | None = None) -> str:
    opts = Options(entry=entry, profile=profile) if entry else Options()
    with pytest.raises(CompileError) as exc:
        compile_source(src, "bug.hlsl", opts)
    return exc.value.diagnostics[0].render().split("\n", 1)[0]


# --- [RootSignature(RS)] with RS a macro of adjacent string literals ---------------------------

ROOT_SIG = """
#define RS "RootFlags(ALLOW_INPUT_ASSEMBLER_INPUT_LAYOUT), " \\
           "CBV(b0), "                                        \\
           "DescriptorTable(SRV(t0))"
[RootSignature(RS)]
float4 PS(float4 p : SV_Position) : SV_Target { return p * 0.5f; }
"""


@pytest.mark.gl
def test_root_signature_macro_of_adjacent_strings(need_tool, gl_context):
    glsl(ROOT_SIG, "PS", "ps_5_0", need_tool, gl_context)
    sig = compile_source(ROOT_SIG, "bug.hlsl").module.functions[0].sig
    (attr,) = sig.attributes
    assert attr.name == "RootSignature"
    assert attr.args == ('"RootFlags(ALLOW_INPUT_ASSEMBLER_INPUT_LAYOUT), CBV(b0), '
                         'DescriptorTable(SRV(t0))"',)


def test_adjacent_strings_in_other_attributes():
    src = '[patchconstantfunc("Const" "HS")] [domain("tri")] [outputcontrolpoints(3)]\n' \
          'float4 HS(float4 p : POSITION) : POSITION { return p; }\n' \
          'float4 VS(float4 p : POSITION) : SV_Position { return p; }\n'
    compile_source(src, "bug.hlsl", Options(entry="VS", profile="vs_5_0"))


# --- already fixed; pinned here with the issue's own forms --------------------------------------

@pytest.mark.gl
def test_cbuffer_named_like_a_type_keyword(need_tool, gl_context):
    src = ("cbuffer ConstantBuffer : register(b0) { float4 gTint; };\n"
           "float4 PS(float4 p : SV_Position) : SV_Target { return gTint; }\n")
    shader = glsl(src, "PS", "ps_5_0", need_tool, gl_context)
    assert shader.cbuffer_bindings == {"ConstantBuffer": 0}


@pytest.mark.gl
def test_numthreads_constant_expression(need_tool, gl_context):
    src = ("#define TILE 4\nstatic const uint ROWS = 2;\n"
           "[numthreads(TILE * TILE, ROWS + 1, 1)]\nvoid CS(uint3 id : SV_DispatchThreadID) {}\n")
    shader = glsl(src, "CS", "cs_5_0", need_tool, gl_context)
    assert "layout(local_size_x = 16, local_size_y = 3, local_size_z = 1) in;" in shader.source


def test_do_while_whose_body_returns():
    src = ("float f(float x) { do { return x; } while (x > 0); }\n"
           "float g(float x) { do { if (x > 1) return 1; x += 1; } while (true); }\n")
    m = compile_source(src, "bug.hlsl").module
    out = load_function(m, "f")({"x": np.array([2.0, -3.0], np.float32)})["return"]
    assert out.tolist() == [2.0, -3.0]
    out = load_function(m, "g")({"x": np.array([0.5, 3.0], np.float32)})["return"]
    assert out.tolist() == [1.0, 1.0]


def test_overloads_with_exact_matches_are_not_ambiguous():
    src = ("float3 Fresnel_Shlick(float3 a, float3 b, float c) { return a + b * c; }\n"
           "float Fresnel_Shlick(float a, float b, float c) { return a - b * c; }\n"
           "float3 V(float3 a, float s) { return Fresnel_Shlick(a, a, s); }\n"
           "float S(float a, float s) { return Fresnel_Shlick(a, a, s); }\n")
    m = compile_source(src, "bug.hlsl").module
    a = np.array([[1.0, 2.0, 3.0]], np.float32)
    s = np.array([2.0], np.float32)
    assert load_function(m, "V")({"a": a, "s": s})["return"].tolist() == [[3.0, 6.0, 9.0]]
    assert load_function(m, "S")({"a": a[:, 0], "s": s})["return"].tolist() == [-1.0]


# --- a semantic on a struct-typed parameter -----------------------------------------------------

STRUCT_SEMANTIC = """
struct PSIn { float4 pos : SV_Position; float2 uv : TEXCOORD0; float3 n : NORMAL; };
float4 PS(PSIn i : INPUT) : SV_Target { return float4(i.uv, i.n.x, i.pos.w); }
struct VSOut { float4 a : COLOR0; float4 b : COLOR1; };
void VS(float4 p : POSITION, out VSOut o : TEXCOORD3, out float4 pos : SV_Position)
{
    o.a = p; o.b = -p; pos = p;
}
"""


@pytest.mark.gl
def test_semantic_on_struct_parameter_numbers_its_fields(need_tool, gl_context):
    # D3D's rule (FXC warning X3576, DXC's SROA): the parameter's semantic overrides the
    # fields' own, which take consecutive indices from it.
    ps = glsl(STRUCT_SEMANTIC, "PS", "ps_5_0", need_tool, gl_context)
    assert [(s, loc) for s, loc, _, _ in ps.inputs] == [("INPUT0", 0), ("INPUT1", 1),
                                                        ("INPUT2", 2)]
    vs = glsl(STRUCT_SEMANTIC, "VS", "vs_5_0", need_tool, gl_context)
    assert [s for s, _, _, _ in vs.outputs] == ["TEXCOORD3", "TEXCOORD4", "SV_Position"]


# --- an array member with a semantic in an input struct -----------------------------------------

ARRAY_SEMANTIC = """
struct VIn { float4 m[2] : A; float3 p : POSITION; float2 w[2] : WEIGHT3; };
struct VOut { float4 pos : SV_Position; float4 c[2] : COLOR; };
VOut VS(VIn v)
{
    VOut o;
    o.pos = v.m[0] + v.m[1] + float4(v.p, v.w[0].x + v.w[1].y);
    o.c[0] = v.m[0]; o.c[1] = v.m[1];
    return o;
}
float4 PS(VOut i) : SV_Target { return i.c[0] * i.c[1]; }
"""


@pytest.mark.gl
def test_array_member_with_semantic_takes_one_index_per_element(need_tool, gl_context):
    vs = glsl(ARRAY_SEMANTIC, "VS", "vs_5_0", need_tool, gl_context)
    assert [(s, loc) for s, loc, _, _ in vs.inputs] == [
        ("A0", 0), ("A1", 1), ("POSITION0", 2), ("WEIGHT3", 3), ("WEIGHT4", 4)]
    assert [s for s, _, _, _ in vs.outputs] == ["SV_Position", "COLOR0", "COLOR1"]
    ps = glsl(ARRAY_SEMANTIC, "PS", "ps_5_0", need_tool, gl_context)
    assert ps.varying_locations() == vs.varying_locations() == {"COLOR0": 0, "COLOR1": 1}


@pytest.mark.gl
def test_array_semantics_render_like_d3d(gl_context):
    """The PS reads what the VS wrote into each element: rendered, not only linked."""
    src = """
struct VOut { float4 pos : SV_Position; float4 c[2] : COLOR; };
VOut VS(float2 p : POSITION)
{
    VOut o;
    o.pos = float4(p, 0, 1);
    o.c[0] = float4(0.25, 0.5, 0.75, 1.0);
    o.c[1] = float4(2.0, 0.5, 1.0, 0.5);
    return o;
}
float4 PS(VOut i) : SV_Target { return i.c[0] * i.c[1]; }
"""
    vs = compile_source(src, "bug.hlsl", Options(entry="VS", profile="vs_5_0")).module
    ps = compile_source(src, "bug.hlsl", Options(entry="PS", profile="ps_5_0")).module
    tri = np.array([[-1, -1], [3, -1], [-1, 3]], np.float32)
    image = gl.render(vs, ps, {"POSITION0": tri}, size=(4, 4))
    np.testing.assert_array_equal(np.asarray(image)[..., :4].reshape(-1, 4)[0],
                                  [0.5, 0.25, 0.75, 0.5])


# --- an empty struct ---------------------------------------------------------------------------

@pytest.mark.gl
def test_empty_struct_is_valid_glsl(need_tool, gl_context):
    src = ("struct E { };\nstruct H { E e; float x; };\n"
           "float use(E e, float x) { return x; }\n"
           "float4 PS(float4 p : SV_Position) : SV_Target\n"
           "{ E e; H h = (H)0; h.x = use(e, p.x); return h.x; }\n")
    shader = glsl(src, "PS", "ps_5_0", need_tool, gl_context)
    assert "struct E\n{\n    int hlslc_empty;\n};" in shader.source


# --- a static const initialized from a cbuffer member -------------------------------------------

STATIC_FROM_CBUFFER = """
cbuffer cb : register(b0) { float4 foo; };
static const float PI = 3.14159274f;
static const float TWO_PI = PI * 2;
static const float4 bar = foo * 2;
static float4 counter = foo;
float4 g() { counter += 1; return counter; }
float4 F(float x) { return bar + g() + x; }
float4 PS(float4 p : SV_Position) : SV_Target { return bar * TWO_PI + g(); }
"""


@pytest.mark.gl
def test_static_const_from_cbuffer_member(need_tool, gl_context):
    shader = glsl(STATIC_FROM_CBUFFER, "PS", "ps_5_0", need_tool, gl_context)
    assert "const float TWO_PI = PI * 2.0;" in shader.source  # still a GLSL constant
    assert "\nvec4 bar;" in shader.source and "const vec4 bar" not in shader.source
    m = compile_source(STATIC_FROM_CBUFFER, "bug.hlsl").module
    u = {"foo": np.array([1, 2, 3, 4], np.float32)}
    x = {"x": np.array([0.5, 1.5], np.float32)}
    # bar = 2 foo; counter = foo, then + 1 in g: bar + foo + 1 + x, per lane
    want = [[4.5, 7.5, 10.5, 13.5], [5.5, 8.5, 11.5, 14.5]]
    assert load_function(m, "F")(x, u)["return"].tolist() == want
    assert gl.load_function(m, "F")(x, u)["return"].tolist() == want


# --- non-UTF-8 bytes in a comment ---------------------------------------------------------------

def test_latin1_comment_is_read_with_a_warning(tmp_path):
    (tmp_path / "old.hlsli").write_bytes(b"// \xa9 1998 Soci\xe9t\xe9\nfloat Two() { return 2; }\n")
    (tmp_path / "main.hlsl").write_bytes(
        b'// Fran\xe7ois \x93quoted\x94\n#include "old.hlsli"\n'
        b"float4 PS() : SV_Target { return Two(); }\n")
    result = compile_file(str(tmp_path / "main.hlsl"), Options(entry="PS", profile="ps_5_0"))
    rendered = [d.render().split("\n") for d in result.diagnostics.items]
    assert [r[0].rsplit("/", 1)[-1] for r in rendered] == [
        "main.hlsl:1:8: warning: file is not valid UTF-8 (byte 0xe7); read as Windows-1252 "
        "(Latin-1)",
        "old.hlsli:1:4: warning: file is not valid UTF-8 (byte 0xa9); read as Windows-1252 "
        "(Latin-1)"]
    assert rendered[0][1] == "// Fran\u00e7ois \u201cquoted\u201d"  # cp1252's quotes


def test_non_ascii_outside_comments_is_still_an_error(tmp_path):
    (tmp_path / "a.hlsl").write_bytes(b"float4 PS() : SV_Target { float caf\xe9 = 1; "
                                      b"return 1; }\n")
    with pytest.raises(CompileError) as exc:
        compile_file(str(tmp_path / "a.hlsl"), Options(entry="PS", profile="ps_5_0"))
    assert "error: unexpected character '\u00e9'" in exc.value.diagnostics[-1].render()


# --- #define A defined(B), __LINE__ and __FILE__ ------------------------------------------------

def pre(text: str, path: str = "p.hlsl") -> str:
    return preprocess(SourceFile(path, text), defines={}, undefines=[], include_dirs=[],
                      allow_any_include=False, cwd=".", diags=Diagnostics()).text


def test_defined_produced_by_a_macro():
    text = ("#define B 1\n#define HAS_B defined(B)\n#define HAS_C defined C\n"
            "#if HAS_B && !HAS_C\nyes\n#else\nno\n#endif\n"
            "#if defined(HAS_B) && HAS_B\nalso\n#endif\n")
    assert [ln for ln in pre(text).split("\n") if ln.strip()] == ["yes", "also"]


def test_line_and_file():
    text = ('#define HERE __LINE__\nint a = __LINE__;\nint b = HERE;\n'
            '#line 40 "renamed.hlsl"\nint c = __LINE__; string f = __FILE__;\n'
            "#ifdef __LINE__\nint d = 1;\n#endif\n")
    lines = [ln for ln in pre(text).split("\n") if ln.strip()]
    assert lines == ["int a = 2;", "int b = 3;", 'int c = 40; string f = "renamed.hlsl";',
                     "int d = 1;"]


def test_line_in_an_if_and_in_code():
    src = ("#if __LINE__ == 1\nstatic const int L = __LINE__ * 10;\n#endif\n"
           "float F() { return L; }\n")
    m = compile_source(src, "bug.hlsl").module
    assert load_function(m, "F")({})["return"].tolist() == [20.0]


def test_line_can_be_redefined():
    assert pre("#define __LINE__ 7\nint a = __LINE__;\n").split("\n")[1] == "int a = 7;"


# --- VS/PS sharing a file with hull, domain and geometry shaders --------------------------------

SHARED = """
struct V { float3 p : POSITION; };
struct G { float4 pos : SV_Position; uint id : SV_PrimitiveID; };
struct PatchTess { float Edge[3] : SV_TessFactor; float Inside : SV_InsideTessFactor; };

V VS(V v) { return v; }

PatchTess ConstantHS(InputPatch<V, 3> patch, uint id : SV_PrimitiveID)
{
    PatchTess pt; pt.Edge[0] = pt.Edge[1] = pt.Edge[2] = 4; pt.Inside = 4; return pt;
}

[domain("tri")] [partitioning("integer")] [outputtopology("triangle_cw")]
[outputcontrolpoints(3)] [patchconstantfunc("ConstantHS")] [maxtessfactor(64.0f)]
V HS(InputPatch<V, 3> p, uint i : SV_OutputControlPointID) { return p[i]; }

float3 Mix(const OutputPatch<V, 3> tri, float3 b)
{
    return b.x * tri[0].p + b.y * tri[1].p + b.z * tri[2].p;
}

[domain("tri")]
G DS(PatchTess t, float3 b : SV_DomainLocation, const OutputPatch<V, 3> tri)
{
    G g; g.pos = float4(Mix(tri, b), 1); g.id = 0; return g;
}

[maxvertexcount(3)]
void GS(triangle G gin[3], inout TriangleStream<G> stream)
{
    [unroll] for (int i = 0; i < 3; ++i) { stream.Append(gin[i]); }
    stream.RestartStrip();
}

float4 line(float4 point) { return point * 2; }  // the primitive words stay identifiers

float4 PS(G g) : SV_Target { float4 triangle = line(g.pos); return triangle; }
"""


@pytest.mark.gl
def test_vs_and_ps_compile_beside_hs_ds_gs(need_tool, gl_context):
    glsl(SHARED, "VS", "vs_5_0", need_tool)  # a VS writing no SV_Position: GLSL-valid
    glsl(SHARED, "PS", "ps_5_0", need_tool, gl_context)


@pytest.mark.parametrize("entry,stage", [("HS", "hull"), ("ConstantHS", "hull"),
                                         ("DS", "domain"), ("GS", "geometry")])
def test_a_stage_only_entry_is_a_clear_error(entry, stage):
    assert first_error(SHARED, entry, "vs_5_0").endswith(
        f"error: entry point '{entry}' is a {stage} shader; hlslc compiles vertex, pixel and "
        "compute shaders (vs_*, ps_*, cs_*)")


def test_calling_stage_only_code_is_a_clear_error():
    extra = "float4 VS2(float3 p : POSITION) : SV_Position { return float4(Mix(p), 1); }\n"
    line, col = SHARED.count("\n") + 1, extra.index("Mix") + 1
    assert first_error(SHARED + extra, "VS2", "vs_5_0") == (
        f"bug.hlsl:{line}:{col}: error: 'Mix' is domain shader code (a parameter of type "
        "'OutputPatch'), which hlslc does not compile; it cannot be called from the entry "
        "point's code")


def test_stage_types_outside_stage_code_are_a_clear_error():
    src = "float4 PS() : SV_Target { PointStream<float4> s; return 0; }\n"
    assert first_error(src, "PS", "ps_5_0") == (
        "bug.hlsl:1:27: error: 'PointStream' is a geometry shader type; hlslc compiles "
        "vertex, pixel and compute shaders")


# --- found by the public corpus: `unsigned int` ------------------------------------------------

def test_unsigned_int_is_uint():
    src = ("unsigned int f(unsigned int a, unsigned int2 b) { unsigned int c = a + b.y; "
           "return c; }\n")
    m = compile_source(src, "bug.hlsl").module
    (f,) = m.functions
    assert [str(p.var.type) for p in f.sig.params] == ["uint", "uint2"]
    out = load_function(m, "f")({"a": np.array([1, 2], np.uint32),
                                 "b": np.array([[0, 5], [0, 7]], np.uint32)})["return"]
    assert out.tolist() == [6, 9] and out.dtype == np.uint32
    assert first_error("float g(unsigned float x) { return x; }\n") == (
        "bug.hlsl:1:9: error: unknown type name 'unsigned float'")


def test_other_stage_profiles_are_a_clear_usage_error(tmp_path, capsys):
    from hlslc.cli import main

    (tmp_path / "s.hlsl").write_text(SHARED)
    for profile, stage in (("hs_5_0", "hull"), ("ds_5_0", "domain"), ("gs_5_0", "geometry")):
        assert main(["compile", str(tmp_path / "s.hlsl"), "-E", "HS", "-T", profile,
                     "--target", "glsl"]) == 2
        assert capsys.readouterr().err.strip() == (
            f"hlslc: error: -T {profile}: {stage} shaders are not supported; hlslc compiles "
            "vertex, pixel and compute shaders (vs_*, ps_*, cs_*)")


@pytest.mark.gl
def test_shader_model_4_profiles(need_tool, gl_context):
    """D3D10-era samples compile with vs_4_0/ps_4_0 (the same language as 5_0 for VS/PS)."""
    src = "float4 VS(float4 p : POSITION) : SV_Position { return p; }\n" \
          "float4 PS(float4 p : SV_Position) : SV_Target { return p; }\n"
    for entry, profile in (("VS", "vs_4_0"), ("PS", "ps_4_1"), ("VS", "vs_4_1")):
        glsl(src, entry, profile, need_tool, gl_context)


# --- found by the public corpus: a for-init variable used after its loop (FXC scoping) ---------

FOR_SCOPE = """
uint F(uint n)
{
    uint acc = 0;
    for (uint s = 1; s < 4; s <<= 1) { acc += s; }
    for (s = n; s > 0; s >>= 1) { acc += 1; }      // reuses the first loop's s
    for (int i = 0; i < 2; ++i) acc += 10;
    for (int i = 0; i < 3; ++i) acc += 100;        // a new i: FXC's most recent declaration
    return acc + s + (uint)i;
}
uint G() { uint t = 0; for (int k = 0; k < 3; ++k) t += k; return t; }
"""


@pytest.mark.gl
def test_for_init_variable_outlives_its_loop(need_tool):
    m = compile_source(FOR_SCOPE, "bug.hlsl").module
    x = {"n": np.array([8, 1, 0], np.uint32)}
    # by hand: 1 + 2, then one per bit of n, then 20 and 300; s ends at 0 and i at 3
    want = [3 + 4 + 320 + 3, 3 + 1 + 320 + 3, 3 + 0 + 320 + 3]
    assert load_function(m, "F")(x)["return"].tolist() == want
    assert gl.load_function(m, "F")(x)["return"].tolist() == want
    # a loop whose variable is not used after it keeps its own block in the IR
    g = next(f for f in m.functions if f.sig.name == "G")
    assert any(isinstance(s, ir.Block) for s in g.body.stmts)
