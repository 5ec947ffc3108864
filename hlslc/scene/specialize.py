"""Specialization: from a scene, what the shader must compute -- and what it need not.

Stage: scene -> compile plan (before the passes).  `plan(scene)` decides:

* the NUM_DIR_LIGHTS / NUM_POINT_LIGHTS / NUM_SPOT_LIGHTS defines: the scene's own counts,
  after dropping lights that cannot contribute (zero strength at every time, a spot light
  whose SpotPower makes its cone vanish in float32, and -- objects not moving -- a static
  point or spot light out of range of every object's bounding sphere, or a spot whose cone
  covers none of them; see `_reaches_nothing`);
* the constants folded into the pixel shader by `hlslc.passes.pipeline.specialize`: cbPass
  members the scene never changes (ambient light, eye position, each static light of
  gLights) and, per draw, the material's values when that material is not animated (so each
  material gets its own folded program);
* the culling plan: on NumPy, point and spot lights are evaluated only on the pixels within
  range (see render.py); on GL, `draw_slots` gives each draw only the local lights that can
  reach its object's bounding sphere.

`plan(scene, generic=True)` is the uber-shader the issue compares against: 3 directional +
6 point + 7 spot = 16 light slots whatever the scene holds, unused slots zero-strength,
nothing folded, nothing culled.  Both plans render the same image within the tolerance in
docs/scenes.md; `Plan.explain()` lists what the specialized plan removed.

Invariants: `Plan.slots` is in gLights order ([directional..., point..., spot...]) and
matches the counts in `defines`; a dropped light contributes exactly 0 in the generic shader.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field

import numpy as np

from hlslc.scene.schema import KINDS, Light, Scene

GENERIC_COUNTS = (3, 6, 7)  # 16 slots: MaxLights, with LightingUtil's 3-directional limit
FOLDABLE_PASS = ("gAmbientLight", "gEyePosW")
MATERIAL_MEMBERS = ("gDiffuseAlbedo", "gFresnelR0", "gRoughness")


def defines_for(counts: tuple[int, int, int]) -> dict[str, str]:
    """The -D values LightingUtil.hlsl reads for (directional, point, spot) light counts."""
    return {"NUM_DIR_LIGHTS": str(counts[0]), "NUM_POINT_LIGHTS": str(counts[1]),
            "NUM_SPOT_LIGHTS": str(counts[2])}


@dataclass
class Plan:
    generic: bool
    counts: tuple[int, int, int]
    slots: list[tuple[str, int | None]]  # gLights entries: (kind, index in scene.lights | None)
    pass_constants: dict = field(default_factory=dict)  # cbPass member -> folded value
    material_constants: dict = field(default_factory=dict)  # material -> {member: value}
    cull: bool = False  # NumPy: evaluate local lights only where in range
    removed: list[str] = field(default_factory=list)

    @property
    def defines(self) -> dict[str, str]:
        return defines_for(self.counts)

    def lights(self, state: Scene) -> list[Light]:
        """gLights for the scene at one time (`state = scene.at(t)`), padded as planned."""
        return [state.lights[i] if i is not None else Light(kind, unused_light(kind), "unused")
                for kind, i in self.slots]

    def scene(self, state: Scene) -> Scene:
        """`state` with its light list replaced by the plan's."""
        s = copy.copy(state)
        s.lights = self.lights(state)
        return s

    def explain(self) -> str:
        d, p, s = self.counts
        head = ("generic (uber-shader): " if self.generic else "specialized: ") + \
            f"NUM_DIR_LIGHTS={d} NUM_POINT_LIGHTS={p} NUM_SPOT_LIGHTS={s}"
        lines = [head]
        lines += [f"  removed: {r}" for r in self.removed]
        if self.pass_constants:
            names = [k for k in self.pass_constants if k != "gLights"]
            lights = self.pass_constants.get("gLights") or []
            static = sum(1 for x in lights if x is not None)
            if static:
                names.append(f"gLights ({static} of {len(lights)} lights static: light loops "
                             "unrolled, calls inlined, their values folded)")
            lines.append(f"  folded per pass (GL and NumPy): {', '.join(names)}")
        for name, values in self.material_constants.items():
            lines.append(f"  folded per draw, one program per material (GL and NumPy; material "
                         f"{name}): {', '.join(values)}")
        if self.cull:
            lines.append("  culled per pixel (NumPy): each point/spot light evaluated only on "
                         "the pixels within its FalloffEnd (and a spot's cone), gathered")
        return "\n".join(lines)


