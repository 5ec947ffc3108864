"""Lowering of texture, sampler and buffer objects: declarations, methods, indexing, `clip`.

Stage: check + lower (called from `front.lower` and `front.expr`; it uses the lowerer's own
helpers -- `expr`, `_target`, `diags`, `scope` -- and adds no state but the pixel-only uses).
What it establishes (the contract on the board and in docs/glsl.md, "Textures"):

* a resource declared at file scope (or inside a cbuffer, where D3D treats it as a global) is
  an `ir.ResourceGlobal` whose var has kind RESOURCE and a `Texture`/`Sampler`/`Buffer` type
  (or an array of one), with its `register(tN, spaceM)`;
* every method becomes a RESOURCE_METHODS intrinsic of `hlslc.ir.intrinsics` with converted
  operands (float coordinates of the texture's size, int texel coordinates, a constant int
  offset), or, for element access, an `Index` (`sbuf[i]`, `rwtex[p]`; `tex[p]` is `Load` at
  mip 0); `GetDimensions` becomes assignments of `TextureSize`/`TextureLevels`/... to its
  out arguments;
* `clip(x)` becomes `if (any(x < 0)) discard;`;
* Sample, SampleBias, SampleCmp, clip and the derivatives are pixel-shader operations: each
  use is recorded, and `check_stages` reports those an entry point of another stage reaches
  (D3D rejects them there; a function no such entry calls may use them).

What D3D allows but hlslc does not (the clamp and status arguments, Gather of other channels,
RW byte-address stores, resources in structs or locals) is an error that says so.
"""

from __future__ import annotations

from hlslc.front import ast
from hlslc.front.convert import ERROR_TYPE, coerce, error_expr, is_error
from hlslc.front.scope import VarSym
from hlslc.ir import nodes as ir
from hlslc.ir.types import (
    BOOL,
    FLOAT,
    INT,
    UINT,
    VOID,
    Buffer,
    Sampler,
    Scalar,
    ScalarKind,
    Struct,
    Texture,
    Type,
    Vector,
    array_base,
    buffer,
    coord_size,
    grad_size,
    is_numeric,
    offset_size,
    sampler,
    scalar,
    scalar_of,
    size_count,
    texture,
    vector,
    with_scalar,
)
from hlslc.source import Span

# HLSL object name -> (shape, arrayed, multisample, writable) for textures.
_TEXTURES = {
    "Texture1D": ("1D", False, False, False), "Texture1DArray": ("1D", True, False, False),
    "Texture2D": ("2D", False, False, False), "Texture2DArray": ("2D", True, False, False),
    "Texture3D": ("3D", False, False, False), "TextureCube": ("Cube", False, False, False),
    "TextureCubeArray": ("Cube", True, False, False),
    "Texture2DMS": ("2D", False, True, False), "Texture2DMSArray": ("2D", True, True, False),
    "RWTexture1D": ("1D", False, False, True), "RWTexture1DArray": ("1D", True, False, True),
    "RWTexture2D": ("2D", False, False, True), "RWTexture2DArray": ("2D", True, False, True),
    "RWTexture3D": ("3D", False, False, True),
}
# HLSL object name -> (kind, writable) for buffers.
_BUFFERS = {
    "Buffer": ("typed", False), "RWBuffer": ("typed", True),
    "StructuredBuffer": ("structured", False),
    "RWStructuredBuffer": ("structured", True), "ByteAddressBuffer": ("byteaddress", False),
    "RWByteAddressBuffer": ("byteaddress", True),
}
_SAMPLERS = {"SamplerState": False, "sampler": False, "SamplerComparisonState": True}
_DX9 = ("sampler1D", "sampler2D", "sampler3D", "samplerCUBE", "texture")

