// description = """
// cbuffer matrices are column_major by default: each column of the float4x4 in its own
// register. Read back element by element, every M[r][c] must be the packed value."""
// kind = "cbuffer"
// tags = ["packing", "matrix4x4"]
cbuffer Trap : register(b0)
{
    float    a;
    float4x4 m;
    float    b;
};
