"""Lowering of functions: signatures, overload sets, bodies and the whole-program checks.

`FunctionLowering` is mixed into the lowerer (`hlslc.front.lower`).  A function declaration
adds an overload to the `FuncSym` of its name (prototypes first, a definition later; two
overloads may not differ only in their return type); a definition's body is lowered at once
(`front.statements`), in a fresh scope of its parameters -- or, for a struct method
(`front.language`), of the struct's fields.  Hull/domain/geometry functions are set aside
(`front.stages`): an error only when one is the entry point or called.

After the last declaration: recursion and calls of declared-but-undefined functions are
errors (`check_call_graph`), and the entry point must exist and give every parameter and
result a semantic (`check_entry`).  A non-void function whose body can fall off its end is
an error ("not all control paths return a value"), checked conservatively on the IR.

FXC accepts a file whose functions that the entry point never reaches have errors (Luna's
tessellation demos include a lighting file that needs `NUM_DIR_LIGHTS`); DXC and glslang
reject it, and so do we by default.  Under `--lenient-unreachable` (`Options.
lenient_unreachable`) the errors inside such bodies become warnings (`demote_unreachable`),
never silently; the functions are dropped with the rest of what the entry does not reach.
"""

from __future__ import annotations

from hlslc.diagnostics import ERROR, WARNING, Label
from hlslc.front import ast, stages
from hlslc.front.convert import ERROR_TYPE, is_error
from hlslc.front.declarations import _Unsized
from hlslc.front.expr import word_span
from hlslc.front.scope import FuncInfo, FuncSym, Scope, VarSym
from hlslc.ir import nodes as ir
from hlslc.ir.types import VOID, Struct
from hlslc.ir.walk import statements
from hlslc.record import replace
from hlslc.source import Span


