"""Property tests of the front end (hypothesis).

1. Robustness: random typed expressions (well-typed or not), random token soups and random
   text either compile or raise `CompileError`, whose every error has a span; no other
   exception ever escapes `compile_source`.
2. Well-typed expressions built from a small typing discipline we are sure of (float vectors
   of one size, swizzles, splats, a few intrinsics, `mul(v, M)`) always compile, and dumping
   the IR twice gives the same text.
3. Determinism across processes: the `--target ir` dump of corpus programs and the reference
   shader is byte-identical under PYTHONHASHSEED=0, 1 and 2.
"""

from __future__ import annotations

import os
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hlslc.compiler import Options, compile_source
from hlslc.diagnostics import ERROR, CompileError

ROOT = Path(__file__).resolve().parent.parent
CORPUS_OK = ROOT / "tests" / "corpus" / "ok"

# Variables the generated expressions may read, by HLSL type; all are cbuffer members.
VARS = {
    "float": ["gF", "gG"],
    "float2": ["gF2"],
    "float3": ["gF3", "gN3"],
    "float4": ["gF4"],
    "int": ["gI"],
    "int3": ["gI3"],
    "uint": ["gU"],
    "bool": ["gB"],
    "float3x3": ["gM3"],
    "float4x4": ["gM4"],
    "float4x3": ["gM43"],
}
CBUFFER = "cbuffer cbProps : register(b0)\n{\n" + "".join(
    f"    {t} {n};\n" for t, names in VARS.items() for n in names) + "};\n"

FAST = settings(max_examples=150, suppress_health_check=[HealthCheck.too_slow], deadline=None)


def program(body_type: str, expr: str) -> str:
    return (CBUFFER + "float4 main() : SV_Target\n{\n"
            f"    {body_type} r = {expr};\n    return 1.0f;\n}}\n")


def compile_or_diagnose(text: str, entry: str | None = "main") -> str | None:
    """Compile `text`; return the IR dump, or None after checking the CompileError is sane."""
    from hlslc.ir.printer import dump

    options = Options(entry=entry, profile="ps_5_0" if entry else None)
    try:
        compiled = compile_source(text, "gen.hlsl", options)
    except CompileError as exc:
        errors = [d for d in exc.diagnostics if d.severity == ERROR]
        assert errors, "CompileError without an error diagnostic"
        for d in errors:
            assert d.span is not None, f"error without a span: {d.message}"
            d.render()  # rendering must not fail either
        return None
    return dump(compiled.module)


# --- loosely typed expressions: anything may happen but a crash ---------------------------------

ANY_TYPE = st.sampled_from(sorted(VARS))
UNARY = st.sampled_from(["-", "!", "~", "+"])
BINARY = st.sampled_from(["+", "-", "*", "/", "%", "<", ">", "<=", ">=", "==", "!=", "&&", "||",
                          "&", "|", "^", "<<", ">>"])
SWIZZLES = st.sampled_from(["x", "y", "z", "w", "xy", "yx", "xyz", "zyx", "xyzw", "xxxx", "rgb",
                            "rg", "xg", "q", "xyzwx"])
INTRINSICS = st.sampled_from([
    ("dot", 2), ("cross", 2), ("normalize", 1), ("length", 1), ("saturate", 1), ("abs", 1),
    ("lerp", 3), ("clamp", 3), ("max", 2), ("min", 2), ("pow", 2), ("mul", 2), ("sqrt", 1),
    ("transpose", 1), ("determinant", 1), ("step", 2), ("smoothstep", 3), ("any", 1),
    ("all", 1), ("reflect", 2), ("frac", 1), ("fmod", 2), ("atan2", 2), ("mad", 3),
])
CTORS = st.sampled_from(["float", "float2", "float3", "float4", "int3", "bool2", "float3x3",
                         "uint", "half2"])
LITERALS = st.sampled_from(["0", "1", "2.5f", "0x10", "3u", "true", "false", "1e-3", ".5h",
                            "1e999", "0.0"])


