"""Hand-built IR for the GLSL tests (front-end independent), and its self-checks.

`K` builds small `ir.Module`s directly, so the writer and the GL runtime are tested against
the IR contract alone; the tests that go through HLSL text use `hlslc.compiler`.
"""

from __future__ import annotations

from hlslc.ir import nodes as ir
from hlslc.ir.types import (
    BOOL,
    FLOAT,
    INT,
    UINT,
    VOID,
    ScalarKind,
    Type,
    matrix,
    vector,
)

IN, OUT, INOUT = ir.ParamDir.IN, ir.ParamDir.OUT, ir.ParamDir.INOUT
F1 = FLOAT


def vec(n: int, kind: ScalarKind = ScalarKind.FLOAT):
    return vector(kind, n)


def mat(r: int, c: int):
    return matrix(ScalarKind.FLOAT, r, c)


def lit(value, t: Type = FLOAT) -> ir.Literal:
    return ir.Literal(t, value)


def ld(v: ir.Var) -> ir.Load:
    return ir.Load(v)


def param(name: str, t: Type, direction=IN) -> ir.Param:
    return ir.Param(ir.Var(name, t, ir.VarKind.PARAM), direction)


def uniform(name: str, t: Type, cbuffer: str = "cb", major: str | None = None) -> ir.Var:
    return ir.Var(name, t, ir.VarKind.UNIFORM, const=True, major=major, cbuffer=cbuffer)


def local(name: str, t: Type) -> ir.Var:
    return ir.Var(name, t, ir.VarKind.LOCAL)


def function(name: str, params, ret: Type, stmts) -> ir.Function:
    sig = ir.Signature(name, tuple(params), ret)
    return ir.Function(sig, ir.Block(tuple(stmts)))


def module(functions, cbuffers=(), structs=(), globals_=(), entry=None, stage=None):
    return ir.Module(tuple(structs), tuple(cbuffers), tuple(globals_), tuple(functions),
                     entry=entry, stage=stage)


def P(f: ir.Function, i: int) -> ir.Load:
    """A load of parameter i of f."""
    return ir.Load(f.sig.params[i].var)


def intr(name: str, t: Type, *args) -> ir.Intrinsic:
    return ir.Intrinsic(name, tuple(args), t)


def binop(op: str, a: ir.Expr, b: ir.Expr, t: Type | None = None) -> ir.Binary:
    return ir.Binary(op, a, b, t or a.type)


def ret(e: ir.Expr | None) -> ir.Return:
    return ir.Return(e)


KIT_TYPES = (BOOL, FLOAT, INT, UINT, VOID)


def test_kit_builds_a_module():
    p = param("a", vec(3))
    f = function("f", [p], vec(3), [ret(ld(p.var))])
    m = module([f])
    assert m.function("f") is f
