// description = "sqrt over 60 decades."
// function = "F"
// tags = ["intrinsic", "sqrt"]
// dtypes = ["float32", "float64"]
// [inputs.x]
// gen = "loguniform"
// range = [1e-30, 1e+30]
// sign = "+"
// [expect]
// oracle = "numpy:sqrt"
// [[compare]]
// rule = "ulp 5"
// source = "GLSL 4.30 s4.7.1: sqrt inherits 1/inversesqrt: 2 + 2.5 = 4.5 ULP"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float x)
{
    return sqrt(x);
}
