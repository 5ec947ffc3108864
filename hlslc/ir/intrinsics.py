"""The intrinsic table: each HLSL intrinsic and each D3D-defined operator, defined once.

A row gives the signature (type patterns the lowerer resolves, `front.intrinsic_resolve`), a
one-line note on the D3D semantics, and, where one exists, an `expand` rule: the intrinsic as
simpler IR.  No row says how a backend spells anything.  A backend declares in its own table
(`NATIVE` in `back/glsl_expr.py` and `back/numpy_expr.py`) which names it has natively with exactly
these semantics; `passes.legalize` replaces every other use by its expansion, repeatedly, until
only native names remain (tinygrad's pattern).  docs/semantics.md records each decision the
specs leave open (`x % 0`, NaN through min/max, pow(0, 0), ...) and its source.

Three tables:
* `INTRINSICS`: what HLSL source may call.
* `OPS`: the D3D rules of operators and conversions (integer `/` and `%`, float `%`, shifts,
  float -> int/uint).  `passes.legalize.op_key` names the op of an IR node; the nodes stay
  `Binary`/`Convert` when the target declares the op native.
* `PRIMITIVES`: operations the expansions are built from whose result is fixed only on a safe
  domain (divisor != 0, shift count < 32, ...), which the expansions guarantee.  Every backend
  must declare all of them.  Their names (`raw_*`) are not callable from HLSL.

A capability name is `name` (every overload) or `name.k` for one component class, k in
f (half/float/double), i (int), u (uint), b (bool): GLSL's `min` is exact for integers only,
so GLSL declares `min.i` and `min.u`.  `mul.mat` covers the products with no dimension of 1;
`bool_matrices` says a backend has bool matrices, so expansions over matrices need not go row
by row.

Expansion rules are `rule(b, args, type) -> Expr`: `args` are the (already legal) converted
arguments, `type` the result type, `b` the legalizer's builder (`passes.legalize.Builder`:
`let` binds a value used more than once to a temporary; `lit`, `bin`, `un`, `sel`, `call`,
`conv`, `splat`, `comp`, `row`, `build`, `vec_type`, `maybe_nan`).  A rule may call other
intrinsics; the builder legalizes them in turn.

Type patterns (parameters):
  T    numeric scalar/vector/matrix; all T parameters of a call unify to one shape and kind
       (a scalar argument splats to the common shape; unequal vectors truncate, with a warning)
  Tf   as T, but the unified component kind is float-like: bool/int/uint become float
  V    vector (a scalar counts as a 1-vector); all V parameters unify; Vf float-like
  M    matrix; Mf float-like
  S    a scalar of the unified component kind (refract's eta)
  f    exactly float; f3, f4 exactly float3, float4 (other kinds convert)
  A    any numeric value including bool (all, any); not unified with others
  *    resolved by hand in the lowerer (mul)
Result patterns: T (the unified type), B (bool of T's shape), I (int of T's shape), S (scalar of
the unified kind), V (the unified vector), bool, f3, f4, MT (the transposed matrix), * (by hand).
"""

from __future__ import annotations

import math
from collections.abc import Callable

from hlslc.ir.types import Matrix, ScalarKind, Vector, scalar_of
from hlslc.record import Record

INT_MIN, INT_MAX, UINT_MAX = -(1 << 31), (1 << 31) - 1, (1 << 32) - 1


class IntrinsicDef(Record):
    name: str
    params: tuple[str, ...]  # type patterns, see the module docstring
    result: str  # result pattern
    note: str  # the D3D semantics that matter, in one line
    expand: Callable | None = None  # rule(b, args, type) -> Expr, or None: primitive


def _row(name, params, result, note, expand=None) -> IntrinsicDef:
    return IntrinsicDef(name, tuple(params.split()), result, note, expand)


# --- expansion rules -------------------------------------------------------------------------

def _kind(x):
    return scalar_of(x.type).kind


