"""GL agreement: the NumPy sampling reference against OpenGL (Mesa llvmpipe in CI) sampling
the same texels through hand-written GLSL compute shaders (tests/texture_gl_kit.py).

Every filter x address mode on 1D, 1D array, 2D, 2D array, 3D, cube and cube array
(R32_FLOAT), the formats on 2D, comparison filtering, Gather, Load, and LOD from gradients.

Where the two may differ, and by how much (the tolerance), comes from the D3D11.3 spec and
from measurement, never a guess:

* Weights: D3D snaps texel coordinates and the LOD to 8 fractional bits (7.18.16.1) -- our
  reference weights are multiples of 1/256, rounded to nearest -- while llvmpipe uses float
  weights for float formats: each linear axis (and a linear mip blend) may differ by up to
  2^-9 of the spread of the texels it blends.  `tolerance()` sums that per axis.
* Formats: llvmpipe filters 8-bit UNORM/SRGB/SNORM texels in 8-bit arithmetic (measured:
  256 distinct results across a 0..1 ramp), which the spec allows ("at least as much
  precision as the format", 7.18.16.2): one unit of the format's last place is added.
* Where D3D and GL choose differently -- exact ties of point sampling and of the 2x2 footprint,
  of the nearest mip (D3D floor(LOD + 0.5) in 8.8 fixed point; llvmpipe rounds half to even),
  and the GL spec's magnification threshold of 0.5 for MAG_LINEAR with MIN_POINT mip filters
  (llvmpipe uses D3D's 0) -- the lanes are drawn away from the ties, and the differences are
  pinned by test_known_differences_from_gl.
* LOD from gradients: llvmpipe's is within 0.043 of log2 (measured by test_lod_from_gradients),
  D3D's reference within 2^-9 (8.8 fixed point): SampleGrad adds 0.045 x the spread.
* Sampler units are set with layout(binding = N) in the test shaders: moderngl ignores
  setting a sampler uniform of a type it does not know (samplerCubeArray, shadow samplers).

The worst error of each group relative to its tolerance is printed (-s) and stated in
docs/textures.md.
"""

from __future__ import annotations

import numpy as np
import pytest
from texture_gl_kit import gl_sample

from hlslc.texture import sample as S
from hlslc.texture.address import cube_direction
from hlslc.texture.formats import lookup
from hlslc.texture.sampler import ADDRESS_MODES, SamplerDesc
from hlslc.texture.texture import Texture

pytestmark = pytest.mark.gl

FILTERS = ("MIN_MAG_MIP_POINT", "MIN_MAG_POINT_MIP_LINEAR", "MIN_POINT_MAG_LINEAR_MIP_POINT",
           "MIN_POINT_MAG_MIP_LINEAR", "MIN_LINEAR_MAG_MIP_POINT",
           "MIN_LINEAR_MAG_POINT_MIP_LINEAR", "MIN_MAG_LINEAR_MIP_POINT", "MIN_MAG_MIP_LINEAR",
           "ANISOTROPIC")
KINDS = [("1d", False), ("1d", True), ("2d", False), ("2d", True), ("3d", False),
         ("cube", False), ("cube", True)]
QUANTUM = {"unorm": 1 / 255, "srgb": 1 / 255, "snorm": 1 / 127}
WORST: dict = {}


