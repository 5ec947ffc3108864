// description = """
// dot of a unit normal and unit vectors within 1e-3 of perpendicular: a result near 0 from
// terms near 1 (cancellation), where a relative rule would be meaningless."""
// function = "F"
// tags = ["intrinsic", "dot", "grazing"]
// dtypes = ["float32", "float64"]
// [inputs.n]
// gen = "const"
// value = [0.0, 0.0, 1.0]
// [inputs.l]
// gen = "grazing"
// max_cos = 0.001
// [expect]
// oracle = "intrinsics_oracles.py:dot"
// [[compare]]
// rule = "abs 2.4e-7"
// source = "GLSL 4.30 s4.7.1: 3 correctly rounded products of unit components and 2 sums with partial sums <= 1: 2^-24 (1 + 1 + 1 + 1) = 2.4e-7"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float3 n, float3 l)
{
    return dot(n, l);
}
