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
interpreter, installs hlslc and its dependencies into it with pip (which compiles the
bytecode), and times its console script.  The baseline is two whole processes, as a user
would chain them: `glslangValidator -D -V -S frag -e PS -o ps.spv Default.hlsl`, then
`spirv-cross ps.spv --version 430`.  Each `hlslc compile` row is timed twice: as a first run
(the benchmark's own compile cache emptied before each run: a miss that writes its entry) and
repeated (served from the cache); the target is read on both and reported for both.  `layout
--json` and `check --hazards` are timed in the same rounds.  Where valgrind is installed, the
instructions each command executes are counted too: a measure the machine's load cannot move,
to read beside the times.
"""

from __future__ import annotations

import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

from hlslc.bench import REPO_ROOT, BenchUnavailable, header
from hlslc.bench.timing import best_and_median, ms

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
    # With its dependencies, as a user installs it (`check --hazards` uses NumPy; the compile
    # path imports none of them, tests/test_startup.py).
    _run([os.path.join(bindir, "python"), "-m", "pip", "install", "-q", src],
         "pip install of hlslc and its dependencies into a fresh venv", env)
    site = glob.glob(os.path.join(venv, "lib", "python*", "site-packages", "hlslc"))
    if not site or not glob.glob(os.path.join(site[0], "__pycache__", "cli.*.pyc")):
        _run([os.path.join(bindir, "python"), "-m", "compileall", "-q", site[0] if site
              else venv], "compileall", env)
    return bindir


def _timed_rounds(commands: dict[str, tuple[list[list[str]], object]], repeat: int,
                  env: dict[str, str], cwd: str) -> tuple[dict[str, list[float]],
                                                       dict[str, list[float]]]:
    """(wall times, CPU times) in seconds of each command, `repeat` interleaved rounds after
    one untimed round.  A command is (argv lists run one after the other and timed together,
    a callable run untimed before each run or None): the first-run rows empty the compile
    cache before each of their runs, so every timed run is a real miss."""
    import resource

    def cpu() -> float:
        r = resource.getrusage(resource.RUSAGE_CHILDREN)
        return r.ru_utime + r.ru_stime

    wall: dict[str, list[float]] = {name: [] for name in commands}
    used: dict[str, list[float]] = {name: [] for name in commands}
    for round_ in range(repeat + 1):
        for name, (argvs, before) in commands.items():
            if before is not None:
                before()
            c0, t0 = cpu(), time.perf_counter()
            for argv in argvs:
                done = subprocess.run(argv, capture_output=True, env=env, cwd=cwd)
                if done.returncode != 0:
                    raise BenchUnavailable(f"{name} failed (exit {done.returncode}):\n"
                                           f"{done.stderr.decode(errors='replace')[-2000:]}")
            t1, c1 = time.perf_counter(), cpu()
            if round_:
                wall[name].append(t1 - t0)
                used[name].append(c1 - c0)
    return wall, used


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
        cache_root = os.path.join(tmp, "cache")  # HLSLC_CACHE_DIR: this run's own cache

        def empty_cache() -> None:
            shutil.rmtree(cache_root, ignore_errors=True)

        def compile_to(target: str, out: str) -> list[list[str]]:
            return [[hlslc, "compile", shader, "-E", "PS", "-T", "ps_5_0", "--target", target,
                     "-o", os.path.join(tmp, out)]]

        spv = os.path.join(tmp, "ps.spv")
        baseline = [[glslang, "-D", "-V", "-S", "frag", "-e", "PS", "-o", spv, shader],
                    [spirv_cross, spv, "--version", "430", "--output", os.path.join(tmp, "x.frag")]]
        cmds: dict[str, tuple[list[list[str]], object]] = {
            "hlslc --target glsl, first run": (compile_to("glsl", "ps.frag"), empty_cache),
            "hlslc --target glsl, repeated (cached)": (compile_to("glsl", "ps.frag"), None),
            "glslangValidator + spirv-cross": (baseline, None),
            "hlslc --target ir, first run": (compile_to("ir", "ps.ir"), empty_cache),
            "hlslc --target ir, repeated (cached)": (compile_to("ir", "ps.ir"), None),
            "hlslc --target numpy, first run": (compile_to("numpy", "ps.py"), empty_cache),
            "hlslc --target numpy, repeated (cached)": (compile_to("numpy", "ps.py"), None),
            "glslangValidator alone": (baseline[:1], None),
            "python -c pass (the venv's interpreter)": (
                [[os.path.join(bindir, "python"), "-c", "pass"]], None),
            "hlslc layout --json": ([[hlslc, "layout", shader, "--json"]], None),
            "hlslc check --hazards": ([[hlslc, "check", shader, "-E", "PS", "-T", "ps_5_0",
                                        "--hazards"]], None),
        }
        env = {k: v for k, v in os.environ.items()
               if k not in ("PYTHONPATH", "PYTHONHOME") and not k.startswith("HLSLC_")}
        env["HLSLC_CACHE_DIR"] = cache_root
        times, cpu = _timed_rounds(cmds, repeat, env, tmp)
        counted = ("hlslc --target glsl, first run", "hlslc --target glsl, repeated (cached)",
                   "glslangValidator + spirv-cross", "hlslc --target ir, first run",
                   "hlslc --target numpy, first run")
        counts = _instruction_counts({k: cmds[k] for k in counted}, env, tmp)
    import statistics

    med = {name: statistics.median(ts) for name, ts in times.items()}
    cpu_med = {name: statistics.median(ts) for name, ts in cpu.items()}
    base_name = "glslangValidator + spirv-cross"
    base, base_cpu = med[base_name], cpu_med[base_name]
    lines = ["", f"Whole processes: `hlslc compile reference/Default.hlsl -E PS -T ps_5_0` from "
             f"a fresh non-editable venv with bytecode (Python {sys.version.split()[0]}), "
             f"median of {repeat} interleaved rounds.  *First run*: the compile cache "
             "emptied before each run, so it is a miss that writes its entry (what a new or "
             "changed shader costs); *repeated*: the same command again, served from the cache "
             "(below).  CPU = user + system time of the "
             "processes, which the machine's load moves less than wall time.\n",
             "| command | wall (median) | vs baseline | CPU (median) | vs baseline |",
             "|---|---|---|---|---|"]
    for name, t in med.items():
        lines.append(f"| {name} | {ms(t)} | {t / base:.2f}x | {ms(cpu_med[name])} | "
                     f"{cpu_med[name] / base_cpu:.2f}x |")
    lines.append("")
    for label, name in (("first run", "hlslc --target glsl, first run"),
                        ("repeated (cached)", "hlslc --target glsl, repeated (cached)")):
        ratio = med[name] / base
        rounds = [g / b for g, b in zip(times[name], times[base_name], strict=True)]
        verdict = "meets" if ratio <= TARGET_RATIO else "MISSES"
        lines.append(f"- `--target glsl` {label} / (glslangValidator + spirv-cross) = "
                     f"**{ratio:.2f}x** wall ({verdict} the {TARGET_RATIO:.1f}x target), "
                     f"{cpu_med[name] / base_cpu:.2f}x CPU; per-round wall ratios: median "
                     f"{statistics.median(rounds):.2f}x, range {min(rounds):.2f}-"
                     f"{max(rounds):.2f}x.")
    first = med["hlslc --target glsl, first run"] / base
    cached = med["hlslc --target glsl, repeated (cached)"] / base
    if first > TARGET_RATIO >= cached:
        lines.append(f"\nSo the {TARGET_RATIO:.1f}x target is met **only when the cache serves "
                     f"the run**: a shader compiled for the first time, or changed, takes "
                     f"{first:.2f}x.")
    lines.append("\nThe interpreter's own start-up is part of hlslc's time; the compile path "
                 "imports neither NumPy nor moderngl (tests/test_startup.py).  `layout --json` "
                 "and `check --hazards` are timed beside them (no cache: they always run).")
    lines.append("\nThe compile cache (hlslc/commands/compile_cache.py): a repeated `hlslc "
                 "compile` of unchanged inputs still runs the preprocessor, then reads the "
                 "output a first run stored, keyed by a SHA-256 of the preprocessed text, its "
                 "origin map and every file it names, the command line, hlslc's and Python's "
                 "versions and the `HLSLC_*` environment; an entry is also dropped when any "
                 "hlslc module file it was made with changed.  It is per user "
                 "($HLSLC_CACHE_DIR, else ~/.cache/hlslc), written atomically, and off with "
                 "`--no-cache` or HLSLC_CACHE=0.  A first run pays for everything, the entry's "
                 "write included: that is the number to read for a shader compiled once.")
    if counts:
        base_count = counts[base_name]
        lines += ["", "Instructions executed (valgrind's callgrind, one run each): unlike the "
                  "times above, independent of the machine's load, though an instruction of "
                  "the Python interpreter and one of a C++ program do not take equal time:\n",
                  "| command | instructions | vs glslangValidator + spirv-cross |",
                  "|---|---|---|"]
        lines += [f"| {name} | {n / 1e6:.0f} M | {n / base_count:.2f}x |"
                  for name, n in counts.items()]
    return lines


def _instruction_counts(cmds: dict, env: dict[str, str], cwd: str) -> dict[str, int]:
    """Instructions each command executes (its argv lists summed; its `before` run first),
    or {} without valgrind."""
    valgrind = shutil.which("valgrind")
    if not valgrind:
        return {}
    out: dict[str, int] = {}
    for name, (argvs, before) in cmds.items():
        if before is not None:
            before()
        total = 0
        for argv in argvs:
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
