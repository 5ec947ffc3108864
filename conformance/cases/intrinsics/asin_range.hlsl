// description = "asin over [-1.0, 1.0]."
// function = "F"
// tags = ["intrinsic", "asin", "trig"]
// dtypes = ["float32", "float64"]
// [inputs.x]
// gen = "uniform"
// range = [-1.0, 1.0]
// [expect]
// oracle = "numpy:arcsin"
// [[compare]]
// rule = "abs 4.8828e-4"
// source = "measured: docs/glsl.md asserts 2^-11 (Mesa's polynomial, worst 3.9e-4); GLSL 4.30 gives no bound"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float x)
{
    return asin(x);
}
