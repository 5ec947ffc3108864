"""The preprocessor: every directive, the origin map, and hostile input.

Expected texts come from the C preprocessing rules (C11 6.10) and from what dxc/clang print for
the same input; the pinned diagnostics were written by hand.  Include tests build their files in
`tmp_path` and run from there, so diagnostics name files as the user would type them.
"""

from __future__ import annotations

import contextlib
import signal
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hlslc.diagnostics import CompileError, Diagnostics
from hlslc.preprocess import MAX_EXPANDED_TOKENS, Preprocessed, preprocess
from hlslc.source import SourceFile


def pp(text: str, path: str = "t.hlsl", *, cwd: Path | str = ".", defines=None, undefines=(),
       include_dirs=(), allow_any_include=False) -> tuple[Preprocessed | None, Diagnostics]:
    """Preprocess `text`; returns (result or None when a fatal error stopped it, diagnostics)."""
    diags = Diagnostics()
    try:
        result = preprocess(SourceFile(path, text), defines=dict(defines or {}),
                            undefines=list(undefines), include_dirs=list(include_dirs),
                            allow_any_include=allow_any_include, cwd=str(cwd), diags=diags)
    except CompileError:
        return None, diags
    return result, diags


def ok(text: str, **kw) -> Preprocessed:
    result, diags = pp(text, **kw)
    assert result is not None and diags.error_count == 0, diags.render()
    return result


def errors(text: str, **kw) -> str:
    """The rendered diagnostics of input that must fail."""
    _, diags = pp(text, **kw)
    assert diags.error_count, "expected an error"
    return diags.render()


def words(text: str) -> str:
    return " ".join(text.split())


def at(result: Preprocessed, needle: str, nth: int = 0) -> str:
    """'FILE:LINE:COL' of the nth occurrence of `needle` in the output."""
    i = -1
    for _ in range(nth + 1):
        i = result.text.index(needle, i + 1)
    return repr(result.origin.span(i, len(needle)))


@pytest.fixture
def tree(tmp_path, monkeypatch):
    """Write files under tmp_path and work from there; returns a writer."""
    monkeypatch.chdir(tmp_path)

    def write(name: str, text: str) -> Path:
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
        return path

    return write


def pp_file(tmp_path: Path, name: str, **kw) -> tuple[Preprocessed | None, Diagnostics]:
    text = (tmp_path / name).read_text(encoding="utf-8")
    return pp(text, name, cwd=tmp_path, **kw)


# --- macros ------------------------------------------------------------------------------------


def test_object_like_macros_nest_and_rescan():
    r = ok("#define SCALE 2.0f\n#define OFFSET (SCALE + 1.0f)\nfloat x = OFFSET * SCALE;\n")
    assert words(r.text) == "float x = (2.0f + 1.0f) * 2.0f;"
    assert r.text.count("\n") == 3  # directive lines stay as empty lines


def test_function_like_macros():
    r = ok("#define SQR(x) ((x) * (x))\n#define MAD(a, b, c) ((a) * (b) + (c))\n"
           "float y = MAD(f(1, 2), SQR(3), SQR((4, 5)));\n")
    assert words(r.text) == (
        "float y = ((f(1, 2)) * (((3) * (3))) + ((((4, 5)) * ((4, 5)))));")


def test_function_like_name_without_parens_is_a_name():
    assert words(ok("#define F(x) x\nfloat F; F (7)\n").text) == "float F; 7"


def test_call_spanning_lines_keeps_line_count():
    r = ok("#define ADD(a, b) (a + b)\nfloat z = ADD(1,\n   2);\nint after;\n")
    assert words(r.text) == "float z = (1 + 2); int after;"
    assert at(r, "after") == "t.hlsl:4:5"
    assert r.text.split("\n")[3] == "int after;"


def test_stringize_paste_and_placemarkers():
    r = ok('#define STR(x) #x\n#define CAT(a, b) a##b\n#define CAT3(a, b, c) a ## b ## c\n'
           'STR(  a   "q\\n"  ) CAT(gLight, 0) CAT(, tail) CAT(head, ) CAT3(x, , y)\n')
    assert words(r.text) == '"a \\"q\\\\n\\"" gLight0 tail head xy'


def test_paste_result_is_rescanned_but_operands_are_not():
    r = ok("#define AB done\n#define A nope\n#define CAT(a, b) a##b\nCAT(A, B)\n")
    assert words(r.text) == "done"


