"""A texture resource: its kind (1D, 2D, 3D, cube, and their arrays), format and mip levels.

Stage: runtime library (textures).  `Texture.from_levels(kind, fmt, levels)` takes one array
per mip level, in the layout a D3D subresource has, rows first (row 0 is v = 0, the top of the
image in D3D's texel coordinate system, 3.3.2):

    1D: (width, c)            1D array: (layers, width, c)
    2D: (height, width, c)    2D array: (layers, height, width, c)
    3D: (depth, height, width, c)
    cube: (6, size, size, c)  cube array: (6 * cubes, size, size, c), faces in D3D order
                              +X, -X, +Y, -Y, +Z, -Z

The component axis may be left out for one-component formats.  An array whose dtype is the
format's storage dtype (uint8 for R8G8B8A8_UNORM, float16 for R16_FLOAT, ...) holds stored
codes; a float array of another dtype holds values, encoded by the format's rules
(hlslc.texture.formats.encode).  Level k must be max(1, size >> k) in each dimension (layers
and faces excepted); fewer levels than the full chain are allowed, as in D3D.

Invariants: every level is kept as codes (`codes[k]`, shape (layers, depth, height, width, c))
and as decoded values (`values(k)`, shape (layers, depth, height, width, 4), float64 or int64
for UINT/SINT), cached; a Texture is never changed after it is made.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from hlslc.texture.formats import Format, decode, encode, lookup

KINDS = ("1d", "2d", "3d", "cube")
_DIMS = {"1d": 1, "2d": 2, "3d": 3, "cube": 2}


@dataclass(eq=False)
class Texture:
    kind: str  # 1d | 2d | 3d | cube
    format: Format
    codes: list[np.ndarray]  # per level: (layers, depth, height, width, components) codes
    array: bool = False
    name: str = ""
    _values: dict = field(default_factory=dict, repr=False)

    # -- construction --

    @classmethod
    def from_levels(cls, kind: str, fmt, levels, *, array: bool = False,
                    name: str = "") -> Texture:
        fmt = lookup(fmt) if isinstance(fmt, str) else fmt
        if kind not in KINDS:
            raise ValueError(f"texture kind '{kind}' is not one of {', '.join(KINDS)}")
        if not levels:
            raise ValueError("a texture needs at least one mip level")
        codes = [_as_codes(fmt, np.asarray(lv), kind, array, k) for k, lv in enumerate(levels)]
        tex = cls(kind, fmt, codes, array, name)
        tex._check_chain()
        return tex

    @classmethod
    def with_mips(cls, kind: str, fmt, level0, *, array: bool = False, levels: int | None = None,
                  name: str = "") -> Texture:
        """Level 0 and the mips below it, each the 2x2(x2) box average of the one above
        (in decoded values, then encoded; odd sizes drop the last row/column)."""
        base = cls.from_levels(kind, fmt, [level0], array=array, name=name)
        full = base.full_chain_length()
        count = full if levels is None else min(levels, full)
        vals = base.values(0)
        out = [base.codes[0]]
        for _ in range(1, count):
            vals = _box_down(vals, kind)
            out.append(encode(base.format, vals))
        return cls(kind, base.format, out, array, name)

    def _check_chain(self) -> None:
        w0, h0, d0 = self.size(0)
        for k in range(1, len(self.codes)):
            want = (max(1, w0 >> k), max(1, h0 >> k), max(1, d0 >> k))
            if self.size(k) != want:
                raise ValueError(f"mip level {k} is {self.size(k)[:self.dims]} but must be "
                                 f"{want[:self.dims]} (max(1, size >> level))")
        if len(self.codes) > self.full_chain_length():
            raise ValueError(f"{len(self.codes)} mip levels given; a {w0}x{h0}x{d0} texture has "
                             f"at most {self.full_chain_length()}")
        if self.kind == "cube":
            layers = self.codes[0].shape[0]
            if w0 != h0 or layers % 6 or (layers != 6 and not self.array):
                raise ValueError("a cube texture needs 6 square faces (6 * cubes for an array)")
        for k, c in enumerate(self.codes[1:], start=1):
            if c.shape[0] != self.codes[0].shape[0]:
                raise ValueError(f"mip level {k} has {c.shape[0]} layers, level 0 has "
                                 f"{self.codes[0].shape[0]}")

    # -- shape --

    @property
    def dims(self) -> int:
        """Coordinates that address texels within a layer (cube faces: 2)."""
        return _DIMS[self.kind]

    @property
    def levels(self) -> int:
        return len(self.codes)

    @property
    def layers(self) -> int:
        """Array elements (cubes for a cube array; 1 when not an array)."""
        n = self.codes[0].shape[0]
        return n // 6 if self.kind == "cube" else n

    def size(self, level: int) -> tuple[int, int, int]:
        """(width, height, depth) of `level` (1 for the dimensions the kind does not have)."""
        _, d, h, w, _ = self.codes[level].shape
        return w, h, d

    def full_chain_length(self) -> int:
        w, h, d = self.size(0)
        return max(w, h, d).bit_length()

    def values(self, level: int) -> np.ndarray:
        """Decoded texels of `level`: (layers, depth, height, width, 4)."""
        if level not in self._values:
            self._values[level] = decode(self.format, self.codes[level])
        return self._values[level]


def _as_codes(fmt: Format, a: np.ndarray, kind: str, array: bool, level: int) -> np.ndarray:
    """A user's level array -> (layers, depth, height, width, components) codes."""
    spatial = {"1d": 1, "2d": 2, "3d": 3, "cube": 2}[kind] + (1 if array or kind == "cube" else 0)
    if a.ndim == spatial and fmt.components == 1:
        a = a[..., None]
    if a.ndim != spatial + 1 or a.shape[-1] != fmt.components:
        raise ValueError(f"mip level {level} of a {kind}{' array' if array else ''} "
                         f"{fmt.name} texture must have shape {_shape_text(kind, array)} "
                         f"with c = {fmt.components}; got {a.shape}")
    if a.dtype != fmt.storage:
        if not np.issubdtype(a.dtype, np.floating) and not np.issubdtype(a.dtype, np.integer):
            raise ValueError(f"mip level {level}: texel data must be numbers, not {a.dtype}")
        a = encode(fmt, a)
    if not (array or kind == "cube"):
        a = a[None]
    # -> (layers, depth, height, width, c)
    if kind == "1d":
        a = a[:, None, None]
    elif kind in ("2d", "cube"):
        a = a[:, None]
    return np.ascontiguousarray(a)


def _shape_text(kind: str, array: bool) -> str:
    base = {"1d": "(width, c)", "2d": "(height, width, c)", "3d": "(depth, height, width, c)",
            "cube": "(6 * cubes, size, size, c)"}[kind]
    return base.replace("(", "(layers, ", 1) if array and kind != "cube" else base


def _box_down(v: np.ndarray, kind: str) -> np.ndarray:
    """Halve (layers, depth, height, width, 4) values along the kind's axes by averaging."""
    axes = {"1d": (3,), "2d": (2, 3), "cube": (2, 3), "3d": (1, 2, 3)}[kind]
    out = v.astype(np.float64)
    for ax in axes:
        n = out.shape[ax]
        if n == 1:
            continue
        m = n // 2
        a = np.take(out, np.arange(0, 2 * m, 2), axis=ax)
        b = np.take(out, np.arange(1, 2 * m, 2), axis=ax)
        out = 0.5 * (a + b)
    return out
