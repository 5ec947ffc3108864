"""Independent checks of the reference library: the float64 oracles against math facts,
and the HLSL sources against glslangValidator (an independent HLSL front end).

Nothing here is compared with hlslc's own output.  Expected values come from closed forms
(Schlick's endpoints, the Fresnel equations written with Snell's law, textbook values for
glass), from geometric identities (normals stay perpendicular to tangents), or from the
equations of the seed notes evaluated at points where they simplify.
"""

from __future__ import annotations

import math
import shutil
import subprocess

import numpy as np
import pytest

from hlslc.reference import REFERENCE_DIR, SHADERS
from hlslc.reference import oracles as o
from hlslc.reference import scene as sc

RNG_SEED = 20261213


@pytest.fixture
def rng():
    return np.random.default_rng(RNG_SEED)


def unit_vectors(rng, n):
    v = rng.normal(size=(n, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def at_angle(theta):
    """Unit vectors in the xz plane at angle theta from the +z normal."""
    theta = np.asarray(theta, dtype=np.float64)
    return np.stack([np.sin(theta), np.zeros_like(theta), np.cos(theta)], axis=-1)


Z = np.array([0.0, 0.0, 1.0])


def light(**members):
    out = dict(sc.DEFAULT_LIGHT)
    out.update({k: np.asarray(v, dtype=np.float64) for k, v in members.items()})
    return out


def material(albedo=(0.6, 0.4, 0.2, 1.0), r0=(0.04, 0.04, 0.04), shininess=0.5):
    return {
        "DiffuseAlbedo": np.asarray(albedo, dtype=np.float64),
        "FresnelR0": np.asarray(r0, dtype=np.float64),
        "Shininess": np.float64(shininess),
    }


# --- Fresnel ------------------------------------------------------------------------------


def test_schlick_at_normal_incidence_is_r0(rng):
    r0 = rng.uniform(0.0, 1.0, size=(64, 3))
    n = unit_vectors(rng, 64)
    np.testing.assert_allclose(o.schlick_fresnel(r0, n, n), r0, rtol=0, atol=1e-15)


def test_schlick_at_grazing_incidence_is_one(rng):
    r0 = rng.uniform(0.0, 1.0, size=(64, 3))
    grazing = at_angle(np.full(64, 0.5 * math.pi))
    np.testing.assert_allclose(o.schlick_fresnel(r0, Z, grazing), 1.0, rtol=0, atol=1e-15)
    # Past grazing (light behind the surface) saturate clamps the cosine: still 1.
    behind = at_angle(np.full(64, 0.75 * math.pi))
    np.testing.assert_allclose(o.schlick_fresnel(r0, Z, behind), 1.0, rtol=0, atol=1e-15)


def test_schlick_closed_form_and_monotone():
    theta = np.linspace(0.0, 0.5 * math.pi, 91)
    r0 = np.array([0.02, 0.5, 0.95])
    f = o.schlick_fresnel(r0, Z, at_angle(theta))
    expected = r0 + (1.0 - r0) * (1.0 - np.cos(theta))[:, None] ** 5
    np.testing.assert_allclose(f, expected, rtol=1e-13, atol=1e-15)
    assert np.all(np.diff(f, axis=0) >= 0.0)


def fresnel_snell(n_rel, theta_i):
    """Unpolarized reflectance from Snell's law and the s/p amplitude coefficients, a
    formulation independent of the g-form used by FresnelExact."""
    cos_i = np.cos(theta_i)
    sin_t = np.sin(theta_i) / n_rel
    cos_t = np.sqrt(1.0 - sin_t**2)
    rs = (cos_i - n_rel * cos_t) / (cos_i + n_rel * cos_t)
    rp = (cos_t - n_rel * cos_i) / (cos_t + n_rel * cos_i)
    return 0.5 * (rs**2 + rp**2), rs**2, rp**2


def test_exact_fresnel_index_from_r0():
    # R0 = ((n - 1) / (n + 1))^2: glass (n = 1.5) has R0 = 0.04 exactly.
    assert o.fresnel_index_from_r0(0.04) == pytest.approx(1.5, rel=1e-15)
    n = np.array([1.1, 1.33, 1.5, 2.4])
    r0 = ((n - 1.0) / (n + 1.0)) ** 2
    np.testing.assert_allclose(o.fresnel_index_from_r0(r0), n, rtol=1e-14)


def test_exact_fresnel_endpoints(rng):
    r0 = rng.uniform(0.005, 0.9, size=(64, 3))
    np.testing.assert_allclose(o.fresnel_exact(r0, Z, Z), r0, rtol=1e-13)
    grazing = at_angle(np.full(64, 0.5 * math.pi))
    np.testing.assert_allclose(o.fresnel_exact(r0, Z, grazing), 1.0, rtol=1e-13)


def test_exact_fresnel_matches_snell_formulation(rng):
    r0 = rng.uniform(0.01, 0.5, size=200)
    theta = rng.uniform(0.0, 0.5 * math.pi, size=200)
    got = o.fresnel_exact(np.stack([r0] * 3, axis=1), Z, at_angle(theta))
    want, _, _ = fresnel_snell(o.fresnel_index_from_r0(r0), theta)
    np.testing.assert_allclose(got, np.stack([want] * 3, axis=1), rtol=1e-12, atol=1e-15)


def test_exact_fresnel_textbook_glass():
    # Glass n = 1.5 at 45 degrees: Rs = 0.0920, Rp = 0.0085, unpolarized 0.0503 (the values
    # optics textbooks tabulate); at Brewster's angle atan(1.5) = 56.31 degrees Rp vanishes.
    got = o.fresnel_exact([0.04] * 3, Z, at_angle(np.array([math.radians(45.0)])))[0, 0]
    assert got == pytest.approx(0.0503, abs=2e-4)
    _, rs, rp = fresnel_snell(1.5, math.radians(45.0))
    assert rs == pytest.approx(0.0920, abs=2e-4) and rp == pytest.approx(0.0085, abs=2e-4)
    brewster = math.atan(1.5)
    _, rs_b, rp_b = fresnel_snell(1.5, brewster)
    assert rp_b == pytest.approx(0.0, abs=1e-30)
    got_b = o.fresnel_exact([0.04] * 3, Z, at_angle(np.array([brewster])))[0, 0]
    assert got_b == pytest.approx(0.5 * rs_b, rel=1e-12)


def test_schlick_vs_exact_bound():
    # Bounds for common dielectrics (R0 in [0.02, 0.1], n from 1.33 to 1.92), measured on a
    # 2001-angle float64 sweep and padded: Schlick is within 0.025 of the exact reflectance
    # up to 60 degrees (max 0.0243) and within 0.065 everywhere (max 0.0601 near 84 degrees,
    # R0 = 0.02).  Up to 60 degrees Schlick underestimates; near grazing it overshoots a
    # little; the two agree exactly at 0 and 90 degrees.
    theta = np.linspace(0.0, 0.5 * math.pi, 2001)
    vecs = at_angle(theta)
    for r0 in (0.02, 0.04, 0.05, 0.08, 0.1):
        exact = o.fresnel_exact([r0] * 3, Z, vecs)[:, 0]
        schlick = o.schlick_fresnel([r0] * 3, Z, vecs)[:, 0]
        diff = exact - schlick
        assert abs(diff[0]) < 1e-15 and abs(diff[-1]) < 1e-12
        assert np.max(np.abs(diff[theta <= math.pi / 3])) <= 0.025
        assert np.max(np.abs(diff)) <= 0.065
        assert np.all(diff[theta <= math.pi / 3] >= -1e-14)


# --- attenuation, Lambert, point and spot lights ------------------------------------------


def test_attenuation_endpoints(rng):
    start = rng.uniform(0.0, 5.0, size=100)
    end = start + rng.uniform(0.1, 10.0, size=100)
    np.testing.assert_allclose(o.calc_attenuation(start, start, end), 1.0, atol=1e-15)
    np.testing.assert_allclose(o.calc_attenuation(end, start, end), 0.0, atol=1e-15)
    np.testing.assert_allclose(o.calc_attenuation(0.5 * (start + end), start, end), 0.5, atol=1e-14)
    # saturate: nearer than FalloffStart is full strength, beyond FalloffEnd is nothing.
    assert np.all(o.calc_attenuation(start - 1.0, start, end) == 1.0)
    assert np.all(o.calc_attenuation(end + 1.0, start, end) == 0.0)


def test_attenuation_degenerate_range_semantics():
    # FalloffStart == FalloffEnd divides by zero: +inf -> 1, NaN (d == end) -> 0, -inf -> 0.
    got = o.calc_attenuation(np.array([1.0, 2.0, 3.0]), 2.0, 2.0)
    np.testing.assert_array_equal(got, [1.0, 0.0, 0.0])


def test_lambert_term_zero_for_back_facing_lights(rng):
    normals = unit_vectors(rng, 200)
    # Direction is where the rays travel; rays travelling along +n come from behind.
    directions = unit_vectors(rng, 200)
    directions = np.where(
        np.sum(directions * normals, axis=1, keepdims=True) > 0, directions, -directions
    )
    to_eye = unit_vectors(rng, 200)
    L = light(Direction=directions, Strength=[1.0, 0.8, 0.6])
    got = o.compute_directional_light(L, material(), normals, to_eye)
    assert np.all(got == 0.0)


def test_lambert_cosine_law():
    # Keep the view far from the mirror direction so the m = 256 lobe is ~1e-30: what is
    # left is the diffuse term, m_d * B * cos(theta).
    theta = np.linspace(0.0, math.radians(60.0), 25)
    light_vec = at_angle(theta)
    to_eye = at_angle(np.full_like(theta, math.radians(80.0)))
    L = light(Direction=-light_vec, Strength=[1.0, 0.5, 0.25])
    mat = material(shininess=1.0)
    got = o.compute_directional_light(L, mat, Z, to_eye)
    want = mat["DiffuseAlbedo"][:3] * L["Strength"] * np.cos(theta)[:, None]
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-15)


def test_point_light_beyond_range_is_zero(rng):
    pos = rng.uniform(-1.0, 1.0, size=(100, 3))
    normals = unit_vectors(rng, 100)
    to_eye = unit_vectors(rng, 100)
    L = light(Position=[0.0, 20.0, 0.0], FalloffStart=1.0, FalloffEnd=10.0)
    assert np.all(o.compute_point_light(L, material(), pos, normals, to_eye) == 0.0)
    assert np.all(o.compute_spot_light(L, material(), pos, normals, to_eye) == 0.0)
    # Exactly at FalloffEnd the range test passes but the attenuation is 0.
    at_end = light(Position=[0.0, 0.0, 10.0], FalloffStart=1.0, FalloffEnd=10.0)
    assert np.all(o.compute_point_light(at_end, material(), np.zeros(3), Z, Z) == 0.0)


def test_point_light_falloff_and_inverse_position():
    # Light straight above along the normal, viewed from the light: everything in closed
    # form.  Lambert = 1, h = n, F = R0, S = R0 (m + 8) / 8, attenuation linear.
    d = np.linspace(0.5, 9.5, 19)
    pos = np.stack([np.zeros_like(d), np.zeros_like(d), -d], axis=1)
    L = light(Position=[0.0, 0.0, 0.0], Strength=[1.0, 1.0, 1.0], FalloffStart=2.0, FalloffEnd=8.0)
    mat = material(shininess=0.25)
    got = o.compute_point_light(L, mat, pos, Z, Z)
    att = np.clip((8.0 - d) / 6.0, 0.0, 1.0)
    s = 0.04 * (64.0 + 8.0) / 8.0
    want = (mat["DiffuseAlbedo"][:3] + s / (s + 1.0)) * att[:, None]
    np.testing.assert_allclose(got, want, rtol=1e-13, atol=1e-15)


def test_spot_factor_is_one_on_axis(rng):
    pos = rng.uniform(-1.0, 1.0, size=(50, 3))
    normals = unit_vectors(rng, 50)
    to_eye = unit_vectors(rng, 50)
    position = np.array([0.3, 4.0, -0.2])
    axis = (pos - position) / np.linalg.norm(pos - position, axis=1, keepdims=True)
    spot = light(Position=position, Direction=axis, SpotPower=64.0, FalloffEnd=20.0)
    np.testing.assert_allclose(o.spot_factor(spot, pos), 1.0, rtol=1e-13)
    got = o.compute_spot_light(spot, material(), pos, normals, to_eye)
    want = o.compute_point_light(spot, material(), pos, normals, to_eye)
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-15)


