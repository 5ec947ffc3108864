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

from hlslc.ir import nodes as ir
from hlslc.ir.types import Matrix, ScalarKind, Vector, scalar_of, with_scalar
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
    return INTRINSICS.get(name) or QUAD_INTRINSICS.get(name)  # (defined further down)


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


# --- resource methods and pixel-quad intrinsics (R1: textures, samplers, buffers) -----------
# Screen-space derivatives are intrinsics HLSL calls by name (`lookup` finds them), but not
# per-lane functions: their value needs the other lanes of a 2x2 pixel quad, so they are kept
# out of INTRINSICS, whose rows the per-lane tests (test_legalize, the conformance suite's
# intrinsic cases) run one lane at a time; tests/test_resources_glsl.py renders them instead.
# Pixel shaders only (the front end checks the stage of the entry that reaches them).
# `clip(x)` is no row: the front end lowers it to `if (any(x < 0)) discard;`.
QUAD_INTRINSICS: dict[str, IntrinsicDef] = {d.name: d for d in [
    _row("ddx", "Tf", "T", "d/dx of the value across the 2x2 pixel quad (coarse or fine)"),
    _row("ddy", "Tf", "T", "d/dy (along SV_Position.y) across the 2x2 pixel quad"),
    _row("ddx_coarse", "Tf", "T", "d/dx, one value per 2x2 quad"),
    _row("ddy_coarse", "Tf", "T", "d/dy, one value per 2x2 quad"),
    _row("ddx_fine", "Tf", "T", "d/dx within the pixel's row of the quad"),
    _row("ddy_fine", "Tf", "T", "d/dy within the pixel's column of the quad"),
    _row("fwidth", "Tf", "T", "abs(ddx(x)) + abs(ddy(x))", _bound(
        lambda b, x: b.bin("+", b.call("abs", b.call("ddx", x)),
                           b.call("abs", b.call("ddy", x))))),
]}

# Methods of texture, sampler and buffer objects (`t.Sample(s, uv)`): not callable by name
# from HLSL (`lookup` does not find them), resolved by `front.resources`, and primitive for
# every backend (each declares them all).  The first operand is the resource (Load of a
# RESOURCE var, or an Index of an array of them); `[offset]` is an optional trailing constant
# int texel offset.  The operand order, types and results are the contract on the board and in
# docs/glsl.md ("Textures"): `R` resource, `S` sampler, `C` float coordinate, `I` int vector.
RESOURCE_METHODS: dict[str, IntrinsicDef] = {d.name: d for d in [
    _row("Sample", "R S C [O]", "*", "filtered sample, LOD from derivatives (PS only)"),
    _row("SampleBias", "R S C f [O]", "*", "as Sample with the LOD biased (PS only)"),
    _row("SampleLevel", "R S C f [O]", "*", "filtered sample at an explicit LOD"),
    _row("SampleGrad", "R S C G G [O]", "*", "filtered sample, LOD from the given gradients"),
    _row("SampleCmp", "R S C f [O]", "f", "comparison-filtered sample (PS only)"),
    _row("SampleCmpLevelZero", "R S C f [O]", "f", "comparison-filtered sample at LOD 0"),
    _row("Gather", "R S C [O]", "*", "the red channel of the 4 texels bilinear filtering reads"),
    _row("GatherGreen", "R S C [O]", "*", "as Gather, the green channel"),
    _row("GatherBlue", "R S C [O]", "*", "as Gather, the blue channel"),
    _row("GatherAlpha", "R S C [O]", "*", "as Gather, the alpha channel"),
    _row("GatherCmp", "R S C f [O]", "f4", "the 4 comparison results (0 or 1) of those texels"),
    _row("CalculateLevelOfDetail", "R S C", "f", "the LOD Sample would use, clamped (PS only)"),
    _row("CalculateLevelOfDetailUnclamped", "R S C", "f", "that LOD before clamping (PS only)"),
    _row("Load", "R I [O]", "*", "one texel: coord = texel, array layer, then mip (not RW)"),
    _row("LoadMS", "R I i [O]", "*", "one sample of a multisample texel"),
    _row("LoadBytes", "R u", "*", "1-4 uint words of a ByteAddressBuffer at a byte address"),
    _row("TextureSize", "R [u]", "*", "width[, height][, depth | elements] at a mip (uint)"),
    _row("TextureLevels", "R", "u", "number of mip levels (uint)"),
    _row("TextureSamples", "R", "u", "samples per texel of a multisample texture (uint)"),
    _row("BufferLength", "R", "u", "elements of a buffer; bytes of a ByteAddressBuffer"),
]}


