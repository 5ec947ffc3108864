// description = "log10 = log2(x) * log10(2) (DXC's lowering) over 60 decades."
// function = "F"
// tags = ["intrinsic", "log10"]
// dtypes = ["float32", "float64"]
// [inputs.x]
// gen = "loguniform"
// range = [1e-30, 1e+30]
// sign = "+"
// [expect]
// oracle = "numpy:log10"
// [[compare]]
// rule = "ulp 4 or abs 2.4e-7"
// source = "GLSL 4.30 s4.7.1: log2's 3 ULP (abs 2^-21 in [0.5, 2], times log10(2) = 0.30: 1.5e-7) plus the product's rounding (0.5 ULP) and the constant's (0.5 ULP)"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float x)
{
    return log10(x);
}
