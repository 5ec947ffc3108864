"""Every intrinsic of the table, evaluated by the NumPy backend at float64, against an oracle
written here by hand from the HLSL documentation, one lane at a time with Python's math.

Comparison: exact where the operation is exact (abs, floor, min, step, fmod, ...); within 2 ULP
for single roundings and the transcendentals; formulas built from several roundings (dot,
length, normalize, cross, lerp, mul, ...) are computed by the oracle in the same order, so
they also agree to 2 ULP of the result -- except where terms cancel, where the bound is 2 ULP
of the sum of the magnitudes of the terms (the only meaningful bound for a sum).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hlslc.compiler import Options, compile_source
from hlslc.ir.intrinsics import INTRINSICS
from hlslc.run.np import load_function

N = 8


def ulp_diff(a: float, b: float) -> float:
    if math.isnan(a) or math.isnan(b):
        return 0.0 if math.isnan(a) and math.isnan(b) else math.inf
    if a == b:
        return 0.0
    if math.isinf(a) or math.isinf(b):
        return math.inf
    return abs(a - b) / math.ulp(max(abs(a), abs(b)))


def fmax(a, b):
    return b if math.isnan(a) else a if math.isnan(b) else max(a, b)


def fmin(a, b):
    return b if math.isnan(a) else a if math.isnan(b) else min(a, b)


def sat(x):
    return fmin(fmax(x, 0.0), 1.0)


def dot(a, b):
    r = a[0] * b[0]
    for x, y in zip(a[1:], b[1:], strict=True):
        r += x * y
    return r


def d3d_pow(x, y):
    if math.isnan(x) or math.isnan(y) or x < 0:
        return math.nan
    if x == 0:
        return 0.0 if y > 0 else math.inf if y < 0 else math.nan
    try:
        return math.pow(x, y)
    except OverflowError:
        return math.inf


def _f(fn):
    def safe(*a):
        try:
            return fn(*a)
        except (ValueError, ZeroDivisionError):
            return math.nan
        except OverflowError:
            return math.inf
    return safe


def _sub(a, b):
    return [x - y for x, y in zip(a, b, strict=True)]


def rdiv(a, b):
    if b == 0:
        return math.nan if a == 0 else math.copysign(math.inf, a) * math.copysign(1, b)
    return a / b


# name -> (HLSL signature (params, return), oracle on Python values, domain, tolerance)
# params use 'f' float, 'f3' float3, 'm' float3x3; tolerance: 0 exact, 2 ULP, 'sum' (see top)
S, V, V4, M = "float", "float3", "float4", "float3x3"
CASES = {
    "abs": ([S], S, abs, "any", 0),
    "acos": ([S], S, _f(math.acos), "unit", 2),
    "asin": ([S], S, _f(math.asin), "unit", 2),
    "atan": ([S], S, math.atan, "any", 2),
    "atan2": ([S, S], S, lambda y, x: y if x == 0 and y == 0 else math.atan2(y, x), "any", 2),
    "ceil": ([S], S, lambda x: float(math.ceil(x)), "any", 0),
    "clamp": ([S, S, S], S, lambda x, a, b: fmin(fmax(x, a), b), "any", 0),
    "cos": ([S], S, math.cos, "angle", 2),
    "cross": ([V, V], V, lambda a, b: [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                                       a[0] * b[1] - a[1] * b[0]], "any", "sum"),
    "degrees": ([S], S, lambda x: x * (180.0 / math.pi), "any", 2),
    "determinant": ([M], S, lambda m: (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                                       - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                                       + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])),
                    "any", "sum"),
    "distance": ([V, V], S, lambda a, b: math.sqrt(dot(_sub(a, b), _sub(a, b))), "any", 2),
    "dot": ([V, V], S, dot, "any", "sum"),
    "dst": ([V4, V4], V4, lambda a, b: [1.0, a[1] * b[1], a[2], b[3]], "any", 0),
    "exp": ([S], S, _f(math.exp), "small", 2),
    "exp2": ([S], S, _f(lambda x: 2.0 ** x), "small", 2),
    "floor": ([S], S, lambda x: float(math.floor(x)), "any", 0),
    "fmod": ([S, S], S, None, "any", 0),
    "frac": ([S], S, lambda x: x - math.floor(x), "any", 0),
    "isfinite": ([S], "bool", math.isfinite, "special", 0),
    "isinf": ([S], "bool", math.isinf, "any", 0),
    "isnan": ([S], "bool", math.isnan, "any", 0),
    "length": ([V], S, lambda v: math.sqrt(dot(v, v)), "any", 2),
    "lerp": ([S, S, S], S, lambda a, b, s: a + s * (b - a), "any", "sum"),
    "lit": ([S, S, S], V4, lambda nl, nh, m: [
        1.0, 0.0 if nl < 0 else nl, 0.0 if nl < 0 or nh < 0 else d3d_pow(nh, m), 1.0],
        "lit", 2),
    "log": ([S], S, lambda x: -math.inf if x == 0 else math.log(x), "pos", 2),
    "log10": ([S], S, lambda x: -math.inf if x == 0 else math.log2(x) * math.log10(2.0), "pos",
              2),
    "log2": ([S], S, lambda x: -math.inf if x == 0 else math.log2(x), "pos", 2),
    "mad": ([S, S, S], S, lambda a, b, c: a * b + c, "any", "sum"),
    "max": ([S, S], S, fmax, "any", 0),
    "min": ([S, S], S, fmin, "any", 0),
    "normalize": ([V], V, lambda v: [rdiv(x, math.sqrt(dot(v, v))) for x in v], "any", 2),
    "pow": ([S, S], S, d3d_pow, "pow", 2),
    "radians": ([S], S, lambda x: x * (math.pi / 180.0), "any", 2),
    "rcp": ([S], S, lambda x: rdiv(1.0, x), "any", 0),
    "reflect": ([V, V], V, lambda i, n: [a - 2.0 * dot(n, i) * b
                                         for a, b in zip(i, n, strict=True)], "any", "sum"),
    "refract": ([V, V, S], V, None, "unit", "sum"),
    "round": ([S], S, lambda x: float(round(x)), "any", 0),
    "rsqrt": ([S], S, lambda x: rdiv(1.0, math.sqrt(x)), "pos", 2),
    "saturate": ([S], S, sat, "any", 0),
    "sign": ([S], "int", lambda x: (x > 0) - (x < 0), "any", 0),
    "sin": ([S], S, math.sin, "angle", 2),
    "smoothstep": ([S, S, S], S, None, "any", "sum"),
    "sqrt": ([S], S, _f(math.sqrt), "pos", 0),
    "step": ([S, S], S, lambda y, x: 1.0 if x >= y else 0.0, "any", 0),
    "tan": ([S], S, math.tan, "angle", 2),
    "transpose": ([M], M, lambda m: [list(r) for r in zip(*m, strict=True)], "any", 0),
    "trunc": ([S], S, lambda x: float(math.trunc(x)), "any", 0),
    "all": (["float3"], "bool", lambda v: all(x != 0 for x in v), "ints", 0),
    "any": (["float3"], "bool", lambda v: any(x != 0 for x in v), "ints", 0),
    "mul": ([V, M], V, lambda v, m: [dot(v, [m[r][c] for r in range(3)]) for c in range(3)],
            "any", "sum"),
}


def _refract(i, n, eta):
    d = dot(n, i)
    k = 1.0 - eta * eta * (1.0 - d * d)
    if k < 0:
        return [0.0, 0.0, 0.0]
    return [eta * a - (eta * d + math.sqrt(k)) * b for a, b in zip(i, n, strict=True)]


def _fmod(x, y):
    """DXC's fmod lowering (HLOperationLower.cpp TranslateFMod), in the same order."""
    d = rdiv(x, y)
    f = abs(d) - math.floor(abs(d)) if math.isfinite(d) else math.nan
    return (f if d >= -d else -f) * y


