"""Expressions for the NumPy writer: typed IR expressions -> Python expression text.

Stage: backend (NumPy).  `ExprWriter` is the expression half of `hlslc.back.numpy`'s function
writer (its base class); statements, masks and control flow live there.  It uses the writer's
state: `mw` (the module writer: constants and zero values), `u` and `mu` (the lane-invariance
and memo analyses of `hlslc.back.numpy_uniform`), `memo_ok`/`uses_memo`, and `line`, `temp`,
`name`.

Invariants:
* An expression compiles to one Python expression over lanes-last values (`hlslc.run.np_rt`);
  it never changes a value in place.  The only statements it emits are memo sites: a maximal
  lane-invariant expression becomes a lookup in the per-call cache `hc` keyed by a site number
  and the identity of the locals it reads, evaluated where it stands (never earlier), so the
  cache changes how often a value is computed, never the value.
* Nothing of a lazily chosen arm (`c ? a : b` on a lane-invariant scalar, a Python
  conditional) is memoized: memo lines would run before the condition.
* Names come only from `hlslc.back.numpy_names`, numbers only from `number_literal`.
* An intrinsic is a call of the runtime method `NATIVE` names for it; the module it gets was
  legalized against that table (`passes.pipeline.prepare(module, "numpy")`), so no other
  intrinsic, integer `/` `%`, float `%` or shift reaches it (each raises if one does).
"""

from __future__ import annotations

import math

from hlslc.back.numpy_names import check_ident, key_literal
from hlslc.back.numpy_uniform import cheap
from hlslc.ir import nodes as ir
from hlslc.ir.intrinsics import INTRINSICS, PRIMITIVES
from hlslc.ir.types import (
    Array,
    Buffer,
    Matrix,
    Scalar,
    ScalarKind,
    Struct,
    Vector,
    array_base,
    is_resource,
    scalar_of,
    value_shape,
)
from hlslc.ir.walk import nodes
from hlslc.passes.legalize import capability_names

# Capability declaration (see passes.pipeline): the intrinsics, D3D ops and primitives of
# `hlslc.ir.intrinsics` the runtime has with exactly their D3D semantics -> the method of
# `hlslc.run.np_rt.Runtime` emitted code calls.  NumPy's fmin/fmax are IEEE minNum/maxNum,
# D3D's min/max ('ieee' mode swaps in minimum/maximum); `pow` keeps its float32 fast
# paths; `normalize` and `length` are DXC's v * rsqrt(dot(v, v)) and sqrt(dot(v, v)) up to rounding.
# "bool_matrices": bool matrices exist, so no expansion needs to go row by row.
NATIVE: dict[str, str] = {name: name for name in (
    "abs", "acos", "all", "any", "asin", "atan", "ceil", "cos", "cross", "determinant", "dot",
    "exp", "exp2", "floor", "isinf", "isnan", "length", "log", "log2", "max", "min", "mul",
    "normalize", "pow", "round", "sin", "sqrt", "tan", "transpose", "trunc",
    "raw_udiv", "raw_umod", "raw_shl", "raw_shr", "raw_ftoi", "raw_ftou", "raw_atan", "raw_atan2",
    "raw_asuint", "raw_asfloat", "raw_asdouble", "raw_double_bits",
    "bool_matrices",
    # textures (hlslc.run.np_texture, the D3D11.3 sampling reference) and pixel-quad derivatives
    "Sample", "SampleBias", "SampleLevel", "SampleGrad", "SampleCmp", "SampleCmpLevelZero",
    "Gather", "GatherGreen", "GatherBlue", "GatherAlpha", "GatherCmp", "CalculateLevelOfDetail",
    "CalculateLevelOfDetailUnclamped", "Load", "TextureSize", "TextureLevels", "BufferLength",
    "LoadBytes", "LoadMS", "TextureSamples",
    "ddx", "ddy", "ddx_coarse", "ddy_coarse", "ddx_fine", "ddy_fine")}

_ELEMENTWISE = frozenset(
    name for name, d in {**INTRINSICS, **PRIMITIVES}.items()
    if d.params and all(p in ("T", "Tf") for p in d.params) and d.result in ("T", "B", "I"))


def _exact_reciprocal(e: ir.Expr) -> float | None:
    """1 / c for a float literal divisor c = +-2^k with |k| <= 14 (also splatted): x / c and
    x * (1 / c) are then the same correctly rounded value for every x, subnormals, infinities
    and NaN included, in float16 (whose normal range is 2^-14..2^15) as in float32/64."""
    if isinstance(e, ir.Splat):
        e = e.value
    if not isinstance(e, ir.Literal) or not isinstance(e.value, float):
        return None
    m, k = math.frexp(abs(e.value))  # value = m * 2^k, 0.5 <= m < 1
    if m != 0.5 or not -13 <= k <= 15:
        return None
    return 1.0 / e.value


