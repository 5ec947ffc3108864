"""Front-end bugs found by differential testing (issue 8, item 10), one regression test each.

Expected values are worked out by hand from the HLSL rules cited at each test (D3D11 functional
spec for conversions, Microsoft's HLSL reference for `?:` and matrix swizzles), never taken from
our output.  Values are checked on the NumPy backend at float64, on tests/scalar_interp.py (an
independent per-lane IR interpreter) and, in the `gl` tests, on the driver.
"""

from __future__ import annotations

import textwrap

import numpy as np
import pytest

from hlslc.compiler import CompileError, Options, compile_source
from hlslc.ir import nodes as ir
from hlslc.ir.printer import dump
from hlslc.run.np import load_function
from tests.scalar_interp import Interpreter


def compiled(src: str):
    return compile_source(textwrap.dedent(src), "t.hlsl", Options())


def errors(src: str) -> list[str]:
    with pytest.raises(CompileError) as exc:
        compiled(src)
    return [d.render() for d in exc.value.diagnostics if d.severity == "error"]


def warnings(src: str) -> list[str]:
    return [d.message for d in compiled(src).diagnostics.items if d.severity == "warning"]


def run_everywhere(src: str, name: str, inputs: dict, gl: bool = False) -> list[np.ndarray]:
    """The `return` leaf of `name` on NumPy float64, the scalar interpreter, and GL."""
    module = compiled(src).module
    outs = [load_function(module, name, dtype="float64")(inputs)["return"]]
    fn = module.function(name)
    interp = Interpreter(module)
    n = len(next(iter(inputs.values())))
    lanes = [interp.call(fn.sig, [np.asarray(inputs[p.var.name][k]).tolist()
                                  for p in fn.sig.params])[0] for k in range(n)]
    outs.append(np.array(lanes))
    if gl:
        from hlslc.run.gl import load_function as load_gl

        outs.append(load_gl(module, name)(inputs)["return"])
    return outs


# --- `-(-x)` in the IR dump ---------------------------------------------------------------------


def test_printer_keeps_nested_negation_apart():
    # `--a` would read as a decrement; the printer must keep the inner negation parenthesized.
    text = dump(compiled("int4 f(int a) { return int4(-(-a), ~(~a), -(~a), ~(-a)); }").module)
    assert "int4(-(-a), ~~a, -~a, ~-a)" in text
    assert "--" not in text


# --- vector condition, scalar operands ------------------------------------------------------------

SELECT = """
float3 f(float3 a, float3 b) { return (a > b) ? 1.0 : -1.0; }
int2 g(int2 c, int x, int y) { return c ? x : y; }
"""


def test_vector_condition_selects_per_component(on_gl=False):
    # HLSL (SM5) `?:` with a vector condition selects per component; the scalar operands splat
    # to the condition's shape.  a > b is (false, true, false): (-1, 1, -1).
    inputs = {"a": np.array([[1.0, -1.0, 5.0]]), "b": np.array([[2.0, -2.0, 5.0]])}
    for out in run_everywhere(SELECT, "f", inputs, on_gl):
        np.testing.assert_array_equal(out, [[-1.0, 1.0, -1.0]])
    inputs = {"c": np.array([[0, 3], [7, 0]]), "x": np.array([10, 20]), "y": np.array([-1, -2])}
    for out in run_everywhere(SELECT, "g", inputs, on_gl):
        np.testing.assert_array_equal(out, [[-1, 10], [20, -2]])


def test_vector_condition_is_not_truncated():
    assert "implicit truncation of vector type" not in warnings(SELECT)
    ret = compiled(SELECT).module.function("f").body.stmts[-1].value
    assert isinstance(ret, ir.Select) and ret.cond.type.hlsl == "bool3"


def test_struct_typed_conditional_is_an_error():
    src = """
    struct S { float x; };
    S f(bool c, S a, S b) { return c ? a : b; }
    """
    assert errors(src) == [
        "t.hlsl:3:32: error: conditional operator only supports results with numeric scalar, "
        "vector, or matrix types, not 'S'\n"
        "S f(bool c, S a, S b) { return c ? a : b; }\n"
        "                               ^~~~~~~~~"]


# --- constant float -> int conversions saturate (D3D11 functional spec, ftoi / ftou) ----------


