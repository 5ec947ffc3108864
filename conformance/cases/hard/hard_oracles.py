"""Float64 oracles of the reference lighting model at its hard cases (conformance/cases/hard).

Written by hand from the seed notes' equations (never from hlslc's output), in exact float64
arithmetic, with the limit the mathematics has at each singular point -- the values `--stable`
is held to (docs/stability.md):

* a zero vector normalizes to zero (the half vector of toEye = -L, a light at the point);
  every other vector, however tiny or huge in float32, is normalized exactly (float64 holds
  1e-40 and 3e19 squared without under- or overflow);
* 0 / 0 in CalcAttenuation and in lightVec / d is 0 (the linear falloff at its end; the zero
  light vector stays zero); x / 0 for x != 0 is +-inf as IEEE says (saturate makes it 1 or 0);
* pow(x, 0) = 1 and pow(1, y) = 1 for every y (C99 and the limit y -> 0 of x^y for x > 0);
* cosines of unit vectors are at most 1 (exact arithmetic cannot exceed it).

Lanes are on axis 0 (vectors (N, 3)); lights and materials are dicts of the HLSL member names.
"""

import numpy as np


def _f(x):
    return np.asarray(x, dtype=np.float64)


def _dot(a, b):
    return np.sum(_f(a) * _f(b), axis=-1)


def _col(x):
    return _f(x)[..., None]


def _div0(a, b):
    """a / b, with 0 / 0 = 0."""
    a, b = np.broadcast_arrays(_f(a), _f(b))
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where((a == 0) & (b == 0), 0.0, a / b)


def _length(v):
    v = _f(v)
    s = np.max(np.abs(v), axis=-1)  # scaled so that 1e-200 or 1e200 squared cannot matter
    with np.errstate(divide="ignore", invalid="ignore"):
        w = v / np.where(s > 0, s, 1.0)[..., None]
        return np.where(np.isinf(s), np.inf, s * np.sqrt(_dot(w, w)))


def _normalize(v):
    v = _f(v)
    return _div0(v, _col(_length(v)))


def _saturate(x):
    return np.fmin(np.fmax(_f(x), 0.0), 1.0)


def _pow(x, y):
    x, y = np.broadcast_arrays(_f(x), _f(y))
    with np.errstate(all="ignore"):
        r = np.power(x, y)
    return np.where((y == 0) | (x == 1), 1.0, r)


def calc_attenuation(d, start, end):
    return _saturate(_div0(_f(end) - _f(d), _f(end) - _f(start)))


def schlick(r0, normal, light_vec):
    f0 = 1.0 - _saturate(_dot(normal, light_vec))
    r0 = _f(r0)
    return r0 + (1.0 - r0) * _col(f0 ** 5)


def blinn_phong(strength, light_vec, normal, to_eye, mat):
    m = _f(mat["Shininess"]) * 256.0
    h = _normalize(_f(to_eye) + _f(light_vec))
    cos_h = np.fmin(np.fmax(_dot(h, normal), 0.0), 1.0)
    rough = (m + 8.0) * _pow(cos_h, m) / 8.0
    spec = schlick(mat["FresnelR0"], h, light_vec) * _col(rough)
    spec = spec / (spec + 1.0)
    return (_f(mat["DiffuseAlbedo"])[..., :3] + spec) * _f(strength)


def directional(L, mat, normal, to_eye):
    lv = -_f(L["Direction"])
    strength = _f(L["Strength"]) * _col(np.fmax(_dot(lv, normal), 0.0))
    return blinn_phong(strength, lv, normal, to_eye, mat)


def _local(L, mat, pos, normal, to_eye, spot):
    lv = _f(L["Position"]) - _f(pos)
    d = _length(lv)
    lv = _div0(lv, _col(d))
    strength = _f(L["Strength"]) * _col(np.fmax(_dot(lv, normal), 0.0))
    strength = strength * _col(calc_attenuation(d, L["FalloffStart"], L["FalloffEnd"]))
    if spot:
        cos_s = np.fmin(np.fmax(_dot(-lv, L["Direction"]), 0.0), 1.0)
        strength = strength * _col(_pow(cos_s, L["SpotPower"]))
    lit = blinn_phong(strength, lv, normal, to_eye, mat)
    return np.where(_col(d > _f(L["FalloffEnd"])), 0.0, lit)


def point(L, mat, pos, normal, to_eye):
    return _local(L, mat, pos, normal, to_eye, False)


def spot(L, mat, pos, normal, to_eye):
    return _local(L, mat, pos, normal, to_eye, True)


def pixel(pos_w, normal_w, eye, ambient, albedo, r0, roughness, light, kind="dir"):
    """Default.hlsl PS with one light of `kind` (dir, point or spot)."""
    n = _normalize(normal_w)
    to_eye = _normalize(_f(eye) - _f(pos_w))
    mat = {"DiffuseAlbedo": _f(albedo), "FresnelR0": _f(r0), "Shininess": 1.0 - _f(roughness)}
    if kind == "dir":
        lit = directional(light, mat, n, to_eye)
    else:
        lit = _local(light, mat, pos_w, n, to_eye, kind == "spot")
    out = np.concatenate([lit + (_f(ambient) * _f(albedo))[..., :3],
                          np.broadcast_to(_f(albedo)[..., 3:], lit.shape[:-1] + (1,))], axis=-1)
    return out


def normalize_limit(v):
    """normalize(v) with infinite components: the limit of v / |v| as they grow -- the unit
    vector along the signs of the infinite components (finite components vanish beside
    them).  A vector without an infinite component is normalized as usual."""
    v = _f(v)
    inf = np.isinf(v)
    some = inf.any(axis=-1, keepdims=True)
    w = np.where(some, np.where(inf, np.sign(v), 0.0), v)
    return _normalize(w)


def fresnel_exact_limit(r0, normal, light_vec):
    """The exact unpolarized Fresnel reflectance from air (n from R0 = ((n-1)/(n+1))^2,
    g = sqrt(n^2 - 1 + c^2), F = 1/2 ((g-c)/(g+c))^2 (1 + ((c(g+c)-1)/(c(g-c)+1))^2)), with
    its limit 1 at R0 = 1 (n -> inf: a perfect mirror reflects everything at every angle)."""
    r0 = _f(r0)
    c = _col(_saturate(_dot(normal, light_vec)))
    one = r0 >= 1.0
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.sqrt(np.where(one, 0.25, r0))
        n = (1.0 + s) / (1.0 - s)
        g = np.sqrt(n * n - 1.0 + c * c)
        a = (g - c) / (g + c)
        b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0)
        f = 0.5 * a * a * (1.0 + b * b)
    return np.where(one, 1.0, f)
