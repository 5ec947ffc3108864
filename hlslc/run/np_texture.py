"""Textures, samplers and pixel-quad derivatives for the NumPy runtime (`rt.Sample`, `rt.ddx`).

Stage: runtime (NumPy execution).  `TextureMethods` is mixed into `hlslc.run.np_rt.Runtime`:
emitted code calls `rt.Sample(t, s, coord[, offset])` and the other resource methods of the IR
contract (`hlslc.ir.intrinsics.RESOURCE_METHODS`) with `t` a `BoundTexture` and `s` a
`SamplerDesc` from the evaluator's `g`, and every value lanes-last (`(components, *lanes)`);
the sampling itself is `hlslc.texture.sample`, the D3D11.3 reference.

Derivatives (ddx, ddy and their _coarse/_fine forms, and the implicit LOD of Sample,
SampleBias and SampleCmp) need the lanes to be pixels of 2x2 quads.  The lane order is
**quad-major**: lanes 4q .. 4q+3 are the quad's top-left, top-right, bottom-left and
bottom-right pixels (`quad_order(width, height)` gives that permutation of an image's pixels,
row-major, top row first as in D3D's pixel coordinates).  Then, per quad:

* ddx_coarse = TR - TL and ddy_coarse = BL - TL for all four pixels (ddx / ddy are the coarse
  forms, as D3D's deriv_rtx / deriv_rty default);
* ddx_fine = the pixel's row difference (TR - TL on the top row, BR - BL on the bottom one);
  ddy_fine = the pixel's column difference (BL - TL left, BR - TR right).

An evaluation whose lanes are not quads (`Runtime.quads` False, the default) raises
`QuadError` from the first derivative of a per-lane value, naming what is needed; a
lane-invariant value has derivative 0 in any case.

Invariants: results have the evaluation dtype (int32 / uint32 for integer elements) and the
lane shape of the coordinates; nothing here loops over lanes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hlslc.run.np_buffers import (  # noqa: F401 -- BufferMethods etc. re-exported
    _NO_RW,
    BoundBuffer,
    BufferMethods,
    _Unbound,
    bind_buffer,
    declared_buffers,
    written_buffers,
)
from hlslc.texture import sample as S
from hlslc.texture.sampler import SamplerDesc
from hlslc.texture.texture import Texture

_KIND = {"1D": "1d", "2D": "2d", "3D": "3d", "Cube": "cube"}


class QuadError(RuntimeError):
    """A derivative was needed but the lanes are not 2x2 pixel quads."""


@dataclass(frozen=True)
class BoundTexture:
    """A Texture bound to an HLSL texture variable: the element's component count and kind
    say how much of the (N, 4) sample reaches the shader."""

    name: str
    texture: Texture  # sample 0's texels for a multisample texture
    components: int  # 1 for a scalar element
    kind: str  # 'f', 'i' or 'u'
    multisample: MultisampleTexture | None = None


@dataclass(frozen=True)
class _PerLane:
    """Elements of an array of textures or samplers selected by a per-lane index."""

    items: tuple
    index: np.ndarray  # (L,) int64, every value a valid element


@dataclass(frozen=True)
class MultisampleTexture:
    """The texels of a Texture2DMS[Array]: one single-level 2D (array) Texture per sample
    index, all of one size and format (D3D fixes neither the sample positions nor how a
    resolve combines them; Load reads one sample exactly, so that is all that is kept)."""

    samples: tuple  # Texture per sample index

    def __post_init__(self) -> None:
        if not self.samples:
            raise ValueError("a multisample texture needs at least one sample")
        first = self.samples[0]
        for k, tex in enumerate(self.samples):
            if (tex.kind, tex.array, tex.levels) != ("2d", first.array, 1) or \
                    tex.codes[0].shape != first.codes[0].shape or tex.format != first.format:
                raise ValueError(f"sample {k} is not a single-level 2D texture of sample 0's "
                                 "size and format")

    @property
    def texture(self) -> Texture:  # what a BoundTexture's checks and TextureSize read
        return self.samples[0]


def bind_texture(name: str, t, texture) -> BoundTexture:
    """Check that `texture` fits the IR type `t` (hlslc.ir.types.Texture) of variable `name`;
    a Texture2DMS takes a MultisampleTexture."""
    from hlslc.ir.types import Scalar, scalar_of

    if t.writable:
        raise ValueError(f"'{name}' ({t.hlsl}): {_NO_RW}")

    if t.multisample != isinstance(texture, MultisampleTexture):
        raise ValueError(f"texture '{name}' is declared {t.hlsl}: give "
                         + ("its samples as 'NAME.sample0', 'NAME.sample1', ..."
                            if t.multisample else "mip levels, not multisample data"))
    ms = texture if t.multisample else None
    if ms is not None:
        texture = ms.texture
    want = _KIND[t.shape]
    if texture.kind != want or texture.array != t.arrayed:
        have = f"{texture.kind}{' array' if texture.array else ''}"
        raise ValueError(f"texture '{name}' is declared {t.hlsl} but the data given is a "
                         f"{have} texture")
    elem = t.element
    kind = scalar_of(elem).kind.value[0]  # 'float' -> 'f', 'int' -> 'i', 'uint' -> 'u'
    if (kind in "iu") != texture.format.integer:
        need = "an integer" if kind in "iu" else "a float"
        raise ValueError(f"texture '{name}' ({t.hlsl}) needs {need} format; "
                         f"{texture.format.name} is not")
    comps = 1 if isinstance(elem, Scalar) else elem.size
    return BoundTexture(name, texture, comps, kind, ms)


def quad_order(width: int, height: int) -> np.ndarray:
    """The permutation taking an image's pixels (row-major, row 0 on top) to quad-major lane
    order; width and height must be even.  lanes = pixels[quad_order(w, h)]."""
    if width % 2 or height % 2:
        raise ValueError(f"a {width}x{height} image does not split into 2x2 quads")
    qy, qx = np.meshgrid(np.arange(height // 2), np.arange(width // 2), indexing="ij")
    base = (2 * qy * width + 2 * qx).reshape(-1)
    return (base[:, None] + np.array([0, 1, width, width + 1])[None, :]).reshape(-1)


class TextureMethods:
    """The resource methods and derivatives of `Runtime` (see the module docstring); buffer
    reads come from `hlslc.run.np_buffers.BufferMethods`, mixed in with it."""

    quads = False  # set by the evaluator when the lanes are 2x2 pixel quads (quad-major)

    # -- derivatives over quads --

    def _quad(self, x, what: str):
        x = np.asarray(x)
        if x.shape[-1] == 1:
            return None  # lane-invariant: derivative 0
        if not self.quads:
            raise QuadError(f"{what} needs the lanes to be 2x2 pixel quads (quad-major: "
                            "top-left, top-right, bottom-left, bottom-right); evaluate with "
                            "--quads (or quads=True) on lanes from a rendered image")
        if x.shape[-1] % 4:
            raise QuadError(f"{what}: {x.shape[-1]} lanes is not a whole number of 2x2 quads")
        return x.reshape(x.shape[:-1] + (x.shape[-1] // 4, 4))

    def ddx_coarse(self, x, what: str = "ddx"):
        q = self._quad(x, what)
        if q is None:
            return np.zeros_like(np.asarray(x))
        return np.repeat((q[..., 1] - q[..., 0])[..., None], 4, axis=-1).reshape(np.shape(x))

    def ddy_coarse(self, x, what: str = "ddy"):
        q = self._quad(x, what)
        if q is None:
            return np.zeros_like(np.asarray(x))
        return np.repeat((q[..., 2] - q[..., 0])[..., None], 4, axis=-1).reshape(np.shape(x))

    def ddx_fine(self, x):
        q = self._quad(x, "ddx_fine")
        if q is None:
            return np.zeros_like(np.asarray(x))
        top, bottom = q[..., 1] - q[..., 0], q[..., 3] - q[..., 2]
        return np.stack([top, top, bottom, bottom], axis=-1).reshape(np.shape(x))

    def ddy_fine(self, x):
        q = self._quad(x, "ddy_fine")
        if q is None:
            return np.zeros_like(np.asarray(x))
        left, right = q[..., 2] - q[..., 0], q[..., 3] - q[..., 1]
        return np.stack([left, right, left, right], axis=-1).reshape(np.shape(x))

    def ddx(self, x):
        return self.ddx_coarse(x)

    def ddy(self, x):
        return self.ddy_coarse(x)

    # -- lanes-last <-> rows --

    def _rows(self, t: BoundTexture, coord, size: int):
        """(N, size) rows of a lanes-last coordinate, and its lane shape (a scalar value has
        no component axis)."""
        c = np.asarray(coord)
        if size == 1:
            c = c.reshape((1,) + c.shape)
        lanes = c.shape[1:]
        return c.reshape(size, -1).T.astype(np.float64), lanes

    def _out(self, t: BoundTexture, res: np.ndarray, lanes):
        """(N, 4) samples -> the element's lanes-last value."""
        res = res.T.reshape((4,) + tuple(lanes))
        dtype = self.F if t.kind == "f" else np.dtype(np.int32 if t.kind == "i" else np.uint32)
        if t.components == 1:
            return res[0].astype(dtype)
        return res[:t.components].astype(dtype)

    @staticmethod
    def _shape(t: BoundTexture):
        tex = t.texture
        return (3 if tex.kind == "cube" else tex.dims), (1 if tex.array else 0)

    @staticmethod
    def _offset(offset, n, k):
        """A texel offset -- lanes-last, lane-invariant or (inside a loop the front end
        unrolls only for GLSL) per lane -- as (n, k) rows."""
        if offset is None:
            return None
        o = np.asarray(offset).astype(np.int64).reshape(k, -1)
        return np.broadcast_to(o, (k, n)).T

    def _grads(self, t, coord, what: str = "Sample"):
        k, _ = self._shape(t)
        c = np.asarray(coord)
        spatial = c if k + self._shape(t)[1] == 1 else c[:k]
        why = f"{what} (its LOD comes from derivatives of the coordinate)"
        dx = self.ddx_coarse(spatial, why)
        dy = self.ddy_coarse(spatial, why)
        rows_x, _ = self._rows(t, dx, k)
        rows_y, _ = self._rows(t, dy, k)
        return rows_x, rows_y

    def _sample(self, t, s, coord, offset, **kw):
        if not isinstance(s, SamplerDesc):
            raise ValueError("a sampler operand is not bound to a sampler state")
        k, a = self._shape(t)
        rows, lanes = self._rows(t, coord, k + a)
        res = S.sample(t.texture, s, rows, offset=self._offset(offset, rows.shape[0],
                                                               t.texture.dims),
                       dtype=self.F.type, **kw)
        if "compare" in kw:
            return res.reshape(lanes).astype(self.F)
        return self._out(t, res, lanes)

    def _lane_values(self, x, lanes):
        return None if x is None else np.broadcast_to(
            np.asarray(x, np.float64), tuple(lanes)).reshape(-1)

    # -- arrays of textures and samplers indexed per lane --

    def res_at(self, items, i):
        """items[i] for an array of textures or samplers: the element for a lane-invariant
        index, else a per-lane selection that the methods below split lanes by."""
        idx = np.asarray(i).astype(np.int64)
        flat = idx.reshape(-1)
        bad = (flat < 0) | (flat >= len(items))
        if bad.any():
            raise ValueError(f"resource array index {int(flat[bad][0])} is out of range "
                             f"(the array has {len(items)} elements)")
        if idx.ndim == 0 or idx.shape[-1] == 1:
            return items[int(flat[0])]
        if idx.ndim != 1:
            raise ValueError("a texture array indexed per lane inside a batched loop is not "
                             "supported by the NumPy backend")
        return _PerLane(tuple(items), idx)

    def _split(self, method: str, t, s, args: tuple):
        """Run `method` once per distinct (texture, sampler) the lanes select; `args` are
        lanes-last values (or None), each taken at the lanes of its group."""
        sel_t = t.index if isinstance(t, _PerLane) else None
        sel_s = s.index if isinstance(s, _PerLane) else None
        n = (sel_t if sel_t is not None else sel_s).shape[-1]
        key = np.zeros(n, np.int64) if sel_t is None else sel_t.copy()
        if sel_s is not None:
            key = key * 1024 + sel_s
        out = None
        for k in np.unique(key):
            lanes = key == k
            tk = t.items[int(k // 1024 if sel_s is not None else k)] if sel_t is not None else t
            sk = s.items[int(k % 1024 if sel_t is not None else k)] if sel_s is not None else s
            sub = [None if a is None else (a[..., lanes] if np.shape(a)[-1:] == (n,) else a)
                   for a in args]
            part = getattr(self, method)(tk, sk, *sub)
            if out is None:
                out = np.zeros(np.shape(part)[:-1] + (n,), np.asarray(part).dtype)
            out[..., lanes] = part
        return out

    def _quad_grads(self, t, coord, what):
        """ddx, ddy of a coordinate, lanes-last, taken on all lanes (before any split)."""
        item = t.items[0] if isinstance(t, _PerLane) else t
        k, a = self._shape(item)
        c = np.asarray(coord)
        spatial = c if k + a == 1 else c[:k]
        why = f"{what} (its LOD comes from derivatives of the coordinate)"
        return self.ddx_coarse(spatial, why), self.ddy_coarse(spatial, why)

    # -- the resource methods of the IR contract --

    def Sample(self, t, s, coord, offset=None):
        if isinstance(t, _PerLane) or isinstance(s, _PerLane):
            dx, dy = self._quad_grads(t, coord, "Sample")
            return self._split("SampleGrad", t, s, (coord, dx, dy, offset))
        dx, dy = self._grads(t, coord)
        return self._sample(t, s, coord, offset, ddx=dx, ddy=dy)

    def SampleBias(self, t, s, coord, bias, offset=None):
        if isinstance(t, _PerLane) or isinstance(s, _PerLane):
            dx, dy = self._quad_grads(t, coord, "SampleBias")
            return self._split("_grad_bias", t, s, (coord, dx, dy, bias, offset))
        dx, dy = self._grads(t, coord, "SampleBias")
        k, a = self._shape(t)
        _, lanes = self._rows(t, coord, k + a)
        return self._sample(t, s, coord, offset, ddx=dx, ddy=dy,
                            bias=self._lane_values(bias, lanes))

    def _grad_with(self, key, t, s, coord, ddx, ddy, value, offset):
        # Quad gradients given explicitly plus one per-lane operand (`bias` or `compare`).
        k, a = self._shape(t)
        _, lanes = self._rows(t, coord, k + a)
        rows_x, _ = self._rows(t, ddx, k)
        rows_y, _ = self._rows(t, ddy, k)
        n = int(np.prod(lanes))
        return self._sample(t, s, coord, offset, ddx=np.broadcast_to(rows_x, (n, k)),
                            ddy=np.broadcast_to(rows_y, (n, k)),
                            **{key: self._lane_values(value, lanes)})

    def _grad_bias(self, t, s, coord, ddx, ddy, bias, offset=None):
        return self._grad_with("bias", t, s, coord, ddx, ddy, bias, offset)

    def _grad_cmp(self, t, s, coord, ddx, ddy, ref, offset=None):
        return self._grad_with("compare", t, s, coord, ddx, ddy, ref, offset)

    def SampleLevel(self, t, s, coord, lod, offset=None):
        if isinstance(t, _PerLane) or isinstance(s, _PerLane):
            return self._split("SampleLevel", t, s, (coord, lod, offset))
        k, a = self._shape(t)
        _, lanes = self._rows(t, coord, k + a)
        return self._sample(t, s, coord, offset, lod=self._lane_values(lod, lanes))

    def SampleGrad(self, t, s, coord, ddx, ddy, offset=None):
        if isinstance(t, _PerLane) or isinstance(s, _PerLane):
            return self._split("SampleGrad", t, s, (coord, ddx, ddy, offset))
        k, a = self._shape(t)
        _, lanes = self._rows(t, coord, k + a)
        n = int(np.prod(lanes))
        gx = np.broadcast_to(np.asarray(ddx, np.float64).reshape(k, -1), (k, n)).T
        gy = np.broadcast_to(np.asarray(ddy, np.float64).reshape(k, -1), (k, n)).T
        return self._sample(t, s, coord, offset, ddx=gx, ddy=gy)

    def SampleCmp(self, t, s, coord, ref, offset=None):
        if isinstance(t, _PerLane) or isinstance(s, _PerLane):
            dx, dy = self._quad_grads(t, coord, "SampleCmp")
            return self._split("_grad_cmp", t, s, (coord, dx, dy, ref, offset))
        dx, dy = self._grads(t, coord, "SampleCmp")
        k, a = self._shape(t)
        _, lanes = self._rows(t, coord, k + a)
        return self._sample(t, s, coord, offset, ddx=dx, ddy=dy,
                            compare=self._lane_values(ref, lanes))

    def SampleCmpLevelZero(self, t, s, coord, ref, offset=None):
        if isinstance(t, _PerLane) or isinstance(s, _PerLane):
            return self._split("SampleCmpLevelZero", t, s, (coord, ref, offset))
        k, a = self._shape(t)
        _, lanes = self._rows(t, coord, k + a)
        return self._sample(t, s, coord, offset, lod=np.zeros(int(np.prod(lanes))),
                            compare=self._lane_values(ref, lanes))

    def Gather(self, t, s, coord, offset=None, channel=0, ref=None):
        if isinstance(t, _PerLane) or isinstance(s, _PerLane):
            return self._split("_gather_args", t, s, (coord, offset, ref, channel))
        k, a = self._shape(t)
        rows, lanes = self._rows(t, coord, k + a)
        compare = None if ref is None else self._lane_values(ref, lanes)
        res = S.gather(t.texture, s, rows, channel=channel, compare=compare,
                       offset=self._offset(offset, rows.shape[0], t.texture.dims))
        dtype = self.F if t.kind == "f" or ref is not None else \
            np.dtype(np.int32 if t.kind == "i" else np.uint32)
        return res.T.reshape((4,) + tuple(lanes)).astype(dtype)

    def _gather_args(self, t, s, coord, offset, ref, channel):
        return self.Gather(t, s, coord, offset, channel=int(channel), ref=ref)

    def GatherGreen(self, t, s, coord, offset=None):
        return self.Gather(t, s, coord, offset, channel=1)

    def GatherBlue(self, t, s, coord, offset=None):
        return self.Gather(t, s, coord, offset, channel=2)

    def GatherAlpha(self, t, s, coord, offset=None):
        return self.Gather(t, s, coord, offset, channel=3)

    def GatherCmp(self, t, s, coord, ref, offset=None):
        """The 4 comparison results (22.4.3 gather4_c), in Gather's order."""
        return self.Gather(t, s, coord, offset, ref=ref)

    def CalculateLevelOfDetailUnclamped(self, t, s, coord):
        """The LOD from the quad derivatives (7.18.11), before bias and clamps."""
        k, a = self._shape(t)
        rows, lanes = self._rows(t, coord, k + a)
        dx, dy = self._grads(t, coord, "CalculateLevelOfDetail")
        lod = S.lod_from_gradients(t.texture, rows[:, :k], dx, dy)
        return lod.reshape(lanes).astype(self.F)

    def CalculateLevelOfDetail(self, t, s, coord):
        """That LOD + MipLODBias, clamped to [MinLOD, MaxLOD] and to the levels present."""
        lod = self.CalculateLevelOfDetailUnclamped(t, s, coord).astype(np.float64)
        lod = np.fmax(s.MinLOD, np.fmin(s.MaxLOD, lod + s.MipLODBias))
        return np.clip(lod, 0.0, t.texture.levels - 1).astype(self.F)

    def Load(self, t, coord, offset=None):
        if isinstance(t, _PerLane):
            return self._split("_load2", t, None, (coord, offset))
        tex = t.texture
        c = np.asarray(coord)
        size = tex.dims + (1 if tex.array else 0) + 1
        c = c.reshape((size, -1))
        lanes = np.shape(coord)[1:] if np.ndim(coord) > 1 else np.shape(coord)
        rows = c.T.astype(np.int64)
        res = S.load(tex, rows[:, :-1], rows[:, -1],
                     offset=self._offset(offset, rows.shape[0], tex.dims))
        return self._out(t, np.asarray(res, np.float64), lanes)

    def _load2(self, t, _s, coord, offset=None):
        return self.Load(t, coord, offset)

    def LoadMS(self, t, coord, sample, offset=None):
        """Texture2DMS[Array].Load(coord, sample[, offset]) (22.4.7 ld2dms): one sample's texel,
        exact; a sample index outside [0, count) or a texel out of range reads 0."""
        if isinstance(t, _PerLane):
            return self._split("_load_ms", t, None, (coord, sample, offset))
        ms = t.multisample
        tex = t.texture
        size = 2 + (1 if tex.array else 0)
        c = np.asarray(coord).reshape((size, -1))
        lanes = np.shape(coord)[1:]
        rows = c.T.astype(np.int64)
        which = np.broadcast_to(np.asarray(sample).astype(np.int64).reshape(-1),
                                (rows.shape[0],))
        res = np.zeros((rows.shape[0], 4), np.float64)  # out-of-range sample: all zero
        off = self._offset(offset, rows.shape[0], 2)
        for k in np.unique(which):
            if not 0 <= k < len(ms.samples):
                continue
            sel = which == k
            res[sel] = S.load(ms.samples[int(k)], rows[sel], np.zeros(int(sel.sum()), np.int64),
                              offset=None if off is None else off[sel])
        return self._out(t, res, lanes)

    def _load_ms(self, t, _s, coord, sample, offset=None):
        return self.LoadMS(t, coord, sample, offset)

    @staticmethod
    def TextureSamples(t):
        return np.array([len(t.multisample.samples) if t.multisample else 1], np.uint32)

    def TextureSize(self, t, lod=None):
        tex = t.texture
        lv = np.asarray([0] if lod is None else lod).astype(np.int64)  # MS/RW: no mip operand
        flat = lv.reshape(-1)
        count = len([k for k in S.get_dimensions(tex, 0) if k != "levels"])
        out = np.zeros((count, flat.size), np.uint32)
        for m in np.unique(flat):  # one entry per distinct mip level, not per lane
            d = S.get_dimensions(tex, int(m))
            out[:, flat == m] = np.array([v for k, v in d.items() if k != "levels"],
                                         np.uint32)[:, None]
        out = out.reshape((count,) + lv.shape)
        return out[0] if count == 1 else out

    def TextureLevels(self, t):
        return np.array([t.texture.levels], np.uint32)


def bind_resources(module, given) -> dict:
    """The `g` entries of a module's resources from `given` ({HLSL name: Texture or
    SamplerDesc, or a list of them for an array}).  A texture the module declares but `given`
    lacks is an error when the shader samples it; an unbound sampler reads D3D's default
    sampler state (as an unbound D3D11 sampler slot does)."""
    from hlslc.ir.types import Array, Sampler
    from hlslc.ir.types import Texture as TextureType

    given = dict(given or {})
    out: dict = {}
    for res in getattr(module, "resources", ()):
        name, t = res.var.name, res.var.type
        count = t.length if isinstance(t, Array) else None
        base = t.element if isinstance(t, Array) else t
        value = given.pop(name, None)
        if isinstance(base, Sampler):
            if value is None:
                value = SamplerDesc(Filter="COMPARISON_MIN_MAG_MIP_LINEAR") \
                    if base.comparison else SamplerDesc()
            items = value if isinstance(value, list) else [value] * (count or 1)
            for v in items:
                if not isinstance(v, SamplerDesc):
                    raise ValueError(f"sampler '{name}' must be given a SamplerDesc")
            out[name] = items if count else items[0]
        elif isinstance(base, TextureType):
            if value is None:
                out[name] = _Unbound(name, base)
                continue
            if base.multisample and not count and isinstance(value, (list, tuple)) and \
                    all(isinstance(v, Texture) for v in value):
                value = MultisampleTexture(tuple(value))  # [sample 0, sample 1, ...]
            items = value if isinstance(value, list) else [value]
            if count and len(items) != count:
                raise ValueError(f"texture array '{name}' has {count} elements; "
                                 f"{len(items)} texture(s) given")
            bound = [v if isinstance(v, BoundTexture) else bind_texture(name, base, v)
                     for v in items]
            out[name] = bound if count else bound[0]
        else:  # a buffer
            if value is None:
                out[name] = _Unbound(name, base)
                continue
            items = value if isinstance(value, list) else [value]
            bound = [v if isinstance(v, BoundBuffer) else bind_buffer(name, base, v)
                     for v in items]
            out[name] = bound if count else bound[0]
    if given:
        raise ValueError(f"no texture or sampler named '{sorted(given)[0]}' in the shader")
    return out


# --- resources from files (hlslc eval, conformance cases) --------------------------------------

_DEFAULT_FORMATS = {("u1", 1): "R8_UNORM", ("u1", 2): "R8G8_UNORM", ("u1", 4): "R8G8B8A8_UNORM",
                    ("i1", 1): "R8_SNORM", ("i1", 2): "R8G8_SNORM", ("i1", 4): "R8G8B8A8_SNORM",
                    ("f2", 1): "R16_FLOAT", ("f2", 2): "R16G16_FLOAT",
                    ("f2", 4): "R16G16B16A16_FLOAT", ("f4", 1): "R32_FLOAT",
                    ("f4", 2): "R32G32_FLOAT", ("f4", 4): "R32G32B32A32_FLOAT",
                    ("u4", 1): "R32_UINT", ("i4", 1): "R32_SINT", ("u4", 4): "R32G32B32A32_UINT",
                    ("i4", 4): "R32G32B32A32_SINT"}


def declared_textures(module) -> dict:
    """{HLSL name: IR Texture type} of the module's texture resources (arrays: element)."""
    from hlslc.ir.types import Array
    from hlslc.ir.types import Texture as TextureType

    out = {}
    for res in getattr(module, "resources", ()):
        t = res.var.type
        base = t.element if isinstance(t, Array) else t
        if isinstance(base, TextureType):
            out[res.var.name] = base
    return out


def texture_from_levels(name: str, t, levels: list, fmt: str | None = None) -> Texture:
    """A Texture for variable `name` of IR type `t` from per-mip arrays (the layout of
    hlslc.texture.texture); the format is `fmt` or follows the dtype and component count."""
    from hlslc.texture.formats import lookup

    kind = _KIND[t.shape]
    if fmt is None:
        a = np.asarray(levels[0])
        spatial = {"1d": 1, "2d": 2, "3d": 3, "cube": 3}[kind] + (1 if t.arrayed else 0)
        comps = a.shape[-1] if a.ndim == spatial + 1 else 1
        code = "f4" if a.dtype == np.float64 else a.dtype.str[1:]
        fmt = _DEFAULT_FORMATS.get((code, comps))
        if fmt is None:
            raise ValueError(f"texture '{name}': no default format for {comps}-component "
                             f"{a.dtype} texels; give '{name}.format' (a DXGI name such as "
                             "R8G8B8A8_UNORM)")
        if code == "f4" and a.dtype == np.float64:
            levels = [np.asarray(lv, np.float32) for lv in levels]
    try:
        return Texture.from_levels(kind, lookup(fmt), levels, array=t.arrayed, name=name)
    except (KeyError, ValueError) as exc:
        raise ValueError(f"texture '{name}': {exc.args[0] if exc.args else exc}") from None


def split_texture_inputs(module, arrays: dict) -> tuple[dict, dict]:
    """(lane inputs, {name: Texture}) from an inputs mapping in which a texture NAME of the
    module is given as arrays 'NAME.mip0', 'NAME.mip1', ... and an optional 'NAME.format'."""
    import re

    declared = declared_textures(module)
    levels: dict[str, dict[int, np.ndarray]] = {}
    formats: dict[str, str] = {}
    samples: dict[str, dict[int, np.ndarray]] = {}
    rest = {}
    for key, value in arrays.items():
        m = re.fullmatch(r"(.+)\.(mip(\d+)|sample(\d+)|format)", key)
        if m and m.group(1) in declared:
            if m.group(2) == "format":
                formats[m.group(1)] = str(np.asarray(value).reshape(-1)[0])
            elif m.group(4) is not None:
                samples.setdefault(m.group(1), {})[int(m.group(4))] = value
            else:
                levels.setdefault(m.group(1), {})[int(m.group(3))] = value
        else:
            rest[key] = value
    textures = {}
    for name, by_level in levels.items():
        if sorted(by_level) != list(range(len(by_level))):
            raise ValueError(f"texture '{name}': mip levels must be mip0, mip1, ... without "
                             f"gaps (given: {', '.join(f'mip{k}' for k in sorted(by_level))})")
        textures[name] = texture_from_levels(name, declared[name],
                                             [by_level[k] for k in range(len(by_level))],
                                             formats.get(name))
    for name, by_sample in samples.items():
        t = declared[name]
        if not t.multisample:
            raise ValueError(f"texture '{name}' ({t.hlsl}) is not multisampled: give "
                             f"'{name}.mip0', ..., not '{name}.sample0'")
        if name in levels:
            raise ValueError(f"texture '{name}': give samples or mip levels, not both")
        if sorted(by_sample) != list(range(len(by_sample))):
            raise ValueError(f"texture '{name}': samples must be sample0, sample1, ... without "
                             "gaps")
        from hlslc.ir.types import texture as texture_type

        flat = texture_type(t.shape, t.element, t.arrayed)
        try:
            textures[name] = MultisampleTexture(tuple(
                texture_from_levels(name, flat, [by_sample[k]], formats.get(name))
                for k in range(len(by_sample))))
        except ValueError as exc:
            raise ValueError(f"texture '{name}': {exc}") from None
    for name, t in declared.items():
        if t.multisample and name in levels:
            raise ValueError(f"texture '{name}' is {t.hlsl}: give its samples as "
                             f"'{name}.sample0', '{name}.sample1', ... (not mip levels)")
    for name in formats:
        if name not in levels and name not in samples:
            raise ValueError(f"'{name}.format' given without '{name}.mip0'")
    return rest, textures


def texture_from_image(name: str, t, path: str, fmt: str | None = None) -> Texture:
    """A 2D texture with its full mip chain (box-filtered) from an image file: PNG and the
    other 8-bit formats through Pillow (default R8G8B8A8_UNORM), OpenEXR files (.exr) through
    the OpenEXR package (default R32G32B32A32_FLOAT)."""
    if _KIND[t.shape] != "2d" or t.arrayed:
        raise ValueError(f"texture '{name}' is {t.hlsl}: an image file gives a Texture2D")
    if path.lower().endswith(".exr"):
        return _texture_from_exr(name, path, fmt or "R32G32B32A32_FLOAT")
    fmt = fmt or "R8G8B8A8_UNORM"
    try:
        from PIL import Image
    except ImportError:
        raise ValueError("reading image files needs Pillow (pip install pillow)") from None
    try:
        with Image.open(path) as im:
            rgba = np.asarray(im.convert("RGBA"), dtype=np.uint8)
    except (OSError, ValueError) as exc:
        raise ValueError(f"cannot read image '{path}' for texture '{name}': {exc}") from None
    from hlslc.texture.formats import lookup

    try:
        f = lookup(fmt)
    except KeyError as exc:
        raise ValueError(exc.args[0]) from None
    if f.components != 4 or f.bits != 8 or f.kind not in ("unorm", "srgb"):
        raise ValueError(f"an image file gives 8-bit RGBA texels: use R8G8B8A8_UNORM or "
                         f"R8G8B8A8_UNORM_SRGB, not {f.name}")
    return Texture.with_mips("2d", f, rgba, name=name)


_EXR_FORMATS = {"R32G32B32A32_FLOAT": np.float32, "R16G16B16A16_FLOAT": np.float16,
                "R32_FLOAT": np.float32, "R16_FLOAT": np.float16}


def _texture_from_exr(name: str, path: str, fmt: str) -> Texture:
    """An EXR image's R, G, B, A channels (a luminance-only file's Y in R, G and B; absent
    channels read 0, alpha 1, as a D3D format's missing components do), row 0 = the top
    scanline of the data window (EXR's and D3D's v = 0), stored as `fmt` -- float32 keeps
    EXR's half and float pixels exactly, float16 rounds float pixels to nearest even."""
    from hlslc.texture.formats import lookup

    dtype = _EXR_FORMATS.get(fmt)
    if dtype is None:
        raise ValueError(f"an EXR file gives float texels: use one of "
                         f"{', '.join(_EXR_FORMATS)}, not {fmt}")
    try:
        import OpenEXR
    except ImportError:
        raise ValueError("reading EXR files needs the OpenEXR package (pip install openexr, or "
                         "hlslc's [exr] extra)") from None
    try:
        channels = {k: np.asarray(v.pixels)
                    for k, v in OpenEXR.File(path, separate_channels=True).channels().items()}
    except (OSError, RuntimeError, ValueError) as exc:
        raise ValueError(f"cannot read EXR image '{path}' for texture '{name}': {exc}") from None
    if "R" not in channels and "Y" in channels:
        channels.update(R=channels["Y"], G=channels["Y"], B=channels["Y"])
    if not any(c in channels for c in "RGBA"):
        raise ValueError(f"EXR image '{path}' has no R, G, B, A or Y channel (channels: "
                         f"{', '.join(sorted(channels)) or 'none'})")
    shape = next(iter(channels.values())).shape
    planes = [channels.get(c, np.full(shape, 1.0 if c == "A" else 0.0)).astype(np.float64)
              for c in "RGBA"]
    f = lookup(fmt)
    texels = np.stack(planes[:f.components], axis=-1).astype(dtype)
    return Texture.with_mips("2d", f, texels, name=name)


