"""Lowering of the HLSL features real code uses beyond the lighting subset (R3, issue 11.5).

Mixed into the lowerer (`hlslc.front.lower`) as `LanguageLowering`; `expr.py` and `lower.py`
call in through three small hooks:

* `special_call` -- intrinsics that are not plain rows of `hlslc.ir.intrinsics`:
  `frexp(x, out e)` and `modf(x, out i)` (an `out` operand: the call becomes an assignment of
  `frexp_exp`/`modf_int` to the l-value and the value `frexp_mant`/`modf_frac`), `select(c,
  a, b)` (HLSL 2021: the per-component `?:`), and `noise`, rejected with a clear error.
* struct member functions -- `struct S { float v; float Get() { return v; } };` lowers each
  method to a function `S_Get` with the object as its first parameter `this` (`inout` when
  the body may write a field, else `in`, so a method of a cbuffer struct can be called);
  inside, a field name reads `this.field` (`FieldSym`) and a call `Other()` of a sibling
  method -- declared before or after it: every method is declared before any body is
  lowered -- is `this.Other()`.  `s.Get()` is a call of it with `s`
  first.  No inheritance, no static members.
* `min16float`, `min10float`, `min16int`, `min12int`, `min16uint` are float, int and uint:
  the minimum precision is a lower bound an implementation may exceed, so computing at 32 bits
  is conforming; one warning per compilation says so (docs/semantics.md).
"""

from __future__ import annotations

from hlslc.front import ast
from hlslc.front.convert import coerce, error_expr, is_error
from hlslc.front.scope import FuncSym, Scope
from hlslc.ir import nodes as ir
from hlslc.ir.types import VOID, Scalar, ScalarKind, Struct, Vector, scalar, vector, with_scalar
from hlslc.record import Record, fields, replace
from hlslc.source import Span

SPECIAL_CALLS = frozenset(("frexp", "modf", "select", "noise", "asuint"))

MIN_PRECISION = {"min16float": "float", "min10float": "float", "min16int": "int",
                 "min12int": "int", "min16uint": "uint"}


class FieldSym(Record, frozen=False):
    """A field of `this` named without `this.` inside a member function."""

    this: ir.Var
    name: str
    type: object
    span: Span | None