def test_spot_factor_off_axis_is_cos_power():
    phi = np.linspace(0.0, math.radians(89.0), 30)
    pos = at_angle(phi) * 3.0  # seen from the origin at angle phi off the +z axis
    spot = light(Position=[0.0, 0.0, 0.0], Direction=[0.0, 0.0, 1.0], SpotPower=8.0)
    np.testing.assert_allclose(o.spot_factor(spot, pos), np.cos(phi) ** 8, rtol=1e-12)
    behind = light(Position=[0.0, 0.0, 0.0], Direction=[0.0, 0.0, -1.0], SpotPower=8.0)
    assert np.all(o.spot_factor(behind, pos[1:]) == 0.0)


# --- Blinn-Phong --------------------------------------------------------------------------


@pytest.mark.parametrize("shininess", [0.0, 0.125, 0.5, 0.8, 1.0])
def test_blinn_phong_normalization_at_the_peak(shininess):
    # toEye = lightVec = n puts the half vector on the normal: (n.h)^m = 1 for every m, so
    # the lobe's peak is exactly the normalization (m + 8) / 8, and Schlick gives R0.
    m = 256.0 * shininess
    r0 = np.array([0.02, 0.5, 0.95])
    mat = material(albedo=(0.1, 0.2, 0.3, 0.5), r0=r0, shininess=shininess)
    assert o.roughness_factor(Z, Z, shininess) == pytest.approx((m + 8.0) / 8.0, rel=1e-15)
    strength = np.array([0.7, 0.8, 0.9])
    got = o.blinn_phong(strength, Z, Z, Z, mat)
    s = r0 * (m + 8.0) / 8.0
    np.testing.assert_allclose(
        got, (mat["DiffuseAlbedo"][:3] + s / (s + 1.0)) * strength, rtol=1e-14
    )


