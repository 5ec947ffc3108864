"""`hlslc accuracy` / `hlslc bench accuracy`: what accuracy costs in time, every knob measured.

Stage: benchmarks (over the scene renderer and both runtimes).  `study(shader, scene, size)`
rasterizes the scene's G-buffer once on GL (`hlslc.scene.render.gbuffer`), then shades those
same pixels under every configuration of `configurations()` -- NumPy float64/32/16, GL float32,
`--fp d3d`/`ieee`, `--stable`, each `--fast` rewrite, Schlick or exact Fresnel, a float16
G-buffer, GLSL `mediump`, the generic uber-shader against the scene-specialized one, and
per-vertex against per-pixel GL renders at several tessellation levels -- and measures each:

* time per pixel: the median over repeated runs, every configuration run in turn within one
  loop (`timing.interleaved_medians`) so load on the shared machine hits them alike;
* error against the float64 reference of the exact model (NumPy float64, IEEE rules, exact
  Fresnel, per pixel, nothing folded) on the same G-buffer: median, p99.9 and max in float32
  ULP of the reference, the worst relative error |d| / max(|ref|, 1/255), and after the display
  transform -- clamp to [0, 1], times 255, round to nearest, as a UNORM8 render target stores
  the linear colour the shader returns (no sRGB encode: Luna's back buffer is R8G8B8A8_UNORM) --
  the worst step and the share of pixels whose 8-bit value changes in some channel.

Every error is over RGB (alpha is the material's, a copy); a pixel's error is its worst
channel.  `frontier` marks the configurations no other beats on both time and p99.9 error;
`recommend` picks, per backend, the fastest configuration whose *worst* pixel meets a budget.
The report (`markdown`), the JSON (`to_json`), the scatter plot and the error heatmaps come
from one `Study`, measured in one run.

Invariants: every configuration is a real evaluation (nothing is assumed or copied from
another); the reference is computed once per G-buffer; a configuration that cannot run here
(no GL) is reported as not measured, never dropped silently.
"""

from __future__ import annotations

import glob
import json
import os
import re
import time
from dataclasses import asdict, dataclass, field

import numpy as np

from hlslc.bench import REPO_ROOT, as_uploaded, header, machine_line

BUDGETS = (("1 ULP", "max_ulp", 1.0), ("1e-4 relative", "max_rel", 1e-4),
           ("1/255 per channel", "max_abs8", 1.0 / 255.0))
TESSELLATION = (0.25, 0.5, 1.0, 2.0)  # factors on the scene meshes' slices/stacks/m/n
_TESS_KEYS = ("slices", "stacks", "m", "n")


@dataclass
class Config:
    """One way of computing the image."""

    label: str
    backend: str  # 'numpy', 'gl' (lanes through the compute wrapper) or 'gl-render'
    dtype: str = "float32"
    fp: str = "d3d"
    stable: bool = False
    fast: tuple[str, ...] = ()
    exact: bool = True  # FRESNEL_EXACT=1 (the reference model) or Schlick
    generic: bool = False  # the 16-light uber-shader instead of the scene's specialization
    gbuffer16: bool = False  # PosW and NormalW stored as float16
    mediump: bool = False  # GLSL `precision mediump float`
    per_vertex: bool = False  # gl-render: PerVertex.hlsl instead of the per-pixel shader
    tess: float = 1.0  # gl-render: tessellation factor

    @property
    def family(self) -> str:
        return "numpy" if self.backend == "numpy" else "gl"


@dataclass
class Result:
    config: Config
    pixels: int
    ns_per_pixel: float | None = None
    median_ulp: float | None = None
    p999_ulp: float | None = None
    max_ulp: float | None = None
    max_rel: float | None = None
    max_abs8: float | None = None  # worst |clamp(got) - clamp(ref)| per channel
    max_steps8: int | None = None
    changed8: float | None = None  # share of pixels whose 8-bit value changes
    frontier: bool = False
    note: str = ""
    ulp_image: np.ndarray | None = field(default=None, repr=False)


def _rewrites(prefix: str, backend: str, fast_names, stable: bool) -> list[Config]:
    """`--stable` and each `--fast` rewrite (and all of them) on one backend."""
    out = [Config(f"{prefix} stable", backend, stable=True)] if stable else []
    out += [Config(f"{prefix} fast={n}", backend, fast=(n,)) for n in fast_names]
    if len(fast_names) > 1:
        out.append(Config(f"{prefix} fast=all", backend, fast=tuple(fast_names)))
    return out


