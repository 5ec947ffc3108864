// description = """
// frac(x) = x - floor(x) over a wide range; frac(-tiny) rounds to 1.0 in float32, as the
// formula does."""
// function = "F"
// tags = ["intrinsic", "frac"]
// dtypes = ["float32", "float64"]
// [inputs.x]
// gen = "loguniform"
// range = [1e-08, 10000000.0]
// sign = "both"
// [expect]
// oracle = "intrinsics_oracles.py:frac"
// [[compare]]
// rule = "ulp 1"
// source = "GLSL 4.30 s4.7.1: fract is x - floor(x); floor is exact, the subtraction correctly rounded (0.5 ULP), 1 with margin for a driver that is not"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float x)
{
    return frac(x);
}
