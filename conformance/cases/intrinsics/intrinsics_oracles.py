"""Hand-written float64 oracles for the intrinsic cases in this folder.

Each function restates one HLSL intrinsic from its D3D definition (the note in
`hlslc/ir/intrinsics.py`, the D3D11.3 functional spec, the HLSL reference pages), in NumPy
float64, by hand.  They never import hlslc: they are the independent side.  Conventions as in
`reference/oracles.py`: lanes on axis 0, vectors on the last axis, matrices M[r][c].

Oracles compute on the inputs exactly as given; the harness also accepts the result with
denormals flushed (`denormals = "either"`, the default), so no oracle models flushing.  An
oracle returns `defined = False` only for lanes the D3D rules leave open (each says why).
"""

import numpy as np


def _f(x):
    return np.asarray(x, dtype=np.float64)


# --- component-wise -------------------------------------------------------------------------

def abs_(x):
    x = np.asarray(x)
    if x.dtype.kind == "i":
        # two's complement: abs(INT_MIN) wraps to INT_MIN
        return np.where(x == -(1 << 31), x, np.abs(x))
    return np.abs(_f(x))


def saturate(x):
    # fmax first: a NaN operand loses to 0, as D3D10's min/max define
    return np.fmin(np.fmax(_f(x), 0.0), 1.0)


