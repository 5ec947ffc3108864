"""Pass: fold uniforms a scene never changes into constants, then fold constant arithmetic.

`fold_uniforms(module, values)` replaces every read of a uniform named in `values` by that
value (a uniform the scene fixes is a constant of the program) -- scalars and vectors, and
the elements of a uniform array of structs (`gLights`) given as a list of per-element field
dicts (None for an element left uniform), read as `gLights[k]` with a constant `k` (the
unroller, `passes.unroll`, makes them so) -- then folds what became constant:

* `+ - * /` and unary `-` on float scalars and vectors whose operands are both constant,
  evaluated in float32 with NumPy (IEEE float32, correctly rounded; GLSL allows `/` 2.5 ULP,
  so a folded quotient may differ from the driver's by that much); comparisons of float
  scalars; `Splat`, `Swizzle`, `Index` and vector `Construct` of constants; a field of a
  struct constant, an element of an array constant;
* locals declared with a constant initializer (a float scalar or vector, a bool or int
  literal, or a struct or array of constants) and never written again, propagated into
  their reads -- HLSL `const` locals such as Default.hlsl's `shininess`, and after inlining
  (`passes.inline`) the parameters a caller bound to a constant light or material;
* in straight-line code, what a local was last assigned, while nothing it reads changes: a
  constant, a copy of another variable, or (for a local read once) a vector built from loads
  and constants -- so `c + float4(v, 0.0)` becomes `float4(c.xyz + v, c.w)`, and
  `v = float4(a, b); v.w = x;` one `v = float4(a, x);`;
* `If` on a constant condition: the dead branch is dropped;
* exact identities: `x * 1`, `1 * x`, `x / 1`, `x - 0` are `x`; `x + 0` and `0 + x` are `x`
  too, which differs only in the sign of a zero result (`-0 + +0` is `+0`, `x` keeps `-0`;
  the two compare equal and every later operation here but a division by them agrees);
* splats: a constant vector with one value in every component is canonically a `Splat`, an
  operation on splats is the splat of the scalar operation (component-wise the very same
  float32 operations, so exact), and a float vector local that only ever holds splats becomes
  a scalar local read as a splat (`scalarize_splat_locals`) -- a grey light or a grey Fresnel
  R0 then costs one lane array where it cost three.

Invariants: IR -> IR; the module's cbuffers and the entry signature are unchanged (a folded
uniform is simply no longer read, so packers and frame resources need no change); only
float32 and bool values are folded -- integer, half and double arithmetic, matrices and
intrinsics are left to the backends, whose rules for them (D3D's saturating conversions,
NaN-aware min/max) the folder would otherwise have to restate.
"""

from __future__ import annotations

import numpy as np

from hlslc.ir import nodes as ir
from hlslc.ir.types import Array, ScalarKind, Struct, Vector, scalar, scalar_of
from hlslc.ir.walk import map_children, nodes, statements
from hlslc.passes.unroll import int_value, root_var, written
from hlslc.record import replace

_ARITH = {"+": np.add, "-": np.subtract, "*": np.multiply, "/": np.divide}
_COMPARE = {"<": np.less, "<=": np.less_equal, ">": np.greater, ">=": np.greater_equal,
            "==": np.equal, "!=": np.not_equal}
_FLOAT = ScalarKind.FLOAT
_FLT_MIN = np.float32(1.1754944e-38)
_ROUNDS = 16  # fold/scalarize rounds per function; Default.hlsl settles in 4


def _is_float(t) -> bool:
    return (isinstance(t, Vector) and t.scalar.kind is _FLOAT) or \
        (t == scalar(_FLOAT))


def constant(value, t, span=None) -> ir.Expr:
    """An IR constant of scalar or vector type `t` holding `value` (float32-rounded): a
    `Splat` of one literal when every component is the same, else a `Construct`."""
    kind = scalar_of(t).kind
    conv = bool if kind is ScalarKind.BOOL else float
    a = np.asarray(value, dtype=np.bool_ if kind is ScalarKind.BOOL else np.float32)
    if kind is not ScalarKind.BOOL:  # D3D float32 arithmetic flushes denormals to zero
        a = np.where(np.abs(a) < _FLT_MIN, np.float32(0.0) * np.sign(a), a)
    if isinstance(t, Vector):
        flat = np.broadcast_to(a.reshape(-1) if a.size > 1 else a, (t.size,))
        if kind is not ScalarKind.BOOL and np.all(flat.view(np.uint32) == flat[:1].view(np.uint32)):
            return ir.Splat(ir.Literal(t.scalar, conv(flat[0]), span), t, span)
        return ir.Construct(t, tuple(ir.Literal(t.scalar, conv(x), span) for x in flat), span)
    return ir.Literal(t, conv(a.reshape(-1)[0]), span)


