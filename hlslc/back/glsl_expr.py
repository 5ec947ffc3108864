"""The GLSL expression writer: IR types and pure expressions -> GLSL text.

Stage: part of the GLSL backend (`hlslc.back.glsl`, whose docstring lists the conventions).
`ExprWriter` holds the name tables and turns one typed, pure IR expression into GLSL text with
its precedence, so operands are parenthesized only where GLSL needs it.  This is where the
HLSL-to-GLSL differences of *spelling* inside an expression are handled (the differences of
meaning are gone before: `passes.legalize` expanded every intrinsic and D3D op that `NATIVE`
below does not list):

* Matrices: HLSL `floatRxC` M is held as GLSL `matRxC` G = transpose(M), so `M[i]` is
  `G[i]`, `M._mRC` is `G[R][C]` and `mul(a, b)` is `b * a` (the table expands every `mul`
  with a 1-sized dimension into sums of products, so only those reach the writer); a matrix
  with one row or column is the vector (or scalar) of its components (`is_flat_matrix`).
* Component-wise matrix `*` is `matrixCompMult`, component-wise intrinsics on matrices run
  column by column in a helper, and vector comparisons are `lessThan` & co.
* Uniform reads become calls of cbuffer accessors (`u_f(i)`, defined once per access path)
  that decode the `uvec4` registers (`glsl_cbuffer`).
* Intrinsics are spelled from `NATIVE`, GLSL's capability declaration: the intrinsics (and
  primitives of `hlslc.ir.intrinsics`) whose GLSL built-in has exactly the D3D semantics.
  `min`/`max` are native only for integers (GLSL leaves NaN open), `pow` and `smoothstep` not
  at all (undefined for x <= 0, edge0 >= edge1).  Transcendentals are declared native although
  GLSL leaves log2(0), sqrt(-1), inversesqrt(0) undefined: every driver we run returns the IEEE
  value, which `tests/test_legalize_gl.py` pins on llvmpipe (docs/semantics.md).

Invariants: the driver names every struct, field, global and uniform before the first
expression is written, and locals are named on first use within a function (`_local`);
literals are spelled so that GLSL reads back exactly the float32 (or double) the HLSL denotes;
what GLSL cannot express is reported through `error` (a `CompileError` at the end, with the
HLSL span) and written as `0` so the writer can go on and report everything at once.
"""

from __future__ import annotations

import math
import struct as _struct

from hlslc.back.glsl_cbuffer import CBufferReader, Offset
from hlslc.back.glsl_helpers import Helpers, define_for, zero_literal
from hlslc.back.glsl_names import Namer
from hlslc.diagnostics import Diagnostics
from hlslc.ir import nodes as ir
from hlslc.ir.intrinsics import RESOURCE_METHODS
from hlslc.ir.types import (
    Array,
    Matrix,
    Scalar,
    ScalarKind,
    Struct,
    Type,
    Vector,
    Void,
    array,
    array_base,
    array_dims,
    scalar_of,
    vector,
)
from hlslc.layout import BufferLayout, TypeLayout
from hlslc.passes.legalize import capability_names

_COMP = "xyzw"
_ATOM = 16  # precedence of primary and postfix expressions
_PREC = {
    "*": 14, "/": 14, "%": 14, "+": 13, "-": 13, "<<": 12, ">>": 12,
    "<": 11, "<=": 11, ">": 11, ">=": 11, "==": 10, "!=": 10,
    "&": 9, "^": 8, "|": 7, "&&": 6, "||": 4,
}
_VEC_CMP = {"<": "lessThan", "<=": "lessThanEqual", ">": "greaterThan",
            ">=": "greaterThanEqual", "==": "equal", "!=": "notEqual"}


