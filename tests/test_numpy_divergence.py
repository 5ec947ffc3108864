"""Divergent control flow in the NumPy backend equals a per-lane scalar evaluation.

Each program makes lanes take different paths (if/else chains, data-dependent loops, break,
continue, early return inside loops, out/inout through calls, swizzle and struct writes,
per-lane array indices, discard).  The expected values come from tests/scalar_interp.py, an
independent per-lane IR interpreter; at float64 both sides do the same IEEE operations, so
they agree to the last bit (a 1e-13 relative slack covers only the summation of `dot`).
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hlslc.compiler import Options, compile_source
from hlslc.run.np import load_function
from tests.scalar_interp import Discarded, Interpreter

PROGRAMS = {
    "if_else": """
float4 f(float a, float b, float3 v) {
    float4 r = 0;
    if (a > 0) {
        r.xy = v.xy * a;
        if (b > a) r.z = b; else { r.w = -1; }
    } else if (b < -0.5) {
        r = float4(v, b);
    } else {
        r.yzw = v.zyx;
    }
    return r;
}""",
    "while_data_dependent": """
float f(float a, float b, float3 v) {
    float x = abs(a) * 10 + abs(v.x);
    int n = 0;
    while (x > 1) { x = x / 2; n = n + 1; if (n > 20) break; }
    return x + n;
}""",
    "break_continue": """
float f(float a, float b, float3 v) {
    float s = 0;
    for (int i = 0; i < 8; ++i) {
        float t = a * i + b;
        if (t < 0) continue;
        if (t > 3) break;
        s += t;
    }
    return s;
}""",
    "early_return_in_loop": """
float f(float a, float b, float3 v) {
    float x = a;
    for (int i = 0; i < 10; i++) {
        x = x * 1.5 + b;
        if (x > 4) return x * 100;
        if (x < -4) return -i;
    }
    return x;
}""",
    "out_inout_calls": """
void Acc(inout float3 s, float3 x, out float k) { s += x; k = dot(s, x); }
float Clamp01(float x) { if (x < 0) return 0; if (x > 1) return 1; return x; }
float4 f(float a, float b, float3 v) {
    float3 s = v;
    float k = 7;
    if (a > b) Acc(s, float3(a, b, a), k);
    else { Acc(s, v, k); Acc(s, v, k); }
    return float4(s, k + Clamp01(a));
}""",
    "struct_and_dynamic_index": """
struct P { float3 pos; float w; };
float f(float a, float b, float3 v) {
    float arr[4] = { 1, 2, 3, 4 };
    int i = ((int)(abs(a) * 3)) % 4;
    arr[i] = b;
    P p;
    p.pos = float3(a, b, arr[(i + 1) % 4]);
    p.w = arr[i];
    if (b > 0) p.pos.y = p.w * 2;
    return p.pos.x + p.pos.y * 10 + p.pos.z * 100 + arr[0] + arr[3];
}""",
    "do_while_nested": """
float f(float a, float b, float3 v) {
    float s = 0;
    int i = 0;
    do { s += (a > i ? a : b); i++; } while (s < 5 && i < 6);
    for (int j = 0; j < 3; j++) {
        for (int k = 0; k < 3; k++) {
            if (k == j) continue;
            s += k * b;
            if (s > 5) break;
        }
    }
    return s;
}""",
    "return_in_nested_if_loop": """
float g(float x, inout int steps) {
    [loop] for (int i = 0; i < 6; i++) {
        steps += 1;
        if (x > 2) { if (i > 1) return x; x += 0.5; } else { x = x * 2 + 0.25; }
    }
    return -x;
}
float f(float a, float b, float3 v) {
    int steps = 0;
    float r = g(a, steps);
    if (b > 0) r += g(b, steps);
    return r * 10 + steps;
}""",
}


def _compile(src: str):
    return compile_source(src, "<test>", Options()).module


def _lanes(n: int, seed: int):
    rng = np.random.default_rng(seed)
    a = rng.uniform(-3, 3, n)
    b = rng.uniform(-3, 3, n)
    a[:4] = [0.0, 1.0, -1.0, 2.0]  # boundary values of the conditions
    b[:4] = [0.0, 1.0, -0.5, 2.0]
    v = rng.uniform(-2, 2, (n, 3))
    return a, b, v


def _interp_all(module, a, b, v):
    interp = Interpreter(module)
    sig = module.function("f").sig
    out = []
    for k in range(len(a)):
        value, _ = interp.call(sig, [float(a[k]), float(b[k]), [float(x) for x in v[k]]])
        out.append(value)
    return np.array(out, dtype=np.float64)


@pytest.mark.parametrize("name", sorted(PROGRAMS))
def test_matches_scalar_interpreter(name):
    module = _compile(PROGRAMS[name])
    a, b, v = _lanes(300, seed=hash(name) % 1000)
    ev = load_function(module, "f", dtype="float64", chunk=128)  # several chunks
    got = ev({"a": a, "b": b, "v": v})["return"]
    want = _interp_all(module, a, b, v)
    np.testing.assert_allclose(got, want, rtol=1e-13, atol=0, equal_nan=True)


@settings(max_examples=25)
@given(st.lists(st.floats(-4, 4, allow_nan=False), min_size=1, max_size=12),
       st.sampled_from(sorted(PROGRAMS)))
def test_matches_scalar_interpreter_property(xs, name):
    module = _compile(PROGRAMS[name])
    a = np.array(xs)
    b = np.roll(a, 1) * 0.7
    v = np.stack([a, b, -a], axis=1)
    got = load_function(module, "f", dtype="float64")({"a": a, "b": b, "v": v})["return"]
    want = _interp_all(module, a, b, v)
    np.testing.assert_allclose(got, want, rtol=1e-13, atol=0, equal_nan=True)


def test_out_and_inout_parameters_of_the_entry():
    src = """
