"""Pass (GLSL): integer and bool matrices become arrays of row vectors.

Stage: passes, run by `passes.pipeline.prepare` for the GLSL target before `legalize`.  GLSL
has matrices of float and double only, so an HLSL `int2x3` (or `uint3x3`, `bool2x2`) local,
parameter, return value or static is held as `ivec3[2]`, its rows -- `M[i]` is row i in HLSL
and element i of the array, so indexing, `M._m12` (lowered to `M[1].z`) and row stores need no
rewrite.  Whatever computes a whole matrix is written row by row:

* `Construct` regroups its components into rows; `Splat` repeats a splatted row;
* component-wise `Binary`, `Unary`, `Select`, `Convert` (either direction, float matrices
  included: `float2x2(im)` is built from converted rows), `Truncate` and component-wise
  intrinsics apply to each row;
* `mul` with an integer matrix operand and `transpose` are written out as sums of products
  and component picks (the table's own formula for `mul`: row by column in k order).

Matrices with one row or one column are already vectors in the GLSL writer and are left
alone.  A cbuffer member keeps its matrix type (its D3D layout and the packer depend on it):
the GLSL cbuffer reader (back/glsl_cbuffer) reads a row `Index(Load(u), r)` straight from
the registers, and a whole-value use (an initializer, an assignment, an argument, a
return) is given as its rows, `Construct(rows, (u[0], u[1], ...))`.  A struct field of
integer-matrix type keeps its type in the IR too, while the GLSL writer declares it as
the row array (`held_type`): reads of a row are `s.m[r]` as they are, a whole read is
given as its rows, a store into it is one store per row, and a struct value built by
`Construct` gets the field as rows.  Arrays of integer matrices work the same way,
element by element.  The NumPy backend has integer matrices
natively and never runs this pass.

Invariants: the result keeps every `hlslc.ir.nodes` invariant (rows are pure expressions of
pure operands, repeated rather than bound: IR expressions have no effects); variables and
signatures are replaced consistently (a `Call` names the new signature); nothing changes for
a module without such matrices (the same object comes back).
"""

from __future__ import annotations

from hlslc.ir import nodes as ir
from hlslc.ir.intrinsics import INTRINSICS
from hlslc.ir.types import (
    INT,
    Array,
    Matrix,
    Scalar,
    Struct,
    Type,
    Vector,
    array,
    scalar_of,
    vector,
)
from hlslc.ir.walk import map_bottom_up, map_children, nodes
from hlslc.record import replace


def _is_imat(t: Type) -> bool:
    return isinstance(t, Matrix) and not t.scalar.kind.is_float and t.rows > 1 and t.cols > 1


def _held(t: Type) -> Type:
    """The GLSL-expressible type of `t`: int matrices (also as array elements) as row arrays."""
    if _is_imat(t):
        return array(vector(t.scalar.kind, t.cols), t.rows)
    if isinstance(t, Array):
        inner = _held(t.element)
        return t if inner is t.element else array(inner, t.length)
    return t


def held_type(t: Type) -> Type:
    """How GLSL holds `t` (the GLSL writer declares integer-matrix struct fields so)."""
    return _held(t)


def _uses_imat(module: ir.Module) -> bool:
    for f in module.functions:
        if _held(f.sig.return_type) is not f.sig.return_type or any(
                _held(p.var.type) is not p.var.type for p in f.sig.params):
            return True
        for n in nodes(f.body):
            t = getattr(n, "type", None) if isinstance(n, ir.Expr) else \
                getattr(getattr(n, "var", None), "type", None)
            if t is not None and _held(t) is not t:
                return True
    return any(_held(g.var.type) is not g.var.type for g in module.globals)


def lower_int_matrices(module: ir.Module) -> ir.Module:
    """`module` with integer and bool matrices held as arrays of rows (module docstring)."""
    if not _uses_imat(module):
        return module
    return _Rows(module).run()


_COMPONENTWISE = frozenset(n for n, d in INTRINSICS.items()
                           if d.params and all(p in ("T", "Tf", "Ti", "Tu", "Tb")
                                               for p in d.params)
                           and d.result in ("T", "B", "I", "U", "F"))


