"""The GLSL stage interface: the generated `main` that feeds an entry point its inputs.

Stage: part of the GLSL backend (`hlslc.back.glsl`).  An HLSL entry point stays an ordinary
GLSL function; `write_main` writes the `void main()` around it for a vertex, pixel or compute
shader (`glsl_compute` plays the same role for `hlslc.run.gl.load_function`).  It flattens
every parameter and the return value into semantic leaves, declares one `in`/`out` variable
per leaf, copies them into locals, calls the entry and stores its results.

A `main` writer sees the GLSL writer only through `WriterSurface` (defined here, implemented
by `glsl.GlslWriter`), so this module imports nothing of the writer's: the module being
written, GLSL types and zero values, the names the writer gave functions, fields and
globals, the module namer's `main_namer()` (every name `main` introduces -- locals and
interface variables -- comes from it, so none can collide with an HLSL name), `declare` for
global declarations, the reflection record `shader`, and `error`.

Invariants: varying locations are fixed by the caller's `varyings` map or else assigned in
sorted semantic order, so a VS and a PS compiled apart agree (`GlslShader.varying_locations`);
VS inputs take locations in parameter order; every declared interface variable is recorded in
`GlslShader.inputs`/`outputs` (built-ins with location None); a semantic or system value GLSL
cannot express is a `CompileError` with the HLSL span, never a silent change.
"""

from __future__ import annotations

from hlslc.back.glsl_names import Namer
from hlslc.ir import nodes as ir
from hlslc.ir.types import Array, Matrix, ScalarKind, Struct, Type, Vector, Void, scalar_of

TYPE_CHECKING = False  # (not typing's: `hlslc compile` never imports typing, ~3 ms)
if TYPE_CHECKING:
    from typing import Any, Protocol
else:
    Protocol = object  # a structural type for checkers; at run time documentation only


class WriterSurface(Protocol):
    """What a `main` writer may use of the GLSL writer (`glsl.GlslWriter` provides it)."""

    module: ir.Module
    shader: Any  # glsl.GlslShader: its inputs/outputs lists are the stage reflection
    varyings: dict[str, int] | None
    remap_depth: bool

    def type_name(self, t: Type, span=None) -> str: ...
    def decl(self, t: Type, name: str, span=None) -> str: ...
    def zero(self, t: Type) -> str: ...
    def func_name(self, sig: ir.Signature) -> str: ...
    def field_name(self, struct: Struct, name: str) -> str: ...
    def global_name(self, var: ir.Var) -> str: ...
    def main_namer(self) -> Namer: ...
    def declare(self, text: str) -> None: ...
    def error(self, msg: str, span) -> str: ...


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


def numthreads(entry: ir.Signature) -> tuple[int, int, int]:
    """A compute entry's `[numthreads(x, y, z)]`, missing dimensions 1."""
    for at in entry.attributes:
        if at.name.lower() == "numthreads":
            vals = [int(x) for x in at.args] + [1, 1, 1]
            return vals[0], vals[1], vals[2]
    return 1, 1, 1


def split_semantic(sem: str) -> tuple[str, int]:
    """'TEXCOORD3' -> ('TEXCOORD', 3); 'COLOR' -> ('COLOR', 0)."""
    k = len(sem)
    while k > 0 and sem[k - 1].isdigit():
        k -= 1
    return sem[:k], int(sem[k:] or 0)


def _slots(t: Type) -> int:
    """How many semantic indices a D3D signature element of type `t` takes (a matrix: one
    per row)."""
    return t.rows if isinstance(t, Matrix) else 1


def _flat(w: WriterSurface, t: Type, path: str):
    """(access path suffix, type) of every leaf of a value, arrays element by element."""
    if isinstance(t, Struct):
        for f in t.fields:
            yield from _flat(w, f.type, f"{path}.{w.field_name(t, f.name)}")
    elif isinstance(t, Array):
        for i in range(t.length):
            yield from _flat(w, t.element, f"{path}[{i}]")
    else:
        yield path, t


def _numbered(w: WriterSurface, t: Type, sem: str, path: str):
    """D3D's rule for a semantic on an aggregate: the leaves take consecutive indices from
    it (`float4 m[2] : A` is A0, A1; `PSIn i : INPUT` gives its fields INPUT0, INPUT1, ...,
    overriding their own semantics, as FXC and DXC do)."""
    base, index = split_semantic(sem)
    for p, leaf in _flat(w, t, path):
        yield normalize_semantic(f"{base}{index}"), p, leaf
        index += _slots(leaf)


def _leaves(w: WriterSurface, t: Type, sem: str | None, path: str, span):
    """(semantic, access path suffix, type) for every stage-interface leaf of a value."""
    if isinstance(t, Struct):
        if sem is not None:
            yield from _numbered(w, t, sem, path)
            return
        for f in t.fields:
            fname = w.field_name(t, f.name)
            yield from _leaves(w, f.type, f.semantic, f"{path}.{fname}", span)
        return
    if sem is None:
        w.error(f"entry point value '{path}' has no semantic", span)
        return
    if isinstance(t, Array) and not sem.upper().startswith("SV_"):
        yield from _numbered(w, t, sem, path)
        return
    yield normalize_semantic(sem), path, t