def _min_max(op):
    def rule(b, args, t):
        # D3D (IEEE minNum/maxNum): a NaN operand yields the other one.  A comparison with a
        # NaN is false, so `a > b ? a : b` already gives b for a NaN a; only a NaN b needs the
        # test, and none is needed when b cannot be NaN (a literal).
        x, y = (b.let(a, n) for a, n in zip(args, "ab", strict=True))
        pick = b.bin(op, x, y)
        if _kind(x).is_float and b.maybe_nan(y):
            pick = b.bin("||", pick, b.call("isnan", y))
        return b.sel(pick, x, y)
    return rule


def _clamp(b, args, t):
    x, lo, hi = args
    return b.call("min", b.call("max", x, lo), hi)


def _saturate(b, args, t):  # max first: saturate(NaN) is 0
    (x,) = args
    return b.call("min", b.call("max", x, b.lit(x, 0)), b.lit(x, 1))


def _lerp(b, args, t):  # x + s * (y - x), not GLSL's mix (lerp(1e8, 1, 1) is 0 in float32)
    x, y, s = args
    x = b.let(x, "x")
    return b.bin("+", x, b.bin("*", s, b.bin("-", y, x)))


def _smoothstep(b, args, t):  # D3D: defined for a >= b too (GLSL's built-in is not)
    lo, hi, x = args
    lo = b.let(lo, "lo")
    u = b.let(b.call("saturate", b.bin("/", b.bin("-", x, lo), b.bin("-", hi, lo))), "t")
    return b.bin("*", b.bin("*", u, u), b.bin("-", b.lit(u, 3), b.bin("*", b.lit(u, 2), u)))


def _fmod(b, args, t):
    # DXC's lowering (HLOperationLower.cpp, TranslateFMod): d = x / y;
    # r = (d >= -d ? frac(|d|) : -frac(|d|)) * y.
    x, y = args
    y = b.let(y, "y")
    d = b.let(b.bin("/", x, y), "d")
    f = b.let(b.call("frac", b.call("abs", d)), "f")
    return b.bin("*", b.sel(b.bin(">=", d, b.un("-", d)), f, b.un("-", f)), y)


def _sign(b, args, t):  # (x > 0) - (x < 0): sign(NaN) is 0
    (x,) = args
    x = b.let(x, "x")
    zero = b.lit(x, 0)
    return b.bin("-", b.conv(b.bin(">", x, zero), ScalarKind.INT),
                 b.conv(b.bin("<", x, zero), ScalarKind.INT))


def _dot(b, args, t):  # in component order, as D3D's dp2/dp3/dp4
    x, y = args
    n = x.type.size if isinstance(x.type, Vector) else 1
    if n == 1:
        return b.bin("*", b.comp(x, 0), b.comp(y, 0))
    x, y = b.let(x, "a"), b.let(y, "b")
    total = b.bin("*", b.comp(x, 0), b.comp(y, 0))
    for i in range(1, n):
        total = b.bin("+", total, b.bin("*", b.comp(x, i), b.comp(y, i)))
    return total


def _all_any(fn):
    def rule(b, args, t):
        (x,) = args
        cond = x if _kind(x) is ScalarKind.BOOL else b.bin("!=", x, b.lit(x, 0))
        if isinstance(cond.type, Vector) and cond.type.size > 1:
            return b.call(fn, cond, type=t)
        if isinstance(cond.type, Matrix):
            rows = [b.call(fn, b.row(cond, r), type=t) for r in range(cond.type.rows)]
            out = rows[0]
            for r in rows[1:]:
                out = b.bin("&&" if fn == "all" else "||", out, r)
            return out
        return b.comp(cond, 0)
    return rule


def _pow(b, args, t):
    # D3D compilers emit exp2(y * log2(x)); its value by cases, so that a driver that fuses
    # the expression back into its own pow (Mesa does) cannot change it: x > 0 as computed;
    # x = 0: 0 for y > 0, inf for y < 0, NaN for y = 0; x < 0 or NaN: NaN.
    x, y = b.let(args[0], "x"), b.let(args[1], "y")
    zero = b.lit(x, 0)
    at_zero = b.sel(b.bin(">", y, zero), zero,
                    b.sel(b.bin("<", y, zero), b.lit(x, math.inf), b.lit(x, math.nan)))
    general = b.sel(b.bin("==", x, zero), at_zero, b.lit(x, math.nan))
    return b.sel(b.bin(">", x, zero), b.call("exp2", b.bin("*", y, b.call("log2", x))), general)


