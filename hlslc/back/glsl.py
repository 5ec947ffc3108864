"""The GLSL writer: IR module -> `#version 430 core` (or 450) source for one stage.

Stage: backend.  Input is a checked `ir.Module`; `emit_glsl` first runs the pass pipeline
(`hlslc.passes.pipeline.prepare(module, "glsl")`: uniform-argument specialization, loop
forms GLSL can spell, the legalized D3D rules), so the writer only maps IR to text.  Output
is a `GlslShader` with the source and its reflection (renames, stage inputs/outputs with
locations, cbuffer bindings).

Conventions (docs/glsl.md explains each):

* Names: HLSL names are kept; clashes with GLSL reserved words and built-ins get a `_`
  suffix, and every name the backend itself introduces is drawn from the same module namer
  (`glsl_names`), so no HLSL identifier can collide with one.  User functions stay functions;
  the entry point stays a function too and a generated `main` feeds it the stage inputs and
  stores its results.
* Matrices: HLSL `floatRxC` M is held as GLSL `matRxC` G = transpose(M) (R columns of C
  components), so `M[i]` is `G[i]`, `M._mRC` is `G[R][C]`, constructors take the same
  components in the same order, and every `mul(a, b)` with no 1-sized dimension is `b * a`.
  A matrix with one row or one column is held as the vector (or scalar) of its components.
* Component-wise matrix `*` is `matrixCompMult`; vector comparisons use `lessThan` & co.
* cbuffers are `uvec4` register arrays read through accessors (`glsl_cbuffer`).
* Intrinsics come from the intrinsic table's GLSL column; `hlsl_*` names are helpers
  (`glsl_helpers`) emitted once per argument type.

The writer is three modules plus the `main` writers: this one (the public entry points, the
order of the output, global names, cbuffer blocks, functions and statements), `glsl_expr`
(types and expressions, uniform reads) and, for `main`, either `glsl_stage` (the stage
interface of a vertex, pixel or compute entry) or `glsl_compute` (the compute wrapper that
runs one function per lane for `hlslc.run.gl`).  A `main` writer sees the writer only
through the small public surface `glsl_stage.WriterSurface` names (types, names, the module
namer, declarations, the reflection record); imports go one way: compute -> glsl -> stage.

Invariants: output is deterministic (everything is emitted in IR order or sorted); the writer
never changes semantics silently -- what GLSL cannot express (integer or bool matrices with
both dimensions > 1 that `passes/int_matrices.py` left: in structs and cbuffers; bool stage
varyings) is a `CompileError` with the HLSL span.
"""

from __future__ import annotations

from collections.abc import Callable

from hlslc.back.glsl_cbuffer import CBufferReader
from hlslc.back.glsl_expr import ExprWriter, is_flat_matrix
from hlslc.back.glsl_expr import _float_text as _float_text  # re-exported for the tests
from hlslc.back.glsl_names import Namer
from hlslc.back.glsl_stage import normalize_semantic, write_main
from hlslc.diagnostics import CompileError
from hlslc.ir import nodes as ir
from hlslc.ir.types import Matrix, Struct
from hlslc.layout import BufferLayout, layout_cbuffer
from hlslc.record import Record, field

TYPE_CHECKING = False  # (not typing's: importing typing costs milliseconds)
if TYPE_CHECKING:
    from hlslc.back.glsl_resources import ResourceBinding


class GlslShader(Record, frozen=False):  # (a record: `dataclasses` costs ~8 ms to import)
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
    # textures, samplers and buffers: the GLSL objects and bindings (glsl_resources)
    resources: list[ResourceBinding] = field(default_factory=list)

    def varying_locations(self) -> dict[str, int]:
        """Semantic -> location of the VS outputs / PS inputs (for matching a PS to a VS)."""
        items = self.outputs if self.stage == "vs" else self.inputs
        return {s: loc for s, loc, _, _ in items if loc is not None and not s.startswith("SV_")}


MainWriter = Callable[["GlslWriter"], str]


class _NoResources:
    """`glsl_resources.ResourceWriter`'s stand-in for a module that declares no resources
    (most shaders): nothing to declare or bind, and no expression is rooted at a resource, so
    every question the writer asks has ResourceWriter's "not mine" answer (None)."""

    decls: tuple = ()
    extensions: tuple = ()
    bindings: tuple = ()

    @staticmethod
    def store(s: ir.Assign) -> None:
        return None

    element_read = _element_path = store


_NO_RESOURCES = _NoResources()


