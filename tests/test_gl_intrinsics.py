"""Acceptance 4: every intrinsic on GL against a float64 oracle, with spec tolerances.

Each row below gives an intrinsic's inputs (a fixed-seed generator plus the special values
the HLSL semantics care about: NaN for min/max/saturate/clamp, ties for round, ...), its
float64 oracle, and its tolerance.  Tolerances come from the GLSL 4.30 precision table
(section 4.7.1), for single precision:

  exact ........ abs floor ceil trunc round(roundEven) sign min max clamp saturate step
                 isnan isinf all any (no arithmetic rounding involved)
  0.5 ULP ...... + - * and conversions (correctly rounded); frac = x - floor(x)
  2.5 ULP ...... a / b (rcp is 1.0 / x)
  2 ULP ........ inversesqrt (rsqrt)
  inherited .... sqrt = 1 / inversesqrt (2 + 2.5 ULP); log10 = log2(x) * log10(2);
                 pow = exp2(y * log2(x)) (the exponent's absolute error, times ln 2, plus
                 exp2's own bound); mix/mad/dot/length/distance/normalize/cross/reflect/
                 degrees/radians/fmod/smoothstep from the error of their defining
                 operations (each correctly rounded: eps * sum of magnitudes per step)
  (3 + 2|x|) ULP exp, exp2
  3 ULP / 2^-21  log, log2: 3 ULP outside [0.5, 2], absolute 2^-21 inside
  measured ..... sin cos tan asin acos atan atan2 determinant refract: the spec gives no
                 bound; we assert a measured bound with margin (docs/glsl.md lists it)

`python tests/test_gl_intrinsics.py` prints the table of worst errors for docs/glsl.md.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from test_glsl_kit import function, ld

from hlslc.ir import nodes as ir
from hlslc.ir.types import BOOL, FLOAT, INT, VOID, ScalarKind, Type, matrix, vector
from hlslc.run.gl import load_function

EPS = 2.0**-23  # one ULP at 1.0 for float32
LANES = 2048
F4, F3, I4 = vector(ScalarKind.FLOAT, 4), vector(ScalarKind.FLOAT, 3), vector(ScalarKind.INT, 4)
B4 = vector(ScalarKind.BOOL, 4)
NAN, INF = float("nan"), float("inf")


def ulp(w: np.ndarray) -> np.ndarray:
    """The float32 ULP at each float64 value (the spacing at |w|, normal range)."""
    a = np.abs(w).astype(np.float32)
    return np.spacing(np.maximum(a, np.float32(2.0**-126))).astype(np.float64)


def rng_for(name: str) -> np.random.Generator:
    return np.random.default_rng(sum(map(ord, name)) * 7919)


def uni(lo, hi, specials=()):
    def gen(rng, shape):
        x = rng.uniform(lo, hi, shape)
        flat = x.reshape(-1)
        for i, s in enumerate(specials):
            flat[i] = s
        return x.astype(np.float32)
    return gen


def logu(lo_exp, hi_exp, sign=False):
    def gen(rng, shape):
        x = 2.0 ** rng.uniform(lo_exp, hi_exp, shape)
        if sign:
            x *= rng.choice([-1.0, 1.0], shape)
        return x.astype(np.float32)
    return gen


class Row:
    """One intrinsic under test."""

    def __init__(self, name, params, result, gens, oracle, tol, kind="ulp", note=""):
        self.name, self.params, self.result = name, params, result
        self.gens, self.oracle, self.tol, self.kind, self.note = gens, oracle, tol, kind, note


def sum_mag(*terms):
    return sum(np.abs(t) for t in terms)


def _dot(a, b):
    return np.sum(a * b, axis=-1)


def _pow_bound(x, y, w):
    # pow = exp2(y * log2(x)): log2's error (abs 2^-21 in [0.5, 2], else 3 ULP), scaled by y,
    # plus rounding of the product, turns into a relative error ln2 * e of the result; exp2
    # then adds its own (3 + 2|t|) ULP.
    l2 = np.log2(x)
    inside = (x >= 0.5) & (x <= 2.0)
    el = np.where(inside, 2.0**-21, 3 * ulp(l2))
    t = y * l2
    e = np.abs(y) * el + 0.5 * ulp(t)
    return np.abs(w) * (np.expm1(e * math.log(2)) + (3 + 2 * np.abs(t)) * EPS) + 1e-37


def _log_bound(w, x):
    inside = (x >= 0.5) & (x <= 2.0)
    return np.where(inside, 2.0**-21, 3 * ulp(w))


def _smooth(e0, e1, x):
    t = np.clip((x - e0) / (e1 - e0), 0, 1)
    return t * t * (3 - 2 * t)


def _dxc_fmod(x, y):
    """DXC's lowering (HLOperationLower.cpp TranslateFMod) in float64: d = x / y;
    (d >= -d ? frac(|d|) : -frac(|d|)) * y.  Its float32 error is the division's (2.5 ULP of
    d, times |y|) plus the final product's rounding."""
    d = x / y
    f = np.abs(d) - np.floor(np.abs(d))
    return np.where(d >= -d, f, -f) * y


