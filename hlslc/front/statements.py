"""Lowering of statements: AST statements -> IR statements (`switch` in `statements_switch`).

`StatementLowering` is mixed into the lowerer (`hlslc.front.lower`).  `stmt(s, out)` appends
the IR of `s` to `out` and makes `out` the list that expressions hoist their effects into
(`self._pre`, see `front.expr`), so a call inside a condition runs before the statement that
tests it.  Invariants established here:

* every if/loop body is a `Block` of its own scope; a `for` loop's init statements precede
  its `Loop` in an enclosing `Block` (FXC's rule that the init variable outlives the loop is
  `front.loop_scope`'s);
* a loop's condition is a bool scalar; the statements its evaluation needs are the loop's
  `cond_prelude`, its step the `step` block, so both run on every iteration;
* `break`/`continue` appear only inside a loop (a `switch` lowers to ifs or a one-trip loop;
  a `continue` inside one goes through `emit_continue`);
* a local `static` is a module global (`VarKind.STATIC`) only its scope can name, with a
  constant initializer; a `const` local scalar with a constant initializer enters
  `self.consts`; attribute arguments are folded constants (or keyword strings).
"""

from __future__ import annotations

from hlslc.front import ast
from hlslc.front.build import RESOURCE_TYPES
from hlslc.front.convert import ERROR_TYPE, coerce, const_value, error_expr, is_error
from hlslc.front.expr import word_span
from hlslc.front.scope import Scope, VarSym
from hlslc.ir import nodes as ir
from hlslc.ir.types import VOID, Scalar, Void
from hlslc.ir.walk import nodes


