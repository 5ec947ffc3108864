"""The AST: what the parser builds, one class per grammar construct, before any checking.

Nodes are frozen records (`hlslc.record`); every node has `span` (original-source position,
excluded from equality so round-trip tests compare structure).  Names are plain strings;
nothing is resolved here: `Call('float4', ...)` may be a constructor or a function,
`TypeRef('Light')` may name no type at all -- the lowerer decides and reports.
"""

from __future__ import annotations

from hlslc.record import Record, field
from hlslc.source import Span


def _span() -> Span | None:
    return field(default=None, compare=False, repr=False)  # type: ignore[return-value]


class Node(Record):
    __slots__ = ()
    span: Span | None


# --- types and declarations ------------------------------------------------------------------


class TypeRef(Node):
    """A written type: 'float3', 'Light', or a template 'vector'/'matrix' with `args`
    (TypeRef and int literals: `matrix<float, 4, 4>`)."""

    name: str
    args: tuple[TypeRef | int, ...] = ()
    span: Span | None = _span()


class Attribute(Node):
    """`[name(args)]`; args are literal values, identifier strings or other expressions."""

    name: str
    args: tuple[int | float | str | Expr, ...] = ()
    span: Span | None = _span()


class InitList(Node):
    """`{ a, b, { c, d } }` initializer; items are expressions or nested InitLists."""

    items: tuple[Expr | InitList, ...]
    span: Span | None = _span()


class Declarator(Node):
    """One name of a declaration: `name[dims] : semantic = init`.

    `dims` entries are constant expressions, or None for `[]` sized by the initializer.
    `packoffset` is ('c3', 'y') or ('c3', None); `register` is 'b0', 't1', ...
    """

    name: str
    dims: tuple[Expr | None, ...] = ()
    semantic: str | None = None
    packoffset: tuple[str, str | None] | None = None
    register: str | None = None
    init: Expr | InitList | None = None
    space: str | None = None  # `register(t0, space1)`: 'space1'
    state: tuple[tuple[str, Expr], ...] = ()  # a sampler state block's `Name = value;`s
    span: Span | None = _span()


class VarDecl(Node):
    """`modifiers type a, b[3] = ...;` at global, struct, cbuffer or statement level.
    Modifiers keep source spelling: static const uniform extern volatile row_major
    column_major precise groupshared nointerpolation linear centroid noperspective sample."""

    modifiers: tuple[str, ...]
    type: TypeRef
    declarators: tuple[Declarator, ...]
    span: Span | None = _span()


class StructDecl(Node):
    """`struct name { fields; methods } declarators;`: `name` is '' for an anonymous struct,
    `methods` its member functions, `declarators` the variables it declares at once."""

    name: str
    fields: tuple[VarDecl, ...]
    methods: tuple[FunctionDecl, ...] = ()
    declarators: tuple[Declarator, ...] = ()
    modifiers: tuple[str, ...] = ()
    span: Span | None = _span()


class CBufferDecl(Node):
    """`cbuffer name : register(b0) { ... };` (also `tbuffer`, kept in `kind`)."""

    name: str
    register: str | None
    members: tuple[VarDecl, ...]
    kind: str = "cbuffer"
    span: Span | None = _span()


class ResourceDecl(Node):
    """A texture, sampler or buffer object (`Texture2D gDiffuseMap : register(t0);`,
    `ConstantBuffer<T> name`); parsed so the lowerer can say it is not supported yet."""

    kind: str  # 'Texture2D', 'SamplerState', 'StructuredBuffer', ...
    template: tuple[TypeRef | int, ...]
    declarators: tuple[Declarator, ...]
    span: Span | None = _span()


class Param(Node):
    """A function parameter: modifiers (in out inout uniform const, interpolation), type, name
    ('' when left out, as in a prototype `float f(float);`), array dims, semantic and default
    value."""

    modifiers: tuple[str, ...]
    type: TypeRef
    name: str
    dims: tuple[Expr | None, ...] = ()
    semantic: str | None = None
    default: Expr | None = None
    span: Span | None = _span()


class FunctionDecl(Node):
    """A function definition (`body` a Block) or prototype (`body` None)."""

    attributes: tuple[Attribute, ...]
    modifiers: tuple[str, ...]  # inline, static, precise...
    return_type: TypeRef
    name: str
    params: tuple[Param, ...]
    semantic: str | None
    body: Block | None
    span: Span | None = _span()


class Typedef(Node):
    type: TypeRef
    name: str
    dims: tuple[Expr | None, ...] = ()
    span: Span | None = _span()


class Pragma(Node):
    """A `#pragma` the preprocessor kept for the compiler (only `pack_matrix` today):
    `name` 'pack_matrix', `args` ('row_major',)."""

    name: str
    args: tuple[str, ...]
    span: Span | None = _span()


class TranslationUnit(Node):
    decls: tuple[Node, ...]
    span: Span | None = _span()