# --- bits, half floats, frexp/modf, select and colours (R3: the HLSL real code uses) ---------
# All but two are expansions over integer IR, so NumPy and GLSL share the formulas (and are
# bit-exact against each other); the two primitives are the bit casts float <-> uint.
# `frexp`/`modf` have an `out` operand: the front end (`front.language`) lowers each call to
# two pure intrinsics here, `frexp_exp`/`frexp_mant` and `modf_int`/`modf_frac`.

def _u(b, x, value):
    return b.lit(b.conv(x, ScalarKind.UINT) if _kind(x) is not ScalarKind.UINT else x, value)


def _asuint(b, args, t):
    (x,) = args
    k = _kind(x)
    if k is ScalarKind.UINT:
        return x
    if k is ScalarKind.FLOAT:
        return b.call("raw_asuint", x, type=t)
    return b.conv(x, ScalarKind.UINT)  # int and bool: the same bits (two's complement)


def _asint(b, args, t):
    (x,) = args
    return b.conv(_asuint(b, args, with_scalar(x.type, ScalarKind.UINT)), ScalarKind.INT)


def _asfloat(b, args, t):
    (x,) = args
    if _kind(x) is ScalarKind.FLOAT:
        return x
    u = x if _kind(x) is ScalarKind.UINT else b.conv(x, ScalarKind.UINT)
    return b.call("raw_asfloat", u, type=t)


def _popcount(b, v):
    """Set bits of a uint value (SWAR: pairs, nibbles, bytes, then a multiply sums bytes)."""
    v = b.let(v, "v")
    v = b.let(b.bin("-", v, b.bin("&", b.bin(">>", v, _u(b, v, 1)), _u(b, v, 0x55555555))), "p")
    m3 = _u(b, v, 0x33333333)
    v = b.let(b.bin("+", b.bin("&", v, m3), b.bin("&", b.bin(">>", v, _u(b, v, 2)), m3)), "q")
    v = b.bin("&", b.bin("+", v, b.bin(">>", v, _u(b, v, 4))), _u(b, v, 0x0F0F0F0F))
    return b.bin(">>", b.bin("*", v, _u(b, v, 0x01010101)), _u(b, v, 24))


def _countbits(b, args, t):
    (x,) = args
    return _popcount(b, x if _kind(x) is ScalarKind.UINT else b.conv(x, ScalarKind.UINT))


def _reversebits(b, args, t):
    (x,) = args
    k = _kind(x)
    v = x if k is ScalarKind.UINT else b.conv(x, ScalarKind.UINT)
    for shift, mask in ((1, 0x55555555), (2, 0x33333333), (4, 0x0F0F0F0F), (8, 0x00FF00FF)):
        v = b.let(v, "v")
        m = _u(b, v, mask)
        s = _u(b, v, shift)
        v = b.bin("|", b.bin("&", b.bin(">>", v, s), m), b.bin("<<", b.bin("&", v, m), s))
    v = b.let(v, "v")
    v = b.bin("|", b.bin(">>", v, _u(b, v, 16)), b.bin("<<", v, _u(b, v, 16)))
    return v if k is ScalarKind.UINT else b.conv(v, k)


def _firstbithigh(b, args, t):
    # The index (from bit 0) of the highest set bit; for int, of the highest bit that differs
    # from the sign bit (so -1 and 0 both have none); none: 0xFFFFFFFF (-1 for int).  Smear
    # the top bit down, count: countbits(smear) - 1, which is 0xFFFFFFFF for 0.
    (x,) = args
    k = _kind(x)
    if k is ScalarKind.INT:
        x = b.let(x, "x")
        x = b.sel(b.bin("<", x, b.lit(x, 0)), b.un("~", x), x)
    v = x if k is ScalarKind.UINT else b.conv(x, ScalarKind.UINT)
    for s in (1, 2, 4, 8, 16):
        v = b.let(v, "s")
        v = b.bin("|", v, b.bin(">>", v, _u(b, v, s)))
    r = b.bin("-", _popcount(b, v), _u(b, v, 1))
    return r if k is ScalarKind.UINT else b.conv(r, k)


def _firstbitlow(b, args, t):
    # The index of the lowest set bit: countbits((v & -v) - 1); 0xFFFFFFFF (-1) for 0.
    (x,) = args
    k = _kind(x)
    v = b.let(x if k is ScalarKind.UINT else b.conv(x, ScalarKind.UINT), "v")
    low = b.bin("&", v, b.bin("-", _u(b, v, 0), v))
    r = b.sel(b.bin("==", v, _u(b, v, 0)), _u(b, v, UINT_MAX),
              _popcount(b, b.bin("-", low, _u(b, v, 1))))
    return r if k is ScalarKind.UINT else b.conv(r, k)