class StatementLowering:
    """Statement part of the lowerer; see the module docstring."""

    def stmt(self, s: ast.Stmt, out: list[ir.Stmt]) -> None:
        self._pre = out
        method = getattr(self, "_s_" + type(s).__name__, None)
        if method is None:
            self.diags.error("this kind of statement is not supported", s.span)
            return
        method(s, out)

    def block(self, s: ast.Stmt) -> ir.Block:
        """A statement as a Block of its own scope (if/loop bodies)."""
        saved, saved_pre = self.scope, self._pre
        self.scope = Scope(saved)
        out: list[ir.Stmt] = []
        stmts = s.stmts if isinstance(s, ast.Block) else (s,)
        for sub in stmts:
            self.stmt(sub, out)
        self.scope, self._pre = saved, saved_pre
        return ir.Block(tuple(out), s.span)

    def const_value(self, e: ir.Expr):
        return const_value(e, self.consts)

    def _s_Block(self, s: ast.Block, out: list[ir.Stmt]) -> None:
        out.append(self.block(s))

    def _s_EmptyStmt(self, s, out) -> None:
        pass

    def _s_ExprStmt(self, s: ast.ExprStmt, out) -> None:
        self.effect(s.expr)

    def _s_DeclStmt(self, s: ast.DeclStmt, out) -> None:
        vd = s.decl
        if vd.type.name in RESOURCE_TYPES:
            from hlslc.front import resources  # (feature modules load on first use)

            resources.local_error(self, vd)
            return
        base = self.resolve_type(vd.type)
        const = "const" in vd.modifiers
        for d in vd.declarators:
            t = self.with_dims(base, d.dims, d.init, d.span)
            init, t = self.initializer(d.init, t, d.span)
            var = ir.Var(d.name, t, ir.VarKind.LOCAL, const=const,
                         major=self.major_for(vd.modifiers, t), semantic=d.semantic, span=d.span)
            if self.redefinition(self.scope, d.name, d.span):
                continue
            if "static" in vd.modifiers:
                # A static local keeps its value across calls: it is a module global that
                # only this scope can name, initialised once.
                var = ir.Var(d.name, t, ir.VarKind.STATIC, const=const, major=var.major,
                             span=d.span)
                if init is not None and not is_error(init) and _reads_locals(init):
                    self.diags.error(f"the initializer of static local '{d.name}' must be "
                                     "a constant", d.span)
                    init = error_expr(d.span)
            self.scope.define(d.name, VarSym(var, d.span))
            if t is ERROR_TYPE or (init is not None and is_error(init)):
                continue
            if var.kind is ir.VarKind.STATIC:
                self.statics.append(ir.Global(var, init))
                continue
            if const and init is not None and isinstance(t, Scalar):
                v = const_value(init, self.consts)
                if v is not None:
                    self.consts[var] = v
            out.append(ir.Declare(var, init, d.span))

    def _attrs(self, s) -> tuple[ir.Attribute, ...]:
        return tuple(ir.Attribute(a.name, tuple(self._attr_arg(x, a) for x in a.args))
                     for a in getattr(s, "attributes", ()))

    def _attr_arg(self, x, attr: ast.Attribute):
        """An attribute argument as a value: a constant expression (`TILE * TILE`, a `static
        const`) folds; any other name stays a string (`[domain(tri)]`-style keywords)."""
        if isinstance(x, str):
            if not isinstance(self.scope.lookup(x), VarSym):
                return x
            x = ast.Name(x, attr.span)
        elif not isinstance(x, ast.Expr):
            return x
        saved = self._pre
        self._pre = []  # a constant expression has no statements to hoist
        value = self.const_value(self.expr(x))
        self._pre = saved
        if value is None or isinstance(value, bool):
            self.diags.error(f"argument of attribute '{attr.name}' must be a constant "
                             "number", x.span or attr.span)
            return 0
        return value

    def _s_If(self, s: ast.If, out) -> None:
        cond = self.condition(s.cond)
        then = self.block(s.then)
        orelse = self.block(s.orelse) if s.orelse is not None else None
        if not is_error(cond):
            out.append(ir.If(cond, then, orelse, self._attrs(s), s.span))

    def _loop(self, s, init_stmts, cond_node, step_node, body_node, test_first, out) -> None:
        prelude: list[ir.Stmt] = []
        self._pre = prelude
        cond = self.condition(cond_node) if cond_node is not None else None
        step: list[ir.Stmt] = []
        self._pre = step
        if step_node is not None:
            self.effect(step_node)
        self.loop_depth += 1
        body = self.block(body_node)
        self.loop_depth -= 1
        if cond is not None and is_error(cond):
            return
        loop = ir.Loop(ir.Block(tuple(prelude)), cond, body, ir.Block(tuple(step)), test_first,
                       self._attrs(s), s.span)
        if init_stmts:
            out.append(ir.Block((*init_stmts, loop), s.span))
        else:
            out.append(loop)

    def _s_For(self, s: ast.For, out) -> None:
        saved = self.scope
        self.scope = Scope(saved)
        init_stmts: list[ir.Stmt] = []
        if s.init is not None:
            self.stmt(s.init, init_stmts)
        self._loop(s, init_stmts, s.cond, s.step, s.body, True, out)
        if self.scope.names:  # FXC: the init variable outlives the loop (front.loop_scope)
            from hlslc.front import loop_scope

            loop_scope.leak(self, self.scope, saved)
        self.scope = saved

    def _s_While(self, s: ast.While, out) -> None:
        self._loop(s, [], s.cond, None, s.body, True, out)

    def _s_DoWhile(self, s: ast.DoWhile, out) -> None:
        self._loop(s, [], s.cond, None, s.body, False, out)

    def _s_Break(self, s, out) -> None:
        if self.loop_depth == 0:
            self.diags.error("'break' outside of a loop", word_span(s.span, "break"))
            return
        out.append(ir.Break(s.span))

    def _s_Continue(self, s, out) -> None:
        if not self.emit_continue(s.span, out):  # statements_switch: a loop or a switch's
            self.diags.error("'continue' outside of a loop", word_span(s.span, "continue"))

    def _s_Discard(self, s, out) -> None:
        out.append(ir.Discard(s.span))

    def _s_Return(self, s: ast.Return, out) -> None:
        ret = self.fn.sig.return_type
        name = self.fn.sig.name
        if s.value is None:
            if ret != VOID and self._report_return:
                self.diags.error(f"function '{name}' must return a value of type '{ret}'",
                                 word_span(s.span, "return"))
                return
            out.append(ir.Return(None, s.span))
            return
        value = self.expr(s.value)
        if isinstance(ret, Void):
            if self._report_return and not is_error(value):
                self.diags.error(f"void function '{name}' cannot return a value",
                                 word_span(s.span, "return"))
            return
        value = coerce(value, ret, self.diags, s.value.span)
        if not is_error(value):
            out.append(ir.Return(value, s.span))


def _reads_locals(e: ir.Expr) -> bool:
    """Whether an expression reads a local or parameter (iteratively over its operands)."""
    return any(isinstance(x, ir.Load) and x.var.kind in (ir.VarKind.LOCAL, ir.VarKind.PARAM)
               for x in nodes(e))
