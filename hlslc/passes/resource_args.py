"""Pass: clone each function per distinct tuple of global resources passed to it.

Stage: passes (the first pass of `passes.pipeline.prepare`, for every target).  HLSL passes
textures, samplers and buffers to functions (`float4 Tex(Texture2D t, SamplerState s, ...)`),
but neither writer can: GLSL builds one combined sampler per (texture, sampler) pair it sees
used, which it must see at the sampling site, and the NumPy writer binds resources by global
name.  HLSL resources are compile-time bindings anyway (D3D inlines every call), so this pass
monomorphizes: for every call of a function with resource parameters, the resources bound at
that call -- each a global (`gDiffuseMap`), an element of a global array with a constant index
(`gMaps[2]`), or with a dynamic one (`gMaps[i]`) -- form a key, and one clone per key replaces
each resource parameter by that global.  A dynamic index becomes an `int`/`uint` parameter of
the clone (`t_index0`), so `gMaps[i]` stays one clone for all i.  Callers are processed first,
so a clone's own calls see globals and specialize in turn (the call graph is acyclic).

Invariants: afterwards no function has a resource parameter and every resource operand is
rooted at a RESOURCE global; functions stay ordered callees first (a function's clones take
its place, in the order they were first needed); a clone is named `<name>_<global>...` (made
unique among the module's function names), overload 0; functions with resource parameters
that nothing calls are dropped (nothing could bind them); the module is returned unchanged
when no function has a resource parameter.
"""

from __future__ import annotations

from hlslc.diagnostics import CompileError, Diagnostic
from hlslc.ir import nodes as ir
from hlslc.ir.types import is_resource
from hlslc.ir.walk import map_children
from hlslc.record import replace


def specialize_resource_args(module: ir.Module) -> ir.Module:
    """See the module docstring."""
    originals = {f.sig: f for f in module.functions}
    generic = [f.sig for f in module.functions
               if f.sig is not module.entry and _resource_params(f.sig)]
    if not generic:
        return module
    return _Monomorphizer(module, originals, set(generic)).run()


def _resource_params(sig: ir.Signature) -> list[int]:
    return [i for i, p in enumerate(sig.params) if is_resource(p.var.type)]


