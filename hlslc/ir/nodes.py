"""IR nodes: expressions, statements, functions and the module.

Invariants every pass and backend may rely on (the lowerer establishes them, passes keep them):

* Expressions are pure and fully typed.  Every implicit conversion of the source is an explicit
  `Convert`, `Splat` or `Truncate` node; the operands of `Binary` have one common type (except
  the shift operators, whose right operand is converted to the left's shape); comparisons
  yield bool of the operands' shape; `Select` has a bool condition of the result's shape or a
  bool scalar.
* Calls of user functions are statements (`Call`), so evaluation order and `out` arguments are
  explicit; intrinsic calls are expressions (`Intrinsic`) because they are pure.
* `x++`, `a += b` and assignments used as values are lowered into `Assign` statements.
* An l-value is a `Load` of a writable variable under any chain of `Member`, `Index` and
  `Swizzle` (a swizzle target has no repeated component).
* Loops are `Loop` nodes: `cond_prelude` statements compute what `cond` reads (they hold
  hoisted calls and increments), `step` runs after the body and on `continue`.
* Every node carries the span of the HLSL that produced it (`span`), excluded from equality.
* Nodes are frozen records (`hlslc.record`: cheap to define, value equality).
* `Var` and `Signature` have identity (two locals may share a name in different scopes); every
  other node is a value.
"""

from __future__ import annotations

from enum import Enum

from hlslc.ir.types import Struct, Type
from hlslc.record import Record, field
from hlslc.source import Span


def _span() -> Span | None:
    return field(default=None, compare=False, repr=False)  # type: ignore[return-value]


class VarKind(Enum):
    LOCAL = "local"
    PARAM = "param"
    STATIC = "static"  # a `static` global (`static const` arrays included)
    UNIFORM = "uniform"  # a cbuffer member, or a non-static global (the $Globals cbuffer)
    RESOURCE = "resource"  # a texture, sampler or buffer global (`ResourceGlobal`)
    SHARED = "shared"  # a `groupshared` global: one per thread group (a `Global`, no init)


class Var(Record, eq=False):
    """A variable: local, parameter, static global or uniform (cbuffer member)."""

    name: str
    type: Type
    kind: VarKind
    const: bool = False  # `const` locals/statics and every uniform are read-only
    major: str | None = None  # 'row'/'column' for matrices (and arrays of them), else None
    semantic: str | None = None
    cbuffer: str | None = None  # name of the enclosing cbuffer for uniforms
    packoffset: tuple[int, int] | None = None  # (register, component) from packoffset(cN.x)
    span: Span | None = field(default=None, repr=False)

    def __repr__(self) -> str:
        return f"Var({self.name}: {self.type})"


# --- expressions -----------------------------------------------------------------------------


class Expr(Record):
    """Base of expressions; every subclass has `type` and `span`."""

    __slots__ = ()
    type: Type
    span: Span | None


class Literal(Expr):
    """A scalar constant; `value` is bool, int or float (inf/nan allowed) matching `type`."""

    type: Type
    value: bool | int | float
    span: Span | None = _span()


class Load(Expr):
    """The value of a variable."""

    var: Var
    span: Span | None = _span()

    @property
    def type(self) -> Type:
        return self.var.type


class Member(Expr):
    """`base.name` of a struct value."""

    base: Expr
    name: str
    type: Type
    span: Span | None = _span()


class Index(Expr):
    """`base[index]`: array element, vector component or matrix row (a vector of `cols`)."""

    base: Expr
    index: Expr  # int or uint scalar
    type: Type
    span: Span | None = _span()


class Swizzle(Expr):
    """`base.xzy`: components of a vector (or a scalar's `.xxx`) by index; result is a vector
    unless one component is taken, then a scalar."""

    base: Expr
    components: tuple[int, ...]
    type: Type
    span: Span | None = _span()


class Unary(Expr):
    """`-x`, `!x` (bool operand) or `~x` (integer operand), component-wise."""

    op: str
    operand: Expr
    type: Type
    span: Span | None = _span()


