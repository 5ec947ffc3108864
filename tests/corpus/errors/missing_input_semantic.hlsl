// ARGS: -E main -T ps_5_0
float4 main(float3 normal) : SV_Target
{
    return float4(normal, 1.0f);
}
