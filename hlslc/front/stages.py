"""Hull, domain and geometry shader code in a file whose VS/PS/CS hlslc compiles.

Stage: front end (used by the postlexer in `build` and by `lower`).  hlslc compiles vertex,
pixel and compute entry points; real files keep their tessellation or geometry stages beside
them (Luna's chapter 12 and 14 demos), so that code must parse and be set aside rather than
fail the whole file.  A function is *stage-only* when its attributes are those of a hull
(`[patchconstantfunc]`, `[outputcontrolpoints]`, ...), domain (`[domain]` alone) or geometry
shader (`[maxvertexcount]`, `[instance]`), or when a parameter has a type only those stages
have (`InputPatch`, `OutputPatch`, `TriangleStream`/`LineStream`/`PointStream`) or a geometry
input primitive (`point`, `line`, `triangle`, `lineadj`, `triangleadj`).

Invariants: `lower` neither resolves the types nor checks the body of a stage-only function;
it is an error only where it is used -- named as the entry point, or called from code that
is compiled -- and the error says which stage it belongs to.  The primitive words stay
ordinary identifiers everywhere else (the postlexer retypes them to PRIMITIVE only as the
first word of a parameter in a function declaration's parameter list).
"""

from __future__ import annotations

from hlslc.front import ast

# Types only hull/domain/geometry code has, and the stage each belongs to.
STAGE_TYPES = {
    "InputPatch": "hull",
    "OutputPatch": "domain",
    "TriangleStream": "geometry",
    "LineStream": "geometry",
    "PointStream": "geometry",
}
# A geometry shader's input primitive, written before the parameter's type.
GS_PRIMITIVES = frozenset(("point", "line", "triangle", "lineadj", "triangleadj"))

_HULL_ATTRIBUTES = frozenset(("patchconstantfunc", "outputcontrolpoints", "partitioning",
                              "outputtopology", "maxtessfactor"))
_GEOMETRY_ATTRIBUTES = frozenset(("maxvertexcount", "instance"))

STAGE_NAMES = {"hull": "hull shader", "domain": "domain shader", "geometry": "geometry shader"}


def stage_only(decl: ast.FunctionDecl) -> tuple[str, str] | None:
    """(stage, why) when `decl` is hull/domain/geometry code; None for ordinary code."""
    attrs = {a.name.lower() for a in decl.attributes}
    if attrs & _GEOMETRY_ATTRIBUTES:
        return "geometry", f"[{sorted(attrs & _GEOMETRY_ATTRIBUTES)[0]}]"
    if attrs & _HULL_ATTRIBUTES:
        return "hull", f"[{sorted(attrs & _HULL_ATTRIBUTES)[0]}]"
    for p in decl.params:
        prim = next((m for m in p.modifiers if m in GS_PRIMITIVES), None)
        if prim is not None:
            return "geometry", f"a '{prim}' input primitive"
        stage = STAGE_TYPES.get(p.type.name)
        if stage is not None:
            return stage, f"a parameter of type '{p.type.name}'"
    if "domain" in attrs:
        return "domain", "[domain]"
    return None


def unsupported_entry(name: str, stage: str) -> str:
    return (f"entry point '{name}' is a {STAGE_NAMES[stage]}; hlslc compiles vertex, pixel "
            "and compute shaders (vs_*, ps_*, cs_*)")


def stage_only_call(name: str, stage: str, why: str) -> str:
    return (f"'{name}' is {STAGE_NAMES[stage]} code ({why}), which hlslc does not compile; "
            "it cannot be called from the entry point's code")


def stage_type_use(name: str) -> str:
    return (f"'{name}' is a {STAGE_NAMES[STAGE_TYPES[name]]} type; hlslc compiles vertex, "
            "pixel and compute shaders")
