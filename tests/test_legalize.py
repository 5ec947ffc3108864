"""The intrinsic seam: capabilities, the legalization pass and the pass pipeline (no GL).

The exhaustive check (naga's exhaustive match, in Python): for every target, every intrinsic of
the table on every overload class the front end accepts must come out of
`pipeline.prepare` as native calls only; every D3D op must be native or expandable; every
primitive must be native everywhere; and every name a backend declares must exist.  A new
intrinsic without a native spelling or an expansion fails here, for each backend.
"""

from __future__ import annotations

import pytest

from hlslc.back import glsl_expr, numpy_expr
from hlslc.compiler import Options, compile_source
from hlslc.diagnostics import CompileError
from hlslc.ir import nodes as ir
from hlslc.ir.intrinsics import INTRINSICS, OPS, PRIMITIVES, definition
from hlslc.ir.walk import nodes
from hlslc.passes.legalize import capability_names, legalize, op_key
from hlslc.passes.pipeline import TARGETS, capabilities, prepare
from hlslc.run.np_rt import Runtime

# Argument types tried for every intrinsic: each class the table's patterns can meet.
TYPES = ["float", "float3", "float2x3", "int", "int3", "uint", "uint2", "bool", "bool3",
         "half2", "double"]
SPECIAL = {"mul": [("float3", "float3x3"), ("float2x3", "float3"), ("float2x3", "float3x2")],
           "refract": [("float3", "float3", "float")], "cross": [("float3", "float3")],
           "dst": [("float4", "float4")], "lit": [("float", "float", "float")],
           "determinant": [("float3x3",), ("float2x2",)]}


def _calls(name: str):
    d = INTRINSICS[name]
    if name in SPECIAL:
        yield from SPECIAL[name]
        return
    for t in TYPES:
        yield (t,) * len(d.params)


def _compiled(name: str, types: tuple[str, ...]) -> ir.Module | None:
    params = ", ".join(f"{t} p{i}" for i, t in enumerate(types))
    args = ", ".join(f"p{i}" for i in range(len(types)))
    # An `if` on any(...) keeps the call in the IR whatever its result type.
    src = f"void f({params}) {{ if (any({name}({args}))) {{ }} }}"
    try:
        return compile_source(src, "<caps>", Options()).module
    except CompileError:
        return None


def _remaining(module: ir.Module) -> list[ir.Intrinsic]:
    return [n for f in module.functions for n in nodes(f.body) if isinstance(n, ir.Intrinsic)]


@pytest.mark.parametrize("target", TARGETS)
@pytest.mark.parametrize("name", sorted(INTRINSICS))
def test_every_intrinsic_reaches_the_writer_as_native_calls_only(target, name):
    native = capabilities(target)
    tried = 0
    for types in _calls(name):
        module = _compiled(name, types)
        if module is None:
            continue  # the front end rejects this overload
        tried += 1
        out = prepare(module, target, verify=True)
        for e in _remaining(out):
            names = capability_names(e.name, *(a.type for a in e.args))
            assert any(n in native for n in names), \
                f"{target}: {e.name}({', '.join(types)}) left '{e.name}' on {e.args[0].type}"
    assert tried, f"no overload of {name} compiled: extend TYPES"


@pytest.mark.parametrize("target", TARGETS)
def test_every_op_and_primitive_is_covered(target):
    native = capabilities(target)
    for name, d in OPS.items():
        assert d.expand is not None or any(n.startswith(name) for n in native), name
    for name in PRIMITIVES:
        assert name in native, f"{target} must declare primitive {name}"


def test_declared_names_exist_and_numpy_spellings_are_runtime_functions():
    rt = Runtime("float32", "d3d")
    for table in (glsl_expr.NATIVE, numpy_expr.NATIVE):
        for cap in table:
            base = cap.split(".")[0]
            assert base == "bool_matrices" or definition(base) is not None, cap
    for cap, fn in numpy_expr.NATIVE.items():
        if cap != "bool_matrices":
            assert callable(getattr(rt, fn)), cap


def test_a_target_declaring_nothing_fails_loudly():
    module = compile_source("float f(float x) { return sin(x); }", "<x>", Options()).module
    from hlslc.passes.legalize import LegalizeError

    with pytest.raises(LegalizeError, match="'sin'"):
        legalize(module, frozenset())
    # saturate expands to selects alone (its NaN test folds away against literal bounds)
    module = compile_source("float f(float x) { return saturate(x); }", "<x>", Options()).module
    assert _remaining(legalize(module, frozenset())) == []


def test_integer_ops_expand_for_both_targets():
    src = "int4 f(int4 a, int4 b, uint u, uint v) { return int4(a / b) + a % b + (a << b) " \
          "+ (int)(u / v) + (int)(u % v) + (int)(u >> v) + (int)(float)a.x; }"
    module = compile_source(src, "<ops>", Options()).module
    for target in TARGETS:
        out = prepare(module, target, verify=True)
        keys = {op_key(e) for f in out.functions for e in nodes(f.body)} - {None}
        assert keys == set(), f"{target} left D3D ops {keys}"


def test_legalize_is_idempotent_and_keeps_lowering_untouched():
    src = "float3 f(float3 a, float3 b, float s) { return lerp(a * 2, b, s) + " \
          "smoothstep(a, b, s) + fmod(a, b); }"
    module = compile_source(src, "<idem>", Options()).module
    before = _remaining(module)
    for target in TARGETS:
        once = prepare(module, target, verify=True)
        assert legalize(once, capabilities(target)) is once  # nothing left to do
    # The pass never changed the lowered module it was given.
    assert [e.name for e in _remaining(module)] == [e.name for e in before]


def test_an_operand_read_twice_is_bound_once():
    module = compile_source("float f(float a, float b) { return lerp(a * b, 1, 0.5); }",
                            "<let>", Options()).module
    out = prepare(module, "numpy")
    stmts = out.functions[0].body.stmts
    assert isinstance(stmts[0], ir.Declare) and stmts[0].var.name == "lerp_x"
    assert isinstance(stmts[0].init, ir.Binary) and stmts[0].init.op == "*"  # a * b, once
    reads = [e for e in nodes(stmts[-1]) if isinstance(e, ir.Load) and e.var is stmts[0].var]
    assert len(reads) == 2  # x + s * (y - x)


def test_loop_condition_temporaries_go_to_the_prelude():
    src = "float f(float x) { float s = 0; while (lerp(x * 2, s, 0.5) < 10) { s += 1; } " \
          "return s; }"
    module = compile_source(src, "<loop>", Options()).module
    out = prepare(module, "numpy", verify=True)
    loop = next(s for s in out.functions[0].body.stmts if isinstance(s, ir.Loop))
    assert [type(s).__name__ for s in loop.cond_prelude.stmts] == ["Declare"]


def test_glsl_expansions_on_matrices_go_row_by_row():
    src = "float2x3 f(float2x3 m) { return saturate(m * 2); }"
    module = compile_source(src, "<rows>", Options()).module
    out = prepare(module, "glsl", verify=True)
    ret = out.functions[0].body.stmts[-1]
    assert isinstance(ret.value, ir.Construct) and len(ret.value.args) == 2
    bool_matrices = [e for e in nodes(out.functions[0].body) if isinstance(e, ir.Expr)
                     and hasattr(e.type, "rows") and e.type.scalar.kind.value == "bool"]
    assert bool_matrices == []
