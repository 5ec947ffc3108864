"""The conformance harness itself: case headers, generators, rules, run_case, the command.

Expected values here come from the definitions (IEEE bit patterns, the header format in
docs/conformance.md), not from the harness's own output; each test can fail.
"""

from __future__ import annotations

import json
import os

import numpy as np
import pytest

from hlslc.cli import main
from hlslc.conform.case import load_case, parse_case
from hlslc.conform.compare import judge, parse_rule, ulp_distance
from hlslc.conform.generators import INT_MIN, generate, special_values
from hlslc.conform.runner import run_case
from hlslc.diagnostics import CompileError

PASSING = """\
// description = "x + 1 on a few values"
// function = "F"
// executors = ["numpy"]
// [inputs.x]
// values = [1.0, 2.5, -4.0]
// [expect.values]
// return = [2.0, 3.5, -3.0]
float F(float x) { return x + 1.0f; }
"""


def write(tmp_path, name: str, text: str) -> str:
    p = tmp_path / "conformance" / "cases" / "t" / name
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(text)
    return str(p)


# --- headers ------------------------------------------------------------------------------------

def header_error(text: str) -> str:
    with pytest.raises(CompileError) as exc:
        parse_case("case.hlsl", text)
    return str(exc.value)


def test_unknown_key_points_at_its_line_and_column():
    text = PASSING.replace("// [inputs.x]\n", "// [inputs.x]\n// rnage = [0, 1]\n")
    assert header_error(text) == (
        "case.hlsl:5:4: error: unknown key 'rnage' in [inputs.x] (known: cycle, gen, values)\n"
        "// rnage = [0, 1]\n"
        "   ^~~~~")


def test_bad_toml_is_a_diagnostic_not_a_traceback():
    msg = header_error('// function = "F"\n// lanes = [1,\nfloat F(float x) { return x; }\n')
    assert msg.startswith("case.hlsl:2:") and "error: bad TOML header" in msg


@pytest.mark.parametrize("edit, message", [
    (("// [expect.values]\n// return = [2.0, 3.5, -3.0]\n", ""),
     "[expect] needs exactly one of 'oracle', 'values' or 'agree = true'"),
    (('// values = [1.0, 2.5, -4.0]', '// gen = "gaussian"'), "unknown generator 'gaussian'"),
    (("// return = [2.0, 3.5, -3.0]\n", '// return = [2.0, 3.5, -3.0]\n// [[compare]]\n'
      '// rule = "ulp 2"\n'), "every [[compare]] needs 'rule' and 'source'"),
    (("// return = [2.0, 3.5, -3.0]\n", '// return = [2.0, 3.5, -3.0]\n// [[compare]]\n'
      '// rule = "ulps 2"\n// source = "x"\n'), "unknown rule 'ulps 2'"),
    (("// return = [2.0, 3.5, -3.0]\n", '// return = [2.0, 3.5, -3.0]\n// [xfail]\n'
      '// vulkan = "no"\n'), "[xfail] key 'vulkan' is not an executor"),
    (("// [expect.values]\n// return = [2.0, 3.5, -3.0]\n",
      '// [expect]\n// agree = true\n// reference = "numpy-float32"\n'),
     "the reference executor 'numpy-float32' of 'agree = true' is also one of the case's"),
])
def test_header_mistakes_are_named(edit, message):
    assert message in header_error(PASSING.replace(*edit))


def test_case_id_is_the_path_below_cases(tmp_path):
    case = load_case(write(tmp_path, "plus_one.hlsl", PASSING))
    assert case.id == "t/plus_one"
    assert case.executor_ids() == ["numpy-float32"]


# --- generators and rules -------------------------------------------------------------------

def test_generators_are_deterministic_and_seeded():
    spec = {"gen": "uniform", "range": [-1.0, 1.0]}
    a = generate(spec, 64, (3,), "float", 7)
    assert np.array_equal(a, generate(spec, 64, (3,), "float", 7))
    assert not np.array_equal(a, generate(spec, 64, (3,), "float", 8))
    assert a.shape == (64, 3) and a.min() >= -1.0 and a.max() <= 1.0
    unit = generate({"gen": "unit"}, 32, (3,), "float", 1)
    assert np.allclose(np.linalg.norm(unit, axis=1), 1.0)
    graze = generate({"gen": "grazing", "max_cos": 1e-3}, 32, (3,), "float", 1)
    assert np.all(np.abs(graze[:, 2]) <= 1e-3)


def test_edge_value_lists():
    sv = special_values(np.finfo(np.float32))
    assert any(np.isnan(v) for v in sv) and np.inf in sv and -np.inf in sv
    assert any(v == 0 and np.copysign(1, v) < 0 for v in sv)  # -0 is there
    assert float(np.finfo(np.float32).smallest_subnormal) in sv
    assert INT_MIN in generate({"gen": "int_edges"}, 17, (), "int", 0)
    sub = generate({"gen": "subnormal"}, 16, (), "float", 0).astype(np.float32)
    assert np.all((sub != 0) & (np.abs(sub) < np.finfo(np.float32).smallest_normal))


