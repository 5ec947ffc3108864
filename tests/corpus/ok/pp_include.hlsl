// ARGS: -E main -T ps_5_0
// #include of a helper next to this file (included twice; its guard keeps one copy).
#include "include/helper.hlsli"
#include "include/helper.hlsli"

float4 main() : SV_Target
{
    return float4(HalfOf(float3(2.0f, 4.0f, 6.0f)), 1.0f);
}
