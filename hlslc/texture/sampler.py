"""Sampler descriptors in D3D terms, from Python or from a small TOML / JSON file.

Stage: runtime library (textures).  `SamplerDesc` mirrors D3D11_SAMPLER_DESC (D3D11.3
functional spec 7.18.3): Filter, AddressU/V/W, MipLODBias, MaxAnisotropy, ComparisonFunc,
BorderColor, MinLOD, MaxLOD, with D3D's defaults (those of CD3D11_SAMPLER_DESC's default
state: MIN_MAG_MIP_LINEAR, CLAMP, bias 0, anisotropy 1, NEVER, border (1, 1, 1, 1), LOD range
[-FLT_MAX, FLT_MAX]).  Enumerants are written as D3D names, with or without their prefix:
`Filter = "MIN_MAG_MIP_LINEAR"` or `"D3D11_FILTER_MIN_MAG_MIP_LINEAR"`, `AddressU = "WRAP"` or
`"D3D11_TEXTURE_ADDRESS_WRAP"`, `ComparisonFunc = "LESS_EQUAL"`.

A sampler file names one table per HLSL sampler variable:

    [gsamLinearWrap]                      # TOML
    Filter = "MIN_MAG_MIP_LINEAR"
    AddressU = "WRAP"

    {"gsamShadow": {"Filter": "COMPARISON_MIN_MAG_LINEAR_MIP_POINT",     # JSON
                    "AddressU": "BORDER", "BorderColor": [0, 0, 0, 0]}}

`load_samplers(path)` returns {name: SamplerDesc}; a bad key or value raises CompileError with
a `FILE:LINE:COL: error:` diagnostic at the key, through the same key locator the scene files
use (hlslc.scene.locate) for TOML, and `json_key_positions` below for JSON.

Invariants: a SamplerDesc is valid (every field in its D3D range); the filter's parts
(min/mag/mip linear, anisotropic, comparison) are properties, never re-parsed.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field

from hlslc.diagnostics import CompileError, Diagnostic
from hlslc.scene.locate import KeyedReader, key_positions, kind_of, load_toml, read_text
from hlslc.source import SourceFile, Span

FLT_MAX = 3.402823466e38  # D3D11_FLOAT32_MAX

# D3D11_FILTER (and D3D12's MIN_MAG_ANISOTROPIC_MIP_POINT): bit 0 mip linear, bit 2 mag
# linear, bit 4 min linear, bit 6 anisotropic, bit 7 comparison.
_BASE_FILTERS = {
    "MIN_MAG_MIP_POINT": 0x00, "MIN_MAG_POINT_MIP_LINEAR": 0x01,
    "MIN_POINT_MAG_LINEAR_MIP_POINT": 0x04, "MIN_POINT_MAG_MIP_LINEAR": 0x05,
    "MIN_LINEAR_MAG_MIP_POINT": 0x10, "MIN_LINEAR_MAG_POINT_MIP_LINEAR": 0x11,
    "MIN_MAG_LINEAR_MIP_POINT": 0x14, "MIN_MAG_MIP_LINEAR": 0x15,
    "MIN_MAG_ANISOTROPIC_MIP_POINT": 0x54, "ANISOTROPIC": 0x55,
}
# Bits 7-8 are the reduction (D3D11.2 / D3D12_FILTER_REDUCTION_TYPE): 0 standard, 1 comparison,
# 2 minimum, 3 maximum (the MINIMUM_/MAXIMUM_ min/max filters of tiled resources).
FILTERS = {**_BASE_FILTERS, **{f"COMPARISON_{k}": v | 0x80 for k, v in _BASE_FILTERS.items()},
           **{f"MINIMUM_{k}": v | 0x100 for k, v in _BASE_FILTERS.items()},
           **{f"MAXIMUM_{k}": v | 0x180 for k, v in _BASE_FILTERS.items()}}
ADDRESS_MODES = ("WRAP", "MIRROR", "CLAMP", "BORDER", "MIRROR_ONCE")
COMPARISON_FUNCS = ("NEVER", "LESS", "EQUAL", "LESS_EQUAL", "GREATER", "NOT_EQUAL",
                    "GREATER_EQUAL", "ALWAYS")
_PREFIXES = {"filter": ("D3D11_FILTER_", "D3D12_FILTER_"),
             "address": ("D3D11_TEXTURE_ADDRESS_", "D3D12_TEXTURE_ADDRESS_MODE_",
                         "D3D11_TEXADDRESS_"),
             "compare": ("D3D11_COMPARISON_", "D3D12_COMPARISON_FUNC_")}


def _canonical(kind: str, value: str, allowed) -> str | None:
    key = value.strip().upper()
    for prefix in _PREFIXES[kind]:
        key = key.removeprefix(prefix)
    key = {"MIRRORONCE": "MIRROR_ONCE"}.get(key, key)
    return key if key in allowed else None


@dataclass(frozen=True)
class SamplerDesc:
    Filter: str = "MIN_MAG_MIP_LINEAR"
    AddressU: str = "CLAMP"
    AddressV: str = "CLAMP"
    AddressW: str = "CLAMP"
    MipLODBias: float = 0.0
    MaxAnisotropy: int = 1
    ComparisonFunc: str = "NEVER"
    BorderColor: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0)
    MinLOD: float = -FLT_MAX
    MaxLOD: float = FLT_MAX
    name: str = field(default="", compare=False)

    def __post_init__(self) -> None:
        for attr, kind, allowed in (("Filter", "filter", FILTERS),
                                    ("AddressU", "address", ADDRESS_MODES),
                                    ("AddressV", "address", ADDRESS_MODES),
                                    ("AddressW", "address", ADDRESS_MODES),
                                    ("ComparisonFunc", "compare", COMPARISON_FUNCS)):
            value = getattr(self, attr)
            canon = _canonical(kind, value, allowed) if isinstance(value, str) else None
            if canon is None:
                raise ValueError(f"{attr} = {value!r} is not one of {', '.join(allowed)}")
            object.__setattr__(self, attr, canon)
        if not -16.0 <= self.MipLODBias <= 15.99:
            raise ValueError(f"MipLODBias = {self.MipLODBias} is outside [-16, 15.99] "
                             "(D3D11_MIP_LOD_BIAS_MIN/MAX)")
        if not (isinstance(self.MaxAnisotropy, int) and 0 <= self.MaxAnisotropy <= 16):
            raise ValueError(f"MaxAnisotropy = {self.MaxAnisotropy} must be an integer in "
                             "[0, 16]")
        if math.isnan(self.MinLOD) or math.isnan(self.MaxLOD):
            raise ValueError("MinLOD and MaxLOD must not be NaN (7.18.11: such a sampler is "
                             "invalid)")
        border = tuple(float(c) for c in self.BorderColor)
        if len(border) != 4:
            raise ValueError("BorderColor must have 4 components (R, G, B, A)")
        object.__setattr__(self, "BorderColor", border)

    # -- the filter's parts --

    @property
    def code(self) -> int:
        return FILTERS[self.Filter]

    @property
    def mip_linear(self) -> bool:
        return bool(self.code & 0x01)

    @property
    def mag_linear(self) -> bool:
        return bool(self.code & 0x04)

    @property
    def min_linear(self) -> bool:
        return bool(self.code & 0x10)

    @property
    def anisotropic(self) -> bool:
        return bool(self.code & 0x40)

    @property
    def comparison(self) -> bool:
        return (self.code >> 7) == 1

    @property
    def reduction(self) -> str | None:
        """'min' / 'max' for the MINIMUM_ / MAXIMUM_ filters, None for the weighted average."""
        return {2: "min", 3: "max"}.get(self.code >> 7)

    @property
    def address(self) -> tuple[str, str, str]:
        return self.AddressU, self.AddressV, self.AddressW


FIELDS = {f: f for f in ("Filter", "AddressU", "AddressV", "AddressW", "MipLODBias",
                         "MaxAnisotropy", "ComparisonFunc", "BorderColor", "MinLOD", "MaxLOD")}


# --- files ------------------------------------------------------------------------------------

class _Reader(KeyedReader):
    """Checks a parsed sampler document; every error points at the key it is about."""

    def read(self, doc) -> dict[str, SamplerDesc]:
        if not isinstance(doc, dict) or not doc:
            raise self.error((), "a sampler file holds one table per sampler, e.g. "
                             "[gsamLinearWrap] with Filter = \"MIN_MAG_MIP_LINEAR\"")
        return {name: self.sampler(name, body) for name, body in doc.items()}

    def sampler(self, name: str, body) -> SamplerDesc:
        w = (name,)
        if not isinstance(body, dict):
            raise self.error(w, f"sampler '{name}' must be a table of D3D sampler fields "
                             f"({', '.join(FIELDS)})")
        kw = {}
        for key, value in body.items():
            if key not in FIELDS:
                close = [f for f in FIELDS if f.lower() == str(key).lower()]
                hint = f" (did you mean '{close[0]}'?)" if close else \
                    f" (expected one of: {', '.join(FIELDS)})"
                raise self.error(w + (key,), f"unknown sampler field '{key}'{hint}")
            kw[key] = self.value(key, value, w + (key,))
        try:
            return SamplerDesc(**kw, name=name)
        except ValueError as exc:
            key = next((k for k in FIELDS if str(exc).startswith(k)), None)
            raise self.error(w + ((key,) if key in body else ()), str(exc)) from None

    def value(self, key: str, value, where: tuple):
        enums = {"Filter": ("filter", FILTERS), "AddressU": ("address", ADDRESS_MODES),
                 "AddressV": ("address", ADDRESS_MODES), "AddressW": ("address", ADDRESS_MODES),
                 "ComparisonFunc": ("compare", COMPARISON_FUNCS)}
        if key in enums:
            kind, allowed = enums[key]
            canon = _canonical(kind, value, allowed) if isinstance(value, str) else None
            if canon is None:
                raise self.error(where, f"{key} = {value!r} is not one of "
                                 f"{', '.join(allowed)}")
            return canon
        if key == "BorderColor":
            if not isinstance(value, list) or len(value) != 4 or \
                    not all(_is_number(c) for c in value):
                raise self.error(where, "BorderColor must be a list of 4 numbers (R, G, B, A)")
            return tuple(float(c) for c in value)
        if key == "MaxAnisotropy":
            if isinstance(value, bool) or not isinstance(value, int):
                raise self.error(where, "MaxAnisotropy must be an integer in [0, 16]")
            return value
        if key in ("MinLOD", "MaxLOD") and isinstance(value, str):
            table = {"FLT_MAX": FLT_MAX, "-FLT_MAX": -FLT_MAX, "D3D11_FLOAT32_MAX": FLT_MAX,
                     "-D3D11_FLOAT32_MAX": -FLT_MAX}
            if value.strip().upper() in table:
                return table[value.strip().upper()]
        if not _is_number(value):
            raise self.error(where, f"{key} must be a number, not {kind_of(value)}")
        return float(value)


def json_key_positions(text: str) -> dict[tuple, tuple[int, int, int]]:
    """Where each key of a JSON document is written: key path -> (line, col, length), array
    elements numbered from 0 -- the JSON counterpart of hlslc.scene.locate.key_positions.
    Used only on text json.loads accepted; never raises."""
    out: dict[tuple, tuple[int, int, int]] = {}
    stack: list[list] = []  # [kind '{' or '[', path, pending key, next index]
    line, col, i, n = 1, 1, 0, len(text)
    while i < n:
        ch = text[i]
        if ch == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            token = text[i + 1:j]
            k = j + 1
            while k < n and text[k] in " \t\r\n":
                k += 1
            if stack and stack[-1][0] == "{" and k < n and text[k] == ":":
                key = json.loads(text[i:j + 1]) if "\\" in token else token
                stack[-1][2] = key
                out.setdefault(stack[-1][1] + (key,), (line, col, j + 1 - i))
            col += j + 1 - i
            i = j + 1
            continue
        if ch in "{[":
            top = stack[-1] if stack else None
            path: tuple = ()
            if top is not None:
                path = top[1] + ((top[2],) if top[0] == "{" else (top[3],))
            stack.append([ch, path, None, 0])
        elif ch in "}]":
            if stack:
                stack.pop()
        elif ch == "," and stack and stack[-1][0] == "[":
            stack[-1][3] += 1
        if ch == "\n":
            line, col = line + 1, 1
        else:
            col += 1
        i += 1
    return out


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def parse_samplers(text: str, path: str = "<samplers>") -> dict[str, SamplerDesc]:
    """Sampler descriptors from TOML or JSON text (JSON when it starts with '{')."""
    file = SourceFile(path, text)
    if text.lstrip().startswith("{"):
        try:
            doc = json.loads(text)
        except json.JSONDecodeError as exc:
            raise CompileError([Diagnostic("error", f"invalid JSON: {exc.msg}",
                                           Span(file, exc.lineno, exc.colno))]) from None
        return _Reader(text, path, json_key_positions(text)).read(doc)
    return _Reader(text, path, key_positions(text)).read(load_toml(text, file))


def load_samplers(path: str) -> dict[str, SamplerDesc]:
    return parse_samplers(read_text(path, "sampler file"), path)
