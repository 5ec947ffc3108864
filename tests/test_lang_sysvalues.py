"""System values on GL: SV_Position as a VS input (an ordinary attribute), SV_VertexID,
SV_InstanceID, SV_ClipDistance (and SV_CullDistance under GLSL 4.50), SV_IsFrontFace,
SV_PrimitiveID, SV_Depth with its conservative forms, SV_Coverage.  The render test draws a
quad on llvmpipe and reads pixels back; the expected image follows from the GL rules the
mapping relies on (docs/semantics.md, "System values"): clipping where a clip distance is
negative, gl_PrimitiveID counting triangles from 0, gl_InstanceID from 0, gl_FrontFacing true
for counter-clockwise triangles under GL's default front face.
"""

from __future__ import annotations

import numpy as np
import pytest
from lang_kit import module

from hlslc.back.glsl import emit_glsl
from hlslc.diagnostics import CompileError
from hlslc.run import gl

pytestmark = pytest.mark.gl

VS = """
struct VOut { float4 pos : SV_Position; float clip : SV_ClipDistance; uint inst : INST; };
VOut VS(float4 p : SV_Position, uint vid : SV_VertexID, uint iid : SV_InstanceID)
{
    VOut o;
    o.pos = p;
    o.clip = p.x;               // the left half (x < 0) is clipped
    o.inst = iid + vid * 0;
    return o;
}
"""

PS = """
struct VOut { float4 pos : SV_Position; float clip : SV_ClipDistance; uint inst : INST; };
struct POut { float4 c : SV_Target; float d : SV_Depth; };
POut PS(VOut i, bool ff : SV_IsFrontFace, uint prim : SV_PrimitiveID)
{
    POut o;
    o.c = float4(prim, i.inst, ff ? 1 : 0, 1);
    o.d = 0.5 - 0.25 * i.inst;  // instance 1 is nearer: it wins the depth test
    return o;
}
"""


def test_render_reads_and_writes_system_values(gl_context):
    import moderngl

    vs = emit_glsl(module(VS, "VS", "vs_5_0").module, remap_depth=True)
    ps = emit_glsl(module(PS, "PS", "ps_5_0").module, varyings=vs.varying_locations())
    ctx = gl.get_context()
    prog = ctx.program(vertex_shader=vs.source, fragment_shader=ps.source)
    # two counter-clockwise triangles covering the viewport
    quad = np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [1, 1, 0, 1],
                     [-1, -1, 0, 1], [1, 1, 0, 1], [-1, 1, 0, 1]], np.float32)
    attr = next(name for sem, loc, name, _ in vs.inputs if sem == "SV_Position")
    vb = ctx.buffer(quad.tobytes())
    vao = ctx.vertex_array(prog, [(vb, "4f", attr)])
    color = ctx.renderbuffer((8, 8), 4, dtype="f4")
    depth = ctx.depth_renderbuffer((8, 8))
    fbo = ctx.framebuffer([color], depth)
    try:
        fbo.use()
        ctx.viewport = (0, 0, 8, 8)
        fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        ctx.enable(moderngl.DEPTH_TEST)
        ctx.depth_func = "<"
        ctx.enable_direct(0x3000)  # GL_CLIP_DISTANCE0
        vao.render(moderngl.TRIANGLES, vertices=6, instances=2)
        img = np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32).reshape(8, 8, 4)
    finally:
        ctx.disable_direct(0x3000)
        for obj in (vao, vb, fbo, color, depth, prog):
            obj.release()
    assert (img[:, :4] == 0).all()  # clipped: the clear colour
    right = img[:, 4:]
    assert (right[..., 1] == 1).all() and (right[..., 2] == 1).all() and (right[..., 3] == 1).all()
    # row 0 is the bottom: below the diagonal y = x lies triangle 0, above it triangle 1
    assert right[0, 3, 0] == 0 and right[7, 0, 0] == 1


def test_conservative_depth_coverage_and_cull_distance_glsl(need_tool, tmp_path):
    import subprocess

    tool = need_tool("glslangValidator")
    src = """
    struct POut { float4 c : SV_Target; float d : SV_DepthLessEqual; uint m : SV_Coverage; };
    POut PS(float4 p : SV_Position, uint cov : SV_Coverage, uint s : SV_SampleIndex) {
        POut o; o.c = p; o.d = p.z * 0.5; o.m = cov & (1u << s); return o;
    }
    struct VOut { float4 pos : SV_Position; float2 cull : SV_CullDistance; };
    VOut VS(float4 p : SV_Position) { VOut o; o.pos = p; o.cull = p.xy; return o; }
    """
    ps = emit_glsl(module(src, "PS", "ps_5_0").module).source
    assert "layout(depth_less) out float gl_FragDepth;" in ps
    assert "gl_SampleMask[0] = int(" in ps and "uint(gl_SampleMaskIn[0])" in ps
    with pytest.raises(CompileError) as e:
        emit_glsl(module(src, "VS", "vs_5_0").module)
    assert "needs GLSL 4.50" in str(e.value) and "--glsl-version 450" in str(e.value)
    vs = emit_glsl(module(src, "VS", "vs_5_0").module, version=450).source
    assert "gl_CullDistance[0] = float(result.cull.x);" in vs
    for text, stage in ((ps, "frag"), (vs, "vert")):
        f = tmp_path / f"s.{stage}"
        f.write_text(text)
        r = subprocess.run([tool, "-S", stage, str(f)], capture_output=True, text=True)
        assert r.returncode == 0, r.stdout + text


def test_unsupported_system_value_is_a_clear_error():
    src = "float4 PS(float4 p : SV_Position, float c : SV_ClipDistance3) : SV_Target { return c; }"
    with pytest.raises(CompileError) as e:
        emit_glsl(module(src, "PS", "ps_5_0").module)
    assert "semantic index 0 or 1" in str(e.value)
