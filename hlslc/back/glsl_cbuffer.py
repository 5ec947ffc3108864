"""GLSL cbuffer access: read exactly the bytes the HLSL (d3d) layout names.

Stage: part of the GLSL backend.  std140 cannot express FXC/DXC packing (a float after a
float3 array element, the unpadded tail of a matrix, ...), so every cbuffer becomes a uniform
block holding an array of `uvec4` -- in std140 a uvec4 array has a 16-byte stride, exactly
D3D's registers -- and every member the shader reads gets an accessor function that decodes
its bytes:

    layout(std140, binding = 2) uniform cbPass_block { uvec4 cbPass_regs[51]; };
    vec3 gEyePosW() { return uintBitsToFloat(cbPass_regs[24].xyz); }
    vec3 gLights_Strength(int i) { return uintBitsToFloat(cbPass_regs[27 + 3 * i].xyz); }

Invariants: offsets and strides come from `hlslc.layout` only (never recomputed here); an
access path `u[i].f[j].g` (members and array indices from a uniform) becomes one accessor
with one int parameter per index, so only the fields the shader uses are read; a path that
ends at a struct or array builds the value from its leaves.  Dynamic indices add multiples of
the array stride, which d3d makes a multiple of 16, so the component within a register is
always a constant -- except for a dynamically indexed row of a column_major integer matrix
(`gM[i]`, which GLSL has no matrix type to index), read as `regs[k][i]` word by word.
Integer and bool matrices (2 rows and columns or more) read as arrays of their rows, the
form `passes/int_matrices` holds them in.
"""

from __future__ import annotations

from hlslc.ir.types import Array, Matrix, Scalar, ScalarKind, Struct, Type, Vector, vector
from hlslc.layout import BufferLayout, TypeLayout
from hlslc.record import Record

_COMP = "xyzw"


class Offset(Record):
    """A byte offset: a constant plus (parameter name, stride in bytes) terms."""

    const: int
    terms: tuple[tuple[str, int], ...] = ()

    def plus(self, n: int) -> Offset:
        return Offset(self.const + n, self.terms)

    def register(self) -> str:
        reg = self.const // 16
        parts = [str(reg)] if reg or not self.terms else []
        for name, stride in self.terms:
            assert stride % 16 == 0, stride
            k = stride // 16
            parts.append(name if k == 1 else f"{k} * {name}")
        return " + ".join(parts)

    @property
    def component(self) -> int:
        return (self.const % 16) // 4


