// description = "log2 over 60 decades of positive float32 values (and [0.5, 2], where the bound is absolute)."
// function = "F"
// tags = ["intrinsic", "log2"]
// dtypes = ["float32", "float64"]
// [inputs.x]
// gen = "loguniform"
// range = [1e-30, 1e+30]
// sign = "+"
// [expect]
// oracle = "numpy:log2"
// [[compare]]
// rule = "ulp 3 or abs 4.7684e-7"
// source = "GLSL 4.30 s4.7.1: log/log2 3 ULP outside [0.5, 2], absolute error < 2^-21 inside"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float x)
{
    return log2(x);
}