def _f32tof16(b, args, t):
    # IEEE binary16 of a float, round to nearest even, in the low 16 bits: overflow (from
    # 65520 up) gives inf, NaN the quiet NaN 0x7E00 (the sign kept), below 2^-14 half
    # denormals (2^-25 and below round to 0).
    (x,) = args
    u = b.let(b.call("raw_asuint", x, type=t), "u")
    sign = b.let(b.bin("&", b.bin(">>", u, _u(b, u, 16)), _u(b, u, 0x8000)), "sign")
    a = b.let(b.bin("&", u, _u(b, u, 0x7FFFFFFF)), "a")
    n = b.let(b.bin("-", a, _u(b, a, 0x38000000)), "n")  # rebias 127 -> 15
    normal = b.bin(">>", b.bin("+", b.bin("+", n, _u(b, n, 0xFFF)),
                               b.bin("&", b.bin(">>", n, _u(b, n, 13)), _u(b, n, 1))),
                   _u(b, n, 13))
    m = b.let(b.bin("|", b.bin("&", a, _u(b, a, 0x7FFFFF)), _u(b, a, 0x800000)), "m")
    # shift = 126 - exponent, 14 ..; clamped to 31 (a tiny value shifts everything out)
    e = b.bin(">>", a, _u(b, a, 23))
    s = b.let(b.call("min", b.bin("-", _u(b, a, 126), b.call("min", e, _u(b, a, 126))),
                     _u(b, a, 31)), "shift")
    half_ulp = b.bin("-", b.bin("<<", _u(b, s, 1), b.bin("-", s, _u(b, s, 1))), _u(b, s, 1))
    denormal = b.bin(">>", b.bin("+", b.bin("+", m, half_ulp),
                                 b.bin("&", b.bin(">>", m, s), _u(b, m, 1))), s)
    inf = _u(b, a, 0x7C00)
    h = b.sel(b.bin(">", a, _u(b, a, 0x7F800000)), _u(b, a, 0x7E00),
              b.sel(b.bin(">=", a, _u(b, a, 0x477FF000)), inf,
                    b.sel(b.bin(">=", a, _u(b, a, 0x38800000)), normal,
                          b.sel(b.bin("<", a, _u(b, a, 0x33000001)), _u(b, a, 0), denormal))))
    return b.bin("|", sign, h)


def _f16tof32(b, args, t):
    # The float of the binary16 in the low 16 bits (exact: every half is a float).
    (x,) = args
    h = b.let(b.bin("&", x, _u(b, x, 0xFFFF)), "h")
    sign = b.let(b.bin("<<", b.bin("&", h, _u(b, h, 0x8000)), _u(b, h, 16)), "sign")
    e = b.let(b.bin("&", b.bin(">>", h, _u(b, h, 10)), _u(b, h, 0x1F)), "e")
    m = b.let(b.bin("&", h, _u(b, h, 0x3FF)), "m")
    special = b.bin("|", b.bin("|", sign, _u(b, h, 0x7F800000)), b.bin("<<", m, _u(b, m, 13)))
    normal = b.bin("|", b.bin("|", sign, b.bin("<<", b.bin("+", e, _u(b, e, 112)),
                                               _u(b, e, 23))), b.bin("<<", m, _u(b, m, 13)))
    bits = b.call("raw_asfloat", b.sel(b.bin("==", e, _u(b, e, 31)), special, normal), type=t)
    tiny = b.let(b.bin("*", b.conv(m, ScalarKind.FLOAT), b.lit(t, 2.0 ** -24)), "tiny")
    tiny = b.sel(b.bin("==", sign, _u(b, sign, 0)), tiny, b.un("-", tiny))
    return b.sel(b.bin("==", e, _u(b, e, 0)), tiny, bits)


def _frexp_exp(b, args, t):  # DXC: exponent field - 126 (as float); 0 for 0
    (x,) = args
    x = b.let(x, "x")
    e = b.bin("&", b.bin(">>", b.call("raw_asuint", x, type=with_scalar(x.type, ScalarKind.UINT)),
                         _u(b, x, 23)), _u(b, x, 0xFF))
    v = b.conv(b.bin("-", b.conv(e, ScalarKind.INT), b.lit(with_scalar(x.type, ScalarKind.INT),
                                                           126)), _kind(x))
    return b.sel(b.bin("==", x, b.lit(x, 0)), b.lit(x, 0), v)


def _frexp_mant(b, args, t):  # DXC: the sign and fraction with exponent 2^-1; 0 for 0
    (x,) = args
    x = b.let(x, "x")
    ut = with_scalar(x.type, ScalarKind.UINT)
    u = b.call("raw_asuint", x, type=ut)
    bits = b.bin("|", b.bin("&", u, b.lit(ut, 0x807FFFFF)), b.lit(ut, 0x3F000000))
    return b.sel(b.bin("==", x, b.lit(x, 0)), b.lit(x, 0), b.call("raw_asfloat", bits, type=t))


