"""IR -> IR passes.

Each pass takes an `ir.nodes.Module` (or its functions) and returns a new one that keeps every
invariant listed in `hlslc.ir.nodes`; passes never mutate nodes (they are frozen).  Today:
`reachable` (the call graph, callees-first ordering, dead functions).  Later issues add
inlining, constant folding, scene specialization and stability rewrites here.
"""
