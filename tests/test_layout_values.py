"""The packer and the value normalizer: byte-exact packing worked out by hand with `struct`,
HLSL math order for matrices of both majors, poison in padding, and the errors users see."""

from __future__ import annotations

import struct as st

import numpy as np
import pytest
from test_layout_support import cbuffer, struct

from hlslc.ir.types import FLOAT, INT, ScalarKind, array, matrix, vector
from hlslc.layout import layout_cbuffer, pack_cbuffer, unpack_cbuffer
from hlslc.values import normalize_values

P = b"\xcd"  # the default poison


def f32(*xs):
    return st.pack(f"<{len(xs)}f", *xs)


def test_pack_array_tail_bytes():
    # float3 a @0; int b[3] @16, stride 16; float3 c @52 (in b[2]'s register tail).
    lay = layout_cbuffer(cbuffer("CB", "float3 a", "int b[3]", "float3 c"))
    data = pack_cbuffer(lay, {"a": [1, 2, 3], "b": [7, -8, 9], "c": np.array([4, 5, 6])})
    expect = (f32(1, 2, 3) + P * 4 + st.pack("<i", 7) + P * 12 + st.pack("<i", -8) + P * 12
              + st.pack("<i", 9) + f32(4, 5, 6))
    assert data == expect and len(data) == 64


def test_pack_column_major_stores_columns():
    # M = [[1,2,3],[4,5,6]] (float2x3, math order).  column_major: 3 columns of 2, each in its
    # own register: (1,4) @0, (2,5) @16, (3,6) @32; then f @40 in the last register's tail.
    lay = layout_cbuffer(cbuffer("CB", "float2x3 M", "float f"))
    data = pack_cbuffer(lay, {"M": [[1, 2, 3], [4, 5, 6]], "f": 9})
    assert data == f32(1, 4) + P * 8 + f32(2, 5) + P * 8 + f32(3, 6) + f32(9) + P * 4


def test_pack_row_major_stores_rows():
    lay = layout_cbuffer(cbuffer("CB", "row_major float2x3 M", "float f"))
    data = pack_cbuffer(lay, {"M": [[1, 2, 3], [4, 5, 6]], "f": 9})
    assert data == f32(1, 2, 3) + P * 4 + f32(4, 5, 6) + f32(9)


def test_pack_float4x3_column_major_three_registers():
    # float4x3 column_major: 3 registers of 4 floats (column c = M[:, c]).
    m = np.arange(12, dtype=np.float32).reshape(4, 3)
    lay = layout_cbuffer(cbuffer("CB", "float4x3 M"))
    data = pack_cbuffer(lay, {"M": m})
    assert data == f32(*m[:, 0]) + f32(*m[:, 1]) + f32(*m[:, 2])


def test_pack_struct_array_keys_and_poison():
    light = struct("Light", "float3 Strength", "float FalloffStart", "float3 Direction",
                   "float FalloffEnd", "float3 Position", "float SpotPower")
    lay = layout_cbuffer(cbuffer("cbPass", "float gNearZ", "Light gLights[2]",
                                 structs={"Light": light}))
    one = {"Strength": [1, 1, 1], "FalloffStart": 1, "Direction": [0, -1, 0], "FalloffEnd": 10,
           "Position": [0, 0, 0], "SpotPower": 64}
    values = {"gNearZ": 0.5, "gLights[0]": one, "gLights[1].Strength": [2, 2, 2],
              "gLights[1].FalloffStart": 2, "gLights[1].Direction": [1, 0, 0],
              "gLights[1].FalloffEnd": 20, "gLights[1].Position": [3, 4, 5],
              "gLights[1].SpotPower": 8}
    data = pack_cbuffer(lay, values, poison=0x7F)
    assert data[:16] == f32(0.5) + b"\x7f" * 12
    assert data[16:64] == f32(1, 1, 1, 1, 0, -1, 0, 10, 0, 0, 0, 64)
    assert data[64 + 32:64 + 48] == f32(3, 4, 5, 8)
    back = unpack_cbuffer(lay, data)
    assert back["gLights"][1]["Position"].tolist() == [3, 4, 5]
    assert back["gNearZ"].shape == () and back["gNearZ"].dtype == np.float32


