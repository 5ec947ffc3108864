// description = """
// A row_major float4x4: each row in its own register; the matrix starts a register after the
// scalar."""
// kind = "cbuffer"
// tags = ["packing", "matrix4x4"]
cbuffer Trap : register(b0)
{
    float              a;
    row_major float4x4 m;
    float              b;
};
