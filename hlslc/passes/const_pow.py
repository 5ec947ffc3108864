"""Pass: `pow(x, c)` with a constant exponent and a base known to be >= 0, as cheaper arithmetic.

Stage: passes (scene specialization, IR -> IR; `passes.pipeline.specialize(..., pow=True)`
runs it after folding, so it sees the exponents a scene fixes: Blinn-Phong's
m = (1 - roughness) * 256 once a material is folded, a static spot light's SpotPower).  A
uniform exponent is left alone, so the generic shader never changes.

Which `pow` it rewrites: the exponent a float32 constant c (a literal, or the splat of one)
with 0 < c < inf, and the base x of a form that is never negative and never NaN under the D3D
rules -- `max(a, k)` / `max(k, a)` with a constant k >= 0 (D3D's max returns the non-NaN
operand), `saturate(a)` (saturate(NaN) is 0), or a non-negative constant.  On that domain
D3D's pow is exp2(c log2 x) for x > 0 and 0 at x = 0, and a value below 2^-126 is flushed to
0.  With lo the least float32 whose exact c-th power is >= 2^-126 (`flush_bound`), every
rewrite has the form

    x < lo:  0                         (exact: there x^c < 2^-126, which D3D flushes)
    x >= lo: P(max(x, lo))             (the clamp keeps every operation off subnormals)

with P, by exponent:

* c = 1: x itself, exactly (no clamp);  c = 1/2: sqrt(x), correctly rounded (no clamp);
* c an integer 2..MAX_CHAIN: binary powering (squarings and products, at most
  2 floor(log2 c) multiplications).  Each product is correctly rounded (IEEE on NumPy; GLSL
  4.60 s4.7.1: `a * b` correctly rounded), so the result has relative error at most
  (1 + u)^(c-1) - 1 ~ (c - 1) u, u = 2^-24 (31 u = 1.8e-6 at c = 32);
* any other c: exp(c * log(x)).  With E_log and E_exp the ULP errors of the target's float32
  log and exp (one ULP <= 2^-23 of the value) and t = c ln x, the relative error is at most
  |t| (2 E_log + 1) u + 2 E_exp u to first order.  Results that survive the flush have
  |t| <= 87.34, and the absolute error of a result p = e^t is at most
  p |t| (2 E_log + 1) u + 2 E_exp u p <= ((2 E_log + 1) / e + 2 E_exp) u, since p |t| <= 1/e.
  NumPy's float32 log and exp are taken as E_log, E_exp <= 4 (measured here: 3.18 and below
  3; tests/test_scene_specialize.py measures both against float64 and fails above 4), so
  the absolute error is at most ((2 E_log + 1) / e + 2 E_exp) u = 11.3 u = 6.7e-7 for every
  c.  GLSL allows exp 3 + 2|t| ULP and log an absolute 2^-21 near 1: the same kind of bound
  as for the pow it replaces (GL computes D3D's pow as exp2(y log2 x), with exp2 and log2
  bounded alike).

Against D3D's pow (which the NumPy runtime computes as np.power, within a ULP) these are the
whole difference; docs/scenes.md carries the bound through Blinn-Phong to the picture.

Invariants: IR -> IR through `legalize.Rewriter` (a base read twice is bound once with
`Builder.let`); spans of new nodes are the pow's; deterministic; a module without a matching
pow is returned unchanged (the same object).
"""

from __future__ import annotations

import math

import numpy as np

from hlslc.ir import nodes as ir
from hlslc.ir.types import ScalarKind, scalar_of
from hlslc.passes.legalize import Builder, Rewriter

MAX_CHAIN = 32  # integer exponents up to this are powered by products (relative error <= 31 u)
_FLT_MIN = 2.0 ** -126


def exponent_of(e: ir.Expr) -> float | None:
    """The value of a constant float exponent (a literal or a splat of one), else None."""
    while isinstance(e, ir.Splat):
        e = e.value
    if isinstance(e, ir.Literal) and scalar_of(e.type).kind is ScalarKind.FLOAT:
        return float(e.value)
    return None


def never_negative(e: ir.Expr) -> bool:
    """Whether `e` is >= 0 and not NaN on every lane under the D3D rules (see the module
    docstring): max with a constant >= 0, saturate, or such a constant."""
    c = exponent_of(e)
    if c is not None:
        return c >= 0.0
    if isinstance(e, ir.Intrinsic) and e.name == "saturate":
        return True
    if isinstance(e, ir.Intrinsic) and e.name == "max" and len(e.args) == 2:
        return any((k := exponent_of(a)) is not None and k >= 0.0 for a in e.args)
    return False


def flush_bound(c: float) -> np.float32:
    """The least float32 lo with lo^c >= 2^-126 exactly (c > 0): below it D3D's pow is 0."""
    lo = np.float32(2.0 ** (-126.0 / c))
    one_down = np.nextafter(lo, np.float32(0))
    while float(one_down) > 0 and float(one_down) ** c >= _FLT_MIN:
        lo, one_down = one_down, np.nextafter(one_down, np.float32(0))
    while float(lo) ** c < _FLT_MIN:
        lo = np.nextafter(lo, np.float32(np.inf))
    return lo


def rewrite_pow(module: ir.Module) -> ir.Module:
    """`module` with every matching `pow` rewritten (see the module docstring)."""
    return _ConstPow().module(module)


def form_of(c: float) -> str:
    """Which rewrite an exponent gets: 'identity', 'sqrt', 'chain' or 'explog'."""
    if c == 1.0:
        return "identity"
    if c == 0.5:
        return "sqrt"
    if float(c).is_integer() and 2 <= c <= MAX_CHAIN:
        return "chain"
    return "explog"


class _ConstPow(Rewriter):
    def __init__(self) -> None:
        super().__init__()
        self.building = False

    def node(self, e: ir.Expr) -> ir.Expr:
        if self.building or not (isinstance(e, ir.Intrinsic) and e.name == "pow"):
            return e
        x, y = e.args
        c = exponent_of(y)
        if c is None or not (0.0 < c < math.inf) or \
                scalar_of(e.type).kind is not ScalarKind.FLOAT or not never_negative(x):
            return e
        self.building = True
        try:
            return _rewrite(Builder(self, e.span, "pow"), e, x, c)
        finally:
            self.building = False


def _rewrite(b: Builder, e: ir.Intrinsic, x: ir.Expr, c: float) -> ir.Expr:
    form = form_of(c)
    if form == "identity":
        return x
    if form == "sqrt":
        return b.call("sqrt", x, type=e.type)
    x = b.let(x, "x")
    lo = b.lit(x, float(flush_bound(c)))
    base = b.let(b.call("max", x, lo, type=e.type), "base")
    if form == "chain":
        value = _power(b, base, int(c))
    else:
        value = b.call("exp", b.bin("*", b.lit(x, c), b.call("log", base, type=e.type)),
                       type=e.type)
    return b.sel(b.bin(">=", x, lo), value, b.lit(x, 0.0))


def _power(b: Builder, base: ir.Expr, n: int) -> ir.Expr:
    """base^n by squaring (n >= 2): the squares are bound to locals, the product built up from
    the lowest set bit."""
    out = None
    square = base
    while True:
        if n & 1:
            out = square if out is None else b.bin("*", out, square)
        n >>= 1
        if not n:
            return out
        square = b.let(b.bin("*", square, square), "sq")
