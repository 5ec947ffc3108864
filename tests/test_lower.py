"""Checker rules: types of expressions and the conversions the lowerer makes explicit.

Each test compiles a small program and inspects the typed IR of one function; expected types
follow the HLSL rules (Microsoft's HLSL reference and the notes in shared/design.md), not our
own output.
"""

from __future__ import annotations

import pytest

from hlslc.compiler import CompileError, Options, compile_source
from hlslc.ir import nodes as ir
from hlslc.ir import types as T


def compile_ok(src: str, entry: str | None = None, profile: str | None = None, **kw):
    opts = Options(entry=entry, profile=profile, **kw)
    return compile_source(src, "t.hlsl", opts)


def module(src: str, **kw) -> ir.Module:
    return compile_ok(src, **kw).module


def warnings(src: str, **kw) -> list[str]:
    return [d.message for d in compile_ok(src, **kw).diagnostics.items
            if d.severity == "warning"]


def fn(src: str, name: str = "f") -> ir.Function:
    f = module(src).function(name)
    assert f is not None
    return f


def returned(src: str, name: str = "f") -> ir.Expr:
    """The value of the last `return` in function `name`."""
    body = fn(src, name).body.stmts
    ret = body[-1]
    assert isinstance(ret, ir.Return), ret
    return ret.value


def decl_init(src: str, var: str, name: str = "f") -> ir.Expr:
    for s in fn(src, name).body.stmts:
        if isinstance(s, ir.Declare) and s.var.name == var:
            return s.init
    raise AssertionError(f"no declaration of {var}")


F, H, D, I, U, B = T.FLOAT, T.HALF, T.DOUBLE, T.INT, T.UINT, T.BOOL
F2, F3, F4 = (T.vector(T.ScalarKind.FLOAT, n) for n in (2, 3, 4))


# --- literals ----------------------------------------------------------------------------------


@pytest.mark.parametrize("text, typ, value", [
    ("1", I, 1), ("1u", U, 1), ("0x10", I, 16), ("1.5", F, 1.5), ("1.5f", F, 1.5),
    ("1.5h", H, 1.5), ("1.5l", D, 1.5), ("true", B, True), ("false", B, False),
])
def test_literal_types(text, typ, value):
    e = returned(f"float4 g() {{ return 0; }} void f() {{}} "
                 f"{'bool' if typ is B else typ.hlsl} f2() {{ return {text}; }}", "f2")
    assert isinstance(e, ir.Literal) and e.type == typ and e.value == value


@pytest.mark.parametrize("decl, expected", [
    ("half h", H), ("double h", D), ("float h", F), ("int h", F),
])
def test_unsuffixed_float_literal_adopts_other_kind(decl, expected):
    e = returned(f"float f({decl}) {{ return 0; }} "
                 f"void g({decl}) {{ }} "
                 f"{expected.hlsl} k({decl}) {{ return h * 2.0; }}", "k")
    assert isinstance(e, ir.Binary) and e.type == expected
    assert e.rhs == ir.Literal(expected, 2.0)


def test_suffixed_float_literal_promotes_half():
    e = returned("float k(half h) { return h * 2.0f; }", "k")
    assert e.type == F and isinstance(e.lhs, ir.Convert) and e.lhs.type == F


def test_int_literal_in_float_context_is_folded():
    e = returned("float4 f(float3 v) { return float4(v, 1); }")
    assert isinstance(e, ir.Construct) and e.args[1] == ir.Literal(F, 1.0)


def test_overflowing_float_literal_is_infinity_with_warning():
    src = "float f() { return 1e999; }"
    e = returned(src)
    assert e.value == float("inf")
    assert any("infinity" in w for w in warnings(src))


# --- implicit conversions ----------------------------------------------------------------------


def test_scalar_splats_to_vector_in_declaration_and_return():
    src = "float3 f() { float3 c = 0; return 0.0f; }"
    init = decl_init(src, "c")
    assert init == ir.Splat(ir.Literal(F, 0.0), F3)
    assert returned(src) == ir.Splat(ir.Literal(F, 0.0), F3)