def value_of(e: ir.Expr) -> np.ndarray | None:
    """The float32 value of a constant float scalar/vector expression, else None."""
    if not _is_float(e.type):
        return None
    if isinstance(e, ir.Literal):
        return np.float32(e.value)
    if isinstance(e, ir.Splat):
        v = value_of(e.value)
        return None if v is None else np.full(e.type.size, v, np.float32)
    if isinstance(e, ir.Construct) and isinstance(e.type, Vector):
        parts = [value_of(a) for a in e.args]
        if any(p is None for p in parts):
            return None
        return np.concatenate([np.atleast_1d(p) for p in parts]).astype(np.float32)
    return None


def is_constant(e: ir.Expr) -> bool:
    """A literal, a float constant, or a struct/array built of constants."""
    if isinstance(e, ir.Literal) or value_of(e) is not None:
        return True
    return isinstance(e, ir.Construct) and isinstance(e.type, (Struct, Array)) and \
        all(is_constant(a) for a in e.args)


def _all(e: ir.Expr, x: float) -> bool:
    v = value_of(e)
    return v is not None and bool(np.all(v == x))


class _Folder:
    def __init__(self, uniforms: dict) -> None:
        self.uniforms = uniforms
        self.locals: dict[ir.Var, ir.Expr] = {}  # never-written local -> its constant
        self.candidates: set[ir.Var] = set()
        # Locals whose value is known at this point of straight-line code: local -> (the
        # expression last written to it, the variables that expression reads).  Constants;
        # copies of another variable; and vectors built from loads and constants when the
        # local is read once (so substituting never builds the vector twice).  An entry goes
        # when the local or anything its expression reads may have been written since.
        self.known: dict[ir.Var, tuple[ir.Expr, frozenset]] = {}
        self.reads: dict[ir.Var, int] = {}

    def _element(self, e: ir.Index) -> ir.Expr | None:
        """A constant for `uniform_array[k]` when element k of that uniform is folded."""
        base = e.base
        if not (isinstance(base, ir.Load) and base.var.kind is ir.VarKind.UNIFORM and
                isinstance(self.uniforms.get(base.var.name), list)):
            return None
        k = int_value(e.index)
        elements = self.uniforms[base.var.name]
        t = e.type
        if k is None or not 0 <= k < len(elements) or elements[k] is None or \
                not isinstance(t, Struct):
            return None
        if not all(_is_float(f.type) for f in t.fields):
            return None
        return ir.Construct(t, tuple(constant(elements[k][f.name], f.type, e.span)
                                     for f in t.fields), e.span)

    def expr(self, e: ir.Expr) -> ir.Expr:
        if isinstance(e, ir.Load):
            v = e.var
            if v.kind is ir.VarKind.UNIFORM and v.name in self.uniforms and \
                    (_is_float(v.type) or v.type == scalar(ScalarKind.BOOL)):
                return constant(self.uniforms[v.name], v.type, e.span)
            hit = self.locals.get(v)
            if hit is None:
                hit = self.known.get(v, (e,))[0]
            return hit
        if isinstance(e, ir.Index):
            hit = self._element(e)
            if hit is not None:
                return hit
        e = map_children(e, self.expr)
        if isinstance(e, ir.Binary):
            return self._binary(e)
        if isinstance(e, ir.Unary) and e.op == "-" and _is_float(e.type):
            a = value_of(e.operand)
            if a is not None:
                return constant(-a, e.type, e.span)
            if isinstance(e.operand, ir.Splat):
                inner = ir.Unary("-", e.operand.value, e.operand.value.type, e.span)
                return ir.Splat(self.expr(inner), e.type, e.span)
        elif isinstance(e, ir.Member) and isinstance(e.base, ir.Construct) and \
                isinstance(e.base.type, Struct):
            names = [f.name for f in e.base.type.fields]
            return e.base.args[names.index(e.name)]
        elif isinstance(e, ir.Index):
            return self._index(e)
        elif isinstance(e, ir.Swizzle) and isinstance(e.base, ir.Splat):
            value = e.base.value
            return value if len(e.components) == 1 else ir.Splat(value, e.type, e.span)
        elif isinstance(e, ir.Swizzle) and _is_float(e.type):
            a = value_of(e.base)
            if a is not None:
                return constant(np.atleast_1d(a)[list(e.components)], e.type, e.span)
        elif isinstance(e, ir.Truncate) and isinstance(e.value, ir.Splat) and \
                isinstance(e.value.type, Vector):
            v = e.value.value
            return ir.Splat(v, e.type, e.span) if isinstance(e.type, Vector) else v
        elif isinstance(e, (ir.Splat, ir.Construct)):
            a = value_of(e)
            if a is not None and not _canonical(e):
                return constant(a, e.type, e.span)
        return e

    def _index(self, e: ir.Index) -> ir.Expr:
        k = int_value(e.index)
        if k is None:
            return e
        if isinstance(e.base, ir.Construct) and isinstance(e.base.type, Array) and \
                0 <= k < len(e.base.args):
            return e.base.args[k]
        if isinstance(e.base, ir.Splat) and isinstance(e.base.type, Vector):
            return e.base.value
        a = value_of(e.base)
        if a is not None and _is_float(e.type) and 0 <= k < np.size(a):
            return constant(np.atleast_1d(a)[k], e.type, e.span)
        return e

    def _binary(self, e: ir.Binary) -> ir.Expr:
        if e.op in _ARITH and _is_float(e.type) and e.lhs.type == e.type and \
                e.rhs.type == e.type:
            a, b = value_of(e.lhs), value_of(e.rhs)
            if a is not None and b is not None:
                with np.errstate(all="ignore"):
                    return constant(_ARITH[e.op](a, b, dtype=np.float32), e.type, e.span)
            same = _identity(e)
            if same is not None:
                return same
            split = self._split(e)
            if split is not None:
                return split
            if isinstance(e.lhs, ir.Splat) and isinstance(e.rhs, ir.Splat):
                t = e.lhs.value.type
                inner = ir.Binary(e.op, e.lhs.value, e.rhs.value, t, e.span)
                return ir.Splat(self._binary(inner), e.type, e.span)
        elif e.op in _COMPARE and e.type == scalar(ScalarKind.BOOL):
            a, b = value_of(e.lhs), value_of(e.rhs)
            if a is not None and b is not None and np.ndim(a) == 0 and np.ndim(b) == 0:
                return ir.Literal(e.type, bool(_COMPARE[e.op](a, b)), e.span)
        return e

    def block(self, b: ir.Block, keep: bool = False) -> ir.Block:
        """Fold a block in order; `keep`: a block nested in straight-line code, whose final
        knowledge still holds after it (its own locals go out of scope, unread)."""
        outer = self.known
        self.known = dict(outer)
        out = []
        for s in b.stmts:
            if isinstance(s, ir.Loop):  # a later iteration may read what the body writes
                self._forget(written(s))
                self.known = {v: k for v, k in self.known.items() if not k[1]}
            if isinstance(s, ir.Block):
                out.append(self.block(s, keep=True))
                continue
            new = self.stmt(s)
            self._forget(written(new))
            if isinstance(new, ir.Declare) and new.var not in self.locals and \
                    new.init is not None:
                self._learn(new.var, new.init)
            elif isinstance(new, ir.Assign) and isinstance(new.target, ir.Load) and \
                    new.target.var.kind is ir.VarKind.LOCAL:
                self._learn(new.target.var, new.value)
            out.append(new)
        out = _merge_partial_writes(out)
        new_block = b if len(out) == len(b.stmts) and \
            all(x is y for x, y in zip(out, b.stmts, strict=True)) else replace(b, stmts=tuple(out))
        if keep:  # nothing known may name a local whose scope ends here
            self._forget({x.var for x in new_block.stmts if isinstance(x, ir.Declare)})
        else:
            self.known = outer
            self._forget(written(new_block))
        return new_block

    def _forget(self, changed: set) -> None:
        if changed:
            self.known = {v: k for v, k in self.known.items()
                          if v not in changed and not (k[1] & changed)}

    def _learn(self, v: ir.Var, value: ir.Expr) -> None:
        if is_constant(value):
            self.known[v] = (value, frozenset())
        elif isinstance(value, ir.Load) and value.var is not v:
            self.known[v] = (value, frozenset((value.var,)))
        elif isinstance(value, ir.Construct) and isinstance(value.type, Vector) and \
                self.reads.get(v) == 1 and \
                all(isinstance(a, ir.Load) or is_constant(a) for a in value.args):
            deps = frozenset(a.var for a in value.args if isinstance(a, ir.Load))
            if v not in deps:
                self.known[v] = (value, deps)

    def _split(self, e: ir.Binary) -> ir.Expr | None:
        """`c op float4(a, b)` with a constant `c` as `float4(c.xyz op a, c.w op b)`: the same
        component operations, and each part may fold further (`c.w + 0.0`)."""
        for const, parts, left in ((e.lhs, e.rhs, True), (e.rhs, e.lhs, False)):
            c = value_of(const)
            if c is None or not isinstance(parts, ir.Construct) or len(parts.args) < 2:
                continue
            out, k = [], 0
            for a in parts.args:
                n = a.type.size if isinstance(a.type, Vector) else 1
                piece = constant(c[k:k + n] if n > 1 else c[k], a.type, const.span)
                lhs, rhs = (piece, a) if left else (a, piece)
                out.append(self._binary(ir.Binary(e.op, lhs, rhs, a.type, e.span)))
                k += n
            return ir.Construct(e.type, tuple(out), e.span)
        return None

    def stmt(self, s: ir.Stmt) -> ir.Stmt:
        if isinstance(s, ir.Block):
            return self.block(s)
        if isinstance(s, ir.If):
            s = replace(s, cond=self.expr(s.cond)) if s.cond is not None else s
            if isinstance(s.cond, ir.Literal):
                taken = s.then if s.cond.value else s.orelse
                return self.stmt(taken) if taken is not None else ir.Block((), s.span)
            return map_children(s, lambda c: self.stmt(c) if isinstance(c, ir.Stmt) else c)
        if isinstance(s, ir.Declare):
            s = map_children(s, self.expr)
            if s.var in self.candidates and s.init is not None and \
                    (is_constant(s.init) or _alias(s.init, self.candidates)):
                self.locals[s.var] = s.init
            return s
        if isinstance(s, ir.Assign):  # an l-value's root stays a Load; its indices fold
            target, value = self._target(s.target), self.expr(s.value)
            if target is s.target and value is s.value:
                return s
            return replace(s, target=target, value=value)
        if isinstance(s, ir.Call):
            args = tuple(self._target(a) if p.direction is not ir.ParamDir.IN
                         else self.expr(a) for p, a in zip(s.callee.params, s.args,
                                                           strict=True))
            return s if args == s.args else replace(s, args=args)
        return map_children(s, lambda c: self.stmt(c) if isinstance(c, ir.Stmt)
                            else self.expr(c))

    def _target(self, t: ir.Expr) -> ir.Expr:
        if isinstance(t, ir.Load):
            return t
        base = self._target(t.base)
        if isinstance(t, ir.Index):
            index = self.expr(t.index)
            return t if base is t.base and index is t.index else \
                replace(t, base=base, index=index)
        return t if base is t.base else replace(t, base=base)

    def function(self, f: ir.Function) -> ir.Function:
        self.candidates = _never_written(f.body)
        self.reads = _read_counts(f.body)
        body = self.stmt(f.body)
        return f if body is f.body else replace(f, body=body)


