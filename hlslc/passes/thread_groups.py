"""A check, not a rewrite: per-lane evaluation cannot run thread groups.

Stage: passes (run by the NumPy writer on its module and by the GL lane evaluator,
`hlslc.run.gl`, on the function it runs).  groupshared memory, barriers and atomics need the
invocations of a thread group running together (docs/semantics.md, "Compute shaders"); a
batch of independent lanes is not that, so their use is the user's error, reported at its
first use, rather than an answer that depends on how lanes happen to be batched.  A compute
entry point compiled to GLSL (`hlslc compile -T cs_*`) runs them as D3D does.
"""

from __future__ import annotations

from hlslc.diagnostics import CompileError, Diagnostic
from hlslc.ir import nodes as ir
from hlslc.ir.walk import nodes


def check_lanes(module: ir.Module, runner: str, root: ir.Signature | None = None) -> None:
    """Raise at the first thread-group feature in the functions `root` reaches (every
    function when None); `runner` names what cannot run it ('the numpy backend')."""
    by_sig = {f.sig: f for f in module.functions}
    todo = [root] if root is not None else [f.sig for f in module.functions]
    seen: set[ir.Signature] = set()
    while todo:
        sig = todo.pop()
        f = by_sig.get(sig)
        if sig in seen or f is None:
            continue
        seen.add(sig)
        for n in nodes(f.body):
            if isinstance(n, ir.Call):
                todo.append(n.callee)
            what = _feature(n)
            if what is not None:
                raise CompileError([Diagnostic(
                    "error", f"{what}: thread groups, barriers and atomics are not supported "
                    f"by {runner} (which runs lanes, not thread groups); compile the compute "
                    "entry point to GLSL to run them", n.span)])


def _feature(n) -> str | None:
    if isinstance(n, ir.Load) and n.var.kind is ir.VarKind.SHARED:
        return f"groupshared variable '{n.var.name}'"
    if isinstance(n, ir.Barrier):
        return "a memory barrier"
    if isinstance(n, ir.Atomic):
        return f"an atomic (Interlocked{n.op.title().replace('_', '')})"
    return None
