"""Declarations real HLSL uses: typedef, vector<T, N>/matrix<T, R, C>, default parameter
values, f(void), unnamed parameters, forward declarations, local and anonymous structs,
struct member functions, and the minimum-precision types; NumPy and GL against values worked
out by hand, GLSL checked by glslangValidator.
"""

from __future__ import annotations

import numpy as np
import pytest
from lang_kit import check_all, glsl_valid, module, run_both

from hlslc.diagnostics import CompileError

pytestmark = pytest.mark.gl

X = np.array([1.0, 2.0, -0.5], dtype=np.float32)


def test_typedef_and_templates():
    src = """
    typedef float3 V3;
    typedef vector<float, 2> F2;
    typedef matrix<float, 2, 2> M2;
    typedef V3 Again;
    float F(float x) {
        Again a = x; F2 b = x * 2; M2 m = { x, 1, 2, 3 };
        vector<int, 3> c = 1; matrix<float, 2, 3> n = 0;
        return a.x + b.y + m[1][1] + m._m00 + c.z + n._m12;
    }"""
    check_all(run_both(src, "F", {"x": X}), "return", [x + 2 * x + 3 + x + 1 for x in X])


def test_defaults_void_unnamed_and_prototypes(need_tool, tmp_path):
    src = """
    float G(float a, float b = 2.0, int c = 1 + 2);
    float H(void) { return 1; }
    float K(float, float b);
    float G(float a, float b, int c) { return a * b + c; }
    float K(float a, float) { return a + 1; }
    float F(float x) { return G(x) + G(x, 3) + G(x, 1, 0) + H() + K(x, 1); }
    float4 PS(float4 p : SV_Position) : SV_Target { return F(p.x); }
    """
    want = [(2 * x + 3) + (3 * x + 3) + x + 1 + (x + 1) for x in X.tolist()]
    check_all(run_both(src, "F", {"x": X}), "return", want)
    glsl_valid(src, "PS", "ps_5_0", need_tool, tmp_path)


def test_default_arguments_choose_among_overloads():
    src = """
    float P(float a, float b = 10) { return a + b; }
    float P(float a, float b, float c) { return a * b * c; }
    float F(float x) { return P(x) + P(x, 1) + P(x, 2, 3); }"""
    check_all(run_both(src, "F", {"x": X}), "return", [x + 10 + x + 1 + 6 * x for x in X])
    with pytest.raises(CompileError) as e:
        module("float P(float a = 1, float b) { return a; } float F() { return P(1, 2); }")
    assert "missing default value for parameter 'b'" in str(e.value)


def test_local_anonymous_and_declaring_structs(need_tool, tmp_path):
    src = """
    struct { float g; int h; } gAnon;        // a uniform of an anonymous struct type
    static struct Pair { float a; float b; } gPair = { 1.0, 2.0 };
    float F(float x) {
        struct L { float a; };
        L l; l.a = x;
        struct { float b; int c; } s, t;
        s.b = 2; t.b = 3; s.c = 1;
        return l.a + s.b + t.b + gPair.b + gAnon.g;
    }
    float G(float y) { struct L { float z; } q; q.z = y; return q.z; }
    float4 PS(float4 p : SV_Position) : SV_Target { return F(p.x) + G(p.y); }
    """
    check_all(run_both(src, "F", {"x": X}), "return", X.astype(np.float64) + 7)
    check_all(run_both(src, "G", {"y": X}), "return", X.astype(np.float64))
    glsl_valid(src, "PS", "ps_5_0", need_tool, tmp_path)


METHODS = """
struct Light {
    float3 Color;
    float Strength;
    float3 Scaled() { return Color * Strength; }
    void Dim(float k) { Strength *= k; }
    float Plus(float a, float b = 1) { return this.Strength + a + b; }
};
cbuffer C { Light gLight; };
float3 F(float x) {
    Light l; l.Color = float3(1, 2, 3); l.Strength = x;
    float3 a = l.Scaled();
    l.Dim(0.5);
    return a + l.Scaled() + l.Plus(10) + gLight.Scaled();
}
float4 PS(float4 p : SV_Position) : SV_Target { return float4(F(p.x), gLight.Plus(p.y, 2)); }
"""


