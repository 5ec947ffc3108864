"""`hlslc bench figures`: the pictures of the user docs, from real runs.

Stage: benchmark (runs both backends and the float64 oracles; changes no compiler state).
Writes PNGs into docs/images/ and returns a Markdown section with the numbers they show:

- **Error heatmaps** (`error_gl_ulp.png`, `error_numpy32_ulp.png`): reference/Default.hlsl's
  PS evaluated per pixel of the reference scene, on GL (llvmpipe, float32, through the
  compute wrapper of `hlslc.run.gl.load_function`) and on the NumPy backend at float32,
  against `reference.oracles.ps` in float64.  No rasterizer is involved: every evaluator gets
  the same lanes, the analytic G-buffer of `reference/scene.py` (world position and normal
  per pixel centre) rounded to float32, and the same float32-rounded uniforms (the backends
  canonicalize `float` cbuffer members to float32, so the oracle sees those values too).
  Each pixel shows max over R, G, B of |result - oracle| in float32 ULPs of the oracle value.
- **Renders side by side** (`render_numpy_gl.png`): the NumPy backend at float64 on the
  analytic G-buffer next to the GL render of the tessellated meshes (VS + PS through the
  rasterizer), and their difference.
- **Fresnel** (`fresnel.png`): LightingUtil.hlsl's `SchlickFresnel` and `FresnelExact`, run
  by the NumPy backend at float64 over the angle of incidence, checked against the oracles.

Invariants: every number in a caption is computed here in the same run as the image; the
images are deterministic for a given driver (no random inputs).  Composed figures (colour
bars, axes, titles) need matplotlib (the optional extra `plots`); `make(..., plots=False)`
needs only NumPy and zlib and writes the raw pixel images, which is what the tests use.
"""

from __future__ import annotations

import math
import os
import struct
import zlib
from dataclasses import dataclass

import numpy as np

from hlslc.bench import REPO_ROOT, as_uploaded, header

SHADER = os.path.join(REPO_ROOT, "reference", "Default.hlsl")
FRESNEL_EXACT = os.path.join(REPO_ROOT, "reference", "FresnelExact.hlsl")
IMAGES = os.path.join(REPO_ROOT, "docs", "images")
SIZE = (640, 480)
FRESNEL_R0 = (0.02, 0.05, 0.08, 0.17, 0.5)  # water, plastic, glass, diamond, n = 5.8
# The heatmaps' colour scale: errors below LOW_ULP share the bottom colour.
LOW_ULP = 0.25
# The render difference panel's white: tessellation differences are a few 1e-3.
DIFF_HIGH = 0.01


# --- measurements --------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class ErrorMap:
    """Per-pixel error of one evaluator against the float64 oracle."""

    label: str  # "GL (llvmpipe), float32"
    ulps: np.ndarray  # (H, W) float64; NaN where no surface is hit
    worst: float
    p999: float
    p99: float
    median: float
    within_1: float  # fraction of pixels at most 1 ULP off
    worst_xy: tuple[int, int]  # (column, row) of the worst pixel


@dataclass(frozen=True, slots=True)
class Results:
    size: tuple[int, int]
    renderer: str
    maps: dict[str, ErrorMap]  # "gl", "numpy32"
    numpy64_ulps_worst: float  # NumPy float64 against the oracle, float32 ULPs
    numpy64_image: np.ndarray  # (H, W, 4) on the analytic G-buffer, background 0
    gl_render: np.ndarray  # (H, W, 4) rasterized by GL
    render_diff_median: float  # |GL render - NumPy float64|, max over RGB, over the pixels
    # that either the G-buffer or the render covers
    render_diff_p99: float
    render_within_1_255: float  # ... fraction within 1/255 on every channel
    coverage_mismatch: int  # pixels covered by exactly one of the G-buffer and the render
    shininess_m: float  # the Blinn-Phong exponent m = 256 (1 - roughness)
    # |Default.hlsl - FresnelExact.hlsl| per pixel (NumPy float64), max over RGB
    fresnel_scene_p99: float
    fresnel_scene_worst: float
    fresnel_scene_over_1_255: float  # fraction of pixels where the two differ by > 1/255


