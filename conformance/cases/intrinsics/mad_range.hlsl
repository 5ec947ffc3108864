// description = "mad(a, b, c) = a * b + c (not fused; a fused result is within the bound too) on [-1, 1]."
// function = "F"
// tags = ["intrinsic", "mad"]
// dtypes = ["float32", "float64"]
// [inputs.a]
// gen = "uniform"
// range = [-1.0, 1.0]
// [inputs.b]
// gen = "uniform"
// range = [-1.0, 1.0]
// [inputs.c]
// gen = "uniform"
// range = [-1.0, 1.0]
// [expect]
// oracle = "intrinsics_oracles.py:mad"
// [[compare]]
// rule = "abs 1.8e-7"
// source = "GLSL 4.30 s4.7.1: a product and a sum correctly rounded: 2^-24 (|ab| + |ab + c|) <= 3 * 2^-24"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float a, float b, float c)
{
    return mad(a, b, c);
}
