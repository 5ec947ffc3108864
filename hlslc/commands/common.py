"""What every `hlslc` command shares: the usage error, `Options` from the source flags, and
writing an output file.

Stage: commands, but low in the import graph (above `hlslc.compiler` only): every command
module imports it, in `hlslc.commands` or beside its package's code (conform, scene), and so
does `hlslc.cli`'s error boundary.  Invariants: `options_from_args` accepts exactly what dxc
would (`-D NAME[=VALUE]` with NAME an identifier, a known `-T` profile) and reports anything
else as a `UsageError`; `write_output` never writes over a file the compilation read.
"""

from __future__ import annotations

import os
import sys

from hlslc.compiler import Options, stage_of_profile, unsupported_stage


class UsageError(Exception):
    """A bad command line found after argparse (exit 2)."""


def resolve(spec: str):
    """The object named by 'module:attribute', importing the module on first use (how the
    command and target tables stay cheap: only what a command line needs is imported)."""
    mod, _, fn = spec.partition(":")
    __import__(mod)  # not importlib.import_module: importing importlib costs ~0.2 ms
    return getattr(sys.modules[mod], fn)


def options_from_args(args) -> Options:
    """The compilation `Options` of a command's source flags (`-D -U -I -Zpc/-Zpr`, and
    `-E -T` where the command has them)."""
    defines: dict[str, str | None] = {}
    for d in args.defines:
        name, eq, value = d.partition("=")
        if not name.isidentifier():
            raise UsageError(f"-D {d}: '{name}' is not a macro name")
        defines[name] = value if eq else None
    profile = getattr(args, "profile", None)
    if profile is not None and stage_of_profile(profile) is None:
        if unsupported_stage(profile):
            raise UsageError(unsupported_stage(profile))
        raise UsageError(f"-T {profile}: unknown profile (expected vs_5_0, ps_5_0, cs_5_0, "
                         "with _4_0, _4_1, _5_1 or _6_0.._6_8 also accepted)")
    return Options(
        defines=defines,
        undefines=list(args.undefines),
        include_dirs=list(args.include_dirs),
        allow_any_include=args.allow_any_include,
        entry=getattr(args, "entry", None),
        profile=profile,
        default_major=args.major or "column",
        lenient_unreachable=getattr(args, "lenient_unreachable", False),
    )


def fast_from_args(args) -> tuple[str, ...]:
    """The `--fast=NAMES` rewrites asked for (`hlslc.passes.fast`), checked: an unknown name
    is a usage error."""
    if getattr(args, "fast", None) is None:
        return ()  # (without importing the passes: a cache hit needs none of them)
    from hlslc.passes.fast import parse_names

    try:
        return parse_names(getattr(args, "fast", None))
    except ValueError as exc:
        raise UsageError(str(exc)) from None


def write_output(path: str | None, text: str, inputs: tuple[str, ...] = ()) -> None:
    """Write `text` to `path`, or stdout when path is None or '-'.  Never over one of the
    `inputs` (`hlslc compile a.hlsl -o a.hlsl` would lose the shader)."""
    if path is None or path == "-":
        sys.stdout.write(text)
        return
    for source in inputs:
        if os.path.exists(path) and os.path.exists(source) and os.path.samefile(path, source):
            raise UsageError(f"-o {path}: refusing to overwrite the input file '{source}'")
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(text)