# Operations only a pixel shader may use (they need the 2x2 quad's derivatives or discard).
_DERIVATIVES = ("ddx", "ddy", "ddx_coarse", "ddy_coarse", "ddx_fine", "ddy_fine", "fwidth")
FREE_FUNCTIONS = frozenset(("clip", "NonUniformResourceIndex", *_DERIVATIVES))
_SAMPLE_FAMILY = ("Sample", "SampleBias", "SampleLevel", "SampleGrad", "SampleCmp",
                  "SampleCmpLevelZero", "Gather", "GatherRed", "GatherGreen", "GatherBlue",
                  "GatherAlpha", "GatherCmp", "GatherCmpRed", "CalculateLevelOfDetail",
                  "CalculateLevelOfDetailUnclamped")
_PIXEL_ONLY = ("Sample", "SampleBias", "SampleCmp", "CalculateLevelOfDetail",
               "CalculateLevelOfDetailUnclamped")
# HLSL spelling -> the RESOURCE_METHODS row (GatherRed is Gather; GatherCmpRed is GatherCmp).
_ALIASES = {"GatherRed": "Gather", "GatherCmpRed": "GatherCmp"}


def _plural(n: int) -> str:
    return "argument" if n == 1 else "arguments"


# --- types and declarations --------------------------------------------------------------------


def resource_type(lw, tref: ast.TypeRef) -> Type:
    """The IR type of a written resource type (`Texture2D<float4>`, `StructuredBuffer<Light>`),
    or ERROR_TYPE after reporting why it is not supported."""
    name = tref.name
    args = tref.args
    if name in _SAMPLERS:
        return sampler(_SAMPLERS[name])
    if name in _DX9:
        lw.diags.error(f"DX9-style '{name}' objects are not supported; use Texture2D (etc.) and "
                       "SamplerState", tref.span)
        return ERROR_TYPE
    if name in _TEXTURES:
        shape, arrayed, ms, rw = _TEXTURES[name]
        elem = _element(lw, tref, args[0] if args else None, default=vector(ScalarKind.FLOAT, 4))
        if elem is ERROR_TYPE:
            return elem
        if not (isinstance(elem, (Scalar, Vector)) and scalar_of(elem).kind is not
                ScalarKind.BOOL):
            lw.diags.error(f"'{name}' elements must be scalars or vectors of float, int or uint, "
                           f"not '{elem}'", tref.span)
            return ERROR_TYPE
        return texture(shape, elem, arrayed, ms, rw)
    if name in _BUFFERS:
        kind, rw = _BUFFERS[name]
        if kind == "byteaddress":
            return buffer(kind, None, rw)
        if not args:
            if kind == "typed":
                return buffer(kind, vector(ScalarKind.FLOAT, 4), rw)
            lw.diags.error(f"'{name}' needs an element type: {name}<T>", tref.span)
            return ERROR_TYPE
        elem = _element(lw, tref, args[0], default=None)
        if elem is ERROR_TYPE:
            return elem
        if kind == "typed" and not isinstance(elem, (Scalar, Vector)):
            lw.diags.error(f"'Buffer' elements must be scalars or vectors, not '{elem}'",
                           tref.span)
            return ERROR_TYPE
        return buffer(kind, elem, rw)
    lw.diags.error(f"'{name}' objects are not supported", tref.span)
    return ERROR_TYPE


def _element(lw, tref: ast.TypeRef, arg, default: Type | None) -> Type:
    if arg is None:
        return default if default is not None else ERROR_TYPE
    if not isinstance(arg, ast.TypeRef):
        lw.diags.error(f"'{tref.name}<{arg}>': the template argument must be a type", tref.span)
        return ERROR_TYPE
    return lw.resolve_type(arg)


def _register(lw, d: ast.Declarator) -> tuple[tuple[str, int] | None, int]:
    reg = None
    if d.register is not None:
        text = d.register
        if len(text) >= 2 and text[0] in "tTsSuUbB" and text[1:].isdigit():
            reg = (text[0].lower(), int(text[1:]))
        else:
            lw.diags.error(f"invalid register '{text}' for a texture, sampler or buffer "
                           "(expected tN, sN or uN)", d.span)
    space = 0
    if d.space is not None:
        text = d.space
        if text.lower().startswith("space") and text[5:].isdigit():
            space = int(text[5:])
        else:
            lw.diags.error(f"invalid register space '{text}' (expected spaceN)", d.span)
    return reg, space