def configurations(fast_names=("pow", "rsqrt", "halfvec"), gl: bool = True,
                   stable: bool = True, renders: bool = True) -> list[Config]:
    out = [Config("np f64", "numpy", "float64"), Config("np f64 ieee", "numpy", "float64", "ieee"),
           Config("np f32", "numpy"), Config("np f32 ieee", "numpy", fp="ieee"),
           Config("np f16", "numpy", "float16"),
           Config("np f32 schlick", "numpy", exact=False),
           Config("np f64 schlick", "numpy", "float64", exact=False),
           Config("np f32 generic", "numpy", generic=True),
           Config("np f32 gbuf16", "numpy", gbuffer16=True)]
    out += _rewrites("np f32", "numpy", fast_names, stable)
    if gl:
        out += [Config("gl f32", "gl"), Config("gl f32 schlick", "gl", exact=False),
                Config("gl f32 generic", "gl", generic=True),
                Config("gl f32 gbuf16", "gl", gbuffer16=True),
                Config("gl f32 mediump", "gl", mediump=True)]
        out += _rewrites("gl f32", "gl", fast_names, stable)
        if renders:
            for t in TESSELLATION:
                out.append(Config(f"gl render per-pixel x{t:g}", "gl-render", tess=t))
                out.append(Config(f"gl render per-vertex x{t:g}", "gl-render",
                                  per_vertex=True, tess=t))
    return out


# --- errors -------------------------------------------------------------------------------------

def errors(got: np.ndarray, ref: np.ndarray) -> dict:
    """The error measures of the module docstring; got, ref (N, 3+); NaN and inf are errors of
    infinite size."""
    g = got[:, :3].astype(np.float64)
    r = ref[:, :3].astype(np.float64)
    ulp = np.spacing(np.abs(r).astype(np.float32)).astype(np.float64)
    d = np.abs(g - r)
    d = np.where(np.isfinite(d), d, np.inf)
    per_pixel = (d / ulp).max(axis=1)
    rel = (d / np.maximum(np.abs(r), 1.0 / 255.0)).max()
    cg = np.clip(np.nan_to_num(g, nan=0.0), 0.0, 1.0)
    cr = np.clip(r, 0.0, 1.0)
    steps = np.abs(np.rint(cg * 255.0) - np.rint(cr * 255.0)).max(axis=1)
    n = max(len(per_pixel), 1)
    return {"median_ulp": float(np.median(per_pixel)) if len(per_pixel) else 0.0,
            # 'higher': a sample, never an interpolation (which inf would turn into NaN)
            "p999_ulp": float(np.percentile(per_pixel, 99.9, method="higher"))
            if len(per_pixel) else 0.0,
            "max_ulp": float(per_pixel.max(initial=0.0)),
            "max_rel": float(rel) if len(per_pixel) else 0.0,
            "max_abs8": float(np.abs(cg - cr).max(initial=0.0)),
            "max_steps8": int(steps.max(initial=0)),
            "changed8": float(np.count_nonzero(steps) / n), "per_pixel": per_pixel}


# --- the scene and its pixels -------------------------------------------------------------------

@dataclass
class _Frame:
    """A G-buffer and what shading it needs: lit pixels grouped by material."""

    scene: object
    state: object
    plan: object
    generic: object
    size: tuple[int, int]
    gb: dict
    groups: list  # (material name, lanes)
    order: np.ndarray  # the lanes of all groups, concatenated (the pixel order of results)


def tessellated(path: str, factor: float):
    """The scene at `path` with its meshes' slices/stacks/m/n scaled by `factor` (min 3)."""
    from hlslc.scene.schema import load_scene, parse_scene

    if factor == 1.0:
        return load_scene(path)
    with open(path, encoding="utf-8") as fh:
        text = fh.read()
    pattern = re.compile(r"\b(" + "|".join(_TESS_KEYS) + r")\s*=\s*(\d+)")
    text = pattern.sub(lambda m: f"{m[1]} = {max(3, round(int(m[2]) * factor))}", text)
    return parse_scene(text, path)