def bounds(scene: Scene) -> list[tuple[str, np.ndarray, float, np.ndarray]] | None:
    """(name, centre, radius, world-space vertices) of each object, or None when an object
    moves (its place is not one place).  Every pixel an object covers shades a point of one
    of its triangles, inside the convex hull of its vertices, so inside the sphere (centre:
    the middle of the vertices' bounding box) and on the same side of any plane as some
    vertex."""
    if any(a.target[0] == "objects" for a in scene.animations):
        return None
    out = []
    for o in scene.objects:
        p = np.c_[o.mesh.positions.astype(np.float64), np.ones(len(o.mesh.positions))]
        w = (p @ o.world)[:, :3]
        c = 0.5 * (w.min(0) + w.max(0))
        out.append((o.name, c, float(np.sqrt(((w - c) ** 2).sum(1).max())), w))
    return out


# Slack for float32 rounding in the shader's own distance and angle (relative): a light is
# removed only when it misses every object by more than this.
_SLACK = 1e-4


def _reaches_nothing(light: Light, spheres) -> str | None:
    """Why a static point/spot light lights none of the objects' spheres, or None.

    Range: the shader returns 0 where `length(P - p) > FalloffEnd`; that holds on the whole
    sphere when the centre's distance minus the radius exceeds FalloffEnd.  Cone: the spot
    factor is `max(dot(-L, D), 0) ^ SpotPower` with L the unit vector from the light to the
    point; over a sphere seen at angle `a` off the axis with angular radius `b`, the largest
    cosine is cos(max(a - b, 0)), and once that is <= 0, or its SpotPower-th power is below
    float32's least normal (D3D flushes it to 0), the light adds exactly 0 (SpotPower > 0).
    A spot facing away from every vertex of every object (a plane test, exact on the hull)
    covers nothing either."""
    v = light.values
    pos = np.asarray(v["Position"], np.float64)
    end = float(v["FalloffEnd"])
    dist = [float(np.linalg.norm(c - pos)) - r for _n, c, r, _w in spheres]
    if all(d > end * (1 + _SLACK) + _SLACK for d in dist):
        near = min(dist)
        return f"light '{light.name}' ({light.kind}): out of range of every object " \
            f"(nearest bounding sphere {near:.3g} away, FalloffEnd {end:g})"
    if light.kind != "spot" or not float(v["SpotPower"]) > 0:
        return None
    axis = np.asarray(v["Direction"], np.float64)
    axis = axis / np.linalg.norm(axis)
    power = float(v["SpotPower"])
    # Behind the light's plane: dot(P - p, D) is linear in P, so its largest value over an
    # object's convex hull is at a vertex; at most 0 everywhere means max(dot(-L, D), 0) is 0.
    if all(float(((w - pos) @ axis).max()) < -_SLACK for _n, _c, _r, w in spheres):
        return f"light '{light.name}' (spot): its cone covers no object " \
            "(every object lies behind it)"
    for _n, c, r, _w in spheres:
        to = c - pos
        d = float(np.linalg.norm(to))
        if d <= r * (1 + _SLACK):
            return None  # the light is inside (or on) this sphere: every direction is lit
        a = float(np.arccos(np.clip(np.dot(to / d, axis), -1.0, 1.0)))
        b = float(np.arcsin(r / d))
        cos_max = float(np.cos(max(a - b - _SLACK, 0.0)))
        if cos_max > 0 and cos_max ** power >= float(np.finfo(np.float32).tiny):
            return None
    return f"light '{light.name}' (spot): its cone covers no object " \
        f"(SpotPower {power:g}, every bounding sphere outside it)"


def _never_lights(scene: Scene, index: int, light: Light, spheres) -> str | None:
    """Why light `index` contributes nothing at any time (None if it may contribute)."""
    animated = {a.target[2] for a in scene.animations
                if a.target[0] == "lights" and a.target[1] == index}
    if "Strength" not in animated and not np.any(light.values["Strength"] > 0):
        return f"light '{light.name}' ({light.kind}): zero strength"
    if light.kind == "spot" and "SpotPower" not in animated:
        # max(cos, 0)^s with cos <= 1: float32 flushes it to 0 for every angle off the axis
        # once s is huge; the axis itself is a set of measure zero in the image.
        if light.values["SpotPower"] > 1e6:
            return f"light '{light.name}' (spot): SpotPower {light.values['SpotPower']:g} " \
                "leaves no cone"
    if light.kind != "directional" and "FalloffEnd" not in animated and \
            light.values["FalloffEnd"] <= 0.0:
        return f"light '{light.name}' ({light.kind}): FalloffEnd 0 reaches nothing"
    if light.kind != "directional" and spheres is not None and not animated:
        return _reaches_nothing(light, spheres)
    return None


