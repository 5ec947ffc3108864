// description = "cos over [-3.14159, 3.14159]."
// function = "F"
// tags = ["intrinsic", "cos", "trig"]
// dtypes = ["float32", "float64"]
// [inputs.x]
// gen = "uniform"
// range = [-3.14159, 3.14159]
// [expect]
// oracle = "numpy:cos"
// [[compare]]
// rule = "abs 9.54e-7"
// source = "measured: docs/glsl.md asserts 2^-20 on llvmpipe (worst 7.3e-8); GLSL 4.30 gives no bound"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float x)
{
    return cos(x);
}