@pytest.mark.parametrize("expr, kind, want", [
    ("(int)3e9", "int", 2147483647),
    ("(int)-3e9", "int", -2147483648),
    ("(int)(1.0 / 0.0)", "int", None),  # not folded by the front end: a run-time value
    ("(int)-7.9", "int", -7),
    ("(uint)-5.0", "uint", 0),
    ("(uint)5e9", "uint", 4294967295),
    ("(uint)4294967040.0", "uint", 4294967040),
    ("(uint)-1", "uint", 4294967295),  # int -> uint keeps the bits
])
def test_constant_float_to_int_saturates(expr, kind, want):
    ret = compiled(f"{kind} f() {{ return {expr}; }}").module.function("f").body.stmts[-1].value
    if want is None:
        assert not isinstance(ret, ir.Literal)
    else:
        assert isinstance(ret, ir.Literal) and ret.value == want


def test_constant_remainder_and_division_by_zero_are_errors():
    src = "int f() { return 7 % 0; }\nuint g() { return 7u / 0u; }\n"
    assert errors(src) == [
        "t.hlsl:1:20: error: remainder by zero in a constant expression\n"
        "int f() { return 7 % 0; }\n"
        "                   ^",
        "t.hlsl:2:22: error: division by zero in a constant expression\n"
        "uint g() { return 7u / 0u; }\n"
        "                     ^"]


def test_run_time_division_by_constant_zero_warns():
    assert warnings("int f(int x) { return x % 0; }") == [
        "remainder by zero: D3D defines the result, but it is rarely meant"]


# --- matrix swizzle l-values ------------------------------------------------------------------

MATRIX = """
float3x3 f(float3x3 m) {
    m._m12_m21 = float2(7, 8);
    m._11_33 += 1;
    return m;
}
"""


def test_matrix_swizzle_assignment_writes_each_element(on_gl=False):
    m = np.arange(9.0).reshape(1, 3, 3)
    want = m.copy()
    want[0, 1, 2], want[0, 2, 1] = 7, 8  # _m12 is row 1, column 2 (zero-based)
    want[0, 0, 0] += 1  # _11 and _33 are one-based
    want[0, 2, 2] += 1
    for out in run_everywhere(MATRIX, "f", {"m": m}, on_gl):
        np.testing.assert_array_equal(out, want)


def test_matrix_swizzle_assignment_with_repeated_element_is_an_error():
    src = "float2x2 f(float2x2 m) { m._m01_m01 = float2(1, 2); return m; }"
    assert errors(src) == [
        "t.hlsl:1:28: error: cannot assign to swizzle '_m01_m01': it repeats a component\n"
        "float2x2 f(float2x2 m) { m._m01_m01 = float2(1, 2); return m; }\n"
        "                           ^~~~~~~~"]


def test_matrix_swizzle_of_a_uniform_is_read_only():
    src = "float2x2 gM;\nvoid f() { gM._m00_m11 = float2(1, 2); }"
    assert errors(src) == [
        "t.hlsl:2:12: error: cannot assign to 'gM': uniforms are read-only\n"
        "void f() { gM._m00_m11 = float2(1, 2); }\n"
        "           ^~~~~~~~~~~"]


# --- swizzles of literals (accepted by fxc and dxc; common in shipping shaders) -----------------


def test_swizzled_literals(on_gl=False):
    src = "float3 f(float3 s) { return (1.0.xxx - s) + 2.0.xx.xyy * (0.5).x + (-1.0).xxx; }"
    s = np.array([[0.5, 1.0, -2.0]])
    for out in run_everywhere(src, "f", {"s": s}, on_gl):
        np.testing.assert_array_equal(out, 1.0 - s + np.array([1.0, 1.0, 1.0]) - 1.0)


# A parametrized `gl` mark would reach the numpy variant too (the conftest appends the GL
# fixture to the list the parametrized items share), so the GL runs are separate functions.


@pytest.mark.gl
def test_vector_condition_selects_per_component_on_gl():
    test_vector_condition_selects_per_component(on_gl=True)


@pytest.mark.gl
def test_matrix_swizzle_assignment_writes_each_element_on_gl():
    test_matrix_swizzle_assignment_writes_each_element(on_gl=True)


@pytest.mark.gl
def test_swizzled_literals_on_gl():
    test_swizzled_literals(on_gl=True)


# --- a runaway loop under `hlslc eval --backend numpy` is a user error naming the loop -------

RUNAWAY = """float F(float x) {
    float s = 0;
    for (int i = 0; i < 10; i += 0) { s += x; }
    return s;
}
"""


