"""Pass: unroll loops whose trip count is a compile-time constant.

Luna's `ComputeLighting` walks `gLights` with `for (i = 0; i < NUM_DIR_LIGHTS; ++i)`; once the
scene fixes the counts, the loop runs a known number of times and `gLights[i]` names a known
light in each iteration.  Unrolling turns every `i` into a literal, so the folder
(`passes.fold`) can read each light's values as constants and the inliner
(`passes.inline`) sees one call per light.

A loop is unrolled when all of these hold (anything else is left as it is):

* it is a `test_first` loop with an empty `cond_prelude`, and its condition compares an
  int/uint local `i` with a constant (`<`, `<=`, `>`, `>=`, `!=`, either side);
* the statement just before it in the same block sets `i` to a constant (the `for` init);
* its `step` is exactly `i = i + c` or `i = i - c` with a constant `c`;
* its body never writes `i` and holds no `break` or `continue` of this loop;
* it runs at most `MAX_TRIPS` times (16 lights is the most Luna's shader loops over), and
  carries no `[loop]` attribute (HLSL's request to keep it a loop).

Invariants: IR -> IR, the same program (every iteration's body in order, with `i` replaced
by its value, then `i` set to the value it leaves the loop with); each copy of the body is
its own block whose locals are fresh `Var`s, so no variable is declared twice; constants are
evaluated as D3D int32/uint32 arithmetic and a loop whose counter would leave that range is
not unrolled.  The helpers `fresh_locals` and `substitute` are shared with `passes.inline`.
"""

from __future__ import annotations

import operator

from hlslc.ir import nodes as ir
from hlslc.ir.types import Scalar, ScalarKind
from hlslc.ir.walk import map_children, statements
from hlslc.record import replace

MAX_TRIPS = 64
_CMP = {"<": operator.lt, "<=": operator.le, ">": operator.gt, ">=": operator.ge,
        "!=": operator.ne}
_FLIP = {"<": ">", "<=": ">=", ">": "<", ">=": "<=", "!=": "!="}
_RANGE = {ScalarKind.INT: (-(1 << 31), (1 << 31) - 1), ScalarKind.UINT: (0, (1 << 32) - 1)}


def unroll_loops(module: ir.Module) -> ir.Module:
    """`module` with every loop of a constant trip count (see the module docstring) unrolled."""
    funcs = tuple(replace(f, body=_block(f.body)) for f in module.functions)
    if all(a.body is b.body for a, b in zip(funcs, module.functions, strict=True)):
        return module
    return replace(module, functions=funcs)


def int_value(e: ir.Expr) -> int | None:
    """The value of a constant int/uint expression (literals under + - * and unary -)."""
    if isinstance(e, ir.Literal) and isinstance(e.type, Scalar) and e.type.kind in _RANGE:
        return int(e.value)
    if isinstance(e, ir.Unary) and e.op == "-":
        v = int_value(e.operand)
        return None if v is None else _wrap(-v, e.type)
    if isinstance(e, ir.Binary) and e.op in ("+", "-", "*"):
        a, b = int_value(e.lhs), int_value(e.rhs)
        if a is None or b is None:
            return None
        v = {"+": a + b, "-": a - b, "*": a * b}[e.op]
        return _wrap(v, e.type)
    return None


def _wrap(v: int, t) -> int | None:
    if not isinstance(t, Scalar) or t.kind not in _RANGE:
        return None
    lo, hi = _RANGE[t.kind]
    return v if lo <= v <= hi else None


def root_var(target: ir.Expr) -> ir.Var | None:
    """The variable an l-value (a Load under Member/Index/Swizzle) writes."""
    while isinstance(target, (ir.Member, ir.Index, ir.Swizzle)):
        target = target.base
    return target.var if isinstance(target, ir.Load) else None


def written(root: ir.Stmt) -> set[ir.Var]:
    """Every variable a statement under `root` declares, assigns or passes as out/inout."""
    out: set[ir.Var] = set()
    for s in statements(root):
        if isinstance(s, ir.Declare):
            out.add(s.var)
        elif isinstance(s, ir.Assign):
            out.add(root_var(s.target))
        elif isinstance(s, ir.Call):
            if s.result is not None:
                out.add(s.result)
            out.update(root_var(a) for p, a in zip(s.callee.params, s.args, strict=True)
                       if p.direction is not ir.ParamDir.IN)
    out.discard(None)
    return out


