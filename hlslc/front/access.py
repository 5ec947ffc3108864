"""Lowering of member access, swizzles, indexing, l-values and assignment.

`AccessLowering` is mixed into the lowerer (`hlslc.front.lower`) beside `front.expr`.  The IR
keeps every l-value a chain of `Member`/`Index`/`Swizzle` over one `Load` of a variable, so
`lvalue_error` walks that chain once.  Invariants established here:

* a swizzle is `Swizzle(base, components)` over a non-swizzle base (`v.zyx.xy` folds to
  `v.zy`), never an identity swizzle of a vector; a scalar's `.x` is the scalar;
* a matrix swizzle (`m._m01_m10`, `m._12`) is per-element `Index`+`Swizzle` reads gathered
  by a `Construct`; as an assignment target it goes through a temporary and one store per
  element (the IR has no multi-element matrix l-value);
* an index is an int/uint scalar; a constant index is range-checked against arrays, vectors
  and matrix rows; resources' indexing and properties are `front.resources`';
* an assignment used as a value, `++`/`--` and `op=` are hoisted `Assign`s (`self.emit`);
  the expression's value is the target (or, for postfix, a temporary of the old value).
"""

from __future__ import annotations

import re

from hlslc.front import ast
from hlslc.front.convert import coerce, error_expr, is_error
from hlslc.front.expr import tail_span
from hlslc.ir import nodes as ir
from hlslc.ir.types import (
    INT,
    Array,
    Matrix,
    Scalar,
    ScalarKind,
    Struct,
    Vector,
    is_numeric,
    is_resource,
    scalar,
    scalar_of,
    vector,
)
from hlslc.source import Span

_SWIZZLE_SETS = ("xyzw", "rgba")
_MATRIX_ELEMENT = re.compile(r"_m([0-3])([0-3])|_([1-4])([1-4])")


def _parse_matrix_swizzle(name: str) -> list[tuple[int, int]] | None:
    out, pos = [], 0
    while pos < len(name):
        m = _MATRIX_ELEMENT.match(name, pos)
        if m is None:
            return None
        if m.group(1) is not None:
            out.append((int(m.group(1)), int(m.group(2))))
        else:
            out.append((int(m.group(3)) - 1, int(m.group(4)) - 1))
        pos = m.end()
    return out or None


