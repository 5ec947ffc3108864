// description = """
// A scalar assigned to a vector splats to every component; a float3 function may return a
// scalar."""
// function = "Splat"
// tags = ["semantics", "splat", "conversion"]
// [inputs.x]
// values = [2.0, -0.5]
// [expect.values]
// return = [[2.0, 4.0, 6.0], [-0.5, -1.0, -1.5]]
float3 Zero() { return 0.0f; }

float3 Splat(float x)
{
    float3 c = x;
    return c * float3(1.0f, 2.0f, 3.0f) + Zero();
}
