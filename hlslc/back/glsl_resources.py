"""GLSL textures, samplers and buffers: combined samplers, images, storage buffers, methods.

Stage: part of the GLSL backend (`hlslc.back.glsl`); docs/glsl.md ("Textures") is the user's
view.  After `passes.resource_args` every resource operand is rooted at a RESOURCE global, so
the writer can see, before it writes any function, every (texture, sampler) pair the module
samples with.  `ResourceWriter.scan` collects them and declares:

* one combined sampler per pair actually used, `uniform sampler2D gDiffuseMap_gsamLinear;`
  (a `*Shadow` sampler for SampleCmp, an array for an array of textures), and one per texture
  read without a sampler (Load, operator[], GetDimensions), named after the texture;
* `samplerBuffer` for `Buffer<T>`, `image*` (with a 32-bit format from the element type) for
  RW textures;
* a std430 `uint` word array for every structured and byte-address buffer, read and written
  through accessors that decode exactly the D3D structured layout (`layout.layout_structured`:
  tightly packed, 4-byte aligned), which std430 cannot express (`float3` then `float`).

Bindings are deterministic: texture units go to the combined samplers in the order (texture
declaration, sampler declaration), then to typed buffers; image units and storage-buffer
bindings follow declaration order.  Every one is reported in `GlslShader.resources`
(`ResourceBinding`) and in the reflection comment.  D3D texture coordinates need no flip when
textures are uploaded row 0 first (docs/glsl.md).

Invariants: nothing is declared that the module does not use; what GLSL 4.30 cannot express
(a dynamically indexed sampler array of samplers, Texture2DMS sample counts before 4.50) is a
`CompileError` with the HLSL span, or an `#extension` the writer adds.
"""

from __future__ import annotations

from hlslc.ir import nodes as ir
from hlslc.ir.intrinsics import RESOURCE_METHODS
from hlslc.ir.types import (
    Array,
    Buffer,
    Matrix,
    Sampler,
    Scalar,
    ScalarKind,
    Struct,
    Texture,
    Vector,
    array_base,
    array_dims,
    coord_size,
    scalar_of,
)
from hlslc.ir.walk import nodes
from hlslc.layout import TypeLayout, layout_structured
from hlslc.record import Record

_COMP = "xyzw"
_ATOM = 16
_SAMPLER_SHAPES = {("1D", False): "1D", ("1D", True): "1DArray", ("2D", False): "2D",
                   ("2D", True): "2DArray", ("3D", False): "3D", ("Cube", False): "Cube",
                   ("Cube", True): "CubeArray"}
_PREFIX = {ScalarKind.INT: "i", ScalarKind.UINT: "u"}
_FORMATS = {ScalarKind.FLOAT: ("r32f", "rg32f", "rgba32f", "rgba32f"),
            ScalarKind.HALF: ("r32f", "rg32f", "rgba32f", "rgba32f"),
            ScalarKind.INT: ("r32i", "rg32i", "rgba32i", "rgba32i"),
            ScalarKind.UINT: ("r32ui", "rg32ui", "rgba32ui", "rgba32ui")}
_IMPLICIT_LOD = ("Sample", "SampleBias", "SampleCmp", "CalculateLevelOfDetail",
                 "CalculateLevelOfDetailUnclamped")
_GATHER_COMPONENT = {"GatherGreen": 1, "GatherBlue": 2, "GatherAlpha": 3}


class ResourceBinding(Record, frozen=False):
    """One GLSL object a resource became (reflection): `name` the HLSL texture/buffer,
    `sampler` the HLSL sampler of a combined sampler (None for texture-only, images and
    buffers), `kind` the HLSL type, `register`/`space` as declared, `glsl`/`glsl_type` the
    declaration, `binding` the texture unit, image unit or storage-buffer binding (`unit`
    says which), `count` the array length (units taken)."""

    name: str
    kind: str
    register: str | None
    space: int
    glsl: str
    glsl_type: str
    binding: int
    unit: str  # 'texture' | 'image' | 'storage'
    sampler: str | None = None
    sampler_register: str | None = None
    count: int = 1
    shadow: bool = False
    stride: int | None = None  # structured buffers: bytes per element

    def as_dict(self) -> dict:
        return {k: getattr(self, k) for k in ("name", "kind", "register", "space", "sampler",
                                              "sampler_register", "glsl", "glsl_type",
                                              "unit", "binding", "count", "shadow", "stride")}


