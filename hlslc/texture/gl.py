"""OpenGL texture and sampler objects that match hlslc.texture's Texture and SamplerDesc.

Stage: runtime library (textures), used by the GL runtime and the GL agreement tests.
moderngl covers 2D/3D/cube/array textures but not 1D ones, mirror wrap modes, LOD bias or
per-sampler border colours, so the objects are made with the GL entry points themselves
(through ctypes and eglGetProcAddress, on the current moderngl context): every level is
uploaded as the *stored codes* (the same bytes the NumPy reference decodes), so both sides
start from identical texels.

The D3D -> GL mapping:

* Filter: MIN/MAG point|linear -> GL_NEAREST|GL_LINEAR, MIP point|linear ->
  *_MIPMAP_NEAREST|*_MIPMAP_LINEAR; ANISOTROPIC -> LINEAR_MIPMAP_LINEAR with
  GL_TEXTURE_MAX_ANISOTROPY 1, the reference's documented fallback; COMPARISON_* ->
  GL_COMPARE_REF_TO_TEXTURE with ComparisonFunc (both compare `reference OP texel`);
  MINIMUM_*/MAXIMUM_* -> GL_TEXTURE_REDUCTION_MODE_ARB = GL_MIN/GL_MAX
  (ARB_texture_filter_minmax; a clear error on a driver without it).
* AddressU/V/W: WRAP -> GL_REPEAT, MIRROR -> GL_MIRRORED_REPEAT, CLAMP -> GL_CLAMP_TO_EDGE,
  BORDER -> GL_CLAMP_TO_BORDER, MIRROR_ONCE -> GL_MIRROR_CLAMP_TO_EDGE (GL 4.4 core).
* MipLODBias -> GL_TEXTURE_LOD_BIAS, MinLOD/MaxLOD -> GL_TEXTURE_MIN/MAX_LOD, BorderColor ->
  GL_TEXTURE_BORDER_COLOR.
* Cube maps: GL_TEXTURE_CUBE_MAP_SEAMLESS is enabled (D3D10+ filtering across cube edges is
  seamless, 7.18.12).  Faces upload in D3D's order, which is GL's (+X, -X, +Y, -Y, +Z, -Z), and
  row 0 of every image is t = 0 in GL as it is v = 0 in D3D, so no flip is needed.

Known differences the tests measure (docs/textures.md): GL picks magnification when
LOD <= 0.5 for MAG_LINEAR with a MIN_POINT_MIP_* filter (D3D: LOD <= 0); GL's nearest mip is
ceil(LOD + 0.5) - 1 (D3D: floor(LOD + 0.5) in 8.8 fixed point); array slices round as
floor(r + 0.5) in GL (D3D: to nearest even).

Invariants: objects belong to the context current when they were made; `release()` frees them.
"""

from __future__ import annotations

import ctypes

import numpy as np

from hlslc.texture.sampler import SamplerDesc
from hlslc.texture.texture import Texture

# (internal format, format, type) per DXGI format name
GL_FORMATS = {
    "R8_UNORM": (0x8229, 0x1903, 0x1401), "R8G8_UNORM": (0x822B, 0x8227, 0x1401),
    "R8G8B8A8_UNORM": (0x8058, 0x1908, 0x1401),
    "R8G8B8A8_UNORM_SRGB": (0x8C43, 0x1908, 0x1401),
    "R8_SNORM": (0x8F94, 0x1903, 0x1400), "R8G8_SNORM": (0x8F95, 0x8227, 0x1400),
    "R8G8B8A8_SNORM": (0x8F97, 0x1908, 0x1400), "R16_UNORM": (0x822A, 0x1903, 0x1403),
    "R16_FLOAT": (0x822D, 0x1903, 0x140B), "R16G16_FLOAT": (0x822F, 0x8227, 0x140B),
    "R16G16B16A16_FLOAT": (0x881A, 0x1908, 0x140B), "R32_FLOAT": (0x822E, 0x1903, 0x1406),
    "R32G32_FLOAT": (0x8230, 0x8227, 0x1406), "R32G32B32A32_FLOAT": (0x8814, 0x1908, 0x1406),
    "R32_UINT": (0x8236, 0x8D94, 0x1405), "R32_SINT": (0x8235, 0x8D94, 0x1404),
    "R32G32B32A32_UINT": (0x8D70, 0x8D99, 0x1405), "R32G32B32A32_SINT": (0x8D82, 0x8D99, 0x1404),
    "D32_FLOAT": (0x8CAC, 0x1902, 0x1406), "D16_UNORM": (0x81A5, 0x1902, 0x1403),
}
TARGETS = {("1d", False): 0x0DE0, ("1d", True): 0x8C18, ("2d", False): 0x0DE1,
           ("2d", True): 0x8C1A, ("3d", False): 0x806F, ("cube", False): 0x8513,
           ("cube", True): 0x9009}
