"""NumPy backend benchmark: emitted code vs a hand-optimized NumPy version of the same shader.

The workload is reference/Default.hlsl's pixel shader (Luna's lighting) over 2^20 lanes, with
3 directional lights and with 1 directional + 4 point + 4 spot lights.  The baseline,
`hand_ps`, is written here by hand from the same formulas: chunked lanes, component-major
buffers updated in place, uniform terms folded once per call, and the same float32
flush-to-zero treatment of pow (so both compute D3D semantics).  Issue 5's target: the emitted
code within 2x of the baseline at float32 for both light sets.  Also reported: float64 and
float16 times, the peak memory of a 2^20-lane call, and a 2^24-lane run's peak RSS (it must
stay under 2 GB, inputs included), measured in a subprocess via VmHWM.
"""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np

from hlslc.bench import REPO_ROOT, as_uploaded, header
from hlslc.bench.timing import interleaved_medians

SHADER = os.path.join(REPO_ROOT, "reference", "Default.hlsl")
LIGHT_SETS = {"3 directional": (3, 0, 0), "1 dir + 4 point + 4 spot": (1, 4, 4)}


# --- the scene ---------------------------------------------------------------------------------


def scene(num_dir: int, num_point: int, num_spot: int, seed: int = 5) -> dict:
    """Uniform values for Default.hlsl (float32-representable, so float64 runs agree)."""
    rng = np.random.default_rng(seed)

    def unit(v):
        return v / np.linalg.norm(v)

    lights = []
    for _ in range(num_dir):
        lights.append({"Strength": rng.uniform(0.2, 1.0, 3), "Direction": unit(rng.normal(size=3)),
                       "FalloffStart": 0.0, "FalloffEnd": 0.0, "Position": np.zeros(3),
                       "SpotPower": 0.0})
    for k in range(num_point + num_spot):
        pos = rng.uniform(-4, 4, 3)
        lights.append({"Strength": rng.uniform(0.5, 1.0, 3), "FalloffStart": 1.0,
                       "Direction": unit(-pos + rng.normal(size=3) * 0.3),
                       "FalloffEnd": 6.0 + k, "Position": pos, "SpotPower": 16.0})
    zero = {"Strength": np.zeros(3), "Direction": np.zeros(3), "FalloffStart": 0.0,
            "FalloffEnd": 0.0, "Position": np.zeros(3), "SpotPower": 0.0}
    lights += [zero] * (16 - len(lights))
    values = {
        "gDiffuseAlbedo": np.array([0.8, 0.6, 0.4, 1.0]),
        "gFresnelR0": np.array([0.02, 0.02, 0.05]),
        "gRoughness": 0.25,
        "gEyePosW": np.array([0.0, 3.0, -8.0]),
        "gAmbientLight": np.array([0.1, 0.1, 0.12, 1.0]),
        "gLights": lights,
    }
    return as_uploaded(values)


def lanes(n: int, seed: int = 7) -> dict[str, np.ndarray]:
    """Pixels on a bumpy ground plane: world positions and interpolated normals."""
    rng = np.random.default_rng(seed)
    pos = np.empty((n, 3), np.float32)
    pos[:, 0] = rng.uniform(-6, 6, n)
    pos[:, 1] = rng.uniform(-0.5, 0.5, n)
    pos[:, 2] = rng.uniform(-6, 6, n)
    nrm = rng.normal(size=(n, 3)).astype(np.float32) * 0.3
    nrm[:, 1] += 1.0
    return {"pin.PosH": np.zeros((n, 4), np.float32), "pin.PosW": pos, "pin.NormalW": nrm}


def compile_ps(counts: tuple[int, int, int]):
    from hlslc.compiler import Options, compile_file

    d, p, s = counts
    opts = Options(entry="PS", profile="ps_5_0", defines={
        "NUM_DIR_LIGHTS": str(d), "NUM_POINT_LIGHTS": str(p), "NUM_SPOT_LIGHTS": str(s)})
    return compile_file(SHADER, opts).module


