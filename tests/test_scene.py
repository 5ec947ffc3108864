"""Scene files (issue 12): the schema, its error messages, the built-in meshes and the plan.

No GL here.  Mesh facts come from the construction GeometryGenerator describes (vertex and
triangle counts, outward winding, unit normals, the surface each vertex lies on), not from our
own output; error tests pin the exact `FILE:LINE:COL: error:` text the user sees.
"""

from __future__ import annotations

import math
import os

import numpy as np
import pytest

from hlslc.cli import main
from hlslc.diagnostics import CompileError
from hlslc.scene import meshes
from hlslc.scene.schema import compose, load_scene, parse_scene
from hlslc.scene.specialize import GENERIC_COUNTS, plan

SCENES = os.path.join(os.path.dirname(__file__), "..", "reference", "scenes")
BUILT_IN = sorted(f for f in os.listdir(SCENES) if f.endswith(".toml"))

MINIMAL = """\
[camera]
eye = [0.0, 2.0, -5.0]

[[lights]]
type = "directional"
direction = [0.0, -1.0, 0.0]

[materials.m]
roughness = 0.5

[[objects]]
mesh = "sphere"
material = "m"
"""


def error_of(text: str) -> str:
    with pytest.raises(CompileError) as info:
        parse_scene(text, "s.toml")
    (d,) = info.value.diagnostics
    return d.render()


# --- meshes -------------------------------------------------------------------------------


def _outward(mesh) -> np.ndarray:
    p = mesh.positions.astype(np.float64)
    t = mesh.triangles
    c = np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]])
    return np.einsum("ij,ij->i", c, mesh.normals[t].mean(axis=1))


@pytest.mark.parametrize("kind", sorted(meshes.BUILDERS))
def test_meshes_wind_outwards_with_unit_normals(kind):
    m = meshes.build(kind, {})
    assert (_outward(m) > 0).all()
    assert np.allclose(np.linalg.norm(m.normals, axis=1), 1.0, atol=1e-6)
    assert m.indices.dtype == np.uint32 and m.indices.max() < len(m.positions)


def test_mesh_counts_follow_the_construction():
    # grid: m*n vertices, 2(m-1)(n-1) triangles
    g = meshes.grid(4.0, 6.0, 5, 7)
    assert g.positions.shape == (35, 3) and len(g.triangles) == 2 * 4 * 6
    assert np.allclose(g.positions[:, 1], 0.0) and np.ptp(g.positions[:, 0]) == 4.0
    # sphere: 2 poles + (stacks - 1) rings of slices + 1; 2 * slices * (stacks - 1) triangles
    s = meshes.sphere(2.0, 12, 8)
    assert len(s.positions) == 2 + 7 * 13 and len(s.triangles) == 2 * 12 * 7
    assert np.allclose(np.linalg.norm(s.positions, axis=1), 2.0, atol=1e-6)
    # geosphere: the icosahedron (12, 20); each subdivision quadruples the faces
    for k in range(3):
        gs = meshes.geosphere(1.5, k)
        assert len(gs.triangles) == 20 * 4**k
        assert len(gs.positions) == 10 * 4**k + 2  # Euler: V = F/2 + 2 on a closed sphere
        assert np.allclose(np.linalg.norm(gs.positions, axis=1), 1.5, atol=1e-6)
    # box: 24 vertices, 12 triangles, each face at half the extent
    b = meshes.box(2.0, 4.0, 6.0, 0)
    assert len(b.positions) == 24 and len(b.triangles) == 12
    assert np.allclose(np.abs(b.positions).max(axis=0), [1.0, 2.0, 3.0])
    assert len(meshes.box(2.0, 4.0, 6.0, 2).triangles) == 12 * 16
    # cylinder: (stacks + 1)(slices + 1) side vertices + 2 caps of slices + 2
    c = meshes.cylinder(1.0, 0.5, 3.0, 10, 4)
    assert len(c.positions) == 5 * 11 + 2 * 12
    assert len(c.triangles) == 2 * 10 * 4 + 2 * 10


def test_cylinder_side_normals_are_perpendicular_to_the_slant():
    c = meshes.cylinder(1.0, 0.5, 2.0, 16, 3)
    side = c.normals[: 4 * 17].astype(np.float64)
    # The slant rises 2 over an inward run of 0.5: the normal tilts up by atan(0.5 / 2).
    assert np.allclose(side[:, 1], math.sin(math.atan2(0.5, 2.0)), atol=1e-6)