# GLSL sampler type per (kind, array) and the kind of values it returns
GLSL_SAMPLERS = {("1d", False): "sampler1D", ("1d", True): "sampler1DArray",
                 ("2d", False): "sampler2D", ("2d", True): "sampler2DArray",
                 ("3d", False): "sampler3D", ("cube", False): "samplerCube",
                 ("cube", True): "samplerCubeArray"}
WRAP = {"WRAP": 0x2901, "MIRROR": 0x8370, "CLAMP": 0x812F, "BORDER": 0x812D,
        "MIRROR_ONCE": 0x8743}
COMPARE = {"NEVER": 0x0200, "LESS": 0x0201, "EQUAL": 0x0202, "LESS_EQUAL": 0x0203,
           "GREATER": 0x0204, "NOT_EQUAL": 0x0205, "GREATER_EQUAL": 0x0206, "ALWAYS": 0x0207}
_NEAREST, _LINEAR = 0x2600, 0x2601
_MIN_FILTERS = {(False, False): 0x2700, (True, False): 0x2701, (False, True): 0x2702,
                (True, True): 0x2703}  # (min linear, mip linear)
_CUBE_SEAMLESS = 0x884F
# ARB_texture_filter_minmax: GL_TEXTURE_REDUCTION_MODE_ARB with GL_MIN / GL_MAX
_REDUCTION_MODE, _GL_MIN, _GL_MAX = 0x9366, 0x8007, 0x8008
_EXTENSIONS: dict[str, bool] = {}
SCRATCH_UNIT = 31  # texture unit used while making textures (GL 4.3 has at least 48)

_u, _i, _f, _p = ctypes.c_uint, ctypes.c_int, ctypes.c_float, ctypes.c_void_p
_SIGS = {
    "glGenTextures": (_i, ctypes.POINTER(_u)), "glDeleteTextures": (_i, ctypes.POINTER(_u)),
    "glBindTexture": (_u, _u), "glActiveTexture": (_u,), "glTexParameteri": (_u, _u, _i),
    "glTexStorage1D": (_u, _i, _u, _i), "glTexStorage2D": (_u, _i, _u, _i, _i),
    "glTexStorage3D": (_u, _i, _u, _i, _i, _i),
    "glTexSubImage1D": (_u, _i, _i, _i, _u, _u, _p),
    "glTexSubImage2D": (_u, _i, _i, _i, _i, _i, _u, _u, _p),
    "glTexSubImage3D": (_u, _i, _i, _i, _i, _i, _i, _i, _u, _u, _p),
    "glPixelStorei": (_u, _i), "glBindBuffer": (_u, _u), "glEnable": (_u,),
    "glGenSamplers": (_i, ctypes.POINTER(_u)), "glDeleteSamplers": (_i, ctypes.POINTER(_u)),
    "glBindSampler": (_u, _u), "glSamplerParameteri": (_u, _u, _i),
    "glSamplerParameterf": (_u, _u, _f), "glSamplerParameterfv": (_u, _u, ctypes.POINTER(_f)),
    "glGenBuffers": (_i, ctypes.POINTER(_u)), "glDeleteBuffers": (_i, ctypes.POINTER(_u)),
    "glBufferData": (_u, ctypes.c_ssize_t, _p, _u), "glBindBufferBase": (_u, _u, _u),
    "glGetError": (), "glGetIntegerv": (_u, ctypes.POINTER(_i)), "glGetStringi": (_u, _u),
    "glTexBuffer": (_u, _u, _u),
}
_FUNCS: dict = {}


def gl(name: str):
    """A GL entry point of the current context (EGL's proc address)."""
    fn = _FUNCS.get(name)
    if fn is None:
        egl = ctypes.CDLL("libEGL.so.1")
        egl.eglGetProcAddress.restype = ctypes.c_void_p
        egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
        addr = egl.eglGetProcAddress(name.encode())
        if not addr:
            raise RuntimeError(f"the GL driver has no {name}")
        restype = {"glGetError": _u, "glGetStringi": ctypes.c_char_p}.get(name)
        fn = ctypes.CFUNCTYPE(restype, *_SIGS[name])(addr)
        _FUNCS[name] = fn
    return fn


