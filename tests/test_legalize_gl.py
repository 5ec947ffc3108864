"""The D3D decisions of docs/semantics.md, on both backends: NumPy and GL (llvmpipe).

Each case runs one HLSL function on the NumPy backend and on the GL driver with the same
inputs and checks both against values written here from the decision (D3D's functional spec,
DXC's lowering, or our documented choice where neither fixes one) -- never against either
backend's output.  They are the regression tests of the bugs differential testing found
(issue 8 item 10): `-(-x)` written `--x`, plain `int()` for float -> int, GLSL's smoothstep and
mix, two fmods, and `a % 0` that disagreed.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from hlslc.compiler import Options, compile_source
from hlslc.run import gl as run_gl
from hlslc.run import np as run_np

F32 = np.float32
NAN, INF = math.nan, math.inf
INT_MIN, INT_MAX, UINT_MAX = -(2**31), 2**31 - 1, 2**32 - 1


def run_both(src: str, inputs: dict[str, np.ndarray], name: str = "f"):
    module = compile_source(src, "<case>", Options()).module
    out_np = run_np.load_function(module, name)(inputs)["return"]
    out_gl = run_gl.load_function(module, name)(inputs)["return"]
    return np.asarray(out_np), np.asarray(out_gl)


def same(got, want) -> bool:
    got, want = np.asarray(got), np.asarray(want, dtype=got.dtype)
    return bool(np.all((got == want) | (np.isnan(got) & np.isnan(want))
                       if got.dtype.kind == "f" else got == want))


def check(src, inputs, want, name="f"):
    for backend, got in zip(("numpy", "gl"), run_both(src, inputs, name), strict=True):
        assert same(got, want), f"{backend}: got {got.tolist()}, want {np.asarray(want).tolist()}"


@pytest.mark.gl
def test_negation_of_negation_is_not_a_decrement():
    src = "int4 f(int a, int b) { return int4(-(-a), ~(~a), -(~a), ~(-a)) + -(-(a + b)) - " \
          "(a + b); }"
    check(src, {"a": np.array([3, -5], np.int32), "b": np.array([1, 2], np.int32)},
          [[3, 3, 4, 2], [-5, -5, -4, -6]])


@pytest.mark.gl
def test_negated_negative_literal_and_float():
    src = "float2 f(float x) { return float2(-(-x), -(-(-2.5))); }"
    check(src, {"x": np.array([1.5], F32)}, [[1.5, -2.5]])


@pytest.mark.gl
def test_float_to_int_saturates_nan_is_zero():
    # D3D ftoi: truncate toward zero; NaN -> 0; out of range saturates (D3D11 functional
    # spec 3.2.3.2, "Float -> Integer Conversion").
    x = np.array([1.9, -1.9, NAN, 1e20, -1e20, INF, -INF, 2147483520.0, -0.5], F32)
    check("int f(float x) { return (int)x; }", {"x": x},
          [1, -1, 0, INT_MAX, INT_MIN, INT_MAX, INT_MIN, 2147483520, 0])


@pytest.mark.gl
def test_float_to_uint_saturates_negatives_and_nan_are_zero():
    x = np.array([1.9, -1.9, NAN, 1e20, -1e20, INF, 4294967040.0, 3e9], F32)
    check("uint f(float x) { return (uint)x; }", {"x": x},
          np.array([1, 0, 0, UINT_MAX, 0, UINT_MAX, 4294967040, 3000000000], np.uint32))


@pytest.mark.gl
def test_integer_division_and_modulo_by_zero():
    # Our decision (DXIL leaves sdiv/srem by 0 undefined): all bits set, as D3D's udiv gives
    # for uint; INT_MIN / -1 wraps to INT_MIN, INT_MIN % -1 is 0.
    src = "int2 f(int a, int b) { return int2(a / b, a % b); }"
    a = np.array([7, -7, 0, 5, -5, INT_MIN, 7, -7], np.int32)
    b = np.array([0, 0, 0, 2, 2, -1, -2, -2], np.int32)
    check(src, {"a": a, "b": b},
          [[-1, -1], [-1, -1], [-1, -1], [2, 1], [-2, -1], [INT_MIN, 0], [-3, 1], [3, -1]])
    src = "uint2 f(uint a, uint b) { return uint2(a / b, a % b); }"
    check(src, {"a": np.array([7, 7, UINT_MAX], np.uint32),
                "b": np.array([0, 2, 16], np.uint32)},
          np.array([[UINT_MAX, UINT_MAX], [3, 1], [UINT_MAX // 16, 15]], np.uint32))


@pytest.mark.gl
def test_shift_counts_use_five_bits():
    src = "int4 f(int a, int n) { return int4(a << n, a >> n, (int)((uint)a >> (uint)n), " \
          "a << 33); }"
    check(src, {"a": np.array([1, -8], np.int32), "n": np.array([33, 34], np.int32)},
          [[2, 0, 0, 2], [-32, -2, (2**32 - 8) >> 2, -16]])


@pytest.mark.gl
def test_lerp_is_x_plus_s_times_y_minus_x():
    # lerp(1e8, 1, 1): 1e8 + 1 * (1 - 1e8) rounds to 0 in float32 (GLSL's mix gives 1).
    x = np.array([1e8, 0.0], F32)
    y = np.array([1.0, 2.0], F32)
    s = np.array([1.0, 0.25], F32)
    check("float f(float x, float y, float s) { return lerp(x, y, s); }",
          {"x": x, "y": y, "s": s}, [0.0, 0.5])


@pytest.mark.gl
def test_smoothstep_with_equal_and_reversed_edges():
    # D3D: t = saturate((x - a) / (b - a)); t * t * (3 - 2t) -- defined for a >= b too.
    src = "float f(float a, float b, float x) { return smoothstep(a, b, x); }"
    a = np.array([1.0, 1.0, 1.0, 2.0, 0.0], F32)
    b = np.array([1.0, 1.0, 1.0, 0.0, 1.0], F32)
    x = np.array([2.0, 0.0, 1.0, 1.5, 0.5], F32)
    # equal edges: (x - a) / 0 is +inf (1), -inf (0) or NaN (saturate(NaN) = 0)
    t = np.float32(0.25)  # (1.5 - 2) / (0 - 2)
    check(src, {"a": a, "b": b, "x": x}, [1.0, 0.0, 0.0, t * t * (3 - 2 * t), 0.5])


def _dxc_fmod(x, y):
    """DXC's lowering, in float32: d = x / y; f = frac(|d|); (d >= -d ? f : -f) * y."""
    x, y = F32(x), F32(y)
    d = x / y
    f = np.abs(d) - np.floor(np.abs(d))
    return (f if d >= -d else -f) * y