def loose_expr(depth: int = 3) -> st.SearchStrategy[str]:
    leaf = st.one_of(ANY_TYPE.flatmap(lambda t: st.sampled_from(VARS[t])), LITERALS)
    if depth == 0:
        return leaf
    sub = st.deferred(lambda: loose_expr(depth - 1))
    return st.one_of(
        leaf,
        st.tuples(UNARY, sub).map(lambda p: f"{p[0]}({p[1]})"),
        st.tuples(sub, BINARY, sub).map(lambda p: f"({p[0]} {p[1]} {p[2]})"),
        st.tuples(sub, SWIZZLES).map(lambda p: f"({p[0]}).{p[1]}"),
        st.tuples(sub, sub, sub).map(lambda p: f"({p[0]} ? {p[1]} : {p[2]})"),
        st.tuples(CTORS, st.lists(sub, min_size=1, max_size=4)).map(
            lambda p: f"{p[0]}({', '.join(p[1])})"),
        st.tuples(CTORS, sub).map(lambda p: f"(({p[0]}){p[1]})"),
        st.tuples(INTRINSICS, st.lists(sub, min_size=1, max_size=4)).map(
            lambda p: f"{p[0][0]}({', '.join(p[1])})"),
        st.tuples(sub, st.sampled_from(["0", "1", "3", "gI", "4"])).map(
            lambda p: f"({p[0]})[{p[1]}]"),
    )


@FAST
@given(t=ANY_TYPE, expr=loose_expr())
def test_loose_expressions_compile_or_diagnose(t, expr):
    compile_or_diagnose(program(t, expr))


# --- well-typed float expressions: they must compile -------------------------------------------

FLOAT_VARS = {1: ["gF", "gG"], 2: ["gF2"], 3: ["gF3", "gN3"], 4: ["gF4"]}
COMPONENTS = "xyzw"


def typed_expr(n: int, depth: int = 3) -> st.SearchStrategy[str]:
    """An expression of HLSL type floatN (N == 1: float) using only unambiguous rules."""
    name = "float" if n == 1 else f"float{n}"
    leaves = [st.sampled_from(FLOAT_VARS[n]), st.sampled_from(["1.0f", "0.5f", "2.0f"]).map(
        lambda lit: lit if n == 1 else f"{name}({', '.join([lit] * n)})")]
    # a swizzle of any vector at least as long as the components it names
    longer = [v for k, vs in FLOAT_VARS.items() if k >= 2 for v in vs]
    leaves.append(st.sampled_from(longer).flatmap(
        lambda v: st.lists(st.sampled_from(COMPONENTS[: _size(v)]), min_size=n, max_size=n).map(
            lambda cs: f"{v}.{''.join(cs)}")))
    leaf = st.one_of(*leaves)
    if depth == 0:
        return leaf
    same = st.deferred(lambda: typed_expr(n, depth - 1))
    scalar = st.deferred(lambda: typed_expr(1, depth - 1))
    options = [
        leaf,
        st.tuples(same, st.sampled_from(["+", "-", "*"]), same).map(
            lambda p: f"({p[0]} {p[1]} {p[2]})"),
        same.map(lambda e: f"-({e})"),
        same.map(lambda e: f"saturate({e})"),
        st.tuples(same, same, same).map(lambda p: f"lerp({p[0]}, {p[1]}, {p[2]})"),
        st.tuples(same, scalar).map(lambda p: f"({p[0]} * {p[1]})"),  # scalar splat
        st.tuples(scalar, same, same).map(lambda p: f"({p[0]} > 0.5f ? {p[1]} : {p[2]})"),
    ]
    if n == 1:
        vec = st.deferred(lambda: typed_expr(3, depth - 1))
        options += [
            st.tuples(vec, vec).map(lambda p: f"dot({p[0]}, {p[1]})"),
            vec.map(lambda e: f"length({e})"),
            same.map(lambda e: f"abs({e})"),
        ]
    if n == 3:
        options += [
            st.tuples(same, same).map(lambda p: f"cross({p[0]}, {p[1]})"),
            same.map(lambda e: f"normalize({e})"),
            same.map(lambda e: f"mul({e}, gM3)"),
            st.deferred(lambda: typed_expr(4, depth - 1)).map(lambda e: f"mul({e}, gM43)"),
        ]
    if n == 4:
        options += [
            same.map(lambda e: f"mul({e}, gM4)"),
            st.tuples(st.deferred(lambda: typed_expr(3, depth - 1)), scalar).map(
                lambda p: f"float4({p[0]}, {p[1]})"),
        ]
    return st.one_of(*options)


