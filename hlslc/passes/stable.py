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
  exact for |v|^2 that underflows or overflows, and 0 for the zero vector; a vector with an
  infinite component normalizes to the direction of its infinite components (the limit).
  The fallback is a branch taken only by the lanes that need it (`_guarded`): the common
  path costs two compares and an or.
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
  power (NaN in D3D) becomes 0 -- computed as pow(max(cos, lo), y) with the result 1 where
  the base is >= 1 (a branch: pow(1, y) = 1 for every y, inf included).
* `sqrt(t*t + rest)` (a sum with a squared term): where the sum overflows, `s * sqrt((t/s)^2 +
  rest/s/s)` with s = max |t| over the squared terms -- FresnelExact's g = sqrt(eta^2 - 1 +
  c^2) at R0 = 1 (eta = 2 / 2^-126 = 2^127 by the division guard) is 2^127, so the
  reflectance is its limit 1 instead of inf / inf = NaN.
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
from hlslc.passes.legalize import Builder, Rewriter

LO = 2.0 ** -126  # the smallest normal float32: below it |v|^2 has lost bits
HI = math.inf  # |v|^2 overflowed; a finite |v|^2 is accurate (each term is at most it)
DIV_ZERO = 2.0 ** -126  # stands in for a zero denominator (float16: rounds to 0, no guard)

# Intrinsics that pass a dot product's value through unchanged in the range that matters.
_PASS_THROUGH = ("max", "min", "saturate", "clamp")


def stabilize(module: ir.Module) -> ir.Module:
    """`module` with every hazard of the module docstring rewritten."""
    return _Stabilizer().module(module)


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
        if e.name == "sqrt" and _has_square(e.args[0]):
            return "hypot"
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


def sum_terms(e: ir.Expr) -> list[tuple[float, ir.Expr]]:
    """The signed terms of a `+`/`-` tree (`a*a - 1 + c*c` -> [(1, a*a), (-1, 1), (1, c*c)]);
    a node that is not a float `+`/`-` is one term."""
    out: list[tuple[float, ir.Expr]] = []
    stack = [(1.0, e)]
    while stack:
        sign, x = stack.pop()
        if isinstance(x, ir.Binary) and x.op in ("+", "-") and scalar_of(x.type).kind.is_float:
            stack.append((sign if x.op == "+" else -sign, x.rhs))
            stack.append((sign, x.lhs))
        else:
            out.append((sign, x))
    return out


def square_base(t: ir.Expr) -> ir.Expr | None:
    """t of a term `t * t` (through a splat), else None."""
    while isinstance(t, ir.Splat):
        t = t.value
    if isinstance(t, ir.Binary) and t.op == "*" and t.lhs == t.rhs:
        return t.lhs
    return None


def _has_square(e: ir.Expr) -> bool:
    terms = sum_terms(e)
    return len(terms) > 1 and any(square_base(t) is not None for _, t in terms)


def _nonzero_constant(e: ir.Expr) -> bool:
    while isinstance(e, ir.Splat):
        e = e.value
    return isinstance(e, ir.Literal) and float(e.value) != 0.0


