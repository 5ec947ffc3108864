"""OpenGL runtime: run emitted GLSL on a real driver through moderngl (headless EGL).

Stage: runtime.  It runs what the GLSL backend wrote and writes no GLSL of its own.  Three
services:

* `get_context()` -- one cached OpenGL 4.3+ core context on EGL (Mesa llvmpipe here); when
  none can be made the error names what is missing (the moderngl package, libEGL, a driver).
* `load_function(module, name)` -- an `Evaluator` (the eval contract, `hlslc.run.contract`)
  that runs one HLSL function over N lanes through the compute shader `back.glsl_compute`
  writes.  Each input leaf is a storage buffer of its own (or, for many leaves, one region
  of a shared one), lane-major, each output leaf one region of another, so packing is at
  most one converting copy per leaf straight into reused memory, and every output comes
  back as a view of one fresh array.  Where the driver has GL_AMD_pinned_memory (Mesa's
  llvmpipe does) the caller's input arrays and that result array *are* the buffers: the
  shader reads and writes them in place, and nothing is copied (`_Pinner`;
  HLSLC_GL_PINNED=0 turns it off).
* `render(vs, ps, vertices, indices, uniforms, size)` -- draw with a VS+PS pair into a float32
  RGBA framebuffer and return it as an (h, w, 4) array, row 0 at the top (the D3D convention).

Invariants: cbuffers are filled with `hlslc.layout.pack_cbuffer` (the d3d layout, padding
poisoned) and bound at the bindings the GLSL writer reports; the lane order of outputs is the
lane order of inputs.  Evaluation reuses GL objects: the compiled programs are cached per
(module, function) and per source text, and one pool of storage and uniform buffers per
context is grown when a call needs more and never re-created otherwise, so many evaluators
in one context (the conformance runner) allocate almost nothing per call.  A cbuffer is
packed and written only when its values differ, bit for bit, from what its pool buffer holds
(`bind_uniforms`).  Results never alias the pool: each call reads its outputs into a fresh
array.
"""

from __future__ import annotations

import os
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
    two) only when a call needs more bytes than the buffer has.  `held` records, per role,
    what a writer last put in the buffer (a token the writer chooses), so a writer that would
    write the same bytes again can skip the write; growing a buffer forgets its token."""

    def __init__(self, ctx) -> None:
        self.ctx = ctx
        self.buffers: dict[Any, Any] = {}
        self.held: dict[Any, Any] = {}

    def get(self, role, nbytes: int):
        buf = self.buffers.get(role)
        if buf is None or buf.size < nbytes:
            if buf is not None:
                buf.release()
            size = 1 << max(4, (max(nbytes, 16) - 1).bit_length())
            buf = self.ctx.buffer(reserve=size)
            self.buffers[role] = buf
            self.held.pop(role, None)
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
    from hlslc.passes.thread_groups import check_lanes

    check_lanes(module, "GL per-lane evaluation", sig)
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


# --- zero-copy lane buffers ---------------------------------------------------------------------

_GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD = 0x9160
_GL_SHADER_STORAGE_BUFFER = 0x90D2
_GL_STREAM_COPY = 0x88E2
_PINNERS: dict[int, Any] = {}


class _Pinner:
    """GL buffers whose storage is NumPy memory (GL_AMD_pinned_memory, which Mesa's llvmpipe
    has): the driver reads a caller's input array, and writes the result array, in place,
    so a call copies neither way.  moderngl does not expose the extension, so the few entry
    points are called through ctypes (from EGL's `eglGetProcAddress`, in the context moderngl
    made current).  A pin the driver refuses (a GL error) turns pinning off for the context;
    the copy path then runs, as it does on drivers without the extension or with
    HLSLC_GL_PINNED=0 in the environment."""

    def __init__(self, ctx) -> None:
        import ctypes

        egl = ctypes.CDLL("libEGL.so.1")
        egl.eglGetProcAddress.restype = ctypes.c_void_p
        egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
        uint, enum, size = ctypes.c_uint, ctypes.c_uint, ctypes.c_ssize_t

        def entry(name: str, restype, *argtypes):
            address = egl.eglGetProcAddress(name.encode())
            if not address:
                raise OSError(f"{name} not found")
            return ctypes.CFUNCTYPE(restype, *argtypes)(address)

        self._c = ctypes
        self._gen = entry("glGenBuffers", None, ctypes.c_int, ctypes.POINTER(uint))
        self._delete = entry("glDeleteBuffers", None, ctypes.c_int, ctypes.POINTER(uint))
        self._bind_buffer = entry("glBindBuffer", None, enum, uint)
        self._data = entry("glBufferData", None, enum, size, ctypes.c_void_p, enum)
        self._range = entry("glBindBufferRange", None, enum, uint, uint, size, size)
        self._error = entry("glGetError", enum)
        self.ctx = ctx
        self.enabled = True

    def pin(self, a: np.ndarray) -> int | None:
        """A buffer over `a`'s memory (which must outlive it), or None if the driver refuses."""
        if not self.enabled:
            return None
        while self._error():  # errors of earlier calls are not ours
            pass
        ids = (self._c.c_uint * 1)()
        self._gen(1, ids)
        self._bind_buffer(_GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD, ids[0])
        self._data(_GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD, a.nbytes, a.ctypes.data,
                   _GL_STREAM_COPY)
        self._bind_buffer(_GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD, 0)
        if self._error():
            self._delete(1, ids)
            self.enabled = False
            return None
        return int(ids[0])

    def bind(self, binding: int, buf: int, nbytes: int) -> None:
        self._range(_GL_SHADER_STORAGE_BUFFER, binding, buf, 0, nbytes)

    def release(self, bufs: list[int]) -> None:
        self._delete(len(bufs), (self._c.c_uint * len(bufs))(*bufs))
        bufs.clear()