# --- scene files --------------------------------------------------------------------------


@pytest.mark.parametrize("name", BUILT_IN)
def test_built_in_scenes_load(name):
    s = load_scene(os.path.join(SCENES, name))
    assert s.objects and s.lights
    kinds = [x.kind for x in s.lights]
    assert kinds == sorted(kinds, key=("directional", "point", "spot").index)


def test_litcolumns_is_the_books_scene():
    s = load_scene(os.path.join(SCENES, "litcolumns.toml"))
    assert s.counts == (3, 0, 0)
    names = [o.mesh.name for o in s.objects]
    assert names.count("cylinder") == 10 and names.count("sphere") == 10
    assert names.count("box") == 1 and names.count("grid") == 1
    zs = sorted(o.world[3, 2] for o in s.objects if o.mesh.name == "cylinder")
    assert zs == [-10.0, -10.0, -5.0, -5.0, 0.0, 0.0, 5.0, 5.0, 10.0, 10.0]


def test_lights_are_reordered_for_glights_and_directions_normalized():
    text = MINIMAL.replace('type = "directional"\ndirection = [0.0, -1.0, 0.0]',
                           'type = "spot"\ndirection = [0.0, -2.0, 0.0]') + \
        '[[lights]]\ntype = "directional"\ndirection = [3.0, 0.0, 4.0]\n'
    s = parse_scene(text)
    assert [x.kind for x in s.lights] == ["directional", "spot"]
    assert np.allclose(s.lights[0].values["Direction"], [0.6, 0.0, 0.8])
    assert np.allclose(s.lights[1].values["Direction"], [0.0, -1.0, 0.0])


def test_compose_is_scale_rotate_translate_row_vectors():
    m = compose({"scale": np.array([2.0, 2.0, 2.0]), "rotate": np.array([0.0, 90.0, 0.0]),
                 "translate": np.array([1.0, 2.0, 3.0])})
    # XMMatrixRotationY(90 deg) takes +x to -z (left-handed): (1,0,0) -> 2 * (0,0,-1) + t.
    assert np.allclose(np.array([1.0, 0.0, 0.0, 1.0]) @ m, [1.0, 2.0, 1.0, 1.0])


def test_animation_interpolates_and_loops():
    text = MINIMAL + ('[[animations]]\ntarget = "objects.sphere0.translate"\n'
                      'times = [0.0, 2.0]\nvalues = [[0.0, 0.0, 0.0], [4.0, 0.0, 0.0]]\n')
    s = parse_scene(text)
    assert np.allclose(s.at(0.5).objects[0].world[3, :3], [1.0, 0.0, 0.0])
    assert np.allclose(s.at(2.5).objects[0].world[3, :3], [1.0, 0.0, 0.0])  # loops
    assert np.allclose(s.objects[0].world[3, :3], 0.0)  # the scene itself is unchanged


@pytest.mark.parametrize("edit, expected", [
    (("roughness = 0.5", "roughness = 1.5"),
     "s.toml:9:1: error: 'roughness' = 1.5 is outside [0.0, 1.0]"),
    (('mesh = "sphere"', 'mesh = "teapot"'),
     "s.toml:12:1: error: 'mesh' must be one of grid, box, sphere, geosphere, cylinder or "
     "obj (got 'teapot')"),
    (('material = "m"', 'material = "n"'),
     "s.toml:13:1: error: unknown material 'n' (defined: m)"),
    (('type = "directional"', 'type = "area"'),
     "s.toml:5:1: error: light 'type' must be one of directional, point, spot (got 'area')"),
    (("eye = [0.0, 2.0, -5.0]", "eye = [0.0, 2.0]"),
     "s.toml:2:1: error: 'eye' must be a list of 3 numbers, not a list"),
    (("[camera]", "[camera]\nfov = 60"),
     "s.toml:2:1: error: unknown key 'fov' here (expected one of: eye, target, up, fov_y, "
     "near, far)"),
    (("direction = [0.0, -1.0, 0.0]", "direction = [0.0, 0.0, 0.0]"),
     "s.toml:6:1: error: a directional light needs a nonzero 'direction'"),
])
def test_semantic_errors_point_at_the_key(edit, expected):
    old, new = edit
    assert old in MINIMAL
    assert error_of(MINIMAL.replace(old, new)).splitlines()[0] == expected


