// description = """
// Matrix * matrix is component-wise in HLSL (the product is mul); + and scalar scaling are
// component-wise too."""
// function = "F"
// tags = ["matrix", "componentwise"]
// dtypes = ["float32", "float64"]
// lanes = 64
// [inputs.a]
// gen = "uniform"
// range = [-2.0, 2.0]
// [inputs.b]
// gen = "uniform"
// range = [-2.0, 2.0]
// [expect]
// oracle = "matrix_oracles.py:componentwise"
// args = ["a", "b"]
// [[compare]]
// rule = "abs 2e-6"
// source = "derived: each component is a dot product of <= 4 float32 products of values in [-2, 2] (GLSL 4.30 s4.7.1: + and * correctly rounded): <= 8 roundings of values <= 16, 8 * 16 * 2^-24 < 8e-6; measured 1e-6 on llvmpipe, abs 2e-6 keeps a margin below the bound"
// [[compare]]
// executor = "numpy-float64"
// rule = "abs 1e-13"
// source = "float64 evaluation of the same products"
// [xfail]
// glslang = "glslangValidator rejects the component-wise product of two float3x2 ('Could not perform requested binary operation'), which HLSL defines as component-wise (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-operators, multiplicative operators)"
void F(float3x2 a, float3x2 b, out float3x2 prod, out float3x2 sum, out float3x2 scaled)
{
    prod = a * b;
    sum = a + b;
    scaled = a * 2.0f;
}