def _ulp_error(got: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """max over RGB of |got - ref| in float32 ULPs of ref (the spacing at float32(|ref|))."""
    ulp = np.spacing(np.abs(ref[:, :3]).astype(np.float32)).astype(np.float64)
    return (np.abs(got[:, :3].astype(np.float64) - ref[:, :3]) / ulp).max(axis=1)


def _error_map(label: str, per_lane: np.ndarray, mask: np.ndarray) -> ErrorMap:
    ulps = np.full(mask.shape, np.nan)
    ulps[mask] = per_lane
    row, col = np.unravel_index(int(np.nanargmax(ulps)), mask.shape)
    return ErrorMap(
        label=label, ulps=ulps, worst=float(per_lane.max()),
        p999=float(np.percentile(per_lane, 99.9)), p99=float(np.percentile(per_lane, 99)),
        median=float(np.median(per_lane)), within_1=float(np.mean(per_lane <= 1.0)),
        worst_xy=(int(col), int(row)))


def measure(width: int, height: int) -> Results:
    """Run the oracle, both backends and the GL rasterizer on the reference scene."""
    from hlslc.compiler import Options, compile_file
    from hlslc.reference import oracles
    from hlslc.reference.scene import reference_scene
    from hlslc.run import gl
    from hlslc.run import np as hnp

    sc = reference_scene(width, height)
    gb = sc.analytic_gbuffer()
    mask = gb["mask"]
    pos = gb["PosW"][mask].astype(np.float32)
    nrm = gb["NormalW"][mask].astype(np.float32)
    n = len(pos)
    lanes = {"pin.PosH": np.zeros((n, 4), np.float32), "pin.PosW": pos, "pin.NormalW": nrm}
    uniforms = as_uploaded({**sc.cb_pass(), **sc.cb_material()})

    # d3d pow(0, 0) is NaN on both backends; the oracle follows suit (Shininess > 0 here, so
    # it is never reached, but the comparison stays like with like if the scene changes).
    ref = oracles.ps(pos, nrm, uniforms, uniforms, *sc.counts, pow_zero_zero=np.nan)

    ps = compile_file(SHADER, Options(defines=sc.defines, entry="PS", profile="ps_5_0")).module
    vs = compile_file(SHADER, Options(defines=sc.defines, entry="VS", profile="vs_5_0")).module
    got_gl = gl.load_function(ps, "PS")(lanes, uniforms)["return"]
    got32 = hnp.load_function(ps, "PS", dtype="float32")(lanes, uniforms)["return"]
    got64 = hnp.load_function(ps, "PS", dtype="float64")(lanes, uniforms)["return"]
    exact = compile_file(FRESNEL_EXACT, Options(defines=sc.defines, entry="PS",
                                                profile="ps_5_0")).module
    exact64 = hnp.load_function(exact, "PS", dtype="float64")(lanes, uniforms)["return"]
    fresnel_gap = np.abs(exact64[:, :3] - got64[:, :3]).max(axis=1)
    maps = {
        "gl": _error_map("GL (llvmpipe), float32", _ulp_error(got_gl, ref), mask),
        "numpy32": _error_map("NumPy backend, float32", _ulp_error(got32, ref), mask),
    }

    draws = [({"POSITION": m.positions, "NORMAL": m.normals}, m.indices,
              {**uniforms, "gWorld": m.world}) for m in sc.meshes]
    render = gl.render_draws(vs, ps, draws, (width, height))
    image64 = np.zeros((height, width, 4))
    image64[mask] = got64
    covered = mask | (render[..., 3] > 0)
    diff = np.abs(render[covered][:, :3] - image64[covered][:, :3]).max(axis=1)
    renderer = gl.get_context().info.get("GL_RENDERER", "?")
    return Results(
        size=(width, height), renderer=renderer, maps=maps,
        numpy64_ulps_worst=float(_ulp_error(got64, ref).max()),
        numpy64_image=image64, gl_render=render,
        render_diff_median=float(np.median(diff)),
        render_diff_p99=float(np.percentile(diff, 99)),
        render_within_1_255=float(np.mean(diff <= 1.0 / 255.0)),
        coverage_mismatch=int(np.sum(mask != (render[..., 3] > 0))),
        shininess_m=256.0 * (1.0 - float(uniforms["gRoughness"])),
        fresnel_scene_p99=float(np.percentile(fresnel_gap, 99)),
        fresnel_scene_worst=float(fresnel_gap.max()),
        fresnel_scene_over_1_255=float(np.mean(fresnel_gap > 1.0 / 255.0)))


@dataclass(frozen=True, slots=True)
class FresnelCurves:
    theta_deg: np.ndarray  # (K,) angle of incidence
    r0: tuple[float, ...]
    schlick: np.ndarray  # (len(r0), K), hlslc's NumPy backend running SchlickFresnel
    exact: np.ndarray  # (len(r0), K), ... running FresnelExact
    oracle_gap: float  # largest |hlslc - reference.oracles| over both curves


def fresnel_curves(samples: int = 181) -> FresnelCurves:
    """Both Fresnel functions of LightingUtil.hlsl over 0..90 degrees for FRESNEL_R0."""
    from hlslc.compiler import compile_file
    from hlslc.reference import oracles
    from hlslc.run.np import load_function

    module = compile_file(SHADER).module
    theta = np.linspace(0.0, 0.5 * math.pi, samples)
    light = np.stack([np.sin(theta), np.zeros_like(theta), np.cos(theta)], axis=1)
    normal = np.tile([0.0, 0.0, 1.0], (samples, 1))
    curves, gap = {}, 0.0
    for name, oracle in (("SchlickFresnel", oracles.schlick_fresnel),
                         ("FresnelExact", oracles.fresnel_exact)):
        f = load_function(module, name, dtype="float64")
        rows = []
        # A float3 R0 carries three curves per call; pad the last call by repetition.
        r0 = list(FRESNEL_R0) + [FRESNEL_R0[-1]] * (-len(FRESNEL_R0) % 3)
        for i in range(0, len(r0), 3):
            r0v = np.tile(r0[i:i + 3], (samples, 1))
            got = f({"R0": r0v, "normal": normal, "lightVec": light})["return"]
            gap = max(gap, float(np.abs(got - oracle(r0v, normal, light)).max()))
            rows.append(got.T)
        curves[name] = np.concatenate(rows)[:len(FRESNEL_R0)]
    return FresnelCurves(np.degrees(theta), FRESNEL_R0, curves["SchlickFresnel"],
                         curves["FresnelExact"], gap)


# --- dependency-free images ----------------------------------------------------------------


def write_png(path: str, rgb: np.ndarray) -> None:
    """An 8-bit RGB PNG from an (H, W, 3) uint8 array, with zlib only."""
    rgb = np.ascontiguousarray(rgb, dtype=np.uint8)
    h, w, _ = rgb.shape
    raw = b"".join(b"\x00" + rgb[y].tobytes() for y in range(h))  # filter 0 on every row

    def chunk(tag: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + tag + data
                + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF))

    with open(path, "wb") as fh:
        fh.write(b"\x89PNG\r\n\x1a\n")
        fh.write(chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)))
        fh.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        fh.write(chunk(b"IEND", b""))


