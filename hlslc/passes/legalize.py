"""Pass: lower every D3D-defined semantic the target lacks to primitives it emits plainly.

Stage: passes (run by `passes.pipeline.prepare`, after lowering, before a writer).  The rules
themselves live in the intrinsic table (`hlslc.ir.intrinsics`: `INTRINSICS`, `OPS`,
`PRIMITIVES`); this pass is the one interpreter of their `expand` rules.  Given the set of names
the target declares native (`NATIVE` of the backend), it rewrites bottom-up:

* an `Intrinsic` whose name (or `name.k` for its component class) is not native becomes its
  expansion, which may call other intrinsics, legalized in turn, until only native names and
  primitives remain;
* a `Binary` integer `/` `%`, float `%`, shift, or a float -> int/uint `Convert` (the D3D ops of
  `OPS`, named by `op_key`) becomes its expansion unless the target declares the op native;
* an expansion over matrices is done row by row when the target lacks bool matrices (GLSL):
  `saturate(M)` is `float3x3(saturate(M[0]), ...)`, so no bool matrix is ever built.

An operand an expansion reads more than once (`Builder.let`) is bound to a fresh local declared
just before the statement that needs it (before an `if`, or at the end of a loop's
`cond_prelude` for its condition), unless it is cheap to repeat (a literal, a variable, a
member or constant index of one).  Expressions are pure, so evaluating an operand earlier and
once is the same program.  Static global initializers have no statement to precede: there an
operand is repeated instead.

Invariants: the result keeps every invariant of `hlslc.ir.nodes` (`hlslc.ir.verify` checks);
spans of new nodes are those of the node they replace; the pass is idempotent (its output has
only native names), deterministic, and changes nothing for a target that declares everything.
An intrinsic that is neither native nor expandable is an internal error (`LegalizeError`); the
capability tests make sure none exists.
"""

from __future__ import annotations

import math

from hlslc.ir import nodes as ir
from hlslc.ir.intrinsics import OPS, PRIMITIVES, definition
from hlslc.ir.types import (
    BOOL,
    INT,
    Matrix,
    Scalar,
    ScalarKind,
    Type,
    is_resource,
    scalar,
    scalar_of,
    shape_of,
    vector,
    with_scalar,
)
from hlslc.ir.walk import map_bottom_up, map_children
from hlslc.record import replace


class LegalizeError(Exception):
    """An intrinsic or op the target neither has natively nor can expand (a compiler bug)."""


_CLASS = {ScalarKind.BOOL: "b", ScalarKind.INT: "i", ScalarKind.UINT: "u",
          ScalarKind.HALF: "f", ScalarKind.FLOAT: "f", ScalarKind.DOUBLE: "f"}


def capability_names(name: str, t: Type, *more: Type) -> tuple[str, ...]:
    """The capability names that make intrinsic/op `name` on arguments of types `t`, `more`
    native: `name`, `name.k` for t's component class, and for `mul` of operands that have
    no dimension of 1 (a product a backend can spell as its own), `mul.mat`."""
    if is_resource(t):  # a resource method (RESOURCE_METHODS): one name, no classes
        return (name,)
    names = (name, f"{name}.{_CLASS[scalar_of(t).kind]}")
    if name == "mul" and not any(1 in shape_of(x) for x in (t, *more)):
        names += ("mul.mat",)
    return names


def op_key(e: ir.Expr) -> str | None:
    """The D3D op (a name in `OPS`) an IR node performs, or None for a primitive node."""
    if isinstance(e, ir.Binary):
        kind = scalar_of(e.lhs.type).kind
        if e.op in ("/", "%") and kind.is_integer:
            return ("i" if kind is ScalarKind.INT else "u") + ("div" if e.op == "/" else "mod")
        if e.op == "%" and kind.is_float:
            return "frem"
        if e.op in ("<<", ">>"):
            return "shl" if e.op == "<<" else "shr"
    elif isinstance(e, ir.Convert):
        src, dst = scalar_of(e.value.type).kind, scalar_of(e.type).kind
        if src.is_float and dst is ScalarKind.INT:
            return "ftoi"
        if src.is_float and dst is ScalarKind.UINT:
            return "ftou"
    return None


