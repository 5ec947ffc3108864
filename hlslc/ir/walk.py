"""Traversals of IR trees, shared by every pass and backend.

All of them are iterative, so statement or expression nesting depth costs no Python stack, and
all visit in source order, so whatever is built from them is deterministic.

* `statements(root)`: every statement under `root` (itself included), pre-order.  With
  `into_loops=False` the bodies of nested loops are skipped: what a `break` or `continue` found
  there belongs to the inner loop.
* `children(node)`: the direct sub-nodes (expressions and statements) of any node, read off its
  record fields, so a new node kind needs no change here.
* `nodes(root)`: every expression and statement under `root` (itself included), pre-order.
* `map_children(node, fn)`: `node` with each direct sub-node `c` replaced by `fn(c)`; the
  same object when nothing changed, so a rewrite that touches nothing copies nothing.
"""

from __future__ import annotations

from collections.abc import Iterator

from hlslc.ir import nodes as ir
from hlslc.record import fields, replace

_TREE = (ir.Expr, ir.Stmt)


def statements(root: ir.Stmt, *, into_loops: bool = True) -> Iterator[ir.Stmt]:
    stack: list[ir.Stmt] = [root]
    while stack:
        s = stack.pop()
        yield s
        if isinstance(s, ir.Block):
            stack.extend(reversed(s.stmts))
        elif isinstance(s, ir.If):
            if s.orelse is not None:
                stack.append(s.orelse)
            stack.append(s.then)
        elif isinstance(s, ir.Loop) and (into_loops or s is root):
            stack.extend((s.step, s.body, s.cond_prelude))


def children(node: ir.Expr | ir.Stmt) -> Iterator[ir.Expr | ir.Stmt]:
    for name in fields(node):
        if name == "span":
            continue
        value = getattr(node, name)
        if isinstance(value, tuple):
            yield from (x for x in value if isinstance(x, _TREE))
        elif isinstance(value, _TREE):
            yield value


def nodes(root: ir.Expr | ir.Stmt) -> Iterator[ir.Expr | ir.Stmt]:
    stack = [root]
    while stack:
        node = stack.pop()
        yield node
        stack.extend(reversed(tuple(children(node))))


def map_children(node, fn):
    changes = {}
    for name in fields(node):
        if name == "span":
            continue
        value = getattr(node, name)
        if isinstance(value, tuple):
            new = tuple(fn(x) if isinstance(x, _TREE) else x for x in value)
            if any(a is not b for a, b in zip(new, value, strict=True)):
                changes[name] = new
        elif isinstance(value, _TREE):
            new = fn(value)
            if new is not value:
                changes[name] = new
    return replace(node, **changes) if changes else node


def map_bottom_up(root: ir.Expr, fn) -> ir.Expr:
    """`root` rebuilt leaves first: each node's operands are rewritten, then `fn(old, new)`
    (`new` = `old` with the rewritten operands) gives its replacement.  Iterative, so
    expression depth costs no Python stack; a node shared by several parents is rewritten
    once."""
    done: dict[int, ir.Expr] = {}
    stack: list[tuple[ir.Expr, bool]] = [(root, False)]
    while stack:
        e, ready = stack.pop()
        if id(e) in done:
            continue
        if ready:
            done[id(e)] = fn(e, map_children(e, lambda c: done[id(c)]))
        else:
            stack.append((e, True))
            stack.extend((c, False) for c in children(e))
    return done[id(root)]