def _atan(b, args, t):  # NaN in, NaN out (D3D propagates NaN; llvmpipe's atan(NaN) is 0)
    x = b.let(args[0], "x")
    return b.sel(b.call("isnan", x), x, b.call("raw_atan", x))


def _atan2(b, args, t):  # C99 atan2, except atan2(+-0, +-0) = y (C gives +-pi for x = -0)
    y, x = args
    y, x = b.let(y, "y"), b.let(x, "x")
    zero = b.lit(x, 0)
    both = b.bin("&&", b.bin("==", x, zero), b.bin("==", y, zero))
    nan = b.bin("||", b.call("isnan", y), b.call("isnan", x))
    return b.sel(nan, b.bin("+", y, x), b.sel(both, y, b.call("raw_atan2", y, x)))


def _unit(fn):
    return lambda b, args, t: fn(b, *args)


def _bound(fn):
    """A rule over one argument that reads it more than once: bound to a temporary first."""
    return lambda b, args, t: fn(b, b.let(args[0], "x"))


def _mul(b, args, t):
    """Row by column, each component a sum in k order; a vector is a row on the left, a
    column on the right (intrinsic_resolve leaves only v*M, M*v and M*M as mul)."""
    x, y = b.let(args[0], "a"), b.let(args[1], "b")

    def elem(v, r, c, left):
        if isinstance(v.type, Matrix):
            return b.comp(b.row(v, r), c)
        return b.comp(v, c if left else r)
    rows = x.type.rows if isinstance(x.type, Matrix) else 1
    inner = x.type.cols if isinstance(x.type, Matrix) else x.type.size
    cols = y.type.cols if isinstance(y.type, Matrix) else 1
    comps = []
    for r in range(rows):
        for c in range(cols):
            total = b.bin("*", elem(x, r, 0, True), elem(y, 0, c, False))
            for k in range(1, inner):
                total = b.bin("+", total, b.bin("*", elem(x, r, k, True), elem(y, k, c, False)))
            comps.append(total)
    return b.build(t, *comps)


def _cross(b, x, y):
    x, y = b.let(x, "a"), b.let(y, "b")

    def term(i, j):
        return b.bin("-", b.bin("*", b.comp(x, i), b.comp(y, j)),
                     b.bin("*", b.comp(x, j), b.comp(y, i)))
    return b.build(x.type, term(1, 2), term(2, 0), term(0, 1))


def _reflect(b, i, n):
    d = b.call("dot", n, i)
    return b.bin("-", i, b.bin("*", b.splat(b.bin("*", b.lit(d, 2), d), n.type), n))


def _refract(b, i, n, eta):
    i, n, eta = b.let(i, "i"), b.let(n, "n"), b.let(eta, "eta")
    d = b.let(b.call("dot", n, i), "d")
    one = b.lit(d, 1)
    k = b.let(b.bin("-", one, b.bin("*", b.bin("*", eta, eta),
                                    b.bin("-", one, b.bin("*", d, d)))), "k")
    r = b.bin("-", b.bin("*", b.splat(eta, i.type), i),
              b.bin("*", b.splat(b.bin("+", b.bin("*", eta, d), b.call("sqrt", k)), n.type), n))
    return b.sel(b.bin("<", k, b.lit(k, 0)), b.lit(i, 0), r)


def _lit(b, nl, nh, m):
    nl, nh = b.let(nl, "nl"), b.let(nh, "nh")
    zero = b.lit(nl, 0)
    diffuse = b.sel(b.bin("<", nl, zero), zero, nl)
    spec = b.sel(b.bin("||", b.bin("<", nl, zero), b.bin("<", nh, zero)), zero,
                 b.call("pow", nh, m))
    one = b.lit(nl, 1)
    return b.build(b.vec_type(nl, 4), one, diffuse, spec, one)


