"""`--lenient-unreachable`: FXC's acceptance of errors in functions the entry point never
reaches, as an explicit opt-in (hlslc/front/functions.py `demote_unreachable`).  By default
hlslc rejects such a file, as DXC and glslang do (glslangValidator is run on the same HLSL
here as the witness of that default); with the flag the errors become warnings that name the
unreachable function, and the output is what the entry reaches.
"""

from __future__ import annotations

import subprocess

import pytest
from lang_kit import module

from hlslc.cli import main as hlslc_main
from hlslc.compiler import Options, compile_source
from hlslc.diagnostics import CompileError

SRC = """\
float3 Unused(float3 n) {
    float3 r = 0;
    for (int i = 0; i < NUM_DIR_LIGHTS; ++i) r += n;   // never defined: FXC accepts
    return r;
}
float Helper(float x) { return x * 2; }
float4 PS(float4 p : SV_Position) : SV_Target { return Helper(p.x); }
"""


def _lenient(src: str, entry: str = "PS"):
    return compile_source(src, "u.hlsl", Options(entry=entry, profile="ps_5_0",
                                                 lenient_unreachable=True))


def test_default_rejects_like_dxc_and_glslang(need_tool, tmp_path):
    with pytest.raises(CompileError) as e:
        module(SRC, "PS", "ps_5_0")
    assert "lang.hlsl:3:25: error: use of undeclared identifier 'NUM_DIR_LIGHTS'" in str(e.value)
    path = tmp_path / "u.hlsl"
    path.write_text(SRC)
    witness = subprocess.run([need_tool("glslangValidator"), "-D", "-V", "-e", "PS", "-S",
                              "frag", str(path), "-o", str(tmp_path / "u.spv")],
                             capture_output=True, text=True)
    assert witness.returncode != 0 and "NUM_DIR_LIGHTS" in witness.stdout


def test_lenient_demotes_errors_of_unreachable_functions_to_warnings():
    c = _lenient(SRC)
    warnings = [d for d in c.diagnostics.items if d.severity == "warning"]
    assert [w.message for w in warnings] == [
        "use of undeclared identifier 'NUM_DIR_LIGHTS' [ignored: 'Unused' is not reachable "
        "from entry point 'PS'; --lenient-unreachable]"]
    assert (warnings[0].span.line, warnings[0].span.col) == (3, 25)
    assert [f.sig.name for f in c.module.functions] == ["Helper", "PS"]


def test_lenient_keeps_errors_the_entry_reaches():
    src = SRC.replace("return Helper(p.x);", "return Helper(p.x) + Unused(p.xyz).x;")
    with pytest.raises(CompileError) as e:
        _lenient(src)
    assert "error: use of undeclared identifier 'NUM_DIR_LIGHTS'" in str(e.value)
    # ... and errors outside function bodies, whatever reaches them.
    with pytest.raises(CompileError) as e:
        _lenient(SRC + "static const float k = NOPE;\n")
    assert "error: use of undeclared identifier 'NOPE'" in str(e.value)


def test_lenient_reaches_through_calls():
    src = SRC.replace("float Helper(float x) { return x * 2; }",
                      "float Helper(float x) { return x * 2 + Bad(); }\n"
                      "float Bad() { return MISSING; }")
    src = src.replace("float Helper", "float Bad();\nfloat Helper", 1)
    with pytest.raises(CompileError) as e:
        _lenient(src)
    assert "use of undeclared identifier 'MISSING'" in str(e.value)


def test_cli_flag_compiles_to_valid_glsl(need_tool, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "u.hlsl").write_text(SRC)
    assert hlslc_main(["compile", "u.hlsl", "-E", "PS", "-T", "ps_5_0", "--target", "glsl",
                       "-o", "u.frag"]) == 1
    assert "u.hlsl:3:25: error: use of undeclared identifier" in capsys.readouterr().err
    assert hlslc_main(["compile", "u.hlsl", "-E", "PS", "-T", "ps_5_0", "--target", "glsl",
                       "--lenient-unreachable", "-o", "u.frag"]) == 0
    err = capsys.readouterr().err
    assert "u.hlsl:3:25: warning: use of undeclared identifier 'NUM_DIR_LIGHTS' [ignored" in err
    ok = subprocess.run([need_tool("glslangValidator"), str(tmp_path / "u.frag")],
                        capture_output=True, text=True)
    assert ok.returncode == 0, ok.stdout
