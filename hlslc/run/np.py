"""Load an HLSL function as a vectorized NumPy callable (the reference evaluator).

Stage: runtime (NumPy execution).  `load_function(module, name)` emits the module with
`hlslc.back.numpy`, executes the source in a fresh namespace whose only names are `rt` (a
`np_rt.Runtime`) and no builtins at all, and wraps the function in an `Evaluator` that follows
the shared contract (`hlslc.run.contract`): inputs are flat NPZ-style leaves with lanes on
axis 0, uniforms are given as `hlslc.values.normalize_values` accepts them (missing ones are
zero), and the result is a dict of output leaves.

Invariants: lanes are evaluated in chunks of `chunk` lanes (cache-sized; inputs are converted
and transposed chunk by chunk, which measured faster than converting each input once per call,
and memory beyond the inputs and outputs stays O(chunk)); uniforms are converted once per call;
no Python loop runs over lanes; floating-point warnings are silenced for the evaluation (NaN
and inf are values, not errors, in a shader).  Every input leaf is checked by the contract,
but one the function never reads (`passes.dce.unread_leaves`, the analysis the GL runtime uses:
`pin.PosH` of a pixel shader) is never converted -- a one-lane zero stands in -- and a chunk of
an input that already has the evaluation dtype with lanes-contiguous rows is passed as a view of
the caller's array (emitted code never writes into a value).  d3d float32 flushes denormals of
every input chunk that reaches the function, of the uniforms and of every output chunk.
"""

from __future__ import annotations

import os
from collections import OrderedDict
from collections.abc import Mapping
from typing import Any

import numpy as np

from hlslc.back.numpy import emit_numpy
from hlslc.back.numpy_names import func_name
from hlslc.ir import nodes as ir
from hlslc.ir.types import Array, Struct, Type, array_base
from hlslc.passes.dce import unread_leaves
from hlslc.passes.discard import may_discard
from hlslc.run import contract
from hlslc.run.np_rt import Runtime
from hlslc.run.np_texture import bind_resources, written_buffers
from hlslc.values import normalize_values

# Lanes per chunk: Python and NumPy call overhead per chunk (about 1 ms for the reference PS
# with 9 lights) against cache size.  Measured on the reference PS, 2^20 lanes, CPU ns/lane
# (docs/numpy.md): float32 chunks of 8192, 16384, 32768, 65536 lanes gave 123, 107, 108, 98
# (3 dir) and 835, 699, 563, 568 (16 lights); float64 chunks of 4096, 8192, 16384, 32768, 65536
# gave 234, 180, 153, 145, 146 (3 dir), 848, 640, 610, 588, 609 (9 lights) and 1372, 1096,
# 957, 896, 896 (16 lights).  So 32768 lanes for every dtype: a float64 row is 256 KiB, and
# the per-chunk overhead, not the cache, decides.
CHUNK_LANES = 32768


def default_chunk(dtype: str) -> int:
    """Lanes per chunk for an evaluation dtype (the same for each; see CHUNK_LANES)."""
    return CHUNK_LANES

# glibc's malloc serves requests of 128 KiB and up (a 32768-lane float32 row) with mmap until a
# free raises its threshold, and returns heap tops above 128 KiB to the system: a kernel's
# temporaries were then mapped, faulted in and unmapped chunk after chunk, 20-25% of its time
# depending on what ran before it in the process.  Fixed thresholds above a chunk's largest
# temporary (a float4 at float64 is 1 MiB, a float4x4 4 MiB) keep them on the heap.  Set
# once, when the first evaluator is made; HLSLC_MALLOC_TUNE=0 leaves the process's malloc be.
MMAP_THRESHOLD = 8 << 20
TRIM_THRESHOLD = 32 << 20
_MALLOC_TUNED: bool | None = None  # None: not tried yet


