"""The constant-folding pass (hlslc/passes/fold.py): uniforms a scene fixes become constants.

The folded program must compute what the unfolded one computes with the same uniform values
(checked on the NumPy backend lane by lane, and against the float64 oracle of
reference/oracles.py), must no longer read the folded uniforms, and must fold what became
constant (arithmetic, const locals, branches on constants).
"""

from __future__ import annotations

import numpy as np
import pytest

from hlslc.compiler import Options, compile_file, compile_source
from hlslc.ir import nodes as ir
from hlslc.ir.walk import nodes
from hlslc.passes.fold import fold_uniforms, value_of
from hlslc.reference import oracles
from hlslc.run.np import load_function

DEFAULT = "reference/Default.hlsl"


def _reads(module, name: str) -> int:
    return sum(1 for f in module.functions for n in nodes(f.body)
               if isinstance(n, ir.Load) and n.var.name == name)


def _scene():
    rng = np.random.default_rng(12)
    lights = [{"Strength": rng.uniform(0.2, 1.0, 3), "FalloffStart": 1.0,
               "Direction": (d := rng.normal(size=3)) / np.linalg.norm(d), "FalloffEnd": 8.0,
               "Position": rng.uniform(-3, 3, 3), "SpotPower": 8.0} for _ in range(16)]
    values = {"gDiffuseAlbedo": np.array([0.8, 0.4, 0.3, 1.0]),
              "gFresnelR0": np.array([0.05, 0.04, 0.02]), "gRoughness": 0.3,
              "gEyePosW": np.array([0.0, 4.0, -6.0]),
              "gAmbientLight": np.array([0.2, 0.2, 0.3, 1.0]), "gLights": lights}
    # as uploaded: float32 values (the oracle then works on exactly those)
    return {k: (v if k == "gLights" else np.float32(v).astype(np.float64))
            for k, v in values.items()}


def _lanes(n=4096):
    rng = np.random.default_rng(3)
    pos = rng.uniform(-4, 4, (n, 3)).astype(np.float32)
    nrm = (rng.normal(size=(n, 3)) * 0.3 + [0, 1, 0]).astype(np.float32)
    return {"pin.PosH": np.zeros((n, 4), np.float32), "pin.PosW": pos, "pin.NormalW": nrm}


@pytest.mark.parametrize("counts", [(3, 0, 0), (1, 2, 2)])
def test_folded_default_ps_matches_unfolded_and_oracle(counts):
    d, p, s = counts
    defines = {"NUM_DIR_LIGHTS": str(d), "NUM_POINT_LIGHTS": str(p), "NUM_SPOT_LIGHTS": str(s)}
    module = compile_file(DEFAULT, Options(defines=defines, entry="PS", profile="ps_5_0")).module
    values = _scene()
    fold = {k: values[k] for k in ("gDiffuseAlbedo", "gFresnelR0", "gRoughness", "gEyePosW",
                                   "gAmbientLight")}
    folded = fold_uniforms(module, fold)
    for name in fold:
        assert _reads(module, name) > 0 and _reads(folded, name) == 0
    lanes = _lanes()
    plain = load_function(module, "PS")(lanes, values)["return"]
    got = load_function(folded, "PS")(lanes, {"gLights": values["gLights"]})["return"]
    # Folding evaluates the same float32 operations the NumPy runtime would: bit-identical.
    assert np.array_equal(got, plain)
    want = oracles.ps(lanes["pin.PosW"], lanes["pin.NormalW"], values, values, d, p, s)
    # float32 vs float64 through normalize/pow/division: measured max 2e-6 relative here.
    assert np.allclose(got, want, rtol=1e-4, atol=1e-5)


SNIPPET = """
cbuffer C { float a; float3 b; float c; };
float3 F(float3 x)
{
    const float k = a * 2.0f - 1.0f;
    float3 s = b.zyx + k;
    if (a > 100.0f)
        return x;
    return x * s + c;
}
"""


def test_folds_arithmetic_const_locals_and_dead_branches():
    module = compile_source(SNIPPET, "s.hlsl").module
    folded = fold_uniforms(module, {"a": 1.5, "b": [1.0, 2.0, 4.0]})
    body = folded.function("F").body
    assert not any(isinstance(n, ir.If) for n in nodes(body))  # a > 100 folded away
    assert _reads(folded, "c") == 1  # not folded: stays a uniform
    consts = [value_of(n) for n in nodes(body) if isinstance(n, ir.Construct)]
    assert any(v is not None and np.array_equal(v, [6.0, 4.0, 3.0]) for v in consts)
    x = np.random.default_rng(0).normal(size=(64, 3)).astype(np.float32)
    got = load_function(folded, "F")({"x": x}, {"c": 0.25})["return"]
    assert np.array_equal(got, x * np.float32([6.0, 4.0, 3.0]) + np.float32(0.25))


def test_unknown_uniform_is_an_error():
    module = compile_source(SNIPPET, "s.hlsl").module
    with pytest.raises(ValueError, match="no uniform named gNope"):
        fold_uniforms(module, {"gNope": 1.0})