class ExprWriter:
    """Expression methods of `hlslc.back.numpy._FunctionWriter` (see the module docstring)."""

    # -- names --

    def _var_ref(self, v: ir.Var) -> str:
        if v.kind in (ir.VarKind.UNIFORM, ir.VarKind.STATIC, ir.VarKind.RESOURCE):
            return f"g[{key_literal(v.name)}]"
        return self.name(v)

    # -- expressions --

    def expr(self, e: ir.Expr) -> str:
        if self.memo_ok and not cheap(e) and self.mu.uniform(e):
            return self._memo(e)
        return getattr(self, "e_" + type(e).__name__)(e)

    # -- lane-invariant values, once per evaluator call --

    def _deps(self, roots) -> list[str]:
        """The locals and parameters the expressions `roots` read (source order, once each):
        with the uniforms and constants, which are fixed for the call, they determine the
        value."""
        seen: dict[int, str] = {}
        for r in roots:
            for x in nodes(r):
                if isinstance(x, ir.Load) and x.var.kind in (ir.VarKind.LOCAL,
                                                             ir.VarKind.PARAM):
                    if id(x.var) not in seen:
                        seen[id(x.var)] = self._var_ref(x.var)
        return list(seen.values())

    def _memo(self, e: ir.Expr) -> str:
        """A maximal lane-invariant expression, computed at most once per evaluator call.

        The per-call cache `hc` (shared by every chunk) is keyed by a site number and the
        identity of the locals/parameters the expression reads; lane-invariant values are
        never changed in place and the cache keeps its keys' objects alive, so equal keys mean
        equal inputs.  The expression is still evaluated where it stands (never earlier), so
        masks, divergence and floating-point behaviour are exactly those of the plain code."""
        deps = self._deps([e])
        saved = self.memo_ok
        self.memo_ok = False
        code = getattr(self, "e_" + type(e).__name__)(e)
        self.memo_ok = saved
        return self._memo_code(code, deps)

    def _memo_code(self, code: str, deps: list[str]) -> str:
        self.mw.sites += 1
        site = self.mw.sites
        self.uses_memo = True
        h = self.temp("h")
        k = str(site)
        if deps:
            k = self.temp("k")
            self.line(f"{k} = rt.key({site}, {', '.join(deps)})")
        # No attribute is taken on anything but `rt` in emitted code: `in` and subscripts.
        self.line(f"if {k} in hc:")
        self.line(f"    {h} = hc[{k}]")
        self.line("else:")
        self.line(f"    {h} = rt.keep(hc, {k}, {code}{''.join(', ' + d for d in deps)})")
        return h

    def e_Literal(self, e: ir.Literal) -> str:
        return self.mw.const(e.type, e.value)

    def e_Load(self, e: ir.Load) -> str:
        return self._var_ref(e.var)

    def e_Member(self, e: ir.Member) -> str:
        return f"{self.expr(e.base)}[{key_literal(e.name)}]"

    def e_Index(self, e: ir.Index) -> str:
        base = self.expr(e.base)
        t = e.base.type
        if isinstance(t, Buffer):  # an element of a bound buffer (hlslc.run.np_texture)
            return f"rt.buf_load({base}, {self.expr(e.index)})"
        if is_resource(t):  # an element of an array of textures, samplers or buffers
            return f"rt.res_at({base}, {self.expr(e.index)})"
        length = t.length if isinstance(t, Array) else t.size if isinstance(t, Vector) else \
            t.rows if isinstance(t, Matrix) else 1
        if isinstance(e.index, ir.Literal):
            k = int(e.index.value)
            if 0 <= k < length:
                return f"{base}[{k}]"
            return f"rt.zeros_like({base}[0])"
        idx = self.expr(e.index)
        if self.u.uniform(e.index):
            return f"rt.at({base}, {idx})"
        return f"rt.gather({base}, {idx})"

    def e_Swizzle(self, e: ir.Swizzle) -> str:
        base = self.expr(e.base)
        comps = e.components
        if isinstance(e.base.type, Scalar):
            return base if len(comps) == 1 else f"rt.splat({base}, ({len(comps)},))"
        if len(comps) == 1:
            return f"{base}[{comps[0]}]"
        if list(comps) == list(range(comps[0], comps[0] + len(comps))):
            return f"{base}[{comps[0]}:{comps[-1] + 1}]"
        return f"{base}[{list(comps)!r}]"

    def e_Unary(self, e: ir.Unary) -> str:
        x = self.expr(e.operand)
        if e.op == "-":
            return f"(-{x})"
        if e.op in ("!", "~"):
            return f"(~{x})"
        if e.op == "+":
            return x
        raise ValueError(f"unknown unary operator {e.op!r}")

    def _operand(self, x: ir.Expr, other: ir.Expr) -> str:
        """An operand of a component-wise operation; a splat broadcasts by itself (lanes are
        last), so it is dropped when the other operand has the full shape."""
        if isinstance(x, ir.Splat) and not isinstance(other, ir.Splat):
            return self.expr(x.value)
        return self.expr(x)

    def e_Binary(self, e: ir.Binary) -> str:
        a = self._operand(e.lhs, e.rhs)
        b = self._operand(e.rhs, e.lhs)
        kind = scalar_of(e.lhs.type).kind
        op = e.op
        if op in ("+", "-", "*", "<", "<=", ">", ">=", "==", "!=", "&", "|", "^"):
            return f"({a} {op} {b})"
        if op == "&&":
            return f"({a} & {b})"
        if op == "||":
            return f"({a} | {b})"
        if op == "/" and kind.is_float:
            recip = _exact_reciprocal(e.rhs)
            if recip is not None:  # x / 2^k is x * 2^-k, bit for bit, and a cheaper pass
                return f"({a} * {self.mw.const(e.rhs.type, recip)})"
            return f"({a} / {b})"
        # Integer / and %, float % and shifts are D3D ops: passes.legalize expanded them.
        raise ValueError(f"binary operator {op!r} on {e.lhs.type} was not legalized")

    def e_Select(self, e: ir.Select) -> str:
        c = self.expr(e.cond)
        lazy = self.u.uniform(e.cond) and isinstance(e.cond.type, Scalar)
        saved = self.memo_ok
        if lazy:  # a Python conditional: nothing of an arm may run before the condition
            self.memo_ok = False
        a = self.expr(e.true)
        b = self.expr(e.false)
        self.memo_ok = saved
        if self.u.uniform(e.cond) and isinstance(e.cond.type, Scalar):
            return f"({a} if rt.u({c}) else {b})"
        return f"rt.select({c}, {a}, {b})"

    def e_Convert(self, e: ir.Convert) -> str:
        x = self.expr(e.value)
        src = scalar_of(e.value.type).kind
        dst = scalar_of(e.type).kind
        if src is dst or (src.is_float and dst.is_float):
            return x
        if dst.is_float:
            return f"rt.to_f({x})"
        if dst is ScalarKind.BOOL:
            return f"rt.to_b({x})"
        if dst is ScalarKind.INT:
            return f"rt.to_i({x})"
        return f"rt.to_u({x})"

    def e_Splat(self, e: ir.Splat) -> str:
        return f"rt.splat({self.expr(e.value)}, {value_shape(e.type)!r})"

    def e_Truncate(self, e: ir.Truncate) -> str:
        x = self.expr(e.value)
        src, dst = e.value.type, e.type
        if isinstance(dst, Scalar):
            return f"{x}[0, 0]" if isinstance(src, Matrix) else f"{x}[0]"
        if isinstance(dst, Vector):
            return f"{x}[:{dst.size}]"
        return f"{x}[:{dst.rows}, :{dst.cols}]"

    def e_Construct(self, e: ir.Construct) -> str:
        t = e.type
        args = [self.expr(a) for a in e.args]
        if isinstance(t, Struct):
            return "{" + ", ".join(f"{key_literal(f.name)}: {a}"
                                   for f, a in zip(t.fields, args, strict=True)) + "}"
        if isinstance(t, Array):
            if isinstance(array_base(t), Struct) or isinstance(t.element, Array) and \
                    isinstance(array_base(t), Struct):
                return "[" + ", ".join(args) + "]"
            return f"rt.arr({', '.join(args)})"
        return f"rt.vec({value_shape(t)!r}, {', '.join(args)})"

    def e_Intrinsic(self, e: ir.Intrinsic) -> str:
        spelling = next((NATIVE[n] for n in capability_names(e.name, *(a.type for a in e.args))
                         if n in NATIVE), None)
        if spelling is None:
            raise ValueError(f"intrinsic {e.name!r} was not legalized for NumPy")
        fn = check_ident(spelling)
        if e.name in _ELEMENTWISE and len(e.args) > 1:
            full = [a for a in e.args if not isinstance(a, ir.Splat)]
            if full:
                args = [self.expr(a.value) if isinstance(a, ir.Splat) else self.expr(a)
                        for a in e.args]
            else:
                args = [self.expr(a) for a in e.args]
        else:
            args = [self.expr(a) for a in e.args]
        if e.name == "LoadBytes":  # Load/Load2/3/4: the word count is the result's size
            args.append(str(e.type.size if isinstance(e.type, Vector) else 1))
        return f"rt.{fn}({', '.join(args)})"
