"""Hand-written float64 NumPy oracles for the reference shading library.

These functions restate `LightingUtil.hlsl`, `Default.hlsl`, `NormalTransform.hlsl` and
`PerVertex.hlsl` directly in NumPy, by hand, from the seed notes' equations.  They are *not*
produced by hlslc: they are the independent side that hlslc's NumPy and GLSL backends are
checked against, so they must never import hlslc.

Conventions (every function follows them):

- **Lanes on axis 0.**  A batch of N shader invocations is a set of arrays whose leading
  axis is N: a float3 per lane is `(N, 3)`, a float per lane is `(N,)`.  Uniform values may
  drop the lane axis (`(3,)`, `()`) and broadcast.  Any leading shape works, in fact: vectors
  are the last axis and everything else broadcasts.
- **Matrices in HLSL math order.**  `M[r][c]` is row r, column c of the HLSL `floatRxC`;
  `mul(v, M)` (row vector, the convention Luna uses throughout) is `v @ M`.  `(float3x3)M`
  is `M[:3, :3]`.  Matrices are uniform: shape `(4, 4)`.
- **Lights and materials are dicts of arrays keyed by the HLSL member names**, e.g.
  `{'Strength': (3,), 'FalloffStart': (), 'Direction': (3,), 'FalloffEnd': (),
  'Position': (3,), 'SpotPower': ()}` and `{'DiffuseAlbedo': (4,), 'FresnelR0': (3,),
  'Shininess': ()}`; per-lane members (`(N, 3)`, `(N,)`) are allowed.  `gLights` is a
  sequence of such dicts ordered [directional..., point..., spot...] as in the HLSL.
- **Results are float64** whatever the input dtype (inputs are promoted).

Semantics chosen where HLSL leaves room, matched to what the HLSL spec and D3D say:

- `max(a, b)` / `min` return the non-NaN operand (`np.fmax` / `np.fmin`), and
  `saturate(NaN)` is 0, as D3D10+ define them.
- `normalize(0)` and `x / 0` follow IEEE (inf / NaN); nothing is guarded here, because the
  oracles describe the shader as written.  The expected warnings are silenced with
  `np.errstate`, so degenerate lanes come back as NaN/inf without noise.
- `pow(x, y)` is `np.power`.  **pow(0, 0) is 1 here**, whereas GPUs commonly compute
  `exp2(y * log2(x))` and return NaN (HLSL leaves it undefined).  Luna's Blinn-Phong hits
  it when `Shininess == 0` (m = 0) and `dot(h, n) <= 0`; the spot factor hits it when
  `SpotPower == 0` outside the cone.  Pass `pow_zero_zero=np.nan` to `pow_hlsl` (or to the
  functions that take it) to model the GPU behaviour instead.
- `ComputePointLight`/`ComputeSpotLight` return 0 for `d > FalloffEnd` exactly like the early
  `return 0.0f;`: the in-range value is computed for every lane and masked (the masked lanes'
  NaNs, if any, never leak).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

MAX_LIGHTS = 16

Light = Mapping[str, np.ndarray]
Material = Mapping[str, np.ndarray]


# --- intrinsics, HLSL semantics -------------------------------------------------------------


def _f64(x) -> np.ndarray:
    return np.asarray(x, dtype=np.float64)


def dot(a, b) -> np.ndarray:
    """dot over the last axis; (N, 3) x (N, 3) -> (N,)."""
    return np.sum(_f64(a) * _f64(b), axis=-1)


def length(v) -> np.ndarray:
    return np.sqrt(dot(v, v))


def normalize(v) -> np.ndarray:
    v = _f64(v)
    with np.errstate(divide="ignore", invalid="ignore"):
        return v / length(v)[..., None]


def saturate(x) -> np.ndarray:
    # fmax first: saturate(NaN) must be 0, not NaN.
    return np.fmin(np.fmax(_f64(x), 0.0), 1.0)


def hmax(a, b) -> np.ndarray:
    """HLSL max: the non-NaN operand wins."""
    return np.fmax(_f64(a), _f64(b))


def pow_hlsl(x, y, pow_zero_zero: float = 1.0) -> np.ndarray:
    """HLSL pow for x >= 0.  pow(0, 0) is `pow_zero_zero` (NumPy: 1; many GPUs: NaN)."""
    x, y = np.broadcast_arrays(_f64(x), _f64(y))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        r = np.power(x, y)
    if pow_zero_zero != 1.0:
        r = np.where((x == 0.0) & (y == 0.0), pow_zero_zero, r)
    return r


def _s(x) -> np.ndarray:
    """A per-lane scalar as a column, so it scales (N, 3) vectors."""
    return _f64(x)[..., None]


# --- LightingUtil.hlsl ------------------------------------------------------------------------


def calc_attenuation(d, falloff_start, falloff_end) -> np.ndarray:
    """CalcAttenuation: saturate((end - d) / (end - start)); start == end gives +-inf or NaN
    before saturate (so 1, 0 or 0)."""
    d, a, b = _f64(d), _f64(falloff_start), _f64(falloff_end)
    with np.errstate(divide="ignore", invalid="ignore"):
        return saturate((b - d) / (b - a))


def schlick_fresnel(r0, normal, light_vec) -> np.ndarray:
    """SchlickFresnel: R0 + (1 - R0) (1 - saturate(n.l))^5, per channel."""
    r0 = _f64(r0)
    f0 = 1.0 - saturate(dot(normal, light_vec))
    return r0 + (1.0 - r0) * _s(f0**5)


def fresnel_exact(r0, normal, light_vec) -> np.ndarray:
    """FresnelExact: unpolarized dielectric Fresnel reflectance from air, n from R0.

    n = (1 + sqrt(R0)) / (1 - sqrt(R0)); g = sqrt(n^2 - 1 + c^2);
    F = 1/2 ((g - c) / (g + c))^2 (1 + ((c (g + c) - 1) / (c (g - c) + 1))^2).
    """
    r0 = _f64(r0)
    c = _s(saturate(dot(normal, light_vec)))
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.sqrt(r0)
        eta = (1.0 + s) / (1.0 - s)
        g = np.sqrt(eta * eta - 1.0 + c * c)
        a = (g - c) / (g + c)
        b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0)
        return 0.5 * a * a * (1.0 + b * b)


def fresnel_index_from_r0(r0) -> np.ndarray:
    """The relative index of refraction whose normal-incidence reflectance is R0."""
    s = np.sqrt(_f64(r0))
    with np.errstate(divide="ignore"):
        return (1.0 + s) / (1.0 - s)


def roughness_factor(half_vec, normal, shininess, pow_zero_zero: float = 1.0) -> np.ndarray:
    """(m + 8) / 8 * max(h.n, 0)^m with m = 256 * Shininess: the normalized specular lobe."""
    m = _f64(shininess) * 256.0
    return (m + 8.0) * pow_hlsl(hmax(dot(half_vec, normal), 0.0), m, pow_zero_zero) / 8.0


def blinn_phong(
    light_strength,
    light_vec,
    normal,
    to_eye,
    mat: Material,
    *,
    fresnel_exact_: bool = False,
    pow_zero_zero: float = 1.0,
) -> np.ndarray:
    """BlinnPhong: (m_d + S / (S + 1)) * B, S = R_F(alpha_h) (m + 8) / 8 (n.h)^m."""
    half_vec = normalize(_f64(to_eye) + _f64(light_vec))
    rough = roughness_factor(half_vec, normal, mat["Shininess"], pow_zero_zero)
    fresnel = fresnel_exact if fresnel_exact_ else schlick_fresnel
    spec = fresnel(mat["FresnelR0"], half_vec, light_vec) * _s(rough)
    with np.errstate(divide="ignore", invalid="ignore"):
        spec = spec / (spec + 1.0)
    return (_f64(mat["DiffuseAlbedo"])[..., :3] + spec) * _f64(light_strength)


def compute_directional_light(L: Light, mat: Material, normal, to_eye, **kw) -> np.ndarray:
    light_vec = -_f64(L["Direction"])
    ndotl = hmax(dot(light_vec, normal), 0.0)
    strength = _f64(L["Strength"]) * _s(ndotl)
    return blinn_phong(strength, light_vec, normal, to_eye, mat, **kw)


def _local_light(L: Light, mat: Material, pos, normal, to_eye, spot: bool, **kw) -> np.ndarray:
    light_vec = _f64(L["Position"]) - _f64(pos)
    d = length(light_vec)
    with np.errstate(divide="ignore", invalid="ignore"):
        light_vec = light_vec / _s(d)
    ndotl = hmax(dot(light_vec, normal), 0.0)
    strength = _f64(L["Strength"]) * _s(ndotl)
    strength = strength * _s(calc_attenuation(d, L["FalloffStart"], L["FalloffEnd"]))
    if spot:
        cos_phi = hmax(dot(-light_vec, L["Direction"]), 0.0)
        p0 = kw.get("pow_zero_zero", 1.0)
        strength = strength * _s(pow_hlsl(cos_phi, L["SpotPower"], p0))
    lit = blinn_phong(strength, light_vec, normal, to_eye, mat, **kw)
    # The early `return 0.0f;`: out-of-range lanes get exactly 0, whatever the rest computed.
    out_of_range = _s(d > _f64(L["FalloffEnd"]))
    return np.where(out_of_range, 0.0, lit)


def compute_point_light(L: Light, mat: Material, pos, normal, to_eye, **kw) -> np.ndarray:
    return _local_light(L, mat, pos, normal, to_eye, spot=False, **kw)


def compute_spot_light(L: Light, mat: Material, pos, normal, to_eye, **kw) -> np.ndarray:
    return _local_light(L, mat, pos, normal, to_eye, spot=True, **kw)


def spot_factor(L: Light, pos, pow_zero_zero: float = 1.0) -> np.ndarray:
    """k_spot = max(-L.d, 0)^s alone (a helper for tests and plots)."""
    light_vec = normalize(_f64(L["Position"]) - _f64(pos))
    return pow_hlsl(hmax(dot(-light_vec, L["Direction"]), 0.0), L["SpotPower"], pow_zero_zero)


def compute_lighting(
    lights: Sequence[Light],
    mat: Material,
    pos,
    normal,
    to_eye,
    shadow_factor,
    num_dir: int = 3,
    num_point: int = 0,
    num_spot: int = 0,
    **kw,
) -> np.ndarray:
    """ComputeLighting: float4(sum of all lights, 0).  Lights are read in the HLSL order
    [num_dir directional, num_point point, num_spot spot]; shadow_factor (float3) scales the
    directional lights only, so num_dir <= 3 as in the HLSL."""
    if num_dir + num_point + num_spot > MAX_LIGHTS:
        raise ValueError(f"at most {MAX_LIGHTS} lights, got {num_dir + num_point + num_spot}")
    if num_dir > 3:
        raise ValueError("shadowFactor is a float3: at most 3 directional lights")
    if len(lights) < num_dir + num_point + num_spot:
        raise ValueError("fewer lights given than the counts name")
    shape = np.broadcast_shapes(_f64(pos).shape, _f64(normal).shape, _f64(to_eye).shape)
    result = np.zeros(shape, dtype=np.float64)
    shadow = _f64(shadow_factor)
    for i in range(num_dir):
        lit = compute_directional_light(lights[i], mat, normal, to_eye, **kw)
        result = result + _s(shadow[..., i]) * lit
    for i in range(num_dir, num_dir + num_point):
        result = result + compute_point_light(lights[i], mat, pos, normal, to_eye, **kw)
    for i in range(num_dir + num_point, num_dir + num_point + num_spot):
        result = result + compute_spot_light(lights[i], mat, pos, normal, to_eye, **kw)
    return np.concatenate([result, np.zeros(shape[:-1] + (1,))], axis=-1)


# --- Default.hlsl / NormalTransform.hlsl / PerVertex.hlsl ------------------------------------


def transform_point(pos_l, world) -> np.ndarray:
    """mul(float4(p, 1), M): (N, 3) -> (N, 4)."""
    p = _f64(pos_l)
    return np.concatenate([p, np.ones(p.shape[:-1] + (1,))], axis=-1) @ _f64(world)


def transform_normal_world(normal_l, world) -> np.ndarray:
    """mul(n, (float3x3)gWorld): Luna's shortcut, right for uniform scaling only."""
    return _f64(normal_l) @ _f64(world)[:3, :3]


