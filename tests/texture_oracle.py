"""An independent scalar float64 oracle for texture sampling, written from the D3D11.3 spec.

One sample at a time, in plain Python (math, loops, Python ints), following the spec's
pseudocode section by section -- ReduceRange (7.18.6), float -> fixed (3.2.4.1, round to
nearest even), point / linear sample addressing (7.18.7, 7.18.8), texture address processing
(7.18.9, with C's truncating `%`), border colour (7.18.9.1), mip selection (7.18.10), LOD
(7.18.11), cube edges and corners (7.18.12), sample_c (22.4.19), gather4 (22.4.2) and ld
(22.4.6).  It imports nothing from hlslc.texture but the Texture container (to read decoded
texels) and the format's decode of single values, so that the vectorized code is judged by a
second, separately written reading of the same text.
"""

from __future__ import annotations

import math


def c_mod(a: int, n: int) -> int:
    """C's %: the sign follows the dividend."""
    r = abs(a) % n
    return -r if a < 0 else r


def reduce_range(u: float, mode: str) -> float:
    if mode == "WRAP":
        return u - math.floor(u)
    if mode == "MIRROR":
        h = u / 2.0
        return (h - math.trunc(h)) * 2.0
    return -10.0 if u <= -10.0 else (10.0 if u >= 10.0 else u)


def to_fixed(x: float, frac_bits: int, int_bits: int | None = None) -> int:
    if math.isnan(x):
        return 0
    if int_bits is not None:
        lo = -(2.0 ** (int_bits - 1))
        hi = 2.0 ** (int_bits - 1) - 2.0 ** (-frac_bits)
        if x >= hi:
            return int(hi * 2 ** frac_bits)
        if x <= lo:
            return int(lo * 2 ** frac_bits)
    return round(x * 2 ** frac_bits)  # Python's round: to nearest even