def _read_counts(body: ir.Block) -> dict[ir.Var, int]:
    """How many times each variable is read (the root of an assignment's target is not)."""
    counts: dict[ir.Var, int] = {}
    for n in nodes(body):
        if isinstance(n, ir.Load):
            counts[n.var] = counts.get(n.var, 0) + 1
        elif isinstance(n, ir.Assign):
            v = root_var(n.target)
            counts[v] = counts.get(v, 0) - 1
    return counts


def _merge_partial_writes(stmts: list[ir.Stmt]) -> list[ir.Stmt]:
    """`v = float4(a, b); v.w = c;` as `v = float4(a, c);` when the swizzle names exactly the
    components of some parts of the Construct and `c` does not read `v` (one copy of v
    fewer; Default.hlsl's `litColor.a = gDiffuseAlbedo.a`)."""
    out: list[ir.Stmt] = []
    for s in stmts:
        prev = out[-1] if out else None
        whole = prev.init if isinstance(prev, ir.Declare) else \
            prev.value if isinstance(prev, ir.Assign) and isinstance(prev.target, ir.Load) \
            else None
        var = prev.var if isinstance(prev, ir.Declare) else \
            prev.target.var if whole is not None else None
        if isinstance(whole, ir.Construct) and isinstance(whole.type, Vector) and \
                isinstance(s, ir.Assign) and isinstance(s.target, ir.Swizzle) and \
                isinstance(s.target.base, ir.Load) and s.target.base.var is var and \
                not any(isinstance(n, ir.Load) and n.var is var for n in nodes(s.value)):
            args = _replace_parts(whole, s.target.components, s.value)
            if args is not None:
                new = ir.Construct(whole.type, args, whole.span)
                out[-1] = replace(prev, init=new) if isinstance(prev, ir.Declare) else \
                    replace(prev, value=new)
                continue
        out.append(s)
    return out