class _Monomorphizer:
    def __init__(self, module: ir.Module, originals: dict, generic: set) -> None:
        self.m = module
        self.originals = originals
        self.generic = generic
        self.taken = {f.sig.name for f in module.functions}
        self.clones: dict[tuple, tuple[ir.Signature, tuple[int, ...]]] = {}
        self.clones_of: dict[ir.Signature, list[ir.Signature]] = {}
        self.bodies: dict[ir.Signature, ir.Block] = {}
        self.pending: list[tuple[ir.Signature, ir.Block, dict]] = []

    def run(self) -> ir.Module:
        done: dict[ir.Signature, ir.Function] = {}
        for f in self.m.functions:
            if f.sig not in self.generic:
                done[f.sig] = ir.Function(f.sig, self.rewrite(f.body, {}))
        while self.pending:
            sig, body, mapping = self.pending.pop(0)
            self.bodies[sig] = self.rewrite(body, mapping)
        functions = []
        for f in self.m.functions:
            if f.sig in self.generic:
                functions += [ir.Function(s, self.bodies[s]) for s in self.clones_of.get(f.sig, ())]
            else:
                functions.append(done[f.sig])
        return replace(self.m, functions=tuple(functions))

    # --- rewriting ---------------------------------------------------------------------------

    def rewrite(self, body: ir.Block, mapping: dict[ir.Var, ir.Expr]) -> ir.Block:
        def rw(node):
            node = map_children(node, rw)
            if isinstance(node, ir.Load) and node.var in mapping:
                return mapping[node.var]
            if isinstance(node, ir.Call) and node.callee in self.generic:
                return self.retarget(node)
            return node
        return rw(body)

    def retarget(self, call: ir.Call) -> ir.Call:
        sig = call.callee
        key_parts = []
        dynamic: list[list[ir.Expr]] = []
        for i in _resource_params(sig):
            pattern, indices = _pattern(call.args[i], call.span)
            key_parts.append((i, pattern))
            dynamic.append(indices)
        key = (sig, tuple(key_parts))
        if key not in self.clones:
            self.clones[key] = self.clone(sig, key_parts, dynamic)
        new_sig, kept = self.clones[key]
        args = [call.args[i] for i in kept] + [e for idx in dynamic for e in idx]
        return ir.Call(new_sig, tuple(args), call.result, call.span)

    def clone(self, sig: ir.Signature, key_parts, dynamic) -> tuple[ir.Signature, tuple]:
        resource = {i for i, _ in key_parts}
        kept = tuple(i for i in range(len(sig.params)) if i not in resource)
        params = [sig.params[i] for i in kept]
        mapping: dict[ir.Var, ir.Expr] = {}
        names = []
        for (i, (root, steps)), indices in zip(key_parts, dynamic, strict=True):
            pvar = sig.params[i].var
            expr: ir.Expr = ir.Load(root, pvar.span)
            names.append(root.name + "".join(f"{k}" for k in steps if k is not None))
            j = 0
            for k, elem_t in zip(steps, _element_types(root.type, len(steps)), strict=True):
                if k is None:
                    it = indices[j].type
                    ivar = ir.Var(f"{pvar.name}_index{j}", it, ir.VarKind.PARAM,
                                  span=pvar.span)
                    params.append(ir.Param(ivar))
                    index: ir.Expr = ir.Load(ivar, pvar.span)
                    j += 1
                else:
                    index = ir.Literal(_int_type(), k, pvar.span)
                expr = ir.Index(expr, index, elem_t, pvar.span)
            mapping[pvar] = expr
        name = self.fresh(f"{sig.name}_{'_'.join(names)}")
        new_sig = ir.Signature(name, tuple(params), sig.return_type, sig.return_semantic,
                               sig.attributes, 0, sig.span)
        self.clones_of.setdefault(sig, []).append(new_sig)
        self.pending.append((new_sig, self.originals[sig].body, mapping))
        return new_sig, kept

    def fresh(self, name: str) -> str:
        candidate, n = name, 1
        while candidate in self.taken:
            candidate = f"{name}_{n}"
            n += 1
        self.taken.add(candidate)
        return candidate


_DERIVATIVES = ("ddx", "ddy", "ddx_coarse", "ddy_coarse", "ddx_fine", "ddy_fine", "fwidth")


def check_support(module: ir.Module, native: frozenset[str], target: str) -> ir.Module:
    """A resource method or derivative the target does not declare is the user's error (a
    backend without textures or pixel quads yet), not an internal one: reported at its first
    use."""
    from hlslc.ir.intrinsics import RESOURCE_METHODS
    from hlslc.ir.walk import nodes

    for f in module.functions:
        for e in nodes(f.body):
            if not isinstance(e, ir.Intrinsic):
                continue
            need = "ddx" if e.name == "fwidth" else e.name  # fwidth expands into ddx, ddy
            if (e.name in RESOURCE_METHODS or e.name in _DERIVATIVES) and need not in native:
                raise CompileError([Diagnostic(
                    "error", f"the {target} backend does not support '{e.name}' on "
                    f"'{e.args[0].type}' yet", e.span)])
    return module


# Operands before a resource method's optional trailing offset (RESOURCE_METHODS).
_BEFORE_OFFSET = {"Sample": 3, "SampleBias": 4, "SampleLevel": 4, "SampleGrad": 5,
                  "SampleCmp": 4, "SampleCmpLevelZero": 4, "Gather": 3, "GatherGreen": 3,
                  "GatherBlue": 3, "GatherAlpha": 3, "GatherCmp": 4, "Load": 2, "LoadMS": 3}
_CONSTANT = (ir.Literal, ir.Construct, ir.Splat, ir.Convert, ir.Unary, ir.Binary)


def _loose_offsets(module: ir.Module) -> list[ir.Intrinsic]:
    from hlslc.ir.walk import nodes

    out = []
    for f in module.functions:
        for e in nodes(f.body):
            if isinstance(e, ir.Intrinsic) and len(e.args) > _BEFORE_OFFSET.get(e.name, 99):
                off = e.args[_BEFORE_OFFSET[e.name]]
                if not all(isinstance(x, _CONSTANT) for x in nodes(off)):
                    out.append(e)
    return out


