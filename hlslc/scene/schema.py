"""Scene files: TOML in, a checked `Scene` out (docs/scenes.md is the schema's reference).

Stage: scene data.  `load_scene(path)` reads a file, `parse_scene(text, path)` a string.  The
document has the tables `[scene]` (name, ambient, fps), `[camera]`, `[[lights]]`,
`[materials.NAME]`, `[[objects]]` and `[[animations]]`; every key is checked (type, shape,
range, names that must exist) and an error points at the key's line and column as
`FILE:LINE:COL: error: ...` through the one diagnostic type, so the command exits 1.

Invariants: a returned Scene is valid for the shaders of reference/: lights are ordered
[directional..., point..., spot...] as gLights expects, at most 16 in all and at most 3
directional (Default.hlsl's shadowFactor is a float3); directions are unit length; every
object's material exists.  Values are float64; `Scene.at(t)` returns the scene with its
animations applied at time t, sharing the meshes.
"""

from __future__ import annotations

import copy
import math
import os
from dataclasses import dataclass, field

import numpy as np

from hlslc.reference.scene import DEFAULT_LIGHT, Camera, Mesh, look_at_lh, perspective_fov_lh
from hlslc.scene import meshes
from hlslc.scene.locate import KeyedReader, kind_of, load_toml, read_text

MAX_LIGHTS = 16
MAX_DIR_LIGHTS = 3
KINDS = ("directional", "point", "spot")

# TOML key -> the Light field of LightingUtil.hlsl it fills, with its shape.
LIGHT_FIELDS = {"strength": ("Strength", 3), "falloff_start": ("FalloffStart", 0),
                "direction": ("Direction", 3), "falloff_end": ("FalloffEnd", 0),
                "position": ("Position", 3), "spot_power": ("SpotPower", 0)}
MATERIAL_FIELDS = {"diffuse_albedo": 4, "fresnel_r0": 3, "roughness": 0}
TRANSFORM_FIELDS = {"scale": 3, "rotate": 3, "translate": 3}  # rotate: degrees about x, y, z


@dataclass
class Light:
    kind: str  # directional | point | spot
    values: dict  # the six Light fields by their HLSL names (float64)
    name: str = ""

    def hlsl(self) -> dict:
        return {k: np.asarray(v, dtype=np.float64) for k, v in self.values.items()}


@dataclass
class Material:
    name: str
    diffuse_albedo: np.ndarray
    fresnel_r0: np.ndarray
    roughness: float
    transform: dict = field(default_factory=dict)  # texture transform (gMatTransform)

    def cb(self) -> dict:
        """cbMaterial values, keyed by Common.hlsli's member names."""
        return {"gDiffuseAlbedo": self.diffuse_albedo, "gFresnelR0": self.fresnel_r0,
                "gRoughness": np.float64(self.roughness),
                "gMatTransform": compose(self.transform)}


@dataclass
class Object:
    name: str
    mesh: Mesh
    material: str
    transform: dict  # scale / rotate / translate, composed as S * R * T (row vectors)
    tex_transform: dict = field(default_factory=dict)

    @property
    def world(self) -> np.ndarray:
        return compose(self.transform)

    def cb(self) -> dict:
        """cbPerObject values for Default.hlsl / PerVertex.hlsl (and NormalTransform.hlsl)."""
        world = self.world
        linear = world.copy()
        linear[3, :3] = 0.0
        return {"gWorld": world, "gWorldInvTranspose": np.linalg.inv(linear).T}


@dataclass
class Animation:
    target: tuple  # ('lights', 2, 'Position') / ('objects', 'name', 'translate') / ...
    times: np.ndarray
    values: np.ndarray  # (K, ...) keyframe values
    loop: bool = True
    text: str = ""

    def sample(self, t: float) -> np.ndarray:
        times = self.times
        if self.loop and times[-1] > times[0]:
            t = times[0] + math.fmod(t - times[0], times[-1] - times[0])
        k = int(np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 1))
        if k == len(times) - 1 or t <= times[0]:
            return self.values[0 if t <= times[0] else -1].copy()
        w = (t - times[k]) / (times[k + 1] - times[k])
        return (1.0 - w) * self.values[k] + w * self.values[k + 1]


