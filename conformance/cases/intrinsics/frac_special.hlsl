// description = "frac on edge values: frac(+-inf) = inf - inf = NaN, frac(NaN) = NaN, frac(-0) = 0."
// function = "F"
// tags = ["intrinsic", "frac", "special"]
// lanes = 16
// [inputs.x]
// gen = "special"
// [expect]
// oracle = "intrinsics_oracles.py:frac"
// [[compare]]
// rule = "ulp 1"
// source = "GLSL 4.30 s4.7.1: x - floor(x), one correctly rounded subtraction"
float F(float x)
{
    return frac(x);
}
