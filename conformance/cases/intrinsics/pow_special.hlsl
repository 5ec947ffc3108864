// description = """
// pow = exp2(y * log2(x)) (the intrinsic table's D3D rule) on every pair of edge values:
// pow(0, 0) = NaN, pow(x < 0, y) = NaN, pow(0, y > 0) = 0, pow(0, y < 0) = inf, pow(1, inf) =
// NaN."""
// function = "F"
// tags = ["intrinsic", "pow", "special", "nan"]
// cross = ["x", "y"]
// [inputs.x]
// gen = "choice"
// from = [0.0, -0.0, 1.0, -1.0, inf, -inf, nan, 1.1754944e-38, -1.1754944e-38, 3.4028235e+38, -3.4028235e+38, 0.5, -0.5, 2.0]
// [inputs.y]
// gen = "choice"
// from = [0.0, -0.0, 1.0, -1.0, inf, -inf, nan, 1.1754944e-38, -1.1754944e-38, 3.4028235e+38, -3.4028235e+38, 0.5, -0.5, 2.0]
// [expect]
// oracle = "intrinsics_oracles.py:pow_d3d"
// [[compare]]
// rule = "ulp 600"
// source = "GLSL 4.30 s4.7.1: pow inherits exp2(t = y log2 x): (3 + 2|t|) + |t| ln2 3 ULP, |t| <= 128 on the finite lanes"
// [xfail]
// glslang = "glslang emits GLSL pow(), undefined for x < 0 and for x = 0, y <= 0 (GLSL 4.30 s8.2); llvmpipe returns 0 there, where D3D's exp2(y log2 x) gives NaN or inf"
float F(float x, float y)
{
    return pow(x, y);
}
