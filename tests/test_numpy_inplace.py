"""The NumPy runtime's cheaper forms are the same values: temporaries reused in place, the
one-pass select against a zero, exact reciprocals of power-of-two divisors, the remembered
exponent checks of `pow`.

Each is checked bit for bit against the plain NumPy expression it replaces (the expected
values are NumPy's own IEEE results, computed here without the runtime), and every named
value handed to the runtime is checked to be unchanged afterwards: the runtime may only
overwrite a temporary no variable can see (`np_rt._scratch`).
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from hlslc.compiler import Options, compile_source
from hlslc.run import np_rt
from hlslc.run.np import load_function
from hlslc.run.np_rt import Runtime


def bits(a):
    a = np.asarray(a)
    return a.view(np.uint64 if a.dtype == np.float64 else np.uint32)


@pytest.fixture(params=["float32", "float64"])
def rt(request):
    return Runtime(request.param)


def test_the_reference_count_probe_tells_temporaries_from_variables():
    assert np_rt._TEMP_REFS == 2  # CPython 3.11+: the callee's local and getrefcount's own
    held = np.ones(4)
    assert not np_rt._scratch(3, held)
    assert np_rt._scratch(np_rt._TEMP_REFS, np.ones(4))
    assert not np_rt._scratch(np_rt._TEMP_REFS, held[1:])  # a view: its base is shared


def test_named_values_are_never_overwritten(rt):
    rng = np.random.default_rng(0)
    v = rng.normal(size=(3, 257)).astype(rt.F)
    x = rng.normal(size=257).astype(rt.F)
    keep_v, keep_x = v.copy(), x.copy()
    z = rt.const("f", 0.0)
    n1 = rt.normalize(v)
    m1 = rt.max(x, z)
    p1 = rt.pow(rt.max(x, z), rt.const("f", 3.5))
    np.testing.assert_array_equal(v, keep_v)
    np.testing.assert_array_equal(x, keep_x)
    # The same expressions on temporaries (computed in place) give the same bits.
    assert np.array_equal(bits(rt.normalize(v * rt.F.type(1))), bits(n1))
    assert np.array_equal(bits(rt.max(x + rt.F.type(0), z)), bits(m1))
    assert np.array_equal(bits(rt.pow(rt.max(x * rt.F.type(1), z), rt.const("f", 3.5))),
                          bits(p1))
    with np.errstate(all="ignore"):
        want = v / np.sqrt(np.einsum("i...,i...->...", v, v))
    assert np.array_equal(bits(n1), bits(want))
    assert np.array_equal(bits(m1), bits(np.fmax(x, z)))
    assert np.array_equal(bits(rt.min(x * rt.F.type(1), z)), bits(np.fmin(x, z)))


def test_select_against_a_zero_keeps_every_bit(rt):
    f = rt.F.type
    a = np.array([[np.nan, -0.0, 1.5, -np.inf], [3.0, np.nan, -2.0, 0.0]], rt.F)
    a[0, 0] = np.frombuffer(np.array([0x7FF4000000000001 if rt.F == np.float64 else
                                      0x7FA00001], bits(a).dtype).tobytes(), rt.F)[0]
    m = np.array([True, False, True, True])
    zero = np.zeros((2, 1), rt.F)
    got = rt.select(m, a, zero)
    want = np.where(m, a, f(0))
    assert np.array_equal(bits(got), bits(want))
    negzero = np.full((2, 1), -0.0, rt.F)  # not all bits zero: the general path
    assert np.array_equal(bits(rt.select(m, a, negzero)), bits(np.where(m, a, negzero)))


def test_pow_remembers_exponents_by_object_not_by_value():
    rt = Runtime("float64")
    x = np.array([0.0, 0.25, 1.0, 2.0])
    good, bad = np.array([2.0]), np.array([-2.0])
    assert np.array_equal(rt.pow(x, good), np.power(x, 2.0))
    with np.errstate(divide="ignore"):
        assert rt.pow(x, bad).tolist() == [np.inf, 16.0, 1.0, 0.25]  # 0^-2 = inf
    assert np.isnan(rt.pow(x, np.array([0.0]))[0])  # pow(0, 0) = NaN in d3d
    assert np.array_equal(rt.pow(x, good), np.power(x, 2.0))


SRC = """
float F(float x, float3 v) {
    float a = x * 2.0f;
    float b = max(a, 0.0f);       // a is named: max must not overwrite it
    float3 n = normalize(v);
    float3 w = normalize(v * 1.0f) - n;  // a temporary normalized in place
    return a + b + w.x + n.y / 8.0f + x / 4.0f + x / 3.0f + x / 65536.0f;
}
"""


@pytest.mark.parametrize("dtype", ["float32", "float64"])
def test_emitted_code_keeps_values_and_divides_exactly(dtype):
    ev = load_function(compile_source(SRC, "t.hlsl", Options()).module, "F", dtype=dtype)
    src = ev.source
    assert "* kf_0p125" in src and "* kf_0p25" in src  # / 8 and / 4: exact reciprocals
    # 1/3 inexact; 2^-16 out of range: real divisions (a moved operand's is `rt.div_`)
    assert re.search(r"/ kf_3p0|div_\(.*, kf_3p0\)", src)
    assert re.search(r"/ kf_65536p0|div_\(.*, kf_65536p0\)", src)
    f = np.dtype(dtype).type
    rng = np.random.default_rng(2)
    x = rng.normal(size=1000).astype(dtype)
    x[:3] = [-0.0, 1e-30, 3e38 if dtype == "float32" else 1e300]
    v = rng.normal(size=(1000, 3)).astype(dtype)
    got = ev({"x": x, "v": v})["return"]
    with np.errstate(all="ignore"):
        vt = np.ascontiguousarray(v.T)  # as the evaluator hands it over: lanes-last rows
        n = vt / np.sqrt(np.einsum("i...,i...->...", vt, vt))
        a = x * f(2)
        want = (a + np.fmax(a, f(0)) + (n[0] - n[0]) + n[1] / f(8) + x / f(4) + x / f(3)
                + x / f(65536))
    if dtype == "float32":  # d3d float32 flushes denormal results
        want = np.where(np.abs(want) < np.finfo(np.float32).tiny, np.copysign(f(0), want),
                        want)
    assert np.array_equal(bits(got), bits(want))


def test_converted_uniforms_follow_every_change_of_value():
    src = """
    cbuffer cb { float a; float4 v; };
    uint2 F(float x) { return uint2(asuint(a), asuint(v.y + x)); }
    """
    ev = load_function(compile_source(src, "t.hlsl", Options()).module, "F")
    x = {"x": np.zeros(2, np.float32)}
    v = np.array([0.0, 2.0, 0.0, 0.0])
    vals = {"a": 0.0, "v": v}
    assert ev(x, vals)["return"].tolist() == [[0, 0x40000000]] * 2
    assert ev(x, vals)["return"].tolist() == [[0, 0x40000000]] * 2  # reused
    vals["a"] = -0.0
    assert ev(x, vals)["return"][0, 0] == 0x80000000
    v[1] = 0.5  # changed in place
    assert ev(x, vals)["return"][0, 1] == 0x3F000000
    assert ev(x, {"v": v})["return"][0, 0] == 0  # a member left out is zero


ALIAS = """
struct S { float4 c; };
float4 F(float4 x, float t) {
    float4 a = x * 2.0f;
    float4 b = a;            // b shares a's array: a.w = ... must not change b
    a.w = t;
    S s = { a };             // the struct holds a: a.x = ... must not change s.c
    a.x = -t;
    float4 d = x + 1.0f;
    if (t > 0.0f) d.y = t;   // a masked write: the other lanes keep d.y
    else d.z = -t;
    d.w = d.x;               // the value is a view of d itself
    return b + s.c * 10.0f + a * 100.0f + d * 1000.0f;
}
"""


@pytest.mark.parametrize("dtype", ["float32", "float64"])
def test_components_written_in_place_only_when_nothing_else_holds_them(dtype):
    ev = load_function(compile_source(ALIAS, "t.hlsl", Options()).module, "F", dtype=dtype)
    assert "rt.setc_own(v_a" in ev.source and "rt.setc_own(v_d" in ev.source
    rng = np.random.default_rng(4)
    x = rng.integers(-8, 8, (37, 4)).astype(dtype)
    t = rng.integers(-3, 4, 37).astype(dtype)
    got = ev({"x": x, "t": t})["return"]
    a = x * 2
    b = a.copy()
    a[:, 3] = t
    sc = a.copy()
    a[:, 0] = -t
    d = x + 1
    d[:, 1] = np.where(t > 0, t, d[:, 1])
    d[:, 2] = np.where(t > 0, d[:, 2], -t)
    d[:, 3] = d[:, 0]
    want = b + sc * 10 + a * 100 + d * 1000
    np.testing.assert_array_equal(got, want)


def test_malloc_tuning_is_once_per_process_and_can_be_turned_off():
    import os
    import subprocess
    import sys

    code = ("from hlslc.run import np as n\n"
            "print(n.tune_malloc(), n.tune_malloc())\n")
    on = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                        check=True, env={**os.environ, "HLSLC_MALLOC_TUNE": "1"})
    off = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, env={**os.environ, "HLSLC_MALLOC_TUNE": "0"})
    assert on.stdout.split() == ["True", "True"]  # glibc here; the second call is a no-op
    assert off.stdout.split() == ["False", "False"]
