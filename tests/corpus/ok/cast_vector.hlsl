// ARGS: -E main -T ps_5_0
// Casts on vectors: component type change, explicit truncation (no warning),
// scalar to vector (splat).
cbuffer cb : register(b0)
{
    float4 gV;
};

float4 main() : SV_Target
{
    int3 i = (int3)gV.xyz;
    float2 t = (float2)gV;
    float3 s = (float3)0.5f;
    float1 one = (float1)gV;
    return float4(i.x + t.y, s.z, one.x, 1.0f);
}