def write_main(w: WriterSurface) -> str:
    """`void main()` for the module's entry; its in/out declarations go to `w.declare`."""
    sig = w.module.entry
    stage = w.module.stage
    span = sig.span
    namer = w.main_namer()
    if stage == "cs":
        x, y, z = numthreads(sig)
        w.declare(f"layout(local_size_x = {x}, local_size_y = {y}, local_size_z = {z}) in;\n")
    ins: list = []
    outs: list = []
    for p in sig.params:
        sem = p.semantic or p.var.semantic
        leaves = list(_leaves(w, p.var.type, sem, "", p.var.span))
        (ins if p.direction is not ir.ParamDir.OUT else outs).append((p, leaves))
        if p.direction is ir.ParamDir.INOUT:
            outs.append((p, leaves))
    ret_leaves = []
    if not isinstance(sig.return_type, Void):
        ret_leaves = list(_leaves(w, sig.return_type, sig.return_semantic, "", span))

    var_sems = sorted({s for _, lv in (ins if stage == "ps" else outs) for s, _, _ in lv}
                      | ({s for s, _, _ in ret_leaves} if stage == "vs" else set()))
    var_sems = [s for s in var_sems if not s.startswith("SV_")]
    locs = dict(w.varyings) if w.varyings else {}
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
        body.append(f"    {w.decl(p.var.type, lname)};")
        for sem, path, t in leaves:
            g = w.type_name(t)
            src = None
            if stage == "vs" and (not sem.startswith("SV_") or sem == "SV_Position"):
                # (a VS's SV_Position input is an ordinary attribute)
                vname = namer.fresh(f"{p.var.name}{path}".replace(".", "_").replace("[", "")
                                    .replace("]", ""), report=False)
                decls.append(f"layout(location = {vs_loc}) in {g} {vname};")
                w.shader.inputs.append((sem, vs_loc, vname, g))
                vs_loc += 1
                src = vname
            elif stage == "ps" and not sem.startswith("SV_"):
                vname = namer.generated(f"v_{sem}")
                flat = "flat " if not scalar_of(t).kind.is_float else ""
                decls.append(f"layout(location = {locs[sem]}) {flat}in {g} {vname};")
                w.shader.inputs.append((sem, locs[sem], vname, g))
                src = vname
            else:
                src = _builtin_input(w, sem, t, span)
                w.shader.inputs.append((sem, None, src, g))
            body.append(f"    {lname}{path} = {src};")
    # Call.
    args = []
    for p in sig.params:
        if p in local_of:
            args.append(local_of[p])
        else:
            lname = namer.fresh(p.var.name, report=False)
            local_of[p] = lname
            body.append(f"    {w.decl(p.var.type, lname)};")
            args.append(lname)
    call = f"{w.func_name(sig)}({', '.join(args)})"
    if ret_leaves:
        rname = namer.generated("result")
        body.append(f"    {w.decl(sig.return_type, rname)} = {call};")
        outs.append((None, ret_leaves))
    else:
        body.append(f"    {call};")
    # Stage outputs.
    for p, leaves in outs:
        base = rname if p is None else local_of[p]
        for sem, path, t in leaves:
            g = w.type_name(t)
            val = f"{base}{path}" if sem != "SV_COVERAGE" else f"int({base}{path})"
            dst = None if sem.startswith(_DISTANCES) else \
                _output(w, namer, sem, t, g, locs, decls, span)
            if sem.startswith(_DISTANCES):
                body.extend(_distance_output(w, sem, t, val, span))
            elif sem == "SV_Position":
                body.append(f"    gl_Position = {val};")
                if w.remap_depth:
                    body.append("    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;")
            elif dst:
                body.append(f"    {dst} = {val};")
    for d in decls:
        w.declare(d)
    return "\n".join(["void main()", "{"] + body + ["}"]) + "\n"


def _builtin_input(w: WriterSurface, sem: str, t: Type, span) -> str:
    """The GLSL built-in a system-value input reads, converted to the parameter's type."""
    stage = w.module.stage
    g = w.type_name(t)
    n = t.size if isinstance(t, Vector) else 1
    table = {
        ("vs", "SV_VERTEXID"): ("uint(gl_VertexID)", 1),
        ("vs", "SV_INSTANCEID"): ("uint(gl_InstanceID)", 1),
        ("ps", "SV_Position"): ("vec4(gl_FragCoord.xyz, 1.0 / gl_FragCoord.w)", 4),
        ("ps", "SV_ISFRONTFACE"): ("gl_FrontFacing", 1),
        ("ps", "SV_PRIMITIVEID"): ("uint(gl_PrimitiveID)", 1),
        ("ps", "SV_COVERAGE"): ("uint(gl_SampleMaskIn[0])", 1),
        ("ps", "SV_SAMPLEINDEX"): ("uint(gl_SampleID)", 1),
        ("cs", "SV_DISPATCHTHREADID"): ("gl_GlobalInvocationID", 3),
        ("cs", "SV_GROUPID"): ("gl_WorkGroupID", 3),
        ("cs", "SV_GROUPTHREADID"): ("gl_LocalInvocationID", 3),
        ("cs", "SV_GROUPINDEX"): ("gl_LocalInvocationIndex", 1),
    }
    hit = table.get((stage, sem))
    if hit is None and stage == "ps" and sem.startswith(_DISTANCES):
        return _distance_input(w, sem, t, span)
    if hit is None:
        return w.error(f"system value '{sem}' is not supported as a {stage} input", span)
    src, m = hit
    if n < m:
        src = f"{src}.{'xyzw'[:n]}"
    return f"{g}({src})" if not src.startswith(g + "(") else src


