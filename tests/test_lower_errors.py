"""Checker diagnostics: exact text and position of the important errors, and the rules that
keep them to one per root cause.
"""

from __future__ import annotations

import pytest

from hlslc.compiler import CompileError, Options, compile_source


def diagnose(src: str, entry: str | None = None, profile: str | None = None) -> str:
    """Every diagnostic of a program that must fail, rendered."""
    with pytest.raises(CompileError) as exc:
        compile_source(src, "t.hlsl", Options(entry=entry, profile=profile))
    return "\n".join(d.render() for d in exc.value.diagnostics)


def messages(src: str, **kw) -> list[str]:
    with pytest.raises(CompileError) as exc:
        compile_source(src, "t.hlsl", Options(**kw))
    return [d.message for d in exc.value.diagnostics if d.severity == "error"]


def test_undeclared_identifier_reported_once_per_name():
    src = "float f() {\n    return gX * gX + gX;\n}\n"
    assert diagnose(src) == (
        "t.hlsl:2:12: error: use of undeclared identifier 'gX'\n"
        "    return gX * gX + gX;\n"
        "           ^~")


def test_error_operands_do_not_cascade():
    src = "float3 f(float3 v) {\n    float3 a = normalize(nope) * v + dot(v, v);\n    return a;\n}"
    assert messages(src) == ["use of undeclared identifier 'nope'"]


def test_several_independent_errors_in_one_run():
    src = ("float f(float3 v) {\n"
           "    float a = v.q;\n"
           "    float b = pow(a);\n"
           "    return missing;\n"
           "}\n")
    assert messages(src) == [
        "invalid swizzle 'q'",
        "no overload of 'pow' takes 1 argument",
        "use of undeclared identifier 'missing'",
    ]


def test_intrinsic_arity():
    src = "float f(float x) {\n    return pow(x, 2, 3);\n}"
    assert diagnose(src) == (
        "t.hlsl:2:12: error: no overload of 'pow' takes 3 arguments\n"
        "    return pow(x, 2, 3);\n"
        "           ^~~")


def test_intrinsic_type_error_names_the_types():
    assert messages("struct S { float a; }; float f(S s) { return length(s); }") == [
        "no matching intrinsic 'length' for argument ('S')"]
    assert messages("float f(float4x4 m) { return length(m); }") == [
        "no matching intrinsic 'length': expects vectors, got 'float4x4'"]
    assert messages("float f(float3x4 m) { return determinant(m); }") == [
        "no matching intrinsic 'determinant': expects a square matrix, got 'float3x4'"]


@pytest.mark.parametrize("expr, message, col, width", [
    ("v.xq", "invalid swizzle 'xq'", 14, 2),
    ("v.xg", "invalid swizzle 'xg': cannot mix xyzw and rgba components", 14, 2),
    ("v.xyzwx", "invalid swizzle 'xyzwx': more than 4 components", 14, 5),
    ("v.w", "swizzle component 'w' is out of range for 'float3'", 14, 1),
    ("s.y", "swizzle component 'y' is out of range for 'float'", 14, 1),
    ("m._m33", "invalid matrix swizzle '_m33': 'float3x3' has 3 rows and 3 columns", 14, 4),
    ("m._m0", "invalid matrix swizzle '_m0' on 'float3x3'", 14, 3),
])
def test_bad_swizzles_point_at_the_swizzle(expr, message, col, width):
    src = f"float f(float3 v, float s, float3x3 m) {{\n    return {expr};\n}}"
    text = diagnose(src)
    first = text.split("\n")[0]
    assert first == f"t.hlsl:2:{col}: error: {message}"
    caret = text.split("\n")[2]
    assert caret == " " * (col - 1) + "^" + "~" * (width - 1)


def test_swizzle_write_with_repeated_component():
    src = "float3 f(float3 v) {\n    v.xx = 1;\n    return v;\n}"
    assert diagnose(src) == (
        "t.hlsl:2:7: error: cannot assign to swizzle 'xx': it repeats a component\n"
        "    v.xx = 1;\n"
        "      ^~")


def test_struct_redefinition_with_previous_definition_label():
    src = "struct Light { float a; };\nstruct Light { float b; };\n"
    assert diagnose(src) == (
        "t.hlsl:2:8: error: redefinition of 'Light'\n"
        "struct Light { float b; };\n"
        "       ^~~~~\n"
        "t.hlsl:1:8: note: previous definition is here\n"
        "struct Light { float a; };\n"
        "       ^~~~~")


def test_variable_redefinition_same_scope_but_shadowing_allowed():
    assert messages("void f() { float x; int x; }") == ["redefinition of 'x'"]
    compile_source("void f() { float x; { int x; } }", "t.hlsl", Options())