def pinner(ctx) -> _Pinner | None:
    """The context's pinned-memory helper, or None where pinning is unavailable or off."""
    hit = _PINNERS.get(id(ctx))
    if hit is not None and hit[0] is ctx:
        p = hit[1]
        return p if p is not None and p.enabled else None
    p = None
    if os.environ.get("HLSLC_GL_PINNED", "1") != "0" and \
            "GL_AMD_pinned_memory" in ctx.extensions:
        try:
            p = _Pinner(ctx)
        except OSError:
            p = None
    _PINNERS[id(ctx)] = (ctx, p)
    return p


def _pinnable(a: np.ndarray) -> bool:
    """Whether the driver may use `a`'s memory as a storage buffer: contiguous words,
    16-byte aligned (what any vector load of it can assume), and not empty."""
    return a.flags.c_contiguous and a.nbytes > 0 and a.ctypes.data % 16 == 0


# --- evaluation ----------------------------------------------------------------------------------

_NP = {ScalarKind.BOOL: np.uint32, ScalarKind.INT: np.int32, ScalarKind.UINT: np.uint32,
       ScalarKind.HALF: np.float32, ScalarKind.FLOAT: np.float32, ScalarKind.DOUBLE: np.float64}


class Evaluator:
    """Runs one HLSL function over N lanes on the GL driver (see the eval contract).

    A call is a few steps, each a method: `bind_uniforms` (cbuffers, from the pool, repacked
    only when the values changed), `_bind_resources` (textures, samplers and buffers the
    function reads), `_upload` (each input leaf pinned in place, or one copy into a pool
    buffer), `_bind_outputs` (a fresh result array, pinned as the output buffer when it can
    be), `_dispatch`, `_read` (when not pinned, one read of the output buffer into that
    array) and `_results` (the output leaves, views of it).  `poison` is the byte that fills
    cbuffer padding (0xCD, or a conformance case's `poison`); `pinned=False` keeps to the copy
    path even where the driver could use the caller's memory (`_Pinner`)."""

    def __init__(self, module: ir.Module, name: str, dtype: str = "float32", *,
                 poison: int = 0xCD, pinned: bool = True):
        if dtype != "float32":
            raise ValueError(f"the GL backend evaluates in float32 only (dtype='{dtype}' "
                             "needs GL doubles for every intrinsic, which GLSL lacks); "
                             "use the NumPy backend for float16/float64")
        f = module.function(name)
        if f is None:
            raise ValueError(f"no function '{name}' in the module")
        if not 0 <= int(poison) <= 255:
            raise ValueError(f"poison must be a byte (0..255), not {poison}")
        self.poison = int(poison)
        self.pinned = pinned  # False: always the copy path (as on a driver without pinning)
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

    def __call__(self, inputs: Mapping[str, np.ndarray], uniforms: Mapping[str, Any] | None = None,
                 *, resources: Mapping[str, Any] | None = None, quads: bool = False
                 ) -> dict[str, np.ndarray]:
        if quads:
            raise ValueError("the GL backend runs lanes in a compute shader, which has no 2x2 "
                             "pixel quads: derivatives and Sample's implicit LOD need "
                             "--backend numpy with --quads")
        arrays = contract.check_inputs(self.signature, inputs)
        n = contract.lane_count(arrays, self.signature)
        bind_uniforms(self.ctx, [self.shader], uniforms or {}, self.poison, pool=self.pool)
        self._bind_resources(resources)
        pins: list[int] = []  # pinned buffers of this call, deleted before it returns
        try:
            self._upload(arrays, n, pins)
            raw = self._bind_outputs(n, pins)
            self._dispatch(n)
            self._read(raw)
        finally:
            if pins:
                self.ctx.finish()  # the driver is done with the caller's memory and ours
                self._pinner.release(pins)
        return self._results(n, raw)

    def _bind_resources(self, resources: Mapping[str, Any] | None = None) -> None:
        """Bind the textures and samplers the function reads (the GLSL writer's
        `resources` records) at the units the writer chose: GL objects made by
        hlslc.texture.gl from the same hlslc.texture Texture / SamplerDesc the NumPy backend
        takes, kept per Texture object across calls."""
        records = getattr(self.shader, "resources", None) or []
        if not records:
            return
        from hlslc.run.np_texture import bind_resources
        from hlslc.texture.gl import bind_records

        bound = bind_resources(self.module, resources)  # checked as the NumPy backend does
        self._gl_resources = bind_records(records, bound, getattr(self, "_gl_resources", None))

    @property
    def _pinner(self) -> _Pinner | None:
        return pinner(self.ctx) if self.pinned else None

    def _upload(self, arrays: Mapping[str, np.ndarray], n: int, pins: list[int]) -> None:
        """Each input leaf to the driver: pinned in place when it can be (its own block, the
        GL dtype, contiguous, 16-byte aligned), else one converting copy into a pool buffer."""
        lp = self.lanes
        if not lp.leaf_blocks:
            inb = self.pool.get("lane inputs", lp.padded(n) * lp.in_words * 4)
            for s in lp.in_slots:
                start, count = lp.region(n, s)
                if count:
                    inb.write(self._words(s.key, arrays[s.key], s.kind, count),
                              offset=start * 4)
            inb.bind_to_storage_buffer(lp.bindings[0])
            return
        pin = self._pinner
        for s in lp.in_slots:
            _, count = lp.region(n, s)
            a = arrays[s.key]
            if pin is not None and count and s.kind is not ScalarKind.BOOL \
                    and a.dtype == _NP[s.kind] and _pinnable(a):
                buf = pin.pin(a)
                if buf is not None:
                    pins.append(buf)
                    pin.bind(s.binding, buf, a.nbytes)
                    continue
            role = ("lane input", s.binding)
            inb = self.pool.get(role, count * 4)
            if count:
                inb.write(self._words(s.key, a, s.kind, count))
            inb.bind_to_storage_buffer(s.binding)

    def _bind_outputs(self, n: int, pins: list[int]) -> np.ndarray:
        """The fresh array the outputs end up in, its storage bound for the shader to write
        in place when it can be pinned, else the pool's output buffer (read back later)."""
        lp = self.lanes
        raw = np.empty(lp.padded(n) * lp.out_words, dtype=np.uint32)
        pin = self._pinner
        if pin is not None and n and _pinnable(raw):
            buf = pin.pin(raw)
            if buf is not None:
                pins.append(buf)
                pin.bind(lp.bindings[1], buf, raw.nbytes)
                self._raw_pinned = True
                return raw
        self._raw_pinned = False
        outb = self.pool.get("lane outputs", raw.nbytes)
        outb.bind_to_storage_buffer(lp.bindings[1])
        return raw

    def _dispatch(self, n: int) -> None:
        lp = self.lanes
        groups = (n + lp.local_size - 1) // lp.local_size
        gy = (groups + MAX_GROUPS_X - 1) // MAX_GROUPS_X
        if self._lane_count is not None:
            self._lane_count.value = n
        # No glFinish here: reading the outputs (or, pinned, the glFinish before the pinned
        # buffers go) waits for the dispatch, and nothing else needs to.
        self.program.run(group_x=min(groups, MAX_GROUPS_X) or 1, group_y=max(gy, 1))

    def _read(self, raw: np.ndarray) -> None:
        if not self._raw_pinned and raw.size:
            self.pool.buffers["lane outputs"].read_into(raw, size=raw.nbytes)

    def _results(self, n: int, raw: np.ndarray) -> dict[str, np.ndarray]:
        lp = self.lanes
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

    def _words(self, key: str, a: np.ndarray, kind: ScalarKind, count: int) -> np.ndarray:
        """One leaf's lane values as the `count` words of its region: the caller's array
        itself when it already has the GL dtype and is contiguous, else one converting copy
        into reused staging memory.  A `double` leaf takes two words per component; float32
        (or integer) values given for it are widened exactly to float64, as D3D's
        float-to-double conversion does."""
        want = np.dtype(_NP[kind])
        if kind is not ScalarKind.BOOL and a.dtype == want and a.flags.c_contiguous:
            return a.reshape(-1)
        if kind is ScalarKind.DOUBLE and a.dtype.kind == "f" and a.dtype.itemsize > 8:
            raise ValueError(f"input '{key}' has dtype {a.dtype}, wider than the double it "
                             "feeds; convert it to float64 first")
        if self._host.size < count:
            self._host = np.empty(count, dtype=np.uint32)
        out = self._host[:count].view(want)  # count words: count // 2 doubles
        np.copyto(out, a.reshape(-1) != 0 if kind is ScalarKind.BOOL else a.reshape(-1),
                  casting="unsafe")
        return out


