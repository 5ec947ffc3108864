// description = """
// cos on the edge values: NaN in, NaN out; +-inf -> NaN; huge arguments are left out for
// sin/cos/tan (no bound anywhere)."""
// function = "F"
// tags = ["intrinsic", "cos", "trig", "special"]
// [inputs.x]
// values = [0.0, -0.0, 1.0, -1.0, inf, -inf, nan, 0.5, -0.5, 2.0, 1e-30, -1e-30]
// [expect]
// oracle = "numpy:cos"
// [[compare]]
// rule = "abs 9.54e-7"
// source = "measured: docs/glsl.md asserts 2^-20 on llvmpipe (worst 7.3e-8); GLSL 4.30 gives no bound"
float F(float x)
{
    return cos(x);
}