def frame(scene, size) -> _Frame:
    from hlslc.scene.render import gbuffer
    from hlslc.scene.specialize import plan

    p, g = plan(scene), plan(scene, generic=True)
    state = scene.at(0.0)
    gb = gbuffer(p.scene(state), size)
    draw = gb["draw"].reshape(-1)
    names = list(state.materials)
    mat_of = np.array([names.index(o.material) for o in state.objects])
    pixel_mat = np.where(draw >= 0, mat_of[np.clip(draw, 0, None)], -1)
    groups = [(name, np.flatnonzero(pixel_mat == i)) for i, name in enumerate(names)]
    groups = [(n, lanes) for n, lanes in groups if lanes.size]
    order = np.concatenate([lanes for _, lanes in groups]) if groups else np.zeros(0, int)
    return _Frame(scene, state, p, g, size, gb, groups, order)


def _values(fr: _Frame, name: str, generic: bool) -> dict:
    w, h = fr.size
    plan = fr.generic if generic else fr.plan
    state = plan.scene(fr.state)
    return as_uploaded({**state.cb_pass(w, h), **state.materials[name].cb()})


def _defines(fr: _Frame, c: Config) -> dict:
    plan = fr.generic if c.generic else fr.plan
    return {**plan.defines, "FRESNEL_EXACT": "1" if c.exact else "0"}


def _constants(fr: _Frame, c: Config, name: str) -> dict | None:
    if c.generic:
        return None
    return {**fr.plan.pass_constants, **fr.plan.material_constants.get(name, {})}


def _inputs(fr: _Frame, module, lanes, gbuffer16: bool) -> dict:
    from hlslc.scene.render import _ps_inputs

    pos = fr.gb["PosW"].reshape(-1, 3)[lanes]
    nrm = fr.gb["NormalW"].reshape(-1, 3)[lanes]
    if gbuffer16:
        pos, nrm = (a.astype(np.float16).astype(np.float32) for a in (pos, nrm))
    return _ps_inputs(module, pos, nrm, lanes, fr.size[0])


def _given(module, values: dict, lights: int) -> dict:
    from hlslc.scene.render import _read_uniforms

    names = _read_uniforms(module)
    given = {k: v for k, v in values.items() if k in names and k != "gLights"}
    if "gLights" in names:
        given.update({f"gLights[{i}]": x for i, x in enumerate(values["gLights"][:lights])})
    return given


def _mediump(ev) -> None:
    """Recompile a GL evaluator's program with `precision mediump float` declared."""
    from hlslc.run.gl import _compiled

    src = ev.shader.source
    first, rest = src.split("\n", 1)
    ev.program = _compiled(ev.ctx, f"{first}\nprecision mediump float;\n{rest}")
    name = ev.lanes.lane_count
    ev._lane_count = ev.program[name] if name in ev.program else None


def lane_runner(fr: _Frame, shader: str, c: Config):
    """A function shading every lit pixel under `c`, returning (N, 4) in `fr.order`."""
    from hlslc.scene.render import compile_entry

    calls = []
    for name, lanes in fr.groups:
        module = compile_entry(shader, "PS", _defines(fr, c), _constants(fr, c, name))
        if c.backend == "numpy":
            from hlslc.run.np import load_function

            ev = load_function(module, "PS", dtype=c.dtype, fp=c.fp, stable=c.stable,
                               fast=c.fast)
        else:
            from hlslc.run.gl import load_function

            ev = load_function(module, "PS", stable=c.stable, fast=c.fast)
            if c.mediump:
                _mediump(ev)
        plan = fr.generic if c.generic else fr.plan
        given = _given(module, _values(fr, name, c.generic), sum(plan.counts))
        calls.append((ev, _inputs(fr, module, lanes, c.gbuffer16), given))

    def run() -> np.ndarray:
        return np.concatenate([np.asarray(ev(inp, u)["return"], np.float64)
                               for ev, inp, u in calls])
    return run


