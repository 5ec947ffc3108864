"""The reference scene: camera, lights, one material and two meshes, as plain arrays.

Benchmarks, the conformance images and the accuracy studies all draw the same scene, so it
lives here once.  Everything follows the D3D conventions Luna uses, which the HLSL in this
folder expects:

- **Left-handed world, row vectors.**  x right, y up, z forward (into the screen);
  `mul(v, M)` = `v @ M`, so a translation sits in row 3.  `look_at_lh` and
  `perspective_fov_lh` restate the formulas of DirectXMath's XMMatrixLookAtLH and
  XMMatrixPerspectiveFovLH (clip z in [0, w]: the near plane maps to depth 0, far to 1).
- **Clockwise front faces.**  D3D culls counter-clockwise triangles by default; every mesh
  here is wound so that cross(v1 - v0, v2 - v0) points out of the surface, which is
  clockwise as seen from the front in a left-handed frame.  (GL users flip glFrontFace.)
- **cbuffer values keyed by HLSL names.**  `Scene.cb_pass()`, `cb_material()` and
  `cb_per_object(mesh)` return dicts whose keys are the members of Default.hlsl's cbuffers
  (gLights as a list of MaxLights light dicts), ready for a packer or for `oracles.ps`.
- Matrices and light values are float64; mesh positions and normals are float32 (what a
  vertex buffer holds), indices uint32.

`reference_scene()` has Luna's three directional lights (key, fill, back); `many_lights_scene()`
has 1 directional + 4 point + 4 spot lights.  `analytic_gbuffer()` ray-casts the scene's
ideal sphere and ground (no tessellation) to give per-pixel world positions and normals, so
a float64 reference image can be shaded with `oracles.ps` without a rasterizer.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from hlslc.reference.oracles import MAX_LIGHTS

# The C++ Light defaults from the seed notes; unused gLights entries hold these.
DEFAULT_LIGHT = {
    "Strength": np.array([0.5, 0.5, 0.5]),
    "FalloffStart": np.float64(1.0),
    "Direction": np.array([0.0, -1.0, 0.0]),
    "FalloffEnd": np.float64(10.0),
    "Position": np.array([0.0, 0.0, 0.0]),
    "SpotPower": np.float64(64.0),
}


# --- matrices -----------------------------------------------------------------------------


def _unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v)


def look_at_lh(eye, target, up) -> np.ndarray:
    """View matrix of a camera at `eye` looking at `target` (XMMatrixLookAtLH)."""
    eye = np.asarray(eye, dtype=np.float64)
    z = _unit(np.asarray(target, dtype=np.float64) - eye)
    x = _unit(np.cross(up, z))
    y = np.cross(z, x)
    view = np.eye(4)
    view[:3, 0], view[:3, 1], view[:3, 2] = x, y, z
    view[3, :3] = [-x @ eye, -y @ eye, -z @ eye]
    return view


def perspective_fov_lh(fov_y: float, aspect: float, near: float, far: float) -> np.ndarray:
    """Projection with vertical field of view fov_y (radians), aspect = width / height
    (XMMatrixPerspectiveFovLH).  w_clip = z_view; depth z_clip / w_clip runs 0 .. 1."""
    h = 1.0 / math.tan(0.5 * fov_y)
    q = far / (far - near)
    return np.array(
        [
            [h / aspect, 0.0, 0.0, 0.0],
            [0.0, h, 0.0, 0.0],
            [0.0, 0.0, q, 1.0],
            [0.0, 0.0, -q * near, 0.0],
        ]
    )


def translation(x: float, y: float, z: float) -> np.ndarray:
    m = np.eye(4)
    m[3, :3] = [x, y, z]
    return m


def scaling(x: float, y: float, z: float) -> np.ndarray:
    return np.diag([x, y, z, 1.0])


# --- meshes -------------------------------------------------------------------------------


@dataclass(frozen=True)
class Mesh:
    name: str
    positions: np.ndarray  # (V, 3) float32, object space
    normals: np.ndarray  # (V, 3) float32, unit length
    indices: np.ndarray  # (3T,) uint32, clockwise front faces
    world: np.ndarray  # (4, 4) float64, row-vector convention

    @property
    def triangles(self) -> np.ndarray:
        return self.indices.reshape(-1, 3)


def uv_sphere(radius: float = 1.0, slices: int = 32, stacks: int = 16):
    """Positions, normals, indices of a sphere centred at the origin (poles on the y axis)."""
    phi = np.linspace(0.0, math.pi, stacks + 1)[:, None]  # from +y down to -y
    theta = np.linspace(0.0, 2.0 * math.pi, slices + 1)[None, :]  # seam duplicated
    n = np.stack(
        [
            np.sin(phi) * np.cos(theta),
            np.cos(phi) * np.ones_like(theta),
            np.sin(phi) * np.sin(theta),
        ],
        axis=-1,
    ).reshape(-1, 3)
    ring = slices + 1
    tris = []
    for i in range(stacks):
        for j in range(slices):
            a, b = i * ring + j, i * ring + j + 1
            c, d = a + ring, b + ring
            # (a, b, c) and (c, b, d) face outwards (clockwise seen from outside); the one
            # triangle of each quad that would be degenerate at a pole is left out.
            if i != 0:
                tris.append((a, b, c))
            if i != stacks - 1:
                tris.append((c, b, d))
    normals = n.astype(np.float32)
    positions = (n * radius).astype(np.float32)
    return positions, normals, np.asarray(tris, dtype=np.uint32).reshape(-1)


def ground_grid(width: float = 10.0, depth: float = 10.0, m: int = 8, n: int = 8):
    """A flat grid in the y = 0 plane, normal +y, m x n quads.  Subdivided so per-vertex
    lighting has vertices to interpolate between."""
    x = np.linspace(-0.5 * width, 0.5 * width, m + 1)
    z = np.linspace(-0.5 * depth, 0.5 * depth, n + 1)
    xx, zz = np.meshgrid(x, z, indexing="ij")  # vertex (i, j) at index i * (n + 1) + j
    positions = np.stack([xx, np.zeros_like(xx), zz], axis=-1).reshape(-1, 3).astype(np.float32)
    normals = np.tile(np.array([0.0, 1.0, 0.0], dtype=np.float32), (len(positions), 1))
    tris = []
    for i in range(m):
        for j in range(n):
            a = i * (n + 1) + j  # (x_i, z_j)
            b, c, d = a + 1, a + n + 1, a + n + 2  # (x_i, z_j+1), (x_i+1, z_j), (x_i+1, z_j+1)
            tris += [(a, b, d), (a, d, c)]
    return positions, normals, np.asarray(tris, dtype=np.uint32).reshape(-1)


# --- lights and materials -----------------------------------------------------------------


def directional_light(direction, strength) -> dict:
    light = dict(DEFAULT_LIGHT)
    light["Direction"] = _unit(direction)
    light["Strength"] = np.asarray(strength, dtype=np.float64)
    return light


def point_light(position, strength, falloff_start: float, falloff_end: float) -> dict:
    light = dict(DEFAULT_LIGHT)
    light["Position"] = np.asarray(position, dtype=np.float64)
    light["Strength"] = np.asarray(strength, dtype=np.float64)
    light["FalloffStart"] = np.float64(falloff_start)
    light["FalloffEnd"] = np.float64(falloff_end)
    return light


def spot_light(position, target, strength, falloff_start, falloff_end, spot_power) -> dict:
    light = point_light(position, strength, falloff_start, falloff_end)
    light["Direction"] = _unit(np.asarray(target, dtype=np.float64) - light["Position"])
    light["SpotPower"] = np.float64(spot_power)
    return light


def three_point_lights() -> list[dict]:
    """Key, fill and back light in the style of Luna's chapter 8 demos."""
    return [
        directional_light([0.57735, -0.57735, 0.57735], [0.6, 0.6, 0.6]),  # key
        directional_light([-0.57735, -0.57735, 0.57735], [0.3, 0.3, 0.3]),  # fill
        directional_light([0.0, -0.707, -0.707], [0.15, 0.15, 0.15]),  # back
    ]


