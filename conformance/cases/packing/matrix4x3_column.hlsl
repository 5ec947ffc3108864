// description = """
// float4x3 column_major: three columns of four floats, one register each: 48 bytes; the float
// after it starts at 48."""
// kind = "cbuffer"
// tags = ["packing", "matrix4x3"]
cbuffer Trap : register(b0)
{
    float4x3 m;
    float    t;
};
