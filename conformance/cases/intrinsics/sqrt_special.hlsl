// description = "sqrt at the edges: sqrt(-0) = -0, negative -> NaN, sqrt(inf) = inf."
// function = "F"
// tags = ["intrinsic", "sqrt", "special"]
// lanes = 16
// [inputs.x]
// gen = "special"
// [expect]
// oracle = "numpy:sqrt"
// [[compare]]
// rule = "ulp 5"
// source = "GLSL 4.30 s4.7.1: 4.5 ULP (as sqrt_range)"
float F(float x)
{
    return sqrt(x);
}
