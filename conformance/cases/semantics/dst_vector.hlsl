// description = """
// dst(a, b) = (1, a.y * b.y, a.z, b.w) (HLSL reference: the distance vector for attenuation,
// a = (_, d^2, d^2, _), b = (_, 1/d, _, 1/d))."""
// function = "D"
// tags = ["semantics", "dst", "intrinsic"]
// [inputs.a]
// values = [[9.0, 4.0, 4.0, 7.0]]
// [inputs.b]
// values = [[3.0, 0.5, 6.0, 0.5]]
// [expect.values]
// return = [[1.0, 2.0, 4.0, 0.5]]
float4 D(float4 a, float4 b)
{
    return dst(a, b);
}