class Binary(Expr):
    """Component-wise `lhs op rhs`: + - * / % & | ^ << >> < <= > >= == != && ||.

    Matrix `*` is component-wise too (HLSL's matrix product is the `mul` intrinsic).  `&&` and
    `||` take bool operands; since expressions are pure, short-circuiting is unobservable.
    """

    op: str
    lhs: Expr
    rhs: Expr
    type: Type
    span: Span | None = _span()


class Select(Expr):
    """`cond ? a : b`, component-wise when `cond` is a vector."""

    cond: Expr
    true: Expr
    false: Expr
    type: Type
    span: Span | None = _span()


class Convert(Expr):
    """Component type conversion of the same shape (float3 -> int3, int -> bool, ...)."""

    value: Expr
    type: Type
    span: Span | None = _span()


class Splat(Expr):
    """A scalar repeated to a vector or matrix of the same component type."""

    value: Expr
    type: Type
    span: Span | None = _span()


class Truncate(Expr):
    """Leading components of a vector (or its first as a scalar), or the upper-left block of a
    matrix; same component type."""

    value: Expr
    type: Type
    span: Span | None = _span()


class Construct(Expr):
    """A value built from parts.

    Vector/matrix: `args` are scalars, vectors or matrices of the result's component type whose
    components, concatenated (matrices row by row), are the result's components in order.
    Struct: one argument per field, each of exactly the field's type.  Array: one per element.
    """

    type: Type
    args: tuple[Expr, ...]
    span: Span | None = _span()


class Intrinsic(Expr):
    """A call of a built-in function from `hlslc.ir.intrinsics.INTRINSICS`; `args` are already
    converted to the overload's parameter types."""

    name: str
    args: tuple[Expr, ...]
    type: Type
    span: Span | None = _span()


# --- statements ------------------------------------------------------------------------------


class Stmt(Record):
    """Base of statements."""

    __slots__ = ()


class Block(Stmt):
    """A sequence of statements; a scope for the locals it declares."""

    stmts: tuple[Stmt, ...] = ()
    span: Span | None = _span()


class Declare(Stmt):
    """A local variable comes into scope, initialised by `init` (None: zero in the IR's
    semantics; HLSL leaves it undefined, and both backends choose zero)."""

    var: Var
    init: Expr | None
    span: Span | None = _span()


class Assign(Stmt):
    """`target = value`; `target` is an l-value expression of `value`'s type."""

    target: Expr
    value: Expr
    span: Span | None = _span()


class Call(Stmt):
    """A call of a user function.  `args` follow the callee's parameters: values for `in`,
    l-values for `out`/`inout` (copied in for inout, copied out after the call, as HLSL and
    GLSL both define).  The return value, if kept, is stored into `result` (a local)."""

    callee: Signature
    args: tuple[Expr, ...]
    result: Var | None
    span: Span | None = _span()


class If(Stmt):
    cond: Expr  # bool scalar
    then: Block
    orelse: Block | None
    attributes: tuple[Attribute, ...] = ()
    span: Span | None = _span()


class Loop(Stmt):
    """`for`/`while` (`test_first`) or `do/while` (not `test_first`).

    One iteration: [if test_first: cond_prelude; if cond is false: leave] body; step;
    [if not test_first: cond_prelude; if cond is false: leave].  `continue` jumps to `step`.
    `cond` None means `true`.  A `for` loop's init statements precede the Loop in the block.
    """

    cond_prelude: Block
    cond: Expr | None
    body: Block
    step: Block
    test_first: bool = True
    attributes: tuple[Attribute, ...] = ()
    span: Span | None = _span()


class Break(Stmt):
    span: Span | None = _span()


class Continue(Stmt):
    span: Span | None = _span()


class Return(Stmt):
    value: Expr | None  # of the function's return type, or None for void
    span: Span | None = _span()


class Discard(Stmt):
    span: Span | None = _span()