def test_unknown_member():
    src = "struct Light { float3 Strength; };\nfloat3 f(Light L) {\n    return L.Strengh;\n}"
    assert diagnose(src) == (
        "t.hlsl:3:14: error: no member named 'Strengh' in 'Light'\n"
        "    return L.Strengh;\n"
        "             ^~~~~~~")


def test_recursion_rejected():
    src = ("float a(float x);\n"
           "float b(float x) { return a(x); }\n"
           "float a(float x) { return b(x); }\n")
    assert diagnose(src) == (
        "t.hlsl:3:27: error: recursive call to 'b' (recursion is not supported)\n"
        "float a(float x) { return b(x); }\n"
        "                          ^")


def test_self_recursion_rejected():
    assert messages("float f(float x) { return f(x - 1); }") == [
        "recursive call to 'f' (recursion is not supported)"]


def test_missing_entry_points_at_file_start():
    src = "\n\nfloat4 PS() : SV_Target { return 0; }\n"
    assert diagnose(src, entry="main", profile="ps_5_0").split("\n")[0] == (
        "t.hlsl:1:1: error: entry point 'main' not found")


def test_entry_parameter_and_return_need_semantics():
    src = ("struct V { float4 p : SV_POSITION; float3 n; };\n"
           "V main(float3 pos, float4 c : COLOR) { return (V)0; }\n")
    assert messages(src, entry="main", profile="vs_5_0") == [
        "entry point parameter 'pos' has no semantic",
        "field 'n' of 'V' has no semantic (the return value of entry point 'main')",
    ]
    assert messages("float4 main() { return 0; }", entry="main", profile="ps_5_0") == [
        "entry point 'main' returns 'float4' without a semantic"]


def test_entry_checks_all_functions_even_unreachable():
    src = "float bad() { return nope; }\nfloat4 main() : SV_Target { return 0; }\n"
    assert messages(src, entry="main", profile="ps_5_0") == [
        "use of undeclared identifier 'nope'"]


@pytest.mark.parametrize("stmt, message", [
    ("gColor = 1;", "cannot assign to 'gColor': cbuffer members are read-only"),
    ("gTint = 1;", "cannot assign to 'gTint': uniforms are read-only"),
    ("k = 1;", "cannot assign to 'k': it is const"),
    ("kS = 1;", "cannot assign to 'kS': it is const"),
    ("(x + 1) = 2;", "expression is not assignable"),
    ("Out(x + 1);", "argument for out parameter 'o' of 'Out' must be an l-value"),
    ("InOut(gColor);", "cannot assign to 'gColor': cbuffer members are read-only"),
    ("x.xx.x = 1; x++; v.xx++;", "cannot assign to swizzle 'xx': it repeats a component"),
    ("bool b = true; b++;", "cannot increment or decrement a value of type 'bool'"),
])
def test_lvalue_rules(stmt, message):
    src = ("cbuffer cb { float4 gColor; };\nfloat4 gTint;\nstatic const float kS = 2;\n"
           "void Out(out float o) { o = 1; }\nvoid InOut(inout float4 o) { }\n"
           f"void f(float x, float2 v) {{ const float k = 1; {stmt} }}\n")
    assert messages(src) == [message]


def test_in_parameter_assignment_is_allowed():
    compile_source("float f(in float x) { x += 1; return x; }", "t.hlsl", Options())


def test_overload_errors():
    src = "float g(float x, int y) { return x; }\nfloat g(int x, float y) { return y; }\n"
    assert messages(src + "float f() { return g(1, 1); }") == ["call to 'g' is ambiguous"]
    assert messages(src + "float f() { return g(1); }") == ["no overload of 'g' takes 1 argument"]
    assert messages("struct S { float a; };\nfloat g(float x) { return x; }\n"
                    "float f(S s) { return g(s); }") == [
        "no matching function for call to 'g' with arguments ('S')"]


def test_return_rules():
    assert messages("float3 f() { return; }") == [
        "function 'f' must return a value of type 'float3'"]
    assert messages("void f() { return 1; }") == ["void function 'f' cannot return a value"]
    assert messages("float f(float x) { if (x > 0) return 1; }") == [
        "not all control paths of 'f' return a value"]
    compile_source("float f(float x) { if (x > 0) return 1; else return 2; }", "t.hlsl",
                   Options())


