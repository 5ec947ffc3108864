"""Pass: reduce every loop to a form a structured target without loop preludes can spell.

Stage: passes (run by `passes.pipeline.prepare` for targets whose loops are C's `for` and
`do/while` -- GLSL).  The IR's `Loop` carries a condition prelude (calls hoisted out of the
condition) and a step block that may hold statements other than assignments (a hoisted call
in a `for` increment); a `do/while` may have a step too.  C's `for (; cond; a = x, b = y)`
spells only a pure condition and assignment steps, and `do { } while (cond)` neither.  Every
other loop becomes

    bool loop_first = true;
    for (; ; loop_first = false) {            // test-first loops:
        if (!loop_first) { step }             //   the step of the previous iteration
        cond_prelude; if (!cond) break;
        body
    }

and, for a `do/while`, `if (!loop_first) { step; cond_prelude; if (!cond) break; }` before
the body.  `continue` still runs the step: it jumps to the increment, which clears the flag,
and the next iteration runs the step first.

Invariants: the result has the same observable behaviour; loops already in a spellable form
are left as they are (identical objects); the flag is a fresh local per loop, declared in the
enclosing block just before the loop, so a nested loop re-arms it on every outer iteration.
"""

from __future__ import annotations

from hlslc.ir import nodes as ir
from hlslc.ir.types import BOOL
from hlslc.passes.statements import map_functions, map_statements


def spellable(loop: ir.Loop) -> bool:
    """True when `loop` is `for (; cond; assignments)` or `do { } while (cond)` as it is."""
    if loop.cond_prelude.stmts:
        return False
    if loop.test_first:
        return all(isinstance(s, ir.Assign) for s in loop.step.stmts)
    return not loop.step.stmts


def lower_loop_forms(module: ir.Module) -> ir.Module:
    """`module` with every loop in a spellable form (see the module docstring)."""
    return map_functions(module, lambda f: map_statements(f.body, _loop))


def _loop(s: ir.Stmt):
    if not isinstance(s, ir.Loop) or spellable(s):
        return s
    span = s.span
    flag = ir.Var("loop_first", BOOL, ir.VarKind.LOCAL, span=span)
    first = ir.Load(flag, span)
    not_first = ir.Unary("!", first, BOOL, span)
    leave: list[ir.Stmt] = []
    if s.cond is not None:
        leave = [ir.If(ir.Unary("!", s.cond, BOOL, span), ir.Block((ir.Break(span),), span),
                       None, span=span)]
    head: list[ir.Stmt]
    if s.test_first:
        head = [ir.If(not_first, s.step, None, span=span)] if s.step.stmts else []
        head += list(s.cond_prelude.stmts) + leave
    else:
        again = ir.Block(s.step.stmts + s.cond_prelude.stmts + tuple(leave), span)
        head = [ir.If(not_first, again, None, span=span)]
    loop = ir.Loop(ir.Block((), span), None, ir.Block(tuple(head) + (s.body,), span),
                   ir.Block((ir.Assign(first, ir.Literal(BOOL, False, span), span),), span),
                   True, s.attributes, span)
    return [ir.Declare(flag, ir.Literal(BOOL, True, span), span), loop]


__all__ = ["lower_loop_forms", "spellable"]
