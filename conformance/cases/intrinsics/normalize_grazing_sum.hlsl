// description = """
// normalize(l + v) for unit l and v nearly opposite (|l + v| down to 1e-3): Blinn-Phong's half
// vector at grazing light, where the sum cancels."""
// function = "F"
// tags = ["intrinsic", "normalize", "grazing", "half-vector"]
// dtypes = ["float32", "float64"]
// [inputs.l]
// gen = "unit"
// [inputs.v]
// gen = "unit"
// [expect]
// oracle = "intrinsics_oracles.py:normalize_sum"
// [[compare]]
// rule = "abs 2e-6"
// source = "GLSL 4.30 s4.7.1: the sum's components carry 2^-24 abs error each (|l + v| >= 1e-3 after the oracle's mask); normalize divides it by |l + v| >= 0.05 here: 2^-24 / 0.05 * 3 (components) + normalize's 3.25 ULP < 2e-6"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float3 F(float3 l, float3 v)
{
    return normalize(l + v);
}
