"""Type rules of the checker: implicit and explicit conversions, operator operand types.

Every conversion the HLSL source implies becomes an explicit IR node here -- `Convert` (component
kind), `Splat` (scalar to vector/matrix), `Truncate` (leading components / upper-left block) or
`Construct` (a vector reshaped into a matrix of the same component count) -- so nothing after the
lowerer has to know HLSL's conversion rules.  Conversions of literals are folded into a literal
of the target kind (`float4(v, 1)` holds the float literal 1.0, not `convert<float>(1)`).

An expression whose checking failed has the type `ERROR_TYPE`; every rule here passes such an
operand through silently, so one mistake in the source produces one diagnostic.
"""

from __future__ import annotations

from hlslc.diagnostics import Diagnostics
from hlslc.ir import nodes as ir
from hlslc.ir.types import (
    Matrix,
    Scalar,
    ScalarKind,
    Type,
    Vector,
    component_count,
    is_numeric,
    scalar,
    scalar_of,
    shape_of,
    with_scalar,
    with_shape,
)
from hlslc.source import Span


class ErrorType(Type):
    """The type of an expression that already produced a diagnostic (never reaches the IR)."""

    __slots__ = ()

    @property
    def hlsl(self) -> str:
        return "<error>"


ERROR_TYPE = ErrorType()


def error_expr(span: Span | None) -> ir.Expr:
    return ir.Literal(ERROR_TYPE, 0, span)


def is_error(x: ir.Expr | Type) -> bool:
    return (x if isinstance(x, Type) else x.type) is ERROR_TYPE


def convert_value(value: bool | int | float, kind: ScalarKind) -> bool | int | float:
    """A constant converted the way D3D converts it.

    float -> int truncates toward zero and saturates (D3D11 functional spec, ftoi/ftou: NaN
    -> 0, out of range -> INT_MIN/INT_MAX, negative -> 0 for uint); int <-> uint keeps the
    32 bits."""
    if kind is ScalarKind.BOOL:
        return bool(value)
    if kind.is_float:
        return float(value)
    if isinstance(value, float):
        if value != value:
            return 0
        lo, hi = (0, 0xFFFFFFFF) if kind is ScalarKind.UINT else (-(1 << 31), (1 << 31) - 1)
        if value <= lo:
            return lo
        if value >= hi:
            return hi
        return int(value)
    value = int(value)
    if kind is ScalarKind.UINT:
        return value & 0xFFFFFFFF
    value &= 0xFFFFFFFF
    return value - (1 << 32) if value >= (1 << 31) else value


def convert_kind(expr: ir.Expr, kind: ScalarKind) -> ir.Expr:
    """`expr` with components of `kind`, same shape; literals fold."""
    if scalar_of(expr.type).kind is kind:
        return expr
    if isinstance(expr, ir.Literal):
        return ir.Literal(scalar(kind), convert_value(expr.value, kind), expr.span)
    if isinstance(expr, ir.Splat) and isinstance(expr.value, ir.Literal):
        lit = expr.value
        new = ir.Literal(scalar(kind), convert_value(lit.value, kind), lit.span)
        return ir.Splat(new, with_scalar(expr.type, kind), expr.span)
    return ir.Convert(expr, with_scalar(expr.type, kind), expr.span)


def zero_literal(kind: ScalarKind, span: Span | None) -> ir.Literal:
    return ir.Literal(scalar(kind), convert_value(0, kind), span)


def _count(t: Type) -> int:
    return component_count(t)


def coerce(expr: ir.Expr, target: Type, diags: Diagnostics, span: Span | None, *,
           explicit: bool = False) -> ir.Expr:
    """`expr` converted to `target` by HLSL's implicit rules (or a cast's, when `explicit`).

    Reports an error and returns an error expression when no conversion exists; warns on an
    implicit truncation.
    """
    src = expr.type
    if src is target or src == target:
        return expr
    if src is ERROR_TYPE or target is ERROR_TYPE:
        return error_expr(span)
    if is_numeric(src) and is_numeric(target):
        out = _numeric(expr, src, target, diags, span, explicit)
        if out is not None:
            return out
    diags.error(f"cannot convert from '{src}' to '{target}'", span)
    return error_expr(span)


