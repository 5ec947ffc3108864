"""The IR verifier: it accepts what the lowerer and every pass produce, and names what breaks.

Every program of the front-end corpus is verified after lowering and, through
`pipeline.prepare(..., verify=True)`, after every pass of both targets; hand-built IR with one
broken invariant each must be reported with the invariant's wording.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from test_glsl_kit import function, ld, lit, local, module, param
from test_numpy_corpus import _options

from hlslc.compiler import compile_file
from hlslc.ir import nodes as ir
from hlslc.ir.types import BOOL, FLOAT, INT, VOID, ScalarKind, matrix, vector
from hlslc.ir.verify import VerifyError, problems, verify_module
from hlslc.passes.pipeline import TARGETS, prepare

OK = sorted((Path(__file__).parent / "corpus" / "ok").glob("*.hlsl"))
F3 = vector(ScalarKind.FLOAT, 3)


@pytest.mark.parametrize("path", OK, ids=[p.stem for p in OK])
def test_corpus_verifies_after_lowering_and_every_pass(path):
    m = compile_file(str(path), _options(path)).module
    verify_module(m)
    for target in TARGETS:
        prepare(m, target, verify=True)


def _one(stmts, params=(), ret=VOID):
    return module([function("f", list(params), ret, stmts)])


def _messages(m) -> list[str]:
    return [msg for msg, _ in problems(m)]


def test_binary_operands_must_share_a_type():
    x = param("x", F3)
    bad = ir.Binary("+", ld(x.var), lit(1.0), F3)
    assert _messages(_one([ir.Return(bad)], [x], F3)) == [
        "operands of '+' differ: 'float3' and 'float'"]


def test_comparison_must_yield_bool_of_the_shape():
    x = param("x", F3)
    bad = ir.Binary("<", ld(x.var), ld(x.var), BOOL)
    assert "'<' of 'float3' typed 'bool'" in _messages(_one([ir.Return(bad)], [x], BOOL))


def test_select_condition_shape():
    x = param("x", F3)
    c = ir.Binary("<", ld(x.var), ld(x.var), vector(ScalarKind.BOOL, 3))
    two = ir.Swizzle(c, (0, 1), vector(ScalarKind.BOOL, 2))
    bad = ir.Select(two, ld(x.var), ld(x.var), F3)
    assert _messages(_one([ir.Return(bad)], [x], F3)) == [
        "select condition 'bool2' for a 'float3' result"]


def test_assignment_target_must_be_a_writable_lvalue():
    x = param("x", FLOAT)
    k = ir.Var("k", FLOAT, ir.VarKind.STATIC, const=True)
    stmts = [ir.Assign(ir.Binary("+", ld(x.var), ld(x.var), FLOAT), lit(1.0)),
             ir.Assign(ld(k), lit(2.0))]
    assert _messages(_one(stmts, [x])) == ["'Binary' is not an l-value", "'k' is read-only"]


def test_repeated_swizzle_component_is_not_writable():
    v = local("v", F3)
    target = ir.Swizzle(ld(v), (0, 0), vector(ScalarKind.FLOAT, 2))
    stmts = [ir.Declare(v, None), ir.Assign(target, ld(local("w", vector(ScalarKind.FLOAT, 2))))]
    assert "a swizzle with a repeated component is written" in _messages(_one(stmts))


def test_declared_and_returned_types():
    v = local("v", INT)
    stmts = [ir.Declare(v, lit(1.0)), ir.Return(lit(1, INT))]
    assert _messages(_one(stmts, ret=FLOAT)) == [
        "initializer of 'v': 'float' where 'int' is required",
        "returned value: 'int' where 'float' is required"]


def test_conditions_break_and_continue():
    loop = ir.Loop(ir.Block(), lit(1.0), ir.Block((ir.Break(),)), ir.Block())
    stmts = [ir.If(lit(1, INT), ir.Block(), None), loop, ir.Continue()]
    assert _messages(_one(stmts)) == [
        "condition of type 'int' (a bool scalar is required)",
        "condition of type 'float' (a bool scalar is required)",
        "'continue' outside a loop"]


def test_callees_come_first_and_arguments_match():
    p = param("p", FLOAT, ir.ParamDir.OUT)
    callee = function("g", [p], VOID, [])
    caller = function("f", [], VOID, [ir.Call(callee.sig, (lit(1.0),), None)])
    m = module([caller, callee])
    assert _messages(m) == ["'f' calls 'g' before its definition",
                            "'Literal' is not an l-value"]


def test_conversion_splat_index_intrinsic():
    x = param("x", F3)
    m2 = matrix(ScalarKind.FLOAT, 2, 3)
    mp = param("m", m2)
    stmts = [ir.Return(ir.Binary("+", ir.Convert(ld(x.var), vector(ScalarKind.INT, 2)),
                                 ir.Splat(ld(x.var), vector(ScalarKind.INT, 2)),
                                 vector(ScalarKind.INT, 2))),
             ir.Return(ir.Index(ld(mp.var), lit(0.0), F3)),
             ir.Return(ir.Intrinsic("nonesuch", (ld(x.var),), F3))]
    msgs = _messages(_one(stmts, [x, mp], vector(ScalarKind.INT, 2)))
    assert "conversion changes shape: 'float3' to 'int2'" in msgs
    assert "splat of 'float3' to 'int2'" in msgs
    assert "index of type 'float'" in msgs
    assert "unknown intrinsic 'nonesuch'" in msgs


def test_verify_error_names_the_pass_and_place():
    x = param("x", F3)
    bad = ir.Binary("+", ld(x.var), lit(1.0), F3)
    with pytest.raises(VerifyError, match=r"invalid IR after legalize: operands of '\+'"):
        verify_module(_one([ir.Return(bad)], [x], F3), after="legalize")
