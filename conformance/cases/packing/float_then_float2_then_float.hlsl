// description = """
// float a (0), float2 b fits at 4..12, float c at 12: one register for all three; float3 d
// then starts at 16."""
// kind = "cbuffer"
// tags = ["packing", "float"]
cbuffer Trap : register(b0)
{
    float  a;
    float2 b;
    float  c;
    float3 d;
};
