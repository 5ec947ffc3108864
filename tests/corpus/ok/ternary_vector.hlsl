// ARGS: -E main -T ps_5_0
// ?: with a vector condition selects component-wise.
cbuffer cb : register(b0)
{
    float3 gA;
    float3 gB;
};

float4 main() : SV_Target
{
    float3 m = gA < gB ? gA : gB;
    return float4(m, 1.0f);
}
