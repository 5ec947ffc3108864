"""The NumPy sampling reference: Sample, SampleLevel, SampleBias, SampleGrad, SampleCmp,
SampleCmpLevelZero, Gather, Load and GetDimensions, vectorized over lanes.

Stage: runtime library (textures).  Written from the D3D11.3 functional specification:

1. LOD (7.18.11).  SampleLevel gives it; SampleGrad (and Sample / SampleBias, whose
   derivatives the caller takes over 2x2 lane quads) give ddx / ddy of the coordinates, scaled
   by the level-0 size (a cube's by size / 2 after the spec's projection onto the major face),
   and LOD = log2(max(|ddx|, |ddy|)) -- the isotropic formula, without the optional
   Heckbert ellipse transform (the spec allows approximating it; OpenGL uses the same formula).
   Then biased = LOD + MipLODBias (+ the SampleBias argument) and clamped =
   max(MinLOD, min(MaxLOD, biased)) with NaN-free min/max.
2. Magnification when clamped <= 0 (decided after the clamp, as FL11 requires), else
   minification: they choose point or linear filtering within a level.
3. Mip selection (7.18.10) on the LOD in 8.8 fixed point: MIP_POINT takes floor(LOD + 0.5),
   MIP_LINEAR floor(LOD) and floor(LOD) + 1 with weight frac(LOD), clamped to the levels.
4. Within a level (7.18.7-7.18.9): coordinates are range-reduced, scaled by the level's size
   (minus 0.5 for linear), snapped to 8 fractional bits; taps are floor and floor + 1 with
   weights frac and 1 - frac (multiples of 1/256); each tap's address goes through the address
   mode, BORDER taps read BorderColor clamped to the format's range (7.18.9.1).  Array slices
   are round-to-nearest-even and clamped (22.4.15).  Cube maps pick the face once per sample;
   taps off a face spill to the adjacent face, and a corner's missing tap gives a third of its
   weight to each of the three real ones (7.18.12, the reference behaviour).
5. SampleCmp (22.4.19): the reference is quantized to the format, each tap becomes
   1 if (reference OP texel.R) else 0, and those are filtered: PCF.
6. MINIMUM_/MAXIMUM_ filters (D3D11.2 min/max filtering): the same footprint -- both mip
   levels of a MIP_LINEAR sample, every tap of a linear one -- but the component-wise min
   (max) of the texels that have a non-zero weight replaces the weighted sum.

ANISOTROPIC filters are evaluated as MIN_MAG_MIP_LINEAR with the isotropic LOD: a documented
deviation (the spec's anisotropic LOD uses the minor axis; GL drivers filter along the major
one).  Results are float64 (or the `dtype` asked for); coordinates are scaled in `dtype`.

Invariants: no per-lane Python loop -- lanes are split only by mip level (at most ~15 groups);
point sampling returns one texel exactly; a filtered result lies within its taps' range.
"""

from __future__ import annotations

import numpy as np

from hlslc.texture.address import (
    CUBE_TABLE,
    LOD_FRAC_BITS,
    LOD_INT_BITS,
    address,
    cube_face,
    cube_neighbor,
    reduce_range,
    split_fixed,
    to_fixed,
)
from hlslc.texture.formats import quantize
from hlslc.texture.sampler import SamplerDesc
from hlslc.texture.texture import Texture

COMPARE = {
    "NEVER": lambda r, t: np.zeros(np.broadcast(r, t).shape, bool),
    "LESS": np.less, "EQUAL": np.equal, "LESS_EQUAL": np.less_equal, "GREATER": np.greater,
    "NOT_EQUAL": np.not_equal, "GREATER_EQUAL": np.greater_equal,
    "ALWAYS": lambda r, t: np.ones(np.broadcast(r, t).shape, bool),
}


class SampleError(ValueError):
    """A sample call the texture cannot serve (wrong coordinates, integer format, ...)."""


# --- public entry points ---------------------------------------------------------------------

