"""The IR verifier: checks the invariants `hlslc.ir.nodes` states, after lowering and passes.

Stage: IR (a checker, not a transformation).  `verify_module(module, after=...)` raises
`VerifyError` with the first broken invariant, the node's HLSL span and the pass that ran last;
`problems(module)` lists them all.  `passes.pipeline.prepare` runs it on its input and after
every pass when `HLSLC_VERIFY=1` (the test suite sets it), so a pass that breaks the IR fails
where it breaks it, not in a writer.

Checked: expressions are typed (numeric operands where arithmetic needs them); `Binary`
operands share one type (shifts: the count has the left operand's shape), comparisons and
`&&`/`||` yield bool of the operands' shape; `Unary` keeps its operand's type (`!` on bool);
`Select` conditions are bool scalars or bool of the result's shape and both arms have the
result's type; `Convert` keeps the shape; `Splat` takes a scalar of the result's component
type; `Index` indices are int/uint scalars; `Intrinsic` names are in the intrinsic table;
`Assign` targets are l-values (a `Load` of a writable variable under `Member`/`Index`/
`Swizzle`, no repeated swizzle component) of the value's type; `Declare`/`Return` values have
the declared types; `If`/`Loop` conditions are bool scalars; `Call` arguments match the
callee's parameters (out/inout ones are l-values); `break`/`continue` are inside loops; every
callee is defined before its caller.
"""

from __future__ import annotations

from hlslc.ir import nodes as ir
from hlslc.ir.intrinsics import RESOURCE_METHODS, definition
from hlslc.ir.types import (
    BOOL,
    UINT,
    Buffer,
    Matrix,
    Scalar,
    ScalarKind,
    Texture,
    Vector,
    is_resource,
    scalar_of,
    shape_of,
    size_count,
)
from hlslc.ir.walk import nodes


class VerifyError(Exception):
    """A broken IR invariant (a compiler bug, never a user error)."""


_CMP = ("<", "<=", ">", ">=", "==", "!=")


def verify_module(module: ir.Module, *, after: str = "lowering") -> None:
    found = problems(module)
    if found:
        msg, span = found[0]
        where = f"{span.file}:{span.line}:{span.col}: " if span is not None else ""
        more = f" (and {len(found) - 1} more)" if len(found) > 1 else ""
        raise VerifyError(f"{where}invalid IR after {after}: {msg}{more}")


def problems(module: ir.Module) -> list[tuple[str, object]]:
    v = _Verifier()
    defined: set[ir.Signature] = set()
    for f in module.functions:
        v.ret = f.sig.return_type
        for node in nodes(f.body):
            if isinstance(node, ir.Call) and node.callee not in defined:
                v.bad(f"'{f.sig.name}' calls '{node.callee.name}' before its definition", node)
        v.block(f.body, loops=0)
        defined.add(f.sig)
    for g in module.globals:
        if g.init is not None:
            v.expr(g.init)
            v.same(g.init.type, g.var.type, "global initializer", g.init)
    return v.found


def _shape(t):
    try:
        return shape_of(t)
    except TypeError:
        return None