def test_variadic_macros():
    r = ok("#define CALL(f, ...) f(__VA_ARGS__)\nCALL(g) CALL(h, 1, (2, 3), 4)\n")
    assert words(r.text) == "g() h(1, (2, 3), 4)"


def test_self_reference_follows_c_rules():
    r = ok("#define X X + 1\n#define A B\n#define B A\n#define F(x) F(x) * 2\n"
           "X; A; B; F(F(1));\n#define Y Y\nY\n")
    assert words(r.text) == "X + 1; A; B; F(F(1) * 2) * 2; Y"


def test_c_standard_rescan_example():
    # C11 6.10.3.5 EXAMPLE 3 (a subset): f(y+1) + f(f(z)) % t(t(g)(0) + t)(1);
    src = ("#define x 3\n#define f(a) f(x * (a))\n#undef x\n#define x 2\n#define g f\n"
           "#define z z[0]\n#define h g(~\n#define m(a) a(w)\n#define w 0,1\n#define t(a) a\n"
           "f(y+1) + f(f(z)) % t(t(g)(0) + t)(1);\n")
    assert words(ok(src).text) == "f(2 * (y+1)) + f(2 * (f(2 * (z[0])))) % f(2 * (0)) + t(1);"


def test_no_expansion_inside_string_literals_and_no_accidental_paste():
    r = ok('#define N 3\n#define NEG -N\nconst char* s = "N // not a comment"; int v = -NEG;\n')
    assert '"N // not a comment"' in r.text
    assert words(r.text).endswith("int v = - -3;")


def test_undef_and_redefinition_warning():
    r, diags = pp("#define A 1\n#define A 1\n#define A 2\n#undef A\nA\n")
    assert r is not None and words(r.text) == "A"
    assert diags.render() == (
        "t.hlsl:3:9: warning: 'A' macro redefined\n#define A 2\n        ^\n"
        "t.hlsl:1:9: note: previous definition is here\n#define A 1\n        ^")


def test_command_line_defines_and_undefines():
    r = ok("#if USE_SPECULAR && NUM == 3\nspec N\n#endif\n#ifdef GONE\nbad\n#endif\nE|\n",
           defines={"USE_SPECULAR": None, "NUM": "3", "N": "(1 + 2)", "GONE": "1", "E": ""},
           undefines=["GONE"])
    assert words(r.text) == "spec (1 + 2) |"


def test_macro_argument_count_error_matches_corpus():
    assert errors("#define SQR(x) ((x) * (x))\n    return SQR(1.0f, 2.0f);\n") == (
        "t.hlsl:2:12: error: macro 'SQR' takes 1 argument, 2 given\n"
        "    return SQR(1.0f, 2.0f);\n           ^~~")


def test_malformed_defines():
    assert "macro name missing" in errors("#define\n")
    assert "macro name must be an identifier" in errors("#define 3 x\n")
    assert "invalid macro parameter list" in errors("#define F(a,) a\n")
    assert "duplicate macro parameter" in errors("#define F(a, a) a\n")
    assert "'#' is not followed by a macro parameter" in errors("#define F(a) #b\n")
    assert "'##' cannot appear at either end" in errors("#define F(a) ## a\n")
    assert "unterminated argument list invoking macro 'F'" in errors("#define F(a) a\nF(1, 2\n")
    assert "does not give a valid preprocessing token" in errors("#define C(a,b) a##b\nC(+,/)\n")


# --- conditionals ------------------------------------------------------------------------------


def test_if_elif_else_with_defined_and_arithmetic():
    src = ("#define QUALITY 2\n#define USE_FOG\n"
           "#if QUALITY == 1\none\n#elif QUALITY == 2 && defined(USE_FOG)\ntwo\n#else\nthree\n"
           "#endif\n#if (QUALITY * 4 + 1) % 3 == 0 || !defined NOT_DEFINED\nten\n#endif\n"
           "#if 0\n  this is not HLSL #and must be skipped\n#bogus directive\n#endif\n")
    r = ok(src)
    assert words(r.text) == "two ten"
    assert r.text.count("\n") == src.count("\n")


