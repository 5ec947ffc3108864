"""`hlslc check FILE [-E ENTRY -T PROFILE] --hazards`: static checks of a shader.

Stage: commands, over `hlslc.passes.hazards` (the sites) and `hlslc.conform.hazard_search`
(an input that triggers each).  Compiles FILE (its errors are reported and exit 1 as for
`compile`), prints the compiler's warnings, then with `--hazards` one `FILE:LINE:COL: warning:`
per site where the shader can produce NaN or inf or lose its result to under/overflow.  With an
entry point (-E/-T) each warning's notes give the input a numeric search found that triggers it
(the leaves that decide the site; the rest are the search's seeded start, all of them in
`--witness-json`), what the entry returns there (float32 d3d and ieee, float64, and float32
under --stable), and what `--stable` does there; without one, or when the search finds no
input, the note says so and gives the input read off the expression.
Invariants: the output is deterministic (source order, seeded search); exit 0 whether or not
hazards are found (they are warnings); 2 when no check is asked for.
"""

from __future__ import annotations

import json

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
    findings = _search(compiled.module, found, getattr(args, "seed", 0))
    dump = []
    for h, f in zip(found, findings, strict=True):
        notes = _notes(h, f)
        print(Diagnostic(WARNING, h.message, h.span, (), tuple(notes)).render())
        dump.append(_as_json(h, f))
    print(f"{len(found)} hazard{'s' if len(found) != 1 else ''} found")
    path = getattr(args, "witness_json", None)
    if path:
        with open(path, "w", encoding="utf-8") as fh:
            json.dump(dump, fh, indent=1)
    return 0


def _search(module, found, seed: int):
    """The search's findings, or None per hazard (with the reason printed once) when there is
    no entry point or the entry cannot be evaluated on the NumPy backend (a texture it does
    not sample, a compute-only statement): the static report stands without it."""
    if module.entry is None or not found:
        return [None] * len(found)
    import sys

    from hlslc.conform.hazard_search import search

    try:
        return search(module, found, seed=seed)
    except Exception as exc:  # noqa: BLE001 -- any backend refusal: the warnings stand alone
        print(f"note: no hazard search: {module.entry.name} cannot be evaluated on the NumPy "
              f"backend ({type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''})",
              file=sys.stderr)
        return [None] * len(found)


def _notes(h, f) -> list[str]:
    from hlslc.conform.hazard_search import render_input, render_outputs

    if f is None:
        notes = [f"triggered by: {h.trigger} (read off the expression; name an entry point "
                 "with -E/-T for a searched input)"]
    elif not f.witnesses:
        where = "reached, but" if f.reached else "never reached with these defines;"
        notes = [f"no triggering input found: the site was {where} none of {f.tried} "
                 f"searched inputs met its condition (from the expression: {h.trigger})"]
    else:
        notes = []
        # The first condition found is always shown; a further one (an overflow after a zero)
        # only when it changes what the entry returns.
        shown = [w for k, w in enumerate(f.witnesses) if k == 0 or _verdict(w.outputs) !=
                 "the return value is finite either way here"]
        for k, w in enumerate(shown):
            lead = "triggered by" if k == 0 else "also triggered by"
            notes.append(f"{lead}: {render_input(w)} -- {w.condition} [{w.how}]")
            outs = w.outputs
            plain = "; ".join(f"{label} {render_outputs(outs[label])}"
                              for label in ("float32 d3d", "float32 ieee", "float64"))
            notes.append(f"returns: {plain}; with --stable {render_outputs(outs['--stable'])}"
                         f" ({_verdict(outs)})")
    notes.append(f"fixed by --stable: {h.fix}")
    return notes


def _verdict(outs) -> str:
    import numpy as np

    from hlslc.conform.hazard_search import all_finite

    if not all_finite(outs["--stable"]):
        return "--stable does not make it finite"
    bad = [k for k in ("float32 d3d", "float32 ieee") if not all_finite(outs[k])]
    if bad:
        return f"--stable fixes the non-finite {' and '.join(bad)} result"
    if not all(np.allclose(v, outs["float64"][k], rtol=1e-3, atol=1e-6)
               for k, v in outs["float32 d3d"].items()):
        return "float32 differs from float64 here"
    return "the return value is finite either way here"


def _as_json(h, f) -> dict:
    import numpy as np

    def plain(v):
        a = np.asarray(v, dtype=np.float64)
        return [None if not np.isfinite(c) else float(c) for c in a.reshape(-1)] \
            if a.ndim else (float(a) if np.isfinite(a) else None)

    out = {"file": h.span.file.path if h.span else None, "line": h.span.line if h.span else 0,
           "col": h.span.col if h.span else 0, "rule": h.rule, "message": h.message,
           "reached": None if f is None else f.reached, "witnesses": []}
    for w in (() if f is None else f.witnesses):
        out["witnesses"].append({
            "condition": w.condition, "how": w.how, "deciding": list(w.shown),
            "varyings": {k: plain(v) for k, v in w.varyings.items()},
            "uniforms": {k: plain(v) for k, v in w.uniforms.items()},
            "outputs": {label: {k: plain(v) for k, v in out.items()}
                        for label, out in w.outputs.items()}})
    return out