def _replace_parts(whole: ir.Construct, comps: tuple[int, ...], value: ir.Expr):
    """The Construct's args with the parts covering exactly `comps` (in order) replaced by
    `value`, or None when the components do not line up with whole parts."""
    starts, k = [], 0
    for a in whole.args:
        n = a.type.size if isinstance(a.type, Vector) else 1
        starts.append((k, n))
        k += n
    first, last = comps[0], comps[-1]
    if list(comps) != list(range(first, last + 1)):
        return None
    hit = [i for i, (k, n) in enumerate(starts) if first <= k and k + n <= last + 1]
    if not hit or starts[hit[0]][0] != first or sum(starts[i][1] for i in hit) != len(comps):
        return None
    if len(hit) != 1 or value.type != whole.args[hit[0]].type:
        return None
    args = list(whole.args)
    args[hit[0]] = value
    return tuple(args)


def _alias(e: ir.Expr, candidates: set) -> bool:
    """A read of a variable that never changes: a uniform, or a never-written local (so a
    never-written copy of it may be replaced by it)."""
    return isinstance(e, ir.Load) and (e.var.kind is ir.VarKind.UNIFORM or e.var in candidates)


def _identity(e: ir.Binary) -> ir.Expr | None:
    """`x` for `x * 1`, `1 * x`, `x / 1`, `x - 0`, `x + 0`, `0 + x` (see the docstring);
    `x / 2^k` as `x * 2^-k` (both the correctly rounded x * 2^-k: exact, and a product is
    several times cheaper than a quotient on NumPy and GPUs alike)."""
    if e.op == "/":
        c = value_of(e.rhs)
        if c is not None:
            mant, exp = np.frexp(np.atleast_1d(c).astype(np.float64))
            if np.all(np.abs(mant) == 0.5) and np.all(np.abs(exp - 1) <= 126) and \
                    not _all(e.rhs, 1.0):
                return ir.Binary("*", e.lhs, constant(1.0 / np.float64(c), e.type, e.rhs.span),
                                 e.type, e.span)
    if e.op == "*":
        return e.rhs if _all(e.lhs, 1.0) else e.lhs if _all(e.rhs, 1.0) else None
    if e.op == "/":
        return e.lhs if _all(e.rhs, 1.0) else None
    if e.op == "-":
        return e.lhs if _all(e.rhs, 0.0) else None
    if e.op == "+":
        return e.rhs if _all(e.lhs, 0.0) else e.lhs if _all(e.rhs, 0.0) else None
    return None


