"""The GLSL compute wrapper: one HLSL function run once per lane, for `hlslc.run.gl`.

Stage: backend (beside `glsl_stage`, which writes a real entry point's `main`).  Given a
module, one of its functions and the contract's input and output leaves (`hlslc.run.contract`
defines them; this module only lays them out), `emit_lane_program` returns a `LaneProgram`:
the GLSL of a compute shader and the word layout the runtime packs and unpacks.

Inputs and outputs are 32-bit words of storage buffers in an explicit layout chosen here (no
std430 rules), so integers and float bits round-trip exactly.  Outputs share one buffer: with
P = N rounded up to a multiple of 4 (`LaneProgram.padded`), each leaf (`Slot`) owns the
region of `N * words` words starting at word `P * offset`, lane-major inside it (lane l's
components at `P * offset + l * words + j`), so the runtime reads each output as a
contiguous view.  Inputs are laid out the same way, lane-major per leaf, and each leaf has
its own storage block (`Slot.binding`: B, then B + 2, B + 3, ... where B, with B + 1 for the
outputs, is the first binding the module's own storage buffers leave free) when at most
`MAX_LEAF_BLOCKS` leaves are read: each leaf's words are then exactly the caller's (N, ...)
array, which the runtime can hand to the driver without copying it (`hlslc.run.gl`).  With
more leaves they share one block at binding B in regions, as the outputs do, which keeps
within the 8 storage blocks GL 4.3 guarantees a compute shader.  Regions start on 16-byte
boundaries, so an output of 2 or 4 words per lane (a `float4`) is stored with one
`uvec2`/`uvec4` store per lane through an aliased view of the buffer -- on llvmpipe that is
measurably faster than four scalar stores.  `main` reads the
words into the function's parameters, calls it and writes the return value, the
`out`/`inout` parameters and, when the function may discard, a `discarded` word.  GLSL
compute shaders cannot `discard`, so the pass pipeline lowers it to a flag and an early
return (`passes.discard`).  An input leaf the function never reads (a struct field of a
parameter that is only read field by field, like the PS's unused `pin.PosH`) gets no region
and is zero in the shader, so the runtime neither converts nor uploads it.  The function
becomes the module's entry before
the passes run, so its own signature is never specialized, and only the functions it reaches
are emitted.

Invariants: every name the wrapper introduces (buffer blocks and members, the lane-count
uniform, the lane index and locals) comes from the writer's module namer through
`WriterSurface.main_namer`, so no HLSL identifier -- `in_words`, `lane_count`, `main` --
can collide with one; the names the runtime needs are in `LaneProgram`; offsets are in
leaf order, each leaf's components in HLSL order (matrices row by row).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from hlslc.back.glsl import GlslShader, emit_glsl, is_flat_matrix
from hlslc.back.glsl_stage import WriterSurface
from hlslc.ir import nodes as ir
from hlslc.ir.types import (
    BOOL,
    Array,
    Buffer,
    Matrix,
    ScalarKind,
    Struct,
    Type,
    array_base,
    array_dims,
    scalar_of,
    value_shape,
)
from hlslc.passes.dce import unread_leaves
from hlslc.passes.discard import flag_var
from hlslc.passes.pipeline import prepare
from hlslc.passes.reachable import reachable
from hlslc.record import replace

LOCAL_SIZE = 64
# Input leaves that get a storage block each: with the output buffer's three views (uint,
# uvec2, uvec4), 4 + 3 blocks stay within GL 4.3's minimum of 8 per compute shader.
MAX_LEAF_BLOCKS = 4


@dataclass
class Slot:
    """One contract leaf in a lane's words."""

    key: str
    type: Type
    offset: int  # in 32-bit words within a lane (of its region in a shared block)
    words: int
    binding: int | None = None  # an input leaf's own storage block; None: in the shared one

    @property
    def kind(self) -> ScalarKind:
        return scalar_of(array_base(self.type)).kind


