"""Generated names cannot collide with HLSL names: the namer, and programs built from hostile
identifiers run on both backends.

Every name the GLSL backend introduces -- the compute wrapper's buffers, lane index and
locals, the stage interface's varyings, loop flags, the discard flag -- is drawn from the
module namer (`glsl_names.Namer.generated`), while HLSL names go through `Namer.fresh`.  The
property test builds programs whose identifiers are GLSL keywords, GLSL built-in functions
and types, and the backend's own generated names, and checks the results on NumPy and on GL
against a float64 oracle of the template, written here by hand.
"""

from __future__ import annotations

import ast
import pathlib

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hlslc.back.glsl_names import GENERATED_PREFIX, Namer, is_reserved
from hlslc.compiler import Options, compile_source
from hlslc.diagnostics import CompileError

# GLSL words that are not HLSL keywords, GLSL built-ins, and our own generated names.
GLSL_WORDS = """input output filter smooth common active partition flat varying attribute layout
subroutine lowp mediump highp precision coherent readonly writeonly restrict invariant superp
goto sizeof cast using union main vec3 mat4 uvec4 ivec2 bvec3 dmat2 sampler2D image2D
atomic_uint fvec2 hvec3""".split()
GLSL_BUILTINS = """texture mix fract mod inversesqrt dFdx equal lessThan floatBitsToUint
uintBitsToFloat atomicAdd barrier imageLoad textureLod packHalf2x16 roundEven
matrixCompMult""".split()
OURS = """in_words out_words out_words2 out_words4 LaneInputs LaneOutputs LaneOutputs4
lane_count lane quads ret arg_a arg_P0 result loop_first discarded discard_result
v_TEXCOORD0 out_Target0 hlslc_lane hlsl_max cbPass_regs Globals_block""".split()


def _accepted(name: str) -> bool:
    """Whether the HLSL front end takes `name` as an identifier (some GLSL words are HLSL
    keywords too, e.g. `sample`; those cannot appear in a program at all)."""
    try:
        compile_source(f"float {name}(float x) {{ float y = x; return y; }}", "t.hlsl",
                       Options())
    except CompileError:
        return False
    return True


POOL = [n for n in dict.fromkeys(GLSL_WORDS + GLSL_BUILTINS + OURS) if _accepted(n)]

TEMPLATE = """
struct {S} {{ float {F0}; float {F1}; }};
static float {G} = 2;
float {H}(float {P0}, {S} {P1})
{{
    float {L0} = {P0} * {G} + {P1}.{F0};
    for (int {L1} = 0; {L1} < 2; {L1}++)
        {L0} += {P1}.{F1};
    return {L0};
}}
float {E}(float {P2}, float {P3}, out float {P4})
{{
    {S} {L2} = {{ {P3}, {P2} }};
    {P4} = {H}({P2}, {L2});
    if ({P2} < 0)
        discard;
    return {P4} + {G};
}}
"""
SLOTS = ["S", "F0", "F1", "G", "H", "P0", "P1", "L0", "L1", "E", "P2", "P3", "P4", "L2"]


def oracle(p2: np.ndarray, p3: np.ndarray):
    """The template by hand, in float64: H(p0, s) = 2 p0 + s.F0 + 2 s.F1 with s = (p3, p2)."""
    p2, p3 = p2.astype(np.float64), p3.astype(np.float64)
    out = 2 * p2 + p3 + 2 * p2
    return out + 2, out, p2 < 0


# Small multiples of 1/4: every intermediate is exact in float32, so results compare exactly.
P2 = np.array([1.5, -2.0, 0.25, 3.0, -0.5, 0.0], np.float32)
P3 = np.array([0.5, 1.0, -4.0, 2.25, 8.0, -1.0], np.float32)


def names():
    # The out parameter may not be called `discarded` in a function that discards: the
    # contract refuses that (tested below).
    return st.permutations(POOL).map(lambda p: dict(zip(SLOTS, p, strict=False))).filter(
        lambda d: d["P4"] != "discarded")


def _check(backend: str, slots: dict[str, str]) -> None:
    module = compile_source(TEMPLATE.format(**slots), "t.hlsl", Options()).module
    if backend == "gl":
        from hlslc.run.gl import load_function
    else:
        from hlslc.run.np import load_function
    out = load_function(module, slots["E"])({slots["P2"]: P2, slots["P3"]: P3})
    want_ret, want_p4, want_discard = oracle(P2, P3)
    np.testing.assert_array_equal(out["discarded"], want_discard)
    keep = ~want_discard
    np.testing.assert_array_equal(out["return"][keep], want_ret[keep])
    np.testing.assert_array_equal(out[slots["P4"]][keep], want_p4[keep])