def _check(what: str) -> None:
    err = gl("glGetError")()
    if err:
        raise RuntimeError(f"GL error 0x{err:04X} while {what}")


class GLTexture:
    """A GL texture holding every level of a Texture."""

    def __init__(self, tex: Texture) -> None:
        if tex.format.name not in GL_FORMATS:
            raise ValueError(f"no GL format for {tex.format.name}")
        gl("glGetError")()  # clear stale errors from earlier calls
        self.texture = tex
        self._units: set[int] = set()
        self.target = TARGETS[(tex.kind, tex.array)]
        ifmt, fmt, typ = GL_FORMATS[tex.format.name]
        name = _u()
        gl("glGenTextures")(1, ctypes.byref(name))
        self.glo = name.value
        t = self.target
        # Made on a scratch unit, so that making a texture never changes what another
        # texture unit has bound (a shader's units are bound afterwards, by `bind`).
        gl("glActiveTexture")(0x84C0 + SCRATCH_UNIT)
        gl("glBindTexture")(t, self.glo)
        w, h, d = tex.size(0)
        layers = tex.codes[0].shape[0]
        if tex.kind == "1d" and not tex.array:
            gl("glTexStorage1D")(t, tex.levels, ifmt, w)
        elif tex.kind in ("2d", "cube") and not tex.array or tex.kind == "1d":
            gl("glTexStorage2D")(t, tex.levels, ifmt, w, layers if tex.kind == "1d" else h)
        else:
            gl("glTexStorage3D")(t, tex.levels, ifmt, w, h, d if tex.kind == "3d" else layers)
        _check(f"allocating a {tex.kind} {tex.format.name} texture")
        gl("glBindBuffer")(0x88EC, 0)  # no pixel unpack buffer
        gl("glPixelStorei")(0x0CF5, 1)  # GL_UNPACK_ALIGNMENT
        gl("glPixelStorei")(0x0CF2, 0)  # GL_UNPACK_ROW_LENGTH
        gl("glPixelStorei")(0x806E, 0)  # GL_UNPACK_IMAGE_HEIGHT
        for k in range(tex.levels):
            data = np.ascontiguousarray(tex.codes[k])  # (layers, depth, height, width, c)
            lw, lh, ld = tex.size(k)
            ptr = data.ctypes.data_as(_p)
            if tex.kind == "1d" and not tex.array:
                gl("glTexSubImage1D")(t, k, 0, lw, fmt, typ, ptr)
            elif tex.kind == "1d":
                gl("glTexSubImage2D")(t, k, 0, 0, lw, layers, fmt, typ, ptr)
            elif tex.kind == "2d" and not tex.array:
                gl("glTexSubImage2D")(t, k, 0, 0, lw, lh, fmt, typ, ptr)
            elif tex.kind == "cube" and not tex.array:
                for face in range(6):
                    face_data = np.ascontiguousarray(data[face])
                    gl("glTexSubImage2D")(0x8515 + face, k, 0, 0, lw, lh, fmt, typ,
                                          face_data.ctypes.data_as(_p))
            else:
                depth = ld if tex.kind == "3d" else layers
                gl("glTexSubImage3D")(t, k, 0, 0, 0, lw, lh, depth, fmt, typ, ptr)
        gl("glTexParameteri")(t, 0x813C, 0)  # GL_TEXTURE_BASE_LEVEL
        gl("glTexParameteri")(t, 0x813D, tex.levels - 1)  # GL_TEXTURE_MAX_LEVEL
        if tex.kind == "cube":
            gl("glEnable")(_CUBE_SEAMLESS)
        _check(f"uploading a {tex.kind} {tex.format.name} texture")

    @property
    def glsl_type(self) -> str:
        base = GLSL_SAMPLERS[(self.texture.kind, self.texture.array)]
        if self.texture.format.integer:
            return ("u" if self.texture.format.kind == "uint" else "i") + base
        return base

    def use(self, unit: int) -> None:
        gl("glActiveTexture")(0x84C0 + unit)
        gl("glBindTexture")(self.target, self.glo)
        self._units.add(unit)

    def release(self) -> None:
        if self.glo:
            for unit in sorted(self._units):
                gl("glActiveTexture")(0x84C0 + unit)
                gl("glBindTexture")(self.target, 0)
            name = _u(self.glo)
            gl("glDeleteTextures")(1, ctypes.byref(name))
            self.glo = 0


