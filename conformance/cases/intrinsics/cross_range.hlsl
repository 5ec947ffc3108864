// description = "cross of float3s on [-1, 1]."
// function = "F"
// tags = ["intrinsic", "cross"]
// dtypes = ["float32", "float64"]
// [inputs.a]
// gen = "uniform"
// range = [-1.0, 1.0]
// [inputs.b]
// gen = "uniform"
// range = [-1.0, 1.0]
// [expect]
// oracle = "intrinsics_oracles.py:cross"
// [[compare]]
// rule = "abs 1.8e-7"
// source = "GLSL 4.30 s4.7.1: a.y b.z - a.z b.y: two products (<= 1) and a difference (<= 2), correctly rounded: 2^-24 (1 + 1 + 2) < 2.4e-7; a fused multiply-add is tighter"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
float3 F(float3 a, float3 b)
{
    return cross(a, b);
}
