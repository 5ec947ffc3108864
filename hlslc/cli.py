"""The `hlslc` command: argument parsing, dispatch, and the error boundary.

Flags follow dxc (`-E -T -D -I -o`).  Exit codes: 0 success (warnings allowed), 1 errors in the
input, 2 a bad command line (argparse's own convention), 3 an internal error.  No Python
traceback ever reaches the user: `main` catches everything at this one boundary.
Each subcommand's work is a `cmd_NAME` function in `hlslc.commands` (or beside its package's
code: conform, render; COMMANDS says where); this file only parses arguments and dispatches.
Nothing imports this module but the entry points (`hlslc`, the `__main__` modules, and tests
driving `main`).

Start-up: a plain `compile` command line is read without argparse (`_plain_compile_args`),
and otherwise only the named subcommand's options are added to the parser; a command's module
is imported only when it runs.  The precompiled start-up regexes are seeded first
(`commands.regexes`), and a `compile` process ends without the interpreter's teardown
(`_end_process`).
"""

from __future__ import annotations

import gc
import os
import sys

from hlslc import __version__
from hlslc.commands import regexes

regexes.seed()  # before the imports below compile their patterns (hlslc/commands/regexes.py)

from hlslc.commands.common import UsageError, resolve  # noqa: E402
from hlslc.commands.compile import TARGETS  # noqa: E402
from hlslc.diagnostics import CompileError  # noqa: E402

TYPE_CHECKING = False  # (not typing's: importing typing costs milliseconds)
if TYPE_CHECKING:
    import argparse


def _argparse():
    """`import argparse`, without importing gettext (and locale) until a message is shown.

    argparse imports `gettext` only to translate its messages, which costs ~2 ms of every
    process (gettext imports locale and compiles a regex).  While argparse is imported,
    `gettext` names a stand-in whose functions translate exactly as the real module would:
    through the real module once anything else has imported it, or when Python's default
    message catalogue folder exists (where a translation could come from); otherwise there
    is no catalogue to translate from and the message is its own translation.
    """
    if "argparse" in sys.modules or "gettext" in sys.modules:
        import argparse

        return argparse
    stand_in = type(sys)("gettext")
    stand_in.gettext = _gettext
    stand_in.ngettext = _ngettext
    sys.modules["gettext"] = stand_in
    try:
        import argparse
    finally:
        if sys.modules.get("gettext") is stand_in:
            del sys.modules["gettext"]
    return argparse


_CATALOGUES: list[bool] = []  # [whether gettext's default localedir exists], once looked


def _real_gettext():
    if not _CATALOGUES:
        _CATALOGUES.append(os.path.isdir(os.path.join(sys.base_prefix, "share", "locale")))
    if _CATALOGUES[0] or "gettext" in sys.modules:
        import gettext

        return gettext
    return None


def _gettext(message: str) -> str:
    real = _real_gettext()
    return real.gettext(message) if real is not None else message


def _ngettext(singular: str, plural: str, n: int) -> str:
    real = _real_gettext()
    if real is not None:
        return real.ngettext(singular, plural, n)
    return singular if n == 1 else plural


BUG_REPORT = "hlslc: internal error; please report it with the input that caused it"

# subcommand -> "module:function" taking args and returning an exit code; one line each.
COMMANDS = {
    "compile": "hlslc.commands.compile:cmd_compile",
    "layout": "hlslc.commands.layout:cmd_layout",
    "eval": "hlslc.commands.evaluate:cmd_eval",
    "bench": "hlslc.commands.bench:cmd_bench",
    "render": "hlslc.scene.command:cmd_render",
    "conform": "hlslc.conform.cli:cmd_conform",
    "check": "hlslc.commands.check:cmd_check",
    "accuracy": "hlslc.commands.accuracy:cmd_accuracy",
}


