"""IR types: scalars, vectors, matrices, arrays, structs and void.

Types are frozen value objects, interned by their constructors (`scalar`, `vector`, `matrix`,
`array`), so `is` and `==` agree for everything but structs, which compare by name and fields.
HLSL conventions hold throughout: `Matrix(rows, cols)` is `floatRxC`; a matrix's components
are listed row by row; `float1` is a one-component `Vector`, distinct from the scalar `float`.
Matrix packing order (row/column major) is *not* part of the type: it belongs to the variable
or struct field that stores the matrix (see `Field.major`, `Var.major`), because arithmetic
ignores it and only memory layout reads it.
"""

from __future__ import annotations

from enum import Enum
from functools import cache, lru_cache

from hlslc.record import Record


class ScalarKind(Enum):
    BOOL = "bool"
    INT = "int"
    UINT = "uint"
    HALF = "half"
    FLOAT = "float"
    DOUBLE = "double"

    @property
    def is_float(self) -> bool:
        return self in (ScalarKind.HALF, ScalarKind.FLOAT, ScalarKind.DOUBLE)

    @property
    def is_integer(self) -> bool:
        return self in (ScalarKind.INT, ScalarKind.UINT)

    @property
    def rank(self) -> int:
        """Promotion rank for binary operators: bool < int < uint < half < float < double."""
        return _RANK[self]


_RANK = {k: i for i, k in enumerate(ScalarKind)}


class Type(Record):
    """Base of all IR types."""

    __slots__ = ()

    @property
    def hlsl(self) -> str:
        raise NotImplementedError

    def __str__(self) -> str:
        return self.hlsl


class Void(Type):
    """The return type of functions that return nothing."""

    @property
    def hlsl(self) -> str:
        return "void"


class Scalar(Type):
    """bool, int, uint, half, float or double."""

    kind: ScalarKind

    @property
    def hlsl(self) -> str:
        return self.kind.value


class Vector(Type):
    """`scalarN` with 1 <= N <= 4."""

    scalar: Scalar
    size: int

    @property
    def hlsl(self) -> str:
        return f"{self.scalar.hlsl}{self.size}"


class Matrix(Type):
    """`scalarRxC`: R rows, C columns, 1 <= R, C <= 4; component order is row by row."""

    scalar: Scalar
    rows: int
    cols: int

    @property
    def hlsl(self) -> str:
        return f"{self.scalar.hlsl}{self.rows}x{self.cols}"

    @property
    def row_type(self) -> Vector:
        return vector(self.scalar.kind, self.cols)


class Array(Type):
    """A fixed-size array; `float a[2][3]` is Array(Array(float, 3), 2)."""

    element: Type
    length: int

    @property
    def hlsl(self) -> str:
        return array_base(self).hlsl + "".join(f"[{n}]" for n in array_dims(self))


class Field(Record):
    """A struct member.  `major` is 'row' or 'column' for matrix-valued fields, else None."""

    name: str
    type: Type
    semantic: str | None = None
    major: str | None = None


class Struct(Type):
    """A named struct; two structs are the same type when name and fields agree."""

    name: str
    fields: tuple[Field, ...]

    @property
    def hlsl(self) -> str:
        return self.name

    def field(self, name: str) -> Field | None:
        for f in self.fields:
            if f.name == name:
                return f
        return None


VOID = Void()


@cache
def scalar(kind: ScalarKind) -> Scalar:
    return Scalar(kind)


@cache
def vector(kind: ScalarKind, size: int) -> Vector:
    assert 1 <= size <= 4, size
    return Vector(scalar(kind), size)


@cache
def matrix(kind: ScalarKind, rows: int, cols: int) -> Matrix:
    assert 1 <= rows <= 4 and 1 <= cols <= 4, (rows, cols)
    return Matrix(scalar(kind), rows, cols)


@lru_cache(maxsize=4096)
def array(element: Type, length: int) -> Array:
    return Array(element, length)