class LanguageLowering:
    """See the module docstring."""

    # --- calls with an out operand, select, noise ---------------------------------------------

    def special_call(self, callee: str, node: ast.Call) -> ir.Expr:
        where = node.span
        if callee == "noise":
            self.diags.error("'noise' is not supported: it exists only in the legacy tx_1_0 "
                             "texture-fill profile, not in any shader stage", where)
            return error_expr(node.span)
        if callee == "asuint":
            return self._asuint(node)
        if callee == "select":
            if len(node.args) != 3:
                n = len(node.args)
                self.diags.error(f"no overload of 'select' takes {n} argument"
                                 f"{'' if n == 1 else 's'}", where)
                return error_expr(node.span)
            cond = ast.Conditional(*node.args, span=node.span)
            return self._x_Conditional(cond)
        if len(node.args) != 2:
            n = len(node.args)
            self.diags.error(f"no overload of '{callee}' takes {n} argument"
                             f"{'' if n == 1 else 's'}", where)
            return error_expr(node.span)
        from hlslc.front.intrinsic_resolve import resolve_intrinsic
        from hlslc.ir.intrinsics import HELPERS

        x = self.expr(node.args[0])
        target = self._target(node.args[1])
        if is_error(x) or is_error(target):
            return error_expr(node.span)
        first, second = ("frexp_mant", "frexp_exp") if callee == "frexp" else \
            ("modf_frac", "modf_int")
        value = resolve_intrinsic(HELPERS[first], [x], [self.is_literal(x)], self.diags,
                                  node.span, where)
        if is_error(value):
            return value
        x = coerce(x, value.type, self.diags, node.args[0].span)
        if not _simple(x):
            tmp = self.temp(f"_{callee}", x.type, node.span)
            self.emit(ir.Declare(tmp, x, node.span))
            x = ir.Load(tmp, node.span)
            value = ir.Intrinsic(first, (x,), value.type, node.span)
        other = ir.Intrinsic(second, (x,), value.type, node.span)
        # The value first (a temporary): `e` may alias `x` (`x = frexp(x, x)` is legal).
        result = self.temp(f"_{callee}", value.type, node.span)
        self.emit(ir.Declare(result, value, node.span))
        self.emit(ir.Assign(target, coerce(other, target.type, self.diags, node.args[1].span),
                            node.span))
        return ir.Load(result, node.span)

    # --- minimum-precision types -------------------------------------------------------------

    def min_precision(self, name: str, span: Span | None) -> str:
        """`min16float3` -> `float3` &c., with one warning per compilation."""
        for prefix, base in MIN_PRECISION.items():
            if name.startswith(prefix):
                if not getattr(self, "_min_precision_noted", False):
                    self._min_precision_noted = True
                    self.diags.warning(f"'{prefix}' and the other minimum-precision types are "
                                       "computed at 32 bits (a conforming choice: the precision "
                                       "is a lower bound)", span)
                return base + name[len(prefix):]
        return name

    # --- local, anonymous and declaring struct definitions --------------------------------------

    def struct_name(self, decl: ast.StructDecl) -> tuple[ast.StructDecl, str]:
        """`decl` with a name (an anonymous struct gets `_anonN`) and the IR name of its type,
        made unique among the module's structs (two functions may each define a local `L`)."""
        taken = {s.name for s in self.structs}
        name = decl.name
        if not name:
            name = f"_anon{len(taken)}"
            decl = ast.StructDecl(name, decl.fields, decl.methods, decl.declarators,
                                  decl.modifiers, span=decl.span)
        ir_name, n = name, 1
        while ir_name in taken:
            ir_name, n = f"{name}_{n}", n + 1
        return decl, ir_name

    def struct_extras(self, decl: ast.StructDecl, st: Struct) -> None:
        """Methods (file scope only), then the variables the definition declares."""
        if decl.methods:
            if self.fn is not None:
                self.diags.error("a struct defined inside a function cannot have member "
                                 "functions", decl.methods[0].span)
            else:
                saved_pre = self._pre
                self.struct_methods(decl, st)
                self._pre = saved_pre
        if decl.declarators:
            vd = ast.VarDecl(decl.modifiers, ast.TypeRef(decl.name, span=decl.span),
                             decl.declarators, span=decl.span)
            if self.fn is not None:
                self._s_DeclStmt(ast.DeclStmt(vd, span=decl.span), self._pre)
            else:
                self.global_decl(vd)

    def _s_StructDecl(self, s: ast.StructDecl, out: list[ir.Stmt]) -> None:
        self._pre = out
        self.struct_decl(s)

    def _asuint(self, node: ast.Call) -> ir.Expr:
        """`asuint(x)` as the table's row; `asuint(double d, out uint lo, out uint hi)` as
        the words of `raw_double_bits` stored into `lo` and `hi` (a void call)."""
        from hlslc.front.intrinsic_resolve import resolve_intrinsic
        from hlslc.ir.intrinsics import lookup

        where = node.span
        if len(node.args) != 3:
            args = [self.expr(a) for a in node.args]
            return resolve_intrinsic(lookup("asuint"), args, [self.is_literal(a) for a in args],
                                     self.diags, node.span, where)
        d = self.expr(node.args[0])
        lo, hi = self._target(node.args[1]), self._target(node.args[2])
        if is_error(d) or is_error(lo) or is_error(hi):
            return error_expr(node.span)
        n = d.type.size if isinstance(d.type, Vector) else 1
        if not isinstance(d.type, (Scalar, Vector)):
            self.diags.error("'asuint' with 3 arguments takes a double scalar or vector", where)
            return error_expr(node.span)
        dt = with_scalar(d.type, ScalarKind.DOUBLE)
        d = coerce(d, dt, self.diags, node.args[0].span)
        tmp = self.temp("_asuint", dt, node.span)
        self.emit(ir.Declare(tmp, d, node.span))
        u2 = vector(ScalarKind.UINT, 2)
        words = []
        for i in range(n):
            comp = ir.Load(tmp, node.span) if n == 1 else ir.Swizzle(
                ir.Load(tmp, node.span), (i,), scalar(ScalarKind.DOUBLE), node.span)
            words.append(ir.Intrinsic("raw_double_bits", (comp,), u2, node.span))
        ut = with_scalar(dt, ScalarKind.UINT)
        for target, k, arg in ((lo, 0, node.args[1]), (hi, 1, node.args[2])):
            parts = [ir.Swizzle(w, (k,), scalar(ScalarKind.UINT), node.span) for w in words]
            value = parts[0] if n == 1 else ir.Construct(ut, tuple(parts), node.span)
            self.emit(ir.Assign(target, coerce(value, target.type, self.diags, arg.span),
                                node.span))
        return ir.Literal(VOID, 0, node.span)

    # --- member functions ---------------------------------------------------------------------

    def struct_methods(self, decl: ast.StructDecl, st: Struct) -> None:
        """Lower the methods of `decl` (called once its type `st` is defined).

        A struct's body is one scope, as in C++: a method may call a sibling declared after
        it.  So every method is first declared (a prototype, with its `this` direction
        settled over the whole struct), then each body is lowered in order."""
        table = self._method_table()
        names = {m.name for m in decl.methods}
        methods = [replace(m, body=_this_calls(m.body, names)) for m in decl.methods]
        writers = _writers(methods, {f.name for f in st.fields}, names)
        fdecls = []
        items = self.diags.items
        for m in methods:
            mods = ("inout",) if m.name in writers else ()
            this = ast.Param(mods, ast.TypeRef(st.name, span=m.span), "this", span=m.span)
            fdecl = ast.FunctionDecl(m.attributes, m.modifiers, m.return_type,
                                     f"{st.name}_{m.name}", (this, *m.params), m.semantic,
                                     m.body, span=m.span)
            table[(st.name, m.name)] = fdecl.name
            before = len(items)
            if m.body is not None:
                self.function_decl(replace(fdecl, body=None))  # the prototype
            fdecls.append((fdecl, items[before:]))
        for fdecl, reported in fdecls:
            self._method_struct = st
            before = len(items)
            try:
                self.function_decl(fdecl)
            finally:
                self._method_struct = None
            # The definition repeats the prototype's signature: say each thing once.
            items[before:] = [d for d in items[before:] if d not in reported]

    def _method_table(self) -> dict[tuple[str, str], str]:
        table = getattr(self, "_methods", None)
        if table is None:
            table = self._methods = {}
        return table

    def method_scope(self, params: list[ir.Param]) -> Scope | None:
        """The scope of field names for a method body being lowered (None otherwise)."""
        st = getattr(self, "_method_struct", None)
        if st is None or not params:
            return None
        this = params[0].var
        scope = Scope(self.globals_scope)
        for f in st.fields:
            scope.define(f.name, FieldSym(this, f.name, f.type, None))
        return scope

    def field_ref(self, sym: FieldSym, span: Span | None) -> ir.Expr:
        return ir.Member(ir.Load(sym.this, span), sym.name, sym.type, span)

    def struct_method_call(self, node: ast.MethodCall, want_result: bool = True):
        """`obj.Method(args)` on a struct with methods, or None when `obj` is no struct."""
        saved, self._pre = self._pre, []
        base = self.expr(node.base)
        self._pre = saved
        if is_error(base):
            return base
        t = base.type
        if not isinstance(t, Struct):
            return None
        name = self._method_table().get((t.name, node.name))
        if name is None:
            self.diags.error(f"no member function named '{node.name}' in '{t}'", node.span)
            return error_expr(node.span)
        sym = self.globals_scope.local(name)
        if not isinstance(sym, FuncSym):  # its declaration had errors, reported already
            return error_expr(node.span)
        call = ast.Call(name, (node.base, *node.args), span=node.span)
        info = sym.overloads[0] if len(sym.overloads) == 1 else None
        void = info is not None and info.sig.return_type == VOID
        return self._user_call(name, sym, call, want_result and not void)


