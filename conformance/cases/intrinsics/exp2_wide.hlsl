// description = "exp2 over [-125, 127]: results from near the smallest normal to near the largest float32."
// function = "F"
// tags = ["intrinsic", "exp2"]
// [inputs.x]
// gen = "uniform"
// range = [-125.0, 127.0]
// [expect]
// oracle = "numpy:exp2"
// [[compare]]
// rule = "ulp 257"
// source = "GLSL 4.30 s4.7.1: exp2 (3 + 2|x|) ULP, |x| <= 127"
float F(float x)
{
    return exp2(x);
}