@pytest.mark.parametrize("expr, value", [
    ("1 + 2 * 3 == 7", 1), ("(1 + 2) * 3 == 9", 1), ("10 - 4 - 3 == 3", 1), ("-7 / 2 == -3", 1),
    ("-7 % 2 == -1", 1), ("1 << 3 | 1 == 9", 1), ("(1 << 3 | 1) == 9", 1), ("~0 == -1", 1),
    ("UNKNOWN == 0", 1), ("UNKNOWN", 0), ("0x10 + 010 + 0b11 == 27", 1), ("-1 < 0u", 0),
    ("-1 < 0", 1), ("2 > 1 ? 5 : 6", 1), ("0 ? 1 : 0", 0), ("1 || (1 / 0)", 1),
    ("0 && (1 % 0)", 0), ("1 << 1000000000000", 0), ("!!7 == 1", 1), ("true", 1),
    ("0xFFFFFFFFFFFFFFFF == -1", 1), ("'A' == 65", 1), ("1 ^ 3 & 2", 1), ("5 >= 5 && 4 <= 3", 0),
])
def test_if_expression_values(expr, value):
    r = ok(f"#if {expr}\nyes\n#else\nno\n#endif\n")
    assert words(r.text) == ("yes" if value else "no")


def test_elif_after_taken_branch_is_not_evaluated():
    assert words(ok("#if 1\na\n#elif 1/0\nb\n#endif\n").text) == "a"


def test_nested_conditionals_in_skipped_block():
    src = "#if 0\n#if 1/0\n#else\n#error no\n#endif\n#elif 1\nkept\n#endif\n"
    assert words(ok(src).text) == "kept"


def test_ifdef_ifndef():
    r = ok("#define A\n#ifdef A\na\n#endif\n#ifndef A\nnot_a\n#else\nelse_a\n#endif\n")
    assert words(r.text) == "a else_a"


def test_conditional_errors():
    assert errors("#if 1/0\n#endif\n") == (
        "t.hlsl:1:6: error: division by zero in preprocessor expression\n#if 1/0\n     ^")
    assert errors("#if 1\nx\n") == (
        "t.hlsl:1:2: error: unterminated #if (missing #endif)\n#if 1\n ^~")
    assert "unterminated #ifdef" in errors("#ifdef A\n")
    assert errors("#else\n#endif\n#elif 1\n") == (
        "t.hlsl:1:2: error: #else without #if\n#else\n ^~~~\n"
        "t.hlsl:2:2: error: #endif without #if\n#endif\n ^~~~~\n"
        "t.hlsl:3:2: error: #elif without #if\n#elif 1\n ^~~~")
    assert "#else after #else" in errors("#if 1\n#else\n#else\n#endif\n")
    assert "#elif after #else" in errors("#if 1\n#else\n#elif 1\n#endif\n")
    assert "#if with no expression" in errors("#if\n#endif\n")
    assert "expected ')'" in errors("#if (1\n#endif\n")
    assert "unexpected '2'" in errors("#if 1 2\n#endif\n")
    assert "invalid integer constant '1.5'" in errors("#if 1.5\n#endif\n")
    assert "is too large" in errors("#if 99999999999999999999999\n#endif\n")
    assert "macro name missing after 'defined'" in errors("#if defined\n#endif\n")
    assert "macro name missing after #ifdef" in errors("#ifdef\n#endif\n")


def test_unterminated_if_inside_include_is_reported_there(tree, tmp_path):
    tree("inc.hlsli", "#ifndef X\n")
    tree("main.hlsl", '#include "inc.hlsli"\n')
    _, diags = pp_file(tmp_path, "main.hlsl")
    assert diags.render() == (
        "inc.hlsli:1:2: error: unterminated #ifndef (missing #endif)\n#ifndef X\n ^~~~~~")


# --- directives: #error, #line, #pragma, unknown -----------------------------------------------


def test_error_directive_matches_corpus():
    src = "#ifndef NUM_LIGHTS\n#error   NUM_LIGHTS must   be defined\n#endif\n"
    assert errors(src) == (
        "t.hlsl:2:2: error: #error NUM_LIGHTS must be defined\n"
        "#error   NUM_LIGHTS must   be defined\n ^~~~~")


def test_warning_directive():
    r, diags = pp("#warning careful\n")
    assert r is not None and diags.error_count == 0
    assert diags.render().startswith("t.hlsl:1:2: warning: #warning careful")


