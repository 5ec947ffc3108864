"""Integer and bool matrices: native on NumPy, arrays of row vectors on GLSL
(hlslc/passes/int_matrices.py).  Expected values come from a NumPy int64 restatement of the
HLSL rules written here (row-major `M[r][c]`, `mul` as the matrix product, integer `/`
truncating toward zero, float -> int truncating), not from our output.
"""

from __future__ import annotations

import numpy as np
import pytest
from lang_kit import check_all, glsl_valid, module, run_both

pytestmark = pytest.mark.gl

SRC = """
int2x2 Make(int x) { int2x2 m = { x, 1, 2, 3 }; return m; }
int2 F(int x) {
    int2x2 m = Make(x);
    int2x2 n = m * 2 + 1;
    n[1] = n[0] - m[1];
    n._m01 = 7;
    uint3x3 u = 5u;
    int3x2 r = { 1, 2, 3, 4, 5, 6 };
    int2x3 rt = transpose(r);
    int2x2 p = mul(m, n);
    int2 v = mul(int2(1, 2), m);
    float2x2 f = (float2x2)m * 0.5;
    int2x2 back = (int2x2)f;
    bool2x2 b = m > 1;
    int2x2 q = b ? 3 : 4;
    int2x2 d = n / 2 + abs(-m) + min(m, n);
    return int2(n[0][0] + n._m11 + v.x + u[2][1] + rt[1][2] + p[1][0] + back[1][1] + q[0][0]
                + d[1][1], n._m01 + p._m01 + (int)f[0][0]);
}
float4 PS(float4 pos : SV_Position) : SV_Target { return float4(F((int)pos.x), 0, 1); }
"""


def oracle(x: int) -> list[int]:
    m = np.array([[x, 1], [2, 3]], np.int64)
    n = m * 2 + 1
    n[1] = n[0] - m[1]
    n[0, 1] = 7
    r = np.array([[1, 2], [3, 4], [5, 6]], np.int64)
    rt = r.T
    p = m @ n
    v = np.array([1, 2]) @ m
    f = m.astype(np.float64) * 0.5
    back = np.trunc(f).astype(np.int64)
    q = np.where(m > 1, 3, 4)
    d = np.trunc(n / 2).astype(np.int64) + np.abs(-m) + np.minimum(m, n)
    return [int(n[0, 0] + n[1, 1] + v[0] + 5 + rt[1, 2] + p[1, 0] + back[1, 1] + q[0, 0]
                + d[1, 1]), int(n[0, 1] + p[0, 1] + int(f[0, 0]))]


def test_integer_matrices_on_both_backends(need_tool, tmp_path):
    x = np.array([1, -2, 3, 7, 0, -9], dtype=np.int32)
    outs = run_both(SRC, "F", {"x": x}, dtypes=("float32",))
    check_all(outs, "return", [oracle(int(v)) for v in x])
    glsl = glsl_valid(SRC, "PS", "ps_5_0", need_tool, tmp_path)
    assert "ivec2[2]" in glsl and "imat" not in glsl


def test_no_integer_matrix_leaves_the_module_unchanged():
    from hlslc.passes.int_matrices import lower_int_matrices

    m = module("float2x2 F(float2x2 a) { return a * 2; }").module
    assert lower_int_matrices(m) is m


CBUF = """
cbuffer C : register(b0) {
    int2x3 gA;                  // column_major (default): 3 registers, one per column
    row_major int3x2 gB;        // 3 registers, one per row
    uint2x2 gC[2];              // each element 2 column registers
    float gF;                   // shares the last register of gC[1] (.z)
    bool2x2 gD;
};
int2x3 Twice(int2x3 m) { return m * 2; }
int4 F(int i) {
    int2x3 a = gA;              // a whole uniform matrix as its rows
    int2x3 t = Twice(gA);       // ... as an argument
    int k = i & 1;
    return int4(a[1].z + gA[k].x * 10,                   // dynamic row, column_major
                gB[2].y + gB._m01 * 100 + gB[i % 3].x * 1000,
                (int)gC[1][0].y + (int)gC[k]._m11 * 10 + t[0][2] * 100,
                (gD[1].x ? 1 : 0) + (gD._m01 ? 10 : 0) + (int)gF);
}
float4 PS(float4 p : SV_Position) : SV_Target { return float4(F((int)p.x)); }
"""

CBUF_VALUES = {
    "gA": [[1, 2, 3], [4, 5, 6]],
    "gB": [[7, 8], [9, 10], [11, 12]],
    "gC": [[[13, 14], [15, 16]], [[17, 18], [19, 20]]],
    "gF": 2.0,
    "gD": [[True, False], [True, True]],
}


def cbuf_oracle(i: int) -> list[int]:
    """F by hand over CBUF_VALUES (HLSL M[r][c] = the nested lists' [r][c])."""
    A, B, C, D = (CBUF_VALUES[k] for k in ("gA", "gB", "gC", "gD"))
    k = i & 1
    return [A[1][2] + A[k][0] * 10,
            B[2][1] + B[0][1] * 100 + B[i % 3][0] * 1000,
            C[1][0][1] + C[k][1][1] * 10 + 2 * A[0][2] * 100,
            (1 if D[1][0] else 0) + (10 if D[0][1] else 0) + 2]


def test_integer_matrices_in_a_cbuffer_on_gl_and_numpy(need_tool, tmp_path):
    from hlslc.run import gl
    from hlslc.run.np import load_function

    m = module(CBUF).module
    i = np.array([0, 1, 2, 3, 4, 5], dtype=np.int32)
    want = np.array([cbuf_oracle(int(v)) for v in i])
    for fn in (load_function(m, "F", dtype="float32"), gl.load_function(m, "F")):
        np.testing.assert_array_equal(fn({"i": i}, CBUF_VALUES)["return"], want)
    glsl = glsl_valid(CBUF, "PS", "ps_5_0", need_tool, tmp_path)
    assert "imat" not in glsl and "ivec3[2]" in glsl