class _Verifier:
    def __init__(self) -> None:
        self.found: list[tuple[str, object]] = []
        self.ret = None

    def bad(self, msg: str, node) -> None:
        self.found.append((msg, getattr(node, "span", None)))

    def same(self, a, b, what: str, node) -> None:
        if a != b:
            self.bad(f"{what}: '{a}' where '{b}' is required", node)

    # --- statements --------------------------------------------------------------------------

    def block(self, b: ir.Block, loops: int) -> None:
        stack = [(s, loops) for s in reversed(b.stmts)]
        while stack:
            s, depth = stack.pop()
            if isinstance(s, ir.Block):
                stack.extend((x, depth) for x in reversed(s.stmts))
            elif isinstance(s, ir.Declare):
                if is_resource(s.var.type):
                    self.bad(f"a local '{s.var.name}' of resource type '{s.var.type}'", s)
                if s.init is not None:
                    self.expr(s.init)
                    self.same(s.init.type, s.var.type, f"initializer of '{s.var.name}'", s)
            elif isinstance(s, ir.Assign):
                self.expr(s.value)
                self.lvalue(s.target)
                self.same(s.value.type, s.target.type, "assigned value", s)
            elif isinstance(s, ir.Call):
                self.call(s)
            elif isinstance(s, ir.If):
                self.cond(s.cond, s)
                stack.append((s.then, depth))
                if s.orelse is not None:
                    stack.append((s.orelse, depth))
            elif isinstance(s, ir.Loop):
                if s.cond is not None:
                    self.cond(s.cond, s)
                stack.extend([(s.cond_prelude, depth), (s.body, depth + 1),
                              (s.step, depth + 1)])
            elif isinstance(s, ir.Return):
                if s.value is not None:
                    self.expr(s.value)
                    self.same(s.value.type, self.ret, "returned value", s)
            elif isinstance(s, (ir.Break, ir.Continue)):
                if depth == 0:
                    self.bad(f"'{type(s).__name__.lower()}' outside a loop", s)

    def cond(self, c: ir.Expr, s) -> None:
        self.expr(c)
        if c.type != BOOL:
            self.bad(f"condition of type '{c.type}' (a bool scalar is required)", s)

    def call(self, s: ir.Call) -> None:
        params = s.callee.params
        if len(s.args) != len(params):
            self.bad(f"'{s.callee.name}' takes {len(params)} arguments, given {len(s.args)}", s)
            return
        for p, a in zip(params, s.args, strict=True):
            self.expr(a)
            self.same(a.type, p.var.type, f"argument '{p.var.name}'", s)
            if p.direction is not ir.ParamDir.IN:
                self.lvalue(a)

    def lvalue(self, e: ir.Expr) -> None:
        while isinstance(e, (ir.Member, ir.Index, ir.Swizzle)):
            if isinstance(e, ir.Swizzle) and len(set(e.components)) != len(e.components):
                self.bad("a swizzle with a repeated component is written", e)
            e = e.base
        if not isinstance(e, ir.Load):
            self.bad(f"'{type(e).__name__}' is not an l-value", e)
        elif e.var.const:
            self.bad(f"'{e.var.name}' is read-only", e)

    # --- expressions -------------------------------------------------------------------------

    def expr(self, root: ir.Expr) -> None:
        for e in nodes(root):
            if isinstance(e, ir.Expr):
                if getattr(e, "type", None) is None:
                    self.bad(f"untyped '{type(e).__name__}'", e)
                    continue
                check = getattr(self, "e_" + type(e).__name__, None)
                if check is not None:
                    check(e)

    def e_Binary(self, e: ir.Binary) -> None:
        lt, rt = e.lhs.type, e.rhs.type
        if e.op in ("<<", ">>"):
            if _shape(lt) != _shape(rt) or not scalar_of(rt).kind.is_integer:
                self.bad(f"shift count '{rt}' for '{lt}'", e)
        elif lt != rt:
            self.bad(f"operands of '{e.op}' differ: '{lt}' and '{rt}'", e)
        if e.op in _CMP or e.op in ("&&", "||"):
            want = lt if e.op in ("&&", "||") else None
            if _shape(e.type) != _shape(lt) or scalar_of(e.type).kind is not ScalarKind.BOOL:
                self.bad(f"'{e.op}' of '{lt}' typed '{e.type}'", e)
            if want is not None and scalar_of(lt).kind is not ScalarKind.BOOL:
                self.bad(f"'{e.op}' of non-bool '{lt}'", e)
        elif e.type != lt:
            self.bad(f"'{e.op}' of '{lt}' typed '{e.type}'", e)

    def e_Unary(self, e: ir.Unary) -> None:
        self.same(e.type, e.operand.type, f"result of unary '{e.op}'", e)
        if e.op == "!" and scalar_of(e.type).kind is not ScalarKind.BOOL:
            self.bad(f"'!' of non-bool '{e.type}'", e)

    def e_Select(self, e: ir.Select) -> None:
        ct = e.cond.type
        if not (ct == BOOL or (scalar_of(ct).kind is ScalarKind.BOOL
                               and _shape(ct) == _shape(e.type))):
            self.bad(f"select condition '{ct}' for a '{e.type}' result", e)
        self.same(e.true.type, e.type, "select arm", e)
        self.same(e.false.type, e.type, "select arm", e)

    def e_Convert(self, e: ir.Convert) -> None:
        if _shape(e.type) != _shape(e.value.type):
            self.bad(f"conversion changes shape: '{e.value.type}' to '{e.type}'", e)

    def e_Splat(self, e: ir.Splat) -> None:
        if not isinstance(e.value.type, Scalar) or scalar_of(e.type) != e.value.type:
            self.bad(f"splat of '{e.value.type}' to '{e.type}'", e)

    def e_Index(self, e: ir.Index) -> None:
        it = e.index.type
        bt = e.base.type
        if isinstance(bt, Texture):  # an RW texture element: a coordinate of size_count
            n = it.size if isinstance(it, Vector) else 1
            if not (bt.writable and scalar_of(it).kind.is_integer and n == size_count(bt)):
                self.bad(f"'{bt}' indexed by '{it}'", e)
            return
        if isinstance(bt, Buffer) and e.type != (UINT if bt.kind == "byteaddress"
                                                 else bt.element):
            self.bad(f"element of '{bt}' typed '{e.type}'", e)
        if not (isinstance(it, Scalar) and it.kind.is_integer):
            self.bad(f"index of type '{it}'", e)
        if isinstance(bt, Matrix) and e.type != Vector(bt.scalar, bt.cols):
            self.bad(f"row of '{bt}' typed '{e.type}'", e)

    def e_Intrinsic(self, e: ir.Intrinsic) -> None:
        if definition(e.name) is None:
            self.bad(f"unknown intrinsic '{e.name}'", e)
        elif (e.name in RESOURCE_METHODS) != bool(e.args and is_resource(e.args[0].type)):
            self.bad(f"'{e.name}' with a first operand of type '{e.args[0].type}'", e)