_ROWS = [
    _row("abs", "T", "T", "absolute value, component-wise (ints too; identity on uint)",
         lambda b, a, t: a[0] if _kind(a[0]) is ScalarKind.UINT else None),
    _row("acos", "Tf", "T", "arc cosine; NaN outside [-1, 1]"),
    _row("all", "A", "bool", "true when every component is non-zero", _all_any("all")),
    _row("any", "A", "bool", "true when some component is non-zero", _all_any("any")),
    _row("asin", "Tf", "T", "arc sine; NaN outside [-1, 1]"),
    _row("atan", "Tf", "T", "arc tangent, in [-pi/2, pi/2]; NaN for NaN", _atan),
    _row("atan2", "Tf Tf", "T", "atan2(y, x): angle of (x, y), in [-pi, pi]; y at (0, 0); "
         "NaN if either is NaN",
         _atan2),
    _row("ceil", "Tf", "T", "round toward +inf"),
    _row("clamp", "T T T", "T", "min(max(x, lo), hi) with D3D min/max NaN rules", _clamp),
    _row("cos", "Tf", "T", "cosine (radians)"),
    _row("cross", "f3 f3", "f3", "cross product of 3-vectors", _unit(_cross)),
    _row("degrees", "Tf", "T", "radians to degrees: x * 180/pi",
         _unit(lambda b, x: b.bin("*", x, b.lit(x, 180.0 / math.pi)))),
    _row("determinant", "Mf", "S", "determinant of a square matrix"),
    _row("distance", "Vf Vf", "S", "length(a - b)",
         _unit(lambda b, x, y: b.call("length", b.bin("-", x, y)))),
    _row("dot", "V V", "S", "sum of component products in order (int vectors too)", _dot),
    _row("dst", "f4 f4", "f4", "distance vector: (1, a.y * b.y, a.z, b.w)", _unit(
        lambda b, x, y: b.build(y.type, b.lit(b.comp(x, 0), 1),
                                b.bin("*", b.comp(x, 1), b.comp(y, 1)), b.comp(x, 2),
                                b.comp(y, 3)))),
    _row("exp", "Tf", "T", "e to the x"),
    _row("exp2", "Tf", "T", "2 to the x"),
    _row("floor", "Tf", "T", "round toward -inf"),
    _row("fmod", "Tf Tf", "T", "DXC: d = x/y; (d >= -d ? frac(|d|) : -frac(|d|)) * y", _fmod),
    _row("frac", "Tf", "T", "x - floor(x), in [0, 1)",
         _bound(lambda b, x: b.bin("-", x, b.call("floor", x)))),
    _row("isfinite", "Tf", "B", "component is neither +-inf nor NaN",
         _bound(lambda b, x: b.un("!", b.bin("||", b.call("isinf", x), b.call("isnan", x))))),
    _row("isinf", "Tf", "B", "component is +-inf"),
    _row("isnan", "Tf", "B", "component is NaN"),
    _row("length", "Vf", "S", "sqrt(dot(v, v))",
         _bound(lambda b, v: b.call("sqrt", b.call("dot", v, v)))),
    _row("lerp", "Tf Tf Tf", "T", "x + s * (y - x)", _lerp),
    _row("lit", "f f f", "f4", "(1, n.l < 0 ? 0 : n.l, n.l < 0 || n.h < 0 ? 0 : pow(n.h, m), 1)",
         _unit(_lit)),
    _row("log", "Tf", "T", "natural logarithm; -inf at 0, NaN below"),
    _row("log10", "Tf", "T", "log2(x) * log10(2), as DXC's TranslateLog10",
         _unit(lambda b, x: b.bin("*", b.call("log2", x), b.lit(x, math.log10(2.0))))),
    _row("log2", "Tf", "T", "base-2 logarithm"),
    _row("mad", "T T T", "T", "a * b + c (not fused)",
         _unit(lambda b, x, y, z: b.bin("+", b.bin("*", x, y), z))),
    _row("max", "T T", "T", "larger operand; D3D: the non-NaN operand if one is NaN",
         _min_max(">")),
    _row("min", "T T", "T", "smaller operand; D3D: the non-NaN operand if one is NaN",
         _min_max("<")),
    _row("mul", "* *", "*", "matrix product; mul(v, M) treats v as a row vector", _mul),
    _row("normalize", "Vf", "V", "v * rsqrt(dot(v, v)) as DXC; NaN for a zero vector",
         _bound(lambda b, v: b.bin("*", v, b.splat(b.call("rsqrt", b.call("dot", v, v)),
                                                   v.type)))),
    _row("pow", "Tf Tf", "T", "exp2(y * log2(x)): NaN for x < 0 and for pow(0, 0)", _pow),
    _row("radians", "Tf", "T", "degrees to radians: x * pi/180",
         _unit(lambda b, x: b.bin("*", x, b.lit(x, math.pi / 180.0)))),
    _row("rcp", "Tf", "T", "1 / x", _unit(lambda b, x: b.bin("/", b.lit(x, 1), x))),
    _row("reflect", "Vf Vf", "V", "i - 2 * dot(n, i) * n", _unit(lambda b, i, n: _reflect(
        b, b.let(i, "i"), b.let(n, "n")))),
    _row("refract", "Vf Vf S", "V", "refraction of i through n with ratio eta; 0 on total "
         "internal reflection", _unit(_refract)),
    _row("round", "Tf", "T", "round to nearest, ties to even"),
    _row("rsqrt", "Tf", "T", "1 / sqrt(x)",
         _unit(lambda b, x: b.bin("/", b.lit(x, 1), b.call("sqrt", x)))),
    _row("saturate", "Tf", "T", "clamp to [0, 1]; saturate(NaN) = 0", _saturate),
    _row("sign", "T", "I", "-1, 0 or 1 as int, component-wise; 0 for NaN", _sign),
    _row("sin", "Tf", "T", "sine (radians)"),
    _row("smoothstep", "Tf Tf Tf", "T", "t = saturate((x - a) / (b - a)); t * t * (3 - 2t)",
         _smoothstep),
    _row("sqrt", "Tf", "T", "square root; NaN below 0"),
    _row("step", "Tf Tf", "T", "step(y, x) = x >= y ? 1 : 0 (0 for a NaN)", _unit(
        lambda b, y, x: b.conv(b.bin(">=", x, y), _kind(x)))),
    _row("tan", "Tf", "T", "tangent (radians)"),
    _row("transpose", "M", "MT", "rows become columns"),
    _row("trunc", "Tf", "T", "round toward zero"),
]


