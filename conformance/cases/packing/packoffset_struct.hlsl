// description = """
// A struct member at packoffset(c2) and a float4 at c0: the struct occupies register 2 on;
// register 1 is never read."""
// kind = "cbuffer"
// tags = ["packing", "packoffset"]
struct S
{
    float  a;
    float3 b;
};

cbuffer Trap : register(b0)
{
    S      s : packoffset(c2);
    float4 v : packoffset(c0);
};
