// ARGS: -E main -T ps_5_0
// Semantics on entry parameters, including an out parameter with SV_Depth.
float4 main(float4 posH : SV_POSITION, float3 normal : NORMAL, out float depth : SV_Depth)
    : SV_Target
{
    depth = posH.z;
    return float4(normal * 0.5f + 0.5f, 1.0f);
}