def declare(lw, decl: ast.ResourceDecl | ast.VarDecl) -> None:
    """A file-scope (or cbuffer-scope) resource declaration: one ResourceGlobal each."""
    from hlslc.front.expr import word_span

    if isinstance(decl, ast.ResourceDecl):
        tref = ast.TypeRef(decl.kind, decl.template, span=decl.span)
    else:
        tref = decl.type
    base = resource_type(lw, tref)
    for d in decl.declarators:
        t = lw.with_dims(base, d.dims, None, d.span) if base is not ERROR_TYPE else base
        reg, space = _register(lw, d)
        if d.state:
            names = ", ".join(k for k, _ in d.state)
            lw.diags.warning(f"the state block of '{d.name}' ({names}) is ignored: hlslc takes "
                             "sampler state from the application (the GL runtime's sampler "
                             "descriptor)", word_span(d.span, d.name))
        if d.init is not None:
            lw.diags.warning(f"the initializer of '{d.name}' is ignored (a sampler state block "
                             "or default value: bind the object from the application)", d.span)
        writable = isinstance(array_base(t), (Texture, Buffer)) and array_base(t).writable
        var = ir.Var(d.name, t, ir.VarKind.RESOURCE, const=not writable, span=d.span)
        if lw.redefinition(lw.globals_scope, d.name, d.span):
            continue
        lw.globals_scope.define(d.name, VarSym(var, d.span))
        if t is not ERROR_TYPE:
            resources(lw).append(ir.ResourceGlobal(var, reg, space, d.span))


def resources(lw) -> list[ir.ResourceGlobal]:
    """The module's resource globals so far (kept on the lowerer)."""
    found = getattr(lw, "_resource_globals", None)
    if found is None:
        found = lw._resource_globals = []
    return found


def local_error(lw, vd: ast.VarDecl) -> None:
    lw.diags.error(f"local variables of type '{vd.type.name}' are not supported; use the "
                   "global object (or a function parameter)", vd.span)


STRUCT_ERROR = ("a struct with texture, sampler or buffer members is not supported; declare "
                "the objects as globals")


# --- pixel-only operations ---------------------------------------------------------------------


def _pixel_only(lw, what: str, span: Span | None) -> None:
    if lw.fn is None:
        return
    uses = getattr(lw, "_pixel_uses", None)
    if uses is None:
        uses = lw._pixel_uses = {}
    uses.setdefault(lw.fn.sig, []).append((what, span))


def check_stages(lw, entry: ir.Signature | None) -> None:
    """Report the pixel-only operations the entry point reaches when it is not a pixel
    shader (one error per operation site)."""
    uses = getattr(lw, "_pixel_uses", None)
    if entry is None or not uses or lw.stage in (None, "ps"):
        return
    order = [sig for sig, _info in lw.reached_from(entry)]
    profile = {"vs": "vertex", "cs": "compute", "gs": "geometry", "hs": "hull",
               "ds": "domain"}.get(lw.stage, lw.stage) + " shader"
    for sig in order:
        for what, span in uses.get(sig, ()):
            if what == "clip":
                msg = f"'clip' discards the pixel: it is not available in a {profile}"
            elif what in _DERIVATIVES:
                msg = (f"'{what}' takes screen-space derivatives, which only pixel shaders "
                       f"have; it is not available in a {profile}")
            else:
                msg = (f"'{what}' computes its level of detail from screen-space derivatives, "
                       f"which only pixel shaders have; in a {profile} use SampleLevel"
                       + (" or SampleCmpLevelZero" if what == "SampleCmp" else ""))
            lw.diags.error(msg, span)


# --- free functions: clip and the derivatives --------------------------------------------------


