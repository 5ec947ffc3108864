"""The compile command's on-disk cache (hlslc/commands/compile_cache.py), through real
`python -m hlslc compile` processes with HLSLC_CACHE_DIR in a temporary folder.

A hit is told apart from a cold run by rewriting a stored entry's output: a process that
prints the rewritten text read the entry, one that prints the compiler's own output did not.
Each test changes one thing the key or the entry's check must see (an include's text, a -D,
the code, a torn entry) and expects the compiler's real output again.
"""

from __future__ import annotations

import marshal
import os
import subprocess
import sys
from pathlib import Path

import pytest

SHADER = """#include "inc.hlsli"
cbuffer cb : register(b0) { float4 tint; };
float4 PS(float4 p : SV_Position) : SV_Target { return tint * SCALE; }
"""
WARNS = """const float k = 2.0;
float4 PS(float4 p : SV_Position) : SV_Target { return p * k; }
"""


def _hlslc(tmp: Path, *args: str, env_extra: dict | None = None):
    env = {k: v for k, v in os.environ.items() if not k.startswith("HLSLC_CACHE")}
    env["HLSLC_CACHE_DIR"] = str(tmp / "cache")
    env.update(env_extra or {})
    return subprocess.run([sys.executable, "-m", "hlslc", "compile", *args], cwd=tmp, env=env,
                          capture_output=True, text=True, timeout=120)


def _entries(tmp: Path) -> list[Path]:
    folder = tmp / "cache" / "compile"
    return sorted(folder.glob("*.entry")) if folder.is_dir() else []


def _tamper(entry: Path, text: str | None = None, code=None) -> None:
    fmt, digest, old_code, old_text, warnings, sources = marshal.loads(entry.read_bytes())
    entry.write_bytes(marshal.dumps((fmt, digest, old_code if code is None else code,
                                     old_text if text is None else text, warnings, sources)))


@pytest.fixture
def shader(tmp_path: Path) -> Path:
    (tmp_path / "inc.hlsli").write_text("#define SCALE 2.0\n")
    path = tmp_path / "a.hlsl"
    path.write_text(SHADER)
    return path


ARGS = ("-E", "PS", "-T", "ps_5_0", "--target", "glsl")


def test_a_repeated_compile_reads_the_entry(tmp_path, shader):
    cold = _hlslc(tmp_path, "a.hlsl", *ARGS)
    assert cold.returncode == 0, cold.stderr
    assert "2.0" in cold.stdout
    [entry] = _entries(tmp_path)
    assert entry.stat().st_mode & 0o777 == 0o600
    assert (tmp_path / "cache" / "compile").stat().st_mode & 0o777 == 0o700
    again = _hlslc(tmp_path, "a.hlsl", *ARGS)
    assert (again.returncode, again.stdout, again.stderr) == (0, cold.stdout, cold.stderr)
    _tamper(entry, text="FROM THE CACHE\n")
    assert _hlslc(tmp_path, "a.hlsl", *ARGS).stdout == "FROM THE CACHE\n"
    # -o writes the cached text too, and the output path is not part of the key
    hit = _hlslc(tmp_path, "a.hlsl", *ARGS, "-o", "out.frag")
    assert hit.returncode == 0 and (tmp_path / "out.frag").read_text() == "FROM THE CACHE\n"


def test_warnings_are_replayed_exactly(tmp_path):
    (tmp_path / "w.hlsl").write_text(WARNS)
    cold = _hlslc(tmp_path, "w.hlsl", *ARGS)
    assert cold.returncode == 0 and "warning" in cold.stderr, cold.stderr
    [entry] = _entries(tmp_path)
    _tamper(entry, text="X\n")
    hit = _hlslc(tmp_path, "w.hlsl", *ARGS)
    assert (hit.stdout, hit.stderr) == ("X\n", cold.stderr)


def test_an_included_file_changing_is_a_miss(tmp_path, shader):
    _hlslc(tmp_path, "a.hlsl", *ARGS)
    [entry] = _entries(tmp_path)
    _tamper(entry, text="STALE\n")
    (tmp_path / "inc.hlsli").write_text("#define SCALE 3.0\n")
    out = _hlslc(tmp_path, "a.hlsl", *ARGS)
    assert out.returncode == 0 and "3.0" in out.stdout and "STALE" not in out.stdout
    assert len(_entries(tmp_path)) == 2


