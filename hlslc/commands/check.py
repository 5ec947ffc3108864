"""`hlslc check FILE [-E ENTRY -T PROFILE] --hazards`: static checks of a shader.

Stage: commands, over `hlslc.passes.hazards`.  Compiles FILE (its errors are reported and exit
1 as for `compile`), prints the compiler's warnings, then with `--hazards` one
`FILE:LINE:COL: warning:` per site where the shader can produce NaN or inf or lose its result
to under/overflow, with a note giving an input that triggers it and what `--stable` does there.
Invariants: the output is deterministic (source order); exit 0 whether or not hazards are found
(they are warnings); 2 when no check is asked for.
"""

from __future__ import annotations

from hlslc.commands.common import UsageError, options_from_args


def cmd_check(args) -> int:
    from hlslc.compiler import compile_file
    from hlslc.diagnostics import WARNING, Diagnostic
    from hlslc.passes.hazards import find_hazards

    if not args.hazards:
        raise UsageError("check: name a check (--hazards)")
    options = options_from_args(args)
    if (options.entry is None) != (options.profile is None):
        raise UsageError("-E and -T go together")
    compiled = compile_file(args.file, options)
    compiled.diagnostics.print()
    found = find_hazards(compiled.module)
    for h in found:
        notes = (f"triggered by: {h.trigger}", f"fixed by --stable: {h.fix}")
        print(Diagnostic(WARNING, h.message, h.span, (), notes).render())
    print(f"{len(found)} hazard{'s' if len(found) != 1 else ''} found")
    return 0
