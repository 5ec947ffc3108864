"""Scene specialization passes: unrolling (passes/unroll.py), inlining (passes/inline.py),
dead locals (passes/dce.py) and the driver `passes.pipeline.specialize` with `passes.fold`.

Each rewrite must compute what the program computed before: checked lane by lane on NumPy
against the unrewritten program (bit for bit: the passes only reorder nothing and fold in
float32, as the runtime computes), against the float64 oracle of reference/oracles.py for
Luna's shader, and on GL (glslang compiles the rewritten GLSL; the driver's result agrees
with NumPy's).  Structural checks pin what each pass must and must not touch.
"""

from __future__ import annotations

import numpy as np
import pytest

from hlslc.compiler import Options, compile_file, compile_source
from hlslc.ir import nodes as ir
from hlslc.ir.verify import verify_module
from hlslc.ir.walk import nodes, statements
from hlslc.passes.dce import eliminate_dead_locals
from hlslc.passes.inline import inline_calls
from hlslc.passes.pipeline import specialize
from hlslc.passes.unroll import MAX_TRIPS, unroll_loops
from hlslc.reference import oracles
from hlslc.run.np import load_function

DEFAULT = "reference/Default.hlsl"


def _module(src: str, entry: str | None = None):
    opts = Options(entry=entry, profile="ps_5_0" if entry else None)
    return compile_source(src, "t.hlsl", opts).module


def _count(module, kind) -> int:
    return sum(1 for f in module.functions for n in nodes(f.body) if isinstance(n, kind))


def _run(module, name, inputs, uniforms=None):
    return load_function(module, name)(inputs, uniforms or {})


LOOPS = """
cbuffer C { float4 w[4]; int n; };
float up(float x)
{
    float acc = 0.0f;
    for (int i = 0; i < 4; ++i) acc += w[i].x * x + i;
    for (int j = 3; j >= 1; j = j - 1) acc = acc * 0.5f + w[j].y;
    return acc;
}
float dynamic(float x)
{
    float acc = 0.0f;
    for (int i = 0; i < n; ++i) acc += x;          // a uniform bound: unknown count
    for (int k = 0; k < 4; ++k) { if (x > k) break; acc += 1.0f; }   // break
    for (int m = 0; m < 4; ++m) { acc += x; m += 1; }  // the body writes the counter
    [loop] for (int q = 0; q < 2; ++q) acc += x;       // asked to stay a loop
    return acc;
}
float many(float x)
{
    float acc = 0.0f;
    for (int i = 0; i < MANY; ++i) acc += x;
    return acc;
}
""".replace("MANY", str(MAX_TRIPS + 1))


def test_unrolls_constant_loops_only_and_keeps_results():
    module = _module(LOOPS)
    out = unroll_loops(module)
    verify_module(out, after="unroll")
    assert not any(isinstance(n, ir.Loop) for n in nodes(out.function("up").body))
    assert _count(ir.Module(out.structs, out.cbuffers, out.globals,
                            (out.function("dynamic"),)), ir.Loop) == 4
    assert any(isinstance(n, ir.Loop) for n in nodes(out.function("many").body))
    rng = np.random.default_rng(1)
    x = rng.normal(size=64).astype(np.float32)
    cb = {"w": rng.normal(size=(4, 4)), "n": 3}
    for name in ("up", "dynamic", "many"):
        want = _run(module, name, {"x": x}, cb)["return"]
        assert np.array_equal(_run(out, name, {"x": x}, cb)["return"], want)
    # The hand-computed value of `up` (float64; float32 rounding bounds the difference).
    w = np.float32(cb["w"]).astype(np.float64)
    acc = sum(w[i, 0] * x + i for i in range(4))
    for j in (3, 2, 1):
        acc = acc * 0.5 + w[j, 1]
    assert np.allclose(_run(out, "up", {"x": x}, cb)["return"], acc, rtol=1e-5, atol=1e-5)


