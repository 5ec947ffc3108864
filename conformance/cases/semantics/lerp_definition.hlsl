// description = """
// HLSL defines lerp(x, y, s) = x + s * (y - x) (not mix's x * (1 - s) + y * s): lerp(1e8, 1,
// 1) in float32 is 1e8 + (1 - 1e8) = 1e8 - 1e8 = 0, and lerp(0, 1, s) is s exactly."""
// function = "L"
// tags = ["semantics", "lerp", "intrinsic"]
// [inputs.x]
// values = [100000000.0, 0.0, 2.0]
// [inputs.y]
// values = [1.0, 1.0, 4.0]
// [inputs.s]
// values = [1.0, 0.3, 0.5]
// [expect.values]
// return = [0.0, 0.30000001192092896, 3.0]
float L(float x, float y, float s)
{
    return lerp(x, y, s);
}