# The options of `compile` and the source options it shares with `layout` and `eval`, as data
# (flag, add_argument keywords): argparse gets them from here, and so does the fast path that
# reads a plain `compile` command line without argparse (_plain_compile_args).
_SOURCE_OPTIONS = (
    ("-D", dict(dest="defines", action="append", default=[], metavar="NAME[=VALUE]")),
    ("-U", dict(dest="undefines", action="append", default=[], metavar="NAME")),
    ("-I", dict(dest="include_dirs", action="append", default=[], metavar="DIR")),
    ("--allow-any-include", dict(
        action="store_true", dest="allow_any_include",
        help="allow #include of files outside the source tree and -I folders")),
)
_MAJOR_OPTIONS = (  # one of them at most
    ("-Zpc", dict(dest="major", action="store_const", const="column",
                  help="pack matrices column-major by default (the default)")),
    ("-Zpr", dict(dest="major", action="store_const", const="row",
                  help="pack matrices row-major by default")),
)
_COMPILE_OPTIONS = (
    ("-E", dict(dest="entry", help="entry point function")),
    ("-T", dict(dest="profile", help="profile: vs_5_0, ps_5_0, cs_5_0, ..._6_x")),
    ("--target", dict(dest="target", choices=sorted(TARGETS), default="ir")),
    ("-o", dict(dest="output", help="output file (default: stdout)")),
    ("--glsl-version", dict(dest="glsl_version", type=int, choices=(430, 450), default=430)),
    ("--remap-depth", dict(dest="remap_depth", action="store_true",
                           help="GLSL: map D3D clip-space depth [0,1] to GL's [-1,1]")),
    ("--lenient-unreachable", dict(
        dest="lenient_unreachable", action="store_true",
        help="as FXC: errors in functions the entry point never reaches are warnings")),
    ("--fp", dict(dest="fp", choices=("d3d", "ieee"), default="d3d",
                  help="NumPy: floating-point rules of the emitted code")),
    ("--stable", dict(dest="stable", action="store_true",
                      help="guard the numerical hazards (docs/stability.md)")),
    ("--fast", dict(dest="fast", metavar="NAMES",
                    help="accuracy-for-speed rewrites: pow,rsqrt,halfvec or all "
                         "(docs/accuracy.md)")),
    ("--no-cache", dict(dest="no_cache", action="store_true",
                        help="neither read nor write the compile cache (docs/performance.md)")),
)


def _add(p, options) -> None:
    for flag, kwargs in options:
        p.add_argument(flag, **kwargs)


def _add_source_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", help="HLSL source file")
    _add(p, _SOURCE_OPTIONS)
    _add(p.add_mutually_exclusive_group(), _MAJOR_OPTIONS)


def _compile_options(c: argparse.ArgumentParser) -> None:
    _add_source_options(c)
    _add(c, _COMPILE_OPTIONS)


def _plain_compile_args(argv: list[str]):
    """What argparse would make of `argv` when it is a plain `compile` command line -- the
    command, one file, and options of _SOURCE_OPTIONS, _MAJOR_OPTIONS and _COMPILE_OPTIONS
    spelled out in full, each value a separate argument not starting with '-' and valid --,
    read without argparse (importing it and building the parser cost ~2 ms of every
    compile).  None for anything else (help, errors, abbreviations, `--opt=value`, `-DX`,
    `--`, ...): argparse reads those."""
    if not argv or argv[0] != "compile":
        return None
    options = {flag: kwargs for flag, kwargs in
               _SOURCE_OPTIONS + _MAJOR_OPTIONS + _COMPILE_OPTIONS}
    values: dict[str, object] = {"command": "compile", "file": None}
    for kwargs in options.values():
        action = kwargs.get("action")
        default = kwargs.get("default", False if action == "store_true" else None)
        values[kwargs["dest"]] = list(default) if action == "append" else default
    seen: set[str] = set()
    i, n = 1, len(argv)
    while i < n:
        arg = argv[i]
        i += 1
        kwargs = options.get(arg)
        if kwargs is None:
            if arg.startswith("-") or values["file"] is not None:
                return None
            values["file"] = arg
            continue
        action, dest = kwargs.get("action"), kwargs["dest"]
        if action == "store_true":
            values[dest] = True
            continue
        if action == "store_const":
            if dest in seen:  # both of a mutually exclusive pair: argparse's error
                return None
            seen.add(dest)
            values[dest] = kwargs["const"]
            continue
        if i == n or argv[i].startswith("-"):
            return None
        value: object = argv[i]
        i += 1
        if "type" in kwargs:
            try:
                value = kwargs["type"](value)
            except ValueError:
                return None
        if "choices" in kwargs and value not in kwargs["choices"]:
            return None
        if action == "append":
            values[dest].append(value)
        else:
            values[dest] = value
    if values["file"] is None:
        return None
    from types import SimpleNamespace  # argparse.Namespace's stand-in: the same attributes

    return SimpleNamespace(**values)