def reference_material() -> dict:
    """cbMaterial values: a glossy red-orange dielectric (shininess 0.8, m = 204.8)."""
    return {
        "gDiffuseAlbedo": np.array([0.8, 0.35, 0.2, 1.0]),
        "gFresnelR0": np.array([0.05, 0.05, 0.05]),
        "gRoughness": np.float64(0.2),
        "gMatTransform": np.eye(4),
    }


# --- the scene ----------------------------------------------------------------------------


@dataclass(frozen=True)
class Camera:
    eye: tuple[float, float, float] = (0.0, 3.0, -7.0)
    target: tuple[float, float, float] = (0.0, 0.8, 0.0)
    up: tuple[float, float, float] = (0.0, 1.0, 0.0)
    fov_y: float = 0.25 * math.pi
    near: float = 1.0
    far: float = 100.0


@dataclass(frozen=True)
class Scene:
    camera: Camera
    width: int
    height: int
    lights: list[dict]  # [directional..., point..., spot...], as gLights expects
    num_dir: int
    num_point: int
    num_spot: int
    material: dict  # cbMaterial values
    meshes: list[Mesh]
    ambient: np.ndarray = field(default_factory=lambda: np.array([0.25, 0.25, 0.35, 1.0]))
    sphere_center: tuple[float, float, float] = (0.0, 1.0, 0.0)
    sphere_radius: float = 1.0
    ground_half_extent: float = 5.0

    @property
    def aspect(self) -> float:
        return self.width / self.height

    @property
    def view(self) -> np.ndarray:
        c = self.camera
        return look_at_lh(c.eye, c.target, c.up)

    @property
    def proj(self) -> np.ndarray:
        c = self.camera
        return perspective_fov_lh(c.fov_y, self.aspect, c.near, c.far)

    @property
    def view_proj(self) -> np.ndarray:
        return self.view @ self.proj

    @property
    def defines(self) -> dict[str, str]:
        """The -D values that specialize the shaders to this scene."""
        return {
            "NUM_DIR_LIGHTS": str(self.num_dir),
            "NUM_POINT_LIGHTS": str(self.num_point),
            "NUM_SPOT_LIGHTS": str(self.num_spot),
        }

    @property
    def counts(self) -> tuple[int, int, int]:
        return self.num_dir, self.num_point, self.num_spot

    def cb_pass(self, total_time: float = 0.0, delta_time: float = 0.0) -> dict:
        view, proj = self.view, self.proj
        view_proj = view @ proj
        lights = list(self.lights) + [dict(DEFAULT_LIGHT)] * (MAX_LIGHTS - len(self.lights))
        return {
            "gView": view,
            "gInvView": np.linalg.inv(view),
            "gProj": proj,
            "gInvProj": np.linalg.inv(proj),
            "gViewProj": view_proj,
            "gInvViewProj": np.linalg.inv(view_proj),
            "gEyePosW": np.asarray(self.camera.eye, dtype=np.float64),
            "cbPerObjectPad1": np.float64(0.0),
            "gRenderTargetSize": np.array([self.width, self.height], dtype=np.float64),
            "gInvRenderTargetSize": np.array([1.0 / self.width, 1.0 / self.height]),
            "gNearZ": np.float64(self.camera.near),
            "gFarZ": np.float64(self.camera.far),
            "gTotalTime": np.float64(total_time),
            "gDeltaTime": np.float64(delta_time),
            "gAmbientLight": np.asarray(self.ambient, dtype=np.float64),
            "gLights": lights,
        }

    def cb_material(self) -> dict:
        return dict(self.material)

    def cb_per_object(self, mesh: Mesh) -> dict:
        """cbPerObject for Default.hlsl (gWorld) and NormalTransform.hlsl (both members)."""
        a = mesh.world.copy()
        a[3, :3] = 0.0
        return {"gWorld": mesh.world, "gWorldInvTranspose": np.linalg.inv(a).T}

    def analytic_gbuffer(self) -> dict:
        """Ray-cast the ideal sphere and ground through every pixel centre.

        Returns {'PosW': (H, W, 3), 'NormalW': (H, W, 3), 'mask': (H, W) bool}; pixels that
        miss both are masked out (PosW/NormalW 0).  Row 0 is the top of the image, as in D3D.
        """
        h, w = self.height, self.width
        ndc_x = (np.arange(w) + 0.5) / w * 2.0 - 1.0
        ndc_y = 1.0 - (np.arange(h) + 0.5) / h * 2.0
        xx, yy = np.meshgrid(ndc_x, ndc_y)
        inv = np.linalg.inv(self.view_proj)

        def unproject(depth):
            p = np.stack([xx, yy, np.full_like(xx, depth), np.ones_like(xx)], axis=-1) @ inv
            return p[..., :3] / p[..., 3:]

        origin = unproject(0.0)
        direction = unproject(1.0) - origin
        direction /= np.linalg.norm(direction, axis=-1, keepdims=True)

        inf = np.full((h, w), np.inf)
        # Sphere: |o + t d - c|^2 = r^2, nearest root in front of the near plane.
        oc = origin - np.asarray(self.sphere_center)
        b = np.sum(oc * direction, axis=-1)
        disc = b * b - (np.sum(oc * oc, axis=-1) - self.sphere_radius**2)
        with np.errstate(invalid="ignore"):
            t_sphere = -b - np.sqrt(disc)
        t_sphere = np.where((disc >= 0.0) & (t_sphere > 0.0), t_sphere, inf)
        # Ground: y = 0 within the square, seen from above.
        with np.errstate(divide="ignore", invalid="ignore"):
            t_ground = -origin[..., 1] / direction[..., 1]
        hit = origin + np.where(np.isfinite(t_ground), t_ground, 0.0)[..., None] * direction
        inside = (np.abs(hit[..., 0]) <= self.ground_half_extent) & (
            np.abs(hit[..., 2]) <= self.ground_half_extent
        )
        t_ground = np.where((t_ground > 0.0) & inside & (origin[..., 1] > 0.0), t_ground, inf)

        t = np.minimum(t_sphere, t_ground)
        mask = np.isfinite(t)
        pos = origin + np.where(mask, t, 0.0)[..., None] * direction
        normal_sphere = (pos - np.asarray(self.sphere_center)) / self.sphere_radius
        normal = np.where((t_sphere <= t_ground)[..., None], normal_sphere, [0.0, 1.0, 0.0])
        pos = np.where(mask[..., None], pos, 0.0)
        normal = np.where(mask[..., None], normal, 0.0)
        return {"PosW": pos, "NormalW": normal, "mask": mask}


