// description = "rcp = 1 / x over 60 decades, both signs."
// function = "F"
// tags = ["intrinsic", "rcp"]
// dtypes = ["float32", "float64"]
// [inputs.x]
// gen = "loguniform"
// range = [1e-30, 1e+30]
// sign = "both"
// [expect]
// oracle = "intrinsics_oracles.py:rcp"
// [[compare]]
// rule = "ulp 3"
// source = "GLSL 4.30 s4.7.1: 1/x is a division, 2.5 ULP"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float x)
{
    return rcp(x);
}