def render_runner(shader_pp: str, shader_pv: str, fr: _Frame, c: Config):
    """A function rendering the frame on GL (per pixel or per vertex), returning the lit
    pixels (N, 4) in `fr.order`; timed whole (uploads, draws, read-back)."""
    from hlslc.run.gl import compile_pair, get_context, render_glsl
    from hlslc.scene.frames import GLFrameResources
    from hlslc.scene.render import CLEAR, _vertices, compile_entry

    path = shader_pv if c.per_vertex else shader_pp
    defines = _defines(fr, c)
    vs, ps = compile_pair(compile_entry(path, "VS", defines), compile_entry(path, "PS", defines))
    state = fr.plan.scene(fr.state)
    ctx = get_context()
    w, h = fr.size

    def run() -> np.ndarray:
        res = GLFrameResources(ctx, vs, ps, 1)
        try:
            k = res.begin(0, state, fr.size, 0.0, 0.0)
            draws = [(_vertices(o), o.mesh.indices, res.binder(k, i, o.material))
                     for i, o in enumerate(state.objects)]
            img = render_glsl(vs, ps, draws, fr.size, CLEAR)
        finally:
            res.release()
        return img.reshape(w * h, 4)[fr.order].astype(np.float64)
    return run


def reference(fr: _Frame, shader: str) -> np.ndarray:
    """The float64 reference of the exact model on the frame's G-buffer (see the docstring)."""
    from hlslc.run.np import load_function
    from hlslc.scene.render import compile_entry

    ref = Config("reference", "numpy", "float64", "ieee", exact=True)
    out = []
    for name, lanes in fr.groups:
        module = compile_entry(shader, "PS", _defines(fr, ref), None)
        ev = load_function(module, "PS", dtype="float64", fp="ieee")
        given = _given(module, _values(fr, name, False), sum(fr.plan.counts))
        out.append(np.asarray(ev(_inputs(fr, module, lanes, False), given)["return"],
                              np.float64))
    return np.concatenate(out) if out else np.zeros((0, 4))


def oracle_check(fr: _Frame, ref: np.ndarray) -> float:
    """max |reference - hand-written oracle| (reference/oracles.py, exact Fresnel): the
    reference itself checked by code that shares nothing with hlslc.  Reference shaders only."""
    from hlslc.reference import oracles

    worst = 0.0
    start = 0
    for name, lanes in fr.groups:
        values = _values(fr, name, False)
        pos = fr.gb["PosW"].reshape(-1, 3)[lanes].astype(np.float64)
        nrm = fr.gb["NormalW"].reshape(-1, 3)[lanes].astype(np.float64)
        want = oracles.ps(pos, nrm, values, values, *fr.plan.counts, fresnel_exact_=True)
        got = ref[start:start + lanes.size]
        start += lanes.size
        worst = max(worst, float(np.abs(got[:, :3] - want[:, :3]).max(initial=0.0)))
    return worst


# --- the study ----------------------------------------------------------------------------------

@dataclass
class Study:
    shader: str
    scene: str
    size: tuple[int, int]
    pixels: int
    results: list[Result]
    machine: str
    driver: str
    seconds: float
    oracle_diff: float | None = None
    repeat: int = 0


def _driver() -> str:
    try:
        from hlslc.run.gl import get_context

        info = get_context().info
        return f"{info.get('GL_RENDERER', '?')}, OpenGL {info.get('GL_VERSION', '?')}"
    except Exception as exc:  # noqa: BLE001 -- no GL here: say why
        return f"no GL ({exc})"


