// description = "smoothstep(a, b, x) with a < b: t = saturate((x - a) / (b - a)); t * t * (3 - 2t)."
// function = "F"
// tags = ["intrinsic", "smoothstep"]
// dtypes = ["float32", "float64"]
// [inputs.a]
// gen = "uniform"
// range = [-2.0, 0.0]
// [inputs.b]
// gen = "uniform"
// range = [0.5, 2.0]
// [inputs.x]
// gen = "uniform"
// range = [-3.0, 3.0]
// [expect]
// oracle = "intrinsics_oracles.py:smoothstep"
// [[compare]]
// rule = "abs 1e-6"
// source = "GLSL 4.30 s4.7.1: t has 3.5 ULP (two subtractions, a division of 2.5 ULP), |dh/dt| <= 1.5, and four roundings of values <= 3: 1.5 * 3.5 * 2^-24 + 4 * 3 * 2^-24 < 1e-6"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float F(float a, float b, float x)
{
    return smoothstep(a, b, x);
}
