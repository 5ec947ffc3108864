// description = """
// A vector condition with scalar arms: the arms splat to the condition's shape and select
// per component: (a > b) ? 1.0 : -1.0 with a = (1, -1, 5), b = (2, -2, 5) is (-1, 1, -1)."""
// function = "Sign3"
// tags = ["semantics", "ternary", "vector", "splat"]
// [inputs.a]
// values = [[1.0, -1.0, 5.0], [0.0, 2.0, -3.0]]
// [inputs.b]
// values = [[2.0, -2.0, 5.0], [0.0, 1.0, -4.0]]
// [expect.values]
// return = [[-1.0, 1.0, -1.0], [-1.0, 1.0, 1.0]]
float3 Sign3(float3 a, float3 b)
{
    return (a > b) ? 1.0 : -1.0;
}