@pytest.mark.gl
def test_fmod_and_float_remainder_follow_dxc():
    src = "float2 f(float x, float y) { return float2(fmod(x, y), x % y); }"
    xs = [-1e10, 7.5, -7.5, 5.25, 1e-3]
    ys = [7.0, 2.0, 2.0, -1.5, 1e-4]
    want = [[_dxc_fmod(x, y)] * 2 for x, y in zip(xs, ys, strict=True)]
    # float32 (-1e10) / 7 has no fraction left: DXC's fmod gives 0 (C's fmod gives 1).
    assert want[0][0] == 0.0
    with np.errstate(all="ignore"):
        check(src, {"x": np.array(xs, F32), "y": np.array(ys, F32)}, want)


@pytest.mark.gl
def test_min_max_clamp_saturate_nan():
    src = "float4 f(float a, float b) { return float4(min(a, b), max(a, b), " \
          "clamp(a, 0, b), saturate(a)); }"
    a = np.array([NAN, 1.0, NAN, 2.0], F32)
    b = np.array([1.0, NAN, NAN, 0.5], F32)
    check(src, {"a": a, "b": b},
          [[1.0, 1.0, 0.0, 0.0], [1.0, 1.0, 1.0, 1.0], [NAN, NAN, 0.0, 0.0],
           [0.5, 2.0, 0.5, 1.0]])


