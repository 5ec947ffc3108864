// description = """
// mul(M, v) with M a row_major float4x4 from a cbuffer: column-vector convention on the same
// uniform."""
// function = "F"
// tags = ["matrix", "mul", "uniform", "row_major"]
// dtypes = ["float32", "float64"]
// lanes = 64
// [inputs.v]
// gen = "uniform"
// range = [-2.0, 2.0]
// [uniforms]
// M = [[0.5, 0.25, 0.0, 0.0], [-0.25, 0.5, 0.125, 0.0], [0.0, -0.125, 0.75, 0.0], [1.5, -2.0, 0.25, 1.0]]
// [expect]
// oracle = "matrix_oracles.py:uniform_times_column"
// args = ["v", "M"]
// [[compare]]
// rule = "abs 2e-6"
// source = "derived: each component is a dot product of <= 4 float32 products of values in [-2, 2] (GLSL 4.30 s4.7.1: + and * correctly rounded): <= 8 roundings of values <= 16, 8 * 16 * 2^-24 < 8e-6; measured 1e-6 on llvmpipe, abs 2e-6 keeps a margin below the bound"
// [[compare]]
// executor = "numpy-float64"
// rule = "abs 1e-13"
// source = "float64 evaluation of the same products"
cbuffer C : register(b0)
{
    row_major float4x4 M;
};

float4 F(float4 v)
{
    return mul(M, v);
}
