"""The table-driven parser (front/_tables.py run by front/lexer.py and front/lalr.py) against
Lark running grammar.lark itself: same trees (spans included), same diagnostics.

Lark is the independent implementation here: the tables are generated from Lark's analysis,
but the lexer, the LALR driver and the child shaping are ours, so every difference between
the two paths is a bug in ours (or stale tables, which the first tests catch: they compare
the committed tables with what the installed Lark computes, whatever its version).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hlslc.diagnostics import CompileError, Diagnostics
from hlslc.front import _tables, gen_tables
from hlslc.front import parser as P
from hlslc.record import Record
from hlslc.source import OriginMap, SourceFile

ROOT = Path(__file__).resolve().parent.parent


_BUILT: dict = {}


def _built() -> dict:
    """Lark's analysis of grammar.lark now (once per session: it takes a second)."""
    if not _BUILT:
        _BUILT.update(gen_tables.build())
    return _BUILT


def test_committed_tables_are_up_to_date():
    stale = gen_tables.stale_tables(_tables, _built())
    assert stale == [], f"stale tables {stale}: run python -m hlslc.front.gen_tables"
    committed = gen_tables.OUTPUT_PATH.read_text(encoding="utf-8")
    assert committed.startswith(gen_tables.HEADER)
    assert committed == gen_tables.render(_built())  # and written as gen_tables writes them


def test_tables_do_not_depend_on_the_lark_version_string(monkeypatch):
    import lark

    assert not hasattr(_tables, "LARK_VERSION")
    monkeypatch.setattr(lark, "__version__", "99.0.0")
    assert gen_tables.stale_tables(_tables, gen_tables.build()) == []


def test_a_changed_table_or_grammar_is_reported_by_name():
    changed = type(sys)("changed_tables")
    vars(changed).update({k: v for k, v in vars(_tables).items() if k.isupper()})
    first, *rest = _tables.STATES
    changed.STATES = ((first[0], tuple(c + 1 for c in first[1])), *rest)
    assert gen_tables.stale_tables(changed, _built()) == ["STATES"]
    changed.STATES = _tables.STATES
    changed.EXTRA_TABLE = ()
    assert gen_tables.stale_tables(changed, _built()) == ["EXTRA_TABLE"]
    edited = dict(_built(), GRAMMAR_SHA256=gen_tables.grammar_sha256(b"edited"))
    assert gen_tables.stale_tables(_tables, edited) == ["GRAMMAR_SHA256"]


def test_tables_hash_is_the_grammar_file_hash():
    data = Path(P.GRAMMAR_PATH).read_bytes()
    assert _tables.GRAMMAR_SHA256 == gen_tables.grammar_sha256(data) == P._sha256_hex(data)


# --- comparing the two paths ---------------------------------------------------------------

_LARK = None


def _lark():
    global _LARK
    if _LARK is None:
        _LARK = P.build_lark()
    return _LARK


def _dump(x):
    """A node as nested tuples, spans included (AST equality ignores spans)."""
    if isinstance(x, Record):
        return (type(x).__name__,) + tuple(_dump(getattr(x, f)) for f in type(x)._fields)
    if isinstance(x, SourceFile):
        return x.path
    if isinstance(x, (tuple, list)):
        return tuple(_dump(i) for i in x)
    return x


def _outcome(fn, text: str, origin: OriginMap):
    diags = Diagnostics()
    try:
        tree = fn(text, origin, diags)
    except CompileError as exc:
        return ("error", tuple(d.render() for d in exc.diagnostics),
                tuple(d.render() for d in diags.items))
    return ("ok", _dump(tree), tuple(d.render() for d in diags.items))


def _lark_parse(text, origin, diags):
    return P.parse_with(_lark(), text, origin, diags)


def _both(text: str, origin: OriginMap | None = None):
    if origin is None:
        origin = OriginMap()
        origin.add_copied(0, SourceFile("t.hlsl", text), 0)
    ours = _outcome(P.parse_tables, text, origin)
    lark = _outcome(_lark_parse, text, origin)
    return ours, lark


def _files() -> list[Path]:
    files = sorted((ROOT / "reference").glob("*.hlsl"))
    for sub in ("ok", "errors"):
        files += sorted((ROOT / "tests" / "corpus" / sub).glob("*.hlsl"))
    return files