def sample(tex: Texture, sampler: SamplerDesc, coords, *, lod=None, bias=None, ddx=None,
           ddy=None, offset=None, compare=None, dtype=np.float64) -> np.ndarray:
    """One Sample* call over N lanes.  coords: (N, k) -- k = dims (+1 for the array slice),
    a cube takes a direction (x, y, z).  Exactly one of: `lod` (SampleLevel), ddx and ddy
    (SampleGrad; Sample / SampleBias pass quad derivatives), or `lod=0` for *LevelZero.
    `compare` (N,) makes it SampleCmp.  Returns (N, 4), or (N,) for a comparison."""
    if tex.format.integer:
        raise SampleError(f"{tex.format.name} is an integer format: use Load (D3D does not "
                          "filter UINT/SINT textures)")
    loc, layer = _split(tex, coords, dtype)
    n = loc.shape[0]
    if lod is not None:
        base = np.broadcast_to(np.asarray(lod, np.float64), (n,))
    elif ddx is not None and ddy is not None:
        base = lod_from_gradients(tex, loc, np.asarray(ddx, np.float64),
                                  np.asarray(ddy, np.float64))
    else:
        raise SampleError("a Sample needs an LOD or derivatives (ddx, ddy)")
    biased = base + sampler.MipLODBias
    if bias is not None:
        biased = biased + np.asarray(bias, np.float64)
    clamped = np.fmax(sampler.MinLOD, np.fmin(sampler.MaxLOD, biased))
    return filter_at_lod(tex, sampler, loc, layer, clamped, offset=offset, compare=compare,
                         dtype=dtype)


def filter_at_lod(tex: Texture, sampler: SamplerDesc, loc, layer, lod, *, offset=None,
                  compare=None, dtype=np.float64) -> np.ndarray:
    """Steps 2-5 for lanes whose clamped LOD is known."""
    n = loc.shape[0]
    lod = np.broadcast_to(np.asarray(lod, np.float64), (n,))
    magnify = lod <= 0
    linear = np.where(magnify, sampler.mag_linear, sampler.min_linear)
    fx = to_fixed(lod, LOD_FRAC_BITS, LOD_INT_BITS)
    top = tex.levels - 1
    if sampler.mip_linear:
        lo, w_hi = split_fixed(fx, LOD_FRAC_BITS)
        level_a, level_b = np.clip(lo, 0, top), np.clip(lo + 1, 0, top)
    else:
        level_a = np.clip((fx + (1 << (LOD_FRAC_BITS - 1))) >> LOD_FRAC_BITS, 0, top)
        level_b, w_hi = level_a, np.zeros(n)
    ref = None
    if compare is not None:
        ref = quantize(tex.format, np.broadcast_to(np.asarray(compare, np.float64), (n,)))
    red = sampler.reduction
    if red is not None:  # MINIMUM_/MAXIMUM_: the extreme texel of the whole footprint
        out = np.full((n, 4), np.inf if red == "min" else -np.inf)
    else:
        out = np.zeros((n,) if ref is not None else (n, 4), np.float64)
    for level, weight in ((level_a, 1.0 - w_hi), (level_b, w_hi)):
        for k in np.unique(level):
            sel = (level == k) & (weight > 0)
            if not sel.any():
                continue
            for lin in (False, True):
                part = sel & (linear == lin)
                if part.any():
                    val = filter_level(tex, sampler, int(k), loc[part], layer[part], lin,
                                       None if offset is None else _rows(offset, part),
                                       None if ref is None else ref[part])
                    if red is not None:
                        pick = np.minimum if red == "min" else np.maximum
                        out[part] = pick(out[part], val)
                        continue
                    w = weight[part] if ref is not None else weight[part][:, None]
                    out[part] += w * val
    return out.astype(dtype)


def gather(tex: Texture, sampler: SamplerDesc, coords, *, channel: int = 0, offset=None,
           compare=None, dtype=np.float64) -> np.ndarray:
    """Gather (GatherRed by default; GatherCmp with `compare`): the 4 texels a bilinear
    filter at level 0 would use, as (N, 4) in the order (u0, v1), (u1, v1), (u1, v0), (u0, v0)
    (22.4.2)."""
    loc, layer = _split(tex, coords, dtype)
    ref = None if compare is None else quantize(
        tex.format, np.broadcast_to(np.asarray(compare, np.float64), (loc.shape[0],)))
    taps, _ = _linear_taps(tex, sampler, 0, loc, layer, offset)
    vals = _fetch(tex, sampler, 0, taps, channel, ref)  # (4, N): order 00, 10, 01, 11
    if tex.kind == "cube":  # a corner's missing texel is the average of the other three
        missing = taps["corner"]
        avg = (vals.sum(axis=0) - np.where(missing, vals, 0).sum(axis=0)) / 3.0
        vals = np.where(missing, avg[None, :], vals)
    order = (2, 3, 1, 0)  # (i0, j1), (i1, j1), (i1, j0), (i0, j0)
    return np.stack([vals[k] for k in order], axis=1).astype(dtype)


