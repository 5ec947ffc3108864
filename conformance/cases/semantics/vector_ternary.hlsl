// description = """
// cond ? a : b with a bool3 condition selects per component (HLSL: the ternary is component-
// wise on vectors)."""
// function = "Sel"
// tags = ["semantics", "ternary", "vector"]
// [inputs.a]
// values = [[1.0, -1.0, 5.0], [0.0, 2.0, -3.0]]
// [inputs.b]
// values = [[2.0, -2.0, 5.0], [0.0, 1.0, -4.0]]
// [expect.values]
// return = [[20.0, -1.0, 50.0], [0.0, 2.0, -3.0]]
float3 Sel(float3 a, float3 b)
{
    return (a > b) ? a : b * 10.0f;
}
