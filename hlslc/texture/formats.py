"""Texel formats in DXGI terms, with the D3D11.3 data conversion rules.

Stage: runtime library (textures).  A `Format` says how a texel is stored (its components,
bits and storage dtype) and how it converts to the floats or integers a shader sees.  The
rules are those of the Direct3D 11.3 functional specification, section 3.2.3:

* UNORM -> float: c / (2^n - 1)                                        (3.2.3.5)
* SNORM -> float: the most negative code is -1, else c / (2^(n-1) - 1)  (3.2.3.3)
* SRGB -> float: c = code / (2^n - 1); c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055)^2.4
  (3.2.3.7)
* FLOAT16 / FLOAT32 -> float: exact; UINT / SINT: exact integers.
* float -> UNORM / SNORM / SRGB: NaN -> 0, clamp to the range, scale, add 0.5 (SNORM:
  subtract 0.5 for negatives) and drop the fraction (3.2.3.4, 3.2.3.6, 3.2.3.8; the spec
  allows 0.6 ULP on the integer side, we compute the exact reference).
* float32 -> float16: round toward zero (3.2.2: "round-to-zero is used during conversion to
  another float format"), NaN stays NaN, values beyond the range become the largest finite
  value of that sign (INF stays INF).

Components absent from a format read as (0, 0, 0, 1) (19.1.3.3 "defaults for missing
components").  Decoded values are float64 for the float-valued kinds and int64 for UINT/SINT;
the sampling code (hlslc.texture.sample) filters the decoded values.

Invariants: `decode(fmt, encode(fmt, x))` is the nearest representable value under the rules
above; names are DXGI names without the `DXGI_FORMAT_` prefix (which `lookup` also accepts).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# Kinds of component encodings.
UNORM, SNORM, SRGB, FLOAT, UINT, SINT = "unorm", "snorm", "srgb", "float", "uint", "sint"


@dataclass(frozen=True)
class Format:
    name: str  # DXGI name without the DXGI_FORMAT_ prefix, e.g. R8G8B8A8_UNORM
    kind: str  # unorm | snorm | srgb | float | uint | sint
    bits: int  # bits per component (all components of these formats have the same width)
    components: int  # 1..4 (R, RG, RGB, RGBA)
    depth: bool = False  # a D* format: sampled as R, compared by SampleCmp

    @property
    def storage(self) -> np.dtype:
        """The NumPy dtype one stored component has."""
        if self.kind == FLOAT:
            return np.dtype(np.float16 if self.bits == 16 else np.float32)
        signed = self.kind in (SNORM, SINT)
        return np.dtype(f"{'i' if signed else 'u'}{self.bits // 8}")

    @property
    def integer(self) -> bool:
        """UINT/SINT: read with Load only (Sample on them is invalid in D3D)."""
        return self.kind in (UINT, SINT)

    @property
    def value_range(self) -> tuple[float, float]:
        """The range a sampled value (and a BorderColor component) is clamped into."""
        if self.kind in (UNORM, SRGB):
            return 0.0, 1.0
        if self.kind == SNORM:
            return -1.0, 1.0
        if self.kind == UINT:
            return 0.0, float(2 ** self.bits - 1)
        if self.kind == SINT:
            return float(-2 ** (self.bits - 1)), float(2 ** (self.bits - 1) - 1)
        return -np.inf, np.inf


def _fmt(name: str, kind: str, bits: int, comps: int, depth: bool = False) -> Format:
    return Format(name, kind, bits, comps, depth)


FORMATS: dict[str, Format] = {f.name: f for f in (
    _fmt("R8_UNORM", UNORM, 8, 1),
    _fmt("R8G8_UNORM", UNORM, 8, 2),
    _fmt("R8G8B8A8_UNORM", UNORM, 8, 4),
    _fmt("R8G8B8A8_UNORM_SRGB", SRGB, 8, 4),
    _fmt("R8_SNORM", SNORM, 8, 1),
    _fmt("R8G8_SNORM", SNORM, 8, 2),
    _fmt("R8G8B8A8_SNORM", SNORM, 8, 4),
    _fmt("R16_UNORM", UNORM, 16, 1),
    _fmt("R16_FLOAT", FLOAT, 16, 1),
    _fmt("R16G16_FLOAT", FLOAT, 16, 2),
    _fmt("R16G16B16A16_FLOAT", FLOAT, 16, 4),
    _fmt("R32_FLOAT", FLOAT, 32, 1),
    _fmt("R32G32_FLOAT", FLOAT, 32, 2),
    _fmt("R32G32B32A32_FLOAT", FLOAT, 32, 4),
    _fmt("R32_UINT", UINT, 32, 1),
    _fmt("R32_SINT", SINT, 32, 1),
    _fmt("R32G32B32A32_UINT", UINT, 32, 4),
    _fmt("R32G32B32A32_SINT", SINT, 32, 4),
    _fmt("D32_FLOAT", FLOAT, 32, 1, depth=True),
    _fmt("D16_UNORM", UNORM, 16, 1, depth=True),
)}


def lookup(name: str) -> Format:
    """The format named `name` (DXGI spelling, with or without DXGI_FORMAT_); KeyError with
    the known names otherwise."""
    key = name.upper().removeprefix("DXGI_FORMAT_")
    if key not in FORMATS:
        raise KeyError(f"unknown texture format '{name}' (known: {', '.join(FORMATS)})")
    return FORMATS[key]


# --- the sRGB curve (3.2.3.7, 3.2.3.8) -------------------------------------------------------

def srgb_to_linear(c):
    """The spec's ideal SRGB -> FLOAT curve on values c in [0, 1] (float64)."""
    c = np.asarray(c, dtype=np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def linear_to_srgb(x):
    """The spec's ideal FLOAT -> SRGB curve (before the scale to integer): NaN -> 0, clamp."""
    x = np.clip(np.nan_to_num(np.asarray(x, dtype=np.float64), nan=0.0), 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * x ** (1.0 / 2.4) - 0.055)


# --- decode: stored codes -> shader values ----------------------------------------------------

def decode(fmt: Format, raw) -> np.ndarray:
    """Stored texels (..., components) -> shader values (..., 4), missing ones (0, 0, 0, 1)."""
    raw = np.asarray(raw)
    if raw.shape[-1:] != (fmt.components,):
        raise ValueError(f"{fmt.name} texels have {fmt.components} component(s); the array's "
                         f"last axis is {raw.shape[-1:] or 'missing'}")
    if fmt.integer:
        vals = raw.astype(np.int64)
        out = np.zeros(raw.shape[:-1] + (4,), np.int64)
        out[..., 3] = 1
    else:
        if fmt.kind == FLOAT:
            vals = raw.astype(fmt.storage).astype(np.float64)
        elif fmt.kind == UNORM:
            vals = raw.astype(np.float64) / (2.0 ** fmt.bits - 1.0)
        elif fmt.kind == SRGB:
            vals = srgb_to_linear(raw.astype(np.float64) / (2.0 ** fmt.bits - 1.0))
        else:  # SNORM: both the most negative code and the next one are -1
            vals = np.maximum(raw.astype(np.float64) / (2.0 ** (fmt.bits - 1) - 1.0), -1.0)
        out = np.zeros(raw.shape[:-1] + (4,), np.float64)
        out[..., 3] = 1.0
    out[..., :fmt.components] = vals
    if fmt.kind == SRGB and fmt.components == 4:
        # alpha of an _SRGB format is stored linearly (19.1: "the alpha channel is linear")
        out[..., 3] = raw[..., 3].astype(np.float64) / (2.0 ** fmt.bits - 1.0)
    return out


# --- encode: values -> stored codes (the spec's float -> integer rules) ----------------------

def _trunc_round(scaled: np.ndarray) -> np.ndarray:
    """Add 0.5 away from zero and drop the fraction (3.2.3.4 / 3.2.3.6)."""
    return np.trunc(scaled + np.where(scaled >= 0, 0.5, -0.5))


def float_to_half_rtz(x) -> np.ndarray:
    """float -> float16 with round-toward-zero (3.2.2), NaN kept, overflow to the largest
    finite half of that sign, INF kept."""
    x = np.asarray(x, dtype=np.float32)
    with np.errstate(over="ignore"):
        near = x.astype(np.float16)  # round to nearest even
    back = near.astype(np.float32)
    # Where rounding went away from zero, step one half-ULP code toward zero.
    away = np.isfinite(x) & (np.abs(back) > np.abs(x))
    bits = near.view(np.uint16).copy()
    bits[away] -= 1  # the magnitude is in the low 15 bits; one code down is toward zero
    out = bits.view(np.float16)
    huge = np.isfinite(x) & ~np.isfinite(out.astype(np.float32))
    out = np.where(huge, np.copysign(np.float16(65504.0), x).astype(np.float16), out)
    return out


def encode(fmt: Format, values) -> np.ndarray:
    """Shader values (..., >= components) -> stored codes (..., components) of `fmt`."""
    v = np.asarray(values, dtype=np.float64)[..., :fmt.components]
    if fmt.kind == FLOAT:
        return float_to_half_rtz(v) if fmt.bits == 16 else v.astype(np.float32)
    if fmt.integer:
        lo, hi = fmt.value_range
        return np.clip(np.trunc(np.nan_to_num(v, nan=0.0)), lo, hi).astype(fmt.storage)
    v = np.nan_to_num(v, nan=0.0, posinf=np.inf, neginf=-np.inf)
    if fmt.kind == SNORM:
        scaled = np.clip(v, -1.0, 1.0) * (2.0 ** (fmt.bits - 1) - 1.0)
    elif fmt.kind == SRGB:
        scaled = linear_to_srgb(v) * (2.0 ** fmt.bits - 1.0)
        if fmt.components == 4:
            scaled[..., 3] = np.clip(v[..., 3], 0.0, 1.0) * (2.0 ** fmt.bits - 1.0)
    else:
        scaled = np.clip(v, 0.0, 1.0) * (2.0 ** fmt.bits - 1.0)
    return _trunc_round(scaled).astype(fmt.storage)


def quantize(fmt: Format, values) -> np.ndarray:
    """`values` rounded to what `fmt` can hold (as shader values): the reference value of a
    comparison sample is quantized this way (sample_c, 22.4.19), clamp included."""
    v = np.asarray(values, dtype=np.float64)
    if fmt.kind == FLOAT:
        return v.astype(fmt.storage).astype(np.float64)
    full = np.zeros(v.shape + (fmt.components,), np.float64)
    full[..., 0] = v
    return decode(fmt, encode(fmt, full))[..., 0]