class GLSampler:
    """A GL sampler object with a SamplerDesc's state."""

    def __init__(self, desc: SamplerDesc) -> None:
        gl("glGetError")()
        name = _u()
        gl("glGenSamplers")(1, ctypes.byref(name))
        self.glo = name.value
        self.desc = desc
        _apply(desc, self.glo, gl("glSamplerParameteri"), gl("glSamplerParameterf"),
               gl("glSamplerParameterfv"))
        _check(f"making sampler {desc.name or desc.Filter}")

    def use(self, unit: int) -> None:
        gl("glBindSampler")(unit, self.glo)

    def release(self) -> None:
        if self.glo:
            name = _u(self.glo)
            gl("glDeleteSamplers")(1, ctypes.byref(name))
            self.glo = 0


def _apply(desc: SamplerDesc, obj: int, pi, pf, pfv) -> None:
    """Sampler state of `desc` through glSamplerParameter* or glTexParameter*."""
    pi(obj, 0x2800, _LINEAR if desc.mag_linear else _NEAREST)
    pi(obj, 0x2801, _MIN_FILTERS[(desc.min_linear, desc.mip_linear)])
    for pname, mode in zip((0x2802, 0x2803, 0x8072), desc.address, strict=True):
        pi(obj, pname, WRAP[mode])
    pf(obj, 0x8501, desc.MipLODBias)
    pf(obj, 0x813A, desc.MinLOD)
    pf(obj, 0x813B, desc.MaxLOD)
    pfv(obj, 0x1004, (_f * 4)(*desc.BorderColor))
    # ANISOTROPIC is trilinear on GL too (as in the NumPy reference): llvmpipe (Mesa 22.3)
    # crashes sampling a 1D texture with anisotropy > 1, and agreement needs one filter.
    pf(obj, 0x84FE, 1.0)
    pi(obj, 0x884C, 0x884E if desc.comparison else 0)
    pi(obj, 0x884D, COMPARE[desc.ComparisonFunc])
    if desc.reduction is not None:
        if not has_extension("GL_ARB_texture_filter_minmax"):
            raise ValueError(f"sampler {desc.name or desc.Filter}: MINIMUM_/MAXIMUM_ filters "
                             "need GL_ARB_texture_filter_minmax, which this GL driver lacks")
        pi(obj, _REDUCTION_MODE, _GL_MIN if desc.reduction == "min" else _GL_MAX)


def has_extension(name: str) -> bool:
    """Whether the current context advertises extension `name` (glGetStringi)."""
    if name not in _EXTENSIONS:
        count = _i()
        gl("glGetIntegerv")(0x821D, ctypes.byref(count))  # GL_NUM_EXTENSIONS
        get = gl("glGetStringi")
        _EXTENSIONS[name] = any(get(0x1F03, k) == name.encode() for k in range(count.value))
    return _EXTENSIONS[name]


def bind(unit: int, texture: GLTexture, sampler: GLSampler) -> None:
    """Texture and sampler on texture unit `unit` (a GLSL sampler uniform set to `unit`)."""
    texture.use(unit)
    sampler.use(unit)


