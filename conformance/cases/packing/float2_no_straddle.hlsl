// description = """
// A float2 never straddles a 16-byte register: after a float3 (0..12) the float2 `b` moves to
// 16, while a float2 after a float (`d` after `c` at 32) packs at 36."""
// kind = "cbuffer"
// tags = ["packing", "float2"]
cbuffer Trap : register(b0)
{
    float3 a;
    float2 b;
    float  c;
    float2 d;
};