def test_vector_truncation_is_explicit_and_warns():
    src = "float3 f(float4 v) { return v; }"
    e = returned(src)
    assert isinstance(e, ir.Truncate) and e.type == F3
    assert warnings(src) == ["implicit truncation of vector type"]


def test_explicit_cast_truncates_without_warning():
    src = "float3 f(float4 v) { return (float3)v; }"
    assert isinstance(returned(src), ir.Truncate)
    assert warnings(src) == []


def test_vector_to_scalar_truncates():
    e = returned("float f(float3 v) { return v; }")
    assert e == ir.Truncate(ir.Load(e.value.var), F)


def test_float1_to_float_does_not_warn():
    src = "float f(float1 v) { return v; }"
    assert isinstance(returned(src), ir.Truncate)
    assert warnings(src) == []


def test_matrix_cast_takes_upper_left_block():
    e = returned("float3x3 f(float4x4 m) { return (float3x3)m; }")
    assert isinstance(e, ir.Truncate) and e.type == T.matrix(T.ScalarKind.FLOAT, 3, 3)


def test_int_to_float_conversion_node():
    e = returned("float f(int i) { return i; }")
    assert isinstance(e, ir.Convert) and e.type == F and e.value.type == I


def test_number_to_bool_condition():
    body = fn("void f(float x) { if (x) { } }").body.stmts
    assert isinstance(body[0], ir.If)
    assert body[0].cond.type == B and isinstance(body[0].cond, ir.Convert)


def test_int_vector_to_float_vector():
    e = returned("float3 f(int3 v) { return v; }")
    assert isinstance(e, ir.Convert) and e.type == F3


def test_vector_to_matrix_with_equal_count():
    e = returned("float2x2 f(float4 v) { return v; }")
    assert isinstance(e, ir.Construct) and e.type == T.matrix(T.ScalarKind.FLOAT, 2, 2)


# --- operators ---------------------------------------------------------------------------------


def test_binary_operands_share_one_type():
    e = returned("float3 f(float3 a, int b) { return a * b; }")
    assert e.type == F3 and e.lhs.type == F3 and e.rhs.type == F3
    assert isinstance(e.rhs, ir.Splat) and isinstance(e.rhs.value, ir.Convert)


def test_unequal_vectors_truncate_to_smaller_with_warning():
    src = "float2 f(float4 a, float2 b) { return a + b; }"
    e = returned(src)
    assert e.type == F2 and isinstance(e.lhs, ir.Truncate)
    assert warnings(src) == ["implicit truncation of vector type"]


@pytest.mark.parametrize("a, b, result", [
    ("int", "uint", "uint"), ("int", "float", "float"), ("half", "float", "float"),
    ("float", "double", "double"), ("bool", "bool", "int"), ("uint", "half", "half"),
])
def test_arithmetic_kind_promotion(a, b, result):
    e = returned(f"{result} f({a} x, {b} y) {{ return x + y; }}")
    assert e.type.hlsl == result


def test_comparison_yields_bool_of_shape():
    e = returned("bool3 f(float3 a, float b) { return a < b; }")
    assert e.type == T.vector(T.ScalarKind.BOOL, 3) and e.lhs.type == F3


def test_logical_operators_convert_to_bool():
    e = returned("bool f(float a, int b) { return a && b; }")
    assert e.op == "&&" and e.lhs.type == B and e.rhs.type == B


def test_not_yields_bool():
    e = returned("bool2 f(float2 a) { return !a; }")
    assert isinstance(e, ir.Unary) and e.type == T.vector(T.ScalarKind.BOOL, 2)


def test_float_modulo_allowed_and_int_division_kept():
    assert returned("float f(float a, float b) { return a % b; }").op == "%"
    e = returned("int f(int a, int b) { return a / b; }")
    assert e.op == "/" and e.type == I