def _asdouble(b, args, t):  # per component: the double whose low/high words are lo/hi
    lo, hi = args
    n = lo.type.size if isinstance(lo.type, Vector) else 1
    lo, hi = b.let(lo, "lo"), b.let(hi, "hi")
    u2 = b.vec_type(lo, 2)
    d = scalar_of(t)
    parts = [b.call("raw_asdouble", b.build(u2, b.comp(lo, i), b.comp(hi, i)), type=d)
             for i in range(n)]
    return parts[0] if n == 1 else b.build(t, *parts)


def _d3dcolor(b, args, t):  # DXC: int4(x.zyxw * 255.001953), D3D ftoi rules
    (x,) = args
    zyxw = ir.Swizzle(x, (2, 1, 0, 3), x.type, x.span)
    return b.conv(b.bin("*", zyxw, b.lit(x, 255.001953)), ScalarKind.INT)


INTRINSICS.update({d.name: d for d in [
    _row("asuint", "Tb", "U", "the bits of a float/int as uint (a bit cast; no conversion)",
         _asuint),
    _row("asint", "Tb", "I", "the bits of a float/uint as int (a bit cast)", _asint),
    _row("asfloat", "Tb", "F", "the bits of an int/uint as float (a bit cast)", _asfloat),
    _row("countbits", "Ti", "U", "number of set bits, component-wise", _countbits),
    _row("reversebits", "Ti", "T", "bit order reversed (bit 0 <-> bit 31)", _reversebits),
    _row("firstbithigh", "Ti", "T", "index of the highest set bit (int: of the highest bit "
         "unlike the sign bit); 0xFFFFFFFF (-1) when none", _firstbithigh),
    _row("firstbitlow", "Ti", "T", "index of the lowest set bit; 0xFFFFFFFF (-1) for 0",
         _firstbitlow),
    _row("f32tof16", "Tf", "U", "binary16 bits of x (round to nearest even) in the low 16 bits",
         _f32tof16),
    _row("f16tof32", "Tu", "F", "the float of the binary16 in the low 16 bits (exact)",
         _f16tof32),
    _row("ldexp", "Tf Tf", "T", "x * exp2(e), as DXC", _unit(
        lambda b, x, e: b.bin("*", x, b.call("exp2", e)))),
    _row("fma", "Tf Tf Tf", "T", "a * b + c rounded once (double only in HLSL)", _unit(
        lambda b, x, y, z: b.bin("+", b.bin("*", x, y), z))),
    _row("asdouble", "Tu Tu", "D", "the double whose low and high 32 bits are lo and hi",
         _asdouble),
    _row("D3DCOLORtoUBYTE4", "f4", "i4", "int4(x.zyxw * 255.001953): BGRA float colour to "
         "bytes", _d3dcolor),
]})

# The two halves of frexp and modf (the front end lowers `frexp(x, out e)` to them); not
# callable by name from HLSL (`lookup` does not find them).
HELPERS: dict[str, IntrinsicDef] = {d.name: d for d in [
    _row("frexp_exp", "Tf", "T", "frexp's exponent (as float): x = m * 2^e, |m| in [0.5, 1); "
         "0 for 0", _frexp_exp),
    _row("frexp_mant", "Tf", "T", "frexp's mantissa m, sign of x, |m| in [0.5, 1); 0 for 0",
         _frexp_mant),
    _row("modf_int", "Tf", "T", "modf's integer part: trunc(x)", _unit(
        lambda b, x: b.call("trunc", x))),
    _row("modf_frac", "Tf", "T", "modf's fraction x - trunc(x), the sign of x (DXC)",
         _bound(lambda b, x: b.bin("-", x, b.call("trunc", x)))),
]}

PRIMITIVES.update({d.name: d for d in [
    _row("raw_asuint", "T", "U", "the 32 bits of a float as uint"),
    _row("raw_asfloat", "T", "F", "a uint's 32 bits as a float"),
    _row("raw_asdouble", "T", "D", "the double of a uint2 (low word, high word)"),
    _row("raw_double_bits", "T", "U", "a double scalar's bits as a uint2 (low word, high word)"),
]})


def definition(name: str) -> IntrinsicDef | None:
    """The row of an intrinsic, D3D op, primitive or resource method, by name."""
    return (INTRINSICS.get(name) or OPS.get(name) or PRIMITIVES.get(name)
            or RESOURCE_METHODS.get(name) or HELPERS.get(name) or QUAD_INTRINSICS.get(name))
