// description = "pow(x, y) for x > 0, |y * log2(x)| <= 16, against the float64 oracle"
// function = "F"
// tags = ["intrinsic", "pow"]
// dtypes = ["float32", "float64"]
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
// rule = "ulp 1"
// source = "measured: NumPy's power is within 1 ULP in float32 and float64"
// [[compare]]
// executor = "gl"
// rule = "ulp 80"
// source = "GLSL 4.30 s4.7.1: pow inherits exp2(t = y*log2 x): (3 + 2|t|) + |t|*ln2*3 + ln2*|y|*2^-21/ulp, |t| <= 16"
// [[compare]]
// executor = "glslang"
// rule = "ulp 80"
// source = "GLSL 4.30 s4.7.1 (as for gl: same driver pow)"
float F(float x, float y)
{
    return pow(x, y);
}
