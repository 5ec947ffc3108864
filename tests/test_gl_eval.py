"""GL evaluation (`hlslc.run.gl.load_function`): discard, loop forms, reused GL objects and
the lane layout, checked against values worked out by hand.

Functions that `discard` report a `discarded` leaf on both backends (the eval contract,
`hlslc.run.contract`); GL compute shaders cannot discard, so `passes.discard` lowers it to a
flag and an early return.  Loops whose condition or step holds a call are reshaped by
`passes.loop_forms`.  The runtime reuses its buffers and programs across calls and skips
input leaves the function never reads; the tests check each of those by their effect.
"""

from __future__ import annotations

import numpy as np
import pytest

from hlslc.compiler import Options, compile_source
from hlslc.ir import nodes as ir
from hlslc.ir.walk import statements
from hlslc.passes.loop_forms import lower_loop_forms, spellable

BACKENDS = ["numpy", pytest.param("gl", marks=pytest.mark.gl)]


def mod(src: str):
    return compile_source(src, "t.hlsl", Options()).module


def load(backend: str, module, name: str):
    if backend == "gl":
        from hlslc.run.gl import load_function
    else:
        from hlslc.run.np import load_function
    return load_function(module, name)


DISCARD = """
void kill(float t) { if (t > 2.0f) discard; }
float spin(float a)
{
    // A discard inside a callee inside a loop that only a discard or i == 4 ends.
    int i = 0;
    while (true) {
        kill(a * i);
        i++;
        if (i == 4) break;
    }
    return a + i;
}
float4 shade(float a, out int k)
{
    k = 7;
    if (a < 0.0f) discard;
    k = 3;
    float r = spin(a);
    return float4(r, a, 0, 1);
}
float plain(float a) { return a * 3; }
"""


@pytest.mark.parametrize("backend", BACKENDS)
def test_discarded_lanes_are_reported(backend):
    a = np.array([-1.0, 0.5, 1.0, 0.75, 0.0, 3.0, -0.0], np.float32)
    out = load(backend, mod(DISCARD), "shade")({"a": a})
    # By hand: a < 0 discards; spin discards when a * i > 2 for some i in 0..3, i.e. a > 2/3.
    want = np.array([True, False, True, True, False, True, False])
    np.testing.assert_array_equal(out["discarded"], want)
    keep = ~want
    np.testing.assert_array_equal(out["return"][keep][:, 0], a[keep] + 4)
    np.testing.assert_array_equal(out["return"][keep][:, 1], a[keep])
    np.testing.assert_array_equal(out["k"][keep], 3)
    assert set(out) == {"return", "k", "discarded"}


def test_discard_lowering_stops_callers():
    """After `lower_discard`, no discard is left, and every call of a function that may
    discard is followed by a test of the flag that returns, so a caller stops where the
    pixel shader would (a loop that only a discard ends cannot spin)."""
    from hlslc.passes.discard import discarding, flag_var, lower_discard

    m = mod(DISCARD)
    flag = flag_var()
    low = lower_discard(m, flag)
    assert {s.name for s in discarding(m)} == {"kill", "spin", "shade"}
    assert low.globals[-1].var is flag
    for f in low.functions:
        body = list(statements(f.body))
        assert not any(isinstance(s, ir.Discard) for s in body)
        for block in (s for s in body if isinstance(s, ir.Block)):
            for k, call in enumerate(block.stmts):
                nxt = block.stmts[k + 1] if k + 1 < len(block.stmts) else None
                if isinstance(call, ir.Call) and call.callee.name in ("kill", "spin"):
                    assert isinstance(nxt, ir.If) and nxt.cond.var is flag
                    assert isinstance(list(statements(nxt.then))[-1], ir.Return)
    plain = next(f for f in low.functions if f.sig.name == "plain")
    assert plain is next(f for f in m.functions if f.sig.name == "plain")


@pytest.mark.parametrize("backend", BACKENDS)
def test_function_that_cannot_discard_has_no_discarded_leaf(backend):
    """A discard elsewhere in the module does not reach `plain`, so neither does the leaf."""
    a = np.array([1.0, -2.0], np.float32)
    out = load(backend, mod(DISCARD), "plain")({"a": a})
    assert set(out) == {"return"}
    np.testing.assert_array_equal(out["return"], a * 3)


@pytest.mark.parametrize("backend", BACKENDS)
def test_output_named_discarded_is_refused(backend):
    m = mod("float f(float a, out float discarded) { discarded = a; if (a < 0) discard; "
            "return a; }")
    with pytest.raises(ValueError, match="'discarded' would hide the discard flag"):
        load(backend, m, "f")


LOOPS = """
int bump(int i) { return i + 1; }
int limit(int i) { return 5 - i % 2; }
int walk(int n)
{
    int acc = 0;
    // a call in the condition and in the step, and a continue that must still step
    for (int i = 0; i < limit(n); i = bump(i)) {
        if (i == 2) continue;
        acc += i * 10;
    }
    int j = 0;
    do {
        j = bump(j);
        if (j == 3) continue;
        acc += j;
    } while (j < limit(n));
    return acc;
}
"""