def test_blinn_phong_lobe_shape():
    # Away from the peak the lobe is (m + 8) / 8 * cos(theta_h)^m.
    theta_h = np.linspace(0.0, math.radians(30.0), 16)
    half = at_angle(theta_h)
    for shininess in (0.1, 0.5):
        m = 256.0 * shininess
        np.testing.assert_allclose(
            o.roughness_factor(half, Z, shininess),
            (m + 8.0) / 8.0 * np.cos(theta_h) ** m,
            rtol=1e-12,
        )


def test_blinn_phong_specular_stays_below_one_after_ldr_scaling(rng):
    n = 500
    mat = material(r0=rng.uniform(0.0, 1.0, size=(n, 3)), shininess=1.0)
    mat["DiffuseAlbedo"] = np.zeros(4)
    light_vec = unit_vectors(rng, n)
    got = o.blinn_phong(np.ones(3), light_vec, light_vec, light_vec, mat)
    assert np.all((got >= 0.0) & (got < 1.0))


def test_pow_zero_zero_semantics():
    # Shininess 0 (m = 0) with h.n <= 0 evaluates pow(0, 0): 1 in NumPy (the default here),
    # NaN on GPUs that compute exp2(0 * log2(0)); pow_zero_zero selects the model.
    h = np.array([[1.0, 0.0, 0.0]])  # perpendicular to the normal: max(h.n, 0) = 0
    assert o.roughness_factor(h, Z, 0.0)[0] == 1.0
    assert np.isnan(o.roughness_factor(h, Z, 0.0, pow_zero_zero=np.nan)[0])
    assert o.roughness_factor(h, Z, 0.5)[0] == 0.0