def bind_uniforms(ctx, shaders: list[GlslShader], uniforms: Mapping[str, Any],
                  poison: int = 0xCD, *, pool: BufferPool | None = None) -> list:
    """Pack every cbuffer the shaders use from `uniforms` and bind it.  Returns the new
    buffers for the caller to release, or, with a `pool`, writes into the pool's buffers
    (one per binding) and returns [].  With a pool, a cbuffer whose layout, poison and values
    (compared bit for bit) are what its pool buffer already holds is neither packed nor
    written again -- an evaluator called in a loop with the same uniforms pays for one
    comparison, not for packing."""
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
        if pool is None:
            data = pack_cbuffer(lay, per[name], poison=poison, partial=True) or bytes(16)
            buf = ctx.buffer(data)
            bufs.append(buf)
            buf.bind_to_uniform_block(binding)
            continue
        role = ("cbuffer", binding)
        fp = contract.uniform_fingerprint(per[name])
        held = pool.held.get(role)
        if fp is not None and held is not None and held[0] is lay and held[1] == poison \
                and held[2] == fp and role in pool.buffers:
            pool.buffers[role].bind_to_uniform_block(binding, size=held[3])
            continue
        data = pack_cbuffer(lay, per[name], poison=poison, partial=True) or bytes(16)
        buf = pool.get(role, len(data))
        buf.write(data)
        buf.bind_to_uniform_block(binding, size=len(data))
        if fp is None:
            pool.held.pop(role, None)
        else:
            pool.held[role] = (lay, poison, fp, len(data))
    return bufs