class Barrier(Stmt):
    """`GroupMemoryBarrier`, `DeviceMemoryBarrier`, `AllMemoryBarrier` and their
    `WithGroupSync` forms: writes to `memory` ('group': groupshared, 'device': buffers and
    textures, 'all': both) before it are visible after it; with `sync`, every thread of the
    group also waits here (compute shaders only)."""

    memory: str
    sync: bool
    span: Span | None = _span()


class Atomic(Stmt):
    """`Interlocked<op>(dest, value[, original])`, one indivisible read-modify-write of an int
    or uint scalar l-value `dest` rooted at a groupshared variable or a RW buffer element.
    `op`: add min max and or xor exchange compare_exchange compare_store; `compare` (the
    compare forms only) and `value` have dest's type; `original`, when not None, an l-value
    of dest's type, receives dest's value from before the operation."""

    op: str
    dest: Expr
    value: Expr
    compare: Expr | None = None
    original: Expr | None = None
    span: Span | None = _span()


# --- functions and the module -----------------------------------------------------------------


class Attribute(Record):
    """`[name(args)]` before a function or statement: unroll, loop, numthreads, branch..."""

    name: str
    args: tuple[int | float | str, ...] = ()


class ParamDir(Enum):
    IN = "in"
    OUT = "out"
    INOUT = "inout"


class Param(Record):
    var: Var  # kind PARAM
    direction: ParamDir = ParamDir.IN
    semantic: str | None = None


class Signature(Record, eq=False):
    """A user function's name and interface; `Call` refers to it, `Function` gives its body.
    `overload` numbers functions sharing a name (0 for the first), so backends that cannot
    overload have a stable way to tell them apart."""

    name: str
    params: tuple[Param, ...]
    return_type: Type
    return_semantic: str | None = None
    attributes: tuple[Attribute, ...] = ()
    overload: int = 0
    span: Span | None = field(default=None, repr=False)

    def __repr__(self) -> str:
        ps = ", ".join(f"{p.direction.value} {p.var.type} {p.var.name}" for p in self.params)
        return f"Signature({self.return_type} {self.name}({ps}))"


class Function(Record):
    sig: Signature
    body: Block


class Global(Record):
    """A static global with its initializer (None: zero-filled)."""

    var: Var
    init: Expr | None


class CBuffer(Record):
    """`cbuffer name : register(bN) { members }`; members are UNIFORM vars in source order.
    Non-static globals outside any cbuffer form the implicit `$Globals` cbuffer."""

    name: str
    register: int | None
    members: tuple[Var, ...]
    span: Span | None = _span()


class ResourceGlobal(Record):
    """A texture, sampler or buffer declared at file scope.  `var` has kind RESOURCE and a
    resource type (or an array of one, `Texture2D gMaps[4]`); it is const unless writable (RW
    resources are the bases of l-values).  `register` is ('t', 0), ('s', 1), ('u', 2) from
    `register(t0, space1)`, or None; `space` the register space."""

    var: Var
    register: tuple[str, int] | None = None
    space: int = 0
    span: Span | None = _span()


class Module(Record):
    """A whole checked translation unit.

    `functions` are ordered callees first (the call graph is acyclic: recursion is rejected),
    so every backend can emit them in order without forward declarations.  `entry` is the
    function named by `-E`, if any, and `stage` its profile's stage ('vs', 'ps', 'cs').
    """

    structs: tuple[Struct, ...]
    cbuffers: tuple[CBuffer, ...]
    globals: tuple[Global, ...]
    functions: tuple[Function, ...]
    entry: Signature | None = None
    stage: str | None = None
    default_major: str = "column"
    resources: tuple[ResourceGlobal, ...] = ()  # in declaration order

    def function(self, name: str) -> Function | None:
        """The first function called `name` (overload 0), or None."""
        for f in self.functions:
            if f.sig.name == name and f.sig.overload == 0:
                return f
        for f in self.functions:
            if f.sig.name == name:
                return f
        return None

    def uniforms(self) -> list[Var]:
        return [v for cb in self.cbuffers for v in cb.members]


def is_struct(t: Type) -> bool:
    return isinstance(t, Struct)
