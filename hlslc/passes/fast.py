"""Pass `--fast=...`: opt-in rewrites that trade accuracy for speed, one name per rewrite.

Stage: passes (an opt-in, meaning-changing IR -> IR rewrite; `passes.pipeline.prepare` runs it
before `legalize` when `fast=` names rewrites, after `--stable` when both are asked for, and
`hlslc.run.np` / `hlslc.run.gl` apply it for `load_function(..., fast=...)`).  Each rewrite
replaces one node with a cheaper formula that is equal in exact arithmetic (on the domain
stated) and differs in float rounding; docs/accuracy.md gives the error each introduces
(derived bound and measured worst case) and what it saves on each backend, measured.

The rewrites (`REWRITES`, in the order they are applied):

* `halfvec` -- `normalize(a + b)` becomes `(a + b) * rsqrt(2 + 2 * dot(a, b))`, the identity
  |a + b|^2 = |a|^2 + |b|^2 + 2 a.b = 2 + 2 a.b for *unit* a and b (Blinn-Phong's half vector
  `normalize(toEye + lightVec)`).  It is applied to every normalize of a sum, so it is only
  correct where both operands are unit vectors; it loses all accuracy as a -> -b (the sum and
  2 + 2 a.b both cancel, and rounding in 2 + 2 a.b is then relative error O(eps / (1 + a.b))).
  For unit vectors stored in float32 (|a|^2 = 1 +- ~3 ULP) the scale error is
  ((|a|^2 - 1) + (|b|^2 - 1)) / (2 (1 + a.b)) in relative terms, i.e. a few ULP times
  1 / (1 + a.b).
* `rsqrt` -- `normalize(v)` becomes `v * rsqrt(dot(v, v))` (one reciprocal square root and
  three products instead of a square root and three divisions).  Error: the rounding of
  rsqrt (GLSL 4.30 s4.7.1: inversesqrt 2 ULP; NumPy: 1/sqrt, 1 ULP for two roundings) plus one
  product: <= 3.5 ULP per component against <= 1.5 ULP for v / sqrt(dot(v, v)) (dot's own
  rounding is common to both).
* `pow` -- `pow(x, y)` becomes `exp2(y * log2(x))` with no special cases: what D3D compilers
  emit, so x <= 0 gives whatever log2 and exp2 give (pow(0, 0) = exp2(0 * -inf) = NaN, pow(0,
  y > 0) = 0, x < 0 NaN).  With t = y log2 x, a relative error d in t becomes a relative error
  ln(2) |t| d in the result: <= (ln 2 |t| (E_log2 + 1) + E_exp2) ULP, E the ULP errors of
  log2 and exp2 (GLSL: exp2 3 + 2|t| ULP, log2 3 ULP).  On GL hlslc already computes D3D's
  pow as exp2(y * log2 x) for x > 0, so there the rewrite removes only the x <= 0 selects.

Invariants: the result keeps every invariant of `hlslc.ir.nodes` (operands read twice are
bound once with `Builder.let`); spans of new nodes are those of the node replaced; the output is
deterministic; with no names the module is returned unchanged (the same object).  Unknown names
raise `ValueError` listing the known ones (the commands turn it into a usage error).
"""

from __future__ import annotations

from collections.abc import Iterable

from hlslc.ir import nodes as ir
from hlslc.ir.types import Vector, scalar_of
from hlslc.passes.legalize import Builder, _Legalizer
from hlslc.record import replace

# name -> one-line summary (the --help text and the docs read these)
REWRITES = {
    "halfvec": "normalize(a + b) as (a + b) * rsqrt(2 + 2 dot(a, b)); a, b must be unit",
    "rsqrt": "normalize(v) as v * rsqrt(dot(v, v))",
    "pow": "pow(x, y) as exp2(y * log2(x)), no special cases",
}


def parse_names(text: str | Iterable[str] | None) -> tuple[str, ...]:
    """`"pow,rsqrt"` (or an iterable of names) -> the names in `REWRITES` order, checked."""
    if text is None:
        return ()
    items = text.split(",") if isinstance(text, str) else list(text)
    names = {n.strip() for n in items if n.strip()}
    if "all" in names:
        names = (names - {"all"}) | set(REWRITES)
    unknown = sorted(names - set(REWRITES))
    if unknown:
        raise ValueError(f"unknown --fast rewrite {', '.join(map(repr, unknown))} "
                         f"(known: {', '.join(REWRITES)}, or all)")
    return tuple(n for n in REWRITES if n in names)


def rewrite(module: ir.Module, names: Iterable[str]) -> ir.Module:
    """`module` with the rewrites `names` (see `parse_names`) applied."""
    chosen = parse_names(tuple(names))
    if not chosen:
        return module
    fz = _Fast(chosen)
    functions = tuple(f if (b := fz.block(f.body)) is f.body else replace(f, body=b)
                      for f in module.functions)
    fz.hoist = False
    globals_ = tuple(g if g.init is None else replace(g, init=fz.expr(g.init))
                     for g in module.globals)
    if all(a is b for a, b in zip(functions, module.functions, strict=True)) and \
            all(a is b for a, b in zip(globals_, module.globals, strict=True)):
        return module
    return replace(module, functions=functions, globals=globals_)


def rule_of(e: ir.Expr, chosen: tuple[str, ...]) -> str | None:
    """The rewrite of `chosen` that applies to node `e`, or None."""
    if not isinstance(e, ir.Intrinsic) or not scalar_of(e.type).kind.is_float:
        return None
    if e.name == "normalize" and isinstance(e.type, Vector):
        arg = e.args[0]
        if "halfvec" in chosen and isinstance(arg, ir.Binary) and arg.op == "+" and \
                isinstance(arg.lhs.type, Vector) and isinstance(arg.rhs.type, Vector):
            return "halfvec"
        if "rsqrt" in chosen:
            return "rsqrt"
    if e.name == "pow" and "pow" in chosen:
        return "pow"
    return None


class _Fast(_Legalizer):
    """The legalizer's statement walk (pending locals, loop preludes), with `node` applying
    the chosen rewrites instead of expanding intrinsics."""

    def __init__(self, chosen: tuple[str, ...]) -> None:
        super().__init__(frozenset())
        self.chosen = chosen
        self.building = False

    def node(self, e: ir.Expr) -> ir.Expr:
        if self.building:  # nodes a rewrite builds come back through Builder.bin/call
            return e
        rule = rule_of(e, self.chosen)
        if rule is None:
            return e
        self.building = True
        try:
            return _RULES[rule](Builder(self, e.span, "fast_" + rule), e)
        finally:
            self.building = False


def _halfvec(b: Builder, e: ir.Intrinsic) -> ir.Expr:
    s = e.args[0]
    assert isinstance(s, ir.Binary)
    x, y = b.let(s.lhs, "a"), b.let(s.rhs, "b")
    total = b.bin("+", x, y)
    d = b.call("dot", x, y)
    two = b.lit(d, 2)
    scale = b.call("rsqrt", b.bin("+", two, b.bin("*", two, d)))
    return b.bin("*", total, b.splat(scale, e.type))


def _rsqrt(b: Builder, e: ir.Intrinsic) -> ir.Expr:
    v = b.let(e.args[0], "v")
    return b.bin("*", v, b.splat(b.call("rsqrt", b.call("dot", v, v)), e.type))


def _pow(b: Builder, e: ir.Intrinsic) -> ir.Expr:
    x, y = e.args
    return b.call("exp2", b.bin("*", y, b.call("log2", x)), type=e.type)


_RULES = {"halfvec": _halfvec, "rsqrt": _rsqrt, "pow": _pow}
