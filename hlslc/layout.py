"""cbuffer layout: one table, keyed by type, that reflection, the packer and the GLSL writer read.

Stage: a side table computed from IR types (after lowering); nothing here changes the IR.

Rule sets (`RULES`):

* ``d3d`` -- the FXC/DXC constant-buffer rules.  Sources: Microsoft, "Packing rules for constant
  variables" (learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules);
  DXC's FXC-compatible cbuffer layout (the `// Offset: N Size: M` listings in
  tools/clang/test/CodeGenSPIRV/vk.layout.cbuffer.fxc*.hlsl, and DXC issues #1202, #1647);
  LLVM wg-hlsl proposal 0034 "Explicit Padding in Structs and CBuffer Arrays".
  1. Data lives in 16-byte registers (c0, c1, ...).  A scalar or vector starts at a multiple of
     its component size (4; 8 for double) and never straddles a register: if it would, it moves
     to the next register.  A vector wider than a register (double3/double4) starts one.
  2. Arrays, structs and matrices start a register; so does every array element (the array
     stride is the element size rounded up to 16).
  3. Nothing pads the *end* of an array, struct or matrix: its size is the end of its last
     component, so the next member may use the tail (`float a[3]` is 36 bytes, and a float
     after it lands at 36; `struct {int v;} s; int j;` puts j at 20, proposal 0034's cb1).
     The Microsoft page's "each structure forces the next variable to start on the next
     four-component vector" disagrees; FXC and DXC do as described here.
  4. A column_major RxC matrix is C column vectors of R components, a row_major one R row
     vectors of C components; each vector starts a register (matrix stride 16, or 32 for
     double vectors wider than 16 bytes), the last one is not padded.
  5. bool, int, uint, float and half are 4 bytes (no 16-bit types), double 8.
  6. packoffset(cN.comp) places a member at 16*N + 4*comp; it must respect rules 1 and 2
     (alignment and straddling), may not overlap another member's [offset, offset + size)
     range, and a cbuffer uses packoffset on all of its members or on none.

* ``std140`` / ``std430`` -- OpenGL 4.30 §7.6.2.2 ("Standard Uniform Block Layout").  A member
  starts at a multiple of its base alignment (scalar N; vec2 2N; vec3/vec4 4N; std140 rounds
  array-element and struct alignments up to 16, std430 does not).  GL arrays and structs own
  their trailing padding, so here `size` is the padded size (stride * length for arrays,
  rounded up to the alignment for structs).  packoffset has no GL meaning and is ignored: these
  layouts show what a naive port of the same declarations gets.

Invariants of the table: every `TypeLayout` is immutable and depends only on (type, major,
rules); `FieldLayout.offset` is relative to the enclosing struct or cbuffer; `BufferLayout`
members are in declaration order (offsets need not increase when packoffset reorders them).
"""

from __future__ import annotations

from functools import lru_cache

from hlslc.diagnostics import CompileError, Diagnostics
from hlslc.ir import nodes as ir
from hlslc.ir.types import Array, Matrix, Scalar, ScalarKind, Struct, Type, Vector, array_base
from hlslc.record import Record

TYPE_CHECKING = False  # (not typing's: `hlslc compile` never imports typing)
if TYPE_CHECKING:
    from collections.abc import Iterator, Mapping
    from typing import Any

    import numpy as np

RULES = ("d3d", "std140", "std430")
REGISTER = 16


class TypeLayout(Record):
    """The layout of one type under one rule set.

    `size` is the unpadded size in d3d (`float a[3]`: 36, column_major `float3x3`: 44) and the
    GL size (trailing padding included) in std140/std430.  `align` is the base alignment: in
    d3d 4 or 8 (the component size) for scalars and vectors, which additionally must not
    straddle a register, and 16 for arrays, structs and matrices, which start a register.
    """

    type: Type
    size: int
    align: int
    major: str | None = None  # matrices (and arrays of them): 'row' | 'column'
    matrix_stride: int | None = None  # bytes between the vectors a matrix is stored as
    element: TypeLayout | None = None  # arrays: the element layout
    array_stride: int | None = None  # arrays: bytes between elements
    fields: tuple[FieldLayout, ...] = ()  # structs

    @property
    def starts_register(self) -> bool:
        """d3d: arrays, structs and matrices always start a 16-byte register."""
        return isinstance(self.type, (Array, Struct, Matrix))


