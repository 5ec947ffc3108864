"""Compute-shader features in the front end: `groupshared`, barriers and the atomics.

Stage: front end (called by `lower` for declarations and by the expression lowering for
calls).  A `groupshared` global becomes an `ir.Global` whose var has kind SHARED (no
initializer: D3D gives none); `GroupMemoryBarrier*`, `DeviceMemoryBarrier*` and
`AllMemoryBarrier*` become `ir.Barrier` statements; `Interlocked<Op>` calls become
`ir.Atomic` statements.  These are statements, not expressions, because they have effects:
the call's value is void, and the "original value" comes back through the out argument as
HLSL writes it.

Invariants: an atomic's `dest` is an int or uint scalar l-value rooted at a groupshared
variable or a RW buffer element (anything else is an error at the argument); `value` and
`compare` are converted to dest's type; when the HLSL `original` argument has another type,
the atomic writes a fresh local of dest's type that is then converted into it.  Uses of group
shared memory and group barriers are checked against the stage only in the functions the
entry point reaches (`check_stages`), so a file may keep compute code beside its VS and PS.
"""

from __future__ import annotations

from hlslc.front import ast
from hlslc.front.convert import ERROR_TYPE, coerce, error_expr, is_error
from hlslc.front.scope import VarSym
from hlslc.ir import nodes as ir
from hlslc.ir.types import VOID, Buffer, Scalar, ScalarKind
from hlslc.ir.walk import nodes

BARRIERS = {
    "GroupMemoryBarrier": ("group", False),
    "GroupMemoryBarrierWithGroupSync": ("group", True),
    "DeviceMemoryBarrier": ("device", False),
    "DeviceMemoryBarrierWithGroupSync": ("device", True),
    "AllMemoryBarrier": ("all", False),
    "AllMemoryBarrierWithGroupSync": ("all", True),
}
# name -> (op, number of value operands before `original`: 1, or 2 for compare + value)
ATOMICS = {
    "InterlockedAdd": ("add", 1),
    "InterlockedMin": ("min", 1),
    "InterlockedMax": ("max", 1),
    "InterlockedAnd": ("and", 1),
    "InterlockedOr": ("or", 1),
    "InterlockedXor": ("xor", 1),
    "InterlockedExchange": ("exchange", 1),
    "InterlockedCompareExchange": ("compare_exchange", 2),
    "InterlockedCompareStore": ("compare_store", 2),
}
CALLS = frozenset(BARRIERS) | frozenset(ATOMICS)


def groupshared_decl(lw, vd: ast.VarDecl) -> None:
    """`groupshared T name[N];`: one variable per thread group."""
    base = lw.resolve_type(vd.type)
    for d in vd.declarators:
        t = lw.with_dims(base, d.dims, None, d.span)
        if d.init is not None:
            lw.diags.error(f"groupshared variable '{d.name}' cannot have an initializer "
                           "(thread groups start with it undefined)", d.span)
        var = ir.Var(d.name, t, ir.VarKind.SHARED, const=False,
                     major=lw.major_for(vd.modifiers, t), span=d.span)
        if lw.redefinition(lw.globals_scope, d.name, d.span):
            continue
        lw.globals_scope.define(d.name, VarSym(var, d.span))
        if t is not ERROR_TYPE:
            lw.statics.append(ir.Global(var, None))


def call(lw, callee: str, node: ast.Call, want_result: bool, where) -> ir.Expr:
    """A barrier or atomic call: the statement goes to `lw.emit`; the value is void."""
    span = node.span
    if want_result:
        lw.diags.error(f"'{callee}' returns void; its result cannot be used", where)
        return error_expr(span)
    if callee in BARRIERS:
        if node.args:
            lw.diags.error(f"'{callee}' takes no arguments", where)
            return error_expr(span)
        memory, sync = BARRIERS[callee]
        lw.emit(ir.Barrier(memory, sync, span))
        return ir.Literal(VOID, 0, span)
    op, operands = ATOMICS[callee]
    need = 1 + operands  # dest and the values; then `original` (optional but for the
    # compare-exchange, which exists to return it; the compare-store has none)
    allowed = {"compare_exchange": (need + 1,), "compare_store": (need,)}.get(op,
                                                                          (need, need + 1))
    if len(node.args) not in allowed:
        counts = " or ".join(str(n) for n in allowed)
        lw.diags.error(f"'{callee}' takes {counts} arguments, given {len(node.args)}", where)
        return error_expr(span)
    dest = lw._target(node.args[0])
    if is_error(dest):
        return dest
    why = _dest_error(dest)
    if why is not None:
        lw.diags.error(f"'{callee}': {why}", node.args[0].span)
        return error_expr(span)
    t = dest.type
    vals = [coerce(lw.expr(a), t, lw.diags, a.span) for a in node.args[1:need]]
    if any(is_error(v) for v in vals):
        return error_expr(span)
    compare, value = (vals[0], vals[1]) if operands == 2 else (None, vals[0])
    original = None
    after = None
    if len(node.args) > need:
        out = lw._target(node.args[need])
        if is_error(out):
            return out
        if not (isinstance(out.type, Scalar) and out.type.kind.is_integer):
            lw.diags.error(f"'{callee}': the original value goes to an int or uint scalar, "
                           f"not '{out.type}'", node.args[need].span)
            return error_expr(span)
        if out.type == t:
            original = out
        else:
            tmp = lw.temp("original", t, span)
            lw.emit(ir.Declare(tmp, None, span))
            original = ir.Load(tmp, span)
            after = ir.Assign(out, coerce(ir.Load(tmp, span), out.type, lw.diags, span,
                                          explicit=True), span)
    lw.emit(ir.Atomic(op, dest, value, compare, original, span))
    if after is not None:
        lw.emit(after)
    return ir.Literal(VOID, 0, span)


def _dest_error(dest: ir.Expr) -> str | None:
    if not (isinstance(dest.type, Scalar) and dest.type.kind in (ScalarKind.INT,
                                                                  ScalarKind.UINT)):
        return f"the destination must be an int or uint scalar, not '{dest.type}'"
    e = dest
    while isinstance(e, (ir.Member, ir.Index, ir.Swizzle)):
        if isinstance(e, ir.Index) and isinstance(e.base.type, Buffer):
            return None if e.base.type.writable else "the buffer is read-only"
        e = e.base
    if isinstance(e, ir.Load) and e.var.kind is ir.VarKind.SHARED:
        return None
    return ("the destination must be groupshared memory or an element of a RW buffer "
            "(atomics on other memory have no other thread to be atomic against)")


def check_stages(lw, entry: ir.Signature | None) -> None:
    """Group shared memory and group barriers outside a compute shader: one error per
    function the entry point reaches, at the first such use."""
    if entry is None or lw.stage in (None, "cs"):
        return
    for _sig, info in lw.reached_from(entry):
        if info is None or info.body is None:
            continue
        for n in nodes(info.body):
            what = None
            if isinstance(n, ir.Load) and n.var.kind is ir.VarKind.SHARED:
                what = f"groupshared variable '{n.var.name}'"
            elif isinstance(n, ir.Barrier) and (n.sync or n.memory == "group"):
                what = "a group barrier"
            if what is not None:
                lw.diags.error(f"{what} used outside a compute shader: thread groups exist only "
                               "in compute shaders (cs_*)", n.span)
                break