def _layout_options(lay: argparse.ArgumentParser) -> None:
    _add_source_options(lay)
    lay.add_argument("--layout", choices=("d3d", "std140", "std430"), default="d3d")
    lay.add_argument("--json", action="store_true", help="print JSON instead of a table")
    lay.add_argument("--diagram", action="store_true", help="add a byte diagram per cbuffer")


def _eval_options(ev: argparse.ArgumentParser) -> None:
    _add_source_options(ev)
    ev.add_argument("-F", dest="function", required=True, help="function to evaluate")
    ev.add_argument("--backend", choices=("numpy", "gl"), default="numpy")
    ev.add_argument("--inputs", required=True, metavar="IN.npz")
    ev.add_argument("--uniforms", metavar="U.npz")
    ev.add_argument("-o", dest="output", required=True, metavar="OUT.npz")
    ev.add_argument("--dtype", choices=("float16", "float32", "float64"), default="float32")
    ev.add_argument("--fp", choices=("d3d", "ieee"), default="d3d")
    ev.add_argument("--stable", action="store_true",
                    help="guard the numerical hazards (docs/stability.md)")
    ev.add_argument("--fast", metavar="NAMES",
                    help="accuracy-for-speed rewrites: pow,rsqrt,halfvec or all "
                         "(docs/accuracy.md)")
    ev.add_argument("--time", action="store_true", help="print the best evaluation time")
    ev.add_argument("--repeat", type=int, default=1, metavar="K")
    ev.add_argument("--force", action="store_true", help="overwrite an existing output file")
    # textures and samplers (docs/textures.md); textures may also come in IN.npz as NAME.mip0..
    ev.add_argument("--samplers", metavar="FILE",
                    help="sampler states in D3D terms, TOML or JSON (docs/textures.md)")
    ev.add_argument("--texture", action="append", default=[], metavar="NAME=IMAGE[:FORMAT]",
                    help="bind an image file (PNG, EXR, ...) to Texture2D NAME, full mip chain")
    ev.add_argument("--quads", action="store_true",
                    help="the lanes are 2x2 pixel quads, quad-major (derivatives, Sample)")


def _check_options(c: argparse.ArgumentParser) -> None:
    _add_source_options(c)
    c.add_argument("-E", dest="entry", help="entry point function")
    c.add_argument("-T", dest="profile", help="profile: vs_5_0, ps_5_0, ...")
    c.add_argument("--hazards", action="store_true",
                   help="list where the shader can produce NaN/inf (docs/stability.md)")
    c.add_argument("--witness-json", metavar="FILE",
                   help="write every hazard's searched triggering input (all leaves) as JSON")
    c.add_argument("--seed", type=int, default=0, help="seed of the hazard search (default 0)")


def _bench_options(b: argparse.ArgumentParser) -> None:
    b.add_argument("which", nargs="*", help="benchmark names (default: all)")
    b.add_argument("--quick", action="store_true", help="fewer repeats and lanes")
    b.add_argument("--out", default=None, help="results folder (default: docs/)")
    b.add_argument("--corpus", action="append", default=None, metavar="DIR",
                   help="corpus folder with manifest.toml, for `bench corpus` (repeatable)")


# subcommand -> (its line in `hlslc --help`, the function adding its options, or the
# "module:function" naming one, imported only when that subcommand's options are needed); in
# COMMANDS order, one line each.
_SUBCOMMANDS = {
    "compile": ("translate one entry point", _compile_options),
    "layout": ("reflect cbuffer layouts", _layout_options),
    "eval": ("run one function over a batch of lanes", _eval_options),
    "bench": ("run the benchmarks and write docs/performance.md", _bench_options),
    "render": ("render a scene on GL or NumPy", "hlslc.scene.command:add_options"),
    "conform": ("run the conformance suite", "hlslc.conform.cli:add_options"),
    "check": ("report where a shader can produce NaN/inf", _check_options),
    "accuracy": ("measure accuracy against time", "hlslc.commands.accuracy:add_options"),
}


