"""`hlslc layout`: cbuffer reflection as a dxc-style listing, a byte diagram, or JSON.

Stage: commands; over a checked IR module it reads only the layout table (`hlslc.layout`).
Invariants: output is deterministic (declaration order everywhere); the JSON schema is
versioned (`"version": 1`, documented in docs/layout.md) and only ever gains keys; warnings
about members whose d3d and std140 offsets differ go to stderr as diagnostics with the
member's span, and never change the exit code.
"""

from __future__ import annotations

import json
import sys
from typing import Any

from hlslc.commands.common import options_from_args
from hlslc.diagnostics import CompileError
from hlslc.ir.types import Array, Matrix, Struct
from hlslc.layout import (
    REGISTER,
    BufferLayout,
    FieldLayout,
    TypeLayout,
    buffer_leaves,
    differences,
    layout_cbuffer,
)

SCHEMA_VERSION = 1


def cmd_layout(args) -> int:
    from hlslc.compiler import compile_file

    compiled = compile_file(args.file, options_from_args(args))
    module, diags = compiled.module, compiled.diagnostics
    layouts = []
    for cb in module.cbuffers:
        try:
            layouts.append(layout_cbuffer(cb, args.layout, diags,
                                          default_major=module.default_major))
        except CompileError:
            continue  # reported into diags; go on so every cbuffer's errors are shown
        warn_differences(cb, diags, default_major=module.default_major)
    diags.check()
    diags.print()
    if args.json:
        sys.stdout.write(to_json(layouts, resources_json(module)) + "\n")
    else:
        sys.stdout.write(listing(layouts, diagram=args.diagram))
    return 0


def warn_differences(cb, diags, *, default_major: str = "column") -> None:
    """A warning per member whose bytes sit elsewhere under std140 than under d3d."""
    by_name = {v.name: v for v in cb.members}
    for path, d3d, gl in differences(cb, default_major=default_major):
        top = path.split(".")[0].split("[")[0]
        var = by_name.get(top)
        diags.warning(
            f"cbuffer '{cb.name}': '{path}' is at byte {d3d} under d3d packing but {gl} "
            f"under GL std140; a std140 block of the same declarations reads other bytes",
            var.span if var is not None else cb.span,
        )


# --- JSON -------------------------------------------------------------------------------------


def to_json(layouts: list[BufferLayout], resources: dict | None = None) -> str:
    doc = {"version": SCHEMA_VERSION, "cbuffers": [buffer_json(b) for b in layouts]}
    if resources:
        doc.update(resources)
    return json.dumps(doc, indent=2)


def resources_json(module) -> dict:
    """Textures, samplers and buffers (only for a module that declares some): each declared
    object, and the GLSL objects the writer binds for the ones the code uses (docs/glsl.md,
    "Textures": combined samplers, images, storage buffers)."""
    if not module.resources:
        return {}
    from hlslc.back.glsl import emit_glsl

    declared = []
    for r in module.resources:
        reg = None if r.register is None else f"{r.register[0]}{r.register[1]}"
        declared.append({"name": r.var.name, "kind": r.var.type.hlsl, "register": reg,
                         "space": r.space})
    try:
        bindings = [b.as_dict() for b in emit_glsl(module).resources]
    except CompileError:
        return {"resources": declared}  # the GLSL writer's errors belong to `compile`
    return {"resources": declared, "glsl_bindings": bindings}


def buffer_json(b: BufferLayout) -> dict[str, Any]:
    return {"name": b.name, "register": b.register, "size": b.size,
            "padded_size": b.padded_size, "rules": b.rules,
            "members": [member_json(m) for m in b.members]}


def _peel(fl: TypeLayout) -> tuple[list[int], int | None, TypeLayout]:
    """Array dims, the innermost array stride (between consecutive elements in flattened
    order), and the element layout underneath all the dims."""
    dims: list[int] = []
    stride = None
    while isinstance(fl.type, Array):
        dims.append(fl.type.length)
        stride = fl.array_stride
        fl = fl.element
    return dims, stride, fl


