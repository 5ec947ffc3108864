"""OpenGL runtime: run emitted GLSL on a real driver through moderngl (headless EGL).

Stage: runtime.  It runs what the GLSL backend wrote and writes no GLSL of its own.  Three
services:

* `get_context()` -- one cached OpenGL 4.3+ core context on EGL (Mesa llvmpipe here); when
  none can be made the error names what is missing (the moderngl package, libEGL, a driver).
* `load_function(module, name)` -- an `Evaluator` (the eval contract, `hlslc.run.contract`)
  that runs one HLSL function over N lanes through the compute shader `back.glsl_compute`
  writes.  Each input leaf is one region of a storage buffer (lane-major inside it), each
  output leaf one region of another, so packing is one converting copy per leaf straight
  into reused memory, and every output comes back as a view of one array read from GL.
* `render(vs, ps, vertices, indices, uniforms, size)` -- draw with a VS+PS pair into a float32
  RGBA framebuffer and return it as an (h, w, 4) array, row 0 at the top (the D3D convention).

Invariants: cbuffers are filled with `hlslc.layout.pack_cbuffer` (the d3d layout, padding
poisoned) and bound at the bindings the GLSL writer reports; the lane order of outputs is the
lane order of inputs.  Evaluation reuses GL objects: the compiled programs are cached per
(module, function) and per source text, and one pool of storage and uniform buffers per
context is grown when a call needs more and never re-created otherwise, so many evaluators
in one context (the conformance runner) allocate almost nothing per call.  Results never
alias the pool: each call reads its outputs into a fresh array.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Mapping
from typing import Any

import numpy as np

from hlslc.back.glsl import GlslShader, emit_glsl
from hlslc.back.glsl_compute import LaneProgram, emit_lane_program
from hlslc.ir import nodes as ir
from hlslc.ir.types import ScalarKind
from hlslc.layout import pack_cbuffer
from hlslc.passes.discard import may_discard
from hlslc.run import contract

_CONTEXT = None
MAX_GROUPS_X = 65535  # the minimum GL_MAX_COMPUTE_WORK_GROUP_COUNT[0] GL 4.3 guarantees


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


# --- reused GL objects ---------------------------------------------------------------------------

class BufferPool:
    """Buffers of one context reused across calls, keyed by role; grown (to the next power of
    two) only when a call needs more bytes than the buffer has."""

    def __init__(self, ctx) -> None:
        self.ctx = ctx
        self.buffers: dict[Any, Any] = {}

    def get(self, role, nbytes: int):
        buf = self.buffers.get(role)
        if buf is None or buf.size < nbytes:
            if buf is not None:
                buf.release()
            size = 1 << max(4, (max(nbytes, 16) - 1).bit_length())
            buf = self.ctx.buffer(reserve=size)
            self.buffers[role] = buf
        return buf


_POOLS: dict[int, BufferPool] = {}
_PROGRAMS: OrderedDict[tuple[int, int], tuple[ir.Module, LaneProgram]] = OrderedDict()
_COMPILED: OrderedDict[tuple[int, str], Any] = OrderedDict()
_CACHE_SIZE = 64


def buffer_pool(ctx) -> BufferPool:
    pool = _POOLS.get(id(ctx))
    if pool is None or pool.ctx is not ctx:
        pool = _POOLS[id(ctx)] = BufferPool(ctx)
    return pool


def _lane_program(module: ir.Module, sig: ir.Signature) -> LaneProgram:
    """The backend's compute wrapper for (module, function), cached (the module is kept
    alive with its entry, so its id stays unique)."""
    key = (id(module), id(sig))
    hit = _PROGRAMS.get(key)
    if hit is not None and hit[0] is module:
        _PROGRAMS.move_to_end(key)
        return hit[1]
    discards = may_discard(module, sig)
    if discards:
        contract.check_discard_key(sig)
    program = emit_lane_program(module, sig, contract.input_leaves(sig),
                                contract.output_leaves(sig),
                                contract.DISCARDED if discards else None)
    _PROGRAMS[key] = (module, program)
    while len(_PROGRAMS) > _CACHE_SIZE:
        _PROGRAMS.popitem(last=False)
    return program


def _compiled(ctx, source: str):
    key = (id(ctx), source)
    prog = _COMPILED.get(key)
    if prog is None:
        try:
            prog = ctx.compute_shader(source)
        except Exception as exc:  # noqa: BLE001 -- the driver's compile log
            raise RuntimeError(f"GL driver rejected the generated shader: {exc}\n"
                               f"{source}") from exc
        _COMPILED[key] = prog
        while len(_COMPILED) > _CACHE_SIZE:
            _COMPILED.popitem(last=False)[1].release()
    else:
        _COMPILED.move_to_end(key)
    return prog


# --- evaluation ----------------------------------------------------------------------------------

_NP = {ScalarKind.BOOL: np.uint32, ScalarKind.INT: np.int32, ScalarKind.UINT: np.uint32,
       ScalarKind.HALF: np.float32, ScalarKind.FLOAT: np.float32, ScalarKind.DOUBLE: np.float64}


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
        self.lanes: LaneProgram = _lane_program(module, f.sig)
        self.shader: GlslShader = self.lanes.shader
        self.discards = self.lanes.discards
        self.ctx = get_context()
        self.program = _compiled(self.ctx, self.shader.source)
        # The driver drops the uniform when nothing observable is left (a void function
        # without outputs).
        name = self.lanes.lane_count
        self._lane_count = self.program[name] if name in self.program else None
        self.pool = buffer_pool(self.ctx)
        self._host = np.empty(0, dtype=np.uint32)  # staging for leaves that need converting

    def __call__(self, inputs: Mapping[str, np.ndarray], uniforms: Mapping[str, Any] | None = None
                 ) -> dict[str, np.ndarray]:
        arrays = contract.check_inputs(self.signature, inputs)
        n = contract.lane_count(arrays, self.signature)
        lp = self.lanes
        bind_uniforms(self.ctx, [self.shader], uniforms or {}, pool=self.pool)
        padded = lp.padded(n)
        inb = self.pool.get("lane inputs", padded * lp.in_words * 4)
        outb = self.pool.get("lane outputs", padded * lp.out_words * 4)
        for s in lp.in_slots:
            start, count = lp.region(n, s)
            inb.write(self._words(arrays[s.key], s.kind, count), offset=start * 4)
        inb.bind_to_storage_buffer(lp.bindings[0])
        outb.bind_to_storage_buffer(lp.bindings[1])
        groups = (n + lp.local_size - 1) // lp.local_size
        gy = (groups + MAX_GROUPS_X - 1) // MAX_GROUPS_X
        if self._lane_count is not None:
            self._lane_count.value = n
        self.program.run(group_x=min(groups, MAX_GROUPS_X) or 1, group_y=max(gy, 1))
        raw = np.empty(padded * lp.out_words, dtype=np.uint32)
        if n:
            outb.read_into(raw, size=raw.nbytes)
        result = {}
        for s in lp.out_slots:
            start, count = lp.region(n, s)
            region = raw[start:start + count]
            if s.kind is ScalarKind.BOOL:
                vals = region != 0
            else:
                vals = region.view(_NP[s.kind])
            result[s.key] = vals.reshape((n,) + contract.leaf_shape(s.type))
        return result

    def _words(self, a: np.ndarray, kind: ScalarKind, count: int) -> np.ndarray:
        """One leaf's lane values as the words of its region: the caller's array itself when
        it already has the GL dtype and is contiguous, else one converting copy into reused
        staging memory."""
        want = np.dtype(_NP[kind])
        if kind is not ScalarKind.BOOL and a.dtype == want and a.flags.c_contiguous:
            return a.reshape(-1)
        nwords = count * (2 if kind is ScalarKind.DOUBLE else 1)
        if self._host.size < nwords:
            self._host = np.empty(nwords, dtype=np.uint32)
        out = self._host[:nwords].view(want)
        np.copyto(out, a.reshape(-1) != 0 if kind is ScalarKind.BOOL else a.reshape(-1),
                  casting="unsafe")
        return out


def bind_uniforms(ctx, shaders: list[GlslShader], uniforms: Mapping[str, Any],
                  poison: int = 0xCD, *, pool: BufferPool | None = None) -> list:
    """Pack every cbuffer the shaders use from `uniforms` and bind it.  Returns the new
    buffers for the caller to release, or, with a `pool`, writes into the pool's buffers
    (one per binding) and returns []."""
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
        data = pack_cbuffer(lay, per[name], poison=poison, partial=True) or bytes(16)
        if pool is None:
            buf = ctx.buffer(data)
            bufs.append(buf)
            buf.bind_to_uniform_block(binding)
        else:
            buf = pool.get(("cbuffer", binding), len(data))
            buf.write(data)
            buf.bind_to_uniform_block(binding, size=len(data))
    return bufs


def load_function(module: ir.Module, name: str, *, dtype: str = "float32",
                  stable: bool = False, fast=()) -> Evaluator:
    """An evaluator running `name` over N lanes on the GL driver (the eval contract);
    `stable` applies the `--stable` rewrites first (`hlslc.passes.stable`), `fast` (names,
    or "pow,rsqrt") the `--fast` rewrites after them (`hlslc.passes.fast`)."""
    from hlslc.passes.pipeline import user_rewrites

    module = user_rewrites(module, stable=stable, fast=fast)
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
        if callable(uniforms):  # the caller binds buffers it keeps (hlslc.scene.frames)
            uniforms(vs, ps)
        else:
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