class _Rows:
    def __init__(self, module: ir.Module) -> None:
        self.m = module
        self.vars: dict[ir.Var, ir.Var] = {}
        self.sigs: dict[ir.Signature, ir.Signature] = {}

    # --- declarations ---------------------------------------------------------------------

    def var(self, v: ir.Var) -> ir.Var:
        new = self.vars.get(v)
        if new is None:
            # uniforms keep their type: the cbuffer reader reports what it cannot read
            t = v.type if v.kind is ir.VarKind.UNIFORM else _held(v.type)
            new = v if t is v.type else replace(v, type=t, major=None)
            self.vars[v] = new
        return new

    def sig(self, s: ir.Signature) -> ir.Signature:
        new = self.sigs.get(s)
        if new is None:
            params = tuple(replace(p, var=self.var(p.var)) if self.var(p.var) is not p.var
                           else p for p in s.params)
            ret = _held(s.return_type)
            if ret is s.return_type and all(a is b for a, b in zip(params, s.params,
                                                                    strict=True)):
                new = s
            else:
                new = replace(s, params=params, return_type=ret)
            self.sigs[s] = new
        return new

    def run(self) -> ir.Module:
        m = self.m
        globals_ = tuple(replace(g, var=self.var(g.var),
                                 init=None if g.init is None else self.whole(g.init))
                         for g in m.globals)
        functions = tuple(ir.Function(self.sig(f.sig), self.block(f.body))
                          for f in m.functions)
        entry = None if m.entry is None else self.sig(m.entry)
        return replace(m, globals=globals_, functions=functions, entry=entry)

    # --- statements -----------------------------------------------------------------------

    def block(self, b: ir.Block) -> ir.Block:
        return replace(b, stmts=tuple(self.stmt(s) for s in b.stmts))

    def stmt(self, s: ir.Stmt) -> ir.Stmt:
        if isinstance(s, ir.Block):
            return self.block(s)
        if isinstance(s, ir.Declare):
            return replace(s, var=self.var(s.var),
                           init=None if s.init is None else self.whole(s.init))
        if isinstance(s, ir.Call):
            return replace(s, callee=self.sig(s.callee),
                           args=tuple(self.whole(a) for a in s.args),
                           result=None if s.result is None else self.var(s.result))
        if isinstance(s, ir.Assign):
            target, value = self.expr(s.target), self.whole(s.value)
            if _is_imat(target.type):  # a struct field: stored row by row
                t = target.type
                return ir.Block(tuple(
                    ir.Assign(_row(target, r, t, s.span), ir.Index(
                        value, ir.Literal(INT, r, s.span), vector(t.scalar.kind, t.cols),
                        s.span), s.span) for r in range(t.rows)), s.span)
            return replace(s, target=target, value=value)
        if isinstance(s, ir.Return) and s.value is not None:
            return replace(s, value=self.whole(s.value))
        if isinstance(s, ir.If):
            return replace(s, cond=self.expr(s.cond), then=self.block(s.then),
                           orelse=None if s.orelse is None else self.block(s.orelse))
        if isinstance(s, ir.Loop):
            return replace(s, cond_prelude=self.block(s.cond_prelude),
                           cond=None if s.cond is None else self.expr(s.cond),
                           body=self.block(s.body), step=self.block(s.step))
        return map_children(s, self.expr)

    # --- expressions ------------------------------------------------------------------------

    def whole(self, root: ir.Expr) -> ir.Expr:
        """`root` rewritten, as a whole value: a uniform integer matrix (which keeps its
        matrix type, module docstring) becomes the array of its rows."""
        return _as_rows(self.expr(root))

    def expr(self, root: ir.Expr) -> ir.Expr:
        return map_bottom_up(root, self.node)

    def node(self, old: ir.Expr, e: ir.Expr) -> ir.Expr:
        """`e` (= `old` with its operands rewritten) in held form."""
        if isinstance(e, ir.Load):
            v = self.var(e.var)
            return e if v is e.var else ir.Load(v, e.span)
        t = old.type
        span = e.span
        if isinstance(e, ir.Intrinsic) and e.name in ("mul", "transpose") and any(
                _is_imat(a.type) for a in old.args):
            return self._product(e, old, span)
        if isinstance(e, ir.Convert) and _is_imat(old.value.type) and not _is_imat(t):
            # int matrix -> float matrix: converted rows into the float matrix constructor
            assert isinstance(t, Matrix)
            rows = [ir.Convert(_row(e.value, r, old.value.type, span),
                               vector(t.scalar.kind, t.cols), span) for r in range(t.rows)]
            return ir.Construct(t, tuple(rows), span)
        if isinstance(e, ir.Intrinsic) and e.name in ("all", "any") and _is_imat(
                old.args[0].type):
            (a,), (o,) = e.args, old.args
            joined = None
            for r in range(o.type.rows):
                part = ir.Intrinsic(e.name, (_row(a, r, o.type, span),), t, span)
                joined = part if joined is None else ir.Binary(
                    "&&" if e.name == "all" else "||", joined, part, t, span)
            return joined
        if isinstance(e, ir.Construct) and isinstance(t, (Struct, Array)):
            # a struct or array value: its integer-matrix parts are given as their rows
            args = tuple(_as_rows(a) for a in e.args)
            held = _held(t)
            if held is t and all(a is b for a, b in zip(args, e.args, strict=True)):
                return e
            return replace(e, type=held, args=args)
        if not _is_imat(t):
            if any(_is_imat(getattr(c, "type", None)) for c in _expr_children(old)) and \
                    not isinstance(e, ir.Index):
                return old  # not expressible: the writer reports the integer matrix
            return e
        assert isinstance(t, Matrix)
        if isinstance(e, (ir.Index, ir.Member)):
            # an element of a held array or a struct field: already the row array in GLSL
            # (its rewritten base must be kept: the base's variable may have been replaced)
            return e
        row_t = vector(t.scalar.kind, t.cols)
        held = _held(t)
        if isinstance(e, ir.Construct):
            return ir.Construct(held, self._regroup(e.args, old.args, t, span), span)
        if isinstance(e, ir.Splat):
            return ir.Construct(held, tuple(ir.Splat(e.value, row_t, span)
                                            for _ in range(t.rows)), span)
        rows: list[ir.Expr] = []
        for r in range(t.rows):
            if isinstance(e, ir.Binary):
                rows.append(ir.Binary(e.op, _row(e.lhs, r, old.lhs.type, span),
                                      _row(e.rhs, r, old.rhs.type, span), row_t, span))
            elif isinstance(e, ir.Unary):
                rows.append(ir.Unary(e.op, _row(e.operand, r, old.operand.type, span), row_t,
                                     span))
            elif isinstance(e, ir.Select):
                cond = e.cond if isinstance(old.cond.type, Scalar) else \
                    _row(e.cond, r, old.cond.type, span)
                rows.append(ir.Select(cond, _row(e.true, r, old.true.type, span),
                                      _row(e.false, r, old.false.type, span), row_t, span))
            elif isinstance(e, ir.Convert):
                rows.append(ir.Convert(_row(e.value, r, old.value.type, span), row_t, span))
            elif isinstance(e, ir.Truncate):
                src = _row(e.value, r, old.value.type, span)
                rows.append(ir.Swizzle(src, tuple(range(t.cols)), row_t, span))
            elif isinstance(e, ir.Intrinsic) and e.name in _COMPONENTWISE:
                args = tuple(_row(a, r, o.type, span) if isinstance(o.type, Matrix) else a
                             for a, o in zip(e.args, old.args, strict=True))
                rows.append(ir.Intrinsic(e.name, args, row_t, span))
            else:
                return old  # left for the writer to report (never silently wrong)
        return ir.Construct(held, tuple(rows), span)

    def _regroup(self, args, old_args, t: Matrix, span) -> tuple[ir.Expr, ...]:
        """A matrix constructor's arguments as `t.rows` row vectors."""
        row_t = vector(t.scalar.kind, t.cols)
        if len(args) == t.rows and all(a.type == row_t for a in args):
            return tuple(args)
        comps: list[ir.Expr] = []
        for a, o in zip(args, old_args, strict=True):
            ot = o.type
            if isinstance(ot, Scalar):
                comps.append(a)
            elif isinstance(ot, Vector):
                comps.extend(ir.Swizzle(a, (i,), ot.scalar, span) for i in range(ot.size))
            elif isinstance(ot, Matrix):
                for r in range(ot.rows):
                    row = _row(a, r, ot, span)
                    comps.extend(ir.Swizzle(row, (c,), ot.scalar, span)
                                 for c in range(ot.cols))
        rows = []
        for r in range(t.rows):
            part = comps[r * t.cols:(r + 1) * t.cols]
            rows.append(ir.Construct(row_t, tuple(part), span))
        return tuple(rows)

    def _product(self, e: ir.Intrinsic, old: ir.Intrinsic, span) -> ir.Expr:
        t = old.type
        if e.name == "transpose":
            (a,), (o,) = e.args, old.args
            comps = [_elem(a, c, r, o.type, span) for r in range(t.rows) for c in range(t.cols)]
            return self.node(ir.Construct(t, tuple(comps), span),
                             ir.Construct(t, tuple(comps), span))
        a, b = e.args
        oa, ob = old.args
        rows = oa.type.rows if isinstance(oa.type, Matrix) else 1
        inner = oa.type.cols if isinstance(oa.type, Matrix) else oa.type.size
        cols = ob.type.cols if isinstance(ob.type, Matrix) else 1
        kind = scalar_of(t).kind
        s_t = scalar_of(t)
        comps = []
        for r in range(rows):
            for c in range(cols):
                total = None
                for k in range(inner):
                    x = _elem(a, r, k, oa.type, span) if isinstance(oa.type, Matrix) else \
                        ir.Swizzle(a, (k,), s_t, span)
                    y = _elem(b, k, c, ob.type, span) if isinstance(ob.type, Matrix) else \
                        ir.Swizzle(b, (k,), s_t, span)
                    p = ir.Binary("*", x, y, s_t, span)
                    total = p if total is None else ir.Binary("+", total, p, s_t, span)
                comps.append(total)
        if isinstance(t, Matrix):
            c = ir.Construct(t, tuple(comps), span)
            return self.node(c, c)
        return ir.Construct(vector(kind, len(comps)), tuple(comps), span) \
            if len(comps) > 1 else comps[0]