def load(tex: Texture, coords, mip=0, *, offset=None) -> np.ndarray:
    """Load (ld, 22.4.6): integer texel coordinates (N, dims [+1 slice]) at mip `mip`; any
    coordinate, slice or mip out of range reads 0 in the format's components and the
    defaults (0, 0, 0, 1) in the others.  Returns (N, 4) float64, or int64 for UINT/SINT."""
    if tex.kind == "cube":
        raise SampleError("Load is not defined on TextureCube (22.4.6)")
    c = np.asarray(coords).astype(np.int64)
    if c.ndim == 1:
        c = c[:, None]
    n = c.shape[0]
    need = tex.dims + (1 if tex.array else 0)
    if c.shape[1] != need:
        raise SampleError(f"Load on this texture takes {need} integer coordinate(s)")
    mip = np.broadcast_to(np.asarray(mip).astype(np.int64), (n,))
    xyz = c[:, :tex.dims].copy()
    if offset is not None:
        xyz += np.asarray(offset).astype(np.int64).reshape(-1, tex.dims)
    layer = c[:, tex.dims] if tex.array else np.zeros(n, np.int64)
    defaults = np.zeros(4, np.int64 if tex.format.integer else np.float64)
    defaults[tex.format.components:] = 0
    if tex.format.components < 4:
        defaults[3] = 1
    out = np.tile(defaults, (n, 1))
    for k in np.unique(mip):
        if not 0 <= k < tex.levels:
            continue
        sel = mip == k
        w, h, d = tex.size(int(k))
        full = np.zeros((int(sel.sum()), 3), np.int64)
        full[:, :tex.dims] = xyz[sel]
        ok = np.all((full >= 0) & (full < np.array([w, h, d])), axis=1)
        ok &= (layer[sel] >= 0) & (layer[sel] < tex.codes[0].shape[0])
        vals = tex.values(int(k))
        got = vals[np.where(ok, layer[sel], 0), np.where(ok, full[:, 2], 0),
                   np.where(ok, full[:, 1], 0), np.where(ok, full[:, 0], 0)]
        out[sel] = np.where(ok[:, None], got, defaults)
    return out


def get_dimensions(tex: Texture, mip: int = 0) -> dict[str, int]:
    """GetDimensions (resinfo, 22.4.14): width, height, depth or array elements, and the number
    of levels; sizes are 0 when `mip` is out of range (the level count is still given)."""
    ok = 0 <= mip < tex.levels
    w, h, d = tex.size(mip) if ok else (0, 0, 0)
    out = {"width": w}
    if tex.dims >= 2 or tex.kind == "cube":
        out["height"] = h
    if tex.kind == "3d":
        out["depth"] = d
    if tex.array:
        out["elements"] = tex.layers if ok else 0
    out["levels"] = tex.levels
    return out


# --- LOD ---------------------------------------------------------------------------------------

def lod_from_gradients(tex: Texture, loc: np.ndarray, ddx: np.ndarray, ddy: np.ndarray
                       ) -> np.ndarray:
    """The isotropic LOD of 7.18.11 from coordinate derivatives (N, dims) (a cube's: (N, 3))."""
    w, h, d = tex.size(0)
    dx = ddx.reshape(loc.shape[0], -1)[:, :loc.shape[1]]
    dy = ddy.reshape(loc.shape[0], -1)[:, :loc.shape[1]]
    if tex.kind == "cube":
        dx, dy = _cube_derivatives(loc, dx, dy)
        scale = np.array([0.5 * w, 0.5 * w])
    else:
        scale = np.array([w, h, d][:tex.dims], np.float64)
    lx = np.sqrt(np.sum((dx * scale) ** 2, axis=1))
    ly = np.sqrt(np.sum((dy * scale) ** 2, axis=1))
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.log2(np.fmax(lx, ly))