@dataclass
class LaneProgram:
    """A compute shader running one function per lane, and how its lanes are laid out."""

    shader: GlslShader
    in_slots: list[Slot]
    out_slots: list[Slot]  # the `discarded` slot last, when the function may discard
    in_words: int  # words per lane, over all slots (at least 1)
    out_words: int
    lane_count: str  # the GLSL name of the uniform holding N
    local_size: int = LOCAL_SIZE
    bindings: tuple[int, int] = (0, 1)  # storage buffers: inputs, outputs
    discards: bool = False
    names: dict[str, str] = field(default_factory=dict)  # generated name -> GLSL name

    @staticmethod
    def padded(n: int) -> int:
        """P: the lane count rounded up to a multiple of 4 (regions start at P * offset)."""
        return (n + 3) & ~3

    def region(self, n: int, slot: Slot) -> tuple[int, int]:
        """(first word, word count) of `slot`'s region for `n` lanes (in its own block, when
        it has one, the region starts at word 0)."""
        return self.padded(n) * slot.offset, n * slot.words

    @property
    def leaf_blocks(self) -> bool:
        """Whether each input leaf has its own storage block (`Slot.binding`)."""
        return any(s.binding is not None for s in self.in_slots)

    @property
    def next_binding(self) -> int:
        """The first storage-buffer binding the lane buffers leave free."""
        return max([self.bindings[1]] + [s.binding or 0 for s in self.in_slots]) + 1


def _words_per(kind: ScalarKind) -> int:
    return 2 if kind is ScalarKind.DOUBLE else 1


def _count(t: Type) -> int:
    return math.prod(value_shape(t)) * _words_per(scalar_of(array_base(t)).kind)


def _plan(leaves: list[tuple[str, Type]]) -> tuple[list[Slot], int]:
    slots, off = [], 0
    for key, t in leaves:
        n = _count(t)
        slots.append(Slot(key, t, off, n))
        off += n
    return slots, max(off, 1)


def emit_lane_program(module: ir.Module, sig: ir.Signature, inputs: list[tuple[str, Type]],
                      outputs: list[tuple[str, Type]],
                      discard_key: str | None = None) -> LaneProgram:
    """The compute shader for `sig` with lanes laid out as `inputs`/`outputs` (contract leaf
    order).  `discard_key`, for a function that may discard (`passes.discard`), names the
    bool output leaf, appended last, that says which lanes did."""
    discards = discard_key is not None
    flag = flag_var(discard_key or "discarded")
    module = reachable(replace(module, entry=sig, stage="cs"))
    module = prepare(module, "glsl", discard_flag=flag if discards else None)
    out_leaves = list(outputs) + ([(discard_key, BOOL)] if discards else [])
    entry = next((f for f in module.functions if f.sig is module.entry), None)
    dead = unread_leaves(entry, [k for k, _ in inputs])
    in_slots, in_words = _plan([(k, t) for k, t in inputs if k not in dead])
    # The module's own storage buffers (StructuredBuffer, ByteAddressBuffer: the GLSL writer
    # numbers them from 0) come first; the lane buffers take the bindings after them.
    base = _storage_count(module)
    bindings = (base, base + 1)
    if len(in_slots) <= MAX_LEAF_BLOCKS:
        for i, slot in enumerate(in_slots):  # bindings[1] is the outputs'
            slot.binding, slot.offset = (base if i == 0 else base + 1 + i), 0
    out_slots, out_words = _plan(out_leaves)
    program = LaneProgram(GlslShader("", "cs"), in_slots, out_slots, in_words, out_words, "",
                          bindings=bindings, discards=discards)
    wrapper = _Wrapper(program, module.entry, (discard_key, flag) if discards else None, dead)
    program.shader = emit_glsl(module, main=wrapper.write_main, prepared=True)
    return program


def _storage_count(module: ir.Module) -> int:
    """Storage-buffer bindings the module's resources may take (every buffer resource and
    array element counted: a typed Buffer that becomes a texture only leaves a gap)."""
    total = 0
    for r in getattr(module, "resources", ()):
        if isinstance(array_base(r.var.type), Buffer):
            total += math.prod(array_dims(r.var.type)) if isinstance(r.var.type, Array) else 1
    return total