def to_rgb8(image: np.ndarray) -> np.ndarray:
    """Linear colour clamped to [0, 1] as 8 bits (as docs/images/reference_scene.png)."""
    return (np.clip(image[..., :3], 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


# Five stops of matplotlib's viridis, for the fallback heatmaps.
_STOPS = np.array([[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]],
                  dtype=np.float64)


def heat_rgb(ulps: np.ndarray, high: float, background=(255, 255, 255)) -> np.ndarray:
    """log10 colour scale from LOW_ULP to `high`; NaN pixels get `background`."""
    with np.errstate(invalid="ignore", divide="ignore"):
        t = (np.log10(np.clip(ulps, LOW_ULP, high)) - math.log10(LOW_ULP)) / (
            math.log10(high) - math.log10(LOW_ULP))
    t = np.nan_to_num(t) * (len(_STOPS) - 1)
    i = np.minimum(t.astype(int), len(_STOPS) - 2)
    f = (t - i)[..., None]
    rgb = _STOPS[i] * (1.0 - f) + _STOPS[i + 1] * f
    rgb[np.isnan(ulps)] = background
    return (rgb + 0.5).astype(np.uint8)


def scale_high(res: Results) -> float:
    """One colour scale for both heatmaps: the next power of 2 above the worst error."""
    worst = max(m.worst for m in res.maps.values())
    return float(2.0 ** math.ceil(math.log2(max(worst, 2.0 * LOW_ULP))))


def write_raw(res: Results, out_dir: str) -> dict[str, str]:
    """The images without matplotlib: heatmaps (no colour bar) and the renders side by side."""
    high = scale_high(res)
    paths = {}
    for key, m in res.maps.items():
        paths[key] = os.path.join(out_dir, f"error_{key}_ulp.png")
        write_png(paths[key], heat_rgb(m.ulps, high))
    a, b = to_rgb8(res.numpy64_image), to_rgb8(res.gl_render)
    gap = np.full((a.shape[0], 4, 3), 255, np.uint8)
    paths["renders"] = os.path.join(out_dir, "render_numpy_gl.png")
    write_png(paths["renders"], np.concatenate([a, gap, b], axis=1))
    return paths


# --- composed figures (matplotlib) ---------------------------------------------------------


def _matplotlib():
    try:
        from matplotlib.colors import LogNorm
        from matplotlib.figure import Figure
    except ImportError as exc:
        # Not a bug: `hlslc bench` reports this as `hlslc: error: ...`, exit 2.
        from hlslc.bench import BenchUnavailable

        raise BenchUnavailable("`hlslc bench figures` draws its figures with matplotlib, "
                               "which is not installed: pip install 'hlslc[plots]' (or "
                               "matplotlib>=3.7)") from exc
    return Figure, LogNorm


def write_plots(res: Results, fres: FresnelCurves, out_dir: str) -> dict[str, str]:
    """Heatmaps with a log colour bar, the renders with titles, the Fresnel plot."""
    import matplotlib

    Figure, LogNorm = _matplotlib()
    w, h = res.size
    high = scale_high(res)
    cmap = matplotlib.colormaps["viridis"].with_extremes(bad="white")
    paths = {}
    meta = {"Software": None}  # keep the files free of version strings
    for key, m in res.maps.items():
        fig = Figure(figsize=(7.2, 7.2 * h / w * 0.92 + 0.5), dpi=100)
        ax = fig.add_axes((0.02, 0.1, 0.82, 0.8))
        im = ax.imshow(np.clip(m.ulps, LOW_ULP, None), cmap=cmap,
                       norm=LogNorm(vmin=LOW_ULP, vmax=high), interpolation="nearest")
        ax.plot(*m.worst_xy, marker="o", markersize=14, markerfacecolor="none",
                markeredgecolor="red", markeredgewidth=1.5)
        ax.set_axis_off()
        ax.set_title(f"{m.label} vs float64 oracle: |error| in float32 ULP", fontsize=10)
        ax.text(0.0, -0.04, f"worst {m.worst:.0f} ULP (circled), p99.9 {m.p999:.1f}, "
                f"median {m.median:.2f}; {100 * m.within_1:.1f}% of pixels within 1 ULP",
                transform=ax.transAxes, fontsize=9, va="top")
        cax = fig.add_axes((0.86, 0.1, 0.03, 0.8))
        fig.colorbar(im, cax=cax, label="ULP (log scale)")
        paths[key] = os.path.join(out_dir, f"error_{key}_ulp.png")
        fig.savefig(paths[key], metadata=meta)

    fig = Figure(figsize=(12.8, 3.6), dpi=100)
    panels = [(to_rgb8(res.numpy64_image), "NumPy backend, float64 (analytic G-buffer)"),
              (to_rgb8(res.gl_render), "GL render, float32 (tessellated meshes)")]
    diff = np.abs(res.gl_render[..., :3] - res.numpy64_image[..., :3]).max(axis=-1)
    for i, (img, title) in enumerate(panels):
        ax = fig.add_axes((0.005 + i / 3, 0.02, 0.32, 0.86))
        ax.imshow(img, interpolation="nearest")
        ax.set_title(title, fontsize=10)
        ax.set_axis_off()
    ax = fig.add_axes((0.005 + 2 / 3, 0.02, 0.32, 0.86))
    ax.imshow(np.clip(diff, 0.0, DIFF_HIGH), cmap="magma", vmin=0.0, vmax=DIFF_HIGH,
              interpolation="nearest")
    ax.set_title(f"|difference|, max over RGB (black 0, white >= {DIFF_HIGH:g})", fontsize=10)
    ax.set_axis_off()
    paths["renders"] = os.path.join(out_dir, "render_numpy_gl.png")
    fig.savefig(paths["renders"], metadata=meta)

    fig = Figure(figsize=(10.0, 4.0), dpi=100)
    ax1 = fig.add_axes((0.07, 0.13, 0.42, 0.78))
    ax2 = fig.add_axes((0.57, 0.13, 0.42, 0.78))
    colors = matplotlib.colormaps["tab10"].colors
    for i, r0 in enumerate(fres.r0):
        c = colors[i % len(colors)]
        ax1.plot(fres.theta_deg, fres.exact[i], color=c, label=f"R0 = {r0:g}")
        ax1.plot(fres.theta_deg, fres.schlick[i], color=c, linestyle="--")
        ax2.plot(fres.theta_deg, fres.schlick[i] - fres.exact[i], color=c,
                 label=f"R0 = {r0:g}")
    ax1.set_title("reflectance: exact (solid) and Schlick (dashed)", fontsize=10)
    ax2.set_title("Schlick - exact", fontsize=10)
    for ax in (ax1, ax2):
        ax.set_xlabel("angle of incidence (degrees)")
        ax.set_xlim(0, 90)
        ax.grid(alpha=0.3)
    ax2.axhline(0.0, color="black", linewidth=0.6)
    ax1.legend(fontsize=8, loc="upper left")
    paths["fresnel"] = os.path.join(out_dir, "fresnel.png")
    fig.savefig(paths["fresnel"], metadata=meta)
    return paths


def make(out_dir: str, width: int = SIZE[0], height: int = SIZE[1], *, plots: bool = True
         ) -> tuple[Results, FresnelCurves, dict[str, str]]:
    """Measure and write the images into out_dir; `plots=False` needs no matplotlib."""
    if plots:
        _matplotlib()  # fail before the measurements, not after
    os.makedirs(out_dir, exist_ok=True)
    res = measure(width, height)
    fres = fresnel_curves()
    paths = write_plots(res, fres, out_dir) if plots else write_raw(res, out_dir)
    return res, fres, paths


# --- the report ----------------------------------------------------------------------------


def fresnel_summary(fres: FresnelCurves) -> list[tuple[float, float, float]]:
    """(R0, largest |Schlick - exact|, angle in degrees where it occurs) per R0."""
    rows = []
    for i, r0 in enumerate(fres.r0):
        d = np.abs(fres.schlick[i] - fres.exact[i])
        k = int(np.argmax(d))
        rows.append((r0, float(d[k]), float(fres.theta_deg[k])))
    return rows


def run(quick: bool = False) -> str:
    # The full size takes a few seconds; quick changes nothing but is accepted for the CLI.
    del quick
    res, fres, paths = make(IMAGES)
    w, h = res.size
    pow_rel = res.shininess_m * 2.0**-21 * math.log(2.0)
    lines = [header("Figures: per-pixel accuracy of the reference PS"), ""]
    lines.append(
        f"Default.hlsl PS on the {w}x{h} reference scene's analytic G-buffer "
        f"({int(np.sum(~np.isnan(res.maps['gl'].ulps)))} pixels), the same float32 inputs "
        f"and uniforms for every evaluator, against `reference.oracles.ps` in float64; "
        f"error = max over RGB of |result - oracle| in float32 ULPs of the oracle value. "
        f"GL: `{res.renderer}`.\n")
    lines.append("| evaluator | median | p99 | p99.9 | worst | within 1 ULP |")
    lines.append("|---|---|---|---|---|---|")
    for m in res.maps.values():
        lines.append(f"| {m.label} | {m.median:.2f} | {m.p99:.1f} | {m.p999:.1f} | "
                     f"{m.worst:.0f} | {100 * m.within_1:.1f}% |")
    lines.append(f"| NumPy backend, float64 | | | | {res.numpy64_ulps_worst:.1e} | |")
    lines.append("")
    lines.append(
        f"The specular exponent is m = {res.shininess_m:g}: pow(n.h, m) multiplies the "
        f"relative error of n.h by m, and the GLSL 4.30 bound for pow at this exponent "
        f"(log2's absolute 2^-21 times m, through exp2) alone admits a relative error of "
        f"{pow_rel:.1e} in the specular term.  GL render (rasterized, tessellated meshes) vs "
        f"NumPy float64 on the analytic G-buffer: median difference "
        f"{res.render_diff_median:.1e}, p99 {res.render_diff_p99:.1e}, "
        f"{100 * res.render_within_1_255:.1f}% of the pixels either covers within 1/255; "
        f"{res.coverage_mismatch} pixels are covered by only one of the two (silhouettes).\n")
    lines.append("| R0 | largest \\|Schlick - exact\\| | at angle |")
    lines.append("|---|---|---|")
    for r0, d, ang in fresnel_summary(fres):
        lines.append(f"| {r0:g} | {d:.4f} | {ang:.1f} deg |")
    lines.append(f"\n(hlslc's NumPy float64 Fresnel curves vs the oracles: largest difference "
                 f"{fres.oracle_gap:.1e}.)  On the reference scene (R0 = 0.05, NumPy float64), "
                 f"Default.hlsl and FresnelExact.hlsl differ by at most "
                 f"{res.fresnel_scene_worst:.1e} per channel (p99 {res.fresnel_scene_p99:.1e}); "
                 f"{100 * res.fresnel_scene_over_1_255:.1f}% of the pixels differ by more than "
                 f"1/255.\n")
    for key in ("gl", "numpy32", "renders", "fresnel"):
        rel = os.path.relpath(paths[key], os.path.join(REPO_ROOT, "docs"))
        lines.append(f"![{key}]({rel})")
    lines.append("")
    return "\n".join(lines)


if __name__ == "__main__":
    print(run(quick=True))
