"""The pictures of docs/scenes.md: `python -m hlslc.scene.pictures [OUT_DIR]`.

Stage: documentation (runs the scene renderers; changes nothing else).  Writes, at 640x480
(OUT_DIR defaults to docs/images):

* scene_litcolumns_gl.png, scene_litcolumns_numpy.png and scene_gl_numpy_diff.png: Luna's
  LitColumns on both backends and the heatmap of their difference;
* scene_local_lights.png: the Local lights scene (GL);
* scene_pervertex.png (GL), scene_pervertex_numpy.png and scene_vertex_pixel_diff.png:
  per-vertex lighting and its difference from per-pixel;
* scene_spec_generic_diff.png (GL) and scene_spec_generic_diff_numpy.png: specialized
  against the generic 16-light shader.

and prints one line of numbers per difference (largest step, pixels over one step), which
docs/scenes.md quotes.  Heatmaps are `images.diff_heatmap` of 8-bit steps.
"""

from __future__ import annotations

import os
import sys

import numpy as np

SIZE = (640, 480)


def _steps(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    from hlslc.scene import images, render

    return images.diff_steps(render.to_rgba8(a)[..., :3], render.to_rgba8(b)[..., :3])


def write_pictures(out: str) -> list[str]:
    from hlslc.scene import images, render
    from hlslc.scene.schema import load_scene
    from hlslc.scene.specialize import plan

    scenes = os.path.join(render.REFERENCE, "scenes")
    os.makedirs(out, exist_ok=True)
    lines = []

    def save(name, img):
        images.write_rgb8(os.path.join(out, name), render.to_rgba8(img)[..., :3])

    def diff(name, a, b, what):
        steps = _steps(a, b)
        images.write_rgb8(os.path.join(out, name), images.diff_heatmap(steps))
        lines.append(f"{what}: max {int(steps.max())} steps, {int((steps > 1).sum())} of "
                     f"{steps.size} pixels over 1 step, max float diff "
                     f"{float(np.abs(a - b)[..., :3].max()):.1e}")

    lit = load_scene(os.path.join(scenes, "litcolumns.toml"))
    spec, gen = plan(lit), plan(lit, generic=True)
    gl = render.render_gl(lit, spec, SIZE).images[0]
    npy = render.render_numpy(lit, spec, SIZE)
    save("scene_litcolumns_gl.png", gl)
    save("scene_litcolumns_numpy.png", npy)
    diff("scene_gl_numpy_diff.png", gl, npy, "LitColumns, GL vs NumPy")
    pv_gl = render.render_gl(lit, spec, SIZE, per_vertex=True).images[0]
    pv_np = render.render_numpy(lit, spec, SIZE, per_vertex=True)
    save("scene_pervertex.png", pv_gl)
    save("scene_pervertex_numpy.png", pv_np)
    diff("scene_vertex_pixel_diff.png", gl, pv_gl, "LitColumns, per-pixel vs per-vertex (GL)")
    lines.append(f"LitColumns per-vertex, GL vs NumPy: max {int(_steps(pv_gl, pv_np).max())} "
                 f"steps, max float diff {float(np.abs(pv_gl - pv_np).max()):.1e}")
    diff("scene_spec_generic_diff.png", gl, render.render_gl(lit, gen, SIZE).images[0],
         "LitColumns, specialized vs generic (GL)")
    diff("scene_spec_generic_diff_numpy.png", npy, render.render_numpy(lit, gen, SIZE),
         "LitColumns, specialized vs generic (NumPy)")
    local = load_scene(os.path.join(scenes, "local_lights.toml"))
    save("scene_local_lights.png", render.render_gl(local, plan(local), SIZE).images[0])
    return lines


if __name__ == "__main__":
    for line in write_pictures(sys.argv[1] if len(sys.argv) > 1 else "docs/images"):
        print(line)
