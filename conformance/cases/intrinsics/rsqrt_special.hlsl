// description = """
// rsqrt at the edges (D3D11.3 rsq): rsqrt(+0) = +inf, rsqrt(-0) = -inf, negative -> NaN,
// rsqrt(inf) = 0."""
// function = "F"
// tags = ["intrinsic", "rsqrt", "special"]
// lanes = 16
// [inputs.x]
// gen = "special"
// [expect]
// oracle = "intrinsics_oracles.py:rsqrt"
// [[compare]]
// rule = "ulp 2"
// source = "GLSL 4.30 s4.7.1: inversesqrt 2 ULP on the finite lanes"
float F(float x)
{
    return rsqrt(x);
}
