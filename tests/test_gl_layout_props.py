"""Acceptance 2: cbuffer layout on a real driver.

Hypothesis generates cbuffers (scalars, vectors, both matrix packings, arrays, nested structs);
random values are packed by `hlslc.layout.pack_cbuffer` with 0xCD poison in every padding
byte; a generated compute shader (the GLSL writer's accessors, through `load_function`) reads
every member and writes it to a storage buffer; the readback must equal the values bit for
bit and contain no poison.  The layouts themselves are checked against FXC/DXC rules by the
layout engineer's tests; this proves the GLSL reads exactly the bytes that layout names.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_glsl_kit import function, ld, module

from hlslc.ir import nodes as ir
from hlslc.ir.types import Array, Field, Matrix, Scalar, ScalarKind, Struct, Type, Vector
from hlslc.ir.types import array as arr_t
from hlslc.ir.types import matrix as mat_t
from hlslc.ir.types import scalar as sc_t
from hlslc.ir.types import vector as vec_t
from hlslc.run.gl import load_function

POISON_WORD = 0xCDCDCDCD
KINDS = [ScalarKind.FLOAT, ScalarKind.INT, ScalarKind.UINT, ScalarKind.BOOL]

numeric = st.one_of(
    st.sampled_from(KINDS).map(sc_t),
    st.tuples(st.sampled_from(KINDS), st.integers(1, 4)).map(lambda a: vec_t(*a)),
    st.tuples(st.integers(1, 4), st.integers(1, 4)).map(
        lambda rc: mat_t(ScalarKind.FLOAT, *rc)),
)
majors = st.sampled_from(["row", "column"])


@st.composite
def member_types(draw, structs: list, depth: int = 0):
    choice = draw(st.integers(0, 9))
    if choice < 6 or depth >= 2:
        return draw(numeric), draw(majors)
    if choice < 8:
        elem, major = draw(member_types(structs, depth + 1))
        return arr_t(elem, draw(st.integers(1, 3))), major
    nfields = draw(st.integers(1, 3))
    fields = []
    for i in range(nfields):
        t, major = draw(member_types(structs, depth + 1))
        fields.append(Field(f"f{i}", t, major=major if _has_matrix(t) else None))
    s = Struct(f"S{len(structs)}", tuple(fields))
    structs.append(s)
    return s, None


def _has_matrix(t: Type) -> bool:
    while isinstance(t, Array):
        t = t.element
    return isinstance(t, Matrix)


@st.composite
def cbuffers(draw):
    structs: list[Struct] = []
    members = []
    for i in range(draw(st.integers(1, 6))):
        t, major = draw(member_types(structs))
        members.append(ir.Var(f"m{i}", t, ir.VarKind.UNIFORM, const=True,
                              major=major if _has_matrix(t) else None, cbuffer="cbGen"))
    return structs, members, draw(st.integers(0, 2**32 - 1))


def random_value(t: Type, rng: np.random.Generator):
    if isinstance(t, Struct):
        return {f.name: random_value(f.type, rng) for f in t.fields}
    if isinstance(t, Array):
        base = t
        while isinstance(base, Array):
            base = base.element
        if isinstance(base, Struct):
            return [random_value(t.element, rng) for _ in range(t.length)]
        return np.stack([random_value(t.element, rng) for _ in range(t.length)])
    shape = {Scalar: lambda: (), Vector: lambda: (t.size,),
             Matrix: lambda: (t.rows, t.cols)}[type(t)]()
    kind = (t if isinstance(t, Scalar) else t.scalar).kind
    if kind is ScalarKind.BOOL:
        return rng.integers(0, 2, shape).astype(bool)
    bits = np.atleast_1d(rng.integers(0, 2**32, shape, dtype=np.uint64).astype(np.uint32))
    if kind is ScalarKind.FLOAT:
        # Normal, finite floats only (no NaN payloads, no denormals a driver may flush).
        exp = np.atleast_1d(rng.integers(1, 255, shape).astype(np.uint32))
        bits = (bits & np.uint32(0x807FFFFF)) | (exp << np.uint32(23))
        bits[bits == POISON_WORD] ^= 1
        return bits.view(np.float32).reshape(shape)
    bits[bits == POISON_WORD] ^= 1
    return (bits.view(np.int32) if kind is ScalarKind.INT else bits).reshape(shape)


def flatten(value, t: Type, key: str, out: dict):
    """The contract's leaves: 'p.field', 'p[0].field' for struct arrays, numeric arrays whole."""
    base = t
    while isinstance(base, Array):
        base = base.element
    if isinstance(t, Struct):
        for f in t.fields:
            flatten(value[f.name], f.type, f"{key}.{f.name}", out)
    elif isinstance(t, Array) and isinstance(base, Struct):
        for i in range(t.length):
            flatten(value[i], t.element, f"{key}[{i}]", out)
    else:
        out[key] = np.asarray(value)


