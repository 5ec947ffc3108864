// ARGS: -E main -T ps_5_0
// A static const array of vectors with a nested initializer list.
static const float3 kOffsets[3] =
{
    float3(1.0f, 0.0f, 0.0f),
    float3(0.0f, 1.0f, 0.0f),
    float3(0.0f, 0.0f, 1.0f),
};

cbuffer cb : register(b0)
{
    int gIndex;
};

float4 main() : SV_Target
{
    return float4(kOffsets[gIndex], 1.0f);
}
