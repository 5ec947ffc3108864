"""Uniform values from Python: one canonical form for the packer and both backends.

Stage: runtime input handling (no IR is built or changed here).  Users give values for
cbuffer members (or other uniforms) in whatever shape is convenient -- Python numbers, nested
lists, NumPy arrays, dicts for structs -- and may address parts with keys such as
'gLights[2].Position' or 'gWeights[1]'.  `normalize_values` turns that into the canonical form:

* a numeric member (scalar/vector/matrix, or an array of them) -> one NumPy array of dtype
  bool / int32 / uint32 / float32 (half too: it is stored as 32 bits) / float64, of shape
  array dims + () for scalars, + (n,) for vectors, + (rows, cols) for matrices.  Matrices are
  in HLSL math order, `M[r][c]` = `M._m{r}{c}`, whatever the packing;
* a struct -> a dict field -> canonical value (in field order);
* an array of structs -> a list (nested lists for more dimensions) of such dicts.

NumPy is imported by the functions that make values, not by this module: the type helpers
(`canonical_shape`) serve the compile path, which never imports NumPy (tests/test_startup.py).

Invariants: every component is given exactly once (or, with `partial=True`, at most once, the
rest zero); nothing is silently converted across kinds (a float for an int member must be
integral and in range; bools take bool or 0/1); errors are `ValueError`s that name the member
path and the expected type and shape.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence

from hlslc.ir.types import (
    Array,
    Matrix,
    Scalar,
    ScalarKind,
    Struct,
    Type,
    Vector,
    array_base,
    value_shape,
)

TYPE_CHECKING = False  # (not typing's: importing typing costs milliseconds)
if TYPE_CHECKING:
    from typing import Any

    import numpy as np

_DTYPE = {  # NumPy dtype names: np.dtype(name), once NumPy is imported
    ScalarKind.BOOL: "bool",
    ScalarKind.INT: "int32",
    ScalarKind.UINT: "uint32",
    ScalarKind.HALF: "float32",
    ScalarKind.FLOAT: "float32",
    ScalarKind.DOUBLE: "float64",
}

_TOKEN = re.compile(r"\s*(?:([A-Za-z_][A-Za-z_0-9]*)|\[\s*(\d+)\s*\]|(\.))")


def dtype_of(kind: ScalarKind) -> np.dtype:
    """The canonical NumPy dtype of a scalar kind."""
    import numpy as np

    return np.dtype(_DTYPE[kind])


def canonical_shape(t: Type) -> tuple[int, ...]:
    """Array dims + (n,) / (rows, cols) / () of a numeric type (or array of one)."""
    return value_shape(t)


def zero_value(t: Type) -> Any:
    """The canonical all-zero value of `t`."""
    import numpy as np

    base = array_base(t)
    if isinstance(base, Struct):
        if isinstance(t, Array):
            return [zero_value(t.element) for _ in range(t.length)]
        return {f.name: zero_value(f.type) for f in base.fields}
    return np.zeros(canonical_shape(t), dtype=_DTYPE[_kind(base)])


def _kind(t: Type) -> ScalarKind:
    if isinstance(t, Scalar):
        return t.kind
    if isinstance(t, (Vector, Matrix)):
        return t.scalar.kind
    raise TypeError(f"{t} is not numeric")


def _shape_text(shape: tuple[int, ...]) -> str:
    return "()" if not shape else "(" + ", ".join(map(str, shape)) + ("," if len(shape) == 1
                                                                          else "") + ")"


# --- the value tree being filled --------------------------------------------------------------


class _Num:
    """A numeric member or element range: values plus a mask of which elements were given."""

    def __init__(self, t: Type, path: str) -> None:
        import numpy as np

        base = array_base(t)
        shape = value_shape(t)
        self.dims = shape[:len(shape) - len(value_shape(base))]  # the array dimensions
        self.base = base
        self.kind = _kind(base)
        self.path = path
        self.value = np.zeros(canonical_shape(t), dtype=_DTYPE[self.kind])
        self.given = np.zeros(self.dims, dtype=bool)


class _Struct:
    def __init__(self, t: Struct, path: str) -> None:
        self.type = t
        self.path = path
        self.fields = {f.name: _node(f.type, f"{path}.{f.name}") for f in t.fields}


class _StructArray:
    def __init__(self, t: Array, path: str) -> None:
        self.type = t
        self.path = path
        self.elements = [_node(t.element, f"{path}[{i}]") for i in range(t.length)]


def _node(t: Type, path: str):
    base = array_base(t)
    if isinstance(base, Struct):
        return _StructArray(t, path) if isinstance(t, Array) else _Struct(t, path)
    if isinstance(base, (Scalar, Vector, Matrix)):
        return _Num(t, path)
    raise TypeError(f"'{path}' has type {t}, which has no value")


def _parse_key(key: str, what: str) -> list[str | int]:
    tokens: list[str | int] = []
    pos = 0
    expect_name = True
    while pos < len(key):
        m = _TOKEN.match(key, pos)
        if m is None or m.end() == pos:
            raise ValueError(f"bad {what} key {key!r}: cannot read it at {key[pos:]!r}")
        name, index, dot = m.groups()
        if name is not None:
            if not expect_name:
                raise ValueError(f"bad {what} key {key!r}: expected '.' or '[' before {name!r}")
            tokens.append(name)
            expect_name = False
        elif index is not None:
            if expect_name:
                raise ValueError(f"bad {what} key {key!r}: '[' must follow a name")
            tokens.append(int(index))
        else:
            if expect_name:
                raise ValueError(f"bad {what} key {key!r}: unexpected '.'")
            expect_name = True
        pos = m.end()
    if expect_name:
        raise ValueError(f"bad {what} key {key!r}: it must end with a name or an index")
    return tokens


def _assign(node, tokens: list[str | int], value: Any, path: str, what: str) -> None:
    if isinstance(node, _Num):
        import numpy as np

        idx = []
        for tok in tokens:
            if isinstance(tok, str):
                raise ValueError(f"{what} '{path}' of type {node.base} has no field '{tok}'")
            if len(idx) >= len(node.dims):
                raise ValueError(f"{what} '{path}' cannot be indexed further (components of "
                                 f"vectors and matrices are given as a whole)")
            if tok >= node.dims[len(idx)]:
                raise ValueError(f"{what} '{path}[{tok}]': index out of range (size "
                                 f"{node.dims[len(idx)]})")
            idx.append(tok)
            path = f"{path}[{tok}]"
        index = tuple(idx)
        shape = node.value[index].shape
        arr = _convert(value, node.kind, shape, path, node.base, what)
        if np.any(node.given[index]):
            raise ValueError(f"{what} '{path}' is given more than once")
        node.value[index] = arr
        node.given[index] = True
        return
    if isinstance(node, _Struct):
        if not tokens:
            if not isinstance(value, Mapping):
                raise ValueError(f"{what} '{path}' is a struct {node.type.name}: give a dict "
                                 f"of its fields ({', '.join(node.fields)}), not "
                                 f"{type(value).__name__}")
            for k, v in value.items():
                if k not in node.fields:
                    raise ValueError(f"{what} '{path}': struct {node.type.name} has no field "
                                     f"{k!r} (fields: {', '.join(node.fields)})")
                _assign(node.fields[k], [], v, f"{path}.{k}", what)
            return
        tok = tokens[0]
        if not isinstance(tok, str):
            raise ValueError(f"{what} '{path}' is a struct, not an array: cannot index [{tok}]")
        if tok not in node.fields:
            raise ValueError(f"{what} '{path}': struct {node.type.name} has no field {tok!r} "
                             f"(fields: {', '.join(node.fields)})")
        _assign(node.fields[tok], tokens[1:], value, f"{path}.{tok}", what)
        return
    # an array of structs
    n = len(node.elements)
    if not tokens:
        if isinstance(value, (str, bytes, Mapping)) or not isinstance(value, Sequence):
            raise ValueError(f"{what} '{path}' is an array of {n} {_base_name(node.type)}: "
                             f"give a list of {n}, not {type(value).__name__}")
        if len(value) != n:
            raise ValueError(f"{what} '{path}' is an array of {n} {_base_name(node.type)}: "
                             f"got a list of {len(value)}")
        for i, v in enumerate(value):
            _assign(node.elements[i], [], v, f"{path}[{i}]", what)
        return
    tok = tokens[0]
    if not isinstance(tok, int):
        raise ValueError(f"{what} '{path}' is an array: index it before '.{tok}'")
    if tok >= n:
        raise ValueError(f"{what} '{path}[{tok}]': index out of range (size {n})")
    _assign(node.elements[tok], tokens[1:], value, f"{path}[{tok}]", what)


def _base_name(t: Type) -> str:
    return str(array_base(t))


def _convert(value: Any, kind: ScalarKind, shape: tuple[int, ...], path: str, base: Type,
             what: str) -> np.ndarray:
    import numpy as np

    expect = f"{what} '{path}' expects {base} values of shape {_shape_text(shape)}"
    try:
        arr = np.asarray(value)
    except Exception as exc:  # ragged lists and the like
        raise ValueError(f"{expect}; got an unreadable value ({exc})") from None
    if arr.dtype.kind not in "biuf":
        raise ValueError(f"{expect}; got {type(value).__name__} of dtype {arr.dtype}")
    if arr.shape != shape:
        raise ValueError(f"{expect}; got shape {_shape_text(arr.shape)}")
    if kind is ScalarKind.BOOL:
        if arr.dtype.kind == "f" or (arr.dtype.kind in "iu" and np.any((arr != 0) & (arr != 1))):
            raise ValueError(f"{expect}; bools take True/False or 0/1")
        return arr.astype(bool)
    if kind in (ScalarKind.INT, ScalarKind.UINT):
        info = np.iinfo(_DTYPE[kind])
        if arr.dtype.kind == "f":
            if not np.all(np.isfinite(arr)) or np.any(arr != np.round(arr)):
                raise ValueError(f"{expect}; got non-integral numbers")
        as_int = arr.astype(np.float64) if arr.dtype.kind == "f" else arr.astype(object)
        if arr.size and (np.min(as_int) < info.min or np.max(as_int) > info.max):
            raise ValueError(f"{expect}; a value is out of range {info.min}..{info.max}")
        return arr.astype(_DTYPE[kind])
    return arr.astype(_DTYPE[kind])


def _first_missing(node) -> tuple[str, str] | None:
    if isinstance(node, _Num):
        if node.given.all():
            return None
        import numpy as np

        idx = tuple(int(i) for i in np.argwhere(~node.given)[0]) if node.dims else ()
        path = node.path + "".join(f"[{i}]" for i in idx)
        shape = node.value[idx].shape
        return path, f"{node.base} of shape {_shape_text(shape)}"
    children = node.fields.values() if isinstance(node, _Struct) else node.elements
    for child in children:
        miss = _first_missing(child)
        if miss is not None:
            return miss
    return None


def _finish(node) -> Any:
    if isinstance(node, _Num):
        return node.value
    if isinstance(node, _Struct):
        return {k: _finish(v) for k, v in node.fields.items()}
    return [_finish(e) for e in node.elements]


def normalize_values(
    members: Sequence[tuple[str, Type]],
    given: Mapping[str, Any],
    *,
    what: str = "uniform",
    partial: bool = False,
) -> dict[str, Any]:
    """Canonical values for every member of `members` from the user's `given` mapping.

    Keys name a member ('gWorld'), an element ('gWeights[1]'), a field ('gLights[2].Position')
    or any part in between ('gLights[2]' with a dict).  Raises ValueError for unknown keys,
    ill-shaped values, parts given twice and (unless `partial`) parts not given at all.
    """
    if not isinstance(given, Mapping):
        raise ValueError(f"{what} values must be a mapping of names to values, not "
                         f"{type(given).__name__}")
    tree = {name: _node(t, name) for name, t in members}
    for key, value in given.items():
        if not isinstance(key, str):
            raise ValueError(f"{what} keys must be strings, not {key!r}")
        tokens = _parse_key(key, what)
        root = tokens[0]
        if root not in tree:
            known = ", ".join(tree) or "none"
            raise ValueError(f"unknown {what} '{root}' in key {key!r} (expected: {known})")
        _assign(tree[root], tokens[1:], value, str(root), what)
    if not partial:
        for node in tree.values():
            miss = _first_missing(node)
            if miss is not None:
                raise ValueError(f"missing value for {what} '{miss[0]}' ({miss[1]})")
    return {name: _finish(node) for name, node in tree.items()}