def free_call(lw, callee: str, node: ast.Call, want_result: bool, defn) -> ir.Expr:
    """`clip(x)`, `NonUniformResourceIndex(i)` and the derivative intrinsics (the latter
    resolve as any intrinsic)."""
    from hlslc.front.expr import callee_span
    from hlslc.front.intrinsic_resolve import resolve_intrinsic

    where = callee_span(node)
    args = [lw.expr(a) for a in node.args]
    if callee == "NonUniformResourceIndex":
        # D3D12's mark on a non-uniform descriptor index; the value is the index.  GLSL 4.30
        # (4.1.7) leaves a sampler array indexed by a non-dynamically-uniform value undefined,
        # as D3D11 did, and core GL has no such mark: docs/glsl.md says so.
        if len(args) != 1:
            lw.diags.error(f"no overload of '{callee}' takes {len(args)} "
                           f"{_plural(len(args))}", where)
            return error_expr(node.span)
        return coerce(args[0], UINT, lw.diags, node.args[0].span)
    _pixel_only(lw, callee, where)
    if callee != "clip":
        literal = [lw.is_literal(a) for a in args]
        return resolve_intrinsic(defn, args, literal, lw.diags, node.span, where)
    if len(args) != 1:
        lw.diags.error(f"no overload of 'clip' takes {len(args)} {_plural(len(args))}", where)
        return error_expr(node.span)
    (x,) = args
    if is_error(x):
        return x
    if not is_numeric(x.type) or scalar_of(x.type).kind is ScalarKind.BOOL:
        lw.diags.error(f"no matching intrinsic 'clip' for argument '{x.type}' (expects a "
                       "numeric scalar, vector or matrix)", where)
        return error_expr(node.span)
    if want_result:
        lw.diags.error("'clip' returns void; its result cannot be used", where)
        return error_expr(node.span)
    zero = ir.Literal(scalar(scalar_of(x.type).kind), 0, node.span)
    if not isinstance(x.type, Scalar):
        zero = ir.Splat(zero, x.type, node.span)
    below = ir.Binary("<", x, zero, with_scalar(x.type, ScalarKind.BOOL), node.span)
    cond = below if isinstance(x.type, Scalar) else ir.Intrinsic("any", (below,), BOOL,
                                                                 node.span)
    lw.emit(ir.If(cond, ir.Block((ir.Discard(node.span),), node.span), None, (), node.span))
    return ir.Literal(VOID, 0, node.span)


# --- methods -----------------------------------------------------------------------------------


def is_resource_base(lw, node: ast.Expr) -> bool:
    """Whether `node` (a method call's base) names a resource: `gTex`, `gMaps[i]`, or a
    resource parameter.  Syntactic, so the base is lowered once, by whoever handles it."""
    while isinstance(node, ast.Index):
        node = node.base
    if not isinstance(node, ast.Name):
        return False
    sym = lw.scope.lookup(node.name)
    return isinstance(sym, VarSym) and (sym.var.kind is ir.VarKind.RESOURCE or isinstance(
        array_base(sym.var.type), (Texture, Sampler, Buffer)))


