"""Lowering of calls: user functions, overloads, intrinsics and the calls of feature modules.

`CallLowering` is mixed into the lowerer (`hlslc.front.lower`) beside `front.expr`.  `f(args)`
is resolved in this order: a type name (a constructor, `float3(...)`), a user function of
the scope (overload resolution), a special call of `front.language` (frexp, modf, select),
a compute-shader operation (`front.compute`), a pixel-shader operation (`front.resources`:
clip, ddx), then a row of the intrinsic table (`front.intrinsic_resolve`).  `obj.M(args)` is
a resource method (`front.resources`) or a struct member function (`front.language`).
Invariants established here:

* a user call is an `ir.Call` statement (hoisted with `self.emit`) storing into a fresh
  local `_name`, whose `Load` is the expression's value; arguments are converted to the
  parameter types; `out`/`inout` arguments are l-values, converted through a temporary
  copied back after the call when the types differ; omitted arguments take the default
  values of the declaration;
* overload resolution ranks candidates by the sum of their arguments' conversion costs, as
  DXC does; a tie is an error ("ambiguous");
* each call is recorded in the caller's `FuncInfo.calls` for the whole-program checks.
"""

from __future__ import annotations

from hlslc.front import ast, stages
from hlslc.front.convert import ERROR_TYPE, coerce, conversion_cost, error_expr, is_error
from hlslc.front.expr import RESOURCE_ERROR, callee_span
from hlslc.front.intrinsic_resolve import resolve_intrinsic
from hlslc.front.language import SPECIAL_CALLS
from hlslc.front.scope import FuncInfo, FuncSym, ResourceSym, TypeSym, VarSym
from hlslc.ir import nodes as ir
from hlslc.ir.intrinsics import QUAD_INTRINSICS
from hlslc.ir.intrinsics import lookup as lookup_intrinsic
from hlslc.ir.types import VOID, builtin_type
from hlslc.source import Span


# Which names the feature modules take as calls, without importing them for every call (a
# shader's first barrier or `clip` loads them); tests/test_lazy_features.py checks they cover
# front.compute.CALLS and front.resources.FREE_FUNCTIONS.
def may_be_compute_call(name: str) -> bool:
    return name.startswith("Interlocked") or name.endswith("Barrier") \
        or name.endswith("BarrierWithGroupSync")


def may_be_free_function(name: str) -> bool:
    return name in QUAD_INTRINSICS or name == "clip" or name == "NonUniformResourceIndex"


