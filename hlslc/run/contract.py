"""The evaluation contract both backends share: flat NPZ keys for a function's inputs/outputs.

Stage: runtime (shared by `hlslc.run.np` and `hlslc.run.gl`).  A function's parameters become
flat leaves:

* a numeric parameter `p` (scalar, vector, matrix, or an array of them) is the key 'p' with an
  array of shape (N,) + its canonical shape: (n,) for vectors, (rows, cols) for matrices in
  HLSL math order (M[r][c]), array lengths first ('p' of `float3 p[4]` is (N, 4, 3));
* a struct parameter is flattened by field: 'p.field', nested 'p.a.b';
* an array of structs is 'p[0].field', 'p[1].field', ...

Inputs are the `in` and `inout` parameters; outputs are 'return' (flattened the same way, so
a struct result gives 'return.field') plus every `out`/`inout` parameter.  The lane count N
is the common leading length of the inputs; a function without inputs runs one lane.

A function that may execute `discard` (itself or through a callee, `passes.discard`) also
returns 'discarded', a bool per lane, on both backends: True where the lane discarded.  The
other outputs of a discarded lane are unspecified (GL returns at the `discard` with whatever
the outputs held, NumPy keeps computing the lane under a mask); compare them only where
'discarded' is False.  A function that may discard and has an output leaf named
'discarded' is refused when it is loaded, since the two could not be told apart.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from hlslc.ir import nodes as ir
from hlslc.ir.types import Array, Scalar, ScalarKind, Struct, Type, array_base, scalar_of
from hlslc.values import canonical_shape

Leaf = tuple[str, Type]

DISCARDED = "discarded"  # the output leaf that marks lanes which executed `discard`


def leaves(prefix: str, t: Type) -> list[Leaf]:
    """The flat keys of a value of type `t` named `prefix`, in field/element order."""
    if isinstance(t, Struct):
        out: list[Leaf] = []
        for f in t.fields:
            out += leaves(f"{prefix}.{f.name}", f.type)
        return out
    if isinstance(t, Array) and isinstance(array_base(t), Struct):
        out = []
        for i in range(t.length):
            out += leaves(f"{prefix}[{i}]", t.element)
        return out
    return [(prefix, t)]


def input_leaves(sig: ir.Signature) -> list[Leaf]:
    out: list[Leaf] = []
    for p in sig.params:
        if p.direction is not ir.ParamDir.OUT:
            out += leaves(p.var.name, p.var.type)
    return out


def output_leaves(sig: ir.Signature) -> list[Leaf]:
    out: list[Leaf] = []
    if sig.return_type.hlsl != "void":
        out += leaves("return", sig.return_type)
    for p in sig.params:
        if p.direction is not ir.ParamDir.IN:
            out += leaves(p.var.name, p.var.type)
    return out


def check_discard_key(sig: ir.Signature) -> None:
    """Refuse a discarding function whose own outputs include the 'discarded' leaf."""
    if any(k == DISCARDED for k, _ in output_leaves(sig)):
        raise ValueError(f"function '{sig.name}' may discard, and its output '{DISCARDED}' "
                         "would hide the discard flag of the eval contract; rename that "
                         "parameter")


def leaf_shape(t: Type) -> tuple[int, ...]:
    """The per-lane shape of a leaf (the array has shape (N,) + this)."""
    return canonical_shape(t)


def leaf_kind(t: Type) -> ScalarKind:
    return scalar_of(array_base(t)).kind


def _shape_text(shape: tuple[int, ...]) -> str:
    if len(shape) == 1:
        return f"({shape[0]},)"
    return "(" + ", ".join(str(s) for s in shape) + ")"


def lane_count(inputs: Mapping[str, np.ndarray], sig: ir.Signature) -> int:
    """N: the leading length shared by every input leaf (1 when the function has none)."""
    n = None
    for key, _t in input_leaves(sig):
        if key not in inputs:
            continue
        shape = np.shape(inputs[key])
        if not shape:
            raise ValueError(f"input '{key}' has no lane axis (expected shape (N, ...))")
        if n is None:
            n = shape[0]
        elif shape[0] != n:
            raise ValueError(f"input '{key}' has {shape[0]} lanes, but other inputs have {n}")
    return 1 if n is None else int(n)


def check_inputs(sig: ir.Signature, inputs: Mapping[str, object]) -> dict[str, np.ndarray]:
    """The inputs as arrays, checked: every leaf present, nothing extra, each (N,) + shape,
    of a numeric kind that converts without surprise.  Errors are ValueErrors naming the key
    and the expected shape."""
    if not isinstance(inputs, Mapping):
        raise ValueError(f"inputs must be a mapping of names to arrays, not "
                         f"{type(inputs).__name__}")
    wanted = input_leaves(sig)
    names = {k for k, _ in wanted}
    extra = sorted(str(k) for k in inputs if k not in names)
    if extra:
        known = ", ".join(k for k, _ in wanted) or "none"
        raise ValueError(f"unknown input '{extra[0]}' for function '{sig.name}' "
                         f"(expected: {known})")
    arrays: dict[str, np.ndarray] = {}
    for key, t in wanted:
        if key not in inputs:
            raise ValueError(f"missing input '{key}' ({t.hlsl}, shape "
                             f"{_shape_text(('N',) + leaf_shape(t))})")
        try:
            a = np.asarray(inputs[key])
        except Exception as exc:  # noqa: BLE001 -- any unconvertible object
            raise ValueError(f"input '{key}' is not an array: {exc}") from None
        kind = leaf_kind(t)
        if a.dtype.kind not in "biuf" or (a.dtype.kind == "f" and not kind.is_float
                                          and kind is not ScalarKind.BOOL):
            if not (a.dtype.kind == "f" and _integral(a)):
                raise ValueError(f"input '{key}' has dtype {a.dtype}, which does not convert "
                                 f"to {t.hlsl}")
        arrays[key] = a
    n = lane_count(arrays, sig)
    for key, t in wanted:
        want = (n,) + leaf_shape(t)
        if arrays[key].shape != want:
            raise ValueError(f"input '{key}' ({t.hlsl}) has shape "
                             f"{_shape_text(arrays[key].shape)}, expected {_shape_text(want)}")
    return arrays


def _integral(a: np.ndarray) -> bool:
    with np.errstate(invalid="ignore"):
        return bool(np.all(np.isfinite(a)) and np.all(a == np.trunc(a)))


def uniform_fingerprint(value) -> Any:
    """An exact, comparable image of uniform values (dicts, lists and array-likes, nested):
    equal fingerprints mean equal values bit for bit, so both runtimes may reuse what they
    made of the last values (GL: the packed cbuffer; NumPy: the converted uniforms).  None
    when a leaf is not a plain numeric array (the caller then converts as usual, and the
    converter reports what is wrong)."""
    if isinstance(value, Mapping):
        items = []
        for k, v in value.items():
            fp = uniform_fingerprint(v)
            if fp is None:
                return None
            items.append((k, fp))
        return ("{", tuple(items))
    if isinstance(value, (list, tuple)) and value and isinstance(value[0], Mapping):
        parts = []
        for v in value:
            fp = uniform_fingerprint(v)
            if fp is None:
                return None
            parts.append(fp)
        return ("[", tuple(parts))
    try:
        a = np.asarray(value)
    except Exception:  # noqa: BLE001 -- anything the packer will refuse with its own error
        return None
    if a.dtype.kind not in "biuf":
        return None
    # The bits, not the values: -0.0 and 0.0 (or two NaNs) pack differently.
    return (a.dtype.str, a.shape, a.tobytes())


def format_timing(lanes: int, seconds: float) -> str:
    """The `--time` line both backends print on stderr."""
    ms = seconds * 1e3
    ns = seconds * 1e9 / max(lanes, 1)
    return f"eval: {lanes} lanes in {ms:.3f} ms ({ns:.1f} ns/lane)"


def is_scalar_leaf(t: Type) -> bool:
    return isinstance(t, Scalar)
