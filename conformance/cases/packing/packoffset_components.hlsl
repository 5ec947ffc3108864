// description = """
// packoffset places members at named registers and components: `a` at c1.y (20), `b` at c0
// (0), `c` at c1.z (24), `d` at c2.x."""
// kind = "cbuffer"
// tags = ["packing", "packoffset"]
cbuffer Trap : register(b0)
{
    float  a : packoffset(c1.y);
    float4 b : packoffset(c0);
    float2 c : packoffset(c1.z);
    float3 d : packoffset(c2);
};
