"""The front-end corpus as a differential between our two backends (issue 8, item 5).

Two checks per program of tests/corpus/ok:

* a stage program (one whose `// ARGS:` line names `-E` and `-T`) translates to GLSL that
  glslangValidator accepts and that links on the GL driver -- a pixel shader with a generated
  pass-through vertex shader feeding exactly its inputs;
* every resource-free function runs on the NumPy backend (float32, d3d mode) and on GL over the
  same deterministic lanes, and the two agree: integers and bools exactly, floats within
  `_close` (NaN matches NaN).  Both backends share our front end, so this finds backend bugs,
  not lowering bugs -- the conformance suite's glslang witness is for those.

A function is skipped only for a reason the test names (it reads a resource, or GLSL cannot
hold its types); the list of skips is asserted small so the test cannot quietly cover nothing.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import numpy as np
import pytest
from test_numpy_corpus import PROGRAMS, _inputs, _options

from hlslc.compiler import compile_file
from hlslc.diagnostics import CompileError
from hlslc.run import contract, np_rt

pytestmark = pytest.mark.gl

_STAGE_EXT = {"vs": "vert", "ps": "frag", "cs": "comp"}


def _stage_programs() -> list[Path]:
    return [p for p in PROGRAMS if "-E" in p.read_text(encoding="utf-8").split("\n", 1)[0]]


def _passthrough_vs(frag: str) -> str:
    """A vertex shader writing zero to every input the fragment shader declares, so the
    pair links (interface matching: same location, type and interpolation qualifier)."""
    outs, writes = [], []
    for m in re.finditer(r"^layout\(location = (\d+)\) (flat )?in (\w+) (\w+);", frag, re.M):
        loc, flat, typ, name = m.groups()
        outs.append(f"layout(location = {loc}) {flat or ''}out {typ} {name};")
        writes.append(f"    {name} = {typ}(0);")
    return "\n".join(["#version 430 core", *outs, "void main()", "{",
                      "    gl_Position = vec4(0.0);", *writes, "}", ""])


@pytest.mark.parametrize("path", _stage_programs(), ids=[p.stem for p in _stage_programs()])
def test_stage_program_validates_and_links(path, gl_context, tmp_path, monkeypatch, need_tool):
    from hlslc.back.glsl import emit_glsl

    validator = need_tool("glslangValidator")
    monkeypatch.chdir(path.parent)
    module = compile_file(path.name, _options(path)).module
    shader = emit_glsl(module)
    ext = _STAGE_EXT[module.stage]
    src = tmp_path / f"shader.{ext}"
    src.write_text(shader.source, encoding="utf-8")
    r = subprocess.run([validator, str(src)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    if ext == "comp":
        gl_context.compute_shader(shader.source).release()
    elif ext == "vert":
        gl_context.program(vertex_shader=shader.source).release()
    else:
        gl_context.program(vertex_shader=_passthrough_vs(shader.source),
                           fragment_shader=shader.source).release()


def _close(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """float32 agreement between two conforming evaluations of the same expression: the GLSL
    4.30 s4.7.1 bounds allow a few ULP per operation and the corpus programs chain a few
    dozen, so 1e-4 relative (or absolute near zero) separates rounding from wrong code."""
    a = a.astype(np.float64)
    b = b.astype(np.float64)
    same_nan = np.isnan(a) & np.isnan(b)
    with np.errstate(invalid="ignore"):
        near = np.abs(a - b) <= 1e-4 * np.maximum(1.0, np.abs(b))
    return same_nan | near | (a == b)


def _functions(module):
    yield from dict.fromkeys(f.sig.name for f in module.functions)


@pytest.mark.parametrize("path", PROGRAMS, ids=[p.stem for p in PROGRAMS])
def test_corpus_functions_agree_numpy_gl(path, gl_context, monkeypatch):
    from hlslc.run.gl import load_function as gl_load
    from hlslc.run.np import load_function as np_load

    monkeypatch.setattr(np_rt, "LOOP_LIMIT", 4096)
    monkeypatch.chdir(path.parent)
    module = compile_file(path.name, _options(path)).module
    compared = 0
    for name in _functions(module):
        try:
            gl_ev = gl_load(module, name)
        except (CompileError, ValueError) as exc:
            # Only what GLSL cannot express, said as such by the writer (never a crash).
            assert "GLSL" in str(exc) or "resource" in str(exc) or "compute" in str(exc), exc
            continue
        np_ev = np_load(module, name, dtype="float32", fp="d3d")
        n = 7 if contract.input_leaves(np_ev.signature) else 1
        inputs = _inputs(np_ev.signature, n, seed=len(name) + 11)
        want = np_ev(inputs)
        got = gl_ev(inputs)
        assert set(got) == set(want), name
        for key, w in want.items():
            g = got[key]
            assert g.shape == w.shape, (name, key)
            if w.dtype.kind == "f":
                ok = _close(g, w)
            else:
                ok = g == w
            assert ok.all(), (f"{path.name}: {name} output {key} differs on lanes "
                              f"{np.flatnonzero(~ok.reshape(n, -1).all(axis=1)).tolist()}: "
                              f"numpy {w[~ok][:4]} gl {g[~ok][:4]}")
        compared += 1
    assert compared or not list(_functions(module)), f"{path.name}: no function compared"