def method_call(lw, node: ast.MethodCall) -> ir.Expr:
    """`obj.Method(args)` on a texture, sampler or buffer."""
    from hlslc.front.expr import tail_span

    obj = lw.expr(node.base)
    where = tail_span(node.span, node.name) if node.span else node.span
    if is_error(obj):
        for a in node.args:
            lw.expr(a)
        return obj
    t = obj.type
    name = node.name
    if name == "GetDimensions":
        return _get_dimensions(lw, obj, node, where)
    args = [lw.expr(a) for a in node.args]
    if any(is_error(a) for a in args):
        return error_expr(node.span)
    if isinstance(t, Texture) and name in _SAMPLE_FAMILY:
        return _sample(lw, obj, name, args, node, where)
    if isinstance(t, Texture) and name == "Load":
        return _texture_load(lw, obj, args, node, where)
    if isinstance(t, Buffer) and name == "Load" and t.kind != "byteaddress":
        if len(args) != 1:
            return _arity(lw, name, t, args, where, node.span)
        return _element_at(lw, obj, args[0], node.args[0].span, node.span)
    if isinstance(t, Buffer) and t.kind == "byteaddress" and name in (
            "Load", "Load2", "Load3", "Load4"):
        if len(args) != 1:
            return _arity(lw, name, t, args, where, node.span)
        addr = coerce(args[0], UINT, lw.diags, node.args[0].span)
        if is_error(addr):
            return addr
        n = 1 if name == "Load" else int(name[-1])
        rt = UINT if n == 1 else vector(ScalarKind.UINT, n)
        return ir.Intrinsic("LoadBytes", (obj, addr), rt, node.span)
    if isinstance(t, Buffer) and t.writable and t.kind == "byteaddress" and name in (
            "Store", "Store2", "Store3", "Store4"):
        return _store_bytes(lw, obj, name, args, node, where)
    if isinstance(t, Buffer) and t.writable and name.startswith(("Store", "Interlocked")):
        lw.diags.error(f"'{t}.{name}' is not supported yet", where)
        return error_expr(node.span)
    lw.diags.error(f"no member function '{name}' in '{t}'", where)
    return error_expr(node.span)


def _store_bytes(lw, buf: ir.Expr, name: str, args, node, where) -> ir.Expr:
    """`b.Store2(address, v)`: one Assign per word to `Index(b, address + 4k)` (the word at
    a 4-aligned byte address, a uint l-value); the address is bound once."""
    t = buf.type
    if len(args) != 2:
        return _arity(lw, name, t, args, where, node.span)
    n = 1 if name == "Store" else int(name[-1])
    addr = coerce(args[0], UINT, lw.diags, node.args[0].span)
    value = coerce(args[1], UINT if n == 1 else vector(ScalarKind.UINT, n), lw.diags,
                   node.args[1].span)
    if is_error(addr) or is_error(value):
        return error_expr(node.span)
    span = node.span
    if not isinstance(addr, (ir.Literal, ir.Load)):
        tmp = lw.temp("_addr", UINT, span)
        lw.emit(ir.Declare(tmp, addr, span))
        addr = ir.Load(tmp, span)
    if n > 1 and not isinstance(value, ir.Load):
        tmp = lw.temp("_value", value.type, span)
        lw.emit(ir.Declare(tmp, value, span))
        value = ir.Load(tmp, span)
    for k in range(n):
        at = addr if k == 0 else ir.Binary("+", addr, ir.Literal(UINT, 4 * k, span), UINT,
                                           span)
        word = value if n == 1 else ir.Swizzle(value, (k,), UINT, span)
        lw.emit(ir.Assign(ir.Index(buf, at, UINT, span), word, span))
    return ir.Literal(VOID, 0, span)


def _arity(lw, name, t, args, where, span) -> ir.Expr:
    n = len(args)
    lw.diags.error(f"no overload of '{name}' on '{t}' takes {n} {_plural(n)}", where)
    return error_expr(span)


def _fvec(n: int) -> Type:
    return FLOAT if n == 1 else vector(ScalarKind.FLOAT, n)


def _ivec(n: int) -> Type:
    return INT if n == 1 else vector(ScalarKind.INT, n)


def _constant(e: ir.Expr) -> bool:
    from hlslc.ir.walk import nodes

    return all(isinstance(x, _CONSTANT_NODES) for x in nodes(e))


# What a constant expression (a texel offset) may be built of; shared with passes.resource_args.
_CONSTANT_NODES = (ir.Literal, ir.Construct, ir.Splat, ir.Convert, ir.Unary, ir.Binary)


