"""Sampling on GL for the agreement tests: hand-written GLSL compute shaders, one lane per
invocation, reading a texture made by hlslc.texture.gl from the same codes the NumPy reference
decodes.  Not a test module; tests/test_texture_gl.py uses it.  The sampler's unit is given by
`layout(binding = N)`: moderngl's uniform setter ignores sampler types it does not know
(samplerCubeArray, the shadow samplers), which then read unit 0 (measured).

`gl_sample(ctx, tex, desc, op, coords, lod=, ddx=, ddy=, ref=, channel=)` -> (N, 4) float64:

* op "lod":    textureLod(t, P, lod)               (SampleLevel)
* op "grad":   textureGrad(t, P, ddx, ddy)         (SampleGrad)
* op "cmp":    textureLod / texture on a shadow sampler, reference `ref` (SampleCmp at `lod`,
               or at LOD 0 where GLSL has no textureLod for that shadow type)
* op "gather": textureGather(t, P, channel)        (GatherRed/Green/...)
* op "fetch":  texelFetch(t, ivec(P), int(lod))    (Load)
"""

from __future__ import annotations

import numpy as np

from hlslc.texture.gl import GLSampler, GLTexture, bind

_UNIT = 5
_PROGRAMS: dict = {}
_BUFFERS: dict = {}


def _buffer(ctx, role, nbytes):
    """Storage buffers kept for the session and grown as needed (made once, written per call:
    measured on llvmpipe, a buffer made and freed per dispatch is sometimes read stale)."""
    buf = _BUFFERS.get(role)
    if buf is None or buf.size < nbytes:
        if buf is not None:
            buf.release()
        buf = _BUFFERS[role] = ctx.buffer(reserve=max(256, 1 << (nbytes - 1).bit_length()))
    return buf

# (kind, array) -> (GLSL coordinate type and swizzle of P, gradient type and swizzle,
#                   shadow sampler, shadow coordinate expression)
_SHAPES = {
    ("1d", False): ("P.x", "d1.x", "d2.x", "sampler1DShadow", "vec3(P.x, 0.0, d2.w)", True),
    ("1d", True): ("P.xy", "d1.x", "d2.x", "sampler1DArrayShadow", "vec3(P.xy, d2.w)", True),
    ("2d", False): ("P.xy", "d1.xy", "d2.xy", "sampler2DShadow", "vec3(P.xy, d2.w)", True),
    ("2d", True): ("P.xyz", "d1.xy", "d2.xy", "sampler2DArrayShadow", "vec4(P.xyz, d2.w)",
                   False),
    ("3d", False): ("P.xyz", "d1.xyz", "d2.xyz", None, None, False),
    ("cube", False): ("P.xyz", "d1.xyz", "d2.xyz", "samplerCubeShadow", "vec4(P.xyz, d2.w)",
                      False),
    ("cube", True): ("P", "d1.xyz", "d2.xyz", "samplerCubeArrayShadow", "P, d2.w", False),
}
_FETCH = {("1d", False): "int(P.x)", ("1d", True): "ivec2(P.xy)", ("2d", False): "ivec2(P.xy)",
          ("2d", True): "ivec3(P.xyz)", ("3d", False): "ivec3(P.xyz)"}


def _source(gtex: GLTexture, op: str, channel: int) -> str:
    key = (gtex.texture.kind, gtex.texture.array)
    p, gx, gy, shadow, scoord, has_lod = _SHAPES[key]
    stype = gtex.glsl_type
    if op == "lod":
        expr = f"vec4(textureLod(t, {p}, d1.w))"
    elif op == "grad":
        expr = f"vec4(textureGrad(t, {p}, {gx}, {gy}))"
    elif op == "cmp":
        stype = shadow
        call = f"textureLod(t, {scoord}, d1.w)" if has_lod else f"texture(t, {scoord})"
        expr = f"vec4({call})"
    elif op == "gather":
        expr = f"vec4(textureGather(t, {p}, {channel}))"
    elif op == "gather_cmp":
        stype = shadow
        expr = f"vec4(textureGather(t, {p}, d2.w))"
    elif op == "fetch":
        expr = f"vec4(texelFetch(t, {_FETCH[key]}, int(d1.w)))"
    else:
        raise ValueError(op)
    return f"""#version 430
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer In {{ vec4 lanes[]; }};
layout(std430, binding = 1) writeonly buffer Out {{ vec4 results[]; }};
layout(binding = {_UNIT}) uniform {stype} t;
uniform int n;
void main() {{
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(n)) return;
    vec4 P = lanes[3u * i];
    vec4 d1 = lanes[3u * i + 1u];
    vec4 d2 = lanes[3u * i + 2u];
    results[i] = {expr};
}}
"""


def gl_sample(ctx, tex, desc, op, coords, *, lod=None, ddx=None, ddy=None, ref=None,
              channel=0, gtex=None) -> np.ndarray:
    """`gtex`: a GLTexture of `tex` to reuse (then it is not released)."""
    coords = np.asarray(coords, np.float64)
    if coords.ndim == 1:
        coords = coords[:, None]
    n = coords.shape[0]
    lanes = np.zeros((n, 3, 4), np.float32)
    lanes[:, 0, :coords.shape[1]] = coords
    if ddx is not None:
        dx = np.asarray(ddx).reshape(n, -1)
        dy = np.asarray(ddy).reshape(n, -1)
        lanes[:, 1, :dx.shape[1]] = dx
        lanes[:, 2, :dy.shape[1]] = dy
    if lod is not None:
        lanes[:, 1, 3] = np.broadcast_to(lod, (n,))
    if ref is not None:
        lanes[:, 2, 3] = np.broadcast_to(ref, (n,))
    own = gtex is None
    gtex = GLTexture(tex) if own else gtex
    gsam = GLSampler(desc)
    src = _source(gtex, op, channel)
    prog = _PROGRAMS.get(src)
    if prog is None:
        prog = _PROGRAMS[src] = ctx.compute_shader(src)
    inb = _buffer(ctx, "in", lanes.nbytes)
    outb = _buffer(ctx, "out", max(16, n * 16))
    inb.write(lanes.tobytes())
    try:
        inb.bind_to_storage_buffer(0)
        outb.bind_to_storage_buffer(1)
        bind(_UNIT, gtex, gsam)
        prog["n"] = n
        prog.run((n + 63) // 64)
        out = np.frombuffer(outb.read(size=n * 16), np.float32).reshape(n, 4).astype(np.float64)
    finally:
        if own:
            gtex.release()
        gsam.release()
    return out
