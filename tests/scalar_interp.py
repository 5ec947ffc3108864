"""A slow, per-lane IR interpreter: the independent side of the NumPy backend's divergence tests.

It walks `hlslc.ir` nodes for one lane at a time with plain Python values (float for every
float kind, int, bool; lists for vectors, row lists for matrices, dicts for structs, lists for
arrays) and real Python control flow, so if/else, loops, break, continue, early return and
out/inout copy-in/copy-out follow the IR's definition directly, sharing no code with
`hlslc.back.numpy` or `hlslc.run.np_rt`.  Float arithmetic is IEEE double (Python floats), so
it matches the NumPy backend at dtype float64.  Only the intrinsics the tests use are here.
"""

from __future__ import annotations

import copy
import math

from hlslc.ir import nodes as ir
from hlslc.ir.types import Array, Matrix, Scalar, ScalarKind, Struct, Vector, scalar_of


class _Return(Exception):
    def __init__(self, value):
        self.value = value


class _Break(Exception):
    pass


class _Continue(Exception):
    pass


class Discarded(Exception):
    pass


def _wrap32(v: int, signed: bool) -> int:
    v &= 0xFFFFFFFF
    if signed and v >= 0x80000000:
        v -= 1 << 32
    return v


def _fdiv(a: float, b: float) -> float:
    if b == 0.0:
        if a == 0.0 or math.isnan(a):
            return math.nan
        return math.copysign(math.inf, a) * math.copysign(1.0, b)
    return a / b


def zero(t):
    if isinstance(t, Scalar):
        return {ScalarKind.BOOL: False, ScalarKind.INT: 0, ScalarKind.UINT: 0}.get(t.kind, 0.0)
    if isinstance(t, Vector):
        return [zero(t.scalar) for _ in range(t.size)]
    if isinstance(t, Matrix):
        return [[zero(t.scalar) for _ in range(t.cols)] for _ in range(t.rows)]
    if isinstance(t, Array):
        return [zero(t.element) for _ in range(t.length)]
    if isinstance(t, Struct):
        return {f.name: zero(f.type) for f in t.fields}
    raise TypeError(t)


def _components(v):
    if isinstance(v, list):
        out = []
        for x in v:
            out.extend(_components(x))
        return out
    return [v]


def _map(f, *vals):
    if isinstance(vals[0], list):
        return [_map(f, *xs) for xs in zip(*vals, strict=True)]
    return f(*vals)


def _scalar_op(op: str, kind: ScalarKind):
    is_f = kind.is_float

    def arith(a, b):
        if op == "+":
            r = a + b
        elif op == "-":
            r = a - b
        elif op == "*":
            r = a * b
        elif op == "/":
            if is_f:
                return _fdiv(a, b)
            if b == 0:
                return _wrap32(-1, kind is ScalarKind.INT)
            q = abs(a) // abs(b)
            r = q if (a >= 0) == (b >= 0) else -q
        elif op == "%":
            if is_f:
                return math.fmod(a, b) if b != 0 and math.isfinite(a) else math.nan
            if b == 0:
                return _wrap32(-1, kind is ScalarKind.INT)
            r = int(math.fmod(a, b))
        elif op == "<<":
            r = a << (b & 31)
        elif op == ">>":
            r = a >> (b & 31)
        elif op == "&":
            r = a & b
        elif op == "|":
            r = a | b
        elif op == "^":
            r = a ^ b
        else:
            raise ValueError(op)
        if is_f or kind is ScalarKind.BOOL:
            return r
        return _wrap32(r, kind is ScalarKind.INT)

    return arith


_CMP = {"<": lambda a, b: a < b, "<=": lambda a, b: a <= b, ">": lambda a, b: a > b,
        ">=": lambda a, b: a >= b, "==": lambda a, b: a == b, "!=": lambda a, b: a != b,
        "&&": lambda a, b: a and b, "||": lambda a, b: a or b}


def _fmax(a, b):
    if math.isnan(a):
        return b
    if math.isnan(b):
        return a
    return max(a, b)


def _fmin(a, b):
    if math.isnan(a):
        return b
    if math.isnan(b):
        return a
    return min(a, b)


def _dot(a, b):
    r = a[0] * b[0]
    for x, y in zip(a[1:], b[1:], strict=True):
        r = r + x * y
    return r


def _sqrt(x):
    return math.sqrt(x) if x >= 0 else math.nan


def _abs(x):
    return x if x == -(1 << 31) else abs(x)  # abs(INT_MIN) wraps to itself


def _mul(a, b):
    """mul(v, M) treats v as a row, mul(M, v) as a column (rows are Python lists)."""
    if isinstance(a[0], list) and isinstance(b[0], list):
        return [[_dot(row, [r[j] for r in b]) for j in range(len(b[0]))] for row in a]
    if isinstance(b[0], list):
        return [_dot(a, [row[j] for row in b]) for j in range(len(b[0]))]
    return [_dot(row, b) for row in a]


def _sign(x):
    return 0 if x != x or x == 0 else (1 if x > 0 else -1)


