"""`hlslc render [SCENE]`: draw a scene file on GL or NumPy and write PNG/GIF frames.

Stage: command.  With no SCENE it draws the built-in LitColumns scene
(reference/scenes/litcolumns.toml).  Options: `--backend gl|numpy`, `--shader FILE`
(Default.hlsl-compatible), `--per-vertex` (reference/PerVertex.hlsl), `--size WxH`,
`--frames N` (animated scenes; frame resources count the uploads), `--generic` (the 16-light
uber-shader, no folding, no culling), `--explain` (what specialization removed), `--diff
OTHER.png` (a heatmap of the 8-bit differences next to the output) and `-o OUT.png|.gif`.

Invariants: a bad scene file is a `FILE:LINE:COL: error:` (exit 1); a bad command line is a
`hlslc: error:` (exit 2); no output overwrites the scene, the shader or the --diff image
unless it is a new file.  This module imports NumPy and the renderers only when it runs, so
`hlslc --help` stays cheap.
"""

from __future__ import annotations

import os
import sys


def default_scene() -> str:
    """reference/scenes/litcolumns.toml, wherever the reference package is installed."""
    import hlslc.reference

    return os.path.join(os.path.dirname(hlslc.reference.__file__), "scenes", "litcolumns.toml")


def add_options(p) -> None:
    p.add_argument("scene", nargs="?", default=None,
                   help="scene file (TOML; default: Luna's LitColumns)")
    p.add_argument("--backend", choices=("gl", "numpy"), default="gl")
    p.add_argument("--shader", default=None, metavar="FILE",
                   help="pixel/vertex shader (default: reference/Default.hlsl)")
    p.add_argument("--per-vertex", action="store_true", dest="per_vertex",
                   help="per-vertex lighting (reference/PerVertex.hlsl)")
    p.add_argument("--size", default="640x480", metavar="WxH")
    p.add_argument("--frames", type=int, default=1, metavar="N")
    p.add_argument("--generic", action="store_true",
                   help="the generic 16-light shader: no specialization")
    p.add_argument("--explain", action="store_true",
                   help="print what specialization removed")
    p.add_argument("--diff", default=None, metavar="OTHER.png",
                   help="also write OUT-diff.png, a heatmap against OTHER.png")
    p.add_argument("-o", dest="output", default="render.png", metavar="OUT.png")
    p.add_argument("--force", action="store_true", help="overwrite existing output files")


def _size(text: str) -> tuple[int, int]:
    from hlslc.commands.common import UsageError

    w, sep, h = text.lower().partition("x")
    if not sep or not w.isdigit() or not h.isdigit() or not (1 <= int(w) <= 8192) or \
            not (1 <= int(h) <= 8192):
        raise UsageError(f"--size {text}: expected WxH, each 1..8192 (e.g. 640x480)")
    return int(w), int(h)


def _check_outputs(paths: list[str], inputs: list[str], force: bool) -> None:
    from hlslc.commands.common import UsageError

    for path in paths:
        for src in inputs:
            if src and os.path.exists(src) and os.path.exists(path) and \
                    os.path.samefile(src, path):
                raise UsageError(f"-o {path}: refusing to overwrite the input '{src}'")
        if os.path.exists(path) and not force:
            raise UsageError(f"-o {path}: file exists (use --force to overwrite)")


def _render(args, scene, p, size):
    from hlslc.run.gl import GLUnavailable
    from hlslc.scene import render

    try:
        if args.backend == "gl":
            out = render.render_gl(scene, p, size, frames=args.frames, shader=args.shader,
                                   per_vertex=args.per_vertex)
            frames = out.images
            kib = [b / 1024 for b in out.uploads]
            print(f"render: {len(frames)} frame(s) on GL in {out.seconds:.2f} s; uploaded "
                  f"{sum(out.uploads)} bytes ({', '.join(f'{k:.1f}' for k in kib[:8])}"
                  f"{' ...' if len(kib) > 8 else ''} KiB per frame)", file=sys.stderr)
        else:
            frames = [render.render_numpy(scene, p, size, t=k / scene.fps, shader=args.shader,
                                          per_vertex=args.per_vertex)
                      for k in range(args.frames)]
    except GLUnavailable as exc:
        from hlslc.diagnostics import CompileError, Diagnostic

        raise CompileError([Diagnostic("error", str(exc), None)]) from None
    return frames


def cmd_render(args) -> int:
    from hlslc.commands.common import UsageError
    from hlslc.scene import images, render
    from hlslc.scene.schema import load_scene
    from hlslc.scene.specialize import plan

    size = _size(args.size)
    if args.frames < 1 or args.frames > 10000:
        raise UsageError(f"--frames {args.frames}: expected 1..10000")
    if args.per_vertex and args.shader:
        raise UsageError("--per-vertex and --shader go separately")
    if args.shader and not os.path.isfile(args.shader):
        raise UsageError(f"--shader {args.shader}: no such file")
    if args.diff and not os.path.isfile(args.diff):
        raise UsageError(f"--diff {args.diff}: no such file")
    path = args.scene or default_scene()
    scene = load_scene(path)
    paths = images.frame_paths(args.output, args.frames)
    stem, _ext = os.path.splitext(args.output)
    diff_path = f"{stem}-diff.png" if args.diff else None
    _check_outputs(paths + ([diff_path] if diff_path else []), [path, args.shader, args.diff],
                   args.force)
    try:
        p = plan(scene, generic=args.generic)
    except ValueError as exc:
        raise UsageError(f"--generic: {exc}") from None
    if args.explain:
        print(p.explain())
        try:
            generic = plan(scene, generic=True)
        except ValueError:  # more lights of a kind than the uber-shader has slots
            generic = None
        if not p.generic and generic is not None:
            print(render.ir_sizes(scene, p, generic, args.shader, size))
    try:
        frames = _render(args, scene, p, size)
    except ValueError as exc:  # the shader does not fit the renderer (its PS inputs, say)
        from hlslc.diagnostics import CompileError, Diagnostic

        raise CompileError([Diagnostic("error", str(exc), None)]) from None
    written = images.write_frames(args.output, frames, scene.fps)
    if diff_path:
        other = images.read_rgb8(args.diff)
        mine = render.to_rgba8(frames[0])[..., :3]
        if other.shape != mine.shape:
            raise UsageError(f"--diff {args.diff}: {other.shape[1]}x{other.shape[0]} image, "
                             f"the render is {mine.shape[1]}x{mine.shape[0]}")
        steps = images.diff_steps(mine, other)
        images.write_rgb8(diff_path, images.diff_heatmap(steps))
        print(f"diff: max {int(steps.max())} 8-bit steps, {int((steps > 1).sum())} pixels "
              f"over 1 step, written to {diff_path}", file=sys.stderr)
    print(f"wrote {written[0]}" + (f" ... {written[-1]}" if len(written) > 1 else ""),
          file=sys.stderr)
    return 0
