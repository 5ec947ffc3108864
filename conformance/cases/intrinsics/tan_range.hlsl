// description = "tan over [-1.5, 1.5]."
// function = "F"
// tags = ["intrinsic", "tan", "trig"]
// dtypes = ["float32", "float64"]
// [inputs.x]
// gen = "uniform"
// range = [-1.5, 1.5]
// [expect]
// oracle = "numpy:tan"
// [[compare]]
// rule = "ulp 16"
// source = "measured: docs/glsl.md asserts 16 ULP on llvmpipe (worst 2.5); GLSL 4.30 gives no bound"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float x)
{
    return tan(x);
}
