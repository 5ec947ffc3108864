// description = """
// reflect of unit vectors grazing the surface (|cos| <= 1e-3): the result is nearly the
// incident vector; the tiny dot must not be lost."""
// function = "F"
// tags = ["intrinsic", "reflect", "grazing"]
// dtypes = ["float32", "float64"]
// [inputs.i]
// gen = "grazing"
// normal = [0.0, 1.0, 0.0]
// max_cos = 0.001
// [inputs.n]
// gen = "const"
// value = [0.0, 1.0, 0.0]
// [expect]
// oracle = "intrinsics_oracles.py:reflect"
// [[compare]]
// rule = "abs 6e-7"
// source = "GLSL 4.30 s4.7.1: as reflect_unit: the dot's abs error <= 1.5 * 2^-23, times 2, plus 3 roundings of values <= 1"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float3 F(float3 i, float3 n)
{
    return reflect(i, n);
}
