"""A textured scene on both backends (docs/textures.md): a tiled ground grid as in Luna's
chapter 9, its pixel shader `gDiffuseMap.Sample(gsamAnisotropicWrap, pin.TexC)` rendered on GL
(real rasterization, the driver's own derivatives) and evaluated on NumPy over a G-buffer of
the same pixels (texture coordinates from the ray-plane intersection at each pixel centre,
lanes in 2x2 quad order, so Sample takes its LOD from quad derivatives as a GPU does).

The two images must agree on every pixel of every fully covered quad within the documented
tolerance: the SampleLevel bound (1/255 + 3 x 2^-9 for RGBA8 trilinear) plus llvmpipe's LOD
error from derivatives (0.045, measured by test_texture_gl.py::test_lod_from_gradients) times
the texel spread.  With HLSLC_WRITE_FIGURES=1 the test writes docs/images/textures_scene.png:
GL, NumPy and the diff heatmap of hlslc.scene.images side by side.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from hlslc.compiler import Options, compile_source
from hlslc.reference.scene import look_at_lh, perspective_fov_lh
from hlslc.run.np import load_function
from hlslc.run.np_texture import quad_order
from hlslc.texture.sampler import SamplerDesc
from hlslc.texture.texture import Texture

SCENE_HLSL = """
cbuffer cbPass : register(b0)
{
    float4x4 gViewProj;
};

struct VertexOut
{
    float4 PosH : SV_POSITION;
    float2 TexC : TEXCOORD;
};

Texture2D gDiffuseMap : register(t0);
SamplerState gsamAnisotropicWrap : register(s4);

VertexOut VS(float3 PosL : POSITION, float2 TexC : TEXCOORD)
{
    VertexOut vout;
    vout.PosH = mul(float4(PosL, 1.0f), gViewProj);
    vout.TexC = TexC;
    return vout;
}

