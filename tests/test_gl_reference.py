"""Acceptance 1 and 5: the reference library through the GLSL writer, glslang and Mesa.

Every VS/PS entry point of reference/*.hlsl, under three light configurations, becomes GLSL
that glslangValidator (an independent front end) accepts and that Mesa compiles and links as
a VS+PS program.  The reference scene renders and matches the float64 oracle shaded on an
analytic G-buffer; and `ComputeLighting` reads the light array in place (no 16-light copy).
"""

from __future__ import annotations

import re
import subprocess

import numpy as np
import pytest

from hlslc.back.glsl import emit_glsl
from hlslc.compiler import Options, compile_file
from hlslc.run.gl import compile_pair, get_context, render_draws

FILES = ["Default.hlsl", "PerVertex.hlsl", "NormalTransform.hlsl", "FresnelExact.hlsl"]
DEFINES = {
    "3dir": {},
    "1dir2pt2spot": {"NUM_DIR_LIGHTS": "1", "NUM_POINT_LIGHTS": "2", "NUM_SPOT_LIGHTS": "2"},
    "0dir4pt4spot": {"NUM_DIR_LIGHTS": "0", "NUM_POINT_LIGHTS": "4", "NUM_SPOT_LIGHTS": "4"},
}


def compile_entry(path, entry, defines):
    stage = entry.lower()
    opts = Options(defines=dict(defines), entry=entry, profile=f"{stage}_5_0")
    return compile_file(f"reference/{path}", opts).module


def glslang(source: str, stage: str, tmp_path) -> None:
    f = tmp_path / f"shader.{stage}"
    f.write_text(source)
    r = subprocess.run(["glslangValidator", "-S", stage, str(f)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr + source


@pytest.mark.gl
@pytest.mark.parametrize("defines", list(DEFINES), ids=list(DEFINES))
@pytest.mark.parametrize("path", FILES)
def test_reference_entry_points_validate_and_link(path, defines, tmp_path):
    vs_m = compile_entry(path, "VS", DEFINES[defines])
    ps_m = compile_entry(path, "PS", DEFINES[defines])
    vs, ps = compile_pair(vs_m, ps_m)
    glslang(vs.source, "vert", tmp_path)
    glslang(ps.source, "frag", tmp_path)
    prog = get_context().program(vertex_shader=vs.source, fragment_shader=ps.source)
    prog.release()
    assert vs.cbuffer_bindings == {"cbPerObject": 0, "cbMaterial": 1, "cbPass": 2}


def test_no_copy_of_the_light_array():
    ps = emit_glsl(compile_entry("Default.hlsl", "PS", {})).source
    body = ps[ps.index("ComputeLighting("):]
    assert "Light[16]" not in ps and not re.search(r"Light \w+\[16\]", ps)
    # Lights are read element by element from the registers, inside the loop over 3 lights.
    assert re.search(r"Light gLights\(int i\)", ps)
    assert "gLights(i)" in body
    assert "for (; i < 3; " in body
    # No function takes the array any more, and nothing loops over 16 entries.
    assert "ComputeLighting(Material" in ps
    assert "16" not in body


def test_names_kept_and_reflection():
    ps = emit_glsl(compile_entry("Default.hlsl", "PS", {}))
    for name in ("ComputeDirectionalLight", "BlinnPhong", "SchlickFresnel", "struct Material",
                 "toEyeW", "gEyePosW()", "vec4 PS(VertexOut pin)"):
        assert name in ps.source
    assert ps.renames == {}
    sems = {s: loc for s, loc, _, _ in ps.inputs}
    assert sems["NORMAL0"] == 0 and sems["POSITION0"] == 1 and sems["SV_Position"] is None
    assert ps.outputs == [("SV_Target0", 0, "out_Target0", "vec4")]


@pytest.mark.gl
def test_reference_scene_matches_float64_oracle():
    from hlslc.reference import oracles
    from hlslc.reference.scene import reference_scene

    sc = reference_scene(160, 120)
    vs = compile_entry("Default.hlsl", "VS", {})
    ps = compile_entry("Default.hlsl", "PS", {})
    draws = []
    for mesh in sc.meshes:
        u = {**sc.cb_pass(), **sc.cb_material(), "gWorld": mesh.world}
        draws.append(({"POSITION": mesh.positions, "NORMAL": mesh.normals}, mesh.indices, u))
    img = render_draws(vs, ps, draws, (sc.width, sc.height))
    gb = sc.analytic_gbuffer()
    mask = gb["mask"]
    want = oracles.ps(gb["PosW"][mask], gb["NormalW"][mask], sc.cb_material(), sc.cb_pass())
    got = img[mask]
    assert (img[~mask][:, 3] == 0).mean() > 0.95  # background stays clear
    err = np.abs(got[:, :3] - want[:, :3]).max(axis=1)
    # Tessellation (a 32x16 sphere) and rasterization differ from the ideal surfaces near
    # silhouettes; the bulk of the pixels must agree closely.
    assert np.median(err) < 0.01 and np.mean(err < 0.05) > 0.95, np.median(err)


def test_glsl_cli(tmp_path):
    from hlslc.cli import main

    out = tmp_path / "ps.frag"
    rc = main(["compile", "reference/Default.hlsl", "-E", "PS", "-T", "ps_5_0", "--target",
               "glsl", "-D", "NUM_DIR_LIGHTS=1", "-o", str(out)])
    assert rc == 0
    text = out.read_text()
    assert text.startswith("#version 430 core") and "for (; i < 1; " in text
    rc = main(["compile", "reference/Default.hlsl", "-E", "VS", "-T", "vs_5_0", "--target",
               "glsl", "--remap-depth", "--glsl-version", "450", "-o", str(out)])
    assert rc == 0
    text = out.read_text()
    assert text.startswith("#version 450 core")
    assert "gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;" in text
