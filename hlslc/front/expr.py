"""Lowering of expressions: AST expressions -> typed, pure IR expressions plus hoisted statements.

`ExprLowering` is mixed into the lowerer (`hlslc.front.lower`).  Each AST expression becomes a
pure IR expression; whatever has an effect is hoisted into statements appended to `self._pre`
(the statement list being built, a loop's `cond_prelude` or its `step`) *before* the statement
that uses the value: user calls become `Call` statements storing into a fresh local, `x++`,
`a += b` and assignments used as values become `Assign` statements.  HLSL 5.x evaluates both
operands of `&&`, `||` and `?:`, so hoisting their calls unconditionally keeps the semantics.

Literal tracking: an unsuffixed float literal adopts the float kind of the other operand
(`h * 2.0` is half).  Such literals are remembered by identity in `self._lits`.

Recursion is one or two Python frames per AST level; left-leaning operator chains (`a+b+c+...`,
which the parser builds without a nesting limit) are walked iteratively.
"""

from __future__ import annotations

import re

from hlslc.front import ast, compute, resources, stages
from hlslc.front.convert import (
    ERROR_TYPE,
    coerce,
    common_kind,
    common_shape,
    conversion_cost,
    convert_kind,
    error_expr,
    is_error,
    shaped,
)
from hlslc.front.init_list import filled
from hlslc.front.intrinsic_resolve import resolve_intrinsic
from hlslc.front.language import SPECIAL_CALLS, FieldSym
from hlslc.front.scope import FuncInfo, FuncSym, ResourceSym, TypeSym, VarSym
from hlslc.ir import nodes as ir
from hlslc.ir.intrinsics import lookup as lookup_intrinsic
from hlslc.ir.types import (
    BOOL,
    INT,
    VOID,
    Array,
    Matrix,
    Scalar,
    ScalarKind,
    Struct,
    Type,
    Vector,
    builtin_type,
    component_count,
    is_numeric,
    is_resource,
    scalar,
    scalar_of,
    vector,
    with_scalar,
)
from hlslc.source import Span

_INF = float("inf")  # math.isinf without importing math (a shared library) in every compile

RESOURCE_ERROR = "this use of a texture, sampler or buffer object is not supported"

_ARITH = ("+", "-", "*", "/", "%")
_BITWISE = ("&", "|", "^", "<<", ">>")
_COMPARE = ("<", ">", "<=", ">=", "==", "!=")
_LOGICAL = ("&&", "||")

_SWIZZLE_SETS = ("xyzw", "rgba")
_WORD_CHARS = frozenset("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_")
_MATRIX_ELEMENT = re.compile(r"_m([0-3])([0-3])|_([1-4])([1-4])")


def word_span(span: Span | None, word: str, *, last: bool = False) -> Span | None:
    """The span of `word` (a name or an operator) inside `span`'s first line: the member
    name of `base.name`, the callee of a call, the declared name of a declarator.  Falls back
    to `span` itself (e.g. for text that came out of a macro)."""
    if span is None or not word:
        return span
    text = span.file.line_text(span.line)
    start = span.col - 1
    seg = text[start:start + span.length]
    # str.find, not a regex per word: compiling those cost milliseconds of every process.
    whole_word = word[0].isalnum() or word[0] == "_"
    n = len(word)
    pos = seg.rfind(word) if last else seg.find(word)
    while pos >= 0:
        if not whole_word or (
                (pos == 0 or seg[pos - 1] not in _WORD_CHARS)
                and (pos + n == len(seg) or seg[pos + n] not in _WORD_CHARS)):
            return Span(span.file, span.line, start + pos + 1, n)
        pos = seg.rfind(word, 0, pos + n - 1) if last else seg.find(word, pos + 1)
    return span


def tail_span(span: Span | None, name: str) -> Span | None:
    return word_span(span, name, last=True)


def operator_span(node: ast.Binary | ast.Assign, op: str) -> Span | None:
    """The operator of a binary expression: the last `op` before the right operand."""
    span = node.span
    rhs = node.rhs if isinstance(node, ast.Binary) else node.value
    if span is None or rhs.span is None or rhs.span.line != span.line \
            or rhs.span.file is not span.file:
        return span
    text = span.file.line_text(span.line)
    at = text.rfind(op, span.col - 1, rhs.span.col - 1)
    if at < 0:
        return span
    return Span(span.file, span.line, at + 1, len(op))