# --- ComputeLighting, VS, PS --------------------------------------------------------------


def random_lights(rng, num_dir, num_point, num_spot):
    lights = []
    for _ in range(num_dir):
        lights.append(light(Direction=unit_vectors(rng, 1)[0], Strength=rng.uniform(0, 1, 3)))
    for _ in range(num_point + num_spot):
        lights.append(
            light(
                Position=rng.uniform(-2, 2, 3),
                Strength=rng.uniform(0, 1, 3),
                Direction=unit_vectors(rng, 1)[0],
                FalloffStart=0.5,
                FalloffEnd=rng.uniform(2.0, 4.0),
                SpotPower=rng.uniform(1, 32),
            )
        )
    return lights


def test_compute_lighting_sums_the_lights(rng):
    nd, npt, ns = 2, 3, 2
    lights = random_lights(rng, nd, npt, ns)
    pos = rng.uniform(-1.0, 1.0, size=(100, 3))
    normals = unit_vectors(rng, 100)
    to_eye = unit_vectors(rng, 100)
    shadow = rng.uniform(0.0, 1.0, size=(100, 3))
    mat = material()
    got = o.compute_lighting(lights, mat, pos, normals, to_eye, shadow, nd, npt, ns)
    want = sum(
        shadow[:, i : i + 1] * o.compute_directional_light(lights[i], mat, normals, to_eye)
        for i in range(nd)
    )
    want = want + sum(
        o.compute_point_light(lights[i], mat, pos, normals, to_eye) for i in range(nd, nd + npt)
    )
    want = want + sum(
        o.compute_spot_light(lights[i], mat, pos, normals, to_eye)
        for i in range(nd + npt, nd + npt + ns)
    )
    assert got.shape == (100, 4)
    np.testing.assert_allclose(got[:, :3], want, rtol=1e-14, atol=1e-15)
    assert np.all(got[:, 3] == 0.0)
    # No lights at all: zero, with the right shape.
    assert np.all(o.compute_lighting(lights, mat, pos, normals, to_eye, shadow, 0, 0, 0) == 0)
    with pytest.raises(ValueError):
        o.compute_lighting(lights * 4, mat, pos, normals, to_eye, shadow, 3, 7, 7)


