"""`hlslc compile --target glsl` states its reflection (locations, bindings, renames) in
comments after `#version`, and the result is still GLSL that glslangValidator accepts."""

from __future__ import annotations

import shutil
import subprocess
import sys

import pytest

HLSL = """
float4 main(float4 input : TEXCOORD0, float2 sample : TEXCOORD1) : SV_Target
{
    return input * sample.x;
}
"""


def _compile(tmp_path, *args: str) -> str:
    src = tmp_path / "shader.hlsl"
    src.write_text(HLSL)
    out = subprocess.run([sys.executable, "-m", "hlslc", "compile", str(src), *args,
                          "--target", "glsl"], capture_output=True, text=True, check=True)
    return out.stdout


def test_reflection_lists_locations_and_renames(tmp_path):
    glsl = _compile(tmp_path, "-E", "main", "-T", "ps_5_0")
    lines = glsl.splitlines()
    assert lines[0] == "#version 430 core"
    assert lines[1] == "// hlslc reflection:"
    # Semantics in sorted order get locations 0, 1 (docs/glsl.md, "Stage interface").
    assert any(line.split()[1:5] == ["in", "location", "0", "TEXCOORD0"] for line in lines)
    assert any(line.split()[1:5] == ["in", "location", "1", "TEXCOORD1"] for line in lines)
    for old in ("main", "input", "sample"):  # GLSL reserved words / the entry's own name
        assert f"//   renamed {old} -> {old}_ " in glsl
    assert "layout(location = 1) in vec2 v_TEXCOORD1;" in glsl


def test_reflected_glsl_is_valid(tmp_path):
    tool = shutil.which("glslangValidator")
    if tool is None:
        pytest.fail("glslangValidator (Debian glslang-tools) is required by the test suite")
    path = tmp_path / "shader.frag"
    path.write_text(_compile(tmp_path, "-E", "main", "-T", "ps_5_0"))
    res = subprocess.run([tool, str(path)], capture_output=True, text=True)
    assert res.returncode == 0, res.stdout + res.stderr
