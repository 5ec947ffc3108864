"""NumPy backend benchmark: emitted code vs hand-optimized NumPy versions of the same shader.

The workload is reference/Default.hlsl's pixel shader (Luna's lighting) over 2^20 lanes, with
3 directional lights, 1 directional + 4 point + 4 spot, and 16 mixed lights (3 + 7 + 6), at
float32 and float64.  The baselines are written here by hand from the same formulas (see
"the hand-optimized baselines" below): one goes light by light with preallocated buffers, the
other batches each kind of light as an array axis; the faster of the two is the baseline of
each row.  The emitted code is timed as it ships (plain lights loops) and with its lights loops
run with the iteration as an array axis (`hlslc.back.numpy.BATCH_LOOPS`), all four
interleaved in one run (medians of CPU time).  Issue 10's target: emitted <= 1.25x the
baseline.  Also reported: a 2^24-lane run's peak RSS (under 2 GB, inputs included), measured
in a fresh process via VmHWM.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time

import numpy as np

from hlslc.bench import REPO_ROOT, as_uploaded, header

SHADER = os.path.join(REPO_ROOT, "reference", "Default.hlsl")
TARGET = 1.25  # issue 10: emitted NumPy within 1.25x of the hand-optimized baseline
LIGHT_SETS = {"3 directional": (3, 0, 0), "1 dir + 4 point + 4 spot": (1, 4, 4),
              "16 mixed (3 dir + 7 point + 6 spot)": (3, 7, 6)}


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


# --- the hand-optimized baselines ---------------------------------------------------------------
#
# Two hand-written versions of the same PS; the benchmark reports the faster one for each light
# set and dtype.  Both fold every uniform term once per call, work lanes-last in chunks with
# preallocated buffers (`out=`, no temporaries in the light loops), skip what the scene makes
# exact (the shadow factor is 1), and use the same D3D pow (float32: the base clamped where the
# result would flush, one np.power pass; float64: np.power).  They compute the same lighting as
# the shader up to rounding: tests/test_numpy_codegen.py checks both against
# `reference.oracles.ps` in float64.


_FLT_MIN = np.float32(1.1754944e-38)


def _pow_lo(y: float, f) -> np.floating:
    """The base below which x^y < 2^-126 (so D3D flushes it to 0): the clamp of `_pow`."""
    return f(max(np.exp2(-126.0 / y), float(_FLT_MIN)))


def _pow(x: np.ndarray, y, lo, flush: bool, out: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """x^y for x >= 0 and a uniform y > 0, into `out`; float32: flushed as D3D does, without
    np.power's slow paths (a zero base, subnormal results)."""
    if not flush:
        return np.power(x, y, out=out)
    np.maximum(x, lo, out=out)
    np.power(out, y, out=out)
    np.greater_equal(x, lo, out=mask)
    out *= mask
    return out


def _folded(u: dict, counts: tuple[int, int, int], dtype) -> dict:
    """Every uniform term of the PS, computed once per call in `dtype`."""
    f = np.dtype(dtype).type
    albedo = np.asarray(u["gDiffuseAlbedo"], dtype)
    r0 = np.asarray(u["gFresnelR0"], dtype)[:, None]
    m = f(f(1) - f(u["gRoughness"])) * f(256)
    lights = []
    for k in range(sum(counts)):
        light = u["gLights"][k]
        kind = 0 if k < counts[0] else 1 if k < counts[0] + counts[1] else 2
        start, end = f(light["FalloffStart"]), f(light["FalloffEnd"])
        lights.append({
            "kind": kind,
            "strength": np.asarray(light["Strength"], dtype)[:, None],
            "lv": -np.asarray(light["Direction"], dtype),  # the light vector of a directional
            "dir": np.asarray(light["Direction"], dtype),
            "pos": np.asarray(light["Position"], dtype)[:, None],
            "end": end, "inv_range": f(1) / (end - start) if kind else f(0),
            "spot": f(light["SpotPower"]), "spot_lo": _pow_lo(float(light["SpotPower"]) or 1.0, f),
        })
    return {"albedo": albedo, "r0": r0, "one_minus_r0": f(1) - r0, "m": m,
            "m8": (m + f(8)) / f(8), "m_lo": _pow_lo(float(m) or 1.0, f),
            "eye": np.asarray(u["gEyePosW"], dtype)[:, None],
            "ambient": (np.asarray(u["gAmbientLight"], dtype) * albedo)[:3, None],
            "diffuse": albedo[:3, None], "lights": lights}