def _smoothstep(a, b, x):
    t = sat(rdiv(x - a, b - a))
    return t * t * (3.0 - 2.0 * t)


# Issue 11's bit and conversion intrinsics (tests/test_lang_intrinsics.py has their int
# inputs and GL): here on float arguments, which HLSL converts (to uint for the bit counts:
# D3D ftou), with oracles from Python's struct and NumPy's binary16.
def _bits(x):
    import struct

    return struct.unpack("<I", struct.pack("<f", x))[0]


def _ftou(x):
    return 0 if math.isnan(x) or x <= 0 else min(int(x), 0xFFFFFFFF)


def _high(v):
    return v.bit_length() - 1 if v else 0xFFFFFFFF


CASES.update({
    "asuint": ([S], "uint", _bits, "special", 0),
    "asint": ([S], "int", lambda x: _bits(x) - ((_bits(x) >> 31) << 32), "special", 0),
    "asfloat": ([S], S, lambda x: x, "special", 0),
    "countbits": ([S], "uint", lambda x: bin(_ftou(x)).count("1"), "ints", 0),
    "reversebits": ([S], "uint", lambda x: int(f"{_ftou(x):032b}"[::-1], 2), "ints", 0),
    "firstbithigh": ([S], "uint", lambda x: _high(_ftou(x)), "ints", 0),
    "firstbitlow": ([S], "uint", lambda x: _high(_ftou(x) & -_ftou(x)), "ints", 0),
    "f32tof16": ([S], "uint", lambda x: int(np.float32(x).astype(np.float16).view(np.uint16))
                 if not math.isnan(x) else 0x7E00, "ints", 0),
    "f16tof32": ([S], S, lambda x: float(np.uint16(_ftou(x)).view(np.float16)), "ints", 0),
    "ldexp": ([S, S], S, lambda x, e: x * 2.0 ** e, "ints", 0),
    "fma": (["double"] * 3, "double", lambda a, b, c: a * b + c, "ints", 0),
    "asdouble": ([S, S], "double", lambda lo, hi: __import__("struct").unpack(
        "<d", __import__("struct").pack("<II", _ftou(lo), _ftou(hi)))[0], "ints", 0),
    "D3DCOLORtoUBYTE4": (["float4"], "int4", lambda c: [
        float(math.trunc(c[i] * 255.001953)) for i in (2, 1, 0, 3)], "ints", 0),
})

