"""Structured, typed and raw buffers for the NumPy runtime (`rt.buf_load`, `rt.buf_store`,
`rt.LoadBytes`, `rt.BufferLength`).

Stage: runtime (NumPy execution).  `BufferMethods` is mixed into `hlslc.run.np_rt.Runtime`
beside hlslc.run.np_texture's TextureMethods.  A bound buffer (`BoundBuffer`) keeps its
elements as leaves with the element axis first -- `{field: leaves}` for structs -- from a NumPy
record array (StructuredBuffer<struct>), a `(count, *shape)` array (Buffer<T>, a
StructuredBuffer of a non-struct) or any array's bytes (ByteAddressBuffer: 32-bit
little-endian words, addressed in bytes).

Reads out of range return 0 and stores out of range are dropped (D3D11.3 22.4.9-12).  RW
buffers are the evaluator's own copy, written in place by `buf_store` under the lane mask and
handed back by the evaluator (`written_buffers`); when several lanes store to one element in
one store, the highest lane's value is kept -- D3D leaves that race undefined, this is the
NumPy backend's rule (docs/textures.md) -- and stores land in program order, statement by
statement over the lanes in lockstep (chunks of lanes one after another).  The NumPy writer
treats a RW buffer that some function writes as per-lane state (never memoized, no call run
once for all lanes: back/numpy_uniform.written_statics).

Invariants: nothing here loops over lanes; the caller's arrays are never written.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# RW buffers are written in place (buf_store) and handed back; RW textures (images) are not
# modelled yet, so binding one is this clear error.
_NO_RW = ("RW textures are not supported by hlslc eval yet, on NumPy or GL (docs/textures.md)")
_NO_RW_STORE = "stores into RW textures, swizzled RW buffer elements or inside batched loops " \
    "are not supported by hlslc eval yet"



def declared_buffers(module) -> set[str]:
    """The names of the module's buffer resources."""
    from hlslc.ir.types import Array, Buffer

    out = set()
    for res in getattr(module, "resources", ()):
        t = res.var.type
        if isinstance(t.element if isinstance(t, Array) else t, Buffer):
            out.add(res.var.name)
    return out


@dataclass(frozen=True)
class BoundBuffer:
    """A StructuredBuffer<T> / Buffer<T>: the elements as leaves with the element axis first
    ({field: leaf} for structs, nested), `count` elements."""

    name: str
    element: object  # the IR element type (uint for a ByteAddressBuffer's words)
    leaves: object  # np.ndarray (count, *shape), or dict field -> leaves
    count: int  # elements (32-bit words of a ByteAddressBuffer)
    raw: bool = False  # a ByteAddressBuffer: indexed by byte address, BufferLength in bytes
    writable: bool = False  # RW: `leaves` are the evaluator's own copy, written in place

    def contents(self):
        """What the function left in a RW buffer, for the caller: the words of a raw buffer,
        a (count, *shape) array, or a record array for struct elements."""
        from hlslc.ir.types import Struct

        def build(leaf, et):
            if not isinstance(et, Struct):
                return np.asarray(leaf).copy()
            parts = {f.name: build(leaf[f.name], f.type) for f in et.fields}
            out = np.zeros(self.count, [(k, v.dtype, v.shape[1:]) for k, v in parts.items()])
            for k, v in parts.items():
                out[k] = v
            return out
        return build(self.leaves, self.element)


