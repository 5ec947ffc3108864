// description = "--fast=pow: pow(x, y) as exp2(y * log2(x)) for x > 0, |y * log2(x)| <= 16, against the float64 oracle of pow"
// function = "F"
// tags = ["fast", "pow"]
// dtypes = ["float32", "float64"]
// executors = ["numpy", "gl"]
// fast = ["pow"]
// [inputs.x]
// gen = "loguniform"
// range = [0.0625, 16.0]
// sign = "+"
// [inputs.y]
// gen = "uniform"
// range = [-4.0, 4.0]
// [expect]
// oracle = "hlslc.reference.oracles:pow_hlsl"
// [[compare]]
// executor = "numpy"
// rule = "ulp 36"
// source = "derived (hlslc/passes/fast.py): t = y*log2(x) carries log2's 1 ULP + the product's 0.5 ULP; exp2 turns a relative error d of t into ln2*|t|*d of the result, at most 2 ULP per unit of relative error: 2*ln2*16*1.5 + exp2's 1 ULP = 34.3 ULP, for float32 and float64 alike"
// [[compare]]
// executor = "gl"
// rule = "ulp 80"
// source = "GLSL 4.30 s4.7.1: exp2 3 + 2|t| ULP, log2 3 ULP, propagated as for numpy with |t| <= 16 (the bound of intrinsics/pow_positive.hlsl: GL's D3D pow is this formula for x > 0)"

float F(float x, float y)
{
    return pow(x, y);
}
