"""The parser (hlslc/front/parser.py, grammar.lark) and the AST printer (front/unparse.py).

Expected trees are written by hand from the HLSL grammar (C precedence, HLSL declaration
syntax); round trips check parse(unparse(t)) == t over our own snippets, the reference
shaders and the corpus; hypothesis generates random expression trees and random token soup.
"""

from __future__ import annotations

import logging
import math
import time
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from lark import Lark

from hlslc.diagnostics import CompileError, Diagnostics
from hlslc.front import ast
from hlslc.front.parser import NESTING_LIMIT, build_lark, parse, parse_with
from hlslc.front.unparse import unparse
from hlslc.source import OriginMap, SourceFile

ROOT = Path(__file__).resolve().parent.parent


def parse_text(text: str, path: str = "t.hlsl") -> ast.TranslationUnit:
    om = OriginMap()
    om.add_copied(0, SourceFile(path, text), 0)
    return parse(text, om, Diagnostics())


def error_of(text: str) -> str:
    with pytest.raises(CompileError) as info:
        parse_text(text)
    diags = info.value.diagnostics
    assert len(diags) == 1, "one error per parse"
    return diags[0].render()


def body(text: str) -> tuple[ast.Stmt, ...]:
    """The statements of `void f() { text }`."""
    fn = parse_text("void f()\n{\n" + text + "\n}\n").decls[0]
    return fn.body.stmts


def expr_of(text: str) -> ast.Expr:
    (stmt,) = body(text + ";")
    assert isinstance(stmt, ast.ExprStmt)
    return stmt.expr


T = ast.TypeRef
N = ast.Name


def I(v: int, text: str | None = None, suffix: str = "") -> ast.IntLit:  # noqa: E743
    return ast.IntLit(v, suffix, text if text is not None else str(v))


def F(v: float, text: str, suffix: str = "") -> ast.FloatLit:
    return ast.FloatLit(v, suffix, text)


def B(op, lhs, rhs):
    return ast.Binary(op, lhs, rhs)


def D(name, **kw):
    return ast.Declarator(name, **kw)


def V(type_name, *decls, mods=()):
    return ast.VarDecl(tuple(mods), T(type_name), tuple(decls))


# --- declarations: expected trees written by hand --------------------------------------------


def test_empty_file_is_an_empty_translation_unit():
    assert parse_text("") == ast.TranslationUnit(())
    assert parse_text("  \n\n ;; \n") == ast.TranslationUnit(())


def test_struct():
    tu = parse_text("struct Light { float3 Strength; float FalloffStart, FalloffEnd; };")
    assert tu.decls == (ast.StructDecl("Light", (
        V("float3", D("Strength")),
        V("float", D("FalloffStart"), D("FalloffEnd")),
    )),)


def test_struct_fields_with_semantics_and_interpolation_modifiers():
    tu = parse_text("struct VOut { float4 PosH : SV_POSITION; "
                    "nointerpolation float3 N : NORMAL; };")
    assert tu.decls[0].fields == (
        V("float4", D("PosH", semantic="SV_POSITION")),
        V("float3", D("N", semantic="NORMAL"), mods=("nointerpolation",)),
    )


def test_cbuffer_register_packoffset_and_matrix_majors():
    tu = parse_text("""
        struct Light { float3 Strength; };
        cbuffer cbPass : register(b0)
        {
            row_major float4x4 gView;
            float3 gEye : packoffset(c4.y);
            float gZ : packoffset(c5);
            Light gLights[16];
        };
        tbuffer tb { float a; }
    """)
    assert tu.decls[1:] == (
        ast.CBufferDecl("cbPass", "b0", (
            V("float4x4", D("gView"), mods=("row_major",)),
            V("float3", D("gEye", packoffset=("c4", "y"))),
            V("float", D("gZ", packoffset=("c5", None))),
            V("Light", D("gLights", dims=(I(16),))),
        )),
        ast.CBufferDecl("tb", None, (V("float", D("a")),), kind="tbuffer"),
    )