def test_line_directive_renames_and_renumbers():
    r = ok('a\n#line 100 "renamed.hlsl"\nfloat4 main()\n#line 7\n  b\n')
    assert at(r, "a") == "t.hlsl:1:1"
    span = r.origin.span(r.text.index("main"), 4)
    assert repr(span) == "renamed.hlsl:100:8"
    # The caret still shows the physical line.
    diags = Diagnostics()
    diags.error("here", span)
    assert diags.render() == "renamed.hlsl:100:8: error: here\nfloat4 main()\n       ^~~~"
    assert at(r, "b") == "renamed.hlsl:7:3"


def test_line_directive_errors():
    assert "positive integer" in errors("#line x\n")
    assert "out of range" in errors("#line 0\n")
    assert "invalid filename" in errors("#line 3 name\n")


def test_pragma_pack_matrix_is_passed_through_exactly():
    r, diags = pp("cbuffer a {};\n  #  pragma   pack_matrix( row_major )  // why\n"
                  "#pragma pack_matrix(column_major)\nafter\n")
    assert r is not None and not diags.items
    lines = r.text.split("\n")
    assert lines[1] == "#pragma pack_matrix(row_major)"
    assert lines[2] == "#pragma pack_matrix(column_major)"
    assert at(r, "#pragma pack_matrix(row") == "t.hlsl:2:1"
    assert at(r, "after") == "t.hlsl:4:1"
    assert "malformed '#pragma pack_matrix'" in errors("#pragma pack_matrix(diagonal)\n")


def test_other_pragmas_are_dropped_with_a_note():
    r, diags = pp("#pragma warning(disable : 3206)\n#pragma def(vs_5_0, c0, 0, 0, 0, 0)\nx\n")
    assert r is not None and words(r.text) == "x"
    assert diags.render() == (
        "t.hlsl:1:9: note: #pragma warning ignored\n#pragma warning(disable : 3206)\n"
        "        ^~~~~~~\n"
        "t.hlsl:2:9: note: #pragma def ignored\n#pragma def(vs_5_0, c0, 0, 0, 0, 0)\n"
        "        ^~~")


def test_unknown_and_null_directives():
    assert errors("#frobnicate\n") == (
        "t.hlsl:1:2: error: invalid preprocessing directive '#frobnicate'\n"
        "#frobnicate\n ^~~~~~~~~~")
    assert words(ok("#\n  #  \nx\n").text) == "x"


# --- comments and line splicing ----------------------------------------------------------------


def test_comments_become_blanks_and_keep_lines():
    src = ("/* A block comment\n   over several lines */\nfloat4 main() /* inline */ : SV_Target"
           " // trailing\n{ float y = /* in */ 2.0f; // it's fine\n}\n")
    r = ok(src)
    assert words(r.text) == "float4 main() : SV_Target { float y = 2.0f; }"
    assert len(r.text) == len(src) and r.text.count("\n") == src.count("\n")
    assert at(r, "SV_Target") == "t.hlsl:3:30"
    assert at(r, "2.0f") == "t.hlsl:4:22"


def test_comment_inside_a_directive_and_line_continuation():
    src = ("#define A 1 /* spans\n lines */ + 2\n#define B(x) \\\n  (x * 3)\n"
           "int v = A; int w = B(4); int q;\n")
    r = ok(src)
    assert words(r.text) == "int v = 1 + 2; int w = (4 * 3); int q;"
    assert r.text.count("\n") == src.count("\n")
    assert at(r, "q;") == "t.hlsl:5:30"


def test_splice_inside_identifier_maps_both_halves():
    r = ok("int flo\\\nat_value; int after;\n")
    assert words(r.text) == "int float_value; int after;"
    assert at(r, "float_value") == "t.hlsl:1:5"
    assert at(r, "after") == "t.hlsl:2:15"


def test_unterminated_comment_matches_corpus():
    assert errors("float4 main()\n{\n    /* this comment never ends\n    return 1.0f;\n}\n") == (
        "t.hlsl:3:5: error: unterminated /* comment\n    /* this comment never ends\n    ^~")


# --- origin map --------------------------------------------------------------------------------