def _start(pos: np.ndarray, u: dict, counts: tuple[int, int, int], dtype):
    """(dtype, its scalar type, the folded uniforms, the (4, N) output with alpha filled)."""
    dtype = np.dtype(dtype)
    c = _folded(u, counts, dtype)
    out = np.empty((4, pos.shape[0]), dtype)
    out[3] = c["albedo"][3]
    return dtype, dtype.type, c, out


def hand_ps(pos: np.ndarray, nrm: np.ndarray, u: dict, counts: tuple[int, int, int],
            dtype=np.float32, chunk: int = 16384) -> np.ndarray:
    """Default.hlsl PS by hand, one light after another over a chunk of lanes: (N, 4)."""
    dtype, f, c, out = _start(pos, u, counts, dtype)
    flush = dtype == np.float32
    n_total = pos.shape[0]
    n = min(chunk, n_total)
    nn, to_eye, acc, lv, h, fr, t3 = (np.empty((3, n), dtype) for _ in range(7))
    d, ndotl, nh, spec, cos, f0, f5 = (np.empty(n, dtype) for _ in range(7))
    mask = np.empty(n, bool)
    with np.errstate(all="ignore"):
        for s in range(0, n_total, chunk):
            e = min(n_total, s + chunk)
            k = e - s
            if k != n:  # the last, shorter chunk: views of the buffers
                nn, to_eye, acc, lv, h, fr, t3 = (b[:, :k] for b in (nn, to_eye, acc, lv, h,
                                                                     fr, t3))
                d, ndotl, nh, spec, cos, f0, f5, mask = (b[:k] for b in (d, ndotl, nh, spec,
                                                                         cos, f0, f5, mask))
                n = k
            p = pos[s:e].T.astype(dtype)
            nn[...] = nrm[s:e].T
            np.einsum("ij,ij->j", nn, nn, out=d)
            np.sqrt(d, out=d)
            nn /= d
            np.subtract(c["eye"], p, out=to_eye)
            np.einsum("ij,ij->j", to_eye, to_eye, out=d)
            np.sqrt(d, out=d)
            to_eye /= d
            acc[...] = c["ambient"]
            for light in c["lights"]:
                if light["kind"] == 0:
                    lvec = light["lv"]
                    np.einsum("i,ij->j", lvec, nn, out=ndotl)
                    np.maximum(ndotl, 0, out=ndotl)
                    np.add(to_eye, lvec[:, None], out=h)
                    lvv = None
                else:
                    np.subtract(light["pos"], p, out=lv)
                    np.einsum("ij,ij->j", lv, lv, out=d)
                    np.sqrt(d, out=d)
                    lv /= d
                    np.einsum("ij,ij->j", lv, nn, out=ndotl)
                    np.maximum(ndotl, 0, out=ndotl)
                    np.subtract(light["end"], d, out=cos)  # attenuation
                    cos *= light["inv_range"]
                    np.clip(cos, 0, 1, out=cos)
                    ndotl *= cos
                    np.less_equal(d, light["end"], out=mask)  # d > FalloffEnd returns 0
                    ndotl *= mask
                    if light["kind"] == 2:
                        np.einsum("i,ij->j", light["dir"], lv, out=cos)
                        np.negative(cos, out=cos)
                        np.maximum(cos, 0, out=cos)
                        ndotl *= _pow(cos, light["spot"], light["spot_lo"], flush, f0, mask)
                    np.add(to_eye, lv, out=h)
                    lvv = lv
                np.einsum("ij,ij->j", h, h, out=d)
                np.sqrt(d, out=d)
                h /= d
                np.einsum("ij,ij->j", h, nn, out=nh)
                np.maximum(nh, 0, out=nh)
                _pow(nh, c["m"], c["m_lo"], flush, spec, mask)
                spec *= c["m8"]
                if lvv is None:
                    np.einsum("ij,i->j", h, light["lv"], out=cos)
                else:
                    np.einsum("ij,ij->j", h, lvv, out=cos)
                np.clip(cos, 0, 1, out=cos)
                np.subtract(f(1), cos, out=f0)
                np.multiply(f0, f0, out=f5)
                f5 *= f5
                f5 *= f0
                np.multiply(c["one_minus_r0"], f5, out=fr)
                fr += c["r0"]
                fr *= spec
                np.add(fr, f(1), out=t3)
                fr /= t3
                fr += c["diffuse"]
                fr *= ndotl
                fr *= light["strength"]
                acc += fr
            out[:3, s:e] = acc
    return out.T


