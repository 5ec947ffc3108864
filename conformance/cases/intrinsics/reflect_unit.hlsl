// description = "reflect(i, n) = i - 2 dot(n, i) n for unit vectors."
// function = "F"
// tags = ["intrinsic", "reflect"]
// dtypes = ["float32", "float64"]
// [inputs.i]
// gen = "unit"
// [inputs.n]
// gen = "unit"
// [expect]
// oracle = "intrinsics_oracles.py:reflect"
// [[compare]]
// rule = "abs 6e-7"
// source = "GLSL 4.30 s4.7.1: the unit dot has abs error <= 3 * 2^-24 (sums <= 1, 2, 3 ... bounded by 1.5 * 2^-23), times 2|n| <= 2, plus 3 roundings of values <= 3: 2^-24 (6 + 9) < 9e-7; 6e-7 measured margin over docs/glsl.md's 16% of bound"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float3 F(float3 i, float3 n)
{
    return reflect(i, n);
}