def _as_rows(e: ir.Expr) -> ir.Expr:
    """`e` (already rewritten) in held form as a whole value: an expression that kept its
    integer-matrix type (a uniform, a struct field), or an array of them, is rebuilt from
    its rows (pure reads, repeated)."""
    t = e.type
    if _is_imat(t):
        return ir.Construct(_held(t), tuple(_row(e, r, t, e.span) for r in range(t.rows)),
                            e.span)
    if isinstance(t, Array) and _held(t) is not t:
        items = tuple(_as_rows(ir.Index(e, ir.Literal(INT, i, e.span), t.element, e.span))
                      for i in range(t.length))
        return ir.Construct(_held(t), items, e.span)
    return e


def _row(x: ir.Expr, r: int, old_type: Type, span) -> ir.Expr:
    """Row r of a (held or float) matrix value, or a scalar operand as it is."""
    if not isinstance(old_type, Matrix):
        return x
    return ir.Index(x, ir.Literal(INT, r, span), vector(old_type.scalar.kind, old_type.cols),
                    span)


def _elem(x: ir.Expr, r: int, c: int, old_type: Matrix, span) -> ir.Expr:
    return ir.Swizzle(_row(x, r, old_type, span), (c,), old_type.scalar, span)


def _expr_children(e: ir.Expr):
    from hlslc.ir.walk import children

    return [c for c in children(e) if isinstance(c, ir.Expr)]