def reader_module(structs, members):
    params = [ir.Param(ir.Var(f"o{i}", v.type, ir.VarKind.PARAM), ir.ParamDir.OUT)
              for i, v in enumerate(members)]
    body = [ir.Assign(ld(p.var), ld(v)) for p, v in zip(params, members, strict=True)]
    f = function("ReadAll", params, _void(), body)
    cb = ir.CBuffer("cbGen", 3, tuple(members))
    return module([f], cbuffers=[cb], structs=structs)


def _void():
    from hlslc.ir.types import VOID

    return VOID


def bits(a: np.ndarray) -> np.ndarray:
    a = np.asarray(a)
    if a.dtype == bool:
        return a.astype(np.uint32)
    return np.ascontiguousarray(a).view(np.uint32)


@pytest.mark.gl
@settings(max_examples=200)
@given(cbuffers())
def test_every_member_reads_back_bit_exact(case):
    structs, members, seed = case
    rng = np.random.default_rng(seed)
    values = {v.name: random_value(v.type, rng) for v in members}
    ev = load_function(reader_module(structs, members), "ReadAll")
    got = ev({}, values)
    expected: dict = {}
    for i, v in enumerate(members):
        flatten(values[v.name], v.type, f"o{i}", expected)
    assert sorted(got) == sorted(expected)
    for key, want in expected.items():
        g = got[key][0]
        assert not np.any(bits(g) == POISON_WORD), f"{key} read padding (poison)"
        np.testing.assert_array_equal(bits(g), bits(want), err_msg=key)


@pytest.mark.gl
def test_padding_really_is_poisoned_and_unread():
    """A float after a float3 array element and a row_major float2x3 tail: the bytes exist
    in the buffer as poison, and the shader still returns only the values."""
    f3 = vec_t(ScalarKind.FLOAT, 3)
    members = [ir.Var("a", arr_t(f3, 2), ir.VarKind.UNIFORM, True, cbuffer="cbGen"),
               ir.Var("b", sc_t(ScalarKind.FLOAT), ir.VarKind.UNIFORM, True, cbuffer="cbGen"),
               ir.Var("m", mat_t(ScalarKind.FLOAT, 2, 3), ir.VarKind.UNIFORM, True,
                      major="row", cbuffer="cbGen"),
               ir.Var("c", sc_t(ScalarKind.FLOAT), ir.VarKind.UNIFORM, True, cbuffer="cbGen")]
    from hlslc.layout import layout_cbuffer, pack_cbuffer

    cb = ir.CBuffer("cbGen", 3, tuple(members))
    lay = layout_cbuffer(cb)
    offsets = [m.offset for m in lay.members]
    assert offsets == [0, 28, 32, 60]  # b fills a[1]'s register; c the matrix tail
    values = {"a": np.arange(6, dtype=np.float32).reshape(2, 3), "b": 7.0,
              "m": np.arange(6, dtype=np.float32).reshape(2, 3) + 10, "c": 99.0}
    data = pack_cbuffer(lay, values, poison=0xCD)
    assert data[12:16] == b"\xcd" * 4
    ev = load_function(reader_module([], members), "ReadAll")
    got = ev({}, values)
    np.testing.assert_array_equal(got["o0"][0], values["a"])
    assert got["o1"][0] == 7.0 and got["o3"][0] == 99.0
    np.testing.assert_array_equal(got["o2"][0], values["m"])
