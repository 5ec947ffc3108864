"""`hlslc layout` end to end: HLSL file -> front end -> layout -> listing / JSON / warnings.

Needs the front end (`hlslc.compiler.compile_file`); expected numbers are the hand-worked
ones of test_layout.py (Luna's chapter 8 cbuffers) and DXC issue #1202.
"""

from __future__ import annotations

import json

import pytest

from hlslc.cli import main

LUNA = """\
struct Light
{
    float3 Strength;
    float FalloffStart;
    float3 Direction;
    float FalloffEnd;
    float3 Position;
    float SpotPower;
};

cbuffer cbPerObject : register(b0)
{
    float4x4 gWorld;
};

cbuffer cbMaterial : register(b1)
{
    float4 gDiffuseAlbedo;
    float3 gFresnelR0;
    float  gRoughness;
    float4x4 gMatTransform;
};

cbuffer cbPass : register(b2)
{
    float4x4 gView;
    float4x4 gInvView;
    float4x4 gProj;
    float4x4 gInvProj;
    float4x4 gViewProj;
    float4x4 gInvViewProj;
    float3 gEyePosW;
    float cbPerObjectPad1;
    float2 gRenderTargetSize;
    float2 gInvRenderTargetSize;
    float gNearZ;
    float gFarZ;
    float gTotalTime;
    float gDeltaTime;
    float4 gAmbientLight;
    Light gLights[16];
};

float4 PS(float4 p : SV_Position) : SV_Target { return gAmbientLight; }
"""


def run(tmp_path, capsys, text, *argv, name="t.hlsl"):
    path = tmp_path / name
    path.write_text(text)
    code = main(["layout", str(path), *argv])
    out, err = capsys.readouterr()
    return code, out, err, str(path)