def legalize(module: ir.Module, native: frozenset[str]) -> ir.Module:
    """`module` with everything not in `native` expanded (see the module docstring)."""
    return _Legalizer(native).module(module)


def _with_body(f: ir.Function, body: ir.Block) -> ir.Function:
    return f if body is f.body else replace(f, body=body)


def _cheap(e: ir.Expr) -> bool:
    while True:
        if isinstance(e, (ir.Literal, ir.Load)):
            return True
        if isinstance(e, (ir.Splat, ir.Member, ir.Swizzle)):
            e = e.value if isinstance(e, ir.Splat) else e.base
        elif isinstance(e, ir.Index) and isinstance(e.index, ir.Literal):
            e = e.base
        else:
            return False


class Builder:
    """What an expansion rule builds IR with; every node gets the replaced node's span."""

    def __init__(self, lz: Rewriter, span, rule: str) -> None:
        self.lz = lz
        self.span = span
        self.rule = rule

    def let(self, e: ir.Expr, hint: str) -> ir.Expr:
        """`e` as something that may be read more than once."""
        if _cheap(e) or not self.lz.hoist:
            return e
        var = ir.Var(f"{self.rule}_{hint}", e.type, ir.VarKind.LOCAL, span=self.span)
        self.lz.pending.append(ir.Declare(var, e, self.span))
        return ir.Load(var, self.span)

    def lit(self, like: ir.Expr | Type, value) -> ir.Expr:
        """`value` as a constant of `like`'s type (splatted)."""
        t = like if isinstance(like, Type) else like.type
        s = scalar_of(t)
        v = bool(value) if s.kind is ScalarKind.BOOL else \
            int(value) if s.kind.is_integer else float(value)
        lit = ir.Literal(s, v, self.span)
        return lit if isinstance(t, Scalar) else ir.Splat(lit, t, self.span)

    def maybe_nan(self, e: ir.Expr) -> bool:
        while isinstance(e, ir.Splat):
            e = e.value
        return not (isinstance(e, ir.Literal) and not math.isnan(float(e.value)))

    def splat(self, x: ir.Expr, t: Type) -> ir.Expr:
        if isinstance(x.type, Scalar) and not isinstance(t, Scalar):
            return ir.Splat(x, with_scalar(t, scalar_of(x.type).kind), self.span)
        return x

    def bin(self, op: str, a: ir.Expr, b: ir.Expr) -> ir.Expr:
        if isinstance(a.type, Scalar) and not isinstance(b.type, Scalar):
            a = self.splat(a, b.type)
        elif isinstance(b.type, Scalar) and not isinstance(a.type, Scalar):
            b = self.splat(b, a.type)
        if op in ("<", "<=", ">", ">=", "==", "!=", "&&", "||"):
            t = with_scalar(a.type, ScalarKind.BOOL)
        else:
            t = a.type
        return self.lz.node(ir.Binary(op, a, b, t, self.span))

    def un(self, op: str, x: ir.Expr) -> ir.Expr:
        return ir.Unary(op, x, x.type, self.span)

    def sel(self, c: ir.Expr, a: ir.Expr, b: ir.Expr) -> ir.Expr:
        return ir.Select(c, a, b, a.type, self.span)

    def conv(self, x: ir.Expr, kind: ScalarKind) -> ir.Expr:
        return self.lz.node(ir.Convert(x, with_scalar(x.type, kind), self.span))

    def comp(self, x: ir.Expr, i: int) -> ir.Expr:
        """Component i of a vector (a scalar is its own component 0)."""
        if isinstance(x.type, Scalar):
            return x
        if isinstance(x, ir.Splat):
            return x.value
        return ir.Swizzle(x, (i,), scalar_of(x.type), self.span)

    def row(self, x: ir.Expr, r: int) -> ir.Expr:
        t = x.type
        assert isinstance(t, Matrix)
        return ir.Index(x, ir.Literal(INT, r, self.span), vector(t.scalar.kind, t.cols),
                        self.span)

    def vec_type(self, x: ir.Expr, n: int) -> Type:
        return vector(scalar_of(x.type).kind, n)

    def build(self, t: Type, *parts: ir.Expr) -> ir.Expr:
        return ir.Construct(t, tuple(parts), self.span)

    def call(self, name: str, *args: ir.Expr, type: Type | None = None) -> ir.Expr:
        if type is None:
            type = _result(name, args)
        return self.lz.node(ir.Intrinsic(name, tuple(args), type, self.span))