# --- the hand-optimized baseline ---------------------------------------------------------------

_FLT_MIN = np.float32(1.1754944e-38)


def _pow_ftz(x: np.ndarray, y: float, buf: np.ndarray) -> np.ndarray:
    """x^y for x in [0, 1], y > 0 (uniform), float32 with D3D flush: clamp x where the result
    would be subnormal (np.power's slow path) and zero those lanes."""
    lo = np.float32(np.exp2(-125.0 / y))
    np.maximum(x, lo, out=buf)
    np.power(buf, np.float32(y), out=buf)
    buf *= x >= lo
    return buf


def hand_ps(pos: np.ndarray, nrm: np.ndarray, u: dict, counts: tuple[int, int, int],
            dtype=np.float32, chunk: int = 16384) -> np.ndarray:
    """Default.hlsl PS by hand: returns (N, 4)."""
    num_dir, num_point, num_spot = counts
    f = np.dtype(dtype).type
    n_total = pos.shape[0]
    out = np.empty((4, n_total), dtype)
    albedo = np.asarray(u["gDiffuseAlbedo"], dtype)
    r0 = np.asarray(u["gFresnelR0"], dtype)[:, None]
    one_minus_r0 = f(1) - r0
    m = f(f(1) - f(u["gRoughness"])) * f(256)
    m8 = (m + f(8)) / f(8)
    eye = np.asarray(u["gEyePosW"], dtype)[:, None]
    ambient = np.asarray(u["gAmbientLight"], dtype) * albedo
    diffuse = albedo[:3, None]
    lights = u["gLights"]
    flush = np.dtype(dtype) == np.float32
    with np.errstate(all="ignore"):
        for s in range(0, n_total, chunk):
            e = min(n_total, s + chunk)
            n = e - s
            p = np.ascontiguousarray(pos[s:e].T, dtype=dtype)
            nn = np.ascontiguousarray(nrm[s:e].T, dtype=dtype)
            nn /= np.sqrt(np.einsum("ij,ij->j", nn, nn))
            to_eye = eye - p
            to_eye /= np.sqrt(np.einsum("ij,ij->j", to_eye, to_eye))
            acc = np.zeros((3, n), dtype)
            buf = np.empty(n, dtype)
            for k in range(num_dir + num_point + num_spot):
                light = lights[k]
                if k < num_dir:
                    lv = -np.asarray(light["Direction"], dtype)[:, None]
                    ndotl = np.einsum("i,ij->j", lv[:, 0], nn)
                    np.maximum(ndotl, 0, out=ndotl)
                    strength = np.asarray(light["Strength"], dtype)[:, None] * ndotl
                    inside = None
                else:
                    lv = np.asarray(light["Position"], dtype)[:, None] - p
                    d = np.sqrt(np.einsum("ij,ij->j", lv, lv))
                    lv /= d
                    ndotl = np.einsum("ij,ij->j", lv, nn)
                    np.maximum(ndotl, 0, out=ndotl)
                    start, end = f(light["FalloffStart"]), f(light["FalloffEnd"])
                    att = (end - d) / (end - start)
                    np.clip(att, 0, 1, out=att)
                    ndotl *= att
                    if k >= num_dir + num_point:
                        cos_phi = -np.einsum("i,ij->j", np.asarray(light["Direction"], dtype), lv)
                        np.maximum(cos_phi, 0, out=cos_phi)
                        ndotl *= _pow_ftz(cos_phi, float(light["SpotPower"]), buf) if flush \
                            else np.power(cos_phi, f(light["SpotPower"]))
                    strength = np.asarray(light["Strength"], dtype)[:, None] * ndotl
                    inside = d <= end
                h = to_eye + lv
                h /= np.sqrt(np.einsum("ij,ij->j", h, h))
                nh = np.einsum("ij,ij->j", h, nn)
                np.maximum(nh, 0, out=nh)
                spec = _pow_ftz(nh, float(m), buf) if flush else np.power(nh, m)
                spec *= m8
                c = np.einsum("ij,ij->j", h, lv)
                np.clip(c, 0, 1, out=c)
                f0 = f(1) - c
                f5 = f0 * f0
                f5 *= f5
                f5 *= f0
                fr = one_minus_r0 * f5
                fr += r0
                fr *= spec
                fr /= fr + f(1)
                fr += diffuse
                fr *= strength
                if inside is not None:
                    fr *= inside
                acc += fr
            out[:3, s:e] = acc
            out[:3, s:e] += ambient[:3, None]
            out[3, s:e] = albedo[3]
    return out.T


