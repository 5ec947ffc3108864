// description = "atan2(y, x) over the square [-10, 10]^2: all four quadrants."
// function = "F"
// tags = ["intrinsic", "atan2", "trig"]
// dtypes = ["float32", "float64"]
// [inputs.y]
// gen = "uniform"
// range = [-10.0, 10.0]
// [inputs.x]
// gen = "uniform"
// range = [-10.0, 10.0]
// [expect]
// oracle = "intrinsics_oracles.py:atan2"
// [[compare]]
// rule = "abs 7.63e-6"
// source = "measured: docs/glsl.md asserts 2^-17 for atan2 (worst 3.4e-6); GLSL 4.30 gives no bound"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float y, float x)
{
    return atan2(y, x);
}
