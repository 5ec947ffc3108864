// ARGS: -E main -T ps_5_0
float4 main(float3 n : NORMAL) : SV_Target
{
    float d = dot(n);
    return d;
}
