"""`hlslc eval` (NumPy backend): NPZ in, NPZ out, errors as `hlslc: error:` with exit 1.

Expected values are written by hand from the tiny shaders' formulas; the timing line's format
is the contract's `eval: N lanes in X ms (Y ns/lane)`.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from hlslc.cli import main

SHADER = """
struct In { float3 p; float w; };
cbuffer cb { float gScale; float3 gOffset; };
float4 Shade(In i, float k) { return float4(i.p * gScale + gOffset, i.w * k); }
void Split(float4 v, out float3 rgb, inout float a) { rgb = v.rgb; a += v.a; }
"""


@pytest.fixture
def files(tmp_path):
    src = tmp_path / "s.hlsl"
    src.write_text(SHADER)
    n = 6
    p = np.arange(n * 3, dtype=np.float32).reshape(n, 3)
    np.savez(tmp_path / "in.npz", **{"i.p": p, "i.w": np.ones(n), "k": np.arange(n) * 2.0})
    np.savez(tmp_path / "u.npz", gScale=np.float32(2), gOffset=np.array([1.0, 0, -1]))
    return tmp_path, p


def test_eval_writes_outputs(files, capsys):
    d, p = files
    rc = main(["eval", str(d / "s.hlsl"), "-F", "Shade", "--inputs", str(d / "in.npz"),
               "--uniforms", str(d / "u.npz"), "-o", str(d / "out.npz")])
    assert rc == 0, capsys.readouterr().err
    out = np.load(d / "out.npz")
    assert list(out.keys()) == ["return"]
    np.testing.assert_array_equal(out["return"][:, :3], p * 2 + [1.0, 0, -1])
    np.testing.assert_array_equal(out["return"][:, 3], np.arange(6) * 2.0)
    assert out["return"].dtype == np.float32


def test_eval_out_and_inout_and_dtype(files, capsys):
    d, _ = files
    v = np.arange(8.0).reshape(2, 4)
    np.savez(d / "in2.npz", v=v, a=np.array([10.0, 20.0]))
    rc = main(["eval", str(d / "s.hlsl"), "-F", "Split", "--inputs", str(d / "in2.npz"),
               "-o", str(d / "o2.npz"), "--dtype", "float64", "--fp", "ieee"])
    assert rc == 0, capsys.readouterr().err
    out = np.load(d / "o2.npz")
    assert sorted(out.keys()) == ["a", "rgb"]
    np.testing.assert_array_equal(out["rgb"], v[:, :3])
    np.testing.assert_array_equal(out["a"], [13.0, 27.0])
    assert out["a"].dtype == np.float64


def test_eval_time_line(files, capsys):
    d, _ = files
    rc = main(["eval", str(d / "s.hlsl"), "-F", "Shade", "--inputs", str(d / "in.npz"),
               "-o", str(d / "o.npz"), "--time", "--repeat", "3"])
    err = capsys.readouterr().err
    assert rc == 0
    assert re.fullmatch(r"eval: 6 lanes in \d+\.\d{3} ms \(\d+\.\d ns/lane\)\n", err), err


def test_eval_refuses_to_overwrite(files, capsys):
    d, _ = files
    (d / "o.npz").write_bytes(b"keep")
    rc = main(["eval", str(d / "s.hlsl"), "-F", "Shade", "--inputs", str(d / "in.npz"),
               "-o", str(d / "o.npz")])
    assert rc == 1
    assert "exists (use --force" in capsys.readouterr().err
    assert (d / "o.npz").read_bytes() == b"keep"
    rc = main(["eval", str(d / "s.hlsl"), "-F", "Shade", "--inputs", str(d / "in.npz"),
               "-o", str(d / "in.npz"), "--force"])
    assert rc == 1
    assert "is the inputs file" in capsys.readouterr().err
    rc = main(["eval", str(d / "s.hlsl"), "-F", "Shade", "--inputs", str(d / "in.npz"),
               "-o", str(d / "o.npz"), "--force"])
    assert rc == 0


@pytest.mark.parametrize("content,message", [
    ({"i.p": np.zeros((3, 3)), "i.w": np.zeros(3)}, "missing input 'k' (float, shape (N,))"),
    ({"i.p": np.zeros((3, 2)), "i.w": np.zeros(3), "k": np.zeros(3)},
     "input 'i.p' (float3) has shape (3, 2), expected (3, 3)"),
    ({"i.p": np.zeros((3, 3)), "i.w": np.zeros(4), "k": np.zeros(3)}, "has 4 lanes"),
    ({"i.p": np.zeros((3, 3)), "i.w": np.zeros(3), "k": np.zeros(3), "x": np.zeros(3)},
     "unknown input 'x'"),
])
def test_bad_inputs_are_clean_errors(files, capsys, content, message):
    d, _ = files
    np.savez(d / "bad.npz", **content)
    rc = main(["eval", str(d / "s.hlsl"), "-F", "Shade", "--inputs", str(d / "bad.npz"),
               "-o", str(d / "o.npz")])
    err = capsys.readouterr().err
    assert rc == 1
    assert err.startswith("hlslc: error: ") and message in err, err


def test_bad_files_are_clean_errors(files, capsys):
    d, _ = files
    (d / "junk.npz").write_bytes(b"not a zip")
    for args, message in (
        (["--inputs", str(d / "junk.npz")], "cannot read inputs file"),
        (["--inputs", str(d / "nope.npz")], "no such file"),
        (["--inputs", str(d / "in.npz"), "--uniforms", str(d / "junk.npz")],
         "cannot read uniforms file"),
    ):
        rc = main(["eval", str(d / "s.hlsl"), "-F", "Shade", *args, "-o", str(d / "o.npz")])
        err = capsys.readouterr().err
        assert rc == 1 and message in err, err
    np.savez(d / "u_bad.npz", gNope=np.zeros(1))
    rc = main(["eval", str(d / "s.hlsl"), "-F", "Shade", "--inputs", str(d / "in.npz"),
               "--uniforms", str(d / "u_bad.npz"), "-o", str(d / "o.npz")])
    assert rc == 1 and "unknown uniform 'gNope'" in capsys.readouterr().err
    rc = main(["eval", str(d / "s.hlsl"), "-F", "Nope", "--inputs", str(d / "in.npz"),
               "-o", str(d / "o.npz")])
    assert rc == 1 and "no function named 'Nope'" in capsys.readouterr().err
    assert not (d / "o.npz").exists()


def test_compile_target_numpy_prints_module(tmp_path, capsys):
    src = tmp_path / "s.hlsl"
    src.write_text("float4 main(float4 c : COLOR) : SV_Target { return saturate(c); }")
    rc = main(["compile", str(src), "-E", "main", "-T", "ps_5_0", "--target", "numpy"])
    out = capsys.readouterr().out
    assert rc == 0
    assert "def f_main(g, m, v_c):" in out \
        and "rt.min(rt.max((v_c, (v_c := None))[0], kf_0p0), kf_1p0)" in out  # saturate,
    # legalized; v_c's last use is a move (hlslc.back.numpy_live)
