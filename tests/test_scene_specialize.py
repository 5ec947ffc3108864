"""Scene specialization beyond folding (issue 12): `pow` with a constant exponent
(passes/const_pow.py), per-light culling on NumPy, per-draw light culling and per-material
programs on GL, and per-vertex lighting on NumPy.

Expected values: exact pow in float64 (NumPy's float64 power, against which the float32
results are judged with the bound passes/const_pow.py derives); images of the culled or
specialized renderers against the unculled / generic ones, and NumPy against GL, in 8-bit
steps with the tolerance of docs/scenes.md (1 step).
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from hlslc.cli import main
from hlslc.compiler import Options, compile_source
from hlslc.ir import nodes as ir
from hlslc.ir.walk import nodes
from hlslc.passes.const_pow import MAX_CHAIN, flush_bound, form_of, rewrite_pow
from hlslc.run.np import load_function
from hlslc.scene import images, render
from hlslc.scene.schema import load_scene
from hlslc.scene.specialize import defines_for, draw_slots, draw_tiles, plan

SCENES = os.path.join(os.path.dirname(__file__), "..", "reference", "scenes")
SIZE = (64, 48)
U = 2.0 ** -24
E_LOG = E_EXP = 4.0  # the ULP errors passes/const_pow.py assumes for NumPy's float32 log/exp


def _pow_module(c: float, base: str = "max(x, 0.0f)"):
    src = f"float f(float x) {{ return pow({base}, {c!r}f); }}"
    return compile_source(src, "t.hlsl", Options()).module


def _pows(module) -> int:
    return sum(1 for f in module.functions for n in nodes(f.body)
               if isinstance(n, ir.Intrinsic) and n.name == "pow")


def _ulps(got: np.ndarray, exact: np.ndarray) -> float:
    ulp = np.spacing(np.abs(exact).astype(np.float32)).astype(np.float64)
    return float((np.abs(got.astype(np.float64) - exact) / ulp).max())


def test_numpy_float32_log_and_exp_are_within_the_assumed_ulps():
    # The bound of passes/const_pow.py rests on these two measurements.
    x = np.linspace(2.0 ** -126, 4.0, 1 << 20, dtype=np.float32)
    x = np.concatenate([x, np.geomspace(2.0 ** -126, 1.0, 1 << 18).astype(np.float32)])
    assert _ulps(np.log(x), np.log(x.astype(np.float64))) <= E_LOG
    t = np.linspace(-87.3, 10.0, 1 << 20, dtype=np.float32)
    assert _ulps(np.exp(t), np.exp(t.astype(np.float64))) <= E_EXP


@pytest.mark.parametrize("c", [1.0, 0.5, 2.0, 5.0, 16.0, 32.0, 33.0, 64.0, 230.4, 1.5, 0.3])
def test_const_pow_is_within_its_derived_bound(c):
    m = _pow_module(c)
    out = rewrite_pow(m)
    assert _pows(out) == 0 and _pows(m) == 1
    c32 = float(np.float32(c))
    lo = float(flush_bound(c32))
    x = np.concatenate([np.linspace(-1.0, 1.02, 40001), np.geomspace(1e-30, 1.0, 20001),
                        [0.0, lo, np.nextafter(np.float32(lo), np.float32(0)), 1.0]])
    x = x.astype(np.float32)
    got = load_function(out, "f", dtype="float32")({"x": x}, {})["return"].astype(np.float64)
    base = np.maximum(x.astype(np.float64), 0.0)
    base[base < 2.0 ** -126] = 0.0  # D3D float32 flushes denormal inputs
    exact = np.power(base, c32)
    exact[exact < 2.0 ** -126] = 0.0  # D3D flushes what falls below the least normal
    form = form_of(c32)
    if form in ("identity", "sqrt"):
        bound = np.abs(exact) * U  # correctly rounded
    elif form == "chain":
        bound = np.abs(exact) * ((1 + U) ** (c32 - 1) - 1) * 1.0001
    else:
        t = np.abs(c32 * np.log(np.where(base > 0, base, 1.0)))
        bound = exact * (t * (2 * E_LOG + 1) * U + 2 * E_EXP * U) * 1.0001
    bound = bound + np.where(exact > 0, np.spacing(np.float32(exact)).astype(np.float64), 0)
    err = np.abs(got - exact)
    assert np.all(err <= bound + 2.0 ** -126), (c, float((err - bound).max()))
    assert np.all(got[base == 0.0] == 0.0)  # 0^c = 0, and never NaN on this domain
    # For a base in [0, 1] (Blinn-Phong's max(n.h, 0)) the absolute error of exp(c log x) is
    # at most ((2 E_log + 1) / e + 2 E_exp) u (the doc's 11.3 u), plus the result's rounding.
    if form == "explog":
        unit = base <= 1.0
        assert float(err[unit].max()) <= ((2 * E_LOG + 1) / np.e + 2 * E_EXP + 1) * U


def test_const_pow_leaves_a_base_that_may_be_negative_or_a_uniform_exponent():
    assert _pows(rewrite_pow(_pow_module(2.0, base="x"))) == 1  # x < 0: NaN must stay NaN
    src = "cbuffer C { float e; }; float f(float x) { return pow(max(x, 0.0f), e); }"
    m = compile_source(src, "t.hlsl", Options()).module
    assert rewrite_pow(m) is m
    assert _pows(rewrite_pow(_pow_module(2.0, base="saturate(x)"))) == 0
    assert form_of(float(MAX_CHAIN)) == "chain" and form_of(MAX_CHAIN + 1.0) == "explog"


def _scene(name):
    return load_scene(os.path.join(SCENES, name))


def _steps(a, b):
    return images.diff_steps(render.to_rgba8(a), render.to_rgba8(b))


@pytest.mark.gl
def test_numpy_per_light_culling_skips_only_lanes_a_light_adds_zero_to():
    scene = _scene("local_lights.toml")
    p = plan(scene)
    state = p.scene(scene)
    gb = render.gbuffer(state, SIZE)
    covered = np.flatnonzero(gb["draw"].reshape(-1) >= 0)
    pos = gb["PosW"].reshape(-1, 3)[covered]
    nrm = gb["NormalW"].reshape(-1, 3)[covered]
    mat = state.materials["tile0"]
    d = p.counts[0]
    kept = 0
    for light in state.lights[d:]:
        near = render._in_range(light, *np.ascontiguousarray(pos.T))
        counts = (0, 1, 0) if light.kind == "point" else (0, 0, 1)
        m = render.compile_entry(render.DEFAULT_SHADER, "PS", defines_for(counts))
        values = {**state.cb_pass(*SIZE), **mat.cb(), "gAmbientLight": np.zeros(4),
                  "gLights": [light.hlsl()]}
        inputs = render._ps_inputs(m, pos, nrm, covered, SIZE[0])
        lit = render.evaluate_ps(m, inputs, values, "float32", 1)[:, :3]
        outside = np.ones(len(covered), bool)
        if near is not None:
            outside[near] = False
            kept += near.size
        assert np.all(lit[outside] == 0.0), light.name
    assert 0 < kept < 0.5 * len(covered) * (len(state.lights) - d)  # culling removes work


@pytest.mark.gl
def test_gl_per_draw_and_per_tile_light_culling_change_no_pixel():
    scene = _scene("local_lights.toml")
    p = plan(scene)
    slots = draw_slots(scene, p)
    assert slots is not None and min(map(len, slots)) < len(p.slots)
    _vs, _ps, parts = render.draw_programs(scene, p, size=SIZE)
    assert len({id(pair[1]) for part in parts for pair, _r in part}) > len(scene.materials)
    tiles = draw_tiles(scene, p, SIZE, slots)
    floor = [o.name for o in scene.objects].index("grid")
    assert tiles[floor] is not None and min(len(k) for _r, k in tiles[floor]) < len(slots[floor])
    assert sum(len(x) for x in parts) > len(scene.objects)  # the floor: one draw per tile
    culled = render.render_gl(scene, p, SIZE).images[0]
    whole = render.render_gl(scene, p, SIZE, cull=False).images[0]
    generic = render.render_gl(scene, plan(scene, generic=True), SIZE).images[0]
    assert _steps(culled, whole).max() == 0
    assert _steps(culled, generic).max() <= 1
    # An animated scene: the moving light keeps its cbPass slot, every frame agrees.
    a = render.render_gl(scene, p, SIZE, frames=3)
    b = render.render_gl(scene, p, SIZE, frames=3, cull=False)
    assert all(_steps(x, y).max() == 0 for x, y in zip(a.images, b.images, strict=True))


@pytest.mark.gl
@pytest.mark.parametrize("name", ["litcolumns.toml", "local_lights.toml"])
def test_per_vertex_on_numpy_matches_gl(name):
    scene = _scene(name)
    p = plan(scene)
    gl = render.render_gl(scene, p, SIZE, per_vertex=True).images[0]
    npy = render.render_numpy(scene, p, SIZE, per_vertex=True)
    assert _steps(gl, npy).max() <= 1
    assert np.abs(gl - npy).max() < 1e-4  # measured 9.1e-6 (320x240)
    pixel = render.render_numpy(scene, p, SIZE)
    assert _steps(pixel, npy).max() > 2  # and it is the per-vertex picture


@pytest.mark.gl
def test_render_command_per_vertex_numpy(tmp_path):
    out = tmp_path / "pv.png"
    assert main(["render", "--backend", "numpy", "--per-vertex", "--size", "32x24",
                 "-o", str(out)]) == 0
    assert images.read_rgb8(str(out)).shape == (24, 32, 3)


def test_evaluator_declares_only_the_lights_it_reads():
    scene = _scene("local_lights.toml")
    p = plan(scene)
    # A one-light shader with the light a uniform (an animated light), its loop unrolled.
    m = render.compile_entry(render.DEFAULT_SHADER, "PS", defines_for((0, 1, 0)),
                             {"gLights": [None], "gAmbientLight": np.zeros(4)})
    small = render._only_read(m, render._read_uniforms(m))
    lights = {v.name: v.type for v in small.uniforms()}["gLights"]
    assert lights.length == 1
    assert p.counts == (1, 4, 4)


@pytest.mark.gl
def test_render_explain_lists_pow_rewrites_and_per_draw_culling(tmp_path, capsys):
    assert main(["render", os.path.join(SCENES, "local_lights.toml"), "--size", "32x24",
                 "--explain", "-o", str(tmp_path / "x.png")]) == 0
    text = capsys.readouterr().out
    assert "pow(x, 230.4) -> exp(c * log(x)) (x9); pow(x, 16) -> products (x2); " \
        "pow(x, 32) -> products (x2)" in text
    assert "culled per draw (GL): 21 of 22 draws" in text
    assert "one program per material (GL and NumPy; material tile0)" in text


def test_gl_tiles_are_off_when_the_camera_moves(tmp_path):
    from hlslc.scene.schema import parse_scene

    text = open(os.path.join(SCENES, "local_lights.toml"), encoding="utf-8").read()
    text += ('\n[[animations]]\ntarget = "camera.eye"\ntimes = [0.0, 1.0]\n'
             'values = [[0.0, 12.0, -9.0], [1.0, 12.0, -9.0]]\n')
    scene = parse_scene(text)
    p = plan(scene)
    slots = draw_slots(scene, p)
    assert slots is not None  # per-draw culling does not depend on the camera
    assert draw_tiles(scene, p, SIZE, slots) is None
