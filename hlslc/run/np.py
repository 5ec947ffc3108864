"""Load an HLSL function as a vectorized NumPy callable (the reference evaluator).

Stage: runtime (NumPy execution).  `load_function(module, name)` emits the module with
`hlslc.back.numpy`, executes the source in a fresh namespace whose only names are `rt` (a
`np_rt.Runtime`) and no builtins at all, and wraps the function in an `Evaluator` that follows
the shared contract (`hlslc.run.contract`): inputs are flat NPZ-style leaves with lanes on
axis 0, uniforms are given as `hlslc.values.normalize_values` accepts them (missing ones are
zero), and the result is a dict of output leaves.

Invariants: lanes are evaluated in chunks of `chunk` lanes (cache-sized; inputs are converted
and transposed chunk by chunk, so memory beyond the inputs and outputs is O(chunk)); uniforms
are converted once per call; no Python loop runs over lanes; floating-point warnings are
silenced for the evaluation (NaN and inf are values, not errors, in a shader).
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Mapping
from typing import Any

import numpy as np

from hlslc.back.numpy import emit_numpy
from hlslc.back.numpy_names import func_name
from hlslc.ir import nodes as ir
from hlslc.ir.types import Array, Struct, Type
from hlslc.ir.walk import statements
from hlslc.run import contract
from hlslc.run.np_rt import Runtime
from hlslc.values import normalize_values

DEFAULT_CHUNK = 16384  # measured: 4096 164, 8192 122, 16384 100, 32768 92 ns/lane

_SOURCE_CACHE: OrderedDict[tuple[int, str], tuple[ir.Module, str]] = OrderedDict()
_CODE_CACHE: OrderedDict[str, Any] = OrderedDict()
_CACHE_SIZE = 32


def module_source(module: ir.Module, fp: str = "d3d") -> str:
    """The emitted source of `module` (cached per module object and mode)."""
    key = (id(module), fp)
    hit = _SOURCE_CACHE.get(key)
    if hit is not None and hit[0] is module:
        _SOURCE_CACHE.move_to_end(key)
        return hit[1]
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


def _reaches_discard(module: ir.Module, sig: ir.Signature) -> bool:
    by_sig = {id(f.sig): f for f in module.functions}
    seen: set[int] = set()
    todo = [sig]
    while todo:
        s = todo.pop()
        if id(s) in seen or id(s) not in by_sig:
            continue
        seen.add(id(s))
        for st in statements(by_sig[id(s)].body):
            if isinstance(st, ir.Discard):
                return True
            if isinstance(st, ir.Call):
                todo.append(st.callee)
    return False


class Evaluator:
    """A callable evaluating one HLSL function over N lanes (see the module docstring)."""

    def __init__(self, module: ir.Module, fn: ir.Function, *, dtype: str = "float32",
                 fp: str = "d3d", chunk: int = DEFAULT_CHUNK) -> None:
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
        self._member_types = dict(self._members)
        self._discard = _reaches_discard(module, fn.sig)
        sig = fn.sig
        self._has_value = sig.return_type.hlsl != "void"
        self._in_params = [p for p in sig.params if p.direction is not ir.ParamDir.OUT]
        self._out_names = (["return"] if self._has_value else []) + \
            [p.var.name for p in sig.params if p.direction is not ir.ParamDir.IN]
        self._out_types = ([sig.return_type] if self._has_value else []) + \
            [p.var.type for p in sig.params if p.direction is not ir.ParamDir.IN]

    # -- values in and out --

    def _dtype_of(self, t: Type) -> np.dtype:
        kind = contract.leaf_kind(t)
        return self.rt.F if kind.is_float else np.dtype(
            {"bool": np.bool_, "int": np.int32, "uint": np.uint32}[kind.value])

    def _uniform(self, value, t: Type):
        """A canonical uniform value -> the runtime's lane-invariant form."""
        if isinstance(t, Struct):
            return {f.name: self._uniform(value[f.name], f.type) for f in t.fields}
        if isinstance(t, Array) and isinstance(value, list):
            return [self._uniform(v, t.element) for v in value]
        a = np.asarray(value).astype(self._dtype_of(t))[..., None]
        return self.rt.ftz(a)

    def _arg(self, prefix: str, t: Type, arrays: Mapping[str, np.ndarray], s: int, e: int):
        if isinstance(t, Struct):
            return {f.name: self._arg(f"{prefix}.{f.name}", f.type, arrays, s, e)
                    for f in t.fields}
        base = t
        while isinstance(base, Array):
            base = base.element
        if isinstance(t, Array) and isinstance(base, Struct):
            return [self._arg(f"{prefix}[{i}]", t.element, arrays, s, e)
                    for i in range(t.length)]
        a = arrays[prefix][s:e]
        v = np.ascontiguousarray(np.moveaxis(a, 0, -1), dtype=self._dtype_of(t))
        return self.rt.ftz(v)

    def _store(self, prefix: str, t: Type, value, out: dict[str, np.ndarray], s: int,
               e: int) -> None:
        if isinstance(t, Struct):
            for f in t.fields:
                self._store(f"{prefix}.{f.name}", f.type, value[f.name], out, s, e)
            return
        base = t
        while isinstance(base, Array):
            base = base.element
        if isinstance(t, Array) and isinstance(base, Struct):
            for i in range(t.length):
                self._store(f"{prefix}[{i}]", t.element, value[i], out, s, e)
            return
        out[prefix][..., s:e] = self.rt.ftz(np.asarray(value))

    # -- the call --

    def __call__(self, inputs: Mapping[str, Any] | None = None,
                 uniforms: Mapping[str, Any] | None = None) -> dict[str, np.ndarray]:
        sig = self.signature
        arrays = contract.check_inputs(sig, inputs or {})
        n = contract.lane_count(arrays, sig)
        values = normalize_values(self._members, uniforms or {}, partial=True)
        g0: dict[str, Any] = {name: self._uniform(values[name], self._member_types[name])
                              for name, _t in self._members}
        g0["#n"] = 1
        g0["#discard"] = None
        g0["#u"] = self.rt.cache()  # lane-invariant values, computed once per call
        # Outputs are filled lanes-last (contiguous rows per chunk, no strided transpose) and
        # returned as (N, ...) views of that storage.
        out = {key: np.empty(contract.leaf_shape(t) + (n,), dtype=self._dtype_of(t))
               for key, t in contract.output_leaves(sig)}
        discard = np.zeros(n, dtype=bool) if self._discard else None
        with np.errstate(all="ignore"):
            g0 = self._init_globals(g0)
            for s in range(0, n, self.chunk):
                e = min(n, s + self.chunk)
                g = dict(g0)
                g["#n"] = e - s
                args = [self._arg(p.var.name, p.var.type, arrays, s, e) for p in self._in_params]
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
            result["discarded"] = discard
        return result


def load_function(module: ir.Module, name: str, *, dtype: str = "float32", fp: str = "d3d",
                  chunk: int = DEFAULT_CHUNK) -> Evaluator:
    """The evaluator of function `name` (its first overload) of a compiled module."""
    fn = module.function(name)
    if fn is None:
        known = ", ".join(f.sig.name for f in module.functions) or "none"
        raise ValueError(f"no function named '{name}' (functions: {known})")
    return Evaluator(module, fn, dtype=dtype, fp=fp, chunk=chunk)
