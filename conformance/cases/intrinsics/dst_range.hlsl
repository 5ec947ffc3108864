// description = "dst(a, b) = (1, a.y * b.y, a.z, b.w): one correctly rounded product, the rest copies."
// function = "F"
// tags = ["intrinsic", "dst"]
// [inputs.a]
// gen = "uniform"
// range = [-100.0, 100.0]
// [inputs.b]
// gen = "uniform"
// range = [-100.0, 100.0]
// [expect]
// oracle = "intrinsics_oracles.py:dst"
// [[compare]]
// rule = "exact"
// source = "GLSL 4.30 s4.7.1: a product is correctly rounded; the oracle's float64 product rounded to float32 is that"
float4 F(float4 a, float4 b)
{
    return dst(a, b);
}