def test_integer_matrix_cbuffer_bytes_follow_the_d3d_packing():
    """The bytes the GL reader decodes: hlslc.layout's packing, checked here against the
    D3D rules by hand (column_major: one register per column; row_major: per row; a
    matrix ends without padding, so gF takes .z of gC[1]'s last column register)."""
    from hlslc.layout import layout_cbuffer, pack_cbuffer

    cb = module(CBUF).module.cbuffers[0]
    lay = layout_cbuffer(cb, "d3d")
    offsets = {mem.name: mem.offset for mem in lay.members}
    assert offsets == {"gA": 0, "gB": 48, "gC": 96, "gF": 152, "gD": 160}
    assert lay.size == 184
    words = np.frombuffer(pack_cbuffer(lay, CBUF_VALUES, poison=0xCD), dtype="<u4")
    regs = words.reshape(-1, 4)
    pad = 0xCDCDCDCD
    assert regs[0:3, :2].tolist() == [[1, 4], [2, 5], [3, 6]]      # gA columns
    assert regs[0:3, 2:].tolist() == [[pad, pad]] * 3
    assert regs[3:6, :2].tolist() == [[7, 8], [9, 10], [11, 12]]   # gB rows
    assert regs[6:10, :2].tolist() == [[13, 15], [14, 16], [17, 19], [18, 20]]
    assert regs[9, 2] == np.float32(2.0).view("<u4")                # gF
    assert regs[10:12, :2].tolist() == [[1, 1], [0, 1]]            # gD columns


def test_a_cbuffer_integer_matrix_returned_and_assigned_whole():
    src = """
    cbuffer C { row_major uint2x2 gM; int3x3 gN; };
    uint2x2 Get() { return gM; }
    int F(int x) {
        uint2x2 m; m = Get();
        int3x3 n = 0; n = gN;
        return (int)(m[1][0] + m._m01 * 10) + n[2][1] * 100 + x;
    }"""
    from hlslc.run import gl
    from hlslc.run.np import load_function

    values = {"gM": [[1, 2], [3, 4]], "gN": [[5, 6, 7], [8, 9, 10], [11, 12, 13]]}
    m = module(src).module
    x = np.array([0, 1000], dtype=np.int32)
    for fn in (load_function(m, "F", dtype="float32"), gl.load_function(m, "F")):
        np.testing.assert_array_equal(fn({"x": x}, values)["return"], [3 + 20 + 1200, 2223])



STRUCTS = """
struct S { int2x2 m; float f; row_major uint2x3 u; };
cbuffer C { S gS; int2x2 gA[2]; };
int4 F(int x) {
    S a = gS;                                        // a whole struct from the cbuffer
    S b = { 1, 2, 3, 4, 0.5, 5, 6, 7, 8, 9, 10 };    // an initializer list
    S z = (S)0;
    b.m[1] = int2(x, x + 1);                         // a row store into a field
    int2x2 k = a.m * 2;                              // a whole field read, row by row
    b.m = b.m + k;                                   // a whole field store
    z.m._m01 = 7;
    int2x2 arr[2] = gA;                              // an array of them, whole
    int2x2 loc[2] = { 1, 2, 3, 4, 5, 6, 7, 8 };
    int2x2 cp[2] = loc;
    return int4(b.m[0][0] + b.m[1][1] * 10, a.m[x & 1][1] + (int)gS.u[1][2] * 100,
                (int)b.u._m12 + z.m[0][1] + arr[1][0][1] * 1000 + cp[1][1][0] * 100,
                (int)(a.f * 4));
}
float4 PS(float4 p : SV_Position) : SV_Target { return float4(F((int)p.x)); }
"""
STRUCT_VALUES = {"gS": {"m": [[1, 2], [3, 4]], "f": 0.75, "u": [[11, 12, 13], [14, 15, 16]]},
                 "gA": [[[21, 22], [23, 24]], [[25, 26], [27, 28]]]}


def struct_oracle(x: int) -> list[int]:
    """F by hand: b.m = [[1, 2], [x, x + 1]] + 2 * gS.m; b.u = [[5, 6, 7], [8, 9, 10]]."""
    gm, gu, ga = STRUCT_VALUES["gS"]["m"], STRUCT_VALUES["gS"]["u"], STRUCT_VALUES["gA"]
    b00, b11 = 1 + 2 * gm[0][0], x + 1 + 2 * gm[1][1]
    return [b00 + b11 * 10, gm[x & 1][1] + gu[1][2] * 100,
            10 + 7 + ga[1][0][1] * 1000 + 7 * 100, int(0.75 * 4)]


def test_integer_matrices_in_structs_and_arrays_on_gl_and_numpy(need_tool, tmp_path):
    from hlslc.run import gl
    from hlslc.run.np import load_function

    m = module(STRUCTS).module
    x = np.array([0, 1, 5, -3], dtype=np.int32)
    want = np.array([struct_oracle(int(v)) for v in x])
    for fn in (load_function(m, "F", dtype="float32"), gl.load_function(m, "F")):
        np.testing.assert_array_equal(fn({"x": x}, STRUCT_VALUES)["return"], want)
    glsl = glsl_valid(STRUCTS, "PS", "ps_5_0", need_tool, tmp_path)
    assert "ivec2 m[2];" in glsl and "imat" not in glsl and "mat4" not in glsl