def test_ulp_distance_from_the_bit_patterns():
    one = np.float32(1.0)
    up = np.nextafter(one, np.float32(2))
    got = np.array([up, -0.0, np.nan, np.inf, 1.0], dtype=np.float32)
    want = np.array([one, 0.0, np.nan, np.finfo(np.float32).max, -1.0])
    d = ulp_distance(got, want)
    assert d[0] == 1 and d[1] == 0 and d[2] == 0 and d[3] == 1
    assert d[4] == 2 * 0x3F800000  # across zero: both halves of the number line


def test_rules():
    got = np.array([1.0, np.nan, -0.0, 1e-8], dtype=np.float32)
    want = np.array([1.0, np.nan, 0.0, 0.0])
    assert judge("r", got, want, parse_rule("exact or abs 1e-7"), "s").passed
    assert not judge("r", got, want, parse_rule("exact"), "s").passed
    bits = judge("r", got[:3], want[:3], parse_rule("bits"), "s")
    assert not bits.passed and bits.first_bad == (2,)  # -0 is not +0 bit for bit
    v = judge("r", np.float32([1.0, 3.0]), [1.0, 2.0], parse_rule("rel 0.25"), "s")
    assert v.failed == 1 and v.worst_ratio > 1


# --- run_case and the command ----------------------------------------------------------------

def test_a_wrong_expectation_fails_with_lanes_and_a_rerun_line(tmp_path):
    path = write(tmp_path, "wrong.hlsl", PASSING.replace("-3.0]", "-2.0]"))
    r = run_case(load_case(path), "numpy-float32", 3)
    assert r.status == "fail"
    assert r.details[0].startswith("lane 2: x=-4.0: return = -3.0, expected -2.0")
    assert r.rerun().endswith("wrong.hlsl --executor numpy-float32 --seed 3")


def test_xfail_is_strict(tmp_path):
    xfail = PASSING + ""
    xfail = xfail.replace("// [inputs.x]", '// [xfail]\n// numpy = "claims a bug"\n// [inputs.x]')
    r = run_case(load_case(write(tmp_path, "xpass.hlsl", xfail)), "numpy-float32")
    assert r.status == "xpass"
    wrong = xfail.replace("-3.0]", "-2.0]")
    assert run_case(load_case(write(tmp_path, "xf.hlsl", wrong)), "numpy-float32").status == \
        "xfail"


def test_a_missing_input_table_is_an_error_naming_it(tmp_path):
    text = PASSING.replace("float F(float x) { return x + 1.0f; }",
                           "float F(float x, float y) { return x + y; }")
    path = write(tmp_path, "missing.hlsl", text)
    r = run_case(load_case(path), "numpy-float32")
    assert r.status == "error"
    assert r.message.startswith(f"{path}:2:4: error: input 'y' (float) of 'F' has no "
                                "[inputs.y] table\n// function")


def test_denormal_results_may_be_flushed(tmp_path):
    text = """\
// function = "F"
// executors = ["numpy"]
// [inputs.x]
// values = [1e-40, -1e-40, 1.0]
// [expect.values]
// return = [2e-40, -2e-40, 2.0]
float F(float x) { return x * 2.0f; }
"""
    r = run_case(load_case(write(tmp_path, "denorm.hlsl", text)), "numpy-float32")
    assert r.status == "pass"  # the d3d fp mode flushes; the flushed result is allowed
    strict = text.replace('// executors = ["numpy"]', '// executors = ["numpy"]\n'
                          '// denormals = "exact"')
    assert run_case(load_case(write(tmp_path, "strict.hlsl", strict)), "numpy-float32") \
        .status == "fail"


def test_command_exit_codes_rerun_line_and_reports(tmp_path, capsys):
    good = write(tmp_path, "good.hlsl", PASSING)
    bad = write(tmp_path, "bad.hlsl", PASSING.replace("-3.0]", "-2.0]"))
    assert main(["conform", good, "--no-progress"]) == 0
    out_dir = tmp_path / "report"
    assert main(["conform", good, bad, "--no-progress", "--seed", "5", "--report",
                 str(out_dir)]) == 1
    out = capsys.readouterr().out
    assert f"rerun: hlslc conform {bad} --executor numpy-float32 --seed 5" in out
    doc = json.loads((out_dir / "conformance.json").read_text())
    assert doc["schema"] == "hlslc-conform/1" and doc["seed"] == 5
    assert doc["summary"]["failing"] == 1
    statuses = {c["id"]: c["results"][0]["status"] for c in doc["cases"]}
    assert statuses == {"t/bad": "fail", "t/good": "pass"}
    assert "t/bad" in (out_dir / "index.html").read_text()


def test_rerun_line_repeats_the_options_that_changed_the_case(tmp_path, capsys):
    bad = write(tmp_path, "bad.hlsl", PASSING.replace("-3.0]", "-2.0]"))
    assert main(["conform", bad, "--no-progress", "--fp", "ieee", "--stable"]) == 1
    assert (f"rerun: hlslc conform {bad} --executor numpy-float32 --seed 0 --fp ieee --stable"
            in capsys.readouterr().out)


