"""The vectorized sampling reference (hlslc.texture) against the scalar oracle and the spec.

* Formats: decode / encode values stated by the D3D11.3 spec (3.2.3) are pinned.
* Property tests (Hypothesis; the seed is printed in the report header, see conftest.py):
  random textures, sizes, coordinates, address modes, filters, LODs, derivatives, offsets,
  comparison functions, cube directions and array slices; every lane of the vectorized
  `sample` / `gather` / `load` must equal tests/texture_oracle.py (a scalar float64 reading of
  the same spec sections) to 1e-12 -- both use the same 8-bit fixed-point weights, so they
  agree to rounding.
* Invariants of 7.18.16.3: point sampling returns a texel exactly; a filtered result lies in
  the range of the texture's texels.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import texture_oracle as oracle
from hypothesis import given, settings
from hypothesis import strategies as st

from hlslc.texture import formats as F
from hlslc.texture import sample as S
from hlslc.texture.sampler import ADDRESS_MODES, COMPARISON_FUNCS, SamplerDesc
from hlslc.texture.texture import Texture

BASE_FILTERS = ("MIN_MAG_MIP_POINT", "MIN_MAG_POINT_MIP_LINEAR", "MIN_POINT_MAG_LINEAR_MIP_POINT",
                "MIN_POINT_MAG_MIP_LINEAR", "MIN_LINEAR_MAG_MIP_POINT",
                "MIN_LINEAR_MAG_POINT_MIP_LINEAR", "MIN_MAG_LINEAR_MIP_POINT",
                "MIN_MAG_MIP_LINEAR")


# --- formats (3.2.3) -----------------------------------------------------------------------------

def test_unorm_snorm_decode_follow_the_spec():
    r8 = F.lookup("R8_UNORM")
    assert F.decode(r8, np.array([[0], [255], [128]], np.uint8))[:, 0].tolist() == \
        [0.0, 1.0, 128 / 255]
    s8 = F.lookup("DXGI_FORMAT_R8_SNORM")
    got = F.decode(s8, np.array([[-128], [-127], [0], [127], [64]], np.int8))[:, 0]
    assert got.tolist() == [-1.0, -1.0, 0.0, 1.0, 64 / 127]  # two codes for -1 (3.2.3.3)
    # missing components read (0, 0, 0, 1)
    assert F.decode(r8, np.array([[255]], np.uint8)).tolist() == [[1.0, 0.0, 0.0, 1.0]]


def test_float_to_unorm_snorm_round_as_the_spec_says():
    r8 = F.lookup("R8_UNORM")
    # c * 255 + 0.5, truncated; NaN -> 0; clamp
    vals = np.array([[0.5], [0.501 / 255], [1.49 / 255], [np.nan], [2.0], [-1.0]])
    assert F.encode(r8, vals)[:, 0].tolist() == [128, 1, 1, 0, 255, 0]
    s8 = F.lookup("R8_SNORM")
    assert F.encode(s8, np.array([[-0.5], [0.5], [-2.0], [np.nan]]))[:, 0].tolist() == \
        [-64, 64, -127, 0]


def test_srgb_curve_is_the_spec_piecewise_curve():
    fmt = F.lookup("R8G8B8A8_UNORM_SRGB")
    codes = np.arange(256, dtype=np.uint8)
    raw = np.stack([codes, codes, codes, codes], axis=1)
    got = F.decode(fmt, raw)
    for code in (0, 10, 11, 12, 100, 200, 255):
        c = code / 255.0
        want = c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4
        assert got[code, 0] == pytest.approx(want, rel=1e-15, abs=0)
        assert got[code, 3] == c  # alpha stays linear
    assert got[0, 0] == 0.0 and got[255, 0] == 1.0  # the ends are exact (3.2.3.7)
    # FLOAT -> SRGB -> FLOAT lands on the same code (the curve inverts)
    again = F.encode(fmt, got)
    assert np.array_equal(again, raw)


def test_half_conversion_rounds_toward_zero():
    h = F.lookup("R16_FLOAT")
    x = np.array([[1.0 + 2.0 ** -10 * 1.75], [-(1.0 + 2.0 ** -10 * 1.75)], [1e6], [-np.inf],
                  [np.nan]])
    got = F.decode(h, F.encode(h, x))[:, 0]
    assert got[0] == 1.0 + 2.0 ** -10 and got[1] == -(1.0 + 2.0 ** -10)
    assert got[2] == 65504.0 and got[3] == -np.inf and math.isnan(got[4])


def test_comparison_reference_is_quantized_to_the_format():
    assert F.quantize(F.lookup("D16_UNORM"), np.array([0.5]))[0] == 32768 / 65535
    assert F.quantize(F.lookup("R8_UNORM"), np.array([1.7]))[0] == 1.0


# --- the property test -----------------------------------------------------------------------

KIND_CASES = [("1d", False), ("1d", True), ("2d", False), ("2d", True), ("3d", False),
              ("cube", False), ("cube", True)]
FORMATS = ("R8G8B8A8_UNORM", "R32_FLOAT", "R16G16B16A16_FLOAT", "R8_SNORM",
           "R8G8B8A8_UNORM_SRGB")


@st.composite
def textures(draw, kinds=KIND_CASES, formats=FORMATS):
    kind, array = draw(st.sampled_from(kinds))
    fmt = F.lookup(draw(st.sampled_from(formats)))
    seed = draw(st.integers(0, 2 ** 32 - 1))
    rng = np.random.default_rng(seed)
    if kind == "cube":
        n = draw(st.sampled_from((1, 2, 3, 4, 8)))
        shape = (6 * (draw(st.integers(1, 2)) if array else 1), n, n)
    else:
        dims = {"1d": 1, "2d": 2, "3d": 3}[kind]
        sizes = tuple(draw(st.integers(1, 9)) for _ in range(dims))[::-1]
        shape = ((draw(st.integers(1, 3)),) if array else ()) + sizes
    lv = rng.uniform(-1.2 if fmt.kind == "snorm" else 0.0, 1.0, shape + (fmt.components,))
    tex = Texture.with_mips(kind, fmt, lv, array=array, levels=draw(st.integers(1, 5)))
    return tex


@st.composite
def samplers(draw, comparison=False):
    filt = draw(st.sampled_from(BASE_FILTERS + ("ANISOTROPIC",)))
    if comparison:
        filt = "COMPARISON_" + filt
    modes = [draw(st.sampled_from(ADDRESS_MODES)) for _ in range(3)]
    lo = draw(st.floats(-3, 3))
    return SamplerDesc(Filter=filt, AddressU=modes[0], AddressV=modes[1], AddressW=modes[2],
                       MipLODBias=draw(st.sampled_from((0.0, 0.5, -1.25))),
                       MinLOD=draw(st.sampled_from((-F_MAX, lo))),
                       MaxLOD=draw(st.sampled_from((F_MAX, lo + draw(st.floats(0, 4))))),
                       BorderColor=tuple(draw(st.floats(-0.5, 1.5)) for _ in range(4)),
                       ComparisonFunc=draw(st.sampled_from(COMPARISON_FUNCS)),
                       MaxAnisotropy=4)


F_MAX = 3.402823466e38


def _coords(rng, tex, n):
    k = 3 if tex.kind == "cube" else tex.dims
    loc = rng.uniform(-2.5, 2.5, (n, k)) if tex.kind != "cube" else rng.normal(size=(n, k))
    # some coordinates exactly on texel centres and edges, where rounding matters
    w, h, d = tex.size(0)
    if tex.kind != "cube":
        grid = rng.integers(-3, 2 * max(w, h, d) + 3, (n, k)) / (2.0 * np.array([w, h, d][:k]))
        pick = rng.random(n) < 0.3
        loc[pick] = grid[pick]
    if tex.array:
        sl = rng.uniform(-1, tex.layers + 1, n)
        sl[: n // 4] = np.round(sl[: n // 4]) + 0.5  # ties: round to nearest even
        loc = np.concatenate([loc, sl[:, None]], axis=1)
    return loc


@settings(max_examples=60)
@given(tex=textures(), desc=samplers(), seed=st.integers(0, 2 ** 32 - 1))
def test_sample_level_matches_the_oracle(tex, desc, seed):
    rng = np.random.default_rng(seed)
    n = 24
    coords = _coords(rng, tex, n)
    lod = rng.uniform(-2, 5, n)
    lod[:4] = [0.0, 0.5, 1.0, -0.5]
    got = S.sample(tex, desc, coords, lod=lod)
    for i in range(n):
        want = oracle.sample_at_lod(tex, desc, list(coords[i]), oracle.clamp_lod(desc, lod[i]))
        assert got[i] == pytest.approx(want, abs=1e-12), (i, coords[i], lod[i])


@settings(max_examples=40)
@given(tex=textures(), desc=samplers(), seed=st.integers(0, 2 ** 32 - 1))
def test_sample_grad_matches_the_oracle(tex, desc, seed):
    rng = np.random.default_rng(seed)
    n = 16
    coords = _coords(rng, tex, n)
    k = 3 if tex.kind == "cube" else tex.dims
    ddx = rng.normal(size=(n, k)) * 10.0 ** rng.uniform(-3, 0, (n, 1))
    ddy = rng.normal(size=(n, k)) * 10.0 ** rng.uniform(-3, 0, (n, 1))
    ddx[0] = 0.0
    ddy[0] = 0.0
    bias = rng.uniform(-1, 1, n)
    got = S.sample(tex, desc, coords, ddx=ddx, ddy=ddy, bias=bias)
    for i in range(n):
        lod = oracle.lod_from_grad(tex, list(coords[i]), list(ddx[i]), list(ddy[i]))
        want = oracle.sample_at_lod(tex, desc, list(coords[i]),
                                    oracle.clamp_lod(desc, lod, bias[i]))
        assert got[i] == pytest.approx(want, abs=1e-12), (i, coords[i])


@settings(max_examples=40)
@given(tex=textures(formats=("D32_FLOAT", "D16_UNORM", "R32_FLOAT")),
       desc=samplers(comparison=True), seed=st.integers(0, 2 ** 32 - 1))
def test_sample_cmp_matches_the_oracle(tex, desc, seed):
    rng = np.random.default_rng(seed)
    n = 16
    coords = _coords(rng, tex, n)
    ref = rng.uniform(-0.1, 1.1, n)
    lod = rng.uniform(-1, 3, n)
    got = S.sample(tex, desc, coords, lod=lod, compare=ref)
    qref = F.quantize(tex.format, ref)
    for i in range(n):
        want = oracle.sample_at_lod(tex, desc, list(coords[i]), oracle.clamp_lod(desc, lod[i]),
                                    ref=qref[i])
        assert got[i] == pytest.approx(want, abs=1e-12), (i, coords[i])


@settings(max_examples=40)
@given(tex=textures(kinds=[("2d", False), ("2d", True), ("cube", False), ("cube", True)]),
       desc=samplers(), seed=st.integers(0, 2 ** 32 - 1), channel=st.integers(0, 3))
def test_gather_matches_the_oracle(tex, desc, seed, channel):
    rng = np.random.default_rng(seed)
    coords = _coords(rng, tex, 16)
    got = S.gather(tex, desc, coords, channel=channel)
    for i in range(16):
        want = oracle.gather(tex, desc, list(coords[i]), channel)
        assert got[i] == pytest.approx(want, abs=1e-12), (i, coords[i])


@settings(max_examples=40)
@given(tex=textures(kinds=[k for k in KIND_CASES if k[0] != "cube"]),
       seed=st.integers(0, 2 ** 32 - 1))
def test_load_matches_the_oracle(tex, seed):
    rng = np.random.default_rng(seed)
    n = 20
    need = tex.dims + (1 if tex.array else 0)
    coords = rng.integers(-2, 11, (n, need))
    mips = rng.integers(-1, tex.levels + 1, n)
    got = S.load(tex, coords, mips)
    for i in range(n):
        assert got[i].tolist() == oracle.load(tex, list(coords[i]), int(mips[i])), i


# --- invariants (7.18.16.3) and fixed cases ------------------------------------------------

@settings(max_examples=30)
@given(tex=textures(kinds=[("2d", False), ("3d", False), ("cube", False)]),
       desc=samplers(), seed=st.integers(0, 2 ** 32 - 1))
def test_filtered_results_stay_within_the_texels(tex, desc, seed):
    rng = np.random.default_rng(seed)
    coords = _coords(rng, tex, 32)
    got = S.sample(tex, desc, coords, lod=rng.uniform(-1, 4, 32))
    vals = np.concatenate([tex.values(k).reshape(-1, 4) for k in range(tex.levels)] +
                          [S.border_color(tex, desc)[None]])
    assert np.all(got >= vals.min(axis=0) - 1e-12) and np.all(got <= vals.max(axis=0) + 1e-12)


def test_point_sampling_returns_a_texel_exactly():
    rng = np.random.default_rng(5)
    tex = Texture.from_levels("2d", "R32_FLOAT", [rng.random((4, 4, 1)).astype(np.float32)])
    desc = SamplerDesc(Filter="MIN_MAG_MIP_POINT", AddressU="WRAP", AddressV="WRAP")
    uv = rng.uniform(-3, 3, (100, 2))
    got = S.sample(tex, desc, uv, lod=0.0)[:, 0]
    assert set(got.tolist()) <= set(tex.values(0)[..., 0].ravel().tolist())


def test_address_modes_on_a_one_row_ramp():
    """Point sampling a 4-texel ramp at texel centres -6.5 .. 7.5 shows each mode's pattern."""
    tex = Texture.from_levels("1d", "R32_FLOAT", [np.array([0, 1, 2, 3], np.float32)])
    u = (np.arange(-6, 8) + 0.5) / 4
    want = {"WRAP": [2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3],
            "MIRROR": [2, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 2, 1, 0],
            "CLAMP": [0, 0, 0, 0, 0, 0, 0, 1, 2, 3, 3, 3, 3, 3],
            "MIRROR_ONCE": [3, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 3, 3, 3],
            "BORDER": [9, 9, 9, 9, 9, 9, 0, 1, 2, 3, 9, 9, 9, 9]}
    for mode, expect in want.items():
        desc = SamplerDesc(Filter="MIN_MAG_MIP_POINT", AddressU=mode,
                           BorderColor=(9.0, 0.0, 0.0, 0.0))
        got = S.sample(tex, desc, u[:, None], lod=0.0)[:, 0]
        assert got.tolist() == expect, mode