def _offset(lw, t: Texture, arg: ir.Expr, span, where) -> ir.Expr:
    n = offset_size(t)
    if n is None:
        lw.diags.error(f"'{t}' takes no texel offset (D3D allows none for cube maps)", span)
        return error_expr(span)
    off = coerce(arg, _ivec(n), lw.diags, span)
    if not is_error(off) and not _constant(off):
        if lw.loop_depth > 0:
            # FXC accepts an offset that unrolling makes constant (`int2(x, 0)` in an
            # [unroll]ed loop); the GLSL pipeline unrolls for it (passes.resource_args).
            return off
        lw.diags.error("a texel offset must be a constant expression", span)
        return error_expr(span)
    parts = off.args if isinstance(off, ir.Construct) else (
        off.value,) if isinstance(off, ir.Splat) else (off,)
    values = [lw.const_value(p) for p in parts]
    if any(isinstance(v, int) and not -8 <= v <= 7 for v in values):
        lw.diags.error(f"texel offset components must be in [-8, 7] (D3D), not {values}", span)
        return error_expr(span)
    return off


def _sample(lw, tex: ir.Expr, name: str, args, node, where) -> ir.Expr:
    t: Texture = tex.type  # type: ignore[assignment]
    if t.multisample or t.writable:
        what = "a multisample" if t.multisample else "a writable"
        lw.diags.error(f"'{name}' cannot read {what} texture ('{t}'); use Load", where)
        return error_expr(node.span)
    name = _ALIASES.get(name, name)
    lod = name.startswith("Calculate")
    gather = name.startswith("Gather")
    base = {"SampleBias": 1, "SampleLevel": 1, "SampleGrad": 2, "SampleCmp": 1,
            "SampleCmpLevelZero": 1, "GatherCmp": 1}.get(name, 0)
    if gather and t.shape not in ("2D", "Cube"):
        lw.diags.error(f"'{name}' is not available on '{t}' (D3D gathers from 2D and cube "
                       "textures)", where)
        return error_expr(node.span)
    n = len(args)
    if n < 2 + base or n > 3 + base + 1 or (lod and n != 2):
        return _arity(lw, name, t, args, where, node.span)
    if n == 3 + base + 1:
        lw.diags.error(f"the clamp argument of '{name}' is not supported", node.args[-1].span)
        return error_expr(node.span)
    if name in _PIXEL_ONLY:
        _pixel_only(lw, name, where)
    cmp = name.startswith(("SampleCmp", "GatherCmp"))
    s = args[0]
    st = s.type
    if not isinstance(st, Sampler):
        want = "SamplerComparisonState" if cmp else "SamplerState"
        lw.diags.error(f"'{name}' takes a {want} as its first argument, not '{st}'",
                       node.args[0].span)
        return error_expr(node.span)
    if cmp and not st.comparison:
        lw.diags.error(f"'{name}' needs a SamplerComparisonState, not a SamplerState",
                       node.args[0].span)
        return error_expr(node.span)
    if not cmp and st.comparison:
        lw.diags.error(f"'{name}' takes a SamplerState, not a SamplerComparisonState (use "
                       "SampleCmp to compare)", node.args[0].span)
        return error_expr(node.span)
    kind = scalar_of(t.element).kind
    if not kind.is_float and not (gather and not cmp):
        lw.diags.error(f"'{name}' filters, so it needs a float texture, not '{t}'; use Load",
                       where)
        return error_expr(node.span)
    if cmp and t.shape == "3D":
        lw.diags.error(f"'{name}' is not available on '{t}'", where)
        return error_expr(node.span)
    ops = [tex, s, coerce(args[1], _fvec(coord_size(t)), lw.diags, node.args[1].span)]
    spans = [a.span for a in node.args]
    if name in ("SampleBias", "SampleLevel", "SampleCmp", "SampleCmpLevelZero", "GatherCmp"):
        ops.append(coerce(args[2], FLOAT, lw.diags, spans[2]))
    elif name == "SampleGrad":
        g = _fvec(grad_size(t))
        ops.append(coerce(args[2], g, lw.diags, spans[2]))
        ops.append(coerce(args[3], g, lw.diags, spans[3]))
    if n == 3 + base:
        ops.append(_offset(lw, t, args[-1], spans[-1], where))
    if any(is_error(o) for o in ops):
        return error_expr(node.span)
    if gather:
        rt: Type = vector(ScalarKind.FLOAT if cmp else kind, 4)
    elif cmp or lod:
        rt = FLOAT
    else:
        rt = t.element
    return ir.Intrinsic(name, tuple(ops), rt, node.span)