def test_origin_of_macro_text_and_arguments():
    r = ok("#define N 16\n#define MUL(a, b) mul(a, b)\nfloat x[N]; float3 y = MUL(v, gM); int k;\n")
    assert words(r.text) == "float x[16]; float3 y = mul(v, gM); int k;"
    line = "float x[N]; float3 y = MUL(v, gM); int k;"
    col = {w: line.index(w) + 1 for w in ("N]", "MUL", "gM", "k;")}  # 1-based columns
    n = r.origin.span(r.text.index("16"))
    assert (n.line, n.col, n.length, n.expanded_from) == (3, col["N]"], 1, None)
    call = r.origin.span(r.text.index("mul"))
    assert (call.line, call.col, call.length) == (3, col["MUL"], len("MUL(v, gM)"))
    arg = r.origin.span(r.text.index("gM"))
    assert (arg.line, arg.col, arg.length, arg.expanded_from) == (3, col["gM"], 2, call)
    assert at(r, "k;") == f"t.hlsl:3:{col['k;']}"
    diags = Diagnostics()
    diags.error("undeclared identifier 'gM'", arg)
    assert diags.render() == (
        "t.hlsl:3:31: error: undeclared identifier 'gM'\n"
        "float x[N]; float3 y = MUL(v, gM); int k;\n                              ^~\n"
        "t.hlsl:3:24: note: expanded from here\n"
        "float x[N]; float3 y = MUL(v, gM); int k;\n                       ^~~~~~~~~~")


def test_nested_macro_text_maps_to_the_outer_invocation():
    r = ok("#define INNER(x) (x + 1)\n#define OUTER INNER(2) * 3\n  OUTER;\n")
    assert words(r.text) == "(2 + 1) * 3;"
    for needle in ("(2", "+ 1", "* 3"):
        assert at(r, needle) == "t.hlsl:3:3"
    assert at(r, ";") == "t.hlsl:3:8"


def test_every_output_offset_maps_somewhere():
    r = ok("#define F(a) a\n/* c */ F(x)\n#if 0\nno\n#endif\nend")
    for i in range(len(r.text) + 1):
        span = r.origin.span(i)
        assert span.line >= 1 and span.col >= 1
    assert r.text.endswith("\n")


# --- includes ----------------------------------------------------------------------------------


def test_include_quoted_and_angled_with_origins(tree, tmp_path):
    tree("shaders/LightingUtil.hlsl", "#define MaxLights 16\nstruct Light { float3 S; };\n")
    tree("lib/common.hlsli", "float  Common;\n")
    tree("shaders/Default.hlsl",
         '#include "LightingUtil.hlsl"\n#include <common.hlsli>\nLight  gLights[MaxLights];\n')
    r, diags = pp_file(tmp_path, "shaders/Default.hlsl", include_dirs=["lib"])
    assert r is not None and not diags.items, diags.render()
    assert words(r.text) == "struct Light { float3 S; }; float Common; Light gLights[16];"
    assert at(r, "struct") == "shaders/LightingUtil.hlsl:2:1"
    assert at(r, "S;") == "shaders/LightingUtil.hlsl:2:23"
    assert at(r, "Common") == "lib/common.hlsli:1:8"
    assert at(r, "gLights") == "shaders/Default.hlsl:3:8"
    assert at(r, "16") == "shaders/Default.hlsl:3:16"
    assert r.includes == ["shaders/LightingUtil.hlsl", "lib/common.hlsli"]


def test_including_folder_is_searched_before_include_dirs(tree, tmp_path):
    tree("src/x.hlsli", "near\n")
    tree("inc/x.hlsli", "far\n")
    tree("src/main.hlsl", '#include "x.hlsli"\n')
    r, _ = pp_file(tmp_path, "src/main.hlsl", include_dirs=["inc"])
    assert r is not None and words(r.text) == "near"


def test_include_guard_and_pragma_once(tree, tmp_path):
    tree("guarded.hlsli", "// header\n#ifndef G_H\n#define G_H\ng\n#endif\n")
    tree("once.hlsli", "#pragma once\no\n")
    tree("main.hlsl", '#include "guarded.hlsli"\n#include "guarded.hlsli"\n'
                      '#include "once.hlsli"\n#include "once.hlsli"\nend\n')
    r, diags = pp_file(tmp_path, "main.hlsl")
    assert r is not None and not diags.items
    assert words(r.text) == "g o end"


def test_guarded_mutual_includes_are_not_a_cycle(tree, tmp_path):
    tree("a.hlsli", '#ifndef A_H\n#define A_H\n#include "b.hlsli"\na\n#endif\n')
    tree("b.hlsli", '#ifndef B_H\n#define B_H\n#include "a.hlsli"\nb\n#endif\n')
    tree("main.hlsl", '#include "a.hlsli"\n')
    r, diags = pp_file(tmp_path, "main.hlsl")
    assert r is not None and not diags.items
    assert words(r.text) == "b a"