class _Stabilizer(Rewriter):
    """The shared statement walk (`legalize.Rewriter`: pending locals, loop preludes), with
    `node` rewriting the hazards."""

    def __init__(self) -> None:
        super().__init__()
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
    # bounds both), and on NumPy, where rsqrt is 1 / sqrt, one pass fewer.  (Sharing
    # q = sqrt(d2) and 1 / q between the result and a one-compare test q + 1/q >= 2^63 was
    # measured slower on NumPy: a multiply costs about what a division does there.)
    fast = b.bin("/", v, b.splat(b.call("sqrt", d2), v.type))

    def slow(b: Builder, _fast: ir.Expr) -> ir.Expr:
        w, s = _scaled(b, v)
        if isinstance(v.type, Vector):
            # An infinite component makes v / max|v_i| NaN (inf / inf); the limit of v / |v|
            # as those components grow is the direction of the infinite ones alone:
            # (inf, 0, 0) -> (1, 0, 0), (-inf, inf, 0) -> (-1, 1, 0) / sqrt(2).
            inf = b.bin("==", b.call("abs", v), b.lit(v, HI))
            sign = b.sel(b.bin(">", v, b.lit(v, 0)), b.lit(v, 1), b.lit(v, -1))
            w_inf = b.sel(inf, sign, b.lit(v, 0))
            w = b.let(b.sel(b.splat(b.bin("==", s, b.lit(s, HI)), inf.type), w_inf, w), "w")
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
        # The cosine raised to y, x = max(cos, lo) with lo = (y == 0 ? 1 : 0), and 1 wherever
        # x >= 1: rounding can push the cosine of unit vectors to 1 + 2^-23 (pow(., 1e7) =
        # 3.3), pow(1, +-inf) is NaN as exp2(inf * 0), and at y == 0 every lane has x >= 1,
        # so pow(0, 0) = 1.  The source's max(., 0) becomes max(., lo) -- the same op, lo is
        # lane-invariant for a material or light exponent -- and the clamp to 1 is a branch
        # no lane takes in practice (x == 1 exactly needs n == h), one compare per lane
        # instead of a min: the same values as min(max(cos, lo), 1) with pow(1, y) = 1.
        lo = b.sel(b.bin("==", y, zero), one, zero)
        x = b.let(b.call("max", _cosine_of(x), lo), "x")

        def at_one(b: Builder, _r: ir.Expr) -> ir.Expr:
            return one
        return _guarded(b, b.bin(">=", x, one), b.call("pow", x, y, type=e.type), at_one)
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


def _hypot(b: Builder, e: ir.Intrinsic) -> ir.Expr:
    """sqrt(t*t + rest) with t*t overflowed: s * sqrt((t/s)^2 + rest/s/s), s = max |t_i|
    over the squared terms -- the scaled length of a sum of squares (FresnelExact's
    g = sqrt(eta^2 - 1 + c^2) with eta = 2^127 at R0 = 1 is 2^127, not inf)."""
    terms = [(sign, t, square_base(t)) for sign, t in sum_terms(e.args[0])]
    terms = [(sign, t, None if q is None else b.let(q, "t")) for sign, t, q in terms]
    arg = b.let(e.args[0], "a")
    over = b.let(b.bin(">=", arg, b.lit(arg, HI)), "over")
    bad = over if isinstance(over.type, Scalar) else b.call("any", over)

    def slow(b: Builder, fast: ir.Expr) -> ir.Expr:
        s = None
        for _sign, _t, q in terms:
            if q is not None:
                a = b.call("abs", q)
                s = a if s is None else b.call("max", s, b.splat(a, s.type) if
                                                isinstance(a.type, Scalar) else a)
        s = b.let(s, "s")
        safe = b.let(b.sel(b.bin(">", s, b.lit(s, 0)), s, b.lit(s, 1)), "safe")
        total = None
        for sign, t, q in terms:
            if q is not None:
                w = b.bin("/", q, safe)
                part = b.bin("*", w, w)
            else:
                part = b.bin("/", b.bin("/", t, safe), safe)
            part = part if sign > 0 else b.un("-", part)
            total = part if total is None else b.bin("+", total, part)
        scaled = b.bin("*", safe, b.call("sqrt", total, type=e.type))
        scaled = scaled if scaled.type == e.type else b.splat(scaled, e.type)
        return b.sel(over, scaled, fast)
    return _guarded(b, bad, b.call("sqrt", arg, type=e.type), slow)


_RULES = {"normalize": _normalize, "length": _length, "divide": _divide, "pow": _pow,
          "cosine": _cosine, "sqrt": _sqrt, "hypot": _hypot}



def sites(module: ir.Module) -> list[tuple[str, ir.Expr]]:
    """(rule, node) for every node of `module`'s functions `stabilize` would rewrite, in
    source order."""
    return [(rule, n) for f in module.functions for n in nodes(f.body)
            if isinstance(n, ir.Expr) and (rule := rule_of(n)) is not None]
