"""A stable, readable text dump of the typed IR (`hlslc compile --target ir`).

The notation is HLSL-like, with everything the lowerer made explicit shown explicitly:
conversions are `convert<T>(x)`, `splat<T>(x)` and `truncate<T>(x)`; every binary and select
expression is parenthesised; user calls are statements `r = call f(args);`; loops print their
sections (`cond_prelude`, `cond`, `body`, `step`).  Matrix variables and fields show their
packing (`row_major` / `column_major`).  Literals show their kind: `1`, `1u`, `1.0`, `1.0h`,
`1.0l`, `true`.

Variables are named by their HLSL names; when one function has several different variables
of one name (shadowing, hoisting temporaries), later ones get `#2`, `#3`... in order of first
appearance.  Overloads after the first print as `name@1`, `name@2`.  The output depends only
on the module: no ids, no hashing, no set iteration, so it is byte-identical across runs.
"""

from __future__ import annotations

import sys

from hlslc.ir import nodes as ir
from hlslc.ir.types import Array, Scalar, ScalarKind, Struct, Type, array_base, array_dims

_COMPONENTS = "xyzw"
_INDENT = "  "


def dump(module: ir.Module) -> str:
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(max(old, 12000))
    try:
        return _Printer(module).module()
    finally:
        sys.setrecursionlimit(old)


def dump_for_cli(module: ir.Module, args=None) -> str:
    return dump(module)


def literal_text(lit: ir.Literal) -> str:
    v = lit.value
    kind = lit.type.kind if isinstance(lit.type, Scalar) else None
    if kind is ScalarKind.BOOL:
        return "true" if v else "false"
    if kind is ScalarKind.INT:
        return str(int(v))
    if kind is ScalarKind.UINT:
        return f"{int(v)}u"
    text = repr(float(v))
    return text + {ScalarKind.HALF: "h", ScalarKind.DOUBLE: "l"}.get(kind, "")


def declarator(t: Type, name: str) -> str:
    """`float3 x`, `Light gLights[16]`, `float w[2][3]`."""
    return f"{array_base(t).hlsl} {name}" + "".join(f"[{n}]" for n in array_dims(t))


def _major(var_major: str | None) -> str:
    return f"{var_major}_major " if var_major else ""


def _attrs(attrs) -> str:
    out = []
    for a in attrs:
        if a.args:
            args = ", ".join(repr(x) if isinstance(x, float) else str(x) for x in a.args)
            out.append(f"[{a.name}({args})]")
        else:
            out.append(f"[{a.name}]")
    return " ".join(out)


def _sig_name(sig: ir.Signature) -> str:
    return sig.name if sig.overload == 0 else f"{sig.name}@{sig.overload}"