def test_globals_modifiers_declarators_dims_and_nested_initializers():
    tu = parse_text("""
        static const float PI = 3.14159f, TAU = 2 * PI;
        uniform extern float4 gColor;
        groupshared float cache[8][4];
        precise volatile float p;
        static const float2 offs[] = { {0, 1}, float2(1, 0), };
    """)
    assert tu.decls == (
        V("float", D("PI", init=F(3.14159, "3.14159f", "f")),
          D("TAU", init=B("*", I(2), N("PI"))), mods=("static", "const")),
        V("float4", D("gColor"), mods=("uniform", "extern")),
        V("float", D("cache", dims=(I(8), I(4))), mods=("groupshared",)),
        V("float", D("p"), mods=("precise", "volatile")),
        V("float2", D("offs", dims=(None,), init=ast.InitList((
            ast.InitList((I(0), I(1))),
            ast.Call("float2", (I(1), I(0))),
        ))), mods=("static", "const")),
    )


def test_typedef_names_become_types():
    tu = parse_text("typedef float3 V3; typedef vector<float, 2> V2; V3 a; "
                    "V2 f(V3 x) { return (V2)x; }")
    assert tu.decls[0] == ast.Typedef(T("float3"), "V3")
    assert tu.decls[1] == ast.Typedef(T("vector", (T("float"), 2)), "V2")
    assert tu.decls[2] == V("V3", D("a"))
    fn = tu.decls[3]
    assert fn.return_type == T("V2") and fn.params[0].type == T("V3")
    assert fn.body.stmts == (ast.Return(ast.Cast(T("V2"), (), N("x"))),)


def test_resources():
    tu = parse_text("""
        struct Light { float3 Strength; };
        struct Foo { float4 c; };
        Texture2D gDiffuseMap : register(t0);
        SamplerState gsamLinear : register(s0);
        StructuredBuffer<Light> gLightsBuf;
        Texture2D<float4> a, b;
        ConstantBuffer<Foo> cb : register(b1, space2);
    """)
    assert tu.decls[2:] == (
        ast.ResourceDecl("Texture2D", (), (D("gDiffuseMap", register="t0"),)),
        ast.ResourceDecl("SamplerState", (), (D("gsamLinear", register="s0"),)),
        ast.ResourceDecl("StructuredBuffer", (T("Light"),), (D("gLightsBuf"),)),
        ast.ResourceDecl("Texture2D", (T("float4"),), (D("a"), D("b"))),
        ast.ResourceDecl("ConstantBuffer", (T("Foo"),),
                         (D("cb", register="b1", space="space2"),)),
    )


def test_template_vector_and_matrix_types():
    tu = parse_text("matrix<float, 4, 4> m; vector<int, 2> v = vector<int, 2>(1, 2); matrix M;")
    assert tu.decls == (
        ast.VarDecl((), T("matrix", (T("float"), 4, 4)), (D("m"),)),
        ast.VarDecl((), T("vector", (T("int"), 2)), (D("v", init=ast.Call(
            T("vector", (T("int"), 2)), (I(1), I(2)))),)),
        V("matrix", D("M")),
    )


def test_functions_params_semantics_defaults_and_prototypes():
    tu = parse_text("""
        float4 PS(in float4 pos : SV_POSITION, out float d, inout float3 c,
                  uniform float k = 0.5, float w[2] = 0) : SV_Target;
        inline float sq(float x) { return x * x; }
    """)
    proto, sq = tu.decls
    assert proto == ast.FunctionDecl((), (), T("float4"), "PS", (
        ast.Param(("in",), T("float4"), "pos", semantic="SV_POSITION"),
        ast.Param(("out",), T("float"), "d"),
        ast.Param(("inout",), T("float3"), "c"),
        ast.Param(("uniform",), T("float"), "k", default=F(0.5, "0.5")),
        ast.Param((), T("float"), "w", dims=(I(2),), default=I(0)),
    ), "SV_Target", None)
    assert sq == ast.FunctionDecl((), ("inline",), T("float"), "sq", (
        ast.Param((), T("float"), "x"),), None,
        ast.Block((ast.Return(B("*", N("x"), N("x"))),)))


def test_function_attributes():
    tu = parse_text("[numthreads(8, 8, 1)] void CS() {}\n"
                    "[earlydepthstencil] float4 PS() : SV_Target { return 0; }\n"
                    "[domain(\"tri\")] [maxtessfactor(64.0)] void HS() {}")
    assert tu.decls[0].attributes == (ast.Attribute("numthreads", (8, 8, 1)),)
    assert tu.decls[1].attributes == (ast.Attribute("earlydepthstencil"),)
    assert tu.decls[2].attributes == (ast.Attribute("domain", ('"tri"',)),
                                      ast.Attribute("maxtessfactor", (64.0,)))