def test_inline_table_errors_point_inside_the_table():
    text = MINIMAL.replace('mesh = "sphere"', 'mesh = "sphere"\nparams = { radius = 1, '
                           'slices = 2 }')
    rendered = error_of(text)
    assert rendered.splitlines()[0] == "s.toml:13:24: error: 'slices' = 2 is outside [3, 512]"
    assert rendered.splitlines()[2] == " " * 23 + "^~~~~~"


def test_toml_syntax_errors_carry_line_and_column():
    first = error_of(MINIMAL.replace("roughness = 0.5", "roughness = = 0.5")).splitlines()[0]
    assert first.startswith("s.toml:9:13: error: invalid TOML: Invalid value")


def test_too_many_directional_lights():
    more = '[[lights]]\ntype = "directional"\ndirection = [0.0, -1.0, 0.0]\n' * 3
    first = error_of(MINIMAL + more).splitlines()[0]
    assert first == ("s.toml:20:1: error: at most 3 directional lights (Default.hlsl's "
                     "shadowFactor is a float3)")


def test_render_command_reports_bad_scene_with_exit_1(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text(MINIMAL.replace("roughness = 0.5", "roughness = -1"))
    out = tmp_path / "o.png"
    assert main(["render", str(bad), "-o", str(out)]) == 1
    err = capsys.readouterr().err
    assert err.startswith(f"{bad}:9:1: error: 'roughness' = -1 is outside [0.0, 1.0]")
    assert "Traceback" not in err and not out.exists()


def test_render_command_usage_errors_exit_2(tmp_path, capsys):
    out = tmp_path / "o.png"
    out.write_bytes(b"keep me")
    assert main(["render", "--size", "64by64", "-o", str(out)]) == 2
    assert main(["render", "-o", str(out)]) == 2  # exists, no --force
    assert out.read_bytes() == b"keep me"
    err = capsys.readouterr().err
    assert "hlslc: error: --size 64by64: expected WxH" in err
    assert "file exists (use --force to overwrite)" in err


# --- the plan -----------------------------------------------------------------------------


def test_plan_counts_drop_dead_lights_and_generic_pads_to_16():
    s = load_scene(os.path.join(SCENES, "local_lights.toml"))
    assert s.counts == (1, 6, 5)
    spec, gen = plan(s), plan(s, generic=True)
    assert spec.counts == (1, 4, 4) and not spec.generic and spec.cull
    assert "light 'off' (point): zero strength" in spec.explain()
    assert "light 'far' (point): out of range of every object" in spec.explain()
    assert "light 'skyward' (spot): its cone covers no object" in spec.explain()
    assert gen.counts == GENERIC_COUNTS and sum(GENERIC_COUNTS) == 16
    lights = gen.lights(s)
    assert len(lights) == 16 and [x.kind for x in lights[:3]] == ["directional"] * 3
    assert not lights[1].values["Strength"].any()  # padding contributes nothing


REACH = """
[[lights]]
name = "narrow"  # sideways past the sphere: 80 degrees off axis at best, power 64
type = "spot"
position = [0.0, 3.0, 0.0]
direction = [1.0, 0.0, 0.0]
falloff_end = 50.0
spot_power = 64.0

[[lights]]
name = "wide"  # the same spot with power 8: cos(80.4 deg)^8 is tiny but not flushed
type = "spot"
position = [0.0, 3.0, 0.0]
direction = [1.0, 0.0, 0.0]
falloff_end = 50.0
spot_power = 8.0

[[lights]]
name = "far"  # 10 from the centre of a 0.5 sphere: 9.5 from its surface
type = "point"
position = [10.0, 0.0, 0.0]
falloff_end = 9.0

[[lights]]
name = "near"
type = "point"
position = [10.0, 0.0, 0.0]
falloff_end = 9.6
"""


def _surface(radius=0.5, n=200000, seed=3):
    d = np.random.default_rng(seed).normal(size=(n, 3))
    return radius * d / np.linalg.norm(d, axis=1, keepdims=True)


def test_plan_removes_lights_that_reach_no_object():
    s = parse_scene(MINIMAL + REACH)
    spec = plan(s)
    kept = [s.lights[i].name for _k, i in spec.slots]
    assert kept == ["directional0", "near", "wide"]
    text = spec.explain()
    assert "light 'far' (point): out of range of every object (nearest bounding sphere 9.5 " \
        "away, FalloffEnd 9)" in text
    assert "light 'narrow' (spot): its cone covers no object (SpotPower 64" in text
    # The geometry, in float64 over points of the sphere itself (not our bounds): the
    # removed spot's factor max(dot(-L, D), 0)^s is below float32's least normal everywhere
    # (D3D flushes it to 0), the kept one's is not; the removed point light is out of range
    # everywhere, the kept one reaches part of the sphere.
    p = _surface()
    to = p - [0.0, 3.0, 0.0]
    cos = np.maximum((to / np.linalg.norm(to, axis=1, keepdims=True)) @ [1.0, 0.0, 0.0], 0)
    tiny = np.finfo(np.float32).tiny
    assert (cos ** 64).max() < tiny < (cos ** 8).max()
    dist = np.linalg.norm(p - [10.0, 0.0, 0.0], axis=1)
    assert dist.min() > 9.0 and (dist < 9.6).any()


def test_moving_objects_keep_every_light():
    s = parse_scene(MINIMAL.replace('mesh = "sphere"', 'name = "ball"\nmesh = "sphere"') +
                    REACH + '[[animations]]\ntarget = "objects.ball.translate"\n'
                    'times = [0.0, 1.0]\nvalues = [[0.0, 0.0, 0.0], [40.0, 0.0, 0.0]]\n')
    assert [s.lights[i].name for _k, i in plan(s).slots] == \
        ["directional0", "far", "near", "narrow", "wide"]


# --- OBJ meshes ---------------------------------------------------------------------------

# A unit cube written by hand for these tests: right-handed, counter-clockwise quads seen from
# outside (the OBJ convention), no normals, two groups.
CUBE_OBJ = """\
# cube, 8 positions, 6 quads
v -0.5 -0.5 -0.5
v 0.5 -0.5 -0.5
v 0.5 0.5 -0.5
v -0.5 0.5 -0.5
v -0.5 -0.5 0.5
v 0.5 -0.5 0.5
v 0.5 0.5 0.5
v -0.5 0.5 0.5
g sides
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 4 8 7 3
g ends
f 1 5 8 4
f 2 3 7 6
"""


def _obj_scene(tmp_path, obj_text: str | None = CUBE_OBJ, file: str = "cube.obj") -> str:
    if obj_text is not None:
        (tmp_path / "cube.obj").write_text(obj_text)
    text = MINIMAL.replace('mesh = "sphere"', f'mesh = "obj"\nfile = "{file}"')
    path = tmp_path / "s.toml"
    path.write_text(text)
    return str(path)


def test_obj_mesh_loads_triangulated_left_handed_and_wound_outwards(tmp_path):
    s = load_scene(_obj_scene(tmp_path))
    (obj,) = s.objects
    m = obj.mesh
    assert obj.name == "obj0" and len(m.triangles) == 12  # 6 quads, two triangles each
    # Positions as written, z negated (right- to left-handed): the same 8 corners here.
    corners = {tuple(x) for x in np.array(m.positions, np.float64)}
    assert corners == {(x, y, z) for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)}
    assert np.all(_outward(m) > 0)  # clockwise from outside in D3D's frame, as the built-ins
    assert np.allclose(np.linalg.norm(m.normals, axis=1), 1.0, atol=1e-6)
    # No normals in the file: the area-weighted sum of the three faces at a corner points
    # into that corner's octant (every component has the corner's sign).
    assert np.array_equal(np.sign(m.normals), np.sign(m.positions))


def test_obj_normals_from_the_file_are_kept_and_mirrored(tmp_path):
    tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n"
    s = load_scene(_obj_scene(tmp_path, tri))
    m = s.objects[0].mesh
    assert np.allclose(m.normals, [[0.0, 0.0, -1.0]] * 3)  # +z in OBJ is -z here
    assert np.all(_outward(m) > 0)


@pytest.mark.parametrize("obj_text,file,message", [
    (None, "missing.obj", "cannot read"),
    ("v 0 0 0\nv 1 0 0\n", "cube.obj", "no faces"),
])
def test_obj_errors_point_at_the_file_key(tmp_path, obj_text, file, message):
    path = _obj_scene(tmp_path, obj_text, file)
    with pytest.raises(CompileError) as info:
        load_scene(path)
    (d,) = info.value.diagnostics
    text = d.render()
    first, source = text.splitlines()[:2]
    assert first.startswith(f"{path}:13:1: error: ") and message in first
    assert source == f'file = "{file}"' and "Traceback" not in text
