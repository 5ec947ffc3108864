// ARGS: -E main -T ps_5_0
// packoffset places members at explicit registers and components.
cbuffer cbLayout : register(b1)
{
    float4 gA : packoffset(c0);
    float2 gB : packoffset(c1.z);
    float gC : packoffset(c1.y);
    float3 gD : packoffset(c2);
};

float4 main() : SV_Target
{
    return float4(gA.xy + gB, gC, gD.x);
}