def test_lanes_are_independent(rng):
    # The vectorized evaluation equals evaluating each lane on its own.
    lights = random_lights(rng, 1, 2, 2)
    pos = rng.uniform(-1.0, 1.0, size=(8, 3))
    normals = unit_vectors(rng, 8)
    to_eye = unit_vectors(rng, 8)
    mat = material()
    batch = o.compute_lighting(lights, mat, pos, normals, to_eye, np.ones(3), 1, 2, 2)
    for k in range(8):
        one = o.compute_lighting(lights, mat, pos[k], normals[k], to_eye[k], np.ones(3), 1, 2, 2)
        np.testing.assert_allclose(one, batch[k], rtol=1e-15, atol=0)


def random_affine(rng):
    """Rotation x non-uniform scale x rotation (with shear), plus a translation row."""
    q1, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    q2, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    a = q1 @ np.diag(rng.uniform(0.2, 5.0, size=3)) @ q2
    world = np.eye(4)
    world[:3, :3] = a
    world[3, :3] = rng.uniform(-10.0, 10.0, size=3)
    return world


def test_inverse_transpose_keeps_normals_perpendicular(rng):
    worst_shortcut = 0.0
    for _ in range(20):
        world = random_affine(rng)
        normals = unit_vectors(rng, 64)
        tangents = np.cross(normals, unit_vectors(rng, 64))
        tangents /= np.linalg.norm(tangents, axis=1, keepdims=True)
        t_w = tangents @ world[:3, :3]  # tangents transform like the surface
        n_w = o.transform_normal_inverse_transpose(normals, world)
        cos = np.sum(t_w * n_w, axis=1) / (
            np.linalg.norm(t_w, axis=1) * np.linalg.norm(n_w, axis=1)
        )
        assert np.max(np.abs(cos)) < 1e-12
        # The 4x4 gWorldInvTranspose an application uploads has the same 3x3 block.
        np.testing.assert_allclose(
            normals @ o.inverse_transpose(world)[:3, :3], n_w, rtol=1e-10, atol=1e-12
        )
        # Luna's mul(n, (float3x3)gWorld) is not perpendicular under non-uniform scale.
        n_s = o.transform_normal_world(normals, world)
        cos_s = np.sum(t_w * n_s, axis=1) / (
            np.linalg.norm(t_w, axis=1) * np.linalg.norm(n_s, axis=1)
        )
        worst_shortcut = max(worst_shortcut, float(np.max(np.abs(cos_s))))
    assert worst_shortcut > 0.1


