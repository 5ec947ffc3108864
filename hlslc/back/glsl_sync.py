"""GLSL for the compute-shader statements: `shared` globals, barriers and atomics.

Stage: part of the GLSL backend (`hlslc.back.glsl` calls these for `ir.Barrier` and
`ir.Atomic` statements and for SHARED globals).  The mapping, from the GLSL 4.30
specification (section 8.11 atomic memory functions, 8.16 shader invocation control, 8.17
memory control) and D3D's intrinsic reference:

* `groupshared T x` -> `shared T x;` (no initializer; GLSL allows none either).
* `GroupMemoryBarrier` -> `memoryBarrierShared();`; `DeviceMemoryBarrier` ->
  `memoryBarrierBuffer(); memoryBarrierImage();`; `AllMemoryBarrier` -> `memoryBarrier();
  memoryBarrierShared();`; a `WithGroupSync` form adds `barrier();` after them (GLSL's
  barrier waits for the group's invocations; the memory barriers before it make the writes
  visible to them).
* `Interlocked<Op>(dest, v[, original])` -> `original = atomic<Op>(mem, v)`: `mem` is the
  groupshared l-value itself, or the 32-bit word of a RW structured buffer that holds the
  element (buffers are `uint` word arrays; int elements go through `uint(...)`/`int(...)`,
  which is exact for add, and, or, xor, exchange and compare-exchange; a signed min/max on
  a buffer word would need a signed view of the buffer and is an error here).

Invariants: every atomic is one GLSL atomic call on the memory HLSL named; nothing else is
read or written; errors name the HLSL span.
"""

from __future__ import annotations

from hlslc.ir import nodes as ir
from hlslc.ir.types import Buffer, Scalar, ScalarKind, array_base

_ATOMIC_FN = {"add": "atomicAdd", "min": "atomicMin", "max": "atomicMax", "and": "atomicAnd",
              "or": "atomicOr", "xor": "atomicXor", "exchange": "atomicExchange",
              "compare_exchange": "atomicCompSwap", "compare_store": "atomicCompSwap"}
_MEMORY = {"group": ["memoryBarrierShared();"],
           "device": ["memoryBarrierBuffer();", "memoryBarrierImage();"],
           "all": ["memoryBarrier();", "memoryBarrierShared();"]}


def shared_decl(w, g: ir.Global) -> str:
    return f"shared {w.decl(g.var.type, w.var_names[g.var], g.var.span)};"


def barrier_lines(s: ir.Barrier) -> list[str]:
    return [*_MEMORY[s.memory], *(["barrier();"] if s.sync else [])]


def atomic_line(w, s: ir.Atomic) -> str:
    """The GLSL statement of one atomic."""
    fn = _ATOMIC_FN[s.op]
    kind = s.dest.type.kind if isinstance(s.dest.type, Scalar) else None
    word = _buffer_word(w, s)
    if word is None:  # groupshared memory: GLSL's atomics take the variable itself
        mem, cast_in, cast_out = w.lvalue(s.dest), "", ""
    else:
        if isinstance(word, str) and word.startswith("!"):
            return w.error(word[1:], s.span)
        mem = word
        signed = kind is ScalarKind.INT
        if signed and s.op in ("min", "max"):
            return w.error(f"Interlocked{s.op.capitalize()} on an int element of a RW buffer "
                           "(GL keeps buffers as uint words; use a uint element)", s.span)
        cast_in, cast_out = ("uint", "int") if signed else ("", "")
    args = [mem]
    if s.compare is not None:
        args.append(_wrap(cast_in, w.expr(s.compare)))
    args.append(_wrap(cast_in, w.expr(s.value)))
    call = f"{fn}({', '.join(args)})"
    if s.original is None:
        return call + ";"
    return f"{w.lvalue(s.original)} = {_wrap(cast_out, call)};"


def _wrap(cast: str, text: str) -> str:
    return f"{cast}({text})" if cast else text


def _buffer_word(w, s: ir.Atomic):
    """The GLSL word l-value of a RW structured buffer element (`gOut_words[i * 2 + 1]`),
    None for groupshared memory, or '!why' when GLSL cannot address it."""
    res = w.res
    path = res._element_path(s.dest)  # (buffer, index, member/array steps), glsl_resources
    if path is None:
        return None
    buf, index, steps = path
    t = array_base(buf.type)
    if not isinstance(t, Buffer) or t.kind != "structured":
        return f"!atomics on '{t}' elements"
    var = buf
    while not isinstance(var, ir.Load):
        var = var.base
    _, args, layout, off = res._accessor_path(var.var, t, index, steps)
    if not isinstance(layout.type, Scalar):
        return f"!an atomic on a '{layout.type}' (an int or uint scalar is required)"
    # the accessor's word offset (const + index terms), with the arguments in place of its
    # parameters
    parts = [f"({a})" if stride == 1 else f"({a}) * {stride}"
             for (_, stride), a in zip(off.terms, args, strict=True)]
    if off.const or not parts:
        parts.append(str(off.const))
    return f"{off.array}[{' + '.join(parts)}]"
