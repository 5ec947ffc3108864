// description = """
// mul(A, B) of a float4x2 and a float2x3 is their matrix product, a float4x3."""
// function = "F"
// tags = ["matrix", "mul", "product"]
// dtypes = ["float32", "float64"]
// lanes = 64
// [inputs.a]
// gen = "uniform"
// range = [-2.0, 2.0]
// [inputs.b]
// gen = "uniform"
// range = [-2.0, 2.0]
// [expect]
// oracle = "matrix_oracles.py:product"
// args = ["a", "b"]
// [[compare]]
// rule = "abs 2e-6"
// source = "derived: each component is a dot product of <= 4 float32 products of values in [-2, 2] (GLSL 4.30 s4.7.1: + and * correctly rounded): <= 8 roundings of values <= 16, 8 * 16 * 2^-24 < 8e-6; measured 1e-6 on llvmpipe, abs 2e-6 keeps a margin below the bound"
// [[compare]]
// executor = "numpy-float64"
// rule = "abs 1e-13"
// source = "float64 evaluation of the same products"
float4x3 F(float4x2 a, float2x3 b)
{
    return mul(a, b);
}