# Capability declaration (see passes.pipeline): capability name -> GLSL spelling.  An operator
# spelling is written infix, "()" is the result type's constructor, "*" is `mul` (below).
NATIVE: dict[str, str] = {
    "abs.f": "abs", "abs.i": "abs", "acos": "acos", "all.b": "all", "any.b": "any",
    "asin": "asin", "ceil": "ceil", "cos": "cos", "cross": "cross",
    "degrees": "degrees", "determinant": "determinant", "distance": "distance",
    "dot.f": "dot", "exp": "exp", "exp2": "exp2", "floor": "floor", "frac": "fract",
    "isinf": "isinf", "isnan": "isnan", "length": "length", "log": "log", "log2": "log2",
    "max.i": "max", "max.u": "max", "min.i": "min", "min.u": "min", "mul.mat": "*",
    "radians": "radians", "reflect": "reflect", "refract": "refract", "round": "roundEven",
    "rsqrt": "inversesqrt", "sin": "sin", "sqrt": "sqrt", "tan": "tan",
    "transpose": "transpose", "trunc": "trunc",
    "raw_udiv": "/", "raw_umod": "%", "raw_shl": "<<", "raw_shr": ">>", "raw_ftoi": "()",
    "raw_ftou": "()", "raw_atan": "atan", "raw_atan2": "atan",
    "raw_asuint": "floatBitsToUint", "raw_asfloat": "uintBitsToFloat", "fma.f": "fma",
    "raw_asdouble": "packDouble2x32", "raw_double_bits": "unpackDouble2x32",
}
# Pixel-shader derivatives (`_derivative` checks the stage); fwidth is |ddx| + |ddy|.  Resource
# methods are spelled by glsl_resources.ResourceWriter.intrinsic.
NATIVE.update({
    "ddx": "dFdx", "ddy": "dFdy", "ddx_coarse": "dFdxCoarse", "ddy_coarse": "dFdyCoarse",
    "ddx_fine": "dFdxFine", "ddy_fine": "dFdyFine", "fwidth": "fwidth",
    **{name: name for name in RESOURCE_METHODS},
})
_DERIVATIVES = ("ddx", "ddy", "ddx_coarse", "ddy_coarse", "ddx_fine", "ddy_fine", "fwidth")
_INFIX = ("/", "%", "<<", ">>")


def native_spelling(name: str, *types: Type) -> str | None:
    """GLSL's spelling of intrinsic `name` on arguments of these types, or None."""
    return next((NATIVE[n] for n in capability_names(name, *types) if n in NATIVE), None)


def is_flat_matrix(t: Type) -> bool:
    """A matrix with one row or column: held as a GLSL vector or scalar."""
    return isinstance(t, Matrix) and (t.rows == 1 or t.cols == 1)


def _int_matrix(t) -> bool:
    """An integer or bool matrix that GLSL holds as an array of rows (passes/int_matrices)."""
    return isinstance(t, Matrix) and not t.scalar.kind.is_float and t.rows > 1 and t.cols > 1


