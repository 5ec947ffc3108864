"""NumPy backend: lane-invariant values are computed once per evaluator call, not per chunk.

The emitted code memoizes every maximal lane-invariant expression (and calls whose inputs are
all lane-invariant) in a per-call cache keyed by the identity of the values it reads.  These
tests count runtime calls through a wrapped `rt` method, inspect the emitted source, and check
the results against tests/scalar_interp.py (a per-lane interpreter) and hand-written oracles.
"""

from __future__ import annotations

import numpy as np

from hlslc.compiler import Options, compile_file, compile_source
from hlslc.run.np import load_function, module_source
from tests.scalar_interp import Discarded, Interpreter

LOOP_SRC = """
cbuffer cb { float3 gDirs[3]; float gScale; };
float3 unitDir(float3 d) { return d / length(d); }
float shade(float3 d, float3 n) {
    float3 u = d / length(d) * (1.0f - gScale);  // d is lane-invariant at every call site
    return max(dot(u, n), 0.0f);
}
float f(float3 n, float a) {
    float acc = 0.0f;
    [unroll] for (int i = 0; i < 3; ++i) {
        acc += shade(gDirs[i], n);
        if (a > 0.5f) acc += dot(unitDir(gDirs[i]), n);  // a lane-invariant call, divergent
    }
    return acc * a;
}
"""

UNIFORMS = {"gDirs": [[0.0, -1.0, 0.5], [1.0, 2.0, -0.25], [-0.5, 0.25, 3.0]], "gScale": 0.25}


def _counting(ev, name: str) -> list[int]:
    """Wrap the evaluator's runtime method `name` (an instance attribute shadows it)."""
    calls = [0]
    inner = getattr(ev.rt, name)

    def wrapped(*args):
        calls[0] += 1
        return inner(*args)

    setattr(ev.rt, name, wrapped)
    return calls


def _lanes(n: int, seed: int = 3):
    rng = np.random.default_rng(seed)
    return rng.normal(size=(n, 3)), rng.uniform(0, 1, n)


def test_lane_invariant_work_runs_once_per_call():
    module = compile_source(LOOP_SRC, "<memo>", Options()).module
    ev = load_function(module, "f", dtype="float64", chunk=8)
    length = _counting(ev, "length")
    n, a = _lanes(200)  # 25 chunks
    ev({"n": n, "a": a}, UNIFORMS)
    # 3 lights x (length in shade + length in unitDir), once per call, not per chunk
    assert length[0] == 6
    ev({"n": n, "a": a}, UNIFORMS)  # a new call starts from an empty cache
    assert length[0] == 12


def test_memoized_results_match_scalar_interpreter():
    module = compile_source(LOOP_SRC, "<memo>", Options()).module
    n, a = _lanes(97)
    interp = Interpreter(module, UNIFORMS)
    sig = module.function("f").sig
    want = np.array([interp.call(sig, [[float(x) for x in n[k]], float(a[k])])[0]
                     for k in range(len(a))])
    for chunk in (1, 8, 16384):
        got = load_function(module, "f", dtype="float64", chunk=chunk)({"n": n, "a": a},
                                                                      UNIFORMS)["return"]
        np.testing.assert_allclose(got, want, rtol=1e-13, atol=1e-15)


def test_callee_memoized_for_callers_is_still_right_as_entry_point():
    """`shade` is memoized on the assumption that its `d` is lane-invariant (true at every
    call site); evaluated directly with per-lane `d`, values must not be shared across lanes
    or chunks."""
    module = compile_source(LOOP_SRC, "<memo>", Options()).module
    rng = np.random.default_rng(11)
    d = rng.normal(size=(50, 3))
    nn = rng.normal(size=(50, 3))
    for chunk in (1, 7, 16384):
        got = load_function(module, "shade", dtype="float64", chunk=chunk)(
            {"d": d, "n": nn}, UNIFORMS)["return"]
        u = d / np.linalg.norm(d, axis=1, keepdims=True) * 0.75
        np.testing.assert_allclose(got, np.maximum((u * nn).sum(axis=1), 0), rtol=1e-13)


def test_lane_invariant_discarding_call_keeps_its_mask():
    """A call with lane-invariant arguments that may discard is neither memoized nor run
    unmasked: only the lanes that reach it are discarded."""
    src = """
    cbuffer cb { float gT; };
    void kill(float t) { if (t > 0.0f) discard; }
    float4 f(float x) : SV_Target {
        if (x > 0.0f) kill(gT);
        return float4(x, 0, 0, 1);
    }
    """
    module = compile_source(src, "<memo>", Options()).module
    x = np.linspace(-1, 1, 21)
    out = load_function(module, "f", dtype="float64", chunk=4)({"x": x}, {"gT": 1.0})
    interp = Interpreter(module, {"gT": 1.0})
    want = []
    for v in x:
        try:
            interp.call(module.function("f").sig, [float(v)])
            want.append(False)
        except Discarded:
            want.append(True)
    np.testing.assert_array_equal(out["discarded"], want)


def test_reference_ps_hoists_uniform_subexpressions():
    # With an entry point the module holds what PS reaches (without one, every function is a
    # possible entry point and passes per-lane arguments to the lighting helpers).
    module = compile_file("reference/Default.hlsl", Options(
        entry="PS", profile="ps_5_0", defines={"NUM_DIR_LIGHTS": "3"})).module
    src = module_source(module)
    for text in ("(g['gAmbientLight'] * g['gDiffuseAlbedo'])",  # ambient
                 "(kf_1p0 - g['gRoughness'])",                  # shininess
                 "(-v_L['Direction'])",                         # a directional light's vector
                 "(v_mat['Shininess'] * kf_256p0)",             # the specular exponent
                 "(kf_1p0 - v_R0)"):                            # Schlick's 1 - R0
        line = next(ln for ln in src.splitlines() if text in ln)
        assert "rt.keep(hc," in line, line