def unused_light(kind: str) -> dict:
    """An unused gLights slot: zero strength, but in range everywhere (far below the scene),
    so the generic shader does the slot's whole computation as one that does not know the
    scene must; its contribution is exactly 0."""
    return {"Strength": np.zeros(3), "FalloffStart": np.float64(0.0),
            "Direction": np.array([0.0, -1.0, 0.0]), "FalloffEnd": np.float64(1e30),
            "Position": np.array([0.0, -1000.0, 0.0]), "SpotPower": np.float64(1.0)}


def plan(scene: Scene, generic: bool = False) -> Plan:
    if generic:
        slots: list[tuple[str, int | None]] = []
        for kind, n in zip(KINDS, GENERIC_COUNTS, strict=True):
            mine = [i for i, x in enumerate(scene.lights) if x.kind == kind]
            if len(mine) > n:
                raise ValueError(f"the generic shader has {n} {kind} slots; the scene "
                                 f"has {len(mine)} {kind} lights")
            slots += [(kind, i) for i in mine] + [(kind, None)] * (n - len(mine))
        return Plan(True, GENERIC_COUNTS, slots)
    removed, kept = [], []
    spheres = bounds(scene)
    for i, x in enumerate(scene.lights):
        why = _never_lights(scene, i, x, spheres)
        if why is None:
            kept.append((x.kind, i))
        else:
            removed.append(why)
    counts = tuple(sum(1 for k2, _ in kept if k2 == k) for k in KINDS)
    d, p, s = counts
    g = GENERIC_COUNTS
    removed.insert(0, f"{g[0] - d} directional, {g[1] - p} point, {g[2] - s} spot light slots "
                   "of the 16-light uber-shader")
    animated = scene.animated()
    pass_constants = {}
    if not any(a[0] == "camera" and a[2] == "eye" for a in animated):
        pass_constants["gEyePosW"] = np.asarray(scene.camera.eye, np.float64)
    pass_constants["gAmbientLight"] = scene.ambient
    # Static lights fold into the shader (per slot; a light with an animated field stays a
    # uniform): the unrolled light loop then reads each light's values as constants.
    moving = {a[1] for a in animated if a[0] == "lights"}
    pass_constants["gLights"] = [None if i in moving else scene.lights[i].hlsl()
                                 for _kind, i in kept]
    material_constants = {}
    for name, m in scene.materials.items():
        if not any(a[0] == "materials" and a[1] == name for a in animated):
            cb = m.cb()
            material_constants[name] = {k: cb[k] for k in MATERIAL_MEMBERS}
    return Plan(False, counts, kept, pass_constants, material_constants, cull=(p + s) > 0,
                removed=removed)



def draw_slots(scene: Scene, p: Plan) -> list[tuple[int, ...]] | None:
    """Per object, the gLights slots (indices into `p.slots`) that may light it: GL's
    per-draw light culling.  A point or spot light that reaches none of the object's
    bounding sphere (`_reaches_nothing` on that one sphere: out of range, or a cone that
    covers none of it) adds exactly 0 to its pixels, so that draw's program leaves it out.
    The directional lights stay, and so does every slot up to the last animated one (its
    values are a uniform read at its index in cbPass, which must not move).  None when
    nothing can be culled: the generic plan, no local lights, or moving objects."""
    if p.generic or not p.cull:
        return None
    spheres = bounds(scene)
    if spheres is None:
        return None
    state = p.scene(scene)
    folded = p.pass_constants.get("gLights") or [None] * len(p.slots)
    fixed = max([i + 1 for i, x in enumerate(folded) if x is None] + [p.counts[0]])
    out = []
    for sphere in spheres:
        out.append(tuple(i for i, light in enumerate(state.lights)
                         if i < fixed or _reaches_nothing(light, [sphere]) is None))
    return out


TILES = 4  # GL screen tiles per axis for the large draws (`draw_tiles`)