# --- statements ------------------------------------------------------------------------------


class Stmt(Node):
    __slots__ = ()


class Block(Stmt):
    stmts: tuple[Stmt, ...]
    span: Span | None = _span()


class DeclStmt(Stmt):
    decl: VarDecl
    span: Span | None = _span()


class ExprStmt(Stmt):
    expr: Expr
    span: Span | None = _span()


class EmptyStmt(Stmt):
    span: Span | None = _span()


class If(Stmt):
    cond: Expr
    then: Stmt
    orelse: Stmt | None
    attributes: tuple[Attribute, ...] = ()
    span: Span | None = _span()


class For(Stmt):
    """`for (init; cond; step) body`; init is a DeclStmt, ExprStmt or None."""

    init: Stmt | None
    cond: Expr | None
    step: Expr | None
    body: Stmt
    attributes: tuple[Attribute, ...] = ()
    span: Span | None = _span()


class While(Stmt):
    cond: Expr
    body: Stmt
    attributes: tuple[Attribute, ...] = ()
    span: Span | None = _span()


class DoWhile(Stmt):
    body: Stmt
    cond: Expr
    attributes: tuple[Attribute, ...] = ()
    span: Span | None = _span()


class SwitchCase(Node):
    """One group of a switch: its labels (constant expressions, None for `default`) and the
    statements that follow them up to the next label."""

    labels: tuple[Expr | None, ...]
    body: tuple[Stmt, ...]
    span: Span | None = _span()


class Switch(Stmt):
    """`switch (selector) { case c: ... default: ... }`, grouped into `SwitchCase`s."""

    selector: Expr
    cases: tuple[SwitchCase, ...]
    attributes: tuple[Attribute, ...] = ()
    span: Span | None = _span()


class Break(Stmt):
    span: Span | None = _span()


class Continue(Stmt):
    span: Span | None = _span()


class Return(Stmt):
    value: Expr | None
    span: Span | None = _span()


class Discard(Stmt):
    span: Span | None = _span()


# --- expressions -----------------------------------------------------------------------------


class Expr(Node):
    __slots__ = ()


class Name(Expr):
    name: str
    span: Span | None = _span()


class IntLit(Expr):
    """Decimal, hex or octal integer; `suffix` is '', 'u', 'l', 'ul' (lower-cased)."""

    value: int
    suffix: str = ""
    text: str = ""
    span: Span | None = _span()


class FloatLit(Expr):
    """A floating literal; `suffix` '' (float), 'f', 'h' (half) or 'l' (double)."""

    value: float
    suffix: str = ""
    text: str = ""
    span: Span | None = _span()


class BoolLit(Expr):
    value: bool
    span: Span | None = _span()


class Unary(Expr):
    """Prefix operators: '-', '+', '!', '~', '++', '--'."""

    op: str
    operand: Expr
    span: Span | None = _span()


class Postfix(Expr):
    """`x++` / `x--`."""

    op: str
    operand: Expr
    span: Span | None = _span()


class Binary(Expr):
    """'*' '/' '%' '+' '-' '<<' '>>' '<' '>' '<=' '>=' '==' '!=' '&' '^' '|' '&&' '||'."""

    op: str
    lhs: Expr
    rhs: Expr
    span: Span | None = _span()


class Assign(Expr):
    """'=' '+=' '-=' '*=' '/=' '%=' '<<=' '>>=' '&=' '^=' '|='."""

    op: str
    target: Expr
    value: Expr
    span: Span | None = _span()


class Conditional(Expr):
    cond: Expr
    true: Expr
    false: Expr
    span: Span | None = _span()


class Comma(Expr):
    exprs: tuple[Expr, ...]
    span: Span | None = _span()


class Cast(Expr):
    """`(type)operand`, including `(float3x3)M`, `(VertexOut)0` and `(float[2])x`."""

    type: TypeRef
    dims: tuple[Expr, ...]
    operand: Expr
    span: Span | None = _span()


class Call(Expr):
    """`callee(args)`: a function, an intrinsic, or a constructor (`float4(v, 1)`,
    `vector<float, 3>(...)` with `callee` a TypeRef)."""

    callee: str | TypeRef
    args: tuple[Expr, ...]
    span: Span | None = _span()


class MethodCall(Expr):
    """`obj.Method(args)` (e.g. `gTex.Sample(s, uv)`): parsed for a clear 'not supported'."""

    base: Expr
    name: str
    args: tuple[Expr, ...]
    span: Span | None = _span()


class Member(Expr):
    """`base.name`: a struct field, a swizzle (`.xyz`, `.rgba`) or a matrix element/swizzle
    (`._m01`, `._11_22`); the lowerer tells which."""

    base: Expr
    name: str
    span: Span | None = _span()


class Index(Expr):
    base: Expr
    index: Expr
    span: Span | None = _span()