class FieldLayout(Record):
    """A member placed at `offset` bytes from the start of its struct or cbuffer."""

    name: str
    offset: int
    layout: TypeLayout


class BufferLayout(Record):
    """A whole cbuffer: members in declaration order, `size` the end of the furthest member,
    `padded_size` that rounded up to a register (what a D3D app allocates)."""

    name: str
    register: int | None
    size: int
    padded_size: int
    members: tuple[FieldLayout, ...]
    rules: str


class LayoutError(ValueError):
    """A type that cannot live in a cbuffer (no span here; `layout_cbuffer` adds one)."""


def _round_up(n: int, m: int) -> int:
    return (n + m - 1) // m * m


def scalar_size(kind: ScalarKind) -> int:
    return 8 if kind is ScalarKind.DOUBLE else 4


# --- per-type layouts -------------------------------------------------------------------------


def layout_type(t: Type, major: str | None, rules: str = "d3d") -> TypeLayout:
    """The layout of `t`; `major` ('row'/'column', None = column) applies to matrices and to
    the matrix elements of arrays.  Struct fields carry their own `Field.major`."""
    if rules not in RULES:
        raise ValueError(f"unknown layout rules '{rules}' (expected one of {', '.join(RULES)})")
    return _layout(t, major or "column", rules)


@lru_cache(maxsize=4096)
def _layout(t: Type, major: str, rules: str) -> TypeLayout:
    if isinstance(t, Scalar):
        n = scalar_size(t.kind)
        return TypeLayout(t, n, n)
    if isinstance(t, Vector):
        n = scalar_size(t.scalar.kind)
        if rules == "d3d":
            return TypeLayout(t, n * t.size, n)
        return TypeLayout(t, n * t.size, n * (2 if t.size == 2 else 1 if t.size == 1 else 4))
    if isinstance(t, Matrix):
        return _matrix(t, major, rules)
    if isinstance(t, Array):
        return _array(t, major, rules)
    if isinstance(t, Struct):
        return _struct_layout(t, major, rules)
    raise LayoutError(f"type '{t}' cannot be stored in a cbuffer")


def _matrix(t: Matrix, major: str, rules: str) -> TypeLayout:
    n = scalar_size(t.scalar.kind)
    # A column_major RxC matrix is C vectors of R components; row_major is R vectors of C.
    count, comps = (t.cols, t.rows) if major == "column" else (t.rows, t.cols)
    vec_bytes = n * comps
    if rules == "d3d":
        stride = _round_up(vec_bytes, REGISTER)
        return TypeLayout(t, (count - 1) * stride + vec_bytes, REGISTER, major, stride)
    # GL: a matrix is an array of its column (or row) vectors (rules 5 and 7).
    vec_align = n * (2 if comps == 2 else 1 if comps == 1 else 4)
    stride = _round_up(vec_align, REGISTER) if rules == "std140" else vec_align
    return TypeLayout(t, count * stride, stride, major, stride)


def _array(t: Array, major: str, rules: str) -> TypeLayout:
    if t.length < 1:
        raise LayoutError(f"array '{t}' must have at least one element")
    elem = _layout(t.element, major, rules)
    mat_major = elem.major
    if rules == "d3d":
        stride = _round_up(elem.size, REGISTER)
        return TypeLayout(t, (t.length - 1) * stride + elem.size, REGISTER, mat_major,
                          elem.matrix_stride, elem, stride)
    align = _round_up(elem.align, REGISTER) if rules == "std140" else elem.align
    stride = _round_up(elem.size, align)
    return TypeLayout(t, t.length * stride, align, mat_major, elem.matrix_stride, elem, stride)