def study(shader: str, scene_path: str, size=(256, 256), *, configs=None, repeat: int = 5,
          progress: bool = True, per_vertex_shader: str | None = None,
          oracle: bool = False) -> Study:
    """Measure every configuration (see the module docstring)."""
    from tqdm import tqdm

    from hlslc.bench.timing import interleaved_medians
    from hlslc.scene.render import DEFAULT_SHADER, PER_VERTEX_SHADER

    t_start = time.perf_counter()
    configs = list(configs if configs is not None else configurations())
    base_scene = tessellated(scene_path, 1.0)
    frames = {1.0: frame(base_scene, size)}
    refs = {1.0: reference(frames[1.0], shader)}
    renders = [c for c in configs if c.backend == "gl-render"]
    can_render = shader == DEFAULT_SHADER or per_vertex_shader is not None
    bar = tqdm(total=len(configs) + len({c.tess for c in renders}), desc="accuracy",
               unit="step", disable=not progress, leave=False)
    results: dict[str, Result] = {}
    runners = {}
    for c in configs:
        bar.set_postfix_str(c.label)
        fr = frames[1.0]
        if c.backend == "gl-render":
            if not can_render:
                results[c.label] = Result(c, 0, note="not measured: the renders need "
                                           "Default.hlsl or --per-vertex-shader")
                bar.update()
                continue
            if c.tess not in frames:
                frames[c.tess] = frame(tessellated(scene_path, c.tess), size)
                refs[c.tess] = reference(frames[c.tess], shader)
                bar.update()
            fr = frames[c.tess]
            run = render_runner(shader, per_vertex_shader or PER_VERTEX_SHADER, fr, c)
        else:
            run = lane_runner(fr, shader, c)
        try:
            got = run()
        except Exception as exc:  # noqa: BLE001 -- a configuration that cannot run here
            results[c.label] = Result(c, 0, note=f"not measured: {exc}".splitlines()[0])
            bar.update()
            continue
        e = errors(got, refs[c.tess])
        per_pixel = e.pop("per_pixel")
        img = np.full(size[1] * size[0], np.nan)
        img[fr.order] = per_pixel
        results[c.label] = Result(c, int(fr.order.size), **e,
                                  ulp_image=img.reshape(size[1], size[0]))
        runners[c.label] = run
        bar.update()
    bar.close()
    # Every runner ran once above (the warm-up); the bar's update is microseconds against
    # the milliseconds of a call.
    tbar = tqdm(total=len(runners) * repeat, desc="timing", unit="run",
                disable=not progress, leave=False)

    def ticking(fn):
        def run():
            fn()
            tbar.update()
        return run
    medians = interleaved_medians({k: ticking(fn) for k, fn in runners.items()},
                                  repeat=repeat, warmup=0)
    tbar.close()
    for label, t in medians.items():
        r = results[label]
        r.ns_per_pixel = t / max(r.pixels, 1) * 1e9
    out = [results[c.label] for c in configs]
    mark_frontier(out)
    diff = oracle_check(frames[1.0], refs[1.0]) if oracle else None
    return Study(shader, scene_path, size, int(frames[1.0].order.size), out, machine_line(),
                 _driver(), time.perf_counter() - t_start, diff, repeat)


def _measured(results):
    return [r for r in results if r.ns_per_pixel is not None and r.p999_ulp is not None]


def mark_frontier(results: list[Result]) -> None:
    """frontier = True for the measured results that no other beats on both time per pixel
    and p99.9 error (ties broken by max error)."""
    pts = _measured(results)
    for r in pts:
        key = (r.p999_ulp, r.max_ulp)
        r.frontier = not any(o is not r and o.ns_per_pixel <= r.ns_per_pixel and
                             (o.p999_ulp, o.max_ulp) <= key and
                             (o.ns_per_pixel < r.ns_per_pixel or (o.p999_ulp, o.max_ulp) < key)
                             for o in pts)


NOISE = 1.10  # timings within 10% are not told apart on this shared machine (docs/performance.md)


def recommend(results: list[Result]) -> list[tuple[str, str, Result | None]]:
    """(budget, family, the fastest result meeting it on every pixel, or None).  Results
    within NOISE of the fastest such time count as equally fast; of those the most accurate
    (lowest max ULP) is picked, so noise never trades accuracy away."""
    out = []
    for budget, key, limit in BUDGETS:
        for family in ("numpy", "gl"):
            ok = [r for r in _measured(results)
                  if r.config.family == family and getattr(r, key) <= limit]
            pick = None
            if ok:
                best = min(r.ns_per_pixel for r in ok)
                tied = [r for r in ok if r.ns_per_pixel <= best * NOISE]
                pick = min(tied, key=lambda r: (r.max_ulp, r.ns_per_pixel))
            out.append((budget, family, pick))
    return out


# --- output -------------------------------------------------------------------------------------

def to_json(s: Study) -> dict:
    rows = []
    for r in s.results:
        d = {k: v for k, v in asdict(r).items() if k not in ("config", "ulp_image")}
        d["config"] = asdict(r.config)
        rows.append(d)
    return {"shader": s.shader, "scene": s.scene, "size": list(s.size), "pixels": s.pixels,
            "machine": s.machine, "driver": s.driver, "seconds": s.seconds,
            "repeat": s.repeat, "oracle_max_abs_diff": s.oracle_diff, "results": rows,
            "recommendations": [{"budget": b, "backend": f,
                                 "config": r.config.label if r else None}
                                for b, f, r in recommend(s.results)]}