def _texture_load(lw, tex: ir.Expr, args, node, where) -> ir.Expr:
    t: Texture = tex.type  # type: ignore[assignment]
    if t.shape == "Cube":
        lw.diags.error(f"'{t}' has no Load (D3D reads cube maps only by direction)", where)
        return error_expr(node.span)
    spans = [a.span for a in node.args]
    n = len(args)
    if t.multisample:
        if n not in (2, 3):
            return _arity(lw, "Load", t, args, where, node.span)
        ops = [tex, coerce(args[0], _ivec(size_count(t)), lw.diags, spans[0]),
               coerce(args[1], INT, lw.diags, spans[1])]
        if n == 3:
            ops.append(_offset(lw, t, args[2], spans[2], where))
        name = "LoadMS"
    else:
        if n not in (1, 2):
            return _arity(lw, "Load", t, args, where, node.span)
        size = size_count(t) + (0 if t.writable else 1)  # + the mip level
        ops = [tex, coerce(args[0], _ivec(size), lw.diags, spans[0])]
        if n == 2:
            if t.writable:
                lw.diags.error(f"'Load' on '{t}' takes no offset", spans[1])
                return error_expr(node.span)
            ops.append(_offset(lw, t, args[1], spans[1], where))
        name = "Load"
    if any(is_error(o) for o in ops):
        return error_expr(node.span)
    return ir.Intrinsic(name, tuple(ops), t.element, node.span)


# --- element access ----------------------------------------------------------------------------


def _element_at(lw, buf: ir.Expr, index: ir.Expr, ispan, span) -> ir.Expr:
    t: Buffer = buf.type  # type: ignore[assignment]
    if not (isinstance(index.type, Scalar) and index.type.kind.is_integer):
        index = coerce(index, UINT, lw.diags, ispan)
        if is_error(index):
            return index
    return ir.Index(buf, index, t.element, span)


def index(lw, base: ir.Expr, idx: ir.Expr, node: ast.Index) -> ir.Expr:
    """`obj[i]` on a texture or buffer (arrays of resources index as arrays)."""
    t = base.type
    span = node.span
    if isinstance(t, Buffer):
        if t.kind == "byteaddress":
            lw.diags.error(f"'{t}' cannot be indexed; use Load (byte addresses)",
                           node.base.span or span)
            return error_expr(span)
        return _element_at(lw, base, idx, node.index.span, span)
    if isinstance(t, Texture):
        if t.multisample or t.shape == "Cube":
            how = "Load(coord, sampleIndex)" if t.multisample else "Sample with a direction"
            lw.diags.error(f"'{t}' cannot be indexed; use {how}", node.base.span or span)
            return error_expr(span)
        n = size_count(t)
        coord = coerce(idx, UINT if n == 1 else vector(ScalarKind.UINT, n), lw.diags,
                       node.index.span)
        if is_error(coord):
            return coord
        if t.writable:
            return ir.Index(base, coord, t.element, span)
        # A read-only texture's operator[] is Load at mip 0.
        icoord = coerce(coord, _ivec(n), lw.diags, node.index.span)
        parts = (icoord, ir.Literal(INT, 0, span))
        return ir.Intrinsic("Load", (base, ir.Construct(_ivec(n + 1), parts, span)), t.element,
                            span)
    lw.diags.error(f"cannot index a value of type '{t}'", node.base.span or span)
    return error_expr(span)


