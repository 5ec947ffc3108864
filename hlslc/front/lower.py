"""The checker: AST -> typed IR module (`lower`).

Declarations are processed in source order, as HLSL requires declaration before use; a
`#pragma pack_matrix` affects the declarations after it.  The lowerer is one object assembled
from mixins, one module per part of the language, in the order a reader meets them:

* `front.declarations` -- types, typedefs, structs, cbuffers, uniforms, statics;
* `front.functions` -- signatures, overload sets, bodies, and the whole-program checks
  (call graph, entry point);
* `front.statements` (+ `front.statements_switch`) -- statements into IR statements;
* `front.expr` -- names, literals, operators, casts; `front.access` -- members, swizzles,
  indexing, l-values and assignment; `front.calls` -- calls and overload resolution;
* `front.language`, `front.resources`, `front.compute`, `front.stages`, `front.loop_scope` --
  features beyond the lighting subset, reached through small hooks.

Conversions are `hlslc.front.convert`.  What the lowerer establishes (see `hlslc.ir.nodes`
for the full list of IR invariants):

* every type is resolved (typedefs, `vector<T, N>`, struct names, constant array sizes);
* every variable -- uniform, static, local, parameter, struct field -- of matrix type (or array
  of matrices) has `major` 'row' or 'column';
* non-static globals outside a cbuffer are uniforms of the implicit `$Globals` cbuffer;
* a `for` loop's init statements precede its `Loop` in an enclosing `Block`;
* `Module.functions` holds the defined functions in declaration order (all are checked);
  `hlslc.compiler` then orders them callees first, keeping those the entry point reaches
  (a call-graph pass: the front end imports no pass);
* recursion, calls of functions never defined, a missing entry point and entry parameters
  without semantics are errors.

Errors are reported and checking goes on with an error-typed sentinel, so one run reports
several independent mistakes but never a cascade from one.  The caller (`compiler`) raises
when any error was reported.
"""

from __future__ import annotations

import sys

from hlslc.diagnostics import Diagnostics
from hlslc.front import ast
from hlslc.front.access import AccessLowering
from hlslc.front.calls import CallLowering
from hlslc.front.declarations import DeclLowering
from hlslc.front.expr import ExprLowering
from hlslc.front.functions import FunctionLowering
from hlslc.front.language import LanguageLowering
from hlslc.front.scope import FuncInfo, Scope
from hlslc.front.statements import StatementLowering
from hlslc.front.statements_switch import SwitchLowering
from hlslc.ir import nodes as ir
from hlslc.ir.types import Struct
from hlslc.source import Span


def lower(tu: ast.TranslationUnit, diags: Diagnostics, *, entry: str | None, stage: str | None,
          default_major: str = "column", lenient_unreachable: bool = False) -> ir.Module:
    """Check `tu` and build its IR module; errors go to `diags` (the caller checks them).
    `lenient_unreachable`: errors inside functions the entry never reaches are warnings
    (FXC's leniency, `front.functions.demote_unreachable`)."""
    old = sys.getrecursionlimit()
    # Legal nesting (256 levels from the parser) costs a few frames per level.
    sys.setrecursionlimit(max(old, 12000))
    try:
        lowerer = _Lowerer(diags, entry, stage, default_major)
        lowerer.lenient_unreachable = lenient_unreachable
        return lowerer.run(tu)
    finally:
        sys.setrecursionlimit(old)


class _Lowerer(StatementLowering, FunctionLowering, DeclLowering, SwitchLowering,
               LanguageLowering, ExprLowering, AccessLowering, CallLowering):
    """The whole checker: state here, behaviour in the mixins (see the module docstring)."""

    def __init__(self, diags: Diagnostics, entry: str | None, stage: str | None,
                 default_major: str) -> None:
        self.diags = diags
        self.entry = entry
        self.stage = stage
        self.default_major = default_major if default_major in ("row", "column") else "column"
        self.pack_major = self.default_major
        self.globals_scope = Scope()
        self.scope = self.globals_scope
        self.structs: list[Struct] = []
        self.cbuffers: list[ir.CBuffer] = []
        self.implicit_uniforms: list[ir.Var] = []
        self.statics: list[ir.Global] = []
        self.functions: list[FuncInfo] = []  # every overload, in declaration order
        self.consts: dict[ir.Var, object] = {}
        self.fn: FuncInfo | None = None
        self.loop_depth = 0
        self._pre: list[ir.Stmt] = []
        self._lits: dict[int, ir.Expr] = {}
        self._undeclared: dict[str, bool] = {}
        self.first_span: Span | None = None
        # hull/domain/geometry functions set aside (front.stages): name -> (stage, why)
        self.stage_only: dict[str, tuple[str, str]] = {}
        self.stage_only_at: dict[str, Span | None] = {}
        self._leaked_loop_vars: set[ir.Var] = set()  # front.loop_scope
        self.lenient_unreachable = False  # --lenient-unreachable (front.functions)
        self._body_diags: list[tuple[FuncInfo, list]] = []

    # --- the translation unit -----------------------------------------------------------------

    def run(self, tu: ast.TranslationUnit) -> ir.Module:
        self.first_span = tu.span
        handlers = {
            ast.StructDecl: self.struct_decl,
            ast.CBufferDecl: self.cbuffer_decl,
            ast.VarDecl: self.global_decl,
            ast.FunctionDecl: self.function_decl,
            ast.Typedef: self.typedef_decl,
            ast.Pragma: self.pragma,
            ast.ResourceDecl: self.resource_decl,
        }
        for decl in tu.decls:
            if self.first_span is None:
                self.first_span = decl.span
            handler = handlers.get(type(decl))
            if handler is not None:
                handler(decl)
        self.check_call_graph()
        entry_sig = self.check_entry()
        if self.lenient_unreachable:
            self.demote_unreachable(entry_sig)
        # The feature modules load on a shader's first use of their feature: one this process
        # never loaded made no resource, pixel-only use, groupshared variable or barrier.
        found: tuple[ir.ResourceGlobal, ...] = ()
        if "hlslc.front.resources" in sys.modules:
            from hlslc.front import resources

            resources.check_stages(self, entry_sig)
            found = tuple(resources.resources(self))
        if "hlslc.front.compute" in sys.modules:
            from hlslc.front import compute

            compute.check_stages(self, entry_sig)
        functions = [ir.Function(f.sig, f.body) for f in self.functions if f.body is not None]
        cbuffers = list(self.cbuffers)
        if self.implicit_uniforms:
            cbuffers.insert(0, ir.CBuffer("$Globals", None, tuple(self.implicit_uniforms)))
        return ir.Module(
            structs=tuple(self.structs),
            cbuffers=tuple(cbuffers),
            globals=tuple(self.statics),
            functions=tuple(functions),
            entry=entry_sig,
            stage=self.stage if entry_sig is not None else None,
            default_major=self.default_major,
            resources=found,
        )