def _struct_layout(t: Struct, default_major: str, rules: str) -> TypeLayout:
    if not t.fields:
        raise LayoutError(f"struct '{t.name}' has no members")
    placed: list[FieldLayout] = []
    end = 0
    max_align = 1
    for f in t.fields:
        try:
            fl = _layout(f.type, f.major or default_major, rules)
        except LayoutError as exc:
            raise LayoutError(f"{exc} (member '{f.name}' of struct '{t.name}')") from None
        off = place(end, fl, rules)
        placed.append(FieldLayout(f.name, off, fl))
        end = off + fl.size
        max_align = max(max_align, fl.align)
    if rules == "d3d":
        return TypeLayout(t, end, REGISTER, fields=tuple(placed))
    align = _round_up(max_align, REGISTER) if rules == "std140" else max_align
    return TypeLayout(t, _round_up(end, align), align, fields=tuple(placed))


def place(end: int, fl: TypeLayout, rules: str) -> int:
    """The offset the next member of layout `fl` gets when the previous one ended at `end`."""
    if rules != "d3d":
        return _round_up(end, fl.align)
    if fl.starts_register:
        return _round_up(end, REGISTER)
    off = _round_up(end, fl.align)
    if off % REGISTER + fl.size > REGISTER:  # would straddle: bounce to the next register
        off = _round_up(off, REGISTER)
    return off


# --- cbuffers ---------------------------------------------------------------------------------

_COMPONENTS = "xyzw"


def layout_cbuffer(
    cb: ir.CBuffer,
    rules: str = "d3d",
    diags: Diagnostics | None = None,
    *,
    default_major: str = "column",
) -> BufferLayout:
    """Lay out a cbuffer's members under `rules`, honouring `Var.major` and (d3d only)
    `Var.packoffset`.  Bad declarations are reported into `diags` (spans of the members);
    `CompileError` is raised if any were found."""
    if rules not in RULES:
        raise ValueError(f"unknown layout rules '{rules}' (expected one of {', '.join(RULES)})")
    diags = diags if diags is not None else Diagnostics()
    errors_before = diags.error_count
    layouts: list[TypeLayout | None] = []
    for v in cb.members:
        try:
            layouts.append(_layout(v.type, v.major or default_major, rules))
        except LayoutError as exc:
            diags.error(f"cbuffer '{cb.name}' member '{v.name}': {exc}", v.span or cb.span)
            layouts.append(None)
    packed = [v for v in cb.members if v.packoffset is not None]
    use_packoffset = rules == "d3d" and bool(packed)
    if use_packoffset and len(packed) != len(cb.members):
        first_plain = next(v for v in cb.members if v.packoffset is None)
        diags.error(
            f"cannot mix packoffset elements with nonpackoffset elements in cbuffer "
            f"'{cb.name}': member '{first_plain.name}' has no packoffset",
            first_plain.span or cb.span,
            labels=_label(packed[0], "packoffset used here"),
        )
    members: list[FieldLayout] = []
    end = 0
    taken: list[tuple[int, int, ir.Var]] = []
    for v, fl in zip(cb.members, layouts, strict=True):
        if fl is None:
            continue
        if use_packoffset and v.packoffset is not None:
            off = _check_packoffset(cb, v, fl, taken, diags)
        else:
            off = place(end, fl, rules)
        members.append(FieldLayout(v.name, off, fl))
        end = max(end, off + fl.size)
    if diags.error_count > errors_before:
        raise CompileError(diags.items)
    padded = _round_up(end, REGISTER)
    return BufferLayout(cb.name, cb.register, end, padded, tuple(members), rules)


def _label(v: ir.Var, message: str):
    from hlslc.diagnostics import Label

    return (Label(v.span, message),) if v.span is not None else ()