def _simple(e: ir.Expr) -> bool:
    return isinstance(e, (ir.Load, ir.Literal))


def _root_name(e) -> str | None:
    while isinstance(e, (ast.Member, ast.Index)):
        e = e.base
    return e.name if isinstance(e, ast.Name) else None


def _writers(methods: list, fields: set[str], names: set[str]) -> set[str]:
    """The methods whose `this` must be inout: those that may store into a field, directly
    or through a sibling that does (the least fixpoint, so mutual calls settle)."""
    writers: set[str] = set()
    changed = True
    while changed:
        changed = False
        for m in methods:
            if m.name not in writers and _may_write_fields(m, fields, names - writers):
                writers.add(m.name)
                changed = True
    return writers


def _may_write_fields(m: ast.FunctionDecl, fields: set[str], readers: set[str]) -> bool:
    """Whether a method body may store into a field (conservatively: an assignment to a
    field or `this`, a field passed to a call, a method called on a field, or a method of
    this struct called on `this` that is not among the known `readers`)."""
    names = fields | {"this"}
    todo: list = [m.body] if m.body is not None else []
    while todo:
        n = todo.pop()
        if isinstance(n, (ast.Assign,)) and _root_name(n.target) in names:
            return True
        if isinstance(n, (ast.Unary, ast.Postfix)) and n.op in ("++", "--") \
                and _root_name(n.operand) in names:
            return True
        if isinstance(n, ast.Call) and any(_root_name(a) in names for a in n.args):
            return True
        if isinstance(n, ast.MethodCall) and _root_name(n.base) in names and not (
                isinstance(n.base, ast.Name) and n.base.name == "this" and n.name in readers
                and n.name != m.name):
            return True
        if isinstance(n, ast.Node):
            for v in _children(n):
                todo.append(v)
    return False


def _this_calls(node, names: set[str]):
    """`node` with each call `Sibling(args)` of a method name as `this.Sibling(args)`."""
    if isinstance(node, tuple):
        new = tuple(_this_calls(x, names) for x in node)
        return node if all(a is b for a, b in zip(new, node, strict=True)) else new
    if not isinstance(node, ast.Node):
        return node
    changes = {}
    for name in fields(node):
        if name == "span":
            continue
        v = getattr(node, name)
        new = _this_calls(v, names)
        if new is not v:
            changes[name] = new
    if changes:
        node = replace(node, **changes)
    if isinstance(node, ast.Call) and isinstance(node.callee, str) and node.callee in names:
        return ast.MethodCall(ast.Name("this", span=node.span), node.callee, node.args,
                              span=node.span)
    return node


def _children(n):
    for name in fields(n):
        if name == "span":
            continue
        v = getattr(n, name, None)
        if isinstance(v, ast.Node):
            yield v
        elif isinstance(v, tuple):
            for x in v:
                if isinstance(x, ast.Node):
                    yield x


__all__ = ["FieldSym", "LanguageLowering", "MIN_PRECISION", "SPECIAL_CALLS"]
