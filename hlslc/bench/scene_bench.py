"""Benchmark: what specializing to the scene saves (issue 12), on NumPy float32 and on GL.

Stage: benchmark (runs the scene renderers; changes nothing).  Workloads:

* NumPy: `hlslc.scene.render.render_numpy` shading LitColumns' G-buffer (rasterized once by
  GL, not timed) -- ns per covered pixel, every material's PS call included.
* GL: the pixel shader alone over a full-screen pass (the vertex shader and plane of
  `gl_bench`), timed to glFinish -- ns per pixel, no geometry or readback in the time.

Each row compares the specialized program (the scene's own light counts, scene constants
folded, local lights culled on NumPy) with the generic 16-light uber-shader (3 + 6 + 7 slots,
unused slots zero-strength) on the same scene, the variants interleaved and timed as medians.
Light sweeps replace LitColumns' lights by N lights of one kind; the named scenes are the
built-in ones of reference/scenes/.  Images of the compared variants are checked to agree
(8-bit steps) so a ratio never compares different pictures.
"""

from __future__ import annotations

import copy
import math
import os
import time

import numpy as np

import hlslc.reference
from hlslc.bench import header
from hlslc.bench.timing import interleaved_medians

SCENES = os.path.join(os.path.dirname(hlslc.reference.__file__), "scenes")
SWEEP = {"directional": (1, 2, 3), "point": (1, 2, 4, 8, 16), "spot": (1, 2, 4, 8, 16)}