def test_struct_member_functions(need_tool, tmp_path):
    uniforms = {"gLight": {"Color": [0.5, 0.25, 0.0], "Strength": 4.0}}
    m = module(METHODS).module
    from hlslc.run import gl
    from hlslc.run.np import load_function

    scale = (1, 2, 3)
    cb = (2, 1, 0)  # gLight.Color * gLight.Strength
    want = [[x * c + 0.5 * x * c + (0.5 * x + 11) + u for c, u in zip(scale, cb, strict=True)]
            for x in X.tolist()]
    for fn in (load_function(m, "F", dtype="float64"), gl.load_function(m, "F")):
        got = fn({"x": X}, uniforms)["return"]
        np.testing.assert_array_equal(got, np.array(want))
    names = [f.sig.name for f in m.functions]
    assert "Light_Scaled" in names and "Light_Dim" in names
    dim = m.function("Light_Dim").sig.params[0]
    scaled = m.function("Light_Scaled").sig.params[0]
    assert (dim.direction.value, scaled.direction.value) == ("inout", "in")
    glsl_valid(METHODS, "PS", "ps_5_0", need_tool, tmp_path)


def test_method_errors():
    with pytest.raises(CompileError) as e:
        module("struct S { float v; }; float F(S s) { return s.Get(); }")
    assert "no member function named 'Get' in 'S'" in str(e.value)
    with pytest.raises(CompileError) as e:
        module("float F() { struct T { float v; float G() { return v; } }; return 0; }")
    assert "a struct defined inside a function cannot have member functions" in str(e.value)


def test_min_precision_types_widen_with_one_warning():
    src = """
    min16float F(min16float x) {
        min16int i = 2; min10float y = x; min12int z = 1; min16uint u = 3; min16float3 v = x;
        return y * i + z + u + v.z;
    }"""
    result = module(src)
    warnings = [d for d in result.diagnostics.items if d.severity == "warning"]
    assert len(warnings) == 1 and "computed at 32 bits" in warnings[0].message
    assert (warnings[0].span.line, warnings[0].span.col) == (2, 5)
    sig = result.module.function("F").sig
    assert str(sig.return_type) == "float" and str(sig.params[0].var.type) == "float"
    check_all(run_both(src, "F", {"x": X}), "return", [3 * x + 4 for x in X.tolist()])


def test_methods_call_earlier_siblings_without_this():
    src = """
    struct S {
        float v;
        float Get() { return v * 2; }
        float Twice() { return Get() + this.Get(); }
        void Bump() { v = Get(); }
    };
    cbuffer C { S gS; };
    float F(float x) { S s; s.v = x; s.Bump(); return s.Twice() + gS.Twice(); }"""
    check_all(run_both(src, "F", {"x": X}), "return", 8 * X.astype(np.float64))
    m = module(src).module
    dirs = {n: m.function(f"S_{n}").sig.params[0].direction.value for n in ("Get", "Twice", "Bump")}
    assert dirs == {"Get": "in", "Twice": "in", "Bump": "inout"}  # Twice only reads: cbuffer ok