def callee_span(node: ast.Call) -> Span | None:
    if isinstance(node.callee, ast.TypeRef):
        return node.callee.span or node.span
    return word_span(node.span, node.callee)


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


class ExprLowering:
    """Expression half of the lowerer; see the module docstring."""

    # --- entry points used by statements ------------------------------------------------------

    def expr(self, node: ast.Expr) -> ir.Expr:
        method = getattr(self, "_x_" + type(node).__name__, None)
        if method is None:
            self.diags.error("this kind of expression is not supported", node.span)
            return error_expr(node.span)
        return method(node)

    def value(self, node: ast.Expr, target: Type) -> ir.Expr:
        return coerce(self.expr(node), target, self.diags, node.span)

    def condition(self, node: ast.Expr) -> ir.Expr:
        """A bool scalar for `if`, loops and `?:` with a scalar condition."""
        return coerce(self.expr(node), BOOL, self.diags, node.span)

    def effect(self, node: ast.Expr) -> None:
        """Lower an expression evaluated only for its effects (an expression statement)."""
        if isinstance(node, ast.Assign):
            self._assign(node)
        elif isinstance(node, ast.Postfix) or (isinstance(node, ast.Unary)
                                               and node.op in ("++", "--")):
            self._incdec(node.operand, node.op, isinstance(node, ast.Postfix), node.span,
                         want_value=False)
        elif isinstance(node, ast.Call):
            self._x_Call(node, want_result=False)
        elif isinstance(node, ast.Comma):
            for e in node.exprs:
                self.effect(e)
        else:
            self.expr(node)  # no effect of its own; hoisted calls inside it still run

    def is_literal(self, e: ir.Expr) -> bool:
        return self._lits.get(id(e)) is e

    def _literal(self, e: ir.Literal) -> ir.Literal:
        self._lits[id(e)] = e
        return e

    def emit(self, stmt: ir.Stmt) -> None:
        self._pre.append(stmt)

    def temp(self, name: str, t: Type, span: Span | None) -> ir.Var:
        return ir.Var(name, t, ir.VarKind.LOCAL, major=self.major_for((), t), span=span)

    # --- names and literals -------------------------------------------------------------------

    def _x_Name(self, node: ast.Name) -> ir.Expr:
        sym = self.scope.lookup(node.name)
        if isinstance(sym, VarSym):
            return ir.Load(sym.var, node.span)
        if isinstance(sym, FieldSym):  # a field inside a member function (front.language)
            return self.field_ref(sym, node.span)
        if sym is None:
            if node.name not in self._undeclared:
                self._undeclared[node.name] = True
                self.diags.error(f"use of undeclared identifier '{node.name}'", node.span)
        elif isinstance(sym, ResourceSym):
            self.diags.error(RESOURCE_ERROR, node.span)
        elif isinstance(sym, FuncSym):
            self.diags.error(f"function '{node.name}' cannot be used as a value", node.span)
        else:
            self.diags.error(f"'{node.name}' is a type, not a value", node.span)
        return error_expr(node.span)

    def _x_IntLit(self, node: ast.IntLit) -> ir.Expr:
        unsigned = "u" in node.suffix or 0x7FFFFFFF < node.value <= 0xFFFFFFFF
        kind = ScalarKind.UINT if unsigned else ScalarKind.INT
        if node.value > 0xFFFFFFFF:
            self.diags.warning("integer literal is too large; it is truncated to 32 bits",
                               node.span)
        from hlslc.front.convert import convert_value

        return ir.Literal(scalar(kind), convert_value(node.value, kind), node.span)

    def _x_FloatLit(self, node: ast.FloatLit) -> ir.Expr:
        kind = {"h": ScalarKind.HALF, "l": ScalarKind.DOUBLE}.get(node.suffix, ScalarKind.FLOAT)
        value = float(node.value)
        if abs(value) == _INF:
            self.diags.warning("floating-point literal is too large; it is treated as infinity",
                               node.span)
        lit = ir.Literal(scalar(kind), value, node.span)
        return self._literal(lit) if node.suffix == "" else lit

    def _x_BoolLit(self, node: ast.BoolLit) -> ir.Expr:
        return ir.Literal(BOOL, bool(node.value), node.span)

    # --- operators ----------------------------------------------------------------------------

    def _x_Unary(self, node: ast.Unary) -> ir.Expr:
        if node.op in ("++", "--"):
            return self._incdec(node.operand, node.op, False, node.span, want_value=True)
        operand = self.expr(node.operand)
        return self.unary_op(node.op, operand, node.span)

    def unary_op(self, op: str, operand: ir.Expr, span: Span | None) -> ir.Expr:
        t = operand.type
        if is_error(operand):
            return operand
        if not is_numeric(t):
            self.diags.error(f"invalid argument type '{t}' to unary operator '{op}'", span)
            return error_expr(span)
        kind = scalar_of(t).kind
        if op == "!":
            bools = with_scalar(t, ScalarKind.BOOL)
            return ir.Unary("!", convert_kind(operand, ScalarKind.BOOL), bools, span)
        if op == "~":
            if kind.is_float:
                self.diags.error(f"operator '~' needs an integer operand, not '{t}'", span)
                return error_expr(span)
            if kind is ScalarKind.BOOL:
                operand = convert_kind(operand, ScalarKind.INT)
            return ir.Unary("~", operand, operand.type, span)
        if kind is ScalarKind.BOOL:
            operand = convert_kind(operand, ScalarKind.INT)
        if op == "+":
            return operand
        if isinstance(operand, ir.Literal) and kind is not ScalarKind.UINT:
            folded = ir.Literal(operand.type, -operand.value, span)
            return self._literal(folded) if self.is_literal(operand) else folded
        return ir.Unary("-", operand, operand.type, span)

    def _x_Binary(self, node: ast.Binary) -> ir.Expr:
        spine = []
        n: ast.Expr = node
        while isinstance(n, ast.Binary):
            spine.append(n)
            n = n.lhs
        acc = self.expr(n)
        for b in reversed(spine):
            rhs = self.expr(b.rhs)
            acc = self.binary_op(b.op, acc, rhs, b.span, operator_span(b, b.op))
        return acc

    def binary_op(self, op: str, lhs: ir.Expr, rhs: ir.Expr, span: Span | None,
                  op_span: Span | None = None) -> ir.Expr:
        """`lhs op rhs` with HLSL's operand conversions; errors point at `op_span`."""
        where = op_span or span
        if is_error(lhs) or is_error(rhs):
            return error_expr(span)
        tl, tr = lhs.type, rhs.type
        if not (is_numeric(tl) and is_numeric(tr)):
            self.diags.error(f"invalid operands to binary '{op}' ('{tl}' and '{tr}')", where)
            return error_expr(span)
        shape = common_shape([tl, tr])
        if isinstance(shape, str):
            self.diags.error(f"invalid operands to binary '{op}': {shape}", where)
            return error_expr(span)
        if op in ("<<", ">>"):
            kind = scalar_of(tl).kind
        else:
            kind = common_kind([tl, tr], [self.is_literal(lhs), self.is_literal(rhs)])
        if op in _LOGICAL:
            kind = ScalarKind.BOOL
        elif op in _BITWISE:
            if kind.is_float or (op in ("<<", ">>") and scalar_of(tr).kind.is_float):
                self.diags.error(f"operator '{op}' needs integer operands, not '{tl}' and "
                                 f"'{tr}'", where)
                return error_expr(span)
            if kind is ScalarKind.BOOL:
                kind = ScalarKind.INT
        elif op in _ARITH and kind is ScalarKind.BOOL:
            kind = ScalarKind.INT
        t = shaped(kind, shape)
        a = coerce(lhs, t, self.diags, lhs.span or span)
        b = coerce(rhs, t, self.diags, rhs.span or span)
        result = with_scalar(t, ScalarKind.BOOL) if op in _COMPARE else t
        if op in ("/", "%") and not kind.is_float and self._zero_divisor(a, b, op, where):
            return error_expr(span)
        return ir.Binary(op, a, b, result, span)

    def _zero_divisor(self, a: ir.Expr, b: ir.Expr, op: str, where: Span | None) -> bool:
        """Integer `/` or `%` by a constant zero: an error when the dividend is constant too
        (as FXC's X4010 and clang's constant evaluator in dxc), else a warning (D3D defines
        the run-time result, but nobody means it)."""
        parts = b.args if isinstance(b, ir.Construct) else (b.value,) if isinstance(
            b, ir.Splat) else (b,)
        if not any(self.const_value(p) == 0 for p in parts if isinstance(p.type, Scalar)):
            return False
        what = "division" if op == "/" else "remainder"
        lhs = a.value if isinstance(a, ir.Splat) else a
        if isinstance(lhs.type, Scalar) and self.const_value(lhs) is not None:
            self.diags.error(f"{what} by zero in a constant expression", where)
            return True
        self.diags.warning(f"{what} by zero: D3D defines the result, but it is rarely meant",
                           where)
        return False

    def _x_Conditional(self, node: ast.Conditional) -> ir.Expr:
        cond = self.expr(node.cond)
        a = self.expr(node.true)
        b = self.expr(node.false)
        if is_error(cond) or is_error(a) or is_error(b):
            return error_expr(node.span)
        if not (is_numeric(a.type) and is_numeric(b.type)):
            what = a.type if not is_numeric(a.type) else b.type
            self.diags.error("conditional operator only supports results with numeric scalar, "
                             f"vector, or matrix types, not '{what}'", node.span)
            return error_expr(node.span)
        # A vector or matrix condition selects per component, so it takes part in the result
        # shape: `(a > b) ? 1.0 : -1.0` with float3 a, b is a float3.
        per_component = is_numeric(cond.type) and component_count(cond.type) > 1
        operands = [cond.type, a.type, b.type] if per_component else [a.type, b.type]
        shape = common_shape(operands)
        if isinstance(shape, str):
            self.diags.error(f"incompatible operand types in '?:': {shape}", node.span)
            return error_expr(node.span)
        kind = common_kind([a.type, b.type], [self.is_literal(a), self.is_literal(b)])
        t = shaped(kind, shape)
        a = coerce(a, t, self.diags, a.span)
        b = coerce(b, t, self.diags, b.span)
        cond_type = with_scalar(t, ScalarKind.BOOL) if per_component else BOOL
        cond = coerce(cond, cond_type, self.diags, node.cond.span)
        if is_error(cond):
            return cond
        return ir.Select(cond, a, b, t, node.span)

    def _x_Comma(self, node: ast.Comma) -> ir.Expr:
        for e in node.exprs[:-1]:
            self.effect(e)
        return self.expr(node.exprs[-1])

    # --- assignment ---------------------------------------------------------------------------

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

    # --- casts and constructors ---------------------------------------------------------------

    def _x_Cast(self, node: ast.Cast) -> ir.Expr:
        target = self.resolve_type(node.type)
        operand = self.expr(node.operand)
        if target is ERROR_TYPE or is_error(operand):
            return error_expr(node.span)
        if node.dims:
            self.diags.error("casts to array types are not supported", node.span)
            return error_expr(node.span)
        src = operand.type
        if isinstance(target, Struct) and src != target:
            if isinstance(src, Scalar) or (is_numeric(src) and component_count(src) == 1):
                value = coerce(operand, src if isinstance(src, Scalar) else src.scalar,
                               self.diags, node.span, explicit=True)
                return filled(target, value, node.span)
        return coerce(operand, target, self.diags, node.span, explicit=True)

    def construct(self, target: Type, args: list[ir.Expr], span: Span | None,
                  name_span: Span | None = None) -> ir.Expr:
        if any(is_error(a) for a in args):
            return error_expr(span)
        if not isinstance(target, (Scalar, Vector, Matrix)):
            self.diags.error(f"'{target}' has no constructor; use an initializer list",
                             name_span or span)
            return error_expr(span)
        for a in args:
            if not is_numeric(a.type):
                self.diags.error(f"cannot use a value of type '{a.type}' to construct "
                                 f"'{target}'", a.span or span)
                return error_expr(span)
        need = component_count(target)
        have = sum(component_count(a.type) for a in args)
        if have != need:
            few = "few" if have < need else "many"
            self.diags.error(f"too {few} components for '{target}' constructor: "
                             f"{have} given, {need} expected", name_span or span)
            return error_expr(span)
        kind = scalar_of(target).kind
        if len(args) == 1:
            return coerce(args[0], target, self.diags, span, explicit=True)
        return ir.Construct(target, tuple(convert_kind(a, kind) for a in args), span)

    # --- calls --------------------------------------------------------------------------------

    def _x_MethodCall(self, node: ast.MethodCall) -> ir.Expr:
        if resources.is_resource_base(self, node.base):
            return resources.method_call(self, node)
        method = self.struct_method_call(node)  # front.language: struct member functions
        if method is not None:
            return method
        self.diags.error(RESOURCE_ERROR, node.base.span or node.span)
        return error_expr(node.span)

    def _x_Call(self, node: ast.Call, want_result: bool = True) -> ir.Expr:
        callee = node.callee
        where = callee_span(node)
        if isinstance(callee, ast.TypeRef):
            target = self.resolve_type(callee)
            args = [self.expr(a) for a in node.args]
            if target is ERROR_TYPE:
                return error_expr(node.span)
            return self.construct(target, args, node.span, where)
        bt = builtin_type(callee)
        if bt is not None:
            return self.construct(bt, [self.expr(a) for a in node.args], node.span, where)
        sym = self.scope.lookup(callee)
        if isinstance(sym, FuncSym):
            return self._user_call(callee, sym, node, want_result)
        if isinstance(sym, TypeSym):
            return self.construct(sym.type, [self.expr(a) for a in node.args], node.span, where)
        if isinstance(sym, ResourceSym):
            self.diags.error(RESOURCE_ERROR, where)
            return error_expr(node.span)
        if isinstance(sym, VarSym):
            self.diags.error(f"called object '{callee}' of type '{sym.var.type}' is not a "
                             "function", where)
            return error_expr(node.span)
        if callee in SPECIAL_CALLS:  # front.language: frexp, modf, select, noise
            return self.special_call(callee, node)
        if callee in compute.CALLS:  # barriers and atomics: statements (front.compute)
            return compute.call(self, callee, node, want_result, where)
        defn = lookup_intrinsic(callee)
        if callee in resources.FREE_FUNCTIONS:  # clip, ddx...: pixel-shader operations
            return resources.free_call(self, callee, node, want_result, defn)
        if defn is None:
            if callee not in self._undeclared:
                self._undeclared[callee] = True
                other = self.stage_only.get(callee)  # front.stages: set-aside HS/DS/GS code
                self.diags.error(stages.stage_only_call(callee, *other) if other else
                                 f"use of undeclared identifier '{callee}'", where)
            return error_expr(node.span)
        args = [self.expr(a) for a in node.args]
        literal = [self.is_literal(a) for a in args]
        return resolve_intrinsic(defn, args, literal, self.diags, node.span, where)

    def _user_call(self, name: str, sym: FuncSym, node: ast.Call, want_result: bool) -> ir.Expr:
        span = node.span
        args = [self.expr(a) for a in node.args]
        if any(is_error(a) for a in args):
            return error_expr(span)
        info = self._pick_overload(name, sym, args, callee_span(node))
        if info is None:
            return error_expr(span)
        sig = info.sig
        if self.fn is None:
            self.diags.error(f"cannot call function '{name}' in a global initializer", span)
            return error_expr(span)
        call_args: list[ir.Expr] = []
        copy_back: list[ir.Stmt] = []
        for i, p in enumerate(sig.params):
            ptype = p.var.type
            if i >= len(args):
                default = info.defaults[i]
                assert default is not None  # _pick_overload checked the count
                call_args.append(default)
                continue
            arg, arg_span = args[i], node.args[i].span
            if p.direction is ir.ParamDir.IN:
                call_args.append(coerce(arg, ptype, self.diags, arg_span))
                continue
            why = self.lvalue_error(arg)
            if why is not None:
                if why == "expression is not assignable":
                    why = (f"argument for {p.direction.value} parameter '{p.var.name}' of "
                           f"'{name}' must be an l-value")
                self.diags.error(why, arg_span)
                return error_expr(span)
            if arg.type == ptype:
                call_args.append(arg)
                continue
            # A conversion in both directions through a temporary, as HLSL copies out.
            tmp = self.temp("_arg", ptype, arg_span)
            init = (coerce(arg, ptype, self.diags, arg_span)
                    if p.direction is ir.ParamDir.INOUT else None)
            self.emit(ir.Declare(tmp, init, arg_span))
            call_args.append(ir.Load(tmp, arg_span))
            back = coerce(ir.Load(tmp, arg_span), arg.type, self.diags, arg_span)
            copy_back.append(ir.Assign(arg, back, arg_span))
        if any(is_error(a) for a in call_args):
            return error_expr(span)
        self.fn.calls.append((sig, callee_span(node)))
        result = None
        value: ir.Expr | None = None
        if sig.return_type != VOID and want_result:
            result = self.temp(f"_{name}", sig.return_type, span)
            self.emit(ir.Declare(result, None, span))
            value = ir.Load(result, span)
        self.emit(ir.Call(sig, tuple(call_args), result, span))
        for stmt in copy_back:
            self.emit(stmt)
        if value is None:
            if want_result:
                self.diags.error(f"function '{name}' returns void; its result cannot be used",
                                 span)
                return error_expr(span)
            return ir.Literal(VOID, 0, span)  # never read: the call is a statement
        return value

    def _pick_overload(self, name: str, sym: FuncSym, args: list[ir.Expr],
                       span: Span | None) -> FuncInfo | None:
        viable: list[tuple[FuncInfo, list[int]]] = []
        for info in sym.overloads:
            params = info.sig.params
            required = sum(1 for d in info.defaults if d is None)
            if not (required <= len(args) <= len(params)):
                continue
            costs = []
            for a, p in zip(args, params, strict=False):
                if p.direction is ir.ParamDir.OUT:
                    c = conversion_cost(p.var.type, a.type)
                else:
                    c = conversion_cost(a.type, p.var.type)
                    if c is not None and p.direction is ir.ParamDir.INOUT:
                        back = conversion_cost(p.var.type, a.type)
                        c = None if back is None else max(c, back)
                if c is None:
                    break
                costs.append(c)
            else:
                viable.append((info, costs))
        arg_text = ", ".join(f"'{a.type}'" for a in args)
        if not viable:
            if not any(len(o.sig.params) >= len(args)
                       and sum(1 for d in o.defaults if d is None) <= len(args)
                       for o in sym.overloads):
                n = len(args)
                self.diags.error(f"no overload of '{name}' takes {n} {_plural(n)}", span)
                return None
            notes = [f"candidate: {_describe(o.sig)}" for o in sym.overloads]
            self.diags.error(f"no matching function for call to '{name}' with arguments "
                             f"({arg_text})", span, notes=notes)
            return None
        # DXC ranks user-function candidates by the sum of their arguments' conversion scores
        # (not C++'s per-argument dominance, which clang's HLSL adopts): F(float3, float3,
        # float) beats F(float, float, float) for (float3, float, float), one splat against
        # one truncation.  LLVM wg-hlsl, "Overload Resolution" (DXC's approach).
        low = min(sum(costs) for _info, costs in viable)
        best = [v for v in viable if sum(v[1]) == low]
        if len(best) != 1:
            self.diags.error(f"call to '{name}' is ambiguous", span)
            return None
        return best[0][0]

    # --- member access and indexing -----------------------------------------------------------

    def _x_Member(self, node: ast.Member) -> ir.Expr:
        base = self.expr(node.base)
        if is_error(base):
            return base
        t = base.type
        name = node.name
        span = node.span
        if is_resource(t):  # `tex.Length` (front.resources)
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


def _plural(n: int) -> str:
    return "argument" if n == 1 else "arguments"


def _describe(sig: ir.Signature) -> str:
    ps = ", ".join(f"{p.direction.value} {p.var.type} {p.var.name}" for p in sig.params)
    return f"{sig.return_type} {sig.name}({ps})"

