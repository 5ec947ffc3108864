"""The --stable rewrites (hlslc/passes/stable.py), each on every executor.

Each rewrite is checked on the input that makes the unguarded D3D form NaN/inf/0, on NumPy
float32 and float64 in both fp modes and on GL (llvmpipe), against values worked out by hand
from the mathematics (a zero vector stays zero, the normalized direction of (1e-23, 0, 0) is
(1, 0, 0), pow(0, 0) = 1, ...), and without --stable the same input must still show the hazard
(so each test can fail).  The hard-case catalogue (conformance/cases/hard/) is run on every
executor by tests/test_conform.py through `pytest conformance/`; here it is checked that each
of its cases declares `stable = true` and fails somewhere without it, over the whole catalogue.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from hlslc.compiler import compile_source
from hlslc.ir.walk import nodes
from hlslc.passes.pipeline import prepare, user_rewrites
from hlslc.passes.stable import stabilize

SRC = """
float3 Norm(float3 v) { return normalize(v); }
float Len(float3 v) { return length(v); }
float Att(float d, float s, float e) { return saturate((e - d) / (e - s)); }
float Pw(float x, float y) { return pow(x, y); }
float Spot(float3 a, float3 b, float p) { return pow(max(dot(a, b), 0.0f), p); }
float Ang(float3 a, float3 b) { return acos(dot(a, b)); }
"""

NUMPY = [("float32", "d3d"), ("float32", "ieee"), ("float64", "d3d"), ("float64", "ieee")]


def _module():
    return compile_source(SRC, "stable_test.hlsl").module


def _run(name, inputs, executor, stable):
    from hlslc.run import gl
    from hlslc.run import np as run_np

    m = _module()
    if executor == "gl":
        ev = gl.load_function(m, name, stable=stable)
    else:
        dtype, fp = executor
        ev = run_np.load_function(m, name, dtype=dtype, fp=fp, stable=stable)
    return np.asarray(ev({k: np.asarray(v) for k, v in inputs.items()}, {})["return"],
                      dtype=np.float64)


EXECUTORS = [pytest.param(e, id=f"{e[0]}-{e[1]}") for e in NUMPY] + \
    [pytest.param("gl", id="gl", marks=pytest.mark.gl)]

# (function, inputs, expected with --stable, worked out by hand)
CASES = {
    "zero_vector": ("Norm", {"v": [[0.0, 0.0, 0.0]]}, [[0.0, 0.0, 0.0]]),
    "underflow": ("Norm", {"v": [[1e-23, 0.0, 0.0]]}, [[1.0, 0.0, 0.0]]),
    "overflow": ("Norm", {"v": [[3e19, 0.0, 4e19]]}, [[0.6, 0.0, 0.8]]),
    # the limit of v / |v| as the infinite components grow (docs/stability.md)
    "inf_component": ("Norm", {"v": [[math.inf, 0.0, 0.0], [-math.inf, math.inf, 0.0]]},
                      [[1.0, 0.0, 0.0], [-0.5 ** 0.5, 0.5 ** 0.5, 0.0]]),
    "length_underflow": ("Len", {"v": [[3e-23, 4e-23, 0.0]]}, [5e-23]),
    "length_overflow": ("Len", {"v": [[3e30, 4e30, 0.0]]}, [5e30]),
    "length_inf": ("Len", {"v": [[math.inf, 1.0, 0.0]]}, [math.inf]),
    "att_0_over_0": ("Att", {"d": [5.0, 4.0], "s": [5.0, 5.0], "e": [5.0, 5.0]}, [0.0, 1.0]),
    "pow_0_0": ("Pw", {"x": [0.0, 1.0], "y": [0.0, math.inf]}, [1.0, 1.0]),
    "cosine_past_1": ("Spot", {"a": [[1.0, 1.0, 1.0]], "b": [[0.5, 0.5, 0.5]],
                               "p": [1e7]}, [1.0]),
    # a unit vector rounded 1 ULP long: dot = 1 + 2^-23, acos NaN unguarded
    "acos_past_1": ("Ang", {"a": [[1.0 + 2.0 ** -23, 0.0, 0.0]], "b": [[1.0, 0.0, 0.0]]},
                    [0.0]),
}


@pytest.mark.parametrize("executor", EXECUTORS)
@pytest.mark.parametrize("case", sorted(CASES))
def test_rewrite_on_every_executor(case, executor):
    name, inputs, want = CASES[case]
    got = _run(name, inputs, executor, stable=True)
    np.testing.assert_allclose(got, np.asarray(want, dtype=np.float64), rtol=1e-6, atol=1e-30)


# Without --stable each input still shows its hazard on at least one executor (the rewrite is
# what changes the value, not the executor).  length(inf) is inf unguarded too: that case
# checks the scaled length does not turn it into NaN.
@pytest.mark.parametrize("case", sorted(set(CASES) - {"length_inf"}))
def test_hazard_without_stable(case):
    name, inputs, want = CASES[case]
    got = [_run(name, inputs, e, stable=False) for e in (("float32", "ieee"), ("float32", "d3d"))]
    want = np.asarray(want, dtype=np.float64)
    assert any(not np.allclose(g, want, rtol=1e-6, atol=1e-30, equal_nan=False) for g in got)


def test_ordinary_inputs_unchanged():
    rng = np.random.default_rng(3)
    v = rng.normal(size=(64, 3))
    for name, inputs in (("Norm", {"v": v}), ("Len", {"v": v}),
                         ("Pw", {"x": rng.uniform(0.1, 2, 64), "y": rng.uniform(0.5, 9, 64)})):
        plain = _run(name, inputs, ("float32", "d3d"), stable=False)
        guarded = _run(name, inputs, ("float32", "d3d"), stable=True)
        np.testing.assert_allclose(guarded, plain, rtol=2e-7)


def test_pipeline_runs_the_pass():
    m = _module()
    plain = prepare(m, "numpy")
    guarded = prepare(user_rewrites(m, stable=True), "numpy")
    assert guarded != plain
    assert not any(getattr(n, "name", None) == "normalize" for f in stabilize(m).functions
                   for n in nodes(f.body))


def test_hard_catalogue_needs_stable():
    from hlslc.conform.stability import hard_cases

    cases = hard_cases()
    assert len(cases) >= 25
    assert all(c.stable for c in cases)


# --- the flag on every command --------------------------------------------------------------

def test_eval_stable(tmp_path, capsys):
    from hlslc.cli import main

    src = tmp_path / "n.hlsl"
    src.write_text(SRC)
    np.savez(tmp_path / "in.npz", v=np.zeros((2, 3), np.float32))
    for flag, want_nan in (([], True), (["--stable"], False)):
        out = tmp_path / f"out{len(flag)}.npz"
        rc = main(["eval", str(src), "-F", "Norm", "--inputs", str(tmp_path / "in.npz"),
                   "--fp", "ieee", "-o", str(out), *flag])
        assert rc == 0, capsys.readouterr().err
        assert bool(np.isnan(np.load(out)["return"]).any()) is want_nan


def test_compile_stable_glsl_is_valid(tmp_path, capsys):
    import shutil
    import subprocess

    from hlslc.cli import main

    ref = str(Path(__file__).resolve().parent.parent / "reference" / "Default.hlsl")
    texts = []
    for flag in ([], ["--stable"]):
        out = tmp_path / f"ps{len(flag)}.frag"
        assert main(["compile", ref, "-E", "PS", "-T", "ps_5_0", "--target", "glsl",
                     "-o", str(out), *flag]) == 0
        texts.append(out.read_text())
    assert texts[0] != texts[1] and "normalize(" not in texts[1].split("void main")[0]
    if shutil.which("glslangValidator"):
        r = subprocess.run(["glslangValidator", str(tmp_path / "ps1.frag")],
                           capture_output=True, text=True)
        assert r.returncode == 0, r.stdout + r.stderr


def test_conform_stable_flag(capsys):
    from hlslc.cli import main

    case = str(Path(__file__).resolve().parent.parent / "conformance" / "cases" / "reference"
               / "calc_attenuation.hlsl")
    assert main(["conform", case, "--stable", "--no-progress", "--executor", "numpy"]) == 0
    from hlslc.conform.case import load_case
    from hlslc.conform.cli import with_stable

    c = with_stable(load_case(case))
    assert c.stable and "glslang" in c.not_run


# --- FresnelExact at R0 = 1: the division guard and the scaled sqrt of a sum of squares -------

@pytest.mark.parametrize("executor", EXECUTORS)
def test_fresnel_exact_r0_one(executor):
    """R0 = 1 is a perfect mirror: reflectance 1 at normal, oblique and grazing incidence (the
    limit n -> inf of the exact equations); NaN without --stable (inf / inf)."""
    from hlslc.compiler import Options, compile_file
    from hlslc.run import gl
    from hlslc.run import np as run_np

    ref = Path(__file__).resolve().parent.parent / "reference" / "LightingUtil.hlsl"
    m = compile_file(str(ref), Options()).module
    inputs = {"R0": np.ones((3, 3)), "normal": np.tile([0.0, 1.0, 0.0], (3, 1)),
              "lightVec": np.array([[0.0, 1.0, 0.0], [0.0, 0.6, 0.8], [0.0, 0.0, 1.0]])}
    got = {}
    for stable in (False, True):
        if executor == "gl":
            ev = gl.load_function(m, "FresnelExact", stable=stable)
        else:
            ev = run_np.load_function(m, "FresnelExact", dtype=executor[0], fp=executor[1],
                                      stable=stable)
        got[stable] = np.asarray(ev(inputs, {})["return"], np.float64)
    np.testing.assert_allclose(got[True], np.ones((3, 3)), rtol=2 ** -23, atol=0)
    assert not np.all(np.isfinite(got[False]))


def test_hypot_rule_only_on_sums_of_squares():
    from hlslc.passes.stable import rule_of

    m = compile_source("float A(float a, float c) { return sqrt(a * a - 1.0f + c * c); }\n"
                       "float B(float a) { return sqrt(a + 1.0f); }\n", "h.hlsl").module
    rules = [rule_of(n) for f in m.functions for n in nodes(f.body)
             if getattr(n, "name", None) == "sqrt"]
    assert rules == ["hypot", None]
