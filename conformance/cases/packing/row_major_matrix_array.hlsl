// description = """
// An array of two row_major float4x4: 64 bytes each, element 1 at 64; the float after the
// array starts at 128."""
// kind = "cbuffer"
// tags = ["packing", "row"]
cbuffer Trap : register(b0)
{
    row_major float4x4 m[2];
    float              t;
};