def screen_rect(lo, hi, view_proj: np.ndarray, w: int, h: int, near: float):
    """(x0, x1, y0, y1), pixel columns and rows (row 0 at the top, ends exclusive) that the
    part of the box [lo, hi] (world space) in front of the near plane may cover, one pixel of
    margin: the box cut by the plane clip.w = near (the rasterizer draws nothing nearer) is
    convex, its vertices are the corners in front and the points where the box's edges
    cross the plane, and a perspective projection maps it onto the hull of their images.
    (0, 0, 0, 0) when all of it lies behind the plane."""
    lo, hi = np.asarray(lo, np.float64), np.asarray(hi, np.float64)
    corners = np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                        for z in (lo[2], hi[2])])
    clip = corners @ view_proj
    points = [c for c in clip if c[3] >= near]
    for i in range(8):
        for bit in (1, 2, 4):  # the box's 12 edges: corners whose indices differ in one bit
            j = i | bit
            if j == i:
                continue
            a, b = clip[i], clip[j]
            if (a[3] - near) * (b[3] - near) < 0:
                points.append(a + (b - a) * ((near - a[3]) / (b[3] - a[3])))
    if not points:
        return (0, 0, 0, 0)
    pts = np.array(points)
    cols = (pts[:, 0] / pts[:, 3] + 1.0) * 0.5 * w
    rows = (1.0 - pts[:, 1] / pts[:, 3]) * 0.5 * h
    x0, x1 = max(int(np.floor(cols.min())) - 1, 0), min(int(np.ceil(cols.max())) + 1, w)
    y0, y1 = max(int(np.floor(rows.min())) - 1, 0), min(int(np.ceil(rows.max())) + 1, h)
    return (x0, max(x1, x0), y0, max(y1, y0))


def draw_tiles(scene: Scene, p: Plan, size: tuple[int, int], slots):
    """GL's per-tile light culling, for the draws that cover much of the image (a quarter of
    it or more: the floor): per object None (drawn whole) or a list of (scissor, slots) --
    the object drawn once per screen tile (TILES x TILES) it may cover, scissored to the
    tile (GL window coordinates), with only the lights of its `draw_slots` whose range can
    project into the tile (`screen_rect` of the FalloffEnd sphere).  Exact like per-draw
    culling: a pixel shades a point of the object that projects into the pixel, so a
    light whose sphere projects outside the tile adds exactly 0 there.  None when the
    camera moves."""
    if slots is None or any(a.target[0] == "camera" for a in scene.animations):
        return None  # (a moving camera moves every rectangle: no tiles)
    w, h = size
    state = p.scene(scene)
    vp = state.cb_pass(w, h)["gViewProj"]
    near = float(state.camera.near) * (1 - 1e-6)
    spheres = bounds(scene)
    folded = p.pass_constants.get("gLights") or [None] * len(p.slots)
    fixed = max([i + 1 for i, x in enumerate(folded) if x is None] + [p.counts[0]])
    def reach_rect(light, lo, hi):
        """The screen rect of the part of the light's FalloffEnd sphere inside the object's
        box [lo, hi]: along each axis k the points of the sphere in the box lie within
        sqrt(r^2 - sum over the other axes of the distance to the box) of the centre."""
        c = np.asarray(light.values["Position"], np.float64)
        r = float(light.values["FalloffEnd"]) * (1 + 1e-5) + 1e-5
        gap = np.maximum(np.maximum(lo - c, c - hi), 0.0) ** 2
        if gap.sum() > r * r:
            return (0, 0, 0, 0)
        e = np.sqrt(np.maximum(r * r - (gap.sum() - gap), 0.0))
        return screen_rect(np.maximum(c - e, lo), np.minimum(c + e, hi), vp, w, h, near)

    xs = [round(k * w / TILES) for k in range(TILES + 1)]
    ys = [round(k * h / TILES) for k in range(TILES + 1)]
    out = []
    for (_n, _c, _r, verts), mine in zip(spheres, slots, strict=True):
        lo, hi = verts.min(0), verts.max(0)
        box = screen_rect(lo, hi, vp, w, h, near)
        if len(mine) <= fixed or (box[1] - box[0]) * (box[3] - box[2]) < w * h / 4:
            out.append(None)
            continue
        rects = [None if i < fixed else reach_rect(x, lo, hi)
                 for i, x in enumerate(state.lights)]
        tiles = []
        for ty in range(TILES):
            for tx in range(TILES):
                x0, x1, y0, y1 = xs[tx], xs[tx + 1], ys[ty], ys[ty + 1]
                if x1 <= box[0] or x0 >= box[1] or y1 <= box[2] or y0 >= box[3]:
                    continue
                keep = tuple(i for i in mine if rects[i] is None or not (
                    x1 <= rects[i][0] or x0 >= rects[i][1] or y1 <= rects[i][2] or
                    y0 >= rects[i][3]))
                tiles.append(((x0, h - y1, x1 - x0, y1 - y0), keep))
        out.append(tiles)
    return out
