"""`mul` in every form and shape, against the HLSL definition.

HLSL (Microsoft's `mul` reference): mul(x, y) with x a row vector of R components and y an
RxC matrix gives a C-vector; x an RxC matrix and y a C-vector (a column) gives an R-vector;
RxK times KxC gives RxC; two vectors of equal size give their dot product (a scalar); a scalar
with anything multiplies component-wise.  Sizes run over 1..4 (float1 and 1xN matrices too).
"""

from __future__ import annotations

import itertools

import pytest

from hlslc.compiler import CompileError, Options, compile_source
from hlslc.ir import nodes as ir
from hlslc.ir import types as T

K = T.ScalarKind.FLOAT
SIZES = (1, 2, 3, 4)


def vec(n: int) -> str:
    return f"float{n}"


def mat(r: int, c: int) -> str:
    return f"float{r}x{c}"


def results(functions: list[tuple[str, str, str, str]]) -> dict[str, ir.Expr]:
    """Compile one program of functions `NAME(a, b) { return mul(a, b); }`; their returns."""
    src = "\n".join(f"{ret} {name}({ta} a, {tb} b) {{ return mul(a, b); }}"
                    for name, ret, ta, tb in functions)
    m = compile_source(src, "mul.hlsl", Options()).module
    return {f.sig.name: f.body.stmts[-1].value for f in m.functions}


def test_vector_times_matrix_is_row_vector_product():
    cases = [(f"f{r}{c}", vec(c), vec(r), mat(r, c)) for r, c in itertools.product(SIZES, SIZES)]
    got = results(cases)
    for r, c in itertools.product(SIZES, SIZES):
        e = got[f"f{r}{c}"]
        assert isinstance(e, ir.Intrinsic) and e.name == "mul"
        assert e.type == T.vector(K, c)
        assert [a.type for a in e.args] == [T.vector(K, r), T.matrix(K, r, c)]


def test_matrix_times_vector_is_column_vector_product():
    cases = [(f"f{r}{c}", vec(r), mat(r, c), vec(c)) for r, c in itertools.product(SIZES, SIZES)]
    got = results(cases)
    for r, c in itertools.product(SIZES, SIZES):
        e = got[f"f{r}{c}"]
        assert isinstance(e, ir.Intrinsic) and e.name == "mul" and e.type == T.vector(K, r)


def test_matrix_times_matrix():
    cases = [(f"f{r}{k}{c}", mat(r, c), mat(r, k), mat(k, c))
             for r, k, c in itertools.product(SIZES, SIZES, SIZES)]
    got = results(cases)
    for r, k, c in itertools.product(SIZES, SIZES, SIZES):
        e = got[f"f{r}{k}{c}"]
        assert isinstance(e, ir.Intrinsic) and e.type == T.matrix(K, r, c)


def test_vector_times_vector_is_dot():
    got = results([(f"f{n}", "float", vec(n), vec(n)) for n in SIZES])
    for n in SIZES:
        e = got[f"f{n}"]
        assert isinstance(e, ir.Intrinsic) and e.name == "dot" and e.type == T.FLOAT


def test_scalar_forms_are_componentwise():
    cases = [("ss", "float", "float", "float")]
    for n in SIZES:
        cases += [(f"sv{n}", vec(n), "float", vec(n)), (f"vs{n}", vec(n), vec(n), "float")]
    for r, c in itertools.product(SIZES, SIZES):
        cases += [(f"sm{r}{c}", mat(r, c), "float", mat(r, c)),
                  (f"ms{r}{c}", mat(r, c), mat(r, c), "float")]
    got = results(cases)
    for name, ret, _, _ in cases:
        e = got[name]
        assert isinstance(e, ir.Binary) and e.op == "*" and e.type.hlsl == ret
        assert e.lhs.type == e.rhs.type == e.type


def test_mixed_kinds_promote():
    got = results([("f", "float3", "int3", "float3x3"), ("g", "double2", "float2x2", "double2")])
    assert got["f"].args[0].type == T.vector(K, 3)
    assert got["g"].type == T.vector(T.ScalarKind.DOUBLE, 2)


@pytest.mark.parametrize("ta, tb, why", [
    ("float3", "float4x4", "a 3-component row vector needs a matrix of 3 rows"),
    ("float4x3", "float4", "a 4-component column vector needs a matrix of 4 columns"),
    ("float2x3", "float2x3", "inner dimensions 3 and 2 differ"),
    ("float3", "float2", "vector sizes 3 and 2 differ"),
])
def test_mismatched_shapes_are_errors(ta, tb, why):
    src = f"void f({ta} a, {tb} b) {{ mul(a, b); }}"
    with pytest.raises(CompileError) as exc:
        compile_source(src, "mul.hlsl", Options())
    msg = exc.value.diagnostics[0].message
    assert msg == f"no matching intrinsic 'mul' for arguments ('{ta}', '{tb}'): {why}"
