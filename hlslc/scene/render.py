"""Render a scene on GL or on NumPy, as the plan from `specialize` says.

Stage: scene runtime.  Both renderers draw the scene's objects with Default.hlsl (or
PerVertex.hlsl, or a compatible `--shader`) and return float32 RGBA images, row 0 at the top.

* GL: `hlslc.run.gl.render_glsl` draws every object with its own program
  (`draw_programs`): one per static material with its values folded in, and -- per-draw
  light culling -- one per set of local lights that can reach the object (or, for a large
  draw, each screen tile of it, scissored); cbuffers come
  from the frame resources (`frames.GLFrameResources`), so `--frames N` uploads only what
  changed.
* NumPy: GL rasterizes a G-buffer (world position + draw index, interpolated normal) with
  gbuffer.hlsl, which shares Default.hlsl's vertex shader; the pixel shader then runs on
  NumPy over those pixels, sorted by material and gathered once, one call per material.
  Rasterizing on GL keeps the coverage and the interpolated varyings identical between the
  backends, so what is compared is the shading (the part hlslc translates), not two
  rasterizers' rounding at triangle edges.  With culling on, the directional lights and
  ambient run over every pixel, and each point or spot light as a one-light shader only on
  the pixels it may reach (`_in_range`), gathered; a cost model (`_local_groups`) merges
  them into one call, or skips culling, where a NumPy call's fixed cost would dominate.
  The parts add (the shader's own sum, reassociated).
* NumPy per vertex: PerVertex.hlsl's VS runs on NumPy per vertex and GL interpolates the
  colours (gbuffer.hlsl's VS_Color), then its PS runs on NumPy.

Invariants: the PS and its folded constants are compiled once per (defines, constants) and
cached; background pixels hold the clear colour on both backends; a culled light is skipped
only on pixels where the shader adds exactly 0 to the colour.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, field

import numpy as np

import hlslc.reference as _reference
from hlslc.compiler import Options, compile_file
from hlslc.scene.schema import MAX_LIGHTS, Scene
from hlslc.scene.specialize import Plan, defines_for, draw_slots, draw_tiles

REFERENCE = os.path.dirname(os.path.abspath(_reference.__file__))
DEFAULT_SHADER = os.path.join(REFERENCE, "Default.hlsl")
PER_VERTEX_SHADER = os.path.join(REFERENCE, "PerVertex.hlsl")
GBUFFER_SHADER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "gbuffer.hlsl")
CLEAR = (0.690196, 0.768627, 0.870588, 1.0)  # Colors::LightSteelBlue, the book's clear colour
LOCAL_CULL_FRACTION = 0.9  # gather a light's lanes unless nearly all are in range

_MODULES: dict = {}


def compile_entry(path: str, entry: str, defines: dict, constants: dict | None = None):
    """The IR module of one entry point, with `constants` folded (cached)."""
    key = (os.path.abspath(path), entry, tuple(sorted(defines.items())),
           _constants_key(constants))
    hit = _MODULES.get(key)
    if hit is None:
        stage = "vs" if entry.startswith("VS") else "ps"
        opts = Options(defines=dict(defines), entry=entry, profile=f"{stage}_5_0",
                       include_dirs=[REFERENCE])
        hit = compile_file(path, opts).module
        present = {v.name for v in hit.uniforms()}
        constants = {k: v for k, v in (constants or {}).items() if k in present}
        if constants:  # (a --shader may lack some of Default.hlsl's uniforms)
            from hlslc.passes.pipeline import specialize

            hit = specialize(hit, constants, pow=True)
        _MODULES[key] = hit
    return hit


def _constants_key(constants: dict | None):
    if not constants:
        return ()

    def key(v):
        if isinstance(v, list):  # gLights: per-slot field dicts, None where not folded
            return tuple(None if x is None else key(x) for x in v)
        if isinstance(v, dict):
            return tuple((k, key(x)) for k, x in sorted(v.items()))
        return np.asarray(v, np.float32).tobytes()

    return tuple((k, key(v)) for k, v in sorted(constants.items()))


def _vertices(obj) -> dict:
    return {"POSITION": obj.mesh.positions, "NORMAL": obj.mesh.normals}


def _only(names, values: dict) -> dict:
    return {k: v for k, v in values.items() if k in names}


def _cb_names(*shaders) -> set[str]:
    return {m.name for sh in shaders for lay in sh.cbuffer_layouts.values() for m in lay.members}


@dataclass
class Frames:
    """What a multi-frame render produced: the images and the upload accounting."""

    images: list[np.ndarray]
    uploads: list[int] = field(default_factory=list)  # bytes per frame
    written: list[list[tuple]] = field(default_factory=list)
    seconds: float = 0.0


# --- GL ---------------------------------------------------------------------------------------


def draw_programs(scene: Scene, plan: Plan, *, shader: str | None = None,
                  per_vertex: bool = False, cull: bool = True,
                  size: tuple[int, int] | None = None):
    """(vs, ps, parts): the shared GLSL pair, and per object the list of (pair, scissor) it
    is drawn with -- one program per static material with its values folded in
    (`Plan.material_constants`; an animated material draws with the shared program, reading
    cbMaterial) -- and, with `cull`: per-draw light culling (`specialize.draw_slots`: a draw
    whose object some local lights cannot reach gets a program without them) and, given the
    image `size`, per-tile culling for the large draws (`specialize.draw_tiles`: one
    scissored draw per screen tile, with the lights that can reach the tile).  Programs are
    one per (material, lights), cached."""
    from hlslc.run.gl import compile_pair

    path = shader or (PER_VERTEX_SHADER if per_vertex else DEFAULT_SHADER)
    folded = None if plan.generic or per_vertex else plan.pass_constants
    vs_m = compile_entry(path, "VS", plan.defines)
    vs, ps = compile_pair(vs_m, compile_entry(path, "PS", plan.defines, folded))
    if folded is None:
        return vs, ps, [[((vs, ps), None)] for _o in scene.objects]
    slots = draw_slots(scene, plan) if cull else None
    tiles = draw_tiles(scene, plan, size, slots) if size is not None else None
    programs: dict = {}

    def program(o, chosen):
        material = plan.material_constants.get(o.material)
        key = (o.material if material is not None else None, chosen)
        if key not in programs:
            kinds = [plan.slots[j][0] for j in chosen]
            counts = tuple(kinds.count(k) for k in ("directional", "point", "spot"))
            constants = {**folded, **(material or {})}
            if "gLights" in folded:
                constants["gLights"] = [folded["gLights"][j] for j in chosen]
            programs[key] = compile_pair(vs_m, compile_entry(path, "PS", defines_for(counts),
                                                             constants))
        return programs[key]

    parts = []
    for i, o in enumerate(scene.objects):
        if tiles is not None and tiles[i] is not None:
            parts.append([(program(o, keep), rect) for rect, keep in tiles[i]])
        else:
            chosen = tuple(range(len(plan.slots))) if slots is None else slots[i]
            parts.append([(program(o, chosen), None)])
    return vs, ps, parts


def render_gl(scene: Scene, plan: Plan, size: tuple[int, int], *, frames: int = 1,
              shader: str | None = None, per_vertex: bool = False,
              resources: int = 3, cull: bool = True) -> Frames:
    """`frames` frames of the scene on GL, each object drawn as `draw_programs` says
    (`cull=False`: no per-draw or per-tile light culling, for the benchmark)."""
    from hlslc.run.gl import get_context, render_glsl
    from hlslc.scene.frames import GLFrameResources

    vs, ps, parts = draw_programs(scene, plan, shader=shader, per_vertex=per_vertex,
                                  cull=cull, size=size)
    ctx = get_context()
    fr = GLFrameResources(ctx, vs, ps, resources)
    images = []
    t0 = time.perf_counter()
    try:
        for f in range(frames):
            t, dt = f / scene.fps, (1.0 / scene.fps if f else 0.0)
            state = plan.scene(scene.at(t))
            k = fr.begin(f, state, size, t, dt)
            draws = [(_vertices(o), o.mesh.indices, fr.binder(k, i, o.material), pair, rect)
                     for i, o in enumerate(state.objects) for pair, rect in parts[i]]
            images.append(render_glsl(vs, ps, draws, size, CLEAR))
            fr.fence(k)
    finally:
        fr.release()
    return Frames(images, fr.uploads, fr.written, time.perf_counter() - t0)


def gbuffer(state: Scene, size: tuple[int, int]) -> dict[str, np.ndarray]:
    """PosW (h, w, 3), NormalW (h, w, 3) as GL interpolated them, and the draw index (h, w),
    -1 where no object covers the pixel."""
    from hlslc.run.gl import compile_pair, render_glsl

    vs_m = compile_entry(GBUFFER_SHADER, "VS", {})
    out = {}
    for entry in ("PS_Position", "PS_Normal"):
        vs, ps = compile_pair(vs_m, compile_entry(GBUFFER_SHADER, entry, {}))
        names = _cb_names(vs, ps)
        pass_cb = state.cb_pass(*size)
        draws = [(_vertices(o), o.mesh.indices,
                  _only(names, {**pass_cb, **o.cb(), "gDrawIndex": float(i)}))
                 for i, o in enumerate(state.objects)]
        out[entry] = render_glsl(vs, ps, draws, size, (0.0, 0.0, 0.0, -1.0))
    pos = out["PS_Position"]
    return {"PosW": pos[..., :3], "NormalW": out["PS_Normal"][..., :3],
            "draw": np.rint(pos[..., 3]).astype(np.int64)}


# --- NumPy ------------------------------------------------------------------------------------


_MEMBERS_READ: dict = {}  # id(module) -> (module, names of the members its functions read)


def _ps_inputs(module, pos, nrm, lanes, w) -> dict[str, np.ndarray]:
    """The PS's input leaves by semantic: SV_Position, POSITION (PosW), NORMAL (NormalW).
    SV_Position is computed only when the PS reads it (Default.hlsl's does not)."""
    from hlslc.ir import nodes as ir
    from hlslc.ir.types import Struct
    from hlslc.ir.walk import nodes

    sig = module.entry
    hit = _MEMBERS_READ.get(id(module))
    if hit is None or hit[0] is not module:
        hit = (module, {n.name for f in module.functions for n in nodes(f.body)
                        if isinstance(n, ir.Member)})
        _MEMBERS_READ[id(module)] = hit
    read = hit[1]

    inputs = {}
    for p in sig.params:
        t = p.var.type
        fields = [(f"{p.var.name}.{f.name}", f.semantic) for f in t.fields] \
            if isinstance(t, Struct) else [(p.var.name, p.semantic)]
        for key, sem in fields:
            s = (sem or "").upper().rstrip("0")
            if s == "SV_POSITION":
                inputs[key] = _posh(lanes, w) if key.rsplit(".", 1)[-1] in read or \
                    "." not in key else np.zeros((lanes.size, 4), np.float32)
            elif s == "POSITION":
                inputs[key] = pos
            elif s == "NORMAL":
                inputs[key] = nrm
            else:
                raise ValueError(f"the NumPy renderer has no G-buffer value for PS input "
                                 f"'{key}' (semantic {sem}); it provides SV_Position, "
                                 "POSITION and NORMAL")
    return inputs


_EVALUATORS: dict = {}


def _read_uniforms(module) -> set[str]:
    """Names of the uniforms the module's functions read (what a call must be given)."""
    from hlslc.ir import nodes as ir
    from hlslc.ir.walk import nodes

    return {n.var.name for f in module.functions for n in nodes(f.body)
            if isinstance(n, ir.Load) and n.var.kind is ir.VarKind.UNIFORM}


def _only_read(module, names: set[str]):
    """`module` declaring only the uniforms its functions read, and a uniform array read only
    at constant indices (gLights after unrolling) only as long as the last one read.  The
    NumPy runtime converts every declared uniform on every call (gLights alone is 96
    values), and a folded PS reads few of them; NumPy takes uniforms by name, so the cbuffer
    layout does not matter here."""
    from hlslc.ir import nodes as ir
    from hlslc.ir.types import Array, array
    from hlslc.ir.walk import map_children, nodes
    from hlslc.passes.unroll import int_value
    from hlslc.record import replace

    longest: dict = {}  # array uniform -> elements read, None when an index is not constant
    for f in module.functions:
        for n in nodes(f.body):
            if isinstance(n, ir.Index) and isinstance(n.base, ir.Load) and \
                    n.base.var.kind is ir.VarKind.UNIFORM and isinstance(n.base.var.type, Array):
                k = int_value(n.index)
                was = longest.get(n.base.var, 0)
                longest[n.base.var] = None if k is None or was is None else max(was, k + 1)
    swap = {v: replace(v, type=array(v.type.element, n)) for v, n in longest.items()
            if n is not None and 0 < n < v.type.length}

    def rename(e):
        if isinstance(e, ir.Load) and e.var in swap:
            return ir.Load(swap[e.var], e.span)
        return map_children(e, rename)

    cbs = tuple(ir.CBuffer(cb.name, cb.register, tuple(swap.get(v, v) for v in cb.members
                                                       if v.name in names), cb.span)
                for cb in module.cbuffers)
    functions = tuple(replace(f, body=rename(f.body)) for f in module.functions) if swap \
        else module.functions
    return replace(module, cbuffers=cbs, functions=functions)


def evaluate_ps(module, inputs, values, dtype, lights: int = MAX_LIGHTS):
    """Run the module's PS on NumPy over `inputs`.  Evaluators are kept per (module, dtype)
    (building one emits and executes its source), and a call is given only the uniforms the
    PS reads and only the first `lights` gLights entries (the rest are zero, unread): the
    runtime converts every value it is given on every call (and every uniform the module
    declares: the evaluator's module declares only those the PS reads)."""
    from hlslc.run.np import load_function

    key = (id(module), dtype)
    hit = _EVALUATORS.get(key)
    if hit is None or hit[0] is not module:
        names = _read_uniforms(module)
        small = _only_read(module, names)
        declared = {v.name: v.type for v in small.uniforms()}
        n = declared["gLights"].length if "gLights" in declared else 0
        hit = (module, load_function(small, "PS", dtype=dtype), names, n)
        _EVALUATORS[key] = hit
    _module, ev, names, n = hit
    given = {k: v for k, v in values.items() if k in names and k != "gLights"}
    if "gLights" in names:
        given.update({f"gLights[{i}]": x
                      for i, x in enumerate(values["gLights"][:min(lights, n)])})
    return ev(inputs, given)["return"]


def render_numpy(scene: Scene, plan: Plan, size: tuple[int, int], *, t: float = 0.0,
                 shader: str | None = None, dtype: str = "float32",
                 gb: dict | None = None, per_vertex: bool = False) -> np.ndarray:
    w, h = size
    state = plan.scene(scene.at(t))
    if per_vertex:
        return _per_vertex_numpy(state, plan, size, t, dtype)
    gb = gb if gb is not None else gbuffer(state, size)
    image = np.empty((h, w, 4), np.float32)
    image[:] = CLEAR
    flat = image.reshape(-1, 4)
    draw = gb["draw"].reshape(-1)
    pass_cb = state.cb_pass(w, h, t)
    path = shader or DEFAULT_SHADER
    mat_of = np.array([list(state.materials).index(o.material) for o in state.objects])
    # The covered pixels ordered by material and gathered once, component by component
    # (lanes-last (3, N) arrays, the runtime's own layout: np.take of a component is several
    # times faster than a fancy index of (N, 3) rows); each material's lanes are then a
    # contiguous slice, and the colours go back with one scatter per channel.
    covered = np.flatnonzero(draw >= 0)
    pixel_mat = mat_of[draw[covered]]
    groups = [covered[pixel_mat == mi] for mi in range(len(state.materials))]
    lanes_all = np.concatenate(groups) if groups else covered
    ends = np.cumsum([g.size for g in groups])
    pos3 = _components(gb["PosW"], lanes_all)
    nrm3 = _components(gb["NormalW"], lanes_all)
    out = np.empty((lanes_all.size, 4), np.float32)
    d = plan.counts[0]
    bands = [_pixel_band(x, pass_cb["gViewProj"], w, h) for x in state.lights[d:]] \
        if plan.cull else []
    start = 0
    for mi, (name, mat) in enumerate(state.materials.items()):
        s, e = start, int(ends[mi])
        start = e
        if s == e:
            continue
        values = {**pass_cb, **mat.cb()}
        constants = None
        if not plan.generic:
            constants = {**plan.pass_constants, **plan.material_constants.get(name, {})}
        pos, nrm, lanes = pos3[:, s:e], nrm3[:, s:e], lanes_all[s:e]
        groups = _local_groups(pos, lanes, state, plan, bands) if plan.cull else None
        counts = (d, 0, 0) if groups is not None else plan.counts
        module = compile_entry(path, "PS", defines_for(counts), constants)
        inputs = _ps_inputs(module, pos.T, nrm.T, lanes, w)
        out[s:e] = evaluate_ps(module, inputs, values, dtype, sum(counts))
        if groups:
            _add_local_lights(out[s:e], pos, nrm, lanes, w, state, plan, path, values,
                              constants, dtype, groups)
    for k in range(4):
        flat[:, k][lanes_all] = out[:, k]
    return image


def _per_vertex_numpy(state: Scene, plan: Plan, size, t: float, dtype: str) -> np.ndarray:
    """PerVertex.hlsl on NumPy: its VS lights every vertex of every object on NumPy; GL
    rasterizes the colours as a vertex attribute (gbuffer.hlsl's VS_Color: the same
    transform as PerVertex.hlsl's VS, so the same pixels and the same interpolation as the
    GL renderer's per-vertex image); then PerVertex.hlsl's PS runs on NumPy over the
    interpolated colours.  The two backends differ only in the VS's lighting arithmetic."""
    from hlslc.run.gl import compile_pair, render_glsl
    from hlslc.run.np import load_function

    w, h = size
    vs_m = compile_entry(PER_VERTEX_SHADER, "VS", plan.defines)
    names = {v.name for v in vs_m.uniforms()}
    key = (id(vs_m), dtype, "VS")
    hit = _EVALUATORS.get(key)
    if hit is None or hit[0] is not vs_m:
        hit = (vs_m, load_function(vs_m, "VS", dtype=dtype))
        _EVALUATORS[key] = hit
    light_vs = hit[1]
    pass_cb = state.cb_pass(w, h, t)
    cvs, cps = compile_pair(compile_entry(GBUFFER_SHADER, "VS_Color", {}),
                            compile_entry(GBUFFER_SHADER, "PS_Color", {}))
    raster_names = _cb_names(cvs, cps)
    draws = []
    for o in state.objects:
        values = {**pass_cb, **o.cb(), **state.materials[o.material].cb()}
        lit = light_vs({"vin.PosL": o.mesh.positions.astype(np.float32),
                        "vin.NormalL": o.mesh.normals.astype(np.float32)},
                       _only(names, values))["return.Color"]
        draws.append(({"POSITION": o.mesh.positions, "COLOR": lit}, o.mesh.indices,
                      _only(raster_names, values)))
    colour = render_glsl(cvs, cps, draws, size, (0.0, 0.0, 0.0, -1.0)).reshape(-1, 4)
    lanes = np.flatnonzero(colour[:, 3] >= 0.0)  # the clear alpha -1: no object
    image = np.empty((h * w, 4), np.float32)
    image[:] = CLEAR
    ps_m = compile_entry(PER_VERTEX_SHADER, "PS", plan.defines)
    image[lanes] = evaluate_ps(ps_m, {"pin.PosH": _posh(lanes, w),
                                      "pin.Color": colour[lanes]}, {}, dtype, 0)
    return image.reshape(h, w, 4)


def _take_rows(a: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """Columns `idx` of a (k, n) array whose rows are contiguous slices of longer rows, row
    by row (np.take along axis 1 of such a view first copies the whole of it)."""
    out = np.empty((a.shape[0], idx.size), a.dtype)
    for k in range(a.shape[0]):
        np.take(a[k], idx, out=out[k])
    return out


def _components(g: np.ndarray, lanes: np.ndarray) -> np.ndarray:
    """The pixels `lanes` of an (h, w, 3) G-buffer plane as a (3, len(lanes)) float32
    array, one contiguous row per component."""
    flat = g.reshape(-1, g.shape[-1])
    out = np.empty((flat.shape[1], lanes.size), np.float32)
    for k in range(flat.shape[1]):
        np.take(flat[:, k], lanes, out=out[k])
    return out


def _posh(lanes: np.ndarray, w: int) -> np.ndarray:
    """SV_Position of the pixels: their centres, depth 0, w 1 (Default.hlsl reads none)."""
    out = np.zeros((lanes.size, 4), np.float32)
    out[:, 1], out[:, 0] = np.divmod(lanes, w)
    out[:, :2] += 0.5
    out[:, 3] = 1.0
    return out


def _in_range(light, px, py, pz) -> np.ndarray | None:
    """The indices of the lanes light `light` (point or spot) may reach, or None: within
    FalloffEnd and, for a spot, inside the cone where max(dot(-L, D), 0)^SpotPower is not
    flushed to 0.  Outside them the shader adds exactly 0 (`d > FalloffEnd` returns 0; a
    flushed spot factor zeroes the light), so skipping them changes nothing.  The shader's
    own tests run in float32 on its own rounding of the distance and the cosine; the margins
    (1e-5 relative and absolute) keep every lane they could keep.  Lanes are first narrowed
    to the slab |x - x_light| <= reach (one pass over all of them), then tested in full."""
    from hlslc.passes.const_pow import flush_bound

    v = light.hlsl()
    cx, cy, cz = v["Position"].astype(np.float32)
    reach = np.float32(v["FalloffEnd"] * (1 + 1e-5) + 1e-5)
    idx = np.flatnonzero(np.abs(px - cx) <= reach)
    if idx.size == 0:
        return None
    dx, dy, dz = px[idx] - cx, py[idx] - cy, pz[idx] - cz
    d2 = dx * dx + dy * dy + dz * dz
    near = d2 <= reach * reach
    power = float(v["SpotPower"])
    if light.kind == "spot" and 0.0 < power < np.inf:
        ax, ay, az = (v["Direction"] / np.linalg.norm(v["Direction"])).astype(np.float32)
        # cos = dot(P - p, D) / |P - p|; the factor is 0 where cos < lo (flush_bound).
        lo = np.float32(float(flush_bound(power)) * (1 - 1e-5) - 1e-5)
        along = dx * ax + dy * ay + dz * az
        near &= (along >= 0) & (along * along >= lo * lo * d2) if lo > 0 else along >= lo
    idx = idx[near]
    return idx if idx.size else None


def _pixel_band(light, view_proj: np.ndarray, w: int, h: int) -> tuple[int, int] | None:
    """[first, end) pixel indices of the image rows a point/spot light's range may cover:
    the rows of the projected corners of the box around its FalloffEnd sphere, one row of
    margin each way (a perspective projection maps the box's hull, which holds the sphere,
    onto the hull of the projected corners).  None when the box reaches behind the eye
    (no bound then); (0, 0) when it is off the image."""
    v = light.hlsl()
    r = float(v["FalloffEnd"]) * (1 + 1e-5) + 1e-5
    corners = np.array([[x, y, z, 1.0] for x in (-r, r) for y in (-r, r) for z in (-r, r)])
    corners[:, :3] += v["Position"]
    clip = corners @ view_proj
    if not np.all(clip[:, 3] > 1e-6):
        return None
    rows = (1.0 - clip[:, 1] / clip[:, 3]) * 0.5 * h
    first = max(int(np.floor(rows.min())) - 1, 0)
    last = min(int(np.ceil(rows.max())) + 1, h - 1)
    return (0, 0) if first > last else (first * w, (last + 1) * w)


# The cost model that decides, per material, between the whole shader over every pixel, one
# call per local light over its own pixels, and one call for all of them over the union of
# their pixels.  Unit: one point/spot light on one lane (~19 ns here).  Measured on the 2-core
# EPYC, NumPy float32 (docs/scenes.md): a call costs a fixed CALL_LANES of them (the
# runtime's per-call setup, ~0.4 ms, plus the renderer's gathers), and every call repeats a
# per-lane prefix (normalizing the normal and the view vector, storing the colour) of PREFIX.
CALL_LANES = 40000
PREFIX = 1.0


def _local_groups(pos, lanes, state, plan, bands):
    """How to shade one material's local lights (`pos`: its lanes' (3, n) positions):
    a list of (light indices into the local lights, lanes) calls to add to the directional
    shader's, [] when no light reaches a lane, or None when the whole shader over every lane
    costs less (then nothing is culled)."""
    d = plan.counts[0]
    local = state.lights[d:]
    reach = []
    for j, light in enumerate(local):
        # `lanes` is ascending: the light's band of rows is one slice of them.
        first, end = (0, len(lanes)) if bands[j] is None else \
            np.searchsorted(lanes, bands[j])
        near = _in_range(light, *(c[first:end] for c in pos)) if first < end else None
        if near is not None:
            reach.append(([j], near + first))
    n = len(lanes)
    whole = CALL_LANES + n * (d + len(local) + PREFIX)
    base = CALL_LANES + n * (d + PREFIX)
    split = base + sum(CALL_LANES + near.size * (1 + PREFIX) for _j, near in reach)
    best, groups = split, reach
    if len(reach) > 1:
        widest = max(near.size for _j, near in reach)
        if base + CALL_LANES + widest * (len(local) + PREFIX) < best:
            # (the union has at least the widest light's lanes: only then can it win)
            hit = np.zeros(len(lanes), bool)  # (a mask: np.unique's hash is ~10x slower)
            for _j, near in reach:
                hit[near] = True
            union = np.flatnonzero(hit)
            cost = base + CALL_LANES + union.size * (len(local) + PREFIX)
            if cost < best:
                best, groups = cost, [(list(range(len(local))), union)]
    return None if whole <= best else groups


def _add_local_lights(out, pos, nrm, lanes, w, state, plan, path, values, constants,
                      dtype, groups) -> None:
    """The local lights of `groups` (`_local_groups`), each group one shader over its lanes,
    gathered into a dense sub-batch, the colour added to `out` (one material's lanes,
    contiguous; `pos` and `nrm` their (3, n) components)."""
    d = plan.counts[0]
    folded = (constants or {}).get("gLights")
    local = state.lights[d:]
    for members, near in groups:
        chosen = [local[j] for j in members]
        one = {**(constants or {}), "gAmbientLight": np.zeros(4)}
        if folded is not None:  # this shader's gLights are these lights (None: a uniform)
            one["gLights"] = [folded[d + j] for j in members]
        counts = (0, sum(x.kind == "point" for x in chosen),
                  sum(x.kind == "spot" for x in chosen))
        module = compile_entry(path, "PS", defines_for(counts), one if constants else None)
        given = {**values, "gAmbientLight": np.zeros(4),
                 "gLights": [x.hlsl() for x in chosen]}
        if near.size < LOCAL_CULL_FRACTION * len(out):
            p, n = _take_rows(pos, near), _take_rows(nrm, near)
            inputs = _ps_inputs(module, p.T, n.T, lanes[near], w)
            out[near, :3] += evaluate_ps(module, inputs, given, dtype, len(chosen))[:, :3]
        else:
            inputs = _ps_inputs(module, pos.T, nrm.T, lanes, w)
            out[:, :3] += evaluate_ps(module, inputs, given, dtype, len(chosen))[:, :3]


def ir_sizes(scene: Scene, plan: Plan, generic: Plan, shader: str | None = None,
             size: tuple[int, int] = (640, 480)) -> str:
    """Lines for --explain: the `pow` rewrites, GL's per-draw light culling, and the IR
    nodes of the PS, generic against this plan (first material)."""
    from hlslc.compiler import Options, compile_file
    from hlslc.ir import nodes as ir
    from hlslc.ir.walk import nodes
    from hlslc.passes.const_pow import exponent_of, form_of, never_negative
    from hlslc.passes.fold import count_nodes
    from hlslc.passes.pipeline import specialize

    path = shader or DEFAULT_SHADER
    name = next(iter(scene.materials))
    constants = {**plan.pass_constants, **plan.material_constants.get(name, {})}
    opts = Options(defines=dict(plan.defines), entry="PS", profile="ps_5_0",
                   include_dirs=[REFERENCE])
    exact = compile_file(path, opts).module
    present = {v.name for v in exact.uniforms()}
    exact = specialize(exact, {k: v for k, v in constants.items() if k in present})
    forms = {"identity": "x", "sqrt": "sqrt(x)", "chain": "products",
             "explog": "exp(c * log(x))"}
    done, left = [], 0
    for n in (n for f in exact.functions for n in nodes(f.body)):
        if isinstance(n, ir.Intrinsic) and n.name == "pow":
            c = exponent_of(n.args[1])
            if c is not None and 0 < c < float("inf") and never_negative(n.args[0]):
                done.append(f"pow(x, {c:.6g}) -> {forms[form_of(c)]}")
            else:
                left += 1
    lines = []
    if done:
        seen = {d: done.count(d) for d in done}  # first-seen order, counted
        lines.append(f"  pow with a constant exponent (passes/const_pow.py, material {name}): "
                     + "; ".join(f"{d} (x{n})" if n > 1 else d for d, n in seen.items())
                     + (f"; {left} pow left as it is" if left else ""))
    slots = draw_slots(scene, plan)
    if slots is not None:
        fewer = [len(x) for x in slots if len(x) < len(plan.slots)]
        lines.append(f"  culled per draw (GL): {len(fewer)} of {len(slots)} draws get a "
                     f"program without the local lights that cannot reach their object "
                     f"({min(fewer, default=len(plan.slots))}..{len(plan.slots)} of "
                     f"{len(plan.slots)} lights)")
        tiles = draw_tiles(scene, plan, size, slots)
        for o, mine in zip(scene.objects, tiles or [], strict=False):
            if mine:
                counts = [len(k) for _r, k in mine]
                lines.append(f"  culled per tile (GL, {size[0]}x{size[1]}): object '{o.name}' "
                             f"drawn in {len(mine)} screen tiles, each with the lights whose "
                             f"range can reach it ({min(counts)}..{max(counts)} of "
                             f"{len(plan.slots)})")
    spec = count_nodes(compile_entry(path, "PS", plan.defines, constants or None))
    gen = count_nodes(compile_entry(path, "PS", generic.defines))
    lines.append(f"  PS size: {spec} IR nodes (literals not counted) specialized, material "
                 f"{name}, vs {gen} generic; the generic shader loops over "
                 f"{sum(generic.counts)} lights per pixel, this one computes "
                 f"{sum(plan.counts)} (one unrolled, inlined copy each)")
    return "\n".join(lines)


def to_rgba8(image: np.ndarray) -> np.ndarray:
    """Float image -> 8-bit, as a UNORM render target stores it (round to nearest)."""
    return np.rint(np.clip(np.nan_to_num(image, nan=0.0), 0.0, 1.0) * 255.0).astype(np.uint8)
