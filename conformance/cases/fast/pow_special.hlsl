// description = "--fast=pow has no special cases: pow(0, 0) = exp2(0 * -inf) = NaN, pow(0, y > 0) = 0, pow(0, y < 0) = inf, x < 0 NaN, pow(1, y) = 1 (D3D's exp2(y * log2 x))"
// function = "F"
// tags = ["fast", "pow"]
// dtypes = ["float32", "float64"]
// executors = ["numpy", "gl"]
// fast = ["pow"]
// [inputs.x]
// values = [0.0, 0.0, 0.0, -1.0, -2.0, 1.0, 1.0, 4.0]
// [inputs.y]
// values = [0.0, 2.0, -2.0, 2.0, 0.5, 7.0, 0.0, 0.5]
// [expect.values]
// return = [nan, 0.0, inf, nan, nan, 1.0, 1.0, 2.0]
// [[compare]]
// rule = "exact"
// source = "IEEE 754 log2(0) = -inf, log2(x < 0) = NaN, 0 * inf = NaN, exp2(-inf) = 0; log2(1) = 0 and log2(4) = 2 exactly, exp2 of an integer is exact (GLSL 4.30 s4.7.1 bounds are 0 there)"
// [xfail]
// gl = "Mesa (llvmpipe 22.3) fuses exp2(y * log2(x)) back into its own pow, which returns 0 for pow(0, 0) and pow(0, -2): on GL --fast=pow leaves x = 0 to the driver (measured; docs/accuracy.md)"

float F(float x, float y)
{
    return pow(x, y);
}