def _meshes(scene_center=(0.0, 1.0, 0.0), radius=1.0, half_extent=5.0) -> list[Mesh]:
    sp, sn, si = uv_sphere(radius)
    gp, gn, gi = ground_grid(2.0 * half_extent, 2.0 * half_extent)
    return [
        Mesh("sphere", sp, sn, si, translation(*scene_center)),
        Mesh("ground", gp, gn, gi, np.eye(4)),
    ]


def reference_scene(width: int = 256, height: int = 192) -> Scene:
    """The default scene: sphere on a ground grid under three directional lights."""
    return Scene(
        camera=Camera(),
        width=width,
        height=height,
        lights=three_point_lights(),
        num_dir=3,
        num_point=0,
        num_spot=0,
        material=reference_material(),
        meshes=_meshes(),
    )


def many_lights_scene(width: int = 256, height: int = 192) -> Scene:
    """1 directional + 4 point + 4 spot lights: local lights that each touch part of the
    image only (what a scene-driven specialization or light culling can exploit)."""
    key = three_point_lights()[0]
    key = directional_light(key["Direction"], [0.3, 0.3, 0.3])
    points = [
        point_light([2.0, 0.5, 0.0], [1.0, 0.2, 0.2], 0.5, 3.0),
        point_light([-2.0, 0.5, 0.0], [0.2, 1.0, 0.2], 0.5, 3.0),
        point_light([0.0, 0.5, 2.0], [0.2, 0.2, 1.0], 0.5, 3.0),
        point_light([0.0, 0.5, -2.0], [1.0, 1.0, 0.2], 0.5, 3.0),
    ]
    spots = [
        spot_light([3.0, 4.0, 3.0], [2.5, 0.0, 2.5], [0.9, 0.9, 0.8], 2.0, 8.0, 16.0),
        spot_light([-3.0, 4.0, 3.0], [-2.5, 0.0, 2.5], [0.8, 0.9, 0.9], 2.0, 8.0, 32.0),
        spot_light([3.0, 4.0, -3.0], [2.5, 0.0, -2.5], [0.9, 0.8, 0.9], 2.0, 8.0, 64.0),
        spot_light([-3.0, 4.0, -3.0], [0.0, 1.0, 0.0], [1.0, 1.0, 1.0], 2.0, 8.0, 128.0),
    ]
    return Scene(
        camera=Camera(),
        width=width,
        height=height,
        lights=[key] + points + spots,
        num_dir=1,
        num_point=4,
        num_spot=4,
        material=reference_material(),
        meshes=_meshes(),
    )