def apply_address(t: int, n: int, mode: str) -> tuple[int, bool]:
    """7.18.9's pseudocode; returns (address, use border colour)."""
    if 0 <= t <= n - 1:
        return t, False
    if mode == "WRAP":
        t = c_mod(t, n)
        if t < 0:
            t += n
        return t, False
    if mode == "MIRROR":
        if t < 0:
            t = -t - 1
        flip = (t // n) & 1
        t = c_mod(t, n)
        if flip:
            t = n - t - 1
        return t, False
    if mode == "CLAMP":
        return max(0, min(t, n - 1)), False
    if mode == "MIRROR_ONCE":
        if t < 0:
            t = -t - 1
        return max(0, min(t, n - 1)), False
    return 0, True  # BORDER


def texel(tex, level, layer, x, y, z):
    return [float(v) for v in tex.values(level)[layer, z, y, x]]


def border(tex, desc):
    lo, hi = tex.format.value_range
    out = [0.0, 0.0, 0.0, 1.0]
    for c in range(tex.format.components):
        out[c] = min(max(desc.BorderColor[c], lo), hi)
    return out


def compare(func: str, ref: float, t: float) -> float:
    ok = {"NEVER": False, "LESS": ref < t, "EQUAL": ref == t, "LESS_EQUAL": ref <= t,
          "GREATER": ref > t, "NOT_EQUAL": ref != t, "GREATER_EQUAL": ref >= t,
          "ALWAYS": True}[func]
    return 1.0 if ok else 0.0


# --- cube faces ------------------------------------------------------------------------------

def cube_select(x, y, z):
    """(face, s, t): the major axis with precedence Z, Y, X on ties (7.18.7), then the face
    table: +X (-z, -y), -X (z, -y), +Y (x, z), -Y (x, -z), +Z (x, -y), -Z (-x, -y)."""
    ax, ay, az = abs(x), abs(y), abs(z)
    if az >= ay and az >= ax:
        face, ma, sc, tc = (4, az, x, -y) if z >= 0 else (5, az, -x, -y)
    elif ay >= ax:
        face, ma, sc, tc = (2, ay, x, z) if y >= 0 else (3, ay, x, -z)
    else:
        face, ma, sc, tc = (0, ax, -z, -y) if x >= 0 else (1, ax, z, -y)
    return face, (sc / ma + 1.0) / 2.0, (tc / ma + 1.0) / 2.0


def face_point(face, sc, tc):
    """The 3D point with major coordinate +-1 on `face` at face coordinates (sc, tc)."""
    if face == 0:
        return 1.0, -tc, -sc
    if face == 1:
        return -1.0, -tc, sc
    if face == 2:
        return sc, 1.0, tc
    if face == 3:
        return sc, -1.0, -tc
    if face == 4:
        return sc, -tc, 1.0
    return -sc, -tc, -1.0


def cube_tap(face, i, j, n):
    """A tap of a bilinear footprint: on the face, spilled to the neighbour, or None at a
    corner (7.18.12)."""
    out_i, out_j = not 0 <= i < n, not 0 <= j < n
    if out_i and out_j:
        return None
    if not (out_i or out_j):
        return face, i, j
    p = face_point(face, (2 * i + 1) / n - 1.0, (2 * j + 1) / n - 1.0)
    f2, s2, t2 = cube_select(*p)
    return f2, min(n - 1, max(0, math.floor(s2 * n))), min(n - 1, max(0, math.floor(t2 * n)))


# --- filtering at one level ------------------------------------------------------------------

def filter_level(tex, desc, level, loc, layer, linear, ref=None, channel=None):
    w, h, d = tex.size(level)
    if tex.kind == "cube":
        face, s, t = cube_select(*loc)
        n = w
        if not linear:
            i = min(n - 1, max(0, to_fixed(s * n, 8) >> 8))
            j = min(n - 1, max(0, to_fixed(t * n, 8) >> 8))
            v = texel(tex, level, face + 6 * layer, i, j, 0)
            return compare(desc.ComparisonFunc, ref, v[0]) if ref is not None else v
        fs, ft = to_fixed(s * n - 0.5, 8), to_fixed(t * n - 0.5, 8)
        i0, j0 = fs >> 8, ft >> 8
        wi, wj = (fs & 255) / 256.0, (ft & 255) / 256.0
        taps = []
        for jj, wy in ((j0, 1 - wj), (j0 + 1, wj)):
            for ii, wx in ((i0, 1 - wi), (i0 + 1, wi)):
                taps.append((cube_tap(face, ii, jj, n), wx * wy))
        missing = [wt for tap, wt in taps if tap is None]
        extra = sum(missing) / 3.0
        acc = 0.0 if ref is not None else [0.0] * 4
        for tap, wt in taps:
            if tap is None:
                continue
            f2, i2, j2 = tap
            v = texel(tex, level, f2 + 6 * layer, i2, j2, 0)
            if ref is not None:
                acc += (wt + extra) * compare(desc.ComparisonFunc, ref, v[0])
            else:
                acc = [a + (wt + extra) * b for a, b in zip(acc, v, strict=True)]
        return acc
    sizes = (w, h, d)
    axes = []
    for a in range(tex.dims):
        u = reduce_range(loc[a], desc.address[a])
        if linear:
            fx = to_fixed(u * sizes[a] - 0.5, 8)
            t0, wc = fx >> 8, (fx & 255) / 256.0
            axes.append([(t0, 1.0 - wc), (t0 + 1, wc)])
        else:
            axes.append([(to_fixed(u * sizes[a], 8) >> 8, 1.0)])
    while len(axes) < 3:
        axes.append([(0, 1.0)])
    acc = 0.0 if ref is not None else [0.0] * 4
    for tz, wz in axes[2]:
        for ty, wy in axes[1]:
            for tx, wx in axes[0]:
                coords, use_border = [], False
                for a, t in enumerate((tx, ty, tz)):
                    if a < tex.dims:
                        t, b = apply_address(t, sizes[a], desc.address[a])
                        use_border |= b
                    coords.append(t)
                v = border(tex, desc) if use_border else \
                    texel(tex, level, layer, coords[0], coords[1], coords[2])
                wt = wx * wy * wz
                if ref is not None:
                    acc += wt * compare(desc.ComparisonFunc, ref, v[0])
                else:
                    acc = [a_ + wt * b for a_, b in zip(acc, v, strict=True)]
    return acc


# --- a whole sample ----------------------------------------------------------------------------

def clamp_lod(desc, lod, bias=0.0):
    biased = lod + desc.MipLODBias + bias
    mn = desc.MaxLOD if math.isnan(biased) else min(desc.MaxLOD, biased)
    return max(desc.MinLOD, mn)


def sample_at_lod(tex, desc, coords, lod, ref=None):
    """Sample with an already clamped LOD; coords: location (+ array slice)."""
    k = 3 if tex.kind == "cube" else tex.dims
    loc = list(coords[:k])
    layer = 0
    if tex.array:
        r = coords[k]
        layer = int(round(r))  # round half to even
        layer = max(0, min(layer, tex.layers - 1))
    magnify = lod <= 0.0
    linear = desc.mag_linear if magnify else desc.min_linear
    fx = to_fixed(lod, 8, 8)
    top = tex.levels - 1
    if desc.mip_linear:
        lo, wc = fx >> 8, (fx & 255) / 256.0
        picks = [(min(max(lo, 0), top), 1.0 - wc), (min(max(lo + 1, 0), top), wc)]
    else:
        picks = [(min(max((fx + 128) >> 8, 0), top), 1.0)]
    acc = 0.0 if ref is not None else [0.0] * 4
    for level, wt in picks:
        if wt == 0.0:
            continue
        v = filter_level(tex, desc, level, loc, layer, linear, ref)
        if ref is not None:
            acc += wt * v
        else:
            acc = [a + wt * b for a, b in zip(acc, v, strict=True)]
    return acc


def lod_from_grad(tex, coords, dx, dy):
    w, h, d = tex.size(0)
    if tex.kind == "cube":
        x, y, z = coords[:3]
        ax, ay, az = abs(x), abs(y), abs(z)
        # the face's (sc, tc, major) as linear functions of (x, y, z): quotient rule
        if az >= ay and az >= ax:
            comp = (lambda v: (v[0], -v[1], v[2])) if z >= 0 else (lambda v: (-v[0], -v[1], -v[2]))
        elif ay >= ax:
            comp = (lambda v: (v[0], v[2], v[1])) if y >= 0 else (lambda v: (v[0], -v[2], -v[1]))
        else:
            comp = (lambda v: (-v[2], -v[1], v[0])) if x >= 0 else (lambda v: (v[2], -v[1], -v[0]))
        sc, tc, ma = comp(coords[:3])
        lengths = []
        for g in (dx, dy):
            gs, gt, gm = comp(g)
            du = (ma * gs - sc * gm) / (ma * ma) * 0.5 * w
            dv = (ma * gt - tc * gm) / (ma * ma) * 0.5 * w
            lengths.append(math.hypot(du, dv))
    else:
        size = (w, h, d)
        lengths = [math.sqrt(sum((g[a] * size[a]) ** 2 for a in range(tex.dims)))
                   for g in (dx, dy)]
    m = max(lengths)
    return -math.inf if m == 0.0 else math.log2(m)


def gather(tex, desc, coords, channel=0, ref=None):
    k = 3 if tex.kind == "cube" else 2
    w, h, _ = tex.size(0)
    layer = max(0, min(int(round(coords[k])), tex.layers - 1)) if tex.array else 0
    if tex.kind == "cube":
        face, s, t = cube_select(*coords[:3])
        n = w
        i0, j0 = to_fixed(s * n - 0.5, 8) >> 8, to_fixed(t * n - 0.5, 8) >> 8
        order = [(i0, j0 + 1), (i0 + 1, j0 + 1), (i0 + 1, j0), (i0, j0)]
        vals = []
        for ii, jj in order:
            tap = cube_tap(face, ii, jj, n)
            if tap is None:
                vals.append(None)
                continue
            v = texel(tex, 0, tap[0] + 6 * layer, tap[1], tap[2], 0)
            vals.append(compare(desc.ComparisonFunc, ref, v[0]) if ref is not None
                        else v[channel])
        real = [v for v in vals if v is not None]
        return [sum(real) / 3.0 if v is None else v for v in vals]
    us = [reduce_range(coords[a], desc.address[a]) for a in range(2)]
    i0 = to_fixed(us[0] * w - 0.5, 8) >> 8
    j0 = to_fixed(us[1] * h - 0.5, 8) >> 8
    out = []
    for ii, jj in [(i0, j0 + 1), (i0 + 1, j0 + 1), (i0 + 1, j0), (i0, j0)]:
        x, bx = apply_address(ii, w, desc.address[0])
        y, by = apply_address(jj, h, desc.address[1])
        v = border(tex, desc) if bx or by else texel(tex, 0, layer, x, y, 0)
        out.append(compare(desc.ComparisonFunc, ref, v[0]) if ref is not None else v[channel])
    return out


def load(tex, coords, mip):
    comps = tex.format.components
    missing = [0.0, 0.0, 0.0, 1.0]
    zero = [0.0 if c < comps else missing[c] for c in range(4)]
    if not 0 <= mip < tex.levels:
        return zero
    w, h, d = tex.size(mip)
    xyz = list(coords[:tex.dims]) + [0] * (3 - tex.dims)
    layer = coords[tex.dims] if tex.array else 0
    if any(not 0 <= c < s for c, s in zip(xyz, (w, h, d), strict=True)) or \
            not 0 <= layer < tex.codes[0].shape[0]:
        return zero
    return texel(tex, mip, layer, xyz[0], xyz[1], xyz[2])
