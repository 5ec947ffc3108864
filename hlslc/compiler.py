"""The pipeline in one place: source -> preprocess -> parse -> lower -> order -> IR module.

Everything a command or a test needs to turn HLSL into a checked `ir.Module` goes through
`compile_file` / `compile_source`; backends take the module from here.  Errors in the input
raise `CompileError` (carrying every diagnostic); warnings come back in `Compiled.diagnostics`.
"""

from __future__ import annotations

import os

from hlslc.diagnostics import CompileError, Diagnostics
from hlslc.record import Record, field, replace
from hlslc.source import SourceFile, read_source

TYPE_CHECKING = False  # (typing's costs milliseconds; the IR is imported when compiling)
if TYPE_CHECKING:
    from hlslc.ir.nodes import Module
    from hlslc.preprocess import Preprocessed

# Profiles dxc accepts for the stages we support: vs_5_0, ps_5_1, cs_6_6, ...
_STAGES = ("vs", "ps", "cs")
_VERSIONS = ("4_0", "4_1", "5_0", "5_1") + tuple(f"6_{m}" for m in range(0, 9))


_OTHER_STAGES = {"hs": "hull", "ds": "domain", "gs": "geometry", "ms": "mesh",
                 "as": "amplification", "lib": "library"}


def unsupported_stage(profile: str) -> str | None:
    """'-T hs_5_0: hull shaders ...' when the profile names a stage hlslc does not compile
    (a file may still hold such code beside its VS/PS/CS: front.stages sets it aside)."""
    stage = profile.partition("_")[0]
    if stage not in _OTHER_STAGES:
        return None
    return (f"-T {profile}: {_OTHER_STAGES[stage]} shaders are not supported; hlslc compiles "
            "vertex, pixel and compute shaders (vs_*, ps_*, cs_*)")


def stage_of_profile(profile: str) -> str | None:
    """'ps_5_0' -> 'ps'; None when the profile is not one we accept."""
    stage, _, version = profile.partition("_")
    if stage in _STAGES and version in _VERSIONS:
        return stage
    return None


class Options(Record, frozen=False):
    """What the command line (or an API caller) says about one compilation."""

    defines: dict[str, str | None] = field(default_factory=dict)  # -D NAME[=VALUE]
    undefines: list[str] = field(default_factory=list)  # -U NAME
    include_dirs: list[str] = field(default_factory=list)  # -I DIR
    allow_any_include: bool = False
    entry: str | None = None  # -E
    profile: str | None = None  # -T
    default_major: str = "column"  # -Zpc (column) / -Zpr (row)
    lenient_unreachable: bool = False  # --lenient-unreachable (front.functions)

    @property
    def stage(self) -> str | None:
        return stage_of_profile(self.profile) if self.profile else None


class Compiled(Record, frozen=False):
    module: Module
    diagnostics: Diagnostics
    sources: tuple[str, ...] = ()  # the files read: the source, then its includes


def compile_source(
    text: str, path: str = "<string>", options: Options | None = None
) -> Compiled:
    return _compile(SourceFile(path, text), options or Options())


def compile_file(path: str, options: Options | None = None) -> Compiled:
    diags = Diagnostics()
    source = read_source(path, diags)
    return _compile(source, options or Options(), diags)


def _compile(source: SourceFile, options: Options, diags: Diagnostics | None = None) -> Compiled:
    diags = diags or Diagnostics()
    return compile_preprocessed(source, preprocess_source(source, options, diags), options,
                                diags)


def preprocess_source(source: SourceFile, options: Options, diags: Diagnostics) -> Preprocessed:
    """The first stage alone (the compile command keys its cache on the result)."""
    from hlslc.preprocess import preprocess

    include_dirs = list(options.include_dirs)
    pre = preprocess(
        source,
        defines=options.defines,
        undefines=options.undefines,
        include_dirs=include_dirs,
        allow_any_include=options.allow_any_include,
        cwd=os.getcwd(),
        diags=diags,
    )
    diags.check()
    return pre


def compile_preprocessed(source: SourceFile, pre: Preprocessed, options: Options,
                         diags: Diagnostics) -> Compiled:
    """The stages after the preprocessor, on `preprocess_source`'s result for `source`."""
    from hlslc.front.lower import lower
    from hlslc.front.parser import parse
    from hlslc.passes.reachable import callees_first

    tu = parse(pre.text, pre.origin, diags)
    diags.check()
    module = lower(
        tu, diags, entry=options.entry, stage=options.stage, default_major=options.default_major,
        lenient_unreachable=options.lenient_unreachable,
    )
    diags.check()
    # The IR's order invariant (callees first, only what the entry reaches) is a call-graph
    # pass over the checked module, so it runs here rather than inside the front end.
    roots = (module.entry,) if module.entry is not None else None
    module = replace(module, functions=tuple(callees_first(module.functions, roots)))
    return Compiled(module, diags, (source.path, *pre.includes))


__all__ = ["CompileError", "Compiled", "Options", "compile_file", "compile_source"]