def test_include_cycle_names_the_cycle(tree, tmp_path):
    tree("a.hlsl", '#include "b.hlsl"\nfloat x;\n')
    tree("b.hlsl", '\n#include "a.hlsl"\n')
    r, diags = pp_file(tmp_path, "a.hlsl")
    assert r is None
    assert diags.render() == (
        'b.hlsl:2:10: error: include cycle: a.hlsl -> b.hlsl -> a.hlsl\n'
        '#include "a.hlsl"\n         ^~~~~~~~')


def test_include_self(tree, tmp_path):
    tree("self.hlsl", '#include "self.hlsl"\n')
    _, diags = pp_file(tmp_path, "self.hlsl")
    assert diags.render().startswith("self.hlsl:1:10: error: include cycle: self.hlsl -> self.hlsl")


SECRET = "TOPSECRET_7f3a9c"


def test_include_outside_the_tree_is_refused_without_echo(tree, tmp_path, monkeypatch):
    tree("outside/secret.hlsli", f"static const float {SECRET} = 1.0f;\n")
    tree("proj/main.hlsl", '#include "../outside/secret.hlsli"\n')
    monkeypatch.chdir(tmp_path / "proj")
    r, diags = pp('#include "../outside/secret.hlsli"\n', "main.hlsl", cwd=tmp_path / "proj")
    assert r is not None and diags.error_count == 1
    text = diags.render()
    assert text == (
        "main.hlsl:1:10: error: #include '../outside/secret.hlsli' refused: it is outside the "
        "including file's folder, the -I folders and the working directory (use "
        "--allow-any-include to permit it)\n"
        '#include "../outside/secret.hlsli"\n         ^' + "~" * 24)
    assert SECRET not in text and SECRET not in r.text
    allowed = ok('#include "../outside/secret.hlsli"\n', path="main.hlsl",
                 cwd=tmp_path / "proj", allow_any_include=True)
    assert SECRET in allowed.text


def test_absolute_and_symlinked_includes_are_refused(tree, tmp_path):
    assert "refused" in errors('#include "/etc/passwd"\n', cwd=tmp_path)
    tree("outside/s.hlsli", f"{SECRET}\n")
    (tmp_path / "proj").mkdir()
    (tmp_path / "proj" / "link.hlsli").symlink_to(tmp_path / "outside" / "s.hlsli")
    (tmp_path / "proj" / "main.hlsl").write_text('#include "link.hlsli"\n')
    r, diags = pp('#include "link.hlsli"\n', str(tmp_path / "proj" / "main.hlsl"),
                  cwd=tmp_path / "proj")
    assert "refused" in diags.render() and SECRET not in diags.render()


def test_include_dir_allows_its_tree(tree, tmp_path):
    lib = tmp_path / "elsewhere" / "lib"
    tree("elsewhere/lib/util.hlsli", "util\n")
    tree("src/main.hlsl", '#include "util.hlsli"\n')
    r, diags = pp('#include "util.hlsli"\n', "main.hlsl", cwd=tmp_path / "src",
                  include_dirs=[str(lib)])
    assert r is not None and not diags.items, diags.render()
    assert words(r.text) == "util"


def test_missing_include_matches_corpus(tree, tmp_path):
    assert errors('\n#include "NoSuchFile.hlsli"\n', cwd=tmp_path) == (
        "t.hlsl:2:10: error: cannot find include file 'NoSuchFile.hlsli'\n"
        '#include "NoSuchFile.hlsli"\n         ^~~~~~~~~~~~~~~~~~')
    assert 'expected "FILENAME" or <FILENAME>' in errors("#include\n", cwd=tmp_path)


def test_include_a_directory_or_binary_file(tree, tmp_path):
    (tmp_path / "dir").mkdir()
    assert "cannot find include file 'dir'" in errors('#include "dir"\n', cwd=tmp_path)
    (tmp_path / "bin.hlsli").write_bytes(b"a\n\x00\x01")
    assert errors('#include "bin.hlsli"\n', cwd=tmp_path) == (
        "t.hlsl:1:10: error: cannot include 'bin.hlsli': file looks binary (contains a NUL "
        "byte) (line 2, column 1)\n#include \"bin.hlsli\"\n         ^~~~~~~~~~~")