def _fmt(x, spec=".3g") -> str:
    if x is None:
        return "-"
    if isinstance(x, float) and not np.isfinite(x):
        return "inf"
    return format(x, spec)


def table(s: Study) -> str:
    lines = ["| configuration | ns/pixel | median ULP | p99.9 ULP | max ULP | max rel | "
             "max 8-bit steps | pixels changed (8-bit) | frontier |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in s.results:
        if r.ns_per_pixel is None:
            lines.append(f"| {r.config.label} | {r.note or 'not measured'} |||||||| |")
            continue
        lines.append(f"| {r.config.label} | {r.ns_per_pixel:.0f} | {_fmt(r.median_ulp)} | "
                     f"{_fmt(r.p999_ulp)} | {_fmt(r.max_ulp)} | {_fmt(r.max_rel, '.2e')} | "
                     f"{r.max_steps8} | {100 * r.changed8:.2f}% | "
                     f"{'yes' if r.frontier else ''} |")
    return "\n".join(lines)


def recommendation_table(s: Study) -> str:
    lines = ["| budget (every pixel) | NumPy | GL |", "|---|---|---|"]
    rec = recommend(s.results)
    for i, (budget, _key, _limit) in enumerate(BUDGETS):
        cells = []
        for _b, _f, r in rec[2 * i:2 * i + 2]:
            cells.append("none measured meets it" if r is None else
                         f"{r.config.label} ({r.ns_per_pixel:.0f} ns/pixel)")
        lines.append(f"| {budget} | {cells[0]} | {cells[1]} |")
    return "\n".join(lines)


def _matplotlib():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    return plt


def write_plots(s: Study, out_dir: str, prefix: str = "accuracy") -> dict[str, str]:
    """The scatter (time vs p99.9 ULP, frontier marked, each point labelled) and a heatmap
    per frontier point; {} when matplotlib is missing (the caller says so)."""
    plt = _matplotlib()
    if plt is None:
        return {}
    os.makedirs(out_dir, exist_ok=True)
    files = {}
    pts = _measured(s.results)
    fig, ax = plt.subplots(figsize=(13, 7), dpi=100)
    fig.subplots_adjust(left=0.07, right=0.74, bottom=0.09, top=0.94)
    for i, r in enumerate(pts):
        y = max(r.p999_ulp, 0.1) if np.isfinite(r.p999_ulp) else 1e9
        color = "tab:blue" if r.config.family == "numpy" else "tab:orange"
        ax.scatter(r.ns_per_pixel, y, c=color, marker="*" if r.frontier else "o",
                   s=140 if r.frontier else 40, edgecolors="k" if r.frontier else "none")
        # Points are numbered (a cluster of labels would overlap) and listed beside the plot.
        ax.annotate(str(i + 1), (r.ns_per_pixel, y), fontsize=7,
                    xytext=(3 + 6 * (i % 3), 2 + 6 * (i % 2)), textcoords="offset points")
    front = sorted((r for r in pts if r.frontier), key=lambda r: r.ns_per_pixel)
    if front:
        ax.step([r.ns_per_pixel for r in front], [max(r.p999_ulp, 0.1) for r in front],
                where="post", color="k", lw=1, ls="--", label="Pareto frontier")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("time per pixel (ns, median; log)")
    ax.set_ylabel("p99.9 error, float32 ULP of the float64 exact reference (log; 0 shown as 0.1)")
    ax.set_title(f"{os.path.basename(s.shader)} on {os.path.basename(s.scene)} "
                 f"{s.size[0]}x{s.size[1]}: blue NumPy, orange GL, stars (*): frontier",
                 fontsize=10)
    ax.legend(loc="upper right")
    ax.grid(True, which="both", alpha=0.3)
    key = "\n".join(f"{i + 1:2d} {'*' if r.frontier else ' '} {r.config.label}"
                    for i, r in enumerate(pts))
    fig.text(0.755, 0.94, key, fontsize=7, family="monospace", va="top")
    path = os.path.join(out_dir, f"{prefix}_frontier.png")
    fig.savefig(path)
    plt.close(fig)
    files["frontier"] = path
    for r in front:
        if r.ulp_image is None:
            continue
        files[r.config.label] = _heatmap(plt, r, out_dir, prefix)
    return files


def slug(label: str) -> str:
    return re.sub(r"[^a-z0-9]+", "_", label.lower()).strip("_")


def _heatmap(plt, r: Result, out_dir: str, prefix: str) -> str:
    img = r.ulp_image
    fig, ax = plt.subplots(figsize=(7, 6), dpi=100)
    # NaN is background (no surface), left blank; an infinite error (NaN or inf computed) is
    # drawn as the largest finite one.
    top = np.max(img[np.isfinite(img)], initial=1.0)
    shown = np.log10(np.where(np.isinf(img), top, img) + 1.0)
    cmap = plt.get_cmap("magma").copy()
    cmap.set_bad("white")
    im = ax.imshow(np.ma.masked_invalid(shown), cmap=cmap, interpolation="nearest")
    fig.colorbar(im, ax=ax, label="log10(1 + error in float32 ULP)")
    finite = np.where(np.isnan(img), -1.0, np.where(np.isfinite(img), img, 1e30))
    wy, wx = np.unravel_index(int(np.argmax(finite)), img.shape)
    ax.plot(wx, wy, "c+", ms=16, mew=2, label=f"worst {_fmt(r.max_ulp)} ULP")
    if np.isfinite(r.p999_ulp):
        near = np.abs(np.where(np.isnan(img), np.inf, img) - r.p999_ulp)
        py, px = np.unravel_index(int(np.argmin(near)), img.shape)
        ax.plot(px, py, "gx", ms=12, mew=2, label=f"a p99.9 pixel ({_fmt(r.p999_ulp)} ULP)")
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title(f"{r.config.label}: error against the float64 exact model")
    ax.set_axis_off()
    path = os.path.join(out_dir, f"{prefix}_{slug(r.config.label)}.png")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def markdown(s: Study, images: dict[str, str], rel_to: str) -> str:
    def rel(p):
        return os.path.relpath(p, rel_to)

    plot = (f"![time against error]({rel(images['frontier'])})\n" if "frontier" in images else
            "No plot: matplotlib is not installed (`pip install hlslc[plots]`).\n")
    heat = "\n".join(f"![{k}]({rel(v)})" for k, v in images.items() if k != "frontier")
    return "\n".join([
        f"Shader `{os.path.relpath(s.shader, REPO_ROOT)}`, scene "
        f"`{os.path.relpath(s.scene, REPO_ROOT)}`, {s.size[0]}x{s.size[1]} "
        f"({s.pixels} lit pixels); GL: {s.driver}.  Each time is the median of {s.repeat} "
        "runs, all configurations run in turn in one loop; the whole study took "
        f"{s.seconds:.1f} s.\n",
        table(s), "",
        "### Recommendation\n",
        "The fastest measured configuration whose worst pixel meets the budget; times within "
        f"{round((NOISE - 1) * 100)}% of the fastest count as a tie, won by the more "
        "accurate.\n", recommendation_table(s), "", plot,
        "### Where the error sits (frontier points)\n", heat or "(none)", ""])


_REWRITE_SRC = """
float P(float x, float y) { return pow(x, y); }
float3 N(float3 v) { return normalize(v); }
float3 H(float3 a, float3 b) { return normalize(a + b); }
"""
# rewrite -> (function of _REWRITE_SRC it applies to, what the lanes hold)
_REWRITE_FN = {"pow": ("P", "x in [1/16, 16], y in [-4, 4]"),
               "rsqrt": ("N", "v of |v| in [1e-3, 1e3]"),
               "halfvec": ("H", "unit a, b up to 150 degrees apart")}


def _rewrite_inputs(name: str, n: int) -> dict:
    rng = np.random.default_rng(11)
    if name == "pow":
        return {"x": np.exp(rng.uniform(np.log(0.0625), np.log(16.0), n)).astype(np.float32),
                "y": rng.uniform(-4.0, 4.0, n).astype(np.float32)}
    v = rng.normal(size=(n, 3))
    if name == "rsqrt":
        return {"v": (v * np.exp(rng.uniform(-7, 7, (n, 1)))).astype(np.float32)}
    a = v / np.linalg.norm(v, axis=1, keepdims=True)
    t = np.cross(a, rng.normal(size=(n, 3)))
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    ang = np.radians(rng.uniform(0, 150.0, n))[:, None]
    return {"a": a.astype(np.float32),
            "b": (np.cos(ang) * a + np.sin(ang) * t).astype(np.float32)}


def rewrite_speedups(lanes: int = 1 << 18, repeat: int = 9) -> list[tuple]:
    """(rewrite, backend, plain ns/lane, fast ns/lane) for each rewrite on the expression it
    rewrites alone, plain and rewritten timed in turn in one loop."""
    from hlslc.bench.timing import interleaved_medians
    from hlslc.compiler import Options, compile_source

    module = compile_source(_REWRITE_SRC, "rewrites.hlsl", Options()).module
    out = []
    for name, (fn, _what) in _REWRITE_FN.items():
        inputs = _rewrite_inputs(name, lanes)
        for backend in ("numpy", "gl"):
            if backend == "numpy":
                from hlslc.run.np import load_function
            else:
                from hlslc.run.gl import load_function
            plain = load_function(module, fn)
            fast = load_function(module, fn, fast=(name,))
            t = interleaved_medians({"plain": lambda ev=plain, x=inputs: ev(x),
                                     "fast": lambda ev=fast, x=inputs: ev(x)}, repeat=repeat)
            out.append((name, backend, t["plain"] / lanes * 1e9, t["fast"] / lanes * 1e9))
    return out


def speedup_table(rows: list[tuple], s: Study | None = None) -> str:
    """Each rewrite alone (`rewrite_speedups`) and inside the whole pixel shader (the study's
    `np f32 fast=X` / `gl f32 fast=X` against `np f32` / `gl f32`)."""
    whole = {}
    if s is not None:
        by = {r.config.label: r for r in s.results}
        for fam, base in (("numpy", "np f32"), ("gl", "gl f32")):
            for name in _REWRITE_FN:
                a, b = by.get(base), by.get(f"{base} fast={name}")
                if a and b and a.ns_per_pixel and b.ns_per_pixel:
                    whole[(name, fam)] = a.ns_per_pixel / b.ns_per_pixel
    lines = ["| rewrite | backend | lanes hold | plain ns/lane | fast ns/lane | speed-up alone | "
             "speed-up in the PS |", "|---|---|---|---|---|---|---|"]
    for name, backend, plain, fast in rows:
        w = whole.get((name, backend))
        lines.append(f"| {name} | {backend} | {_REWRITE_FN[name][1]} | {plain:.2f} | "
                     f"{fast:.2f} | {plain / fast:.2f}x | "
                     f"{'-' if w is None else f'{w:.2f}x'} |")
    return "\n".join(lines)


def run(quick: bool = False) -> str:
    """`hlslc bench accuracy`: the study on the reference shader and scene.  Writes the plot
    and heatmaps (docs/images/accuracy_*.png) and docs/bench/accuracy.json, and returns the
    measured section, which the command splices into docs/accuracy.md (`bench.ELSEWHERE`)."""
    from hlslc.scene.render import DEFAULT_SHADER

    scene = os.path.join(REPO_ROOT, "reference", "scenes", "local_lights.toml")
    size = (128, 96) if quick else (256, 192)
    s = study(DEFAULT_SHADER, scene, size, repeat=3 if quick else 11, oracle=True)
    docs = os.path.join(REPO_ROOT, "docs")
    folder = os.path.join(docs, "images")
    # The frontier changes between runs: heatmaps of the last run's frontier must not linger.
    for old in glob.glob(os.path.join(folder, "accuracy_*.png")):
        os.remove(old)
    images = write_plots(s, folder)
    os.makedirs(os.path.join(docs, "bench"), exist_ok=True)
    with open(os.path.join(docs, "bench", "accuracy.json"), "w", encoding="utf-8") as fh:
        json.dump(to_json(s), fh, indent=1, default=float)
    check = (f"The float64 reference agrees with the hand-written oracle "
             f"(`reference/oracles.py`, exact Fresnel) to {s.oracle_diff:.2e} at worst.\n"
             if s.oracle_diff is not None else "")
    speed = speedup_table(rewrite_speedups(1 << 16 if quick else 1 << 18,
                                           5 if quick else 21), s)
    return (header("Measured") + "\n" + check + "\n" + markdown(s, images, docs) +
            "\n### The --fast rewrites: speed-up, alone and in the pixel shader\n\n" +
            "A ratio above 1 is faster with the rewrite; within about 10% of 1 is inside the "
            "noise of this shared machine (the rewrite does not pay for itself).\n\n" +
            speed + "\n")
