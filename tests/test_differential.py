"""Differential testing: random typed functions (tests/differential_gen.py) run on every executor
we have and compared bit for bit.

Executors: the NumPy backend at float32 and float64, the GL driver (our GLSL), and
tests/scalar_interp.py, a per-lane IR interpreter sharing no code with either backend.  The
generator keeps every float operation exact (see its docstring), so any difference is a bug in
one executor, never rounding: the comparison is exact, with no tolerance.  (The conformance
harness's glslang executor does not exist in hlslc/conform yet; when it does it belongs here.)

Seeds are fixed (CI is derandomized); `HLSLC_DIFF_SEEDS=100-140` explores others.  A failure
prints the seed, the function's source and the first disagreeing lane's inputs: a reproducer.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from hlslc.compiler import Options, compile_source
from hlslc.run.np import load_function
from tests import differential_gen as gen
from tests.scalar_interp import Interpreter


def _seeds(default: range) -> list[int]:
    spec = os.environ.get("HLSLC_DIFF_SEEDS")
    if not spec:
        return list(default)
    lo, _, hi = spec.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


# Sizes measured alone on the 2-core CI machine: a 50-function module costs ~0.3 s to compile
# and the interpreter ~25 ms per function at 12 lanes; a 30-function GL program ~0.45 s to
# compile and run on llvmpipe.  HLSLC_DIFF_COUNT scales the functions per module.
COUNT = int(os.environ.get("HLSLC_DIFF_COUNT", "1"))
NUMPY_SEEDS = _seeds(range(1, 5))  # 4 modules x 50 functions x 12 lanes
GL_SEEDS = _seeds(range(101, 107))  # 6 modules x 30 functions x 32 lanes, one GL program each


def build(seed: int, count: int, witness: bool = False):
    source, funcs, types = gen.generate_module(seed, count, witness)
    try:
        module = compile_source(source, f"diff{seed}.hlsl", Options()).module
    except Exception as exc:  # the generator only writes valid HLSL: this is a front-end bug
        raise AssertionError(f"seed {seed}: generated module does not compile:\n{exc}") from exc
    return source, funcs, types, module


def interpret(module, inputs: dict[str, np.ndarray], count: int) -> dict[str, np.ndarray]:
    """Batch's out values for every lane, one lane at a time."""
    interp = Interpreter(module)
    sig = module.function("Batch").sig
    n = len(inputs["a"])
    lanes = []
    for k in range(n):
        args = [np.asarray(inputs[p.var.name][k]).tolist() if p.direction.value == "in"
                else None for p in sig.params]
        lanes.append(interp.call(sig, args)[1])
    return {f"r{i}": np.array([lane[i] for lane in lanes]) for i in range(count)}


def compare(seed: int, funcs, results: dict[str, dict[str, np.ndarray]],
            inputs: dict[str, np.ndarray]) -> None:
    """Every executor's outputs against the first one's, exactly; a reproducer on failure."""
    names = list(results)
    ref_name, ref = names[0], results[names[0]]
    problems = []
    for key in sorted(ref, key=lambda k: int(k[1:])):
        want = np.asarray(ref[key])
        for other in names[1:]:
            got = np.asarray(results[other][key])
            if got.shape != want.shape or not np.array_equal(got.astype(np.float64),
                                                             want.astype(np.float64)):
                problems.append(_report(seed, key, funcs, ref_name, want, other, got, inputs))
                break
    assert not problems, "\n\n".join(problems)


def _report(seed, key, funcs, ref_name, want, other, got, inputs) -> str:
    index = int(key[1:])
    if got.shape != want.shape:
        lane, detail = 0, f"shapes {want.shape} vs {got.shape}"
    else:
        diff = ~np.isclose(got.astype(np.float64), want.astype(np.float64), rtol=0, atol=0)
        diff = diff.reshape(len(diff), -1).any(axis=1)
        lane = int(np.flatnonzero(diff)[0])
        detail = f"{ref_name} {want[lane].tolist()} vs {other} {got[lane].tolist()}"
    lane_inputs = ", ".join(f"{k}={np.asarray(v[lane]).tolist()}" for k, v in inputs.items())
    return (f"seed {seed}, function f{index}, lane {lane}: {detail}\n"
            f"inputs: {lane_inputs}\n{funcs[index]}")


@pytest.mark.parametrize("seed", NUMPY_SEEDS)
def test_numpy_agrees_with_scalar_interpreter(seed):
    count, lanes = 50 * COUNT, 12
    _src, funcs, _types, module = build(seed, count)
    inputs = gen.inputs(seed, lanes)
    results = {"interp": interpret(module, inputs, count)}
    for dtype in ("float64", "float32"):
        results[f"numpy-{dtype}"] = load_function(module, "Batch", dtype=dtype)(inputs)
    compare(seed, funcs, results, inputs)


@pytest.mark.gl
@pytest.mark.parametrize("seed", GL_SEEDS)
def test_gl_agrees_with_numpy(seed):
    from hlslc.run.gl import load_function as load_gl

    count, lanes = 30 * COUNT, 32
    _src, funcs, _types, module = build(seed, count)
    inputs = gen.inputs(seed, lanes)
    results = {"numpy-float32": load_function(module, "Batch", dtype="float32")(inputs),
               "gl": load_gl(module, "Batch")(inputs)}
    compare(seed, funcs, results, inputs)


def test_generator_is_deterministic_and_covers_the_subset():
    a, _, _ = gen.generate_module(7, 40)
    b, _, _ = gen.generate_module(7, 40)
    assert a == b
    text = "".join(gen.generate_module(s, 60)[0] for s in NUMPY_SEEDS)
    for construct in ("for (", "while (", "do {", "break;", "continue;", "return", " ? ",
                      "mul(", "dot(", "._m", "%", "<<", "h0(", "h1(", "uint", "float3x3",
                      "lerp(", "clamp(", "any(", "&&"):
        assert construct in text, construct


WITNESS_SEEDS = _seeds(range(201, 205))  # 4 modules x 30 functions x 32 lanes


@pytest.mark.gl
@pytest.mark.parametrize("seed", WITNESS_SEEDS)
def test_glslang_witness_agrees_with_numpy(seed):
    """The same HLSL through glslang + SPIRV-Cross (hlslc/conform/witness.py): the executor
    that shares no code with our front end.  The generator's `witness` mode leaves out the
    constructs glslang mistranslates (each named in tests/differential_gen.py)."""
    import types

    from hlslc.conform.executors import glslang_available
    from hlslc.conform.witness import Witness

    missing = glslang_available()
    assert missing is None, f"the glslang witness needs glslangValidator and spirv-cross: {missing}"
    count, lanes = 30 * COUNT, 32
    source, funcs, _types, module = build(seed, count, witness=True)
    inputs = gen.inputs(seed, lanes)
    # What the witness reads of a case file: no defines, includes relative to tests/, defaults.
    case = types.SimpleNamespace(defines={}, source_path=__file__, extra={})
    witness = Witness(case, source, module, module.function("Batch").sig)
    results = {"numpy-float32": load_function(module, "Batch", dtype="float32")(inputs),
               "glslang": witness(inputs)}
    compare(seed, funcs, results, inputs)