def test_include_through_a_macro(tree, tmp_path):
    tree("m.hlsli", "m\n")
    assert words(ok('#define HDR "m.hlsli"\n#include HDR\n', cwd=tmp_path).text) == "m"


def test_deep_include_chain_is_bounded(tree, tmp_path):
    for i in range(100):
        tree(f"d{i}.hlsli", f'#include "d{i + 1}.hlsli"\n')
    tree("d100.hlsli", "bottom\n")
    with _no_hang():
        _, diags = pp('#include "d0.hlsli"\n', cwd=tmp_path)
    assert "#include nested more than 64 deep" in diags.render()


def test_unterminated_comment_in_include(tree, tmp_path):
    tree("c.hlsli", "int a;\n  /* open\n")
    assert errors('#include "c.hlsli"\n', cwd=tmp_path).startswith(
        "c.hlsli:2:3: error: unterminated /* comment")


# --- hostile expansion -------------------------------------------------------------------------


@contextlib.contextmanager
def _no_hang(seconds: float = 60.0):
    """Fail instead of hanging the suite when a limit stops working.  Not a speed claim (the
    cases below take 0.01-0.6 s on an idle machine, several times that on a loaded one):
    what shows the work is bounded is the limit's own error, which each test pins."""

    def expired(signum, frame):
        raise AssertionError(f"still running after {seconds:.0f} s: a limit did not stop it")

    previous = signal.signal(signal.SIGALRM, expired)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def _limited_error(src: str) -> str:
    with _no_hang():
        _, diags = pp(src)
    assert diags.error_count, "expected an error"
    return diags.render()


def test_exponential_object_macros_are_capped():
    lines = ["#define A0 x x"] + [f"#define A{i} A{i - 1} A{i - 1}" for i in range(1, 41)]
    text = _limited_error("\n".join(lines) + "\nfloat4 main() { return A40; }\n")
    assert text.startswith(
        f"t.hlsl:42:24: error: expansion of macro 'A40' exceeds the limit of "
        f"{MAX_EXPANDED_TOKENS} tokens\n")


def test_exponential_function_macros_are_capped():
    src = "#define D(x) x x x x\n" + "D(" * 12 + "1" + ")" * 12 + "\n"
    assert "expansion of macro 'D' exceeds the limit" in _limited_error(src)


def test_exponential_paste_length_is_capped():
    # Each level doubles one token's length: few tokens, many characters.
    src = ("#define CAT(a, b) a##b\n#define XX(a) CAT(a, a)\n" + "XX(" * 40 + "q" + ")" * 40
           + "\n")
    assert "expansion of macro 'XX' exceeds the limit of 16 MB" in _limited_error(src)


def test_deep_macro_argument_nesting_is_bounded():
    src = "#define F(x) x\n" + "F(" * 5000 + "1" + ")" * 5000 + "\n"
    assert "nested more than" in _limited_error(src)


def test_deep_if_expression_is_bounded():
    deep = "#if " + "(" * 5000 + "1" + ")" * 5000 + "\n#endif\n"
    assert "nested more than" in _limited_error(deep)
    assert "nested more than" in _limited_error("#if " + "- " * 5000 + "1\n#endif\n")


def test_many_unclosed_parentheses_in_a_call():
    src = "#define F(x) x\nF(" + "(" * 5000 + "\n"
    assert "unterminated argument list invoking macro 'F'" in _limited_error(src)


def test_output_size_is_capped(tree, tmp_path):
    tree("big.hlsli", "float a;\n" * 80_000)  # 720 KB, no guard
    with _no_hang():
        _, diags = pp('#include "big.hlsli"\n' * 25, cwd=tmp_path)
    assert diags.render().startswith("t.hlsl:24:1: error: preprocessed output exceeds 16 MB")


_PIECES = ["#define ", "#if ", "#elif ", "#else", "#endif", "#ifdef ", "#undef ", "#include ",
           "#line ", "#pragma ", "#error ", "A", "B", "F", "(", ")", ",", "x", " ", "\n", "/*",
           "*/", "//", '"', "'", "\\\n", "\\", "1", "0", "+", "/", "%", "##", "#", "defined",
           "...", "__VA_ARGS__", "<", ">", "?", ":", "-", "0x", "pack_matrix(row_major)", "once"]