class CBufferReader:
    """Builds GLSL read expressions for values at an offset of one cbuffer."""

    def __init__(self, layout: BufferLayout, regs: str, type_name, struct_name):
        self.layout = layout
        self.regs = regs  # GLSL name of the uvec4 array
        self.type_name = type_name  # IR type -> GLSL type text
        self.struct_name = struct_name  # IR struct -> GLSL name

    def words(self, off: Offset, count: int) -> str:
        """`count` consecutive 32-bit words starting at `off`, as uint or uvecN."""
        comp = off.component
        assert comp + count <= 4, (off, count)
        return f"{self.regs}[{off.register()}].{_COMP[comp:comp + count]}"

    def read(self, tl: TypeLayout, off: Offset) -> str:
        t = tl.type
        if isinstance(t, Scalar):
            return self._scalar(t.kind, off, 1)
        if isinstance(t, Vector):
            return self._scalar(t.scalar.kind, off, t.size)
        if isinstance(t, Matrix):
            return self._matrix(tl, off)
        if isinstance(t, Array):
            items = ", ".join(self.read(tl.element, off.plus(k * tl.array_stride))
                              for k in range(t.length))
            return f"{self.type_name(t)}({items})"
        if isinstance(t, Struct):
            items = ", ".join(self.read(f.layout, off.plus(f.offset)) for f in tl.fields)
            return f"{self.struct_name(t)}({items})"
        raise TypeError(f"cannot read {t} from a cbuffer")

    def _scalar(self, kind: ScalarKind, off: Offset, n: int) -> str:
        if kind is ScalarKind.DOUBLE:
            parts = []
            for k in range(n):
                o = off.plus(8 * k)
                parts.append(f"packDouble2x32({self.words(o, 2)})")
            return parts[0] if n == 1 else f"dvec{n}({', '.join(parts)})"
        w = self.words(off, n)
        if kind in (ScalarKind.FLOAT, ScalarKind.HALF):
            return f"uintBitsToFloat({w})"
        if kind is ScalarKind.INT:
            return f"int({w})" if n == 1 else f"ivec{n}({w})"
        if kind is ScalarKind.UINT:
            return w
        # bool: D3D stores 0 or 1 in 32 bits; any non-zero word is true.
        return f"({w} != 0u)" if n == 1 else f"notEqual({w}, uvec{n}(0u))"

    def _matrix(self, tl: TypeLayout, off: Offset) -> str:
        t: Matrix = tl.type  # type: ignore[assignment]
        kind = t.scalar.kind
        rows_stored = tl.major == "row"
        count, comps = (t.rows, t.cols) if rows_stored else (t.cols, t.rows)
        vecs = [self._scalar(kind, off.plus(i * tl.matrix_stride), comps) for i in range(count)]
        if t.rows >= 2 and t.cols >= 2 and not kind.is_float:
            # GLSL has no integer matrices: the value is held as an array of its rows
            # (passes/int_matrices), each row read from the registers the packing names.
            rows = [self.matrix_row(tl, off, r) for r in range(t.rows)]
            return f"{self._row_type(t)}[{t.rows}]({', '.join(rows)})"
        gl = self.type_name(t)
        if t.rows >= 2 and t.cols >= 2:
            # GLSL holds the HLSL matrix transposed: its columns are the HLSL rows.
            if rows_stored:
                return f"{gl}({', '.join(vecs)})"
            prefix = "d" if kind is ScalarKind.DOUBLE else ""
            native = f"{prefix}mat{t.cols}x{t.rows}({', '.join(vecs)})"
            return f"transpose({native})"
        # A matrix with one row or column is a GLSL vector of its components, row by row;
        # either packing stores them in that same order, one vector or one per register.
        return vecs[0] if count == 1 else f"{gl}({', '.join(vecs)})"

    def matrix_row(self, tl: TypeLayout, off: Offset, r: int | str) -> str:
        """Row `r` (a constant, or the name of an int parameter) of an integer or bool
        matrix: one register read when rows are stored (row_major), else one word of each
        column register (column_major), the word picked by `r` within the register."""
        t: Matrix = tl.type  # type: ignore[assignment]
        kind = t.scalar.kind
        stride = tl.matrix_stride
        if tl.major == "row":
            at = off.plus(r * stride) if isinstance(r, int) else \
                Offset(off.const, off.terms + ((r, stride),))
            return self._scalar(kind, at, t.cols)
        words = []
        for c in range(t.cols):
            col = off.plus(c * stride)
            if isinstance(r, int):
                words.append(self._scalar(kind, col.plus(4 * r), 1))
                continue
            comp = f"{r}" if col.component == 0 else f"{col.component} + {r}"
            words.append(_decode(kind, f"{self.regs}[{col.register()}][{comp}]"))
        return words[0] if t.cols == 1 else f"{self._row_type(t)}({', '.join(words)})"

    def _row_type(self, t: Matrix) -> str:
        return self.type_name(vector(t.scalar.kind, t.cols))


def _decode(kind: ScalarKind, word: str) -> str:
    """One 32-bit uint word as a value of `kind` (int, uint or bool)."""
    if kind is ScalarKind.INT:
        return f"int({word})"
    if kind is ScalarKind.UINT:
        return word
    return f"({word} != 0u)"


def path_type(tl: TypeLayout) -> Type:
    return tl.type
