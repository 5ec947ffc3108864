"""MINIMUM_*/MAXIMUM_* (min/max reduction) filters: the NumPy reference against hand-computed
texels, and against OpenGL's GL_TEXTURE_REDUCTION_MODE_ARB (ARB_texture_filter_minmax, which
llvmpipe has).

The reduction (D3D11.2 min/max filtering, ARB_texture_filter_minmax alike) returns the
component-wise min or max of the texels the filter would weight with a non-zero weight, so no
weights enter the result: at coordinates and LODs kept >= 0.1 texel (and 0.05 LOD) from where
the footprint changes, both sides pick texels from one and the same set, and must agree
exactly (tolerance 0 on R32_FLOAT: results are stored texels).
"""

from __future__ import annotations

import numpy as np
import pytest
from test_texture_gl import KINDS, make_texture, safe_coords, safe_lods
from texture_gl_kit import gl_sample

from hlslc.texture import sample as S
from hlslc.texture.formats import lookup
from hlslc.texture.sampler import FILTERS, SamplerDesc, load_samplers
from hlslc.texture.texture import Texture

R32 = lookup("R32_FLOAT")
# a 4x4 single-level texture, texel (x, y) = 10 y + x (row 0 on top)
GRID = (10.0 * np.arange(4)[:, None] + np.arange(4)[None, :])[..., None]


def grid() -> Texture:
    return Texture.from_levels("2d", R32, [GRID.astype(np.float32)])


def test_filter_codes_follow_d3d12_reduction_bits():
    # D3D12_ENCODE_BASIC_FILTER: reduction type in bits 7-8 (MINIMUM 2, MAXIMUM 3)
    assert FILTERS["MINIMUM_MIN_MAG_MIP_POINT"] == 0x100
    assert FILTERS["MAXIMUM_MIN_MAG_MIP_LINEAR"] == 0x195
    assert FILTERS["MAXIMUM_ANISOTROPIC"] == 0x1D5
    d = SamplerDesc(Filter="D3D12_FILTER_MINIMUM_MIN_MAG_LINEAR_MIP_POINT")
    assert (d.reduction, d.comparison, d.min_linear, d.mip_linear) == ("min", False, True, False)
    assert SamplerDesc(Filter="COMPARISON_MIN_MAG_MIP_LINEAR").reduction is None
    assert SamplerDesc().reduction is None


def test_linear_footprint_hand_computed():
    # u = 1.75/4, v = 2.25/4: u*4 - 0.5 = 1.25 -> x taps 1, 2 weighted 0.75, 0.25;
    # v*4 - 0.5 = 1.75 -> y taps 1, 2 weighted 0.25, 0.75
    coords = np.array([[1.75 / 4, 2.25 / 4]])
    lo = S.sample(grid(), SamplerDesc(Filter="MINIMUM_MIN_MAG_MIP_LINEAR"), coords, lod=[0.0])
    hi = S.sample(grid(), SamplerDesc(Filter="MAXIMUM_MIN_MAG_MIP_LINEAR"), coords, lod=[0.0])
    avg = S.sample(grid(), SamplerDesc(Filter="MIN_MAG_MIP_LINEAR"), coords, lod=[0.0])
    assert lo[0, 0] == 11.0 and hi[0, 0] == 22.0
    assert avg[0, 0] == pytest.approx(0.75 * 0.25 * 11 + 0.25 * 0.25 * 12 + 0.75 * 0.75 * 21
                                      + 0.25 * 0.75 * 22)
    # the defaults of absent components: G, B = 0 and A = 1 for R32_FLOAT
    assert lo[0, 1:].tolist() == [0.0, 0.0, 1.0]


def test_point_filter_and_zero_weight_taps():
    # point: one texel, min = max = it
    c = np.array([[2.3 / 4, 0.6 / 4]])
    for f in ("MINIMUM_MIN_MAG_MIP_POINT", "MAXIMUM_MIN_MAG_MIP_POINT"):
        assert S.sample(grid(), SamplerDesc(Filter=f), c, lod=[0.0])[0, 0] == 2.0
    # linear exactly on texel (1, 2)'s centre: the other taps have weight 0 and are left out
    c = np.array([[1.5 / 4, 2.5 / 4]])
    for f in ("MINIMUM_MIN_MAG_MIP_LINEAR", "MAXIMUM_MIN_MAG_MIP_LINEAR"):
        assert S.sample(grid(), SamplerDesc(Filter=f), c, lod=[0.0])[0, 0] == 21.0
    # BORDER taps count as texels: at u = 0 the left taps read BorderColor
    d = SamplerDesc(Filter="MINIMUM_MIN_MAG_MIP_LINEAR", AddressU="BORDER",
                    BorderColor=(-5.0, 0, 0, 1))
    assert S.sample(grid(), d, np.array([[0.0, 1.75 / 4]]), lod=[0.0])[0, 0] == -5.0