@settings(max_examples=300)
@given(st.lists(st.sampled_from(_PIECES), max_size=40).map("".join))
def test_arbitrary_directive_soup_never_escapes(tmp_path_factory, text):
    """Whatever the input: a result or a CompileError, every diagnostic positioned, and every
    output offset mapped."""
    result, diags = pp(text, cwd=tmp_path_factory.getbasetemp())
    for d in diags.items:
        assert d.span is not None and d.span.line >= 1 and d.span.col >= 1, d.message
        d.render()
    if result is not None:
        for i in range(len(result.text) + 1):
            result.origin.span(i)


# --- performance -------------------------------------------------------------------------------

_LIGHTING = """\
#define MaxLights 16

struct Light
{
    float3 Strength;
    float FalloffStart; // point/spot light only
    float3 Direction;   // directional/spot light only
    float FalloffEnd;   // point/spot light only
    float3 Position;    // point light only
    float SpotPower;    // spot light only
};

struct Material
{
    float4 DiffuseAlbedo;
    float3 FresnelR0;
    float Shininess;
};

float CalcAttenuation(float d, float falloffStart, float falloffEnd)
{
    // Linear falloff.
    return saturate((falloffEnd - d) / (falloffEnd - falloffStart));
}

// Schlick gives an approximation to Fresnel reflectance.
float3 SchlickFresnel(float3 R0, float3 normal, float3 lightVec)
{
    float cosIncidentAngle = saturate(dot(normal, lightVec));
    float f0 = 1.0f - cosIncidentAngle;
    float3 reflectPercent = R0 + (1.0f - R0) * (f0 * f0 * f0 * f0 * f0);
    return reflectPercent;
}
"""

_DEFAULT_HEAD = """\
// Defaults for number of lights.
#ifndef NUM_DIR_LIGHTS
    #define NUM_DIR_LIGHTS 3
#endif
#ifndef NUM_POINT_LIGHTS
    #define NUM_POINT_LIGHTS 0
#endif
#include "LightingUtil.hlsl"

cbuffer cbPass : register(b1)
{
    float4x4 gView;
    float3 gEyePosW;
    float cbPerObjectPad1;
    /* Indices [0, NUM_DIR_LIGHTS) are directional lights;
       the rest are point and spot lights. */
    Light gLights[MaxLights];
};
"""


def _reference_sized_shader(functions: int = 32) -> str:
    body = []
    for i in range(functions):
        body.append(f"""\
float3 Shade{i}(Light L, Material mat, float3 normal, float3 toEye)
{{
    // Scale light down by Lambert's cosine law.
    float ndotl = max(dot(-L.Direction, normal), 0.0f);
    float3 lightStrength = L.Strength * ndotl * NUM_DIR_LIGHTS;
    return lightStrength * SchlickFresnel(mat.FresnelR0, normal, -L.Direction);
}}
""")
    return _DEFAULT_HEAD + "\n".join(body)


def _work(run) -> int:
    """The calls (Python functions and C builtins) the preprocessor's own code makes while
    `run()` runs: a count of work that does not depend on the machine's speed or load.  (It
    cannot see inside one C call, such as a regex search: a quadratic hidden there would need
    the benchmark, `hlslc bench frontend`, which times this stage on the reference shader.)"""
    folder = str(Path(preprocess.__code__.co_filename).parent)
    count = 0

    def profile(frame, event, arg):
        nonlocal count
        if event in ("call", "c_call") and frame.f_code.co_filename.startswith(folder):
            count += 1

    sys.setprofile(profile)
    try:
        run()
    finally:
        sys.setprofile(None)
    return count


def test_preprocessing_work_grows_linearly_with_the_shader(tree, tmp_path):
    """Speed is measured by `hlslc bench frontend`; what a test can pin is the complexity: four
    times the functions cost at most four times the work (a per-line rescan of the text or of
    the macro table would make it about sixteen)."""
    tree("LightingUtil.hlsl", _LIGHTING)
    work = {}
    for n in (32, 128):
        src = _reference_sized_shader(n)
        tree("Default.hlsl", src)
        r, diags = pp_file(tmp_path, "Default.hlsl")  # warm: caches and regexes compiled
        assert r is not None and not diags.items
        assert "NUM_DIR_LIGHTS" not in r.text and r.text.count("* 3;") == n
        work[n] = _work(lambda: pp_file(tmp_path, "Default.hlsl"))
    assert work[32] > 1000  # the counter sees the preprocessor at all
    assert work[128] <= 4.0 * work[32], work
    assert work[128] >= 3.0 * work[32], work  # most of the work is per line, none is skipped
