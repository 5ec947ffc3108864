"""The call graph of a module's functions: callees-first order and reachability.

`callees_first` orders functions so that every function comes after all the functions it
calls (a post-order DFS in source order, so the result is deterministic), optionally keeping
only those reachable from given roots (the entry point).  The lowerer rejects recursion before
calling this; a cycle here would only make the order arbitrary within the cycle, never loop.
Traversals are iterative: statement nesting depth costs no Python stack.
"""

from __future__ import annotations

from hlslc.ir import nodes as ir
from hlslc.ir.walk import statements


def calls_in(body: ir.Block) -> list[ir.Signature]:
    """The callees of every `Call` statement in `body`, in source order, repeats removed."""
    out: list[ir.Signature] = []
    seen: set[int] = set()
    for s in statements(body):
        if isinstance(s, ir.Call) and id(s.callee) not in seen:
            seen.add(id(s.callee))
            out.append(s.callee)
    return out


def call_graph(functions) -> dict[ir.Signature, list[ir.Signature]]:
    """Callees of each function (by signature), in the functions' order."""
    return {f.sig: calls_in(f.body) for f in functions}


def callees_first(functions, roots=None) -> list[ir.Function]:
    """`functions` ordered callees first; only those reachable from `roots` when given."""
    by_sig = {f.sig: f for f in functions}
    graph = call_graph(functions)
    starts = list(roots) if roots is not None else [f.sig for f in functions]
    done: set[ir.Signature] = set()
    order: list[ir.Function] = []
    for root in starts:
        if root in done or root not in by_sig:
            continue
        done.add(root)
        stack = [(root, iter(graph[root]))]
        while stack:
            sig, it = stack[-1]
            nxt = next((c for c in it if c not in done and c in by_sig), None)
            if nxt is None:
                stack.pop()
                order.append(by_sig[sig])
                continue
            done.add(nxt)
            stack.append((nxt, iter(graph[nxt])))
    return order


def reachable(module: ir.Module, roots=None) -> ir.Module:
    """`module` with only the functions reachable from `roots` (default: its entry)."""
    from hlslc.record import replace

    if roots is None:
        if module.entry is None:
            return module
        roots = (module.entry,)
    return replace(module, functions=tuple(callees_first(module.functions, roots)))
