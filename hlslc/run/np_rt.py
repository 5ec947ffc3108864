"""The NumPy runtime: the functions code emitted by `hlslc.back.numpy` calls as `rt.<name>`.

Stage: runtime (NumPy execution).  One `Runtime` instance is bound to an arithmetic width
(`dtype`: float16, float32 or float64; every HLSL float kind computes in it, int is int32, uint
uint32, bool bool) and a floating-point mode (`fp`: 'd3d' or 'ieee', see docs/numpy.md).

Value representation (the invariant every function here relies on and keeps):

* Every value carries the **lane axis last**: a scalar is `(L,)`, a vector `(n, L)`, a matrix
  `(rows, cols, L)` in HLSL math order, a numeric array `(length, ..., L)`.  `L` is the number
  of lanes of the chunk being evaluated, or 1 for a lane-invariant (uniform) value, which then
  broadcasts.  Keeping the lanes last makes every component a contiguous row, so
  `scalar * vector` broadcasts as `(L,) * (3, L)` along the fast axis.
* A struct is a dict `{field name: value}`; an array of structs a list of such dicts.
* Values are never modified in place once bound to a variable: every update (`setf`, `seti`,
  `setc`, `scatter`) builds a new value, so struct and array copies can share storage.
* Masks are bool `(L,)` arrays, or None for "every lane".

The 'd3d' mode follows the D3D10+ float rules: `min`/`max` return the non-NaN operand,
`saturate(NaN)` is 0, and at float32 denormals are flushed at the inputs and outputs of the
evaluation and of the operations that produce them in practice (`pow`, `exp`, `exp2`); the
flush is what keeps `np.power` off its ~60 ns/element underflow path.  `pow` follows the
`exp2(y * log2(x))` expansion every D3D compiler emits: NaN for x < 0 and for pow(0, 0).
"""

from __future__ import annotations

import math
import operator
import sys

import numpy as np

from hlslc.run.np_scratch import _TEMP_REFS, _binary_op, _fits, _fresh, _scratch
from hlslc.run.np_texture import BufferMethods, TextureMethods

FLOAT_DTYPES = {"float16": np.float16, "float32": np.float32, "float64": np.float64}
FP_MODES = ("d3d", "ieee")

_FLT_MIN = np.float32(1.1754944e-38)  # the smallest normal float32
LOOP_LIMIT = 1 << 20  # iterations per loop per call before an evaluation is aborted
_BITS = {1: np.uint8, 2: np.uint16, 4: np.uint32, 8: np.uint64}
# Bytes of one (K, L) row below which a loop runs with its iterations as an array axis: the
# reference PS on a 512 KiB-L2 core gained at 393 KiB (3 lights, float64, 16384 lanes) and
# lost up to 2.4x from 524 KiB (4-7 lights, float64); docs/numpy.md.
BATCH_BYTES = 400 * 1024


class LoopLimitError(RuntimeError):
    """Loop number `loop` of emitted function `function` ran LOOP_LIMIT iterations;
    `hlslc.back.numpy.loop_span` turns the pair back into the loop's HLSL span."""

    def __init__(self, function: str, loop: int) -> None:
        super().__init__(f"loop did not terminate after {LOOP_LIMIT} iterations")
        self.function = function
        self.loop = loop