class FunctionLowering:
    """Function part of the lowerer; see the module docstring."""

    def _params(self, decl: ast.FunctionDecl):
        params: list[ir.Param] = []
        defaults: list[ir.Expr | None] = []
        for p in decl.params:
            mods = p.modifiers
            if "inout" in mods or ("in" in mods and "out" in mods):
                direction = ir.ParamDir.INOUT
            elif "out" in mods:
                direction = ir.ParamDir.OUT
            else:
                direction = ir.ParamDir.IN
            t = self.with_dims(self.resolve_type(p.type), p.dims, None, p.span)
            if isinstance(t, _Unsized):
                self.diags.error("a parameter array needs a size", p.span)
                t = ERROR_TYPE
            var = ir.Var(p.name or f"_unnamed{len(params)}", t, ir.VarKind.PARAM,
                         const="const" in mods,
                         major=self.major_for(mods, t), semantic=p.semantic, span=p.span)
            params.append(ir.Param(var, direction, p.semantic))
            default = None
            if p.default is not None:
                self._pre = []
                default = self.value(p.default, t) if t is not ERROR_TYPE else None
                if default is not None and is_error(default):
                    default = None
            elif any(d is not None for d in defaults):
                self.diags.error(f"missing default value for parameter '{p.name}'", p.span)
            defaults.append(default)
        return params, defaults

    def function_decl(self, decl: ast.FunctionDecl) -> None:
        other = stages.stage_only(decl)
        if other is not None:  # hull/domain/geometry code: set aside, an error only if used
            if decl.name not in self.stage_only:
                self.stage_only[decl.name] = other
                self.stage_only_at[decl.name] = word_span(decl.span, decl.name)
            return
        ret = self.resolve_type(decl.return_type, allow_void=True)
        params, defaults = self._params(decl)
        if ret is ERROR_TYPE or any(p.var.type is ERROR_TYPE for p in params):
            if decl.body is not None:
                self._check_body_anyway(decl, params)
            return
        sym = self.globals_scope.local(decl.name)
        if sym is not None and not isinstance(sym, FuncSym):
            self.redefinition(self.globals_scope, decl.name, decl.span)
            return
        if sym is None:
            sym = FuncSym([], decl.span)
            self.globals_scope.define(decl.name, sym)
        key = tuple(p.var.type for p in params)
        info = next((o for o in sym.overloads
                     if tuple(p.var.type for p in o.sig.params) == key), None)
        if info is not None:
            if info.sig.return_type != ret:
                self.diags.error(f"functions that differ only in their return type cannot be "
                                 f"overloaded ('{decl.name}')", decl.span,
                                 labels=[Label(info.decl.span, "previous declaration is here")]
                                 if info.decl.span else [])
                return
            if decl.body is not None and info.body is not None:
                prev = word_span(info.defined_at, decl.name)
                self.diags.error(f"redefinition of '{decl.name}'", word_span(decl.span, decl.name),
                                 labels=[Label(prev, "previous definition is here")]
                                 if prev else [])
                return
            if decl.body is None:
                return  # a repeated prototype
        else:
            attrs = self._attrs(decl)
            sig = ir.Signature(decl.name, tuple(params), ret, decl.semantic, attrs,
                               overload=len(sym.overloads), span=decl.span)
            info = FuncInfo(sig, decl, tuple(defaults))
            sym.overloads.append(info)
        if decl.body is not None:
            info.decl = decl
            info.defined_at = decl.span
            self.functions.remove(info) if info in self.functions else None
            self.functions.append(info)
            self.function_body(info, decl, [p.name for p in decl.params])

    def _check_body_anyway(self, decl: ast.FunctionDecl, params: list[ir.Param]) -> None:
        """A function whose signature has errors: check its body for further errors."""
        sig = ir.Signature(decl.name, tuple(params), VOID, span=decl.span)
        info = FuncInfo(sig, decl, tuple(None for _ in params))
        self.function_body(info, decl, [p.name for p in decl.params], report_return=False)

    def function_body(self, info: FuncInfo, decl: ast.FunctionDecl, names: list[str], *,
                      report_return: bool = True) -> None:
        self.fn = info
        self._undeclared = {}
        self._lits = {}
        self.scope = Scope(self.method_scope(info.sig.params) or self.globals_scope)
        for name, p, ap in zip(names, info.sig.params, decl.params, strict=True):
            if not name:
                continue  # an unnamed parameter: nothing can read it
            if not self.redefinition(self.scope, name, ap.span):
                self.scope.define(name, VarSym(p.var, ap.span))
        self._report_return = report_return
        errors_before = self.diags.error_count
        first_diag = len(self.diags.items)
        out: list[ir.Stmt] = []
        for s in decl.body.stmts:
            self.stmt(s, out)
        # Only for a body without errors: a dropped erroneous `return` would otherwise count.
        if report_return and info.sig.return_type != VOID and not _ends_in_return(out) \
                and self.diags.error_count == errors_before:
            self.diags.error(f"not all control paths of '{decl.name}' return a value",
                             word_span(decl.span, decl.name))
        info.body = ir.Block(tuple(out), decl.body.span)
        if self._leaked_loop_vars:  # FXC's for-init scoping (front.loop_scope)
            from hlslc.front import loop_scope

            info.body = loop_scope.hoist_used(info.body, self._leaked_loop_vars)
        self.scope = self.globals_scope
        self.fn = None
        if self.lenient_unreachable:  # the body's own diagnostics, for demote_unreachable
            self._body_diags.append((info, self.diags.items[first_diag:]))

    # --- whole-program checks -----------------------------------------------------------------

    def reached_from(self, entry: ir.Signature) -> list[tuple[ir.Signature, FuncInfo | None]]:
        """The functions `entry` reaches through calls, the entry first, depth first with
        each function's callees in call order; with each its FuncInfo (None for a signature
        without one).  The one walk the stage checks and `--lenient-unreachable` share."""
        by_sig = {f.sig: f for f in self.functions}
        seen: set[ir.Signature] = set()
        order: list[tuple[ir.Signature, FuncInfo | None]] = []
        stack = [entry]
        while stack:
            sig = stack.pop()
            if sig in seen:
                continue
            seen.add(sig)
            info = by_sig.get(sig)
            order.append((sig, info))
            if info is not None:
                stack.extend(reversed([callee for callee, _span in info.calls]))
        return order

    def demote_unreachable(self, entry: ir.Signature | None) -> None:
        """`--lenient-unreachable` (FXC's leniency): the errors reported inside the body of a
        function the entry point never reaches become warnings that say so.  Errors outside
        function bodies (declarations, signatures, the call graph) stay errors."""
        if entry is None:
            return
        reached = {sig for sig, _info in self.reached_from(entry)}
        demote: dict[int, str] = {}
        for info, found in self._body_diags:
            if info.sig in reached:
                continue
            for d in found:
                if d.severity == ERROR:
                    demote[id(d)] = info.sig.name
        items = self.diags.items
        for k, d in enumerate(items):
            name = demote.get(id(d))
            if name is not None:
                items[k] = replace(d, severity=WARNING, message=(
                    f"{d.message} [ignored: '{name}' is not reachable from entry point "
                    f"'{self.entry}'; --lenient-unreachable]"))

    def check_call_graph(self) -> None:
        """Recursion and calls of functions that were declared but never defined."""
        by_sig = {f.sig: f for f in self.functions}
        for f in self.functions:
            for callee, span in f.calls:
                if callee not in by_sig:
                    self.diags.error(f"function '{callee.name}' is declared but never defined",
                                     span)
        state: dict[ir.Signature, int] = {}  # 1 on the stack, 2 done
        reported: set[int] = set()
        for root in self.functions:
            if root.sig in state:
                continue
            # Iterative DFS: (function, index of the next call to follow).
            stack: list[tuple[FuncInfo, int]] = [(root, 0)]
            state[root.sig] = 1
            while stack:
                f, i = stack[-1]
                if i >= len(f.calls):
                    state[f.sig] = 2
                    stack.pop()
                    continue
                stack[-1] = (f, i + 1)
                callee, span = f.calls[i]
                g = by_sig.get(callee)
                if g is None:
                    continue
                st = state.get(callee)
                if st == 1:
                    key = id(span)
                    if key not in reported:
                        reported.add(key)
                        self.diags.error(f"recursive call to '{callee.name}' (recursion is not "
                                         "supported)", span)
                elif st is None:
                    state[callee] = 1
                    stack.append((g, 0))

    def check_entry(self) -> ir.Signature | None:
        if self.entry is None:
            return None
        sym = self.globals_scope.local(self.entry)
        if sym is None and self.entry in self.stage_only:
            self.diags.error(stages.unsupported_entry(self.entry, self.stage_only[self.entry][0]),
                             self.stage_only_at[self.entry])
            return None
        infos = [o for o in sym.overloads if o.body is not None] \
            if isinstance(sym, FuncSym) else []
        if not infos:
            first = self.first_span
            span = Span(first.file, 1, 1) if first is not None else None
            self.diags.error(f"entry point '{self.entry}' not found", span)
            return None
        info = infos[0]
        sig = info.sig
        for p, ap in zip(sig.params, info.decl.params, strict=True):
            if p.semantic is None and "uniform" not in ap.modifiers:
                where = word_span(ap.span, ap.name, last=True)
                if isinstance(p.var.type, Struct):
                    self._field_semantics(p.var.type, f"entry point parameter '{ap.name}'",
                                          where)
                else:
                    self.diags.error(f"entry point parameter '{ap.name}' has no semantic",
                                     where)
        ret = sig.return_type
        if ret != VOID and sig.return_semantic is None:
            where = word_span(sig.span, sig.name)
            if isinstance(ret, Struct):
                self._field_semantics(ret, f"the return value of entry point '{sig.name}'",
                                      where)
            else:
                self.diags.error(f"entry point '{sig.name}' returns '{ret}' without a semantic",
                                 where)
        return sig

    def _field_semantics(self, t: Struct, what: str, span: Span | None) -> None:
        for f in t.fields:
            if f.semantic is not None:
                continue
            if isinstance(f.type, Struct):
                self._field_semantics(f.type, what, span)
            else:
                self.diags.error(f"field '{f.name}' of '{t.name}' has no semantic ({what})",
                                 span)


