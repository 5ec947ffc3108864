"""FXC's scope for a `for` loop's init variable: it stays visible after the loop.

Stage: front end (used by `lower._s_For` and at the end of each function body).  Before
HLSL 2021, a variable declared in a `for` statement's init belongs to the enclosing block, as
in pre-standard C++ (FXC warns X3078 when a later loop redeclares it, and "the most recent
declaration will be used"); real shaders rely on it (`for (uint stride = 2; ...) {...}` then
`for (stride = n / 2; ...)`, walbourn's ScanCS).  So after a `for`, its init variables are
also bound in the enclosing scope (`leak`), and a later declaration of the same name there is
no redefinition (`is_leaked`).

The IR keeps such a loop as `Block(init..., Loop)`; when code after it reads an init
variable, `hoist_used` flattens that block into its parent so the variable's `Declare`
precedes the use (the variables are distinct `Var`s, so nothing else changes).  Only functions
where a leaked name was used are rewritten, so every other loop keeps its block.
"""

from __future__ import annotations

from hlslc.front.scope import Scope, VarSym
from hlslc.ir import nodes as ir
from hlslc.ir.walk import map_children, nodes


def leak(lw, inner: Scope, outer: Scope) -> None:
    """Bind `inner`'s variables (a for-init's) in `outer` too, the newest winning."""
    for name, sym in inner.names.items():
        if isinstance(sym, VarSym):
            outer.define(name, sym)
            lw._leaked_loop_vars.add(sym.var)


def is_leaked(lw, sym) -> bool:
    return isinstance(sym, VarSym) and sym.var in lw._leaked_loop_vars


def hoist_used(body: ir.Block, leaked: set) -> ir.Block:
    """`body` with each `Block(init..., Loop)` whose init declares a leaked variable that is
    read outside the block flattened into its parent."""
    if not leaked:
        return body
    outside_uses = _uses_outside_loop_blocks(body, leaked)
    if not outside_uses:
        return body
    return _flatten(body, outside_uses)


def _loop_block_vars(s) -> set:
    if (isinstance(s, ir.Block) and s.stmts and isinstance(s.stmts[-1], ir.Loop)
            and any(isinstance(x, ir.Declare) for x in s.stmts[:-1])):
        return {x.var for x in s.stmts[:-1] if isinstance(x, ir.Declare)}
    return set()


def _uses_outside_loop_blocks(body: ir.Block, leaked: set) -> set:
    """The leaked variables some statement reads outside the loop block declaring them."""
    found: set = set()

    def walk(s, inside: frozenset) -> None:
        declared = _loop_block_vars(s) & leaked
        if declared:
            inside = inside | declared
        if isinstance(s, ir.Expr):
            for n in nodes(s):
                if isinstance(n, ir.Load) and n.var in leaked and n.var not in inside:
                    found.add(n.var)
            return
        for c in _children(s):
            walk(c, inside)

    walk(body, frozenset())
    return found


def _children(s):
    out = []
    map_children(s, lambda c: out.append(c) or c)
    return out


def _flatten(node, hoist: set):
    if isinstance(node, ir.Expr):
        return node
    node = map_children(node, lambda c: _flatten(c, hoist))
    if isinstance(node, ir.Block):
        stmts: list = []
        changed = False
        for s in node.stmts:
            if _loop_block_vars(s) & hoist:
                stmts.extend(s.stmts)
                changed = True
            else:
                stmts.append(s)
        if changed:
            return ir.Block(tuple(stmts), node.span)
    return node
