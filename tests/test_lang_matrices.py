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