def member_json(f: FieldLayout) -> dict[str, Any]:
    dims, stride, base = _peel(f.layout)
    out: dict[str, Any] = {"name": f.name, "type": base.type.hlsl, "offset": f.offset,
                           "size": f.layout.size}
    if dims:
        out["array"] = {"dims": dims, "stride": stride}
    if isinstance(base.type, Matrix):
        out["matrix"] = {"rows": base.type.rows, "cols": base.type.cols, "major": base.major,
                         "stride": base.matrix_stride}
    if isinstance(base.type, Struct):
        out["members"] = [member_json(sub) for sub in base.fields]
    return out


# --- the dxc-style listing --------------------------------------------------------------------

_COL = 40  # where the `// Offset:` comment starts, as in fxc/dxc listings


def listing(layouts: list[BufferLayout], *, diagram: bool = False) -> str:
    out: list[str] = []
    if not layouts:
        return "// no cbuffers\n"
    for b in layouts:
        reg = f" : register(b{b.register})" if b.register is not None else ""
        out.append(f"// cbuffer {b.name}{reg}")
        out.append("// {")
        out.append("//")
        for m in b.members:
            _listing_member(out, m, m.offset, 1, top=True)
        out.append("//")
        out.append("// }")
        out.append(f"// {b.name}: size {b.size} bytes, padded {b.padded_size} "
                   f"({b.padded_size // REGISTER} registers), rules {b.rules}")
        if diagram:
            out.extend(byte_diagram(b))
        out.append("")
    return "\n".join(out) + "\n"


def _decl_text(f: FieldLayout) -> tuple[str, str]:
    dims, _, base = _peel(f.layout)
    prefix = "row_major " if base.major == "row" else ""
    return f"{prefix}{base.type.hlsl}", f"{f.name}{''.join(f'[{n}]' for n in dims)}"


def _listing_member(out: list[str], f: FieldLayout, absolute: int, depth: int, top: bool):
    # Like fxc, nested struct members show absolute offsets and no size.
    pad = "//" + " " * (4 * depth - 1)
    tname, name = _decl_text(f)
    _, _, base = _peel(f.layout)
    tail = f"// Offset: {absolute:4d}" + (f" Size: {f.layout.size:5d}" if top else "")
    if isinstance(base.type, Struct):
        out.append(f"{pad}struct {base.type.name}")
        out.append(f"{pad}{{")
        out.append("//")
        for sub in base.fields:
            _listing_member(out, sub, absolute + sub.offset, depth + 1, top=False)
        out.append("//")
        out.append(f"{pad}}} {name};".ljust(_COL) + " " + tail)
        return
    out.append(f"{pad}{tname} {name};".ljust(_COL) + " " + tail)


def _label(i: int) -> str:
    s = ""
    i += 1
    while i:
        i, r = divmod(i - 1, 26)
        s = chr(ord("A") + r) + s
    return s


def byte_diagram(b: BufferLayout) -> list[str]:
    """One line per 16-byte register, one cell per 4-byte component: the label of the member
    whose data is there, '.' for padding."""
    slots = ["."] * (b.padded_size // 4)
    labels = {}
    for i, m in enumerate(b.members):
        labels[m.name] = _label(i)
    for leaf in buffer_leaves(b):
        top = leaf.path.split(".")[0].split("[")[0]
        for byte in range(leaf.offset, leaf.offset + leaf.size, 4):
            slots[byte // 4] = labels[top]
    width = max([len(v) for v in labels.values()] + [1])
    lines = ["//", "// reg    " + " ".join(c.ljust(width) for c in "xyzw")]
    for r in range(b.padded_size // REGISTER):
        cells = " ".join(s.ljust(width) for s in slots[4 * r:4 * r + 4])
        lines.append(f"// c{r:<5d} {cells}")
    lines.append("// " + ", ".join(f"{lab} = {name}" for name, lab in labels.items()))
    return lines