def test_json_luna(tmp_path, capsys):
    code, out, err, _ = run(tmp_path, capsys, LUNA, "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert doc["version"] == 1
    cbs = {c["name"]: c for c in doc["cbuffers"]}
    assert [c["name"] for c in doc["cbuffers"]] == ["cbPerObject", "cbMaterial", "cbPass"]
    assert cbs["cbPerObject"]["members"][0] == {
        "name": "gWorld", "type": "float4x4", "offset": 0, "size": 64,
        "matrix": {"rows": 4, "cols": 4, "major": "column", "stride": 16}}
    assert [m["offset"] for m in cbs["cbMaterial"]["members"]] == [0, 16, 28, 32]
    p = cbs["cbPass"]
    assert (p["register"], p["size"], p["padded_size"]) == (2, 1216, 1216)
    lights = p["members"][-1]
    assert lights["offset"] == 448 and lights["size"] == 768
    assert lights["array"] == {"dims": [16], "stride": 48}
    assert [(m["name"], m["offset"]) for m in lights["members"]] == [
        ("Strength", 0), ("FalloffStart", 12), ("Direction", 16), ("FalloffEnd", 28),
        ("Position", 32), ("SpotPower", 44)]
    assert "warning" not in err  # Luna's cbuffers are std140-safe


def test_listing_and_diagram(tmp_path, capsys):
    src = "cbuffer CB : register(b3) { float3 a; int b[3]; float3 c; };\n"
    code, out, err, path = run(tmp_path, capsys, src, "--diagram")
    assert code == 0
    assert "// cbuffer CB : register(b3)" in out
    assert "int b[3];" in out and "// Offset:   16 Size:    36" in out
    assert "// Offset:   52 Size:    12" in out
    assert "// c3     B C C C" in out
    # the d3d/std140 difference is a warning at the member
    assert f"{path}:1:56: warning: cbuffer 'CB': 'c' is at byte 52 under d3d" in err


def test_std140_listing(tmp_path, capsys):
    src = "cbuffer CB { float3 a; int b[3]; float3 c; };\n"
    code, out, _, _ = run(tmp_path, capsys, src, "--layout", "std140", "--json")
    assert code == 0
    assert [m["offset"] for m in json.loads(out)["cbuffers"][0]["members"]] == [0, 16, 64]


def test_bad_packoffset_is_file_line_col_exit_1(tmp_path, capsys):
    src = ("cbuffer Overlap\n{\n    float4 o1 : packoffset(c0);\n"
           "    float2 o2 : packoffset(c0.z);\n};\n")
    code, _, err, path = run(tmp_path, capsys, src)
    assert code == 1
    assert f"{path}:4:12: error: packoffset of member 'o2'" in err


def test_mixed_packoffset_exit_1(tmp_path, capsys):
    src = "cbuffer Mix { float4 M1 : packoffset(c0); float M2; };\n"
    code, _, err, path = run(tmp_path, capsys, src)
    assert code == 1 and "cannot mix packoffset" in err and f"{path}:1:" in err


@pytest.mark.parametrize("src", [
    "cbuffer CB { Foo f; };\n",
    "struct S { Texture2D t; float x; };\ncbuffer CB { S s; };\n",
])
def test_bad_declarations_exit_1(tmp_path, capsys, src):
    code, _, err, path = run(tmp_path, capsys, src)
    assert code == 1 and err.startswith(f"{path}:") and ": error: " in err


def test_zpr_and_pragma_pack_matrix(tmp_path, capsys):
    src = "cbuffer CB { float2x3 m; float f; };\n"
    code, out, _, _ = run(tmp_path, capsys, src, "--json", "-Zpr")
    assert code == 0
    members = json.loads(out)["cbuffers"][0]["members"]
    assert members[0]["matrix"]["major"] == "row" and members[0]["size"] == 28
    assert members[1]["offset"] == 28


def test_errors_of_every_cbuffer_are_reported(tmp_path, capsys):
    src = ("cbuffer Mix { float4 M1 : packoffset(c0); float M2; };\n"
           "cbuffer Q { double d : packoffset(c2.y); };\n")
    code, _, err, path = run(tmp_path, capsys, src)
    assert code == 1
    assert f"{path}:1:49: error: cannot mix packoffset" in err
    assert f"{path}:2:20: error: member 'd' of type 'double' needs 8-byte alignment" in err


def test_reference_default_hlsl_packs_scene_values():
    # The reference library's Default.hlsl through the real front end, and the reference
    # scene's cbuffer dicts through the packer; offsets as worked out in test_layout.py.
    import os

    import numpy as np

    from hlslc.compiler import Options, compile_file
    from hlslc.layout import layout_module, pack_cbuffer, unpack_cbuffer
    from hlslc.reference.scene import reference_scene

    root = os.path.join(os.path.dirname(__file__), "..", "reference", "Default.hlsl")
    scene = reference_scene()
    module = compile_file(root, Options(defines=dict(scene.defines))).module
    lays = {b.name: b for b in layout_module(module)}
    assert (lays["cbPerObject"].size, lays["cbMaterial"].size, lays["cbPass"].size) == (
        64, 96, 1216)
    cb_pass = scene.cb_pass(total_time=1.5)
    data = pack_cbuffer(lays["cbPass"], cb_pass)
    # gView rows are stored as columns (column_major): register 0 holds gView[:, 0].
    view = np.asarray(cb_pass["gView"], dtype=np.float32)
    assert data[0:16] == view[:, 0].tobytes()
    assert data[424:428] == np.float32(1.5).tobytes()  # gTotalTime
    back = unpack_cbuffer(lays["cbPass"], data)
    assert np.allclose(back["gLights"][0]["Direction"], cb_pass["gLights"][0]["Direction"])


def test_pragma_pack_matrix(tmp_path, capsys):
    src2 = "#pragma pack_matrix(row_major)\ncbuffer CB { float2x3 m; float f; };\n"
    code, out, _, _ = run(tmp_path, capsys, src2, "--json", name="p.hlsl")
    assert code == 0 and json.loads(out)["cbuffers"][0]["members"][1]["offset"] == 28
