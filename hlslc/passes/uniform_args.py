"""Pass: specialize functions whose array or struct parameter is always a whole uniform.

Luna's `ComputeLighting(gLights, mat, ...)` takes `Light gLights[16]` by value: a faithful
translation copies all 16 lights (48 registers) into a local array on every call although a
few are read.  When every call of a function binds an `in` array/struct parameter to the same
uniform, and the function never writes that parameter, reading the uniform directly is the
same program; this pass makes that rewrite, so a backend reads only the elements and fields
the body uses.

Invariants: the result is a valid IR module with the same observable behaviour; functions
keep their names when every call site is specialized (otherwise the specialized copy is named
`<name>_<uniform>` and the original stays); the entry point's signature is never changed;
functions stay ordered callees first.  Parameters that are written (assigned, or passed as an
`out`/`inout` argument) are left alone, since HLSL `in` parameters are local copies.
"""

from __future__ import annotations

from hlslc.ir import nodes as ir
from hlslc.ir.types import Array, Struct
from hlslc.ir.walk import map_children, statements
from hlslc.record import replace


def specialize_uniform_args(module: ir.Module) -> ir.Module:
    """Apply the rewrite until no call binds an array/struct parameter to a whole uniform."""
    for _ in range(16):  # each round specializes one level of the (acyclic) call graph
        new = _round(module)
        if new is module:
            return module
        module = new
    return module


def _round(module: ir.Module) -> ir.Module:
    # Per callee: which parameter indices are bound to which uniform, over all call sites.
    bindings: dict[ir.Signature, dict[int, set]] = {}
    calls: list[ir.Call] = []
    for f in module.functions:
        for c in _calls(f.body):
            calls.append(c)
    funcs = {f.sig: f for f in module.functions}
    for c in calls:
        per = bindings.setdefault(c.callee, {})
        for i, a in enumerate(c.args):
            per.setdefault(i, set()).add(_whole_uniform(a))
    plans: dict[ir.Signature, dict[int, ir.Var]] = {}
    for sig, per in bindings.items():
        if sig is module.entry or sig not in funcs:
            continue
        chosen = {}
        for i, bound in per.items():
            p = sig.params[i]
            if len(bound) != 1 or None in bound or p.direction is not ir.ParamDir.IN:
                continue
            if not isinstance(p.var.type, (Array, Struct)):
                continue
            (uniform,) = bound
            if uniform.type != p.var.type or _writes(funcs[sig].body, p.var):
                continue
            chosen[i] = uniform
        if chosen:
            plans[sig] = chosen
    if not plans:
        return module
    new_sigs: dict[ir.Signature, ir.Signature] = {}
    new_funcs: dict[ir.Signature, ir.Function] = {}
    for sig, chosen in plans.items():
        f = funcs[sig]
        params = tuple(p for i, p in enumerate(sig.params) if i not in chosen)
        nsig = ir.Signature(sig.name, params, sig.return_type, sig.return_semantic,
                            sig.attributes, sig.overload, sig.span)
        mapping = {sig.params[i].var: ir.Load(u, sig.params[i].var.span)
                   for i, u in chosen.items()}
        new_sigs[sig] = nsig
        new_funcs[sig] = ir.Function(nsig, _rewrite(f.body, mapping, {}, {}))

    def fix_calls(body: ir.Block) -> ir.Block:
        return _rewrite(body, {}, new_sigs, plans)

    functions = []
    for f in module.functions:
        if f.sig in new_funcs:
            nf = new_funcs[f.sig]
            functions.append(ir.Function(nf.sig, fix_calls(nf.body)))
        else:
            functions.append(ir.Function(f.sig, fix_calls(f.body)))
    return replace(module, functions=tuple(functions))


def _whole_uniform(e: ir.Expr) -> ir.Var | None:
    if isinstance(e, ir.Load) and e.var.kind is ir.VarKind.UNIFORM:
        return e.var
    return None


def _calls(body: ir.Block):
    return (s for s in statements(body) if isinstance(s, ir.Call))


def _root(e: ir.Expr) -> ir.Var | None:
    while isinstance(e, (ir.Member, ir.Index, ir.Swizzle)):
        e = e.base
    return e.var if isinstance(e, ir.Load) else None


def _writes(body: ir.Block, var: ir.Var) -> bool:
    for n in statements(body):
        if isinstance(n, ir.Assign) and _root(n.target) is var:
            return True
        if isinstance(n, ir.Call):
            for p, a in zip(n.callee.params, n.args, strict=True):
                if p.direction is not ir.ParamDir.IN and _root(a) is var:
                    return True
        if isinstance(n, ir.Declare) and n.var is var:
            return True
    return False


def _rewrite(node, loads: dict, sigs: dict, plans: dict):
    """`node` with Loads of `loads` keys replaced and calls of `sigs` keys retargeted."""
    if isinstance(node, ir.Load):
        return loads.get(node.var, node)
    if isinstance(node, ir.Call) and node.callee in sigs:
        drop = plans[node.callee]
        args = tuple(_rewrite(a, loads, sigs, plans) for i, a in enumerate(node.args)
                     if i not in drop)
        return ir.Call(sigs[node.callee], args, node.result, node.span)
    return map_children(node, lambda child: _rewrite(child, loads, sigs, plans))
