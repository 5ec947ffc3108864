// ARGS: -E main -T ps_5_0
float4 main(float3 n : NORMAL) : SV_Target
{
    float3 v = normalize(n, n);
    return float4(v, 1.0f);
}