def bind_records(records, resources, cache=None) -> dict:
    """Bind `resources` ({HLSL name: Texture or SamplerDesc, lists for arrays}) at the units of
    the GLSL writer's ResourceBinding `records` (unit 'texture'); `cache` (the previous call's
    return value) keeps GL objects of unchanged Textures and SamplerDescs.  Returns the cache."""
    import re

    cache = {} if cache is None else cache
    used: dict = {}

    def obj(value, make):
        key = (type(value).__name__, id(value))
        hit = cache.get(key)
        if hit is None or hit[0] is not value:
            hit = (value, make(value))
        used[key] = hit
        return hit[1]

    for rb in records:
        if rb.kind.startswith("RW"):
            raise ValueError(f"'{rb.name}' ({rb.kind}): GL eval does not bind RW textures or "
                             "buffers yet (their contents would not come back); evaluate "
                             "with --backend numpy, which hands RW buffers back "
                             "(docs/textures.md)")
        if rb.unit == "storage":
            value = resources.get(rb.name)
            if value is None:
                raise ValueError(f"'{rb.name}' ({rb.kind}) is not bound: give its elements as "
                                 f"'{rb.name}' (a record array)")
            buf = obj(value, lambda v, rb=rb: StorageBuffer(rb, v))
            buf.bind(rb.binding)
            continue
        if rb.unit == "texture" and rb.glsl_type.endswith("samplerBuffer"):
            value = resources.get(rb.name)
            if value is None or getattr(value, "leaves", None) is None:
                raise ValueError(f"'{rb.name}' ({rb.kind}) is not bound: give its elements as "
                                 f"'{rb.name}' (an array, one row per element)")
            obj(value, lambda v, rb=rb: TypedBuffer(rb, v)).use(rb.binding)
            continue
        if rb.unit != "texture":
            raise ValueError(f"'{rb.name}' ({rb.kind}): GL eval binds textures and buffers "
                             f"only, not '{rb.unit}' resources")
        if "MS" in rb.glsl_type:
            raise ValueError(f"'{rb.name}' ({rb.kind}): GL eval does not bind multisample "
                             "textures (GL uploads no texels into one: glTexStorage2DMultisample"
                             " takes no data); evaluate with --backend numpy")
        value = resources.get(rb.name)
        if value is None:
            raise ValueError(f"texture '{rb.name}' is not bound: give its mip levels as "
                             f"'{rb.name}.mip0', '{rb.name}.mip1', ...")
        textures = value if isinstance(value, list) else [value]
        textures = [getattr(v, "texture", v) for v in textures]  # a BoundTexture's data
        if len(textures) != rb.count:
            raise ValueError(f"texture '{rb.name}' takes {rb.count} texture(s); "
                             f"{len(textures)} given")
        desc = SamplerDesc()
        if rb.sampler:
            m = re.fullmatch(r"(\w+)(?:\[(\d+)\])?", rb.sampler)
            given = resources.get(m.group(1)) if m else None
            if isinstance(given, list):
                given = given[int(m.group(2) or 0)]
            if given is not None:
                desc = given
            elif rb.shadow:
                desc = SamplerDesc(Filter="COMPARISON_MIN_MAG_MIP_LINEAR")
        for k, tex in enumerate(textures):
            gtex = obj(tex, GLTexture)
            gsam = obj(desc, GLSampler)
            bind(rb.binding + k, gtex, gsam)
    for key, (_, o) in cache.items():
        if key not in used:
            o.release()
    return used


class StorageBuffer:
    """A read-only structured buffer as a GL storage buffer: the elements packed as D3D lays
    a structured buffer out (hlslc.layout.layout_structured: tightly packed, no register
    rule), the bytes the GLSL writer's accessors decode."""

    def __init__(self, rb, data) -> None:
        leaves = getattr(data, "leaves", None)
        count = getattr(data, "count", None)
        element = getattr(data, "element", None)
        if leaves is None:
            raise ValueError(f"'{rb.name}': bind a BoundBuffer (hlslc.run.np_texture."
                             "bind_buffer) or give a record array")
        if getattr(data, "raw", False):  # a ByteAddressBuffer: its words as they are
            raw = np.asarray(leaves, "<u4").tobytes() or b"\0" * 16
        else:
            raw = pack_structured(element, leaves, count) or b"\0" * 16
        name = _u()
        gl("glGenBuffers")(1, ctypes.byref(name))
        self.glo = name.value
        gl("glBindBuffer")(0x90D2, self.glo)  # GL_SHADER_STORAGE_BUFFER
        data_buf = ctypes.create_string_buffer(raw, len(raw))
        gl("glBufferData")(0x90D2, len(raw), data_buf, 0x88E4)  # GL_STATIC_DRAW
        _check(f"uploading structured buffer '{rb.name}'")

    def bind(self, binding: int) -> None:
        gl("glBindBufferBase")(0x90D2, binding, self.glo)

    def release(self) -> None:
        if self.glo:
            name = _u(self.glo)
            gl("glDeleteBuffers")(1, ctypes.byref(name))
            self.glo = 0


# GL_TEXTURE_BUFFER internal formats of Buffer<T>'s 32-bit elements, by (kind, components)
_TBO_FORMATS = {("float", 1): 0x822E, ("float", 2): 0x8230, ("float", 3): 0x8815,
                ("float", 4): 0x8814, ("int", 1): 0x8235, ("int", 2): 0x823B,
                ("int", 3): 0x8D83, ("int", 4): 0x8D82, ("uint", 1): 0x8236,
                ("uint", 2): 0x823C, ("uint", 3): 0x8D71, ("uint", 4): 0x8D70}
_TEXTURE_BUFFER = 0x8C2A