def tune_malloc() -> bool:
    """Raise glibc's mmap and trim thresholds for this process (see above); False where the
    C library is not glibc, the tuning is turned off, or it failed."""
    global _MALLOC_TUNED
    if _MALLOC_TUNED is not None:
        return _MALLOC_TUNED
    _MALLOC_TUNED = False  # tried once, whatever happens
    if os.environ.get("HLSLC_MALLOC_TUNE", "1") == "0":
        return False
    try:
        import ctypes

        libc = ctypes.CDLL(None)
        if not hasattr(libc, "gnu_get_libc_version") or not hasattr(libc, "mallopt"):
            return False
        m_trim_threshold, m_mmap_threshold = -1, -3  # glibc's malloc.h
        _MALLOC_TUNED = bool(libc.mallopt(m_mmap_threshold, MMAP_THRESHOLD)) and \
            bool(libc.mallopt(m_trim_threshold, TRIM_THRESHOLD))
    except (OSError, AttributeError):
        pass
    return _MALLOC_TUNED


_SOURCE_CACHE: OrderedDict[tuple[int, str], tuple[ir.Module, str]] = OrderedDict()
_CODE_CACHE: OrderedDict[str, Any] = OrderedDict()
_CACHE_SIZE = 32


def module_source(module: ir.Module, fp: str = "d3d") -> str:
    """The emitted source of `module` (cached per module object and mode).  The text depends
    on the mode only through its two header lines (the arithmetic of a mode is the Runtime's),
    so a module already emitted in the other mode is not emitted again: its header is
    rewritten."""
    key = (id(module), fp)
    hit = _SOURCE_CACHE.get(key)
    if hit is not None and hit[0] is module:
        _SOURCE_CACHE.move_to_end(key)
        return hit[1]
    other = next((k for k in (("d3d", "ieee"), ("ieee", "d3d")) if k[1] == fp), None)
    done = _SOURCE_CACHE.get((id(module), other[0])) if other else None
    if done is not None and done[0] is module:
        a, b = other
        src = done[1].replace(f"(fp mode {a})", f"(fp mode {b})", 1).replace(
            f"FP = {a!r}", f"FP = {b!r}", 1)
    else:
        src = emit_numpy(module, fp=fp)
    _SOURCE_CACHE[key] = (module, src)  # the module is kept alive, so its id stays unique
    while len(_SOURCE_CACHE) > _CACHE_SIZE:
        _SOURCE_CACHE.popitem(last=False)
    return src


def exec_source(src: str, dtype: str = "float32", fp: str = "d3d") -> dict[str, Any]:
    """Execute emitted source in a fresh namespace: `rt` and nothing else, no builtins."""
    code = _CODE_CACHE.get(src)
    if code is None:
        code = compile(src, "<hlslc-numpy>", "exec")
        _CODE_CACHE[src] = code
        while len(_CODE_CACHE) > _CACHE_SIZE:
            _CODE_CACHE.popitem(last=False)
    namespace: dict[str, Any] = {"__builtins__": {}, "rt": Runtime(dtype, fp)}
    exec(code, namespace)  # noqa: S102 -- emitted by hlslc.back.numpy, names validated there
    return namespace


