// description = """
// Swizzle l-values write only the named components, in the named order: v.zx = (1, 2) sets z
// = 1 and x = 2; v.y += 3 updates y alone."""
// function = "W"
// tags = ["semantics", "swizzle", "lvalue"]
// [inputs.v]
// values = [[10.0, 20.0, 30.0, 40.0], [-1.0, -2.0, -3.0, -4.0]]
// [expect.values]
// return = [[2.0, 23.0, 1.0, 40.0], [2.0, 1.0, 1.0, -4.0]]
float4 W(float4 v)
{
    v.zx = float2(1.0f, 2.0f);
    v.y += 3.0f;
    return v;
}