def test_uniform_scale_shortcut_is_parallel(rng):
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    world = np.eye(4)
    world[:3, :3] = 2.5 * q
    normals = unit_vectors(rng, 32)
    a = o.transform_normal_world(normals, world)
    b = o.transform_normal_inverse_transpose(normals, world)
    np.testing.assert_allclose(o.normalize(a), o.normalize(b), atol=1e-13)


def test_vs_row_vector_convention():
    world = sc.translation(1.0, 2.0, 3.0) @ np.eye(4)
    out = o.vs(
        np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]),
        np.array([[0.0, 1.0, 0.0]] * 2),
        world,
        np.eye(4),
    )
    np.testing.assert_array_equal(out["PosW"], [[1.0, 2.0, 3.0], [2.0, 2.0, 3.0]])
    np.testing.assert_array_equal(out["PosH"], [[1.0, 2.0, 3.0, 1.0], [2.0, 2.0, 3.0, 1.0]])
    np.testing.assert_array_equal(out["NormalW"], [[0.0, 1.0, 0.0]] * 2)  # no translation


def test_ps_ambient_and_alpha():
    cb_material = {
        "gDiffuseAlbedo": np.array([0.5, 0.25, 1.0, 0.3]),
        "gFresnelR0": np.array([0.04] * 3),
        "gRoughness": np.float64(0.5),
    }
    cb_pass = {
        "gEyePosW": np.array([0.0, 0.0, -5.0]),
        "gAmbientLight": np.array([0.2, 0.4, 0.6, 1.0]),
        "gLights": [],
    }
    got = o.ps(np.zeros((3, 3)), np.tile(Z, (3, 1)), cb_material, cb_pass, 0, 0, 0)
    np.testing.assert_allclose(got, [[0.1, 0.1, 0.6, 0.3]] * 3, rtol=1e-15)


def test_ps_single_directional_light_closed_form():
    # Light from the eye's direction straight down the normal: h = n, everything closed form.
    cb_material = {
        "gDiffuseAlbedo": np.array([0.5, 0.25, 1.0, 1.0]),
        "gFresnelR0": np.array([0.04] * 3),
        "gRoughness": np.float64(0.75),
    }
    cb_pass = {
        "gEyePosW": np.array([0.0, 0.0, 5.0]),
        "gAmbientLight": np.zeros(4),
        "gLights": [light(Direction=[0.0, 0.0, -1.0], Strength=[1.0, 1.0, 1.0])],
    }
    got = o.ps(np.zeros((1, 3)), np.array([[0.0, 0.0, 3.0]]), cb_material, cb_pass, 1, 0, 0)
    s = 0.04 * (64.0 + 8.0) / 8.0
    np.testing.assert_allclose(
        got[0, :3], cb_material["gDiffuseAlbedo"][:3] + s / (s + 1.0), rtol=1e-14
    )