def bind_buffer(name: str, t, data) -> BoundBuffer:
    """`data` for buffer variable `name` of IR type `t` (hlslc.ir.types.Buffer): a NumPy record
    array whose fields are the struct's members (nested records for nested structs; matrices
    as (rows, cols) fields in HLSL order), or a plain array (count, *shape) for a non-struct
    element."""
    from hlslc.ir.types import Struct

    if t.kind == "byteaddress":
        return _raw_buffer(name, data, t.writable)
    a = np.asarray(data)
    if t.writable:  # the function writes into its own copy, handed back by the evaluator
        a = a.copy()
    if a.ndim == 0:
        raise ValueError(f"buffer '{name}' needs an array of elements")

    def leaves(arr, et, where):
        from hlslc.run import contract

        if isinstance(et, Struct):
            names = arr.dtype.names or ()
            out = {}
            for f in et.fields:
                if f.name not in names:
                    raise ValueError(f"buffer '{name}': the record array has no field "
                                     f"'{where}{f.name}' (fields: {', '.join(names) or 'none'})")
                out[f.name] = leaves(arr[f.name], f.type, f"{where}{f.name}.")
            return out
        want = contract.leaf_shape(et)
        if arr.shape[1:] != tuple(want):
            raise ValueError(f"buffer '{name}': '{where.rstrip('.') or 'elements'}' has shape "
                             f"{arr.shape[1:]} per element; {et.hlsl} needs {tuple(want)}")
        return arr
    return BoundBuffer(name, t.element, leaves(a, t.element, ""), a.shape[0],
                       writable=t.writable)


def _raw_buffer(name: str, data, writable: bool = False) -> BoundBuffer:
    """A ByteAddressBuffer from any array: its bytes (little-endian, as D3D's raw buffers and
    NumPy's usual dtypes are), a whole number of 32-bit words."""
    from hlslc.ir.types import UINT

    a = np.ascontiguousarray(np.asarray(data))
    if a.dtype.hasobject or a.dtype.kind in "US":
        raise ValueError(f"ByteAddressBuffer '{name}' needs a numeric array (its bytes are "
                         f"the buffer), not {a.dtype}")
    raw = a.reshape(-1).view(np.uint8)
    if raw.size % 4:
        raise ValueError(f"ByteAddressBuffer '{name}': {raw.size} bytes is not a whole number "
                         "of 32-bit words")
    words = raw.view("<u4").astype(np.uint32)  # a copy: a RW buffer writes into it
    return BoundBuffer(name, UINT, words, words.size, raw=True, writable=writable)