def test_mip_linear_takes_both_levels():
    # level 0 = GRID, level 1 (2x2) set by hand to values below / above every level-0 texel
    l1 = np.array([[[-1.0], [-2.0]], [[100.0], [101.0]]], np.float32)
    tex = Texture.from_levels("2d", R32, [GRID.astype(np.float32), l1])
    c = np.array([[0.3, 0.2]])  # level 1 point tap (0, 0) = -1; level 0 taps near (1, 0)
    mn = S.sample(tex, SamplerDesc(Filter="MINIMUM_MIN_MAG_POINT_MIP_LINEAR"), c, lod=[0.5])
    mx = S.sample(tex, SamplerDesc(Filter="MAXIMUM_MIN_MAG_POINT_MIP_LINEAR"), c, lod=[0.5])
    assert mn[0, 0] == -1.0 and mx[0, 0] == 1.0  # level 0 point texel (1, 0) = 1
    # MIP_POINT at LOD 0.5 (rounds up to level 1) sees level 1 only
    one = S.sample(tex, SamplerDesc(Filter="MAXIMUM_MIN_MAG_MIP_POINT"), c, lod=[0.5])
    assert one[0, 0] == -1.0


def test_sampler_file_accepts_reduction_filters(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text('[gMin]\nFilter = "MINIMUM_MIN_MAG_MIP_LINEAR"\n')
    assert load_samplers(str(p))["gMin"].reduction == "min"


# MIP_POINT filters whose MIN and MAG agree.  The mixed ones (MIN_POINT_MAG_LINEAR_MIP_POINT,
# MIN_LINEAR_MAG_MIP_POINT) are not compared: with a reduction mode set, llvmpipe (Mesa 22.3)
# filters 20-35 of 256 lanes with the other filter than its own weighted-average path picks
# (measured; the weighted-average agreement of those filters holds, tests/test_texture_gl.py).
BASES = ("MIN_MAG_MIP_POINT", "MIN_MAG_LINEAR_MIP_POINT")


@pytest.mark.gl
@pytest.mark.parametrize("kind, array", KINDS, ids=str)
@pytest.mark.parametrize("red", ["MINIMUM", "MAXIMUM"])
def test_agrees_with_gl_reduction_mode(gl_context, kind, array, red):
    """MIP_POINT filters: one level's footprint on both sides, exact agreement."""
    for i, base in enumerate(BASES):
        tex = make_texture(kind, array, seed=17 + i)
        desc = SamplerDesc(Filter=f"{red}_{base}", AddressU="WRAP", AddressV="MIRROR",
                           AddressW="CLAMP")
        rng = np.random.default_rng(300 + i)
        coords = safe_coords(rng, tex, 256, gather=True)
        lod = safe_lods(rng, desc, 256)
        want = S.sample(tex, desc, coords, lod=lod, dtype=np.float32)
        got = gl_sample(gl_context, tex, desc, "lod", coords, lod=lod)
        bad = np.abs(got - want).max(axis=1) > 0
        assert not bad.any(), (f"{desc.Filter} {kind}: {int(bad.sum())} of 256 lanes differ, "
                               f"first {coords[bad][0]} lod {lod[bad][0]}: GL {got[bad][0]} "
                               f"NumPy {want[bad][0]}")


@pytest.mark.gl
@pytest.mark.parametrize("kind, array", [("1d", False), ("2d", False), ("3d", False)], ids=str)
@pytest.mark.parametrize("red", ["MINIMUM", "MAXIMUM"])
def test_known_difference_mip_linear(gl_context, kind, array, red):
    """MIP_LINEAR: D3D (and the Vulkan / ARB wording, "the texels of the footprint with
    non-zero weight") reduce over both levels; llvmpipe reduces each level and then *blends*
    the two results by the LOD fraction (measured).  Pinned: GL = (1 - f) r(a) + f r(b) with
    r the reference's MIP_POINT reduction at levels a = floor(LOD), b = a + 1, within the
    mip-blend weight's tolerance 2^-9 x spread (D3D 8.8 fixed point vs GL float, as in
    test_texture_gl); and the reference's whole-footprint value differs from it."""
    tex = make_texture(kind, array, seed=29)
    base = "MIN_MAG_MIP_LINEAR"
    desc = SamplerDesc(Filter=f"{red}_{base}", AddressU="WRAP", AddressV="WRAP",
                       AddressW="WRAP")
    rng = np.random.default_rng(41)
    coords = safe_coords(rng, tex, 256, gather=True)
    top = tex.levels - 1
    lod = rng.integers(0, top, 256) + rng.uniform(0.1, 0.9, 256)
    got = gl_sample(gl_context, tex, desc, "lod", coords, lod=lod)
    point = SamplerDesc(Filter=f"{red}_MIN_MAG_LINEAR_MIP_POINT", AddressU="WRAP",
                        AddressV="WRAP", AddressW="WRAP")
    a = np.floor(lod)
    ra = S.sample(tex, point, coords, lod=a)
    rb = S.sample(tex, point, coords, lod=a + 1)
    f = (lod - a)[:, None]
    model = (1 - f) * ra + f * rb
    spread = float(np.ptp(np.concatenate([tex.values(k).ravel() for k in range(tex.levels)])))
    assert np.abs(got - model).max() <= 2.0 ** -9 * spread + 1e-6
    ours = S.sample(tex, desc, coords, lod=lod)
    pick = np.minimum if red == "MINIMUM" else np.maximum
    assert np.array_equal(ours, pick(ra, rb))  # whole footprint = reduce of both levels
    assert np.abs(ours - got).max() > 0.01  # the difference is real on this data