def _numeric(expr, src, target, diags, span, explicit) -> ir.Expr | None:
    kind = scalar_of(target).kind
    sshape, tshape = shape_of(src), shape_of(target)
    if sshape == tshape:
        return convert_kind(expr, kind)
    if sshape == () or _count(src) == 1:
        # A scalar (or a one-component vector/matrix) splats to any shape.
        value = expr if sshape == () else ir.Truncate(expr, scalar_of(src), span)
        value = convert_kind(value, kind)
        return value if tshape == () else ir.Splat(value, target, span)
    if tshape == ():
        if not explicit:
            _warn_truncation(diags, src, span)
        return convert_kind(ir.Truncate(expr, scalar_of(src), span), kind)
    if isinstance(src, Vector) and isinstance(target, Vector):
        if target.size > src.size:
            return None
        if not explicit:
            _warn_truncation(diags, src, span)
        return convert_kind(ir.Truncate(expr, with_scalar(target, scalar_of(src).kind), span), kind)
    if isinstance(src, Matrix) and isinstance(target, Matrix):
        if target.rows <= src.rows and target.cols <= src.cols:
            if not explicit:
                _warn_truncation(diags, src, span)
            block = ir.Truncate(expr, with_scalar(target, src.scalar.kind), span)
            return convert_kind(block, kind)
        if explicit and _count(src) == _count(target):
            return ir.Construct(target, (convert_kind(expr, kind),), span)
        return None
    # A vector and a matrix with the same number of components reshape into each other.
    if _count(src) == _count(target):
        return ir.Construct(target, (convert_kind(expr, kind),), span)
    if explicit and _count(target) < _count(src) and isinstance(target, Vector):
        parts = _leading_components(expr, _count(target), span)
        return ir.Construct(target, tuple(convert_kind(p, kind) for p in parts), span)
    return None


def _leading_components(expr: ir.Expr, n: int, span: Span | None) -> list[ir.Expr]:
    """The first n components of a matrix, row by row, as scalar expressions."""
    t = expr.type
    assert isinstance(t, Matrix)
    out: list[ir.Expr] = []
    for r in range(t.rows):
        row = ir.Index(expr, ir.Literal(scalar(ScalarKind.INT), r, span), t.row_type, span)
        for c in range(t.cols):
            if len(out) < n:
                out.append(ir.Swizzle(row, (c,), t.scalar, span))
    return out


def _warn_truncation(diags: Diagnostics, src: Type, span: Span | None) -> None:
    what = "matrix" if isinstance(src, Matrix) else "vector"
    diags.warning(f"implicit truncation of {what} type", span)


# --- costs for overload resolution ------------------------------------------------------------

EXACT = 0
_PROMOTION = 1  # + the rank distance, so int -> float beats int -> double
_CONVERSION = 10
_SHAPE = 100


def conversion_cost(src: Type, dst: Type) -> int | None:
    """How far an implicit conversion goes (0 exact), or None when there is none.

    Shape changes cost more than kind changes; among kind changes a promotion (to a higher
    rank, e.g. int -> float, half -> float) beats a conversion (float -> int, anything -> bool).
    """
    if src == dst:
        return EXACT
    if src is ERROR_TYPE or dst is ERROR_TYPE:
        return EXACT
    if not (is_numeric(src) and is_numeric(dst)):
        return None
    sk, dk = scalar_of(src).kind, scalar_of(dst).kind
    if sk is dk:
        kind_cost = 0
    elif dk.rank > sk.rank and dk is not ScalarKind.BOOL:
        kind_cost = _PROMOTION + dk.rank - sk.rank
    else:
        kind_cost = _CONVERSION
    sshape, dshape = shape_of(src), shape_of(dst)
    if sshape == dshape:
        shape_cost = 0
    elif _count(src) == 1 and _count(dst) == 1:
        shape_cost = 1  # float1 <-> float
    elif sshape == () or _count(src) == 1:
        shape_cost = 2  # splat
    elif dshape == ():
        shape_cost = 3
    elif isinstance(src, Vector) and isinstance(dst, Vector):
        if dst.size > src.size:
            return None
        shape_cost = 3
    elif isinstance(src, Matrix) and isinstance(dst, Matrix):
        if dst.rows > src.rows or dst.cols > src.cols:
            return None
        shape_cost = 3
    elif _count(src) == _count(dst):
        shape_cost = 3
    else:
        return None
    return shape_cost * _SHAPE + kind_cost


# --- operand types of operators ----------------------------------------------------------------


def common_kind(types: list[Type], literal_flags: list[bool]) -> ScalarKind:
    """The component kind operands unify to: the highest rank, where an unsuffixed float
    literal adopts the float kind of the other operands (half * 2.0 is half)."""
    typed = [scalar_of(t).kind for t, lit in zip(types, literal_flags, strict=True) if not lit]
    lits = [scalar_of(t).kind for t, lit in zip(types, literal_flags, strict=True) if lit]
    if not typed:
        typed = lits
    kind = max(typed, key=lambda k: k.rank)
    if lits and not kind.is_float:
        kind = max([kind, *lits], key=lambda k: k.rank)
    return kind


