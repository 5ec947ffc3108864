// ARGS: -E main -T ps_5_0
float4 main() : SV_Target
{
    float3 v = float3(1.0f, 2.0f, 3.0f, 4.0f);
    return float4(v, 1.0f);
}