def test_shift_converts_right_operand_to_left_type():
    e = returned("uint f(uint a, int b) { return a << b; }")
    assert e.type == U and e.rhs.type == U


def test_ternary_common_type_and_vector_condition():
    e = returned("float3 f(bool c, float3 a, float b) { return c ? a : b; }")
    assert isinstance(e, ir.Select) and e.type == F3 and e.cond.type == B
    e = returned("float3 f(bool3 c, float3 a, float3 b) { return c ? a : b; }")
    assert e.cond.type == T.vector(T.ScalarKind.BOOL, 3)


def test_unary_minus_on_literal_folds():
    assert returned("int f() { return -3; }") == ir.Literal(I, -3)


# --- casts, constructors, initializer lists --------------------------------------------------


STRUCTS = """
struct Material { float4 DiffuseAlbedo; float3 FresnelR0; float Shininess; };
struct VertexOut { float4 PosH : SV_POSITION; float3 PosW : POSITION; };
struct Outer { Material m; float k[2]; };
"""


def test_struct_zero_cast():
    e = returned(STRUCTS + "VertexOut f() { return (VertexOut)0; }")
    assert isinstance(e, ir.Construct) and e.type.name == "VertexOut"
    assert e.args[0] == ir.Splat(ir.Literal(F, 0.0), F4)
    assert e.args[1] == ir.Splat(ir.Literal(F, 0.0), F3)


def test_struct_zero_cast_recursive():
    e = returned(STRUCTS + "Outer f() { return (Outer)0; }")
    inner, arr = e.args
    assert isinstance(inner, ir.Construct) and inner.type.name == "Material"
    assert isinstance(arr, ir.Construct) and arr.args == (ir.Literal(F, 0.0),) * 2


def test_scalar_to_struct_cast_splats():
    e = returned(STRUCTS + "VertexOut f(float x) { return (VertexOut)x; }")
    assert isinstance(e.args[0], ir.Splat) and isinstance(e.args[0].value, ir.Load)


def test_constructor_flattens_components():
    e = returned("float4 f(float2 a, float b) { return float4(a, b, 1); }")
    assert isinstance(e, ir.Construct) and e.type == F4
    assert [a.type for a in e.args] == [F2, F, F]


def test_matrix_constructor_from_scalars_and_vectors():
    e = returned("float2x2 f(float a) { return float2x2(a, 0, 0, a); }")
    assert e.type == T.matrix(T.ScalarKind.FLOAT, 2, 2) and len(e.args) == 4
    e = returned("float2x2 f(float2 r0, float2 r1) { return float2x2(r0, r1); }")
    assert [a.type for a in e.args] == [F2, F2]


def test_template_types():
    e = returned("vector<float, 3> f(matrix<float, 4, 4> m) { return m[0].xyz; }")
    assert e.type == F3
    sig = fn("vector<float, 3> f(matrix<float, 4, 4> m) { return m[0].xyz; }").sig
    assert sig.params[0].var.type == T.matrix(T.ScalarKind.FLOAT, 4, 4)


def test_init_list_takes_whole_values():
    src = STRUCTS + "float f(float4 a, float3 r, float s) { Material m = { a, r, s }; return s; }"
    init = decl_init(src, "m")
    assert isinstance(init, ir.Construct)
    assert [type(a) for a in init.args] == [ir.Load, ir.Load, ir.Load]


def test_init_list_redistributes_across_boundaries():
    src = STRUCTS + ("float f(float2 a, float4 b, float2 c) {"
                     " Material m = { a, b, c }; return 0; }")
    init = decl_init(src, "m")
    albedo, r0, s = init.args
    assert albedo.type == F4 and r0.type == F3 and s.type == F
    assert [a.type for a in albedo.args] == [F2, F, F]
    assert [a.type for a in r0.args] == [F, F, F]
    assert s == ir.Swizzle(ir.Load(s.base.var), (1,), F)


