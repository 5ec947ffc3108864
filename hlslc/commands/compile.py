"""`hlslc compile`: translate one shader (or one entry point) to IR text, GLSL or NumPy.

Stage: commands.  Compiles FILE through `hlslc.compiler`, prints its warnings, and writes what
the `--target` writer makes of the module to `-o` (stdout by default).  Invariants: a target
other than `ir` needs `-E` and `-T`, which go together; `-o` never names a file the
compilation read (`common.write_output`); only the chosen target's writer is imported.  When
the process runs its own command line (`cli.main()`), a compile of unchanged inputs is read
from the on-disk cache (`compile_cache`: the preprocessor always runs, the rest is keyed on its
result); the warnings and the output are exactly a cold run's.
"""

from __future__ import annotations

import sys

from hlslc.commands.common import (
    UsageError,
    fast_from_args,
    options_from_args,
    resolve,
    write_output,
)

# --target NAME -> "module:function" taking (module, args) and returning the output text.
TARGETS = {
    "ir": "hlslc.ir.printer:dump_for_cli",
    "glsl": "hlslc.back.glsl:emit_for_cli",
    "numpy": "hlslc.back.numpy:emit_for_cli",
}


def cmd_compile(args) -> int:
    from hlslc.compiler import compile_preprocessed, preprocess_source
    from hlslc.diagnostics import Diagnostics
    from hlslc.source import read_source

    options = options_from_args(args)
    fast = fast_from_args(args)
    if args.target != "ir" and (options.entry is None or options.profile is None):
        raise UsageError(f"--target {args.target} needs an entry point (-E) and profile (-T)")
    if (options.entry is None) != (options.profile is None):
        raise UsageError("-E and -T go together")
    diags = Diagnostics()
    source = read_source(args.file, diags)
    pre = preprocess_source(source, options, diags)
    cache = digest = None
    if getattr(args, "use_cache", False):
        from hlslc.commands import compile_cache as cache

        if cache.enabled(args):
            digest = cache.key(args, pre)
            hit = cache.load(digest) if digest is not None else None
            if hit is not None:
                text, warnings, _ = hit
                sys.stderr.write(warnings)
                write_output(args.output, text, (source.path, *pre.includes))
                return 0
    compiled = compile_preprocessed(source, pre, options, diags)
    warnings = "".join(d.render() + "\n" for d in compiled.diagnostics.items)
    sys.stderr.write(warnings)
    module = compiled.module
    if fast or getattr(args, "stable", False):
        from hlslc.passes.pipeline import user_rewrites

        module = user_rewrites(module, stable=getattr(args, "stable", False), fast=fast)
    text = resolve(TARGETS[args.target])(module, args)
    write_output(args.output, text, compiled.sources)
    if digest is not None:
        cache.store(digest, text, warnings, compiled.sources)
    return 0
