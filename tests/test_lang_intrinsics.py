"""The bit, half-float, frexp/modf, select and colour intrinsics of issue 11 on NumPy (float32
and float64) and GL, against independent oracles: NumPy's own float32 bit views and float16
conversions (IEEE binary16, round to nearest even), Python integer arithmetic for the bit
counts, `math.frexp`/`math.modf` for the float64 decomposition, and the formulas of the HLSL
reference pages (D3DCOLORtoUBYTE4 = int4(x.zyxw * 255.001953), DXC's lowering).  Every
comparison is exact: each result is a bit pattern or an exactly representable value.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from lang_kit import check_all, glsl_valid, module, run_both

from hlslc.diagnostics import CompileError

pytestmark = pytest.mark.gl

F32 = np.array([0.0, -0.0, 1.0, -2.5, 3.0e38, 1.0e-30, 65504.0, 65520.0, 65519.0, -1.0e-5,
                6.1035156e-05, 2.9802322e-08, 2.98023259e-08, 0.1, np.inf, -np.inf],
               dtype=np.float32)
INTS = np.array([0, 1, -1, 2, 3, 0x7FFFFFFF, -0x80000000, 12345678, -12345678, 0x00F0F000,
                 256, -256], dtype=np.int32)


def test_bit_casts():
    src = """
    uint4 F(float x, int i) {
        return uint4(asuint(x), asuint(i), asuint(asfloat(asuint(x))), asint(x) == i);
    }"""
    x = F32
    i = x.view(np.int32)
    outs = run_both(src, "F", {"x": x, "i": i}, dtypes=("float32",))
    want = np.stack([x.view(np.uint32), i.view(np.uint32), x.view(np.uint32),
                     np.ones(len(x), np.uint32)], axis=1)
    check_all(outs, "return", want)


def test_asfloat_of_int_and_uint():
    src = "float2 F(uint u, int i) { return float2(asfloat(u), asfloat(i)); }"
    u = np.array([0x3F800000, 0xC0200000, 0x00000000, 0x7F7FFFFF, 0x3DCCCCCD], np.uint32)
    outs = run_both(src, "F", {"u": u, "i": u.view(np.int32)})
    f = u.view(np.float32).astype(np.float64)
    check_all(outs, "return", np.stack([f, f], axis=1))


def _popcount(v: int) -> int:
    return bin(v & 0xFFFFFFFF).count("1")


def _reverse(v: int) -> int:
    return int(f"{v & 0xFFFFFFFF:032b}"[::-1], 2)


def _high_u(v: int) -> int:
    v &= 0xFFFFFFFF
    return v.bit_length() - 1 if v else 0xFFFFFFFF


def _high_i(v: int) -> int:
    # D3D firstbit_shi: from the sign side, the first bit unlike the sign; none for 0 and -1
    if v < 0:
        v = ~v
    return v.bit_length() - 1 if v else -1


def _low(v: int) -> int:
    v &= 0xFFFFFFFF
    return (v & -v).bit_length() - 1 if v else 0xFFFFFFFF


def test_bit_counting_uint_and_int():
    src = """
    uint4 U(uint u) { return uint4(countbits(u), reversebits(u), firstbithigh(u), firstbitlow(u)); }
    int4 I(int i) { return int4(countbits(i), reversebits(i), firstbithigh(i), firstbitlow(i)); }
    """
    u = INTS.view(np.uint32)
    outs = run_both(src, "U", {"u": u}, dtypes=("float32",))
    want = [[_popcount(v), _reverse(v), _high_u(v), _low(v)] for v in u.tolist()]
    check_all(outs, "return", np.array(want, dtype=np.uint32))
    outs = run_both(src, "I", {"i": INTS}, dtypes=("float32",))
    want = [[_popcount(v), np.uint32(_reverse(v)).view(np.int32), _high_i(v),
             np.uint32(_low(v)).view(np.int32)] for v in INTS.tolist()]
    check_all(outs, "return", np.array(want, dtype=np.int64).astype(np.int32))


def test_f32tof16_rounds_to_nearest_even():
    src = "uint F(float x) { return f32tof16(x); }"
    outs = run_both(src, "F", {"x": F32}, dtypes=("float32",))
    with np.errstate(over="ignore"):
        want = F32.astype(np.float16).view(np.uint16).astype(np.uint32)
    check_all(outs, "return", want)
    nan = run_both(src, "F", {"x": np.array([np.nan], np.float32)}, dtypes=("float32",))
    for got in nan.values():  # a quiet NaN, whatever the payload: exponent all ones, m != 0
        h = int(got["return"][0])
        assert h & 0x7C00 == 0x7C00 and h & 0x3FF


def test_f16tof32_every_half_pattern():
    src = "float F(uint h) { return f16tof32(h); }"
    h = np.arange(0, 0x10000, 7, dtype=np.uint32)
    h = np.concatenate([h, [0x7C00, 0xFC00, 0x0001, 0x8001, 0x03FF, 0x0400, 0x17BCD]])
    want = (h & 0xFFFF).astype(np.uint16).view(np.float16).astype(np.float64)
    outs = run_both(src, "F", {"h": h.astype(np.uint32)})
    check_all(outs, "return", want)  # NaN patterns compare as NaN (equal_nan)


def test_frexp_ldexp_modf():
    src = """
    float4 F(float x) {
        float e; float m = frexp(x, e);
        float ip; float fr = modf(x, ip);
        return float4(m, e, fr + ip * 0 + ldexp(m, e) * 0, ip) + float4(0, 0, 0, 0);
    }
    float G(float x) { float e; float m = frexp(x, e); return ldexp(m, e); }"""
    x = np.array([1.0, -2.5, 0.0, 0.375, 1000.0, -7.25, 3.0e30, 1.0e-30], np.float32)
    outs = run_both(src, "F", {"x": x})
    want = []
    for v in x.astype(np.float64).tolist():
        m, e = math.frexp(v)
        fr, ip = math.modf(v)
        want.append([m, float(e), fr, ip])
    check_all(outs, "return", np.array(want))
    back = run_both(src, "G", {"x": x})
    check_all(back, "return", x.astype(np.float64))  # exp2 of an integer is exact on both


def test_select_and_d3dcolor():
    src = """
    float3 S(float3 a, float3 b) { return select(a > b, a, b) + select(true, 0, 1); }
    int4 C(float4 c) { return D3DCOLORtoUBYTE4(c); }"""
    a = np.array([[1, 5, -2], [0, 0, 9]], np.float32)
    b = np.array([[2, 4, -3], [1, -1, 9]], np.float32)
    outs = run_both(src, "S", {"a": a, "b": b})
    check_all(outs, "return", np.maximum(a, b).astype(np.float64))
    c = np.array([[1.0, 0.5, 0.0, 0.25], [0.2, 0.4, 0.6, 0.8], [1.0, 1.0, 1.0, 1.0]], np.float32)
    outs = run_both(src, "C", {"c": c})
    want = np.trunc(c[:, [2, 1, 0, 3]].astype(np.float32) * np.float32(255.001953))
    check_all(outs, "return", want.astype(np.int32))


def test_fma_is_double_only():
    with pytest.raises(CompileError) as e:
        module("float F(float a) { return fma(a, a, a); }")
    assert "'fma' is defined for double only; use 'mad' for float" in str(e.value)
    m = module("double F(double a) { return fma(a, 2.0l, 1.0l); }").module
    assert m.function("F") is not None


def test_noise_is_rejected_clearly():
    with pytest.raises(CompileError) as e:
        module("float F(float3 p) { return noise(p); }")
    assert "lang.hlsl:1:28: error: 'noise' is not supported" in str(e.value)


def test_glsl_of_the_new_intrinsics_validates(need_tool, tmp_path):
    src = """
    float4 PS(float4 p : SV_Position) : SV_Target {
        uint u = asuint(p.x);
        int n = firstbithigh((int)p.y) + firstbitlow(u) + countbits(u) + reversebits(u);
        float e; float m = frexp(p.z, e); float ip; float fr = modf(p.w, ip);
        return float4(f16tof32(f32tof16(p.x)), m + e + ldexp(fr, ip), n,
                      D3DCOLORtoUBYTE4(p).x) + select(p > 0, 1, 0);
    }"""
    text = glsl_valid(src, "PS", "ps_5_0", need_tool, tmp_path)
    assert "floatBitsToUint" in text and "uintBitsToFloat" in text


def test_asuint_of_a_double_and_asdouble():
    # d = x / 3 in double: correctly rounded on NumPy and on llvmpipe's fp64 (GLSL itself only
    # promises single-precision accuracy for double division; pinned on the driver we run).
    import struct

    src = """
    void F(double x, out uint lo, out uint hi, out double back, out double2 v) {
        double d = x / 3.0l;
        asuint(d, lo, hi);
        back = asdouble(lo, hi);
        uint2 l2, h2;
        asuint(double2(d, -d), l2, h2);
        v = asdouble(l2, h2);
    }"""
    x = np.array([1.0, -2.5, 1e300, 0.1, 0.0])
    d = x / 3.0
    words = np.array([struct.unpack("<II", struct.pack("<d", v)) for v in d], np.uint32)
    outs = run_both(src, "F", {"x": x}, dtypes=("float64",))
    check_all(outs, "lo", words[:, 0])
    check_all(outs, "hi", words[:, 1])
    check_all(outs, "back", d)
    check_all(outs, "v", np.stack([d, -d], axis=1))