float4 PS(VertexOut pin) : SV_Target
{
    return gDiffuseMap.Sample(gsamAnisotropicWrap, pin.TexC);
}
"""

W, H = 256, 192
HALF = 20.0  # the grid spans [-HALF, HALF] in x and z
TILE = 0.5  # texture repeats per world unit
EYE, TARGET = np.array([0.0, 2.0, -6.0]), np.array([0.0, 0.0, 6.0])
REPO = Path(__file__).resolve().parent.parent


def brick_texture() -> Texture:
    """A 64x64 RGBA8 brick pattern (procedural, ours) with its full mip chain."""
    y, x = np.mgrid[0:64, 0:64]
    row = y // 8
    mortar = (y % 8 == 0) | (((x + 8 * (row % 2)) % 16) == 0)
    rng = np.random.default_rng(3)
    tint = rng.uniform(0.75, 1.0, (8, 4))[row % 8, (x // 16) % 4]
    rgb = np.where(mortar[..., None], [0.8, 0.8, 0.75],
                   np.stack([0.62 * tint, 0.28 * tint, 0.2 * tint], -1))
    rgba = np.concatenate([rgb, np.ones((64, 64, 1))], -1)
    return Texture.with_mips("2d", "R8G8B8A8_UNORM", rgba)


def view_proj() -> np.ndarray:
    return look_at_lh(EYE, TARGET, np.array([0.0, 1.0, 0.0])) @ \
        perspective_fov_lh(np.radians(60.0), W / H, 0.1, 100.0)


def gbuffer():
    """Per pixel (row-major, row 0 on top): texture coordinates where the pixel centre's ray
    meets the grid, and whether it does."""
    inv = np.linalg.inv(view_proj())
    ys, xs = np.mgrid[0:H, 0:W]
    ndc_x = (xs + 0.5) / W * 2 - 1
    ndc_y = 1 - (ys + 0.5) / H * 2
    near = np.stack([ndc_x, ndc_y, np.zeros_like(ndc_x), np.ones_like(ndc_x)], -1) @ inv
    far = np.stack([ndc_x, ndc_y, np.ones_like(ndc_x), np.ones_like(ndc_x)], -1) @ inv
    near = near[..., :3] / near[..., 3:]
    far = far[..., :3] / far[..., 3:]
    d = far - near
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -near[..., 1] / d[..., 1]
    p = near + t[..., None] * d
    hit = (t > 0) & (np.abs(p[..., 0]) < HALF) & (np.abs(p[..., 2]) < HALF)
    uv = np.stack([p[..., 0], p[..., 2]], -1) * TILE
    return np.where(hit[..., None], uv, 0.0), hit


def render_gl(ctx, module, tex, samp) -> np.ndarray:
    from hlslc.run.gl import compile_pair, render_glsl
    from hlslc.texture.gl import bind_records

    vs, ps = compile_pair(module.vs, module.ps)
    grid = np.array([[-HALF, 0, -HALF], [HALF, 0, -HALF], [HALF, 0, HALF], [-HALF, 0, HALF]])
    vertices = {"POSITION": grid.astype(np.float32),
                "TEXCOORD": (grid[:, [0, 2]] * TILE).astype(np.float32)}
    indices = np.array([0, 2, 1, 0, 3, 2], np.int32)
    cache = bind_records(ps.resources, {"gDiffuseMap": tex, "gsamAnisotropicWrap": samp})
    try:
        img = render_glsl(vs, ps, [(vertices, indices, {"gViewProj": view_proj()})], (W, H))
    finally:
        for _, obj in cache.values():
            obj.release()
    return np.asarray(img)


class _Pair:
    def __init__(self, vs, ps):
        self.vs, self.ps = vs, ps


@pytest.mark.gl
def test_textured_grid_gl_beside_numpy(gl_context):
    vs = compile_source(SCENE_HLSL, "scene.hlsl", Options(entry="VS", profile="vs_5_0")).module
    ps = compile_source(SCENE_HLSL, "scene.hlsl", Options(entry="PS", profile="ps_5_0")).module
    tex = brick_texture()
    samp = SamplerDesc(Filter="ANISOTROPIC", AddressU="WRAP", AddressV="WRAP", MaxAnisotropy=8)
    gl_img = render_gl(gl_context, _Pair(vs, ps), tex, samp)
    uv, hit = gbuffer()
    order = quad_order(W, H)
    ev = load_function(ps, "PS", dtype="float32")
    lanes = {"pin.PosH": np.zeros((W * H, 4), np.float32),
             "pin.TexC": uv.reshape(-1, 2)[order].astype(np.float32)}
    out = ev(lanes, {}, resources={"gDiffuseMap": tex, "gsamAnisotropicWrap": samp},
             quads=True)["return"]
    np_img = np.zeros((W * H, 4), np.float32)
    np_img[order] = out
    np_img = np.where(hit[..., None], np_img.reshape(H, W, 4), 0.0)  # the sky is empty
    covered = (gl_img[..., 3] > 0.5) & hit
    quad_ok = covered.reshape(H // 2, 2, W // 2, 2).all(axis=(1, 3))
    mask = np.repeat(np.repeat(quad_ok, 2, 0), 2, 1)
    assert mask.mean() > 0.4, "the grid should cover much of the image"
    err = np.abs(gl_img - np_img)[mask][:, :3]
    vals = tex.values(0)[..., :3]
    spread = float(vals.max() - vals.min())
    tol = 1 / 255 + 3 * 2.0 ** -9 + 0.045 * spread
    worst = float(err.max())
    print(f"textured grid: {int(mask.sum())} pixels compared, worst |GL - NumPy| = {worst:.4g}, "
          f"mean {float(err.mean()):.2g}, tolerance {tol:.4g}")
    if os.environ.get("HLSLC_WRITE_FIGURES"):
        from hlslc.scene.images import diff_heatmap, diff_steps, write_rgb8

        out_dir = REPO / "docs" / "images"
        to8 = lambda a: (np.clip(a[..., :3], 0, 1) * 255 + 0.5).astype(np.uint8)  # noqa: E731
        heat = diff_heatmap(diff_steps(to8(gl_img * mask[..., None]),
                                       to8(np_img * mask[..., None])))
        gap = np.full((H, 4, 3), 255, np.uint8)
        write_rgb8(str(out_dir / "textures_scene.png"),
                   np.concatenate([to8(gl_img), gap, to8(np_img), gap, heat], axis=1))
    assert worst <= tol
