"""Hostile input (issue 2): every case runs the real command in a subprocess.

Each case must end with exit 1 and a `FILE:LINE:COL: error:` diagnostic, never a traceback,
within a time guard, and with the child's address space capped at 1 GiB (RLIMIT_AS), so a
runaway expansion or recursion shows up as a failure here instead of swapping the machine.
The guard is generous (the target is well under 1 s per run; shared CI machines are noisy):
run `pytest -s tests/test_hostile.py` to see the measured time of every case.
"""

from __future__ import annotations

import re
import resource
import subprocess
import sys
import time
from pathlib import Path

import pytest

CORPUS_ERRORS = Path(__file__).parent / "corpus" / "errors"
TIME_GUARD_S = 5.0
MEMORY_LIMIT = 1 << 30
ERROR_LINE = re.compile(r"^(?P<file>[^\s:][^:]*):(?P<line>\d+):(?P<col>\d+): error: ", re.M)
WARNING_LINE = re.compile(r"^[^\s:][^:]*:\d+:\d+: warning: ", re.M)
PS = ["-E", "main", "-T", "ps_5_0"]


def _limit_memory() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


def run_hlslc(args: list[str], cwd: Path) -> tuple[int, str, str, float]:
    """`hlslc compile ARGS --target ir` in a memory-capped child: (rc, stdout, stderr, secs)."""
    start = time.perf_counter()
    proc = subprocess.run(
        [sys.executable, "-m", "hlslc", "compile", *args, "--target", "ir"],
        cwd=cwd, capture_output=True, timeout=60, preexec_fn=_limit_memory,
    )
    seconds = time.perf_counter() - start
    out = proc.stdout.decode("utf-8", "replace")
    err = proc.stderr.decode("utf-8", "replace")
    print(f"\n[hostile] {' '.join(args)}: exit {proc.returncode} in {seconds * 1000:.0f} ms")
    return proc.returncode, out, err, seconds


def assert_rejected(
    rc: int, out: str, err: str, seconds: float, file: str | None = None
) -> re.Match:
    assert "Traceback" not in err and "internal error" not in err, err
    assert rc == 1, f"exit {rc}\n{err}"
    assert seconds < TIME_GUARD_S, f"took {seconds:.2f} s"
    match = ERROR_LINE.search(err)
    assert match, f"no FILE:LINE:COL error in:\n{err}"
    if file is not None:
        assert match["file"] == file, match.group(0)
    return match


def write(path: Path, text: str | bytes) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text, encoding="utf-8")
    return path


MAIN = "float4 main() : SV_Target\n{\n    return 1.0f;\n}\n"


# --- includes ----------------------------------------------------------------------------------


def test_include_cycle_names_the_cycle(tmp_path):
    write(tmp_path / "a.hlsl", '#include "b.hlsli"\n' + MAIN)
    write(tmp_path / "b.hlsli", '#include "c.hlsli"\n')
    write(tmp_path / "c.hlsli", '#include "b.hlsli"\n')
    rc, out, err, secs = run_hlslc(["a.hlsl", *PS], tmp_path)
    match = assert_rejected(rc, out, err, secs)
    first = err.splitlines()[0]
    assert "b.hlsli" in first and "c.hlsli" in first, first
    assert match["file"] in ("b.hlsli", "c.hlsli")


def test_include_self(tmp_path):
    write(tmp_path / "self.hlsl", '#include "self.hlsl"\n' + MAIN)
    rc, out, err, secs = run_hlslc(["self.hlsl", *PS], tmp_path)
    assert_rejected(rc, out, err, secs, "self.hlsl")
    assert "self.hlsl" in err.splitlines()[0]


SECRET = "TOPSECRET_7f3a9c"


def _outside_tree(tmp_path: Path) -> Path:
    write(tmp_path / "outside" / "secret.hlsli", f"static const float {SECRET} = 1.0f;\n")
    return write(tmp_path / "proj" / "main.hlsl", '#include "../outside/secret.hlsli"\n' + MAIN)


def test_include_outside_tree_refused_without_echo(tmp_path):
    main = _outside_tree(tmp_path)
    rc, out, err, secs = run_hlslc(["main.hlsl", *PS], main.parent)
    assert_rejected(rc, out, err, secs, "main.hlsl")
    assert "allow-any-include" in err
    assert SECRET not in err and SECRET not in out


