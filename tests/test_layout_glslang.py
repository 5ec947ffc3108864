"""glslang is *not* a D3D layout oracle: show, by running it, where it differs from FXC.

glslangValidator -D (HLSL input) -V -H prints the SPIR-V it makes, with the Offset decorations
it chose for the cbuffer block.  FXC (DXC issue #1202's listing) and our d3d layout put `c` of
`cbuffer { float3 a; int b[3]; float3 c; }` at 52; glslang 12 pads the array to whole
registers and puts it at 64 -- the std140 answer.  docs/layout.md quotes these numbers.
"""

from __future__ import annotations

import re
import subprocess

import pytest
from test_layout_support import cbuffer, offsets, struct

from hlslc.layout import layout_cbuffer


def glslang_offsets(glslang: str, tmp_path, source: str, block: str) -> list[int]:
    path = tmp_path / "t.hlsl"
    path.write_text(source)
    out = subprocess.run([glslang, "-D", "-e", "main", "-S", "frag", "-V", "-H", "-o",
                          str(tmp_path / "t.spv"), str(path)], capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 0, out.stdout + out.stderr
    found = re.findall(rf"MemberDecorate \d+\({re.escape(block)}\) (\d+) Offset (\d+)",
                       out.stdout)
    return [int(off) for _, off in sorted(found, key=lambda m: int(m[0]))]


@pytest.fixture(scope="module")
def glslang(need_tool):
    return need_tool("glslangValidator")


def test_glslang_pads_array_tail_where_fxc_does_not(glslang, tmp_path):
    src = ("cbuffer CB { float3 a; int b[3]; float3 c; };\n"
           "float4 main() : SV_Target { return float4(a, b[0]) + c.x; }\n")
    assert glslang_offsets(glslang, tmp_path, src, "CB") == [0, 16, 64]
    assert list(offsets(layout_cbuffer(cbuffer("CB", "float3 a", "int b[3]",
                                               "float3 c"))).values()) == [0, 16, 52]


def test_glslang_pads_struct_tail_where_fxc_does_not(glslang, tmp_path):
    # LLVM proposal 0034's cb1: j at 20 in D3D; glslang says 32.
    src = ("struct S { int v; };\ncbuffer CB1 { int i; S s; int j; };\n"
           "float4 main() : SV_Target { return i + s.v + j; }\n")
    assert glslang_offsets(glslang, tmp_path, src, "CB1") == [0, 16, 32]
    s = struct("S", "int v")
    assert list(offsets(layout_cbuffer(cbuffer("CB1", "int i", "S s", "int j",
                                               structs={"S": s}))).values()) == [0, 16, 20]