def test_nested_init_list_braces_are_flattened():
    src = "float f() { float2x2 m = { {1, 2}, {3, 4} }; return 0; }"
    init = decl_init(src, "m")
    assert init == ir.Construct(T.matrix(T.ScalarKind.FLOAT, 2, 2),
                                tuple(ir.Literal(F, float(v)) for v in (1, 2, 3, 4)))


def test_unsized_array_sized_by_initializer():
    src = "static const float w[] = { 1, 2, 3 }; float f() { return w[2]; }"
    g = module(src).globals[0]
    assert g.var.type == T.array(F, 3) and g.var.const and g.var.kind is ir.VarKind.STATIC


def test_static_const_array_of_vectors():
    src = ("static const float3 gDirs[2] = { float3(1, 0, 0), 0, 1, 0 };"
           "float3 f(int i) { return gDirs[i]; }")
    g = module(src).globals[0]
    assert g.var.type == T.array(F3, 2)
    assert [a.type for a in g.init.args] == [F3, F3]


def test_array_dimension_from_constant_expression():
    src = ("static const int N = 4; cbuffer cb { float4 a[N * 2 + 1]; float b[2][3]; };"
           "float f() { return a[0].x + b[1][2]; }")
    members = module(src).cbuffers[0].members
    assert members[0].type == T.array(F4, 9)
    assert members[1].type == T.array(T.array(F, 3), 2)


# --- member access, swizzles, indexing -----------------------------------------------------


def test_swizzle_types_and_sets():
    e = returned("float2 f(float4 v) { return v.zx; }")
    assert isinstance(e, ir.Swizzle) and e.components == (2, 0) and e.type == F2
    e = returned("float3 f(float4 v) { return v.rgb; }")
    assert e.components == (0, 1, 2)


def test_scalar_swizzle():
    e = returned("float3 f(float x) { return x.xxx; }")
    assert isinstance(e, ir.Swizzle) and e.components == (0, 0, 0) and e.type == F3


def test_nested_swizzles_compose():
    e = returned("float f(float4 v) { return v.wzyx.y; }")
    assert e == ir.Swizzle(e.base, (2,), F) and isinstance(e.base, ir.Load)


def test_swizzle_write_mask():
    stmts = fn("float4 f(float4 v) { v.zx = float2(1, 2); return v; }").body.stmts
    assert isinstance(stmts[0], ir.Assign) and stmts[0].target.components == (2, 0)


def test_matrix_element_access():
    e = returned("float f(float4x4 m) { return m._m01; }")
    assert isinstance(e, ir.Swizzle) and e.components == (1,)
    assert isinstance(e.base, ir.Index) and e.base.index == ir.Literal(I, 0)
    e = returned("float2 f(float4x4 m) { return m._11_22; }")
    assert isinstance(e, ir.Construct) and e.type == F2


def test_matrix_element_write():
    stmts = fn("float4x4 f(float4x4 m) { m._m23 = 1; return m; }").body.stmts
    assert isinstance(stmts[0], ir.Assign) and stmts[0].target.components == (3,)


def test_matrix_row_index_is_row_vector():
    e = returned("float3 f(float2x3 m, int i) { return m[i]; }")
    assert isinstance(e, ir.Index) and e.type == F3


def test_index_converted_to_int():
    e = returned("float f(float4 v, float i) { return v[i]; }")
    assert isinstance(e.index, ir.Convert) and e.index.type == I


def test_struct_member_types():
    e = returned(STRUCTS + "float3 f(Material m) { return m.FresnelR0; }")
    assert isinstance(e, ir.Member) and e.type == F3


# --- statements and hoisting -------------------------------------------------------------------


def test_user_call_hoisted_into_call_statement():
    stmts = fn("float g(float x) { return x; } float f(float y) { return g(y) + 1; }").body.stmts
    decl, call, ret = stmts
    assert isinstance(decl, ir.Declare) and decl.init is None
    assert isinstance(call, ir.Call) and call.result is decl.var
    assert ret.value.lhs == ir.Load(decl.var)