def common_shape(types: list[Type]) -> tuple[int, ...] | str:
    """The shape operands of a component-wise operator unify to, or an error message.

    Scalars (and one-component vectors) splat; unequal vectors truncate to the smaller;
    matrices truncate to the common upper-left block; vectors and matrices do not mix.
    """
    shapes = [shape_of(t) for t in types if _count(t) != 1 or isinstance(t, Matrix)]
    if not shapes:
        vecs = [shape_of(t) for t in types if isinstance(t, Vector)]
        return vecs[0] if vecs else ()
    vec = [s for s in shapes if len(s) == 1]
    mat = [s for s in shapes if len(s) == 2]
    if vec and mat:
        vt = next(t for t in types if isinstance(t, Vector) and t.size != 1)
        mt = next(t for t in types if isinstance(t, Matrix))
        return f"cannot mix vector '{vt}' and matrix '{mt}' operands"
    if vec:
        return (min(s[0] for s in vec),)
    return (min(s[0] for s in mat), min(s[1] for s in mat))


def shaped(kind: ScalarKind, shape: tuple[int, ...]) -> Type:
    return with_shape(kind, shape)


def is_bool_scalar(t: Type) -> bool:
    return isinstance(t, Scalar) and t.kind is ScalarKind.BOOL


# --- constant folding (array sizes, constant indices) ------------------------------------------


def const_value(expr: ir.Expr, consts: dict) -> bool | int | float | None:
    """The value of a constant scalar expression (literals, `const` scalars with a constant
    initializer, and operators over them), or None.  Iterative over operand chains is not
    needed: array sizes and indices are short."""
    if isinstance(expr, ir.Literal):
        return None if expr.type is ERROR_TYPE else expr.value
    if isinstance(expr, ir.Load):
        return consts.get(expr.var)
    if isinstance(expr, ir.Convert) and isinstance(expr.type, Scalar):
        v = const_value(expr.value, consts)
        return None if v is None else convert_value(v, expr.type.kind)
    if isinstance(expr, ir.Unary) and isinstance(expr.type, Scalar):
        v = const_value(expr.operand, consts)
        if v is None:
            return None
        if expr.op == "-":
            return convert_value(-v, expr.type.kind)
        if expr.op == "!":
            return not v
        if expr.op == "~" and isinstance(v, int):
            return convert_value(~v, expr.type.kind)
        return None
    if isinstance(expr, ir.Binary) and isinstance(expr.type, Scalar):
        a = const_value(expr.lhs, consts)
        b = const_value(expr.rhs, consts)
        if a is None or b is None:
            return None
        return _fold_binary(expr.op, a, b, expr.type.kind, scalar_of(expr.lhs.type).kind)
    if isinstance(expr, ir.Select) and isinstance(expr.type, Scalar):
        c = const_value(expr.cond, consts)
        if c is None:
            return None
        return const_value(expr.true if c else expr.false, consts)
    return None


def _fold_binary(op, a, b, kind: ScalarKind, operand_kind: ScalarKind):
    try:
        if op in ("<", ">", "<=", ">=", "==", "!="):
            return {"<": a < b, ">": a > b, "<=": a <= b, ">=": a >= b, "==": a == b,
                    "!=": a != b}[op]
        if op == "&&":
            return bool(a) and bool(b)
        if op == "||":
            return bool(a) or bool(b)
        if op == "+":
            r = a + b
        elif op == "-":
            r = a - b
        elif op == "*":
            r = a * b
        elif op == "/":
            if operand_kind.is_float:
                r = a / b
            else:
                r = int(a / b) if b else None  # truncates toward zero, as the GPU does
                if b and abs(a) > 2**52:
                    r = abs(a) // abs(b) * (1 if (a < 0) == (b < 0) else -1)
        elif op == "%":
            if operand_kind.is_float:
                from math import fmod

                r = fmod(a, b)
            else:
                from math import fmod

                r = int(fmod(a, b)) if b else None
        elif op == "&":
            r = a & b
        elif op == "|":
            r = a | b
        elif op == "^":
            r = a ^ b
        elif op == "<<":
            r = a << (b & 31)
        elif op == ">>":
            r = a >> (b & 31)
        else:
            return None
    except (ZeroDivisionError, OverflowError, TypeError, ValueError):
        return None
    return None if r is None else convert_value(r, kind)
