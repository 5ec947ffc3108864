"""Named, seeded input generators for conformance cases.

Stage: conformance (inputs).  A case's `[inputs.NAME]` table either lists `values` (one entry a
lane) or names a generator with `gen = "..."` and its parameters.  A generator returns an array
of shape (N,) + the leaf's per-lane shape, float64 for float leaves and int64 for integer and
bool leaves; the runner then rounds it to what the executor reads (float16/32/64, int32,
uint32), so oracles see exactly the values the shader saw.

Invariants: deterministic -- the values depend only on (the case's seed, the run's --seed, the
input's name, N, the shape), through `numpy.random.default_rng`, never on the order in which
cases or inputs run; scalar generators fill vector and matrix leaves component by component;
the finite-list generators (`special`, `int_edges`, `signed_zero`) cycle their list, so with
`cross` or `lanes` equal to the list's length every edge value is hit.
"""

from __future__ import annotations

import zlib
from collections.abc import Callable

import numpy as np

from hlslc.record import Record

F32 = np.finfo(np.float32)
F16 = np.finfo(np.float16)
INT_MIN, INT_MAX = -(1 << 31), (1 << 31) - 1
UINT_MAX = (1 << 32) - 1


class Generator(Record):
    name: str
    params: frozenset[str]  # the keys its [inputs.NAME] table may hold besides 'gen'
    make: Callable  # (rng, n, shape, kind, spec) -> array
    doc: str


def _finfo(spec: dict) -> np.finfo:
    return np.finfo({"float16": np.float16, "float32": np.float32,
                     "float64": np.float64}[spec.get("of", "float32")])


def _range(spec: dict, default=(-1.0, 1.0)) -> tuple[float, float]:
    r = spec.get("range", list(default))
    if not (isinstance(r, list) and len(r) == 2):
        raise ValueError("'range' must be [low, high]")
    return float(r[0]), float(r[1])


def _uniform(rng, n, shape, kind, spec):
    lo, hi = _range(spec)
    if kind in ("int", "uint", "bool"):
        return rng.integers(int(lo), int(hi), size=(n,) + shape, endpoint=True)
    return rng.uniform(lo, hi, size=(n,) + shape)


def _loguniform(rng, n, shape, kind, spec):
    lo, hi = _range(spec, (1e-6, 1e6))
    if not 0 < lo <= hi:
        raise ValueError("loguniform 'range' must be 0 < low <= high (magnitudes)")
    mag = np.exp(rng.uniform(np.log(lo), np.log(hi), size=(n,) + shape))
    sign = spec.get("sign", "both")
    if sign == "both":
        mag = mag * rng.choice([-1.0, 1.0], size=mag.shape)
    elif sign == "-":
        mag = -mag
    return mag


def _unit(rng, n, shape, kind, spec):
    if len(shape) != 1:
        raise ValueError("unit vectors need a vector input")
    v = rng.normal(size=(n,) + shape)
    v /= np.linalg.norm(v, axis=-1, keepdims=True)
    hemi = spec.get("hemisphere")
    if hemi is not None:
        h = np.asarray(hemi, dtype=np.float64)
        v = np.where((v @ h)[:, None] < 0, -v, v)
    return v


