// description = """
// atan2 on every pair of zeros, +-1 and NaN: atan2(+-0, +-0) = y (the intrinsic table's D3D
// rule: DXC's expansion), atan2(0, -1) = pi, atan2(-0, -1) = -pi, NaN -> NaN."""
// function = "F"
// tags = ["intrinsic", "atan2", "special"]
// cross = ["y", "x"]
// [inputs.y]
// gen = "choice"
// from = [0.0, -0.0, 1.0, -1.0, nan]
// [inputs.x]
// gen = "choice"
// from = [0.0, -0.0, 1.0, -1.0, nan]
// [expect]
// oracle = "intrinsics_oracles.py:atan2"
// [[compare]]
// rule = "abs 7.63e-6"
// source = "measured: as atan2_range"
// [xfail]
// glslang = "glslang/llvmpipe: atan(+-0, +-0) = 3pi/4 (GLSL 4.30 s8.1: undefined when x and y are both 0) and atan(y, NaN) = 0; s4.7.1 of GLSL 4.30 does not require a NaN result from a built-in given a NaN (https://registry.khronos.org/OpenGL/specs/gl/GLSLangSpec.4.30.pdf); D3D10+ propagates NaN"
float F(float y, float x)
{
    return atan2(y, x);
}
