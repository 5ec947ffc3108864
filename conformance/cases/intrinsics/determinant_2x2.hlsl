// description = "determinant of float2x2 with entries in [-1, 1]."
// function = "F"
// tags = ["intrinsic", "determinant"]
// [inputs.m]
// gen = "uniform"
// range = [-1.0, 1.0]
// [expect]
// oracle = "intrinsics_oracles.py:determinant"
// [[compare]]
// rule = "abs 2.4e-7"
// source = "GLSL 4.30 s4.7.1: a d - b c: two products <= 1 and a difference <= 2, correctly rounded: 4 * 2^-24"
float F(float2x2 m)
{
    return determinant(m);
}