CASES["refract"] = CASES["refract"][:2] + (_refract,) + CASES["refract"][3:]
CASES["smoothstep"] = CASES["smoothstep"][:2] + (_smoothstep,) + CASES["smoothstep"][3:]
CASES["fmod"] = CASES["fmod"][:2] + (_fmod,) + CASES["fmod"][3:]


def test_every_intrinsic_has_a_case():
    assert sorted(CASES) == sorted(INTRINSICS)


_DOMAINS = {
    "any": st.floats(-1e4, 1e4, allow_nan=False),
    "unit": st.floats(-1.0, 1.0),
    "angle": st.floats(-100.0, 100.0),
    "small": st.floats(-700.0, 700.0),
    "pos": st.floats(0.0, 1e6),
    "pow": st.floats(0.0, 50.0),
    "ints": st.sampled_from([0.0, 1.0, -2.0, 0.5]),
    "special": st.sampled_from([0.0, -1.5, 3e38, math.inf, -math.inf, math.nan]),
    "lit": st.sampled_from([-1.0, -0.0, 0.0, 0.25, 0.5, 1.0, 2.0, 16.0]),
}

_MODULES: dict[str, object] = {}


def _evaluator(name):
    if name not in _MODULES:
        params, ret, *_ = CASES[name]
        decl = ", ".join(f"{t} p{i}" for i, t in enumerate(params))
        args = ", ".join(f"p{i}" for i in range(len(params)))
        src = f"{ret} f({decl}) {{ return {name}({args}); }}"
        module = compile_source(src, "<intrinsic>", Options()).module
        _MODULES[name] = load_function(module, "f", dtype="float64")
    return _MODULES[name]


def _shape(t):
    return {"float": (), "float3": (3,), "float4": (4,), "float3x3": (3, 3), "double": ()}[t]