def _check_packoffset(cb, v: ir.Var, fl: TypeLayout, taken: list, diags: Diagnostics) -> int:
    reg, comp = v.packoffset
    off = reg * REGISTER + comp * 4
    where = f"packoffset(c{reg}.{_COMPONENTS[comp] if 0 <= comp < 4 else comp})"
    span = v.span or cb.span
    if not 0 <= comp < 4 or reg < 0:
        diags.error(f"member '{v.name}': invalid {where}", span)
    elif fl.starts_register and comp != 0:
        kind = "an array" if isinstance(fl.type, Array) else (
            "a struct" if isinstance(fl.type, Struct) else "a matrix")
        diags.error(f"member '{v.name}' is {kind} and must start a register: {where} is "
                    f"not valid (use c{reg}.x)", span)
    elif off % fl.align:
        diags.error(f"member '{v.name}' of type '{v.type}' needs {fl.align}-byte alignment: "
                    f"{where} is misaligned", span)
    elif not fl.starts_register and fl.size <= REGISTER and off % REGISTER + fl.size > REGISTER:
        diags.error(f"member '{v.name}' of type '{v.type}' at {where} would straddle a "
                    f"16-byte register boundary", span)
    elif not fl.starts_register and fl.size > REGISTER and comp != 0:
        diags.error(f"member '{v.name}' of type '{v.type}' is wider than a register and must "
                    f"start one: {where} is not valid", span)
    else:
        for start, stop, other in taken:
            if off < stop and start < off + fl.size:
                diags.error(
                    f"packoffset of member '{v.name}' (bytes {off}..{off + fl.size - 1}) "
                    f"overlaps member '{other.name}' (bytes {start}..{stop - 1})",
                    span, labels=_label(other, f"'{other.name}' declared here"))
                break
    taken.append((off, off + fl.size, v))
    return off


def layout_module(module: ir.Module, rules: str = "d3d",
                  diags: Diagnostics | None = None) -> list[BufferLayout]:
    """Every cbuffer of a module, in declaration order."""
    return [layout_cbuffer(cb, rules, diags, default_major=module.default_major)
            for cb in module.cbuffers]


# --- walking a layout -------------------------------------------------------------------------


class Leaf(Record):
    """One scalar or vector stored contiguously: a vector, a matrix row/column, a scalar."""

    path: str
    offset: int  # absolute
    kind: ScalarKind
    count: int  # components

    @property
    def size(self) -> int:
        return self.count * scalar_size(self.kind)


def leaves(fl: TypeLayout, offset: int, path: str) -> Iterator[Leaf]:
    """Every contiguous scalar/vector run of a value of layout `fl` placed at `offset`."""
    t = fl.type
    if isinstance(t, Scalar):
        yield Leaf(path, offset, t.kind, 1)
    elif isinstance(t, Vector):
        yield Leaf(path, offset, t.scalar.kind, t.size)
    elif isinstance(t, Matrix):
        count, comps = (t.cols, t.rows) if fl.major == "column" else (t.rows, t.cols)
        tag = "col" if fl.major == "column" else "row"
        for i in range(count):
            yield Leaf(f"{path}.{tag}{i}", offset + i * fl.matrix_stride, t.scalar.kind, comps)
    elif isinstance(t, Array):
        for i in range(t.length):
            yield from leaves(fl.element, offset + i * fl.array_stride, f"{path}[{i}]")
    elif isinstance(t, Struct):
        for f in fl.fields:
            yield from leaves(f.layout, offset + f.offset, f"{path}.{f.name}")


def buffer_leaves(layout: BufferLayout) -> Iterator[Leaf]:
    for m in layout.members:
        yield from leaves(m.layout, m.offset, m.name)


def data_mask(layout: BufferLayout) -> np.ndarray:
    """Bool per byte of the padded buffer: True where some member's data lives."""
    import numpy as np

    mask = np.zeros(layout.padded_size, dtype=bool)
    for leaf in buffer_leaves(layout):
        mask[leaf.offset:leaf.offset + leaf.size] = True
    return mask


def differences(cb: ir.CBuffer, *, default_major: str = "column",
                other: str = "std140") -> list[tuple[str, int, int]]:
    """Members whose bytes sit elsewhere in d3d than in `other` (std140): one entry per
    top-level member, (path of the first differing scalar/vector, d3d offset, other offset).
    packoffset is ignored on both sides, so this is about the declarations themselves."""
    plain = ir.CBuffer(cb.name, cb.register,
                       tuple(_without_packoffset(v) for v in cb.members), cb.span)
    a = layout_cbuffer(plain, "d3d", default_major=default_major)
    b = layout_cbuffer(plain, other, default_major=default_major)
    out: list[tuple[str, int, int]] = []
    for ma, mb in zip(a.members, b.members, strict=True):
        for la, lb in zip(leaves(ma.layout, ma.offset, ma.name),
                          leaves(mb.layout, mb.offset, mb.name), strict=True):
            if la.offset != lb.offset:
                out.append((la.path, la.offset, lb.offset))
                break
    return out