def test_pragma_pack_matrix_is_a_declaration():
    tu = parse_text("#pragma pack_matrix(row_major)\nfloat4x4 M;\n"
                    "#pragma pack_matrix( column_major )\n")
    assert tu.decls == (ast.Pragma("pack_matrix", ("row_major",)), V("float4x4", D("M")),
                        ast.Pragma("pack_matrix", ("column_major",)))


# --- statements ------------------------------------------------------------------------------


def test_declaration_statements_with_several_declarators():
    assert body("float3 a = 0, b[2], c = a;") == (ast.DeclStmt(
        V("float3", D("a", init=I(0)), D("b", dims=(I(2),)), D("c", init=N("a")))),)
    tu = parse_text("struct Light { float a; }; void f() { const Light L = (Light)0; }")
    assert tu.decls[1].body.stmts == (ast.DeclStmt(
        V("Light", D("L", init=ast.Cast(T("Light"), (), I(0))), mods=("const",))),)


def test_control_flow_statements():
    stmts = body("""
        if (a) b = 1; else if (c) discard; else { ; }
        for (int i = 0, j = 1; i < 4; ++i) continue;
        for (;;) break;
        for (i = 0; ; i++) {}
        while (x) return;
        do x--; while (x > 0);
        return x;
    """)
    assert stmts == (
        ast.If(N("a"), ast.ExprStmt(ast.Assign("=", N("b"), I(1))),
               ast.If(N("c"), ast.Discard(), ast.Block((ast.EmptyStmt(),)))),
        ast.For(ast.DeclStmt(V("int", D("i", init=I(0)), D("j", init=I(1)))),
                B("<", N("i"), I(4)), ast.Unary("++", N("i")), ast.Continue()),
        ast.For(None, None, None, ast.Break()),
        ast.For(ast.ExprStmt(ast.Assign("=", N("i"), I(0))), None, ast.Postfix("++", N("i")),
                ast.Block(())),
        ast.While(N("x"), ast.Return(None)),
        ast.DoWhile(ast.ExprStmt(ast.Postfix("--", N("x"))), B(">", N("x"), I(0))),
        ast.Return(N("x")),
    )


def test_dangling_else_binds_to_the_nearest_if():
    (stmt,) = body("if (a) if (b) x = 1; else x = 2;")
    assert stmt == ast.If(N("a"), ast.If(N("b"), ast.ExprStmt(ast.Assign("=", N("x"), I(1))),
                                         ast.ExprStmt(ast.Assign("=", N("x"), I(2)))), None)
    (stmt,) = body("while (a) if (b) x; else y;")
    assert stmt == ast.While(N("a"), ast.If(N("b"), ast.ExprStmt(N("x")), ast.ExprStmt(N("y"))))


def test_statement_attributes():
    stmts = body("[unroll] for (;;) {} [unroll(4)] for (;;) {} [loop] while (a) {} "
                 "[branch] if (a) {} [flatten] if (a) {} else {} [fastopt] do {} while (a);")
    assert [type(s).__name__ for s in stmts] == ["For", "For", "While", "If", "If", "DoWhile"]
    assert [s.attributes for s in stmts] == [
        (ast.Attribute("unroll"),), (ast.Attribute("unroll", (4,)),), (ast.Attribute("loop"),),
        (ast.Attribute("branch"),), (ast.Attribute("flatten"),), (ast.Attribute("fastopt"),)]


# --- expressions -----------------------------------------------------------------------------