@dataclass
class Scene:
    path: str
    name: str
    camera: Camera
    ambient: np.ndarray
    lights: list[Light]
    materials: dict[str, Material]
    objects: list[Object]
    animations: list[Animation] = field(default_factory=list)
    fps: float = 30.0

    @property
    def counts(self) -> tuple[int, int, int]:
        return tuple(sum(1 for x in self.lights if x.kind == k) for k in KINDS)

    def animated(self) -> set[tuple]:
        """Paths whose values change over time (what specialization must not fold)."""
        return {a.target for a in self.animations}

    def at(self, t: float) -> Scene:
        if not self.animations:
            return self
        s = copy.copy(self)
        s.lights = [Light(x.kind, dict(x.values), x.name) for x in self.lights]
        s.materials = {k: copy.copy(m) for k, m in self.materials.items()}
        s.objects = [copy.copy(o) for o in self.objects]
        for o in s.objects:
            o.transform = dict(o.transform)
        cam = dict(eye=self.camera.eye, target=self.camera.target)
        for a in self.animations:
            value = a.sample(t)
            kind, key, fld = a.target
            if kind == "lights":
                s.lights[key].values[fld] = value
            elif kind == "materials":
                setattr(s.materials[key], fld, value if value.ndim else float(value))
            elif kind == "objects":
                obj = next(o for o in s.objects if o.name == key)
                obj.transform[fld] = value
            else:
                cam[fld] = tuple(value)
        s.camera = Camera(**{**self.camera.__dict__, **cam})
        return s

    def cb_pass(self, width: int, height: int, total_time: float = 0.0,
                delta_time: float = 0.0) -> dict:
        """cbPass values (Common.hlsli's member names) for a width x height target."""
        c = self.camera
        view = look_at_lh(c.eye, c.target, c.up)
        proj = perspective_fov_lh(c.fov_y, width / height, c.near, c.far)
        vp = view @ proj
        lights = [x.hlsl() for x in self.lights]
        lights += [dict(DEFAULT_LIGHT) for _ in range(MAX_LIGHTS - len(lights))]
        return {"gView": view, "gInvView": np.linalg.inv(view), "gProj": proj,
                "gInvProj": np.linalg.inv(proj), "gViewProj": vp,
                "gInvViewProj": np.linalg.inv(vp), "gEyePosW": np.asarray(c.eye, np.float64),
                "cbPerObjectPad1": np.float64(0.0),
                "gRenderTargetSize": np.array([width, height], np.float64),
                "gInvRenderTargetSize": np.array([1.0 / width, 1.0 / height]),
                "gNearZ": np.float64(c.near), "gFarZ": np.float64(c.far),
                "gTotalTime": np.float64(total_time), "gDeltaTime": np.float64(delta_time),
                "gAmbientLight": self.ambient, "gLights": lights}


def compose(t: dict) -> np.ndarray:
    """Scale, then rotate (x, then y, then z, in degrees), then translate: M = S R T."""
    m = np.diag([*np.asarray(t.get("scale", (1.0, 1.0, 1.0)), np.float64), 1.0])
    rx, ry, rz = np.radians(np.asarray(t.get("rotate", (0.0, 0.0, 0.0)), np.float64))
    for axis, a in ((0, rx), (1, ry), (2, rz)):
        if a:
            r = np.eye(4)
            i, j = [(1, 2), (2, 0), (0, 1)][axis]
            # Row-vector rotation by a about `axis` (left-handed, as XMMatrixRotationX/Y/Z).
            r[i, i], r[i, j], r[j, i], r[j, j] = math.cos(a), math.sin(a), -math.sin(a), \
                math.cos(a)
            m = m @ r
    m[3, :3] += np.asarray(t.get("translate", (0.0, 0.0, 0.0)), np.float64)
    return m


# --- reading --------------------------------------------------------------------------------


