// description = """
// packoffset may leave whole registers unused: `a` at c3, `b` at c0.w; the registers between
// are padding (poisoned) and must never be read."""
// kind = "cbuffer"
// tags = ["packing", "packoffset"]
cbuffer Trap : register(b0)
{
    float4 a : packoffset(c3);
    float  b : packoffset(c0.w);
};
