// description = """
// mul(v, M) (row vector), mul(M, v) (column vector) and mul(A, B) for float3x4/float4x3 shapes
// on [-1, 1]."""
// function = "F"
// tags = ["intrinsic", "mul", "matrix"]
// dtypes = ["float32", "float64"]
// [inputs.v]
// gen = "uniform"
// range = [-1.0, 1.0]
// [inputs.m]
// gen = "uniform"
// range = [-1.0, 1.0]
// [inputs.b]
// gen = "uniform"
// range = [-1.0, 1.0]
// [expect]
// oracle = "intrinsics_oracles.py:mul_three"
// [[compare]]
// rule = "abs 6e-7"
// source = "GLSL 4.30 s4.7.1: dot products of 3 or 4 terms <= 1, each product and sum correctly rounded: (1 + 2 + 3 + 4 + 4) 2^-24 < 9e-7; 6e-7 with the partial sums <= 3"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-14"
// source = "measured: in float64 the NumPy backend differs from the float64 oracle only by the order of its roundings (2^-53 each) and libm's last bit; a float32 bound would be meaningless here"
void F(float3 v, float3x4 m, float4x3 b, out float4 vm, out float4 mv, out float3x3 mm)
{
    vm = mul(v, m);
    mv = mul(b, v);
    mm = mul(m, b);
}
