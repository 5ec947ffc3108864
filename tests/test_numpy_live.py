"""Moves of dead locals (hlslc.back.numpy_live) and the runtime's reuse of moved arrays.

Two tiers.  The liveness analysis itself, on small pieces of Python shaped like emitted code:
a load is moved only when no later path reads the name (the next iteration of a loop, the
other arm of a branch, a return's packed out values), never a module constant, never inside
a lazy construct.  Then whole shaders whose locals share arrays -- loops, branches under
masks, out/inout parameters, swizzle writes, per-lane loops -- checked bit for bit against
NumPy written here by hand (IEEE results of the same operations in the same order), so a
reused buffer that is still visible somewhere would show as a wrong value.
"""

from __future__ import annotations

import numpy as np
import pytest

from hlslc.back.numpy_live import add_moves
from hlslc.compiler import Options, compile_source
from hlslc.run import np_rt
from hlslc.run.np import load_function
from hlslc.run.np_rt import Runtime


def bits(a):
    a = np.asarray(a)
    return a.view(np.uint64 if a.dtype == np.float64 else np.uint32)


def moved(src: str) -> str:
    return add_moves(src)


def mv(name: str) -> str:
    return f"({name}, ({name} := None))[0]"


# --- the analysis on emitted-shaped Python ------------------------------------------------------


def test_a_last_use_is_moved_and_its_operator_becomes_a_runtime_call():
    src = "def f_a(g, m, v_x):\n    v_y = v_x * kf_2\n    return v_y\n"
    out = moved(src)
    assert f"v_y = rt.mul_({mv('v_x')}, kf_2)" in out
    assert "kf_2 :=" not in out  # a module constant is never rebound


def test_a_value_read_by_the_next_iteration_is_not_moved():
    src = ("def f_a(g, m, v_x):\n"
           "    v_acc = z_1\n"
           "    for i1 in rt.iterations():\n"
           "        v_acc = v_acc + v_x\n"
           "        if not rt.u(c):\n"
           "            break\n"
           "    else:\n"
           "        rt.runaway('f_a', 0)\n"
           "    return v_acc\n")
    out = moved(src)
    assert "v_x :=" not in out
    assert f"v_acc = rt.add_({mv('v_acc')}, v_x)" in out


def test_a_value_read_after_a_break_is_not_moved():
    src = ("def f_a(g, m, v_x):\n"
           "    for i1 in rt.iterations():\n"
           "        v_y = v_x * kf_2\n"
           "        break\n"
           "    return v_y + v_x\n")
    out = moved(src)
    assert "v_y = v_x * kf_2" in out
    assert f"return rt.add_({mv('v_y')}, {mv('v_x')})" in out


def test_both_arms_of_a_branch_count():
    src = ("def f_a(g, m, v_x):\n"
           "    if rt.some(m2):\n"
           "        v_y = v_x * kf_2\n"
           "    if rt.some(m3):\n"
           "        v_y = v_x + kf_2\n"
           "    return v_y\n")
    out = moved(src).splitlines()
    assert out[2].strip() == "v_y = v_x * kf_2"
    assert out[4].strip() == f"v_y = rt.add_({mv('v_x')}, kf_2)"
    src = ("def f_a(g, m, v_x):\n"
           "    if rt.u(c):\n"
           "        v_y = v_x * kf_2\n"
           "    else:\n"
           "        v_y = kf_2\n"
           "    return v_y + v_x\n")
    assert "v_y = v_x * kf_2" in moved(src)  # the else arm reads nothing, but the return does


def test_lazy_constructs_and_packed_results_keep_their_names():
    src = ("def f_a(g, m, v_x, v_o):\n"
           "    v_y = v_x * kf_2 if rt.u(c) else kf_2\n"
           "    v_t = v_o * kf_2\n"
           "    return (v_t, v_o)\n")
    out = moved(src)
    assert "v_x :=" not in out and "v_o :=" not in out


def test_only_reusing_consumers_get_moves():
    src = ("def f_a(g, m, v_x, v_y):\n"
           "    v_a = rt.setc_own(v_x, (1,), kf_2)\n"
           "    v_b = rt.dot(v_y, kf_2)\n"
           "    return f_b(g, m, v_a, v_b)\n")
    out = moved(src)
    assert "v_x :=" not in out and "v_y :=" not in out  # setc_own counts a named holder
    assert f"f_b(g, m, {mv('v_a')}, {mv('v_b')})" in out


# --- the runtime's in-place forms ----------------------------------------------------------------


def test_runtime_writes_into_a_temporary_only():
    rt = Runtime("float64")
    k = rt.const("f", 2.0)
    made = []

    def fresh(shape):
        a = np.arange(float(np.prod(shape))).reshape(shape) + 1.0
        made.append(id(a))
        return a

    def run():
        r = rt.mul_(fresh((3, 8)), k)
        assert id(r) == made[-1]  # written in place
        r = rt.max(fresh(8), k)  # (not inside an assert: pytest's rewriting holds values)
        assert id(r) == made[-1]
        r = rt.normalize(fresh((3, 8)))
        assert id(r) == made[-1]
        x = fresh((3, 8))
        keep = x
        r = rt.add_((x, (x := None))[0], k)
        assert r is not keep and np.array_equal(keep, np.arange(24.0).reshape(3, 8) + 1)
        small = fresh(8)
        r = rt.mul_(small, fresh((3, 8)))  # (8,) * (3, 8): only the right one fits
        assert id(r) == made[-1]
        assert rt.add_([1], [2]) == [1, 2]  # lists: the operator itself
        i = np.arange(4, dtype=np.int32)
        assert rt.add_(i, np.arange(4, dtype=np.uint32)).dtype == np.int64  # mixed: operator

    run()
    assert np_rt._TEMP_REFS == 2


