// description = "distance = length(a - b) on [-10, 10]."
// function = "F"
// tags = ["intrinsic", "distance"]
// dtypes = ["float32", "float64"]
// [inputs.a]
// gen = "uniform"
// range = [-10.0, 10.0]
// [inputs.b]
// gen = "uniform"
// range = [-10.0, 10.0]
// [expect]
// oracle = "intrinsics_oracles.py:distance"
// [[compare]]
// rule = "ulp 6"
// source = "GLSL 4.30 s4.7.1: the differences are correctly rounded (0.5 ULP each, relative to themselves), then as length: 0.5 + 0.75 + 4.5 < 6"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float3 a, float3 b)
{
    return distance(a, b);
}