def hmin(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return np.fmin(a, b) if a.dtype.kind == "f" else np.minimum(a, b)


def hmax(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return np.fmax(a, b) if a.dtype.kind == "f" else np.maximum(a, b)


def clamp(x, lo, hi):
    return hmin(hmax(x, lo), hi)


def sign(x):
    x = np.asarray(x)
    if x.dtype.kind == "f":
        return np.where(np.isnan(x), 0, np.sign(np.nan_to_num(x, nan=0.0))).astype(np.int64)
    return np.sign(x).astype(np.int64)


def step(y, x):
    # x >= y is false for a NaN operand
    return np.where(_f(x) >= _f(y), 1.0, 0.0)


def frac(x):
    x = _f(x)
    return x - np.floor(x)


def round_even(x):
    return np.round(_f(x))  # NumPy rounds halves to even


def rcp(x):
    return 1.0 / _f(x)


def rsqrt(x):
    # 1/sqrt: +0 -> +inf, -0 -> 1/-0 = -inf (D3D11.3 rsq), negative -> NaN, inf -> 0
    return 1.0 / np.sqrt(_f(x))


def exp(x):
    return np.exp(_f(x))


def exp2(x):
    return np.exp2(_f(x))


def pow_d3d(x, y):
    """pow as D3D computes it, exp2(y * log2(x)): NaN for x < 0, pow(0, 0) = NaN,
    pow(0, y > 0) = 0, pow(0, y < 0) = inf, pow(1, inf) = NaN."""
    x, y = _f(x), _f(y)
    r = np.exp2(y * np.log2(x))
    # Within the case's ULP bound of float32 overflow, inf is as good as the largest float.
    big = float(np.finfo(np.float32).max) / (1 + 600 * 2.0**-23)
    near_overflow = np.isfinite(r) & (np.abs(r) > big)
    return {"return": r, "defined": ~near_overflow}


def atan2(y, x):
    """C99 atan2, except at (+-0, +-0) where D3D's expansion gives y (the note in the
    intrinsic table); infinities are left undefined (D3D defines no special case)."""
    y, x = _f(y), _f(x)
    r = np.arctan2(y, x)
    r = np.where((x == 0) & (y == 0), y, r)
    defined = ~(np.isinf(x) | np.isinf(y))
    return {"return": r, "defined": defined}


def fmod(x, y):
    """C fmod (sign of x).  Lanes whose quotient is within 1e-4 of an integer are undefined:
    the D3D lowering (x/y, then frac) rounds the quotient first, so there the result may be
    either end of [0, |y|)."""
    x, y = _f(x), _f(y)
    q = x / y
    defined = np.abs(q - np.round(q)) > 1e-4
    return {"return": np.fmod(x, y), "defined": defined}


def lerp(x, y, s):
    x, y, s = _f(x), _f(y), _f(s)
    return x + s * (y - x)


def mad(a, b, c):
    a, b, c = np.asarray(a), np.asarray(b), np.asarray(c)
    if a.dtype.kind in "iu":
        wide = a.astype(np.int64) * b.astype(np.int64) + c.astype(np.int64)
        return wide.astype(a.dtype)  # 32-bit wrap
    return _f(a) * _f(b) + _f(c)


def smoothstep(a, b, x):
    a, b, x = _f(a), _f(b), _f(x)
    t = saturate((x - a) / (b - a))
    return t * t * (3.0 - 2.0 * t)


def isfinite(x):
    return np.isfinite(_f(x))


def isinf(x):
    return np.isinf(_f(x))


def isnan(x):
    return np.isnan(_f(x))


def degrees(x):
    return _f(x) * (180.0 / np.pi)


def radians(x):
    return _f(x) * (np.pi / 180.0)


def all_any(v):
    nz = np.asarray(v) != 0  # NaN is non-zero; -0 is zero
    return {"all_": nz.all(axis=-1), "any_": nz.any(axis=-1)}


# --- vectors and matrices -------------------------------------------------------------------

def dot(a, b):
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype.kind in "iu":
        s = np.sum(a.astype(np.int64) * b.astype(np.int64), axis=-1)
        return s.astype(np.uint32 if a.dtype.kind == "u" else np.int64).astype(a.dtype)
    return np.sum(_f(a) * _f(b), axis=-1)


def length(v):
    return np.sqrt(np.sum(_f(v) ** 2, axis=-1))


def distance(a, b):
    return length(_f(a) - _f(b))


def normalize(v):
    v = _f(v)
    with np.errstate(all="ignore"):
        return v / length(v)[..., None]


def cross(a, b):
    return np.cross(_f(a), _f(b))


def reflect(i, n):
    i, n = _f(i), _f(n)
    return i - 2.0 * np.sum(n * i, axis=-1)[..., None] * n


def refract(i, n, eta):
    """GLSL/HLSL refract; lanes with |k| < 1e-3 (grazing the critical angle, where sqrt is
    ill-conditioned) are undefined."""
    i, n, eta = _f(i), _f(n), _f(eta)
    d = np.sum(n * i, axis=-1)
    k = 1.0 - eta * eta * (1.0 - d * d)
    r = eta[..., None] * i - (eta * d + np.sqrt(np.maximum(k, 0.0)))[..., None] * n
    r = np.where((k < 0.0)[..., None], 0.0, r)
    return {"return": r, "defined": np.abs(k) >= 1e-3}


def dst(a, b):
    a, b = _f(a), _f(b)
    one = np.ones(a.shape[:-1])
    return np.stack([one, a[..., 1] * b[..., 1], a[..., 2], b[..., 3]], axis=-1)


def lit(n_dot_l, n_dot_h, m):
    nl, nh, m = _f(n_dot_l), _f(n_dot_h), _f(m)
    with np.errstate(all="ignore"):
        spec = np.where((nl < 0) | (nh < 0), 0.0, np.exp2(m * np.log2(nh)))
    one = np.ones_like(nl)
    return np.stack([one, np.where(nl < 0, 0.0, nl), spec, one], axis=-1)


def determinant(m):
    return np.linalg.det(_f(m))


def transpose(m):
    return np.swapaxes(np.asarray(m), -1, -2)


def mul_vm(v, m):
    return np.einsum("ni,nij->nj", _f(v), _f(m))


def mul_mv(m, v):
    return np.einsum("nij,nj->ni", _f(m), _f(v))


def mul_mm(a, b):
    return np.einsum("nij,njk->nik", _f(a), _f(b))


def clamp01(x):
    return clamp(_f(x), 0.0, 1.0)


def clamp_quarter(lo, hi):
    return clamp(np.full(np.shape(lo), 0.25), _f(lo), _f(hi))


def exp_pair(x):
    return {"e": exp(x), "e2": exp2(x)}


def deg_rad(x):
    return {"d": degrees(x), "r": radians(x)}


def transpose_pair(m, q):
    return {"mt": transpose(m), "qt": transpose(q)}


def mul_three(v, m, b):
    return {"vm": mul_vm(v, m), "mv": mul_mv(b, v), "mm": mul_mm(m, b)}


def normalize_sum(l, v):
    """normalize(l + v); lanes with |l + v| < 0.05 are undefined (the float32 sum's rounding,
    2^-24 per component, is then more than 2e-6 of the normalized result)."""
    s = _f(l) + _f(v)
    return {"return": normalize(s), "defined": length(s) >= 0.05}
