"""`hlslc check --hazards` (hlslc/passes/hazards.py, hlslc/commands/check.py).

The report on reference/Default.hlsl must name exactly the sites the issue lists -- the
half-vector normalize, the attenuation division (and the light-vector divisions by d next to
it), the Blinn-Phong and spot pow sites -- and nothing else: the renormalized NORMAL input and
the eye-minus-POSITION vector are cut by their semantics, the spec/(spec + 1) squash by its
positive constant.  Lines are found in the source text, not copied from our output.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from hlslc.cli import main

REPO = Path(__file__).resolve().parent.parent
DEFAULT = REPO / "reference" / "Default.hlsl"
UTIL = REPO / "reference" / "LightingUtil.hlsl"


def _line_col(needle: str, nth: int = 0) -> tuple[int, int]:
    """1-based line and column of the nth occurrence of `needle` in LightingUtil.hlsl."""
    lines = UTIL.read_text().split("\n")
    seen = 0
    for i, line in enumerate(lines):
        col = line.find(needle)
        if col >= 0:
            if seen == nth:
                return i + 1, col + 1
            seen += 1
    raise AssertionError(f"{needle!r} not in LightingUtil.hlsl")


def _check(capsys, *extra: str) -> tuple[int, list[str]]:
    rc = main(["check", str(DEFAULT), "-E", "PS", "-T", "ps_5_0", "--hazards", *extra])
    out = capsys.readouterr().out
    return rc, [ln for ln in out.split("\n") if ": warning: " in ln]


def _sites(warnings: list[str]) -> set[tuple[int, int]]:
    out = set()
    for w in warnings:
        path, line, col, _ = w.split(":", 3)
        assert path.endswith("LightingUtil.hlsl"), w
        out.add((int(line), int(col)))
    return out


def test_default_ps_directional(capsys):
    rc, warnings = _check(capsys)
    assert rc == 0
    assert _sites(warnings) == {_line_col("normalize(toEye + lightVec)"),
                                _line_col("pow(max(dot(halfVec")}


def test_default_ps_all_light_types(capsys):
    rc, warnings = _check(capsys, "-D", "NUM_POINT_LIGHTS=1", "-D", "NUM_SPOT_LIGHTS=1")
    assert rc == 0
    want = {_line_col("normalize(toEye + lightVec)"),
            _line_col("pow(max(dot(halfVec"),
            _line_col("(falloffEnd - d) / (falloffEnd - falloffStart)"),
            _line_col("lightVec /= d", 0), _line_col("lightVec /= d", 1),
            _line_col("pow(max(dot(-lightVec")}
    assert _sites(warnings) == want
    text = "\n".join(warnings)
    assert "falloffEnd - falloffStart" in text


def test_notes_give_trigger_and_fix(capsys):
    main(["check", str(DEFAULT), "-E", "PS", "-T", "ps_5_0", "--hazards"])
    out = capsys.readouterr().out
    # the triggering input is searched (tests/test_hazard_search.py checks it triggers)
    assert out.count("note: triggered by: ") == 2
    assert "the argument is exactly 0" in out
    assert out.count("note: fixed by --stable:") == 2


def test_every_hazard_is_a_stable_site():
    from hlslc.compiler import Options, compile_file
    from hlslc.passes.hazards import find_hazards
    from hlslc.passes.stable import sites

    opts = Options(entry="PS", profile="ps_5_0",
                   defines={"NUM_POINT_LIGHTS": "1", "NUM_SPOT_LIGHTS": "1"})
    m = compile_file(str(DEFAULT), opts).module
    spans = {(n.span.line, n.span.col) for _, n in sites(m)}
    for h in find_hazards(m):
        assert (h.span.line, h.span.col) in spans


def test_unguarded_division_found(tmp_path, capsys):
    src = tmp_path / "d.hlsl"
    src.write_text("float F(float a, float b) { return a / b; }\n"
                   "float G(float a) { return a / (a * a + 1.0f); }\n")
    rc = main(["check", str(src), "--hazards"])
    out = capsys.readouterr().out
    assert rc == 0
    assert f"{src}:1:36: warning: division by b" in out
    assert out.count(": warning: ") == 1


def test_needs_a_check(capsys):
    assert main(["check", str(DEFAULT)]) == 2
    assert "--hazards" in capsys.readouterr().err


def test_bad_input_is_a_diagnostic(tmp_path, capsys):
    src = tmp_path / "bad.hlsl"
    src.write_text("float F( { return 1; }\n")
    assert main(["check", str(src), "--hazards"]) == 1
    err = capsys.readouterr().err
    assert f"{src}:1:" in err and "Traceback" not in err


@pytest.mark.parametrize("flag", ["compile", "eval"])
def test_stable_flag_parses(flag, capsys):
    from hlslc.cli import build_parser

    argv = [flag, str(DEFAULT), "--stable"]
    if flag == "eval":
        argv += ["-F", "PS", "--inputs", "x.npz", "-o", "y.npz"]
    assert build_parser(argv).parse_args(argv).stable is True


def test_messages_quote_the_source(tmp_path, capsys):
    """Operands are quoted as written (spacing, `0.0f`, a span that runs past its line)."""
    src = tmp_path / "q.hlsl"
    src.write_text("float F(float a, float b, float c) { return a / (b  -  c); }\n"
                   "float3 G(float3 u, float3 v) { return normalize(u +\n v * 2); }\n"
                   "float H(float x, float y) { return pow(max(x, 0.0f), y); }\n")
    assert main(["check", str(src), "--hazards"]) == 0
    out = capsys.readouterr().out
    assert f"{src}:1:45: warning: division by b  -  c, which can be zero" in out
    assert "note: triggered by: b == c (read off" in out
    assert f"{src}:2:39: warning: normalize(u + ...) is NaN" in out
    assert "note: triggered by: u = -(v * 2) (read off" in out
    assert "warning: pow(max(x, 0.0f), y) is NaN at pow(0, 0)" in out
