"""Benchmark: the reference PS on the GL driver, hlslc vs glslang + SPIRV-Cross.

Stage: benchmark (runs the GL runtime; changes nothing).  Two sections.

**Evaluation** (`hlslc eval --backend gl`'s path): `hlslc.run.gl.load_function(PS)` over
2^20 lanes, the whole call timed -- input checks, cbuffer packing, uploads, dispatch and
readback into NumPy arrays.  The baseline runs SPIRV-Cross's GLSL of the same PS (glslang
`-D -V` on the HLSL, `spirv-cross --version 430`) in a compute shader: its varyings become
globals filled from one storage buffer per input, its `main` is called per lane and its
colour written to an output buffer; per call it packs its cbuffers from SPIRV-Cross's
reflection, writes the same float32 lane arrays into buffers made once, dispatches and reads
the output back with a plain `read()`.  The two run interleaved; medians are reported, with
the largest difference between their results as a check that both compute the same thing.

**Rendering**: Default.hlsl's PS with 3 directional lights shades a 1024x1024 full-screen
pass.  Both fragment shaders get the same
hand-written vertex shader (a full-screen triangle whose varyings are a plane facing the
camera), the same framebuffer (RGBA32F) and cbuffer contents: hlslc's blocks from
`pack_cbuffer` (d3d layout), SPIRV-Cross's from the member offsets its `--reflect` reports.
Frames of the two variants are interleaved; each frame is timed to `glFinish`, and the
median of K frames is reported, with the two images' largest difference as a check that
both compute the same picture.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import tempfile
import time

import numpy as np

SIZE = 1024
HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_HLSL = os.path.join(HERE, "..", "..", "reference", "Default.hlsl")

_VS = """#version 430 core
{decls}
void main()
{{
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2) * 2.0 - 1.0;
    gl_Position = vec4(p, 0.5, 1.0);
{body}
}}
"""


def _vertex_shader(varyings: list[tuple[int, str]]) -> str:
    """A full-screen triangle; 'position' varyings span a plane at z = 0, 'normal' ones
    face the camera (at -z)."""
    decls, body = [], []
    for loc, role in varyings:
        decls.append(f"layout(location = {loc}) out vec3 o{loc};")
        value = "vec3(3.0 * p, 0.0)" if role == "position" else "vec3(0.4 * p, -1.0)"
        body.append(f"    o{loc} = {value};")
    return _VS.format(decls="\n".join(decls), body="\n".join(body))


def _spirv_cross_ps(workdir: str) -> tuple[str, dict, float]:
    spv = os.path.join(workdir, "ps.spv")
    t0 = time.perf_counter()
    subprocess.run(["glslangValidator", "-D", "-V", "-S", "frag", "-e", "PS", "-o", spv,
                    DEFAULT_HLSL], check=True, capture_output=True)
    glsl = subprocess.run(["spirv-cross", spv, "--version", "430"], check=True,
                          capture_output=True, text=True).stdout
    elapsed = time.perf_counter() - t0
    reflect = json.loads(subprocess.run(["spirv-cross", spv, "--reflect"], check=True,
                                        capture_output=True, text=True).stdout)
    return glsl, reflect, elapsed


def _pack_reflected(ubo: dict, types: dict, values: dict) -> bytes:
    """Bytes for a SPIRV-Cross (std140) block from its reflected member offsets."""
    buf = bytearray(ubo["block_size"])
    block = types[ubo["type"]]

    def put(tname: str, base: int, val):
        if tname in types:  # a struct
            for m in types[tname]["members"]:
                put(m["type"], base + m["offset"], val[m["name"]])
            return
        a = np.asarray(val, dtype=np.float32)
        if tname.startswith("mat"):
            # glslang declares HLSL's column_major matrices row_major (it transposes the
            # HLSL matrix to GLSL): rows of the GLSL matrix = columns of the HLSL one.
            n = int(tname[3])
            for i in range(n):
                buf[base + 16 * i:base + 16 * i + 4 * n] = a.T[i].tobytes()
            return
        buf[base:base + a.nbytes] = a.tobytes()

    for m in block["members"]:
        if m["name"] not in values:
            continue
        if m.get("array"):
            stride = m.get("array_stride", 48)
            for i, v in enumerate(values[m["name"]][: m["array"][0]]):
                put(m["type"], m["offset"] + i * stride, v)
        else:
            put(m["type"], m["offset"], values[m["name"]])
    return bytes(buf)


def _bind_reflected(ctx, reflect: dict, values: dict) -> list:
    """SPIRV-Cross's uniform blocks packed from its reflection and bound; the new buffers."""
    bufs = []
    for ubo in reflect["ubos"]:
        b = ctx.buffer(_pack_reflected(ubo, reflect["types"], values))
        b.bind_to_uniform_block(ubo["binding"])
        bufs.append(b)
    return bufs


