"""The --fast rewrites (hlslc/passes/fast.py): what they rewrite, and that the error each
introduces stays inside the bound its docstring derives, against float64 oracles written here
(np.power, v / |v|) -- on NumPy and, marked gl, on the GL driver."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from hlslc.compiler import Options, compile_source
from hlslc.ir import nodes as ir
from hlslc.ir.walk import nodes
from hlslc.passes.fast import REWRITES, parse_names, rewrite
from hlslc.run import np as hnp

SRC = """
float P(float x, float y) { return pow(x, y); }
float3 N(float3 v) { return normalize(v); }
float3 H(float3 a, float3 b) { return normalize(a + b); }
"""


def module():
    return compile_source(SRC, "fast.hlsl", Options()).module


def intrinsics(m, fn):
    return [n.name for n in nodes(m.function(fn).body) if isinstance(n, ir.Intrinsic)]


def ulps(got, ref, dtype):
    ref = np.asarray(ref, np.float64)
    return np.abs(np.asarray(got, np.float64) - ref) / \
        np.spacing(np.abs(ref).astype(dtype)).astype(np.float64)


def unit_pairs(n, max_deg, rng):
    a = rng.normal(size=(n, 3))
    a /= np.linalg.norm(a, axis=1, keepdims=True)
    t = np.cross(a, rng.normal(size=(n, 3)))
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    ang = np.radians(rng.uniform(0, max_deg, n))[:, None]
    b = np.cos(ang) * a + np.sin(ang) * t
    return a.astype(np.float32), b.astype(np.float32)


def test_names_are_checked_and_ordered():
    assert parse_names("pow,halfvec") == ("halfvec", "pow")
    assert parse_names("all") == tuple(REWRITES)
    assert parse_names(None) == () and parse_names("") == ()
    with pytest.raises(ValueError, match="unknown --fast rewrite 'exp'"):
        parse_names("pow,exp")


def test_rewrites_replace_exactly_their_nodes():
    m = module()
    assert rewrite(m, ()) is m
    p = rewrite(m, ["pow"])
    assert intrinsics(p, "P") == ["exp2", "log2"] and intrinsics(p, "N") == ["normalize"]
    r = rewrite(m, ["rsqrt"])
    assert sorted(intrinsics(r, "N")) == ["dot", "rsqrt"]
    assert "pow" in intrinsics(r, "P")
    h = rewrite(m, ["halfvec"])
    assert sorted(intrinsics(h, "H")) == ["dot", "rsqrt"]
    assert intrinsics(h, "N") == ["normalize"]  # not a sum: halfvec leaves it


def test_pow_within_derived_bound_numpy():
    rng = np.random.default_rng(1)
    x = np.exp(rng.uniform(np.log(0.0625), np.log(16.0), 20000))
    y = rng.uniform(-4.0, 4.0, 20000)  # |y log2 x| <= 16
    m = module()
    for dtype in ("float32", "float64"):
        xs, ys = x.astype(dtype), y.astype(dtype)
        ref = np.power(xs.astype(np.float64), ys.astype(np.float64))
        fast = hnp.load_function(m, "P", dtype=dtype, fast="pow")({"x": xs, "y": ys})["return"]
        plain = hnp.load_function(m, "P", dtype=dtype)({"x": xs, "y": ys})["return"]
        err = ulps(fast, ref, dtype)
        assert err.max() <= 36, (dtype, err.max())  # the bound of hlslc/passes/fast.py
        assert ulps(plain, ref, dtype).max() <= 1
        assert err.max() > 1  # the rewrite ran: it is less accurate than np.power


def test_pow_has_no_special_cases_numpy():
    m = module()
    got = hnp.load_function(m, "P", fast="pow")(
        {"x": np.array([0.0, 0.0, -1.0, 0.0]), "y": np.array([0.0, 2.0, 2.0, -1.0])})["return"]
    assert np.isnan(got[0]) and got[1] == 0.0 and np.isnan(got[2]) and got[3] == np.inf


def test_rsqrt_within_derived_bound_numpy():
    rng = np.random.default_rng(2)
    v = (rng.normal(size=(20000, 3)) * np.exp(rng.uniform(-7, 7, (20000, 1)))).astype(np.float32)
    ref = v.astype(np.float64) / np.linalg.norm(v.astype(np.float64), axis=1, keepdims=True)
    got = hnp.load_function(module(), "N", fast=["rsqrt"])({"v": v})["return"]
    assert ulps(got, ref, np.float32).max() <= 5


def test_halfvec_within_derived_bound_numpy():
    a, b = unit_pairs(20000, 150.0, np.random.default_rng(3))
    s = a.astype(np.float64) + b
    ref = s / np.linalg.norm(s, axis=1, keepdims=True)
    got = hnp.load_function(module(), "H", fast=["halfvec"])({"a": a, "b": b})["return"]
    err = np.abs(got - ref).max()
    assert err <= 3e-6  # 35 u, derived in hlslc/passes/fast.py
    # ...and near a = -b the identity cancels, as documented (179.5 degrees: <= 7.8e-3)
    a, b = unit_pairs(2000, 179.5, np.random.default_rng(4))
    keep = np.degrees(np.arccos(np.clip(np.sum(a * b, axis=1), -1, 1))) > 170
    s = a[keep].astype(np.float64) + b[keep]
    ref = s / np.linalg.norm(s, axis=1, keepdims=True)
    got = hnp.load_function(module(), "H", fast=["halfvec"])({"a": a[keep], "b": b[keep]})
    assert np.abs(got["return"] - ref).max() <= 7.8e-3


@pytest.mark.gl
def test_rewrites_within_bounds_on_gl():
    from hlslc.run import gl

    m = module()
    rng = np.random.default_rng(5)
    x = np.exp(rng.uniform(np.log(0.0625), np.log(16.0), 4096)).astype(np.float32)
    y = rng.uniform(-4.0, 4.0, 4096).astype(np.float32)
    ref = np.power(x.astype(np.float64), y.astype(np.float64))
    got = gl.load_function(m, "P", fast="pow")({"x": x, "y": y})["return"]
    assert ulps(got, ref, np.float32).max() <= 80  # GLSL 4.30 s4.7.1, as the case derives
    a, b = unit_pairs(4096, 150.0, rng)
    s = a.astype(np.float64) + b
    ref = s / np.linalg.norm(s, axis=1, keepdims=True)
    ev = gl.load_function(m, "H", fast=["halfvec"])
    assert "inversesqrt(2.0 + 2.0 * dot(" in ev.shader.source
    assert np.abs(ev({"a": a, "b": b})["return"] - ref).max() <= 3e-6


def hlslc(*args):
    return subprocess.run([sys.executable, "-m", "hlslc", *args], capture_output=True,
                          text=True)


def test_compile_flag(tmp_path):
    f = tmp_path / "p.hlsl"
    f.write_text("float4 PS(float4 c : COLOR) : SV_Target { return pow(c, 2.2); }\n")
    out = hlslc("compile", str(f), "-E", "PS", "-T", "ps_5_0", "--target", "glsl",
                "--fast", "pow")
    assert out.returncode == 0, out.stderr
    body = out.stdout.split("vec4 PS(vec4 c)", 1)[1].split("}", 1)[0]
    assert body.split() == ["{", "return", "exp2(vec4(2.2)", "*", "log2(c));"]
    plain = hlslc("compile", str(f), "-E", "PS", "-T", "ps_5_0", "--target", "glsl")
    assert "mix(" in plain.stdout.split("vec4 PS(vec4 c)", 1)[1]  # D3D pow's x <= 0 cases
    bad = hlslc("compile", str(f), "-E", "PS", "-T", "ps_5_0", "--fast", "pow,nope")
    assert bad.returncode == 2
    assert "hlslc: error: unknown --fast rewrite 'nope' (known: halfvec, rsqrt, pow, or all)" \
        in bad.stderr


def test_eval_flag(tmp_path):
    f = tmp_path / "p.hlsl"
    f.write_text("float F(float x, float y) { return pow(x, y); }\n")
    np.savez(tmp_path / "in.npz", x=np.array([0.0, 4.0], np.float32),
             y=np.array([0.0, 0.5], np.float32))
    for fast, first in ((None, 1.0), ("pow", None)):
        out = tmp_path / f"out{fast}.npz"
        argv = ["eval", str(f), "-F", "F", "--inputs", str(tmp_path / "in.npz"), "-o", str(out),
                "--fp", "ieee"] + (["--fast", fast] if fast else [])
        r = hlslc(*argv)
        assert r.returncode == 0, r.stderr
        got = np.load(out)["return"]
        assert got[1] == 2.0
        assert (np.isnan(got[0]) if first is None else got[0] == first)


def test_prepare_runs_the_rewrites_before_legalize():
    from hlslc.passes.pipeline import prepare, user_rewrites

    def selects(mod):
        return sum(isinstance(n, ir.Select) for n in nodes(mod.function("P").body))

    m = module()
    assert intrinsics(prepare(m, "numpy"), "P") == ["pow"]  # NumPy has D3D's pow natively
    assert selects(prepare(m, "glsl")) > 0  # GLSL: exp2(y log2 x) plus the x <= 0 cases
    for target in ("numpy", "glsl"):
        fast = prepare(user_rewrites(m, fast=("pow",)), target)
        assert intrinsics(fast, "P") == ["exp2", "log2"] and selects(fast) == 0


def test_float64_ulp_distance_is_exact():
    # The conformance judge measures the float64 cases of conformance/cases/fast/ in float64
    # ULPs; a difference of a few ULPs near 1.0 must not round away (the ordered bits are
    # ~2^62, beyond float64's exact integers).
    from hlslc.conform.compare import ulp_distance

    one = np.float64(1.0)
    for k in (1, 3, 9, 511):
        assert ulp_distance(np.array([one + k * np.spacing(one)]), np.array([one]))[0] == k
    assert ulp_distance(np.array([-0.0]), np.array([5e-324]))[0] == 1
