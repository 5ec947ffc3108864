"""Pass `--stable`: rewrite the numerical hazards of lighting code into guarded forms.

Stage: passes (an opt-in, meaning-changing IR -> IR rewrite; `passes.pipeline.prepare` runs it
before `legalize` when `stable=True`, and `hlslc.run.np` / `hlslc.run.gl` apply it for
`load_function(..., stable=True)`).  Without it a shader keeps exactly the D3D semantics of
docs/semantics.md -- what a GPU does, NaN included.  With it every hazard below gives a finite
value and, where the mathematics has one, its limit.  docs/stability.md lists each rewrite with
what it changes, and the measured outcome of every hard case before and after.

The rewrites (each replaces one node; its operands are bound once with `Builder.let`):

* `normalize(v)`: `v / sqrt(d2)` with `d2 = dot(v, v)` where d2 is a finite normal float32
  number (2^-126 < d2 < inf), else the scaled form `w * rsqrt(dot(w, w))`, `w = v / max|v_i|`,
  exact for |v|^2 that underflows or overflows, and 0 for the zero vector.  The fallback is a
  branch taken only by the lanes that need it (`_guarded`): the common path costs two compares.
* `length(v)`: `sqrt(d2)` in the same range, else `max|v_i| * sqrt(dot(w, w))` (0 for 0,
  inf for an infinite component).
* float `a / b` with a denominator that is neither a non-zero constant nor a sum with a
  positive constant (`positive_sum`: spec / (spec + 1) is left alone): `b == 0` is replaced by
  2^-126, the smallest normal float32: 0 / 0 becomes 0 (a zero-length light vector stays zero;
  CalcAttenuation at FalloffStart == FalloffEnd == d becomes saturate(0) = 0, the limit of the
  linear falloff at its end), and x / 0 becomes x * 2^126 -- at least 1 in magnitude for any
  normal x, +-inf from |x| = 4 on, as IEEE's x / 0 -- so saturate gives the step's 1 or 0
  on every executor (llvmpipe's x / 0 is 0).  In float16 the constant rounds to 0 and this
  guard does nothing.
* `pow(x, y)`: 1 where `y == 0` or `x == 1` (pow(0, 0) = 1 as C99 and NumPy define it, with
  no dependence on whether a tiny x was flushed; pow(1, inf) = 1), else D3D's pow.  A scalar
  base that is a dot product (through max/min/saturate: the Blinn-Phong and spot-cone
  cosines) is clamped to [y == 0 ? 1 : 0, 1] instead -- rounding can push the cosine of unit
  vectors to 1 + 2^-23, which pow(., 1e7) turns into 3.3, and a negative cosine raised to a
  power (NaN in D3D) becomes 0 -- with pow(1, inf) fixed in a branch on isinf(y).
* `acos(x)`, `asin(x)` of a dot product: x clamped to [-1, 1]; `sqrt(a - b)` where b holds a
  dot product (1 - cos^2): the operand clamped to >= 0.

Why these thresholds: float32 is the widest type every executor has (GL is float32); in
float64 the fallback is taken more often than needed, still exact; in float16 2^-126 rounds
to 0, which keeps the test meaningful (d2 > 0).

Invariants: the result keeps every invariant of `hlslc.ir.nodes` (new nodes are typed,
selects have bool conditions of the right shape, operands read twice are bound to locals
declared before the statement); spans of new nodes are those of the node replaced; the pass is
deterministic.  It is not idempotent (a second run guards the guards again, harmlessly), so
every route applies it exactly once.  `sites(module)` reports the nodes it rewrites, for the
hazard report (`passes.hazards`), so "--stable fixes it" is read off this pass itself.
"""

from __future__ import annotations

import math

from hlslc.ir import nodes as ir
from hlslc.ir.types import Scalar, Vector, scalar_of
from hlslc.ir.walk import nodes
from hlslc.passes.legalize import Builder, _Legalizer
from hlslc.record import replace

LO = 2.0 ** -126  # the smallest normal float32: below it |v|^2 has lost bits
HI = math.inf  # |v|^2 overflowed; a finite |v|^2 is accurate (each term is at most it)
DIV_ZERO = 2.0 ** -126  # stands in for a zero denominator (float16: rounds to 0, no guard)

# Intrinsics that pass a dot product's value through unchanged in the range that matters.
_PASS_THROUGH = ("max", "min", "saturate", "clamp")


def stabilize(module: ir.Module) -> ir.Module:
    """`module` with every hazard of the module docstring rewritten."""
    st = _Stabilizer()
    functions = tuple(f if (b := st.block(f.body)) is f.body else replace(f, body=b)
                      for f in module.functions)
    st.hoist = False
    globals_ = tuple(g if g.init is None else replace(g, init=st.expr(g.init))
                     for g in module.globals)
    if all(a is b for a, b in zip(functions, module.functions, strict=True)) and \
            all(a is b for a, b in zip(globals_, module.globals, strict=True)):
        return module
    return replace(module, functions=functions, globals=globals_)