class ExprWriter:
    """Name tables, GLSL types and expressions; `hlslc.back.glsl.GlslWriter` adds the rest."""

    def __init__(self) -> None:
        self.diags = Diagnostics()
        self.renames: dict[str, str] = {}
        self.globals = Namer(renames=self.renames)
        self.helpers = Helpers()
        self.struct_names: dict[str, str] = {}
        self.field_names: dict[tuple[str, str], str] = {}
        self.var_names: dict[ir.Var, str] = {}
        self.accessors: dict[tuple, tuple[str, str]] = {}  # path key -> (name, definition)
        self.readers: dict[str, tuple[CBufferReader, BufferLayout, dict[str, int]]] = {}
        self.declared: set[ir.Var] = set()
        self.fn_namer: Namer | None = None
        self._acc_names: dict[str, str] = {}
        self.res = None  # glsl_resources.ResourceWriter, set by the driver
        self.extensions: list[str] = []

    def error(self, msg: str, span) -> str:
        self.diags.error(f"GLSL backend: {msg}", span)
        return "0"

    # --- types -------------------------------------------------------------------------------

    def type_name(self, t: Type, span=None) -> str:
        if isinstance(t, Void):
            return "void"
        if isinstance(t, Scalar):
            return _SCALAR[t.kind]
        if isinstance(t, Vector):
            if t.size == 1:
                return _SCALAR[t.scalar.kind]
            return f"{_VPREFIX[t.scalar.kind]}vec{t.size}"
        if isinstance(t, Matrix):
            kind = t.scalar.kind
            if is_flat_matrix(t):
                n = t.rows * t.cols
                return _SCALAR[kind] if n == 1 else f"{_VPREFIX[kind]}vec{n}"
            if kind not in (ScalarKind.FLOAT, ScalarKind.HALF, ScalarKind.DOUBLE):
                self.error(f"'{t}' matrices have no GLSL equivalent (only float and double "
                           "matrices do)", span)
                return "mat4"
            p = "d" if kind is ScalarKind.DOUBLE else ""
            return f"{p}mat{t.rows}" if t.rows == t.cols else f"{p}mat{t.rows}x{t.cols}"
        if isinstance(t, Array):
            return self.type_name(array_base(t), span) + "".join(f"[{n}]" for n in array_dims(t))
        if isinstance(t, Struct):
            return self.struct_names.get(t.name, t.name)
        raise TypeError(t)

    def decl(self, t: Type, name: str, span=None) -> str:
        """`T name` or `T name[n]` for arrays."""
        if isinstance(t, Array):
            return (f"{self.type_name(array_base(t), span)} {name}"
                    + "".join(f"[{n}]" for n in array_dims(t)))
        return f"{self.type_name(t, span)} {name}"

    def zero(self, t: Type) -> str:
        if isinstance(t, Scalar):
            return zero_literal(t)
        if _int_matrix(t):  # held as its rows (passes/int_matrices)
            return self.zero(array(vector(t.scalar.kind, t.cols), t.rows))
        if isinstance(t, (Vector, Matrix)):
            z = zero_literal(scalar_of(t))
            g = self.type_name(t)
            return z if g == _SCALAR[scalar_of(t).kind] else f"{g}({z})"
        if isinstance(t, Array):
            return f"{self.type_name(t)}({', '.join([self.zero(t.element)] * t.length)})"
        if isinstance(t, Struct):
            fields = [self.zero(f.type) for f in t.fields] or ["0"]  # an empty struct's stand-in
            return f"{self.type_name(t)}({', '.join(fields)})"
        raise TypeError(t)

    # --- uniform reads -----------------------------------------------------------------------

    def _uniform_path(self, e: ir.Expr):
        """(var, steps) when `e` is a uniform read through members and array indices."""
        steps = []
        while True:
            if isinstance(e, ir.Load):
                if e.var.kind is ir.VarKind.UNIFORM:
                    return e.var, steps[::-1]
                return None
            if isinstance(e, ir.Member):
                steps.append(("m", e.name))
                e = e.base
            elif isinstance(e, ir.Index) and isinstance(e.base.type, Array):
                steps.append(("i", e.index))
                e = e.base
            elif isinstance(e, ir.Index) and _int_matrix(e.base.type) and not steps:
                steps.append(("r", e.index))  # a row of an integer matrix (glsl_cbuffer)
                e = e.base
            else:
                return None

    def _uniform_read(self, var: ir.Var, steps, span) -> str:
        if var.cbuffer not in self.readers:
            return self.error(f"uniform '{var.name}' is not in a known cbuffer", span)
        reader, layout, offsets = self.readers[var.cbuffer]
        member = layout.members[offsets[var.name]]
        tl: TypeLayout = member.layout
        off = Offset(member.offset)
        names = [self.var_names[var]]
        params: list[str] = []
        args: list[str] = []
        row = None
        for kind, val in steps:
            if kind == "r":
                row = val.value if isinstance(val, ir.Literal) else None
                if row is None:
                    row = "ijklmn"[len(params)] if len(params) < 6 else f"i{len(params)}"
                    params.append(row)
                    idx = self.expr(val)
                    args.append(idx if scalar_of(val.type).kind is ScalarKind.INT
                                else f"int({idx})")
                names.append("row" if isinstance(row, str) else f"row{row}")
                continue
            if kind == "m":
                st = tl.type
                fl = next(f for f in tl.fields if f.name == val)
                off = off.plus(fl.offset)
                tl = fl.layout
                names.append(self.field_names.get((st.name, val), val))
            else:
                p = "ijklmn"[len(params)] if len(params) < 6 else f"i{len(params)}"
                params.append(p)
                off = Offset(off.const, off.terms + ((p, tl.array_stride),))
                idx = self.expr(val)
                if scalar_of(val.type).kind is not ScalarKind.INT:
                    idx = f"int({idx})"
                args.append(idx)
                tl = tl.element
        key = (var.cbuffer, var.name, tuple(k if k == "i" or (k == "r" and isinstance(row, str))
                                            else row if k == "r" else v for k, v in steps))
        if key not in self.accessors:
            # `u[i].f` reads through `u_f(i)`; paths without members overload `u(...)` by
            # their number of indices.
            joined = "_".join(names)
            if len(names) > 1:
                if joined not in self._acc_names:
                    self._acc_names[joined] = self.globals.fresh(joined, report=False)
                joined = self._acc_names[joined]
            if row is None:
                ret, body = self.type_name(tl.type), reader.read(tl, off)
            else:
                ret = self.type_name(vector(tl.type.scalar.kind, tl.type.cols))
                body = reader.matrix_row(tl, off, row)
            if isinstance(tl.type, Matrix) and _int_matrix(tl.type) and row is None:
                ret = f"{self.type_name(vector(tl.type.scalar.kind, tl.type.cols))}" \
                      f"[{tl.type.rows}]"  # held as its rows (passes/int_matrices)
            plist = ", ".join(f"int {p}" for p in params)
            self.accessors[key] = (joined, f"{ret} {joined}({plist})\n{{\n"
                                   f"    return {body};\n}}\n")
        name = self.accessors[key][0]
        return f"{name}({', '.join(args)})"

    # --- locals ------------------------------------------------------------------------------

    def _local(self, v: ir.Var) -> str:
        if v not in self.var_names or v not in self.declared:
            self.var_names[v] = self.fn_namer.fresh(v.name)
            self.declared.add(v)
        return self.var_names[v]

    # --- expressions -------------------------------------------------------------------------

    def lvalue(self, e: ir.Expr) -> str:
        return self.expr(e)

    def expr(self, e: ir.Expr) -> str:
        return self._e(e)[0]

    def _p(self, e: ir.Expr, prec: int) -> str:
        """`e` as an operand of an operator of precedence `prec` (parenthesized if needed)."""
        text, p = self._e(e)
        return text if p > prec else f"({text})"

    def _e(self, e: ir.Expr) -> tuple[str, int]:
        if isinstance(e, (ir.Member, ir.Index, ir.Load)):
            path = self._uniform_path(e)
            if path is not None:
                return self._uniform_read(path[0], path[1], e.span), _ATOM
            if self.res is not None and not isinstance(e, ir.Load):
                got = self.res.element_read(e)  # sbuf[i].m, rwtex[p], buf[i]
                if got is not None:
                    return got
        if isinstance(e, ir.Literal):
            return self._literal(e)
        if isinstance(e, ir.Load):
            v = e.var
            if v.kind in (ir.VarKind.LOCAL, ir.VarKind.PARAM):
                return self._local(v), _ATOM
            return self.var_names[v], _ATOM
        if isinstance(e, ir.Member):
            st = e.base.type
            name = self.field_names.get((st.name, e.name), e.name) if isinstance(st, Struct) \
                else e.name
            return f"{self._p(e.base, _ATOM - 1)}.{name}", _ATOM
        if isinstance(e, ir.Index):
            return self._index(e)
        if isinstance(e, ir.Swizzle):
            return self._swizzle(e)
        if isinstance(e, ir.Unary):
            return self._unary(e)
        if isinstance(e, ir.Binary):
            return self._binary(e)
        if isinstance(e, ir.Select):
            return self._select(e)
        if isinstance(e, ir.Convert):
            return f"{self.type_name(e.type, e.span)}({self.expr(e.value)})", _ATOM
        if isinstance(e, ir.Splat):
            return self._splat(e)
        if isinstance(e, ir.Truncate):
            return self._truncate(e)
        if isinstance(e, ir.Construct):
            return self._construct(e)
        if isinstance(e, ir.Intrinsic):
            return self._intrinsic(e)
        raise TypeError(e)

    def _literal(self, e: ir.Literal) -> tuple[str, int]:
        t = scalar_of(e.type)
        v = e.value
        k = t.kind
        if k is ScalarKind.BOOL:
            return ("true" if v else "false"), _ATOM
        if k is ScalarKind.INT:
            return (str(int(v)), _ATOM) if v >= 0 else (str(int(v)), 15)
        if k is ScalarKind.UINT:
            return f"{int(v) & 0xFFFFFFFF}u", _ATOM
        v = float(v)
        if k is ScalarKind.DOUBLE:
            if math.isnan(v) or math.isinf(v):
                bits = _struct.unpack("<Q", _struct.pack("<d", v))[0]
                return (f"packDouble2x32(uvec2({bits & 0xFFFFFFFF}u, {bits >> 32}u))", _ATOM)
            return _float_text(v) + "lf", (_ATOM if v >= 0 else 15)
        if math.isnan(v) or math.isinf(v):
            bits = _struct.unpack("<I", _struct.pack("<f", v))[0]
            return f"uintBitsToFloat(0x{bits:08x}u)", _ATOM
        # float32-round so the text is the float the HLSL literal denotes.
        f32 = _struct.unpack("<f", _struct.pack("<f", v))[0] if abs(v) < 3.4e38 else v
        return _float_text(f32, single=True), (_ATOM if f32 >= 0 else 15)

    def _index(self, e: ir.Index) -> tuple[str, int]:
        bt = e.base.type
        base = self._p(e.base, _ATOM - 1)
        idx_e = e.index
        if isinstance(bt, Matrix) and is_flat_matrix(bt):
            if bt.rows == 1:
                return self._e(e.base)  # the only row
            if isinstance(idx_e, ir.Literal):
                return f"{base}.{_COMP[int(idx_e.value)]}", _ATOM
            return f"{base}[{self.expr(idx_e)}]", _ATOM
        if isinstance(bt, Vector) and bt.size == 1:
            return self._e(e.base)
        if isinstance(bt, Vector) and isinstance(idx_e, ir.Literal) and 0 <= idx_e.value < 4:
            return f"{base}.{_COMP[int(idx_e.value)]}", _ATOM
        return f"{base}[{self.expr(idx_e)}]", _ATOM

    def _swizzle(self, e: ir.Swizzle) -> tuple[str, int]:
        bt = e.base.type
        n = len(e.components)
        if isinstance(bt, Scalar) or (isinstance(bt, Vector) and bt.size == 1):
            if n == 1:
                return self._e(e.base)
            return f"{self.type_name(e.type)}({self.expr(e.base)})", _ATOM
        comps = "".join(_COMP[c] for c in e.components)
        return f"{self._p(e.base, _ATOM - 1)}.{comps}", _ATOM

    def _unary(self, e: ir.Unary) -> tuple[str, int]:
        if e.op == "!" and isinstance(e.type, Vector) and e.type.size > 1:
            return f"not({self.expr(e.operand)})", _ATOM
        operand = self._p(e.operand, 14)
        if operand[:1] in ("-", "+") and e.op in ("-", "+"):
            operand = f"({operand})"  # `--x` would be a decrement: -(-x)
        return f"{e.op}{operand}", 15

    def _binary(self, e: ir.Binary) -> tuple[str, int]:
        op = e.op
        lt = e.lhs.type
        kind = scalar_of(lt).kind
        vec = isinstance(lt, Vector) and lt.size > 1 or is_flat_matrix(lt) and lt.rows * lt.cols > 1
        mat = isinstance(lt, Matrix) and not is_flat_matrix(lt)
        a, b = e.lhs, e.rhs
        if op in _VEC_CMP:
            if mat:
                return self.error("comparison of matrices (a bool matrix) has no GLSL "
                                  "equivalent", e.span), _ATOM
            if vec:
                return f"{_VEC_CMP[op]}({self.expr(a)}, {self.expr(b)})", _ATOM
        if op in ("&&", "||") and vec:
            return self._help("hlsl_and" if op == "&&" else "hlsl_or", [a, b], e.type), _ATOM
        if kind is ScalarKind.BOOL and op in ("&", "|", "^"):
            if vec:
                name = {"&": "hlsl_and", "|": "hlsl_or"}.get(op)
                if name:
                    return self._help(name, [a, b], e.type), _ATOM
                return f"notEqual({self.expr(a)}, {self.expr(b)})", _ATOM
            op = {"&": "&&", "|": "||", "^": "!="}[op]
        if op == "*" and mat:
            return f"matrixCompMult({self.expr(a)}, {self.expr(b)})", _ATOM
        if op in ("/", "%", "<<", ">>") and (kind.is_integer or op == "%"):
            # passes.legalize turns these D3D ops into primitives (GLSL declares none native).
            return self.error(f"'{op}' on '{lt}' was not legalized for GLSL", e.span), _ATOM
        prec = _PREC[op]
        # Left-associative: the right operand needs parentheses at equal precedence.
        return f"{self._p(a, prec - 1)} {op} {self._p(b, prec)}", prec

    def _select(self, e: ir.Select) -> tuple[str, int]:
        ct = e.cond.type
        if isinstance(ct, Vector) and ct.size > 1:
            if scalar_of(e.type).kind.is_float:
                return (f"mix({self.expr(e.false)}, {self.expr(e.true)}, {self.expr(e.cond)})",
                        _ATOM)
            return self._help("hlsl_select", [e.cond, e.true, e.false], e.type), _ATOM
        if isinstance(ct, Matrix):
            return self.error("a bool-matrix condition has no GLSL equivalent", e.span), _ATOM
        return (f"{self._p(e.cond, 3)} ? {self._p(e.true, 3)} : {self._p(e.false, 2)}", 3)

    def _splat(self, e: ir.Splat) -> tuple[str, int]:
        t = e.type
        g = self.type_name(t, e.span)
        x = self.expr(e.value)
        if isinstance(t, Matrix) and not is_flat_matrix(t):
            # matN(x) would be a diagonal matrix: give every column explicitly.
            col = self.type_name(Vector(t.scalar, t.cols))
            return f"{g}({', '.join([f'{col}({x})'] * t.rows)})", _ATOM
        if g == _SCALAR[scalar_of(t).kind]:
            return self._e(e.value)
        return f"{g}({x})", _ATOM

    def _elem(self, text: str, t: Matrix, r: int, c: int) -> str:
        """Component M[r][c] of a matrix whose GLSL value is `text` (an atom)."""
        if not is_flat_matrix(t):
            return f"{text}[{r}][{c}]"
        n = t.rows * t.cols
        if n == 1:
            return text
        return f"{text}.{_COMP[r * t.cols + c]}"

    def _truncate(self, e: ir.Truncate) -> tuple[str, int]:
        src, dst = e.value.type, e.type
        if isinstance(src, Matrix):
            if not is_flat_matrix(src) and not is_flat_matrix(dst):
                return f"{self.type_name(dst)}({self.expr(e.value)})", _ATOM
            # Through a helper so the source is evaluated once.
            sg, dg = self.type_name(src), self.type_name(dst)
            comps = [self._elem("m", src, r, c) for r in range(dst.rows) for c in range(dst.cols)]
            body = f"return {dg}({', '.join(comps)});" if len(comps) > 1 else \
                f"return {comps[0]};"
            name = self.helpers.define(f"hlsl_truncate_{dst.rows}x{dst.cols}", dg, [(sg, "m")],
                                       body)
            return f"{name}({self.expr(e.value)})", _ATOM
        n = dst.size if isinstance(dst, Vector) else 1
        if isinstance(src, Vector) and src.size == 1:
            return self._e(e.value)
        return f"{self._p(e.value, _ATOM - 1)}.{_COMP[:n]}", _ATOM

    def _construct(self, e: ir.Construct) -> tuple[str, int]:
        t = e.type
        g = self.type_name(t, e.span)
        if isinstance(t, (Struct, Array)):
            if isinstance(t, Struct) and not t.fields:  # GLSL's stand-in member (glsl.py)
                return f"{g}(0)", _ATOM
            return f"{g}({', '.join(self.expr(a) for a in e.args)})", _ATOM
        parts: list[str] = []
        any_mat = any(isinstance(a.type, Matrix) and not is_flat_matrix(a.type) for a in e.args)
        for a in e.args:
            at = a.type
            if isinstance(at, Matrix) and (any_mat and isinstance(t, Matrix)
                                           and not is_flat_matrix(t)) and (
                    len(e.args) > 1 or (at.rows, at.cols) != (t.rows, t.cols)):
                # GLSL takes a matrix argument only alone (and then as a block copy): list
                # its components instead, row by row.
                x = self._p(a, _ATOM - 1)
                parts += [self._elem(x, at, r, c) for r in range(at.rows) for c in range(at.cols)]
            else:
                parts.append(self.expr(a))
        if g == _SCALAR[scalar_of(t).kind] and len(parts) == 1:
            return parts[0], _ATOM
        return f"{g}({', '.join(parts)})", _ATOM

    # --- intrinsics --------------------------------------------------------------------------

    def _help(self, name: str, args: list[ir.Expr], result: Type) -> str:
        gl = [self.type_name(a.type) for a in args]
        define_for(self.helpers, name, gl, [a.type for a in args], self.type_name(result),
                   result, self.type_name)
        return f"{name}({', '.join(self.expr(a) for a in args)})"

    def _intrinsic(self, e: ir.Intrinsic) -> tuple[str, int]:
        name = e.name
        args = e.args
        if name in RESOURCE_METHODS:
            return self.res.intrinsic(e)
        if name in _DERIVATIVES:
            self._derivative(e)
        spelling = native_spelling(name, *(a.type for a in args))
        if spelling is None:
            return self.error(f"intrinsic '{name}' was not legalized for GLSL", e.span), _ATOM
        if name == "mul":
            return self._mul(e)
        if spelling in _INFIX:
            prec = _PREC[spelling]
            return f"{self._p(args[0], prec - 1)} {spelling} {self._p(args[1], prec)}", prec
        if spelling == "()":  # a conversion primitive: the constructor of the result type
            return f"{self.type_name(e.type, e.span)}({self.expr(args[0])})", _ATOM
        flat = is_flat_matrix(args[0].type) or (
            isinstance(args[0].type, Vector) and args[0].type.size == 1) or \
            isinstance(args[0].type, Scalar)
        if name in ("transpose", "determinant") and is_flat_matrix(args[0].type):
            return self._e(args[0])  # a 1xN matrix is held as its vector of components
        if name in ("all", "any") and flat:
            return self._e(args[0])  # a bool scalar is its own all/any
        mats = [a for a in args if isinstance(a.type, Matrix) and not is_flat_matrix(a.type)]
        template = f"{spelling}({', '.join(f'{{{i}}}' for i in range(len(args)))})"
        if mats and name not in ("determinant", "transpose"):  # component-wise on matrices
            return self._matrix_columns(e, template), _ATOM
        return template.format(*(self.expr(a) for a in args)), _ATOM


    def _derivative(self, e: ir.Intrinsic) -> None:
        if self.m.stage != "ps" and self.main is not None:
            self.error(f"'{e.name}' needs a pixel shader's 2x2 quads (the GL compute eval "
                       "wrapper has no derivatives)", e.span)
        if ("coarse" in e.name or "fine" in e.name) and self.version < 450:
            ext = "#extension GL_ARB_derivative_control : require"
            if ext not in self.extensions:
                self.extensions.append(ext)

    def _matrix_columns(self, e: ir.Intrinsic, template: str) -> str:
        """A component-wise intrinsic on matrices: GLSL built-ins take vectors, so apply it
        column by column in a helper."""
        t = e.args[0].type
        assert isinstance(t, Matrix)
        gl = self.type_name(t)
        params = [(self.type_name(a.type), f"a{i}") for i, a in enumerate(e.args)]
        rt = e.type
        cols = []
        for c in range(t.rows):
            texts = [f"a{i}[{c}]" if isinstance(a.type, Matrix) else f"a{i}"
                     for i, a in enumerate(e.args)]
            cols.append(template.format(*texts))
        fn = template.split("(", 1)[0]
        hname = fn if fn.startswith("hlsl_") else f"hlsl_{fn}"
        name = self.helpers.define(hname, gl if isinstance(rt, Matrix) else self.type_name(rt),
                                   params, f"return {self.type_name(rt)}({', '.join(cols)});")
        return f"{name}({', '.join(self.expr(a) for a in e.args)})"

    def _mul(self, e: ir.Intrinsic) -> tuple[str, int]:
        # Only full products reach here (`mul.mat`: no dimension of 1; the table expands the
        # rest into dot products).  GLSL holds every HLSL matrix transposed, and
        # (A B)^T = B^T A^T, so mul(a, b) is b * a, a vector acting as a row on the left and
        # as a column on the right alike.
        a, b = e.args
        return f"{self._p(b, 13)} * {self._p(a, 14)}", 14


def _float_text(v: float, single: bool = False) -> str:
    if single:
        # Shortest text that reads back as this float32.
        v = _struct.unpack("<f", _struct.pack("<f", v))[0]
        for digits in range(6, 18):
            text = f"{v:.{digits}g}"
            if _struct.unpack("<f", _struct.pack("<f", float(text)))[0] == v:
                break
    else:
        text = repr(v)
    if "e" in text or "E" in text:
        mant, _, exp = text.partition("e")
        if "." not in mant:
            mant += ".0"
        return f"{mant}e{exp}"
    if "." not in text and "inf" not in text and "nan" not in text:
        text += ".0"
    return text


_SCALAR = {
    ScalarKind.BOOL: "bool", ScalarKind.INT: "int", ScalarKind.UINT: "uint",
    ScalarKind.HALF: "float", ScalarKind.FLOAT: "float", ScalarKind.DOUBLE: "double",
}
_VPREFIX = {
    ScalarKind.BOOL: "b", ScalarKind.INT: "i", ScalarKind.UINT: "u",
    ScalarKind.HALF: "", ScalarKind.FLOAT: "", ScalarKind.DOUBLE: "d",
}
