// description = """
// Luna's chain mul(mul(float4(p, 1), gWorld), gViewProj) with both matrices from a cbuffer
// (column_major by default)."""
// function = "F"
// tags = ["matrix", "mul", "uniform"]
// dtypes = ["float32", "float64"]
// lanes = 64
// [inputs.p]
// gen = "uniform"
// range = [-3.0, 3.0]
// [uniforms]
// gWorld = [[0.5, 0.25, 0.0, 0.0], [-0.25, 0.5, 0.125, 0.0], [0.0, -0.125, 0.75, 0.0], [1.5, -2.0, 0.25, 1.0]]
// gViewProj = [[1.25, 0.0, 0.0, 0.0], [0.0, 1.5, 0.0, 0.0], [0.0, 0.0, 1.0, 1.0], [0.0, 0.0, -0.125, 0.0]]
// [expect]
// oracle = "matrix_oracles.py:transform_chain"
// args = ["p", "gWorld", "gViewProj"]
// [[compare]]
// rule = "abs 2e-6"
// source = "derived: each component is a dot product of <= 4 float32 products of values in [-2, 2] (GLSL 4.30 s4.7.1: + and * correctly rounded): <= 8 roundings of values <= 16, 8 * 16 * 2^-24 < 8e-6; measured 1e-6 on llvmpipe, abs 2e-6 keeps a margin below the bound"
// [[compare]]
// executor = "numpy-float64"
// rule = "abs 1e-13"
// source = "float64 evaluation of the same products"
cbuffer cbPerObject : register(b0)
{
    float4x4 gWorld;
    float4x4 gViewProj;
};

float4 F(float3 p)
{
    return mul(mul(float4(p, 1.0f), gWorld), gViewProj);
}