def make_texture(kind, array, fmt="R32_FLOAT", seed=0, size=8):
    rng = np.random.default_rng(seed)
    f = lookup(fmt)
    if kind == "cube":
        shape = (12 if array else 6, size, size)
    else:
        dims = {"1d": 1, "2d": 2, "3d": 3}[kind]
        sizes = [size, size // 2, 4][:dims][::-1]
        shape = ((3,) if array else ()) + tuple(sizes)
    lo = -1.0 if f.kind == "snorm" else 0.0
    return Texture.with_mips(kind, f, rng.uniform(lo, 1.0, shape + (f.components,)),
                             array=array)


def safe_coords(rng, tex, n, gather=False):
    """Coordinates whose texel positions keep >= 0.1 texel from every texel boundary of every
    level (power-of-two sizes), slices >= 0.1 from a tie, cube directions off the edges.
    `gather`: also >= 0.1 texel from texel centres, where the 2x2 footprint changes."""
    w, h, d = tex.size(0)
    f = rng.uniform(0.1, 0.9, (n, 3))
    if gather:
        f = 0.5 + np.where(rng.random((n, 3)) < 0.5, -1, 1) * rng.uniform(0.1, 0.4, (n, 3))
    if tex.kind == "cube":
        face = rng.integers(0, 6, n)
        st = (rng.integers(0, w, (n, 2)) + f[:, :2]) / w
        x, y, z = cube_direction(face, 2 * st[:, 0] - 1, 2 * st[:, 1] - 1)
        loc = np.stack([x, y, z], 1) * rng.uniform(0.5, 3.0, (n, 1))
    else:
        sizes = np.array([w, h, d][:tex.dims])
        k = rng.integers(-2 * sizes, 3 * sizes + 1, (n, tex.dims))
        loc = (k + f[:, :tex.dims]) / sizes
    if tex.array:
        layer = rng.integers(-1, tex.layers + 1, n) + rng.uniform(-0.4, 0.4, n)
        loc = np.concatenate([loc, layer[:, None]], 1)
    return loc.astype(np.float32).astype(np.float64)


def safe_lods(rng, desc, n):
    k = rng.integers(-2, 5, n)
    g = rng.uniform(0.05, 0.45, n) + rng.integers(0, 2, n) * 0.5
    return k + g


def tolerance(tex, desc, linear_axes=None):
    vals = np.concatenate([tex.values(k)[..., :tex.format.components].ravel()
                           for k in range(tex.levels)])
    spread = float(vals.max() - vals.min())
    spread = max(spread, float(np.ptp(np.clip(desc.BorderColor, *tex.format.value_range))))
    axes = (3 if tex.kind == "3d" else 2 if tex.kind in ("2d", "cube") else 1) \
        if linear_axes is None else linear_axes
    steps = (axes if (desc.min_linear or desc.mag_linear) else 0) + (1 if desc.mip_linear else 0)
    q = QUANTUM.get(tex.format.kind, 2.0 ** -10 if tex.format.bits == 16 else 2e-7)
    return q + steps * 2.0 ** -9 * max(spread, 1.0)


def check(group, got, want, tol):
    err = float(np.max(np.abs(got - want)))
    worst = WORST.setdefault(group, [0.0, tol])
    if err / tol > worst[0] / worst[1]:
        WORST[group] = [err, tol]
    assert err <= tol, f"{group}: worst |GL - NumPy| = {err:.3g} > tolerance {tol:.3g}"


@pytest.mark.parametrize("kind, array", KINDS, ids=lambda v: str(v))
@pytest.mark.parametrize("filt", FILTERS)
def test_sample_level_every_filter_and_address_mode(gl_context, kind, array, filt):
    tex = make_texture(kind, array, seed=hash((kind, array, filt)) % 1000)
    modes = ADDRESS_MODES if kind != "cube" else ("CLAMP",)
    for i, mode in enumerate(modes):
        rng = np.random.default_rng(100 + i)
        desc = SamplerDesc(Filter=filt, AddressU=mode, AddressV=modes[(i + 1) % len(modes)],
                           AddressW=modes[(i + 2) % len(modes)],
                           BorderColor=(0.25, 0.5, 0.75, 1.0), MaxAnisotropy=8)
        coords = safe_coords(rng, tex, 256)
        lod = safe_lods(rng, desc, 256)
        want = S.sample(tex, desc, coords, lod=lod, dtype=np.float32)
        got = gl_sample(gl_context, tex, desc, "lod", coords, lod=lod)
        check(f"SampleLevel {kind}{' array' if array else ''}", got, want, tolerance(tex, desc))


@pytest.mark.parametrize("fmt", ["R8_UNORM", "R8G8_UNORM", "R8G8B8A8_UNORM",
                                 "R8G8B8A8_UNORM_SRGB", "R8_SNORM", "R8G8B8A8_SNORM",
                                 "R16_FLOAT", "R16G16B16A16_FLOAT", "R32G32B32A32_FLOAT"])
@pytest.mark.parametrize("filt", ["MIN_MAG_MIP_POINT", "MIN_MAG_MIP_LINEAR"])
def test_formats(gl_context, fmt, filt):
    tex = make_texture("2d", False, fmt, seed=7, size=16)
    rng = np.random.default_rng(3)
    desc = SamplerDesc(Filter=filt, AddressU="WRAP", AddressV="BORDER",
                       BorderColor=(0.2, 0.4, 0.6, 0.8))
    coords = safe_coords(rng, tex, 512)
    lod = safe_lods(rng, desc, 512)
    want = S.sample(tex, desc, coords, lod=lod, dtype=np.float32)
    got = gl_sample(gl_context, tex, desc, "lod", coords, lod=lod)
    check(f"formats {fmt}", got, want, tolerance(tex, desc))


def test_lod_bias_and_clamps(gl_context):
    tex = make_texture("2d", False, seed=11, size=16)
    rng = np.random.default_rng(4)
    for bias, lo, hi in ((0.25, -1000.0, 1000.0), (-1.25, 1.25, 3.25), (0.0, 2.25, 1.25)):
        desc = SamplerDesc(Filter="MIN_MAG_MIP_LINEAR", AddressU="WRAP", AddressV="MIRROR",
                           MipLODBias=bias, MinLOD=lo, MaxLOD=hi)
        coords = safe_coords(rng, tex, 256)
        lod = rng.uniform(-2, 6, 256)
        want = S.sample(tex, desc, coords, lod=lod, dtype=np.float32)
        got = gl_sample(gl_context, tex, desc, "lod", coords, lod=lod)
        check("MipLODBias / MinLOD / MaxLOD", got, want, tolerance(tex, desc))


# --- comparison, gather and cube-array groups: one texture, many sampler states ----------------

def _group_cases(name):
    """(texture, [(label, desc, op, coords, kwargs, tolerance)]) of one fresh-process group."""
    rng = np.random.default_rng(abs(hash(name)) % 2 ** 32)
    cases = []
    if name.startswith("cmp"):
        kind, array = {"cmp_1d": ("1d", False), "cmp_2d": ("2d", False),
                       "cmp_2d_array": ("2d", True), "cmp_cube": ("cube", False),
                       "cmp_cube_array": ("cube", True)}[name]
        tex = make_texture(kind, array, "D32_FLOAT", seed=5)
        has_lod = not array and kind != "cube"
        for filt in ("COMPARISON_MIN_MAG_MIP_POINT", "COMPARISON_MIN_MAG_LINEAR_MIP_POINT",
                     "COMPARISON_MIN_MAG_MIP_LINEAR", "COMPARISON_MIN_POINT_MAG_LINEAR_MIP_POINT"):
            for func in ("LESS_EQUAL", "GREATER", "NOT_EQUAL", "EQUAL"):
                for mode in (ADDRESS_MODES if kind != "cube" else ("CLAMP",)):
                    desc = SamplerDesc(Filter=filt, AddressU=mode, AddressV="BORDER",
                                       ComparisonFunc=func, BorderColor=(0.5, 0.0, 0.0, 0.0))
                    coords = safe_coords(rng, tex, 128)
                    lod = safe_lods(rng, desc, 128) if has_lod else np.zeros(128)
                    ref = rng.uniform(0, 1, 128).astype(np.float32)
                    if func == "EQUAL":  # references equal to texels, so EQUAL can pass
                        ref = S.load(tex, np.zeros((128, tex.dims + tex.array), int), 0)[:, 0] \
                            if kind != "cube" else ref
                    tol = tolerance(tex, desc) + (3 if kind == "cube" else 2) * 2.0 ** -9
                    cases.append((f"SampleCmp {kind}{' array' if array else ''}", desc, "cmp",
                                  coords, dict(lod=lod, compare=ref), tol))
        return tex, cases
    if name.startswith("gather"):
        kind, array = {"gather_2d": ("2d", False), "gather_2d_array": ("2d", True),
                       "gather_cube": ("cube", False)}[name]
        tex = make_texture(kind, array, "R8G8B8A8_UNORM", seed=9)
        for mode in (ADDRESS_MODES if kind != "cube" else ("CLAMP",)):
            desc = SamplerDesc(Filter="MIN_MAG_MIP_LINEAR", AddressU=mode, AddressV=mode,
                               BorderColor=(0.1, 0.2, 0.3, 0.4))
            coords = safe_coords(rng, tex, 256, gather=True)
            for channel in range(4):
                cases.append((f"Gather {kind}{' array' if array else ''}", desc, "gather",
                              coords, dict(channel=channel), 2e-7))
        return tex, cases
    raise ValueError(name)


def run_group(ctx, name):
    """Run one group; returns {label: [worst, tol, ok, failures...]}."""
    from hlslc.texture.gl import GLTexture

    tex, cases = _group_cases(name)
    gtex = GLTexture(tex)
    out: dict = {}
    for label, desc, op, coords, kw, tol in cases:
        if op == "gather":
            want = S.gather(tex, desc, coords, channel=kw["channel"])
            got = gl_sample(ctx, tex, desc, op, coords, channel=kw["channel"], gtex=gtex)
        else:
            want = S.sample(tex, desc, coords, dtype=np.float32, **kw)
            got = gl_sample(ctx, tex, desc, op, coords, lod=kw["lod"], ref=kw.get("compare"),
                            gtex=gtex)
            if "compare" in kw:
                got = got[:, 0]
        err = float(np.max(np.abs(got - want)))
        worst = out.setdefault(label, [0.0, tol, True])
        if err / tol > worst[0] / worst[1]:
            worst[0], worst[1] = err, tol
        worst[2] = worst[2] and err <= tol
        if err > tol:
            worst.append(f"{desc.Filter} {desc.address} {desc.ComparisonFunc}: {err:.3g}")
    return out


GROUPS = ("cmp_1d", "cmp_2d", "cmp_2d_array", "cmp_cube", "cmp_cube_array", "gather_2d",
          "gather_2d_array", "gather_cube")


@pytest.mark.parametrize("group", GROUPS)
def test_groups(gl_context, group):
    result = run_group(gl_context, group)
    for label, (err, tol, ok, *bad) in result.items():
        WORST[label] = [err, tol]
        assert ok, f"{label}: worst |GL - NumPy| = {err:.3g} > {tol:.3g}: {bad[:5]}"


@pytest.mark.parametrize("kind, array", [k for k in KINDS if k[0] != "cube"], ids=str)
def test_load(gl_context, kind, array):
    tex = make_texture(kind, array, "R8G8B8A8_UNORM", seed=2)
    rng = np.random.default_rng(1)
    mip = rng.integers(0, tex.levels, 300)
    coords = []
    for m in mip:  # in range only: GL leaves out-of-range texelFetch undefined
        w, h, d = tex.size(int(m))
        c = [rng.integers(0, s) for s in (w, h, d)[:tex.dims]]
        if array:
            c.append(rng.integers(0, tex.layers))
        coords.append(c)
    coords = np.array(coords)
    want = S.load(tex, coords, mip)
    got = gl_sample(gl_context, tex, SamplerDesc(), "fetch", coords.astype(np.float64) + 0.25,
                    lod=mip.astype(np.float64))
    check(f"Load {kind}{' array' if array else ''}", got, want, 2e-7)  # float32 of c/255


# Measured (test_lod_from_gradients, 4000 lanes per gradient shape): llvmpipe's LOD from
# gradients differs from log2(max(|ddx|, |ddy|)) by at most 0.0430 (a fast log2); 0.045 allows it.
GL_LOD_ERROR = 0.045


def test_lod_from_gradients(gl_context):
    """The LOD GL computes from gradients, read directly: level k of the texture holds the
    value k, so a trilinear sample returns the (clamped) LOD itself."""
    n0 = 64
    levels = [np.full((n0 >> k, n0 >> k), float(k), np.float32) for k in range(7)]
    tex = Texture.from_levels("2d", "R32_FLOAT", levels)
    desc = SamplerDesc(Filter="MIN_MAG_MIP_LINEAR")
    rng = np.random.default_rng(0)
    n = 4000
    lod = rng.uniform(0.05, 5.9, n)
    scale = (2.0 ** lod / n0)[:, None]
    ang = rng.uniform(0, 2 * np.pi, n)
    shapes = {
        "axis-aligned": (np.stack([scale[:, 0], np.zeros(n)], 1),
                         np.stack([np.zeros(n), scale[:, 0] * rng.uniform(0.2, 1, n)], 1)),
        "rotated": (np.stack([np.cos(ang), np.sin(ang)], 1) * scale,
                    np.stack([-np.sin(ang), np.cos(ang)], 1) * scale),
        "random": (rng.normal(size=(n, 2)) * scale, rng.normal(size=(n, 2)) * scale),
    }
    for name, (ddx, ddy) in shapes.items():
        ddx = ddx.astype(np.float32).astype(np.float64)
        ddy = ddy.astype(np.float32).astype(np.float64)
        coords = rng.uniform(0, 1, (n, 2))
        exact = np.clip(S.lod_from_gradients(tex, coords, ddx, ddy), 0, 6)
        ours = S.sample(tex, desc, coords, ddx=ddx, ddy=ddy)[:, 0]
        got = gl_sample(gl_context, tex, desc, "grad", coords, ddx=ddx, ddy=ddy)[:, 0]
        assert np.abs(ours - exact).max() <= 2.0 ** -9 + 1e-12  # 8.8 fixed point, nearest
        err = float(np.abs(got - exact).max())
        WORST[f"GL LOD from gradients ({name})"] = [err, GL_LOD_ERROR]
        assert err <= GL_LOD_ERROR, (name, err)


@pytest.mark.parametrize("kind", ["2d", "3d", "cube"])
def test_sample_grad(gl_context, kind):
    """SampleGrad against textureGrad, with gradients along the texture axes."""
    tex = make_texture(kind, False, seed=4, size=16)
    rng = np.random.default_rng(12)
    desc = SamplerDesc(Filter="MIN_MAG_MIP_LINEAR", AddressU="WRAP", AddressV="CLAMP",
                       AddressW="MIRROR")
    n = 256
    coords = safe_coords(rng, tex, n)
    w, h, d = tex.size(0)
    lod = safe_lods(rng, desc, n)
    k = 3 if kind == "cube" else tex.dims
    ddx = np.zeros((n, k))
    ddy = np.zeros((n, k))
    if kind == "cube":  # derivatives along the face's s axis, at the face centre
        coords = np.zeros((n, 3))
        coords[:, 2] = 1.0  # +Z: s = x, t = -y
        ddx[:, 0] = 2.0 ** lod / (0.5 * w)
        ddy[:, 1] = 2.0 ** lod / (0.5 * w) * 0.5
    else:
        sizes = np.array([w, h, d][:k], np.float64)
        ddx[:, 0] = 2.0 ** lod / sizes[0]
        if k > 1:
            ddy[:, 1] = 2.0 ** lod / sizes[1] * rng.uniform(0.3, 1.0, n)
    ddx = ddx.astype(np.float32).astype(np.float64)
    ddy = ddy.astype(np.float32).astype(np.float64)
    want = S.sample(tex, desc, coords, ddx=ddx, ddy=ddy, dtype=np.float32)
    got = gl_sample(gl_context, tex, desc, "grad", coords, ddx=ddx, ddy=ddy)
    # llvmpipe's LOD from gradients is within GL_LOD_ERROR of log2 (test_lod_from_gradients)
    check(f"SampleGrad {kind}", got, want, tolerance(tex, desc) + GL_LOD_ERROR)


def test_known_differences_from_gl(gl_context):
    """Pins where llvmpipe and D3D choose differently (docs/textures.md lists them)."""
    levels = [np.full((4, 4), 0.0, np.float32), np.full((2, 2), 1.0, np.float32),
              np.full((1, 1), 2.0, np.float32)]
    tex = Texture.from_levels("2d", "R32_FLOAT", levels)
    desc = SamplerDesc(Filter="MIN_MAG_MIP_POINT")
    coords = np.full((2, 2), 0.5)
    lod = np.array([0.5, 1.5])
    # D3D: floor(LOD + 0.5) -> levels 1, 2.  The GL spec: ceil(LOD + 0.5) - 1 -> 0, 1;
    # llvmpipe rounds half to even -> 0, 2.
    assert S.sample(tex, desc, coords, lod=lod)[:, 0].tolist() == [1.0, 2.0]
    assert gl_sample(gl_context, tex, desc, "lod", coords, lod=lod)[:, 0].tolist() == [0.0, 2.0]
    arr = Texture.from_levels("2d", "R32_FLOAT", [np.arange(4, dtype=np.float32).reshape(
        4, 1, 1)], array=True)
    sl = np.array([[0.5, 0.5, 0.5], [0.5, 0.5, 2.5]])
    # D3D: round half to even -> slices 0, 2.  The GL spec says floor(r + 0.5) -> 1, 3, but
    # llvmpipe rounds half to even as D3D does.
    assert S.sample(arr, desc, sl, lod=0.0)[:, 0].tolist() == [0.0, 2.0]
    assert gl_sample(gl_context, arr, desc, "lod", sl, lod=0.0)[:, 0].tolist() == [0.0, 2.0]
    # The GL spec magnifies for LOD <= 0.5 when MAG is LINEAR and MIN is POINT with a mip
    # filter (c = 0.5); D3D only for LOD <= 0.  llvmpipe does as D3D: point at LOD 0.25.
    ramp = Texture.from_levels("1d", "R32_FLOAT", [np.array([0, 1, 2, 3], np.float32),
                                                   np.array([0, 1], np.float32),
                                                   np.array([0], np.float32)])
    mixed = SamplerDesc(Filter="MIN_POINT_MAG_LINEAR_MIP_POINT")
    u = np.array([[0.3]])  # texel position 1.2: point -> texel 1, linear -> 0.7
    assert S.sample(ramp, mixed, u, lod=0.25)[0, 0] == 1.0
    assert gl_sample(gl_context, ramp, mixed, "lod", u, lod=0.25)[0, 0] == 1.0


def test_report_worst_cases():
    """Printed with -s: the worst |GL - NumPy| per group and its tolerance."""
    for group, (err, tol) in sorted(WORST.items()):
        print(f"{group:40s} worst {err:.3g}  tolerance {tol:.3g}  ({err / tol:.0%})")
