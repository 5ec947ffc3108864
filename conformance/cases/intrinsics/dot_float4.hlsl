// description = "dot of float4s on [-1, 1] (D3D sums the products in component order)."
// function = "F"
// tags = ["intrinsic", "dot"]
// dtypes = ["float32", "float64"]
// [inputs.a]
// gen = "uniform"
// range = [-1.0, 1.0]
// [inputs.b]
// gen = "uniform"
// range = [-1.0, 1.0]
// [expect]
// oracle = "intrinsics_oracles.py:dot"
// [[compare]]
// rule = "abs 6e-7"
// source = "GLSL 4.30 s4.7.1: 4 products and 3 sums, each correctly rounded, of values <= 4: 7 * 2^-24 * 4 < 1.7e-6; the partial sums are <= 1, 2, 3, 4: (1 + 1 + 2 + 3 + 4 + ...) 2^-24 ~ 6e-7"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float4 a, float4 b)
{
    return dot(a, b);
}
