"""`hlsl_*` helper functions: GLSL spellings of IR primitives GLSL has no operator for.

Stage: part of the GLSL backend.  Each helper is emitted once per argument type, only when the
shader uses it, before the user functions.  They carry no semantics of their own (the D3D
rules are expanded by `passes.legalize` before the writer runs): component-wise `&&`/`||` on
bool vectors, a per-component select of non-float vectors, and the matrix shapes the writer
spells through a function so an operand is evaluated once.
"""

from __future__ import annotations

from hlslc.ir.types import Scalar, ScalarKind, Type, Vector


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


def lanes(t: Type) -> list[str]:
    """Component selectors of a scalar (['']) or vector (['.x', '.y', ...])."""
    n = size_of(t)
    return [""] if n == 1 else [f".{'xyzw'[i]}" for i in range(n)]


def define_for(h: Helpers, name: str, gl_args: list[str], ir_args: list[Type], ret_gl: str,
               ret_ir: Type, gl_type) -> str:
    """Define helper `name` for these argument types; returns the name to call."""
    t = ir_args[0]
    g = gl_args[0]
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
