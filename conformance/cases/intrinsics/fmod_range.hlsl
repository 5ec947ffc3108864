// description = """
// fmod(x, y) = x - y trunc(x / y) (sign of x) for |x / y| < 256, both signs; lanes whose
// quotient is within 1e-4 of an integer are not compared (the lowering rounds x / y first)."""
// function = "F"
// tags = ["intrinsic", "fmod"]
// [inputs.x]
// gen = "uniform"
// range = [-100.0, 100.0]
// [inputs.y]
// gen = "choice"
// from = [0.5, 0.75, 1.0, 3.0, 7.0, 10.0, -0.5, -3.0, -7.0]
// [expect]
// oracle = "intrinsics_oracles.py:fmod"
// [[compare]]
// rule = "abs 4e-4"
// source = "GLSL 4.30 s4.7.1: x / y has 2.5 ULP, at |x / y| < 256 that is 2.5 * 2^-16 of the quotient, times |y| <= 10: 3.8e-4, plus roundings of the product"
// [xfail]
// glslang = "glslang lowers HLSL fmod to GLSL mod() (floored: the sign of y), where HLSL fmod has the sign of x (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-fmod)"
float F(float x, float y)
{
    return fmod(x, y);
}