class Runtime(TextureMethods, BufferMethods):
    """The `rt` object of one emitted module: intrinsics and helpers for one dtype and mode."""

    def __init__(self, dtype: str = "float32", fp: str = "d3d") -> None:
        if dtype not in FLOAT_DTYPES:
            raise ValueError(f"dtype must be one of {', '.join(FLOAT_DTYPES)}, not {dtype!r}")
        if fp not in FP_MODES:
            raise ValueError(f"fp must be 'd3d' or 'ieee', not {fp!r}")
        self.F = np.dtype(FLOAT_DTYPES[dtype])
        self.fp = fp
        self.d3d = fp == "d3d"
        # Only float32 flushes: D3D keeps double denormals, and half subnormals are normal
        # float32 values inside NumPy's float16 loops (no slow path to avoid).
        self.flush = self.d3d and self.F == np.float32
        self.INF = self.F.type(math.inf)
        self.NAN = self.F.type(math.nan)
        self._one = self.F.type(1)
        self._zero = self.F.type(0)
        self._bounds_cache: dict = {}
        self._exponents: dict[int, tuple[np.ndarray, bool]] = {}
        self._kinds = {"f": self.F, "i": np.dtype(np.int32), "u": np.dtype(np.uint32),
                       "b": np.dtype(np.bool_)}
        self._max, self._min = (np.fmax, np.fmin) if self.d3d else (np.maximum, np.minimum)

    # --- constants, shapes, conversions -------------------------------------------------------

    def const(self, kind: str, value) -> np.ndarray:
        """A literal as a lane-invariant `(1,)` array of its kind."""
        return np.array([value], dtype=self._kinds[kind])

    def zeros(self, kind: str, shape: tuple[int, ...]) -> np.ndarray:
        """The zero value of a numeric type (shape without lanes), lane-invariant."""
        return np.zeros(tuple(shape) + (1,), dtype=self._kinds[kind])

    def splat(self, x, shape: tuple[int, ...]) -> np.ndarray:
        x = np.asarray(x)
        if x.ndim == 0:
            x = x.reshape(1)
        return np.broadcast_to(x, tuple(shape) + x.shape)

    def vec(self, shape: tuple[int, ...], *parts) -> np.ndarray:
        """A vector/matrix from parts whose components, concatenated, are its components."""
        dtype = np.result_type(*parts)
        lanes = max(np.shape(p)[-1] for p in parts)
        count = math.prod(shape)  # (np.prod costs microseconds per call)
        out = np.empty((count, lanes), dtype=dtype)
        k = 0
        for p in parts:
            p = np.asarray(p)
            if p.ndim == 1:
                out[k] = p
                k += 1
            else:
                flat = p.reshape(-1, p.shape[-1])
                out[k:k + flat.shape[0]] = flat
                k += flat.shape[0]
        return out.reshape(tuple(shape) + (lanes,))

    def arr(self, *elements) -> np.ndarray:
        """A numeric array value from its elements (lane axes broadcast)."""
        return np.stack(np.broadcast_arrays(*elements))

    def to_f(self, x) -> np.ndarray:
        return np.asarray(x).astype(self.F)

    def to_b(self, x) -> np.ndarray:
        return np.asarray(x) != 0

    @staticmethod
    def to_i(x) -> np.ndarray:
        """int/uint/bool -> int (two's complement); float -> int is legalized (`raw_ftoi`)."""
        return np.asarray(x).astype(np.int32)

    @staticmethod
    def to_u(x) -> np.ndarray:
        return np.asarray(x).astype(np.uint32)

    # --- masks and control flow ---------------------------------------------------------------

    @staticmethod
    def u(c) -> bool:
        """The Python truth of a lane-invariant bool value (the emitter proved it uniform)."""
        return bool(np.asarray(c).reshape(-1)[0])

    @staticmethod
    def some(m) -> bool:
        """Whether mask m has an active lane (None: every lane is active)."""
        return True if m is None else bool(m.any())

    @staticmethod
    def and_(m, c):
        """m & c where m None means every lane."""
        return c if m is None else m & c

    @staticmethod
    def andnot(m, c):
        return ~c if m is None else m & ~c

    @staticmethod
    def acc(acc, m):
        """acc | m where acc None means no lane (an accumulator of retired lanes)."""
        return m if acc is None else acc | m

    @staticmethod
    def live(g, m) -> np.ndarray:
        """m as an array (None: every lane of the chunk)."""
        return np.ones(g["#n"], dtype=bool) if m is None else m

    @staticmethod
    def iterations():
        """The iterations a loop may run before it is declared a runaway."""
        return range(LOOP_LIMIT)

    @staticmethod
    def runaway(function: str, loop: int):
        raise LoopLimitError(function, loop)

    @staticmethod
    def ones(g) -> np.ndarray:
        return np.ones(g["#n"], dtype=bool)

    @staticmethod
    def none_like(m) -> np.ndarray:
        return np.zeros_like(m)

    def ret(self, rv, m, v):
        """The return value after lanes `m` return `v` (rv None: no lane returned yet)."""
        if rv is None or m is None:
            return v
        return self.select(m, v, rv)

    @staticmethod
    def fin(rv, zero):
        return zero if rv is None else rv

    def select(self, m, a, b):
        """Per lane (or per component, for a vector mask) `a` where m else `b`.

        Floats and ints select by bit masks: NumPy's `where` branches per element and costs
        ~3 ns/element on incoherent masks, the bit select ~0.3 ns whatever the mask."""
        if m is None:
            return a
        if isinstance(a, dict):
            return {k: self.select(m, a[k], b[k]) for k in a}
        if isinstance(a, list):
            return [self.select(m, x, y) for x, y in zip(a, b, strict=True)]
        a = np.asarray(a)
        b = np.asarray(b)
        if a.dtype != b.dtype or a.dtype.kind not in "fiu" or a.ndim == 0 or b.ndim == 0:
            return np.where(m, a, b)
        bits = _BITS[a.dtype.itemsize]
        mb = m.astype(bits)
        np.negative(mb, out=mb)  # 0 or all ones
        av = a.view(bits)
        bv = b.view(bits)
        if b.shape[-1] == 1 and b.size <= 64 and not bv.any():
            # b is a lane-invariant zero (a function's `return 0` in the lanes that left
            # early, the zero a light contributes beyond its range): one pass, not three.
            return np.bitwise_and(av, mb).view(a.dtype)
        r = np.bitwise_and(np.bitwise_xor(av, bv), mb)
        r ^= bv
        return r.view(a.dtype)

    # `a op b` where emitted code moved a dead local into an operand (hlslc.back.numpy_live)
    add_ = staticmethod(_binary_op(operator.add, np.add))
    sub_ = staticmethod(_binary_op(operator.sub, np.subtract))
    mul_ = staticmethod(_binary_op(operator.mul, np.multiply))
    div_ = staticmethod(_binary_op(operator.truediv, np.divide))

    # --- lane-invariant values memoized per evaluator call -------------------------------------

    @staticmethod
    def cache() -> dict:
        """A fresh per-call memo (`g['#u']`, shared by every chunk of one evaluation)."""
        return {_ALIVE: []}

    @staticmethod
    def key(site: int, *deps) -> tuple:
        """The memo key of a site given the objects its expression reads.  Identity is
        enough: values are never changed in place, and `keep` keeps the objects alive, so an
        id is never reused for another object while the cache exists."""
        return (site, *map(id, deps))

    @staticmethod
    def keep(cache: dict, key, value, *deps):
        """Store `value` under `key` if it is lane-invariant (one lane wide: a value computed
        from per-lane inputs -- a function also called as the entry point -- is not) and the
        cache is not full; return the value either way."""
        if len(cache) < _MEMO_LIMIT and _one_lane(value):
            cache[key] = value
            if deps:
                cache[_ALIVE].append(deps)
        return value

    # --- loops run with the iteration as an array axis (`numpy_uniform.batch_plan`) -----------
    # Inside such a loop's body, and in the `bf_*` copies of the functions it calls, every value
    # has two lane axes (K, L): K iterations (or 1: the same in every iteration) by L lanes (or
    # 1: lane-invariant).  Outside values enter through `ax`; reductions leave through `slices`.

    def ax(self, x):
        """x with lanes (1, L) instead of (L,): an iteration axis before the lane axis."""
        if x is None:
            return None
        if isinstance(x, dict):
            return {k: self.ax(v) for k, v in x.items()}
        if isinstance(x, list):
            return [self.ax(v) for v in x]
        return np.asarray(x)[..., None, :]

    def batch_ok(self, g, rows: list) -> bool:
        """Whether a loop's K iterations run as an axis: some iteration, and a (K, L) row of
        the evaluation dtype within `BATCH_BYTES` (measured: larger arrays fall out of the
        L2 cache, and the batched body gets slower than the plain loop it replaces)."""
        return bool(rows) and len(rows) * g["#n"] * self.F.itemsize <= BATCH_BYTES

    @staticmethod
    def batch_g(g) -> dict:
        """The `g` of a batched body: the same uniforms and memo, lanes (1, L) for `ones`."""
        gb = dict(g)
        gb["#n"] = (1, g["#n"])
        return gb

    @staticmethod
    def iter_stack(cache: dict, site: int, rows: list) -> tuple:
        """Per counter, its values in the iterations `rows` (one tuple per iteration) stacked on
        the iteration axis, (..., K, 1); memoized by identity, as `key`/`keep` do."""
        key = (site, *(id(v) for r in rows for v in r))
        hit = cache.get(key)
        if hit is None:
            hit = tuple(np.stack([np.asarray(r[j]) for r in rows], axis=-2)
                        for j in range(len(rows[0])))
            if len(cache) < _MEMO_LIMIT:
                cache[key] = hit
                cache[_ALIVE].append(rows)
        return hit

    def at_iter(self, a, idx):
        """a[i] for each iteration's lane-invariant index i (idx: lanes (K, 1)), stacked on the
        iteration axis: `a` has lanes (L,), the result (K, L); out of range reads zero."""
        return self._stack_iter([self.at(a, k) for k in np.asarray(idx).reshape(-1)])

    def _stack_iter(self, vals: list):
        v0 = vals[0]
        if isinstance(v0, dict):
            return {k: self._stack_iter([v[k] for v in vals]) for k in v0}
        if isinstance(v0, list):
            return [self._stack_iter([v[j] for v in vals]) for j in range(len(v0))]
        return np.stack(np.broadcast_arrays(*vals), axis=-2)

    @staticmethod
    def slices(t, rows: list) -> list:
        """The iterations' parts of a batched value t, in order, each with lanes (L,) again:
        a reduction adds them one by one, in the plain loop's order."""
        t = np.asarray(t)
        if t.shape[-2] == 1:
            return [t[..., 0, :]] * len(rows)
        return [t[..., k, :] for k in range(len(rows))]

    # --- reading and writing parts ------------------------------------------------------------

    @staticmethod
    def setf(s: dict, name: str, v) -> dict:
        new = dict(s)
        new[name] = v
        return new

    def at(self, a, i):
        """a[i] for a lane-invariant index; out of range reads zero (as D3D cbuffers do)."""
        k = int(np.asarray(i).reshape(-1)[0])
        if 0 <= k < len(a):
            return a[k]
        return self.zeros_like(a[0])

    def zeros_like(self, v):
        if isinstance(v, dict):
            return {k: self.zeros_like(x) for k, x in v.items()}
        if isinstance(v, list):
            return [self.zeros_like(x) for x in v]
        return np.zeros_like(v)

    def gather(self, a, i):
        """a[i] with a per-lane index; out-of-range lanes read zero."""
        i = np.asarray(i).astype(np.int64)
        if isinstance(a, list):
            if isinstance(a[0], dict):
                return {k: self.gather([e[k] for e in a], i) for k in a[0]}
            return self.gather(self.arr(*a), i) if not isinstance(a[0], list) else [
                self.gather([e[j] for e in a], i) for j in range(len(a[0]))]
        a = np.asarray(a)
        n = a.shape[0]
        ok = (i >= 0) & (i < n)
        ic = np.where(ok, i, 0)
        lanes = max(a.shape[-1], ic.shape[-1])
        src = np.broadcast_to(a, a.shape[:-1] + (lanes,))
        ic = np.broadcast_to(ic, (lanes,))
        picked = src[ic, ..., np.arange(lanes)]  # (lanes, *element shape)
        picked = np.moveaxis(picked, 0, -1)
        return np.where(np.broadcast_to(ok, (lanes,)), picked, 0).astype(a.dtype)

    def seti(self, a, i, v):
        """a with element i (lane-invariant index) replaced by v; out of range: unchanged."""
        k = int(np.asarray(i).reshape(-1)[0])
        if not 0 <= k < len(a):
            return a
        if isinstance(a, list):
            new = list(a)
            new[k] = v
            return new
        return self._assign_rows(a, (k,), v)

    def setc(self, a, comps: tuple[int, ...], v):
        """A vector with components `comps` replaced by the rows of v (a scalar for one)."""
        if len(comps) == 1:
            return self._assign_rows(a, comps, v)
        return self._assign_rows(a, comps, v, many=True)

    def setc_own(self, a, comps: tuple[int, ...], v):
        """`setc` for `x.c = v` where the statement rebinds the local x: when x is the only
        holder of its array (the caller's variable: one reference more than a temporary has,
        `_scratch`), the old value dies with the statement, so the components are written in
        place; otherwise, or when v would widen the array, a new array as `setc` makes."""
        if sys.getrefcount(a) == _TEMP_REFS + 1 and type(a) is np.ndarray and a.base is None \
                and a.flags.writeable and a.flags.c_contiguous:
            v = np.asarray(v)
            rows = a[comps[0]] if len(comps) == 1 else a[list(comps)]
            if np.broadcast_shapes(rows.shape, v.shape) == rows.shape and \
                    np.can_cast(v.dtype, a.dtype, "same_kind"):
                if len(comps) == 1:
                    a[comps[0]] = v
                else:
                    a[list(comps)] = v
                return a
        return self.setc(a, comps, v)

    @staticmethod
    def _assign_rows(a, rows, v, many=False):
        a = np.asarray(a)
        v = np.asarray(v)
        lanes = max(a.shape[-1], v.shape[-1])
        new = np.empty(a.shape[:-1] + (lanes,), dtype=a.dtype)
        new[...] = a
        if many:
            new[list(rows)] = v
        else:
            new[rows[0]] = v
        return new

    def scatter(self, a, i, v, m):
        """a with element i (per-lane index) replaced by v in the lanes of mask m."""
        i = np.asarray(i)
        if isinstance(a, list):
            return [self.select(self.and_(m, i == k), v, e) for k, e in enumerate(a)]
        a = np.asarray(a)
        rows = []
        for k in range(a.shape[0]):
            hit = self.and_(m, i == k)
            rows.append(self.select(hit, np.broadcast_to(v, np.broadcast_shapes(
                np.shape(v), a[k].shape)).astype(a.dtype), np.asarray(a[k])))
        return self.arr(*rows)

    # --- primitives (hlslc.ir.intrinsics.PRIMITIVES: the expansions guard their domains) ----

    @staticmethod
    def raw_udiv(a, b):
        with np.errstate(all="ignore"):  # a lane whose divisor is 0 is replaced by the caller
            return np.floor_divide(a, b)

    @staticmethod
    def raw_umod(a, b):
        with np.errstate(all="ignore"):
            return np.remainder(a, b)

    @staticmethod
    def raw_shl(a, b):
        return np.left_shift(a, np.asarray(b).astype(a.dtype))

    @staticmethod
    def raw_shr(a, b):
        return np.right_shift(a, np.asarray(b).astype(a.dtype))

    @staticmethod
    def raw_ftoi(x):
        with np.errstate(invalid="ignore"):
            return np.asarray(x).astype(np.int32)

    @staticmethod
    def raw_ftou(x):
        with np.errstate(invalid="ignore"):  # via int64: a float above 2^31 fits
            return np.asarray(x).astype(np.int64).astype(np.uint32)

    raw_atan = staticmethod(np.arctan)
    raw_atan2 = staticmethod(np.arctan2)

    @staticmethod
    def raw_asuint(x):
        """The float32 bits of x (a float of any evaluation dtype holds a float32 value)."""
        return np.ascontiguousarray(np.asarray(x, dtype=np.float32)).view(np.uint32)

    def raw_asfloat(self, x):
        return np.ascontiguousarray(np.asarray(x, dtype=np.uint32)).view(np.float32).astype(
            self.F)

    @staticmethod
    def raw_double_bits(x):
        """(2, lanes) uint32: the low and high words of each lane's float64 value."""
        d = np.ascontiguousarray(np.asarray(x, dtype=np.float64))
        return d.view(np.uint32).reshape(d.shape + (2,))[..., [0, 1]].T.copy()

    def raw_asdouble(self, u):
        """The float64 of (low, high) words, a (2, lanes) uint32, at the evaluation dtype."""
        w = np.ascontiguousarray(np.moveaxis(np.asarray(u, dtype=np.uint32), 0, -1))
        return w.view(np.float64)[..., 0].astype(self.F)

    # --- flushing -----------------------------------------------------------------------------

    def ftz(self, x):
        """Flush float32 denormals to sign-preserving zero (d3d at float32; else identity)."""
        if not self.flush:
            return x
        x = np.asarray(x)
        if x.dtype != np.float32:
            return x
        # min(|x|) first: one reduction answers for most arrays (0.26 against 0.34 ns per
        # element), and exact zeros -- an all-zero input -- skip the select (0.6 against 1.3).
        a = np.abs(x)
        if not a.size or a.min() >= _FLT_MIN:
            return x
        tiny = a < _FLT_MIN
        tiny &= a != 0
        if not tiny.any():
            return x
        return np.where(tiny, x * np.float32(0), x)

    # --- intrinsics: the natives `hlslc.back.numpy_expr.NATIVE` declares ----------------------

    abs = staticmethod(np.abs)
    acos = staticmethod(np.arccos)
    asin = staticmethod(np.arcsin)
    atan = staticmethod(np.arctan)
    ceil = staticmethod(np.ceil)
    cos = staticmethod(np.cos)
    floor = staticmethod(np.floor)
    isinf = staticmethod(np.isinf)
    isnan = staticmethod(np.isnan)
    log = staticmethod(np.log)
    log2 = staticmethod(np.log2)
    round = staticmethod(np.rint)  # ties to even, as HLSL round
    sin = staticmethod(np.sin)
    sqrt = staticmethod(np.sqrt)
    tan = staticmethod(np.tan)
    trunc = staticmethod(np.trunc)

    @staticmethod
    def all(x):
        x = np.asarray(x) != 0
        return x if x.ndim <= 1 else x.all(axis=tuple(range(x.ndim - 1)))

    @staticmethod
    def any(x):
        x = np.asarray(x) != 0
        return x if x.ndim <= 1 else x.any(axis=tuple(range(x.ndim - 1)))

    @staticmethod
    def cross(a, b):
        return np.stack([a[1] * b[2] - a[2] * b[1],
                         a[2] * b[0] - a[0] * b[2],
                         a[0] * b[1] - a[1] * b[0]])

    @staticmethod
    def dot(a, b):
        """Sum of component products, accumulated in component order (one einsum pass: the
        fastest form on (n, lanes) operands; NumPy's C einsum itself, without the Python
        wrapper's argument parsing, which costs more than a small chunk's dot)."""
        return _c_einsum("i...,i...->...", a, b)

    def max(self, a, b):
        """D3D max (NumPy's fmax: the non-NaN operand); 'ieee' mode: np.maximum.  Into `a`
        itself when `a` is a temporary nobody else holds (`_scratch`)."""
        if _scratch(sys.getrefcount(a), a) and _fits(a, b):
            return self._max(a, b, out=a)
        return self._max(a, b)

    def min(self, a, b):
        """D3D min (fmin), 'ieee': np.minimum; in place as `max` is."""
        if _scratch(sys.getrefcount(a), a) and _fits(a, b):
            return self._min(a, b, out=a)
        return self._min(a, b)

    def length(self, v):
        d = self.dot(v, v)
        return np.sqrt(d, out=d) if _fresh(d) else np.sqrt(d)

    def normalize(self, v):
        scratch = _scratch(sys.getrefcount(v), v)
        d = self.dot(v, v)  # a fresh array (einsum's output) except for one-lane inputs
        d = np.sqrt(d, out=d) if _fresh(d) else np.sqrt(d)
        if scratch and _fits(v, d):
            return np.divide(v, d, out=v)
        return v / d

    def exp(self, x):
        if not self.flush:
            return np.exp(x)
        low = x < np.float32(-87.33654)  # exp(x) < FLT_MIN: flushed, and off the slow path
        if not low.any():
            return np.exp(x)
        return np.where(low, np.float32(0), np.exp(np.where(low, np.float32(0), x)))

    def exp2(self, x):
        if not self.flush:
            return np.exp2(x)
        low = x < np.float32(-126)
        if not low.any():
            return np.exp2(x)
        return np.where(low, np.float32(0), np.exp2(np.where(low, np.float32(0), x)))

    def pow(self, x, y):
        """d3d: exp2(y * log2(x)) in meaning -- NaN for x < 0 and for pow(0, 0), inf for 0 to a
        negative power, underflow flushed at float32 -- computed with np.power for accuracy.
        ieee: np.power as is (pow(0, 0) = 1, underflow gradual and slow)."""
        if not self.d3d:
            return np.power(x, y)
        if self.F == np.float16:  # NumPy's half pow is scalar (~50 ns); float32 is exact here
            r = self.pow32(np.asarray(x, np.float32), np.asarray(y, np.float32))
            return r.astype(np.float16)
        if self.F == np.float32:
            return self.pow32(x, y)
        scratch = _scratch(sys.getrefcount(x), x)
        x = np.asarray(x)
        y = np.asarray(y)
        if x.size and self._plain_exponent(y) and bool(x.min() >= 0):
            # A lane-invariant positive exponent and a non-negative base (no NaN): np.power
            # is the d3d value everywhere (0^y = 0), one pass instead of `_pow_general`'s
            # masks -- Blinn-Phong's max(n.h, 0) has zeros in every chunk.
            if scratch and _fits(x, y):
                return np.power(x, y, out=x)
            return np.power(x, y)
        return self._pow_general(x, y)

    def _plain_exponent(self, y: np.ndarray) -> bool:
        """Whether y is lane-invariant, small, positive and finite; remembered per array
        object (a uniform or memoized exponent is the same object in every chunk of a call,
        and values are never changed in place), since the tests cost more than a small
        chunk's pow."""
        hit = self._exponents.get(id(y))
        if hit is not None and hit[0] is y:
            return hit[1]
        ok = y.shape[-1:] == (1,) and y.size <= 16 and bool(np.all(y > 0)) and \
            bool(np.all(np.isfinite(y)))
        if len(self._exponents) > 256:
            self._exponents.clear()
        self._exponents[id(y)] = (y, ok)  # the entry keeps y alive, so its id stays its own
        return ok

    def pow32(self, x, y):
        """float32 d3d pow that stays off np.power's slow paths (results below 2^-126, a zero
        base: up to ~200 ns per element on some libms, against ~10 ns otherwise)."""
        x = np.asarray(x, np.float32)
        y = np.asarray(y, np.float32)
        if y.shape[-1] == 1 and y.size <= 16:
            bounds = self._pow_bounds(y)
            if bounds is not None and x.size and bool(x.min() >= 0) and \
                    bool(np.all(x.max() < bounds[1])):
                # A lane-invariant positive exponent (Blinn-Phong's m, a spot power) and a
                # non-negative base: lanes below `lo` have x^y < 2^-126 and flush to 0, so
                # the base is clamped to `lo` (never a subnormal result or a zero base) and
                # those lanes are zeroed.  Three passes; every other lane is np.power's.
                lo = bounds[0]
                r = np.maximum(x, lo)
                np.power(r, y, out=r)
                r *= x >= lo
                return r
        return self._pow_exact(None, x, y, None)

    def _pow_bounds(self, y: np.ndarray):
        """(lo, overflow bound) for positive finite exponents y, cached: lo is the least
        float32 x with np.power(x, y) >= 2^-126 (float32 powf is monotonic in x), found from
        2^(-126 / y) a few ULP either way."""
        key = (y.shape, y.tobytes())
        hit = self._bounds_cache.get(key)
        if hit is None:
            if not (np.all(y > 0) and np.all(np.isfinite(y))):
                hit = False
            else:
                y64 = y.astype(np.float64)
                lo = np.maximum(np.exp2(-126.0 / y64).astype(np.float32), _FLT_MIN)
                with np.errstate(all="ignore"):
                    for _ in range(64):  # down while the value below still reaches 2^-126
                        below = np.maximum(np.nextafter(lo, np.float32(0)), _FLT_MIN)
                        step = (np.power(below, y) >= _FLT_MIN) & (below < lo)
                        if not step.any():
                            break
                        lo = np.where(step, below, lo)
                    for _ in range(64):  # up while lo itself falls short
                        short = np.power(lo, y) < _FLT_MIN
                        if not short.any():
                            break
                        lo = np.where(short, np.nextafter(lo, np.float32(np.inf)), lo)
                    hi = np.exp2(125.0 / y64).astype(np.float32)  # inf for y < 1: no bound
                hit = (lo.astype(np.float32), hi)
            if len(self._bounds_cache) > 256:
                self._bounds_cache.clear()
            self._bounds_cache[key] = hit
        return hit or None

    def _pow_exact(self, r, x, y, where):
        """d3d pow in float64 for the lanes `where` of r (all lanes when None), flushed to
        float32; r is a fresh array of the broadcast shape and is updated in place."""
        shape = np.broadcast_shapes(np.shape(x), np.shape(y))
        xb = np.broadcast_to(x, shape)
        yb = np.broadcast_to(y, shape)
        if where is not None:
            where = np.nonzero(np.broadcast_to(where, shape))  # one scan; few lanes
            xb, yb = xb[where], yb[where]
        v = self._pow_general(xb.astype(np.float64), yb.astype(np.float64)).astype(np.float32)
        v = np.where(np.abs(v) < _FLT_MIN, np.float32(0), v)
        if where is None:
            return v
        r[where] = v
        return r

    @staticmethod
    def _pow_general(x, y):
        """d3d pow: np.power for x > 0, except NaN where y * log2(x) is 0 * inf (x = 1 with
        y = +-inf or NaN, x = inf with y = 0: C's pow gives 1); 0^y is 0, inf or NaN (y = 0);
        x < 0 or NaN: NaN.  The cases of the intrinsic table's `pow` (docs/semantics.md)."""
        x = np.asarray(x)
        y = np.asarray(y)
        pos = x > 0
        r = np.power(x if pos.all() else np.where(pos, x, 1).astype(x.dtype), y)
        nan, inf = np.array(np.nan, r.dtype), np.array(np.inf, r.dtype)
        # (A lane-invariant finite non-zero exponent, the common case, rules both out cheaply.)
        if not (y.size <= 16 and bool(np.all(np.isfinite(y) & (y != 0)))):
            zero_times_inf = ((x == 1) & ~np.isfinite(y)) | (np.isinf(x) & (y == 0))
            if zero_times_inf.any():
                r = np.where(zero_times_inf, nan, r)
        if pos.all():
            return r
        at_zero = np.where(y > 0, 0, np.where(y < 0, inf, nan))
        fill = np.where(x == 0, at_zero, nan)
        return np.where(pos, r, fill).astype(r.dtype)

    @staticmethod
    def transpose(m):
        return np.swapaxes(m, 0, 1)

    def determinant(self, m):
        n = m.shape[0]
        if n == 1:
            return m[0, 0]
        if n == 2:
            return m[0, 0] * m[1, 1] - m[0, 1] * m[1, 0]
        # Laplace expansion along row 0; 3x3 and 4x4 only, so the recursion is shallow.
        total = None
        for c in range(n):
            minor = np.delete(np.delete(m, 0, axis=0), c, axis=1)
            term = m[0, c] * self.determinant(minor)
            total = term if total is None else (total - term if c % 2 else total + term)
        return total

    def mul(self, a, b):
        """The matrix products HLSL mul keeps (lanes last): vector * matrix, matrix * vector,
        matrix * matrix.  (intrinsic_resolve turns the scalar and vector-vector forms into
        `*` and `dot`.)"""
        ra, rb = np.ndim(a) - 1, np.ndim(b) - 1
        if ra == 1:  # row vector times matrix: sum_r a[r] * M[r, :]
            r = a[0] * b[0]
            for k in range(1, b.shape[0]):
                r = r + a[k] * b[k]
            return r
        if rb == 1:  # matrix times column vector: M[r, :] . v
            return np.stack([self.dot(a[i], b) for i in range(a.shape[0])])
        rows = [np.stack([self.dot(a[i], b[:, j]) for j in range(b.shape[1])])
                for i in range(a.shape[0])]
        return np.stack(rows)


try:  # NumPy 2: numpy._core; 1.x: numpy.core (the same function np.einsum ends in)
    from numpy._core.multiarray import c_einsum as _c_einsum
except ImportError:  # pragma: no cover -- older NumPy
    try:
        from numpy.core.multiarray import c_einsum as _c_einsum
    except ImportError:
        def _c_einsum(subscripts, *operands):
            return np.einsum(subscripts, *operands)

_ALIVE = "#alive"  # the memo's list of key objects kept alive (not an int or tuple key)
_MEMO_LIMIT = 1 << 14  # entries per call; beyond it values are recomputed (still correct)


def _one_lane(v) -> bool:
    if isinstance(v, dict):
        return all(_one_lane(x) for x in v.values())
    if isinstance(v, (list, tuple)):
        return all(_one_lane(x) for x in v)
    if v is None:
        return True
    shape = np.shape(v)
    return bool(shape) and shape[-1] == 1


def lanes_last(x: np.ndarray) -> np.ndarray:
    """(N, *shape) -> (*shape, N)."""
    return np.moveaxis(x, 0, -1)
