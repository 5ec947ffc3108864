"""The GLSL writer: IR module -> `#version 430 core` (or 450) source for one stage.

Stage: backend.  Input is a checked `ir.Module` (after `passes.uniform_args`, which this
writer runs itself); output is a `GlslShader` with the source and its reflection (renames,
stage inputs/outputs with locations, cbuffer bindings).

Conventions (docs/glsl.md explains each):

* Names: HLSL names are kept; clashes with GLSL reserved words and built-ins get a `_`
  suffix (`glsl_names`).  User functions stay functions; the entry point stays a function too
  and a generated `main` feeds it the stage inputs and stores its results.
* Matrices: HLSL `floatRxC` M is held as GLSL `matRxC` G = transpose(M) (R columns of C
  components), so `M[i]` is `G[i]`, `M._mRC` is `G[R][C]`, constructors take the same
  components in the same order, and every `mul(a, b)` with no 1-sized dimension is `b * a`.
  A matrix with one row or one column is held as the vector (or scalar) of its components.
* Component-wise matrix `*` is `matrixCompMult`; vector comparisons use `lessThan` & co.
* cbuffers are `uvec4` register arrays read through accessors (`glsl_cbuffer`).
* Intrinsics come from the intrinsic table's GLSL column; `hlsl_*` names are helpers
  (`glsl_helpers`) emitted once per argument type.

Invariants: output is deterministic (everything is emitted in IR order or sorted); the writer
never changes semantics silently -- what GLSL cannot express (integer or bool matrices with
both dimensions > 1, bool stage varyings) is a `CompileError` with the HLSL span.
"""

from __future__ import annotations

import math
import struct as _struct
from dataclasses import dataclass, field

from hlslc.back.glsl_cbuffer import CBufferReader, Offset
from hlslc.back.glsl_helpers import Helpers, define_for, zero_literal
from hlslc.back.glsl_names import Namer
from hlslc.diagnostics import CompileError, Diagnostics
from hlslc.ir import nodes as ir
from hlslc.ir.intrinsics import INTRINSICS
from hlslc.ir.types import (
    Array,
    Matrix,
    Scalar,
    ScalarKind,
    Struct,
    Type,
    Vector,
    Void,
    scalar_of,
)
from hlslc.layout import BufferLayout, TypeLayout, layout_cbuffer
from hlslc.record import replace

_COMP = "xyzw"
_ATOM = 16  # precedence of primary and postfix expressions
_PREC = {
    "*": 14, "/": 14, "%": 14, "+": 13, "-": 13, "<<": 12, ">>": 12,
    "<": 11, "<=": 11, ">": 11, ">=": 11, "==": 10, "!=": 10,
    "&": 9, "^": 8, "|": 7, "&&": 6, "||": 4,
}
_VEC_CMP = {"<": "lessThan", "<=": "lessThanEqual", ">": "greaterThan",
            ">=": "greaterThanEqual", "==": "equal", "!=": "notEqual"}


@dataclass
class GlslShader:
    """Emitted GLSL and its reflection."""

    source: str
    stage: str
    renames: dict[str, str] = field(default_factory=dict)
    # (semantic, location or None for built-ins, GLSL name, GLSL type)
    inputs: list[tuple[str, int | None, str, str]] = field(default_factory=list)
    outputs: list[tuple[str, int | None, str, str]] = field(default_factory=list)
    cbuffer_bindings: dict[str, int] = field(default_factory=dict)
    cbuffer_layouts: dict[str, BufferLayout] = field(default_factory=dict)
    block_names: dict[str, str] = field(default_factory=dict)  # cbuffer -> GLSL block name

    def varying_locations(self) -> dict[str, int]:
        """Semantic -> location of the VS outputs / PS inputs (for matching a PS to a VS)."""
        items = self.outputs if self.stage == "vs" else self.inputs
        return {s: loc for s, loc, _, _ in items if loc is not None and not s.startswith("SV_")}


def normalize_semantic(sem: str) -> str:
    """D3D semantics are case-insensitive and `TEXCOORD` means `TEXCOORD0`."""
    s = sem.upper()
    if s == "SV_POSITION":
        return "SV_Position"
    if s.startswith("SV_TARGET"):
        return "SV_Target" + (s[9:] or "0")
    if s.startswith("SV_"):
        return s
    return s if s[-1:].isdigit() else s + "0"


def emit_glsl(module: ir.Module, *, version: int = 430, remap_depth: bool = False,
              varyings: dict[str, int] | None = None) -> GlslShader:
    """Translate `module`'s entry point (or, with no entry, just its functions) to GLSL.

    `varyings` fixes semantic -> location for VS outputs / PS inputs; by default the
    semantics the module itself uses get 0, 1, ... in sorted order (a PS reading a subset of
    a VS's outputs should pass the VS's `varying_locations()`).
    """
    from hlslc.passes.uniform_args import specialize_uniform_args

    module = specialize_uniform_args(module)
    return _Writer(module, version, remap_depth, varyings).run()


def emit_function_wrapper(module: ir.Module, sig: ir.Signature, main) -> GlslShader:
    """GLSL for a compute shader whose `main` is written by `main(writer)` (the runtime's
    wrapper that runs one function per lane); `sig`'s parameters are protected from the
    uniform-argument rewrite by making it the module's entry."""

    from hlslc.passes.uniform_args import specialize_uniform_args

    module = replace(module, entry=sig, stage="cs")
    module = specialize_uniform_args(module)
    return _Writer(module, 430, False, None, wrapper=main).run()


def emit_for_cli(module: ir.Module, args) -> str:
    shader = emit_glsl(module, version=getattr(args, "glsl_version", 430) or 430,
                       remap_depth=bool(getattr(args, "remap_depth", False)))
    return shader.source


def is_flat_matrix(t: Type) -> bool:
    """A matrix with one row or column: held as a GLSL vector or scalar."""
    return isinstance(t, Matrix) and (t.rows == 1 or t.cols == 1)


