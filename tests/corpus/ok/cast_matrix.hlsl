// ARGS: -E main -T vs_5_0
// (float3x3)M takes the upper-left block of a 4x4 matrix (normals transform).
cbuffer cbPerObject : register(b0)
{
    float4x4 gWorld;
};

float4 main(float3 normalL : NORMAL) : SV_POSITION
{
    float3 normalW = mul(normalL, (float3x3)gWorld);
    float2x2 m2 = (float2x2)gWorld;
    return float4(normalW, m2[1][1]);
}
