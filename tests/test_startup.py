"""`hlslc compile` start-up: which modules a whole process imports (never how long it takes:
speed is measured by `hlslc bench frontend`, into docs/performance.md).

`hlslc compile` to IR, GLSL or NumPy source must not import NumPy or moderngl: NumPy alone
costs 55-95 ms, three times everything else the command does.  Nor should it pay for the
standard library's heavy conveniences: `dataclasses` (which imports `inspect`, ~8 ms with it)
and `typing` (~3 ms).  hlslc's own value classes are `hlslc.record` records, and annotations
need no `typing` at run time (`TYPE_CHECKING = False`, then imports under `if TYPE_CHECKING:`).
Each test runs the real command in a fresh interpreter and names the module that imported a
forbidden one, so a failure says where to look.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

from hlslc.reference import shader_path

ROOT = Path(__file__).resolve().parent.parent

# The importing module of each top-level module first imported while the command ran.
_PROBE = r"""
import builtins, sys
watched = set(sys.argv[1].split(","))
first = {}
_import = builtins.__import__

def _watch(name, globals=None, locals=None, fromlist=(), level=0):
    top = name.partition(".")[0]
    if level == 0 and top in watched and top not in sys.modules and top not in first:
        first[top] = (globals or {}).get("__name__", "?")
    return _import(name, globals, locals, fromlist, level)

builtins.__import__ = _watch
from hlslc.cli import main
rc = main(sys.argv[2:])
print(repr((rc, {m: first.get(m, "?") for m in sorted(watched) if m in sys.modules})))
"""

_RUNTIME = ("numpy", "moderngl", "glcontext", "lark")
_HEAVY_STDLIB = ("dataclasses", "inspect", "typing")

_CASES = [(target, entry, profile) for target in ("ir", "glsl", "numpy")
          for entry, profile in (("PS", "ps_5_0"), ("VS", "vs_5_0"))]


def _imported(modules, args, tmp_path) -> dict[str, str]:
    out = subprocess.run([sys.executable, "-c", _PROBE, ",".join(modules), *args],
                         capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert out.returncode == 0, out.stderr
    rc, imported = ast.literal_eval(out.stdout.strip().splitlines()[-1])
    assert rc == 0, out.stderr
    return imported


def _compile_args(target, entry, profile, tmp_path) -> list[str]:
    return ["compile", str(shader_path("Default.hlsl")), "-E", entry, "-T", profile,
            "--target", target, "-o", str(tmp_path / f"out.{target}")]


@pytest.mark.parametrize(("target", "entry", "profile"), _CASES)
def test_compile_imports_neither_numpy_nor_moderngl(target, entry, profile, tmp_path):
    imported = _imported(_RUNTIME, _compile_args(target, entry, profile, tmp_path), tmp_path)
    assert imported == {}, f"hlslc compile --target {target} imported {imported} " \
                           "(module: first importer); import them where values are handled"
    assert (tmp_path / f"out.{target}").stat().st_size > 0


@pytest.mark.parametrize(("target", "entry", "profile"), _CASES)
def test_compile_skips_the_heavy_standard_library(target, entry, profile, tmp_path):
    imported = _imported(_HEAVY_STDLIB, _compile_args(target, entry, profile, tmp_path),
                         tmp_path)
    assert imported == {}, f"hlslc compile --target {target} imported {imported} " \
                           "(module: first importer): use hlslc.record and TYPE_CHECKING"


def test_the_probe_sees_an_import(tmp_path):
    # The probe itself must be able to fail: asking for a value's dtype does import NumPy,
    # and the probe names the module that did.
    code = _PROBE.replace("rc = main(sys.argv[2:])",
                          "import hlslc.layout as L\nL.data_mask\nimport hlslc.values as V\n"
                          "V.dtype_of(V.ScalarKind.FLOAT)\nrc = 0")
    out = subprocess.run([sys.executable, "-c", code, "numpy,dataclasses"], capture_output=True,
                         text=True, cwd=tmp_path, timeout=120)
    assert out.returncode == 0, out.stderr
    rc, imported = ast.literal_eval(out.stdout.strip().splitlines()[-1])
    assert imported == {"numpy": "hlslc.values"}


def test_layout_and_values_import_numpy_only_when_used(tmp_path):
    code = ("import sys\nimport hlslc.layout, hlslc.values\n"
            "print('numpy' in sys.modules)\n"
            "from hlslc.ir.types import scalar, ScalarKind\n"
            "from hlslc.layout import layout_type\n"
            "print(layout_type(scalar(ScalarKind.FLOAT), None).size, 'numpy' in sys.modules)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=tmp_path, timeout=120, check=True).stdout.split()
    assert out == ["False", "4", "False"]