@pytest.mark.parametrize("path", _files(), ids=lambda p: f"{p.parent.name}/{p.name}")
def test_paths_agree_on_files(path: Path):
    from hlslc.preprocess import preprocess

    raw = path.read_text(encoding="utf-8")
    source = SourceFile(path.name, raw)
    # The raw file (directives and all: mostly an error case) and the preprocessed text.
    ours, lark = _both(raw)
    assert ours == lark
    diags = Diagnostics()
    try:
        pre = preprocess(source, defines={}, undefines=[], include_dirs=[str(path.parent)],
                         allow_any_include=False, cwd=str(path.parent), diags=diags)
    except CompileError:
        return
    ours, lark = _both(pre.text, pre.origin)
    assert ours == lark
    if path.parent.name in ("reference", "ok"):
        assert ours[0] == "ok", ours[1]


def test_paths_agree_on_contextual_tokens():
    # Spots where the state decides the terminal: `>>` closing two template lists, keywords
    # used where they cannot stand, `.5` after a name, and errors the lexer itself reports.
    cases = [
        "vector<vector<float, 2>, 2> v;",
        "matrix<float, 4, 4>> m;",
        "void f() { int a = b >> 1; a >>= 2; a = b >= c; }",
        "void f() { int if = 1; }",
        "float static = 1;",
        "void f() { x = a.5; }",
        "void f() { x = a.y.5; }",
        "void f() { x = 1 2; }",
        "void f() { x = @; }",
        "float x = 1; $",
        "struct S { float a; } s;",
        "cbuffer C : register(b0) { float4x4 m; }",
        "float4 f(float4 p : SV_Position) : SV_Target { return p; }",
        "void f() { for (int i = 0; i < 3; ++i) { if (i) continue; else break; } }",
        "void f() { do x++; while (x < 3); }",
        '[numthreads(8, 8, 1)] void f() {}\n#pragma warning(disable: 1)',
        "void f() { x = (float3)0; y = (float3x3)m; }",
        "typedef float3 V; V v;",
        "float a[] = {1, 2, {3, 4},};",
        "float a = 0x1Fu + 017 + 08;",
        "void f() { return }",
        "void f() {",
        "void f() { x = f(1, 2; }",
        "",
        "   // only a comment\n",
        "/* unterminated",
        '"string" x;',
    ]
    for text in cases:
        ours, lark = _both(text)
        assert ours == lark, text


def test_deep_nesting_is_refused_alike():
    for text in ("void f() { x = " + "(" * 300 + "1" + ")" * 300 + "; }",
                 "void f() { x = " + "- " * 400 + "1; }",
                 "void f() { " + "if (x) " * 400 + "x = 1; }"):
        ours, lark = _both(text)
        assert ours == lark
        assert ours[0] == "error" and "nesting too deep" in ours[1][0]


# --- generated inputs ------------------------------------------------------------------------

_ATOMS = ["a", "b", "x1", "1", "0x10", "2.5", ".5f", "1e3", "true", "s.xyz", "f(a)",
          "float3(1, 2, 3)", "t.Sample(s, uv)", "m[1]"]
_BINOPS = ["+", "-", "*", "/", "%", "<<", ">>", "<", ">", "<=", ">=", "==", "!=", "&", "|",
           "^", "&&", "||"]