def rule_of(e: ir.Expr) -> str | None:
    """The name of the rewrite `stabilize` applies to node `e`, or None."""
    if isinstance(e, ir.Intrinsic):
        if not scalar_of(e.type).kind.is_float:
            return None
        if e.name in ("normalize", "length", "pow"):
            return e.name
        if e.name in ("acos", "asin") and from_dot(e.args[0]):
            return "cosine"
        if e.name == "sqrt" and isinstance(e.args[0], ir.Binary) and e.args[0].op == "-" \
                and any(from_dot(n) for n in nodes(e.args[0].rhs) if isinstance(n, ir.Expr)):
            return "sqrt"
        return None
    if isinstance(e, ir.Binary) and e.op == "/" and scalar_of(e.type).kind.is_float \
            and not _nonzero_constant(e.rhs) and not positive_sum(e.rhs):
        return "divide"
    return None


def positive_sum(e: ir.Expr) -> bool:
    """Whether `e` is `x + c` (either order) with c a positive constant: zero only for a
    negative x, which the lighting model's terms are not (spec / (spec + 1))."""
    if not (isinstance(e, ir.Binary) and e.op == "+"):
        return False
    for side in (e.lhs, e.rhs):
        while isinstance(side, ir.Splat):
            side = side.value
        if isinstance(side, ir.Literal) and float(side.value) > 0:
            return True
    return False


def from_dot(e: ir.Expr) -> bool:
    """Whether `e` is a dot product, or one passed through max/min/saturate/clamp/negation."""
    while True:
        if isinstance(e, ir.Intrinsic) and e.name == "dot":
            return True
        if isinstance(e, ir.Unary) and e.op == "-":
            e = e.operand
        elif isinstance(e, ir.Intrinsic) and e.name in _PASS_THROUGH:
            return any(from_dot(a) for a in e.args)
        else:
            return False


def _nonzero_constant(e: ir.Expr) -> bool:
    while isinstance(e, ir.Splat):
        e = e.value
    return isinstance(e, ir.Literal) and float(e.value) != 0.0


class _Stabilizer(_Legalizer):
    """The legalizer's statement walk (pending locals, loop preludes), with `node` rewriting
    the hazards instead of expanding intrinsics."""

    def __init__(self) -> None:
        super().__init__(frozenset())
        self.building = False

    def node(self, e: ir.Expr) -> ir.Expr:
        # Nodes a rewrite builds come back through here (Builder.bin/call): leave them alone.
        if self.building:
            return e
        rule = rule_of(e)
        if rule is None:
            return e
        self.building = True
        try:
            return _RULES[rule](Builder(self, e.span, "st_" + rule), e)
        finally:
            self.building = False


# --- the rewrites ---------------------------------------------------------------------------

def _out_of_range(b: Builder, d2: ir.Expr) -> ir.Expr:
    """|v|^2 not a finite normal float32 (NaN is neither: it stays on the fast path, NaN)."""
    return b.bin("||", b.bin("<=", d2, b.lit(d2, LO)), b.bin(">=", d2, b.lit(d2, HI)))


def _scaled(b: Builder, v: ir.Expr) -> tuple[ir.Expr, ir.Expr]:
    """(w, s) with v = s * w, s = max |v_i| and max |w_i| = 1 (w = 0, s = 0 for v = 0)."""
    s = b.let(b.call("abs", b.comp(v, 0)), "s")
    n = v.type.size if isinstance(v.type, Vector) else 1
    for i in range(1, n):
        c = b.let(b.call("abs", b.comp(v, i)), "c")
        s = b.let(b.sel(b.bin(">", c, s), c, s), "s")
    safe = b.sel(b.bin(">", s, b.lit(s, 0)), s, b.lit(s, 1))
    return b.let(b.bin("/", v, b.splat(safe, v.type)), "w"), s


def _unit_dot(b: Builder, w: ir.Expr) -> ir.Expr:
    """dot(w, w) of a scaled vector, 1 where w = 0 (so rsqrt of it is finite)."""
    dw = b.let(b.call("dot", w, w), "dw")
    return b.sel(b.bin("<", dw, b.lit(dw, 1)), b.lit(dw, 1), dw)


def _guarded(b: Builder, bad: ir.Expr, fast: ir.Expr, slow_of) -> ir.Expr:
    """`slow_of(b, fast)` where `bad` (a bool scalar), else `fast`.  Where statements can be
    added, the slow path is a branch (`r = fast; if (bad) { r = slow_of(b, r); }`): the NumPy
    backend skips a branch no lane takes (and a lane-invariant one in plain Python), GL
    branches coherently, so the common path costs only computing `bad`.  In a static
    initializer it is a select."""
    lz = b.lz
    if not lz.hoist:
        return b.sel(bad, slow_of(b, fast), fast)
    var = ir.Var(f"{b.rule}_r", fast.type, ir.VarKind.LOCAL, span=b.span)
    lz.pending.append(ir.Declare(var, fast, b.span))
    outer, lz.pending = lz.pending, []
    slow = slow_of(b, ir.Load(var, b.span))
    inner, lz.pending = lz.pending, outer
    body = ir.Block((*inner, ir.Assign(ir.Load(var, b.span), slow, b.span)), b.span)
    lz.pending.append(ir.If(bad, body, None, (), b.span))
    return ir.Load(var, b.span)