class CallLowering:
    """Calls and overload resolution; see the module docstring."""

    def _x_MethodCall(self, node: ast.MethodCall) -> ir.Expr:
        from hlslc.front import resources  # (feature modules load on first use)

        if resources.is_resource_base(self, node.base):
            return resources.method_call(self, node)
        method = self.struct_method_call(node)  # front.language: struct member functions
        if method is not None:
            return method
        self.diags.error(RESOURCE_ERROR, node.base.span or node.span)
        return error_expr(node.span)

    def _x_Call(self, node: ast.Call, want_result: bool = True) -> ir.Expr:
        callee = node.callee
        where = callee_span(node)
        if isinstance(callee, ast.TypeRef):
            target = self.resolve_type(callee)
            args = [self.expr(a) for a in node.args]
            if target is ERROR_TYPE:
                return error_expr(node.span)
            return self.construct(target, args, node.span, where)
        bt = builtin_type(callee)
        if bt is not None:
            return self.construct(bt, [self.expr(a) for a in node.args], node.span, where)
        sym = self.scope.lookup(callee)
        if isinstance(sym, FuncSym):
            return self._user_call(callee, sym, node, want_result)
        if isinstance(sym, TypeSym):
            return self.construct(sym.type, [self.expr(a) for a in node.args], node.span, where)
        if isinstance(sym, ResourceSym):
            self.diags.error(RESOURCE_ERROR, where)
            return error_expr(node.span)
        if isinstance(sym, VarSym):
            self.diags.error(f"called object '{callee}' of type '{sym.var.type}' is not a "
                             "function", where)
            return error_expr(node.span)
        if callee in SPECIAL_CALLS:  # front.language: frexp, modf, select, noise
            return self.special_call(callee, node)
        if may_be_compute_call(callee):  # barriers and atomics: statements (front.compute)
            from hlslc.front import compute

            if callee in compute.CALLS:
                return compute.call(self, callee, node, want_result, where)
        defn = lookup_intrinsic(callee)
        if may_be_free_function(callee):  # clip, ddx...: pixel-shader operations
            from hlslc.front import resources

            if callee in resources.FREE_FUNCTIONS:
                return resources.free_call(self, callee, node, want_result, defn)
        if defn is None:
            if callee not in self._undeclared:
                self._undeclared[callee] = True
                other = self.stage_only.get(callee)  # front.stages: set-aside HS/DS/GS code
                self.diags.error(stages.stage_only_call(callee, *other) if other else
                                 f"use of undeclared identifier '{callee}'", where)
            return error_expr(node.span)
        args = [self.expr(a) for a in node.args]
        literal = [self.is_literal(a) for a in args]
        return resolve_intrinsic(defn, args, literal, self.diags, node.span, where)

    def _user_call(self, name: str, sym: FuncSym, node: ast.Call, want_result: bool) -> ir.Expr:
        span = node.span
        args = [self.expr(a) for a in node.args]
        if any(is_error(a) for a in args):
            return error_expr(span)
        info = self._pick_overload(name, sym, args, callee_span(node))
        if info is None:
            return error_expr(span)
        sig = info.sig
        if self.fn is None:
            self.diags.error(f"cannot call function '{name}' in a global initializer", span)
            return error_expr(span)
        call_args: list[ir.Expr] = []
        copy_back: list[ir.Stmt] = []
        for i, p in enumerate(sig.params):
            ptype = p.var.type
            if i >= len(args):
                default = info.defaults[i]
                assert default is not None  # _pick_overload checked the count
                call_args.append(default)
                continue
            arg, arg_span = args[i], node.args[i].span
            if p.direction is ir.ParamDir.IN:
                call_args.append(coerce(arg, ptype, self.diags, arg_span))
                continue
            why = self.lvalue_error(arg)
            if why is not None:
                if why == "expression is not assignable":
                    why = (f"argument for {p.direction.value} parameter '{p.var.name}' of "
                           f"'{name}' must be an l-value")
                self.diags.error(why, arg_span)
                return error_expr(span)
            if arg.type == ptype:
                call_args.append(arg)
                continue
            # A conversion in both directions through a temporary, as HLSL copies out.
            tmp = self.temp("_arg", ptype, arg_span)
            init = (coerce(arg, ptype, self.diags, arg_span)
                    if p.direction is ir.ParamDir.INOUT else None)
            self.emit(ir.Declare(tmp, init, arg_span))
            call_args.append(ir.Load(tmp, arg_span))
            back = coerce(ir.Load(tmp, arg_span), arg.type, self.diags, arg_span)
            copy_back.append(ir.Assign(arg, back, arg_span))
        if any(is_error(a) for a in call_args):
            return error_expr(span)
        self.fn.calls.append((sig, callee_span(node)))
        result = None
        value: ir.Expr | None = None
        if sig.return_type != VOID and want_result:
            result = self.temp(f"_{name}", sig.return_type, span)
            self.emit(ir.Declare(result, None, span))
            value = ir.Load(result, span)
        self.emit(ir.Call(sig, tuple(call_args), result, span))
        for stmt in copy_back:
            self.emit(stmt)
        if value is None:
            if want_result:
                self.diags.error(f"function '{name}' returns void; its result cannot be used",
                                 span)
                return error_expr(span)
            return ir.Literal(VOID, 0, span)  # never read: the call is a statement
        return value

    def _pick_overload(self, name: str, sym: FuncSym, args: list[ir.Expr],
                       span: Span | None) -> FuncInfo | None:
        viable: list[tuple[FuncInfo, list[int]]] = []
        for info in sym.overloads:
            params = info.sig.params
            required = sum(1 for d in info.defaults if d is None)
            if not (required <= len(args) <= len(params)):
                continue
            costs = []
            for a, p in zip(args, params, strict=False):
                if p.direction is ir.ParamDir.OUT:
                    c = conversion_cost(p.var.type, a.type)
                else:
                    c = conversion_cost(a.type, p.var.type)
                    if c is not None and p.direction is ir.ParamDir.INOUT:
                        back = conversion_cost(p.var.type, a.type)
                        c = None if back is None else max(c, back)
                if c is None:
                    break
                costs.append(c)
            else:
                viable.append((info, costs))
        arg_text = ", ".join(f"'{a.type}'" for a in args)
        if not viable:
            if not any(len(o.sig.params) >= len(args)
                       and sum(1 for d in o.defaults if d is None) <= len(args)
                       for o in sym.overloads):
                n = len(args)
                self.diags.error(f"no overload of '{name}' takes {n} {_plural(n)}", span)
                return None
            notes = [f"candidate: {_describe(o.sig)}" for o in sym.overloads]
            self.diags.error(f"no matching function for call to '{name}' with arguments "
                             f"({arg_text})", span, notes=notes)
            return None
        # DXC ranks user-function candidates by the sum of their arguments' conversion scores
        # (not C++'s per-argument dominance, which clang's HLSL adopts): F(float3, float3,
        # float) beats F(float, float, float) for (float3, float, float), one splat against
        # one truncation.  LLVM wg-hlsl, "Overload Resolution" (DXC's approach).
        low = min(sum(costs) for _info, costs in viable)
        best = [v for v in viable if sum(v[1]) == low]
        if len(best) != 1:
            self.diags.error(f"call to '{name}' is ambiguous", span)
            return None
        return best[0][0]


def _plural(n: int) -> str:
    return "argument" if n == 1 else "arguments"


def _describe(sig: ir.Signature) -> str:
    ps = ", ".join(f"{p.direction.value} {p.var.type} {p.var.name}" for p in sig.params)
    return f"{sig.return_type} {sig.name}({ps})"
