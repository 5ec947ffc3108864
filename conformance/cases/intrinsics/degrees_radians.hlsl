// description = "degrees(x) = x * 180/pi and radians(x) = x * pi/180 over +-1e6."
// function = "F"
// tags = ["intrinsic", "degrees", "radians"]
// dtypes = ["float32", "float64"]
// [inputs.x]
// gen = "loguniform"
// range = [1e-06, 1000000.0]
// sign = "both"
// [expect]
// oracle = "intrinsics_oracles.py:deg_rad"
// [[compare]]
// rule = "ulp 2"
// source = "GLSL 4.30 s4.7.1: a product, correctly rounded (0.5 ULP), of x and the rounded constant (0.5 ULP): 1 ULP, 2 with margin (docs/glsl.md: worst 0.69)"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
void F(float x, out float d, out float r)
{
    d = degrees(x);
    r = radians(x);
}