void f(float a, inout float2 acc, out int n, out float3 w) {
    n = 0;
    w = 1;
    while (acc.x < a) { acc.x += 0.75; n++; if (n == 3) { w.y = acc.x; } }
    if (a < 0) { acc.y = -a; return; }
    w.z = n;
}"""
    module = _compile(src)
    a = np.linspace(-2, 4, 37)
    acc = np.stack([np.linspace(1, -1, 37), np.zeros(37)], axis=1)
    out = load_function(module, "f", dtype="float64")({"a": a, "acc": acc})
    interp = Interpreter(module)
    sig = module.function("f").sig
    for k in range(len(a)):
        _, (acc_k, n_k, w_k) = interp.call(sig, [float(a[k]), list(acc[k]), None, None])
        assert list(out["acc"][k]) == acc_k
        assert out["n"][k] == n_k
        assert list(out["w"][k]) == w_k


def test_discard_marks_lanes():
    src = ("float4 f(float a, float b) : SV_Target "
           "{ if (a < 0) discard; return float4(a, b, 0, 1); }")
    module = _compile(src)
    a = np.array([-1.0, 0.5, -0.0, 2.0])
    out = load_function(module, "f", dtype="float64")({"a": a, "b": a * 2})
    interp = Interpreter(module)
    want = []
    for x in a:
        try:
            interp.call(module.function("f").sig, [float(x), float(2 * x)])
            want.append(False)
        except Discarded:
            want.append(True)
    assert list(out["discarded"]) == want
    assert np.array_equal(out["return"][~out["discarded"]][:, 0], a[~np.array(want)])


def test_uniform_loop_has_no_masks():
    """A loop over a uniform trip count compiles to a plain Python loop (no mask code)."""
    from hlslc.back.numpy import emit_numpy

    src = """
cbuffer cb { float4 gW[4]; int gCount; };
float4 f(float4 x) {
    float4 s = 0;
    for (int i = 0; i < 4; ++i) { if (i < gCount) s += gW[i] * x; }
    return s;
}"""
    text = emit_numpy(_compile(src))
    body = text.split("def f_f(")[1]
    assert "rt.select" not in body and "rt.some" not in body
    assert "if rt.u(" in body


# A `continue` in a do/while whose condition is lane-invariant (issue 8, item 10): the
# condition runs after the continue too.  Expected values are traced by hand below.
DO_WHILE_CONTINUE = {
    # i: 1 (continue; ++n -> 1), 2 (continue; n 2), 3 (s 3; n 3), 4 (s 7; n 4), 5 (s 12; n 5,
    # 5 < 5 fails): s = 12, i = 5, n = 5.  Skipping the condition after `continue` loses two
    # `++n` and gives s = 25, i = 7.
    "side_effect": ("""
int f(int a) {
    int i = 0;
    int n = 0;
    int s = 0;
    do {
        i = i + 1;
        if (i < 3) continue;
        s = s + i;
    } while (++n < 5);
    return s * 100 + i * 10 + n + a;
}""", 1255),
    # Every iteration continues: i = 1, 2, 3, 4 and 4 < 4 ends the loop.  Skipping the
    # condition never ends it (the evaluation hit the loop limit).
    "always_continue": ("""
int f(int a) {
    int i = 0;
    do {
        i = i + 1;
        if (i > 0) continue;
        i = 100;
    } while (i < 4);
    return i + a;
}""", 4),
}


@pytest.mark.parametrize("name", sorted(DO_WHILE_CONTINUE))
def test_do_while_continue_tests_the_condition(name):
    src, want = DO_WHILE_CONTINUE[name]
    module = _compile(src)
    a = np.array([0, 10, -3], dtype=np.int32)
    got = load_function(module, "f")({"a": a})["return"]
    assert list(got) == list(want + a)