def inverse_transpose(world) -> np.ndarray:
    """The matrix gWorldInvTranspose an application uploads: translation cleared, inverted,
    transposed (row-vector convention: the translation is row 3)."""
    a = _f64(world).copy()
    a[3, :3] = 0.0
    return np.linalg.inv(a).T


def transform_normal_inverse_transpose(normal_l, world) -> np.ndarray:
    """mul(n, (float3x3)gWorldInvTranspose) = n (A^-1)^T with A the 3x3 block of gWorld."""
    return _f64(normal_l) @ np.linalg.inv(_f64(world)[:3, :3]).T


def vs(pos_l, normal_l, world, view_proj, *, inverse_transpose_normals: bool = False) -> dict:
    """Default.hlsl VS (or NormalTransform.hlsl VS): {'PosH', 'PosW', 'NormalW'}."""
    pos_w = transform_point(pos_l, world)
    if inverse_transpose_normals:
        normal_w = transform_normal_inverse_transpose(normal_l, world)
    else:
        normal_w = transform_normal_world(normal_l, world)
    return {"PosH": pos_w @ _f64(view_proj), "PosW": pos_w[..., :3], "NormalW": normal_w}


def _material_from_cb(cb_material: Mapping) -> dict:
    return {
        "DiffuseAlbedo": _f64(cb_material["gDiffuseAlbedo"]),
        "FresnelR0": _f64(cb_material["gFresnelR0"]),
        "Shininess": 1.0 - _f64(cb_material["gRoughness"]),
    }