def _to_py(a):
    return a.tolist() if isinstance(a, np.ndarray) else float(a)


def _check(name, got, want, tol, terms):
    if isinstance(want, list):
        got = np.asarray(got).reshape(-1).tolist()
        want = np.asarray(want, dtype=float).reshape(-1).tolist()
        terms = terms if isinstance(terms, list) else [terms] * len(want)
        for g, w, s in zip(got, want, terms, strict=True):
            _check(name, g, w, tol, s)
        return
    got = float(got) if not isinstance(got, (bool, np.bool_)) else bool(got)
    if isinstance(want, bool) or tol == 0:
        ok = (got == want) or (isinstance(want, float) and math.isnan(want) and math.isnan(got))
        assert ok, f"{name}: got {got!r}, want {want!r}"
        return
    if tol == "sum":
        if math.isnan(want) or math.isinf(want):
            assert ulp_diff(got, want) == 0, f"{name}: got {got!r}, want {want!r}"
            return
        bound = 2 * math.ulp(max(abs(want), terms, 1e-300))
        assert abs(got - want) <= bound, f"{name}: got {got!r}, want {want!r} (bound {bound})"
        return
    assert ulp_diff(got, want) <= tol, f"{name}: got {got!r}, want {want!r}"


def _magnitude(name, args):
    """Sum of |terms| for the 'sum' tolerance: a generous scale of the operands."""
    flat = [abs(x) for a in args for x in np.asarray(a, dtype=float).reshape(-1)]
    big = max(flat) if flat else 0.0
    return 8 * big * big + 8 * big


@pytest.mark.parametrize("name", sorted(CASES))
def test_intrinsic_matches_hand_oracle(name):
    params, ret, oracle, domain, tol = CASES[name]
    strat = _DOMAINS[domain]

    @settings(max_examples=20)
    @given(st.lists(st.lists(strat, min_size=9 * len(params), max_size=9 * len(params)),
                    min_size=N, max_size=N))
    def run(rows):
        inputs = {}
        for i, t in enumerate(params):
            shape = _shape(t)
            size = int(np.prod(shape)) if shape else 1
            col = np.array([r[9 * i:9 * i + size] for r in rows], dtype=np.float64)
            inputs[f"p{i}"] = col.reshape((N,) + shape)
        out = _evaluator(name)(inputs)["return"]
        for k in range(N):
            args = [_to_py(inputs[f"p{i}"][k]) for i in range(len(params))]
            _check(name, out[k], oracle(*args), tol, _magnitude(name, args))

    run()


@pytest.mark.parametrize("value", [0.5, 1.5, 2.5, -0.5, -2.5, 3.4999999999999996])
def test_round_ties_to_even(value):
    out = _evaluator("round")({"p0": np.array([value])})["return"]
    assert out[0] == float(round(value))


def test_integer_division_truncates_toward_zero():
    src = "int2 f(int a, int b) { return int2(a / b, a % b); }"
    module = compile_source(src, "<int>", Options()).module
    a = np.array([7, -7, 7, -7, 5, 0, -2147483647 - 1], dtype=np.int32)
    b = np.array([2, 2, -2, -2, 0, 3, -1], dtype=np.int32)
    out = load_function(module, "f")({"a": a, "b": b})["return"]
    assert out[:4, 0].tolist() == [3, -3, -3, 3]  # C: truncation, not NumPy's floor
    assert out[:4, 1].tolist() == [1, -1, 1, -1]  # remainder has the dividend's sign
    assert out[4].tolist() == [-1, -1]  # x / 0: all bits set (D3D udiv), documented
    assert out[6, 0] == -2147483647 - 1  # INT_MIN / -1 wraps


def test_float_to_int_conversion_truncates_and_saturates():
    src = "int f(float x) { return (int)x; }"
    module = compile_source(src, "<cvt>", Options()).module
    x = np.array([1.9, -1.9, np.nan, 1e20, -1e20, -0.5])
    out = load_function(module, "f", dtype="float64")({"x": x})["return"]
    assert out.tolist() == [1, -1, 0, 2147483647, -2147483648, 0]
