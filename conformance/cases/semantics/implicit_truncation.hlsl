// description = """
// A float4 assigned to a float3 keeps its first three components (implicit truncation, with
// a warning)."""
// function = "T"
// tags = ["semantics", "truncation", "conversion"]
// [inputs.v]
// values = [[1.0, 2.0, 3.0, 4.0]]
// [expect.values]
// return = [[1.0, 2.0, 3.0]]
float3 T(float4 v)
{
    float3 r = v;
    return r;
}
