// description = """
// M[i] is row i of a floatRxC (a floatC), with i varying per lane; writing M[i] replaces
// that row only."""
// function = "F"
// tags = ["matrix", "index"]
// dtypes = ["float32", "float64"]
// lanes = 64
// [inputs.m]
// gen = "uniform"
// range = [-2.0, 2.0]
// [inputs.i]
// gen = "choice"
// from = [0, 1, 2]
// [expect]
// oracle = "matrix_oracles.py:row_of"
// args = ["m", "i"]
// [[compare]]
// rule = "abs 2e-6"
// source = "derived: each component is a dot product of <= 4 float32 products of values in [-2, 2] (GLSL 4.30 s4.7.1: + and * correctly rounded): <= 8 roundings of values <= 16, 8 * 16 * 2^-24 < 8e-6; measured 1e-6 on llvmpipe, abs 2e-6 keeps a margin below the bound"
// [[compare]]
// executor = "numpy-float64"
// rule = "abs 1e-13"
// source = "float64 evaluation of the same products"
float4 F(float3x4 m, int i)
{
    return m[i];
}
