"""The numeric hazard search (hlslc/conform/hazard_search.py) behind `hlslc check --hazards`.

On reference/Default.hlsl with a light of each type, every reported site must come with a
searched input that really triggers it.  The test re-evaluates each witness itself: on the
original module (uniforms as uniforms) it checks that the plain float32 entry returns a
non-finite value in one of the fp modes and --stable a finite one, and from the witness's own
numbers, by hand in float32 NumPy, that the site's argument is exactly what the hazard needs
(FalloffEnd == FalloffStart, a light at the pixel, toEye == -L, Shininess * 256 == 0, a
SpotPower of 0) -- not the probe module's word for it.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from hlslc.cli import main
from hlslc.compiler import Options, compile_file
from hlslc.conform.hazard_search import search
from hlslc.passes.hazards import find_hazards
from hlslc.run import np as run_np

REPO = Path(__file__).resolve().parent.parent
DEFAULT = REPO / "reference" / "Default.hlsl"
ALL = {"NUM_POINT_LIGHTS": "1", "NUM_SPOT_LIGHTS": "1"}
F = np.float32


@pytest.fixture(scope="module")
def found():
    m = compile_file(str(DEFAULT), Options(entry="PS", profile="ps_5_0", defines=ALL)).module
    hz = find_hazards(m)
    return m, hz, search(m, hz)


def _line(h) -> str:
    return h.span.file.line_text(h.span.line)


def _returns(m, w, **kw):
    fn = run_np.load_function(m, "PS", **kw)
    out = fn({k: np.asarray(v)[None] for k, v in w.varyings.items()}, w.uniforms)
    return np.asarray(out["return"], np.float64)[0]


def test_every_site_has_a_witness(found):
    _m, hz, fs = found
    assert len(hz) == 6
    for h, f in zip(hz, fs, strict=True):
        assert f.reached and f.witnesses, (_line(h), f)
        want = "numerator and denominator are exactly 0 (0/0)" if h.rule == "divide" \
            else "the argument is exactly 0"
        assert f.witnesses[0].condition == want, _line(h)


def test_witnesses_really_trigger(found):
    m, hz, fs = found
    for h, f in zip(hz, fs, strict=True):
        w = f.witnesses[0]
        plain = [_returns(m, w, dtype="float32", fp=fp) for fp in ("d3d", "ieee")]
        assert any(not np.all(np.isfinite(p)) for p in plain), (_line(h), plain)
        assert np.all(np.isfinite(_returns(m, w, dtype="float32", stable=True))), _line(h)
        # ... and the recorded outputs are the ones the entry returns
        np.testing.assert_array_equal(w.outputs["float32 d3d"]["return"], plain[0])


def _lights_with(u, field):
    return {int(k.split("[")[1].split("]")[0]): np.asarray(v, F) for k, v in u.items()
            if k.startswith("gLights[") and k.endswith("." + field)}


def test_witness_arguments_by_hand(found):
    """Each witness checked from its numbers alone, in float32."""
    _m, hz, fs = found
    for h, f in zip(hz, fs, strict=True):
        w = f.witnesses[0]
        u, v = w.uniforms, w.varyings
        line = _line(h)
        if "falloffEnd - falloffStart" in line:  # 0/0: end == start == d = |Position - PosW|
            start, end = _lights_with(u, "FalloffStart"), _lights_with(u, "FalloffEnd")
            pos, p = _lights_with(u, "Position"), np.asarray(v["pin.PosW"], F)
            dist = {i: np.sqrt(np.sum((pos[i] - p) * (pos[i] - p), dtype=F), dtype=F)
                    for i in (3, 4)}
            assert any(end[i] - start[i] == 0 and end[i] - dist[i] == 0 for i in (3, 4)), line
        elif "lightVec /= d" in line:
            pos = _lights_with(u, "Position")
            p = np.asarray(v["pin.PosW"], F)
            assert any(np.all(pos[i] - p == 0) for i in (3, 4)), line
        elif "normalize(toEye + lightVec)" in line:
            e = np.asarray(u["gEyePosW"], F) - np.asarray(v["pin.PosW"], F)
            to_eye = e / np.sqrt(np.sum(e * e, dtype=F), dtype=F)
            dirs = _lights_with(u, "Direction")
            assert any(np.all(to_eye + -dirs[i] == 0) for i in range(3)), line
        elif "pow(max(dot(halfVec" in line:
            assert (F(1) - F(u["gRoughness"])) * F(256) == 0, line
        elif "pow(max(dot(-lightVec" in line:
            assert F(_lights_with(u, "SpotPower")[4]) == 0, line
        else:
            raise AssertionError(f"unexpected site {line}")


def test_deterministic(found):
    m, hz, fs = found
    again = search(m, hz)
    for a, b in zip(fs, again, strict=True):
        assert [w.uniforms.keys() for w in a.witnesses] == [w.uniforms.keys() for w in b.witnesses]
        for wa, wb in zip(a.witnesses, b.witnesses, strict=True):
            assert wa.how == wb.how and wa.shown == wb.shown


def test_check_prints_the_witness(tmp_path, capsys):
    out_json = tmp_path / "w.json"
    assert main(["check", str(DEFAULT), "-E", "PS", "-T", "ps_5_0", "--hazards",
                 "--witness-json", str(out_json)]) == 0
    out = capsys.readouterr().out
    assert out.count(": warning: ") == 2
    assert "note: triggered by: gRoughness = 1 -- the argument is exactly 0" in out
    assert "gLights[" in out and ".Direction = (" in out
    assert "--stable fixes the non-finite float32 d3d result" in out
    data = json.loads(out_json.read_text())
    assert [d["rule"] for d in data] == ["normalize", "pow"]
    assert all(d["witnesses"] and d["witnesses"][0]["uniforms"] for d in data)


def test_unreached_site_says_so(tmp_path, capsys):
    src = tmp_path / "z.hlsl"
    src.write_text("cbuffer C { float a; float b; int n; };\n"
                   "float4 PS(float4 p : SV_POSITION) : SV_Target {\n"
                   "  float r = 1;\n"
                   "  for (int i = 0; i < 0; ++i) { r = r / (a - b); }\n"
                   "  return r; }\n")
    assert main(["check", str(src), "-E", "PS", "-T", "ps_5_0", "--hazards"]) == 0
    out = capsys.readouterr().out
    assert "never reached with these defines" in out


def test_without_entry_the_note_is_static(tmp_path, capsys):
    src = tmp_path / "d.hlsl"
    src.write_text("float F(float a, float b) { return a / b; }\n")
    assert main(["check", str(src), "--hazards"]) == 0
    assert "read off the expression" in capsys.readouterr().out


def test_one_emission_serves_both_fp_modes(found):
    """The search loads each module in d3d and ieee mode: the second mode's text is the first's
    with its header rewritten (hlslc.run.np.module_source), and must equal a fresh emission."""
    from hlslc.back.numpy import emit_numpy
    from hlslc.run.np import module_source

    m, _hz, _fs = found
    fresh = compile_file(str(DEFAULT), Options(entry="PS", profile="ps_5_0")).module
    assert module_source(fresh, "d3d") == emit_numpy(fresh, fp="d3d")
    assert module_source(fresh, "ieee") == emit_numpy(fresh, fp="ieee")
    other = compile_file(str(DEFAULT), Options(entry="PS", profile="ps_5_0")).module
    assert module_source(other, "ieee") == emit_numpy(other, fp="ieee")
    assert module_source(other, "d3d") == emit_numpy(other, fp="d3d")
