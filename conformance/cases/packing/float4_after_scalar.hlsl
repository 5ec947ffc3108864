// description = """
// A float4 always takes a whole register: after a scalar at 0 it starts at 16; the float after
// it starts the next register at 32."""
// kind = "cbuffer"
// tags = ["packing", "float4"]
cbuffer Trap : register(b0)
{
    float  a;
    float4 b;
    float  c;
};