def test_linear_weights_are_multiples_of_1_256():
    tex = Texture.from_levels("1d", "R32_FLOAT", [np.array([0, 1], np.float32)])
    desc = SamplerDesc(Filter="MIN_MAG_MIP_LINEAR")
    f = np.arange(0, 1001) / 1000.0
    got = S.sample(tex, desc, ((0.5 + f) / 2)[:, None], lod=0.0)[:, 0]
    assert np.all(got * 256 == np.round(got * 256))
    assert np.abs(got - f).max() <= 2 ** -9  # nearest 1/256 (round to nearest even)


def test_mip_point_rounds_half_up_in_fixed_point():
    levels = [np.full((4, 4), 0.0, np.float32), np.full((2, 2), 1.0, np.float32),
              np.full((1, 1), 2.0, np.float32)]
    tex = Texture.from_levels("2d", "R32_FLOAT", levels)
    desc = SamplerDesc(Filter="MIN_MAG_MIP_POINT")
    lods = np.array([0.49, 0.5, 1.4999, 1.5, 7.0, -3.0, np.nan])
    got = S.sample(tex, desc, np.full((7, 2), 0.5), lod=lods)[:, 0]
    # 1.4999 is 1.5 in 8.8 fixed point (384/256), so it rounds up too; NaN -> MaxLOD
    assert got.tolist() == [0.0, 1.0, 2.0, 2.0, 2.0, 0.0, 2.0]


def test_cube_corner_gives_the_missing_weight_to_three_texels():
    faces = np.zeros((6, 2, 2, 1), np.float32)
    for f in range(6):
        faces[f] = f + 1
    tex = Texture.from_levels("cube", "R32_FLOAT", [faces])
    desc = SamplerDesc(Filter="MIN_MAG_MIP_LINEAR")
    # the exact corner (+X, +Y, +Z) direction, nudged so +Z is the face: the 4 taps are the
    # +Z corner texel, its +X and +Y neighbours, and a missing one: each real tap gets 1/3.
    got = S.sample(tex, desc, np.array([[1.0, 1.0, 1.0 + 1e-9]]), lod=0.0)[0, 0]
    assert got == pytest.approx((1 + 3 + 5) / 3, abs=1e-12)
