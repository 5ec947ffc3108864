// description = """
// length of float3s with magnitudes from 1e-10 to 1e10 (no overflow of the squares in
// float32)."""
// function = "F"
// tags = ["intrinsic", "length"]
// dtypes = ["float32", "float64"]
// [inputs.v]
// gen = "loguniform"
// range = [1e-10, 10000000000.0]
// sign = "both"
// [expect]
// oracle = "intrinsics_oracles.py:length"
// [[compare]]
// rule = "ulp 6"
// source = "GLSL 4.30 s4.7.1: sqrt(dot(v, v)): the dot's relative error (3 roundings of positive terms, 1.5 ULP) halves under sqrt (0.75) plus sqrt's 4.5 ULP"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float3 v)
{
    return length(v);
}
