// description = """
// Two cbuffers in one file, each packed from offset 0 in its own binding: a value from one
// must never be read from the other."""
// kind = "cbuffer"
// tags = ["packing", "two"]
cbuffer First : register(b0)
{
    float3 a;
    float  b;
};

cbuffer Second : register(b1)
{
    float  c;
    float3 d;
};
