"""The glslang witness (hlslc/conform/witness.py) on what its flattened cbuffers cannot carry,
and the report's account of executors that disagree.

Expected values are written by hand from the D3D packing rules (Microsoft, "Packing rules for
constant variables") and plain arithmetic on exactly representable values; the poison byte is
the header's.  Each test can fail: a witness that read the wrong bytes, dropped the fallback,
or lost a double would give other values.
"""

from __future__ import annotations

import io
import os
import re

import numpy as np
import pytest

from hlslc.conform import kinds
from hlslc.conform.case import load_case
from hlslc.conform.executors import compile_case, prepare
from hlslc.conform.report import disagreement_lines, print_summary, to_html, to_json
from hlslc.conform.runner import CaseResult, run_case


def _light_struct() -> str:
    """Luna's Light, as the reference library declares it (48 bytes: three registers)."""
    path = os.path.join(os.path.dirname(__file__), "..", "reference", "LightingUtil.hlsl")
    with open(path, encoding="utf-8") as fh:
        return re.search(r"struct Light\s*\{.*?\};", fh.read(), re.S).group(0) + "\n"


LIGHT = _light_struct()


def write(tmp_path, name: str, text: str) -> str:
    p = tmp_path / "conformance" / "cases" / "t" / name
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(text)
    return str(p)


def assert_passes(case, *executors: str) -> None:
    for executor in executors:
        r = run_case(case, executor)
        assert r.status == "pass", (executor, r.message, r.details)


def reader(case):
    """The cbuffer case's generated reader on the witness (as kinds.run_cbuffer runs it)."""
    members = kinds._members(case, compile_case(case))
    return prepare(case, "glslang", kinds.READER, kinds.reader_source(members)), members


# --- the uniform-block fallback -----------------------------------------------------------------

@pytest.mark.gl
def test_a_light_array_passed_whole_reaches_the_witness(tmp_path):
    """ComputeLighting passes gLights whole: spirv-cross cannot flatten that access chain, so
    the cbuffer stays a std140 block, whose offsets equal D3D's for Luna's 48-byte Light."""
    text = ('// function = "F"\n'
            "// [inputs.i]\n// values = [0, 1, 2]\n"
            "// [uniforms]\n"
            "// gAmbient = [0.0, 0.0, 0.0, 100.0]\n"
            "// gCount = 7\n"
            '// "gLights[0].Position" = [1.5, 2.5, 3.5]\n// "gLights[0].SpotPower" = 0.25\n'
            '// "gLights[1].Position" = [-4.0, 5.0, -6.0]\n// "gLights[1].SpotPower" = 8.0\n'
            '// "gLights[2].Position" = [7.75, -8.5, 9.25]\n// "gLights[2].SpotPower" = 0.5\n'
            "// [expect.values]\n"
            "// return = [[1.5, 2.5, 3.5, 107.25], [-4.0, 5.0, -6.0, 115.0],"
            " [7.75, -8.5, 9.25, 107.5]]\n"
            + LIGHT +
            "cbuffer cbPass : register(b0) { float4 gAmbient; Light gLights[3]; int gCount; };\n"
            "float4 Pick(Light ls[3], int i) { return float4(ls[i].Position, ls[i].SpotPower); }\n"
            "float4 F(int i) { return Pick(gLights, i) + float4(0, 0, 0, gAmbient.w + gCount); }\n")
    case = load_case(write(tmp_path, "lights_whole.hlsl", text))
    assert_passes(case, "numpy-float32", "gl", "glslang")
    w = prepare(case, "glslang")
    assert w.blocks == ["cbPass"] and not w.flat, w.glsl


@pytest.mark.gl
def test_a_mixed_kind_cbuffer_with_an_array_reads_back_bit_for_bit(tmp_path):
    """int/uint beside floats: not flattenable; as a block every member sits where D3D puts
    it (a 0, n 12, l 16 with stride 48, tail 112, after 128), so every leaf reads back."""
    text = ('// kind = "cbuffer"\n' + LIGHT +
            "cbuffer Trap : register(b0) { float3 a; int n; Light l[2]; uint tail; "
            "float4 after; };\n")
    case = load_case(write(tmp_path, "mixed.hlsl", text))
    r = run_case(case, "glslang")
    assert r.status == "pass", (r.message, r.details)
    assert len(r.verdicts) == 2 + 2 * 6 + 2 and all(v.rule == "bits" for v in r.verdicts)
    w, _ = reader(case)
    assert w.blocks == ["Trap"] and not w.flat


@pytest.mark.gl
def test_a_member_glslang_misplaces_reads_poison_and_fails(tmp_path):
    """D3D: a[0] 0, a[1] 16, b 20 (the array's tail), k 24.  glslang puts b at 32 and k at 36,
    past the end of the D3D bytes: the witness must read the header's poison there."""
    text = ('// kind = "cbuffer"\n// poison = 0xAB\n'
            "cbuffer Trap : register(b0) { float a[2]; float b; int k; };\n")
    case = load_case(write(tmp_path, "misplaced.hlsl", text))
    assert run_case(case, "numpy-float32").status == "pass"
    assert run_case(case, "gl").status == "pass"
    r = run_case(case, "glslang")
    assert r.status == "fail"
    assert [v.output for v in r.verdicts if not v.passed] == ["b", "k"]
    w, members = reader(case)
    got = w({}, kinds.distinct_values(members))
    assert got["conform_a"].view(np.uint32).tolist() == [
        np.float32([1.5, 2.75]).view(np.uint32).tolist()]  # one lane
    assert got["conform_b"].view(np.uint32).tolist() == [0xABABABAB]
    assert got["conform_k"].view(np.uint32).tolist() == [0xABABABAB]


