// description = "exp2 over [-20, 20] (results 1e-6 .. 1e6)."
// function = "F"
// tags = ["intrinsic", "exp2"]
// dtypes = ["float32", "float64"]
// [inputs.x]
// gen = "uniform"
// range = [-20.0, 20.0]
// [expect]
// oracle = "numpy:exp2"
// [[compare]]
// rule = "ulp 43"
// source = "GLSL 4.30 s4.7.1: exp2 (3 + 2|x|) ULP, |x| <= 20"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float x)
{
    return exp2(x);
}
