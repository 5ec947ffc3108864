"""Wavefront OBJ meshes for scene objects (`mesh = "obj"`, `file = "model.obj"`).

Stage: scene data (no GL, no shaders).  The file is parsed by trimesh's OBJ reader
(`trimesh.exchange.obj.load_obj`, the `obj` extra), which triangulates polygons, resolves
`v/vt/vn` index triples and splits vertices where a position meets different normals; this
module turns its output into the `Mesh` the renderers draw:

* every object and group of the file is one mesh (concatenated); polygons are fanned into
  triangles from their first corner (OBJ polygons are convex);
* OBJ is right-handed with counter-clockwise front faces (the format's convention, and
  OpenGL's); the scene is D3D's left-handed frame with clockwise front faces, so z is negated
  (positions and normals) and each triangle's winding reversed -- the model looks as it was
  authored, seen from the same side;
* normals come from the file when it gives one for every vertex, else they are the
  area-weighted average of the faces around each vertex (a smooth surface).

Invariants: as `meshes` promises for the built-in meshes -- (V, 3) float32 positions and
unit normals, (3T,) uint32 indices wound so that cross(v1 - v0, v2 - v0) points out of a
closed, consistently wound surface.  A file that cannot be read, or holds no triangle, is a
`ValueError` with the reason; the scene reader turns it into a diagnostic at the key.
"""

from __future__ import annotations

import numpy as np

from hlslc.reference.scene import Mesh


def load_obj(path: str) -> Mesh:
    try:
        from trimesh.exchange.obj import load_obj as read
    except ImportError:  # pragma: no cover - the extra is in the test extra
        raise ValueError("reading OBJ files needs trimesh (pip install 'hlslc[obj]')") from None
    try:
        with open(path, encoding="utf-8", errors="strict") as f:
            parsed = read(f, maintain_order=True)
    except OSError as exc:
        raise ValueError(f"cannot read {path}: {exc.strerror or exc}") from None
    except UnicodeDecodeError:
        raise ValueError(f"{path} is not a text OBJ file (not UTF-8)") from None
    except Exception as exc:  # trimesh raises plain exceptions on malformed files
        raise ValueError(f"{path}: not a valid OBJ file ({exc})") from None
    geometry = parsed.get("geometry", {}) if isinstance(parsed, dict) else {}
    positions, normals, triangles = [], [], []
    base = 0
    for part in geometry.values():
        v = np.asarray(part.get("vertices", ()), dtype=np.float64).reshape(-1, 3)
        t = _triangles(part.get("faces"))
        if not len(t):
            continue
        n = part.get("vertex_normals")
        n = None if n is None else np.asarray(n, dtype=np.float64).reshape(-1, 3)
        if n is None or len(n) != len(v) or not np.all(np.isfinite(n)) or \
                np.any(np.linalg.norm(n, axis=1) == 0):
            n = _smooth_normals(v, t)
        positions.append(v)
        normals.append(n)
        triangles.append(t + base)
        base += len(v)
    if not triangles:
        raise ValueError(f"{path}: no faces (an OBJ mesh needs at least one 'f' line)")
    p = np.concatenate(positions)
    n = np.concatenate(normals)
    t = np.concatenate(triangles)
    if not np.all(np.isfinite(p)):
        raise ValueError(f"{path}: a vertex position is not a finite number")
    p[:, 2] *= -1.0  # right-handed -> left-handed
    n[:, 2] *= -1.0
    t = t[:, ::-1]  # the mirror turned cross(v1 - v0, v2 - v0) inward; reversing turns it out
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    return Mesh("obj", p.astype(np.float32), n.astype(np.float32),
                np.ascontiguousarray(t, dtype=np.uint32).reshape(-1), np.eye(4))


def _triangles(faces) -> np.ndarray:
    """(T, 3) triangles from the reader's faces: (F, 3), or (F, k) when every face of a part
    has k corners (quads), fanned from the first corner as OBJ polygons are convex."""
    f = np.asarray(faces if faces is not None else (), dtype=np.int64)
    if f.size == 0:
        return np.zeros((0, 3), np.int64)
    if f.ndim != 2 or f.shape[1] < 3:
        raise ValueError(f"unexpected face array of shape {f.shape}")
    return np.concatenate([f[:, [0, i, i + 1]] for i in range(1, f.shape[1] - 1)])


def _smooth_normals(v: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Area-weighted vertex normals (the face cross products summed per vertex); a vertex on
    no face, or on faces that cancel, gets +y."""
    face = np.cross(v[t[:, 1]] - v[t[:, 0]], v[t[:, 2]] - v[t[:, 0]])
    out = np.zeros_like(v)
    for k in range(3):
        np.add.at(out, t[:, k], face)
    zero = np.linalg.norm(out, axis=1) == 0
    out[zero] = (0.0, 1.0, 0.0)
    return out