def test_call_in_loop_condition_goes_to_cond_prelude():
    src = "bool g(int i) { return i < 3; } void f() { int i = 0; while (g(i)) { i++; } }"
    loop = fn(src).body.stmts[1]
    assert isinstance(loop, ir.Loop) and loop.test_first
    assert [type(s) for s in loop.cond_prelude.stmts] == [ir.Declare, ir.Call]


def test_for_loop_init_precedes_loop_in_block():
    stmts = fn("void f() { for (int i = 0; i < 4; ++i) { } }").body.stmts
    block = stmts[0]
    assert isinstance(block, ir.Block)
    decl, loop = block.stmts
    assert isinstance(decl, ir.Declare) and isinstance(loop, ir.Loop)
    assert isinstance(loop.step.stmts[0], ir.Assign)


def test_do_while_tests_last():
    loop = fn("void f() { int i = 0; do { i += 1; } while (i < 3); }").body.stmts[1]
    assert isinstance(loop, ir.Loop) and not loop.test_first


def test_compound_and_chained_assignment():
    stmts = fn("void f() { float a, b; a = b = 2; a *= 3; }").body.stmts
    assigns = [s for s in stmts if isinstance(s, ir.Assign)]
    assert [s.target.var.name for s in assigns] == ["b", "a", "a"]
    assert assigns[1].value == ir.Load(assigns[0].target.var)
    assert assigns[2].value.op == "*"


def test_postfix_increment_as_value_uses_temporary():
    stmts = fn("int f() { int i = 0; int j = i++; return j; }").body.stmts
    kinds = [type(s).__name__ for s in stmts]
    assert kinds == ["Declare", "Declare", "Assign", "Declare", "Return"]
    assert stmts[1].init == ir.Load(stmts[0].var)  # the old value


def test_expression_statement_without_effect_is_dropped():
    stmts = fn("void f(float x) { x + 1; }").body.stmts
    assert stmts == ()


def test_out_argument_with_conversion_copies_back():
    src = "void g(out float x) { x = 1; } void f() { int i; g(i); }"
    stmts = fn(src).body.stmts
    kinds = [type(s).__name__ for s in stmts]
    assert kinds == ["Declare", "Declare", "Call", "Assign"]
    assert isinstance(stmts[3].value, ir.Convert) and stmts[3].value.type == I


def test_in_params_are_writable():
    f = fn("float f(float x) { x = 2; return x; }")
    x = f.sig.params[0].var
    assert f.sig.params[0].direction is ir.ParamDir.IN
    assert f.body.stmts == (ir.Assign(ir.Load(x), ir.Literal(F, 2.0)), ir.Return(ir.Load(x)))


def test_default_parameter_value():
    src = "float g(float a, float b = 2) { return a * b; } float f() { return g(1); }"
    call = fn(src).body.stmts[1]
    assert call.args == (ir.Literal(F, 1.0), ir.Literal(F, 2.0))


def test_prototype_then_definition():
    src = "float g(float a); float f() { return g(1); } float g(float a) { return a; }"
    m = module(src)
    assert [f.sig.name for f in m.functions] == ["g", "f"]


# --- overloads ---------------------------------------------------------------------------------


OVERLOADS = """
float g(float x) { return 1; }
float g(int x) { return 2; }
float g(float3 x) { return 3; }
"""


@pytest.mark.parametrize("arg, chosen", [
    ("1.0f", 0), ("1", 1), ("float3(1, 2, 3)", 2), ("true", 1), ("1.0h", 0),
])
def test_overload_resolution_prefers_exact_then_promotion(arg, chosen):
    call = fn(OVERLOADS + f"float f() {{ return g({arg}); }}").body.stmts[1]
    assert call.callee.overload == chosen


def test_overload_numbers_and_callees_first_order():
    src = OVERLOADS + "float4 f() : SV_Target { return g(1) + g(1.0f); }"
    m = module(src)
    assert [(f.sig.name, f.sig.overload) for f in m.functions] == [
        ("g", 0), ("g", 1), ("g", 2), ("f", 0)]
    m = module(src, entry="f", profile="ps_5_0")
    assert [(f.sig.name, f.sig.overload) for f in m.functions] == [
        ("g", 1), ("g", 0), ("f", 0)]


