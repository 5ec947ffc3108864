// description = """
// tan on the edge values: NaN in, NaN out; +-inf -> NaN; huge arguments are left out for
// sin/cos/tan (no bound anywhere)."""
// function = "F"
// tags = ["intrinsic", "tan", "trig", "special"]
// [inputs.x]
// values = [0.0, -0.0, 1.0, -1.0, inf, -inf, nan, 0.5, -0.5, 2.0, 1e-30, -1e-30]
// [expect]
// oracle = "numpy:tan"
// [[compare]]
// rule = "ulp 16"
// source = "measured: docs/glsl.md asserts 16 ULP on llvmpipe (worst 2.5); GLSL 4.30 gives no bound"
float F(float x)
{
    return tan(x);
}