def test_pack_bools_ints_doubles():
    lay = layout_cbuffer(cbuffer("CB", "bool2 b", "uint u", "double d", "int2 i"))
    data = pack_cbuffer(lay, {"b": [True, False], "u": 0xFFFFFFFF, "d": 0.1, "i": [-1, 2]})
    # b @0 (8) | u @8 | d needs 8-byte alignment -> @16 | int2 @24
    assert data == (st.pack("<II", 1, 0) + st.pack("<I", 0xFFFFFFFF) + P * 4 + st.pack("<d", 0.1)
                    + st.pack("<ii", -1, 2))


def test_normalize_shapes_and_dtypes():
    members = [("w", array(FLOAT, 3)), ("m", matrix(ScalarKind.FLOAT, 2, 3)),
               ("v", vector(ScalarKind.UINT, 2)), ("k", INT)]
    out = normalize_values(members, {"w": [1, 2, 3], "m": np.ones((2, 3)), "v": [1, 2], "k": 3})
    assert out["w"].shape == (3,) and out["w"].dtype == np.float32
    assert out["m"].shape == (2, 3)
    assert out["v"].dtype == np.uint32 and out["k"].shape == () and out["k"].dtype == np.int32
    part = normalize_values(members, {"w[1]": 5}, partial=True)
    assert part["w"].tolist() == [0, 5, 0] and part["m"].sum() == 0


@pytest.mark.parametrize("given,message", [
    ({"w": [1, 2]}, "'w' expects float values of shape (3,); got shape (2,)"),
    ({"w": [1, 2, 3], "m": [[1, 2], [3, 4]]},
     "'m' expects float2x3 values of shape (2, 3); got shape (2, 2)"),
    ({"w": [1, 2, 3], "m": np.eye(2, 3), "k": 1.5}, "'k' expects int values of shape (); got "
                                                   "non-integral"),
    ({"w": [1, 2, 3], "m": np.eye(2, 3), "k": 2**40}, "out of range"),
    ({"w": [1, 2, 3], "m": np.eye(2, 3), "k": 1, "zz": 0}, "unknown uniform 'zz'"),
    ({"w": [1, 2, 3], "m": np.eye(2, 3)}, "missing value for uniform 'k' (int of shape ())"),
    ({"w": [1, 2, 3], "w[0]": 1, "m": np.eye(2, 3), "k": 1}, "'w[0]' is given more than once"),
    ({"w[3]": 1}, "'w[3]': index out of range (size 3)"),
    ({"w.x": 1}, "has no field 'x'"),
    ({"w[": 1}, "bad uniform key"),
    ({"w": "abc"}, "expects float values"),
])
def test_normalize_errors_name_member_and_shape(given, message):
    members = [("w", array(FLOAT, 3)), ("m", matrix(ScalarKind.FLOAT, 2, 3)), ("k", INT)]
    with pytest.raises(ValueError) as exc:
        normalize_values(members, given)
    assert message in str(exc.value)


def test_pack_errors_name_cbuffer_member():
    lay = layout_cbuffer(cbuffer("cbPerObject", "float4x4 gWorld"))
    with pytest.raises(ValueError, match=r"cbuffer 'cbPerObject' member 'gWorld' expects float4x4 "
                                         r"values of shape \(4, 4\)"):
        pack_cbuffer(lay, {"gWorld": np.eye(3)})
    with pytest.raises(ValueError, match="missing value for cbuffer 'cbPerObject' member "
                                         "'gWorld'"):
        pack_cbuffer(lay, {})
    assert pack_cbuffer(lay, {}, partial=True) == bytes(64)


def test_struct_errors():
    s = struct("Mat", "float4 a", "float r")
    members = [("g", s.__class__(s.name, s.fields))]
    with pytest.raises(ValueError, match="struct Mat has no field 'q'"):
        normalize_values(members, {"g": {"a": [0, 0, 0, 0], "q": 1}})
    with pytest.raises(ValueError, match="'g' is a struct Mat: give a dict"):
        normalize_values(members, {"g": [1, 2]})