@pytest.mark.parametrize("argv", [["--shard", "3/2"], ["--shard", "x"], ["--executor", "vk"],
                                  ["-j", "0"]])
def test_bad_command_lines_exit_2(tmp_path, argv, capsys):
    assert main(["conform", write(tmp_path, "good.hlsl", PASSING), *argv]) == 2
    assert "hlslc: error:" in capsys.readouterr().err


def test_shards_cover_every_case_once(tmp_path, capsys):
    for i in range(7):
        write(tmp_path, f"c{i}.hlsl", PASSING)
    root = str(tmp_path / "conformance" / "cases")
    seen = []
    for k in (1, 2, 3):
        assert main(["conform", root, "--shard", f"{k}/3", "--list"]) == 0
        seen += [line.split()[0] for line in capsys.readouterr().out.splitlines()]
    assert sorted(seen) == [f"t/c{i}" for i in range(7)]


def test_keyword_selection(tmp_path, capsys):
    write(tmp_path, "pow_a.hlsl", PASSING)
    write(tmp_path, "exp_b.hlsl", PASSING.replace('// function', '// tags = ["pow"]\n// function'))
    write(tmp_path, "log_c.hlsl", PASSING)
    root = str(tmp_path / "conformance" / "cases")
    assert main(["conform", root, "-k", "pow", "--list"]) == 0
    assert [ln.split()[0] for ln in capsys.readouterr().out.splitlines()] == ["t/exp_b",
                                                                            "t/pow_a"]
    assert main(["conform", root, "-k", "not pow", "--list"]) == 0
    assert [ln.split()[0] for ln in capsys.readouterr().out.splitlines()] == ["t/log_c"]


# --- GL and the witness ----------------------------------------------------------------------

@pytest.mark.gl
def test_the_witness_runs_the_hlsl_through_glslang(tmp_path):
    text = PASSING.replace('// executors = ["numpy"]\n', "").replace(
        "float F(float x) { return x + 1.0f; }",
        "struct P { float a; int2 b; };\n"
        "float F(float x, P p, out int2 q) { q = p.b * 2; return x + p.a; }")
    text = text.replace("// [expect.values]\n// return = [2.0, 3.5, -3.0]\n",
                        '// [inputs."p.a"]\n// values = [1.0, 1.0, 1.0]\n'
                        '// [inputs."p.b"]\n// values = [[1, -2], [3, 4], [-5, 6]]\n'
                        "// [expect.values]\n// return = [2.0, 3.5, -3.0]\n"
                        "// q = [[2, -4], [6, 8], [-10, 12]]\n")
    case = load_case(write(tmp_path, "struct_in.hlsl", text))
    for executor in ("gl", "glslang"):
        r = run_case(case, executor)
        assert r.status == "pass", (executor, r.message, r.details)


@pytest.mark.gl
def test_a_packing_case_reads_back_every_member(tmp_path):
    text = ('// kind = "cbuffer"\n// description = "scalar after float3"\n'
            "cbuffer Trap { float3 a; float b; float2 c; float d[2]; };\n")
    case = load_case(write(tmp_path, "trap.hlsl", text))
    for executor in ("numpy-float32", "gl", "glslang"):
        r = run_case(case, executor)
        assert r.status == "pass", (executor, r.message, r.details)
        assert [v.output for v in r.verdicts] == ["a", "b", "c", "d"]
        assert all(v.rule == "bits" for v in r.verdicts)


def test_every_intrinsic_has_a_conformance_case():
    """Acceptance (issue 8): every row of the intrinsic table is called by some case of
    conformance/cases/intrinsics (in the HLSL, not the header)."""
    import glob
    import re

    from hlslc.ir.intrinsics import INTRINSICS

    root = os.path.join(os.path.dirname(__file__), "..", "conformance", "cases", "intrinsics")
    body = " ".join(line for f in glob.glob(os.path.join(root, "*.hlsl"))
                    for line in open(f, encoding="utf-8") if not line.startswith("//"))
    missing = sorted(n for n in INTRINSICS if not re.search(rf"\b{n}\s*\(", body))
    assert not missing, f"intrinsics without a conformance case: {missing}"


def test_processes_and_order_do_not_change_results(tmp_path, capsys):
    gen = PASSING.replace("// values = [1.0, 2.5, -4.0]", '// gen = "uniform"\n'
                          "// range = [-3.0, 3.0]").replace(
        "// [expect.values]\n// return = [2.0, 3.5, -3.0]\n",
        '// [expect]\n// agree = true\n')
    for i in range(3):
        write(tmp_path, f"g{i}.hlsl", gen)
    root = str(tmp_path / "conformance" / "cases")

    def report(jobs: str, name: str) -> list:
        assert main(["conform", root, "-j", jobs, "--no-progress", "--report",
                     str(tmp_path / name)]) == 0
        doc = json.loads((tmp_path / name / "conformance.json").read_text())
        for c in doc["cases"]:
            for r in c["results"]:
                r.pop("seconds")
        return doc["cases"]

    assert report("2", "j2") == report("1", "j1")
