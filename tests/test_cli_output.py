"""`hlslc compile -o` never overwrites a file the compilation read (the source or an
include): the user's shader is never lost to a slip of the command line."""

from __future__ import annotations

import subprocess
import sys

SOURCE = '#include "common.hlsli"\nfloat4 main() : SV_Target { return VALUE; }\n'
INCLUDE = "#define VALUE 0.5\n"


def _compile(cwd, *args):
    return subprocess.run([sys.executable, "-m", "hlslc", "compile", "shader.hlsl", "-E", "main",
                           "-T", "ps_5_0", *args], cwd=cwd, capture_output=True, text=True)


def _tree(tmp_path):
    (tmp_path / "shader.hlsl").write_text(SOURCE)
    (tmp_path / "common.hlsli").write_text(INCLUDE)


def test_output_over_the_source_is_refused(tmp_path):
    _tree(tmp_path)
    res = _compile(tmp_path, "-o", "shader.hlsl")
    assert res.returncode == 2
    assert "refusing to overwrite the input file 'shader.hlsl'" in res.stderr
    assert (tmp_path / "shader.hlsl").read_text() == SOURCE


def test_output_over_an_include_is_refused(tmp_path):
    _tree(tmp_path)
    res = _compile(tmp_path, "-o", "./common.hlsli")
    assert res.returncode == 2
    assert (tmp_path / "common.hlsli").read_text() == INCLUDE


def test_output_elsewhere_is_written(tmp_path):
    _tree(tmp_path)
    res = _compile(tmp_path, "-o", "shader.ir")
    assert res.returncode == 0, res.stderr
    assert "0.5" in (tmp_path / "shader.ir").read_text()