def load_function(module: ir.Module, name: str, *, dtype: str = "float32",
                  stable: bool = False, fast=(), poison: int = 0xCD) -> Evaluator:
    """An evaluator running `name` over N lanes on the GL driver (the eval contract);
    `stable` applies the `--stable` rewrites first (`hlslc.passes.stable`), `fast` (names,
    or "pow,rsqrt") the `--fast` rewrites after them (`hlslc.passes.fast`); `poison` fills
    the cbuffers' padding bytes."""
    from hlslc.passes.pipeline import user_rewrites

    module = user_rewrites(module, stable=stable, fast=fast)
    return Evaluator(module, name, dtype, poison=poison)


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
    programs = {(id(vs), id(ps)): prog}
    shared = (vs, ps)
    for draw in draws:
        # A draw may name its own shader pair (hlslc.scene: one program per material) and a
        # scissor rectangle (x, y, w, h), GL window coordinates (hlslc.scene: screen tiles).
        vertices, indices, uniforms = draw[:3]
        vs, ps = draw[3] if len(draw) > 3 else shared
        ctx.scissor = draw[4] if len(draw) > 4 else None
        prog = programs.get((id(vs), id(ps)))
        if prog is None:
            prog = ctx.program(vertex_shader=vs.source, fragment_shader=ps.source)
            programs[(id(vs), id(ps))] = prog
            released.append(prog)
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
    ctx.scissor = None
    ctx.finish()
    img = np.frombuffer(fbo.read(components=4, dtype="f4"), dtype=np.float32)
    img = img.reshape(h, w, 4)[::-1].copy()  # GL row 0 is the bottom; D3D's is the top
    for o in reversed(released):
        o.release()
    ctx.disable(moderngl.DEPTH_TEST)
    return img