def test_pool_holds_every_kind_of_hostile_name():
    for name in ("input", "textureLod", "mix", "main", "vec3", "in_words", "lane_count",
                 "discarded", "loop_first", "out_Target0"):
        assert name in POOL, name
    assert len(POOL) >= len(SLOTS)


@settings(max_examples=30)
@given(names())
def test_hostile_names_numpy(slots):
    _check("numpy", slots)


@pytest.mark.gl
@settings(max_examples=30)
@given(names())
def test_hostile_names_gl(slots):
    _check("gl", slots)


@pytest.mark.gl
def test_static_named_like_the_wrappers_buffer():
    """Issue 8's example: `static float in_words = 2;` was rejected by the driver."""
    from hlslc.run.gl import load_function

    src = ("static float in_words = 2;\n"
           "float lane_count(float lane) { return lane * in_words; }\n"
           "float f(float quads, float ret) { float arg_quads = lane_count(quads); "
           "return arg_quads + ret; }\n")
    module = compile_source(src, "t.hlsl", Options()).module
    a = np.array([1.0, -2.0, 3.5], np.float32)
    b = np.array([0.5, 0.25, -1.0], np.float32)
    out = load_function(module, "f")({"quads": a, "ret": b})
    np.testing.assert_array_equal(out["return"], a * 2 + b)


def test_namer_keeps_generated_and_user_names_apart():
    n = Namer()
    assert n.fresh("lane") == "lane"
    assert n.generated("lane") == f"{GENERATED_PREFIX}lane"  # taken by the HLSL name
    assert n.generated("in_words") == "in_words"  # free: kept readable
    assert n.fresh("in_words") == "in_words_"  # a user name never takes a generated one
    assert n.fresh(f"{GENERATED_PREFIX}x") == f"u_{GENERATED_PREFIX}x"  # reserved space
    assert n.fresh("gl_x") == "u_gl_x"
    assert n.generated("main") == f"{GENERATED_PREFIX}main"  # GLSL reserved
    assert n.renames == {"in_words": "in_words_", f"{GENERATED_PREFIX}x": f"u_{GENERATED_PREFIX}x",
                         "gl_x": "u_gl_x"}
    assert is_reserved(f"{GENERATED_PREFIX}lane") and is_reserved("hlsl_max")


def _imports(path: pathlib.Path) -> set[str]:
    tree = ast.parse(path.read_text())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            out.add(node.module)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
    return out


def test_backend_imports_go_one_way():
    """compute wrapper -> writer -> stage interface; the runtime writes no GLSL."""
    back = pathlib.Path(__file__).resolve().parents[1] / "hlslc" / "back"
    assert "hlslc.back.glsl" not in _imports(back / "glsl_stage.py")
    assert "hlslc.back.glsl_compute" not in _imports(back / "glsl.py")
    run_gl = back.parent / "run" / "gl.py"
    text = run_gl.read_text()
    assert "layout(" not in text and "void main" not in text and "gl_Global" not in text


def test_stage_interface_names_yield_to_hlsl_names(tmp_path, need_tool):
    """A PS whose own names are the interface's generated ones (`v_TEXCOORD0`,
    `out_Target0`, `result`) still validates: the generated names step aside."""
    import subprocess

    from hlslc.back.glsl import emit_glsl

    glslang = need_tool("glslangValidator")
    src = ("static float out_Target0 = 0.5;\n"
           "float4 result(float2 v_TEXCOORD0) { return float4(v_TEXCOORD0, out_Target0, 1); }\n"
           "float4 PS(float2 v_TEXCOORD0 : TEXCOORD0) : SV_Target "
           "{ return result(v_TEXCOORD0); }\n")
    module = compile_source(src, "t.hlsl", Options(entry="PS", profile="ps_5_0")).module
    shader = emit_glsl(module)
    (sem_in, loc_in, name_in, _), = shader.inputs
    (sem_out, loc_out, name_out, _), = shader.outputs
    assert (sem_in, loc_in, sem_out, loc_out) == ("TEXCOORD0", 0, "SV_Target0", 0)
    assert name_in == f"{GENERATED_PREFIX}v_TEXCOORD0"
    assert name_out == f"{GENERATED_PREFIX}out_Target0"
    f = tmp_path / "s.frag"
    f.write_text(shader.source)
    r = subprocess.run([glslang, "-S", "frag", str(f)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + shader.source