def _shade(pos_w, normal_w, cb_material, cb_pass, counts, **kw) -> np.ndarray:
    """The lighting body shared by Default.hlsl PS and PerVertex.hlsl VS."""
    normal = normalize(normal_w)
    to_eye = normalize(_f64(cb_pass["gEyePosW"]) - _f64(pos_w))
    albedo = _f64(cb_material["gDiffuseAlbedo"])
    ambient = _f64(cb_pass["gAmbientLight"]) * albedo
    mat = _material_from_cb(cb_material)
    shadow = np.ones(3)
    direct = compute_lighting(cb_pass["gLights"], mat, pos_w, normal, to_eye, shadow, *counts, **kw)
    lit = ambient + direct
    lit[..., 3] = albedo[..., 3]
    return lit


def ps(
    pos_w,
    normal_w,
    cb_material: Mapping,
    cb_pass: Mapping,
    num_dir: int = 3,
    num_point: int = 0,
    num_spot: int = 0,
    **kw,
) -> np.ndarray:
    """Default.hlsl PS over interpolated (PosW, NormalW): the lit colour, (N, 4).

    cb_material holds gDiffuseAlbedo, gFresnelR0, gRoughness; cb_pass holds gEyePosW,
    gAmbientLight and gLights (a sequence of light dicts).  Extra keywords
    (fresnel_exact_=True for FresnelExact.hlsl, pow_zero_zero) pass through to BlinnPhong."""
    return _shade(pos_w, normal_w, cb_material, cb_pass, (num_dir, num_point, num_spot), **kw)


def per_vertex_vs(
    pos_l,
    normal_l,
    cb_per_object: Mapping,
    cb_material: Mapping,
    cb_pass: Mapping,
    num_dir: int = 3,
    num_point: int = 0,
    num_spot: int = 0,
    **kw,
) -> dict:
    """PerVertex.hlsl VS: {'PosH', 'Color'}; the PS returns Color as interpolated."""
    world = _f64(cb_per_object["gWorld"])
    pos_w = transform_point(pos_l, world)
    normal_w = transform_normal_world(normal_l, world)
    color = _shade(
        pos_w[..., :3], normal_w, cb_material, cb_pass, (num_dir, num_point, num_spot), **kw
    )
    return {"PosH": pos_w @ _f64(cb_pass["gViewProj"]), "Color": color}
