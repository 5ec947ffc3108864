"""Built-in meshes: grid, box, sphere, geosphere and cylinder, as plain arrays.

Stage: scene data (no GL, no shaders).  Each builder follows the construction Luna's
GeometryGenerator describes for the book's demos (written here from that description):

* grid(width, depth, m, n): m x n vertices in the y = 0 plane, row i at z = depth/2 - i*dz,
  column j at x = -width/2 + j*dx, normal +y; two triangles per cell.
* box(width, height, depth, subdivisions): 24 vertices (4 per face, so each face has its own
  normal), 12 triangles, each split into 4 at its edge midpoints `subdivisions` times.
* sphere(radius, slices, stacks): a pole vertex at +y and -y, `stacks - 1` rings of
  `slices + 1` vertices (the seam vertex repeated), fans at the poles, quads between rings.
* geosphere(radius, subdivisions): an icosahedron, subdivided, every vertex pushed onto the
  sphere.
* cylinder(bottom_radius, top_radius, height, slices, stacks): `stacks + 1` rings from
  y = -height/2 to +height/2 with the radius interpolated, side normals perpendicular to the
  slanted surface, and a cap (centre + ring, flat normal) at each end.

Invariants: positions and normals are (V, 3) float32, normals unit length, indices (3T,)
uint32 wound so that cross(v1 - v0, v2 - v0) points out of the surface (D3D's clockwise
front faces in its left-handed frame).
"""

from __future__ import annotations

import math

import numpy as np

from hlslc.reference.scene import Mesh

# mesh name -> (builder, {parameter: default}); the scene schema validates against this.
PARAMETERS: dict[str, dict[str, float | int]] = {
    "grid": {"width": 20.0, "depth": 30.0, "m": 60, "n": 40},
    "box": {"width": 1.5, "height": 0.5, "depth": 1.5, "subdivisions": 3},
    "sphere": {"radius": 0.5, "slices": 20, "stacks": 20},
    "geosphere": {"radius": 0.5, "subdivisions": 3},
    "cylinder": {"bottom_radius": 0.5, "top_radius": 0.3, "height": 3.0, "slices": 20,
                 "stacks": 20},
}

# Smallest legal value of each integer parameter (fewer makes no closed surface).
MINIMA = {"m": 2, "n": 2, "slices": 3, "stacks": 2, "subdivisions": 0}
MAX_SUBDIVISIONS = 6  # 4^6 times the triangles already; the book caps it there too


def _pack(name, positions, normals, triangles, world=None) -> Mesh:
    normals = np.asarray(normals, dtype=np.float64)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    return Mesh(name, np.asarray(positions, dtype=np.float32), normals.astype(np.float32),
                np.asarray(triangles, dtype=np.uint32).reshape(-1),
                np.eye(4) if world is None else world)


def grid(width: float, depth: float, m: int, n: int) -> Mesh:
    x = -0.5 * width + np.arange(n) * (width / (n - 1))
    z = 0.5 * depth - np.arange(m) * (depth / (m - 1))
    zz, xx = np.meshgrid(z, x, indexing="ij")  # vertex (i, j) at index i * n + j
    positions = np.stack([xx, np.zeros_like(xx), zz], axis=-1).reshape(-1, 3)
    normals = np.tile([0.0, 1.0, 0.0], (m * n, 1))
    i, j = np.meshgrid(np.arange(m - 1), np.arange(n - 1), indexing="ij")
    a = (i * n + j).reshape(-1)
    tris = np.stack([a, a + 1, a + n, a + n, a + 1, a + n + 1], axis=-1).reshape(-1, 3)
    return _pack("grid", positions, normals, tris)


