// description = "atan over [-100.0, 100.0]."
// function = "F"
// tags = ["intrinsic", "atan", "trig"]
// dtypes = ["float32", "float64"]
// [inputs.x]
// gen = "uniform"
// range = [-100.0, 100.0]
// [expect]
// oracle = "numpy:arctan"
// [[compare]]
// rule = "abs 7.63e-6"
// source = "measured: docs/glsl.md asserts 2^-17 (worst 2.2e-6); GLSL 4.30 gives no bound"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float x)
{
    return atan(x);
}
