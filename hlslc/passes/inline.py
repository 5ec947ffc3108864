"""Pass: inline calls of user functions into their callers.

Scene specialization needs to see through calls: `ComputeLighting` passes each light and the
material into `ComputeDirectionalLight`, `BlinnPhong` and `SchlickFresnel` as parameters, and
the folder (`passes.fold`) can only fold what it sees as constant in one body.  With the
callees inlined, a static light's direction and a static material's Fresnel R0 reach every
expression that reads them, and a vector that holds one value in every component (a grey
light, a grey R0) can be computed once as a scalar.

A call is replaced by a block that declares each parameter as a fresh local (initialised
from the argument for `in`/`inout`, zero for `out`), the callee's body with its locals
renamed, and the copies back to `out`/`inout` arguments.  A `return` becomes an assignment
of the call's result variable; a `return` inside an `if` takes the rest of the body into the
branches that do not return (so the body keeps one exit, and a branch that always returns
gets no copy of the rest).  Functions with a `return` inside a loop are not inlined (their
calls stay).

Invariants: IR -> IR with the same behaviour (HLSL `in` parameters are copies, so binding
them to fresh locals is exact; arguments are pure expressions, evaluated once, in order);
functions stay ordered callees first, and afterwards only the entry and the functions still
called remain; no `Var` is declared twice.
"""

from __future__ import annotations

from hlslc.ir import nodes as ir
from hlslc.ir.walk import map_children, statements
from hlslc.passes.reachable import reachable
from hlslc.passes.unroll import fresh_locals, substitute
from hlslc.record import replace


def inline_calls(module: ir.Module) -> ir.Module:
    """`module` with every call of an inlinable function (see the module docstring) inlined,
    and (when it has an entry point) the functions no longer called dropped."""
    done: dict[ir.Signature, ir.Function] = {}
    funcs = []
    for f in module.functions:  # callees first: a callee is already inlined into itself
        body = _block(f.body, done)
        nf = f if body is f.body else replace(f, body=body)
        done[f.sig] = nf
        funcs.append(nf)
    out = replace(module, functions=tuple(funcs))
    return out if module.entry is None else reachable(out)


def inlinable(f: ir.Function) -> bool:
    """No `return` inside a loop (a loop cannot hand the rest of the body to a branch)."""
    return not any(isinstance(s, ir.Return) for loop in statements(f.body)
                   if isinstance(loop, ir.Loop) for s in statements(loop))


def _block(b: ir.Block, done: dict) -> ir.Block:
    return map_children(b, lambda s: _stmt(s, done))


def _stmt(s: ir.Stmt, done: dict) -> ir.Stmt:
    if isinstance(s, ir.Call):
        callee = done.get(s.callee)
        if callee is not None and inlinable(callee):
            return _expand(s, callee)
        return s
    return map_children(s, lambda c: _stmt(c, done) if isinstance(c, ir.Stmt) else c)


def _expand(call: ir.Call, f: ir.Function) -> ir.Block:
    renames = fresh_locals(f.body)
    head: list[ir.Stmt] = []
    tail: list[ir.Stmt] = []
    for p, arg in zip(f.sig.params, call.args, strict=True):
        local = replace(p.var, kind=ir.VarKind.LOCAL, semantic=None)
        renames[p.var] = local
        head.append(ir.Declare(local, None if p.direction is ir.ParamDir.OUT else arg,
                               call.span))
        if p.direction is not ir.ParamDir.IN:
            tail.append(ir.Assign(arg, ir.Load(local, call.span), call.span))
    body = substitute(f.body, {}, renames)
    stmts, _ = _single_exit(list(body.stmts), call.result)
    return ir.Block((*head, ir.Block(tuple(stmts), body.span), *tail), call.span)


def _returns(s: ir.Stmt) -> bool:
    return any(isinstance(x, ir.Return) for x in statements(s))


def _single_exit(stmts: list[ir.Stmt], result: ir.Var | None) -> tuple[list[ir.Stmt], bool]:
    """`stmts` with each `return v` turned into `result = v` and the statements after it
    dropped; the second value says whether every path through `stmts` returned."""
    out: list[ir.Stmt] = []
    for k, s in enumerate(stmts):
        if isinstance(s, ir.Return):
            if result is not None and s.value is not None:
                out.append(ir.Assign(ir.Load(result, s.span), s.value, s.span))
            return out, True
        if not _returns(s):
            out.append(s)
            continue
        rest = stmts[k + 1:]
        if isinstance(s, ir.Block):
            inner, done = _single_exit([*s.stmts, *rest], result)
            out.append(replace(s, stmts=tuple(inner)))
            return out, done
        # An If that returns on some path: the rest of the body runs only on the paths that
        # fall through, so each branch gets its own copy (fresh locals for the then-copy).
        copy = substitute(ir.Block(tuple(rest)), {}, fresh_locals(ir.Block(tuple(rest))))
        then, t_done = _single_exit([*s.then.stmts, *copy.stmts], result)
        other = list(s.orelse.stmts) if s.orelse is not None else []
        orelse, e_done = _single_exit([*other, *rest], result)
        out.append(ir.If(s.cond, ir.Block(tuple(then), s.then.span),
                         ir.Block(tuple(orelse), s.span), s.attributes, s.span))
        return out, t_done and e_done
    return out, False
