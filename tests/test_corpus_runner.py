"""The corpus runner (`hlslc bench corpus`) on a tiny corpus we wrote (tests/data/corpus/tiny).

The held-out corpora live outside the repository; this one exercises every path of the runner
that does not depend on what the compiler supports today: a VS/PS pair through an include
folder and a define (compiles, validates, links on GL), a file with an error in the input
(classified by our first error line, and refused by glslang's HLSL front end too), a compute
entry, the `scope` field and the resource-free test.  The texture entry's pass/fail is left
unasserted (textures are being added); only its classification as not resource-free is pinned.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from hlslc.bench.corpus import load_manifest, partner_source, run_corpus, summarize
from hlslc.cli import main

TINY = Path(__file__).parent / "data" / "corpus" / "tiny"

pytestmark = pytest.mark.gl


@pytest.fixture(scope="module")
def results(need_tool):
    need_tool("glslangValidator")
    return {(r.entry.rel, r.entry.entry): r for r in run_corpus(str(TINY))}


def test_manifest_fields():
    entries = load_manifest(str(TINY))
    assert [(e.rel, e.entry, e.profile) for e in entries][:2] == [
        ("lit.hlsl", "VS", "vs_5_0"), ("lit.hlsl", "PS", "ps_5_0")]
    assert entries[1].defines == {"HALF_BRIGHT": "1"}
    assert entries[0].include_dirs == [os.path.join(str(TINY), "inc")]
    assert entries[0].label == "litVS" and entries[-1].scope == "out"


def test_manifest_rejects_other_stages(tmp_path):
    (tmp_path / "manifest.toml").write_text(
        '[[entry]]\nfile = "a.hlsl"\nentry = "HS"\nprofile = "hs_5_0"\n')
    with pytest.raises(ValueError, match="vs_\\*/ps_\\*/cs_\\*"):
        load_manifest(str(tmp_path))


def test_passing_entries_compile_validate_and_link(results):
    for key in (("lit.hlsl", "VS"), ("lit.hlsl", "PS"), ("cs.hlsl", "CS")):
        r = results[key]
        assert r.passed and r.compiled and r.glsl_valid and r.linked, (key, r.reason)
        assert r.glslang_hlsl is True and not r.internal and r.reason == ""


def test_error_in_input_is_classified_by_its_first_line(results):
    r = results[("broken.hlsl", "PS")]
    assert not r.passed and not r.internal and not r.compiled
    assert r.reason == "use of undeclared identifier 'gMissing'"
    # glslang's front end compiles the whole file, so it refuses the VS too
    assert r.glslang_hlsl is False and results[("broken.hlsl", "VS")].glslang_hlsl is False


def test_resource_free_is_a_property_of_the_preprocessed_source(results):
    assert results[("tex.hlsl", "PS")].resource_free is False
    assert all(r.resource_free for k, r in results.items() if k[0] != "tex.hlsl")


def test_summary_counts(results):
    text = summarize("tiny", list(results.values()))
    assert "6 entry points (1 CS, 3 PS, 2 VS)" in text
    # lit VS, lit PS and the CS pass whatever textures do; of what glslang accepts (those three
    # and the texture PS), the CS is out of scope
    assert "| glslang's HLSL front end accepts | 4/6 (67%) |" in text
    assert "| passing, of the resource-free entries glslang accepts | 3/3 (100%) |" in text
    assert "| 2 | use of undeclared identifier 'gMissing' |" in text
    assert "gMissing;" not in text and "float4" not in text  # counts and messages, no code


def test_partner_vertex_shader_repeats_the_inputs_qualifiers():
    class Shader:
        source = ("#version 430 core\nlayout(location = 0) flat in int v_A0;\n"
                  "layout(location = 1) in vec2 v_B0;\nvoid main() {}\n")

    text = partner_source(Shader, "ps")
    assert "layout(location = 0) flat out int v_A0;" in text
    assert "layout(location = 1) out vec2 v_B0;" in text


def test_cli_writes_the_section(tmp_path, need_tool, capsys):
    need_tool("glslangValidator")
    assert main(["bench", "corpus", "--corpus", str(TINY), "--out", str(tmp_path)]) == 0
    section = (tmp_path / "bench" / "corpus.md").read_text(encoding="utf-8")
    assert "### Corpus `tiny`" in section and "| passing, of all entries |" in section
    # not a performance section: performance.md does not carry it
    assert "Corpus `tiny`" not in (tmp_path / "performance.md").read_text(encoding="utf-8")


def test_cli_without_a_corpus_is_a_usage_error(tmp_path, monkeypatch, capsys):
    monkeypatch.delenv("HLSLC_CORPUS", raising=False)
    assert main(["bench", "corpus", "--out", str(tmp_path)]) == 2
    assert "--corpus DIR" in capsys.readouterr().err