class _Printer:
    def __init__(self, module: ir.Module) -> None:
        self.m = module
        self.lines: list[str] = []
        self.global_counts: dict[str, int] = {}
        self.global_names: dict[ir.Var, str] = {}
        self.counts: dict[str, int] = {}
        self.names: dict[ir.Var, str] = {}

    # --- names --------------------------------------------------------------------------------

    def _fresh(self, var: ir.Var, counts: dict[str, int], names: dict[ir.Var, str]) -> str:
        n = counts.get(var.name, 0) + 1
        counts[var.name] = n
        text = var.name if n == 1 else f"{var.name}#{n}"
        names[var] = text
        return text

    def name(self, var: ir.Var) -> str:
        got = self.names.get(var)
        if got is None:
            got = self._fresh(var, self.counts, self.names)
        return got

    # --- module -------------------------------------------------------------------------------

    def module(self) -> str:
        m = self.m
        head = "module"
        if m.entry is not None:
            head += f" entry={_sig_name(m.entry)} stage={m.stage}"
        head += f" default_major={m.default_major}"
        self.lines.append(head)
        for st in m.structs:
            self.struct(st)
        for cb in m.cbuffers:
            self.cbuffer(cb)
        if m.resources:
            self.lines.append("")
        for r in m.resources:  # textures, samplers, buffers
            name = self._fresh(r.var, self.global_counts, self.global_names)
            reg = ""
            if r.register is not None:
                space = f", space{r.space}" if r.space else ""
                reg = f" : register({r.register[0]}{r.register[1]}{space})"
            self.lines.append(f"resource {declarator(r.var.type, name)}{reg};")
        for var in [g.var for g in m.globals]:
            self._fresh(var, self.global_counts, self.global_names)
        if m.globals:
            self.lines.append("")
        for g in m.globals:
            self.names = self.global_names
            self.counts = self.global_counts
            text = ("groupshared " if g.var.kind is ir.VarKind.SHARED else
                    "static " + ("const " if g.var.const else "")) + _major(g.var.major)
            text += declarator(g.var.type, self.global_names[g.var])
            if g.init is not None:
                text += " = " + self.top(g.init)
            self.lines.append(text + ";")
        for f in m.functions:
            self.function(f)
        return "\n".join(self.lines) + "\n"

    def struct(self, st: Struct) -> None:
        self.lines.append("")
        self.lines.append(f"struct {st.name} {{")
        for f in st.fields:
            sem = f" : {f.semantic}" if f.semantic else ""
            self.lines.append(f"{_INDENT}{_major(f.major)}{declarator(f.type, f.name)}{sem};")
        self.lines.append("}")

    def cbuffer(self, cb: ir.CBuffer) -> None:
        self.lines.append("")
        reg = f" : register(b{cb.register})" if cb.register is not None else ""
        self.lines.append(f"cbuffer {cb.name}{reg} {{")
        for v in cb.members:
            name = self._fresh(v, self.global_counts, self.global_names)
            extra = f" : {v.semantic}" if v.semantic else ""
            if v.packoffset is not None:
                reg_, comp = v.packoffset
                extra += f" : packoffset(c{reg_}.{_COMPONENTS[comp]})"
            self.lines.append(f"{_INDENT}{_major(v.major)}{declarator(v.type, name)}{extra};")
        self.lines.append("}")

    def function(self, f: ir.Function) -> None:
        sig = f.sig
        self.counts = dict(self.global_counts)
        self.names = dict(self.global_names)
        self.lines.append("")
        if sig.attributes:
            self.lines.append(_attrs(sig.attributes))
        params = []
        for p in sig.params:
            sem = f" : {p.semantic}" if p.semantic else ""
            const = "const " if p.var.const else ""
            params.append(f"{p.direction.value} {const}{_major(p.var.major)}"
                          f"{declarator(p.var.type, self.name(p.var))}{sem}")
        ret_sem = f" : {sig.return_semantic}" if sig.return_semantic else ""
        self.lines.append(f"{sig.return_type} {_sig_name(sig)}({', '.join(params)}){ret_sem} {{")
        self.stmts(f.body.stmts, 1)
        self.lines.append("}")

    # --- statements ---------------------------------------------------------------------------

    def stmts(self, stmts, depth: int) -> None:
        for s in stmts:
            self.stmt(s, depth)

    def stmt(self, s: ir.Stmt, depth: int) -> None:
        pad = _INDENT * depth
        out = self.lines
        if isinstance(s, ir.Declare):
            v = s.var
            text = f"{pad}{'const' if v.const else 'var'} {_major(v.major)}"
            text += declarator(v.type, self.name(v))
            if s.init is not None:
                text += " = " + self.top(s.init)
            out.append(text + ";")
        elif isinstance(s, ir.Assign):
            out.append(f"{pad}{self.top(s.target)} = {self.top(s.value)};")
        elif isinstance(s, ir.Call):
            args = ", ".join(self.top(a) for a in s.args)
            call = f"call {_sig_name(s.callee)}({args})"
            if s.result is not None:
                call = f"{self.name(s.result)} = {call}"
            out.append(f"{pad}{call};")
        elif isinstance(s, ir.Block):
            out.append(pad + "{")
            self.stmts(s.stmts, depth + 1)
            out.append(pad + "}")
        elif isinstance(s, ir.If):
            attrs = _attrs(s.attributes)
            out.append(f"{pad}{attrs + ' ' if attrs else ''}if ({self.top(s.cond)}) {{")
            self.stmts(s.then.stmts, depth + 1)
            if s.orelse is not None:
                out.append(pad + "} else {")
                self.stmts(s.orelse.stmts, depth + 1)
            out.append(pad + "}")
        elif isinstance(s, ir.Loop):
            self.loop(s, depth)
        elif isinstance(s, ir.Return):
            out.append(f"{pad}return" + (f" {self.top(s.value)};" if s.value is not None else ";"))
        elif isinstance(s, ir.Break):
            out.append(pad + "break;")
        elif isinstance(s, ir.Continue):
            out.append(pad + "continue;")
        elif isinstance(s, ir.Discard):
            out.append(pad + "discard;")
        elif isinstance(s, ir.Barrier):
            out.append(f"{pad}barrier {s.memory}{' sync' if s.sync else ''};")
        elif isinstance(s, ir.Atomic):
            ops = [self.top(s.dest), *([self.top(s.compare)] if s.compare is not None else []),
                   self.top(s.value)]
            text = f"atomic_{s.op}({', '.join(ops)})"
            if s.original is not None:
                text = f"{self.top(s.original)} = {text}"
            out.append(f"{pad}{text};")
        else:
            out.append(f"{pad}<unknown statement {type(s).__name__}>;")

    def loop(self, s: ir.Loop, depth: int) -> None:
        pad = _INDENT * depth
        attrs = _attrs(s.attributes)
        order = "test_first" if s.test_first else "test_last"
        self.lines.append(f"{pad}{attrs + ' ' if attrs else ''}loop {order} {{")
        inner = pad + _INDENT
        if s.cond_prelude.stmts:
            self.lines.append(inner + "cond_prelude:")
            self.stmts(s.cond_prelude.stmts, depth + 2)
        self.lines.append(f"{inner}cond: {self.top(s.cond) if s.cond is not None else 'true'}")
        self.lines.append(inner + "body:")
        self.stmts(s.body.stmts, depth + 2)
        if s.step.stmts:
            self.lines.append(inner + "step:")
            self.stmts(s.step.stmts, depth + 2)
        self.lines.append(pad + "}")

    # --- expressions --------------------------------------------------------------------------

    def top(self, e: ir.Expr) -> str:
        """An expression in a context that needs no parentheses around it."""
        text = self.expr(e)
        if isinstance(e, (ir.Binary, ir.Select)) and text.startswith("(") and text.endswith(")"):
            return text[1:-1]
        return text

    def expr(self, e: ir.Expr) -> str:
        if isinstance(e, ir.Literal):
            return literal_text(e)
        if isinstance(e, ir.Load):
            return self.name(e.var)
        if isinstance(e, ir.Member):
            return f"{self.expr(e.base)}.{e.name}"
        if isinstance(e, ir.Index):
            return f"{self.expr(e.base)}[{self.top(e.index)}]"
        if isinstance(e, ir.Swizzle):
            comps = "".join(_COMPONENTS[c] for c in e.components)
            return f"{self.expr(e.base)}.{comps}"
        if isinstance(e, ir.Unary):
            operand = self.expr(e.operand)
            if e.op == "-" and operand.startswith("-"):
                # `--x` would read as a decrement (and `- -x` is easy to misread).
                operand = f"({operand})"
            return f"{e.op}{operand}"
        if isinstance(e, ir.Binary):
            return f"({self.expr(e.lhs)} {e.op} {self.expr(e.rhs)})"
        if isinstance(e, ir.Select):
            return f"({self.expr(e.cond)} ? {self.expr(e.true)} : {self.expr(e.false)})"
        if isinstance(e, ir.Convert):
            return f"convert<{e.type}>({self.top(e.value)})"
        if isinstance(e, ir.Splat):
            return f"splat<{e.type}>({self.top(e.value)})"
        if isinstance(e, ir.Truncate):
            return f"truncate<{e.type}>({self.top(e.value)})"
        if isinstance(e, ir.Construct):
            args = ", ".join(self.top(a) for a in e.args)
            if isinstance(e.type, (Struct, Array)):
                return f"{e.type}{{{args}}}"
            return f"{e.type}({args})"
        if isinstance(e, ir.Intrinsic):
            return f"{e.name}({', '.join(self.top(a) for a in e.args)})"
        return f"<unknown expression {type(e).__name__}>"
