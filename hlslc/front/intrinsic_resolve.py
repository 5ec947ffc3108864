"""Overload resolution of intrinsic calls by the type patterns of `hlslc.ir.intrinsics`.

The pattern language is defined in that module's docstring; this file is its one interpreter.
A call resolves in three steps: the arity must match the row; the arguments of the unified
patterns (T, Tf, V, Vf, M, Mf) agree on one shape and one component kind (scalars splat,
unequal vectors truncate with a warning, an unsuffixed float literal adopts the others' kind,
`f` patterns promote bool/int/uint to float); every argument is converted to its parameter's
type, and the result type follows from the result pattern.

`mul` is resolved by hand: its scalar and scalar-vector forms become component-wise `*`, the
vector-vector form becomes `dot`, and only the three genuine matrix products stay `mul`
intrinsics (vector * matrix, matrix * vector, matrix * matrix) with inner dimensions checked.
"""

from __future__ import annotations

from hlslc.diagnostics import Diagnostics
from hlslc.front.convert import (
    coerce,
    common_kind,
    common_shape,
    error_expr,
    is_error,
)
from hlslc.ir import nodes as ir
from hlslc.ir.intrinsics import IntrinsicDef
from hlslc.ir.types import (
    Matrix,
    Scalar,
    ScalarKind,
    Type,
    Vector,
    is_numeric,
    matrix,
    scalar,
    vector,
    with_scalar,
    with_shape,
)
from hlslc.source import Span

_UNIFIED = ("T", "Tf", "V", "Vf", "M", "Mf", "Tb", "Ti", "Tu")
_FIXED = {"f": scalar(ScalarKind.FLOAT), "f3": vector(ScalarKind.FLOAT, 3),
          "f4": vector(ScalarKind.FLOAT, 4)}  # exact types; other kinds and sizes convert


def _plural(n: int) -> str:
    return "argument" if n == 1 else "arguments"


def _types_text(args: list[ir.Expr]) -> str:
    return ", ".join(f"'{a.type}'" for a in args)


def resolve_intrinsic(defn: IntrinsicDef, args: list[ir.Expr], literal: list[bool],
                      diags: Diagnostics, span: Span | None,
                      name_span: Span | None = None) -> ir.Expr:
    """The `Intrinsic` (or, for mul, equivalent) expression of a call, or an error expression.
    Errors point at `name_span` (the intrinsic's name) when given."""
    name = defn.name
    call_span = span
    span = name_span or span
    if len(args) != len(defn.params):
        n = len(args)
        diags.error(f"no overload of '{name}' takes {n} {_plural(n)}", span)
        return error_expr(call_span)
    if any(is_error(a) for a in args):
        return error_expr(span)
    for a in args:
        if not is_numeric(a.type):
            diags.error(f"no matching intrinsic '{name}' for {_plural(len(args))} "
                        f"({_types_text(args)})", span)
            return error_expr(span)
    if name == "mul":
        return _resolve_mul(args, literal, diags, span, call_span)

    group = [i for i, p in enumerate(defn.params) if p in _UNIFIED]
    float_like = any(defn.params[i].endswith("f") for i in group)
    family = defn.params[group[0]][0] if group else ""
    gtypes = [args[i].type for i in group]
    shape: tuple[int, ...] = ()
    if family == "V":
        bad = next((t for t in gtypes if isinstance(t, Matrix)), None)
        if bad is not None:
            diags.error(f"no matching intrinsic '{name}': expects vectors, got '{bad}'", span)
            return error_expr(span)
    if family == "M":
        bad = next((t for t in gtypes if not isinstance(t, Matrix)), None)
        if bad is not None:
            diags.error(f"no matching intrinsic '{name}': expects a matrix, got '{bad}'", span)
            return error_expr(span)
    if gtypes:
        found = common_shape(gtypes)
        if isinstance(found, str):
            diags.error(f"no matching intrinsic '{name}' for {_plural(len(args))} "
                        f"({_types_text(args)}): {found}", span)
            return error_expr(span)
        shape = found
        kind = common_kind(gtypes, [literal[i] for i in group])
    else:
        kind = ScalarKind.FLOAT
    if float_like and not kind.is_float:
        kind = ScalarKind.FLOAT
    elif kind is ScalarKind.BOOL:
        kind = ScalarKind.INT
    # Bit patterns (R3): Tu is uint; Ti an integer (others become uint); Tb a 32-bit kind.
    pats = {defn.params[i] for i in group}
    if "Tu" in pats or ("Ti" in pats and not kind.is_integer):
        kind = ScalarKind.UINT
    elif "Tb" in pats:
        if kind is ScalarKind.DOUBLE:
            diags.error(f"'{name}' of a double is not supported (only the 32-bit kinds)", span)
            return error_expr(span)
        if kind is ScalarKind.HALF:
            kind = ScalarKind.FLOAT
    if name == "fma" and kind is not ScalarKind.DOUBLE:
        diags.error("'fma' is defined for double only; use 'mad' for float", span)
        return error_expr(span)
    unified = with_shape(kind, shape)
    if name == "determinant" and isinstance(unified, Matrix) and unified.rows != unified.cols:
        diags.error(f"no matching intrinsic 'determinant': expects a square matrix, "
                    f"got '{unified}'", span)
        return error_expr(span)

    converted: list[ir.Expr] = []
    for p, a in zip(defn.params, args, strict=True):
        if p in _UNIFIED:
            converted.append(coerce(a, unified, diags, a.span))
        elif p == "S":
            converted.append(coerce(a, scalar(kind), diags, a.span))
        elif p in _FIXED:
            converted.append(coerce(a, _FIXED[p], diags, a.span))
        else:  # 'A': any numeric value, taken as it is
            converted.append(a)
    if any(is_error(c) for c in converted):
        return error_expr(span)
    result = _result_type(defn.result, unified, kind)
    return ir.Intrinsic(name, tuple(converted), result, call_span)


