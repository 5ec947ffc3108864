// description = "lerp(x, y, s) = x + s * (y - x) on [-1, 1] and s in [-0.5, 1.5]."
// function = "F"
// tags = ["intrinsic", "lerp"]
// dtypes = ["float32", "float64"]
// [inputs.x]
// gen = "uniform"
// range = [-1.0, 1.0]
// [inputs.y]
// gen = "uniform"
// range = [-1.0, 1.0]
// [inputs.s]
// gen = "uniform"
// range = [-0.5, 1.5]
// [expect]
// oracle = "intrinsics_oracles.py:lerp"
// [[compare]]
// rule = "abs 8.4e-7"
// source = "GLSL 4.30 s4.7.1: three correctly rounded ops: 2^-24 (|y - x| |s| + |s (y - x)| + |result|) <= 2^-24 (3 + 3 + 4)"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float x, float y, float s)
{
    return lerp(x, y, s);
}