class _Reader(KeyedReader):
    """Checks the parsed document; every error points at the key it is about."""

    def keys(self, table: dict, where: tuple, allowed) -> None:
        for k in table:
            if k not in allowed:
                raise self.error(where + (k,), f"unknown key '{k}' here (expected one of: "
                                 f"{', '.join(allowed)})")

    def number(self, value, where: tuple, *, lo=None, hi=None, integer=False):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or \
                (integer and not isinstance(value, int)):
            want = "an integer" if integer else "a number"
            raise self.error(where, f"'{where[-1]}' must be {want}, not {kind_of(value)}")
        if not math.isfinite(value):
            raise self.error(where, f"'{where[-1]}' must be finite")
        if (lo is not None and value < lo) or (hi is not None and value > hi):
            rng = f"[{lo if lo is not None else '-inf'}, {hi if hi is not None else 'inf'}]"
            raise self.error(where, f"'{where[-1]}' = {value} is outside {rng}")
        return value

    def vector(self, value, where: tuple, n: int, *, alt: int | None = None) -> np.ndarray:
        if n == 0:
            return np.float64(self.number(value, where))
        sizes = (n,) if alt is None else (n, alt)
        if not isinstance(value, list) or len(value) not in sizes:
            want = " or ".join(f"{s} numbers" for s in sizes)
            raise self.error(where, f"'{where[-1]}' must be a list of {want}, not "
                             f"{kind_of(value)}")
        return np.array([self.number(v, where) for v in value], dtype=np.float64)

    def table(self, doc: dict, key: str, where: tuple = ()) -> dict:
        value = doc.get(key, {})
        if not isinstance(value, dict):
            raise self.error(where + (key,), f"'{key}' must be a table")
        return value

    def array(self, doc: dict, key: str) -> list:
        value = doc.get(key, [])
        if not isinstance(value, list) or not all(isinstance(v, dict) for v in value):
            raise self.error((key,), f"'{key}' must be an array of tables ([[{key}]])")
        return value

    # -- sections --

    def read(self, doc: dict) -> Scene:
        self.keys(doc, (), ("scene", "camera", "lights", "materials", "objects", "animations"))
        head = self.table(doc, "scene")
        self.keys(head, ("scene",), ("name", "ambient", "fps"))
        name = head.get("name", self.path)
        if not isinstance(name, str):
            raise self.error(("scene", "name"), "'name' must be a string")
        ambient = self.vector(head.get("ambient", [0.25, 0.25, 0.35, 1.0]),
                              ("scene", "ambient"), 4)
        fps = self.number(head.get("fps", 30.0), ("scene", "fps"), lo=1e-3)
        camera = self.camera(self.table(doc, "camera"))
        lights = [self.light(x, ("lights", i)) for i, x in enumerate(self.array(doc, "lights"))]
        self.check_lights(lights)
        lights = [x for k in KINDS for x in lights if x.kind == k]  # gLights' order
        mats = self.table(doc, "materials")
        materials = {k: self.material(k, v) for k, v in mats.items()}
        objects = []
        for i, o in enumerate(self.array(doc, "objects")):
            objects += self.objects(o, i, materials)
        if not objects:
            raise self.error(("objects",), "the scene has no objects ([[objects]])")
        scene = Scene(self.path, name, camera, ambient, lights, materials, objects, fps=fps)
        scene.animations = [self.animation(a, i, scene)
                            for i, a in enumerate(self.array(doc, "animations"))]
        return scene

    def camera(self, c: dict) -> Camera:
        w = ("camera",)
        self.keys(c, w, ("eye", "target", "up", "fov_y", "near", "far"))
        d = Camera()
        eye = self.vector(c.get("eye", list(d.eye)), w + ("eye",), 3)
        target = self.vector(c.get("target", list(d.target)), w + ("target",), 3)
        up = self.vector(c.get("up", list(d.up)), w + ("up",), 3)
        if np.linalg.norm(np.cross(up, target - eye)) < 1e-9:
            raise self.error(w + ("up",), "'up' must not be parallel to target - eye")
        fov = self.number(c.get("fov_y", math.degrees(d.fov_y)), w + ("fov_y",), lo=1, hi=179)
        near = self.number(c.get("near", d.near), w + ("near",), lo=1e-6)
        far = self.number(c.get("far", d.far), w + ("far",), lo=1e-6)
        if far <= near:
            raise self.error(w + ("far",), f"'far' ({far}) must be beyond 'near' ({near})")
        return Camera(tuple(eye), tuple(target), tuple(up), math.radians(fov), near, far)

    def light(self, x: dict, w: tuple) -> Light:
        self.keys(x, w, ("type", "name", *LIGHT_FIELDS))
        kind = x.get("type")
        if kind not in KINDS:
            raise self.error(w + ("type",), f"light 'type' must be one of {', '.join(KINDS)}"
                             f" (got {kind!r})")
        values = {k: np.array(v, dtype=np.float64) for k, v in DEFAULT_LIGHT.items()}
        for key, (hlsl, n) in LIGHT_FIELDS.items():
            if key in x:
                values[hlsl] = self.vector(x[key], w + (key,), n)
        if kind != "point":
            d = values["Direction"]
            if np.linalg.norm(d) == 0.0:
                raise self.error(w + ("direction",), f"a {kind} light needs a nonzero "
                                 "'direction'")
            values["Direction"] = d / np.linalg.norm(d)
        if kind != "directional":
            if values["FalloffStart"] < 0 or values["FalloffEnd"] < values["FalloffStart"]:
                raise self.error(w + ("falloff_end",), "need 0 <= falloff_start <= "
                                 f"falloff_end (got {values['FalloffStart']}, "
                                 f"{values['FalloffEnd']})")
        if np.any(values["Strength"] < 0):
            raise self.error(w + ("strength",), "'strength' must not be negative")
        name = x.get("name", f"{kind}{w[1]}")
        return Light(kind, values, str(name))

    def check_lights(self, lights: list[Light]) -> None:
        if len(lights) > MAX_LIGHTS:
            raise self.error(("lights", MAX_LIGHTS), f"at most {MAX_LIGHTS} lights "
                             f"(MaxLights in LightingUtil.hlsl); this scene has {len(lights)}")
        dirs = [i for i, x in enumerate(lights) if x.kind == "directional"]
        if len(dirs) > MAX_DIR_LIGHTS:
            raise self.error(("lights", dirs[MAX_DIR_LIGHTS]), f"at most {MAX_DIR_LIGHTS} "
                             "directional lights (Default.hlsl's shadowFactor is a float3)")

    def material(self, name: str, m) -> Material:
        w = ("materials", name)
        if not isinstance(m, dict):
            raise self.error(w, f"material '{name}' must be a table")
        self.keys(m, w, (*MATERIAL_FIELDS, "transform"))
        albedo = self.vector(m.get("diffuse_albedo", [1.0, 1.0, 1.0, 1.0]),
                             w + ("diffuse_albedo",), 4, alt=3)
        if len(albedo) == 3:
            albedo = np.append(albedo, 1.0)
        r0 = self.vector(m.get("fresnel_r0", [0.01, 0.01, 0.01]), w + ("fresnel_r0",), 3)
        if np.any((r0 < 0) | (r0 > 1)):
            raise self.error(w + ("fresnel_r0",), "'fresnel_r0' must be in [0, 1]")
        rough = self.number(m.get("roughness", 0.25), w + ("roughness",), lo=0.0, hi=1.0)
        return Material(name, albedo, r0, float(rough),
                        self.transform(m.get("transform", {}), w + ("transform",)))

    def transform(self, t, w: tuple) -> dict:
        if not isinstance(t, dict):
            raise self.error(w, f"'{w[-1]}' must be a table of scale, rotate, translate")
        self.keys(t, w, tuple(TRANSFORM_FIELDS))
        out = {}
        for k in TRANSFORM_FIELDS:
            if k in t:
                v = t[k]
                if k == "scale" and not isinstance(v, list):  # a uniform scale
                    v = [self.number(v, w + (k,))] * 3
                out[k] = self.vector(v, w + (k,), 3)
        return out

    def objects(self, o: dict, i: int, materials: dict) -> list[Object]:
        w = ("objects", i)
        self.keys(o, w, ("name", "mesh", "params", "material", "transform", "tex_transform",
                         "repeat", "file"))
        kind = o.get("mesh")
        if kind not in meshes.BUILDERS and kind != "obj":
            raise self.error(w + ("mesh",), f"'mesh' must be one of "
                             f"{', '.join(meshes.BUILDERS)} or obj (got {kind!r})")
        if (kind == "obj") != ("file" in o):
            raise self.error(w + ("mesh",), "an OBJ mesh needs 'file' (and only an obj mesh "
                             "takes one)")
        params = self.table(o, "params", w)
        defaults = meshes.PARAMETERS.get(kind, {})
        self.keys(params, w + ("params",), tuple(defaults))
        clean = {}
        for k, v in params.items():
            integer = isinstance(defaults[k], int)
            clean[k] = self.number(v, w + ("params", k), integer=integer,
                                   lo=meshes.MINIMA.get(k, 1e-9) if integer else 1e-9,
                                   hi=meshes.MAX_SUBDIVISIONS if k == "subdivisions" else
                                   (512 if integer else None))
        if kind == "cylinder" and "top_radius" in params:  # a cone's apex is legal
            clean["top_radius"] = self.number(params["top_radius"],
                                              w + ("params", "top_radius"), lo=0.0)
        mat = o.get("material")
        if mat not in materials:
            raise self.error(w + ("material",), f"unknown material {mat!r} (defined: "
                             f"{', '.join(materials) or 'none'})")
        mesh = self.obj_mesh(o["file"], w + ("file",)) if kind == "obj" else \
            meshes.build(kind, clean)
        transform = self.transform(o.get("transform", {}), w + ("transform",))
        tex = self.transform(o.get("tex_transform", {}), w + ("tex_transform",))
        name = str(o.get("name", f"{kind}{i}"))
        rep = self.table(o, "repeat", w)
        self.keys(rep, w + ("repeat",), ("count", "offset"))
        count = self.number(rep.get("count", 1), w + ("repeat", "count"), lo=1, hi=1024,
                            integer=True)
        offset = self.vector(rep.get("offset", [0.0, 0.0, 0.0]), w + ("repeat", "offset"), 3)
        out = []
        for k in range(count):
            t = dict(transform)
            t["translate"] = t.get("translate", np.zeros(3)) + k * offset
            out.append(Object(name if count == 1 else f"{name}{k}", mesh, mat, t, tex))
        return out

    def obj_mesh(self, file, w: tuple):
        """The mesh of an OBJ file, its path relative to the scene file's folder."""
        from hlslc.scene.obj import load_obj

        if not isinstance(file, str) or not file:
            raise self.error(w, "'file' must be the path of an .obj file")
        base = os.path.dirname(self.path) if os.path.isfile(self.path) else "."
        path = os.path.join(base, os.path.expanduser(file))
        try:
            return load_obj(path)
        except ValueError as exc:
            raise self.error(w, str(exc)) from None

    def animation(self, a: dict, i: int, scene: Scene) -> Animation:
        w = ("animations", i)
        self.keys(a, w, ("target", "times", "values", "loop"))
        text = a.get("target")
        target, shape = self.target(text, w + ("target",), scene)
        times = a.get("times")
        if not isinstance(times, list) or len(times) < 2:
            raise self.error(w + ("times",), "'times' must list at least 2 keyframe times")
        times = np.array([self.number(t, w + ("times",)) for t in times])
        if np.any(np.diff(times) <= 0):
            raise self.error(w + ("times",), "'times' must increase strictly")
        values = a.get("values")
        if not isinstance(values, list) or len(values) != len(times):
            raise self.error(w + ("values",), f"'values' must have one value per time "
                             f"({len(times)})")
        vals = np.array([self.vector(v, w + ("values",), shape) for v in values])
        loop = a.get("loop", True)
        if not isinstance(loop, bool):
            raise self.error(w + ("loop",), "'loop' must be true or false")
        return Animation(target, times, vals, loop, text)

    def target(self, text, w: tuple, scene: Scene) -> tuple[tuple, int]:
        """'lights.NAME.FIELD', 'materials.NAME.FIELD', 'objects.NAME.FIELD', 'camera.eye'."""
        parts = text.split(".") if isinstance(text, str) else []
        if len(parts) == 2 and parts[0] == "camera" and parts[1] in ("eye", "target"):
            return ("camera", None, parts[1]), 3
        if len(parts) == 3:
            kind, name, fld = parts
            if kind == "lights":
                idx = next((k for k, x in enumerate(scene.lights) if x.name == name), None)
                if idx is not None and fld in LIGHT_FIELDS:
                    hlsl, n = LIGHT_FIELDS[fld]
                    return ("lights", idx, hlsl), n
            if kind == "materials" and name in scene.materials and fld in MATERIAL_FIELDS:
                return ("materials", name, fld), MATERIAL_FIELDS[fld]
            if kind == "objects" and fld in TRANSFORM_FIELDS and \
                    any(o.name == name for o in scene.objects):
                return ("objects", name, fld), 3
        raise self.error(w, f"animation target {text!r} names nothing animatable (expected "
                         "lights.NAME.FIELD, materials.NAME.FIELD, objects.NAME.scale|rotate|"
                         "translate or camera.eye|target)")


def parse_scene(text: str, path: str = "<scene>") -> Scene:
    reader = _Reader(text, path)
    return reader.read(load_toml(text, reader.file))


def load_scene(path: str) -> Scene:
    return parse_scene(read_text(path, "scene"), path)