BOOL = scalar(ScalarKind.BOOL)
INT = scalar(ScalarKind.INT)
UINT = scalar(ScalarKind.UINT)
HALF = scalar(ScalarKind.HALF)
FLOAT = scalar(ScalarKind.FLOAT)
DOUBLE = scalar(ScalarKind.DOUBLE)


def is_numeric(t: Type) -> bool:
    """Scalars, vectors and matrices (the types arithmetic applies to)."""
    return isinstance(t, (Scalar, Vector, Matrix))


def scalar_of(t: Type) -> Scalar:
    """The component type of a scalar, vector or matrix."""
    if isinstance(t, Scalar):
        return t
    if isinstance(t, (Vector, Matrix)):
        return t.scalar
    raise TypeError(f"{t} has no component type")


def component_count(t: Type) -> int:
    """Number of scalar components, counting arrays and structs recursively."""
    if isinstance(t, Scalar):
        return 1
    if isinstance(t, Vector):
        return t.size
    if isinstance(t, Matrix):
        return t.rows * t.cols
    if isinstance(t, Array):
        return t.length * component_count(t.element)
    if isinstance(t, Struct):
        return sum(component_count(f.type) for f in t.fields)
    return 0


def with_scalar(t: Type, kind: ScalarKind) -> Type:
    """The same shape as `t` with components of `kind` (float3 -> bool3)."""
    if isinstance(t, Scalar):
        return scalar(kind)
    if isinstance(t, Vector):
        return vector(kind, t.size)
    if isinstance(t, Matrix):
        return matrix(kind, t.rows, t.cols)
    raise TypeError(f"{t} is not numeric")


def shape_of(t: Type) -> tuple[int, ...]:
    """() for scalars, (n,) for vectors, (rows, cols) for matrices."""
    if isinstance(t, Scalar):
        return ()
    if isinstance(t, Vector):
        return (t.size,)
    if isinstance(t, Matrix):
        return (t.rows, t.cols)
    raise TypeError(f"{t} is not numeric")


def array_base(t: Type) -> Type:
    """The innermost element type of an array (of arrays); `t` itself for a non-array."""
    while isinstance(t, Array):
        t = t.element
    return t


def array_dims(t: Type) -> tuple[int, ...]:
    """The lengths of an array's dimensions, outermost first: `float a[2][3]` -> (2, 3); ()
    for a non-array."""
    dims: list[int] = []
    while isinstance(t, Array):
        dims.append(t.length)
        t = t.element
    return tuple(dims)


def value_shape(t: Type) -> tuple[int, ...]:
    """Array dims, then the numeric shape: `float3x4 m[2]` -> (2, 3, 4).  This is the shape of
    one value in the NPZ contract, the packer and the NumPy backend."""
    return (*array_dims(t), *shape_of(array_base(t)))


def with_shape(kind: ScalarKind, shape: tuple[int, ...]) -> Type:
    if not shape:
        return scalar(kind)
    if len(shape) == 1:
        return vector(kind, shape[0])
    return matrix(kind, shape[0], shape[1])


# Names a user may write for built-in types, e.g. 'float3', 'int2x2', 'vector', 'min16float'.
_SCALAR_NAMES = {
    "bool": ScalarKind.BOOL,
    "int": ScalarKind.INT,
    "dword": ScalarKind.UINT,
    "uint": ScalarKind.UINT,
    "half": ScalarKind.HALF,
    "float": ScalarKind.FLOAT,
    "double": ScalarKind.DOUBLE,
    "min16float": ScalarKind.HALF,
    "min10float": ScalarKind.HALF,
    "min16int": ScalarKind.INT,
    "min12int": ScalarKind.INT,
    "min16uint": ScalarKind.UINT,
}


@cache
def builtin_type(name: str) -> Type | None:
    """The type a built-in type name denotes, or None ('float4x3', 'uint2', 'half')."""
    if name in _SCALAR_NAMES:
        return scalar(_SCALAR_NAMES[name])
    for prefix, kind in sorted(_SCALAR_NAMES.items(), key=lambda kv: -len(kv[0])):
        if not name.startswith(prefix):
            continue
        rest = name[len(prefix):]
        if len(rest) == 1 and rest in "1234":
            return vector(kind, int(rest))
        if len(rest) == 3 and rest[0] in "1234" and rest[1] == "x" and rest[2] in "1234":
            return matrix(kind, int(rest[0]), int(rest[2]))
        return None
    return None


