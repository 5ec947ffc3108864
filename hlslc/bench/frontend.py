"""Front-end benchmark: preprocess + parse + check of the reference shader, in-process and as
a whole `hlslc compile --target ir` process next to `glslangValidator -D -V` on the same file.

Targets (issue 2): in-process parse and check of reference/Default.hlsl <= 20 ms warm; the
whole process <= 1.5x glslangValidator's time, both measured in this one run.
"""

from __future__ import annotations

import compileall
import os
import shutil
import sys
import tempfile

from hlslc.bench import REPO_ROOT, header
from hlslc.bench.timing import best_and_median, ms, process_medians

SHADER = os.path.join(REPO_ROOT, "reference", "Default.hlsl")


def _stage_times(repeat: int) -> dict[str, float]:
    from hlslc.compiler import Options, read_source
    from hlslc.diagnostics import Diagnostics
    from hlslc.front.lower import lower
    from hlslc.front.parser import parse
    from hlslc.preprocess import preprocess

    opts = Options(entry="PS", profile="ps_5_0")
    state: dict[str, object] = {}

    def pre():
        diags = Diagnostics()
        src = read_source(SHADER, diags)
        state["pre"] = preprocess(src, defines={}, undefines=[], include_dirs=[],
                                  allow_any_include=False, cwd=os.getcwd(), diags=diags)

    def par():
        p = state["pre"]
        state["tu"] = parse(p.text, p.origin, Diagnostics())

    def low():
        lower(state["tu"], Diagnostics(), entry=opts.entry, stage=opts.stage)

    out = {}
    for name, fn in (("preprocess", pre), ("parse", par), ("check + lower", low)):
        out[name] = best_and_median(fn, repeat, warmup=3)[1]
    return out


def run(quick: bool = False) -> str:
    from hlslc.compiler import Options, compile_file

    repeat = 10 if quick else 40
    opts = Options(entry="PS", profile="ps_5_0")
    _, total = best_and_median(lambda: compile_file(SHADER, opts), repeat, warmup=3)
    stages = _stage_times(repeat)

    lines = [header("Front end: parse and check"), ""]
    lines.append(f"`reference/Default.hlsl` (PS, default defines), in-process, warm, median of "
                 f"{repeat}:\n")
    lines.append("| stage | median |")
    lines.append("|---|---|")
    for name, t in stages.items():
        lines.append(f"| {name} | {ms(t)} |")
    verdict = "meets" if total <= 0.020 else "MISSES"
    lines.append(f"| **whole compile_file** | **{ms(total)}** ({verdict} the 20 ms target) |")

    glslang = shutil.which("glslangValidator")
    if glslang:
        # .pyc files make imports fast; the environment may forbid writing them lazily
        # (PYTHONDONTWRITEBYTECODE), so compile them once up front, as an installer would.
        import hlslc

        compileall.compile_dir(os.path.dirname(hlslc.__file__), quiet=1)
        prepeat = 10 if quick else 30
        with tempfile.TemporaryDirectory() as tmp:
            # The console script next to the interpreter is what a user runs (`-m` adds runpy).
            script = os.path.join(os.path.dirname(sys.executable), "hlslc")
            hlslc_cmd = [script] if os.path.exists(script) else [sys.executable, "-m", "hlslc"]
            cmds = {
                "hlslc": hlslc_cmd + ["compile", SHADER, "-E", "PS", "-T", "ps_5_0", "--target",
                                      "ir", "-o", os.path.join(tmp, "ps.ir")],
                "glslangValidator": [glslang, "-D", "-V", "-S", "frag", "-e", "PS", SHADER,
                                     "-o", os.path.join(tmp, "ps.spv")],
                "python (empty)": [sys.executable, "-c", "pass"],
            }
            med = process_medians(cmds, prepeat)
        ratio = med["hlslc"] / med["glslangValidator"]
        lines.append("")
        lines.append(f"Whole processes, median of {prepeat} interleaved runs "
                     f"(`{' '.join(os.path.basename(c) for c in hlslc_cmd)}` from "
                     f"`{sys.prefix}`):\n")
        lines.append("| command | median |")
        lines.append("|---|---|")
        for name, t in med.items():
            lines.append(f"| {name} | {ms(t)} |")
        verdict = "meets" if ratio <= 1.5 else "MISSES"
        lines.append(f"\nhlslc / glslangValidator = **{ratio:.2f}x** ({verdict} the 1.5x "
                     "target).  The empty interpreter's start-up is part of hlslc's time.")
    return "\n".join(lines) + "\n"