# --- intrinsics --------------------------------------------------------------------------------


@pytest.mark.parametrize("call, result", [
    ("dot(a, b)", "float"), ("normalize(a)", "float3"), ("length(a)", "float"),
    ("saturate(a)", "float3"), ("max(a, 0.0f)", "float3"), ("pow(a, 2)", "float3"),
    ("lerp(a, b, 0.5)", "float3"), ("cross(a, b)", "float3"), ("isnan(a)", "bool3"),
    ("sign(a)", "int3"), ("all(a)", "bool"), ("any(i)", "bool"), ("abs(i)", "int"),
    ("sqrt(i)", "float"), ("distance(a, b)", "float"), ("reflect(a, b)", "float3"),
    ("refract(a, b, 1.5)", "float3"), ("transpose(m)", "float3x2"),
    ("determinant(s)", "float"), ("clamp(i, 0, 1)", "int"), ("step(0.5, a)", "float3"),
    ("smoothstep(0, 1, a)", "float3"), ("mad(a, b, 1)", "float3"), ("fmod(a, 2)", "float3"),
    ("atan2(a.x, a.y)", "float"), ("round(h)", "half"), ("frac(h * 2.0)", "half"),
])
def test_intrinsic_result_types(call, result):
    src = (f"void f(float3 a, float3 b, int i, half h, float2x3 m, float3x3 s) "
           f"{{ {result} r = {call}; }}")
    init = decl_init(src, "r")
    assert init.type.hlsl == result
    assert isinstance(init, ir.Intrinsic)


def test_intrinsic_arguments_converted_to_unified_type():
    e = decl_init("void f(float3 a, int s) { float3 r = max(a, s); }", "r")
    assert [a.type for a in e.args] == [F3, F3]
    assert isinstance(e.args[1], ir.Splat)


def test_cross_converts_to_float3():
    e = decl_init("void f(int3 a, float3 b) { float3 r = cross(a, b); }", "r")
    assert [a.type for a in e.args] == [F3, F3]


# --- module structure --------------------------------------------------------------------------


def test_globals_cbuffers_and_implicit_globals():
    src = """
    float4 gTint;
    cbuffer cbPass : register(b2) { float4x4 gView; row_major float4x4 gProj; };
    static float gCounter = 1;
    float4 f() { return gTint; }
    """
    m = module(src)
    assert [cb.name for cb in m.cbuffers] == ["$Globals", "cbPass"]
    glob, cb = m.cbuffers
    assert glob.members[0].kind is ir.VarKind.UNIFORM and glob.register is None
    assert cb.register == 2
    assert [v.major for v in cb.members] == ["column", "row"]
    assert m.globals[0].var.kind is ir.VarKind.STATIC and not m.globals[0].var.const


def test_pack_matrix_pragma_is_position_dependent():
    src = """
    cbuffer a { float4x4 m0; };
    #pragma pack_matrix(row_major)
    cbuffer b { float4x4 m1; column_major float4x4 m2; float4x4 arr[2]; };
    struct S { float3x3 k; };
    void f() { float2x2 local = 0; }
    """
    m = module(src)
    a, b = m.cbuffers
    assert a.members[0].major == "column"
    assert [v.major for v in b.members] == ["row", "column", "row"]
    assert m.structs[0].fields[0].major == "row"
    assert m.function("f").body.stmts[0].var.major == "row"


def test_default_major_row():
    m = module("cbuffer a { float4x4 m0; float4 v; };", default_major="row")
    assert [v.major for v in m.cbuffers[0].members] == ["row", None]


def test_packoffset_recorded():
    m = module("cbuffer a { float4 v : packoffset(c1); float s : packoffset(c0.y); };")
    assert [v.packoffset for v in m.cbuffers[0].members] == [(1, 0), (0, 1)]