@pytest.mark.parametrize("varying", [False, True], ids=["uniform-loop", "divergent-loop"])
def test_runaway_loop_is_reported_at_the_loop(tmp_path, capsys, monkeypatch, varying):
    from hlslc.cli import main
    from hlslc.run import np_rt

    # The limit is lowered so the test takes milliseconds; the message names the real one.
    monkeypatch.setattr(np_rt, "LOOP_LIMIT", 100)
    src = RUNAWAY.replace("i < 10", "i < 10 + x * 0" if varying else "i < 10")
    (tmp_path / "loop.hlsl").write_text(src)
    np.savez(tmp_path / "in.npz", x=np.ones(3, np.float32))
    rc = main(["eval", str(tmp_path / "loop.hlsl"), "-F", "F", "--inputs",
               str(tmp_path / "in.npz"), "-o", str(tmp_path / "out.npz")])
    err = capsys.readouterr().err
    assert rc == 1, err
    assert err.splitlines()[:3] == [
        f"{tmp_path / 'loop.hlsl'}:3:5: error: loop did not terminate after 100 iterations",
        "    for (int i = 0; i < 10" + (" + x * 0" if varying else "") + "; i += 0) { s += x; }",
        "    ^" + "~" * (42 + (8 if varying else 0))]
    assert not (tmp_path / "out.npz").exists()


# --- issue 11: front-end bugs found on public shaders -----------------------------------------


def test_cbuffer_named_like_a_type_keyword():
    src = "cbuffer ConstantBuffer : register(b0) { float4 gColor; };\nfloat4 f() { return gColor; }"
    module = compiled(src).module
    assert [cb.name for cb in module.cbuffers] == ["ConstantBuffer"]
    assert [v.name for v in module.uniforms()] == ["gColor"]


def test_attribute_arguments_are_constant_expressions():
    src = """
    #define TILE 4
    static const uint N = 6;
    [numthreads(TILE * TILE, N / 2, 1)]
    void CS(uint3 id : SV_DispatchThreadID) { [unroll(N - 1)] for (int i = 0; i < 3; i++) {} }
    """
    module = compile_source(textwrap.dedent(src), "t.hlsl",
                            Options(entry="CS", profile="cs_5_0")).module
    assert module.entry.attributes == (ir.Attribute("numthreads", (16, 3, 1)),)
    loop = next(s for s in module.function("CS").body.stmts[0].stmts if isinstance(s, ir.Loop))
    assert loop.attributes == (ir.Attribute("unroll", (5,)),)


def test_attribute_expression_round_trips_through_the_printer():
    from hlslc.diagnostics import Diagnostics
    from hlslc.front.parser import parse
    from hlslc.front.unparse import unparse
    from hlslc.source import OriginMap, SourceFile

    def tree(text):
        om = OriginMap()
        om.add_copied(0, SourceFile("t.hlsl", text), 0)
        return parse(text, om, Diagnostics())

    text = '[numthreads(4 * 4, N, 1)] [domain("tri")] void CS() { }'
    printed = unparse(tree(text))
    assert "[numthreads(4 * 4, N, 1)]" in printed
    assert tree(printed) == tree(text)


def test_non_constant_attribute_argument_is_an_error():
    src = "float gU;\n[numthreads(gU, 1, 1)]\nvoid CS(uint3 id : SV_DispatchThreadID) { }\n"
    assert errors(src) == [
        "t.hlsl:2:1: error: argument of attribute 'numthreads' must be a constant number\n"
        "[numthreads(gU, 1, 1)]\n"
        "^~~~~~~~~~~~~~~~~~~~~~"]


def test_do_while_whose_body_returns_returns_on_every_path():
    compiled("float f(float x, bool c) { do { return x; } while (c); }")
    # ... but not when a `continue` can reach the condition first.
    src = "float f(float x, bool c) { do { if (c) continue; return x; } while (c); }"
    assert [e.splitlines()[0] for e in errors(src)] == [
        "t.hlsl:1:7: error: not all control paths of 'f' return a value"]


def test_overloads_ranked_by_summed_conversion_cost_as_dxc():
    # DXC sums each candidate's conversion scores (LLVM wg-hlsl, "Overload Resolution"): one
    # splat (float -> float3) beats one truncation (float3 -> float).
    src = """
    float3 F(float3 a, float3 b, float c) { return a; }
    float F(float a, float b, float c) { return a; }
    float3 g(float3 n, float x) { return F(n, 1.0, x) + F(x, x, x); }
    """
    calls = [s for s in compiled(src).module.function("g").body.stmts if isinstance(s, ir.Call)]
    assert [c.callee.return_type.hlsl for c in calls] == ["float3", "float"]
