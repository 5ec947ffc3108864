// description = "A vector expression mixing swizzles, mad and a matrix product: executors agree"
// function = "Blend"
// tags = ["semantics", "swizzle", "mul"]
// lanes = 128
// [inputs.v]
// gen = "uniform"
// range = [-2.0, 2.0]
// [inputs.m]
// gen = "uniform"
// range = [-1.0, 1.0]
// [expect]
// agree = true
// reference = "numpy-float64"
// [[compare]]
// rule = "abs 1e-5"
// source = "a 3x3 product and a mad of |terms| <= 8: a few float32 roundings of values <= 16, 2^-23 * 16 * 8 terms < 1e-5"
float3 Blend(float4 v, float3x3 m)
{
    float3 r = mul(v.xyz, m);
    return mad(r.zxy, v.www, v.yzx);
}