@pytest.mark.parametrize("text, tree", [
    ("a + b * c", B("+", N("a"), B("*", N("b"), N("c")))),
    ("a - b - c", B("-", B("-", N("a"), N("b")), N("c"))),
    ("a = b = c", ast.Assign("=", N("a"), ast.Assign("=", N("b"), N("c")))),
    ("a ? b : c ? d : e", ast.Conditional(N("a"), N("b"), ast.Conditional(N("c"), N("d"), N("e")))),
    ("a ? b, c : d", ast.Conditional(N("a"), ast.Comma((N("b"), N("c"))), N("d"))),
    ("-x.y", ast.Unary("-", ast.Member(N("x"), "y"))),
    ("(float)x * y", B("*", ast.Cast(T("float"), (), N("x")), N("y"))),
    ("a < b == c", B("==", B("<", N("a"), N("b")), N("c"))),
    ("a || b && c | d ^ e & f", B("||", N("a"), B("&&", N("b"), B("|", N("c"), B(
        "^", N("d"), B("&", N("e"), N("f"))))))),
    ("a << 1 + 2 < 3", B("<", B("<<", N("a"), B("+", I(1), I(2))), I(3))),
    ("a % b / c * d", B("*", B("/", B("%", N("a"), N("b")), N("c")), N("d"))),
    ("!a != ~b", B("!=", ast.Unary("!", N("a")), ast.Unary("~", N("b")))),
    ("x += y -= 2", ast.Assign("+=", N("x"), ast.Assign("-=", N("y"), I(2)))),
    ("a, b = c, d", ast.Comma((N("a"), ast.Assign("=", N("b"), N("c")), N("d")))),
    ("++x--", ast.Unary("++", ast.Postfix("--", N("x")))),
    ("- -x", ast.Unary("-", ast.Unary("-", N("x")))),
    ("--x", ast.Unary("--", N("x"))),
    ("(a + b) * c", B("*", B("+", N("a"), N("b")), N("c"))),
    ("(a) - b", B("-", N("a"), N("b"))),  # `a` is not a type: parentheses, not a cast
    ("(float3)-x", ast.Cast(T("float3"), (), ast.Unary("-", N("x")))),
    ("(float3x3)M", ast.Cast(T("float3x3"), (), N("M"))),
    ("(float[2])x", ast.Cast(T("float"), (I(2),), N("x"))),
    ("(vector<float, 3>)v", ast.Cast(T("vector", (T("float"), 3)), (), N("v"))),
    ("float4(v, 1).xyz", ast.Member(ast.Call("float4", (N("v"), I(1))), "xyz")),
    ("M._m01 + M._11_22.x", B("+", ast.Member(N("M"), "_m01"),
                              ast.Member(ast.Member(N("M"), "_11_22"), "x"))),
    ("a[i][j].s", ast.Member(ast.Index(ast.Index(N("a"), N("i")), N("j")), "s")),
    ("gTex.Sample(gsam, uv).r", ast.Member(ast.MethodCall(N("gTex"), "Sample",
                                                          (N("gsam"), N("uv"))), "r")),
    ("f()", ast.Call("f", ())),
    ("max(dot(a, b), 0.0f)", ast.Call("max", (ast.Call("dot", (N("a"), N("b"))),
                                              F(0.0, "0.0f", "f")))),
    ("f((a, b))", ast.Call("f", (ast.Comma((N("a"), N("b"))),))),
    ("x & 1 ? y : z", ast.Conditional(B("&", N("x"), I(1)), N("y"), N("z"))),
    ("c = c ? a : b", ast.Assign("=", N("c"), ast.Conditional(N("c"), N("a"), N("b")))),
])
def test_expression_trees(text, tree):
    assert expr_of(text) == tree


def test_cast_of_a_struct_known_so_far():
    tu = parse_text("struct VertexOut { float4 p; }; VertexOut f() { return (VertexOut)0; }")
    assert tu.decls[1].body.stmts == (ast.Return(ast.Cast(T("VertexOut"), (), I(0))),)
    # A name used before its struct is declared is an ordinary name: `(S)` is parenthesized.
    tu = parse_text("float g(float S) { return (S) - 1; } struct S { float a; };")
    assert tu.decls[0].body.stmts == (ast.Return(B("-", N("S"), I(1))),)


@pytest.mark.parametrize("text, value, suffix", [
    ("0", 0, ""), ("42", 42, ""), ("0x1F", 31, ""), ("0XffU", 255, "u"), ("017", 15, ""),
    ("10u", 10, "u"), ("10U", 10, "u"), ("7l", 7, "l"), ("7UL", 7, "ul"), ("7lu", 7, "ul"),
])
def test_integer_literals(text, value, suffix):
    assert expr_of(text) == ast.IntLit(value, suffix, text)