def substitute(node, loads: dict, renames: dict):
    """`node` with `Load(v)` replaced by `loads[v]` and every other mention of a variable `v`
    in `renames` (declarations, l-values, call results) by `renames[v]`."""
    if isinstance(node, ir.Load):
        if node.var in loads:
            return loads[node.var]
        new = renames.get(node.var)
        return node if new is None else ir.Load(new, node.span)
    if isinstance(node, ir.Declare) and node.var in renames:
        init = None if node.init is None else substitute(node.init, loads, renames)
        return ir.Declare(renames[node.var], init, node.span)
    if isinstance(node, ir.Call) and node.result in renames:
        node = replace(node, result=renames[node.result])
    return map_children(node, lambda c: substitute(c, loads, renames))


def fresh_locals(root: ir.Stmt) -> dict:
    """A fresh Var (same name, type and flags) for every local `root` declares."""
    return {s.var: replace(s.var) for s in statements(root) if isinstance(s, ir.Declare)}


def _block(b: ir.Block) -> ir.Block:
    out: list[ir.Stmt] = []
    changed = False
    for s in b.stmts:
        new = _stmt(s)
        if isinstance(new, ir.Loop):
            unrolled = _unroll(new, out[-1] if out else None)
            if unrolled is not None:
                out.append(unrolled)
                changed = True
                continue
        changed |= new is not s
        out.append(new)
    return replace(b, stmts=tuple(out)) if changed else b


def _stmt(s: ir.Stmt) -> ir.Stmt:
    if isinstance(s, ir.Block):
        return _block(s)
    return map_children(s, lambda c: _stmt(c) if isinstance(c, ir.Stmt) else c)


def _counter(loop: ir.Loop):
    """(i, comparison as `i OP bound`, bound) of the loop's condition, or None."""
    c = loop.cond
    if not isinstance(c, ir.Binary) or c.op not in _CMP:
        return None
    for var_side, other, op in ((c.lhs, c.rhs, c.op), (c.rhs, c.lhs, _FLIP[c.op])):
        if isinstance(var_side, ir.Load) and var_side.var.kind is ir.VarKind.LOCAL:
            bound = int_value(other)
            if bound is not None and int_value(var_side) is None:
                return var_side.var, op, bound
    return None


def _init_value(prev: ir.Stmt | None, i: ir.Var) -> int | None:
    if isinstance(prev, ir.Assign) and isinstance(prev.target, ir.Load) and \
            prev.target.var is i:
        return int_value(prev.value)
    if isinstance(prev, ir.Declare) and prev.var is i and prev.init is not None:
        return int_value(prev.init)
    return None


def _increment(step: ir.Block, i: ir.Var) -> int | None:
    if len(step.stmts) != 1 or not isinstance(step.stmts[0], ir.Assign):
        return None
    a = step.stmts[0]
    v = a.value
    if not (isinstance(a.target, ir.Load) and a.target.var is i and
            isinstance(v, ir.Binary) and v.op in ("+", "-") and
            isinstance(v.lhs, ir.Load) and v.lhs.var is i):
        return None
    c = int_value(v.rhs)
    return None if c is None else (c if v.op == "+" else -c)


def _unroll(loop: ir.Loop, prev: ir.Stmt | None) -> ir.Block | None:
    if not loop.test_first or loop.cond_prelude.stmts or \
            any(a.name.lower() == "loop" for a in loop.attributes):
        return None
    counter = _counter(loop)
    if counter is None:
        return None
    i, op, bound = counter
    start, inc = _init_value(prev, i), _increment(loop.step, i)
    if start is None or not inc or i in written(loop.body):
        return None
    if any(isinstance(s, (ir.Break, ir.Continue))
           for s in statements(loop.body, into_loops=False)):
        return None
    trips, k = [], start
    while _CMP[op](k, bound):
        trips.append(k)
        k = _wrap(k + inc, i.type)
        if k is None or len(trips) > MAX_TRIPS:
            return None
    copies: list[ir.Stmt] = []
    for value in trips:
        lit = ir.Literal(i.type, value, loop.span)
        copies.append(substitute(loop.body, {i: lit}, fresh_locals(loop.body)))
    copies.append(ir.Assign(ir.Load(i, loop.span), ir.Literal(i.type, k, loop.span), loop.span))
    return ir.Block(tuple(copies), loop.span)