def test_type_mismatches():
    st = "struct M { float a; };\n"
    assert messages(st + "float f(M m) { return m; }") == ["cannot convert from 'M' to 'float'"]
    assert messages(st + "void f(M m) { if (m) { } }") == ["cannot convert from 'M' to 'bool'"]
    assert messages("float3 f(float2 v) { return v; }") == [
        "cannot convert from 'float2' to 'float3'"]
    assert messages("float f(float3 v, float3x3 m) { return v + m; }") == [
        "invalid operands to binary '+': cannot mix vector 'float3' and matrix 'float3x3' "
        "operands"]
    assert messages("float f(float a) { return a & 1; }") == [
        "operator '&' needs integer operands, not 'float' and 'int'"]


def test_constructor_component_counts():
    src = "float4 f(float2 uv) {\n    return float4(uv, 1);\n}"
    assert diagnose(src) == (
        "t.hlsl:2:12: error: too few components for 'float4' constructor: 3 given, 4 expected\n"
        "    return float4(uv, 1);\n"
        "           ^~~~~~")
    assert messages("float3 f() { return float3(1, 2, 3, 4); }") == [
        "too many components for 'float3' constructor: 4 given, 3 expected"]


def test_initializer_list_count_mismatch():
    assert messages("void f() { float3 v = { 1, 2 }; }") == [
        "too few elements in initializer list for 'float3': 3 needed, 2 given"]
    assert messages("struct S { float2 a; float b; };\nvoid f() { S s = { 1, 2, 3, 4 }; }") == [
        "too many elements in initializer list for 'S': 3 needed, 4 given"]


def test_constant_index_out_of_range():
    assert messages("float f(float4 v) { return v[4]; }") == [
        "index 4 is out of range for 'float4'"]
    assert messages("static const int N = 3;\nfloat f() { float a[N]; return a[N]; }") == [
        "index 3 is out of range for 'float[3]'"]
    assert messages("float f(float x) { return x[0]; }") == ["cannot index a value of type 'float'"]


def test_array_size_must_be_constant():
    assert messages("void f(int n) { float a[n]; }") == [
        "array size is not a constant integer expression"]
    assert messages("void f() { float a[0]; }") == ["array size must be positive, got 0"]


def test_textures_and_samplers_misused():
    # Resources lower (tests/test_resources.py); using one as a value is an error.
    decls = "Texture2D gTex : register(t0);\nSamplerState gSam : register(s0);\n"
    compile_source(decls + "float4 f(float2 uv) { return gTex.Sample(gSam, uv); }", "t.hlsl",
                   Options())
    assert messages(decls + "float4 f() { return gTex * 2; }") == [
        "invalid operands to binary '*' ('Texture2D<float4>' and 'int')"]


def test_break_outside_loop_and_unknown_type():
    assert messages("void f() { break; }") == ["'break' outside of a loop"]
    assert messages("void f() { continue; }") == ["'continue' outside of a loop"]
    assert messages("void f() { Lite l; }") != []


def test_void_result_used_as_value():
    assert messages("void g() { }\nfloat f() { return g(); }") == [
        "function 'g' returns void; its result cannot be used"]


def test_declared_but_never_defined():
    assert messages("float g(float x);\nfloat f() { return g(1); }") == [
        "function 'g' is declared but never defined"]


def test_function_redefinition():
    assert diagnose("float F(float x) { return x; }\nfloat F(float y) { return y; }\n") == (
        "t.hlsl:2:7: error: redefinition of 'F'\n"
        "float F(float y) { return y; }\n"
        "      ^\n"
        "t.hlsl:1:7: note: previous definition is here\n"
        "float F(float x) { return x; }\n"
        "      ^")


def test_packoffset_straddling_a_register():
    assert messages("cbuffer cb { float3 gB : packoffset(c1.z); };") == [
        "packoffset(c1.z) makes 'gB' (float3) cross a register boundary"]


def test_deep_legal_nesting_does_not_overflow():
    depth = 110  # the parser allows 256 levels of AST nesting in all
    expr = "(" * depth + "x" + " + 1)" * depth
    blocks = "{" * depth + f"y = {expr};" + "}" * depth
    src = f"float f(float x) {{ float y = 0; {blocks} return y; }}"
    compile_source(src, "t.hlsl", Options())


def test_long_operator_chain():
    src = "float f(float x) { return " + " + ".join(["x"] * 200) + "; }"
    compile_source(src, "t.hlsl", Options())


def test_resource_inside_struct_in_cbuffer():
    src = "struct M { float4 c; Texture2D t; };\ncbuffer cb { M gM; };\n"
    assert messages(src) == ["a struct with texture, sampler or buffer members is not "
                             "supported; declare the objects as globals"]
    compile_source("struct M { float4 c; Texture2D t; };\nfloat f() { return 0; }", "t.hlsl",
                   Options())


def test_static_local_initializer_must_be_constant():
    assert messages("float f(float x) { static float k = x; return k; }") == [
        "the initializer of static local 'k' must be a constant"]