class BufferMethods:
    """Element reads and lengths of bound buffers (mixed into the runtime)."""

    def LoadBytes(self, b, address, words=1):
        """ByteAddressBuffer.Load/Load2/3/4: `words` uints from the byte address (its low 2
        bits ignored, as D3D's ld_raw requires 4-byte alignment); a word out of range reads 0
        (D3D11.3 raw-buffer out-of-bounds reads)."""
        base = np.asarray(address).astype(np.int64) >> 2
        parts = [self.buf_load(b, base + k, words=True) for k in range(int(words))]
        return parts[0] if words == 1 else np.stack(parts)

    def buf_load(self, b, i, words=False):
        """b[i] for per-lane (or lane-invariant) indices; out of range reads 0 (D3D).  For a
        ByteAddressBuffer `i` is a byte address (the word there), unless `words`."""
        if not isinstance(b, BoundBuffer):
            if isinstance(b, _Unbound):
                b.leaves  # noqa: B018 -- raises "'NAME' (...) is not bound: give ..."
            raise ValueError("a buffer operand is not bound to buffer data")
        idx = np.asarray(i).astype(np.int64)
        if b.raw and not words:
            idx = idx >> 2
        ok = (idx >= 0) & (idx < b.count)
        ic = np.where(ok, idx, 0)

        def pick(leaf, et):
            from hlslc.ir.types import Struct, scalar_of

            if isinstance(et, Struct):
                return {f.name: pick(leaf[f.name], f.type) for f in et.fields}
            kind = scalar_of(et).kind
            dtype = self.F if kind.is_float else np.dtype(
                {"bool": np.bool_, "int": np.int32, "uint": np.uint32}[kind.value])
            v = np.asarray(leaf)[ic]  # (*lanes, *shape)
            v = np.where(ok.reshape(ok.shape + (1,) * (v.ndim - ok.ndim)), v, 0)
            return np.moveaxis(v, tuple(range(idx.ndim)),
                               tuple(range(v.ndim - idx.ndim, v.ndim))).astype(dtype)
        return pick(b.leaves, b.element)

    @staticmethod
    def unsupported_store():
        raise ValueError(f"{_NO_RW_STORE} (the NumPy backend writes RW buffers as whole "
                         "elements or struct members)")

    def buf_store(self, b, i, value, mask, path=()):
        """b[i](.path) = value for the active lanes of `mask` (None: all).  A store outside
        the buffer is dropped (D3D).  Several lanes storing to one element in one store: the
        highest lane's value is kept (D3D leaves the race undefined; this is the NumPy
        backend's rule, see docs/textures.md); across stores, program order."""
        from hlslc.ir.types import Struct

        if not isinstance(b, BoundBuffer):
            if isinstance(b, _Unbound):
                b.leaves  # noqa: B018 -- raises "'NAME' (...) is not bound: give ..."
            raise ValueError("a buffer operand is not bound to buffer data")
        if not b.writable:
            raise ValueError(f"'{b.name}' is read-only")
        idx = np.asarray(i).astype(np.int64).reshape(-1)
        if b.raw:
            idx = idx >> 2
        leaf, et = b.leaves, b.element
        for k in path:
            et = next(f.type for f in et.fields if f.name == k)
            leaf = leaf[k]
        lanes = max(idx.size, 1 if mask is None else np.size(mask))

        def widths(v, t):
            if isinstance(t, Struct):
                return max([widths(v[f.name], f.type) for f in t.fields] + [1])
            return np.shape(v)[-1] if np.ndim(v) else 1
        lanes = max(lanes, widths(value, et))
        idx = np.broadcast_to(idx, (lanes,))
        live = (idx >= 0) & (idx < b.count)
        if mask is not None:
            live = live & np.broadcast_to(np.asarray(mask, bool).reshape(-1), (lanes,))
        sel = np.nonzero(live)[0][::-1]  # highest lane first ...
        _, first = np.unique(idx[sel], return_index=True)  # ... so its store is the one kept
        keep = sel[first]
        if keep.size == 0:
            return

        def put(dst, v, t):
            if isinstance(t, Struct):
                for f in t.fields:
                    put(dst[f.name], v[f.name], f.type)
                return
            v = np.asarray(v)
            v = v.reshape(v.shape if v.ndim else (1,))
            v = np.broadcast_to(v, v.shape[:-1] + (lanes,))
            dst[idx[keep]] = np.moveaxis(v[..., keep], -1, 0).astype(dst.dtype)
        put(leaf, value, et)

    @staticmethod
    def BufferLength(b):
        return np.array([b.count * 4 if b.raw else b.count], np.uint32)


def written_buffers(module, g) -> list:
    """[(HLSL name, BoundBuffer)] of the module's RW buffers bound in `g` (declaration order),
    whose contents an evaluation hands back as outputs named like the buffer."""
    out = []
    for res in getattr(module, "resources", ()):
        b = g.get(res.var.name)
        if isinstance(b, BoundBuffer) and b.writable:
            out.append((res.var.name, b))
    return out


class _Unbound:
    """Stands in for a resource the caller did not give: any use is a clear error."""

    def __init__(self, name: str, t) -> None:
        self.name, self.type = name, t

    def __getattr__(self, attr):
        from hlslc.ir.types import Texture as TextureType

        if getattr(self.type, "writable", False):
            raise ValueError(f"'{self.name}' ({self.type.hlsl}): {_NO_RW}")
        if isinstance(self.type, TextureType):
            how = (f"give its mip levels as '{self.name}.mip0', '{self.name}.mip1', ... "
                   "(hlslc eval IN.npz or --texture, or resources= from Python)")
        else:
            how = f"give its elements as '{self.name}' (a record array) in IN.npz"
        raise ValueError(f"'{self.name}' ({self.type.hlsl}) is not bound: {how}")