def test_loop_forms_leave_only_spellable_loops():
    m = mod(LOOPS)
    low = lower_loop_forms(m)
    loops = [s for f in low.functions for s in statements(f.body) if isinstance(s, ir.Loop)]
    assert loops and all(spellable(s) for s in loops)
    assert not all(spellable(s) for f in m.functions for s in statements(f.body)
                   if isinstance(s, ir.Loop))
    assert lower_loop_forms(low) is low  # nothing left to do: the same module


@pytest.mark.parametrize("backend", BACKENDS)
def test_loops_with_calls_in_condition_and_step(backend):
    n = np.array([0, 1, 2, 3], np.int32)
    out = load(backend, mod(LOOPS), "walk")({"n": n})
    # By hand: limit is 5 for even n, 4 for odd.  for: i in 0..limit-1 without 2, times 10;
    # do/while: j = 1.. while j < limit, without 3 (j runs 1..limit).
    want = []
    for k in n:
        lim = 5 - k % 2
        want.append(sum(10 * i for i in range(lim) if i != 2)
                    + sum(j for j in range(1, lim + 1) if j != 3))
    np.testing.assert_array_equal(out["return"], want)


STRUCT = """
struct Pix { float4 PosH; float3 PosW; float3 NormalW; };
float3 only_some(Pix p) { return p.PosW * 2 + p.NormalW; }
float3 passes_on(Pix p) { return only_some(p); }
"""


@pytest.mark.gl
def test_unread_input_leaves_are_not_uploaded():
    from hlslc.run.gl import load_function

    m = mod(STRUCT)
    rng = np.random.default_rng(3)
    x = {"p.PosH": np.full((5, 4), np.nan, np.float32),
         "p.PosW": rng.integers(-8, 8, (5, 3)).astype(np.float32),
         "p.NormalW": rng.integers(-8, 8, (5, 3)).astype(np.float32)}
    want = x["p.PosW"] * 2 + x["p.NormalW"]
    ev = load_function(m, "only_some")
    assert [s.key for s in ev.lanes.in_slots] == ["p.PosW", "p.NormalW"]
    np.testing.assert_array_equal(ev(x)["return"], want)
    # Passing the struct on reads it whole: every leaf keeps its region.
    ev2 = load_function(m, "passes_on")
    assert [s.key for s in ev2.lanes.in_slots] == ["p.PosH", "p.PosW", "p.NormalW"]
    np.testing.assert_array_equal(ev2(x)["return"], want)


@pytest.mark.gl
def test_calls_reuse_gl_objects_and_results_do_not_alias():
    from hlslc.run.gl import buffer_pool, load_function

    m = mod("float4 f(float a, int b) { return float4(a, b, a * b, -a); }")
    ev = load_function(m, "f")
    assert load_function(m, "f").program is ev.program  # cached per (module, function)
    a = np.arange(1000, dtype=np.float32)
    b = np.arange(1000, dtype=np.int64) - 500  # converted on the way in
    first = ev({"a": a, "b": b})
    pool = buffer_pool(ev.ctx)
    bufs = dict(pool.buffers)
    second = ev({"a": a[:10] + 1, "b": b[:10]})  # fewer lanes: nothing re-created
    assert all(pool.buffers[k] is v for k, v in bufs.items())
    np.testing.assert_array_equal(first["return"][:, 0], a)  # untouched by the second call
    np.testing.assert_array_equal(first["return"][:, 1], b)
    np.testing.assert_array_equal(second["return"][:, 2], (a[:10] + 1) * b[:10])
    big = ev({"a": np.ones(70000, np.float32), "b": np.full(70000, 2)})  # grows the buffers
    assert any(pool.buffers[k] is not v for k, v in bufs.items())
    np.testing.assert_array_equal(big["return"][-1], [1, 2, 2, -1])


@pytest.mark.gl
def test_more_lanes_than_one_dispatch_row():
    """Past 65535 groups of 64 lanes (the guaranteed maximum in x) lanes go into rows of y."""
    from hlslc.run.gl import load_function

    n = 65535 * 64 + 130
    ev = load_function(mod("uint f(uint i) { return i * 3u + 1u; }"), "f")
    i = np.arange(n, dtype=np.uint32)
    out = ev({"i": i})["return"]
    assert out.shape == (n,)
    np.testing.assert_array_equal(out[-200:], i[-200:] * 3 + 1)
    assert np.array_equal(out, i * 3 + 1)


@pytest.mark.parametrize("backend", BACKENDS)
def test_static_named_discarded_in_a_discarding_function(backend):
    """The GL wrapper's discard flag is a generated global: an HLSL static of that name keeps
    its name and value, and the flag steps aside."""
    m = mod("static float discarded = 4;\n"
            "float f(float a) { if (a > discarded) discard; return a + discarded; }")
    a = np.array([1.0, 5.0, -3.0], np.float32)
    out = load(backend, m, "f")({"a": a})
    np.testing.assert_array_equal(out["discarded"], [False, True, False])
    np.testing.assert_array_equal(out["return"][[0, 2]], [5.0, 1.0])