def emit_glsl(module: ir.Module, *, version: int = 430, remap_depth: bool = False,
              varyings: dict[str, int] | None = None, main: MainWriter | None = None,
              prepared: bool = False) -> GlslShader:
    """Translate `module`'s entry point (or, with no entry, just its functions) to GLSL.

    `varyings` fixes semantic -> location for VS outputs / PS inputs; by default the
    semantics the module itself uses get 0, 1, ... in sorted order (a PS reading a subset of
    a VS's outputs should pass the VS's `varying_locations()`).  `main(writer)`, when given,
    writes `void main()` instead of the stage interface (`glsl_compute` passes its wrapper);
    `prepared` says the caller already ran the pass pipeline for "glsl".
    """
    if not prepared:
        from hlslc.passes.pipeline import prepare

        module = prepare(module, "glsl")
    if main is None:
        main = write_main if module.entry is not None else None
    return GlslWriter(module, version, remap_depth, varyings, main).run()


def emit_for_cli(module: ir.Module, args) -> str:
    """`hlslc compile --target glsl`: the shader, with its reflection as comments after
    `#version` (which must stay the first line)."""
    shader = emit_glsl(module, version=getattr(args, "glsl_version", 430) or 430,
                       remap_depth=bool(getattr(args, "remap_depth", False)))
    first, _, rest = shader.source.partition("\n")
    return "\n".join([first, *reflection_comment(shader), rest])


def reflection_comment(shader: GlslShader) -> list[str]:
    """The stage interface, cbuffer bindings and renames as `//` lines, for a reader of the
    GLSL (the same facts `GlslShader` holds for programs)."""
    lines = ["// hlslc reflection:"]
    for direction, items in (("in", shader.inputs), ("out", shader.outputs)):
        for semantic, location, name, type_name in items:
            where = f"location {location}" if location is not None else "built-in"
            lines.append(f"//   {direction:<3} {where:<11} {semantic:<14} {type_name} {name}")
    for cbuffer, binding in shader.cbuffer_bindings.items():
        lines.append(f"//   cbuffer {cbuffer}: binding {binding}, "
                     f"block {shader.block_names.get(cbuffer, cbuffer)}")
    if shader.resources:
        from hlslc.back.glsl_resources import reflection_lines

        lines += reflection_lines(shader.resources)
    for old, new in shader.renames.items():
        lines.append(f"//   renamed {old} -> {new} (a GLSL reserved word or built-in)")
    return lines


