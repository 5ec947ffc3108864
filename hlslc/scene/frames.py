"""Frame resources with dirty flags, as the seed notes (Luna chapter 7/8) describe them.

Stage: scene runtime.  The CPU prepares frame k + 1 while the GPU still draws frame k, so
constants live in N frame resources (default 3), used round robin.  Each holds its own copy
of the per-pass cbuffer (cbPass) and of every object's (cbPerObject) and material's
(cbMaterial) bytes, packed by `hlslc.layout.pack_cbuffer`.  When an object's or material's
values change, it is marked `NumFramesDirty = N` and copied into each frame resource as that
resource comes round (decrementing the count), so after N frames every copy holds the new
values; nothing unchanged is uploaded.  Per-pass constants change every frame (time) and are
always uploaded.  Before the CPU writes a resource, it waits on the fence issued after the
last frame that drew with it (`glFenceSync` / `glClientWaitSync`, through EGL's
`eglGetProcAddress`: moderngl 5 has no fence object).

Invariants: `uploads[f]` is the number of bytes written for frame f (per-pass + dirty
entries); a resource is never written while its fence is unsignalled; the bytes of a
resource equal `pack_cbuffer` of the values current when it was last written.
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass, field

from hlslc.layout import BufferLayout, pack_cbuffer

GL_SYNC_GPU_COMMANDS_COMPLETE = 0x9117
GL_SYNC_FLUSH_COMMANDS_BIT = 0x1
GL_TIMEOUT_EXPIRED, GL_WAIT_FAILED = 0x911B, 0x911D


def _only(layout: BufferLayout, values: dict) -> dict:
    names = {m.name for m in layout.members}
    return {k: v for k, v in values.items() if k in names}


@dataclass
class _Entry:
    """One object's or material's constants: the latest bytes and its dirty count."""

    data: bytes
    dirty: int


@dataclass
class FrameResources:
    """N copies of the scene's constants; `upload(k, slot, data)` writes one copy."""

    layouts: dict[str, BufferLayout]  # cbPass / cbPerObject / cbMaterial, those present
    count: int = 3
    upload: object = None  # callable(resource index, slot key, bytes) or None
    uploads: list[int] = field(default_factory=list)
    written: list[list[tuple]] = field(default_factory=list)  # slot keys written per frame
    objects: dict = field(default_factory=dict)
    materials: dict = field(default_factory=dict)
    waits: int = 0

    def _pack(self, cb: str, values: dict) -> bytes:
        lay = self.layouts.get(cb)
        return b"" if lay is None else pack_cbuffer(lay, _only(lay, values), partial=True)

    def _track(self, table: dict, key, data: bytes) -> None:
        e = table.get(key)
        if e is None or e.data != data:  # new or changed: every resource needs it
            table[key] = _Entry(data, self.count)

    def begin(self, frame: int, scene, size: tuple[int, int], t: float, dt: float) -> int:
        """Bring resource frame % N up to date for `scene` (at time t); returns its index."""
        k = frame % self.count
        self.wait(k)
        for i, obj in enumerate(scene.objects):
            self._track(self.objects, i, self._pack("cbPerObject", obj.cb()))
        for name, mat in scene.materials.items():
            self._track(self.materials, name, self._pack("cbMaterial", mat.cb()))
        sent, keys = 0, []
        data = self._pack("cbPass", scene.cb_pass(*size, t, dt))
        sent += self._send(k, ("pass",), data, keys)
        for kind, table in (("object", self.objects), ("material", self.materials)):
            for key, e in table.items():
                if e.dirty > 0:
                    sent += self._send(k, (kind, key), e.data, keys)
                    e.dirty -= 1
        self.uploads.append(sent)
        self.written.append(keys)
        return k

    def _send(self, k: int, slot: tuple, data: bytes, keys: list) -> int:
        if self.upload is not None and data:
            self.upload(k, slot, data)
        keys.append(slot)
        return len(data)

    def wait(self, k: int) -> None:
        """Overridden by the GL resources: block until resource k is no longer in flight."""


class GLFrameResources(FrameResources):
    """Frame resources backed by GL uniform buffers, one per (resource, slot)."""

    def __init__(self, ctx, vs, ps, count: int = 3) -> None:
        layouts, self.bindings = {}, {}
        for sh in (vs, ps):
            for name, lay in sh.cbuffer_layouts.items():
                layouts.setdefault(name, lay)
                self.bindings.setdefault(name, sh.cbuffer_bindings[name])
        super().__init__(layouts, count, self._write)
        self.ctx = ctx
        self.buffers: dict[tuple, object] = {}
        self.fences: list = [None] * count
        self._gl = _sync_functions()

    def _write(self, k: int, slot: tuple, data: bytes) -> None:
        buf = self.buffers.get((k, slot))
        if buf is None or buf.size != len(data):
            buf = self.ctx.buffer(reserve=len(data))
            self.buffers[(k, slot)] = buf
        buf.write(data)

    def binder(self, k: int, obj_index: int, material: str):
        """What `render_glsl` calls per draw: bind resource k's buffers for this object."""
        def bind(_vs, _ps):
            for cb, slot in (("cbPass", ("pass",)), ("cbPerObject", ("object", obj_index)),
                             ("cbMaterial", ("material", material))):
                if cb in self.bindings:
                    self.buffers[(k, slot)].bind_to_uniform_block(self.bindings[cb])
        return bind

    def fence(self, k: int) -> None:
        """Issue resource k's fence after the draws that read it."""
        fence_sync, _wait, delete = self._gl
        if self.fences[k] is not None:
            delete(self.fences[k])
        self.fences[k] = fence_sync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0)

    def wait(self, k: int) -> None:
        sync = self.fences[k]
        if sync is None:
            return
        _fence, client_wait, delete = self._gl
        self.waits += 1
        status = client_wait(sync, GL_SYNC_FLUSH_COMMANDS_BIT, 10_000_000_000)
        if status in (GL_TIMEOUT_EXPIRED, GL_WAIT_FAILED):
            raise RuntimeError(f"GL fence of frame resource {k} did not signal "
                               f"(status 0x{status:x})")
        delete(sync)
        self.fences[k] = None

    def release(self) -> None:
        for k in range(self.count):
            if self.fences[k] is not None:
                self._gl[2](self.fences[k])
                self.fences[k] = None
        for b in self.buffers.values():
            b.release()
        self.buffers.clear()


_SYNC: list = []


def _sync_functions():
    """glFenceSync, glClientWaitSync, glDeleteSync of the current EGL context."""
    if not _SYNC:
        egl = ctypes.CDLL("libEGL.so.1")
        egl.eglGetProcAddress.restype = ctypes.c_void_p
        egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]

        def fn(name: bytes, restype, *argtypes):
            ptr = egl.eglGetProcAddress(name)
            if not ptr:
                raise RuntimeError(f"the GL driver has no {name.decode()}")
            return ctypes.CFUNCTYPE(restype, *argtypes)(ptr)

        _SYNC.extend([
            fn(b"glFenceSync", ctypes.c_void_p, ctypes.c_uint, ctypes.c_uint),
            fn(b"glClientWaitSync", ctypes.c_uint, ctypes.c_void_p, ctypes.c_uint,
               ctypes.c_uint64),
            fn(b"glDeleteSync", None, ctypes.c_void_p),
        ])
    return _SYNC