def _with_lights(base, kind: str, n: int):
    """`base` with n lights of `kind` spread over the floor (point/spot: limited range)."""
    from hlslc.reference.scene import DEFAULT_LIGHT
    from hlslc.scene.schema import Light

    lights = []
    for k in range(n):
        a = 2.0 * math.pi * k / n
        v = {key: np.array(val, dtype=np.float64) for key, val in DEFAULT_LIGHT.items()}
        v["Strength"] = np.array([0.6, 0.55, 0.5]) / max(1, n // 3)
        if kind == "directional":
            d = np.array([math.cos(a), -1.0, math.sin(a)])
            v["Direction"] = d / np.linalg.norm(d)
        else:
            v["Position"] = np.array([6.0 * math.cos(a), 1.5 if kind == "point" else 5.0,
                                      8.0 * math.sin(a)])
            v["FalloffStart"], v["FalloffEnd"] = np.float64(1.0), np.float64(5.0)
            if kind == "spot":
                v["Direction"] = np.array([0.0, -1.0, 0.0])
                v["FalloffEnd"] = np.float64(8.0)
                v["SpotPower"] = np.float64(16.0)
        lights.append(Light(kind, v, f"{kind}{k}"))
    s = copy.copy(base)
    s.lights = lights
    s.name = f"{n} {kind}"
    return s


def _numpy_times(scene, plans: dict, size, repeat: int):
    from hlslc.scene import render

    gb = render.gbuffer(plans[next(iter(plans))].scene(scene), size)
    covered = int((gb["draw"] >= 0).sum())
    imgs = {k: render.render_numpy(scene, p, size, gb=gb) for k, p in plans.items()}
    ref = render.to_rgba8(next(iter(imgs.values()))).astype(np.int16)
    worst = max(int(np.abs(render.to_rgba8(im).astype(np.int16) - ref).max())
                for im in imgs.values())
    med = interleaved_medians({k: (lambda p=p: render.render_numpy(scene, p, size, gb=gb))
                               for k, p in plans.items()}, repeat, clock=time.process_time)
    return {k: v * 1e9 / covered for k, v in med.items()}, worst


def _kernel_times(scene, plans: dict, n: int, repeat: int):
    """The PS alone on n lanes (numpy_bench's bumpy-plane lanes), first material, no culling:
    the kernel the issue's 6.2x / 8.7x figures compare.  A plan named 'exact' is the
    specialized one with `pow` left alone (`specialize(..., pow=False)`): what
    passes/const_pow.py adds."""
    from hlslc.bench.numpy_bench import lanes
    from hlslc.compiler import Options, compile_file
    from hlslc.passes.pipeline import specialize
    from hlslc.scene import render

    inputs = lanes(n)
    mat = next(iter(scene.materials.values()))
    runs = {}
    for k, p in plans.items():
        folded = None if p.generic else {**p.pass_constants,
                                         **p.material_constants.get(mat.name, {})}
        if k == "exact":
            opts = Options(defines=p.defines, entry="PS", profile="ps_5_0",
                           include_dirs=[render.REFERENCE])
            module = specialize(compile_file(render.DEFAULT_SHADER, opts).module, folded)
        else:
            module = render.compile_entry(render.DEFAULT_SHADER, "PS", p.defines, folded)
        values = {**p.scene(scene).cb_pass(640, 480), **mat.cb()}
        count = sum(p.counts)
        runs[k] = (lambda m=module, v=values, c=count:
                   render.evaluate_ps(m, inputs, v, "float32", c))
    outs = {k: fn() for k, fn in runs.items()}
    ref = outs.get("generic", next(iter(outs.values())))
    worst = {k: float(np.abs(o - ref).max()) for k, o in outs.items()}
    med = interleaved_medians(runs, repeat, clock=time.process_time)
    return {k: v * 1e9 / n for k, v in med.items()}, worst


def steady_allocator() -> bool:
    """Keep glibc from returning the runtime's 128 KiB chunk temporaries to the kernel after
    each use (its default mmap threshold is exactly 128 KiB): otherwise every such array is
    mmap'd, page-faulted and unmapped, and a kernel's time depends by 20-25% on what ran
    before it (measured: 95-100 vs 77-80 ns/lane for one kernel).  Process-wide, so only the
    benchmark asks for it; returns whether it took effect (glibc only)."""
    import ctypes
    import ctypes.util

    name = ctypes.util.find_library("c")
    if not name:
        return False
    try:
        libc = ctypes.CDLL(name)
        m_trim, m_mmap = -1, -3  # mallopt's M_TRIM_THRESHOLD, M_MMAP_THRESHOLD
        return bool(libc.mallopt(m_mmap, 64 << 20)) and bool(libc.mallopt(m_trim, 256 << 20))
    except (OSError, AttributeError):
        return False


def in_range_fractions(scene, size) -> tuple[float, float]:
    """(mean over the local lights of the fraction of covered pixels each may reach, the
    fraction within reach of any) for the NumPy renderer's culling (`render._in_range`)."""
    from hlslc.scene import render
    from hlslc.scene.specialize import plan

    p = plan(scene)
    state = p.scene(scene)
    gb = render.gbuffer(state, size)
    covered = np.flatnonzero(gb["draw"].reshape(-1) >= 0)
    pos = np.ascontiguousarray(gb["PosW"].reshape(-1, 3)[covered].T)
    hit = np.zeros(covered.size, bool)
    each = []
    for light in state.lights[p.counts[0]:]:
        near = render._in_range(light, *pos)
        each.append(0.0 if near is None else near.size / covered.size)
        if near is not None:
            hit[near] = True
    return float(np.mean(each)), float(hit.mean())


class _GLPass:
    """One plan's pixel shader over a full-screen pass (gl_bench's plane)."""

    def __init__(self, scene, p, size: int) -> None:
        from hlslc.back.glsl import emit_glsl
        from hlslc.bench.gl_bench import _vertex_shader
        from hlslc.run.gl import get_context
        from hlslc.scene import render

        self.ctx = get_context()
        folded = None if p.generic else p.pass_constants
        mat = next(iter(scene.materials.values()))
        if not p.generic:
            folded = {**folded, **p.material_constants.get(mat.name, {})}
        module = render.compile_entry(render.DEFAULT_SHADER, "PS", p.defines, folded)
        self.shader = emit_glsl(module)
        vary = [(loc, "position" if sem.startswith("POSITION") else "normal")
                for sem, loc, _, _ in self.shader.inputs if loc is not None]
        self.prog = self.ctx.program(vertex_shader=_vertex_shader(vary),
                                     fragment_shader=self.shader.source)
        self.vao = self.ctx.vertex_array(self.prog, [])
        names = {m.name for lay in self.shader.cbuffer_layouts.values() for m in lay.members}
        values = {**p.scene(scene).cb_pass(size, size), **mat.cb()}
        self.values = {k: v for k, v in values.items() if k in names}
        self.size = size

    def frame(self, fbo) -> None:
        import moderngl

        from hlslc.run.gl import bind_uniforms

        bufs = bind_uniforms(self.ctx, [self.shader], self.values)
        fbo.use()
        self.ctx.viewport = (0, 0, self.size, self.size)
        fbo.clear(0.0, 0.0, 0.0, 0.0)
        self.vao.render(moderngl.TRIANGLES, vertices=3)
        self.ctx.finish()
        for b in bufs:
            b.release()

    def release(self) -> None:
        self.vao.release()
        self.prog.release()


def _gl_times(scene, plans: dict, size: int, repeat: int):
    from hlslc.run.gl import get_context

    ctx = get_context()
    color = ctx.renderbuffer((size, size), 4, dtype="f4")
    fbo = ctx.framebuffer([color])
    passes = {k: _GLPass(scene, p, size) for k, p in plans.items()}
    imgs = {}
    for k, gp in passes.items():
        gp.frame(fbo)
        imgs[k] = np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32)
    ref = next(iter(imgs.values()))
    worst = max(float(np.abs(im - ref).max()) for im in imgs.values())
    med = interleaved_medians({k: (lambda gp=gp: gp.frame(fbo)) for k, gp in passes.items()},
                              repeat)
    for gp in passes.values():
        gp.release()
    fbo.release()
    color.release()
    return {k: v * 1e9 / (size * size) for k, v in med.items()}, worst


