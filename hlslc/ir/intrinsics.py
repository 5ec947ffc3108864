"""The intrinsic table: one row per HLSL intrinsic, the one place that defines it.

Each row gives the signature (as type patterns the lowerer resolves), a one-line semantics
note, the GLSL spelling (a template the GLSL writer formats) and the NumPy implementation (the
name of a function in the NumPy runtime, `hlslc.run.np_rt`, called as `rt.<name>(args...)`).
Adding an intrinsic means adding a row here, plus its runtime function when it needs one.

Type patterns (parameters):
  T    numeric scalar/vector/matrix; all T parameters of a call unify to one shape and kind
       (a scalar argument splats to the common shape; unequal vectors truncate, with a warning)
  Tf   as T, but the unified component kind is float-like: bool/int/uint become float
  V    vector (a scalar counts as a 1-vector); all V parameters unify; Vf float-like
  M    matrix; Mf float-like
  S    a scalar of the unified component kind (refract's eta, lerp never needs it)
  f3   exactly float3 (other kinds convert)
  A    any numeric value including bool (all, any); not unified with others
  *    resolved by hand in the lowerer (mul)
Result patterns: T (the unified type), B (bool of T's shape), I (int of T's shape), S (scalar of
the unified kind), V (the unified vector), bool, f3, MT (the transposed matrix), * (by hand).

GLSL templates use {0}, {1}, ... for the already-converted arguments; names starting with
`hlsl_` are helper functions the GLSL writer emits (once per argument type) when used, because
the GLSL built-in differs from HLSL (NaN rules, argument order, rounding, truncation).
"""

from __future__ import annotations

from hlslc.record import Record


class IntrinsicDef(Record):
    name: str
    params: tuple[str, ...]  # type patterns, see the module docstring
    result: str  # result pattern
    note: str  # the semantics that matter, in one line
    glsl: str  # GLSL template
    numpy: str  # function name in hlslc.run.np_rt


def _row(name, params, result, note, glsl, numpy=None) -> IntrinsicDef:
    return IntrinsicDef(name, tuple(params.split()), result, note, glsl, numpy or name)


_ROWS = [
    _row("abs", "T", "T", "absolute value, component-wise (ints too)", "abs({0})"),
    _row("acos", "Tf", "T", "arc cosine; NaN outside [-1, 1]", "acos({0})"),
    _row("all", "A", "bool", "true when every component is non-zero", "hlsl_all({0})"),
    _row("any", "A", "bool", "true when some component is non-zero", "hlsl_any({0})"),
    _row("asin", "Tf", "T", "arc sine; NaN outside [-1, 1]", "asin({0})"),
    _row("atan", "Tf", "T", "arc tangent, in [-pi/2, pi/2]", "atan({0})"),
    _row("atan2", "Tf Tf", "T", "atan2(y, x): angle of (x, y), in [-pi, pi]",
         "atan({0}, {1})"),
    _row("ceil", "Tf", "T", "round toward +inf", "ceil({0})"),
    _row("clamp", "T T T", "T", "min(max(x, lo), hi) with D3D min/max NaN rules",
         "hlsl_clamp({0}, {1}, {2})"),
    _row("cos", "Tf", "T", "cosine (radians)", "cos({0})"),
    _row("cross", "f3 f3", "f3", "cross product of 3-vectors", "cross({0}, {1})"),
    _row("degrees", "Tf", "T", "radians to degrees: x * 180/pi", "degrees({0})"),
    _row("determinant", "Mf", "S", "determinant of a square matrix", "determinant({0})"),
    _row("distance", "Vf Vf", "S", "length(a - b)", "distance({0}, {1})"),
    _row("dot", "V V", "S", "sum of component products (int vectors too)", "hlsl_dot({0}, {1})"),
    _row("exp", "Tf", "T", "e to the x", "exp({0})"),
    _row("exp2", "Tf", "T", "2 to the x", "exp2({0})"),
    _row("floor", "Tf", "T", "round toward -inf", "floor({0})"),
    _row("fmod", "Tf Tf", "T", "x - y * trunc(x / y): result has the sign of x (C fmod)",
         "hlsl_fmod({0}, {1})"),
    _row("frac", "Tf", "T", "x - floor(x), in [0, 1)", "fract({0})"),
    _row("isinf", "Tf", "B", "component is +-inf", "isinf({0})"),
    _row("isnan", "Tf", "B", "component is NaN", "isnan({0})"),
    _row("length", "Vf", "S", "Euclidean length", "length({0})"),
    _row("lerp", "Tf Tf Tf", "T", "x + s * (y - x)", "mix({0}, {1}, {2})"),
    _row("log", "Tf", "T", "natural logarithm; -inf at 0, NaN below", "log({0})"),
    _row("log10", "Tf", "T", "base-10 logarithm", "hlsl_log10({0})"),
    _row("log2", "Tf", "T", "base-2 logarithm", "log2({0})"),
    _row("mad", "T T T", "T", "a * b + c", "hlsl_mad({0}, {1}, {2})"),
    _row("max", "T T", "T", "larger operand; D3D: the non-NaN operand if one is NaN",
         "hlsl_max({0}, {1})"),
    _row("min", "T T", "T", "smaller operand; D3D: the non-NaN operand if one is NaN",
         "hlsl_min({0}, {1})"),
    _row("mul", "* *", "*", "matrix/vector product; mul(v, M) treats v as a row vector",
         "hlsl_mul({0}, {1})"),
    _row("normalize", "Vf", "V", "v / length(v); NaN for a zero vector", "normalize({0})"),
    _row("pow", "Tf Tf", "T", "x to the y; undefined on GPUs for x < 0 or x = 0, y <= 0",
         "pow({0}, {1})"),
    _row("radians", "Tf", "T", "degrees to radians: x * pi/180", "radians({0})"),
    _row("rcp", "Tf", "T", "1 / x", "hlsl_rcp({0})"),
    _row("reflect", "Vf Vf", "V", "i - 2 * dot(n, i) * n", "reflect({0}, {1})"),
    _row("refract", "Vf Vf S", "V", "refraction of i through n with ratio eta; 0 on total "
         "internal reflection", "refract({0}, {1}, {2})"),
    _row("round", "Tf", "T", "round to nearest, ties to even", "roundEven({0})"),
    _row("rsqrt", "Tf", "T", "1 / sqrt(x)", "inversesqrt({0})"),
    _row("saturate", "Tf", "T", "clamp to [0, 1]; saturate(NaN) = 0", "hlsl_saturate({0})"),
    _row("sign", "T", "I", "-1, 0 or 1 as int, component-wise", "hlsl_sign({0})"),
    _row("sin", "Tf", "T", "sine (radians)", "sin({0})"),
    _row("smoothstep", "Tf Tf Tf", "T", "Hermite 0..1 between edges a and b",
         "smoothstep({0}, {1}, {2})"),
    _row("sqrt", "Tf", "T", "square root; NaN below 0", "sqrt({0})"),
    _row("step", "Tf Tf", "T", "step(y, x) = x >= y ? 1 : 0", "step({0}, {1})"),
    _row("tan", "Tf", "T", "tangent (radians)", "tan({0})"),
    _row("transpose", "M", "MT", "rows become columns", "transpose({0})"),
    _row("trunc", "Tf", "T", "round toward zero", "trunc({0})"),
]

INTRINSICS: dict[str, IntrinsicDef] = {row.name: row for row in _ROWS}


def lookup(name: str) -> IntrinsicDef | None:
    return INTRINSICS.get(name)