def _refract(i, n, eta):
    d = _dot(n, i)[..., None]
    k = 1 - eta[..., None] ** 2 * (1 - d * d)
    r = eta[..., None] * i - (eta[..., None] * d + np.sqrt(np.maximum(k, 0))) * n
    return np.where(k < 0, 0.0, r)


def _cross_mag(a, b):
    """|a.y b.z| + |a.z b.y| and so on: the magnitudes cross's subtraction combines."""
    a, b = np.abs(a), np.abs(b)
    i, j = [1, 2, 0], [2, 0, 1]
    return a[..., i] * b[..., j] + a[..., j] * b[..., i]


def _unit(rng, shape):
    v = rng.normal(size=shape)
    return (v / np.linalg.norm(v, axis=-1, keepdims=True)).astype(np.float32)


def _mats(rng, shape):
    return rng.uniform(-2, 2, shape).astype(np.float32)


WIDE = uni(-100, 100, [0.0, -0.0, 1.0, -1.0])
NANS = [NAN, 1.0, NAN, -NAN, INF, -INF, 0.0]

ROWS = [
    Row("abs", [F4], F4, [WIDE], np.abs, 0, "exact"),
    Row("ceil", [F4], F4, [uni(-8, 8, [0.5, -0.5, 2.0])], np.ceil, 0, "exact"),
    Row("floor", [F4], F4, [uni(-8, 8, [0.5, -0.5, 2.0])], np.floor, 0, "exact"),
    Row("trunc", [F4], F4, [uni(-8, 8, [0.5, -0.5, -2.5])], np.trunc, 0, "exact"),
    Row("round", [F4], F4, [uni(-8, 8, [0.5, 1.5, 2.5, -0.5, -1.5, -2.5, 3.5])], np.round,
        0, "exact", "ties to even"),
    Row("frac", [F4], F4, [uni(-8, 8, [-0.25, 3.0])], lambda x: x - np.floor(x), 0.5, "ulp1"),
    Row("sign", [F4], I4, [uni(-2, 2, [0.0, -0.0, 1.0, -1.0])], np.sign, 0, "exact"),
    Row("min", [F4, F4], F4, [uni(-8, 8, NANS), uni(-8, 8, [1.0, NAN, NAN, 2.0, NAN])],
        np.fmin, 0, "exact", "NaN operand: the other"),
    Row("max", [F4, F4], F4, [uni(-8, 8, NANS), uni(-8, 8, [1.0, NAN, NAN, 2.0, NAN])],
        np.fmax, 0, "exact", "NaN operand: the other"),
    Row("clamp", [F4, F4, F4], F4, [uni(-8, 8, [NAN, 5.0]), uni(-4, 0), uni(0, 4)],
        lambda x, lo, hi: np.fmin(np.fmax(x, lo), hi), 0, "exact"),
    Row("saturate", [F4], F4, [uni(-2, 2, [NAN, -NAN, INF, -INF, 0.5])],
        lambda x: np.where(np.isnan(x), 0.0, np.clip(x, 0, 1)), 0, "exact", "NaN -> 0"),
    Row("step", [F4, F4], F4, [uni(-2, 2, [1.0]), uni(-2, 2, [1.0])],
        lambda y, x: (x >= y).astype(np.float64), 0, "exact", "step(y, x) = x >= y"),
    Row("isnan", [F4], B4, [uni(-2, 2, [NAN, INF, -INF, 0.0])], np.isnan, 0, "exact"),
    Row("isinf", [F4], B4, [uni(-2, 2, [NAN, INF, -INF, 0.0])], np.isinf, 0, "exact"),
    Row("all", [F4], BOOL, [lambda r, s: (r.integers(0, 4, s) > 0).astype(np.float32)],
        lambda x: np.all(x != 0, axis=-1), 0, "exact"),
    Row("any", [F4], BOOL, [lambda r, s: (r.integers(0, 5, s) > 3).astype(np.float32)],
        lambda x: np.any(x != 0, axis=-1), 0, "exact"),
    Row("rcp", [F4], F4, [logu(-20, 20, True)], lambda x: 1 / x, 2.5, "ulp"),
    Row("rsqrt", [F4], F4, [logu(-20, 20)], lambda x: 1 / np.sqrt(x), 2, "ulp"),
    Row("sqrt", [F4], F4, [logu(-20, 20)], np.sqrt, 4.5, "ulp", "1 / inversesqrt"),
    Row("exp", [F4], F4, [uni(-80, 80, [0.0])], np.exp,
        lambda w, x: (3 + 2 * np.abs(x)) * ulp(w), "abs"),
    Row("exp2", [F4], F4, [uni(-120, 120, [0.0, 1.0])], np.exp2,
        lambda w, x: (3 + 2 * np.abs(x)) * ulp(w), "abs"),
    Row("log", [F4], F4, [logu(-30, 30)], np.log, _log_bound, "abs"),
    Row("log2", [F4], F4, [logu(-30, 30)], np.log2, _log_bound, "abs"),
    Row("log10", [F4], F4, [logu(-30, 30)], lambda x: np.log2(x) * np.log10(2),
        lambda w, x: np.log10(2) * _log_bound(np.log2(x), x) + ulp(w), "abs",
        "log2(x) * log10(2)"),
    Row("pow", [F4, F4], F4, [logu(-6, 6), uni(-8, 8, [0.0])], np.power,
        lambda w, x, y: _pow_bound(x, y, w), "abs", "exp2(y * log2(x)), x > 0"),
    Row("lerp", [F4, F4, F4], F4, [uni(-8, 8), uni(-8, 8), uni(0, 1)],
        lambda x, y, s: x + s * (y - x),
        lambda w, x, y, s: 2 * EPS * sum_mag(x, s * (y - x), w) + 1e-37, "abs",
        "x + s * (y - x)"),
    Row("mad", [F4, F4, F4], F4, [uni(-8, 8), uni(-8, 8), uni(-8, 8)], lambda a, b, c: a * b + c,
        lambda w, a, b, c: EPS * sum_mag(a * b, w) / 2 + 1e-37, "abs"),
    Row("degrees", [F4], F4, [uni(-7, 7)], np.degrees, 1.5, "ulp"),
    Row("radians", [F4], F4, [uni(-400, 400)], np.radians, 1.5, "ulp"),
    Row("fmod", [F4, F4], F4, [uni(-50, 50, [-7.5, 7.5]), uni(0.5, 8, [2.0, 2.0])],
        _dxc_fmod, lambda w, x, y: 3 * ulp(x / y) * np.abs(y) + ulp(w), "abs",
        "DXC: frac(abs(x / y)) * y, signed as x / y; quotients within 1e-4 of an integer "
        "excluded"),
    Row("smoothstep", [F4, F4, F4], F4, [uni(-2, -1), uni(1, 2), uni(-3, 3)], _smooth,
        8 * EPS, "abs1"),
    Row("dot", [F4, F4], FLOAT, [uni(-8, 8), uni(-8, 8)], _dot,
        lambda w, a, b: 4 * EPS * np.sum(np.abs(a * b), -1), "abs"),
    Row("length", [F4], FLOAT, [uni(-8, 8)], lambda v: np.linalg.norm(v, axis=-1),
        lambda w, v: 8 * EPS * np.abs(w), "abs", "sqrt(dot(v, v))"),
    Row("distance", [F4, F4], FLOAT, [uni(-8, 8), uni(-8, 8)],
        lambda a, b: np.linalg.norm(a - b, axis=-1),
        lambda w, a, b: 8 * EPS * np.linalg.norm(np.abs(a) + np.abs(b), axis=-1), "abs"),
    Row("normalize", [F4], F4, [uni(-8, 8)], lambda v: v / np.linalg.norm(v, axis=-1)[..., None],
        lambda w, v: 6 * EPS * np.ones_like(w), "abs", "v * inversesqrt(dot(v, v))"),
    Row("cross", [F3, F3], F3, [uni(-8, 8), uni(-8, 8)], np.cross,
        lambda w, a, b: 2 * EPS * _cross_mag(a, b), "abs"),
    Row("reflect", [F3, F3], F3, [uni(-4, 4), _unit],
        lambda i, n: i - 2 * _dot(n, i)[..., None] * n,
        lambda w, i, n: 4 * EPS * (np.abs(i) + 2 * np.sum(np.abs(n * i), -1)[..., None]
                                  * np.abs(n) + np.abs(w)), "abs"),
    Row("sin", [F4], F4, [uni(-math.pi, math.pi)], np.sin, 2.0**-20, "abs1", "measured"),
    Row("cos", [F4], F4, [uni(-math.pi, math.pi)], np.cos, 2.0**-20, "abs1", "measured"),
    Row("tan", [F4], F4, [uni(-1.4, 1.4)], np.tan, 16, "ulp", "measured"),
    Row("asin", [F4], F4, [uni(-1, 1)], np.arcsin, 2.0**-11, "abs1", "measured"),
    Row("acos", [F4], F4, [uni(-1, 1)], np.arccos, 2.0**-11, "abs1", "measured"),
    Row("atan", [F4], F4, [uni(-50, 50)], np.arctan, 2.0**-17, "abs1", "measured"),
    Row("atan2", [F4, F4], F4, [uni(-4, 4), uni(-4, 4)], np.arctan2, 2.0**-17, "abs1",
        "measured; atan2(y, x)"),
    Row("determinant", [matrix(ScalarKind.FLOAT, 3, 3)], FLOAT, [_mats], np.linalg.det,
        lambda w, m: 16 * EPS * np.sum(np.abs(m[..., 0, :]) * np.linalg.norm(
            np.abs(m[..., 1:, :]), axis=-2) ** 2, -1), "abs", "measured"),
    Row("refract", [F3, F3, FLOAT], F3, [_unit, _unit, uni(0.5, 1.5)], _refract,
        lambda w, i, n, e: 16 * EPS * (1 + np.abs(e))[..., None] * np.ones_like(w), "abs",
        "measured"),
]