def _ours():
    from hlslc.back.glsl import emit_glsl
    from hlslc.compiler import Options, compile_file

    t0 = time.perf_counter()
    module = compile_file(DEFAULT_HLSL, Options(entry="PS", profile="ps_5_0")).module
    shader = emit_glsl(module)
    return shader, time.perf_counter() - t0


# --- evaluation: load_function vs SPIRV-Cross's GLSL in a compute shader ----------------------

_VARYING = re.compile(r"layout\(location = (\d+)\) in (float|vec[234]) (\w+);")


def _baseline_compute(frag: str) -> tuple[str, list[tuple[str, int]]]:
    """SPIRV-Cross's fragment shader as a compute shader; returns the source and, per input
    buffer (bindings 3, 4, ...), the varying's GLSL name and component count."""
    inputs = []
    decls = ["layout(local_size_x = 64) in;", "uniform uint lane_count;"]
    loads = []
    for k, (_loc, gtype, name) in enumerate(_VARYING.findall(frag)):
        n = 1 if gtype == "float" else int(gtype[-1])
        inputs.append((name, n))
        decls.append(f"layout(std430, binding = {3 + k}) readonly buffer In{k} "
                     f"{{ float in{k}[]; }};")
        comps = ", ".join(f"in{k}[{n}u * i + {c}u]" for c in range(n))
        loads.append(f"    {name} = {gtype}({comps});")
    decls.append("layout(std430, binding = 2) writeonly buffer Out { vec4 out_color[]; };")
    body = _VARYING.sub(lambda m: f"{m.group(2)} {m.group(3)};", frag)
    body = re.sub(r"layout\(location = 0\) out vec4 (\w+);", r"vec4 \1;", body)
    out_name = re.search(r"^vec4 (\w+);", body, re.M).group(1)
    body = body.replace("void main()", "void frag_main()")
    first, _, rest = body.partition("\n")
    main = ["void main()", "{", "    uint i = gl_GlobalInvocationID.x;",
            "    if (i >= lane_count)", "        return;", *loads, "    frag_main();",
            f"    out_color[i] = {out_name};", "}"]
    return "\n".join([first, *decls, rest, *main]) + "\n", inputs