def _ends_in_return(stmts: list[ir.Stmt] | tuple[ir.Stmt, ...]) -> bool:
    """Whether control cannot fall off the end of `stmts` (a conservative check)."""
    for s in reversed(stmts):
        if isinstance(s, (ir.Return, ir.Discard)):
            return True
        if isinstance(s, ir.Block):
            if _ends_in_return(s.stmts):
                return True
            continue
        if isinstance(s, ir.If):
            return s.orelse is not None and _ends_in_return(s.then.stmts) \
                and _ends_in_return(s.orelse.stmts)
        if isinstance(s, ir.Loop):
            # An endless loop without a break ends the function only through its returns.
            endless = s.cond is None or (isinstance(s.cond, ir.Literal) and s.cond.value is True)
            if endless:
                return not _has_break(s.body)
            # A do/while runs its body once: a body that returns (with no break or continue
            # to reach the test) ends the function, whatever the condition.
            return not s.test_first and _ends_in_return(s.body.stmts) \
                and not _has_break(s.body, ir.Continue)
        return False
    return False


def _has_break(block: ir.Block, also: type | None = None) -> bool:
    # Breaks inside nested loops leave only those loops.
    kinds = (ir.Break,) if also is None else (ir.Break, also)
    return any(isinstance(s, kinds) for s in statements(block, into_loops=False))
