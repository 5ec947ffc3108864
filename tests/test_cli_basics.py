"""The `hlslc` command line: exit codes, output destinations, `python -m hlslc`, `--version`.

Exit codes (design.md): 0 success (warnings allowed), 1 errors in the input, 2 a bad command
line.  Exit 3 (internal error) has no input that triggers it on purpose, so it is not tested
here.  Everything runs the real command in a subprocess.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

import hlslc

GOOD = "float4 main() : SV_Target\n{\n    return float4(1.0f, 0.5f, 0.25f, 1.0f);\n}\n"
BAD = "float4 main() : SV_Target\n{\n    return undefinedName;\n}\n"
PS = ["-E", "main", "-T", "ps_5_0"]


def _script() -> str:
    """The installed console script next to this interpreter (a venv's bin/)."""
    path = Path(sys.executable).parent / "hlslc"
    if not path.exists():
        pytest.fail(f"console script not installed at {path}")
    return str(path)


def run(args: list[str], cwd: Path, module: bool = False) -> subprocess.CompletedProcess:
    cmd = [sys.executable, "-m", "hlslc"] if module else [_script()]
    return subprocess.run(cmd + args, cwd=cwd, capture_output=True, text=True, timeout=60)


@pytest.fixture
def shaders(tmp_path: Path) -> Path:
    (tmp_path / "good.hlsl").write_text(GOOD, encoding="utf-8")
    (tmp_path / "bad.hlsl").write_text(BAD, encoding="utf-8")
    return tmp_path


def test_success_exits_0_and_prints_ir_on_stdout(shaders):
    proc = run(["compile", "good.hlsl", *PS, "--target", "ir"], shaders)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip()
    assert "main" in proc.stdout
    assert proc.stderr == ""


def test_target_ir_is_the_default(shaders):
    explicit = run(["compile", "good.hlsl", *PS, "--target", "ir"], shaders)
    default = run(["compile", "good.hlsl", *PS], shaders)
    assert default.returncode == 0 and default.stdout == explicit.stdout


def test_input_error_exits_1_with_positioned_diagnostic(shaders):
    proc = run(["compile", "bad.hlsl", *PS], shaders)
    assert proc.returncode == 1
    assert proc.stdout == ""
    assert proc.stderr.startswith("bad.hlsl:3:12: error: "), proc.stderr
    assert "    return undefinedName;\n           ^" in proc.stderr
    assert "Traceback" not in proc.stderr


def test_missing_input_file_exits_1(shaders):
    proc = run(["compile", "nope.hlsl", *PS], shaders)
    assert proc.returncode == 1
    assert "nope.hlsl" in proc.stderr and "Traceback" not in proc.stderr


@pytest.mark.parametrize("args", [
    ["compile", "good.hlsl", "--no-such-flag"],
    ["compile", "good.hlsl", "-E", "main", "-T", "xs_9_9"],
    ["compile", "good.hlsl", "-E", "main", "-T", "ps_3_0"],  # D3D9's model: not accepted
    ["compile"],
    [],
    ["frobnicate", "good.hlsl"],
    ["compile", "good.hlsl", "-E", "main"],
    ["compile", "good.hlsl", "-T", "ps_5_0"],
    ["compile", "good.hlsl", *PS, "-D", "1BAD=2"],
    ["compile", "good.hlsl", *PS, "--target", "spirv"],
], ids=["unknown-flag", "bad-profile", "old-profile", "missing-file-arg", "no-command",
        "unknown-command", "E-without-T", "T-without-E", "bad-define", "unknown-target"])
def test_bad_command_line_exits_2(shaders, args):
    proc = run(args, shaders)
    assert proc.returncode == 2, (proc.returncode, proc.stderr)
    assert proc.stdout == ""
    assert proc.stderr.strip() and "Traceback" not in proc.stderr


def test_bad_profile_message_names_it(shaders):
    proc = run(["compile", "good.hlsl", "-E", "main", "-T", "xs_9_9"], shaders)
    assert proc.returncode == 2 and "xs_9_9" in proc.stderr


@pytest.mark.parametrize("profile", ["ps_4_0", "ps_4_1", "ps_5_0", "ps_5_1", "ps_6_0", "ps_6_6"])
def test_accepted_profiles(shaders, profile):
    proc = run(["compile", "good.hlsl", "-E", "main", "-T", profile], shaders)
    assert proc.returncode == 0, proc.stderr


def test_python_dash_m_is_the_same_command(shaders):
    for args in (["compile", "good.hlsl", *PS], ["compile", "bad.hlsl", *PS], ["--version"],
                 ["compile", "good.hlsl", "-T", "xs_9_9", "-E", "main"]):
        script = run(args, shaders)
        module = run(args, shaders, module=True)
        assert (script.returncode, script.stdout, script.stderr) == (
            module.returncode, module.stdout, module.stderr), args


def test_dash_o_writes_the_file_and_nothing_to_stdout(shaders):
    reference = run(["compile", "good.hlsl", *PS], shaders)
    proc = run(["compile", "good.hlsl", *PS, "-o", "out.ir"], shaders)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == ""
    assert (shaders / "out.ir").read_text(encoding="utf-8") == reference.stdout


def test_dash_o_dash_is_stdout(shaders):
    reference = run(["compile", "good.hlsl", *PS], shaders)
    proc = run(["compile", "good.hlsl", *PS, "-o", "-"], shaders)
    assert proc.returncode == 0 and proc.stdout == reference.stdout


def test_dash_o_not_written_on_error(shaders):
    proc = run(["compile", "bad.hlsl", *PS, "-o", "out.ir"], shaders)
    assert proc.returncode == 1
    assert not (shaders / "out.ir").exists()


def test_defines_reach_the_preprocessor(shaders):
    (shaders / "def.hlsl").write_text(
        "float4 main() : SV_Target\n{\n#if VALUE == 7 && defined(FLAG)\n    return 1.0f;\n"
        "#else\n    return undefinedName;\n#endif\n}\n", encoding="utf-8")
    assert run(["compile", "def.hlsl", *PS], shaders).returncode == 1
    ok = run(["compile", "def.hlsl", *PS, "-D", "VALUE=7", "-D", "FLAG"], shaders)
    assert ok.returncode == 0, ok.stderr


def test_version():
    proc = subprocess.run([_script(), "--version"], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0
    assert proc.stdout.strip() == f"hlslc {hlslc.__version__}"


def test_help_exits_0():
    proc = subprocess.run([_script(), "--help"], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0 and "compile" in proc.stdout
