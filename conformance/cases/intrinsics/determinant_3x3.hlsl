// description = "determinant of float3x3 with entries in [-1, 1]."
// function = "F"
// tags = ["intrinsic", "determinant"]
// dtypes = ["float32", "float64"]
// [inputs.m]
// gen = "uniform"
// range = [-1.0, 1.0]
// [expect]
// oracle = "intrinsics_oracles.py:determinant"
// [[compare]]
// rule = "abs 2e-6"
// source = "GLSL 4.30 s4.7.1: (inherited) 6 products of 3 entries <= 1 (2 roundings each) and 5 sums <= 6: 2^-24 (12 + 21) = 2e-6"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float3x3 m)
{
    return determinant(m);
}
