"""The `d3d` floating-point mode on the cases where D3D10+ rules decide the result, and the
`ieee` mode's plain-IEEE answers on the same cases.

Expected values come from the D3D11 functional spec's float rules (min/max return the non-NaN
operand; saturate(NaN) = 0; float32 denormals flush to sign-preserving zero at the inputs and
outputs of arithmetic), from hlslc's documented choice for pow (exp2(y * log2(x)): NaN for
0^0 and x < 0) and from the hand-written oracles.
"""

from __future__ import annotations

import numpy as np
import pytest

from hlslc.bench.numpy_bench import scene
from hlslc.compiler import Options, compile_file, compile_source
from hlslc.reference import oracles
from hlslc.run.np import load_function


def _fn(src, name="f", **kw):
    return load_function(compile_source(src, "<d3d>", Options()).module, name, **kw)


def test_normalize_zero_feeding_max():
    # normalize(0) is NaN (0 / 0); D3D max returns the non-NaN operand, IEEE-NumPy max NaN.
    src = "float f(float3 v) { return max(dot(normalize(v), float3(0, 0, 1)), 0.0f); }"
    v = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 2.0]])
    assert _fn(src, dtype="float64")({"v": v})["return"].tolist() == [0.0, 1.0]
    ieee = _fn(src, dtype="float64", fp="ieee")({"v": v})["return"]
    assert np.isnan(ieee[0]) and ieee[1] == 1.0


@pytest.mark.parametrize("dtype", ["float16", "float32", "float64"])
def test_saturate_nan_is_zero(dtype):
    src = "float2 f(float x) { return float2(saturate(x), clamp(x, -1.0f, 1.0f)); }"
    x = np.array([np.nan, -2.0, 0.25, 7.0])
    out = _fn(src, dtype=dtype)({"x": x})["return"]
    assert out[:, 0].tolist() == [0.0, 0.0, 0.25, 1.0]
    assert out[0, 1] == -1.0  # clamp = min(max(NaN, lo), hi) = min(lo, hi)
    ieee = _fn(src, dtype=dtype, fp="ieee")({"x": x})["return"]
    assert np.isnan(ieee[0]).all()


def test_min_max_return_the_non_nan_operand():
    src = "float2 f(float a, float b) { return float2(min(a, b), max(a, b)); }"
    a = np.array([np.nan, 1.0, np.nan])
    b = np.array([2.0, np.nan, np.nan])
    out = _fn(src)({"a": a, "b": b})["return"]
    assert out[0].tolist() == [2.0, 2.0] and out[1].tolist() == [1.0, 1.0]
    assert np.isnan(out[2]).all()


def _ps(counts, fp="d3d", dtype="float64"):
    d, p, s = counts
    module = compile_file("reference/Default.hlsl", Options(defines={
        "NUM_DIR_LIGHTS": str(d), "NUM_POINT_LIGHTS": str(p), "NUM_SPOT_LIGHTS": str(s)})).module
    return load_function(module, "PS", dtype=dtype, fp=fp)


def test_light_exactly_at_the_surface():
    # d = 0: lightVec / d is NaN, ndotl = max(NaN, 0) = 0 under D3D rules, so the light adds
    # nothing finite-breaking: the oracle (fmax semantics) gives the same numbers.
    u = scene(0, 1, 0)
    light_pos = np.asarray(u["gLights"][0]["Position"])
    pos = np.array([light_pos, light_pos + [0.5, 0, 0]])
    nrm = np.array([[0.0, 1.0, 0.0], [0.0, 1.0, 0.0]])
    inp = {"pin.PosH": np.zeros((2, 4)), "pin.PosW": pos, "pin.NormalW": nrm}
    for dtype in ("float64", "float32"):
        got = _ps((0, 1, 0), dtype=dtype)(inp, u)["return"]
        ref = oracles.ps(pos, nrm, u, u, 0, 1, 0, pow_zero_zero=np.nan)
        assert np.array_equal(np.isnan(got), np.isnan(ref))
        np.testing.assert_allclose(got, ref, rtol=1e-5 if dtype == "float32" else 1e-12)