class AccessLowering:
    """Member access, indexing and assignment; see the module docstring."""

    def lvalue_error(self, target: ir.Expr, node: ast.Expr | None = None) -> str | None:
        """Why `target` cannot be assigned to, or None when it can."""
        e = target
        while True:
            if isinstance(e, ir.Swizzle):
                if len(set(e.components)) != len(e.components):
                    name = node.name if isinstance(node, ast.Member) else \
                        "".join("xyzw"[c] for c in e.components)
                    return f"cannot assign to swizzle '{name}': it repeats a component"
                e = e.base
            elif isinstance(e, (ir.Member, ir.Index)):
                e = e.base
            else:
                break
        if not isinstance(e, ir.Load):
            return "expression is not assignable"
        var = e.var
        if var.kind is ir.VarKind.RESOURCE and (var.const or e is target):
            return f"cannot assign to '{var.name}': it is a read-only resource"
        if var.kind is ir.VarKind.UNIFORM:
            what = "uniforms" if var.cbuffer == "$Globals" else "cbuffer members"
            return f"cannot assign to '{var.name}': {what} are read-only"
        if var.const:
            return f"cannot assign to '{var.name}': it is const"
        return None

    def _target(self, node: ast.Expr) -> ir.Expr:
        target = self.expr(node)
        if is_error(target):
            return target
        why = self.lvalue_error(target, node)
        if why is not None:
            where = node.span
            if "repeats a component" in why and isinstance(node, ast.Member):
                where = tail_span(node.span, node.name)
            self.diags.error(why, where)
            return error_expr(node.span)
        return target

    def _x_Assign(self, node: ast.Assign) -> ir.Expr:
        return self._assign(node)

    def _assign(self, node: ast.Assign) -> ir.Expr:
        if isinstance(node.target, ast.Member):
            elems = _parse_matrix_swizzle(node.target.name)
            if elems is not None and len(elems) > 1:
                return self._matrix_swizzle_assign(node, node.target, elems)
        target = self._target(node.target)
        if is_error(target):
            self.expr(node.value)  # still checked: one diagnostic per mistake, not fewer
            return target
        return self._assign_to(node, target)

    def _assign_to(self, node: ast.Assign, target: ir.Expr) -> ir.Expr:
        value = self._assign_value(node, target)
        if is_error(value):
            return value
        self.emit(ir.Assign(target, value, node.span))
        return target

    def _assign_value(self, node: ast.Assign, target: ir.Expr) -> ir.Expr:
        """The value `node` stores into `target`, converted to its type (`a op= b` reads it)."""
        value = self.expr(node.value)
        if is_error(value):
            return value
        if node.op != "=":
            value = self.binary_op(node.op[:-1], target, value, node.span)
        return coerce(value, target.type, self.diags, node.value.span)

    def _matrix_swizzle_assign(self, node: ast.Assign, member: ast.Member,
                               elems: list[tuple[int, int]]) -> ir.Expr:
        """`m._m12_m21 = v`: the value goes through a temporary, then one store per element
        (the IR has no multi-element matrix l-value; the base is pure once lowered)."""
        base = self.expr(member.base)
        if is_error(base) or not isinstance(base.type, Matrix):
            target = self._target(member)  # not a matrix: the ordinary path says why
            return target if is_error(target) else self._assign_to(node, target)
        where = tail_span(member.span, member.name)
        if len(set(elems)) != len(elems):
            self.diags.error(f"cannot assign to swizzle '{member.name}': it repeats a "
                             "component", where)
            return error_expr(node.span)
        why = self.lvalue_error(base)
        if why is not None:
            self.diags.error(why, member.span)
            return error_expr(node.span)
        current = self._matrix_swizzle(base, member.name, member.span)
        if is_error(current):
            return current
        value = self._assign_value(node, current)
        if is_error(value):
            return value
        tmp = self.temp("_swz", current.type, node.span)
        self.emit(ir.Declare(tmp, value, node.span))
        t = base.type
        for i, (r, c) in enumerate(elems):
            row = ir.Index(base, ir.Literal(INT, r, node.span), t.row_type, node.span)
            dst = ir.Swizzle(row, (c,), t.scalar, node.span)
            src = ir.Swizzle(ir.Load(tmp, node.span), (i,), t.scalar, node.span)
            self.emit(ir.Assign(dst, src, node.span))
        return ir.Load(tmp, node.span)

    def _x_Postfix(self, node: ast.Postfix) -> ir.Expr:
        return self._incdec(node.operand, node.op, True, node.span, want_value=True)

    def _incdec(self, operand: ast.Expr, op: str, postfix: bool, span: Span | None, *,
                want_value: bool) -> ir.Expr:
        target = self._target(operand)
        if is_error(target):
            return target
        t = target.type
        if not is_numeric(t) or scalar_of(t).kind is ScalarKind.BOOL:
            self.diags.error(f"cannot increment or decrement a value of type '{t}'", span)
            return error_expr(span)
        one = coerce(ir.Literal(INT, 1, span), t, self.diags, span)
        new = ir.Binary("+" if op == "++" else "-", target, one, t, span)
        if postfix and want_value:
            old = self.temp("_old", t, span)
            self.emit(ir.Declare(old, target, span))
            self.emit(ir.Assign(target, new, span))
            return ir.Load(old, span)
        self.emit(ir.Assign(target, new, span))
        return target

    # --- member access and indexing -----------------------------------------------------------

    def _x_Member(self, node: ast.Member) -> ir.Expr:
        base = self.expr(node.base)
        if is_error(base):
            return base
        t = base.type
        name = node.name
        span = node.span
        if is_resource(t):  # `tex.Length` (front.resources)
            from hlslc.front import resources  # (feature modules load on first use)

            return resources.member(self, base, name, node)
        if isinstance(t, Struct):
            f = t.field(name)
            if f is None:
                self.diags.error(f"no member named '{name}' in '{t}'", tail_span(span, name))
                return error_expr(span)
            return ir.Member(base, name, f.type, span)
        if isinstance(t, (Scalar, Vector)):
            return self._swizzle(base, name, span)
        if isinstance(t, Matrix):
            return self._matrix_swizzle(base, name, span)
        self.diags.error(f"member reference base type '{t}' is not a struct, vector or matrix",
                         span)
        return error_expr(span)

    def _swizzle(self, base: ir.Expr, name: str, span: Span | None) -> ir.Expr:
        t = base.type
        size = t.size if isinstance(t, Vector) else 1
        where = tail_span(span, name)
        chars = next((s for s in _SWIZZLE_SETS if all(c in s for c in name)), None)
        if chars is None:
            bad = next((c for c in name if c not in "xyzwrgba"), None)
            if bad is None:
                msg = f"invalid swizzle '{name}': cannot mix xyzw and rgba components"
            else:
                msg = f"invalid swizzle '{name}'"
            self.diags.error(msg, where)
            return error_expr(span)
        if len(name) > 4:
            self.diags.error(f"invalid swizzle '{name}': more than 4 components", where)
            return error_expr(span)
        comps = tuple(chars.index(c) for c in name)
        if max(comps) >= size:
            bad = next(c for c in name if chars.index(c) >= size)
            self.diags.error(f"swizzle component '{bad}' is out of range for '{t}'", where)
            return error_expr(span)
        kind = scalar_of(t).kind
        rt = scalar(kind) if len(comps) == 1 else vector(kind, len(comps))
        if isinstance(t, Scalar) and len(comps) == 1:
            return base
        if isinstance(base, ir.Swizzle):  # v.zyx.xy == v.zy
            return ir.Swizzle(base.base, tuple(base.components[c] for c in comps), rt, span)
        if isinstance(t, Vector) and comps == tuple(range(size)):
            return base
        return ir.Swizzle(base, comps, rt, span)

    def _matrix_swizzle(self, base: ir.Expr, name: str, span: Span | None) -> ir.Expr:
        t = base.type
        assert isinstance(t, Matrix)
        where = tail_span(span, name)
        elems = _parse_matrix_swizzle(name)
        if elems is None:
            self.diags.error(f"invalid matrix swizzle '{name}' on '{t}'", where)
            return error_expr(span)
        if len(elems) > 4:
            self.diags.error(f"invalid matrix swizzle '{name}': more than 4 components",
                             where)
            return error_expr(span)
        for r, c in elems:
            if r >= t.rows or c >= t.cols:
                self.diags.error(f"invalid matrix swizzle '{name}': '{t}' has {t.rows} rows "
                                 f"and {t.cols} columns", where)
                return error_expr(span)
        parts = [ir.Swizzle(ir.Index(base, ir.Literal(INT, r, span), t.row_type, span), (c,),
                            t.scalar, span) for r, c in elems]
        if len(parts) == 1:
            return parts[0]
        return ir.Construct(vector(t.scalar.kind, len(parts)), tuple(parts), span)

    def _x_Index(self, node: ast.Index) -> ir.Expr:
        base = self.expr(node.base)
        index = self.expr(node.index)
        span = node.span
        if is_error(base) or is_error(index):
            return error_expr(span)
        t = base.type
        if isinstance(t, Array):
            elem, length = t.element, t.length
        elif isinstance(t, Vector):
            elem, length = t.scalar, t.size
        elif isinstance(t, Matrix):
            elem, length = t.row_type, t.rows
        elif is_resource(t):
            from hlslc.front import resources

            return resources.index(self, base, index, node)
        else:
            self.diags.error(f"cannot index a value of type '{t}'", node.base.span or span)
            return error_expr(span)
        if not (isinstance(index.type, Scalar) and index.type.kind.is_integer):
            index = coerce(index, INT, self.diags, node.index.span)
            if is_error(index):
                return index
        k = self.const_value(index)
        if isinstance(k, int) and not (0 <= k < length):
            self.diags.error(f"index {k} is out of range for '{t}'", node.index.span)
            return error_expr(span)
        return ir.Index(base, index, elem, span)