class _Wrapper:
    def __init__(self, program: LaneProgram, sig: ir.Signature,
                 flag: tuple[str, ir.Var] | None, dead: set[str]):
        self.dead = dead
        self.p = program
        self.sig = sig
        self.flag = flag

    def write_main(self, w: WriterSurface) -> str:
        p, sig = self.p, self.sig
        namer = w.main_namer()
        names = {n: namer.generated(n) for n in (
            "LaneInputs", "LaneOutputs", "LaneOutputs2", "LaneOutputs4", "in_words",
            "out_words", "out_words2", "out_words4", "lane_count", "lane", "quads", "ret")}
        self.leaf_word = {}  # input slot key -> its own block's word array
        for i, slot in enumerate(p.in_slots):
            if slot.binding is not None:
                names[f"LaneInputs{i}"] = namer.generated(f"LaneInputs{i}")
                names[f"in_words{i}"] = self.leaf_word[slot.key] = \
                    namer.generated(f"in_words{i}")
        p.names = names
        p.lane_count = names["lane_count"]
        self.w, self.inw = w, names["in_words"]
        self.outw = {1: names["out_words"], 2: names["out_words2"], 4: names["out_words4"]}
        self.lane, self.quads = names["lane"], names["quads"]
        self.stores: set[int] = set()  # the store widths used, to declare only those views
        lane = names["lane"]
        # More than 65535 groups (the guaranteed maximum per dimension) go into rows of y.
        lines = [
            "void main()",
            "{",
            f"    uint {lane} = gl_GlobalInvocationID.y * gl_NumWorkGroups.x * {p.local_size}u"
            " + gl_GlobalInvocationID.x;",
            f"    if ({lane} >= {names['lane_count']})",
            "        return;",
            f"    uint {self.quads} = ({names['lane_count']} + 3u) / 4u;",
        ]
        in_of = {s.key: s for s in p.in_slots}
        args = []
        for param in sig.params:
            local = namer.generated(f"arg_{param.var.name}")
            args.append(local)
            t = param.var.type
            value = w.zero(t) if param.direction is ir.ParamDir.OUT else \
                self._read(t, param.var.name, in_of)
            lines.append(f"    {w.decl(t, local)} = {value};")
        call = f"{w.func_name(sig)}({', '.join(args)})"
        out_of = {s.key: s for s in p.out_slots}
        if sig.return_type.hlsl != "void":
            lines.append(f"    {w.decl(sig.return_type, names['ret'])} = {call};")
            self._write(sig.return_type, "return", names["ret"], out_of, lines)
        else:
            lines.append(f"    {call};")
        for param, local in zip(sig.params, args, strict=True):
            if param.direction is not ir.ParamDir.IN:
                self._write(param.var.type, param.var.name, local, out_of, lines)
        if self.flag is not None:
            key, var = self.flag
            self._write(BOOL, key, w.global_name(var), out_of, lines)
        lines.append("}")
        w.declare(f"layout(local_size_x = {p.local_size}) in;")
        if p.leaf_blocks:
            for i, slot in enumerate(p.in_slots):
                w.declare(f"layout(std430, binding = {slot.binding}) readonly buffer "
                          f"{names[f'LaneInputs{i}']} {{ uint {names[f'in_words{i}']}[]; }};")
        else:
            w.declare(f"layout(std430, binding = {p.bindings[0]}) readonly buffer "
                      f"{names['LaneInputs']} {{ uint {self.inw}[]; }};")
        for width, (block, member) in ((1, ("LaneOutputs", "out_words")),
                                       (2, ("LaneOutputs2", "out_words2")),
                                       (4, ("LaneOutputs4", "out_words4"))):
            if width in self.stores or width == 1:
                vec = "uint" if width == 1 else f"uvec{width}"
                w.declare(f"layout(std430, binding = {p.bindings[1]}) writeonly buffer "
                          f"{names[block]} {{ {vec} {names[member]}[]; }};")
        w.declare(f"uniform uint {names['lane_count']};\n")
        return "\n".join(lines) + "\n"

    # The contract's keys: 'p.field' for struct fields, 'p[i]' for elements of an array of
    # structs, one leaf for a numeric value or array of numeric values.
    def _read(self, t: Type, key: str, slots) -> str:
        w = self.w
        if key in self.dead:
            return w.zero(t)
        if isinstance(t, Struct):
            parts = [self._read(f.type, f"{key}.{f.name}", slots) for f in t.fields]
            return f"{w.type_name(t)}({', '.join(parts)})"
        if isinstance(t, Array) and key not in slots:
            parts = [self._read(t.element, f"{key}[{i}]", slots) for i in range(t.length)]
            return f"{w.type_name(t)}({', '.join(parts)})"
        return self._numeric_read(t, slots[key], 0)

    def _write(self, t: Type, key: str, expr: str, slots, lines) -> None:
        if isinstance(t, Struct):
            for f in t.fields:
                self._write(f.type, f"{key}.{f.name}", f"{expr}.{self.w.field_name(t, f.name)}",
                            slots, lines)
            return
        if isinstance(t, Array) and key not in slots:
            for i in range(t.length):
                self._write(t.element, f"{key}[{i}]", f"{expr}[{i}]", slots, lines)
            return
        self._numeric_write(t, expr, slots[key], 0, lines)

    def _address(self, slot: Slot, j: int, width: int = 1) -> str:
        """Element `j` (in units of `width` words) of this lane's value of `slot`, in the
        buffer viewed as `width`-word vectors."""
        region = f"{self.quads} * {4 * slot.offset // width}u + " if slot.offset else ""
        return f"{region}{self.lane} * {slot.words // width}u + {j}u"

    def _numeric_read(self, t: Type, slot: Slot, j: int) -> str:
        """GLSL for a numeric value (or array of them) stored from word `j` of the slot."""
        w = self.w
        if isinstance(t, Array):
            step = _count(t.element)
            parts = [self._numeric_read(t.element, slot, j + i * step) for i in range(t.length)]
            return f"{w.type_name(t)}({', '.join(parts)})"
        kind = scalar_of(t).kind
        n = math.prod(value_shape(t))
        comps = [self._word_read(kind, slot, j + i * _words_per(kind)) for i in range(n)]
        g = w.type_name(t)
        if n == 1:
            return comps[0] if g in ("float", "int", "uint", "bool", "double") else \
                f"{g}({comps[0]})"
        # Matrices: the lane holds M row by row, which is the GLSL constructor's order for
        # the transposed matrix GLSL holds (and the order of a flat matrix's vector).
        return f"{g}({', '.join(comps)})"

    def _word_read(self, kind: ScalarKind, slot: Slot, j: int) -> str:
        block = self.leaf_word.get(slot.key, self.inw)
        wd = f"{block}[{self._address(slot, j)}]"
        if kind in (ScalarKind.FLOAT, ScalarKind.HALF):
            return f"uintBitsToFloat({wd})"
        if kind is ScalarKind.INT:
            return f"int({wd})"
        if kind is ScalarKind.UINT:
            return wd
        if kind is ScalarKind.BOOL:
            return f"({wd} != 0u)"
        return f"packDouble2x32(uvec2({wd}, {block}[{self._address(slot, j + 1)}]))"

    def _numeric_write(self, t: Type, expr: str, slot: Slot, j: int, lines: list[str]) -> None:
        if isinstance(t, Array):
            step = _count(t.element)
            for i in range(t.length):
                self._numeric_write(t.element, f"{expr}[{i}]", slot, j + i * step, lines)
            return
        kind = scalar_of(t).kind
        if isinstance(t, Matrix) and not is_flat_matrix(t):
            comps = [f"{expr}[{r}][{c}]" for r in range(t.rows) for c in range(t.cols)]
        else:
            n = math.prod(value_shape(t))
            comps = [expr] if n == 1 else [f"{expr}.{'xyzw'[i]}" for i in range(n)]
        words: list[str] = []
        for c in comps:
            if kind in (ScalarKind.FLOAT, ScalarKind.HALF):
                words.append(f"floatBitsToUint({c})")
            elif kind is ScalarKind.DOUBLE:
                words += [f"unpackDouble2x32({c}).x", f"unpackDouble2x32({c}).y"]
            else:
                words.append(f"uint({c})")
        width = next(k for k in (4, 2, 1) if slot.words % k == 0 and j % k == 0
                     and len(words) % k == 0)
        self.stores.add(width)
        for i in range(0, len(words), width):
            chunk = words[i:i + width]
            value = chunk[0] if width == 1 else f"uvec{width}({', '.join(chunk)})"
            where = self._address(slot, (j + i) // width, width)
            lines.append(f"    {self.outw[width]}[{where}] = {value};")