def hand_ps_lights_axis(pos: np.ndarray, nrm: np.ndarray, u: dict,
                        counts: tuple[int, int, int], dtype=np.float32,
                        chunk: int = 4096) -> np.ndarray:
    """Default.hlsl PS by hand with the lights as an array axis: each kind of light is one
    (3, K, lanes) computation, batched dot products by einsum; smaller chunks keep the
    K-times larger arrays in cache.  (N, 4)."""
    dtype, f, c, out = _start(pos, u, counts, dtype)
    flush = dtype == np.float32
    n_total = pos.shape[0]
    groups = []
    for kind in (0, 1, 2):
        ls = [x for x in c["lights"] if x["kind"] == kind]
        if ls:
            groups.append((kind, {
                "strength": np.stack([x["strength"][:, 0] for x in ls], 1)[:, :, None],
                "lv": np.stack([x["lv"] for x in ls], 1)[:, :, None],
                "dir": np.stack([x["dir"] for x in ls], 1)[:, :, None],
                "pos": np.stack([x["pos"][:, 0] for x in ls], 1)[:, :, None],
                "end": np.array([x["end"] for x in ls], dtype)[:, None],
                "inv_range": np.array([x["inv_range"] for x in ls], dtype)[:, None],
                "spot": np.array([x["spot"] for x in ls], dtype)[:, None],
                "spot_lo": np.array([x["spot_lo"] for x in ls], dtype)[:, None]}))
    with np.errstate(all="ignore"):
        for s in range(0, n_total, chunk):
            e = min(n_total, s + chunk)
            p = pos[s:e].T.astype(dtype)
            nn = nrm[s:e].T.astype(dtype)
            nn /= np.sqrt(np.einsum("ij,ij->j", nn, nn))
            to_eye = c["eye"] - p
            to_eye /= np.sqrt(np.einsum("ij,ij->j", to_eye, to_eye))
            acc = np.repeat(c["ambient"], e - s, axis=1)
            for kind, g in groups:
                if kind == 0:
                    lv = g["lv"]
                    ndotl = np.einsum("ik,ij->kj", lv[:, :, 0], nn)
                    np.maximum(ndotl, 0, out=ndotl)
                    h = to_eye[:, None, :] + lv
                else:
                    lv = g["pos"] - p[:, None, :]
                    d = np.sqrt(np.einsum("ikj,ikj->kj", lv, lv))
                    lv /= d
                    ndotl = np.einsum("ikj,ij->kj", lv, nn)
                    np.maximum(ndotl, 0, out=ndotl)
                    att = g["end"] - d
                    att *= g["inv_range"]
                    np.clip(att, 0, 1, out=att)
                    ndotl *= att
                    ndotl *= d <= g["end"]
                    if kind == 2:
                        cs = np.einsum("ikj,ik->kj", lv, g["dir"][:, :, 0])
                        np.negative(cs, out=cs)
                        np.maximum(cs, 0, out=cs)
                        ndotl *= _pow(cs, g["spot"], g["spot_lo"], flush, np.empty_like(cs),
                                      np.empty(cs.shape, bool))
                    h = to_eye[:, None, :] + lv
                h /= np.sqrt(np.einsum("ikj,ikj->kj", h, h))
                nh = np.einsum("ikj,ij->kj", h, nn)
                np.maximum(nh, 0, out=nh)
                spec = _pow(nh, c["m"], c["m_lo"], flush, np.empty_like(nh),
                            np.empty(nh.shape, bool))
                spec *= c["m8"]
                cs = np.einsum("ikj,ikj->kj", h, np.broadcast_to(lv, h.shape))
                np.clip(cs, 0, 1, out=cs)
                f0 = f(1) - cs
                f5 = f0 * f0
                f5 *= f5
                f5 *= f0
                fr = c["one_minus_r0"][:, :, None] * f5
                fr += c["r0"][:, :, None]
                fr *= spec
                fr /= fr + f(1)
                fr += c["diffuse"][:, :, None]
                fr *= ndotl
                fr *= g["strength"]
                acc += fr.sum(axis=1)
            out[:3, s:e] = acc
    return out.T


HAND = {"per light": hand_ps, "lights as an axis": hand_ps_lights_axis}


# --- measurements ------------------------------------------------------------------------------


def _evaluator(counts, dtype: str, batched: bool):
    """The PS evaluator, its lights loops batched or plain (`hlslc.back.numpy.BATCH_LOOPS`)."""
    import hlslc.back.numpy as numpy_backend
    from hlslc.run.np import load_function

    saved = numpy_backend.BATCH_LOOPS
    numpy_backend.BATCH_LOOPS = batched
    try:
        return load_function(compile_ps(counts), "PS", dtype=dtype)
    finally:
        numpy_backend.BATCH_LOOPS = saved