def test_options_and_environment_are_keyed(tmp_path, shader):
    _hlslc(tmp_path, "a.hlsl", *ARGS)
    [entry] = _entries(tmp_path)
    _tamper(entry, text="STALE\n")
    for extra, env in ((("-D", "X=1"), None), ((), {"HLSLC_SOMETHING_NEW": "1"})):
        out = _hlslc(tmp_path, "a.hlsl", *ARGS, *extra, env_extra=env)
        assert out.returncode == 0, out.stderr
        assert "STALE" not in out.stdout, extra


def test_changed_code_is_a_miss(tmp_path, shader):
    _hlslc(tmp_path, "a.hlsl", *ARGS)
    [entry] = _entries(tmp_path)
    code = marshal.loads(entry.read_bytes())[2]
    assert any(path.endswith(os.path.join("front", "lower.py")) for path, _ in code)
    (path, (size, mtime)), *rest = code
    _tamper(entry, text="STALE\n", code=((path, (size + 1, mtime)), *rest))
    out = _hlslc(tmp_path, "a.hlsl", *ARGS)
    assert out.returncode == 0 and "STALE" not in out.stdout


def test_a_torn_entry_is_a_miss_and_is_rewritten(tmp_path, shader):
    cold = _hlslc(tmp_path, "a.hlsl", *ARGS)
    [entry] = _entries(tmp_path)
    data = entry.read_bytes()
    entry.write_bytes(data[: len(data) // 2])
    out = _hlslc(tmp_path, "a.hlsl", *ARGS)
    assert (out.returncode, out.stdout) == (0, cold.stdout)
    assert entry.read_bytes() == data


def test_off_switches_and_errors_store_nothing(tmp_path, shader):
    assert _hlslc(tmp_path, "a.hlsl", *ARGS, "--no-cache").returncode == 0
    assert _hlslc(tmp_path, "a.hlsl", *ARGS, env_extra={"HLSLC_CACHE": "0"}).returncode == 0
    assert _entries(tmp_path) == []
    (tmp_path / "bad.hlsl").write_text("float4 PS() : SV_Target { return undefined_name; }\n")
    for _ in range(2):  # an error is never served from the cache
        bad = _hlslc(tmp_path, "bad.hlsl", *ARGS)
        assert bad.returncode == 1 and "bad.hlsl:1:" in bad.stderr
    assert _entries(tmp_path) == []


def test_a_folder_others_can_write_is_not_used(tmp_path, shader):
    folder = tmp_path / "cache" / "compile"
    folder.mkdir(parents=True)
    folder.chmod(0o777)
    out = _hlslc(tmp_path, "a.hlsl", *ARGS)
    assert out.returncode == 0 and "2.0" in out.stdout
    assert _entries(tmp_path) == []


def test_in_process_main_never_uses_the_cache(tmp_path, shader, monkeypatch):
    from hlslc.cli import main

    monkeypatch.setenv("HLSLC_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.chdir(tmp_path)
    assert main(["compile", "a.hlsl", *ARGS, "-o", "x.frag"]) == 0
    assert _entries(tmp_path) == []


def test_the_oldest_entries_are_pruned(tmp_path, monkeypatch):
    from hlslc.commands import compile_cache

    monkeypatch.setenv("HLSLC_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setattr(compile_cache, "MAX_ENTRIES", 8)
    for i in range(9):
        compile_cache.store(f"{i:064x}", f"text {i}", "", ())
        entry = tmp_path / "cache" / "compile" / f"{i:064x}.entry"
        if entry.exists():
            os.utime(entry, ns=(i * 10**9, i * 10**9))
    names = sorted(p.name for p in _entries(tmp_path))
    assert len(names) == 6 and names[0].startswith(f"{3:064x}")
    assert compile_cache.load(f"{8:064x}")[0] == "text 8"
    assert compile_cache.clear() == 6