INTRINSICS = {
    "abs": lambda a: _map(_abs, a),
    "ceil": lambda a: _map(lambda x: float(math.ceil(x)) if math.isfinite(x) else x, a),
    "frac": lambda a: _map(lambda x: x - math.floor(x) if math.isfinite(x) else math.nan, a),
    "round": lambda a: _map(lambda x: float(round(x)) if math.isfinite(x) else x, a),  # ties even
    "sign": lambda a: _map(_sign, a),
    "step": lambda y, x: _map(lambda p, q: 1.0 if q >= p else 0.0, y, x),
    "clamp": lambda x, lo, hi: _map(lambda v, a, b: _fmin(_fmax(v, a), b), x, lo, hi),
    "all": lambda a: all(_components(a)),
    "any": lambda a: any(_components(a)),
    "mul": _mul,
    "sqrt": lambda a: _map(_sqrt, a),
    "floor": lambda a: _map(lambda x: float(math.floor(x)) if math.isfinite(x) else x, a),
    "max": lambda a, b: _map(_fmax, a, b),
    "min": lambda a, b: _map(_fmin, a, b),
    "saturate": lambda a: _map(lambda x: _fmin(_fmax(x, 0.0), 1.0), a),
    "dot": _dot,
    "length": lambda v: _sqrt(_dot(v, v)),
    "lerp": lambda a, b, s: _map(lambda x, y, t: x + t * (y - x), a, b, s),
}


