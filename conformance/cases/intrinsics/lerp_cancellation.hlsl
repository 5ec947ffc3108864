// description = """
// lerp(1e8, 1, 1): HLSL's x + s * (y - x) gives 0 in float32 (1 - 1e8 rounds to -1e8), where
// GLSL's mix, x * (1 - s) + y * s, gives 1. Literal values: each step is exact or one
// rounding, by hand."""
// function = "F"
// tags = ["intrinsic", "lerp", "cancellation"]
// [inputs.x]
// values = [100000000.0, 100000000.0, 0.0, 2.0]
// [inputs.y]
// values = [1.0, 3.0, 1.0, 4.0]
// [inputs.s]
// values = [1.0, 1.0, 0.5, 0.25]
// [expect.values]
// return = [0.0, 0.0, 0.5, 2.5]
// [[compare]]
// rule = "exact"
// source = "hand evaluation of x + s (y - x) in float32: 1 - 1e8 and 3 - 1e8 both round to -1e8"
float F(float x, float y, float s)
{
    return lerp(x, y, s);
}