@pytest.mark.parametrize("text, value, suffix", [
    ("1.0", 1.0, ""), ("1.", 1.0, ""), (".5", 0.5, ""), ("1e-3", 1e-3, ""), ("2E+2", 200.0, ""),
    ("1.0f", 1.0, "f"), ("1.5F", 1.5, "f"), ("1.0h", 1.0, "h"), ("1.0L", 1.0, "l"),
    (".25e1f", 2.5, "f"), ("3e0l", 3.0, "l"),
])
def test_float_literals(text, value, suffix):
    assert expr_of(text) == ast.FloatLit(value, suffix, text)


def test_overflowing_float_literal_is_inf():
    lit = expr_of("1e999f")
    assert isinstance(lit, ast.FloatLit) and math.isinf(lit.value) and lit.suffix == "f"


def test_bool_literals():
    assert expr_of("true || false") == B("||", ast.BoolLit(True), ast.BoolLit(False))


def test_keywords_that_are_only_contextual_stay_identifiers():
    # `linear`, `sample`, `in` are modifiers only where a modifier can stand.
    assert body("float linear = 1; float s = linear;")[1] == ast.DeclStmt(
        V("float", D("s", init=N("linear"))))
    assert expr_of("v.sample") == ast.Member(N("v"), "sample")


# --- spans -----------------------------------------------------------------------------------


def test_spans_point_at_the_source():
    text = "float4 PS() : SV_Target\n{\n    float3 c = (float3)gColor * 2;\n    return c;\n}\n"
    tu = parse_text(text)
    fn = tu.decls[0]
    assert (fn.span.line, fn.span.col) == (1, 1)
    decl = fn.body.stmts[0].decl
    init = decl.declarators[0].init
    assert isinstance(init, ast.Binary)
    assert (init.span.line, init.span.col, init.span.length) == (3, 16, len("(float3)gColor * 2"))
    assert (init.lhs.span.line, init.lhs.span.col) == (3, 16)  # the cast starts at '('
    assert (init.rhs.span.line, init.rhs.span.col, init.rhs.span.length) == (3, 33, 1)
    ret = fn.body.stmts[1]
    assert (ret.span.line, ret.span.col) == (4, 5)
    assert all(n.span is not None for n in (fn, decl, init, ret, ret.value, fn.return_type))


def test_spans_follow_the_origin_map():
    # Text that came from a macro maps to the invocation (what the preprocessor records).
    src = SourceFile("m.hlsl", "float x = ONE;\n")
    om = OriginMap()
    om.add_copied(0, src, 0)
    from hlslc.source import Span
    invocation = Span(src, 1, 11, 3)
    om.add_expanded(10, invocation)
    om.add_copied(13, src, 13)
    tu = parse("float x = 1.0;\n", om, Diagnostics())
    init = tu.decls[0].declarators[0].init
    assert init == F(1.0, "1.0") and init.span == invocation


# --- round trips -----------------------------------------------------------------------------

ROUND_TRIP = [
    "struct S { float a; float3 b[2] : TEXCOORD0; };",
    "cbuffer c : register(b3) { row_major float4x4 m : packoffset(c0); "
    "float x : packoffset(c4.w); }",
    "static const float a[] = { 1, { 2, 3 }, float2(4, 5) };",
    "Texture2D<float4> t : register(t1); SamplerState s;",
    "typedef float2 V2; V2 f(V2 x) { return (V2)x.yx; }",
    "[numthreads(4, 1, 1)] void CS(uint3 id : SV_DispatchThreadID) { }",
    "float f(inout float x, uniform float k = 2) : SV_Depth { x *= k; return -x; }",
    "void f() { if (a) if (b) c(); else d(); else e(); }",
    "void f() { [unroll(2)] for (int i = 0; i < 2; ++i) { [branch] if (i) continue; } }",
    "void f() { do { x <<= 1; } while (x < 100 && !done); for (;;) break; }",
    "void f() { x = (a, b), c; y = f((a, b)); z = a ? b, c : d ? e : f; }",
    "void f() { x = -(-y); x = - -y; x = +(+y); x = ++(--y); x = (-y)++; x = ((float)y)++; }",
    "void f() { m = (float3x3)M; v = (float3)(a + b); w = (float)-x * (int)y; }",
    "void f() { t = tex.Sample(s, uv).rgb; q = a[i].b[j]._m00_m11; r = (1).x; s = (1.0).xx; }",
    "void f() { a = b ? c = d : e; g = (a = b) ? c : d; h = a - (b - c) - d; k = a / (b * c); }",
    "void f() { x = 0x1Fu + 017 + 1.f + .5h + 1e-3 + 2.5L + 10UL; b = true != false; }",
    "#pragma pack_matrix(row_major)\nfloat4x4 M;",
    "float4 PS(VertexOut pin) : SV_Target { discard; return 0; }",
    "void f() { float x = 1e999; int y = ~0u >> 1 | 3 & 2 ^ 1; }",
]


