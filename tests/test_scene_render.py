"""`hlslc render` (issue 12): GL and NumPy images of every built-in scene, specialized and
generic, against each other and against the float64 oracle of reference/oracles.py.

Tolerances (docs/scenes.md): images compare in 8-bit steps, as the PNGs hold them.  GL and
NumPy shade the same G-buffer in float32, so they may differ by the GLSL ULP bounds of
normalize / pow / division, far below one step: a pixel whose exact value lies next to a
rounding boundary can still round to neighbouring steps, hence `<= 1 step`.  The same bound
holds specialized vs generic (same arithmetic, fewer zero terms) and GL vs the float64 oracle.
Small images (64x48) keep the tests quick.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from hlslc.bench import as_uploaded
from hlslc.cli import main
from hlslc.reference import oracles
from hlslc.scene import images, render
from hlslc.scene.schema import load_scene
from hlslc.scene.specialize import plan

SCENES = os.path.join(os.path.dirname(__file__), "..", "reference", "scenes")
BUILT_IN = sorted(f for f in os.listdir(SCENES) if f.endswith(".toml"))
SIZE = (64, 48)

pytestmark = pytest.mark.gl


def _steps(a, b) -> np.ndarray:
    return images.diff_steps(render.to_rgba8(a), render.to_rgba8(b))


def _scene(name):
    return load_scene(os.path.join(SCENES, name))


def _oracle_image(scene, p, gb) -> np.ndarray:
    """Default.hlsl's PS in float64 (reference/oracles.py) over GL's G-buffer."""
    state = p.scene(scene)
    w, h = SIZE
    out = np.empty((h * w, 4))
    out[:] = render.CLEAR
    draw = gb["draw"].reshape(-1)
    pos = gb["PosW"].reshape(-1, 3).astype(np.float64)
    nrm = gb["NormalW"].reshape(-1, 3).astype(np.float64)
    cb_pass = as_uploaded(state.cb_pass(w, h))
    for i, o in enumerate(state.objects):
        lanes = draw == i
        if lanes.any():
            out[lanes] = oracles.ps(pos[lanes], nrm[lanes], as_uploaded(
                state.materials[o.material].cb()), cb_pass, *p.counts)
    return out.reshape(h, w, 4)


@pytest.mark.parametrize("name", BUILT_IN)
def test_gl_numpy_and_oracle_agree(name):
    scene = _scene(name)
    p = plan(scene)
    gl = render.render_gl(scene, p, SIZE).images[0]
    gb = render.gbuffer(p.scene(scene), SIZE)
    covered = gb["draw"] >= 0
    assert covered.mean() > 0.5  # the camera sees the scene
    npy = render.render_numpy(scene, p, SIZE, gb=gb)
    assert _steps(gl, npy).max() <= 1
    assert np.abs(gl - npy).max() < 1e-4  # measured 3.4e-6 on llvmpipe
    assert _steps(gl, _oracle_image(scene, p, gb)).max() <= 1
    # Not a blank picture: objects are lit differently from the clear colour.
    assert np.abs(gl[covered] - render.CLEAR).max() > 0.2


@pytest.mark.parametrize("name", BUILT_IN)
def test_specialized_and_generic_images_agree(name):
    scene = _scene(name)
    spec, gen = plan(scene), plan(scene, generic=True)
    assert spec.counts != gen.counts
    for backend in ("gl", "numpy"):
        if backend == "gl":
            a, b = (render.render_gl(scene, q, SIZE).images[0] for q in (spec, gen))
        else:
            a, b = (render.render_numpy(scene, q, SIZE) for q in (spec, gen))
        assert _steps(a, b).max() <= 1, backend


def test_culling_changes_nothing_but_the_work():
    scene = _scene("local_lights.toml")
    p = plan(scene)
    assert p.cull
    culled = render.render_numpy(scene, p, SIZE)
    p.cull = False
    whole = render.render_numpy(scene, p, SIZE)
    assert _steps(culled, whole).max() <= 1
    # The local lights do light the floor (so culling had something to keep).
    dark = plan(scene)
    dark.slots = dark.slots[:1]
    dark.counts = (1, 0, 0)
    assert _steps(whole, render.render_numpy(scene, dark, SIZE)).max() > 20


def test_per_vertex_differs_where_highlights_are_smaller_than_triangles():
    scene = _scene("litcolumns.toml")
    p = plan(scene)
    pixel = render.render_gl(scene, p, SIZE).images[0]
    vertex = render.render_gl(scene, p, SIZE, per_vertex=True).images[0]
    steps = _steps(pixel, vertex)
    assert steps.max() > 2  # Gouraud smears the highlights
    assert np.median(steps) <= 1  # but most of the picture is the same lighting


def test_render_command_default_scene_both_backends_and_diff(tmp_path, capsys):
    gl, npy = tmp_path / "gl.png", tmp_path / "np.png"
    assert main(["render", "--size", "64x48", "-o", str(gl)]) == 0
    assert main(["render", "--backend", "numpy", "--size", "64x48", "--explain",
                 "--diff", str(gl), "-o", str(npy)]) == 0
    a, b = images.read_rgb8(str(gl)), images.read_rgb8(str(npy))
    assert a.shape == (48, 64, 3) and images.diff_steps(a, b).max() <= 1
    assert (tmp_path / "np-diff.png").exists()
    out = capsys.readouterr()
    assert "specialized: NUM_DIR_LIGHTS=3 NUM_POINT_LIGHTS=0 NUM_SPOT_LIGHTS=0" in out.out


def test_render_command_frames_write_a_sequence_and_a_gif(tmp_path, capsys):
    scene = os.path.join(SCENES, "local_lights.toml")
    assert main(["render", scene, "--size", "32x24", "--frames", "3",
                 "-o", str(tmp_path / "f.png")]) == 0
    assert sorted(os.listdir(tmp_path)) == ["f_0000.png", "f_0001.png", "f_0002.png"]
    assert main(["render", scene, "--size", "32x24", "--frames", "3",
                 "-o", str(tmp_path / "f.gif")]) == 0
    from PIL import Image

    with Image.open(tmp_path / "f.gif") as im:
        assert im.n_frames == 3
    assert "uploaded" in capsys.readouterr().err


CUSTOM = """
cbuffer cbPerObject : register(b0) { float4x4 gWorld; };
#include "Common.hlsli"
struct VertexOut { float4 PosH : SV_POSITION; float2 UV : TEXCOORD; };
VertexOut VS(VertexIn vin)
{
    VertexOut o;
    o.PosH = mul(mul(float4(vin.PosL, 1.0f), gWorld), gViewProj);
    o.UV = vin.PosL.xz;
    return o;
}
float4 PS(VertexOut pin) : SV_Target { return float4(frac(pin.UV), 0.0f, 1.0f); }
"""


def test_render_command_custom_shader(tmp_path, capsys):
    import shutil

    ref = os.path.join(os.path.dirname(__file__), "..", "reference")
    for f in ("Common.hlsli", "LightingUtil.hlsl"):
        shutil.copy(os.path.join(ref, f), tmp_path / f)
    shader = tmp_path / "uv.hlsl"
    shader.write_text(CUSTOM)
    out = tmp_path / "uv.png"
    # GL draws it (no lights read: nothing to fold, nothing missing) ...
    assert main(["render", "--shader", str(shader), "--size", "32x24", "-o", str(out)]) == 0
    img = images.read_rgb8(str(out))
    drawn = images.diff_steps(img, render.to_rgba8(np.array(render.CLEAR))[None, None]) > 0
    assert drawn.mean() > 0.5 and img[..., 2][drawn].max() == 0  # blue: the PS's 0
    # ... the NumPy renderer has no G-buffer value for TEXCOORD: an error, not a traceback.
    assert main(["render", "--backend", "numpy", "--shader", str(shader), "--size", "32x24",
                 "-o", str(tmp_path / "np.png")]) == 1
    err = capsys.readouterr().err
    assert "hlslc: error: the NumPy renderer has no G-buffer value for PS input 'pin.UV'" in err


# An octahedron written by hand (right-handed, counter-clockwise from outside, as OBJ files
# are); no normals, so the loader's smooth ones.
OCTAHEDRON = """\
v 1 0 0
v -1 0 0
v 0 1 0
v 0 -1 0
v 0 0 1
v 0 0 -1
""" + "".join(f"f {a} {b} {c}\n" for a, b, c in [
    (1, 3, 5), (3, 2, 5), (2, 4, 5), (4, 1, 5), (3, 1, 6), (2, 3, 6), (4, 2, 6), (1, 4, 6)])

OBJ_SCENE = """\
[camera]
eye = [1.8, 1.5, -2.6]
[[lights]]
type = "directional"
direction = [0.3, -1.0, 0.6]
[materials.m]
diffuse_albedo = [0.8, 0.5, 0.3, 1.0]
roughness = 0.3
[[objects]]
mesh = "obj"
file = "octa.obj"
material = "m"
"""


def test_obj_scene_renders_alike_on_gl_numpy_and_the_oracle(tmp_path):
    (tmp_path / "octa.obj").write_text(OCTAHEDRON)
    (tmp_path / "s.toml").write_text(OBJ_SCENE)
    scene = load_scene(str(tmp_path / "s.toml"))
    p = plan(scene)
    gl = render.render_gl(scene, p, SIZE).images[0]
    gb = render.gbuffer(p.scene(scene), SIZE)
    covered = gb["draw"] >= 0
    assert 0.1 < covered.mean() < 0.9  # the octahedron, and background around it
    npy = render.render_numpy(scene, p, SIZE, gb=gb)
    assert _steps(gl, npy).max() <= 1
    assert _steps(gl, _oracle_image(scene, p, gb)).max() <= 1
    # Wound outwards: with back faces culled, the faces drawn are those towards the camera.
    # A point p of the octahedron |x| + |y| + |z| = 1 lies on the face with normal sign(p).
    eye = np.array([1.8, 1.5, -2.6])
    pos = gb["PosW"][covered].astype(np.float64)
    facing = np.einsum("ij,ij->i", np.sign(pos), eye - pos) > 0
    assert facing.mean() > 0.98  # all but pixels on an edge (wrong winding: about none)


def test_render_explain_names_lights_that_reach_nothing(tmp_path, capsys):
    out = tmp_path / "ll.png"
    assert main(["render", os.path.join(SCENES, "local_lights.toml"), "--backend", "numpy",
                 "--size", "64x48", "--explain", "-o", str(out)]) == 0
    text = capsys.readouterr().out
    assert "removed: light 'far' (point): out of range of every object" in text
    assert "removed: light 'skyward' (spot): its cone covers no object" in text
    assert "specialized: NUM_DIR_LIGHTS=1 NUM_POINT_LIGHTS=4 NUM_SPOT_LIGHTS=4" in text
