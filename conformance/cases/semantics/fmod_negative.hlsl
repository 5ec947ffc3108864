// description = """
// fmod(x, y) has the sign of x (x - y * trunc(x / y), DXC's lowering; C fmod): fmod(-5.5, 2)
// is -1.5, where a floored mod gives 0.5. Values are chosen so that the quotient is exact."""
// function = "F"
// tags = ["semantics", "fmod"]
// [inputs.x]
// values = [5.5, -5.5, 5.5, -5.5, 0.75, -0.75, 7.0, -7.0]
// [inputs.y]
// values = [2.0, 2.0, -2.0, -2.0, 0.5, 0.5, 7.0, 7.0]
// [expect.values]
// return = [1.5, -1.5, 1.5, -1.5, 0.25, -0.25, 0.0, -0.0]
// [[compare]]
// rule = "exact"
// source = "every step is exact for these inputs (quotients and products are small integers times powers of 2)"
// [xfail]
// glslang = "glslang lowers HLSL fmod to SPIR-V OpFMod / GLSL mod(), floored (x - y*floor(x/y): the sign of y), where HLSL fmod has the sign of x (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-fmod)"
float F(float x, float y)
{
    return fmod(x, y);
}