def _shape(t: Type) -> tuple[int, ...]:
    if hasattr(t, "size"):
        return (t.size,)
    if hasattr(t, "rows"):
        return (t.rows, t.cols)
    return ()


def make_module(row: Row):
    params = [ir.Param(ir.Var(f"x{i}", t, ir.VarKind.PARAM)) for i, t in enumerate(row.params)]
    call = ir.Intrinsic(row.name, tuple(ld(p.var) for p in params), row.result)
    return function("f", params, row.result, [ir.Return(call)])


def measure(row: Row):
    """(GL results, oracle, inputs, errors in the row's unit, worst, bound ok mask)."""
    from test_glsl_kit import module

    f = make_module(row)
    ev = load_function(module([f]), "f")
    rng = rng_for(row.name)
    xs = [g(rng, (LANES,) + _shape(t)) for g, t in zip(row.gens, row.params, strict=True)]
    if row.name == "fmod":
        q = xs[0].astype(np.float64) / xs[1]
        near = np.abs(q - np.round(q)) < 1e-4
        xs[0] = np.where(near, np.float32(0.25) * xs[1], xs[0]).astype(np.float32)
    got = ev({f"x{i}": x for i, x in enumerate(xs)})["return"]
    x64 = [x.astype(np.float64) for x in xs]
    with np.errstate(all="ignore"):
        want = np.asarray(row.oracle(*x64), dtype=np.float64)
    g = got.astype(np.float64)
    return g, want, x64