def member(lw, obj: ir.Expr, name: str, node: ast.Member) -> ir.Expr:
    """`tex.Length` (D3D10's size property: the mip-0 size, as GetDimensions gives it)."""
    from hlslc.front.expr import tail_span

    t = obj.type
    where = tail_span(node.span, name)
    if name == "Length" and isinstance(t, Texture):
        n = size_count(t)
        ops = (obj,) if t.multisample or t.writable else (obj, ir.Literal(UINT, 0, node.span))
        return ir.Intrinsic("TextureSize", ops, UINT if n == 1 else vector(ScalarKind.UINT, n),
                            node.span)
    if name == "Length" and isinstance(t, Buffer) and t.kind != "byteaddress":
        return ir.Intrinsic("BufferLength", (obj,), UINT, node.span)
    if name in ("mips", "sample") and isinstance(t, Texture):
        lw.diags.error(f"'{t}.{name}[...][...]' is not supported yet; use Load", where)
        return error_expr(node.span)
    lw.diags.error(f"no member named '{name}' in '{t}'", where)
    return error_expr(node.span)


# --- GetDimensions -----------------------------------------------------------------------------


def _get_dimensions(lw, obj: ir.Expr, node: ast.MethodCall, where) -> ir.Expr:
    t = obj.type
    spans = [a.span for a in node.args]
    n = len(node.args)
    mip: ir.Expr | None = None
    if isinstance(t, Texture):
        size = size_count(t)
        extra = 1 if t.multisample else 0  # the sample count
        plain = size + extra
        with_mip = not t.multisample and not t.writable and n == size + 2
        if n != plain and not with_mip:
            counts = f"{plain}" + ("" if t.multisample or t.writable else f" or {size + 2}")
            lw.diags.error(f"'GetDimensions' on '{t}' takes {counts} arguments, not {n}", where)
            for a in node.args:
                lw.expr(a)
            return error_expr(node.span)
        rest = list(node.args)
        if with_mip:
            mip = coerce(lw.expr(rest[0]), UINT, lw.diags, spans[0])
            rest = rest[1:]
            spans = spans[1:]
        targets = [lw._target(a) for a in rest]
        if (mip is not None and is_error(mip)) or any(is_error(x) for x in targets):
            return error_expr(node.span)
        ops = (obj,) if mip is None else (obj, mip)
        st = UINT if size == 1 else vector(ScalarKind.UINT, size)
        dims = ir.Intrinsic("TextureSize", ops, st, node.span)
        values = [dims if size == 1 else ir.Swizzle(dims, (i,), UINT, node.span)
                  for i in range(size)]
        if t.multisample:
            values.append(ir.Intrinsic("TextureSamples", (obj,), UINT, node.span))
        if with_mip:
            values.append(ir.Intrinsic("TextureLevels", (obj,), UINT, node.span))
    elif isinstance(t, Buffer):
        want = 2 if t.kind == "structured" else 1
        if n != want:
            lw.diags.error(f"'GetDimensions' on '{t}' takes {want} {_plural(want)}, not {n}",
                           where)
            return error_expr(node.span)
        targets = [lw._target(a) for a in node.args]
        if any(is_error(x) for x in targets):
            return error_expr(node.span)
        values = [ir.Intrinsic("BufferLength", (obj,), UINT, node.span)]
        if t.kind == "structured":
            from hlslc.layout import structured_stride

            values.append(ir.Literal(UINT, structured_stride(t.element), node.span))
    else:
        lw.diags.error(f"no member function 'GetDimensions' in '{t}'", where)
        return error_expr(node.span)
    for target, value, span in zip(targets, values, spans, strict=True):
        tt = target.type
        if not (isinstance(tt, (Scalar, Vector)) and is_numeric(tt)) or (
                isinstance(tt, Vector) and tt.size != 1) or isinstance(tt, Struct):
            lw.diags.error(f"'GetDimensions' writes a scalar, not '{tt}'", span)
            continue
        v = coerce(value, tt, lw.diags, span, explicit=True)
        if not is_error(v):
            lw.emit(ir.Assign(target, v, node.span))
    return ir.Literal(VOID, 0, node.span)


__all__ = ["FREE_FUNCTIONS", "STRUCT_ERROR", "check_stages", "declare", "free_call", "index",
           "is_resource_base", "local_error", "member", "method_call", "resource_type",
           "resources"]