CALLS = """
cbuffer C { float k; };
float clampish(float d, float lim)
{
    if (d > lim)
        return 0.0f;
    float t = d / lim;
    if (t < 0.25f) { return t * 4.0f; }
    return 1.0f - t;
}
void split(float v, out float a, inout float b) { a = v * 2.0f; b = b + v; }
float looped(float x)
{
    for (int i = 0; i < 8; ++i) { if (x < i) return i; }
    return -1.0f;
}
float top(float x)
{
    float a;
    float b = 1.0f;
    split(x, a, b);
    return clampish(x, k) + a * 10.0f + b * 100.0f + looped(x);
}
"""


def test_inlines_early_returns_and_out_params_keeps_loop_returns():
    module = _module(CALLS)
    out = inline_calls(module)
    verify_module(out, after="inline")
    # `looped` returns inside a loop: its call stays; the others are inlined.
    calls = [s.callee.name for s in statements(out.function("top").body)
             if isinstance(s, ir.Call)]
    assert calls == ["looped"]
    x = np.linspace(-2.0, 9.0, 97, dtype=np.float32)
    want = _run(module, "top", {"x": x}, {"k": 3.0})["return"]
    assert np.array_equal(_run(out, "top", {"x": x}, {"k": 3.0})["return"], want)
    # By hand: clampish, split's a = 2x and b = 1 + x, looped = first i with x < i.
    t = x / np.float32(3.0)
    clamp = np.where(x > 3.0, 0.0, np.where(t < 0.25, t * 4.0, 1.0 - t))
    looped = np.array([next((i for i in range(8) if v < i), -1.0) for v in x])
    expect = clamp + 2 * x * 10.0 + (1.0 + x) * 100.0 + looped
    assert np.allclose(want, expect, rtol=1e-5, atol=1e-4)


def test_dead_locals_go_calls_stay():
    src = """
    float g(float x, out float y) { y = x; return x + 1.0f; }
    float f(float x)
    {
        float unused = x * 3.0f;
        float3 v = float3(x, x, x);
        v.y = 2.0f;                 // a partial write of an unread local
        float y;
        float r = g(x, y);          // r unread: the call stays, its result is dropped
        return x;
    }
    """
    out = eliminate_dead_locals(_module(src))
    verify_module(out, after="dce")
    body = out.function("f").body
    assert [s.var.name for s in statements(body) if isinstance(s, ir.Declare)] == ["y"]
    (call,) = [s for s in statements(body) if isinstance(s, ir.Call)]
    assert call.result is None


def _default(counts):
    d, p, s = counts
    defines = {"NUM_DIR_LIGHTS": str(d), "NUM_POINT_LIGHTS": str(p), "NUM_SPOT_LIGHTS": str(s)}
    return compile_file(DEFAULT, Options(defines=defines, entry="PS", profile="ps_5_0")).module


def _values(n_lights: int, grey: bool):
    rng = np.random.default_rng(4)
    lights = []
    for _ in range(n_lights):
        d = rng.normal(size=3)
        strength = np.full(3, rng.uniform(0.2, 1.0)) if grey else rng.uniform(0.2, 1.0, 3)
        lights.append({"Strength": strength, "FalloffStart": 1.0,
                       "Direction": d / np.linalg.norm(d), "FalloffEnd": 6.0,
                       "Position": rng.uniform(-3, 3, 3), "SpotPower": 8.0})
    v = {"gDiffuseAlbedo": np.array([0.8, 0.4, 0.3, 1.0]),
         "gFresnelR0": np.full(3, 0.04) if grey else np.array([0.05, 0.04, 0.02]),
         "gRoughness": 0.3, "gEyePosW": np.array([0.0, 4.0, -6.0]),
         "gAmbientLight": np.array([0.2, 0.2, 0.3, 1.0]), "gLights": lights}
    as_f32 = {k: x if k == "gLights" else np.float32(x).astype(np.float64) for k, x in v.items()}
    as_f32["gLights"] = [{k: np.float32(x).astype(np.float64) for k, x in light.items()}
                         for light in lights]
    zero = {k: np.zeros_like(np.asarray(x, np.float64)) for k, x in lights[0].items()}
    as_f32["gLights"] += [zero] * (16 - n_lights)  # the slots the shader never reads
    return as_f32