def _cube_derivatives(loc, dx, dy):
    """Derivatives of the major face's (sc, tc) / |major| (7.18.11's cube transform; the
    derivative of |major| carries the major component's sign, the quotient rule's)."""
    face, _, _, ma, sc, tc = cube_face(loc[:, 0], loc[:, 1], loc[:, 2])
    out = []
    for d in (dx, dy):
        dsc, dtc = _face_components(face, d)
        major = np.take_along_axis(d, (face // 2)[:, None], axis=1)[:, 0]
        dma = np.where(face % 2 == 1, -major, major)
        with np.errstate(divide="ignore", invalid="ignore"):
            out.append(np.stack([(ma * dsc - sc * dma) / (ma * ma),
                                 (ma * dtc - tc * dma) / (ma * ma)], axis=1))
    return out[0], out[1]


def _face_components(face, d):
    """(sc, tc) components of derivative vectors d (N, 3) under each lane's face table."""
    sc = np.zeros(d.shape[0])
    tc = np.zeros(d.shape[0])
    for f, (sa, ss, ta, ts) in enumerate(CUBE_TABLE):
        sel = face == f
        sc = np.where(sel, ss * d[:, sa], sc)
        tc = np.where(sel, ts * d[:, ta], tc)
    return sc, tc


# --- one level ---------------------------------------------------------------------------------

def filter_level(tex: Texture, sampler: SamplerDesc, level: int, loc, layer, linear: bool,
                 offset=None, ref=None) -> np.ndarray:
    """Point or linear filtering of lanes at one mip level: (M, 4), or (M,) with `ref`."""
    if linear:
        taps, weights = _linear_taps(tex, sampler, level, loc, layer, offset)
    else:
        taps, weights = _point_taps(tex, sampler, level, loc, layer, offset)
    vals = _fetch(tex, sampler, level, taps, None if ref is None else 0, ref)
    if sampler.reduction is not None:
        # D3D11.2 min/max filtering: the component-wise min (max) of the texels the filter
        # would weight, those of zero weight left out (a linear tap exactly on a texel centre)
        live = (weights > 0)[..., None]
        if sampler.reduction == "min":
            return np.min(np.where(live, vals, np.inf), axis=0)
        return np.max(np.where(live, vals, -np.inf), axis=0)
    if ref is not None:
        return np.sum(weights * vals, axis=0)
    return np.sum(weights[..., None] * vals, axis=0)


def _axis_taps(u, n: int, linear: bool, off):
    """Integer texel addresses and weights along one axis: ([t], [1]) or ([t0, t1], ...)."""
    if linear:
        base, frac = split_fixed(to_fixed(u * n - 0.5))
        base = base + off
        return [base, base + 1], [1.0 - frac, frac]
    base, _ = split_fixed(to_fixed(u * n))
    return [base + off], [np.ones(u.shape)]


def _point_taps(tex, sampler, level, loc, layer, offset):
    return _taps(tex, sampler, level, loc, layer, offset, linear=False)


def _linear_taps(tex, sampler, level, loc, layer, offset):
    return _taps(tex, sampler, level, loc, layer, offset, linear=True)


def _taps(tex, sampler, level, loc, layer, offset, linear):
    """Every tap of the footprint: a dict of index arrays (taps, M) and weights (taps, M)."""
    m = loc.shape[0]
    w, h, d = tex.size(level)
    if tex.kind == "cube":
        face, s, t, *_ = cube_face(loc[:, 0], loc[:, 1], loc[:, 2])
        n = w
        si, sw = _axis_taps(np.clip(s, 0.0, 1.0), n, linear, 0)
        ti, tw = _axis_taps(np.clip(t, 0.0, 1.0), n, linear, 0)
        fs, xs, ys, weights, corner = [], [], [], [], []
        for jj, wj in zip(ti, tw, strict=True):
            for ii, wi in zip(si, sw, strict=True):
                if not linear:
                    ii, jj = np.clip(ii, 0, n - 1), np.clip(jj, 0, n - 1)
                both = ((ii < 0) | (ii >= n)) & ((jj < 0) | (jj >= n))
                f2, i2, j2 = cube_neighbor(face, ii, jj, n)
                fs.append(f2)
                xs.append(i2)
                ys.append(j2)
                weights.append(wi * wj)
                corner.append(both)
        weights = np.array(weights)
        corner = np.array(corner)
        if linear:
            # 7.18.12: the missing corner texel's weight is split evenly among the other 3.
            lost = np.sum(np.where(corner, weights, 0.0), axis=0)
            weights = np.where(corner, 0.0, weights + lost / 3.0)
        cube = np.clip(layer, 0, tex.layers - 1) * 6
        return {"layer": np.array(fs) + cube, "x": np.array(xs), "y": np.array(ys),
                "z": np.zeros_like(np.array(xs)), "border": np.zeros(corner.shape, bool),
                "corner": corner}, weights
    sizes = (w, h, d)
    offs = np.zeros((m, 3), np.int64)
    if offset is not None:
        offs[:, :tex.dims] = np.asarray(offset, np.int64).reshape(m, -1)[:, :tex.dims]
    per_axis = []
    for a in range(tex.dims):
        u = reduce_range(loc[:, a], sampler.address[a])
        idx, wts = _axis_taps(u, sizes[a], linear, offs[:, a])
        per_axis.append([(address(t, sizes[a], sampler.address[a]), wt)
                         for t, wt in zip(idx, wts, strict=True)])
    while len(per_axis) < 3:
        per_axis.append([((np.zeros(m, np.int64), np.zeros(m, bool)), np.ones(m))])
    xs, ys, zs, bs, weights = [], [], [], [], []
    for (zi, zb), zw in per_axis[2]:
        for (yi, yb), yw in per_axis[1]:
            for (xi, xb), xw in per_axis[0]:
                xs.append(xi)
                ys.append(yi)
                zs.append(zi)
                bs.append(xb | yb | zb)
                weights.append(xw * yw * zw)
    lay = np.clip(layer, 0, tex.layers - 1)
    taps = {"layer": np.broadcast_to(lay, (len(xs), m)), "x": np.array(xs), "y": np.array(ys),
            "z": np.array(zs), "border": np.array(bs)}
    return taps, np.array(weights)


def _fetch(tex, sampler, level, taps, channel, ref):
    """Texel values at the taps: (taps, M, 4), or (taps, M) for one channel or a comparison."""
    vals = tex.values(level)[taps["layer"], taps["z"], taps["y"], taps["x"]]
    border = border_color(tex, sampler)
    vals = np.where(taps["border"][..., None], border, vals)
    if ref is not None:
        return COMPARE[sampler.ComparisonFunc](ref[None, :], vals[..., 0]).astype(np.float64)
    if channel is not None:
        return vals[..., channel]
    return vals


def border_color(tex: Texture, sampler: SamplerDesc) -> np.ndarray:
    """BorderColor as the filter sees it (7.18.9.1): the format's components clamped to its
    range, the defaults (0, 0, 0, 1) for the others."""
    lo, hi = tex.format.value_range
    c = np.clip(np.array(sampler.BorderColor, np.float64), lo, hi)
    c[tex.format.components:3] = 0.0
    if tex.format.components < 4:
        c[3] = 1.0
    return c


# --- coordinates -------------------------------------------------------------------------------

def _split(tex: Texture, coords, dtype):
    c = np.asarray(coords, dtype=dtype)
    if c.ndim == 1:
        c = c[:, None]
    k = 3 if tex.kind == "cube" else tex.dims
    need = k + (1 if tex.array else 0)
    if c.shape[1] != need:
        what = "a direction (x, y, z)" if tex.kind == "cube" else f"{k} coordinate(s)"
        raise SampleError(f"sampling this {tex.kind}{' array' if tex.array else ''} texture "
                          f"takes {what}{' and an array slice' if tex.array else ''}")
    loc = c[:, :k].astype(np.float64) if dtype != np.float64 else c[:, :k]
    if tex.array:
        layer = np.rint(c[:, k].astype(np.float64))  # round to nearest even (22.4.15)
        hi = tex.layers - 1
        with np.errstate(invalid="ignore"):
            layer = np.clip(np.nan_to_num(layer, nan=0.0), 0, hi).astype(np.int64)
    else:
        layer = np.zeros(c.shape[0], np.int64)
    if dtype != np.float64:  # scale in the evaluation precision, as a GPU would
        loc = loc.astype(dtype).astype(np.float64)
    return loc, layer


def _rows(offset, sel):
    off = np.asarray(offset)
    if off.ndim <= 1:
        return np.broadcast_to(off.reshape(1, -1), (int(sel.sum()), off.size))
    return off[sel]