INTRINSICS: dict[str, IntrinsicDef] = {row.name: row for row in _ROWS}


def lookup(name: str) -> IntrinsicDef | None:
    return INTRINSICS.get(name)


# --- D3D operator rules ----------------------------------------------------------------------

def _udiv(b, args, t):  # D3D udiv: x / 0 and x % 0 are 0xFFFFFFFF
    x, y = args
    y = b.let(y, "d")
    return b.sel(b.bin("==", y, b.lit(y, 0)), b.lit(y, UINT_MAX), b.call("raw_udiv", x, y))


def _umod(b, args, t):
    x, y = args
    y = b.let(y, "d")
    return b.sel(b.bin("==", y, b.lit(y, 0)), b.lit(y, UINT_MAX), b.call("raw_umod", x, y))


def _magnitudes(b, x, y):
    """|x| and |y| as uint (|INT_MIN| wraps to INT_MIN, whose uint is 2^31: still right)."""
    return (b.conv(b.call("abs", x), ScalarKind.UINT), b.conv(b.call("abs", y), ScalarKind.UINT))


def _idiv(b, args, t):  # truncating; x / 0 is -1 (all bits set, as udiv); INT_MIN / -1 wraps
    x, y = b.let(args[0], "n"), b.let(args[1], "d")
    ux, uy = _magnitudes(b, x, y)
    q = b.let(b.conv(b.call("raw_udiv", ux, uy), ScalarKind.INT), "q")
    signed = b.sel(b.bin("<", b.bin("^", x, y), b.lit(x, 0)), b.un("-", q), q)
    return b.sel(b.bin("==", y, b.lit(y, 0)), b.lit(x, -1), signed)