def test_include_outside_tree_allowed_with_flag(tmp_path):
    main = _outside_tree(tmp_path)
    rc, out, err, secs = run_hlslc(["main.hlsl", *PS, "--allow-any-include"], main.parent)
    assert rc == 0, err
    assert SECRET in out  # the static const is part of the module now


def test_include_absolute_system_file_refused(tmp_path):
    write(tmp_path / "main.hlsl", '#include "/etc/passwd"\n' + MAIN)
    rc, out, err, secs = run_hlslc(["main.hlsl", *PS], tmp_path)
    assert_rejected(rc, out, err, secs, "main.hlsl")
    assert "root:" not in err and "root:" not in out


def test_include_dir_flag_allows_its_tree(tmp_path):
    write(tmp_path / "lib" / "util.hlsli", "float Half(float x) { return x * 0.5f; }\n")
    write(tmp_path / "src" / "main.hlsl",
          '#include "util.hlsli"\nfloat4 main() : SV_Target { return Half(1.0f); }\n')
    rc, out, err, _ = run_hlslc(["main.hlsl", *PS, "-I", str(tmp_path / "lib")], tmp_path / "src")
    assert rc == 0, err


# --- macros ------------------------------------------------------------------------------------


def test_exponential_macro_expansion_is_bounded(tmp_path):
    lines = ["#define A0 x x"] + [f"#define A{i} A{i - 1} A{i - 1}" for i in range(1, 41)]
    src = "\n".join(lines) + "\nfloat4 main() : SV_Target\n{\n    return A40;\n}\n"
    write(tmp_path / "boom.hlsl", src)
    rc, out, err, secs = run_hlslc(["boom.hlsl", *PS], tmp_path)
    match = assert_rejected(rc, out, err, secs, "boom.hlsl")
    assert match["line"] == "44", match.group(0)  # the line that uses A40


def test_self_referencing_object_macro(tmp_path):
    # C rules: X expands once to `X + 1` and the inner X stays a (here undeclared) name.
    write(tmp_path / "self.hlsl",
          "#define X X + 1\nfloat4 main() : SV_Target\n{\n    return X;\n}\n")
    rc, out, err, secs = run_hlslc(["self.hlsl", *PS], tmp_path)
    match = assert_rejected(rc, out, err, secs, "self.hlsl")
    assert match["line"] == "4"


def test_mutually_referencing_macros(tmp_path):
    write(tmp_path / "mutual.hlsl",
          "#define A B\n#define B A\nfloat4 main() : SV_Target\n{\n    return A;\n}\n")
    rc, out, err, secs = run_hlslc(["mutual.hlsl", *PS], tmp_path)
    match = assert_rejected(rc, out, err, secs, "mutual.hlsl")
    assert match["line"] == "5"


def test_self_referencing_function_macro(tmp_path):
    write(tmp_path / "fself.hlsl",
          "#define F(x) F(x) * F(x)\nfloat4 main() : SV_Target\n{\n    return F(F(1.0f));\n}\n")
    rc, out, err, secs = run_hlslc(["fself.hlsl", *PS], tmp_path)
    match = assert_rejected(rc, out, err, secs, "fself.hlsl")
    assert match["line"] == "4"


# --- deep nesting ------------------------------------------------------------------------------


def _refused_without_recursion_error(rc: int, out: str, err: str, secs: float, file: str):
    """Deep nesting is refused at a nesting limit, with a positioned diagnostic, and never
    reaches Python's recursion limit anywhere in the pipeline."""
    assert "RecursionError" not in err
    assert_rejected(rc, out, err, secs, file)
    assert "nesting" in err.splitlines()[0], err.splitlines()[0]


def test_5000_nested_parentheses(tmp_path):
    depth = 5000
    write(tmp_path / "parens.hlsl",
          "float4 main() : SV_Target\n{\n    float x = " + "(" * depth + "1.0f" + ")" * depth
          + ";\n    return x;\n}\n")
    _refused_without_recursion_error(*run_hlslc(["parens.hlsl", *PS], tmp_path), "parens.hlsl")


def test_5000_unclosed_parentheses(tmp_path):
    write(tmp_path / "open.hlsl",
          "float4 main() : SV_Target\n{\n    float x = " + "(" * 5000 + "1.0f;\n}\n")
    assert_rejected(*run_hlslc(["open.hlsl", *PS], tmp_path), "open.hlsl")


