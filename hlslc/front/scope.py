"""Symbols and lexical scopes of the checker.

HLSL, like C, has one namespace for variables, functions and type names per scope; inner scopes
shadow outer ones.  A scope is a dict from name to `Symbol` with a parent link: lookups walk
outwards, declarations go into the innermost scope and report a redefinition there only.
"""

from __future__ import annotations

from hlslc.front import ast
from hlslc.ir import nodes as ir
from hlslc.ir.types import Type
from hlslc.record import Record, field
from hlslc.source import Span


class VarSym(Record, frozen=False):
    var: ir.Var
    span: Span | None
    const_value: object = None  # a folded initializer for `const` scalars (array sizes)


class TypeSym(Record, frozen=False):
    """A struct or typedef name."""

    type: Type
    span: Span | None
    has_resource: bool = False  # a struct with a texture/sampler field: unusable for now


class ResourceSym(Record, frozen=False):
    """A texture, sampler or buffer object: declared, but any use is 'not supported yet'."""

    kind: str
    span: Span | None


class FuncInfo(Record, frozen=False):
    """One user function overload: its signature and, once seen, its definition."""

    sig: ir.Signature
    decl: ast.FunctionDecl
    defaults: tuple[ir.Expr | None, ...]
    body: ir.Block | None = None
    defined_at: Span | None = None
    calls: list[tuple[ir.Signature, Span | None]] = field(default_factory=list)


class FuncSym(Record, frozen=False):
    """All overloads of a function name, in declaration order."""

    overloads: list[FuncInfo]
    span: Span | None


Symbol = VarSym | TypeSym | ResourceSym | FuncSym


class Scope:
    __slots__ = ("names", "parent")

    def __init__(self, parent: Scope | None = None) -> None:
        self.names: dict[str, Symbol] = {}
        self.parent = parent

    def lookup(self, name: str) -> Symbol | None:
        scope: Scope | None = self
        while scope is not None:
            sym = scope.names.get(name)
            if sym is not None:
                return sym
            scope = scope.parent
        return None

    def local(self, name: str) -> Symbol | None:
        return self.names.get(name)

    def define(self, name: str, sym: Symbol) -> None:
        self.names[name] = sym


def symbol_span(sym: Symbol) -> Span | None:
    return sym.span
