// description = """
// mul(M, v) with M a float2x3 and v a float3 column vector: component i = sum_j M[i][j] *
// v[j]."""
// function = "F"
// tags = ["matrix", "mul", "column-vector"]
// dtypes = ["float32", "float64"]
// lanes = 64
// [inputs.m]
// gen = "uniform"
// range = [-2.0, 2.0]
// [inputs.v]
// gen = "uniform"
// range = [-2.0, 2.0]
// [expect]
// oracle = "matrix_oracles.py:times_column"
// args = ["m", "v"]
// [[compare]]
// rule = "abs 2e-6"
// source = "derived: each component is a dot product of <= 4 float32 products of values in [-2, 2] (GLSL 4.30 s4.7.1: + and * correctly rounded): <= 8 roundings of values <= 16, 8 * 16 * 2^-24 < 8e-6; measured 1e-6 on llvmpipe, abs 2e-6 keeps a margin below the bound"
// [[compare]]
// executor = "numpy-float64"
// rule = "abs 1e-13"
// source = "float64 evaluation of the same products"
float2 F(float2x3 m, float3 v)
{
    return mul(m, v);
}
