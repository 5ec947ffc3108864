"""Front-end benchmark: the in-process stages on reference/Default.hlsl, and `hlslc compile` as
a user runs it -- whole processes from a fresh non-editable install with bytecode -- next to
glslangValidator + spirv-cross translating the same file to GLSL.

Targets: in-process parse and check of Default.hlsl <= 20 ms warm (issue 2); the whole
`hlslc compile --target glsl` process <= 1.0x glslangValidator + spirv-cross (issue 10), both
medians of runs interleaved in this one run, so load on the shared machine hits every command
alike.  `--target ir` and `--target numpy` are timed beside it.

Why a fresh install: this environment's editable install resolves every import through
setuptools' finder, and it sets PYTHONDONTWRITEBYTECODE, so no .pyc files exist; together they
add 100+ ms that a user's `pip install` does not have.  The benchmark copies the source tree
(so no build/ folder appears in the checkout), creates a virtual environment with this
interpreter, installs hlslc into it with pip (which compiles the bytecode; the dependencies
are left out: the compile path imports none of them, tests/test_startup.py), and times its
console script.  The baseline is two whole processes, as a user would chain them:
`glslangValidator -D -V -S frag -e PS -o ps.spv Default.hlsl`, then
`spirv-cross ps.spv --version 430`.  Where valgrind is installed, the instructions each command
executes are counted too: a measure the machine's load cannot move, to read beside the times.
"""

from __future__ import annotations

import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile

from hlslc.bench import REPO_ROOT, BenchUnavailable, header
from hlslc.bench.timing import best_and_median, ms, process_times

TARGET_RATIO = 1.0  # hlslc --target glsl / (glslangValidator + spirv-cross)

_SOURCES = ("hlslc", "reference", "conformance")  # what setup.py packages
_FILES = ("setup.py", "pyproject.toml", "README.md")


def _shader() -> str:
    from hlslc.reference import shader_path

    return str(shader_path("Default.hlsl"))


def _stage_times(repeat: int) -> dict[str, float]:
    from hlslc.compiler import Options, read_source
    from hlslc.diagnostics import Diagnostics
    from hlslc.front.lower import lower
    from hlslc.front.parser import parse
    from hlslc.preprocess import preprocess

    shader = _shader()
    opts = Options(entry="PS", profile="ps_5_0")
    state: dict[str, object] = {}

    def pre():
        diags = Diagnostics()
        src = read_source(shader, diags)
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


def _run(argv: list[str], what: str, env: dict[str, str] | None = None) -> None:
    done = subprocess.run(argv, capture_output=True, text=True, env=env)
    if done.returncode != 0:
        tail = "\n".join((done.stdout + done.stderr).strip().splitlines()[-8:])
        raise BenchUnavailable(f"{what} failed (exit {done.returncode}):\n{tail}")


def install(tmp: str) -> str:
    """A fresh virtual environment in `tmp` with hlslc installed from a copy of this
    checkout, bytecode compiled; returns its `bin` folder."""
    if not os.path.isfile(os.path.join(REPO_ROOT, "setup.py")):
        raise BenchUnavailable("the front-end benchmark installs hlslc from a source "
                               "checkout; run it from one")
    src = os.path.join(tmp, "src")
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info")
    for name in _SOURCES:
        if os.path.isdir(os.path.join(REPO_ROOT, name)):
            shutil.copytree(os.path.join(REPO_ROOT, name), os.path.join(src, name),
                            ignore=ignore)
    for name in _FILES:
        shutil.copy2(os.path.join(REPO_ROOT, name), src)
    venv = os.path.join(tmp, "venv")
    _run([sys.executable, "-m", "venv", venv], "python -m venv")
    bindir = os.path.join(venv, "bin")
    # Bytecode is what an installer leaves; this environment may forbid writing it.
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    _run([os.path.join(bindir, "python"), "-m", "pip", "install", "-q", "--no-deps", src],
         "pip install of hlslc into a fresh venv", env)
    site = glob.glob(os.path.join(venv, "lib", "python*", "site-packages", "hlslc"))
    if not site or not glob.glob(os.path.join(site[0], "__pycache__", "cli.*.pyc")):
        _run([os.path.join(bindir, "python"), "-m", "compileall", "-q", site[0] if site
              else venv], "compileall", env)
    return bindir


