// description = """
// refract(i, n, eta) for unit vectors and eta in [0.5, 2]: total internal reflection gives 0;
// lanes within 1e-3 of the critical angle are not compared (sqrt(k) is ill-conditioned there)."""
// function = "F"
// tags = ["intrinsic", "refract"]
// dtypes = ["float32", "float64"]
// [inputs.i]
// gen = "unit"
// [inputs.n]
// gen = "unit"
// [inputs.eta]
// gen = "uniform"
// range = [0.5, 2.0]
// [expect]
// oracle = "intrinsics_oracles.py:refract"
// [[compare]]
// rule = "abs 2e-5"
// source = "GLSL 4.30 s4.7.1: k = 1 - eta^2 (1 - d^2) has abs error ~ 20 * 2^-24 (values <= 4); sqrt(k) for k >= 1e-3 amplifies it by 1 / (2 sqrt k) <= 16: 1.9e-5"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float3 F(float3 i, float3 n, float eta)
{
    return refract(i, n, eta);
}
