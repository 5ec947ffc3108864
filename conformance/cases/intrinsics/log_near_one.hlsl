// description = "log2 in [0.5, 2], where the result is near 0 and GLSL bounds the absolute error."
// function = "F"
// tags = ["intrinsic", "log2"]
// [inputs.x]
// gen = "uniform"
// range = [0.5, 2.0]
// [expect]
// oracle = "numpy:log2"
// [[compare]]
// rule = "abs 4.7684e-7"
// source = "GLSL 4.30 s4.7.1: log2 absolute error < 2^-21 for x in [0.5, 2]"
float F(float x)
{
    return log2(x);
}