def test_per_vertex_equals_per_pixel_at_the_vertices():
    scene = sc.many_lights_scene()
    mesh = scene.meshes[0]
    cb_obj = scene.cb_per_object(mesh)
    per_vertex = o.per_vertex_vs(
        mesh.positions, mesh.normals, cb_obj, scene.cb_material(), scene.cb_pass(), *scene.counts
    )
    v = o.vs(mesh.positions, mesh.normals, mesh.world, scene.view_proj)
    per_pixel = o.ps(v["PosW"], v["NormalW"], scene.cb_material(), scene.cb_pass(), *scene.counts)
    np.testing.assert_allclose(per_vertex["Color"], per_pixel, rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(per_vertex["PosH"], v["PosH"], rtol=1e-15)


def test_fresnel_exact_option_changes_only_the_specular():
    cb_material = {
        "gDiffuseAlbedo": np.array([0.5, 0.25, 1.0, 1.0]),
        "gFresnelR0": np.array([0.04] * 3),
        "gRoughness": np.float64(0.75),
    }
    cb_pass = {
        "gEyePosW": np.array([0.0, 0.0, 5.0]),
        "gAmbientLight": np.zeros(4),
        "gLights": [light(Direction=[0.0, 0.0, -1.0], Strength=[1.0, 1.0, 1.0])],
    }
    args = (np.zeros((1, 3)), np.array([Z]), cb_material, cb_pass, 1, 0, 0)
    # At normal incidence exact and Schlick Fresnel both give R0.
    np.testing.assert_allclose(o.ps(*args, fresnel_exact_=True), o.ps(*args), rtol=1e-14)


# --- the reference scene ------------------------------------------------------------------


def test_look_at_and_perspective_lh():
    eye, target = np.array([1.0, 3.0, -7.0]), np.array([0.0, 0.5, 1.0])
    view = sc.look_at_lh(eye, target, [0.0, 1.0, 0.0])
    h = lambda p: np.append(p, 1.0)  # noqa: E731
    np.testing.assert_allclose(h(eye) @ view, [0, 0, 0, 1], atol=1e-13)
    t_view = h(target) @ view
    np.testing.assert_allclose(t_view[:2], 0.0, atol=1e-13)
    assert t_view[2] == pytest.approx(np.linalg.norm(target - eye))  # +z forward (LH)
    np.testing.assert_allclose(view[:3, :3].T @ view[:3, :3], np.eye(3), atol=1e-14)
    assert np.linalg.det(view[:3, :3]) == pytest.approx(1.0)  # a rotation, not a mirror
    proj = sc.perspective_fov_lh(math.radians(60.0), 1.5, 0.5, 50.0)
    for z, depth in ((0.5, 0.0), (50.0, 1.0)):
        clip = np.array([0.0, 0.0, z, 1.0]) @ proj
        assert clip[3] == pytest.approx(z) and clip[2] / clip[3] == pytest.approx(depth)
    # The top of the field of view lands on y_ndc = 1.
    clip = np.array([0.0, math.tan(math.radians(30.0)) * 10.0, 10.0, 1.0]) @ proj
    assert clip[1] / clip[3] == pytest.approx(1.0)


@pytest.mark.parametrize("make", [sc.reference_scene, sc.many_lights_scene])
def test_scene_meshes_and_cbuffers(make):
    scene = make()
    assert scene.num_dir + scene.num_point + scene.num_spot == len(scene.lights)
    cb = scene.cb_pass()
    assert len(cb["gLights"]) == o.MAX_LIGHTS
    np.testing.assert_allclose(cb["gViewProj"] @ cb["gInvViewProj"], np.eye(4), atol=1e-12)
    for mesh in scene.meshes:
        assert mesh.positions.dtype == np.float32 and mesh.normals.dtype == np.float32
        assert mesh.indices.dtype == np.uint32 and mesh.indices.max() < len(mesh.positions)
        np.testing.assert_allclose(np.linalg.norm(mesh.normals, axis=1), 1.0, atol=1e-6)
        # Clockwise front faces: cross(v1 - v0, v2 - v0) agrees with the vertex normals.
        p = mesh.positions.astype(np.float64)[mesh.triangles]
        face = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
        assert np.all(np.linalg.norm(face, axis=1) > 0)  # no degenerate triangles
        vn = mesh.normals.astype(np.float64)[mesh.triangles].sum(axis=1)
        assert np.all(np.sum(face * vn, axis=1) > 0)
    assert scene.defines["NUM_DIR_LIGHTS"] == str(scene.num_dir)


def test_scene_sphere_vertices_are_on_the_sphere():
    scene = sc.reference_scene()
    sphere = scene.meshes[0]
    world = o.transform_point(sphere.positions, sphere.world)[:, :3]
    np.testing.assert_allclose(
        np.linalg.norm(world - scene.sphere_center, axis=1), scene.sphere_radius, rtol=1e-6
    )
    np.testing.assert_allclose(sphere.normals, sphere.positions / scene.sphere_radius, atol=1e-7)


def test_analytic_gbuffer_hits_the_primitives():
    scene = sc.reference_scene(64, 48)
    g = scene.analytic_gbuffer()
    assert g["PosW"].shape == (48, 64, 3) and 0.2 < g["mask"].mean() < 0.9
    pos, normal = g["PosW"][g["mask"]], g["NormalW"][g["mask"]]
    on_sphere = np.abs(np.linalg.norm(pos - scene.sphere_center, axis=1) - 1.0) < 1e-9
    on_ground = np.abs(pos[:, 1]) < 1e-9
    assert np.all(on_sphere | on_ground) and on_sphere.any() and on_ground.any()
    np.testing.assert_allclose(np.linalg.norm(normal, axis=1), 1.0, atol=1e-9)
    # Every visible point faces the camera.
    to_eye = np.asarray(scene.camera.eye) - pos
    assert np.all(np.sum(to_eye * normal, axis=1) > 0)
    # The top row is sky (row 0 is the top of the image), the bottom row is ground.
    assert not g["mask"][0].any() and g["mask"][-1].all()


# --- the HLSL sources, checked by glslangValidator ----------------------------------------

GLSLANG = shutil.which("glslangValidator")
SPIRV_CROSS = shutil.which("spirv-cross")

DEFINE_SETS = {
    "defaults": [],
    "1dir-2point-2spot": ["-DNUM_DIR_LIGHTS=1", "-DNUM_POINT_LIGHTS=2", "-DNUM_SPOT_LIGHTS=2"],
    "no-lights": ["-DNUM_DIR_LIGHTS=0", "-DNUM_POINT_LIGHTS=0", "-DNUM_SPOT_LIGHTS=0"],
    "3dir-6point-7spot": ["-DNUM_DIR_LIGHTS=3", "-DNUM_POINT_LIGHTS=6", "-DNUM_SPOT_LIGHTS=7"],
}


def glslang(path, entry, stage, defines, out):
    if GLSLANG is None:  # CI installs glslang-tools; a missing tool is a failure, not a skip
        pytest.fail("glslangValidator not found (Debian package glslang-tools)")
    cmd = [GLSLANG, "-D", "-V", *defines, "-e", entry, "-S", stage, "-o", str(out), str(path)]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=30)