_ASSIGNS = ["=", "+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "|=", "^="]


_UNARY = ["-", "!", "~", "++", "--", "+"]
_SHAPES = ("bin", "un", "paren", "cast", "cond", "call", "index", "assign")

# Expression trees as nested tuples (shape, operator, children); rendered by _render.
_TREES = st.recursive(
    st.sampled_from(_ATOMS),
    lambda inner: st.tuples(st.sampled_from(_SHAPES),
                            st.sampled_from(_BINOPS + _UNARY + _ASSIGNS),
                            st.lists(inner, min_size=3, max_size=3)),
    max_leaves=12,
)


def _render(tree) -> str:
    if isinstance(tree, str):
        return tree
    shape, op, (a, b, c) = tree[0], tree[1], [_render(t) for t in tree[2]]
    if shape == "bin":
        return f"{a} {op if op in _BINOPS else '+'} {b}"
    if shape == "un":  # `++` and `--` take a unary operand (no cast): parenthesize
        return f"{op}({a})" if op in ("++", "--") else f"{op if op in _UNARY else '-'} {a}"
    if shape == "paren":
        return f"({a})"
    if shape == "cast":
        return f"(float3){a}"
    if shape == "cond":
        return f"{a} ? {b} : {c}"
    if shape == "call":
        return f"f({a}, {b})"
    if shape == "index":
        return f"a[{a}]"
    return f"(x {op if op in _ASSIGNS else '='} {a})"


@settings(max_examples=300)
@given(_TREES)
def test_paths_agree_on_generated_expressions(tree):
    ours, lark = _both(f"void f()\n{{\n    y = {_render(tree)};\n}}\n")
    assert ours == lark
    assert ours[0] == "ok"


_SOUP = (_ATOMS + _BINOPS + _ASSIGNS + [
    "(", ")", "[", "]", "{", "}", ";", ",", ".", ":", "?", "float", "float3", "int", "void",
    "struct", "S", "if", "else", "for", "while", "do", "return", "break", "cbuffer", "typedef",
    "static", "const", "in", "out", "inout", "register(b0)", "packoffset(c0.x)", "vector",
    "<", ">>", ">>=", "Texture2D", "SamplerState", "#pragma once\n", "// c\n", "/* c */",
    '"s"', "@", "$", "\n", "switch", "case", "discard", "0", "08", "1.", "u",
])


@settings(max_examples=400)
@given(st.lists(st.sampled_from(_SOUP), max_size=25))
def test_paths_agree_on_token_soup(words):
    ours, lark = _both(" ".join(words))
    assert ours == lark


@settings(max_examples=150)
@given(st.lists(st.sampled_from(_SOUP), max_size=12), st.sampled_from(
    ["float4 f(float4 p : SV_Position) : SV_Target { ", "struct S { ", "cbuffer C { ",
     "void f() { for (", "float a[] = { ", "vector<"]))
def test_paths_agree_inside_constructs(words, prefix):
    ours, lark = _both(prefix + " ".join(words))
    assert ours == lark


# --- choosing the path ---------------------------------------------------------------------


def test_default_path_does_not_import_lark():
    code = (
        "import sys\n"
        "from hlslc.diagnostics import Diagnostics\n"
        "from hlslc.front.parser import parse\n"
        "from hlslc.source import OriginMap, SourceFile\n"
        "t = 'float4 f(float4 p : SV_Position) : SV_Target { return p * 2; }'\n"
        "om = OriginMap(); om.add_copied(0, SourceFile('t.hlsl', t), 0)\n"
        "tu = parse(t, om, Diagnostics())\n"
        "assert tu.decls[0].name == 'f'\n"
        "print(sorted(m for m in sys.modules if m == 'lark' or m.startswith('lark.')))\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "HLSLC_PARSER"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=env, check=True, cwd=str(ROOT)).stdout
    assert out.strip() == "[]"


def _small():
    text = "float4 f() { return 1; }"
    om = OriginMap()
    om.add_copied(0, SourceFile("t.hlsl", text), 0)
    return text, om


def test_stale_tables_are_an_error_not_a_switch_to_lark(tmp_path, monkeypatch):
    edited = tmp_path / "grammar.lark"
    edited.write_text(Path(P.GRAMMAR_PATH).read_text(encoding="utf-8") + "\n// edited\n",
                      encoding="utf-8")
    monkeypatch.setattr(P, "GRAMMAR_PATH", str(edited))
    monkeypatch.setattr(P, "_TABLES_FRESH", None)
    monkeypatch.setattr(P, "_LARK", None)
    monkeypatch.delenv("HLSLC_PARSER", raising=False)
    with pytest.raises(P.StaleTables, match="run python -m hlslc.front.gen_tables"):
        P.parse(*_small(), Diagnostics())
    assert P._LARK is None  # Lark was not built behind the user's back
    # HLSLC_PARSER=lark is the one way to run the (edited) grammar without tables
    monkeypatch.setenv("HLSLC_PARSER", "lark")
    assert P.parse(*_small(), Diagnostics()).decls[0].name == "f"


def test_check_command_names_the_stale_tables(monkeypatch, capsys):
    assert gen_tables.main(["--check"]) == 0
    monkeypatch.setattr(gen_tables, "build", lambda: dict(_built(), START_STATE=1))
    assert gen_tables.main(["--check"]) == 1
    assert "START_STATE differ" in capsys.readouterr().err


def test_fresh_tables_are_used_and_env_forces_lark(monkeypatch):
    monkeypatch.setattr(P, "_TABLES_FRESH", None)
    monkeypatch.setattr(P, "_LARK", None)
    monkeypatch.delenv("HLSLC_PARSER", raising=False)
    assert P._fresh_tables() is not None
    P.parse(*_small(), Diagnostics())
    assert P._LARK is None  # the table path needed no Lark object
    monkeypatch.setenv("HLSLC_PARSER", "lark")
    P.parse(*_small(), Diagnostics())
    assert P._LARK is not None