@pytest.mark.parametrize("text", ROUND_TRIP)
def test_round_trip_snippets(text):
    text = text.replace("VertexOut pin", "float4 pin")
    tree = parse_text(text)
    printed = unparse(tree)
    assert parse_text(printed) == tree, printed
    assert unparse(parse_text(printed)) == printed  # the printer is a fixed point


def _preprocessed(path: Path) -> tuple[str, OriginMap]:
    from hlslc.preprocess import preprocess

    diags = Diagnostics()
    pre = preprocess(SourceFile(str(path), path.read_text(encoding="utf-8")), defines={},
                     undefines=[], include_dirs=[str(path.parent)], allow_any_include=False,
                     cwd=str(path.parent), diags=diags)
    return pre.text, pre.origin


def _shader_files() -> list[Path]:
    files = sorted((ROOT / "reference").glob("*.hlsl")) + sorted(
        (ROOT / "tests" / "corpus" / "ok").glob("*.hlsl"))
    return [f for f in files if f.is_file()]


@pytest.mark.skipif(not _shader_files(), reason="no reference shaders or corpus in this tree")
def test_round_trip_reference_shaders_and_corpus():
    checked = 0
    for path in _shader_files():
        text, origin = _preprocessed(path)
        tree = parse(text, origin, Diagnostics())
        again = parse_text(unparse(tree))
        assert again == tree, path.name
        checked += 1
    assert checked >= 5


# --- hypothesis: random expression trees and random token soup -------------------------------

_NAMES = st.sampled_from(["a", "b", "x", "gLight", "_t0", "pin", "Strength"])
_MEMBERS = st.sampled_from(["x", "xyz", "rgba", "_m01", "_11_22", "Strength", "sample"])
_CAST_TYPES = st.sampled_from([T("float"), T("float3"), T("int2x2"), T("uint"),
                               T("vector", (T("float"), 3)), T("matrix", (T("half"), 2, 2))])


def _int_lits():
    def build(v, hexa, suffix):
        return ast.IntLit(v, suffix.lower().replace("lu", "ul"),
                          (hex(v) if hexa else str(v)) + suffix)
    return st.builds(build, st.integers(0, 2**40), st.booleans(),
                     st.sampled_from(["", "u", "U", "l", "ul", "UL"]))


def _float_lits():
    def build(v, suffix):
        text = repr(v)
        if "." not in text and "e" not in text:
            text += ".0"
        return ast.FloatLit(float(text), suffix.lower(), text + suffix)
    return st.builds(build, st.floats(0, 1e30, allow_nan=False, allow_infinity=False),
                     st.sampled_from(["", "f", "h", "L"]))


_LEAVES = st.one_of(st.builds(ast.Name, _NAMES), _int_lits(), _float_lits(),
                    st.builds(ast.BoolLit, st.booleans()))

_BIN_OPS = st.sampled_from(["*", "/", "%", "+", "-", "<<", ">>", "<", ">", "<=", ">=", "==",
                            "!=", "&", "^", "|", "&&", "||"])