def _time_set(counts, n, dtype, repeat) -> dict:
    """Interleaved medians (seconds) of the emitted code (as shipped, and with its loops as an
    axis) and both hand versions, plus the shipped code's max relative difference from the
    float64 hand."""
    u = scene(*counts)
    inputs = lanes(n)
    evs = {"emitted": _evaluator(counts, dtype, False), "axis": _evaluator(counts, dtype, True)}
    pos, nrm = inputs["pin.PosW"], inputs["pin.NormalW"]
    fns = {name: (lambda ev=ev: ev(inputs, u)) for name, ev in evs.items()}
    fns.update({name: (lambda fn=fn: fn(pos, nrm, u, counts, dtype)) for name, fn in HAND.items()})
    # CPU time, not wall time: the machine is shared, and the evaluation is single-threaded
    # NumPy, so its CPU time is its cost whatever else runs.  Rounds alternate the order.
    for f in fns.values():
        f()
    times: dict[str, list[float]] = {name: [] for name in fns}
    names = list(fns)
    for r in range(repeat):
        for name in (names if r % 2 == 0 else names[::-1]):
            t0 = time.process_time()
            fns[name]()
            times[name].append(time.process_time() - t0)
    med = {name: statistics.median(ts) for name, ts in times.items()}
    # Per round: emitted / the faster hand of that round, for the spread of the ratio.
    med["rounds"] = sorted(e / min(times[h][i] for h in HAND)
                           for i, e in enumerate(times["emitted"]))
    got = evs["emitted"](inputs, u)["return"].astype(np.float64)
    ref = hand_ps(pos, nrm, u, counts, np.float64)
    with np.errstate(all="ignore"):
        rel = np.abs(got - ref) / np.maximum(np.abs(ref), 1e-30)
    med["rel"] = float(np.nanmax(rel))
    return med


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
    repeat = 3 if quick else 9
    hands = list(HAND)
    lines = [header("NumPy backend vs hand-optimized NumPy (reference PS)"), "",
             f"{n} lanes of reference/Default.hlsl `PS`, median of {repeat} interleaved rounds "
             "of the four versions (alternating order); CPU ns per lane (the machine is "
             "shared).  Baselines: "
             "`hand_ps` (per light) and `hand_ps_lights_axis` in hlslc/bench/numpy_bench.py; "
             "the ratio is emitted / the faster baseline (issue 10's target: at most "
             f"{TARGET:.2f}).  The emitted code is timed through `hlslc.run.np.Evaluator` as "
             "`hlslc eval` runs it -- inputs checked, converted to lanes-last chunks and "
             "flushed (d3d float32), uniforms converted, outputs stored -- from the same "
             "float32 (N, 3) inputs the hand versions read.", "",
             "| lights | dtype | emitted | emitted, loops as an axis | hand, per light | "
             "hand, lights as an axis | ratio | per round: middle half (all) | target | "
             "max rel diff |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for label, counts in LIGHT_SETS.items():
        for dtype in ("float32", "float64"):
            med = _time_set(counts, n, dtype, repeat)
            best = min(med[h] for h in hands)

            def ns(t):
                return f"{t * 1e9 / n:.1f}"

            ratio = med["emitted"] / best
            rr = med["rounds"]
            spread = (f"{rr[len(rr) // 4]:.2f}-{rr[(3 * len(rr)) // 4]:.2f} "
                      f"({rr[0]:.2f}-{rr[-1]:.2f})")
            lines.append(f"| {label} | {dtype} | {ns(med['emitted'])} | {ns(med['axis'])} | "
                         f"{ns(med[hands[0]])} | {ns(med[hands[1]])} | "
                         f"{ratio:.3f} | {spread} | {'met' if ratio <= TARGET else 'MISSES'} | "
                         f"{med['rel']:.2e} |")
    lines += ["", "ratio: the emitted median / the faster baseline's median; per round: the "
              "emitted time / the faster baseline's time in the same round.  max rel diff: the "
              "emitted code's result against the float64 hand version.", ""]
    big = 1 << (20 if quick else 24)
    for counts in ((3, 0, 0), (3, 7, 6)):
        mib = peak_memory_subprocess(big, counts)
        lines.append(f"Peak resident memory of a fresh process evaluating {big} lanes "
                     f"({counts[0]} dir + {counts[1]} point + {counts[2]} spot lights, float32, "
                     f"inputs and outputs included): {mib:.0f} MiB (target: under 2048 MiB for "
                     "2^24 lanes).")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    print(run(quick="--quick" in sys.argv))
