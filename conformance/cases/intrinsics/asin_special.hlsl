// description = """
// asin on the edge values: NaN in, NaN out; outside [-1, 1] NaN; huge arguments are left out
// for sin/cos/tan (no bound anywhere)."""
// function = "F"
// tags = ["intrinsic", "asin", "trig", "special"]
// [inputs.x]
// values = [0.0, -0.0, 1.0, -1.0, inf, -inf, nan, 0.5, -0.5, 2.0, 1e-30, -1e-30]
// [expect]
// oracle = "numpy:arcsin"
// [[compare]]
// rule = "abs 4.8828e-4"
// source = "measured: docs/glsl.md asserts 2^-11 (Mesa's polynomial, worst 3.9e-4); GLSL 4.30 gives no bound"
float F(float x)
{
    return asin(x);
}
