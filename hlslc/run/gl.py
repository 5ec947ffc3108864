"""OpenGL runtime: run emitted GLSL on a real driver through moderngl (headless EGL).

Stage: runtime.  Three services:

* `get_context()` -- one cached OpenGL 4.3+ core context on EGL (Mesa llvmpipe here); when
  none can be made the error names what is missing (the moderngl package, libEGL, a driver).
* `load_function(module, name)` -- an `Evaluator` (see docs/eval_contract) that runs one HLSL
  function over N lanes: a generated compute shader reads each lane's inputs from a storage
  buffer, calls the function, and writes return value and `out`/`inout` parameters to another.
  Both buffers are plain arrays of 32-bit words with offsets this module chooses (an explicit
  layout, no std430 rules involved), so integers and float bits come back exactly.
* `render(vs, ps, vertices, indices, uniforms, size)` -- draw with a VS+PS pair into a float32
  RGBA framebuffer and return it as an (h, w, 4) array, row 0 at the top (the D3D convention).

Invariants: cbuffers are filled with `hlslc.layout.pack_cbuffer` (the d3d layout, padding
poisoned) and bound at the bindings the GLSL writer reports; the lane order of outputs is the
lane order of inputs.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any

import numpy as np

from hlslc.back.glsl import GlslShader, emit_function_wrapper, emit_glsl, is_flat_matrix
from hlslc.ir import nodes as ir
from hlslc.ir.types import Array, Matrix, ScalarKind, Struct, Type, Vector, array_base, scalar_of
from hlslc.layout import pack_cbuffer

_CONTEXT = None
LOCAL_SIZE = 64


class GLUnavailable(RuntimeError):
    """No OpenGL 4.3 context could be created."""


def get_context():
    """The shared moderngl context (headless EGL, OpenGL 4.3 core or newer)."""
    global _CONTEXT
    if _CONTEXT is not None:
        return _CONTEXT
    try:
        import moderngl
    except ImportError as exc:
        raise GLUnavailable("the 'moderngl' Python package is not installed "
                            "(pip install moderngl)") from exc
    try:
        _CONTEXT = moderngl.create_context(standalone=True, backend="egl", require=430)
    except Exception as exc:  # noqa: BLE001 -- moderngl/glcontext raise several kinds
        raise GLUnavailable(
            f"cannot create an OpenGL 4.3 context through EGL ({exc}); needs libEGL.so.1 and a "
            "Mesa or vendor GL driver (Debian: apt install libegl1 libegl-mesa0 "
            "libgl1-mesa-dri)") from exc
    return _CONTEXT


# --- lane leaves (the NPZ contract) -------------------------------------------------------------

def _leaves(t: Type, key: str):
    """(key, numeric type or array of numeric) leaves of a value, per the eval contract."""
    base = t
    while isinstance(base, Array):
        base = base.element
    if isinstance(t, Struct):
        for f in t.fields:
            yield from _leaves(f.type, f"{key}.{f.name}")
    elif isinstance(t, Array) and isinstance(base, Struct):
        for i in range(t.length):
            yield from _leaves(t.element, f"{key}[{i}]")
    else:
        yield key, t


def _shape(t: Type) -> tuple[int, ...]:
    if isinstance(t, Array):
        return (t.length,) + _shape(t.element)
    if isinstance(t, Vector):
        return (t.size,)
    if isinstance(t, Matrix):
        return (t.rows, t.cols)
    return ()


def _base_kind(t: Type) -> ScalarKind:
    return scalar_of(array_base(t)).kind


def _words_per(kind: ScalarKind) -> int:
    return 2 if kind is ScalarKind.DOUBLE else 1


def _count(t: Type) -> int:
    return int(np.prod(_shape(t), dtype=np.int64)) * _words_per(_base_kind(t))


_NP = {ScalarKind.BOOL: np.bool_, ScalarKind.INT: np.int32, ScalarKind.UINT: np.uint32,
       ScalarKind.HALF: np.float32, ScalarKind.FLOAT: np.float32, ScalarKind.DOUBLE: np.float64}


@dataclasses.dataclass
class _Slot:
    key: str
    type: Type
    offset: int  # in 32-bit words within a lane
    words: int


def _plan(params: list[tuple[str, Type]]) -> tuple[list[_Slot], int]:
    slots, off = [], 0
    for name, t in params:
        for key, lt in _leaves(t, name):
            n = _count(lt)
            slots.append(_Slot(key, lt, off, n))
            off += n
    return slots, off


class Evaluator:
    """Runs one HLSL function over N lanes on the GL driver (see the eval contract)."""

    def __init__(self, module: ir.Module, name: str, dtype: str = "float32"):
        if dtype != "float32":
            raise ValueError(f"the GL backend evaluates in float32 only (dtype='{dtype}' "
                             "needs GL doubles for every intrinsic, which GLSL lacks); "
                             "use the NumPy backend for float16/float64")
        f = module.function(name)
        if f is None:
            raise ValueError(f"no function '{name}' in the module")
        self.signature = f.sig
        self.module = module
        sig = f.sig
        ins = [(p.var.name, p.var.type) for p in sig.params if p.direction is not ir.ParamDir.OUT]
        outs = []
        if not isinstance(sig.return_type, type(None)) and sig.return_type.hlsl != "void":
            outs.append(("return", sig.return_type))
        outs += [(p.var.name, p.var.type) for p in sig.params
                 if p.direction is not ir.ParamDir.IN]
        self.in_slots, self.in_words = _plan(ins)
        self.out_slots, self.out_words = _plan(outs)
        self.shader: GlslShader = emit_function_wrapper(module, sig, self._wrapper)
        self.ctx = get_context()
        try:
            self.program = self.ctx.compute_shader(self.shader.source)
        except Exception as exc:  # noqa: BLE001 -- the driver's compile log
            raise RuntimeError(f"GL driver rejected the generated shader: {exc}\n"
                               f"{self.shader.source}") from exc

    # The compute wrapper, written with the GLSL writer's names and types.
    def _wrapper(self, w) -> str:
        sig = self.signature
        lines = [
            f"layout(local_size_x = {LOCAL_SIZE}) in;",
            "layout(std430, binding = 0) readonly buffer LaneInputs { uint in_words[]; };",
            "layout(std430, binding = 1) writeonly buffer LaneOutputs { uint out_words[]; };",
            "uniform uint lane_count;",
            "",
            "void main()",
            "{",
            "    uint lane = gl_GlobalInvocationID.x;",
            "    if (lane >= lane_count)",
            "        return;",
            f"    uint ib = lane * {max(self.in_words, 1)}u;",
            f"    uint ob = lane * {max(self.out_words, 1)}u;",
        ]
        slot_of = {s.key: s for s in self.in_slots}
        args = []
        for i, p in enumerate(sig.params):
            local = f"arg{i}"
            args.append(local)
            t = p.var.type
            if p.direction is ir.ParamDir.OUT:
                lines.append(f"    {w.decl(t, local)} = {w.zero(t)};")
            else:
                lines.append(f"    {w.decl(t, local)} = {self._read(w, t, p.var.name, slot_of)};")
        call = f"{w.func_names[sig]}({', '.join(args)})"
        if sig.return_type.hlsl != "void":
            lines.append(f"    {w.decl(sig.return_type, 'ret')} = {call};")
        else:
            lines.append(f"    {call};")
        out_of = {s.key: s for s in self.out_slots}
        if sig.return_type.hlsl != "void":
            self._write(w, sig.return_type, "return", "ret", out_of, lines)
        for i, p in enumerate(sig.params):
            if p.direction is not ir.ParamDir.IN:
                self._write(w, p.var.type, p.var.name, f"arg{i}", out_of, lines)
        lines.append("}")
        return "\n".join(lines) + "\n"

    def _read(self, w, t: Type, key: str, slots) -> str:
        if isinstance(t, Struct):
            parts = [self._read(w, f.type, f"{key}.{f.name}", slots) for f in t.fields]
            return f"{w.type_name(t)}({', '.join(parts)})"
        if isinstance(t, Array) and key not in slots:
            parts = [self._read(w, t.element, f"{key}[{i}]", slots) for i in range(t.length)]
            return f"{w.type_name(t)}({', '.join(parts)})"
        slot = slots[key]
        return _numeric_read(w, t, slot.offset)

    def _write(self, w, t: Type, key: str, expr: str, slots, lines) -> None:
        if isinstance(t, Struct):
            for f in t.fields:
                fname = w.field_names.get((t.name, f.name), f.name)
                self._write(w, f.type, f"{key}.{f.name}", f"{expr}.{fname}", slots, lines)
            return
        if isinstance(t, Array) and key not in slots:
            for i in range(t.length):
                self._write(w, t.element, f"{key}[{i}]", f"{expr}[{i}]", slots, lines)
            return
        _numeric_write(w, t, expr, slots[key].offset, lines)

    # --- running -------------------------------------------------------------------------------

    def __call__(self, inputs: Mapping[str, np.ndarray], uniforms: Mapping[str, Any] | None = None
                 ) -> dict[str, np.ndarray]:
        n = self._check(inputs)
        ctx = self.ctx
        words = np.zeros((n, max(self.in_words, 1)), dtype=np.uint32)
        for s in self.in_slots:
            kind = _base_kind(s.type)
            a = np.asarray(inputs[s.key])
            if kind is ScalarKind.BOOL:
                a = (a != 0).astype(np.uint32)
            else:
                a = a.astype(_NP[kind])
            words[:, s.offset:s.offset + s.words] = a.reshape(n, -1).view(np.uint32)
        bufs = self._bind_uniforms(uniforms or {})
        inb = ctx.buffer(words.tobytes())
        outb = ctx.buffer(reserve=n * max(self.out_words, 1) * 4)
        inb.bind_to_storage_buffer(0)
        outb.bind_to_storage_buffer(1)
        if "lane_count" in self.program:
            self.program["lane_count"] = n
        self.program.run(group_x=max(1, (n + LOCAL_SIZE - 1) // LOCAL_SIZE))
        raw = np.frombuffer(outb.read(), dtype=np.uint32).reshape(n, max(self.out_words, 1))
        for b in bufs + [inb, outb]:
            b.release()
        result = {}
        for s in self.out_slots:
            kind = _base_kind(s.type)
            chunk = np.ascontiguousarray(raw[:, s.offset:s.offset + s.words])
            if kind is ScalarKind.BOOL:
                vals = chunk != 0
            else:
                vals = chunk.view(_NP[kind])
            result[s.key] = vals.reshape((n,) + _shape(s.type))
        return result

    def _check(self, inputs: Mapping[str, np.ndarray]) -> int:
        """Validate against the shared contract (same keys and errors as the NumPy backend)."""
        from hlslc.run.contract import check_inputs, lane_count

        arrays = check_inputs(self.signature, inputs)
        return lane_count(arrays, self.signature)

    def _bind_uniforms(self, uniforms: Mapping[str, Any]) -> list:
        return bind_uniforms(self.ctx, [self.shader], uniforms)


def bind_uniforms(ctx, shaders: list[GlslShader], uniforms: Mapping[str, Any],
                  poison: int = 0xCD) -> list:
    """Pack every cbuffer the shaders use from `uniforms` and bind it; returns the buffers."""
    layouts = {}
    for sh in shaders:
        for name, lay in sh.cbuffer_layouts.items():
            layouts[name] = (lay, sh.cbuffer_bindings[name])
    owner = {m.name: name for name, (lay, _) in layouts.items() for m in lay.members}
    per: dict[str, dict] = {name: {} for name in layouts}
    for key, value in uniforms.items():
        base = key.split("[", 1)[0].split(".", 1)[0]
        if base not in owner:
            raise ValueError(f"uniform '{key}' is not a member of any cbuffer the shader uses "
                             f"(known: {', '.join(sorted(owner)) or 'none'})")
        per[owner[base]][key] = value
    bufs = []
    for name, (lay, binding) in layouts.items():
        data = pack_cbuffer(lay, per[name], poison=poison, partial=True)
        buf = ctx.buffer(data or bytes(16))
        buf.bind_to_uniform_block(binding)
        bufs.append(buf)
    return bufs


def _numeric_read(w, t: Type, off: int) -> str:
    """GLSL for a numeric value (or array of them) stored from word `off` of the lane."""
    if isinstance(t, Array):
        step = _count(t.element)
        parts = [_numeric_read(w, t.element, off + i * step) for i in range(t.length)]
        return f"{w.type_name(t)}({', '.join(parts)})"
    kind = scalar_of(t).kind
    n = int(np.prod(_shape(t), dtype=np.int64))
    comps = [_word_read(kind, off + i * _words_per(kind)) for i in range(n)]
    g = w.type_name(t)
    if n == 1:
        return comps[0] if g in ("float", "int", "uint", "bool", "double") else f"{g}({comps[0]})"
    # Matrices: the lane holds M row by row, which is the GLSL constructor's order for the
    # transposed matrix GLSL holds (and the order of a flat matrix's vector).
    return f"{g}({', '.join(comps)})"


def _word_read(kind: ScalarKind, k: int) -> str:
    wd = f"in_words[ib + {k}u]"
    if kind in (ScalarKind.FLOAT, ScalarKind.HALF):
        return f"uintBitsToFloat({wd})"
    if kind is ScalarKind.INT:
        return f"int({wd})"
    if kind is ScalarKind.UINT:
        return wd
    if kind is ScalarKind.BOOL:
        return f"({wd} != 0u)"
    return f"packDouble2x32(uvec2({wd}, in_words[ib + {k + 1}u]))"


def _numeric_write(w, t: Type, expr: str, off: int, lines: list[str]) -> None:
    if isinstance(t, Array):
        step = _count(t.element)
        for i in range(t.length):
            _numeric_write(w, t.element, f"{expr}[{i}]", off + i * step, lines)
        return
    kind = scalar_of(t).kind
    comps: list[str] = []
    if isinstance(t, Matrix) and not is_flat_matrix(t):
        comps = [f"{expr}[{r}][{c}]" for r in range(t.rows) for c in range(t.cols)]
    else:
        n = int(np.prod(_shape(t), dtype=np.int64))
        comps = [expr] if n == 1 else [f"{expr}.{'xyzw'[i]}" for i in range(n)]
    for i, c in enumerate(comps):
        k = off + i * _words_per(kind)
        if kind in (ScalarKind.FLOAT, ScalarKind.HALF):
            lines.append(f"    out_words[ob + {k}u] = floatBitsToUint({c});")
        elif kind is ScalarKind.DOUBLE:
            lines.append(f"    out_words[ob + {k}u] = unpackDouble2x32({c}).x;")
            lines.append(f"    out_words[ob + {k + 1}u] = unpackDouble2x32({c}).y;")
        else:
            lines.append(f"    out_words[ob + {k}u] = uint({c});")


def load_function(module: ir.Module, name: str, *, dtype: str = "float32") -> Evaluator:
    """An evaluator running `name` over N lanes on the GL driver (the eval contract)."""
    return Evaluator(module, name, dtype)


# --- rendering ---------------------------------------------------------------------------------

def render(vs_module: ir.Module, ps_module: ir.Module, vertices: Mapping[str, np.ndarray],
           indices: np.ndarray | None = None, uniforms: Mapping[str, Any] | None = None,
           size: tuple[int, int] = (256, 256), *, clear=(0.0, 0.0, 0.0, 0.0)) -> np.ndarray:
    """Draw triangles with a VS+PS pair; returns the float32 RGBA image, shape (h, w, 4).

    `vertices` maps each VS input -- by semantic ('POSITION') or by its GLSL input name
    ('vin_PosL') -- to an (V, n) array.  D3D depth [0, 1] is remapped to GL's clip space and
    tested with LESS, so the nearest surface wins as in D3D.
    """
    return render_draws(vs_module, ps_module, [(vertices, indices, uniforms or {})], size,
                        clear=clear)


def compile_pair(vs_module: ir.Module, ps_module: ir.Module) -> tuple[GlslShader, GlslShader]:
    """VS and PS GLSL whose varyings match by semantic (the PS takes the VS's locations)."""
    vs = emit_glsl(vs_module, remap_depth=True)
    ps = emit_glsl(ps_module, varyings=vs.varying_locations())
    return vs, ps


def render_draws(vs_module, ps_module, draws, size, *, clear=(0.0, 0.0, 0.0, 0.0)):
    """Several draws -- (vertices, indices, uniforms) each -- into one framebuffer."""
    vs, ps = compile_pair(vs_module, ps_module)
    return render_glsl(vs, ps, draws, size, clear)


def render_glsl(vs: GlslShader, ps: GlslShader, draws, size, clear=(0.0, 0.0, 0.0, 0.0)):
    import moderngl

    ctx = get_context()
    try:
        prog = ctx.program(vertex_shader=vs.source, fragment_shader=ps.source)
    except Exception as exc:  # noqa: BLE001
        raise RuntimeError(f"GL driver rejected the shaders: {exc}") from exc
    w, h = size
    color = ctx.renderbuffer((w, h), 4, dtype="f4")
    depth = ctx.depth_renderbuffer((w, h))
    fbo = ctx.framebuffer([color], depth)
    fbo.use()
    ctx.viewport = (0, 0, w, h)
    fbo.clear(*clear, depth=1.0)
    ctx.enable(moderngl.DEPTH_TEST)
    ctx.depth_func = "<"
    released = [fbo, color, depth, prog]
    for vertices, indices, uniforms in draws:
        released += bind_uniforms(ctx, [vs, ps], uniforms)
        content = []
        count = None
        for sem, loc, name, gtype in vs.inputs:
            if loc is None:
                continue
            data = vertices.get(sem, vertices.get(sem.rstrip("0"), vertices.get(name)))
            if data is None:
                raise ValueError(f"no vertex data for input {sem} ('{name}', {gtype})")
            a = np.ascontiguousarray(np.asarray(data, dtype=np.float32))
            n = 1 if a.ndim == 1 else a.shape[1]
            vb = ctx.buffer(a.tobytes())
            released.append(vb)
            if name in prog:
                content.append((vb, f"{n}f", name))
            count = a.shape[0]
        ib = None
        if indices is not None:
            ib = ctx.buffer(np.asarray(indices, dtype=np.uint32).tobytes())
            released.append(ib)
        vao = ctx.vertex_array(prog, content, index_buffer=ib, index_element_size=4)
        released.append(vao)
        vao.render(moderngl.TRIANGLES, vertices=len(indices) if indices is not None else count)
    ctx.finish()
    img = np.frombuffer(fbo.read(components=4, dtype="f4"), dtype=np.float32)
    img = img.reshape(h, w, 4)[::-1].copy()  # GL row 0 is the bottom; D3D's is the top
    for o in reversed(released):
        o.release()
    ctx.disable(moderngl.DEPTH_TEST)
    return img
