"""How the NumPy evaluator takes its inputs (hlslc.run.np): unread leaves, views, flushing.

The contract (hlslc.run.contract) checks every input leaf -- presence, shape, dtype -- whatever
the function reads, so its errors do not depend on the shader's body.  A leaf the function
never reads (`passes.dce.unread_leaves`, the analysis the GL runtime uses) is then never
converted: its values cannot change a result.  Expected values are exact small integers
(computed here in float64) and the D3D rule that float32 denormals flush to sign-preserving
zero at a function's inputs and outputs.
"""

from __future__ import annotations

import numpy as np
import pytest

from hlslc.compiler import Options, compile_source
from hlslc.run.np import load_function

STRUCT = """
struct Pix { float4 PosH; float3 PosW; float3 NormalW; int Id; };
float3 only_some(Pix p) { return p.PosW * 2 + p.NormalW; }
float3 passes_on(Pix p) { return only_some(p); }
void scale(inout Pix p) { p.PosW = p.PosW * 2; }
float3 plain(float3 a, float b) { return a * b; }
"""


def _mod():
    return compile_source(STRUCT, "<inputs>", Options()).module


def _pix(n=23, seed=3, pos_h=None):
    rng = np.random.default_rng(seed)
    return {"p.PosH": np.zeros((n, 4), np.float32) if pos_h is None else pos_h,
            "p.PosW": rng.integers(-8, 8, (n, 3)).astype(np.float32),
            "p.NormalW": rng.integers(-8, 8, (n, 3)).astype(np.float32),
            "p.Id": np.arange(n, dtype=np.int32)}


@pytest.mark.parametrize("dtype", ["float32", "float64"])
def test_unread_leaves_cannot_change_results(dtype):
    m = _mod()
    ev = load_function(m, "only_some", dtype=dtype, chunk=7)  # several chunks, a short last
    assert ev.unread_inputs == ("p.PosH", "p.Id")
    x = _pix()
    want = x["p.PosW"].astype(np.float64) * 2 + x["p.NormalW"]
    got = ev(x)["return"]
    assert got.dtype == np.dtype(dtype)
    np.testing.assert_array_equal(got, want)
    # NaN, inf, denormals and huge values in the unread leaf: the same result, bit for bit.
    bad = np.array([np.nan, np.inf, 1e-41, 3e38], np.float32)
    odd = ev(dict(x, **{"p.PosH": np.resize(bad, (23, 4))}))["return"]
    assert odd.tobytes() == got.tobytes()
    # Passing the struct on reads it whole: nothing is skipped, and the result is the same.
    ev2 = load_function(m, "passes_on", dtype=dtype, chunk=7)
    assert ev2.unread_inputs == ()
    assert ev2(x)["return"].tobytes() == got.tobytes()


def test_unread_leaves_are_still_checked_by_the_contract():
    ev = load_function(_mod(), "only_some")
    read = load_function(_mod(), "passes_on")  # reads p.PosH (through the callee)
    bad = np.array([["a"] * 4] * 5)
    for f in (ev, read):
        with pytest.raises(ValueError, match=r"input 'p\.PosH' has dtype <U1, which does not "
                                             r"convert to float4"):
            f(_pix(5, pos_h=bad))
        with pytest.raises(ValueError, match=r"input 'p\.PosH' \(float4\) has shape \(5, 3\), "
                                             r"expected \(5, 4\)"):
            f(_pix(5, pos_h=np.zeros((5, 3), np.float32)))
        x = _pix(5)
        del x["p.PosH"]
        with pytest.raises(ValueError, match=r"missing input 'p\.PosH'"):
            f(x)


def test_an_inout_parameter_passes_its_unread_fields_through():
    ev = load_function(_mod(), "scale", chunk=4)
    assert ev.unread_inputs == ()  # its value is also an output
    x = _pix(9, pos_h=np.arange(36, dtype=np.float32).reshape(9, 4))
    out = ev(x)
    np.testing.assert_array_equal(out["p.PosH"], x["p.PosH"])
    np.testing.assert_array_equal(out["p.Id"], x["p.Id"])
    np.testing.assert_array_equal(out["p.PosW"], x["p.PosW"] * 2)


def test_inputs_of_the_right_layout_are_read_in_place_and_never_written():
    ev = load_function(_mod(), "plain", chunk=5)
    rng = np.random.default_rng(1)
    a_rows = rng.integers(-9, 9, (3, 12)).astype(np.float32)  # lanes-contiguous rows
    b = rng.integers(-9, 9, 12).astype(np.float32)
    keep_a, keep_b = a_rows.copy(), b.copy()
    for a in (a_rows.T, np.ascontiguousarray(a_rows.T), a_rows.T.astype(np.float64)):
        out = ev({"a": a, "b": b})["return"]
        np.testing.assert_array_equal(out, keep_a.T * keep_b[:, None])
        assert not np.shares_memory(out, a) and not np.shares_memory(out, b)
    np.testing.assert_array_equal(a_rows, keep_a)
    np.testing.assert_array_equal(b, keep_b)


def test_denormal_inputs_flush_whatever_their_layout():
    ev32 = load_function(_mod(), "plain")
    tiny = np.float32(1e-41)  # a float32 denormal
    rows = np.array([[tiny, -tiny, 1.0, 2.0]] * 3, np.float32)  # (3, 4): a[l] of lane l
    b = np.ones(4, np.float32)
    for a in (rows.T, np.ascontiguousarray(rows.T), rows.T.astype(np.float64)):
        out = ev32({"a": a, "b": b})["return"]
        assert out[:2].tolist() == [[0.0] * 3] * 2 and np.signbit(out[1]).all()
        assert out[2:].tolist() == [[1.0] * 3, [2.0] * 3]
    # A denormal scalar leaf (read in place when it is float32) flushes too.
    out = ev32({"a": np.ones((4, 3), np.float32), "b": np.array([tiny, -tiny, 1, 2],
                                                                np.float32)})["return"]
    assert out[:2].tolist() == [[0.0] * 3] * 2 and np.signbit(out[1]).all()
    # A product that lands in the denormal range is flushed at the output.
    out = ev32({"a": np.full((2, 3), 1e-20, np.float32),
                "b": np.array([1e-20, 1.0], np.float32)})["return"]
    assert out[0].tolist() == [0.0] * 3 and out[1, 0] == np.float32(1e-20)
    # float64 keeps denormals (D3D preserves double denormals), and so does ieee.
    for kw in ({"dtype": "float64"}, {"fp": "ieee"}):
        out = load_function(_mod(), "plain", **kw)({"a": rows.T, "b": b})["return"]
        assert out[0, 0] == tiny and out[1, 0] == -tiny


def test_denormal_uniforms_flush_at_float32():
    src = """cbuffer C { float3 k; float s; };
             float3 f(float3 a) { return a * k; }
             float g(float x) { return x * s; }"""
    m = compile_source(src, "<u>", Options()).module
    a = np.ones((3, 3), np.float32)
    tiny = 1e-41
    out = load_function(m, "f")({"a": a}, {"k": [tiny, 1.0, -tiny]})["return"]
    assert out[0].tolist() == [0.0, 1.0, 0.0] and np.signbit(out[0, 2])
    out = load_function(m, "g")({"x": np.ones(2, np.float32)}, {"s": tiny})["return"]
    assert out.tolist() == [0.0, 0.0]
    kept = load_function(m, "f", dtype="float64")({"a": a}, {"k": [tiny, 1, 1]})["return"]
    assert kept[0, 0] == np.float32(tiny)
