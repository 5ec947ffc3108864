// description = """
// log10 at the edges: log10(+-0) = -inf, negative -> NaN, log10(inf) = inf, log10(NaN) = NaN,
// log10(1) = 0, the extremes of the normal range."""
// function = "F"
// tags = ["intrinsic", "log10", "special"]
// [inputs.x]
// values = [0.0, -0.0, 1.0, -1.0, inf, -inf, nan, 1.1754944e-38, -1.1754944e-38, 3.4028235e+38, -3.4028235e+38, 0.5, -0.5, 2.0]
// [expect]
// oracle = "numpy:log10"
// [[compare]]
// rule = "ulp 3 or abs 4.7684e-7"
// source = "GLSL 4.30 s4.7.1: log/log2 3 ULP outside [0.5, 2], absolute error < 2^-21 inside"
float F(float x)
{
    return log10(x);
}
