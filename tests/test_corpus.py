"""The front-end corpus: small HLSL programs with pinned IR dumps and pinned diagnostics.

`tests/corpus/ok/NAME.hlsl` are valid programs, one per construct of the grammar and checking
list; each must compile (exit 0) and print exactly `NAME.ir` with `--target ir`, and exactly
`NAME.stderr` on stderr (no file: no warnings).  `tests/corpus/errors/NAME.hlsl` are malformed
programs; each must fail with exit 1, print nothing on stdout and exactly `NAME.err` on stderr.
The first line of every program is `// ARGS: ...`, the command-line arguments after the file.

Programs are compiled in-process through `hlslc.cli.main` (the same entry the `hlslc` command
uses) from inside their own folder, so diagnostics name them as `NAME.hlsl`.

The `.ir` snapshots were generated and then reviewed by hand against HLSL semantics (see
`tests/corpus/REVIEW.md`); the `.err` files were written by hand.  To regenerate the IR
snapshots after an intended change: `HLSLC_UPDATE_SNAPSHOTS=1 pytest tests/test_corpus.py`,
then review the diff.  `.err` files are only rewritten with `HLSLC_UPDATE_ERRORS=1`, because
they state what a correct compiler should say, not what ours happens to say.
"""

from __future__ import annotations

import os
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from hlslc.cli import main as hlslc_main

CORPUS = Path(__file__).parent / "corpus"
OK_DIR = CORPUS / "ok"
ERR_DIR = CORPUS / "errors"
UPDATE_OK = os.environ.get("HLSLC_UPDATE_SNAPSHOTS") == "1"
UPDATE_ERR = os.environ.get("HLSLC_UPDATE_ERRORS") == "1"

# Cases whose pinned expectation the current compiler does not meet, each with the reason.
# strict: a case that starts passing must be taken off this list.
XFAIL: dict[str, str] = {}


def program_args(path: Path) -> list[str]:
    first = path.read_text(encoding="utf-8").split("\n", 1)[0]
    prefix = "// ARGS:"
    assert first.startswith(prefix), f"{path.name}: first line must be '{prefix} ...'"
    return shlex.split(first[len(prefix):])


def run_cli(path: Path, monkeypatch, capsys) -> tuple[int, str, str]:
    """Compile one program as `hlslc compile NAME.hlsl ARGS --target ir` from its folder."""
    monkeypatch.chdir(path.parent)
    capsys.readouterr()
    rc = hlslc_main(["compile", path.name, *program_args(path), "--target", "ir"])
    out, err = capsys.readouterr()
    return rc, out, err


def _cases(folder: Path, kind: str):
    for path in sorted(folder.glob("*.hlsl")):
        key = f"{kind}/{path.stem}"
        marks = [pytest.mark.xfail(reason=XFAIL[key], strict=True)] if key in XFAIL else []
        yield pytest.param(path, id=path.stem, marks=marks)


def _compare_or_update(path: Path, actual: str, update: bool) -> None:
    if update:
        if actual:
            path.write_text(actual, encoding="utf-8")
        elif path.exists():
            path.unlink()
        return
    expected = path.read_text(encoding="utf-8") if path.exists() else ""
    assert actual == expected, f"{path.name} differs from the output"


@pytest.mark.parametrize("path", list(_cases(OK_DIR, "ok")))
def test_ok_program(path: Path, monkeypatch, capsys):
    rc, out, err = run_cli(path, monkeypatch, capsys)
    assert "Traceback" not in err
    assert rc == 0, f"exit {rc}:\n{err}"
    snapshot = path.with_suffix(".ir")
    if not UPDATE_OK:
        assert snapshot.exists(), f"no snapshot {snapshot.name}; run with HLSLC_UPDATE_SNAPSHOTS=1"
    _compare_or_update(snapshot, out, UPDATE_OK)
    _compare_or_update(path.with_suffix(".stderr"), err, UPDATE_OK)


@pytest.mark.parametrize("path", list(_cases(ERR_DIR, "errors")))
def test_error_program(path: Path, monkeypatch, capsys):
    rc, out, err = run_cli(path, monkeypatch, capsys)
    assert "Traceback" not in err and "internal error" not in err, err
    assert rc == 1, f"exit {rc}:\n{err}"
    assert out == ""
    expected = path.with_suffix(".err")
    if UPDATE_ERR:
        expected.write_text(err, encoding="utf-8")
        return
    assert expected.exists(), f"no expected diagnostics {expected.name}"
    assert err == expected.read_text(encoding="utf-8")


def test_corpus_size_and_shape():
    ok = sorted(OK_DIR.glob("*.hlsl"))
    bad = sorted(ERR_DIR.glob("*.hlsl"))
    assert len(ok) >= 60 and len(bad) >= 30, (len(ok), len(bad))
    for path in bad:
        err = path.with_suffix(".err")
        assert err.exists(), f"{path.name} has no .err"
        head = err.read_text(encoding="utf-8").split("\n", 1)[0]
        # The first diagnostic points into the program itself (or a file it includes).
        assert ": error: " in head and head.split(":")[1].isdigit(), head


def test_error_exit_code_through_real_command():
    """One malformed and one valid program through the installed command, in a subprocess."""
    bad = ERR_DIR / "undeclared_name.hlsl"
    good = OK_DIR / "struct_basic.hlsl"
    for path, code in ((bad, 1), (good, 0)):
        proc = subprocess.run(
            [sys.executable, "-m", "hlslc", "compile", path.name, *program_args(path),
             "--target", "ir"],
            cwd=path.parent, capture_output=True, text=True, timeout=60,
        )
        assert proc.returncode == code, proc.stderr
        assert "Traceback" not in proc.stderr
