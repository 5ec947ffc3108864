"""Render a scene on GL or on NumPy, as the plan from `specialize` says.

Stage: scene runtime.  Both renderers draw the scene's objects with Default.hlsl (or
PerVertex.hlsl, or a compatible `--shader`) and return float32 RGBA images, row 0 at the top.

* GL: `hlslc.run.gl.render_glsl` draws every object with the shader pair; its cbuffers come
  from the frame resources (`frames.GLFrameResources`), so `--frames N` uploads only what
  changed.
* NumPy: GL rasterizes a G-buffer (world position + draw index, interpolated normal) with
  gbuffer.hlsl, which shares Default.hlsl's vertex shader; the pixel shader then runs on
  NumPy over those pixels, one call per material.  Rasterizing on GL keeps the coverage and
  the interpolated varyings identical between the backends, so what is compared is the
  shading (the part hlslc translates), not two rasterizers' rounding at triangle edges.
  With culling on, the directional lights and ambient run over every pixel, and the point
  and spot lights run as a second shader (NUM_DIR_LIGHTS 0) only on the pixels within some
  light's FalloffEnd, those lanes compacted; the two add (the shader's own sum,
  reassociated).  One call per material and group, not per light: each NumPy call costs a
  fixed ~10 ms of uniform conversion, more than a light costs on a few thousand lanes.

Invariants: the PS and its folded constants are compiled once per (defines, constants) and
cached; background pixels hold the clear colour on both backends.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, field

import numpy as np

import hlslc.reference as _reference
from hlslc.compiler import Options, compile_file
from hlslc.scene.schema import MAX_LIGHTS, Scene
from hlslc.scene.specialize import Plan, defines_for

REFERENCE = os.path.dirname(os.path.abspath(_reference.__file__))
DEFAULT_SHADER = os.path.join(REFERENCE, "Default.hlsl")
PER_VERTEX_SHADER = os.path.join(REFERENCE, "PerVertex.hlsl")
GBUFFER_SHADER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "gbuffer.hlsl")
CLEAR = (0.690196, 0.768627, 0.870588, 1.0)  # Colors::LightSteelBlue, the book's clear colour
LOCAL_CULL_FRACTION = 0.5  # compact the lanes of a light only when fewer are in range

_MODULES: dict = {}


def compile_entry(path: str, entry: str, defines: dict, constants: dict | None = None):
    """The IR module of one entry point, with `constants` folded (cached)."""
    key = (os.path.abspath(path), entry, tuple(sorted(defines.items())),
           _constants_key(constants))
    hit = _MODULES.get(key)
    if hit is None:
        stage = "vs" if entry == "VS" else "ps"
        opts = Options(defines=dict(defines), entry=entry, profile=f"{stage}_5_0",
                       include_dirs=[REFERENCE])
        hit = compile_file(path, opts).module
        present = {v.name for v in hit.uniforms()}
        constants = {k: v for k, v in (constants or {}).items() if k in present}
        if constants:  # (a --shader may lack some of Default.hlsl's uniforms)
            from hlslc.passes.pipeline import specialize

            hit = specialize(hit, constants)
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


def render_gl(scene: Scene, plan: Plan, size: tuple[int, int], *, frames: int = 1,
              shader: str | None = None, per_vertex: bool = False,
              resources: int = 3) -> Frames:
    from hlslc.run.gl import compile_pair, get_context, render_glsl
    from hlslc.scene.frames import GLFrameResources

    path = shader or (PER_VERTEX_SHADER if per_vertex else DEFAULT_SHADER)
    folded = None if plan.generic or per_vertex else plan.pass_constants
    vs_m = compile_entry(path, "VS", plan.defines)
    ps_m = compile_entry(path, "PS", plan.defines, folded)
    vs, ps = compile_pair(vs_m, ps_m)
    ctx = get_context()
    fr = GLFrameResources(ctx, vs, ps, resources)
    images = []
    t0 = time.perf_counter()
    try:
        for f in range(frames):
            t, dt = f / scene.fps, (1.0 / scene.fps if f else 0.0)
            state = plan.scene(scene.at(t))
            k = fr.begin(f, state, size, t, dt)
            draws = [(_vertices(o), o.mesh.indices, fr.binder(k, i, o.material))
                     for i, o in enumerate(state.objects)]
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


def _ps_inputs(module, pos, nrm, lanes, w) -> dict[str, np.ndarray]:
    """The PS's input leaves by semantic: SV_Position, POSITION (PosW), NORMAL (NormalW).
    SV_Position is computed only when the PS reads it (Default.hlsl's does not)."""
    from hlslc.ir import nodes as ir
    from hlslc.ir.types import Struct
    from hlslc.ir.walk import nodes

    sig = module.entry
    read = {n.name for f in module.functions for n in nodes(f.body) if isinstance(n, ir.Member)}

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
    """`module` declaring only the uniforms its functions read.  The NumPy runtime converts
    every declared uniform on every call (gLights alone is 96 values), and a folded PS reads
    few of them; NumPy takes uniforms by name, so the cbuffer layout does not matter here."""
    from hlslc.ir import nodes as ir
    from hlslc.record import replace

    cbs = tuple(ir.CBuffer(cb.name, cb.register, tuple(v for v in cb.members if v.name in names),
                           cb.span) for cb in module.cbuffers)
    return replace(module, cbuffers=cbs)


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
        hit = (module, load_function(_only_read(module, names), "PS", dtype=dtype), names)
        _EVALUATORS[key] = hit
    _module, ev, names = hit
    given = {k: v for k, v in values.items() if k in names and k != "gLights"}
    if "gLights" in names:
        given.update({f"gLights[{i}]": x for i, x in enumerate(values["gLights"][:lights])})
    return ev(inputs, given)["return"]


def render_numpy(scene: Scene, plan: Plan, size: tuple[int, int], *, t: float = 0.0,
                 shader: str | None = None, dtype: str = "float32",
                 gb: dict | None = None) -> np.ndarray:
    w, h = size
    state = plan.scene(scene.at(t))
    gb = gb if gb is not None else gbuffer(state, size)
    image = np.empty((h, w, 4), np.float32)
    image[:] = CLEAR
    flat = image.reshape(-1, 4)
    draw = gb["draw"].reshape(-1)
    pos = gb["PosW"].reshape(-1, 3)
    nrm = gb["NormalW"].reshape(-1, 3)
    pass_cb = state.cb_pass(w, h, t)
    path = shader or DEFAULT_SHADER
    mat_of = np.array([list(state.materials).index(o.material) for o in state.objects])
    pixel_mat = np.where(draw >= 0, mat_of[np.clip(draw, 0, None)], -1)
    d = plan.counts[0]
    base_counts = (d, 0, 0) if plan.cull else plan.counts
    for mi, (name, mat) in enumerate(state.materials.items()):
        lanes = np.flatnonzero(pixel_mat == mi)
        if lanes.size == 0:
            continue
        values = {**pass_cb, **mat.cb()}
        constants = None
        if not plan.generic:
            constants = {**plan.pass_constants, **plan.material_constants.get(name, {})}
        module = compile_entry(path, "PS", defines_for(base_counts), constants)
        inputs = _ps_inputs(module, pos[lanes], nrm[lanes], lanes, w)
        flat[lanes] = evaluate_ps(module, inputs, values, dtype, sum(base_counts))
        if plan.cull:
            _add_local_lights(flat, lanes, pos, nrm, w, state, plan, path, values, constants,
                              dtype)
    return image


def _posh(lanes: np.ndarray, w: int) -> np.ndarray:
    """SV_Position of the pixels: their centres, depth 0, w 1 (Default.hlsl reads none)."""
    out = np.zeros((lanes.size, 4), np.float32)
    out[:, 1], out[:, 0] = np.divmod(lanes, w)
    out[:, :2] += 0.5
    out[:, 3] = 1.0
    return out


def _add_local_lights(flat, lanes, pos, nrm, w, state, plan, path, values, constants,
                      dtype) -> None:
    """The point and spot lights, as one shader over the lanes within some light's
    FalloffEnd (compacted when fewer than LOCAL_CULL_FRACTION of them are)."""
    d, n_point, n_spot = plan.counts
    local = state.lights[d:]
    # The shader's own test is `d > FalloffEnd` in float32; the margin keeps every lane it
    # keeps (the distance here is rounded differently).  Component by component: no BLAS
    # (its threads crawl on a loaded machine), no (N, 3) temporaries.
    px, py, pz = (np.ascontiguousarray(pos[lanes, k]) for k in range(3))
    near = np.zeros(lanes.size, dtype=bool)
    for light in local:
        v = light.hlsl()
        cx, cy, cz = v["Position"].astype(np.float32)
        reach = np.float32(v["FalloffEnd"] * (1 + 1e-5) + 1e-5)
        dx, dy, dz = px - cx, py - cy, pz - cz
        near |= dx * dx + dy * dy + dz * dz <= reach * reach
    if not near.any():
        return
    sub = lanes[near] if near.mean() < LOCAL_CULL_FRACTION else lanes
    zero_ambient = {**(constants or {}), "gAmbientLight": np.zeros(4)}
    if "gLights" in zero_ambient:  # this shader's gLights are the local lights alone
        zero_ambient["gLights"] = zero_ambient["gLights"][d:]
    module = compile_entry(path, "PS", defines_for((0, n_point, n_spot)), zero_ambient)
    one = {**values, "gAmbientLight": np.zeros(4), "gLights": [x.hlsl() for x in local]}
    inputs = _ps_inputs(module, pos[sub], nrm[sub], sub, w)
    flat[sub, :3] += evaluate_ps(module, inputs, one, dtype, len(local))[:, :3]


def ir_sizes(scene: Scene, plan: Plan, generic: Plan, shader: str | None = None) -> str:
    """A line for --explain: IR nodes of the PS, generic against this plan (first material)."""
    from hlslc.passes.fold import count_nodes

    path = shader or DEFAULT_SHADER
    name = next(iter(scene.materials))
    constants = {**plan.pass_constants, **plan.material_constants.get(name, {})}
    spec = count_nodes(compile_entry(path, "PS", plan.defines, constants or None))
    gen = count_nodes(compile_entry(path, "PS", generic.defines))
    return (f"  PS size: {spec} IR nodes (literals not counted) specialized, material {name}, "
            f"vs {gen} generic; the generic shader loops over {sum(generic.counts)} lights "
            f"per pixel, this one computes {sum(plan.counts)} (one unrolled, inlined copy "
            "each)")


def to_rgba8(image: np.ndarray) -> np.ndarray:
    """Float image -> 8-bit, as a UNORM render target stores it (round to nearest)."""
    return np.rint(np.clip(np.nan_to_num(image, nan=0.0), 0.0, 1.0) * 255.0).astype(np.uint8)
