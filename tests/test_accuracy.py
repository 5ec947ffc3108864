"""The accuracy/time study (hlslc/bench/accuracy.py) and `hlslc accuracy`.

The error measures are checked on hand-made values whose ULP and 8-bit answers are worked out
here; the frontier and the recommendation on synthetic results; the study itself (marked gl:
it rasterizes the G-buffer on GL) on a small image, against facts that hold whatever the
timings: float64 is within 1 ULP of the float64 reference, Schlick is not the exact model,
coarser per-vertex lighting errs more, and the reference agrees with the hand-written oracle.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from hlslc.bench import REPO_ROOT
from hlslc.bench import accuracy as A

SCENE = os.path.join(REPO_ROOT, "reference", "scenes", "local_lights.toml")
SHADER = os.path.join(REPO_ROOT, "reference", "Default.hlsl")


def test_error_measures_on_worked_values():
    ulp1 = 2.0 ** -23  # float32 spacing at 1.0
    ref = np.array([[1.0, 0.5, 0.0], [0.25, 0.25, 0.25], [0.5, 0.5, 0.5]])
    got = ref.copy()
    got[0, 0] += 3 * ulp1  # 3 ULP
    got[1, 2] = 0.25 + 2.0 ** -26  # 1 ULP at 0.25 (spacing 2^-25): half of one
    got[2, 1] = 0.5 + 1.0 / 255.0  # rint(127.5) = 128 -> rint(128.5) = 128 (ties to even)
    e = A.errors(got, ref)
    per = e["per_pixel"]
    assert per[0] == pytest.approx(3.0) and per[1] == pytest.approx(0.5)
    assert per[2] == pytest.approx((1.0 / 255.0) / 2.0 ** -24)
    assert e["max_ulp"] == per.max() and e["median_ulp"] == pytest.approx(3.0)
    assert e["max_rel"] == pytest.approx((1.0 / 255.0) / 0.5)
    assert e["max_abs8"] == pytest.approx(1.0 / 255.0)
    # 0.5 -> 127.5 -> 128; 0.5 + 1/255 -> 128.5 -> 128: no step, nothing changes
    assert e["max_steps8"] == 0 and e["changed8"] == 0.0
    got[2, 1] = 0.5 + 1.5 / 255.0  # -> 129: one step on one pixel of three
    e = A.errors(got, ref)
    assert e["max_steps8"] == 1 and e["changed8"] == pytest.approx(1 / 3)


def test_nan_is_an_infinite_error():
    ref = np.array([[0.5, 0.5, 0.5]])
    e = A.errors(np.array([[np.nan, 0.5, 0.5]]), ref)
    assert e["max_ulp"] == np.inf and e["p999_ulp"] == np.inf and e["max_rel"] == np.inf


def _result(label, family, ns, p999, mx=None, rel=1.0, abs8=1.0):
    backend = "numpy" if family == "numpy" else "gl"
    return A.Result(A.Config(label, backend), 10, ns_per_pixel=ns, p999_ulp=p999,
                    max_ulp=p999 if mx is None else mx, max_rel=rel, max_abs8=abs8)


def test_frontier_and_recommendation():
    rs = [_result("slow exact", "numpy", 100.0, 0.4, rel=1e-8, abs8=0.0),
          _result("fast rough", "numpy", 10.0, 1e4, rel=1e-3, abs8=2e-3),
          _result("dominated", "numpy", 50.0, 2e4, rel=1e-2, abs8=1e-2),
          _result("mid", "numpy", 30.0, 20.0, rel=5e-6, abs8=1e-5),
          _result("gl", "gl", 5.0, 30.0, rel=8e-6, abs8=1e-5)]
    A.mark_frontier(rs)
    # one frontier over both backends: gl (5 ns, 30 ULP) beats fast rough on both counts
    assert [r.config.label for r in rs if r.frontier] == ["slow exact", "mid", "gl"]
    rec = {(b, f): (r.config.label if r else None) for b, f, r in A.recommend(rs)}
    assert rec[("1 ULP", "numpy")] == "slow exact"
    assert rec[("1 ULP", "gl")] is None
    assert rec[("1e-4 relative", "numpy")] == "mid"
    assert rec[("1/255 per channel", "numpy")] == "fast rough"
    assert rec[("1/255 per channel", "gl")] == "gl"


def test_a_tie_within_noise_goes_to_the_more_accurate():
    rs = [_result("exact", "gl", 105.0, 1.0, rel=1e-6, abs8=1e-6),
          _result("rough", "gl", 100.0, 1e3, rel=1e-6, abs8=1e-6),
          _result("rougher but much faster", "gl", 50.0, 1e4, rel=1e-2, abs8=1e-2)]
    rec = {b: r.config.label for b, f, r in A.recommend(rs) if f == "gl"}
    assert rec["1e-4 relative"] == "exact"  # 5% slower: inside the noise
    assert rec["1/255 per channel"] == "exact"


def test_tessellation_scales_the_meshes():
    coarse, base = A.tessellated(SCENE, 0.5), A.tessellated(SCENE, 1.0)
    tri = [len(o.mesh.indices) for o in coarse.objects]
    full = [len(o.mesh.indices) for o in base.objects]
    assert sum(tri) < sum(full)


def test_configurations_cover_the_knobs():
    labels = [c.label for c in A.configurations()]
    for want in ("np f64", "np f32", "np f16", "np f32 ieee", "gl f32", "np f32 stable",
                 "np f32 schlick", "np f32 generic", "np f32 gbuf16", "gl f32 mediump",
                 "np f32 fast=pow", "gl f32 fast=halfvec", "gl render per-vertex x0.25"):
        assert want in labels
    assert len(set(labels)) == len(labels)


@pytest.mark.gl
def test_study_on_a_small_image():
    configs = [A.Config("np f64", "numpy", "float64"), A.Config("np f32", "numpy"),
               A.Config("np f32 schlick", "numpy", exact=False),
               A.Config("gl f32", "gl"), A.Config("gl f32 mediump", "gl", mediump=True),
               A.Config("pv x0.25", "gl-render", per_vertex=True, tess=0.25),
               A.Config("pv x1", "gl-render", per_vertex=True, tess=1.0),
               A.Config("pp x1", "gl-render", tess=1.0)]
    s = A.study(SHADER, SCENE, (64, 48), configs=configs, repeat=1, progress=False,
                oracle=True)
    by = {r.config.label: r for r in s.results}
    assert s.pixels > 500 and all(r.ns_per_pixel for r in s.results)
    assert s.oracle_diff < 1e-12  # the reference against reference/oracles.py
    assert by["np f64"].max_ulp <= 1.0
    assert 1.0 < by["np f32"].max_ulp < 1e3 and by["np f32"].max_steps8 <= 1
    assert by["np f32 schlick"].max_ulp > 1e4  # Schlick is not the exact model
    assert by["pv x0.25"].p999_ulp > by["pv x1"].p999_ulp > by["pp x1"].p999_ulp
    # llvmpipe ignores precision qualifiers: mediump computes exactly what highp does
    assert by["gl f32 mediump"].max_ulp == by["gl f32"].max_ulp
    data = A.to_json(s)
    assert json.loads(json.dumps(data, default=float))["results"][0]["config"]["dtype"] == \
        "float64"
    md = A.markdown(s, {}, REPO_ROOT)
    assert "| pv x0.25 |" in md and "matplotlib is not installed" in md


def hlslc(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "hlslc", *args], capture_output=True,
                          text=True, cwd=cwd)


def test_command_usage_errors(tmp_path):
    r = hlslc("accuracy", SHADER, "--size", "big")
    assert r.returncode == 2 and "--size must be WxH" in r.stderr
    (tmp_path / "accuracy.json").write_text("{}")
    r = hlslc("accuracy", SHADER, "-o", str(tmp_path))
    assert r.returncode == 2 and "pass --force to replace" in r.stderr
    assert (tmp_path / "accuracy.json").read_text() == "{}"
    bad = tmp_path / "bad.hlsl"
    bad.write_text("float4 PS(float4 p : POSITION) : SV_Target\n{\n    return q;\n}\n")
    r = hlslc("accuracy", str(bad), "-o", str(tmp_path / "out"))
    assert r.returncode == 1 and f"{bad}:3:12: error:" in r.stderr
    assert "Traceback" not in r.stderr


@pytest.mark.gl
def test_command_end_to_end(tmp_path):
    out = tmp_path / "acc"
    r = hlslc("accuracy", SHADER, "--size", "32x24", "--repeat", "1", "-o", str(out),
              "--no-progress")
    assert r.returncode == 0, r.stderr
    data = json.loads((out / "accuracy.json").read_text())
    labels = {row["config"]["label"] for row in data["results"]}
    assert {"np f64", "gl f32", "np f32 fast=pow", "gl render per-vertex x2"} <= labels
    assert "| 1 ULP |" in (out / "accuracy.md").read_text()
    # matplotlib is a test extra, so the plot and the frontier heatmaps must be there
    assert (out / "accuracy_frontier.png").stat().st_size > 1000
    assert len(list(out.glob("accuracy_*.png"))) >= 2
