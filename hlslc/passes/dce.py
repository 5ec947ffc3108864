"""Pass: remove locals nothing reads, and the statements that only wrote them.

After unrolling, inlining and folding (`passes.unroll`, `passes.inline`, `passes.fold`), much
of a specialized shader is bookkeeping that no longer matters: the parameters a caller bound
to a constant light (every read of them was folded), the zero-initialised result variables of
inlined calls, the loop counter of an unrolled loop.  This pass deletes a local's `Declare`
and every `Assign` to it (whole or partial) when no expression reads the local, repeatedly,
since removing one write can leave another local unread; then blocks left empty, and `if`s
with nothing in either branch.

Invariants: IR -> IR with the same behaviour: expressions are pure (calls are statements), so
dropping a write whose value nobody reads changes nothing; calls are never removed (a call
whose result is unread keeps running, its result dropped); parameters, statics and uniforms
are never touched; a local passed as an `out`/`inout` argument counts as read.

`unread_leaves(function, keys)` is the read-only counterpart for parameters, used by the
evaluators rather than by a pass: which input leaves of the eval contract a function can never
read, so that neither runtime converts or uploads them.
"""

from __future__ import annotations

from hlslc.ir import nodes as ir
from hlslc.ir.types import Struct
from hlslc.ir.walk import map_children, nodes, statements
from hlslc.passes.unroll import root_var
from hlslc.record import replace


def eliminate_dead_locals(module: ir.Module) -> ir.Module:
    funcs = tuple(_function(f) for f in module.functions)
    if all(a is b for a, b in zip(funcs, module.functions, strict=True)):
        return module
    return replace(module, functions=funcs)


def _function(f: ir.Function) -> ir.Function:
    body = f.body
    for _ in range(64):  # each round frees at least one local, or stops
        dead = _unread(body)
        if not dead:
            break
        body = _prune(body, dead)
    return f if body is f.body else replace(f, body=body)


def _reads(e: ir.Expr, out: set) -> None:
    out.update(n.var for n in nodes(e) if isinstance(n, ir.Load))


def _target_reads(t: ir.Expr, out: set) -> None:
    """Variables an l-value reads: its indices, not its root."""
    while isinstance(t, (ir.Member, ir.Index, ir.Swizzle)):
        if isinstance(t, ir.Index):
            _reads(t.index, out)
        t = t.base


def _unread(body: ir.Block) -> set[ir.Var]:
    declared: set[ir.Var] = set()
    read: set[ir.Var] = set()
    for s in statements(body):
        if isinstance(s, ir.Declare):
            declared.add(s.var)
            if s.init is not None:
                _reads(s.init, read)
        elif isinstance(s, ir.Assign):
            _target_reads(s.target, read)
            _reads(s.value, read)
        elif isinstance(s, ir.Call):
            for a in s.args:
                _reads(a, read)
        else:
            for c in (getattr(s, name, None) for name in ("cond", "value")):
                if isinstance(c, ir.Expr):
                    _reads(c, read)
    return {v for v in declared if v.kind is ir.VarKind.LOCAL} - read


def _prune(node, dead: set):
    if isinstance(node, ir.Block):
        kept = []
        for s in node.stmts:
            if isinstance(s, ir.Declare) and s.var in dead:
                continue
            if isinstance(s, ir.Assign) and root_var(s.target) in dead:
                continue
            s = _prune(s, dead)
            if isinstance(s, ir.Block) and not s.stmts:
                continue
            if isinstance(s, ir.If) and not s.then.stmts and \
                    (s.orelse is None or not s.orelse.stmts):
                continue
            kept.append(s)
        return replace(node, stmts=tuple(kept))
    if isinstance(node, ir.Call) and node.result in dead:
        return replace(node, result=None)
    if isinstance(node, ir.Stmt):
        return map_children(node, lambda c: _prune(c, dead) if isinstance(c, ir.Stmt) else c)
    return node


def unread_leaves(function: ir.Function | None, keys: list[str]) -> set[str]:
    """Input leaf keys the function cannot read: those of a parameter it never loads, and
    those under the fields it never names of a struct parameter it only uses field by field
    (`pin.NormalW`).  Any other use of a parameter (passed on, copied, indexed) keeps all of
    its leaves, so the answer errs only towards converting what is not needed.  `keys` are
    the eval contract's leaf names (`hlslc.run.contract`: 'p.field', 'p[0].field'); both
    evaluators skip what this returns (`run.gl` uploads no region for it, `run.np` converts
    nothing), and an `inout` parameter keeps every leaf, since its value is also an output."""
    if function is None:
        return set()
    loads: dict[ir.Var, int] = {}
    as_base: dict[ir.Var, int] = {}
    fields: dict[ir.Var, set[str]] = {}
    for node in nodes(function.body):
        if isinstance(node, ir.Load):
            loads[node.var] = loads.get(node.var, 0) + 1
        elif isinstance(node, ir.Member) and isinstance(node.base, ir.Load):
            v = node.base.var
            as_base[v] = as_base.get(v, 0) + 1
            fields.setdefault(v, set()).add(node.name)
    dead = set()
    for p in function.sig.params:
        v, name = p.var, p.var.name
        mine = [k for k in keys if k == name or k.startswith((name + ".", name + "["))]
        if p.direction is ir.ParamDir.INOUT:
            continue  # its value is also an output: the evaluator passes it through
        if v not in loads:
            dead.update(mine)
        elif isinstance(v.type, Struct) and loads[v] == as_base.get(v, 0):
            live = tuple(f"{name}.{f}" for f in fields[v])
            dead.update(k for k in mine if not any(
                k == f or k.startswith((f + ".", f + "[")) for f in live))
    return dead