def _size(var: str) -> int:
    for k, vs in FLOAT_VARS.items():
        if var in vs:
            return k
    raise KeyError(var)


@settings(max_examples=80, suppress_health_check=[HealthCheck.too_slow], deadline=None)
@given(data=st.data())
def test_well_typed_expressions_compile_deterministically(data):
    n = data.draw(st.sampled_from([1, 2, 3, 4]), label="size")
    expr = data.draw(typed_expr(n), label="expr")
    t = "float" if n == 1 else f"float{n}"
    text = program(t, expr)
    first = compile_or_diagnose(text)
    assert first is not None, f"well-typed program was rejected:\n{text}\n{_errors(text)}"
    assert compile_or_diagnose(text) == first


def _errors(text: str) -> str:
    try:
        compile_source(text, "gen.hlsl", Options(entry="main", profile="ps_5_0"))
    except CompileError as exc:
        return str(exc)
    return ""


# --- token soup and raw text ------------------------------------------------------------------

TOKENS = [
    "float", "float3", "float4x4", "int", "uint", "bool", "half", "void", "struct", "cbuffer",
    "static", "const", "in", "out", "inout", "row_major", "return", "if", "else", "for", "while",
    "do", "break", "continue", "discard", "true", "false", "register", "packoffset", "Texture2D",
    "main", "x", "y", "S", "gF", "mul", "dot", "saturate", "(", ")", "{", "}", "[", "]", ";",
    ",", ".", ":", "?", "=", "+=", "<<=", "++", "--", "+", "-", "*", "/", "%", "<", ">", "==",
    "&&", "||", "!", "~", "&", "|", "^", "0", "1", "2.5f", "0x1F", "1e999", "3u", ".xyz",
    "SV_Target", "POSITION", "b0", "c1.y", "[unroll]", "\n#define M(a) a a\n", "\n#if 1\n",
    "\n#endif\n", "\n#else\n", "/*", "*/", "//", "\n", '"', "'", "#", "\\", "@", "$",
]


@FAST
@given(st.lists(st.sampled_from(TOKENS), max_size=60))
def test_token_soup_compiles_or_diagnoses(tokens):
    compile_or_diagnose(" ".join(tokens), entry=None)


@FAST
@given(st.lists(st.sampled_from(TOKENS), max_size=40))
def test_token_soup_inside_a_function(tokens):
    text = "float4 main() : SV_Target\n{\n" + " ".join(tokens) + "\n    return 1.0f;\n}\n"
    compile_or_diagnose(text)


@settings(max_examples=100, deadline=None)
@given(st.text(max_size=200))
def test_random_text_compiles_or_diagnoses(text):
    compile_or_diagnose(text, entry=None)


# --- determinism across processes -------------------------------------------------------------

DETERMINISM_CASES = [
    ("tests/corpus/ok/luna_lighting.hlsl", None),
    ("tests/corpus/ok/overloads.hlsl", None),
    ("tests/corpus/ok/struct_init_list.hlsl", None),
    ("tests/corpus/ok/pragma_pack_matrix.hlsl", None),
    ("tests/corpus/ok/intrinsics_misc.hlsl", None),
    ("reference/Default.hlsl", ["-E", "PS", "-T", "ps_5_0"]),
    ("reference/Default.hlsl", ["-E", "VS", "-T", "vs_5_0", "-D", "NUM_POINT_LIGHTS=2"]),
]


def _args_of(path: Path) -> list[str]:
    first = path.read_text(encoding="utf-8").split("\n", 1)[0]
    return shlex.split(first.removeprefix("// ARGS:"))


@pytest.mark.parametrize("rel,args", DETERMINISM_CASES, ids=lambda v: str(v))
def test_ir_dump_is_identical_across_hash_seeds(rel, args):
    path = ROOT / rel
    if not path.exists():
        pytest.fail(f"{rel} is missing")
    args = args if args is not None else _args_of(path)
    outputs = []
    for seed in ("0", "1", "2"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        proc = subprocess.run(
            [sys.executable, "-m", "hlslc", "compile", path.name, *args, "--target", "ir"],
            cwd=path.parent, env=env, capture_output=True, timeout=60,
        )
        assert proc.returncode == 0, proc.stderr.decode()
        outputs.append(proc.stdout)
    assert outputs[0], "empty IR dump"
    assert outputs[0] == outputs[1] == outputs[2]
