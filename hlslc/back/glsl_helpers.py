"""`hlsl_*` helper functions: where a GLSL built-in differs from the HLSL intrinsic.

Stage: part of the GLSL backend.  Each helper is emitted once per argument type, only when the
shader uses it, before the user functions.  The semantics follow design.md and the intrinsic
table's notes: D3D min/max return the non-NaN operand, saturate(NaN) is 0, float fmod
truncates, signed integer / and % truncate toward zero (GLSL leaves % undefined for negative
operands, so both are expanded through unsigned arithmetic), sign returns int.
"""

from __future__ import annotations

from hlslc.ir.types import Matrix, Scalar, ScalarKind, Type, Vector, scalar_of


class Helpers:
    """An ordered set of helper definitions keyed by (name, parameter types)."""

    def __init__(self) -> None:
        self.defs: dict[tuple[str, tuple[str, ...]], str] = {}

    def define(self, name: str, ret: str, params: list[tuple[str, str]], body: str) -> str:
        key = (name, tuple(t for t, _ in params))
        if key not in self.defs:
            plist = ", ".join(f"{t} {n}" for t, n in params)
            self.defs[key] = f"{ret} {name}({plist})\n{{\n    {body}\n}}\n"
        return name

    def text(self) -> str:
        return "\n".join(self.defs.values())


def size_of(t: Type) -> int:
    return t.size if isinstance(t, Vector) else 1


def is_float(t: Type) -> bool:
    return scalar_of(t).kind.is_float


def lanes(t: Type) -> list[str]:
    """Component selectors of a scalar (['']) or vector (['.x', '.y', ...])."""
    n = size_of(t)
    return [""] if n == 1 else [f".{'xyzw'[i]}" for i in range(n)]


def define_for(h: Helpers, name: str, gl_args: list[str], ir_args: list[Type], ret_gl: str,
               ret_ir: Type, gl_type) -> str:
    """Define helper `name` for these argument types; returns the name to call."""
    t = ir_args[0]
    g = gl_args[0]
    n = size_of(t) if not isinstance(t, Matrix) else 0
    zero = f"{g}(0)"
    if name == "hlsl_all" or name == "hlsl_any":
        fn = "all" if name == "hlsl_all" else "any"
        kind = scalar_of(t).kind
        if kind is ScalarKind.BOOL:
            body = "return x;" if n == 1 else f"return {fn}(x);"
        elif n == 1:
            body = f"return x != {zero};"
        else:
            body = f"return {fn}(notEqual(x, {zero}));"
        return h.define(name, "bool", [(g, "x")], body)
    if name in ("hlsl_min", "hlsl_max"):
        fn = name[5:]
        # D3D: a NaN operand yields the other operand (IEEE minNum/maxNum).  A comparison
        # with a NaN is false, so `a > b ? a : b` already gives b for a NaN a; only a NaN b
        # needs a test (which folds away when b is a constant).
        cmp, vcmp = (">", "greaterThan") if fn == "max" else ("<", "lessThan")
        if not is_float(t):
            body = f"return {fn}(a, b);"
        elif n == 1:
            body = f"return (a {cmp} b || isnan(b)) ? a : b;"
        else:
            body = f"return mix(mix(b, a, {vcmp}(a, b)), a, isnan(b));"
        return h.define(name, g, [(g, "a"), (g, "b")], body)
    if name == "hlsl_clamp":
        if is_float(t):
            define_for(h, "hlsl_min", [g, g], [t, t], g, t, gl_type)
            define_for(h, "hlsl_max", [g, g], [t, t], g, t, gl_type)
            body = "return hlsl_min(hlsl_max(x, lo), hi);"
        else:
            body = "return min(max(x, lo), hi);"
        return h.define(name, g, [(g, "x"), (g, "lo"), (g, "hi")], body)
    if name == "hlsl_saturate":
        if n == 1:
            body = "return isnan(x) ? 0.0 : clamp(x, 0.0, 1.0);"
        else:
            body = f"return mix(clamp(x, {g}(0.0), {g}(1.0)), {g}(0.0), isnan(x));"
        return h.define(name, g, [(g, "x")], body)
    if name == "hlsl_fmod":
        return h.define(name, g, [(g, "x"), (g, "y")], "return x - y * trunc(x / y);")
    if name == "hlsl_log10":
        # log10(x) = log2(x) * log10(2)
        return h.define(name, g, [(g, "x")], "return log2(x) * 0.30102999566398120;")
    if name == "hlsl_rcp":
        return h.define(name, g, [(g, "x")], f"return {g}(1.0) / x;")
    if name == "hlsl_mad":
        return h.define(name, g, [(g, "a"), (g, "b"), (g, "c")], "return a * b + c;")
    if name == "hlsl_sign":
        kind = scalar_of(t).kind
        if kind is ScalarKind.INT:
            body = "return sign(x);"
        elif kind is ScalarKind.UINT:
            body = f"return {ret_gl}(min(x, {g}(1u)));"
        else:
            body = f"return {ret_gl}(sign(x));"
        return h.define(name, ret_gl, [(g, "x")], body)
    if name == "hlsl_dot":
        if is_float(t) and n > 1:
            body = "return dot(a, b);"
        else:
            body = "return " + " + ".join(f"a{c} * b{c}" for c in lanes(t)) + ";"
        return h.define(name, ret_gl, [(g, "a"), (g, "b")], body)
    if name == "hlsl_idiv":
        # Truncating signed division through unsigned magnitudes (abs(INT_MIN) wraps to
        # INT_MIN, whose uint is 2^31: still the right magnitude).
        u = "uint" if n == 1 else f"uvec{n}"
        neg = "((a ^ b) < 0)" if n == 1 else f"{g}(lessThan(a ^ b, {g}(0)))"
        q = f"{g}({u}(abs(a)) / {u}(abs(b)))"
        body = (f"return {neg} ? -{q} : {q};" if n == 1
                else f"{g} q = {q};\n    return q - 2 * q * {neg};")
        return h.define(name, g, [(g, "a"), (g, "b")], body)
    if name == "hlsl_imod":
        define_for(h, "hlsl_idiv", [g, g], [t, t], g, t, gl_type)
        return h.define(name, g, [(g, "a"), (g, "b")], "return a - b * hlsl_idiv(a, b);")
    if name in ("hlsl_and", "hlsl_or"):
        op = "&&" if name == "hlsl_and" else "||"
        parts = ", ".join(f"a{c} {op} b{c}" for c in lanes(t))
        return h.define(name, g, [(g, "a"), (g, "b")], f"return {g}({parts});")
    if name == "hlsl_select":
        c_gl = gl_args[0]
        v = ir_args[1]
        vg = gl_args[1]
        parts = ", ".join(f"c{c} ? a{c} : b{c}" for c in lanes(v))
        return h.define(name, vg, [(c_gl, "c"), (vg, "a"), (vg, "b")], f"return {vg}({parts});")
    raise KeyError(name)


def zero_literal(t: Scalar) -> str:
    k = t.kind
    if k is ScalarKind.BOOL:
        return "false"
    if k is ScalarKind.INT:
        return "0"
    if k is ScalarKind.UINT:
        return "0u"
    if k is ScalarKind.DOUBLE:
        return "0.0lf"
    return "0.0"