def _imod(b, args, t):  # the sign of the dividend (C); x % 0 is -1 (all bits set)
    x, y = b.let(args[0], "n"), b.let(args[1], "d")
    ux, uy = _magnitudes(b, x, y)
    r = b.let(b.conv(b.call("raw_umod", ux, uy), ScalarKind.INT), "r")
    signed = b.sel(b.bin("<", x, b.lit(x, 0)), b.un("-", r), r)
    return b.sel(b.bin("==", y, b.lit(y, 0)), b.lit(x, -1), signed)


def _shift(raw):
    def rule(b, args, t):  # D3D uses the low five bits of the count
        x, n = args
        return b.call(raw, x, b.bin("&", n, b.lit(n, 31)), type=t)
    return rule


def _ftoi(b, args, t):  # D3D ftoi: truncate; NaN -> 0; saturate to [INT_MIN, INT_MAX]
    (x,) = args
    x = b.let(x, "f")
    raw = b.call("raw_ftoi", x, type=t)
    low = b.sel(b.bin(">", x, b.lit(x, float(INT_MIN))), raw,
                b.sel(b.call("isnan", x), b.lit(raw, 0), b.lit(raw, INT_MIN)))
    return b.sel(b.bin(">=", x, b.lit(x, 2.0 ** 31)), b.lit(raw, INT_MAX), low)


def _ftou(b, args, t):  # D3D ftou: truncate; NaN and negatives -> 0; saturate at UINT_MAX
    (x,) = args
    x = b.let(x, "f")
    raw = b.call("raw_ftou", x, type=t)
    low = b.sel(b.bin(">", x, b.lit(x, 0)), raw, b.lit(raw, 0))
    return b.sel(b.bin(">=", x, b.lit(x, 2.0 ** 32)), b.lit(raw, UINT_MAX), low)


OPS: dict[str, IntrinsicDef] = {d.name: d for d in [
    _row("idiv", "T T", "T", "int /: truncates toward zero; x / 0 = -1", _idiv),
    _row("imod", "T T", "T", "int %: sign of the dividend; x % 0 = -1", _imod),
    _row("udiv", "T T", "T", "uint /: x / 0 = 0xFFFFFFFF (D3D udiv)", _udiv),
    _row("umod", "T T", "T", "uint %: x % 0 = 0xFFFFFFFF (D3D udiv)", _umod),
    _row("frem", "T T", "T", "float %: as fmod (DXC's lowering)", _fmod),
    _row("shl", "T T", "T", "x << (n & 31)", _shift("raw_shl")),
    _row("shr", "T T", "T", "x >> (n & 31); arithmetic for int", _shift("raw_shr")),
    _row("ftoi", "T", "I", "float -> int: truncate, NaN -> 0, saturate", _ftoi),
    _row("ftou", "T", "I", "float -> uint: truncate, NaN and negatives -> 0, saturate", _ftou),
]}

PRIMITIVES: dict[str, IntrinsicDef] = {d.name: d for d in [
    _row("raw_udiv", "T T", "T", "uint quotient; any value when the divisor is 0"),
    _row("raw_umod", "T T", "T", "uint remainder; any value when the divisor is 0"),
    _row("raw_shl", "T T", "T", "x << n for 0 <= n < 32; the result has x's type"),
    _row("raw_shr", "T T", "T", "x >> n for 0 <= n < 32 (arithmetic for int)"),
    _row("raw_ftoi", "T", "I", "truncation to int for values in range, else any value"),
    _row("raw_ftou", "T", "I", "truncation to uint for values in range, else any value"),
    _row("raw_atan", "T", "T", "arc tangent of a non-NaN value"),
    _row("raw_atan2", "T T", "T", "C99 atan2 of non-NaN values, except any value at (+-0, +-0)"),
]}


def definition(name: str) -> IntrinsicDef | None:
    """The row of an intrinsic, D3D op or primitive, by name."""
    return INTRINSICS.get(name) or OPS.get(name) or PRIMITIVES.get(name)
