// description = """
// A float3 after a float2 does not fit in the register's remaining 8 bytes: `b` starts at 16,
// and `c` shares its register at 28."""
// kind = "cbuffer"
// tags = ["packing", "float3"]
cbuffer Trap : register(b0)
{
    float2 a;
    float3 b;
    float  c;
};
