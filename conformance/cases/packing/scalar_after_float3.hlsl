// description = """
// A scalar after a float3 shares the float3's register (offset 12), and a float2 after a
// float never straddles a register: D3D packs `a` at 0, `b` at 12, `c` at 16, `d` at 24,
// `e` at 32 (float3 fits in 32..44), `f` at 44. std140 would put `b` at 16."""
// kind = "cbuffer"
// tags = ["packing", "float3-tail"]
cbuffer Trap : register(b0)
{
    float3 a;
    float  b;
    float  c;
    float2 d;
    float3 e;
    float  f;
};