@pytest.mark.gl
def test_pow_atan2_normalize_at_zero():
    # pow = exp2(y * log2(x)): pow(0, 0) is NaN, pow(0, 2) 0, pow(-1, 2) NaN, pow(0, -1) inf,
    # pow(1, inf), pow(inf, 0), pow(1, NaN) NaN
    # (llvmpipe fuses exp2(y * log2(x)) into its pow, whose pow(0, 0) is 0, hence the cases
    # in the expansion); atan2(0, 0) is
    # y (our decision); normalize(0) is NaN (0 * rsqrt(0) = 0 * inf, as DXC lowers it).
    src = "float4 f(float x, float y) { return float4(pow(x, y), atan2(y, x), " \
          "normalize(float2(x, y))); }"
    x = np.array([0.0, 0.0, -1.0, 0.0, NAN, 1.0, INF, 1.0], F32)
    y = np.array([0.0, 2.0, 2.0, -1.0, 1.0, INF, 0.0, NAN], F32)
    np_out, gl_out = run_both(src, {"x": x, "y": y})
    for got in (np_out, gl_out):
        assert np.isnan(got[0, 0]) and got[1, 0] == 0.0 and np.isnan(got[2, 0])
        assert got[3, 0] == INF and np.isnan(got[4, 0])
        assert np.isnan(got[5:, 0]).all()  # 0 * inf in the exponent (C's pow gives 1)
        assert got[0, 1] == 0.0 and abs(got[1, 1] - math.pi / 2) < 1e-6
        assert np.isnan(got[0, 2:]).all()


@pytest.mark.gl
def test_sign_step_of_nan_and_zero():
    src = "float4 f(float x) { return float4(sign(x), step(0, x), step(x, 0), sign(-x)); }"
    check(src, {"x": np.array([NAN, 0.0, -0.0, -3.0], F32)},
          [[0, 0, 0, 0], [0, 1, 1, 0], [0, 1, 1, 0], [-1, 0, 1, 1]])


@pytest.mark.gl
def test_dst_lit_isfinite():
    # dst and lit as the HLSL reference defines them; isfinite = !isinf && !isnan.
    src = "float4 f(float4 a, float4 b, float m) { return dst(a, b) + lit(a.x, b.x, m) + " \
          "float4(isfinite(a)); }"
    a = np.array([[0.5, 2.0, 3.0, 4.0], [-0.5, INF, NAN, 1.0]], F32)
    b = np.array([[0.25, 5.0, 6.0, 7.0], [0.5, 1.0, 1.0, 2.0]], F32)
    m = np.array([2.0, 3.0], F32)
    want0 = np.array([1, 10, 3, 7], F32) + np.array([1, 0.5, 0.0625, 1], F32) + 1
    want1 = np.array([1, INF, NAN, 2], F32) + np.array([1, 0, 0, 1], F32) + \
        np.array([1, 0, 0, 1], F32)
    np_out, gl_out = run_both(src, {"a": a, "b": b, "m": m})
    for got in (np_out, gl_out):
        assert same(got[0], want0) and same(got[1], want1), got.tolist()


@pytest.mark.gl
def test_natives_declared_despite_glsl_leaving_them_undefined():
    # GLSL 4.60 §8 leaves log/log2 at x <= 0, sqrt below 0 and inversesqrt at x <= 0
    # undefined; GLSL declares them native (docs/semantics.md) because the drivers we run
    # give the IEEE values D3D defines.  This pins that on the driver under test.
    src = "float4 f(float x) { return float4(log2(x), log(x), sqrt(x), rsqrt(x)); }"
    check(src, {"x": np.array([0.0, -1.0, INF], F32)},
          [[-INF, -INF, 0.0, INF], [NAN, NAN, NAN, NAN], [INF, INF, INF, 0.0]])