def _canonical(e: ir.Expr) -> bool:
    """Already what `constant` would build: a Splat of a literal, or a Construct of literals
    that are not all the same."""
    if isinstance(e, ir.Splat):
        return isinstance(e.value, ir.Literal)
    if not (isinstance(e, ir.Construct) and len(e.args) == getattr(e.type, "size", 0) and
            all(isinstance(a, ir.Literal) for a in e.args)):
        return False
    return isinstance(constant(value_of(e), e.type), ir.Construct)


def _never_written(body: ir.Block) -> set[ir.Var]:
    """Locals declared exactly once and never assigned or passed as out/inout."""
    declared: dict[ir.Var, int] = {}
    changed: set[ir.Var] = set()
    for s in statements(body):
        if isinstance(s, ir.Declare):
            declared[s.var] = declared.get(s.var, 0) + 1
        elif isinstance(s, (ir.Assign, ir.Call)):
            changed |= written(s)
    return {v for v, n in declared.items() if n == 1 and v not in changed}


def scalarize_splat_locals(f: ir.Function) -> ir.Function:
    """`f` with each float vector local that only ever holds splats turned into a scalar
    local, its reads into splats of it.  Optimistic, so `s = s / (s + 1)` qualifies: every
    candidate (written only whole, never by a call) is assumed a splat, and those with a
    written value that is not splat-like under that assumption are dropped until none is."""
    writes: dict[ir.Var, list] = {}
    for s in statements(f.body):
        if isinstance(s, ir.Declare) and isinstance(s.var.type, Vector) and \
                s.var.type.scalar.kind is _FLOAT:
            writes.setdefault(s.var, []).append(s.init)
        elif isinstance(s, ir.Assign) and root_var(s.target) in writes:
            v = root_var(s.target)
            writes[v].append(s.value if isinstance(s.target, ir.Load) else False)
        elif isinstance(s, ir.Call):
            for v in written(s) & set(writes):
                writes[v].append(False)
    chosen = set(writes)
    while True:
        bad = {v for v in chosen if not all(w is None or (w is not False and
                                                           _splat_like(w, chosen))
                                            for w in writes[v])}
        if not bad:
            break
        chosen -= bad
    if not chosen:
        return f
    scalars = {v: ir.Var(v.name, v.type.scalar, ir.VarKind.LOCAL, v.const, span=v.span)
               for v in writes if v in chosen}
    return replace(f, body=_scalarize(f.body, scalars))


