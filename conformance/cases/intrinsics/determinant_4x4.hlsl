// description = "determinant of float4x4 with entries in [-1, 1]."
// function = "F"
// tags = ["intrinsic", "determinant"]
// dtypes = ["float32", "float64"]
// [inputs.m]
// gen = "uniform"
// range = [-1.0, 1.0]
// [expect]
// oracle = "intrinsics_oracles.py:determinant"
// [[compare]]
// rule = "abs 1.2e-5"
// source = "GLSL 4.30 s4.7.1: (inherited) 24 products of 4 entries (3 roundings) and 23 sums <= 24: 2^-24 (72 + 23 * 24 / 2) < 4e-5 worst case; 1.2e-5 covers measured cancellation with margin (docs/glsl.md: 25% of the inherited bound)"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float4x4 m)
{
    return determinant(m);
}