def _grazing(rng, n, shape, kind, spec):
    """Unit vectors whose cosine with `normal` lies in [-max_cos, max_cos] (near 90 degrees)."""
    if shape != (3,):
        raise ValueError("grazing vectors need a float3 input")
    nrm = np.asarray(spec.get("normal", [0.0, 0.0, 1.0]), dtype=np.float64)
    nrm = nrm / np.linalg.norm(nrm)
    max_cos = float(spec.get("max_cos", 1e-3))
    a = np.array([1.0, 0.0, 0.0]) if abs(nrm[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    t = np.cross(nrm, a)
    t /= np.linalg.norm(t)
    b = np.cross(nrm, t)
    phi = rng.uniform(0, 2 * np.pi, n)
    cos = rng.uniform(-max_cos, max_cos, n)
    if spec.get("side") == "+":
        cos = np.abs(cos)
    sin = np.sqrt(1 - cos * cos)
    return (np.cos(phi)[:, None] * t + np.sin(phi)[:, None] * b) * sin[:, None] + \
        cos[:, None] * nrm


def _cycle(values: list, n: int, shape: tuple[int, ...], dtype=np.float64) -> np.ndarray:
    base = np.asarray(values, dtype=dtype)
    size = n * int(np.prod(shape, dtype=np.int64))
    return np.resize(base, size).reshape((n,) + shape)


def special_values(fi: np.finfo) -> list[float]:
    """The edge values of a float format: zeros, ones, infinities, NaN, extremes."""
    tiny = float(fi.smallest_normal)
    sub = float(fi.smallest_subnormal)
    big = float(fi.max)
    return [0.0, -0.0, 1.0, -1.0, np.inf, -np.inf, np.nan, tiny, -tiny, sub, -sub, big, -big,
            0.5, -0.5, 2.0]


def _special(rng, n, shape, kind, spec):
    return _cycle(special_values(_finfo(spec)), n, shape)


def _signed_zero(rng, n, shape, kind, spec):
    return _cycle([0.0, -0.0], n, shape)


def _subnormal(rng, n, shape, kind, spec):
    fi = _finfo(spec)
    sub, tiny = float(fi.smallest_subnormal), float(fi.smallest_normal)
    steps = rng.integers(1, int(round(tiny / sub)), size=(n,) + shape)
    v = steps * sub * rng.choice([-1.0, 1.0], size=(n,) + shape)
    flat = v.reshape(-1)
    flat[:4] = [sub, -sub, tiny - sub, -(tiny - sub)][: flat.size]
    return v


def _huge_tiny(rng, n, shape, kind, spec):
    fi = _finfo(spec)
    big = np.exp(rng.uniform(np.log(float(fi.max)) - 8, np.log(float(fi.max)), (n,) + shape))
    small = np.exp(rng.uniform(np.log(float(fi.smallest_normal)),
                               np.log(float(fi.smallest_normal)) + 8, (n,) + shape))
    v = np.where(rng.random((n,) + shape) < 0.5, big, small)
    return v * rng.choice([-1.0, 1.0], size=v.shape)


INT_EDGES = [0, 1, -1, 2, -2, 7, -7, 31, 32, 33, -31, -32, -33, INT_MAX, INT_MIN, INT_MAX - 1,
             INT_MIN + 1]
UINT_EDGES = [0, 1, 2, 7, 31, 32, 33, 0x7FFFFFFF, 0x80000000, 0xFFFFFFFE, UINT_MAX]


def _int_edges(rng, n, shape, kind, spec):
    return _cycle(UINT_EDGES if kind == "uint" else INT_EDGES, n, shape, np.int64)


def _const(rng, n, shape, kind, spec):
    if "value" not in spec:
        raise ValueError("gen 'const' needs 'value'")
    v = np.asarray(spec["value"], dtype=np.float64)
    return np.broadcast_to(v, (n,) + shape).copy()


def _choice(rng, n, shape, kind, spec):
    vals = spec.get("from")
    if not isinstance(vals, list) or not vals:
        raise ValueError("gen 'choice' needs 'from = [values...]'")
    return rng.choice(np.asarray(vals, dtype=np.float64), size=(n,) + shape)


def _texel(rng, n, shape, kind, spec):
    """Texture coordinates (k + f) / size, f in [0.1, 0.9]: at least 0.1 texel from every
    texel boundary of every mip level of a power-of-two texture (docs/textures.md), where D3D's
    8-bit fixed-point snapping and a float32 GL driver may pick different texels."""
    size = np.broadcast_to(np.asarray(spec.get("size", 8), dtype=np.float64), shape or (1,))
    lo, hi = _range(spec, (-2.0, 3.0))
    k = np.floor(rng.uniform(lo, hi, (n,) + (shape or (1,))) * size)
    f = rng.uniform(0.1, 0.9, (n,) + (shape or (1,)))
    if spec.get("gather"):  # also 0.1 texel from the centres, where a 2x2 footprint moves
        f = 0.5 + np.where(rng.random(f.shape) < 0.5, -1, 1) * rng.uniform(0.1, 0.4, f.shape)
    out = (k + f) / size
    return out.reshape((n,) + shape)


def _lod(rng, n, shape, kind, spec):
    """LODs k + g with g in [0.05, 0.45] or [0.55, 0.95]: away from the nearest-mip ties and
    from the magnification switch at 0 (docs/textures.md)."""
    lo, hi = _range(spec, (-2.0, 5.0))
    k = np.floor(rng.uniform(lo, hi, (n,) + shape))
    g = rng.uniform(0.05, 0.45, (n,) + shape) + 0.5 * rng.integers(0, 2, (n,) + shape)
    return k + g


def _cubedir(rng, n, shape, kind, spec):
    """Directions into a cube map of `size` texels per face whose face coordinates keep
    0.1 texel from the texel boundaries (and so from the face edges)."""
    from hlslc.texture.address import cube_direction

    size = int(spec.get("size", 8))
    face = rng.integers(0, 6, n)
    st = (rng.integers(0, size, (n, 2)) + rng.uniform(0.1, 0.9, (n, 2))) / size
    x, y, z = cube_direction(face, 2 * st[:, 0] - 1, 2 * st[:, 1] - 1)
    return (np.stack([x, y, z], 1) * rng.uniform(0.5, 3.0, (n, 1))).reshape((n,) + shape)


def _g(name, params, make, doc) -> Generator:
    return Generator(name, frozenset(params.split()), make, doc)


GENERATORS: dict[str, Generator] = {g.name: g for g in [
    _g("uniform", "range", _uniform, "uniform in [low, high] (integers inclusive)"),
    _g("loguniform", "range sign", _loguniform,
       "magnitude log-uniform in range, sign 'both' (default), '+' or '-'"),
    _g("unit", "hemisphere", _unit, "uniform unit vectors (optionally on one hemisphere)"),
    _g("grazing", "normal max_cos side", _grazing,
       "unit vectors at nearly 90 degrees to 'normal' (|cos| <= max_cos, default 1e-3)"),
    _g("special", "of", _special, "0, -0, +-1, +-inf, NaN, +-min normal, +-min subnormal, "
       "+-max, +-0.5, 2 (of float32 unless of = 'float16'/'float64'), cycled"),
    _g("signed_zero", "", _signed_zero, "+0, -0 alternating"),
    _g("subnormal", "of", _subnormal, "random subnormals of both signs (float32 by default)"),
    _g("huge_tiny", "of", _huge_tiny, "within e^8 of the largest or smallest normal, both signs"),
    _g("int_edges", "", _int_edges, "0, +-1, +-2, +-7, 31..33, INT_MIN/MAX and neighbours "
       "(uint: 0..2, 7, 31..33, 2^31-1, 2^31, 2^32-2, 2^32-1), cycled"),
    _g("const", "value", _const, "the same value in every lane"),
    _g("choice", "from", _choice, "values drawn at random from a list"),
    _g("texel", "size range gather", _texel, "texture coordinates 0.1 texel or more from every "
       "texel boundary of a power-of-two texture of `size` (range in texture repeats)"),
    _g("lod", "range", _lod, "LODs away from nearest-mip ties and the magnification switch"),
    _g("cubedir", "size", _cubedir, "cube-map directions 0.1 texel or more from texel edges"),
]}


def input_seed(case_seed: int, run_seed: int, case_id: str, name: str) -> int:
    """The seed of one input: stable across processes and Python hash seeds."""
    return zlib.crc32(f"{case_id}|{name}|{case_seed}|{run_seed}".encode()) & 0x7FFFFFFF


def generate(spec: dict, n: int, shape: tuple[int, ...], kind: str, seed: int) -> np.ndarray:
    """Values for one input leaf; raises ValueError on bad generator parameters."""
    gen = GENERATORS[spec["gen"]]
    rng = np.random.default_rng(seed)
    return np.asarray(gen.make(rng, n, shape, kind, spec))


def finite_list(spec: dict, shape: tuple[int, ...], kind: str) -> np.ndarray | None:
    """The base list of a finite generator or explicit values, for `cross` (None otherwise)."""
    if "values" in spec:
        return np.asarray(spec["values"])
    gen = spec["gen"]
    if gen == "special":
        return np.asarray(special_values(_finfo(spec)))
    if gen == "signed_zero":
        return np.asarray([0.0, -0.0])
    if gen == "int_edges":
        return np.asarray(UINT_EDGES if kind == "uint" else INT_EDGES)
    if gen == "choice":
        return np.asarray(spec["from"], dtype=np.float64)
    return None
