"""Lowering of expressions: AST expressions -> typed, pure IR expressions plus hoisted statements.

`ExprLowering` is mixed into the lowerer (`hlslc.front.lower`), beside its two siblings
`front.access` (members, swizzles, indexing, l-values, assignment, `++`/`--`) and
`front.calls` (calls, constructors by name, overload resolution).  Each AST expression becomes a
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

from hlslc.front import ast
from hlslc.front.convert import (
    ERROR_TYPE,
    coerce,
    common_kind,
    common_shape,
    convert_kind,
    error_expr,
    is_error,
    shaped,
)
from hlslc.front.init_list import filled
from hlslc.front.language import FieldSym
from hlslc.front.scope import FuncSym, ResourceSym, VarSym
from hlslc.ir import nodes as ir
from hlslc.ir.types import (
    BOOL,
    Matrix,
    Scalar,
    ScalarKind,
    Struct,
    Type,
    Vector,
    component_count,
    is_numeric,
    scalar,
    scalar_of,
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
