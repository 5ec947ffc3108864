"""Lowering of declarations: types, typedefs, structs, cbuffers, uniforms and statics.

`DeclLowering` is mixed into the lowerer (`hlslc.front.lower`).  Each file-scope declaration
is handled when the lowerer reaches it (HLSL has no forward references to types or
variables); a local declaration statement (`front.statements`) shares `resolve_type`,
`with_dims`, `initializer` and `major_for` with it.  Invariants established here:

* a resolved type is never a typedef or a template form: `vector<T, N>` and `matrix<T, R, C>`
  are the interned Vector/Matrix, sized scalar names (`float32_t`) their plain kinds, the
  minimum-precision names widened (`front.language`);
* every array dimension is a positive constant; `T a[] = {...}` takes its length from the
  initializer list (an `_Unsized` type never outlives `initializer`);
* every matrix-typed variable or field has `major` 'row' or 'column' (modifier, else the
  `#pragma pack_matrix` in force, else the command line's default);
* a uniform is a `VarKind.UNIFORM` var of its cbuffer (`$Globals` outside one) with its
  `packoffset` checked; a static global's initializer has no side effects; `static const`
  scalars with constant initializers enter `self.consts` (array sizes, case labels).
"""

from __future__ import annotations

import re

from hlslc.diagnostics import Label
from hlslc.front import ast, stages
from hlslc.front.build import RESOURCE_TYPES
from hlslc.front.convert import ERROR_TYPE, coerce, const_value, error_expr, is_error
from hlslc.front.expr import word_span
from hlslc.front.init_list import flatten_items, redistribute
from hlslc.front.scope import Scope, TypeSym, VarSym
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
    array,
    builtin_type,
    component_count,
    matrix,
    vector,
)
from hlslc.source import Span

_COMPONENTS = "xyzw"

# Sized scalar names of newer HLSL; 16-bit kinds compute at our half/int precision.
_SIZED_SCALARS = {
    "int32_t": "int", "uint32_t": "uint", "float32_t": "float", "float16_t": "half",
    "float64_t": "double", "int16_t": "int", "uint16_t": "uint",
}


class DeclLowering:
    """Declaration part of the lowerer; see the module docstring."""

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
                from hlslc.front import resources  # (feature modules load on first use)

                return resources.resource_type(self, tref)
            elif name in stages.STAGE_TYPES:
                self.diags.error(stages.stage_type_use(name), tref.span)
                return ERROR_TYPE
            else:
                sym = self.scope.lookup(name)
                if isinstance(sym, TypeSym):
                    if sym.has_resource:
                        from hlslc.front import resources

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
        if prev is None:
            return False
        if self._leaked_loop_vars:  # a for-init variable FXC keeps visible (front.loop_scope)
            from hlslc.front import loop_scope

            if loop_scope.is_leaked(self, prev):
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
        from hlslc.front import resources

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
                from hlslc.front import resources

                resources.declare(self, vd)  # D3D: a global, whatever the cbuffer
                continue
            for d in vd.declarators:
                var = self._uniform(vd, d, decl.name)
                if var is not None:
                    members.append(var)
        self.cbuffers.append(ir.CBuffer(decl.name, register, tuple(members), decl.span))

    def global_decl(self, vd: ast.VarDecl) -> None:
        if "groupshared" in vd.modifiers:
            from hlslc.front import compute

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


class _Unsized(Type):
    """An array type whose first dimension `[]` waits for its initializer list."""

    element: Type

    @property
    def hlsl(self) -> str:
        return f"{self.element.hlsl}[]"
