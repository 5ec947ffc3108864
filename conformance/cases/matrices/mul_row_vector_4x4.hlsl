// description = """
// mul(v, M) with v a float4 row vector and M a float4x4: the result is float4, component j =
// sum_i v[i] * M[i][j] (HLSL: a vector on the left is a row vector)."""
// function = "F"
// tags = ["matrix", "mul", "row-vector"]
// dtypes = ["float32", "float64"]
// lanes = 64
// [inputs.v]
// gen = "uniform"
// range = [-2.0, 2.0]
// [inputs.m]
// gen = "uniform"
// range = [-2.0, 2.0]
// [expect]
// oracle = "matrix_oracles.py:row_times"
// args = ["v", "m"]
// [[compare]]
// rule = "abs 2e-6"
// source = "derived: each component is a dot product of <= 4 float32 products of values in [-2, 2] (GLSL 4.30 s4.7.1: + and * correctly rounded): <= 8 roundings of values <= 16, 8 * 16 * 2^-24 < 8e-6; measured 1e-6 on llvmpipe, abs 2e-6 keeps a margin below the bound"
// [[compare]]
// executor = "numpy-float64"
// rule = "abs 1e-13"
// source = "float64 evaluation of the same products"
float4 F(float4 v, float4x4 m)
{
    return mul(v, m);
}