@pytest.mark.gl
def test_a_block_spirv_cross_cannot_express_is_a_witness_failure_naming_both_tries(tmp_path):
    """bool3 at 20 beside a float3: not flattenable (mixed kinds), and std140 aligns a 3-vector
    to 16, so no GL block has it at 20 either."""
    text = ('// kind = "cbuffer"\n'
            "cbuffer Trap : register(b0) { float3 a; bool b; bool c; bool3 d; };\n")
    r = run_case(load_case(write(tmp_path, "inexpressible.hlsl", text)), "glslang")
    assert r.status == "fail"
    assert "All basic types in a flattened block must be the same" in r.message
    assert "without --flatten-ubo: " in r.message and "cannot be expressed" in r.message


@pytest.mark.gl
def test_a_partly_read_flat_cbuffer_uploads_what_the_driver_kept(tmp_path):
    """Default.hlsl's VS reads 4 of cbPass's 76 registers; the driver trims the flattened
    array to the registers in use, and the upload must follow ('invalid uniform size')."""
    text = ('// function = "F"\n// [inputs.x]\n// values = [1.0, -2.0]\n'
            "// [uniforms]\n// a = [1.0, 2.0, 3.0, 4.0]\n"
            "// [expect.values]\n// return = [[1.0, 2.0, 3.0, 4.0], [-2.0, -4.0, -6.0, -8.0]]\n"
            "cbuffer Big : register(b0) { float4 a; float4 rest[8]; };\n"
            "float4 F(float x) { return a * x; }\n")
    case = load_case(write(tmp_path, "trimmed.hlsl", text))
    r = run_case(case, "glslang")
    assert r.status == "pass", (r.message, r.details)
    w = prepare(case, "glslang")
    assert w.flat == {"Big": 9}


@pytest.mark.gl
def test_doubles_cross_the_witness_in_lanes_and_cbuffers(tmp_path):
    text = ('// function = "F"\n// executors = ["numpy", "glslang"]\n// dtypes = ["float64"]\n'
            "// [inputs.x]\n// values = [1.0, 2.5, -4.0]\n"
            "// [inputs.k]\n// values = [1, 2, 3]\n"
            "// [uniforms]\n// gD = 0.25\n// gS = 2.0\n"
            "// [expect.values]\n// return = [2.75, 5.75, -7.25]\n"
            "// q = [[2.0, 1.0], [3.0, 2.0], [4.0, 3.0]]\n"
            "cbuffer C : register(b0) { double gD; float gS; };\n"
            "double F(double x, int k, out double2 q)\n"
            "{ q = double2(k + 1, k); return x * gS + gD + 0.5; }\n")
    case = load_case(write(tmp_path, "doubles.hlsl", text))
    assert_passes(case, "numpy-float64", "glslang")
    got = prepare(case, "glslang")({"x": np.array([1.0 + 2.0 ** -40]),
                                    "k": np.array([0], np.int32)}, {"gD": 0.0, "gS": 1.0})
    # a value float32 cannot hold comes back whole: the lanes really carry doubles
    assert got["return"].dtype == np.float64 and got["return"][0] == 1.5 + 2.0 ** -40


# --- disagreements in the report ----------------------------------------------------------------

def _result(case_id: str, executor: str, status: str) -> CaseResult:
    return CaseResult(case_id=case_id, path=f"{case_id}.hlsl", executor=executor, status=status)


def test_the_report_names_who_meets_and_who_misses_the_expectation():
    results = [_result("a/split", "numpy-float32", "pass"), _result("a/split", "gl", "fail"),
               _result("a/split", "glslang", "xfail"), _result("a/same", "gl", "pass"),
               _result("a/same", "glslang", "pass"), _result("a/err", "gl", "error"),
               _result("a/err", "glslang", "pass")]
    assert disagreement_lines(results) == [
        "a/split: meets numpy-float32; misses gl (fail), glslang (xfail)"]
    out = io.StringIO()
    print_summary(results, file=out)
    assert "executors disagree on 1 cases" in out.getvalue()
    assert "  a/split: meets numpy-float32; misses gl (fail), glslang (xfail)\n" in out.getvalue()
    doc = to_json(results, seed=0)
    split = next(c for c in doc["cases"] if c["id"] == "a/split")
    assert split["agreement"] == {"meets_expectation": ["numpy-float32"],
                                  "misses_expectation": ["gl", "glslang"], "disagree": True}
    page = to_html(results, doc)
    assert "executors disagree on 1 cases" in page and "misses gl (fail), glslang (xfail)" in page


def test_an_xfail_keeps_what_actually_failed(tmp_path):
    text = ('// function = "F"\n// executors = ["numpy"]\n'
            '// [xfail]\n// numpy = "the expectation is wrong on purpose"\n'
            "// [inputs.x]\n// values = [1.0]\n// [expect.values]\n// return = [5.0]\n"
            "float F(float x) { return x + 1.0f; }\n")
    r = run_case(load_case(write(tmp_path, "xf.hlsl", text)), "numpy-float32")
    assert r.status == "xfail" and r.message == "the expectation is wrong on purpose"
    assert r.details[0].startswith("failed: return: 1/1 lanes outside 'exact'")