class _GLScene:
    """The scene's draws on GL with the programs (and scissored tiles) `render.draw_programs`
    picks (vertex and uniform buffers built once), timed from clear to glFinish: what
    per-draw and per-tile light culling change, without the per-call program links and
    readback of `render_gl`."""

    def __init__(self, scene, p, size, cull: bool) -> None:
        import moderngl

        from hlslc.layout import pack_cbuffer
        from hlslc.run.gl import get_context
        from hlslc.scene import render

        self.ctx = ctx = get_context()
        state = p.scene(scene)
        vs, ps, parts = render.draw_programs(scene, p, cull=cull, size=size)
        pieces = [(o, pair, rect) for o, mine in zip(state.objects, parts, strict=True)
                  for pair, rect in mine]
        self.programs = len({(id(a), id(b)) for _o, (a, b), _r in pieces})
        progs: dict = {}
        self.draws, self.owned = [], []
        cb_pass = state.cb_pass(*size)
        for o, (v, f), rect in pieces:
            key = (id(v), id(f))
            if key not in progs:
                progs[key] = ctx.program(vertex_shader=v.source, fragment_shader=f.source)
                self.owned.append(progs[key])
            prog = progs[key]
            values = {**cb_pass, **o.cb(), **state.materials[o.material].cb()}
            bufs = []
            for sh in (v, f):
                for name, lay in sh.cbuffer_layouts.items():
                    names = {m.name for m in lay.members}
                    data = pack_cbuffer(lay, {k: x for k, x in values.items() if k in names},
                                        partial=True)
                    buf = ctx.buffer(data or bytes(16))
                    self.owned.append(buf)
                    bufs.append((buf, sh.cbuffer_bindings[name]))
            content = []
            for sem, loc, name, _t in v.inputs:
                if loc is None or name not in prog:
                    continue
                data = o.mesh.positions if sem.startswith("POSITION") else o.mesh.normals
                vb = ctx.buffer(np.ascontiguousarray(data, np.float32).tobytes())
                self.owned.append(vb)
                content.append((vb, "3f", name))
            ib = ctx.buffer(np.asarray(o.mesh.indices, np.uint32).tobytes())
            vao = ctx.vertex_array(prog, content, index_buffer=ib, index_element_size=4)
            self.owned += [ib, vao]
            self.draws.append((vao, bufs, len(o.mesh.indices), rect))
        self.color = ctx.renderbuffer(size, 4, dtype="f4")
        self.depth = ctx.depth_renderbuffer(size)
        self.fbo = ctx.framebuffer([self.color], self.depth)
        self.owned += [self.fbo, self.color, self.depth]
        self.size = size
        self.moderngl = moderngl

    def frame(self) -> None:
        ctx = self.ctx
        self.fbo.use()
        ctx.viewport = (0, 0, *self.size)
        self.fbo.clear(0.0, 0.0, 0.0, 1.0, depth=1.0)
        ctx.enable(self.moderngl.DEPTH_TEST)
        for vao, bufs, n, rect in self.draws:
            for buf, binding in bufs:
                buf.bind_to_uniform_block(binding)
            ctx.scissor = rect
            vao.render(self.moderngl.TRIANGLES, vertices=n)
        ctx.scissor = None
        ctx.finish()
        ctx.disable(self.moderngl.DEPTH_TEST)

    def image(self) -> np.ndarray:
        self.frame()
        return np.frombuffer(self.fbo.read(components=4, dtype="f4"), np.float32)

    def release(self) -> None:
        for o in reversed(self.owned):
            o.release()


