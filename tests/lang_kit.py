"""Shared helpers of the tests/test_lang_*.py files: one HLSL function run on both backends.

`run_both` compiles a source, runs one function over a batch of lanes on the NumPy backend
(float32 and float64) and on the GL driver, and returns each executor's outputs, so a test
compares all three against values worked out by hand (or a float64 oracle in the test).
`glsl_valid` writes a stage's GLSL and has glslangValidator (an independent GLSL front end)
check it.
"""

from __future__ import annotations

import subprocess

import numpy as np

from hlslc.back.glsl import emit_glsl
from hlslc.compiler import Options, compile_source
from hlslc.run import gl
from hlslc.run.np import load_function


def module(src: str, entry: str | None = None, profile: str | None = None):
    opts = Options(entry=entry, profile=profile) if entry else Options()
    return compile_source(src, "lang.hlsl", opts)


def run_both(src: str, name: str, inputs: dict, dtypes=("float32", "float64"), gl_run=True):
    """{executor: outputs} for 'numpy-float32', 'numpy-float64' and 'gl'."""
    m = module(src).module
    out = {}
    for dt in dtypes:
        out[f"numpy-{dt}"] = load_function(m, name, dtype=dt)(inputs)
    if gl_run:
        out["gl"] = gl.load_function(m, name)(inputs)
    return out


def check_all(outs: dict, key: str, expected, *, exact=True, rtol=0.0, atol=0.0) -> None:
    want = np.asarray(expected)
    for executor, got in outs.items():
        g = np.asarray(got[key])
        if exact:
            with np.errstate(invalid="ignore"):
                want_g = want.astype(g.dtype)
            assert g.shape == want.shape and np.array_equal(g, want_g,
                                                            equal_nan=g.dtype.kind == "f"), \
                f"{executor}: {g.tolist()} != {want.tolist()}"
        else:
            np.testing.assert_allclose(g, want, rtol=rtol, atol=atol, err_msg=executor)


def glsl_valid(src: str, entry: str, profile: str, need_tool, tmp_path) -> str:
    """The GLSL of `entry`, checked by glslangValidator; returns the text."""
    tool = need_tool("glslangValidator")
    result = module(src, entry, profile)
    text = emit_glsl(result.module).source
    stage = {"vs": "vert", "ps": "frag", "cs": "comp"}[profile[:2]]
    f = tmp_path / f"s.{stage}"
    f.write_text(text)
    r = subprocess.run([tool, "-S", stage, str(f)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + text
    return text