class _Writer:
    def __init__(self, module: ir.Module, version: int, remap_depth: bool,
                 varyings: dict[str, int] | None, wrapper=None):
        self.m = module
        self.wrapper = wrapper  # a callable(writer) -> main text, for the compute wrapper
        self.version = version
        self.remap_depth = remap_depth
        self.varyings = varyings
        self.diags = Diagnostics()
        self.renames: dict[str, str] = {}
        self.globals = Namer(renames=self.renames)
        self.helpers = Helpers()
        self.struct_names: dict[str, str] = {}
        self.field_names: dict[tuple[str, str], str] = {}
        self.var_names: dict[ir.Var, str] = {}
        self.func_names: dict[ir.Signature, str] = {}
        self.accessors: dict[tuple, tuple[str, str]] = {}  # path key -> (name, definition)
        self.readers: dict[str, tuple[CBufferReader, BufferLayout, dict[str, int]]] = {}
        self.shader = GlslShader("", module.stage or "")
        self.declared: set[ir.Var] = set()
        self.fn_namer: Namer | None = None
        self._acc_names: dict[str, str] = {}
        self._blocks: list = []
        self._interface_decls: list[str] = []

    # --- driver ------------------------------------------------------------------------------

    def run(self) -> GlslShader:
        m = self.m
        # Globals first: structs, functions, cbuffer members, statics; locals come later.
        for s in m.structs:
            self.struct_names[s.name] = self.globals.fresh(s.name)
            fields = Namer(renames=self.renames)
            for f in s.fields:
                self.field_names[(s.name, f.name)] = fields.fresh(f.name)
        seen_fn: dict[str, str] = {}
        for f in m.functions:
            if f.sig.name not in seen_fn:
                seen_fn[f.sig.name] = self.globals.fresh(f.sig.name)
            self.func_names[f.sig] = seen_fn[f.sig.name]
        for g in m.globals:
            self.var_names[g.var] = self.globals.fresh(g.var.name)
        self._setup_cbuffers()

        body: list[str] = []
        for g in m.globals:
            body.append(self._global(g))
        fn_texts = [self._function(f) for f in m.functions]
        if self.wrapper is not None:
            main_text = self.wrapper(self)
        else:
            main_text = self._main() if m.entry is not None else ""
        self.diags.check()

        out = [f"#version {self.version} core", ""]
        if m.stage == "cs" and m.entry is not None and self.wrapper is None:
            x, y, z = self._numthreads()
            out += [f"layout(local_size_x = {x}, local_size_y = {y}, local_size_z = {z}) in;", ""]
        for s in m.structs:
            out.append(self._struct(s))
        out += self._interface_decls
        for text in self._block_decls():
            out.append(text)
        if self.accessors:
            out.append("")
            out += [d for _, d in self.accessors.values()]
        out += [b for b in body if b]
        if self.helpers.defs:
            out.append("")
            out.append(self.helpers.text())
        out.append("")
        out += fn_texts
        if main_text:
            out.append(main_text)
        self.shader.source = "\n".join(out).rstrip() + "\n"
        self.shader.renames = dict(self.renames)
        return self.shader

    def error(self, msg: str, span) -> str:
        self.diags.error(f"GLSL backend: {msg}", span)
        return "0"

    # --- types -------------------------------------------------------------------------------

    def type_name(self, t: Type, span=None) -> str:
        if isinstance(t, Void):
            return "void"
        if isinstance(t, Scalar):
            return _SCALAR[t.kind]
        if isinstance(t, Vector):
            if t.size == 1:
                return _SCALAR[t.scalar.kind]
            return f"{_VPREFIX[t.scalar.kind]}vec{t.size}"
        if isinstance(t, Matrix):
            kind = t.scalar.kind
            if is_flat_matrix(t):
                n = t.rows * t.cols
                return _SCALAR[kind] if n == 1 else f"{_VPREFIX[kind]}vec{n}"
            if kind not in (ScalarKind.FLOAT, ScalarKind.HALF, ScalarKind.DOUBLE):
                self.error(f"'{t}' matrices have no GLSL equivalent (only float and double "
                           "matrices do)", span)
                return "mat4"
            p = "d" if kind is ScalarKind.DOUBLE else ""
            return f"{p}mat{t.rows}" if t.rows == t.cols else f"{p}mat{t.rows}x{t.cols}"
        if isinstance(t, Array):
            base, dims = t, []
            while isinstance(base, Array):
                dims.append(base.length)
                base = base.element
            return self.type_name(base, span) + "".join(f"[{n}]" for n in dims)
        if isinstance(t, Struct):
            return self.struct_names.get(t.name, t.name)
        raise TypeError(t)

    def decl(self, t: Type, name: str, span=None) -> str:
        """`T name` or `T name[n]` for arrays."""
        if isinstance(t, Array):
            base, dims = t, []
            while isinstance(base, Array):
                dims.append(base.length)
                base = base.element
            return f"{self.type_name(base, span)} {name}" + "".join(f"[{n}]" for n in dims)
        return f"{self.type_name(t, span)} {name}"

    def zero(self, t: Type) -> str:
        if isinstance(t, Scalar):
            return zero_literal(t)
        if isinstance(t, (Vector, Matrix)):
            z = zero_literal(scalar_of(t))
            g = self.type_name(t)
            return z if g == _SCALAR[scalar_of(t).kind] else f"{g}({z})"
        if isinstance(t, Array):
            return f"{self.type_name(t)}({', '.join([self.zero(t.element)] * t.length)})"
        if isinstance(t, Struct):
            return f"{self.type_name(t)}({', '.join(self.zero(f.type) for f in t.fields)})"
        raise TypeError(t)

    def _struct(self, s: Struct) -> str:
        lines = [f"struct {self.struct_names[s.name]}", "{"]
        for f in s.fields:
            lines.append(f"    {self.decl(f.type, self.field_names[(s.name, f.name)])};")
        return "\n".join(lines) + "\n};\n"

    # --- cbuffers ----------------------------------------------------------------------------

    def _setup_cbuffers(self) -> None:
        used = sorted(cb.register for cb in self.m.cbuffers if cb.register is not None)
        taken = set(used)
        nxt = 0
        for cb in self.m.cbuffers:
            if cb.register is not None:
                binding = cb.register
            else:
                while nxt in taken:
                    nxt += 1
                binding = nxt
                taken.add(nxt)
            layout = layout_cbuffer(cb, "d3d", self.diags, default_major=self.m.default_major)
            base = cb.name.lstrip("$") or "Globals"
            block = self.globals.fresh(base + "_block", report=False)
            regs = self.globals.fresh(base, report=False) + "_regs"
            reader = CBufferReader(layout, regs, self.type_name, lambda s: self.type_name(s))
            offsets = {mem.name: i for i, mem in enumerate(layout.members)}
            self.readers[cb.name] = (reader, layout, offsets)
            self.shader.cbuffer_bindings[cb.name] = binding
            self.shader.cbuffer_layouts[cb.name] = layout
            self.shader.block_names[cb.name] = block
            self._blocks.append((cb, binding, block, regs, layout))
        for v in self.m.uniforms():
            self.var_names[v] = self.globals.fresh(v.name)

    def _block_decls(self) -> list[str]:
        out = []
        for cb, binding, block, regs, layout in self._blocks:
            count = max(1, layout.padded_size // 16)
            out.append(f"// cbuffer {cb.name}: {layout.size} bytes in {count} registers "
                       f"(D3D packing)")
            out.append(f"layout(std140, binding = {binding}) uniform {block}\n{{\n"
                       f"    uvec4 {regs}[{count}];\n}};\n")
        return out

    def _uniform_path(self, e: ir.Expr):
        """(var, steps) when `e` is a uniform read through members and array indices."""
        steps = []
        while True:
            if isinstance(e, ir.Load):
                if e.var.kind is ir.VarKind.UNIFORM:
                    return e.var, steps[::-1]
                return None
            if isinstance(e, ir.Member):
                steps.append(("m", e.name))
                e = e.base
            elif isinstance(e, ir.Index) and isinstance(e.base.type, Array):
                steps.append(("i", e.index))
                e = e.base
            else:
                return None

    def _uniform_read(self, var: ir.Var, steps, span) -> str:
        if var.cbuffer not in self.readers:
            return self.error(f"uniform '{var.name}' is not in a known cbuffer", span)
        reader, layout, offsets = self.readers[var.cbuffer]
        member = layout.members[offsets[var.name]]
        tl: TypeLayout = member.layout
        off = Offset(member.offset)
        names = [self.var_names[var]]
        params: list[str] = []
        args: list[str] = []
        for kind, val in steps:
            if kind == "m":
                st = tl.type
                fl = next(f for f in tl.fields if f.name == val)
                off = off.plus(fl.offset)
                tl = fl.layout
                names.append(self.field_names.get((st.name, val), val))
            else:
                p = "ijklmn"[len(params)] if len(params) < 6 else f"i{len(params)}"
                params.append(p)
                off = Offset(off.const, off.terms + ((p, tl.array_stride),))
                idx = self.expr(val)
                if scalar_of(val.type).kind is not ScalarKind.INT:
                    idx = f"int({idx})"
                args.append(idx)
                tl = tl.element
        key = (var.cbuffer, var.name, tuple(k if k == "i" else v for k, v in steps))
        if key not in self.accessors:
            # `u[i].f` reads through `u_f(i)`; paths without members overload `u(...)` by
            # their number of indices.
            joined = "_".join(names)
            if len(names) > 1:
                if joined not in self._acc_names:
                    self._acc_names[joined] = self.globals.fresh(joined, report=False)
                joined = self._acc_names[joined]
            ret = self.type_name(tl.type)
            plist = ", ".join(f"int {p}" for p in params)
            self.accessors[key] = (joined, f"{ret} {joined}({plist})\n{{\n"
                                   f"    return {reader.read(tl, off)};\n}}\n")
        name = self.accessors[key][0]
        return f"{name}({', '.join(args)})"

    # --- globals and functions ---------------------------------------------------------------

    def _global(self, g: ir.Global) -> str:
        v = g.var
        init = self.expr(g.init) if g.init is not None else self.zero(v.type)
        q = "const " if v.const else ""
        return f"{q}{self.decl(v.type, self.var_names[v], v.span)} = {init};"

    def _function(self, f: ir.Function) -> str:
        sig = f.sig
        self.fn_namer = self.globals.child()
        self.declared = set()
        params = []
        for p in sig.params:
            name = self.fn_namer.fresh(p.var.name)
            self.var_names[p.var] = name
            self.declared.add(p.var)
            q = "" if p.direction is ir.ParamDir.IN else p.direction.value + " "
            params.append(q + self.decl(p.var.type, name, p.var.span))
        ret = self.type_name(sig.return_type, sig.span)
        head = f"{ret} {self.func_names[sig]}({', '.join(params)})"
        lines = [head]
        self._block(f.body, lines, 0)
        return "\n".join(lines) + "\n"

    def _local(self, v: ir.Var) -> str:
        if v not in self.var_names or v not in self.declared:
            self.var_names[v] = self.fn_namer.fresh(v.name)
            self.declared.add(v)
        return self.var_names[v]

    # --- statements --------------------------------------------------------------------------

    def _block(self, b: ir.Block, out: list[str], depth: int) -> None:
        pad = "    " * depth
        out.append(pad + "{")
        stmts = b.stmts
        k = 0
        while k < len(stmts):
            s = stmts[k]
            nxt = stmts[k + 1] if k + 1 < len(stmts) else None
            # `T r; r = f(...);` (how the IR keeps a call's result) reads better fused.
            if (isinstance(s, ir.Declare) and s.init is None and isinstance(nxt, ir.Call)
                    and nxt.result is s.var):
                out.append("    " * (depth + 1) + self._call(nxt) + ";")
                k += 2
                continue
            self._stmt(s, out, depth + 1)
            k += 1
        out.append(pad + "}")

    def _stmt(self, s: ir.Stmt, out: list[str], depth: int) -> None:
        pad = "    " * depth
        if isinstance(s, ir.Block):
            self._block(s, out, depth)
        elif isinstance(s, ir.Declare):
            init = self.expr(s.init) if s.init is not None else self.zero(s.var.type)
            name = self._local(s.var)
            q = "const " if s.var.const and s.init is not None and _is_constant(s.init) else ""
            out.append(f"{pad}{q}{self.decl(s.var.type, name, s.span)} = {init};")
        elif isinstance(s, ir.Assign):
            out.append(f"{pad}{self.lvalue(s.target)} = {self.expr(s.value)};")
        elif isinstance(s, ir.Call):
            out.append(pad + self._call(s) + ";")
        elif isinstance(s, ir.If):
            out.append(f"{pad}if ({self.expr(s.cond)})")
            self._block(s.then, out, depth)
            if s.orelse is not None and s.orelse.stmts:
                only = s.orelse.stmts[0] if len(s.orelse.stmts) == 1 else None
                if isinstance(only, ir.If):
                    inner: list[str] = []
                    self._stmt(only, inner, depth)
                    out.append(f"{pad}else {inner[0].lstrip()}")
                    out += inner[1:]
                else:
                    out.append(f"{pad}else")
                    self._block(s.orelse, out, depth)
        elif isinstance(s, ir.Loop):
            self._loop(s, out, depth)
        elif isinstance(s, ir.Break):
            out.append(pad + "break;")
        elif isinstance(s, ir.Continue):
            out.append(pad + "continue;")
        elif isinstance(s, ir.Discard):
            out.append(pad + "discard;")
        elif isinstance(s, ir.Return):
            out.append(pad + ("return;" if s.value is None else f"return {self.expr(s.value)};"))
        else:
            raise TypeError(s)

    def _call(self, s: ir.Call) -> str:
        args = []
        for p, a in zip(s.callee.params, s.args, strict=True):
            args.append(self.expr(a) if p.direction is ir.ParamDir.IN else self.lvalue(a))
        call = f"{self.func_names[s.callee]}({', '.join(args)})"
        if s.result is None:
            return call
        if s.result in self.declared:
            return f"{self.var_names[s.result]} = {call}"
        name = self._local(s.result)
        return f"{self.decl(s.result.type, name)} = {call}"

    def _loop(self, s: ir.Loop, out: list[str], depth: int) -> None:
        pad = "    " * depth
        cond = self.expr(s.cond) if s.cond is not None else ""
        simple_step = all(isinstance(x, ir.Assign) for x in s.step.stmts)
        if s.test_first and not s.cond_prelude.stmts and simple_step:
            step = ", ".join(f"{self.lvalue(x.target)} = {self.expr(x.value)}"
                             for x in s.step.stmts)
            out.append(f"{pad}for (; {cond}; {step})")
            self._block(s.body, out, depth)
            return
        if not s.test_first and not s.cond_prelude.stmts and not s.step.stmts:
            out.append(f"{pad}do")
            self._block(s.body, out, depth)
            out[-1] += f" while ({cond or 'true'});"
            return
        # General form: `continue` must still run `step`, so the step sits at the top of the
        # next iteration behind a first-iteration flag that the for-increment clears.
        flag = self.fn_namer.fresh("loop_first", report=False)
        out.append(f"{pad}for (bool {flag} = true; ; {flag} = false)")
        out.append(pad + "{")
        inner = "    " * (depth + 1)
        tail: list[ir.Stmt] = list(s.step.stmts)
        if s.test_first:
            if tail:
                out.append(f"{inner}if (!{flag})")
                self._block(ir.Block(tuple(tail)), out, depth + 1)
            for x in s.cond_prelude.stmts:
                self._stmt(x, out, depth + 1)
            if s.cond is not None:
                out.append(f"{inner}if (!({cond})) break;")
        else:
            out.append(f"{inner}if (!{flag})")
            out.append(inner + "{")
            for x in tail + list(s.cond_prelude.stmts):
                self._stmt(x, out, depth + 2)
            if s.cond is not None:
                cond = self.expr(s.cond)
                out.append(f"{inner}    if (!({cond})) break;")
            out.append(inner + "}")
        self._block(s.body, out, depth + 1)
        out.append(pad + "}")

    # --- expressions -------------------------------------------------------------------------

    def lvalue(self, e: ir.Expr) -> str:
        return self.expr(e)

    def expr(self, e: ir.Expr) -> str:
        return self._e(e)[0]

    def _p(self, e: ir.Expr, prec: int) -> str:
        """`e` as an operand of an operator of precedence `prec` (parenthesized if needed)."""
        text, p = self._e(e)
        return text if p > prec else f"({text})"

    def _e(self, e: ir.Expr) -> tuple[str, int]:
        if isinstance(e, (ir.Member, ir.Index, ir.Load)):
            path = self._uniform_path(e)
            if path is not None:
                return self._uniform_read(path[0], path[1], e.span), _ATOM
        if isinstance(e, ir.Literal):
            return self._literal(e)
        if isinstance(e, ir.Load):
            v = e.var
            if v.kind in (ir.VarKind.LOCAL, ir.VarKind.PARAM):
                return self._local(v), _ATOM
            return self.var_names[v], _ATOM
        if isinstance(e, ir.Member):
            st = e.base.type
            name = self.field_names.get((st.name, e.name), e.name) if isinstance(st, Struct) \
                else e.name
            return f"{self._p(e.base, _ATOM - 1)}.{name}", _ATOM
        if isinstance(e, ir.Index):
            return self._index(e)
        if isinstance(e, ir.Swizzle):
            return self._swizzle(e)
        if isinstance(e, ir.Unary):
            return self._unary(e)
        if isinstance(e, ir.Binary):
            return self._binary(e)
        if isinstance(e, ir.Select):
            return self._select(e)
        if isinstance(e, ir.Convert):
            g = self.type_name(e.type, e.span)
            if isinstance(e.type, Matrix) and not is_flat_matrix(e.type):
                return f"{g}({self.expr(e.value)})", _ATOM
            return f"{g}({self.expr(e.value)})", _ATOM
        if isinstance(e, ir.Splat):
            return self._splat(e)
        if isinstance(e, ir.Truncate):
            return self._truncate(e)
        if isinstance(e, ir.Construct):
            return self._construct(e)
        if isinstance(e, ir.Intrinsic):
            return self._intrinsic(e)
        raise TypeError(e)

    def _literal(self, e: ir.Literal) -> tuple[str, int]:
        t = scalar_of(e.type)
        v = e.value
        k = t.kind
        if k is ScalarKind.BOOL:
            return ("true" if v else "false"), _ATOM
        if k is ScalarKind.INT:
            return (str(int(v)), _ATOM) if v >= 0 else (str(int(v)), 15)
        if k is ScalarKind.UINT:
            return f"{int(v) & 0xFFFFFFFF}u", _ATOM
        v = float(v)
        if k is ScalarKind.DOUBLE:
            if math.isnan(v) or math.isinf(v):
                bits = _struct.unpack("<Q", _struct.pack("<d", v))[0]
                return (f"packDouble2x32(uvec2({bits & 0xFFFFFFFF}u, {bits >> 32}u))", _ATOM)
            return _float_text(v) + "lf", (_ATOM if v >= 0 else 15)
        if math.isnan(v) or math.isinf(v):
            bits = _struct.unpack("<I", _struct.pack("<f", v))[0]
            return f"uintBitsToFloat(0x{bits:08x}u)", _ATOM
        # float32-round so the text is the float the HLSL literal denotes.
        f32 = _struct.unpack("<f", _struct.pack("<f", v))[0] if abs(v) < 3.4e38 else v
        return _float_text(f32, single=True), (_ATOM if f32 >= 0 else 15)

    def _index(self, e: ir.Index) -> tuple[str, int]:
        bt = e.base.type
        base = self._p(e.base, _ATOM - 1)
        idx_e = e.index
        if isinstance(bt, Matrix) and is_flat_matrix(bt):
            if bt.rows == 1:
                return self._e(e.base)  # the only row
            if isinstance(idx_e, ir.Literal):
                return f"{base}.{_COMP[int(idx_e.value)]}", _ATOM
            return f"{base}[{self.expr(idx_e)}]", _ATOM
        if isinstance(bt, Vector) and bt.size == 1:
            return self._e(e.base)
        if isinstance(bt, Vector) and isinstance(idx_e, ir.Literal) and 0 <= idx_e.value < 4:
            return f"{base}.{_COMP[int(idx_e.value)]}", _ATOM
        return f"{base}[{self.expr(idx_e)}]", _ATOM

    def _swizzle(self, e: ir.Swizzle) -> tuple[str, int]:
        bt = e.base.type
        n = len(e.components)
        if isinstance(bt, Scalar) or (isinstance(bt, Vector) and bt.size == 1):
            if n == 1:
                return self._e(e.base)
            return f"{self.type_name(e.type)}({self.expr(e.base)})", _ATOM
        comps = "".join(_COMP[c] for c in e.components)
        return f"{self._p(e.base, _ATOM - 1)}.{comps}", _ATOM

    def _unary(self, e: ir.Unary) -> tuple[str, int]:
        if e.op == "!" and isinstance(e.type, Vector) and e.type.size > 1:
            return f"not({self.expr(e.operand)})", _ATOM
        return f"{e.op}{self._p(e.operand, 14)}", 15

    def _binary(self, e: ir.Binary) -> tuple[str, int]:
        op = e.op
        lt = e.lhs.type
        kind = scalar_of(lt).kind
        vec = isinstance(lt, Vector) and lt.size > 1 or is_flat_matrix(lt) and lt.rows * lt.cols > 1
        mat = isinstance(lt, Matrix) and not is_flat_matrix(lt)
        a, b = e.lhs, e.rhs
        if op in _VEC_CMP:
            if mat:
                return self.error("comparison of matrices (a bool matrix) has no GLSL "
                                  "equivalent", e.span), _ATOM
            if vec:
                return f"{_VEC_CMP[op]}({self.expr(a)}, {self.expr(b)})", _ATOM
        if op in ("&&", "||") and vec:
            return self._help("hlsl_and" if op == "&&" else "hlsl_or", [a, b], e.type), _ATOM
        if kind is ScalarKind.BOOL and op in ("&", "|", "^"):
            if vec:
                name = {"&": "hlsl_and", "|": "hlsl_or"}.get(op)
                if name:
                    return self._help(name, [a, b], e.type), _ATOM
                return f"notEqual({self.expr(a)}, {self.expr(b)})", _ATOM
            op = {"&": "&&", "|": "||", "^": "!="}[op]
        if op == "*" and mat:
            return f"matrixCompMult({self.expr(a)}, {self.expr(b)})", _ATOM
        if op == "%" and kind.is_float:
            return self._help("hlsl_fmod", [a, b], e.type), _ATOM
        if op in ("/", "%") and kind is ScalarKind.INT:
            return self._help("hlsl_idiv" if op == "/" else "hlsl_imod", [a, b], e.type), _ATOM
        if op in ("<<", ">>"):
            # HLSL uses only the low 5 bits of the shift count; GLSL leaves >= 32 undefined.
            mask = "31u" if scalar_of(b.type).kind is ScalarKind.UINT else "31"
            rhs = b if isinstance(b, ir.Literal) and 0 <= b.value < 32 else None
            r = self._p(b, 9) if rhs is not None else f"({self._p(b, 9)} & {mask})"
            return f"{self._p(a, 12)} {op} {r}", 12
        prec = _PREC[op]
        # Left-associative: the right operand needs parentheses at equal precedence.
        return f"{self._p(a, prec - 1)} {op} {self._p(b, prec)}", prec

    def _select(self, e: ir.Select) -> tuple[str, int]:
        ct = e.cond.type
        if isinstance(ct, Vector) and ct.size > 1:
            if scalar_of(e.type).kind.is_float:
                return (f"mix({self.expr(e.false)}, {self.expr(e.true)}, {self.expr(e.cond)})",
                        _ATOM)
            return self._help("hlsl_select", [e.cond, e.true, e.false], e.type), _ATOM
        if isinstance(ct, Matrix):
            return self.error("a bool-matrix condition has no GLSL equivalent", e.span), _ATOM
        return (f"{self._p(e.cond, 3)} ? {self._p(e.true, 3)} : {self._p(e.false, 2)}", 3)

    def _splat(self, e: ir.Splat) -> tuple[str, int]:
        t = e.type
        g = self.type_name(t, e.span)
        x = self.expr(e.value)
        if isinstance(t, Matrix) and not is_flat_matrix(t):
            # matN(x) would be a diagonal matrix: give every column explicitly.
            col = self.type_name(Vector(t.scalar, t.cols))
            return f"{g}({', '.join([f'{col}({x})'] * t.rows)})", _ATOM
        if g == _SCALAR[scalar_of(t).kind]:
            return self._e(e.value)
        return f"{g}({x})", _ATOM

    def _elem(self, text: str, t: Matrix, r: int, c: int) -> str:
        """Component M[r][c] of a matrix whose GLSL value is `text` (an atom)."""
        if not is_flat_matrix(t):
            return f"{text}[{r}][{c}]"
        n = t.rows * t.cols
        if n == 1:
            return text
        return f"{text}.{_COMP[r * t.cols + c]}"

    def _truncate(self, e: ir.Truncate) -> tuple[str, int]:
        src, dst = e.value.type, e.type
        if isinstance(src, Matrix):
            if not is_flat_matrix(src) and not is_flat_matrix(dst):
                return f"{self.type_name(dst)}({self.expr(e.value)})", _ATOM
            # Through a helper so the source is evaluated once.
            sg, dg = self.type_name(src), self.type_name(dst)
            comps = [self._elem("m", src, r, c) for r in range(dst.rows) for c in range(dst.cols)]
            body = f"return {dg}({', '.join(comps)});" if len(comps) > 1 else \
                f"return {comps[0]};"
            name = self.helpers.define(f"hlsl_truncate_{dst.rows}x{dst.cols}", dg, [(sg, "m")],
                                       body)
            return f"{name}({self.expr(e.value)})", _ATOM
        n = dst.size if isinstance(dst, Vector) else 1
        if isinstance(src, Vector) and src.size == 1:
            return self._e(e.value)
        return f"{self._p(e.value, _ATOM - 1)}.{_COMP[:n]}", _ATOM

    def _construct(self, e: ir.Construct) -> tuple[str, int]:
        t = e.type
        g = self.type_name(t, e.span)
        if isinstance(t, (Struct, Array)):
            return f"{g}({', '.join(self.expr(a) for a in e.args)})", _ATOM
        parts: list[str] = []
        any_mat = any(isinstance(a.type, Matrix) and not is_flat_matrix(a.type) for a in e.args)
        for a in e.args:
            at = a.type
            if isinstance(at, Matrix) and (any_mat and isinstance(t, Matrix)
                                           and not is_flat_matrix(t)) and (
                    len(e.args) > 1 or (at.rows, at.cols) != (t.rows, t.cols)):
                # GLSL takes a matrix argument only alone (and then as a block copy): list
                # its components instead, row by row.
                x = self._p(a, _ATOM - 1)
                parts += [self._elem(x, at, r, c) for r in range(at.rows) for c in range(at.cols)]
            else:
                parts.append(self.expr(a))
        if g == _SCALAR[scalar_of(t).kind] and len(parts) == 1:
            return parts[0], _ATOM
        return f"{g}({', '.join(parts)})", _ATOM

    # --- intrinsics --------------------------------------------------------------------------

    def _help(self, name: str, args: list[ir.Expr], result: Type) -> str:
        gl = [self.type_name(a.type) for a in args]
        define_for(self.helpers, name, gl, [a.type for a in args], self.type_name(result),
                   result, self.type_name)
        return f"{name}({', '.join(self.expr(a) for a in args)})"

    def _intrinsic(self, e: ir.Intrinsic) -> tuple[str, int]:
        name = e.name
        args = e.args
        if name == "mul":
            return self._mul(e)
        if name == "transpose":
            if is_flat_matrix(e.type):
                return self._e(args[0])
            return f"transpose({self.expr(args[0])})", _ATOM
        if name == "determinant" and is_flat_matrix(args[0].type):
            return self._e(args[0])
        if name == "abs" and scalar_of(e.type).kind is ScalarKind.UINT:
            return self._e(args[0])
        if name == "dot" and scalar_of(args[0].type).kind.is_float and \
                isinstance(args[0].type, Vector) and args[0].type.size > 1:
            return f"dot({self.expr(args[0])}, {self.expr(args[1])})", _ATOM
        if name in ("min", "max", "clamp") and not scalar_of(e.type).kind.is_float \
                and not isinstance(e.type, Matrix):
            inner = ", ".join(self.expr(a) for a in args)
            if name == "clamp":
                a, lo, hi = (self.expr(x) for x in args)
                return f"min(max({a}, {lo}), {hi})", _ATOM
            return f"{name}({inner})", _ATOM
        d = INTRINSICS.get(name)
        if d is None:
            return self.error(f"intrinsic '{name}' has no GLSL translation", e.span), _ATOM
        mats = [a for a in args if isinstance(a.type, Matrix) and not is_flat_matrix(a.type)]
        if mats and name not in ("determinant",):
            return self._matrix_columns(e, d.glsl), _ATOM
        return self._apply(d.glsl, [self.expr(a) for a in args],
                           [a.type for a in args], e.type), _ATOM

    def _apply(self, template: str, texts: list[str], types: list[Type], result: Type) -> str:
        fn = template.split("(", 1)[0]
        if fn.startswith("hlsl_"):
            define_for(self.helpers, fn, [self.type_name(t) for t in types], types,
                       self.type_name(result), result, self.type_name)
        return template.format(*texts)

    def _matrix_columns(self, e: ir.Intrinsic, template: str) -> str:
        """A component-wise intrinsic on matrices: GLSL built-ins take vectors, so apply it
        column by column in a helper."""
        t = e.args[0].type
        assert isinstance(t, Matrix)
        col = Vector(t.scalar, t.cols)
        gl = self.type_name(t)
        params = [(self.type_name(a.type), f"a{i}") for i, a in enumerate(e.args)]
        rt = e.type
        cols = []
        for c in range(t.rows):
            texts = [f"a{i}[{c}]" if isinstance(a.type, Matrix) else f"a{i}"
                     for i, a in enumerate(e.args)]
            types = [col if isinstance(a.type, Matrix) else a.type for a in e.args]
            rcol = Vector(scalar_of(rt), t.cols)
            cols.append(self._apply(template, texts, types, rcol))
        fn = template.split("(", 1)[0]
        hname = fn if fn.startswith("hlsl_") else f"hlsl_{fn}"
        name = self.helpers.define(hname, gl if isinstance(rt, Matrix) else self.type_name(rt),
                                   params, f"return {self.type_name(rt)}({', '.join(cols)});")
        return f"{name}({', '.join(self.expr(a) for a in e.args)})"

    def _mul(self, e: ir.Intrinsic) -> tuple[str, int]:
        a, b = e.args
        at, bt = a.type, b.type
        if isinstance(at, Scalar) or isinstance(bt, Scalar):
            if isinstance(at, Scalar) and isinstance(bt, Scalar):
                return f"{self._p(a, 13)} * {self._p(b, 14)}", 14
            return f"{self._p(a, 13)} * {self._p(b, 14)}", 14
        if isinstance(at, Vector) and isinstance(bt, Vector):
            return self._intrinsic(ir.Intrinsic("dot", (a, b), e.type, e.span))
        flat = is_flat_matrix(at) or is_flat_matrix(bt) or \
            (isinstance(at, Vector) and at.size == 1) or (isinstance(bt, Vector) and bt.size == 1)
        if not flat:
            # With GLSL holding every HLSL matrix transposed, mul(a, b) is b * a.
            return f"{self._p(b, 13)} * {self._p(a, 14)}", 14
        # Shapes with a 1: spell the products out in a helper, row by column.
        am = _as_matrix(at, left=True)
        bm = _as_matrix(bt, left=False)
        ag, bg, rg = self.type_name(at), self.type_name(bt), self.type_name(e.type)
        R, K, C = am.rows, am.cols, bm.cols

        def elem(name, t, mt, r, c):
            if isinstance(t, Vector):
                return name if t.size == 1 else f"{name}.{_COMP[r if mt.cols == 1 else c]}"
            return self._elem(name, t, r, c)

        comps = []
        for r in range(R):
            for c in range(C):
                comps.append(" + ".join(f"{elem('a', at, am, r, k)} * {elem('b', bt, bm, k, c)}"
                                        for k in range(K)))
        body = f"return {rg}({', '.join(comps)});" if len(comps) > 1 else f"return {comps[0]};"
        hname = f"hlsl_mul_{R}x{K}_{K}x{C}"
        name = self.helpers.define(hname, rg, [(ag, "a"), (bg, "b")], body)
        return f"{name}({self.expr(a)}, {self.expr(b)})", _ATOM

    # --- stage interface ---------------------------------------------------------------------

    def _numthreads(self) -> tuple[int, int, int]:
        for at in self.m.entry.attributes:
            if at.name.lower() == "numthreads":
                vals = [int(x) for x in at.args] + [1, 1, 1]
                return vals[0], vals[1], vals[2]
        return 1, 1, 1

    def _leaves(self, t: Type, sem: str | None, path: str, span):
        """(semantic, access path suffix, type) for every stage-interface leaf of a value."""
        if isinstance(t, Struct):
            for f in t.fields:
                fname = self.field_names.get((t.name, f.name), f.name)
                yield from self._leaves(f.type, f.semantic, f"{path}.{fname}", span)
            return
        if sem is None:
            self.error(f"entry point value '{path}' has no semantic", span)
            return
        yield normalize_semantic(sem), path, t

    def _main(self) -> str:
        sig = self.m.entry
        stage = self.m.stage
        span = sig.span
        namer = self.globals.child()
        ins: list = []
        outs: list = []
        for p in sig.params:
            sem = p.semantic or p.var.semantic
            leaves = list(self._leaves(p.var.type, sem, "", p.var.span))
            (ins if p.direction is not ir.ParamDir.OUT else outs).append((p, leaves))
            if p.direction is ir.ParamDir.INOUT:
                outs.append((p, leaves))
        ret_leaves = []
        if not isinstance(sig.return_type, Void):
            ret_leaves = list(self._leaves(sig.return_type, sig.return_semantic, "", span))

        var_sems = sorted({s for _, lv in (ins if stage == "ps" else outs) for s, _, _ in lv}
                          | ({s for s, _, _ in ret_leaves} if stage == "vs" else set()))
        var_sems = [s for s in var_sems if not s.startswith("SV_")]
        locs = dict(self.varyings) if self.varyings else {}
        nxt = max(locs.values(), default=-1) + 1
        for s in var_sems:
            if s not in locs:
                locs[s] = nxt
                nxt += 1

        decls: list[str] = []
        body: list[str] = []
        vs_loc = 0
        # Stage inputs.
        local_of: dict[ir.Param, str] = {}
        for p, leaves in ins:
            lname = namer.fresh(p.var.name, report=False)
            local_of[p] = lname
            body.append(f"    {self.decl(p.var.type, lname)};")
            for sem, path, t in leaves:
                g = self.type_name(t)
                src = None
                if stage == "vs" and not sem.startswith("SV_"):
                    vname = namer.fresh(f"{p.var.name}{path}".replace(".", "_"), report=False)
                    decls.append(f"layout(location = {vs_loc}) in {g} {vname};")
                    self.shader.inputs.append((sem, vs_loc, vname, g))
                    vs_loc += 1
                    src = vname
                elif stage == "ps" and not sem.startswith("SV_"):
                    vname = f"v_{sem}"
                    flat = "flat " if not scalar_of(t).kind.is_float else ""
                    decls.append(f"layout(location = {locs[sem]}) {flat}in {g} {vname};")
                    self.shader.inputs.append((sem, locs[sem], vname, g))
                    src = vname
                else:
                    src = self._builtin_input(sem, t, span)
                    self.shader.inputs.append((sem, None, src, g))
                body.append(f"    {lname}{path} = {src};")
        # Call.
        args = []
        for p in sig.params:
            if p in local_of:
                args.append(local_of[p])
            else:
                lname = namer.fresh(p.var.name, report=False)
                local_of[p] = lname
                body.append(f"    {self.decl(p.var.type, lname)};")
                args.append(lname)
        call = f"{self.func_names[sig]}({', '.join(args)})"
        if ret_leaves:
            rname = namer.fresh("result", report=False)
            body.append(f"    {self.decl(sig.return_type, rname)} = {call};")
            outs.append((None, ret_leaves))
        else:
            body.append(f"    {call};")
        # Stage outputs.
        for p, leaves in outs:
            base = rname if p is None else local_of[p]
            for sem, path, t in leaves:
                g = self.type_name(t)
                dst = self._output(sem, t, g, locs, decls, span)
                val = f"{base}{path}"
                if sem == "SV_Position":
                    body.append(f"    gl_Position = {val};")
                    if self.remap_depth:
                        body.append("    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;")
                elif dst:
                    body.append(f"    {dst} = {val};")
        self._interface_decls += decls
        return "\n".join(["void main()", "{"] + body + ["}"]) + "\n"

    def _builtin_input(self, sem: str, t: Type, span) -> str:
        stage = self.m.stage
        g = self.type_name(t)
        n = t.size if isinstance(t, Vector) else 1
        table = {
            ("vs", "SV_VERTEXID"): ("uint(gl_VertexID)", 1),
            ("vs", "SV_INSTANCEID"): ("uint(gl_InstanceID)", 1),
            ("ps", "SV_Position"): ("vec4(gl_FragCoord.xyz, 1.0 / gl_FragCoord.w)", 4),
            ("ps", "SV_ISFRONTFACE"): ("gl_FrontFacing", 1),
            ("cs", "SV_DISPATCHTHREADID"): ("gl_GlobalInvocationID", 3),
            ("cs", "SV_GROUPID"): ("gl_WorkGroupID", 3),
            ("cs", "SV_GROUPTHREADID"): ("gl_LocalInvocationID", 3),
            ("cs", "SV_GROUPINDEX"): ("gl_LocalInvocationIndex", 1),
        }
        hit = table.get((stage, sem))
        if hit is None:
            return self.error(f"system value '{sem}' is not supported as a {stage} input",
                              span)
        src, m = hit
        if n < m:
            src = f"{src}.{_COMP[:n]}"
        return f"{g}({src})" if not src.startswith(g + "(") else src

    def _output(self, sem: str, t: Type, g: str, locs, decls, span) -> str | None:
        stage = self.m.stage
        if sem == "SV_Position" and stage == "vs":
            self.shader.outputs.append((sem, None, "gl_Position", g))
            return None
        if stage == "vs" and not sem.startswith("SV_"):
            if scalar_of(t).kind is ScalarKind.BOOL:
                return self.error(f"bool varying '{sem}' has no GLSL equivalent", span)
            flat = "flat " if not scalar_of(t).kind.is_float else ""
            name = f"v_{sem}"
            decls.append(f"layout(location = {locs[sem]}) {flat}out {g} {name};")
            self.shader.outputs.append((sem, locs[sem], name, g))
            return name
        if stage == "ps" and sem.startswith("SV_Target"):
            n = int(sem[9:] or 0)
            name = f"out_Target{n}"
            decls.append(f"layout(location = {n}) out {g} {name};")
            self.shader.outputs.append((sem, n, name, g))
            return name
        if stage == "ps" and sem == "SV_DEPTH":
            self.shader.outputs.append((sem, None, "gl_FragDepth", g))
            return "gl_FragDepth"
        return self.error(f"'{sem}' is not supported as a {stage} output", span)


def _as_matrix(t: Type, left: bool) -> Matrix:
    """The matrix shape a mul operand acts as: a left vector is a row, a right one a column."""
    if isinstance(t, Matrix):
        return t
    n = t.size if isinstance(t, Vector) else 1
    s = scalar_of(t)
    return Matrix(s, 1, n) if left else Matrix(s, n, 1)


def _is_constant(e: ir.Expr) -> bool:
    if isinstance(e, ir.Literal):
        return True
    if isinstance(e, (ir.Construct, ir.Intrinsic)):
        return False
    if isinstance(e, (ir.Convert, ir.Splat)):
        return _is_constant(e.value)
    return False


def _float_text(v: float, single: bool = False) -> str:
    if single:
        # Shortest text that reads back as this float32.
        v = _struct.unpack("<f", _struct.pack("<f", v))[0]
        for digits in range(6, 18):
            text = f"{v:.{digits}g}"
            if _struct.unpack("<f", _struct.pack("<f", float(text)))[0] == v:
                break
    else:
        text = repr(v)
    if "e" in text or "E" in text:
        mant, _, exp = text.partition("e")
        if "." not in mant:
            mant += ".0"
        return f"{mant}e{exp}"
    if "." not in text and "inf" not in text and "nan" not in text:
        text += ".0"
    return text


_SCALAR = {
    ScalarKind.BOOL: "bool", ScalarKind.INT: "int", ScalarKind.UINT: "uint",
    ScalarKind.HALF: "float", ScalarKind.FLOAT: "float", ScalarKind.DOUBLE: "double",
}
_VPREFIX = {
    ScalarKind.BOOL: "b", ScalarKind.INT: "i", ScalarKind.UINT: "u",
    ScalarKind.HALF: "", ScalarKind.FLOAT: "", ScalarKind.DOUBLE: "d",
}

__all__ = ["CompileError", "GlslShader", "emit_for_cli", "emit_glsl", "normalize_semantic"]
