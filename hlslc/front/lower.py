"""The checker: AST -> typed IR module (`lower`).

Declarations are processed in source order, as HLSL requires declaration before use; a
`#pragma pack_matrix` affects the declarations after it.  Expressions are lowered by
`hlslc.front.expr` (mixed in here), conversions by `hlslc.front.convert`.  What this module
establishes (see `hlslc.ir.nodes` for the full list of IR invariants):

* every type is resolved (typedefs, `vector<T, N>`, struct names, constant array sizes);
* every variable -- uniform, static, local, parameter, struct field -- of matrix type (or array
  of matrices) has `major` 'row' or 'column';
* non-static globals outside a cbuffer are uniforms of the implicit `$Globals` cbuffer;
* a `for` loop's init statements precede its `Loop` in an enclosing `Block`;
* `Module.functions` holds the defined functions in declaration order (all are checked);
  `hlslc.compiler` then orders them callees first, keeping those the entry point reaches
  (a call-graph pass: the front end imports no pass);
* recursion, calls of functions never defined, a missing entry point and entry parameters
  without semantics are errors.

Errors are reported and checking goes on with an error-typed sentinel, so one run reports
several independent mistakes but never a cascade from one.  The caller (`compiler`) raises
when any error was reported.
"""

from __future__ import annotations

import re
import sys

from hlslc.diagnostics import Diagnostics, Label
from hlslc.front import ast, compute, loop_scope, resources, stages
from hlslc.front.build import RESOURCE_TYPES
from hlslc.front.convert import ERROR_TYPE, coerce, const_value, error_expr, is_error
from hlslc.front.expr import ExprLowering, word_span
from hlslc.front.init_list import flatten_items, redistribute
from hlslc.front.language import LanguageLowering
from hlslc.front.scope import FuncInfo, FuncSym, Scope, TypeSym, VarSym
from hlslc.front.statements_switch import SwitchLowering
from hlslc.ir import nodes as ir
from hlslc.ir.types import (
    VOID,
    Array,
    Field,
    Matrix,
    Scalar,
    ScalarKind,
    Struct,
    Type,
    Vector,
    Void,
    array,
    builtin_type,
    component_count,
    matrix,
    vector,
)
from hlslc.ir.walk import nodes, statements
from hlslc.source import Span

_COMPONENTS = "xyzw"

# Sized scalar names of newer HLSL; 16-bit kinds compute at our half/int precision.
_SIZED_SCALARS = {
    "int32_t": "int", "uint32_t": "uint", "float32_t": "float", "float16_t": "half",
    "float64_t": "double", "int16_t": "int", "uint16_t": "uint",
}


def lower(tu: ast.TranslationUnit, diags: Diagnostics, *, entry: str | None, stage: str | None,
          default_major: str = "column") -> ir.Module:
    """Check `tu` and build its IR module; errors go to `diags` (the caller checks them)."""
    old = sys.getrecursionlimit()
    # Legal nesting (256 levels from the parser) costs a few frames per level.
    sys.setrecursionlimit(max(old, 12000))
    try:
        return _Lowerer(diags, entry, stage, default_major).run(tu)
    finally:
        sys.setrecursionlimit(old)