def _splat_like(e: ir.Expr, chosen: set) -> bool:
    if isinstance(e, ir.Splat) or (isinstance(e, ir.Load) and e.var in chosen):
        return True
    if isinstance(e, ir.Binary) and e.op in _ARITH:
        return _splat_like(e.lhs, chosen) and _splat_like(e.rhs, chosen)
    return isinstance(e, ir.Unary) and e.op == "-" and _splat_like(e.operand, chosen)


def _scalar_form(e: ir.Expr, scalars: dict) -> ir.Expr:
    """The scalar whose splat a splat-like expression is."""
    if isinstance(e, ir.Splat):
        return _scalarize(e.value, scalars)
    if isinstance(e, ir.Load):
        return ir.Load(scalars[e.var], e.span)
    if isinstance(e, ir.Binary):
        lhs, rhs = _scalar_form(e.lhs, scalars), _scalar_form(e.rhs, scalars)
        return ir.Binary(e.op, lhs, rhs, lhs.type, e.span)
    operand = _scalar_form(e.operand, scalars)
    return ir.Unary(e.op, operand, operand.type, e.span)


def _scalarize(node, scalars: dict):
    if isinstance(node, ir.Declare) and node.var in scalars:
        init = None if node.init is None else _scalar_form(node.init, scalars)
        return ir.Declare(scalars[node.var], init, node.span)
    if isinstance(node, ir.Assign) and isinstance(node.target, ir.Load) and \
            node.target.var in scalars:
        var = scalars[node.target.var]
        return ir.Assign(ir.Load(var, node.target.span), _scalar_form(node.value, scalars),
                         node.span)
    if isinstance(node, ir.Load) and node.var in scalars:
        return ir.Splat(ir.Load(scalars[node.var], node.span), node.var.type, node.span)
    return map_children(node, lambda c: _scalarize(c, scalars))


def _check(module: ir.Module, values: dict) -> dict:
    known = {v.name: v for v in module.uniforms()}
    unknown = sorted(set(values) - set(known))
    if unknown:
        raise ValueError(f"fold_uniforms: no uniform named {', '.join(unknown)}")
    out = {}
    for k, v in values.items():
        if isinstance(known[k].type, Array):
            out[k] = list(v)
        else:
            out[k] = np.asarray(v, dtype=np.float64)
    return out


def fold_uniforms(module: ir.Module, values: dict) -> ir.Module:
    """`module` with the uniforms in `values` read as constants, and constants folded."""
    folder = _Folder(_check(module, values))
    funcs = []
    for f in module.functions:
        for _ in range(_ROUNDS):  # a scalarized local can make the next one foldable
            new = scalarize_splat_locals(folder.function(f))
            if new is f or new == f:  # (a round may rebuild equal nodes)
                break
            f = new
        funcs.append(f)
    if all(a is b for a, b in zip(funcs, module.functions, strict=True)):
        return module
    return replace(module, functions=tuple(funcs))


def count_nodes(module: ir.Module) -> int:
    """Expression and statement nodes of the module's functions, literals not counted (a
    folded vector is one node), for --explain."""
    return sum(1 for f in module.functions for n in nodes(f.body)
               if not isinstance(n, ir.Literal))