def test_5000_nested_blocks(tmp_path):
    depth = 5000
    write(tmp_path / "blocks.hlsl",
          "float4 main() : SV_Target\n{\n" + "{" * depth + "\n" + "}" * depth
          + "\n    return 1.0f;\n}\n")
    _refused_without_recursion_error(*run_hlslc(["blocks.hlsl", *PS], tmp_path), "blocks.hlsl")


def test_5000_nested_unary_minus(tmp_path):
    write(tmp_path / "neg.hlsl",
          "float4 main() : SV_Target\n{\n    return " + "- " * 5000 + "1.0f;\n}\n")
    _refused_without_recursion_error(*run_hlslc(["neg.hlsl", *PS], tmp_path), "neg.hlsl")


def test_5000_nested_ifs(tmp_path):
    write(tmp_path / "ifs.hlsl",
          "float4 main() : SV_Target\n{\n    float x = 0.0f;\n" + "if (x < 1.0f) " * 5000
          + "x = 1.0f;\n    return x;\n}\n")
    _refused_without_recursion_error(*run_hlslc(["ifs.hlsl", *PS], tmp_path), "ifs.hlsl")


# --- bytes and empty input ---------------------------------------------------------------------


def test_binary_input(tmp_path):
    write(tmp_path / "bin.hlsl", b"float4 main()\n\x00\x01\x02\xff\x00 : SV_Target {}\n")
    assert_rejected(*run_hlslc(["bin.hlsl", *PS], tmp_path), "bin.hlsl")


def test_random_binary_input(tmp_path):
    data = bytes((i * 7919 + 13) % 256 for i in range(4096))
    write(tmp_path / "noise.hlsl", data)
    assert_rejected(*run_hlslc(["noise.hlsl", *PS], tmp_path), "noise.hlsl")


def test_non_utf8_input(tmp_path):
    # Latin-1 in a comment (old D3D samples): read as Windows-1252, with a warning at its place
    # (issue 11; tests/test_bugs_issue11.py has the rest).
    write(tmp_path / "latin1.hlsl", "// caf\xe9\n".encode("latin-1") + MAIN.encode())
    rc, out, err, _ = run_hlslc(["latin1.hlsl", *PS], tmp_path)
    assert rc == 0 and "Traceback" not in err, err
    assert "latin1.hlsl:1:7: warning: file is not valid UTF-8 (byte 0xe9)" in err


def test_empty_file_missing_entry(tmp_path):
    write(tmp_path / "empty.hlsl", "")
    rc, out, err, secs = run_hlslc(["empty.hlsl", *PS], tmp_path)
    assert_rejected(rc, out, err, secs, "empty.hlsl")
    assert "main" in err


def test_empty_file_without_entry_compiles(tmp_path):
    write(tmp_path / "empty.hlsl", "")
    rc, out, err, _ = run_hlslc(["empty.hlsl"], tmp_path)
    assert rc == 0, err


# --- the corpus' malformed programs, under the same limits --------------------------------------

HOSTILE_CORPUS = [
    "missing_entry", "pp_error", "unterminated_comment", "unterminated_if", "undeclared_name",
    "intrinsic_arity", "swizzle_mixed", "swizzle_out_of_range", "swizzle_repeated_write",
    "struct_redefinition", "recursion", "recursion_mutual", "struct_to_float",
    "return_type_mismatch", "unknown_member",
]


@pytest.mark.parametrize("name", HOSTILE_CORPUS)
def test_corpus_error_under_limits(name):
    path = CORPUS_ERRORS / f"{name}.hlsl"
    rc, out, err, secs = run_hlslc([path.name, *PS], CORPUS_ERRORS)
    assert_rejected(rc, out, err, secs, path.name)
    assert out == ""


# --- accepted with a warning -------------------------------------------------------------------


def test_overflowing_float_literal_is_infinity_with_warning(tmp_path):
    write(tmp_path / "inf.hlsl", "float4 main() : SV_Target\n{\n    return 1e999;\n}\n")
    rc, out, err, secs = run_hlslc(["inf.hlsl", *PS], tmp_path)
    assert rc == 0, err
    assert secs < TIME_GUARD_S
    assert WARNING_LINE.search(err), err
    assert err.startswith("inf.hlsl:3:12: warning: "), err
    assert "inf" in out.lower()