def gl_culling(scene, size, repeat: int):
    """Per-draw and per-tile light culling on GL: (ms culled, ms not culled, programs each,
    max diff)."""
    from hlslc.scene.specialize import plan

    p = plan(scene)
    sides = {"cull": _GLScene(scene, p, size, True), "nocull": _GLScene(scene, p, size, False)}
    try:
        a, b = (sides[k].image() for k in ("cull", "nocull"))
        med = interleaved_medians({k: v.frame for k, v in sides.items()}, repeat)
        return (med["cull"] * 1e3, med["nocull"] * 1e3, sides["cull"].programs,
                sides["nocull"].programs, float(np.abs(a - b).max()))
    finally:
        for v in sides.values():
            v.release()


_SPHERE = """
[scene]
name = "sphere"
ambient = [0.1, 0.1, 0.12, 1.0]
[camera]
eye = [0.0, 1.0, -3.2]
target = [0.0, 0.0, 0.0]
[[lights]]
type = "directional"
direction = [0.57735, -0.57735, 0.57735]
strength = [0.9, 0.9, 0.9]
[materials.glossy]
diffuse_albedo = [0.7, 0.3, 0.2, 1.0]
fresnel_r0 = [0.05, 0.05, 0.05]
roughness = 0.15
[[objects]]
mesh = "sphere"
material = "glossy"
params = { radius = 1.0, slices = %d, stacks = %d }
"""


