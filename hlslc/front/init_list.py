"""Initializer lists, zero-filled structs and component streams.

HLSL initializer lists ignore their braces: `{ {a, b}, c }` and `{ a, b, c }` mean the same.
All items are flattened into one stream of values, whose scalar components are then
redistributed over the target's components in order (struct fields, array elements, matrix
rows, vector components).  A value whose type is exactly what the target needs next is taken
whole (`Material m = { albedo, r0, s };` becomes one struct `Construct` of three loads); only
values that straddle a boundary are split into their parts.  Counts are checked first, so the
redistribution itself cannot run out.
"""

from __future__ import annotations

from collections import deque

from hlslc.diagnostics import Diagnostics
from hlslc.front.convert import coerce, convert_kind, error_expr, is_error, zero_literal
from hlslc.ir import nodes as ir
from hlslc.ir.types import (
    INT,
    Array,
    Matrix,
    Scalar,
    Struct,
    Type,
    Vector,
    component_count,
    is_numeric,
    scalar_of,
)
from hlslc.source import Span


def parts_of(expr: ir.Expr, span: Span | None) -> list[ir.Expr]:
    """The next-level parts of an aggregate value: fields, elements, rows or components."""
    t = expr.type
    if isinstance(t, Struct):
        return [ir.Member(expr, f.name, f.type, span) for f in t.fields]
    if isinstance(t, Array):
        return [ir.Index(expr, ir.Literal(INT, i, span), t.element, span)
                for i in range(t.length)]
    if isinstance(t, Matrix):
        return [ir.Index(expr, ir.Literal(INT, r, span), t.row_type, span)
                for r in range(t.rows)]
    if isinstance(t, Vector):
        return [ir.Swizzle(expr, (i,), t.scalar, span) for i in range(t.size)]
    return [expr]


class ComponentStream:
    """Values to be redistributed over a target type, consumed front to back."""

    def __init__(self, values: list[ir.Expr], diags: Diagnostics, span: Span | None) -> None:
        self.queue = deque(values)
        self.diags = diags
        self.span = span

    def take(self, target: Type) -> ir.Expr:
        front = self.queue[0]
        if front.type == target:
            return self.queue.popleft()
        if isinstance(target, Struct):
            return ir.Construct(target, tuple(self.take(f.type) for f in target.fields),
                                self.span)
        if isinstance(target, Array):
            return ir.Construct(target, tuple(self.take(target.element)
                                              for _ in range(target.length)), self.span)
        kind = scalar_of(target).kind
        need = component_count(target)
        taken: list[ir.Expr] = []
        while need > 0:
            front = self.queue[0]
            n = component_count(front.type)
            if is_numeric(front.type) and n <= need:
                taken.append(convert_kind(self.queue.popleft(), kind))
                need -= n
            else:
                self.queue.popleft()
                self.queue.extendleft(reversed(parts_of(front, self.span)))
        if len(taken) == 1:
            return coerce(taken[0], target, self.diags, self.span, explicit=True)
        return ir.Construct(target, tuple(taken), self.span)


def flatten_items(items, lower_expr) -> list[ir.Expr]:
    """The values of an initializer list's items, nested lists flattened (iteratively)."""
    from hlslc.front import ast

    out: list[ir.Expr] = []
    stack = [iter(items)]
    while stack:
        item = next(stack[-1], None)
        if item is None:
            stack.pop()
        elif isinstance(item, ast.InitList):
            stack.append(iter(item.items))
        else:
            out.append(lower_expr(item))
    return out


def redistribute(values: list[ir.Expr], target: Type, diags: Diagnostics,
                 span: Span | None) -> ir.Expr:
    """`target` built from the components of `values`; a count mismatch is an error."""
    if any(is_error(v) for v in values):
        return error_expr(span)
    for v in values:
        if not (is_numeric(v.type) or isinstance(v.type, (Struct, Array))):
            diags.error(f"cannot use a value of type '{v.type}' in an initializer list", v.span)
            return error_expr(span)
    have = sum(component_count(v.type) for v in values)
    need = component_count(target)
    if have != need:
        few = "few" if have < need else "many"
        diags.error(f"too {few} elements in initializer list for '{target}': "
                    f"{need} needed, {have} given", span)
        return error_expr(span)
    if need == 0:
        return ir.Construct(target, (), span)
    return ComponentStream(values, diags, span).take(target)


def filled(target: Type, value: ir.Expr | None, span: Span | None) -> ir.Expr:
    """`target` with every scalar component set to `value` (zero when None): `(S)0`."""
    if isinstance(target, Scalar):
        if value is None:
            return zero_literal(target.kind, span)
        return convert_kind(value, target.kind)
    if isinstance(target, (Vector, Matrix)):
        return ir.Splat(filled(target.scalar, value, span), target, span)
    if isinstance(target, Array):
        elem = filled(target.element, value, span)
        return ir.Construct(target, (elem,) * target.length, span)
    if isinstance(target, Struct):
        return ir.Construct(target, tuple(filled(f.type, value, span) for f in target.fields),
                            span)
    return error_expr(span)