def _subdivide(positions: np.ndarray, normals: np.ndarray, tris: np.ndarray):
    """Split every triangle into four at its edge midpoints (shared edges share midpoints)."""
    edges = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    key = np.sort(edges, axis=1)
    unique, inverse = np.unique(key, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    base = len(positions)
    positions = np.concatenate([positions, 0.5 * (positions[unique[:, 0]] +
                                                  positions[unique[:, 1]])])
    normals = np.concatenate([normals, 0.5 * (normals[unique[:, 0]] + normals[unique[:, 1]])])
    t = len(tris)
    m01, m12, m20 = (base + inverse[k * t:(k + 1) * t] for k in range(3))
    v0, v1, v2 = tris[:, 0], tris[:, 1], tris[:, 2]
    out = np.stack([np.stack([v0, m01, m20], 1), np.stack([m01, v1, m12], 1),
                    np.stack([m20, m12, v2], 1), np.stack([m01, m12, m20], 1)], axis=1)
    return positions, normals, out.reshape(-1, 3)


# Per face: outward normal, then two in-plane axes u, v with cross(u, v) = -normal, so a
# quad (c - u - v, c - u + v, c + u + v, c + u - v) winds outwards as (0, 1, 2), (0, 2, 3).
_BOX_FACES = (
    ((0, 0, -1), (1, 0, 0), (0, 1, 0)),   # front (facing -z, towards the default camera)
    ((0, 0, 1), (-1, 0, 0), (0, 1, 0)),   # back
    ((0, 1, 0), (1, 0, 0), (0, 0, 1)),    # top
    ((0, -1, 0), (-1, 0, 0), (0, 0, 1)),  # bottom
    ((-1, 0, 0), (0, 0, -1), (0, 1, 0)),  # left
    ((1, 0, 0), (0, 0, 1), (0, 1, 0)),    # right
)


def box(width: float, height: float, depth: float, subdivisions: int) -> Mesh:
    half = np.array([width, height, depth]) * 0.5
    positions, normals, tris = [], [], []
    for k, (nrm, u, v) in enumerate(_BOX_FACES):
        nrm, u, v = (np.asarray(a, dtype=np.float64) for a in (nrm, u, v))
        c = nrm * half
        for su, sv in ((-1, -1), (-1, 1), (1, 1), (1, -1)):
            positions.append(c + su * u * half + sv * v * half)
            normals.append(nrm)
        tris += [(4 * k, 4 * k + 1, 4 * k + 2), (4 * k, 4 * k + 2, 4 * k + 3)]
    p, nn, t = np.array(positions), np.array(normals), np.array(tris)
    for _ in range(min(subdivisions, MAX_SUBDIVISIONS)):
        p, nn, t = _subdivide(p, nn, t)
    return _pack("box", p, nn, t)


def sphere(radius: float, slices: int, stacks: int) -> Mesh:
    phi = np.arange(1, stacks)[:, None] * (math.pi / stacks)
    theta = np.arange(slices + 1)[None, :] * (2.0 * math.pi / slices)
    ring = np.stack([np.sin(phi) * np.cos(theta), np.cos(phi) * np.ones_like(theta),
                     np.sin(phi) * np.sin(theta)], axis=-1).reshape(-1, 3)
    unit = np.concatenate([[[0.0, 1.0, 0.0]], ring, [[0.0, -1.0, 0.0]]])
    r = slices + 1
    tris = [(0, 1 + j + 1, 1 + j) for j in range(slices)]  # the fan around the top pole
    for i in range(stacks - 2):
        for j in range(slices):
            a = 1 + i * r + j
            tris += [(a, a + 1, a + r), (a + r, a + 1, a + r + 1)]
    south = len(unit) - 1
    last = 1 + (stacks - 2) * r
    tris += [(south, last + j, last + j + 1) for j in range(slices)]
    return _pack("sphere", unit * radius, unit, tris)


def geosphere(radius: float, subdivisions: int) -> Mesh:
    # The icosahedron's 12 vertices (the golden-rectangle construction), radius 1.
    x, z = 0.525731, 0.850651
    p = np.array([(-x, 0, z), (x, 0, z), (-x, 0, -z), (x, 0, -z), (0, z, x), (0, z, -x),
                  (0, -z, x), (0, -z, -x), (z, x, 0), (-z, x, 0), (z, -x, 0), (-z, -x, 0)],
                 dtype=np.float64)
    t = np.array([(1, 4, 0), (4, 9, 0), (4, 5, 9), (8, 5, 4), (1, 8, 4), (1, 10, 8),
                  (10, 3, 8), (8, 3, 5), (3, 2, 5), (3, 7, 2), (3, 10, 7), (10, 6, 7),
                  (6, 11, 7), (6, 0, 11), (6, 1, 0), (10, 1, 6), (11, 0, 9), (2, 11, 9),
                  (5, 2, 9), (11, 2, 7)])
    for _ in range(min(subdivisions, MAX_SUBDIVISIONS)):
        p, _n, t = _subdivide(p, p, t)
    unit = p / np.linalg.norm(p, axis=1, keepdims=True)
    return _pack("geosphere", unit * radius, unit, t)


def cylinder(bottom_radius: float, top_radius: float, height: float, slices: int,
             stacks: int) -> Mesh:
    y = -0.5 * height + np.arange(stacks + 1) * (height / stacks)
    rad = bottom_radius + (top_radius - bottom_radius) * np.arange(stacks + 1) / stacks
    theta = np.arange(slices + 1) * (2.0 * math.pi / slices)
    c, s = np.cos(theta), np.sin(theta)
    pos = np.stack([rad[:, None] * c, np.broadcast_to(y[:, None], (stacks + 1, slices + 1)),
                    rad[:, None] * s], axis=-1).reshape(-1, 3)
    # Side normal = tangent (around) x bitangent (down the slant).
    dr = bottom_radius - top_radius
    tangent = np.stack([-s, np.zeros_like(s), c], axis=-1)
    bitangent = np.stack([dr * c, np.full_like(c, -height), dr * s], axis=-1)
    side_n = np.tile(np.cross(tangent, bitangent), (stacks + 1, 1))
    r = slices + 1
    tris = []
    for i in range(stacks):
        for j in range(slices):
            a = i * r + j
            tris += [(a, a + r, a + r + 1), (a, a + r + 1, a + 1)]
    positions, normals = [pos], [side_n]
    base = len(pos)
    for top in (True, False):
        cy, cr = (0.5 * height, top_radius) if top else (-0.5 * height, bottom_radius)
        ny = 1.0 if top else -1.0
        ring = np.stack([cr * c, np.full_like(c, cy), cr * s], axis=-1)
        positions += [ring, [[0.0, cy, 0.0]]]
        normals.append(np.tile([0.0, ny, 0.0], (slices + 2, 1)))
        centre = base + slices + 1
        for j in range(slices):
            a, b = base + j, base + j + 1
            tris.append((centre, b, a) if top else (centre, a, b))
        base += slices + 2
    return _pack("cylinder", np.concatenate(positions), np.concatenate(normals), tris)


BUILDERS = {"grid": grid, "box": box, "sphere": sphere, "geosphere": geosphere,
            "cylinder": cylinder}


def build(kind: str, params: dict) -> Mesh:
    """The mesh `kind` with `params` (missing ones take PARAMETERS' defaults)."""
    values = {**PARAMETERS[kind], **params}
    return BUILDERS[kind](**values)