# --- resources: textures, samplers and buffers ------------------------------------------------
# Resource types are opaque handles: never numeric, never stored in a cbuffer or struct.  A
# global of one is an `ir.ResourceGlobal`; the texture operations are the RESOURCE_METHODS
# rows of `hlslc.ir.intrinsics`.  docs/glsl.md ("Textures") says how GLSL spells each.

TEXTURE_SHAPES = ("1D", "2D", "3D", "Cube")


class Texture(Type):
    """`Texture1D/2D/3D/Cube[Array]<T>`, `Texture2DMS[Array]<T>` (multisample) and
    `RWTexture*<T>` (writable); `element` is a scalar or vector (float4 by default)."""

    shape: str  # one of TEXTURE_SHAPES
    element: Type
    arrayed: bool = False
    multisample: bool = False
    writable: bool = False

    @property
    def hlsl(self) -> str:
        ms = "MS" if self.multisample else ""
        arr = "Array" if self.arrayed else ""
        return f"{'RW' if self.writable else ''}Texture{self.shape}{ms}{arr}<{self.element}>"


class Sampler(Type):
    """`SamplerState`, or `SamplerComparisonState` (`comparison`)."""

    comparison: bool = False

    @property
    def hlsl(self) -> str:
        return "SamplerComparisonState" if self.comparison else "SamplerState"


BUFFER_KINDS = ("typed", "structured", "byteaddress")


class Buffer(Type):
    """`Buffer<T>` ('typed'), `[RW]StructuredBuffer<T>` ('structured') and
    `[RW]ByteAddressBuffer` ('byteaddress', element None)."""

    kind: str  # one of BUFFER_KINDS
    element: Type | None
    writable: bool = False

    @property
    def hlsl(self) -> str:
        rw = "RW" if self.writable else ""
        if self.kind == "byteaddress":
            return f"{rw}ByteAddressBuffer"
        name = "Buffer" if self.kind == "typed" else "StructuredBuffer"
        return f"{rw}{name}<{self.element}>"


@lru_cache(maxsize=512)
def texture(shape: str, element: Type, arrayed: bool = False, multisample: bool = False,
            writable: bool = False) -> Texture:
    assert shape in TEXTURE_SHAPES, shape
    return Texture(shape, element, arrayed, multisample, writable)


@cache
def sampler(comparison: bool = False) -> Sampler:
    return Sampler(comparison)


@lru_cache(maxsize=512)
def buffer(kind: str, element: Type | None, writable: bool = False) -> Buffer:
    assert kind in BUFFER_KINDS, kind
    return Buffer(kind, element, writable)


def is_resource(t: Type) -> bool:
    """A texture, sampler or buffer type, or an array (of arrays) of one."""
    return isinstance(array_base(t), (Texture, Sampler, Buffer))


def coord_size(t: Texture) -> int:
    """Components of the float coordinate Sample* take: 1/2/3/3, plus the array layer."""
    return {"1D": 1, "2D": 2, "3D": 3, "Cube": 3}[t.shape] + (1 if t.arrayed else 0)


def offset_size(t: Texture) -> int | None:
    """Components of a texel offset (D3D allows none for cube maps)."""
    return {"1D": 1, "2D": 2, "3D": 3, "Cube": None}[t.shape]


def grad_size(t: Texture) -> int:
    """Components of SampleGrad's ddx/ddy: the coordinate without the array layer."""
    return {"1D": 1, "2D": 2, "3D": 3, "Cube": 3}[t.shape]


def size_count(t: Texture) -> int:
    """Components GetDimensions reports as the size: width[, height][, depth | elements]."""
    return {"1D": 1, "2D": 2, "3D": 3, "Cube": 2}[t.shape] + (1 if t.arrayed else 0)
