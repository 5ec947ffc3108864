// description = "transpose of a float2x3 and a float4x4 (exact: a permutation of components)."
// function = "F"
// tags = ["intrinsic", "transpose", "matrix"]
// lanes = 16
// [inputs.m]
// gen = "uniform"
// range = [-10.0, 10.0]
// [inputs.q]
// gen = "special"
// [expect]
// oracle = "intrinsics_oracles.py:transpose_pair"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
void F(float2x3 m, float4x4 q, out float3x2 mt, out float4x4 qt)
{
    mt = transpose(m);
    qt = transpose(q);
}