class GlslWriter(ExprWriter):
    """Writes one module; `run` returns its `GlslShader`.  `main(writer)`, when given, writes
    `void main()` through the public surface below (`glsl_stage.WriterSurface`)."""

    def __init__(self, module: ir.Module, version: int, remap_depth: bool,
                 varyings: dict[str, int] | None, main: MainWriter | None = None):
        super().__init__()
        self.m = module
        self.main = main
        self.version = version
        self.remap_depth = remap_depth
        self.varyings = varyings
        self.func_names: dict[ir.Signature, str] = {}
        self.shader = GlslShader("", module.stage or "")
        self._blocks: list = []
        self._decls: list[str] = []  # global declarations a `main` writer adds
        self._deferred: list[str] = []  # assignments of globals with non-constant initializers
        self._const_globals: set[ir.Var] = set()  # globals written as GLSL `const`

    # --- the surface `main` writers use (glsl_stage.WriterSurface) ----------------------------

    @property
    def module(self) -> ir.Module:
        return self.m

    def func_name(self, sig: ir.Signature) -> str:
        """The GLSL name of a user function."""
        return self.func_names[sig]

    def field_name(self, struct: Struct, name: str) -> str:
        """The GLSL name of a struct field."""
        return self.field_names.get((struct.name, name), name)

    def global_name(self, var: ir.Var) -> str:
        """The GLSL name of a static global or uniform."""
        return self.var_names[var]

    def main_namer(self) -> Namer:
        """The namer for `main`: every module-level name is taken in it, and the names a
        `main` writer generates (its locals and the globals it declares) come from it."""
        return self.globals.child()

    def declare(self, text: str) -> None:
        """Add a global declaration (stage interface, buffer block) before the functions."""
        self._decls.append(text)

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
        if m.resources:  # (glsl_resources is imported only for a shader that has some)
            from hlslc.back.glsl_resources import ResourceWriter

            self.res = ResourceWriter(self)
            self.res.scan()
        else:
            self.res = _NO_RESOURCES

        body: list[str] = []
        for g in m.globals:
            body.append(self._global(g))
        fn_texts = [self._function(f) for f in m.functions]
        main_text = self.main(self) if self.main is not None else ""
        struct_texts = [self._struct(s) for s in m.structs]  # before check: field types
        self.diags.check()

        out = [f"#version {self.version} core", *self.extensions, *self.res.extensions, ""]
        out += struct_texts
        out += self._decls
        for text in self._block_decls():
            out.append(text)
        if self.res.decls:
            out += [*self.res.decls, ""]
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
        self.shader.resources = list(self.res.bindings)
        return self.shader

    # --- structs -----------------------------------------------------------------------------

    def _struct(self, s: Struct) -> str:
        from hlslc.passes.int_matrices import held_type  # (loaded by the GLSL pipeline)

        lines = [f"struct {self.struct_names[s.name]}", "{"]
        for f in s.fields:
            t = held_type(f.type)  # an integer matrix: its rows (passes/int_matrices)
            lines.append(f"    {self.decl(t, self.field_names[(s.name, f.name)])};")
        if not s.fields:  # GLSL has no empty struct: one member no HLSL name can reach
            lines.append("    int hlslc_empty;")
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

    # --- globals and functions ---------------------------------------------------------------

    def _global(self, g: ir.Global) -> str:
        v = g.var
        if v.kind is ir.VarKind.SHARED:
            from hlslc.back import glsl_sync

            return glsl_sync.shared_decl(self, g)
        init = self.expr(g.init) if g.init is not None else self.zero(v.type)
        if g.init is not None and not _is_constant_tree(g.init, self._const_globals):
            # GLSL wants a constant initializer at global scope; HLSL runs this one (say, a
            # cbuffer member) before the entry: a plain global, assigned first in the entry.
            self._deferred.append(f"    {self.var_names[v]} = {init};")
            return f"{self.decl(v.type, self.var_names[v], v.span)};"
        if v.const:
            self._const_globals.add(v)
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
        if sig is self.m.entry and self._deferred:  # the globals HLSL initializes at start
            lines[1:2] = ["{", *self._deferred]
        return "\n".join(lines) + "\n"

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
            store = self.res.store(s)  # into a RW buffer or texture, else None
            out.append(pad + (store or f"{self.lvalue(s.target)} = {self.expr(s.value)};"))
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
        elif isinstance(s, ir.Barrier):  # compute statements: glsl_sync
            from hlslc.back import glsl_sync

            out += [pad + line for line in glsl_sync.barrier_lines(s)]
        elif isinstance(s, ir.Atomic):
            from hlslc.back import glsl_sync

            out.append(pad + glsl_sync.atomic_line(self, s))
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
        # `passes.loop_forms` has reduced every loop to one of these two shapes.
        pad = "    " * depth
        cond = self.expr(s.cond) if s.cond is not None else ""
        if s.cond_prelude.stmts or (s.step.stmts and not s.test_first) or \
                not all(isinstance(x, ir.Assign) for x in s.step.stmts):
            raise AssertionError("a loop GLSL cannot spell reached the writer "
                                 "(passes.pipeline.prepare runs passes.loop_forms)")
        if s.test_first:
            step = ", ".join(f"{self.lvalue(x.target)} = {self.expr(x.value)}"
                             for x in s.step.stmts)
            out.append(f"{pad}for (; {cond}; {step})")
            self._block(s.body, out, depth)
            return
        out.append(f"{pad}do")
        self._block(s.body, out, depth)
        out[-1] += f" while ({cond or 'true'});"


def _is_constant_tree(e: ir.Expr, consts: set) -> bool:
    """Whether the writer spells `e` as a GLSL constant expression (what a global initializer
    must be): literals, `const` globals (`consts`), and constructors, conversions, splats,
    swizzles, members and the native + - * (not on matrices) of such."""
    if isinstance(e, ir.Literal):
        return True
    if isinstance(e, ir.Load):
        return e.var in consts
    if isinstance(e, ir.Construct):
        return all(_is_constant_tree(a, consts) for a in e.args)
    if isinstance(e, (ir.Convert, ir.Splat)):
        return _is_constant_tree(e.value, consts)
    if isinstance(e, (ir.Swizzle, ir.Member)):
        return _is_constant_tree(e.base, consts)
    if isinstance(e, ir.Unary):
        return e.op == "-" and not isinstance(e.type, Matrix) and \
            _is_constant_tree(e.operand, consts)
    if isinstance(e, ir.Binary):
        return (e.op in ("+", "-", "*") and not isinstance(e.type, Matrix)
                and _is_constant_tree(e.lhs, consts) and _is_constant_tree(e.rhs, consts))
    return False


def _is_constant(e: ir.Expr) -> bool:
    if isinstance(e, ir.Literal):
        return True
    if isinstance(e, (ir.Construct, ir.Intrinsic)):
        return False
    if isinstance(e, (ir.Convert, ir.Splat)):
        return _is_constant(e.value)
    return False


__all__ = ["CompileError", "GlslShader", "GlslWriter", "emit_for_cli", "emit_glsl",
           "is_flat_matrix", "normalize_semantic"]