# --- measurements ------------------------------------------------------------------------------


def _time_pair(counts, n, dtype, repeat):
    from hlslc.run.np import load_function

    module = compile_ps(counts)
    u = scene(*counts)
    inputs = lanes(n)
    ev = load_function(module, "PS", dtype=dtype)
    med = interleaved_medians({
        "emitted": lambda: ev(inputs, u),
        "hand": lambda: hand_ps(inputs["pin.PosW"], inputs["pin.NormalW"], u, counts, dtype),
    }, repeat)
    t_emit, t_hand = med["emitted"], med["hand"]
    got = ev(inputs, u)["return"].astype(np.float64)
    ref = hand_ps(inputs["pin.PosW"], inputs["pin.NormalW"], u, counts, np.float64)
    with np.errstate(all="ignore"):
        rel = np.abs(got - ref) / np.maximum(np.abs(ref), 1e-30)
    return t_emit, t_hand, float(np.nanmax(rel))


def peak_memory_subprocess(n: int, counts=(3, 0, 0)) -> float:
    """Peak RSS (MiB) of a fresh process that builds n lanes of inputs and evaluates the PS."""
    code = (
        "import numpy as np\n"
        "from hlslc.bench.numpy_bench import compile_ps, scene, lanes\n"
        "from hlslc.run.np import load_function\n"
        f"counts = {counts!r}\n"
        "ev = load_function(compile_ps(counts), 'PS')\n"
        f"out = ev(lanes({n}), scene(*counts))\n"
        "print(open('/proc/self/status').read().split('VmHWM:')[1].split()[0])\n"
    )
    res = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True,
                         text=True, cwd=REPO_ROOT)
    return int(res.stdout.strip().splitlines()[-1]) / 1024.0


def run(quick: bool = False) -> str:
    n = 1 << (18 if quick else 20)
    repeat = 3 if quick else 7
    lines = [header("NumPy backend vs hand-optimized NumPy (reference PS)"), "",
             f"{n} lanes of reference/Default.hlsl `PS`, median of {repeat} interleaved runs; "
             "baseline: "
             "`hand_ps` in hlslc/bench/numpy_bench.py.", "",
             "| lights | dtype | emitted ns/lane | hand ns/lane | ratio | max rel diff |",
             "|---|---|---|---|---|---|"]
    for label, counts in LIGHT_SETS.items():
        for dtype in ("float32", "float64", "float16"):
            if quick and dtype == "float16":
                continue
            te, th, err = _time_pair(counts, n if dtype != "float16" else n // 4, dtype,
                                     repeat)
            lanes_n = n if dtype != "float16" else n // 4
            lines.append(f"| {label} | {dtype} | {te * 1e9 / lanes_n:.1f} | "
                         f"{th * 1e9 / lanes_n:.1f} | {te / th:.2f} | {err:.2e} |")
    lines.append("")
    big = 1 << (20 if quick else 24)
    mib = peak_memory_subprocess(big)
    lines.append(f"Peak resident memory of a fresh process evaluating {big} lanes (3 directional "
                 f"lights, float32, inputs and outputs included): {mib:.0f} MiB "
                 f"(target: under 2048 MiB for 2^24 lanes).")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    print(run(quick="--quick" in sys.argv))
