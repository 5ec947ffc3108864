"""Texel addressing: range reduction, fixed-point snapping, address modes and cube faces.

Stage: runtime library (textures), vectorized over lanes (axis 0).  Every rule is the D3D11.3
functional specification's:

* `reduce_range(u, mode)` -- 7.18.6: WRAP keeps frac(u); MIRROR keeps signedFrac(u / 2) * 2;
  CLAMP, BORDER and MIRROR_ONCE clamp u to [-10, 10].
* `to_fixed(x, 8)` -- 3.2.4.1: the reference float -> fixed conversion, round to nearest
  even of x * 2^8, NaN -> 0.  Texel coordinates use 8 fractional bits
  (D3D11_SUBTEXEL_FRACTIONAL_BIT_COUNT) and the LOD uses 8.8 (D3D11_MIP_LOD_*_BIT_COUNT).  The
  spec asks for *at least* 16 integer bits of texel address; we keep 47 (int64), so no
  coordinate a float32 can hold after range reduction saturates.
* `address(t, n, mode)` -- 7.18.9: the integer texel address t mapped into [0, n - 1] by WRAP,
  MIRROR, CLAMP or MIRROR_ONCE, or flagged for the border colour by BORDER.
* `cube_face(x, y, z)` -- 7.18.7: the face of the major axis (ties: Z, then Y, then X) and the
  face coordinates (s, t) in [0, 1], with the per-face table of the cube coordinate space
  (5.3.8; the same table OpenGL's cube maps use: +X: (-z, -y), -X: (z, -y), +Y: (x, z),
  -Y: (x, -z), +Z: (x, -y), -Z: (-x, -y), each over |major|).
* `cube_neighbor(face, i, j, n)` -- 7.18.12: a bilinear tap that falls off a face by one texel
  is taken from the adjacent face ("spill over by one texel row/column"), found by pointing
  from the cube's centre through the tap's centre on the face's plane and re-selecting the face.

Invariants: functions take and return NumPy arrays of one lane axis; integer results are
int64; nothing here loops over lanes.
"""

from __future__ import annotations

import numpy as np

FRAC_BITS = 8  # D3D11_SUBTEXEL_FRACTIONAL_BIT_COUNT
LOD_FRAC_BITS = 8  # D3D11_MIP_LOD_FRACTIONAL_BIT_COUNT
LOD_INT_BITS = 8  # D3D11_MIP_LOD_RANGE_BIT_COUNT
RANGE_REDUCTION = 10.0  # D3D11_COMMONSHADER_TEXCOORD_RANGE_REDUCTION_MAX
_FIXED_LIMIT = float(2 ** 46)


def reduce_range(u: np.ndarray, mode: str) -> np.ndarray:
    if mode == "WRAP":
        return u - np.floor(u)
    if mode == "MIRROR":
        half = u / 2
        return (half - np.trunc(half)) * 2
    return np.clip(u, -RANGE_REDUCTION, RANGE_REDUCTION)


def to_fixed(x: np.ndarray, frac_bits: int = FRAC_BITS, int_bits: int | None = None
             ) -> np.ndarray:
    """x as a fixed-point integer with `frac_bits` fraction bits (round to nearest even),
    saturated to the i.f range when `int_bits` is given (3.2.4.1)."""
    x = np.asarray(x, dtype=np.float64)
    if int_bits is None:
        lo, hi = -_FIXED_LIMIT, _FIXED_LIMIT
    else:
        lo, hi = -2.0 ** (int_bits - 1), 2.0 ** (int_bits - 1) - 2.0 ** -frac_bits
    with np.errstate(invalid="ignore"):
        x = np.clip(np.nan_to_num(x, nan=0.0, posinf=hi, neginf=lo), lo, hi)
    return np.rint(x * 2.0 ** frac_bits).astype(np.int64)


def split_fixed(fx: np.ndarray, frac_bits: int = FRAC_BITS) -> tuple[np.ndarray, np.ndarray]:
    """(integer part (floor), fraction as a float in [0, 1)) of a fixed-point number."""
    return fx >> frac_bits, (fx & ((1 << frac_bits) - 1)) / float(1 << frac_bits)


