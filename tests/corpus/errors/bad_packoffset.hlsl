// ARGS: -E main -T ps_5_0
cbuffer cb : register(b0)
{
    float4 gA : packoffset(c0);
    float3 gB : packoffset(c1.z);
};

float4 main() : SV_Target
{
    return gA + gB.x;
}
