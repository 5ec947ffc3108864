"""Discard analysis, and the pass that turns `discard` into a flag for per-lane evaluation.

Stage: passes.  `may_discard(module, sig)` says whether a function can execute `discard`
(itself or through a callee); both evaluators use it to decide whether their output carries
the `discarded` leaf of the eval contract (`hlslc.run.contract`).  `lower_discard(module,
flag)` is for a target that runs a function per lane where `discard` does not exist (a GL
compute shader): every `discard;` becomes `flag = true; return <zero>;`, and every call of a
function that may discard is followed by `if (flag) return <zero>;`, so a discarded lane
stops where the pixel shader would have stopped; the caller declares `flag` (a static bool
global, false at the start of each lane) and reads it after the call.

Invariants: functions that cannot discard are returned unchanged (the same objects); the
values a discarded lane leaves in its outputs are unspecified (the contract says so), so the
zero returned is only there to make the early return well-typed; a module that never
discards is returned as it is, without the flag.
"""

from __future__ import annotations

from hlslc.ir import nodes as ir
from hlslc.ir.types import BOOL, Void
from hlslc.ir.walk import statements
from hlslc.passes.statements import map_statements
from hlslc.record import replace


def discarding(module: ir.Module) -> set[ir.Signature]:
    """The functions of `module` that may execute `discard` (callees are listed first in
    `module.functions`, so one forward sweep sees every callee before its callers)."""
    out: set[ir.Signature] = set()
    for f in module.functions:
        for s in statements(f.body):
            if isinstance(s, ir.Discard) or (isinstance(s, ir.Call) and s.callee in out):
                out.add(f.sig)
                break
    return out


def may_discard(module: ir.Module, sig: ir.Signature) -> bool:
    return sig in discarding(module)


def flag_var(name: str = "discarded") -> ir.Var:
    """A fresh static bool for `lower_discard` (the writer may rename it on a clash)."""
    return ir.Var(name, BOOL, ir.VarKind.STATIC)


def lower_discard(module: ir.Module, flag: ir.Var) -> ir.Module:
    """`module` with `discard` replaced by setting `flag` and returning (module docstring)."""
    hit = discarding(module)
    if not hit:
        return module
    functions = []
    for f in module.functions:
        if f.sig in hit:
            f = ir.Function(f.sig, map_statements(f.body, _rewriter(f.sig, flag, hit)))
        functions.append(f)
    glob = ir.Global(flag, ir.Literal(BOOL, False))
    # Last, so the HLSL statics keep their names and the flag yields on a clash.
    return replace(module, functions=tuple(functions), globals=(*module.globals, glob))


def _rewriter(sig: ir.Signature, flag: ir.Var, hit: set[ir.Signature]):
    def leave(span) -> ir.Block:
        if isinstance(sig.return_type, Void):
            return ir.Block((ir.Return(None, span),), span)
        zero = ir.Var("discard_result", sig.return_type, ir.VarKind.LOCAL, span=span)
        return ir.Block((ir.Declare(zero, None, span), ir.Return(ir.Load(zero, span), span)),
                        span)

    def fn(s: ir.Stmt):
        if isinstance(s, ir.Discard):
            set_flag = ir.Assign(ir.Load(flag, s.span), ir.Literal(BOOL, True, s.span), s.span)
            return [set_flag, leave(s.span)]
        if isinstance(s, ir.Call) and s.callee in hit:
            return [s, ir.If(ir.Load(flag, s.span), leave(s.span), None, span=s.span)]
        return s

    return fn