def address(t: np.ndarray, n: int, mode: str) -> tuple[np.ndarray, np.ndarray]:
    """(texel index in [0, n - 1], uses-border-colour mask) for integer addresses t."""
    border = np.zeros(t.shape, bool)
    if mode == "WRAP":
        return np.mod(t, n), border
    if mode == "MIRROR":
        m = np.where(t < 0, -t - 1, t)
        flip = (m // n) & 1
        m = m % n
        return np.where(flip == 1, n - m - 1, m), border
    if mode == "CLAMP":
        return np.clip(t, 0, n - 1), border
    if mode == "MIRROR_ONCE":
        return np.clip(np.where(t < 0, -t - 1, t), 0, n - 1), border
    if mode == "BORDER":
        border = (t < 0) | (t > n - 1)
        return np.clip(t, 0, n - 1), border
    raise ValueError(f"unknown address mode {mode!r}")


# --- cube maps ---------------------------------------------------------------------------------

# face -> (axis of sc, sign of sc, axis of tc, sign of tc); the major axis is face // 2.
CUBE_TABLE = ((2, -1, 1, -1), (2, 1, 1, -1), (0, 1, 2, 1), (0, 1, 2, -1), (0, 1, 1, -1),
              (0, -1, 1, -1))


def cube_face(x: np.ndarray, y: np.ndarray, z: np.ndarray):
    """(face, s, t, major magnitude, sc, tc) for direction vectors; s, t in [0, 1]."""
    ax, ay, az = np.abs(x), np.abs(y), np.abs(z)
    use_z = (az >= ay) & (az >= ax)
    use_y = ~use_z & (ay >= ax)
    face = np.where(use_z, np.where(z < 0, 5, 4),
                    np.where(use_y, np.where(y < 0, 3, 2), np.where(x < 0, 1, 0)))
    comps = np.stack([x, y, z])
    sc = np.zeros_like(x)
    tc = np.zeros_like(x)
    for f, (sa, ss, ta, ts) in enumerate(CUBE_TABLE):
        sel = face == f
        sc = np.where(sel, ss * comps[sa], sc)
        tc = np.where(sel, ts * comps[ta], tc)
    ma = np.where(use_z, az, np.where(use_y, ay, ax))
    with np.errstate(invalid="ignore", divide="ignore"):
        s = (sc / ma + 1.0) * 0.5
        t = (tc / ma + 1.0) * 0.5
    return face, s, t, ma, sc, tc


def cube_direction(face: np.ndarray, sc: np.ndarray, tc: np.ndarray):
    """The direction (x, y, z) whose face is `face` and face coordinates are sc, tc in
    [-1, 1] (extended beyond them for taps off the face), major component +-1."""
    x = np.zeros(face.shape)
    y = np.zeros(face.shape)
    z = np.zeros(face.shape)
    out = [x, y, z]
    for f, (sa, ss, ta, ts) in enumerate(CUBE_TABLE):
        sel = face == f
        major = f // 2
        sign = -1.0 if f % 2 else 1.0
        out[major] = np.where(sel, sign, out[major])
        out[sa] = np.where(sel, ss * sc, out[sa])
        out[ta] = np.where(sel, ts * tc, out[ta])
    return out


def cube_neighbor(face: np.ndarray, i: np.ndarray, j: np.ndarray, n: int):
    """(face, i, j) of taps with at most one of i, j one texel off the face (others are
    returned unchanged)."""
    off = (i < 0) | (i >= n) | (j < 0) | (j >= n)
    sc = (2.0 * i + 1.0) / n - 1.0  # the tap's centre on the (extended) face plane
    tc = (2.0 * j + 1.0) / n - 1.0
    x, y, z = cube_direction(face, sc, tc)
    f2, s2, t2, *_ = cube_face(x, y, z)
    i2 = np.clip(np.floor(s2 * n).astype(np.int64), 0, n - 1)
    j2 = np.clip(np.floor(t2 * n).astype(np.int64), 0, n - 1)
    return np.where(off, f2, face), np.where(off, i2, i), np.where(off, j2, j)