def _root(e: ir.Expr) -> tuple[ir.Var | None, list[ir.Expr]]:
    """The RESOURCE global under a resource operand and its indices, outermost first."""
    idx: list[ir.Expr] = []
    while isinstance(e, ir.Index) and isinstance(array_base(e.base.type), (Texture, Sampler,
                                                                           Buffer)) \
            and isinstance(e.base.type, Array):
        idx.append(e.index)
        e = e.base
    if isinstance(e, ir.Load) and e.var.kind is ir.VarKind.RESOURCE:
        return e.var, idx[::-1]
    return None, []


def _reg(r: ir.ResourceGlobal) -> str | None:
    return None if r.register is None else f"{r.register[0]}{r.register[1]}"


class ResourceWriter:
    """Declarations and expressions for the resources of one module (see the docstring)."""

    def __init__(self, w) -> None:
        self.w = w  # the GlslWriter (ExprWriter): expr, type_name, error, helpers, names
        self.decls: list[str] = []
        self.extensions: list[str] = []
        self.bindings: list[ResourceBinding] = []
        self.by_var = {r.var: r for r in w.m.resources}
        self.order = {r.var: i for i, r in enumerate(w.m.resources)}
        self.combined: dict[tuple, str] = {}  # (texture var, sampler var, sampler idx, shadow)
        self.images: dict[ir.Var, str] = {}
        self.words: dict[ir.Var, str] = {}  # storage buffers -> their uint array
        self.typed: dict[ir.Var, str] = {}

    # --- the scan: what the module uses --------------------------------------------------------

    def scan(self) -> None:
        m = self.w.m
        pairs: set[tuple] = set()
        textures_alone: set[ir.Var] = set()
        buffers: set[ir.Var] = set()
        roots = [f.body for f in m.functions] + [g.init for g in m.globals if g.init]
        for root in roots:
            for e in nodes(root):
                if isinstance(e, ir.Intrinsic) and e.name in RESOURCE_METHODS:
                    self._scan_method(e, pairs, textures_alone, buffers)
                elif isinstance(e, ir.Index) and isinstance(e.base.type, (Buffer, Texture)):
                    var, _ = _root(e.base)
                    if var is not None:
                        buffers.add(var)
        namer = self.w.globals
        unit = 0
        keys = sorted(pairs | {(t, None, None, False) for t in textures_alone},
                      key=lambda k: (self.order[k[0]], -1 if k[1] is None else self.order[k[1]],
                                     -1 if k[2] is None else k[2], k[3]))
        for tex, samp, sidx, shadow in keys:
            r = self.by_var[tex]
            t: Texture = array_base(tex.type)  # type: ignore[assignment]
            if t.writable:
                continue
            base = tex.name if samp is None else f"{tex.name}_{samp.name}" + (
                f"{sidx}" if sidx is not None else "")
            name = namer.generated(base)
            gtype = self._sampler_type(t, shadow)
            dims = array_dims(tex.type)
            count = 1
            for n in dims:
                count *= n
            suffix = "".join(f"[{n}]" for n in dims)
            self.decls.append(f"layout(binding = {unit}) uniform {gtype} {name}{suffix};")
            sr = self.by_var.get(samp) if samp is not None else None
            self.bindings.append(ResourceBinding(
                tex.name, t.hlsl, _reg(r), r.space, name, gtype, unit, "texture",
                sampler=None if samp is None else samp.name + (
                    f"[{sidx}]" if sidx is not None else ""),
                sampler_register=_reg(sr) if sr is not None else None, count=count,
                shadow=shadow))
            self.combined[(tex, samp, sidx, shadow)] = name
            unit += count
        image_unit = 0
        storage = 0
        for r in m.resources:
            v = r.var
            t = array_base(v.type)
            dims = array_dims(v.type)
            if dims and v in buffers:  # arrays of buffers or of RW textures
                self.w.error(f"arrays of '{t}' are not supported", r.span)
                continue
            rw_typed = isinstance(t, Buffer) and t.kind == "typed" and t.writable
            if (isinstance(t, Texture) and t.writable or rw_typed) and (
                    v in buffers or v in textures_alone):
                name = namer.generated(v.name)
                fmt = _FORMATS[scalar_of(t.element).kind][_size(t.element) - 1]
                shape = "Buffer" if rw_typed else _SAMPLER_SHAPES[(t.shape, t.arrayed)]
                gtype = f"{_PREFIX.get(scalar_of(t.element).kind, '')}image{shape}"
                self.decls.append(f"layout(binding = {image_unit}, {fmt}) uniform {gtype} "
                                  f"{name};")
                self.bindings.append(ResourceBinding(v.name, t.hlsl, _reg(r), r.space, name,
                                                     gtype, image_unit, "image"))
                self.images[v] = name
                image_unit += 1
            elif isinstance(t, Buffer) and t.kind == "typed" and v in buffers:
                name = namer.generated(v.name)
                gtype = f"{_PREFIX.get(scalar_of(t.element).kind, '')}samplerBuffer"
                self.decls.append(f"layout(binding = {unit}) uniform {gtype} {name};")
                self.bindings.append(ResourceBinding(v.name, t.hlsl, _reg(r), r.space, name,
                                                     gtype, unit, "texture"))
                self.typed[v] = name
                unit += 1
            elif isinstance(t, Buffer) and v in buffers:
                block = namer.generated(f"{v.name}_block")
                words = namer.generated(f"{v.name}_words")
                ro = "" if t.writable else "readonly "
                self.decls.append(f"layout(std430, binding = {storage}) {ro}buffer {block}\n"
                                  f"{{\n    uint {words}[];\n}};\n")
                stride = None
                if t.kind == "structured":
                    stride = layout_structured(t.element).size
                self.bindings.append(ResourceBinding(v.name, t.hlsl, _reg(r), r.space, block,
                                                     "buffer", storage, "storage",
                                                     stride=stride))
                self.words[v] = words
                storage += 1

    def _scan_method(self, e: ir.Intrinsic, pairs, alone, buffers) -> None:
        var, _ = _root(e.args[0])
        if var is None:
            self.w.error(f"'{e.name}' of a resource that is not a global", e.span)
            return
        t = array_base(var.type)
        if isinstance(t, Buffer):
            buffers.add(var)
            return
        if isinstance(t, Texture) and t.writable:
            buffers.add(var)
            return
        if len(e.args) > 1 and isinstance(e.args[1].type, Sampler):
            svar, sidx = _root(e.args[1])
            if svar is None:
                self.w.error("a sampler that is not a global", e.span)
                return
            k = None
            if sidx:
                if len(sidx) != 1 or not isinstance(sidx[0], ir.Literal):
                    self.w.error("a sampler array indexed by a non-constant: GLSL combined "
                                 "samplers need each (texture, sampler) pair known", e.span)
                    return
                k = int(sidx[0].value)
            pairs.add((var, svar, k, e.name.startswith(("SampleCmp", "GatherCmp"))))
        else:
            alone.add(var)

    @staticmethod
    def _sampler_type(t: Texture, shadow: bool) -> str:
        prefix = _PREFIX.get(scalar_of(t.element).kind, "")
        shape = _SAMPLER_SHAPES[(t.shape, t.arrayed)]
        if t.multisample:
            shape = "2DMSArray" if t.arrayed else "2DMS"
        return f"{prefix}sampler{shape}{'Shadow' if shadow else ''}"

    # --- references ----------------------------------------------------------------------------

    def _ref(self, tex: ir.Expr, samp: ir.Expr | None, shadow: bool) -> str:
        var, idx = _root(tex)
        svar, sk = (None, None)
        if samp is not None:
            svar, sidx = _root(samp)
            sk = int(sidx[0].value) if sidx else None
        name = self.combined.get((var, svar, sk, shadow))
        if name is None:
            return self.w.error("a texture the resource scan did not see", tex.span)
        return name + "".join(f"[{self.w.expr(i)}]" for i in idx)

    # --- expressions ---------------------------------------------------------------------------

    def intrinsic(self, e: ir.Intrinsic) -> tuple[str, int]:
        name = e.name
        a = e.args
        w = self.w
        t = array_base(a[0].type)
        if name in _IMPLICIT_LOD and w.m.stage != "ps" and w.main is not None:
            return w.error(f"'{name}' needs a pixel shader's derivatives (the GL compute eval "
                           "wrapper has none; use SampleLevel)", e.span), _ATOM
        if isinstance(t, Buffer):
            return self._buffer_method(e, t), _ATOM
        if isinstance(t, Texture) and t.writable:
            img = self._image(a[0])
            if name == "Load":
                return self._truncate(f"imageLoad({img}, {w.expr(a[1])})", t.element), _ATOM
            if name == "TextureSize":
                return self._usize(f"imageSize({img})", t), _ATOM
            return w.error(f"'{name}' on '{t}'", e.span), _ATOM
        assert isinstance(t, Texture)
        x = w.expr
        if name in ("Sample", "SampleBias", "SampleLevel", "SampleGrad", "Gather"):
            s = self._ref(a[0], a[1], False)
            coord = x(a[2])
            extra = {"Sample": 0, "SampleBias": 1, "SampleLevel": 1, "SampleGrad": 2,
                     "Gather": 0}[name]
            more = [x(v) for v in a[3:3 + extra]]
            off = [x(a[3 + extra])] if len(a) > 3 + extra else []
            fn = {"Sample": "texture", "SampleBias": "texture", "SampleLevel": "textureLod",
                  "SampleGrad": "textureGrad", "Gather": "textureGather"}[name]
            if off:
                fn = {"texture": "textureOffset", "textureLod": "textureLodOffset",
                      "textureGrad": "textureGradOffset",
                      "textureGather": "textureGatherOffset"}[fn]
            if name == "SampleBias":  # texture[Offset](s, P, [offset,] bias)
                args = [s, coord, *off, *more]
            else:
                args = [s, coord, *more, *off]
            text = f"{fn}({', '.join(args)})"
            return (text if name == "Gather" else self._truncate(text, t.element)), _ATOM
        if name in _GATHER_COMPONENT:
            s = self._ref(a[0], a[1], False)
            args = [s, x(a[2]), *[x(v) for v in a[3:]], str(_GATHER_COMPONENT[name])]
            fn = "textureGatherOffset" if len(a) > 3 else "textureGather"
            return f"{fn}({', '.join(args)})", _ATOM
        if name == "GatherCmp":
            s = self._ref(a[0], a[1], True)
            args = [s, x(a[2]), x(a[3]), *[x(v) for v in a[4:]]]
            fn = "textureGatherOffset" if len(a) > 4 else "textureGather"
            return f"{fn}({', '.join(args)})", _ATOM
        if name.startswith("CalculateLevelOfDetail"):
            # textureQueryLod: x the level that would be accessed (clamped), y the computed
            # LOD before clamping; P without the array layer.
            s = self._ref(a[0], a[1], False)
            n = coord_size(t) - (1 if t.arrayed else 0)
            p = w._p(a[2], _ATOM - 1)
            p = p if n == coord_size(t) else f"{p}.{_COMP[:n]}"
            comp = "y" if name.endswith("Unclamped") else "x"
            return f"textureQueryLod({s}, {p}).{comp}", _ATOM
        if name in ("SampleCmp", "SampleCmpLevelZero"):
            return self._compare(e, t), _ATOM
        if name == "Load":
            return self._load(e, t), _ATOM
        if name == "LoadMS":
            s = self._ref(a[0], None, False)
            off = ""
            if len(a) > 3:
                return w.error("Load with an offset on a multisample texture", e.span), _ATOM
            return self._truncate(f"texelFetch({s}, {x(a[1])}, {x(a[2])}{off})",
                                  t.element), _ATOM
        if name == "TextureSize":
            s = self._ref(a[0], None, False)
            lod = f", int({x(a[1])})" if len(a) > 1 else ("" if t.multisample else ", 0")
            return self._usize(f"textureSize({s}{lod})", t), _ATOM
        if name == "TextureLevels":
            return f"uint(textureQueryLevels({self._ref(a[0], None, False)}))", _ATOM
        if name == "TextureSamples":
            if w.version < 450:
                ext = "#extension GL_ARB_shader_texture_image_samples : require"
                if ext not in self.extensions:
                    self.extensions.append(ext)
            return f"uint(textureSamples({self._ref(a[0], None, False)}))", _ATOM
        return w.error(f"resource method '{name}' on '{t}'", e.span), _ATOM

    def _image(self, e: ir.Expr) -> str:
        var, idx = _root(e)
        return self.images[var] + "".join(f"[{self.w.expr(i)}]" for i in idx)

    def _truncate(self, text: str, element) -> str:
        n = _size(element)
        return text if n == 4 else f"{text}.{_COMP[:n]}"

    def _usize(self, text: str, t: Texture) -> str:
        from hlslc.ir.types import size_count

        n = size_count(t)
        return f"uint({text})" if n == 1 else f"uvec{n}({text})"

    def _compare(self, e: ir.Intrinsic, t: Texture) -> str:
        w, a = self.w, e.args
        x = w.expr
        s = self._ref(a[0], a[1], True)
        coord, ref = x(a[2]), x(a[3])
        off = [x(a[4])] if len(a) > 4 else []
        level0 = e.name == "SampleCmpLevelZero"
        shape = (t.shape, t.arrayed)
        if shape == ("Cube", True):
            if level0:
                return w.error("SampleCmpLevelZero on a cube array (GLSL has no explicit-LOD "
                               "shadow lookup for samplerCubeArrayShadow)", e.span)
            return f"texture({s}, {coord}, {ref})"
        packed = {("1D", False): f"vec3({coord}, 0.0, {ref})",
                  ("1D", True): f"vec3({coord}, {ref})",
                  ("2D", False): f"vec3({coord}, {ref})",
                  ("2D", True): f"vec4({coord}, {ref})",
                  ("Cube", False): f"vec4({coord}, {ref})"}[shape]
        if not level0:
            fn = "textureOffset" if off else "texture"
            return f"{fn}({', '.join([s, packed, *off])})"
        if shape in (("1D", False), ("2D", False), ("1D", True)):
            fn = "textureLodOffset" if off else "textureLod"
            return f"{fn}({', '.join([s, packed, '0.0', *off])})"
        zero = "vec3(0.0)" if t.shape == "Cube" else "vec2(0.0)"
        fn = "textureGradOffset" if off else "textureGrad"
        return f"{fn}({', '.join([s, packed, zero, zero, *off])})"

    def _load(self, e: ir.Intrinsic, t: Texture) -> str:
        w, a = self.w, e.args
        s = self._ref(a[0], None, False)
        coord = a[1]
        from hlslc.ir.types import size_count

        n = size_count(t)
        off = [w.expr(a[2])] if len(a) > 2 else []
        if isinstance(coord, ir.Construct) and len(coord.args) == 2 and \
                isinstance(coord.args[1].type, Scalar):
            p, lod = w.expr(coord.args[0]), w.expr(coord.args[1])
        else:
            c = w._p(coord, _ATOM - 1)
            p, lod = (f"{c}.x" if n == 1 else f"{c}.{_COMP[:n]}"), f"{c}.{_COMP[n]}"
        fn = "texelFetchOffset" if off else "texelFetch"
        return self._truncate(f"{fn}({', '.join([s, p, lod, *off])})", t.element)

    # --- buffers -------------------------------------------------------------------------------

    def _buffer_method(self, e: ir.Intrinsic, t: Buffer) -> str:
        w, a = self.w, e.args
        var, _ = _root(a[0])
        if e.name == "BufferLength":
            if t.kind == "typed":
                if t.writable:
                    return f"uint(imageSize({self.images[var]}))"
                return f"uint(textureSize({self.typed[var]}))"
            words = f"uint({self.words[var]}.length())"
            if t.kind == "byteaddress":
                return f"({words} * 4u)"
            stride = layout_structured(t.element).size // 4
            return f"({words} / {stride}u)"
        if e.name == "LoadBytes":
            n = _size(e.type)
            words = self.words[var]
            items = [f"{words}[k + {i}u]" if i else f"{words}[k]" for i in range(n)]
            body = "uint k = a >> 2u;\n    return " + (
                f"{items[0]};" if n == 1 else f"uvec{n}({', '.join(items)});")
            ret = "uint" if n == 1 else f"uvec{n}"
            fn = w.helpers.define(f"hlsl_load{n}_{words}", ret, [("uint", "a")], body)
            return f"{fn}({w.expr(a[1])})"
        return w.error(f"'{e.name}' on '{t}'", e.span)

    def element_read(self, e: ir.Expr) -> tuple[str, int] | None:
        """A read rooted at an element of a buffer or RW texture (`sbuf[i].m`), or None."""
        path = self._element_path(e)
        if path is None:
            return None
        buf, index, steps = path
        var, _ = _root(buf)
        t = array_base(buf.type)
        w = self.w
        if isinstance(t, Texture) or (t.kind == "typed" and t.writable):  # an image texel
            if steps:
                return None
            return self._truncate(f"imageLoad({self._image(buf)}, {self._icoord(index)})",
                                  t.element), _ATOM
        if t.kind == "byteaddress":  # the word at a byte address (RW Store* targets)
            return f"{self.words[var]}[{w._p(index, 13)} >> 2u]", _ATOM
        if t.kind == "typed":
            if steps:
                return None
            return self._truncate(f"texelFetch({self.typed[var]}, int({w.expr(index)}))",
                                  t.element), _ATOM
        name, args, tl, off = self._accessor_path(var, t, index, steps)
        key = ("sbuf-read", var.name, tuple(k if k == "i" else v for k, v in steps))
        if key not in w.accessors:
            fname = w.globals.fresh(name, report=False)
            params = ", ".join(f"int {p}" for p in off.params)
            w.accessors[key] = (fname, f"{w.type_name(tl.type)} {fname}({params})\n{{\n"
                                f"    return {self._decode(tl, off, e.span)};\n}}\n")
        return f"{w.accessors[key][0]}({', '.join(args)})", _ATOM

    def _icoord(self, index: ir.Expr) -> str:
        t = index.type
        text = self.w.expr(index)
        if scalar_of(t).kind is ScalarKind.INT:
            return text
        n = t.size if isinstance(t, Vector) else 1
        return f"int({text})" if n == 1 else f"ivec{n}({text})"

    @staticmethod
    def _element_path(e: ir.Expr):
        steps = []
        while True:
            if isinstance(e, ir.Member):
                steps.append(("m", e.name))
                e = e.base
            elif isinstance(e, ir.Index) and isinstance(e.base.type, (Buffer, Texture)):
                return e.base, e.index, steps[::-1]
            elif isinstance(e, ir.Index) and isinstance(e.base.type, Array):
                steps.append(("i", e.index))
                e = e.base
            else:
                return None

    def _accessor_path(self, var, t: Buffer, index, steps):
        w = self.w
        tl = layout_structured(t.element)
        stride = tl.size // 4
        off = _Words(self.words[var], 0, (("i", stride),), ["i"])
        args = [self._int(index)]
        names = [var.name]
        for kind, val in steps:
            if kind == "m":
                st = tl.type
                fl = next(f for f in tl.fields if f.name == val)
                off = off.plus(fl.offset // 4)
                tl = fl.layout
                names.append(w.field_names.get((st.name, val), val))
            else:
                p = "jklmn"[len(off.params) - 1] if len(off.params) < 6 else f"i{len(off.params)}"
                off = off.term(p, tl.array_stride // 4)
                args.append(self._int(val))
                tl = tl.element
        return "_".join(names) + ("_at" if len(names) == 1 else ""), args, tl, off

    def _int(self, e: ir.Expr) -> str:
        text = self.w.expr(e)
        return text if scalar_of(e.type).kind is ScalarKind.INT else f"int({text})"

    def _decode(self, tl: TypeLayout, off: _Words, span=None) -> str:
        t = tl.type
        w = self.w
        base = array_base(t)
        if isinstance(base, (Scalar, Vector, Matrix)) and base.hlsl.startswith("double"):
            return w.error("double members of structured buffers are not supported", span)
        if isinstance(t, Scalar):
            return _scalar(t.kind, [off.word(0)])
        if isinstance(t, Vector):
            return _scalar(t.scalar.kind, [off.word(k) for k in range(t.size)])
        if isinstance(t, Matrix):
            count, comps = (t.rows, t.cols) if tl.major == "row" else (t.cols, t.rows)
            ms = tl.matrix_stride // 4
            vecs = [_scalar(t.scalar.kind, [off.word(i * ms + k) for k in range(comps)])
                    for i in range(count)]
            gl = w.type_name(t)
            if t.rows >= 2 and t.cols >= 2:
                if tl.major == "row":
                    return f"{gl}({', '.join(vecs)})"
                return f"transpose(mat{t.cols}x{t.rows}({', '.join(vecs)}))"
            return vecs[0] if count == 1 else f"{gl}({', '.join(vecs)})"
        if isinstance(t, Array):
            st = tl.array_stride // 4
            items = [self._decode(tl.element, off.plus(k * st), span) for k in range(t.length)]
            return f"{w.type_name(t)}({', '.join(items)})"
        if isinstance(t, Struct):
            items = [self._decode(f.layout, off.plus(f.offset // 4), span) for f in tl.fields]
            return f"{w.type_name(t)}({', '.join(items)})"
        return w.error(f"cannot read '{t}' from a structured buffer", span)

    # --- writes --------------------------------------------------------------------------------

    def store(self, s: ir.Assign) -> str | None:
        """The GLSL statement of an assignment into a RW buffer or texture, or None."""
        target = s.target
        comps = None  # the written components of a vector (or words of a matrix row)
        row = None
        if isinstance(target, ir.Swizzle):
            comps = target.components
            target = target.base
        if isinstance(target, ir.Index) and isinstance(target.base.type, (Vector, Matrix)) \
                and comps is None:
            k = target.index
            if self._element_path(target.base) is None:
                return None
            if not isinstance(k, ir.Literal):
                return self.w.error("a dynamically indexed component written into a "
                                    "structured buffer element", s.span)
            if isinstance(target.base.type, Vector):
                comps = (int(k.value),)
            else:
                row = int(k.value)
            target = target.base
        path = self._element_path(target)
        if path is None:
            return None
        buf, index, steps = path
        var, _ = _root(buf)
        t = array_base(buf.type)
        w = self.w
        value = w.expr(s.value)
        if isinstance(t, Buffer) and t.kind == "byteaddress":
            return f"{self.words[var]}[{w._p(index, 13)} >> 2u] = {value};"
        if isinstance(t, Texture) or t.kind == "typed":
            if steps or comps is not None:
                return w.error("a partial write of a RW texture element (write the whole "
                               "element)", s.span)
            n = _size(t.element)
            kind = scalar_of(t.element).kind
            vec = f"{_PREFIX.get(kind, '')}vec4"
            zero = {"i": "0", "u": "0u"}.get(_PREFIX.get(kind, ""), "0.0")
            pad = ", " + ", ".join([zero] * (4 - n)) if n > 1 else ""
            v = value if n == 4 else f"{vec}({value}{pad})"
            return f"imageStore({self._image(buf)}, {self._icoord(index)}, {v});"
        if t.kind != "structured":
            return w.error(f"writes to '{t}' elements", s.span)
        name, args, tl, off = self._accessor_path(var, t, index, steps)
        key = ("sbuf-write", var.name, tuple(k if k == "i" else v for k, v in steps), comps,
               row)
        vt = s.value.type
        if key not in w.accessors:
            fname = w.globals.fresh(name.removesuffix("_at") + "_store", report=False)
            params = ", ".join([f"int {p}" for p in off.params] + [f"{w.type_name(vt)} v"])
            lines = []
            if row is not None:  # M[row] = v: the row's components, wherever M keeps them
                mt = tl.type
                ms = tl.matrix_stride // 4
                for c in range(mt.cols):
                    i, k = (row, c) if tl.major == "row" else (c, row)
                    src = "v" if mt.cols == 1 else f"v.{_COMP[c]}"
                    lines.append(f"{off.word(i * ms + k)} = {_encode(mt.scalar.kind, src)};")
            elif comps is not None:
                kind = scalar_of(vt).kind
                for j, c in enumerate(comps):
                    src = "v" if len(comps) == 1 else f"v.{_COMP[j]}"
                    lines.append(f"{off.word(c)} = {_encode(kind, src)};")
            else:
                self._encode_all(tl, off, "v", lines)
            body = "\n    ".join(lines)
            w.accessors[key] = (fname, f"void {fname}({params})\n{{\n    {body}\n}}\n")
        return f"{w.accessors[key][0]}({', '.join([*args, value])});"

    def _encode_all(self, tl: TypeLayout, off: _Words, src: str, lines: list[str]) -> None:
        t = tl.type
        if isinstance(t, Scalar):
            lines.append(f"{off.word(0)} = {_encode(t.kind, src)};")
        elif isinstance(t, Vector):
            for k in range(t.size):
                lines.append(f"{off.word(k)} = {_encode(t.scalar.kind, f'{src}.{_COMP[k]}')};")
        elif isinstance(t, Matrix):
            ms = tl.matrix_stride // 4
            flat = t.rows == 1 or t.cols == 1
            for r in range(t.rows):
                for c in range(t.cols):
                    i, k = (r, c) if tl.major == "row" else (c, r)
                    el = (f"{src}[{r}][{c}]" if not flat else
                          (src if t.rows * t.cols == 1 else f"{src}.{_COMP[r * t.cols + c]}"))
                    lines.append(f"{off.word(i * ms + k)} = {_encode(t.scalar.kind, el)};")
        elif isinstance(t, Array):
            st = tl.array_stride // 4
            for k in range(t.length):
                self._encode_all(tl.element, off.plus(k * st), f"{src}[{k}]", lines)
        elif isinstance(t, Struct):
            for f in tl.fields:
                fname = self.w.field_names.get((t.name, f.name), f.name)
                self._encode_all(f.layout, off.plus(f.offset // 4), f"{src}.{fname}", lines)


class _Words:
    """A word offset into a storage buffer: constant + (parameter, stride) terms."""

    def __init__(self, array: str, const: int, terms, params) -> None:
        self.array, self.const, self.terms, self.params = array, const, tuple(terms), params

    def plus(self, n: int) -> _Words:
        return _Words(self.array, self.const + n, self.terms, self.params)

    def term(self, name: str, stride: int) -> _Words:
        return _Words(self.array, self.const, (*self.terms, (name, stride)), [*self.params, name])

    def word(self, k: int) -> str:
        parts = [p if s == 1 else f"{p} * {s}" for p, s in self.terms]
        c = self.const + k
        if c or not parts:
            parts.append(str(c))
        return f"{self.array}[{' + '.join(parts)}]"


def _size(t) -> int:
    return t.size if isinstance(t, Vector) else 1


def _scalar(kind: ScalarKind, words: list[str]) -> str:
    n = len(words)
    w = words[0] if n == 1 else f"uvec{n}({', '.join(words)})"
    if kind in (ScalarKind.FLOAT, ScalarKind.HALF):
        return f"uintBitsToFloat({w})"
    if kind is ScalarKind.INT:
        return f"int({w})" if n == 1 else f"ivec{n}({w})"
    if kind is ScalarKind.UINT:
        return w
    return f"({w} != 0u)" if n == 1 else f"notEqual({w}, uvec{n}(0u))"


def _encode(kind: ScalarKind, src: str) -> str:
    if kind in (ScalarKind.FLOAT, ScalarKind.HALF):
        return f"floatBitsToUint({src})"
    if kind is ScalarKind.INT:
        return f"uint({src})"
    if kind is ScalarKind.UINT:
        return src
    return f"({src} ? 1u : 0u)"


def reflection_lines(bindings: list[ResourceBinding]) -> list[str]:
    out = []
    for b in bindings:
        reg = f" ({b.register}{', space' + str(b.space) if b.space else ''})" if b.register \
            else ""
        what = f"{b.kind} {b.name}{reg}"
        if b.sampler is not None:
            sreg = f" ({b.sampler_register})" if b.sampler_register else ""
            what += f" + {b.sampler}{sreg}"
        arr = f"[{b.count}]" if b.count > 1 else ""
        lines = f"//   {b.unit} {b.binding}: {what} -> {b.glsl_type} {b.glsl}{arr}"
        if b.stride is not None:
            lines += f" (structured, stride {b.stride})"
        out.append(lines)
    return out