def test_entry_keeps_only_reachable_functions():
    src = """
    float unused(float x) { return x; }
    float helper(float x) { return x * 2; }
    float4 main(float4 p : POSITION) : SV_Target { return p * helper(1); }
    """
    m = module(src, entry="main", profile="ps_5_0")
    assert [f.sig.name for f in m.functions] == ["helper", "main"]
    assert m.entry.name == "main" and m.stage == "ps"
    assert [f.sig.name for f in module(src).functions] == ["unused", "helper", "main"]


def test_entry_with_struct_semantics_and_attributes():
    src = """
    struct VIn { float3 p : POSITION; };
    struct VOut { float4 h : SV_POSITION; };
    VOut VS(VIn vin) { VOut o = (VOut)0; o.h = float4(vin.p, 1); return o; }
    [numthreads(8, 4, 1)] void CS(uint3 id : SV_DispatchThreadID) { }
    """
    assert module(src, entry="VS", profile="vs_5_0").entry.name == "VS"
    cs = module(src, entry="CS", profile="cs_5_0").entry
    assert cs.attributes == (ir.Attribute("numthreads", (8, 4, 1)),)


def test_shadowing_creates_distinct_vars():
    stmts = fn("float f(float x) { float y = x; { float x = 2; y = x; } return y; }").body.stmts
    inner = stmts[1]
    assert isinstance(inner, ir.Block)
    assert inner.stmts[0].var is not stmts[0].init.var
    assert inner.stmts[1].value.var is inner.stmts[0].var


def test_static_const_scalar_usable_as_array_size():
    m = module("static const int N = 3; float f() { float a[N]; return a[N - 1]; }")
    assert m.function("f").body.stmts[0].var.type == T.array(F, 3)


def test_compiles_reference_default_for_both_stages():
    from pathlib import Path

    from hlslc.compiler import compile_file

    path = Path(__file__).parent.parent / "reference" / "Default.hlsl"
    for entry, profile in (("VS", "vs_5_0"), ("PS", "ps_5_0")):
        for defines in ({}, {"NUM_DIR_LIGHTS": "1", "NUM_POINT_LIGHTS": "2",
                             "NUM_SPOT_LIGHTS": "2"}):
            c = compile_file(str(path), Options(entry=entry, profile=profile, defines=defines))
            assert c.module.entry.name == entry
            assert not [d for d in c.diagnostics.items if d.severity == "error"]


def test_errors_raise_compile_error():
    with pytest.raises(CompileError) as info:
        module("float f() { return nope; }")
    assert [d.render() for d in info.value.diagnostics] == [
        "t.hlsl:1:20: error: use of undeclared identifier 'nope'\n"
        "float f() { return nope; }\n"
        "                   ^~~~"]


def test_static_local_becomes_module_global():
    m = module("float f() { static float k = 1; k += 1; return k; }")
    assert [g.var.name for g in m.globals] == ["k"]
    assert m.globals[0].var.kind is ir.VarKind.STATIC
    assert m.function("f").body.stmts[0].target.var is m.globals[0].var


def test_sized_scalar_names():
    sig = fn("float f(int32_t a, float16_t h, uint32_t u) { return a; }").sig
    assert [p.var.type for p in sig.params] == [I, H, U]


def test_global_const_without_static_is_a_uniform_with_warning():
    src = "const float PI = 3.14;\nfloat f() { return PI; }"
    m = module(src)
    assert m.cbuffers[0].name == "$Globals" and m.cbuffers[0].members[0].name == "PI"
    assert warnings(src) == ["the initializer of uniform 'PI' is ignored; declare it "
                             "'static const' for a constant"]


def test_typedefs():
    src = "typedef float3 color;\ntypedef float arr4[4];\ncolor f(arr4 a) { return a[1]; }"
    sig = fn(src).sig
    assert sig.return_type == F3 and sig.params[0].var.type == T.array(F, 4)