@pytest.mark.parametrize("defines", list(DEFINE_SETS), ids=list(DEFINE_SETS))
@pytest.mark.parametrize("shader", SHADERS)
def test_glslang_accepts_every_entry_point(shader, defines, tmp_path):
    for entry, stage in (("VS", "vert"), ("PS", "frag")):
        res = glslang(
            REFERENCE_DIR / shader, entry, stage, DEFINE_SETS[defines], tmp_path / f"{entry}.spv"
        )
        assert res.returncode == 0, f"{shader} {entry} {defines}:\n{res.stdout}{res.stderr}"
        assert (tmp_path / f"{entry}.spv").stat().st_size > 0


def test_glslang_rejects_a_broken_copy(tmp_path):
    # The check above means something: the same file with one undefined name fails.
    for name in ("LightingUtil.hlsl", "Common.hlsli", "Default.hlsl"):
        (tmp_path / name).write_text((REFERENCE_DIR / name).read_text())
    util = tmp_path / "LightingUtil.hlsl"
    util.write_text(util.read_text().replace("lightStrength *= att;", "lightStrength *= attt;"))
    res = glslang(tmp_path / "Default.hlsl", "PS", "frag", [], tmp_path / "ps.spv")
    assert res.returncode != 0 and "attt" in res.stdout


@pytest.mark.parametrize(
    ("defines", "loops"), [("defaults", 1), ("1dir-2point-2spot", 3), ("no-lights", 0)]
)
def test_light_count_guards_select_the_loops(defines, loops, tmp_path):
    # spirv-cross turns the SPIR-V back into GLSL: one loop per light type that is present.
    res = glslang(
        REFERENCE_DIR / "Default.hlsl", "PS", "frag", DEFINE_SETS[defines], tmp_path / "ps.spv"
    )
    assert res.returncode == 0, res.stdout
    if SPIRV_CROSS is None:
        pytest.fail("spirv-cross not found (Debian package spirv-cross)")
    glsl = subprocess.run(
        [SPIRV_CROSS, str(tmp_path / "ps.spv")],
        capture_output=True,
        text=True,
        timeout=30,
        check=True,
    ).stdout
    assert glsl.count("for (") == loops
