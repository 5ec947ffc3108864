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
    the kernel the issue's 6.2x / 8.7x figures compare."""
    from hlslc.bench.numpy_bench import lanes
    from hlslc.scene import render

    inputs = lanes(n)
    mat = next(iter(scene.materials.values()))
    runs = {}
    for k, p in plans.items():
        folded = None if p.generic else {**p.pass_constants,
                                         **p.material_constants.get(mat.name, {})}
        module = render.compile_entry(render.DEFAULT_SHADER, "PS", p.defines, folded)
        values = {**p.scene(scene).cb_pass(640, 480), **mat.cb()}
        count = sum(p.counts)
        runs[k] = (lambda m=module, v=values, c=count:
                   render.evaluate_ps(m, inputs, v, "float32", c))
    outs = {k: fn() for k, fn in runs.items()}
    ref = next(iter(outs.values()))
    worst = max(float(np.abs(o - ref).max()) for o in outs.values())
    med = interleaved_medians(runs, repeat, clock=time.process_time)
    return {k: v * 1e9 / n for k, v in med.items()}, worst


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
            "per-pixel: mean / max error |", "|---|---|---|---|"]
    for slices in (8, 16, 32, 64, 128):
        scene, pv = draw(slices, True)
        _s, pp = draw(slices, False)
        both = covered(ref) & covered(pp)  # shading error, not the silhouette's
        ev = images.diff_steps(pv, ref)[both]
        ep = images.diff_steps(pp, ref)[both]
        rows.append(f"| {slices} x {slices // 2} | {len(scene.objects[0].mesh.positions)} | "
                    f"{ev.mean():.2f} / {np.percentile(ev, 99):.0f} / {ev.max()} | "
                    f"{ep.mean():.2f} / {ep.max()} |")
    return rows


def run(quick: bool = False) -> str:
    from hlslc.scene.schema import load_scene
    from hlslc.scene.specialize import plan

    np_size = (384, 288) if quick else (640, 480)
    gl_size = 512 if quick else 1024
    repeat = 3 if quick else 7
    base = load_scene(os.path.join(SCENES, "litcolumns.toml"))
    lines = [header("Scenes: specialized vs generic shading (issue 12)"), "",
             f"NumPy float32: `render_numpy` over LitColumns' {np_size[0]}x{np_size[1]} "
             "G-buffer, ns per covered pixel.  GL: the PS over a "
             f"{gl_size}x{gl_size} full-screen pass, ns per pixel.  Medians of {repeat} "
             "interleaved runs (NumPy: CPU time of this process, which the other processes "
             "of a shared machine disturb less than wall time; GL: wall time to glFinish, "
             "llvmpipe's threads included); *generic* is the 16-light uber-shader "
             "(3 + 6 + 7 slots) on the same lights.  *spec.*: the scene's light counts, "
             "static lights, pass constants and (NumPy) each material folded in after "
             "unrolling the light loops and inlining the calls (`passes.pipeline."
             "specialize`).", "",
             "### Named scenes", "",
             "| scene | lights (dir, point, spot) | NumPy spec. | NumPy generic | ratio | "
             "GL spec. | GL generic | ratio | max diff (8-bit / GL float) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name in ("litcolumns", "one_light", "local_lights"):
        scene = load_scene(os.path.join(SCENES, f"{name}.toml"))
        plans = {"spec": plan(scene), "generic": plan(scene, generic=True)}
        t_np, d_np = _numpy_times(scene, plans, np_size, repeat)
        t_gl, d_gl = _gl_times(scene, plans, gl_size, repeat)
        lines.append(f"| {scene.name} | {plans['spec'].counts} | {t_np['spec']:.0f} | "
                     f"{t_np['generic']:.0f} | **{t_np['generic'] / t_np['spec']:.2f}x** | "
                     f"{t_gl['spec']:.1f} | {t_gl['generic']:.1f} | "
                     f"**{t_gl['generic'] / t_gl['spec']:.2f}x** | {d_np} / {d_gl:.1e} |")
        if name == "local_lights":
            nocull = plan(scene)
            nocull.cull = False
            t_c, d_c = _numpy_times(scene, {"cull": plans["spec"], "nocull": nocull},
                                    np_size, repeat)
            culling = (f"Light-range culling on NumPy (Local lights, 1 + 4 + 4 lights with "
                       f"FalloffEnd 2.5..5.5): {t_c['cull']:.0f} ns/pixel culled vs "
                       f"{t_c['nocull']:.0f} specialized without culling "
                       f"(**{t_c['nocull'] / t_c['cull']:.2f}x**; max diff {d_c} steps).")
    kn = 1 << (18 if quick else 20)
    lines += ["", culling, "", f"### The PS kernel alone (NumPy float32, {kn} lanes, one "
              "material, ns/lane)", "", "| scene | specialized | generic | ratio | max diff |",
              "|---|---|---|---|---|"]
    for name in ("litcolumns", "one_light", "local_lights"):
        scene = load_scene(os.path.join(SCENES, f"{name}.toml"))
        plans = {"spec": plan(scene), "generic": plan(scene, generic=True)}
        t_k, d_k = _kernel_times(scene, plans, kn, repeat)
        lines.append(f"| {scene.name} | {t_k['spec']:.1f} | {t_k['generic']:.1f} | "
                     f"**{t_k['generic'] / t_k['spec']:.2f}x** | {d_k:.1e} |")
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
              "A glossy sphere under one light, 256x256 on GL; errors in 8-bit steps against "
              "the per-pixel image of a 256 x 128 sphere, over the pixels both meshes cover (the "
              "silhouette's own error is left out).",
              "", *tessellation_table(), ""]
    return "\n".join(lines)


if __name__ == "__main__":
    import sys

    print(run(quick="--quick" in sys.argv))