def tessellation_table(size: int = 256) -> list[str]:
    """Per-vertex against per-pixel lighting on a sphere as it is tessellated more finely:
    8-bit error of the per-vertex image against the per-pixel image of the finest mesh."""
    from hlslc.scene import images, render
    from hlslc.scene.schema import parse_scene
    from hlslc.scene.specialize import plan

    def draw(slices, per_vertex):
        scene = parse_scene(_SPHERE % (slices, slices // 2))
        out = render.render_gl(scene, plan(scene), (size, size), per_vertex=per_vertex)
        return scene, render.to_rgba8(out.images[0])

    _s, ref = draw(256, False)
    clear = render.to_rgba8(np.array(render.CLEAR))

    def covered(img):
        return np.abs(img.astype(int) - clear).max(-1) > 0

    rows = ["| slices x stacks | vertices | per-vertex: mean / p99 / max error | "
            "per-pixel: mean / max error | per-vertex, NumPy vs GL (max steps) |",
            "|---|---|---|---|---|"]
    for slices in (8, 16, 32, 64, 128):
        scene, pv = draw(slices, True)
        _s, pp = draw(slices, False)
        both = covered(ref) & covered(pp)  # shading error, not the silhouette's
        ev = images.diff_steps(pv, ref)[both]
        ep = images.diff_steps(pp, ref)[both]
        pv_np = render.to_rgba8(render.render_numpy(scene, plan(scene), (size, size),
                                                    per_vertex=True))
        rows.append(f"| {slices} x {slices // 2} | {len(scene.objects[0].mesh.positions)} | "
                    f"{ev.mean():.2f} / {np.percentile(ev, 99):.0f} / {ev.max()} | "
                    f"{ep.mean():.2f} / {ep.max()} | {images.diff_steps(pv, pv_np).max()} |")
    return rows


def run(quick: bool = False) -> str:
    from hlslc.scene.schema import load_scene
    from hlslc.scene.specialize import plan

    steady = steady_allocator()
    np_size = (384, 288) if quick else (640, 480)
    gl_size = 512 if quick else 1024
    repeat = 3 if quick else 7
    kn = 1 << (18 if quick else 20)
    base = load_scene(os.path.join(SCENES, "litcolumns.toml"))
    named = {name: load_scene(os.path.join(SCENES, f"{name}.toml"))
             for name in ("litcolumns", "one_light", "local_lights")}
    # -- every measurement first, then the page (the summary table needs them all) --------
    kernel = {}
    for name, scene in named.items():
        plans = {"spec": plan(scene), "exact": plan(scene), "generic": plan(scene, generic=True)}
        kernel[name] = _kernel_times(scene, plans, kn, repeat)
    scenes = {}
    for name, scene in named.items():
        plans = {"spec": plan(scene), "generic": plan(scene, generic=True)}
        scenes[name] = (plans["spec"].counts, _numpy_times(scene, plans, np_size, repeat),
                        _gl_times(scene, plans, gl_size, repeat))
    local = named["local_lights"]
    nocull = plan(local)
    nocull.cull = False
    t_c, d_c = _numpy_times(local, {"cull": plan(local), "nocull": nocull}, np_size, repeat)
    each, union = in_range_fractions(local, np_size)
    gl_cull = {size: gl_culling(local, size, repeat)
               for size in ((640, 480),) + (() if quick else ((1024, 768),))}

    def ratio(t, a="generic", b="spec"):
        return t[a] / t[b]

    k3, k1 = kernel["litcolumns"][0], kernel["one_light"][0]
    g3 = scenes["litcolumns"][2][0]
    c640 = gl_cull[(640, 480)]
    lines = [header("Scenes: specialized vs generic shading (issue 12)"), "",
             "Every speed-up of issue 12, measured side by side in this one run (each ratio "
             "of variants interleaved in the same loop, medians; the 2-core machine is "
             "shared and noisy, so ratios move by 10-30% between runs).  NumPy times are "
             "this process's CPU time, GL times wall time to glFinish (llvmpipe's threads "
             "included).  " + ("glibc's allocator was told to keep freed memory "
                               "(`steady_allocator`): without it the NumPy runtime's 128 KiB "
                               "temporaries are mmap'd and page-faulted anew, and a kernel's "
                               "time depends by 20-25% on what ran before it."
                               if steady else "glibc's mallopt was not available: NumPy "
                               "times include page faults of the runtime's temporaries."), "",
             "| what | measured | issue's target |", "|---|---|---|",
             f"| NumPy PS kernel, 3 directional lights (LitColumns), specialized vs generic "
             f"16-light | **{ratio(k3):.2f}x** | >= 6x: "
             f"{'met' if ratio(k3) >= 6 else '**not met**'} |",
             f"| NumPy PS kernel, one light | **{ratio(k1):.2f}x** | >= 8x: "
             f"{'met' if ratio(k1) >= 8 else '**not met**'} |",
             f"| GL PS, 3 directional lights, specialized vs generic | **{ratio(g3):.2f}x** | "
             f">= 1.5x: {'met' if ratio(g3) >= 1.5 else '**not met**'} |",
             f"| NumPy whole render, Local lights (1 + 4 + 4), light-range culling on vs off "
             f"| **{t_c['nocull'] / t_c['cull']:.2f}x** | shows culling's gain |",
             f"| GL whole frame, Local lights, per-draw and per-tile light culling on vs off "
             f"({640}x{480}) "
             f"| **{c640[1] / c640[0]:.2f}x** | shows culling's gain |",
             f"| `pow` with a constant exponent (passes/const_pow.py), 3-light kernel, exact "
             f"pow vs rewritten | {k3['exact'] / k3['spec']:.2f}x | -- |",
             "", "### Named scenes", "",
             f"NumPy float32: `render_numpy` over each scene's {np_size[0]}x{np_size[1]} "
             "G-buffer, ns per covered pixel (culling on).  GL: the PS over a "
             f"{gl_size}x{gl_size} full-screen pass, ns per pixel, first material.  *generic* "
             "is the 16-light uber-shader (3 + 6 + 7 slots) on the same lights.  *spec.*: the "
             "scene's light counts, static lights, pass constants and each material folded "
             "in after unrolling the light loops and inlining the calls, then `pow` with a "
             "constant exponent rewritten (`passes.pipeline.specialize(..., pow=True)`).  "
             f"Medians of {repeat} interleaved runs.", "",
             "| scene | lights (dir, point, spot) | NumPy spec. | NumPy generic | ratio | "
             "GL spec. | GL generic | ratio | max diff (8-bit / GL float) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name, (counts, (t_np, d_np), (t_gl, d_gl)) in scenes.items():
        lines.append(f"| {named[name].name} | {counts} | {t_np['spec']:.0f} | "
                     f"{t_np['generic']:.0f} | **{ratio(t_np):.2f}x** | "
                     f"{t_gl['spec']:.1f} | {t_gl['generic']:.1f} | "
                     f"**{ratio(t_gl):.2f}x** | {d_np} / {d_gl:.1e} |")
    lines += ["", f"### The PS kernel alone (NumPy float32, {kn} lanes, one material, ns/lane)",
              "", "*exact pow*: specialized, `pow` left to the runtime (np.power); "
              "*specialized*: with passes/const_pow.py.  Max diff: against the generic "
              "kernel's output (the derived bound of the rewrite, carried through "
              "Blinn-Phong, is 2.2e-5 per unit of light strength; docs/scenes.md).", "",
              "| scene | specialized | exact pow | generic | ratio | max diff (spec. / exact) |",
              "|---|---|---|---|---|---|"]
    for name, (t_k, d_k) in kernel.items():
        lines.append(f"| {named[name].name} | {t_k['spec']:.1f} | {t_k['exact']:.1f} | "
                     f"{t_k['generic']:.1f} | **{ratio(t_k):.2f}x** | "
                     f"{d_k['spec']:.1e} / {d_k['exact']:.1e} |")
    lines += ["", "### Light-range culling (Local lights: 1 directional + 4 point + 4 spot, "
              "FalloffEnd 2.5..5.5)", "",
              f"NumPy, {np_size[0]}x{np_size[1]}: each local light may reach "
              f"{100 * each:.1f}% of the covered pixels on average ({100 * union:.1f}% are "
              "within reach of at least one).  Culled, each light is its own one-light "
              "shader over its own pixels, gathered into a dense sub-batch (or several "
              "lights share a call when their pixels are few, by the cost model in "
              f"render.py): {t_c['cull']:.0f} ns/pixel against {t_c['nocull']:.0f} with the "
              f"whole 1 + 4 + 4 shader over every pixel (**{t_c['nocull'] / t_c['cull']:.2f}x**;"
              f" max diff {d_c} steps).", "",
              "GL, whole frame (every draw, clear to glFinish, no readback): per-draw light "
              "culling gives each object a program with only the local lights that can "
              "reach its bounding sphere, and the floor is drawn in 4 x 4 scissored screen "
              "tiles, each with the lights whose range can project into it.", "",
              "| size | culled ms | not culled ms | ratio | programs (culled / not) | "
              "max diff |", "|---|---|---|---|---|---|"]
    for (w, h), (a, b, pa, pb, dd) in gl_cull.items():
        lines.append(f"| {w}x{h} | {a:.1f} | {b:.1f} | **{b / a:.2f}x** | {pa} / {pb} | "
                     f"{dd:.1e} |")
    lines += ["", "### Light sweeps (LitColumns' geometry, N lights of one kind)",
              "", "| kind | N | NumPy spec. ns/px | GL spec. ns/px | NumPy generic | GL "
              "generic |", "|---|---|---|---|---|---|"]
    for kind, ns in SWEEP.items():
        for n in ns:
            scene = _with_lights(base, kind, n)
            plans = {"spec": plan(scene)}
            fits = n <= {"directional": 3, "point": 6, "spot": 7}[kind]
            if fits:
                plans["generic"] = plan(scene, generic=True)
            t_np, _ = _numpy_times(scene, plans, np_size, max(1, repeat // 2))
            t_gl, _ = _gl_times(scene, plans, gl_size, max(1, repeat // 2))
            g_np = f"{t_np['generic']:.0f}" if fits else "(does not fit)"
            g_gl = f"{t_gl['generic']:.1f}" if fits else "(does not fit)"
            lines.append(f"| {kind} | {n} | {t_np['spec']:.0f} | {t_gl['spec']:.1f} | "
                         f"{g_np} | {g_gl} |")
    lines += ["", "### Per-vertex against per-pixel lighting, by tessellation", "",
              "A glossy sphere under one light, 256x256; errors in 8-bit steps against "
              "the per-pixel image of a 256 x 128 sphere, over the pixels both meshes cover (the "
              "silhouette's own error is left out).  Per-vertex on GL and on NumPy (its VS "
              "evaluated per vertex on NumPy, the colours interpolated by GL): their largest "
              "difference is the last column.",
              "", *tessellation_table(), ""]
    return "\n".join(lines)


if __name__ == "__main__":
    import sys

    print(run(quick="--quick" in sys.argv))
