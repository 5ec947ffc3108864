"""Statement rewriting shared by the passes: map every statement of a body, bottom up.

Stage: passes (a helper, no pass of its own).  `map_statements(body, fn)` rebuilds `body`
with `fn` applied to every statement after the blocks inside it (an `If`'s arms, a `Loop`'s
prelude, body and step, nested blocks) have been rewritten; `fn` returns the statement (the
same object when nothing changes) or a list of statements that replaces it in its block.

Invariants: unchanged subtrees are returned as the same objects, so a pass that changes
nothing returns its input and callers can test `is`; nesting depth costs Python stack only
per statement level (expressions are not visited).
"""

from __future__ import annotations

from collections.abc import Callable

from hlslc.ir import nodes as ir
from hlslc.record import replace

StmtFn = Callable[[ir.Stmt], "ir.Stmt | list[ir.Stmt]"]


def map_statements(body: ir.Block, fn: StmtFn) -> ir.Block:
    out: list[ir.Stmt] = []
    changed = False
    for s in body.stmts:
        new = fn(_inner(s, fn))
        if isinstance(new, list):
            out += new
            changed = True
        else:
            out.append(new)
            changed = changed or new is not s
    return ir.Block(tuple(out), body.span) if changed else body


def map_functions(module: ir.Module, fn: Callable[[ir.Function], ir.Block]) -> ir.Module:
    """`module` with each function's body replaced by `fn(function)` (same module if none
    changes)."""
    functions = tuple(ir.Function(f.sig, fn(f)) for f in module.functions)
    if all(a.body is b.body for a, b in zip(functions, module.functions, strict=True)):
        return module
    return replace(module, functions=functions)


def _inner(s: ir.Stmt, fn: StmtFn) -> ir.Stmt:
    """`s` with the blocks it contains rewritten."""
    if isinstance(s, ir.Block):
        return map_statements(s, fn)
    if isinstance(s, ir.If):
        then = map_statements(s.then, fn)
        orelse = map_statements(s.orelse, fn) if s.orelse is not None else None
        if then is s.then and orelse is s.orelse:
            return s
        return replace(s, then=then, orelse=orelse)
    if isinstance(s, ir.Loop):
        pre = map_statements(s.cond_prelude, fn)
        body = map_statements(s.body, fn)
        step = map_statements(s.step, fn)
        if pre is s.cond_prelude and body is s.body and step is s.step:
            return s
        return replace(s, cond_prelude=pre, body=body, step=step)
    return s
