// description = """
// pow(x, y) as D3D compilers emit it, exp2(y * log2(x)), by cases: pow(0, 2) = 0, pow(0, -1)
// = +inf, pow(0, 0) = NaN (0 * -inf), pow(-2, 2) = NaN (log2 of a negative), pow(NaN, 0) =
// NaN, pow(4, 0.5) = 2, pow(1, inf) = NaN (inf * 0)."""
// function = "P"
// tags = ["semantics", "pow", "intrinsic", "special"]
// [inputs.x]
// values = [0.0, 0.0, 0.0, -2.0, nan, 4.0, 1.0]
// [inputs.y]
// values = [2.0, -1.0, 0.0, 2.0, 0.0, 0.5, inf]
// [expect.values]
// return = [0.0, inf, nan, nan, nan, 2.0, nan]
// [[compare]]
// rule = "ulp 2"
// source = "GLSL 4.30 s4.7.1: exp2(t) is (3 + 2|t|) ULP, here |t| <= 1 for the finite lanes: 5 ULP; the special lanes are exact (NaN/inf/0); measured 0 ULP on llvmpipe, 2 kept as the margin below the bound"
// [xfail]
// glslang = "spirv-cross writes GLSL pow(), which GLSL 4.30 s8.2 leaves undefined for x = 0 with y <= 0 and for x < 0 (llvmpipe: pow(0, 0) = 0, pow(0, -1) = 0); hlslc expands pow by cases (docs/semantics.md)"
float P(float x, float y)
{
    return pow(x, y);
}