def _lanes(n=4096):
    rng = np.random.default_rng(9)
    pos = rng.uniform(-4, 4, (n, 3)).astype(np.float32)
    nrm = (rng.normal(size=(n, 3)) * 0.3 + [0, 1, 0]).astype(np.float32)
    return {"pin.PosH": np.zeros((n, 4), np.float32), "pin.PosW": pos, "pin.NormalW": nrm}


@pytest.mark.parametrize("counts,grey", [((3, 0, 0), True), ((3, 0, 0), False),
                                         ((1, 2, 2), True)])
def test_specialized_default_ps_is_the_same_program(counts, grey):
    module = _default(counts)
    values = _values(sum(counts), grey)
    specialized = specialize(module, values, verify=True)
    # Unrolled, inlined, folded: one function, no loop, no call, no uniform read left.
    assert [f.sig.name for f in specialized.functions] == ["PS"]
    assert _count(specialized, ir.Loop) == 0 and _count(specialized, ir.Call) == 0
    assert not any(isinstance(n, ir.Load) and n.var.kind is ir.VarKind.UNIFORM
                   for f in specialized.functions for n in nodes(f.body))
    if grey:  # grey lights and R0: the Fresnel/specular chain runs on scalars
        fresnel = [s for s in statements(specialized.functions[0].body)
                   if isinstance(s, ir.Declare) and s.var.name == "reflectPercent"]
        assert fresnel and all(str(s.var.type) == "float" for s in fresnel)
    lanes = _lanes()
    plain = load_function(module, "PS")(lanes, values)["return"]
    got = load_function(specialized, "PS")(lanes, {})["return"]
    # Same float32 operations in the same order (x + 0 may turn a -0 into +0; equal).
    assert np.array_equal(got, plain)
    want = oracles.ps(lanes["pin.PosW"], lanes["pin.NormalW"], values, values, *counts)
    # float32 vs float64 through normalize/pow/division: measured max 2e-6 relative.
    assert np.allclose(got, want, rtol=1e-4, atol=1e-5)


def test_partial_folding_keeps_animated_lights_uniform():
    module = _default((3, 0, 0))
    values = _values(3, False)
    fold = dict(values, gLights=[values["gLights"][0], None, *values["gLights"][2:]])
    specialized = specialize(module, fold, verify=True)
    reads = {n.var.name for f in specialized.functions for n in nodes(f.body)
             if isinstance(n, ir.Load) and n.var.kind is ir.VarKind.UNIFORM}
    assert reads == {"gLights"}
    lanes = _lanes(512)
    plain = load_function(module, "PS")(lanes, values)["return"]
    got = load_function(specialized, "PS")(lanes, {"gLights": values["gLights"]})["return"]
    assert np.array_equal(got, plain)


@pytest.mark.gl
def test_specialized_ps_on_gl_agrees_with_numpy():
    import shutil
    import subprocess

    from hlslc.back.glsl import emit_glsl
    from hlslc.run.gl import load_function as gl_function

    module = specialize(_default((1, 2, 2)), _values(5, True), verify=True)
    glsl = emit_glsl(module).source
    path = "/tmp/hlslc_test_specialized.frag"
    with open(path, "w") as f:
        f.write(glsl)
    validator = shutil.which("glslangValidator")
    assert validator is not None  # installed on every machine these tests run on
    res = subprocess.run([validator, path], capture_output=True, text=True)
    assert res.returncode == 0, res.stdout + res.stderr
    lanes = _lanes(2048)
    want = load_function(module, "PS")(lanes, {})["return"]
    got = gl_function(module, "PS")(lanes, {})["return"]
    # GLSL's ULP bounds on normalize/pow/division; measured max 3e-6 absolute here.
    assert np.allclose(got, want, rtol=1e-4, atol=1e-5)
