"""The `hlslc` command: argument parsing and the error boundary.

Flags follow dxc (`-E -T -D -I -o`).  Exit codes: 0 success (warnings allowed), 1 errors in the
input, 2 a bad command line (argparse's own convention), 3 an internal error.  No Python
traceback ever reaches the user: `main` catches everything at this one boundary.
Each subcommand's work lives in its stage's module; this file only wires arguments to it.
"""

from __future__ import annotations

import argparse
import functools
import gc
import os
import sys
from importlib import import_module

from hlslc import __version__
from hlslc.compiler import Options, stage_of_profile
from hlslc.diagnostics import CompileError

BUG_REPORT = "hlslc: internal error; please report it with the input that caused it"

# --target NAME -> "module:function" taking (module, args) and returning the output text.
TARGETS = {
    "ir": "hlslc.ir.printer:dump_for_cli",
    "glsl": "hlslc.back.glsl:emit_for_cli",
    "numpy": "hlslc.back.numpy:emit_for_cli",
}

# subcommand -> "module:function" taking args and returning an exit code.
COMMANDS = {
    "compile": "hlslc.cli:cmd_compile",
    "layout": "hlslc.layout_cli:cmd_layout",
    "eval": "hlslc.run.evaluate:cmd_eval",
    "bench": "hlslc.bench:cmd_bench",
}


class UsageError(Exception):
    """A bad command line found after argparse (exit 2)."""


def _resolve(spec: str):
    mod, _, fn = spec.partition(":")
    return getattr(import_module(mod), fn)


def _add_source_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", help="HLSL source file")
    p.add_argument("-D", dest="defines", action="append", default=[], metavar="NAME[=VALUE]")
    p.add_argument("-U", dest="undefines", action="append", default=[], metavar="NAME")
    p.add_argument("-I", dest="include_dirs", action="append", default=[], metavar="DIR")
    p.add_argument("--allow-any-include", action="store_true",
                   help="allow #include of files outside the source tree and -I folders")
    major = p.add_mutually_exclusive_group()
    major.add_argument("-Zpc", dest="major", action="store_const", const="column",
                       help="pack matrices column-major by default (the default)")
    major.add_argument("-Zpr", dest="major", action="store_const", const="row",
                       help="pack matrices row-major by default")