def check(row: Row):
    g, want, x64 = measure(row)
    with np.errstate(all="ignore"):
        if row.kind == "exact":
            same = (g == want) | (np.isnan(g) & np.isnan(want))
            return float(np.sum(~same)), same.all(), "mismatches"
        err = np.abs(g - want)
        if row.kind == "ulp":
            err_u = err / ulp(want)
            return float(err_u.max()), bool((err_u <= row.tol).all()), "ULP"
        if row.kind == "ulp1":
            err_u = err / ulp(np.maximum(np.abs(want), 1.0))
            return float(err_u.max()), bool((err_u <= row.tol).all()), "ULP"
        if row.kind == "abs1":
            return float(err.max()), bool((err <= row.tol).all()), "abs"
        bound = row.tol(want, *x64)
        # Report the worst fraction of the bound used, and test against the bound.
        return float(np.max(err / bound)), bool((err <= bound).all()), "of the bound"


@pytest.mark.gl
@pytest.mark.parametrize("row", ROWS, ids=[r.name for r in ROWS])
def test_intrinsic_within_spec_bound(row):
    worst, ok, unit = check(row)
    assert ok, f"{row.name}: worst {worst} {unit} exceeds the bound"


@pytest.mark.gl
def test_integer_division_and_remainder_truncate_toward_zero():
    from test_glsl_kit import module

    a, b = (ir.Param(ir.Var(n, I4, ir.VarKind.PARAM)) for n in "ab")
    q = ir.Param(ir.Var("q", I4, ir.VarKind.PARAM), ir.ParamDir.OUT)
    r = ir.Param(ir.Var("r", I4, ir.VarKind.PARAM), ir.ParamDir.OUT)
    qs = ir.Param(ir.Var("qs", INT, ir.VarKind.PARAM), ir.ParamDir.OUT)
    body = [ir.Assign(ld(q.var), ir.Binary("/", ld(a.var), ld(b.var), I4)),
            ir.Assign(ld(r.var), ir.Binary("%", ld(a.var), ld(b.var), I4)),
            ir.Assign(ld(qs.var), ir.Binary("%", ir.Swizzle(ld(a.var), (0,), INT),
                                           ir.Swizzle(ld(b.var), (0,), INT), INT))]
    f = function("g", [a, b, q, r, qs], VOID, body)
    ev = load_function(module([f]), "g")
    rng = np.random.default_rng(7)
    x = rng.integers(-1000, 1000, (512, 4)).astype(np.int32)
    y = rng.integers(1, 30, (512, 4)).astype(np.int32) * rng.choice([-1, 1], (512, 4))
    x[0] = [-7, 7, -7, np.iinfo(np.int32).min]
    y[0] = [2, -2, -2, 3]
    out = ev({"a": x, "b": y.astype(np.int32)})
    want_q = np.trunc(x / y).astype(np.int32)
    np.testing.assert_array_equal(out["q"], want_q)
    np.testing.assert_array_equal(out["r"], x - y * want_q)
    np.testing.assert_array_equal(out["qs"], (x - y * want_q)[:, 0])


def table() -> str:
    lines = ["| intrinsic | GLSL | bound (GLSL 4.30 §4.7.1) | worst measured | note |",
             "|---|---|---|---|---|"]
    from hlslc.back.glsl_expr import native_spelling

    for row in ROWS:
        worst, ok, unit = check(row)
        if row.kind == "exact":
            bound, meas = "exact", f"{int(worst)} mismatches"
        elif row.kind in ("ulp", "ulp1"):
            bound, meas = f"{row.tol:g} ULP", f"{worst:.2f} ULP"
        elif row.kind == "abs1":
            bound, meas = f"abs {row.tol:.3g}", f"abs {worst:.3g}"
        else:
            bound, meas = "inherited (see tests)", f"{100 * worst:.1f}% of the bound"
        spelling = native_spelling(row.name, *row.params)
        glsl = f"`{spelling}`" if spelling else "expanded (passes.legalize)"
        lines.append(f"| {row.name} | {glsl} | {bound} | {meas}{'' if ok else ' FAIL'} | "
                     f"{row.note} |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(table())