class Evaluator:
    """A callable evaluating one HLSL function over N lanes (see the module docstring)."""

    def __init__(self, module: ir.Module, fn: ir.Function, *, dtype: str = "float32",
                 fp: str = "d3d", chunk: int | None = None) -> None:
        tune_malloc()
        chunk = default_chunk(dtype) if chunk is None else chunk
        if chunk < 1:
            raise ValueError("chunk must be positive")
        self.signature = fn.sig
        self.module = module
        self.dtype = dtype
        self.fp = fp
        self.chunk = int(chunk)
        self.source = module_source(module, fp)
        ns = exec_source(self.source, dtype, fp)
        self.rt: Runtime = ns["rt"]
        self._fn = ns[func_name(fn.sig.name, fn.sig.overload)]
        self._init_globals = ns["init_globals"]
        self._members = [(v.name, v.type) for v in module.uniforms()]
        self._last_uniforms: tuple[Any, dict[str, Any]] | None = None
        self._discard = may_discard(module, fn.sig)
        if self._discard:
            contract.check_discard_key(fn.sig)
        sig = fn.sig
        self._has_value = sig.return_type.hlsl != "void"
        self._in_params = [p for p in sig.params if p.direction is not ir.ParamDir.OUT]
        leaves = contract.input_leaves(sig)
        unread = unread_leaves(fn, [k for k, _ in leaves])
        # Leaves the function never reads are checked like the others (the contract's errors
        # do not depend on the shader's body) but never converted: a zero stands in.
        self._read_leaves = [(k, t) for k, t in leaves if k not in unread]
        self.unread_inputs = tuple(k for k, _ in leaves if k in unread)
        self._unread = {k: np.zeros(contract.leaf_shape(t) + (1,), self._dtype_of(t))
                        for k, t in leaves if k in unread}
        self._out_names = (["return"] if self._has_value else []) + \
            [p.var.name for p in sig.params if p.direction is not ir.ParamDir.IN]
        self._out_types = ([sig.return_type] if self._has_value else []) + \
            [p.var.type for p in sig.params if p.direction is not ir.ParamDir.IN]

    # -- values in and out --

    def _dtype_of(self, t: Type) -> np.dtype:
        kind = contract.leaf_kind(t)
        return self.rt.F if kind.is_float else np.dtype(
            {"bool": np.bool_, "int": np.int32, "uint": np.uint32}[kind.value])

    def _uniforms(self, uniforms: Mapping[str, Any]) -> dict[str, Any]:
        """The uniforms in the runtime's lane-invariant form, by member name, reused while
        the values are bit for bit those of the last call (`contract.uniform_fingerprint`:
        about 0.1 ms, against 2 ms to convert Default.hlsl's cbuffers again; the converted
        arrays are never changed in place, by emitted code or here)."""
        fp = contract.uniform_fingerprint(uniforms)
        if fp is not None and self._last_uniforms is not None and self._last_uniforms[0] == fp:
            return dict(self._last_uniforms[1])
        out = self._convert_uniforms(uniforms)
        self._last_uniforms = None if fp is None else (fp, dict(out))
        return out

    def _convert_uniforms(self, uniforms: Mapping[str, Any]) -> dict[str, Any]:
        """Float members are flushed (d3d at float32) with one denormal test over all of
        them: a hundred tiny arrays tested one by one cost more than the rest of the
        conversion."""
        values = normalize_values(self._members, uniforms, partial=True)
        floats: list[np.ndarray] = []
        out = {name: self._uniform(values[name], t, floats) for name, t in self._members}
        if self.rt.flush and floats:
            flat = np.concatenate([a.reshape(-1) for a in floats])
            if self.rt.ftz(flat) is not flat:  # some denormal: flush each member in place
                for a in floats:
                    a[...] = self.rt.ftz(a)
        return out

    def _uniform(self, value, t: Type, floats: list[np.ndarray]):
        """A canonical uniform value -> the runtime's lane-invariant form (a fresh array of
        the evaluation's dtype, listed in `floats` when it is one of floats)."""
        if isinstance(t, Struct):
            return {f.name: self._uniform(value[f.name], f.type, floats) for f in t.fields}
        if isinstance(t, Array) and isinstance(value, list):
            return [self._uniform(v, t.element, floats) for v in value]
        dtype = self._dtype_of(t)
        a = np.array(value, dtype=dtype)[..., None]
        if dtype == self.rt.F:
            floats.append(a)
        return a

    def _leaf_source(self, t: Type, a: np.ndarray):
        """How one input leaf reaches the function, decided once per call: (its lanes-last
        view, the dtype it needs or None when a chunk of the view is already right)."""
        want = self._dtype_of(t)
        v = a.transpose(tuple(range(1, a.ndim)) + (0,))
        # A chunk of the view is a valid argument as it is when it has the evaluation dtype
        # and each row is contiguous (a scalar leaf, or a caller's (n, N) array transposed):
        # the emitted code never writes into a value, so it may read the caller's memory.
        ready = a.dtype == want and (v.shape[-1] < 2 or v.strides[-1] == a.itemsize)
        return v, None if ready else want

    def _arg(self, prefix: str, t: Type, sources: Mapping[str, Any], s: int, e: int):
        if isinstance(t, Struct):
            return {f.name: self._arg(f"{prefix}.{f.name}", f.type, sources, s, e)
                    for f in t.fields}
        if isinstance(t, Array) and isinstance(array_base(t), Struct):
            return [self._arg(f"{prefix}[{i}]", t.element, sources, s, e)
                    for i in range(t.length)]
        src = sources.get(prefix)
        if src is None:  # a leaf the function never reads: a one-lane zero stands in
            return self._unread[prefix]
        v, want = src
        x = v[..., s:e]
        if want is not None:
            x = np.ascontiguousarray(x, dtype=want)
        return self.rt.ftz(x)

    def _store(self, prefix: str, t: Type, value, out: dict[str, np.ndarray], s: int,
               e: int) -> None:
        if isinstance(t, Struct):
            for f in t.fields:
                self._store(f"{prefix}.{f.name}", f.type, value[f.name], out, s, e)
            return
        if isinstance(t, Array) and isinstance(array_base(t), Struct):
            for i in range(t.length):
                self._store(f"{prefix}[{i}]", t.element, value[i], out, s, e)
            return
        out[prefix][..., s:e] = self.rt.ftz(np.asarray(value))

    # -- the call --

    def __call__(self, inputs: Mapping[str, Any] | None = None,
                 uniforms: Mapping[str, Any] | None = None, *,
                 resources: Mapping[str, Any] | None = None,
                 quads: bool = False) -> dict[str, np.ndarray]:
        """`resources`: {HLSL name: hlslc.texture Texture / SamplerDesc (lists for arrays)};
        `quads`: the lanes are 2x2 pixel quads in quad-major order (hlslc.run.np_texture),
        which derivatives and Sample's implicit LOD need."""
        sig = self.signature
        arrays = contract.check_inputs(sig, inputs or {})
        n = contract.lane_count(arrays, sig)
        g0 = self._uniforms(uniforms or {})
        g0.update(bind_resources(self.module, resources))
        self.rt.quads = bool(quads)
        if quads and (n % 4 or self.chunk % 4):
            raise ValueError(f"quads=True needs a multiple of 4 lanes, not {n}")
        g0["#n"] = 1
        g0["#discard"] = None
        g0["#u"] = self.rt.cache()  # lane-invariant values, computed once per call
        # Outputs are filled lanes-last (contiguous rows per chunk, no strided transpose) and
        # returned as (N, ...) views of that storage.
        out = {key: np.empty(contract.leaf_shape(t) + (n,), dtype=self._dtype_of(t))
               for key, t in contract.output_leaves(sig)}
        discard = np.zeros(n, dtype=bool) if self._discard else None
        sources = {k: self._leaf_source(t, arrays[k]) for k, t in self._read_leaves}
        with np.errstate(all="ignore"):
            g0 = self._init_globals(g0)
            for s in range(0, n, self.chunk):
                e = min(n, s + self.chunk)
                g = dict(g0)
                g["#n"] = e - s
                args = [self._arg(p.var.name, p.var.type, sources, s, e)
                        for p in self._in_params]
                res = self._fn(g, None, *args)
                if len(self._out_names) == 1 and self._has_value:
                    res = (res,)
                for name, t, value in zip(self._out_names, self._out_types, res or (),
                                          strict=True):
                    self._store(name, t, value, out, s, e)
                if discard is not None and g["#discard"] is not None:
                    discard[s:e] = np.broadcast_to(g["#discard"], (e - s,))
        result = {key: np.moveaxis(a, -1, 0) for key, a in out.items()}
        if discard is not None:
            result[contract.DISCARDED] = discard
        for name, b in written_buffers(self.module, g0):  # RW buffers: what was left in them
            result[name] = b.contents()
        return result


def load_function(module: ir.Module, name: str, *, dtype: str = "float32", fp: str = "d3d",
                  chunk: int | None = None, stable: bool = False,
                  fast=()) -> Evaluator:
    """The evaluator of function `name` (its first overload) of a compiled module;
    `stable` applies the `--stable` rewrites first (`hlslc.passes.stable`), `fast` (names,
    or "pow,rsqrt") the `--fast` rewrites after them (`hlslc.passes.fast`)."""
    from hlslc.passes.pipeline import user_rewrites

    module = user_rewrites(module, stable=stable, fast=fast)
    fn = module.function(name)
    if fn is None:
        known = ", ".join(f.sig.name for f in module.functions) or "none"
        raise ValueError(f"no function named '{name}' (functions: {known})")
    return Evaluator(module, fn, dtype=dtype, fp=fp, chunk=chunk)
