"""`hlslc accuracy FILE -E PS [--scene SCENE] [--size WxH] [-o DIR]`: the accuracy/time study
of `hlslc.bench.accuracy` on a user's shader and scene.

Stage: commands, over `hlslc.bench.accuracy`.  Writes DIR/accuracy.json (every measurement),
DIR/accuracy.md (the table and the recommendation), DIR/accuracy_frontier.png and a heatmap
per frontier point (when matplotlib is installed; the command says so when it is not), and
prints the table.  Invariants: bad arguments are usage errors before anything runs; a file
already in DIR is replaced only with --force (nothing the user gave is overwritten silently);
the shader must compile with -E as a pixel shader reading POSITION/NORMAL (what the G-buffer
provides), and errors in it are reported as `FILE:LINE:COL: error:`.
"""

from __future__ import annotations

import json
import os
import sys

from hlslc.commands.common import UsageError

OUTPUTS = ("accuracy.json", "accuracy.md", "accuracy_frontier.png")


def add_options(p) -> None:
    p.add_argument("file", help="HLSL source with the pixel shader")
    p.add_argument("-E", dest="entry", default="PS", help="pixel shader entry (default PS)")
    p.add_argument("--scene", default=None, metavar="SCENE.toml",
                   help="scene file (default: reference/scenes/local_lights.toml)")
    p.add_argument("--size", default="256x256", metavar="WxH")
    p.add_argument("-o", dest="output", default="accuracy", metavar="DIR")
    p.add_argument("--repeat", type=int, default=3, metavar="K",
                   help="timed runs per configuration (median)")
    p.add_argument("--per-vertex-shader", default=None, metavar="FILE",
                   help="a per-vertex variant of FILE (VS+PS) for the per-vertex renders")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--force", action="store_true", help="replace files already in DIR")


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(x) for x in text.lower().split("x"))
    except ValueError:
        raise UsageError(f"--size must be WxH, e.g. 256x256, not '{text}'") from None
    if not (1 <= w <= 4096 and 1 <= h <= 4096):
        raise UsageError("--size must be between 1x1 and 4096x4096")
    return w, h


def cmd_accuracy(args) -> int:
    from hlslc.bench import accuracy as study_mod
    from hlslc.compiler import Options, compile_file
    from hlslc.scene.render import REFERENCE
    from hlslc.scene.schema import load_scene

    size = _size(args.size)
    if args.repeat < 1:
        raise UsageError("--repeat must be at least 1")
    if args.entry != "PS":
        raise UsageError("the scene renderer calls the pixel shader 'PS'; name it PS (-E PS)")
    for path, what in ((args.file, "shader"), (args.scene, "scene"),
                       (args.per_vertex_shader, "per-vertex shader")):
        if path is not None and not os.path.isfile(path):
            raise UsageError(f"{what} file '{path}' does not exist")
    scene = args.scene or os.path.join(REFERENCE, "scenes", "local_lights.toml")
    load_scene(scene)  # scene errors first, as FILE:LINE:COL
    shader = os.path.abspath(args.file)
    compile_file(shader, Options(entry="PS", profile="ps_5_0", include_dirs=[REFERENCE]))
    out = args.output
    if os.path.exists(out) and not os.path.isdir(out):
        raise UsageError(f"-o '{out}' exists and is not a folder")
    taken = [f for f in OUTPUTS if os.path.exists(os.path.join(out, f))]
    if taken and not args.force:
        raise UsageError(f"'{out}' already holds {', '.join(taken)}; pass --force to replace")
    os.makedirs(out, exist_ok=True)
    pv = os.path.abspath(args.per_vertex_shader) if args.per_vertex_shader else None
    s = study_mod.study(shader, os.path.abspath(scene), size, repeat=args.repeat,
                        progress=not args.no_progress, per_vertex_shader=pv)
    images = study_mod.write_plots(s, out)
    if not images:
        print("hlslc: note: matplotlib is not installed: no plot or heatmaps written "
              "(pip install hlslc[plots])", file=sys.stderr)
    with open(os.path.join(out, "accuracy.json"), "w", encoding="utf-8") as fh:
        json.dump(study_mod.to_json(s), fh, indent=1, default=float)
    text = "# Accuracy against time\n\n" + study_mod.markdown(s, images, out)
    with open(os.path.join(out, "accuracy.md"), "w", encoding="utf-8") as fh:
        fh.write(text)
    print(study_mod.table(s))
    print()
    print(study_mod.recommendation_table(s))
    print(f"\nwrote {out}/accuracy.md, accuracy.json"
          f"{' and ' + str(len(images)) + ' images' if images else ''} in {s.seconds:.1f} s")
    return 0
