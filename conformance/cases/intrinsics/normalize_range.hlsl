// description = "normalize(v) = v * rsqrt(dot(v, v)) for magnitudes from 1e-10 to 1e10."
// function = "F"
// tags = ["intrinsic", "normalize"]
// dtypes = ["float32", "float64"]
// [inputs.v]
// gen = "loguniform"
// range = [1e-10, 10000000000.0]
// sign = "both"
// [expect]
// oracle = "intrinsics_oracles.py:normalize"
// [[compare]]
// rule = "ulp 5 or abs 1e-7"
// source = "GLSL 4.30 s4.7.1: inversesqrt 2 ULP, the dot's 1.5 ULP halved (0.75), the product 0.5: 3.25 ULP of each component, 5 with margin; abs for components near 0 (error relative to |v|: 3.25 * 2^-24)"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float3 F(float3 v)
{
    return normalize(v);
}