class Interpreter:
    """Evaluates functions of one module for one lane at a time."""

    def __init__(self, module: ir.Module, uniforms: dict | None = None) -> None:
        self.module = module
        self.bodies = {id(f.sig): f for f in module.functions}
        self.globals: dict[int, object] = {}
        uniforms = uniforms or {}
        for v in module.uniforms():
            self.globals[id(v)] = copy.deepcopy(uniforms.get(v.name, zero(v.type)))
        for g in module.globals:
            self.globals[id(g.var)] = self.expr(g.init, {}) if g.init is not None else \
                zero(g.var.type)

    def call(self, sig: ir.Signature, args: list):
        """Returns (value, [out/inout values]) for one lane; in args by position (out: None)."""
        fn = self.bodies[id(sig)]
        env: dict[int, object] = {}
        for p, a in zip(sig.params, args, strict=True):
            env[id(p.var)] = copy.deepcopy(a) if p.direction is not ir.ParamDir.OUT else \
                zero(p.var.type)
        value = None
        try:
            self.block(fn.body, env)
        except _Return as r:
            value = r.value
        if value is None and sig.return_type.hlsl != "void":
            value = zero(sig.return_type)
        outs = [env[id(p.var)] for p in sig.params if p.direction is not ir.ParamDir.IN]
        return value, outs

    # -- statements --

    def block(self, b: ir.Block, env) -> None:
        for s in b.stmts:
            self.stmt(s, env)

    def stmt(self, s, env) -> None:
        if isinstance(s, ir.Block):
            self.block(s, env)
        elif isinstance(s, ir.Declare):
            # A copy: `float4 l = w; l.x = 1;` must not write through to w.
            env[id(s.var)] = copy.deepcopy(self.expr(s.init, env)) if s.init is not None \
                else zero(s.var.type)
        elif isinstance(s, ir.Assign):
            self.store(s.target, self.expr(s.value, env), env)
        elif isinstance(s, ir.Call):
            args = [self.expr(a, env) if p.direction is not ir.ParamDir.OUT else None
                    for a, p in zip(s.args, s.callee.params, strict=True)]
            value, outs = self.call(s.callee, args)
            if s.result is not None:
                env[id(s.result)] = value
            out_args = [a for a, p in zip(s.args, s.callee.params, strict=True)
                        if p.direction is not ir.ParamDir.IN]
            for a, v in zip(out_args, outs, strict=True):
                self.store(a, v, env)
        elif isinstance(s, ir.If):
            if self.expr(s.cond, env):
                self.block(s.then, env)
            elif s.orelse is not None:
                self.block(s.orelse, env)
        elif isinstance(s, ir.Loop):
            self.loop(s, env)
        elif isinstance(s, ir.Break):
            raise _Break
        elif isinstance(s, ir.Continue):
            raise _Continue
        elif isinstance(s, ir.Return):
            raise _Return(self.expr(s.value, env) if s.value is not None else None)
        elif isinstance(s, ir.Discard):
            raise Discarded
        else:
            raise TypeError(type(s).__name__)

    def loop(self, s: ir.Loop, env) -> None:
        def test():
            self.block(s.cond_prelude, env)
            return s.cond is None or self.expr(s.cond, env)

        for _ in range(1 << 20):
            if s.test_first and not test():
                return
            try:
                self.block(s.body, env)
            except _Break:
                return
            except _Continue:
                pass
            self.block(s.step, env)
            if not s.test_first and not test():
                return
        raise RuntimeError("runaway loop")

    # -- l-values --

    def _ref(self, e, env):
        """(container, key) such that container[key] is the l-value's storage."""
        if isinstance(e, ir.Load):
            store = self.globals if id(e.var) in self.globals else env
            return store, id(e.var)
        if isinstance(e, ir.Member):
            c, k = self._ref(e.base, env)
            return c[k], e.name
        if isinstance(e, ir.Index):
            c, k = self._ref(e.base, env)
            return c[k], int(self.expr(e.index, env))
        raise TypeError(type(e).__name__)

    def store(self, target, value, env) -> None:
        value = copy.deepcopy(value)
        if isinstance(target, ir.Swizzle):
            if isinstance(target.base.type, Scalar):
                self.store(target.base, value, env)
                return
            c, k = self._ref(target.base, env)
            vec = c[k]
            vals = value if isinstance(value, list) else [value]
            for comp, v in zip(target.components, vals, strict=True):
                vec[comp] = v
            return
        if isinstance(target, ir.Index):
            c, k = self._ref(target.base, env)
            i = int(self.expr(target.index, env))
            if 0 <= i < len(c[k]):
                c[k][i] = value
            return
        c, k = self._ref(target, env)
        c[k] = value

    # -- expressions --

    def expr(self, e, env):
        if isinstance(e, ir.Literal):
            return e.value
        if isinstance(e, ir.Load):
            if id(e.var) in env:
                return env[id(e.var)]
            return self.globals[id(e.var)]
        if isinstance(e, ir.Member):
            return self.expr(e.base, env)[e.name]
        if isinstance(e, ir.Index):
            base = self.expr(e.base, env)
            i = int(self.expr(e.index, env))
            return copy.deepcopy(base[i]) if 0 <= i < len(base) else zero(e.type)
        if isinstance(e, ir.Swizzle):
            base = self.expr(e.base, env)
            if not isinstance(base, list):
                base = [base]
            vals = [base[c] for c in e.components]
            return vals[0] if len(vals) == 1 else vals
        if isinstance(e, ir.Unary):
            x = self.expr(e.operand, env)
            kind = scalar_of(e.type).kind
            if e.op == "-":
                return _map(lambda a: -a if kind.is_float else _wrap32(-a, kind is
                                                                       ScalarKind.INT), x)
            if e.op == "!":
                return _map(lambda a: not a, x)
            if e.op == "~":
                return _map(lambda a: _wrap32(~a, kind is ScalarKind.INT), x)
            return x
        if isinstance(e, ir.Binary):
            a = self.expr(e.lhs, env)
            b = self.expr(e.rhs, env)
            kind = scalar_of(e.lhs.type).kind
            f = _CMP.get(e.op) or _scalar_op(e.op, kind)
            return _map(f, a, b)
        if isinstance(e, ir.Select):
            c = self.expr(e.cond, env)
            a = self.expr(e.true, env)
            b = self.expr(e.false, env)
            if isinstance(c, list):
                return [x if k else y for k, x, y in zip(c, a, b, strict=True)]
            return a if c else b
        if isinstance(e, ir.Convert):
            x = self.expr(e.value, env)
            dst = scalar_of(e.type).kind
            return _map(lambda v: _convert(v, dst), x)
        if isinstance(e, ir.Splat):
            x = self.expr(e.value, env)
            t = e.type
            if isinstance(t, Vector):
                return [x] * t.size
            return [[x] * t.cols for _ in range(t.rows)]
        if isinstance(e, ir.Truncate):
            x = self.expr(e.value, env)
            t = e.type
            if isinstance(t, Scalar):
                return x[0][0] if isinstance(x[0], list) else x[0]
            if isinstance(t, Vector):
                return x[: t.size]
            return [row[: t.cols] for row in x[: t.rows]]
        if isinstance(e, ir.Construct):
            args = [self.expr(a, env) for a in e.args]
            t = e.type
            if isinstance(t, Struct):
                return {f.name: copy.deepcopy(a) for f, a in zip(t.fields, args, strict=True)}
            if isinstance(t, Array):
                return copy.deepcopy(args)
            comps = []
            for a in args:
                comps.extend(_components(a))
            if isinstance(t, Vector):
                return comps
            return [comps[r * t.cols:(r + 1) * t.cols] for r in range(t.rows)]
        if isinstance(e, ir.Intrinsic):
            args = [self.expr(a, env) for a in e.args]
            return INTRINSICS[e.name](*args)
        raise TypeError(type(e).__name__)


def _convert(v, dst: ScalarKind):
    if dst.is_float:
        return float(v)
    if dst is ScalarKind.BOOL:
        return bool(v != 0)
    if isinstance(v, float):
        if math.isnan(v):
            return 0
        v = math.trunc(v) if math.isfinite(v) else (1 << 40 if v > 0 else -(1 << 40))
        lo, hi = (-(1 << 31), (1 << 31) - 1) if dst is ScalarKind.INT else (0, (1 << 32) - 1)
        return min(max(v, lo), hi)
    return _wrap32(int(v), dst is ScalarKind.INT)
