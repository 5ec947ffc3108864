// description = """
// atan on the edge values: NaN in, NaN out; atan(+-inf) = +-pi/2; huge arguments are left out
// for sin/cos/tan (no bound anywhere)."""
// function = "F"
// tags = ["intrinsic", "atan", "trig", "special"]
// [inputs.x]
// values = [0.0, -0.0, 1.0, -1.0, inf, -inf, nan, 0.5, -0.5, 2.0, 1e-30, -1e-30]
// [expect]
// oracle = "numpy:arctan"
// [[compare]]
// rule = "abs 7.63e-6"
// source = "measured: docs/glsl.md asserts 2^-17 (worst 2.2e-6); GLSL 4.30 gives no bound"
// [xfail]
// glslang = "llvmpipe atan(NaN) = 0; s4.7.1 of GLSL 4.30 does not require a NaN result from a built-in given a NaN (https://registry.khronos.org/OpenGL/specs/gl/GLSLangSpec.4.30.pdf); D3D10+ propagates NaN"
float F(float x)
{
    return atan(x);
}
