"""Textures and samplers of conformance cases: the `[textures.NAME]` and `[samplers.NAME]`
header tables, and the executors' runs with them bound.

Stage: conformance harness.  A case that samples declares each texture's data and each
sampler's state in its header; both executors (NumPy and GL) get the *same* hlslc.texture
objects -- the GL runtime uploads the texture's stored codes -- so a difference between them is
a difference in sampling, judged by the case's `[[compare]]` rules (docs/textures.md states
the tolerances and where they come from):

    [textures.gTex]                # the HLSL texture variable; its kind comes from the shader
    format = "R8G8B8A8_UNORM"      # a DXGI format (hlslc.texture.formats)
    size = [8, 8]                  # level 0: width[, height[, depth]] (faces: [n, n])
    layers = 3                     # array elements (cubes for a cube array); default 1
    levels = 4                     # mip levels (default: the full chain, box-filtered)
    [samplers.gSam]                # D3D11_SAMPLER_DESC fields (hlslc.texture.sampler)
    Filter = "MIN_MAG_MIP_LINEAR"
    AddressU = "WRAP"

Texels are random in the format's range, seeded by the case's seed and the texture's name.

Invariants: a header error is a HeaderValueError at its key; resources are built once per
prepared run (per case, executor and process).
"""

from __future__ import annotations

import zlib

import numpy as np

from hlslc.texture.sampler import FIELDS, SamplerDesc

_TEXTURE_KEYS = {"format", "size", "layers", "levels", "seed"}


def check_header(doc: dict) -> dict:
    """The `textures` and `samplers` tables, checked (HeaderValueError at the bad key)."""
    from hlslc.conform.case import HeaderValueError
    from hlslc.texture.formats import lookup

    textures = doc.get("textures", {})
    samplers = doc.get("samplers", {})
    for what, table in (("textures", textures), ("samplers", samplers)):
        if not isinstance(table, dict) or not all(isinstance(v, dict) for v in table.values()):
            raise HeaderValueError(f"'{what}' must hold one table per HLSL variable "
                                   f"([{what}.NAME])", what)
    for name, t in textures.items():
        where = f"textures.{name}"
        for k in t:
            if k not in _TEXTURE_KEYS:
                raise HeaderValueError(f"unknown key '{k}' in [{where}] (known: "
                                       f"{', '.join(sorted(_TEXTURE_KEYS))})", k, where)
        try:
            lookup(str(t.get("format", "")))
        except KeyError as exc:
            raise HeaderValueError(exc.args[0], "format", where) from None
        size = t.get("size")
        if not isinstance(size, list) or not 1 <= len(size) <= 3 or \
                not all(isinstance(v, int) and v >= 1 for v in size):
            raise HeaderValueError("'size' must be a list of 1 to 3 positive integers", "size",
                                   where)
        for k in ("layers", "levels", "seed"):
            if k in t and not (isinstance(t[k], int) and t[k] >= (0 if k == "seed" else 1)):
                raise HeaderValueError(f"'{k}' must be a positive integer", k, where)
    for name, s in samplers.items():
        where = f"samplers.{name}"
        for k in s:
            if k not in FIELDS:
                raise HeaderValueError(f"unknown sampler field '{k}' in [{where}] (known: "
                                       f"{', '.join(FIELDS)})", k, where)
        try:
            _sampler(name, s)
        except (TypeError, ValueError) as exc:
            key = next((k for k in FIELDS if str(exc).startswith(k)), None)
            raise HeaderValueError(str(exc), key or next(iter(s), name), where) from None
    return {"textures": textures, "samplers": samplers}


def _sampler(name: str, fields: dict) -> SamplerDesc:
    kw = dict(fields)
    if "BorderColor" in kw:
        kw["BorderColor"] = tuple(kw["BorderColor"])
    return SamplerDesc(**kw, name=name)


def build_resources(case, module) -> dict:
    """{HLSL name: Texture or SamplerDesc} for a case's header tables and compiled module."""
    from hlslc.run.np_texture import _KIND, declared_textures
    from hlslc.texture.formats import lookup
    from hlslc.texture.texture import Texture

    declared = declared_textures(module)
    out: dict = {}
    for name, t in case.extra.get("textures", {}).items():
        if name not in declared:
            raise ValueError(f"[textures.{name}]: the shader declares no texture '{name}' "
                             f"(textures: {', '.join(declared) or 'none'})")
        ty = declared[name]
        fmt = lookup(t["format"])
        kind = _KIND[ty.shape]
        size = list(t["size"])
        w = size[0]
        h = size[1] if len(size) > 1 else 1
        d = size[2] if len(size) > 2 else 1
        layers = int(t.get("layers", 1))
        seed = zlib.crc32(f"{case.id}|{name}|{case.seed}|{t.get('seed', 0)}".encode())
        rng = np.random.default_rng(seed)
        shape = {"1d": (w,), "2d": (h, w), "3d": (d, h, w), "cube": (6 * layers, w, w)}[kind]
        if ty.arrayed and kind != "cube":
            shape = (layers,) + shape
        lo, hi = fmt.value_range
        lo, hi = (max(lo, -1.0), min(hi, 1.0)) if not fmt.integer else (lo, min(hi, 255))
        vals = rng.uniform(lo, hi, shape + (fmt.components,))
        out[name] = Texture.with_mips(kind, fmt, vals, array=ty.arrayed, levels=t.get("levels"),
                                      name=name)
    for name, s in case.extra.get("samplers", {}).items():
        out[name] = _sampler(name, s)
    return out


class _WithResources:
    """A prepared run that binds the case's textures and samplers on every call."""

    def __init__(self, run, resources: dict) -> None:
        self._run = run
        self._resources = resources

    def __call__(self, inputs, uniforms=None, **kw):
        return self._run(inputs, uniforms, resources=self._resources, **kw)

    def __getattr__(self, name):
        return getattr(self._run, name)


def with_resources(run, case, module):
    return _WithResources(run, build_resources(case, module))