def _componentwise(name: str) -> bool:
    """Whether `name` acts component by component (so it may be applied row by row)."""
    if name in OPS:
        return True
    d = definition(name)
    return name not in PRIMITIVES and all(p in ("T", "Tf") for p in d.params) and \
        d.result in ("T", "B", "I")


def _result(name: str, args) -> Type:
    d = definition(name)
    t = args[0].type
    pattern = d.result if d is not None else "T"
    if pattern == "B":
        return with_scalar(t, ScalarKind.BOOL)
    if pattern == "I":
        return with_scalar(t, ScalarKind.INT)
    if pattern == "S":
        return scalar(scalar_of(t).kind)
    if pattern == "bool":
        return BOOL
    return t


class Rewriter:
    """The public seam for IR -> IR expression rewrites (`legalize`, `--stable`, `--fast`).

    It walks every statement of a module and rewrites each expression bottom-up through
    `node(e)`, which a subclass overrides (here it returns `e` unchanged).  A rewrite builds
    its replacement with a `Builder(self, span, rule)`: `Builder.let` binds an operand read
    twice to a fresh local, appended to `self.pending` and declared just before the current
    statement (at the end of a loop's `cond_prelude` for its condition); a rewrite may also
    append whole statements there (an `if` for a rare slow path) while `self.hoist` is true.
    In a static initializer `hoist` is false: nothing can precede it, so operands are
    repeated and no statement may be added.  `module(m)` runs the walk over every function
    body and global initializer and returns `m` itself when nothing changed.
    """

    def __init__(self) -> None:
        self.pending: list[ir.Stmt] = []
        self.hoist = True

    def module(self, module: ir.Module) -> ir.Module:
        """`module` with `node` applied to every expression (see the class docstring)."""
        functions = tuple(_with_body(f, self.block(f.body)) for f in module.functions)
        self.hoist = False
        globals_ = tuple(g if g.init is None else replace(g, init=self.expr(g.init))
                         for g in module.globals)
        self.hoist = True
        if all(a is b for a, b in zip(functions, module.functions, strict=True)) and \
                all(a is b for a, b in zip(globals_, module.globals, strict=True)):
            return module
        return replace(module, functions=functions, globals=globals_)

    def node(self, e: ir.Expr) -> ir.Expr:
        """One node whose operands are already rewritten; the identity here."""
        return e

    # --- statements --------------------------------------------------------------------------

    def block(self, b: ir.Block) -> ir.Block:
        out: list[ir.Stmt] = []
        changed = False
        for s in b.stmts:
            new = self.stmt(s)
            changed |= len(new) != 1 or new[0] is not s
            out.extend(new)
        return replace(b, stmts=tuple(out)) if changed else b

    def _with_pending(self, s: ir.Stmt) -> list[ir.Stmt]:
        pre, self.pending = self.pending, []
        return [*pre, s]

    def stmt(self, s: ir.Stmt) -> list[ir.Stmt]:
        if isinstance(s, ir.Block):
            return [self.block(s)]
        if isinstance(s, ir.If):
            cond = self.expr(s.cond)
            pre, self.pending = self.pending, []
            then = self.block(s.then)
            orelse = None if s.orelse is None else self.block(s.orelse)
            if cond is s.cond and then is s.then and orelse is s.orelse:
                return [*pre, s]
            return [*pre, replace(s, cond=cond, then=then, orelse=orelse)]
        if isinstance(s, ir.Loop):
            prelude = self.block(s.cond_prelude)
            cond = None if s.cond is None else self.expr(s.cond)
            if self.pending:
                prelude = replace(prelude, stmts=prelude.stmts + tuple(self.pending))
                self.pending = []
            body, step = self.block(s.body), self.block(s.step)
            if prelude is s.cond_prelude and cond is s.cond and body is s.body and \
                    step is s.step:
                return [s]
            return [replace(s, cond_prelude=prelude, cond=cond, body=body, step=step)]
        new = map_children(s, self.expr)
        return self._with_pending(new)

    # --- expressions -------------------------------------------------------------------------

    def expr(self, root: ir.Expr) -> ir.Expr:
        """`root` legalized bottom-up (iteratively: expression depth costs no Python stack)."""
        return map_bottom_up(root, lambda _old, new: self.node(new))