def test_methods_call_siblings_declared_later(need_tool, tmp_path):
    src = """
    struct Acc {
        float v;
        float Twice() { return Get() * 2; }       // Get is declared below
        void Grow() { Set(Twice() + 1); }         // writes through a later sibling
        float Get() { return v; }
        void Set(float x) { v = x; }
    };
    cbuffer C { Acc gA; };
    float F(float x) { Acc a; a.v = x; a.Grow(); return a.Get() + gA.Twice(); }
    float4 PS(float4 p : SV_Position) : SV_Target { return F(p.x); }"""
    uniforms = {"gA": {"v": 0.25}}
    m = module(src).module
    from hlslc.run import gl
    from hlslc.run.np import load_function

    want = 2 * X.astype(np.float64) + 1 + 0.5  # Grow: v = 2x + 1; gA.Twice() = 0.5
    for fn in (load_function(m, "F", dtype="float64"), gl.load_function(m, "F")):
        np.testing.assert_array_equal(fn({"x": X}, uniforms)["return"], want)
    dirs = {n: m.function(f"Acc_{n}").sig.params[0].direction.value
            for n in ("Twice", "Grow", "Get", "Set")}
    # Grow writes only through Set, declared after it: still inout; Twice stays in (cbuffer ok).
    assert dirs == {"Twice": "in", "Grow": "inout", "Get": "in", "Set": "inout"}
    glsl_valid(src, "PS", "ps_5_0", need_tool, tmp_path)


def test_forward_sibling_errors_are_reported_once():
    src = """
    struct S {
        float A() { return B(1); }
        float C() { return Nope(); }
        float B(float x, float2x2 m = 1.5 + int3(1, 2, 3)) { return x; }
    };"""
    with pytest.raises(CompileError) as e:
        module(src)
    text = str(e.value)  # the prototype and the definition both lower B's signature
    assert text.count("cannot convert from 'float3' to 'float2x2'") == 1
    assert text.count("use of undeclared identifier 'Nope'") == 1


def test_mutually_recursive_methods_are_reported():
    src = "struct S { float v; float A() { return B(); } float B() { return A(); } };"
    with pytest.raises(CompileError) as e:
        module(src)
    assert "recursive call to" in str(e.value)


def test_new_syntax_round_trips_through_unparse():
    from test_parser import parse_text

    from hlslc.front.unparse import unparse

    src = METHODS + """
    static struct P { float a; } gP = { 1.0 };
    struct { int k; } gK;
    float K(float, float b);
    float H(void);
    int W(int x) {
        struct L { float a; } l;
        [branch] switch (x) { case 1: case 2 * 2: x += 1; default: break; case -1: return 0; }
        return x;
    }"""
    tree = parse_text(src)
    assert parse_text(unparse(tree)) == tree


@pytest.mark.parametrize(("src", "message"), [
    ("struct S { float v; float G() { return G(); } }; float F(S s) { return s.G(); }",
     "lang.hlsl:1:40: error: recursive call to 'S_G'"),
    ("struct S { float v; float G(); }; float F(S s) { return s.G(); }",
     "error: function 'S_G' is declared but never defined"),
    ("void F() { float e; float f = modf(1.5, 2); }",
     "lang.hlsl:1:41: error: expression is not assignable"),
    ("float F(float x) { return select(x); }",
     "lang.hlsl:1:27: error: no overload of 'select' takes 1 argument"),
    ("uint F(double d) { return asuint(d); }",
     "error: 'asuint' of a double is not supported (only the 32-bit kinds)"),
    ("float F(void x) { return 1; }", "error: 'void' is not a type for a value"),
])
def test_language_errors_are_diagnostics(src, message):
    with pytest.raises(CompileError) as e:
        module(src)
    assert message in str(e.value)


def test_integer_matrix_in_a_cbuffer_reads_on_glsl():
    """Was an error until the cbuffer reader learnt integer matrices (more cases in
    tests/test_lang_matrices.py): row 0 of a column_major int2x2 is word 0 of each column."""
    from hlslc.run import gl

    src = "cbuffer C { int2x2 gM; }; int4 F(int x) { return gM[0].xyxy + x; }"
    got = gl.load_function(module(src).module, "F")({"x": X.astype(np.int32)},
                                                    {"gM": [[1, 2], [3, 4]]})["return"]
    np.testing.assert_array_equal(got, [[1 + x, 2 + x, 1 + x, 2 + x] for x in
                                        X.astype(np.int32).tolist()])