class _Formatter(argparse.HelpFormatter):
    """argparse's formatter, minus its `import shutil` (4 ms of every process) for the width."""

    def __init__(self, prog: str) -> None:
        try:
            width = os.get_terminal_size().columns - 2
        except OSError:
            width = 78
        super().__init__(prog, width=max(40, width))


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="hlslc", description="HLSL to GLSL/NumPy transpiler and conformance harness",
        formatter_class=_Formatter)
    parser.add_argument("--version", action="version", version=f"hlslc {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    sub.add_parser = functools.partial(sub.add_parser, formatter_class=_Formatter)

    c = sub.add_parser("compile", help="translate one entry point")
    _add_source_options(c)
    c.add_argument("-E", dest="entry", help="entry point function")
    c.add_argument("-T", dest="profile", help="profile: vs_5_0, ps_5_0, cs_5_0, ..._6_x")
    c.add_argument("--target", choices=sorted(TARGETS), default="ir")
    c.add_argument("-o", dest="output", help="output file (default: stdout)")
    c.add_argument("--glsl-version", type=int, choices=(430, 450), default=430)
    c.add_argument("--remap-depth", action="store_true",
                   help="GLSL: map D3D clip-space depth [0,1] to GL's [-1,1]")
    c.add_argument("--fp", choices=("d3d", "ieee"), default="d3d",
                   help="NumPy: floating-point rules of the emitted code")

    lay = sub.add_parser("layout", help="reflect cbuffer layouts")
    _add_source_options(lay)
    lay.add_argument("--layout", choices=("d3d", "std140", "std430"), default="d3d")
    lay.add_argument("--json", action="store_true", help="print JSON instead of a table")
    lay.add_argument("--diagram", action="store_true", help="add a byte diagram per cbuffer")

    ev = sub.add_parser("eval", help="run one function over a batch of lanes")
    _add_source_options(ev)
    ev.add_argument("-F", dest="function", required=True, help="function to evaluate")
    ev.add_argument("--backend", choices=("numpy", "gl"), default="numpy")
    ev.add_argument("--inputs", required=True, metavar="IN.npz")
    ev.add_argument("--uniforms", metavar="U.npz")
    ev.add_argument("-o", dest="output", required=True, metavar="OUT.npz")
    ev.add_argument("--dtype", choices=("float16", "float32", "float64"), default="float32")
    ev.add_argument("--fp", choices=("d3d", "ieee"), default="d3d")
    ev.add_argument("--time", action="store_true", help="print the best evaluation time")
    ev.add_argument("--repeat", type=int, default=1, metavar="K")
    ev.add_argument("--force", action="store_true", help="overwrite an existing output file")

    b = sub.add_parser("bench", help="run the benchmarks and write docs/performance.md")
    b.add_argument("which", nargs="*", help="benchmark names (default: all)")
    b.add_argument("--quick", action="store_true", help="fewer repeats and lanes")
    b.add_argument("--out", default=None, help="results folder (default: docs/)")
    return parser


def options_from_args(args: argparse.Namespace) -> Options:
    defines: dict[str, str | None] = {}
    for d in args.defines:
        name, eq, value = d.partition("=")
        if not name.isidentifier():
            raise UsageError(f"-D {d}: '{name}' is not a macro name")
        defines[name] = value if eq else None
    profile = getattr(args, "profile", None)
    if profile is not None and stage_of_profile(profile) is None:
        raise UsageError(f"-T {profile}: unknown profile (expected vs_5_0, ps_5_0, cs_5_0, "
                         "with _5_1 or _6_0.._6_8 also accepted)")
    return Options(
        defines=defines,
        undefines=list(args.undefines),
        include_dirs=list(args.include_dirs),
        allow_any_include=args.allow_any_include,
        entry=getattr(args, "entry", None),
        profile=profile,
        default_major=args.major or "column",
    )


def write_output(path: str | None, text: str) -> None:
    """Write `text` to `path`, or stdout when path is None or '-'."""
    if path is None or path == "-":
        sys.stdout.write(text)
        return
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(text)


def cmd_compile(args: argparse.Namespace) -> int:
    from hlslc.compiler import compile_file

    options = options_from_args(args)
    if args.target != "ir" and (options.entry is None or options.profile is None):
        raise UsageError(f"--target {args.target} needs an entry point (-E) and profile (-T)")
    if (options.entry is None) != (options.profile is None):
        raise UsageError("-E and -T go together")
    compiled = compile_file(args.file, options)
    compiled.diagnostics.print()
    text = _resolve(TARGETS[args.target])(compiled.module, args)
    write_output(args.output, text)
    return 0


def main(argv: list[str] | None = None) -> int:
    # A command is a short-lived process that builds thousands of small acyclic objects: the
    # cycle collector would only rescan them (a few ms of every compile).  Restored on return,
    # for callers that run `main` in-process (the tests).
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        return _main(argv)
    finally:
        if was_enabled:
            gc.enable()


def _main(argv: list[str] | None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse: --help/--version exit 0, bad usage exits 2
        return int(exc.code or 0)
    try:
        return int(_resolve(COMMANDS[args.command])(args) or 0)
    except UsageError as exc:
        print(f"hlslc: error: {exc}", file=sys.stderr)
        return 2
    except CompileError as exc:
        for d in exc.diagnostics:
            print(d.render(), file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return 0
    except Exception as exc:  # the one place a bug may surface; never as a traceback
        print(f"hlslc: internal error: {type(exc).__name__}: {exc}", file=sys.stderr)
        print(BUG_REPORT, file=sys.stderr)
        if os.environ.get("HLSLC_TRACEBACK"):
            raise
        return 3


if __name__ == "__main__":
    sys.exit(main())