def _without_packoffset(v: ir.Var) -> ir.Var:
    if v.packoffset is None:
        return v
    return ir.Var(v.name, v.type, v.kind, v.const, v.major, v.semantic, v.cbuffer, None, v.span)


# --- packing ----------------------------------------------------------------------------------
#
# Values are NumPy arrays, but the table above is all `hlslc compile` needs, and importing
# NumPy would cost that command 55-95 ms (three times the rest of its start-up): NumPy is
# imported by the packing functions themselves (after the first time, a dictionary lookup).

_DTYPES = {  # storage dtype of each scalar kind (little-endian, as D3D buffers are)
    ScalarKind.BOOL: "<u4",
    ScalarKind.INT: "<i4",
    ScalarKind.UINT: "<u4",
    ScalarKind.HALF: "<f4",
    ScalarKind.FLOAT: "<f4",
    ScalarKind.DOUBLE: "<f8",
}


def pack_cbuffer(layout: BufferLayout, values: Mapping[str, Any], *, poison: int = 0xCD,
                 partial: bool = False) -> bytes:
    """The exact bytes (`padded_size` of them) of a cbuffer holding `values`.

    `values` follows `hlslc.values.normalize_values` (keys like 'gLights[2].Position', whole
    arrays, nested dicts/lists; matrices in HLSL math order M[r][c]).  Padding bytes are
    `poison`.  Missing, extra or ill-shaped values raise ValueError (unless `partial`).
    """
    from hlslc.values import normalize_values

    if not 0 <= poison <= 255:
        raise ValueError(f"poison must be a byte value 0..255, not {poison}")
    canon = normalize_values([(m.name, m.layout.type) for m in layout.members], values,
                             what=f"cbuffer '{layout.name}' member", partial=partial)
    buf = bytearray([poison]) * layout.padded_size
    for m in layout.members:
        _write(buf, m.layout, m.offset, canon[m.name])
    return bytes(buf)


def _write(buf: bytearray, fl: TypeLayout, off: int, value: Any) -> None:
    import numpy as np

    t = fl.type
    if isinstance(t, Array) and isinstance(_base(t), Struct):
        for i in range(t.length):
            _write(buf, fl.element, off + i * fl.array_stride, value[i])
    elif isinstance(t, Array):
        arr = np.asarray(value)
        for i in range(t.length):
            _write(buf, fl.element, off + i * fl.array_stride, arr[i])
    elif isinstance(t, Struct):
        for f in fl.fields:
            _write(buf, f.layout, off + f.offset, value[f.name])
    elif isinstance(t, Matrix):
        m = np.asarray(value, dtype=_DTYPES[t.scalar.kind])
        vectors = m.T if fl.major == "column" else m  # columns, or rows, in storage order
        for i, vec in enumerate(vectors):
            start = off + i * fl.matrix_stride
            buf[start:start + vec.nbytes] = vec.tobytes()
    else:
        kind = t.scalar.kind if isinstance(t, Vector) else t.kind
        data = np.asarray(value).astype(_DTYPES[kind]).tobytes()
        buf[off:off + len(data)] = data


def _base(t: Type) -> Type:
    return array_base(t)


def unpack_cbuffer(layout: BufferLayout, data: bytes) -> dict[str, Any]:
    """The inverse of `pack_cbuffer`: canonical values (see `hlslc.values`) per member."""
    if len(data) < layout.size:
        raise ValueError(f"cbuffer '{layout.name}' needs at least {layout.size} bytes, "
                         f"got {len(data)}")
    mv = memoryview(bytes(data))
    return {m.name: _read(mv, m.layout, m.offset) for m in layout.members}