def _process_table(quick: bool) -> list[str]:
    glslang, spirv_cross = shutil.which("glslangValidator"), shutil.which("spirv-cross")
    if not glslang or not spirv_cross:
        return ["", "(Whole processes not timed: glslangValidator and spirv-cross are needed "
                "for the baseline.)"]
    repeat = 10 if quick else 30
    with tempfile.TemporaryDirectory(prefix="hlslc-bench-") as tmp:
        bindir = install(tmp)
        # The installed copy of the shader, so that hlslc reads only installed files.
        shader = glob.glob(os.path.join(tmp, "venv", "lib", "python*", "site-packages", "hlslc",
                                        "reference", "Default.hlsl"))[0]
        hlslc = os.path.join(bindir, "hlslc")

        def compile_to(target: str, out: str) -> list[str]:
            return [hlslc, "compile", shader, "-E", "PS", "-T", "ps_5_0", "--target", target,
                    "-o", os.path.join(tmp, out)]

        spv = os.path.join(tmp, "ps.spv")
        cmds = {
            "hlslc --target glsl": compile_to("glsl", "ps.frag"),
            "glslangValidator + spirv-cross": [
                [glslang, "-D", "-V", "-S", "frag", "-e", "PS", "-o", spv, shader],
                [spirv_cross, spv, "--version", "430", "--output", os.path.join(tmp, "x.frag")],
            ],
            "hlslc --target ir": compile_to("ir", "ps.ir"),
            "hlslc --target numpy": compile_to("numpy", "ps.py"),
            "glslangValidator alone": [glslang, "-D", "-V", "-S", "frag", "-e", "PS", "-o",
                                       spv, shader],
            "python -c pass (the venv's interpreter)": [os.path.join(bindir, "python"), "-c",
                                                        "pass"],
        }
        env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
        times = process_times(cmds, repeat, env=env, cwd=tmp)
        counts = _instruction_counts({k: cmds[k] for k in list(cmds)[:4]}, env, tmp)
    import statistics

    med = {name: statistics.median(ts) for name, ts in times.items()}
    base = med["glslangValidator + spirv-cross"]
    # Per-round ratios: each round ran every command once, back to back.
    rounds = [g / b for g, b in zip(times["hlslc --target glsl"],
                                    times["glslangValidator + spirv-cross"], strict=True)]
    ratio = med["hlslc --target glsl"] / base
    lines = ["", f"Whole processes: `hlslc compile reference/Default.hlsl -E PS -T ps_5_0` from "
             f"a fresh non-editable venv with bytecode (Python {sys.version.split()[0]}), "
             f"median of {repeat} interleaved rounds:\n",
             "| command | median | fastest | vs glslangValidator + spirv-cross |",
             "|---|---|---|---|"]
    for name, t in med.items():
        lines.append(f"| {name} | {ms(t)} | {ms(min(times[name]))} | {t / base:.2f}x |")
    verdict = "meets" if ratio <= TARGET_RATIO else "MISSES"
    fastest = min(times["hlslc --target glsl"]) / min(times["glslangValidator + spirv-cross"])
    lines.append(f"\n`--target glsl` / (glslangValidator + spirv-cross) = **{ratio:.2f}x** "
                 f"({verdict} the {TARGET_RATIO:.1f}x target).  Load from other work on the "
                 f"machine spreads single rounds: per-round ratios have median "
                 f"{statistics.median(rounds):.2f}x and range {min(rounds):.2f}-"
                 f"{max(rounds):.2f}x, and the fastest runs (the least disturbed) give "
                 f"{fastest:.2f}x.  The interpreter's own start-up is part of hlslc's time; the "
                 "compile path imports neither NumPy nor moderngl (tests/test_startup.py).")
    if counts:
        base_count = counts["glslangValidator + spirv-cross"]
        lines += ["", "Instructions executed (valgrind's callgrind, one run each): unlike the "
                  "times above, independent of the machine's load, though an instruction of "
                  "the Python interpreter and one of a C++ program do not take equal time:\n",
                  "| command | instructions | vs glslangValidator + spirv-cross |",
                  "|---|---|---|"]
        lines += [f"| {name} | {n / 1e6:.0f} M | {n / base_count:.2f}x |"
                  for name, n in counts.items()]
    return lines


def _instruction_counts(cmds: dict, env: dict[str, str], cwd: str) -> dict[str, int]:
    """Instructions each command executes (a sequence: summed), or {} without valgrind."""
    valgrind = shutil.which("valgrind")
    if not valgrind:
        return {}
    out: dict[str, int] = {}
    for name, cmd in cmds.items():
        total = 0
        for argv in [cmd] if isinstance(cmd[0], str) else cmd:
            done = subprocess.run([valgrind, "--tool=callgrind", "--callgrind-out-file=/dev/null",
                                   *argv], capture_output=True, text=True, env=env, cwd=cwd)
            found = re.search(r"Collected : (\d+)", done.stderr)
            if done.returncode != 0 or found is None:
                return {}  # valgrind cannot run here: leave the table out
            total += int(found.group(1))
        out[name] = total
    return out


def run(quick: bool = False) -> str:
    from hlslc.compiler import Options, compile_file

    shader = _shader()
    repeat = 10 if quick else 40
    opts = Options(entry="PS", profile="ps_5_0")
    _, total = best_and_median(lambda: compile_file(shader, opts), repeat, warmup=3)
    stages = _stage_times(repeat)

    lines = [header("Front end: parse and check, and the transpile command"), ""]
    lines.append(f"`reference/Default.hlsl` (PS, default defines), in-process, warm, median of "
                 f"{repeat}:\n")
    lines.append("| stage | median |")
    lines.append("|---|---|")
    for name, t in stages.items():
        lines.append(f"| {name} | {ms(t)} |")
    verdict = "meets" if total <= 0.020 else "MISSES"
    lines.append(f"| **whole compile_file** | **{ms(total)}** ({verdict} the 20 ms target) |")
    lines += _process_table(quick)
    return "\n".join(lines) + "\n"