def _result_type(pattern: str, unified: Type, kind: ScalarKind) -> Type:
    if pattern in ("T", "V"):
        return unified
    if pattern == "B":
        return with_scalar(unified, ScalarKind.BOOL)
    if pattern == "I":
        return with_scalar(unified, ScalarKind.INT)
    if pattern == "i4":
        return vector(ScalarKind.INT, 4)
    if pattern in ("U", "F", "D"):
        kinds = {"U": ScalarKind.UINT, "F": ScalarKind.FLOAT, "D": ScalarKind.DOUBLE}
        return with_scalar(unified, kinds[pattern])
    if pattern == "S":
        return scalar(kind)
    if pattern == "bool":
        return scalar(ScalarKind.BOOL)
    if pattern in _FIXED:
        return _FIXED[pattern]
    if pattern == "MT":
        assert isinstance(unified, Matrix)
        return matrix(kind, unified.cols, unified.rows)
    raise AssertionError(f"unknown result pattern {pattern!r}")


def _resolve_mul(args: list[ir.Expr], literal: list[bool], diags: Diagnostics,
                 span: Span | None, call_span: Span | None) -> ir.Expr:
    a, b = args
    ta, tb = a.type, b.type
    kind = common_kind([ta, tb], literal)
    if kind is ScalarKind.BOOL:
        kind = ScalarKind.INT
    if isinstance(ta, Scalar) or isinstance(tb, Scalar):
        # Scalar forms are component-wise products of the splatted scalar.
        shape_t = tb if isinstance(ta, Scalar) else ta
        target = with_scalar(shape_t, kind)
        lhs = coerce(a, target, diags, a.span)
        rhs = coerce(b, target, diags, b.span)
        return ir.Binary("*", lhs, rhs, target, call_span)
    mismatch = None
    if isinstance(ta, Vector) and isinstance(tb, Vector):
        if ta.size != tb.size:
            mismatch = f"vector sizes {ta.size} and {tb.size} differ"
        else:
            va, vb = coerce(a, with_scalar(ta, kind), diags, a.span), \
                coerce(b, with_scalar(tb, kind), diags, b.span)
            return ir.Intrinsic("dot", (va, vb), scalar(kind), call_span)
    elif isinstance(ta, Vector) and isinstance(tb, Matrix):
        if ta.size != tb.rows:
            mismatch = f"a {ta.size}-component row vector needs a matrix of {ta.size} rows"
        else:
            result = vector(kind, tb.cols)
    elif isinstance(ta, Matrix) and isinstance(tb, Vector):
        if tb.size != ta.cols:
            mismatch = f"a {tb.size}-component column vector needs a matrix of {tb.size} columns"
        else:
            result = vector(kind, ta.rows)
    elif isinstance(ta, Matrix) and isinstance(tb, Matrix):
        if ta.cols != tb.rows:
            mismatch = f"inner dimensions {ta.cols} and {tb.rows} differ"
        else:
            result = matrix(kind, ta.rows, tb.cols)
    if mismatch is not None:
        diags.error(f"no matching intrinsic 'mul' for arguments ('{ta}', '{tb}'): {mismatch}",
                    span)
        return error_expr(span)
    ca = coerce(a, with_scalar(ta, kind), diags, a.span)
    cb = coerce(b, with_scalar(tb, kind), diags, b.span)
    return ir.Intrinsic("mul", (ca, cb), result, call_span)


__all__ = ["resolve_intrinsic"]