class TypedBuffer:
    """A read-only Buffer<T> as a GL buffer texture (samplerBuffer / texelFetch): the
    elements as 32-bit T, one texel each (R32F .. RGBA32UI by T), so texelFetch(i) returns
    element i unconverted -- D3D's typed buffer of the matching R32* format.  An index past
    the end reads 0 on D3D (and the NumPy runtime); GL leaves it undefined without robust
    buffer access."""

    def __init__(self, rb, data) -> None:
        from hlslc.ir.types import Vector, scalar_of

        element = data.element
        kind = scalar_of(element).kind.value
        comps = element.size if isinstance(element, Vector) else 1
        key = ({"half": "float", "bool": "uint"}.get(kind, kind), comps)
        if key not in _TBO_FORMATS:
            raise ValueError(f"'{rb.name}': {rb.kind} has no GL buffer-texture format")
        dtype = {"float": np.float32, "int": np.int32, "uint": np.uint32}[key[0]]
        raw = np.ascontiguousarray(np.asarray(data.leaves).astype(dtype)).tobytes()
        raw = raw or b"\0" * 16
        gl("glGetError")()
        name = _u()
        gl("glGenBuffers")(1, ctypes.byref(name))
        self.buffer = name.value
        gl("glBindBuffer")(_TEXTURE_BUFFER, self.buffer)
        data_buf = ctypes.create_string_buffer(raw, len(raw))
        gl("glBufferData")(_TEXTURE_BUFFER, len(raw), data_buf, 0x88E4)  # GL_STATIC_DRAW
        gl("glBindBuffer")(_TEXTURE_BUFFER, 0)
        tex = _u()
        gl("glGenTextures")(1, ctypes.byref(tex))
        self.glo = tex.value
        gl("glActiveTexture")(0x84C0 + SCRATCH_UNIT)
        gl("glBindTexture")(_TEXTURE_BUFFER, self.glo)
        gl("glTexBuffer")(_TEXTURE_BUFFER, _TBO_FORMATS[key], self.buffer)
        _check(f"making buffer texture '{rb.name}'")
        self._units: set[int] = set()

    def use(self, unit: int) -> None:
        gl("glActiveTexture")(0x84C0 + unit)
        gl("glBindTexture")(_TEXTURE_BUFFER, self.glo)
        self._units.add(unit)

    def release(self) -> None:
        if self.glo:
            for unit in sorted(self._units):
                gl("glActiveTexture")(0x84C0 + unit)
                gl("glBindTexture")(_TEXTURE_BUFFER, 0)
            name = _u(self.glo)
            gl("glDeleteTextures")(1, ctypes.byref(name))
            buf = _u(self.buffer)
            gl("glDeleteBuffers")(1, ctypes.byref(buf))
            self.glo = 0


def pack_structured(element, leaves, count: int) -> bytes:
    """`count` elements of IR type `element` (leaves: arrays with the element axis first,
    dicts for structs) as D3D structured-buffer bytes."""
    from hlslc.ir.types import Array, Matrix, Struct, Vector
    from hlslc.layout import layout_structured

    tl = layout_structured(element)
    out = np.zeros((count, tl.size), np.uint8)

    def put(leaf, lay, offset):
        t = lay.type
        if isinstance(t, Struct):
            for f in lay.fields:
                put(leaf[f.name], f.layout, offset + f.offset)
            return
        if isinstance(t, Array):
            for k in range(t.length):
                put(np.asarray(leaf)[:, k], lay.element, offset + k * lay.array_stride)
            return
        kind = (t.scalar if isinstance(t, (Vector, Matrix)) else t).kind
        dtype = {"float": np.float32, "half": np.float32, "int": np.int32, "uint": np.uint32,
                 "bool": np.uint32}.get(kind.value)
        if dtype is None:
            raise ValueError(f"{t.hlsl} members of structured buffers are not supported on GL")
        a = np.asarray(leaf).astype(dtype)
        if isinstance(t, Matrix):  # HLSL [r][c] -> columns (or rows) of matrix_stride bytes
            a = np.swapaxes(a, 1, 2) if lay.major == "column" else a
            a = a.reshape(count, -1, a.shape[-1])
            for k in range(a.shape[1]):
                at = offset + k * lay.matrix_stride
                out[:, at:at + a.shape[2] * 4] = np.ascontiguousarray(a[:, k]).view(
                    np.uint8).reshape(count, -1)
            return
        a = a.reshape(count, -1)
        out[:, offset:offset + a.shape[1] * 4] = np.ascontiguousarray(a).view(
            np.uint8).reshape(count, -1)

    put(leaves, tl, 0)
    return out.tobytes()
