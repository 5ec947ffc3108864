"""Helpers for the layout tests: build IR cbuffers from short declaration strings.

The front end is tested elsewhere; these tests build `ir.CBuffer`/`Var` objects directly so the
layout engine is checked on its own.  `decl("row_major float2x3 m[2]")` -> a uniform Var.
"""

from __future__ import annotations

import re

from hlslc.ir import nodes as ir
from hlslc.ir.types import Field, Struct, Type, array, builtin_type
from hlslc.source import SourceFile, Span

_DECL = re.compile(
    r"^\s*(?:(row_major|column_major)\s+)?(\w+)\s+(\w+)((?:\s*\[\s*\d+\s*\])*)"
    r"(?:\s*:\s*packoffset\(\s*c(\d*)(?:\.([xyzw]))?\s*\))?\s*$")


def parse_decl(text: str, structs: dict[str, Struct] | None = None):
    m = _DECL.match(text)
    assert m, text
    major, tname, name, dims, reg, comp = m.groups()
    t: Type | None = (structs or {}).get(tname) or builtin_type(tname)
    assert t is not None, tname
    for n in reversed([int(d) for d in re.findall(r"\d+", dims)]):
        t = array(t, n)
    major = {"row_major": "row", "column_major": "column"}.get(major)
    po = None if reg is None else (int(reg or 0), "xyzw".index(comp or "x"))
    return name, t, major, po


def decl(text: str, structs=None, span: Span | None = None) -> ir.Var:
    name, t, major, po = parse_decl(text, structs)
    return ir.Var(name, t, ir.VarKind.UNIFORM, True, major, None, None, po, span)


def struct(name: str, *decls: str, structs=None) -> Struct:
    fields = []
    for d in decls:
        fname, t, major, _ = parse_decl(d, structs)
        fields.append(Field(fname, t, None, major))
    return Struct(name, tuple(fields))


def cbuffer(name: str, *decls: str, structs=None, register=None, path="test.hlsl") -> ir.CBuffer:
    """A cbuffer whose members have spans on lines 2, 3, ... of a synthetic source file."""
    lines = [f"cbuffer {name}", "{"] + [f"    {d};" for d in decls] + ["};"]
    src = SourceFile(path, "\n".join(lines) + "\n")
    members = []
    for i, d in enumerate(decls):
        line = i + 3
        text = src.line_text(line)
        vname = parse_decl(d, structs)[0]
        col = re.search(rf"\b{vname}\b", text).start() + 1
        members.append(decl(d, structs, Span(src, line, col, len(vname))))
    return ir.CBuffer(name, register, tuple(members), Span(src, 1, 9, len(name)))


def offsets(layout) -> dict[str, int]:
    return {m.name: m.offset for m in layout.members}


def sizes(layout) -> dict[str, int]:
    return {m.name: m.layout.size for m in layout.members}
