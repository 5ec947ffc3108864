"""Property tests of --stable: every reference function under adversarial inputs.

Hypothesis draws batches of lanes for each function of reference/LightingUtil.hlsl -- zero,
parallel and antiparallel vectors, magnitudes from 1e-40 (float32 subnormals) to 1e30, exact
boundary distances (d == FalloffStart == FalloffEnd), exponents 0 and up to 1e4, R0 at 0 and
1 -- and runs them with --stable on NumPy (float32, d3d) and on GL.  Properties:

* every output is finite (on both executors);
* NumPy and GL agree within `rel 2e-4 or abs 2e-6` -- the bound of the reference cases
  (conformance/cases/reference/blinn_phong.hlsl: GLSL 4.30 s4.7.1 gives n.h <= 8 ULP, and
  pow(x, m) multiplies a relative error by m: 256 * 8 * 2^-24 = 1.2e-4, margin to 2e-4) --
  with the spot exponent p the pow term's share grows to 8 * 2^-24 * p, added to the bound.

GLSL 4.30 s4.7.1 and D3D11.3 s3.1.3.3 both allow subnormals to be flushed or kept, and
llvmpipe keeps subnormal inputs where NumPy's d3d mode flushes them (pow(0, 2.6e-38) = 0 but
pow(0, 0) = 1: the subnormal cliff at y = 0), so a GL lane passes when it agrees with NumPy in
either the d3d (flushing) or the ieee (keeping) mode -- the conformance suite's
`denormals = "either"`.  A failing example prints its lanes and Hypothesis's seed
(tests/conftest.py), and is written as a ready conformance case file under
$HLSLC_FAILED_CASES (default: the pytest temporary folder), to be copied into
conformance/cases/hard/ once understood.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

pytestmark = pytest.mark.gl

REPO = Path(__file__).resolve().parent.parent
UTIL = REPO / "reference" / "LightingUtil.hlsl"
LANES = 24

_f32 = st.floats(width=32, allow_nan=False, allow_infinity=False)


def _unit(rng_vec):
    v = np.asarray(rng_vec, dtype=np.float64)
    n = np.linalg.norm(v)
    return (v / n).tolist() if n > 0 else [0.0, 0.0, 1.0]


base_dir = st.tuples(*[st.floats(-1, 1)] * 3).map(_unit)


@st.composite
def vec3(draw, like=None, unit=False):
    """An adversarial 3-vector: unit, zero, on an axis, (anti)parallel to `like`, and unless
    `unit` (a parameter the library assumes unit length, LightingUtil.hlsl's header) tiny,
    huge or subnormal."""
    kinds = ["unit", "zero", "axis"] + (["parallel", "anti"] if like is not None else []) + \
        ([] if unit else ["tiny", "huge", "subnormal"])
    kind = draw(st.sampled_from(kinds))
    d = np.asarray(draw(base_dir))
    if kind == "zero":
        return [0.0, 0.0, 0.0]
    if kind == "tiny":
        return (d * 10.0 ** draw(st.floats(-30, -19))).tolist()
    if kind == "huge":
        return (d * 10.0 ** draw(st.floats(18, 30))).tolist()
    if kind == "subnormal":
        return (d * 1e-40).tolist()
    if kind == "axis":
        return draw(st.sampled_from([[1.0, 0, 0], [0, -1.0, 0], [0, 0, 1.0]]))
    if kind == "parallel":
        return list(like)
    if kind == "anti":
        return [-x for x in like]
    return d.tolist()


scalar01 = st.one_of(st.sampled_from([0.0, 1.0, 1e-40, 0.5]), st.floats(0, 1))
shininess = st.one_of(st.sampled_from([0.0, 1.0, 1e-40]), st.floats(0, 1))
r0 = st.one_of(st.sampled_from([0.0, 1.0, 1e-40]), st.floats(0, 1))
spot_power = st.one_of(st.sampled_from([0.0, 1.0, 1e4]), st.floats(0, 100))


@st.composite
def material(draw):
    return {"mat.DiffuseAlbedo": [draw(scalar01) for _ in range(3)] + [1.0],
            "mat.FresnelR0": [draw(r0)] * 3, "mat.Shininess": draw(shininess)}


@st.composite
def light(draw, at=None):
    start = draw(st.one_of(st.sampled_from([0.0, 1.0, 1e-30]), st.floats(0, 10)))
    end = draw(st.one_of(st.just(start), st.sampled_from([1e30, 1e-30]),
                         st.floats(start, start + 20)))
    offset = draw(vec3())
    pos = [0.0, 0.0, 0.0] if at is None else at
    if draw(st.booleans()) and end > 0:  # exactly at the FalloffEnd distance
        u = _unit(draw(base_dir))
        offset = [end * x for x in u]
    return {"L.Strength": [draw(scalar01) for _ in range(3)], "L.FalloffStart": start,
            "L.Direction": draw(vec3(unit=True)), "L.FalloffEnd": end,
            "L.Position": [p + o for p, o in zip(pos, offset, strict=True)],
            "L.SpotPower": draw(spot_power)}


@st.composite
def lanes_of(draw, lane):
    rows = draw(st.lists(lane, min_size=LANES, max_size=LANES))
    return {k: np.asarray([r[k] for r in rows], dtype=np.float32) for k in rows[0]}


@st.composite
def blinn_lane(draw):
    lv = draw(vec3(unit=True))
    return {"lightStrength": [draw(scalar01) for _ in range(3)], "lightVec": lv,
            "normal": draw(vec3(like=lv, unit=True)),
            "toEye": draw(vec3(like=[-x for x in lv], unit=True)),
            **draw(material())}


@st.composite
def local_lane(draw):
    n = draw(vec3(unit=True))
    return {**draw(light()), **draw(material()), "pos": [0.0, 0.0, 0.0], "normal": n,
            "toEye": draw(vec3(like=n, unit=True))}


@st.composite
def dir_lane(draw):
    n = draw(vec3(unit=True))
    return {**draw(light()), **draw(material()), "normal": n,
            "toEye": draw(vec3(like=n, unit=True))}


@st.composite
def att_lane(draw):
    s = draw(st.one_of(st.sampled_from([0.0, 1e-30, 1e30]), st.floats(0, 50)))
    e = draw(st.one_of(st.just(s), st.floats(s, s + 50), st.sampled_from([1e30])))
    d = draw(st.one_of(st.sampled_from([s, e, 0.0]), st.floats(0, 100)))
    return {"d": d, "falloffStart": s, "falloffEnd": e}


@st.composite
def fresnel_lane(draw):
    n = draw(vec3(unit=True))
    return {"R0": [draw(r0)] * 3, "normal": n, "lightVec": draw(vec3(like=n, unit=True))}


FUNCTIONS = {
    "CalcAttenuation": att_lane(),
    "SchlickFresnel": fresnel_lane(),
    "BlinnPhong": blinn_lane(),
    "ComputeDirectionalLight": dir_lane(),
    "ComputePointLight": local_lane(),
    "ComputeSpotLight": local_lane(),
}

_EVALUATORS: dict = {}


def _evaluators(name):
    if name not in _EVALUATORS:
        from hlslc.compiler import Options, compile_file
        from hlslc.run import gl
        from hlslc.run import np as run_np

        m = compile_file(str(UTIL), Options()).module
        _EVALUATORS[name] = (
            run_np.load_function(m, name, dtype="float32", stable=True),
            run_np.load_function(m, name, dtype="float32", fp="ieee", stable=True),
            gl.load_function(m, name, stable=True))
    return _EVALUATORS[name]


def _save_failure(name, inputs, why) -> str:
    folder = Path(os.environ.get("HLSLC_FAILED_CASES") or tempfile.mkdtemp(prefix="hlslc-hard-"))
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"prop_{name}.hlsl"
    lines = [f"description = {json.dumps('property-test failure: ' + why)}",
             'source = "../../../reference/LightingUtil.hlsl"', f'function = "{name}"',
             'tags = ["hard", "property"]', "stable = true", "agree = true"]
    head = [f"// {ln}" for ln in lines[:-1]]
    for k, v in inputs.items():
        head += [f'// [inputs."{k}"]', f"// values = {json.dumps(v.tolist())}"]
    head += ["// [expect]", "// agree = true", '// reference = "numpy-float64"']
    path.write_text("\n".join(head).replace("NaN", "nan").replace("Infinity", "inf") + "\n")
    return str(path)


def _step_lanes(name, inputs) -> np.ndarray:
    """Lanes at the step of a FalloffStart == FalloffEnd light, within 4 ULP of its distance:
    there the attenuation jumps between 0 and 1, and 1 ULP of d -- which GLSL 4.30 s4.7.1
    lets `length` differ by -- decides the side, so only finiteness is required."""
    if "L.FalloffEnd" not in inputs:
        return np.zeros(LANES, dtype=bool)
    end = inputs["L.FalloffEnd"].astype(np.float64)
    d = np.linalg.norm(inputs["L.Position"].astype(np.float64) - inputs.get(
        "pos", np.zeros((LANES, 3))), axis=1)
    return (inputs["L.FalloffStart"] == inputs["L.FalloffEnd"]) & \
        (np.abs(d - end) <= 4 * np.spacing(np.float32(end)).astype(np.float64))


def _tolerance(name, inputs):
    rel = 2e-4
    if name == "ComputeSpotLight":
        rel = rel + 8 * 2.0 ** -24 * inputs["L.SpotPower"].astype(np.float64)
    return rel


@pytest.mark.parametrize("name", sorted(FUNCTIONS))
def test_stable_finite_and_agreeing(name, gl_context):
    ev_d3d, ev_ieee, ev_gl = _evaluators(name)

    @settings(max_examples=15, deadline=None)
    @given(lanes_of(FUNCTIONS[name]))
    def check(inputs):
        a = np.asarray(ev_d3d(inputs, {})["return"], dtype=np.float64)
        a2 = np.asarray(ev_ieee(inputs, {})["return"], dtype=np.float64)
        b = np.asarray(ev_gl(inputs, {})["return"], dtype=np.float64)
        why = None
        if not (np.isfinite(a).all() and np.isfinite(a2).all() and np.isfinite(b).all()):
            why = "non-finite output under --stable"
        else:
            rel = _tolerance(name, inputs)
            rel = rel if np.ndim(rel) == 0 else np.reshape(rel, (-1,) + (1,) * (a.ndim - 1))

            def off(x):
                bad = np.abs(x - b) > np.maximum(rel * np.abs(x), 2e-6)
                return bad.reshape(len(b), -1).any(axis=1)
            bad = off(a) & off(a2) & ~_step_lanes(name, inputs)
            if bad.any():
                lane = int(np.argwhere(bad)[0][0])
                why = f"NumPy {a[lane]} (ieee {a2[lane]}) vs GL {b[lane]} at lane {lane}"
        if why is not None:
            path = _save_failure(name, inputs, why)
            pytest.fail(f"{name}: {why}; case written to {path}")

    check()


def test_inputs_reach_the_hazards():
    """The strategies do produce the hazards (else the property could not fail)."""
    from hypothesis import find

    assert find(vec3(), lambda v: v == [0.0, 0.0, 0.0]) == [0.0, 0.0, 0.0]
    assert find(att_lane(), lambda x: x["d"] == x["falloffStart"] == x["falloffEnd"])
    assert math.isclose(max(abs(c) for c in find(vec3(), lambda v: 0 < max(map(abs, v)) < 1e-39)),
                        1e-40, rel_tol=1.0)
