"""Textures through the runtimes and `hlslc eval`: binding from NPZ mips, image files and
sampler files, pixel-quad derivatives on NumPy, and the errors a user gets.

The expected values come from the sampling reference (hlslc.texture.sample, itself checked
against the scalar oracle in test_texture_reference.py) or from derivatives worked out by
hand for linear functions of the pixel position.
"""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from hlslc.compiler import compile_source
from hlslc.run.np import load_function
from hlslc.run.np_texture import quad_order
from hlslc.texture import sample as S
from hlslc.texture.sampler import SamplerDesc
from hlslc.texture.texture import Texture

SHADER = """
Texture2D gDiffuseMap : register(t0);
Texture2DArray gLayers : register(t1);
SamplerState gsamLinear : register(s0);

float4 Level(float2 uv, float lod) { return gDiffuseMap.SampleLevel(gsamLinear, uv, lod); }
float4 Implicit(float2 uv) { return gDiffuseMap.Sample(gsamLinear, uv); }
float4 Biased(float2 uv) { return gDiffuseMap.SampleBias(gsamLinear, uv, 1.5); }
float4 Texel(int2 p) { return gDiffuseMap.Load(int3(p, 1)) + gLayers.Load(int4(p, 1, 0)); }
uint3 Size(uint mip)
{
    uint w, h, levels;
    gDiffuseMap.GetDimensions(mip, w, h, levels);
    return uint3(w, h, levels);
}
float4 Derivs(float2 p)
{
    float f = p.x * p.x + 3.0 * p.y;
    return float4(ddx(f), ddy(f), ddx_fine(f), ddy_fine(f));
}
"""


def _module():
    return compile_source(SHADER, "t.hlsl").module


def _tex(seed=0, size=16):
    rng = np.random.default_rng(seed)
    return Texture.with_mips("2d", "R8G8B8A8_UNORM",
                             rng.integers(0, 256, (size, size, 4)).astype(np.uint8))


def test_sample_level_load_and_dimensions_on_numpy():
    m = _module()
    tex = _tex()
    arr = Texture.with_mips("2d", "R32_FLOAT", np.random.default_rng(1).random((3, 16, 16, 1)),
                            array=True)
    samp = SamplerDesc(AddressU="WRAP", AddressV="MIRROR")
    res = {"gDiffuseMap": tex, "gLayers": arr, "gsamLinear": samp}
    rng = np.random.default_rng(2)
    uv = rng.uniform(-2, 3, (200, 2))
    lod = rng.uniform(-1, 5, 200)
    got = load_function(m, "Level", dtype="float64")({"uv": uv, "lod": lod},
                                                       resources=res)["return"]
    assert np.array_equal(got, S.sample(tex, samp, uv, lod=lod))
    p = rng.integers(-1, 9, (50, 2))
    got = load_function(m, "Texel", dtype="float64")({"p": p}, resources=res)["return"]
    want = S.load(tex, p, 1) + S.load(arr, np.c_[p, np.ones(50, int)], 0)
    assert np.array_equal(got, want)
    size = load_function(m, "Size")({"mip": np.array([0, 1, 4, 7], np.uint32)},
                                    resources=res)["return"]
    assert size.tolist() == [[16, 16, 5], [8, 8, 5], [1, 1, 5], [0, 0, 5]]


