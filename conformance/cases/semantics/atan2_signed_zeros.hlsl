// description = """
// atan2(y, x) at the origin: GLSL leaves it undefined, C gives +-pi for x = -0; hlslc
// returns y itself (docs/semantics.md), so the sign of y survives: compared bit for bit."""
// function = "A"
// tags = ["semantics", "atan2", "intrinsic", "zero"]
// [inputs.y]
// values = [0.0, -0.0, 0.0, -0.0]
// [inputs.x]
// values = [0.0, 0.0, -0.0, -0.0]
// [expect.values]
// return = [0.0, -0.0, 0.0, -0.0]
// [[compare]]
// rule = "bits"
// source = "hlslc defines atan2(+-0, +-0) = y (docs/semantics.md): an exact value"
// [xfail]
// glslang = "spirv-cross writes GLSL atan(y, x), which GLSL 4.30 s8.1 leaves undefined at x = y = 0 (llvmpipe returns +-3pi/4)"
float A(float y, float x)
{
    return atan2(y, x);
}