def constant_offsets(module: ir.Module) -> ir.Module:
    """GLSL: texel offsets must be constant expressions.  The front end lets a loop body use
    one that only unrolling makes constant (`int2(x, 0)`, as FXC unrolls `[unroll]` loops);
    such a module has its constant-count loops unrolled here (`passes.unroll`), and an
    offset still not constant is the user's error at its site."""
    if not _loose_offsets(module):
        return module
    from hlslc.passes.unroll import unroll_loops

    # `for (int x = -R; x <= R; ++x)` with `static const int R`: the bounds as literals first.
    consts = {}
    for g in module.globals:
        v = _int_constant(g.init) if g.var.const and g.init is not None else None
        if v is not None:
            consts[g.var] = ir.Literal(g.var.type, v, g.init.span)
    if consts:
        def lit(node):
            node = map_children(node, lit)
            if isinstance(node, ir.Load) and node.var in consts:
                return replace(consts[node.var], span=node.span)
            return node
        module = replace(module, functions=tuple(replace(f, body=lit(f.body))
                                                 for f in module.functions))
    module = unroll_loops(module)
    left = _loose_offsets(module)
    if left:
        raise CompileError([Diagnostic(
            "error", "a texel offset must be a constant expression (GLSL needs one; this loop "
            "could not be unrolled to make it one)", e.span) for e in left[:1]])
    return module


def _int_constant(e: ir.Expr) -> int | None:
    """A constant int/uint scalar expression's value, D3D arithmetic (`3 / -2` is -1)."""
    from hlslc.ir.types import Scalar

    if not (isinstance(e.type, Scalar) and e.type.kind.is_integer):
        return None
    if isinstance(e, ir.Literal):
        return int(e.value)
    if isinstance(e, ir.Unary) and e.op == "-":
        v = _int_constant(e.operand)
        return None if v is None else _wrap32(-v, e.type)
    if isinstance(e, ir.Binary) and e.op in ("+", "-", "*", "/", "%"):
        a, b = _int_constant(e.lhs), _int_constant(e.rhs)
        if a is None or b is None or (e.op in "/%" and b == 0):
            return None
        if e.op == "/":
            v = abs(a) // abs(b) * (1 if (a < 0) == (b < 0) else -1)  # toward zero
        elif e.op == "%":
            v = abs(a) % abs(b) * (1 if a >= 0 else -1)  # the dividend's sign
        else:
            v = {"+": a + b, "-": a - b, "*": a * b}[e.op]
        return _wrap32(v, e.type)
    return None


def _wrap32(v: int, t) -> int:
    from hlslc.ir.types import ScalarKind

    v &= 0xFFFFFFFF
    return v - (1 << 32) if t.kind is ScalarKind.INT and v >= 1 << 31 else v


def _int_type():
    from hlslc.ir.types import INT

    return INT


def _element_types(t, n: int):
    out = []
    for _ in range(n):
        t = t.element
        out.append(t)
    return out


def _pattern(arg: ir.Expr, span) -> tuple[tuple[ir.Var, tuple], list[ir.Expr]]:
    """(root global, constant indices with None for dynamic ones) and the dynamic index
    expressions, of a resource argument `g`, `g[2]` or `g[i]`."""
    steps: list[int | None] = []
    indices: list[ir.Expr] = []
    e = arg
    while isinstance(e, ir.Index):
        if isinstance(e.index, ir.Literal):
            steps.append(int(e.index.value))
        else:
            steps.append(None)
            indices.append(e.index)
        e = e.base
    if not (isinstance(e, ir.Load) and e.var.kind is ir.VarKind.RESOURCE):
        raise CompileError([Diagnostic("error", "a texture, sampler or buffer argument must "
                                       "be a global object (or an element of a global array)",
                                       arg.span or span)])
    return (e.var, tuple(reversed(steps))), list(reversed(indices))