def test_derivatives_over_quads():
    """f = x^2 + 3y on pixel centres: coarse ddx is (x+1)^2 - x^2 at the quad's left column,
    fine ddx per row (the same here), ddy = 3 everywhere."""
    w, h = 8, 6
    ys, xs = np.mgrid[0:h, 0:w]
    p = np.stack([xs + 0.5, ys + 0.5], -1).reshape(-1, 2)
    order = quad_order(w, h)
    out = load_function(_module(), "Derivs", dtype="float64")({"p": p[order]},
                                                                quads=True)["return"]
    img = np.zeros((w * h, 4))
    img[order] = out
    img = img.reshape(h, w, 4)
    left = (xs // 2) * 2 + 0.5
    assert np.allclose(img[..., 0], (left + 1) ** 2 - left ** 2)
    assert np.allclose(img[..., 1], 3.0) and np.allclose(img[..., 3], 3.0)
    assert np.allclose(img[..., 2], (left + 1) ** 2 - left ** 2)


def test_implicit_lod_from_quads():
    m = _module()
    tex = _tex(3, 32)
    samp = SamplerDesc(AddressU="WRAP", AddressV="WRAP")
    w, h = 16, 16
    ys, xs = np.mgrid[0:h, 0:w]
    scale = 0.11  # texture coordinates per pixel: log2(0.11 * 32) = 1.82
    uv = np.stack([(xs + 0.5) * scale, (ys + 0.5) * scale * 0.5], -1).reshape(-1, 2)
    order = quad_order(w, h)
    ev = load_function(m, "Implicit", dtype="float64")
    got = ev({"uv": uv[order]}, resources={"gDiffuseMap": tex, "gsamLinear": samp},
             quads=True)["return"]
    n = w * h
    want = S.sample(tex, samp, uv[order], ddx=np.tile([scale, 0.0], (n, 1)),
                    ddy=np.tile([0.0, scale * 0.5], (n, 1)))
    assert np.allclose(got, want, atol=1e-12)
    biased = load_function(m, "Biased", dtype="float64")(
        {"uv": uv[order]}, resources={"gDiffuseMap": tex, "gsamLinear": samp},
        quads=True)["return"]
    want = S.sample(tex, samp, uv[order], ddx=np.tile([scale, 0.0], (n, 1)),
                    ddy=np.tile([0.0, scale * 0.5], (n, 1)), bias=np.full(n, 1.5))
    assert np.allclose(biased, want, atol=1e-12)


def test_derivatives_without_quads_are_a_clear_error():
    from hlslc.run.np_texture import QuadError

    ev = load_function(_module(), "Implicit")
    with pytest.raises(QuadError, match="Sample .its LOD comes from derivatives.* needs the "
                                        "lanes to be 2x2 pixel quads"):
        ev({"uv": np.zeros((8, 2))}, resources={"gDiffuseMap": _tex()})


def test_binding_errors():
    ev = load_function(_module(), "Level")
    args = {"uv": np.zeros((4, 2)), "lod": np.zeros(4)}
    with pytest.raises(ValueError, match="'gDiffuseMap' .Texture2D<float4>. is not bound"):
        ev(args)
    cube = Texture.from_levels("cube", "R32_FLOAT", [np.zeros((6, 2, 2), np.float32)])
    with pytest.raises(ValueError, match="declared Texture2D<float4> but the data given is a "
                                         "cube texture"):
        ev(args, resources={"gDiffuseMap": cube})
    with pytest.raises(ValueError, match="no texture or sampler named 'gOther'"):
        ev(args, resources={"gDiffuseMap": _tex(), "gOther": _tex()})


def _hlslc(*args, cwd):
    return subprocess.run([sys.executable, "-m", "hlslc", *args], cwd=cwd, capture_output=True,
                          text=True, timeout=120)


@pytest.mark.parametrize("backend", ["numpy", pytest.param("gl", marks=pytest.mark.gl)])
def test_eval_binds_npz_mips_and_a_sampler_file(tmp_path, backend, request):
    if backend == "gl":
        request.getfixturevalue("gl_context")
    (tmp_path / "t.hlsl").write_text(SHADER)
    tex = _tex(4)
    rng = np.random.default_rng(5)
    uv = rng.uniform(-1, 2, (64, 2)).astype(np.float32)
    lod = rng.uniform(0.1, 0.4, 64).astype(np.float32)
    mips = {f"gDiffuseMap.mip{k}": tex.codes[k][0, 0] for k in range(tex.levels)}
    np.savez(tmp_path / "in.npz", uv=uv, lod=lod, **mips)
    (tmp_path / "s.toml").write_text('[gsamLinear]\nFilter = "MIN_MAG_MIP_LINEAR"\n'
                                     'AddressU = "WRAP"\nAddressV = "BORDER"\n'
                                     'BorderColor = [1, 0, 0, 1]\n')
    r = _hlslc("eval", "t.hlsl", "-F", "Level", "--backend", backend, "--inputs", "in.npz",
               "--samplers", "s.toml", "-o", "out.npz", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    got = np.load(tmp_path / "out.npz")["return"]
    desc = SamplerDesc(AddressU="WRAP", AddressV="BORDER", BorderColor=(1, 0, 0, 1))
    want = S.sample(tex, desc, uv, lod=lod)
    # numpy: the reference itself (float32); gl: 1/255 + 3 x 2^-9 (docs/textures.md)
    tol = 1e-6 if backend == "numpy" else 1 / 255 + 3 * 2.0 ** -9
    assert np.abs(got - want).max() <= tol


def test_eval_texture_from_image_and_errors(tmp_path):
    from PIL import Image

    (tmp_path / "t.hlsl").write_text(SHADER)
    rgb = np.random.default_rng(6).integers(0, 256, (8, 8, 3)).astype(np.uint8)
    Image.fromarray(rgb).save(tmp_path / "brick.png")
    p = np.array([[1, 2], [3, 0]], np.int32)
    np.savez(tmp_path / "in.npz", p=p, **{"gLayers.mip0": np.zeros((2, 4, 4, 4), np.float32)})
    r = _hlslc("eval", "t.hlsl", "-F", "Texel", "--inputs", "in.npz", "--texture",
               "gDiffuseMap=brick.png", "-o", "out.npz", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    got = np.load(tmp_path / "out.npz")["return"]
    tex = Texture.with_mips("2d", "R8G8B8A8_UNORM",
                            np.concatenate([rgb, np.full((8, 8, 1), 255, np.uint8)], -1))
    assert np.array_equal(got, S.load(tex, p, 1).astype(np.float32))
    r = _hlslc("eval", "t.hlsl", "-F", "Implicit", "--inputs", "in.npz", "-o", "o2.npz",
               cwd=tmp_path)
    assert r.returncode == 1 and "unknown input 'p'" in r.stderr
    np.savez(tmp_path / "uv.npz", uv=np.zeros((4, 2), np.float32))
    r = _hlslc("eval", "t.hlsl", "-F", "Implicit", "--inputs", "uv.npz", "--texture",
               "gDiffuseMap=brick.png", "-o", "o3.npz", cwd=tmp_path)
    assert r.returncode == 1 and r.stderr.startswith("hlslc: error: function 'Implicit': "
                                                     "Sample (its LOD comes from derivatives")
    assert "--quads" in r.stderr
    r = _hlslc("eval", "t.hlsl", "-F", "Implicit", "--inputs", "uv.npz", "--texture",
               "gDiffuseMap=brick.png", "--quads", "-o", "o4.npz", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    (tmp_path / "bad.toml").write_text('[gsamLinear]\nFilter = "LINEAR"\n')
    r = _hlslc("eval", "t.hlsl", "-F", "Implicit", "--inputs", "uv.npz", "--texture",
               "gDiffuseMap=brick.png", "--samplers", "bad.toml", "-o", "o5.npz",
               cwd=tmp_path)
    assert r.returncode == 1
    assert r.stderr.startswith("bad.toml:2:1: error: Filter = 'LINEAR' is not one of")
    r = _hlslc("eval", "t.hlsl", "-F", "Implicit", "--inputs", "uv.npz", "--texture",
               "gNope=brick.png", "-o", "o6.npz", cwd=tmp_path)
    assert r.returncode == 1 and "no texture named 'gNope'" in r.stderr


BUFFERS = """
struct MaterialData
{
    float4 DiffuseAlbedo;
    float3 FresnelR0;
    float Roughness;
    float4x4 MatTransform;
    uint DiffuseMapIndex;
};
StructuredBuffer<MaterialData> gMaterialData : register(t0, space1);

float4 F(uint i, out float r, out uint len)
{
    MaterialData m = gMaterialData[i];
    r = m.Roughness + m.MatTransform[1][2];
    uint n, stride;
    gMaterialData.GetDimensions(n, stride);
    len = n * 1000 + stride;
    return m.DiffuseAlbedo * float(m.DiffuseMapIndex);
}
"""
MATERIAL = np.dtype([("DiffuseAlbedo", "<f4", (4,)), ("FresnelR0", "<f4", (3,)),
                     ("Roughness", "<f4"), ("MatTransform", "<f4", (4, 4)),
                     ("DiffuseMapIndex", "<u4")])


def _materials():
    rng = np.random.default_rng(7)
    mats = np.zeros(5, MATERIAL)
    mats["DiffuseAlbedo"] = rng.random((5, 4))
    mats["Roughness"] = rng.random(5)
    mats["MatTransform"] = rng.random((5, 4, 4))
    mats["DiffuseMapIndex"] = np.arange(5)
    return mats


def test_structured_buffer_from_a_record_array(tmp_path):
    """Elements by a per-lane index (out of range reads 0, as D3D's ld_structured does), the
    element count and the D3D structured stride (4*4 + 3*4 + 4 + 64 + 4 = 100 bytes)."""
    mats = _materials()
    (tmp_path / "b.hlsl").write_text(BUFFERS)
    i = np.array([0, 3, 4, 7], np.uint32)
    np.savez(tmp_path / "in.npz", i=i, gMaterialData=mats)
    r = _hlslc("eval", "b.hlsl", "-F", "F", "--dtype", "float64", "--inputs", "in.npz", "-o",
               "out.npz", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    out = np.load(tmp_path / "out.npz")
    ok = i < 5
    ic = np.where(ok, i, 0)
    want = mats["DiffuseAlbedo"][ic] * mats["DiffuseMapIndex"][ic][:, None]
    assert np.array_equal(out["return"], np.where(ok[:, None], want, 0))
    r_want = mats["Roughness"][ic].astype(np.float64) + mats["MatTransform"][ic, 1, 2]
    assert np.array_equal(out["r"], np.where(ok, r_want, 0))
    assert out["len"].tolist() == [5100] * 4
    bad = np.zeros(5, np.dtype([("DiffuseAlbedo", "<f4", (4,))]))
    np.savez(tmp_path / "bad.npz", i=i, gMaterialData=bad)
    r = _hlslc("eval", "b.hlsl", "-F", "F", "--inputs", "bad.npz", "-o", "o2.npz", cwd=tmp_path)
    assert r.returncode == 1
    assert "buffer 'gMaterialData': the record array has no field 'FresnelR0'" in r.stderr


@pytest.mark.gl
def test_structured_buffer_on_gl(gl_context):
    """The same record array on GL: D3D structured bytes (hlslc.texture.gl.pack_structured)
    read through the GLSL writer's accessors."""
    from hlslc.run.gl import load_function as gl_load

    m = compile_source(BUFFERS, "b.hlsl").module
    i = np.array([0, 3, 4, 7], np.uint32)
    res = {"gMaterialData": _materials()}
    got = gl_load(m, "F")({"i": i}, resources=res)
    want = load_function(m, "F")({"i": i}, resources=res)
    assert np.array_equal(got["len"], want["len"])
    assert np.allclose(got["return"], want["return"], atol=1e-6)


def test_sample_cmp_and_cube_sample_take_the_lod_from_quads():
    src = """
    Texture2D gShadowMap : register(t0);
    TextureCube gCubeMap : register(t1);
    SamplerComparisonState gsamShadow : register(s0);
    SamplerState gsamLinear : register(s1);
    float Shadow(float2 uv, float depth) { return gShadowMap.SampleCmp(gsamShadow, uv, depth); }
    float4 Sky(float3 dir) { return gCubeMap.Sample(gsamLinear, dir); }
    """
    m = compile_source(src, "q.hlsl").module
    rng = np.random.default_rng(9)
    shadow = Texture.with_mips("2d", "D32_FLOAT", rng.random((16, 16)).astype(np.float32))
    cube = Texture.with_mips("cube", "R16G16B16A16_FLOAT", rng.random((6, 8, 8, 4)))
    cmp = SamplerDesc(Filter="COMPARISON_MIN_MAG_MIP_LINEAR", ComparisonFunc="LESS_EQUAL")
    lin = SamplerDesc()
    w = h = 8
    ys, xs = np.mgrid[0:h, 0:w]
    order = quad_order(w, h)
    uv = (np.stack([xs * 0.09, ys * 0.05], -1).reshape(-1, 2))[order]
    depth = rng.random(w * h)
    res = {"gShadowMap": shadow, "gCubeMap": cube, "gsamShadow": cmp, "gsamLinear": lin}
    got = load_function(m, "Shadow", dtype="float64")({"uv": uv, "depth": depth},
                                                       resources=res, quads=True)["return"]
    n = w * h
    want = S.sample(shadow, cmp, uv, ddx=np.tile([0.09, 0.0], (n, 1)),
                    ddy=np.tile([0.0, 0.05], (n, 1)), compare=depth)
    assert np.allclose(got, want, atol=1e-12)
    dirs = np.stack([np.ones((h, w)), (xs - 3.5) * 0.2, (ys - 3.5) * 0.3], -1).reshape(-1, 3)
    got = load_function(m, "Sky", dtype="float64")({"dir": dirs[order]}, resources=res,
                                                    quads=True)["return"]
    want = S.sample(cube, lin, dirs[order], ddx=np.tile([0.0, 0.2, 0.0], (n, 1)),
                    ddy=np.tile([0.0, 0.0, 0.3], (n, 1)))
    assert np.allclose(got, want, atol=1e-12)


def test_conformance_header_errors_point_at_the_key(tmp_path):
    from hlslc.conform.case import load_case
    from hlslc.diagnostics import CompileError

    case = tmp_path / "cases" / "textures" / "bad.hlsl"
    case.parent.mkdir(parents=True)
    case.write_text('// function = "F"\n// executors = ["gl"]\n// [textures.gTex]\n'
                    '// format = "R8G8B8A8_UNORM"\n'
                    '// size = [8, 8]\n// [samplers.s0]\n// AdressU = "WRAP"\n'
                    '// [expect]\n// agree = true\n// reference = "numpy-float64"\n'
                    'float4 F(float2 uv) { return 0; }\n')
    with pytest.raises(CompileError) as info:
        load_case(str(case))
    assert str(info.value).startswith(f"{case}:7:4: error: unknown sampler field 'AdressU' in "
                                      "[samplers.s0]")


GATHERS = """
Texture2D gTex : register(t0);
Texture2D gDepth : register(t1);
SamplerState gsam : register(s0);
SamplerComparisonState gcmp : register(s1);
void F(float2 uv, float ref, out float4 g, out float4 b, out float4 a, out float4 c,
       out float4 o)
{
    g = gTex.GatherGreen(gsam, uv);
    b = gTex.GatherBlue(gsam, uv, int2(1, -1));
    a = gTex.GatherAlpha(gsam, uv);
    c = gDepth.GatherCmp(gcmp, uv, ref);
    o = float4(0, 0, 0, 0);
    [unroll] for (int k = 0; k < 2; ++k)
        o += gTex.SampleLevel(gsam, uv, 0.0, int2(k, 1 - k));
}
float L(float2 uv)
{
    float clamped = gTex.CalculateLevelOfDetail(gsam, uv);
    return clamped + 10 * gTex.CalculateLevelOfDetailUnclamped(gsam, uv);
}
"""


def _gather_setup():
    m = compile_source(GATHERS, "g.hlsl").module
    rng = np.random.default_rng(10)
    tex = Texture.with_mips("2d", "R8G8B8A8_UNORM", rng.random((4, 8, 4)))
    dep = Texture.with_mips("2d", "D32_FLOAT", rng.random((4, 8)).astype(np.float32))
    res = {"gTex": tex, "gDepth": dep, "gsam": SamplerDesc(AddressU="WRAP", AddressV="MIRROR"),
           "gcmp": SamplerDesc(Filter="COMPARISON_MIN_MAG_MIP_LINEAR", ComparisonFunc="LESS")}
    # texel positions 0.1 .. 0.4 texel from the centres: the 2x2 footprint is unambiguous
    f = 0.5 + np.where(rng.random((128, 2)) < 0.5, -1, 1) * rng.uniform(0.1, 0.4, (128, 2))
    uv = ((rng.integers(-8, 16, (128, 2)) + f) / np.array([8, 4])).astype(np.float32)
    return m, tex, dep, res, {"uv": uv, "ref": rng.random(128).astype(np.float32)}


def test_gather_channels_gather_cmp_and_lod_queries():
    m, tex, dep, res, ins = _gather_setup()
    out = load_function(m, "F", dtype="float64")(ins, resources=res)
    uv = ins["uv"].astype(np.float64)
    assert np.array_equal(out["g"], S.gather(tex, res["gsam"], uv, channel=1))
    assert np.array_equal(out["b"], S.gather(tex, res["gsam"], uv, channel=2,
                                             offset=np.tile([1, -1], (128, 1))))
    assert np.array_equal(out["c"], S.gather(dep, res["gcmp"], uv, compare=ins["ref"]))
    w, h = 8, 8
    ys, xs = np.mgrid[0:h, 0:w]
    uvq = np.stack([xs * 0.3, ys * 0.1], -1).reshape(-1, 2)[quad_order(w, h)]
    lod = load_function(m, "L", dtype="float64")({"uv": uvq}, resources=res,
                                                   quads=True)
    raw = np.log2(max(0.3 * 8, 0.1 * 4))  # 7.18.11 on the 8x4 level 0
    assert np.allclose(lod["return"], raw + 10 * raw)


@pytest.mark.gl
def test_gather_channels_and_gather_cmp_on_gl(gl_context):
    from hlslc.run.gl import load_function as gl_load

    m, _, _, res, ins = _gather_setup()
    a = load_function(m, "F")(ins, resources=res)
    b = gl_load(m, "F")(ins, resources=res)
    for key in ("g", "b", "a", "c"):  # texels and comparisons: exact but for float32 of c/255
        assert np.abs(a[key] - b[key]).max() <= 2e-7, key
    assert np.abs(a["o"] - b["o"]).max() <= 2 * (1 / 255 + 2 * 2.0 ** -9)  # two samples


def test_texture_arrays_indexed_per_lane():
    """`gMaps[i]` with a per-lane i (Luna ch. 16's material index through an instance): lanes
    are split by element, after the quad derivatives of Sample are taken on all lanes."""
    src = """
    Texture2D gMaps[3] : register(t0);
    SamplerState gsam : register(s0);
    float4 Level(float2 uv, uint i) { return gMaps[i].SampleLevel(gsam, uv, 1.25); }
    float4 Implicit(float2 uv, uint i) { return gMaps[i].Sample(gsam, uv); }
    float4 Texel(int2 p, uint i) { return gMaps[i].Load(int3(p, 0)); }
    """
    m = compile_source(src, "a.hlsl").module
    maps = [_tex(20 + k) for k in range(3)]
    samp = SamplerDesc(AddressU="WRAP", AddressV="WRAP")
    res = {"gMaps": maps, "gsam": samp}
    rng = np.random.default_rng(11)
    w = h = 8
    ys, xs = np.mgrid[0:h, 0:w]
    order = quad_order(w, h)
    uv = np.stack([xs * 0.07, ys * 0.05], -1).reshape(-1, 2)[order]
    idx = rng.integers(0, 3, w * h).astype(np.uint32)
    n = w * h
    got = load_function(m, "Level", dtype="float64")({"uv": uv, "i": idx}, resources=res)
    want = np.stack([S.sample(maps[k], samp, uv[j:j + 1], lod=1.25)[0]
                     for j, k in enumerate(idx)])
    assert np.allclose(got["return"], want, atol=1e-12)
    got = load_function(m, "Implicit", dtype="float64")({"uv": uv, "i": idx}, resources=res,
                                                         quads=True)
    dx, dy = np.tile([0.07, 0.0], (n, 1)), np.tile([0.0, 0.05], (n, 1))
    want = np.stack([S.sample(maps[k], samp, uv[j:j + 1], ddx=dx[:1], ddy=dy[:1])[0]
                     for j, k in enumerate(idx)])
    assert np.allclose(got["return"], want, atol=1e-12)
    p = rng.integers(0, 16, (n, 2)).astype(np.int32)
    got = load_function(m, "Texel", dtype="float64")({"p": p, "i": idx}, resources=res)
    want = np.stack([S.load(maps[k], p[j:j + 1], 0)[0] for j, k in enumerate(idx)])
    assert np.array_equal(got["return"], want)
    with pytest.raises(ValueError, match="resource array index 3 is out of range"):
        load_function(m, "Level")({"uv": uv, "i": np.full(n, 3, np.uint32)}, resources=res)


def test_bias_and_cmp_on_texture_arrays_indexed_per_lane():
    """SampleBias and SampleCmp with a per-lane `gMaps[i]` (the split path) give on each lane
    what `gMaps[k]` with a literal k gives there (the plain path)."""
    src = """
    Texture2D gMaps[2] : register(t0);
    SamplerState gsam : register(s0);
    SamplerComparisonState gcmp : register(s1);
    float4 Bias(float2 uv, uint i) { return gMaps[i].SampleBias(gsam, uv, 0.75); }
    float Cmp(float2 uv, uint i) { return gMaps[i].SampleCmp(gcmp, uv, 0.5); }
    float4 Bias0(float2 uv) { return gMaps[0].SampleBias(gsam, uv, 0.75); }
    float4 Bias1(float2 uv) { return gMaps[1].SampleBias(gsam, uv, 0.75); }
    float Cmp0(float2 uv) { return gMaps[0].SampleCmp(gcmp, uv, 0.5); }
    float Cmp1(float2 uv) { return gMaps[1].SampleCmp(gcmp, uv, 0.5); }
    """
    m = compile_source(src, "a.hlsl").module
    maps = [_tex(30 + k) for k in range(2)]
    res = {"gMaps": maps, "gsam": SamplerDesc(AddressU="WRAP", AddressV="WRAP"),
           "gcmp": SamplerDesc(Filter="COMPARISON_MIN_MAG_MIP_LINEAR", ComparisonFunc="LESS")}
    w = h = 8
    ys, xs = np.mgrid[0:h, 0:w]
    uv = np.stack([xs * 0.09, ys * 0.06], -1).reshape(-1, 2)[quad_order(w, h)]
    # Whole quads share an index, as a draw's per-instance material index does.
    idx = np.repeat(np.arange(w * h // 4) % 2, 4).astype(np.uint32)
    for fn in ("Bias", "Cmp"):
        got = load_function(m, fn, dtype="float64")({"uv": uv, "i": idx}, resources=res,
                                                    quads=True)["return"]
        for k in (0, 1):
            one = load_function(m, f"{fn}{k}", dtype="float64")({"uv": uv}, resources=res,
                                                                quads=True)["return"]
            assert np.array_equal(got[idx == k], one[idx == k]), (fn, k)
