"""Benchmark: the reference PS on the GL driver, hlslc vs glslang + SPIRV-Cross.

Stage: benchmark (runs the GL runtime; changes nothing).  Two sections.

**Evaluation** (`hlslc eval --backend gl`'s path): `hlslc.run.gl.load_function(PS)` over
2^20 lanes, the whole call timed -- input checks, cbuffer packing, uploads, dispatch and
readback into NumPy arrays.  The baseline runs SPIRV-Cross's GLSL of the same PS (glslang
`-D -V` on the HLSL, `spirv-cross --version 430`) in a compute shader of the same workgroup
size: its varyings become globals filled from one storage buffer per input, its `main` is
called per lane and its colour written to an output buffer.  It is driven as a competent
moderngl user would: every buffer (inputs, output, uniform blocks) made once and reused; per
call its cbuffers packed from SPIRV-Cross's reflection and written, the same float32 lane
arrays written, one dispatch, and the output read into a fresh array with `read_into`.  The
two run in rounds of one call each, in alternating order; wall time and this process's CPU
time (llvmpipe's threads included, which other processes disturb less) are reported as
medians and as the spread of the per-round ratios, with the largest difference between
their results as a check that both compute the same thing, and each step of one call timed
to glFinish as the anatomy of the difference.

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
import statistics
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


def _baseline_compute(frag: str, local_size: int) -> tuple[str, list[tuple[str, int]]]:
    """SPIRV-Cross's fragment shader as a compute shader of `local_size` invocations per
    group (the size hlslc's own wrapper uses, so the two differ only in their bodies); returns
    the source and, per input buffer (bindings 3, 4, ...), the varying's GLSL name and
    component count."""
    inputs = []
    decls = [f"layout(local_size_x = {local_size}) in;", "uniform uint lane_count;"]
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


class _Baseline:
    """SPIRV-Cross's PS in a compute shader, driven as a competent moderngl user would: its
    buffers (inputs, output, one per uniform block) made once and reused, per call the
    cbuffers packed from SPIRV-Cross's reflection and written, the lanes written, one
    dispatch, and the output read into a fresh array (a result the caller may keep)."""

    def __init__(self, ctx, frag: str, reflect: dict, n: int, local_size: int):
        src, self.inputs = _baseline_compute(frag, local_size)
        self.ctx, self.reflect, self.n, self.local_size = ctx, reflect, n, local_size
        self.prog = ctx.compute_shader(src)
        self.in_bufs = [ctx.buffer(reserve=n * c * 4) for _, c in self.inputs]
        self.out_buf = ctx.buffer(reserve=n * 16)
        self.ubos = [ctx.buffer(reserve=u["block_size"]) for u in reflect["ubos"]]
        self.keys = [name.replace("_", ".", 1) for name, _ in self.inputs]  # pin_PosW -> pin.PosW

    def __call__(self, x: dict, values: dict) -> np.ndarray:
        for buf, ubo in zip(self.ubos, self.reflect["ubos"], strict=True):
            buf.write(_pack_reflected(ubo, self.reflect["types"], values))
            buf.bind_to_uniform_block(ubo["binding"])
        for k, (buf, key) in enumerate(zip(self.in_bufs, self.keys, strict=True)):
            buf.write(x[key])
            buf.bind_to_storage_buffer(3 + k)
        self.out_buf.bind_to_storage_buffer(2)
        self.prog["lane_count"].value = self.n
        self.prog.run(group_x=(self.n + self.local_size - 1) // self.local_size)
        out = np.empty((self.n, 4), np.float32)
        self.out_buf.read_into(out)
        return out

    def release(self) -> None:
        for o in (*self.in_bufs, self.out_buf, *self.ubos, self.prog):
            o.release()


def _rounds(fns: dict, repeat: int, warmup: int) -> dict[str, dict[str, list[float]]]:
    """Wall and CPU seconds (this process, llvmpipe's threads included) of each call, the
    functions run in turn and in alternating order round by round, so that neither always
    runs first and load on the shared machine hits both alike."""
    names = list(fns)
    for _ in range(warmup):
        for f in fns.values():
            f()
    times = {name: {"wall": [], "cpu": []} for name in names}
    for r in range(repeat):
        for name in (names if r % 2 == 0 else names[::-1]):
            w, c = time.perf_counter(), time.process_time()
            fns[name]()
            times[name]["cpu"].append(time.process_time() - c)
            times[name]["wall"].append(time.perf_counter() - w)
    return times


def _phases(ev, base: _Baseline, x: dict, values: dict, repeat: int) -> dict[str, list[float]]:
    """Medians (ms, wall) of each step of one call, each step timed to glFinish: where the
    time goes.  Not the comparison (which has no glFinish in it), only its anatomy."""
    from hlslc.run import contract
    from hlslc.run.gl import bind_uniforms

    ctx = ev.ctx
    steps: dict[str, list[list[float]]] = {}

    def timed(name: str, side: int, fn):
        ctx.finish()
        t = time.perf_counter()
        out = fn()
        ctx.finish()
        steps.setdefault(name, [[], []])[side].append((time.perf_counter() - t) * 1e3)
        return out

    n = base.n
    for _ in range(repeat):
        arrays = timed("inputs checked", 0, lambda: contract.check_inputs(ev.signature, x))
        timed("cbuffers packed and written", 0, lambda: bind_uniforms(
            ctx, [ev.shader], values, ev.poison, pool=ev.pool))
        pins: list[int] = []
        timed("lanes uploaded", 0, lambda arrays=arrays, pins=pins: ev._upload(arrays, n, pins))
        raw = ev._bind_outputs(n, pins)
        timed("dispatch", 0, lambda: ev._dispatch(n))

        def read(raw=raw, pins=pins):
            ev._read(raw)
            if pins:
                ctx.finish()
                ev._pinner.release(pins)
            return ev._results(n, raw)

        timed("outputs read back", 0, read)

        def ubos():
            for buf, ubo in zip(base.ubos, base.reflect["ubos"], strict=True):
                buf.write(_pack_reflected(ubo, base.reflect["types"], values))
                buf.bind_to_uniform_block(ubo["binding"])

        def upload():
            for k, (buf, key) in enumerate(zip(base.in_bufs, base.keys, strict=True)):
                buf.write(x[key])
                buf.bind_to_storage_buffer(3 + k)

        def dispatch():
            base.out_buf.bind_to_storage_buffer(2)
            base.prog["lane_count"].value = n
            base.prog.run(group_x=(n + base.local_size - 1) // base.local_size)

        def read():
            out = np.empty((n, 4), np.float32)
            base.out_buf.read_into(out)

        steps.setdefault("inputs checked", [[], []])[1].append(0.0)
        timed("cbuffers packed and written", 1, ubos)
        timed("lanes uploaded", 1, upload)
        timed("dispatch", 1, dispatch)
        timed("outputs read back", 1, read)
    return {k: [statistics.median(v[0]), statistics.median(v[1])] for k, v in steps.items()}


def run_eval(quick: bool) -> str:
    from hlslc.back.glsl_compute import LOCAL_SIZE
    from hlslc.bench import header
    from hlslc.bench.numpy_bench import compile_ps, lanes, scene
    from hlslc.run.gl import Evaluator, get_context, load_function, pinner

    n = 1 << 20
    repeat = 11 if quick else 41
    ctx = get_context()
    values = scene(3, 0, 0)
    x = lanes(n)
    module = compile_ps((3, 0, 0))
    ev = load_function(module, "PS")
    copying = Evaluator(module, "PS", pinned=False)
    pinned = pinner(ctx) is not None
    with tempfile.TemporaryDirectory() as tmp:
        frag, reflect, _ = _spirv_cross_ps(tmp)
    base = _Baseline(ctx, frag, reflect, n, ev.lanes.local_size)
    got: dict[str, np.ndarray] = {}

    def ours():
        got["hlslc"] = ev(x, values)["return"]

    def ours_copying():
        got["copy"] = copying(x, values)["return"]

    def baseline():
        got["baseline"] = base(x, values)

    fns = {"hlslc": ours, "baseline": baseline}
    if pinned:
        fns["copy"] = ours_copying
    t = _rounds(fns, repeat, warmup=3)
    diff = max(float(np.max(np.abs(got[k] - got["baseline"]))) for k in fns)
    phases = _phases(ev, base, x, values, 5 if quick else 9)
    base.release()
    med = {k: {c: statistics.median(v[c]) for c in ("wall", "cpu")} for k, v in t.items()}

    def spread(c: str, who: str = "hlslc") -> str:
        r = sorted(a / b for a, b in zip(t[who][c], t["baseline"][c], strict=True))
        q1, q3 = r[len(r) // 4], r[(3 * len(r)) // 4]
        return (f"{statistics.median(r):.3f}x (middle half {q1:.3f}-{q3:.3f}, "
                f"all {r[0]:.3f}-{r[-1]:.3f})")

    ratio = {c: med["hlslc"][c] / med["baseline"][c] for c in ("wall", "cpu")}
    met = "met" if ratio["wall"] <= 1.0 and ratio["cpu"] <= 1.0 else "MISSES"
    renderer = ctx.info.get("GL_RENDERER", "?")
    lines = [
        header("GL evaluation: `load_function` vs SPIRV-Cross's GLSL in a compute shader"),
        f"Default.hlsl PS, 3 directional lights, 2^20 lanes (float32) on `{renderer}` "
        f"(GL {ctx.info.get('GL_VERSION', '?')}); {repeat} rounds after 3 warm-up rounds, each "
        "round one call of each, in alternating order.  Both include uploads and readback; "
        f"both dispatch groups of {LOCAL_SIZE} invocations, reuse their buffers and read the "
        "output into a fresh array.  *wall*: elapsed time of the call; *CPU*: CPU time of this "
        "process over the call, llvmpipe's worker threads included (other processes on the "
        "shared machine disturb it far less than wall time).",
        "",
        "| evaluator | wall (median) | CPU (median) |",
        "|---|---|---|",
        f"| hlslc `load_function(PS)` (`hlslc eval --backend gl`) | "
        f"{med['hlslc']['wall'] * 1e3:.1f} ms | {med['hlslc']['cpu'] * 1e3:.1f} ms |",
        *([f"| hlslc, copy path (`Evaluator(..., pinned=False)`, as on a driver without "
           f"GL_AMD_pinned_memory) | {med['copy']['wall'] * 1e3:.1f} ms | "
           f"{med['copy']['cpu'] * 1e3:.1f} ms |"] if pinned else []),
        f"| SPIRV-Cross GLSL in a compute shader, plain write + read | "
        f"{med['baseline']['wall'] * 1e3:.1f} ms | {med['baseline']['cpu'] * 1e3:.1f} ms |",
        "",
        f"hlslc / baseline, ratio of the medians: **{ratio['wall']:.3f}x** wall, "
        f"**{ratio['cpu']:.3f}x** CPU (target: at most 1.0x; {met}).  Per-round ratios: wall "
        f"{spread('wall')}; CPU {spread('cpu')}."
        + (f"  The copy path / baseline: {med['copy']['wall'] / med['baseline']['wall']:.3f}x "
           f"wall, {med['copy']['cpu'] / med['baseline']['cpu']:.3f}x CPU (per round: wall "
           f"{spread('wall', 'copy')}; CPU {spread('cpu', 'copy')})." if pinned else "")
        + f"  Largest difference between any two results: {diff:.2e}.",
        "",
        ("With GL_AMD_pinned_memory (this driver has it) hlslc hands the caller's input "
         "arrays and a fresh result array to the driver as the storage buffers themselves, so "
         "a call copies nothing either way; the baseline, as moderngl offers, writes and reads "
         "its buffers." if pinned else "This driver has no GL_AMD_pinned_memory: hlslc copies "
         "each input leaf into a pooled buffer and reads the output back, as the baseline "
         "does."),
        "",
        "Where one call's time goes (each step timed to glFinish, medians in ms, wall):",
        "",
        "| step | hlslc | baseline |",
        "|---|---|---|",
        *[f"| {k} | {v[0]:.2f} | {v[1]:.2f} |" for k, v in phases.items()],
        "",
        "The dispatch differs by what the two shaders compute: hlslc's `pow` follows D3D's "
        "value for every x (x = 0 and x < 0 by cases, so that no driver's pow can change it), "
        "SPIRV-Cross calls GLSL's `pow`, which GLSL leaves undefined for x <= 0.",
        "",
    ]
    return "\n".join(lines)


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