class _Lowerer(SwitchLowering, LanguageLowering, ExprLowering):
    def __init__(self, diags: Diagnostics, entry: str | None, stage: str | None,
                 default_major: str) -> None:
        self.diags = diags
        self.entry = entry
        self.stage = stage
        self.default_major = default_major if default_major in ("row", "column") else "column"
        self.pack_major = self.default_major
        self.globals_scope = Scope()
        self.scope = self.globals_scope
        self.structs: list[Struct] = []
        self.cbuffers: list[ir.CBuffer] = []
        self.implicit_uniforms: list[ir.Var] = []
        self.statics: list[ir.Global] = []
        self.functions: list[FuncInfo] = []  # every overload, in declaration order
        self.consts: dict[ir.Var, object] = {}
        self.fn: FuncInfo | None = None
        self.loop_depth = 0
        self._pre: list[ir.Stmt] = []
        self._lits: dict[int, ir.Expr] = {}
        self._undeclared: dict[str, bool] = {}
        self.first_span: Span | None = None
        # hull/domain/geometry functions set aside (front.stages): name -> (stage, why)
        self.stage_only: dict[str, tuple[str, str]] = {}
        self.stage_only_at: dict[str, Span | None] = {}
        self._leaked_loop_vars: set[ir.Var] = set()  # front.loop_scope

    # --- the translation unit -----------------------------------------------------------------

    def run(self, tu: ast.TranslationUnit) -> ir.Module:
        self.first_span = tu.span
        handlers = {
            ast.StructDecl: self.struct_decl,
            ast.CBufferDecl: self.cbuffer_decl,
            ast.VarDecl: self.global_decl,
            ast.FunctionDecl: self.function_decl,
            ast.Typedef: self.typedef_decl,
            ast.Pragma: self.pragma,
            ast.ResourceDecl: self.resource_decl,
        }
        for decl in tu.decls:
            if self.first_span is None:
                self.first_span = decl.span
            handler = handlers.get(type(decl))
            if handler is not None:
                handler(decl)
        self.check_call_graph()
        entry_sig = self.check_entry()
        resources.check_stages(self, entry_sig)
        compute.check_stages(self, entry_sig)
        functions = [ir.Function(f.sig, f.body) for f in self.functions if f.body is not None]
        cbuffers = list(self.cbuffers)
        if self.implicit_uniforms:
            cbuffers.insert(0, ir.CBuffer("$Globals", None, tuple(self.implicit_uniforms)))
        return ir.Module(
            structs=tuple(self.structs),
            cbuffers=tuple(cbuffers),
            globals=tuple(self.statics),
            functions=tuple(functions),
            entry=entry_sig,
            stage=self.stage if entry_sig is not None else None,
            default_major=self.default_major,
            resources=tuple(resources.resources(self)),
        )

    # --- types --------------------------------------------------------------------------------

    def resolve_type(self, tref: ast.TypeRef, *, allow_void: bool = False) -> Type:
        name = tref.name
        if tref.args and name in ("vector", "matrix"):
            return self._template_type(tref)
        if name.startswith("min1"):
            name = self.min_precision(name, tref.span)  # front.language: widened to 32 bits
        t = builtin_type(_SIZED_SCALARS.get(name, name))
        if t is None:
            if name in ("int64_t", "uint64_t"):
                self.diags.error(f"64-bit integer type '{name}' is not supported", tref.span)
                return ERROR_TYPE
            if name == "vector":
                t = vector(ScalarKind.FLOAT, 4)
            elif name == "matrix":
                t = matrix(ScalarKind.FLOAT, 4, 4)
            elif name == "void":
                if allow_void:
                    return VOID
                self.diags.error("'void' is not a type for a value", tref.span)
                return ERROR_TYPE
            elif name in RESOURCE_TYPES:
                return resources.resource_type(self, tref)
            elif name in stages.STAGE_TYPES:
                self.diags.error(stages.stage_type_use(name), tref.span)
                return ERROR_TYPE
            else:
                sym = self.scope.lookup(name)
                if isinstance(sym, TypeSym):
                    if sym.has_resource:
                        self.diags.error(resources.STRUCT_ERROR, tref.span)
                        return ERROR_TYPE
                    return sym.type
                self.diags.error(f"unknown type name '{name}'", tref.span)
                return ERROR_TYPE
        return t

    def _template_type(self, tref: ast.TypeRef) -> Type:
        args = tref.args
        want = 2 if tref.name == "vector" else 3
        elem = args[0] if args else None
        dims = [a for a in args[1:] if isinstance(a, int)]
        base = self.resolve_type(elem) if isinstance(elem, ast.TypeRef) else ERROR_TYPE
        if base is ERROR_TYPE and isinstance(elem, ast.TypeRef):
            return ERROR_TYPE
        if len(args) != want or not isinstance(base, Scalar) or len(dims) != want - 1 \
                or not all(1 <= d <= 4 for d in dims):
            form = "vector<T, N>" if want == 2 else "matrix<T, R, C>"
            self.diags.error(f"invalid {tref.name} type: expected {form} with a scalar T and "
                             "sizes 1 to 4", tref.span)
            return ERROR_TYPE
        if want == 2:
            return vector(base.kind, dims[0])
        return matrix(base.kind, dims[0], dims[1])

    def array_size(self, node: ast.Expr) -> int | None:
        saved, self._pre = self._pre, []
        e = self.expr(node)
        hoisted, self._pre = self._pre, saved
        if is_error(e):
            return None
        v = const_value(e, self.consts)
        if hoisted or isinstance(v, (bool, float)) or not isinstance(v, int):
            self.diags.error("array size is not a constant integer expression", node.span)
            return None
        if v <= 0:
            self.diags.error(f"array size must be positive, got {v}", node.span)
            return None
        return v

    def with_dims(self, base: Type, dims, init, span: Span | None) -> Type:
        """`base` with the declarator's array dimensions; `[]` takes its size from `init`."""
        if base is ERROR_TYPE:
            return base
        sizes: list[int | None] = []
        for i, d in enumerate(dims):
            if d is None:
                if i != 0 or not isinstance(init, ast.InitList):
                    self.diags.error("array size missing; only the first dimension may be "
                                     "left out, with an initializer list", span)
                    return ERROR_TYPE
                sizes.append(None)
                continue
            n = self.array_size(d)
            if n is None:
                return ERROR_TYPE
            sizes.append(n)
        t = base
        for n in reversed(sizes[1:] if sizes and sizes[0] is None else sizes):
            t = array(t, n)
        if sizes and sizes[0] is None:
            return _Unsized(t)  # resolved against the initializer by `initializer`
        return t

    def major_for(self, modifiers, t: Type) -> str | None:
        base = t
        while isinstance(base, Array):
            base = base.element
        if not isinstance(base, Matrix):
            return None
        if "row_major" in modifiers:
            return "row"
        if "column_major" in modifiers:
            return "column"
        return self.pack_major

    def initializer(self, init, t, span: Span | None) -> tuple[ir.Expr | None, Type]:
        """The lowered initializer converted to `t`, and the final type (unsized arrays)."""
        if init is None:
            if isinstance(t, _Unsized):
                return None, ERROR_TYPE
            return None, t
        if isinstance(init, ast.InitList):
            values = flatten_items(init.items, self.expr)
            if isinstance(t, _Unsized):
                have = sum(component_count(v.type) for v in values if not is_error(v))
                per = component_count(t.element)
                if any(is_error(v) for v in values):
                    return error_expr(span), ERROR_TYPE
                if per == 0 or have == 0 or have % per:
                    self.diags.error(f"initializer list has {have} components, not a multiple "
                                     f"of the {per} of '{t.element}'", init.span or span)
                    return error_expr(span), ERROR_TYPE
                t = array(t.element, have // per)
            if t is ERROR_TYPE:
                return error_expr(span), t
            return redistribute(values, t, self.diags, init.span or span), t
        if isinstance(t, _Unsized):
            self.diags.error("an array without a size needs an initializer list", span)
            self.expr(init)
            return error_expr(span), ERROR_TYPE
        value = self.expr(init)
        if t is ERROR_TYPE:
            return error_expr(span), t
        return coerce(value, t, self.diags, init.span or span), t

    # --- declarations -------------------------------------------------------------------------

    def redefinition(self, scope: Scope, name: str, span: Span | None) -> bool:
        prev = scope.local(name)
        if prev is None or loop_scope.is_leaked(self, prev):
            return False
        labels = [Label(word_span(prev.span, name), "previous definition is here")] \
            if prev.span else []
        self.diags.error(f"redefinition of '{name}'", word_span(span, name), labels=labels)
        return True

    def pragma(self, decl: ast.Pragma) -> None:
        if decl.name == "pack_matrix" and decl.args:
            arg = decl.args[0]
            if arg in ("row_major", "column_major"):
                self.pack_major = "row" if arg == "row_major" else "column"
            else:
                self.diags.warning(f"unknown pack_matrix argument '{arg}' is ignored", decl.span)

    def typedef_decl(self, decl: ast.Typedef) -> None:
        t = self.with_dims(self.resolve_type(decl.type), decl.dims, None, decl.span)
        if not self.redefinition(self.globals_scope, decl.name, decl.span):
            self.globals_scope.define(decl.name, TypeSym(t, decl.span))

    def struct_decl(self, decl: ast.StructDecl) -> None:
        fields: list[Field] = []
        seen: dict[str, Span | None] = {}
        has_resource = False
        for vd in decl.fields:
            if vd.type.name in RESOURCE_TYPES or isinstance(vd, ast.ResourceDecl):
                has_resource = True
                continue
            base = self.resolve_type(vd.type)
            for d in vd.declarators:
                t = self.with_dims(base, d.dims, None, d.span)
                if d.name in seen:
                    prev = seen[d.name]
                    self.diags.error(f"duplicate member '{d.name}'", d.span,
                                     labels=[Label(prev, "previous definition is here")]
                                     if prev else [])
                    continue
                seen[d.name] = d.span
                fields.append(Field(d.name, t, d.semantic, self.major_for(vd.modifiers, t)))
        scope = self.scope if self.fn is not None else self.globals_scope  # a local struct
        decl, name = self.struct_name(decl)  # front.language: anonymous and local structs
        st = Struct(name, tuple(fields))
        if self.redefinition(scope, decl.name, decl.span):
            return
        scope.define(decl.name, TypeSym(st, decl.span, has_resource))
        if not has_resource:
            self.structs.append(st)
        self.struct_extras(decl, st)

    def resource_decl(self, decl: ast.ResourceDecl) -> None:
        resources.declare(self, decl)

    def _uniform(self, vd: ast.VarDecl, d: ast.Declarator, cbuffer: str) -> ir.Var | None:
        t = self.with_dims(self.resolve_type(vd.type), d.dims, None, d.span)
        if isinstance(t, _Unsized):
            self.diags.error("a uniform array needs a size", d.span)
            t = ERROR_TYPE
        packoffset = None
        if d.packoffset is not None:
            reg, comp = d.packoffset
            m = re.fullmatch(r"c(\d+)", reg or "")
            if m is None or (comp is not None and comp not in _COMPONENTS):
                self.diags.error(f"invalid packoffset 'c{reg}'", d.span)
            else:
                packoffset = (int(m.group(1)), _COMPONENTS.index(comp) if comp else 0)
                self._check_packoffset(d, t, packoffset)
        var = ir.Var(d.name, t, ir.VarKind.UNIFORM, const=True,
                     major=self.major_for(vd.modifiers, t), semantic=d.semantic,
                     cbuffer=cbuffer, packoffset=packoffset, span=d.span)
        if self.redefinition(self.globals_scope, d.name, d.span):
            return None
        self.globals_scope.define(d.name, VarSym(var, d.span))
        return None if t is ERROR_TYPE else var

    def _check_packoffset(self, d: ast.Declarator, t: Type, offset: tuple[int, int]) -> None:
        """A member placed by packoffset must not straddle a 16-byte register; arrays,
        structs and matrices start a register of their own."""
        reg, comp = offset
        where = word_span(d.span, "packoffset")
        text = f"packoffset(c{reg}{'.' + _COMPONENTS[comp] if d.packoffset[1] else ''})"
        if isinstance(t, Scalar):
            width = 1
        elif isinstance(t, Vector):
            width = t.size
        else:
            width = 4
        if comp + width > 4:
            kind = "start at component x" if width == 4 and not isinstance(t, Vector) \
                else "cross a register boundary"
            self.diags.error(f"{text} makes '{d.name}' ({t}) {kind}", where)

    def cbuffer_decl(self, decl: ast.CBufferDecl) -> None:
        register = None
        if decl.register is not None:
            m = re.fullmatch(r"[bB](\d+)", decl.register)
            if m is None:
                self.diags.error(f"invalid register '{decl.register}' for a cbuffer "
                                 "(expected bN)", decl.span)
            else:
                register = int(m.group(1))
        members: list[ir.Var] = []
        for vd in decl.members:
            if isinstance(vd, ast.ResourceDecl) or vd.type.name in RESOURCE_TYPES:
                resources.declare(self, vd)  # D3D: a global, whatever the cbuffer
                continue
            for d in vd.declarators:
                var = self._uniform(vd, d, decl.name)
                if var is not None:
                    members.append(var)
        self.cbuffers.append(ir.CBuffer(decl.name, register, tuple(members), decl.span))

    def global_decl(self, vd: ast.VarDecl) -> None:
        if "groupshared" in vd.modifiers:
            compute.groupshared_decl(self, vd)  # front.compute
            return
        if "static" not in vd.modifiers:
            for d in vd.declarators:
                if d.init is not None:
                    self.diags.warning(f"the initializer of uniform '{d.name}' is ignored; "
                                       "declare it 'static const' for a constant", d.span)
                var = self._uniform(vd, d, "$Globals")
                if var is not None:
                    self.implicit_uniforms.append(var)
            return
        base = self.resolve_type(vd.type)
        const = "const" in vd.modifiers
        for d in vd.declarators:
            self._pre = []
            t = self.with_dims(base, d.dims, d.init, d.span)
            init, t = self.initializer(d.init, t, d.span)
            var = ir.Var(d.name, t, ir.VarKind.STATIC, const=const,
                         major=self.major_for(vd.modifiers, t), semantic=d.semantic, span=d.span)
            if self.redefinition(self.globals_scope, d.name, d.span):
                continue
            self.globals_scope.define(d.name, VarSym(var, d.span))
            if self._pre:
                self.diags.error("a global initializer cannot have side effects", d.span)
                continue
            if t is ERROR_TYPE or (init is not None and is_error(init)):
                continue
            if const and init is not None and isinstance(t, Scalar):
                v = const_value(init, self.consts)
                if v is not None:
                    self.consts[var] = v
            self.statics.append(ir.Global(var, init))

    # --- functions ----------------------------------------------------------------------------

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
        out: list[ir.Stmt] = []
        for s in decl.body.stmts:
            self.stmt(s, out)
        # Only for a body without errors: a dropped erroneous `return` would otherwise count.
        if report_return and info.sig.return_type != VOID and not _ends_in_return(out) \
                and self.diags.error_count == errors_before:
            self.diags.error(f"not all control paths of '{decl.name}' return a value",
                             word_span(decl.span, decl.name))
        info.body = loop_scope.hoist_used(ir.Block(tuple(out), decl.body.span),
                                          self._leaked_loop_vars)
        self.scope = self.globals_scope
        self.fn = None

    # --- statements ---------------------------------------------------------------------------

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
        loop_scope.leak(self, self.scope, saved)  # FXC: the init variable outlives the loop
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

    # --- whole-program checks -----------------------------------------------------------------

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


class _Unsized(Type):
    """An array type whose first dimension `[]` waits for its initializer list."""

    element: Type

    @property
    def hlsl(self) -> str:
        return f"{self.element.hlsl}[]"


def _reads_locals(e: ir.Expr) -> bool:
    """Whether an expression reads a local or parameter (iteratively over its operands)."""
    return any(isinstance(x, ir.Load) and x.var.kind in (ir.VarKind.LOCAL, ir.VarKind.PARAM)
               for x in nodes(e))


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