def run_eval(quick: bool) -> str:
    from hlslc.bench import header
    from hlslc.bench.numpy_bench import compile_ps, lanes, scene
    from hlslc.bench.timing import interleaved_medians
    from hlslc.run.gl import get_context, load_function

    n = 1 << 20
    repeat = 5 if quick else 15
    ctx = get_context()
    values = scene(3, 0, 0)
    x = lanes(n)
    ev = load_function(compile_ps((3, 0, 0)), "PS")
    with tempfile.TemporaryDirectory() as tmp:
        frag, reflect, _ = _spirv_cross_ps(tmp)
    src, inputs = _baseline_compute(frag)
    prog = ctx.compute_shader(src)
    in_bufs = [ctx.buffer(reserve=n * c * 4) for _, c in inputs]
    out_buf = ctx.buffer(reserve=n * 16)
    keys = [name.replace("_", ".", 1) for name, _ in inputs]  # pin_PosW -> pin.PosW
    got: dict[str, np.ndarray] = {}

    def baseline():
        ubos = _bind_reflected(ctx, reflect, values)
        for k, (buf, key) in enumerate(zip(in_bufs, keys, strict=True)):
            buf.write(x[key])
            buf.bind_to_storage_buffer(3 + k)
        out_buf.bind_to_storage_buffer(2)
        prog["lane_count"].value = n
        prog.run(group_x=(n + 63) // 64)
        got["baseline"] = np.frombuffer(out_buf.read(), np.float32).reshape(n, 4)
        for b in ubos:
            b.release()

    def ours():
        got["hlslc"] = ev(x, values)["return"]

    med = interleaved_medians({"hlslc": ours, "baseline": baseline}, repeat, warmup=2)
    diff = float(np.max(np.abs(got["hlslc"] - got["baseline"])))
    for o in (*in_bufs, out_buf, prog):
        o.release()
    renderer = ctx.info.get("GL_RENDERER", "?")
    ratio = med["hlslc"] / med["baseline"]
    return "\n".join([
        header("GL evaluation: `load_function` vs SPIRV-Cross's GLSL in a compute shader"),
        f"Default.hlsl PS, 3 directional lights, 2^20 lanes (float32) on `{renderer}` "
        f"(GL {ctx.info.get('GL_VERSION', '?')}); median of {repeat} calls each, "
        "interleaved, after 2 warm-up calls.  Both include uploads and readback.",
        "",
        "| evaluator | one call (median) |",
        "|---|---|",
        f"| hlslc `load_function(PS)` (`hlslc eval --backend gl`) | "
        f"{med['hlslc'] * 1e3:.1f} ms |",
        f"| SPIRV-Cross GLSL in a compute shader, plain write + read | "
        f"{med['baseline'] * 1e3:.1f} ms |",
        "",
        f"hlslc / baseline: **{ratio:.2f}x** (target: at most 1.0x).  Largest difference "
        f"between the two results: {diff:.2e}.",
        "",
    ])


def run(quick: bool) -> str:
    return run_eval(quick) + "\n" + run_render(quick)


def run_render(quick: bool) -> str:
    import moderngl

    from hlslc.reference.scene import reference_scene
    from hlslc.run.gl import bind_uniforms, get_context

    ctx = get_context()
    frames = 7 if quick else 25
    sc = reference_scene(SIZE, SIZE)
    values = {**sc.cb_pass(), **sc.cb_material()}

    ours, t_ours = _ours()
    ours_vary = [(loc, "position" if sem.startswith("POSITION") else "normal")
                 for sem, loc, _, _ in ours.inputs if loc is not None]
    with tempfile.TemporaryDirectory() as tmp:
        sc_src, reflect, t_sc = _spirv_cross_ps(tmp)
    sc_vary = [(int(loc), "position" if "Pos" in name else "normal") for loc, name in
               re.findall(r"layout\(location = (\d+)\) in vec3 (\w+);", sc_src)]

    color = ctx.renderbuffer((SIZE, SIZE), 4, dtype="f4")
    fbo = ctx.framebuffer([color])
    variants = {}
    ours_prog = ctx.program(vertex_shader=_vertex_shader(ours_vary), fragment_shader=ours.source)
    variants["hlslc"] = (ours_prog, lambda: bind_uniforms(ctx, [ours], values))
    sc_prog = ctx.program(vertex_shader=_vertex_shader(sc_vary), fragment_shader=sc_src)

    variants["glslang + SPIRV-Cross"] = (sc_prog, lambda: _bind_reflected(ctx, reflect, values))
    vaos = {k: ctx.vertex_array(p, []) for k, (p, _) in variants.items()}
    times: dict[str, list[float]] = {k: [] for k in variants}
    images = {}
    fbo.use()
    ctx.viewport = (0, 0, SIZE, SIZE)
    for i in range(frames + 2):
        for name, (_, bind) in variants.items():
            bufs = bind()
            fbo.clear(0.0, 0.0, 0.0, 0.0)
            ctx.finish()
            t0 = time.perf_counter()
            vaos[name].render(moderngl.TRIANGLES, vertices=3)
            ctx.finish()
            dt = time.perf_counter() - t0
            if i >= 2:  # the first frames compile and warm caches
                times[name].append(dt)
            if i == frames + 1:
                images[name] = np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32)
            for b in bufs:
                b.release()
    diff = float(np.max(np.abs(images["hlslc"] - images["glslang + SPIRV-Cross"])))
    mean_rgb = float(np.mean(images["hlslc"].reshape(-1, 4)[:, :3]))
    for v in list(vaos.values()) + [ours_prog, sc_prog, fbo, color]:
        v.release()
    med = {k: float(np.median(v)) * 1e3 for k, v in times.items()}
    ratio = med["glslang + SPIRV-Cross"] / med["hlslc"]
    renderer = ctx.info.get("GL_RENDERER", "?")
    lines = [
        "## GL: reference PS, hlslc GLSL vs glslang + SPIRV-Cross",
        "",
        f"Default.hlsl PS, 3 directional lights, {SIZE}x{SIZE} full-screen pass on "
        f"`{renderer}`; median of {frames} frames each (interleaved, timed to glFinish).",
        "",
        "| translation | frame time (median) | translate time |",
        "|---|---|---|",
        f"| hlslc (`emit_glsl`) | {med['hlslc']:.2f} ms | {t_ours * 1e3:.0f} ms |",
        f"| glslang + SPIRV-Cross | {med['glslang + SPIRV-Cross']:.2f} ms | "
        f"{t_sc * 1e3:.0f} ms |",
        "",
        f"SPIRV-Cross frame time / hlslc frame time: **{ratio:.2f}x** (above 1: hlslc is "
        f"faster).  Largest per-channel difference between the two images: {diff:.2e} "
        f"(mean RGB {mean_rgb:.3f}).",
        "",
    ]
    return "\n".join(lines)


if __name__ == "__main__":
    print(run(quick=True))