def _read(mv: memoryview, fl: TypeLayout, off: int) -> Any:
    import numpy as np

    t = fl.type
    if isinstance(t, Array) and isinstance(_base(t), Struct):
        return [_read(mv, fl.element, off + i * fl.array_stride) for i in range(t.length)]
    if isinstance(t, Array):
        return np.stack([_read(mv, fl.element, off + i * fl.array_stride)
                         for i in range(t.length)])
    if isinstance(t, Struct):
        return {f.name: _read(mv, f.layout, off + f.offset) for f in fl.fields}
    if isinstance(t, Matrix):
        dt = _DTYPES[t.scalar.kind]
        count, comps = (t.cols, t.rows) if fl.major == "column" else (t.rows, t.cols)
        vecs = np.stack([np.frombuffer(mv, dt, comps, off + i * fl.matrix_stride)
                         for i in range(count)])
        return _canonical(vecs.T if fl.major == "column" else vecs, t.scalar.kind)
    kind = t.scalar.kind if isinstance(t, Vector) else t.kind
    n = t.size if isinstance(t, Vector) else 1
    raw = np.frombuffer(mv, _DTYPES[kind], n, off)
    return _canonical(raw if isinstance(t, Vector) else raw.reshape(()), kind)


def _canonical(a: np.ndarray, kind: ScalarKind) -> np.ndarray:
    import numpy as np

    from hlslc.values import dtype_of

    # np.array, not np.ascontiguousarray: the latter turns 0-d scalars into shape (1,).
    if kind is ScalarKind.BOOL:
        return np.array(a != 0)
    return np.array(a, dtype=dtype_of(kind))


def float_bits(x: float) -> int:
    """The IEEE-754 binary32 bit pattern of x (for tests and diagrams)."""
    import struct as _struct

    return _struct.unpack("<I", _struct.pack("<f", x))[0]


# --- structured buffers -----------------------------------------------------------------------
# D3D structured buffers (StructuredBuffer<T>, RWStructuredBuffer<T>) lay elements out as C
# does: no 16-byte registers, no vec3 -> vec4 rounding.  Source: DXC's wiki, "Buffer Packing"
# (scalars aligned to their size, 4 bytes for bool/int/uint/float/min-precision types, 8 for
# double; vectors and matrices aligned by their component; structs by their largest member,
# arrays by their element); the stride is the element's size.  `struct { float3 a; float b; }`
# is 16 bytes with b at 12; `{ float3 a; float3 b; }` is 24 (std430 would put b at 16 and
# stride 32).  Matrices are their vectors back to back (column_major by default, as in
# cbuffers), arrays their elements back to back.


@lru_cache(maxsize=1024)
def layout_structured(t: Type, major: str | None = None) -> TypeLayout:
    """The layout of one structured-buffer element of type `t` (offsets from its start)."""
    major = major or "column"
    if isinstance(t, Scalar):
        n = scalar_size(t.kind)
        return TypeLayout(t, n, n)
    if isinstance(t, Vector):
        n = scalar_size(t.scalar.kind)
        return TypeLayout(t, n * t.size, n)
    if isinstance(t, Matrix):
        n = scalar_size(t.scalar.kind)
        count, comps = (t.cols, t.rows) if major == "column" else (t.rows, t.cols)
        return TypeLayout(t, n * comps * count, n, major, n * comps)
    if isinstance(t, Array):
        elem = layout_structured(t.element, major)
        return TypeLayout(t, elem.size * t.length, elem.align, elem.major, elem.matrix_stride,
                          elem, elem.size)
    if isinstance(t, Struct):
        placed: list[FieldLayout] = []
        end, align = 0, 4
        for f in t.fields:
            fl = layout_structured(f.type, f.major or major)
            off = _round_up(end, fl.align)
            placed.append(FieldLayout(f.name, off, fl))
            end = off + fl.size
            align = max(align, fl.align)
        return TypeLayout(t, _round_up(end, align), align, fields=tuple(placed))
    raise LayoutError(f"type '{t}' cannot be stored in a structured buffer")


def structured_stride(t: Type, major: str | None = None) -> int:
    """Bytes between consecutive elements of a StructuredBuffer<t> (GetDimensions' stride)."""
    return layout_structured(t, major).size