def _output(w: WriterSurface, namer: Namer, sem: str, t: Type, g: str, locs, decls,
            span) -> str | None:
    """Declares (in `decls`) and records the output variable for one leaf; its name, or None
    for `SV_Position`, which `write_main` stores into `gl_Position` itself."""
    stage = w.module.stage
    if sem == "SV_Position" and stage == "vs":
        w.shader.outputs.append((sem, None, "gl_Position", g))
        return None
    if stage == "vs" and not sem.startswith("SV_"):
        if scalar_of(t).kind is ScalarKind.BOOL:
            return w.error(f"bool varying '{sem}' has no GLSL equivalent", span)
        flat = "flat " if not scalar_of(t).kind.is_float else ""
        name = namer.generated(f"v_{sem}")
        decls.append(f"layout(location = {locs[sem]}) {flat}out {g} {name};")
        w.shader.outputs.append((sem, locs[sem], name, g))
        return name
    if stage == "ps" and sem.startswith("SV_Target"):
        n = int(sem[9:] or 0)
        name = namer.generated(f"out_Target{n}")
        decls.append(f"layout(location = {n}) out {g} {name};")
        w.shader.outputs.append((sem, n, name, g))
        return name
    if stage == "ps" and sem in _DEPTHS:
        w.shader.outputs.append((sem, None, "gl_FragDepth", g))
        if _DEPTHS[sem]:  # conservative depth: GL 4.2's layout on the redeclared built-in
            decls.append(f"layout({_DEPTHS[sem]}) out float gl_FragDepth;")
        return "gl_FragDepth"
    if stage == "ps" and sem == "SV_COVERAGE":
        w.shader.outputs.append((sem, None, "gl_SampleMask", g))
        return "gl_SampleMask[0]"
    return w.error(f"'{sem}' is not supported as a {stage} output", span)


# --- system values of issue 11 (R3; docs/semantics.md "System values") -----------------------

_DEPTHS = {"SV_DEPTH": None, "SV_DEPTHGREATEREQUAL": "depth_greater",
           "SV_DEPTHLESSEQUAL": "depth_less"}
_DISTANCES = ("SV_CLIPDISTANCE", "SV_CULLDISTANCE")


def _distance_slots(w: WriterSurface, sem: str, t: Type, span):
    base = "gl_ClipDistance" if sem.startswith("SV_CLIP") else "gl_CullDistance"
    index = sem[len("SV_CLIPDISTANCE"):]
    if (index and not index.isdigit()) or not scalar_of(t).kind.is_float \
            or int(index or 0) > 1:
        w.error(f"'{sem}' is supported as a float value with semantic index 0 or 1", span)
        return base, 0, 0
    if base == "gl_CullDistance" and getattr(w, "version", 450) < 450:
        w.error(f"'{sem}' needs GLSL 4.50 (gl_CullDistance is not in 4.30): compile with "
                "--glsl-version 450", span)
        return base, 0, 0
    return base, 4 * int(index or 0), t.size if isinstance(t, Vector) else 1


def _distance_input(w: WriterSurface, sem: str, t: Type, span) -> str:
    """A pixel shader reading the interpolated distances its vertex shader wrote."""
    base, k, n = _distance_slots(w, sem, t, span)
    parts = ", ".join(f"{base}[{k + i}]" for i in range(n))
    return f"{w.type_name(t)}({parts})"


def _distance_output(w: WriterSurface, sem: str, t: Type, val: str, span) -> list[str]:
    """`SV_ClipDistanceK` / `SV_CullDistanceK` (a float or floatN): component i of semantic
    index K is array element 4K + i of `gl_ClipDistance` / `gl_CullDistance`, as D3D packs
    up to two float4 registers of each into one array of distances."""
    if w.module.stage != "vs":
        w.error(f"'{sem}' is supported as a vertex shader output only", span)
        return []
    base, k, n = _distance_slots(w, sem, t, span)
    w.shader.outputs.append((sem, None, base, w.type_name(t)))
    if n == 1:
        return [f"    {base}[{k}] = float({val});"]
    return [f"    {base}[{k + i}] = float({val}.{'xyzw'[i]});" for i in range(n)]
