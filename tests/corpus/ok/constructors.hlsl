// ARGS: -E main -T ps_5_0
// Vector and matrix constructors from scalars, vectors and mixed parts.
cbuffer cb : register(b0)
{
    float3 gV;
    float gS;
};

float4 main() : SV_Target
{
    float2 a = float2(1.0f, 2.0f);
    float3 b = float3(a, gS);
    float4 c = float4(gV, 1);
    float4 d = float4(a, a);
    float2x2 m = float2x2(1.0f, 2.0f, 3.0f, 4.0f);
    float2x2 n = float2x2(a, b.xy);
    int2 i = int2(gS, 3);
    return c + d + float4(m[0], n[1]) + float4(b, i.x);
}