_ASSIGN_OPS = st.sampled_from(["=", "+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "^=", "|="])


def _compound(children):
    args = st.lists(children, max_size=3).map(tuple)
    return st.one_of(
        st.builds(ast.Binary, _BIN_OPS, children, children),
        st.builds(ast.Unary, st.sampled_from(["-", "+", "!", "~", "++", "--"]), children),
        st.builds(ast.Postfix, st.sampled_from(["++", "--"]), children),
        st.builds(ast.Assign, _ASSIGN_OPS, children, children),
        st.builds(ast.Conditional, children, children, children),
        st.builds(ast.Comma, st.lists(children, min_size=2, max_size=3).map(tuple)),
        st.builds(ast.Cast, _CAST_TYPES, st.just(()), children),
        st.builds(ast.Call, st.sampled_from(["f", "max", "float4", "dot"]), args),
        st.builds(ast.Call, st.just(T("vector", (T("float"), 2))), args),
        st.builds(ast.MethodCall, children, st.sampled_from(["Sample", "Load"]), args),
        st.builds(ast.Member, children, _MEMBERS),
        st.builds(ast.Index, children, children),
    )


EXPRS = st.recursive(_LEAVES, _compound, max_leaves=16)


@settings(max_examples=300)
@given(EXPRS)
def test_random_expressions_round_trip(tree):
    text = unparse(tree)
    assert expr_of(text) == tree, text


_SOUP = st.lists(st.sampled_from([
    "float", "float3", "int", "struct", "S", "cbuffer", "register", "(", ")", "{", "}", "[",
    "]", ";", ",", ":", "?", ".", "=", "+=", "+", "-", "*", "/", "<", ">", "<<", "&&", "!",
    "++", "if", "else", "for", "while", "do", "return", "x", "y", "1", "0x1F", "1.5f", ".5",
    "true", "typedef", "static", "const", "in", "out", "#pragma pack_matrix(row_major)\n",
    "Texture2D", "vector", "<float,3>", "@", "$", "\x00", "\u00e9", "\"s\"", "discard", "break",
    "/*", "*/", "//", "\n", "SV_Target", "packoffset", "(float3)", "switch", "9e999",
]), max_size=40).map(" ".join)


@settings(max_examples=300)
@given(_SOUP)
def test_token_soup_gives_a_tree_or_a_diagnostic(text):
    try:
        tree = parse_text(text)
    except CompileError as exc:
        assert len(exc.diagnostics) >= 1
        for d in exc.diagnostics:
            assert d.span is not None and d.render().startswith("t.hlsl:")
    else:
        assert isinstance(tree, ast.TranslationUnit)


# --- friendly errors: the exact text ---------------------------------------------------------


@pytest.mark.parametrize("text, expected", [
    ("float x = 1\nfloat y;",
     "t.hlsl:1:12: error: expected ';' after declaration\nfloat x = 1\n           ^"),
    ("struct S { float a; }\nfloat b;",
     "t.hlsl:1:22: error: expected ';' after struct definition\nstruct S { float a; }\n"
     "                     ^"),
    ("void f() { x = 1 }",
     "t.hlsl:1:17: error: expected ';' after expression\nvoid f() { x = 1 }\n"
     "                ^"),
    ("void f() { return x }",
     "t.hlsl:1:20: error: expected ';' after return statement\nvoid f() { return x }\n"
     "                   ^"),
    ("void f()\n{\n    Colour c;\n}",
     "t.hlsl:3:5: error: unknown type name 'Colour'\n    Colour c;\n    ^~~~~~"),
    ("void f() { f(1 2); }",
     "t.hlsl:1:16: error: expected ')'\nvoid f() { f(1 2); }\n               ^\n"
     "t.hlsl:1:13: note: to match this '('\nvoid f() { f(1 2); }\n            ^"),
    ("void f() { x = ; }",
     "t.hlsl:1:16: error: expected expression, found ';'\nvoid f() { x = ; }\n"
     "               ^"),
    ("void f() {\n    return 1;\n",
     "t.hlsl:3:1: error: unexpected end of file: expected '}'"),
    ("void f() { x = @; }",
     "t.hlsl:1:16: error: unexpected character '@'\nvoid f() { x = @; }\n               ^"),
    ("void f() { if (x) else; }",
     "t.hlsl:1:19: error: 'else' without a matching 'if'\nvoid f() { if (x) else; }\n"
     "                  ^~~~"),
    ("float x = 09;",
     "t.hlsl:1:11: error: invalid digit '9' in octal constant\nfloat x = 09;\n          ^~"),
    ("void f() { int 3x; }",
     "t.hlsl:1:16: error: expected identifier, found integer literal '3'\n"
     "void f() { int 3x; }\n               ^"),
])
def test_pinned_error_text(text, expected):
    assert error_of(text) == expected


def test_binary_junk_is_a_clean_diagnostic():
    message = error_of("float4 main()\n\x00\x01\x02\xff : SV_Target {}\n")
    assert message.startswith("t.hlsl:2:1: error: unexpected character U+0000")


# --- hostile nesting -------------------------------------------------------------------------

LIMIT_MESSAGE = f"error: nesting too deep (limit {NESTING_LIMIT})"


@pytest.mark.parametrize("text", [
    "void f() { x = " + "(" * 5000 + "1" + ")" * 5000 + "; }",
    "void f() { x = " + "(" * 5000 + "1; }",
    "void f() { " + "{" * 5000 + "}" * 5000 + " }",
    "void f() { x = " + "- " * 5000 + "1; }",
    "void f() { x = " + "1 + " * 5000 + "1; }",
    "void f() { x = " + "a = " * 5000 + "1; }",
    "void f() { x = " + "a ? b : " * 5000 + "1; }",
    "void f() { " + "if (x) " * 5000 + "x = 1; }",
    "void f() { x = " + "f(" * 5000 + ")" * 5000 + "; }",
    "float a = " + "{" * 5000 + "1" + "}" * 5000 + ";",
])
def test_deep_nesting_is_refused_with_a_positioned_error(text):
    message = error_of(text)
    assert LIMIT_MESSAGE in message.splitlines()[0]
    assert message.startswith("t.hlsl:1:")


def test_nesting_below_the_limit_is_accepted():
    depth = NESTING_LIMIT - 10
    e = expr_of("(" * depth + "1" + ")" * depth)
    assert e == I(1)
    chain = expr_of(" + ".join(["a"] * 200))
    assert isinstance(chain, ast.Binary)
    assert unparse(parse_text(unparse(parse_text("void f() {" + "{" * 200 + "}" * 200 + "}"))))


# --- the grammar and its cache ---------------------------------------------------------------


def test_grammar_has_no_conflicts():
    records: list[logging.LogRecord] = []

    class Keep(logging.Handler):
        def emit(self, record):
            records.append(record)

    logger = logging.getLogger("lark")
    handler = Keep()
    old = logger.level
    logger.addHandler(handler)
    logger.setLevel(logging.WARNING)
    try:
        # The check can see a conflict: a grammar with a dangling else logs one.
        Lark('start: s\ns: "i" s | "i" s "e" s | "x"', parser="lalr", debug=True)
        assert any("conflict" in r.getMessage().lower() for r in records)
        records.clear()
        build_lark(debug=True)  # reduce/reduce conflicts raise; shift/reduce ones are logged
    finally:
        logger.removeHandler(handler)
        logger.setLevel(old)
    conflicts = [r.getMessage() for r in records if "conflict" in r.getMessage().lower()]
    assert conflicts == []


def test_grammar_cache_is_written_and_reused(tmp_path, monkeypatch):
    monkeypatch.setenv("HLSLC_CACHE_DIR", str(tmp_path))
    t0 = time.perf_counter()
    build_lark()
    cold = time.perf_counter() - t0
    files = list(tmp_path.iterdir())
    assert len(files) == 1 and files[0].stat().st_size > 0
    t0 = time.perf_counter()
    cached = build_lark()
    warm = time.perf_counter() - t0
    assert warm < cold
    text = "struct S { float a; }; S f() { return (S)0; }"
    om = OriginMap()
    om.add_copied(0, SourceFile("c.hlsl", text), 0)
    tree = parse_with(cached, text, om, Diagnostics())
    assert tree.decls[1].body.stmts[0].value == ast.Cast(T("S"), (), I(0))


def test_parse_time_of_a_reference_sized_shader():
    path = ROOT / "reference" / "Default.hlsl"
    if not path.is_file():
        pytest.skip("reference/Default.hlsl not in this tree")
    text, origin = _preprocessed(path)
    parse(text, origin, Diagnostics())
    best = min(_timed(lambda: parse(text, origin, Diagnostics())) for _ in range(5))
    # A generous bound for a loaded CI machine; docs report the measured numbers.
    assert best < 0.25, f"{best * 1e3:.1f} ms"


def _timed(fn) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0