class _Legalizer(Rewriter):
    """The rewrite of `legalize`: `node` expands what `native` lacks."""

    def __init__(self, native: frozenset[str]) -> None:
        super().__init__()
        self.native = native
        self.rows = "bool_matrices" not in native

    def is_native(self, name: str, *types: Type) -> bool:
        return any(n in self.native for n in capability_names(name, *types))

    def node(self, e: ir.Expr) -> ir.Expr:
        """One node whose operands are already legal."""
        if isinstance(e, ir.Intrinsic):
            if self.is_native(e.name, *(a.type for a in e.args)):
                return e
            d = definition(e.name)
            if d is None or d.expand is None:
                raise LegalizeError(f"intrinsic '{e.name}' on '{e.args[0].type}' is neither "
                                    "native nor expandable for this target")
            return self._expand(e, e.name, d.expand, e.args)
        key = op_key(e)
        if key is None:
            return e
        operand = e.lhs if isinstance(e, ir.Binary) else e.value
        if self.is_native(key, operand.type):
            return e
        args = (e.lhs, e.rhs) if isinstance(e, ir.Binary) else (e.value,)
        return self._expand(e, key, OPS[key].expand, args)

    def _expand(self, e: ir.Expr, name: str, rule, args: tuple[ir.Expr, ...]) -> ir.Expr:
        b = Builder(self, e.span, name.replace("raw_", ""))
        if self.rows and isinstance(e.type, Matrix) and _componentwise(name):
            return self._by_rows(b, e, args)
        out = rule(b, args, e.type)
        if out is None:
            raise LegalizeError(f"'{name}' on '{args[0].type}' has no expansion")
        return out

    def _by_rows(self, b: Builder, e: ir.Expr, args: tuple[ir.Expr, ...]) -> ir.Expr:
        t = e.type
        assert isinstance(t, Matrix)
        args = tuple(b.let(a, "m") if isinstance(a.type, Matrix) else a for a in args)
        rows = []
        for r in range(t.rows):
            rargs = tuple(b.row(a, r) if isinstance(a.type, Matrix) else a for a in args)
            rt = vector(t.scalar.kind, t.cols)
            if isinstance(e, ir.Intrinsic):
                rows.append(self.node(ir.Intrinsic(e.name, rargs, rt, e.span)))
            elif isinstance(e, ir.Binary):
                rows.append(self.node(ir.Binary(e.op, rargs[0], rargs[1], rt, e.span)))
            else:
                rows.append(self.node(ir.Convert(rargs[0], rt, e.span)))
        return ir.Construct(t, tuple(rows), e.span)