def build_parser(argv: list[str] | None = None) -> argparse.ArgumentParser:
    """The command line's parser.  Given the arguments it will parse, only the subcommand they
    name gets its options (the others keep their name and help line, all `hlslc --help`
    shows): adding every option of every subcommand costs ~2 ms of each process."""
    argparse = _argparse()

    class _Formatter(argparse.HelpFormatter):
        """argparse's formatter, minus its `import shutil` (4 ms) for the terminal width."""

        def __init__(self, prog: str) -> None:
            try:
                width = os.get_terminal_size().columns - 2
            except OSError:
                width = 78
            super().__init__(prog, width=max(40, width))

    wanted = None if argv is None else _named_command(argv)
    everything = wanted is None
    parser = argparse.ArgumentParser(
        prog="hlslc", description="HLSL to GLSL/NumPy transpiler and conformance harness",
        formatter_class=_Formatter)
    parser.add_argument("--version", action="version", version=f"hlslc {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, (help_line, add_options) in _SUBCOMMANDS.items():
        p = sub.add_parser(name, help=help_line, formatter_class=_Formatter)
        if everything or name == wanted:
            (resolve(add_options) if isinstance(add_options, str) else add_options)(p)
    return parser


def _named_command(argv: list[str]) -> str | None:
    """The subcommand argparse will pick from `argv`, when that is certain: its first argument,
    after nothing but the top level's own flags (which take no values).  None otherwise, and
    then every subcommand gets its options."""
    for arg in argv:
        if arg == "-h" or (len(arg) > 2 and ("--help".startswith(arg)
                                             or "--version".startswith(arg))):
            continue
        return arg if arg in _SUBCOMMANDS else None
    return None


def main(argv: list[str] | None = None) -> int:
    """Run the command line `argv` (default: the process's own, sys.argv[1:]).  With the
    process's own command line, a `compile` ends the process itself (see `_end_process`)."""
    # A command is a short-lived process that builds thousands of small acyclic objects: the
    # cycle collector would only rescan them (a few ms of every compile).  Restored on return,
    # for callers that run `main` in-process (the tests).
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        code = _main(argv)
    finally:
        if argv is None:
            # The process's own command line: the process ends next.  Its exit would run a
            # full collection over every object still alive (the tables, the AST, the IR:
            # ~5 ms); frozen, they are left out of it.  Finalizers and atexit hooks still run.
            gc.freeze()
        if was_enabled:
            gc.enable()
    if argv is None and sys.argv[1:2] == ["compile"]:
        _end_process(code)
    return code


def _end_process(code: int) -> None:
    """End a `compile` process now, skipping the interpreter's teardown.

    Tearing down deallocates every module and object one by one -- the tables, the AST, the
    IR, the writer's state: ~2.5% of a compile's instructions (callgrind).  A compile has
    nothing left to do by then: its output file and cache entry are closed, it registers no
    atexit hook or finalizer, and the two standard streams are flushed here.  Other commands
    (which may use NumPy, GL contexts, atexit hooks) end the usual way.
    """
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # a closed pipe or stream: nothing more can reach it
            pass
    os._exit(code)


def _main(argv: list[str] | None) -> int:
    own = argv is None
    if own:
        argv = sys.argv[1:]
    args = _plain_compile_args(argv)
    if args is None:
        try:
            args = build_parser(argv).parse_args(argv)
        except SystemExit as exc:  # argparse: --help/--version exit 0, bad usage exits 2
            return int(exc.code or 0)
    # The compile cache serves one-shot processes only: an in-process caller (tests, tools
    # driving `main`) has the compiler warm already and always runs it.
    args.use_cache = own
    try:
        return int(resolve(COMMANDS[args.command])(args) or 0)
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
