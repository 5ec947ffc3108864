"""What an install of hlslc holds, and how code names the files it ships.

The wheel must not install a generic top-level package (`reference`, `conformance`): the
repository's top-level reference/ is installed as `hlslc.reference` and conformance/cases/ as
`hlslc/conformance/cases` (setup.py).  These tests run setuptools' own `build_py` -- the step
that lays out a wheel's files -- on a copy of the sources, and check that every import of the
reference library and every case oracle uses the installed name.
"""

from __future__ import annotations

import ast
import os
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

import hlslc

ROOT = Path(__file__).resolve().parent.parent
_SOURCES = ("hlslc", "reference", "conformance")


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> Path:
    """The files a wheel of this checkout would hold (setup.py build_py on a copy, so the
    checkout gets no build/ or egg-info folders)."""
    tmp = tmp_path_factory.mktemp("wheel")
    src = tmp / "src"
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info")
    for name in _SOURCES:
        if (ROOT / name).is_dir():
            shutil.copytree(ROOT / name, src / name, ignore=ignore)
    for name in ("setup.py", "pyproject.toml", "README.md"):
        shutil.copy2(ROOT / name, src / name)
    out = tmp / "lib"
    done = subprocess.run([sys.executable, "setup.py", "-q", "build_py", "-d", str(out)],
                          cwd=src, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return out


def test_the_wheel_has_only_hlslc_at_the_top(built):
    assert sorted(p.name for p in built.iterdir()) == ["hlslc"]


def test_the_wheel_holds_the_reference_library_and_the_cases(built):
    ref = built / "hlslc" / "reference"
    for name in ("__init__.py", "oracles.py", "scene.py", "Default.hlsl", "LightingUtil.hlsl",
                 "Common.hlsli"):
        assert (ref / name).is_file(), name
    shipped = sorted(p.relative_to(ref).as_posix() for p in ref.rglob("*.toml"))
    assert shipped == sorted(p.relative_to(ROOT / "reference").as_posix()
                             for p in (ROOT / "reference").rglob("*.toml"))
    cases = ROOT / "conformance" / "cases"
    if cases.is_dir():
        want = sorted(p.relative_to(cases).as_posix() for p in cases.rglob("*")
                      if p.is_file() and p.suffix in (".hlsl", ".hlsli", ".py", ".toml")
                      and "__pycache__" not in p.parts)
        got_root = built / "hlslc" / "conformance" / "cases"
        got = sorted(p.relative_to(got_root).as_posix() for p in got_root.rglob("*")
                     if p.is_file())
        assert got == want


def test_the_wheel_holds_every_hlslc_package(built):
    def packages(root: Path) -> set[str]:
        return {p.parent.relative_to(root).as_posix() for p in root.rglob("__init__.py")
                if "__pycache__" not in p.parts}

    source = packages(ROOT / "hlslc")
    assert len(source) > 5
    assert source <= packages(built / "hlslc")  # setup.py's find_packages forgets none
    assert (built / "hlslc" / "front" / "grammar.lark").is_file()
    assert (built / "hlslc" / "front" / "_tables.py").is_file()


def test_relative_paths_from_cases_to_the_library_survive_installation(built):
    # A case names its shader relative to itself (`../../../reference/X.hlsl`); the install
    # keeps conformance/cases and reference side by side under hlslc, as the repository does.
    cases = ROOT / "conformance" / "cases"
    checked = 0
    for case in cases.rglob("*.hlsl"):
        rel = _header(case).get("source")
        if rel:
            assert (case.parent / rel).is_file(), (case, rel)
            installed = built / "hlslc" / "conformance" / "cases" / case.relative_to(cases)
            assert (installed.parent / rel).is_file(), (installed, rel)
            checked += 1
    assert checked or not cases.is_dir() or not any(cases.rglob("*.hlsl"))


def _header(case: Path) -> dict:
    """A case file's TOML header: its leading `//` comment block (docs/conformance.md)."""
    lines = []
    for line in case.read_text("utf-8").splitlines():
        if not line.startswith("//"):
            break
        lines.append(line[2:].removeprefix(" "))
    return tomllib.loads("\n".join(lines))


def _python_files():
    for top in ("hlslc", "tests", "reference", "conformance"):
        yield from (p for p in (ROOT / top).rglob("*.py") if "__pycache__" not in p.parts)


def test_code_imports_the_reference_library_by_its_installed_name():
    bad = []
    for path in _python_files():
        tree = ast.parse(path.read_text("utf-8"), str(path))
        for node in ast.walk(tree):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import) else
                     [node.module or ""] if isinstance(node, ast.ImportFrom) and not node.level
                     else [])
            bad += [f"{path.relative_to(ROOT)}:{node.lineno}: {n}" for n in names
                    if n.split(".")[0] in ("reference", "conformance")]
    assert bad == [], "import hlslc.reference (installed name), not reference:\n" + \
        "\n".join(bad)


def test_case_oracles_name_the_installed_module():
    bad = []
    for case in (ROOT / "conformance" / "cases").rglob("*.hlsl"):
        ref = _header(case).get("expect", {}).get("oracle")
        if ref:
            if ref.split(":")[0].split(".")[0] in ("reference", "conformance"):
                bad.append(f"{case.relative_to(ROOT)}: {ref}")
    assert bad == [], "oracles must be hlslc.reference.oracles:...:\n" + "\n".join(bad)


def test_conformance_cases_folder_is_found():
    assert os.path.isdir(hlslc.conformance_cases())
    assert Path(hlslc.conformance_cases()).resolve() == (ROOT / "conformance" / "cases").resolve()


def test_a_checkout_on_sys_path_imports_hlslc_reference(tmp_path):
    # No install at all: only the checkout on PYTHONPATH, run from another folder, with this
    # interpreter's site-packages out of the way (-S), so no install's finder can help.
    code = ("import hlslc, hlslc.reference as r\n"
            "print(hlslc.__file__, r.__file__, r.shader_path('Default.hlsl'))")
    done = subprocess.run([sys.executable, "-S", "-c", code], cwd=tmp_path, text=True,
                          capture_output=True, env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert done.returncode == 0, done.stderr
    package, library, shader = done.stdout.split()
    assert Path(package) == ROOT / "hlslc" / "__init__.py"
    assert Path(library) == ROOT / "reference" / "__init__.py"
    assert Path(shader) == ROOT / "reference" / "Default.hlsl"