def test_falloff_start_equals_falloff_end():
    # CalcAttenuation divides by zero: (end - d) / 0 is +inf inside (saturate -> 1), -inf
    # outside (-> 0) and NaN exactly at d == end (-> 0 by saturate(NaN) = 0).
    u = scene(0, 1, 0)
    light = dict(u["gLights"][0], FalloffStart=3.0, FalloffEnd=3.0)
    u = dict(u, gLights=[light] + u["gLights"][1:])
    pos_l = np.asarray(light["Position"])
    pos = np.array([pos_l + [0, -1.0, 0], pos_l + [0, -3.0, 0], pos_l + [0, -5.0, 0]])
    nrm = np.tile([0.0, 1.0, 0.0], (3, 1))
    inp = {"pin.PosH": np.zeros((3, 4)), "pin.PosW": pos, "pin.NormalW": nrm}
    got = _ps((0, 1, 0))(inp, u)["return"]
    ref = oracles.ps(pos, nrm, u, u, 0, 1, 0, pow_zero_zero=np.nan)
    np.testing.assert_allclose(got, ref, rtol=1e-12)
    assert np.isfinite(got).all()


def test_pow_zero_zero_is_nan_in_d3d_and_one_in_ieee():
    src = "float4 f(float x, float y) { return float4(pow(x, y), pow(-x - 1, 2.0f), " \
          "pow(x, 2.0f), pow(x, -1.0f)); }"
    x = np.array([0.0])
    y = np.array([0.0])
    for dtype in ("float16", "float32", "float64"):
        d3d = _fn(src, dtype=dtype)({"x": x, "y": y})["return"][0]
        assert np.isnan(d3d[0]) and np.isnan(d3d[1]) and d3d[2] == 0 and d3d[3] == np.inf
        ieee = _fn(src, dtype=dtype, fp="ieee")({"x": x, "y": y})["return"][0]
        assert ieee.tolist() == [1.0, 1.0, 0.0, np.inf]


def test_blinn_phong_with_zero_shininess_hits_pow_zero_zero():
    u = scene(1, 0, 0)
    u = dict(u, gRoughness=np.float64(1.0))  # Shininess 0: m = 0
    # A normal facing away from the half vector: max(dot(h, n), 0) = 0 -> pow(0, 0).
    light_dir = np.asarray(u["gLights"][0]["Direction"])
    pos = np.zeros((1, 3))
    nrm = light_dir[None, :]  # n = L.Direction = -lightVec: n.l < 0 and, here, n.h <= 0
    inp = {"pin.PosH": np.zeros((1, 4)), "pin.PosW": pos, "pin.NormalW": nrm}
    got = _ps((1, 0, 0))(inp, u)["return"]
    ref_nan = oracles.ps(pos, nrm, u, u, 1, 0, 0, pow_zero_zero=np.nan)
    assert np.array_equal(np.isnan(got), np.isnan(ref_nan))
    ieee = _ps((1, 0, 0), fp="ieee")(inp, u)["return"]
    np.testing.assert_allclose(ieee, oracles.ps(pos, nrm, u, u, 1, 0, 0), rtol=1e-12)


def test_denormal_inputs_flush_in_d3d_float32():
    src = "float3 f(float x) { return float3(x * 1e30f, x, x + 1e-38f); }"
    x = np.array([1e-40, -1e-40, 2e-38], dtype=np.float32)
    out = _fn(src)({"x": x})["return"]
    assert out[:2, 0].tolist() == [0.0, 0.0] and np.signbit(out[1, 0])  # flushed, sign kept
    assert out[:2, 1].tolist() == [0.0, 0.0]  # outputs are flushed too
    assert out[2, 0] == np.float32(2e-38) * np.float32(1e30)
    ieee = _fn(src, fp="ieee")({"x": x})["return"]
    assert ieee[0, 0] == np.float32(np.float32(1e-40) * np.float32(1e30))
    # float64 keeps denormals in both modes (D3D preserves double denormals)
    d64 = _fn(src, dtype="float64")({"x": x.astype(np.float64)})["return"]
    assert d64[0, 1] == np.float64(np.float32(1e-40))


def test_pow_underflow_is_flushed_and_exact_above():
    # float32 d3d pow: results under 2^-126 are 0; the band just above is exact.
    src = "float f(float x, float y) { return pow(x, y); }"
    y = np.full(6, 179.2, np.float32)
    x = np.array([0.5, 0.6, 0.6142, 0.6145, 0.62, 1.0], np.float32)
    got = _fn(src)({"x": x, "y": y})["return"]
    want = np.power(x.astype(np.float64), y.astype(np.float64))
    want = np.where(want < 2.0 ** -126, 0.0, want).astype(np.float32)
    assert np.array_equal(got, want)
    # the same with a lane-invariant exponent (the clamped fast path)
    src_u = "cbuffer c { float gY; }; float f(float x) { return pow(x, gY); }"
    got_u = _fn(src_u)({"x": x}, {"gY": 179.2})["return"]
    assert np.array_equal(got_u == 0, want == 0)
    np.testing.assert_array_max_ulp(got_u, want, 1)  # float32 np.power: within 1 ULP