# --- whole shaders, bit for bit against NumPy by hand ------------------------------------------


def _ev(src, dtype):
    return load_function(compile_source(src, "t.hlsl", Options()).module, "F", dtype=dtype)


def _inputs(dtype, n=41, seed=3):
    rng = np.random.default_rng(seed)
    x = rng.integers(-8, 9, (n, 4)).astype(dtype) * 0.5
    t = rng.integers(-3, 5, n).astype(dtype)
    return x, t


LOOP = """
float4 F(float4 x, float t) {
    float4 a = x * 2.0f;
    float4 acc = 0;
    for (int i = 0; i < 3; ++i) { acc = acc + a * t; a = a - 1.0f; }
    return acc + a;
}
"""


@pytest.mark.parametrize("dtype", ["float32", "float64"])
def test_loop_carried_values(dtype):
    ev = _ev(LOOP, dtype)
    x, t = _inputs(dtype)
    got = ev({"x": x, "t": t})["return"]
    a = x * 2
    acc = np.zeros_like(x)
    for _ in range(3):
        acc = acc + a * t[:, None]
        a = a - 1
    assert np.array_equal(bits(got), bits(acc + a))


MASKED = """
float4 F(float4 x, float t) {
    float4 a = x * 2.0f;
    float4 b;
    if (t > 0.0f) b = a * 3.0f;   // both arms read a: the first may not take it
    else b = a + 1.0f;
    float4 c = a;                 // c holds a's array
    a = a / 4.0f;                 // a's last use rebinds a: c must keep the old value
    float4 d = c * 5.0f;
    if (t > 1.0f) d = d - c;      // a masked update reads d and c again
    return b + c * 10.0f + a * 100.0f + d;
}
"""


@pytest.mark.parametrize("dtype", ["float32", "float64"])
def test_branches_under_masks_and_aliases(dtype):
    ev = _ev(MASKED, dtype)
    src = ev.source
    assert "rt.div_(" in src or "rt.mul_(" in src  # moves happened
    x, t = _inputs(dtype)
    got = ev({"x": x, "t": t})["return"]
    tt = t[:, None]
    a = x * 2
    b = np.where(tt > 0, a * 3, a + 1)
    c = a.copy()
    a = a / 4
    d = c * 5
    d = np.where(tt > 1, d - c, d)
    want = b + c * 10 + a * 100 + d
    assert np.array_equal(bits(got), bits(want))


PARAMS = """
void G(inout float4 v, out float4 w, float4 u) { w = v * u; v = v + u; u = u * 7.0f; }
float4 H(float4 p) { p = p * 2.0f; return p + 1.0f; }   // writes its own copy of p
float4 F(float4 x, float t) {
    float4 a = x * 2.0f;
    float4 b;
    float4 keep = a;
    G(a, b, x);                   // a updated through inout; keep still the old a
    float4 h = H(a);              // a is read again below: H may not take it
    float4 c = a * 3.0f;
    return a + b + c + keep * 10.0f + h * 100.0f + x * t;
}
"""


@pytest.mark.parametrize("dtype", ["float32", "float64"])
def test_out_and_inout_parameters(dtype):
    ev = _ev(PARAMS, dtype)
    x, t = _inputs(dtype)
    got = ev({"x": x, "t": t})["return"]
    a = x * 2
    keep = a.copy()
    b = a * x
    a = a + x
    h = a * 2 + 1
    c = a * 3
    want = a + b + c + keep * 10 + h * 100 + x * t[:, None]
    assert np.array_equal(bits(got), bits(want))


SWIZZLE = """
float4 F(float4 x, float t) {
    float4 a = x * 2.0f;
    float4 b = a;                 // b shares a's array
    a.y = t;                      // written in place only if nothing else holds a
    b = b * 3.0f;                 // b's last use of the shared array
    float4 c = a;
    c.xz = float2(t, -t);
    if (t > 0.0f) a.w = c.x;      // a masked swizzle write
    return a + b * 10.0f + c * 100.0f;
}
"""


@pytest.mark.parametrize("dtype", ["float32", "float64"])
def test_swizzle_writes(dtype):
    ev = _ev(SWIZZLE, dtype)
    x, t = _inputs(dtype)
    got = ev({"x": x, "t": t})["return"]
    a = x * 2
    b = a.copy()
    a[:, 1] = t
    b = b * 3
    c = a.copy()
    c[:, 0] = t
    c[:, 2] = -t
    a[:, 3] = np.where(t > 0, c[:, 0], a[:, 3])
    want = a + b * 10 + c * 100
    assert np.array_equal(bits(got), bits(want))


VARYING = """
float4 F(float4 x, float t) {
    float4 acc = 0;
    float4 a = x;
    int i = 0;
    while (i < int(t)) { acc = acc + a; a = a * 0.5f; i++; }   // per-lane trip count
    return acc + a * 10.0f;
}
"""


@pytest.mark.parametrize("dtype", ["float32", "float64"])
def test_per_lane_loops(dtype):
    ev = _ev(VARYING, dtype)
    x, t = _inputs(dtype)
    got = ev({"x": x, "t": t})["return"]
    acc = np.zeros_like(x)
    a = x.copy()
    for k in range(int(t.max())):
        on = (k < t.astype(int))[:, None]
        acc = np.where(on, acc + a, acc)
        a = np.where(on, a * 0.5, a)
    want = acc + a * 10
    assert np.array_equal(bits(got), bits(want))