def _normalize(b: Builder, e: ir.Intrinsic) -> ir.Expr:
    v = b.let(e.args[0], "v")
    d2 = b.let(b.call("dot", v, v), "d2")
    # v / sqrt(d2) rather than v * rsqrt(d2): the same rounding class (GLSL 4.30 s4.7.1
    # bounds both), and on NumPy, where rsqrt is 1 / sqrt, one pass fewer.
    fast = b.bin("/", v, b.splat(b.call("sqrt", d2), v.type))

    def slow(b: Builder, _fast: ir.Expr) -> ir.Expr:
        w, _ = _scaled(b, v)
        return b.bin("*", w, b.splat(b.call("rsqrt", _unit_dot(b, w)), v.type))
    return _guarded(b, _out_of_range(b, d2), fast, slow)


def _length(b: Builder, e: ir.Intrinsic) -> ir.Expr:
    v = b.let(e.args[0], "v")
    d2 = b.let(b.call("dot", v, v), "d2")

    def slow(b: Builder, _fast: ir.Expr) -> ir.Expr:
        w, s = _scaled(b, v)
        scaled = b.bin("*", s, b.call("sqrt", b.call("dot", w, w)))
        # An infinite component makes w NaN; the length is then s itself (inf).
        return b.sel(b.bin("==", s, b.lit(s, HI)), s, scaled)
    return _guarded(b, _out_of_range(b, d2), b.call("sqrt", d2), slow)


def _divide(b: Builder, e: ir.Binary) -> ir.Expr:
    den = b.let(e.rhs, "den")
    safe = b.sel(b.bin("==", den, b.lit(den, 0)), b.lit(den, DIV_ZERO), den)
    return ir.Binary("/", e.lhs, safe, e.type, e.span)


def _at_most_one(b: Builder, x: ir.Expr) -> ir.Expr:
    x = b.let(x, "cos")
    return b.sel(b.bin(">", x, b.lit(x, 1)), b.lit(x, 1), x)


def _pow(b: Builder, e: ir.Intrinsic) -> ir.Expr:
    x, y = e.args
    y = b.let(y, "y")
    one, zero = b.lit(y, 1), b.lit(y, 0)
    if from_dot(x) and isinstance(e.type, Scalar):
        # The cosine clamped to [lo, 1] with lo = (y == 0 ? 1 : 0): pow(0, 0) becomes
        # pow(1, 0) = 1, and for an exponent that is lane-invariant (a material or light
        # constant) lo costs nothing per lane -- the clamp is the max the source already has
        # plus one min.  pow(1, +-inf) (NaN as exp2(inf * 0)) is fixed in a branch on isinf(y),
        # also lane-invariant in practice.
        lo = b.sel(b.bin("==", y, zero), one, zero)
        x = b.let(b.call("min", b.call("max", _cosine_of(x), lo), one), "x")

        def at_inf(b: Builder, r: ir.Expr) -> ir.Expr:
            return b.sel(b.bin("==", x, one), one, r)
        return _guarded(b, b.call("isinf", y), b.call("pow", x, y, type=e.type), at_inf)
    x = b.let(x, "x")
    trivial = b.bin("||", b.bin("==", y, zero), b.bin("==", x, one))
    return b.sel(trivial, one, b.call("pow", x, y, type=e.type))


def _cosine_of(x: ir.Expr) -> ir.Expr:
    """The dot product under a `max(., 0)` the source applied (it is replaced by the clamp)."""
    if isinstance(x, ir.Intrinsic) and x.name == "max" and any(
            isinstance(a, ir.Literal) and float(a.value) == 0.0 for a in x.args):
        return next(a for a in x.args if not isinstance(a, ir.Literal))
    return x


def _cosine(b: Builder, e: ir.Intrinsic) -> ir.Expr:
    x = b.let(_at_most_one(b, e.args[0]), "cos")
    x = b.sel(b.bin("<", x, b.lit(x, -1)), b.lit(x, -1), x)
    return b.call(e.name, x, type=e.type)


def _sqrt(b: Builder, e: ir.Intrinsic) -> ir.Expr:
    x = b.let(e.args[0], "x")
    return b.call("sqrt", b.sel(b.bin("<", x, b.lit(x, 0)), b.lit(x, 0), x), type=e.type)


_RULES = {"normalize": _normalize, "length": _length, "divide": _divide, "pow": _pow,
          "cosine": _cosine, "sqrt": _sqrt}



def sites(module: ir.Module) -> list[tuple[str, ir.Expr]]:
    """(rule, node) for every node of `module`'s functions `stabilize` would rewrite, in
    source order."""
    return [(rule, n) for f in module.functions for n in nodes(f.body)
            if isinstance(n, ir.Expr) and (rule := rule_of(n)) is not None]
